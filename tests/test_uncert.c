/* Uncertainty: distributions and sampling against their closed forms, the Clopper-Pearson
 * interval's coverage on synthetic data with known truth, Sobol indices of a known function, the
 * loader's errors, and the robust / probabilistic verdicts on a real scene against a brute-force
 * scan of the funnel slope. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "calibrate.h"
#include "calibrated.h"
#include "case.h"
#include "droptest.h"
#include "model_ref.h"
#include "certify.h"
#include "tst.h"
#include "uncert.h"
#include "uncert_run.h"

static cu_status load_block(const char *yaml, cu_uncert *u, cu_error *err)
{
    cu_ydoc *doc;
    cu_status st = cu_yaml_load_string(yaml, strlen(yaml), "block.yaml", &doc, err);
    if (st)
        return st;
    cu_ynode root = cu_yaml_root(doc);
    cu_ynode un = cu_ymap_find(&root, "uncertainty");
    cu_scene *base = calloc(1, sizeof *base);
    base->cushion.funnel_slope = 1.0;
    base->cushion.vent_cd = 0.6;
    base->ambient.temperature_K = 293.15;
    base->ground_friction = 0.3;
    st = cu_uncert_load(&un, base, u, err);
    free(base);
    cu_yaml_free(doc);
    return st;
}

TEST(uncert_distributions_match_their_moments)
{
    cu_uncert *u = calloc(1, sizeof *u);
    cu_error err;
    const char *y = "uncertainty:\n"
                    "  parameters:\n"
                    "    - {key: cushion.top_sheet.funnel_slope, distribution: uniform, min: 0.8, max: 1.3, "
                    "provenance: assumed, reason: r}\n"
                    "    - {key: cushion.vents.discharge_coefficient, distribution: normal, mean: 0.6, sd: 0.05, "
                    "provenance: measured, reason: r}\n"
                    "    - {key: ambient.temperature, distribution: lognormal, mean: 293.15 K, sd: 10 K, "
                    "provenance: assumed, reason: r}\n"
                    "    - {key: scene.ground.friction, distribution: normal, mean: 0.3, sd: 0.2, min: 0.2, max: 0.5, "
                    "provenance: assumed, reason: r}\n";
    CHECK_INT(load_block(y, u, &err), CU_OK);
    if (u->n != 4) {
        free(u);
        return;
    }
    enum { N = 40000 };
    double s[4] = {0}, s2[4] = {0}, x[CU_UNC_MAX_PARAMS];
    for (int k = 0; k < N; k++) {
        cu_uncert_sample(u, (uint64_t)k, x);
        for (int i = 0; i < 4; i++) {
            s[i] += x[i];
            s2[i] += x[i] * x[i];
        }
        CHECK(x[0] >= 0.8 && x[0] <= 1.3);
        CHECK(x[3] >= 0.2 && x[3] <= 0.5);
    }
    double m[4], sd[4];
    for (int i = 0; i < 4; i++) {
        m[i] = s[i] / N;
        sd[i] = sqrt(s2[i] / N - m[i] * m[i]);
    }
    /* uniform: mean (a+b)/2, sd (b-a)/sqrt(12); normal and lognormal: the given moments; the
     * tolerance is ~4 standard errors of the estimates */
    CHECK_NEAR(m[0], 1.05, 4 * 0.144 / sqrt(N));
    CHECK_NEAR(sd[0], 0.5 / sqrt(12.0), 0.003);
    CHECK_NEAR(m[1], 0.6, 4 * 0.05 / sqrt(N));
    CHECK_NEAR(sd[1], 0.05, 0.001);
    CHECK_NEAR(m[2], 293.15, 4 * 10 / sqrt(N));
    CHECK_NEAR(sd[2], 10.0, 0.2);
    /* truncated normal N(0.3, 0.2) on [0.2, 0.5]: mean = mu + sd (phi(a) - phi(b)) / (Phi(b) - Phi(a)) */
    double a = -0.5, b = 1.0, pa = exp(-a * a / 2) / sqrt(2 * 3.14159265358979323846), pb = exp(-b * b / 2) / sqrt(2 * 3.14159265358979323846);
    double Z = 0.5 * (erf(b / sqrt(2.0)) - erf(a / sqrt(2.0)));
    CHECK_NEAR(m[3], 0.3 + 0.2 * (pa - pb) / Z, 0.002);
    /* the stream is a function of (seed, k) only */
    double x1[CU_UNC_MAX_PARAMS], x2[CU_UNC_MAX_PARAMS];
    cu_uncert_sample(u, 12345, x1);
    cu_uncert_sample(u, 99, x2);
    cu_uncert_sample(u, 12345, x2);
    CHECK(memcmp(x1, x2, 4 * sizeof(double)) == 0);
    /* quantiles invert the CDF: the 50 % point of a uniform is its middle */
    CHECK_NEAR(cu_uparam_quantile(&u->p[0], 0.5), 1.05, 1e-12);
    CHECK_NEAR(cu_uparam_quantile(&u->p[1], 0.975), 0.6 + 1.959963984540054 * 0.05, 1e-9);
    free(u);
}

TEST(uncert_correlation_of_normal_scores)
{
    cu_uncert *u = calloc(1, sizeof *u);
    cu_error err;
    const char *y = "uncertainty:\n"
                    "  parameters:\n"
                    "    - {key: cushion.vents.discharge_coefficient, distribution: normal, mean: 0.6, sd: 0.02, "
                    "provenance: measured, reason: r}\n"
                    "    - {key: cushion.bulkhead.discharge_coefficient, distribution: normal, mean: 0.6, sd: 0.02, "
                    "provenance: measured, reason: r}\n"
                    "  correlations:\n"
                    "    - {between: [cushion.vents.discharge_coefficient, cushion.bulkhead.discharge_coefficient], "
                    "rho: 0.7}\n";
    CHECK_INT(load_block(y, u, &err), CU_OK);
    enum { N = 20000 };
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, x[CU_UNC_MAX_PARAMS];
    for (int k = 0; k < N; k++) {
        cu_uncert_sample(u, (uint64_t)k, x);
        sx += x[0], sy += x[1], sxx += x[0] * x[0], syy += x[1] * x[1], sxy += x[0] * x[1];
    }
    double cov = sxy / N - sx / N * sy / N, r = cov / sqrt((sxx / N - sx * sx / N / N) * (syy / N - sy * sy / N / N));
    /* normal marginals: the Pearson correlation is the copula's; sd of r ~ (1 - rho^2)/sqrt(N) */
    CHECK_NEAR(r, 0.7, 4 * 0.51 / sqrt(N));
    free(u);
}

TEST(uncert_clopper_pearson_covers_known_truth)
{
    /* Synthetic data with known truth: the failure indicator 1{x > c} of a standard normal
     * parameter, sampled through the same stream as the scenes, P(fail) = 1 - Phi(c).  The 95 %
     * interval must cover the truth in at least 95 % of the replications (it is exact and
     * conservative), estimated from 600 replications. */
    cu_uncert *u = calloc(1, sizeof *u);
    cu_error err;
    const char *y = "uncertainty:\n"
                    "  parameters:\n"
                    "    - {key: cushion.top_sheet.funnel_slope, distribution: normal, mean: 1.0, sd: 0.1, "
                    "provenance: assumed, reason: r}\n";
    CHECK_INT(load_block(y, u, &err), CU_OK);
    const double cs[3] = {1.128155, 1.2326348, 1.0524401}; /* P = 0.1, 0.01, 0.3 */
    const double truth[3] = {0.1, 0.01, 0.3};
    for (int t = 0; t < 3; t++) {
        int covered = 0, reps = 600, n = 200;
        for (int r = 0; r < reps; r++) {
            u->seed = (uint64_t)(1000 + r);
            long k = 0;
            double x;
            for (int i = 0; i < n; i++) {
                cu_uncert_sample(u, (uint64_t)i, &x);
                k += x > cs[t];
            }
            double lo, hi;
            cu_clopper_pearson(k, n, 0.95, &lo, &hi);
            covered += lo <= truth[t] && truth[t] <= hi;
        }
        double cov = (double)covered / reps;
        /* >= 0.95 up to the replication noise (sd ~ 0.009); a broken interval (e.g. a Wald one
         * at p = 0.01) covers far less; a useless one (always [0, 1]) is caught below */
        CHECK(cov >= 0.93);
        CHECK(cov <= 0.999);
    }
    double lo, hi;
    cu_clopper_pearson(0, 3000, 0.95, &lo, &hi);
    CHECK_NEAR(lo, 0.0, 0.0);
    CHECK_NEAR(hi, 1.0 - pow(0.025, 1.0 / 3000.0), 1e-9); /* closed form for k = 0 */
    cu_clopper_pearson(7, 100, 0.95, &lo, &hi);
    CHECK(lo > 0.02 && lo < 0.03 && hi > 0.13 && hi < 0.15); /* tables: [0.0286, 0.1389] */
    free(u);
}

TEST(uncert_sobol_of_a_known_function)
{
    /* y = x1 + 0.5 x2, independent uniforms of equal variance: S1 = 1 / 1.25, S2 = 0.25 / 1.25 */
    enum { N = 4000 };
    double *x1 = malloc(N * sizeof(double)), *x2 = malloc(N * sizeof(double)), *y = malloc(N * sizeof(double)),
           *w = malloc(2 * N * sizeof(double));
    unsigned long s = 12345;
    for (int i = 0; i < N; i++) {
        s = s * 6364136223846793005ul + 1442695040888963407ul;
        x1[i] = (double)(s >> 11) / 9007199254740992.0;
        s = s * 6364136223846793005ul + 1442695040888963407ul;
        x2[i] = (double)(s >> 11) / 9007199254740992.0;
        y[i] = x1[i] + 0.5 * x2[i];
    }
    CHECK_NEAR(cu_sobol_first_order(x1, y, N, w), 0.8, 0.04);
    CHECK_NEAR(cu_sobol_first_order(x2, y, N, w), 0.2, 0.04);
    /* y independent of x2 entirely: index ~ 0 */
    for (int i = 0; i < N; i++)
        y[i] = x1[i] * x1[i];
    CHECK(cu_sobol_first_order(x2, y, N, w) < 0.03);
    free(x1), free(x2), free(y), free(w);
}

TEST(uncert_block_errors_point_at_the_key)
{
    static const struct {
        const char *yaml, *want;
        int line;
    } bad[] = {
        {"uncertainty:\n  parameters:\n    - {key: cushion.colour, distribution: uniform, min: 0, max: 1, provenance: assumed, reason: r}\n",
         "can be uncertain", 3},
        {"uncertainty:\n  parameters:\n    - {key: impactor.mass, distribution: normal, mean: 75 kg, sd: 2 kg, provenance: assumed, reason: r}\n",
         "relative: true", 3},
        {"uncertainty:\n  parameters:\n    - {key: cushion.top_sheet.funnel_slope, distribution: uniform, min: 1.1, max: 1.3, provenance: assumed, reason: r}\n",
         "outside the distribution's support", 3},
        {"uncertainty:\n  parameters:\n    - {key: cushion.top_sheet.funnel_slope, distribution: uniform, min: 0.8, max: 1.3, provenance: assumed}\n",
         "reason", 3},
        {"uncertainty:\n  parameters:\n    - {key: cushion.vents.discharge_coefficient, distribution: normal, mean: 0.6, sd: 0.1, provenance: guessed, reason: r}\n",
         "measured", 3},
        {"uncertainty:\n  parameters:\n    - {key: ambient.temperature, distribution: normal, mean: 20 degC, sd: 2 degC, provenance: assumed, reason: r}\n",
         "temperature difference", 3},
        {"uncertainty:\n  parameters:\n"
         "    - {key: cushion.vents.discharge_coefficient, distribution: normal, mean: 0.6, sd: 0.1, provenance: assumed, reason: r}\n"
         "    - {key: cushion.bulkhead.discharge_coefficient, distribution: normal, mean: 0.6, sd: 0.1, provenance: assumed, reason: r}\n"
         "    - {key: scene.ground.friction, distribution: normal, mean: 0.3, sd: 0.1, provenance: assumed, reason: r}\n"
         "  correlations:\n"
         "    - {between: [cushion.vents.discharge_coefficient, cushion.bulkhead.discharge_coefficient], rho: 0.9}\n"
         "    - {between: [cushion.vents.discharge_coefficient, scene.ground.friction], rho: 0.9}\n"
         "    - {between: [cushion.bulkhead.discharge_coefficient, scene.ground.friction], rho: -0.9}\n",
         "not positive definite", 7},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        cu_uncert *u = calloc(1, sizeof *u);
        cu_error err;
        cu_error_clear(&err);
        CHECK_INT(load_block(bad[i].yaml, u, &err), CU_EINPUT);
        if (!strstr(err.message, bad[i].want))
            tst_fail(__FILE__, __LINE__, "case %zu: message '%s' lacks '%s'", i, err.message, bad[i].want);
        CHECK_INT(err.line, bad[i].line);
        free(u);
    }
}

/* ---- on a real scene ----------------------------------------------------------------------- */

/* What a test needs of a scene's robust verdict beyond the verdict: whether the epistemic rule
 * decided it, and the epistemic values it rests on (the slope of the funnel, in the tests below). */
typedef struct {
    int epi_rule, epi_pass, epi_fail, slope;  /* slope: index of the funnel slope in the parameters, -1 */
    long nodes, nodes_failing;
    double fail_x[CU_UNC_MAX_PARAMS], pass_x[CU_UNC_MAX_PARAMS];
    char reason[768];
} scene_out;

static void scene_out_of(const cu_unc_scene *sc, const cu_uncert *u, scene_out *o)
{
    memset(o, 0, sizeof *o);
    o->slope = -1;
    for (int i = 0; i < u->n; i++)
        if (!strcmp(u->p[i].key, "cushion.top_sheet.funnel_slope"))
            o->slope = i;
    o->epi_rule = sc->robust_epistemic;
    o->epi_pass = sc->epi_pass_set;
    o->epi_fail = sc->epi_fail_set || sc->fail_x_set;
    o->nodes = sc->epi_nodes;
    o->nodes_failing = sc->epi_nodes_failing;
    memcpy(o->fail_x, sc->epi_fail_set ? sc->epi_fail_x : sc->fail_x, sizeof o->fail_x);
    memcpy(o->pass_x, sc->epi_pass_x, sizeof o->pass_x);
    snprintf(o->reason, sizeof o->reason, "%s", sc->robust_reason);
}

/* Load a case and prepare its certification (cert cleared first); slope: a funnel slope put into
 * the loaded cushion before the preparation (NaN: the file's).  jobs > 0: the certification is
 * run too, on that many threads. */
static cu_status load_prepared(const char *path, double slope, int jobs, cu_case *cs, cu_certification *cert,
                               cu_error *err)
{
    memset(cert, 0, sizeof *cert);
    cu_error_clear(err);
    cu_status st = cu_case_load(path, NULL, cs, err);
    if (!st && !isnan(slope))
        cs->cushion.funnel_slope = slope;
    if (!st)
        st = cu_certify_prepare(cs, cert, err);
    if (!st && jobs > 0)
        st = cu_certify_run(cert, jobs, err);
    return st;
}

static const char *write_case(const char *name, const char *block, const char *restrict_line)
{
    static char path[2][1024];
    static int which;
    char *p = path[which++ & 1];
    char cwd[900];
    if (!getcwd(cwd, sizeof cwd))
        return NULL;
    snprintf(p, 1024, "%s/%s.yaml", tst_tmpdir(), name);
    FILE *f = fopen(p, "w");
    if (!f)
        return NULL;
    fprintf(f,
            "certify:\n  name: %s\n  cushion: %s/tests/data/sp16-geometric/cushion.yaml\n  standard: %s/standards/din14151-3.yaml\n"
            "  vents: {area: 0.5 m^2}\n  solver: {method: auto, rtol: 1e-6}\n  %s\n%s",
            name, cwd, cwd, restrict_line, block);
    fclose(f);
    return p;
}

/* The scene's verdict at one funnel slope (the case's single scene). */
static cu_verdict verdict_at_slope(const cu_certification *cert, double slope)
{
    cu_cert_scene *t = calloc(1, sizeof *t);
    t->scene = cert->scenes[0].scene;
    t->scene.cushion.funnel_slope = slope;
    cu_certify_run_scene(cert->cs->std, t, NULL);
    cu_verdict v = t->verdict;
    cu_cert_scene_release(t);
    free(t);
    return v;
}

TEST(uncert_nominal_pass_robust_fail_and_pf_against_a_scan)
{
    /* SP 16, 150 kg sphere 25 cm from the wall keeps ~1 cm of clearance at slope 1; a steeper
     * funnel reaches the ground.  With the slope uniform on [0.9, 1.1]: nominal PASS, robust FAIL
     * with the worst slope in the failing part, and the Monte Carlo interval of P(fail) holding
     * the brute-force value (the failing fraction of the range, edge found by bisection). */
    const char *path = write_case("slope",
                                  "  uncertainty:\n    samples: 120\n    robust: {levels: 3, local_evaluations: 8}\n"
                                  "    parameters:\n"
                                  "      - {key: cushion.top_sheet.funnel_slope, distribution: uniform, min: 0.9, "
                                  "max: 1.1, provenance: assumed, reason: 'the main free parameter of the model'}\n",
                                  "restrict: {masses: [150 kg], positions: [wall], impactors: [sphere]}");
    CHECK(path != NULL);
    cu_case *cs = calloc(1, sizeof *cs);
    cu_certification cert;
    cu_error err;
    cu_status st = load_prepared(path, NAN, 1, cs, &cert, &err);
    CHECK_INT(st, CU_OK);
    if (st != CU_OK || cert.n_scenes != 1 || !cs->uncert) {
        tst_fail(__FILE__, __LINE__, "setup: %s", err.message);
        cu_certification_free(&cert);
        cu_case_free(cs);
        free(cs);
        return;
    }
    CHECK_INT(cert.scenes[0].verdict, CU_VERDICT_PASS);
    cu_unc_result *r = calloc(1, sizeof *r);
    CHECK_INT(cu_uncert_run(&cert, cs->uncert, 1, r, &err), CU_OK);
    const cu_unc_scene *sc = &r->sc[0];
    CHECK_INT(sc->nominal, CU_VERDICT_PASS);
    CHECK_INT(sc->robust, CU_VERDICT_FAIL);
    CHECK_INT(cu_unc_combined(cert.overall, r), CU_VERDICT_FAIL);

    /* brute force: the scene fails above an edge slope (checked monotone on a coarse scan) */
    int fail_prev = 0, monotone = 1;
    for (int i = 0; i <= 8; i++) {
        double s = 0.9 + 0.2 * i / 8.0;
        int f = verdict_at_slope(&cert, s) != CU_VERDICT_PASS;
        monotone &= f >= fail_prev;
        fail_prev = f;
    }
    CHECK(monotone);
    double a = 0.9, b = 1.1;
    for (int it = 0; it < 14; it++) {
        double m = 0.5 * (a + b);
        if (verdict_at_slope(&cert, m) == CU_VERDICT_PASS)
            a = m;
        else
            b = m;
    }
    double truth = (1.1 - 0.5 * (a + b)) / 0.2;
    CHECK(truth > 0.05 && truth < 0.95);
    if (!(sc->pf_lo <= truth + 1.5e-4 && truth - 1.5e-4 <= sc->pf_hi))
        tst_fail(__FILE__, __LINE__, "P(fail) truth %.4f outside [%.4f, %.4f]", truth, sc->pf_lo, sc->pf_hi);
    /* the governing criterion's worst point is in the failing part of the range */
    CHECK(sc->governing >= 0);
    if (sc->governing >= 0)
        CHECK(sc->crit[sc->governing].worst_x[0] >= 0.5 * (a + b) - 1e-3);
    CHECK_INT(sc->prob, CU_VERDICT_FAIL); /* P(fail) ~ truth >> 1e-3 */
    cu_unc_result_free(r);
    free(r);
    cu_certification_free(&cert);
    cu_case_free(cs);
    free(cs);
}

TEST(uncert_results_identical_for_any_jobs)
{
    const char *path = write_case("jobs",
                                  "  uncertainty:\n    samples: 24\n    seed: 7\n    robust: {levels: 2, local_evaluations: 0}\n"
                                  "    parameters:\n"
                                  "      - {key: cushion.vents.discharge_coefficient, distribution: normal, mean: 0.6, "
                                  "sd: 0.03, provenance: assumed, reason: 'orifice tests of similar vents'}\n"
                                  "      - {key: impactor.mass, relative: true, distribution: uniform, min: 0.98, max: 1.02, "
                                  "provenance: assumed, reason: 'dummy mass tolerance'}\n",
                                  "restrict: {masses: [75 kg], positions: [centre, wall], impactors: [sphere]}");
    char d1[1200], d2[1200], buf[8192];
    snprintf(d1, sizeof d1, "%s/unc-j1", tst_tmpdir());
    snprintf(d2, sizeof d2, "%s/unc-j2", tst_tmpdir());
    int rc1 = tst_run(buf, sizeof buf, "'%s' certify '%s' --jobs 1 --out '%s'", tst_cushion_bin(), path, d1);
    CHECK(rc1 == 0 || rc1 == 1);
    CHECK(strstr(buf, "over the uncertainty") != NULL);
    int rc2 = tst_run(buf, sizeof buf, "'%s' certify '%s' --jobs 2 --out '%s'", tst_cushion_bin(), path, d2);
    CHECK_INT(rc2, rc1);
    CHECK_INT(tst_run(buf, sizeof buf, "cmp '%s/results.json' '%s/results.json'", d1, d2), 0);
    CHECK_INT(tst_run(buf, sizeof buf, "grep -c '\"robust_verdict\"' '%s/results.json'", d1), 0);
}

/* ---- calibrate -> certify ------------------------------------------------------------------ */

static int certify_verdicts(const char *case_path, cu_verdict *nominal, cu_verdict *robust, cu_verdict *prob,
                            int *n, scene_out *info)
{
    cu_case *cs = calloc(1, sizeof *cs);
    cu_certification cert;
    cu_error err;
    cu_status st = load_prepared(case_path, NAN, 2, cs, &cert, &err);
    cu_unc_result *r = calloc(1, sizeof *r);
    if (!st && cs->uncert)
        st = cu_uncert_run(&cert, cs->uncert, 2, r, &err);
    if (st)
        tst_fail(__FILE__, __LINE__, "%s: %s:%d: %s", case_path, err.file, err.line, err.message);
    *n = st ? 0 : (int)cert.n_scenes;
    for (int i = 0; i < *n && i < 8; i++) {
        nominal[i] = cert.scenes[i].verdict;
        robust[i] = cs->uncert ? r->sc[i].robust : cert.scenes[i].verdict;
        prob[i] = cs->uncert ? r->sc[i].prob : cert.scenes[i].verdict;
        if (info && cs->uncert)
            scene_out_of(&r->sc[i], cs->uncert, &info[i]);
    }
    cu_unc_result_free(r);
    free(r);
    cu_certification_free(&cert);
    cu_case_free(cs);
    free(cs);
    return st;
}

static void write_text_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

TEST(uncert_calibrate_then_certify_round_trip)
{
    /* The bundled demonstrator records are synthetic with a known exhaust scale of 1.4.  Calibrated
     * on them, a certification with `model:` must reach the verdicts of a certification of the true
     * cushion (vents' coefficient and leakage x 1.4), nominal and robust: good data decide.  With the
     * calibration's uncertainty inflated as a far noisier data set would leave it, no scene that
     * does not pass for the truth may pass (the safe side). */
    char cwd[900], dir[1200], buf[8192], path[1400], text[4096];
    if (!getcwd(cwd, sizeof cwd))
        return;
    snprintf(dir, sizeof dir, "%s/roundtrip", tst_tmpdir());
    int rc = tst_run(buf, sizeof buf, "'%s' calibrate cases/demonstrator/validation.yaml --out '%s'", tst_cushion_bin(),
                     dir);
    CHECK_INT(rc, 0);
    /* the true cushion: the nominal one with the generator's exhaust scale */
    snprintf(path, sizeof path, "%s/cases/demonstrator/cushion.yaml", cwd);
    CHECK(tst_read_text(path, text, sizeof text) > 0);
    CHECK(strstr(text, "vents:") != NULL);
    cu_cushion c;
    cu_ambient amb;
    cu_error err;
    CHECK_INT(cu_cushion_load(path, &c, &amb, &err), CU_OK);
    char true_cushion[1400];
    snprintf(true_cushion, sizeof true_cushion, "%s/true-cushion.yaml", dir);
    /* the same file with the two coefficients scaled: written from the loaded values */
    snprintf(buf, sizeof buf,
             "cushion:\n  name: true demonstrator\n  size: {width: %.17g m, length: %.17g m, height: %.17g m}\n"
             "  mass: %.17g kg\n  chambers:\n    - {name: upper, height: %.17g m, dead_volume: %.17g m^3}\n"
             "    - {name: lower, height: %.17g m, dead_volume: %.17g m^3}\n"
             "  bulkhead: {opening_area: %.17g m^2, discharge_coefficient: %.17g}\n"
             "  vents: {chamber: upper, count: %d, area: {min: %.17g m^2, max: %.17g m^2}, discharge_coefficient: "
             "%.17g}\n  leakage: {effective_area: %.17g m^2}\n"
             "  frame: {tube_diameter: %.17g m, pressure: %.17g Pa}\n  initial_overpressure: %.17g Pa\n"
             "  fabric_thickness: %.17g m\n  top_sheet: {funnel_slope: %.17g}\n",
             c.width_m, c.length_m, c.height_m, c.mass_kg, c.chamber[0].height_m, c.chamber[0].dead_volume_m3,
             c.chamber[1].height_m, c.chamber[1].dead_volume_m3, c.bulkhead_area_m2, c.bulkhead_cd, c.vent_count,
             c.vent_area_min_m2, c.vent_area_max_m2, c.vent_cd * 1.4, c.leakage_area_m2 * 1.4,
             c.frame_tube_diameter_m, c.frame_pressure_Pa, c.initial_overpressure_Pa, c.fabric_thickness_m,
             c.funnel_slope);
    CHECK(!c.has_inlet); /* the file above has no inlet valves */
    write_text_file(true_cushion, buf);
    /* rtol 1e-8, the default: at 1e-6, since the step cap no longer makes a loose tolerance as
     * accurate as a tight one (issue 14, 2 ms instead of 1 ms), the robust run's honest bars leave
     * a scene INCONCLUSIVE (m25-v5's 3 ms clip, say, is 8e-4 g off at 1e-6 with 2 ms steps, 3e-5 g
     * with 1 ms) */
    const char *common = "  standard: %s/standards/paper-demonstrator.yaml\n  vents: {opening: 50 %%}\n"
                         "  solver: {method: auto, rtol: 1e-8}\n"
                         "  restrict: {positions: [centre], impactors: [sphere], loads: [m5-v15, m25-v5, m15-v10]}\n";
    char tail[2048];
    snprintf(tail, sizeof tail, common, cwd);
    char c_true[1400], c_cal[1400], c_noisy[1400];
    snprintf(c_true, sizeof c_true, "%s/certify-true.yaml", dir);
    snprintf(buf, sizeof buf, "certify:\n  name: true\n  cushion: %s\n%s", true_cushion, tail);
    write_text_file(c_true, buf);
    snprintf(c_cal, sizeof c_cal, "%s/certify-cal.yaml", dir);
    snprintf(buf, sizeof buf,
             "certify:\n  name: calibrated\n  cushion: %s/cases/demonstrator/cushion.yaml\n  model: "
             "validation-calibrated.yaml\n%s  uncertainty:\n    samples: 60\n    robust: {levels: 5, "
             "local_evaluations: 4}\n    parameters: []\n",
             cwd, tail);
    /* an empty parameter list is refused; the calibration brings the parameters */
    char *pl = strstr(buf, "  uncertainty:");
    if (pl)
        *pl = '\0';
    write_text_file(c_cal, buf);

    cu_verdict tn[8], tr[8], tp[8], cn[8], cr[8], cp[8];
    int nt = 0, nc = 0;
    CHECK_INT(certify_verdicts(c_true, tn, tr, tp, &nt, NULL), CU_OK);
    CHECK_INT(certify_verdicts(c_cal, cn, cr, cp, &nc, NULL), CU_OK);
    CHECK_INT(nt, 3);
    CHECK_INT(nc, nt);
    int differs_from_uncalibrated = 0;
    for (int i = 0; i < nt && i < nc; i++) {
        CHECK_INT(cn[i], tn[i]);
        CHECK_INT(cr[i], tn[i]);
    }
    /* the calibration matters: the uncalibrated cushion (exhaust 1) decides some scene otherwise,
     * or at least is not identical in all (checked on the verdicts) */
    {
        char c_nom[1400];
        snprintf(c_nom, sizeof c_nom, "%s/certify-nominal.yaml", dir);
        snprintf(buf, sizeof buf, "certify:\n  name: nominal\n  cushion: %s/cases/demonstrator/cushion.yaml\n%s", cwd,
                 tail);
        write_text_file(c_nom, buf);
        cu_verdict un[8], ur[8], up[8];
        int nu = 0;
        CHECK_INT(certify_verdicts(c_nom, un, ur, up, &nu, NULL), CU_OK);
        for (int i = 0; i < nu && i < nt; i++)
            differs_from_uncalibrated += un[i] != tn[i];
    }
    if (!differs_from_uncalibrated)
        printf("  note: the uncalibrated cushion reaches the same verdicts on these scenes\n");

    /* noisy data: the same estimate with a standard error 300x larger (a data set far too noisy to
     * tell exhaust 1.0 from 1.4); written by editing the model file's error and covariance */
    snprintf(path, sizeof path, "%s/validation-calibrated.yaml", dir);
    static char model[1 << 16];
    CHECK(tst_read_text(path, model, sizeof model) > 0);
    char *se = strstr(model, "std_error: "), *cov = strstr(model, "covariance:\n    - [");
    CHECK(se && cov);
    if (!se || !cov)
        return;
    double s0 = atof(se + 11), v0 = atof(cov + 19);
    char noisy[1 << 16];
    int k = snprintf(noisy, sizeof noisy, "%.*s", (int)(se - model), model);
    char *se_end = strchr(se, ',');
    k += snprintf(noisy + k, sizeof noisy - k, "std_error: %.17g%.*s", 300 * s0, (int)(cov + 19 - se_end), se_end);
    char *cov_end = strchr(cov + 19, ']');
    k += snprintf(noisy + k, sizeof noisy - k, "%.17g%s", 9e4 * v0, cov_end);
    char noisy_path[1400];
    snprintf(noisy_path, sizeof noisy_path, "%s/noisy-calibrated.yaml", dir);
    write_text_file(noisy_path, noisy);
    snprintf(c_noisy, sizeof c_noisy, "%s/certify-noisy.yaml", dir);
    snprintf(buf, sizeof buf,
             "certify:\n  name: noisy\n  cushion: %s/cases/demonstrator/cushion.yaml\n  model: noisy-calibrated.yaml\n%s"
             "  uncertainty:\n    samples: 60\n    robust: {levels: 3, local_evaluations: 4}\n"
             "    parameters:\n      - {key: scene.ground.friction, distribution: uniform, min: 0.29, max: 0.31, "
             "provenance: assumed, reason: 'a second parameter for the grid'}\n",
             cwd, tail);
    write_text_file(c_noisy, buf);
    int nn = 0;
    scene_out info[8];
    CHECK_INT(certify_verdicts(c_noisy, cn, cr, cp, &nn, info), CU_OK);
    CHECK_INT(nn, nt);
    int open = 0;
    for (int i = 0; i < nn && i < nt; i++) {
        /* never a PASS the data cannot back: a scene that fails for the truth never passes */
        if (tn[i] != CU_VERDICT_PASS)
            CHECK(cr[i] != CU_VERDICT_PASS && cp[i] != CU_VERDICT_PASS);
        /* the calibrated exhaust scale is one value we do not know (epistemic): a robust FAIL must
         * be one over the whole box (every epistemic value tried fails, none passes), and where the
         * truth fails but the box also holds passing values the verdict is open, INCONCLUSIVE */
        if (cr[i] == CU_VERDICT_FAIL) {
            CHECK(info[i].epi_rule && !info[i].epi_pass);
            CHECK(info[i].nodes > 0 && info[i].nodes_failing == info[i].nodes);
        }
        if (tn[i] == CU_VERDICT_FAIL && cr[i] != CU_VERDICT_FAIL) {
            CHECK_INT(cr[i], CU_VERDICT_INCONCLUSIVE);
            CHECK(info[i].epi_rule && info[i].epi_pass && info[i].epi_fail);
            CHECK(strstr(info[i].reason, "cushion.exhaust_scale") != NULL);
            open++;
        }
    }
    if (open)
        printf("  note: %d scene(s) failing for the truth are INCONCLUSIVE over the noisy box\n", open);
}

/* ---- calibrate -> certify on records whose truth flips the verdict ---------------------------- */

/* A validation case of two drop tests of the SP 16 cushion (sphere r 0.3 m, vents half open) and
 * its records synthesized from the cushion with the given funnel slope and force noise (N, sd). */
static int synth_sp16_records(const char *dir, double slope, double force_noise_N, unsigned long seed)
{
    char cwd[900], path[1300];
    if (!getcwd(cwd, sizeof cwd))
        return -1;
    snprintf(path, sizeof path, "%s/validation.yaml", dir);
    char text[2048];
    snprintf(text, sizeof text,
             "validation:\n  cushion: %s/tests/data/sp16-geometric/cushion.yaml\n  solver: {rtol: 1e-7}\n  filter: {cfc: 60}\n"
             "  columns: {ground_force: F_plate, acceleration: a_imp}\n  tests:\n"
             "    - {name: a, data: a.csv, impactor: {shape: sphere, mass: 75 kg, radius: 0.3 m},\n"
             "       impact_velocity: 9 m/s, vents: {opening: 0.5}}\n"
             "    - {name: b, data: b.csv, impactor: {shape: sphere, mass: 150 kg, radius: 0.3 m},\n"
             "       impact_velocity: 12 m/s, vents: {opening: 0.5}}\n",
             cwd);
    write_text_file(path, text);
    cu_validation vc;
    cu_error err;
    if (cu_validation_load(path, &vc, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "%s: %s", path, err.message);
        return -1;
    }
    cu_cushion truth;
    cu_cal_param p = CU_CAL_FUNNEL;
    cu_cal_apply(&vc.cushion, &p, &slope, 1, &truth);
    cu_dt_synth_opts o;
    cu_dt_synth_opts_default(&o);
    o.noise_sd[CU_DT_GROUND_FORCE] = force_noise_N;
    int rc = 0;
    for (size_t i = 0; i < vc.n_tests && !rc; i++) {
        o.seed = seed + i;
        if (cu_droptest_synthesize(&vc, i, &truth, &o, "SYNTHETIC test data (test_uncert.c)", NULL, &err) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "synthesize: %s", err.message);
            rc = -1;
        }
    }
    cu_validation_free(&vc);
    return rc;
}

/* The SP 16 150 kg wall scene (about 1 cm of clearance at slope 1) certified in dir: with the
 * calibrated model when model is set, else with the cushion file at the given slope. */
static int certify_wall(const char *dir, const char *name, int model, double slope, cu_verdict *nom,
                        cu_verdict *rob, cu_verdict *prob, scene_out *info)
{
    char cwd[900], path[1400], text[4096];
    if (!getcwd(cwd, sizeof cwd))
        return -1;
    snprintf(path, sizeof path, "%s/%s.yaml", dir, name);
    /* a narrow second parameter keeps the uncertainty study small (levels, samples): the model's
     * own parameter is the one that matters */
    snprintf(text, sizeof text,
             "certify:\n  name: %s\n  cushion: %s/tests/data/sp16-geometric/cushion.yaml\n%s"
             "  standard: %s/standards/din14151-3.yaml\n  vents: {area: 0.5 m^2}\n"
             "  solver: {method: auto, rtol: 1e-6}\n"
             "  restrict: {masses: [150 kg], positions: [wall], impactors: [sphere]}\n%s",
             name, cwd, model ? "  model: validation-calibrated.yaml\n" : "", cwd,
             model ? "  uncertainty:\n    samples: 40\n    robust: {levels: 3, local_evaluations: 4}\n"
                     "    parameters:\n      - {key: cushion.bulkhead.discharge_coefficient, distribution: uniform, "
                     "min: 0.5999, max: 0.6001, provenance: assumed, reason: 'a second parameter for the grid'}\n"
                   : "");
    write_text_file(path, text);
    cu_case *cs = calloc(1, sizeof *cs);
    cu_certification cert;
    cu_error err;
    /* without the model: the truth, the cushion the records were made with */
    cu_status st = load_prepared(path, model ? NAN : slope, 1, cs, &cert, &err);
    cu_unc_result *r = calloc(1, sizeof *r);
    if (!st && cs->uncert)
        st = cu_uncert_run(&cert, cs->uncert, 2, r, &err);
    if (st || cert.n_scenes != 1) {
        tst_fail(__FILE__, __LINE__, "%s: %s:%d: %s", path, err.file, err.line, err.message);
    } else {
        *nom = cert.scenes[0].verdict;
        *rob = cs->uncert ? r->sc[0].robust : *nom;
        *prob = cs->uncert ? r->sc[0].prob : *nom;
        if (info && cs->uncert)
            scene_out_of(&r->sc[0], cs->uncert, info);
    }
    cu_unc_result_free(r);
    free(r);
    cu_certification_free(&cert);
    cu_case_free(cs);
    free(cs);
    return st ? -1 : 0;
}

/* The calibrated funnel slope and its standard error from the model file cushion calibrate wrote. */
static int calibrated_slope(const char *dir, double *value, double *se)
{
    char path[1400];
    snprintf(path, sizeof path, "%s/validation-calibrated.yaml", dir);
    cu_calibrated *cal = calloc(1, sizeof *cal);
    cu_error err;
    int ok = cal && cu_calibrated_load(path, cal, &err) == CU_OK && cal->n == 1 && cal->param[0] == CU_CAL_FUNNEL;
    if (ok) {
        *value = cal->value[0];
        *se = cal->std_error[0];
    }
    if (cal)
        cu_calibrated_free(cal);
    free(cal);
    return ok ? 0 : -1;
}

TEST(uncert_calibration_flips_the_verdict_to_the_truths)
{
    /* Records made by the model at funnel slope 1.2: the wall scene fails there (the body reaches
     * the ground; it passes at the default slope 1).  Calibrated on them, certify with the model
     * must give the truth's verdict, not the default model's. */
    char dir[1200], buf[8192];
    snprintf(dir, sizeof dir, "%s/flip", tst_tmpdir());
    CHECK_INT(tst_run(buf, sizeof buf, "mkdir -p '%s'", dir), 0);
    if (synth_sp16_records(dir, 1.2, 30.0, 11))
        return;
    int rc = tst_run(buf, sizeof buf, "'%s' calibrate '%s/validation.yaml' --fit funnel_slope --out '%s'",
                     tst_cushion_bin(), dir, dir);
    CHECK_INT(rc, 0);
    if (rc)
        return;
    double v, se;
    CHECK_INT(calibrated_slope(dir, &v, &se), 0);
    if (!(fabs(v - 1.2) < 0.03 && se > 0 && se < 0.01))
        tst_fail(__FILE__, __LINE__, "calibrated slope %.5g +- %.3g, truth 1.2", v, se);
    cu_verdict dn, dr, dp, tn, tr, tp, cn, cr, cp;
    scene_out info;
    if (certify_wall(dir, "default", 0, 1.0, &dn, &dr, &dp, NULL) ||
        certify_wall(dir, "truth", 0, 1.2, &tn, &tr, &tp, NULL) ||
        certify_wall(dir, "calibrated", 1, NAN, &cn, &cr, &cp, &info))
        return;
    CHECK_INT(dn, CU_VERDICT_PASS);
    CHECK_INT(tn, CU_VERDICT_FAIL);   /* the verdict flips with the parameter ... */
    CHECK_INT(cn, tn);                /* ... and the calibrated model finds the truth's */
    CHECK_INT(cr, CU_VERDICT_FAIL);
    CHECK(cp != CU_VERDICT_PASS);
    /* the calibrated slope is epistemic, so that FAIL is the epistemic rule's: good data put the
     * whole box (1.2 +- a few hundredths) on the failing side */
    CHECK(info.epi_rule);
    CHECK(!info.epi_pass);
    CHECK(info.nodes == 3 && info.nodes_failing == 3);
}

TEST(uncert_uninformative_records_leave_the_verdict_open)
{
    /* Records of the default cushion (slope 1: the wall scene passes, by about a centimetre)
     * drowned in 12 kN of force noise: the fitted slope still passes the scene, but its interval
     * is several times the informative one (flip test: below 0.01) and reaches slopes that fail.
     * The certification with that model must not PASS: the nominal verdict does, the robust one
     * over the calibrated box and the probabilistic one may not. */
    char dir[1200], buf[8192];
    snprintf(dir, sizeof dir, "%s/noisy", tst_tmpdir());
    CHECK_INT(tst_run(buf, sizeof buf, "mkdir -p '%s'", dir), 0);
    if (synth_sp16_records(dir, 1.0, 12000.0, 41))
        return;
    int rc = tst_run(buf, sizeof buf, "'%s' calibrate '%s/validation.yaml' --fit funnel_slope --out '%s'",
                     tst_cushion_bin(), dir, dir);
    CHECK_INT(rc, 0);
    if (rc)
        return;
    double v, se;
    CHECK_INT(calibrated_slope(dir, &v, &se), 0);
    if (!(se > 0.015))
        tst_fail(__FILE__, __LINE__, "noisy records: slope %.5g +- %.3g is not a wide interval", v, se);
    cu_verdict cn, cr, cp;
    scene_out info;
    if (certify_wall(dir, "calibrated", 1, NAN, &cn, &cr, &cp, &info))
        return;
    CHECK_INT(cn, CU_VERDICT_PASS); /* at the fitted value */
    /* over what the data allow: the slope is one value we do not know (epistemic, the joint
     * estimate), its box holds slopes that pass and slopes that fail, so the data cannot decide --
     * INCONCLUSIVE, not FAIL (docs/uncertainty.md, "Robust verdict") */
    CHECK_INT(cr, CU_VERDICT_INCONCLUSIVE);
    CHECK(cp != CU_VERDICT_PASS);
    /* ... and for that reason, not another (an inconclusive point, say): the epistemic rule decided,
     * the reason names the slope, and a steeper slope fails where a flatter one passes */
    CHECK(info.epi_rule);
    CHECK(info.epi_pass && info.epi_fail);
    CHECK(strstr(info.reason, "epistemic cushion.top_sheet.funnel_slope fails at") != NULL);
    CHECK(strstr(info.reason, "the data cannot decide") != NULL);
    CHECK(info.slope >= 0); /* the calibrated slope follows the block's parameter */
    if (info.slope >= 0 && !(info.fail_x[info.slope] > info.pass_x[info.slope]))
        tst_fail(__FILE__, __LINE__, "fails at slope %.4g, passes at %.4g: expected the steeper one to fail",
                 info.fail_x[info.slope], info.pass_x[info.slope]);
    CHECK(info.nodes_failing >= 1 && info.nodes_failing < info.nodes);
    printf("  note: slope %.4g +- %.3g; probabilistic %s; robust: %s\n", v, se, cu_verdict_name(cp), info.reason);
}

/* ---- nature: epistemic or variable ---------------------------------------------------------- */

/* The SP 16 150 kg wall scene with the funnel slope uncertain on [lo, hi] (its nature as given,
 * the cushion file's nominal slope the box's middle, so that the nominal lies in it) and a second
 * parameter: extra (a block line) or a negligible variable one.  Cheap: one scene, 16 samples. */
static int slope_case(const char *name, double lo, double hi, const char *nature, const char *extra, cu_verdict *nom,
                      cu_verdict *rob, scene_out *info)
{
    char cwd[900], cushion[1400], path[1400], text[4096], buf[8192];
    if (!getcwd(cwd, sizeof cwd))
        return -1;
    snprintf(cushion, sizeof cushion, "%s/epi-%s-cushion.yaml", tst_tmpdir(), name);
    /* the pinned cushion with another nominal slope: the same file otherwise */
    if (tst_run(buf, sizeof buf,
                "sed 's/top_sheet: {funnel_slope: 1}/top_sheet: {funnel_slope: %.9g}/' "
                "'%s/tests/data/sp16-geometric/cushion.yaml' > '%s' && grep -q 'funnel_slope: %.9g}' '%s'",
                0.5 * (lo + hi), cwd, cushion, 0.5 * (lo + hi), cushion)) {
        tst_fail(__FILE__, __LINE__, "cannot write %s: %s", cushion, buf);
        return -1;
    }
    snprintf(path, sizeof path, "%s/epi-%s.yaml", tst_tmpdir(), name);
    snprintf(text, sizeof text,
             "certify:\n  name: %s\n  cushion: %s\n  standard: %s/standards/din14151-3.yaml\n  vents: {area: 0.5 m^2}\n"
             "  solver: {method: auto, rtol: 1e-6}\n"
             "  restrict: {masses: [150 kg], positions: [wall], impactors: [sphere]}\n"
             "  uncertainty:\n    samples: 16\n    robust: {levels: 3, local_evaluations: 8}\n    parameters:\n"
             "      - {key: cushion.top_sheet.funnel_slope, distribution: uniform, min: %.9g, max: %.9g, nature: %s, "
             "provenance: assumed, reason: 'synthetic: the edge of the scene is known'}\n%s",
             name, cushion, cwd, lo, hi, nature,
             extra ? extra
                   : "      - {key: cushion.bulkhead.discharge_coefficient, distribution: uniform, min: 0.5999, "
                     "max: 0.6001, nature: variable, provenance: assumed, reason: 'a variable second parameter'}\n");
    write_text_file(path, text);
    cu_verdict p[8];
    int n = 0;
    if (certify_verdicts(path, nom, rob, p, &n, info) || n != 1) {
        tst_fail(__FILE__, __LINE__, "%s: %d scenes", path, n);
        return -1;
    }
    return 0;
}

TEST(uncert_epistemic_box_across_the_edge_is_inconclusive)
{
    /* Truth under control: the scene passes below an edge slope and fails above it (the geometric
     * SP 16 cushion, 150 kg at the wall; monotone, checked in
     * uncert_nominal_pass_robust_fail_and_pf_against_a_scan).  The edge found by bisection, then:
     *   box across the edge, epistemic       -> INCONCLUSIVE (values that pass and values that fail)
     *   the same box, variable               -> FAIL (every value occurs; one fails)
     *   box wholly above the edge, epistemic -> FAIL (every value fails)
     *   box wholly below the edge, epistemic -> PASS
     *   below the edge, epistemic, with a variable jumper mass reaching a failing weight -> FAIL:
     *     the variable parameter's failing values are met whatever the slope is. */
    const char *path = write_case("edge", "", "restrict: {masses: [150 kg], positions: [wall], impactors: [sphere]}");
    cu_case *cs = calloc(1, sizeof *cs);
    cu_certification cert;
    cu_error err;
    cu_status st = load_prepared(path, NAN, 0, cs, &cert, &err);
    CHECK_INT(st, CU_OK);
    if (st || cert.n_scenes != 1) {
        cu_certification_free(&cert);
        cu_case_free(cs);
        free(cs);
        return;
    }
    double a = 0.9, b = 1.1;
    CHECK_INT(verdict_at_slope(&cert, a), CU_VERDICT_PASS);
    CHECK_INT(verdict_at_slope(&cert, b), CU_VERDICT_FAIL);
    for (int it = 0; it < 12; it++) {
        double m = 0.5 * (a + b);
        if (verdict_at_slope(&cert, m) == CU_VERDICT_PASS)
            a = m;
        else
            b = m;
    }
    double edge = 0.5 * (a + b);
    cu_certification_free(&cert);
    cu_case_free(cs);
    free(cs);
    /* the cases' boxes stay 0.02 (~40 bisection widths) off the edge: clear of the doubtful band
     * where the error bar decides */

    cu_verdict nom, rob;
    scene_out info;
    /* across, epistemic */
    if (!slope_case("across-epi", edge - 0.06, edge + 0.06, "epistemic", NULL, &nom, &rob, &info)) {
        CHECK_INT(rob, CU_VERDICT_INCONCLUSIVE);
        CHECK(info.epi_rule && info.epi_pass && info.epi_fail);
        CHECK(strstr(info.reason, "epistemic cushion.top_sheet.funnel_slope fails at") != NULL);
        if (!(info.pass_x[0] < edge && info.fail_x[0] > edge))
            tst_fail(__FILE__, __LINE__, "edge %.4f: passes at %.4f, fails at %.4f", edge, info.pass_x[0],
                     info.fail_x[0]);
        CHECK(info.nodes == 3 && info.nodes_failing >= 1 && info.nodes_failing < 3);
    }
    /* across, variable: the strict rule */
    if (!slope_case("across-var", edge - 0.06, edge + 0.06, "variable", NULL, &nom, &rob, &info)) {
        CHECK_INT(rob, CU_VERDICT_FAIL);
        CHECK(!info.epi_rule);
        CHECK(strstr(info.reason, "a FAIL needs one") != NULL);
    }
    /* above the edge, epistemic: fails for every value */
    if (!slope_case("above-epi", edge + 0.02, edge + 0.1, "epistemic", NULL, &nom, &rob, &info)) {
        CHECK_INT(nom, CU_VERDICT_FAIL);
        CHECK_INT(rob, CU_VERDICT_FAIL);
        CHECK(info.epi_rule && !info.epi_pass);
        CHECK(info.nodes == 3 && info.nodes_failing == 3);
        CHECK(strstr(info.reason, "fails for every value of the epistemic cushion.top_sheet.funnel_slope") != NULL);
    }
    /* below the edge, epistemic: passes */
    if (!slope_case("below-epi", edge - 0.1, edge - 0.02, "epistemic", NULL, &nom, &rob, &info)) {
        CHECK_INT(nom, CU_VERDICT_PASS);
        CHECK_INT(rob, CU_VERDICT_PASS);
        CHECK(!info.epi_rule);
    }
    /* below the edge, epistemic, but a variable jumper mass up to 1.5 x 150 kg: at every slope some
     * jumper fails (at 1.3 x the slope edge - 0.1 still passes: the heavy end must reach the
     * ground for every slope), and the local search over the slope (the mass held at its worst)
     * finds no pass */
    if (!slope_case("below-epi-heavy", edge - 0.05, edge - 0.02, "epistemic",
                    "      - {key: impactor.mass, relative: true, distribution: uniform, min: 0.95, max: 1.5, "
                    "nature: variable, provenance: assumed, reason: 'a jumper heavier than the standard'}\n",
                    &nom, &rob, &info)) {
        CHECK_INT(rob, CU_VERDICT_FAIL);
        if (rob != CU_VERDICT_FAIL)
            tst_fail(__FILE__, __LINE__, "robust reason: %s", info.reason);
        CHECK(info.epi_rule && !info.epi_pass);
        CHECK(info.nodes == 3 && info.nodes_failing == 3);
    }
}

TEST(uncert_bad_nature_is_an_input_error_with_position)
{
    /* in the loader: the position of the value and what was expected */
    cu_uncert *u = calloc(1, sizeof *u);
    cu_error err;
    cu_error_clear(&err);
    const char *y = "uncertainty:\n  parameters:\n"
                    "    - {key: cushion.top_sheet.funnel_slope, distribution: uniform, min: 0.9, max: 1.1,\n"
                    "       nature: unknowable, provenance: assumed, reason: r}\n";
    CHECK_INT(load_block(y, u, &err), CU_EINPUT);
    CHECK_INT(err.line, 4);
    CHECK_INT(err.column, 16);
    CHECK(strstr(err.message, "expected epistemic") != NULL && strstr(err.message, "or variable") != NULL);
    CHECK(strstr(err.message, "unknowable") != NULL);
    /* the two values, and the default */
    const char *ok = "uncertainty:\n  parameters:\n"
                     "    - {key: cushion.top_sheet.funnel_slope, distribution: uniform, min: 0.9, max: 1.1, "
                     "nature: epistemic, provenance: assumed, reason: r}\n"
                     "    - {key: cushion.vents.discharge_coefficient, distribution: uniform, min: 0.5, max: 0.7, "
                     "nature: variable, provenance: assumed, reason: r}\n"
                     "    - {key: scene.ground.friction, distribution: uniform, min: 0.2, max: 0.4, "
                     "provenance: assumed, reason: r}\n";
    CHECK_INT(load_block(ok, u, &err), CU_OK);
    CHECK(u->n == 3 && u->p[0].epistemic == 1 && u->p[1].epistemic == 0 && u->p[2].epistemic == 0);
    free(u);

    /* from the command line: exit status 2, file:line:column: field '...nature': */
    const char *path = write_case("bad-nature",
                                  "  uncertainty:\n    parameters:\n"
                                  "      - {key: cushion.top_sheet.funnel_slope, distribution: uniform, min: 0.9, "
                                  "max: 1.1, nature: sometimes, provenance: assumed, reason: r}\n",
                                  "restrict: {masses: [150 kg], positions: [wall], impactors: [sphere]}");
    char buf[8192], want[1400], out[1200];
    snprintf(out, sizeof out, "%s/bad-nature-out", tst_tmpdir());
    int rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s' 2>&1 >/dev/null", tst_cushion_bin(), path, out);
    CHECK_INT(rc, 2);
    /* the block is the case file's lines 8-10 (write_case); the value on line 10 */
    snprintf(want, sizeof want, "%s:10:", path);
    if (!strstr(buf, want))
        tst_fail(__FILE__, __LINE__, "no '%s' in: %s", want, buf);
    CHECK(strstr(buf, "nature': expected epistemic") != NULL);
    CHECK(strstr(buf, "sometimes") != NULL);
    CHECK(access(out, F_OK) != 0);
}

TEST(uncert_calibrated_parameters_nature_from_the_model_file)
{
    /* What model_ref.c builds from a calibration: the joint estimate of a parameter whose tests
     * agree is one value we do not know (epistemic); a parameter whose tests disagree beyond their
     * noise (calibrate --per-record, tests_disagree) carries the model form's spread, which each
     * scene may meet: variable. */
    cu_calibrated *cal = calloc(1, sizeof *cal);
    cu_uncert *u = calloc(1, sizeof *u);
    cu_error err;
    cu_error_clear(&err);
    snprintf(cal->case_name, sizeof cal->case_name, "synthetic");
    cal->n = 2;
    cal->n_data = 2;
    cal->identifiable = 1;
    cal->param[0] = CU_CAL_FUNNEL;
    cal->value[0] = 1.2, cal->std_error[0] = 0.01, cal->lower[0] = 0.5, cal->upper[0] = 2.0;
    cal->param[1] = CU_CAL_VENT_CD;
    cal->value[1] = 0.6, cal->std_error[1] = 0.02, cal->lower[1] = 0.1, cal->upper[1] = 1.0;
    cal->corr[0][0] = cal->corr[1][1] = 1.0;
    cal->corr[0][1] = cal->corr[1][0] = 0.3;
    cu_ynode none;
    memset(&none, 0, sizeof none);
    /* without tests_disagree: both epistemic, normal, correlated */
    cu_uncert_defaults(u);
    CHECK_INT(cu_model_ref_add_uncert(&none, cal, u, &err), CU_OK);
    CHECK_INT(u->n, 2);
    CHECK(u->p[0].epistemic == 1 && u->p[1].epistemic == 1);
    CHECK(u->p[0].dist == CU_DIST_NORMAL && u->p[1].dist == CU_DIST_NORMAL);
    /* the slope's tests disagree: variable, uniform on the hull; the other stays epistemic */
    cal->tests_disagree[0] = 1;
    cal->hull_low[0] = 1.1, cal->hull_high[0] = 1.3;
    cu_uncert_defaults(u);
    CHECK_INT(cu_model_ref_add_uncert(&none, cal, u, &err), CU_OK);
    CHECK_INT(u->n, 2);
    CHECK(u->p[0].epistemic == 0 && u->p[0].dist == CU_DIST_UNIFORM);
    CHECK(u->p[1].epistemic == 1 && u->p[1].dist == CU_DIST_NORMAL);
    CHECK(!strcmp(cu_uparam_nature_name(u->p[0].epistemic), "variable"));
    CHECK(!strcmp(cu_uparam_nature_name(u->p[1].epistemic), "epistemic"));
    free(u);
    free(cal);
}

TEST(uncert_epistemic_results_identical_for_any_jobs)
{
    /* The epistemic rule's whole grid and its local search run inside a scene's task, so the
     * results stay byte-identical for any --jobs; two scenes, one of which the rule decides (the
     * 150 kg sphere at the wall passes below a slope of about 1.01 and fails above). */
    const char *path = write_case("jobs-epi",
                                  "  uncertainty:\n    samples: 16\n    seed: 3\n    robust: {levels: 3, local_evaluations: 4}\n"
                                  "    parameters:\n"
                                  "      - {key: cushion.top_sheet.funnel_slope, distribution: uniform, min: 0.95, max: 1.07, "
                                  "nature: epistemic, provenance: assumed, reason: 'across the edge'}\n"
                                  "      - {key: cushion.leakage.effective_area, distribution: uniform, min: 0.0099 m^2, "
                                  "max: 0.0101 m^2, nature: variable, provenance: assumed, reason: 'a variable one'}\n",
                                  "restrict: {masses: [150 kg], positions: [wall], impactors: [sphere, plate]}");
    char d1[1200], d2[1200], buf[8192];
    snprintf(d1, sizeof d1, "%s/unc-epi-j1", tst_tmpdir());
    snprintf(d2, sizeof d2, "%s/unc-epi-j2", tst_tmpdir());
    int rc1 = tst_run(buf, sizeof buf, "'%s' certify '%s' --jobs 1 --out '%s'", tst_cushion_bin(), path, d1);
    CHECK_INT(rc1, 1); /* not PASS over the uncertainty */
    CHECK(strstr(buf, "robust INCONCLUSIVE for 150kg-16m-wall-sphere: the epistemic cushion.top_sheet.funnel_slope") !=
          NULL);
    int rc2 = tst_run(buf, sizeof buf, "'%s' certify '%s' --jobs 2 --out '%s'", tst_cushion_bin(), path, d2);
    CHECK_INT(rc2, rc1);
    CHECK_INT(tst_run(buf, sizeof buf, "cmp '%s/results.json' '%s/results.json'", d1, d2), 0);
    CHECK_INT(tst_run(buf, sizeof buf, "grep -q '\"robust_epistemic_rule\": true' '%s/results.json'", d1), 0);
    CHECK_INT(tst_run(buf, sizeof buf, "grep -q '\"nature\": \"epistemic\"' '%s/results.json'", d1), 0);
}
