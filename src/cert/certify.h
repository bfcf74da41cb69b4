/* certify.h -- run a standard's test matrix on one cushion configuration and decide every scene
 * fail-safe (docs/certify.md, "Verdict rule").
 *
 * Every scene is simulated with its error bars (errest.h: a check run at rtol/100, max_step/2 and
 * half the sampling interval, a sampling bound and a tolerance floor).  For every limit of the standard the scene gets a check: the figure, its
 * numerical error e, the margin m (distance to the limit, positive inside) and a verdict:
 *     PASS          m >  k e      (k = the standard's numerics.error_factor, e finite)
 *     FAIL          m < -k e
 *     INCONCLUSIVE  otherwise: the error could cross the limit, or the figure is undefined.
 * A scene is INCONCLUSIVE, whatever its checks say, when its run did not finish (solver failure,
 * step limit, max_time), the check run ended differently, or the energy audit residual exceeds
 * numerics.energy_residual_max; otherwise FAIL when a deciding check fails, INCONCLUSIVE when
 * one is inconclusive, PASS when all pass.  The overall verdict is PASS only when every scene
 * and every declared-data check passes.
 *
 * Scenes run on `jobs` threads, each with its own workspaces; results are stored by scene index,
 * so everything but timings is the same for any number of threads.
 */
#ifndef CU_CERTIFY_H
#define CU_CERTIFY_H

#include <stddef.h>

#include "case.h"
#include "envelope.h"
#include "errest.h"
#include "metrics.h"
#include "simulate.h"
#include "standard.h"

typedef enum { CU_VERDICT_PASS = 0, CU_VERDICT_FAIL, CU_VERDICT_INCONCLUSIVE, CU_VERDICT_NA } cu_verdict;
const char *cu_verdict_name(cu_verdict v); /* "PASS", "FAIL", "INCONCLUSIVE", "n/a" */

/* The error-bar rule above for one check.  NaN margin or error, infinite error: INCONCLUSIVE. */
cu_verdict cu_verdict_rule(double margin, double error, double error_factor);

typedef struct {
    int applicable;      /* 0: the check does not apply to this scene (e.g. no tip-over possible) */
    double figure;       /* the scene's figure (g, m, -); ENVELOPE: the clip level at min_margin_T_s */
    double error;        /* numerical error bar of the figure (of the clip curve for ENVELOPE) */
    double limit;        /* the limit value; ENVELOPE: a_lim at min_margin_T_s */
    double margin;       /* distance to the limit, > 0 inside: limit - figure or figure - limit */
    double margin_rel;   /* margin / scale (docs/certify.md); ENVELOPE: min of (a_lim - c) / a_lim */
    double at_T_s;       /* ENVELOPE: duration of the smallest margin; NaN otherwise */
    cu_verdict verdict;  /* n/a when not applicable */
    char note[160];      /* why a check is n/a or inconclusive, ground contact, ... ("" when none) */
} cu_cert_check;

/* Re-run on doubt (cu_certify_run_scene): the tolerance factor, and the finest tolerance a
 * re-run may ask for (its check run goes 100x finer again). */
#define CU_CERT_REFINE_FACTOR 100.0
#define CU_CERT_REFINE_MIN_RTOL 1e-11

typedef struct {
    /* the scene */
    size_t index;
    char id[256];               /* "<load>-<position>-<impactor>", unique */
    int load, position, impactor; /* indices into the standard's axes */
    char position_text[128];    /* cu_position_describe */
    cu_scene scene;
    /* a guess of the tip-over load factor (NaN or 0: none), e.g. the nominal scene's for a
     * parameter variation of it: only the search's cost depends on it (cu_tip_load_factor) */
    double tip_lf_hint;
    /* the run */
    cu_status sim_status;
    char sim_message[CU_ERR_TEXT];
    cu_sim_result res;
    cu_sim_errors errs;
    cu_series series;
    char *series_text;          /* the scene's series.json element when a worker formatted it, or NULL */
    size_t series_text_len;
    double *clip_cont, *clip_cum; /* the clip curve on the standard's grid (NaN: shorter than T) */
    double clip_figure;         /* clip level at the clip criterion's duration */
    cu_envelope_result env[CU_STD_MAX_CURVES];
    int env_ok[CU_STD_MAX_CURVES];
    /* re-run on doubt: > 0 when the first run, at this rtol, was not trusted (its energy audit
     * failed or its check run ended differently) and the figures come from a re-run at
     * refined_from_rtol / CU_CERT_REFINE_FACTOR (scene.solver.rtol keeps the case's); 0 otherwise */
    double refined_from_rtol;
    char refine_cause[96];
    /* the decision */
    int finished, consistent, energy_ok;
    cu_cert_check check[CU_STD_MAX_LIMITS]; /* one per limit of the standard, same order */
    cu_verdict verdict;
    int governing;              /* index of the governing limit; -1 when the numerics decided */
    char governing_text[160];   /* a limit id, or "numerics: ..." */
    char reason[CU_ERR_TEXT];   /* one line: why this verdict */
    /* timing (not part of the results) */
    double wall_s, cpu_s;
} cu_cert_scene;

typedef struct {
    double value;               /* the cushion's declared value (SI) */
    char unit[8];
    double margin_min, margin_max; /* value - min, max - value (NaN when that bound is absent) */
    double margin_rel;          /* the smaller margin over its bound */
    cu_verdict verdict;         /* PASS when within the bounds (equal counts as within) */
} cu_cert_declared;

typedef struct {
    const cu_case *cs;
    size_t n_scenes;
    cu_cert_scene *scenes;
    cu_cert_declared declared[CU_STD_MAX_DECLARED];
    cu_verdict overall;
    size_t n_pass, n_fail, n_inconclusive;
    int n_declared_fail;
    int jobs;
    /* set before cu_certify_run, or NULL: called on the worker thread right after a scene ran and
     * was decided, for work per scene that need not wait for the others (cmd_certify: the scene's
     * series.json entry, cu_cert_series_format_scene of certify_series.h); a nonzero return is
     * no error (that work is then done later) */
    int (*after_scene)(cu_cert_scene *sc);
    double wall_s;
    /* CPU of the run's busiest thread and of the calling thread (pool.h cu_pool_stats): timing */
    double pool_cpu_max_s, pool_cpu_caller_s;
    struct cu_unc_result *unc;  /* owned; the uncertainty statements (uncert_run.h), NULL without */
    struct cu_progress *progress; /* not owned: a bar over the scenes of the runs (progress.h); NULL: none */
} cu_certification;

/* Expand the (restricted) matrix of the case into scenes and evaluate the declared-data
 * checks.  Calls the vent policy once per scene.  cu_certification_free() afterwards. */
cu_status cu_certify_prepare(const cu_case *cs, cu_certification *cert, cu_error *err);

/* Run and decide every scene on `jobs` threads (>= 1), then the overall verdict. */
cu_status cu_certify_run(cu_certification *cert, int jobs, cu_error *err);

/* Decide one scene from its run (sim_status, res, errs, clip curve, clip_figure, env): fills
 * checks, verdict, governing and reason.  Exposed for tests of the verdict logic. */
void cu_certify_decide_scene(const cu_standard *std, cu_cert_scene *sc);

/* Run one scene (its `scene` set; the rest is filled) and decide it: what cu_certify_run does
 * for every scene, for callers that vary a scene (uncertainty, studies).  ws may be NULL.
 * cu_cert_scene_release() frees what the run allocated (series, clip curve). */
void cu_certify_run_scene(const cu_standard *std, cu_cert_scene *sc, cu_metrics_ws *ws);
void cu_cert_scene_release(cu_cert_scene *sc);

/* The scene part of the overall verdict and the counts (after the scenes are decided). */
void cu_certify_overall(cu_certification *cert);

void cu_certification_free(cu_certification *cert);

#endif
