/* test_verify_search.c -- the inspector's own local search over a parameter box (adapt_verify.h):
 * `cushion verify` searches between the points it checks, from its own worst points, so that a
 * table whose search was off or weaker, or whose listed search points were deleted, does not pass
 * where the worst cushion of the box lies off the grid.  The pocket: the pinned SP 16 cushion
 * whose clearance drops from about 0.85 m to 0.61 m between bulkhead openings of 0.04 and 0.065
 * m^2 (tests/data/sp16-cushion-pocket.yaml), a box of [0.005, 0.115] m^2 at 2 levels (the grid:
 * its ends, 0.83 and 0.88 m) and a clearance margin of 0.7 m.
 *
 * Each test also runs verify with its search switched off (local_evals = 0: the grid and the
 * table's listed points, what verify checked before it searched) and shows that verify passing
 * the table: the test fails without the search. */
#include "tst.h"
#include "tst_adapt.h"

#include "adapt.h"
#include "adapt_case.h"
#include "adapt_run.h"
#include "adapt_table.h"
#include "adapt_uncert.h"
#include "adapt_verify.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* adapt's table of a case (K x L areas, 0: the case's), written to file (as a manufacturer hands it over) */
static int table_to_file_kl(const char *case_path, int K, int L, const char *file, cu_adapt_case *c, cu_adapt_table *t)
{
    cu_error err;
    cu_error_clear(&err);
    cu_status st = cu_adapt_case_load(case_path, c, &err);
    if (!st)
        st = cu_adapt_table_init(t, c, K, L, &err);
    if (!st)
        st = cu_adapt_compute_table(c, t, 2, NULL, NULL, &err);
    if (!st)
        st = cu_adapt_table_save(file, t, &err);
    if (st)
        tst_fail(__FILE__, __LINE__, "%s: %s", case_path, err.message);
    return st == CU_OK;
}

static int table_to_file(const char *case_path, const char *file, cu_adapt_case *c, cu_adapt_table *t)
{
    return table_to_file_kl(case_path, 0, 0, file, c, t);
}

/* A pocket table for a test: the case (tst_write_pocket_case: name, local_evals, margin, n_mass),
 * the table made from it and written to <tmp>/<name>-table.yaml, and the pinned cushion's path
 * for verify.  *c and *t are allocated here (freed by the caller, also on failure); 0 on failure. */
typedef struct {
    char cushion[1000], file[1200];
    cu_adapt_case *c;
    cu_adapt_table *t;
} pocket_table;

static int make_pocket_table(const char *name, int local_evals, double margin, int n_mass, pocket_table *p)
{
    char cpath[1024], cwd[900];
    p->c = calloc(1, sizeof *p->c);
    p->t = calloc(1, sizeof *p->t);
    CHECK(getcwd(cwd, sizeof cwd) != NULL);
    snprintf(p->cushion, sizeof p->cushion, "%s/tests/data/sp16-cushion-pocket.yaml", cwd);
    snprintf(p->file, sizeof p->file, "%s/%s-table.yaml", tst_tmpdir(), name);
    return p->c && p->t && tst_write_pocket_case(name, local_evals, margin, n_mass, cpath, sizeof cpath) &&
           table_to_file(cpath, p->file, p->c, p->t);
}

/* verify of table t against its cushion; local_evals as cu_verify_opts (-1 the default) */
static int verify_table(const cu_adapt_table *t, const char *cushion, int local_evals, int jobs, cu_verify_result *vr)
{
    cu_error err;
    cu_error_clear(&err);
    cu_verify_opts vo;
    cu_verify_opts_default(&vo);
    vo.jobs = jobs;
    vo.local_evals = local_evals;
    cu_status st = cu_adapt_verify(t, cushion, NULL, &vo, vr, &err);
    if (st)
        tst_fail(__FILE__, __LINE__, "%s: %s", t->name, err.message);
    return st == CU_OK;
}

/* verify of the table in file against its cushion (as verify_table) */
static int verify_file(const char *file, const char *cushion, int local_evals, int jobs, cu_verify_result *vr)
{
    cu_adapt_table *t = calloc(1, sizeof *t);
    cu_error err;
    cu_error_clear(&err);
    int ok = 0;
    if (cu_adapt_table_read(file, t, &err) == CU_OK)
        ok = verify_table(t, cushion, local_evals, jobs, vr);
    else
        tst_fail(__FILE__, __LINE__, "%s: %s", file, err.message);
    cu_adapt_table_free(t);
    free(t);
    return ok;
}


/* Area i of a pocket table called safe by hand, its stated figures kept: the pocket cushion's
 * vent is fixed, so before adapt's inspection denied it the setting was the vents fully open. */
static void mark_safe(cu_adapt_table *t, int i)
{
    cu_adapt_robust_result *r = &t->areas[i].r;
    cu_adapt_gov open;
    CHECK_INT(cu_adapt_gov_from_name("vents_fully_open", &open), 0);
    r->feasible = r->final_safe = r->printed.ok = 1;
    r->governing = open;
    r->violated = 0;
}

/* The table t, its areas called safe by hand (mark_safe), written to file. */
static int save_marked_safe(cu_adapt_table *t, const char *file)
{
    for (int i = 0; i < t->n_mass_areas * t->n_vel_areas; i++)
        mark_safe(t, i);
    cu_error err;
    cu_error_clear(&err);
    if (cu_adapt_table_save(file, t, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "%s: %s", file, err.message);
        return 0;
    }
    return 1;
}

/* A hostile copy of the one-area pocket table t: called safe, its stated worst cases what verify
 * of the grid alone finds -- the table a manufacturer whose inspection never searched the box
 * would print.  Written to file. */
static int write_grid_placard(cu_adapt_table *t, const char *cushion, const char *file)
{
    cu_adapt_robust_result *r = &t->areas[0].r;
    mark_safe(t, 0);
    cu_verify_result vr;
    if (!verify_table(t, cushion, 0, 2, &vr))
        return 0;
    const cu_verify_area *a = &vr.areas[0];
    cu_verify_worst_from_point(&r->accel, &a->accel, a->accel.accel_g, a->accel.err_accel_g);
    cu_verify_worst_from_point(&r->clearance, &a->clearance, a->clearance.clearance_m, a->clearance.err_clearance_m);
    if (isfinite(a->stability.stability))
        cu_verify_worst_from_point(&r->stability, &a->stability, a->stability.stability, a->stability.err_stability);
    cu_verify_result_free(&vr);
    return save_marked_safe(t, file);
}

TEST(adapt_verify_search_fails_the_grid_table_in_the_pocket)
{
    /* adapt without its local search (local_evaluations: 0, the grid only): at the box's ends the
     * clearance keeps 0.7 m, in the pocket it does not.  adapt's inspection before writing runs
     * verify's own search over the box (24 evaluations, whatever the table's 0) and gives the
     * area no safe setting, naming the point of that search.  The placard adapt would have printed
     * without it -- the area called safe with the grid's figures, made here by hand -- passes a
     * verify of the grid alone and fails verify's own search, in the pocket. */
    pocket_table pt;
    cu_verify_result vr;
    memset(&vr, 0, sizeof vr);
    char hostile[1200];
    snprintf(hostile, sizeof hostile, "%s/vs-grid-placard.yaml", tst_tmpdir());
    int made = make_pocket_table("vs-grid", 0, 0.7, 1, &pt);
    cu_adapt_case *c = pt.c;
    cu_adapt_table *t = pt.t;
    const char *file = pt.file, *cushion = pt.cushion;
    if (!made)
        goto out;
    CHECK(t->pbox && t->pbox->n_points == t->pbox->n_grid_points); /* nothing listed beyond the grid */
    const cu_adapt_robust_result *r = &t->areas[0].r;
    const cu_adapt_unc_area *ua = t->unc ? &t->unc->areas[0] : NULL;
    CHECK(ua != NULL);
    if (!ua)
        goto out;
    printf("  adapt, grid only: feasible %d, clearance %.4f m; its inspection searched %d points (%ld simulations): "
           "%s\n",
           r->feasible, r->clearance.value, ua->inspect_search_points, ua->inspect_search_sims, ua->inspect_denied);
    /* no safe setting: marked as the inspection marks every setting it cannot confirm */
    CHECK_INT(r->feasible, 0);
    CHECK_INT(r->final_safe, 0);
    CHECK_INT(r->printed.ok, 0);
    CHECK_INT(r->governing, CU_GOV_INFEASIBLE);
    CHECK(r->violated & CU_VIOL_CLEARANCE);
    CHECK(r->clearance.value < 0.7); /* the pocket's clearance is the table's */
    CHECK_INT(ua->n_added, 0);       /* adapt's own search did not run */
    CHECK(ua->inspect_search_points > 0 && ua->inspect_search_points <= 3 * CU_VERIFY_LOCAL_EVALS_MIN);
    CHECK(ua->inspect_search_sims > 0 && ua->inspect_search_sims < r->sims);
    /* the reason names the point of the inspector's search, in the pocket */
    double at = NAN;
    CHECK(strstr(ua->inspect_denied, "of the inspector's search") != NULL);
    CHECK(sscanf(ua->inspect_denied, "parameter point (%lf)", &at) == 1 && tst_in_pocket(at));
    /* verify of the written table does not pass it (the table gives no safe setting) */
    if (!verify_file(file, cushion, -1, 2, &vr))
        goto out;
    CHECK(vr.verdict != CU_VERIFY_PASS);
    CHECK_INT(vr.areas[0].verdict, CU_VERIFY_FAIL);
    cu_verify_result_free(&vr);

    /* the hostile placard: the verify of the grid and the listed points alone is fooled */
    if (!write_grid_placard(t, cushion, hostile) || !verify_file(hostile, cushion, 0, 2, &vr))
        goto out;
    CHECK_INT(vr.verdict, CU_VERIFY_PASS);
    CHECK_INT(vr.search_points, 0);
    CHECK(vr.areas[0].clearance.clearance_m > 0.8);
    long sims_grid = vr.sims;
    cu_verify_result_free(&vr);

    /* the inspector's own search, by default (the table's 0 evaluations do not switch it off) */
    if (!verify_file(hostile, cushion, -1, 2, &vr))
        goto out;
    const cu_verify_area *a = &vr.areas[0];
    printf("  pocket: grid clearance %.4f m; the inspector's search %.4f m at %.5f m^2 (%d points, %ld of %ld "
           "simulations); verdict %s at %.5f m^2\n",
           a->search[1].start_value, a->search[1].value, a->search[1].x[0], a->search_points, a->search_sims, vr.sims,
           cu_verify_verdict_name(a->verdict), a->point_x[0]);
    CHECK_INT(vr.local_evals, CU_VERIFY_LOCAL_EVALS_MIN);
    CHECK(vr.verdict != CU_VERIFY_PASS);
    CHECK(a->verdict != CU_VERIFY_PASS);
    CHECK_INT(a->point, -1); /* a point of the inspector's search, named */
    CHECK(tst_in_pocket(a->point_x[0]));
    CHECK(strstr(a->reason, "of the inspector's search") != NULL);
    /* the clearance search started at the grid's worst (a box end) and found the pocket */
    CHECK_INT(a->search[1].searched, 1);
    CHECK(a->search[1].start_value > 0.8);
    CHECK(a->search[1].value < 0.7);
    CHECK(tst_in_pocket(a->search[1].x[0]));
    CHECK(a->clearance.clearance_m < 0.7);
    CHECK_INT(a->worst_point[1], -1);
    /* the counts: every point of the search is in the area's and the table's */
    CHECK(a->search_points > 0 && a->search_points <= 3 * CU_VERIFY_LOCAL_EVALS_MIN);
    CHECK_INT(vr.search_points, a->search_points);
    CHECK(vr.search_sims == a->search_sims && a->search_sims > 0);
    CHECK(vr.sims == sims_grid + vr.search_sims);
    CHECK(a->search_x != NULL && tst_in_pocket(a->search_x[a->search_points - 1]));
    /* adapt's inspection was that search: the same points, the same verdict's point */
    CHECK_INT(ua->inspect_search_points, a->search_points);
    CHECK_INT(ua->inspect_search_sims, a->search_sims);
    CHECK(ua->inspect_denied[0] != '\0'); /* (strstr of "" would pass anything) */
    CHECK(a->reason[0] != '\0');
    CHECK(strstr(ua->inspect_denied, a->reason) != NULL || strstr(a->reason, ua->inspect_denied) != NULL);
    cu_verify_result_free(&vr);

    /* the programs: adapt exits 1 and says why; verify exits 1 on adapt's table and on the
     * hostile one, the search in the text and in verification.json */
    {
        static char out[1 << 15];
        char vdir[1300], adir[1300], json[1400], cpath[1024];
        snprintf(vdir, sizeof vdir, "%s/vs-grid-verify", tst_tmpdir());
        snprintf(adir, sizeof adir, "%s/vs-grid-adapt", tst_tmpdir());
        CHECK(tst_write_pocket_case("vs-grid", 0, 0.7, 1, cpath, sizeof cpath) != NULL);
        int rc = tst_run(out, sizeof out, "'%s' adapt '%s' --jobs 2 --no-maps --no-sensitivity --out '%s' 2>&1",
                         tst_cushion_bin(), cpath, adir);
        CHECK_INT(rc, 1);
        CHECK(strstr(out, "no safe setting by the inspection in 1 area") != NULL);
        CHECK(strstr(out, "of the inspector's search: clearance") != NULL);
        snprintf(json, sizeof json, "%s/adaptation.json", adir);
        static char text[1 << 18];
        CHECK(tst_read_text(json, text, sizeof text) > 0);
        CHECK(strstr(text, "\"denied\": \"parameter point (") != NULL);
        rc = tst_run(out, sizeof out, "'%s' verify '%s' --cushion '%s' --jobs 2 --out '%s' 2>&1", tst_cushion_bin(),
                     file, cushion, vdir);
        CHECK_INT(rc, 1);
        rc = tst_run(out, sizeof out, "'%s' verify '%s' --cushion '%s' --jobs 2 --out '%s' 2>&1", tst_cushion_bin(),
                     hostile, cushion, vdir);
        CHECK_INT(rc, 1);
        CHECK(strstr(out, "the inspector's search over the parameter box (24 evaluations per quantity") != NULL);
        CHECK(strstr(out, "verdict: FAIL") != NULL || strstr(out, "verdict: INCONCLUSIVE") != NULL);
        snprintf(json, sizeof json, "%s/verification.json", vdir);
        CHECK(tst_read_text(json, text, sizeof text) > 0);
        CHECK(strstr(text, "\"parameter_search\"") != NULL);
        CHECK(strstr(text, "\"parameter_point\": -1") != NULL);
        CHECK(strstr(text, "\"local_evaluations\": 24") != NULL);
        /* the inspector may switch the search off, explicitly: then the grid decides (PASS) */
        rc = tst_run(out, sizeof out, "'%s' verify '%s' --cushion '%s' --local-evaluations 0 --jobs 2 --out '%s' 2>&1",
                     tst_cushion_bin(), hostile, cushion, vdir);
        CHECK_INT(rc, 0);
        rc = tst_run(out, sizeof out, "'%s' verify '%s' --cushion '%s' --local-evaluations x 2>&1", tst_cushion_bin(),
                     hostile, cushion);
        CHECK_INT(rc, 2);
        CHECK(strstr(out, "--local-evaluations needs a whole number") != NULL);
        /* a blank or a sign in front is not a whole number either (strtol would skip them) */
        const char *bad[] = {" 5", "+5", "-1", "5 ", ""};
        for (int q = 0; q < 5; q++) {
            rc = tst_run(out, sizeof out, "'%s' verify '%s' --cushion '%s' --local-evaluations '%s' 2>&1",
                         tst_cushion_bin(), hostile, cushion, bad[q]);
            if (rc != 2)
                tst_fail(__FILE__, __LINE__, "--local-evaluations '%s': exit %d, expected 2", bad[q], rc);
        }
    }
out:
    cu_adapt_table_free(t);
    free(t), free(c);
}

/* text with from replaced by to (once; 0 when from is not there) */
static int edit(char *text, size_t cap, const char *from, const char *to)
{
    char *hit = strstr(text, from);
    if (!hit)
        return 0;
    size_t lf = strlen(from), lt = strlen(to), rest = strlen(hit + lf);
    if (strlen(text) - lf + lt + 1 > cap)
        return 0;
    memmove(hit + lt, hit + lf, rest + 1);
    memcpy(hit, to, lt);
    return 1;
}

TEST(adapt_verify_search_hostile_table_without_its_listed_points)
{
    /* adapt with its local search finds the pocket, lists the point and gives the area no safe
     * setting.  A hostile edit deletes the listed point, calls the area safe and raises its stated
     * worst clip to what an inspector finds at the grid: verify of the grid and the listed points
     * passes it; the inspector's own search does not. */
    char bad[1200];
    pocket_table pt;
    snprintf(bad, sizeof bad, "%s/vs-local-hostile.yaml", tst_tmpdir());
    cu_verify_result vr;
    static char text[1 << 20];
    int made = make_pocket_table("vs-local", 12, 0.7, 1, &pt);
    cu_adapt_case *c = pt.c;
    cu_adapt_table *t = pt.t;
    const char *file = pt.file, *cushion = pt.cushion;
    if (!made)
        goto out;
    CHECK_INT(t->areas[0].r.feasible, 0);
    CHECK(t->pbox && t->pbox->n_points == t->pbox->n_grid_points + 1);
    if (!t->pbox || t->pbox->n_points != 4)
        goto out;
    CHECK(tst_read_text(file, text, sizeof text) > 0);
    /* the listed point, as the table writes it */
    char listed[300], grid_end[128], with[256];
    snprintf(grid_end, sizeof grid_end, "      - [%.17g]\n", t->pbox->points[2]);
    snprintf(listed, sizeof listed, "%s      - [%.17g]\n", grid_end, t->pbox->points[3]);
    CHECK(tst_in_pocket(t->pbox->points[3]));
    char clip[160], clip_to[160];
    snprintf(clip, sizeof clip, "worst_clip_accel: {value_g: %.17g,", t->areas[0].r.accel.value);
    snprintf(clip_to, sizeof clip_to, "worst_clip_accel: {value_g: %.17g,", 45.0);
    snprintf(with, sizeof with, "%s", grid_end);
    int ok = edit(text, sizeof text, listed, with) &&
             edit(text, sizeof text, "      feasible: false\n      converged: true\n      governing: infeasible",
                  "      feasible: true\n      converged: true\n      governing: vents_fully_open") &&
             edit(text, sizeof text, "      final_check: {safe: false, backoffs: 0}\n      violated: [clearance_margin]\n"
                                     "      placard_setting: {safe: false,",
                  "      final_check: {safe: true, backoffs: 0}\n      violated: []\n      placard_setting: {safe: true,") &&
             edit(text, sizeof text, clip, clip_to);
    if (!ok) {
        tst_fail(__FILE__, __LINE__, "the written table is not as this test expects it");
        goto out;
    }
    FILE *f = fopen(bad, "w");
    CHECK(f != NULL);
    if (!f)
        goto out;
    fputs(text, f);
    fclose(f);

    /* what the reader makes of it: a feasible area over a box with the grid's points only */
    if (!verify_file(bad, cushion, 0, 2, &vr))
        goto out;
    CHECK_INT(vr.n_points, 3);
    CHECK_INT(vr.box_ok, 1);
    CHECK_INT(vr.verdict, CU_VERIFY_PASS); /* fooled without a search of its own */
    cu_verify_result_free(&vr);

    if (!verify_file(bad, cushion, -1, 2, &vr))
        goto out;
    printf("  hostile table: verdict %s, parameter point %.5f m^2 (%d search points), clearance %.4f m\n",
           cu_verify_verdict_name(vr.areas[0].verdict), vr.areas[0].point_x[0], vr.areas[0].search_points,
           vr.areas[0].clearance.clearance_m);
    CHECK(vr.verdict != CU_VERIFY_PASS);
    CHECK(vr.areas[0].verdict != CU_VERIFY_PASS);
    CHECK_INT(vr.areas[0].point, -1);
    CHECK(tst_in_pocket(vr.areas[0].point_x[0]));
    CHECK(vr.areas[0].clearance.clearance_m < 0.7);
    cu_verify_result_free(&vr);
    /* the untouched table fails as it says (no safe setting), with or without the search */
    if (!verify_file(file, cushion, -1, 2, &vr))
        goto out;
    CHECK_INT(vr.verdict, CU_VERIFY_FAIL);
    CHECK(strstr(vr.areas[0].search_note, "not searched: the area fails already") != NULL);
    CHECK_INT(vr.search_points, 0);
    cu_verify_result_free(&vr);
out:
    cu_adapt_table_free(t);
    free(t), free(c);
}

TEST(adapt_verify_search_is_the_same_for_any_number_of_threads)
{
    /* two areas, the standard's margin (the pocket's 0.61 m keeps it): each area's search runs in
     * the area's task, its runs shared only within it; verification.json is byte for byte the same
     * on 1 and 2 threads.  adapt's own inspection gives the areas no safe setting (INCONCLUSIVE
     * inside the box, see the next test), and verify does not search an area the table gives
     * none: the areas are called safe by hand, their stated figures kept, for verify to search. */
    pocket_table pt;
    static char out[1 << 15], j1[1 << 18], j2[1 << 18];
    int made = make_pocket_table("vs-jobs", 0, -1, 2, &pt);
    cu_adapt_case *c = pt.c;
    cu_adapt_table *t = pt.t;
    const char *file = pt.file, *cushion = pt.cushion;
    if (!made || !save_marked_safe(t, file))
        goto out;
    char *bufs[2] = {j1, j2};
    int rcs[2] = {-1, -1};
    for (int k = 0; k < 2; k++) {
        char vdir[1300], json[1400];
        snprintf(vdir, sizeof vdir, "%s/vs-jobs-%d", tst_tmpdir(), k + 1);
        int rc = tst_run(out, sizeof out, "'%s' verify '%s' --cushion '%s' --grid 3 --local-evaluations 6 --jobs %d "
                                          "--quiet --out '%s' 2>&1",
                         tst_cushion_bin(), file, cushion, k + 1, vdir);
        CHECK(rc == 0 || rc == 1);
        rcs[k] = rc;
        snprintf(json, sizeof json, "%s/verification.json", vdir);
        size_t n = tst_read_text(json, bufs[k], sizeof j1);
        CHECK(n > 0);
    }
    CHECK_INT(rcs[0], rcs[1]); /* the same verdict on 1 and 2 threads */
    const char *sp = strstr(j1, "\"search_points\": ");
    CHECK(sp != NULL && atoi(sp + strlen("\"search_points\": ")) > 0); /* the search ran */
    CHECK(strcmp(j1, j2) == 0);
    /* adapt itself, whose inspection runs the same search per area: its table and adaptation.json
     * byte for byte the same on 1 and 2 threads, the inspection's search in both */
    static char y1[1 << 18], y2[1 << 18];
    char *ybufs[2] = {y1, y2};
    char cpath[1024];
    CHECK(tst_write_pocket_case("vs-jobs", 0, -1, 2, cpath, sizeof cpath) != NULL);
    for (int k = 0; k < 2; k++) {
        char adir[1300], path[1400];
        snprintf(adir, sizeof adir, "%s/vs-jobs-adapt-%d", tst_tmpdir(), k + 1);
        int rc = tst_run(out, sizeof out, "'%s' adapt '%s' --jobs %d --no-maps --no-sensitivity --quiet --out '%s' 2>&1",
                         tst_cushion_bin(), cpath, k + 1, adir);
        CHECK(rc == 0 || rc == 1);
        rcs[k] = rc;
        snprintf(path, sizeof path, "%s/adaptation.json", adir);
        CHECK(tst_read_text(path, bufs[k], sizeof j1) > 0);
        snprintf(path, sizeof path, "%s/adaptation.yaml", adir);
        CHECK(tst_read_text(path, ybufs[k], sizeof y1) > 0);
    }
    int searched = 0;
    for (const char *q = j1; (q = strstr(q, "\"inspection\": {\n")) != NULL; q++) {
        const char *n = strstr(q, "\"search_points\": ");
        searched += n && atoi(n + strlen("\"search_points\": ")) > 0;
    }
    CHECK_INT(rcs[0], rcs[1]);
    CHECK_INT(searched, 2); /* both areas' inspections searched the box */
    CHECK(strcmp(j1, j2) == 0);
    CHECK(strcmp(y1, y2) == 0);
out:
    cu_adapt_table_free(t);
    free(t), free(c);
}

TEST(adapt_verify_search_does_not_fail_tables_safe_over_the_box)
{
    /* Tables that hold over the whole box are not failed by the search:
     * (1) one demonstrator area at 9-11 m/s over a +-10 % vent coefficient (monotone: the grid's
     *     ends hold the worst case, the search confirms them): PASS, the search's points counted;
     * (2) the pocket with the standard's clearance margin (0 m), adapt's local search on: the
     *     inspector's search finds the pocket's clearance (worse than its grid), which keeps the
     *     margin -- no FAIL.  Not a PASS: at 0.06 m^2 of bulkhead the check run with every
     *     discretisation refined ends the rebound otherwise (error bar unbounded: INCONCLUSIVE).
     *     adapt's inspection runs that search too and so gives the area no safe setting; the
     *     table verified here is adapt's with the area called safe by hand (its figures kept);
     * (3) the bundled SP 16 case over its funnel slope x vent coefficient box, two of its areas,
     *     verified against the case (--case): PASS, two parameters (BOBYQA). */
    pocket_table pt;
    cu_verify_result vr;
    int made = make_pocket_table("vs-safe", 12, -1, 1, &pt);
    cu_adapt_case *c = pt.c;
    cu_adapt_table *t = pt.t;
    char *file = pt.file, *cushion = pt.cushion, cwd[900]; /* reused for the other two tables */
    CHECK(getcwd(cwd, sizeof cwd) != NULL);
    if (!made)
        goto demo;
    /* adapt's inspection: INCONCLUSIVE at a point of its search, no safe setting */
    CHECK_INT(t->areas[0].r.feasible, 0);
    CHECK(t->unc && strstr(t->unc->areas[0].inspect_denied, "of the inspector's search") != NULL);
    CHECK(t->areas[0].r.clearance.value > 0.5); /* the pocket's clearance, stated: the margin kept */
    if (save_marked_safe(t, file) && verify_file(file, cushion, -1, 2, &vr)) {
        const cu_verify_area *a = &vr.areas[0];
        printf("  pocket, standard's margin %.3g m: verdict %s; clearance grid %.4f m, the inspector's search "
               "%.4f m at %.5f m^2; %d search points, %ld of %ld simulations\n",
               vr.limits.clearance_margin_m, cu_verify_verdict_name(vr.verdict), a->search[1].start_value,
               a->search[1].value, a->search[1].x[0], a->search_points, a->search_sims, vr.sims);
        CHECK(vr.verdict != CU_VERIFY_FAIL);
        CHECK(a->v_clearance != CU_VERIFY_FAIL);
        CHECK(a->search_points > 0);
        CHECK(vr.search_sims > 0 && vr.sims > vr.search_sims);
        CHECK(a->search[1].value < a->search[1].start_value - 0.1); /* the pocket, found */
        CHECK(a->search[1].value > vr.limits.clearance_margin_m + 0.5);
        CHECK(tst_in_pocket(a->search[1].x[0]));
        cu_verify_result_free(&vr);
    }
demo:
    cu_adapt_table_free(t);
    memset(t, 0, sizeof *t);
    {
        char path[1100];
        snprintf(path, sizeof path, "%s/vs-demo.yaml", tst_tmpdir());
        snprintf(cushion, sizeof pt.cushion, "%s/tests/data/demonstrator-cushion-slope1.yaml", cwd);
        snprintf(file, sizeof pt.file, "%s/vs-demo-table.yaml", tst_tmpdir());
        FILE *f = fopen(path, "w");
        CHECK(f != NULL);
        if (!f)
            goto out;
        fprintf(f,
                "adapt:\n  name: demo\n  cushion: %s\n  standard: %s/standards/paper-demonstrator.yaml\n"
                "  impactor: {shape: plate, width: 0.25 m, length: 0.25 m}\n  position: centre\n"
                "  domain: {mass: {min: 17 kg, max: 21 kg}, velocity: {min: 9 m/s, max: 11 m/s}}\n"
                "  errors: {mass: 2.5 kg, velocity: 0.5 m/s}\n  areas: {mass: 1, velocity: 1}\n"
                "  uncertainty:\n    robust: {levels: 2}\n    parameters:\n"
                "      - {key: cushion.vents.discharge_coefficient, distribution: uniform, min: 0.54, max: 0.66, "
                "provenance: assumed, reason: 'fabric vents, +-10 %%'}\n",
                cushion, cwd);
        fclose(f);
        memset(c, 0, sizeof *c);
        if (!table_to_file(path, file, c, t))
            goto out;
        CHECK_INT(t->areas[0].r.feasible, 1);
        if (verify_file(file, cushion, -1, 2, &vr)) {
            const cu_verify_area *a = &vr.areas[0];
            printf("  demonstrator: verdict %s, %d search points, %ld of %ld simulations; clip %.5g g (grid %.5g g)\n",
                   cu_verify_verdict_name(vr.verdict), a->search_points, a->search_sims, vr.sims, a->search[0].value,
                   a->search[0].start_value);
            CHECK_INT(vr.verdict, CU_VERIFY_PASS);
            CHECK_INT(vr.local_evals, CU_VERIFY_LOCAL_EVALS_MIN);
            CHECK(a->search_points > 0 && a->search_points <= 3 * CU_VERIFY_LOCAL_EVALS_MIN);
            CHECK(vr.search_sims > 0);
            CHECK(strstr(a->reason, "at all 3 parameter points and") != NULL);
            cu_verify_result_free(&vr);
        }
    }
    cu_adapt_table_free(t);
    memset(t, 0, sizeof *t);
    memset(c, 0, sizeof *c);
    snprintf(file, sizeof pt.file, "%s/vs-sp16-table.yaml", tst_tmpdir());
    if (table_to_file_kl("cases/sp16/adapt-uncertainty.yaml", 2, 1, file, c, t)) {
        cu_adapt_table *back = calloc(1, sizeof *back);
        cu_error err;
        cu_error_clear(&err);
        cu_verify_opts vo;
        cu_verify_opts_default(&vo);
        vo.jobs = 2;
        vo.case_path = "cases/sp16/adapt-uncertainty.yaml";
        if (cu_adapt_table_read(file, back, &err) == CU_OK && cu_adapt_verify(back, NULL, NULL, &vo, &vr, &err) == CU_OK) {
            printf("  SP 16 over slope x coefficient, 2 areas: verdict %s, %d parameter points, %ld search points, %ld of "
                   "%ld simulations\n",
                   cu_verify_verdict_name(vr.verdict), vr.n_points, vr.search_points, vr.search_sims, vr.sims);
            CHECK_INT(vr.n_params, 2);
            CHECK_INT(vr.box_ok, 1);
            CHECK_INT(vr.verdict, CU_VERIFY_PASS);
            for (int i = 0; i < vr.n_areas; i++)
                CHECK(vr.areas[i].search_points > 0);
            cu_verify_result_free(&vr);
        } else {
            tst_fail(__FILE__, __LINE__, "%s: %s", file, err.message);
        }
        cu_adapt_table_free(back);
        free(back);
    }
out:
    cu_adapt_table_free(t);
    free(t), free(c);
}

/* A draft (optimiser.final_check: false) is not inspected, with or without a box: adapt must say so
 * rather than report an inspection that found nothing -- the grid-only pocket table as a draft
 * printed "the inspection's own search ...: 0 points; no safe setting by the inspection in 0
 * areas" and wrote inspection {search_points: 0, denied: null}, read as "inspected, nothing
 * found" (a review).  Now NOT INSPECTED and inspection: null, and verify still FAILs the table. */
TEST(adapt_draft_table_over_a_box_says_it_was_not_inspected)
{
    static char out[1 << 15], text[1 << 18];
    char cpath[1024], adir[1300], vdir[1300], json[1400], table[1400];
    if (!tst_write_pocket_case("vs-draft", 0, 0.7, 1, cpath, sizeof cpath))
        return;
    FILE *f = fopen(cpath, "a");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("  optimiser: {final_check: false}\n", f);
    fclose(f);
    snprintf(adir, sizeof adir, "%s/vs-draft-adapt", tst_tmpdir());
    snprintf(vdir, sizeof vdir, "%s/vs-draft-verify", tst_tmpdir());
    int rc = tst_run(out, sizeof out, "'%s' adapt '%s' --jobs 2 --no-maps --no-sensitivity --out '%s' 2>&1",
                     tst_cushion_bin(), cpath, adir);
    CHECK(rc == 0 || rc == 1);
    CHECK_INT(rc, 0); /* nothing denies the grid's setting in a draft: verify is what checks it */
    CHECK(strstr(out, "NOT INSPECTED") != NULL);
    CHECK(strstr(out, "no safe setting by the inspection") == NULL);
    snprintf(json, sizeof json, "%s/adaptation.json", adir);
    CHECK(tst_read_text(json, text, sizeof text) > 0);
    CHECK(strstr(text, "\"inspection\": null") != NULL);
    CHECK(strstr(text, "\"search_points\"") == NULL);
    /* the draft's placard is the grid's: verify's own search FAILs it in the pocket */
    snprintf(table, sizeof table, "%s/adaptation.yaml", adir);
    rc = tst_run(out, sizeof out, "'%s' verify '%s' --cushion tests/data/sp16-cushion-pocket.yaml --jobs 2 --out '%s' 2>&1",
                 tst_cushion_bin(), table, vdir);
    CHECK_INT(rc, 1);
    CHECK(strstr(out, "of the inspector's search") != NULL);
}

/* adapt's inspection does not end an area's search at a point that only beats the table's stated
 * worst case (vctx.own_table: that finding becomes the table's), or it would see less than verify
 * of the written table, whose claims are raised: two areas of the pocket case at the standard's
 * clearance margin over a bulkhead box [0.005, 0.044] m^2 -- both are denied, where a search that
 * stopped at the first beaten claim denied only the first (a review's mutation, own_table off:
 * the second area printed vents_fully_open). */
TEST(adapt_inspection_searches_past_a_beaten_claim)
{
    static char out[1 << 15], text[1 << 14];
    char cpath[1024], adir[1300];
    if (!tst_write_pocket_case("vs-claims", 0, -1.0, 2, cpath, sizeof cpath))
        return;
    CHECK(tst_read_text(cpath, text, sizeof text) > 0);
    char *m = strstr(text, "max: 0.115 m^2");
    CHECK(m != NULL);
    if (!m)
        return;
    memcpy(m, "max: 0.044 m^2", 14);
    FILE *f = fopen(cpath, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs(text, f);
    fclose(f);
    snprintf(adir, sizeof adir, "%s/vs-claims-adapt", tst_tmpdir());
    int rc = tst_run(out, sizeof out, "'%s' adapt '%s' --jobs 2 --no-maps --no-sensitivity --out '%s' 2>&1",
                     tst_cushion_bin(), cpath, adir);
    if (!strstr(out, "no safe setting by the inspection in 2 areas"))
        printf("%s\n", out);
    CHECK_INT(rc, 1);
    CHECK(strstr(out, "no safe setting by the inspection in 2 areas") != NULL);
}
