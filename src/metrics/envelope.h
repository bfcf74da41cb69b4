/* envelope.h -- limit curves (level against duration) and the check of a clip curve against them.
 *
 * A limit curve says how high a level the body may hold for a duration T: points (T_i, a_i),
 * T ascending, read either as steps (a_i holds from T_i up to, not including, T_{i+1}) or as
 * straight lines between the points.  A curve covers [T_0, T_{n-1}]; at T_{n-1} itself the
 * level is a_{n-1}.  Example, DIN 14151-3 chest: 60 g may not be held for 3 ms or longer,
 * i.e. the step curve (3 ms, 60 g), (150 ms, 60 g).
 *
 * The envelope holds when the clip curve c(T) (metrics.h: cu_clip_curve) stays at or below
 * a_lim(T) at every duration of the grid that the curve covers.  Exactness: c(T) does not increase
 * with T and takes its largest value on [T_i, T_{i+1}) at T_i, so for a step curve checking the
 * grid points is the same as checking every T in the range as long as each breakpoint is a grid
 * point (cu_envelope_grid puts them there); the same holds for a linear piece whose level does
 * not decrease.  A falling linear piece is checked at the grid points only (result.exact = 0).
 *
 * Levels are in the unit of the clip curve (g for body acceleration); durations in s.
 */
#ifndef CU_ENVELOPE_H
#define CU_ENVELOPE_H

#include <stddef.h>

#include "error.h"

#define CU_LIMIT_MAX_POINTS 512

/* Default duration grid of cu_envelope_grid. */
#define CU_ENVELOPE_GRID_MIN_S 1e-4
#define CU_ENVELOPE_GRID_MAX_S 0.150
#define CU_ENVELOPE_GRID_PER_DECADE 20

typedef enum { CU_LIMIT_STEP = 0, CU_LIMIT_LINEAR = 1 } cu_limit_interp;

typedef struct {
    char name[128];     /* e.g. "DIN 14151-3 chest" */
    char source[512];   /* provenance: document, clause, or how the curve was derived */
    char status[64];    /* e.g. "normative", "informative", "derived" */
    int deciding;       /* 1: part of the verdict; 0: reported only */
    cu_limit_interp interp;
    size_t n;                          /* 1..CU_LIMIT_MAX_POINTS */
    double T_s[CU_LIMIT_MAX_POINTS];   /* strictly ascending, >= 0 */
    double level[CU_LIMIT_MAX_POINTS]; /* > 0 */
} cu_limit_curve;

/* Fill a curve from its points; checks them (CU_EINPUT with a message on a bad point).
 * name, source and status may be NULL (empty). */
cu_status cu_limit_curve_init(cu_limit_curve *c, const char *name, const char *source,
                              const char *status, int deciding, cu_limit_interp interp,
                              const double *T_s, const double *level, size_t n, cu_error *err);

/* The curve implied by an HIC limit for a constant pulse: a rectangle of level a lasting T has
 * HIC = a^2.5 min(T, W) (W the HIC window), so HIC <= HIC_lim requires a clip level
 * a(T) <= (HIC_lim / min(T, W))^0.4 (T in s, a in g).  window_s <= 0 leaves out the cap and
 * gives (HIC_lim / T)^0.4 for every T.  The curve is derived, not taken from a document: it
 * is sampled (linear) at the durations T_s[] > 0 of the clip-curve grid, so it is exact at
 * every grid point; status "derived", deciding 0. */
cu_status cu_limit_curve_hic(cu_limit_curve *c, const char *name, double hic_limit,
                             double window_s, const double *T_s, size_t nT, cu_error *err);

/* 1 when T lies in [T_0, T_{n-1}]. */
int cu_limit_curve_covers(const cu_limit_curve *c, double T_s);

/* a_lim(T); NAN outside the covered range. */
double cu_limit_curve_eval(const cu_limit_curve *c, double T_s);

/* The duration grid: 0, CU_ENVELOPE_GRID_MIN_S .. CU_ENVELOPE_GRID_MAX_S log-spaced with
 * per_decade points per decade (<= 0: the default), and every breakpoint of the given curves
 * (which may lie beyond 150 ms); sorted, values closer than 1e-9 relative merged (a breakpoint
 * keeps its exact value).  *T_out is malloc'ed (free() it). curves may be NULL when ncurves = 0. */
cu_status cu_envelope_grid(const cu_limit_curve *curves, size_t ncurves, int per_decade,
                           double **T_out, size_t *n_out, cu_error *err);

typedef struct {
    size_t checked;           /* grid durations inside the curve's range with a clip level */
    size_t uncovered;         /* grid durations inside the range without one (signal shorter than T) */
    double min_margin;        /* min of a_lim(T) - c(T) over the checked durations */
    double min_margin_T_s;    /* where it occurs (the shortest such T) */
    double limit_at_min;      /* a_lim and c at that duration */
    double level_at_min;
    double min_margin_rel;    /* min of (a_lim - c) / a_lim */
    double min_margin_rel_T_s;
    int holds;                /* min_margin >= 0 */
    int exact;                /* 1: the result holds for every T in the range, not only the grid */
} cu_envelope_result;

/* Check the clip curve (T_s[k], clip[k]), k < nT, T ascending, against the limit curve.  A NaN
 * clip level (the signal is shorter than T) is counted in `uncovered` and not checked.
 * CU_EINPUT when no grid duration with a clip level falls inside the curve's range. */
cu_status cu_envelope_check(const cu_limit_curve *lim, const double *T_s, const double *clip,
                            size_t nT, cu_envelope_result *res, cu_error *err);

#endif
