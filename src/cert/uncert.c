/* uncert.c -- uncertain parameters: registry, loader, distributions, sampling, statistics.
 * See uncert.h and docs/uncertainty.md. */
#include "uncert.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>

#define TRY(expr)                                                                                   \
    do {                                                                                            \
        cu_status try_st_ = (expr);                                                                 \
        if (try_st_ != CU_OK)                                                                       \
            return try_st_;                                                                         \
    } while (0)

/* ---- the registry: which keys of the input files can be uncertain ----------------------- */

typedef struct {
    const char *key;
    size_t offset;    /* of the double inside cu_scene */
    cu_dim dim;
    const char *unit; /* SI unit for reports */
    double lo, hi;    /* physical range of the key (as the file loaders check it) */
    int lo_excl;
} slot;

#define OFF(member) offsetof(cu_scene, member)
/* not a field: a factor on the vents' discharge coefficient and the leakage area together (the
 * effective exhaust area Cd_v A_v + A_leak, calibrate.h's exhaust_scale) */
#define EXHAUST_SLOT ((size_t)-1)
static const slot SLOTS[] = {
    {"cushion.exhaust_scale", EXHAUST_SLOT, CU_DIM_NONE, "", 0.0, INFINITY, 1},
    {"cushion.top_sheet.funnel_slope", OFF(cushion.funnel_slope), CU_DIM_NONE, "", 0.0, INFINITY, 1},
    {"cushion.vents.discharge_coefficient", OFF(cushion.vent_cd), CU_DIM_NONE, "", 0.0, 1.0, 1},
    {"cushion.bulkhead.discharge_coefficient", OFF(cushion.bulkhead_cd), CU_DIM_NONE, "", 0.0, 1.0, 1},
    {"cushion.bulkhead.opening_area", OFF(cushion.bulkhead_area_m2), CU_DIM_AREA, "m^2", 0.0, INFINITY, 0},
    {"cushion.leakage.effective_area", OFF(cushion.leakage_area_m2), CU_DIM_AREA, "m^2", 0.0, INFINITY, 0},
    {"cushion.inlet_valves.area", OFF(cushion.inlet_area_m2), CU_DIM_AREA, "m^2", 0.0, INFINITY, 0},
    {"cushion.inlet_valves.discharge_coefficient", OFF(cushion.inlet_cd), CU_DIM_NONE, "", 0.0, 1.0, 1},
    {"cushion.mass", OFF(cushion.mass_kg), CU_DIM_MASS, "kg", 0.0, INFINITY, 1},
    {"cushion.frame.pressure", OFF(cushion.frame_pressure_Pa), CU_DIM_PRESSURE, "Pa", 0.0, INFINITY, 1},
    {"cushion.initial_overpressure", OFF(cushion.initial_overpressure_Pa), CU_DIM_PRESSURE, "Pa", 0.0, INFINITY, 0},
    {"ambient.pressure", OFF(ambient.pressure_Pa), CU_DIM_PRESSURE, "Pa", 0.0, INFINITY, 1},
    {"ambient.temperature", OFF(ambient.temperature_K), CU_DIM_TEMPERATURE, "K", 0.0, INFINITY, 1},
    {"scene.ground.friction", OFF(ground_friction), CU_DIM_NONE, "", 0.0, INFINITY, 0},
    {"scene.ground.slope", OFF(ground_slope_rad), CU_DIM_ANGLE, "rad", 0.0, 1.5707963267948966, 0},
    {"impactor.mass", OFF(impactor.mass_kg), CU_DIM_MASS, "kg", 0.0, INFINITY, 1},
    {"impact.velocity", OFF(impact_velocity_m_s), CU_DIM_VELOCITY, "m/s", 0.0, INFINITY, 1},
    {"impact.horizontal_velocity", OFF(horizontal_velocity_m_s), CU_DIM_VELOCITY, "m/s", 0.0, INFINITY, 0},
};
#undef OFF
#define N_SLOTS (sizeof SLOTS / sizeof SLOTS[0])

const char *cu_uparam_key(size_t i)
{
    return i < N_SLOTS ? SLOTS[i].key : NULL;
}

void cu_uparam_apply(const cu_uparam *p, cu_scene *s, double x)
{
    const slot *sl = &SLOTS[p->slot];
    if (sl->offset == EXHAUST_SLOT) {
        s->cushion.vent_cd *= x;
        s->cushion.leakage_area_m2 *= x;
        return;
    }
    if (p->relative) {
        double v;
        memcpy(&v, (char *)s + sl->offset, sizeof v);
        x *= v;
    }
    memcpy((char *)s + sl->offset, &x, sizeof x);
    /* keys whose presence is a flag of its own */
    if (sl->offset == offsetof(cu_scene, cushion.leakage_area_m2))
        s->cushion.has_leakage = x > 0;
}

double cu_uparam_get(const cu_uparam *p, const cu_scene *s)
{
    if (SLOTS[p->slot].offset == EXHAUST_SLOT)
        return 1.0; /* a factor: 1 is the scene as it is */
    double x;
    memcpy(&x, (const char *)s + SLOTS[p->slot].offset, sizeof x);
    return x;
}

const char *cu_dist_kind_name(cu_dist_kind k)
{
    return k == CU_DIST_NORMAL ? "normal" : k == CU_DIST_LOGNORMAL ? "lognormal" : "uniform";
}

const char *cu_uprov_name(cu_uprov p)
{
    return p == CU_UPROV_MEASURED ? "measured" : p == CU_UPROV_CALIBRATED ? "calibrated" : "assumed";
}

const char *cu_uparam_nature_name(int epistemic)
{
    return epistemic ? "epistemic" : "variable";
}

/* ---- distributions ---------------------------------------------------------------------- */

/* CDF and inverse CDF of the untruncated distribution. */
static double base_cdf(const cu_uparam *p, double x)
{
    switch (p->dist) {
    case CU_DIST_UNIFORM:
        return x <= p->a ? 0.0 : x >= p->b ? 1.0 : (x - p->a) / (p->b - p->a);
    case CU_DIST_NORMAL:
        return isinf(x) ? (x > 0) : gsl_cdf_gaussian_P(x - p->a, p->b);
    case CU_DIST_LOGNORMAL:
        return x <= 0 ? 0.0 : isinf(x) ? 1.0 : gsl_cdf_lognormal_P(x, p->a, p->b);
    }
    return NAN;
}

static double base_quantile(const cu_uparam *p, double q)
{
    switch (p->dist) {
    case CU_DIST_UNIFORM:
        return p->a + q * (p->b - p->a);
    case CU_DIST_NORMAL:
        return q <= 0 ? -INFINITY : q >= 1 ? INFINITY : p->a + gsl_cdf_gaussian_Pinv(q, p->b);
    case CU_DIST_LOGNORMAL:
        return q <= 0 ? 0.0 : q >= 1 ? INFINITY : gsl_cdf_lognormal_Pinv(q, p->a, p->b);
    }
    return NAN;
}

double cu_uparam_quantile(const cu_uparam *p, double q)
{
    double Fa = base_cdf(p, p->lo), Fb = base_cdf(p, p->hi);
    double x = base_quantile(p, Fa + q * (Fb - Fa));
    /* rounding of the inverse CDFs must not leave the support */
    return fmin(fmax(x, p->lo), p->hi);
}

void cu_uparam_box(const cu_uncert *u, int i, double *lo, double *hi)
{
    const cu_uparam *p = &u->p[i];
    *lo = p->lo_given ? p->lo : cu_uparam_quantile(p, 0.5 * u->robust_tail);
    *hi = p->hi_given ? p->hi : cu_uparam_quantile(p, 1.0 - 0.5 * u->robust_tail);
}

void cu_uncert_grid_point(const cu_uncert *u, long g, double *x)
{
    int L = u->robust_levels;
    for (int i = 0; i < u->n; i++) {
        double lo, hi;
        cu_uparam_box(u, i, &lo, &hi);
        int j = (int)(g % L);
        g /= L;
        /* no rounding of lo + (hi - lo) at the top */
        x[i] = j == L - 1 ? hi : lo + (hi - lo) * (double)j / (double)(L - 1);
    }
}

double cu_uncert_outside_box(const cu_uncert *u)
{
    double s = 0.0;
    for (int i = 0; i < u->n; i++) {
        double lo, hi;
        cu_uparam_box(u, i, &lo, &hi);
        const cu_uparam *p = &u->p[i];
        double Fa = base_cdf(p, p->lo), Fb = base_cdf(p, p->hi), mass = Fb - Fa;
        double inside = mass > 0 ? (base_cdf(p, hi) - base_cdf(p, lo)) / mass : 1.0;
        s += fmax(0.0, 1.0 - inside);
    }
    return fmin(1.0, s);
}

/* ---- sampling ---------------------------------------------------------------------------- */

/* splitmix64: a counter-based stream, so sample k is a pure function of (seed, k) and any
 * thread can draw any sample (byte-identical results for any --jobs). */
static uint64_t mix64(uint64_t z)
{
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* A uniform in the open interval (0, 1) from 53 random bits. */
static double open_unit(uint64_t bits)
{
    return ((double)(bits >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

void cu_uncert_sample(const cu_uncert *u, uint64_t k, double *x)
{
    double z[CU_UNC_MAX_PARAMS], w[CU_UNC_MAX_PARAMS];
    uint64_t base = mix64(u->seed ^ mix64(k));
    for (int i = 0; i < u->n; i++)
        z[i] = gsl_cdf_ugaussian_Pinv(open_unit(mix64(base + (uint64_t)i)));
    for (int i = 0; i < u->n; i++) {
        double s = 0.0;
        for (int j = 0; j <= i; j++)
            s += u->chol[i][j] * z[j];
        w[i] = s;
    }
    for (int i = 0; i < u->n; i++) {
        double q = gsl_cdf_ugaussian_P(w[i]);
        q = fmin(fmax(q, 0.0), 1.0);
        x[i] = cu_uparam_quantile(&u->p[i], q);
    }
}

/* ---- statistics -------------------------------------------------------------------------- */

void cu_clopper_pearson(long k, long n, double c, double *lo, double *hi)
{
    double a = 1.0 - c;
    if (n <= 0) {
        *lo = 0.0;
        *hi = 1.0;
        return;
    }
    *lo = k <= 0 ? 0.0 : gsl_cdf_beta_Pinv(0.5 * a, (double)k, (double)(n - k + 1));
    *hi = k >= n ? 1.0 : gsl_cdf_beta_Pinv(1.0 - 0.5 * a, (double)(k + 1), (double)(n - k));
}

static int cmp_pair(const void *a, const void *b)
{
    const double *x = a, *y = b;
    return (x[0] > y[0]) - (x[0] < y[0]);
}

double cu_sobol_first_order(const double *x, const double *y, size_t n, double *work)
{
    if (n < 16)
        return NAN;
    double mean = 0.0, var = 0.0;
    for (size_t i = 0; i < n; i++)
        mean += y[i];
    mean /= (double)n;
    for (size_t i = 0; i < n; i++)
        var += (y[i] - mean) * (y[i] - mean);
    var /= (double)(n - 1);
    if (!(var > 0))
        return NAN;
    for (size_t i = 0; i < n; i++) {
        work[2 * i] = x[i];
        work[2 * i + 1] = y[i];
    }
    qsort(work, n, 2 * sizeof(double), cmp_pair);
    size_t nb = (size_t)floor(sqrt((double)n));
    double between = 0.0, within = 0.0;
    for (size_t b = 0; b < nb; b++) {
        size_t i0 = b * n / nb, i1 = (b + 1) * n / nb, m = i1 - i0;
        double bm = 0.0, bv = 0.0;
        for (size_t i = i0; i < i1; i++)
            bm += work[2 * i + 1];
        bm /= (double)m;
        for (size_t i = i0; i < i1; i++)
            bv += (work[2 * i + 1] - bm) * (work[2 * i + 1] - bm);
        between += (double)m * (bm - mean) * (bm - mean);
        /* a bin mean scatters around E[y|x] by the within-bin variance over m: remove it */
        within += m > 1 ? bv / (double)(m - 1) : 0.0;
    }
    between /= (double)(n - 1);
    /* E[m (bm - mean)^2] carries m s^2 / m = s^2 of sampling noise per bin: sum over bins, / (n - 1) */
    double bias = within / (double)(n - 1);
    double s = (between - bias) / var;
    return fmin(fmax(s, 0.0), 1.0);
}

/* ---- the loader ------------------------------------------------------------------------- */

static cu_status read_param(const cu_ynode *it, const cu_scene *base, cu_uparam *p, cu_error *err)
{
    static const char *const keys[] = {"key", "distribution", "min", "max", "mean", "sd", "relative",
                                       "provenance", "reason", "nature", NULL};
    static const char *const dists[] = {"uniform", "normal", "lognormal", NULL};
    static const char *const provs[] = {"measured", "calibrated", "assumed", NULL};
    memset(p, 0, sizeof *p);
    p->line = it->line;
    p->column = it->column;
    TRY(cu_ynode_expect(it, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(it, keys, err));
    TRY(cu_ymap_string(it, "key", CU_REQUIRED, p->key, sizeof p->key, err));
    cu_ynode kn = cu_ymap_find(it, "key");
    int s = -1;
    for (size_t i = 0; i < N_SLOTS; i++)
        if (!strcmp(SLOTS[i].key, p->key))
            s = (int)i;
    if (s < 0) {
        char list[1400] = "";
        for (size_t i = 0; i < N_SLOTS; i++)
            snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", i ? ", " : "", SLOTS[i].key);
        return cu_ynode_error(&kn, err, "expected one of the keys that can be uncertain (%s), got '%s'", list, p->key);
    }
    p->slot = s;
    const slot *sl = &SLOTS[s];
    cu_ynode rl = cu_ymap_find(it, "relative");
    if (cu_ynode_present(&rl))
        TRY(cu_ynode_bool(&rl, &p->relative, err));
    if (sl->offset == EXHAUST_SLOT)
        p->relative = 1; /* a factor by its nature */
    /* the jumper and the impact differ from scene to scene of a matrix: only a factor on each
     * scene's own value is meaningful there */
    if (!p->relative && (!strncmp(p->key, "impactor.", 9) || !strncmp(p->key, "impact.", 7)))
        return cu_ynode_error(&kn, err,
                              "'%s' differs between the scenes of the matrix: give its uncertainty as a factor "
                              "with 'relative: true' (e.g. normal, mean 1, sd 0.02)",
                              p->key);
    snprintf(p->unit, sizeof p->unit, "%s", p->relative ? "" : sl->unit);
    p->nominal = p->relative ? 1.0 : cu_uparam_get(p, base);
    /* a factor is dimensionless and positive */
    cu_dim dim = p->relative ? CU_DIM_NONE : sl->dim;
    int d = 0, pv = 0;
    TRY(cu_ymap_enum(it, "distribution", CU_REQUIRED, dists, &d, err));
    p->dist = (cu_dist_kind)d;
    TRY(cu_ymap_enum(it, "provenance", CU_REQUIRED, provs, &pv, err));
    p->prov = (cu_uprov)pv;
    TRY(cu_ymap_string(it, "reason", CU_REQUIRED, p->reason, sizeof p->reason, err));
    cu_ynode rn = cu_ymap_find(it, "reason");
    if (!p->reason[0])
        return cu_ynode_error(&rn, err, "expected a reason: where the distribution comes from");
    /* variable unless said otherwise: the strict rule (one failing value in the box is a FAIL) is
     * the safe default; `epistemic` has to be claimed */
    cu_ynode nn = cu_ymap_find(it, "nature");
    p->epistemic = 0;
    if (cu_ynode_present(&nn)) {
        const char *t = cu_ynode_kind(&nn) == CU_YSCALAR ? cu_ynode_text(&nn) : NULL;
        if (t && !strcmp(t, "epistemic"))
            p->epistemic = 1;
        else if (!t || strcmp(t, "variable")) {
            char got[96];
            cu_ynode_describe(&nn, got, sizeof got);
            return cu_ynode_error(&nn, err,
                                  "expected epistemic (one fixed value we do not know: the box is where it lies) or "
                                  "variable (every value in the box occurs and must be safe), got %s",
                                  got);
        }
    }

    cu_yrange phys = p->relative ? CU_RANGE(0.0, INFINITY, CU_MIN_EXCL)
                                 : CU_RANGE(sl->lo, sl->hi, sl->lo_excl ? CU_MIN_EXCL : 0);
    cu_ynode mn = cu_ymap_find(it, "min"), mx = cu_ymap_find(it, "max"), me = cu_ymap_find(it, "mean"),
             sd = cu_ymap_find(it, "sd");
    p->lo = -INFINITY;
    p->hi = INFINITY;
    p->lo_given = cu_ynode_present(&mn);
    p->hi_given = cu_ynode_present(&mx);
    if (p->lo_given)
        TRY(cu_ynode_quantity(&mn, dim, phys, &p->lo, err));
    if (p->hi_given)
        TRY(cu_ynode_quantity(&mx, dim, phys, &p->hi, err));
    if (p->dist == CU_DIST_UNIFORM) {
        if (!cu_ynode_present(&mn) || !cu_ynode_present(&mx))
            return cu_ynode_error(it, err, "expected min and max for a uniform distribution");
        if (cu_ynode_present(&me) || cu_ynode_present(&sd))
            return cu_ynode_error(cu_ynode_present(&me) ? &me : &sd, err,
                                  "a uniform distribution takes min and max only, not mean or sd");
        if (!(p->hi > p->lo))
            return cu_ynode_error(&mx, err, "expected max > min, got %g <= %g", p->hi, p->lo);
        p->a = p->lo;
        p->b = p->hi;
        p->mean = 0.5 * (p->lo + p->hi);
        p->sd = (p->hi - p->lo) / sqrt(12.0);
    } else {
        if (!cu_ynode_present(&me) || !cu_ynode_present(&sd))
            return cu_ynode_error(it, err, "expected mean and sd for a %s distribution (min and max, optional, "
                                  "truncate it)", dists[d]);
        TRY(cu_ynode_quantity(&me, dim, phys, &p->mean, err));
        /* a spread has the unit's scale but no offset: "2 K", not "2 degC" */
        TRY(cu_ynode_quantity(&sd, dim, CU_POSITIVE, &p->sd, err));
        if (cu_dim_equal(dim, CU_DIM_TEMPERATURE) && strstr(cu_ynode_text(&sd), "deg"))
            return cu_ynode_error(&sd, err, "expected a temperature difference in K (e.g. '5 K'), got '%s'",
                                  cu_ynode_text(&sd));
        if (p->dist == CU_DIST_NORMAL) {
            p->a = p->mean;
            p->b = p->sd;
        } else {
            if (!(p->mean > 0))
                return cu_ynode_error(&me, err, "a lognormal distribution needs mean > 0");
            double s2 = log1p((p->sd / p->mean) * (p->sd / p->mean));
            p->b = sqrt(s2);
            p->a = log(p->mean) - 0.5 * s2;
            if (!isfinite(p->lo) || p->lo < 0)
                p->lo = 0.0;
        }
        /* an unbounded side of a key with a physical bound is truncated there */
        double plo = p->relative ? 0.0 : sl->lo, phi = p->relative ? INFINITY : sl->hi;
        if (!isfinite(p->lo) && isfinite(plo))
            p->lo = plo;
        if (!isfinite(p->hi) && isfinite(phi))
            p->hi = phi;
        if (!(p->hi > p->lo))
            return cu_ynode_error(&mx, err, "expected max > min, got %g <= %g", p->hi, p->lo);
        double mass = base_cdf(p, p->hi) - base_cdf(p, p->lo);
        if (!(mass > 1e-12))
            return cu_ynode_error(it, err, "the truncation [%g, %g] leaves no probability of the distribution", p->lo,
                                  p->hi);
    }
    if (!(p->nominal >= p->lo && p->nominal <= p->hi))
        return cu_ynode_error(&kn, err,
                              "the nominal value %g %s of '%s' lies outside the distribution's support [%g, %g]: the "
                              "nominal case must be one of the possible ones",
                              p->nominal, p->unit, p->key, p->lo, p->hi);
    return CU_OK;
}

/* The Cholesky factor of the correlation matrix; fails when it is not positive definite
 * (inconsistent correlations).  at: where to report that (may be absent). */
static cu_status factor(cu_uncert *u, const cu_ynode *cn, cu_error *err)
{
    gsl_matrix *m = gsl_matrix_alloc((size_t)u->n, (size_t)u->n);
    if (!m)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    for (int i = 0; i < u->n; i++)
        for (int j = 0; j < u->n; j++)
            gsl_matrix_set(m, (size_t)i, (size_t)j, u->corr[i][j]);
    int rc = gsl_linalg_cholesky_decomp1(m);
    if (rc) {
        gsl_matrix_free(m);
        if (cu_ynode_present(cn))
            return cu_ynode_error(cn, err, "the correlations are inconsistent: the correlation matrix is not "
                                  "positive definite");
        return cu_error_set(err, CU_EINPUT, u->path, u->line, u->column, "model",
                            "the calibrated parameters' correlation matrix is not positive definite");
    }
    for (int i = 0; i < u->n; i++)
        for (int j = 0; j < u->n; j++)
            u->chol[i][j] = j <= i ? gsl_matrix_get(m, (size_t)i, (size_t)j) : 0.0;
    gsl_matrix_free(m);
    return CU_OK;
}

static cu_status read_correlations(const cu_ynode *cn, cu_uncert *u, cu_error *err)
{
    for (size_t k = 0; k < cu_yseq_size(cn); k++) {
        cu_ynode it = cu_yseq_item(cn, k);
        static const char *const keys[] = {"between", "rho", NULL};
        TRY(cu_ynode_expect(&it, CU_YMAPPING, err));
        TRY(cu_ymap_check_keys(&it, keys, err));
        cu_ynode bw = cu_ymap_find(&it, "between"), rn = cu_ymap_find(&it, "rho");
        if (cu_yseq_size(&bw) != 2)
            return cu_ynode_error(&bw, err, "expected a list of two parameter keys");
        int idx[2];
        for (int e = 0; e < 2; e++) {
            cu_ynode kn = cu_yseq_item(&bw, (size_t)e);
            char key[96];
            TRY(cu_ynode_string(&kn, key, sizeof key, err));
            idx[e] = -1;
            for (int i = 0; i < u->n; i++)
                if (!strcmp(u->p[i].key, key))
                    idx[e] = i;
            if (idx[e] < 0)
                return cu_ynode_error(&kn, err, "expected the key of a parameter listed above, got '%s'", key);
        }
        if (idx[0] == idx[1])
            return cu_ynode_error(&bw, err, "a parameter cannot be correlated with itself");
        double rho;
        if (!cu_ynode_present(&rn))
            return cu_ynode_error(&it, err, "expected rho, the correlation in (-1, 1)");
        TRY(cu_ynode_number(&rn, CU_RANGE(-1.0, 1.0, CU_MIN_EXCL | CU_MAX_EXCL), &rho, err));
        u->corr[idx[0]][idx[1]] = u->corr[idx[1]][idx[0]] = rho;
        u->correlated = 1;
    }
    return factor(u, cn, err);
}

cu_status cu_uncert_load(const cu_ynode *node, const cu_scene *base, cu_uncert *u, cu_error *err)
{
    static const char *const keys[] = {"parameters", "correlations", "target_failure_probability", "confidence",
                                       "samples", "seed", "robust", NULL};
    cu_uncert_defaults(u);
    u->line = node->line;
    u->column = node->column;
    TRY(cu_ynode_expect(node, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(node, keys, err));
    cu_ynode pl = cu_ymap_find(node, "parameters");
    if (!cu_ynode_present(&pl))
        return cu_ynode_error(node, err, "expected parameters: a list of uncertain inputs");
    TRY(cu_ynode_expect(&pl, CU_YSEQUENCE, err));
    size_t n = cu_yseq_size(&pl);
    if (n < 1 || n > CU_UNC_MAX_PARAMS)
        return cu_ynode_error(&pl, err, "expected 1 to %d uncertain parameters, got %zu", CU_UNC_MAX_PARAMS, n);
    for (size_t i = 0; i < n; i++) {
        cu_ynode it = cu_yseq_item(&pl, i);
        TRY(read_param(&it, base, &u->p[i], err));
        for (size_t j = 0; j < i; j++)
            if (u->p[j].slot == u->p[i].slot) {
                cu_ynode kn = cu_ymap_find(&it, "key");
                return cu_ynode_error(&kn, err, "'%s' is listed twice", u->p[i].key);
            }
        u->n = (int)i + 1;
    }
    for (int i = 0; i < u->n; i++)
        for (int j = 0; j < u->n; j++)
            u->corr[i][j] = i == j;
    cu_ynode cn = cu_ymap_find(node, "correlations");
    if (cu_ynode_present(&cn))
        TRY(cu_ynode_expect(&cn, CU_YSEQUENCE, err));
    TRY(read_correlations(&cn, u, err));

    cu_ynode t = cu_ymap_find(node, "target_failure_probability");
    if (cu_ynode_present(&t))
        TRY(cu_ynode_number(&t, CU_RANGE(0.0, 1.0, CU_MIN_EXCL | CU_MAX_EXCL), &u->target_pf, err));
    cu_ynode c = cu_ymap_find(node, "confidence");
    if (cu_ynode_present(&c))
        TRY(cu_ynode_number(&c, CU_RANGE(0.5, 1.0, CU_MAX_EXCL), &u->confidence, err));
    cu_ynode sm = cu_ymap_find(node, "samples");
    if (cu_ynode_present(&sm))
        TRY(cu_ynode_int(&sm, 16, 10000000, &u->samples, err));
    cu_ynode sd = cu_ymap_find(node, "seed");
    long seed = 1;
    if (cu_ynode_present(&sd)) {
        TRY(cu_ynode_int(&sd, 0, 2147483647L, &seed, err));
        u->seed = (uint64_t)seed;
    }
    cu_ynode rb = cu_ymap_find(node, "robust");
    if (cu_ynode_present(&rb)) {
        static const char *const rkeys[] = {"levels", "local_evaluations", "tail", NULL};
        TRY(cu_ynode_expect(&rb, CU_YMAPPING, err));
        TRY(cu_ymap_check_keys(&rb, rkeys, err));
        cu_ynode lv = cu_ymap_find(&rb, "levels"), le = cu_ymap_find(&rb, "local_evaluations"),
                 tl = cu_ymap_find(&rb, "tail");
        long v;
        if (cu_ynode_present(&lv)) {
            TRY(cu_ynode_int(&lv, 2, 9, &v, err));
            u->robust_levels = (int)v;
        }
        if (cu_ynode_present(&le)) {
            TRY(cu_ynode_int(&le, 0, 10000, &v, err));
            u->robust_local_evals = (int)v;
        }
        if (cu_ynode_present(&tl))
            TRY(cu_ynode_number(&tl, CU_RANGE(0.0, 0.5, CU_MIN_EXCL), &u->robust_tail, err));
    }
    double grid = pow((double)u->robust_levels, (double)u->n);
    if (grid > 20000) {
        cu_ynode at = cu_ynode_present(&rb) ? rb : *node;
        return cu_ynode_error(&at, err,
                              "the robust grid would have %.0f points per scene (%d levels ^ %d parameters): use fewer "
                              "levels (robust: {levels: 2}) or fewer parameters",
                              grid, u->robust_levels, u->n);
    }
    return CU_OK;
}

/* ---- parameters from a calibration ------------------------------------------------------ */

static int find_slot(const char *key)
{
    for (size_t i = 0; i < N_SLOTS; i++)
        if (!strcmp(SLOTS[i].key, key))
            return (int)i;
    return -1;
}

/* A parameter from a calibration (not from the block): the slot, the checks, the bookkeeping
 * shared by the normal and the uniform form. */
static cu_status add_calibrated(cu_uncert *u, const char *key, cu_dist_kind dist, double a, double b, double lo, double hi,
                                double nominal, int epistemic, cu_uprov prov, const char *reason, cu_error *err)
{
    int s = find_slot(key);
    if (s < 0)
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "'%s' cannot be uncertain", key);
    if (u->n >= CU_UNC_MAX_PARAMS)
        return cu_error_set(err, CU_EINPUT, u->path, u->line, u->column, "uncertainty",
                            "at most %d uncertain parameters, with the calibrated ones", CU_UNC_MAX_PARAMS);
    for (int i = 0; i < u->n; i++)
        if (u->p[i].slot == s)
            return cu_error_set(err, CU_EINPUT, u->path, u->p[i].line, u->p[i].column, "uncertainty",
                                "'%s' is both calibrated (model:) and listed here: the calibration gives its "
                                "distribution, leave it out of the block",
                                key);
    cu_uparam *p = &u->p[u->n];
    memset(p, 0, sizeof *p);
    snprintf(p->key, sizeof p->key, "%s", key);
    p->slot = s;
    p->relative = SLOTS[s].offset == EXHAUST_SLOT;
    snprintf(p->unit, sizeof p->unit, "%s", p->relative ? "" : SLOTS[s].unit);
    p->dist = dist;
    p->a = a;
    p->b = b;
    if (dist == CU_DIST_NORMAL) {
        p->mean = a;
        p->sd = b;
        p->lo_given = p->hi_given = 0; /* the bounds are the fit's, not a box: tails decide the box */
    } else {
        p->lo_given = p->hi_given = 1; /* uniform (the loader's form: a, b = lo, hi): the hull is the box */
    }
    p->lo = lo;
    p->hi = hi;
    p->nominal = nominal;
    p->prov = prov;
    snprintf(p->reason, sizeof p->reason, "%s", reason);
    p->line = u->line;
    p->column = u->column;
    p->epistemic = epistemic;
    for (int i = 0; i <= u->n; i++)
        u->corr[u->n][i] = u->corr[i][u->n] = i == u->n;
    u->n++;
    return CU_OK;
}

cu_status cu_uncert_add_normal(cu_uncert *u, const char *key, double mean, double sd, double lo, double hi,
                               int epistemic, cu_uprov prov, const char *reason, cu_error *err)
{
    if (!(sd > 0) || !isfinite(mean) || !(hi > lo))
        return cu_error_set(err, CU_EINPUT, u->path, u->line, u->column, "model",
                            "the calibrated '%s' has no usable distribution (mean %g, sd %g)", key, mean, sd);
    return add_calibrated(u, key, CU_DIST_NORMAL, mean, sd, lo, hi, mean, epistemic, prov, reason, err);
}

cu_status cu_uncert_add_uniform(cu_uncert *u, const char *key, double lo, double hi, double nominal, int epistemic,
                                cu_uprov prov, const char *reason, cu_error *err)
{
    if (!(hi > lo) || !isfinite(lo) || !isfinite(hi) || !(nominal >= lo && nominal <= hi))
        return cu_error_set(err, CU_EINPUT, u->path, u->line, u->column, "model",
                            "the calibrated '%s' has no usable range (%g .. %g around %g)", key, lo, hi, nominal);
    return add_calibrated(u, key, CU_DIST_UNIFORM, lo, hi, lo, hi, nominal, epistemic, prov, reason, err);
}

cu_status cu_uncert_set_correlation(cu_uncert *u, int i, int j, double rho, cu_error *err)
{
    if (i < 0 || j < 0 || i >= u->n || j >= u->n || i == j || !(fabs(rho) < 1.0))
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "bad correlation %d, %d, %g", i, j, rho);
    u->corr[i][j] = u->corr[j][i] = rho;
    u->correlated = 1;
    return CU_OK;
}

cu_status cu_uncert_finish(cu_uncert *u, cu_error *err)
{
    cu_ynode none;
    memset(&none, 0, sizeof none);
    return factor(u, &none, err);
}

void cu_uncert_defaults(cu_uncert *u)
{
    memset(u, 0, sizeof *u);
    u->target_pf = 1e-3;
    u->confidence = 0.95;
    u->samples = 400;
    u->seed = 1;
    u->robust_levels = 3;
    u->robust_local_evals = CU_UNC_LOCAL_EVALS_DEFAULT;
    u->robust_tail = 1e-4;
}
