/* cmd_certify.c -- `cushion certify CASE.yaml [--jobs N] [--out DIR] [--json FILE|-] [--quiet] [--pdf]` */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adapt_table.h"
#include "case.h"
#include "certify.h"
#include "certify_output.h"
#include "certify_series.h"
#include "cli.h"
#include "fsutil.h"
#include "progress.h"
#include "report.h"
#include "uncert_run.h"
#include "validity.h"

#define USAGE "usage: cushion certify CASE.yaml [--jobs N] [--out DIR] [--json FILE|-] [--quiet] [--pdf]\n"

static int usage(const char *msg)
{
    fprintf(stderr, "cushion certify: %s\n" USAGE, msg);
    return 2;
}

int cu_cmd_certify(int argc, char **argv)
{
    const char *case_path = NULL, *out_dir = NULL, *json_path = NULL;
    int jobs = 1, quiet = 0, pdf = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--jobs") || !strcmp(a, "-j") || !strcmp(a, "--out") || !strcmp(a, "--json")) {
            if (i + 1 >= argc)
                return usage("an option needs a value");
            const char *v = argv[++i];
            if (!strcmp(a, "--out"))
                out_dir = v;
            else if (!strcmp(a, "--json"))
                json_path = v;
            else if (cu_cli_whole(v, 1, 256, &jobs))
                return usage("--jobs needs a whole number from 1 to 256");
        } else if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
            quiet = 1;
        } else if (!strcmp(a, "--pdf")) {
            pdf = 1;
        } else {
            char m[256];
            if (cu_cli_operand(a, &case_path, "case file", m, sizeof m))
                return usage(m);
        }
    }
    if (!case_path)
        return usage("a case file is needed");

    cu_error err;
    cu_error_clear(&err);
    /* `vents: {table: FILE}`: the adaptive settings table of `cushion adapt` (adapt_table.h) */
    cu_case_hooks hooks = {cu_adapt_table_vent_loader};
    cu_case *cs = calloc(1, sizeof *cs);
    if (!cs) {
        fprintf(stderr, "cushion: out of memory\n");
        return 1;
    }
    int rc = 0;
    cu_outset set;
    cu_outset_begin(&set);
    cu_certification cert;
    memset(&cert, 0, sizeof cert);
    cu_cert_inputs *inputs = calloc(1, sizeof *inputs);
    if (!inputs) {
        rc = 1;
        fprintf(stderr, "cushion: out of memory\n");
        goto done;
    }
    if (cu_case_load(case_path, &hooks, cs, &err) != CU_OK || cu_certify_prepare(cs, &cert, &err) != CU_OK ||
        cu_cert_hash_inputs(cs, inputs, &err) != CU_OK) {
        rc = cu_cli_report_error(&err);
        goto done;
    }
    /* the scenes of the test matrix are built from the standard: each inside the model's domain */
    for (size_t i = 0; i < cert.n_scenes; i++)
        if (cu_validity_scene(&cert.scenes[i].scene, &err) != CU_OK) {
            /* a scene of the matrix has no file of its own: the case made it */
            if (!err.file[0])
                snprintf(err.file, sizeof err.file, "%s", case_path);
            rc = cu_cli_report_error(&err);
            goto done;
        }
    FILE *table = json_path && !strcmp(json_path, "-") ? stderr : stdout;
    char dir[CU_PATH_MAX + 8];
    if (out_dir)
        snprintf(dir, sizeof dir, "%s", out_dir);
    else
        snprintf(dir, sizeof dir, "out/%s", cs->id);
    /* staged from the start, so that an interrupted run has its staging directory to remove */
    char stage[CU_PATH_MAX + 64], json_stage[CU_PATH_MAX + 64];
    const char *json_file = json_path;
    if (cu_outset_add_dir(&set, dir, stage, sizeof stage, &err) != CU_OK) {
        rc = cu_cli_report_error(&err);
        goto done;
    }
    if (json_path && strcmp(json_path, "-")) {
        if (cu_outset_add(&set, json_path, json_stage, sizeof json_stage, &err) != CU_OK) {
            rc = cu_cli_report_error(&err);
            goto done;
        }
        json_file = json_stage;
    }
    if (!quiet)
        fprintf(table, "certify: %zu scenes on %d thread%s ...\n", cert.n_scenes, jobs, jobs == 1 ? "" : "s");
    /* series.json is always written: format it on the workers, not serially afterwards */
    cert.after_scene = cu_cert_series_format_scene;
    cert.progress = cs->uncert ? cu_progress_open(stderr) : NULL; /* a short run needs no bar */
    if (cu_certify_run(&cert, jobs, &err) != CU_OK) {
        rc = cu_cli_report_error(&err);
        goto done;
    }
    if (cs->uncert) {
        if (!quiet)
            fprintf(table, "uncertainty: robust and probabilistic verdicts over %d parameter%s ...\n", cs->uncert->n,
                    cs->uncert->n == 1 ? "" : "s");
        cert.unc = calloc(1, sizeof *cert.unc);
        if (!cert.unc || cu_uncert_run(&cert, cs->uncert, jobs, cert.unc, &err) != CU_OK) {
            rc = cert.unc ? cu_cli_report_error(&err) : 1;
            goto done;
        }
    }
    cu_status st = cu_cert_write_outputs(&cert, inputs, stage, json_file, &err);
    if (!st && pdf) {
        char results[CU_PATH_MAX + 96];
        snprintf(results, sizeof results, "%s/results.json", stage);
        st = cu_report_write(results, NULL, NULL, NULL, &err);
    }
    if (!st)
        st = cu_outset_commit(&set, &err);
    if (st) {
        rc = cu_cli_report_staged(&set, &err);
        goto done;
    }
    if (!quiet) {
        cu_cert_print_table(table, &cert);
        if (cert.unc)
            cu_unc_print_table(table, cert.unc, &cert);
        cu_cert_print_timing(table, &cert);
        fprintf(table, "results: %s/results.json, %s/results.csv (timings: %s/timing.json)\n", dir, dir, dir);
        if (pdf)
            fprintf(table, "dossier: %s/dossier.pdf\n", dir);
    }
    if (json_path && !strcmp(json_path, "-"))
        cu_cert_results_json(stdout, &cert, inputs);
    rc = cu_unc_combined(cert.overall, cert.unc) == CU_VERDICT_PASS ? 0 : 1;
done:
    cu_outset_abort(&set);
    cu_progress_close(cert.progress);
    cu_certification_free(&cert);
    cu_case_free(cs);
    free(cs);
    free(inputs);
    return rc;
}
