/* errest.c -- numerical error bars: a check run that refines every discretisation, plus floors. */
#include "errest.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "metrics.h"
#include "solver.h"
#include "tipover.h"

/* Refinement of the check run (docs/model.md, "Numerical error"): every error source shrinks by
 * at least CU_ERR_Q_MIN = 4 in the asymptotic regime (sampling ~ dt^2, dense output ~ h^6, local
 * errors and event tolerances ~ rtol), so with the error of the check run at most half that of
 * the run, |e| <= |d| + |e|/2 gives |e| <= 2 |d|. */
#define CU_ERR_TIGHTEN 100.0
#define CU_ERR_MIN_RTOL 1e-13
/* a check run whose tolerance the floor above keeps within this factor of the run's (a run at
 * 1e-13, or auto's implicit fallback from 1e-11) does not see the tolerance's error: no bar */
#define CU_ERR_MIN_REFINE 10.0
#define CU_ERR_STEP_Q 2.0
#define CU_ERR_SAMPLE_Q 2.0
#define CU_ERR_FACTOR 2.0
/* The floor never falls below a few units of rounding of the figure. */
#define CU_ERR_ULPS (8.0 * DBL_EPSILON)
/* The check run's load-factor search starts from the run's factor +- this fraction of the search's
 * resolution (docs/model.md Sec. 11.3): a bracket just inside it, both ends checked by a run */
#define CU_ERR_TIP_HINT_REL (0.45 * CU_TIP_LAMBDA_RTOL)

void cu_sim_check_settings(const cu_scene *scene, const cu_sim_opts *opts, cu_scene *check, cu_sim_opts *check_opts)
{
    *check = *scene;
    check->solver.rtol = fmax(scene->solver.rtol / CU_ERR_TIGHTEN, CU_ERR_MIN_RTOL);
    /* the cap the run actually had (the scene's, or the pulse's time scale's if smaller, widened
     * at a loose tolerance), halved, as a hard cap (the check does not widen it again; its cap is
     * then min(this, T/50), finer still) */
    check->solver.max_step_s = cu_solver_step_cap_s(&scene->solver, scene->solver.method, scene->cushion.height_m,
                                                    scene->impact_velocity_m_s) /
                               CU_ERR_STEP_Q;
    check->solver.max_step_auto = 0;
    /* rtol / 100 costs rk8pd 100^(1/8) = 1.8x the steps, the halved cap 2x where it governs */
    check->solver.max_steps = scene->solver.max_steps * 4;
    *check_opts = opts ? *opts : (cu_sim_opts){CU_SIM_HIC, 0.0};
    double dt = check_opts->sample_interval_s > 0 ? check_opts->sample_interval_s : CU_DEFAULT_SAMPLE_S;
    check_opts->sample_interval_s = dt / CU_ERR_SAMPLE_Q;
    check_opts->what |= CU_SIM_TIP_TAIL_HALF; /* and the tip-over tail's step cap (tipover.h) */
    check_opts->what &= ~(unsigned)CU_SIM_SERIES;
}

void cu_sim_check_follow_run(const cu_scene *scene, const cu_sim_result *r, cu_scene *check)
{
    if (scene->solver.method == CU_METHOD_AUTO && r->run.stiff_switch) {
        /* The run's figures are bsimp's, at rtol/100 and half the cap with the cubic (solver.c):
         * a check left on auto could stay explicit and take rk8pd at rtol/100 with the same
         * step cap, refining neither the tolerance nor the cap that produced the figures.  The
         * check refines the implicit run itself. */
        check->solver.method = CU_METHOD_BSIMP;
        check->solver.rtol = fmax(check->solver.rtol / CU_ERR_TIGHTEN, CU_ERR_MIN_RTOL);
        /* and halves bsimp's cap, which was never widened (solver.c) */
        check->solver.max_step_s =
            cu_solver_step_cap_s(&scene->solver, CU_METHOD_BSIMP, scene->cushion.height_m, scene->impact_velocity_m_s) /
            CU_ERR_STEP_Q;
    }
}

double cu_sim_accel_error_g(double f, double f_check, const cu_sim_errors *e)
{
    if (!e->consistent || !isfinite(f) || !isfinite(f_check))
        return INFINITY;
    return CU_ERR_FACTOR * fabs(f - f_check) + e->sampling_accel_g + e->floor_accel_g;
}

static double d2(double a, double b)
{
    if (isnan(a) && isnan(b))
        return 0.0;
    if (!isfinite(a) || !isfinite(b))
        return INFINITY;
    return CU_ERR_FACTOR * fabs(a - b);
}

/* max |second difference| / 8 of a sampled signal: the linear-interpolation error of a smooth one */
static double second_diff_bound(const double *y, size_t n)
{
    double b = 0.0;
    if (y)
        for (size_t k = 1; k + 1 < n; k++) {
            double d = fabs(y[k + 1] - 2.0 * y[k] + y[k - 1]);
            if (isfinite(d) && d / 8.0 > b)
                b = d / 8.0;
        }
    return b;
}

static void all_infinite(cu_sim_errors *e)
{
    e->consistent = 0;
    e->peak_force_N = e->clip3ms_force_N = e->clip3ms_cumulative_force_N = INFINITY;
    e->peak_accel_g = e->clip3ms_accel_g = e->clip3ms_cumulative_accel_g = e->clip_curve_g = INFINITY;
    e->hic15 = e->hic36 = e->max_penetration_m = e->min_clearance_m = INFINITY;
    e->rebound_velocity_m_s = e->min_stability_margin = INFINITY;
}

/* The largest bar over the check run's clip-curve durations (continuous and cumulative): the
 * run's own curve is evaluated on the same durations from its samples. */
static double curve_difference(const cu_series *ser, const cu_sim_result *r2)
{
    if (r2->n_clip < 1 || ser->n < 2)
        return INFINITY;
    double T[CU_CLIP_CURVE_N], c1[CU_CLIP_CURVE_N], u1[CU_CLIP_CURVE_N];
    double len = ser->t_s[ser->n - 1] - ser->t_s[0];
    int n = 0;
    for (int k = 0; k < r2->n_clip; k++)
        if (r2->clip_T_s[k] <= len)
            T[n++] = r2->clip_T_s[k];
    cu_signal sa = {ser->t_s, ser->accel_g, ser->n};
    if (n < 1 || cu_clip_curve(&sa, T, (size_t)n, c1, u1) != CU_OK)
        return INFINITY;
    double worst = 0.0;
    for (int k = 0; k < n; k++) {
        double d = fmax(d2(c1[k], r2->clip_cont_g[k]), d2(u1[k], r2->clip_cum_g[k]));
        if (!(d <= worst))
            worst = d; /* NaN in one run only is INFINITY from d2 */
    }
    return worst;
}

cu_status cu_simulate_with_errors(const cu_scene *scene, const cu_sim_opts *opts, cu_sim_result *r,
                                  cu_series *series, cu_sim_errors *e, cu_error *err)
{
    return cu_simulate_with_errors_hint(scene, opts, NAN, 0.0, r, series, e, err);
}

cu_status cu_simulate_with_errors_hint(const cu_scene *scene, const cu_sim_opts *opts, double tip_lf_hint,
                                       double tip_lf_hint_rel, cu_sim_result *r, cu_series *series,
                                       cu_sim_errors *e, cu_error *err)
{
    memset(e, 0, sizeof *e);
    cu_series own;
    memset(&own, 0, sizeof own);
    cu_series *ser = series ? series : &own;
    cu_sim_opts o1 = opts ? *opts : (cu_sim_opts){CU_SIM_HIC, 0.0};
    o1.what |= CU_SIM_DENSE_CHECK;
    /* The check run changes only the numerics, not the geometry: its tables are the main run's
     * (issue 14).  No cache when out of memory: the runs then build their own. */
    /* One metrics workspace for both runs, too (NULL: each run allocates its own). */
    cu_geom_cache *gc = cu_geom_cache_alloc();
    cu_metrics_ws *mws = cu_metrics_ws_alloc();
    cu_status st = cu_simulate_cached_hint(scene, &o1, tip_lf_hint, tip_lf_hint_rel, mws, gc, r, ser, err);
    if (st) {
        cu_geom_cache_free(gc);
        cu_metrics_ws_free(mws);
        return st;
    }
    /* what the resampling adds: the linear interpolation between samples and the dense output
     * between steps (measured at the midpoints, where its error is largest) */
    double samp = ser->sampling_bound_accel_g + ser->interp_bound_accel_g;
    double samp_F = ser->sampling_bound_force_N + ser->interp_bound_force_N, dt = ser->sample_interval_s;
    double samp_margin = second_diff_bound(ser->stability_margin, ser->n); /* its minimum is over samples too */

    cu_scene tight;
    cu_sim_opts o2;
    cu_sim_check_settings(scene, opts, &tight, &o2);
    cu_sim_check_follow_run(scene, r, &tight);
    o2.what |= CU_SIM_CLIP_CURVE;
    e->ref_rtol = tight.solver.rtol;
    /* the check asks for this tolerance (auto may go finer still, never coarser) */
    e->tol_refined = tight.solver.rtol * CU_ERR_MIN_REFINE <= r->run.rtol;
    e->run_max_step_s = cu_solver_run_cap_s(&scene->solver, r->run.method, scene->cushion.height_m,
                                            scene->impact_velocity_m_s);
    e->check_sample_interval_s = o2.sample_interval_s;
    e->sampling_accel_g = samp;
    e->interp_accel_g = ser->interp_bound_accel_g;
    cu_sim_result *r2 = malloc(sizeof *r2);
    cu_error e2;
    cu_error_clear(&e2);
    /* the check run's load factor differs from the main run's by the discretisation only (2e-8
     * on the SP 16 edge): its search starts from a bracket just inside the search's resolution
     * around it, both ends checked by a run (widened where an end proves wrong) -- 2 rigid-body
     * runs instead of 7-16 when the two agree that closely, the same guarantee either way */
    double lf_hint = r->tip.applicable && isfinite(r->tip.load_factor) ? r->tip.load_factor : NAN;
    cu_status st2 =
        r2 ? cu_simulate_cached_hint(&tight, &o2, lf_hint, CU_ERR_TIP_HINT_REL, mws, gc, r2, NULL, &e2) : CU_ENOMEM;
    cu_geom_cache_free(gc);
    cu_metrics_ws_free(mws);
    if (st2 != CU_OK) {
        /* the check run failed: nothing can be claimed about the error */
        free(r2);
        all_infinite(e);
        if (!series)
            cu_series_free(&own);
        return CU_OK;
    }
    e->cpu_s = r2->run.cpu_s;
    /* the cap the check actually stepped under (auto's check may have switched itself): a check
     * not finer than half the run's would not see the cap's error -- no bar (by construction it
     * always is; cu_sim_check_settings) */
    e->check_max_step_s =
        cu_solver_run_cap_s(&tight.solver, r2->run.method, scene->cushion.height_m, scene->impact_velocity_m_s);
    e->cap_refined = e->check_max_step_s * CU_ERR_STEP_Q <= e->run_max_step_s * (1.0 + 1e-12);
    e->consistent = e->tol_refined && e->cap_refined && r2->end == r->end && r2->ground_contact == r->ground_contact &&
                    r2->tip.tipped == r->tip.tipped;
    double inf = e->consistent ? 0.0 : INFINITY;

    /* Floors (docs/model.md, "Numerical error"): the tolerance asked for, on the scale of the
     * figure -- the error control accepts a relative error rtol of every state per step, and no
     * figure computed from those states can be claimed finer than that.  (The gas states are
     * controlled on their absolute values, which would put the force's floor p / (p - p_amb)
     * times higher; the tests show the actual errors far below even rtol times the figure, and
     * the check-run difference carries whatever is larger.) */
    double rtol = scene->solver.rtol;
    double weight_N = scene->impactor.mass_kg * scene->ambient.gravity_m_s2;
    double fl_a = rtol * fmax(r->peak_accel_g, 1.0) + CU_ERR_ULPS * fmax(r->peak_accel_g, 1.0);
    double fl_F = rtol * fmax(r->peak_force_N, weight_N) + CU_ERR_ULPS * fmax(r->peak_force_N, weight_N);
    double fl_x = (rtol + CU_ERR_ULPS) * scene->cushion.height_m;
    double fl_v = (rtol + CU_ERR_ULPS) * fmax(scene->impact_velocity_m_s, 1.0);
    e->floor_accel_g = fl_a;
    e->floor_length_m = fl_x;

    e->peak_force_N = d2(r->peak_force_N, r2->peak_force_N) + samp_F + fl_F + inf;
    e->clip3ms_force_N = d2(r->clip3ms_force_N, r2->clip3ms_force_N) + samp_F + fl_F + inf;
    e->clip3ms_cumulative_force_N =
        d2(r->clip3ms_cumulative_force_N, r2->clip3ms_cumulative_force_N) + samp_F + fl_F + inf;
    e->peak_accel_g = d2(r->peak_accel_g, r2->peak_accel_g) + samp + fl_a + inf;
    e->clip3ms_accel_g = d2(r->clip3ms_accel_g, r2->clip3ms_accel_g) + samp + fl_a + inf;
    e->clip3ms_cumulative_accel_g = d2(r->clip3ms_cumulative_accel_g, r2->clip3ms_cumulative_accel_g) + samp + fl_a + inf;
    /* every level of the clip curve (the envelope's margin): not below the 3 ms and peak bars */
    e->clip_curve_g = fmax(curve_difference(ser, r2) + samp + fl_a + inf,
                           fmax(e->peak_accel_g, fmax(e->clip3ms_accel_g, e->clip3ms_cumulative_accel_g)));
    /* HIC ~ a^2.5: a relative error of the level enters 2.5-fold; and its window ends are sample
     * times, which moves the maximum by O((dt / (t2 - t1))^2) of its value. */
    double rel = r->peak_accel_g > 0 ? (samp + fl_a) / r->peak_accel_g : 1.0;
    double q15 = r->hic15_t2_s > r->hic15_t1_s ? dt / (r->hic15_t2_s - r->hic15_t1_s) : 1.0;
    double q36 = r->hic36_t2_s > r->hic36_t1_s ? dt / (r->hic36_t2_s - r->hic36_t1_s) : 1.0;
    double fl_h15 = (rtol + CU_ERR_ULPS) * fmax(r->hic15, 1.0), fl_h36 = (rtol + CU_ERR_ULPS) * fmax(r->hic36, 1.0);
    e->hic15 = r->has_hic ? d2(r->hic15, r2->hic15) + (2.5 * rel + 2.0 * q15 * q15) * r->hic15 + fl_h15 + inf : NAN;
    e->hic36 = r->has_hic ? d2(r->hic36, r2->hic36) + (2.5 * rel + 2.0 * q36 * q36) * r->hic36 + fl_h36 + inf : NAN;
    e->max_penetration_m = d2(r->max_penetration_m, r2->max_penetration_m) + fl_x + inf;
    e->min_clearance_m = d2(r->min_clearance_m, r2->min_clearance_m) + fl_x + inf;
    e->rebound_velocity_m_s =
        r->end == CU_END_SEPARATED ? d2(r->rebound_velocity_m_s, r2->rebound_velocity_m_s) + fl_v + inf : NAN;
    /* the margin 1 - M_o / M_cap is on the scale 1 (and M_o / M_cap may exceed it) */
    double fl_m = rtol * fmax(1.0, fabs(1.0 - r->tip.min_margin)) + CU_ERR_ULPS;
    /* the load factor is found to a relative CU_TIP_LAMBDA_RTOL (its last bracket), which the
     * check run need not see: both searches can end on the same factor, or the check's guess
     * fixes the difference (docs/model.md Sec. 11.3); 1 - 1/lambda moves by dlambda / lambda^2 */
    double lf = r->tip.load_factor;
    double res_m = isfinite(lf) && lf > 0.0 ? CU_TIP_LAMBDA_RTOL / lf : 0.0;
    e->min_stability_margin =
        r->tip.applicable ? d2(r->tip.min_margin, r2->tip.min_margin) + samp_margin + fl_m + res_m + inf : NAN;
    free(r2);
    if (!series)
        cu_series_free(&own);
    return CU_OK;
}

double cu_sim_errors_curve(const cu_sim_errors *e)
{
    if (isnan(e->peak_accel_g) || isnan(e->clip3ms_accel_g))
        return INFINITY;
    return fmax(fmax(fmax(e->peak_accel_g, e->clip3ms_accel_g), e->clip3ms_cumulative_accel_g), e->clip_curve_g);
}

void cu_sim_errors_json_members(cu_json *j, const cu_sim_errors *e)
{
    cu_json_kv_string(j, "method", "2 |f(run) - f(check)| + sampling bound + tolerance floor; check: rtol/100, "
                                   "half the run's step cap, sample interval/2");
    cu_json_kv_number(j, "check_rtol", e->ref_rtol);
    cu_json_kv_real(j, "run_max_step_s", e->run_max_step_s);
    cu_json_kv_real(j, "check_max_step_s", e->check_max_step_s);
    cu_json_kv_real(j, "check_sample_interval_s", e->check_sample_interval_s);
    cu_json_kv_bool(j, "consistent", e->consistent);
    cu_json_kv_real(j, "peak_force_N", e->peak_force_N);
    cu_json_kv_real(j, "clip3ms_force_N", e->clip3ms_force_N);
    cu_json_kv_real(j, "clip3ms_cumulative_force_N", e->clip3ms_cumulative_force_N);
    cu_json_kv_real(j, "peak_accel_g", e->peak_accel_g);
    cu_json_kv_real(j, "clip3ms_accel_g", e->clip3ms_accel_g);
    cu_json_kv_real(j, "clip3ms_cumulative_accel_g", e->clip3ms_cumulative_accel_g);
    cu_json_kv_real(j, "clip_curve_g", e->clip_curve_g);
    cu_json_kv_real(j, "hic15", e->hic15);
    cu_json_kv_real(j, "hic36", e->hic36);
    cu_json_kv_real(j, "max_penetration_m", e->max_penetration_m);
    cu_json_kv_real(j, "min_clearance_m", e->min_clearance_m);
    cu_json_kv_real(j, "rebound_velocity_m_s", e->rebound_velocity_m_s);
    cu_json_kv_real(j, "min_stability_margin", e->min_stability_margin);
    cu_json_kv_real(j, "sampling_accel_g", e->sampling_accel_g);
    cu_json_kv_real(j, "floor_accel_g", e->floor_accel_g);
    cu_json_kv_real(j, "floor_length_m", e->floor_length_m);
}
