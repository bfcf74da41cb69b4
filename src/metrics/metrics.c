/* metrics.c -- peak, continuous and cumulative clips, clip curve and HIC of a time history,
 * each exact for the piecewise-linear (PL) function through the samples.
 *
 * Notation: samples (t_i, y_i), i = 0..n-1; segment i joins vertex i and i+1; y(t) is the PL
 * interpolant; D = t_{n-1} - t_0 is the signal length.  docs/metrics.md has the definitions,
 * the algorithms and the exactness arguments in full; the comments below give the gist.
 *
 * Continuous clip, one duration T (cu_metric_clip_continuous), O(n):
 *   f(t) = min_{s in [t, t+T]} y(s), t in [t_0, t_{n-1} - T].  The window's left end passes a
 *   vertex at t = t_i and its right end at t = t_i - T; between two consecutive such events
 *   the left end stays on one segment (line L), the right end on one segment (line R) and the
 *   vertices strictly inside the window are a fixed index range with minimum M (kept by a
 *   monotone deque, both ends of the range only move forward).  There f = min(L, R, M) is a
 *   minimum of linear functions, hence concave, so its maximum lies at an end of the
 *   interval or where two of L, R, M cross: at most five candidates per interval.
 *
 * Cumulative clip, one duration (cu_metric_clip_cumulative), expected O(n):
 *   M(c) = measure{t : y(t) >= c} is non-increasing and left-continuous in c, linear between
 *   vertex levels; the clip is max{c : M(c) >= T}.  A bracket [c_lo, c_hi) with
 *   M(c_lo) >= T > M(c_hi) is narrowed quickselect-style with vertex levels as pivots,
 *   dropping segments that lie wholly above or below the bracket; once no vertex level lies
 *   inside, M is one straight line there and the crossing is solved exactly.
 *
 * Clip curve (cu_clip_curve), both curves together.  A signal with at most 16 peaks (every
 *   simulated pulse) follows the components of {y >= c} outward from its peaks, O(n + nT)
 *   (clip_curve_peaks, below).  Any other, O(n log n + nT log nT), the sorted sweep:
 *   vertices are visited once in order of decreasing level (equal levels as one group).
 *   Continuous: the superlevel set {y >= c} is a union of intervals, one per run of active
 *   (visited) vertices; visiting a vertex creates, extends or merges runs.  Between two
 *   visits that touch it, the length of a run's interval is linear in c.  Each such "piece"
 *   (a run over a band of levels [c_lo, c_hi]) tells: for T <= length at c_hi the level c_hi
 *   is held for T; for T between its lengths at c_hi and c_lo, the level where its length is
 *   exactly T.  c(T) is the largest of these over all pieces (docs/metrics.md proves that the
 *   maximum is attained by one of them).  Cumulative: the same sweep keeps M(c) and its slope
 *   -S(c) (S = sum over segments straddling c of dt/|dy|); every T is read off where M
 *   passes it.
 *
 * HIC (cu_metric_hic): windows [t1, t2] with t2 - t1 <= W where t1 and t2 are sample times,
 *   plus the windows of length exactly W that start or end at a sample.  Every start sample
 *   is first bounded from above (HIC <= integral of y+ over [t1, t1+W] * (max y there)^1.5);
 *   samples whose bound cannot beat the best value found so far are skipped; inside a start
 *   sample, windows too short to win and blocks of end samples whose bound cannot win are
 *   skipped too.  The result is the same as the exhaustive search over the same windows.
 *
 * Scratch memory: the _ws variants carve their arrays out of one reusable buffer.
 */
#include "metrics.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* --------------------------------------------------------------------------------------------
 * Shared helpers
 */

/* signal_ok, with the largest sample value of a valid signal into *ymax: the peak's search rides
 * on the check's pass (four running maxima beside its four sums; issue 14: a pass over the samples
 * is ~4 us of a scene). */
static int signal_scan(const cu_signal *s, double *ymax)
{
    if (!s || !s->t || !s->y || s->n < 2)
        return 0;
    /* t strictly increasing (a NaN fails the comparison) between two finite ends is finite
     * everywhere; y - y is 0 exactly for finite y and NaN for an infinity or a NaN. */
    const double *t = s->t, *y = s->y;
    const size_t n = s->n;
    if (!isfinite(t[0]) || !isfinite(t[n - 1]))
        return 0;
    /* four sums of y - y and the order test as a flag, without an exit in the loop: no sample
     * waits for the addition or the branch of the one before (this check was a tenth of the
     * metrics' time) */
    double a0 = y[0] - y[0], a1 = 0.0, a2 = 0.0, a3 = 0.0;
    double m0 = y[0], m1 = y[0], m2 = y[0], m3 = y[0];
    int ok = 1;
    size_t i = 1;
    for (; i + 3 < n; i += 4) {
        ok &= (t[i] > t[i - 1]) & (t[i + 1] > t[i]) & (t[i + 2] > t[i + 1]) & (t[i + 3] > t[i + 2]);
        a0 += y[i] - y[i];
        a1 += y[i + 1] - y[i + 1];
        a2 += y[i + 2] - y[i + 2];
        a3 += y[i + 3] - y[i + 3];
        m0 = y[i] > m0 ? y[i] : m0;
        m1 = y[i + 1] > m1 ? y[i + 1] : m1;
        m2 = y[i + 2] > m2 ? y[i + 2] : m2;
        m3 = y[i + 3] > m3 ? y[i + 3] : m3;
    }
    for (; i < n; i++) {
        ok &= t[i] > t[i - 1];
        a0 += y[i] - y[i];
        m0 = y[i] > m0 ? y[i] : m0;
    }
    m0 = m1 > m0 ? m1 : m0;
    m2 = m3 > m2 ? m3 : m2;
    if (ymax)
        *ymax = m2 > m0 ? m2 : m0;
    return ok && (a0 + a1) + (a2 + a3) == 0.0;
}

static int signal_ok(const cu_signal *s) { return signal_scan(s, NULL); }

/* A signal on times counted from its first sample, where its clock lies far from 0 compared with
 * its length: a logger's clock at 1.7e9 s (seconds since 1970) leaves the window arithmetic
 * (t + T, t_j - t_i) the digits eps |t| ~ 2e-7 s, and put the 3 ms clip 9e-6 of itself low and
 * HIC15 1.8e-5 off (test metrics_do_not_depend_on_the_clock_origin), while t - t_0 of two times within a factor 2 of each other is exact.  A
 * signal starting at 0, or near it (|t_0| <= its length: every simulated one), is used as it is,
 * bit for bit.  The metrics' own times come back on the signal's clock (+ t_0). */
typedef struct {
    cu_signal s; /* what the metric reads */
    double t0_s; /* the origin taken off (0: none) */
    double *t;   /* the shifted times, NULL when not shifted */
} from_origin;

static cu_status origin_open(const cu_signal *in, from_origin *o)
{
    o->t0_s = 0.0;
    o->t = NULL;
    if (!in) {
        o->s = (cu_signal){NULL, NULL, 0}; /* the metric's own check says what is wrong */
        return CU_OK;
    }
    o->s = *in;
    if (!in->t || in->n < 2)
        return CU_OK;
    const double t0 = in->t[0], span = in->t[in->n - 1] - t0;
    if (!(fabs(t0) > span) || !isfinite(t0) || !isfinite(span))
        return CU_OK;
    o->t = malloc(in->n * sizeof *o->t);
    if (!o->t)
        return CU_ENOMEM;
    for (size_t i = 0; i < in->n; i++)
        o->t[i] = in->t[i] - t0;
    o->s.t = o->t;
    o->t0_s = t0;
    return CU_OK;
}

/* a time the metric found, back on the signal's clock (NaN and NULL pass) */
static void origin_back(const from_origin *o, double *t_s)
{
    if (t_s && o->t)
        *t_s += o->t0_s;
}

static void origin_close(from_origin *o) { free(o->t); }

/* y on segment k (t_k <= x <= t_{k+1}) at time x. */
static double seg_value(const double *t, const double *y, size_t k, double x)
{
    return y[k] + (y[k + 1] - y[k]) * ((x - t[k]) / (t[k + 1] - t[k]));
}

/* The segment holding time x, t[0] <= x: the last k <= n - 2 with t[k] <= x. */
static size_t seg_at(const double *t, size_t n, double x)
{
    size_t lo = 0, hi = n - 2;
    while (lo < hi) {
        size_t mid = lo + (hi - lo + 1) / 2;
        if (t[mid] <= x)
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

/* seg_at(t, n, x) walked to from a segment k at or before it (t[k] <= x): the same segment. */
static size_t seg_from(const double *t, size_t n, double x, size_t k)
{
    while (k + 2 < n && t[k + 1] <= x)
        k++;
    return k;
}

/* The first sample of y holding the value best (a valid signal's largest); y[im] is returned,
 * so a -0 found first stays -0. */
/* The first index from `from` on holding best. */
static size_t first_index(const double *y, size_t n, size_t from, double best)
{
    size_t im = from;
    while (im + 1 < n && !(y[im] == best))
        im++;
    return im;
}

static double first_at(const double *y, size_t n, double best, size_t *at)
{
    size_t im = first_index(y, n, 0, best);
    if (at)
        *at = im;
    return y[im];
}

size_t cu_metric_first_largest(const double *y, size_t n, size_t from)
{
    /* the largest of y[from..n-1] is the largest of all, the caller knows: nothing before it is read */
    from = from < n ? from : 0;
    double m0 = y[from], m1 = y[from], m2 = y[from], m3 = y[from];
    size_t i = from + 1;
    for (; i + 3 < n; i += 4) {
        m0 = y[i] > m0 ? y[i] : m0;
        m1 = y[i + 1] > m1 ? y[i + 1] : m1;
        m2 = y[i + 2] > m2 ? y[i + 2] : m2;
        m3 = y[i + 3] > m3 ? y[i + 3] : m3;
    }
    for (; i < n; i++)
        m0 = y[i] > m0 ? y[i] : m0;
    m0 = m1 > m0 ? m1 : m0;
    m2 = m3 > m2 ? m3 : m2;
    const double m = m2 > m0 ? m2 : m0;
    return first_index(y, n, from, m);
}

/* The first largest sample of a valid signal (signal_ok); y[im] is returned, so a -0 found
 * first stays -0. */
static double peak_of(const double *y, size_t n, size_t *at)
{
    size_t im = cu_metric_first_largest(y, n, 0);
    if (at)
        *at = im;
    return y[im];
}

/* The peak's index: the caller's (im < n, from peak_of on the same signal) or scanned here. */
static size_t peak_index(const double *y, size_t n, size_t im)
{
    if (im >= n)
        peak_of(y, n, &im);
    return im;
}

/* --------------------------------------------------------------------------------------------
 * Workspace: one growing scratch buffer, carved into arrays by each call.
 */

struct cu_metrics_ws {
    unsigned char *buf;
    size_t cap;
    int lent; /* buf is the caller's (cu_metrics_ws_lend): never freed here */
};

cu_metrics_ws *cu_metrics_ws_alloc(void)
{
    return calloc(1, sizeof(cu_metrics_ws));
}

cu_metrics_ws *cu_metrics_ws_lend(void *buf, size_t cap)
{
    cu_metrics_ws *ws = calloc(1, sizeof(cu_metrics_ws));
    if (ws && buf) {
        ws->buf = buf;
        ws->cap = cap;
        ws->lent = 1;
    }
    return ws;
}

/* The buffer's memory, where the workspace owns it. */
static void ws_release(cu_metrics_ws *ws)
{
    if (!ws->lent)
        free(ws->buf);
    ws->buf = NULL;
    ws->cap = 0;
}

void cu_metrics_ws_free(cu_metrics_ws *ws)
{
    if (ws) {
        ws_release(ws);
        free(ws);
    }
}

#define WS_ALIGN 16
static size_t ws_round(size_t bytes)
{
    return (bytes + WS_ALIGN - 1) / WS_ALIGN * WS_ALIGN;
}

/* Scratch of at least `bytes`; earlier content is not kept. */
static unsigned char *ws_get(cu_metrics_ws *ws, size_t bytes)
{
    if (bytes > ws->cap) {
        size_t cap = bytes + bytes / 4;
        unsigned char *p = malloc(cap);
        if (!p)
            return NULL;
        ws_release(ws);
        ws->buf = p;
        ws->cap = cap;
        ws->lent = 0;
    }
    return ws->buf;
}

double cu_metric_peak(const cu_signal *s, double *t_at)
{
    if (!signal_ok(s)) {
        if (t_at)
            *t_at = NAN;
        return NAN;
    }
    size_t im;
    double p = peak_of(s->y, s->n, &im);
    if (t_at)
        *t_at = s->t[im];
    return p;
}

/* --------------------------------------------------------------------------------------------
 * Continuous clip for one duration: sliding window over window events.
 */

cu_status cu_metric_clip_continuous(const cu_signal *s, double T_s, double *level, double *t_start)
{
    cu_metrics_ws ws = {NULL, 0, 0};
    cu_status st = cu_metric_clip_continuous_ws(&ws, s, T_s, level, t_start);
    ws_release(&ws);
    return st;
}

/* Smaller of two finite values, inlined (libm's fmin is a call, and the clip loops are hot). */
static inline double min2(double a, double b) { return a < b ? a : b; }
static inline double max2(double a, double b) { return a > b ? a : b; }

/* The sliding-window search of the continuous clip over the sub-signal t[0..n-1], which must be
 * longer than T.  *best and *best_t carry the best window found so far (also from other parts of
 * the signal, earlier in time) and are replaced only by a strictly better one. */
static void clip_scan(const double *t, const double *y, size_t n, double T, size_t *dq, double *best_io,
                      double *best_t_io)
{
    const double tmax = t[n - 1] - T; /* last admissible window start */
    size_t head = 0, tail = 0; /* deque dq[head..tail): indices with increasing y */
    size_t next_push = 1;      /* vertex 0 is never strictly inside a window */
    size_t a = 0, b = 0;       /* segments holding the left and the right end of the window */
    size_t ia = 1, ib = 0;     /* next vertex to meet the left end, the right end */
    double best = *best_io, best_t = *best_t_io;
    double tau = t[0];
    size_t a_slope = n, b_slope = n; /* segments whose slopes sa, sb hold */
    double sa = 0, sb = 0;

    while (tau < tmax) {
        while (ia < n && t[ia] <= tau)
            ia++;
        while (ib < n && t[ib] - T <= tau)
            ib++;
        double e1 = ia < n ? t[ia] : INFINITY;
        double e2 = ib < n ? t[ib] - T : INFINITY;
        double nxt = min2(min2(e1, e2), tmax);

        /* Choose the segments by the interval's midpoint: robust against t_i - T + T != t_i. */
        double mid = 0.5 * (tau + nxt);
        while (a + 2 < n && t[a + 1] <= mid)
            a++;
        while (b + 2 < n && t[b + 1] <= mid + T)
            b++;
        while (next_push <= b) {
            while (tail > head && y[dq[tail - 1]] >= y[next_push])
                tail--;
            dq[tail++] = next_push++;
        }
        while (head < tail && dq[head] < a + 1)
            head++;
        double M = head < tail ? y[dq[head]] : INFINITY;

        if (a != a_slope) {
            a_slope = a;
            sa = (y[a + 1] - y[a]) / (t[a + 1] - t[a]);
        }
        if (b != b_slope) {
            b_slope = b;
            sb = (y[b + 1] - y[b]) / (t[b + 1] - t[b]);
        }
        /* f <= min(max L, max R, M) on the interval: skip intervals that cannot win. */
        double L0 = y[a] + sa * (tau - t[a]), L1 = y[a] + sa * (nxt - t[a]);
        double R0 = y[b] + sb * (tau + T - t[b]), R1 = y[b] + sb * (nxt + T - t[b]);
        if (min2(min2(max2(L0, L1), max2(R0, R1)), M) > best) {
            double cand[3];
            int nc = 0;
            double f0 = min2(min2(L0, R0), M), f1 = min2(min2(L1, R1), M);
            if (f0 > best) {
                best = f0;
                best_t = tau;
            }
            if (f1 > best) {
                best = f1;
                best_t = nxt;
            }
            if (sa != sb)
                cand[nc++] = (y[b] - y[a] + sa * t[a] - sb * (t[b] - T)) / (sa - sb);
            if (isfinite(M) && sa != 0)
                cand[nc++] = t[a] + (M - y[a]) / sa;
            if (isfinite(M) && sb != 0)
                cand[nc++] = t[b] - T + (M - y[b]) / sb;
            for (int k = 0; k < nc; k++) {
                double x = cand[k];
                if (!(x > tau && x < nxt))
                    continue;
                double f = min2(min2(y[a] + sa * (x - t[a]), y[b] + sb * (x + T - t[b])), M);
                if (f > best) {
                    best = f;
                    best_t = x;
                }
            }
        }
        tau = nxt;
    }
    *best_io = best;
    *best_t_io = best_t;
}

/* min of the PL function over [x, x + T] (t[0] <= x, x + T <= t[n-1]): a lower bound of the clip. */
static double window_min(const double *t, const double *y, size_t n, double x, double T)
{
    size_t k = seg_at(t, n, x);
    double m = seg_value(t, y, k, x);
    size_t j = k + 1;
    for (; j < n && t[j] < x + T; j++)
        m = min2(m, y[j]);
    if (j < n)
        m = min2(m, seg_value(t, y, j - 1, x + T));
    return m;
}

/* A level held without interruption for T somewhere (so <= the continuous clip, and <= the
 * cumulative one): the best of a few windows ending around the peak vertex im, lowered far
 * beyond rounding so that it stays below a true window minimum.  Needs t[n-1] - t[0] >= T. */
static double clip_lower_bound(const double *t, const double *y, size_t n, double T, size_t im)
{
    double c0 = -INFINITY;
    for (int q = 0; q <= 4; q++) {
        double x = t[im] - T * q / 4.0;
        x = x < t[0] ? t[0] : x;
        x = x > t[n - 1] - T ? t[n - 1] - T : x;
        c0 = max2(c0, window_min(t, y, n, x, T));
    }
    return c0 - 1e-9 * (fabs(c0) + fabs(y[im])) - 1e-300;
}

/* The continuous clip of a signal already checked (signal_ok). */
static cu_status clip_continuous_core(cu_metrics_ws *ws, const cu_signal *s, double T_s, double *level,
                                      double *t_start, size_t im_known)
{
    if (!isfinite(T_s) || T_s < 0)
        return CU_EINPUT;
    const double *t = s->t, *y = s->y;
    const size_t n = s->n;
    const double T = T_s;
    if (T > t[n - 1] - t[0])
        return CU_EINPUT;

    size_t im = peak_index(y, n, im_known);
    double p = y[im];
    if (T == 0) {
        if (level)
            *level = p;
        if (t_start)
            *t_start = t[im];
        return CU_OK;
    }
    if (!(t[n - 1] - T > t[0])) {
        /* T equals the signal length: one window, the whole signal. */
        double m = y[0];
        for (size_t i = 1; i < n; i++)
            m = fmin(m, y[i]);
        if (level)
            *level = m;
        if (t_start)
            *t_start = t[0];
        return CU_OK;
    }

    size_t *dq = (size_t *)ws_get(ws, n * sizeof *dq);
    if (!dq)
        return CU_ENOMEM;
    /* The best window has its minimum >= clip >= thr, so it lies inside one stretch of the
     * signal where y >= thr, between two vertices below thr (or the ends).  Only stretches
     * spanning at least T are searched, with the same scan as the whole signal: the same windows
     * win, so the result is the same.  On a pulse this leaves a few T around the top; on noise,
     * most of the signal. */
    double thr = clip_lower_bound(t, y, n, T, im);
    double best = -INFINITY, best_t = t[0];
    size_t i0 = 0;
    while (i0 + 1 < n) {
        /* stretch [i0, i1]: vertices strictly inside are >= thr, the ends are below it (or the
         * signal's ends) */
        size_t i1 = i0 + 1;
        while (i1 + 1 < n && y[i1] >= thr)
            i1++;
        if (t[i1] - t[i0] > T)
            clip_scan(t + i0, y + i0, i1 - i0 + 1, T, dq, &best, &best_t);
        i0 = i1;
        while (i0 + 1 < n && y[i0 + 1] < thr) /* runs below the threshold hold no window */
            i0++;
    }
    if (level)
        *level = best;
    if (t_start)
        *t_start = best_t;
    return CU_OK;
}

cu_status cu_metric_clip_continuous_ws(cu_metrics_ws *ws, const cu_signal *s, double T_s,
                                       double *level, double *t_start)
{
    from_origin o;
    if (origin_open(s, &o) != CU_OK)
        return CU_ENOMEM;
    cu_status st = signal_ok(&o.s) ? clip_continuous_core(ws, &o.s, T_s, level, t_start, SIZE_MAX) : CU_EINPUT;
    if (st == CU_OK)
        origin_back(&o, t_start);
    origin_close(&o);
    return st;
}

/* --------------------------------------------------------------------------------------------
 * Cumulative clip for one duration: bracket narrowing on vertex levels.
 */

/* Time segment k spends at or above level c. */
static double seg_measure(double lo, double hi, double dt, double c)
{
    if (c <= lo)
        return dt;
    if (c >= hi)
        return 0.0;
    return dt * ((hi - c) / (hi - lo));
}

/* A vertex level of segment k strictly inside (c_lo, c_hi), or NAN. */
static double seg_pivot(const double *y, size_t k, double c_lo, double c_hi)
{
    double lo = min2(y[k], y[k + 1]), hi = max2(y[k], y[k + 1]);
    if (lo > c_lo && lo < c_hi)
        return lo;
    if (hi > c_lo && hi < c_hi)
        return hi;
    return NAN;
}

cu_status cu_metric_clip_cumulative(const cu_signal *s, double T_s, double *level)
{
    cu_metrics_ws ws = {NULL, 0, 0};
    cu_status st = cu_metric_clip_cumulative_ws(&ws, s, T_s, level);
    ws_release(&ws);
    return st;
}

/* The cumulative clip of a signal already checked (signal_ok). */
static cu_status clip_cumulative_core(cu_metrics_ws *ws, const cu_signal *s, double T_s, double *level,
                                      size_t im_known)
{
    if (!isfinite(T_s) || T_s < 0)
        return CU_EINPUT;
    const double *t = s->t, *y = s->y;
    const size_t n = s->n;
    if (T_s > t[n - 1] - t[0])
        return CU_EINPUT;
    size_t im = peak_index(y, n, im_known);
    if (T_s == 0) {
        if (level)
            *level = y[im];
        return CU_OK;
    }

    size_t *act = (size_t *)ws_get(ws, (n - 1) * sizeof *act);
    if (!act)
        return CU_ENOMEM;
    double c_lo = y[0];
    for (size_t i = 1; i < n; i++)
        c_lo = min2(c_lo, y[i]);
    /* A level held for T without interruption is held for T in all: start the bracket there,
     * so the first pass drops every segment below it (most of a pulse). */
    if (T_s < t[n - 1] - t[0])
        c_lo = max2(c_lo, clip_lower_bound(t, y, n, T_s, im));
    /* Invariant: M(c_lo) >= T, and M(c) < T for every c >= c_hi. */
    double c_hi = INFINITY;
    double base = 0.0; /* measure of the dropped segments lying wholly at or above c_hi */

    /* The first pass of the loop below over every segment, without the index list it starts
     * from (c_hi is infinite: nothing lies wholly above it): the segments reaching above c_lo. */
    size_t na = 0;
    for (size_t k = 0; k + 1 < n; k++)
        if (max2(y[k], y[k + 1]) > c_lo)
            act[na++] = k;

    for (;;) {
        /* Drop what the bracket no longer needs.  (min2 / max2 for fmin / fmax: the signal is
         * finite, and a zero's sign decides no comparison here.) */
        size_t w = 0;
        for (size_t r = 0; r < na; r++) {
            size_t k = act[r];
            double lo = min2(y[k], y[k + 1]), hi = max2(y[k], y[k + 1]);
            if (hi <= c_lo)
                continue; /* contributes nothing for c > c_lo */
            if (lo >= c_hi) {
                base += t[k + 1] - t[k];
                continue;
            }
            act[w++] = act[r];
        }
        na = w;
        if (na == 0)
            break;

        /* Pivot: median of the candidates at three spread positions, else any candidate. */
        double pc[3];
        int np = 0;
        size_t pos[3] = {na / 4, na / 2, (3 * na) / 4};
        for (int q = 0; q < 3; q++) {
            double v = seg_pivot(y, act[pos[q]], c_lo, c_hi);
            if (!isnan(v))
                pc[np++] = v;
        }
        double pivot = NAN;
        if (np == 3) {
            double x = pc[0], yv = pc[1], z = pc[2];
            pivot = fmax(fmin(x, yv), fmin(fmax(x, yv), z));
        } else if (np > 0) {
            pivot = pc[0];
        } else {
            for (size_t r = 0; r < na && isnan(pivot); r++)
                pivot = seg_pivot(y, act[r], c_lo, c_hi);
        }
        if (isnan(pivot))
            break; /* no vertex level inside the bracket: M is linear there */

        double Mp = base;
        for (size_t r = 0; r < na; r++) {
            size_t k = act[r];
            Mp += seg_measure(min2(y[k], y[k + 1]), max2(y[k], y[k + 1]), t[k + 1] - t[k], pivot);
        }
        if (Mp >= T_s)
            c_lo = pivot;
        else
            c_hi = pivot;
    }

    /* On (c_lo, c_hi) every remaining segment straddles the bracket: M(c) = M0 - S (c - c_lo). */
    double M0 = base, S = 0.0;
    for (size_t r = 0; r < na; r++) {
        size_t k = act[r];
        double lo = min2(y[k], y[k + 1]), hi = max2(y[k], y[k + 1]);
        double g = (t[k + 1] - t[k]) / (hi - lo);
        M0 += g * (hi - c_lo);
        S += g;
    }
    double c = c_lo;
    if (S > 0 && M0 > T_s) {
        c = c_lo + (M0 - T_s) / S;
        if (c > c_hi)
            c = c_hi;
    }
    if (level)
        *level = c;
    return CU_OK;
}

cu_status cu_metric_clip_cumulative_ws(cu_metrics_ws *ws, const cu_signal *s, double T_s, double *level)
{
    from_origin o;
    if (origin_open(s, &o) != CU_OK)
        return CU_ENOMEM;
    cu_status st = signal_ok(&o.s) ? clip_cumulative_core(ws, &o.s, T_s, level, SIZE_MAX) : CU_EINPUT;
    origin_close(&o);
    return st;
}

/* --------------------------------------------------------------------------------------------
 * Clip curve: one sweep over the vertices by decreasing level.
 */

typedef struct {
    double y;
    size_t i;
} lev_idx;

/* a before b in the sweep's order: higher level first, equal levels by index */
static inline int lev_before(const lev_idx *a, const lev_idx *b)
{
    return a->y > b->y || (a->y == b->y && a->i < b->i);
}

/* The vertices in the sweep's order (a total order, so any correct sort gives the same result).  A natural merge sort: a pulse is a few monotone runs (rising, falling), so
 * the runs are found in O(n) and merged in O(n log runs), where qsort spends O(n log n) compares
 * through a function pointer.  tmp has room for n entries. */
static void sort_levels(const double *y, size_t n, lev_idx *ord, lev_idx *tmp, size_t *run_end)
{
    size_t nr = 0;
    for (size_t i = 0; i < n;) {
        size_t j = i + 1;
        if (j < n && y[j] > y[i]) { /* strictly rising: reversed it is strictly falling */
            while (j < n && y[j] > y[j - 1])
                j++;
            for (size_t k = i; k < j; k++) {
                ord[i + j - 1 - k].y = y[k];
                ord[i + j - 1 - k].i = k;
            }
        } else { /* falling or level, indices ascending: already in order */
            while (j < n && y[j] <= y[j - 1])
                j++;
            for (size_t k = i; k < j; k++) {
                ord[k].y = y[k];
                ord[k].i = k;
            }
        }
        run_end[nr++] = j;
        i = j;
    }
    lev_idx *src = ord, *dst = tmp;
    while (nr > 1) {
        size_t w = 0, start = 0;
        for (size_t r = 0; r < nr; r += 2) {
            size_t mid = run_end[r], end = r + 1 < nr ? run_end[r + 1] : mid;
            size_t a = start, b = mid, o = start;
            while (a < mid && b < end)
                dst[o++] = lev_before(&src[b], &src[a]) ? src[b++] : src[a++];
            while (a < mid)
                dst[o++] = src[a++];
            while (b < end)
                dst[o++] = src[b++];
            run_end[w++] = end;
            start = end;
        }
        nr = w;
        lev_idx *x = src;
        src = dst;
        dst = x;
    }
    if (src != ord)
        memcpy(ord, src, n * sizeof *ord);
}

/* Length of {y >= c} around the run of active vertices [L, R] at level c, where c <= y of
 * every vertex of the run and the inactive neighbours lie strictly below the run's ends: the span
 * t[R] - t[L] plus how far {y >= c} reaches beyond each end vertex.  Differences of times, not of
 * positions, so that a clock far from 0 costs no digits (comp_len). */
static inline double run_reach_left(const double *t, const double *y, size_t L, double c)
{
    return L == 0 ? 0.0 : (t[L] - t[L - 1]) * ((y[L] - c) / (y[L] - y[L - 1]));
}

static inline double run_reach_right(const double *t, const double *y, size_t n, size_t R, double c)
{
    return R == n - 1 ? 0.0 : (t[R + 1] - t[R]) * ((y[R] - c) / (y[R] - y[R + 1]));
}

static double run_length(const double *t, const double *y, size_t n, size_t L, size_t R, double c)
{
    return (t[R] - t[L]) + run_reach_left(t, y, L, c) + run_reach_right(t, y, n, R, c);
}

/* d(length)/d(-c) of the run [L, R]: the segments at its two ends straddle the level, and the
 * sweep holds their dt/|dy| in slope[] (the same expression, set when the run's end vertex was
 * visited), so no division is repeated here. */
static double run_rate(const double *slope, size_t n, size_t L, size_t R)
{
    double g = 0.0;
    if (L > 0)
        g += slope[L - 1];
    if (R < n - 1)
        g += slope[R];
    return g;
}

/* A sum with its rounding error carried along (Neumaier's variant of Kahan summation). */
typedef struct {
    double s, c;
} csum;

static inline void csum_add(csum *a, double x)
{
    double t = a->s + x;
    a->c += fabs(a->s) >= fabs(x) ? (a->s - t) + x : (x - t) + a->s;
    a->s = t;
}

static inline double csum_value(const csum *a) { return a->s + a->c; }

/* Number of T[k] <= x (T ascending). */
static size_t count_le(const double *T, size_t nT, double x)
{
    size_t lo = 0, hi = nT;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (T[mid] <= x)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

typedef struct {
    const double *T;
    size_t nT;
    double *cont;    /* best crossing level per T */
    double *hi_cand; /* hi_cand[k]: best c_hi among pieces whose length at c_hi is in [T[k], T[k+1]) */
} curve_acc;

/* A run held its interval over the level band [c_lo, c_hi], its length growing linearly from
 * L_hi (at c_hi) to L_lo (at c_lo) with rate g; k = count_le(T, nT, L_hi).  Returns a count near
 * count_le(T, nT, L_lo), a hint for the run's next piece. */
static size_t take_piece(curve_acc *acc, double c_hi, double L_hi, size_t k, double c_lo, double L_lo, double g)
{
    if (k > 0 && c_hi > acc->hi_cand[k - 1])
        acc->hi_cand[k - 1] = c_hi;
    for (; k < acc->nT && acc->T[k] <= L_lo; k++) {
        double c = g > 0 ? c_hi - (acc->T[k] - L_hi) / g : c_lo;
        if (c < c_lo)
            c = c_lo;
        if (c > c_hi)
            c = c_hi;
        if (c > acc->cont[k])
            acc->cont[k] = c;
    }
    return k;
}

/* count_le(T, nT, x) found from a count k for a nearby x: a run's next piece starts about where
 * its last one ended, so this is O(1) where the binary search took log2 nT steps at every piece. */
static size_t count_le_from(const double *T, size_t nT, double x, size_t k)
{
    while (k > 0 && T[k - 1] > x)
        k--;
    while (k < nT && T[k] <= x)
        k++;
    return k;
}

cu_status cu_clip_curve(const cu_signal *s, const double *T_s, size_t nT, double *continuous,
                        double *cumulative)
{
    cu_metrics_ws ws = {NULL, 0, 0};
    cu_status st = cu_clip_curve_ws(&ws, s, T_s, nT, continuous, cumulative);
    ws_release(&ws);
    return st;
}

/* The clip curve by the sweep over every vertex (any signal; durations checked). */
static cu_status clip_curve_sweep(cu_metrics_ws *ws, const cu_signal *s, const double *T_s, size_t nT,
                                  double *continuous, double *cumulative)
{
    const double *t = s->t, *y = s->y;
    const size_t n = s->n;
    const double dur = t[n - 1] - t[0];

    /* every array carved out of the workspace's one buffer */
    size_t szl = ws_round(n * sizeof(lev_idx)), szz = ws_round(n * sizeof(size_t)),
           szd = ws_round(n * sizeof(double)), szT = ws_round(nT * sizeof(double));
    unsigned char *mem = ws_get(ws, 2 * szl + 5 * szz + 3 * szd + 2 * szT + ws_round(n));
    if (!mem)
        return CU_ENOMEM;
    lev_idx *ord = (lev_idx *)mem;
    lev_idx *srt = (lev_idx *)(mem += szl);      /* the sort's scratch */
    size_t *partner = (size_t *)(mem += szl);
    size_t *stamp = (size_t *)(mem += szz);      /* group that formed the run starting here */
    size_t *opened = (size_t *)(mem += szz);     /* group that opened the piece starting here */
    size_t *touched = (size_t *)(mem += szz);
    size_t *pk = (size_t *)(mem += szz);         /* count_le(T, nT, pl) of the open piece starting here */
    double *pc = (double *)(mem += szz);         /* open piece of the run starting here: c_hi */
    double *pl = (double *)(mem += szd);         /*   and its length at c_hi */
    double *slope = (double *)(mem += szd);      /* per segment: dt/|dy| while straddling */
    double *hi_cand = (double *)(mem += szd);
    double *cont = (double *)(mem += szT);
    unsigned char *active = mem + szT;
    memset(active, 0, n);
    for (size_t i = 0; i < n; i++)
        stamp[i] = opened[i] = 0;
    sort_levels(y, n, ord, srt, touched); /* touched holds the run ends until the sweep */
    for (size_t k = 0; k < nT; k++) {
        hi_cand[k] = -INFINITY;
        cont[k] = -INFINITY;
        if (cumulative)
            cumulative[k] = NAN;
    }
    curve_acc acc = {T_s, nT, cont, hi_cand};

    /* measure of {y >= level} and its rate -dM/dc, each summed over thousands of segments with
     * a compensation term (Neumaier): plain sums left the cumulative level of a one-hump pulse
     * ~1e-12 g below the continuous one it equals (tests/test_numerics.c) */
    csum Mc = {0.0, 0.0}, S = {0.0, 0.0};
    size_t kc = 0;            /* next T still without a cumulative level */
    double v_prev = ord[0].y;
    size_t gid = 0;

    for (size_t g0 = 0; g0 < n;) {
        const double v = ord[g0].y;
        size_t g1 = g0;
        while (g1 < n && ord[g1].y == v)
            g1++;
        gid++;

        /* Cumulative: M grows linearly from v_prev down to v. */
        if (g0 > 0) {
            double m0 = csum_value(&Mc), rate = csum_value(&S);
            double Mb = m0 + rate * (v_prev - v);
            for (; kc < nT && T_s[kc] <= Mb; kc++) {
                double c = rate > 0 ? v_prev - (T_s[kc] - m0) / rate : v_prev;
                if (cumulative)
                    cumulative[kc] = fmin(v_prev, fmax(v, c));
            }
            csum_add(&Mc, rate * (v_prev - v));
        }

        /* The common visit: one vertex at this level that extends one run, its one active
         * neighbour above it and the other below.  On a pulse the sweep alternates between the
         * rising and the falling flank in no pattern a branch predictor can learn, and the general
         * code below branches on which side is active (issue 14: most of the curve's time was
         * mispredictions).  Here the side is a selection of indices, and every number is computed
         * by the same operations in the same order as the general code's -- the compensated sum S
         * takes the left segment's term first, as there -- so the result is the same to the bit. */
        if (g1 == g0 + 1) {
            const size_t i = ord[g0].i;
            if (i > 0 && i + 1 < n && active[i - 1] != active[i + 1]) {
                const int aL = active[i - 1];
                const size_t ja = aL ? i - 1 : i + 1, ji = aL ? i + 1 : i - 1; /* active, inactive */
                const size_t sa = aL ? i - 1 : i, si = aL ? i : i - 1;         /* their segments */
                if (y[ja] > v && y[ji] < v) {
                    double snew = (t[si + 1] - t[si]) / (v - y[ji]);
                    slope[si] = snew;
                    csum_add(&S, aL ? -slope[sa] : snew);
                    csum_add(&S, aL ? snew : -slope[sa]);
                    const size_t pa = partner[ja];
                    const size_t Lo = aL ? pa : ja, Ro = aL ? ja : pa; /* the run extended */
                    /* The new run keeps the old one's far end at this level, and its end at i is
                     * t[i] itself: (y[i] - v) / (y[i] - y[ji]) is 0, and t[i] -+ dt * (+-0) = t[i].
                     * So its length is the old run's far end against t[i], as run_length would
                     * compute it, without its two divisions. */
                    const double reach_l = run_reach_left(t, y, Lo, v), reach_r = run_reach_right(t, y, n, Ro, v);
                    size_t kh = take_piece(&acc, pc[Lo], pl[Lo], pk[Lo], v, (t[Ro] - t[Lo]) + reach_l + reach_r,
                                           run_rate(slope, n, Lo, Ro));
                    const size_t L = aL ? Lo : i, R = aL ? i : Ro;
                    active[i] = 1;
                    partner[L] = R;
                    partner[R] = L;
                    stamp[L] = gid;
                    opened[L] = gid;
                    pc[L] = v;
                    pl[L] = aL ? (t[i] - t[Lo]) + reach_l : (t[Ro] - t[i]) + reach_r;
                    pk[L] = count_le_from(T_s, nT, pl[L], kh);
                    for (double m1 = csum_value(&Mc); kc < nT && T_s[kc] <= m1; kc++)
                        if (cumulative)
                            cumulative[kc] = v;
                    v_prev = v;
                    g0 = g1;
                    continue;
                }
            }
        }

        size_t nt = 0;
        for (size_t q = g0; q < g1; q++) {
            const size_t i = ord[q].i;
            /* segments i-1 (to the left) and i (to the right) */
            for (int side = 0; side < 2; side++) {
                if ((side == 0 && i == 0) || (side == 1 && i == n - 1))
                    continue;
                size_t sg = side == 0 ? i - 1 : i;
                size_t other = side == 0 ? i - 1 : i + 1;
                double dt = t[sg + 1] - t[sg];
                if (active[other]) {
                    if (y[other] > v)
                        csum_add(&S, -slope[sg]); /* fully above now; its partial already reached dt */
                    else
                        csum_add(&Mc, dt);        /* flat segment at this level: a jump of M */
                } else if (y[other] < v) {
                    slope[sg] = dt / (v - y[other]);
                    csum_add(&S, slope[sg]);
                }
            }
            /* Continuous: create, extend or merge runs; close the pieces of older runs. */
            size_t L = i, R = i;
            if (i > 0 && active[i - 1]) {
                size_t Lc = partner[i - 1];
                if (stamp[Lc] != gid)
                    take_piece(&acc, pc[Lc], pl[Lc], pk[Lc], v, run_length(t, y, n, Lc, i - 1, v),
                               run_rate(slope, n, Lc, i - 1));
                L = Lc;
            }
            if (i + 1 < n && active[i + 1]) {
                size_t Rc = partner[i + 1];
                if (stamp[i + 1] != gid)
                    take_piece(&acc, pc[i + 1], pl[i + 1], pk[i + 1], v, run_length(t, y, n, i + 1, Rc, v),
                               run_rate(slope, n, i + 1, Rc));
                R = Rc;
            }
            active[i] = 1;
            partner[L] = R;
            partner[R] = L;
            stamp[L] = gid;
            touched[nt++] = L;
        }
        /* Open a piece for every run formed at this level (all vertices at v are active now,
         * so the inactive neighbours of a run lie strictly below v). */
        for (size_t q = 0; q < nt; q++) {
            size_t L = touched[q];
            if (!active[L] || (L > 0 && active[L - 1]) || opened[L] == gid)
                continue;
            opened[L] = gid;
            pc[L] = v;
            pl[L] = run_length(t, y, n, L, partner[L], v);
            pk[L] = count_le(T_s, nT, pl[L]);
        }
        for (double m1 = csum_value(&Mc); kc < nT && T_s[kc] <= m1; kc++)
            if (cumulative)
                cumulative[kc] = v;
        v_prev = v;
        g0 = g1;
    }
    /* Every vertex is active: one run, the whole signal, for every level below the minimum. */
    take_piece(&acc, v_prev, dur, count_le(T_s, nT, dur), v_prev, dur, 0.0);
    /* Rounding in M may leave T == D just above the accumulated total. */
    for (; kc < nT && T_s[kc] <= dur; kc++)
        if (cumulative)
            cumulative[kc] = v_prev;
    for (size_t k = 0; cumulative && k < nT; k++)
        if (T_s[k] > dur)
            cumulative[k] = NAN;

    if (continuous) {
        double run = -INFINITY;
        for (size_t k = nT; k-- > 0;) {
            if (hi_cand[k] > run)
                run = hi_cand[k];
            double c = fmax(cont[k], run);
            continuous[k] = (T_s[k] > dur || !isfinite(c)) ? NAN : c;
        }
    }

    return CU_OK;
}

/* --------------------------------------------------------------------------------------------
 * Clip curve of a signal with few humps: the superlevel sets followed outward from the peaks.
 *
 * {y >= c} is a union of intervals ("components").  As c drops a component grows at its two
 * ends, two components merge at a valley vertex and a new one is born at a peak (the first
 * vertex of a local-maximum plateau).  So the next vertex in the sweep's order (decreasing
 * level, equal levels by index) is always a component's neighbour just outside it (its
 * "frontier") or the next peak: with few peaks that order comes from comparing a few levels, and
 * no sort of every vertex is needed (issue 14: the sort and the run bookkeeping of the general
 * sweep were a fifth of a scene).  Between two visits every component's ends stay on fixed
 * segments, so each length is linear in c; it is computed afresh from the end segments at every
 * visit (no running sum to carry an error), and each T is read off where the longest component
 * (continuous) or the sum of all (cumulative) first reaches it.  The sweep stops when every T
 * has its level: vertices below the longest duration's level are never visited.  The definitions
 * and the exactness are clip_curve_sweep's (docs/metrics.md); the numbers agree to rounding.
 */

#define CURVE_PEAKS_MAX 16 /* more peaks than this: clip_curve_sweep (each visit scans the frontiers) */

/* A component: the vertices L..R, all visited; its ends lie on the segments L-1 and R, and move
 * by gl, gr (that segment's dt/|dy|, seg_gain) per unit the level drops (0 at the signal's ends). */
typedef struct {
    size_t L, R;
    double gl, gr;
    double len; /* its length at the last visit's level */
} fr_comp;

typedef struct {
    const double *t, *y;
    size_t n;
    const double *T;
    size_t nT;
    double *cont, *cum; /* per T: the continuous level (set for k < kc), the cumulative (k < ku) */
    size_t kc, ku;      /* the first T without a continuous, a cumulative level; ku >= kc */
    fr_comp comp[CURVE_PEAKS_MAX]; /* ordered by position */
    size_t nc;
    size_t peak[CURVE_PEAKS_MAX]; /* first vertex of each peak plateau, in the sweep's order */
    size_t np, ip;                /* how many, the next one to be born */
    double v_prev;                /* level of the last visit */
    double M_prev;                /* the sum of the components' lengths there */
} fr_sweep;

/* dt/|dy| of segment k; 0 when it is flat.  An end on a flat segment is always at its vertex
 * (the segment's other vertex, at the same level, is visited next, before the level drops), so
 * its distance below the vertex is 0 and the 0 stands for no movement -- where +inf would make
 * inf * 0 a NaN -- and the band it would give a rate to has no width.  (A segment whose dy is so
 * small that dt/|dy| overflows, |dy| < dt / DBL_MAX, is taken as flat too: a level found on it
 * is off by less than that |dy|, ~1e-300.) */
static inline double seg_gain(const double *t, const double *y, size_t k)
{
    double g = (t[k + 1] - t[k]) / fabs(y[k + 1] - y[k]);
    return g < INFINITY ? g : 0.0;
}

static inline double gain_left(const double *t, const double *y, size_t L)
{
    return L > 0 ? seg_gain(t, y, L - 1) : 0.0;
}

static inline double gain_right(const double *t, const double *y, size_t n, size_t R)
{
    return R + 1 < n ? seg_gain(t, y, R) : 0.0;
}

/* Length of component c at level x, x at or below its end vertices and at or above its
 * frontiers: the span between its end vertices plus each end's gain times the depth below its
 * vertex (0 at the vertex's own level).  The span is a difference of times, not of positions:
 * far from t = 0 (a logger's clock at 1.7e9 s) positions cancel eps |t| (a review found the
 * cumulative curve 2.3e-4 of the peak low).  No branch: which end is at its vertex alternates with
 * the flank the sweep steps on. */
static inline double comp_len(const double *t, const double *y, const fr_comp *c, double x)
{
    return (t[c->R] - t[c->L]) + c->gr * (y[c->R] - x) + c->gl * (y[c->L] - x);
}

/* The level in [lo, hi] where a length that is len0 at hi and grows at rate g as the level drops
 * reaches T (> len0); lo when it jumps past T at lo (a plateau, a birth, a merge). */
static inline double level_at(double hi, double len0, double g, double T, double lo)
{
    double c = g > 0 ? hi - (T - len0) / g : lo;
    return c < lo ? lo : c > hi ? hi : c;
}

/* Every T reached on the way down to level v, the next visit's, before that visit: there the
 * components are those after the last visit, each length linear from its len at v_prev. */
static void fr_band(fr_sweep *w, double v)
{
    const size_t nc = w->nc;
    double lv[CURVE_PEAKS_MAX], Lmax = -INFINITY, M = 0.0, S = 0.0;
    if (nc == 0)
        return;
    for (size_t j = 0; j < nc; j++) {
        lv[j] = comp_len(w->t, w->y, &w->comp[j], v);
        Lmax = max2(Lmax, lv[j]);
        M += lv[j];
        S += w->comp[j].gl + w->comp[j].gr;
    }
    for (; w->kc < w->nT && w->T[w->kc] <= Lmax; w->kc++) {
        double T = w->T[w->kc], c = -INFINITY;
        for (size_t j = 0; j < nc; j++)
            if (lv[j] >= T)
                c = max2(c, level_at(w->v_prev, w->comp[j].len, w->comp[j].gl + w->comp[j].gr, T, v));
        w->cont[w->kc] = c;
    }
    for (; w->ku < w->nT && w->T[w->ku] <= M; w->ku++)
        w->cum[w->ku] = level_at(w->v_prev, w->M_prev, S, w->T[w->ku], v);
}

/* After a visit at level v: the lengths there, jumps included, and every T they reach gets v. */
static void fr_after(fr_sweep *w, double v)
{
    double Lmax = -INFINITY, M = 0.0;
    for (size_t j = 0; j < w->nc; j++) {
        double l = comp_len(w->t, w->y, &w->comp[j], v);
        w->comp[j].len = l;
        Lmax = max2(Lmax, l);
        M += l;
    }
    for (; w->kc < w->nT && w->T[w->kc] <= Lmax; w->kc++)
        w->cont[w->kc] = v;
    for (; w->ku < w->nT && w->T[w->ku] <= M; w->ku++)
        w->cum[w->ku] = v;
    w->v_prev = v;
    w->M_prev = M;
}

/* Vertex a comes before the current choice (i at level v; none yet: have 0) in the sweep. */
static inline int fr_before(const double *y, size_t a, int have, size_t i, double v)
{
    return !have || y[a] > v || (y[a] == v && a < i);
}

/* Vertex i joins component j from its left (side 0) or right (side 1).  A valley vertex between
 * two components is the frontier of both; fr_visit takes it as the right frontier of the left one
 * (it scans the components by position and keeps the first of equal vertices), so a merge is
 * found on the right side only. */
static void fr_extend(fr_sweep *w, size_t j, int side, size_t i)
{
    fr_comp *c = w->comp;
    if (side == 0) {
        c[j].L = i;
        c[j].gl = gain_left(w->t, w->y, i);
    } else if (j + 1 < w->nc && c[j + 1].L == i + 1) {
        c[j].R = c[j + 1].R;
        c[j].gr = c[j + 1].gr;
        memmove(c + j + 1, c + j + 2, (w->nc - j - 2) * sizeof *c);
        w->nc--;
    } else {
        c[j].R = i;
        c[j].gr = gain_right(w->t, w->y, w->n, i);
    }
}

/* A component of one vertex, the peak i, in its place by position. */
static void fr_birth(fr_sweep *w, size_t i)
{
    size_t p = 0;
    while (p < w->nc && w->comp[p].L < i)
        p++;
    memmove(w->comp + p + 1, w->comp + p, (w->nc - p) * sizeof *w->comp);
    w->comp[p] = (fr_comp){i, i, gain_left(w->t, w->y, i), gain_right(w->t, w->y, w->n, i), 0.0};
    w->nc++;
}

/* One visit, any case: the next vertex among the frontiers and the next peak.  0: every vertex
 * is visited. */
static int fr_visit(fr_sweep *w)
{
    const double *y = w->y;
    int have = 0, side = -1; /* side -1: a birth */
    size_t i = 0, j = 0;
    if (w->ip < w->np) {
        i = w->peak[w->ip];
        have = 1;
    }
    for (size_t q = 0; q < w->nc; q++) {
        const fr_comp *c = &w->comp[q];
        if (c->L > 0 && fr_before(y, c->L - 1, have, i, y[i])) {
            i = c->L - 1, j = q, side = 0, have = 1;
        }
        if (c->R + 1 < w->n && fr_before(y, c->R + 1, have, i, y[i])) {
            i = c->R + 1, j = q, side = 1, have = 1;
        }
    }
    if (!have)
        return 0;
    const double v = y[i];
    fr_band(w, v);
    if (side < 0) {
        fr_birth(w, i);
        w->ip++;
    } else {
        fr_extend(w, j, side, i);
    }
    fr_after(w, v);
    return 1;
}

/* The common visits far from the next T: while the one component's length cannot reach Tn in
 * the next step, a step needs only which vertex comes next, not where the ends are -- the length
 * after a step is at most the span from the new end vertex to the vertex beyond the far end
 * (the far end lies on the segment before it), with a margin of a few roundings of the times.
 * So these steps make no division and no interpolation; the ends' gains and the length are set
 * once, where the skipping stops, the same numbers as stepping exactly would give. */
static void fr_skip(fr_sweep *w, double Tn, double p_next)
{
    const double *t = w->t, *y = w->y;
    const size_t n = w->n;
    const double tol = 8 * DBL_EPSILON * (fabs(t[0]) > fabs(t[n - 1]) ? fabs(t[0]) : fabs(t[n - 1]));
    fr_comp c = w->comp[0];
    size_t L = c.L, R = c.R;
    double v = w->v_prev;
    for (;;) {
        double yl = L > 0 ? y[L - 1] : -INFINITY, yr = R + 1 < n ? y[R + 1] : -INFINITY;
        int left = yl >= yr;
        double vn = left ? yl : yr;
        if (!(vn > p_next)) /* a peak is due, or every vertex is in (vn is -inf: e below is none) */
            break;
        size_t e = left ? L - 1 : R + 1;
        double ub = left ? t[R + 1 < n ? R + 1 : n - 1] - t[e] : t[e] - t[L > 0 ? L - 1 : 0];
        if (ub + tol >= Tn)
            break;
        L = left ? e : L;
        R = left ? R : e;
        v = vn;
    }
    if (L == c.L && R == c.R)
        return;
    c.L = L;
    c.R = R;
    c.gl = gain_left(t, y, L);
    c.gr = gain_right(t, y, n, R);
    c.len = comp_len(t, y, &c, v);
    w->comp[0] = c;
    w->v_prev = v;
    w->M_prev = c.len;
}

/* The common visits, fast: while the signal's one component is all there is and no peak is due,
 * each visit is a step on the higher of its two flanks.  The step is chosen by selection, not by
 * a branch (the flanks interleave in no pattern a predictor can learn).  Only the length after a
 * step is computed: a T it reaches is reached on the way down from the last level or, where the
 * step added a flat segment, at the step's own level -- level_at's clamp tells which, as fr_band
 * and fr_after would.  The loop stops after that step (or before a step fr_visit must make). */
static void fr_run_one(fr_sweep *w)
{
    const double *t = w->t, *y = w->y;
    const size_t n = w->n;
    const double p_next = w->ip < w->np ? y[w->peak[w->ip]] : -INFINITY;
    const double Tn = w->T[w->kc];
    fr_skip(w, Tn, p_next);
    fr_comp c = w->comp[0];
    double v = w->v_prev, len_prev = c.len, rate = c.gl + c.gr;
    for (;;) {
        double yl = c.L > 0 ? y[c.L - 1] : -INFINITY, yr = c.R + 1 < n ? y[c.R + 1] : -INFINITY;
        int left = yl >= yr; /* equal levels: the lower index first */
        double vn = left ? yl : yr;
        if (!(vn > p_next))
            break;
        /* the new end vertex and the segment beyond it */
        size_t e = left ? c.L - 1 : c.R + 1;
        double g = left ? gain_left(t, y, e) : gain_right(t, y, n, e);
        len_prev = c.len;
        rate = c.gl + c.gr;
        /* comp_len after the step, where the new end is t[e] itself: the span to the other end
         * and its extension from the gain it already had, so that the division above only feeds
         * later steps (a difference of times, as in comp_len) */
        c.len = left ? (t[c.R] - t[e]) + c.gr * (y[c.R] - vn) : (t[e] - t[c.L]) + c.gl * (y[c.L] - vn);
        c.L = left ? e : c.L;
        c.R = left ? c.R : e;
        c.gl = left ? g : c.gl;
        c.gr = left ? c.gr : g;
        if (c.len >= Tn) {
            double hi = v;
            for (; w->kc < w->nT && w->T[w->kc] <= c.len; w->kc++)
                w->cont[w->kc] = level_at(hi, len_prev, rate, w->T[w->kc], vn);
            for (; w->ku < w->nT && w->T[w->ku] <= c.len; w->ku++)
                w->cum[w->ku] = level_at(hi, len_prev, rate, w->T[w->ku], vn);
            v = vn;
            break;
        }
        v = vn;
    }
    w->comp[0] = c;
    w->v_prev = v;
    w->M_prev = c.len;
}

/* The peaks of y in the sweep's order (decreasing level, equal levels by index) into w; 0 when
 * there are more than CURVE_PEAKS_MAX.  A peak is the first vertex of a plateau entered by a rise
 * (or the signal's start) and left by a fall (or the signal's end): one pass, one comparison a
 * vertex in the common case, a branch that follows the flanks (a plateau check per vertex was a
 * third of the curve's time). */
static int fr_find_peaks(fr_sweep *w)
{
    const double *y = w->y;
    const size_t n = w->n;
    size_t np = 0, a = 0; /* a: the vertex the last rise reached */
    int up = 1;           /* the last change of level was a rise (the start counts as one) */
    for (size_t i = 1; i < n; i++) {
        if (y[i] > y[i - 1]) {
            up = 1;
            a = i;
        } else if (y[i] < y[i - 1]) {
            if (up) {
                if (np == CURVE_PEAKS_MAX)
                    return 0;
                w->peak[np++] = a;
            }
            up = 0;
        }
    }
    if (up) { /* the signal ends on that rise or a plateau after it */
        if (np == CURVE_PEAKS_MAX)
            return 0;
        w->peak[np++] = a;
    }
    for (size_t q = 1; q < np; q++) /* insertion sort: a handful */
        for (size_t k = q; k > 0 && (y[w->peak[k]] > y[w->peak[k - 1]] ||
                                     (y[w->peak[k]] == y[w->peak[k - 1]] && w->peak[k] < w->peak[k - 1]));
             k--) {
            size_t x = w->peak[k];
            w->peak[k] = w->peak[k - 1];
            w->peak[k - 1] = x;
        }
    w->np = np;
    return 1;
}

/* The clip curve by following the components (durations checked).  *done 0: too many peaks,
 * nothing written. */
static cu_status clip_curve_peaks(cu_metrics_ws *ws, const cu_signal *s, const double *T_s, size_t nT,
                                  double *continuous, double *cumulative, int *done)
{
    fr_sweep w = {.t = s->t, .y = s->y, .n = s->n, .T = T_s, .nT = nT};
    *done = 0;
    if (!fr_find_peaks(&w))
        return CU_OK;
    double *mem = (double *)ws_get(ws, 2 * nT * sizeof(double));
    if (!mem)
        return CU_ENOMEM;
    w.cont = mem;
    w.cum = mem + nT;
    while (w.kc < nT) {
        if (w.nc == 1)
            fr_run_one(&w);
        if (w.kc == nT || !fr_visit(&w))
            break;
    }
    const double dur = s->t[s->n - 1] - s->t[0];
    for (size_t k = 0; k < nT; k++) {
        if (continuous)
            continuous[k] = T_s[k] > dur || k >= w.kc ? NAN : w.cont[k];
        if (cumulative)
            cumulative[k] = T_s[k] > dur || k >= w.ku ? NAN : w.cum[k];
    }
    *done = 1;
    return CU_OK;
}

/* The clip curve of a signal already checked (signal_ok). */
static cu_status clip_curve_core(cu_metrics_ws *ws, const cu_signal *s, const double *T_s, size_t nT,
                                 double *continuous, double *cumulative)
{
    if (nT == 0)
        return CU_OK;
    if (!T_s)
        return CU_EINPUT;
    for (size_t k = 0; k < nT; k++)
        if (!isfinite(T_s[k]) || T_s[k] < 0 || (k > 0 && T_s[k] < T_s[k - 1]))
            return CU_EINPUT;
    if (!continuous && !cumulative)
        return CU_OK;
    int done;
    cu_status st = clip_curve_peaks(ws, s, T_s, nT, continuous, cumulative, &done);
    if (st != CU_OK || done)
        return st;
    return clip_curve_sweep(ws, s, T_s, nT, continuous, cumulative);
}

cu_status cu_clip_curve_ws(cu_metrics_ws *ws, const cu_signal *s, const double *T_s, size_t nT,
                           double *continuous, double *cumulative)
{
    from_origin o;
    if (origin_open(s, &o) != CU_OK)
        return CU_ENOMEM;
    cu_status st = signal_ok(&o.s) ? clip_curve_core(ws, &o.s, T_s, nT, continuous, cumulative) : CU_EINPUT;
    origin_close(&o);
    return st;
}

/* --------------------------------------------------------------------------------------------
 * HIC
 */

#define HIC_BLOCK 32 /* samples per block of the block-pair bound */
#define HIC_SUB 8     /* end samples per sub-block of the per-start bound (divides HIC_BLOCK) */

typedef struct {
    double best, best2; /* best HIC and its square */
    double t1, t2;
} hic_best;

/* HIC^2 = I^5 / d^3: compare without pow, take the root only for a new best. */
static void hic_offer(hic_best *b, double I, double d, double t1, double t2)
{
    if (!(I > 0) || !(d > 0))
        return;
    double I2 = I * I;
    if (!(I2 * I2 * I > b->best2 * d * d * d))
        return;
    double m = I / d;
    double h = d * m * m * sqrt(m);
    if (h > b->best) {
        b->best = h;
        b->best2 = h * h;
        b->t1 = t1;
        b->t2 = t2;
    }
}

/* Integral of the positive part of y over segment k. */
static double seg_pos_area(const double *t, const double *y, size_t k)
{
    double ya = y[k], yb = y[k + 1], dt = t[k + 1] - t[k];
    if (ya >= 0 && yb >= 0)
        return 0.5 * dt * (ya + yb);
    if (ya <= 0 && yb <= 0)
        return 0.0;
    double p = ya > 0 ? ya : yb;
    return 0.5 * dt * p * (p / (fabs(ya) + fabs(yb)));
}

cu_status cu_metric_hic(const cu_signal *s, double W_s, double *hic, double *t1, double *t2)
{
    cu_metrics_ws ws = {NULL, 0, 0};
    cu_status st = cu_metric_hic_ws(&ws, s, W_s, hic, t1, t2);
    ws_release(&ws);
    return st;
}

/* Per block of HIC_BLOCK consecutive samples: the range of C over it and the largest y. */
typedef struct {
    double cmin, cmax, ymax;
} hic_blk;

/* Every window [t_i, t_j], i in block S, j in block E, t_j - t_i <= W, that can still beat
 * b->best.  Per start i and sub-block of HIC_SUB end samples: I <= max C over the sub-block - C_i
 * and d >= its first d, so a sub-block whose bound U^5 <= best^2 d^3 is skipped. */
/* The line below phi(d) = best^0.4 d^0.6 of a block pair (hic_pair_cannot_win): a window of the
 * pair beats the best only if I > F + beta (d - d_lo) - margin.  ok 0: no line (adjacent blocks). */
typedef struct {
    int ok;
    double F, beta, d_lo;
    double slackE; /* max(ymax_E - beta, 0): what y - beta can add per second inside block E */
    double margin; /* 1e-9 of the terms, far above rounding */
} hic_line;

static void hic_scan_pair(hic_best *b, const double *t, const double *C, const double *Csub, size_t n, double W,
                          size_t S, size_t E, const hic_line *ln)
{
    size_t i0 = S * HIC_BLOCK, i1 = i0 + HIC_BLOCK < n ? i0 + HIC_BLOCK : n;
    size_t j0 = E * HIC_BLOCK, j1 = j0 + HIC_BLOCK < n ? j0 + HIC_BLOCK : n;
    for (size_t i = i0; i < i1; i++) {
        const double ti = t[i], Ci = C[i];
        for (size_t j = j0 > i + 1 ? j0 : i + 1; j < j1;) {
            size_t jend = (j / HIC_SUB + 1) * HIC_SUB;
            jend = jend < j1 ? jend : j1;
            double U = Csub[j / HIC_SUB] - Ci, d0 = t[j] - ti;
            if (d0 > W)
                break;
            if (!(U > 0) || U * U * U * U * U <= b->best2 * d0 * d0 * d0) {
                j = jend;
                continue;
            }
            /* the pair's line, per start and sub-block: I - line(d) <= its value at the
             * sub-block's first end + the sub-block's duration times what y - beta can add */
            if (ln->ok && (C[j] - Ci) - ln->F - ln->beta * (d0 - ln->d_lo) + (t[jend - 1] - t[j]) * ln->slackE <
                              -ln->margin) {
                j = jend;
                continue;
            }
            for (; j < jend; j++) {
                double d = t[j] - ti;
                if (d > W)
                    break;
                if (ln->ok && (C[j] - Ci) - ln->F - ln->beta * (d - ln->d_lo) < -ln->margin)
                    continue; /* below the line, so below phi: cannot win */
                hic_offer(b, C[j] - Ci, d, ti, t[j]);
            }
        }
    }
}

/* Upper bounds of HIC^2 over the windows from block S to block E (S <= E): with U the largest
 * rise of C from S to E, ymax the largest y from S's start to E's end, d_lo and d_hi the
 * shortest and longest admissible window, HIC = I mean^1.5 <= U ymax^1.5, HIC <= d_hi ymax^2.5
 * and HIC = I^2.5 / d^1.5 <= U^2.5 / d_lo^1.5.  1 when each of the three bounds beats best2 (the
 * square of the best HIC so far): a window of the pair may win. */
static int hic_pair_may_win(const hic_blk *bk, const double *t, size_t n, double W, size_t S, size_t E,
                            double ymax, double best2)
{
    double U = bk[E].cmax - bk[S].cmin;
    if (!(U > 0) || !(ymax > 0))
        return 0;
    /* each bound tested on its own, the division last: the pair fails as soon as one does (the
     * same decision as their minimum's, the margin's product being monotone; most pairs fail on
     * b2, and the division of every pair was most of the pair loop's time) */
    double y3 = ymax * ymax * ymax;
    double b2 = U * U * y3;
    if (!(b2 * (1.0 + 1e-9) > best2)) /* a margin far above rounding: no window skipped by an ulp */
        return 0;
    size_t s0 = S * HIC_BLOCK, e1 = (E + 1) * HIC_BLOCK < n ? (E + 1) * HIC_BLOCK - 1 : n - 1;
    double d_hi = t[e1] - t[s0];
    d_hi = d_hi < W ? d_hi : W;
    double b3 = d_hi * d_hi * y3 * ymax * ymax;
    if (!(b3 * (1.0 + 1e-9) > best2))
        return 0;
    if (E > S) {
        double d_lo = t[E * HIC_BLOCK] - t[(S + 1) * HIC_BLOCK - 1];
        double b1 = U * U * U * U * U / (d_lo * d_lo * d_lo);
        if (!(b1 * (1.0 + 1e-9) > best2))
            return 0;
    }
    return 1;
}

/* A sharper test of the block pair (S, E), E >= S + 2, for the pairs the bound above lets
 * through.  A window beats h = best iff I > phi(d) = h^0.4 d^0.6.  phi is concave, so on the
 * pair's range of lengths [d_lo, d_hi] it lies above the line F + beta (d - d_lo) for any
 * F <= phi(d_lo) and 0 <= beta <= phi'(d_hi) = 0.6 phi(d_hi) / d_hi (below the chord); take
 * F = phi(d_lo) lowered far beyond rounding and beta = 0.6 F / d_hi.  With i in S, j in E,
 * sl the last sample of S and e0 the first of E (d_lo = t_e0 - t_sl):
 *   I - F - beta (d - d_lo) = (C_e0 - C_sl) - F + int_{t_e0}^{t_j} (y - beta) + int_{t_i}^{t_sl} (y - beta)
 *                          <= (C_e0 - C_sl) - F + L_E max(ymax_E - beta, 0) + L_S max(ymax_S - beta, 0),
 * L the blocks' durations.  When that is negative no window of the pair can win.  Unlike the
 * bound's U^2.5 / d_lo^1.5 it charges the blocks' widths only with y - beta, beta being ~0.6 of
 * the winning mean, where the best window's ends sit (there dHIC/dt = 0): on a broad pulse
 * (SP 16 150 kg, HIC36) it drops most pairs the first bound keeps.  1: the pair cannot win;
 * else *ln gets the line, for the pair's search to test each start's sub-blocks and windows
 * against (ln->ok 0: none). */
static int hic_pair_cannot_win(const hic_blk *bk, const double *t, const double *C, size_t n, double W, size_t S,
                               size_t E, double best2, hic_line *ln)
{
    *ln = (hic_line){0, 0.0, 0.0, 0.0, 0.0, 0.0};
    if (E < S + 2 || !(best2 > 0))
        return 0;
    size_t s0 = S * HIC_BLOCK, sl = s0 + HIC_BLOCK - 1, e0 = E * HIC_BLOCK;
    size_t el = e0 + HIC_BLOCK < n ? e0 + HIC_BLOCK - 1 : n - 1;
    double d_lo = t[e0] - t[sl], d_hi = t[el] - t[s0];
    d_hi = d_hi < W ? d_hi : W;
    if (!(d_lo > 0) || !(d_hi >= d_lo))
        return 0;
    double F = pow(best2 * d_lo * d_lo * d_lo, 0.2) * (1.0 - 1e-9);
    double beta = 0.6 * F / d_hi;
    double gS = bk[S].ymax - beta, gE = bk[E].ymax - beta;
    gS = gS > 0 ? gS : 0.0;
    gE = gE > 0 ? gE : 0.0;
    double G = (C[e0] - C[sl]) - F + (t[el] - t[e0]) * gE + (t[sl] - t[s0]) * gS;
    if (G < -1e-9 * (fabs(C[e0]) + fabs(C[sl]) + F))
        return 1;
    /* the pair is searched: its line for the search's own tests, with a margin on the largest C
     * of both blocks (the terms the tests subtract) */
    double cabs = fmax(fmax(fabs(bk[S].cmin), fabs(bk[S].cmax)), fmax(fabs(bk[E].cmin), fabs(bk[E].cmax)));
    *ln = (hic_line){1, F, beta, d_lo, gE, 1e-9 * (2.0 * cabs + F)};
    return 0;
}

/* What HIC's search needs of the signal, whatever the window: the running integrals and the
 * block summaries.  HIC15 and HIC36 of one signal share them (issue 14). */
typedef struct {
    const double *t, *y;
    size_t n, nblk;
    const double *C, *P, *Csub;
    const hic_blk *bk;
    size_t *dq; /* scratch of 2 nblk indices: the row bound's sliding maxima (hic_search) */
    size_t ip;  /* the peak sample (the first of equal ones), where the search's seeds are centred */
} hic_prefix;

/* Bytes of scratch hic_prefix_build carves for a signal of n samples. */
static size_t hic_scratch(size_t n)
{
    const size_t nblk = (n + HIC_BLOCK - 1) / HIC_BLOCK, nsub = (n + HIC_SUB - 1) / HIC_SUB;
    return 2 * ws_round(n * sizeof(double)) + ws_round(nsub * sizeof(double)) + ws_round(nblk * sizeof(hic_blk)) +
           2 * ws_round(nblk * sizeof(size_t));
}

/* The running integrals C and P, the largest C of every sub-block and the block summaries, in
 * one pass: the sums stay in registers (reading C[k] back made each sample wait for the store
 * before it), and the minima and maxima, separate passes over C before, run beside the sums'
 * additions, which they do not wait for.  The same operations on the same values, so the same
 * numbers. */
static void hic_prefix_fill(const double *t, const double *y, size_t n, double *C, double *P, double *Csub,
                            hic_blk *bk)
{
    double c = 0.0, p = 0.0;
    for (size_t q = 0; q * HIC_BLOCK < n; q++) {
        const size_t j0 = q * HIC_BLOCK, je = j0 + HIC_BLOCK < n ? j0 + HIC_BLOCK : n;
        hic_blk b = {INFINITY, -INFINITY, -INFINITY};
        for (size_t u = j0; u < je; u += HIC_SUB) { /* HIC_SUB divides HIC_BLOCK */
            const size_t ue = u + HIC_SUB < je ? u + HIC_SUB : je;
            double m = -INFINITY;
            for (size_t j = u; j < ue; j++) {
                if (j > 0) {
                    /* seg_pos_area's value where both ends are >= 0 is this very product */
                    double ya = y[j - 1], yb = y[j], inc = 0.5 * (t[j] - t[j - 1]) * (ya + yb);
                    c += inc;
                    p += ya >= 0 && yb >= 0 ? inc : seg_pos_area(t, y, j - 1);
                }
                C[j] = c;
                P[j] = p;
                m = c > m ? c : m;
                b.cmin = c < b.cmin ? c : b.cmin;
                b.ymax = y[j] > b.ymax ? y[j] : b.ymax;
            }
            Csub[u / HIC_SUB] = m;
            b.cmax = m > b.cmax ? m : b.cmax; /* the block's largest C: its sub-blocks' largest */
        }
        bk[q] = b;
    }
}

/* im: the peak sample when the caller knows it (peak_index), else >= n. */
static cu_status hic_prefix_build(cu_metrics_ws *ws, const cu_signal *s, size_t im, hic_prefix *h)
{
    const double *t = s->t, *y = s->y;
    const size_t n = s->n;
    const size_t nblk = (n + HIC_BLOCK - 1) / HIC_BLOCK;

    const size_t nsub = (n + HIC_SUB - 1) / HIC_SUB;
    size_t szd = ws_round(n * sizeof(double)), szs = ws_round(nsub * sizeof(double));
    size_t szb = ws_round(nblk * sizeof(hic_blk));
    unsigned char *mem = ws_get(ws, hic_scratch(n));
    if (!mem)
        return CU_ENOMEM;
    double *C = (double *)mem;                  /* integral of y from t_0 to t_i */
    double *P = (double *)(mem + szd);          /* integral of max(y, 0) from t_0 to t_i */
    double *Csub = (double *)(mem + 2 * szd);   /* max of C over each sub-block of HIC_SUB samples */
    hic_blk *bk = (hic_blk *)(mem + 2 * szd + szs);

    hic_prefix_fill(t, y, n, C, P, Csub, bk);
    size_t ip = peak_index(y, n, im);
    *h = (hic_prefix){t, y, n, nblk, C, P, Csub, bk, (size_t *)(mem + 2 * szd + szs + szb), ip};
    return CU_OK;
}

/* A window of length W whose integral of y+ is at most Ub can beat the best: Ub^5 > best^2 W^3,
 * with a margin far above rounding. */
static inline int hic_w_may_win(const hic_best *b, double Ub, double W3)
{
    return Ub * Ub * Ub * Ub * Ub > b->best2 * W3 * (1.0 - 1e-9);
}

/* The block holding time x (t[q HIC_BLOCK] <= x, and x before the next block's start or no next
 * block), walked to from block q at or before it. */
static size_t blk_from(const double *t, size_t n, double x, size_t q)
{
    while ((q + 1) * HIC_BLOCK < n && t[(q + 1) * HIC_BLOCK] <= x)
        q++;
    return q;
}

/* For x in block q: a segment at or before x's (seg_at) and a sample at or after its far end. */
static inline size_t blk_start(size_t n, size_t q)
{
    return q * HIC_BLOCK < n - 1 ? q * HIC_BLOCK : n - 2;
}

static inline size_t blk_end(size_t n, size_t q)
{
    return (q + 1) * HIC_BLOCK < n ? (q + 1) * HIC_BLOCK : n - 1;
}

/* The largest HIC over windows up to W_s on the prepared signal. */
static void hic_search(const hic_prefix *h, double W_s, double *hic, double *t1, double *t2)
{
    const double *t = h->t, *y = h->y, *C = h->C, *P = h->P, *Csub = h->Csub;
    const hic_blk *bk = h->bk;
    const size_t n = h->n, nblk = h->nblk;
    const double W = W_s;
    hic_best b = {0.0, 0.0, t[0], t[0]};

    /* A first best from windows centred on the peak sample (ends at samples), so that the
     * bounds prune from the start; then every pair of blocks (start block S, end block E) whose
     * bound beats the best so far is searched.  Same windows as the exhaustive search, and the
     * same maximum. */
    const size_t ip = h->ip;
    for (double d = W; d > 1e-3 * W; d *= 0.8) {
        /* i: the first sample at most d/2 before the peak; j: the last at most d after i */
        size_t lo = 0, hi = ip;
        while (lo < hi) {
            size_t mid = lo + (hi - lo) / 2;
            if (t[ip] - t[mid] <= 0.5 * d)
                hi = mid;
            else
                lo = mid + 1;
        }
        size_t i = lo;
        hi = n - 1;
        while (lo < hi) {
            size_t mid = lo + (hi - lo + 1) / 2;
            if (t[mid] - t[i] <= d)
                lo = mid;
            else
                hi = mid - 1;
        }
        size_t j = lo;
        if (j > i)
            hic_offer(&b, C[j] - C[i], t[j] - t[i], t[i], t[j]);
    }
    /* The row's reach [S, Eend) only moves forward with S: its largest C and y are kept by two
     * monotone deques (front = the reach's maximum), O(1) a row instead of a pass over ~W / block
     * blocks. */
    size_t *dc = h->dq, *dy = h->dq + nblk;
    size_t hc = 0, tc = 0, hy = 0, ty = 0, Eend = 0;
    for (size_t S = 0; S < nblk; S++) {
        /* The row first: every window starting in S has I <= (max C over its reach) - (min C
         * over S) and a mean below the largest y there, the pair bound's b2 over the whole row:
         * a row that cannot win is skipped without its ~W / block pair bounds. */
        for (; Eend < nblk && (Eend == S || t[Eend * HIC_BLOCK] - t[(S + 1) * HIC_BLOCK - 1] <= W); Eend++) {
            while (tc > hc && bk[dc[tc - 1]].cmax <= bk[Eend].cmax)
                tc--;
            dc[tc++] = Eend;
            while (ty > hy && bk[dy[ty - 1]].ymax <= bk[Eend].ymax)
                ty--;
            dy[ty++] = Eend;
        }
        while (dc[hc] < S)
            hc++;
        while (dy[hy] < S)
            hy++;
        double cmax = bk[dc[hc]].cmax, yrow = bk[dy[hy]].ymax;
        double Ur = cmax - bk[S].cmin;
        if (!(Ur > 0) || !(yrow > 0) || Ur * Ur * yrow * yrow * yrow * (1.0 + 1e-9) <= b.best2)
            continue;
        /* A pair whose rise of C is at most Umin fails the pair bound's b2 test even with the
         * row's largest y: it is skipped on one comparison (issue 14: nine pairs in ten failed
         * there, after the whole bound).  Umin is lowered by far more than rounding, and best2 only
         * grows, so only pairs that the bound would skip are. */
        double Umin = sqrt(b.best2 / (yrow * yrow * yrow * (1.0 + 1e-9))) * (1.0 - 1e-12);
        double ymax = bk[S].ymax;
        for (size_t E = S; E < Eend; E++) {
            ymax = bk[E].ymax > ymax ? bk[E].ymax : ymax;
            if (bk[E].cmax - bk[S].cmin <= Umin)
                continue;
            hic_line ln;
            if (hic_pair_may_win(bk, t, n, W, S, E, ymax, b.best2) &&
                !hic_pair_cannot_win(bk, t, C, n, W, S, E, b.best2, &ln))
                hic_scan_pair(&b, t, C, Csub, n, W, S, E, &ln);
        }
    }

    /* Windows of length exactly W anchored at a sample (the other end between samples).  The
     * integral of y+ up to the next vertex bounds I: windows that cannot win are not built, and
     * a block of HIC_BLOCK anchors is skipped at once on the bound of its widest reach -- first on
     * the reach rounded out to whole blocks (P at a block's end), which needs only the block
     * holding the far end, and so no walk over every sample (issue 14: walking the far ends' segments
     * sample by sample was a third of the search); the exact bound and the windows then walk
     * from that block's start.  The coarse bound is the larger (P does not fall), so the same
     * blocks are searched. */
    const double W3 = W * W * W;
    size_t qb = 0, qs = 0, kb = 0, ks = 0;
    for (size_t i0 = 0; i0 < n; i0 += HIC_BLOCK) {
        size_t i1 = i0 + HIC_BLOCK < n ? i0 + HIC_BLOCK : n; /* anchors i0 .. i1-1 */
        if (t[i0] + W > t[n - 1])
            break;
        if (t[i1 - 1] + W <= t[n - 1]) {
            double x = t[i1 - 1] + W;
            qb = blk_from(t, n, x, qb);
            if (!hic_w_may_win(&b, P[blk_end(n, qb)] - P[i0], W3))
                continue;
            kb = seg_from(t, n, x, kb > blk_start(n, qb) ? kb : blk_start(n, qb));
            if (!hic_w_may_win(&b, P[kb + 1] - P[i0], W3))
                continue;
        }
        qs = blk_from(t, n, t[i0] + W, qs);
        ks = seg_from(t, n, t[i0] + W, ks > blk_start(n, qs) ? ks : blk_start(n, qs));
        for (size_t i = i0, k = ks; i < i1; i++) {
            double te = t[i] + W;
            if (te > t[n - 1])
                break;
            while (k + 2 < n && t[k + 1] <= te)
                k++;
            if (!hic_w_may_win(&b, P[k + 1] - P[i], W3))
                continue;
            /* the window's integral with the far end's value bounded by the segment's larger end:
             * a window it cannot win for is not built (the division of seg_value and the offer
             * were most of these loops' time) */
            double ymx = y[k] > y[k + 1] ? y[k] : y[k + 1];
            if (b.best2 > 0 && !hic_w_may_win(&b, C[k] - C[i] + 0.5 * (te - t[k]) * (y[k] + ymx), W3))
                continue;
            double ye = seg_value(t, y, k, te);
            hic_offer(&b, C[k] - C[i] + 0.5 * (te - t[k]) * (y[k] + ye), W, t[i], te);
        }
    }
    size_t qj = 0, kj = 0;
    for (size_t j0 = 0; j0 < n; j0 += HIC_BLOCK) {
        size_t j1 = j0 + HIC_BLOCK < n ? j0 + HIC_BLOCK : n; /* anchors j0 .. j1-1 */
        if (t[j1 - 1] - W < t[0])
            continue;
        size_t k = 0;
        if (t[j0] - W >= t[0]) {
            double x = t[j0] - W;
            qj = blk_from(t, n, x, qj);
            if (!hic_w_may_win(&b, P[j1 - 1] - P[blk_start(n, qj)], W3))
                continue;
            k = kj = seg_from(t, n, x, kj > blk_start(n, qj) ? kj : blk_start(n, qj));
            if (!hic_w_may_win(&b, P[j1 - 1] - P[k], W3))
                continue;
        }
        for (size_t j = j0; j < j1; j++) {
            double ts = t[j] - W;
            if (ts < t[0])
                continue;
            while (k + 2 < n && t[k + 1] <= ts)
                k++;
            if (!hic_w_may_win(&b, P[j] - P[k], W3))
                continue;
            double ymx = y[k] > y[k + 1] ? y[k] : y[k + 1]; /* as above */
            if (b.best2 > 0 && !hic_w_may_win(&b, C[j] - C[k + 1] + 0.5 * (t[k + 1] - ts) * (ymx + y[k + 1]), W3))
                continue;
            double ys = seg_value(t, y, k, ts);
            hic_offer(&b, C[j] - C[k + 1] + 0.5 * (t[k + 1] - ts) * (ys + y[k + 1]), W, ts, t[j]);
        }
    }
    if (hic)
        *hic = b.best;
    if (t1)
        *t1 = b.t1;
    if (t2)
        *t2 = b.t2;
}

cu_status cu_metric_hic_ws(cu_metrics_ws *ws, const cu_signal *s, double W_s, double *hic,
                           double *t1, double *t2)
{
    if (!signal_ok(s) || !isfinite(W_s) || !(W_s > 0))
        return CU_EINPUT;
    from_origin o;
    if (origin_open(s, &o) != CU_OK)
        return CU_ENOMEM;
    hic_prefix h;
    cu_status st = hic_prefix_build(ws, &o.s, SIZE_MAX, &h) != CU_OK ? CU_ENOMEM : CU_OK;
    if (st == CU_OK) {
        hic_search(&h, W_s, hic, t1, t2);
        origin_back(&o, t1);
        origin_back(&o, t2);
    }
    origin_close(&o);
    return st;
}

cu_status cu_metric_hic_pair_ws(cu_metrics_ws *ws, const cu_signal *s, double W1_s, double W2_s,
                                double r1[3], double r2[3])
{
    if (!signal_ok(s) || !isfinite(W1_s) || !(W1_s > 0) || !isfinite(W2_s) || !(W2_s > 0))
        return CU_EINPUT;
    from_origin o;
    if (origin_open(s, &o) != CU_OK)
        return CU_ENOMEM;
    hic_prefix h;
    cu_status st = hic_prefix_build(ws, &o.s, SIZE_MAX, &h) != CU_OK ? CU_ENOMEM : CU_OK;
    if (st == CU_OK) {
        hic_search(&h, W1_s, &r1[0], &r1[1], &r1[2]);
        hic_search(&h, W2_s, &r2[0], &r2[1], &r2[2]);
        for (int k = 1; k <= 2; k++) {
            origin_back(&o, &r1[k]);
            origin_back(&o, &r2[k]);
        }
    }
    origin_close(&o);
    return st;
}

/* --------------------------------------------------------------------------------------------
 * Every figure of one trace at once
 */

size_t cu_metric_impact_scratch(size_t n, size_t curve_nT, int hic)
{
    size_t b = n * sizeof(size_t); /* the continuous clip's deque, the cumulative clip's list */
    size_t bc = ws_round(2 * curve_nT * sizeof(double)); /* the curve's component sweep */
    b = b > bc ? b : bc;
    if (hic && hic_scratch(n) > b)
        b = hic_scratch(n);
    return b;
}

static void impact_clear(cu_impact_figs *f)
{
    f->peak = f->t_peak = f->clip = f->clip_t_start = f->clip_cum = NAN;
    f->i_peak = 0;
    for (int w = 0; w < 2; w++)
        f->hic[w][0] = f->hic[w][1] = f->hic[w][2] = NAN;
    f->curve_ok = 0;
}

static cu_status impact_core(cu_metrics_ws *ws, const cu_signal *s, const cu_impact_req *q, cu_impact_figs *f,
                             double *curve_cont, double *curve_cum);

cu_status cu_metric_impact_ws(cu_metrics_ws *ws, const cu_signal *s, const cu_impact_req *q, cu_impact_figs *f,
                              double *curve_cont, double *curve_cum)
{
    impact_clear(f);
    from_origin o;
    if (origin_open(s, &o) != CU_OK)
        return CU_ENOMEM;
    cu_status st = impact_core(ws, &o.s, q, f, curve_cont, curve_cum);
    if (o.t) { /* the times found, on the signal's clock; the peak's is a sample's own */
        if (f->i_peak < s->n && isfinite(f->t_peak))
            f->t_peak = s->t[f->i_peak];
        origin_back(&o, &f->clip_t_start);
        for (int w = 0; w < 2; w++) {
            origin_back(&o, &f->hic[w][1]);
            origin_back(&o, &f->hic[w][2]);
        }
    }
    origin_close(&o);
    return st;
}

static cu_status impact_core(cu_metrics_ws *ws, const cu_signal *s, const cu_impact_req *q, cu_impact_figs *f,
                             double *curve_cont, double *curve_cum)
{
    /* one check of the whole signal for every figure below (it was a tenth of the metrics' time
     * when each call checked it again) */
    double ymax;
    if (!signal_scan(s, &ymax))
        return CU_EINPUT;
    f->peak = first_at(s->y, s->n, ymax, &f->i_peak);
    f->t_peak = s->t[f->i_peak];
    cu_status st = clip_continuous_core(ws, s, q->clip_T_s, &f->clip, &f->clip_t_start, f->i_peak);
    if (st == CU_ENOMEM)
        return st;
    if (st != CU_OK)
        f->clip = f->clip_t_start = NAN;
    if (q->curve_nT > 0) {
        st = clip_curve_core(ws, s, q->curve_T_s, q->curve_nT, curve_cont, curve_cum);
        if (st == CU_ENOMEM)
            return st;
        f->curve_ok = st == CU_OK;
    }
    /* The cumulative clip is the curve's own where the curve has the duration: the sweep gives
     * the same level as the bracket search to rounding (both exact for the PL signal;
     * tests/test_metrics_fast.c holds them together to 1e-12), and the search is not run twice. */
    size_t kc = q->curve_nT;
    for (size_t k = 0; f->curve_ok && curve_cum && k < q->curve_nT; k++)
        if (q->curve_T_s[k] == q->clip_T_s)
            kc = k;
    if (kc < q->curve_nT) {
        f->clip_cum = curve_cum[kc];
    } else {
        st = clip_cumulative_core(ws, s, q->clip_T_s, &f->clip_cum, f->i_peak);
        if (st == CU_ENOMEM)
            return st;
        if (st != CU_OK)
            f->clip_cum = NAN;
    }
    if (q->hic_W_s[0] > 0 && q->hic_W_s[1] > 0 && isfinite(q->hic_W_s[0]) && isfinite(q->hic_W_s[1])) {
        hic_prefix h;
        if (hic_prefix_build(ws, s, f->i_peak, &h) != CU_OK)
            return CU_ENOMEM;
        for (int w = 0; w < 2; w++)
            hic_search(&h, q->hic_W_s[w], &f->hic[w][0], &f->hic[w][1], &f->hic[w][2]);
    }
    return CU_OK;
}
