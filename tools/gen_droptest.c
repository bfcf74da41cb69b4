/* gen_droptest.c -- write synthetic drop-test records for a validation case.
 *
 * For every test of CASE.yaml the Cushion model is run with the case's cushion changed by the
 * --set parameters (the "true" cushion), sampled at 10 kHz with a pre-trigger baseline, and
 * white noise, 50 Hz mains hum and sensor offsets are added (cu_droptest_synthesize,
 * src/valid/droptest.h).  Each file is written to the test's `data:` path and says in its comment
 * header that it is synthetic and how it was made.  Deterministic: test i uses the seed
 * SEED + i with GSL's mt19937.
 *
 * Build and run (from the repository root):
 *   make build/libcushion.a
 *   cc -std=c11 -Wall -Wextra -O2 -D_POSIX_C_SOURCE=200809L -Isrc/base -Isrc/io -Isrc/metrics -Isrc/model -Isrc/valid \
 *      tools/gen_droptest.c build/libcushion.a $(pkg-config --libs gsl nlopt yaml-0.1) -lm -lpthread \
 *      -o build/gen_droptest
 *   build/gen_droptest cases/demonstrator/validation.yaml --set exhaust_scale=1.4 --seed 20240611
 *
 * Units in the headers: force N, acceleration g, pressures kPa (the case file leaves the units to
 * the headers, as real data files usually do).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calibrate.h"
#include "droptest.h"
#include "version.h"

static int usage(void)
{
    fprintf(stderr, "usage: gen_droptest CASE.yaml [--set PARAM=VALUE]... [--seed N]\n"
                    "  PARAM: exhaust_scale, vent_cd, leakage_area (m^2), bulkhead_cd, funnel_slope\n");
    return 2;
}

int main(int argc, char **argv)
{
    const char *case_path = NULL;
    unsigned long seed = 20240611UL;
    cu_cal_param param[CU_CAL_NPARAM];
    double theta[CU_CAL_NPARAM];
    int np = 0;
    char settings[512] = "";
    size_t sl = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--seed") && i + 1 < argc) {
            seed = strtoul(argv[++i], NULL, 10);
        } else if (!strcmp(argv[i], "--set") && i + 1 < argc) {
            const char *a = argv[++i], *eq = strchr(a, '=');
            if (!eq)
                return usage();
            char name[64];
            snprintf(name, sizeof name, "%.*s", (int)(eq - a), a);
            cu_error err;
            cu_cal_param p[CU_CAL_NPARAM];
            int n;
            if (cu_cal_parse_list(name, p, &n, &err) != CU_OK || np >= CU_CAL_NPARAM) {
                fprintf(stderr, "gen_droptest: %s\n", err.message);
                return 2;
            }
            param[np] = p[0];
            theta[np++] = strtod(eq + 1, NULL);
            sl += (size_t)snprintf(settings + sl, sizeof settings - sl, "%s%s = %g", sl ? ", " : "",
                                   cu_cal_param_name(p[0]), theta[np - 1]);
        } else if (argv[i][0] == '-') {
            return usage();
        } else {
            case_path = argv[i];
        }
    }
    if (!case_path)
        return usage();
    cu_error err;
    cu_validation vc;
    if (cu_validation_load(case_path, &vc, &err) != CU_OK) {
        char buf[2048];
        cu_error_format(&err, buf, sizeof buf);
        fprintf(stderr, "gen_droptest: %s\n", buf);
        return 2;
    }
    cu_cushion truth;
    cu_cal_apply(&vc.cushion, param, theta, np, &truth);

    cu_dt_synth_opts o;
    cu_dt_synth_opts_default(&o);
    snprintf(o.unit[CU_DT_GROUND_FORCE], sizeof o.unit[0], "N");
    o.decimals[CU_DT_GROUND_FORCE] = 2;
    snprintf(o.unit[CU_DT_ACCEL], sizeof o.unit[0], "g");
    o.decimals[CU_DT_ACCEL] = 4;
    for (int c = CU_DT_PRESSURE; c < CU_DT_MAX_CH; c++) {
        snprintf(o.unit[c], sizeof o.unit[0], "kPa");
        o.decimals[c] = 4;
    }
    int rc = 0;
    for (size_t i = 0; i < vc.n_tests; i++) {
        o.seed = seed + i;
        char note[2048];
        const cu_droptest *t = &vc.test[i];
        /* shared lines first (the results show what all files have in common), then the test */
        int len = snprintf(note, sizeof note,
                           "SYNTHETIC DATA -- NOT A MEASUREMENT.  No public drop-test data exist for rescue cushions.\n"
                           "Made by tools/gen_droptest.c (cushion %s) from the Cushion lumped model for %s,\n"
                           "with the case's cushion changed to %s: the \"true\" values a calibration should recover.\n"
                           "Sampled at %.0f Hz, %.0f ms per record, first contact %.0f ms after the start plus a random\n"
                           "fraction of a sample.  Added: white Gaussian noise (sd %.3g N force, %.3g m/s^2 acceleration,\n"
                           "%.3g Pa pressure), %.3g N of %.0f Hz mains hum and a %.3g N offset on the force.\n"
                           "The ground force is the model's ground_force_N (docs/validation.md); pressures are gauge.\n",
                           CU_VERSION, case_path, np ? settings : "nothing (the nominal cushion)", o.rate_Hz,
                           1e3 * o.length_s, 1e3 * o.pre_s, o.noise_sd[CU_DT_GROUND_FORCE], o.noise_sd[CU_DT_ACCEL],
                           o.noise_sd[CU_DT_PRESSURE], o.hum_amp[CU_DT_GROUND_FORCE], o.hum_Hz,
                           o.offset[CU_DT_GROUND_FORCE]);
        if (len > 0 && (size_t)len < sizeof note)
            snprintf(note + len, sizeof note - (size_t)len,
                     "This test: %s of %.4g kg at %.4g m/s, vent area %.4g m^2; mt19937 seed %lu.",
                     t->impactor.shape == CU_SHAPE_SPHERE ? "sphere" : "plate", t->impactor.mass_kg,
                     t->impact_velocity_m_s, t->vent_area_m2, o.seed);
        double contact;
        if (cu_droptest_synthesize(&vc, i, &truth, &o, note, &contact, &err) != CU_OK) {
            char buf[2048];
            cu_error_format(&err, buf, sizeof buf);
            fprintf(stderr, "gen_droptest: %s\n", buf);
            rc = 1;
            break;
        }
        printf("%s  (contact at %.6f s)\n", t->data_path, contact);
    }
    cu_validation_free(&vc);
    return rc;
}
