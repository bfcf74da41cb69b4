/* tipover.c -- the cushion as a rigid body tilting about a base edge and sliding on the ground,
 * driven by the impact's dense samples (docs/model.md, Sec. 11). */
#include "tipover.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* the tail's RK4 step and how long it may run before the result counts as undecided */
#define TAIL_STEP_S 1e-3
#define TAIL_MAX_S 30.0
#define MAX_SPLITS 12
/* the load factor's search: relative resolution and range (beyond: "does not tip at any factor") */
#define LAMBDA_RTOL CU_TIP_LAMBDA_RTOL
#define LAMBDA_MAX 1e6
#define LAMBDA_MIN 1e-6

int cu_tipover_applicable(const cu_scene *s)
{
    return s->pos_x_m != 0.0 || s->pos_y_m != 0.0 || s->horizontal_velocity_m_s != 0.0 ||
           s->ground_slope_rad != 0.0;
}

/* Which edge: along y when the impact point is relatively closer to a y wall (x on a tie). */
static int axis_y(const cu_scene *s)
{
    const cu_cushion *c = &s->cushion;
    return fabs(s->pos_y_m) / c->length_m > fabs(s->pos_x_m) / c->width_m;
}

void cu_tip_body_from_scene(const cu_scene *s, cu_tip_body *b)
{
    const cu_cushion *c = &s->cushion;
    int ay = axis_y(s);
    double B = ay ? c->length_m : c->width_m, D = ay ? c->width_m : c->length_m, H = c->height_m;
    double M = c->mass_kg, df = c->frame_tube_diameter_m, rf = 0.5 * df;
    /* Default mass distribution: the fabric of the closed box and of the frame tube with one
     * areal density (the valves and seams spread with it); the tube's centre line lies r_f
     * below the top, along the four top edges. */
    double A_sh = 2.0 * (B * D + B * H + D * H), A_t = M_PI * df * 2.0 * (B + D);
    double sig = M / (A_sh + A_t), zt = H - rf;
    double hG = c->com_height_m > 0 ? c->com_height_m : (sig * A_sh * 0.5 * H + sig * A_t * zt) / M;
    double IG;
    if (c->gyration_radius_m > 0) {
        IG = M * c->gyration_radius_m * c->gyration_radius_m;
    } else {
        /* thin faces and thin tubes about the horizontal axis through G parallel to the edge;
         * the tube's own cross-section (m r_f^2 / 2) is left out: a lower bound, the safe side */
        double mt = sig * B * D, mw = sig * D * H, mp = sig * B * H, mtd = sig * A_t * D / (2.0 * (B + D)),
               mtb = sig * A_t * B / (2.0 * (B + D));
        double dz = 0.5 * H - hG, dt = zt - hG;
        IG = mt * (B * B / 12.0 + (H - hG) * (H - hG)) + mt * (B * B / 12.0 + hG * hG) +
             2.0 * mw * (H * H / 12.0 + 0.25 * B * B + dz * dz) + 2.0 * mp * ((B * B + H * H) / 12.0 + dz * dz) +
             2.0 * mtd * (0.25 * B * B + dt * dt) + 2.0 * mtb * (B * B / 12.0 + dt * dt);
    }
    /* The contained gas moves with the envelope: at least its mass at the box's centroid (its
     * rotational inertia about its own centroid is left out: lower bound).  Its weight is borne
     * by the buoyancy of the ambient air it displaces, to the overpressure's few per cent. */
    double rho = (s->ambient.pressure_Pa + c->initial_overpressure_Pa) / (s->ambient.gas_constant_J_kgK * s->ambient.temperature_K);
    double Mgas = rho * B * D * H;
    memset(b, 0, sizeof *b);
    b->half_base_m = 0.5 * B;
    b->com_height_m = hG;
    b->mass_kg = M;
    b->slide_mass_kg = M + Mgas;
    b->inertia_pivot_kg_m2 = IG + M * (0.25 * B * B + hG * hG) + Mgas * 0.25 * (B * B + H * H);
    b->jumper_mass_kg = s->impactor.mass_kg;
    b->friction = s->ground_friction;
    b->slope_rad = s->ground_slope_rad;
    b->gravity_m_s2 = s->ambient.gravity_m_s2;
    b->trip_height_m = fmax(hG, 0.5 * H);
    b->destab_factor = 1.0;
}

/* Every moment about P is a sum of terms; the ones that tilt (> 0) are multiplied by the
 * factor on the destabilising actions (1 for the real loads; the margin's load factor scales
 * them, docs/model.md Sec. 11). */
static double dst(const cu_tip_body *b, double m)
{
    return m > 0.0 ? b->destab_factor * m : m;
}

/* moment of the structure's weight about P, from sA = sin(th + a), cA = cos(th + a): the part of
 * its lever along the ground plane (h_G sin(th + a)) tilts, the part across (B/2 cos(th + a))
 * restores */
static double m_weight_sc(const cu_tip_body *b, double sA, double cA)
{
    double B2 = b->half_base_m, hG = b->com_height_m, W = b->mass_kg * b->gravity_m_s2;
    return dst(b, W * hG * sA) + dst(b, -W * B2 * cA);
}

static double m_weight(const cu_tip_body *b, double th)
{
    return m_weight_sc(b, sin(th + b->slope_rad), cos(th + b->slope_rad));
}

/* moment of a normal force Fn and a tangential force Ft at body point (d, h), from s = sin(th),
 * c = cos(th) */
static double m_load_sc(const cu_tip_body *b, double s, double c, double Fn, double Ft, double d, double h)
{
    double X = d * c - h * s, Y = d * s + h * c;
    return dst(b, Ft * Y) + dst(b, -Fn * X);
}

static double m_load(const cu_tip_body *b, double th, double Fn, double Ft, double d, double h)
{
    return m_load_sc(b, sin(th), cos(th), Fn, Ft, d, h);
}

static double m_static(const cu_tip_body *b, double th, double Fn, double Ft, double d, double h, cu_tip_tail mode)
{
    double mj = 0.0;
    if (mode == CU_TIP_TAIL_REST)
        mj = m_load(b, th, Fn, Ft, d, h);
    else if (mode == CU_TIP_TAIL_WORSE)
        mj = fmax(0.0, m_load(b, th, Fn, Ft, d, h));
    return m_weight(b, th) + mj;
}

double cu_tip_no_return_rad(const cu_tip_body *b, double Fn, double Ft, double d, double h, cu_tip_tail mode)
{
    if (m_static(b, 0.0, Fn, Ft, d, h, mode) >= 0.0)
        return 0.0;
    /* scan for the first sign change, then bisect it to rounding */
    const int N = 1000;
    double lo = 0.0, hi = NAN;
    for (int k = 1; k <= N; k++) {
        double th = 0.5 * M_PI * k / N;
        if (m_static(b, th, Fn, Ft, d, h, mode) >= 0.0) {
            hi = th;
            break;
        }
        lo = th;
    }
    if (isnan(hi))
        return 0.5 * M_PI; /* restores all the way onto its side */
    for (int it = 0; it < 200 && hi - lo > 1e-15; it++) {
        double mid = 0.5 * (lo + hi);
        if (m_static(b, mid, Fn, Ft, d, h, mode) >= 0.0)
            hi = mid;
        else
            lo = mid;
    }
    return 0.5 * (lo + hi);
}

/* ---- integration ------------------------------------------------------------------------ */

typedef struct {
    double th, om; /* tilt about P, rad; rate, rad/s */
    double u;      /* jumper's speed along the ground plane, towards P, relative to the ground */
    double vs, s;  /* base's sliding speed towards P and distance */
} tstate;

/* The loads over one interval: linear in time between two samples (or constant in the tail). */
typedef struct {
    double t0, h;
    double Fn0, Fn1, d0, d1, hh0, hh1;
    int jumper;         /* 0: no jumper load (NONE tail, or an absent jumper) */
    int worse;          /* the jumper's moment only where it tilts */
    int pinned;         /* on its base: th = om = 0 held by the ground */
    int jslide, bslide; /* modes frozen over the interval: jumper sliding, base sliding */
    double sa, ca;      /* sin and cos of the ground slope, computed once per run: the hot
                         * functions below need them at every evaluation */
} seg;

typedef struct {
    const cu_tip_body *b;
    double thmax, t_thmax, ommax;
    double th_nr, th_stop;
    int tipped;
    double t_tip;
    int slid;
    double t_slide;
    double t_stick;
    double lam_lift; /* the smallest R / D at th = 0 seen: below this factor the base cannot lift */
    int no_lift;     /* a run of the load factor's search: lam_lift is not needed (it does not
                      * depend on the factor and comes from the run at factor 1) */
} track;

static void seg_at(const seg *g, double tau, double *Fn, double *d, double *h)
{
    double f = g->h > 0 ? tau / g->h : 0.0;
    *Fn = g->Fn0 + f * (g->Fn1 - g->Fn0);
    *d = g->d0 + f * (g->d1 - g->d0);
    *h = g->hh0 + f * (g->hh1 - g->hh0);
    if (!g->jumper)
        *Fn = 0.0;
}

static double jumper_ft(const cu_tip_body *b, const seg *g, double Fn)
{
    if (!g->jumper)
        return 0.0;
    double mu = b->friction, wt = b->jumper_mass_kg * b->gravity_m_s2 * g->sa;
    return g->jslide ? mu * Fn : fmin(wt, mu * Fn);
}

static double base_accel(const cu_tip_body *b, const seg *g, double Fn, double Ft)
{
    if (!g->bslide)
        return 0.0;
    if (g->worse)
        Fn = Ft = 0.0; /* a rebounded jumper: the base slides as if it were absent (less friction) */
    double gr = b->gravity_m_s2;
    double N = Fn + b->mass_kg * gr * g->ca, D = Ft + b->mass_kg * gr * g->sa;
    return (D - b->friction * N) / b->slide_mass_kg;
}

/* sin and cos of th and of th + a (a: the ground slope) */
typedef struct {
    double th, s, c, sA, cA;
} trig;

/* By the library, and none at th = 0, where a cushion on its base spends most of every run (the
 * mode checks evaluate the moment there twice a piece): sin 0 = 0, cos 0 = 1 and sin(0 + a) =
 * sin a exactly, so the values are those of the library calls, bit for bit (they were 30 % of an
 * edge scene's time). */
static void trig_at(const cu_tip_body *b, const seg *g, double th, trig *t)
{
    t->th = th;
    t->s = 0.0, t->c = 1.0;
    if (th != 0.0)
        t->s = sin(th), t->c = cos(th);
    if (b->slope_rad == 0.0)
        t->sA = t->s, t->cA = t->c; /* th + 0 = th */
    else if (th == 0.0)
        t->sA = g->sa, t->cA = g->ca;
    else
        t->sA = sin(th + b->slope_rad), t->cA = cos(th + b->slope_rad);
}

/* The same at th = t0->th + dl for the small dl between the stages of one RK4 step (at most the
 * step times the rate: 1e-5 rad in the record), by the angle sums with sin dl and cos dl from
 * their series; the first omitted terms, dl^9 / 9! and dl^8 / 8!, are below 1e-20 relative for
 * |dl| <= 0.01, so the values agree with the library's to its rounding.  Larger dl: the library. */
static void trig_shift(const cu_tip_body *b, const seg *g, const trig *t0, double th, trig *t)
{
    double dl = th - t0->th;
    if (dl == 0.0) {
        *t = *t0;
        return;
    }
    if (!(fabs(dl) <= 1e-2)) {
        trig_at(b, g, th, t);
        return;
    }
    double d2 = dl * dl;
    double sd = dl * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0)));
    double cd = 1.0 - d2 / 2.0 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0));
    t->th = th;
    t->s = t0->s * cd + t0->c * sd;
    t->c = t0->c * cd - t0->s * sd;
    if (b->slope_rad == 0.0) {
        t->sA = t->s, t->cA = t->c;
    } else {
        t->sA = t0->sA * cd + t0->cA * sd;
        t->cA = t0->cA * cd - t0->sA * sd;
    }
}

static double moment_trig(const cu_tip_body *b, const seg *g, const trig *t, double Fn, double d, double h, double as)
{
    double s = t->s, c = t->c;
    double Ft = jumper_ft(b, g, Fn);
    double mj = m_load_sc(b, s, c, Fn, Ft, d, h);
    if (g->worse)
        mj = fmax(0.0, mj);
    /* a base that slides towards P and is braked pushes its top over P (d'Alembert at the
     * centre of mass); an accelerating base pulls it back, which is left out (safe side) */
    double trip = as < 0 ? -as * b->slide_mass_kg * (b->half_base_m * s + b->trip_height_m * c) : 0.0;
    return mj + m_weight_sc(b, t->sA, t->cA) + dst(b, trip);
}

static double moment(const cu_tip_body *b, const seg *g, double th, double Fn, double d, double h, double as)
{
    trig t;
    trig_at(b, g, th, &t);
    return moment_trig(b, g, &t, Fn, d, h, as);
}

/* The factor at which the moment at th = 0 would turn positive at seg time tau: restoring over
 * destabilising terms, neither scaled (the modes, and so F_t and the base's braking, do not
 * depend on the tilt or the factor).  After a rebound the jumper's restoring part is left out,
 * which can only lower the factor: still a factor at which nothing lifts. */
static double lift_factor(const cu_tip_body *b, const seg *g, double tau)
{
    double Fn, d, h;
    seg_at(g, tau, &Fn, &d, &h);
    double Ft = jumper_ft(b, g, Fn), as = base_accel(b, g, Fn, Ft);
    double W = b->mass_kg * b->gravity_m_s2;
    double Dm = Ft * h + W * b->com_height_m * g->sa, R = W * b->half_base_m * g->ca;
    if (d < 0)
        Dm += -Fn * d;
    else if (!g->worse)
        R += Fn * d;
    if (as < 0)
        Dm += -as * b->slide_mass_kg * b->trip_height_m;
    return Dm > 0 ? R / Dm : INFINITY;
}

/* The loads of a segment at one time: what every stage at that time shares. */
typedef struct {
    double Fn, d, h, Ft, as;
} loads_at;

static void loads_of(const cu_tip_body *b, const seg *g, double tau, loads_at *q)
{
    seg_at(g, tau, &q->Fn, &q->d, &q->h);
    q->Ft = jumper_ft(b, g, q->Fn);
    q->as = base_accel(b, g, q->Fn, q->Ft);
}

/* The derivatives at y under the loads q; t0: the trigonometry at a nearby tilt (the step's
 * start) to shift from. */
static void deriv(const cu_tip_body *b, const seg *g, const loads_at *q, const tstate *y, const trig *t0, tstate *dy)
{
    dy->th = g->pinned ? 0.0 : y->om;
    dy->om = 0.0;
    if (!g->pinned) {
        trig t;
        trig_shift(b, g, t0, y->th, &t);
        dy->om = moment_trig(b, g, &t, q->Fn, q->d, q->h, q->as) / b->inertia_pivot_kg_m2;
    }
    double gs = b->gravity_m_s2 * g->sa;
    dy->u = g->jumper && g->jslide ? gs - b->friction * q->Fn / b->jumper_mass_kg : 0.0;
    if (!g->jumper)
        dy->u = 0.0;
    dy->vs = q->as;
    dy->s = y->vs;
}

static void axpy(tstate *r, const tstate *y, double c, const tstate *k)
{
    r->th = y->th + c * k->th;
    r->om = y->om + c * k->om;
    r->u = y->u + c * k->u;
    r->vs = y->vs + c * k->vs;
    r->s = y->s + c * k->s;
}

static void rk4(const cu_tip_body *b, const seg *g, double tau, double h, const tstate *y, tstate *out)
{
    tstate k1, k2, k3, k4, tmp;
    trig t0;
    if (g->pinned)
        t0.th = t0.s = t0.sA = 0.0, t0.c = t0.cA = 1.0; /* not used: no moment while pinned */
    else
        trig_at(b, g, y->th, &t0); /* once per step; the later stages shift from it */
    loads_at qa, qm, qb; /* at the start, the middle (two stages) and the end */
    loads_of(b, g, tau, &qa);
    loads_of(b, g, tau + 0.5 * h, &qm);
    loads_of(b, g, tau + h, &qb);
    deriv(b, g, &qa, y, &t0, &k1);
    axpy(&tmp, y, 0.5 * h, &k1);
    deriv(b, g, &qm, &tmp, &t0, &k2);
    axpy(&tmp, y, 0.5 * h, &k2);
    deriv(b, g, &qm, &tmp, &t0, &k3);
    axpy(&tmp, y, h, &k3);
    deriv(b, g, &qb, &tmp, &t0, &k4);
    out->th = y->th + h / 6.0 * (k1.th + 2 * k2.th + 2 * k3.th + k4.th);
    out->om = y->om + h / 6.0 * (k1.om + 2 * k2.om + 2 * k3.om + k4.om);
    out->u = y->u + h / 6.0 * (k1.u + 2 * k2.u + 2 * k3.u + k4.u);
    out->vs = y->vs + h / 6.0 * (k1.vs + 2 * k2.vs + 2 * k3.vs + k4.vs);
    out->s = y->s + h / 6.0 * (k1.s + 2 * k2.s + 2 * k3.s + k4.s);
}

/* Set the modes for the state y at seg time tau: which of the jumper, the base and the tilt are
 * held by friction or by the ground. */
static void set_modes(const cu_tip_body *b, seg *g, double tau, const tstate *y, double tau_end)
{
    double Fn, d, h;
    seg_at(g, tau, &Fn, &d, &h);
    double mu = b->friction, gr = b->gravity_m_s2;
    g->jslide = g->jumper && (y->u > 0.0 || b->jumper_mass_kg * gr * g->sa > mu * Fn);
    double Ft = jumper_ft(b, g, Fn), Fb = g->worse ? 0.0 : Fn, Ftb = g->worse ? 0.0 : Ft;
    double N = Fb + b->mass_kg * gr * g->ca, D = Ftb + b->mass_kg * gr * g->sa;
    g->bslide = y->vs > 0.0 || D > mu * N;
    double as = base_accel(b, g, Fn, Ft);
    g->pinned = 0;
    if (y->th <= 0.0 && y->om <= 0.0) {
        double Fe, de, he;
        seg_at(g, tau_end, &Fe, &de, &he);
        double Fte = jumper_ft(b, g, Fe), ase = base_accel(b, g, Fe, Fte);
        /* held on its base while the moment presses it down at both ends of the piece (the
         * caller splits the piece where it changes sign) */
        g->pinned = moment(b, g, 0.0, Fn, d, h, as) <= 0.0 && moment(b, g, 0.0, Fe, de, he, ase) <= 0.0;
    }
}

static void note_max(track *k, double t0, double h, const tstate *a, const tstate *e)
{
    double th = e->th, t = t0 + h;
    if (a->om > 0.0 && e->om <= 0.0) {
        /* the peak inside the step, from the quadratic through the end rates */
        double al = (e->om - a->om) / h;
        if (al < 0.0) {
            double tp = -a->om / al, thp = a->th - a->om * a->om / (2.0 * al);
            if (thp > th) {
                th = thp;
                t = t0 + tp;
            }
        }
    }
    if (th > k->thmax) {
        k->thmax = th;
        k->t_thmax = t;
    }
    if (fabs(e->om) > k->ommax)
        k->ommax = fabs(e->om);
    if (!k->tipped && e->th >= k->th_nr && k->th_nr > 0.0) {
        k->tipped = 1;
        double f = e->th > a->th ? (k->th_nr - a->th) / (e->th - a->th) : 1.0;
        k->t_tip = t0 + fmin(1.0, fmax(0.0, f)) * h;
    }
}

/* One piece [tau, tau + h] of a segment with mode changes located and split off. */
static void advance(track *k, seg *g, double tau, double h, tstate *y)
{
    const cu_tip_body *b = k->b;
    for (int split = 0; h > 0.0; split++) {
        set_modes(b, g, tau, y, tau + h);
        if (!k->no_lift)
            k->lam_lift = fmin(k->lam_lift, fmin(lift_factor(b, g, tau), lift_factor(b, g, tau + h)));
        if (g->pinned && !g->jslide && !g->bslide)
            return; /* held on its base, nothing sliding: every derivative is 0, and the step below
                     * would return y bit for bit (the state of most samples of a wall impact) */
        if (!g->pinned && y->th <= 0.0 && y->om <= 0.0 && split < MAX_SPLITS) {
            /* lifts off inside the piece: find where the moment at th = 0 turns positive */
            double Fn, d, hh;
            seg_at(g, tau, &Fn, &d, &hh);
            double m0 = moment(b, g, 0.0, Fn, d, hh, base_accel(b, g, Fn, jumper_ft(b, g, Fn)));
            if (m0 <= 0.0) {
                seg_at(g, tau + h, &Fn, &d, &hh);
                double m1 = moment(b, g, 0.0, Fn, d, hh, base_accel(b, g, Fn, jumper_ft(b, g, Fn)));
                double f = m1 > m0 ? -m0 / (m1 - m0) : 1.0;
                double hp = fmin(h, fmax(0.0, f) * h);
                g->pinned = 1;
                tstate e;
                rk4(b, g, tau, hp, y, &e);
                e.th = e.om = 0.0;
                *y = e;
                tau += hp;
                h -= hp;
                g->pinned = 0;
                if (hp > 0.0)
                    continue;
            }
        }
        if (!g->pinned && y->th < 0.0)
            y->th = 0.0;
        tstate e;
        rk4(b, g, tau, h, y, &e);
        /* the earliest zero crossing among the jumper's slip, the base's slide and the tilt */
        double f = 1.0;
        int which = 0;
        if (g->jslide && y->u > 0.0 && e.u < 0.0 && y->u / (y->u - e.u) < f)
            f = y->u / (y->u - e.u), which = 1;
        if (g->bslide && y->vs > 0.0 && e.vs < 0.0 && y->vs / (y->vs - e.vs) < f)
            f = y->vs / (y->vs - e.vs), which = 2;
        if (!g->pinned && y->th > 0.0 && e.th < 0.0 && y->th / (y->th - e.th) < f)
            f = y->th / (y->th - e.th), which = 3;
        if (which == 0 || split >= MAX_SPLITS) {
            if (e.u < 0.0 && which == 1)
                e.u = 0.0;
            if (e.vs < 0.0)
                e.vs = 0.0;
            if (e.th < 0.0)
                e.th = e.om = 0.0;
            note_max(k, g->t0 + tau, h, y, &e);
            if (g->bslide && !k->slid && (e.vs > 0.0 || e.s > 0.0)) {
                k->slid = 1;
                k->t_slide = g->t0 + tau;
            }
            *y = e;
            return;
        }
        /* refine the crossing by secant steps on the re-integrated piece */
        double hp = f * h;
        for (int it = 0; it < 3; it++) {
            rk4(b, g, tau, hp, y, &e);
            double v0 = which == 1 ? y->u : which == 2 ? y->vs : y->th;
            double v1 = which == 1 ? e.u : which == 2 ? e.vs : e.th;
            if (fabs(v1) <= 1e-15 * (fabs(v0) + 1e-30) || v0 == v1)
                break;
            hp = fmin(h, fmax(0.0, hp * v0 / (v0 - v1)));
        }
        rk4(b, g, tau, hp, y, &e);
        if (which == 1) {
            e.u = 0.0;
            if (k->t_stick != k->t_stick) /* first stick */
                k->t_stick = g->t0 + tau + hp;
        } else if (which == 2) {
            e.vs = 0.0;
        } else {
            e.th = 0.0;
            e.om = 0.0; /* the base lands on the ground and stays: no bounce */
        }
        note_max(k, g->t0 + tau, hp, y, &e);
        if (g->bslide && !k->slid) {
            k->slid = 1;
            k->t_slide = g->t0 + tau;
        }
        *y = e;
        tau += hp;
        h -= hp;
    }
}

/* growable history: columns time, tilt, rate */
typedef struct {
    double *col[3];
    size_t n, cap;
} hist;

static int hist_push(hist *H, double t, double th, double om)
{
    if (H->n == H->cap) {
        size_t nc = H->cap ? 2 * H->cap : 1024;
        for (int c = 0; c < 3; c++) {
            double *p = realloc(H->col[c], nc * sizeof *p);
            if (!p)
                return -1;
            H->col[c] = p;
        }
        H->cap = nc;
    }
    double v[3] = {t, th, om};
    for (int c = 0; c < 3; c++)
        H->col[c][H->n] = v[c];
    H->n++;
    return 0;
}

static void hist_resample(const hist *H, cu_tip_result *r)
{
    r->n_hist = 0;
    if (H->n < 2)
        return;
    const double *T = H->col[0], *TH = H->col[1], *OM = H->col[2];
    double t0 = T[0], t1 = T[H->n - 1];
    size_t j = 0;
    for (int i = 0; i < CU_TIP_HIST_N; i++) {
        double t = t0 + (t1 - t0) * i / (CU_TIP_HIST_N - 1);
        while (j + 2 < H->n && T[j + 1] < t)
            j++;
        double dt = T[j + 1] - T[j], f = dt > 0 ? (t - T[j]) / dt : 0.0;
        f = fmin(1.0, fmax(0.0, f));
        r->hist_t_s[i] = t;
        r->hist_tilt_rad[i] = TH[j] + f * (TH[j + 1] - TH[j]);
        r->hist_rate_rad_s[i] = OM[j] + f * (OM[j + 1] - OM[j]);
    }
    r->n_hist = CU_TIP_HIST_N;
}

/* ---- deciding a run without following it to its end ---------------------------------------- */

/* What the load factor's search needs of a run: does it tip, and, where the run ended in the
 * conservative phase below, how much kinetic energy it had beyond the barrier (J): a number that
 * changes sign at the factor sought and is smooth in the factor, so the search can interpolate. */
typedef struct {
    int tips;
    double excess_J; /* NaN when the run was decided otherwise (tipped during the record, settled) */
} tip_decision;

/* int_{lo}^{hi} M(th) dth of the tail's moment (constant loads, modes frozen) by composite 5-point
 * Gauss-Legendre on n panels: for a piece on which M is smooth. */
static double moment_gauss(const cu_tip_body *b, const seg *g, double Fn, double d, double h, double lo, double hi,
                           int n)
{
    static const double X[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                0.9061798459386640};
    static const double W[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                0.2369268850561891};
    double w = (hi - lo) / n, sum = 0.0;
    for (int p = 0; p < n; p++) {
        double c = lo + (p + 0.5) * w;
        for (int q = 0; q < 5; q++)
            sum += W[q] * moment(b, g, c + 0.5 * w * X[q], Fn, d, h, 0.0);
    }
    return 0.5 * w * sum;
}

static int cmp_dbl(const void *pa, const void *pb)
{
    double a = *(const double *)pa, b = *(const double *)pb;
    return a < b ? -1 : a > b;
}

/* the jumper's moment before the rebound's max(0, .): where it changes sign the tail's moment has
 * a kink */
static double jumper_moment(const cu_tip_body *b, const seg *g, double th, double Fn, double d, double h)
{
    return m_load_sc(b, sin(th), cos(th), Fn, jumper_ft(b, g, Fn), d, h);
}

/* The same integral cut where M is not smooth, each piece by moment_gauss on n panels.  M is a sum
 * of terms A sin th + B cos th, each scaled by the load factor only where it tilts (dst), and
 * after a rebound the jumper's part only where it is positive: its derivative jumps where a term
 * changes sign -- the lever X = d cos th - h sin th (tan th = d / h), Y = d sin th + h cos th
 * (tan th = -h / d), the weight's sin(th + a) and cos(th + a) -- and where the jumper's moment
 * changes sign (found by bisection inside each piece: it is smooth there, and a combination of
 * sin and cos has at most one root in a piece shorter than pi).  Across a kink Gauss converges as
 * h^2 only and the two resolutions' difference understates the error; on the pieces it is
 * spectral. */
static double moment_integral(const cu_tip_body *b, const seg *g, double Fn, double d, double h, double lo,
                              double hi, int n)
{
    const double PI = M_PI;
    /* the two ends, at most the 8 candidates, and a jumper root in each of the 9 pieces between */
    double pts[2 + 8 + 9];
    int np = 0;
    double tx = atan2(d, h), ty = atan2(-h, d), a = b->slope_rad;
    /* the roots of X, Y, sin(th + a) and cos(th + a), each in both half-turns */
    const double cand[8] = {tx, tx + PI, ty, ty + PI, -a, PI - a, 0.5 * PI - a, -0.5 * PI - a};
    pts[np++] = lo;
    for (int i = 0; i < 8; i++)
        if (cand[i] > lo && cand[i] < hi)
            pts[np++] = cand[i];
    pts[np++] = hi;
    qsort(pts, (size_t)np, sizeof *pts, cmp_dbl);
    if (g->worse && g->jumper) {
        int n0 = np;
        for (int i = 0; i + 1 < n0; i++) {
            double x0 = pts[i], x1 = pts[i + 1];
            double f0 = jumper_moment(b, g, x0, Fn, d, h), f1 = jumper_moment(b, g, x1, Fn, d, h);
            if (!((f0 < 0.0 && f1 > 0.0) || (f0 > 0.0 && f1 < 0.0)))
                continue;
            for (int it = 0; it < 200 && x1 - x0 > 1e-15 * (1.0 + fabs(x0)); it++) {
                double xm = 0.5 * (x0 + x1), fm = jumper_moment(b, g, xm, Fn, d, h);
                if ((fm < 0.0) == (f0 < 0.0))
                    x0 = xm, f0 = fm;
                else
                    x1 = xm;
            }
            pts[np++] = 0.5 * (x0 + x1);
        }
        qsort(pts, (size_t)np, sizeof *pts, cmp_dbl);
    }
    double sum = 0.0;
    for (int i = 0; i + 1 < np; i++)
        if (pts[i + 1] > pts[i])
            sum += moment_gauss(b, g, Fn, d, h, pts[i], pts[i + 1], n);
    return sum;
}

/* The tail once the base and the jumper are held by friction: the loads are constant and no mode
 * can change any more (see the tail loop), so the tilt is a conservative one-degree-of-freedom
 * motion, I_P om' = M(th), with M the static moment of Sec. 11.3, negative on [0, th_nr) by the
 * definition of th_nr.  From (th0 < th_nr, om0) it passes th_nr exactly when its kinetic energy
 * covers the work the restoring moment takes on the way:
 *     E = I_P om0^2 / 2 + int_{th0}^{th_nr} M dth  >= 0   (and om0 >= 0);
 * otherwise it turns back (or is already falling), lands on its base and stays there.  E = 0 is
 * the run that creeps up to th_nr and lingers, which the integrated tail counts as undecided and
 * so as tipping: here too.  The quadrature's error (two resolutions compared, the difference
 * taken three times over) is added to E: a doubtful case tips (the margin's safe side). */
static void decide_conservative(const cu_tip_body *b, const seg *g, const tstate *y, double th_nr,
                                tip_decision *dec)
{
    double Fn, d, h;
    seg_at(g, 0.0, &Fn, &d, &h);
    double ke = 0.5 * b->inertia_pivot_kg_m2 * y->om * y->om;
    double coarse = moment_integral(b, g, Fn, d, h, y->th, th_nr, 8);
    double fine = moment_integral(b, g, Fn, d, h, y->th, th_nr, 16);
    /* the quadrature's error three times over, and 1e-12 of the energies for rounding (J) */
    double e = ke + fine, tol = 3.0 * fabs(fine - coarse) + 1e-12 * (ke + fabs(fine));
    dec->excess_J = y->om >= 0.0 ? e : NAN;
    dec->tips = y->om >= 0.0 && e >= -tol;
}

/* The run: the full one (dec == NULL: every figure and the history) or, for the load factor's
 * search, only its decision (dec != NULL: it ends as soon as the answer is known -- at the tilt of
 * no return, or where the tail becomes conservative -- and keeps no history).  Both integrate the
 * same steps up to that point, so they agree wherever the decided run ends by tipping or
 * settling during the integrated part. */
static cu_status run_tilt(const cu_tip_body *b, const cu_tip_loads *L, cu_tip_result *res, double *theta,
                          double *omega, tip_decision *dec, cu_error *err)
{
    memset(res, 0, sizeof *res);
    res->tail_excess_J = NAN;
    res->tip_time_s = res->slide_time_s = res->jumper_stick_time_s = NAN;
    if (L->n < 1)
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "tip-over: no samples");
    if (!(b->inertia_pivot_kg_m2 > 0) || !(b->mass_kg > 0) || !(b->slide_mass_kg > 0) || !(b->jumper_mass_kg > 0))
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "tip-over: body without mass or inertia");
    size_t n = L->n, last = n - 1;
    double gr = b->gravity_m_s2, mu = b->friction, sa = sin(b->slope_rad), ca = cos(b->slope_rad);
    /* the static loads after the record decide the tilt of no return */
    double Fr = b->jumper_mass_kg * gr * ca, Ftr = fmin(b->jumper_mass_kg * gr * sa, mu * Fr);
    double th_nr = cu_tip_no_return_rad(b, Fr, Ftr, L->d_m[last], L->h_m[last], L->tail);
    track k = {b, 0.0, L->t_s[0], 0.0, th_nr, fmin(2.0 * th_nr, 0.5 * M_PI), 0, NAN, 0, NAN, NAN, INFINITY, dec != NULL};
    res->no_return_tilt_rad = th_nr;
    if (!(th_nr > 0.0)) {
        /* it does not stand even without the impact */
        res->tipped = 1;
        res->tip_time_s = L->t_s[0];
        res->min_margin = res->tilt_margin = -1.0;
        res->t_min_margin_s = L->t_s[0];
        res->end_time_s = L->t_s[0];
        if (dec) {
            dec->tips = 1;
            dec->excess_J = NAN;
            return CU_OK;
        }
        for (size_t i = 0; i < n; i++) {
            if (theta)
                theta[i] = 0.0;
            if (omega)
                omega[i] = 0.0;
        }
        return CU_OK;
    }
    hist H = {0};
    tstate y = {0.0, 0.0, L->u0_m_s > 0 ? L->u0_m_s : 0.0, 0.0, 0.0};
    int stopped = 0, conservative_seen = 0;
    cu_status st = CU_OK;
    if (dec) {
        dec->tips = 0;
        dec->excess_J = NAN;
    }
    if (!dec && hist_push(&H, L->t_s[0], 0.0, 0.0))
        goto nomem;
    if (theta)
        theta[0] = 0.0;
    if (omega)
        omega[0] = 0.0;
    const double step_cap = L->tail_step_s > 0 ? L->tail_step_s : TAIL_STEP_S;
    for (size_t i = 0; i + 1 < n; i++) {
        if (!stopped) {
            seg g = {L->t_s[i], L->t_s[i + 1] - L->t_s[i], L->Fn_N[i], L->Fn_N[i + 1], L->d_m[i], L->d_m[i + 1],
                     L->h_m[i], L->h_m[i + 1], 1, 0, 0, 0, 0, sa, ca};
            if (g.h > 0.0) {
                /* one RK4 step per sample interval, but none longer than the tail's step: the
                 * samples are dense while the body is in contact, but after a rebound the record
                 * can end with one long interval of free flight (0.15 s on the SP 16 edge), where
                 * a single step was 1e-6 off in the load factor and 7e-6 in the largest tilt */
                int ns = g.h > step_cap ? (int)ceil(g.h / step_cap) : 1;
                for (int q = 0; q < ns; q++) {
                    double ta = g.h * q / ns, tb = q + 1 == ns ? g.h : g.h * (q + 1) / ns;
                    advance(&k, &g, ta, tb - ta, &y);
                }
            }
            if (dec && k.tipped) {
                dec->tips = 1;
                return CU_OK;
            }
            if (k.tipped && y.th >= k.th_stop)
                stopped = 1;
        }
        if (theta)
            theta[i + 1] = y.th;
        if (omega)
            omega[i + 1] = y.om;
        if (!dec && hist_push(&H, L->t_s[i + 1], y.th, y.om))
            goto nomem;
    }
    /* the tail: constant static loads until the cushion is back on its base or has fallen */
    double t = L->t_s[last], tmax = t + (L->tail_max_s > 0 ? L->tail_max_s : TAIL_MAX_S);
    double ht = L->tail_step_s > 0 ? L->tail_step_s : TAIL_STEP_S;
    while (!stopped) {
        seg g = {t, ht, Fr, Fr, L->d_m[last], L->d_m[last], L->h_m[last], L->h_m[last],
                 L->tail != CU_TIP_TAIL_NONE, L->tail == CU_TIP_TAIL_WORSE, 0, 0, 0, sa, ca};
        /* settled: on its base and pressed down.  With constant loads the modes can then only
         * change from sliding to stuck (jumper or base), which takes a tilting term away (the
         * braking base's) or makes one smaller (mu F_n -> the weight's share): nothing can tilt
         * it any more */
        set_modes(b, &g, 0.0, &y, ht);
        if (!k.no_lift)
            k.lam_lift = fmin(k.lam_lift, lift_factor(b, &g, 0.0));
        if (y.th <= 0.0 && y.om <= 0.0 && g.pinned)
            break;
        if (!g.jslide && !g.bslide && !g.pinned && (dec || !conservative_seen)) {
            /* the tail has become conservative: a search's run is decided here; the full run
             * notes the energy excess (the search's first interpolation point at this factor)
             * and integrates on */
            tip_decision here;
            decide_conservative(b, &g, &y, th_nr, dec ? dec : &here);
            if (dec)
                return CU_OK;
            res->tail_excess_J = here.excess_J;
            res->tail_energy_tips = here.tips;
            conservative_seen = 1;
        }
        if (t >= tmax) {
            res->undecided = 1;
            break;
        }
        advance(&k, &g, 0.0, ht, &y);
        t += ht;
        if (!dec && hist_push(&H, t, y.th, y.om))
            goto nomem;
        if (dec && k.tipped) {
            dec->tips = 1;
            return CU_OK;
        }
        if (k.tipped && y.th >= k.th_stop)
            stopped = 1;
    }
    if (dec) {
        /* settled (no tip) or out of time (undecided: counted as tipping) */
        dec->tips = res->undecided;
        return CU_OK;
    }
    res->end_time_s = t;
    res->max_tilt_rad = k.thmax;
    res->t_min_margin_s = k.t_thmax;
    res->max_tilt_rate_rad_s = k.ommax;
    res->tipped = k.tipped;
    res->tip_time_s = k.t_tip;
    res->slid = k.slid;
    res->slide_time_s = k.t_slide;
    res->slide_distance_m = y.s;
    res->jumper_stick_time_s = k.t_stick;
    res->lift_factor = k.lam_lift;
    res->min_margin = 1.0 - k.thmax / th_nr;
    if (res->undecided && res->min_margin > 0.0)
        res->min_margin = 0.0; /* it neither settled nor fell: never a pass */
    res->tilt_margin = res->min_margin;
    hist_resample(&H, res);
    goto out;
nomem:
    st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (tilt history)");
out:
    for (int c = 0; c < 3; c++)
        free(H.col[c]);
    return st;
}

cu_status cu_tip_integrate(const cu_tip_body *b, const cu_tip_loads *L, cu_tip_result *res, double *theta,
                           double *omega, cu_error *err)
{
    return run_tilt(b, L, res, theta, omega, NULL, err);
}

/* ---- the margin: the factor on the destabilising actions at which it tips ----------------- */

static cu_status tips_at(const cu_tip_body *b0, const cu_tip_loads *L, double lam, tip_decision *dec,
                        cu_error *err)
{
    cu_tip_body b = *b0;
    b.destab_factor = lam;
    cu_tip_result *r = malloc(sizeof *r);
    if (!r)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (tip-over)");
    cu_status st = run_tilt(&b, L, r, NULL, NULL, dec, err);
    free(r);
    return st;
}

/* lambda* between lo (seen not to tip) and hi (seen to tip) to a relative LAMBDA_RTOL.  Where both
 * ends were decided in the conservative tail, their energy excesses (< 0 at lo, >= 0 at hi) are a
 * smooth function of lambda with its root at lambda*: regula falsi with the Illinois weight on the
 * end kept by two interpolations in a row, a step at least a quarter of the tolerance inside the
 * bracket (so that the bracket closes once the estimate has converged), and bisection on log
 * lambda whenever an end has no excess or three interpolations in a row did not halve the
 * bracket.  Every step keeps the bracket
 * (lo does not tip, hi tips), so the answer has the bisection's guarantee with far fewer runs. */
static cu_status refine_bracket(const cu_tip_body *b, const cu_tip_loads *L, double *plo, double *phi_,
                                double flo, double fhi, int *runs, cu_error *err)
{
    double lo = *plo, hi = *phi_;
    int kept = 0;        /* +1: lo was kept by the last step, -1: hi */
    int last_secant = 0; /* the last step interpolated */
    int stall = 0;       /* interpolations in a row that did not halve the bracket */
    while (lo > 0.0 && isfinite(hi) && hi / lo - 1.0 > LAMBDA_RTOL) {
        double x, w0 = hi - lo;
        int secant = isfinite(flo) && isfinite(fhi) && flo < 0.0 && fhi >= 0.0 && fhi > flo && stall < 3;
        if (secant) {
            x = lo + (hi - lo) * (-flo / (fhi - flo));
            double tol = 0.25 * LAMBDA_RTOL * lo;
            x = fmin(fmax(x, lo + tol), hi - tol);
        } else {
            x = sqrt(lo * hi);
            stall = 0;
        }
        tip_decision d;
        cu_status st = tips_at(b, L, x, &d, err);
        if (st)
            return st;
        (*runs)++;
        if (d.tips) {
            hi = x;
            fhi = d.excess_J;
            if (secant && last_secant && kept == 1 && isfinite(flo))
                flo *= 0.5; /* Illinois: lo kept by two interpolations in a row */
            kept = 1;
        } else {
            lo = x;
            flo = d.excess_J;
            if (secant && last_secant && kept == -1 && isfinite(fhi))
                fhi *= 0.5;
            kept = -1;
        }
        if (secant)
            stall = hi - lo > 0.5 * w0 ? stall + 1 : 0;
        last_secant = secant;
    }
    *plo = lo;
    *phi_ = hi;
    return CU_OK;
}

/* A bracket of lambda* as it is being found: lo does not tip, hi tips, with their energy excesses
 * (NaN where a run was decided otherwise). */
typedef struct {
    double lo, flo, hi, fhi;
    int runs;
} bracket;

/* One run at factor x, put on its side of the bracket; *tips says which. */
static cu_status probe(const cu_tip_body *b, const cu_tip_loads *L, double x, bracket *k, int *tips, cu_error *err)
{
    tip_decision d;
    cu_status st = tips_at(b, L, x, &d, err);
    if (st)
        return st;
    k->runs++;
    *tips = d.tips;
    if (d.tips)
        k->hi = x, k->fhi = d.excess_J;
    else
        k->lo = x, k->flo = d.excess_J;
    return CU_OK;
}

/* Upwards from x, doubling until a run tips (or the bracket's known hi is reached: factor 1 for a
 * run that tips there); beyond LAMBDA_MAX: does not tip at any factor. */
static cu_status grow_up(const cu_tip_body *b, const cu_tip_loads *L, double x, bracket *k, cu_error *err)
{
    for (int tips = 0;; x *= 2.0) {
        if (x >= k->hi)
            return CU_OK;
        cu_status st = probe(b, L, x, k, &tips, err);
        if (st || tips)
            return st;
        if (x > LAMBDA_MAX) {
            k->hi = INFINITY;
            return CU_OK;
        }
    }
}

/* Downwards from x, halving until a run does not tip (or the bracket's known lo is reached:
 * factor 1 for a run that does not tip there); below LAMBDA_MIN: it tips under its own weight
 * alone (lo = 0). */
static cu_status grow_down(const cu_tip_body *b, const cu_tip_loads *L, double x, bracket *k, cu_error *err)
{
    for (int tips = 1;; x *= 0.5) {
        if (x <= k->lo)
            return CU_OK;
        cu_status st = probe(b, L, x, k, &tips, err);
        if (st || !tips)
            return st;
        if (x < LAMBDA_MIN) {
            k->lo = 0.0;
            return CU_OK;
        }
    }
}

/* From a guess: factors hint (1 -+ r) on side dir (-1: looking for one that does not tip below
 * the guess, +1: one that tips above it), r growing 8-fold from rel while the run lands on the
 * wrong side (which narrows the other side of the bracket); an end already known beyond the
 * next factor stands; far from the guess the plain halving or doubling takes over. */
static cu_status expand(const cu_tip_body *b, const cu_tip_loads *L, double hint, double rel, int dir, bracket *k,
                        cu_error *err)
{
    for (double r = rel;; r *= 8.0) {
        double x = hint * (1.0 + dir * r);
        if (dir < 0 && x <= k->lo)
            return CU_OK;
        if (dir > 0 && x >= k->hi)
            return CU_OK;
        if (dir < 0 && r > 0.5)
            return grow_down(b, L, x, k, err);
        if (dir > 0 && r > 1.0)
            return grow_up(b, L, x, k, err);
        int tips;
        cu_status st = probe(b, L, x, k, &tips, err);
        if (st || tips == (dir > 0))
            return st;
    }
}

/* lambda* by bracketing and then refine_bracket, assuming that more destabilising load never tips
 * less; the margin is 1 - 1 / lo with lo the largest factor seen not to tip, so the search's own
 * error lies on the safe side.  The bracket starts from factor 1, whose run is the caller's (and
 * whose tail's energy excess, if it became conservative, is the first interpolation point):
 * halving below it when that run tips; else from the lift factor (below it nothing lifts;
 * checked by a run, since the factor is taken at the sample ends only), doubling.  A guess
 * (hint +- hint_rel) replaces those starting points by its two ends, widened 8-fold at a time
 * where an end proves wrong. */
static cu_status load_factor(const cu_tip_body *b, const cu_tip_loads *L, double hint, double hint_rel,
                             cu_tip_result *res, cu_error *err)
{
    /* factor 1 tips by the integration or by the energy test the search's other runs decide by,
     * whichever says so: the two rules may differ at the boundary, and the bracket must not put
     * factor 1 on the stable side where the search's own rule would tip it */
    int t1 = res->tipped || res->undecided || res->tail_energy_tips, tips = 0;
    /* factor 0 never tips (nothing destabilises), factor 1 is the caller's run */
    bracket k = t1 ? (bracket){0.0, NAN, 1.0, res->tail_excess_J, 0} : (bracket){1.0, res->tail_excess_J, INFINITY, NAN, 0};
    cu_status st = CU_OK;
    int hinted = isfinite(hint) && hint > 0.0 && hint_rel > 0.0 && hint_rel < 0.5 && (t1 ? hint < 1.0 : hint > 1.0);
    if (!t1 && !(res->lift_factor < LAMBDA_MAX)) {
        k.lo = k.hi = INFINITY; /* no destabilising action at all, or none that could ever lift it */
    } else if (hinted) {
        if (!(st = expand(b, L, hint, hint_rel, -1, &k, err)))
            st = expand(b, L, hint, hint_rel, +1, &k, err);
    } else if (t1) {
        st = grow_down(b, L, 0.5, &k, err);
    } else {
        /* the lift factor is taken at the sample ends only: start a hair below it, by the
         * search's resolution, and check */
        double first = fmax(1.0, res->lift_factor * (1.0 - LAMBDA_RTOL));
        if (first > 1.0 && (st = probe(b, L, first, &k, &tips, err)))
            return st;
        if (!(first > 1.0 && tips))
            st = grow_up(b, L, 2.0 * first, &k, err);
    }
    if (st)
        return st;
    double lo = k.lo, hi = k.hi;
    int runs = k.runs;
    double flo = k.flo, fhi = k.fhi;
    if ((st = refine_bracket(b, L, &lo, &hi, flo, fhi, &runs, err)))
        return st;
    res->load_factor_runs = runs;
    res->load_factor = isfinite(hi) ? lo : INFINITY;
    double ml = isfinite(hi) ? (lo > 0.0 ? 1.0 - 1.0 / lo : -INFINITY) : 1.0;
    res->tilt_margin = res->min_margin;
    if (ml < res->min_margin)
        res->min_margin = ml;
    if (res->min_margin < -1e6)
        res->min_margin = -1e6; /* keep the figure finite for the error bar */
    return CU_OK;
}

/* ---- the scene -------------------------------------------------------------------------- */

int cu_tip_loads_from_samples(const cu_scene *s, const cu_geom *geom, const double *t, const double *F,
                              const double *x, size_t n, int separated, cu_tip_body *b, cu_tip_loads *L, double *Fn,
                              double *d, double *h)
{
    const cu_cushion *c = &s->cushion;
    int ay = axis_y(s);
    double off = ay ? s->pos_y_m : s->pos_x_m;
    double dir = off < 0 ? -1.0 : 1.0; /* towards the pivot edge */
    cu_tip_body_from_scene(s, b);
    double B2 = b->half_base_m, H = c->height_m, rf = 0.5 * c->frame_tube_diameter_m;
    /* On the tube (centre line on the wall line, the strip within r_f of it): the tube is far
     * too weak in bending to bridge a body's load to the corners ((pi/2) p_f r_f^3 against
     * F D / 4), so it bears where the body is; across the tube's width the bearing point is not
     * known, and its outermost possible place, r_f further out, bounds the lever arm */
    double to_wall = B2 - fabs(off);
    int on_tube = to_wall < rf;
    for (size_t i = 0; i < n; i++) {
        double Fi = isfinite(F[i]) && F[i] > 0 ? F[i] : 0.0;
        double xi = isfinite(x[i]) ? x[i] : 0.0;
        double ex = 0.0, ey = 0.0;
        if (xi >= 0)
            cu_geom_centroid(geom, xi, &ex, &ey);
        double e_c = dir * (ay ? ey : ex);
        Fn[i] = Fi;
        d[i] = B2 - e_c;
        if (on_tube && to_wall - rf < d[i])
            d[i] = to_wall - rf;
        /* the wetted surface lies between the body's lowest point and the rim: the rim's
         * height bounds both lever arms from above */
        h[i] = H;
    }
    double u_h = fabs(s->horizontal_velocity_m_s), a = s->ground_slope_rad;
    cu_tip_loads l = {t, Fn, d, h, n, u_h * cos(a) + s->impact_velocity_m_s * sin(a),
                      separated ? CU_TIP_TAIL_WORSE : CU_TIP_TAIL_REST, 50.0 * (n > 1 ? (t[n - 1] - t[0]) / (n - 1) : 2e-5),
                      TAIL_MAX_S};
    if (l.tail_step_s > TAIL_STEP_S || !(l.tail_step_s > 0))
        l.tail_step_s = TAIL_STEP_S;
    *L = l;
    return on_tube;
}

cu_status cu_tip_load_factor(const cu_tip_body *b, const cu_tip_loads *L, double hint, double hint_rel,
                             cu_tip_result *res, cu_error *err)
{
    return load_factor(b, L, hint, hint_rel, res, err);
}

cu_status cu_tipover_eval(const cu_scene *s, const cu_geom *geom, const double *t, const double *F, const double *x,
                          size_t n, int separated, cu_tip_result *res, double *margin, double *theta, double *omega,
                          cu_error *err)
{
    return cu_tipover_eval_hint(s, geom, t, F, x, n, separated, NAN, 0.0, 0, res, margin, theta, omega, err);
}

cu_status cu_tipover_eval_hint(const cu_scene *s, const cu_geom *geom, const double *t, const double *F,
                               const double *x, size_t n, int separated, double lf_hint, double lf_hint_rel,
                               int tail_half, cu_tip_result *res, double *margin, double *theta, double *omega,
                               cu_error *err)
{
    memset(res, 0, sizeof *res);
    res->applicable = cu_tipover_applicable(s);
    if (n < 1)
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "tip-over: no samples");
    const cu_cushion *c = &s->cushion;
    int ay = axis_y(s);
    double *Fn = malloc(n * sizeof *Fn), *d = malloc(n * sizeof *d), *h = malloc(n * sizeof *h);
    double *th = theta ? theta : malloc(n * sizeof *th), *om = omega ? omega : malloc(n * sizeof *om);
    if (!Fn || !d || !h || !th || !om) {
        free(Fn), free(d), free(h);
        if (!theta)
            free(th);
        if (!omega)
            free(om);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (tip-over)");
    }
    cu_tip_body b;
    cu_tip_loads L;
    int on_tube = cu_tip_loads_from_samples(s, geom, t, F, x, n, separated, &b, &L, Fn, d, h);
    /* the check run at half the sampling halves 50 spacings by itself; at the 1 ms cap it would
     * not (adapt's 0.1 ms inner sampling: both at 1 ms), so its cap is halved too */
    if (tail_half && L.tail_step_s > 0.5 * TAIL_STEP_S)
        L.tail_step_s = 0.5 * TAIL_STEP_S;
    double B2 = b.half_base_m, D = ay ? c->width_m : c->length_m, B = 2.0 * B2;
    double u_h = fabs(s->horizontal_velocity_m_s), a = s->ground_slope_rad;
    int applicable = res->applicable;
    cu_status st = cu_tip_integrate(&b, &L, res, th, om, err);
    res->tail_step_s = L.tail_step_s;
    res->applicable = applicable;
    res->on_tube = on_tube;
    if (st == CU_OK)
        st = load_factor(&b, &L, lf_hint, lf_hint_rel, res, err);
    if (st == CU_OK) {
        double Z = B * (B / 3.0 + D) / (2.0 * (B + D)), mu = s->ground_friction;
        double wt = s->impactor.mass_kg * s->ambient.gravity_m_s2 * sin(a);
        res->min_wall_margin = INFINITY;
        res->t_min_wall_margin_s = NAN;
        double v0 = s->impact_velocity_m_s > 0 ? s->impact_velocity_m_s : 1.0;
        for (size_t i = 0; i < n; i++) {
            double nr = res->no_return_tilt_rad;
            if (margin)
                margin[i] = nr > 0 ? 1.0 - th[i] / nr : -1.0;
            double X = d[i] * cos(th[i]) - h[i] * sin(th[i]);
            if (fabs(om[i] * X) / v0 > res->coupling_rel)
                res->coupling_rel = fabs(om[i] * X) / v0;
            if (!(Fn[i] > 0))
                continue;
            /* the walls' demand about the base centre: the contact load's offset and the
             * friction's height; their tension is what the gas pushes up on the top minus F */
            int sliding = !(t[i] >= res->jumper_stick_time_s);
            double Ft = sliding && u_h + s->impact_velocity_m_s * sin(a) > 0 ? mu * Fn[i] : fmin(wt, mu * Fn[i]);
            double A = 0.0;
            cu_geom_eval(geom, isfinite(x[i]) ? x[i] : 0.0, &A, NULL);
            if (!(A > 0))
                continue;
            /* tension: the mean pressure under the body F / A (a chamber's own pressure for one
             * chamber) on the unwetted top, which the walls hold down */
            double T = Fn[i] / A * (B * D - A);
            double demand = fabs(Fn[i] * (B2 - d[i]) + Ft * h[i]);
            double wm = T > 0 ? 1.0 - demand / (T * Z) : -INFINITY;
            if (demand == 0.0)
                wm = 1.0;
            if (wm < res->min_wall_margin) {
                res->min_wall_margin = wm;
                res->t_min_wall_margin_s = t[i];
            }
        }
        if (!isfinite(res->min_wall_margin) && res->min_wall_margin > 0)
            res->min_wall_margin = NAN; /* no contact sample */
    }
    free(Fn), free(d), free(h);
    if (!theta)
        free(th);
    if (!omega)
        free(om);
    return st;
}
