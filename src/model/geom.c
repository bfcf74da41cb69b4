/* geom.c -- wetted area and displaced volume of the top-sheet depression. */
#include "geom.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The level set {phi < x} is the set of points within distance r of a "core" set S: the
 * sphere's single lowest point, or the plate's rectangle.  For the sphere r comes from its
 * profile (the sheet hugs the sphere until the sphere's slope reaches the funnel slope, then
 * leaves it along the tangent); for the plate r = x / s. */
typedef struct {
    double x0, x1, y0, y1; /* core rectangle in landing-area coordinates (a point: x0 = x1) */
    double r;              /* distance */
    double W, L;           /* landing area [0, W] x [0, L] */
    int moment;            /* integrand: 0 area, 1 first moment in x, 2 in y (about the centre) */
} level_set;

/* The larger and the smaller of two finite numbers, inline: fmax and fmin are calls into libm
 * here (their NaN rules keep the compiler from using the instruction), about a tenth of the
 * table's build.  Not for NaN. */
static inline double max2(double a, double b) { return a >= b ? a : b; }
static inline double min2(double a, double b) { return a <= b ? a : b; }

/* asin at the ends of a row's range, where the area's integrals mostly take it (a row ending at
 * the core's edge, u = 0, or at the level set's end, u = r snapped to r): there it is 0 or
 * +-pi/2, the values asin itself returns, without the call. */
static inline double asin_at(double a)
{
    if (a == 0.0)
        return a;
    if (a == 1.0)
        return M_PI_2;
    if (a == -1.0)
        return -M_PI_2;
    return asin(a);
}

static double sphere_radius_at(double R, double s, double x)
{
    double q = sqrt(1.0 + s * s);
    double phi_t = R * (1.0 - 1.0 / q); /* depth where the sheet leaves the sphere */
    if (x <= phi_t) {
        double v = 2.0 * R * x - x * x;
        return v > 0.0 ? sqrt(v) : 0.0;
    }
    return R * s / q + (x - phi_t) / s;
}

/* Row y of the level set clipped to [0, W]: its length, or its first moment about the centre. */
static double chord(double y, void *p)
{
    const level_set *ls = p;
    double dy = 0.0;
    if (y < ls->y0)
        dy = ls->y0 - y;
    else if (y > ls->y1)
        dy = y - ls->y1;
    if (dy >= ls->r)
        return 0.0;
    double w = sqrt(ls->r * ls->r - dy * dy);
    double a = ls->x0 - w, b = ls->x1 + w;
    if (a < 0.0)
        a = 0.0;
    if (b > ls->W)
        b = ls->W;
    if (b <= a)
        return 0.0;
    if (ls->moment == 1)
        return 0.5 * (b * b - a * a) - 0.5 * ls->W * (b - a);
    if (ls->moment == 2)
        return (y - 0.5 * ls->L) * (b - a);
    return b - a;
}

/* Rows where the row function changes form: the ends of the level set, the core's y-edges and
 * the rows where an end of the row meets a wall.  Sorted, inside [0, L]; returns the count. */
static int breakpoints(const level_set *ls, double pts[16])
{
    double ylo = max2(0.0, ls->y0 - ls->r), yhi = min2(ls->L, ls->y1 + ls->r);
    int n = 0;
    pts[n++] = ylo;
    double cand[8] = {ls->y0, ls->y1, 0, 0, 0, 0, 0, 0};
    int nc = 2;
    double wl = ls->x0, wr = ls->W - ls->x1; /* distances of the core to the walls */
    if (wl < ls->r && wl > 0) {
        double d = sqrt(ls->r * ls->r - wl * wl);
        cand[nc++] = ls->y0 - d;
        cand[nc++] = ls->y1 + d;
    }
    if (wr < ls->r && wr > 0) {
        double d = sqrt(ls->r * ls->r - wr * wr);
        cand[nc++] = ls->y0 - d;
        cand[nc++] = ls->y1 + d;
    }
    for (int i = 0; i < nc; i++) { /* insertion sort of the candidates inside (ylo, yhi) */
        double c = cand[i];
        if (!(c > ylo && c < yhi))
            continue;
        int dup = 0;
        for (int j = 0; j < n; j++)
            if (fabs(pts[j] - c) < 1e-15)
                dup = 1;
        if (dup)
            continue;
        int k = n++;
        while (k > 0 && pts[k - 1] > c) {
            pts[k] = pts[k - 1];
            k--;
        }
        pts[k] = c;
    }
    pts[n++] = yhi;
    return n;
}

static double level_set_area(level_set *ls, gsl_integration_workspace *ws)
{
    double ylo = max2(0.0, ls->y0 - ls->r), yhi = min2(ls->L, ls->y1 + ls->r);
    if (yhi <= ylo)
        return 0.0;
    double pts[16];
    int n = breakpoints(ls, pts);
    /* Between breakpoints the row has one form: its ends are a wall or the core's edge -/+ w(u),
     * w = sqrt(r^2 - u^2) with u the distance outside the core's y-range, so every integral is
     * elementary: I0 = int du, I1 = int w du, I2 = int w^2 du, K0 = int u du, K1 = int u w du. */
    double r = ls->r, result = 0.0;
    /* A centred core's level set is symmetric about the core: an interval below it and its mirror
     * above have the same u-range (ua, ub) and so the same term, computed once (half the table's
     * build for a centred sphere).  Moment 2 weights the two by their side (c0, sgn): not shared. */
    double memo_ua[16], memo_ub[16], memo_term[16];
    int n_memo = 0;
    for (int i = 0; i + 1 < n; i++) {
        double ya = pts[i], yb = pts[i + 1];
        if (yb <= ya)
            continue;
        double ym = 0.5 * (ya + yb);
        int region = ym < ls->y0 ? -1 : (ym > ls->y1 ? 1 : 0);
        double ua, ub, c0, sgn; /* y = c0 + sgn u */
        if (region < 0) {
            ua = ls->y0 - yb, ub = ls->y0 - ya, c0 = ls->y0, sgn = -1.0;
        } else if (region > 0) {
            ua = ya - ls->y1, ub = yb - ls->y1, c0 = ls->y1, sgn = 1.0;
        } else {
            ua = ub = 0.0, c0 = 0.0, sgn = 0.0;
        }
        /* An end of the level set (y0 - r or y1 + r) comes back as u = r only to rounding, and
         * asin has an infinite slope at 1: a 1e-16 error in u would cost 1e-8 of area. */
        double snap = 1e-12 * max2(ls->L, r);
        if (region && r - ub < snap)
            ub = r;
        if (region && r - ua < snap)
            ua = r;
        int shared = region && ls->moment != 2, hit = -1;
        for (int k = 0; shared && k < n_memo && hit < 0; k++)
            if (memo_ua[k] == ua && memo_ub[k] == ub)
                hit = k;
        if (hit >= 0) {
            result += memo_term[hit];
            continue;
        }
        double um = 0.5 * (ua + ub);
        double wm = region ? sqrt(max2(r * r - um * um, 0.0)) : r;
        /* row = R - L, R = Rc + Rw w, L = Lc - Lw w */
        double Rc, Rw, Lc, Lw;
        if (ls->x1 + wm >= ls->W)
            Rc = ls->W, Rw = 0.0;
        else
            Rc = ls->x1, Rw = 1.0;
        if (ls->x0 - wm <= 0.0)
            Lc = 0.0, Lw = 0.0;
        else
            Lc = ls->x0, Lw = 1.0;
        double I0, I1, I2, K0, K1;
        if (region) {
            double wa = sqrt(max2(r * r - ua * ua, 0.0)), wb = sqrt(max2(r * r - ub * ub, 0.0));
            double aa = min2(1.0, max2(-1.0, ua / r)), ab = min2(1.0, max2(-1.0, ub / r));
            I0 = ub - ua;
            I1 = 0.5 * (ub * wb + r * r * asin_at(ab)) - 0.5 * (ua * wa + r * r * asin_at(aa));
            I2 = r * r * (ub - ua) - (ub * ub * ub - ua * ua * ua) / 3.0;
            K0 = 0.5 * (ub * ub - ua * ua);
            K1 = -(wb * wb * wb - wa * wa * wa) / 3.0;
        } else { /* inside the core's y-range: w = r, integrate over y directly */
            I0 = yb - ya;
            I1 = r * I0;
            I2 = r * r * I0;
            K0 = K1 = 0.0;
        }
        double C = Rc - Lc, D = Rw + Lw, term;
        if (ls->moment == 0) {
            term = C * I0 + D * I1;
        } else if (ls->moment == 1) {
            term = 0.5 * ((Rc * Rc - Lc * Lc) * I0 + 2.0 * (Rc * Rw + Lc * Lw) * I1 + (Rw * Rw - Lw * Lw) * I2) -
                   0.5 * ls->W * (C * I0 + D * I1);
        } else {
            if (region)
                term = (c0 - 0.5 * ls->L) * (C * I0 + D * I1) + sgn * (C * K0 + D * K1);
            else
                term = (C + D * r) * (0.5 * (yb * yb - ya * ya) - 0.5 * ls->L * (yb - ya));
        }
        result += term;
        if (shared) {
            memo_ua[n_memo] = ua;
            memo_ub[n_memo] = ub;
            memo_term[n_memo++] = term;
        }
    }
    (void)ws;
    return result;
}

/* The same integral by adaptive quadrature of the row function: an independent check of the
 * closed forms above (tests only; slow). */
static double level_set_quadrature(level_set *ls, gsl_integration_workspace *ws)
{
    double ylo = fmax(0.0, ls->y0 - ls->r), yhi = fmin(ls->L, ls->y1 + ls->r);
    if (yhi <= ylo)
        return 0.0;
    double pts[16];
    int n = breakpoints(ls, pts);
    gsl_function f = {chord, ls};
    double result = 0.0, abserr = 0.0;
    gsl_integration_qagp(&f, pts, (size_t)n, 0.0, 1e-13, 1000, ws, &result, &abserr);
    return result;
}

static void make_level_set(level_set *ls, const cu_cushion *c, const cu_impactor *imp, double px,
                           double py, double x)
{
    ls->W = c->width_m;
    ls->L = c->length_m;
    double cx = 0.5 * c->width_m + px, cy = 0.5 * c->length_m + py;
    if (imp->shape == CU_SHAPE_SPHERE) {
        ls->x0 = ls->x1 = cx;
        ls->y0 = ls->y1 = cy;
        ls->r = sphere_radius_at(imp->radius_m, c->funnel_slope, x);
    } else {
        ls->x0 = cx - 0.5 * imp->width_m;
        ls->x1 = cx + 0.5 * imp->width_m;
        ls->y0 = cy - 0.5 * imp->length_m;
        ls->y1 = cy + 0.5 * imp->length_m;
        ls->r = x / c->funnel_slope;
    }
}

/* Area of the core rectangle itself clipped to the landing area (r = 0 case; the chord
 * integral would need a zero-width row there). */
static double core_area(const level_set *ls)
{
    double w = fmin(ls->x1, ls->W) - fmax(ls->x0, 0.0);
    double l = fmin(ls->y1, ls->L) - fmax(ls->y0, 0.0);
    return (w > 0 && l > 0) ? w * l : 0.0;
}

static double area_ws(const cu_cushion *c, const cu_impactor *imp, double px, double py, double x,
                      gsl_integration_workspace *ws)
{
    if (x < 0.0)
        return 0.0;
    level_set ls;
    make_level_set(&ls, c, imp, px, py, x);
    ls.moment = 0;
    if (ls.r <= 0.0)
        return core_area(&ls);
    double full = c->width_m * c->length_m;
    /* A core covering the whole landing area: exact, and keeps the piston limit exact. */
    if (ls.x0 <= 0 && ls.x1 >= c->width_m && ls.y0 <= 0 && ls.y1 >= c->length_m)
        return full;
    double a = level_set_area(&ls, ws);
    return a > full ? full : a;
}

static void centroid_ws(const cu_cushion *c, const cu_impactor *imp, double px, double py, double x,
                        gsl_integration_workspace *ws, double *ex, double *ey);

cu_status cu_geom_check_quadrature(const cu_cushion *c, const cu_impactor *imp, double px, double py, double x,
                                   double out[6])
{
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
    if (!ws)
        return CU_ENOMEM;
    level_set ls;
    make_level_set(&ls, c, imp, px, py, x);
    for (int k = 0; k < 3; k++) {
        ls.moment = k;
        out[k] = level_set_area(&ls, ws);
        out[3 + k] = level_set_quadrature(&ls, ws);
    }
    gsl_integration_workspace_free(ws);
    return CU_OK;
}

double cu_geom_area_exact(const cu_cushion *c, const cu_impactor *imp, double px, double py, double x)
{
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
    if (!ws)
        return NAN;
    double a = area_ws(c, imp, px, py, x, ws);
    gsl_integration_workspace_free(ws);
    return a;
}

cu_status cu_geom_build(cu_geom *g, const cu_cushion *c, const cu_impactor *imp, double px, double py,
                        double x_max, cu_error *err)
{
    memset(g, 0, sizeof *g);
    if (!(x_max > 0.0) || !(c->funnel_slope > 0.0))
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "geometry: bad table range or funnel slope");
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
    if (!ws)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    g->area_top_m2 = c->width_m * c->length_m;
    g->x_max_m = x_max;
    g->dx_m = x_max / (CU_GEOM_NODES - 1);
    g->inv_dx_per_m = 1.0 / g->dx_m;
    /* An impact at the centre wets a region symmetric about the centre in x and in y (the
     * level set of a centred core clipped by a centred rectangle): its centroid is the centre,
     * exactly.  That saves as much work as the area table itself. */
    int centred = px == 0.0 && py == 0.0;
    for (int k = 0; k < CU_GEOM_NODES; k++) {
        g->A[k] = area_ws(c, imp, px, py, k * g->dx_m, ws);
        if (centred)
            g->ex[k] = g->ey[k] = 0.0;
        else
            centroid_ws(c, imp, px, py, k * g->dx_m, ws, &g->ex[k], &g->ey[k]);
    }
    /* Node slopes: one-sided differences of the exact area on a scale well below the node
     * spacing, then limited (Fritsch-Carlson) so the interpolant stays monotone like A. */
    double h = 1e-4 * g->dx_m;
    for (int k = 0; k < CU_GEOM_NODES; k++) {
        double x = k * g->dx_m;
        double up = area_ws(c, imp, px, py, x + h, ws);
        double slope = (up - g->A[k]) / h;
        if (k > 0) {
            double dn = area_ws(c, imp, px, py, x - h, ws);
            slope = 0.5 * (slope + (g->A[k] - dn) / h);
        }
        g->dA[k] = slope > 0.0 ? slope : 0.0;
    }
    for (int k = 0; k + 1 < CU_GEOM_NODES; k++) {
        double sec = (g->A[k + 1] - g->A[k]) / g->dx_m;
        if (sec <= 0.0) {
            g->dA[k] = g->dA[k + 1] = 0.0;
            continue;
        }
        double a = g->dA[k] / sec, b = g->dA[k + 1] / sec;
        double q = a * a + b * b;
        if (q > 9.0) {
            double t = 3.0 / sqrt(q);
            g->dA[k] = t * a * sec;
            g->dA[k + 1] = t * b * sec;
        }
    }
    gsl_integration_workspace_free(ws);
    g->V[0] = 0.0;
    for (int k = 0; k + 1 < CU_GEOM_NODES; k++) {
        /* integral over one interval of the cubic Hermite: dx (A0 + A1)/2 + dx^2 (d0 - d1)/12 */
        double dx = g->dx_m;
        g->V[k + 1] = g->V[k] + dx * 0.5 * (g->A[k] + g->A[k + 1]) + dx * dx * (g->dA[k] - g->dA[k + 1]) / 12.0;
    }
    for (int k = 0; k + 1 < CU_GEOM_NODES; k++) {
        /* Hermite basis, in powers of t: A = a0 + d0 t + c2 t^2 + c3 t^3 */
        double dx = g->dx_m, a0 = g->A[k], a1 = g->A[k + 1], d0 = g->dA[k] * dx, d1 = g->dA[k + 1] * dx;
        double c2 = 3.0 * (a1 - a0) - 2.0 * d0 - d1;
        double c3 = 2.0 * (a0 - a1) + d0 + d1;
        g->seg[k].a0 = a0;
        g->seg[k].d0 = d0;
        g->seg[k].c2 = c2;
        g->seg[k].c3 = c3;
        g->seg[k].c2_3 = c2 / 3.0;
        g->seg[k].v0 = g->V[k];
        g->seg[k].v1 = dx * a0;
        g->seg[k].v2 = dx * (d0 / 2.0);
        g->seg[k].v3 = dx * (c2 / 3.0);
        g->seg[k].v4 = dx * (c3 / 4.0);
    }
    return CU_OK;
}

/* Centroid of the wetted region relative to the centre of the landing area. */
static void centroid_ws(const cu_cushion *c, const cu_impactor *imp, double px, double py, double x,
                        gsl_integration_workspace *ws, double *ex, double *ey)
{
    level_set ls;
    make_level_set(&ls, c, imp, px, py, x < 0 ? 0 : x);
    if (ls.r <= 0.0) { /* the core alone: a point, or the plate's clipped rectangle */
        double x0 = fmax(ls.x0, 0.0), x1 = fmin(ls.x1, ls.W), y0 = fmax(ls.y0, 0.0), y1 = fmin(ls.y1, ls.L);
        *ex = 0.5 * (x0 + x1) - 0.5 * ls.W;
        *ey = 0.5 * (y0 + y1) - 0.5 * ls.L;
        return;
    }
    ls.moment = 0;
    double A = level_set_area(&ls, ws);
    ls.moment = 1;
    double mx = level_set_area(&ls, ws);
    ls.moment = 2;
    double my = level_set_area(&ls, ws);
    *ex = A > 0 ? mx / A : 0.0;
    *ey = A > 0 ? my / A : 0.0;
}

void cu_geom_centroid(const cu_geom *g, double x, double *ex_m, double *ey_m)
{
    double u = x <= 0 ? 0 : (x >= g->x_max_m ? CU_GEOM_NODES - 1 : x / g->dx_m);
    int k = (int)u;
    if (k > CU_GEOM_NODES - 2)
        k = CU_GEOM_NODES - 2;
    double t = u - k;
    *ex_m = (1 - t) * g->ex[k] + t * g->ex[k + 1];
    *ey_m = (1 - t) * g->ey[k] + t * g->ey[k + 1];
}

/* One point of the table's interpolant; inlined into both callers below. */
static inline void eval_one(const cu_geom *g, double x, double *A_out, double *V_out)
{
    /* x = 0 takes the limit from inside the contact: a plate touches with its whole face at once,
     * and the first stage of a step that starts at first contact must see that face. */
    if (x < 0.0) {
        *A_out = 0.0;
        if (V_out)
            *V_out = 0.0;
        return;
    }
    if (x >= g->x_max_m) {
        int k = CU_GEOM_NODES - 1;
        *A_out = g->A[k];
        if (V_out)
            *V_out = g->V[k] + g->A[k] * (x - g->x_max_m);
        return;
    }
    /* The node index k = (int)(x / dx) from a product: x / dx and x * (1 / dx) differ by a few
     * units in the last place, so their integer parts agree unless the quotient lies within
     * 1e-9 of an integer, where the division decides as it always did.  The division left on
     * the path is t's, which has to be x / dx's own rounding (the figures' bits depend on it). */
    double u = x * g->inv_dx_per_m;
    int k = (int)u;
    double fr = u - k;
    if (!(fr > 1e-9 && fr < 1.0 - 1e-9))
        k = (int)(x / g->dx_m);
    if (k > CU_GEOM_NODES - 2)
        k = CU_GEOM_NODES - 2;
    double dx = g->dx_m, t = (x - k * dx) / dx; /* t in [0, 1) */
    /* the interval's polynomial, its coefficients from the build (cu_geom.seg) */
    const double a0 = g->seg[k].a0, d0 = g->seg[k].d0, c2 = g->seg[k].c2, c3 = g->seg[k].c3;
    *A_out = a0 + t * (d0 + t * (c2 + t * c3));
    if (V_out)
        *V_out = g->seg[k].v0 + dx * t * (a0 + t * (d0 / 2.0 + t * (g->seg[k].c2_3 + t * c3 / 4.0)));
}

void cu_geom_eval(const cu_geom *g, double x, double *A_out, double *V_out)
{
    eval_one(g, x, A_out, V_out);
}

/* The model reads the table at every chamber top at once, at each right-hand side and each
 * resampled point (issue 14: the table was a sixth of a scene's cycles, most of it waiting on
 * its two dependent divisions).  In one loop without calls the points' divisions overlap; each
 * point is computed as cu_geom_eval computes it, so the numbers are the same to the bit. */
void cu_geom_eval_depths(const cu_geom *g, double x, const double *depth_m, int n, double *A_out,
                         double *V_out)
{
    for (int i = 0; i < n; i++)
        eval_one(g, x - depth_m[i], &A_out[i], &V_out[i]);
}

void cu_geom_eval_rows(const cu_geom *g, const double *x, size_t stride, size_t count, double depth_m, double *A_out,
                       double *V_out)
{
    const double dx = g->dx_m, inv = g->inv_dx_per_m;
    for (size_t j = 0; j < count; j++) {
        double xj = x[j * stride] - depth_m;
        if (xj < 0.0 || xj >= g->x_max_m) { /* outside the table: eval_one's ends, as they are */
            eval_one(g, xj, &A_out[j], &V_out[j]);
            continue;
        }
        /* eval_one without its divisions: the node from the product, t from a product too.  At a
         * node the product may pick the interval on either side, with t a rounding outside
         * [0, 1); the interpolant is C1 there, so either gives the node's values to a rounding. */
        int k = (int)(xj * inv);
        if (k > CU_GEOM_NODES - 2)
            k = CU_GEOM_NODES - 2;
        double t = (xj - k * dx) * inv;
        const double a0 = g->seg[k].a0, d0 = g->seg[k].d0, c2 = g->seg[k].c2, c3 = g->seg[k].c3;
        A_out[j] = a0 + t * (d0 + t * (c2 + t * c3));
        V_out[j] = g->seg[k].v0 + t * (g->seg[k].v1 + t * (g->seg[k].v2 + t * (g->seg[k].v3 + t * g->seg[k].v4)));
    }
}

/* Every input of cu_geom_build (see level sets and make_level_set: the cushion's width, length
 * and funnel slope, the impactor's shape and sizes, the landing point and the table's depth).
 * A new input of the geometry must be added here, or a hit would return stale tables. */
typedef struct {
    double W_m, L_m, slope, x_max_m;
    int shape;
    double radius_m, width_m, length_m, px_m, py_m;
} geom_key;

#define CU_GEOM_CACHE_SLOTS 8 /* a certification's landing points (centre, edges, corners) */

struct cu_geom_cache {
    int n, next;
    geom_key key[CU_GEOM_CACHE_SLOTS];
    cu_geom g[CU_GEOM_CACHE_SLOTS];
};

cu_geom_cache *cu_geom_cache_alloc(void)
{
    return calloc(1, sizeof(cu_geom_cache));
}

void cu_geom_cache_free(cu_geom_cache *cache)
{
    free(cache);
}

static int key_eq(const geom_key *a, const geom_key *b)
{
    /* field by field (no memcmp: padding), == so that only identical inputs match */
    return a->W_m == b->W_m && a->L_m == b->L_m && a->slope == b->slope && a->x_max_m == b->x_max_m &&
           a->shape == b->shape && a->radius_m == b->radius_m && a->width_m == b->width_m &&
           a->length_m == b->length_m && a->px_m == b->px_m && a->py_m == b->py_m;
}

cu_status cu_geom_build_cached(cu_geom_cache *cache, cu_geom *g, const cu_cushion *c, const cu_impactor *imp,
                               double px, double py, double x_max, cu_error *err)
{
    if (!cache)
        return cu_geom_build(g, c, imp, px, py, x_max, err);
    geom_key k = {c->width_m, c->length_m, c->funnel_slope, x_max, (int)imp->shape, imp->radius_m,
                  imp->width_m, imp->length_m, px, py};
    for (int i = 0; i < cache->n; i++)
        if (key_eq(&cache->key[i], &k)) {
            *g = cache->g[i];
            return CU_OK;
        }
    cu_status st = cu_geom_build(g, c, imp, px, py, x_max, err);
    if (st)
        return st; /* a failed build is not remembered */
    int slot = cache->n < CU_GEOM_CACHE_SLOTS ? cache->n++ : cache->next;
    if (cache->n == CU_GEOM_CACHE_SLOTS)
        cache->next = (slot + 1) % CU_GEOM_CACHE_SLOTS; /* oldest first once full */
    cache->key[slot] = k;
    cache->g[slot] = *g;
    return CU_OK;
}
