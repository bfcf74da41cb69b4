/* cfc.c -- SAE J211-1 Appendix C channel frequency class filters (see cfc.h, docs/cfc.md). */
#include "cfc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* M_PI is not in C11. */
static const double CFC_PI = 3.14159265358979323846;

cu_cfc_padding cu_cfc_padding_default(void)
{
    cu_cfc_padding p = {CU_CFC_PAD_MIRROR, CU_CFC_DEFAULT_PAD_S};
    return p;
}

static const char *const pad_names[] = {"none", "mirror", "odd", "constant"};

const char *cu_cfc_pad_name(cu_cfc_pad_kind kind)
{
    if ((int)kind < 0 || (size_t)kind >= sizeof pad_names / sizeof pad_names[0])
        return "?";
    return pad_names[kind];
}

cu_status cu_cfc_pad_from_name(const char *name, cu_cfc_pad_kind *kind, cu_error *err)
{
    for (size_t i = 0; name && i < sizeof pad_names / sizeof pad_names[0]; i++) {
        if (strcmp(name, pad_names[i]) == 0) {
            *kind = (cu_cfc_pad_kind)i;
            return CU_OK;
        }
    }
    return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "padding",
                        "unknown CFC padding '%s' (expected none, mirror, odd or constant)",
                        name ? name : "");
}

double cu_cfc_min_rate_Hz(double cfc)
{
    return CU_CFC_MIN_RATE_PER_CFC * cfc;
}

cu_status cu_cfc_coefficients(double dt_s, double cfc, cu_cfc_coefs *c, cu_error *err)
{
    if (!(dt_s > 0.0) || !isfinite(dt_s))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "dt", "sample interval %g s is not positive",
                            dt_s);
    if (!(cfc > 0.0) || !isfinite(cfc))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "cfc",
                            "channel frequency class %g is not positive", cfc);
    /* The relative slack keeps 10 kHz data (dt = 1e-4 s, not exact in binary) legal for
     * CFC 1000, where the rule holds with equality. */
    double rate_Hz = 1.0 / dt_s;
    if (rate_Hz < cu_cfc_min_rate_Hz(cfc) * (1.0 - 1e-9))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "cfc",
                            "sample rate %g Hz is too low for CFC %g: it needs at least %g Hz "
                            "(10 x CFC)",
                            rate_Hz, cfc, cu_cfc_min_rate_Hz(cfc));
    double wd = 2.0 * CFC_PI * cfc * CU_CFC_J211_FACTOR;
    double wa = tan(wd * dt_s / 2.0);
    double s2 = sqrt(2.0);
    double den = 1.0 + s2 * wa + wa * wa;
    c->a0 = wa * wa / den;
    c->a1 = 2.0 * c->a0;
    c->a2 = c->a0;
    c->b1 = -2.0 * (wa * wa - 1.0) / den;
    c->b2 = (-1.0 + s2 * wa - wa * wa) / den;
    return CU_OK;
}

double cu_cfc_gain(const cu_cfc_coefs *c, double f_Hz, double dt_s)
{
    double w = 2.0 * CFC_PI * f_Hz * dt_s;
    /* numerator a0 + a1 z^-1 + a2 z^-2, denominator 1 - b1 z^-1 - b2 z^-2, z^-k = e^{-ikw} */
    double nr = c->a0 + c->a1 * cos(w) + c->a2 * cos(2.0 * w);
    double ni = -c->a1 * sin(w) - c->a2 * sin(2.0 * w);
    double dr = 1.0 - c->b1 * cos(w) - c->b2 * cos(2.0 * w);
    double di = c->b1 * sin(w) + c->b2 * sin(2.0 * w);
    /* |H|^2 of one pass is the gain of the forward-backward pair. */
    return (nr * nr + ni * ni) / (dr * dr + di * di);
}

/* One pass of the recursion over x[0..m) in place, stepping by dir (+1 or -1) from x[start].
 * The state starts as the steady state of the first sample: a constant input c gives the
 * constant output c, because a0 + a1 + a2 = 1 - b1 - b2. */
static void run_pass(const cu_cfc_coefs *c, double *x, size_t m, int forward)
{
    if (m == 0)
        return;
    size_t first = forward ? 0 : m - 1;
    double x1 = x[first], x2 = x[first]; /* X[k-1], X[k-2] */
    double y1 = x[first], y2 = x[first]; /* Y[k-1], Y[k-2] */
    for (size_t i = 0; i < m; i++) {
        size_t k = forward ? i : m - 1 - i;
        double xk = x[k];
        double yk = c->a0 * xk + c->a1 * x1 + c->a2 * x2 + c->b1 * y1 + c->b2 * y2;
        x2 = x1;
        x1 = xk;
        y2 = y1;
        y1 = yk;
        x[k] = yk;
    }
}

cu_status cu_cfc_filter(const double *in, size_t n, double dt_s, double cfc, cu_cfc_padding pad,
                        double *out, cu_error *err)
{
    cu_cfc_coefs c;
    cu_status st = cu_cfc_coefficients(dt_s, cfc, &c, err);
    if (st != CU_OK)
        return st;
    if (pad.kind != CU_CFC_PAD_NONE && pad.kind != CU_CFC_PAD_MIRROR && pad.kind != CU_CFC_PAD_ODD &&
        pad.kind != CU_CFC_PAD_CONSTANT)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "padding", "unknown CFC padding kind %d",
                            (int)pad.kind);
    if (pad.kind != CU_CFC_PAD_NONE && (!(pad.length_s >= 0.0) || !isfinite(pad.length_s)))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "padding",
                            "padding length %g s is not a finite length >= 0", pad.length_s);
    if (n == 0)
        return CU_OK;

    size_t p = 0;
    if (pad.kind != CU_CFC_PAD_NONE) {
        double samples = floor(pad.length_s / dt_s + 0.5);
        if (pad.kind == CU_CFC_PAD_CONSTANT) {
            /* Checked before converting, so that no length overflows size_t. */
            if (samples > 1e8)
                return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "padding",
                                    "padding of %g s is %g samples, more than 1e8", pad.length_s,
                                    samples);
            p = (size_t)samples;
        } else {
            p = samples > (double)(n - 1) ? n - 1 : (size_t)samples;
        }
    }
    size_t m = n + 2 * p;
    double *buf = malloc(m * sizeof *buf);
    if (!buf)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL,
                            "out of memory for %zu samples of CFC filtering", m);
    memcpy(buf + p, in, n * sizeof *buf);
    double x0 = in[0], xe = in[n - 1];
    for (size_t k = 1; k <= p; k++) {
        double lo, hi; /* the values k samples before the start and after the end */
        switch (pad.kind) {
        case CU_CFC_PAD_MIRROR:
            lo = in[k];
            hi = in[n - 1 - k];
            break;
        case CU_CFC_PAD_ODD:
            lo = 2.0 * x0 - in[k];
            hi = 2.0 * xe - in[n - 1 - k];
            break;
        default: /* constant */
            lo = x0;
            hi = xe;
            break;
        }
        buf[p - k] = lo;
        buf[p + n - 1 + k] = hi;
    }
    run_pass(&c, buf, m, 1);
    run_pass(&c, buf, m, 0);
    memcpy(out, buf + p, n * sizeof *out);
    free(buf);
    return CU_OK;
}

cu_status cu_cfc_check_uniform(const double *t_s, size_t n, double rel_tol, double *dt_s,
                               cu_error *err)
{
    if (n < 2)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "time",
                            "a time series needs at least 2 samples, got %zu", n);
    if (!(rel_tol >= 0.0))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "time", "tolerance %g is negative", rel_tol);
    double mean = (t_s[n - 1] - t_s[0]) / (double)(n - 1);
    if (!(mean > 0.0) || !isfinite(mean))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "time",
                            "time does not rise from sample 1 (%g s) to sample %zu (%g s)", t_s[0],
                            n, t_s[n - 1]);
    for (size_t i = 1; i < n; i++) {
        double step = t_s[i] - t_s[i - 1];
        if (!(fabs(step - mean) <= rel_tol * mean))
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "time",
                                "time step from sample %zu to %zu is %g s, not the uniform %g s "
                                "(tolerance %g relative)",
                                i, i + 1, step, mean, rel_tol);
    }
    if (dt_s)
        *dt_s = mean;
    return CU_OK;
}
