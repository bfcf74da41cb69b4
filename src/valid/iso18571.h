/* iso18571.h -- ISO/TS 18571 objective rating of a computed curve against a reference curve.
 *
 * Both curves are sampled on the same uniform time grid (cu_iso18571_resample() puts a curve
 * on the reference's grid; cu_iso18571_rate_curves() does that and rates).  The rating
 * (docs/iso18571.md has every formula and where it comes from):
 *
 *   corridor  Z   share of samples inside corridors about the reference: 1 inside the inner
 *                 half-width a0 * max|T|, 0 outside the outer one b0 * max|T|, and
 *                 ((b - d) / (b - a))^kz between (d = |C - T|); unshifted curves.
 *   phase     E_P the shift n (samples, up to eps_p N either way) maximising the Pearson
 *                 correlation of the overlapping parts; E_P = ((eps_p N - |n|)/(eps_p N))^kp.
 *   magnitude E_M after the phase shift, dynamic time warping (squared local cost, Sakoe-Chiba
 *                 band of ceil(0.1 L) samples); e = sum|C_w - T_w| / sum|T_w| on the warped
 *                 curves; E_M = ((eps_m - e)/eps_m)^km, 0 beyond eps_m.
 *   slope     E_S after the phase shift, central-difference derivatives smoothed by a 9-point
 *                 moving average (narrower, centred, at the ends); e = L1 ratio as above;
 *                 E_S = ((eps_s - e)/eps_s)^ks, 0 beyond eps_s.
 *   overall   R = w_z Z + w_p E_P + w_m E_M + w_s E_S  (0.4, 0.2, 0.2, 0.2), graded excellent
 *                 (R > 0.94), good (> 0.80), fair (> 0.58), poor.
 *
 * The DTW band and the smoothing window count samples, so scores depend on the sampling rate:
 * the standard's data requirement (as its reference implementation applies it) is 10 kHz.
 */
#ifndef CU_ISO18571_H
#define CU_ISO18571_H

#include <stddef.h>

#include "error.h"

typedef struct {
    double a0, b0, kz;       /* corridor: inner / outer half-widths (fraction of max|T|), exponent */
    double eps_p, kp;        /* phase: largest shift as a fraction of the length, exponent */
    double eps_m, km;        /* magnitude: error at which the score reaches 0, exponent */
    double eps_s, ks;        /* slope: error at which the score reaches 0, exponent */
    double dtw_band;         /* DTW Sakoe-Chiba band as a fraction of the length */
    double w_z, w_p, w_m, w_s; /* weights, summing to 1 */
} cu_iso18571_params;

/* a0 0.05, b0 0.5, kz 2; eps_p 0.2, kp 1; eps_m 0.5, km 1; eps_s 2.0, ks 1; band 0.1;
 * weights 0.4, 0.2, 0.2, 0.2. */
void cu_iso18571_params_default(cu_iso18571_params *p);

typedef enum {
    CU_ISO18571_EXCELLENT = 0,
    CU_ISO18571_GOOD,
    CU_ISO18571_FAIR,
    CU_ISO18571_POOR
} cu_iso18571_grade;

typedef struct {
    double corridor, phase, magnitude, slope; /* Z, E_P, E_M, E_S, each in [0, 1] */
    double overall;                           /* R */
    cu_iso18571_grade grade;
    long shift_samples; /* > 0: the computed curve lags the reference by this many samples */
    double shift_s;     /* shift_samples * dt */
    double rho;         /* correlation at that shift */
    double e_mag, e_slope; /* the magnitude and slope errors before scoring */
    size_t n_overlap;      /* samples left after the phase shift */
} cu_iso18571_result;

/* "excellent", "good", "fair", "poor". */
const char *cu_iso18571_grade_name(cu_iso18571_grade g);
/* The grade of an overall rating. */
cu_iso18571_grade cu_iso18571_grade_of(double overall);

/* Rate cmp (computed) against ref (reference, measured), both n samples every dt_s.
 * params NULL means the defaults.  CU_EINPUT for n < 2, bad dt_s or parameters, non-finite
 * samples; CU_ENOMEM. */
cu_status cu_iso18571_rate(const double *ref, const double *cmp, size_t n, double dt_s,
                           const cu_iso18571_params *params, cu_iso18571_result *res,
                           cu_error *err);

/* Linear interpolation of (t_src, y_src), t_src strictly rising, at t_dst[0..n_dst) into
 * y_dst.  No extrapolation: every t_dst must lie within [t_src[0], t_src[n_src-1]] (to 1e-9 of
 * the source's mean step), else CU_EINPUT. */
cu_status cu_iso18571_resample(const double *t_src, const double *y_src, size_t n_src,
                               const double *t_dst, size_t n_dst, double *y_dst, cu_error *err);

/* Resample the computed curve onto the reference's time grid (which must be uniform to 1e-6
 * of its step, and lie within the computed curve's time span) and rate it. */
cu_status cu_iso18571_rate_curves(const double *t_ref, const double *y_ref, size_t n_ref,
                                  const double *t_cmp, const double *y_cmp, size_t n_cmp,
                                  const cu_iso18571_params *params, cu_iso18571_result *res,
                                  cu_error *err);

#endif
