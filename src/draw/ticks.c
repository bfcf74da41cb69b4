/* ticks.c -- nice axis ticks (Heckbert's loose labelling) and decade ticks for log axes. */
#include "ticks.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A step m * 10^e with m in {1, 2, 5}: keeping the parts apart lets tick values be formed
 * from exact integers. */
typedef struct {
    int m, e;
} nice_step;

static nice_step nice_parts(double x, int round)
{
    int e = (int)floor(log10(x));
    double f = x / pow(10.0, e);
    /* log10 may land a hair off for exact powers of ten; keep f in [1, 10) */
    if (f >= 10.0 - 1e-12) {
        f /= 10.0;
        e++;
    } else if (f < 1.0) {
        f *= 10.0;
        e--;
    }
    int m;
    if (round)
        m = f < 1.5 ? 1 : f < 3.0 ? 2 : f < 7.0 ? 5 : 10;
    else
        m = f <= 1.0 + 1e-9 ? 1 : f <= 2.0 + 1e-9 ? 2 : f <= 5.0 + 1e-9 ? 5 : 10; /* data widths carry rounding */
    if (m == 10) {
        m = 1;
        e++;
    }
    return (nice_step){m, e};
}

/* k * 10^e, correctly rounded when 10^|e| is exact (|e| <= 22). */
static double scaled(double k, int e)
{
    double v = e >= 0 ? k * pow(10.0, e) : k / pow(10.0, -e);
    return v == 0.0 ? 0.0 : v; /* no -0 labels */
}

static double step_value(nice_step s) { return scaled(s.m, s.e); }

double cu_nice_number(double x, int round)
{
    if (!(x > 0.0) || !isfinite(x))
        return x;
    return step_value(nice_parts(x, round));
}

/* floor and ceil of q that treat a q within rounding of an integer as that integer, so that
 * 0.3 / 0.1 = 2.9999999999999996 or 1000 / 2e-5 = 49999999.99999999 do not add a tick */
static double floor_tol(double q)
{
    double r = round(q);
    return fabs(q - r) <= 1e-9 * fmax(1.0, fabs(r)) ? r : floor(q);
}

static double ceil_tol(double q)
{
    double r = round(q);
    return fabs(q - r) <= 1e-9 * fmax(1.0, fabs(r)) ? r : ceil(q);
}

static int clamp_target(int target) { return target < 2 ? 2 : target > 20 ? 20 : target; }

/* Equal ends, or a width the doubles cannot resolve into ticks: widen around the value. */
static void widen_degenerate(double *lo, double *hi)
{
    double mag = fmax(fabs(*lo), fabs(*hi));
    if (*hi - *lo > 1e-12 * mag)
        return;
    double mid = 0.5 * (*lo + *hi);
    double w = mag == 0.0 ? 1.0 : 0.1 * fabs(mid);
    if (w == 0.0)
        w = 1.0;
    *lo = mid - w;
    *hi = mid + w;
}

static cu_status check_ends(double a, double b, cu_error *err)
{
    if (!isfinite(a) || !isfinite(b))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "axis range [%g, %g] is not finite", a, b);
    if (!isfinite(b - a))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "axis range [%g, %g] is too wide", a, b);
    return CU_OK;
}

/* Heckbert: round the range, then the step for `target` ticks. */
static nice_step heckbert_step(double lo, double hi, int target)
{
    double range = cu_nice_number(hi - lo, 0);
    return nice_parts(range / (target - 1), 1);
}

/* Heckbert's rounding of the range up to 1-2-5 can waste much of an axis ([0, 120] becomes
 * [0, 150] for 7 ticks), so the steps for nearby tick counts are tried too and the best
 * kept: for a loose axis the least unused axis plus a penalty for missing the target count,
 * for a fixed range the count nearest the target. */
static nice_step choose_step(double lo, double hi, int target, int loose)
{
    target = clamp_target(target);
    static const int offsets[] = {0, -1, 1, -2, 2};
    nice_step best = heckbert_step(lo, hi, target);
    double best_score = INFINITY;
    /* the range is not always rounded up first: its own width over t - 1 is a candidate too
     * (Heckbert's rounding makes [4, 26] a range of 50, which leaves only the ticks 10 and 20
     * inside, and [-0.1, 2.25] one of 5, which gives the loose axis [-1, 3]) */
    for (size_t k = 0; k < 2 * (sizeof offsets / sizeof offsets[0]); k++) {
        int raw = k >= sizeof offsets / sizeof offsets[0];
        int t = target + offsets[raw ? k - sizeof offsets / sizeof offsets[0] : k];
        if (t < 2)
            continue;
        nice_step s = raw ? nice_parts((hi - lo) / (t - 1), 1) : heckbert_step(lo, hi, t);
        double d = step_value(s), score;
        if (loose) {
            double kmin = floor_tol(lo / d), kmax = ceil_tol(hi / d);
            double n = kmax - kmin + 1, waste = 1.0 - (hi - lo) / ((kmax - kmin) * d);
            score = waste + 0.5 * fabs(n - target) / target;
        } else {
            double n = floor_tol(hi / d) - ceil_tol(lo / d) + 1;
            if (n < 2)
                continue;
            score = fabs(n - target) / target;
        }
        if (score < best_score - 1e-12) {
            best_score = score;
            best = s;
        }
    }
    return best;
}

/* One notch down the 1-2-5 sequence. */
static nice_step smaller_step(nice_step s)
{
    if (s.m == 5)
        return (nice_step){2, s.e};
    if (s.m == 2)
        return (nice_step){1, s.e};
    return (nice_step){5, s.e - 1};
}

static cu_status fill_linear(cu_ticks *t, nice_step s, double kmin, double kmax, cu_error *err)
{
    double count = kmax - kmin + 1.0;
    if (count > CU_TICKS_MAX || count < 1.0)
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "%g ticks do not fit", count);
    t->n = (int)count;
    for (int i = 0; i < t->n; i++) {
        t->v[i] = scaled((kmin + i) * s.m, s.e);
        t->major[i] = 1;
        t->label[i] = 1;
    }
    t->step = step_value(s);
    t->decimals = s.e < 0 ? -s.e : 0;
    t->log = 0;
    return CU_OK;
}

/* Checks a linear axis's ends, puts them in ascending order and widens a zero-width range. */
static cu_status linear_range(double *lo, double *hi, cu_error *err)
{
    cu_status st = check_ends(*lo, *hi, err);
    if (st)
        return st;
    if (*lo > *hi) {
        double x = *lo;
        *lo = *hi;
        *hi = x;
    }
    widen_degenerate(lo, hi);
    return CU_OK;
}

cu_status cu_ticks_linear(double dmin, double dmax, int target, cu_ticks *t, cu_error *err)
{
    memset(t, 0, sizeof *t);
    cu_status st = linear_range(&dmin, &dmax, err);
    if (st)
        return st;
    nice_step s = choose_step(dmin, dmax, target, 1);
    double d = step_value(s);
    double kmin = floor_tol(dmin / d), kmax = ceil_tol(dmax / d);
    st = fill_linear(t, s, kmin, kmax, err);
    if (st)
        return st;
    t->lo = t->v[0];
    t->hi = t->v[t->n - 1];
    return CU_OK;
}

cu_status cu_ticks_inside(double lo, double hi, int target, cu_ticks *t, cu_error *err)
{
    memset(t, 0, sizeof *t);
    cu_status st = linear_range(&lo, &hi, err);
    if (st)
        return st;
    nice_step s = choose_step(lo, hi, target, 0);
    double kmin, kmax;
    for (;;) {
        double d = step_value(s);
        kmin = ceil_tol(lo / d);
        kmax = floor_tol(hi / d);
        if (kmax - kmin >= 1.0)
            break;
        s = smaller_step(s); /* a short range must still show two labelled values */
    }
    st = fill_linear(t, s, kmin, kmax, err);
    if (st)
        return st;
    t->lo = lo;
    t->hi = hi;
    return CU_OK;
}

cu_status cu_ticks_log(double dmin, double dmax, int target, cu_ticks *t, cu_error *err)
{
    memset(t, 0, sizeof *t);
    if (!isfinite(dmin) || !isfinite(dmax) || !(dmin > 0.0) || !(dmax > 0.0))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                            "log axis range [%g, %g] must be positive and finite", dmin, dmax);
    /* keeps every widened decade (a multiple of up to 100) a normal double */
    if (dmin < 1e-200 || dmax > 1e200 || dmin > 1e200 || dmax < 1e-200)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                            "log axis range [%g, %g] is outside 1e-200 .. 1e200", dmin, dmax);
    if (dmin > dmax) {
        double x = dmin;
        dmin = dmax;
        dmax = x;
    }
    target = clamp_target(target);
    int e0 = (int)floor(log10(dmin) + 1e-10);
    int e1 = (int)ceil(log10(dmax) - 1e-10);
    if (e1 <= e0)
        e1 = e0 + 1;
    /* decades between majors; the last one is taken even if it gives more than target */
    static const int spacing[] = {1, 2, 3, 5, 10, 20, 50, 100};
    int k = 1;
    for (size_t i = 0; i < sizeof spacing / sizeof spacing[0]; i++) {
        k = spacing[i];
        int a = (int)floor((double)e0 / k) * k, b = (int)ceil((double)e1 / k) * k;
        if ((b - a) / k + 1 <= target || k == 100) {
            e0 = a;
            e1 = b;
            break;
        }
    }
    int n = 0;
    for (int e = e0; e <= e1; e += k) {
        t->v[n] = scaled(1.0, e);
        t->major[n] = 1;
        t->label[n] = 1;
        n++;
        for (int m = 1; m < k && e < e1; m++) { /* unlabelled decades between sparse majors */
            t->v[n] = scaled(1.0, e + m);
            t->major[n] = 0;
            t->label[n] = 0;
            n++;
        }
        if (k == 1 && e < e1) {
            for (int j = 0; j < 2; j++) {
                t->v[n] = scaled(j == 0 ? 2.0 : 5.0, e);
                t->major[n] = 0;
                t->label[n] = e1 - e0 <= 2;
                n++;
            }
        }
    }
    t->n = n;
    t->lo = t->v[0];
    t->hi = t->v[n - 1];
    t->step = k;
    t->decimals = 0;
    t->log = 1;
    return CU_OK;
}

/* Replace every ASCII hyphen-minus with U+2212 (typographic minus). */
static void typographic_minus(char *buf, size_t size)
{
    char tmp[128];
    size_t o = 0;
    for (const char *p = buf; *p && o + 4 < sizeof tmp; p++) {
        if (*p == '-') {
            memcpy(tmp + o, "\xe2\x88\x92", 3);
            o += 3;
        } else {
            tmp[o++] = *p;
        }
    }
    tmp[o] = '\0';
    snprintf(buf, size, "%s", tmp);
}

static void format_linear(const cu_ticks *t, double v, char *buf, size_t size)
{
    double mag = fmax(fabs(t->lo), fabs(t->hi));
    if (v == 0.0) {
        snprintf(buf, size, "0");
    } else if (mag >= 1e7 || t->decimals > 6) {
        int step_e = (int)floor(log10(t->step) + 1e-9);
        int sig = (int)floor(log10(mag) + 1e-9) - step_e + 1;
        sig = sig < 1 ? 1 : sig > 15 ? 15 : sig;
        snprintf(buf, size, "%.*g", sig, v);
    } else {
        snprintf(buf, size, "%.*f", t->decimals, v);
    }
    typographic_minus(buf, size);
}

/* mantissa (1, 2, 5 ...) and decade of a log tick */
static void log_parts(double v, int *mant, int *e)
{
    *e = (int)floor(log10(v) + 1e-10);
    *mant = (int)lround(v / scaled(1.0, *e));
}

/* An exponent in Unicode superscript digits (and superscript minus): no markup needed, and
 * the text extracted from the PDF still reads 10⁻⁵. */
static void superscript(int e, char *buf, size_t size)
{
    static const char *digit[10] = {"\xe2\x81\xb0", "\xc2\xb9",     "\xc2\xb2",     "\xc2\xb3",
                                    "\xe2\x81\xb4", "\xe2\x81\xb5", "\xe2\x81\xb6", "\xe2\x81\xb7",
                                    "\xe2\x81\xb8", "\xe2\x81\xb9"};
    char tmp[16];
    snprintf(tmp, sizeof tmp, "%d", e < 0 ? -e : e);
    size_t o = 0;
    buf[0] = '\0';
    if (e < 0 && o + 4 < size) {
        memcpy(buf, "\xe2\x81\xbb", 4);
        o = 3;
    }
    for (const char *p = tmp; *p && o + 4 < size; p++) {
        const char *d = digit[*p - '0'];
        size_t k = strlen(d);
        memcpy(buf + o, d, k + 1);
        o += k;
    }
}

static void format_log(double v, int pretty, char *buf, size_t size)
{
    int mant, e;
    log_parts(v, &mant, &e);
    if (e >= -3 && e <= 4) {
        snprintf(buf, size, "%.*f", e < 0 ? -e : 0, v);
    } else if (pretty) {
        char sup[48];
        superscript(e, sup, sizeof sup);
        if (mant == 1)
            snprintf(buf, size, "10%s", sup);
        else
            snprintf(buf, size, "%d\xc3\x97" "10%s", mant, sup);
        return;
    } else {
        snprintf(buf, size, "%de%+03d", mant, e);
    }
    typographic_minus(buf, size);
}

void cu_ticks_label(const cu_ticks *t, int i, char *buf, size_t size)
{
    if (i < 0 || i >= t->n) {
        snprintf(buf, size, "?");
        return;
    }
    if (t->log)
        format_log(t->v[i], 0, buf, size);
    else
        format_linear(t, t->v[i], buf, size);
}

void cu_ticks_label_pretty(const cu_ticks *t, int i, char *buf, size_t size)
{
    if (i < 0 || i >= t->n) {
        snprintf(buf, size, "?");
        return;
    }
    if (t->log)
        format_log(t->v[i], 1, buf, size);
    else
        format_linear(t, t->v[i], buf, size);
}

void cu_ticks_format(const cu_ticks *t, double v, char *buf, size_t size)
{
    if (t->log) {
        snprintf(buf, size, "%.3g", v);
        typographic_minus(buf, size);
    } else {
        format_linear(t, v, buf, size);
    }
}
