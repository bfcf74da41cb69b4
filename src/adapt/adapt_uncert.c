/* adapt_uncert.c -- the robust settings table over the cushion's parameter uncertainty
 * (adapt_uncert.h). */
#include "adapt_uncert.h"

#include "uncert_run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int n_grid(const cu_uncert *u)
{
    long total = 1;
    for (int i = 0; i < u->n; i++) {
        total *= u->robust_levels;
        if (total >= CU_ADAPT_UNC_MAX_POINTS)
            return CU_ADAPT_UNC_MAX_POINTS - 1; /* more are refused when the case is loaded (adapt_case.c) */
    }
    return (int)total;
}

int cu_adapt_unc_n_points(const cu_uncert *u) { return u && u->n > 0 ? 1 + n_grid(u) : 0; }

void cu_adapt_unc_point(const cu_uncert *u, int k, double *x)
{
    if (k == 0) {
        for (int i = 0; i < u->n; i++)
            x[i] = u->p[i].nominal;
        return;
    }
    cu_uncert_grid_point(u, k - 1, x);
}

void cu_adapt_unc_scene(const cu_uncert *u, const double *x, const cu_scene *base, cu_scene *out)
{
    *out = *base;
    for (int i = 0; i < u->n; i++)
        cu_uparam_apply(&u->p[i], out, x[i]);
}

cu_status cu_adapt_unc_table_init(const cu_adapt_case *c, cu_adapt_table *t, cu_error *err)
{
    int na = t->n_mass_areas * t->n_vel_areas;
    cu_adapt_unc *x = calloc(1, sizeof *x + (size_t)(na > 0 ? na : 1) * sizeof x->areas[0]);
    if (!x)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (parameter uncertainty)");
    x->u = c->uncert;
    x->n_areas = na;
    free(t->unc);
    t->unc = x;
    return CU_OK;
}

/* ---- one area ----------------------------------------------------------------------------- */

enum { WQ_FORCE, WQ_ACCEL, WQ_CLEAR, WQ_STAB, WQ_COUNT };

/* the worse of a and b for quantity q: force and acceleration up, clearance and stability down
 * (a NaN -- no result -- is the worst) */
static int worse(int q, double a, double b)
{
    if (isnan(a))
        return !isnan(b);
    if (isnan(b))
        return 0;
    return q <= WQ_ACCEL ? a > b : a < b;
}

static cu_adapt_worst *quantity(cu_adapt_robust_result *r, int q)
{
    return q == WQ_FORCE ? &r->force : q == WQ_ACCEL ? &r->accel : q == WQ_CLEAR ? &r->clearance : &r->stability;
}

static cu_adapt_unc_worst *unc_quantity(cu_adapt_unc_area *a, int q)
{
    return q == WQ_FORCE ? &a->force : q == WQ_ACCEL ? &a->accel : q == WQ_CLEAR ? &a->clearance : &a->stability;
}

/* r takes, quantity by quantity, the worst of the points' checks T[0..np-1]; a records where. */
static void merge_worst(const cu_uncert *u, cu_adapt_robust_result *T, int np, cu_adapt_robust_result *r,
                        cu_adapt_unc_area *a)
{
    for (int q = 0; q < WQ_COUNT; q++) {
        int best = 0;
        for (int k = 1; k < np; k++)
            if (worse(q, quantity(&T[k], q)->value, quantity(&T[best], q)->value))
                best = k;
        *quantity(r, q) = *quantity(&T[best], q);
        cu_adapt_unc_worst *w = unc_quantity(a, q);
        w->value = quantity(&T[best], q)->value;
        w->point = best;
        cu_adapt_unc_point(u, best, w->x);
    }
}

static int cmp_area(const void *pa, const void *pb)
{
    double x = *(const double *)pa, y = *(const double *)pb;
    return (x > y) - (x < y);
}

/* ---- the local search at the chosen setting ---------------------------------------------- */

typedef struct {
    const cu_adapt_case *c;
    const cu_adapt_box *box, *ab;
    double A;                       /* the chosen setting */
    int q;                          /* the criterion searched (WQ_*) */
    cu_adapt_robust_result *r;      /* the area's result: its worst cases take what the search finds */
    cu_adapt_unc_area *a;
    cu_adapt_unc_local *loc;
    cu_scene *s;                    /* work scene */
    long sims;
    int viol;                       /* CU_VIOL_* at the point found (0: none yet) */
    double viol_x[CU_UNC_MAX_PARAMS];
    cu_status st;
    cu_error *err;
} local_ctx;

/* The criterion as the search minimises it: the acceleration up, the margins down. */
static double local_value(int q, double v) { return q == WQ_ACCEL ? -v : v; }

/* One point of the parameter box: adapt's own check of the chosen setting there (the worst case
 * over B, re-run with error bars), so that a point found here is judged as a grid point is. */
static double local_obj(const double *x, void *data, int *stop)
{
    local_ctx *lc = data;
    const cu_uncert *u = &lc->c->uncert;
    cu_adapt_unc_scene(u, x, &lc->c->base, lc->s);
    cu_adapt_ws *w = cu_adapt_ws_alloc(lc->s, &lc->c->limits, &lc->c->opts);
    cu_adapt_robust_result *T = malloc(sizeof *T);
    if (!w || !T) {
        cu_adapt_ws_free(w);
        free(T);
        lc->st = cu_error_set(lc->err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (parameter uncertainty)");
        *stop = 1;
        return NAN;
    }
    int viol = 0;
    lc->st = cu_adapt_check_setting(w, lc->A, lc->box, lc->ab, T, &viol, lc->err);
    lc->sims += cu_adapt_ws_sims(w);
    cu_adapt_ws_free(w);
    lc->loc->evals++;
    lc->a->local_evals++;
    if (lc->st) {
        free(T);
        *stop = 1;
        return NAN;
    }
    /* every quantity of every point visited counts: the area states the worst found anywhere */
    for (int q = 0; q < WQ_COUNT; q++)
        if (worse(q, quantity(T, q)->value, quantity(lc->r, q)->value)) {
            *quantity(lc->r, q) = *quantity(T, q);
            cu_adapt_unc_worst *uw = unc_quantity(lc->a, q);
            uw->value = quantity(T, q)->value;
            uw->point = -1;
            memcpy(uw->x, x, (size_t)u->n * sizeof *x);
        }
    double v = quantity(T, lc->q)->value;
    free(T);
    if (worse(lc->q, v, lc->loc->value)) {
        lc->loc->value = v;
        memcpy(lc->loc->x, x, (size_t)u->n * sizeof *x);
    }
    if (viol) {
        /* the setting fails for a cushion of the box: it cannot be the placard */
        lc->viol = viol;
        lc->loc->violated = viol;
        memcpy(lc->viol_x, x, (size_t)u->n * sizeof *x);
        *stop = 1;
    }
    return isnan(v) ? NAN : local_value(lc->q, v);
}

/* The local searches of the chosen setting A, one per criterion that can decide; returns with
 * lc->viol set when one found a point where A fails.  Each search starts from the worst point of
 * the set for its criterion as the grid left it (before any search moved it). */
static cu_status local_searches(local_ctx *lc)
{
    const cu_uncert *u = &lc->c->uncert;
    static const int crit[3] = {WQ_ACCEL, WQ_CLEAR, WQ_STAB};
    for (int i = 0; i < 3; i++) {
        cu_adapt_unc_local *loc = &lc->a->local[i];
        memset(loc, 0, sizeof *loc);
        int q = crit[i];
        const cu_adapt_unc_worst *w = unc_quantity(lc->a, q);
        /* an acceleration without a limit decides nothing; a scene that cannot tip has no margin */
        loc->searched = u->robust_local_evals > 0 && !(q == WQ_ACCEL && !isfinite(lc->c->limits.accel_limit_g)) &&
                        !(q == WQ_STAB && isnan(w->value));
        loc->start_point = w->point;
        loc->start_value = loc->value = w->value;
        memcpy(loc->x, w->x, sizeof loc->x);
    }
    for (int i = 0; i < 3; i++) {
        cu_adapt_unc_local *loc = &lc->a->local[i];
        if (!loc->searched)
            continue;
        lc->q = crit[i];
        lc->loc = loc;
        double x0[CU_UNC_MAX_PARAMS];
        memcpy(x0, loc->x, sizeof x0);
        cu_unc_local_search(u, x0, u->robust_local_evals, local_obj, lc);
        if (lc->st || lc->viol)
            return lc->st;
    }
    /* a point one search visited counts for every criterion: each reports the worst found */
    for (int i = 0; i < 3; i++) {
        cu_adapt_unc_local *loc = &lc->a->local[i];
        const cu_adapt_unc_worst *w = unc_quantity(lc->a, crit[i]);
        if (loc->searched && worse(crit[i], w->value, loc->value)) {
            loc->value = w->value;
            memcpy(loc->x, w->x, sizeof loc->x);
        }
    }
    return CU_OK;
}

/* ---- one area ---------------------------------------------------------------------------- */

/* Parameter point k of an area's set: the grid set, then the points the local search added. */
static void area_point(const cu_uncert *u, const cu_adapt_unc_area *a, int n_grid_set, int k, double *x)
{
    if (k < n_grid_set)
        cu_adapt_unc_point(u, k, x);
    else
        memcpy(x, a->added_x[k - n_grid_set], (size_t)u->n * sizeof *x);
}

cu_status cu_adapt_unc_area_solve(const cu_adapt_case *c, const cu_adapt_box *box, const cu_adapt_box *ab,
                                  cu_adapt_robust_result *r, cu_adapt_unc_area *a, cu_error *err)
{
    const cu_uncert *u = &c->uncert;
    int ng = cu_adapt_unc_n_points(u), cap = ng + CU_ADAPT_UNC_MAX_EXTRA;
    memset(a, 0, sizeof *a);
    a->chosen_point = a->deciding_point = -1;
    cu_adapt_ws **W = calloc((size_t)cap, sizeof *W);
    cu_adapt_robust_result *R = calloc((size_t)cap, sizeof *R), *T = calloc((size_t)cap, sizeof *T);
    double (*cand)[2] = calloc((size_t)cap, sizeof *cand); /* area, point */
    cu_scene *s = malloc(sizeof *s);
    cu_status st = CU_OK;
    long sims = 0;
    if (!W || !R || !T || !cand || !s) {
        st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (parameter uncertainty)");
        goto out;
    }
    int np = 0, first_bad = -1;
    for (;;) {
        a->rounds++;
        /* the own robust setting of every point not solved yet */
        for (int k = np; k < ng + a->n_added; k++) {
            double x[CU_UNC_MAX_PARAMS];
            area_point(u, a, ng, k, x);
            cu_adapt_unc_scene(u, x, &c->base, s);
            if (!(W[k] = cu_adapt_ws_alloc(s, &c->limits, &c->opts))) {
                st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (workspace)");
                goto out;
            }
            if ((st = cu_adapt_robust(W[k], box, ab, &R[k], err)))
                goto out;
            a->own_area_m2[k] = R[k].feasible && R[k].printed.ok ? R[k].area_m2 : NAN;
            if (R[k].feasible && R[k].printed.ok)
                a->own_feasible++;
            else if (first_bad < 0)
                first_bad = k;
        }
        np = a->n_points = ng + a->n_added;
        if (first_bad >= 0) {
            /* a cushion in the box that no vent of this area keeps safe: no placard is safe for the box */
            *r = R[first_bad];
            r->feasible = r->final_safe = 0;
            r->printed.ok = 0;
            r->governing = CU_GOV_INFEASIBLE;
            if (!r->violated)
                r->violated = CU_VIOL_GROUND;
            a->deciding_point = first_bad;
            for (int q = 0; q < WQ_COUNT; q++) {
                cu_adapt_unc_worst *w = unc_quantity(a, q);
                w->value = quantity(r, q)->value;
                w->point = first_bad;
                area_point(u, a, ng, first_bad, w->x);
            }
            goto out;
        }
        /* the candidates, smallest vent first (ties: the lower point) */
        int nc = 0;
        for (int k = 0; k < np; k++) {
            cand[nc][0] = R[k].area_m2;
            cand[nc][1] = k;
            nc++;
        }
        qsort(cand, (size_t)nc, sizeof *cand, cmp_area);
        int last_viol = 0, last_bad = -1, kc = -1;
        double A = NAN;
        for (int ci = 0; ci < nc && kc < 0; ci++) {
            if (ci > 0 && cand[ci][0] == cand[ci - 1][0])
                continue;
            int all_ok = 1;
            for (int k = 0; k < np && all_ok; k++) {
                int viol;
                if ((st = cu_adapt_check_setting(W[k], cand[ci][0], box, ab, &T[k], &viol, err)))
                    goto out;
                if (viol) {
                    all_ok = 0;
                    last_viol = viol;
                    last_bad = k;
                }
            }
            if (all_ok) {
                A = cand[ci][0];
                kc = (int)cand[ci][1];
            }
        }
        if (kc < 0) {
            /* no candidate holds everywhere: the acceleration of one cushion against the clearance of another */
            *r = R[0];
            r->feasible = r->final_safe = 0;
            r->printed.ok = 0;
            r->governing = CU_GOV_INFEASIBLE;
            r->violated = last_viol ? last_viol : CU_VIOL_ACCEL | CU_VIOL_CLEARANCE;
            a->deciding_point = last_bad;
            for (int q = 0; q < WQ_COUNT; q++) {
                cu_adapt_unc_worst *w = unc_quantity(a, q);
                w->value = quantity(r, q)->value;
                w->point = 0;
                cu_adapt_unc_point(u, 0, w->x);
            }
            goto out;
        }
        /* the chosen point's result, its setting as printed, every worst case over the box of
         * parameters; the grids of the lookup's interpolation stay the nominal model's */
        *r = R[kc];
        r->area_m2 = A;
        r->opening = cu_adapt_opening(&c->base.cushion, A);
        r->feasible = r->final_safe = 1;
        r->violated = 0;
        r->grid_n = T[0].grid_n;
        memcpy(r->grid_mass_kg, T[0].grid_mass_kg, sizeof r->grid_mass_kg);
        memcpy(r->grid_velocity_m_s, T[0].grid_velocity_m_s, sizeof r->grid_velocity_m_s);
        memcpy(r->grid_force_N, T[0].grid_force_N, sizeof r->grid_force_N);
        memcpy(r->grid_accel_g, T[0].grid_accel_g, sizeof r->grid_accel_g);
        memcpy(r->grid_clearance_m, T[0].grid_clearance_m, sizeof r->grid_clearance_m);
        memcpy(r->grid_stability, T[0].grid_stability, sizeof r->grid_stability);
        /* the safe interval ends where the first point's ends */
        r->boundary_found = 0;
        for (int k = 0; k < np; k++)
            if (R[k].boundary_found && (!r->boundary_found || R[k].boundary_fail_m2 < r->boundary_fail_m2)) {
                r->boundary_found = 1;
                r->boundary_fail_m2 = R[k].boundary_fail_m2;
                r->boundary_mass_kg = R[k].boundary_mass_kg;
                r->boundary_velocity_m_s = R[k].boundary_velocity_m_s;
            }
        for (int k = 0; k < np; k++)
            r->bound_m2 = fmin(r->bound_m2, R[k].bound_m2);
        merge_worst(u, T, np, r, a);
        for (int q = 0; q < WQ_COUNT; q++) { /* merge_worst numbers the grid set only */
            cu_adapt_unc_worst *w = unc_quantity(a, q);
            area_point(u, a, ng, w->point, w->x);
        }
        a->chosen_point = kc;
        /* between the grid's points the criteria may be worse: the local search from the worst */
        local_ctx lc = {.c = c, .box = box, .ab = ab, .A = A, .r = r, .a = a, .s = s, .err = err};
        st = local_searches(&lc);
        sims += lc.sims;
        if (st)
            goto out;
        if (!lc.viol)
            goto out; /* A holds wherever the searches looked */
        if (a->n_added == CU_ADAPT_UNC_MAX_EXTRA) {
            /* no room to take the point into the choice: no placard is shown safe for the box */
            r->feasible = r->final_safe = 0;
            r->printed.ok = 0;
            r->governing = CU_GOV_INFEASIBLE;
            r->violated = lc.viol;
            a->chosen_point = -1;
            a->deciding_point = -1;
            goto out;
        }
        /* the point joins the set, with its own setting as a candidate, and the choice is made again */
        memcpy(a->added_x[a->n_added], lc.viol_x, sizeof a->added_x[0]);
        a->n_added++;
    }
out:
    for (int k = 0; W && k < cap; k++) {
        if (W[k])
            sims += cu_adapt_ws_sims(W[k]);
        cu_adapt_ws_free(W[k]);
    }
    if (st == CU_OK)
        r->sims = sims;
    free(W), free(R), free(T), free(cand), free(s);
    return st;
}

/* ---- the points of the table's inspection ------------------------------------------------- */

int cu_adapt_unc_n_inspected(const cu_adapt_unc *x)
{
    if (!x)
        return 0;
    int n = cu_adapt_unc_n_points(&x->u);
    for (int i = 0; i < x->n_areas; i++)
        n += x->areas[i].n_added;
    return n;
}

void cu_adapt_unc_inspected_point(const cu_adapt_unc *x, int k, double *p)
{
    int ng = cu_adapt_unc_n_points(&x->u);
    if (k < ng) {
        cu_adapt_unc_point(&x->u, k, p);
        return;
    }
    k -= ng;
    for (int i = 0; i < x->n_areas; i++) {
        if (k < x->areas[i].n_added) {
            memcpy(p, x->areas[i].added_x[k], (size_t)x->u.n * sizeof *p);
            return;
        }
        k -= x->areas[i].n_added;
    }
}

cu_status cu_adapt_unc_table_finish(cu_adapt_table *t, cu_error *err)
{
    if (!t->unc || !t->pbox)
        return CU_OK;
    int n = cu_adapt_unc_n_inspected(t->unc), d = t->unc->u.n;
    double *p = calloc((size_t)n * (size_t)d, sizeof *p);
    if (!p)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (parameter points)");
    for (int k = 0; k < n; k++)
        cu_adapt_unc_inspected_point(t->unc, k, p + (size_t)k * (size_t)d);
    free(t->pbox->points);
    t->pbox->points = p;
    t->pbox->n_points = n;
    t->pbox->n_grid_points = cu_adapt_unc_n_points(&t->unc->u);
    return CU_OK;
}

cu_status cu_adapt_unc_apply_cushion(const cu_uncert *u, const double *p, const cu_cushion *base, cu_cushion *out,
                                     cu_error *err)
{
    cu_scene *s = calloc(1, sizeof *s); /* a scene is large */
    if (!s)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (parameter uncertainty)");
    s->cushion = *base;
    for (int i = 0; i < u->n; i++)
        cu_uparam_apply(&u->p[i], s, p[i]);
    *out = s->cushion;
    free(s);
    return CU_OK;
}

/* ---- JSON ------------------------------------------------------------------------------------ */

static void point_json(cu_json *j, const char *key, const cu_uncert *u, const cu_adapt_unc_worst *w)
{
    cu_json_key(j, key);
    cu_json_begin_object(j);
    cu_json_kv_real(j, "value", w->value);
    cu_json_kv_int(j, "point", w->point);
    cu_json_key(j, "parameters");
    cu_json_begin_array(j);
    for (int i = 0; i < u->n; i++)
        cu_json_number(j, w->x[i]);
    cu_json_end_array(j);
    cu_json_end_object(j);
}

void cu_adapt_unc_area_json(cu_json *j, const cu_adapt_unc *x, int area, int inspected)
{
    const cu_adapt_unc_area *a = &x->areas[area];
    cu_json_begin_object(j);
    cu_json_kv_int(j, "parameter_points", a->n_points);
    cu_json_kv_int(j, "points_with_own_setting", a->own_feasible);
    if (a->chosen_point >= 0)
        cu_json_kv_int(j, "chosen_from_point", a->chosen_point);
    else
        cu_json_kv_null(j, "chosen_from_point");
    if (a->deciding_point >= 0)
        cu_json_kv_int(j, "infeasible_at_point", a->deciding_point);
    else
        cu_json_kv_null(j, "infeasible_at_point");
    cu_json_key(j, "own_area_m2"); /* per parameter point; null: that cushion has no safe setting here */
    cu_json_begin_array(j);
    for (int k = 0; k < a->n_points; k++) {
        if (isfinite(a->own_area_m2[k]))
            cu_json_number(j, a->own_area_m2[k]);
        else
            cu_json_null(j);
    }
    cu_json_end_array(j);
    point_json(j, "worst_force", &x->u, &a->force);
    point_json(j, "worst_accel", &x->u, &a->accel);
    point_json(j, "worst_clearance", &x->u, &a->clearance);
    point_json(j, "worst_stability", &x->u, &a->stability);
    /* the points the local search added to the set (where an earlier choice failed), and each
     * criterion's search at the final choice */
    cu_json_key(j, "points_added");
    cu_json_begin_array(j);
    for (int k = 0; k < a->n_added; k++) {
        cu_json_begin_array(j);
        for (int i = 0; i < x->u.n; i++)
            cu_json_number(j, a->added_x[k][i]);
        cu_json_end_array(j);
    }
    cu_json_end_array(j);
    cu_json_kv_int(j, "rounds", a->rounds);
    cu_json_kv_int(j, "local_evaluations", a->local_evals);
    /* the inspection before writing, verify's own search over the box included; null: none ran
     * (optimiser.final_check off: a draft at the loops' tolerance) */
    cu_json_key(j, "inspection");
    if (!inspected) {
        cu_json_null(j);
    } else {
        cu_json_begin_object(j);
        cu_json_kv_int(j, "search_points", a->inspect_search_points);
        cu_json_kv_int(j, "search_simulations", a->inspect_search_sims);
        if (a->inspect_denied[0])
            cu_json_kv_string(j, "denied", a->inspect_denied);
        else
            cu_json_kv_null(j, "denied");
        cu_json_end_object(j);
    }
    cu_json_key(j, "local_search");
    cu_json_begin_array(j);
    static const char *const names[3] = {"clip_acceleration", "clearance", "stability"};
    for (int c = 0; c < 3; c++) {
        const cu_adapt_unc_local *l = &a->local[c];
        cu_json_begin_object(j);
        cu_json_kv_string(j, "criterion", names[c]);
        cu_json_kv_bool(j, "searched", l->searched);
        cu_json_kv_int(j, "evaluations", l->evals);
        if (l->searched) {
            cu_json_kv_int(j, "grid_point", l->start_point);
            cu_json_kv_real(j, "grid_value", l->start_value);
            cu_json_kv_real(j, "value", l->value);
            cu_json_kv_bool(j, "worse_than_grid", worse(c == 0 ? WQ_ACCEL : c == 1 ? WQ_CLEAR : WQ_STAB, l->value,
                                                         l->start_value));
            cu_json_key(j, "parameters");
            cu_json_begin_array(j);
            for (int i = 0; i < x->u.n; i++)
                cu_json_number(j, l->x[i]);
            cu_json_end_array(j);
            char v[128];
            cu_adapt_viol_text(l->violated, v, sizeof v);
            cu_json_kv_string(j, "violated", v);
        }
        cu_json_end_object(j);
    }
    cu_json_end_array(j);
    cu_json_end_object(j);
}

void cu_adapt_unc_json(cu_json *j, const cu_adapt_unc *x)
{
    const cu_uncert *u = &x->u;
    cu_json_begin_object(j);
    cu_json_kv_int(j, "robust_levels", u->robust_levels);
    cu_json_kv_int(j, "robust_local_evaluations", u->robust_local_evals);
    cu_json_kv_int(j, "parameter_points", cu_adapt_unc_n_points(u));
    cu_json_kv_int(j, "inspected_points", cu_adapt_unc_n_inspected(x));
    cu_unc_params_json(j, u);
    cu_json_end_object(j);
}

void cu_adapt_unc_print(FILE *f, const cu_adapt_table *t)
{
    const cu_adapt_unc *x = t->unc;
    if (!x)
        return;
    const cu_uncert *u = &x->u;
    fprintf(f, "\nparameter box (%d parameter%s, %d levels, local search %d evaluations per criterion):\n", u->n,
            u->n == 1 ? "" : "s", u->robust_levels, u->robust_local_evals);
    for (int i = 0; i < u->n; i++) {
        double lo, hi;
        cu_uparam_box(u, i, &lo, &hi);
        fprintf(f, "  %-40s %-9s [%.6g, %.6g] %s, nominal %.6g (%s)\n", u->p[i].key, cu_dist_kind_name(u->p[i].dist),
                lo, hi, u->p[i].unit, u->p[i].nominal, cu_uprov_name(u->p[i].prov));
    }
    if (t->pbox && t->pbox->model_path[0])
        fprintf(f, "  calibrated model %s (fitted values in the cushion)\n", t->pbox->model_path);
    int worse_areas = 0, added = 0;
    for (int i = 0; i < x->n_areas; i++) {
        const cu_adapt_unc_area *a = &x->areas[i];
        added += a->n_added;
        for (int c = 0; c < 3; c++)
            if (a->local[c].searched && a->local[c].value != a->local[c].start_value) {
                worse_areas++;
                break;
            }
    }
    fprintf(f, "  %d point%s per area (nominal and grid); the local search found worse than the grid in %d area%s and "
               "added %d point%s\n",
            cu_adapt_unc_n_points(u), cu_adapt_unc_n_points(u) == 1 ? "" : "s", worse_areas, worse_areas == 1 ? "" : "s",
            added, added == 1 ? "" : "s");
    if (!t->opts.final_check) { /* inspect_table runs only with the final check */
        fprintf(f, "  NOT INSPECTED: optimiser.final_check is off -- a draft at the loops' tolerance, no setting checked "
                   "at the scene's; check it with cushion verify\n");
        return;
    }
    fprintf(f, "  settings inspected at %d point%s\n", cu_adapt_unc_n_inspected(x),
            cu_adapt_unc_n_inspected(x) == 1 ? "" : "s");
    int points = 0, denied = 0;
    long sims = 0;
    for (int i = 0; i < x->n_areas; i++) {
        points += x->areas[i].inspect_search_points;
        sims += x->areas[i].inspect_search_sims;
        denied += x->areas[i].inspect_denied[0] != '\0';
    }
    fprintf(f, "  the inspection's own search over the box (as cushion verify's): %d point%s, %ld simulations; "
               "no safe setting by the inspection in %d area%s\n",
            points, points == 1 ? "" : "s", sims, denied, denied == 1 ? "" : "s");
    for (int i = 0; i < x->n_areas; i++)
        if (x->areas[i].inspect_denied[0])
            fprintf(f, "    area %d: %s\n", i + 1, x->areas[i].inspect_denied);
}
