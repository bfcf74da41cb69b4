/* test_fem.c -- the lumped model against the stored OpenRadioss FEM records (issue 17).
 *
 * The records in cases/fem/ are results of an explicit FEM of the same cushions (membrane
 * fabric, uniform-pressure chambers with vents, a rigid impactor; tools/fem/README.md), kept with
 * their deck command, OpenRadioss commit, mesh and run time in each file's header.  No FEM runs
 * here: the records are data.  What is checked:
 *   - every record loads as a drop test and names its provenance;
 *   - the lumped model, calibrated to all twelve demonstrator records (funnel slope and exhaust
 *     scale jointly), rates at least "good" (ISO/TS 18571 > 0.80) on each record's ground force,
 *     except the records docs/fem-comparison.md names with the reason, and calibration lowers
 *     every record's residual; the exhaust scale ends on its lower bound, the sign of the
 *     open-vent gap the doc describes (the FEM's fabric carries force the model does not have);
 *   - on the records where the force is the chamber pressure (vents closed), the funnel slope
 *     alone: every record "good", and the bundled cushion's funnel slope (the calibrated value
 *     cases/demonstrator/cushion.yaml carries) inside the fitted 95 % interval. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "calibrate.h"
#include "calibrated.h"
#include "case.h"
#include "droptest.h"
#include "iso18571.h"
#include "tst.h"

#define FEM_DEMO "cases/fem/demonstrator/validation.yaml"
#define FEM_DEMO_CLOSED "cases/fem/demonstrator/validation-closed.yaml"

/* Records whose calibrated rating may stay below "good", with the reason that
 * docs/fem-comparison.md gives (kept in step by hand: the doc's table lists the same names). */
static const struct {
    const char *name, *reason;
} FEM_EXCEPTIONS[] = {
    {"m5.7-v3-open-h0.05", "open vents at 3 m/s: the longest, lowest pulse, where the membrane share of the FEM force is largest"},
    {"m10.7-v3-open-h0.05", "the same at 10.7 kg"},
    {NULL, NULL},
};

static int is_exception(const char *name)
{
    for (size_t k = 0; FEM_EXCEPTIONS[k].name; k++)
        if (strcmp(FEM_EXCEPTIONS[k].name, name) == 0)
            return 1;
    return 0;
}

static int load(const char *path, cu_validation *vc)
{
    cu_error err;
    if (cu_validation_load(path, vc, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "%s:%d:%d: %s", err.file, err.line, err.column, err.message);
        return -1;
    }
    return 0;
}

TEST(fem_records_load_with_their_provenance)
{
    cu_validation vc;
    if (load(FEM_DEMO, &vc))
        return;
    CHECK_INT((int)vc.n_tests, 12); /* 5.7 and 10.7 kg x 3, 5.5, 7 m/s x vents open, closed */
    for (size_t i = 0; i < vc.n_tests; i++) {
        cu_dt_record rec;
        cu_error err;
        if (cu_droptest_read(&vc, i, &rec, &err) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "%s: %s", vc.test[i].name, err.message);
            continue;
        }
        CHECK(strstr(rec.note, "FEM RECORD") != NULL);
        CHECK(strstr(rec.note, "OpenRadioss bd4557b") != NULL);
        CHECK(strstr(rec.note, "mesh 0.05 m") != NULL);
        CHECK(rec.n > 500 && rec.has[CU_DT_GROUND_FORCE] && rec.has[CU_DT_ACCEL]);
        /* the impact is resolved in the record: a pulse well above the cushion's weight */
        CHECK(rec.peak > 200.0);
        CHECK(rec.t_peak_s > rec.onset_s);
        cu_dt_record_free(&rec);
    }
    cu_validation_free(&vc);
}

static int fit(const char *path, int n_fit, cu_validation *vc, cu_cal_result *r)
{
    if (load(path, vc))
        return -1;
    cu_cal_opts o;
    memset(&o, 0, sizeof o);
    o.n_fit = n_fit;
    o.fit[0] = CU_CAL_FUNNEL;
    o.fit[1] = CU_CAL_EXHAUST;
    cu_error err;
    if (cu_calibrate(vc, &o, r, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "calibrate %s: %s", path, err.message);
        cu_validation_free(vc);
        return -1;
    }
    return 0;
}

/* Every record rated "good" after calibration unless it is a listed exception; the joint cost
 * falls and no record's rating drops by more than 0.02. */
static void check_ratings(const cu_validation *vc, const cu_cal_result *r, int exceptions_allowed)
{
    for (size_t i = 0; i < r->n_tests; i++) {
        const cu_cal_eval *n = &r->nominal_eval[i], *f = &r->final_eval[i];
        CHECK(n->ok && f->ok && f->rated[CU_DT_GROUND_FORCE]);
        if (!f->ok || !f->rated[CU_DT_GROUND_FORCE])
            continue;
        double after = f->rating[CU_DT_GROUND_FORCE].overall;
        if (!(exceptions_allowed && is_exception(vc->test[i].name)) && !(after > 0.80))
            tst_fail(__FILE__, __LINE__, "%s: calibrated ground-force rating %.3f is not good (> 0.80)",
                     vc->test[i].name, after);
        /* the fit lowers the joint cost; no single record may lose more than a trace of its rating */
        double before = n->rating[CU_DT_GROUND_FORCE].overall;
        if (!(after >= before - 0.02))
            tst_fail(__FILE__, __LINE__, "%s: calibration lowered the rating %.3f -> %.3f", vc->test[i].name, before,
                     after);
    }
    CHECK(r->cost_final <= r->cost_initial);
}

TEST(fem_joint_calibration_rates_good_except_the_documented_records)
{
    cu_validation vc;
    cu_cal_result r;
    if (fit(FEM_DEMO, 2, &vc, &r))
        return;
    CHECK(r.converged);
    CHECK(r.cost_final < 0.5 * r.cost_initial);
    check_ratings(&vc, &r, 1);
    /* the exceptions are still below "good" (else the doc's list is stale) */
    for (size_t i = 0; i < r.n_tests; i++)
        if (is_exception(vc.test[i].name) && r.final_eval[i].ok)
            CHECK(r.final_eval[i].rating[CU_DT_GROUND_FORCE].overall <= 0.80);
    /* the open-vent gap: the fit wants less exhaust than any physical vent, down to its bound */
    int je = r.param[0] == CU_CAL_EXHAUST ? 0 : 1;
    CHECK(r.param[je] == CU_CAL_EXHAUST);
    CHECK(r.at_bound[je]);
    cu_cal_result_free(&r);
    cu_validation_free(&vc);
}

TEST(fem_closed_vents_funnel_slope_holds_the_bundled_value)
{
    cu_validation vc;
    cu_cal_result r;
    if (fit(FEM_DEMO_CLOSED, 1, &vc, &r))
        return;
    CHECK(r.converged);
    CHECK(r.identifiable);
    CHECK_INT(r.param[0], CU_CAL_FUNNEL);
    check_ratings(&vc, &r, 0);
    double s = vc.cushion.funnel_slope;
    CHECK(fabs(s - 1.0) > 1e-9); /* the bundled cushion carries the calibrated value, not the geometric 1 */
    if (!(s >= r.ci_low[0] && s <= r.ci_high[0]))
        tst_fail(__FILE__, __LINE__, "bundled funnel slope %.4g outside the FEM-calibrated interval %.4g .. %.4g", s,
                 r.ci_low[0], r.ci_high[0]);
    /* an informative interval: narrower than the +-20 % the uncertainty cases assumed before */
    CHECK(r.ci_high[0] - r.ci_low[0] < 0.4);
    cu_cal_result_free(&r);
    cu_validation_free(&vc);
}

/* Full scale (cases/fem/sp16, one 0.1 m mesh): the records load, and the finding the doc states
 * holds -- at 16.75 m/s the FEM's ground force peaks well below the lumped model's with the
 * geometric funnel slope 1 (0.5-0.65x) on the centre and off-centre impacts, the unsafe direction
 * for the model's clearance; with the calibrated slope the bundled cushion carries, 0.75-1. */
TEST(fem_full_scale_records_load_and_the_fem_is_softer_than_the_model)
{
    cu_validation vc;
    if (load("cases/fem/sp16/validation.yaml", &vc))
        return;
    CHECK_INT((int)vc.n_tests, 6); /* 150 and 75 kg x centre, 25 cm off-centre, 25 cm from the wall */
    for (size_t i = 0; i < vc.n_tests; i++) {
        cu_dt_record rec;
        cu_error err;
        if (cu_droptest_read(&vc, i, &rec, &err) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "%s: %s", vc.test[i].name, err.message);
            continue;
        }
        CHECK(strstr(rec.note, "FEM RECORD") != NULL && strstr(rec.note, "mesh 0.1 m") != NULL);
        cu_cushion geometric = vc.cushion;
        geometric.funnel_slope = 1.0;
        for (int cal = 0; cal < 2 && strncmp(vc.test[i].name, "wall", 4) != 0; cal++) {
            cu_dt_sim sim;
            if (cu_droptest_simulate(&vc, i, cal ? &vc.cushion : &geometric, &rec, &sim, &err) != CU_OK) {
                tst_fail(__FILE__, __LINE__, "%s: %s", vc.test[i].name, err.message);
            } else {
                double ratio = rec.peak / sim.peak_ground_force_N;
                double lo = cal ? 0.75 : 0.4, hi = cal ? 1.0 : 0.75;
                if (!(ratio > lo && ratio < hi))
                    tst_fail(__FILE__, __LINE__, "%s: FEM / lumped peak ground force %.3f at slope %g, the doc says %s",
                             vc.test[i].name, ratio, cal ? vc.cushion.funnel_slope : 1.0,
                             cal ? "0.77-0.98" : "0.5-0.65");
                cu_dt_sim_free(&sim);
            }
        }
        cu_dt_record_free(&rec);
    }
    cu_validation_free(&vc);
}

/* Full scale, the calibration the SP 16 cushions carry (cases/sp16/cushion.yaml): the funnel slope
 * fitted to the four centre and off-centre records jointly and record by record.  The records
 * disagree beyond their noise (150 kg wants 1.54, 75 kg 1.85: docs/fem-comparison.md says why),
 * so the interval carried on is the hull; checked: the fit lifts every record from "poor" to at
 * least "fair" (none reaches "good" at the joint value: the doc's reason), the bundled default lies
 * inside the hull, and the uncertainty cases of cases/sp16 cover the hull. */
TEST(fem_full_scale_funnel_slope_hull_holds_the_bundled_value_and_the_uncertainty_ranges)
{
    cu_validation vc;
    if (load("cases/fem/sp16/validation-centre.yaml", &vc))
        return;
    cu_cal_opts o;
    memset(&o, 0, sizeof o);
    o.n_fit = 1;
    o.fit[0] = CU_CAL_FUNNEL;
    o.per_record = 1;
    cu_cal_result r;
    cu_error err;
    if (cu_calibrate(&vc, &o, &r, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "calibrate: %s", err.message);
        cu_validation_free(&vc);
        return;
    }
    CHECK(r.converged && r.has_records_fit && r.records_fitted == 4);
    CHECK(r.model_form[0]);
    /* the geometric slope 1 rates "poor" on every record, the calibrated one at least "fair"
     * (ISO/TS 18571: poor <= 0.58 < fair <= 0.80 < good) and not "good": the doc's reason */
    cu_cushion geometric = vc.cushion;
    geometric.funnel_slope = 1.0;
    cu_cal_eval ev1[4];
    memset(ev1, 0, sizeof ev1);
    CHECK_INT((int)r.n_tests, 4);
    if (r.n_tests == 4 && cu_cal_evaluate(&vc, r.rec, &geometric, 0, ev1, &err) == CU_OK) {
        for (size_t i = 0; i < r.n_tests; i++) {
            double before = ev1[i].rating[CU_DT_GROUND_FORCE].overall;
            double after = r.final_eval[i].rating[CU_DT_GROUND_FORCE].overall;
            CHECK(ev1[i].ok && before <= 0.58);
            CHECK(after > 0.58 && after <= 0.80);
        }
        cu_cal_eval_free(ev1, r.n_tests);
    } else {
        tst_fail(__FILE__, __LINE__, "evaluate at slope 1: %s", err.message);
    }
    double s = vc.cushion.funnel_slope;
    CHECK(fabs(s - 1.0) > 0.1); /* the calibrated value, not the geometric 1 */
    if (!(s >= r.hull_low[0] && s <= r.hull_high[0]))
        tst_fail(__FILE__, __LINE__, "bundled SP 16 funnel slope %.4g outside the FEM hull %.4g .. %.4g", s,
                 r.hull_low[0], r.hull_high[0]);
    static const char *const cases[] = {"cases/sp16/certify-uncertainty.yaml",
                                        "cases/sp16/certify-uncertainty-full.yaml"};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        cu_case *cs = calloc(1, sizeof *cs);
        if (!cs || cu_case_load(cases[k], NULL, cs, &err) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "%s: %s", cases[k], err.message);
            free(cs);
            continue;
        }
        int found = 0;
        for (int i = 0; cs->uncert && i < cs->uncert->n; i++) {
            const cu_uparam *p = &cs->uncert->p[i];
            if (strcmp(p->key, "cushion.top_sheet.funnel_slope") != 0)
                continue;
            found = 1;
            if (!(p->lo <= r.hull_low[0] && p->hi >= r.hull_high[0]))
                tst_fail(__FILE__, __LINE__, "%s: funnel slope range %.4g .. %.4g does not cover the FEM hull %.4g .. %.4g",
                         cases[k], p->lo, p->hi, r.hull_low[0], r.hull_high[0]);
        }
        CHECK(found);
        cu_case_free(cs);
        free(cs);
    }
    /* the calibrated model file carries the hull, and a case naming it (`model:`) certifies over
     * the hull, uniformly, not over the joint estimate's hair-thin normal */
    char cal_path[1024], case_path[1024], cwd[800];
    CHECK(getcwd(cwd, sizeof cwd) != NULL);
    snprintf(cal_path, sizeof cal_path, "%s/fem-sp16-calibrated.yaml", tst_tmpdir());
    snprintf(case_path, sizeof case_path, "%s/fem-sp16-model.yaml", tst_tmpdir());
    FILE *fp = fopen(cal_path, "w");
    CHECK(fp != NULL);
    if (fp) {
        CHECK_INT(cu_calibrated_write(fp, &vc, &r, &err), CU_OK);
        fclose(fp);
        fp = fopen(case_path, "w");
        if (fp) {
            fprintf(fp,
                    "certify:\n  name: model over the hull\n  cushion: %s/cases/sp16/cushion.yaml\n  model: %s\n"
                    "  standard: %s/standards/din14151-3.yaml\n  vents: {area: 0.1 m^2}\n"
                    "  restrict: {masses: [150 kg], positions: [centre], impactors: [sphere]}\n",
                    cwd, cal_path, cwd);
            fclose(fp);
        }
        cu_case *cs = calloc(1, sizeof *cs);
        if (cs && cu_case_load(case_path, NULL, cs, &err) == CU_OK && cs->uncert) {
            CHECK_INT(cs->uncert->n, 1);
            const cu_uparam *p = &cs->uncert->p[0];
            CHECK(strcmp(p->key, "cushion.top_sheet.funnel_slope") == 0);
            CHECK_INT(p->dist, CU_DIST_UNIFORM);
            CHECK_INT(p->prov, CU_UPROV_CALIBRATED);
            CHECK_NEAR(p->lo, r.hull_low[0], 1e-12 * r.hull_low[0]);
            CHECK_NEAR(p->hi, r.hull_high[0], 1e-12 * r.hull_high[0]);
            CHECK_NEAR(cs->cushion.funnel_slope, r.value[0], 1e-12);
        } else {
            tst_fail(__FILE__, __LINE__, "%s: %s", case_path, err.message);
        }
        if (cs)
            cu_case_free(cs);
        free(cs);
    }
    cu_cal_result_free(&r);
    cu_validation_free(&vc);
}
