/* test_liftoff.c -- terminal events that once depended on the steps: a lift-off next to a chamber
 * top, and a rest during a brief pass through the weight, end the run the same way at every accuracy.
 *
 * The scene (tests/data/liftoff/, a point of the SP 16 example's uncertainty box): a 50 kg plate
 * whose contact force reaches zero on the way up within a millimetre of the bulkhead level, where
 * the plate's wetted area jumps.  The solver cuts every step at a chamber top and restarts on the
 * far side; it used to do so before looking for a terminal event in the cut step, so bsimp (and
 * rk8pd at rtol 1e-12) restarted with the sheet pulling the body and reported a rest 0.47 s later,
 * where rk8pd at rtol 1e-8 reported the lift-off: the check run disagreed, the error bars were
 * infinite and the uncertainty study's point counted as "no result".  Checked: every method and
 * tolerance ends separated at the same time with the same rebound speed, and the default run's
 * error bars are finite. */
#include <math.h>

#include "errest.h"
#include "scene_util.h"
#include "simulate.h"
#include "solver.h"
#include "tst.h"

#define LIFTOFF_SCENE "tests/data/liftoff/plate-50kg.yaml"

/* One numerical setting of a scene: method, rtol and step cap (0: the scene's). */
typedef struct {
    cu_method method;
    double rtol, max_step_s;
} setting;

/* Run `path` (funnel slope set when slope > 0) at each setting; every run must end with `want`,
 * and at the first run's end time (to t_tol) and, when the end is a separation, its rebound speed
 * (to 1e-3 m/s).  Returns the first run's end time (NaN when it failed). */
static double same_end_at_every_setting(const char *path, double slope, const setting *runs, size_t n,
                                        cu_end_reason want, double t_tol)
{
    double t_ref = NAN, v_ref = NAN;
    for (size_t k = 0; k < n; k++) {
        cu_scene s;
        if (tst_load_scene(path, &s))
            return NAN;
        if (slope > 0)
            s.cushion.funnel_slope = slope;
        s.solver.method = runs[k].method;
        s.solver.rtol = runs[k].rtol;
        if (runs[k].max_step_s > 0) {
            s.solver.max_step_s = runs[k].max_step_s;
            s.solver.max_step_auto = 0;
        }
        cu_sim_result r;
        cu_error e;
        if (cu_simulate(&s, NULL, &r, NULL, &e) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "run %zu: %s", k, e.message);
            continue;
        }
        if (r.end != want)
            tst_fail(__FILE__, __LINE__, "run %zu (%s, rtol %g, cap %g s): ended %s, not %s", k,
                     cu_method_name(runs[k].method), runs[k].rtol, runs[k].max_step_s, cu_end_reason_name(r.end),
                     cu_end_reason_name(want));
        if (k == 0) {
            t_ref = r.run.t_end_s;
            v_ref = r.rebound_velocity_m_s;
        } else {
            CHECK_NEAR(r.run.t_end_s, t_ref, t_tol);
            if (want == CU_END_SEPARATED)
                CHECK_NEAR(r.rebound_velocity_m_s, v_ref, 1e-3);
        }
    }
    return t_ref;
}

TEST(liftoff_next_to_a_chamber_top_is_found_at_every_accuracy)
{
    static const setting runs[] = {
        {CU_METHOD_RK8PD, 1e-8, 0.0},  {CU_METHOD_RK8PD, 1e-12, 0.2e-3}, {CU_METHOD_BSIMP, 1e-8, 0.0},
        {CU_METHOD_BSIMP, 1e-10, 0.0}, {CU_METHOD_AUTO, 1e-6, 0.0},      {CU_METHOD_RK8PD, 1e-5, 5e-3},
    };
    double t_ref = same_end_at_every_setting(LIFTOFF_SCENE, 0.0, runs, sizeof runs / sizeof runs[0],
                                             CU_END_SEPARATED, 1e-5);
    /* the lift-off is the one next to the bulkhead level (x = 1.25 m), not a later one */
    CHECK(t_ref > 0.14 && t_ref < 0.15);
    /* and the default run's error bars see a check run that agrees */
    cu_scene s;
    if (tst_load_scene(LIFTOFF_SCENE, &s))
        return;
    cu_sim_result r;
    cu_sim_errors eb;
    cu_error e;
    if (cu_simulate_with_errors(&s, NULL, &r, NULL, &eb, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "%s", e.message);
        return;
    }
    CHECK(eb.consistent);
    CHECK(isfinite(eb.clip3ms_cumulative_accel_g) && eb.clip3ms_cumulative_accel_g < 0.01);
    CHECK(isfinite(eb.min_clearance_m) && eb.min_clearance_m < 1e-3);
}

/* A rest that lasts a fraction of a millisecond: a 1 kg body moving up at about 1 m/s passes
 * through its weight (tests/extreme/light-1kg-17.7.yaml with the funnel slope pinned at 1.54).
 * The run is at rest at that pass at every method, tolerance and step cap; before the pass search
 * (docs/model.md, "A pass through the weight") some ended at rest and others separated 1 ms later,
 * depending on their steps, and the check run disagreed. */
TEST(rest_during_a_brief_pass_through_the_weight_is_found_at_every_accuracy)
{
    static const setting runs[] = {
        {CU_METHOD_RK8PD, 1e-8, 0.0},  {CU_METHOD_RK8PD, 1e-8, 1e-3}, {CU_METHOD_RK8PD, 1e-3, 0.0},
        {CU_METHOD_RK8PD, 1e-5, 5e-3}, {CU_METHOD_BSIMP, 1e-10, 0.0}, {CU_METHOD_RK8PD, 1e-12, 0.2e-3},
    };
    same_end_at_every_setting("tests/extreme/light-1kg-17.7.yaml", 1.54, runs, sizeof runs / sizeof runs[0],
                              CU_END_REST, 1e-4);
}

/* Not a rest at a chamber top: a 5 kg body at 10 m/s on the SP 16 cushion (central-75kg-16m.yaml
 * with mass and speed changed) enters the rest band just as it reaches the bulkhead level, still
 * sinking at 0.6 m/s, and past the top the force drops to 0.7 of the weight.  The run must go on
 * to its real rest, 4.4 cm deeper (a review found the first version of the chamber-top fix
 * ending it there); the minimum clearance is the deeper one. */
TEST(no_rest_at_a_chamber_top_while_the_body_still_sinks)
{
    cu_scene s;
    if (tst_load_scene("cases/sp16/central-75kg-16m.yaml", &s))
        return;
    s.cushion.funnel_slope = 1.54; /* as reviewed */
    s.impactor.mass_kg = 5.0;
    s.drop_kind = CU_DROP_VELOCITY;
    s.drop_value = s.impact_velocity_m_s = 10.0;
    cu_sim_result r;
    cu_error e;
    if (cu_simulate(&s, NULL, &r, NULL, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "%s", e.message);
        return;
    }
    CHECK_INT(r.end, CU_END_REST);
    CHECK(r.run.t_end_s > 0.2);        /* not the chamber-top moment at 0.146 s */
    CHECK(r.min_clearance_m < 0.81);   /* 0.803 m, not 0.847 m */
}
