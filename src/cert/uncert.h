/* uncert.h -- what we do not know: uncertain model and scene parameters, their distributions,
 * and the statistics that turn samples of a verdict into honest statements (docs/uncertainty.md).
 *
 * A case file's `uncertainty:` block names parameters by the keys of the cushion, ambient and
 * scene files (`cushion.top_sheet.funnel_slope`, `cushion.vents.discharge_coefficient`,
 * `scene.ground.friction`, `impactor.mass`, ...; the list is cu_uparam_key()).  Each has a
 * distribution (uniform, normal, lognormal; normal and lognormal optionally truncated to
 * [min, max]), a provenance (measured, calibrated, assumed) with a reason, and may be correlated
 * with others through a Gaussian copula (the correlation is that of the underlying normal
 * scores), and a nature: `variable` (every value in the box occurs and must be safe; the default)
 * or `epistemic` (one fixed value we do not know; the robust verdict is then INCONCLUSIVE, not
 * FAIL, when the box holds values that pass and values that fail).  A parameter whose value differs between the scenes of a matrix (the jumper's mass,
 * the impact speed) is `relative: true`: its distribution is that of a factor on each scene's
 * own value (nominal 1).  Everything is SI inside.
 *
 * This file holds the data model, the loader and the pure statistics (inverse CDFs, sampling,
 * Clopper-Pearson bounds, first-order Sobol indices by binning); uncert_run.c runs the scenes.
 */
#ifndef CU_UNCERT_H
#define CU_UNCERT_H

#include <stddef.h>
#include <stdint.h>

#include "config.h"
#include "error.h"
#include "yamlio.h"

#define CU_UNC_MAX_PARAMS 12

typedef enum { CU_DIST_UNIFORM = 0, CU_DIST_NORMAL, CU_DIST_LOGNORMAL } cu_dist_kind;
typedef enum { CU_UPROV_MEASURED = 0, CU_UPROV_CALIBRATED, CU_UPROV_ASSUMED } cu_uprov;

const char *cu_dist_kind_name(cu_dist_kind k);
const char *cu_uprov_name(cu_uprov p);
/* "epistemic" or "variable" (the `nature:` key and the results' "nature"). */
const char *cu_uparam_nature_name(int epistemic);

/* The robust rule's local search budget per criterion unless the block says otherwise. */
#define CU_UNC_LOCAL_EVALS_DEFAULT 24

typedef struct {
    char key[96];           /* as written: "cushion.top_sheet.funnel_slope" */
    int slot;               /* index into the registry (uncert.c) */
    char unit[16];          /* SI unit of the values, for reports ("" dimensionless) */
    cu_dist_kind dist;
    double a, b;            /* uniform: min, max; normal: mean, sd; lognormal: mu, sigma of ln X */
    double mean, sd;        /* as given (normal, lognormal), for reports */
    double lo, hi;          /* truncation/support (-inf/inf when none); uniform: = a, b */
    int lo_given, hi_given; /* min/max written in the file (a physical bound of the key is not) */
    double nominal;         /* the value of the nominal case (cushion/scene file) */
    int relative;           /* the value is a factor on each scene's own value (nominal 1) */
    /* `nature:` -- what the box means for the robust verdict (docs/uncertainty.md, "Robust verdict"):
     * 0 variable (aleatory: every value in the box occurs -- friction on the day, manufacturing spread
     * -- and each must be safe), 1 epistemic (one fixed value we do not know, e.g. a calibration's
     * estimate: the box is where the truth lies, and a box that partly passes and partly fails
     * cannot decide).  Default variable in the block; model_ref.c sets it for calibrated ones. */
    int epistemic;
    cu_uprov prov;
    char reason[256];
    int line, column;       /* in the case file */
} cu_uparam;

typedef struct {
    int n;
    cu_uparam p[CU_UNC_MAX_PARAMS];
    double corr[CU_UNC_MAX_PARAMS][CU_UNC_MAX_PARAMS]; /* of the normal scores; identity when none */
    double chol[CU_UNC_MAX_PARAMS][CU_UNC_MAX_PARAMS]; /* lower Cholesky factor of corr */
    int correlated;
    /* the verdict rules */
    double target_pf;        /* probabilistic PASS: upper confidence bound of P(fail) below this */
    double confidence;       /* of the Clopper-Pearson bounds, e.g. 0.95 */
    long samples;            /* Monte Carlo samples per scene */
    uint64_t seed;
    int robust_levels;       /* grid levels per parameter (>= 2) */
    int robust_local_evals;  /* NLopt evaluations of the local search per criterion (0: grid only;
                              * default CU_UNC_LOCAL_EVALS_DEFAULT) */
    double robust_tail;      /* unbounded parameters: the robust box is [q(tail/2), q(1 - tail/2)] */
    char path[CU_PATH_MAX];  /* the case file */
    int line, column;
} cu_uncert;

/* Load an `uncertainty:` mapping.  base is the scene whose values are the nominal ones (for the
 * report and for checking that the nominal lies in the support).  CU_EINPUT with position. */
cu_status cu_uncert_load(const cu_ynode *node, const cu_scene *base, cu_uncert *u, cu_error *err);

/* Defaults of the verdict rules (no parameters): what an `uncertainty:` block without those keys
 * means, and the start of a block made from a calibration alone. */
void cu_uncert_defaults(cu_uncert *u);

/* Add a normal parameter (truncated to [lo, hi]) from a calibration: mean = the fitted value,
 * sd = its standard error; cushion.exhaust_scale is a factor on the scene as it is (its mean is
 * then the factor relative to the fitted cushion).  epistemic: the parameter's nature (1: one
 * fixed value we do not know, 0: variable), which the caller knows from what the calibration
 * says.  Then cu_uncert_set_correlation for each pair and cu_uncert_finish to factor the
 * correlation matrix. */
cu_status cu_uncert_add_normal(cu_uncert *u, const char *key, double mean, double sd, double lo, double hi,
                               int epistemic, cu_uprov prov, const char *reason, cu_error *err);
/* Add a uniform parameter on [lo, hi] from a calibration whose tests disagree (calibrate
 * --per-record: the hull of the intervals is what is known, with no distribution inside it). */
cu_status cu_uncert_add_uniform(cu_uncert *u, const char *key, double lo, double hi, double nominal, int epistemic,
                                cu_uprov prov, const char *reason, cu_error *err);
cu_status cu_uncert_set_correlation(cu_uncert *u, int i, int j, double rho, cu_error *err);
cu_status cu_uncert_finish(cu_uncert *u, cu_error *err);

/* The i-th key that can be uncertain; NULL past the last. */
const char *cu_uparam_key(size_t i);

/* Set parameter p of scene s to x (SI): the value itself, or for a relative parameter x times
 * the value the scene had (s holds the nominal scene on entry). */
void cu_uparam_apply(const cu_uparam *p, cu_scene *s, double x);
/* The value parameter p has in scene s. */
double cu_uparam_get(const cu_uparam *p, const cu_scene *s);

/* The p-quantile of the parameter's (truncated) distribution, 0 <= q <= 1. */
double cu_uparam_quantile(const cu_uparam *p, double q);

/* The robust box of one parameter: a side written in the file (min, max) is the box's; an open
 * side (or one bounded only by the key's physical range) is the tail quantile. */
void cu_uparam_box(const cu_uncert *u, int i, double *lo, double *hi);
/* Point g (0 .. robust_levels^n - 1) of the robust grid over the box: parameter i at level
 * (g / L^i) mod L of L = robust_levels evenly spaced ones, the top level the box's end exactly. */
void cu_uncert_grid_point(const cu_uncert *u, long g, double *x);
/* An upper bound of the probability mass outside the robust box (union bound over parameters). */
double cu_uncert_outside_box(const cu_uncert *u);

/* Sample k of the seeded stream: x[n] (SI).  Deterministic in (seed, k): the samples do not
 * depend on the order or thread in which they are drawn. */
void cu_uncert_sample(const cu_uncert *u, uint64_t k, double *x);

/* Clopper-Pearson bounds for k failures in n trials at two-sided confidence c: lo <= p <= hi
 * with probability >= c (exact, conservative). */
void cu_clopper_pearson(long k, long n, double c, double *lo, double *hi);

/* First-order Sobol index of x for y by binning (n samples, equal-count bins of about sqrt(n)):
 * Var(E[y|x]) / Var(y), with the within-bin sampling bias subtracted; NaN when Var(y) = 0 or
 * n < 16.  work: 2 n doubles. */
double cu_sobol_first_order(const double *x, const double *y, size_t n, double *work);

#endif
