/* test_metrics.c -- peak, clips, clip curve and HIC against closed forms, hand-computed
 * values and independent brute-force evaluations of the same definitions. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "metrics.h"
#include "tst.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- helpers ------------------------------------------------------------------------------ */

typedef struct {
    double *t, *y;
    size_t n;
} sig;

static sig sig_new(size_t n)
{
    sig s = {malloc(n * sizeof(double)), malloc(n * sizeof(double)), n};
    return s;
}

static void sig_free(sig *s)
{
    free(s->t);
    free(s->y);
    s->t = s->y = NULL;
}

static cu_signal view(const sig *s)
{
    cu_signal v = {s->t, s->y, s->n};
    return v;
}

/* Half-sine of amplitude A and duration D, n samples from 0 to D. */
static sig half_sine(double A, double D, size_t n)
{
    sig s = sig_new(n);
    for (size_t i = 0; i < n; i++) {
        s.t[i] = D * (double)i / (double)(n - 1);
        s.y[i] = A * sin(M_PI * s.t[i] / D);
    }
    s.y[0] = s.y[n - 1] = 0.0;
    return s;
}

/* A polyline through the given knots. */
static sig polyline(const double *t, const double *y, size_t n)
{
    sig s = sig_new(n);
    memcpy(s.t, t, n * sizeof *t);
    memcpy(s.y, y, n * sizeof *y);
    return s;
}

/* Deterministic pseudo-random numbers in [0, 1). */
static double rnd(unsigned long long *st)
{
    *st = *st * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*st >> 11) / 9007199254740992.0;
}

/* Longest interval on which y >= c (exact for the polyline). */
static double longest_above(const sig *s, double c)
{
    double best = 0, start = NAN;
    int have = 0;
    for (size_t k = 0; k + 1 < s->n; k++) {
        double ya = s->y[k], yb = s->y[k + 1], ta = s->t[k], tb = s->t[k + 1];
        if (k == 0 && ya >= c) {
            have = 1;
            start = ta;
        }
        if (ya >= c && yb >= c)
            continue;
        if (ya >= c && yb < c) { /* leaving */
            double x = ta + (tb - ta) * (ya - c) / (ya - yb);
            if (x - start > best)
                best = x - start;
            have = 0;
        } else if (ya < c && yb >= c) { /* entering */
            start = ta + (tb - ta) * (c - ya) / (yb - ya);
            have = 1;
        }
    }
    if (have && s->t[s->n - 1] - start > best)
        best = s->t[s->n - 1] - start;
    return best;
}

/* Measure of {t : y(t) >= c} (exact for the polyline). */
static double measure_above(const sig *s, double c)
{
    double m = 0;
    for (size_t k = 0; k + 1 < s->n; k++) {
        double ya = s->y[k], yb = s->y[k + 1], dt = s->t[k + 1] - s->t[k];
        double lo = fmin(ya, yb), hi = fmax(ya, yb);
        if (c <= lo)
            m += dt;
        else if (c < hi)
            m += dt * (hi - c) / (hi - lo);
    }
    return m;
}

/* Exact minimum of the polyline over [a, b]. */
static double window_min(const sig *s, double a, double b)
{
    double m = INFINITY;
    for (size_t k = 0; k + 1 < s->n; k++) {
        double ta = s->t[k], tb = s->t[k + 1];
        if (tb < a || ta > b)
            continue;
        double x0 = fmax(ta, a), x1 = fmin(tb, b);
        double y0 = s->y[k] + (s->y[k + 1] - s->y[k]) * (x0 - ta) / (tb - ta);
        double y1 = s->y[k] + (s->y[k + 1] - s->y[k]) * (x1 - ta) / (tb - ta);
        m = fmin(m, fmin(y0, y1));
    }
    return m;
}

/* Exhaustive HIC over the windows cu_metric_hic promises to search. */
static double hic_brute(const sig *s, double W)
{
    size_t n = s->n;
    double *C = malloc(n * sizeof *C);
    C[0] = 0;
    for (size_t k = 0; k + 1 < n; k++)
        C[k + 1] = C[k] + 0.5 * (s->t[k + 1] - s->t[k]) * (s->y[k] + s->y[k + 1]);
    double best = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t j = i + 1; j < n && s->t[j] - s->t[i] <= W; j++) {
            double I = C[j] - C[i], d = s->t[j] - s->t[i];
            if (I > 0)
                best = fmax(best, d * pow(I / d, 2.5));
        }
    for (size_t i = 0; i < n; i++) {
        double a = s->t[i], b = a + W;
        for (int side = 0; side < 2; side++) {
            if (side == 1) {
                b = s->t[i];
                a = b - W;
            }
            if (a < s->t[0] || b > s->t[n - 1])
                continue;
            double I = 0;
            for (size_t k = 0; k + 1 < n; k++) {
                double x0 = fmax(s->t[k], a), x1 = fmin(s->t[k + 1], b);
                if (x1 <= x0)
                    continue;
                double sl = (s->y[k + 1] - s->y[k]) / (s->t[k + 1] - s->t[k]);
                I += 0.5 * (x1 - x0) * (2 * s->y[k] + sl * (x0 - s->t[k] + x1 - s->t[k]));
            }
            if (I > 0)
                best = fmax(best, W * pow(I / W, 2.5));
        }
    }
    free(C);
    return best;
}

/* n samples, steps dt (lo + U(0,1)), y = b[0] + two Gaussian bumps (height, centre, width in
 * units of the record: b[1..3], b[4..6]) + noise * (U(0,1) - off). */
static sig bumps(unsigned long long *st, size_t n, double dt, double lo, const double b[7], double noise, double off)
{
    sig s = sig_new(n);
    double tt = 0;
    for (size_t i = 0; i < n; i++) {
        s.t[i] = tt;
        tt += dt * (lo + rnd(st));
        double x = (double)i / (double)n;
        s.y[i] = b[0] + b[1] * exp(-pow((x - b[2]) / b[3], 2)) + b[4] * exp(-pow((x - b[5]) / b[6], 2)) +
                 noise * (rnd(st) - off);
    }
    return s;
}

/* ---- HIC ---------------------------------------------------------------------------------- */

TEST(hic_rectangle_shorter_than_window)
{
    /* 80 g held for 10 ms: HIC36 = HIC15 = 80^2.5 * 0.010 = 572.433 */
    sig s = sig_new(101);
    for (size_t i = 0; i < s.n; i++) {
        s.t[i] = 1e-4 * (double)i;
        s.y[i] = 80.0;
    }
    cu_signal v = view(&s);
    double h, t1, t2;
    CHECK_INT(cu_metric_hic(&v, 0.036, &h, &t1, &t2), CU_OK);
    CHECK_NEAR(h, 572.43, 0.01);
    CHECK_REL(h, pow(80.0, 2.5) * 0.010, 1e-12);
    CHECK_NEAR(t1, 0.0, 1e-12);
    CHECK_NEAR(t2, 0.010, 1e-12);
    CHECK_INT(cu_metric_hic(&v, 0.015, &h, NULL, NULL), CU_OK);
    CHECK_REL(h, pow(80.0, 2.5) * 0.010, 1e-12);
    sig_free(&s);
}

TEST(hic_rectangle_longer_than_window)
{
    /* A = 50 g for D = 40 ms, on a sample grid that does not divide W: HIC = A^2.5 W */
    sig s = sig_new(301);
    for (size_t i = 0; i < s.n; i++) {
        s.t[i] = 0.040 * (double)i / 300.0;
        s.y[i] = 50.0;
    }
    cu_signal v = view(&s);
    double h, t1, t2;
    CHECK_INT(cu_metric_hic(&v, 0.015, &h, &t1, &t2), CU_OK);
    CHECK_REL(h, pow(50.0, 2.5) * 0.015, 1e-12);
    CHECK_NEAR(t2 - t1, 0.015, 1e-12);
    CHECK_INT(cu_metric_hic(&v, 0.036, &h, &t1, &t2), CU_OK);
    CHECK_REL(h, pow(50.0, 2.5) * 0.036, 1e-12);
    sig_free(&s);
}

TEST(hic_rectangle_with_baseline)
{
    /* A 10 ms plateau of 80 g inside a zero baseline with 1 us ramps: the plateau window gives
     * 572.433; adding the ramps cannot raise the mean enough to matter (stationarity needs
     * y(t1) = y(t2) = 0.6 mean). */
    double kt[] = {0.0, 0.020, 0.020 + 1e-6, 0.030 + 1e-6, 0.030 + 2e-6, 0.100};
    double ky[] = {0.0, 0.0, 80.0, 80.0, 0.0, 0.0};
    sig s = polyline(kt, ky, 6);
    cu_signal v = view(&s);
    double h36, h15;
    CHECK_INT(cu_metric_hic(&v, 0.036, &h36, NULL, NULL), CU_OK);
    CHECK_INT(cu_metric_hic(&v, 0.015, &h15, NULL, NULL), CU_OK);
    CHECK_NEAR(h36, 572.43, 0.01);
    CHECK_NEAR(h15, 572.43, 0.01);
    CHECK(h36 >= pow(80.0, 2.5) * 0.010 * (1 - 1e-12));
    sig_free(&s);
}

TEST(hic_short_spike_beats_long_window)
{
    /* A 100 g, 2 ms spike on a 20 g, 60 ms plateau: the best HIC36 window is not the longest.
     * 36 ms over the plateau + spike: mean = (20*36 + 80*2)/36 = 24.44 g -> 0.036*24.44^2.5 = 106.
     * The spike alone: 0.002 * 100^2.5 = 200 (widening it only adds 20 g < 0.6 * mean). */
    double kt[] = {0.0, 0.030, 0.030 + 1e-7, 0.032 + 1e-7, 0.032 + 2e-7, 0.060};
    double ky[] = {20.0, 20.0, 100.0, 100.0, 20.0, 20.0};
    sig s = polyline(kt, ky, 6);
    cu_signal v = view(&s);
    double h, t1, t2;
    CHECK_INT(cu_metric_hic(&v, 0.036, &h, &t1, &t2), CU_OK);
    CHECK_REL(h, 200.0, 1e-6);
    CHECK_NEAR(t1, 0.030, 1e-6);
    CHECK_NEAR(t2, 0.032, 1e-6);
    CHECK_REL(h, hic_brute(&s, 0.036), 1e-12);
    sig_free(&s);
}

TEST(hic_matches_exhaustive_search_on_random_signals)
{
    unsigned long long st = 12345;
    for (int rep = 0; rep < 30; rep++) {
        size_t n = 50 + (size_t)(rnd(&st) * 250);
        /* two bumps plus noise, some of it negative */
        const double bump[7] = {0, 60, 0.3, 0.08, 35, 0.7, 0.15};
        sig s = bumps(&st, n, 1e-4, 0.2, bump, 10, 0.4);
        cu_signal v = view(&s);
        double W = rep % 2 ? 0.015 : 0.036;
        if (rep % 5 == 0)
            W = 0.002;
        double h;
        CHECK_INT(cu_metric_hic(&v, W, &h, NULL, NULL), CU_OK);
        CHECK_REL(h, hic_brute(&s, W), 1e-12);
        sig_free(&s);
    }
}

TEST(pruned_searches_match_on_long_pulses)
{
    /* The clips and HIC prune by bounds over blocks of samples and stretches above a level; on
     * signals long enough for many blocks (a pulse with noise, two humps, pure noise) they must
     * still find what the exhaustive search (HIC) and the independent clip-curve sweep find. */
    unsigned long long st = 777;
    for (int rep = 0; rep < 6; rep++) {
        size_t n = 2000 + (size_t)(rnd(&st) * 600);
        /* one pulse, two pulses, noise only */
        const double shape[3][7] = {{0, 55, 0.4, 0.15, 0, 0.75, 0.05}, {0, 55, 0.4, 0.15, 50, 0.75, 0.05},
                                    {20, 0, 0.4, 0.15, 0, 0.75, 0.05}};
        sig s = bumps(&st, n, 4e-5, 0.5, shape[rep % 3], rep % 3 == 2 ? 5 : 0.5, 0.5);
        cu_signal v = view(&s);
        double W = rep % 2 ? 0.015 : 0.036, h;
        CHECK_INT(cu_metric_hic(&v, W, &h, NULL, NULL), CU_OK);
        CHECK_REL(h, hic_brute(&s, W), 1e-12);
        double T[3] = {1e-3, 3e-3, 2e-2}, cont[3], cum[3];
        CHECK_INT(cu_clip_curve(&v, T, 3, cont, cum), CU_OK);
        for (int k = 0; k < 3; k++) {
            double c, u;
            CHECK_INT(cu_metric_clip_continuous(&v, T[k], &c, NULL), CU_OK);
            CHECK_INT(cu_metric_clip_cumulative(&v, T[k], &u), CU_OK);
            CHECK_NEAR(c, cont[k], 1e-9);
            CHECK_NEAR(u, cum[k], 1e-9);
        }
        sig_free(&s);
    }
}

TEST(hic_negative_signal_and_bad_input)
{
    double kt[] = {0.0, 0.01, 0.02};
    double ky[] = {-1.0, -5.0, -1.0};
    sig s = polyline(kt, ky, 3);
    cu_signal v = view(&s);
    double h = -1;
    CHECK_INT(cu_metric_hic(&v, 0.015, &h, NULL, NULL), CU_OK);
    CHECK_NEAR(h, 0.0, 0.0);
    CHECK_INT(cu_metric_hic(&v, 0.0, &h, NULL, NULL), CU_EINPUT);
    s.t[2] = 0.01; /* repeated time */
    CHECK_INT(cu_metric_hic(&v, 0.015, &h, NULL, NULL), CU_EINPUT);
    v.n = 1;
    CHECK_INT(cu_metric_hic(&v, 0.015, &h, NULL, NULL), CU_EINPUT);
    sig_free(&s);
}

/* ---- clips -------------------------------------------------------------------------------- */

TEST(peak_value_and_time)
{
    double kt[] = {0.0, 0.001, 0.002, 0.003};
    double ky[] = {1.0, 7.0, 3.0, 7.0};
    sig s = polyline(kt, ky, 4);
    cu_signal v = view(&s);
    double at;
    CHECK_NEAR(cu_metric_peak(&v, &at), 7.0, 0.0);
    CHECK_NEAR(at, 0.001, 0.0); /* first occurrence */
    sig_free(&s);
}

TEST(clip_altair_half_sine)
{
    /* 10 ms unit half-sine, 3 ms: the level held from 3.5 to 6.5 ms is cos(0.15 pi) = 0.891007 */
    sig s = half_sine(1.0, 0.010, 10001);
    cu_signal v = view(&s);
    double c, ts, cc;
    CHECK_INT(cu_metric_clip_continuous(&v, 0.003, &c, &ts), CU_OK);
    CHECK_NEAR(c, 0.89101, 5e-6);
    CHECK_NEAR(c, cos(M_PI * 0.15), 1e-7);
    CHECK_NEAR(ts, 0.0035, 1e-7);
    /* one hump: the cumulative clip is the same */
    CHECK_INT(cu_metric_clip_cumulative(&v, 0.003, &cc), CU_OK);
    CHECK_NEAR(cc, c, 1e-9);
    sig_free(&s);
}

TEST(clip_two_triangles_continuous_vs_cumulative)
{
    /* Triangle 50 g over 0..4 ms, zero for 2 ms, triangle 40 g over 6..10 ms.
     * Continuous 3 ms: the wider hump at c has width 4 (1 - c/50) ms = 3 -> c = 12.5.
     * Cumulative 3 ms (c <= 40): 4 (1 - c/50) + 4 (1 - c/40) = 3 -> c = 5 / 0.18 = 27.78. */
    double kt[] = {0.0, 0.002, 0.004, 0.006, 0.008, 0.010};
    double ky[] = {0.0, 50.0, 0.0, 0.0, 40.0, 0.0};
    sig s = polyline(kt, ky, 6);
    cu_signal v = view(&s);
    double c, cc, ts;
    CHECK_INT(cu_metric_clip_continuous(&v, 0.003, &c, &ts), CU_OK);
    CHECK_NEAR(c, 12.5, 1e-9);
    CHECK_NEAR(ts, 0.0005, 1e-12);
    CHECK_INT(cu_metric_clip_cumulative(&v, 0.003, &cc), CU_OK);
    CHECK_NEAR(cc, 5.0 / 0.18, 1e-9);
    sig_free(&s);
}

TEST(clip_two_plateaus_cumulative_jump)
{
    /* Trapezoids: 50 g plateau 1..3 ms (ramps 1 ms), 40 g plateau 7..9 ms.
     * Continuous 3 ms: width 4 - 2c/50 = 3 -> 25.  Cumulative: just above 40 only the first
     * hump counts (2.4 ms < 3); at 40 the second plateau adds 2 ms -> 4.4 ms: the clip is 40. */
    double kt[] = {0.0, 0.001, 0.003, 0.004, 0.006, 0.007, 0.009, 0.010};
    double ky[] = {0.0, 50.0, 50.0, 0.0, 0.0, 40.0, 40.0, 0.0};
    sig s = polyline(kt, ky, 8);
    cu_signal v = view(&s);
    double c, cc;
    CHECK_INT(cu_metric_clip_continuous(&v, 0.003, &c, NULL), CU_OK);
    CHECK_NEAR(c, 25.0, 1e-9);
    CHECK_INT(cu_metric_clip_cumulative(&v, 0.003, &cc), CU_OK);
    CHECK_NEAR(cc, 40.0, 1e-12);
    sig_free(&s);
}

TEST(clip_duration_limits)
{
    double kt[] = {0.0, 0.001, 0.002};
    double ky[] = {1.0, 3.0, 2.0};
    sig s = polyline(kt, ky, 3);
    cu_signal v = view(&s);
    double c;
    CHECK_INT(cu_metric_clip_continuous(&v, 0.0021, &c, NULL), CU_EINPUT);
    CHECK_INT(cu_metric_clip_cumulative(&v, 0.0021, &c), CU_EINPUT);
    CHECK_INT(cu_metric_clip_continuous(&v, -1e-3, &c, NULL), CU_EINPUT);
    CHECK_INT(cu_metric_clip_continuous(&v, 0.002, &c, NULL), CU_OK);
    CHECK_NEAR(c, 1.0, 0.0);
    CHECK_INT(cu_metric_clip_cumulative(&v, 0.002, &c), CU_OK);
    CHECK_NEAR(c, 1.0, 1e-12);
    CHECK_INT(cu_metric_clip_continuous(&v, 0.0, &c, NULL), CU_OK);
    CHECK_NEAR(c, 3.0, 0.0);
    CHECK_INT(cu_metric_clip_cumulative(&v, 0.0, &c), CU_OK);
    CHECK_NEAR(c, 3.0, 0.0);
    sig_free(&s);
}

TEST(clip_independent_of_sampling)
{
    /* The same 60 g, 40 ms half-sine at 2 kHz-ish and at 1 MHz: clips agree to the
     * interpolation error of the coarse grid (A (pi h / D)^2 / 8 ~ 0.01 g). */
    sig a = half_sine(60.0, 0.040, 81), b = half_sine(60.0, 0.040, 40001);
    cu_signal va = view(&a), vb = view(&b);
    double ca, cb, xa, xb;
    CHECK_INT(cu_metric_clip_continuous(&va, 0.003, &ca, NULL), CU_OK);
    CHECK_INT(cu_metric_clip_continuous(&vb, 0.003, &cb, NULL), CU_OK);
    CHECK_NEAR(ca, cb, 0.02);
    CHECK_NEAR(cb, 60.0 * cos(M_PI * 0.0015 / 0.040), 1e-5);
    CHECK_INT(cu_metric_clip_cumulative(&va, 0.003, &xa), CU_OK);
    CHECK_INT(cu_metric_clip_cumulative(&vb, 0.003, &xb), CU_OK);
    CHECK_NEAR(xa, xb, 0.02);
    sig_free(&a);
    sig_free(&b);
}

TEST(clip_collinear_sample_changes_nothing)
{
    /* Insert a sample on a segment (exactly on the line): every clip is unchanged; a window
     * start not on the grid (3 ms does not divide the spacing) must not matter either. */
    double kt[] = {0.0, 0.0013, 0.0041, 0.0057, 0.0090, 0.0107};
    double ky[] = {0.0, 37.0, 52.0, 21.0, 44.0, 0.0};
    sig s = polyline(kt, ky, 6);
    double kt2[7], ky2[7];
    memcpy(kt2, kt, 3 * sizeof(double));
    memcpy(ky2, ky, 3 * sizeof(double));
    kt2[3] = 0.0049; /* on the segment 0.0041 .. 0.0057: y = 52 - 31 * 0.5 = 36.5 */
    ky2[3] = 36.5;
    memcpy(kt2 + 4, kt + 3, 3 * sizeof(double));
    memcpy(ky2 + 4, ky + 3, 3 * sizeof(double));
    sig s2 = polyline(kt2, ky2, 7);
    cu_signal v = view(&s), v2 = view(&s2);
    double durs[] = {0.0, 0.0005, 0.001, 0.002, 0.003, 0.0045, 0.006, 0.008, 0.0107};
    for (size_t k = 0; k < sizeof durs / sizeof durs[0]; k++) {
        double c1, c2, u1, u2;
        CHECK_INT(cu_metric_clip_continuous(&v, durs[k], &c1, NULL), CU_OK);
        CHECK_INT(cu_metric_clip_continuous(&v2, durs[k], &c2, NULL), CU_OK);
        CHECK_NEAR(c1, c2, 1e-12);
        CHECK_INT(cu_metric_clip_cumulative(&v, durs[k], &u1), CU_OK);
        CHECK_INT(cu_metric_clip_cumulative(&v2, durs[k], &u2), CU_OK);
        CHECK_NEAR(u1, u2, 1e-12);
    }
    double cur1[9], cur2[9], cum1[9], cum2[9];
    CHECK_INT(cu_clip_curve(&v, durs, 9, cur1, cum1), CU_OK);
    CHECK_INT(cu_clip_curve(&v2, durs, 9, cur2, cum2), CU_OK);
    for (int k = 0; k < 9; k++) {
        CHECK_NEAR(cur1[k], cur2[k], 1e-12);
        CHECK_NEAR(cum1[k], cum2[k], 1e-12);
    }
    /* HIC only looks at sample times: a new sample can only add windows. */
    double h1, h2;
    CHECK_INT(cu_metric_hic(&v, 0.015, &h1, NULL, NULL), CU_OK);
    CHECK_INT(cu_metric_hic(&v2, 0.015, &h2, NULL, NULL), CU_OK);
    CHECK(h2 >= h1 * (1 - 1e-12));
    sig_free(&s);
    sig_free(&s2);
}

TEST(clip_matches_definitions_on_random_signals)
{
    /* Against the definitions themselves: D(c) >= T at the returned level, and no longer at a
     * slightly higher level; the same for the measure M(c); the returned window start really
     * holds the level. */
    unsigned long long st = 99;
    for (int rep = 0; rep < 200; rep++) {
        size_t n = 3 + (size_t)(rnd(&st) * 60);
        sig s = sig_new(n);
        double tt = 0;
        for (size_t i = 0; i < n; i++) {
            s.t[i] = tt;
            tt += 1e-4 * (0.05 + rnd(&st));
            s.y[i] = rep % 3 == 0 ? floor(rnd(&st) * 5) * 10 : 100 * rnd(&st); /* ties too */
        }
        double dur = s.t[n - 1] - s.t[0];
        cu_signal v = view(&s);
        for (int q = 0; q < 6; q++) {
            double T = dur * rnd(&st);
            double c, ts, u;
            CHECK_INT(cu_metric_clip_continuous(&v, T, &c, &ts), CU_OK);
            CHECK(longest_above(&s, c) >= T * (1 - 1e-9) - 1e-15);
            CHECK(longest_above(&s, c + 1e-7) < T);
            CHECK(ts >= s.t[0] && ts + T <= s.t[n - 1] + 1e-15);
            CHECK_NEAR(window_min(&s, ts, fmin(ts + T, s.t[n - 1])), c, 1e-9);
            CHECK_INT(cu_metric_clip_cumulative(&v, T, &u), CU_OK);
            CHECK(measure_above(&s, u) >= T * (1 - 1e-9) - 1e-15);
            CHECK(measure_above(&s, u + 1e-7) < T);
            CHECK(u >= c - 1e-9); /* one interval is part of the total */
        }
        sig_free(&s);
    }
}

/* ---- clip curve --------------------------------------------------------------------------- */

TEST(clip_curve_half_sine_closed_form)
{
    const double A = 45.0, D = 0.080;
    sig s = half_sine(A, D, 16001);
    cu_signal v = view(&s);
    double T[40], cont[40], cum[40];
    for (int k = 0; k < 40; k++)
        T[k] = D * k / 39.0;
    CHECK_INT(cu_clip_curve(&v, T, 40, cont, cum), CU_OK);
    for (int k = 0; k < 40; k++) {
        double ref = A * cos(M_PI * T[k] / (2 * D));
        CHECK_NEAR(cont[k], ref, 1e-5);
        CHECK_NEAR(cum[k], ref, 1e-5); /* one hump */
    }
    CHECK_NEAR(cont[0], A, 1e-12); /* c(0) = peak */
    sig_free(&s);
}

TEST(clip_curve_rectangle)
{
    /* 60 g for 10 ms on a zero baseline (1 us ramps), 50 ms of signal: the curve is 60 g up to
     * the length of the rectangle, then the baseline; beyond the signal, undefined (NaN). */
    double kt[] = {0.0, 0.010, 0.010 + 1e-6, 0.020 + 1e-6, 0.020 + 2e-6, 0.050};
    double ky[] = {0.0, 0.0, 60.0, 60.0, 0.0, 0.0};
    sig s = polyline(kt, ky, 6);
    cu_signal v = view(&s);
    double T[] = {0.0, 0.001, 0.003, 0.0099, 0.010, 0.0105, 0.015, 0.030, 0.050, 0.060};
    double cont[10], cum[10];
    CHECK_INT(cu_clip_curve(&v, T, 10, cont, cum), CU_OK);
    for (int k = 0; k <= 4; k++) {
        CHECK_NEAR(cont[k], 60.0, 1e-12);
        CHECK_NEAR(cum[k], 60.0, 1e-12);
    }
    for (int k = 5; k <= 8; k++) {
        CHECK_NEAR(cont[k], 0.0, 1e-12);
        CHECK_NEAR(cum[k], 0.0, 1e-12);
    }
    CHECK(isnan(cont[9]) && isnan(cum[9]));
    sig_free(&s);
}

TEST(clip_curve_two_triangles_by_hand)
{
    /* As in clip_two_triangles_continuous_vs_cumulative.  Continuous: 50 (1 - T/4 ms) up to
     * 4 ms, then 0 (the gap) up to 10 ms.  Cumulative: 50 (1 - T/4 ms) while only the first hump
     * is above (T <= 0.8 ms), then (8 ms - T) / 0.18 ms up to 8 ms, then 0. */
    double kt[] = {0.0, 0.002, 0.004, 0.006, 0.008, 0.010};
    double ky[] = {0.0, 50.0, 0.0, 0.0, 40.0, 0.0};
    sig s = polyline(kt, ky, 6);
    cu_signal v = view(&s);
    double T[] = {0.0, 0.0004, 0.0008, 0.001, 0.002, 0.003, 0.004, 0.005, 0.008, 0.009, 0.010};
    size_t nT = sizeof T / sizeof T[0];
    double cont[11], cum[11];
    CHECK_INT(cu_clip_curve(&v, T, nT, cont, cum), CU_OK);
    for (size_t k = 0; k < nT; k++) {
        double ms = T[k] * 1e3;
        double rc = ms <= 4 ? 50 * (1 - ms / 4) : 0.0;
        double ru = ms <= 0.8 ? 50 * (1 - ms / 4) : (ms <= 8 ? (8 - ms) / 0.18 : 0.0);
        CHECK_NEAR(cont[k], rc, 1e-9);
        CHECK_NEAR(cum[k], ru, 1e-9);
    }
    CHECK(cum[5] > cont[5] + 15); /* at 3 ms: 27.78 against 12.5 */
    sig_free(&s);
}

TEST(clip_curve_equals_single_duration_functions)
{
    unsigned long long st = 4242;
    for (int rep = 0; rep < 100; rep++) {
        size_t n = 2 + (size_t)(rnd(&st) * 300);
        sig s = sig_new(n);
        double tt = 0;
        for (size_t i = 0; i < n; i++) {
            s.t[i] = tt;
            tt += 1e-4 * (0.05 + rnd(&st));
            s.y[i] = rep % 4 == 0 ? floor(rnd(&st) * 4) * 5 : 80 * sin(i * 0.05) + 30 * rnd(&st);
        }
        double dur = s.t[n - 1] - s.t[0];
        double T[25], cont[25], cum[25], only[25];
        for (int k = 0; k < 24; k++)
            T[k] = dur * k / 24.0;
        T[24] = dur;
        cu_signal v = view(&s);
        CHECK_INT(cu_clip_curve(&v, T, 25, cont, cum), CU_OK);
        CHECK_INT(cu_clip_curve(&v, T, 25, only, NULL), CU_OK);
        for (int k = 0; k < 25; k++) {
            double c, u;
            CHECK_INT(cu_metric_clip_continuous(&v, T[k], &c, NULL), CU_OK);
            CHECK_INT(cu_metric_clip_cumulative(&v, T[k], &u), CU_OK);
            CHECK_NEAR(cont[k], c, 1e-9);
            CHECK_NEAR(cum[k], u, 1e-9);
            CHECK_NEAR(only[k], cont[k], 0.0);
            if (k > 0) {
                CHECK(cont[k] <= cont[k - 1]);
                CHECK(cum[k] <= cum[k - 1]);
            }
        }
        CHECK_NEAR(cont[0], cu_metric_peak(&v, NULL), 0.0);
        sig_free(&s);
    }
}

TEST(clip_curve_rejects_bad_grid)
{
    sig s = half_sine(1.0, 0.01, 11);
    cu_signal v = view(&s);
    double T[] = {0.0, 0.002, 0.001};
    double c[3];
    CHECK_INT(cu_clip_curve(&v, T, 3, c, NULL), CU_EINPUT);
    double T2[] = {-0.001, 0.002};
    CHECK_INT(cu_clip_curve(&v, T2, 2, c, c), CU_EINPUT);
    sig_free(&s);
}
