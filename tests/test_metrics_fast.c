/* test_metrics_fast.c -- the pruned metric searches of issue 14 against brute-force oracles.
 *
 * HIC's block search skips windows by bounds (a row bound per start block, the pair bound and
 * the sharper concave-line test of hic_pair_cannot_win, metrics.c); a bound that is wrong by
 * a little skips the winning window and the figure comes out low with nothing to show it.  So
 * every signal here -- scene-like broad pulses, where the bounds are weakest, plateaus (exact
 * ties), two humps of nearly equal HIC, spikes, noise around zero, very uneven sampling,
 * extreme scales -- is searched exhaustively too, over the very windows cu_metric_hic promises
 * (every pair of samples at most W apart, every window of length W anchored at a sample), with
 * integrals evaluated another way (the interpolant's running integral at any time), and the two
 * must agree to 1e-12; the window reported must have the HIC reported.  The one-call figures
 * (cu_metric_impact_ws) must be the single calls' numbers, and the clip curve the per-duration
 * clips', on the same signals. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "metrics.h"
#include "simulate.h"
#include "tst.h"

/* A signal whose samples this file owns: t and y in one block (t first). */
typedef struct {
    double *t, *y;
    size_t n;
} fsig;

static fsig fsig_new(size_t n)
{
    double *b = malloc(2 * n * sizeof *b);
    return (fsig){b, b + n, n};
}

static void fsig_free(fsig *s) { free(s->t); }

static double urand(unsigned long long *st)
{
    *st = *st * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*st >> 11) / 9007199254740992.0;
}

/* Integral of the piecewise-linear signal from t[0] to x (t[0] <= x <= t[n-1]), with C[] the
 * integrals at the samples; k is a hint (a segment at or before x), moved forward. */
static double integral_to(const fsig *s, const double *C, size_t *k, double x)
{
    while (*k + 2 < s->n && s->t[*k + 1] <= x)
        (*k)++;
    size_t j = *k;
    double ta = s->t[j], tb = s->t[j + 1];
    double yx = s->y[j] + (s->y[j + 1] - s->y[j]) * (x - ta) / (tb - ta);
    return C[j] + 0.5 * (x - ta) * (s->y[j] + yx);
}

/* The integral of the signal from t[0] to every sample (trapezoids: exact for the interpolant);
 * the caller frees it. */
static double *running_integral(const fsig *s)
{
    double *C = malloc(s->n * sizeof *C);
    C[0] = 0.0;
    for (size_t k = 0; k + 1 < s->n; k++)
        C[k + 1] = C[k] + 0.5 * (s->t[k + 1] - s->t[k]) * (s->y[k] + s->y[k + 1]);
    return C;
}

/* I^5 / d^3 > bI^5 / bd^3, by plain products (HIC = d (I/d)^2.5 is monotone in it). */
static int better(double I, double d, double bI, double bd)
{
    double a = I * I, b = bI * bI;
    return a * a * I * (bd * bd * bd) > b * b * bI * (d * d * d);
}

/* The oracle: HIC by exhaustion over the promised windows.  The windows are compared by
 * I^5 / d^3 (monotone in HIC) and the best one's HIC taken with pow at the end. */
static double hic_exhaustive(const fsig *s, double W)
{
    size_t n = s->n;
    double *C = running_integral(s);
    double bI = 0.0, bd = 1.0; /* best window so far: I^5 / d^3 = bI^5 / bd^3 (0: none) */
    for (size_t i = 0; i < n; i++)
        for (size_t j = i + 1; j < n && s->t[j] - s->t[i] <= W; j++) {
            double I = C[j] - C[i], d = s->t[j] - s->t[i];
            if (I > 0 && better(I, d, bI, bd))
                bI = I, bd = d;
        }
    size_t ka = 0, kb = 0;
    for (size_t i = 0; i < n; i++) {
        double a = s->t[i], b = a + W; /* starting at sample i */
        if (b <= s->t[n - 1]) {
            double I = integral_to(s, C, &kb, b) - C[i];
            if (I > 0 && better(I, W, bI, bd))
                bI = I, bd = W;
        }
        b = s->t[i], a = b - W; /* ending at sample i */
        if (a >= s->t[0]) {
            double I = C[i] - integral_to(s, C, &ka, a);
            if (I > 0 && better(I, W, bI, bd))
                bI = I, bd = W;
        }
    }
    free(C);
    return bI > 0 ? bd * pow(bI / bd, 2.5) : 0.0;
}

/* HIC of the window [a, b] of the signal. */
static double hic_of_window(const fsig *s, double a, double b)
{
    size_t k = 0;
    double *C = running_integral(s);
    double Ia = integral_to(s, C, &k, a);
    double I = integral_to(s, C, &k, b) - Ia;
    free(C);
    return I > 0 && b > a ? (b - a) * pow(I / (b - a), 2.5) : 0.0;
}

/* Checks one signal at one window limit: value against the oracle, window against its value. */
static void check_hic(const fsig *s, double W)
{
    cu_signal v = {s->t, s->y, s->n};
    double h, t1, t2;
    CHECK_INT(cu_metric_hic(&v, W, &h, &t1, &t2), CU_OK);
    double ref = hic_exhaustive(s, W);
    if (ref == 0.0) {
        CHECK(h == 0.0);
        return;
    }
    CHECK_REL(h, ref, 1e-12);
    CHECK(t1 >= s->t[0] && t2 <= s->t[s->n - 1] && t2 > t1);
    CHECK(t2 - t1 <= W * (1 + 1e-12));
    CHECK_REL(hic_of_window(s, t1, t2), h, 1e-12);
}

/* A scene-like pulse: rise, broad top with a slow ripple, fall, then zeros; uneven steps. */
static fsig broad_pulse(unsigned long long *st, size_t n, double dt, double peak, double ripple, double noise)
{
    fsig s = fsig_new(n);
    double tt = 0.0;
    for (size_t i = 0; i < n; i++) {
        s.t[i] = tt;
        tt += dt * (0.5 + urand(st));
        double x = (double)i / (double)n;
        double y = x < 0.8 ? peak * sin(3.14159265358979 * x / 0.8) * (1.0 + ripple * sin(40.0 * x)) : 0.0;
        s.y[i] = y + noise * (urand(st) - 0.5);
    }
    return s;
}

TEST(hic_fast_matches_exhaustive_on_scene_like_pulses)
{
    unsigned long long st = 2026;
    /* 5000 samples 20 us apart: the SP 16 scene's length and sampling, a broad top where most
     * windows near the best are within a few per cent of it (the bounds' hardest case) */
    for (int rep = 0; rep < 4; rep++) {
        fsig s = broad_pulse(&st, rep < 2 ? 5000 : 2500, 2e-5, 55.0, rep % 2 ? 0.03 : 0.0, rep == 3 ? 0.5 : 0.0);
        check_hic(&s, 0.015);
        check_hic(&s, 0.036);
        fsig_free(&s);
    }
}

/* Signals of eight kinds that stress the searches' bounds and the sweep's bookkeeping. */
static fsig adversarial(unsigned long long *st, int kind)
{
    size_t n = 200 + (size_t)(urand(st) * 1200);
    fsig s = fsig_new(n);
    double tt = 0.0;
    for (size_t i = 0; i < n; i++) {
        s.t[i] = tt;
        double dt = 5e-5;
        if (kind == 5) /* very uneven: mostly tiny steps, now and then a long one */
            dt = urand(st) < 0.05 ? 3e-3 * urand(st) + 1e-9 : 1e-6 + 1e-5 * urand(st);
        else
            dt *= 0.2 + urand(st);
        tt += dt;
        double x = (double)i / (double)n, y;
        switch (kind) {
        case 0: y = 40.0; break;                                  /* plateau: ties everywhere */
        case 1: y = 50.0 * exp(-pow((x - 0.25) / 0.08, 2)) + 50.0 * exp(-pow((x - 0.75) / 0.08, 2)); break;
        case 2: y = 20.0 + (i == n / 3 ? 900.0 : 0.0); break;     /* one spike on a baseline */
        case 3: y = 30.0 * (urand(st) - 0.45); break;             /* noise around zero */
        case 4: y = (i / 37) % 2 ? 60.0 : -5.0; break;            /* square wave: equal levels */
        case 5: y = 45.0 * sin(6.0 * x) + 10.0 * urand(st); break;
        case 6: y = -10.0 - urand(st); break;                     /* never positive: HIC 0 */
        default: y = 70.0 * x * (1 - x) * 4 + 3.0 * sin(900.0 * x); break;
        }
        s.y[i] = y;
    }
    return s;
}

TEST(hic_fast_matches_exhaustive_on_adversarial_signals)
{
    unsigned long long st = 99;
    for (int rep = 0; rep < 40; rep++) {
        fsig s = adversarial(&st, rep % 8);
        check_hic(&s, 0.015);
        check_hic(&s, 0.036);
        check_hic(&s, 0.002);
        fsig_free(&s);
    }
}

TEST(clip_curve_matches_single_durations_on_adversarial_signals)
{
    /* the sweep's fast visit (one vertex extending one run) and its general code meet on every
     * kind: ties (plateau, square wave) take the general code, flanks the fast one */
    unsigned long long st = 4242;
    for (int rep = 0; rep < 32; rep++) {
        fsig s = adversarial(&st, rep % 8);
        cu_signal v = {s.t, s.y, s.n};
        double D = s.t[s.n - 1] - s.t[0], T[12], cc[12], cu[12], scale = 0.0;
        for (int k = 0; k < 12; k++)
            T[k] = k == 11 ? D : D * k / 11.0; /* up to the whole record, exactly */
        for (size_t i = 0; i < s.n; i++)
            scale = fmax(scale, fabs(s.y[i]));
        CHECK_INT(cu_clip_curve(&v, T, 12, cc, cu), CU_OK);
        for (int k = 0; k < 12; k++) {
            double c, u;
            CHECK_INT(cu_metric_clip_continuous(&v, T[k], &c, NULL), CU_OK);
            CHECK_INT(cu_metric_clip_cumulative(&v, T[k], &u), CU_OK);
            CHECK_NEAR(cc[k], c, 1e-12 * scale);
            CHECK_NEAR(cu[k], u, 1e-12 * scale);
        }
        fsig_free(&s);
    }
}

TEST(hic_fast_is_scale_free)
{
    /* the bounds' margins are relative: a pulse in other units (kilo-g, microseconds) gives
     * the oracle's value there too */
    unsigned long long st = 5;
    const double ys[3] = {1e-3, 1.0, 1e4}, ts[3] = {1e-3, 1.0, 50.0};
    for (int k = 0; k < 3; k++) {
        fsig s = broad_pulse(&st, 1500, 4e-5 * ts[k], 55.0 * ys[k], 0.02, 0.0);
        check_hic(&s, 0.015 * ts[k]);
        check_hic(&s, 0.036 * ts[k]);
        fsig_free(&s);
    }
}

TEST(hic_fast_matches_exhaustive_on_the_sp16_scene)
{
    cu_scene sc;
    cu_error e;
    CHECK_INT(cu_scene_load("cases/sp16/central-150kg-16m.yaml", &sc, &e), CU_OK);
    cu_sim_opts o = {CU_SIM_HIC, 0.0};
    cu_sim_result r;
    cu_series se;
    CHECK_INT(cu_simulate(&sc, &o, &r, &se, &e), CU_OK);
    fsig s = {se.t_s, se.accel_g, se.n};
    CHECK_REL(r.hic15, hic_exhaustive(&s, 0.015), 1e-12);
    CHECK_REL(r.hic36, hic_exhaustive(&s, 0.036), 1e-12);
    CHECK_REL(hic_of_window(&s, r.hic36_t1_s, r.hic36_t2_s), r.hic36, 1e-12);
    cu_series_free(&se);
}

static int same(double a, double b) { return a == b || (isnan(a) && isnan(b)); }

/* The one-call figures are the single calls' numbers; the cumulative clip comes from the curve
 * and agrees with the bracket search to 1e-12 of the signal's scale. */
TEST(impact_figures_equal_single_calls)
{
    unsigned long long st = 31337;
    const double T[5] = {0.0, 1e-3, 3e-3, 1e-2, 2e-2}; /* all within every signal's length */
    for (int rep = 0; rep < 12; rep++) {
        fsig s;
        if (rep % 3 != 2) {
            s = broad_pulse(&st, 800 + 300 * (size_t)rep, 3e-5, 50.0, 0.05 * (rep % 2), rep % 4 == 1 ? 2.0 : 0.0);
        } else { /* noise, negative values, uneven steps */
            s = fsig_new(1500);
            double tt = 0;
            for (size_t i = 0; i < s.n; i++) {
                s.t[i] = tt;
                tt += 1e-5 + 1e-4 * urand(&st);
                s.y[i] = 20.0 * (urand(&st) - 0.3);
            }
        }
        cu_signal v = {s.t, s.y, s.n};
        cu_metrics_ws *ws = cu_metrics_ws_alloc();
        cu_impact_req q = {3e-3, {15e-3, 36e-3}, T, 5};
        cu_impact_figs f;
        double cc[5], cu[5], c1[5], u1[5];
        CHECK_INT(cu_metric_impact_ws(ws, &v, &q, &f, cc, cu), CU_OK);
        CHECK(f.curve_ok);
        double t_at, lvl, ts, cum, h[3];
        CHECK(f.peak == cu_metric_peak(&v, &t_at) && f.t_peak == t_at);
        CHECK_INT(cu_metric_clip_continuous(&v, 3e-3, &lvl, &ts), CU_OK);
        CHECK(f.clip == lvl && f.clip_t_start == ts);
        CHECK_INT(cu_metric_clip_cumulative(&v, 3e-3, &cum), CU_OK);
        double scale = fabs(f.peak) + 1.0;
        CHECK_NEAR(f.clip_cum, cum, 1e-12 * scale);
        CHECK_INT(cu_metric_hic(&v, 15e-3, &h[0], &h[1], &h[2]), CU_OK);
        CHECK(f.hic[0][0] == h[0] && f.hic[0][1] == h[1] && f.hic[0][2] == h[2]);
        CHECK_INT(cu_metric_hic(&v, 36e-3, &h[0], &h[1], &h[2]), CU_OK);
        CHECK(f.hic[1][0] == h[0] && f.hic[1][1] == h[1] && f.hic[1][2] == h[2]);
        CHECK_INT(cu_clip_curve(&v, T, 5, c1, u1), CU_OK);
        for (int k = 0; k < 5; k++) {
            CHECK(same(cc[k], c1[k]) && same(cu[k], u1[k]));
            /* and the curve against the single-duration searches */
            CHECK_INT(cu_metric_clip_continuous(&v, T[k], &lvl, NULL), CU_OK);
            CHECK_NEAR(cc[k], lvl, 1e-12 * scale);
            CHECK_INT(cu_metric_clip_cumulative(&v, T[k], &cum), CU_OK);
            CHECK_NEAR(cu[k], cum, 1e-12 * scale);
        }
        cu_metrics_ws_free(ws);
        fsig_free(&s);
    }
}

TEST(impact_figures_of_a_bad_signal_are_nan)
{
    double t[3] = {0, 1e-3, 2e-3}, y[3] = {1, NAN, 1};
    cu_signal v = {t, y, 3};
    cu_impact_req q = {3e-3, {15e-3, 36e-3}, NULL, 0};
    cu_impact_figs f;
    cu_metrics_ws *ws = cu_metrics_ws_alloc();
    CHECK_INT(cu_metric_impact_ws(ws, &v, &q, &f, NULL, NULL), CU_EINPUT);
    CHECK(isnan(f.peak) && isnan(f.clip) && isnan(f.clip_cum) && isnan(f.hic[0][0]) && !f.curve_ok);
    y[1] = 2.0; /* valid now, but shorter than the 3 ms clip: no clip, the rest there */
    CHECK_INT(cu_metric_impact_ws(ws, &v, &q, &f, NULL, NULL), CU_OK);
    CHECK(f.peak == 2.0 && isnan(f.clip) && isnan(f.clip_cum) && f.hic[0][0] > 0);
    cu_metrics_ws_free(ws);
}

/* Short, coarse records: 4 to 15 samples 2 to 10 ms apart and a window limit of 5 to 35 ms,
 * so that the windows of length W end inside a segment as often as not (random values, ramps,
 * a ramp that drops at its last sample, a wave), against the exhaustive search.  The search
 * bounds a window from a sample by the far segment's larger end before building it; taken from
 * the segment's start alone (the lower end on a rise) that bound skips winners here within the
 * first 50 records, where the long records above never showed it (a review's mutation). */
TEST(hic_short_coarse_records_match_exhaustive)
{
    unsigned long long st = 4242;
    for (int rep = 0; rep < 3000; rep++) {
        const int fam = rep % 4;
        size_t n = 4 + (size_t)(12.0 * urand(&st));
        fsig s = fsig_new(n);
        double tt = 0.0;
        for (size_t i = 0; i < n; i++) {
            s.t[i] = tt;
            tt += 0.002 + 0.008 * urand(&st);
            switch (fam) {
            case 0: s.y[i] = 100.0 * urand(&st); break;
            case 1: s.y[i] = 10.0 * (double)i + 30.0 * urand(&st); break;
            case 2: s.y[i] = i + 1 < n ? 10.0 * (double)i + 30.0 * urand(&st) : 0.0; break;
            default: s.y[i] = 50.0 + 50.0 * sin(6.0 * urand(&st)); break;
            }
        }
        check_hic(&s, 0.005 + 0.03 * urand(&st));
        fsig_free(&s);
    }
}
