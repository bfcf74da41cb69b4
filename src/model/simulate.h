/* simulate.h -- one scene from impact to the end of the impact, with its impact metrics.
 *
 * cu_simulate builds the model, integrates it (solver.h), resamples the solution densely
 * (quintic Hermite inside each accepted step, at most sample_interval_s apart) and computes the
 * metrics on that piecewise-linear signal (metrics.h), so they do not depend on the steps the
 * integrator happened to take.  What the caller does not ask for is not computed.
 */
#ifndef CU_SIMULATE_H
#define CU_SIMULATE_H

#include <stddef.h>

#include "config.h"
#include "error.h"
#include "metrics.h"
#include "model.h"
#include "solver.h"
#include "tipover.h"

#define CU_CLIP_CURVE_N 40
#define CU_ENERGY_PARTS 4

/* Dense samples of the solution. */
typedef struct {
    size_t n;
    int n_ch;
    double *t_s, *force_N, *accel_g;
    double *ground_force_N;  /* what a force plate under the cushion reads, tared with the cushion on it */
    /* only when the time series is asked for (x_m also for a scene that needs the tip-over
     * check, which reads t, F and x): */
    double *x_m, *v_m_s, *clearance_m, *p_Pa[CU_MAX_CHAMBERS];
    /* After a separation the series ends with a free-flight tail of two samples: force and
     * acceleration 0 (nothing touches the body), everything else NaN (never computed). */
    double *stability_margin; /* only for scenes that need the tip-over check: 1 - tilt / tilt of no return */
    double *tilt_rad, *tilt_rate_rad_s; /* the same scenes: tilt about the pivot edge and its rate */
    /* energy audit parts (J), with the full series, all on the impact's scale: kinetic, potential
     * (-m g x), stored in the gas, vented (above the ambient enthalpy of the air that left);
     * their sum is constant to the audit residual (docs/model.md, Energy audit) */
    double *energy_J[CU_ENERGY_PARTS];
    /* Bound of the linear-interpolation error of the samples: max |second difference| / 8 over
     * samples inside an accepted step (where the interpolated solution is smooth; kinks sit on
     * step ends, where the piecewise-linear signal is exact). */
    double sampling_bound_accel_g, sampling_bound_force_N;
    /* With CU_SIM_DENSE_CHECK: max over the steps of |observed(interpolated) - observed(integrated)|
     * at each step's midpoint, the dense output's own error (0 otherwise). */
    double interp_bound_accel_g, interp_bound_force_N;
    double sample_interval_s;
} cu_series;

void cu_series_free(cu_series *s);

enum {
    CU_SIM_HIC = 1u << 0,      /* HIC15 and HIC36 (the costliest metric) */
    CU_SIM_SERIES = 1u << 1,   /* keep the full time series (x, v, clearance, pressures) */
    CU_SIM_CLIP_CURVE = 1u << 2, /* the clip curve c(T), continuous and cumulative (issue 8) */
    CU_SIM_DENSE_CHECK = 1u << 3, /* measure the dense output's error at every step's midpoint */
    CU_SIM_TIP_TAIL_HALF = 1u << 4, /* the error bar's check run: the tip-over tail's step cap halved */
};

/* The default resampling interval, s (50 kHz); one constant for simulate.c and for errest.c,
 * whose check run must halve the interval the run actually used. */
#define CU_DEFAULT_SAMPLE_S 2e-5

typedef struct {
    unsigned what;             /* CU_SIM_* flags */
    double sample_interval_s;  /* dense resampling; 0 = default (2e-5 s) */
} cu_sim_opts;

typedef struct {
    char scene[CU_NAME_MAX];
    double impact_velocity_m_s;
    double peak_force_N, t_peak_s;
    double peak_ground_force_N;  /* force plate (tared), see docs/model.md "Ground reaction" */
    double clip3ms_force_N;
    double peak_accel_g;
    double clip3ms_accel_g, clip3ms_t_start_s;
    double clip3ms_cumulative_accel_g;
    double clip3ms_cumulative_force_N;
    int has_hic;
    double hic15, hic15_t1_s, hic15_t2_s;
    double hic36, hic36_t1_s, hic36_t2_s;
    double max_penetration_m, min_clearance_m;
    int ground_contact;
    double ground_contact_time_s, ground_contact_velocity_m_s;
    double rebound_velocity_m_s; /* NaN unless the body separated */
    int n_ch;
    char chamber_name[CU_MAX_CHAMBERS][CU_NAME_MAX];
    double peak_pressure_Pa[CU_MAX_CHAMBERS]; /* absolute */
    double ambient_pressure_Pa;
    double energy_residual_rel;
    cu_end_reason end;
    double duration_s;
    double rtol;
    /* clip curve on CU_CLIP_CURVE_N durations: 0, 0.1 ms ... 150 ms (8 per decade) and the
     * breakpoints 3, 30, 50, 100, 150 ms, up to the record's length; only with CU_SIM_CLIP_CURVE
     * (n_clip = 0 otherwise) */
    int n_clip;
    double clip_T_s[CU_CLIP_CURVE_N], clip_cont_g[CU_CLIP_CURVE_N], clip_cum_g[CU_CLIP_CURVE_N];
    cu_tip_result tip;           /* tip.applicable = 0: not needed (central, level, no horizontal speed) */
    cu_run run;
} cu_sim_result;

/* Run a scene.  series may be NULL; when given it receives the dense samples (x, v, clearance
 * and pressures only with CU_SIM_SERIES).  CU_ESOLVER when the integration did not finish. */
cu_status cu_simulate(const cu_scene *scene, const cu_sim_opts *opts, cu_sim_result *res, cu_series *series,
                      cu_error *err);

/* The same with the metrics' scratch memory from ws (metrics.h), kept by a caller that runs many
 * scenes on one thread; ws NULL: a workspace for this call.  Same results. */
cu_status cu_simulate_ws(const cu_scene *scene, const cu_sim_opts *opts, cu_metrics_ws *ws, cu_sim_result *res,
                         cu_series *series, cu_error *err);

/* The same with the geometry tables from gcache as well (geom.h: the caller keeps it across
 * scenes that share the cushion, the impactor's shape and the landing point; NULL: built for
 * this call).  Same results, bit for bit. */
cu_status cu_simulate_cached(const cu_scene *scene, const cu_sim_opts *opts, cu_metrics_ws *ws,
                             cu_geom_cache *gcache, cu_sim_result *res, cu_series *series, cu_error *err);

/* The same with a guess of the tip-over load factor (cu_tip_load_factor's hint and its relative
 * width; NaN: none), which only changes how many rigid-body runs its search takes: the check run
 * of errest.c passes the main run's. */
cu_status cu_simulate_cached_hint(const cu_scene *scene, const cu_sim_opts *opts, double tip_lf_hint,
                                  double tip_lf_hint_rel, cu_metrics_ws *ws, cu_geom_cache *gcache,
                                  cu_sim_result *res, cu_series *series, cu_error *err);

#endif
