/* envelope.c -- limit curves and the envelope check of a clip curve (see envelope.h). */
#include "envelope.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void copy_text(char *dst, size_t size, const char *src)
{
    snprintf(dst, size, "%s", src ? src : "");
}

cu_status cu_limit_curve_init(cu_limit_curve *c, const char *name, const char *source,
                              const char *status, int deciding, cu_limit_interp interp,
                              const double *T_s, const double *level, size_t n, cu_error *err)
{
    const char *what = name && *name ? name : "limit curve";
    if (n < 1 || n > CU_LIMIT_MAX_POINTS)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "%s: %zu points (expected 1 to %d)",
                            what, n, CU_LIMIT_MAX_POINTS);
    if (interp != CU_LIMIT_STEP && interp != CU_LIMIT_LINEAR)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "%s: unknown interpolation", what);
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(T_s[i]) || T_s[i] < 0)
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                                "%s: point %zu: duration %g s is not a finite value >= 0", what, i + 1,
                                T_s[i]);
        if (i > 0 && !(T_s[i] > T_s[i - 1]))
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                                "%s: point %zu: durations must increase (%g s after %g s)", what,
                                i + 1, T_s[i], T_s[i - 1]);
        if (!isfinite(level[i]) || !(level[i] > 0))
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                                "%s: point %zu: level %g is not a finite value > 0", what, i + 1,
                                level[i]);
    }
    memset(c, 0, sizeof *c);
    copy_text(c->name, sizeof c->name, name);
    copy_text(c->source, sizeof c->source, source);
    copy_text(c->status, sizeof c->status, status);
    c->deciding = deciding ? 1 : 0;
    c->interp = interp;
    c->n = n;
    memcpy(c->T_s, T_s, n * sizeof *T_s);
    memcpy(c->level, level, n * sizeof *level);
    return CU_OK;
}

cu_status cu_limit_curve_hic(cu_limit_curve *c, const char *name, double hic_limit,
                             double window_s, const double *T_s, size_t nT, cu_error *err)
{
    if (!isfinite(hic_limit) || !(hic_limit > 0))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "HIC limit %g is not > 0", hic_limit);
    if (!isfinite(window_s))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "HIC window is not finite");
    double *T = malloc((nT ? nT : 1) * sizeof *T);
    double *a = malloc((nT ? nT : 1) * sizeof *a);
    if (!T || !a) {
        free(T);
        free(a);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    size_t n = 0;
    for (size_t k = 0; k < nT; k++) {
        if (!(T_s[k] > 0) || !isfinite(T_s[k]) || (n > 0 && !(T_s[k] > T[n - 1])))
            continue;
        double Te = window_s > 0 && T_s[k] > window_s ? window_s : T_s[k];
        T[n] = T_s[k];
        a[n] = pow(hic_limit / Te, 0.4);
        n++;
    }
    char src[512], nm[128];
    if (window_s > 0)
        snprintf(src, sizeof src,
                 "derived from the HIC limit %g with window %g ms for a constant pulse: "
                 "a_lim(T) = (HIC / min(T, W))^0.4, T in s, a in g",
                 hic_limit, window_s * 1e3);
    else
        snprintf(src, sizeof src,
                 "derived from the HIC limit %g for a constant pulse: a_lim(T) = (HIC / T)^0.4, "
                 "T in s, a in g",
                 hic_limit);
    if (name && *name)
        snprintf(nm, sizeof nm, "%s", name);
    else
        snprintf(nm, sizeof nm, "HIC %g", hic_limit);
    cu_status st = n == 0 ? cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                                         "%s: the grid has no duration > 0", nm)
                          : cu_limit_curve_init(c, nm, src, "derived", 0, CU_LIMIT_LINEAR, T, a, n, err);
    free(T);
    free(a);
    return st;
}

int cu_limit_curve_covers(const cu_limit_curve *c, double T_s)
{
    return c->n > 0 && T_s >= c->T_s[0] && T_s <= c->T_s[c->n - 1];
}

double cu_limit_curve_eval(const cu_limit_curve *c, double T_s)
{
    if (!cu_limit_curve_covers(c, T_s))
        return NAN;
    /* i: the last point with T_i <= T */
    size_t lo = 0, hi = c->n;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (c->T_s[mid] <= T_s)
            lo = mid;
        else
            hi = mid;
    }
    size_t i = lo;
    if (c->interp == CU_LIMIT_STEP || i + 1 >= c->n)
        return c->level[i];
    double f = (T_s - c->T_s[i]) / (c->T_s[i + 1] - c->T_s[i]);
    return c->level[i] + f * (c->level[i + 1] - c->level[i]);
}

typedef struct {
    double T;
    int breakpoint;
} grid_pt;

static int cmp_grid(const void *pa, const void *pb)
{
    const grid_pt *a = pa, *b = pb;
    return (a->T > b->T) - (a->T < b->T);
}

cu_status cu_envelope_grid(const cu_limit_curve *curves, size_t ncurves, int per_decade,
                           double **T_out, size_t *n_out, cu_error *err)
{
    *T_out = NULL;
    *n_out = 0;
    if (per_decade <= 0)
        per_decade = CU_ENVELOPE_GRID_PER_DECADE;
    const double lo = CU_ENVELOPE_GRID_MIN_S, hi = CU_ENVELOPE_GRID_MAX_S;
    size_t nlog = (size_t)ceil(log10(hi / lo) * per_decade - 1e-9) + 1;
    size_t cap = 1 + nlog + 1;
    for (size_t c = 0; c < ncurves; c++)
        cap += curves[c].n;
    grid_pt *g = malloc(cap * sizeof *g);
    if (!g)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    size_t m = 0;
    g[m++] = (grid_pt){0.0, 0};
    for (size_t k = 0; k < nlog; k++) {
        double T = lo * pow(10.0, (double)k / per_decade);
        if (T < hi * (1 - 1e-12))
            g[m++] = (grid_pt){T, 0};
    }
    g[m++] = (grid_pt){hi, 0};
    for (size_t c = 0; c < ncurves; c++)
        for (size_t i = 0; i < curves[c].n; i++)
            g[m++] = (grid_pt){curves[c].T_s[i], 1};
    qsort(g, m, sizeof *g, cmp_grid);

    double *T = malloc(m * sizeof *T);
    if (!T) {
        free(g);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    size_t n = 0;
    for (size_t r = 0; r < m;) {
        /* a run of values within 1e-9 relative of its first one */
        size_t q = r;
        double keep = g[r].T;
        int have_bp = g[r].breakpoint;
        while (q + 1 < m && g[q + 1].T - g[r].T <= 1e-9 * g[q + 1].T) {
            q++;
            if (g[q].breakpoint && !have_bp) {
                keep = g[q].T;
                have_bp = 1;
            }
        }
        T[n++] = keep;
        r = q + 1;
    }
    free(g);
    *T_out = T;
    *n_out = n;
    return CU_OK;
}

/* 1 when x is one of the grid values (to rounding). */
static int on_grid(const double *T, size_t nT, double x)
{
    size_t lo = 0, hi = nT;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (T[mid] < x)
            lo = mid + 1;
        else
            hi = mid;
    }
    double tol = 1e-12 * fabs(x);
    if (lo < nT && fabs(T[lo] - x) <= tol)
        return 1;
    return lo > 0 && fabs(T[lo - 1] - x) <= tol;
}

cu_status cu_envelope_check(const cu_limit_curve *lim, const double *T_s, const double *clip,
                            size_t nT, cu_envelope_result *res, cu_error *err)
{
    memset(res, 0, sizeof *res);
    res->min_margin = res->min_margin_rel = INFINITY;
    res->min_margin_T_s = res->min_margin_rel_T_s = NAN;
    res->limit_at_min = res->level_at_min = NAN;
    const char *what = lim->name[0] ? lim->name : "limit curve";
    for (size_t k = 0; k < nT; k++)
        if (!isfinite(T_s[k]) || (k > 0 && T_s[k] < T_s[k - 1]))
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                                "%s: clip-curve durations must be finite and ascending", what);
    for (size_t k = 0; k < nT; k++) {
        if (!cu_limit_curve_covers(lim, T_s[k]))
            continue;
        if (isnan(clip[k])) {
            res->uncovered++;
            continue;
        }
        double a = cu_limit_curve_eval(lim, T_s[k]);
        double m = a - clip[k], r = m / a;
        res->checked++;
        if (m < res->min_margin) {
            res->min_margin = m;
            res->min_margin_T_s = T_s[k];
            res->limit_at_min = a;
            res->level_at_min = clip[k];
        }
        if (r < res->min_margin_rel) {
            res->min_margin_rel = r;
            res->min_margin_rel_T_s = T_s[k];
        }
    }
    if (res->checked == 0)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                            "%s: no duration of the clip curve with a level falls in %g .. %g ms",
                            what, lim->T_s[0] * 1e3, lim->T_s[lim->n - 1] * 1e3);
    res->holds = res->min_margin >= 0;

    /* Exact for the whole range: every breakpoint on the grid, every duration checked, and no
     * falling linear piece (see envelope.h). */
    int exact = res->uncovered == 0;
    for (size_t i = 0; exact && i < lim->n; i++) {
        if (!on_grid(T_s, nT, lim->T_s[i]))
            exact = 0;
        if (lim->interp == CU_LIMIT_LINEAR && i + 1 < lim->n && lim->level[i + 1] < lim->level[i])
            exact = 0;
    }
    res->exact = exact;
    return CU_OK;
}
