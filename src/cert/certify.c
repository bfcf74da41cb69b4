/* certify.c -- the test matrix of a case: scenes, parallel runs, fail-safe verdicts. */
#include "certify.h"
#include "progress.h"
#include "pool.h"
#include "uncert_run.h"

#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "metrics.h"

/* A duration equal to the 3 ms of the simulate summary (whose error bars errest gives). */
#define CLIP3MS_S 3e-3
#define SAME_T_TOL 1e-12

const char *cu_verdict_name(cu_verdict v)
{
    switch (v) {
    case CU_VERDICT_PASS: return "PASS";
    case CU_VERDICT_FAIL: return "FAIL";
    case CU_VERDICT_INCONCLUSIVE: return "INCONCLUSIVE";
    case CU_VERDICT_NA: return "n/a";
    }
    return "unknown";
}

cu_verdict cu_verdict_rule(double margin, double error, double k)
{
    /* a non-finite figure decides nothing: an infinite margin is no PASS (nor FAIL) */
    if (!isfinite(margin) || isnan(error) || !isfinite(error) || error < 0 || !(k >= 1.0) || !isfinite(k))
        return CU_VERDICT_INCONCLUSIVE;
    double band = k * error;
    if (margin > band)
        return CU_VERDICT_PASS;
    if (margin < -band)
        return CU_VERDICT_FAIL;
    return CU_VERDICT_INCONCLUSIVE;
}

static void set_text(char *buf, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void set_text(char *buf, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, size, fmt, ap);
    va_end(ap);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- matrix ----------------------------------------------------------------------------- */

static void drop_text(char *buf, size_t size, const cu_std_load *L)
{
    if (L->drop_kind == CU_DROP_HEIGHT)
        snprintf(buf, size, "from %.6g m", L->drop.value);
    else if (L->drop_kind == CU_DROP_HEIGHT_ABOVE_TOP)
        snprintf(buf, size, "falling %.6g m", L->drop.value);
    else
        snprintf(buf, size, "at %.6g m/s", L->drop.value);
}

static cu_status build_scene(const cu_case *cs, int li, int pi, int ii, cu_cert_scene *sc, cu_error *err)
{
    const cu_standard *s = cs->std;
    const cu_std_load *L = &s->loads[li];
    const cu_std_position *P = &s->positions[pi];
    const cu_std_impactor *I = &s->impactors[ii];
    sc->load = li;
    sc->position = pi;
    sc->impactor = ii;
    set_text(sc->id, sizeof sc->id, "%s-%s-%s", L->name, P->name, I->name);
    cu_position_describe(&P->pos, sc->position_text, sizeof sc->position_text);

    cu_scene *x = &sc->scene;
    memset(x, 0, sizeof *x);
    char dt[64];
    drop_text(dt, sizeof dt, L);
    set_text(x->name, sizeof x->name, "%.6g kg %s, %s, %s", L->mass.value, dt, sc->position_text, I->name);
    snprintf(x->cushion_path, sizeof x->cushion_path, "%s", cs->cushion_path);
    x->cushion = cs->cushion;
    x->ambient = cs->ambient;
    x->impactor = I->imp;
    x->impactor.mass_kg = L->mass.value;
    if (cu_position_resolve(&P->pos, &cs->cushion, &x->pos_x_m, &x->pos_y_m))
        return cu_error_set(err, CU_EINPUT, s->path, P->prov.line, P->prov.column, "standard.matrix.positions",
                            "position '%s' is not on the landing area", P->name);
    x->drop_kind = L->drop_kind;
    x->drop_value = L->drop.value;
    x->impact_velocity_m_s = cu_drop_impact_velocity(L->drop_kind, L->drop.value, cs->cushion.height_m,
                                                     cs->ambient.gravity_m_s2);
    if (!(x->impact_velocity_m_s > 0) || !isfinite(x->impact_velocity_m_s))
        return cu_error_set(err, CU_EINPUT, s->path, L->drop.prov.line, L->drop.prov.column, "standard.matrix",
                            "load '%s' gives no impact speed on this cushion", L->name);
    x->horizontal_velocity_m_s = s->horizontal_velocity.value;
    x->ground_slope_rad = s->ground_slope.value;
    x->ground_friction = s->ground_friction.value;
    x->solver = cs->solver;
    x->outputs = CU_OUT_SUMMARY | CU_OUT_TIMESERIES;

    cu_vent_query q = {x->impactor.mass_kg, x->impact_velocity_m_s, x->horizontal_velocity_m_s, x->pos_x_m,
                       x->pos_y_m, &x->impactor, &x->cushion, &x->ambient};
    return cu_vent_policy_area(&cs->vents, &q, &x->vent_area_m2, err);
}

static void decide_declared(const cu_case *cs, cu_certification *cert)
{
    const cu_standard *s = cs->std;
    const cu_cushion *c = &cs->cushion;
    cert->n_declared_fail = 0;
    for (int i = 0; i < s->n_declared; i++) {
        const cu_std_declared *d = &s->declared[i];
        cu_cert_declared *r = &cert->declared[i];
        memset(r, 0, sizeof *r);
        switch (d->quantity) {
        case CU_DECL_CUSHION_MASS: r->value = c->mass_kg; snprintf(r->unit, sizeof r->unit, "kg"); break;
        case CU_DECL_LANDING_WIDTH: r->value = c->width_m; snprintf(r->unit, sizeof r->unit, "m"); break;
        case CU_DECL_LANDING_LENGTH: r->value = c->length_m; snprintf(r->unit, sizeof r->unit, "m"); break;
        case CU_DECL_LANDING_AREA: r->value = c->width_m * c->length_m; snprintf(r->unit, sizeof r->unit, "m^2"); break;
        case CU_DECL_HEIGHT: r->value = c->height_m; snprintf(r->unit, sizeof r->unit, "m"); break;
        }
        r->margin_min = d->has_min ? r->value - d->min.value : NAN;
        r->margin_max = d->has_max ? d->max.value - r->value : NAN;
        double rel_min = d->has_min && d->min.value > 0 ? r->margin_min / d->min.value : (d->has_min ? r->margin_min : INFINITY);
        double rel_max = d->has_max && d->max.value > 0 ? r->margin_max / d->max.value : (d->has_max ? r->margin_max : INFINITY);
        r->margin_rel = fmin(rel_min, rel_max);
        /* declared data are exact: no error bar; a value equal to its bound is within it */
        int ok = (!d->has_min || r->margin_min >= 0) && (!d->has_max || r->margin_max >= 0);
        r->verdict = ok ? CU_VERDICT_PASS : CU_VERDICT_FAIL;
        if (!ok)
            cert->n_declared_fail++;
    }
}

cu_status cu_certify_prepare(const cu_case *cs, cu_certification *cert, cu_error *err)
{
    memset(cert, 0, sizeof *cert);
    cert->cs = cs;
    const cu_standard *s = cs->std;
    size_t n = 0;
    for (int l = 0; l < s->n_loads; l++)
        for (int p = 0; p < s->n_positions; p++)
            for (int i = 0; i < s->n_impactors; i++)
                n += cs->use_load[l] && cs->use_position[p] && cs->use_impactor[i];
    if (n == 0)
        return cu_error_set(err, CU_EINPUT, cs->path, 0, 0, NULL, "empty matrix: no scene to run");
    cert->scenes = calloc(n, sizeof *cert->scenes);
    if (!cert->scenes)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (%zu scenes)", n);
    size_t k = 0;
    for (int l = 0; l < s->n_loads; l++)
        for (int p = 0; p < s->n_positions; p++)
            for (int i = 0; i < s->n_impactors; i++) {
                if (!(cs->use_load[l] && cs->use_position[p] && cs->use_impactor[i]))
                    continue;
                cu_cert_scene *sc = &cert->scenes[k];
                sc->index = k;
                cert->n_scenes = ++k;
                cu_status st = build_scene(cs, l, p, i, sc, err);
                if (st)
                    return st;
            }
    decide_declared(cs, cert);
    return CU_OK;
}

void cu_cert_scene_release(cu_cert_scene *sc)
{
    cu_series_free(&sc->series);
    free(sc->series_text);
    sc->series_text = NULL;
    sc->series_text_len = 0;
    free(sc->clip_cont);
    free(sc->clip_cum);
    sc->clip_cont = sc->clip_cum = NULL;
}

void cu_certification_free(cu_certification *cert)
{
    if (!cert)
        return;
    for (size_t i = 0; i < cert->n_scenes; i++)
        cu_cert_scene_release(&cert->scenes[i]);
    cu_unc_result_free(cert->unc);
    free(cert->unc);
    cert->unc = NULL;
    free(cert->scenes);
    cert->scenes = NULL;
    cert->n_scenes = 0;
}

/* ---- decision ------------------------------------------------------------------------- */

static double clip_error_at(const cu_standard *std, const cu_sim_errors *e, double curve_err)
{
    if (fabs(std->clip_duration.value - CLIP3MS_S) <= SAME_T_TOL)
        return std->clip_kind == CU_CLIP_CONTINUOUS ? e->clip3ms_accel_g : e->clip3ms_cumulative_accel_g;
    return curve_err;
}

/* The clearance left at rest (the stroke the body may use): scale of the clearance margin. */
static double clearance_at_rest(const cu_cushion *c)
{
    return c->height_m - (c->n_chambers + 1) * c->fabric_thickness_m;
}

static void decide_check(const cu_standard *std, const cu_std_limit *l, cu_cert_scene *sc, cu_cert_check *ck,
                         double curve_err)
{
    const cu_sim_result *r = &sc->res;
    const cu_sim_errors *e = &sc->errs;
    memset(ck, 0, sizeof *ck);
    ck->applicable = 1;
    ck->at_T_s = NAN;
    ck->limit = l->value;
    ck->figure = ck->error = ck->margin = ck->margin_rel = NAN;
    if (!sc->finished) {
        ck->verdict = CU_VERDICT_INCONCLUSIVE;
        set_text(ck->note, sizeof ck->note, "no result: the run did not finish");
        return;
    }
    double scale = fabs(l->value);
    int forced = 0;
    switch (l->kind) {
    case CU_LIM_CLIP:
        ck->figure = sc->clip_figure;
        ck->error = clip_error_at(std, e, curve_err);
        if (isnan(ck->figure))
            set_text(ck->note, sizeof ck->note, "no clip level: the signal is shorter than %.6g ms",
                     std->clip_duration.value * 1e3);
        break;
    case CU_LIM_ENVELOPE: {
        int c = l->curve;
        ck->error = curve_err;
        if (c < 0 || !sc->env_ok[c]) {
            set_text(ck->note, sizeof ck->note, "no clip-curve duration inside the curve's range");
            ck->verdict = CU_VERDICT_INCONCLUSIVE;
            return;
        }
        const cu_envelope_result *v = &sc->env[c];
        ck->figure = v->level_at_min;
        ck->limit = v->limit_at_min;
        ck->margin = v->min_margin;
        ck->margin_rel = v->min_margin_rel;
        ck->at_T_s = v->min_margin_T_s;
        if (v->uncovered)
            set_text(ck->note, sizeof ck->note,
                     "%zu durations longer than the simulated impact not checked (the impact is over)",
                     v->uncovered);
        else if (!v->exact)
            set_text(ck->note, sizeof ck->note, "falling linear piece: checked at the grid durations");
        ck->verdict = cu_verdict_rule(ck->margin, ck->error, std->error_factor.value);
        return;
    }
    case CU_LIM_HIC15:
        ck->figure = r->has_hic ? r->hic15 : NAN;
        ck->error = e->hic15;
        break;
    case CU_LIM_HIC36:
        ck->figure = r->has_hic ? r->hic36 : NAN;
        ck->error = e->hic36;
        break;
    case CU_LIM_CLEARANCE:
        ck->figure = r->min_clearance_m;
        ck->error = e->min_clearance_m;
        if (!(scale > 0))
            scale = clearance_at_rest(&sc->scene.cushion);
        if (r->ground_contact) {
            /* the body reached the ground: the clearance is 0, whatever rounding says */
            ck->figure = 0.0;
            set_text(ck->note, sizeof ck->note, "ground contact at t = %.4f s with %.3g m/s", r->ground_contact_time_s,
                     r->ground_contact_velocity_m_s);
            ck->verdict = e->consistent ? CU_VERDICT_FAIL : CU_VERDICT_INCONCLUSIVE;
            forced = 1;
        }
        break;
    case CU_LIM_STABILITY:
        if (!r->tip.applicable) {
            ck->applicable = 0;
            ck->verdict = CU_VERDICT_NA;
            set_text(ck->note, sizeof ck->note,
                     "not applicable: central impact on level ground without horizontal speed cannot tip");
            return;
        }
        ck->figure = r->tip.min_margin;
        ck->error = e->min_stability_margin;
        if (!(scale > 0))
            scale = 1.0; /* the margin is already relative: 1 = no overturning load */
        if (r->tip.tipped)
            set_text(ck->note, sizeof ck->note, "tipped at t = %.4f s", r->tip.tip_time_s);
        break;
    }
    ck->margin = l->lower ? ck->figure - ck->limit : ck->limit - ck->figure;
    ck->margin_rel = scale > 0 ? ck->margin / scale : NAN;
    if (!forced)
        ck->verdict = cu_verdict_rule(ck->margin, ck->error, std->error_factor.value);
    /* the stability margin is a rigid body's: where the walls wrinkle the cushion no longer keeps
     * its shape and nothing backs a PASS (docs/model.md Sec. 11.4) */
    if (l->kind == CU_LIM_STABILITY && ck->verdict == CU_VERDICT_PASS && r->tip.min_wall_margin < 0.0) {
        ck->verdict = CU_VERDICT_INCONCLUSIVE;
        set_text(ck->note, sizeof ck->note, "side walls wrinkle at t = %.4f s (wall margin %.3g): not a rigid body",
                 r->tip.t_min_wall_margin_s, r->tip.min_wall_margin);
    }
}

static double rel_or_worst(double r)
{
    return isnan(r) ? -INFINITY : r;
}

void cu_certify_decide_scene(const cu_standard *std, cu_cert_scene *sc)
{
    const cu_sim_result *r = &sc->res;
    const cu_sim_errors *e = &sc->errs;
    sc->finished = sc->sim_status == CU_OK && r->end != CU_END_MAX_TIME;
    sc->consistent = sc->finished && e->consistent;
    sc->energy_ok = sc->finished && isfinite(r->energy_residual_rel) &&
                    r->energy_residual_rel <= std->energy_residual_max.value;
    /* the clip curve's error bar: errest's bar on every level of the curve, not below the largest
     * of the acceleration figures' bars (docs/certify.md) */
    double curve_err = cu_sim_errors_curve(e);
    for (int i = 0; i < std->n_limits; i++)
        decide_check(std, &std->limits[i], sc, &sc->check[i], curve_err);

    sc->governing = -1;
    sc->reason[0] = '\0';
    if (!sc->finished) {
        sc->verdict = CU_VERDICT_INCONCLUSIVE;
        if (sc->sim_status != CU_OK) {
            set_text(sc->governing_text, sizeof sc->governing_text, "numerics: run failed");
            set_text(sc->reason, sizeof sc->reason, "the run did not finish: %s", sc->sim_message);
        } else {
            set_text(sc->governing_text, sizeof sc->governing_text, "numerics: max_time");
            set_text(sc->reason, sizeof sc->reason,
                     "the impact had not ended at solver.max_time = %.6g s (no result)", r->duration_s);
        }
        return;
    }
    if (!sc->consistent) {
        sc->verdict = CU_VERDICT_INCONCLUSIVE;
        set_text(sc->governing_text, sizeof sc->governing_text, "numerics: check run");
        if (!e->tol_refined && sc->finished)
            set_text(sc->reason, sizeof sc->reason,
                     "the check run's tolerance %.3g is not 10x finer than the run's %.3g (the floor of 1e-13): "
                     "no error bar can be given", e->ref_rtol, r->run.rtol);
        else if (!e->cap_refined && sc->finished)
            set_text(sc->reason, sizeof sc->reason,
                     "the check run's step cap %.3g ms is not half the run's %.3g ms: no error bar can be given",
                     1e3 * e->check_max_step_s, 1e3 * e->run_max_step_s);
        else
            set_text(sc->reason, sizeof sc->reason,
                     "the check run at rtol %.3g ended differently (or failed): no error bar can be given",
                     e->ref_rtol);
        return;
    }
    if (!sc->energy_ok) {
        sc->verdict = CU_VERDICT_INCONCLUSIVE;
        set_text(sc->governing_text, sizeof sc->governing_text, "numerics: energy audit");
        set_text(sc->reason, sizeof sc->reason, "energy audit residual %.3g exceeds the standard's %.3g",
                 r->energy_residual_rel, std->energy_residual_max.value);
        return;
    }
    int n_fail = 0, n_inc = 0, n_dec = 0;
    for (int i = 0; i < std->n_limits; i++) {
        const cu_cert_check *ck = &sc->check[i];
        if (!cu_std_limit_decides(&std->limits[i]) || !ck->applicable)
            continue;
        n_dec++;
        n_fail += ck->verdict == CU_VERDICT_FAIL;
        n_inc += ck->verdict == CU_VERDICT_INCONCLUSIVE;
    }
    sc->verdict = n_fail ? CU_VERDICT_FAIL : n_inc ? CU_VERDICT_INCONCLUSIVE : CU_VERDICT_PASS;
    double best = INFINITY;
    for (int i = 0; i < std->n_limits; i++) {
        const cu_cert_check *ck = &sc->check[i];
        if (!cu_std_limit_decides(&std->limits[i]) || !ck->applicable || ck->verdict != sc->verdict)
            continue;
        /* ties (a clip limit and the step curve it implies) go to the first in the standard's order */
        double m = rel_or_worst(ck->margin_rel);
        if (sc->governing < 0 || m < best - 1e-9 * fabs(best)) {
            best = m;
            sc->governing = i;
        }
    }
    if (sc->governing < 0) {
        set_text(sc->governing_text, sizeof sc->governing_text, "none");
        set_text(sc->reason, sizeof sc->reason, "the standard has no deciding criterion for this scene");
        return;
    }
    const cu_std_limit *l = &std->limits[sc->governing];
    const cu_cert_check *ck = &sc->check[sc->governing];
    set_text(sc->governing_text, sizeof sc->governing_text, "%s", l->id);
    const char *u = l->unit;
    if (sc->verdict == CU_VERDICT_PASS)
        set_text(sc->reason, sizeof sc->reason,
                 "all %d deciding checks hold; closest: %s, margin %.4g %s (%.3g %%) > error %.2g %s", n_dec, l->id,
                 ck->margin, u, 100.0 * ck->margin_rel, ck->error, u);
    else if (sc->verdict == CU_VERDICT_FAIL)
        set_text(sc->reason, sizeof sc->reason, "%s violated: %.6g %s against %s %.6g %s (by %.4g %s, error %.2g %s)%s%s",
                 l->id, ck->figure, u, l->lower ? ">=" : "<=", ck->limit, u, -ck->margin, u, ck->error, u,
                 ck->note[0] ? "; " : "", ck->note);
    else
        set_text(sc->reason, sizeof sc->reason, "%s: margin %.4g %s is within the error %.2g %s%s%s", l->id, ck->margin,
                 u, ck->error, u, ck->note[0] ? "; " : "", ck->note);
}

void cu_certify_overall(cu_certification *cert)
{
    cert->n_pass = cert->n_fail = cert->n_inconclusive = 0;
    for (size_t i = 0; i < cert->n_scenes; i++) {
        cu_verdict v = cert->scenes[i].verdict;
        cert->n_pass += v == CU_VERDICT_PASS;
        cert->n_fail += v == CU_VERDICT_FAIL;
        cert->n_inconclusive += v == CU_VERDICT_INCONCLUSIVE || v == CU_VERDICT_NA;
    }
    if (cert->n_fail || cert->n_declared_fail)
        cert->overall = CU_VERDICT_FAIL;
    else if (cert->n_inconclusive || cert->n_scenes == 0)
        cert->overall = CU_VERDICT_INCONCLUSIVE;
    else
        cert->overall = CU_VERDICT_PASS;
}

/* ---- one scene ------------------------------------------------------------------------ */

static void run_once(const cu_standard *std, cu_cert_scene *sc, cu_metrics_ws *ws)
{
    cu_error e;
    cu_error_clear(&e);
    cu_sim_opts o = {CU_SIM_HIC | CU_SIM_SERIES, 0.0};
    memset(&sc->series, 0, sizeof sc->series);
    sc->clip_figure = NAN;
    /* a parameter variation's load factor lies near its nominal scene's: +-1 % first */
    sc->sim_status = cu_simulate_with_errors_hint(&sc->scene, &o, sc->tip_lf_hint, 1e-2, &sc->res, &sc->series,
                                                  &sc->errs, &e);
    if (sc->sim_status != CU_OK) {
        cu_error_format(&e, sc->sim_message, sizeof sc->sim_message);
        cu_series_free(&sc->series);
    } else {
        cu_signal sig = {sc->series.t_s, sc->series.accel_g, sc->series.n};
        size_t ng = std->n_grid;
        if (ng) {
            sc->clip_cont = malloc(ng * sizeof(double));
            sc->clip_cum = malloc(ng * sizeof(double));
            int ok = sc->clip_cont && sc->clip_cum &&
                     cu_clip_curve(&sig, std->grid_s, ng, sc->clip_cont, sc->clip_cum) == CU_OK;
            for (size_t k = 0; !ok && sc->clip_cont && sc->clip_cum && k < ng; k++)
                sc->clip_cont[k] = sc->clip_cum[k] = NAN;
            const double *clip = std->envelope_clip_kind == CU_CLIP_CONTINUOUS ? sc->clip_cont : sc->clip_cum;
            for (int c = 0; c < std->n_curves; c++) {
                cu_error e2;
                cu_error_clear(&e2);
                sc->env_ok[c] = ok && cu_envelope_check(&std->curves[c].curve, std->grid_s, clip, ng, &sc->env[c],
                                                        &e2) == CU_OK;
            }
        }
        if (std->has_clip) {
            double T = std->clip_duration.value, lvl = NAN;
            cu_status st;
            if (std->clip_kind == CU_CLIP_CONTINUOUS)
                st = ws ? cu_metric_clip_continuous_ws(ws, &sig, T, &lvl, NULL) : cu_metric_clip_continuous(&sig, T, &lvl, NULL);
            else
                st = ws ? cu_metric_clip_cumulative_ws(ws, &sig, T, &lvl) : cu_metric_clip_cumulative(&sig, T, &lvl);
            sc->clip_figure = st == CU_OK ? lvl : NAN;
        }
    }
    cu_certify_decide_scene(std, sc);
    sc->cpu_s = sc->sim_status == CU_OK ? sc->res.run.cpu_s + sc->errs.cpu_s : NAN;
}

/* A run whose energy audit fails, or whose check run ends differently, says nothing either way:
 * its figures are not trusted, however they look.  That doubt is numerical, and more accuracy
 * settles it: the scene is run once more at rtol / CU_CERT_REFINE_FACTOR (with its own check
 * run, one level finer again), and the verdict is that run's -- INCONCLUSIVE still when the doubt
 * stays.  The energy residual falls with the tolerance (1.3e-6 at rtol 1e-8, 4.3e-9 at 1e-10 on
 * an SP 16 wall impact of the uncertainty study); the figures of the first run are not used.
 * Not below CU_CERT_REFINE_MIN_RTOL, where the check run would ask for less than the floating
 * point can give. */
void cu_certify_run_scene(const cu_standard *std, cu_cert_scene *sc, cu_metrics_ws *ws)
{
    double t0 = now_s();
    sc->refined_from_rtol = 0.0;
    sc->refine_cause[0] = '\0';
    run_once(std, sc, ws);
    double rtol = sc->scene.solver.rtol;
    if (sc->verdict == CU_VERDICT_INCONCLUSIVE && sc->finished && (!sc->consistent || !sc->energy_ok) &&
        rtol / CU_CERT_REFINE_FACTOR >= CU_CERT_REFINE_MIN_RTOL) {
        double cpu_first = sc->cpu_s;
        set_text(sc->refine_cause, sizeof sc->refine_cause, "%s",
                 !sc->consistent ? "its check run ended differently" : "its energy audit failed");
        cu_cert_scene_release(sc);
        /* finer, and with the step cap a loose tolerance would widen held at the default tolerance's
         * (solver.h): the energy audit's 1e-6 policy is what the unwidened cap was tuned for, and
         * at a widened one the re-run at rtol/100 kept failing it (SP 16 certify at rtol 1e-3: 20
         * of 24 scenes INCONCLUSIVE on the energy audit, 6 with the cap held) */
        int cap_auto = sc->scene.solver.max_step_auto;
        sc->scene.solver.rtol = rtol / CU_CERT_REFINE_FACTOR;
        sc->scene.solver.max_step_auto = 0;
        run_once(std, sc, ws);
        /* the scene keeps the case's tolerance: an uncertainty study copies it for its points,
         * which are re-run on doubt themselves, not all at the finer tolerance */
        sc->scene.solver.rtol = rtol;
        sc->scene.solver.max_step_auto = cap_auto;
        sc->refined_from_rtol = rtol;
        sc->cpu_s += cpu_first;
        size_t k = strlen(sc->reason);
        if (k + 1 < sizeof sc->reason)
            snprintf(sc->reason + k, sizeof sc->reason - k, " (re-run at rtol %.3g: at %.3g %s)",
                     rtol / CU_CERT_REFINE_FACTOR, rtol, sc->refine_cause);
    }
    sc->wall_s = now_s() - t0;
}

static void *ws_init(void *ctx, int *fail)
{
    (void)ctx;
    (void)fail;
    return cu_metrics_ws_alloc(); /* NULL: the allocating variants are used */
}

static int ws_run(void *ctx, void *ws, size_t i)
{
    cu_certification *cert = ctx;
    cu_cert_scene *sc = &cert->scenes[i];
    cu_certify_run_scene(cert->cs->std, sc, ws);
    if (cert->after_scene)
        (void)cert->after_scene(sc);
    cu_progress_add(cert->progress, 1);
    return 0;
}

static void ws_fini(void *ctx, void *ws)
{
    (void)ctx;
    cu_metrics_ws_free(ws);
}

cu_status cu_certify_run(cu_certification *cert, int jobs, cu_error *err)
{
    if (jobs < 1)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "--jobs must be at least 1, got %d", jobs);
    if ((size_t)jobs > cert->n_scenes)
        jobs = (int)cert->n_scenes;
    if (jobs < 1)
        jobs = 1;
    double t0 = now_s();
    static const cu_pool_fns fns = {ws_init, ws_run, ws_fini};
    cu_progress_begin(cert->progress, "certify", cert->n_scenes);
    cu_pool_stats ps;
    cu_status st = cu_pool_run_stats(cert->n_scenes, jobs, &fns, cert, &ps, err);
    cu_progress_end(cert->progress);
    cert->jobs = ps.used;
    cert->pool_cpu_max_s = ps.cpu_max_s;
    cert->pool_cpu_caller_s = ps.cpu_caller_s;
    if (st)
        return st;
    cert->wall_s = now_s() - t0;
    cu_certify_overall(cert);
    return CU_OK;
}
