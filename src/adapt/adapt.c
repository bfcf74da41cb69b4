/* adapt.c -- the passive reference, the optimal (Eq. 2) and the robust (Eq. 3) vent settings.
 * The method and the argument for its global optimality are in docs/adaptation.md. */
#include "adapt.h"

#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "adapt_memo.h"
#include "errest.h"
#include "metrics.h"
#include "simulate.h"
#include "tipover.h"

/* A violated constraint in a NLopt constraint callback (the constraints are scaled to O(1)). */
#define VIOLATED 1.0
/* Candidate points of a discrete problem whose force is this close to the maximum are kept in
 * the refinement's active set; the others are re-checked afterwards. */
#define ACTIVE_SLACK 0.10
/* Final-check safety back-off: first step as a fraction of the vent range, growth per try. */
#define BACKOFF_STEP 1e-3
#define BACKOFF_GROWTH 4.0
#define BACKOFF_TRIES 6
/* A refined point replaces a scan point only when better by this many inner tolerances. */
#define REFINE_GAIN 10.0

void cu_adapt_limits_default(cu_adapt_limits *l)
{
    l->accel_limit_g = INFINITY;
    l->clip_cumulative = 0;
    l->clip_duration_s = 3e-3;
    l->clearance_margin_m = 0.0;
    l->stability_margin = 0.0;
    l->gravity_m_s2 = 9.81;
}

void cu_adapt_opts_default(cu_adapt_opts *o)
{
    o->scan_points = 9;
    o->bisect_steps = 10;
    o->inner_grid = 5;
    o->inner_maxeval = 12;
    o->local_maxeval = 30;
    o->max_rounds = 6;
    o->xtol = 1e-4;
    o->ftol_rel = 1e-4;
    o->inner_rtol = 1e-6;
    o->inner_max_step_s = 1e-3;
    o->inner_sample_s = 1e-4;
    o->final_check = 1;
    o->actuator_tol_m2 = 0.0;
    o->refine_res = 0.0;
}

static const char *const gov_names[CU_GOV_COUNT] = {
    "objective_minimum", "ground_contact", "clearance_margin", "tip_over",
    "vents_fully_open", "vents_closed", "infeasible",
};

const char *cu_adapt_gov_name(cu_adapt_gov g)
{
    return (unsigned)g < CU_GOV_COUNT ? gov_names[g] : "unknown";
}

int cu_adapt_gov_from_name(const char *name, cu_adapt_gov *g)
{
    for (int i = 0; i < CU_GOV_COUNT; i++)
        if (!strcmp(name, gov_names[i])) {
            *g = (cu_adapt_gov)i;
            return 0;
        }
    return -1;
}

double cu_adapt_grid_value(double lo, double hi, int i, int n)
{
    return i == n - 1 ? hi : lo + (hi - lo) * i / (n - 1);
}

double cu_adapt_opening(const cu_cushion *c, double A)
{
    double r = c->vent_area_max_m2 - c->vent_area_min_m2;
    return r > 0 ? (A - c->vent_area_min_m2) / r : 0.0;
}

/* ---- workspace and evaluation ------------------------------------------------------------ */

struct cu_adapt_ws {
    cu_scene base;
    cu_adapt_limits lim;
    cu_adapt_opts opt;
    double a_min, a_max;
    int can_tip;
    cu_adapt_eval *cache;
    size_t n_cache, cap_cache;
    long sims;
    /* kept across the runs of this workspace (one thread's): every run of a search has the same
     * cushion, impactor and landing point, so the geometry tables are built once, not per run
     * (issue 14: 6 % of adapt's CPU); NULL when out of memory (then built per run, same results) */
    cu_geom_cache *gc;
    cu_metrics_ws *mws;
    /* the runs shared with the other workspaces of a stage (cu_adapt_ws_share); NULL: none */
    cu_adapt_memo *memo;
};

cu_adapt_ws *cu_adapt_ws_alloc(const cu_scene *base, const cu_adapt_limits *lim, const cu_adapt_opts *opts)
{
    cu_adapt_ws *w = calloc(1, sizeof *w);
    if (!w)
        return NULL;
    w->base = *base;
    w->lim = *lim;
    w->opt = *opts;
    if (w->opt.scan_points < 3)
        w->opt.scan_points = 3;
    if (w->opt.inner_grid < 2)
        w->opt.inner_grid = 2;
    if (w->opt.inner_grid > CU_ADAPT_GRID_MAX)
        w->opt.inner_grid = CU_ADAPT_GRID_MAX;
    if (w->opt.max_rounds < 1)
        w->opt.max_rounds = 1;
    w->a_min = base->cushion.vent_area_min_m2;
    w->a_max = base->cushion.vent_area_max_m2;
    w->can_tip = cu_tipover_applicable(base);
    w->gc = cu_geom_cache_alloc();
    w->mws = cu_metrics_ws_alloc();
    return w;
}

void cu_adapt_ws_free(cu_adapt_ws *w)
{
    if (!w)
        return;
    cu_geom_cache_free(w->gc);
    cu_metrics_ws_free(w->mws);
    free(w->cache);
    free(w);
}

long cu_adapt_ws_sims(const cu_adapt_ws *w) { return w->sims; }
void cu_adapt_ws_share(cu_adapt_ws *w, cu_adapt_memo *memo) { w->memo = memo; }
const cu_scene *cu_adapt_ws_base(const cu_adapt_ws *w) { return &w->base; }

static cu_status cache_push(cu_adapt_ws *w, const cu_adapt_eval *e, cu_error *err)
{
    if (w->n_cache == w->cap_cache) {
        size_t cap = w->cap_cache ? 2 * w->cap_cache : 256;
        cu_adapt_eval *c = realloc(w->cache, cap * sizeof *c);
        if (!c)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (adaptation cache)");
        w->cache = c;
        w->cap_cache = cap;
    }
    w->cache[w->n_cache++] = *e;
    return CU_OK;
}

static double own_clip_level(const cu_series *ser, double T, int cumulative)
{
    cu_signal sig = {ser->t_s, ser->accel_g, ser->n};
    double level = NAN;
    cu_status st = cumulative ? cu_metric_clip_cumulative(&sig, T, &level)
                              : cu_metric_clip_continuous(&sig, T, &level, NULL);
    return st == CU_OK ? level : NAN;
}

cu_status cu_adapt_evaluate(cu_adapt_ws *w, double A, double m, double v, cu_adapt_level level,
                            cu_adapt_eval *out, cu_error *err)
{
    /* Exact keys: the searches revisit identical points (grid corners, bracket ends), and a
     * result must not depend on which visit simulated it. */
    for (size_t i = 0; i < w->n_cache; i++) {
        const cu_adapt_eval *c = &w->cache[i];
        if (c->level == (int)level && c->area_m2 == A && c->mass_kg == m && c->velocity_m_s == v) {
            *out = *c;
            return CU_OK;
        }
    }
    /* Then the stage's memo: a run another area already made.  It counts in this workspace's
     * simulations as if run here, so an area's count does not depend on which thread was first
     * (the count is of the runs its result rests on; the memo counts the runs made). */
    const double key[4] = {A, m, v, (double)level};
    int claimed = 0;
    if (w->memo) {
        long cost = 0;
        int got = cu_adapt_memo_get(w->memo, key, out, &cost);
        if (got == 1) {
            w->sims += cost;
            return cache_push(w, out, err);
        }
        claimed = got == 0;
    }
    cu_scene *s = malloc(sizeof *s);
    if (!s) {
        if (claimed)
            cu_adapt_memo_drop(w->memo, key);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (scene)");
    }
    long cost = 0;
    cu_adapt_scene_at(&w->base, A, m, v, s);
    cu_sim_opts so = {0, 0.0};
    if (level == CU_ADAPT_INNER) {
        s->solver.rtol = fmax(w->opt.inner_rtol, w->base.solver.rtol);
        s->solver.max_step_s = fmax(w->opt.inner_max_step_s, w->base.solver.max_step_s);
        s->solver.max_step_auto = 0; /* inner_max_step is the inner runs' cap, never widened */
        so.sample_interval_s = w->opt.inner_sample_s;
    }
    /* The limit's clip differs from the 3 ms of the result (a scaled standard): computed here
     * from the dense samples, with an error bar by the same rule as errest.h. */
    int own_clip = fabs(w->lim.clip_duration_s - 3e-3) > 1e-12;
    double a_own = NAN, a_own_err = NAN;
    cu_series ser;
    memset(&ser, 0, sizeof ser);
    cu_sim_result r;
    cu_sim_errors e;
    cu_error e2;
    cu_error_clear(&e2);
    cu_status st;
    if (level == CU_ADAPT_FINAL) {
        st = cu_simulate_with_errors(s, &so, &r, own_clip ? &ser : NULL, &e, &e2);
        cost += 2;
    } else {
        st = cu_simulate_cached(s, &so, w->mws, w->gc, &r, own_clip ? &ser : NULL, &e2);
        cost += 1;
    }
    if (st == CU_OK && own_clip) {
        a_own = own_clip_level(&ser, w->lim.clip_duration_s, w->lim.clip_cumulative);
        cu_series_free(&ser);
        if (level == CU_ADAPT_FINAL) {
            /* errest.h's check run (every discretisation refined) and its bar rule */
            cu_scene chk;
            cu_sim_opts co;
            cu_sim_check_settings(s, &so, &chk, &co);
            cu_sim_check_follow_run(s, &r, &chk);
            cu_sim_result r2;
            cu_error e3;
            cu_error_clear(&e3);
            cu_status st2 = cu_simulate_cached(&chk, &co, w->mws, w->gc, &r2, &ser, &e3);
            cost += 1;
            if (st2 == CU_OK) {
                double a2 = own_clip_level(&ser, w->lim.clip_duration_s, w->lim.clip_cumulative);
                a_own_err = cu_sim_accel_error_g(a_own, a2, &e);
                cu_series_free(&ser);
            } else {
                a_own_err = INFINITY;
            }
        }
    }
    free(s);
    /* an impact that had not ended at solver.max_time has no figures to hold a limit with (its
     * clearance and force are those up to there): a run without a result, as certify says */
    if (st == CU_OK && r.end == CU_END_MAX_TIME)
        st = CU_ESOLVER;
    cu_adapt_eval o;
    memset(&o, 0, sizeof o);
    o.area_m2 = A;
    o.mass_kg = m;
    o.velocity_m_s = v;
    o.level = (int)level;
    o.status = st;
    o.err_force_N = o.err_accel_g = o.err_clearance_m = o.err_stability = NAN;
    if (st != CU_OK) {
        o.clip_force_N = o.clip_accel_g = o.peak_accel_g = o.clearance_m = o.stability_margin = NAN;
        o.end = -1;
        o.clear_ok = o.tip_ok = 0;
    } else {
        double gs = w->base.ambient.gravity_m_s2 / w->lim.gravity_m_s2; /* scene g -> limits' g */
        o.clip_force_N = r.clip3ms_force_N;
        o.clip_accel_g = (own_clip ? a_own : w->lim.clip_cumulative ? r.clip3ms_cumulative_accel_g : r.clip3ms_accel_g) * gs;
        o.peak_accel_g = r.peak_accel_g * gs;
        o.ground_contact = r.ground_contact;
        o.clearance_m = r.ground_contact ? 0.0 : r.min_clearance_m;
        o.stability_margin = w->can_tip ? r.tip.min_margin : NAN;
        o.end = (int)r.end;
        o.clear_ok = !r.ground_contact && o.clearance_m >= w->lim.clearance_margin_m && isfinite(o.clip_force_N);
        o.tip_ok = !w->can_tip || (!r.tip.tipped && r.tip.min_margin >= w->lim.stability_margin);
        o.accel_ok = !isfinite(w->lim.accel_limit_g) || (isfinite(o.clip_accel_g) && o.clip_accel_g <= w->lim.accel_limit_g);
        if (level == CU_ADAPT_FINAL) {
            o.err_force_N = e.clip3ms_force_N;
            o.err_accel_g = (own_clip ? a_own_err : w->lim.clip_cumulative ? e.clip3ms_cumulative_accel_g : e.clip3ms_accel_g) * gs;
            o.err_clearance_m = e.min_clearance_m;
            o.err_stability = w->can_tip ? e.min_stability_margin : NAN;
            o.consistent = e.consistent;
        }
    }
    w->sims += cost;
    /* a run that ran out of memory says nothing about the point: the next area tries it itself */
    if (claimed && st == CU_ENOMEM)
        cu_adapt_memo_drop(w->memo, key);
    else if (claimed)
        cu_adapt_memo_put(w->memo, key, &o, cost);
    *out = o;
    return cache_push(w, &o, err);
}

/* The constraints that bound the vent from above (clearance, tip-over: they fall as A grows). */
static int eval_feasible(const cu_adapt_eval *e) { return e->status == CU_OK && e->clear_ok && e->tip_ok; }
/* ... and the acceleration limit too: every deciding criterion. */
static int eval_all_ok(const cu_adapt_eval *e) { return eval_feasible(e) && e->accel_ok; }

/* The acceleration a point counts with against the limit: a failed run as infinitely bad. */
static double accel_of(const cu_adapt_eval *e)
{
    return e->status == CU_OK && isfinite(e->clip_accel_g) ? e->clip_accel_g : INFINITY;
}

static const char *const viol_names[CU_VIOL_COUNT] = {"ground_contact", "clearance_margin", "tip_over",
                                                      "clip_acceleration", "overlap_rule"};

const char *cu_adapt_viol_name(int i) { return i >= 0 && i < CU_VIOL_COUNT ? viol_names[i] : "unknown"; }

void cu_adapt_viol_text(int bits, char *buf, size_t size)
{
    size_t n = 0;
    if (size)
        buf[0] = '\0';
    for (int b = 0; b < CU_VIOL_COUNT; b++)
        if (bits & (1 << b)) {
            int k = snprintf(buf + n, n < size ? size - n : 0, "%s%s", n ? ", " : "", viol_names[b]);
            if (k > 0)
                n += (size_t)k;
        }
}

void cu_adapt_printed_text(const cu_adapt_printed *p, char *buf, size_t size)
{
    snprintf(buf, size, "%.*f %%", p->digits, p->percent);
}

static cu_adapt_gov violation_kind(const cu_adapt_eval *e)
{
    if (e->status != CU_OK || e->ground_contact)
        return CU_GOV_GROUND; /* a failed run is treated like the worst outcome */
    if (!e->clear_ok)
        return CU_GOV_CLEARANCE;
    return CU_GOV_TIP;
}

/* CU_VIOL_* bits of one evaluation. */
static int viol_bits(const cu_adapt_eval *e)
{
    if (e->status != CU_OK)
        return CU_VIOL_GROUND;
    return (e->ground_contact ? CU_VIOL_GROUND : 0) | (!e->ground_contact && !e->clear_ok ? CU_VIOL_CLEARANCE : 0) |
           (!e->tip_ok ? CU_VIOL_TIP : 0) | (!e->accel_ok ? CU_VIOL_ACCEL : 0);
}

/* ---- sample sets ------------------------------------------------------------------------- */

typedef struct {
    double *m, *v;
    int *order;      /* evaluation order: the point that failed last comes first (short-circuit) */
    int *accel_only; /* 1: a point of the acceleration box outside the box: the limit only */
    int n, cap;
} ptset;

static void ptset_free(ptset *s)
{
    free(s->m);
    free(s->v);
    free(s->order);
    free(s->accel_only);
    memset(s, 0, sizeof *s);
}

/* 1 added, 0 already there, -1 out of memory */
static int ptset_add(ptset *s, double m, double v, int accel_only)
{
    for (int i = 0; i < s->n; i++)
        if (s->m[i] == m && s->v[i] == v)
            return 0;
    if (s->n == s->cap) {
        int cap = s->cap ? 2 * s->cap : 16;
        double *nm = realloc(s->m, cap * sizeof *nm);
        if (!nm)
            return -1;
        s->m = nm;
        double *nv = realloc(s->v, cap * sizeof *nv);
        if (!nv)
            return -1;
        s->v = nv;
        int *no = realloc(s->order, cap * sizeof *no);
        if (!no)
            return -1;
        s->order = no;
        int *na = realloc(s->accel_only, cap * sizeof *na);
        if (!na)
            return -1;
        s->accel_only = na;
        s->cap = cap;
    }
    s->m[s->n] = m;
    s->v[s->n] = v;
    s->accel_only[s->n] = accel_only;
    s->order[s->n] = s->n;
    s->n++;
    return 1;
}

static void ptset_promote(ptset *s, int pos)
{
    int k = s->order[pos];
    memmove(s->order + 1, s->order, pos * sizeof *s->order);
    s->order[0] = k;
}

/* Do all points of S keep the upper-bound constraints (clearance, tip-over) at A?  *J gets the
 * largest clip force when they do, *amax (may be NULL) the largest clip acceleration; *kind the
 * violated constraint when not.  Without amax (the bisection of the safe interval) the points of
 * the acceleration box outside the box are not run: they count for *amax only, so their runs
 * would decide nothing (SP 16 5x5: 396 of the areas' 6400 runs).  The answer is the
 * same either way, and so is every result: a run's result depends on its key alone. */
static cu_status all_feasible(cu_adapt_ws *w, double A, ptset *S, int *ok, double *J, double *amax,
                              cu_adapt_gov *kind, cu_error *err)
{
    double jm = -INFINITY, am = -INFINITY;
    for (int pos = 0; pos < S->n; pos++) {
        int k = S->order[pos];
        if (S->accel_only[k] && !amax)
            continue;
        cu_adapt_eval e;
        cu_status st = cu_adapt_evaluate(w, A, S->m[k], S->v[k], CU_ADAPT_INNER, &e, err);
        if (st)
            return st;
        if (S->accel_only[k]) {
            if (accel_of(&e) > am)
                am = accel_of(&e);
            continue;
        }
        if (!eval_feasible(&e)) {
            *ok = 0;
            if (kind)
                *kind = violation_kind(&e);
            ptset_promote(S, pos);
            return CU_OK;
        }
        if (e.clip_force_N > jm)
            jm = e.clip_force_N;
        if (accel_of(&e) > am)
            am = accel_of(&e);
    }
    *ok = 1;
    if (J)
        *J = jm;
    if (amax)
        *amax = am;
    return CU_OK;
}

static int accel_within(const cu_adapt_ws *w, double amax)
{
    return !isfinite(w->lim.accel_limit_g) || amax <= w->lim.accel_limit_g;
}

/* ---- refinement: min t s.t. F_s(A) <= t, constraints, A in [lo, hi] (COBYLA) -------------- */

typedef struct {
    cu_adapt_ws *w;
    const ptset *S;
    const int *act;
    int nact;
    double lo, hi, fscale;
    nlopt_opt opt;
    cu_status st;
    cu_error *err;
    int have;
    double best_A, best_J;
    double A0, x0; /* the start: its vent exactly, and COBYLA's coordinate of it */
} refine_ctx;

/* The refinement's stopping tolerance on the vent, a fraction of the range: xtol, or for figures
 * their coarser resolution (opts.refine_res). */
static double refine_xtol(const cu_adapt_ws *w)
{
    return w->opt.refine_res > w->opt.xtol ? w->opt.refine_res : w->opt.xtol;
}

static double refine_obj(unsigned n, const double *x, double *grad, void *data)
{
    (void)n;
    (void)grad;
    (void)data;
    return x[1];
}

static void refine_con(unsigned mc, double *res, unsigned n, const double *x, double *grad, void *data)
{
    (void)n;
    (void)grad;
    refine_ctx *c = data;
    cu_adapt_ws *w = c->w;
    for (unsigned i = 0; i < mc; i++)
        res[i] = VIOLATED;
    if (c->st)
        return;
    /* For figures (opt.refine_res > 0), COBYLA's vent on a grid a quarter of the resolution apart
     * through the start.  COBYLA moves the level t at a fixed vent about as often as it moves the
     * vent, and its vent then differs from one already run in the last digits only: each such
     * step was a run of its own.  The refinement stops at that resolution, so it cannot resolve
     * what the grid merges; the start stays exact (a cached run of the scan), as do the
     * bracket's ends (clamped).  A table's settings keep exact vents (refine_res 0). */
    double q = w->opt.refine_res > 0 ? 0.25 * refine_xtol(w) : 0.0, range = w->a_max - w->a_min;
    double A = q > 0 ? c->A0 + round((x[0] - c->x0) / q) * q * range : w->a_min + x[0] * range;
    if (A < c->lo)
        A = c->lo;
    if (A > c->hi)
        A = c->hi;
    int feas = 1;
    double J = -INFINITY;
    double H = w->base.cushion.height_m;
    for (int i = 0; i < c->nact; i++) {
        int k = c->act[i];
        cu_adapt_eval e;
        c->st = cu_adapt_evaluate(w, A, c->S->m[k], c->S->v[k], CU_ADAPT_INNER, &e, c->err);
        if (c->st) {
            nlopt_force_stop(c->opt);
            return;
        }
        double F = isfinite(e.clip_force_N) ? e.clip_force_N : 10.0 * c->fscale;
        res[i] = F / c->fscale - x[1];
        res[c->nact + i] = e.clear_ok ? (w->lim.clearance_margin_m - e.clearance_m) / H : VIOLATED;
        double alim = w->lim.accel_limit_g;
        res[2 * c->nact + i] = !isfinite(alim) ? -VIOLATED : isfinite(accel_of(&e)) ? (accel_of(&e) - alim) / alim : VIOLATED;
        if (w->can_tip)
            res[3 * c->nact + i] = e.tip_ok ? w->lim.stability_margin - e.stability_margin : VIOLATED;
        if (!eval_all_ok(&e))
            feas = 0;
        if (F > J)
            J = F;
    }
    /* COBYLA returns the last point it evaluated, not the best: keep the best feasible here. */
    if (feas && (!c->have || J < c->best_J || (J == c->best_J && A < c->best_A))) {
        c->have = 1;
        c->best_A = A;
        c->best_J = J;
    }
}

/* Refine the discrete problem over S inside [lo, hi] starting from A0 (value J0).  On return
 * *A, *J is the best point, never worse than (A0, J0), feasible for all of S. */
static cu_status refine(cu_adapt_ws *w, ptset *S, double lo, double hi, double A0, double J0, double *A,
                        double *J, cu_error *err)
{
    *A = A0;
    *J = J0;
    double range = w->a_max - w->a_min;
    if (!(hi > lo) || !(range > 0) || !(J0 > 0) || !isfinite(J0))
        return CU_OK;
    int *act = malloc(S->n * sizeof *act);
    int *in = calloc(S->n, sizeof *in);
    if (!act || !in) {
        free(act);
        free(in);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (refinement)");
    }
    cu_status st = CU_OK;
    int nact = 0;
    for (int k = 0; k < S->n; k++) {
        cu_adapt_eval e;
        if ((st = cu_adapt_evaluate(w, A0, S->m[k], S->v[k], CU_ADAPT_INNER, &e, err)))
            goto out;
        if (!S->accel_only[k] && e.clip_force_N >= (1.0 - ACTIVE_SLACK) * J0) {
            act[nact++] = k;
            in[k] = 1;
        }
    }
    for (int pass = 0; pass < 4 && nact > 0; pass++) {
        refine_ctx c = {w, S, act, nact, lo, hi, J0, NULL, CU_OK, err, 0, 0.0, 0.0, A0, 0.0};
        unsigned mc = (unsigned)nact * (w->can_tip ? 4u : 3u);
        nlopt_opt opt = nlopt_create(NLOPT_LN_COBYLA, 2);
        if (!opt) {
            st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (NLopt)");
            goto out;
        }
        c.opt = opt;
        double lb[2] = {(lo - w->a_min) / range, 0.0}, ub[2] = {(hi - w->a_min) / range, 100.0};
        double x[2] = {(A0 - w->a_min) / range, 1.0};
        c.x0 = x[0];
        if (x[0] < lb[0])
            x[0] = lb[0];
        if (x[0] > ub[0])
            x[0] = ub[0];
        double step[2] = {0.25 * (ub[0] - lb[0]), 0.05};
        double xtol[2] = {refine_xtol(w), 1e-6};
        double *tol = calloc(mc, sizeof *tol);
        if (!tol) {
            nlopt_destroy(opt);
            st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (NLopt)");
            goto out;
        }
        nlopt_set_lower_bounds(opt, lb);
        nlopt_set_upper_bounds(opt, ub);
        nlopt_set_min_objective(opt, refine_obj, NULL);
        nlopt_add_inequality_mconstraint(opt, mc, refine_con, &c, tol);
        nlopt_set_xtol_abs(opt, xtol);
        nlopt_set_initial_step(opt, step);
        nlopt_set_maxeval(opt, w->opt.local_maxeval);
        double fx;
        nlopt_optimize(opt, x, &fx); /* its return value is not trusted: see refine_con */
        nlopt_destroy(opt);
        free(tol);
        if ((st = c.st))
            goto out;
        if (!c.have)
            break;
        /* re-check the best point against every sample, not only the active ones */
        int ok;
        double Jf, af;
        if ((st = all_feasible(w, c.best_A, S, &ok, &Jf, &af, NULL, err)))
            goto out;
        if (!ok || !accel_within(w, af))
            break; /* feasible for the active set only: keep the bracket point */
        if (Jf > c.best_J) {
            /* another sample governs there: make it active and refine again */
            int added = 0;
            for (int k = 0; k < S->n; k++) {
                cu_adapt_eval e;
                if ((st = cu_adapt_evaluate(w, c.best_A, S->m[k], S->v[k], CU_ADAPT_INNER, &e, err)))
                    goto out;
                if (!in[k] && !S->accel_only[k] && e.clip_force_N > c.best_J) {
                    act[nact++] = k;
                    in[k] = 1;
                    added = 1;
                }
            }
            if (Jf < *J || (Jf == *J && c.best_A < *A)) {
                *A = c.best_A;
                *J = Jf;
            }
            if (!added)
                break;
            continue;
        }
        if (Jf < *J || (Jf == *J && c.best_A < *A)) {
            *A = c.best_A;
            *J = Jf;
        }
        break;
    }
out:
    free(act);
    free(in);
    return st;
}

/* ---- the discrete problem: min over A of max over S, A in the safe interval --------------- */

typedef struct {
    int feasible;
    double A, J, A_ub;
    cu_adapt_gov gov;
    int violated; /* CU_VIOL_* at A when infeasible */
    /* where the safe interval ends: the first failing vent area and the sample that failed */
    int fail_found;
    double fail_A, fail_m, fail_v;
} dsol;

/* The criteria the front sample of S (the one that failed last) violates at A. */
static cu_status front_violation(cu_adapt_ws *w, double A, const ptset *S, int *bits, cu_error *err)
{
    cu_adapt_eval e;
    cu_status st = cu_adapt_evaluate(w, A, S->m[S->order[0]], S->v[S->order[0]], CU_ADAPT_INNER, &e, err);
    *bits = st ? 0 : viol_bits(&e);
    if (!st && !*bits)
        *bits = CU_VIOL_GROUND;
    return st;
}

/* Candidates of the scan: vent, worst force over S, worst acceleration over S. */
typedef struct {
    double A, J, amax;
} cand;

static cu_status discrete_solve(cu_adapt_ws *w, ptset *S, dsol *out, cu_error *err)
{
    int N = w->opt.scan_points;
    double range = w->a_max - w->a_min;
    cu_status st;
    memset(out, 0, sizeof *out);
    if (!(range > 0)) {
        int ok;
        double J = NAN, am = NAN;
        cu_adapt_gov kind = CU_GOV_GROUND;
        if ((st = all_feasible(w, w->a_min, S, &ok, &J, &am, &kind, err)))
            return st;
        out->A = out->A_ub = w->a_min;
        out->feasible = ok && accel_within(w, am);
        out->J = ok ? J : NAN;
        out->gov = out->feasible ? CU_GOV_OPEN : CU_GOV_INFEASIBLE;
        if (!ok)
            return front_violation(w, w->a_min, S, &out->violated, err);
        out->violated = out->feasible ? 0 : CU_VIOL_ACCEL;
        return CU_OK;
    }
    cand *c = malloc((N + 1) * sizeof *c);
    if (!c)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (scan)");
    int nc = 0, fail = -1;
    cu_adapt_gov kind = CU_GOV_GROUND;
    /* Coarse scan upwards from A_min; the first vent that fails an upper-bound constraint
     * (clearance, tip-over) ends the safe interval.  The acceleration limit does not end it: a
     * stiffer vent is usually the harder one, so it cuts candidates instead (from below). */
    for (int i = 0; i < N; i++) {
        double A = i == N - 1 ? w->a_max : w->a_min + range * i / (N - 1);
        int ok;
        double J, am;
        if ((st = all_feasible(w, A, S, &ok, &J, &am, &kind, err)))
            goto out;
        if (!ok) {
            fail = i;
            out->fail_found = 1;
            out->fail_A = A;
            out->fail_m = S->m[S->order[0]]; /* all_feasible moved the failing sample to the front */
            out->fail_v = S->v[S->order[0]];
            break;
        }
        c[nc++] = (cand){A, J, am};
    }
    if (fail == 0) {
        out->feasible = 0;
        out->A = out->A_ub = w->a_min;
        out->J = NAN;
        out->gov = CU_GOV_INFEASIBLE;
        st = front_violation(w, w->a_min, S, &out->violated, err);
        goto out;
    }
    out->feasible = 1;
    cu_adapt_gov bound_kind = CU_GOV_OPEN;
    out->A_ub = w->a_max;
    if (fail > 0) {
        /* bisect the boundary; lo stays feasible */
        double lo = c[nc - 1].A, hi = out->fail_A;
        bound_kind = kind;
        for (int k = 0; k < w->opt.bisect_steps && hi - lo > 0.5 * w->opt.xtol * range; k++) {
            double mid = 0.5 * (lo + hi);
            int ok;
            double J;
            cu_adapt_gov kk = kind;
            if ((st = all_feasible(w, mid, S, &ok, &J, NULL, &kk, err)))
                goto out;
            if (ok) {
                lo = mid;
            } else {
                hi = mid;
                bound_kind = kk;
                out->fail_A = mid;
                out->fail_m = S->m[S->order[0]];
                out->fail_v = S->v[S->order[0]];
            }
        }
        out->A_ub = lo;
        /* The actuator may open up to its tolerance more than set: the setting must stay that
         * far below the boundary.  The candidates are cut there, the cut itself is one. */
        double top = lo - w->opt.actuator_tol_m2;
        while (nc > 0 && c[nc - 1].A > top)
            nc--;
        if (top < w->a_min) {
            out->feasible = 0;
            out->A = w->a_min;
            out->J = NAN;
            out->gov = CU_GOV_INFEASIBLE;
            out->violated = bound_kind == CU_GOV_TIP ? CU_VIOL_TIP : bound_kind == CU_GOV_CLEARANCE ? CU_VIOL_CLEARANCE
                                                                                                     : CU_VIOL_GROUND;
            st = CU_OK;
            goto out;
        }
        if (nc == 0 || top > c[nc - 1].A) {
            int ok;
            double J, am;
            cu_adapt_gov kk = kind;
            if ((st = all_feasible(w, top, S, &ok, &J, &am, &kk, err)))
                goto out;
            if (ok)
                c[nc++] = (cand){top, J, am};
        }
    }
    if (nc < 1) {
        st = cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "adaptation: empty scan");
        goto out;
    }
    /* The best candidates among those within the acceleration limit: discrete local minima, best
     * first; refine the two best.  None within the limit: infeasible, and the least-bad vent is
     * the one with the lowest worst-case acceleration. */
    int best = -1;
    for (int j = 0; j < nc; j++)
        if (accel_within(w, c[j].amax) && (best < 0 || c[j].J < c[best].J))
            best = j;
    if (best < 0) {
        int lb = 0;
        for (int j = 1; j < nc; j++)
            if (c[j].amax < c[lb].amax)
                lb = j;
        out->feasible = 0;
        out->A = c[lb].A;
        out->J = c[lb].J;
        out->gov = CU_GOV_INFEASIBLE;
        out->violated = CU_VIOL_ACCEL;
        st = CU_OK;
        goto out;
    }
#define CJ(j) (accel_within(w, c[j].amax) ? c[j].J : INFINITY)
    int second = -1;
    for (int j = 0; j < nc; j++) {
        if (j == best || !accel_within(w, c[j].amax))
            continue;
        int lm = (j == 0 || CJ(j) <= CJ(j - 1)) && (j == nc - 1 || CJ(j) <= CJ(j + 1));
        if (lm && (second < 0 || c[j].J < c[second].J))
            second = j;
    }
#undef CJ
    double A = c[best].A, J = c[best].J;
    int picks[2] = {best, second};
    for (int q = 0; q < 2; q++) {
        int j = picks[q];
        if (j < 0)
            continue;
        double lo = j > 0 ? c[j - 1].A : c[j].A, hi = j < nc - 1 ? c[j + 1].A : c[j].A;
        double Ar, Jr;
        if ((st = refine(w, S, lo, hi, c[j].A, c[j].J, &Ar, &Jr, err)))
            goto out;
        /* a refinement must beat the scan by more than the loops' own noise: otherwise the
         * simpler answer (a scan vent, the boundary, fully open) stands */
        if (Jr < J * (1.0 - REFINE_GAIN * w->opt.inner_rtol)) {
            A = Ar;
            J = Jr;
        }
    }
    out->A = A;
    out->J = J;
    double tol = w->opt.xtol * range;
    if (fail > 0 && A >= out->A_ub - w->opt.actuator_tol_m2 - 2.0 * tol)
        out->gov = bound_kind;
    else if (A >= w->a_max - tol)
        out->gov = CU_GOV_OPEN;
    else if (A <= w->a_min + tol)
        out->gov = CU_GOV_CLOSED;
    else
        out->gov = CU_GOV_OBJECTIVE;
    st = CU_OK;
out:
    free(c);
    return st;
}

/* The constraints are checked at the vent area plus the actuator tolerance. */
static double con_area(const cu_adapt_ws *w, double A)
{
    double Ac = A + w->opt.actuator_tol_m2;
    return Ac < w->a_max ? Ac : w->a_max;
}

/* The criteria violated at the scene's settings, error bars included (CU_VIOL_* bits; 0: safe).
 * A run that did not finish or whose check run ended differently cannot show a constraint holds:
 * it counts as violating the criteria asked for. */
static int final_viol(const cu_adapt_ws *w, const cu_adapt_eval *e, int check_clear, int check_tip, int check_accel)
{
    int v = 0;
    int bad_run = e->status != CU_OK || !e->consistent;
    if (check_clear && (bad_run || e->ground_contact))
        v |= CU_VIOL_GROUND;
    else if (check_clear && !(e->clearance_m - e->err_clearance_m >= w->lim.clearance_margin_m))
        v |= CU_VIOL_CLEARANCE;
    if (check_tip && w->can_tip && (bad_run || !(e->stability_margin - e->err_stability >= w->lim.stability_margin)))
        v |= CU_VIOL_TIP;
    if (check_accel && isfinite(w->lim.accel_limit_g) &&
        (bad_run || !(e->clip_accel_g + e->err_accel_g <= w->lim.accel_limit_g)))
        v |= CU_VIOL_ACCEL;
    return v;
}



/* ---- Eq. 2 ------------------------------------------------------------------------------- */

cu_status cu_adapt_optimal(cu_adapt_ws *w, double m, double v, cu_adapt_optimum *r, cu_error *err)
{
    memset(r, 0, sizeof *r);
    long s0 = w->sims;
    ptset S;
    memset(&S, 0, sizeof S);
    if (ptset_add(&S, m, v, 0) < 0)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    dsol d;
    cu_status st = discrete_solve(w, &S, &d, err);
    ptset_free(&S);
    if (st)
        return st;
    double A = d.A;
    if ((st = cu_adapt_evaluate(w, A, m, v, CU_ADAPT_INNER, &r->at, err)))
        return st;
    if (w->opt.final_check) {
        double range = w->a_max - w->a_min, step = BACKOFF_STEP * range;
        for (int k = 0;; k++) {
            if ((st = cu_adapt_evaluate(w, A, m, v, CU_ADAPT_FINAL, &r->final, err)) ||
                (st = cu_adapt_evaluate(w, con_area(w, A), m, v, CU_ADAPT_FINAL, &r->final_con, err)))
                return st;
            int v = final_viol(w, &r->final_con, 1, 1, 0) | final_viol(w, &r->final, 0, 0, 1);
            r->final_safe = v == 0;
            r->violated = d.feasible ? v : d.violated;
            /* clearance and tip-over are kept by less vent, the acceleration limit by more; both
             * at once cannot be mended by moving */
            int down = v & ~CU_VIOL_ACCEL, up = v & CU_VIOL_ACCEL;
            if (!d.feasible || r->final_safe || (down && up) || k >= BACKOFF_TRIES || (down && A <= w->a_min) ||
                (up && A >= w->a_max))
                break;
            A = down ? fmax(w->a_min, A - step) : fmin(w->a_max, A + step);
            step *= BACKOFF_GROWTH;
            r->backoffs = k + 1;
            if ((st = cu_adapt_evaluate(w, A, m, v, CU_ADAPT_INNER, &r->at, err)))
                return st;
        }
    }
    r->area_m2 = A;
    r->opening = cu_adapt_opening(&w->base.cushion, A);
    r->feasible = d.feasible && (!w->opt.final_check || r->final_safe);
    if (!w->opt.final_check)
        r->violated = d.feasible ? 0 : d.violated;
    r->governing = d.gov;
    r->bound_m2 = d.A_ub;
    r->sims = w->sims - s0;
    return CU_OK;
}

/* ---- the inner problem: worst case over a box at a fixed vent area ------------------------ */

enum { Q_FORCE = 0, Q_ACCEL, Q_CLEAR, Q_TIP, Q_COUNT };

typedef struct {
    cu_adapt_eval *e;
    int n, cap;
} evlist;

static int evlist_push(evlist *l, const cu_adapt_eval *e)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 64;
        cu_adapt_eval *ne = realloc(l->e, cap * sizeof *ne);
        if (!ne)
            return -1;
        l->e = ne;
        l->cap = cap;
    }
    l->e[l->n++] = *e;
    return 0;
}

/* Badness of a point for quantity q (larger = worse).  A failed run is the worst outcome for
 * the constraints and irrelevant for the force and acceleration (it is infeasible anyway). */
static double badness(const cu_adapt_eval *e, int q)
{
    const double big = 1e3;
    switch (q) {
    case Q_FORCE:
        return e->status == CU_OK && isfinite(e->clip_force_N) ? e->clip_force_N : -big;
    case Q_ACCEL:
        return e->status == CU_OK && isfinite(e->clip_accel_g) ? e->clip_accel_g : -big;
    case Q_CLEAR:
        return e->status == CU_OK ? -e->clearance_m : big;
    default:
        return e->status == CU_OK && isfinite(e->stability_margin) ? -e->stability_margin : big;
    }
}

typedef struct {
    cu_adapt_ws *w;
    double A;
    const cu_adapt_box *b;
    int q, dm, dv; /* which coordinates are free */
    evlist *list;
    nlopt_opt opt;
    cu_status st;
    cu_error *err;
} inner_ctx;

static double inner_obj(unsigned n, const double *x, double *grad, void *data)
{
    (void)grad;
    inner_ctx *c = data;
    if (c->st)
        return 0.0;
    unsigned i = 0;
    double um = c->dm ? x[i++] : 0.0, uv = c->dv && i < n ? x[i] : 0.0;
    double m = c->b->m_lo + um * (c->b->m_hi - c->b->m_lo);
    double v = c->b->v_lo + uv * (c->b->v_hi - c->b->v_lo);
    if (um >= 1.0)
        m = c->b->m_hi; /* exact box edges, so corners hit the cache */
    if (uv >= 1.0)
        v = c->b->v_hi;
    cu_adapt_eval e;
    c->st = cu_adapt_evaluate(c->w, c->A, m, v, CU_ADAPT_INNER, &e, c->err);
    if (!c->st && evlist_push(c->list, &e))
        c->st = cu_error_set(c->err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (worst-case search)");
    if (c->st) {
        nlopt_force_stop(c->opt);
        return 0.0;
    }
    return badness(&e, c->q);
}

static int worst_index(const evlist *l, int q)
{
    int k = 0;
    for (int i = 1; i < l->n; i++)
        if (badness(&l->e[i], q) > badness(&l->e[k], q))
            k = i;
    return k;
}

/* The worst of the first n x n entries (the grid, row-major by mass); exclude >= 0: skip that
 * grid point and its neighbours.  -1 when nothing is left. */
static int worst_grid_index(const evlist *l, int n, int q, int exclude)
{
    int k = -1;
    for (int i = 0; i < n * n && i < l->n; i++) {
        if (exclude >= 0 && abs(i / n - exclude / n) <= 1 && abs(i % n - exclude % n) <= 1)
            continue;
        if (k < 0 || badness(&l->e[i], q) > badness(&l->e[k], q))
            k = i;
    }
    return k;
}

static void set_worst(cu_adapt_worst *wst, const cu_adapt_eval *e, int q)
{
    wst->mass_kg = e->mass_kg;
    wst->velocity_m_s = e->velocity_m_s;
    wst->end = e->end;
    wst->error = NAN;
    switch (q) {
    case Q_FORCE: wst->value = e->clip_force_N; break;
    case Q_ACCEL: wst->value = e->clip_accel_g; break;
    case Q_CLEAR: wst->value = e->clearance_m; break;
    default: wst->value = e->stability_margin; break;
    }
}

cu_status cu_adapt_worst_case(cu_adapt_ws *w, double A, const cu_adapt_box *b, cu_adapt_robust_result *r,
                              cu_error *err)
{
    int n = w->opt.inner_grid;
    double Ac = con_area(w, A);
    /* [0]: at A (force, acceleration), [1]: at Ac (clearance, stability), [2]: at A over the
     * acceleration box when it is larger than the box (acceleration only) */
    evlist L[3];
    memset(L, 0, sizeof L);
    int two = Ac != A;
    const cu_adapt_box *ab = &r->accel_box;
    int wide = ab->m_hi > 0 && (ab->m_lo < b->m_lo || ab->m_hi > b->m_hi || ab->v_lo < b->v_lo || ab->v_hi > b->v_hi);
    cu_status st = CU_OK;
    r->area_m2 = A;
    r->grid_n = n;
    for (int i = 0; i < n; i++) {
        r->grid_mass_kg[i] = cu_adapt_grid_value(b->m_lo, b->m_hi, i, n);
        r->grid_velocity_m_s[i] = cu_adapt_grid_value(b->v_lo, b->v_hi, i, n);
    }
    for (int pass = 0; pass <= two; pass++)
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                cu_adapt_eval e;
                if ((st = cu_adapt_evaluate(w, pass ? Ac : A, r->grid_mass_kg[i], r->grid_velocity_m_s[j],
                                            CU_ADAPT_INNER, &e, err)))
                    goto out;
                if (evlist_push(&L[pass], &e) || (!two && evlist_push(&L[1], &e))) {
                    st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (worst-case search)");
                    goto out;
                }
                if (!pass) {
                    r->grid_force_N[i][j] = e.clip_force_N;
                    r->grid_accel_g[i][j] = e.clip_accel_g;
                }
                if (pass == two) {
                    r->grid_clearance_m[i][j] = e.clearance_m;
                    r->grid_stability[i][j] = e.stability_margin;
                }
            }
    for (int i = 0; wide && i < n; i++)
        for (int j = 0; j < n; j++) {
            cu_adapt_eval e;
            double m = cu_adapt_grid_value(ab->m_lo, ab->m_hi, i, n);
            double v = cu_adapt_grid_value(ab->v_lo, ab->v_hi, j, n);
            if ((st = cu_adapt_evaluate(w, A, m, v, CU_ADAPT_INNER, &e, err)))
                goto out;
            if (evlist_push(&L[2], &e)) {
                st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (worst-case search)");
                goto out;
            }
        }
    int dm = b->m_hi > b->m_lo, dv = b->v_hi > b->v_lo, dim = dm + dv;
    for (int q = 0; q < Q_COUNT && dim > 0; q++) {
        if (q == Q_TIP && !w->can_tip)
            continue;
        int li = q >= Q_CLEAR;
        evlist *l = &L[q == Q_ACCEL && wide ? 2 : li];
        const cu_adapt_box *sb = q == Q_ACCEL && wide ? ab : b;
        /* Starts: the worst grid point; for the constraints also the worst one not next to it
         * (their landscapes have pockets: a bounce more or less, the sheet reaching the bulkhead). */
        int starts[2], ns = 0;
        starts[ns++] = worst_grid_index(l, n, q, -1);
        if (li && n >= 3) {
            int s2 = worst_grid_index(l, n, q, starts[0]);
            if (s2 >= 0)
                starts[ns++] = s2;
        }
        for (int si = 0; si < ns; si++) {
            const cu_adapt_eval s0 = l->e[starts[si]];
            inner_ctx c = {w, li ? Ac : A, sb, q, dm, dv, l, NULL, CU_OK, err};
            /* BOBYQA needs two variables; one free coordinate is refined by COBYLA (no constraints). */
            nlopt_opt opt = nlopt_create(dim == 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA, (unsigned)dim);
            if (!opt) {
                st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (NLopt)");
                goto out;
            }
            c.opt = opt;
            double x[2], lb[2] = {0, 0}, ub[2] = {1, 1}, step[2];
            int k = 0;
            if (dm) {
                x[k] = (s0.mass_kg - sb->m_lo) / (sb->m_hi - sb->m_lo);
                step[k++] = 0.5 / (n - 1);
            }
            if (dv) {
                x[k] = (s0.velocity_m_s - sb->v_lo) / (sb->v_hi - sb->v_lo);
                step[k++] = 0.5 / (n - 1);
            }
            nlopt_set_lower_bounds(opt, lb);
            nlopt_set_upper_bounds(opt, ub);
            nlopt_set_max_objective(opt, inner_obj, &c);
            nlopt_set_initial_step(opt, step);
            nlopt_set_xtol_rel(opt, 1e-3);
            nlopt_set_maxeval(opt, w->opt.inner_maxeval);
            double fx;
            nlopt_optimize(opt, x, &fx); /* the best point is taken from the evaluations, not from here */
            nlopt_destroy(opt);
            if ((st = c.st))
                goto out;
        }
    }
    set_worst(&r->force, &L[0].e[worst_index(&L[0], Q_FORCE)], Q_FORCE);
    {
        const cu_adapt_eval *ea = &L[0].e[worst_index(&L[0], Q_ACCEL)];
        if (wide && badness(&L[2].e[worst_index(&L[2], Q_ACCEL)], Q_ACCEL) > badness(ea, Q_ACCEL))
            ea = &L[2].e[worst_index(&L[2], Q_ACCEL)];
        set_worst(&r->accel, ea, Q_ACCEL);
    }
    set_worst(&r->clearance, &L[1].e[worst_index(&L[1], Q_CLEAR)], Q_CLEAR);
    if (w->can_tip)
        set_worst(&r->stability, &L[1].e[worst_index(&L[1], Q_TIP)], Q_TIP);
    else {
        memset(&r->stability, 0, sizeof r->stability);
        r->stability.value = r->stability.error = NAN;
        r->stability.mass_kg = r->stability.velocity_m_s = NAN;
        r->stability.end = -1;
    }
out:
    free(L[0].e);
    free(L[1].e);
    free(L[2].e);
    return st;
}

/* ---- Eq. 3 ------------------------------------------------------------------------------- */

static int in_box(const cu_adapt_box *b, double m, double v)
{
    return m >= b->m_lo && m <= b->m_hi && v >= b->v_lo && v <= b->v_hi;
}

static cu_status add_point(ptset *S, double m, double v, int accel_only, int *added, cu_error *err)
{
    int a = ptset_add(S, m, v, accel_only);
    if (a < 0)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    if (a > 0)
        *added = 1;
    return CU_OK;
}

/* Re-evaluate the worst points, and the point where the constraint boundary was found, at the
 * scene's settings with error bars (constraints at the vent plus the actuator tolerance; the
 * acceleration at the vent itself, the stiffer end of what the actuator does).  *viol gets the
 * CU_VIOL_* bits; without final checks the inner-level figures of the search decide. */
static cu_status check_worst(cu_adapt_ws *w, cu_adapt_robust_result *r, int *viol, cu_error *err)
{
    cu_adapt_worst *ws[4] = {&r->force, &r->accel, &r->clearance, &r->stability};
    double Ac = con_area(w, r->area_m2);
    cu_adapt_level lv = w->opt.final_check ? CU_ADAPT_FINAL : CU_ADAPT_INNER;
    *viol = 0;
    for (int q = 0; q < 4; q++) {
        if (q == Q_TIP && !w->can_tip)
            continue;
        cu_adapt_eval e;
        cu_status st = cu_adapt_evaluate(w, q >= Q_CLEAR ? Ac : r->area_m2, ws[q]->mass_kg, ws[q]->velocity_m_s, lv,
                                         &e, err);
        if (st)
            return st;
        if (lv == CU_ADAPT_FINAL) {
            set_worst(ws[q], &e, q);
            ws[q]->error = q == Q_FORCE ? e.err_force_N : q == Q_ACCEL ? e.err_accel_g
                         : q == Q_CLEAR ? e.err_clearance_m : e.err_stability;
            *viol |= final_viol(w, &e, q == Q_CLEAR, q == Q_TIP, q == Q_ACCEL);
        } else {
            int b = viol_bits(&e);
            *viol |= q == Q_ACCEL ? b & CU_VIOL_ACCEL : q == Q_FORCE ? 0 : b & ~CU_VIOL_ACCEL;
        }
    }
    if (r->boundary_found) {
        cu_adapt_eval e;
        cu_status st = cu_adapt_evaluate(w, Ac, r->boundary_mass_kg, r->boundary_velocity_m_s, lv, &e, err);
        if (st)
            return st;
        *viol |= lv == CU_ADAPT_FINAL ? final_viol(w, &e, 1, 1, 0) : viol_bits(&e) & ~CU_VIOL_ACCEL;
    }
    return CU_OK;
}

/* The worst case over the box at A and its check (both cached: a revisit costs nothing). */
static cu_status check_setting(cu_adapt_ws *w, double A, const cu_adapt_box *b, cu_adapt_robust_result *r, int *viol,
                               cu_error *err)
{
    cu_status st = cu_adapt_worst_case(w, A, b, r, err);
    return st ? st : check_worst(w, r, viol, err);
}

/* ---- hook for adapt_uncert.c (parameter uncertainty): the check above, exported ---------- */
cu_status cu_adapt_check_setting(cu_adapt_ws *w, double A, const cu_adapt_box *b, const cu_adapt_box *ab,
                                 cu_adapt_robust_result *r, int *viol, cu_error *err)
{
    memset(r, 0, sizeof *r);
    r->box = *b;
    r->accel_box = ab ? *ab : *b;
    return check_setting(w, A, b, r, viol, err);
}

double cu_adapt_printed_area(const cu_cushion *c, double percent)
{
    double A = c->vent_area_min_m2 + percent / 100.0 * (c->vent_area_max_m2 - c->vent_area_min_m2);
    return fmin(fmax(A, c->vent_area_min_m2), c->vent_area_max_m2);
}

/* The printed setting (section "Rounding toward the safe side" of docs/adaptation.md).  The
 * opening is printed in per cent with as few decimals as possible; the two neighbouring printed
 * values at that resolution are tried, the one on the side of the governing constraint first
 * (less vent when clearance or tip-over bounds it, the nearer one otherwise), and the first whose
 * own worst-case search and check pass becomes the setting.  Neither: one decimal more.  Nothing
 * up to CU_ADAPT_PRINT_DIGITS_MAX decimals: no printable safe setting (printed.ok = 0), the
 * exact setting stays in the table and the area counts as infeasible. */
static cu_status snap_printed(cu_adapt_ws *w, const cu_adapt_box *b, cu_adapt_robust_result *r, cu_error *err)
{
    const cu_cushion *cu = &w->base.cushion;
    double A0 = r->area_m2, pct = 100.0 * cu_adapt_opening(cu, A0);
    cu_adapt_printed *p = &r->printed;
    memset(p, 0, sizeof *p);
    if (!(w->a_max > w->a_min)) {
        p->ok = r->feasible;
        return CU_OK;
    }
    p->digits = 1;
    p->percent = round(pct * 10.0) / 10.0; /* informative only when not ok */
    if (!r->feasible)
        return CU_OK;
    int down_first = r->governing == CU_GOV_GROUND || r->governing == CU_GOV_CLEARANCE || r->governing == CU_GOV_TIP;
    for (int d = 0; d <= CU_ADAPT_PRINT_DIGITS_MAX; d++) {
        double sc = pow(10.0, d), x = pct * sc;
        double lo = floor(x + 1e-9) / sc, hi = ceil(x - 1e-9) / sc;
        double c2[2];
        int n = 0;
        if (lo == hi)
            c2[n++] = lo;
        else if (down_first || pct - lo <= hi - pct) {
            c2[n++] = lo;
            c2[n++] = hi;
        } else {
            c2[n++] = hi;
            c2[n++] = lo;
        }
        for (int k = 0; k < n; k++) {
            if (c2[k] < 0.0 || c2[k] > 100.0)
                continue;
            double A = cu_adapt_printed_area(cu, c2[k]);
            int viol;
            cu_status st = check_setting(w, A, b, r, &viol, err);
            if (st)
                return st;
            if (!viol) {
                r->area_m2 = A;
                r->opening = cu_adapt_opening(cu, A);
                p->ok = 1;
                p->digits = d;
                p->percent = c2[k];
                return CU_OK;
            }
        }
    }
    /* back to the exact setting's worst case (cached) */
    int viol = 0;
    cu_status st = check_setting(w, A0, b, r, &viol, err);
    r->feasible = 0;
    r->governing = CU_GOV_INFEASIBLE;
    r->violated = viol ? viol : CU_VIOL_ACCEL | CU_VIOL_CLEARANCE;
    return st;
}

cu_status cu_adapt_robust(cu_adapt_ws *w, const cu_adapt_box *b, const cu_adapt_box *ab, cu_adapt_robust_result *r,
                          cu_error *err)
{
    memset(r, 0, sizeof *r);
    r->box = *b;
    r->accel_box = ab ? *ab : *b;
    long s0 = w->sims;
    ptset S;
    memset(&S, 0, sizeof S);
    cu_status st = CU_OK;
    int dummy = 0;
    /* start: the 3 x 3 sample of the box (corners, edge midpoints, centre), heaviest and
     * fastest first (the usual worst case: the scan's short-circuit finds violations sooner) */
    double ms[3] = {b->m_lo, 0.5 * (b->m_lo + b->m_hi), b->m_hi};
    double vs[3] = {b->v_lo, 0.5 * (b->v_lo + b->v_hi), b->v_hi};
    for (int i = 2; i >= 0; i--)
        for (int j = 2; j >= 0; j--)
            if ((st = add_point(&S, ms[i], vs[j], 0, &dummy, err)))
                goto out;
    /* the acceleration box's corners, for the acceleration only (the light, fast corner is its
     * usual worst case) */
    const cu_adapt_box *xb = &r->accel_box;
    double xm[2] = {xb->m_lo, xb->m_hi}, xv[2] = {xb->v_lo, xb->v_hi};
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++)
            if (!(xm[i] >= b->m_lo && xm[i] <= b->m_hi && xv[j] >= b->v_lo && xv[j] <= b->v_hi) &&
                (st = add_point(&S, xm[i], xv[j], 1, &dummy, err)))
                goto out;
    dsol d;
    memset(&d, 0, sizeof d);
    for (r->rounds = 1; r->rounds <= w->opt.max_rounds; r->rounds++) {
        if ((st = discrete_solve(w, &S, &d, err)))
            goto out;
        if ((st = cu_adapt_worst_case(w, d.A, b, r, err)))
            goto out;
        if (!d.feasible) {
            r->converged = 1;
            break;
        }
        int added = 0;
        cu_adapt_eval e;
        double Ac = con_area(w, d.A);
        if (r->force.value > d.J * (1.0 + w->opt.ftol_rel))
            if ((st = add_point(&S, r->force.mass_kg, r->force.velocity_m_s, 0, &added, err)))
                goto out;
        /* the acceleration limit is a constraint like the others: a point of the box above it
         * joins the samples */
        if ((st = cu_adapt_evaluate(w, d.A, r->accel.mass_kg, r->accel.velocity_m_s, CU_ADAPT_INNER, &e, err)))
            goto out;
        if (!e.accel_ok && (st = add_point(&S, e.mass_kg, e.velocity_m_s, !in_box(b, e.mass_kg, e.velocity_m_s), &added,
                                           err)))
            goto out;
        if ((st = cu_adapt_evaluate(w, Ac, r->clearance.mass_kg, r->clearance.velocity_m_s, CU_ADAPT_INNER, &e, err)))
            goto out;
        if (!eval_feasible(&e) && (st = add_point(&S, e.mass_kg, e.velocity_m_s, 0, &added, err)))
            goto out;
        if (w->can_tip) {
            if ((st = cu_adapt_evaluate(w, Ac, r->stability.mass_kg, r->stability.velocity_m_s, CU_ADAPT_INNER, &e,
                                        err)))
                goto out;
            if (!eval_feasible(&e) && (st = add_point(&S, e.mass_kg, e.velocity_m_s, 0, &added, err)))
                goto out;
        }
        if (!added) {
            r->converged = 1;
            break;
        }
    }
    if (r->rounds > w->opt.max_rounds)
        r->rounds = w->opt.max_rounds;
    r->feasible = d.feasible;
    r->governing = d.gov;
    r->violated = d.feasible ? 0 : d.violated;
    r->bound_m2 = d.A_ub;
    r->boundary_found = d.fail_found;
    r->boundary_fail_m2 = d.fail_A;
    r->boundary_mass_kg = d.fail_m;
    r->boundary_velocity_m_s = d.fail_v;
    r->samples = S.n;
    {
        /* The check of the setting found (at the scene's settings when final_check): less vent
         * mends clearance and tip-over, more vent the acceleration; both at once cannot be
         * mended by moving the vent. */
        int viol;
        if ((st = check_worst(w, r, &viol, err)))
            goto out;
        double A = r->area_m2, range = w->a_max - w->a_min, step = BACKOFF_STEP * range;
        for (int k = 0; d.feasible && viol && k < BACKOFF_TRIES; k++) {
            int down = viol & ~CU_VIOL_ACCEL, up = viol & CU_VIOL_ACCEL;
            if (down && up)
                break;
            /* the acceleration fails with the vents fully open: a little less vent may still
             * pass (a run that could not be confirmed at the end of the range) -- every try is
             * checked in full, so trying costs safety nothing */
            if (up && A >= w->a_max)
                up = 0, down = 1;
            if (down && A <= w->a_min)
                break;
            A = down ? fmax(w->a_min, A - step) : fmin(w->a_max, A + step);
            step *= BACKOFF_GROWTH;
            r->backoffs = k + 1;
            if ((st = check_setting(w, A, b, r, &viol, err)))
                goto out;
        }
        r->final_safe = viol == 0;
        if (d.feasible && viol) {
            r->feasible = 0;
            r->violated = viol;
        }
        if (!r->feasible && !r->violated)
            r->violated = viol ? viol : CU_VIOL_GROUND;
        if (!r->feasible)
            r->governing = CU_GOV_INFEASIBLE;
    }
    if ((st = snap_printed(w, b, r, err)))
        goto out;
    r->final_safe = r->feasible;
    r->opening = cu_adapt_opening(&w->base.cushion, r->area_m2);
out:
    r->sims = w->sims - s0;
    ptset_free(&S);
    return st;
}

void cu_adapt_scene_at(const cu_scene *base, double A_m2, double m_kg, double v_m_s, cu_scene *s)
{
    if (s != base)
        *s = *base;
    s->impactor.mass_kg = m_kg;
    s->drop_kind = CU_DROP_VELOCITY;
    s->drop_value = s->impact_velocity_m_s = v_m_s;
    s->vent_area_m2 = A_m2;
    s->outputs = 0;
}
