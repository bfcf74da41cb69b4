/* report_scene.c -- one subsection per scene: what was dropped how, every criterion with its
 * margin, and the time histories (acceleration with the limits, the 3 ms clip window and the
 * HIC window; contact force and chamber pressures; penetration and clearance with the ground
 * line; the tilt over time next to the acceleration for scenes whose stability is checked; the
 * energy audit). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "metrics.h"
#include "report_int.h"
#include "units.h"

#define HIC15_WINDOW_S 0.015

static const char *const CHARTS[] = {"acceleration", "force", "pressure", "penetration", "stability", "envelope",
                                     "energy", NULL};
enum { CH_ACCEL, CH_FORCE, CH_PRESSURE, CH_PENETRATION, CH_STABILITY, CH_ENVELOPE, CH_ENERGY, CH_N };

typedef struct {
    size_t n;
    double *t_ms;          /* time in ms */
    double *t_s, *a_g, *F_kN, *x_m, *c_m, *margin;
} scene_series;

static double *scaled(cu_rp *r, const double *v, size_t n, double k, cu_error *err)
{
    double *o = cu_rp_alloc(r, n * sizeof *o, err);
    if (o)
        for (size_t i = 0; i < n; i++)
            o[i] = v[i] * k;
    return o;
}

/* The series of a scene, in the units of the charts; n = 0 when there are none. */
static cu_status load_series(cu_rp *r, const cu_rp_scene *s, scene_series *ss, cu_error *err)
{
    memset(ss, 0, sizeof *ss);
    if (!s->series)
        return CU_OK;
    size_t n, k;
    ss->t_s = cu_rp_series(r, s->series, "t_s", &n, err);
    if (!ss->t_s || n < 2)
        return CU_OK;
    double *a = cu_rp_series(r, s->series, "accel_g", &k, err);
    ss->a_g = a && k == n ? a : NULL;
    double *F = cu_rp_series(r, s->series, "force_N", &k, err);
    if (F && k == n && !(ss->F_kN = scaled(r, F, n, 1e-3, err)))
        return err->status;
    double *x = cu_rp_series(r, s->series, "x_m", &k, err);
    ss->x_m = x && k == n ? x : NULL;
    double *c = cu_rp_series(r, s->series, "clearance_m", &k, err);
    ss->c_m = c && k == n ? c : NULL;
    double *m = cu_rp_series(r, s->series, "stability_margin", &k, err);
    ss->margin = m && k == n ? m : NULL;
    if (!(ss->t_ms = scaled(r, ss->t_s, n, 1e3, err)))
        return err->status;
    ss->n = n;
    return CU_OK;
}

/* A figure of the result, or NaN. */
static double res(const cu_rp_scene *s, const char *key) { return cu_jv_get_number(s->result, key); }

/* The clip window start and the HIC15 window of the scene: from the results when they carry
 * them, else located on the plotted series (then said so in the caption). */
static int windows(const cu_rp_scene *s, const scene_series *ss, double *clip_t0, double *clip_level, double *h1,
                   double *h2, int *located)
{
    *located = 0;
    *clip_level = res(s, "clip3ms_accel_g");
    /* the result's window is the 3 ms clip's; a standard with another duration is located here */
    *clip_t0 = fabs(s->clip_duration_s - 3e-3) < 1e-9 ? res(s, "clip3ms_t_start_s") : NAN;
    *h1 = res(s, "hic15_t1_s");
    *h2 = res(s, "hic15_t2_s");
    if (!ss->a_g)
        return 0;
    cu_signal sig = {ss->t_s, ss->a_g, ss->n};
    if (!isfinite(*clip_t0)) {
        double level, t0;
        if (cu_metric_clip_continuous(&sig, s->clip_duration_s, &level, &t0) == CU_OK) {
            *clip_t0 = t0;
            if (!isfinite(*clip_level))
                *clip_level = level;
            *located = 1;
        }
    }
    if (!isfinite(*h1) || !isfinite(*h2)) {
        double hic, t1, t2;
        if (isfinite(res(s, "hic15")) && cu_metric_hic(&sig, HIC15_WINDOW_S, &hic, &t1, &t2) == CU_OK) {
            *h1 = t1;
            *h2 = t2;
            *located = 1;
        }
    }
    return 1;
}

/* The time axis of the pulse charts ends where the impact is over: twice the time at which the
 * acceleration last exceeds a tenth of its peak, so the pulse fills the chart and the tail (the
 * body at rest weighs 1 g) is still seen. */
static double time_end_ms(const scene_series *ss)
{
    double tend = ss->t_ms[ss->n - 1];
    if (!ss->a_g)
        return tend;
    double peak = 0;
    for (size_t i = 0; i < ss->n; i++)
        peak = fmax(peak, fabs(ss->a_g[i]));
    size_t last = 0;
    for (size_t i = 0; i < ss->n; i++)
        if (fabs(ss->a_g[i]) > 0.1 * peak)
            last = i;
    double t = ss->t_ms[last] * 2.0;
    return t > 0 && t < tend ? t : tend;
}

static cu_status accel_chart(cu_rp *r, const cu_rp_scene *s, const scene_series *ss, double tend, cu_chart *right,
                             const char *right_cap, cu_error *err)
{
    cu_chart *c = cu_rp_chart(r, err);
    if (!c)
        return err->status;
    cu_status st;
    char buf[512], cap[2048];
    snprintf(buf, sizeof buf, "Body acceleration, %s", s->name);
    if ((st = cu_chart_title(c, buf, err)) || (st = cu_chart_axis(c, CU_AXIS_X, "Time t", "ms", 0, err)) ||
        (st = cu_chart_axis(c, CU_AXIS_Y, "Acceleration a", "g", 0, err)) ||
        (st = cu_chart_axis_range(c, CU_AXIS_X, 0, tend, err)) ||
        (st = cu_chart_line(c, "simulated", ss->t_ms, ss->a_g, ss->n, NULL, err)))
        return st;
    /* the clip limits of the standard, one line per distinct value, naming its body regions */
    double done[CU_RP_MAX_CRIT];
    int nd = 0, violated = 0;
    for (int k = 0; k < s->ncrit; k++) {
        const cu_rp_crit *cr = &s->crit[k];
        if (cr->kind != CU_RP_K_CLIP || !isfinite(cr->limit) || cr->is_min)
            continue;
        int dup = 0;
        for (int j = 0; j < nd; j++)
            dup |= fabs(done[j] - cr->limit) < 1e-9;
        if (dup)
            continue;
        done[nd++] = cr->limit;
        char regions[160] = "", n[32];
        for (int j = k; j < s->ncrit; j++) {
            const cu_rp_crit *o = &s->crit[j];
            if (o->kind == CU_RP_K_CLIP && fabs(o->limit - cr->limit) < 1e-9 && o->region[0] &&
                strlen(regions) + strlen(o->region) + 3 < sizeof regions) {
                if (regions[0])
                    strcat(regions, ", ");
                strcat(regions, o->region);
            }
        }
        snprintf(buf, sizeof buf, "%slimit %s g%s%s%s", cr->deciding ? "" : "informative ",
                 cu_rp_num(n, sizeof n, cr->limit, 3), regions[0] ? " (" : "", regions, regions[0] ? ")" : "");
        if ((st = cu_chart_hline(c, cr->limit, buf, cr->deciding ? CU_REF_LIMIT : CU_REF_GUIDE, err)))
            return st;
        /* a limit the scene violates: where the curve is above it is marked, with the figure
         * that decides (the clip level) and by how much it exceeds the limit */
        const cu_rp_crit *bad = NULL;
        for (int j = k; j < s->ncrit && !bad; j++) {
            const cu_rp_crit *o = &s->crit[j];
            if (o->kind == CU_RP_K_CLIP && o->deciding && fabs(o->limit - cr->limit) < 1e-9 && !strcmp(o->verdict, "FAIL"))
                bad = o;
        }
        if (bad && isfinite(bad->value)) {
            char v[32], l[32], by[32];
            /* the clip and the exceedance rounded up (the unsafe side): a clip just above its
             * limit must not read as the limit itself */
            snprintf(buf, sizeof buf, "FAIL: clip %s g above the %s g limit by %s g",
                     cu_rp_num(v, sizeof v, cu_round_safe(bad->value, 3, 1), 3),
                     cu_rp_num(l, sizeof l, bad->limit, 3),
                     cu_rp_num(by, sizeof by, cu_round_safe(bad->value - bad->limit, 2, 1), 2));
            if ((st = cu_chart_exceedance(c, ss->t_ms, ss->a_g, ss->n, bad->limit, buf, err)))
                return st;
            violated = 1;
        }
    }
    double t0, level, h1, h2;
    int located;
    windows(s, ss, &t0, &level, &h1, &h2, &located);
    char lv[32], dur[32];
    snprintf(dur, sizeof dur, "%.3g", s->clip_duration_s * 1e3);
    if (isfinite(level) && isfinite(t0)) {
        char win[64];
        /* up, as the FAIL label: a clip just above a limit must not read as the limit */
        snprintf(buf, sizeof buf, "%s ms clip %s g", dur, cu_rp_num(lv, sizeof lv, cu_round_safe(level, 3, 1), 3));
        snprintf(win, sizeof win, "%s ms window", dur);
        if ((st = cu_chart_hline(c, level, buf, CU_REF_GUIDE, err)) ||
            (st = cu_chart_xspan(c, t0 * 1e3, (t0 + s->clip_duration_s) * 1e3, win, err)))
            return st;
    }
    if (isfinite(h1) && isfinite(h2) && h2 > h1) {
        if ((st = cu_chart_vline(c, h1 * 1e3, NULL, CU_REF_GUIDE, err)) ||
            (st = cu_chart_vline(c, h2 * 1e3, "HIC15 window", CU_REF_GUIDE, err)))
            return st;
    }
    double tp = NAN, ap = -INFINITY;
    for (size_t i = 0; i < ss->n; i++)
        if (ss->a_g[i] > ap) {
            ap = ss->a_g[i];
            tp = ss->t_ms[i];
        }
    double peak = res(s, "peak_accel_g");
    if (!isfinite(peak))
        peak = ap;
    snprintf(buf, sizeof buf, "peak %s g", cu_rp_num(lv, sizeof lv, cu_round_safe(peak, 3, 1), 3));
    if (isfinite(tp) && (st = cu_chart_annotate(c, tp, ap, buf, 22, 6, err)))
        return st;
    char h15[32] = "";
    if (isfinite(res(s, "hic15")))
        snprintf(h15, sizeof h15, "; HIC15 = %s", cu_rp_num(lv, sizeof lv, res(s, "hic15"), 3));
    snprintf(cap, sizeof cap,
             "Resultant body acceleration of scene %s against time, with the clip limits of the standard "
             "(dash-dot). Shaded: the %s ms window of the continuous clip, the highest level held for %s ms "
             "(dashed)%s; between the vertical dashed lines: the HIC15 window.%s%s",
             cu_rp_esc(r, s->id), dur, dur, h15,
             violated ? " <b>Red: where the acceleration exceeds a limit the scene fails</b>, the time above it "
                        "shaded."
                      : "",
             located ? " The windows were located on the plotted (decimated) series." : "");
    if (right) {
        /* the tilt next to the acceleration: how the cushion moved while the body was stopped */
        size_t l = strlen(cap);
        snprintf(cap + l, sizeof cap - l, "%s", right_cap);
        snprintf(buf, sizeof buf, "scene-%s-acceleration-tilt", s->id);
        return cu_rp_figure_pair(r, c, right, 200, buf, cap, err);
    }
    snprintf(buf, sizeof buf, "scene-%s-acceleration", s->id);
    return cu_rp_figure(r, c, 200, buf, cap, err);
}

static cu_chart *force_chart(cu_rp *r, const cu_rp_scene *s, const scene_series *ss, double tend, cu_error *err)
{
    cu_chart *c = cu_rp_chart(r, err);
    char buf[512];
    snprintf(buf, sizeof buf, "Contact force, %s", s->name);
    if (!c || cu_chart_title(c, buf, err) || cu_chart_axis(c, CU_AXIS_X, "Time t", "ms", 0, err) ||
        cu_chart_axis(c, CU_AXIS_Y, "Contact force F", "kN", 0, err) ||
        cu_chart_axis_range(c, CU_AXIS_X, 0, tend, err) ||
        cu_chart_line(c, "on the body", ss->t_ms, ss->F_kN, ss->n, NULL, err))
        return NULL;
    cu_chart_legend(c, CU_LEGEND_NONE);
    double clip = res(s, "clip3ms_force_N");
    if (isfinite(clip)) {
        char n[32];
        snprintf(buf, sizeof buf, "3 ms clip %s kN", cu_rp_num(n, sizeof n, clip * 1e-3, 3));
        if (cu_chart_hline(c, clip * 1e-3, buf, CU_REF_GUIDE, err))
            return NULL;
    }
    return c;
}

static cu_chart *pressure_chart(cu_rp *r, const cu_rp_scene *s, const scene_series *ss, double tend, cu_error *err)
{
    const cu_jval *p = cu_jv_get(s->series, "p_Pa");
    if (cu_jv_size(p) == 0)
        return NULL;
    cu_chart *c = cu_rp_chart(r, err);
    char buf[512];
    snprintf(buf, sizeof buf, "Chamber pressures, %s", s->name);
    if (!c || cu_chart_title(c, buf, err) || cu_chart_axis(c, CU_AXIS_X, "Time t", "ms", 0, err) ||
        cu_chart_axis(c, CU_AXIS_Y, "Absolute pressure p", "kPa", 0, err) ||
        cu_chart_axis_range(c, CU_AXIS_X, 0, tend, err))
        return NULL;
    for (size_t i = 0; i < cu_jv_size(p); i++) {
        size_t n;
        double *v = cu_rp_numbers(r, cu_jv_value(p, i), &n);
        if (!v || n != ss->n)
            continue;
        double *kpa = scaled(r, v, n, 1e-3, err);
        if (!kpa)
            return NULL;
        snprintf(buf, sizeof buf, "%s chamber", cu_jv_key(p, i));
        if (cu_chart_line(c, buf, ss->t_ms, kpa, n, NULL, err))
            return NULL;
    }
    double amb = cu_jv_get_number(s->result, "ambient_pressure_Pa");
    if (isfinite(amb) && cu_chart_hline(c, amb * 1e-3, "ambient", CU_REF_GUIDE, err))
        return NULL;
    return c;
}

/* The chart and its caption (cap); NULL on failure (err). */
static cu_chart *penetration_chart(cu_rp *r, const cu_rp_scene *s, const scene_series *ss, double tend, char *cap,
                                   size_t capsz, cu_error *err)
{
    cu_chart *c = cu_rp_chart(r, err);
    if (!c)
        return NULL;
    cu_status st;
    char buf[512];
    snprintf(buf, sizeof buf, "Penetration and clearance, %s", s->name);
    if ((st = cu_chart_title(c, buf, err)) || (st = cu_chart_axis(c, CU_AXIS_X, "Time t", "ms", 0, err)) ||
        (st = cu_chart_axis(c, CU_AXIS_Y, "Distance", "m", 0, err)) ||
        (st = cu_chart_axis_range(c, CU_AXIS_X, 0, tend, err)))
        return NULL;
    if (ss->x_m && (st = cu_chart_line(c, "penetration below the top sheet", ss->t_ms, ss->x_m, ss->n, NULL, err)))
        return NULL;
    if (ss->c_m && (st = cu_chart_line(c, "clearance above the ground", ss->t_ms, ss->c_m, ss->n, NULL, err)))
        return NULL;
    if ((st = cu_chart_hline(c, 0.0, "ground (clearance 0)", CU_REF_LIMIT, err)))
        return NULL;
    /* a clearance margin of the standard above the ground */
    for (int k = 0; k < s->ncrit; k++) {
        const cu_rp_crit *cr = &s->crit[k];
        if (!strcmp(cr->unit, "m") && cr->is_min && isfinite(cr->limit) && cr->limit > 0) {
            char n[32];
            snprintf(buf, sizeof buf, "clearance limit %s m", cu_rp_num(n, sizeof n, cr->limit, 3));
            if ((st = cu_chart_hline(c, cr->limit, buf, CU_REF_LIMIT, err)))
                return NULL;
            break;
        }
    }
    char lv[32], lv2[32];
    snprintf(cap, capsz,
             "Penetration of the body's lowest point below the undeformed top sheet and its clearance above the "
             "ground, scene %s; the ground is the line at 0. Maximum penetration %s m, minimum clearance %s m%s.",
             cu_rp_esc(r, s->id), cu_rp_num(lv, sizeof lv, res(s, "max_penetration_m"), 3),
             cu_rp_num(lv2, sizeof lv2, res(s, "min_clearance_m"), 3),
             cu_jv_bool(cu_jv_get(s->result, "ground_contact"), 0) ? ": the body <b>reached the ground</b>" : "");
    cu_chart_legend(c, CU_LEGEND_BELOW);
    return c;
}

/* Does the scene check stability?  Its result has the tip-over object (the check applies) and,
 * when the scene has criteria, one of them is the stability margin. */
static const cu_jval *checked_tip(const cu_rp_scene *s)
{
    const cu_jval *t = cu_jv_get(s->result, "tip_over");
    if (!t)
        return NULL;
    if (s->ncrit == 0)
        return t;
    for (int k = 0; k < s->ncrit; k++)
        if (strstr(s->crit[k].key, "stab"))
            return t;
    return NULL;
}

/* The cushion's tilt about its base edge over the impact and the rotation's tail after it
 * (result.tip_over.history), with the tilt of no return; cap receives the caption's sentences. */
static cu_chart *tilt_chart(cu_rp *r, const cu_rp_scene *s, const cu_jval *tip, char *cap, size_t capn,
                            cu_error *err)
{
    const cu_jval *h = cu_jv_get(tip, "history");
    size_t n = 0, k = 0;
    double *t = h ? cu_rp_series(r, h, "t_s", &n, err) : NULL;
    double *th = h ? cu_rp_series(r, h, "tilt_rad", &k, err) : NULL;
    if (!t || !th || n < 2 || k != n)
        return NULL;
    const double DEG = 180.0 / 3.14159265358979323846;
    double *tms = scaled(r, t, n, 1e3, err), *deg = scaled(r, th, n, DEG, err);
    if (!tms || !deg)
        return NULL;
    double nr = cu_jv_get_number(tip, "no_return_tilt_rad") * DEG;
    char buf[512], a[32], b[32], c2[32];
    cu_chart *c = cu_rp_chart(r, err);
    snprintf(buf, sizeof buf, "Tilt about the base edge, %s", s->name);
    if (!c || cu_chart_title(c, buf, err) || cu_chart_axis(c, CU_AXIS_X, "Time t", "ms", 0, err) ||
        cu_chart_axis(c, CU_AXIS_Y, "Tilt", "deg", 0, err) || cu_chart_line(c, "tilt", tms, deg, n, NULL, err))
        return NULL;
    double yhi = isfinite(nr) ? 1.1 * nr : 1.0;
    for (size_t i = 0; i < n; i++)
        yhi = fmax(yhi, deg[i]);
    if (cu_chart_axis_range(c, CU_AXIS_Y, 0.0, yhi, err))
        return NULL;
    cu_chart_legend(c, CU_LEGEND_NONE);
    if (isfinite(nr)) {
        snprintf(buf, sizeof buf, "tilt of no return %s deg", cu_rp_num(a, sizeof a, cu_round_safe(nr, 3, 0), 3));
        if (cu_chart_hline(c, nr, buf, CU_REF_LIMIT, err))
            return NULL;
    }
    int tipped = cu_jv_bool(cu_jv_get(tip, "tipped"), 0);
    snprintf(cap, capn,
             " Right: the cushion's tilt about the base edge nearest the impact (rigid body, docs/model.md Sec. 11), "
             "over the impact and after it until it is back on its base or has fallen; largest tilt %s deg, "
             "stability margin %s (factor %s on the destabilising actions tips it)%s%s.",
             /* each rounded toward the safe side: the tilt up, the margin and the factor down */
             cu_rp_num(a, sizeof a, cu_round_safe(cu_jv_get_number(tip, "max_tilt_rad") * DEG, 3, 1), 3),
             cu_rp_num(b, sizeof b, cu_round_safe(cu_jv_get_number(tip, "stability_margin"), 3, 0), 3),
             cu_jv_is(cu_jv_get(tip, "load_factor"), CU_JNUMBER)
                 ? cu_rp_num(c2, sizeof c2, cu_round_safe(cu_jv_get_number(tip, "load_factor"), 3, 0), 3)
                 : "no",
             tipped ? ": the cushion <b>tipped over</b>" : "",
             cu_jv_get_number(tip, "min_wall_margin") < 0 ? "; the side walls wrinkle, so the rigid-body margin is not "
                                                            "backed"
                                                          : "");
    return c;
}

/* The energy audit over time when the series carries its parts (series.energy_J: {part: [...]}),
 * and its caption (cap); NULL with err->status 0 when there are none. */
static cu_chart *energy_chart(cu_rp *r, const cu_rp_scene *s, const scene_series *ss, char *cap, size_t capsz,
                              cu_error *err)
{
    const cu_jval *e = cu_jv_get(s->series, "energy_J");
    cu_chart *c = cu_rp_chart(r, err);
    if (!c)
        return NULL;
    char buf[512];
    snprintf(buf, sizeof buf, "Energy audit, %s", s->name);
    if (cu_chart_title(c, buf, err) || cu_chart_axis(c, CU_AXIS_X, "Time t", "ms", 0, err) ||
        cu_chart_axis(c, CU_AXIS_Y, "Energy E", "kJ", 0, err))
        return NULL;
    int lines = 0;
    for (size_t i = 0; i < cu_jv_size(e); i++) {
        size_t n;
        double *v = cu_rp_numbers(r, cu_jv_value(e, i), &n);
        if (!v || n != ss->n)
            continue;
        double *kj = scaled(r, v, n, 1e-3, err);
        if (!kj || cu_chart_line(c, cu_jv_key(e, i), ss->t_ms, kj, n, NULL, err))
            return NULL;
        lines++;
    }
    if (!lines)
        return NULL;
    cu_chart_legend(c, CU_LEGEND_BELOW);
    char lv[32];
    snprintf(cap, capsz,
             "energy audit of scene %s: the parts of the energy against time; their sum stays constant up to "
             "the residual %s of the impact energy.",
             cu_rp_esc(r, s->id), cu_rp_num(lv, sizeof lv, res(s, "energy_residual_rel"), 2));
    return c;
}

/* The paragraph that says what the scene is. */
static cu_status describe(cu_rp *r, const cu_rp_scene *s, cu_error *err)
{
    char what[1024] = "", n1[32];
    size_t k = 0;
    if (s->shape[0] || isfinite(s->mass_kg)) {
        char mass[48] = "";
        if (isfinite(s->mass_kg))
            snprintf(mass, sizeof mass, "%.4g kg ", s->mass_kg);
        k += (size_t)snprintf(what + k, sizeof what - k, "A %s%s impactor", mass, s->shape[0] ? cu_rp_esc(r, s->shape) : "rigid");
    } else {
        k += (size_t)snprintf(what + k, sizeof what - k, "The body");
    }
    if (isfinite(s->drop_height_m) && k < sizeof what)
        k += (size_t)snprintf(what + k, sizeof what - k, " dropped from %.4g m", s->drop_height_m);
    if (isfinite(s->impact_velocity_m_s) && k < sizeof what)
        k += (size_t)snprintf(what + k, sizeof what - k, " reaches the top sheet at %.4g m/s", s->impact_velocity_m_s);
    if (s->position[0] && k < sizeof what)
        k += (size_t)snprintf(what + k, sizeof what - k, "; impact point: %s", cu_rp_esc(r, s->position));
    const char *end = cu_jv_get_string(s->result, "end_reason");
    double dur = res(s, "duration_s");
    char tail[256] = "";
    if (end && isfinite(dur))
        snprintf(tail, sizeof tail, " The simulation ended at t = %s ms (%s).", cu_rp_num(n1, sizeof n1, dur * 1e3, 3),
                 cu_rp_esc(r, end));
    char verdict[128] = "";
    if (s->verdict[0])
        snprintf(verdict, sizeof verdict, " Verdict: <b>%s</b>.", s->verdict);
    return cu_rp_para(r, err, "%s.%s%s", what, tail, verdict);
}

/* A scene without verdicts (`cushion simulate --json`): its figures as the simulation reports them. */
static cu_status figures_table(cu_rp *r, const cu_rp_scene *s, cu_error *err)
{
    static const struct {
        const char *key, *name, *unit;
        double scale;
    } F[] = {{"impact_velocity_m_s", "impact velocity", "m/s", 1},
             {"peak_accel_g", "peak acceleration", "g", 1},
             {"clip3ms_accel_g", "3 ms clip acceleration (continuous)", "g", 1},
             {"clip3ms_cumulative_accel_g", "3 ms clip acceleration (cumulative)", "g", 1},
             {"peak_force_N", "peak contact force", "kN", 1e-3},
             {"clip3ms_force_N", "3 ms clip force", "kN", 1e-3},
             {"hic15", "HIC15", "", 1},
             {"hic36", "HIC36", "", 1},
             {"max_penetration_m", "maximum penetration", "m", 1},
             {"min_clearance_m", "minimum clearance to the ground", "m", 1},
             {"min_stability_margin", "minimum stability margin", "", 1},
             {"rebound_velocity_m_s", "rebound velocity", "m/s", 1},
             {"energy_residual_rel", "energy-audit residual", "", 1}};
    cu_table *t = cu_rp_table(r, 2, err);
    if (!t)
        return err->status;
    cu_status st;
    if ((st = cu_table_column(t, 0, "Figure", 2.0, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Value", 1.0, CU_ALIGN_RIGHT, 1, err)))
        return st;
    for (size_t i = 0; i < sizeof F / sizeof F[0]; i++) {
        double v = res(s, F[i].key);
        if (!isfinite(v))
            continue;
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        char n[64];
        if ((st = cu_table_set(t, row, 0, F[i].name, err)) ||
            (st = cu_table_setf(t, row, 1, err, "%s%s%s", cu_rp_num(n, sizeof n, v * F[i].scale, 4),
                                *F[i].unit ? " " : "", F[i].unit)))
            return st;
    }
    if (cu_jv_bool(cu_jv_get(s->result, "ground_contact"), 0)) {
        int row = cu_table_add_row(t);
        if (row < 0 || (st = cu_table_set(t, row, 0, "ground contact", err)) ||
            (st = cu_table_set(t, row, 1, "YES", err)) || (st = cu_table_bold(t, row, 1, 1, err)))
            return row < 0 ? cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory") : st;
    }
    if (cu_table_rows(t) == 0)
        return CU_OK;
    char cap[512];
    snprintf(cap, sizeof cap, "Figures of scene %s (no limits applied: the run judged nothing)", cu_rp_esc(r, s->id));
    return cu_rp_table_block(r, t, cap, err);
}

static cu_status criteria_table(cu_rp *r, const cu_rp_scene *s, cu_error *err)
{
    if (s->ncrit == 0)
        return figures_table(r, s, err);
    cu_table *t = cu_rp_table(r, 8, err);
    if (!t)
        return err->status;
    cu_status st;
    if ((st = cu_table_column(t, 0, "Criterion", 2.85, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Value", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 2, "Error", 0.85, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 3, "Limit", 0.95, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 4, "Margin", 0.95, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 5, "Rel.", 0.92, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 6, "Role", 1.2, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 7, "Verdict", 1.05, CU_ALIGN_CENTER, 0, err)))
        return st;
    cu_table_font_size(t, 7.4);
    for (int k = 0; k < s->ncrit; k++) {
        const cu_rp_crit *c = &s->crit[k];
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        char v[64], e[64], lim[64], m[96], rel[32];
        cu_rp_num(v, sizeof v, c->value, 4);
        cu_rp_num(e, sizeof e, c->error, 2);
        cu_rp_num(lim, sizeof lim, c->limit, 3);
        cu_rp_margin_abs(m, sizeof m, c);
        cu_rp_margin_rel(rel, sizeof rel, c);
        const char *u = c->unit, *sp = *c->unit ? " " : "";
        if ((st = cu_table_set(t, row, 0, c->name, err)) ||
            (st = cu_table_setf(t, row, 1, err, "%s%s%s", v, isfinite(c->value) ? sp : "", isfinite(c->value) ? u : "")) ||
            (st = cu_table_set(t, row, 2, e, err)))
            return st;
        if (isfinite(c->limit))
            st = cu_table_setf(t, row, 3, err, "%s %s%s%s", c->is_min ? "\xe2\x89\xa5" : "\xe2\x89\xa4", lim, sp, u);
        else
            st = cu_table_set(t, row, 3, "curve", err);
        if (st)
            return st;
        if ((st = cu_table_set(t, row, 4, m, err)) || (st = cu_table_set(t, row, 5, rel, err)) ||
            (st = cu_table_set(t, row, 6, c->deciding ? (k == s->governing ? "governing" : "deciding") : "informative",
                               err)))
            return st;
        if (k == s->governing && (st = cu_table_bold(t, row, 6, 1, err)))
            return st;
        st = c->verdict[0] ? cu_table_verdict(t, row, 7, c->verdict, err) : cu_table_set(t, row, 7, "\xe2\x80\x94", err);
        if (st)
            return st;
    }
    char cap[512];
    snprintf(cap, sizeof cap,
             "Criteria of scene %s: the figure with its numerical error, the limit, and the margin to it (positive "
             "on the safe side)",
             cu_rp_esc(r, s->id));
    return cu_rp_table_block(r, t, cap, err);
}

/* A limit curve as a polyline: steps hold each level up to the next point. */
static size_t curve_points(cu_rp *r, const double *T, const double *a, size_t n, int step, double **x, double **y,
                           cu_error *err)
{
    size_t m = step ? 2 * n - 1 : n;
    *x = cu_rp_alloc(r, m * sizeof **x, err);
    *y = cu_rp_alloc(r, m * sizeof **y, err);
    if (!*x || !*y)
        return 0;
    size_t k = 0;
    for (size_t i = 0; i < n; i++) {
        if (step && i > 0) {
            (*x)[k] = T[i] * 1e3;
            (*y)[k++] = a[i - 1];
        }
        (*x)[k] = T[i] * 1e3;
        (*y)[k++] = a[i];
    }
    return k;
}

/* The clip curve of the scene (the highest level held for each duration T) against the limit
 * curves of the standard, on a log duration axis. */
static cu_status envelope_chart(cu_rp *r, const cu_rp_scene *s, cu_error *err)
{
    const cu_jval *cc = cu_jv_get(s->obj, "clip_curve");
    size_t ng, nc, nq;
    double *T = cu_rp_numbers(r, cu_jv_get(r->R, "clip_grid_s"), &ng);
    if (!T)
        T = cu_rp_numbers(r, cu_jv_path(r->R, "standard.clip_grid_s"), &ng);
    double *cont = cu_rp_numbers(r, cu_jv_get(cc, "continuous_g"), &nc);
    double *cum = cu_rp_numbers(r, cu_jv_get(cc, "cumulative_g"), &nq);
    const cu_jval *curves = cu_jv_get(r->R, "limit_curves");
    if (!T || !cont || nc != ng || ng < 2 || cu_jv_size(curves) == 0)
        return CU_OK;
    cu_chart *c = cu_rp_chart(r, err);
    if (!c)
        return err->status;
    cu_status st;
    char buf[512];
    snprintf(buf, sizeof buf, "Clip curve and limit curves, %s", s->name);
    /* the duration axis is logarithmic: the grid's T = 0 (the peak) stays off it */
    size_t k0 = 0;
    while (k0 < ng && !(T[k0] > 0))
        k0++;
    if (ng - k0 < 2)
        return CU_OK;
    cum = cum && nq == ng ? cum + k0 : NULL;
    T += k0;
    cont += k0;
    ng -= k0;
    nq = ng;
    double *Tms = cu_rp_alloc(r, ng * sizeof *Tms, err);
    if (!Tms)
        return err->status;
    for (size_t i = 0; i < ng; i++)
        Tms[i] = T[i] * 1e3;
    /* the axis shows the grid, and levels up to half again the highest deciding limit: the curves
     * derived from HIC climb to hundreds of g at short durations and would flatten the rest */
    double ytop = 0;
    for (size_t i = 0; i < ng; i++)
        ytop = fmax(ytop, cont[i]);
    for (size_t k = 0; k < cu_jv_size(curves); k++) {
        const cu_jval *lc = cu_jv_item(curves, k);
        if (!cu_jv_bool(cu_jv_get(lc, "deciding"), 0))
            continue;
        const cu_jval *lv = cu_jv_get(lc, "level_g");
        for (size_t i = 0; i < cu_jv_size(lv); i++)
            ytop = fmax(ytop, cu_jv_number(cu_jv_item(lv, i)));
    }
    if (!(ytop > 0))
        ytop = 1;
    if ((st = cu_chart_title(c, buf, err)) || (st = cu_chart_axis(c, CU_AXIS_X, "Duration T", "ms", 1, err)) ||
        (st = cu_chart_axis(c, CU_AXIS_Y, "Level held for T", "g", 0, err)) ||
        (st = cu_chart_axis_range(c, CU_AXIS_X, Tms[0], Tms[ng - 1], err)) ||
        (st = cu_chart_axis_range(c, CU_AXIS_Y, 0, 1.5 * ytop, err)) ||
        (st = cu_chart_line(c, "clip curve (continuous)", Tms, cont, ng, NULL, err)))
        return st;
    if (cum && nq == ng && (st = cu_chart_line(c, "clip curve (cumulative)", Tms, cum, ng, NULL, err)))
        return st;
    /* Every limit curve is drawn and named.  Curves with exactly the same points (DIN's chest and
     * pelvis) are one line whose legend names them all; a curve is never dropped because it merely
     * shares its first point or its length with another.  Deciding curves get distinct dash
     * patterns and palette colours (the palette is colour-blind safe, chart.c) and a heavier line. */
    enum { MAXG = CU_RP_MAX_CURVE_GROUPS };
    struct {
        double *t, *a;
        size_t n;
        int step, deciding;
        char label[400];
    } g[MAXG];
    int ng_ = 0;
    for (size_t k = 0; k < cu_jv_size(curves) && ng_ < MAXG; k++) {
        const cu_jval *lc = cu_jv_item(curves, k);
        size_t n1, n2;
        double *lt = cu_rp_numbers(r, cu_jv_get(lc, "T_s"), &n1), *la = cu_rp_numbers(r, cu_jv_get(lc, "level_g"), &n2);
        if (!lt || !la || n1 != n2 || n1 < 1)
            continue;
        const char *interp = cu_jv_get_string(lc, "interpolation");
        int step = interp && !strcmp(interp, "step"), deciding = cu_jv_bool(cu_jv_get(lc, "deciding"), 0);
        const char *name = cu_jv_get_string(lc, "name");
        if (!name)
            name = cu_jv_get_string(lc, "id");
        int same = -1;
        for (int j = 0; j < ng_ && same < 0; j++) {
            if (g[j].n != n1 || g[j].step != step || g[j].deciding != deciding)
                continue;
            int eq = 1;
            for (size_t i = 0; i < n1 && eq; i++)
                eq = fabs(g[j].t[i] - lt[i]) <= 1e-12 && fabs(g[j].a[i] - la[i]) <= 1e-9;
            if (eq)
                same = j;
        }
        if (same >= 0) {
            size_t len = strlen(g[same].label);
            snprintf(g[same].label + len, sizeof g[same].label - len, "; %s", name ? name : "?");
            continue;
        }
        g[ng_].t = lt;
        g[ng_].a = la;
        g[ng_].n = n1;
        g[ng_].step = step;
        g[ng_].deciding = deciding;
        snprintf(g[ng_].label, sizeof g[ng_].label, "%s", name ? name : "?");
        ng_++;
    }
    int n_dec = 0, n_inf = 0;
    for (int j = 0; j < ng_; j++) {
        double *x, *y;
        size_t m = curve_points(r, g[j].t, g[j].a, g[j].n, g[j].step, &x, &y, err);
        if (!m)
            return err->status;
        cu_series_style sty = cu_series_default(0);
        if (g[j].deciding) {
            /* colours after the two clip curves' (0, 1); dash-dot family for the deciding ones */
            sty.colour = 2 + n_dec;
            sty.dash = (int[]){3, 5, 4, 2}[n_dec % 4];
            sty.width_pt = 1.4;
            n_dec++;
        } else {
            sty.colour = 2 + n_dec + n_inf;
            sty.dash = 1;
            sty.width_pt = 0.8;
            n_inf++;
        }
        if ((st = cu_chart_line(c, g[j].label, x, y, m, &sty, err)))
            return st;
    }
    cu_chart_legend(c, CU_LEGEND_BELOW);
    char cap[768];
    snprintf(cap, sizeof cap,
             "Scene %s: the clip curve, the highest acceleration held for a duration T, against the limit curves "
             "of the standard (heavy dash-dot lines: deciding, one style per region; thin dashes: informative; curves "
             "with the same points share one line and one legend entry). The scene holds a curve "
             "while its clip curve stays below it.",
             cu_rp_esc(r, s->id));
    snprintf(buf, sizeof buf, "scene-%s-envelope", s->id);
    return cu_rp_figure(r, c, 210, buf, cap, err);
}

cu_status cu_rp_scenes(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err)
{
    *present = 0;
    if (r->nscenes == 0)
        return CU_OK;
    int want[CH_N];
    cu_ynode list = sec ? cu_ymap_find(sec, "charts") : (cu_ynode){0};
    for (int i = 0; i < CH_N; i++)
        want[i] = !cu_ynode_present(&list);
    cu_status st;
    for (size_t i = 0; i < cu_yseq_size(&list); i++) {
        cu_ynode it = cu_yseq_item(&list, i);
        int k;
        if ((st = cu_ynode_enum(&it, CHARTS, &k, err)))
            return st;
        want[k] = 1;
    }
    *present = 1;
    if ((st = cu_rp_section_start(r, title, err)))
        return st;
    if ((st = cu_rp_para(r, err,
                         "Each scene of the test matrix is one simulated drop. Times count from the first contact "
                         "of the body with the top sheet. Accelerations are in g, multiples of the standard's "
                         "gravity.")))
        return st;
    for (int i = 0; i < r->nscenes; i++) {
        const cu_rp_scene *s = &r->scenes[i];
        char head[CU_RP_NAME + 80];
        snprintf(head, sizeof head, "Scene %s \xe2\x80\x94 %s", s->id, s->name);
        /* scenes follow each other on the page: the heading keeps with what follows it
         * (pdfdoc), so no scene starts at a page's foot */
        if ((st = cu_pdfdoc_heading(r->doc, 2, head, err)) || (st = describe(r, s, err)) ||
            (st = criteria_table(r, s, err)))
            return st;
        scene_series ss;
        if ((st = load_series(r, s, &ss, err)))
            return st;
        if (ss.n == 0) {
            if ((st = cu_rp_note(r, err, "The results hold no time series of this scene; its figures are in the table.")))
                return st;
            continue;
        }
        double tend = time_end_ms(&ss);
        const cu_jval *tip = want[CH_STABILITY] ? checked_tip(s) : NULL;
        char tcap[768] = "";
        cu_chart *tc = tip ? tilt_chart(r, s, tip, tcap, sizeof tcap, err) : NULL;
        if (tip && !tc && err->status)
            return err->status;
        if (want[CH_ACCEL] && ss.a_g) {
            if ((st = accel_chart(r, s, &ss, tend, tc, tcap, err)))
                return st;
        } else if (tc) {
            char nm[128];
            snprintf(nm, sizeof nm, "scene-%s-tilt", s->id);
            if ((st = cu_rp_figure(r, tc, 200, nm, tcap + 1, err)))
                return st;
        }
        cu_chart *fc = want[CH_FORCE] && ss.F_kN ? force_chart(r, s, &ss, tend, err) : NULL;
        if (want[CH_FORCE] && ss.F_kN && !fc)
            return err->status;
        cu_chart *pc = want[CH_PRESSURE] ? pressure_chart(r, s, &ss, tend, err) : NULL;
        if (want[CH_PRESSURE] && !pc && err->status)
            return err->status;
        char name[128], cap[3072];
        snprintf(name, sizeof name, "scene-%s-force-pressure", s->id);
        if (fc && pc) {
            snprintf(cap, sizeof cap,
                     "Scene %s: contact force on the body (left; dashed: its 3 ms clip level) and the absolute "
                     "pressure in each chamber (right).",
                     cu_rp_esc(r, s->id));
            st = cu_rp_figure_pair(r, fc, pc, 165, name, cap, err);
        } else if (fc || pc) {
            snprintf(cap, sizeof cap, "Scene %s: %s against time.", cu_rp_esc(r, s->id),
                     fc ? "contact force on the body" : "absolute chamber pressures");
            st = cu_rp_figure(r, fc ? fc : pc, 200, name, cap, err);
        }
        if (st)
            return st;
        /* penetration and energy side by side: half a page less per scene */
        char pcap[1536] = "", ecap[1024] = "";
        cu_chart *xc = want[CH_PENETRATION] && (ss.x_m || ss.c_m) ? penetration_chart(r, s, &ss, tend, pcap, sizeof pcap, err)
                                                                  : NULL;
        if (want[CH_PENETRATION] && (ss.x_m || ss.c_m) && !xc)
            return err->status;
        cu_chart *ec = want[CH_ENERGY] && cu_jv_get(s->series, "energy_J") ? energy_chart(r, s, &ss, ecap, sizeof ecap, err)
                                                                           : NULL;
        if (!ec && err->status)
            return err->status;
        if (xc && ec) {
            snprintf(cap, sizeof cap, "Left: %s Right: %s", pcap, ecap);
            snprintf(name, sizeof name, "scene-%s-penetration-energy", s->id);
            st = cu_rp_figure_pair(r, xc, ec, 175, name, cap, err);
        } else if (xc || ec) {
            snprintf(name, sizeof name, "scene-%s-%s", s->id, xc ? "penetration" : "energy");
            snprintf(cap, sizeof cap, "%s", xc ? pcap : ecap);
            cap[0] = (char)(cap[0] >= 'a' && cap[0] <= 'z' ? cap[0] - 'a' + 'A' : cap[0]);
            st = cu_rp_figure(r, xc ? xc : ec, 185, name, cap, err);
        }
        if (st)
            return st;
        if (want[CH_ENERGY] && !ec && isfinite(res(s, "energy_residual_rel"))) {
            char lv[32];
            if ((st = cu_rp_note(r, err,
                                 "Energy audit: kinetic, potential and gas energy, the work on the ambient air "
                                 "and the enthalpy vented add up to the impact energy within %s of it over the "
                                 "whole run.",
                                 cu_rp_num(lv, sizeof lv, res(s, "energy_residual_rel"), 2))))
                return st;
        }
        if (want[CH_ENVELOPE] && (st = envelope_chart(r, s, err)))
            return st;
    }
    return CU_OK;
}
