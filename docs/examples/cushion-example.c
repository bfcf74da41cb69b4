/* cushion-example.c -- a program that uses libcushion through <cushion/cushion.h>: load a scene,
 * simulate it, recompute a metric from the samples, certify a case, look up a vent setting.
 *
 *     cc cushion-example.c -o cushion-example $(pkg-config --cflags --libs cushion)
 *     ./cushion-example SCENE.yaml [CASE.yaml] [TABLE.yaml MASS_KG SPEED_M_S]
 *
 * Exit status: 0 ok (and the case, if given, PASSes), 1 the case does not pass or the estimate is
 * outside the table, 2 an error.  See README.md, "The library". */
#include <cushion/cushion.h>

#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <stdlib.h>

static int fail(const cu_error *err)
{
    char msg[2048];
    cu_error_format(err, msg, sizeof msg);
    fprintf(stderr, "cushion-example: %s\n", msg);
    return 2;
}

/* Simulate a scene, print its figures and the 3 ms clip recomputed from the dense samples. */
static int run_scene(const char *path)
{
    cu_error err;
    cu_error_clear(&err);
    cu_scene scene;
    if (cu_scene_load(path, &scene, &err) != CU_OK)
        return fail(&err);
    cu_sim_opts opts = {CU_SIM_HIC, 0.0};
    cu_sim_result res;
    cu_series series = {0};
    if (cu_simulate(&scene, &opts, &res, &series, &err) != CU_OK) {
        cu_series_free(&series);
        return fail(&err);
    }
    printf("scene: %s\n", res.scene);
    printf("impact velocity: %.4f m/s\n", res.impact_velocity_m_s);
    printf("peak acceleration: %.4f g\n", res.peak_accel_g);
    printf("clip 3 ms: %.4f g\n", res.clip3ms_accel_g);
    printf("HIC15: %.2f\n", res.hic15);
    printf("min clearance: %.4f m\n", res.min_clearance_m);
    /* any time history is a cu_signal: here the simulated one */
    cu_signal sig = {series.t_s, series.accel_g, series.n};
    double level, t_start;
    cu_status st = cu_metric_clip_continuous(&sig, 0.003, &level, &t_start);
    cu_series_free(&series);
    if (st != CU_OK) {
        fprintf(stderr, "cushion-example: the record is shorter than 3 ms\n");
        return 2;
    }
    printf("clip 3 ms from the samples: %.4f g from %.2f ms\n", level, 1e3 * t_start);
    return 0;
}

/* Certify a case on one thread: the verdict of every scene and the overall verdict. */
static int run_case(const char *path)
{
    cu_error err;
    cu_error_clear(&err);
    cu_case *cs = calloc(1, sizeof *cs);
    cu_certification cert = {0};
    int rc = 2;
    if (!cs) {
        fprintf(stderr, "cushion-example: out of memory\n");
        return 2;
    }
    if (cu_case_load(path, cu_certify_hooks(), cs, &err) != CU_OK || cu_certify_prepare(cs, &cert, &err) != CU_OK ||
        cu_certify_run(&cert, 1, &err) != CU_OK) {
        rc = fail(&err);
        goto done;
    }
    for (size_t i = 0; i < cert.n_scenes; i++)
        printf("  %-36s %s (%s)\n", cert.scenes[i].id, cu_verdict_name(cert.scenes[i].verdict),
               cert.scenes[i].governing_text);
    printf("certify: %zu scenes, %zu PASS, %zu FAIL, %zu INCONCLUSIVE, overall %s\n", cert.n_scenes, cert.n_pass,
           cert.n_fail, cert.n_inconclusive, cu_verdict_name(cert.overall));
    rc = cert.overall == CU_VERDICT_PASS ? 0 : 1;
done:
    cu_certification_free(&cert);
    cu_case_free(cs);
    free(cs);
    return rc;
}

/* The vent setting for an estimated jumper from a settings table (`cushion adapt`). */
static int run_lookup(const char *path, double mass_kg, double speed_m_s)
{
    cu_error err;
    cu_error_clear(&err);
    cu_adapt_table *t = calloc(1, sizeof *t);
    if (!t) {
        fprintf(stderr, "cushion-example: out of memory\n");
        return 2;
    }
    if (cu_adapt_table_read(path, t, &err) != CU_OK) {
        free(t);
        return fail(&err);
    }
    cu_adapt_lookup_result r;
    int rc = 0;
    if (cu_adapt_table_lookup(t, mass_kg, speed_m_s, &r) == 0) {
        printf("lookup: %.1f kg at %.2f m/s: vent area %.4f m^2 (opening %.3f), predicted clip %.2f g\n", mass_kg,
               speed_m_s, r.area_m2, r.opening, r.accel_g);
    } else {
        printf("lookup: %.1f kg at %.2f m/s is outside the table: fallback %.4f m^2\n", mass_kg, speed_m_s,
               r.fallback_area_m2);
        rc = 1;
    }
    cu_adapt_table_free(t);
    free(t);
    return rc;
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off(); /* the library checks GSL's return codes itself */
    if (argc != 2 && argc != 3 && argc != 5 && argc != 6) {
        fprintf(stderr, "usage: cushion-example SCENE.yaml [CASE.yaml] [TABLE.yaml MASS_KG SPEED_M_S]\n");
        return 2;
    }
    printf("libcushion %s\n", CU_API_VERSION);
    int rc = run_scene(argv[1]);
    if (rc == 0 && (argc == 3 || argc == 6))
        rc = run_case(argv[2]);
    if (rc != 2 && argc >= 5) {
        int rl = run_lookup(argv[argc - 3], atof(argv[argc - 2]), atof(argv[argc - 1]));
        rc = rl > rc ? rl : rc;
    }
    return rc;
}
