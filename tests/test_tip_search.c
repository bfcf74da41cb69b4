/* test_tip_search.c -- the tip-over load factor's search (docs/model.md Sec. 11.3) finds the
 * factor that full integration finds.
 *
 * The search decides its runs without following them to the end (a run stops at the tilt of no
 * return, or where the tail becomes a conservative motion and energy decides it) and interpolates
 * on the energy excess.  Here its answer is checked against what it replaces:
 *   - a box kicked by an impulse, where lambda* has a closed form (the scaled kick's energy equals
 *     the barrier of the scaled weight);
 *   - SP 16 impacts on the edge, off-centre with horizontal speed, on a slope and after a rebound,
 *     where the runs at lambda* and just above it are integrated in full (every step of the tail,
 *     as the run at factor 1 is) and a bisection by full runs gives lambda* independently. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "geom.h"
#include "model.h"
#include "simulate.h"
#include "scene_util.h"
#include "tipover.h"
#include "tst.h"

#define DEG (3.14159265358979323846 / 180.0)

/* does the full run (cu_tip_integrate, every step) at factor lam tip? -1 on error */
static int full_tips(const cu_tip_body *b0, const cu_tip_loads *L, double lam)
{
    cu_tip_body b = *b0;
    b.destab_factor = lam;
    cu_tip_result *r = malloc(sizeof *r);
    cu_error err;
    int rc = -1;
    if (r && cu_tip_integrate(&b, L, r, NULL, NULL, &err) == CU_OK)
        rc = r->tipped || r->undecided;
    free(r);
    return rc;
}

/* the search's answer at factor 1's run (with a guess hint +- rel, NaN: none); runs: how many
 * rigid-body runs it took */
static double searched_hint(const cu_tip_body *b, const cu_tip_loads *L, double hint, double rel, int *runs)
{
    cu_tip_result *r = malloc(sizeof *r);
    cu_error err;
    double lf = NAN;
    if (r && cu_tip_integrate(b, L, r, NULL, NULL, &err) == CU_OK &&
        cu_tip_load_factor(b, L, hint, rel, r, &err) == CU_OK) {
        lf = r->load_factor;
        *runs = r->load_factor_runs;
    } else {
        tst_fail(__FILE__, __LINE__, "tip-over run failed: %s", err.message);
    }
    free(r);
    return lf;
}

static double searched(const cu_tip_body *b, const cu_tip_loads *L, int *runs)
{
    return searched_hint(b, L, NAN, 0.0, runs);
}

/* The kicked box of the closed-form tests: a rigid box B x H = 3.5 m x 1.7 m, 50 kg, kicked by a
 * horizontal impulse at h = 1.2 m (as the friction of a short huge normal force through the
 * pivot's vertical), share x the impulse that tips it at factor 1.  The loads point into k's
 * arrays; *J_out (may be NULL) gets the impulse (N s). */
typedef struct {
    cu_tip_body b;
    double t[2], Fn[2], d[2], h[2];
    cu_tip_loads L;
} kick_box;

static const double KB_B = 3.5, KB_H = 1.7, KB_M = 50.0, KB_h = 1.2, KB_g = 9.81;

static void kick_box_make(kick_box *k, double share, double *J_out)
{
    memset(k, 0, sizeof *k);
    cu_tip_body *b = &k->b;
    b->half_base_m = 0.5 * KB_B;
    b->com_height_m = 0.5 * KB_H;
    b->mass_kg = b->slide_mass_kg = KB_M;
    b->inertia_pivot_kg_m2 = KB_M * (KB_B * KB_B + KB_H * KB_H) / 12.0 + KB_M * 0.25 * (KB_B * KB_B + KB_H * KB_H);
    b->jumper_mass_kg = 1e12;
    b->friction = 0.5;
    b->gravity_m_s2 = KB_g;
    b->trip_height_m = 0.5 * KB_H;
    b->destab_factor = 1.0;
    double I = b->inertia_pivot_kg_m2, W = KB_M * KB_g, B2 = 0.5 * KB_B, hG = 0.5 * KB_H;
    double J = share * sqrt(2.0 * I * W * (sqrt(B2 * B2 + hG * hG) - hG)) / KB_h, tau = 1e-9, P = J / (b->friction * tau);
    k->t[1] = tau;
    k->Fn[0] = k->Fn[1] = P;
    k->h[0] = k->h[1] = KB_h;
    k->L = (cu_tip_loads){k->t, k->Fn, k->d, k->h, 2, 1.0, CU_TIP_TAIL_NONE, 1e-3, 60.0};
    if (J_out)
        *J_out = J;
}

TEST(tip_search_box_kick_finds_the_closed_form_factor)
{
    /* A rigid box B x H, mass M, kicked by a horizontal impulse J at height h (as the friction of a
     * short huge normal force through the pivot's vertical).  Scaled by lambda, the kick gives
     * w0 = lambda J h / I_P, and the weight's tilting part lambda W h_G sin th against the
     * restoring W (B/2) cos th puts the tilt of no return at tan th_nr = B / (2 lambda h_G) with
     * the barrier W (sqrt((B/2)^2 + (lambda h_G)^2) - lambda h_G).  lambda* solves
     *     (lambda J h)^2 / (2 I_P) = W (sqrt((B/2)^2 + (lambda h_G)^2) - lambda h_G). */
    /* 1.3: tips at factor 1, lambda* < 1 (the search halves down from 1) */
    const double share[] = {0.3, 0.6, 0.9, 1.3};
    for (int k = 0; k < 4; k++) {
        kick_box kb;
        double J;
        kick_box_make(&kb, share[k], &J);
        const cu_tip_body b = kb.b;
        const cu_tip_loads L = kb.L;
        const double I = b.inertia_pivot_kg_m2, W = KB_M * KB_g, B2 = 0.5 * KB_B, hG = 0.5 * KB_H, h = KB_h;
        /* the closed form, by bisection on the energy balance */
        double lo = 0.01, hi = 100.0;
        for (int it = 0; it < 200; it++) {
            double lam = 0.5 * (lo + hi);
            double e = 0.5 * pow(lam * J * h, 2) / I - W * (sqrt(B2 * B2 + lam * lam * hG * hG) - lam * hG);
            if (e >= 0)
                hi = lam;
            else
                lo = lam;
        }
        double closed = 0.5 * (lo + hi);
        int runs = 0;
        double lf = searched(&b, &L, &runs);
        if (!(fabs(lf / closed - 1.0) < 3e-6))
            tst_fail(__FILE__, __LINE__, "kick %.1f: lambda* %.9g, closed form %.9g", share[k], lf, closed);
        /* and the full runs agree: no tip at the answer, a tip just above it */
        CHECK_INT(full_tips(&b, &L, lf), 0);
        CHECK_INT(full_tips(&b, &L, lf * (1.0 + 3e-6)), 1);
        printf("  kick %.1f J_1: lambda* %.9f (closed form %.9f) in %d runs\n", share[k], lf, closed, runs);
        /* guesses, right and wrong on either side, change the runs only */
        const double guess[] = {1.0, 1.3, 0.7, 4.0, 0.25};
        for (int q = 0; q < 5; q++) {
            int rh = 0;
            double lh = searched_hint(&b, &L, closed * guess[q], q % 2 ? 0.45 * CU_TIP_LAMBDA_RTOL : 1e-3, &rh);
            if (!(fabs(lh / closed - 1.0) < 3e-6))
                tst_fail(__FILE__, __LINE__, "kick %.1f, guess %.2f x lambda*: %.9g, closed form %.9g", share[k],
                         guess[q], lh, closed);
        }
    }
}

/* Factor 1's run counts as tipping when the energy test -- the rule the search's other runs
 * decide by -- says so, even where its integration settled: the box kicked to 0.9 of the tipping
 * impulse (lambda* 1.09) with the factor-1 run's energy test forced to "tips" is bracketed below
 * 1, so its margin is not positive (with the integration's answer alone it came out 1.09). */
TEST(tip_search_takes_factor_one_as_tipping_when_its_energy_test_says_so)
{
    kick_box kb;
    kick_box_make(&kb, 0.9, NULL);
    const cu_tip_body b = kb.b;
    const cu_tip_loads L = kb.L;
    cu_tip_result *r = malloc(sizeof *r);
    cu_error err;
    if (!r || cu_tip_integrate(&b, &L, r, NULL, NULL, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "tip-over run failed");
        free(r);
        return;
    }
    CHECK_INT(r->tipped || r->undecided, 0);
    r->tail_energy_tips = 1;
    CHECK_INT(cu_tip_load_factor(&b, &L, NAN, 0.0, r, &err), CU_OK);
    CHECK(r->load_factor <= 1.0);
    CHECK(r->min_margin <= 0.0);
    free(r);
}

/* An SP 16 scene: the cushion file, a 150 kg sphere from 16 m, the vent area. */
static int sp16_scene(cu_scene *s, const char *cushion, double vent_m2, double slope)
{
    return tst_sp16_sphere_scene(s, cushion, "tip search", 150.0, vent_m2, slope);
}

/* The scene's search against full integration and an independent bisection by full runs; with
 * guesses: also the search from guesses right and wrong. */
static void check_scene_g(const char *what, const cu_scene *s, int guesses)
{
    cu_sim_result r;
    cu_series ser;
    cu_error err;
    cu_sim_opts o = {CU_SIM_SERIES, 0.0};
    if (cu_simulate(s, &o, &r, &ser, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "%s: %s", what, err.message);
        return;
    }
    cu_model *m = malloc(sizeof *m);
    double *Fn = malloc(ser.n * sizeof *Fn), *d = malloc(ser.n * sizeof *d), *h = malloc(ser.n * sizeof *h);
    if (!m || !Fn || !d || !h || cu_model_init(m, s, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "%s: set-up", what);
        goto out;
    }
    cu_tip_body b;
    cu_tip_loads L;
    cu_tip_loads_from_samples(s, &m->geom, ser.t_s, ser.force_N, ser.x_m, ser.n, r.end == CU_END_SEPARATED, &b, &L,
                              Fn, d, h);
    int runs = 0;
    double lf = searched(&b, &L, &runs);
    /* the simulation reports the same search's answer */
    if (!(r.tip.load_factor == lf))
        tst_fail(__FILE__, __LINE__, "%s: the simulation reports %.17g, the search %.17g", what, r.tip.load_factor, lf);
    if (isinf(lf) && lf > 0) {
        /* nothing destabilises it: no factor tips it, not even a huge one */
        CHECK_INT(full_tips(&b, &L, 1e5), 0);
        printf("  %-34s lambda* inf (no destabilising action)\n", what);
        goto out;
    }
    if (!(isfinite(lf) && lf > 0)) {
        tst_fail(__FILE__, __LINE__, "%s: load factor %g", what, lf);
        goto out;
    }
    /* the answer is a factor that does not tip, and a hair above it tips, by full runs: a hair,
     * since the search's runs are decided by energy where the full run integrates its tail step
     * by step (they differ by ~3e-8 in lambda* on the sweep below) */
    if (lf > 1.0) /* (a search ending at lo = 1 without the run there is factor 1's own run) */
        CHECK_INT(full_tips(&b, &L, lf * (1.0 - 3e-7)), 0);
    CHECK_INT(full_tips(&b, &L, lf * (1.0 + 3e-6)), 1);
    /* bisection by full runs from a bracket checked around it, to 1e-7 */
    double lo = lf * 0.99, hi = lf * 1.01;
    CHECK_INT(full_tips(&b, &L, lo), 0);
    CHECK_INT(full_tips(&b, &L, hi), 1);
    int full_runs = 2;
    while (hi / lo - 1.0 > 1e-7) {
        double mid = sqrt(lo * hi);
        int t = full_tips(&b, &L, mid);
        full_runs++;
        if (t)
            hi = mid;
        else
            lo = mid;
    }
    if (!(fabs(lf / lo - 1.0) < 2e-6))
        tst_fail(__FILE__, __LINE__, "%s: searched %.9g, bisection by full runs %.9g", what, lf, lo);
    /* the margin's safe side: the factor reported is never above the fully integrated one */
    CHECK(lf <= hi);
    printf("  %-34s lambda* %.8f (full bisection %.8f), %d runs\n", what, lf, lo, runs);
    /* a guess (the check run's: the main run's factor) changes the runs, not the answer: right,
     * a little off, and wrong on either side by far (each end of its bracket is checked) */
    const double guess[] = {1.0, 1.00003, 0.99997, 1.3, 0.7, 3.0, 0.2};
    for (int q = 0; q < 7 && guesses; q++) {
        int rh = 0;
        double lh = searched_hint(&b, &L, lf * guess[q], 0.45 * CU_TIP_LAMBDA_RTOL, &rh); /* errest.c's width */
        if (!(fabs(lh / lf - 1.0) < 2e-6))
            tst_fail(__FILE__, __LINE__, "%s: with the guess %.5g x lambda*: %.9g, without %.9g", what, guess[q], lh, lf);
        if (lh > 1.0)
            CHECK_INT(full_tips(&b, &L, lh * (1.0 - 3e-7)), 0);
        CHECK_INT(full_tips(&b, &L, lh * (1.0 + 3e-6)), 1);
        if (q == 0 && !(rh < runs))
            tst_fail(__FILE__, __LINE__, "%s: the right guess took %d runs, none %d", what, rh, runs);
        if (q == 0)
            printf("  %-34s with the right guess: %d runs\n", "", rh);
    }
out:
    free(Fn), free(d), free(h);
    free(m);
    cu_series_free(&ser);
}

static void check_scene(const char *what, const cu_scene *s)
{
    check_scene_g(what, s, 1);
}

TEST(tip_search_agrees_with_full_integration_on_sp16_impacts)
{
    cu_scene s;
    /* the passing example's cushion on its edge (the search's hardest case: it creeps towards
     * the tilt of no return in the tail) */
    if (sp16_scene(&s, "cases/sp16/cushion-large.yaml", 0.25, 0) == 0) {
        s.pos_x_m = 0.5 * s.cushion.width_m;
        check_scene("large cushion, edge", &s);
    }
    /* the small cushion (geometric slope), 25 cm from the wall with 3 m/s sideways */
    if (sp16_scene(&s, "tests/data/sp16-geometric/cushion.yaml", 0.5, 0) == 0) {
        s.pos_x_m = 0.5 * s.cushion.width_m - 0.25;
        s.horizontal_velocity_m_s = 3.0;
        check_scene("small cushion, wall, 3 m/s sideways", &s);
        /* on a 5 degree slope, at the centre */
        s.pos_x_m = 0.0;
        s.horizontal_velocity_m_s = 0.0;
        s.ground_slope_rad = 5.0 * DEG;
        check_scene("small cushion, centre, 5 deg slope", &s);
    }
    /* a light body that rebounds (the tail with the jumper present or absent, whichever tilts) */
    if (sp16_scene(&s, "tests/data/sp16-geometric/cushion.yaml", 0.05, 0) == 0) {
        s.impactor.mass_kg = 40.0;
        s.pos_x_m = 0.5 * s.cushion.width_m - 0.1;
        s.horizontal_velocity_m_s = 2.0;
        cu_sim_result r;
        cu_error err;
        cu_sim_opts o = {0, 0.0};
        CHECK_INT(cu_simulate(&s, &o, &r, NULL, &err), CU_OK);
        if (r.end != CU_END_SEPARATED)
            tst_fail(__FILE__, __LINE__, "the rebound scene does not separate (end %d): its premise", (int)r.end);
        check_scene("small cushion, rebound near the edge", &s);
    }
}

TEST(tip_record_with_a_long_free_flight_interval_is_integrated_finely)
{
    /* After a rebound the impact record ends with one long interval of free flight (no contact
     * force).  The tilt over it must be what a finely sampled record of the same loads gives: the
     * same loads, linear between samples, with the gap filled by samples 20 us apart.  (With one
     * RK4 step over the 0.15 s gap of the SP 16 edge the largest tilt was 7e-6 off.) */
    cu_scene s;
    if (sp16_scene(&s, "cases/sp16/cushion-large.yaml", 0.25, 0))
        return;
    s.pos_x_m = 0.5 * s.cushion.width_m;
    cu_sim_result r;
    cu_series ser;
    cu_error err;
    cu_sim_opts o = {CU_SIM_SERIES, 0.0};
    CHECK_INT(cu_simulate(&s, &o, &r, &ser, &err), CU_OK);
    cu_model *m = malloc(sizeof *m);
    size_t n = ser.n, extra = 20000;
    double *Fn = malloc(n * sizeof *Fn), *d = malloc(n * sizeof *d), *h = malloc(n * sizeof *h);
    double *t2 = malloc((n + extra) * sizeof *t2), *F2 = malloc((n + extra) * sizeof *F2),
           *d2 = malloc((n + extra) * sizeof *d2), *h2 = malloc((n + extra) * sizeof *h2);
    cu_tip_result *a = malloc(sizeof *a), *b2 = malloc(sizeof *b2);
    CHECK_INT(cu_model_init(m, &s, &err), CU_OK);
    cu_tip_body b;
    cu_tip_loads L;
    cu_tip_loads_from_samples(&s, &m->geom, ser.t_s, ser.force_N, ser.x_m, n, r.end == CU_END_SEPARATED, &b, &L, Fn, d,
                              h);
    /* the premise: the record ends with a gap far longer than the tail's step, without force */
    double gap = ser.t_s[n - 1] - ser.t_s[n - 2];
    if (!(gap > 0.05 && Fn[n - 1] == 0.0 && Fn[n - 2] == 0.0))
        tst_fail(__FILE__, __LINE__, "premise: last interval %.3g s, forces %g %g", gap, Fn[n - 2], Fn[n - 1]);
    size_t k = 0;
    for (size_t i = 0; i + 1 < n; i++) {
        t2[k] = ser.t_s[i], F2[k] = Fn[i], d2[k] = d[i], h2[k] = h[i], k++;
        if (i + 2 == n) {
            size_t fill = (size_t)(gap / 2e-5);
            if (fill > extra - 1)
                fill = extra - 1;
            for (size_t q = 1; q < fill; q++) {
                double f = (double)q / (double)fill;
                t2[k] = ser.t_s[i] + f * gap, F2[k] = 0.0, d2[k] = d[i] + f * (d[i + 1] - d[i]),
                h2[k] = h[i] + f * (h[i + 1] - h[i]), k++;
            }
        }
    }
    t2[k] = ser.t_s[n - 1], F2[k] = Fn[n - 1], d2[k] = d[n - 1], h2[k] = h[n - 1], k++;
    cu_tip_loads L2 = L;
    L2.t_s = t2, L2.Fn_N = F2, L2.d_m = d2, L2.h_m = h2, L2.n = k;
    CHECK_INT(cu_tip_integrate(&b, &L, a, NULL, NULL, &err), CU_OK);
    CHECK_INT(cu_tip_integrate(&b, &L2, b2, NULL, NULL, &err), CU_OK);
    CHECK(a->max_tilt_rad > 0.01); /* it tilts: the comparison means something */
    CHECK_REL(a->max_tilt_rad, b2->max_tilt_rad, 1e-8);
    CHECK_REL(a->max_tilt_rate_rad_s, b2->max_tilt_rate_rad_s, 1e-8);
    CHECK_NEAR(a->t_min_margin_s, b2->t_min_margin_s, 1e-6);
    free(a), free(b2), free(t2), free(F2), free(d2), free(h2), free(Fn), free(d), free(h), free(m);
    cu_series_free(&ser);
}

TEST(tip_search_sweep_of_light_to_heavy_bodies_near_the_wall)
{
    /* Bodies of 30-150 kg, 5-50 cm from the wall line, with and without sideways speed, on the
     * small cushion at a small vent: runs that creep towards the tilt of no return in the tail,
     * tails whose moment has kinks (a lever through zero, a rebound's max(0, .)), runs already
     * falling back when the tail becomes conservative.  An independent review's sweep of 80
     * scenes found the search 2.2e-6 low where the energy integral crossed a kink; kept here
     * smaller. */
    cu_scene s;
    const double masses[] = {30.0, 60.0, 150.0}, offs[] = {0.05, 0.25, 0.5}, us[] = {0.0, 3.0};
    for (int a = 0; a < 3; a++)
        for (int q = 0; q < 3; q++)
            for (int c = 0; c < 2; c++) {
                if (sp16_scene(&s, "tests/data/sp16-geometric/cushion.yaml", 0.05, 0) != 0)
                    return;
                s.impactor.mass_kg = masses[a];
                s.pos_x_m = 0.5 * s.cushion.width_m - offs[q];
                s.horizontal_velocity_m_s = us[c];
                char what[64];
                snprintf(what, sizeof what, "%g kg, %g m from the wall, %g m/s", masses[a], offs[q], us[c]);
                check_scene_g(what, &s, 0);
            }
}
