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

/* The contact force per g of acceleration (N) when the series' force is the acceleration times
 * one constant, as it is when the acceleration is the contact force over the body's weight:
 * then a second scale on the acceleration chart shows the force exactly and the force needs
 * no chart of its own.  0 when the two are not proportional (or there is no force). */
static double force_per_g(const scene_series *ss)
{
    if (!ss->F_kN || !ss->a_g)
        return 0;
    double fa = 0, aa = 0, big = 0;
    for (size_t i = 0; i < ss->n; i++) {
        fa += ss->F_kN[i] * ss->a_g[i];
        aa += ss->a_g[i] * ss->a_g[i];
        big = fmax(big, fabs(ss->F_kN[i]));
    }
    if (!(aa > 0) || !(big > 0))
        return 0;
    double k = fa / aa; /* kN per g, least squares */
    for (size_t i = 0; i < ss->n; i++)
        if (!(fabs(ss->F_kN[i] - k * ss->a_g[i]) <= 1e-6 * big))
            return 0;
    return k > 0 ? k * 1e3 : 0;
}

/* The acceleration chart and its caption (cap); with force_N_per_g > 0 its right-hand scale
 * reads the contact force.  NULL on failure (err). */
static cu_chart *accel_chart(cu_rp *r, const cu_rp_scene *s, const scene_series *ss, double tend, double force_N_per_g,
                             char *cap, size_t capsz, cu_error *err)
{
    cu_chart *c = cu_rp_chart(r, err);
    if (!c)
        return NULL;
    cu_status st;
    char buf[512];
    snprintf(buf, sizeof buf, "Body acceleration, %s", s->name);
    if ((st = cu_chart_title(c, buf, err)) || (st = cu_chart_axis(c, CU_AXIS_X, "Time t", "ms", 0, err)) ||
        (st = cu_chart_axis(c, CU_AXIS_Y, "Acceleration a", "g", 0, err)) ||
        (st = cu_chart_axis_range(c, CU_AXIS_X, 0, tend, err)) ||
        (st = cu_chart_line(c, "simulated", ss->t_ms, ss->a_g, ss->n, NULL, err)))
        return NULL;
    if (force_N_per_g > 0 && cu_chart_axis_y2(c, "Contact force F", "kN", force_N_per_g * 1e-3, err))
        return NULL;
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
            return NULL;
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
                return NULL;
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
        double fclip = res(s, "clip3ms_force_N");
        if (force_N_per_g > 0 && isfinite(fclip) && fabs(s->clip_duration_s - 3e-3) < 1e-9) {
            /* the force's own 3 ms clip as the results computed it, printed as its chart did */
            size_t l = strlen(buf);
            char fk[32];
            snprintf(buf + l, sizeof buf - l, " (%s kN)", cu_rp_num(fk, sizeof fk, fclip * 1e-3, 3));
        }
        snprintf(win, sizeof win, "%s ms window", dur);
        if ((st = cu_chart_hline(c, level, buf, CU_REF_GUIDE, err)) ||
            (st = cu_chart_xspan(c, t0 * 1e3, (t0 + s->clip_duration_s) * 1e3, win, err)))
            return NULL;
    }
    if (isfinite(h1) && isfinite(h2) && h2 > h1) {
        if ((st = cu_chart_vline(c, h1 * 1e3, NULL, CU_REF_GUIDE, err)) ||
            (st = cu_chart_vline(c, h2 * 1e3, "HIC15 window", CU_REF_GUIDE, err)))
            return NULL;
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
        return NULL;
    char h15[32] = "";
    if (isfinite(res(s, "hic15")))
        snprintf(h15, sizeof h15, " (HIC15 = %s)", cu_rp_num(lv, sizeof lv, res(s, "hic15"), 3));
    snprintf(cap, capsz,
             "resultant body acceleration of scene %s%s with the clip limits of the standard (dash-dot); shaded: "
             "the window of the continuous %s ms clip (dashed: its level); between the vertical dashed lines: the "
             "HIC15 window%s.%s%s",
             cu_rp_esc(r, s->id),
             force_N_per_g > 0 ? " (right-hand scale: the contact force, the same curve in kN)" : "", dur, h15,
             violated ? " <b>Red: where the acceleration exceeds a limit the scene fails</b>, the time above it "
                        "shaded."
                      : "",
             located ? " The windows were located on the plotted (decimated) series." : "");
    return c;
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
    /* short names: a third of the page wide, the caption says below what and above what */
    if (ss->x_m && (st = cu_chart_line(c, "penetration", ss->t_ms, ss->x_m, ss->n, NULL, err)))
        return NULL;
    if (ss->c_m && (st = cu_chart_line(c, "clearance", ss->t_ms, ss->c_m, ss->n, NULL, err)))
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
             "penetration of the body's lowest point below the undeformed top sheet and its clearance above the "
             "ground (the line at 0): maximum penetration %s m, minimum clearance %s m%s.", cu_rp_num(lv, sizeof lv, res(s, "max_penetration_m"), 3),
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
             " the cushion's tilt about the base edge nearest the impact (rigid body, docs/model.md Sec. 11) until "
             "it is back on its base or has fallen: largest tilt %s deg, stability margin %s (a factor %s on the "
             "destabilising actions tips it)%s%s.",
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
static cu_status describe(cu_rp *r, const cu_rp_scene *s, int energy, cu_error *err)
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
    /* the energy audit in a sentence here when it has no chart: the numerics section tabulates it */
    char audit[160] = "", lv[32];
    if (energy && isfinite(res(s, "energy_residual_rel")))
        snprintf(audit, sizeof audit, " The energy audit closes within %s of the impact energy.",
                 cu_rp_num(lv, sizeof lv, res(s, "energy_residual_rel"), 2));
    return cu_rp_para(r, err, "%s.%s%s%s", what, tail, verdict, audit);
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

/* a no-break space: one word with what it joins (textbreak.h) */
#define NBSP "\xc2\xa0"

static cu_status criteria_table(cu_rp *r, const cu_rp_scene *s, cu_error *err)
{
    if (s->ncrit == 0)
        return figures_table(r, s, err);
    cu_table *t = cu_rp_table(r, 8, err);
    if (!t)
        return err->status;
    cu_status st;
    /* widths in points of the body width (482 pt) at 7 pt type and the compact padding: the
     * numbers as wide as eight monospaced characters ("0.6382 m", "+100.0 %"), the role as
     * "informative", the verdict as "INCONCLUSIVE" in bold, and the rest to the criterion's name,
     * so that most names take one line and the table leaves its page room for the charts */
    if ((st = cu_table_column(t, 0, "Criterion", 175, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Value", 40, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 2, "Error", 36, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 3, "Limit", 40, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 4, "Margin", 40, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 5, "Rel.", 40, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 6, "Role", 46, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 7, "Verdict", 65, CU_ALIGN_CENTER, 0, err)))
        return st;
    cu_table_font_size(t, 7.0);
    cu_table_compact(t, 1);
    for (int k = 0; k < s->ncrit; k++) {
        const cu_rp_crit *c = &s->crit[k];
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        char v[64], e[64], lim[64], m[96], rel[32], m1[160], rel1[64];
        cu_rp_num(v, sizeof v, c->value, 4);
        cu_rp_num(e, sizeof e, c->error, 2);
        cu_rp_num(lim, sizeof lim, c->limit, 3);
        cu_rp_margin_abs(m1, sizeof m1, c);
        cu_rp_margin_rel(rel1, sizeof rel1, c);
        cu_rp_glue(m, sizeof m, m1);
        cu_rp_glue(rel, sizeof rel, rel1);
        const char *u = c->unit, *sp = *c->unit ? NBSP : "";
        if ((st = cu_table_set(t, row, 0, c->name, err)) ||
            (st = cu_table_setf(t, row, 1, err, "%s%s%s", v, isfinite(c->value) ? sp : "", isfinite(c->value) ? u : "")) ||
            (st = cu_table_set(t, row, 2, e, err)))
            return st;
        if (isfinite(c->limit))
            st = cu_table_setf(t, row, 3, err, "%s" NBSP "%s%s%s", c->is_min ? "\xe2\x89\xa5" : "\xe2\x89\xa4", lim, sp, u);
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
    snprintf(cap, sizeof cap, "Criteria of scene %s: figure, numerical error, limit, margin (positive: safe side)",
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
/* The clip curve of scene s against the limit curves, or with s NULL the limit curves alone:
 * the key drawn once before the scenes, its legend naming every curve.  key is the figure
 * number of that key (> 0: the scene's chart leaves the names to it), 0 when there is none (the
 * scene's chart names the curves itself). */
static cu_chart *envelope_chart(cu_rp *r, const cu_rp_scene *s, int key, char *cap, size_t capsz, cu_error *err)
{
    const cu_jval *cc = s ? cu_jv_get(s->obj, "clip_curve") : NULL;
    size_t ng, nc, nq;
    double *T = cu_rp_numbers(r, cu_jv_get(r->R, "clip_grid_s"), &ng);
    if (!T)
        T = cu_rp_numbers(r, cu_jv_path(r->R, "standard.clip_grid_s"), &ng);
    double *cont = cu_rp_numbers(r, cu_jv_get(cc, "continuous_g"), &nc);
    double *cum = cu_rp_numbers(r, cu_jv_get(cc, "cumulative_g"), &nq);
    const cu_jval *curves = cu_jv_get(r->R, "limit_curves");
    if (!T || ng < 2 || cu_jv_size(curves) == 0 || (s && (!cont || nc != ng)))
        return NULL;
    cu_chart *c = cu_rp_chart(r, err);
    if (!c)
        return NULL;
    cu_status st;
    char buf[512];
    if (s)
        snprintf(buf, sizeof buf, "Clip curve and limit curves, %s", s->name);
    else
        snprintf(buf, sizeof buf, "Limit curves of the standard");
    /* the duration axis is logarithmic: the grid's T = 0 (the peak) stays off it */
    size_t k0 = 0;
    while (k0 < ng && !(T[k0] > 0))
        k0++;
    if (ng - k0 < 2)
        return NULL;
    cum = cum && nq == ng ? cum + k0 : NULL;
    T += k0;
    cont = cont ? cont + k0 : NULL;
    ng -= k0;
    nq = ng;
    double *Tms = cu_rp_alloc(r, ng * sizeof *Tms, err);
    if (!Tms)
        return NULL;
    for (size_t i = 0; i < ng; i++)
        Tms[i] = T[i] * 1e3;
    /* the axis shows the grid, and levels up to half again the highest deciding limit: the curves
     * derived from HIC climb to hundreds of g at short durations and would flatten the rest */
    double ytop = 0;
    for (size_t i = 0; i < ng && cont; i++)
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
        (st = cu_chart_axis_range(c, CU_AXIS_Y, 0, 1.5 * ytop, err)))
        return NULL;
    if (cont && (st = cu_chart_line(c, "clip curve (continuous)", Tms, cont, ng, NULL, err)))
        return NULL;
    if (cum && nq == ng && (st = cu_chart_line(c, "clip curve (cumulative)", Tms, cum, ng, NULL, err)))
        return NULL;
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
            return NULL;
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
        /* the names are the key figure's legend: in a scene's chart, a third of the page wide,
         * they would take more room than the curves (the styles are the same in both) */
        if ((st = cu_chart_line(c, s && key > 0 ? NULL : g[j].label, x, y, m, &sty, err)))
            return NULL;
    }
    cu_chart_legend(c, s && key > 0 ? CU_LEGEND_AUTO : CU_LEGEND_BELOW);
    char key_s[256];
    if (key > 0)
        snprintf(key_s, sizeof key_s, "named in Figure %d", key);
    else
        snprintf(key_s, sizeof key_s, "heavy dash-dot lines: deciding, one style per region; thin dashes: "
                                      "informative; curves with the same points share one line and one legend entry");
    if (!s) {
        snprintf(cap, capsz,
                 "The limit curves of the standard, the highest acceleration a body may be held at for a duration "
                 "T (heavy dash-dot lines: deciding, one style per region; thin dashes: informative; curves with "
                 "the same points share one line and one legend entry). Each scene's clip-curve chart draws them "
                 "in these styles; a scene holds a curve while its clip curve stays below it.");
        return c;
    }
    snprintf(cap, capsz,
             "the clip curve (the highest acceleration held for a duration T) against the limit curves of the "
             "standard (%s); the scene holds a curve while its clip curve stays below it.",
             key_s);
    return c;
}

/* One chart of a scene's figure rows, with its part of the caption and its PNG name. */
typedef struct {
    cu_chart *c;
    const char *png; /* "pressure", ...: the chart's PNG is scene-<id>-<png>.png */
    char cap[1536];
} panel;

/* Chart heights (points) of a scene's figure rows: the first row the acceleration and the clip
 * curve, the second the pressures, penetration and clearance and, where stability is checked,
 * the tilt (three charts of 151 pt, as wide as their tick labels and legends need at the charts'
 * 7.5 pt type).  Each row asks for the first height and gives up to the second (pdfdoc's flexible
 * drawings) when the scene's keep group would not fit its page otherwise: the SP 16 matrix's
 * scenes, with 12 to 13 criteria, two-line headings and five-line captions, need up to 96 pt of
 * the 105 pt the rows may give (docs/report.md, "Layout"; the tests check every scene's page).
 * Below the least heights a plot would be under 60 pt tall; a scene that needs more flows on. */
#define ROW1_PT 200.0
#define ROW1_MIN_PT 145.0
#define ROW2_PT 170.0
#define ROW2_MIN_PT 120.0

/* Panels p[0..n) as rows of at most `per` charts (the last rows balanced: 4 as 2 + 2), each row
 * one figure with one caption naming the charts from left to right. */
static cu_status panel_rows(cu_rp *r, const cu_rp_scene *s, panel *p, int n, int per, double h, double hmin,
                           cu_error *err)
{
    static const char *const POS[3][3] = {{"", "", ""}, {"Left: ", "Right: ", ""}, {"Left: ", "Middle: ", "Right: "}};
    cu_status st = CU_OK;
    for (int k = 0; k < n && !st;) {
        int left = n - k, m = left <= per ? left : left == per + 1 && per > 2 ? per - 1 : per;
        char names[CU_RP_ROW_MAX][160], cap[4800];
        const char *pn[CU_RP_ROW_MAX];
        cu_chart *row[CU_RP_ROW_MAX];
        size_t lc = 0;
        cap[0] = '\0';
        for (int j = 0; j < m; j++) {
            row[j] = p[k + j].c;
            snprintf(names[j], sizeof names[j], "scene-%s-%s", s->id, p[k + j].png);
            pn[j] = names[j];
            if (lc < sizeof cap)
                lc += (size_t)snprintf(cap + lc, sizeof cap - lc, "%s%s%s", j ? " " : "", POS[m - 1][j], p[k + j].cap);
        }
        /* a caption starts with a capital, whichever chart comes first */
        if (cap[0] >= 'a' && cap[0] <= 'z')
            cap[0] = (char)(cap[0] - 'a' + 'A');
        st = cu_rp_figure_row(r, row, pn, m, h, hmin, cap, err);
        k += m;
    }
    return st;
}

/* The figures of a scene with a time series: the acceleration (its right-hand scale the contact
 * force when the two are proportional, else a force chart of its own) and the clip curve; the
 * chamber pressures, penetration and clearance, and the tilt; the energy audit as a chart when
 * the template names it, else its residual in one sentence (the numerics section tabulates it
 * for every scene). */
static cu_status scene_figures(cu_rp *r, const cu_rp_scene *s, const scene_series *ss, double tend, const int *want,
                               int key, cu_error *err)
{
    cu_status st;
    panel p[8];
    int n1 = 0, np;
    memset(p, 0, sizeof p);
    double fpg = want[CH_FORCE] ? force_per_g(ss) : 0;
    if (want[CH_ACCEL] && ss->a_g) {
        if (!(p[n1].c = accel_chart(r, s, ss, tend, fpg, p[n1].cap, sizeof p[0].cap, err)))
            return err->status;
        p[n1++].png = "acceleration";
    } else {
        fpg = 0;
    }
    if (want[CH_ENVELOPE]) {
        if ((p[n1].c = envelope_chart(r, s, key, p[n1].cap, sizeof p[0].cap, err)))
            p[n1++].png = "envelope";
        else if (err->status)
            return err->status;
    }
    np = n1;
    if (want[CH_FORCE] && ss->F_kN && !(fpg > 0)) {
        if (!(p[np].c = force_chart(r, s, ss, tend, err)))
            return err->status;
        p[np].png = "force";
        snprintf(p[np++].cap, sizeof p[0].cap, "contact force on the body (dashed: its 3 ms clip level).");
    }
    if (want[CH_PRESSURE]) {
        if ((p[np].c = pressure_chart(r, s, ss, tend, err))) {
            p[np].png = "pressure";
            snprintf(p[np++].cap, sizeof p[0].cap,
                     "absolute pressure in each chamber while the model computed it.");
        } else if (err->status) {
            return err->status;
        }
    }
    if (want[CH_PENETRATION] && (ss->x_m || ss->c_m)) {
        if (!(p[np].c = penetration_chart(r, s, ss, tend, p[np].cap, sizeof p[0].cap, err)))
            return err->status;
        p[np++].png = "penetration";
    }
    const cu_jval *tip = want[CH_STABILITY] ? checked_tip(s) : NULL;
    if (tip) {
        char tcap[768] = "";
        if ((p[np].c = tilt_chart(r, s, tip, tcap, sizeof tcap, err))) {
            snprintf(p[np].cap, sizeof p[0].cap, "%s", tcap + 1); /* the sentence without its leading space */
            p[np++].png = "tilt";
        } else if (err->status) {
            return err->status;
        }
    }
    int energy_chart_wanted = want[CH_ENERGY] > 1 && cu_jv_get(s->series, "energy_J");
    if (energy_chart_wanted) {
        if ((p[np].c = energy_chart(r, s, ss, p[np].cap, sizeof p[0].cap, err)))
            p[np++].png = "energy";
        else if (err->status)
            return err->status;
    }
    if ((st = panel_rows(r, s, p, n1, 2, ROW1_PT, ROW1_MIN_PT, err)) ||
        (st = panel_rows(r, s, p + n1, np - n1, 3, ROW2_PT, ROW2_MIN_PT, err)))
        return st;
    return CU_OK;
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
        want[k] = 2; /* named: the energy chart only then (scene_figures) */
    }
    *present = 1;
    if ((st = cu_rp_section_start(r, title, err)))
        return st;
    if ((st = cu_rp_para(r, err,
                         "Each scene of the test matrix is one simulated drop. Times count from the first contact "
                         "of the body with the top sheet. Accelerations are in g, multiples of the standard's "
                         "gravity.")) ||
        /* the page described as the default chart set lays it out (a template's list may differ) */
        (!cu_ynode_present(&list) &&
         (st = cu_rp_para(r, err,
                         "A scene takes one page: what was dropped how and its verdict, the table of its criteria "
                         "(every figure with its numerical error, the limit and the margin), then its time "
                         "histories -- the acceleration, whose right-hand scale reads the contact force, beside "
                         "the clip curve against the limit curves of the figure below; under them the chamber "
                         "pressures, the penetration and clearance and, where the scene checks stability, the "
                         "cushion's tilt."))))
        return st;
    /* the limit curves once, named: every scene's clip-curve chart draws them in these styles */
    int key = 0;
    if (want[CH_ENVELOPE]) {
        char cap[1024];
        cu_chart *kc = envelope_chart(r, NULL, 0, cap, sizeof cap, err);
        if (!kc && err->status)
            return err->status;
        if (kc) {
            if ((st = cu_rp_figure(r, kc, 260, "limit-curves", cap, err)))
                return st;
            key = r->figures;
        }
    }
    for (int i = 0; i < r->nscenes; i++) {
        cu_rp_scene *s = &r->scenes[i];
        s->mark0 = cu_pdfdoc_mark(r->doc);
        char head[CU_RP_NAME + 80];
        snprintf(head, sizeof head, "Scene %s \xe2\x80\x94 %s", s->id, s->name);
        /* a scene is one keep group: its heading, table and figures are read on one page, and
         * two scenes share a page when both fit (pdfdoc starts a group that does not fit on a
         * new page) */
        if ((st = cu_pdfdoc_keep_begin(r->doc, err)) || (st = cu_pdfdoc_heading(r->doc, 2, head, err)) ||
            (st = describe(r, s, want[CH_ENERGY] && !(want[CH_ENERGY] > 1 && cu_jv_get(s->series, "energy_J")), err)) ||
            (st = criteria_table(r, s, err)))
            return st;
        scene_series ss;
        if ((st = load_series(r, s, &ss, err)))
            return st;
        if (ss.n == 0) {
            if ((st = cu_rp_note(r, err, "The results hold no time series of this scene; its figures are in the table.")) ||
                (st = cu_pdfdoc_keep_end(r->doc, err)))
                return st;
            s->mark1 = cu_pdfdoc_mark(r->doc);
            continue;
        }
        double tend = time_end_ms(&ss);
        if ((st = scene_figures(r, s, &ss, tend, want, key, err)) || (st = cu_pdfdoc_keep_end(r->doc, err)))
            return st;
        s->mark1 = cu_pdfdoc_mark(r->doc);
    }
    return CU_OK;
}
