/* test_metrics_speed.c -- the clip curve's component sweep (issue 14) against the definitions.
 *
 * cu_clip_curve follows the components of {y >= c} outward from the peaks when a signal has at
 * most 16 of them (metrics.c, clip_curve_peaks) and runs the sweep over every sorted vertex
 * otherwise.  The first path is what every simulated scene takes; these signals are built to
 * take it too -- a few humps, plateaus on top, at the valleys and at the ends, levels quantised
 * so that vertices of different humps tie, uneven steps, the scene's zero tail after a tiny
 * negative sample -- and signals around the 16-peak limit take both.  Each level is checked
 * three ways: against the single-duration searches (an exact algorithm of its own, 1e-12), and
 * against the definitions themselves, evaluated by brute force at the level found: the longest
 * component of {y >= c} (continuous) or the measure of {y >= c} (cumulative) must reach T just
 * below the level and fall short of it just above. */
#include <math.h>
#include <stdlib.h>

#include "metrics.h"
#include "tst.h"

typedef struct {
    double *t, *y;
    size_t n;
} psig;

static double prand(unsigned long long *st)
{
    *st = *st * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*st >> 11) / 9007199254740992.0;
}

/* The longest interval of {y >= c} (longest = 0) or the measure of {y >= c}, exact for the
 * piecewise-linear signal: each segment's part at or above c, summed over a run of segments that
 * touch (the run breaks where y < c at a vertex). */
static double level_set(const psig *s, double c, int longest)
{
    double best = 0.0, run = 0.0, total = 0.0;
    for (size_t k = 0; k + 1 < s->n; k++) {
        double a = s->y[k], b = s->y[k + 1], dt = s->t[k + 1] - s->t[k], part;
        if (a >= c && b >= c)
            part = dt;
        else if (a < c && b < c)
            part = 0.0;
        else
            part = dt * (fmax(a, b) - c) / fabs(b - a);
        total += part;
        if (a < c) /* the run through vertex k ended there */
            run = 0.0;
        run += part;
        if (run > best)
            best = run;
        if (b < c && a >= c) /* ends inside this segment */
            run = 0.0;
    }
    return longest ? best : total;
}

/* A signal of `humps` bumps of random heights and widths, levels rounded to a grid of step q
 * (0: not rounded), with a plateau of random length at the top of some humps, starting and
 * ending either on a plateau or on a slope, and now and then the scene's ending: a tiny
 * negative sample, then zeros. */
static psig few_humps(unsigned long long *st, int humps, double q)
{
    size_t n = 300 + (size_t)(prand(st) * 1500);
    psig s = {malloc(n * sizeof(double)), malloc(n * sizeof(double)), n};
    double h[8], c[8], w[8];
    for (int k = 0; k < humps; k++) {
        h[k] = 5.0 + 60.0 * prand(st);
        c[k] = (k + 0.5) / humps + 0.1 * (prand(st) - 0.5) / humps;
        w[k] = (0.15 + 0.3 * prand(st)) / humps;
    }
    double base = prand(st) < 0.3 ? 3.0 : 0.0, cap = prand(st) < 0.5 ? 0.9 : 2.0, tt = 0.0;
    int zero_tail = prand(st) < 0.3;
    for (size_t i = 0; i < n; i++) {
        s.t[i] = tt;
        tt += 2e-5 * (0.2 + prand(st)) * (prand(st) < 0.02 ? 40.0 : 1.0);
        double x = (double)i / (double)(n - 1), y = base;
        for (int k = 0; k < humps; k++) {
            double u = (x - c[k]) / w[k];
            y += h[k] * exp(-u * u);
        }
        double top = cap * 60.0; /* clipped: a plateau on the highest humps */
        y = y > top ? top : y;
        if (q > 0)
            y = q * floor(y / q + 0.5);
        s.y[i] = y;
    }
    if (zero_tail && n > 10) {
        s.y[n - 3] = -5e-13;
        s.y[n - 2] = 0.0;
        s.y[n - 1] = 0.0;
        s.t[n - 1] = s.t[n - 2] + 0.15 * (s.t[n - 2] - s.t[0]);
    }
    return s;
}

/* Local-maximum plateaus of the signal (the count the curve's path depends on). */
static int count_peaks(const psig *s)
{
    int np = 0, up = 1;
    for (size_t i = 1; i < s->n; i++) {
        if (s->y[i] > s->y[i - 1])
            up = 1;
        else if (s->y[i] < s->y[i - 1]) {
            np += up;
            up = 0;
        }
    }
    return np + up;
}

/* The curve of s against the single-duration searches and the brute-force definitions. */
static void check_curve(const psig *s)
{
    cu_signal v = {s->t, s->y, s->n};
    double D = s->t[s->n - 1] - s->t[0], scale = 0.0, T[24], cc[24], cu[24];
    for (size_t i = 0; i < s->n; i++)
        scale = fmax(scale, fabs(s->y[i]));
    scale += 1.0;
    T[0] = 0.0;
    for (int k = 1; k < 22; k++)
        T[k] = D * pow((double)k / 22.0, 1.5);
    T[22] = T[21]; /* a repeated duration */
    T[23] = D;     /* the whole record exactly */
    CHECK_INT(cu_clip_curve(&v, T, 24, cc, cu), CU_OK);
    const double h = 1e-9 * scale;
    for (int k = 0; k < 24; k++) {
        double c, u;
        CHECK_INT(cu_metric_clip_continuous(&v, T[k], &c, NULL), CU_OK);
        CHECK_INT(cu_metric_clip_cumulative(&v, T[k], &u), CU_OK);
        CHECK_NEAR(cc[k], c, 1e-12 * scale);
        CHECK_NEAR(cu[k], u, 1e-12 * scale);
        /* the definitions: reached just below the level, not just above it */
        const double tol = 1e-9 * D;
        CHECK(level_set(s, cc[k] - h, 1) >= T[k] - tol);
        CHECK(level_set(s, cc[k] + h, 1) < T[k] + tol || T[k] == 0.0);
        CHECK(level_set(s, cu[k] - h, 0) >= T[k] - tol);
        CHECK(level_set(s, cu[k] + h, 0) < T[k] + tol || T[k] == 0.0);
        CHECK(cu[k] >= cc[k] - 1e-12 * scale); /* cumulative >= continuous */
    }
    /* longer than the record: no level */
    double Tl[2] = {0.5 * D, D * (1.0 + 1e-6)}, cl[2], ul[2];
    CHECK_INT(cu_clip_curve(&v, Tl, 2, cl, ul), CU_OK);
    CHECK(isnan(cl[1]) && isnan(ul[1]) && !isnan(cl[0]) && !isnan(ul[0]));
}

TEST(clip_curve_of_few_humps_matches_the_definitions)
{
    unsigned long long st = 1414;
    const double grid[4] = {0.0, 0.5, 2.0, 7.0};
    int fast = 0;
    for (int rep = 0; rep < 160; rep++) {
        psig s = few_humps(&st, 1 + rep % 6, grid[(rep / 6) % 4]);
        fast += count_peaks(&s) <= 16;
        check_curve(&s);
        free(s.t);
        free(s.y);
    }
    CHECK(fast > 120); /* most of them take the component sweep */
}

TEST(clip_curve_around_the_peak_limit)
{
    /* a square-ish wave of k teeth with equal tops and valleys (ties across teeth): 15 to 18
     * peaks, the two paths on either side of the limit, and a long flat record */
    unsigned long long st = 77;
    for (int teeth = 14; teeth <= 18; teeth++) {
        size_t n = 40 * (size_t)teeth + 3;
        psig s = {malloc(n * sizeof(double)), malloc(n * sizeof(double)), n};
        double tt = 0.0;
        for (size_t i = 0; i < n; i++) {
            s.t[i] = tt;
            tt += 1e-5 * (0.5 + prand(&st));
            size_t ph = i % 40;
            s.y[i] = ph < 10 ? 2.0 * (double)ph : ph < 20 ? 20.0 : ph < 30 ? 20.0 - 2.0 * (double)(ph - 20) : 0.0;
            if (teeth % 2 && (i / 40) % 3 == 1)
                s.y[i] *= 0.5; /* lower teeth on some */
        }
        CHECK(count_peaks(&s) >= teeth);
        check_curve(&s);
        for (size_t i = 0; i < n; i++)
            s.y[i] = 4.0; /* constant: one plateau, every duration at that level */
        check_curve(&s);
        free(s.t);
        free(s.y);
    }
}

/* A clock far from 0 (a logger's, 1.7e9 s since 1970) changes no level of the curve: the same
 * signal on dyadic steps of 1/8192 s, so that every time difference is the same exact number at
 * both origins, gives the same curve to 1e-12 of its peak on both paths (a few humps; 20 teeth).
 * Lengths taken as differences of positions cancelled eps |t| ~ 2e-7 s there and put the
 * cumulative curve 2.3e-4 of the peak low (a review's finding). */
TEST(clip_curve_does_not_depend_on_the_clock_origin)
{
    unsigned long long st = 2718;
    for (int kind = 0; kind < 2; kind++) {
        size_t n = kind ? 803 : 400;
        double *t0 = malloc(n * sizeof(double)), *t1 = malloc(n * sizeof(double)), *y = malloc(n * sizeof(double));
        for (size_t i = 0; i < n; i++) {
            t0[i] = (double)i / 8192.0;
            t1[i] = 1.7e9 + t0[i];
            double ph = (double)(i % 40);
            y[i] = kind ? (ph < 20 ? ph : 40.0 - ph) * (1.0 + 0.3 * prand(&st))
                        : 50.0 * sin(3.14159 * (double)i / (double)n) * (1.0 + 0.4 * sin(0.05 * (double)i));
        }
        cu_signal a = {t0, y, n}, b = {t1, y, n};
        psig sa = {t0, y, n};
        CHECK(kind ? count_peaks(&sa) > 16 : count_peaks(&sa) <= 16);
        double T[12], ca[12], ua[12], cb[12], ub[12], peak = 0.0;
        for (int k = 0; k < 12; k++)
            T[k] = (t0[n - 1] - t0[0]) * (0.02 + 0.08 * k);
        for (size_t i = 0; i < n; i++)
            peak = fmax(peak, fabs(y[i]));
        CHECK_INT(cu_clip_curve(&a, T, 12, ca, ua), CU_OK);
        CHECK_INT(cu_clip_curve(&b, T, 12, cb, ub), CU_OK);
        for (int k = 0; k < 12; k++) {
            if (!(fabs(ca[k] - cb[k]) <= 1e-12 * peak) || !(fabs(ua[k] - ub[k]) <= 1e-12 * peak))
                tst_fail(__FILE__, __LINE__, "%s, T %.4g s: continuous %.15g / %.15g, cumulative %.15g / %.15g",
                         kind ? "20 teeth" : "few humps", T[k], ca[k], cb[k], ua[k], ub[k]);
        }
        free(t0);
        free(t1);
        free(y);
    }
}

/* Every metric of the library, not only the clip curve, on a clock far from 0: the single-duration
 * clips and HIC searched windows on positions (t + T, t_j - t_i) and lost eps |t| ~ 2e-7 s at a
 * logger's 1.7e9 s -- the 3 ms clip 5e-6 of the peak and HIC15 1.8e-5 off; only `cushion metrics`
 * shifted its records, a program on the library did not.  Now the library counts such a record's
 * times from its first sample: the same figures to 1e-12 at origins 0, 1.7e9 s and -1.7e9 s (the
 * same dyadic steps, so that every difference is the same number), the windows' times moved by
 * the origin, and a record starting at 0 read bit for bit as before. */
TEST(metrics_do_not_depend_on_the_clock_origin)
{
    const size_t n = 1600;
    const double origin[3] = {0.0, 1.7e9, -1.7e9};
    double *t[3], *y = malloc(n * sizeof(double)), fig[3][12];
    for (int o = 0; o < 3; o++)
        t[o] = malloc(n * sizeof(double));
    for (size_t i = 0; i < n; i++) {
        double s = (double)i / 8192.0; /* 0 ... 0.195 s */
        for (int o = 0; o < 3; o++)
            t[o][i] = origin[o] + s;
        y[i] = 40.0 * sin(3.14159 * (double)i / (double)n) * (1.0 + 0.3 * sin(0.07 * (double)i));
    }
    for (int o = 0; o < 3; o++) {
        cu_signal sg = {t[o], y, n};
        double *f = fig[o];
        CHECK_INT(cu_metric_clip_continuous(&sg, 3e-3, &f[0], &f[1]), CU_OK);
        CHECK_INT(cu_metric_clip_cumulative(&sg, 3e-3, &f[2]), CU_OK);
        CHECK_INT(cu_metric_hic(&sg, 0.015, &f[3], &f[4], &f[5]), CU_OK);
        cu_metrics_ws *ws = cu_metrics_ws_alloc();
        double r1[3], r2[3];
        CHECK_INT(cu_metric_hic_pair_ws(ws, &sg, 0.015, 0.036, r1, r2), CU_OK);
        f[6] = r2[0];
        f[7] = r2[1];
        cu_impact_req q = {3e-3, {0.015, 0.036}, NULL, 0};
        cu_impact_figs im;
        CHECK_INT(cu_metric_impact_ws(ws, &sg, &q, &im, NULL, NULL), CU_OK);
        f[8] = im.clip;
        f[9] = im.clip_t_start;
        f[10] = im.hic[0][0];
        f[11] = im.t_peak;
        CHECK(im.t_peak == t[o][im.i_peak]); /* a sample's own time */
        CHECK(r1[0] == f[3]);
        cu_metrics_ws_free(ws);
    }
    /* levels and HIC: the same; times: moved by the origin (to the digits a time there has) */
    const int is_time[12] = {0, 1, 0, 0, 1, 1, 0, 1, 0, 1, 0, 1};
    for (int o = 1; o < 3; o++)
        for (int k = 0; k < 12; k++) {
            double a = fig[0][k], b = is_time[k] ? fig[o][k] - origin[o] : fig[o][k];
            double tol = is_time[k] ? 4e-7 : 1e-12 * fmax(fabs(a), 1.0);
            if (!(fabs(a - b) <= tol))
                tst_fail(__FILE__, __LINE__, "figure %d at origin %.3g s: %.17g, at 0: %.17g", k, origin[o], fig[o][k],
                         a);
        }
    for (int o = 0; o < 3; o++)
        free(t[o]);
    free(y);
}
