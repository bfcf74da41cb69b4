/* cmd_verify.c -- `cushion verify TABLE.yaml --cushion FILE [--case CASE.yaml] [--standard FILE] [--grid N]
 * [--local-evaluations N] [--jobs N] [--out DIR] [--json FILE|-] [--quiet]`: the inspector's independent
 * check of a settings table; --case takes the parameter box (and calibrated model) from the adaptation
 * case instead of trusting the table's; --local-evaluations sets the inspector's own search over the
 * box (adapt_verify.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adapt_verify.h"
#include "cli.h"
#include "fsutil.h"
#include "progress.h"
#include "report.h"

#define USAGE                                                                                       \
    "usage: cushion verify TABLE.yaml --cushion FILE [--case CASE.yaml] [--standard FILE] [--grid N] "           \
    "[--local-evaluations N] [--jobs N] [--out DIR] [--json FILE|-] [--quiet] [--pdf]\n"

static int usage(const char *msg)
{
    fprintf(stderr, "cushion verify: %s\n" USAGE, msg);
    return 2;
}

int cu_cmd_verify(int argc, char **argv)
{
    const char *table = NULL, *cushion = NULL, *standard = NULL, *out_dir = NULL, *json = NULL;
    cu_verify_opts o;
    cu_verify_opts_default(&o);
    int quiet = 0, pdf = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--cushion") || !strcmp(a, "--standard") || !strcmp(a, "--grid") || !strcmp(a, "--jobs") ||
            !strcmp(a, "-j") || !strcmp(a, "--out") || !strcmp(a, "--json") || !strcmp(a, "--case") ||
            !strcmp(a, "--local-evaluations")) {
            if (i + 1 >= argc)
                return usage("an option needs a value");
            const char *v = argv[++i];
            if (!strcmp(a, "--cushion"))
                cushion = v;
            else if (!strcmp(a, "--case"))
                o.case_path = v;
            else if (!strcmp(a, "--standard"))
                standard = v;
            else if (!strcmp(a, "--out"))
                out_dir = v;
            else if (!strcmp(a, "--json"))
                json = v;
            else if (!strcmp(a, "--local-evaluations")) {
                /* the inspector's own search over a parameter box (0: the grid and listed points only) */
                if (cu_cli_whole(v, 0, 100000, &o.local_evals))
                    return usage("--local-evaluations needs a whole number from 0 to 100000");
            }
            else if (!strcmp(a, "--grid") ? cu_cli_whole(v, 2, 15, &o.grid) : cu_cli_whole(v, 1, 256, &o.jobs))
                return usage(!strcmp(a, "--grid") ? "--grid needs a whole number from 2 to 15"
                                                  : "--jobs needs a whole number from 1 to 256");
        } else if (!strcmp(a, "--quiet")) {
            quiet = 1;
        } else if (!strcmp(a, "--pdf")) { /* --pdf: the inspector's report (report.h) */
            pdf = 1;
        } else {
            char m[256];
            if (cu_cli_operand(a, &table, "table", m, sizeof m))
                return usage(m);
        }
    }
    if (!table || (!cushion && !o.case_path))
        return usage("a settings table and --cushion FILE (or --case CASE.yaml) are needed");
    cu_error err;
    cu_error_clear(&err);
    cu_adapt_table *t = malloc(sizeof *t);
    if (!t) {
        fprintf(stderr, "cushion verify: out of memory\n");
        return 1;
    }
    char sha[65];
    if (cu_adapt_table_read(table, t, &err) || cu_sha256_file(table, sha, &err)) {
        free(t);
        return cu_cli_report_error(&err);
    }
    cu_verify_result r;
    int rc, wfail = 0;
    cu_outset set;
    cu_outset_begin(&set);
    if (!quiet)
        fprintf(stderr, "verify: %d areas, %d x %d grid each, on %d thread%s ...\n", t->n_mass_areas * t->n_vel_areas,
                o.grid, o.grid, o.jobs, o.jobs == 1 ? "" : "s");
    o.progress = cu_progress_open(stderr);
    cu_status vst = cu_adapt_verify(t, cushion, standard, &o, &r, &err);
    cu_progress_close(o.progress);
    if (vst) {
        rc = cu_cli_report_error(&err);
        cu_verify_result_free(&r); /* what the failed run had allocated (it starts from zero) */
        goto done;
    }
    char path[CU_PATH_MAX + 64];
    if (out_dir) {
        snprintf(path, sizeof path, "%s/verification.json", out_dir);
    } else {
        const char *slash = strrchr(table, '/');
        int n = slash ? (int)(slash - table) : 0;
        snprintf(path, sizeof path, "%.*s%sverification.json", n, table, slash ? "/" : "");
    }
    /* verification.json, the --json copy and the PDF are one output set (fsutil.h) */
    char staged[2][CU_PATH_MAX + 160];
    const char *targets[2] = {path, json && strcmp(json, "-") ? json : NULL};
    rc = r.verdict == CU_VERIFY_PASS ? 0 : 1;
    for (int k = 0; k < 2; k++) {
        if (!targets[k])
            continue;
        cu_atomic_file af;
        if (cu_outset_add(&set, targets[k], staged[k], sizeof staged[k], &err) ||
            cu_atomic_open(&af, staged[k], &err)) {
            rc = cu_cli_report_staged(&set, &err);
            wfail = 1;
            break;
        }
        cu_verify_write_json(af.fp, t, table, sha, &r);
        if (cu_atomic_commit(&af, &err)) {
            rc = cu_cli_report_staged(&set, &err);
            wfail = 1;
            break;
        }
    }
    if (json && !strcmp(json, "-"))
        cu_verify_write_json(stdout, t, table, sha, &r);
    else if (!quiet)
        cu_verify_print(stdout, t, &r);
    cu_verify_result_free(&r);
    /* --pdf: the inspector's verification report next to verification.json (report.h) */
    if (pdf && !wfail) {
        char tpl[CU_PATH_MAX], out[CU_PATH_MAX + 64], sout[CU_PATH_MAX + 200];
        cu_report_default_out(path, "verification.pdf", out, sizeof out);
        cu_report_default_out(staged[0], "verification.pdf", sout, sizeof sout);
        if (cu_report_find_template("inspector-verification", tpl, sizeof tpl, &err) != CU_OK ||
            cu_report_write(staged[0], tpl, sout, NULL, &err) != CU_OK) {
            rc = cu_cli_report_staged(&set, &err);
            wfail = 1;
        } else if (!quiet)
            fprintf(stderr, "report: %s\n", out);
    }
    if (!wfail && cu_outset_commit(&set, &err))
        rc = cu_cli_report_staged(&set, &err);
done:
    cu_outset_abort(&set);
    cu_adapt_table_free(t);
    free(t);
    return rc;
}
