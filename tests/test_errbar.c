/* test_errbar.c -- issue 11.1: the error bar of every deciding figure bounds its true error at
 * loose and tight tolerances and coarse and fine step caps, on ordinary and extreme scenes; the
 * clearance never goes negative without ground contact; a scene tuned to the ground-contact edge
 * at a loose tolerance is never certified PASS when the reference touches the ground. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "certify.h"
#include "config.h"
#include "envelope.h"
#include "errest.h"
#include "metrics.h"
#include "simulate.h"
#include "standard.h"
#include "scene_util.h"
#include "solver.h"
#include "tst.h"

/* The reference of the issue: rtol 1e-12, a 0.1 ms cap, 5 us sampling (4x finer than the default). */
#define REF_RTOL 1e-12
#define REF_CAP_S 1e-4
#define REF_SAMPLE_S 5e-6

static cu_status reference(const cu_scene *s, unsigned what, cu_sim_result *r, cu_series *ser)
{
    cu_scene sr = *s;
    sr.solver.rtol = REF_RTOL;
    sr.solver.max_step_s = REF_CAP_S;
    sr.solver.max_step_auto = 0;
    sr.solver.max_steps = 4000000;
    cu_sim_opts o = {what, REF_SAMPLE_S};
    cu_error e;
    cu_error_clear(&e);
    cu_status st = cu_simulate(&sr, &o, r, ser, &e);
    if (st)
        tst_fail(__FILE__, __LINE__, "%s: reference failed: %s", s->name, e.message);
    return st;
}

/* The smallest margin over the standard's deciding envelope curves, from a run's samples (the
 * way certify.c reads it); NaN when no curve could be checked. */
static double envelope_margin(const cu_standard *std, const cu_series *ser)
{
    size_t ng = std->n_grid;
    double *cont = malloc(ng * sizeof *cont), *cum = malloc(ng * sizeof *cum);
    double worst = NAN;
    cu_signal sig = {ser->t_s, ser->accel_g, ser->n};
    if (cont && cum && cu_clip_curve(&sig, std->grid_s, ng, cont, cum) == CU_OK) {
        const double *clip = std->envelope_clip_kind == CU_CLIP_CONTINUOUS ? cont : cum;
        for (int c = 0; c < std->n_curves; c++) {
            if (!std->curves[c].curve.deciding)
                continue;
            cu_envelope_result v;
            cu_error e;
            cu_error_clear(&e);
            if (cu_envelope_check(&std->curves[c].curve, std->grid_s, clip, ng, &v, &e) == CU_OK && v.checked > 0)
                worst = isnan(worst) ? v.min_margin : fmin(worst, v.min_margin);
        }
    }
    free(cont);
    free(cum);
    return worst;
}

enum { F_CLIP_A, F_CLIP_A_CUM, F_CLIP_F, F_CLIP_F_CUM, F_ENVELOPE, F_HIC15, F_HIC36, F_CLEARANCE, F_PENETRATION,
       F_REBOUND, F_STABILITY, F_COUNT };
static const char *const fig_name[F_COUNT] = {"clip3ms_accel_g", "clip3ms_cumulative_accel_g", "clip3ms_force_N",
                                              "clip3ms_cumulative_force_N", "envelope_margin_g", "hic15", "hic36",
                                              "min_clearance_m", "max_penetration_m", "rebound_velocity_m_s",
                                              "min_stability_margin"};

static void figures(const cu_sim_result *r, double env, double v[F_COUNT])
{
    v[F_CLIP_A] = r->clip3ms_accel_g;
    v[F_CLIP_A_CUM] = r->clip3ms_cumulative_accel_g;
    v[F_CLIP_F] = r->clip3ms_force_N;
    v[F_CLIP_F_CUM] = r->clip3ms_cumulative_force_N;
    v[F_ENVELOPE] = env;
    v[F_HIC15] = r->hic15;
    v[F_HIC36] = r->hic36;
    v[F_CLEARANCE] = r->ground_contact ? 0.0 : r->min_clearance_m;
    v[F_PENETRATION] = r->max_penetration_m;
    v[F_REBOUND] = r->end == CU_END_SEPARATED ? r->rebound_velocity_m_s : NAN;
    v[F_STABILITY] = r->tip.applicable ? r->tip.min_margin : NAN;
}

static void bars(const cu_sim_errors *e, double b[F_COUNT])
{
    b[F_CLIP_A] = e->clip3ms_accel_g;
    b[F_CLIP_A_CUM] = e->clip3ms_cumulative_accel_g;
    b[F_CLIP_F] = e->clip3ms_force_N;
    b[F_CLIP_F_CUM] = e->clip3ms_cumulative_force_N;
    b[F_ENVELOPE] = cu_sim_errors_curve(e); /* certify.c's bar of the envelope margin */
    b[F_HIC15] = e->hic15;
    b[F_HIC36] = e->hic36;
    b[F_CLEARANCE] = e->min_clearance_m;
    b[F_PENETRATION] = e->max_penetration_m;
    b[F_REBOUND] = e->rebound_velocity_m_s;
    b[F_STABILITY] = e->min_stability_margin;
}

/* A scale against which a bar counts as useful (not vacuous): the figure, with floors for
 * figures that can be near 0 (accelerations 1 g, forces the body's weight, lengths the
 * penetration, speeds 0.1 m/s, HIC 1, the margin 1). */
static double useful_scale(int f, const double v[F_COUNT], const cu_scene *s)
{
    double a = fabs(v[f]), W = s->impactor.mass_kg * s->ambient.gravity_m_s2;
    switch (f) {
    case F_CLIP_F:
    case F_CLIP_F_CUM: return fmax(a, W);
    case F_ENVELOPE: return fmax(fabs(v[F_CLIP_A]), 1.0);
    case F_CLEARANCE: return fmax(a, fmax(fabs(v[F_PENETRATION]), 1e-3));
    case F_PENETRATION: return fmax(a, 1e-3);
    case F_REBOUND: return fmax(a, 0.1);
    default: return fmax(a, 1.0);
    }
}

/* 15 scenes: the SP 16 and demonstrator cases and extreme ones (stiff huge vents, ground contact,
 * a 1 kg body, a plate larger than the top, an edge impact, a slope with horizontal speed, a low
 * drop, fully open vents, the demonstrator's 5.7 kg at 3 m/s with open vents). */
static const char *const matrix_scenes[] = {
    "cases/sp16/central-150kg-16m.yaml",     "cases/sp16/wall-75kg-16m.yaml",
    "cases/sp16/plate-150kg-16m.yaml",       "cases/sp16/offcentre-150kg-16m.yaml",
    "cases/demonstrator/m10.7-v7-open.yaml", "cases/demonstrator/m5.7-v3-closed.yaml",
    "tests/extreme/huge-vents.yaml",         "tests/extreme/heavy-200kg-25m.yaml",
    "tests/extreme/light-1kg-17.7.yaml",     "tests/extreme/plate-larger-than-top.yaml",
    "tests/extreme/edge-impact.yaml",        "tests/extreme/horizontal-slope.yaml",
    "tests/extreme/low-drop.yaml",           "tests/extreme/open-150kg-16m.yaml",
    /* where the widened cap at a loose tolerance costs most accuracy (issue 14: the penetration 3.5 % off at 1e-4) */
    "cases/demonstrator/m5.7-v3-open.yaml",
};

/* The matrix: for each scene, its reference (rtol 1e-12, 0.1 ms cap) against cu_simulate_with_errors
 * with `method` at every tolerance and cap (0: the default cap, widening at a loose tolerance);
 * each deciding figure's error must be within its bar, no bar zero, and a bar useful where the
 * run is not a coarse one.  Counts what it checked into *n_checked, *n_scenes and seen[].
 * lenient_widened: at the widened cap a check run that ends differently (no bar: the verdict is
 * INCONCLUSIVE) is counted in *n_inconsistent rather than failed, and no useful width is asked
 * (the lower-order methods: their step ends are not far more accurate than the dense output,
 * which is what the widening assumes). */
static void bars_hold_over(const cu_standard *std, const char *const *scenes, size_t n_sc, cu_method method,
                           const double *rtols, size_t n_rtol, const double *caps, size_t n_cap, int lenient_widened,
                           int *n_checked, int *n_scenes, int *n_inconsistent, int seen[F_COUNT])
{
    cu_error e;
    for (size_t i = 0; i < n_sc; i++) {
        cu_scene s;
        if (tst_load_scene(scenes[i], &s))
            continue;
        cu_sim_result *ref = malloc(sizeof *ref), *r = malloc(sizeof *r);
        cu_series rser, ser;
        memset(&rser, 0, sizeof rser);
        if (!ref || !r || reference(&s, CU_SIM_HIC, ref, &rser) != CU_OK) {
            free(ref);
            free(r);
            continue;
        }
        (*n_scenes)++;
        double vref[F_COUNT];
        figures(ref, envelope_margin(std, &rser), vref);
        cu_series_free(&rser);
        const char *mn = cu_method_name(method);
        for (size_t a = 0; a < n_rtol; a++)
            for (size_t b = 0; b < n_cap; b++) {
                cu_scene x = s;
                x.solver.method = method;
                x.solver.rtol = rtols[a];
                if (caps[b] > 0) {
                    x.solver.max_step_s = caps[b];
                    x.solver.max_step_auto = 0;
                }
                cu_sim_errors er;
                cu_sim_opts o = {CU_SIM_HIC, 0.0};
                memset(&ser, 0, sizeof ser);
                cu_error_clear(&e);
                if (cu_simulate_with_errors(&x, &o, r, &ser, &er, &e) != CU_OK) {
                    tst_fail(__FILE__, __LINE__, "%s %s rtol %g cap %g: %s", scenes[i], mn, rtols[a], caps[b], e.message);
                    continue;
                }
                /* a finite bar is what the matrix tests; an inconsistent check run would pass vacuously */
                int lenient = lenient_widened && caps[b] == 0;
                if (!er.consistent) {
                    (*n_inconsistent)++;
                    if (!lenient)
                        tst_fail(__FILE__, __LINE__, "%s %s rtol %g cap %g: check run inconsistent", scenes[i], mn,
                                 rtols[a], caps[b]);
                }
                /* issue 11.1: never a negative clearance without ground contact */
                CHECK(!(r->min_clearance_m < 0 && !r->ground_contact));
                double v[F_COUNT], eb[F_COUNT];
                figures(r, envelope_margin(std, &ser), v);
                bars(&er, eb);
                cu_series_free(&ser);
                for (int f = 0; f < F_COUNT; f++) {
                    if (isnan(v[f]) && isnan(vref[f]))
                        continue;
                    seen[f]++;
                    (*n_checked)++;
                    double truth = fabs(v[f] - vref[f]);
                    if (!(truth <= eb[f]))
                        tst_fail(__FILE__, __LINE__, "%s %s rtol %g cap %g: %s = %.10g, reference %.10g: error %.3g exceeds "
                                 "its bar %.3g", scenes[i], mn, rtols[a], caps[b], fig_name[f], v[f], vref[f], truth,
                                 eb[f]);
                    if (!(eb[f] > 0))
                        tst_fail(__FILE__, __LINE__, "%s %s rtol %g cap %g: %s has a zero bar", scenes[i], mn, rtols[a],
                                 caps[b], fig_name[f]);
                    /* a bound that is useful at the 1 ms cap, and at the default cap (2 ms, or widened) for rtol <=
                     * 1e-5: 1 % of the figure (5 % at rtol 1e-3).  rtol 1e-3 at 2 ms is a loose run
                     * (the plate's 3 ms clip bar is ~150 g there), a 5 ms cap the user's choice of a
                     * coarse one, and the huge vents' 0.004 g pulse is pressure noise: they may have
                     * wide bars. */
                    double useful = rtols[a] > 1e-4 ? 0.05 : 0.01;
                    int held = (caps[b] > 0 && caps[b] <= 1e-3) || (caps[b] <= 2e-3 && rtols[a] <= 1e-5);
                    if (held && !lenient && !strstr(scenes[i], "huge-vents") &&
                        !(eb[f] <= useful * useful_scale(f, vref, &s)))
                        tst_fail(__FILE__, __LINE__, "%s %s rtol %g cap %g: %s bar %.3g is too wide to be useful",
                                 scenes[i], mn, rtols[a], caps[b], fig_name[f], eb[f]);
                }
            }
        free(ref);
        free(r);
    }
}

static cu_standard *load_din(void)
{
    cu_standard *std = calloc(1, sizeof *std);
    cu_error e;
    cu_error_clear(&e);
    if (!std || cu_standard_load("standards/din14151-3.yaml", std, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "standard: %s", e.message);
        free(std);
        return NULL;
    }
    return std;
}

TEST(error_bars_bound_every_deciding_figure_at_every_setting)
{
    cu_standard *std = load_din();
    if (!std)
        return;
    /* 2 ms: the default max_step since issue 14 (1 ms before); 0: the default cap as a scene
     * without max_step gets it, widened at a tolerance looser than 1e-7 (issue 14: 9.3 ms at 1e-3
     * on the SP 16; 3e-4 and 5e-5 between the decades, where the SP 16 central scene's dense
     * output was furthest off, 1e-4 and 2e-6 where the 5.7 kg demonstrator's and the wall
     * scene's were), the others as a scene's max_step, a hard cap */
    const double rtols[] = {1e-3, 3e-4, 1e-4, 5e-5, 1e-5, 2e-6, 1e-8}, caps[] = {1e-3, 2e-3, 5e-3, 0};
    int n_checked = 0, n_scenes = 0, n_inconsistent = 0, seen[F_COUNT] = {0};
    bars_hold_over(std, matrix_scenes, sizeof matrix_scenes / sizeof *matrix_scenes, CU_METHOD_AUTO, rtols,
                   sizeof rtols / sizeof *rtols, caps, sizeof caps / sizeof *caps, 0, &n_checked, &n_scenes,
                   &n_inconsistent, seen);
    printf("  auto: %d figures of %d scenes within their bars\n", n_checked, n_scenes);
    CHECK(n_scenes >= 10);
    for (int f = 0; f < F_COUNT; f++)
        if (seen[f] < 6)
            tst_fail(__FILE__, __LINE__, "%s checked only %d times", fig_name[f], seen[f]);
    CHECK(n_checked > 500);
    free(std);
}

/* The lower-order explicit methods a user can name (rkck, rkf45) are the fastest at a loose
 * tolerance, where the widened cap sets the steps and they take 6 stages where rk8pd takes 13
 * (`make bench` compares them with scipy too); their bars must hold there as auto's do, on the
 * scenes where a loose tolerance is furthest off (the wall scene's clip, the demonstrator's slow
 * pulses).  At the hard 2 ms cap everything auto's matrix asks is asked.  At the widened cap the
 * bars must hold but need not be narrow, and a check run may end differently: the
 * demonstrator's 5.7 kg with rkf45 has bars wider than 1 % of their figures at rtol 1e-5 and a
 * check run that ends differently at 1e-3 (no bar: INCONCLUSIVE), where auto's bars are within
 * 1 % -- the lower order shows on the slow pulse. */
TEST(error_bars_bound_the_figures_of_the_lower_order_methods)
{
    cu_standard *std = load_din();
    if (!std)
        return;
    static const char *const scenes[] = {
        "cases/sp16/central-150kg-16m.yaml",     "cases/sp16/wall-75kg-16m.yaml",
        "cases/sp16/offcentre-150kg-16m.yaml",   "cases/demonstrator/m10.7-v7-open.yaml",
        "cases/demonstrator/m5.7-v3-open.yaml",  "tests/extreme/horizontal-slope.yaml",
    };
    const double rtols[] = {1e-3, 3e-4, 1e-5, 1e-8}, caps[] = {2e-3, 0};
    const cu_method methods[] = {CU_METHOD_RKCK, CU_METHOD_RKF45};
    int n_checked = 0, n_scenes = 0, n_inconsistent = 0, seen[F_COUNT] = {0};
    for (int k = 0; k < 2; k++)
        bars_hold_over(std, scenes, sizeof scenes / sizeof *scenes, methods[k], rtols, sizeof rtols / sizeof *rtols,
                       caps, sizeof caps / sizeof *caps, 1, &n_checked, &n_scenes, &n_inconsistent, seen);
    printf("  rkck, rkf45: %d figures within their bars, %d check runs without a bar (widened cap)\n", n_checked,
           n_inconsistent);
    CHECK_INT(n_scenes, 12);
    CHECK(n_checked > 500);
    for (int f = 0; f < F_COUNT; f++)
        if (seen[f] < 6)
            tst_fail(__FILE__, __LINE__, "%s checked only %d times", fig_name[f], seen[f]);
    CHECK(n_inconsistent <= 2); /* a bar is the rule, not the exception */
    free(std);
}

/* ---- the check run's step cap ---------------------------------------------------------- */

/* The check run steps under at most half the cap the run stepped under, on every path: each
 * method the scene can name, auto with and without its stiff switch (and a check that switches
 * itself), a max_step given or not, tolerances across the widening (solver.h) and the floor, fast
 * and slow pulses (T/50 from 2 ms to 34 ms).  A check that does not refine the cap cannot see its
 * error (issue 14: the cap widens at a loose tolerance, and a check widened the same way again
 * would step as coarsely as the run on a slow pulse). */
TEST(check_run_halves_the_step_cap_the_run_had_on_every_path)
{
    cu_scene s;
    if (tst_load_scene("cases/sp16/central-150kg-16m.yaml", &s))
        return;
    const cu_method methods[] = {CU_METHOD_AUTO,    CU_METHOD_RK8PD, CU_METHOD_RKCK,   CU_METHOD_RKF45,
                                 CU_METHOD_MSADAMS, CU_METHOD_MSBDF, CU_METHOD_RK4IMP, CU_METHOD_BSIMP};
    const double rtols[] = {1e-3, 1e-5, 1e-7, 1e-8, 1e-10, 1e-13}, speeds[] = {16.75, 3.0, 1.0};
    const double max_steps[] = {0, 2e-3, 5e-3}; /* 0: not given (the default, widening) */
    int n = 0;
    for (size_t im = 0; im < sizeof methods / sizeof *methods; im++)
        for (size_t ir = 0; ir < sizeof rtols / sizeof *rtols; ir++)
            for (size_t iv = 0; iv < sizeof speeds / sizeof *speeds; iv++)
                for (size_t is = 0; is < sizeof max_steps / sizeof *max_steps; is++)
                    for (int sw = 0; sw <= (methods[im] == CU_METHOD_AUTO); sw++) {
                        cu_scene x = s;
                        x.solver.method = methods[im];
                        x.solver.rtol = rtols[ir];
                        x.impact_velocity_m_s = speeds[iv];
                        x.solver.max_step_auto = max_steps[is] == 0;
                        if (max_steps[is] > 0)
                            x.solver.max_step_s = max_steps[is];
                        /* the method the run's figures came from */
                        cu_method used = methods[im] == CU_METHOD_AUTO ? (sw ? CU_METHOD_BSIMP : CU_METHOD_RK8PD)
                                                                       : methods[im];
                        cu_sim_result r;
                        memset(&r, 0, sizeof r);
                        r.run.method = used;
                        r.run.stiff_switch = sw;
                        cu_scene chk;
                        cu_sim_opts co;
                        cu_sim_check_settings(&x, NULL, &chk, &co);
                        cu_sim_check_follow_run(&x, &r, &chk);
                        const double H = x.cushion.height_m, v = x.impact_velocity_m_s;
                        double run_cap = cu_solver_run_cap_s(&x.solver, used, H, v);
                        /* the check's own method, and auto's fallback should the check switch */
                        cu_method cm = chk.solver.method == CU_METHOD_AUTO ? CU_METHOD_RK8PD : chk.solver.method;
                        double caps[2] = {cu_solver_run_cap_s(&chk.solver, cm, H, v),
                                          chk.solver.method == CU_METHOD_AUTO
                                              ? cu_solver_run_cap_s(&chk.solver, CU_METHOD_BSIMP, H, v)
                                              : 0.0};
                        for (int k = 0; k < 2; k++) {
                            n++;
                            if (!(2.0 * caps[k] <= run_cap * (1.0 + 1e-12)))
                                tst_fail(__FILE__, __LINE__,
                                         "%s%s rtol %g, v %g m/s, max_step %g: the run's cap %.4g ms, the check's "
                                         "%.4g ms",
                                         cu_method_name(methods[im]), sw ? " (switched)" : "", rtols[ir], speeds[iv],
                                         max_steps[is], 1e3 * run_cap, 1e3 * caps[k]);
                        }
                    }
    CHECK(n > 800);
}

/* The check run halves the tip-over tail's RK4 step at any sampling: the step is 50 sample
 * spacings but at most 1 ms, so at adapt's 0.1 ms inner sampling the run and a check at half
 * the sampling both sat at 1 ms (a review found it); the check's cap is halved too. */
TEST(check_run_halves_the_tip_tail_step_at_any_sampling)
{
    cu_scene s;
    if (tst_load_scene("cases/sp16/edge-150kg-16m.yaml", &s))
        return;
    const double dts[] = {0.0, 1e-4, 4e-4};
    for (size_t k = 0; k < sizeof dts / sizeof *dts; k++) {
        cu_sim_opts o = {0, dts[k]}, co;
        cu_scene chk;
        cu_sim_check_settings(&s, &o, &chk, &co);
        cu_sim_result r, rc;
        cu_error e;
        cu_error_clear(&e);
        CHECK_INT(cu_simulate(&s, &o, &r, NULL, &e), CU_OK);
        CHECK_INT(cu_simulate(&chk, &co, &rc, NULL, &e), CU_OK);
        CHECK(r.tip.applicable && r.tip.tail_step_s > 0);
        /* about half (0.495 of 0.9895 ms at the default sampling, whose spacing the free-flight
         * tail makes a hair uneven): RK4's error falls 14x or more */
        if (!(rc.tip.tail_step_s <= 0.51 * r.tip.tail_step_s))
            tst_fail(__FILE__, __LINE__, "sampling %g s: the run's tail step %.4g ms, the check's %.4g ms", dts[k],
                     1e3 * r.tip.tail_step_s, 1e3 * rc.tip.tail_step_s);
    }
}

/* ---- the ground-contact edge ----------------------------------------------------------- */

/* Vent area in [lo, hi] where the run of `s` (as given) just stops touching the ground, by
 * bisection (ground contact at hi, none at lo). */
static double contact_edge(const cu_scene *s, double lo, double hi, int ref)
{
    for (int it = 0; it < 32; it++) {
        double mid = 0.5 * (lo + hi);
        cu_scene x = *s;
        x.vent_area_m2 = mid;
        cu_sim_result *r = malloc(sizeof *r);
        if (!r)
            return NAN;
        cu_status st;
        if (ref) {
            st = reference(&x, 0, r, NULL);
        } else {
            cu_error e;
            cu_sim_opts o = {0, 0.0};
            st = cu_simulate(&x, &o, r, NULL, &e);
        }
        int gc = st == CU_OK && r->ground_contact;
        free(r);
        if (st != CU_OK)
            return NAN;
        if (gc)
            hi = mid;
        else
            lo = mid;
    }
    return 0.5 * (lo + hi);
}

/* The case: 150 kg (and 120 kg, where at a 5 ms cap the run and an rtol-only check run
 * both sit 6e-6 m^2 on the unsafe side), 25 cm from the wall, the vent tuned to the edge of ground
 * contact at rtol 1e-3.  For areas across both edges (the loose run's and the reference's) the clearance
 * check that certify.c decides must never PASS where the reference touches the ground, and a
 * negative clearance never comes without ground contact.  At least one step cap must put the
 * loose run's edge on the unsafe side of the reference's (else the test would show nothing). */
TEST(ground_contact_edge_never_passes_at_a_loose_tolerance)
{
    cu_standard *std = calloc(1, sizeof *std);
    cu_cert_scene *sc = calloc(1, sizeof *sc);
    cu_error e;
    cu_error_clear(&e);
    cu_scene s;
    if (!std || !sc || cu_standard_load("standards/din14151-3.yaml", std, &e) != CU_OK ||
        tst_load_scene("cases/sp16/wall-75kg-16m.yaml", &s)) {
        tst_fail(__FILE__, __LINE__, "setup: %s", e.message);
        free(std);
        free(sc);
        return;
    }
    /* the geometric funnel slope this case was built with (at the calibrated 1.54 of the bundled
     * cushion the 150 kg body reaches the ground 25 cm from the wall at every vent area) */
    s.cushion.funnel_slope = 1.0;
    int ic = cu_standard_find_limit(std, "ground_contact.min_clearance");
    CHECK(ic >= 0);
    /* 0: the default cap, widened at rtol 1e-3 (issue 14) */
    const double masses[] = {150.0, 120.0}, caps[] = {1e-3, 2e-3, 5e-3, 0};
    int unsafe_side = 0, n_violating = 0;
    for (size_t mi = 0; mi < sizeof masses / sizeof *masses; mi++) {
    s.impactor.mass_kg = masses[mi];
    /* 0.2 m^2 keeps the body off the ground, 1 m^2 (fully open) does not */
    double a_ref = contact_edge(&s, 0.2, 1.0, 1);
    CHECK(isfinite(a_ref));
    for (size_t b = 0; b < sizeof caps / sizeof *caps && ic >= 0 && isfinite(a_ref); b++) {
        cu_scene x = s;
        x.solver.rtol = 1e-3;
        if (caps[b] > 0) {
            x.solver.max_step_s = caps[b];
            x.solver.max_step_auto = 0;
        }
        double a_loose = contact_edge(&x, 0.2, 1.0, 0);
        CHECK(isfinite(a_loose));
        if (!isfinite(a_loose))
            continue;
        unsafe_side += a_loose > a_ref;
        double lo = fmin(a_loose, a_ref), hi = fmax(a_loose, a_ref), w = fmax(hi - lo, 1e-9);
        for (int k = -2; k <= 10; k++) {
            double A = lo + w * k / 8.0;
            cu_scene y = x;
            y.vent_area_m2 = A;
            cu_sim_result *rr = malloc(sizeof *rr);
            if (!rr || reference(&y, 0, rr, NULL) != CU_OK) {
                free(rr);
                continue;
            }
            int ref_violates = rr->ground_contact || rr->min_clearance_m < std->limits[ic].value;
            CHECK(!(rr->min_clearance_m < 0 && !rr->ground_contact));
            free(rr);
            memset(sc, 0, sizeof *sc);
            sc->scene = y;
            cu_sim_opts o = {CU_SIM_HIC, 0.0};
            cu_error_clear(&e);
            sc->sim_status = cu_simulate_with_errors(&y, &o, &sc->res, NULL, &sc->errs, &e);
            sc->clip_figure = sc->res.clip3ms_accel_g;
            cu_certify_decide_scene(std, sc);
            CHECK(!(sc->res.min_clearance_m < 0 && !sc->res.ground_contact));
            if (ref_violates) {
                n_violating++;
                if (sc->check[ic].verdict == CU_VERDICT_PASS || sc->verdict == CU_VERDICT_PASS)
                    tst_fail(__FILE__, __LINE__, "%g kg, cap %g ms, vent %.12f m^2: the reference touches the ground, "
                             "the loose run's clearance %.3g m (bar %.3g m) PASSES", masses[mi], 1e3 * caps[b], A,
                             sc->res.min_clearance_m, sc->errs.min_clearance_m);
            }
        }
    }
    }
    CHECK(unsafe_side >= 2);
    CHECK(n_violating >= 20);
    free(std);
    free(sc);
}
