/* adapt_run.c -- the table, maps and sensitivity studies of an adaptation case, in parallel. */
#include "adapt_run.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "adapt_memo.h"
#include "adapt_uncert.h"
#include "adapt_verify.h"
#include "pool.h"
#include "json.h"
#include "solver.h"

/* ---- tasks on the threads of pool.h ------------------------------------------------------ */

typedef struct {
    pthread_mutex_t mu;
    int n, done;
    cu_adapt_task_fn fn;
    void *ctx;
    const char *stage;
    cu_adapt_progress_fn progress;
    void *pctx;
    int err_index;
    cu_status st;
    cu_error err;
} tasks;

/* One task; its error stops the pool (pool.h), and of the tasks that failed the lowest index's
 * error is the one reported, whatever the number of threads. */
static int task_run(void *ctx, void *ws, size_t k)
{
    (void)ws;
    tasks *p = ctx;
    int i = (int)k;
    cu_error e;
    cu_error_clear(&e);
    cu_status st = p->fn(p->ctx, i, &e);
    pthread_mutex_lock(&p->mu);
    if (st && (p->err_index < 0 || i < p->err_index)) {
        p->err_index = i;
        p->st = st;
        p->err = e;
    }
    p->done++;
    if (p->progress)
        p->progress(p->pctx, p->stage, p->done, p->n);
    pthread_mutex_unlock(&p->mu);
    return st != CU_OK;
}

/* ---- what a stage costs (make bench; never in a file) -------------------------------------- */

static double clock_s(clockid_t id)
{
    struct timespec ts;
    if (clock_gettime(id, &ts))
        return 0.0;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A stage's clocks: the process's CPU, and the calling thread's CPU outside the pools plus each
 * pool's busiest thread -- the stage's length on an idle machine with that many cores, whatever
 * the load of this one (docs/design.md, "Threads"). */
typedef struct {
    double proc0, caller0, caller_in_pools, busiest;
    /* a thread waiting for a run another one makes burns no CPU but lengthens the stage: the
     * memo's waits are added to the critical path (a bound: they are summed over the threads) */
    cu_adapt_memo *memo;
    double wait0;
} stage_clock;

static void clock_begin(stage_clock *k, cu_adapt_memo *memo)
{
    memset(k, 0, sizeof *k);
    k->memo = memo;
    k->wait0 = memo ? cu_adapt_memo_wait_s(memo) : 0.0;
    k->proc0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
    k->caller0 = clock_s(CLOCK_THREAD_CPUTIME_ID);
}

static void clock_pool(stage_clock *k, const cu_pool_stats *ps)
{
    k->caller_in_pools += ps->cpu_caller_s;
    k->busiest += ps->cpu_max_s;
}

static void clock_end(const stage_clock *k, long sims_run, cu_adapt_cost *cost)
{
    if (!cost)
        return;
    cost->sims_run = sims_run;
    cost->cpu_s = clock_s(CLOCK_PROCESS_CPUTIME_ID) - k->proc0;
    cost->critical_s = clock_s(CLOCK_THREAD_CPUTIME_ID) - k->caller0 - k->caller_in_pools + k->busiest;
    if (k->memo)
        cost->critical_s += cu_adapt_memo_wait_s(k->memo) - k->wait0;
}

/* cu_adapt_parallel, its threads' CPU added to *k (may be NULL) */
static cu_status parallel_clocked(int n, int jobs, cu_adapt_task_fn fn, void *ctx, const char *stage,
                                  cu_adapt_progress_fn progress, void *progress_ctx, stage_clock *k, cu_error *err)
{
    tasks p;
    memset(&p, 0, sizeof p);
    p.n = n;
    p.fn = fn;
    p.ctx = ctx;
    p.stage = stage;
    p.progress = progress;
    p.pctx = progress_ctx;
    p.err_index = -1;
    if (pthread_mutex_init(&p.mu, NULL))
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "cannot create a mutex");
    static const cu_pool_fns fns = {NULL, task_run, NULL};
    cu_error pe;
    cu_error_clear(&pe);
    cu_pool_stats ps;
    cu_status st = cu_pool_run_stats(n > 0 ? (size_t)n : 0, jobs, &fns, &p, &ps, &pe);
    if (k)
        clock_pool(k, &ps);
    pthread_mutex_destroy(&p.mu);
    if (p.st) { /* a task's own error, not the pool's "a task stopped the run" */
        if (err)
            *err = p.err;
        return p.st;
    }
    if (st && err)
        *err = pe;
    return st;
}

cu_status cu_adapt_parallel(int n, int jobs, cu_adapt_task_fn fn, void *ctx, const char *stage,
                            cu_adapt_progress_fn progress, void *progress_ctx, cu_error *err)
{
    return parallel_clocked(n, jobs, fn, ctx, stage, progress, progress_ctx, NULL, err);
}

/* ---- the table --------------------------------------------------------------------------- */

typedef struct {
    const cu_adapt_case *c;
    cu_adapt_table *t;
    cu_adapt_memo *memo; /* the runs of all areas and the passive reference; NULL: none shared */
} table_ctx;

static cu_status table_task(void *data, int i, cu_error *err)
{
    table_ctx *x = data;
    int na = x->t->n_mass_areas * x->t->n_vel_areas;
    cu_adapt_ws *w = cu_adapt_ws_alloc(&x->c->base, &x->c->limits, &x->c->opts);
    if (!w)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (workspace)");
    /* every task of the table has the case's scene, limits and options: one memo for all */
    cu_adapt_ws_share(w, x->memo);
    cu_status st;
    if (i < na) {
        cu_adapt_area *a = &x->t->areas[i];
        /* The lookup rule hands this area's setting to every estimate of the domain in its box,
         * whose true value lies up to one more estimation error away: the acceleration limit
         * must hold over (box within the domain) enlarged by the errors (docs/adaptation.md).
         * The clearance needs only the box: a smaller vent than an area's own is safe for it
         * (the safe interval). */
        const cu_adapt_table *t = x->t;
        double m0 = fmax(a->box.m_lo, t->mass_min_kg), m1 = fmin(a->box.m_hi, t->mass_max_kg);
        double v0 = fmax(a->box.v_lo, t->vel_min_m_s), v1 = fmin(a->box.v_hi, t->vel_max_m_s);
        cu_adapt_box ab = {fmax(m0 - t->delta_kg, 1e-3 * m0), m1 + t->delta_kg, fmax(v0 - t->epsilon_m_s, 1e-3 * v0),
                           v1 + t->epsilon_m_s};
        if (x->t->unc) /* hook: the worst case over the parameter box too (adapt_uncert.c) */
            st = cu_adapt_unc_area_solve(x->c, &a->box, &ab, &a->r, &x->t->unc->areas[i], err);
        else
            st = cu_adapt_robust(w, &a->box, &ab, &a->r, err);
    } else {
        cu_adapt_passive *p = &x->t->passive;
        p->mass_kg = x->t->mass_max_kg;
        p->velocity_m_s = x->t->vel_max_m_s;
        st = cu_adapt_optimal(w, p->mass_kg, p->velocity_m_s, &p->opt, err);
    }
    cu_adapt_ws_free(w);
    return st;
}

/* What the inspection found for area i of a table over a parameter box (cu_adapt_unc_area): its
 * search, the reason it denied the setting (NULL: none), and where in the box each worst case it
 * made the table's (raised: clip acceleration, clearance, stability) lies.  The inspector numbers
 * every point it checked (the grid set, then all areas' listed points); an area's own numbering
 * shares only the grid set, so a point beyond it is named by its values alone (point -1). */
static void unc_inspected(cu_adapt_unc *x, int i, const cu_verify_area *v, const int raised[3], const char *denied)
{
    cu_adapt_unc_area *a = &x->areas[i];
    a->inspect_search_points = v->search_points;
    a->inspect_search_sims = v->search_sims;
    snprintf(a->inspect_denied, sizeof a->inspect_denied, "%s", denied ? denied : "");
    cu_adapt_unc_worst *w[3] = {&a->accel, &a->clearance, &a->stability};
    double value[3] = {v->accel.accel_g, v->clearance.clearance_m, v->stability.stability};
    int ng = cu_adapt_unc_n_points(&x->u);
    for (int q = 0; q < 3; q++) {
        if (!raised[q])
            continue;
        w[q]->value = value[q];
        w[q]->point = v->worst_point[q] >= 0 && v->worst_point[q] < ng ? v->worst_point[q] : -1;
        memcpy(w[q]->x, v->worst_x[q], (size_t)x->u.n * sizeof *w[q]->x);
    }
}

/* The inspector's sampler on the table before it is written.  Two samplers of one box can
 * disagree; the worse finding wins: a worst case it finds beyond the table's becomes the table's
 * (with its error bar), and an area whose setting it cannot confirm -- a criterion FAIL or
 * INCONCLUSIVE, the overlap rule, runs that did not finish -- has no safe setting.  With a
 * parameter box the inspection is verify's whole box part (cu_adapt_verify_areas): every point
 * the table lists and the inspector's own search between them, at verify's default budget
 * whatever the table's local_evaluations -- a grid-only table would otherwise print a setting
 * safe that fails in a pocket between the grid points.  So `cushion verify` with its default
 * options repeats exactly what was found here. */
static cu_status inspect_table(const cu_cushion *cushion, cu_adapt_table *t, int jobs, long *sims_run, stage_clock *k,
                               cu_error *err)
{
    if (!t->opts.final_check)
        return CU_OK; /* a loop-tolerance table (tests, drafts) claims nothing at the scene's settings */
    cu_verify_opts vo;
    cu_verify_opts_default(&vo);
    vo.jobs = jobs;
    cu_verify_result vr;
    double p0 = clock_s(CLOCK_PROCESS_CPUTIME_ID), c0 = clock_s(CLOCK_THREAD_CPUTIME_ID);
    cu_status st = cu_adapt_verify_areas(t, cushion, &vo, &vr, err);
    /* the inspector's pool is its own (adapt_verify.c): its busiest thread from the process's
     * CPU and the caller's share -- exact for 2 threads, the mean of the others beyond */
    double pc = clock_s(CLOCK_PROCESS_CPUTIME_ID) - p0, cc = clock_s(CLOCK_THREAD_CPUTIME_ID) - c0;
    cu_pool_stats ps = {jobs, pc, jobs > 1 ? fmax(cc, (pc - cc) / (jobs - 1)) : pc, cc};
    clock_pool(k, &ps);
    if (st) {
        cu_verify_result_free(&vr);
        return st;
    }
    if (*sims_run >= 0)
        *sims_run = vr.sims_run >= 0 ? *sims_run + vr.sims_run : -1;
    int na = t->n_mass_areas * t->n_vel_areas;
    for (int i = 0; i < na; i++) {
        cu_adapt_robust_result *r = &t->areas[i].r;
        const cu_verify_area *v = &vr.areas[i];
        t->sims_total += v->sims;
        r->sims += v->sims;
        if (!r->feasible || !r->printed.ok)
            continue;
        int raised[3] = {0, 0, 0}; /* clip acceleration, clearance, stability: the inspector's now */
        if ((raised[0] = v->accel.ok && isfinite(v->accel.accel_g) && !(v->accel.accel_g <= r->accel.value)))
            cu_verify_worst_from_point(&r->accel, &v->accel, v->accel.accel_g, v->accel.err_accel_g);
        if ((raised[1] = v->clearance.ok && !(v->clearance.clearance_m >= r->clearance.value)))
            cu_verify_worst_from_point(&r->clearance, &v->clearance, v->clearance.clearance_m,
                                       v->clearance.err_clearance_m);
        if ((raised[2] = v->stability.ok && isfinite(v->stability.stability) &&
                         !(v->stability.stability >= r->stability.value)))
            cu_verify_worst_from_point(&r->stability, &v->stability, v->stability.stability,
                                       v->stability.err_stability);
        int bits = 0;
        if (v->v_accel != CU_VERIFY_PASS)
            bits |= CU_VIOL_ACCEL;
        if (v->v_clearance != CU_VERIFY_PASS)
            bits |= v->clearance.ground_contact || !v->clearance.ok ? CU_VIOL_GROUND : CU_VIOL_CLEARANCE;
        if (v->v_stability != CU_VERIFY_PASS)
            bits |= CU_VIOL_TIP;
        if (v->v_overlap != CU_VERIFY_PASS)
            bits |= CU_VIOL_OVERLAP;
        if (v->failed_runs && !bits)
            bits |= CU_VIOL_GROUND; /* a run that did not finish shows nothing holds */
        if (bits) {
            r->feasible = 0;
            r->final_safe = 0;
            r->printed.ok = 0;
            r->governing = CU_GOV_INFEASIBLE;
            r->violated = bits;
        }
        if (t->unc) /* hook: where in the box the raised worst cases lie, why a setting was denied */
            unc_inspected(t->unc, i, v, raised, bits ? v->reason : NULL);
    }
    cu_verify_result_free(&vr);
    return CU_OK;
}

cu_adapt_memo *cu_adapt_case_memo_alloc(void) { return cu_adapt_memo_alloc(sizeof(cu_adapt_eval)); }

/* The runs made through memo since made0 (-1 without a memo). */
static long runs_since(cu_adapt_memo *memo, long made0) { return memo ? cu_adapt_memo_cost(memo) - made0 : -1; }

cu_status cu_adapt_compute_table_shared(const cu_adapt_case *c, cu_adapt_table *t, int jobs,
                                        cu_adapt_progress_fn progress, void *progress_ctx, cu_adapt_memo *shared,
                                        cu_adapt_cost *cost, cu_error *err)
{
    int na = t->n_mass_areas * t->n_vel_areas;
    cu_status st;
    if (c->uncert.n > 0 && (st = cu_adapt_unc_table_init(c, t, err))) /* hook: adapt_uncert.c */
        return st;
    /* Without a memo (out of memory) every area runs all its points itself: the same table. */
    table_ctx x = {c, t, shared ? shared : cu_adapt_case_memo_alloc()};
    stage_clock clk;
    clock_begin(&clk, x.memo);
    long made0 = x.memo ? cu_adapt_memo_cost(x.memo) : 0;
    /* the passive reference first in the list of tasks' indices is last: areas keep 0..na-1 */
    st = parallel_clocked(na + 1, jobs, table_task, &x, "settings table", progress, progress_ctx, &clk, err);
    long run = runs_since(x.memo, made0);
    if (x.memo != shared) {
        clk.busiest += cu_adapt_memo_wait_s(x.memo); /* its own memo: its waits, before it goes */
        clk.memo = NULL;
        cu_adapt_memo_free(x.memo);
    }
    if (st)
        return st;
    /* the runs behind the areas' results: a run shared by overlapping areas counts in each */
    t->sims_total = t->passive.opt.sims;
    for (int i = 0; i < na; i++)
        t->sims_total += t->areas[i].r.sims;
    if ((st = cu_adapt_unc_table_finish(t, err))) /* hook: the table keeps the points inspected below */
        return st;
    /* with parameter uncertainty the inspection covers the table's box (t->pbox, its points set
     * just above) from the nominal cushion */
    st = inspect_table(&c->base.cushion, t, jobs, &run, &clk, err);
    /* with parameter uncertainty the points' own workspaces (adapt_uncert.c) are not counted */
    clock_end(&clk, c->uncert.n > 0 ? -1 : run, cost);
    return st;
}

cu_status cu_adapt_compute_table(const cu_adapt_case *c, cu_adapt_table *t, int jobs, cu_adapt_progress_fn progress,
                                 void *progress_ctx, cu_error *err)
{
    return cu_adapt_compute_table_shared(c, t, jobs, progress, progress_ctx, NULL, NULL, err);
}

/* ---- maps -------------------------------------------------------------------------------- */

typedef struct {
    const cu_adapt_case *c;
    const cu_adapt_table *t;
    cu_adapt_maps *m;
    cu_adapt_opts opts;
    long *sims;
    cu_adapt_memo *memo; /* the runs of the case's scene shared with the other stages; NULL: none */
} maps_ctx;

static cu_status maps_task(void *data, int k, cu_error *err)
{
    maps_ctx *x = data;
    cu_adapt_maps *M = x->m;
    int i = k % M->nm, j = k / M->nm;
    double m = M->mass_kg[i], v = M->vel_m_s[j];
    cu_adapt_ws *w = cu_adapt_ws_alloc(&x->c->base, &x->c->limits, &x->opts);
    if (!w)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (workspace)");
    /* the scene, limits and loop settings of the table's areas (final_check does not enter a run) */
    cu_adapt_ws_share(w, x->memo);
    cu_status st;
    cu_adapt_eval e;
    if ((st = cu_adapt_evaluate(w, x->t->passive.opt.area_m2, m, v, CU_ADAPT_INNER, &e, err)))
        goto out;
    M->passive_force_N[k] = e.clip_force_N;
    M->passive_accel_g[k] = e.clip_accel_g;
    M->passive_clearance_m[k] = e.clearance_m;
    M->passive_ok[k] = e.status == CU_OK && e.clear_ok && e.tip_ok && e.accel_ok;
    cu_adapt_optimum o;
    if ((st = cu_adapt_optimal(w, m, v, &o, err)))
        goto out;
    M->optimal_area_m2[k] = o.area_m2;
    M->optimal_opening[k] = o.opening;
    M->optimal_force_N[k] = o.at.clip_force_N;
    M->optimal_accel_g[k] = o.at.clip_accel_g;
    M->optimal_feasible[k] = o.feasible;
    M->optimal_gov[k] = (int)o.governing;
    cu_adapt_lookup_result lr;
    cu_adapt_table_lookup(x->t, m, v, &lr); /* the grid lies in the domain */
    M->robust_area[k] = lr.chosen;
    M->robust_area_m2[k] = lr.area_m2;
    M->robust_opening[k] = lr.opening;
    if ((st = cu_adapt_evaluate(w, lr.area_m2, m, v, CU_ADAPT_INNER, &e, err)))
        goto out;
    M->robust_force_N[k] = e.clip_force_N;
    M->robust_accel_g[k] = e.clip_accel_g;
    M->robust_clearance_m[k] = e.clearance_m;
    M->robust_ok[k] = e.status == CU_OK && e.clear_ok && e.tip_ok && e.accel_ok;
    if ((st = cu_adapt_evaluate(w, x->t->vent_area_min_m2, m, v, CU_ADAPT_INNER, &e, err)))
        goto out;
    M->closed_force_N[k] = e.clip_force_N;
    M->closed_accel_g[k] = e.clip_accel_g;
    M->optimal_reduction_closed[k] = e.clip_force_N > 0 ? 1.0 - M->optimal_force_N[k] / e.clip_force_N : NAN;
    double fp = M->passive_force_N[k];
    M->optimal_reduction[k] = fp > 0 ? 1.0 - M->optimal_force_N[k] / fp : NAN;
    M->robust_reduction[k] = fp > 0 ? 1.0 - M->robust_force_N[k] / fp : NAN;
    x->sims[k] = cu_adapt_ws_sims(w);
out:
    cu_adapt_ws_free(w);
    return st;
}

void cu_adapt_maps_free(cu_adapt_maps *m)
{
    double **d[] = {&m->mass_kg, &m->vel_m_s, &m->passive_force_N, &m->passive_accel_g, &m->passive_clearance_m,
                    &m->optimal_area_m2, &m->optimal_opening, &m->optimal_force_N, &m->optimal_accel_g,
                    &m->robust_area_m2, &m->robust_opening, &m->robust_force_N, &m->robust_accel_g,
                    &m->robust_clearance_m, &m->optimal_reduction, &m->robust_reduction, &m->closed_force_N,
                    &m->closed_accel_g, &m->optimal_reduction_closed};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++) {
        free(*d[i]);
        *d[i] = NULL;
    }
    int **n[] = {&m->passive_ok, &m->optimal_feasible, &m->optimal_gov, &m->robust_ok, &m->robust_area};
    for (size_t i = 0; i < sizeof n / sizeof n[0]; i++) {
        free(*n[i]);
        *n[i] = NULL;
    }
}

cu_status cu_adapt_compute_maps(const cu_adapt_case *c, const cu_adapt_table *t, int jobs,
                                cu_adapt_progress_fn progress, void *progress_ctx, cu_adapt_maps *M, cu_error *err)
{
    return cu_adapt_compute_maps_shared(c, t, jobs, progress, progress_ctx, NULL, M, err);
}

cu_status cu_adapt_compute_maps_shared(const cu_adapt_case *c, const cu_adapt_table *t, int jobs,
                                       cu_adapt_progress_fn progress, void *progress_ctx, cu_adapt_memo *shared,
                                       cu_adapt_maps *M, cu_error *err)
{
    memset(M, 0, sizeof *M);
    M->nm = c->map_nm;
    M->nv = c->map_nv;
    size_t N = (size_t)M->nm * (size_t)M->nv;
    if (N == 0)
        return CU_OK;
    int ok = 1;
    double **d[] = {&M->passive_force_N, &M->passive_accel_g, &M->passive_clearance_m, &M->optimal_area_m2,
                    &M->optimal_opening, &M->optimal_force_N, &M->optimal_accel_g, &M->robust_area_m2,
                    &M->robust_opening, &M->robust_force_N, &M->robust_accel_g, &M->robust_clearance_m,
                    &M->optimal_reduction, &M->robust_reduction, &M->closed_force_N, &M->closed_accel_g,
                    &M->optimal_reduction_closed};
    for (size_t i = 0; i < sizeof d / sizeof d[0]; i++)
        ok = ok && (*d[i] = calloc(N, sizeof(double)));
    int **n[] = {&M->passive_ok, &M->optimal_feasible, &M->optimal_gov, &M->robust_ok, &M->robust_area};
    for (size_t i = 0; i < sizeof n / sizeof n[0]; i++)
        ok = ok && (*n[i] = calloc(N, sizeof(int)));
    M->mass_kg = malloc((size_t)M->nm * sizeof(double));
    M->vel_m_s = malloc((size_t)M->nv * sizeof(double));
    long *sims = calloc(N, sizeof *sims);
    if (!ok || !M->mass_kg || !M->vel_m_s || !sims) {
        free(sims);
        cu_adapt_maps_free(M);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (maps)");
    }
    for (int i = 0; i < M->nm; i++)
        M->mass_kg[i] = cu_adapt_grid_value(t->mass_min_kg, t->mass_max_kg, i, M->nm);
    for (int j = 0; j < M->nv; j++)
        M->vel_m_s[j] = cu_adapt_grid_value(t->vel_min_m_s, t->vel_max_m_s, j, M->nv);
    maps_ctx x = {c, t, M, c->opts, sims, shared};
    x.opts.final_check = 0; /* maps are figures at the loops' tolerance (docs/adaptation.md) */
    x.opts.refine_res = CU_ADAPT_FIGURE_RES;
    stage_clock clk;
    clock_begin(&clk, shared);
    long made0 = shared ? cu_adapt_memo_cost(shared) : 0;
    cu_status st = parallel_clocked((int)N, jobs, maps_task, &x, "maps", progress, progress_ctx, &clk, err);
    for (size_t k = 0; k < N; k++)
        M->sims += sims[k];
    clock_end(&clk, shared ? runs_since(shared, made0) : M->sims, &M->cost);
    free(sims);
    if (st)
        cu_adapt_maps_free(M);
    return st;
}

/* ---- sensitivity ------------------------------------------------------------------------- */

typedef struct {
    const cu_adapt_case *c;
    const cu_adapt_table *t;
    cu_adapt_sens *s;
    cu_scene alt;
    cu_adapt_opts opts;
    long *sims, *alt_sims; /* per point: both realities' runs, the alternative's */
    cu_adapt_memo *memo;   /* the runs of the case's scene (the base reality only); NULL: none */
} sens_ctx;

static cu_status sens_task(void *data, int k, cu_error *err)
{
    sens_ctx *x = data;
    cu_adapt_sens *S = x->s;
    cu_adapt_sens_point *p = &S->pt[k];
    double m = S->mass_kg[k % S->nm], v = S->vel_m_s[k / S->nm];
    cu_adapt_ws *wb = cu_adapt_ws_alloc(&x->c->base, &x->c->limits, &x->opts);
    cu_adapt_ws *wa = cu_adapt_ws_alloc(&x->alt, &x->c->limits, &x->opts);
    cu_status st = CU_OK;
    if (!wb || !wa) {
        st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (workspace)");
        goto out;
    }
    cu_adapt_ws_share(wb, x->memo); /* never wa: another scene, the same keys would mean other runs */
    cu_adapt_optimum ob, oa;
    cu_adapt_eval e;
    if ((st = cu_adapt_optimal(wb, m, v, &ob, err)) || (st = cu_adapt_optimal(wa, m, v, &oa, err)))
        goto out;
    p->area_base_m2 = ob.area_m2;
    p->area_alt_m2 = oa.area_m2;
    p->feasible_base = ob.feasible;
    p->feasible_alt = oa.feasible;
    p->force_base_N = ob.at.clip_force_N;
    p->force_alt_N = oa.at.clip_force_N;
    double Ap = x->t->passive.opt.area_m2;
    if ((st = cu_adapt_evaluate(wb, Ap, m, v, CU_ADAPT_INNER, &e, err)))
        goto out;
    p->passive_base_N = e.clip_force_N;
    if ((st = cu_adapt_evaluate(wa, Ap, m, v, CU_ADAPT_INNER, &e, err)))
        goto out;
    p->passive_alt_N = e.clip_force_N;
    if ((st = cu_adapt_evaluate(wb, oa.area_m2, m, v, CU_ADAPT_INNER, &p->wrong_on_base, err)) ||
        (st = cu_adapt_evaluate(wa, ob.area_m2, m, v, CU_ADAPT_INNER, &p->wrong_on_alt, err)))
        goto out;
    x->sims[k] = cu_adapt_ws_sims(wb) + cu_adapt_ws_sims(wa);
    x->alt_sims[k] = cu_adapt_ws_sims(wa);
out:
    cu_adapt_ws_free(wb);
    cu_adapt_ws_free(wa);
    return st;
}

void cu_adapt_sens_free(cu_adapt_sens *s)
{
    free(s->mass_kg);
    free(s->vel_m_s);
    free(s->pt);
    s->mass_kg = s->vel_m_s = NULL;
    s->pt = NULL;
}

cu_status cu_adapt_compute_sensitivity(const cu_adapt_case *c, const cu_adapt_table *t, int alt_position, int jobs,
                                       cu_adapt_progress_fn progress, void *progress_ctx, cu_adapt_sens *S,
                                       cu_error *err)
{
    return cu_adapt_compute_sensitivity_shared(c, t, alt_position, jobs, progress, progress_ctx, NULL, S, err);
}

cu_status cu_adapt_compute_sensitivity_shared(const cu_adapt_case *c, const cu_adapt_table *t, int alt_position,
                                              int jobs, cu_adapt_progress_fn progress, void *progress_ctx,
                                              cu_adapt_memo *shared, cu_adapt_sens *S, cu_error *err)
{
    memset(S, 0, sizeof *S);
    sens_ctx x;
    memset(&x, 0, sizeof x);
    x.c = c;
    x.t = t;
    x.s = S;
    x.alt = c->base;
    x.opts = c->opts;
    x.opts.final_check = 0; /* figures, as the maps */
    x.opts.refine_res = CU_ADAPT_FIGURE_RES;
    x.memo = shared;
    char d[96];
    if (alt_position) {
        snprintf(S->what, sizeof S->what, "position");
        snprintf(S->base_label, sizeof S->base_label, "%s", c->position_text);
        snprintf(S->alt_label, sizeof S->alt_label, "%s", c->alt_position_text);
        x.alt.pos_x_m = c->alt_pos_x_m;
        x.alt.pos_y_m = c->alt_pos_y_m;
    } else {
        snprintf(S->what, sizeof S->what, "impactor");
        cu_adapt_describe_impactor(&c->base.impactor, d, sizeof d);
        snprintf(S->base_label, sizeof S->base_label, "%s", d);
        cu_adapt_describe_impactor(&c->alt_impactor, d, sizeof d);
        snprintf(S->alt_label, sizeof S->alt_label, "%s", d);
        double mass = x.alt.impactor.mass_kg;
        x.alt.impactor = c->alt_impactor;
        x.alt.impactor.mass_kg = mass;
    }
    S->nm = c->sens_nm;
    S->nv = c->sens_nv;
    size_t N = (size_t)S->nm * (size_t)S->nv;
    S->mass_kg = malloc((size_t)S->nm * sizeof(double));
    S->vel_m_s = malloc((size_t)S->nv * sizeof(double));
    S->pt = calloc(N, sizeof *S->pt);
    x.sims = calloc(N, sizeof *x.sims);
    x.alt_sims = calloc(N, sizeof *x.alt_sims);
    if (!S->mass_kg || !S->vel_m_s || !S->pt || !x.sims || !x.alt_sims) {
        free(x.sims);
        free(x.alt_sims);
        cu_adapt_sens_free(S);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (sensitivity)");
    }
    for (int i = 0; i < S->nm; i++)
        S->mass_kg[i] = cu_adapt_grid_value(t->mass_min_kg, t->mass_max_kg, i, S->nm);
    for (int j = 0; j < S->nv; j++)
        S->vel_m_s[j] = cu_adapt_grid_value(t->vel_min_m_s, t->vel_max_m_s, j, S->nv);
    stage_clock clk;
    clock_begin(&clk, shared);
    long made0 = shared ? cu_adapt_memo_cost(shared) : 0;
    cu_status st = parallel_clocked((int)N, jobs, sens_task, &x,
                                    alt_position ? "sensitivity: position" : "sensitivity: impactor", progress,
                                    progress_ctx, &clk, err);
    for (size_t k = 0; k < N; k++)
        S->sims += x.sims[k];
    /* with a memo: the base reality's runs made through it, and every run of the other reality */
    long alt_runs = 0;
    for (size_t k = 0; shared && k < N; k++)
        alt_runs += x.alt_sims[k];
    clock_end(&clk, shared ? runs_since(shared, made0) + alt_runs : S->sims, &S->cost);
    free(x.sims);
    free(x.alt_sims);
    if (st)
        cu_adapt_sens_free(S);
    return st;
}

/* ---- summaries of a study ---------------------------------------------------------------- */

static double rel_diff(double a, double b) { return b > 0 ? (a - b) / b : NAN; }

/* "worse than passive" counts from this relative excess of the clip force (below: the loops'
 * tolerance, not a finding) */
#define WORSE_THAN_PASSIVE 1e-3

/* Outcome of a setting made for the wrong assumption. */
typedef struct {
    int margin_lost, ground, tipped, failed;
    double vs_optimal, vs_passive; /* relative change of the clip force */
} wrong_outcome;

static wrong_outcome outcome(const cu_adapt_eval *e, double f_opt, double f_passive, const cu_adapt_limits *lim)
{
    wrong_outcome o;
    memset(&o, 0, sizeof o);
    o.failed = e->status != CU_OK;
    o.ground = e->ground_contact;
    o.margin_lost = !o.failed && !e->clear_ok;
    o.tipped = !o.failed && !e->tip_ok && isfinite(e->stability_margin) && e->stability_margin < lim->stability_margin;
    o.vs_optimal = rel_diff(e->clip_force_N, f_opt);
    o.vs_passive = rel_diff(e->clip_force_N, f_passive);
    return o;
}

/* ---- JSON -------------------------------------------------------------------------------- */

static void jnum(cu_json *j, const char *k, double v)
{
    if (isfinite(v))
        cu_json_kv_number(j, k, v);
    else
        cu_json_kv_null(j, k);
}

static void jpair(cu_json *j, const char *k, double a, double b)
{
    cu_json_key(j, k);
    cu_json_begin_array(j);
    cu_json_number(j, a);
    cu_json_number(j, b);
    cu_json_end_array(j);
}

static void jarr(cu_json *j, const char *k, const double *x, size_t n, double scale)
{
    cu_json_key(j, k);
    cu_json_begin_array(j);
    for (size_t i = 0; i < n; i++) {
        if (isfinite(x[i]))
            cu_json_number(j, x[i] * scale);
        else
            cu_json_null(j);
    }
    cu_json_end_array(j);
}

static void jiarr(cu_json *j, const char *k, const int *x, size_t n, int as_bool)
{
    cu_json_key(j, k);
    cu_json_begin_array(j);
    for (size_t i = 0; i < n; i++) {
        if (as_bool)
            cu_json_bool(j, x[i]);
        else
            cu_json_int(j, x[i]);
    }
    cu_json_end_array(j);
}

static void jworst(cu_json *j, const char *k, const cu_adapt_worst *w)
{
    cu_json_key(j, k);
    if (!isfinite(w->mass_kg)) {
        cu_json_null(j);
        return;
    }
    cu_json_begin_object(j);
    jnum(j, "value", w->value);
    jnum(j, "error", w->error);
    jnum(j, "mass_kg", w->mass_kg);
    jnum(j, "velocity_m_s", w->velocity_m_s);
    cu_json_kv_string(j, "end", w->end < 0 ? "failed" : cu_end_reason_name((cu_end_reason)w->end));
    cu_json_end_object(j);
}

/* min and max of x over the points where use[k] (NULL: all), NaN skipped */
static void range_of(const double *x, const int *use, size_t n, double *lo, double *hi, int *count)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    *count = 0;
    for (size_t k = 0; k < n; k++)
        if ((!use || use[k]) && isfinite(x[k])) {
            *lo = fmin(*lo, x[k]);
            *hi = fmax(*hi, x[k]);
            (*count)++;
        }
}

static void write_study(cu_json *j, const cu_adapt_sens *s)
{
    /* chart: optimal opening against mass at the lowest, middle and highest speed */
    cu_json_begin_object(j);
    char t[256];
    snprintf(t, sizeof t, "Optimal vent area (Eq. 2): %.100s vs %.100s", s->base_label, s->alt_label);
    cu_json_kv_string(j, "title", t);
    cu_json_kv_string(j, "caption", "Eq. 2 optimum for a known mass and speed under each assumption, at three speeds.");
    cu_json_key(j, "x");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "name", "Body mass m");
    cu_json_kv_string(j, "unit", "kg");
    jarr(j, "values", s->mass_kg, (size_t)s->nm, 1.0);
    cu_json_end_object(j);
    cu_json_key(j, "y");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "name", "Optimal vent area");
    cu_json_kv_string(j, "unit", "m^2");
    cu_json_end_object(j);
    cu_json_key(j, "series");
    cu_json_begin_array(j);
    int js[3] = {0, s->nv / 2, s->nv - 1};
    for (int q = 0; q < 3; q++) {
        if (q > 0 && js[q] == js[q - 1])
            continue;
        for (int alt = 0; alt < 2; alt++) {
            cu_json_begin_object(j);
            snprintf(t, sizeof t, "%.100s, v = %.3g m/s", alt ? s->alt_label : s->base_label, s->vel_m_s[js[q]]);
            cu_json_kv_string(j, "label", t);
            cu_json_key(j, "values");
            cu_json_begin_array(j);
            for (int i = 0; i < s->nm; i++) {
                const cu_adapt_sens_point *p = &s->pt[js[q] * s->nm + i];
                cu_json_number(j, alt ? p->area_alt_m2 : p->area_base_m2);
            }
            cu_json_end_array(j);
            cu_json_end_object(j);
        }
    }
    cu_json_end_array(j);
    cu_json_end_object(j);
}

static void write_study_tables(cu_json *j, const cu_adapt_sens *s)
{
    char t[300];
    size_t N = (size_t)s->nm * (size_t)s->nv;
    /* 1: the optimal vents */
    cu_json_begin_object(j);
    snprintf(t, sizeof t, "Optimal vent area under each assumption: %.100s vs %.100s", s->base_label, s->alt_label);
    cu_json_kv_string(j, "title", t);
    cu_json_key(j, "columns");
    cu_json_begin_array(j);
    const char *c1[] = {"Mass / kg", "Speed / (m/s)", "Vent (base) / m^2", "Vent (alt) / m^2", "Difference / %"};
    for (int i = 0; i < 5; i++)
        cu_json_string(j, c1[i]);
    cu_json_end_array(j);
    cu_json_key(j, "rows");
    cu_json_begin_array(j);
    for (size_t k = 0; k < N; k++) {
        const cu_adapt_sens_point *p = &s->pt[k];
        cu_json_begin_array(j);
        cu_json_number(j, s->mass_kg[k % (size_t)s->nm]);
        cu_json_number(j, s->vel_m_s[k / (size_t)s->nm]);
        cu_json_number(j, p->area_base_m2);
        cu_json_number(j, p->area_alt_m2);
        double d = rel_diff(p->area_alt_m2, p->area_base_m2);
        if (isfinite(d))
            cu_json_number(j, 100.0 * d);
        else
            cu_json_null(j);
        cu_json_end_array(j);
    }
    cu_json_end_array(j);
    cu_json_end_object(j);
}

static void write_study_wrong(cu_json *j, const cu_adapt_sens *s, const cu_adapt_limits *lim)
{
    char t[300];
    size_t N = (size_t)s->nm * (size_t)s->nv;
    cu_json_begin_object(j);
    snprintf(t, sizeof t, "The setting made for the wrong assumption (%.60s): what happens", s->what);
    cu_json_kv_string(j, "title", t);
    cu_json_key(j, "columns");
    cu_json_begin_array(j);
    const char *c2[] = {"Reality", "Mass / kg", "Speed / (m/s)", "Clearance / m", "Ground contact", "Margin lost",
                        "Tip-over", "vs optimal / %", "vs passive / %"};
    for (int i = 0; i < 9; i++)
        cu_json_string(j, c2[i]);
    cu_json_end_array(j);
    cu_json_key(j, "rows");
    cu_json_begin_array(j);
    for (int alt = 0; alt < 2; alt++)
        for (size_t k = 0; k < N; k++) {
            const cu_adapt_sens_point *p = &s->pt[k];
            const cu_adapt_eval *e = alt ? &p->wrong_on_alt : &p->wrong_on_base;
            wrong_outcome o = outcome(e, alt ? p->force_alt_N : p->force_base_N, alt ? p->passive_alt_N : p->passive_base_N,
                                      lim);
            cu_json_begin_array(j);
            cu_json_string(j, alt ? s->alt_label : s->base_label);
            cu_json_number(j, s->mass_kg[k % (size_t)s->nm]);
            cu_json_number(j, s->vel_m_s[k / (size_t)s->nm]);
            if (isfinite(e->clearance_m))
                cu_json_number(j, e->clearance_m);
            else
                cu_json_null(j);
            cu_json_bool(j, o.ground);
            cu_json_bool(j, o.margin_lost);
            cu_json_bool(j, o.tipped);
            if (isfinite(o.vs_optimal) && !o.ground)
                cu_json_number(j, 100.0 * o.vs_optimal);
            else
                cu_json_null(j);
            if (isfinite(o.vs_passive) && !o.ground)
                cu_json_number(j, 100.0 * o.vs_passive);
            else
                cu_json_null(j);
            cu_json_end_array(j);
        }
    cu_json_end_array(j);
    cu_json_end_object(j);
}

void cu_adapt_write_json(FILE *fp, const cu_adapt_table *t, const char *table_sha256, const cu_adapt_maps *M,
                         const cu_adapt_sens *sens, int n_sens)
{
    cu_json j;
    cu_json_init(&j, fp, 1);
    cu_json_begin_object(&j);
    cu_json_key(&j, "adaptation");
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "name", t->name);
    cu_json_kv_string(&j, "program_version", t->program_version);
    cu_json_kv_string(&j, "table", "adaptation.yaml");
    cu_json_kv_string(&j, "table_sha256", table_sha256 ? table_sha256 : "");
    cu_json_kv_string(&j, "cushion", t->cushion_name);
    cu_json_kv_string(&j, "cushion_sha256", t->cushion_sha256);
    cu_json_kv_string(&j, "standard", t->standard_name);
    char imp[96];
    cu_adapt_describe_impactor(&t->impactor, imp, sizeof imp);
    cu_json_kv_string(&j, "impactor", imp);
    cu_json_kv_string(&j, "position", t->position_text);
    jnum(&j, "delta_kg", t->delta_kg);
    jnum(&j, "epsilon_m_s", t->epsilon_m_s);
    cu_json_key(&j, "domain");
    cu_json_begin_object(&j);
    jpair(&j, "mass_kg", t->mass_min_kg, t->mass_max_kg);
    jpair(&j, "velocity_m_s", t->vel_min_m_s, t->vel_max_m_s);
    cu_json_end_object(&j);
    jnum(&j, "gravity_m_s2", t->ambient.gravity_m_s2);
    jnum(&j, "cushion_height_m", t->cushion_height_m);
    jnum(&j, "vent_area_min_m2", t->vent_area_min_m2);
    jnum(&j, "vent_area_max_m2", t->vent_area_max_m2);
    cu_json_kv_int(&j, "areas_mass", t->n_mass_areas);
    cu_json_kv_int(&j, "areas_velocity", t->n_vel_areas);
    cu_json_kv_int(&j, "simulations_table", t->sims_total);
    cu_json_key(&j, "passive");
    cu_json_begin_object(&j);
    jnum(&j, "area_m2", t->passive.opt.area_m2);
    jnum(&j, "opening", t->passive.opt.opening);
    cu_json_kv_string(&j, "governing", cu_adapt_gov_name(t->passive.opt.governing));
    cu_json_kv_bool(&j, "feasible", t->passive.opt.feasible);
    jnum(&j, "mass_kg", t->passive.mass_kg);
    jnum(&j, "velocity_m_s", t->passive.velocity_m_s);
    const cu_adapt_eval *pe = t->opts.final_check ? &t->passive.opt.final : &t->passive.opt.at;
    jnum(&j, "clip_force_N", pe->clip_force_N);
    jnum(&j, "clip_accel_g", pe->clip_accel_g);
    cu_json_end_object(&j);
    cu_json_key(&j, "areas");
    cu_json_begin_array(&j);
    int na = t->n_mass_areas * t->n_vel_areas;
    for (int i = 0; i < na; i++) {
        const cu_adapt_area *a = &t->areas[i];
        const cu_adapt_robust_result *r = &a->r;
        cu_json_begin_object(&j);
        char id[32];
        snprintf(id, sizeof id, "%d,%d", a->k + 1, a->l + 1);
        cu_json_kv_string(&j, "id", id);
        cu_json_key(&j, "index");
        cu_json_begin_array(&j);
        cu_json_int(&j, a->k);
        cu_json_int(&j, a->l);
        cu_json_end_array(&j);
        jpair(&j, "mass_kg", a->m_lo, a->m_hi);
        jpair(&j, "velocity_m_s", a->v_lo, a->v_hi);
        jpair(&j, "box_mass_kg", a->box.m_lo, a->box.m_hi);
        jpair(&j, "box_velocity_m_s", a->box.v_lo, a->box.v_hi);
        jnum(&j, "area_m2", r->area_m2);
        jnum(&j, "opening", r->opening);
        cu_json_kv_string(&j, "governing", cu_adapt_gov_name(r->governing));
        cu_json_kv_bool(&j, "feasible", r->feasible);
        /* the setting as printed (placard, dossier): exactly area_m2 when placard_safe */
        char txt[64];
        cu_adapt_printed_text(&r->printed, txt, sizeof txt);
        cu_json_kv_string(&j, "printed_opening", txt);
        cu_json_kv_bool(&j, "placard_safe", r->printed.ok && r->feasible);
        cu_adapt_viol_text(r->violated, txt, sizeof txt);
        cu_json_kv_string(&j, "violated", txt);
        jnum(&j, "worst_clip_force_N", r->force.value);
        jnum(&j, "worst_clip_accel_g", r->accel.value);
        jnum(&j, "worst_clearance_m", r->clearance.value);
        jnum(&j, "min_stability_margin", r->stability.value);
        jworst(&j, "worst_force", &r->force);
        jworst(&j, "worst_accel", &r->accel);
        jworst(&j, "worst_clearance", &r->clearance);
        jworst(&j, "worst_stability", &r->stability);
        cu_json_key(&j, "worst_at");
        cu_json_begin_object(&j);
        jnum(&j, "mass_kg", r->accel.mass_kg);
        jnum(&j, "velocity_m_s", r->accel.velocity_m_s);
        cu_json_end_object(&j);
        cu_json_kv_int(&j, "simulations", r->sims);
        if (t->unc) { /* hook: parameter uncertainty (adapt_uncert.c) */
            cu_json_key(&j, "parameter_uncertainty");
            cu_adapt_unc_area_json(&j, t->unc, i, t->opts.final_check); /* inspected iff final_check */
        }
        cu_json_end_object(&j);
    }
    cu_json_end_array(&j);
    if (t->unc) {
        cu_json_key(&j, "parameter_uncertainty");
        cu_adapt_unc_json(&j, t->unc);
    }
    if (M && M->nm > 0) {
        size_t N = (size_t)M->nm * (size_t)M->nv;
        cu_json_key(&j, "grid");
        cu_json_begin_object(&j);
        jarr(&j, "mass_kg", M->mass_kg, (size_t)M->nm, 1.0);
        jarr(&j, "velocity_m_s", M->vel_m_s, (size_t)M->nv, 1.0);
        cu_json_kv_string(&j, "layout", "flat, index j * n_mass + i at (mass_kg[i], velocity_m_s[j])");
        cu_json_end_object(&j);
        cu_json_key(&j, "maps");
        cu_json_begin_object(&j);
        jarr(&j, "passive_clip_force_N", M->passive_force_N, N, 1.0);
        jarr(&j, "passive_clip_accel_g", M->passive_accel_g, N, 1.0);
        jarr(&j, "passive_clearance_m", M->passive_clearance_m, N, 1.0);
        jiarr(&j, "passive_ok", M->passive_ok, N, 1);
        jarr(&j, "optimal_area_m2", M->optimal_area_m2, N, 1.0);
        jarr(&j, "optimal_opening", M->optimal_opening, N, 1.0);
        jarr(&j, "optimal_clip_force_N", M->optimal_force_N, N, 1.0);
        jarr(&j, "optimal_clip_accel_g", M->optimal_accel_g, N, 1.0);
        jiarr(&j, "optimal_feasible", M->optimal_feasible, N, 1);
        jarr(&j, "robust_area_m2", M->robust_area_m2, N, 1.0);
        jarr(&j, "robust_opening", M->robust_opening, N, 1.0);
        jarr(&j, "robust_clip_force_N", M->robust_force_N, N, 1.0);
        jarr(&j, "robust_clip_accel_g", M->robust_accel_g, N, 1.0);
        jarr(&j, "robust_clearance_m", M->robust_clearance_m, N, 1.0);
        jiarr(&j, "robust_ok", M->robust_ok, N, 1);
        jiarr(&j, "robust_area_index", M->robust_area, N, 0);
        jarr(&j, "optimal_reduction", M->optimal_reduction, N, 1.0);
        jarr(&j, "robust_reduction", M->robust_reduction, N, 1.0);
        jarr(&j, "closed_clip_force_N", M->closed_force_N, N, 1.0);
        jarr(&j, "closed_clip_accel_g", M->closed_accel_g, N, 1.0);
        jarr(&j, "optimal_reduction_vs_closed", M->optimal_reduction_closed, N, 1.0);
        cu_json_end_object(&j);
        cu_json_key(&j, "summary");
        cu_json_begin_object(&j);
        double lo, hi;
        int cnt, unsafe = 0;
        for (size_t k = 0; k < N; k++)
            unsafe += !M->passive_ok[k];
        cu_json_kv_int(&j, "points", (long)N);
        cu_json_kv_int(&j, "points_passive_unsafe", unsafe);
        cu_json_kv_string(&j, "note", "reductions over the points where the passive vent is safe");
        range_of(M->optimal_reduction, M->passive_ok, N, &lo, &hi, &cnt);
        jpair(&j, "optimal_reduction", lo, hi);
        range_of(M->robust_reduction, M->passive_ok, N, &lo, &hi, &cnt);
        jpair(&j, "robust_reduction", lo, hi);
        range_of(M->optimal_reduction_closed, NULL, N, &lo, &hi, &cnt);
        jpair(&j, "optimal_reduction_vs_closed", lo, hi);
        cu_json_kv_int(&j, "simulations_maps", M->sims);
        cu_json_end_object(&j);
    }
    cu_json_end_object(&j);
    if (n_sens > 0) {
        cu_json_key(&j, "sensitivity");
        cu_json_begin_object(&j);
        cu_json_key(&j, "studies");
        cu_json_begin_array(&j);
        for (int i = 0; i < n_sens; i++)
            write_study(&j, &sens[i]);
        cu_json_end_array(&j);
        cu_json_key(&j, "tables");
        cu_json_begin_array(&j);
        for (int i = 0; i < n_sens; i++) {
            write_study_tables(&j, &sens[i]);
            write_study_wrong(&j, &sens[i], &t->limits);
        }
        cu_json_end_array(&j);
        cu_json_end_object(&j);
    }
    cu_json_end_object(&j);
    fputc('\n', fp);
}

/* ---- CSV --------------------------------------------------------------------------------- */

static void cnum(FILE *f, double v)
{
    if (isfinite(v))
        fprintf(f, ",%.10g", v);
    else
        fputs(",", f);
}

void cu_adapt_write_maps_csv(FILE *f, const cu_adapt_maps *M)
{
    fputs("mass_kg,velocity_m_s,passive_clip_force_N,passive_clip_accel_g,passive_clearance_m,passive_ok,"
          "optimal_area_m2,optimal_opening,optimal_clip_force_N,optimal_clip_accel_g,optimal_feasible,"
          "optimal_governing,robust_area_m2,robust_opening,robust_clip_force_N,robust_clip_accel_g,"
          "robust_clearance_m,robust_ok,robust_area_index,optimal_reduction,robust_reduction,closed_clip_force_N,"
          "closed_clip_accel_g,optimal_reduction_vs_closed\n",
          f);
    for (int j = 0; j < M->nv; j++)
        for (int i = 0; i < M->nm; i++) {
            size_t k = (size_t)j * (size_t)M->nm + (size_t)i;
            fprintf(f, "%.10g", M->mass_kg[i]);
            cnum(f, M->vel_m_s[j]);
            cnum(f, M->passive_force_N[k]);
            cnum(f, M->passive_accel_g[k]);
            cnum(f, M->passive_clearance_m[k]);
            fprintf(f, ",%d", M->passive_ok[k]);
            cnum(f, M->optimal_area_m2[k]);
            cnum(f, M->optimal_opening[k]);
            cnum(f, M->optimal_force_N[k]);
            cnum(f, M->optimal_accel_g[k]);
            fprintf(f, ",%d,%s", M->optimal_feasible[k], cu_adapt_gov_name((cu_adapt_gov)M->optimal_gov[k]));
            cnum(f, M->robust_area_m2[k]);
            cnum(f, M->robust_opening[k]);
            cnum(f, M->robust_force_N[k]);
            cnum(f, M->robust_accel_g[k]);
            cnum(f, M->robust_clearance_m[k]);
            fprintf(f, ",%d,%d", M->robust_ok[k], M->robust_area[k]);
            cnum(f, M->optimal_reduction[k]);
            cnum(f, M->robust_reduction[k]);
            cnum(f, M->closed_force_N[k]);
            cnum(f, M->closed_accel_g[k]);
            cnum(f, M->optimal_reduction_closed[k]);
            fputc('\n', f);
        }
}

void cu_adapt_write_sens_csv(FILE *f, const cu_adapt_sens *S, int n, const cu_adapt_limits *lim)
{
    fputs("study,base,alternative,mass_kg,velocity_m_s,optimal_area_base_m2,optimal_area_alt_m2,difference,"
          "base_with_alt_setting_clearance_m,base_with_alt_setting_ground_contact,base_with_alt_setting_margin_lost,"
          "base_with_alt_setting_tipped,base_with_alt_setting_vs_optimal,base_with_alt_setting_vs_passive,"
          "alt_with_base_setting_clearance_m,alt_with_base_setting_ground_contact,alt_with_base_setting_margin_lost,"
          "alt_with_base_setting_tipped,alt_with_base_setting_vs_optimal,alt_with_base_setting_vs_passive\n",
          f);
    for (int s = 0; s < n; s++) {
        const cu_adapt_sens *x = &S[s];
        for (int k = 0; k < x->nm * x->nv; k++) {
            const cu_adapt_sens_point *p = &x->pt[k];
            fprintf(f, "%s,\"%s\",\"%s\",%.10g,%.10g", x->what, x->base_label, x->alt_label, x->mass_kg[k % x->nm],
                    x->vel_m_s[k / x->nm]);
            cnum(f, p->area_base_m2);
            cnum(f, p->area_alt_m2);
            cnum(f, rel_diff(p->area_alt_m2, p->area_base_m2));
            for (int alt = 0; alt < 2; alt++) {
                const cu_adapt_eval *e = alt ? &p->wrong_on_alt : &p->wrong_on_base;
                wrong_outcome o = outcome(e, alt ? p->force_alt_N : p->force_base_N,
                                          alt ? p->passive_alt_N : p->passive_base_N, lim);
                cnum(f, e->clearance_m);
                fprintf(f, ",%d,%d,%d", o.ground, o.margin_lost, o.tipped);
                cnum(f, o.ground ? NAN : o.vs_optimal);
                cnum(f, o.ground ? NAN : o.vs_passive);
            }
            fputc('\n', f);
        }
    }
}

/* ---- stdout ------------------------------------------------------------------------------ */

void cu_adapt_print_table(FILE *f, const cu_adapt_table *t)
{
    char imp[96];
    cu_adapt_describe_impactor(&t->impactor, imp, sizeof imp);
    fprintf(f, "adaptive settings: %s\n", t->name);
    fprintf(f, "  cushion %s, vents %.4g-%.4g m^2; impactor %s at %s\n", t->cushion_name, t->vent_area_min_m2,
            t->vent_area_max_m2, imp, t->position_text);
    fprintf(f, "  domain %.4g-%.4g kg, %.4g-%.4g m/s; errors +-%.3g kg, +-%.3g m/s; %d x %d areas\n",
            t->mass_min_kg, t->mass_max_kg, t->vel_min_m_s, t->vel_max_m_s, t->delta_kg, t->epsilon_m_s,
            t->n_mass_areas, t->n_vel_areas);
    const cu_adapt_optimum *p = &t->passive.opt;
    fprintf(f, "  passive reference (Eq. 2 at %.4g kg, %.4g m/s): vent %.5g m^2 (opening %.1f %%), %s; clip %.4g N, "
               "%.4g g\n",
            t->passive.mass_kg, t->passive.velocity_m_s, p->area_m2, 100 * p->opening, cu_adapt_gov_name(p->governing),
            (t->opts.final_check ? &p->final : &p->at)->clip_force_N, (t->opts.final_check ? &p->final : &p->at)->clip_accel_g);
    fprintf(f, "\n  %-7s %-15s %-13s %10s %8s  %-18s %10s %10s %10s %6s\n", "area", "mass/kg", "speed/(m/s)",
            "vent/m^2", "opening", "governing", "clip/N", "clip/g", "clear/m", "sims");
    int na = t->n_mass_areas * t->n_vel_areas;
    for (int i = 0; i < na; i++) {
        const cu_adapt_area *a = &t->areas[i];
        const cu_adapt_robust_result *r = &a->r;
        char id[32], ms[48], vs[48];
        snprintf(id, sizeof id, "%d,%d", a->k + 1, a->l + 1);
        snprintf(ms, sizeof ms, "%.4g-%.4g", a->m_lo, a->m_hi);
        snprintf(vs, sizeof vs, "%.4g-%.4g", a->v_lo, a->v_hi);
        char op[32], viol[128] = "";
        cu_adapt_printed_text(&r->printed, op, sizeof op);
        if (!r->feasible)
            cu_adapt_viol_text(r->violated, viol, sizeof viol);
        fprintf(f, "  %-7s %-15s %-13s %10.5g %8s  %-18s %10.5g %10.4g %10.4g %6ld%s%s%s\n", id, ms, vs, r->area_m2,
                r->feasible ? op : "none", cu_adapt_gov_name(r->governing), r->force.value, r->accel.value,
                r->clearance.value, r->sims, r->feasible ? "" : "  NO SAFE SETTING, least bad violates: ", viol,
                r->feasible ? "" : "");
    }
    fprintf(f, "  simulations: %ld (%.1f per area)\n", t->sims_total, na > 0 ? (double)(t->sims_total - p->sims) / na : 0.0);
}

void cu_adapt_print_maps(FILE *f, const cu_adapt_maps *M)
{
    size_t N = (size_t)M->nm * (size_t)M->nv;
    if (!N)
        return;
    int unsafe = 0, rob_bad = 0;
    for (size_t k = 0; k < N; k++) {
        unsafe += !M->passive_ok[k];
        rob_bad += !M->robust_ok[k];
    }
    double lo, hi;
    int cnt;
    fprintf(f, "\nmaps on %d x %d points (%ld simulations):\n", M->nm, M->nv, M->sims);
    range_of(M->optimal_reduction, M->passive_ok, N, &lo, &hi, &cnt);
    fprintf(f, "  clip force reduction against passive, optimal (Eq. 2): %.1f %% to %.1f %%  (%d points)\n", 100 * lo,
            100 * hi, cnt);
    range_of(M->robust_reduction, M->passive_ok, N, &lo, &hi, &cnt);
    fprintf(f, "  clip force reduction against passive, robust (Eq. 3-4): %.1f %% to %.1f %%\n", 100 * lo, 100 * hi);
    range_of(M->optimal_reduction_closed, NULL, N, &lo, &hi, &cnt);
    fprintf(f, "  clip force reduction of the optimal setting against closed vents: %.1f %% to %.1f %%\n", 100 * lo,
            100 * hi);
    if (unsafe)
        fprintf(f, "  the passive vent violates a constraint at %d of %zu points (left out of the ranges)\n", unsafe, N);
    if (rob_bad)
        fprintf(f, "  the robust setting violates a constraint at %d of %zu points\n", rob_bad, N);
}

void cu_adapt_print_sensitivity(FILE *f, const cu_adapt_sens *s, const cu_adapt_limits *lim)
{
    size_t N = (size_t)s->nm * (size_t)s->nv;
    fprintf(f, "\nsensitivity (%s): %s vs %s, %d x %d points (%ld simulations)\n", s->what, s->base_label, s->alt_label,
            s->nm, s->nv, s->sims);
    fprintf(f, "  %8s %8s %11s %11s %8s | %-34s | %-34s\n", "m/kg", "v/(m/s)", "vent base", "vent alt", "diff",
            "base reality, setting for alt", "alt reality, setting for base");
    double dlo = INFINITY, dhi = -INFINITY;
    int n_bad[2] = {0, 0};
    for (size_t k = 0; k < N; k++) {
        const cu_adapt_sens_point *p = &s->pt[k];
        double d = rel_diff(p->area_alt_m2, p->area_base_m2);
        if (isfinite(d)) {
            dlo = fmin(dlo, fabs(d));
            dhi = fmax(dhi, fabs(d));
        }
        char w[2][64];
        for (int alt = 0; alt < 2; alt++) {
            const cu_adapt_eval *e = alt ? &p->wrong_on_alt : &p->wrong_on_base;
            wrong_outcome o = outcome(e, alt ? p->force_alt_N : p->force_base_N, alt ? p->passive_alt_N : p->passive_base_N,
                                      lim);
            if (o.failed)
                snprintf(w[alt], sizeof w[alt], "solver failed");
            else if (o.ground)
                snprintf(w[alt], sizeof w[alt], "GROUND CONTACT");
            else
                snprintf(w[alt], sizeof w[alt], "%s%s%+.1f%% vs opt, %+.1f%% vs pass", o.margin_lost ? "MARGIN LOST " : "",
                         o.tipped ? "TIPS " : "", 100 * o.vs_optimal, 100 * o.vs_passive);
            if (o.failed || o.ground || o.margin_lost || o.tipped || o.vs_passive > WORSE_THAN_PASSIVE)
                n_bad[alt]++;
        }
        fprintf(f, "  %8.4g %8.4g %11.5g %11.5g %7.1f%% | %-34s | %-34s\n", s->mass_kg[k % (size_t)s->nm],
                s->vel_m_s[k / (size_t)s->nm], p->area_base_m2, p->area_alt_m2, 100 * d, w[0], w[1]);
    }
    fprintf(f, "  vent difference |alt - base| / base: %.1f %% to %.1f %%; wrong setting harmful (ground, margin, "
               "tip-over or > 0.1 %% worse than passive): %d (base reality), %d (alt reality) of %zu\n",
            100 * dlo, 100 * dhi, n_bad[0], n_bad[1], N);
}
