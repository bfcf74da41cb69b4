/* iso18571.c -- ISO/TS 18571 objective rating (see iso18571.h, docs/iso18571.md). */
#include "iso18571.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cfc.h"

void cu_iso18571_params_default(cu_iso18571_params *p)
{
    p->a0 = 0.05;
    p->b0 = 0.5;
    p->kz = 2.0;
    p->eps_p = 0.2;
    p->kp = 1.0;
    p->eps_m = 0.5;
    p->km = 1.0;
    p->eps_s = 2.0;
    p->ks = 1.0;
    p->dtw_band = 0.1;
    p->w_z = 0.4;
    p->w_p = 0.2;
    p->w_m = 0.2;
    p->w_s = 0.2;
}

const char *cu_iso18571_grade_name(cu_iso18571_grade g)
{
    switch (g) {
    case CU_ISO18571_EXCELLENT:
        return "excellent";
    case CU_ISO18571_GOOD:
        return "good";
    case CU_ISO18571_FAIR:
        return "fair";
    default:
        return "poor";
    }
}

cu_iso18571_grade cu_iso18571_grade_of(double overall)
{
    if (overall > 0.94)
        return CU_ISO18571_EXCELLENT;
    if (overall > 0.80)
        return CU_ISO18571_GOOD;
    if (overall > 0.58)
        return CU_ISO18571_FAIR;
    return CU_ISO18571_POOR;
}

static cu_status check_params(const cu_iso18571_params *p, cu_error *err)
{
    const struct {
        const char *name;
        double v;
    } pos[] = {{"kz", p->kz},       {"eps_p", p->eps_p}, {"kp", p->kp}, {"eps_m", p->eps_m},
               {"km", p->km},       {"eps_s", p->eps_s}, {"ks", p->ks}, {"b0", p->b0},
               {"dtw_band", p->dtw_band}};
    for (size_t i = 0; i < sizeof pos / sizeof pos[0]; i++)
        if (!(pos[i].v > 0.0) || !isfinite(pos[i].v))
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, pos[i].name,
                                "ISO/TS 18571 parameter %s = %g must be positive", pos[i].name,
                                pos[i].v);
    if (!(p->a0 >= 0.0 && p->a0 < p->b0))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "a0",
                            "inner corridor a0 = %g must lie in [0, b0 = %g)", p->a0, p->b0);
    if (!(p->eps_p < 1.0) || !(p->dtw_band <= 1.0))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "eps_p",
                            "eps_p = %g and dtw_band = %g must be fractions below 1", p->eps_p,
                            p->dtw_band);
    double w[4] = {p->w_z, p->w_p, p->w_m, p->w_s}, sum = 0.0;
    for (int i = 0; i < 4; i++) {
        if (!(w[i] >= 0.0) || !isfinite(w[i]))
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "weights",
                                "ISO/TS 18571 weights must be >= 0");
        sum += w[i];
    }
    if (fabs(sum - 1.0) > 1e-9)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "weights",
                            "ISO/TS 18571 weights sum to %g, not 1", sum);
    return CU_OK;
}

/* Score of an error e that reaches 0 at eps: 1 at e = 0, ((eps - e)/eps)^k between. */
static double error_score(double e, double eps, double k)
{
    if (e <= 0.0)
        return 1.0;
    if (e >= eps)
        return 0.0;
    return pow((eps - e) / eps, k);
}

static double corridor_score(const double *t, const double *c, size_t n,
                             const cu_iso18571_params *p)
{
    double tnorm = 0.0;
    for (size_t i = 0; i < n; i++)
        tnorm = fmax(tnorm, fabs(t[i]));
    double inner = p->a0 * tnorm, outer = p->b0 * tnorm, sum = 0.0;
    for (size_t i = 0; i < n; i++) {
        double d = fabs(c[i] - t[i]);
        if (tnorm == 0.0) /* no corridor has width: only exact agreement counts */
            sum += d == 0.0 ? 1.0 : 0.0;
        else if (d < inner)
            sum += 1.0;
        else if (d <= outer)
            sum += pow((outer - d) / (outer - inner), p->kz);
    }
    return sum / (double)n;
}

/* Pearson correlation of x[0..m) and y[0..m).  Undefined when either is constant; then it is
 * taken as 1 for identical segments and 0 otherwise. */
static double correlation(const double *x, const double *y, size_t m)
{
    double mx = 0.0, my = 0.0;
    for (size_t i = 0; i < m; i++) {
        mx += x[i];
        my += y[i];
    }
    mx /= (double)m;
    my /= (double)m;
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (size_t i = 0; i < m; i++) {
        double dx = x[i] - mx, dy = y[i] - my;
        sxy += dx * dy;
        sxx += dx * dx;
        syy += dy * dy;
    }
    if (sxx == 0.0 || syy == 0.0)
        return memcmp(x, y, m * sizeof *x) == 0 ? 1.0 : 0.0;
    return sxy / (sqrt(sxx) * sqrt(syy));
}

/* Magnitude error after DTW of x (computed, rows i) against y (reference, columns j), both
 * of length L, within the band |i - j| < r.  The optimal path's sums of |x_i - y_j| and |y_j|
 * are carried along with the accumulated cost, so no path is stored: each cell inherits them
 * from the predecessor it chose, which is the one back-tracking would choose (ties go to
 * (i-1, j), then (i, j-1), then (i-1, j-1)). */
static cu_status dtw_magnitude_error(const double *x, const double *y, size_t L, size_t r,
                                     double *num_out, double *den_out, cu_error *err)
{
    size_t w = 2 * r - 1; /* cells per row: j from i - r + 1 to i + r - 1 */
    double *mem = malloc(6 * w * sizeof *mem);
    if (!mem)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL,
                            "out of memory for dynamic time warping (%zu cells a row)", w);
    double *pd = mem, *pn = mem + w, *pe = mem + 2 * w; /* previous row: cost, num, den */
    double *cd = mem + 3 * w, *cn = mem + 4 * w, *ce = mem + 5 * w;
    const double inf = INFINITY;
    for (size_t i = 0; i < L; i++) {
        /* column of offset 0 in row i is j = i - r + 1 (may be negative) */
        for (size_t o = 0; o < w; o++) {
            long j = (long)i - (long)r + 1 + (long)o;
            cd[o] = inf;
            if (j < 0 || j >= (long)L)
                continue;
            double diff = x[i] - y[j];
            double cost = diff * diff;
            if (i == 0 && j == 0) {
                cd[o] = cost;
                cn[o] = fabs(diff);
                ce[o] = fabs(y[j]);
                continue;
            }
            /* predecessors: vertical (i-1, j) is offset o+1 of the previous row, horizontal
             * (i, j-1) offset o-1 of this row, diagonal (i-1, j-1) offset o of the previous */
            double best = inf, bn = 0.0, be = 0.0;
            if (i > 0 && o + 1 < w && pd[o + 1] < best) {
                best = pd[o + 1];
                bn = pn[o + 1];
                be = pe[o + 1];
            }
            if (j > 0 && o > 0 && cd[o - 1] < best) {
                best = cd[o - 1];
                bn = cn[o - 1];
                be = ce[o - 1];
            }
            if (i > 0 && j > 0 && pd[o] < best) {
                best = pd[o];
                bn = pn[o];
                be = pe[o];
            }
            if (best == inf)
                continue; /* unreachable inside the band; kept for safety */
            cd[o] = cost + best;
            cn[o] = bn + fabs(diff);
            ce[o] = be + fabs(y[j]);
        }
        double *t;
        t = pd, pd = cd, cd = t;
        t = pn, pn = cn, cn = t;
        t = pe, pe = ce, ce = t;
    }
    /* (L-1, L-1) sits at offset r - 1 of the last row */
    int ok = isfinite(pd[r - 1]);
    *num_out = pn[r - 1];
    *den_out = pe[r - 1];
    free(mem);
    if (!ok)
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL,
                            "dynamic time warping found no path (L %zu, band %zu)", L, r);
    return CU_OK;
}

/* Central differences (one-sided at the ends), then a centred moving average of 9 points,
 * narrowed symmetrically near the ends (1, 3, 5, 7 points). */
static void smoothed_derivative(const double *v, size_t L, double dt, double *d, double *s)
{
    d[0] = (v[1] - v[0]) / dt;
    d[L - 1] = (v[L - 1] - v[L - 2]) / dt;
    for (size_t k = 1; k + 1 < L; k++)
        d[k] = (v[k + 1] - v[k - 1]) / (2.0 * dt);
    for (size_t k = 0; k < L; k++) {
        size_t h = 4;
        if (k < h)
            h = k;
        if (L - 1 - k < h)
            h = L - 1 - k;
        double sum = 0.0;
        for (size_t q = k - h; q <= k + h; q++)
            sum += d[q];
        s[k] = sum / (double)(2 * h + 1);
    }
}

cu_status cu_iso18571_rate(const double *ref, const double *cmp, size_t n, double dt_s,
                           const cu_iso18571_params *params, cu_iso18571_result *res,
                           cu_error *err)
{
    cu_iso18571_params defaults;
    if (!params) {
        cu_iso18571_params_default(&defaults);
        params = &defaults;
    }
    cu_status st = check_params(params, err);
    if (st != CU_OK)
        return st;
    if (n < 2)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                            "ISO/TS 18571 rating needs at least 2 samples, got %zu", n);
    if (!(dt_s > 0.0) || !isfinite(dt_s))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "dt", "sample interval %g s is not positive",
                            dt_s);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(ref[i]) || !isfinite(cmp[i]))
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                                "sample %zu of the %s curve is not finite", i + 1,
                                isfinite(ref[i]) ? "computed" : "reference");
    memset(res, 0, sizeof *res);

    res->corridor = corridor_score(ref, cmp, n, params);

    /* Phase: shifts 0..floor(eps_p N), the computed curve moved earlier (it lags) before
     * later at each step; only a strictly better correlation replaces the best, so the
     * smallest shift wins a tie. */
    double limit = params->eps_p * (double)n;
    size_t mmax = (size_t)floor(limit * (1.0 + 1e-12));
    double best = correlation(ref, cmp, n);
    long shift = 0;
    for (size_t m = 1; m <= mmax; m++) {
        double lag = correlation(ref, cmp + m, n - m);
        if (lag > best) {
            best = lag;
            shift = (long)m;
        }
        double lead = correlation(ref + m, cmp, n - m);
        if (lead > best) {
            best = lead;
            shift = -(long)m;
        }
    }
    size_t m = (size_t)labs(shift);
    res->shift_samples = shift;
    res->shift_s = (double)shift * dt_s;
    res->rho = best;
    res->phase = m == 0 ? 1.0 : (double)m >= limit ? 0.0 : pow((limit - (double)m) / limit, params->kp);

    size_t L = n - m;
    const double *ts = shift >= 0 ? ref : ref + m;
    const double *cs = shift >= 0 ? cmp + m : cmp;
    res->n_overlap = L;

    /* Magnitude */
    size_t r = (size_t)ceil(params->dtw_band * (double)L);
    if (r < 1)
        r = 1;
    if (r > L)
        r = L;
    double num = 0.0, den = 0.0;
    st = dtw_magnitude_error(cs, ts, L, r, &num, &den, err);
    if (st != CU_OK)
        return st;
    if (den == 0.0) {
        res->e_mag = num == 0.0 ? 0.0 : INFINITY;
        res->magnitude = num == 0.0 ? 1.0 : 0.0;
    } else {
        res->e_mag = num / den;
        res->magnitude = error_score(res->e_mag, params->eps_m, params->km);
    }

    /* Slope */
    double *work = malloc(4 * L * sizeof *work);
    if (!work)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL,
                            "out of memory for slopes of %zu samples", L);
    double *dt_ = work, *st_ = work + L, *dc = work + 2 * L, *sc = work + 3 * L;
    smoothed_derivative(ts, L, dt_s, dt_, st_);
    smoothed_derivative(cs, L, dt_s, dc, sc);
    double snum = 0.0, sden = 0.0;
    for (size_t k = 0; k < L; k++) {
        snum += fabs(sc[k] - st_[k]);
        sden += fabs(st_[k]);
    }
    free(work);
    if (sden == 0.0) {
        res->e_slope = snum == 0.0 ? 0.0 : INFINITY;
        res->slope = snum == 0.0 ? 1.0 : 0.0;
    } else {
        res->e_slope = snum / sden;
        res->slope = error_score(res->e_slope, params->eps_s, params->ks);
    }

    res->overall = params->w_z * res->corridor + params->w_p * res->phase +
                   params->w_m * res->magnitude + params->w_s * res->slope;
    res->grade = cu_iso18571_grade_of(res->overall);
    return CU_OK;
}

cu_status cu_iso18571_resample(const double *t_src, const double *y_src, size_t n_src,
                               const double *t_dst, size_t n_dst, double *y_dst, cu_error *err)
{
    if (n_src < 2)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "time",
                            "resampling needs at least 2 source samples, got %zu", n_src);
    for (size_t i = 1; i < n_src; i++)
        if (!(t_src[i] > t_src[i - 1]))
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "time",
                                "source time does not rise from sample %zu (%g s) to %zu (%g s)",
                                i, t_src[i - 1], i + 1, t_src[i]);
    double lo = t_src[0], hi = t_src[n_src - 1];
    double tol = 1e-9 * (hi - lo) / (double)(n_src - 1);
    for (size_t k = 0; k < n_dst; k++) {
        double t = t_dst[k];
        if (!(t >= lo - tol && t <= hi + tol))
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "time",
                                "time %g s (target sample %zu) lies outside the curve's span "
                                "[%g, %g] s; no extrapolation",
                                t, k + 1, lo, hi);
        /* the last source index with t_src[i] <= t, limited to n_src - 2 */
        size_t a = 0, b = n_src - 1;
        while (b - a > 1) {
            size_t mid = a + (b - a) / 2;
            if (t_src[mid] <= t)
                a = mid;
            else
                b = mid;
        }
        double u = (t - t_src[a]) / (t_src[b] - t_src[a]);
        if (u < 0.0)
            u = 0.0;
        if (u > 1.0)
            u = 1.0;
        y_dst[k] = y_src[a] + u * (y_src[b] - y_src[a]);
    }
    return CU_OK;
}

cu_status cu_iso18571_rate_curves(const double *t_ref, const double *y_ref, size_t n_ref,
                                  const double *t_cmp, const double *y_cmp, size_t n_cmp,
                                  const cu_iso18571_params *params, cu_iso18571_result *res,
                                  cu_error *err)
{
    double dt;
    cu_status st = cu_cfc_check_uniform(t_ref, n_ref, 1e-6, &dt, err);
    if (st != CU_OK)
        return st;
    double *y = malloc(n_ref * sizeof *y);
    if (!y)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL,
                            "out of memory for %zu resampled samples", n_ref);
    st = cu_iso18571_resample(t_cmp, y_cmp, n_cmp, t_ref, n_ref, y, err);
    if (st == CU_OK)
        st = cu_iso18571_rate(y_ref, y, n_ref, dt, params, res, err);
    free(y);
    return st;
}
