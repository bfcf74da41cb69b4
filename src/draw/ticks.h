/* ticks.h -- axis tick values that a reader can take in at a glance.
 *
 * Linear axes use Heckbert's "nice numbers" loose labelling (Graphics Gems I, 1990): the step
 * is 1, 2 or 5 times a power of ten, and the axis is widened to the ticks just outside the
 * data, so the ends of the axis are labelled.  Heckbert's steps for target-2 .. target+2
 * ticks are compared and the one wasting the least axis (with a penalty for a tick count far
 * from the target) is taken, which keeps [0, 120] from becoming [0, 150].  cu_ticks_inside() keeps a given range exactly
 * (colour bars, heat-map axes whose ends are cell edges) and puts nice ticks inside it.
 * Log axes get a tick at every decade (or every k-th decade on wide ranges) with minor
 * ticks at 2 and 5 times the decade.
 *
 * Tick values are computed as integer * step with the power of ten applied last, so 0.3 is
 * the double nearest 0.3 rather than 0.1 + 0.1 + 0.1, and labels print cleanly.
 */
#ifndef CU_TICKS_H
#define CU_TICKS_H

#include <stddef.h>

#include "error.h"

#define CU_TICKS_MAX 512

typedef struct {
    double lo, hi;     /* the axis range (loose: the outermost ticks; inside: as given) */
    double step;       /* linear: tick spacing; log: decades between major ticks */
    int decimals;      /* linear: digits after the decimal point that label every tick */
    int log;           /* 1 for a log axis */
    int n;             /* number of ticks, ascending in v[] */
    double v[CU_TICKS_MAX];
    unsigned char major[CU_TICKS_MAX]; /* 1: a step tick (linear: all; log: the decades) */
    unsigned char label[CU_TICKS_MAX]; /* 1: print a label at this tick */
} cu_ticks;

/* Heckbert's nice number near x > 0: 1, 2, 5 or 10 times a power of ten; round = 1 takes the
 * nearest, round = 0 the smallest not below x. */
double cu_nice_number(double x, int round);

/* Loose labelling of the data range [dmin, dmax] with about `target` ticks (clamped to
 * 2..20).  The order of dmin and dmax does not matter.  A degenerate range (equal ends, or a
 * width below 1e-12 of the magnitude) is widened by 10 % of the value (by 1 around zero).
 * CU_EINPUT for a non-finite end. */
cu_status cu_ticks_linear(double dmin, double dmax, int target, cu_ticks *t, cu_error *err);

/* Nice ticks inside the fixed range [lo, hi] (the axis range stays [lo, hi]); of the same
 * candidate steps, the one giving the tick count nearest the target (at least two ticks). */
cu_status cu_ticks_inside(double lo, double hi, int target, cu_ticks *t, cu_error *err);

/* Log axis over [dmin, dmax] (both > 0): widened to whole decades; majors every k decades,
 * k the smallest of 1, 2, 3, 5, 10, 20, 50, 100 giving at most `target` majors; minors at 2
 * and 5 times each decade when k == 1, at the decades between the majors when k > 1.  When the range spans at most two decades the minors
 * are labelled too.  CU_EINPUT for an end that is not finite or outside 1e-200..1e200. */
cu_status cu_ticks_log(double dmin, double dmax, int target, cu_ticks *t, cu_error *err);

/* Label of tick i as plain UTF-8 (minus sign U+2212): linear "%.*f" with t->decimals
 * (scientific "1.5e+07" style when the numbers are huge or tiny); log "0.001", "1", "100",
 * or "1e-05" outside 1e-3..1e4. */
void cu_ticks_label(const cu_ticks *t, int i, char *buf, size_t size);

/* The label as set on a chart: a log tick outside 1e-3..1e4 reads 10⁻⁵ or 2×10⁻⁵ (Unicode
 * superscripts), otherwise as cu_ticks_label(). */
void cu_ticks_label_pretty(const cu_ticks *t, int i, char *buf, size_t size);

/* Format a number the way an axis with these ticks labels it (used for colour bars and
 * annotations that must match the axis). */
void cu_ticks_format(const cu_ticks *t, double v, char *buf, size_t size);

#endif
