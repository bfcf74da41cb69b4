/* metrics.h -- impact metrics of a time history: peak, 3 ms clips, HIC, clip curve.
 *
 * A signal is a sequence of samples (t_i, y_i) with strictly increasing t, read as the
 * piecewise-linear function through them.  Every metric here is computed *exactly* for that
 * piecewise-linear function (not only at the samples), so a result does not depend on how a
 * window happens to fall on the sample grid; see docs/model.md "Metrics".  Simulations feed a
 * densely resampled solution; measured data is used as it is.
 *
 * Units are the caller's: the clips work in whatever unit y has; HIC expects y in g.
 */
#ifndef CU_METRICS_H
#define CU_METRICS_H

#include <stddef.h>

#include "error.h"

typedef struct {
    const double *t; /* s, strictly increasing */
    const double *y;
    size_t n;        /* >= 2 */
} cu_signal;

/* Largest value and the time where it occurs. */
double cu_metric_peak(const cu_signal *s, double *t_at);

/* The index of the first largest of y[0..n-1] (finite values, n >= 1), looked for from index
 * `from` on, where the caller knows it cannot lie before (0: anywhere; y before `from` is not
 * read): the largest value by four
 * running maxima in registers (one made every sample wait for the comparison before it; a maximum
 * held as y[im] waited for the load at the index just chosen -- issue 14), then its first index. */
size_t cu_metric_first_largest(const double *y, size_t n, size_t from);

/* Continuous clip (paper Eq. 2 inner part): max over t of min over [t, t+T] of y, i.e. the
 * highest level held without interruption for at least T.  *t_start (may be NULL) gets the
 * start of the best window.  CU_EINPUT when the signal is shorter than T. */
cu_status cu_metric_clip_continuous(const cu_signal *s, double T_s, double *level, double *t_start);

/* Cumulative clip: the highest level c whose total time above, {t : y(t) >= c} summed over
 * every hump, is at least T.  CU_EINPUT when the signal is shorter than T. */
cu_status cu_metric_clip_cumulative(const cu_signal *s, double T_s, double *level);

/* HIC over every window with t2 - t1 <= W (trapezoid integral = exact for the linear
 * interpolant); y in g.  t1, t2 (may be NULL) get the maximising window. */
cu_status cu_metric_hic(const cu_signal *s, double W_s, double *hic, double *t1, double *t2);

/* Clip curve (issue 8): for every duration T[k] (ascending, T[0] may be 0) the continuous and
 * the cumulative clip level, in one pass over the signal.  Either output may be NULL. */
cu_status cu_clip_curve(const cu_signal *s, const double *T_s, size_t nT, double *continuous,
                        double *cumulative);

/* Scratch memory for repeated calls (optimisation loops).  The functions above allocate and
 * free their scratch on every call; the _ws variants below reuse a workspace instead, growing
 * it when a longer signal comes.  Same results.  A workspace is used by one thread at a time. */
typedef struct cu_metrics_ws cu_metrics_ws;
cu_metrics_ws *cu_metrics_ws_alloc(void); /* NULL when out of memory */
void cu_metrics_ws_free(cu_metrics_ws *ws);  /* NULL is allowed */
/* A workspace over the caller's memory buf (cap bytes, aligned for doubles), which stays the
 * caller's: a call that needs more allocates a buffer of the workspace's own.  Lets a caller put
 * the scratch into one block with memory of its own (cu_simulate: with the samples). */
cu_metrics_ws *cu_metrics_ws_lend(void *buf, size_t cap);
cu_status cu_metric_clip_continuous_ws(cu_metrics_ws *ws, const cu_signal *s, double T_s,
                                       double *level, double *t_start);
cu_status cu_metric_clip_cumulative_ws(cu_metrics_ws *ws, const cu_signal *s, double T_s,
                                       double *level);
cu_status cu_metric_hic_ws(cu_metrics_ws *ws, const cu_signal *s, double W_s, double *hic,
                           double *t1, double *t2);
/* HIC at two window limits (HIC15 and HIC36) of one signal: {hic, t1, t2} of each into r1, r2,
 * the same numbers as two cu_metric_hic_ws calls, with the running integrals built once. */
cu_status cu_metric_hic_pair_ws(cu_metrics_ws *ws, const cu_signal *s, double W1_s, double W2_s,
                                double r1[3], double r2[3]);
cu_status cu_clip_curve_ws(cu_metrics_ws *ws, const cu_signal *s, const double *T_s, size_t nT,
                           double *continuous, double *cumulative);

/* Every impact figure of one trace in one call: the signal is checked once and each figure
 * computed once on one workspace (issue 14: a scene's checks and repeated figures were a fifth of
 * its metrics).  The same numbers as the single calls above; the cumulative clip, where the clip
 * curve is asked for and holds clip_T_s, is the curve's (the same level to rounding, ~1e-15). */
typedef struct {
    double clip_T_s;         /* duration of the continuous and the cumulative clip */
    double hic_W_s[2];       /* HIC at these two window limits; both 0: no HIC */
    const double *curve_T_s; /* clip curve durations (as cu_clip_curve); curve_nT 0: no curve */
    size_t curve_nT;
} cu_impact_req;

typedef struct {
    double peak, t_peak;       /* the largest sample (the first one of equal ones) and its time */
    size_t i_peak;             /* its index */
    double clip, clip_t_start; /* continuous clip and its window's start: NaN when shorter than T */
    double clip_cum;           /* cumulative clip: NaN when shorter than T */
    double hic[2][3];          /* {HIC, t1, t2} per window limit; NaN when not asked for */
    int curve_ok;              /* 1: curve_cont / curve_cum hold the clip curve */
} cu_impact_figs;

/* Scratch bytes cu_metric_impact_ws needs at most for a signal of n samples, a clip curve of up to
 * curve_nT durations and (hic != 0) HIC: a workspace this large is not grown by it -- except by
 * the clip curve of a signal with more than 16 peaks, whose general sweep needs ~100 bytes a
 * sample (measured data; a simulated pulse has a few). */
size_t cu_metric_impact_scratch(size_t n, size_t curve_nT, int hic);

/* CU_EINPUT (every figure NaN) when the signal is not a valid one; CU_ENOMEM. */
cu_status cu_metric_impact_ws(cu_metrics_ws *ws, const cu_signal *s, const cu_impact_req *q, cu_impact_figs *f,
                              double *curve_cont, double *curve_cum);

#endif
