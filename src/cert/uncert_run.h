/* uncert_run.h -- verdicts over what we do not know (docs/uncertainty.md).
 *
 * For every scene of a prepared and run certification (certify.h) and an uncertainty block
 * (uncert.h), three statements:
 *   robust         the worst case of every deciding criterion over the parameter box, searched
 *                  as adapt searches its (m, v) box: a full grid of `levels` per parameter, then
 *                  a bounded local minimisation of the criterion's reserve (NLopt) from the grid's
 *                  worst point.  PASS only when every evaluated point passes; FAIL when one fails
 *                  and no parameter is epistemic; INCONCLUSIVE otherwise.  With epistemic
 *                  parameters (one fixed value we do not know) a failing point is a FAIL only when
 *                  the scene fails at every epistemic grid node (for some node of the variable
 *                  ones) and a local search over the epistemic parameters from the most favourable
 *                  node finds no passing point, else INCONCLUSIVE (the box holds values that pass
 *                  and values that fail: the data cannot decide).  A Monte Carlo sample inside the
 *                  box that does not pass overrules a robust PASS (the sampler that finds the worse
 *                  case wins).  Without epistemic parameters the search stops at the first failing
 *                  point (a FAIL needs one); with them the whole grid is evaluated.  The nominal
 *                  point is the certification's own run when the block's nominal values are the
 *                  scene's.
 *   probabilistic  P(the scene does not pass) by plain Monte Carlo over the distributions, with
 *                  an exact Clopper-Pearson interval; a sample that is INCONCLUSIVE counts as a
 *                  failure.  When the robust verdict is PASS the mass outside the box bounds
 *                  P(fail) too, and the smaller upper bound is used.  PASS when the upper bound is
 *                  below the target, FAIL when the lower bound is above it, else INCONCLUSIVE.
 *                  After 16, 32, 64, ... samples the sampling stops once the lower bound, at a
 *                  confidence tightened for the number of looks, proves a FAIL (never a PASS).
 *   sensitivity    per deciding criterion: the reserve at each parameter's 5 % and 95 % quantile
 *                  with the others nominal (tornado), a central-difference derivative at the
 *                  nominal point, and first-order Sobol indices from the Monte Carlo samples.
 * The reserve of a check is margin - k x error (k the standard's error factor): > 0 is a PASS.
 * Scenes run on `jobs` threads, the longest nominal run first; every number is the same for any
 * number of threads.
 */
#ifndef CU_UNCERT_RUN_H
#define CU_UNCERT_RUN_H

#include <stdio.h>

#include "certify.h"
#include "json.h"
#include "uncert.h"

#define CU_UNC_HIST 20

typedef struct {
    int limit;                       /* index into the standard's limits */
    double nominal_reserve;
    double worst_reserve;            /* robust: the smallest reserve found in the box */
    double worst_x[CU_UNC_MAX_PARAMS];
    cu_verdict worst_verdict;        /* the check's verdict at the worst point */
    long n_fail;                     /* Monte Carlo samples where this check does not pass */
    double pf, pf_lo, pf_hi;
    double tornado_lo[CU_UNC_MAX_PARAMS], tornado_hi[CU_UNC_MAX_PARAMS]; /* reserve at q05 / q95 */
    double x_q05[CU_UNC_MAX_PARAMS], x_q95[CU_UNC_MAX_PARAMS];
    double deriv[CU_UNC_MAX_PARAMS]; /* d reserve / d x (per SI unit of x) at the nominal point */
    double sobol[CU_UNC_MAX_PARAMS];
    /* distribution of the reserve over the Monte Carlo samples (finite ones) */
    double q[7];                     /* min, 1 %, 5 %, 50 %, 95 %, 99 %, max */
    double hist_lo, hist_hi;
    long hist[CU_UNC_HIST];
} cu_unc_crit;

typedef struct {
    size_t scene;                    /* index into the certification's scenes */
    cu_verdict nominal, robust, prob;
    long robust_evals, mc_evals, sens_evals;
    long robust_fail, robust_inconclusive; /* evaluated box points that fail / are inconclusive */
    int nominal_reused;              /* the nominal point is the certification's run (no simulation) */
    long mc_samples;                 /* Monte Carlo samples drawn (fewer than asked when stopped early) */
    int mc_stopped;                  /* the sequential looks decided FAIL before the last sample */
    double mc_confidence;            /* of pf_lo, pf_hi: the block's, or the looks' when stopped */
    long mc_fail, mc_fail_in_box;
    double pf, pf_lo, pf_hi;         /* Monte Carlo */
    double pf_upper;                 /* the bound used for the verdict */
    double outside_box;
    int governing;                   /* index into crit of the criterion with the smallest worst reserve */
    int n_crit;
    cu_unc_crit crit[CU_STD_MAX_LIMITS];
    /* the epistemic rule (docs/uncertainty.md, "Robust verdict"): with an epistemic parameter a
     * failing point is a FAIL only when every epistemic grid node fails for some node of the
     * variable parameters and a local search over the epistemic parameters from the most
     * favourable node finds no passing point; otherwise INCONCLUSIVE */
    int robust_epistemic;            /* the robust FAIL / INCONCLUSIVE was decided by that rule */
    long epi_nodes, epi_nodes_failing; /* epistemic grid nodes, and those where some point fails */
    long epi_local_evals;            /* the local search over the epistemic parameters */
    int epi_fail_set, epi_pass_set;  /* a failing / passing epistemic value was found */
    int epi_pass_local;              /* the passing value is the local search's (variable ones at their worst node) */
    int epi_pass_clean_only;         /* at the passing value no point fails but some are inconclusive */
    double epi_fail_x[CU_UNC_MAX_PARAMS], epi_pass_x[CU_UNC_MAX_PARAMS]; /* whole points */
    int fail_x_set;                  /* the first failing point found anywhere (grid, local, Monte Carlo) */
    double fail_x[CU_UNC_MAX_PARAMS];
    char robust_reason[768], prob_reason[256];
    double cpu_s;
} cu_unc_scene;

typedef struct cu_unc_result {
    const cu_uncert *u;
    size_t n;
    cu_unc_scene *sc;
    cu_verdict robust, prob;         /* over all scenes */
    long sims;
    double wall_s;
} cu_unc_result;

/* The robust rule's local search, for certify's criteria and adapt's (adapt_uncert.c): a bounded
 * local minimisation of f over the robust box of u from x0 (NLopt BOBYQA, COBYLA in one
 * dimension, on the box scaled to [0, 1]^n; initial step half a grid cell of robust_levels), at
 * most maxeval evaluations.  f returns the value to minimise (NaN counts as -1e30: a point without
 * a result is the worst) and sets *stop to end the search (a FAIL that nothing can undo); it
 * records what it needs of every point.  Returns the number of evaluations. */
typedef double (*cu_unc_local_fn)(const double *x, void *ctx, int *stop);
int cu_unc_local_search(const cu_uncert *u, const double *x0, int maxeval, cu_unc_local_fn f, void *ctx);

/* cert must have been run (cu_certify_run).  cu_unc_result_free() afterwards. */
cu_status cu_uncert_run(const cu_certification *cert, const cu_uncert *u, int jobs, cu_unc_result *res,
                        cu_error *err);
void cu_unc_result_free(cu_unc_result *res);

/* The verdict over the uncertainty: PASS only when the nominal, the robust and the
 * probabilistic verdicts all pass; FAIL when one fails; INCONCLUSIVE otherwise. */
cu_verdict cu_unc_combined(cu_verdict nominal, const cu_unc_result *r);

/* A table of the three verdicts per scene, for the terminal. */
void cu_unc_print_table(FILE *fp, const cu_unc_result *r, const cu_certification *cert);

/* The "parameters" member: each parameter with its distribution, box and provenance (also in
 * adaptation.json, adapt_uncert.c). */
void cu_unc_params_json(cu_json *j, const cu_uncert *u);

/* The "uncertainty" member of results.json (caller writes the key). */
void cu_unc_result_json(cu_json *j, const cu_unc_result *r, const cu_certification *cert);

#endif
