/* convergence.h -- numerical error against run time for every method and tolerance.
 *
 * For one scene: a reference solution at rtol 1e-12 (method auto), confirmed by a second,
 * different method at the same tolerance (bsimp when the reference ran rk8pd, else rk8pd);
 * if the two disagree on any deciding figure beyond CU_CONV_AGREE (relative to the figure's
 * scale; 1e-4 for HIC, whose window ends are sample times) the study stops: there is no reference to measure against.  Then for every method and
 * tolerance: the minimum wall time over N in-process repeats after one warm-up, steps,
 * right-hand-side evaluations, the error of every deciding figure against the reference, and
 * the energy-audit residual.  Every run uses a fine dense resampling (5 us) so the metric
 * sampling error stays below the errors being measured.
 */
#ifndef CU_CONVERGENCE_H
#define CU_CONVERGENCE_H

#include <stdio.h>

#include "config.h"
#include "error.h"
#include "simulate.h"

enum {
    CU_FIG_CLIP = 0,      /* clip3ms_accel_g */
    CU_FIG_CLIP_CUM,      /* clip3ms_cumulative_accel_g */
    CU_FIG_PEAK,          /* peak_accel_g */
    CU_FIG_HIC15,
    CU_FIG_HIC36,
    CU_FIG_PENETRATION,   /* max_penetration_m */
    CU_FIG_CLEARANCE,     /* min_clearance_m */
    CU_FIG_REBOUND,       /* rebound_velocity_m_s (NaN unless separated) */
    CU_FIG_STABILITY,     /* min_stability_margin (NaN unless applicable) */
    CU_FIG_COUNT
};

#define CU_CONV_AGREE 1e-6
#define CU_CONV_MAX_POINTS 128

const char *cu_fig_name(int fig);
/* The deciding figures of a result, indexed by CU_FIG_*. */
void cu_fig_values(const cu_sim_result *r, double v[CU_FIG_COUNT]);
/* A scale for relative errors: |value|, with a floor for figures that can be ~0. */
double cu_fig_scale(int fig, const double ref[CU_FIG_COUNT]);

typedef struct {
    cu_method method;
    double rtol;
    int ok;                     /* 0: the run failed (message in error) */
    char error[256];
    double wall_s;              /* minimum over the repeats */
    long steps;
    unsigned long rhs_evals;
    int stiff_switch;
    double value[CU_FIG_COUNT];
    double rel_err[CU_FIG_COUNT]; /* |value - ref| / scale; NaN where the figure does not apply */
    double max_rel_err;           /* over the figures */
    double energy_residual;
} cu_conv_point;

typedef struct {
    char scene[CU_NAME_MAX];
    double ref_value[CU_FIG_COUNT];
    cu_method ref_method, check_method;
    double ref_rtol;
    double check_disagreement;  /* largest relative difference of the two reference runs */
    int n;
    cu_conv_point pt[CU_CONV_MAX_POINTS];
} cu_conv_study;

/* Run the study; methods/rtols give the grid (n_methods * n_rtols <= CU_CONV_MAX_POINTS).
 * CU_ESOLVER when the reference could not be computed or not be confirmed. */
cu_status cu_convergence_run(const cu_scene *scene, const cu_method *methods, int n_methods, const double *rtols,
                             int n_rtols, int repeat, cu_conv_study *study, cu_error *err);

/* Outputs: a table, JSON, CSV, and the work-precision chart (PNG). */
void cu_convergence_print(FILE *fp, const cu_conv_study *s);
void cu_convergence_json(FILE *fp, const cu_conv_study *s);
void cu_convergence_csv(FILE *fp, const cu_conv_study *s);
cu_status cu_convergence_png(const cu_conv_study *s, const char *path, cu_error *err);

/* The cheapest run of a method whose clip error is <= target (equal-accuracy figure); NULL if none. */
const cu_conv_point *cu_convergence_equal_accuracy(const cu_conv_study *s, cu_method m, double target);

#endif
