/* test_calibrate.c -- calibration on synthetic drop tests: known perturbed parameters, noise,
 * hum, offsets and CFC filtering; recovery within the stated confidence interval; ratings with
 * the true parameters; the calibrated cushion file; the results JSON; the CLI. */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "calibrate.h"
#include "calibrated.h"
#include "fsutil.h"
#include "config.h"
#include "jsonread.h"
#include "tst.h"

static const char *cal_dir(const char *name, char *buf, size_t size)
{
    snprintf(buf, size, "%s/%s", tst_tmpdir(), name);
    mkdir(buf, 0755);
    return buf;
}

/* Short records keep the suite quick: 0.2 s at 10 kHz, rtol 1e-7. */
static const char *const FOUR_TESTS =
    "    - {name: a, data: a.csv, impactor: {shape: sphere, mass: 5.7 kg, radius: 0.1 m},\n"
    "       impact_velocity: 5.5 m/s, vents: {opening: 1}}\n"
    "    - {name: b, data: b.csv, impactor: {shape: sphere, mass: 5.7 kg, radius: 0.1 m},\n"
    "       impact_velocity: 5.5 m/s, vents: {opening: 0}}\n"
    "    - {name: c, data: c.csv, impactor: {shape: sphere, mass: 10.7 kg, radius: 0.1 m},\n"
    "       impact_velocity: 7 m/s, vents: {opening: 1}}\n"
    "    - {name: d, data: d.csv, impactor: {shape: sphere, mass: 10.7 kg, radius: 0.1 m},\n"
    "       impact_velocity: 7 m/s, vents: {opening: 0}}\n";

/* Write the case and synthesize its records from the nominal cushion changed by (param, theta). */
static int synth_case(const char *dir, const char *tests, const cu_cal_param *param, const double *theta, int np,
                      unsigned long seed, cu_validation *vc, char *case_path, size_t size)
{
    char cwd[PATH_MAX];
    if (!getcwd(cwd, sizeof cwd))
        snprintf(cwd, sizeof cwd, ".");
    snprintf(case_path, size, "%s/validation.yaml", dir);
    FILE *fp = fopen(case_path, "w");
    if (!fp)
        return -1;
    fprintf(fp,
            "validation:\n"
            "  cushion: %s/cases/demonstrator/cushion.yaml\n"
            "  solver: {rtol: 1e-7}\n"
            "  filter: {cfc: 60}\n"
            "  columns: {ground_force: F_plate, acceleration: a_imp}\n"
            "  tests:\n%s",
            cwd, tests);
    fclose(fp);
    cu_error err;
    if (cu_validation_load(case_path, vc, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "load: %s:%d: %s", err.file, err.line, err.message);
        return -1;
    }
    cu_cushion truth;
    cu_cal_apply(&vc->cushion, param, theta, np, &truth);
    cu_dt_synth_opts o;
    cu_dt_synth_opts_default(&o);
    o.length_s = 0.2;
    snprintf(o.unit[CU_DT_ACCEL], sizeof o.unit[0], "g");
    for (size_t i = 0; i < vc->n_tests; i++) {
        o.seed = seed + i;
        if (cu_droptest_synthesize(vc, i, &truth, &o, "SYNTHETIC test data", NULL, &err) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "synthesize: %s", err.message);
            cu_validation_free(vc);
            return -1;
        }
    }
    return 0;
}

static void check_inside(const cu_cal_result *r, int j, double truth, double max_half_rel)
{
    double half = 0.5 * (r->ci_high[j] - r->ci_low[j]);
    if (!(fabs(r->value[j] - truth) <= half))
        tst_fail(__FILE__, __LINE__, "%s = %.6g, CI %.6g .. %.6g does not hold the true %.6g",
                 cu_cal_param_name(r->param[j]), r->value[j], r->ci_low[j], r->ci_high[j], truth);
    if (!(half > 0 && half < max_half_rel * truth))
        tst_fail(__FILE__, __LINE__, "%s: CI half-width %.3g is not an informative interval", cu_cal_param_name(r->param[j]),
                 half);
    /* the autocorrelation-aware interval is wider than the one for independent residuals */
    CHECK(r->std_error[j] > r->std_error_iid[j]);
}

TEST(calibrate_recovers_exhaust_scale_within_its_ci)
{
    char dir[PATH_MAX], path[PATH_MAX + 32];
    cal_dir("cal-exhaust", dir, sizeof dir);
    cu_cal_param p = CU_CAL_EXHAUST;
    double truth = 1.4;
    cu_validation vc;
    if (synth_case(dir, FOUR_TESTS, &p, &truth, 1, 77, &vc, path, sizeof path))
        return;
    cu_cal_result r;
    cu_error err;
    if (cu_calibrate(&vc, NULL, &r, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "calibrate: %s", err.message);
        cu_validation_free(&vc);
        return;
    }
    CHECK_INT(r.n, 1);
    CHECK_INT(r.param[0], CU_CAL_EXHAUST);
    CHECK(r.converged);
    CHECK(r.identifiable);
    CHECK(r.cost_final < 0.01 * r.cost_initial);
    check_inside(&r, 0, truth, 0.01);
    for (size_t i = 0; i < r.n_tests; i++) {
        CHECK(r.final_eval[i].ok && r.final_eval[i].rated[CU_DT_GROUND_FORCE]);
        CHECK(r.final_eval[i].rating[CU_DT_GROUND_FORCE].overall > 0.94);
        /* the fitted model explains the record down to its noise: a few N, not the misfit */
        CHECK(r.final_eval[i].rms < 3.0);
        CHECK(r.final_eval[i].rms < r.nominal_eval[i].rms);
    }

    /* the calibrated cushion file loads and reproduces the fitted model */
    char ypath[PATH_MAX + 32], jpath[PATH_MAX + 32];
    snprintf(ypath, sizeof ypath, "%s/calibrated.yaml", dir);
    FILE *fp = fopen(ypath, "w");
    if (fp) {
        cu_cal_write_cushion_yaml(fp, &vc, &r);
        fclose(fp);
        cu_cushion c;
        cu_ambient a;
        CHECK_INT(cu_cushion_load(ypath, &c, &a, &err), CU_OK);
        CHECK_REL(c.vent_cd * c.vent_area_max_m2, r.calibrated.vent_cd * r.calibrated.vent_area_max_m2, 1e-9);
        CHECK_REL(c.leakage_area_m2, vc.cushion.leakage_area_m2 * r.value[0], 1e-9);
        CHECK_REL(c.chamber[1].dead_volume_m3, vc.cushion.chamber[1].dead_volume_m3, 1e-9);
        CHECK_NEAR(a.gravity_m_s2, vc.ambient.gravity_m_s2, 1e-12);
    }

    /* the results JSON parses and holds what docs/validation.md lists */
    snprintf(jpath, sizeof jpath, "%s/validation.json", dir);
    fp = fopen(jpath, "w");
    if (fp) {
        cu_cal_write_json(fp, &vc, &r, ypath, 100);
        fclose(fp);
        cu_jdoc *doc;
        if (cu_jdoc_load(jpath, &doc, &err) == CU_OK) {
            const cu_jval *v = cu_jv_get(cu_jdoc_root(doc), "validation");
            CHECK(v != NULL);
            const cu_jval *par = cu_jv_item(cu_jv_get(v, "parameters"), 0);
            CHECK_NEAR(cu_jv_get_number(par, "value"), r.value[0], 1e-12);
            CHECK_NEAR(cu_jv_get_number(par, "ci_low"), r.ci_low[0], 1e-12);
            const cu_jval *tests = cu_jv_get(v, "tests");
            CHECK_INT(cu_jv_size(tests), 4);
            const cu_jval *t0 = cu_jv_item(tests, 0);
            CHECK(!strcmp(cu_jv_get_string(t0, "unit"), "N"));
            CHECK_NEAR(cu_jv_get_number(cu_jv_get(t0, "rating"), "overall"),
                       r.final_eval[0].rating[CU_DT_GROUND_FORCE].overall, 1e-12);
            size_t nt = cu_jv_size(cu_jv_get(cu_jv_get(t0, "measured"), "t_s"));
            CHECK(nt > 50 && nt <= 100);
            CHECK_INT(cu_jv_size(cu_jv_get(cu_jv_get(t0, "simulated"), "values")), nt);
            CHECK(cu_jv_get(cu_jv_get(t0, "channels"), "acceleration") != NULL);
            CHECK(strstr(cu_jv_get_string(v, "data_note"), "SYNTHETIC") != NULL);
            cu_jdoc_free(doc);
        } else {
            tst_fail(__FILE__, __LINE__, "results JSON: %s:%d: %s", err.file, err.line, err.message);
        }
    }
    cu_cal_result_free(&r);
    cu_validation_free(&vc);
}

/* Two parameters: open-vent tests see Cd_v A_v + A_leak, closed ones A_leak alone, so both are
 * identifiable and both are recovered. */
TEST(calibrate_recovers_vent_cd_and_leakage_within_their_ci)
{
    char dir[PATH_MAX], path[PATH_MAX + 32];
    cal_dir("cal-two", dir, sizeof dir);
    cu_cal_param p[2] = {CU_CAL_VENT_CD, CU_CAL_LEAKAGE};
    double truth[2] = {0.72, 0.0045};
    cu_validation vc;
    if (synth_case(dir, FOUR_TESTS, p, truth, 2, 1234, &vc, path, sizeof path))
        return;
    cu_cal_opts o;
    memset(&o, 0, sizeof o);
    CHECK_INT(cu_cal_parse_list("vent_cd,leakage", o.fit, &o.n_fit, NULL), CU_OK);
    cu_cal_result r;
    cu_error err;
    if (cu_calibrate(&vc, &o, &r, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "calibrate: %s", err.message);
        cu_validation_free(&vc);
        return;
    }
    CHECK(r.converged && r.identifiable);
    check_inside(&r, 0, truth[0], 0.02);
    check_inside(&r, 1, truth[1], 0.05);
    CHECK(fabs(r.corr[0][1]) < 1.0);
    cu_cal_result_free(&r);
    cu_validation_free(&vc);
}

/* The model with the parameters that made the data rates excellent; the nominal one does not
 * on the open-vent tests, which the exhaust area changes most. */
TEST(calibrate_true_parameters_rate_excellent)
{
    char dir[PATH_MAX], path[PATH_MAX + 32];
    cal_dir("cal-truth", dir, sizeof dir);
    cu_cal_param p = CU_CAL_EXHAUST;
    double truth = 1.4;
    cu_validation vc;
    if (synth_case(dir, FOUR_TESTS, &p, &truth, 1, 99, &vc, path, sizeof path))
        return;
    cu_dt_record rec[4];
    cu_error err;
    for (size_t i = 0; i < 4; i++)
        if (cu_droptest_read(&vc, i, &rec[i], &err) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "read: %s", err.message);
            return;
        }
    cu_cushion tc;
    cu_cal_apply(&vc.cushion, &p, &truth, 1, &tc);
    cu_cal_eval et[4], en[4];
    CHECK_INT(cu_cal_evaluate(&vc, rec, &tc, 0, et, &err), CU_OK);
    CHECK_INT(cu_cal_evaluate(&vc, rec, &vc.cushion, 0, en, &err), CU_OK);
    for (int i = 0; i < 4; i++) {
        CHECK(et[i].ok && et[i].rated[CU_DT_GROUND_FORCE] && et[i].rated[CU_DT_ACCEL]);
        const cu_iso18571_result *q = &et[i].rating[CU_DT_GROUND_FORCE];
        CHECK_INT(q->grade, CU_ISO18571_EXCELLENT);
        CHECK(q->overall > 0.97);
        CHECK(q->corridor > 0.99);
        CHECK(et[i].rating[CU_DT_ACCEL].overall > 0.94);
    }
    /* tests a and c have open vents */
    CHECK(en[0].rating[CU_DT_GROUND_FORCE].overall < et[0].rating[CU_DT_GROUND_FORCE].overall - 0.02);
    CHECK(en[2].rating[CU_DT_GROUND_FORCE].overall < et[2].rating[CU_DT_GROUND_FORCE].overall - 0.02);
    CHECK(en[2].rating[CU_DT_GROUND_FORCE].grade != CU_ISO18571_EXCELLENT);
    cu_cal_eval_free(et, 4);
    cu_cal_eval_free(en, 4);
    for (int i = 0; i < 4; i++)
        cu_dt_record_free(&rec[i]);
    cu_validation_free(&vc);
}

TEST(calibrate_parameter_lists)
{
    cu_cal_param p[CU_CAL_NPARAM];
    int n;
    cu_error err;
    CHECK_INT(cu_cal_parse_list("exhaust_scale", p, &n, &err), CU_OK);
    CHECK_INT(n, 1);
    CHECK_INT(cu_cal_parse_list("cd,leakage,bulkhead,funnel", p, &n, &err), CU_OK);
    CHECK_INT(n, 4);
    CHECK_INT(p[3], CU_CAL_FUNNEL);
    CHECK_INT(cu_cal_parse_list("exhaust,bogus", p, &n, &err), CU_EINPUT);
    CHECK(strstr(err.message, "bogus") != NULL);
    CHECK_INT(cu_cal_parse_list("cd,vent_cd", p, &n, &err), CU_EINPUT);
    CHECK_INT(cu_cal_parse_list("exhaust,cd,leakage", p, &n, &err), CU_EINPUT);
    CHECK(strstr(err.message, "separated") != NULL);
    CHECK_INT(cu_cal_parse_list("", p, &n, &err), CU_EINPUT);
    /* exhaust_scale multiplies what the other parameters set */
    cu_cushion c, out;
    memset(&c, 0, sizeof c);
    c.vent_cd = 0.6;
    c.leakage_area_m2 = 0.003;
    c.has_leakage = 1;
    cu_cal_param q[2] = {CU_CAL_EXHAUST, CU_CAL_VENT_CD};
    double th[2] = {1.5, 0.5};
    cu_cal_apply(&c, q, th, 2, &out);
    CHECK_NEAR(out.vent_cd, 0.75, 1e-15);
    CHECK_NEAR(out.leakage_area_m2, 0.0045, 1e-15);
}

/* The verb: a one-test case (short), its files, and its errors. */
TEST(calibrate_cli)
{
    char dir[PATH_MAX], path[PATH_MAX + 32], out[PATH_MAX + 32], buf[8192];
    cal_dir("cal-cli", dir, sizeof dir);
    static const char *const one = "    - {name: 'open 5.5', data: a.csv, impactor: {shape: sphere, mass: 5.7 kg, radius: 0.1 m},\n"
                                   "       impact_velocity: 5.5 m/s, vents: {opening: 1}}\n";
    cu_cal_param p = CU_CAL_EXHAUST;
    double truth = 1.2;
    cu_validation vc;
    if (synth_case(dir, one, &p, &truth, 1, 5, &vc, path, sizeof path))
        return;
    cu_validation_free(&vc);
    snprintf(out, sizeof out, "%s/out", dir);
    int rc = tst_run(buf, sizeof buf, "'%s' calibrate '%s' --out '%s' --threads 1 2>&1", tst_cushion_bin(), path, out);
    CHECK_INT(rc, 0);
    CHECK(strstr(buf, "exhaust_scale") != NULL);
    CHECK(strstr(buf, "excellent") != NULL);
    char f[PATH_MAX + 96];
    snprintf(f, sizeof f, "%s/validation.json", out);
    CHECK(access(f, R_OK) == 0);
    snprintf(f, sizeof f, "%s/validation-cushion.yaml", out);
    CHECK(access(f, R_OK) == 0);
    snprintf(f, sizeof f, "%s/validation-overlay/open_5.5.csv", out);
    CHECK(access(f, R_OK) == 0);
    rc = tst_run(buf, sizeof buf, "'%s' calibrate '%s' --fit nonsense 2>&1", tst_cushion_bin(), path);
    CHECK_INT(rc, 2);
    CHECK(strstr(buf, "nonsense") != NULL);
    rc = tst_run(buf, sizeof buf, "'%s' calibrate '%s/missing.yaml' 2>&1", tst_cushion_bin(), dir);
    CHECK_INT(rc, 2);
}

/* Issue 13: exhaust scale and funnel slope fitted jointly.  The funnel slope sets how fast the
 * contact area grows with the penetration, the exhaust how fast the pressure falls: the four
 * conditions (two masses, vents open and closed) move them differently, so both are identified
 * and recovered inside their intervals.  Then the calibrated model file: written with the
 * provenance, loaded back (cu_calibrated_load) to the same estimates, covariance and cushion. */
TEST(calibrate_joint_exhaust_and_funnel_and_model_file_round_trip)
{
    char dir[PATH_MAX], path[PATH_MAX + 32];
    cal_dir("cal-joint", dir, sizeof dir);
    cu_cal_param p[2] = {CU_CAL_EXHAUST, CU_CAL_FUNNEL};
    double truth[2] = {1.3, 0.8};
    cu_validation vc;
    if (synth_case(dir, FOUR_TESTS, p, truth, 2, 4321, &vc, path, sizeof path))
        return;
    cu_cal_opts o;
    memset(&o, 0, sizeof o);
    CHECK_INT(cu_cal_parse_list("exhaust,funnel", o.fit, &o.n_fit, NULL), CU_OK);
    cu_dt_record rec[4];
    cu_error err;
    size_t nread = 0;
    for (; nread < vc.n_tests; nread++)
        if (cu_droptest_read(&vc, nread, &rec[nread], &err) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "read: %s", err.message);
            break;
        }
    cu_cal_result r;
    if (nread != vc.n_tests || cu_cal_fit(&vc, rec, &o, &r, &err) != CU_OK) {
        if (nread == vc.n_tests)
            tst_fail(__FILE__, __LINE__, "fit: %s", err.message);
        for (size_t i = 0; i < nread; i++)
            cu_dt_record_free(&rec[i]);
        cu_validation_free(&vc);
        return;
    }
    CHECK(r.converged && r.identifiable);
    CHECK(r.condition > 1.0 && r.condition < 1e6);
    check_inside(&r, 0, truth[0], 0.02);
    check_inside(&r, 1, truth[1], 0.05);
    CHECK(fabs(r.corr[0][1]) < 0.95);
    CHECK_NEAR(r.corr[0][1], r.cov[0][1] / sqrt(r.cov[0][0] * r.cov[1][1]), 1e-12);
    char warn[8][320];
    CHECK_INT(cu_cal_warnings(&r, warn, 8), 0);

    char mpath[PATH_MAX + 32];
    snprintf(mpath, sizeof mpath, "%s/calibrated.yaml", dir);
    FILE *fp = fopen(mpath, "w");
    CHECK(fp != NULL);
    if (fp) {
        CHECK_INT(cu_calibrated_write(fp, &vc, &r, &err), CU_OK);
        fclose(fp);
        cu_calibrated m;
        if (cu_calibrated_load(mpath, &m, &err) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "load: %s:%d:%d: %s", err.file, err.line, err.column, err.message);
        } else {
            CHECK_INT(m.n, 2);
            CHECK_INT(m.param[0], CU_CAL_EXHAUST);
            CHECK_INT(m.param[1], CU_CAL_FUNNEL);
            CHECK(m.identifiable);
            for (int a = 0; a < 2; a++) {
                CHECK(m.value[a] == r.value[a]);
                CHECK(m.std_error[a] == r.std_error[a]);
                for (int b = 0; b < 2; b++)
                    CHECK(m.cov[a][b] == r.cov[a][b]);
            }
            CHECK_INT((int)m.n_data, 4);
            char sha[65];
            CHECK_INT(cu_sha256_file(vc.test[2].data_path, sha, &err), CU_OK);
            CHECK(!strcmp(m.data[2].sha256, sha));
            CHECK(!strcmp(m.data[2].test, "c"));
            CHECK_INT(cu_sha256_file(vc.cushion_path, sha, &err), CU_OK);
            CHECK(!strcmp(m.nominal_cushion_sha256, sha));
            /* the cushion the file stands for is the fitted one */
            CHECK_REL(m.cushion.vent_cd, r.calibrated.vent_cd, 1e-9);
            CHECK_REL(m.cushion.leakage_area_m2, r.calibrated.leakage_area_m2, 1e-9);
            CHECK_REL(m.cushion.funnel_slope, truth[1], 0.05);
            CHECK(m.cushion.funnel_slope == r.value[1]);
            CHECK_REL(m.nominal_cushion.chamber[1].dead_volume_m3, vc.cushion.chamber[1].dead_volume_m3, 1e-9);
            CHECK_NEAR(m.ambient.gravity_m_s2, vc.ambient.gravity_m_s2, 1e-12);
            cu_calibrated_free(&m);
        }
    }
    cu_cal_result_free(&r);
    for (size_t i = 0; i < nread; i++)
        cu_dt_record_free(&rec[i]);
    cu_validation_free(&vc);
}

/* Two parameters that trade off get a plain warning; so does a fit the data cannot identify. */
TEST(calibrate_warns_when_parameters_trade_off)
{
    cu_cal_result r;
    memset(&r, 0, sizeof r);
    r.n = 2;
    r.param[0] = CU_CAL_EXHAUST;
    r.param[1] = CU_CAL_FUNNEL;
    r.identifiable = 1;
    r.converged = 1;
    r.corr[0][0] = r.corr[1][1] = 1.0;
    r.corr[0][1] = r.corr[1][0] = -0.97;
    char warn[8][320];
    CHECK_INT(cu_cal_warnings(&r, warn, 8), 1);
    CHECK(strstr(warn[0], "exhaust_scale and funnel_slope trade off") != NULL);
    r.corr[0][1] = r.corr[1][0] = 0.5;
    CHECK_INT(cu_cal_warnings(&r, warn, 8), 0);
    r.identifiable = 0;
    r.condition = 1e12;
    CHECK_INT(cu_cal_warnings(&r, warn, 8), 1);
    CHECK(strstr(warn[0], "do not identify") != NULL);
}

/* A malformed model file is refused at the offending line. */
TEST(calibrated_load_rejects_bad_files)
{
    char dir[PATH_MAX], path[PATH_MAX + 32];
    cal_dir("cal-bad", dir, sizeof dir);
    snprintf(path, sizeof path, "%s/bad.yaml", dir);
    static const char *const bad[] = {
        "  parameters:\n    - {name: exhaust_scale, nominal: 1, value: 1.4, lower: 0.1, upper: 10}\n"
        "    - {name: flux, nominal: 1, value: 1, lower: 0.1, upper: 10}\n"
        "  identifiable: false\n",
        "  parameters:\n    - {name: exhaust_scale, nominal: 1, value: 1.4, lower: 0.1, upper: 10}\n"
        "    - {name: funnel_slope, nominal: 1, value: 1, lower: 0.1, upper: 10}\n"
        "  identifiable: true\n  covariance: [[1e-6, 2e-7], [3e-7, 1e-6]]\n",
        "  parameters:\n    - {name: exhaust_scale, nominal: 1, value: 12, lower: 0.1, upper: 10}\n"
        "  identifiable: true\n  covariance: [[1e-6]]\n",
        "  parameters:\n    - {name: exhaust_scale, nominal: 1, value: 1.4, lower: 0.1, upper: 10}\n"
        "  identifiable: true\n",
    };
    static const char *const why[] = {"unknown parameter 'flux'", "not symmetric", "value", "needs its covariance"};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        FILE *fp = fopen(path, "w");
        CHECK(fp != NULL);
        if (!fp)
            return;
        fprintf(fp, "calibration:\n  case: x\n  case_file: x.yaml\n  case_sha256: \"0\"\n  data: []\n%s"
                    "nominal_cushion: {}\n", bad[k]);
        fclose(fp);
        cu_calibrated m;
        cu_error err;
        CHECK_INT(cu_calibrated_load(path, &m, &err), CU_EINPUT);
        CHECK(err.line > 1);
        if (!strstr(err.message, why[k]) && !strstr(err.field, why[k]))
            tst_fail(__FILE__, __LINE__, "case %zu: '%s' (field %s) does not say '%s'", k, err.message, err.field,
                     why[k]);
    }
}

/* --per-record: two tests made with different exhaust scales (1.2 and 1.6) disagree beyond their
 * noise -- each test's own fit finds its truth, the warning is raised and the hull holds both
 * truths, where the joint interval holds neither; two tests made with one value (1.4) agree: no
 * warning, and each own fit holds the truth. */
static const char *const TWO_TESTS =
    "    - {name: a, data: a.csv, impactor: {shape: sphere, mass: 5.7 kg, radius: 0.1 m},\n"
    "       impact_velocity: 5.5 m/s, vents: {opening: 1}}\n"
    "    - {name: c, data: c.csv, impactor: {shape: sphere, mass: 10.7 kg, radius: 0.1 m},\n"
    "       impact_velocity: 7 m/s, vents: {opening: 1}}\n";

static int per_record_fit(const char *name, double truth_a, double truth_c, cu_validation *vc, cu_cal_result *r)
{
    char dir[PATH_MAX], path[PATH_MAX + 32];
    cal_dir(name, dir, sizeof dir);
    cu_cal_param p = CU_CAL_EXHAUST;
    if (synth_case(dir, TWO_TESTS, &p, &truth_a, 1, 91, vc, path, sizeof path))
        return -1;
    cu_error err;
    if (truth_c != truth_a) { /* the second record made again with its own value */
        cu_cushion other;
        cu_cal_apply(&vc->cushion, &p, &truth_c, 1, &other);
        cu_dt_synth_opts o;
        cu_dt_synth_opts_default(&o);
        o.length_s = 0.2;
        snprintf(o.unit[CU_DT_ACCEL], sizeof o.unit[0], "g");
        o.seed = 92;
        if (cu_droptest_synthesize(vc, 1, &other, &o, "SYNTHETIC test data", NULL, &err) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "synthesize: %s", err.message);
            cu_validation_free(vc);
            return -1;
        }
    }
    cu_cal_opts opts;
    memset(&opts, 0, sizeof opts);
    opts.per_record = 1;
    if (cu_calibrate(vc, &opts, r, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "calibrate: %s", err.message);
        cu_validation_free(vc);
        return -1;
    }
    return 0;
}

TEST(calibrate_per_record_fits_show_tests_that_disagree)
{
    cu_validation vc;
    cu_cal_result r;
    if (per_record_fit("cal-disagree", 1.2, 1.6, &vc, &r))
        return;
    CHECK(r.has_records_fit && r.records_fitted == 2);
    CHECK_NEAR(r.record_value[0 * CU_CAL_NPARAM], 1.2, 0.02);
    CHECK_NEAR(r.record_value[1 * CU_CAL_NPARAM], 1.6, 0.02);
    CHECK(r.model_form[0]);
    /* the joint interval holds neither truth; the hull holds both */
    CHECK(!(r.ci_low[0] <= 1.2 && 1.2 <= r.ci_high[0]) && !(r.ci_low[0] <= 1.6 && 1.6 <= r.ci_high[0]));
    CHECK(r.hull_low[0] <= 1.2 && r.hull_high[0] >= 1.6);
    CHECK(r.hull_low[0] >= r.lower[0] && r.hull_high[0] <= r.upper[0]); /* never past the parameter's box */
    char warn[16][320];
    int nw = cu_cal_warnings(&r, warn, 16), found = 0;
    for (int k = 0; k < nw; k++)
        found |= strstr(warn[k], "model-form") != NULL;
    CHECK(found);
    cu_cal_result_free(&r);
    cu_validation_free(&vc);

    if (per_record_fit("cal-agree", 1.4, 1.4, &vc, &r))
        return;
    CHECK(r.has_records_fit && r.records_fitted == 2);
    CHECK(!r.model_form[0]);
    for (size_t i = 0; i < 2; i++)
        CHECK_NEAR(r.record_value[i * CU_CAL_NPARAM], 1.4, 0.02);
    CHECK(r.hull_low[0] <= r.ci_low[0] && r.hull_high[0] >= r.ci_high[0]);
    nw = cu_cal_warnings(&r, warn, 16);
    for (int k = 0; k < nw; k++)
        CHECK(strstr(warn[k], "model-form") == NULL);
    cu_cal_result_free(&r);
    cu_validation_free(&vc);
}
