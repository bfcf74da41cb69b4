/* errest.h -- an error bar on every figure that decides a verdict.
 *
 * Method (docs/model.md, "Numerical error"): the scene is run twice, as asked and in a check run
 * that refines every knob that sets the discretisation error: rtol / 100 (not below 1e-13), the
 * step cap max_step / 2, the dense sampling interval / 2.  For each figure f
 *     err(f) = 2 |f(run) - f(check)| + sampling(f) + floor(f)
 * The factor 2 holds when the check run's error is at most half the run's: each source shrinks
 * by at least 4 in the check run (sampling ~ dt^2, dense output ~ h^4, local error and event
 * tolerances ~ rtol).  sampling(f) bounds the error of evaluating the metric on the
 * piecewise-linear resampling: max |second difference| / 8 of the samples inside steps.  floor(f)
 * is what one step's accepted error hides on the figure's scale (rtol times that scale): when
 * the two runs agree to the last digit the bar is still not zero.  Reported figures are those of
 * the run as asked.  A check run that ends differently (ground contact in one only, another end
 * reason, tipping) or fails makes every error infinite: the verdict cannot be trusted.
 */
#ifndef CU_ERREST_H
#define CU_ERREST_H

#include "json.h"
#include "simulate.h"

typedef struct {
    double peak_force_N, clip3ms_force_N;
    double peak_accel_g, clip3ms_accel_g, clip3ms_cumulative_accel_g;
    double hic15, hic36;
    double max_penetration_m, min_clearance_m;
    double rebound_velocity_m_s;
    double min_stability_margin;
    double sampling_accel_g;   /* the sampling part of the acceleration errors (incl. interp_accel_g) */
    double ref_rtol;           /* tolerance of the check run */
    int consistent;            /* both runs ended the same way, and the check's tolerance and cap were finer */
    int tol_refined;           /* the check run's tolerance at least CU_ERR_MIN_REFINE finer than the run's */
    int cap_refined;           /* the check run's step cap at most 1/CU_ERR_STEP_Q of the run's */
    double cpu_s;              /* cost of the check run */
    double clip3ms_cumulative_force_N;
    /* bar on every level of the clip curve, continuous and cumulative, at every duration of the
     * check run's curve (and not below the peak and 3 ms bars): the envelope margin's error */
    double clip_curve_g;
    /* the step caps the run and the check run stepped under (cu_solver_run_cap_s), and the
     * check's sampling interval */
    double run_max_step_s, check_max_step_s, check_sample_interval_s;
    double floor_accel_g, floor_length_m; /* the floors in the bars (docs/model.md) */
    double interp_accel_g;     /* the dense output's part of sampling_accel_g (midpoint check) */
} cu_sim_errors;

/* Run the scene and its check run; res/series as cu_simulate (series may be NULL). */
cu_status cu_simulate_with_errors(const cu_scene *scene, const cu_sim_opts *opts, cu_sim_result *res,
                                  cu_series *series, cu_sim_errors *errs, cu_error *err);

/* The same with a guess of the main run's tip-over load factor (hint +- hint_rel, NaN: none; e.g.
 * a nominal scene's for its parameter variations), which changes only how many rigid-body runs its
 * search takes (cu_tip_load_factor). */
cu_status cu_simulate_with_errors_hint(const cu_scene *scene, const cu_sim_opts *opts, double tip_lf_hint,
                                       double tip_lf_hint_rel, cu_sim_result *res, cu_series *series,
                                       cu_sim_errors *errs, cu_error *err);

/* The scene and options of the check run (for callers that evaluate their own figure on it, so
 * that every check run refines the same knobs). */
void cu_sim_check_settings(const cu_scene *scene, const cu_sim_opts *opts, cu_scene *check, cu_sim_opts *check_opts);
/* ... then made to follow the run r of scene: when auto switched that run to the implicit
 * method, the check refines the implicit run (bsimp, its tolerance tightened once more) instead
 * of running auto, which could stay explicit at the same cap and tolerance. */
void cu_sim_check_follow_run(const cu_scene *scene, const cu_sim_result *r, cu_scene *check);

/* The bar of an acceleration figure (g) that a caller computes itself from the run's samples
 * (e.g. a clip at another duration than 3 ms), f in the run and f_check in the check run of
 * cu_sim_check_settings: the rule above -- 2 |f - f_check| + the run's sampling bound + the
 * tolerance floor -- so it is never 0; INFINITY when either is not finite or the runs ended
 * differently. */
double cu_sim_accel_error_g(double f, double f_check, const cu_sim_errors *e);

/* The bar on every level of the clip curve (the envelope's margin): clip_curve_g, and never
 * below the peak and 3 ms bars; INFINITY when the acceleration bars are missing (NaN). */
double cu_sim_errors_curve(const cu_sim_errors *e);

/* Members of the "numerical_error" object (caller opens and closes it). */
void cu_sim_errors_json_members(cu_json *j, const cu_sim_errors *e);

#endif
