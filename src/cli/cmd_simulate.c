/* cmd_simulate.c -- `cushion simulate SCENE.yaml [--json FILE|-] [--csv FILE] [--out DIR]` */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "config.h"
#include "errest.h"
#include "fsutil.h"
#include "sim_output.h"
#include "simulate.h"

static int usage(const char *msg)
{
    fprintf(stderr, "cushion simulate: %s\nusage: cushion simulate SCENE.yaml [--json FILE|-] [--csv FILE] [--out DIR] [--no-error-bars]\n",
            msg);
    return 2;
}

typedef struct {
    const cu_sim_result *res;
    const cu_sim_errors *errs;
    const cu_series *series;
} sim_files;

static void write_json(FILE *fp, const void *user)
{
    const sim_files *f = user;
    cu_sim_result_json(fp, f->res, f->errs);
}

static void write_csv(FILE *fp, const void *user)
{
    const sim_files *f = user;
    cu_series_write_csv(fp, f->series, f->res);
}

int cu_cmd_simulate(int argc, char **argv)
{
    const char *scene_path = NULL, *json_path = NULL, *csv_path = NULL, *out_dir = NULL;
    int with_errors = 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--no-error-bars")) {
            with_errors = 0;
            continue;
        }
        if (!strcmp(a, "--json") || !strcmp(a, "--csv") || !strcmp(a, "--out")) {
            if (i + 1 >= argc)
                return usage("an option needs a value");
            const char *v = argv[++i];
            if (!strcmp(a, "--json"))
                json_path = v;
            else if (!strcmp(a, "--csv"))
                csv_path = v;
            else
                out_dir = v;
        } else {
            char m[256];
            if (cu_cli_operand(a, &scene_path, "scene file", m, sizeof m))
                return usage(m);
        }
    }
    if (!scene_path)
        return usage("a scene file is needed");

    cu_error err;
    cu_error_clear(&err);
    cu_scene scene;
    if (cu_scene_load(scene_path, &scene, &err) != CU_OK)
        return cu_cli_report_error(&err);

    char out_json[CU_PATH_MAX + 32] = "", out_csv[CU_PATH_MAX + 32] = "";
    if (out_dir) {
        snprintf(out_json, sizeof out_json, "%s/result.json", out_dir);
        if (scene.outputs & CU_OUT_TIMESERIES)
            snprintf(out_csv, sizeof out_csv, "%s/timeseries.csv", out_dir);
    }
    int want_series = csv_path || out_csv[0];
    cu_sim_opts opts = {0, 0.0};
    if (scene.outputs & CU_OUT_SUMMARY || json_path || out_dir)
        opts.what |= CU_SIM_HIC;
    if (json_path || out_dir)
        opts.what |= CU_SIM_CLIP_CURVE; /* the JSON carries the clip curve c(T) */
    if (want_series)
        opts.what |= CU_SIM_SERIES;

    cu_sim_result res;
    cu_sim_errors errs;
    cu_series series;
    memset(&series, 0, sizeof series);
    cu_status st = with_errors ? cu_simulate_with_errors(&scene, &opts, &res, want_series ? &series : NULL, &errs, &err)
                               : cu_simulate(&scene, &opts, &res, want_series ? &series : NULL, &err);
    if (st != CU_OK) {
        if (!err.file[0])
            snprintf(err.file, sizeof err.file, "%s", scene_path);
        return cu_cli_report_error(&err);
    }

    /* A figure that is not a number is no result: inside the validity domain it means the
     * numerics failed, and it is reported as that instead of printed as "nan". */
    const struct {
        const char *name;
        double v;
    } fig[] = {{"peak acceleration", res.peak_accel_g},   {"3 ms clip acceleration", res.clip3ms_accel_g},
               {"peak force", res.peak_force_N},          {"minimum clearance", res.min_clearance_m},
               {"maximum penetration", res.max_penetration_m}, {"HIC15", res.has_hic ? res.hic15 : 0.0}};
    for (size_t i = 0; i < sizeof fig / sizeof fig[0]; i++)
        if (!isfinite(fig[i].v)) {
            cu_series_free(&series);
            cu_error_set(&err, CU_ESOLVER, scene_path, 0, 0, NULL,
                         "the run gave no finite %s (%g): no result is printed", fig[i].name, fig[i].v);
            return cu_cli_report_error(&err);
        }

    /* The files are one output set: all of them or none (fsutil.h). */
    sim_files sf = {&res, with_errors ? &errs : NULL, &series};
    const char *paths[4];
    int kinds[4], nf = 0, rc = 0; /* 0 json, 1 csv */
    if (json_path && strcmp(json_path, "-")) {
        paths[nf] = json_path;
        kinds[nf++] = 0;
    }
    if (out_json[0]) {
        paths[nf] = out_json;
        kinds[nf++] = 0;
    }
    if (csv_path) {
        paths[nf] = csv_path;
        kinds[nf++] = 1;
    }
    if (out_csv[0]) {
        paths[nf] = out_csv;
        kinds[nf++] = 1;
    }
    cu_outset set;
    cu_outset_begin(&set);
    st = CU_OK;
    for (int i = 0; i < nf && !st; i++)
        st = cu_outset_write(&set, paths[i], kinds[i] ? write_csv : write_json, &sf, &err);
    if (!st)
        st = cu_outset_commit(&set, &err);
    cu_outset_abort(&set);
    if (st) {
        cu_series_free(&series);
        return cu_cli_report_error(&err);
    }
    if (json_path && !strcmp(json_path, "-"))
        cu_sim_result_json(stdout, &res, with_errors ? &errs : NULL);
    else if (scene.outputs & CU_OUT_SUMMARY || !nf)
        cu_sim_print_summary(stdout, &res, with_errors ? &errs : NULL);
    cu_series_free(&series);
    return rc;
}
