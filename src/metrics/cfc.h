/* cfc.h -- SAE J211-1 / ISO 6487 channel frequency class (CFC) filters.
 *
 * The filter is the phaseless 4-pole Butterworth low-pass of SAE J211-1 Appendix C: a 2-pole
 * Butterworth recursion
 *
 *     Y[k] = a0 X[k] + a1 X[k-1] + a2 X[k-2] + b1 Y[k-1] + b2 Y[k-2]
 *
 * with wd = 2 pi CFC 2.0775, wa = tan(wd T / 2) (T the sample interval, s) and
 *
 *     a0 = a2 = wa^2 / (1 + sqrt(2) wa + wa^2),   a1 = 2 a0,
 *     b1 = -2 (wa^2 - 1) / (1 + sqrt(2) wa + wa^2),
 *     b2 = (-1 + sqrt(2) wa - wa^2) / (1 + sqrt(2) wa + wa^2),
 *
 * run once forward and once backward over the data, so the phase cancels and the two passes
 * square the magnitude: |H(f)| = 1 / (1 + (tan(pi f T) / wa)^4).  Its -3 dB point lies where
 * tan(pi f T) = (sqrt(2) - 1)^(1/4) wa, i.e. at 0.8023 * 2.0775 CFC = 1.667 CFC for fs >> CFC
 * (the nominal F_H of the class: 100, 300, 1000 and 1650 Hz for CFC 60, 180, 600, 1000).
 * ISO 6487 writes the prewarping factor as 1.25 * 5/3 = 2.0833 instead of 2.0775; this module
 * uses the SAE J211 value.  See docs/cfc.md.
 *
 * Sampling rate rule: 1/T >= 10 CFC (= 6 F_H): 600 Hz for CFC 60, 1.8 kHz for CFC 180, 6 kHz
 * for CFC 600, 10 kHz for CFC 1000.  Slower data is rejected (CU_EINPUT).
 *
 * Start-up: each pass starts in the steady state of its first sample (as if the sequence had
 * been constant before it), and the data may be extended at both ends first (cu_cfc_padding)
 * so that the start-up of each pass happens outside the record; the extension is cut off
 * afterwards.  Default: mirror padding of 10 ms.
 *
 * Non-uniform time steps are the caller's problem: cu_cfc_check_uniform() tells.
 */
#ifndef CU_CFC_H
#define CU_CFC_H

#include <stddef.h>

#include "error.h"

/* SAE J211-1 Appendix C prewarping factor (ISO 6487 uses 1.25 * 5/3). */
#define CU_CFC_J211_FACTOR 2.0775
/* Minimum sample rate as a multiple of the CFC. */
#define CU_CFC_MIN_RATE_PER_CFC 10.0
/* Default padding length, s (the 10 ms SAE J211-1 recommends for pre/post data). */
#define CU_CFC_DEFAULT_PAD_S 0.010

typedef struct {
    double a0, a1, a2; /* feed-forward */
    double b1, b2;     /* feedback, with the sign convention of the recursion above */
} cu_cfc_coefs;

typedef enum {
    CU_CFC_PAD_NONE = 0, /* no extension: each pass starts at its first sample */
    CU_CFC_PAD_MIRROR,   /* even reflection about the end sample: x[-k] = x[k] */
    CU_CFC_PAD_ODD,      /* point reflection about the end sample: x[-k] = 2 x[0] - x[k] */
    CU_CFC_PAD_CONSTANT  /* the end value repeated: x[-k] = x[0] */
} cu_cfc_pad_kind;

typedef struct {
    cu_cfc_pad_kind kind;
    double length_s; /* length of the extension at each end, s (>= 0; ignored for NONE) */
} cu_cfc_padding;

/* { CU_CFC_PAD_MIRROR, CU_CFC_DEFAULT_PAD_S } */
cu_cfc_padding cu_cfc_padding_default(void);

/* "none", "mirror", "odd", "constant"; "?" for an unknown value. */
const char *cu_cfc_pad_name(cu_cfc_pad_kind kind);
/* Parse one of the names above (case-sensitive); CU_EINPUT otherwise. */
cu_status cu_cfc_pad_from_name(const char *name, cu_cfc_pad_kind *kind, cu_error *err);

/* Minimum sample rate for a class, Hz (10 CFC). */
double cu_cfc_min_rate_Hz(double cfc);

/* The Appendix C coefficients for sample interval dt_s and class cfc (any cfc > 0).
 * CU_EINPUT when dt_s or cfc is not positive and finite or 1/dt_s < 10 cfc. */
cu_status cu_cfc_coefficients(double dt_s, double cfc, cu_cfc_coefs *c, cu_error *err);

/* Magnitude response (gain, not dB) of the forward-backward pair at f_Hz, evaluated from the
 * coefficients: |a0 (1 + z^-1)^2 / (1 - b1 z^-1 - b2 z^-2)|^2 with z = exp(i 2 pi f T). */
double cu_cfc_gain(const cu_cfc_coefs *c, double f_Hz, double dt_s);

/* Filter in[0..n) sampled every dt_s with class cfc into out[0..n) (out may equal in).
 * The padding length is rounded to whole samples; mirror and odd padding are limited to
 * n - 1 samples (the reflection needs that many).  CU_EINPUT for bad arguments (see
 * cu_cfc_coefficients; negative or non-finite padding length), CU_ENOMEM. */
cu_status cu_cfc_filter(const double *in, size_t n, double dt_s, double cfc, cu_cfc_padding pad,
                        double *out, cu_error *err);

/* Check that t_s[0..n) rises with uniform steps: every step within rel_tol of the mean step
 * (t[n-1] - t[0]) / (n - 1).  On success *dt_s (when not NULL) is the mean step.  CU_EINPUT
 * naming the first offending sample (1-based in the message) otherwise, or when n < 2. */
cu_status cu_cfc_check_uniform(const double *t_s, size_t n, double rel_tol, double *dt_s,
                               cu_error *err);

#endif
