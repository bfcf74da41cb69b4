/* uncert_run.c -- robust, probabilistic and sensitivity statements over the uncertain
 * parameters of a certification (uncert_run.h, docs/uncertainty.md). */
#include "uncert_run.h"
#include "progress.h"

#include "pool.h"
#include "units.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <nlopt.h>

/* One evaluation: the scene at parameter point x, decided as certify decides it. */
typedef struct {
    cu_verdict verdict;                    /* the scene's */
    double reserve[CU_STD_MAX_LIMITS];     /* margin - k error per limit; -inf when not passable */
    cu_verdict check[CU_STD_MAX_LIMITS];
} outcome;

typedef struct {
    const cu_certification *cert;
    const cu_uncert *u;
    const cu_cert_scene *base;
    cu_cert_scene *tmp;                    /* a work scene (large: allocated once per thread) */
    cu_metrics_ws *ws;
    long evals;
} evaluator;

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double check_reserve(const cu_cert_check *ck, double k)
{
    if (!ck->applicable)
        return INFINITY;
    if (ck->verdict == CU_VERDICT_PASS)
        return ck->margin - k * ck->error;
    double r = ck->margin - k * fabs(ck->error);
    /* undefined figure or error: not passable, and worse than any number */
    return isfinite(r) ? fmin(r, 0.0) : -INFINITY;
}

static void outcome_of(const cu_standard *std, const cu_cert_scene *t, outcome *o)
{
    o->verdict = t->verdict;
    double k = std->error_factor.value;
    for (int l = 0; l < std->n_limits; l++) {
        o->check[l] = t->check[l].verdict;
        o->reserve[l] = t->verdict == CU_VERDICT_INCONCLUSIVE && !t->consistent ? -INFINITY
                                                                                 : check_reserve(&t->check[l], k);
        /* a scene that did not finish has no figures: every criterion is unknown */
        if (!t->finished)
            o->reserve[l] = -INFINITY;
    }
}

static void evaluate(evaluator *ev, const double *x, outcome *o)
{
    const cu_standard *std = ev->cert->cs->std;
    cu_cert_scene *t = ev->tmp;
    memset(t, 0, sizeof *t);
    t->index = ev->base->index;
    t->load = ev->base->load;
    t->position = ev->base->position;
    t->impactor = ev->base->impactor;
    snprintf(t->id, sizeof t->id, "%s", ev->base->id);
    t->scene = ev->base->scene;
    /* the nominal run's load factor as the search's guess (the same for every thread: the
     * results do not depend on the schedule) */
    t->tip_lf_hint = ev->base->res.tip.applicable ? ev->base->res.tip.load_factor : NAN;
    for (int i = 0; i < ev->u->n; i++)
        cu_uparam_apply(&ev->u->p[i], &t->scene, x[i]);
    cu_certify_run_scene(std, t, ev->ws);
    outcome_of(std, t, o);
    cu_cert_scene_release(t);
    ev->evals++;
}

/* The nominal point is the certification's own run of the scene when applying the nominal
 * values leaves the scene as it is (a scene whose own value of an absolute parameter differs from
 * the block's nominal, e.g. another friction, is not at that point and is simulated). */
static int nominal_is_base(const cu_uncert *u, const cu_cert_scene *base)
{
    for (int i = 0; i < u->n; i++) {
        const cu_uparam *p = &u->p[i];
        cu_scene s = base->scene;
        cu_uparam_apply(p, &s, p->nominal);
        if (cu_uparam_get(p, &s) != cu_uparam_get(p, &base->scene))
            return 0;
    }
    return 1;
}

static int deciding(const cu_standard *std, int l)
{
    return cu_std_limit_decides(&std->limits[l]);
}

/* ---- robust: grid + local search --------------------------------------------------------- */

typedef struct {
    evaluator *ev;
    int limit;
    cu_unc_scene *out;
} local_ctx;

static void note_point(cu_unc_scene *s, const cu_standard *std, const double *x, int n, const outcome *o)
{
    s->robust_evals++;
    s->robust_fail += o->verdict == CU_VERDICT_FAIL;
    s->robust_inconclusive += o->verdict == CU_VERDICT_INCONCLUSIVE;
    if (o->verdict == CU_VERDICT_FAIL && !s->fail_x_set) {
        /* the first failing point found, for the epistemic rule's reason when no grid node fails */
        memcpy(s->fail_x, x, (size_t)n * sizeof(double));
        s->fail_x_set = 1;
    }
    for (int c = 0; c < s->n_crit; c++) {
        cu_unc_crit *k = &s->crit[c];
        double r = o->reserve[k->limit];
        if (r < k->worst_reserve || (isnan(k->worst_reserve))) {
            k->worst_reserve = r;
            memcpy(k->worst_x, x, (size_t)n * sizeof(double));
            k->worst_verdict = o->check[k->limit];
        }
    }
    (void)std;
}

/* The scene's reserve at a point: that of the criterion governing there (the smallest over the
 * deciding criteria; -inf without a result).  > 0 for every criterion is what a PASS needs. */
static double scene_reserve(const cu_unc_scene *s, const outcome *o)
{
    double r = INFINITY;
    for (int c = 0; c < s->n_crit; c++)
        r = fmin(r, o->reserve[s->crit[c].limit]);
    return isnan(r) ? -INFINITY : r;
}

static double local_obj(const double *x, void *data, int *stop)
{
    local_ctx *c = data;
    outcome o;
    evaluate(c->ev, x, &o);
    note_point(c->out, c->ev->cert->cs->std, x, c->ev->u->n, &o);
    if (c->out->robust_fail > 0)
        *stop = 1; /* a FAIL is proved: searching on cannot change the verdict */
    double r = o.reserve[c->limit];
    /* a point without a result (-inf) is as bad as it gets; one where the criterion does not
     * apply (+inf) passes it, and must not draw the search towards it */
    return isfinite(r) ? r : r > 0 ? 1e30 : -1e30;
}

/* ---- the local search, shared with adapt (uncert_run.h) ----------------------------------- */

typedef struct {
    const cu_uncert *u;
    double lo[CU_UNC_MAX_PARAMS], hi[CU_UNC_MAX_PARAMS];
    cu_unc_local_fn f;
    void *ctx;
    nlopt_opt opt;
    int evals;
} search_ctx;

/* NLopt sees the box scaled to [0, 1]^n: one step size and tolerance fits every parameter */
static double search_obj(unsigned n, const double *z, double *grad, void *data)
{
    (void)grad;
    search_ctx *c = data;
    double x[CU_UNC_MAX_PARAMS];
    for (unsigned i = 0; i < n; i++)
        x[i] = c->lo[i] + z[i] * (c->hi[i] - c->lo[i]);
    int stop = 0;
    double y = c->f(x, c->ctx, &stop);
    c->evals++;
    if (stop)
        nlopt_force_stop(c->opt);
    return isnan(y) ? -1e30 : y;
}

int cu_unc_local_search(const cu_uncert *u, const double *x0, int maxeval, cu_unc_local_fn f, void *ctx)
{
    int n = u->n, L = u->robust_levels > 1 ? u->robust_levels : 2;
    if (n < 1 || maxeval <= 0)
        return 0;
    search_ctx c = {.u = u, .f = f, .ctx = ctx};
    double z[CU_UNC_MAX_PARAMS], zl[CU_UNC_MAX_PARAMS], zu[CU_UNC_MAX_PARAMS], step[CU_UNC_MAX_PARAMS];
    for (int i = 0; i < n; i++) {
        cu_uparam_box(u, i, &c.lo[i], &c.hi[i]);
        z[i] = c.hi[i] > c.lo[i] ? (x0[i] - c.lo[i]) / (c.hi[i] - c.lo[i]) : 0.0;
        z[i] = fmin(fmax(z[i], 0.0), 1.0);
        zl[i] = 0.0;
        zu[i] = 1.0;
        step[i] = 0.5 / (double)(L - 1); /* half a grid cell: the grid's worst point is the start */
    }
    nlopt_opt opt = nlopt_create(n >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA, (unsigned)n);
    if (!opt)
        return 0;
    c.opt = opt;
    nlopt_set_lower_bounds(opt, zl);
    nlopt_set_upper_bounds(opt, zu);
    nlopt_set_min_objective(opt, search_obj, &c);
    nlopt_set_initial_step(opt, step);
    nlopt_set_maxeval(opt, maxeval);
    nlopt_set_xtol_abs1(opt, 1e-4);
    double fz;
    nlopt_optimize(opt, z, &fz); /* every point it visits is f's to record */
    nlopt_destroy(opt);
    return c.evals;
}

/* ---- the epistemic rule ------------------------------------------------------------------- */

/* The grid seen as (epistemic node) x (variable node): parameter i of grid point g is at level
 * (g / L^i) mod L; the epistemic node of g numbers the levels of the epistemic parameters alone
 * (in the order of the block), so that every epistemic node holds the same L^(n - nE) points of
 * the variable parameters. */
static long epistemic_node(const cu_uncert *u, long g)
{
    long e = 0, w = 1;
    for (int i = 0; i < u->n; i++) {
        long lev = g % u->robust_levels;
        g /= u->robust_levels;
        if (u->p[i].epistemic) {
            e += lev * w;
            w *= u->robust_levels;
        }
    }
    return e;
}

/* The epistemic node whose values point x has (every epistemic parameter at one of its levels, to
 * rounding: the local search maps [0, 1] back to the box, so its end is lo + (hi - lo), not always
 * hi to the last bit), or -1.  A failing point off the grid that sits on a node's epistemic
 * values makes that node fail: it is one of the node's variable values. */
static long node_of(const cu_uncert *u, const double *x)
{
    long e = 0, w = 1;
    int L = u->robust_levels;
    for (int i = 0; i < u->n; i++) {
        if (!u->p[i].epistemic)
            continue;
        double lo, hi;
        cu_uparam_box(u, i, &lo, &hi);
        double t = (x[i] - lo) / (hi - lo) * (double)(L - 1);
        long j = lround(t);
        if (!(fabs(t - (double)j) <= 1e-9) || j < 0 || j >= L)
            return -1;
        e += j * w;
        w *= L;
    }
    return e;
}

typedef struct {
    evaluator *ev;
    cu_unc_scene *out;
    const cu_uncert *u;
    double x[CU_UNC_MAX_PARAMS];   /* the full point: the variable parameters held at their worst node */
    int idx[CU_UNC_MAX_PARAMS];    /* reduced parameter j is u->p[idx[j]] */
    int ne;
} epi_ctx;

/* The local search over the epistemic parameters alone: maximise the scene's reserve (minimise
 * its negative) and stop at the first passing point -- one epistemic value that passes is all an
 * INCONCLUSIVE needs. */
static double epi_obj(const double *xe, void *data, int *stop)
{
    epi_ctx *c = data;
    double x[CU_UNC_MAX_PARAMS];
    memcpy(x, c->x, sizeof x);
    for (int j = 0; j < c->ne; j++)
        x[c->idx[j]] = xe[j];
    outcome o;
    evaluate(c->ev, x, &o);
    note_point(c->out, c->ev->cert->cs->std, x, c->u->n, &o);
    c->out->epi_local_evals++;
    if (o.verdict == CU_VERDICT_PASS && !c->out->epi_pass_set) {
        memcpy(c->out->epi_pass_x, x, sizeof x);
        c->out->epi_pass_set = 1;
        c->out->epi_pass_local = 1;
        *stop = 1;
    }
    double r = scene_reserve(c->out, &o);
    return isfinite(r) ? -r : 1e30; /* no result: the least favourable */
}

/* After the whole grid: which epistemic nodes fail (some variable node fails there) and which pass
 * (every variable node passes); when every node fails, a local search over the epistemic
 * parameters from the most favourable node, the variable ones held at their worst node there.
 * gres/gver: the scene's reserve and verdict at every grid point. */
static cu_status epistemic_analysis(evaluator *ev, cu_unc_scene *s, const double *gres, const cu_verdict *gver,
                                    long total)
{
    const cu_uncert *u = ev->u;
    long ne = 1;
    for (int i = 0; i < u->n; i++)
        if (u->p[i].epistemic)
            ne *= u->robust_levels;
    double *emin = malloc((size_t)ne * sizeof *emin);
    long *eworst = malloc((size_t)ne * sizeof *eworst), *efailg = malloc((size_t)ne * sizeof *efailg);
    unsigned char *efail = calloc((size_t)ne, 1), *eother = calloc((size_t)ne, 1);
    if (!emin || !eworst || !efailg || !efail || !eother) {
        free(emin), free(eworst), free(efailg), free(efail), free(eother);
        return CU_ENOMEM;
    }
    for (long e = 0; e < ne; e++) {
        emin[e] = INFINITY;
        eworst[e] = efailg[e] = -1;
    }
    /* per node: the smallest reserve and where (the variable parameters' worst node there), and
     * the worst failing point (the smallest reserve can be an inconclusive run without a result) */
    for (long g = 0; g < total; g++) {
        long e = epistemic_node(u, g);
        efail[e] |= gver[g] == CU_VERDICT_FAIL;
        eother[e] |= gver[g] != CU_VERDICT_PASS; /* fails or is inconclusive */
        if (eworst[e] < 0 || gres[g] < emin[e]) {
            emin[e] = gres[g];
            eworst[e] = g;
        }
        if (gver[g] == CU_VERDICT_FAIL && (efailg[e] < 0 || gres[g] < gres[efailg[e]]))
            efailg[e] = g;
    }
    /* the per-criterion local searches run only while no point fails, so at most one failing
     * point lies off the grid here (fail_x); on a node's epistemic values (a box end, typically)
     * it is a failing variable value of that node */
    long off = s->fail_x_set ? node_of(u, s->fail_x) : -1;
    if (off >= 0) {
        efail[off] = eother[off] = 1;
        emin[off] = -INFINITY; /* it fails: nothing is less favourable */
    }
    /* the most favourable failing-free node (a passing value), the least favourable failing one,
     * and the most favourable of all (the local search's start); ties by node order */
    long pass = -1, clean = -1, fail = -1, best = -1;
    s->epi_nodes = ne;
    s->epi_nodes_failing = 0;
    for (long e = 0; e < ne; e++) {
        s->epi_nodes_failing += efail[e];
        if (!eother[e] && (pass < 0 || emin[e] > emin[pass]))
            pass = e;
        if (!efail[e] && (clean < 0 || emin[e] > emin[clean]))
            clean = e;
        if (efail[e] && (fail < 0 || emin[e] < emin[fail]))
            fail = e;
        if (best < 0 || emin[e] > emin[best])
            best = e;
    }
    double x[CU_UNC_MAX_PARAMS];
    if (fail >= 0) {
        if (efailg[fail] < 0) /* the node's failing point is the off-grid one */
            memcpy(x, s->fail_x, sizeof x);
        else
            cu_uncert_grid_point(u, efailg[fail], x);
        memcpy(s->epi_fail_x, x, sizeof x);
        s->epi_fail_set = 1;
    }
    if (pass >= 0 || clean >= 0) {
        /* a node where no variable value fails: one that passes everywhere when there is one */
        cu_uncert_grid_point(u, eworst[pass >= 0 ? pass : clean], x);
        memcpy(s->epi_pass_x, x, sizeof x);
        s->epi_pass_set = 1;
        s->epi_pass_clean_only = pass < 0; /* no failure there, but some point inconclusive */
    }
    long start = eworst[best];
    free(emin), free(eworst), free(efailg), free(efail), free(eother);
    if (s->epi_nodes_failing < ne || u->robust_local_evals <= 0 || start < 0)
        return CU_OK;

    /* every epistemic node fails somewhere: is there an epistemic value between the nodes where
     * the scene passes?  The reduced problem has the epistemic parameters alone. */
    cu_uncert *ru = calloc(1, sizeof *ru);
    if (!ru)
        return CU_ENOMEM;
    epi_ctx c = {.ev = ev, .out = s, .u = u};
    cu_uncert_grid_point(u, start, c.x);
    double x0[CU_UNC_MAX_PARAMS];
    ru->robust_levels = u->robust_levels;
    ru->robust_tail = u->robust_tail;
    for (int i = 0; i < u->n; i++)
        if (u->p[i].epistemic) {
            ru->p[c.ne] = u->p[i];
            x0[c.ne] = c.x[i];
            c.idx[c.ne++] = i;
        }
    ru->n = c.ne;
    cu_unc_local_search(ru, x0, u->robust_local_evals, epi_obj, &c);
    free(ru);
    return CU_OK;
}

static int has_epistemic(const cu_uncert *u)
{
    for (int i = 0; i < u->n; i++)
        if (u->p[i].epistemic)
            return 1;
    return 0;
}

static cu_status robust_search(evaluator *ev, cu_unc_scene *s)
{
    const cu_uncert *u = ev->u;
    int n = u->n, L = u->robust_levels;
    /* With an epistemic parameter a failing point does not end the search: whether the scene
     * fails for every value the epistemic parameters may have needs the whole grid (the cost
     * rises only for a scene that fails somewhere; one that does not runs the whole grid anyway). */
    int epi = has_epistemic(u);
    double x[CU_UNC_MAX_PARAMS];
    long total = 1;
    for (int i = 0; i < n; i++)
        total *= L;
    double *gres = NULL;
    cu_verdict *gver = NULL;
    if (epi) {
        gres = malloc((size_t)total * sizeof *gres);
        gver = malloc((size_t)total * sizeof *gver);
        if (!gres || !gver) {
            free(gres), free(gver);
            return CU_ENOMEM;
        }
    }
    /* the nominal point is part of the box and of the search; the certification has run it */
    for (int i = 0; i < n; i++)
        x[i] = u->p[i].nominal;
    outcome o;
    if (nominal_is_base(u, ev->base)) {
        outcome_of(ev->cert->cs->std, ev->base, &o);
        s->nominal_reused = 1;
    } else {
        evaluate(ev, x, &o);
    }
    note_point(s, ev->cert->cs->std, x, n, &o);
    /* Without an epistemic parameter a FAIL needs one point of the box that fails, and no later
     * point can undo it: the search stops at the first (the worst reserves are then those found
     * up to there). */
    for (long g = 0; g < total && (epi || s->robust_fail == 0); g++) {
        cu_uncert_grid_point(u, g, x);
        evaluate(ev, x, &o);
        note_point(s, ev->cert->cs->std, x, n, &o);
        if (epi) {
            gres[g] = scene_reserve(s, &o);
            gver[g] = o.verdict;
        }
    }
    /* the local searches hunt for a failing point: once one is known they cannot change the
     * verdict (without epistemic parameters) or the epistemic rule's grid condition (with them) */
    for (int c = 0; u->robust_local_evals > 0 && c < s->n_crit && s->robust_fail == 0; c++) {
        cu_unc_crit *k = &s->crit[c];
        if (!isfinite(k->worst_reserve) && k->worst_reserve < 0)
            continue; /* already no result somewhere: the verdict cannot become better */
        if (isinf(k->worst_reserve))
            continue; /* never applicable */
        local_ctx lc = {.ev = ev, .limit = k->limit, .out = s};
        double x0[CU_UNC_MAX_PARAMS];
        memcpy(x0, k->worst_x, sizeof x0); /* note_point moves worst_x while the search runs */
        cu_unc_local_search(u, x0, u->robust_local_evals, local_obj, &lc); /* note_point records each point */
    }
    /* always with epistemic parameters: a Monte Carlo sample may still find a failing point, and
     * the verdict then needs to know the grid's passing epistemic values (no simulation is run
     * here unless every epistemic node fails, which needs a failing point) */
    cu_status st = CU_OK;
    if (epi)
        st = epistemic_analysis(ev, s, gres, gver, total);
    free(gres), free(gver);
    return st;
}

/* ---- one scene ---------------------------------------------------------------------------- */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double sorted_quantile(const double *v, size_t n, double q)
{
    if (n == 0)
        return NAN;
    double pos = q * (double)(n - 1);
    size_t i = (size_t)floor(pos);
    if (i + 1 >= n)
        return v[n - 1];
    return v[i] + (pos - (double)i) * (v[i + 1] - v[i]);
}

static int in_box(const cu_uncert *u, const double *x)
{
    for (int i = 0; i < u->n; i++) {
        double lo, hi;
        cu_uparam_box(u, i, &lo, &hi);
        if (x[i] < lo || x[i] > hi)
            return 0;
    }
    return 1;
}

/* The epistemic parameters' values at point x, in the block's order: "1.53" for one, "(1.53, 0.6)"
 * for several (the reason names the keys once). */
static int epi_values(const cu_uncert *u, const double *x, char *buf, size_t size)
{
    int o = 0, m = 0;
    for (int i = 0; i < u->n; i++)
        m += u->p[i].epistemic;
    if (m > 1)
        o += snprintf(buf + o, size - (size_t)o, "(");
    for (int i = 0, j = 0; i < u->n && o >= 0 && (size_t)o < size; i++)
        if (u->p[i].epistemic)
            o += snprintf(buf + o, size - (size_t)o, "%s%.4g", j++ ? ", " : "", x[i]);
    if (m > 1 && o >= 0 && (size_t)o < size)
        o += snprintf(buf + o, size - (size_t)o, ")");
    return o;
}

/* The robust verdict of a scene with a failing point and epistemic parameters (the rule in
 * uncert_run.h).  FAIL needs: every epistemic grid node fails and the local search found no
 * passing epistemic value; anything else is INCONCLUSIVE with a failing and a passing value. */
static void epistemic_verdict(const cu_uncert *u, cu_unc_scene *s)
{
    char keys[400] = "", fv[160] = "", pv[160] = "";
    int m = 0;
    for (int i = 0; i < u->n; i++)
        if (u->p[i].epistemic) {
            size_t l = strlen(keys);
            snprintf(keys + l, sizeof keys - l, "%s%s", m++ ? ", " : "", u->p[i].key);
        }
    s->robust_epistemic = 1;
    long points = s->robust_evals + s->nominal_reused + s->mc_fail_in_box;
    if (!s->epi_pass_set) {
        s->robust = CU_VERDICT_FAIL;
        epi_values(u, s->epi_fail_set ? s->epi_fail_x : s->fail_x, fv, sizeof fv);
        if (u->robust_local_evals > 0)
            snprintf(s->robust_reason, sizeof s->robust_reason,
                     "fails for every value of the epistemic %s tried: at each of %s %ld grid values some point "
                     "fails (worst at %s), and a local search over %s from the most favourable one found no passing "
                     "point in %ld runs (%ld of %ld evaluated points fail)",
                     keys, m > 1 ? "their" : "its", s->epi_nodes, fv, m > 1 ? "them" : "it", s->epi_local_evals,
                     s->robust_fail, points);
        else
            snprintf(s->robust_reason, sizeof s->robust_reason,
                     "fails for every value of the epistemic %s tried: at each of %s %ld grid values some point "
                     "fails (worst at %s; no local search: local_evaluations 0) (%ld of %ld evaluated points fail)",
                     keys, m > 1 ? "their" : "its", s->epi_nodes, fv, s->robust_fail, points);
        return;
    }
    s->robust = CU_VERDICT_INCONCLUSIVE;
    epi_values(u, s->epi_fail_set ? s->epi_fail_x : s->fail_x, fv, sizeof fv);
    epi_values(u, s->epi_pass_x, pv, sizeof pv);
    const char *how = s->epi_pass_local ? " (found by the local search, the variable parameters at their worst grid "
                                          "node)"
                      : s->epi_pass_clean_only ? " (no point fails there, some are inconclusive)"
                                               : " (every grid point of the variable parameters passes there)";
    /* a calibrated value is decided by better data; an assumed or measured one by knowing it better */
    int from_data = 1;
    for (int i = 0; i < u->n; i++)
        from_data &= !u->p[i].epistemic || u->p[i].prov == CU_UPROV_CALIBRATED;
    snprintf(s->robust_reason, sizeof s->robust_reason,
             "the epistemic %s %s at %s, %s at %s%s: %s (%ld of %ld evaluated points fail; %ld of %ld epistemic "
             "grid values fail)",
             keys, m > 1 ? "fail" : "fails", fv,
             s->epi_pass_clean_only ? (m > 1 ? "do not fail" : "does not fail") : (m > 1 ? "pass" : "passes"), pv, how,
             from_data ? "the data cannot decide" : "what is known cannot decide (a measurement would)",
             s->robust_fail, points, s->epi_nodes_failing, s->epi_nodes);
}

static cu_status run_one(evaluator *ev, cu_unc_scene *s)
{
    const cu_uncert *u = ev->u;
    const cu_standard *std = ev->cert->cs->std;
    const cu_cert_scene *base = ev->base;
    int n = u->n;
    double t0 = cpu_now();
    s->nominal = base->verdict;
    s->n_crit = 0;
    for (int l = 0; l < std->n_limits; l++) {
        if (!deciding(std, l))
            continue;
        cu_unc_crit *k = &s->crit[s->n_crit++];
        memset(k, 0, sizeof *k);
        k->limit = l;
        k->worst_reserve = NAN;
        k->nominal_reserve = check_reserve(&base->check[l], std->error_factor.value);
    }

    /* robust */
    long e0 = ev->evals;
    cu_status rst = robust_search(ev, s);
    if (rst)
        return rst;
    s->robust_evals = ev->evals - e0; /* simulations; the reused nominal point is not one */

    /* sensitivity: one at a time at the 5 % and 95 % quantiles, and central differences */
    e0 = ev->evals;
    double x[CU_UNC_MAX_PARAMS], xn[CU_UNC_MAX_PARAMS];
    for (int i = 0; i < n; i++)
        xn[i] = u->p[i].nominal;
    outcome o, o2;
    for (int i = 0; i < n; i++) {
        double q05 = cu_uparam_quantile(&u->p[i], 0.05), q95 = cu_uparam_quantile(&u->p[i], 0.95);
        memcpy(x, xn, sizeof x);
        x[i] = q05;
        evaluate(ev, x, &o);
        x[i] = q95;
        evaluate(ev, x, &o2);
        double lo, hi;
        cu_uparam_box(u, i, &lo, &hi);
        double h = 1e-3 * (hi - lo);
        double xa = fmax(xn[i] - h, u->p[i].lo), xb = fmin(xn[i] + h, u->p[i].hi);
        outcome da, db;
        x[i] = xa;
        evaluate(ev, x, &da);
        x[i] = xb;
        evaluate(ev, x, &db);
        for (int c = 0; c < s->n_crit; c++) {
            cu_unc_crit *k = &s->crit[c];
            k->x_q05[i] = q05;
            k->x_q95[i] = q95;
            k->tornado_lo[i] = o.reserve[k->limit];
            k->tornado_hi[i] = o2.reserve[k->limit];
            k->deriv[i] = xb > xa ? (db.reserve[k->limit] - da.reserve[k->limit]) / (xb - xa) : NAN;
        }
    }
    s->sens_evals = ev->evals - e0;

    /* Monte Carlo */
    e0 = ev->evals;
    size_t N = (size_t)u->samples;
    double *X = malloc(N * (size_t)n * sizeof(double));
    double *Y = malloc(N * (size_t)(s->n_crit > 0 ? s->n_crit : 1) * sizeof(double));
    double *work = malloc(2 * N * sizeof(double)), *col = malloc(N * sizeof(double)),
           *ycol = malloc(N * sizeof(double));
    if (!X || !Y || !work || !col || !ycol) {
        free(X), free(Y), free(work), free(col), free(ycol);
        return CU_ENOMEM;
    }
    /* Sequential looks for an early FAIL: after 16, 32, 64, ... samples (below the full count)
     * the scene stops when the lower bound of P(fail), at a confidence tightened for the number of
     * looks (Bonferroni), is above the target.  Only FAIL stops early: a PASS always needs every
     * sample, so stopping can turn an outcome into FAIL but never into PASS, and the rate of a
     * wrong PASS is that of the fixed sample.  The looks depend on the sample count alone: the
     * same for any number of threads. */
    int looks = 0;
    for (size_t m = 16; m < N; m *= 2)
        looks++;
    double look_conf = looks > 0 ? 1.0 - (1.0 - u->confidence) / (double)looks : u->confidence;
    size_t next_look = 16;
    s->mc_stopped = 0;
    size_t drawn = 0;
    for (size_t k = 0; k < N; k++) {
        /* the stream is per scene: the same samples for every scene of the matrix would make
         * their errors correlated, which is harmless, but an index offset keeps them apart */
        double *xk = X + k * (size_t)n;
        cu_uncert_sample(u, (uint64_t)base->index * 0x100000000ull + k, xk);
        evaluate(ev, xk, &o);
        int failed = o.verdict != CU_VERDICT_PASS;
        s->mc_fail += failed;
        if (failed && in_box(u, xk)) {
            s->mc_fail_in_box++;
            note_point(s, std, xk, n, &o); /* the worse case wins: it is part of the robust search */
            s->robust_evals--;            /* counted as a Monte Carlo run, reported apart */
        }
        for (int c = 0; c < s->n_crit; c++) {
            cu_unc_crit *kc = &s->crit[c];
            kc->n_fail += o.check[kc->limit] != CU_VERDICT_PASS && o.check[kc->limit] != CU_VERDICT_NA;
            Y[k * (size_t)s->n_crit + (size_t)c] = o.reserve[kc->limit];
        }
        drawn = k + 1;
        if (drawn == next_look && drawn < N) {
            next_look *= 2;
            double lo, hi;
            cu_clopper_pearson(s->mc_fail, (long)drawn, look_conf, &lo, &hi);
            if (lo > u->target_pf) {
                s->mc_stopped = 1;
                break;
            }
        }
    }
    N = drawn;
    s->mc_evals = ev->evals - e0;
    s->mc_samples = (long)N;
    double conf = s->mc_stopped ? look_conf : u->confidence;
    s->mc_confidence = conf;
    cu_clopper_pearson(s->mc_fail, (long)N, conf, &s->pf_lo, &s->pf_hi);
    s->pf = (double)s->mc_fail / (double)N;
    s->outside_box = cu_uncert_outside_box(u);
    for (int c = 0; c < s->n_crit; c++) {
        cu_unc_crit *k = &s->crit[c];
        k->pf = (double)k->n_fail / (double)N;
        cu_clopper_pearson(k->n_fail, (long)N, conf, &k->pf_lo, &k->pf_hi);
        size_t m = 0;
        for (size_t j = 0; j < N; j++) {
            double y = Y[j * (size_t)s->n_crit + (size_t)c];
            if (isfinite(y))
                col[m++] = y;
        }
        for (int q = 0; q < 7; q++)
            k->q[q] = NAN;
        if (m > 0) {
            memcpy(ycol, col, m * sizeof(double));
            qsort(ycol, m, sizeof(double), cmp_double);
            static const double Q[7] = {0.0, 0.01, 0.05, 0.5, 0.95, 0.99, 1.0};
            for (int q = 0; q < 7; q++)
                k->q[q] = sorted_quantile(ycol, m, Q[q]);
            k->hist_lo = ycol[0];
            k->hist_hi = ycol[m - 1];
            double w = (k->hist_hi - k->hist_lo) / CU_UNC_HIST;
            for (size_t j = 0; j < m; j++) {
                int b = w > 0 ? (int)((ycol[j] - k->hist_lo) / w) : 0;
                k->hist[b >= CU_UNC_HIST ? CU_UNC_HIST - 1 : b]++;
            }
        }
        /* Sobol on the samples whose reserve is a number */
        for (int i = 0; i < n; i++) {
            size_t mm = 0;
            for (size_t j = 0; j < N; j++) {
                double y = Y[j * (size_t)s->n_crit + (size_t)c];
                if (isfinite(y)) {
                    col[mm] = X[j * (size_t)n + (size_t)i];
                    ycol[mm] = y;
                    mm++;
                }
            }
            k->sobol[i] = cu_sobol_first_order(col, ycol, mm, work);
        }
    }
    free(X), free(Y), free(work), free(col), free(ycol);

    /* the verdicts */
    s->governing = -1;
    double wmin = INFINITY;
    for (int c = 0; c < s->n_crit; c++)
        if (s->crit[c].worst_reserve < wmin || s->governing < 0) {
            wmin = s->crit[c].worst_reserve;
            s->governing = c;
        }
    if (s->robust_fail > 0 && has_epistemic(u)) {
        epistemic_verdict(u, s);
    } else if (s->robust_fail > 0) {
        s->robust = CU_VERDICT_FAIL;
        snprintf(s->robust_reason, sizeof s->robust_reason,
                 "%ld of %ld evaluated parameter points in the box fail%s (the search stops at the first failing "
                 "point: a FAIL needs one)",
                 s->robust_fail, s->robust_evals + s->nominal_reused + s->mc_fail_in_box,
                 s->mc_fail_in_box ? " (Monte Carlo samples included)" : "");
    } else if (s->robust_inconclusive > 0) {
        s->robust = CU_VERDICT_INCONCLUSIVE;
        snprintf(s->robust_reason, sizeof s->robust_reason,
                 "%ld of %ld evaluated parameter points in the box are inconclusive (the error could cross a limit "
                 "or the run gave no result)",
                 s->robust_inconclusive, s->robust_evals + s->nominal_reused);
    } else {
        s->robust = CU_VERDICT_PASS;
        snprintf(s->robust_reason, sizeof s->robust_reason,
                 "all %ld evaluated parameter points in the box pass (grid of %d levels + local search)",
                 s->robust_evals + s->nominal_reused, u->robust_levels);
    }
    s->pf_upper = s->pf_hi;
    /* the box bound holds only as far as the search found the worst case: samples that contradict
     * it (more failures than the mass outside the box can carry) leave the Monte Carlo bound alone */
    if (s->robust == CU_VERDICT_PASS && s->outside_box < s->pf_upper && s->pf_lo <= s->outside_box)
        s->pf_upper = s->outside_box;
    if (s->pf_upper < u->target_pf) {
        s->prob = CU_VERDICT_PASS;
        /* printed bounds rounded outwards (an upper bound up, a lower one down): what is printed holds */
        snprintf(s->prob_reason, sizeof s->prob_reason, "P(fail) <= %.3g < target %.3g (%ld of %zu samples fail%s)",
                 cu_round_safe(s->pf_upper, 3, 1), u->target_pf, s->mc_fail, N,
                 s->pf_upper < s->pf_hi ? "; bound from the robust box" : "");
    } else if (s->pf_lo > u->target_pf) {
        s->prob = CU_VERDICT_FAIL;
        snprintf(s->prob_reason, sizeof s->prob_reason, "P(fail) >= %.3g > target %.3g (%ld of %zu samples fail%s)",
                 cu_round_safe(s->pf_lo, 3, 0), u->target_pf, s->mc_fail, N,
                 s->mc_stopped ? "; decided early, bound at the confidence of the sequential looks" : "");
    } else {
        s->prob = CU_VERDICT_INCONCLUSIVE;
        snprintf(s->prob_reason, sizeof s->prob_reason,
                 "P(fail) in [%.3g, %.3g] straddles the target %.3g (%ld of %zu samples fail): more samples decide",
                 cu_round_safe(s->pf_lo, 3, 0), cu_round_safe(s->pf_upper, 3, 1), u->target_pf, s->mc_fail, N);
    }
    s->cpu_s = cpu_now() - t0;
    return CU_OK;
}

/* ---- threads ------------------------------------------------------------------------------ */

typedef struct {
    const cu_certification *cert;
    const cu_uncert *u;
    cu_unc_result *res;
    pthread_mutex_t mu;
    long sims;
    const size_t *order;             /* task t runs scene order[t] */
} run_ctx;

/* The scenes whose nominal run took longest first (by its wall time: the solver's CPU time leaves
 * out the tip-over model, which makes an edge scene cost about ten centre scenes); a long scene
 * started last would leave the other threads idle at the end.  Only the order of the work depends
 * on the timing; every scene writes its own slot, so the results do not. */
static void order_by_cost(const cu_certification *cert, size_t *order)
{
    size_t n = cert->n_scenes;
    for (size_t k = 0; k < n; k++) {
        /* insertion sort (a matrix has tens of scenes): descending cost, ties by index */
        size_t i = k, m = k;
        while (m > 0 && cert->scenes[order[m - 1]].wall_s < cert->scenes[i].wall_s) {
            order[m] = order[m - 1];
            m--;
        }
        order[m] = i;
    }
}

static void *ev_init(void *ctx, int *fail)
{
    run_ctx *c = ctx;
    evaluator *ev = calloc(1, sizeof *ev);
    if (ev)
        ev->tmp = calloc(1, sizeof *ev->tmp);
    if (!ev || !ev->tmp) {
        free(ev);
        *fail = 1;
        return NULL;
    }
    ev->cert = c->cert;
    ev->u = c->u;
    ev->ws = cu_metrics_ws_alloc(); /* NULL: the allocating metric variants are used */
    return ev;
}

static int ev_run(void *ctx, void *w, size_t t)
{
    run_ctx *c = ctx;
    evaluator *ev = w;
    size_t i = c->order[t];
    ev->base = &c->cert->scenes[i];
    c->res->sc[i].scene = i;
    int failed = run_one(ev, &c->res->sc[i]) != CU_OK;
    cu_progress_add(c->cert->progress, 1);
    return failed;
}

static void ev_fini(void *ctx, void *w)
{
    run_ctx *c = ctx;
    evaluator *ev = w;
    pthread_mutex_lock(&c->mu);
    c->sims += ev->evals;
    pthread_mutex_unlock(&c->mu);
    cu_metrics_ws_free(ev->ws);
    free(ev->tmp);
    free(ev);
}

static cu_verdict combine(cu_verdict a, cu_verdict b)
{
    if (a == CU_VERDICT_FAIL || b == CU_VERDICT_FAIL)
        return CU_VERDICT_FAIL;
    if (a == CU_VERDICT_INCONCLUSIVE || b == CU_VERDICT_INCONCLUSIVE)
        return CU_VERDICT_INCONCLUSIVE;
    return CU_VERDICT_PASS;
}

cu_status cu_uncert_run(const cu_certification *cert, const cu_uncert *u, int jobs, cu_unc_result *res,
                        cu_error *err)
{
    memset(res, 0, sizeof *res);
    res->u = u;
    res->n = cert->n_scenes;
    res->sc = calloc(res->n ? res->n : 1, sizeof *res->sc);
    if (!res->sc)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    double t0 = wall_now();
    size_t *order = malloc((res->n ? res->n : 1) * sizeof *order);
    if (!order)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    order_by_cost(cert, order);
    run_ctx c = {.cert = cert, .u = u, .res = res, .order = order};
    if (pthread_mutex_init(&c.mu, NULL)) {
        free(order);
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "cannot create a mutex");
    }
    static const cu_pool_fns fns = {ev_init, ev_run, ev_fini};
    cu_progress_begin(cert->progress, "uncertainty", res->n);
    cu_status st = cu_pool_run(res->n, jobs, &fns, &c, NULL, err);
    cu_progress_end(cert->progress);
    pthread_mutex_destroy(&c.mu);
    free(order);
    res->wall_s = wall_now() - t0;
    res->sims = c.sims;
    if (st == CU_EINTERNAL)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory in the uncertainty run");
    if (st)
        return st;
    res->robust = res->prob = CU_VERDICT_PASS;
    for (size_t i = 0; i < res->n; i++) {
        res->robust = combine(res->robust, res->sc[i].robust);
        res->prob = combine(res->prob, res->sc[i].prob);
    }
    return CU_OK;
}

void cu_unc_result_free(cu_unc_result *res)
{
    if (!res)
        return;
    free(res->sc);
    res->sc = NULL;
    res->n = 0;
}

/* ---- JSON ---------------------------------------------------------------------------------- */

static void num_array(cu_json *j, const char *k, const double *v, int n)
{
    if (k)
        cu_json_key(j, k);
    cu_json_begin_array(j);
    for (int i = 0; i < n; i++) {
        if (isfinite(v[i]))
            cu_json_number(j, v[i]);
        else
            cu_json_null(j);
    }
    cu_json_end_array(j);
}

void cu_unc_params_json(cu_json *j, const cu_uncert *u)
{
    cu_json_key(j, "parameters");
    cu_json_begin_array(j);
    for (int i = 0; i < u->n; i++) {
        const cu_uparam *p = &u->p[i];
        double lo, hi;
        cu_uparam_box(u, i, &lo, &hi);
        cu_json_begin_object(j);
        cu_json_kv_string(j, "key", p->key);
        cu_json_kv_string(j, "unit", p->unit);
        cu_json_kv_string(j, "distribution", cu_dist_kind_name(p->dist));
        cu_json_kv_real(j, "mean", p->mean);
        cu_json_kv_real(j, "sd", p->sd);
        cu_json_kv_real(j, "min", p->lo);
        cu_json_kv_real(j, "max", p->hi);
        cu_json_kv_real(j, "nominal", p->nominal);
        cu_json_kv_real(j, "box_min", lo);
        cu_json_kv_real(j, "box_max", hi);
        cu_json_kv_string(j, "provenance", cu_uprov_name(p->prov));
        cu_json_kv_string(j, "nature", cu_uparam_nature_name(p->epistemic));
        cu_json_kv_string(j, "reason", p->reason);
        cu_json_end_object(j);
    }
    cu_json_end_array(j);
}

void cu_unc_result_json(cu_json *j, const cu_unc_result *r, const cu_certification *cert)
{
    const cu_uncert *u = r->u;
    const cu_standard *std = cert->cs->std;
    cu_json_begin_object(j);
    cu_json_kv_string(j, "robust_verdict", cu_verdict_name(r->robust));
    cu_json_kv_string(j, "probabilistic_verdict", cu_verdict_name(r->prob));
    cu_json_kv_real(j, "target_failure_probability", u->target_pf);
    cu_json_kv_real(j, "confidence", u->confidence);
    cu_json_kv_int(j, "samples_per_scene", u->samples);
    cu_json_kv_int(j, "seed", (long)u->seed);
    cu_json_kv_int(j, "robust_levels", u->robust_levels);
    cu_json_kv_int(j, "robust_local_evaluations", u->robust_local_evals);
    cu_json_kv_real(j, "robust_tail", u->robust_tail);
    cu_json_kv_int(j, "simulations", r->sims);
    cu_unc_params_json(j, u);
    if (u->correlated) {
        cu_json_key(j, "correlation");
        cu_json_begin_array(j);
        for (int i = 0; i < u->n; i++)
            num_array(j, NULL, u->corr[i], u->n);
        cu_json_end_array(j);
    }
    cu_json_key(j, "scenes");
    cu_json_begin_array(j);
    for (size_t s = 0; s < r->n; s++) {
        const cu_unc_scene *sc = &r->sc[s];
        cu_json_begin_object(j);
        cu_json_kv_string(j, "id", cert->scenes[sc->scene].id);
        cu_json_kv_string(j, "nominal_verdict", cu_verdict_name(sc->nominal));
        cu_json_kv_string(j, "robust_verdict", cu_verdict_name(sc->robust));
        cu_json_kv_string(j, "robust_reason", sc->robust_reason);
        /* whether the FAIL / INCONCLUSIVE is the epistemic rule's, with the values it rests on */
        cu_json_kv_bool(j, "robust_epistemic_rule", sc->robust_epistemic);
        if (sc->robust_epistemic) {
            if (sc->epi_fail_set || sc->fail_x_set)
                num_array(j, "epistemic_failing_point", sc->epi_fail_set ? sc->epi_fail_x : sc->fail_x, u->n);
            else
                cu_json_kv_null(j, "epistemic_failing_point");
            if (sc->epi_pass_set)
                num_array(j, "epistemic_passing_point", sc->epi_pass_x, u->n);
            else
                cu_json_kv_null(j, "epistemic_passing_point");
            cu_json_kv_int(j, "epistemic_grid_values", sc->epi_nodes);
            cu_json_kv_int(j, "epistemic_grid_values_failing", sc->epi_nodes_failing);
            cu_json_kv_int(j, "epistemic_local_simulations", sc->epi_local_evals);
        }
        cu_json_kv_string(j, "probabilistic_verdict", cu_verdict_name(sc->prob));
        cu_json_kv_string(j, "probabilistic_reason", sc->prob_reason);
        cu_json_kv_real(j, "failure_probability", sc->pf);
        cu_json_kv_real(j, "failure_probability_lower", sc->pf_lo);
        cu_json_kv_real(j, "failure_probability_upper", sc->pf_hi);
        cu_json_kv_real(j, "failure_probability_bound", sc->pf_upper);
        cu_json_kv_real(j, "probability_outside_box", sc->outside_box);
        cu_json_kv_int(j, "failed_samples", sc->mc_fail);
        cu_json_kv_int(j, "samples", sc->mc_samples);
        cu_json_kv_bool(j, "stopped_early", sc->mc_stopped);
        cu_json_kv_real(j, "interval_confidence", sc->mc_confidence);
        cu_json_kv_bool(j, "nominal_reused", sc->nominal_reused);
        cu_json_kv_int(j, "robust_simulations", sc->robust_evals);
        cu_json_kv_int(j, "monte_carlo_simulations", sc->mc_evals);
        cu_json_kv_int(j, "sensitivity_simulations", sc->sens_evals);
        if (sc->governing >= 0)
            cu_json_kv_string(j, "governing", std->limits[sc->crit[sc->governing].limit].id);
        else
            cu_json_kv_null(j, "governing");
        cu_json_key(j, "criteria");
        cu_json_begin_array(j);
        for (int c = 0; c < sc->n_crit; c++) {
            const cu_unc_crit *k = &sc->crit[c];
            cu_json_begin_object(j);
            cu_json_kv_string(j, "limit", std->limits[k->limit].id);
            cu_json_kv_string(j, "unit", std->limits[k->limit].unit);
            cu_json_kv_real(j, "nominal_reserve", k->nominal_reserve);
            cu_json_kv_real(j, "worst_reserve", k->worst_reserve);
            cu_json_kv_string(j, "worst_verdict", cu_verdict_name(k->worst_verdict));
            num_array(j, "worst_point", k->worst_x, u->n);
            cu_json_kv_real(j, "failure_probability", k->pf);
            cu_json_kv_real(j, "failure_probability_lower", k->pf_lo);
            cu_json_kv_real(j, "failure_probability_upper", k->pf_hi);
            num_array(j, "tornado_q05", k->tornado_lo, u->n);
            num_array(j, "tornado_q95", k->tornado_hi, u->n);
            num_array(j, "derivative", k->deriv, u->n);
            num_array(j, "sobol_first_order", k->sobol, u->n);
            num_array(j, "reserve_quantiles", k->q, 7);
            cu_json_kv_real(j, "histogram_min", k->hist_lo);
            cu_json_kv_real(j, "histogram_max", k->hist_hi);
            cu_json_key(j, "histogram");
            cu_json_begin_array(j);
            for (int b = 0; b < CU_UNC_HIST; b++)
                cu_json_int(j, k->hist[b]);
            cu_json_end_array(j);
            cu_json_end_object(j);
        }
        cu_json_end_array(j);
        cu_json_end_object(j);
    }
    cu_json_end_array(j);
    cu_json_end_object(j);
}

cu_verdict cu_unc_combined(cu_verdict nominal, const cu_unc_result *r)
{
    cu_verdict v = nominal == CU_VERDICT_NA ? CU_VERDICT_PASS : nominal;
    if (!r)
        return v;
    return combine(combine(v, r->robust), r->prob);
}

void cu_unc_print_table(FILE *fp, const cu_unc_result *r, const cu_certification *cert)
{
    const cu_uncert *u = r->u;
    const cu_standard *std = cert->cs->std;
    int ne = 0;
    for (int i = 0; i < u->n; i++)
        ne += u->p[i].epistemic;
    fprintf(fp, "\nuncertainty: %d parameter%s (%d epistemic), box of %d levels + local search, %ld Monte Carlo samples "
                "per scene, target P(fail) < %.3g at %.0f %% confidence\n",
            u->n, u->n == 1 ? "" : "s", ne, u->robust_levels, u->samples, u->target_pf, 100.0 * u->confidence);
    fprintf(fp, "   #  scene                               nominal       robust        P(fail) upper   prob.         "
                "governing (worst reserve at)\n");
    for (size_t s = 0; s < r->n; s++) {
        const cu_unc_scene *sc = &r->sc[s];
        char worst[256] = "";
        if (sc->governing >= 0) {
            const cu_unc_crit *k = &sc->crit[sc->governing];
            int o = isinf(k->worst_reserve) && k->worst_reserve < 0
                        ? snprintf(worst, sizeof worst, "no result (run failed or its check run disagreed) at")
                        : snprintf(worst, sizeof worst, "%s %+.3g %s at", std->limits[k->limit].id, k->worst_reserve,
                                   std->limits[k->limit].unit);
            for (int i = 0; i < u->n && o > 0 && (size_t)o < sizeof worst; i++)
                o += snprintf(worst + o, sizeof worst - (size_t)o, "%s %s=%.4g", i ? "," : "", u->p[i].key,
                              k->worst_x[i]);
        }
        fprintf(fp, "%4zu  %-34.34s  %-12s  %-12s  %-14.3g  %-12s  %s\n", s + 1, cert->scenes[sc->scene].id,
                cu_verdict_name(sc->nominal), cu_verdict_name(sc->robust), cu_round_safe(sc->pf_upper, 3, 1),
                cu_verdict_name(sc->prob),
                worst);
    }
    /* a verdict the epistemic rule decided says why: FAIL and INCONCLUSIVE differ in what to do next */
    for (size_t s = 0; s < r->n; s++)
        if (r->sc[s].robust_epistemic)
            fprintf(fp, "  robust %s for %s: %s\n", cu_verdict_name(r->sc[s].robust), cert->scenes[r->sc[s].scene].id,
                    r->sc[s].robust_reason);
    fprintf(fp, "over the uncertainty: robust %s, probabilistic %s (%ld simulations, %.2f s wall)\n",
            cu_verdict_name(r->robust), cu_verdict_name(r->prob), r->sims, r->wall_s);
}
