/* geom.h -- how far the impactor presses the top sheet in, as volume and wetted area.
 *
 * Lumped depression model (docs/model.md, "Geometry"): the top sheet follows the impactor's
 * lower surface and, beyond it, falls away as a funnel of constant slope s (dz/dr) towards
 * the frame; the walls clip it.  With phi(p) the height of that surface above the impactor's
 * lowest point at a point p of the landing area R, the sheet's depression at penetration x is
 * d(p) = max(0, x - phi(p)), the displaced volume is Vd(x) = integral_R d dA and its derivative
 * is the wetted area A(x) = |{p in R : phi(p) < x}|, exactly.  The force on the impactor is
 * then (p - p_amb) A(x) by virtual work.
 *
 * A(x) is computed accurately at table nodes (quadrature of chord lengths) and interpolated by
 * a C1 cubic Hermite; Vd is the exact integral of that interpolant, so F = -dp dV/dx holds to
 * rounding and the energy audit is exact up to the ODE error.  A constant A (a plate covering
 * the whole top) is reproduced exactly: the piston limit V = A (H - x).
 */
#ifndef CU_GEOM_H
#define CU_GEOM_H

#include "config.h"
#include "error.h"

#define CU_GEOM_NODES 257

typedef struct {
    double dx_m;                  /* node spacing */
    double inv_dx_per_m;          /* 1 / dx_m, for the node index only (cu_geom_eval) */
    double x_max_m;               /* last node; beyond it A stays A(x_max) */
    double A[CU_GEOM_NODES];      /* wetted area at nodes, m^2 */
    double dA[CU_GEOM_NODES];     /* dA/dx at nodes, m */
    double V[CU_GEOM_NODES];      /* displaced volume at nodes, m^3 (exact integral of the interpolant) */
    double ex[CU_GEOM_NODES], ey[CU_GEOM_NODES]; /* centroid of the wetted region from the centre, m */
    /* The interpolant of interval k in powers of t = (x - k dx) / dx: A = a0 + t (d0 + t (c2 + t c3))
     * (m^2) and Vd = V[k] + dx t (a0 + t (d0 / 2 + t (c2 / 3 + t c3 / 4))) (m^3), with d0 = dA[k] dx
     * and c2, c3 from the Hermite conditions; c2_3 = c2 / 3.  Computed once when the table is
     * built, by the operations cu_geom_eval used to repeat at every point (issue 14), so the values
     * are the same to the bit. */
    struct {
        double a0, d0, c2, c3, c2_3, v0;
        /* Vd in powers of t with dx folded in, v0 + t (v1 + t (v2 + t (v3 + t v4))): v1 = dx a0,
         * v2 = dx d0 / 2, v3 = dx c2 / 3, v4 = dx c3 / 4 -- for the resampling's look-up
         * (cu_geom_eval_rows), which may round differently; the right-hand side's keeps the form
         * above */
        double v1, v2, v3, v4;
    } seg[CU_GEOM_NODES - 1];
    double area_top_m2;           /* landing area W x L */
} cu_geom;

/* Build the tables for an impactor at (pos_x_m, pos_y_m) from the centre of the landing area.
 * x_max_m: deepest penetration tabulated (the cushion height is enough). */
cu_status cu_geom_build(cu_geom *g, const cu_cushion *c, const cu_impactor *imp, double pos_x_m,
                        double pos_y_m, double x_max_m, cu_error *err);

/* Tables already built, kept by a caller that runs many scenes (issue 14: building one is
 * ~0.85 M instructions, 5 % of a scene, and every scene of a certification or of an error
 * bar's check run at one landing point has the same).  An explicit object, used by one thread at
 * a time like every workspace; a lookup compares every input the tables depend on (the
 * cushion's width, length, funnel slope and height, the impactor's shape and sizes, the landing
 * point), exactly, so a hit returns the very tables cu_geom_build would build. */
typedef struct cu_geom_cache cu_geom_cache;

cu_geom_cache *cu_geom_cache_alloc(void);
void cu_geom_cache_free(cu_geom_cache *cache);

/* cu_geom_build through the cache (NULL: no cache, a plain build). */
cu_status cu_geom_build_cached(cu_geom_cache *cache, cu_geom *g, const cu_cushion *c, const cu_impactor *imp,
                               double pos_x_m, double pos_y_m, double x_max_m, cu_error *err);

/* Wetted area A(x) (m^2) and displaced volume Vd(x) (m^3); both 0 for x < 0 (no contact).
 * Vd may be NULL. */
void cu_geom_eval(const cu_geom *g, double x_m, double *A_m2, double *Vd_m3);
/* The same at x_m - depth_m[i] for i < n: A_m2[i], Vd_m3[i] (both required), bit for bit. */
void cu_geom_eval_depths(const cu_geom *g, double x_m, const double *depth_m, int n, double *A_m2,
                         double *Vd_m3);
/* The same at x_m[j * stride] - depth_m for j < count (the depth of one chamber top below many
 * states' x): A_m2[j], Vd_m3[j], without a division (the interval's t from x times 1 / dx), so
 * within a rounding of cu_geom_eval, not to the bit: for the resampling (cu_model_force_rows), whose
 * values feed no step of the integration; the right-hand side keeps cu_geom_eval_depths. */
void cu_geom_eval_rows(const cu_geom *g, const double *x_m, size_t stride, size_t count, double depth_m, double *A_m2,
                       double *Vd_m3);

/* Centroid of the wetted region relative to the centre of the landing area (linear
 * interpolation of the tabulated values; used by the tip-over model, not by the ODE). */
void cu_geom_centroid(const cu_geom *g, double x_m, double *ex_m, double *ey_m);

/* Closed-form area and first moments (x, y) of the level set at x (out[0..2]) next to the same
 * integrals by adaptive quadrature (out[3..5]): the tests' independent check. */
cu_status cu_geom_check_quadrature(const cu_cushion *c, const cu_impactor *imp, double pos_x_m, double pos_y_m,
                                   double x_m, double out[6]);

/* The exact (untabulated) wetted area, for tests and for building the tables. */
double cu_geom_area_exact(const cu_cushion *c, const cu_impactor *imp, double pos_x_m, double pos_y_m,
                          double x_m);

#endif
