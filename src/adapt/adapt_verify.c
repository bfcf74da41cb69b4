/* adapt_verify.c -- the inspector's independent check of a settings table. */
#include "adapt_verify.h"
#include "progress.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "adapt_case.h"
#include "adapt.h"
#include "adapt_memo.h"
#include "adapt_run.h"
#include "adapt_uncert.h"
#include "calibrated.h"
#include "errest.h"
#include "fsutil.h"
#include "json.h"
#include "metrics.h"
#include "simulate.h"
#include "standard.h"
#include "tipover.h"
#include "uncert_run.h"

#define GRID_MAX 15
#define OVERLAP_GRID 3

const char *cu_verify_verdict_name(cu_verify_verdict v)
{
    return v == CU_VERIFY_PASS ? "PASS" : v == CU_VERIFY_FAIL ? "FAIL" : "INCONCLUSIVE";
}

void cu_verify_opts_default(cu_verify_opts *o)
{
    o->grid = 7;
    o->local_iters = 12;
    o->claim_tol_rel = 2e-3;
    o->error_factor = 1.0;
    o->jobs = 1;
    o->progress = NULL;
    o->case_path = NULL;
    o->local_evals = -1;
}

/* ---- simulation, the inspector's own --------------------------------------------------- */

typedef struct {
    const cu_adapt_table *t;
    cu_scene base;             /* the trusted cushion with the table's scene */
    cu_adapt_limits lim;
    cu_verify_opts o;
    int can_tip;
    cu_verify_area *out;
    /* the runs of all areas: neighbouring boxes overlap and their grids share points (SP 16: 29 %
     * of the runs); NULL: every run is made (out of memory) */
    cu_adapt_memo *memo;
    /* one area's (one thread's): the geometry tables and the metrics' scratch memory kept across
     * its runs, as adapt's workspaces keep them (same results, bit for bit); NULL: built per run */
    cu_geom_cache *gc;
    cu_metrics_ws *mws;
    /* adapt's own inspection before the table is written (cu_adapt_verify_areas): a worst case
     * beyond the table's stated one is not held against the area -- it becomes the table's
     * (adapt_run.c) -- so it must not stop the search over the box either, or the search that
     * verify runs on the written table (claims raised) would go further than this one did */
    int own_table;
} vctx;

static double clip_level(const cu_series *s, const cu_adapt_limits *l)
{
    cu_signal sig = {s->t_s, s->accel_g, s->n};
    double level = NAN;
    cu_status st = l->clip_cumulative ? cu_metric_clip_cumulative(&sig, l->clip_duration_s, &level)
                                      : cu_metric_clip_continuous(&sig, l->clip_duration_s, &level, NULL);
    return st == CU_OK ? level : NAN;
}

/* One run at the scene's settings; with_errors adds the error bars (errest.h, and the same rule
 * for the acceleration clip, which may have another duration than the result's 3 ms). */
static cu_status run(const vctx *x, double A, double m, double v, int with_errors, cu_verify_point *p, long *sims,
                     cu_error *err)
{
    /* A run another area made already: the same point, the same result (adapt_memo.h).  It counts
     * in this area's simulations as if run here, so the counts do not depend on the threads. */
    const double key[4] = {A, m, v, (double)with_errors};
    int claimed = 0;
    if (x->memo) {
        long cost = 0;
        int got = cu_adapt_memo_get(x->memo, key, p, &cost);
        if (got == 1) {
            *sims += cost;
            return CU_OK;
        }
        claimed = got == 0;
    }
    cu_scene *s = malloc(sizeof *s);
    if (!s) {
        if (claimed)
            cu_adapt_memo_drop(x->memo, key);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    long cost = 0;
    cu_adapt_scene_at(&x->base, A, m, v, s);
    memset(p, 0, sizeof *p);
    p->area_m2 = A;
    p->mass_kg = m;
    p->velocity_m_s = v;
    p->err_accel_g = p->err_clearance_m = p->err_stability = NAN;
    p->end = -1;
    cu_sim_opts so = {0, 0.0};
    cu_sim_result r;
    cu_sim_errors e;
    cu_series ser;
    memset(&ser, 0, sizeof ser);
    cu_error e2;
    cu_error_clear(&e2);
    cu_status st = with_errors ? cu_simulate_with_errors(s, &so, &r, &ser, &e, &e2)
                               : cu_simulate_cached(s, &so, x->mws, x->gc, &r, &ser, &e2);
    cost += with_errors ? 2 : 1;
    double gs = x->base.ambient.gravity_m_s2 / x->lim.gravity_m_s2;
    if (st == CU_OK) {
        /* an impact not over at solver.max_time did not finish: its figures hold nothing */
        p->ok = r.end != CU_END_MAX_TIME;
        p->consistent = 1;
        p->accel_g = clip_level(&ser, &x->lim) * gs;
        p->ground_contact = r.ground_contact;
        p->clearance_m = r.ground_contact ? 0.0 : r.min_clearance_m;
        p->stability = x->can_tip ? r.tip.min_margin : NAN;
        p->end = (int)r.end;
        cu_series_free(&ser);
        if (with_errors && fabs(x->lim.clip_duration_s - 3e-3) <= 1e-12) {
            /* the limit's clip is the result's 3 ms one: errest's own check run already gave its
             * bar, by the rule below (a third run with the same settings would repeat that run
             * for nothing: 40 % of the sampler's CPU, issue 14) */
            p->consistent = e.consistent;
            p->err_clearance_m = e.min_clearance_m;
            p->err_stability = x->can_tip ? e.min_stability_margin : NAN;
            double bar = x->lim.clip_cumulative ? e.clip3ms_cumulative_accel_g : e.clip3ms_accel_g;
            p->err_accel_g = e.consistent && isfinite(p->accel_g) ? bar * gs : INFINITY;
        } else if (with_errors) {
            p->consistent = e.consistent;
            p->err_clearance_m = e.min_clearance_m;
            p->err_stability = x->can_tip ? e.min_stability_margin : NAN;
            /* errest.h's check run (every discretisation refined) and its bar rule */
            cu_scene chk;
            cu_sim_opts co;
            cu_sim_check_settings(s, &so, &chk, &co);
            cu_sim_check_follow_run(s, &r, &chk);
            cu_sim_result r2;
            cu_error e3;
            cu_error_clear(&e3);
            cost += 1;
            if (cu_simulate(&chk, &co, &r2, &ser, &e3) == CU_OK) {
                double a2 = clip_level(&ser, &x->lim) * gs;
                p->err_accel_g = cu_sim_accel_error_g(p->accel_g / gs, a2 / gs, &e) * gs;
                cu_series_free(&ser);
            } else {
                p->err_accel_g = INFINITY;
                p->consistent = 0;
            }
        }
    } else if (st == CU_ESOLVER) {
        p->accel_g = p->clearance_m = p->stability = NAN;
    } else {
        free(s);
        if (claimed)
            cu_adapt_memo_drop(x->memo, key);
        if (err)
            *err = e2;
        return st;
    }
    free(s);
    *sims += cost;
    if (claimed)
        cu_adapt_memo_put(x->memo, key, p, cost);
    return CU_OK;
}

enum { QA = 0, QC, QS };

static double bad(const cu_verify_point *p, int q)
{
    if (!p->ok)
        return INFINITY; /* a run that did not finish is the worst: it will be INCONCLUSIVE */
    if (q == QA)
        return isfinite(p->accel_g) ? p->accel_g : -INFINITY;
    if (q == QC)
        return -p->clearance_m;
    return isfinite(p->stability) ? -p->stability : -INFINITY;
}

/* Compass search from start inside box for the worst of quantity q; *worst gets the point. */
static cu_status compass(const vctx *x, double A, const cu_adapt_box *b, int q, const cu_verify_point *start,
                         cu_verify_point *worst, long *sims, int *failed, cu_error *err)
{
    *worst = *start;
    int n = x->o.grid;
    double hm = (b->m_hi - b->m_lo) / (2.0 * (n - 1)), hv = (b->v_hi - b->v_lo) / (2.0 * (n - 1));
    double hm_min = 1e-3 * (b->m_hi - b->m_lo), hv_min = 1e-3 * (b->v_hi - b->v_lo);
    for (int it = 0; it < x->o.local_iters && (hm > hm_min || hv > hv_min); it++) {
        const double dm[4] = {hm, -hm, 0, 0}, dv[4] = {0, 0, hv, -hv};
        cu_verify_point best = *worst;
        int moved = 0;
        for (int k = 0; k < 4; k++) {
            double m = fmin(fmax(worst->mass_kg + dm[k], b->m_lo), b->m_hi);
            double v = fmin(fmax(worst->velocity_m_s + dv[k], b->v_lo), b->v_hi);
            if (m == worst->mass_kg && v == worst->velocity_m_s)
                continue;
            cu_verify_point p;
            cu_status st = run(x, A, m, v, 0, &p, sims, err);
            if (st)
                return st;
            *failed += !p.ok;
            if (bad(&p, q) > bad(&best, q)) {
                best = p;
                moved = 1;
            }
        }
        if (moved) {
            *worst = best;
        } else {
            hm *= 0.5;
            hv *= 0.5;
        }
    }
    return CU_OK;
}

/* PASS / FAIL / INCONCLUSIVE of "figure <= limit" (upper) or ">= limit" (lower). */
static cu_verify_verdict judge(double x, double e, double limit, int lower, double ef, int consistent)
{
    if (!isfinite(limit))
        return CU_VERIFY_PASS;
    if (!consistent || !isfinite(x) || !isfinite(e))
        return CU_VERIFY_INCONCLUSIVE;
    double margin = lower ? x - limit : limit - x;
    if (margin > ef * e)
        return CU_VERIFY_PASS;
    if (margin < -ef * e)
        return CU_VERIFY_FAIL;
    return CU_VERIFY_INCONCLUSIVE;
}

static cu_verify_verdict worse(cu_verify_verdict a, cu_verify_verdict b)
{
    if (a == CU_VERIFY_FAIL || b == CU_VERIFY_FAIL)
        return CU_VERIFY_FAIL;
    if (a == CU_VERIFY_INCONCLUSIVE || b == CU_VERIFY_INCONCLUSIVE)
        return CU_VERIFY_INCONCLUSIVE;
    return CU_VERIFY_PASS;
}

static cu_verify_verdict judge_clear(const vctx *x, const cu_verify_point *p)
{
    if (!p->ok)
        return CU_VERIFY_INCONCLUSIVE;
    if (p->ground_contact)
        return p->consistent ? CU_VERIFY_FAIL : CU_VERIFY_INCONCLUSIVE;
    return judge(p->clearance_m, p->err_clearance_m, x->lim.clearance_margin_m, 1, x->o.error_factor, p->consistent);
}

static cu_verify_verdict judge_stab(const vctx *x, const cu_verify_point *p)
{
    if (!x->can_tip)
        return CU_VERIFY_PASS;
    if (!p->ok)
        return CU_VERIFY_INCONCLUSIVE;
    return judge(p->stability, p->err_stability, x->lim.stability_margin, 1, x->o.error_factor, p->consistent);
}

/* The worst of each quantity over a grid on box at A (accel) and Ac (constraints), refined. */
static cu_status search_box(const vctx *x, double A, double Ac, const cu_adapt_box *b, int n, int refine,
                            cu_verify_point w[3], long *sims, int *failed, cu_error *err)
{
    cu_status st;
    int have[3] = {0, 0, 0};
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 1 && Ac == A)
            break;
        double Ap = pass ? Ac : A;
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                double m = cu_adapt_grid_value(b->m_lo, b->m_hi, i, n);
                double v = cu_adapt_grid_value(b->v_lo, b->v_hi, j, n);
                cu_verify_point p;
                if ((st = run(x, Ap, m, v, 0, &p, sims, err)))
                    return st;
                *failed += !p.ok;
                for (int q = 0; q < 3; q++) {
                    int applies = q == QA ? Ap == A : Ap == Ac;
                    if (applies && (!have[q] || bad(&p, q) > bad(&w[q], q))) {
                        w[q] = p;
                        have[q] = 1;
                    }
                }
            }
    }
    for (int q = 0; q < 3 && refine; q++) {
        if (q == QS && !x->can_tip)
            continue;
        cu_verify_point s0 = w[q];
        if (!s0.ok)
            continue;
        if ((st = compass(x, q == QA ? A : Ac, b, q, &s0, &w[q], sims, failed, err)))
            return st;
    }
    return CU_OK;
}

/* Area i of the table checked at the cushion of x into *o. */
static cu_status verify_area_on(const vctx *x, int i, cu_verify_area *o, cu_error *err)
{
    const cu_adapt_table *t = x->t;
    const cu_adapt_area *a = &t->areas[i];
    memset(o, 0, sizeof *o);
    const cu_cushion *c = &x->base.cushion;
    double A = a->r.area_m2;
    long sims = 0;
    cu_status st;
    if (!(A >= c->vent_area_min_m2 && A <= c->vent_area_max_m2)) {
        o->verdict = CU_VERIFY_FAIL;
        snprintf(o->reason, sizeof o->reason, "the setting %.6g m^2 is outside the cushion's vent range [%.6g, %.6g] m^2",
                 A, c->vent_area_min_m2, c->vent_area_max_m2);
        return CU_OK;
    }
    /* The table's own word: an area it calls infeasible has no safe setting, and a setting that
     * is not exactly the printed one is not the one a crew sets. */
    if (!a->r.feasible || !a->r.printed.ok) {
        o->verdict = CU_VERIFY_FAIL;
        char v[128];
        cu_adapt_viol_text(a->r.violated, v, sizeof v);
        snprintf(o->reason, sizeof o->reason, "the table gives no safe setting for this area (violated: %s)",
                 v[0] ? v : "none stated");
        return CU_OK;
    }
    double pscaled = pow(10.0, a->r.printed.digits) * a->r.printed.percent;
    if (A != cu_adapt_printed_area(c, a->r.printed.percent) || fabs(pscaled - round(pscaled)) > 1e-6) {
        o->verdict = CU_VERIFY_FAIL;
        snprintf(o->reason, sizeof o->reason,
                 "the setting %.17g m^2 is not the printed opening %.*f %% (%.17g m^2)", A, a->r.printed.digits,
                 a->r.printed.percent, cu_adapt_printed_area(c, a->r.printed.percent));
        return CU_OK;
    }
    double Ac = fmin(A + t->opts.actuator_tol_m2, c->vent_area_max_m2);
    cu_verify_point w[3];
    memset(w, 0, sizeof w);
    if ((st = search_box(x, A, Ac, &a->box, x->o.grid, 1, w, &sims, &o->failed_runs, err)))
        return st;
    /* the worst points again, with error bars */
    if ((st = run(x, A, w[QA].mass_kg, w[QA].velocity_m_s, 1, &o->accel, &sims, err)) ||
        (st = run(x, Ac, w[QC].mass_kg, w[QC].velocity_m_s, 1, &o->clearance, &sims, err)))
        return st;
    if (x->can_tip && (st = run(x, Ac, w[QS].mass_kg, w[QS].velocity_m_s, 1, &o->stability, &sims, err)))
        return st;
    if (!x->can_tip) {
        o->stability.stability = o->stability.err_stability = NAN;
        o->stability.mass_kg = o->stability.velocity_m_s = NAN;
    }
    double ef = x->o.error_factor;
    o->v_accel = !o->accel.ok ? CU_VERIFY_INCONCLUSIVE
                              : judge(o->accel.accel_g, o->accel.err_accel_g, x->lim.accel_limit_g, 0, ef, o->accel.consistent);
    o->v_clearance = judge_clear(x, &o->clearance);
    o->v_stability = judge_stab(x, &o->stability);

    /* the table's own claims: not better than what the inspector finds */
    o->v_claims = CU_VERIFY_PASS;
    char claim[200] = "";
    const cu_adapt_limits *tl = &t->limits;
    int same_clip = tl->clip_cumulative == x->lim.clip_cumulative && tl->clip_duration_s == x->lim.clip_duration_s &&
                    tl->gravity_m_s2 == x->lim.gravity_m_s2;
    double sa = a->r.accel.value, sea = isfinite(a->r.accel.error) ? a->r.accel.error : 0.0;
    if (same_clip && o->accel.ok && isfinite(o->accel.accel_g) &&
        o->accel.accel_g > sa + fmax(x->o.claim_tol_rel * fabs(sa), ef * (o->accel.err_accel_g + sea))) {
        o->v_claims = CU_VERIFY_FAIL;
        snprintf(claim, sizeof claim, "the table states a worst clip of %.5g g, found %.5g g at %.4g kg, %.4g m/s", sa,
                 o->accel.accel_g, o->accel.mass_kg, o->accel.velocity_m_s);
    }
    double sc = a->r.clearance.value, sec = isfinite(a->r.clearance.error) ? a->r.clearance.error : 0.0;
    double ctol = fmax(x->o.claim_tol_rel * c->height_m, ef * (o->clearance.err_clearance_m + sec));
    if (o->clearance.ok && (!isfinite(sc) || o->clearance.clearance_m < sc - ctol)) {
        o->v_claims = CU_VERIFY_FAIL;
        snprintf(claim, sizeof claim, "the table states a smallest clearance of %.5g m, found %.5g m at %.4g kg, %.4g m/s",
                 sc, o->clearance.clearance_m, o->clearance.mass_kg, o->clearance.velocity_m_s);
    }

    /* Eq. 4: estimates in this area's core may get a smaller vent from an overlapping area */
    double Alow = A;
    int na = t->n_mass_areas * t->n_vel_areas;
    for (int j = 0; j < na; j++) {
        const cu_adapt_area *b = &t->areas[j];
        int meets = b->box.m_lo <= a->m_hi && b->box.m_hi >= a->m_lo && b->box.v_lo <= a->v_hi && b->box.v_hi >= a->v_lo;
        if (meets && b->r.area_m2 < Alow)
            Alow = b->r.area_m2;
    }
    o->overlap_area_m2 = Alow;
    o->v_overlap = CU_VERIFY_PASS;
    if (Alow < A) {
        double Alc = fmin(Alow + t->opts.actuator_tol_m2, c->vent_area_max_m2);
        cu_verify_point wl[3];
        memset(wl, 0, sizeof wl);
        /* the constraints that a smaller vent keeps (clearance, tip-over: the safe interval)
         * at the smallest such vent plus the actuator tolerance, over the whole box */
        if ((st = search_box(x, Alc, Alc, &a->box, OVERLAP_GRID, 0, wl, &sims, &o->failed_runs, err)))
            return st;
        /* also at the worst points of the stated setting */
        cu_verify_point p;
        for (int q = QC; q <= QS; q++) {
            if (q == QS && !x->can_tip)
                continue;
            const cu_verify_point *src = q == QC ? &o->clearance : &o->stability;
            if ((st = run(x, Alc, src->mass_kg, src->velocity_m_s, 0, &p, &sims, err)))
                return st;
            if (bad(&p, q) > bad(&wl[q], q))
                wl[q] = p;
        }
        cu_verify_point pc, ps;
        if ((st = run(x, Alc, wl[QC].mass_kg, wl[QC].velocity_m_s, 1, &pc, &sims, err)))
            return st;
        o->v_overlap = judge_clear(x, &pc);
        /* The acceleration limit is not kept by a smaller vent: every smaller vent handed out is
         * checked itself, over where its estimates' true values lie -- the part of this core
         * inside that area's box, enlarged by the estimation errors (masses and speeds > 0). */
        for (int j = 0; j < na && isfinite(x->lim.accel_limit_g); j++) {
            const cu_adapt_area *b = &t->areas[j];
            int meets = b->box.m_lo <= a->m_hi && b->box.m_hi >= a->m_lo && b->box.v_lo <= a->v_hi && b->box.v_hi >= a->v_lo;
            if (!meets || !(b->r.area_m2 < A))
                continue;
            double m0 = fmax(a->m_lo, b->box.m_lo), m1 = fmin(a->m_hi, b->box.m_hi);
            double v0 = fmax(a->v_lo, b->box.v_lo), v1 = fmin(a->v_hi, b->box.v_hi);
            cu_adapt_box R = {fmax(m0 - t->delta_kg, 1e-3 * m0), m1 + t->delta_kg, fmax(v0 - t->epsilon_m_s, 1e-3 * v0),
                              v1 + t->epsilon_m_s};
            cu_verify_point wa[3], pa;
            memset(wa, 0, sizeof wa);
            double Aj = b->r.area_m2;
            if ((st = search_box(x, Aj, Aj, &R, OVERLAP_GRID, 0, wa, &sims, &o->failed_runs, err)) ||
                (st = run(x, Aj, wa[QA].mass_kg, wa[QA].velocity_m_s, 1, &pa, &sims, err)))
                return st;
            o->v_overlap = worse(o->v_overlap, !pa.ok ? CU_VERIFY_INCONCLUSIVE
                                                      : judge(pa.accel_g, pa.err_accel_g, x->lim.accel_limit_g, 0,
                                                              x->o.error_factor, pa.consistent));
        }
        if (x->can_tip) {
            if ((st = run(x, Alc, wl[QS].mass_kg, wl[QS].velocity_m_s, 1, &ps, &sims, err)))
                return st;
            o->v_overlap = worse(o->v_overlap, judge_stab(x, &ps));
        }
    }

    o->verdict = worse(worse(o->v_accel, o->v_clearance),
                       worse(o->v_stability, worse(x->own_table ? CU_VERIFY_PASS : o->v_claims, o->v_overlap)));
    if (o->failed_runs && o->verdict == CU_VERIFY_PASS)
        o->verdict = CU_VERIFY_INCONCLUSIVE;
    if (o->v_clearance != CU_VERIFY_PASS)
        snprintf(o->reason, sizeof o->reason, "%s: clearance %.5g m (+- %.2g) at %.4g kg, %.4g m/s, margin %.4g m",
                 o->clearance.ground_contact ? "ground contact" : "clearance", o->clearance.clearance_m,
                 o->clearance.err_clearance_m, o->clearance.mass_kg, o->clearance.velocity_m_s,
                 x->lim.clearance_margin_m);
    else if (o->v_stability != CU_VERIFY_PASS)
        snprintf(o->reason, sizeof o->reason, "stability margin %.4g (+- %.2g) at %.4g kg, %.4g m/s, limit %.4g",
                 o->stability.stability, o->stability.err_stability, o->stability.mass_kg, o->stability.velocity_m_s,
                 x->lim.stability_margin);
    else if (o->v_accel != CU_VERIFY_PASS)
        snprintf(o->reason, sizeof o->reason, "clip acceleration %.5g g (+- %.2g) at %.4g kg, %.4g m/s, limit %.4g g",
                 o->accel.accel_g, o->accel.err_accel_g, o->accel.mass_kg, o->accel.velocity_m_s, x->lim.accel_limit_g);
    else if (o->v_claims == CU_VERIFY_FAIL && !x->own_table) /* adapt's own: raised, not a reason */
        snprintf(o->reason, sizeof o->reason, "%s", claim);
    else if (o->v_overlap != CU_VERIFY_PASS)
        snprintf(o->reason, sizeof o->reason,
                 "the overlap rule gives estimates in this area %.6g m^2, which violates a constraint in its box", Alow);
    else if (o->failed_runs)
        snprintf(o->reason, sizeof o->reason, "%d runs did not finish", o->failed_runs);
    else
        snprintf(o->reason, sizeof o->reason, "clip %.4g g <= %.4g g, clearance %.4g m, by more than the errors",
                 o->accel.accel_g, x->lim.accel_limit_g, o->clearance.clearance_m);
    o->sims = sims;
    return CU_OK;
}

static cu_status verify_area(void *data, int i, cu_error *err)
{
    vctx x = *(const vctx *)data;
    x.gc = cu_geom_cache_alloc();
    x.mws = cu_metrics_ws_alloc();
    cu_status st = verify_area_on(&x, i, &x.out[i], err);
    cu_geom_cache_free(x.gc);
    cu_metrics_ws_free(x.mws);
    return st;
}

/* ---- table-wide checks ------------------------------------------------------------------- */

static int close_to(double a, double b) { return fabs(a - b) <= 1e-9 * fmax(1.0, fmax(fabs(a), fabs(b))); }

static void check_coverage(const cu_adapt_table *t, cu_verify_result *r)
{
    r->coverage_ok = 1;
    snprintf(r->coverage_note, sizeof r->coverage_note,
             "%d x %d areas tile %.4g-%.4g kg x %.4g-%.4g m/s without gaps; every box is its area enlarged by "
             "+-%.3g kg, +-%.3g m/s",
             t->n_mass_areas, t->n_vel_areas, t->mass_min_kg, t->mass_max_kg, t->vel_min_m_s, t->vel_max_m_s,
             t->delta_kg, t->epsilon_m_s);
    const double *me = t->mass_edges_kg, *ve = t->vel_edges_m_s;
    if (!close_to(me[0], t->mass_min_kg) || !close_to(me[t->n_mass_areas], t->mass_max_kg) ||
        !close_to(ve[0], t->vel_min_m_s) || !close_to(ve[t->n_vel_areas], t->vel_max_m_s)) {
        r->coverage_ok = 0;
        snprintf(r->coverage_note, sizeof r->coverage_note, "the area edges do not span the declared domain");
        return;
    }
    for (int k = 0; k < t->n_mass_areas; k++)
        if (!(me[k + 1] > me[k])) {
            r->coverage_ok = 0;
            snprintf(r->coverage_note, sizeof r->coverage_note, "mass edges not increasing at %d", k);
            return;
        }
    for (int l = 0; l < t->n_vel_areas; l++)
        if (!(ve[l + 1] > ve[l])) {
            r->coverage_ok = 0;
            snprintf(r->coverage_note, sizeof r->coverage_note, "velocity edges not increasing at %d", l);
            return;
        }
    int na = t->n_mass_areas * t->n_vel_areas;
    for (int i = 0; i < na; i++) {
        const cu_adapt_area *a = &t->areas[i];
        int k = a->k, l = a->l;
        if (!close_to(a->m_lo, me[k]) || !close_to(a->m_hi, me[k + 1]) || !close_to(a->v_lo, ve[l]) ||
            !close_to(a->v_hi, ve[l + 1])) {
            r->coverage_ok = 0;
            snprintf(r->coverage_note, sizeof r->coverage_note, "area (%d,%d) is not the cell between its edges (a gap or an overlap)",
                     k + 1, l + 1);
            return;
        }
        /* the box must hold every true value within the estimation error of its core (masses and
         * speeds kept positive) */
        double need_m = fmax(a->m_lo - t->delta_kg, 1e-3 * a->m_lo), need_v = fmax(a->v_lo - t->epsilon_m_s, 1e-3 * a->v_lo);
        double tol = 1e-9;
        if (a->box.m_lo > need_m + tol * fmax(1, need_m) || a->box.m_hi < a->m_hi + t->delta_kg - tol * fmax(1, a->m_hi) ||
            a->box.v_lo > need_v + tol * fmax(1, need_v) || a->box.v_hi < a->v_hi + t->epsilon_m_s - tol * fmax(1, a->v_hi)) {
            r->coverage_ok = 0;
            snprintf(r->coverage_note, sizeof r->coverage_note,
                     "area (%d,%d)'s box does not cover its core enlarged by the estimation errors", k + 1, l + 1);
            return;
        }
    }
}

static cu_status verify_areas(const cu_adapt_table *t, const cu_cushion *cushion, vctx *xp, cu_verify_result *r,
                              cu_error *err);

static void vctx_init(vctx *x, const cu_adapt_table *t, const cu_verify_opts *o, cu_verify_result *r)
{
    memset(r, 0, sizeof *r);
    memset(x, 0, sizeof *x);
    x->t = t;
    x->o = *o;
    if (x->o.grid < 2)
        x->o.grid = 2;
    if (x->o.grid > GRID_MAX)
        x->o.grid = GRID_MAX;
}

/* The scene of x at cushion c: the table's scene with that cushion (its gravity the table's). */
static void vctx_at(vctx *x, const cu_cushion *c)
{
    cu_adapt_table_scene(x->t, c, &x->base);
    x->base.ambient.gravity_m_s2 = x->t->ambient.gravity_m_s2;
    x->can_tip = cu_tipover_applicable(&x->base);
}

/* ---- the parameter box --------------------------------------------------------------------- */

static int rank(cu_verify_verdict v) { return v == CU_VERIFY_FAIL ? 2 : v == CU_VERIFY_INCONCLUSIVE ? 1 : 0; }

/* A parameter point as text, for a reason: "(0.0551, 1.2)". */
static void point_text(const double *x, int n, char *buf, size_t len)
{
    size_t k = 0;
    buf[0] = '\0';
    for (int i = 0; i < n && k + 1 < len; i++) {
        int w = snprintf(buf + k, len - k, "%s%.6g", i ? ", " : "(", x[i]);
        if (w < 0)
            return;
        k += (size_t)w;
    }
    if (k + 1 < len)
        snprintf(buf + k, len - k, ")");
}

/* Area results at parameter point k (b; k = -1: a point of the inspector's search) with values
 * x[0..n-1] into the area's worst so far (a).  Each worst figure keeps where in the box it lies. */
static void merge_area(cu_verify_area *a, const cu_verify_area *b, int k, const double *x, int n)
{
    size_t xs = (size_t)n * sizeof *x;
    a->sims += b->sims;
    a->failed_runs += b->failed_runs;
    if (b->accel.ok && (!a->accel.ok || b->accel.accel_g > a->accel.accel_g || isnan(a->accel.accel_g))) {
        a->accel = b->accel;
        a->worst_point[QA] = k;
        memcpy(a->worst_x[QA], x, xs);
    }
    if (b->clearance.ok && (!a->clearance.ok || b->clearance.clearance_m < a->clearance.clearance_m)) {
        a->clearance = b->clearance;
        a->worst_point[QC] = k;
        memcpy(a->worst_x[QC], x, xs);
    }
    if (b->stability.ok && isfinite(b->stability.stability) &&
        (!a->stability.ok || !(b->stability.stability >= a->stability.stability))) {
        a->stability = b->stability;
        a->worst_point[QS] = k;
        memcpy(a->worst_x[QS], x, xs);
    }
    a->v_accel = worse(a->v_accel, b->v_accel);
    a->v_clearance = worse(a->v_clearance, b->v_clearance);
    a->v_stability = worse(a->v_stability, b->v_stability);
    a->v_claims = worse(a->v_claims, b->v_claims);
    a->v_overlap = worse(a->v_overlap, b->v_overlap);
    a->overlap_area_m2 = fmin(a->overlap_area_m2, b->overlap_area_m2);
    if (rank(b->verdict) > rank(a->verdict)) {
        a->verdict = b->verdict;
        a->point = k;
        memcpy(a->point_x, x, xs);
        if (k >= 0) {
            snprintf(a->reason, sizeof a->reason, "parameter point %d: %.290s", k, b->reason);
        } else {
            char pt[120];
            point_text(x, n, pt, sizeof pt);
            snprintf(a->reason, sizeof a->reason, "parameter point %.60s of the inspector's search: %.200s", pt,
                     b->reason);
        }
    }
}

static void tally(const cu_adapt_table *t, cu_verify_result *r)
{
    r->n_pass = r->n_fail = r->n_inconclusive = 0;
    r->overlap_ok = 1;
    for (int i = 0; i < r->n_areas; i++) {
        const cu_verify_area *a = &r->areas[i];
        r->n_pass += a->verdict == CU_VERIFY_PASS;
        r->n_fail += a->verdict == CU_VERIFY_FAIL;
        r->n_inconclusive += a->verdict == CU_VERIFY_INCONCLUSIVE;
        if (a->v_overlap != CU_VERIFY_PASS)
            r->overlap_ok = 0;
    }
    (void)t;
    r->verdict = CU_VERIFY_PASS;
    if (r->n_inconclusive)
        r->verdict = CU_VERIFY_INCONCLUSIVE;
    if (r->n_fail || !r->coverage_ok || !r->provenance_ok || !r->overlap_ok || !r->box_ok)
        r->verdict = CU_VERIFY_FAIL;
}

/* The points to check at: the box's grid set (rebuilt here), then the points the table says its
 * local search added (only when the box is the table's own: they are points of that box). */
static cu_status box_points(const cu_adapt_table *t, const cu_adapt_pbox *box, int added, cu_verify_result *r,
                            cu_error *err)
{
    const cu_uncert *u = &box->u;
    int ng = cu_adapt_unc_n_points(u);
    int na = added && t->pbox ? t->pbox->n_points - t->pbox->n_grid_points : 0;
    r->n_params = u->n;
    r->n_grid_points = ng;
    r->n_points = ng + na;
    for (int i = 0; i < u->n; i++)
        snprintf(r->param_keys[i], sizeof r->param_keys[i], "%s", u->p[i].key);
    r->points = calloc((size_t)r->n_points * (size_t)u->n, sizeof *r->points);
    if (!r->points)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (parameter points)");
    for (int k = 0; k < ng; k++)
        cu_adapt_unc_point(u, k, r->points + (size_t)k * (size_t)u->n);
    for (int k = 0; k < na; k++)
        memcpy(r->points + (size_t)(ng + k) * (size_t)u->n,
               t->pbox->points + (size_t)(t->pbox->n_grid_points + k) * (size_t)u->n, (size_t)u->n * sizeof(double));
    return CU_OK;
}

/* Does the table's list of grid points follow from its own box? */
static int table_grid_consistent(const cu_adapt_pbox *b)
{
    int ng = cu_adapt_unc_n_points(&b->u), n = b->u.n;
    if (b->n_grid_points != ng || b->n_points < ng)
        return 0;
    for (int k = 0; k < ng; k++) {
        double x[CU_UNC_MAX_PARAMS];
        cu_adapt_unc_point(&b->u, k, x);
        for (int i = 0; i < n; i++)
            if (x[i] != b->points[(size_t)k * (size_t)n + (size_t)i])
                return 0;
    }
    return 1;
}

/* ---- the inspector's verification of a table ----------------------------------------------- */

/* ---- the inspector's own search over the parameter box -------------------------------------- */

/* What every area's search shares (read only inside the tasks). */
typedef struct {
    const vctx *x;                 /* the limits, options and table; its scene is set per point */
    const cu_cushion *trusted;     /* the cushion the box's parameters are applied to */
    const cu_uncert *u;
    cu_verify_result *r;
    int evals;                     /* per quantity */
    int can_tip;                   /* the nominal scene can tip: its stability margin is searched */
    long *runs;                    /* per area: the runs its search made (each once) */
} box_search;

/* One quantity's search of one area (one task's). */
typedef struct {
    const box_search *bs;
    int i, q;
    cu_verify_area *a;             /* the area's result: every point evaluated is merged into it */
    cu_verify_search *s;
    const double *x0;              /* this search's start, a point of the checked set */
    int cap;                       /* room in a->search_x and vals, points */
    double *vals;                  /* the three quantities at each point of a->search_x */
    cu_status st;
    cu_error *err;
} point_search;

/* The quantity q of an area's check at one cushion, as the inspector judges it (the worst point
 * re-run with error bars); NaN when that run did not finish (the worst there is). */
static double area_value(const cu_verify_area *b, int q)
{
    const cu_verify_point *p = q == QA ? &b->accel : q == QC ? &b->clearance : &b->stability;
    if (!p->ok)
        return NAN;
    return q == QA ? p->accel_g : q == QC ? p->clearance_m : p->stability;
}

/* v worse than w for quantity q (acceleration up, margins down, NaN the worst) */
static int value_worse(int q, double v, double w)
{
    if (isnan(v))
        return !isnan(w);
    if (isnan(w))
        return 0;
    return q == QA ? v > w : v < w;
}

/* One point of the box: the area's whole check at the cushion of x (verify_area_on, with runs
 * shared only among this point's own runs: the memo's key is the vent, mass and speed, not the
 * cushion), merged into the area's result -- the point joins the checked set. */
static double search_obj(const double *xp, void *data, int *stop)
{
    point_search *ps = data;
    const box_search *bs = ps->bs;
    int n = bs->u->n;
    /* A point already checked is not run again (the same cushion gives the same runs): the start
     * -- NLopt's first evaluation, the point of the checked set where the quantity is worst, to
     * the rounding of the search's scaling -- and a point an earlier search of this area visited. */
    int at_start = 1;
    for (int i = 0; i < n; i++) {
        double lo, hi;
        cu_uparam_box(bs->u, i, &lo, &hi);
        at_start &= fabs(xp[i] - ps->x0[i]) <= 1e-12 * fmax(hi - lo, fabs(ps->x0[i]));
    }
    if (at_start && !isnan(ps->s->start_value))
        return ps->q == QA ? -ps->s->start_value : ps->s->start_value;
    for (int k = 0; k < ps->a->search_points; k++)
        if (!memcmp(ps->a->search_x + (size_t)k * (size_t)n, xp, (size_t)n * sizeof *xp)) {
            double v = ps->vals[3 * k + ps->q];
            return isnan(v) ? NAN : ps->q == QA ? -v : v;
        }
    vctx *x = malloc(sizeof *x); /* a scene is large; this runs inside NLopt on a task's stack */
    cu_verify_area *b = malloc(sizeof *b);
    cu_cushion *ck = malloc(sizeof *ck);
    if (!x || !b || !ck) {
        free(x), free(b), free(ck);
        ps->st = cu_error_set(ps->err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (verification search)");
        *stop = 1;
        return NAN;
    }
    *x = *bs->x;
    if ((ps->st = cu_adapt_unc_apply_cushion(bs->u, xp, bs->trusted, ck, ps->err))) {
        free(x), free(b), free(ck);
        *stop = 1;
        return NAN;
    }
    vctx_at(x, ck);
    x->memo = cu_adapt_memo_alloc(sizeof(cu_verify_point));
    x->gc = cu_geom_cache_alloc(); /* per point: its tables are of this cushion */
    x->mws = cu_metrics_ws_alloc();
    ps->st = verify_area_on(x, ps->i, b, ps->err);
    if (x->memo)
        bs->runs[ps->i] += cu_adapt_memo_cost(x->memo);
    else
        bs->runs[ps->i] = -1;
    cu_adapt_memo_free(x->memo);
    cu_geom_cache_free(x->gc);
    cu_metrics_ws_free(x->mws);
    free(x), free(ck);
    if (ps->st) {
        free(b);
        *stop = 1;
        return NAN;
    }
    cu_verify_area *a = ps->a;
    if (a->search_points == ps->cap) {
        int cap = ps->cap ? 2 * ps->cap : 16;
        double *nx = realloc(a->search_x, (size_t)cap * (size_t)n * sizeof *nx);
        if (nx)
            a->search_x = nx;
        double *nv = nx ? realloc(ps->vals, (size_t)cap * 3 * sizeof *nv) : NULL;
        if (!nv) {
            free(b);
            ps->st = cu_error_set(ps->err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (verification search)");
            *stop = 1;
            return NAN;
        }
        ps->vals = nv;
        ps->cap = cap;
    }
    for (int q = 0; q < 3; q++)
        ps->vals[3 * a->search_points + q] = area_value(b, q);
    memcpy(a->search_x + (size_t)a->search_points * (size_t)n, xp, (size_t)n * sizeof *xp);
    a->search_points++;
    a->search_sims += b->sims;
    ps->s->evals++;
    merge_area(a, b, -1, xp, n);
    double v = area_value(b, ps->q);
    if (value_worse(ps->q, v, ps->s->value)) {
        ps->s->value = v;
        memcpy(ps->s->x, xp, (size_t)n * sizeof *xp);
    }
    /* a FAIL cannot be made worse: the search has what it needs */
    if (b->verdict == CU_VERIFY_FAIL)
        *stop = 1;
    free(b);
    if (isnan(v))
        return NAN;
    return ps->q == QA ? -v : v; /* the search minimises: the acceleration up, the margins down */
}

/* Area i's searches, one per deciding quantity, each from the point of the checked set where that
 * quantity is worst for the area as the grid (and the table's listed points) left it. */
static cu_status search_area(void *data, int i, cu_error *err)
{
    const box_search *bs = data;
    cu_verify_area *a = &bs->r->areas[i];
    int n = bs->u->n;
    static const char *const names[3] = {"clip acceleration", "clearance", "stability margin"};
    int start[3];
    double x0[3][CU_UNC_MAX_PARAMS];
    for (int q = 0; q < 3; q++) {
        cu_verify_search *s = &a->search[q];
        memset(s, 0, sizeof *s);
        start[q] = a->worst_point[q];
        memcpy(x0[q], a->worst_x[q], sizeof x0[q]);
        s->start_point = start[q];
        s->start_value = s->value = area_value(a, q);
        memcpy(s->x, x0[q], sizeof s->x);
    }
    if (bs->evals <= 0) {
        snprintf(a->search_note, sizeof a->search_note, "no search over the parameter box (0 evaluations asked)");
        return CU_OK;
    }
    if (a->verdict == CU_VERIFY_FAIL) {
        /* nothing the search finds can make the verdict worse; its runs would buy nothing */
        snprintf(a->search_note, sizeof a->search_note, "not searched: the area fails already at parameter point %d",
                 a->point);
        return CU_OK;
    }
    point_search ps = {.bs = bs, .i = i, .a = a, .err = err};
    int searched = 0;
    for (int q = 0; q < 3 && a->verdict != CU_VERIFY_FAIL; q++) {
        /* an acceleration without a limit decides nothing; a scene that cannot tip has no margin */
        if (q == QA && !isfinite(bs->x->lim.accel_limit_g))
            continue;
        if (q == QS && (!bs->can_tip || isnan(a->search[QS].start_value)))
            continue;
        ps.q = q;
        ps.s = &a->search[q];
        ps.x0 = x0[q];
        ps.s->searched = 1;
        searched++;
        cu_unc_local_search(bs->u, x0[q], bs->evals, search_obj, &ps);
        if (ps.st) {
            free(ps.vals);
            return ps.st;
        }
    }
    free(ps.vals);
    /* a point one search visited counts for every quantity: each reports the worst found */
    for (int q = 0; q < 3; q++) {
        cu_verify_search *s = &a->search[q];
        double v = area_value(a, q);
        if (s->searched && a->worst_point[q] < 0 && value_worse(q, v, s->value)) {
            s->value = v;
            memcpy(s->x, a->worst_x[q], (size_t)n * sizeof *s->x);
        }
    }
    char found[160] = "";
    for (int q = 0; q < 3; q++)
        if (a->search[q].searched && value_worse(q, a->search[q].value, a->search[q].start_value)) {
            char pt[80];
            point_text(a->search[q].x, n, pt, sizeof pt);
            snprintf(found, sizeof found, "; worse %s than the grid's %.5g: %.5g at %s", names[q],
                     a->search[q].start_value, a->search[q].value, pt);
            break;
        }
    snprintf(a->search_note, sizeof a->search_note, "%d search%s, %d points evaluated%.120s", searched,
             searched == 1 ? "" : "es", a->search_points, found[0] ? found : "; none worse than the checked set");
    return CU_OK;
}

static cu_status verify_over_box(const cu_adapt_table *t, const cu_cushion *trusted, const cu_adapt_pbox *box,
                                 int added, vctx *x, cu_verify_result *r, cu_error *err)
{
    cu_status st;
    if (!box) {
        r->n_points = 1;
        return verify_areas(t, trusted, x, r, err);
    }
    if ((st = box_points(t, box, added, r, err)))
        return st;
    int n = box->u.n;
    cu_verify_result rk;
    for (int k = 0; k < r->n_points; k++) {
        cu_cushion ck;
        const double *xk = r->points + (size_t)k * (size_t)n;
        if ((st = cu_adapt_unc_apply_cushion(&box->u, xk, trusted, &ck, err)))
            return st;
        cu_verify_result *dst = k == 0 ? r : &rk;
        if (k > 0) {
            memset(&rk, 0, sizeof rk);
            rk.provenance_ok = rk.box_ok = 1;
        }
        st = verify_areas(t, &ck, x, dst, err);
        if (st) {
            if (k > 0)
                cu_verify_result_free(&rk);
            return st;
        }
        if (k == 0) {
            /* the nominal point's figures are where the worst ones lie so far */
            for (int i = 0; i < r->n_areas; i++) {
                cu_verify_area *a = &r->areas[i];
                memcpy(a->point_x, xk, (size_t)n * sizeof *xk);
                for (int q = 0; q < 3; q++)
                    memcpy(a->worst_x[q], xk, (size_t)n * sizeof *xk);
            }
        } else {
            for (int i = 0; i < r->n_areas; i++)
                merge_area(&r->areas[i], &rk.areas[i], k, xk, n);
            r->sims += rk.sims;
            r->sims_run = r->sims_run >= 0 && rk.sims_run >= 0 ? r->sims_run + rk.sims_run : -1;
            cu_verify_result_free(&rk);
        }
    }

    /* The inspector's own search between the points: the grid misses a worst case inside the box
     * (a pocket), and the table's listed points are the manufacturer's word -- deleted, or from a
     * weaker search, they prove nothing.  Each area's searches run inside its own task, so the
     * results are the same for any number of threads. */
    r->local_evals = x->o.local_evals >= 0 ? x->o.local_evals
                                           : box->u.robust_local_evals > CU_VERIFY_LOCAL_EVALS_MIN
                                                 ? box->u.robust_local_evals
                                                 : CU_VERIFY_LOCAL_EVALS_MIN;
    vctx nominal = *x;
    vctx_at(&nominal, trusted);
    long *runs = calloc((size_t)(r->n_areas > 0 ? r->n_areas : 1), sizeof *runs);
    if (!runs)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (verification search)");
    box_search bs = {.x = x, .trusted = trusted, .u = &box->u, .r = r, .evals = r->local_evals,
                     .can_tip = nominal.can_tip, .runs = runs};
    st = cu_adapt_parallel(r->n_areas, x->o.jobs, search_area, &bs, "verify: search over the parameter box",
                           cu_progress_report, x->o.progress, err);
    for (int i = 0; i < r->n_areas; i++) {
        const cu_verify_area *a = &r->areas[i];
        r->search_points += a->search_points;
        r->search_sims += a->search_sims;
        r->sims += a->search_sims;
        r->sims_run = r->sims_run >= 0 && runs[i] >= 0 ? r->sims_run + runs[i] : -1;
    }
    free(runs);
    if (st)
        return st;

    /* a PASS holds at every point: its figures are the worst over them, say so */
    for (int i = 0; i < r->n_areas; i++) {
        cu_verify_area *a = &r->areas[i];
        if (a->verdict == CU_VERIFY_PASS)
            snprintf(a->reason, sizeof a->reason,
                     "at all %d parameter points and %d of the inspector's search: clip %.4g g, clearance %.4g m at "
                     "worst, by more than the errors",
                     r->n_points, a->search_points, a->accel.accel_g, a->clearance.clearance_m);
    }
    return CU_OK;
}

/* Without a case the fitted values are the table's word; where the model file the table names
 * is at hand, it must be that file (SHA-256) and hold those values, bit for bit -- an edited
 * fitted value would put another cushion under every check.  Not at hand: said, not assumed. */
static int model_file_check(const cu_adapt_pbox *box, cu_verify_result *r)
{
    size_t len = strlen(r->box_note);
    char sha[65];
    cu_error e;
    cu_error_clear(&e);
    if (cu_sha256_file(box->model_path, sha, &e) != CU_OK) {
        snprintf(r->box_note + len, sizeof r->box_note - len,
                 "; the model file %s is not at hand: its fitted values are the table's word", box->model_path);
        return 0;
    }
    if (strcmp(sha, box->model_sha256)) {
        r->box_ok = 0;
        snprintf(r->box_note + len, sizeof r->box_note - len, "; the model file %s is not the one the table names",
                 box->model_path);
        return 0;
    }
    cu_calibrated *cal = calloc(1, sizeof *cal);
    if (!cal || cu_calibrated_load(box->model_path, cal, &e) != CU_OK) {
        r->box_ok = 0;
        snprintf(r->box_note + len, sizeof r->box_note - len, "; the model file %s cannot be read", box->model_path);
        free(cal);
        return 0;
    }
    int same = cal->n == box->model_n;
    for (int j = 0; same && j < box->model_n; j++)
        same = cal->param[j] == box->model_param[j] && cal->value[j] == box->model_value[j];
    if (!same) {
        r->box_ok = 0;
        snprintf(r->box_note + len, sizeof r->box_note - len,
                 "; the table's fitted values are not those of its model file %s", box->model_path);
    }
    cu_calibrated_free(cal);
    free(cal);
    return same;
}

cu_status cu_adapt_verify(const cu_adapt_table *t, const char *cushion_path, const char *standard_path,
                          const cu_verify_opts *o, cu_verify_result *r, cu_error *err)
{
    vctx x;
    vctx_init(&x, t, o, r);
    r->box_ok = 1;
    cu_status st = CU_OK;
    cu_adapt_case *cs = NULL;
    cu_adapt_pbox *case_box = NULL;
    if (o->case_path) {
        /* the inspector's own case: its box and model, read by adapt's loader */
        if (!(cs = malloc(sizeof *cs)))
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (case)");
        if ((st = cu_adapt_case_load(o->case_path, cs, err)))
            goto out;
        if (!cs->cushion_path[0] && !cushion_path) {
            st = cu_error_set(err, CU_EINPUT, o->case_path, 0, 0, "adapt.cushion",
                              "the case's cushion is inline: give the cushion file with --cushion");
            goto out;
        }
        if (!cushion_path)
            cushion_path = cs->cushion_path;
        snprintf(r->case_path, sizeof r->case_path, "%s", o->case_path);
        snprintf(r->case_sha256, sizeof r->case_sha256, "%s", cs->case_sha256);
        int oom = 0;
        case_box = cu_adapt_pbox_from_case(cs, &oom);
        if (oom) {
            st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (parameter box)");
            goto out;
        }
    }
    cu_cushion cushion;
    cu_ambient amb;
    cu_ambient_default(&amb);
    if ((st = cu_cushion_load(cushion_path, &cushion, &amb, err)))
        goto out;
    char sha[65];
    if ((st = cu_sha256_file(cushion_path, sha, err)))
        goto out;
    if (cs && cs->cushion_path[0] && strcmp(sha, cs->cushion_sha256)) {
        st = cu_error_set(err, CU_EINPUT, o->case_path, 0, 0, "adapt.cushion",
                          "the case names the cushion file %s (SHA-256 %.16s...), not %s (%.16s...)", cs->cushion_path,
                          cs->cushion_sha256, cushion_path, sha);
        goto out;
    }
    snprintf(r->cushion_path, sizeof r->cushion_path, "%s", cushion_path);
    snprintf(r->cushion_sha256, sizeof r->cushion_sha256, "%s", sha);
    char msg[256];
    r->provenance_ok = 1;
    int mism = cu_adapt_table_cushion_matches(t, &cushion, msg, sizeof msg);
    if (strcmp(sha, t->cushion_sha256)) {
        r->provenance_ok = 0;
        snprintf(r->provenance_note, sizeof r->provenance_note,
                 "the cushion file's SHA-256 %.16s... is not the table's %.16s...: the table was made for another file%s%s",
                 sha, t->cushion_sha256, mism ? "; " : "", mism ? msg : "");
    } else if (mism) {
        r->provenance_ok = 0;
        snprintf(r->provenance_note, sizeof r->provenance_note, "%s", msg);
    } else {
        snprintf(r->provenance_note, sizeof r->provenance_note, "cushion file SHA-256 %.16s... as in the table", sha);
    }
    /* The inspector's own case must be the case the table was made from: its domain, estimation
     * errors, areas, impactor, position, ground and solver decide what the table has to cover,
     * and only the box, model and limits are compared below -- a case widened to 14 m/s passed a
     * table made for 11 m/s.  Any edit of the case file is a FAIL here (make the table again). */
    if (cs && strcmp(cs->case_sha256, t->case_sha256)) {
        r->provenance_ok = 0;
        snprintf(r->provenance_note, sizeof r->provenance_note,
                 "the case file's SHA-256 %.16s... is not the table's %.16s...: the table was made from another "
                 "case (domain, errors, areas, scene) -- make it again from this one",
                 cs->case_sha256, t->case_sha256[0] ? t->case_sha256 : "(none recorded)");
    }
    x.lim = t->limits;
    snprintf(r->limits_note, sizeof r->limits_note, "limits as stated in the table (no standard given)");
    /* the inspector's case names its standard: its limits, not the table's word for them
     * (a standard given explicitly decides) */
    int case_limits = cs && !standard_path;
    if (case_limits && cs->standard_path[0])
        standard_path = cs->standard_path;
    if (standard_path) {
        cu_standard *std = malloc(sizeof *std);
        if (!std) {
            st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (standard)");
            goto out;
        }
        if ((st = cu_standard_load(standard_path, std, err)) || (st = cu_sha256_file(standard_path, sha, err))) {
            free(std);
            goto out;
        }
        snprintf(r->standard_path, sizeof r->standard_path, "%s", standard_path);
        snprintf(r->standard_sha256, sizeof r->standard_sha256, "%s", sha);
        if ((st = cu_adapt_limits_from_standard(std, &x.lim, err))) {
            free(std);
            goto out;
        }
        x.o.error_factor = std->error_factor.value > 0 ? std->error_factor.value : o->error_factor;
        snprintf(r->limits_note, sizeof r->limits_note, "limits of the standard %.150s%s", std->name,
                 t->standard_sha256[0] && strcmp(sha, t->standard_sha256) ? " (not the standard file the table names)" : "");
        free(std);
        size_t len = strlen(r->provenance_note);
        snprintf(r->provenance_note + len, sizeof r->provenance_note - len, "; standard file %s",
                 !t->standard_sha256[0] ? "given, the table names none"
                 : strcmp(sha, t->standard_sha256) ? "differs from the table's" : "as in the table");
    }
    if (case_limits) {
        /* the case's own limits: its standard's with the case's `limits:` overrides */
        x.lim = cs->limits;
        snprintf(r->limits_note, sizeof r->limits_note, "limits of the case %.150s (%.120s)", o->case_path,
                 cs->limits_source);
    }

    /* the box, and the cushion it applies to */
    const cu_adapt_pbox *box = cs ? case_box : t->pbox;
    int added = 1; /* the table's added points are points of the box checked over */
    if (cs) {
        r->box_from_case = 1;
        char why[400];
        if (cu_adapt_pbox_differs(t->pbox, case_box, why, sizeof why)) {
            r->box_ok = 0;
            added = 0;
            snprintf(r->box_note, sizeof r->box_note,
                     "the table's parameter box is not the case's: %.300s; checked over the case's", why);
        } else {
            snprintf(r->box_note, sizeof r->box_note, "%s", box ? "the table's parameter box is the case's"
                                                                : "no parameter uncertainty, in the table or the case");
        }
    } else {
        snprintf(r->box_note, sizeof r->box_note, "%s",
                 box ? "the table's own parameter box (no case file given to compare it with)"
                     : "no parameter uncertainty in the table");
    }
    if (t->pbox && !table_grid_consistent(t->pbox)) {
        r->box_ok = 0;
        size_t len = strlen(r->box_note);
        snprintf(r->box_note + len, sizeof r->box_note - len, "; the table's grid points are not those of its box");
    }
    cu_cushion trusted = cushion;
    int checked = 0; /* the table's fitted values found in its model file */
    if (box && box->model_n > 0) {
        if (cs) {
            trusted = cs->base.cushion; /* the same file (SHA-256 above), fitted by the case's loader */
            snprintf(r->model_path, sizeof r->model_path, "%s", cs->model_path);
        } else {
            cu_cal_apply(&cushion, box->model_param, box->model_value, box->model_n, &trusted);
            snprintf(r->model_path, sizeof r->model_path, "%s", box->model_path);
            checked = model_file_check(box, r);
        }
        snprintf(r->model_sha256, sizeof r->model_sha256, "%s", box->model_sha256);
        size_t len = strlen(r->box_note);
        snprintf(r->box_note + len, sizeof r->box_note - len, "; the cushion takes the fitted values of %s (%s)",
                 r->model_path, cs ? "loaded and checked from the case's model file"
                                   : checked ? "as the table records them, found in that file"
                                             : "as the table records them");
    }
    /* The box's nominal point is the cushion as it is: a nominal value of an absolute key that is
     * not the trusted cushion's would put another cushion at point 0 (a hand edit of the table's
     * box, or a table made for an edited cushion file with the same name) */
    if (box) {
        cu_scene ts;
        cu_adapt_table_scene(t, &trusted, &ts);
        for (int i = 0; i < box->u.n; i++) {
            const cu_uparam *p = &box->u.p[i];
            double v = p->relative ? 1.0 : cu_uparam_get(p, &ts);
            if (v != p->nominal) {
                r->box_ok = 0;
                size_t len = strlen(r->box_note);
                snprintf(r->box_note + len, sizeof r->box_note - len,
                         "; the box's nominal %s = %.17g is not the cushion's %.17g", p->key, p->nominal, v);
            }
        }
    }
    st = verify_over_box(t, &trusted, box, added, &x, r, err);
    if (!st)
        tally(t, r);
out:
    cu_adapt_pbox_free(case_box);
    free(cs);
    return st;
}

void cu_verify_worst_from_point(cu_adapt_worst *w, const cu_verify_point *p, double value, double error)
{
    w->value = value;
    w->error = error;
    w->mass_kg = p->mass_kg;
    w->velocity_m_s = p->velocity_m_s;
    w->end = p->end;
}

cu_status cu_adapt_verify_areas(const cu_adapt_table *t, const cu_cushion *cushion, const cu_verify_opts *o,
                                cu_verify_result *r, cu_error *err)
{
    vctx x;
    vctx_init(&x, t, o, r);
    x.lim = t->limits;
    x.own_table = 1;
    r->provenance_ok = r->box_ok = 1;
    snprintf(r->provenance_note, sizeof r->provenance_note, "the cushion the table was computed for");
    snprintf(r->limits_note, sizeof r->limits_note, "limits as stated in the table");
    snprintf(r->box_note, sizeof r->box_note, "%s",
             t->pbox ? "the table's own parameter box" : "no parameter uncertainty in the table");
    /* the same path as cu_adapt_verify: without a box the areas at the cushion, with one the
     * points of the box and the inspector's own search between them */
    cu_status st = verify_over_box(t, cushion, t->pbox, 1, &x, r, err);
    if (!st && t->pbox)
        tally(t, r);
    return st;
}

/* The part of the verification after the cushion and the limits are settled (x->lim, x->o). */
static cu_status verify_areas(const cu_adapt_table *t, const cu_cushion *cushion, vctx *xp, cu_verify_result *r,
                              cu_error *err)
{
    vctx x = *xp;
    cu_status st;
    r->limits = x.lim;
    vctx_at(&x, cushion);
    check_coverage(t, r);

    int na = t->n_mass_areas * t->n_vel_areas;
    r->n_areas = na;
    r->areas = calloc((size_t)na, sizeof *r->areas);
    if (!r->areas)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (verification)");
    x.out = r->areas;
    x.memo = cu_adapt_memo_alloc(sizeof(cu_verify_point));
    st = cu_adapt_parallel(na, x.o.jobs, verify_area, &x, "verify", cu_progress_report, x.o.progress, err);
    r->sims_run = x.memo ? cu_adapt_memo_cost(x.memo) : -1;
    cu_adapt_memo_free(x.memo);
    if (st)
        return st;
    r->overlap_ok = 1;
    int n_ov = 0;
    for (int i = 0; i < na; i++) {
        const cu_verify_area *a = &r->areas[i];
        r->sims += a->sims;
        r->n_pass += a->verdict == CU_VERIFY_PASS;
        r->n_fail += a->verdict == CU_VERIFY_FAIL;
        r->n_inconclusive += a->verdict == CU_VERIFY_INCONCLUSIVE;
        if (a->v_overlap != CU_VERIFY_PASS)
            r->overlap_ok = 0;
        n_ov += a->overlap_area_m2 < t->areas[i].r.area_m2;
    }
    snprintf(r->overlap_note, sizeof r->overlap_note,
             r->overlap_ok ? "rule: smallest vent among the enlarged areas holding the estimate (Eq. 4); in %d areas "
                             "it hands a smaller vent to part of the core, safe there"
                           : "rule: smallest vent (Eq. 4); in %d areas it hands a smaller vent to part of the core, "
                             "and that vent fails a constraint somewhere",
             n_ov);
    r->verdict = CU_VERIFY_PASS;
    if (r->n_inconclusive)
        r->verdict = CU_VERIFY_INCONCLUSIVE;
    if (r->n_fail || !r->coverage_ok || !r->provenance_ok || !r->overlap_ok)
        r->verdict = CU_VERIFY_FAIL;
    return CU_OK;
}

void cu_verify_result_free(cu_verify_result *r)
{
    for (int i = 0; r->areas && i < r->n_areas; i++)
        free(r->areas[i].search_x);
    free(r->areas);
    r->areas = NULL;
    free(r->points);
    r->points = NULL;
}

/* ---- output ------------------------------------------------------------------------------ */

static void jn(cu_json *j, const char *k, double v)
{
    if (isfinite(v))
        cu_json_kv_number(j, k, v);
    else
        cu_json_kv_null(j, k);
}

static void jpoint(cu_json *j, const char *k, const cu_verify_point *p, int what)
{
    cu_json_key(j, k);
    if (!isfinite(p->mass_kg)) {
        cu_json_null(j);
        return;
    }
    cu_json_begin_object(j);
    jn(j, "mass_kg", p->mass_kg);
    jn(j, "velocity_m_s", p->velocity_m_s);
    jn(j, "vent_area_m2", p->area_m2);
    if (what == QA) {
        jn(j, "value_g", p->accel_g);
        jn(j, "error_g", p->err_accel_g);
    } else if (what == QC) {
        jn(j, "value_m", p->clearance_m);
        jn(j, "error_m", p->err_clearance_m);
        cu_json_kv_bool(j, "ground_contact", p->ground_contact);
    } else {
        jn(j, "value", p->stability);
        jn(j, "error", p->err_stability);
    }
    cu_json_kv_bool(j, "finished", p->ok);
    cu_json_kv_bool(j, "consistent", p->consistent);
    cu_json_end_object(j);
}

static void jvalues(cu_json *j, const char *k, const double *x, int n)
{
    if (k)
        cu_json_key(j, k);
    cu_json_begin_array(j);
    for (int i = 0; i < n; i++)
        cu_json_number(j, x[i]);
    cu_json_end_array(j);
}

/* An area's parameter points: the verdict's, the worst figures', and the inspector's search. */
static void jsearch(cu_json *j, const cu_verify_area *v, int n)
{
    static const char *const names[3] = {"clip_acceleration", "clearance", "stability"};
    jvalues(j, "parameter_values", v->point_x, n);
    cu_json_key(j, "worst_parameter_points");
    cu_json_begin_object(j);
    for (int q = 0; q < 3; q++) {
        cu_json_key(j, names[q]);
        cu_json_begin_object(j);
        cu_json_kv_int(j, "point", v->worst_point[q]);
        jvalues(j, "parameters", v->worst_x[q], n);
        cu_json_end_object(j);
    }
    cu_json_end_object(j);
    cu_json_key(j, "parameter_search");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "note", v->search_note);
    cu_json_kv_int(j, "points_evaluated", v->search_points);
    cu_json_kv_int(j, "simulations", v->search_sims);
    cu_json_key(j, "searches");
    cu_json_begin_array(j);
    for (int q = 0; q < 3; q++) {
        const cu_verify_search *s = &v->search[q];
        cu_json_begin_object(j);
        cu_json_kv_string(j, "criterion", names[q]);
        cu_json_kv_bool(j, "searched", s->searched);
        cu_json_kv_int(j, "evaluations", s->evals);
        cu_json_kv_int(j, "start_point", s->start_point);
        jn(j, "start_value", s->start_value);
        jn(j, "value", s->value);
        cu_json_kv_bool(j, "worse_than_start", value_worse(q, s->value, s->start_value));
        jvalues(j, "parameters", s->x, n);
        cu_json_end_object(j);
    }
    cu_json_end_array(j);
    cu_json_key(j, "points");
    cu_json_begin_array(j);
    for (int k = 0; k < v->search_points; k++)
        jvalues(j, NULL, v->search_x + (size_t)k * (size_t)n, n);
    cu_json_end_array(j);
    cu_json_end_object(j);
}

static void jcheck(cu_json *j, const char *k, int ok, const char *note)
{
    cu_json_key(j, k);
    cu_json_begin_object(j);
    cu_json_kv_bool(j, "ok", ok);
    cu_json_kv_string(j, "note", note);
    cu_json_end_object(j);
}

void cu_verify_write_json(FILE *fp, const cu_adapt_table *t, const char *table_path, const char *table_sha256,
                          const cu_verify_result *r)
{
    cu_json j;
    cu_json_init(&j, fp, 1);
    cu_json_begin_object(&j);
    cu_json_key(&j, "verification");
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "verdict", cu_verify_verdict_name(r->verdict));
    cu_json_key(&j, "table");
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "path", table_path);
    cu_json_kv_string(&j, "sha256", table_sha256);
    cu_json_kv_string(&j, "name", t->name);
    cu_json_kv_string(&j, "written_by", t->program_version);
    cu_json_end_object(&j);
    /* every file the verdict rests on, with its full SHA-256 */
    cu_json_key(&j, "inputs");
    cu_json_begin_array(&j);
    const char *const roles[5] = {"settings table", "cushion", "standard", "adaptation case", "calibrated model"};
    const char *paths[5] = {table_path, r->cushion_path, r->standard_path, r->case_path, r->model_path};
    const char *shas[5] = {table_sha256, r->cushion_sha256, r->standard_sha256, r->case_sha256, r->model_sha256};
    for (int k = 0; k < 5; k++) {
        if (!paths[k] || !paths[k][0])
            continue;
        cu_json_begin_object(&j);
        cu_json_kv_string(&j, "role", roles[k]);
        cu_json_kv_string(&j, "path", paths[k]);
        cu_json_kv_string(&j, "sha256", shas[k]);
        cu_json_end_object(&j);
    }
    cu_json_end_array(&j);
    jcheck(&j, "coverage", r->coverage_ok, r->coverage_note);
    jcheck(&j, "provenance", r->provenance_ok, r->provenance_note);
    jcheck(&j, "overlap", r->overlap_ok, r->overlap_note);
    /* the parameter points every area was checked at (one, the nominal cushion, without a box) */
    cu_json_key(&j, "parameter_box");
    cu_json_begin_object(&j);
    cu_json_kv_bool(&j, "ok", r->box_ok);
    cu_json_kv_string(&j, "note", r->box_note);
    cu_json_kv_string(&j, "source", r->n_params == 0 ? "none" : r->box_from_case ? "case" : "table");
    cu_json_key(&j, "parameters");
    cu_json_begin_array(&j);
    for (int i = 0; i < r->n_params; i++)
        cu_json_string(&j, r->param_keys[i]);
    cu_json_end_array(&j);
    cu_json_kv_int(&j, "grid_points", r->n_params ? r->n_grid_points : 1);
    cu_json_kv_int(&j, "points_checked", r->n_points);
    /* the inspector's own search between the points (per area below) */
    cu_json_kv_int(&j, "local_evaluations", r->local_evals);
    cu_json_kv_int(&j, "search_points", r->search_points);
    cu_json_kv_int(&j, "search_simulations", r->search_sims);
    cu_json_key(&j, "points");
    cu_json_begin_array(&j);
    for (int k = 0; k < r->n_points && r->n_params > 0; k++) {
        cu_json_begin_array(&j);
        for (int i = 0; i < r->n_params; i++)
            cu_json_number(&j, r->points[(size_t)k * (size_t)r->n_params + (size_t)i]);
        cu_json_end_array(&j);
    }
    cu_json_end_array(&j);
    cu_json_end_object(&j);
    cu_json_key(&j, "limits");
    cu_json_begin_object(&j);
    jn(&j, "clip_accel_g", r->limits.accel_limit_g);
    cu_json_kv_string(&j, "clip", r->limits.clip_cumulative ? "cumulative" : "continuous");
    jn(&j, "clip_duration_s", r->limits.clip_duration_s);
    jn(&j, "clearance_margin_m", r->limits.clearance_margin_m);
    jn(&j, "stability_margin", r->limits.stability_margin);
    cu_json_kv_string(&j, "source", r->limits_note);
    cu_json_end_object(&j);
    cu_json_kv_int(&j, "pass", r->n_pass);
    cu_json_kv_int(&j, "fail", r->n_fail);
    cu_json_kv_int(&j, "inconclusive", r->n_inconclusive);
    cu_json_kv_int(&j, "simulations", r->sims);
    cu_json_key(&j, "areas");
    cu_json_begin_array(&j);
    for (int i = 0; i < r->n_areas; i++) {
        const cu_adapt_area *a = &t->areas[i];
        const cu_verify_area *v = &r->areas[i];
        cu_json_begin_object(&j);
        char id[32];
        snprintf(id, sizeof id, "%d,%d", a->k + 1, a->l + 1);
        cu_json_kv_string(&j, "id", id);
        cu_json_key(&j, "mass_kg");
        cu_json_begin_array(&j);
        cu_json_number(&j, a->m_lo);
        cu_json_number(&j, a->m_hi);
        cu_json_end_array(&j);
        cu_json_key(&j, "velocity_m_s");
        cu_json_begin_array(&j);
        cu_json_number(&j, a->v_lo);
        cu_json_number(&j, a->v_hi);
        cu_json_end_array(&j);
        jn(&j, "area_m2", a->r.area_m2);
        jn(&j, "opening", a->r.opening);
        cu_json_kv_string(&j, "verdict", cu_verify_verdict_name(v->verdict));
        cu_json_kv_string(&j, "reason", v->reason);
        jn(&j, "worst_clip_accel_g", v->accel.accel_g);
        jn(&j, "worst_clearance_m", v->clearance.clearance_m);
        jn(&j, "min_stability_margin", v->stability.stability);
        cu_json_key(&j, "worst_at");
        cu_json_begin_object(&j);
        jn(&j, "mass_kg", v->accel.mass_kg);
        jn(&j, "velocity_m_s", v->accel.velocity_m_s);
        cu_json_end_object(&j);
        jpoint(&j, "worst_accel", &v->accel, QA);
        jpoint(&j, "worst_clearance", &v->clearance, QC);
        jpoint(&j, "worst_stability", &v->stability, QS);
        cu_json_key(&j, "checks");
        cu_json_begin_object(&j);
        cu_json_kv_string(&j, "clip_acceleration", cu_verify_verdict_name(v->v_accel));
        cu_json_kv_string(&j, "clearance", cu_verify_verdict_name(v->v_clearance));
        cu_json_kv_string(&j, "stability", cu_verify_verdict_name(v->v_stability));
        cu_json_kv_string(&j, "table_claims", cu_verify_verdict_name(v->v_claims));
        cu_json_kv_string(&j, "overlap_rule", cu_verify_verdict_name(v->v_overlap));
        cu_json_end_object(&j);
        jn(&j, "overlap_area_m2", v->overlap_area_m2);
        cu_json_kv_int(&j, "failed_runs", v->failed_runs);
        cu_json_kv_int(&j, "simulations", v->sims);
        cu_json_kv_int(&j, "parameter_point", v->point);
        if (r->n_params > 0)
            jsearch(&j, v, r->n_params);
        cu_json_end_object(&j);
    }
    cu_json_end_array(&j);
    cu_json_end_object(&j);
    cu_json_end_object(&j);
    fputc('\n', fp);
}

void cu_verify_print(FILE *f, const cu_adapt_table *t, const cu_verify_result *r)
{
    fprintf(f, "verification of %s\n", t->name);
    fprintf(f, "  coverage:   %s -- %s\n", r->coverage_ok ? "ok" : "FAIL", r->coverage_note);
    fprintf(f, "  provenance: %s -- %s\n", r->provenance_ok ? "ok" : "FAIL", r->provenance_note);
    fprintf(f, "  overlap:    %s -- %s\n", r->overlap_ok ? "ok" : "FAIL", r->overlap_note);
    fprintf(f, "  parameters: %s -- %s; %d point%s checked\n", r->box_ok ? "ok" : "FAIL", r->box_note, r->n_points,
            r->n_points == 1 ? "" : "s");
    fprintf(f, "  judged against: %s\n\n", r->limits_note);
    fprintf(f, "  %-6s %-12s %-12s %9s %-13s %10s %-13s %-12s %s\n", "area", "mass/kg", "speed/(m/s)", "vent/m^2",
            "verdict", "clip/g", "at (kg, m/s)", "clear/m", "reason");
    for (int i = 0; i < r->n_areas; i++) {
        const cu_adapt_area *a = &t->areas[i];
        const cu_verify_area *v = &r->areas[i];
        char id[32], ms[48], vs[48], at[48];
        snprintf(id, sizeof id, "%d,%d", a->k + 1, a->l + 1);
        snprintf(ms, sizeof ms, "%.4g-%.4g", a->m_lo, a->m_hi);
        snprintf(vs, sizeof vs, "%.4g-%.4g", a->v_lo, a->v_hi);
        snprintf(at, sizeof at, "%.3g, %.3g", v->accel.mass_kg, v->accel.velocity_m_s);
        fprintf(f, "  %-6s %-12s %-12s %9.5g %-13s %10.4g %-13s %-12.4g %s\n", id, ms, vs, a->r.area_m2,
                cu_verify_verdict_name(v->verdict), v->accel.accel_g, at, v->clearance.clearance_m, v->reason);
    }
    if (r->n_params > 0) {
        fprintf(f, "\n  the inspector's search over the parameter box (%d evaluations per quantity, from its own "
                   "points): %ld point%s, %ld simulations\n",
                r->local_evals, r->search_points, r->search_points == 1 ? "" : "s", r->search_sims);
        for (int i = 0; i < r->n_areas; i++) {
            char id[32];
            snprintf(id, sizeof id, "%d,%d", t->areas[i].k + 1, t->areas[i].l + 1);
            fprintf(f, "  %-6s %s\n", id, r->areas[i].search_note);
        }
    }
    fprintf(f, "\n  %d PASS, %d FAIL, %d INCONCLUSIVE; %ld simulations\n", r->n_pass, r->n_fail, r->n_inconclusive, r->sims);
    fprintf(f, "verdict: %s\n", cu_verify_verdict_name(r->verdict));
}
