/* cmd_calibrate.c -- `cushion calibrate CASE.yaml [--fit LIST] [--per-record] [--out DIR] [--threads N] [--pdf]`
 *
 * Fits the model to the case's drop tests (calibrate.h), prints the fitted values with their
 * confidence intervals and the ISO/TS 18571 ratings, and writes to DIR (default out/<name of the
 * case file's directory>):  <stem>.json (results, docs/validation.md), <stem>-cushion.yaml (the
 * calibrated cushion) and <stem>-overlay/<test>.csv (the compared curves at full resolution),
 * <stem> being the case file's name without extension; with --pdf also <stem>.pdf, the dossier
 * (report.h) with its validation section drawn from those results.
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "calibrate.h"
#include "calibrated.h"
#include "cli.h"
#include "fsutil.h"
#include "progress.h"
#include "report.h"

#define USAGE "usage: cushion calibrate CASE.yaml [--fit LIST] [--per-record] [--out DIR] [--threads N] [--pdf]"

static int usage(const char *msg)
{
    fprintf(stderr, "cushion calibrate: %s\n%s\n", msg, USAGE);
    return 2;
}

/* Name of the directory holding path ("." for a bare file name) and the file's stem. */
static void case_names(const char *path, char *dir, size_t dsize, char *stem, size_t ssize)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    size_t n = strlen(base);
    const char *dot = strrchr(base, '.');
    if (dot && dot != base)
        n = (size_t)(dot - base);
    snprintf(stem, ssize, "%.*s", (int)n, n ? base : "validation");
    if (!slash) {
        snprintf(dir, dsize, "validation");
        return;
    }
    const char *end = slash, *b = slash;
    while (b > path && b[-1] != '/')
        b--;
    if (end == b)
        snprintf(dir, dsize, "validation");
    else
        snprintf(dir, dsize, "%.*s", (int)(end - b), b);
    if (!strcmp(dir, ".") || !strcmp(dir, ".."))
        snprintf(dir, dsize, "validation");
}

/* Test names become file names: keep letters, digits and . - _; anything else is '_'. */
static void safe_name(const char *s, char *out, size_t size)
{
    size_t k = 0;
    for (; *s && k + 1 < size; s++) {
        char c = *s;
        int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' ||
                 c == '_';
        out[k++] = ok ? c : '_';
    }
    out[k] = '\0';
}

int cu_cmd_calibrate(int argc, char **argv)
{
    const char *case_path = NULL, *fit = NULL, *out_dir = NULL;
    int pdf = 0, per_record = 0;
    int threads = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--fit") || !strcmp(a, "--out") || !strcmp(a, "--threads")) {
            if (i + 1 >= argc) {
                char m[96];
                snprintf(m, sizeof m, "%s needs a value", a);
                return usage(m);
            }
            const char *v = argv[++i];
            if (!strcmp(a, "--fit")) {
                fit = v;
            } else if (!strcmp(a, "--out")) {
                out_dir = v;
            } else {
                if (cu_cli_whole(v, 1, 64, &threads))
                    return usage("--threads expects a whole number from 1 to 64");
            }
        } else if (!strcmp(a, "--pdf")) {
            pdf = 1;
        } else if (!strcmp(a, "--per-record")) {
            per_record = 1;
        } else {
            char m[256];
            if (cu_cli_operand(a, &case_path, "case file", m, sizeof m))
                return usage(m);
        }
    }
    if (!case_path)
        return usage("a validation case file is needed");

    cu_error err;
    cu_error_clear(&err);
    cu_cal_opts opts;
    memset(&opts, 0, sizeof opts);
    opts.threads = threads;
    opts.per_record = per_record;
    if (fit && cu_cal_parse_list(fit, opts.fit, &opts.n_fit, &err) != CU_OK) {
        cu_cli_report_error(&err);
        fprintf(stderr, "%s\n", USAGE);
        return 2;
    }
    cu_validation vc;
    if (cu_validation_load(case_path, &vc, &err) != CU_OK)
        return cu_cli_report_error(&err);

    char dir[CU_PATH_MAX], stem[CU_NAME_MAX];
    case_names(case_path, dir, sizeof dir, stem, sizeof stem);
    char out[CU_PATH_MAX + 8];
    if (out_dir)
        snprintf(out, sizeof out, "%s", out_dir);
    else
        snprintf(out, sizeof out, "out/%s", dir);

    fprintf(stderr, "cushion calibrate: %zu tests, fitting %s ...\n", vc.n_tests, fit ? fit : "exhaust_scale");
    cu_cal_result res;
    opts.progress = cu_progress_open(stderr);
    cu_status cst = cu_calibrate(&vc, &opts, &res, &err);
    cu_progress_close(opts.progress);
    if (cst != CU_OK) {
        cu_validation_free(&vc);
        return cu_cli_report_error(&err);
    }
    cu_cal_print_summary(stdout, &vc, &res);

    /* the results, the calibrated cushion, the overlays and the PDF are one output set
     * (fsutil.h): written into a staging directory, moved together at the end */
    char json_path[CU_PATH_MAX * 2], yaml_path[CU_PATH_MAX * 2], stage[CU_PATH_MAX + 64];
    snprintf(json_path, sizeof json_path, "%s/%s.json", out, stem);
    snprintf(yaml_path, sizeof yaml_path, "%s/%s-cushion.yaml", out, stem);
    cu_outset set;
    cu_outset_begin(&set);
    cu_status st = cu_outset_add_dir(&set, out, stage, sizeof stage, &err);
    char sjson[CU_PATH_MAX * 3], path[CU_PATH_MAX * 3];
    snprintf(sjson, sizeof sjson, "%s/%s.json", stage, stem);
    cu_atomic_file af;
    if (!st) {
        snprintf(path, sizeof path, "%s/%s-cushion.yaml", stage, stem);
        if (!(st = cu_atomic_open(&af, path, &err))) {
            cu_cal_write_cushion_yaml(af.fp, &vc, &res);
            st = cu_atomic_commit(&af, &err);
        }
    }
    /* the calibrated model (estimates, covariance, provenance) for `model: ...` in other cases */
    char model_path[CU_PATH_MAX * 2];
    snprintf(model_path, sizeof model_path, "%s/%s-calibrated.yaml", out, stem);
    if (!st) {
        snprintf(path, sizeof path, "%s/%s-calibrated.yaml", stage, stem);
        if (!(st = cu_atomic_open(&af, path, &err))) {
            if ((st = cu_calibrated_write(af.fp, &vc, &res, &err)))
                cu_atomic_abort(&af);
            else
                st = cu_atomic_commit(&af, &err);
        }
    }
    for (size_t i = 0; i < vc.n_tests && !st; i++) {
        char name[CU_NAME_MAX];
        safe_name(vc.test[i].name, name, sizeof name);
        snprintf(path, sizeof path, "%s/%s-overlay/%s.csv", stage, stem, name);
        if (!(st = cu_atomic_open(&af, path, &err))) {
            cu_cal_write_overlay_csv(af.fp, &vc, &res, i);
            st = cu_atomic_commit(&af, &err);
        }
    }
    if (!st && !(st = cu_atomic_open(&af, sjson, &err))) {
        /* the JSON names the cushion file by the path it will have */
        cu_cal_write_json(af.fp, &vc, &res, yaml_path, 300);
        st = cu_atomic_commit(&af, &err);
    }
    char pdf_path[CU_PATH_MAX * 2];
    snprintf(pdf_path, sizeof pdf_path, "%s/%s.pdf", out, stem);
    if (!st && pdf) {
        /* the dossier (report.h) draws its validation section from the results just written */
        snprintf(path, sizeof path, "%s/%s.pdf", stage, stem);
        st = cu_report_write(sjson, NULL, path, NULL, &err);
    }
    if (!st)
        st = cu_outset_commit(&set, &err);
    int rc = 0;
    if (st) {
        rc = cu_cli_report_staged(&set, &err);
    } else {
        printf("\nwrote %s\n      %s\n      %s\n      %s/%s-overlay/*.csv\n", json_path, yaml_path, model_path, out,
               stem);
        if (pdf)
            printf("      %s\n", pdf_path);
    }
    cu_outset_abort(&set);
    cu_cal_result_free(&res);
    cu_validation_free(&vc);
    return rc;
}
