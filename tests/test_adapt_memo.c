/* test_adapt_memo.c -- the runs shared between the tasks and stages of an adaptation
 * (adapt_memo.h): a shared run hands over exactly the result the task would have computed, so
 * sharing changes the cost and nothing else. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "adapt.h"
#include "adapt_case.h"
#include "adapt_memo.h"
#include "adapt_run.h"
#include "adapt_table.h"
#include "tst.h"

TEST(adapt_memo_hands_over_what_was_put)
{
    cu_adapt_memo *m = cu_adapt_memo_alloc(sizeof(double));
    CHECK(m != NULL);
    if (!m)
        return;
    double k1[4] = {0.5, 10.0, 7.0, 0.0}, k2[4] = {0.5, 10.0, 7.0, 1.0}, v = 0.0;
    long cost = -1;
    CHECK_INT(cu_adapt_memo_get(m, k1, &v, &cost), 0); /* new: the caller computes it */
    double x = 42.0;
    cu_adapt_memo_put(m, k1, &x, 2);
    CHECK_INT(cu_adapt_memo_get(m, k1, &v, &cost), 1);
    CHECK(v == 42.0);
    CHECK_INT(cost, 2);
    CHECK_INT(cu_adapt_memo_get(m, k2, &v, &cost), 0); /* another level: another run */
    cu_adapt_memo_drop(m, k2);                          /* it failed: the next asker computes it */
    CHECK_INT(cu_adapt_memo_get(m, k2, &v, &cost), 0);
    x = 7.0;
    cu_adapt_memo_put(m, k2, &x, 1);
    /* -0.0 and 0.0 are different keys: the memo never merges inputs a run could tell apart */
    double z0[4] = {0.0, 1.0, 1.0, 0.0}, z1[4] = {-0.0, 1.0, 1.0, 0.0};
    CHECK_INT(cu_adapt_memo_get(m, z0, &v, &cost), 0);
    cu_adapt_memo_put(m, z0, &x, 1);
    CHECK_INT(cu_adapt_memo_get(m, z1, &v, &cost), 0);
    cu_adapt_memo_put(m, z1, &x, 1);
    /* many keys: the table grows and keeps every value */
    for (int i = 0; i < 5000; i++) {
        double k[4] = {i, 2.0 * i, 3.0, 0.0}, y = i;
        if (cu_adapt_memo_get(m, k, &v, &cost) == 0)
            cu_adapt_memo_put(m, k, &y, 1);
    }
    int bad = 0;
    for (int i = 0; i < 5000; i++) {
        double k[4] = {i, 2.0 * i, 3.0, 0.0};
        bad += cu_adapt_memo_get(m, k, &v, &cost) != 1 || v != i;
    }
    CHECK_INT(bad, 0);
    CHECK_INT(cu_adapt_memo_cost(m), 2 + 1 + 1 + 1 + 5000);
    cu_adapt_memo_free(m);
}

typedef struct {
    cu_adapt_memo *m;
    double v;
    int got;
} waiter;

static void *wait_for_key(void *arg)
{
    waiter *w = arg;
    double k[4] = {1.0, 2.0, 3.0, 0.0};
    long cost;
    w->got = cu_adapt_memo_get(w->m, k, &w->v, &cost);
    return NULL;
}

TEST(adapt_memo_a_task_waits_for_the_run_being_made)
{
    cu_adapt_memo *m = cu_adapt_memo_alloc(sizeof(double));
    CHECK(m != NULL);
    if (!m)
        return;
    double k[4] = {1.0, 2.0, 3.0, 0.0}, v;
    long cost;
    CHECK_INT(cu_adapt_memo_get(m, k, &v, &cost), 0); /* this thread makes the run ... */
    waiter w = {m, 0.0, -1};
    pthread_t th;
    CHECK_INT(pthread_create(&th, NULL, wait_for_key, &w), 0);
    double x = 3.5;
    cu_adapt_memo_put(m, k, &x, 1); /* ... and the other gets its result, not a second run */
    pthread_join(th, NULL);
    CHECK_INT(w.got, 1);
    CHECK(w.v == 3.5);
    CHECK_INT(cu_adapt_memo_cost(m), 1);
    cu_adapt_memo_free(m);
}

/* Two areas along the mass whose boxes share a row of the 3 x 3 sample (the errors are half an
 * area), maps whose points meet the areas' samples, and an impactor study. */
static int write_overlap_case(const char *path)
{
    char cwd[2048], cushion[2200];
    if (!getcwd(cwd, sizeof cwd))
        return -1;
    snprintf(cushion, sizeof cushion, "%s/cases/demonstrator/cushion-wide-vents.yaml", cwd);
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fprintf(f,
            "adapt:\n"
            "  name: shared runs\n"
            "  cushion: %s\n"
            "  impactor: {shape: plate, width: 0.25 m, length: 0.25 m}\n"
            "  domain: {mass: {min: 10 kg, max: 14 kg}, velocity: {min: 6 m/s, max: 8 m/s}}\n"
            "  errors: {mass: 1 kg, velocity: 0.25 m/s}\n"
            "  areas: {mass: 2, velocity: 1}\n"
            "  limits: {acceleration: 60 g, clearance_margin: 0 m}\n"
            "  optimiser: {inner_grid: 3, inner_maxeval: 6, scan_points: 7}\n"
            "  maps: {mass_points: 3, velocity_points: 2}\n"
            "  sensitivity: {grid: {mass_points: 2, velocity_points: 2}, impactor: {shape: sphere, radius: 0.1 m}}\n",
            cushion);
    return fclose(f);
}

static int same_bits(const double *a, const double *b, size_t n) { return !memcmp(a, b, n * sizeof *a); }

static int same_worst(const cu_adapt_worst *a, const cu_adapt_worst *b)
{
    double x[4] = {a->value, a->error, a->mass_kg, a->velocity_m_s}, y[4] = {b->value, b->error, b->mass_kg, b->velocity_m_s};
    return same_bits(x, y, 4) && a->end == b->end;
}

TEST(adapt_shared_runs_change_nothing_but_the_cost)
{
    char cas[1300];
    snprintf(cas, sizeof cas, "%s/case-shared.yaml", tst_tmpdir());
    CHECK_INT(write_overlap_case(cas), 0);
    cu_adapt_case *c = malloc(sizeof *c);
    cu_adapt_table *t[2] = {calloc(1, sizeof(cu_adapt_table)), calloc(1, sizeof(cu_adapt_table))};
    cu_adapt_maps M[2];
    cu_adapt_sens S[2];
    cu_adapt_cost tc[2];
    memset(M, 0, sizeof M);
    memset(S, 0, sizeof S);
    cu_error err;
    CHECK(c && t[0] && t[1]);
    if (!c || !t[0] || !t[1] || cu_adapt_case_load(cas, c, &err)) {
        CHECK(0);
        goto out;
    }
    /* 0: each stage on its own, one thread (as before the memo); 1: one memo for every stage, two
     * threads */
    cu_adapt_memo *memo = cu_adapt_case_memo_alloc();
    CHECK(memo != NULL);
    for (int k = 0; k < 2; k++) {
        CHECK_INT(cu_adapt_table_init(t[k], c, 0, 0, &err), CU_OK);
        CHECK_INT(cu_adapt_compute_table_shared(c, t[k], k + 1, NULL, NULL, k ? memo : NULL, &tc[k], &err), CU_OK);
        CHECK_INT(cu_adapt_compute_maps_shared(c, t[k], k + 1, NULL, NULL, k ? memo : NULL, &M[k], &err), CU_OK);
        CHECK_INT(cu_adapt_compute_sensitivity_shared(c, t[k], 0, k + 1, NULL, NULL, k ? memo : NULL, &S[k], &err),
                  CU_OK);
    }
    int na = t[0]->n_mass_areas * t[0]->n_vel_areas;
    for (int i = 0; i < na; i++) {
        const cu_adapt_robust_result *a = &t[0]->areas[i].r, *b = &t[1]->areas[i].r;
        CHECK(a->area_m2 == b->area_m2 && a->feasible == b->feasible && a->governing == b->governing);
        CHECK(a->printed.ok == b->printed.ok && a->printed.percent == b->printed.percent);
        CHECK(same_worst(&a->force, &b->force) && same_worst(&a->accel, &b->accel));
        CHECK(same_worst(&a->clearance, &b->clearance));
        CHECK(same_bits(&a->grid_force_N[0][0], &b->grid_force_N[0][0], CU_ADAPT_GRID_MAX * CU_ADAPT_GRID_MAX));
        CHECK(same_bits(&a->grid_clearance_m[0][0], &b->grid_clearance_m[0][0], CU_ADAPT_GRID_MAX * CU_ADAPT_GRID_MAX));
        CHECK_INT(a->sims, b->sims); /* the runs the result rests on, shared or not */
        CHECK_INT(a->rounds, b->rounds);
        CHECK_INT(a->samples, b->samples);
    }
    CHECK(t[0]->passive.opt.area_m2 == t[1]->passive.opt.area_m2);
    CHECK_INT(t[0]->sims_total, t[1]->sims_total);
    /* the boxes share sample points: fewer runs made than the results rest on */
    CHECK(tc[1].sims_run > 0 && tc[1].sims_run < t[1]->sims_total);
    size_t N = (size_t)M[0].nm * (size_t)M[0].nv;
    CHECK(N > 0 && M[1].nm == M[0].nm && M[1].nv == M[0].nv);
    if (N > 0 && M[1].nm == M[0].nm && M[1].nv == M[0].nv) {
        CHECK(same_bits(M[0].optimal_area_m2, M[1].optimal_area_m2, N));
        CHECK(same_bits(M[0].optimal_force_N, M[1].optimal_force_N, N));
        CHECK(same_bits(M[0].passive_force_N, M[1].passive_force_N, N));
        CHECK(same_bits(M[0].robust_force_N, M[1].robust_force_N, N));
        CHECK(same_bits(M[0].closed_force_N, M[1].closed_force_N, N));
        CHECK(!memcmp(M[0].optimal_gov, M[1].optimal_gov, N * sizeof(int)));
        CHECK_INT(M[0].sims, M[1].sims);
        CHECK(M[1].cost.sims_run < M[1].sims); /* the maps met points the table had run */
    }
    size_t NS = (size_t)S[0].nm * (size_t)S[0].nv;
    CHECK(NS > 0);
    for (size_t k = 0; k < NS && S[1].pt; k++) {
        const cu_adapt_sens_point *a = &S[0].pt[k], *b = &S[1].pt[k];
        double x[6] = {a->area_base_m2, a->area_alt_m2, a->force_base_N, a->force_alt_N, a->wrong_on_base.clip_force_N,
                       a->wrong_on_alt.clearance_m};
        double y[6] = {b->area_base_m2, b->area_alt_m2, b->force_base_N, b->force_alt_N, b->wrong_on_base.clip_force_N,
                       b->wrong_on_alt.clearance_m};
        CHECK(same_bits(x, y, 6));
    }
    cu_adapt_memo_free(memo);
out:
    for (int k = 0; k < 2; k++) {
        cu_adapt_maps_free(&M[k]);
        cu_adapt_sens_free(&S[k]);
        if (t[k])
            cu_adapt_table_free(t[k]);
        free(t[k]);
    }
    free(c);
}
