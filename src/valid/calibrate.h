/* calibrate.h -- fit model parameters to measured drop tests and rate the agreement.
 *
 * All tests of a validation case (droptest.h) are fitted jointly by least squares: the residual
 * of test t at sample k of its comparison window is (simulated - measured) / w_t on the fit
 * channel (ground force by default), both filtered with the case's CFC filter and aligned by the
 * onset rule; w_t is the test's measured peak (weighting: peak, the default, so every test
 * counts by its shape whatever its force level) or 1 (weighting: none).  The minimiser is NLopt's
 * BOBYQA (bounded, derivative-free) on the parameters divided by their scales.  At the optimum
 * the Jacobian of the residuals is taken by central differences and the covariance is
 *
 *     C = (J^T J)^-1 [ sum_t J_t^T Sigma_t J_t ] (J^T J)^-1
 *
 * with Sigma_t the covariance of test t's errors over its window: the residuals' sample
 * autocovariance at every lag (filtered samples, and mains hum, are not independent) plus the
 * error of the subtracted baseline mean, one offset on every sample.  For independent residuals
 * of one variance and no baseline this is the textbook s^2 (J^T J)^-1, reported as well.
 * docs/validation.md has the rules, the stopping criteria and the output keys.
 *
 * Each test is rated with ISO/TS 18571 (iso18571.h) on every channel it has, with the nominal
 * and with the calibrated cushion.
 */
#ifndef CU_CALIBRATE_H
#define CU_CALIBRATE_H

#include <stdio.h>

#include "droptest.h"
#include "iso18571.h"
#include "json.h"

typedef enum {
    CU_CAL_EXHAUST = 0, /* "exhaust_scale": factor on the effective exhaust area Cd_v A_v + A_leak */
    CU_CAL_VENT_CD,     /* "vent_cd": the vents' discharge coefficient */
    CU_CAL_LEAKAGE,     /* "leakage_area": leakage effective area, m^2 */
    CU_CAL_BULKHEAD_CD, /* "bulkhead_cd": discharge coefficient of the bulkhead openings */
    CU_CAL_FUNNEL,      /* "funnel_slope": slope of the top sheet around the impactor */
    CU_CAL_NPARAM
} cu_cal_param;

const char *cu_cal_param_name(cu_cal_param p);
const char *cu_cal_param_unit(cu_cal_param p); /* "" or "m^2" */

/* Parse "exhaust_scale,vent_cd" (also the short forms exhaust, cd, leakage, bulkhead, funnel).
 * CU_EINPUT for unknown or repeated names and for the combination exhaust_scale + vent_cd +
 * leakage_area, which the data cannot separate (they see only k Cd_v and k A_leak). */
cu_status cu_cal_parse_list(const char *list, cu_cal_param *out, int *n, cu_error *err);

/* The cushion with the parameters set: vent_cd, leakage_area, bulkhead_cd and funnel_slope
 * replace the nominal values, then exhaust_scale multiplies the vents' discharge coefficient
 * and the leakage area.  theta[j] is the value of param[j]. */
void cu_cal_apply(const cu_cushion *nominal, const cu_cal_param *param, const double *theta, int n,
                  cu_cushion *out);

/* The value of a parameter in a cushion relative to the nominal one (exhaust_scale: 1). */
double cu_cal_nominal_value(const cu_cushion *nominal, cu_cal_param p);

/* One test compared at one parameter set. */
typedef struct {
    int ok;                           /* 0: the simulation or the alignment failed (error) */
    char error[CU_ERR_TEXT];
    cu_dt_sim sim;
    double rms, rms_rel, max_abs;     /* fit channel over the window: SI and / measured peak */
    int rated[CU_DT_MAX_CH];
    cu_iso18571_result rating[CU_DT_MAX_CH];
    double rated_share[CU_DT_MAX_CH]; /* share of the window rated: where the model computed the channel */
    char rating_error[CU_DT_MAX_CH][160];
} cu_cal_eval;

/* Simulate every test with this cushion (threads: 0 = one per CPU) and rate every channel. */
cu_status cu_cal_evaluate(const cu_validation *vc, const cu_dt_record *rec, const cu_cushion *cushion,
                          int threads, cu_cal_eval *ev, cu_error *err);
void cu_cal_eval_free(cu_cal_eval *ev, size_t n);

typedef struct {
    int n_fit;                        /* 0: the default, exhaust_scale alone */
    cu_cal_param fit[CU_CAL_NPARAM];
    int threads;                      /* 0: one per online CPU */
    double xtol;                      /* on the scaled parameters; 0: 1e-6 */
    double ftol_rel;                  /* 0: 1e-12 */
    int max_eval;                     /* 0: 40 + 40 n_fit */
    double initial_step;              /* BOBYQA's first step on the scaled parameters; 0: 0.1 */
    struct cu_progress *progress;     /* counts the fit's evaluations against max_eval (progress.h); NULL: none */
    int per_record;                   /* 1: also fit each test alone (cu_calibrate, more than one test): the
                                       * spread of those estimates shows model-form error the joint interval
                                       * cannot (it assumes one parameter value explains every test) */
} cu_cal_opts;

typedef struct {
    int n;
    cu_cal_param param[CU_CAL_NPARAM];
    double scale[CU_CAL_NPARAM];      /* the minimiser works on theta / scale */
    double nominal[CU_CAL_NPARAM], lower[CU_CAL_NPARAM], upper[CU_CAL_NPARAM];
    double value[CU_CAL_NPARAM];
    double std_error[CU_CAL_NPARAM], ci_low[CU_CAL_NPARAM], ci_high[CU_CAL_NPARAM];
    double std_error_iid[CU_CAL_NPARAM], ci_low_iid[CU_CAL_NPARAM], ci_high_iid[CU_CAL_NPARAM];
    int at_bound[CU_CAL_NPARAM];
    double cov[CU_CAL_NPARAM][CU_CAL_NPARAM], corr[CU_CAL_NPARAM][CU_CAL_NPARAM];
    int identifiable;                 /* 0: J^T J singular in the scaled parameters (no CI) */
    double condition;                 /* of the scaled J^T J */
    double ci_level;                  /* 0.95 */
    double dof_eff, t_quantile;       /* effective degrees of freedom and the t quantile used */
    double dof_iid, t_quantile_iid, sigma_iid;
    /* the minimisation */
    int evaluations, failed_evaluations;
    int nlopt_code;
    char stop_reason[96];
    int converged;
    double xtol, ftol_rel, initial_step;
    int max_eval;
    long n_resid;
    double cost_initial, cost_final;  /* 1/2 sum r^2 */
    /* per test */
    size_t n_tests;
    cu_dt_record *rec;
    cu_cal_eval *nominal_eval, *final_eval;
    double *tau, *resid_sd;           /* autocorrelation time (samples) and rms of the weighted residuals */
    double *baseline_se;              /* standard error of the subtracted baseline mean, fit channel SI */
    long *n_win;
    cu_cushion calibrated;            /* the model's cushion at the optimum (coefficients may exceed 1 internally) */
    /* record by record (opts.per_record): each test fitted alone from the same start */
    int has_records_fit;
    double *record_value;             /* [n_tests * CU_CAL_NPARAM]; NaN where that fit failed */
    int *record_at_bound;             /* [n_tests]: any parameter of that fit on its bound */
    int records_fitted;               /* how many of the per-record fits succeeded */
    double record_low[CU_CAL_NPARAM], record_high[CU_CAL_NPARAM]; /* range over the successful fits */
    /* the hull of the joint interval and every record's own interval: the interval to carry on
     * when the records disagree (model_form[j] = 1: a record's own interval, Bonferroni-widened
     * for the number of records, excludes the joint estimate) */
    double hull_low[CU_CAL_NPARAM], hull_high[CU_CAL_NPARAM];
    int model_form[CU_CAL_NPARAM];
    double run_time_s;
} cu_cal_result;

/* Read every record, fit, estimate the confidence intervals, rate. */
cu_status cu_calibrate(const cu_validation *vc, const cu_cal_opts *opts, cu_cal_result *r, cu_error *err);
void cu_cal_result_free(cu_cal_result *r);

/* The fit and its intervals alone, on records the caller read or made (cu_droptest_process),
 * one per test of vc; no ratings (nominal_eval, final_eval stay empty) and r->rec stays NULL:
 * the records remain the caller's.  For studies of the estimator itself (coverage tests). */
cu_status cu_cal_fit(const cu_validation *vc, const cu_dt_record *rec, const cu_cal_opts *opts, cu_cal_result *r,
                     cu_error *err);

/* The calibrated cushion as a cushion file (cushion: + ambient:), loadable by cu_cushion_load.
 * A vent discharge coefficient above 1 (a large exhaust_scale) is written as coefficient 1 and
 * vent areas scaled up by the excess, with a comment saying so. */
void cu_cal_write_cushion_yaml(FILE *fp, const cu_validation *vc, const cu_cal_result *r);

/* s as a double-quoted YAML scalar (quotes and backslashes escaped, control characters as \xNN). */
void cu_cal_write_yaml_string(FILE *fp, const char *s);

/* A cushion as the mapping under `key:` at the top level of a YAML file (the keys of a cushion
 * file, docs/input.md), with `name` as its name; values as they are (no clipping of a
 * coefficient above 1). */
void cu_cal_write_cushion_mapping(FILE *fp, const char *key, const cu_cushion *c, const char *name);

/* The ambient as the one-line `ambient:` mapping of a cushion file, each value to `digits`
 * significant digits (17 re-reads the same binary64). */
void cu_cal_write_ambient(FILE *fp, const cu_ambient *a, int digits);

/* Plain warnings about the fit a user should read before trusting the intervals: parameters
 * that trade off (|correlation| above 0.95), parameters the data do not identify, a parameter on
 * its bound, a minimiser that did not converge.  Up to max lines of 320 characters; returns the
 * number written. */
int cu_cal_warnings(const cu_cal_result *r, char (*out)[320], int max);

/* The results object (keys: docs/validation.md).  calibrated_path: the cushion file written
 * (NULL: none).  max_points: overlay samples per curve in the JSON (decimated). */
void cu_cal_write_json(FILE *fp, const cu_validation *vc, const cu_cal_result *r, const char *calibrated_path,
                       size_t max_points);

/* Test i's window at full resolution: t (from the onset), measured, nominal and calibrated
 * model for every channel. */
void cu_cal_write_overlay_csv(FILE *fp, const cu_validation *vc, const cu_cal_result *r, size_t i);

/* A readable report: parameters with intervals, per-test residuals and ratings. */
void cu_cal_print_summary(FILE *fp, const cu_validation *vc, const cu_cal_result *r);

#endif
