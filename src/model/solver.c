/* solver.c -- GSL odeiv2 driver loop with event location and dense-output recording. */
#include "solver.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* auto: the explicit run is declared stiff when, over a window of CU_STIFF_WINDOW steps, the
 * mean step is below the cap / CU_STIFF_RATIO: an accurate non-stiff impact never needs steps
 * that small for that long, a stability-limited explicit method does (docs/model.md, Solver). */
#define CU_STIFF_WINDOW 1000L
#define CU_STIFF_RATIO 100.0
/* ... with the cap taken as at most 1 ms, the cap the rule was tuned with: the time-scale cap is
 * ~10 ms on the SP 16, and a hundredth of that is a step an accurate tight-tolerance run takes */
#define CU_STIFF_REF_STEP_S 1e-3
/* The step cap from the pulse's time scale: a fiftieth of the time the body takes to cross the
 * cushion at its impact speed (2.0 ms on the SP 16 at 16.75 m/s).  Not for the dense output's
 * sake (the quintic is accurate over far longer steps) but for the error control's: the area
 * tables and the depression's geometry make the right-hand side only C1 in x (with kinks where
 * the funnel meets the body), and across those rk8pd's error estimate misses part of the error
 * of a long step.  On the SP 16 150 kg scene at rtol 1e-8 the peak is 2e-6 off uncapped, 3e-8 at
 * 2 ms; the energy audit of the near-sealed scene jumps to 7e-7 in one 2.4 ms step (2e-8 at 2 ms),
 * of the 150 kg edge impact with vents 0.5 m^2 to 4.6e-6 at 5 ms (2.3e-7 at 2 ms), where the
 * certification's 1e-6 policy makes the scene INCONCLUSIVE (docs/model.md, "Solver"). */
#define CU_PULSE_CAP_FRAC 0.02
#define CU_PULSE_MIN_SPEED_M_S 1.0
#define CU_CAP_RTOL_REF 1e-8 /* the default tolerance: below it the cap shrinks (cu_solver_step_cap_s) */
/* Above rtol 1e-7 the explicit Runge-Kutta methods' cap (the pulse's and the default max_step)
 * widens like (rtol/1e-7)^(1/6), so that a looser tolerance buys speed rather than the cap
 * governing every tolerance from 1e-3 to 1e-7 (issue 14: 97 steps at rtol 1e-3 and 1e-4 alike).
 * What the cap bounds at a loose tolerance is the dense output's error, which the error control
 * does not see: the quintic Hermite's is ~h^6 y^(6) s^3 (1-s)^3 / 720 inside a step, while the
 * step's ends are rk8pd's and far more accurate.  Widening h by (rtol/1e-7)^(1/6) lets that
 * error grow like the tolerance from where the 2 ms cap leaves it at 1e-7 (within rtol on the
 * SP 16 central scene, not on every scene), and no faster: a necessary condition from the
 * interpolant's order, not a bound.  rkck and rkf45 get the same widening with no such argument
 * (an order-5 step's ends are not far more accurate than the quintic on a slow pulse); only the
 * error-bar tests back it (tests/test_errbar.c, the lower-order methods).  The exponent 1/3
 * used before let it grow like rtol^2: rtol 5e-4 took one 34 ms step across the SP 16's peak,
 * whose quintic was 0.54 g off mid-step, and the peak came out 1 % off (4.5e-4 at rtol 5e-5, 3e-4
 * at 2e-5; only the decades had been looked at).  Where a step crosses a seam of the orifice
 * law (the bulkhead's flow reversing, a valve opening) the quintic is worse than its h^6 says;
 * those steps set the error at a loose tolerance (docs/model.md, "Solver").  Not a bound: the
 * error bars see the cap, since the check run halves it; tests/test_errbar.c checks them on the
 * widened cap, and tests/test_dense.c the error against the tolerance between the decades. */
#define CU_CAP_LOOSE_EXPONENT (1.0 / 6.0)
#define CU_CAP_LOOSE_RTOL 1e-7
#define CU_OTHER_CAP_FRAC 0.5 /* method_numerics */
/* rest: quasi-static settling, |v| < max(0.1 v0, 0.5 m/s) and |F - m g| < 0.1 m g.  The body then
 * sinks no faster than a person sitting down as the cushion vents; that slow settling is not
 * an impact and is not simulated (docs/model.md, Solver). */
#define CU_REST_SPEED_FRAC 0.1
#define CU_REST_SPEED_MIN_M_S 0.5
#define CU_REST_FORCE_FRAC 0.1
/* the second derivative's probe, relative to the states' scales (second_derivative) */
#define CU_D2_PROBE 1e-5
/* terminal events are looked for inside a step at least this often (terminal_inside): the
 * resolution the 1 ms cap gave the checks at the step ends before issue 14 */
#define CU_EVENT_SCAN_S 1e-3

const char *cu_end_reason_name(cu_end_reason r)
{
    switch (r) {
    case CU_END_REST: return "rest";
    case CU_END_SEPARATED: return "separated";
    case CU_END_GROUND: return "ground_contact";
    case CU_END_MAX_TIME: return "max_time";
    }
    return "?";
}

void cu_traj_init(cu_traj *tr, int dim)
{
    memset(tr, 0, sizeof *tr);
    tr->dim = dim;
}

void cu_traj_free(cu_traj *tr)
{
    free(tr->t);
    free(tr->y);
    free(tr->f);
    free(tr->a);
    free(tr->ymid);
    memset(tr, 0, sizeof *tr);
}

static int traj_push(cu_traj *tr, double t, const double *y, const double *f, const double *a)
{
    if (tr->n == tr->cap) {
        size_t cap = tr->cap ? 2 * tr->cap : 1024;
        double *nt = realloc(tr->t, cap * sizeof *nt);
        if (!nt)
            return -1;
        tr->t = nt;
        double **arr[3] = {&tr->y, &tr->f, &tr->a};
        for (int i = 0; i < 3; i++) {
            double *na = realloc(*arr[i], cap * tr->dim * sizeof *na);
            if (!na)
                return -1;
            *arr[i] = na;
        }
        tr->cap = cap;
    }
    tr->t[tr->n] = t;
    memcpy(tr->y + tr->n * tr->dim, y, tr->dim * sizeof *y);
    memcpy(tr->f + tr->n * tr->dim, f, tr->dim * sizeof *f);
    memcpy(tr->a + tr->n * tr->dim, a, tr->dim * sizeof *a);
    tr->n++;
    return 0;
}

static double hermite(double y0, double f0, double y1, double f1, double h, double s)
{
    double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * h * f0 + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * h * f1;
}

/* The quintic Hermite interpolant of one component on a step of length h, in powers of s in [0, 1]:
 * y(s) = c[0] + s (c[1] + s (c[2] + s (c[3] + s (c[4] + s c[5])))), the unique quintic with
 * value, first and second derivative y0, f0, a0 at s = 0 and y1, f1, a1 at s = 1 (the
 * derivatives per second, so h and h^2 enter).  Its error, s^3 (1-s)^3 h^6 y^(6)/720, is largest
 * mid-step like the cubic's, s^2 (1-s)^2 h^4 y^(4)/24, and two orders higher in h: the step cap no
 * longer has to keep the dense output fine (issue 14; docs/model.md, "Solver").  With c0..c2 from
 * the start, D = y1 - c0 - c1 - c2, E = h f1 - c1 - 2 c2 and F = h^2 a1 - 2 c2 are what c3..c5
 * must add to the value, the slope and the curvature at s = 1: c3 + c4 + c5 = D,
 * 3 c3 + 4 c4 + 5 c5 = E, 6 c3 + 12 c4 + 20 c5 = F.  Evaluated by Horner, 5 products a point,
 * where the Lagrange-type weights took ~20 operations a point and 6 products a component
 * (issue 14: the resampling's interpolation was a tenth of a scene). */
static inline void quintic_coefs(double y0, double f0, double a0, double y1, double f1, double a1, double h,
                                 double c[6])
{
    double hh = h * h;
    c[0] = y0;
    c[1] = h * f0;
    c[2] = 0.5 * hh * a0;
    double D = (y1 - y0) - c[1] - c[2];
    double E = (h * f1 - c[1]) - 2.0 * c[2];
    double F = hh * a1 - 2.0 * c[2];
    c[3] = 10.0 * D - 4.0 * E + 0.5 * F;
    c[4] = -15.0 * D + 7.0 * E - F;
    c[5] = 6.0 * D - 3.0 * E + 0.5 * F;
}

/* The cubic Hermite of y0, f0, y1, f1 the same way (c[4] = c[5] = 0): where a step end has no
 * second derivative (its probe failed, or an implicit method's run). */
static inline void cubic_coefs(double y0, double f0, double y1, double f1, double h, double c[6])
{
    c[0] = y0;
    c[1] = h * f0;
    double d = y1 - y0, e = h * f1;
    c[2] = 3.0 * d - 2.0 * c[1] - e;
    c[3] = -2.0 * d + c[1] + e;
    c[4] = c[5] = 0.0;
}

static inline double poly5(const double c[6], double s)
{
    return c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * (c[4] + s * c[5]))));
}

/* The quintic when both ends of step k have a second derivative, else the cubic. */
static inline int step_quintic(const cu_traj *tr, size_t k)
{
    return tr->a && !isnan(tr->a[k * tr->dim]) && !isnan(tr->a[(k + 1) * tr->dim]);
}

/* Component i's polynomial on step k (h its length, quintic from step_quintic). */
static inline void comp_coefs(const cu_traj *tr, size_t k, int quintic, double h, int i, double c[6])
{
    int d = tr->dim;
    const double *y0 = tr->y + k * d, *f0 = tr->f + k * d;
    if (quintic) {
        const double *a0 = tr->a + k * d;
        quintic_coefs(y0[i], f0[i], a0[i], y0[d + i], f0[d + i], a0[d + i], h, c);
    } else {
        cubic_coefs(y0[i], f0[i], y0[d + i], f0[d + i], h, c);
    }
}

void cu_traj_interp(const cu_traj *tr, size_t k, double t, double *y)
{
    int d = tr->dim;
    if (k + 1 >= tr->n) {
        memcpy(y, tr->y + k * d, d * sizeof *y);
        return;
    }
    double t0 = tr->t[k], h = tr->t[k + 1] - t0, s = h > 0 ? (t - t0) / h : 0.0, c[6];
    int quintic = step_quintic(tr, k);
    for (int i = 0; i < d; i++) {
        comp_coefs(tr, k, quintic, h, i, c);
        y[i] = poly5(c, s);
    }
}

void cu_traj_interp_some(const cu_traj *tr, size_t k, double t, const int *idx, int n_idx, double *y)
{
    int d = tr->dim;
    if (k + 1 >= tr->n) {
        for (int j = 0; j < n_idx; j++)
            y[idx[j]] = tr->y[k * d + idx[j]];
        return;
    }
    double t0 = tr->t[k], h = tr->t[k + 1] - t0, s = h > 0 ? (t - t0) / h : 0.0, c[6];
    int quintic = step_quintic(tr, k);
    for (int j = 0; j < n_idx; j++) {
        comp_coefs(tr, k, quintic, h, idx[j], c);
        y[idx[j]] = poly5(c, s);
    }
}

void cu_traj_interp_s(const cu_traj *tr, size_t k, double s, double *y)
{
    int d = tr->dim;
    if (k + 1 >= tr->n) {
        memcpy(y, tr->y + k * d, d * sizeof *y);
        return;
    }
    double h = tr->t[k + 1] - tr->t[k], c[6];
    int quintic = step_quintic(tr, k);
    for (int i = 0; i < d; i++) {
        comp_coefs(tr, k, quintic, h, i, c);
        y[i] = poly5(c, s);
    }
}

void cu_traj_interp_step_some(const cu_traj *tr, size_t k, int q, const int *idx, int n_idx, double *ys, double *ts)
{
    int d = tr->dim;
    const double t0 = tr->t[k], h = tr->t[k + 1] - t0, iq = 1.0 / q;
    /* the polynomials once a step, not a point: the same numbers cu_traj_interp_s computes */
    double c[CU_MAX_STATE][6];
    int quintic = step_quintic(tr, k);
    for (int j = 0; j < n_idx; j++)
        comp_coefs(tr, k, quintic, h, idx[j], c[j]);
    for (int p = 1; p < q; p++) {
        /* s and t as cu_traj_sample_s gives them: no division a point */
        double s = cu_traj_sample_s(p, iq);
        double *row = ys + (size_t)(p - 1) * d;
        if (ts)
            ts[p - 1] = t0 + h * s;
        for (int j = 0; j < n_idx; j++)
            row[idx[j]] = poly5(c[j], s);
    }
}

/* CPU time of the calling thread: certify and adapt run scenes on several threads, and clock()
 * would charge each scene with all of them. */
static double thread_cpu_s(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0)
        return 0.0;
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static const gsl_odeiv2_step_type *step_type(cu_method m)
{
    switch (m) {
    case CU_METHOD_RK8PD: return gsl_odeiv2_step_rk8pd;
    case CU_METHOD_RKCK: return gsl_odeiv2_step_rkck;
    case CU_METHOD_RKF45: return gsl_odeiv2_step_rkf45;
    case CU_METHOD_MSADAMS: return gsl_odeiv2_step_msadams;
    case CU_METHOD_MSBDF: return gsl_odeiv2_step_msbdf;
    case CU_METHOD_RK4IMP: return gsl_odeiv2_step_rk4imp;
    case CU_METHOD_BSIMP: return gsl_odeiv2_step_bsimp;
    default: return gsl_odeiv2_step_rk8pd;
    }
}

typedef struct {
    cu_model *m;
    const cu_solver_opts *opts;
    cu_method method;
    double cap_s; /* the step cap, method_numerics */
    int quintic;  /* record y'' for the quintic dense output (method_numerics) */
    gsl_odeiv2_system sys;
    gsl_odeiv2_driver *refine; /* re-integration from a step's start while locating events */
    long event_steps;
} ctx;

static gsl_odeiv2_driver *new_driver(ctx *c, double h0)
{
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_scaled_new(&c->sys, step_type(c->method), h0, c->opts->rtol,
                                                               c->opts->rtol, 1.0, 0.0, c->m->scale);
    if (d) {
        gsl_odeiv2_driver_set_hmax(d, c->cap_s);
        gsl_odeiv2_driver_set_nmax(d, (unsigned long)c->opts->max_steps);
    }
    return d;
}

/* One adaptive step of the driver's stepper from (*t, y) towards t_end, accepted or retried
 * exactly as gsl_odeiv2_evolve_apply decides (the same steps and states, bit for bit), but fed
 * with the derivative f = rhs(y) the loop already holds instead of evaluating it again, and
 * returning rhs(y_new) in f_out when the stepper computes it exactly at the step's end (the
 * explicit Runge-Kutta types): with evolve_apply rk8pd's accepted step cost 13 stages + 1 for
 * the start + 1 for the end + 1 more for the loop's own derivative; here 13 + 1 (issue 14).
 * *f_exact says whether f_out holds rhs(y_new); otherwise the caller evaluates it. */
/* A rejected try: retry with the shorter step h_new if it is shorter and still moves t (seen
 * from t_at, in double precision as GSL compares it), restoring y from the step's start. */
static int retry_shorter(gsl_odeiv2_evolve *e, double *y, double t_at, double *hs, double h_new)
{
    volatile double tn = t_at + h_new;
    if (!(fabs(h_new) < fabs(*hs) && tn != t_at))
        return 0;
    memcpy(y, e->y0, e->dimension * sizeof *y);
    e->failed_steps++;
    *hs = h_new;
    return 1;
}

static int step_once(gsl_odeiv2_driver *d, double *t, double t_end, double *h, double *y, const double *f,
                     double *f_out, int *f_exact)
{
    gsl_odeiv2_evolve *e = d->e;
    gsl_odeiv2_step *s = d->s;
    size_t dim = e->dimension;
    const double t0 = *t;
    double hs = *h, left = t_end - t0;
    double t_seen = t0; /* where GSL's *t stands: t0, or the end of a rejected try */
    *f_exact = 0;
    memcpy(e->y0, y, dim * sizeof *y);
    const double *f_in = s->type->can_use_dydt_in ? f : NULL;
    for (;;) {
        int last = hs > left; /* the step would pass t_end: shortened to end there */
        if (last)
            hs = left;
        int st = gsl_odeiv2_step_apply(s, t0, hs, y, e->yerr, f_in, f_out, d->sys);
        if (st == GSL_EFAULT || st == GSL_EBADFUNC)
            return st;
        if (st != GSL_SUCCESS) {
            /* the stepper could not take the step: halve it while that still moves t */
            double hh = 0.5 * hs;
            if (retry_shorter(e, y, t_seen, &hs, hh))
                continue;
            *h = hh;
            *t = t0;
            return st;
        }
        e->count++;
        e->last_step = hs;
        double t_new = last ? t_end : t0 + hs, h_try = hs;
        t_seen = t_new;
        if (gsl_odeiv2_control_hadjust(d->c, s, y, e->yerr, f_out, &h_try) == GSL_ODEIV_HADJ_DEC) {
            if (retry_shorter(e, y, t_new, &hs, h_try))
                continue;
            *t = t_new;
            *h = h_try;
            return GSL_FAILURE;
        }
        *t = t_new;
        if (!last)
            *h = h_try;
        *f_exact = s->type->gives_exact_dydt_out;
        return GSL_SUCCESS;
    }
}

/* State at t_target by integrating from (t0, y0). */
static int advance(ctx *c, double t0, const double *y0, double t_target, double *y)
{
    memcpy(y, y0, c->m->dim * sizeof *y);
    if (t_target <= t0)
        return GSL_SUCCESS;
    gsl_odeiv2_driver_reset(c->refine);
    gsl_odeiv2_driver_reset_hstart(c->refine, fmin(t_target - t0, c->cap_s));
    double t = t0;
    int st = gsl_odeiv2_driver_apply(c->refine, &t, t_target, y);
    c->event_steps += (long)c->refine->n;
    return st;
}

/* EV_DEPTH + i: the top sheet reaches (or leaves) the top of chamber i >= 1, where the wetted
 * area of that chamber starts from A(0) (a plate: a jump in force).  Not terminal; the step is
 * cut there so that no step straddles the discontinuity. */
/* EV_LIFTOFF: on the way up the contact force reaches zero before x does (the upper chamber
 * fell below ambient): the sheet cannot pull, the body leaves it.  Terminal, like separation. */
typedef enum { EV_MAXCOMP, EV_GROUND, EV_SEPARATION, EV_REST, EV_LIFTOFF, EV_DEPTH } event_kind;

/* The lift-off and rest event functions from the contact force F (N) at y. */
static double liftoff_of(const cu_model *m, double F) { return F / (m->body_mass_kg * m->gravity_m_s2); }

/* The rest speed v_r = max(0.1 v_0, 0.5 m/s), m/s: the rest event's and too_fast_to_rest's */
static double rest_speed_m_s(const cu_model *m)
{
    return fmax(CU_REST_SPEED_FRAC * fabs(m->y0[m->iv]), CU_REST_SPEED_MIN_M_S);
}

static double rest_of(const cu_model *m, const double *y, double F)
{
    /* <= 0 when both rest conditions hold; each term is relative to its own threshold */
    double v_rest = rest_speed_m_s(m);
    double W = m->body_mass_kg * m->gravity_m_s2;
    double a = (fabs(y[m->iv]) - v_rest) / v_rest;
    double b = (fabs(F - W) - CU_REST_FORCE_FRAC * W) / (CU_REST_FORCE_FRAC * W);
    return a > b ? a : b;
}

/* Event function: its zero is the event; values carry the sign convention "positive before". */
static double ev_value(const cu_model *m, int k, const double *y)
{
    switch (k) {
    case EV_MAXCOMP: return y[m->iv];
    case EV_GROUND: return m->clear0_m - y[m->ix];
    case EV_SEPARATION: return y[m->ix];
    case EV_LIFTOFF: return liftoff_of(m, cu_model_force(m, y));
    case EV_REST: return rest_of(m, y, cu_model_force(m, y));
    default: return y[m->ix] - m->depth_m[k - EV_DEPTH];
    }
}

static double ev_scale(const cu_model *m, int k)
{
    if (k == EV_REST || k == EV_LIFTOFF)
        return 1.0; /* already relative (LIFTOFF: in body weights) */
    return k == EV_MAXCOMP ? m->scale[m->iv] : m->scale[m->ix];
}

/* The second derivative y'' = J f at a recorded state, for the quintic dense output: the rate of
 * change of f along the solution, d/de rhs(y + e f) at e = 0, by a difference formula of order 2
 * (2 right-hand sides).  side 0: centred; +1: forward only, where the run starts or restarts past
 * a chamber top (behind the state the right-hand side is another branch); -1: backward only, at
 * the run's end and at a located chamber top.  The probe moves every state by at most
 * CU_D2_PROBE of its scale: rounding costs ~eps/CU_D2_PROBE of y'' and the formula's own error
 * ~CU_D2_PROBE^2, both ~1e-10.  a = NaN when a probe gives a non-finite right-hand side: the
 * steps next to the state then use the cubic. */
static void second_derivative(cu_model *m, const double *y, const double *f, int side, double *a)
{
    int n = m->dim;
    double rate = 0.0; /* the fastest relative change of a state, 1/s */
    for (int i = 0; i < n; i++)
        rate = fmax(rate, fabs(f[i]) / m->scale[i]);
    if (!(rate > 0.0)) {
        for (int i = 0; i < n; i++)
            a[i] = 0.0; /* nothing moves: y'' = J f = 0 */
        return;
    }
    double e = CU_D2_PROBE / rate, yp[CU_MAX_STATE], f1[CU_MAX_STATE], f2[CU_MAX_STATE];
    double e1 = side == 0 ? e : side * e, e2 = side == 0 ? -e : 2.0 * side * e;
    for (int i = 0; i < n; i++)
        yp[i] = y[i] + e1 * f[i];
    int st = cu_model_rhs(0.0, yp, f1, m);
    for (int i = 0; i < n; i++)
        yp[i] = y[i] + e2 * f[i];
    if (st != GSL_SUCCESS || cu_model_rhs(0.0, yp, f2, m) != GSL_SUCCESS) {
        for (int i = 0; i < n; i++)
            a[i] = NAN;
        return;
    }
    for (int i = 0; i < n; i++)
        a[i] = side == 0 ? (f1[i] - f2[i]) / (2.0 * e) : (4.0 * f1[i] - 3.0 * f[i] - f2[i]) / (2.0 * e1);
}

/* Record a state with its first and second derivatives (side: see second_derivative); without
 * the second (ctx.quintic 0) the steps use the cubic. */
static int record(const ctx *c, cu_traj *tr, double t, const double *y, const double *f, int side)
{
    double a[CU_MAX_STATE];
    if (c->quintic) {
        second_derivative(c->m, y, f, side, a);
    } else {
        for (int i = 0; i < tr->dim; i++)
            a[i] = NAN;
    }
    return traj_push(tr, t, y, f, a);
}

/* Locate the zero of event k inside the accepted step (t0, y0, f0) -> (t1, y1, f1). */
static int locate(ctx *c, int k, double t0, const double *y0, const double *f0, double t1,
                  const double *y1, const double *f1, double *t_ev, double *y_ev)
{
    const cu_model *m = c->m;
    int comp = k == EV_MAXCOMP ? m->iv : m->ix;
    double sign = k == EV_GROUND ? -1.0 : 1.0; /* ev_value = sign * y[comp] + const */
    double h = t1 - t0;
    double g0 = ev_value(m, k, y0), g1 = ev_value(m, k, y1);
    /* First guess: zero of the Hermite cubic of the component, by bisection. */
    double lo = 0.0, hi = 1.0;
    double off = ev_value(m, k, y0) - sign * y0[comp];
    for (int it = 0; it < 60; it++) {
        double s = 0.5 * (lo + hi);
        double g = off + sign * hermite(y0[comp], f0[comp], y1[comp], f1[comp], h, s);
        if ((g > 0) == (g0 > 0))
            lo = s;
        else
            hi = s;
    }
    double tl = t0, gl = g0, th = t1, gh = g1;
    double t = t0 + 0.5 * (lo + hi) * h;
    if (k == EV_REST || k == EV_LIFTOFF) /* not a single state component: start from false position */
        t = t0 + h * g0 / (g0 - g1);
    double tol_g = c->opts->rtol * ev_scale(m, k);
    double tol_t = 1e-3 * c->opts->rtol * h + 1e-15;
    int side = 0;
    for (int it = 0; it < 40; it++) {
        int st = advance(c, t0, y0, t, y_ev);
        if (st != GSL_SUCCESS)
            return st;
        double g = ev_value(m, k, y_ev);
        *t_ev = t;
        if (fabs(g) <= tol_g || th - tl <= tol_t)
            return GSL_SUCCESS;
        if ((g > 0) == (gl > 0)) {
            tl = t;
            gl = g;
            if (side == -1)
                gh *= 0.5; /* Illinois: keep the false position from stalling */
            side = -1;
        } else {
            th = t;
            gh = g;
            if (side == 1)
                gl *= 0.5;
            side = 1;
        }
        t = (gl * th - gh * tl) / (gl - gh);
        if (!(t > tl && t < th))
            t = 0.5 * (tl + th);
    }
    return GSL_SUCCESS;
}

/* The clearance can dip below zero and recover inside one step, which sign checks at the step's
 * ends cannot see.  x(s) on the step is the cubic Hermite p(s) (s in [0, 1]); its interior local
 * maxima are the roots of p'(s) = A s^2 + B s + C with p''(s) = 2 A s + B < 0.  Returns 1 with the
 * deepest such point (s), 0 when x has no interior maximum on the step. */
static int hermite_interior_max(double y0, double f0, double y1, double f1, double h, double *s_out)
{
    double A = 6 * y0 + 3 * h * f0 - 6 * y1 + 3 * h * f1;
    double B = -6 * y0 - 4 * h * f0 + 6 * y1 - 2 * h * f1;
    double C = h * f0;
    double r[2];
    int n = 0;
    if (fabs(A) <= 1e-14 * (fabs(B) + fabs(C))) {
        if (B != 0)
            r[n++] = -C / B;
    } else {
        double disc = B * B - 4 * A * C;
        if (disc >= 0) {
            double q = -0.5 * (B + (B >= 0 ? 1.0 : -1.0) * sqrt(disc));
            r[n++] = q / A;
            if (q != 0)
                r[n++] = C / q;
        }
    }
    int found = 0;
    double best = 0.0;
    for (int i = 0; i < n; i++) {
        double s = r[i];
        if (!(s > 0 && s < 1) || !(2 * A * s + B < 0))
            continue;
        double x = hermite(y0, f0, y1, f1, h, s);
        if (!found || x > best) {
            *s_out = s;
            best = x;
            found = 1;
        }
    }
    return found;
}

static int crossed(const cu_model *m, int k, const double *ya, const double *yb)
{
    double a = ev_value(m, k, ya), b = ev_value(m, k, yb);
    return a > 0 && b <= 0;
}

/* A chamber top crossed in either direction; a step starting on the located crossing itself
 * (|g| within tolerance) does not count again. */
static int crossed_depth(const ctx *c, int i, const double *ya, const double *yb)
{
    const cu_model *m = c->m;
    double a = ev_value(m, EV_DEPTH + i, ya), b = ev_value(m, EV_DEPTH + i, yb);
    if (fabs(a) <= c->opts->rtol * ev_scale(m, EV_DEPTH + i))
        return 0;
    return (a > 0) != (b > 0) || b == 0;
}

/* The terminal event functions at one state (ev_value's, bit for bit), from one force: the
 * in-step scan compares each point with the one before, and evaluating them afresh for both
 * cost four forces a point where one does. */
typedef struct {
    double ground, sep, lift, rest, v;
} term_vals;

static void term_values(const cu_model *m, const double *y, term_vals *g)
{
    double F = cu_model_force(m, y);
    g->ground = ev_value(m, EV_GROUND, y);
    g->sep = ev_value(m, EV_SEPARATION, y);
    g->lift = liftoff_of(m, F);
    g->rest = rest_of(m, y, F);
    g->v = y[m->iv];
}

#define CROSSED(a, b) ((a) > 0 && (b) <= 0) /* = crossed() on the values */

/* The terminal event other than ground contact (separation, lift-off, rest) between two states,
 * by the signs at the two; EV_MAXCOMP when none. */
static event_kind terminal_between_v(const term_vals *a, const term_vals *b)
{
    if (CROSSED(a->sep, b->sep))
        return EV_SEPARATION;
    if (b->v < 0 && CROSSED(a->lift, b->lift))
        return EV_LIFTOFF;
    if (CROSSED(a->rest, b->rest))
        return EV_REST;
    return EV_MAXCOMP;
}

/* Any terminal event, ground contact first. */
static event_kind terminal_any_v(const term_vals *a, const term_vals *b)
{
    return CROSSED(a->ground, b->ground) ? EV_GROUND : terminal_between_v(a, b);
}

/* The rest conditions (rest_of) can hold only around the moment the contact force passes the
 * body's weight: |F - W| < 0.1 W for a fraction of a millisecond while the body moves through
 * its equilibrium, shorter than any scan interval.  Such a pass is found where F - W changes
 * sign between two scan points (a, b): the crossing is located by secant steps on F - W, each
 * on the integrated state, and rest holds there when the speed condition holds too.  Without it
 * whether a run saw the pass depended on its steps (a 1 kg body moving up at 1 m/s through
 * the band: rk8pd at rtol 1e-8 ended at rest, with a 1 ms cap or with bsimp it separated 1 ms
 * later, and the check run disagreed).  Returns 1 with (*tc, yb) on a state at rest. */
static int rest_pass(ctx *c, double t0, const double *y0, double ta, double fa, double tb_, double fb_, double *tc,
                     double *yb, int *fail)
{
    cu_model *m = c->m;
    term_vals g;
    double yt[CU_MAX_STATE]; /* yb is the caller's bracket: written only when the rest is found */
    for (int it = 0; it < 6; it++) { /* the band is ~0.2 W wide: a few secant steps land in it */
        double t = ta - fa * (tb_ - ta) / (fb_ - fa);
        if (!(t > ta && t < tb_))
            t = 0.5 * (ta + tb_);
        if (advance(c, t0, y0, t, yt) != GSL_SUCCESS) {
            *fail = 1;
            return 0;
        }
        term_values(m, yt, &g);
        if (g.rest <= 0) {
            /* a rest only where the force holds the body: rising through the weight while it
             * sinks, falling while it rises.  A force falling through the weight under a sinking
             * body lets it sink on (a 50 kg body at 3 m/s 'rested' at 25 ms, 1.5 cm short of its
             * depth; a review found it) */
            if ((fb_ - fa) * g.v < 0)
                return 0;
            *tc = t;
            memcpy(yb, yt, (size_t)m->dim * sizeof *yb);
            return 1;
        }
        double ft = g.lift - 1.0;
        if (ft == 0.0)
            return 0; /* at the weight itself and still not at rest: the speed condition fails */
        if ((ft > 0) == (fa > 0))
            ta = t, fa = ft;
        else
            tb_ = t, fb_ = ft;
    }
    return 0;
}

/* A pass through the weight between two scan points a, b (<= CU_EVENT_SCAN_S apart) at which the
 * body moves the same way at least twice the rest speed fast cannot hold a rest: its speed would
 * have to fall below the rest speed inside the piece and come back, by at least the rest speed
 * (>= 0.5 m/s) each way within 1 ms, and one of the two ways is against the contact force --
 * sinking faster again after nearly stopping, or rising slower before nearly stopping, both
 * driven by gravity and a sheet pulling the body (negative force), 50 g or more of it -- and a
 * negative force ends the run first: the lift-off event (F = 0 while rising; a scan point with
 * F < 0 is reported as the lift-off before any rest is looked for).  The speeds are those of the
 * scan points on the cubic Hermite of the step's ends, so the margin of 2x the rest speed also
 * covers that interpolation's error (the dense output's, measured at every step's midpoint by the
 * error bars).  The secant search then finds nothing (every one of its states misses the speed condition by a
 * wide margin), and the search is skipped: most passes are these, the force rising through the
 * weight at the start of the impact and falling through it on the rebound, each search six
 * re-integrations (issue 14: half the event location's steps in adapt).  The same results. */
static int too_fast_to_rest(const cu_model *m, const term_vals *a, const term_vals *b)
{
    double v_rest = rest_speed_m_s(m);
    return a->v * b->v > 0 && fabs(a->v) >= 2.0 * v_rest && fabs(b->v) >= 2.0 * v_rest;
}

/* Such an event can begin and end inside one step -- the rest conditions holding for less than a
 * step -- where the signs at the step's ends do not show it (with a 5 ms cap a demonstrator
 * scene missed its rest and sank on for 76 ms).  The step (t0, y0, f0) -> (t1, y1, f1) is
 * scanned every CU_EVENT_SCAN_S on the cubic Hermite of its ends; a crossing seen there is
 * confirmed on the state integrated to that point, which then closes the event's bracket
 * (*tb, yb, fb).  Ground contact is scanned for too: the caller's interior-maximum test checks
 * the integrated state at the cubic's maximum only, and where the solution's peak is elsewhere in
 * the step it can stay short of the ground while a scan point past the ground shows the contact
 * (a miss is on the unsafe side: the body reported stopped short of the ground).  The scan reads
 * the same cubic, so a dip the cubic does not show at all is still not seen; the step cap keeps
 * such dips small.  Every piece of the scan, the last one up to the step's end (g1) too, is also
 * searched for a rest during a pass through the weight (rest_pass).  Returns the event,
 * EV_MAXCOMP when none; *fail on an integration failure. */
static event_kind terminal_inside(ctx *c, double t0, const double *y0, const double *f0, const term_vals *g0,
                                  double t1, const double *y1, const double *f1, const term_vals *g1, double *tb,
                                  double *yb, double *fb, int *fail)
{
    cu_model *m = c->m;
    int n = m->dim;
    double h = t1 - t0;
    int q = (int)ceil(h / CU_EVENT_SCAN_S);
    double ys[CU_MAX_STATE];
    term_vals ga = *g0, gs, gb;
    double sa = 0.0;
    for (int j = 1; j <= q; j++) {
        double s = (double)j / q;
        if (j == q) {
            gs = *g1; /* the step's end: its sign changes are the caller's, only the pass is left */
        } else {
            for (int i = 0; i < n; i++)
                ys[i] = hermite(y0[i], f0[i], y1[i], f1[i], h, s);
            term_values(m, ys, &gs);
        }
        event_kind k = j == q ? EV_MAXCOMP : terminal_any_v(&ga, &gs);
        if (k == EV_MAXCOMP && ga.rest > 0 && (ga.lift - 1.0) * (gs.lift - 1.0) < 0 && !too_fast_to_rest(m, &ga, &gs)) {
            double tc;
            if (rest_pass(c, t0, y0, t0 + sa * h, ga.lift - 1.0, t0 + s * h, gs.lift - 1.0, &tc, yb, fail)) {
                *tb = tc;
                cu_model_rhs(tc, yb, fb, m);
                return EV_REST;
            }
            if (*fail)
                return EV_MAXCOMP;
        }
        if (k != EV_MAXCOMP) {
            double tj = t0 + s * h, yj[CU_MAX_STATE]; /* yb stays the caller's unless confirmed */
            if (advance(c, t0, y0, tj, yj) != GSL_SUCCESS) {
                *fail = 1;
                return EV_MAXCOMP;
            }
            term_values(m, yj, &gb);
            if (terminal_any_v(g0, &gb) == k) {
                *tb = tj;
                memcpy(yb, yj, (size_t)n * sizeof *yb);
                cu_model_rhs(tj, yb, fb, m);
                return k;
            }
            /* the interpolant's sign was not the solution's: scan on */
        }
        ga = gs;
        sa = s;
    }
    return EV_MAXCOMP;
}

static cu_status run_once(ctx *c, int detect_stiff, cu_traj *tr, cu_run *run, cu_error *err)
{
    cu_model *m = c->m;
    const cu_solver_opts *o = c->opts;
    int n = m->dim;
    double y[CU_MAX_STATE], f[CU_MAX_STATE], yprev[CU_MAX_STATE], fprev[CU_MAX_STATE];
    double yev[CU_MAX_STATE], fev[CU_MAX_STATE];
    memset(run, 0, sizeof *run);
    run->v_rebound_m_s = NAN;
    run->method = c->method;
    run->rtol = o->rtol;
    int want_mid = tr->want_mid;
    cu_traj_free(tr);
    cu_traj_init(tr, n);
    tr->want_mid = want_mid;
    c->event_steps = 0;
    unsigned long evals0 = m->rhs_evals;
    double cpu0 = thread_cpu_s();

    double h = fmin(1e-5, c->cap_s);
    gsl_odeiv2_driver *d = new_driver(c, h);
    c->refine = new_driver(c, h);
    if (!d || !c->refine) {
        if (d)
            gsl_odeiv2_driver_free(d);
        if (c->refine)
            gsl_odeiv2_driver_free(c->refine);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (ODE driver)");
    }
    cu_status status = CU_OK;
    double t = 0.0;
    memcpy(y, m->y0, n * sizeof *y);
    cu_model_rhs(t, y, f, m);
    cu_obs ob;
    cu_model_observe(m, y, &ob);
    double E0 = ob.energy_J, eres = 0.0;
    if (record(c, tr, t, y, f, 1)) {
        status = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (trajectory)");
        goto done;
    }
    run->end = CU_END_MAX_TIME;
    double t_mark = 0.0;
    for (;;) {
        if (detect_stiff && run->steps > 0 && run->steps % CU_STIFF_WINDOW == 0) {
            if (t - t_mark < CU_STIFF_WINDOW * fmin(c->cap_s, CU_STIFF_REF_STEP_S) / CU_STIFF_RATIO) {
                run->stiff_switch = 1;
                status = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver", "stiff at t = %.6g s", t);
                goto done;
            }
            t_mark = t;
        }
        if (run->steps >= o->max_steps) {
            status = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver.max_steps",
                                  "%s needed more than %ld steps before the impact ended (t = %.6g s); "
                                  "a run that does not finish is not a result",
                                  cu_method_name(c->method), o->max_steps, t);
            goto done;
        }
        double t0 = t;
        memcpy(yprev, y, n * sizeof *y);
        memcpy(fprev, f, n * sizeof *f);
        if (h > c->cap_s)
            h = c->cap_s;
        int f_exact;
        int st = step_once(d, &t, o->max_time_s, &h, y, fprev, f, &f_exact);
        if (st != GSL_SUCCESS) {
            status = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver",
                                  "%s failed at t = %.6g s (x = %.6g m): %s", cu_method_name(c->method), t,
                                  y[m->ix], gsl_strerror(st));
            goto done;
        }
        run->steps++;
        if (!f_exact && cu_model_rhs(t, y, f, m) != GSL_SUCCESS) {
            status = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver", "non-finite state at t = %.6g s", t);
            goto done;
        }

        /* A chamber top crossed: cut the step there and restart the stepper, after recording a
         * maximum compression that came first. */
        int kink = -1, kink_ground = 0;
        double tk = t, ykink[CU_MAX_STATE];
        for (int i = 1; i < m->n_ch && kink < 0; i++)
            if (crossed_depth(c, i, yprev, y))
                kink = i;
        if (kink > 0) {
            double tm = INFINITY;
            if (locate(c, EV_DEPTH + kink, t0, yprev, fprev, t, y, f, &tk, yev) != GSL_SUCCESS) {
                status = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver", "event location failed");
                goto done;
            }
            memcpy(ykink, yev, n * sizeof *y);
            if (crossed(m, EV_MAXCOMP, yprev, y)) {
                if (locate(c, EV_MAXCOMP, t0, yprev, fprev, t, y, f, &tm, yev) != GSL_SUCCESS) {
                    status = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver", "event location failed");
                    goto done;
                }
            }
            /* (A maximum compression below the ground before the chamber top cannot happen for
             * any plausible step; if it did, the contact ends the run: handled below.) */
            kink_ground = tm < tk && ev_value(m, EV_GROUND, yev) <= 0;
            if (tm < tk && !kink_ground && (!run->has_max_compression || yev[m->ix] > run->x_max_m)) {
                run->has_max_compression = 1;
                run->t_max_compression_s = tm;
                run->x_max_m = yev[m->ix];
            }
        }
        if (kink > 0 && !kink_ground) {
            /* A terminal event before the chamber top -- the force reaching zero on the way up
             * just before a plate leaves the lower chamber's footprint -- belongs to [t0, tk],
             * where the right-hand side is smooth: end the step at the top and let the event
             * code below locate it there.  (Cutting and restarting on the far side lost it: no
             * sign change between the far side's step ends showed it, and bsimp at rtol 1e-10
             * found a rest 0.47 s later where rk8pd at 1e-8 found the lift-off.) */
            term_vals ga, gk;
            term_values(m, yprev, &ga);
            term_values(m, ykink, &gk);
            event_kind kb = terminal_any_v(&ga, &gk);
            /* not a rest: at a chamber top the body is still moving through the cushion's
             * geometry, and past it a plate's force drops (a rest accepted there ended a 5 kg run
             * 4.4 cm short of the depth it reached; a review found it) */
            if (kb != EV_MAXCOMP && kb != EV_REST) {
                t = tk;
                memcpy(y, ykink, n * sizeof *y);
                cu_model_rhs(t, y, f, m);
                kink = -1;
            }
        }
        if (kink > 0 && !kink_ground) {
            t = tk;
            memcpy(y, ykink, n * sizeof *y);
            /* The located state is within the tolerance of the top, on either side; as the
             * step's end it belongs to the near side: put it there by a hair, as the restart
             * below is put on the far side.  Left on the far side, the backward probe of its
             * second derivative straddled the jump (a plate's force) and the quintic of the step
             * overshot by 13 g mid-step at rtol 1e-3 (seen by the midpoint check). */
            /* dir: the side the body moves to; hair: the offset from the top, 1e-12 of the length scale */
            const double dir = y[m->iv] >= 0 ? 1.0 : -1.0, hair = 1e-12 * m->scale[m->ix];
            y[m->ix] = m->depth_m[kink] - dir * hair;
            cu_model_rhs(t, y, f, m);
            cu_model_observe(m, y, &ob);
            double rk = fabs(ob.energy_J - E0) / m->energy_ref_J;
            if (rk > eres)
                eres = rk;
            /* Record both sides of the discontinuity at the same time: the state as located (one
             * side, within tolerance) and the same state moved onto the other side by a hair, from
             * which the integration restarts.  Dense output then shows the jump as a jump. */
            if (record(c, tr, t, y, f, -1)) {
                status = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (trajectory)");
                goto done;
            }
            double lift_before = liftoff_of(m, cu_model_force(m, y));
            y[m->ix] = m->depth_m[kink] + dir * hair;
            cu_model_rhs(t, y, f, m);
            /* On the way up the force can also jump from positive to not positive at the top
             * itself (a plate's wetted area changes there): a lift-off at the cut, which no sign
             * change between the far side's step ends would show. */
            if (y[m->iv] < 0 && lift_before > 0 && liftoff_of(m, cu_model_force(m, y)) <= 0) {
                run->end = CU_END_SEPARATED;
                run->v_rebound_m_s = -y[m->iv];
                break;
            }
            gsl_odeiv2_step_reset(d->s);
            gsl_odeiv2_evolve_reset(d->e);
            if (record(c, tr, t, y, f, 1)) {
                status = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (trajectory)");
                goto done;
            }
            continue;
        }

        /* Events inside this step, earliest first: the non-terminal maximum compression can
         * precede a terminal event in the same step. */
        /* A maximum compression below the ground is a ground contact that the step's ends do not
         * show (the clearance dipped below zero and came back): the contact is then located on
         * [t0, t_b], t_b being that maximum, where the clearance has changed sign. */
        double tb = t, yb[CU_MAX_STATE], fb[CU_MAX_STATE];
        int ground_inside = 0, has_mc = 0;
        double tmc = 0.0;
        if (crossed(m, EV_MAXCOMP, yprev, y)) { /* every local maximum; the deepest counts */
            if (locate(c, EV_MAXCOMP, t0, yprev, fprev, t, y, f, &tmc, yev) != GSL_SUCCESS) {
                status = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver", "event location failed");
                goto done;
            }
            has_mc = 1;
        } else {
            /* v has the same sign at both ends (or rises), yet x may peak inside the step: the
             * interpolant's interior maximum, evaluated on the integrated solution */
            double s_in = 0.0;
            if (hermite_interior_max(yprev[m->ix], fprev[m->ix], y[m->ix], f[m->ix], t - t0, &s_in)) {
                tmc = t0 + s_in * (t - t0);
                if (advance(c, t0, yprev, tmc, yev) != GSL_SUCCESS) {
                    status = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver", "event location failed");
                    goto done;
                }
                has_mc = yev[m->ix] > yprev[m->ix] && yev[m->ix] > y[m->ix];
            }
        }
        if (has_mc && ev_value(m, EV_GROUND, yev) <= 0 && ev_value(m, EV_GROUND, yprev) > 0) {
            ground_inside = 1;
            tb = tmc;
            memcpy(yb, yev, n * sizeof *yb);
            cu_model_rhs(tb, yb, fb, m);
        } else if (has_mc) {
            if (!run->has_max_compression || yev[m->ix] > run->x_max_m) {
                run->t_max_compression_s = tmc;
                run->x_max_m = yev[m->ix];
            }
            run->has_max_compression = 1;
        }
        if (!ground_inside) {
            memcpy(yb, y, n * sizeof *yb);
            memcpy(fb, f, n * sizeof *fb);
        }
        event_kind term = EV_MAXCOMP;
        term_vals gprev, gend;
        if (ground_inside || crossed(m, EV_GROUND, yprev, y))
            term = EV_GROUND;
        else {
            /* the earliest terminal event of the step: one the scan finds inside it (a rest
             * before a lift-off the ends show: the force passes the weight on its way to zero),
             * else the one the ends show */
            term_values(m, yprev, &gprev);
            term_values(m, y, &gend);
            event_kind at_ends = terminal_between_v(&gprev, &gend);
            int fail = 0;
            term = terminal_inside(c, t0, yprev, fprev, &gprev, t, y, f, &gend, &tb, yb, fb, &fail);
            if (fail) {
                status = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver", "event location failed");
                goto done;
            }
            if (term == EV_MAXCOMP)
                term = at_ends;
        }
        if (term != EV_MAXCOMP) {
            double tev;
            if (locate(c, term, t0, yprev, fprev, tb, yb, fb, &tev, yev) != GSL_SUCCESS) {
                status = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver", "event location failed");
                goto done;
            }
            cu_model_rhs(tev, yev, fev, m);
            t = tev;
            memcpy(y, yev, n * sizeof *y);
            memcpy(f, fev, n * sizeof *f);
        }
        /* the run's last state is seen from behind only (past it the body may have left) */
        int end_side = term != EV_MAXCOMP || t >= o->max_time_s ? -1 : 0;
        cu_model_observe(m, y, &ob);
        double r = fabs(ob.energy_J - E0) / m->energy_ref_J;
        if (r > eres)
            eres = r;
        if (record(c, tr, t, y, f, end_side)) {
            status = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (trajectory)");
            goto done;
        }
        if (term == EV_GROUND) {
            run->end = CU_END_GROUND;
            run->ground_contact = 1;
            run->t_ground_s = t;
            run->v_ground_m_s = y[m->iv];
            if (!run->has_max_compression || run->t_max_compression_s > t || y[m->ix] > run->x_max_m) {
                /* the ground is the deepest point */
                run->x_max_m = y[m->ix];
                run->t_max_compression_s = t;
            }
            break;
        }
        if (term == EV_SEPARATION || term == EV_LIFTOFF) {
            run->end = CU_END_SEPARATED;
            run->v_rebound_m_s = -y[m->iv];
            break;
        }
        if (term == EV_REST) {
            run->end = CU_END_REST;
            break;
        }
        if (t >= o->max_time_s)
            break;
    }
    if (!run->has_max_compression || y[m->ix] > run->x_max_m) {
        /* still going down at the end (rest while settling, or max_time): the end is the deepest */
        run->x_max_m = y[m->ix];
        run->t_max_compression_s = t;
    }
    if (status == CU_OK && tr->want_mid) {
        /* The dense output's error is largest mid-step (the quintic's leading term s^3 (1-s)^3
         * h^6 y^(6)/720 peaks at s = 1/2, as the cubic's s^2 (1-s)^2 h^4 y''''/24 does) and the
         * error control does not see it: integrate to every step's midpoint so that simulate.c
         * can measure it on the interpolant it samples (docs/model.md, Numerical error). */
        tr->ymid = malloc(tr->n * (size_t)n * sizeof *tr->ymid);
        if (!tr->ymid) {
            status = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (trajectory midpoints)");
            goto done;
        }
        for (size_t k = 0; k + 1 < tr->n; k++) {
            double ta = tr->t[k], tz = tr->t[k + 1];
            double *ym = tr->ymid + k * n;
            if (!(tz > ta)) {
                memcpy(ym, tr->y + k * n, n * sizeof *ym);
                continue;
            }
            if (advance(c, ta, tr->y + k * n, ta + 0.5 * (tz - ta), ym) != GSL_SUCCESS) {
                status = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver", "midpoint integration failed at t = %.6g s",
                                      ta);
                goto done;
            }
        }
        memcpy(tr->ymid + (tr->n - 1) * n, tr->y + (tr->n - 1) * n, n * sizeof *tr->ymid);
    }
done:
    run->t_end_s = t;
    run->energy_residual_rel = eres;
    run->event_steps = c->event_steps;
    run->rhs_evals = m->rhs_evals - evals0;
    run->cpu_s = thread_cpu_s() - cpu0;
    gsl_odeiv2_driver_free(d);
    gsl_odeiv2_driver_free(c->refine);
    c->refine = NULL;
    return status;
}

/* explicit Runge-Kutta methods (and auto's first run): the quintic dense output and the cap that
 * widens with a loose tolerance; the others keep the cubic and half the unwidened cap */
static int method_is_rk(cu_method mth)
{
    return mth == CU_METHOD_AUTO || mth == CU_METHOD_RK8PD || mth == CU_METHOD_RKCK || mth == CU_METHOD_RKF45;
}

double cu_solver_step_cap_s(const cu_solver_opts *opts, cu_method method, double height_m, double impact_speed_m_s)
{
    double pulse_s = height_m / fmax(fabs(impact_speed_m_s), CU_PULSE_MIN_SPEED_M_S);
    if (opts->rtol > CU_CAP_LOOSE_RTOL && method_is_rk(method) && opts->max_step_auto) {
        /* looser than 1e-7, with the default max_step: both caps widen.  A max_step the scene
         * set keeps the cap as it was, min(max_step, T/50). */
        double loose = pow(opts->rtol / CU_CAP_LOOSE_RTOL, CU_CAP_LOOSE_EXPONENT);
        return fmin(opts->max_step_s * loose, CU_PULSE_CAP_FRAC * pulse_s * loose);
    }
    /* tighter than the default tolerance the cap shrinks like rtol^(1/8), so that the cap's own
     * error (~1e-8 of the SP 16's peak at 2 ms) does not stop rtol 1e-9 and 1e-10 buying accuracy
     * (2e-9 and 1e-10 with it; docs/model.md, "Solver") */
    double tight = fmin(1.0, pow(opts->rtol / CU_CAP_RTOL_REF, 1.0 / 8.0));
    return fmin(opts->max_step_s, CU_PULSE_CAP_FRAC * pulse_s * tight);
}

/* The dense output and cap of one method.  The explicit Runge-Kutta methods get the quintic and
 * cu_solver_step_cap_s, widened at a loose tolerance.  The others keep the cubic and half the
 * unwidened cap (a widened one broke bsimp on the huge vents: a 0.025 g peak for 0.0045 g at
 * rtol 1e-5): at most 1 ms, the cap they were
 * validated with, under the default max_step of 2 ms; a scene's larger max_step raises it (the
 * check run's halved cap still halves theirs, errest.c).  On a stiff problem,
 * which is what they are for, an implicit method's steps leave the fast modes' residual in f, and
 * y'' = J f multiplies it by the stiff eigenvalues (huge vents, bsimp: a 1.4 g peak from the
 * quintic where the converged one is 0.0045 g); and their error control misjudges large steps
 * (at 5 ms bsimp's huge-vents peak was 4519 g, at 12 ms its low-drop HIC36 5e-4 off). */
double cu_solver_run_cap_s(const cu_solver_opts *opts, cu_method method, double height_m, double impact_speed_m_s)
{
    double cap_s = cu_solver_step_cap_s(opts, method, height_m, impact_speed_m_s);
    return method_is_rk(method) ? cap_s : CU_OTHER_CAP_FRAC * cap_s;
}

static void method_numerics(ctx *c, cu_method mth, const cu_solver_opts *opts)
{
    c->method = mth;
    c->quintic = method_is_rk(mth);
    c->cap_s = cu_solver_run_cap_s(opts, mth, c->m->scale[c->m->ix], c->m->y0[c->m->iv]);
}

cu_status cu_solve(cu_model *m, const cu_solver_opts *opts, cu_traj *tr, cu_run *run, cu_error *err)
{
    ctx c;
    memset(&c, 0, sizeof c);
    c.m = m;
    c.sys.function = cu_model_rhs;
    c.sys.jacobian = cu_model_jac;
    c.sys.dimension = (size_t)m->dim;
    c.sys.params = m;
    if (opts->method != CU_METHOD_AUTO) {
        c.opts = opts;
        method_numerics(&c, opts->method, opts);
        return run_once(&c, 0, tr, run, err);
    }
    /* auto: the non-stiff 8th-order Runge-Kutta first; if its steps collapse (stiffness) or it
     * fails, run again with the Bader-Deuflhard semi-implicit extrapolation method (bsimp) and the
     * Jacobian: in the stiff tests it is the implicit stepper whose error control holds at every
     * tolerance (rk4imp and msbdf misjudge the stiff pressure equalisation at loose tolerances). */
    c.opts = opts;
    method_numerics(&c, CU_METHOD_RK8PD, opts);
    cu_error e1;
    cu_error_clear(&e1);
    cu_status st = run_once(&c, 1, tr, run, &e1);
    if (st == CU_OK || st == CU_ENOMEM) {
        if (st)
            *err = e1;
        return st;
    }
    long steps1 = run->steps;
    unsigned long evals1 = run->rhs_evals;
    double cpu1 = run->cpu_s;
    /* bsimp's error control delivers about 100x less accuracy than asked on these problems
     * (docs/model.md, Solver): ask it for 100x more. */
    cu_solver_opts tight = *opts;
    tight.rtol = fmax(opts->rtol / 100.0, 1e-13);
    c.opts = &tight;
    method_numerics(&c, CU_METHOD_BSIMP, opts); /* the cap of the scene's tolerance, as before */
    st = run_once(&c, 0, tr, run, err);
    run->stiff_switch = 1;
    run->rhs_evals += evals1;
    run->cpu_s += cpu1;
    run->explicit_steps = steps1; /* steps counts the run that produced the result */
    return st;
}
