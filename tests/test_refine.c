/* test_refine.c -- certify re-runs a scene whose run it cannot trust (docs/certify.md, "Re-run
 * on doubt").
 *
 * The scene (tests/data/refine/): a 50 kg sphere 25 cm from the wall of the large SP 16 example at
 * a corner of its uncertainty box, whose energy audit fails at the case's rtol 1e-8 (residual
 * 1.3e-6 against the standard's 1e-6) with figures that agree with a run 100x tighter.  Checked:
 * the plain run does fail its audit (else this test proves nothing); certify's verdict comes from
 * the re-run at 1e-10, which passes its audit and is PASS, and results say so; the re-run's
 * figures equal a direct run at 1e-10. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "case.h"
#include "certify.h"
#include "errest.h"
#include "scene_util.h"
#include "simulate.h"
#include "tst.h"

#define REFINE_CASE "tests/data/refine/certify.yaml"

TEST(certify_reruns_a_scene_whose_energy_audit_fails)
{
    cu_case *cs = calloc(1, sizeof *cs);
    cu_certification cert;
    cu_error err;
    if (!cs)
        return;
    if (cu_case_load(REFINE_CASE, NULL, cs, &err) != CU_OK || cu_certify_prepare(cs, &cert, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "%s", err.message);
        cu_case_free(cs);
        free(cs);
        return;
    }
    CHECK_INT((int)cert.n_scenes, 1);
    cu_cert_scene *sc = &cert.scenes[0];
    double energy_max = cs->std->energy_residual_max.value;

    /* the premise: at the case's tolerance the run is not trusted */
    cu_sim_result r1;
    CHECK_INT(cu_simulate(&sc->scene, NULL, &r1, NULL, &err), CU_OK);
    CHECK(sc->scene.solver.rtol == 1e-8);
    CHECK(r1.energy_residual_rel > energy_max);
    cu_scene fine = sc->scene;
    fine.solver.rtol = 1e-8 / CU_CERT_REFINE_FACTOR;

    CHECK_INT(cu_certify_run(&cert, 1, &err), CU_OK);
    CHECK(sc->refined_from_rtol == 1e-8);
    CHECK(strstr(sc->refine_cause, "energy audit") != NULL);
    CHECK(sc->scene.solver.rtol == 1e-8); /* the case's, for whatever copies the scene (an uncertainty study) */
    CHECK(sc->energy_ok && sc->res.energy_residual_rel <= energy_max);
    CHECK_INT(sc->verdict, CU_VERDICT_PASS);
    CHECK(strstr(sc->reason, "re-run at rtol 1e-10") != NULL);

    /* the figures are the re-run's: those of a direct run at 1e-10 */
    cu_sim_result r2;
    CHECK_INT(cu_simulate(&fine, NULL, &r2, NULL, &err), CU_OK);
    CHECK(r2.min_clearance_m == sc->res.min_clearance_m);
    CHECK(r2.clip3ms_cumulative_accel_g == sc->res.clip3ms_cumulative_accel_g);
    cu_certification_free(&cert);
    cu_case_free(cs);
    free(cs);
}

TEST(check_run_whose_tolerance_cannot_be_finer_gives_no_error_bar)
{
    /* The check run asks for rtol / 100, but not below 1e-13: a run at 5e-13 would be checked at
     * 1e-13, only 5x finer, and the difference between them would not be the run's tolerance
     * error.  Such a check gives no bar (inconsistent, infinite) instead of a small one; at
     * 1e-10 the check is 100x finer and the bars are finite. */
    cu_scene *s = malloc(sizeof *s);
    cu_sim_result *r = malloc(sizeof *r);
    if (!s || !r || tst_load_scene("cases/sp16/central-150kg-16m.yaml", s)) {
        free(s), free(r);
        return;
    }
    cu_sim_errors e;
    cu_error err;
    cu_sim_opts o = {CU_SIM_HIC, 0.0};
    s->solver.method = CU_METHOD_RK8PD;
    s->solver.rtol = 1e-10;
    CHECK_INT(cu_simulate_with_errors(s, &o, r, NULL, &e, &err), CU_OK);
    CHECK_INT(e.tol_refined, 1);
    CHECK_INT(e.consistent, 1);
    CHECK(isfinite(e.peak_accel_g) && isfinite(e.min_clearance_m));
    s->solver.rtol = 5e-13;
    CHECK_INT(cu_simulate_with_errors(s, &o, r, NULL, &e, &err), CU_OK);
    CHECK_INT(e.tol_refined, 0);
    CHECK_INT(e.consistent, 0);
    CHECK(isinf(e.peak_accel_g) && isinf(e.min_clearance_m));
    free(s), free(r);
}
