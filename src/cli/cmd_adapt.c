/* cmd_adapt.c -- `cushion adapt CASE.yaml [--areas KxL] [--jobs N] [--out DIR] [--no-maps]
 * [--no-sensitivity] [--quiet]` */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "adapt_memo.h"
#include "adapt_run.h"
#include "adapt_uncert.h"
#include "cli.h"
#include "fsutil.h"
#include "progress.h"
#include "report.h"

#define USAGE                                                                                       \
    "usage: cushion adapt CASE.yaml [--areas KxL] [--jobs N] [--out DIR] [--no-maps] [--no-sensitivity] " \
    "[--quiet] [--pdf]\n"

static int usage(const char *msg)
{
    fprintf(stderr, "cushion adapt: %s\n" USAGE, msg);
    return 2;
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static cu_status write_file(const char *path, int kind, const cu_adapt_table *t, const char *sha,
                            const cu_adapt_maps *maps, const cu_adapt_sens *sens, int n_sens, cu_error *err)
{
    cu_atomic_file af;
    cu_status st = cu_atomic_open(&af, path, err);
    if (st)
        return st;
    if (kind == 0)
        cu_adapt_write_json(af.fp, t, sha, maps, sens, n_sens);
    else if (kind == 1)
        cu_adapt_write_maps_csv(af.fp, maps);
    else
        cu_adapt_write_sens_csv(af.fp, sens, n_sens, &t->limits);
    return cu_atomic_commit(&af, err);
}

int cu_cmd_adapt(int argc, char **argv)
{
    const char *case_path = NULL, *out_dir = NULL;
    int K = 0, L = 0, jobs = 1, maps_on = 1, sens_on = 1, quiet = 0, pdf = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--areas") || !strcmp(a, "--jobs") || !strcmp(a, "-j") || !strcmp(a, "--out")) {
            if (i + 1 >= argc)
                return usage("an option needs a value");
            const char *v = argv[++i];
            if (!strcmp(a, "--areas")) {
                char x;
                if (sscanf(v, "%d%c%d", &K, &x, &L) != 3 || (x != 'x' && x != 'X') || K < 1 || L < 1 ||
                    K > CU_ADAPT_MAX_AREAS || L > CU_ADAPT_MAX_AREAS)
                    return usage("--areas needs KxL with 1 <= K, L <= 32, e.g. 5x5");
            } else if (!strcmp(a, "--out")) {
                out_dir = v;
            } else {
                if (cu_cli_whole(v, 1, 256, &jobs))
                    return usage("--jobs needs a whole number from 1 to 256");
            }
        } else if (!strcmp(a, "--no-maps")) {
            maps_on = 0;
        } else if (!strcmp(a, "--no-sensitivity")) {
            sens_on = 0;
        } else if (!strcmp(a, "--quiet")) {
            quiet = 1;
        } else if (!strcmp(a, "--pdf")) { /* --pdf: the dossier (report.h) */
            pdf = 1;
        } else {
            char m[256];
            if (cu_cli_operand(a, &case_path, "case file", m, sizeof m))
                return usage(m);
        }
    }
    if (!case_path)
        return usage("an adaptation case file is needed");

    cu_error err;
    cu_error_clear(&err);
    cu_adapt_case *c = malloc(sizeof *c);
    cu_adapt_table *t = malloc(sizeof *t);
    cu_adapt_maps maps;
    cu_adapt_sens sens[2];
    memset(&maps, 0, sizeof maps);
    memset(sens, 0, sizeof sens);
    int n_sens = 0, rc = 0;
    cu_outset set; /* every file of the run, all or none (fsutil.h) */
    cu_outset_begin(&set);
    if (!c || !t) {
        free(c);
        free(t);
        fprintf(stderr, "cushion adapt: out of memory\n");
        return 1;
    }
    memset(t, 0, sizeof *t);
    cu_progress *bar = cu_progress_open(stderr); /* NULL (silent) off a terminal */
    struct cu_adapt_memo *memo = NULL;
    double t0 = now_s(), t_table = 0, t_maps = 0, t_sens = 0;
    if (cu_adapt_case_load(case_path, c, &err) || cu_adapt_table_init(t, c, K, L, &err)) {
        rc = cu_cli_report_error(&err);
        goto done;
    }
    if (!maps_on)
        c->map_nm = c->map_nv = 0;
    char dir[CU_PATH_MAX + 8], path[CU_PATH_MAX + 160], sha[65] = "", wdir[CU_PATH_MAX + 64];
    if (out_dir)
        snprintf(dir, sizeof dir, "%s", out_dir);
    else
        snprintf(dir, sizeof dir, "out/%s", c->id);
    if (cu_outset_add_dir(&set, dir, wdir, sizeof wdir, &err)) {
        rc = cu_cli_report_error(&err);
        goto done;
    }

    if (!quiet)
        fprintf(stderr, "adapt: %d x %d areas on %d thread%s ...\n", t->n_mass_areas, t->n_vel_areas, jobs,
                jobs == 1 ? "" : "s");
    /* the runs of the case's own scene, shared by the table, the maps and the sensitivity
     * studies (a run asked for twice is made once; the results are those of separate runs) */
    memo = cu_adapt_case_memo_alloc();
    if (cu_adapt_compute_table_shared(c, t, jobs, cu_progress_report, bar, memo, NULL, &err)) {
        rc = cu_cli_report_staged(&set, &err);
        goto done;
    }
    t_table = now_s() - t0;
    snprintf(path, sizeof path, "%s/adaptation.yaml", wdir);
    if (cu_adapt_table_save(path, t, &err) || cu_sha256_file(path, sha, &err)) {
        rc = cu_cli_report_staged(&set, &err);
        goto done;
    }
    if (c->map_nm > 0) {
        double t1 = now_s();
        if (cu_adapt_compute_maps_shared(c, t, jobs, cu_progress_report, bar, memo, &maps, &err)) {
            rc = cu_cli_report_staged(&set, &err);
            goto done;
        }
        t_maps = now_s() - t1;
    }
    if (sens_on && c->sens_nm > 0) {
        double t1 = now_s();
        for (int alt_pos = 0; alt_pos < 2; alt_pos++) {
            if (alt_pos ? !c->has_alt_position : !c->has_alt_impactor)
                continue;
            if (cu_adapt_compute_sensitivity_shared(c, t, alt_pos, jobs, cu_progress_report, bar, memo, &sens[n_sens],
                                                    &err)) {
                rc = cu_cli_report_staged(&set, &err);
                goto done;
            }
            n_sens++;
        }
        t_sens = now_s() - t1;
    }
    snprintf(path, sizeof path, "%s/adaptation.json", wdir);
    if (write_file(path, 0, t, sha, maps.nm ? &maps : NULL, sens, n_sens, &err)) {
        rc = cu_cli_report_staged(&set, &err);
        goto done;
    }
    if (maps.nm) {
        snprintf(path, sizeof path, "%s/maps.csv", wdir);
        if (write_file(path, 1, t, sha, &maps, sens, n_sens, &err)) {
            rc = cu_cli_report_staged(&set, &err);
            goto done;
        }
    }
    if (n_sens) {
        snprintf(path, sizeof path, "%s/sensitivity.csv", wdir);
        if (write_file(path, 2, t, sha, &maps, sens, n_sens, &err)) {
            rc = cu_cli_report_staged(&set, &err);
            goto done;
        }
    }
    if (!quiet) {
        cu_adapt_print_table(stdout, t);
        cu_adapt_unc_print(stdout, t); /* the parameter box, when the case has one */
        if (maps.nm)
            cu_adapt_print_maps(stdout, &maps);
        for (int i = 0; i < n_sens; i++)
            cu_adapt_print_sensitivity(stdout, &sens[i], &t->limits);
        printf("\nwrote %s/adaptation.yaml (sha256 %s)%s%s\n", dir, sha, maps.nm ? ", maps.csv" : "",
               n_sens ? ", sensitivity.csv" : "");
    }
    /* timings on stderr only: the files stay identical from run to run */
    if (!quiet)
        fprintf(stderr, "adapt: wall time %.2f s (table %.2f s, maps %.2f s, sensitivity %.2f s)\n", now_s() - t0,
                t_table, t_maps, t_sens);
    int na = t->n_mass_areas * t->n_vel_areas, bad = 0, fc = t->opts.final_check;
    for (int i = 0; i < na; i++)
        bad += !t->areas[i].r.feasible || (fc && !t->areas[i].r.final_safe);
    if (bad) {
        fprintf(stderr, "cushion adapt: %d setting%s without a safe vent area or failing the final check at the "
                        "scene's tolerance (see the table)\n",
                bad, bad == 1 ? "" : "s");
        rc = 1;
    }
    /* --pdf: the dossier and the fire-service placard of this run, from adaptation.json (report.h) */
    if (pdf) {
        char tpl[CU_PATH_MAX];
        snprintf(path, sizeof path, "%s/adaptation.json", wdir);
        if (cu_report_write(path, NULL, NULL, NULL, &err) != CU_OK ||
            cu_report_find_template("fire-service-placard", tpl, sizeof tpl, &err) != CU_OK ||
            cu_report_write(path, tpl, NULL, NULL, &err) != CU_OK) {
            rc = cu_cli_report_staged(&set, &err);
            goto done;
        }
        if (!quiet)
            printf("dossier: %s/dossier.pdf, placard: %s/placard.pdf\n", dir, dir);
    }
    if (cu_outset_commit(&set, &err))
        rc = cu_cli_report_staged(&set, &err);
done:
    cu_adapt_memo_free(memo);
    cu_outset_abort(&set);
    cu_progress_close(bar);
    cu_adapt_maps_free(&maps);
    for (int i = 0; i < n_sens; i++)
        cu_adapt_sens_free(&sens[i]);
    cu_adapt_table_free(t);
    free(t);
    free(c);
    return rc;
}
