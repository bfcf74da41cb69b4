/* test_calib_coverage.c -- does the calibration's 95 % interval hold what it claims?
 *
 * 200 synthetic drop tests of one condition, each with its own seed (white noise, 50 Hz hum of
 * random phase, sensor offset, sub-sample contact time), made in memory from the model with a
 * known exhaust scale; each is calibrated alone (cu_cal_fit: the fit and its interval, no
 * ratings) and the interval must hold the truth in 92-98 % of them (binomial sd at 95 % and 200
 * trials: 1.5 %).  Kept cheap (about 25 s of CPU): records of 0.15 s, solver rtol 1e-5, xtol
 * 1e-4 (a twentieth of a standard error), and the minimiser starts near the truth with a small
 * first step (the interval is taken at the optimum, wherever the search began). */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "calibrate.h"
#include "tst.h"

#define N_RECORDS 200

TEST(calibrate_interval_covers_the_truth_in_95_percent)
{
    char cwd[PATH_MAX], path[PATH_MAX + 64];
    if (!getcwd(cwd, sizeof cwd))
        snprintf(cwd, sizeof cwd, ".");
    snprintf(path, sizeof path, "%s/coverage.yaml", tst_tmpdir());
    FILE *fp = fopen(path, "w");
    CHECK(fp != NULL);
    if (!fp)
        return;
    fprintf(fp,
            "validation:\n"
            "  cushion: %s/cases/demonstrator/cushion.yaml\n"
            "  solver: {rtol: 1e-5}\n"
            "  filter: {cfc: 60}\n"
            "  columns: {ground_force: F_plate}\n"
            "  tests:\n"
            "    - {name: a, data: a.csv, impactor: {shape: sphere, mass: 5.7 kg, radius: 0.1 m},\n"
            "       impact_velocity: 5.5 m/s, vents: {opening: 1}}\n",
            cwd);
    fclose(fp);
    cu_validation vc;
    cu_error err;
    if (cu_validation_load(path, &vc, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "load: %s", err.message);
        return;
    }
    /* truth: exhaust scale 1.4 on the demonstrator cushion; the case's nominal is 1.38 of it, so
     * the fitted factor's true value is 1.4 / 1.38 */
    const cu_cal_param p = CU_CAL_EXHAUST;
    const double k_truth = 1.4, k_start = 1.38, truth = k_truth / k_start;
    cu_cushion demo = vc.cushion, tc;
    cu_cal_apply(&demo, &p, &k_truth, 1, &tc);
    cu_cal_apply(&demo, &p, &k_start, 1, &vc.cushion);
    cu_dt_synth_opts o;
    cu_dt_synth_opts_default(&o);
    o.length_s = 0.15;
    const size_t n = (size_t)floor(o.length_s * o.rate_Hz + 0.5);
    double *raw[CU_DT_MAX_CH] = {0};
    raw[CU_DT_GROUND_FORCE] = malloc(n * sizeof(double));
    cu_cal_opts opts = {0};
    opts.threads = 1;
    opts.xtol = 1e-4;
    opts.initial_step = 0.02; /* the start is 1.5 % from the truth */
    int covered = 0, covered_iid = 0, fitted = 0;
    double sum_z2 = 0.0;
    for (int s = 0; s < N_RECORDS && raw[CU_DT_GROUND_FORCE]; s++) {
        o.seed = 880000 + (unsigned long)s;
        cu_dt_record rec;
        cu_cal_result r;
        if (cu_droptest_synth_raw(&vc, 0, &tc, &o, n, raw, NULL, &err) != CU_OK ||
            cu_droptest_process(&vc, 0, 0.0, 1.0 / o.rate_Hz, n, (const double *const *)raw, "synthetic", NULL,
                                &rec, &err) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "seed %lu: %s", o.seed, err.message);
            break;
        }
        if (cu_cal_fit(&vc, &rec, &opts, &r, &err) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "seed %lu: fit: %s", o.seed, err.message);
            cu_dt_record_free(&rec);
            break;
        }
        fitted++;
        CHECK(r.identifiable && !r.at_bound[0]);
        CHECK(r.baseline_se[0] > 0.0);
        covered += truth >= r.ci_low[0] && truth <= r.ci_high[0];
        covered_iid += truth >= r.ci_low_iid[0] && truth <= r.ci_high_iid[0];
        double z = (r.value[0] - truth) / r.std_error[0];
        sum_z2 += z * z;
        cu_cal_result_free(&r);
        cu_dt_record_free(&rec);
    }
    free(raw[CU_DT_GROUND_FORCE]);
    cu_validation_free(&vc);
    CHECK_INT(fitted, N_RECORDS);
    printf("  coverage of the 95 %% interval: %d of %d (textbook interval %d); rms of error / std error %.3f\n",
           covered, fitted, covered_iid, sqrt(sum_z2 / (fitted ? fitted : 1)));
    CHECK(covered >= 92 * N_RECORDS / 100 && covered <= 98 * N_RECORDS / 100);
}
