/* calibrate.c -- joint least-squares calibration on drop tests, confidence intervals, ISO/TS
 * 18571 ratings (calibrate.h, docs/validation.md). */
#include "calibrate.h"
#include "progress.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>
#include <math.h>
#include <nlopt.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "version.h"

#define TRY(expr)                                                                                   \
    do {                                                                                            \
        cu_status try_st_ = (expr);                                                                 \
        if (try_st_ != CU_OK)                                                                       \
            return try_st_;                                                                         \
    } while (0)

/* ISO/TS 18571 is defined on 10 kHz data; records at another rate are resampled for the rating. */
#define RATING_RATE_HZ 10000.0
/* Relative step of the central differences for the Jacobian (of each parameter's scale). */
#define JAC_REL_STEP 1e-3
/* Scaled J^T J with a larger condition number has no usable inverse: not identifiable. */
#define COND_MAX 1e10
/* Sokal's automatic window for the autocorrelation time: the smallest M >= SOKAL_C tau(M). */
#define SOKAL_C 5.0

static const char *const param_names[CU_CAL_NPARAM] = {"exhaust_scale", "vent_cd", "leakage_area", "bulkhead_cd",
                                                      "funnel_slope"};
static const char *const param_short[CU_CAL_NPARAM] = {"exhaust", "cd", "leakage", "bulkhead", "funnel"};

const char *cu_cal_param_name(cu_cal_param p) { return p >= 0 && p < CU_CAL_NPARAM ? param_names[p] : "?"; }
const char *cu_cal_param_unit(cu_cal_param p) { return p == CU_CAL_LEAKAGE ? "m^2" : ""; }

cu_status cu_cal_parse_list(const char *list, cu_cal_param *out, int *n, cu_error *err)
{
    *n = 0;
    const char *p = list;
    int seen[CU_CAL_NPARAM] = {0};
    while (*p) {
        size_t len = strcspn(p, ",");
        char name[64];
        if (len == 0 || len >= sizeof name)
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "--fit: expected a comma-separated list of "
                                "exhaust_scale, vent_cd, leakage_area, bulkhead_cd, funnel_slope, got '%s'", list);
        memcpy(name, p, len);
        name[len] = '\0';
        int k = -1;
        for (int j = 0; j < CU_CAL_NPARAM; j++)
            if (!strcmp(name, param_names[j]) || !strcmp(name, param_short[j]))
                k = j;
        if (k < 0)
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "--fit: unknown parameter '%s' (known: "
                                "exhaust_scale, vent_cd, leakage_area, bulkhead_cd, funnel_slope)", name);
        if (seen[k])
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "--fit: '%s' is listed twice", param_names[k]);
        seen[k] = 1;
        out[(*n)++] = (cu_cal_param)k;
        p += len;
        if (*p == ',')
            p++;
    }
    if (!*n)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "--fit: the list is empty");
    if (seen[CU_CAL_EXHAUST] && seen[CU_CAL_VENT_CD] && seen[CU_CAL_LEAKAGE])
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                            "--fit: exhaust_scale, vent_cd and leakage_area together cannot be separated: the "
                            "model sees only exhaust_scale x vent_cd and exhaust_scale x leakage_area; drop one");
    return CU_OK;
}

double cu_cal_nominal_value(const cu_cushion *c, cu_cal_param p)
{
    switch (p) {
    case CU_CAL_EXHAUST:
        return 1.0;
    case CU_CAL_VENT_CD:
        return c->vent_cd;
    case CU_CAL_LEAKAGE:
        return c->has_leakage ? c->leakage_area_m2 : 0.0;
    case CU_CAL_BULKHEAD_CD:
        return c->bulkhead_cd;
    case CU_CAL_FUNNEL:
        return c->funnel_slope;
    default:
        return NAN;
    }
}

void cu_cal_apply(const cu_cushion *nominal, const cu_cal_param *param, const double *theta, int n, cu_cushion *out)
{
    *out = *nominal;
    double k = 1.0;
    for (int j = 0; j < n; j++) {
        switch (param[j]) {
        case CU_CAL_EXHAUST:
            k = theta[j];
            break;
        case CU_CAL_VENT_CD:
            out->vent_cd = theta[j];
            break;
        case CU_CAL_LEAKAGE:
            out->leakage_area_m2 = theta[j];
            out->has_leakage = 1;
            break;
        case CU_CAL_BULKHEAD_CD:
            out->bulkhead_cd = theta[j];
            break;
        case CU_CAL_FUNNEL:
            out->funnel_slope = theta[j];
            break;
        default:
            break;
        }
    }
    out->vent_cd *= k;
    out->leakage_area_m2 *= k;
}

/* Scale (typical size) and bounds of a parameter for this cushion. */
static void param_box(const cu_cushion *c, cu_cal_param p, double *scale, double *lo, double *hi)
{
    switch (p) {
    case CU_CAL_EXHAUST:
        *scale = 1.0, *lo = 0.1, *hi = 10.0;
        break;
    case CU_CAL_VENT_CD:
        *scale = c->vent_cd, *lo = 0.05, *hi = 1.0;
        break;
    case CU_CAL_LEAKAGE: {
        double s = c->has_leakage && c->leakage_area_m2 > 0 ? c->leakage_area_m2
                   : c->vent_area_max_m2 > 0                  ? 0.05 * c->vent_area_max_m2
                                                              : 1e-4 * c->width_m * c->length_m;
        *scale = s, *lo = 0.0, *hi = 100.0 * s;
        break;
    }
    case CU_CAL_BULKHEAD_CD:
        *scale = c->bulkhead_cd, *lo = 0.05, *hi = 1.0;
        break;
    case CU_CAL_FUNNEL:
        *scale = c->funnel_slope, *lo = 0.1, *hi = 10.0;
        break;
    default:
        *scale = 1.0, *lo = 0.0, *hi = 1.0;
    }
}

/* ---- running the tests in parallel --------------------------------------------------------- */

typedef struct {
    const cu_validation *vc;
    const cu_dt_record *rec;
    const cu_cushion *cushion;
    cu_dt_sim *sim;
    cu_status *st;
    cu_error *err;
    int stride, first;
} sim_job;

static void *sim_worker(void *arg)
{
    sim_job *j = arg;
    for (size_t i = (size_t)j->first; i < j->vc->n_tests; i += (size_t)j->stride) {
        cu_error_clear(&j->err[i]);
        j->st[i] = cu_droptest_simulate(j->vc, i, j->cushion, &j->rec[i], &j->sim[i], &j->err[i]);
    }
    return NULL;
}

static int thread_count(int want, size_t n_tests)
{
    long n = want > 0 ? want : sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1)
        n = 1;
    if (n > 64)
        n = 64;
    if ((size_t)n > n_tests)
        n = (long)n_tests;
    return (int)n;
}

/* Simulate every test; st[i] and err[i] per test. */
static void simulate_all(const cu_validation *vc, const cu_dt_record *rec, const cu_cushion *cushion, int threads,
                         cu_dt_sim *sim, cu_status *st, cu_error *err)
{
    int nt = thread_count(threads, vc->n_tests);
    sim_job jobs[64];
    pthread_t tid[64];
    int started[64] = {0};
    for (int k = 0; k < nt; k++) {
        jobs[k] = (sim_job){vc, rec, cushion, sim, st, err, nt, k};
        if (k > 0)
            started[k] = pthread_create(&tid[k], NULL, sim_worker, &jobs[k]) == 0;
    }
    sim_worker(&jobs[0]);
    for (int k = 1; k < nt; k++) {
        if (started[k])
            pthread_join(tid[k], NULL);
        else
            sim_worker(&jobs[k]); /* no thread: do its share here */
    }
}

/* ---- residuals -------------------------------------------------------------------------------- */

static double test_weight(const cu_validation *vc, const cu_dt_record *rec)
{
    return vc->weighting == CU_DT_WEIGHT_PEAK ? rec->peak : 1.0;
}

/* Weighted residuals of all tests into r (length sum of windows). */
static void residuals(const cu_validation *vc, const cu_dt_record *rec, const cu_dt_sim *sim, double *r)
{
    size_t m = 0;
    const int f = vc->fit_channel;
    for (size_t i = 0; i < vc->n_tests; i++) {
        double w = test_weight(vc, &rec[i]);
        for (size_t k = rec[i].w0; k < rec[i].w1; k++)
            r[m++] = (sim[i].y[f][k] - rec[i].y[f][k]) / w;
    }
}

typedef struct {
    const cu_validation *vc;
    const cu_dt_record *rec;
    const cu_cal_result *r;
    int threads;
    long n_resid;
    double *resid;
    cu_dt_sim *sim;
    cu_status *st;
    cu_error *err;
    int evaluations, failed;
    double penalty;       /* cost returned for a failed evaluation */
    cu_error first_error; /* of the first failed evaluation */
    cu_progress *progress;
} objective_ctx;

/* Simulate all tests at theta; 0 when every test ran, else -1 (ctx->first_error). */
static int eval_theta(objective_ctx *c, const double *theta, double *r)
{
    cu_cushion cu;
    cu_cal_apply(&c->vc->cushion, c->r->param, theta, c->r->n, &cu);
    simulate_all(c->vc, c->rec, &cu, c->threads, c->sim, c->st, c->err);
    int bad = 0;
    for (size_t i = 0; i < c->vc->n_tests; i++)
        if (c->st[i] != CU_OK) {
            if (!bad && c->first_error.status == CU_OK)
                c->first_error = c->err[i];
            bad = 1;
        }
    if (!bad)
        residuals(c->vc, c->rec, c->sim, r);
    for (size_t i = 0; i < c->vc->n_tests; i++)
        cu_dt_sim_free(&c->sim[i]);
    return bad ? -1 : 0;
}

static double cost_of(const double *r, long n)
{
    double s = 0.0;
    for (long k = 0; k < n; k++)
        s += r[k] * r[k];
    return 0.5 * s;
}

static double objective(unsigned n, const double *u, double *grad, void *data)
{
    (void)grad;
    objective_ctx *c = data;
    double theta[CU_CAL_NPARAM];
    for (unsigned j = 0; j < n; j++)
        theta[j] = u[j] * c->r->scale[j];
    c->evaluations++;
    cu_progress_add(c->progress, 1);
    if (eval_theta(c, theta, c->resid)) {
        c->failed++;
        return c->penalty;
    }
    return cost_of(c->resid, c->n_resid);
}

/* ---- statistics at the optimum ------------------------------------------------------------------ */

/* Autocovariance of r[0..n) (products not centred: a misfit that persists over the window is
 * an error the interval has to carry, not a mean to remove) up to Sokal's automatic window:
 * gam[0..*m] with *m the smallest lag M >= SOKAL_C tau(M), at most n / 4.  gam has n / 4 + 1
 * entries.  Returns tau = 1 + 2 sum_{l=1..M} gam[l] / gam[0] (at least 1). */
static double autocovariance(const double *r, size_t n, double *gam, size_t *m)
{
    double c0 = 0.0;
    for (size_t k = 0; k < n; k++)
        c0 += r[k] * r[k];
    gam[0] = c0 / (double)n;
    *m = 0;
    if (!(c0 > 0.0) || n < 8)
        return 1.0;
    size_t mmax = n / 4;
    double tau = 1.0;
    for (size_t l = 1; l <= mmax; l++) {
        double cl = 0.0;
        for (size_t k = 0; k + l < n; k++)
            cl += r[k] * r[k + l];
        gam[l] = cl / (double)n;
        *m = l;
        tau += 2.0 * cl / c0;
        if ((double)l >= SOKAL_C * tau)
            break;
    }
    return tau < 1.0 ? 1.0 : tau;
}

/* Symmetric p x p inverse through the eigen-decomposition; returns the condition number (inf
 * when not positive definite).  a is destroyed. */
static double sym_inverse(int p, double a[][CU_CAL_NPARAM], double inv[][CU_CAL_NPARAM])
{
    gsl_matrix *m = gsl_matrix_alloc((size_t)p, (size_t)p), *ev = gsl_matrix_alloc((size_t)p, (size_t)p);
    gsl_vector *eval = gsl_vector_alloc((size_t)p);
    gsl_eigen_symmv_workspace *w = gsl_eigen_symmv_alloc((size_t)p);
    double cond = INFINITY;
    if (m && ev && eval && w) {
        for (int i = 0; i < p; i++)
            for (int j = 0; j < p; j++)
                gsl_matrix_set(m, (size_t)i, (size_t)j, a[i][j]);
        if (gsl_eigen_symmv(m, eval, ev, w) == 0) {
            double lo = INFINITY, hi = 0.0;
            for (int k = 0; k < p; k++) {
                double e = gsl_vector_get(eval, (size_t)k);
                lo = fmin(lo, e);
                hi = fmax(hi, fabs(e));
            }
            cond = lo > 0 ? hi / lo : INFINITY;
            for (int i = 0; i < p; i++)
                for (int j = 0; j < p; j++) {
                    double s = 0.0;
                    for (int k = 0; k < p; k++) {
                        double e = gsl_vector_get(eval, (size_t)k);
                        if (e > 0)
                            s += gsl_matrix_get(ev, (size_t)i, (size_t)k) * gsl_matrix_get(ev, (size_t)j, (size_t)k) / e;
                    }
                    inv[i][j] = s;
                }
        }
    }
    gsl_eigen_symmv_free(w);
    gsl_vector_free(eval);
    gsl_matrix_free(ev);
    gsl_matrix_free(m);
    return cond;
}

/* Jacobian by central differences (one-sided at a bound), covariance and intervals. */
static cu_status uncertainty(objective_ctx *c, cu_cal_result *r, const double *r0, cu_error *err)
{
    const int p = r->n;
    const long N = c->n_resid;
    double *J = malloc((size_t)N * (size_t)p * sizeof *J);
    double *rp = malloc((size_t)N * sizeof *rp), *rm = malloc((size_t)N * sizeof *rm);
    cu_status st = CU_OK;
    if (!J || !rp || !rm) {
        st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (Jacobian)");
        goto out;
    }
    for (int j = 0; j < p; j++) {
        double th[CU_CAL_NPARAM];
        memcpy(th, r->value, sizeof th);
        double h = JAC_REL_STEP * r->scale[j];
        double up = fmin(r->value[j] + h, r->upper[j]), dn = fmax(r->value[j] - h, r->lower[j]);
        th[j] = up;
        if (eval_theta(c, th, rp)) {
            st = cu_error_set(err, c->first_error.status ? c->first_error.status : CU_ESOLVER, NULL, 0, 0, NULL,
                              "Jacobian at the optimum (%s = %.6g): %s", param_names[r->param[j]], up,
                              c->first_error.message);
            goto out;
        }
        th[j] = dn;
        if (eval_theta(c, th, rm)) {
            st = cu_error_set(err, c->first_error.status ? c->first_error.status : CU_ESOLVER, NULL, 0, 0, NULL,
                              "Jacobian at the optimum (%s = %.6g): %s", param_names[r->param[j]], dn,
                              c->first_error.message);
            goto out;
        }
        for (long k = 0; k < N; k++)
            J[k * p + j] = (rp[k] - rm[k]) / (up - dn);
    }
    /* A = J^T J and B = J^T Cov(dr) J (docs/validation.md, "The confidence interval"): per test,
     * the residuals' autocovariance gam up to Sokal's window over the window's sample pairs, plus
     * the error of the subtracted baseline mean, which is one offset on every sample of the test.
     * Everything in the parameter scales, for the condition number. */
    double A[CU_CAL_NPARAM][CU_CAL_NPARAM] = {{0}}, B[CU_CAL_NPARAM][CU_CAL_NPARAM] = {{0}};
    long m = 0;
    double ssr = 0.0, neff = 0.0;
    size_t gcap = 1;
    for (size_t i = 0; i < r->n_tests; i++)
        gcap = (size_t)r->n_win[i] + 1 > gcap ? (size_t)r->n_win[i] + 1 : gcap;
    double *gam = malloc(gcap * sizeof *gam), *Js = malloc((size_t)N * (size_t)p * sizeof *Js);
    if (!gam || !Js) {
        free(gam);
        free(Js);
        st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (covariance)");
        goto out;
    }
    for (long k = 0; k < N; k++)
        for (int a = 0; a < p; a++)
            Js[k * p + a] = J[k * p + a] * r->scale[a];
    for (size_t i = 0; i < r->n_tests; i++) {
        const long nw = r->n_win[i];
        const double *Jt = Js + m * p;
        size_t Ms;
        r->tau[i] = autocovariance(r0 + m, (size_t)nw, gam, &Ms);
        /* the covariance sums the autocovariance over every lag the window has, not only up to
         * Sokal's window: a narrow-band error (mains hum) correlates samples a period apart,
         * and only the full sample autocovariance (1/n, not centred) is positive semi-definite */
        const size_t M = (size_t)nw - 1;
        for (size_t l = Ms + 1; l <= M; l++) {
            double cl = 0.0;
            for (size_t k = 0; k + l < (size_t)nw; k++)
                cl += r0[m + (long)k] * r0[m + (long)(k + l)];
            gam[l] = cl / (double)nw;
        }
        ssr += gam[0] * (double)nw;
        r->resid_sd[i] = sqrt(gam[0]);
        neff += (double)nw / r->tau[i];
        double Bt[CU_CAL_NPARAM][CU_CAL_NPARAM] = {{0}};
        for (long k = 0; k < nw; k++) {
            for (int a = 0; a < p; a++)
                for (int b = 0; b < p; b++)
                    A[a][b] += Jt[k * p + a] * Jt[k * p + b];
            long l0 = k - (long)M < 0 ? 0 : k - (long)M, l1 = k + (long)M >= nw ? nw - 1 : k + (long)M;
            for (long l = l0; l <= l1; l++) {
                double g = gam[l > k ? l - k : k - l];
                for (int a = 0; a < p; a++)
                    for (int b = 0; b < p; b++)
                        Bt[a][b] += Jt[k * p + a] * g * Jt[l * p + b];
            }
        }
        /* the baseline mean, one offset on every sample: Var = (1/nb^2) sum_{j,j' < nb}
         * gam(j - j'), its covariance with window sample K (record index) (1/nb) sum_{j < nb}
         * gam(K - j), both from the window's noise (stationary noise assumed) */
        const cu_dt_record *rc = &c->rec[i];
        const size_t nb = rc->n_baseline;
        r->baseline_se[i] = 0.0;
        if (nb > 0) {
            /* lags below nb take the lag-unbiased autocovariance, gam(l) n / (n - l): then the
             * Fejer-weighted sum estimates Var without bias, and a hum whose period divides the
             * baseline cancels in it as it does in the true variance.  Only while nb <= n / 2,
             * so that the factor stays below 2 (the long lags' products are the noisiest), and
             * only when the sum comes out positive (unlike the 1/n one it need not be): else
             * the 1/n sum, which cannot be negative. */
            double vb = gam[0], vb_psd = gam[0];
            for (size_t l = 1; l <= M && l < nb; l++) {
                double w = 2.0 * (1.0 - (double)l / (double)nb) * gam[l];
                vb += w * (double)nw / (double)(nw - (long)l);
                vb_psd += w;
            }
            if (!(2 * nb <= (size_t)nw && vb > 0.0))
                vb = fmax(vb_psd, 0.0);
            vb /= (double)nb;
            r->baseline_se[i] = sqrt(vb) * test_weight(c->vc, rc);
            double g[CU_CAL_NPARAM] = {0}, h[CU_CAL_NPARAM] = {0};
            for (long k = 0; k < nw; k++) {
                size_t K = rc->w0 + (size_t)k;
                double ck = 0.0;
                for (size_t j = K > M ? K - M : 0; j < nb && j <= K + M; j++)
                    ck += gam[K > j ? K - j : j - K];
                ck /= (double)nb;
                for (int a = 0; a < p; a++) {
                    g[a] += Jt[k * p + a];
                    h[a] += Jt[k * p + a] * ck;
                }
            }
            for (int a = 0; a < p; a++)
                for (int b = 0; b < p; b++)
                    Bt[a][b] += vb * g[a] * g[b] - h[a] * g[b] - g[a] * h[b];
        }
        for (int a = 0; a < p; a++)
            for (int b = 0; b < p; b++)
                B[a][b] += Bt[a][b];
        m += nw;
    }
    free(gam);
    free(Js);
    double Ai[CU_CAL_NPARAM][CU_CAL_NPARAM] = {{0}}, Ac[CU_CAL_NPARAM][CU_CAL_NPARAM];
    memcpy(Ac, A, sizeof Ac);
    r->condition = sym_inverse(p, Ac, Ai);
    r->identifiable = isfinite(r->condition) && r->condition < COND_MAX;
    r->ci_level = 0.95;
    /* a refined alignment is one more fitted (nuisance) parameter per test */
    double nuisance = c->vc->onset_refine_s > 0 ? (double)r->n_tests : 0.0;
    r->dof_eff = fmax(1.0, neff - p - nuisance);
    r->dof_iid = fmax(1.0, (double)N - p - nuisance);
    r->t_quantile = gsl_cdf_tdist_Pinv(0.5 + 0.5 * r->ci_level, r->dof_eff);
    r->t_quantile_iid = gsl_cdf_tdist_Pinv(0.5 + 0.5 * r->ci_level, r->dof_iid);
    r->sigma_iid = sqrt(ssr / r->dof_iid);
    /* the residuals' mean square uses n_t; the small-sample correction N / (N - p) goes on top */
    double corr_np = (double)N / r->dof_iid;
    for (int a = 0; a < p; a++)
        for (int b = 0; b < p; b++) {
            double s = 0.0;
            for (int x = 0; x < p; x++)
                for (int y = 0; y < p; y++)
                    s += Ai[a][x] * B[x][y] * Ai[y][b];
            r->cov[a][b] = r->identifiable ? corr_np * s * r->scale[a] * r->scale[b] : NAN;
        }
    /* the sandwich is symmetric in exact arithmetic; make it so in floating point */
    for (int a = 0; a < p; a++)
        for (int b = 0; b < a; b++)
            r->cov[a][b] = r->cov[b][a] = 0.5 * (r->cov[a][b] + r->cov[b][a]);
    for (int a = 0; a < p; a++) {
        double se = sqrt(r->cov[a][a]);
        double se_iid = r->identifiable ? r->sigma_iid * sqrt(Ai[a][a]) * r->scale[a] : NAN;
        r->std_error[a] = se;
        r->std_error_iid[a] = se_iid;
        r->ci_low[a] = r->value[a] - r->t_quantile * se;
        r->ci_high[a] = r->value[a] + r->t_quantile * se;
        r->ci_low_iid[a] = r->value[a] - r->t_quantile_iid * se_iid;
        r->ci_high_iid[a] = r->value[a] + r->t_quantile_iid * se_iid;
        for (int b = 0; b < p; b++)
            r->corr[a][b] = r->cov[a][b] / sqrt(r->cov[a][a] * r->cov[b][b]);
    }
out:
    free(J);
    free(rp);
    free(rm);
    return st;
}

/* ---- ratings ------------------------------------------------------------------------------------- */

static void rate_channel(const cu_dt_record *rec, const cu_dt_sim *sim, int ch, cu_cal_eval *e)
{
    /* only where the model computed the channel (droptest.h, n_computed) */
    size_t w1 = sim->n_computed[ch] < rec->w1 ? sim->n_computed[ch] : rec->w1;
    size_t n = w1 > rec->w0 ? w1 - rec->w0 : 0;
    cu_error err;
    cu_error_clear(&err);
    e->rated[ch] = 0;
    e->rated_share[ch] = (double)n / (double)(rec->w1 - rec->w0);
    if (n < 2) {
        snprintf(e->rating_error[ch], sizeof e->rating_error[ch], "the model computed no part of the window");
        return;
    }
    double *t = malloc(n * sizeof *t);
    if (!t) {
        snprintf(e->rating_error[ch], sizeof e->rating_error[ch], "out of memory");
        return;
    }
    for (size_t k = 0; k < n; k++)
        t[k] = rec->t0_s + (double)(rec->w0 + k) * rec->dt_s;
    const double *ref = rec->y[ch] + rec->w0, *cmp = sim->y[ch] + rec->w0;
    cu_status st;
    if (fabs(rec->dt_s * RATING_RATE_HZ - 1.0) > 1e-6) {
        /* resample both curves to the rate the rating is defined at */
        size_t m = (size_t)floor((t[n - 1] - t[0]) * RATING_RATE_HZ + 1e-9) + 1;
        double *tt = malloc(m * sizeof *tt), *a = malloc(m * sizeof *a), *b = malloc(m * sizeof *b);
        st = tt && a && b ? CU_OK : CU_ENOMEM;
        if (!st) {
            for (size_t k = 0; k < m; k++)
                tt[k] = fmin(t[0] + (double)k / RATING_RATE_HZ, t[n - 1]);
            st = cu_iso18571_resample(t, ref, n, tt, m, a, &err);
            if (!st)
                st = cu_iso18571_resample(t, cmp, n, tt, m, b, &err);
            if (!st)
                st = cu_iso18571_rate(a, b, m, 1.0 / RATING_RATE_HZ, NULL, &e->rating[ch], &err);
        }
        free(tt);
        free(a);
        free(b);
    } else {
        st = cu_iso18571_rate_curves(t, ref, n, t, cmp, n, NULL, &e->rating[ch], &err);
    }
    free(t);
    if (st == CU_OK)
        e->rated[ch] = 1;
    else
        snprintf(e->rating_error[ch], sizeof e->rating_error[ch], "%.150s", err.message[0] ? err.message : "rating failed");
}

static void summarize(const cu_validation *vc, const cu_dt_record *rec, cu_cal_eval *e)
{
    const int f = vc->fit_channel;
    double s = 0.0, mx = 0.0;
    size_t n = rec->w1 - rec->w0;
    for (size_t k = rec->w0; k < rec->w1; k++) {
        double d = e->sim.y[f][k] - rec->y[f][k];
        s += d * d;
        mx = fmax(mx, fabs(d));
    }
    e->rms = sqrt(s / (double)n);
    e->rms_rel = e->rms / rec->peak;
    e->max_abs = mx;
    for (int ch = 0; ch < cu_dt_channel_count(vc); ch++)
        if (rec->has[ch] && e->sim.has[ch])
            rate_channel(rec, &e->sim, ch, e);
}

cu_status cu_cal_evaluate(const cu_validation *vc, const cu_dt_record *rec, const cu_cushion *cushion, int threads,
                          cu_cal_eval *ev, cu_error *err)
{
    size_t n = vc->n_tests;
    cu_dt_sim *sim = calloc(n, sizeof *sim);
    cu_status *st = calloc(n, sizeof *st);
    cu_error *errs = calloc(n, sizeof *errs);
    if (!sim || !st || !errs) {
        free(sim);
        free(st);
        free(errs);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    simulate_all(vc, rec, cushion, threads, sim, st, errs);
    for (size_t i = 0; i < n; i++) {
        memset(&ev[i], 0, sizeof ev[i]);
        if (st[i] == CU_OK) {
            ev[i].ok = 1;
            ev[i].sim = sim[i];
            summarize(vc, &rec[i], &ev[i]);
        } else {
            cu_error_format(&errs[i], ev[i].error, sizeof ev[i].error);
        }
    }
    free(sim);
    free(st);
    free(errs);
    return CU_OK;
}

void cu_cal_eval_free(cu_cal_eval *ev, size_t n)
{
    if (!ev)
        return;
    for (size_t i = 0; i < n; i++)
        cu_dt_sim_free(&ev[i].sim);
}

/* ---- the calibration ------------------------------------------------------------------------------- */

void cu_cal_result_free(cu_cal_result *r)
{
    if (!r)
        return;
    if (r->rec)
        for (size_t i = 0; i < r->n_tests; i++)
            cu_dt_record_free(&r->rec[i]);
    cu_cal_eval_free(r->nominal_eval, r->n_tests);
    cu_cal_eval_free(r->final_eval, r->n_tests);
    free(r->rec);
    free(r->nominal_eval);
    free(r->final_eval);
    free(r->tau);
    free(r->resid_sd);
    free(r->baseline_se);
    free(r->n_win);
    free(r->record_value);
    free(r->record_at_bound);
    memset(r, 0, sizeof *r);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const char *nlopt_reason(int code)
{
    switch (code) {
    case NLOPT_SUCCESS:
        return "success";
    case NLOPT_STOPVAL_REACHED:
        return "stopval reached";
    case NLOPT_FTOL_REACHED:
        return "cost change below ftol_rel";
    case NLOPT_XTOL_REACHED:
        return "parameter step below xtol";
    case NLOPT_MAXEVAL_REACHED:
        return "evaluation limit reached";
    case NLOPT_MAXTIME_REACHED:
        return "time limit reached";
    case NLOPT_FAILURE:
        return "NLopt failure";
    case NLOPT_INVALID_ARGS:
        return "NLopt: invalid arguments";
    case NLOPT_OUT_OF_MEMORY:
        return "NLopt: out of memory";
    case NLOPT_ROUNDOFF_LIMITED:
        return "NLopt: roundoff limited";
    case NLOPT_FORCED_STOP:
        return "NLopt: forced stop";
    default:
        return "NLopt: unknown result";
    }
}

/* The parameters, their boxes, the options and the per-test arrays; r->rec is allocated when
 * own_records (cu_calibrate reads into it). */
static cu_status setup_result(const cu_validation *vc, const cu_cal_opts *opts, int own_records, cu_cal_result *r,
                              cu_error *err)
{
    memset(r, 0, sizeof *r);
    r->n = opts->n_fit > 0 ? opts->n_fit : 1;
    if (opts->n_fit > 0)
        memcpy(r->param, opts->fit, (size_t)opts->n_fit * sizeof *opts->fit);
    else
        r->param[0] = CU_CAL_EXHAUST;
    for (int j = 0; j < r->n; j++) {
        param_box(&vc->cushion, r->param[j], &r->scale[j], &r->lower[j], &r->upper[j]);
        r->nominal[j] = cu_cal_nominal_value(&vc->cushion, r->param[j]);
        r->nominal[j] = fmin(fmax(r->nominal[j], r->lower[j]), r->upper[j]);
    }
    r->xtol = opts->xtol > 0 ? opts->xtol : 1e-6;
    r->ftol_rel = opts->ftol_rel > 0 ? opts->ftol_rel : 1e-12;
    r->max_eval = opts->max_eval > 0 ? opts->max_eval : 40 + 40 * r->n;
    r->initial_step = opts->initial_step > 0 ? opts->initial_step : 0.1;
    size_t nt = vc->n_tests;
    r->n_tests = nt;
    if (own_records)
        r->rec = calloc(nt, sizeof *r->rec);
    r->nominal_eval = calloc(nt, sizeof *r->nominal_eval);
    r->final_eval = calloc(nt, sizeof *r->final_eval);
    r->tau = calloc(nt, sizeof *r->tau);
    r->resid_sd = calloc(nt, sizeof *r->resid_sd);
    r->baseline_se = calloc(nt, sizeof *r->baseline_se);
    r->n_win = calloc(nt, sizeof *r->n_win);
    if ((own_records && !r->rec) || !r->nominal_eval || !r->final_eval || !r->tau || !r->resid_sd ||
        !r->baseline_se || !r->n_win) {
        cu_cal_result_free(r);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    return CU_OK;
}

static cu_status fit(const cu_validation *vc, const cu_dt_record *rec, int threads, cu_progress *progress,
                     cu_cal_result *r, cu_error *err);
static cu_status fit_records(const cu_validation *vc, const cu_cal_opts *opts, cu_cal_result *r, cu_error *err);

cu_status cu_cal_fit(const cu_validation *vc, const cu_dt_record *rec, const cu_cal_opts *opts, cu_cal_result *r,
                     cu_error *err)
{
    double t_start = now_s();
    cu_cal_opts def = {0};
    if (!opts)
        opts = &def;
    TRY(setup_result(vc, opts, 0, r, err));
    cu_status st = fit(vc, rec, opts->threads, opts->progress, r, err);
    if (st) {
        cu_cal_result_free(r);
        return st;
    }
    r->run_time_s = now_s() - t_start;
    return CU_OK;
}

cu_status cu_calibrate(const cu_validation *vc, const cu_cal_opts *opts, cu_cal_result *r, cu_error *err)
{
    double t_start = now_s();
    cu_cal_opts def = {0};
    if (!opts)
        opts = &def;
    TRY(setup_result(vc, opts, 1, r, err));
    size_t nt = vc->n_tests;
    cu_status st = CU_OK;
    for (size_t i = 0; i < nt && !st; i++)
        st = cu_droptest_read(vc, i, &r->rec[i], err);
    if (st) {
        cu_cal_result_free(r);
        return st;
    }
    int threads = opts->threads;

    /* the nominal model: ratings, and it must run, or there is nothing to start from */
    st = cu_cal_evaluate(vc, r->rec, &vc->cushion, threads, r->nominal_eval, err);
    for (size_t i = 0; i < nt && !st; i++)
        if (!r->nominal_eval[i].ok)
            st = cu_error_set(err, CU_EINPUT, vc->path, vc->test[i].where.line, vc->test[i].where.column,
                              vc->test[i].where.field, "the nominal model fails on test '%s': %s", vc->test[i].name,
                              r->nominal_eval[i].error);
    if (!st)
        st = fit(vc, r->rec, threads, opts->progress, r, err);
    if (!st)
        st = cu_cal_evaluate(vc, r->rec, &r->calibrated, threads, r->final_eval, err);
    for (size_t i = 0; i < nt && !st; i++)
        if (!r->final_eval[i].ok)
            st = cu_error_set(err, CU_ESOLVER, NULL, 0, 0, NULL, "the calibrated model fails on test '%s': %s",
                              vc->test[i].name, r->final_eval[i].error);
    if (!st && opts->per_record && nt > 1)
        st = fit_records(vc, opts, r, err);
    if (st) {
        cu_cal_result_free(r);
        return st;
    }
    r->run_time_s = now_s() - t_start;
    return CU_OK;
}

/* Each test alone, from the same start and with the same options.  If one parameter value
 * explains every test, each test's estimate differs from the joint one by its own noise; a test
 * whose own interval -- widened for the n looks (Bonferroni: level 1 - (1 - ci_level) / n) --
 * excludes the joint estimate says the tests disagree beyond their noise: the model's form, not
 * the noise, sets the error, and the joint interval, which assumes one value explains them all,
 * understates what is known.  The interval to carry on is then the hull of the joint interval and
 * every test's own (95 %) interval.  A per-test fit that fails (the model cannot run there) is
 * reported as NaN and counted, not dropped silently. */
static cu_status fit_records(const cu_validation *vc, const cu_cal_opts *opts, cu_cal_result *r, cu_error *err)
{
    size_t nt = vc->n_tests;
    r->record_value = malloc(nt * CU_CAL_NPARAM * sizeof *r->record_value);
    r->record_at_bound = calloc(nt, sizeof *r->record_at_bound);
    if (!r->record_value || !r->record_at_bound)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    cu_cal_opts one = *opts;
    one.progress = NULL;
    one.per_record = 0;
    for (int j = 0; j < r->n; j++) {
        r->record_low[j] = INFINITY;
        r->record_high[j] = -INFINITY;
        r->hull_low[j] = r->identifiable ? r->ci_low[j] : r->value[j];
        r->hull_high[j] = r->identifiable ? r->ci_high[j] : r->value[j];
        r->model_form[j] = 0;
    }
    /* the 95 % quantile of the normal and the Bonferroni one for nt looks: the factor that widens
     * a test's own interval for the disagreement check */
    double z95 = gsl_cdf_ugaussian_Pinv(0.5 + 0.5 * r->ci_level);
    double zb = gsl_cdf_ugaussian_Pinv(1.0 - 0.5 * (1.0 - r->ci_level) / (double)nt);
    r->records_fitted = 0;
    for (size_t i = 0; i < nt; i++) {
        cu_validation v1 = *vc; /* a view: one test, the same processing and cushion */
        v1.test = vc->test + i;
        v1.n_tests = 1;
        cu_cal_result ri;
        cu_error e1;
        for (int j = 0; j < CU_CAL_NPARAM; j++)
            r->record_value[i * CU_CAL_NPARAM + (size_t)j] = NAN;
        if (cu_cal_fit(&v1, &r->rec[i], &one, &ri, &e1) != CU_OK) {
            /* the test the model cannot fit alone may be the one that disagrees most: nothing
             * is known about the parameter beyond its box (safe side, not a silent drop) */
            for (int j = 0; j < r->n; j++)
                r->model_form[j] = 1, r->hull_low[j] = r->lower[j], r->hull_high[j] = r->upper[j];
            continue;
        }
        for (int j = 0; j < r->n; j++) {
            double v = ri.value[j];
            r->record_value[i * CU_CAL_NPARAM + (size_t)j] = v;
            r->record_low[j] = fmin(r->record_low[j], v);
            r->record_high[j] = fmax(r->record_high[j], v);
            r->record_at_bound[i] |= ri.at_bound[j];
            double lo = ri.identifiable ? ri.ci_low[j] : NAN, hi = ri.identifiable ? ri.ci_high[j] : NAN;
            if (!isfinite(lo) || !isfinite(hi)) {
                /* no interval for this test (it does not identify the parameter alone, or its
                 * covariance failed): as above, its box */
                r->model_form[j] = 1;
                lo = r->lower[j];
                hi = r->upper[j];
            }
            r->hull_low[j] = fmin(r->hull_low[j], lo);
            r->hull_high[j] = fmax(r->hull_high[j], hi);
            double half = 0.5 * (hi - lo) * zb / z95;
            if (!(fabs(v - r->value[j]) <= half))
                r->model_form[j] = 1;
        }
        r->records_fitted++;
        cu_cal_result_free(&ri);
    }
    r->has_records_fit = 1;
    for (int j = 0; j < r->n; j++) {
        if (r->records_fitted == 0)
            r->record_low[j] = r->record_high[j] = NAN;
        /* within the parameter's box: a single test's interval (few degrees of freedom, a wide t
         * quantile) can reach past it, to coefficients no cushion has */
        r->hull_low[j] = fmax(r->hull_low[j], r->lower[j]);
        r->hull_high[j] = fmin(r->hull_high[j], r->upper[j]);
    }
    return CU_OK;
}

/* Minimise, then the covariance and the intervals at the optimum, and r->calibrated. */
static cu_status fit(const cu_validation *vc, const cu_dt_record *rec, int threads, cu_progress *progress,
                     cu_cal_result *r, cu_error *err)
{
    /* the fitted windows, counted here for both callers (cu_calibrate, cu_cal_fit) */
    r->n_resid = 0;
    for (size_t i = 0; i < vc->n_tests; i++) {
        r->n_win[i] = (long)(rec[i].w1 - rec[i].w0);
        r->n_resid += r->n_win[i];
    }
    size_t nt = vc->n_tests;
    cu_status st = CU_OK;
    objective_ctx ctx;
    memset(&ctx, 0, sizeof ctx);
    ctx.vc = vc;
    ctx.rec = rec;
    ctx.r = r;
    ctx.threads = threads;
    ctx.progress = progress;
    ctx.n_resid = r->n_resid;
    ctx.resid = malloc((size_t)r->n_resid * sizeof(double));
    double *r0 = malloc((size_t)r->n_resid * sizeof(double));
    ctx.sim = calloc(nt, sizeof *ctx.sim);
    ctx.st = calloc(nt, sizeof *ctx.st);
    ctx.err = calloc(nt, sizeof *ctx.err);
    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, (unsigned)r->n);
    if (!ctx.resid || !r0 || !ctx.sim || !ctx.st || !ctx.err || !opt) {
        st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        goto out;
    }
    double u[CU_CAL_NPARAM], lb[CU_CAL_NPARAM], ub[CU_CAL_NPARAM], step[CU_CAL_NPARAM], xtol[CU_CAL_NPARAM];
    for (int j = 0; j < r->n; j++) {
        u[j] = r->nominal[j] / r->scale[j];
        lb[j] = r->lower[j] / r->scale[j];
        ub[j] = r->upper[j] / r->scale[j];
        step[j] = fmin(r->initial_step, 0.5 * fmax(ub[j] - u[j], u[j] - lb[j]));
        xtol[j] = r->xtol;
    }
    if (eval_theta(&ctx, r->nominal, ctx.resid)) {
        st = cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "the nominal model failed on a second run: %s",
                          ctx.first_error.message);
        goto out;
    }
    r->cost_initial = cost_of(ctx.resid, r->n_resid);
    ctx.penalty = 1e3 * (r->cost_initial + 1.0);
    nlopt_set_lower_bounds(opt, lb);
    nlopt_set_upper_bounds(opt, ub);
    nlopt_set_min_objective(opt, objective, &ctx);
    nlopt_set_xtol_abs(opt, xtol);
    nlopt_set_ftol_rel(opt, r->ftol_rel);
    nlopt_set_maxeval(opt, r->max_eval);
    nlopt_set_initial_step(opt, step);
    double fmin_u = 0.0;
    cu_progress_begin(progress, "calibrate", (size_t)r->max_eval); /* BOBYQA may stop sooner */
    r->nlopt_code = (int)nlopt_optimize(opt, u, &fmin_u);
    cu_progress_end(progress);
    snprintf(r->stop_reason, sizeof r->stop_reason, "%s", nlopt_reason(r->nlopt_code));
    r->evaluations = ctx.evaluations;
    r->failed_evaluations = ctx.failed;
    r->converged = r->nlopt_code == NLOPT_XTOL_REACHED || r->nlopt_code == NLOPT_FTOL_REACHED ||
                   r->nlopt_code == NLOPT_SUCCESS;
    if (r->nlopt_code < 0 && r->nlopt_code != NLOPT_ROUNDOFF_LIMITED) {
        st = cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "the minimiser stopped: %s", r->stop_reason);
        goto out;
    }
    for (int j = 0; j < r->n; j++) {
        r->value[j] = u[j] * r->scale[j];
        double span = r->upper[j] - r->lower[j];
        r->at_bound[j] = r->value[j] - r->lower[j] < 1e-4 * span || r->upper[j] - r->value[j] < 1e-4 * span;
    }
    memset(&ctx.first_error, 0, sizeof ctx.first_error);
    if (eval_theta(&ctx, r->value, r0)) {
        st = cu_error_set(err, ctx.first_error.status ? ctx.first_error.status : CU_ESOLVER, NULL, 0, 0, NULL,
                          "the model fails at the fitted parameters: %s", ctx.first_error.message);
        goto out;
    }
    r->cost_final = cost_of(r0, r->n_resid);
    st = uncertainty(&ctx, r, r0, err);
    if (st)
        goto out;
    cu_cal_apply(&vc->cushion, r->param, r->value, r->n, &r->calibrated);
out:
    if (opt)
        nlopt_destroy(opt);
    if (ctx.sim)
        for (size_t i = 0; i < nt; i++)
            cu_dt_sim_free(&ctx.sim[i]);
    free(ctx.sim);
    free(ctx.st);
    free(ctx.err);
    free(ctx.resid);
    free(r0);
    return st;
}

/* Above this |correlation| two parameters trade off: the data fix mainly one combination. */
#define TRADEOFF_CORR 0.95

int cu_cal_warnings(const cu_cal_result *r, char (*out)[320], int max)
{
    int n = 0;
    if (!r->identifiable && n < max)
        snprintf(out[n++], sizeof out[0],
                 "the tests do not identify the parameters: J^T J has condition number %.3g (limit %.0e), no interval "
                 "is given; fit fewer parameters or add tests that move them differently", r->condition, COND_MAX);
    for (int a = 0; a < r->n && r->identifiable; a++)
        for (int b = a + 1; b < r->n; b++)
            if (fabs(r->corr[a][b]) > TRADEOFF_CORR && n < max)
                snprintf(out[n++], sizeof out[0],
                         "%s and %s trade off (correlation %.3f): the tests fix mainly one combination of them, "
                         "each alone is known only to its wide interval", param_names[r->param[a]],
                         param_names[r->param[b]], r->corr[a][b]);
    for (int a = 0; a < r->n; a++)
        if (r->at_bound[a] && n < max)
            snprintf(out[n++], sizeof out[0], "%s ended on its bound (%.6g): its interval means little",
                     param_names[r->param[a]], r->value[a]);
    if (!r->converged && n < max)
        snprintf(out[n++], sizeof out[0], "the minimiser did not converge (%s)", r->stop_reason);
    for (int a = 0; a < r->n && r->has_records_fit; a++)
        if (r->model_form[a] && n < max)
            snprintf(out[n++], sizeof out[0],
                     "%s fitted test by test spreads %.6g .. %.6g: a test's own interval excludes the joint value, "
                     "the tests disagree beyond their noise (model-form error); carry the hull %.6g .. %.6g, not "
                     "the joint interval",
                     param_names[r->param[a]], r->record_low[a], r->record_high[a], r->hull_low[a], r->hull_high[a]);
    if (r->has_records_fit && (size_t)r->records_fitted < r->n_tests && n < max)
        snprintf(out[n++], sizeof out[0], "%zu of %zu test-by-test fits failed (the model did not run there)",
                 r->n_tests - (size_t)r->records_fitted, r->n_tests);
    return n;
}

/* ---- output ------------------------------------------------------------------------------------------ */

void cu_cal_write_yaml_string(FILE *fp, const char *s)
{
    fputc('"', fp);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\')
            fputc('\\', fp);
        if ((unsigned char)*s < 0x20)
            fprintf(fp, "\\x%02x", (unsigned char)*s);
        else
            fputc(*s, fp);
    }
    fputc('"', fp);
}

void cu_cal_write_ambient(FILE *fp, const cu_ambient *a, int digits)
{
    fprintf(fp, "ambient: {pressure: %.*g Pa, temperature: %.*g K, gravity: %.*g m/s^2, gamma: %.*g, "
                "gas_constant: %.*g J/(kg*K)}\n",
            digits, a->pressure_Pa, digits, a->temperature_K, digits, a->gravity_m_s2, digits, a->gamma, digits,
            a->gas_constant_J_kgK);
}

void cu_cal_write_cushion_mapping(FILE *fp, const char *key, const cu_cushion *c, const char *name)
{
    fprintf(fp, "%s:\n  name: ", key);
    cu_cal_write_yaml_string(fp, name);
    fprintf(fp, "\n");
    if (c->manufacturer[0]) {
        fprintf(fp, "  manufacturer: ");
        cu_cal_write_yaml_string(fp, c->manufacturer);
        fprintf(fp, "\n");
    }
    fprintf(fp, "  size: {width: %.10g m, length: %.10g m, height: %.10g m}\n", c->width_m, c->length_m, c->height_m);
    fprintf(fp, "  mass: %.10g kg\n  chambers:\n", c->mass_kg);
    for (int i = 0; i < c->n_chambers; i++) {
        fprintf(fp, "    - {name: ");
        cu_cal_write_yaml_string(fp, c->chamber[i].name);
        fprintf(fp, ", height: %.10g m, dead_volume: %.10g m^3}\n", c->chamber[i].height_m,
                c->chamber[i].dead_volume_m3);
    }
    if (c->n_chambers > 1)
        fprintf(fp, "  bulkhead: {opening_area: %.10g m^2, discharge_coefficient: %.10g}\n", c->bulkhead_area_m2,
                c->bulkhead_cd);
    fprintf(fp, "  vents:\n    chamber: ");
    cu_cal_write_yaml_string(fp, c->chamber[c->vent_chamber].name);
    fprintf(fp, "\n    count: %d\n    area: {min: %.10g m^2, max: %.10g m^2}\n    discharge_coefficient: %.10g\n",
            c->vent_count, c->vent_area_min_m2, c->vent_area_max_m2, c->vent_cd);
    if (c->has_leakage)
        fprintf(fp, "  leakage: {effective_area: %.10g m^2}\n", c->leakage_area_m2);
    if (c->has_inlet) {
        fprintf(fp, "  inlet_valves: {area: %.10g m^2, discharge_coefficient: %.10g, chamber: ", c->inlet_area_m2,
                c->inlet_cd);
        cu_cal_write_yaml_string(fp, c->chamber[c->inlet_chamber].name);
        fprintf(fp, "}\n");
    }
    fprintf(fp, "  frame: {tube_diameter: %.10g m, pressure: %.10g Pa}\n", c->frame_tube_diameter_m,
            c->frame_pressure_Pa);
    fprintf(fp, "  initial_overpressure: %.10g Pa\n  fabric_thickness: %.10g m\n  top_sheet: {funnel_slope: %.10g}\n",
            c->initial_overpressure_Pa, c->fabric_thickness_m, c->funnel_slope);
}

void cu_cal_write_cushion_yaml(FILE *fp, const cu_validation *vc, const cu_cal_result *r)
{
    const cu_cushion *c = &r->calibrated;
    double cd = c->vent_cd, amin = c->vent_area_min_m2, amax = c->vent_area_max_m2;
    int scaled_areas = cd > 1.0;
    if (scaled_areas) {
        amin *= cd;
        amax *= cd;
        cd = 1.0;
    }
    fprintf(fp, "# Calibrated cushion, written by cushion %s calibrate from %s\n", CU_VERSION, vc->path);
    fprintf(fp, "# (nominal cushion: %s).  Fitted on %zu drop tests, channel %s:\n",
            vc->cushion_path[0] ? vc->cushion_path : "inline in the case file", r->n_tests,
            vc->fit_channel == CU_DT_GROUND_FORCE ? "ground_force" : "acceleration");
    for (int j = 0; j < r->n; j++)
        fprintf(fp, "#   %s = %.6g %s (95 %% CI %.6g .. %.6g; nominal %.6g)\n", param_names[r->param[j]], r->value[j],
                cu_cal_param_unit(r->param[j]), r->ci_low[j], r->ci_high[j], r->nominal[j]);
    fprintf(fp, "# exhaust_scale multiplies the vents' discharge coefficient and the leakage area.\n");
    if (scaled_areas)
        fprintf(fp, "# The vents' effective coefficient came out above 1: written as coefficient 1 with the vent\n"
                    "# areas scaled by %.6g, so scenes that give vents.opening reproduce the fit; a scene that\n"
                    "# gives vents.area must scale its area by the same factor.\n", c->vent_cd);
    char name[CU_NAME_MAX + 16];
    snprintf(name, sizeof name, "%s (calibrated)", c->name);
    cu_cushion w = *c;
    w.vent_cd = cd;
    w.vent_area_min_m2 = amin;
    w.vent_area_max_m2 = amax;
    cu_cal_write_cushion_mapping(fp, "cushion", &w, name);
    cu_cal_write_ambient(fp, &vc->ambient, 10);
}

static void json_rating_obj(cu_json *j, const cu_cal_eval *e, int ch)
{
    if (!e->ok || !e->rated[ch]) {
        cu_json_begin_object(j);
        cu_json_kv_null(j, "overall");
        cu_json_kv_string(j, "error", e->ok ? e->rating_error[ch] : e->error);
        cu_json_end_object(j);
        return;
    }
    const cu_iso18571_result *q = &e->rating[ch];
    cu_json_begin_object(j);
    cu_json_kv_number(j, "corridor", q->corridor);
    cu_json_kv_number(j, "phase", q->phase);
    cu_json_kv_number(j, "magnitude", q->magnitude);
    cu_json_kv_number(j, "slope", q->slope);
    cu_json_kv_number(j, "overall", q->overall);
    cu_json_kv_string(j, "grade", cu_iso18571_grade_name(q->grade));
    cu_json_kv_number(j, "shift_s", q->shift_s);
    cu_json_kv_number(j, "magnitude_error", q->e_mag);
    cu_json_kv_number(j, "slope_error", q->e_slope);
    cu_json_kv_number(j, "window_share_rated", e->rated_share[ch]);
    cu_json_end_object(j);
}

static void json_model(cu_json *j, const char *key, const cu_cal_eval *e, const cu_dt_record *rec)
{
    cu_json_key(j, key);
    cu_json_begin_object(j);
    if (!e->ok) {
        cu_json_kv_string(j, "error", e->error);
        cu_json_end_object(j);
        return;
    }
    cu_json_kv_string(j, "end_reason", cu_end_reason_name(e->sim.end));
    cu_json_kv_number(j, "end_time_s", e->sim.t_end_s + e->sim.shift_s - rec->onset_s);
    cu_json_kv_number(j, "contact_time_s", e->sim.shift_s - rec->onset_s);
    cu_json_kv_number(j, "alignment_refinement_s", e->sim.refine_s);
    cu_json_kv_bool(j, "alignment_at_limit", e->sim.refine_at_limit);
    cu_json_kv_bool(j, "covers_window", e->sim.covers_window);
    cu_json_kv_number(j, "peak_ground_force_N", e->sim.peak_ground_force_N);
    cu_json_kv_number(j, "peak_contact_force_N", e->sim.peak_force_N);
    cu_json_kv_number(j, "residual_rms", e->rms);
    cu_json_kv_number(j, "residual_rms_relative", e->rms_rel);
    cu_json_kv_number(j, "residual_max_abs", e->max_abs);
    cu_json_end_object(j);
}

/* y[w0..w1) every step-th sample as an array (the caller wrote the key). */
static void json_samples(cu_json *j, const double *y, size_t w0, size_t w1, size_t step)
{
    cu_json_begin_array(j);
    for (size_t k = w0; k < w1; k += step)
        cu_json_number(j, y[k]);
    cu_json_end_array(j);
}

static void json_times(cu_json *j, const cu_dt_record *rec, size_t step)
{
    cu_json_begin_array(j);
    for (size_t k = rec->w0; k < rec->w1; k += step)
        cu_json_number(j, rec->t0_s + (double)k * rec->dt_s - rec->onset_s);
    cu_json_end_array(j);
}

/* A curve {t_s, values} on the window (the caller wrote the key). */
static void json_curve(cu_json *j, const cu_dt_record *rec, const double *y, size_t step)
{
    cu_json_begin_object(j);
    cu_json_key(j, "t_s");
    json_times(j, rec, step);
    cu_json_key(j, "values");
    json_samples(j, y, rec->w0, rec->w1, step);
    cu_json_end_object(j);
}

static void json_matrix(cu_json *j, const char *key, const double m[][CU_CAL_NPARAM], int p, int ok)
{
    cu_json_key(j, key);
    cu_json_begin_array(j);
    for (int a = 0; a < p; a++) {
        cu_json_begin_array(j);
        for (int b = 0; b < p; b++)
            if (ok)
                cu_json_number(j, m[a][b]);
            else
                cu_json_null(j);
        cu_json_end_array(j);
    }
    cu_json_end_array(j);
}

/* The comment lines all tests' files begin with (whole lines), joined by blanks. */
static void common_note(const cu_cal_result *r, char *out, size_t size)
{
    out[0] = '\0';
    if (!r->n_tests)
        return;
    const char *first = r->rec[0].note;
    size_t len = 0; /* common prefix ending at a line end */
    for (size_t k = 0;; k++) {
        int same = 1;
        for (size_t i = 1; i < r->n_tests && same; i++)
            same = r->rec[i].note[k] == first[k];
        if (!same)
            break;
        if (first[k] == '\n' || first[k] == '\0')
            len = k;
        if (first[k] == '\0')
            break;
    }
    size_t n = 0;
    for (size_t k = 0; k < len && n + 1 < size; k++)
        out[n++] = first[k] == '\n' ? ' ' : first[k];
    out[n] = '\0';
}

static const char *quantity_name(int ch)
{
    return ch == CU_DT_GROUND_FORCE ? "Ground reaction force" : ch == CU_DT_ACCEL ? "Impactor acceleration"
                                                                                  : "Chamber pressure rise";
}

void cu_cal_write_json(FILE *fp, const cu_validation *vc, const cu_cal_result *r, const char *calibrated_path,
                       size_t max_points)
{
    cu_json j;
    cu_json_init(&j, fp, 1);
    const int nch = cu_dt_channel_count(vc);
    const int f = vc->fit_channel;
    char chn[CU_NAME_MAX + 16];
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "kind", "cushion-validation");
    cu_json_kv_string(&j, "version", CU_VERSION);
    cu_json_key(&j, "validation");
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "case", vc->name);
    cu_json_kv_string(&j, "case_file", vc->path);
    if (vc->cushion_path[0])
        cu_json_kv_string(&j, "cushion_file", vc->cushion_path);
    else
        cu_json_kv_null(&j, "cushion_file");
    if (calibrated_path)
        cu_json_kv_string(&j, "calibrated_cushion_file", calibrated_path);
    else
        cu_json_kv_null(&j, "calibrated_cushion_file");
    cu_json_kv_string(&j, "cushion", vc->cushion.name);
    char note[2048];
    common_note(r, note, sizeof note);
    if (note[0])
        cu_json_kv_string(&j, "data_note", note);
    else
        cu_json_kv_null(&j, "data_note");
    cu_json_kv_string(&j, "fit_channel", cu_dt_channel_name(vc, f, chn, sizeof chn));
    cu_json_kv_string(&j, "weighting", vc->weighting == CU_DT_WEIGHT_PEAK ? "peak" : "none");

    cu_json_key(&j, "processing");
    cu_json_begin_object(&j);
    if (vc->cfc > 0)
        cu_json_kv_number(&j, "cfc", vc->cfc);
    else
        cu_json_kv_null(&j, "cfc");
    cu_json_kv_string(&j, "padding", cu_cfc_pad_name(vc->padding.kind));
    cu_json_kv_number(&j, "pad_length_s", vc->padding.length_s);
    cu_json_kv_number(&j, "baseline_s", vc->baseline_s);
    cu_json_kv_number(&j, "onset_threshold_fraction", vc->onset_fraction);
    cu_json_kv_number(&j, "onset_noise_factor", vc->onset_noise_factor);
    cu_json_kv_number(&j, "onset_refine_s", vc->onset_refine_s);
    cu_json_kv_number(&j, "pulse_end_fraction", vc->end_fraction);
    cu_json_kv_number(&j, "window_before", vc->before.value);
    cu_json_kv_string(&j, "window_before_unit", vc->before.is_fraction ? "fraction" : "s");
    cu_json_kv_number(&j, "window_after", vc->after.value);
    cu_json_kv_string(&j, "window_after_unit", vc->after.is_fraction ? "fraction" : "s");
    cu_json_end_object(&j);

    cu_json_key(&j, "parameters");
    cu_json_begin_array(&j);
    for (int a = 0; a < r->n; a++) {
        cu_json_begin_object(&j);
        cu_json_kv_string(&j, "name", param_names[r->param[a]]);
        cu_json_kv_string(&j, "unit", cu_cal_param_unit(r->param[a]));
        cu_json_kv_number(&j, "nominal", r->nominal[a]);
        cu_json_kv_number(&j, "lower", r->lower[a]);
        cu_json_kv_number(&j, "upper", r->upper[a]);
        cu_json_kv_number(&j, "value", r->value[a]);
        cu_json_kv_number(&j, "std_error", r->std_error[a]);
        cu_json_kv_number(&j, "ci_low", r->ci_low[a]);
        cu_json_kv_number(&j, "ci_high", r->ci_high[a]);
        cu_json_kv_number(&j, "std_error_iid", r->std_error_iid[a]);
        cu_json_kv_number(&j, "ci_low_iid", r->ci_low_iid[a]);
        cu_json_kv_number(&j, "ci_high_iid", r->ci_high_iid[a]);
        cu_json_kv_bool(&j, "at_bound", r->at_bound[a]);
        if (r->has_records_fit) {
            cu_json_key(&j, "per_record");
            cu_json_begin_object(&j);
            cu_json_key(&j, "values");
            cu_json_begin_array(&j);
            for (size_t i = 0; i < r->n_tests; i++) {
                double v = r->record_value[i * CU_CAL_NPARAM + (size_t)a];
                if (isfinite(v))
                    cu_json_number(&j, v);
                else
                    cu_json_null(&j); /* that test's fit failed */
            }
            cu_json_end_array(&j);
            cu_json_kv_int(&j, "fitted", r->records_fitted);
            cu_json_kv_real(&j, "low", r->record_low[a]);
            cu_json_kv_real(&j, "high", r->record_high[a]);
            cu_json_kv_bool(&j, "tests_disagree", r->model_form[a]);
            cu_json_kv_real(&j, "hull_low", r->hull_low[a]);
            cu_json_kv_real(&j, "hull_high", r->hull_high[a]);
            cu_json_end_object(&j);
        }
        cu_json_end_object(&j);
    }
    cu_json_end_array(&j);

    cu_json_key(&j, "fit");
    cu_json_begin_object(&j);
    json_matrix(&j, "covariance", r->cov, r->n, r->identifiable);
    json_matrix(&j, "correlation", r->corr, r->n, r->identifiable);
    cu_json_kv_bool(&j, "identifiable", r->identifiable);
    cu_json_kv_number(&j, "condition_number", r->condition);
    {
        char warn[2 * CU_CAL_NPARAM * CU_CAL_NPARAM + 4][320];
        int nw = cu_cal_warnings(r, warn, (int)(sizeof warn / sizeof warn[0]));
        cu_json_key(&j, "warnings");
        cu_json_begin_array(&j);
        for (int k = 0; k < nw; k++)
            cu_json_string(&j, warn[k]);
        cu_json_end_array(&j);
    }
    cu_json_kv_number(&j, "ci_level", r->ci_level);
    cu_json_kv_number(&j, "dof_effective", r->dof_eff);
    cu_json_kv_number(&j, "t_quantile", r->t_quantile);
    cu_json_kv_number(&j, "dof_iid", r->dof_iid);
    cu_json_kv_number(&j, "t_quantile_iid", r->t_quantile_iid);
    cu_json_kv_number(&j, "sigma_iid", r->sigma_iid);
    cu_json_kv_string(&j, "algorithm", "NLOPT_LN_BOBYQA");
    cu_json_kv_number(&j, "xtol_scaled", r->xtol);
    cu_json_kv_number(&j, "ftol_rel", r->ftol_rel);
    cu_json_kv_int(&j, "max_evaluations", r->max_eval);
    cu_json_kv_int(&j, "evaluations", r->evaluations);
    cu_json_kv_int(&j, "failed_evaluations", r->failed_evaluations);
    cu_json_kv_string(&j, "stop_reason", r->stop_reason);
    cu_json_kv_bool(&j, "converged", r->converged);
    cu_json_kv_int(&j, "n_residuals", r->n_resid);
    cu_json_kv_number(&j, "cost_initial", r->cost_initial);
    cu_json_kv_number(&j, "cost_final", r->cost_final);
    cu_json_kv_number(&j, "rms_residual_initial", sqrt(2.0 * r->cost_initial / (double)r->n_resid));
    cu_json_kv_number(&j, "rms_residual_final", sqrt(2.0 * r->cost_final / (double)r->n_resid));
    cu_json_end_object(&j);

    double sum_o = 0.0, sum_on = 0.0, min_o = INFINITY;
    int n_o = 0, n_on = 0, counts[4] = {0};
    cu_json_key(&j, "tests");
    cu_json_begin_array(&j);
    for (size_t i = 0; i < r->n_tests; i++) {
        const cu_droptest *t = &vc->test[i];
        const cu_dt_record *rec = &r->rec[i];
        const cu_cal_eval *en = &r->nominal_eval[i], *ef = &r->final_eval[i];
        size_t nw = rec->w1 - rec->w0;
        size_t step = max_points > 0 && nw > max_points ? (nw + max_points - 1) / max_points : 1;
        cu_json_begin_object(&j);
        cu_json_kv_string(&j, "name", t->name);
        /* the fit channel, as the dossier draws it */
        cu_json_kv_string(&j, "quantity", quantity_name(f));
        cu_json_kv_string(&j, "unit", cu_dt_channel_unit(f));
        cu_json_key(&j, "measured");
        json_curve(&j, rec, rec->y[f], step);
        if (ef->ok) {
            cu_json_key(&j, "simulated");
            json_curve(&j, rec, ef->sim.y[f], step);
        }
        if (en->ok) {
            cu_json_key(&j, "nominal");
            json_curve(&j, rec, en->sim.y[f], step);
        }
        cu_json_key(&j, "rating");
        json_rating_obj(&j, ef, f);
        cu_json_key(&j, "rating_nominal");
        json_rating_obj(&j, en, f);
        if (ef->ok && ef->rated[f]) {
            double o = ef->rating[f].overall;
            sum_o += o;
            min_o = fmin(min_o, o);
            n_o++;
            counts[ef->rating[f].grade]++;
        }
        if (en->ok && en->rated[f]) {
            sum_on += en->rating[f].overall;
            n_on++;
        }
        /* the test and its record */
        cu_json_kv_string(&j, "data_file", t->data_path);
        cu_json_kv_string(&j, "data_note", rec->note);
        cu_json_key(&j, "impactor");
        cu_json_begin_object(&j);
        cu_json_kv_string(&j, "shape", t->impactor.shape == CU_SHAPE_SPHERE ? "sphere" : "plate");
        cu_json_kv_number(&j, "mass_kg", t->impactor.mass_kg);
        if (t->impactor.shape == CU_SHAPE_SPHERE) {
            cu_json_kv_number(&j, "radius_m", t->impactor.radius_m);
        } else {
            cu_json_kv_number(&j, "width_m", t->impactor.width_m);
            cu_json_kv_number(&j, "length_m", t->impactor.length_m);
        }
        cu_json_end_object(&j);
        cu_json_kv_number(&j, "impact_velocity_m_s", t->impact_velocity_m_s);
        cu_json_kv_number(&j, "vent_area_m2", t->vent_area_m2);
        cu_json_kv_number(&j, "vent_opening", t->vent_opening);
        cu_json_kv_number(&j, "sample_rate_Hz", 1.0 / rec->dt_s);
        cu_json_kv_int(&j, "n_samples", (long)rec->n);
        cu_json_kv_number(&j, "onset_record_time_s", rec->onset_s);
        cu_json_kv_number(&j, "onset_threshold", rec->threshold);
        cu_json_kv_number(&j, "peak_measured", rec->peak);
        cu_json_kv_number(&j, "peak_time_s", rec->t_peak_s - rec->onset_s);
        cu_json_kv_number(&j, "pulse_end_s", rec->end_s - rec->onset_s);
        cu_json_kv_bool(&j, "pulse_end_found", rec->end_found);
        cu_json_key(&j, "window_s");
        cu_json_begin_array(&j);
        cu_json_number(&j, rec->t0_s + (double)rec->w0 * rec->dt_s - rec->onset_s);
        cu_json_number(&j, rec->t0_s + (double)(rec->w1 - 1) * rec->dt_s - rec->onset_s);
        cu_json_end_array(&j);
        cu_json_kv_int(&j, "window_samples", (long)nw);
        cu_json_kv_number(&j, "weighted_residual_rms", r->resid_sd[i]);
        cu_json_kv_number(&j, "baseline_mean_std_error", r->baseline_se[i]);
        cu_json_kv_number(&j, "autocorrelation_time_samples", r->tau[i]);
        json_model(&j, "nominal_model", en, rec);
        json_model(&j, "calibrated_model", ef, rec);
        /* every recorded channel: compact curves on one time base */
        cu_json_kv_int(&j, "decimation", (long)step);
        cu_json_key(&j, "channels_t_s");
        json_times(&j, rec, step);
        cu_json_key(&j, "channels");
        cu_json_begin_object(&j);
        for (int ch = 0; ch < nch; ch++) {
            if (!rec->has[ch])
                continue;
            cu_json_key(&j, cu_dt_channel_name(vc, ch, chn, sizeof chn));
            cu_json_begin_object(&j);
            cu_json_kv_string(&j, "quantity", quantity_name(ch));
            cu_json_kv_string(&j, "unit", cu_dt_channel_unit(ch));
            cu_json_kv_bool(&j, "fitted", ch == f);
            cu_json_kv_number(&j, "baseline_subtracted", rec->baseline[ch]);
            cu_json_kv_number(&j, "noise_sd", rec->noise_sd[ch]);
            cu_json_key(&j, "rating");
            json_rating_obj(&j, ef, ch);
            cu_json_key(&j, "rating_nominal");
            json_rating_obj(&j, en, ch);
            cu_json_key(&j, "measured");
            json_samples(&j, rec->y[ch], rec->w0, rec->w1, step);
            if (ef->ok) {
                cu_json_key(&j, "simulated");
                json_samples(&j, ef->sim.y[ch], rec->w0, rec->w1, step);
            }
            if (en->ok) {
                cu_json_key(&j, "nominal");
                json_samples(&j, en->sim.y[ch], rec->w0, rec->w1, step);
            }
            cu_json_end_object(&j);
        }
        cu_json_end_object(&j);
        cu_json_end_object(&j);
    }
    cu_json_end_array(&j);

    cu_json_key(&j, "summary");
    cu_json_begin_object(&j);
    cu_json_kv_int(&j, "tests", (long)r->n_tests);
    cu_json_kv_number(&j, "overall_mean", n_o ? sum_o / n_o : NAN);
    cu_json_kv_number(&j, "overall_min", n_o ? min_o : NAN);
    cu_json_kv_number(&j, "overall_mean_nominal", n_on ? sum_on / n_on : NAN);
    cu_json_kv_string(&j, "grade_of_mean", n_o ? cu_iso18571_grade_name(cu_iso18571_grade_of(sum_o / n_o)) : "none");
    cu_json_kv_string(&j, "grade_of_min", n_o ? cu_iso18571_grade_name(cu_iso18571_grade_of(min_o)) : "none");
    cu_json_key(&j, "grade_counts");
    cu_json_begin_object(&j);
    for (int g = 0; g < 4; g++)
        cu_json_kv_int(&j, cu_iso18571_grade_name((cu_iso18571_grade)g), counts[g]);
    cu_json_end_object(&j);
    cu_json_end_object(&j);
    cu_json_kv_number(&j, "run_time_s", r->run_time_s);
    cu_json_end_object(&j);
    cu_json_end_object(&j);
    fputc('\n', fp);
}

void cu_cal_write_overlay_csv(FILE *fp, const cu_validation *vc, const cu_cal_result *r, size_t i)
{
    const cu_dt_record *rec = &r->rec[i];
    const cu_cal_eval *en = &r->nominal_eval[i], *ef = &r->final_eval[i];
    const int nch = cu_dt_channel_count(vc);
    char chn[CU_NAME_MAX + 16];
    fprintf(fp, "# %s, test '%s': measured and simulated channels (filtered, aligned; t = 0 at the onset)\n",
            vc->name, vc->test[i].name);
    fprintf(fp, "t [s]");
    for (int ch = 0; ch < nch; ch++)
        if (rec->has[ch]) {
            const char *u = cu_dt_channel_unit(ch);
            cu_dt_channel_name(vc, ch, chn, sizeof chn);
            fprintf(fp, ",%s_measured [%s],%s_nominal [%s],%s_calibrated [%s]", chn, u, chn, u, chn, u);
        }
    fprintf(fp, "\n");
    for (size_t k = rec->w0; k < rec->w1; k++) {
        fprintf(fp, "%.9g", rec->t0_s + (double)k * rec->dt_s - rec->onset_s);
        for (int ch = 0; ch < nch; ch++)
            if (rec->has[ch])
                fprintf(fp, ",%.9g,%.9g,%.9g", rec->y[ch][k], en->ok ? en->sim.y[ch][k] : NAN,
                        ef->ok ? ef->sim.y[ch][k] : NAN);
        fprintf(fp, "\n");
    }
}

void cu_cal_print_summary(FILE *fp, const cu_validation *vc, const cu_cal_result *r)
{
    char chn[CU_NAME_MAX + 16];
    const int f = vc->fit_channel;
    fprintf(fp, "validation case  %s\n", vc->name);
    fprintf(fp, "cushion          %s\n", vc->cushion.name);
    fprintf(fp, "fit              %zu tests jointly, channel %s, weighting %s, %ld residuals\n", r->n_tests,
            cu_dt_channel_name(vc, f, chn, sizeof chn), vc->weighting == CU_DT_WEIGHT_PEAK ? "peak" : "none",
            r->n_resid);
    if (vc->cfc > 0)
        fprintf(fp, "filter           CFC %g, %s padding %.3g s\n", vc->cfc, cu_cfc_pad_name(vc->padding.kind),
                vc->padding.length_s);
    else
        fprintf(fp, "filter           none\n");
    fprintf(fp, "minimiser        BOBYQA: %d evaluations (%d failed), %s%s\n", r->evaluations, r->failed_evaluations,
            r->stop_reason, r->converged ? "" : "  ** NOT CONVERGED **");
    fprintf(fp, "cost             %.6g -> %.6g (rms weighted residual %.4g -> %.4g)\n", r->cost_initial, r->cost_final,
            sqrt(2 * r->cost_initial / (double)r->n_resid), sqrt(2 * r->cost_final / (double)r->n_resid));
    fprintf(fp, "\n%-14s %12s %12s %12s %25s %25s\n", "parameter", "nominal", "fitted", "std error", "95% CI",
            "95% CI (iid residuals)");
    for (int a = 0; a < r->n; a++) {
        char ci[64], ci2[64];
        if (r->identifiable) {
            snprintf(ci, sizeof ci, "%.6g .. %.6g", r->ci_low[a], r->ci_high[a]);
            snprintf(ci2, sizeof ci2, "%.6g .. %.6g", r->ci_low_iid[a], r->ci_high_iid[a]);
        } else {
            snprintf(ci, sizeof ci, "not identifiable");
            snprintf(ci2, sizeof ci2, "-");
        }
        fprintf(fp, "%-14s %12.6g %12.6g %12.4g %25s %25s%s\n", param_names[r->param[a]], r->nominal[a], r->value[a],
                r->std_error[a], ci, ci2, r->at_bound[a] ? "  (at a bound)" : "");
    }
    if (r->n > 1 && r->identifiable) {
        fprintf(fp, "correlation     ");
        for (int a = 0; a < r->n; a++)
            for (int b = a + 1; b < r->n; b++)
                fprintf(fp, " %s/%s %.3f", param_names[r->param[a]], param_names[r->param[b]], r->corr[a][b]);
        fprintf(fp, "\n");
    }
    fprintf(fp, "effective dof    %.1f (t = %.3f); condition of J^T J %.3g\n", r->dof_eff, r->t_quantile, r->condition);
    for (int a = 0; a < r->n && r->has_records_fit; a++) {
        fprintf(fp, "test by test     %s:", param_names[r->param[a]]);
        for (size_t i = 0; i < r->n_tests; i++)
            fprintf(fp, " %.6g%s", r->record_value[i * CU_CAL_NPARAM + (size_t)a],
                    r->record_at_bound[i] ? "(bound)" : "");
        fprintf(fp, "; range %.6g .. %.6g; hull of the joint and the tests' own intervals %.6g .. %.6g\n", r->record_low[a],
                r->record_high[a], r->hull_low[a], r->hull_high[a]);
    }
    char warn[2 * CU_CAL_NPARAM * CU_CAL_NPARAM + 4][320];
    int nw = cu_cal_warnings(r, warn, (int)(sizeof warn / sizeof warn[0]));
    for (int k = 0; k < nw; k++)
        fprintf(fp, "WARNING          %s\n", warn[k]);

    fprintf(fp, "\nISO/TS 18571 rating of the %s, nominal -> calibrated (Z corridor, P phase, M magnitude, S slope):\n",
            cu_dt_channel_name(vc, f, chn, sizeof chn));
    fprintf(fp, "%-22s %9s %9s %7s %7s %7s %7s %8s %-9s %10s %6s\n", "test", "peak", "rms res", "Z", "P", "M", "S",
            "nominal", "", "calibrated", "tau");
    double sum = 0.0;
    int cnt = 0;
    for (size_t i = 0; i < r->n_tests; i++) {
        const cu_cal_eval *en = &r->nominal_eval[i], *ef = &r->final_eval[i];
        const cu_dt_record *rec = &r->rec[i];
        fprintf(fp, "%-22.22s %9.4g %9.4g", vc->test[i].name, rec->peak, ef->rms);
        if (ef->rated[f]) {
            const cu_iso18571_result *q = &ef->rating[f];
            fprintf(fp, " %7.3f %7.3f %7.3f %7.3f", q->corridor, q->phase, q->magnitude, q->slope);
        } else {
            fprintf(fp, " %31s", ef->rating_error[f]);
        }
        fprintf(fp, " %8.3f %-9s", en->rated[f] ? en->rating[f].overall : NAN,
                en->rated[f] ? cu_iso18571_grade_name(en->rating[f].grade) : "-");
        if (ef->rated[f]) {
            fprintf(fp, " %6.3f %-9s", ef->rating[f].overall, cu_iso18571_grade_name(ef->rating[f].grade));
            sum += ef->rating[f].overall;
            cnt++;
        }
        fprintf(fp, " %5.0f%s\n", r->tau[i], ef->sim.covers_window ? "" : "  (model ended inside the window)");
    }
    if (cnt)
        fprintf(fp, "mean overall rating %.3f (%s)\n", sum / cnt, cu_iso18571_grade_name(cu_iso18571_grade_of(sum / cnt)));
    /* other channels: just the overall score */
    for (int ch = 0; ch < cu_dt_channel_count(vc); ch++) {
        if (ch == f)
            continue;
        int any = 0;
        for (size_t i = 0; i < r->n_tests; i++)
            any |= r->rec[i].has[ch];
        if (!any)
            continue;
        fprintf(fp, "%s rating (not fitted), nominal -> calibrated:", cu_dt_channel_name(vc, ch, chn, sizeof chn));
        for (size_t i = 0; i < r->n_tests; i++)
            if (r->final_eval[i].rated[ch])
                fprintf(fp, " %.2f->%.2f", r->nominal_eval[i].rated[ch] ? r->nominal_eval[i].rating[ch].overall : NAN,
                        r->final_eval[i].rating[ch].overall);
        fprintf(fp, "\n");
    }
    fprintf(fp, "run time         %.1f s\n", r->run_time_s);
}
