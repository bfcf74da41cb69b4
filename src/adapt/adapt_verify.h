/* adapt_verify.h -- the inspector's check of a settings table (`cushion verify`).
 *
 * Independent of how the table was made: nothing of the optimiser is used (its evaluations,
 * caches, NLopt, sample points).  For every area, with its stated vent area, its enlarged box is
 * searched with a sampler of its own -- an n x n grid at the scene's solver settings, refined by a
 * compass search from the worst grid point -- for the worst clip acceleration, the smallest
 * clearance and the smallest stability margin; the worst points are re-run with error bars
 * (errest.h).  Each criterion is PASS when it holds by more than error_factor x its error, FAIL
 * when it is violated by more than that, INCONCLUSIVE otherwise (or when a run did not finish).
 * An area also FAILs when the table understates its own worst case, when its setting lies outside
 * the cushion's vent range, when the table itself gives it no safe setting or its setting is not
 * exactly its printed opening, or when a smaller vent that the overlap rule (Eq. 4) hands to
 * estimates in its core violates a constraint in its box (clearance and tip-over at the smallest
 * such vent; the acceleration at every such vent, where its estimates' true values lie).
 *
 * Table-wide: the cores tile the domain without gaps or overlaps and every box is its core
 * enlarged by the stated errors (coverage); the cushion file's SHA-256 and data match the table's
 * (provenance); the lookup rule is Eq. 4.  The limits are the standard's when one is given, else
 * the table's own (said so in the result).
 *
 * Parameter uncertainty (adapt_uncert.h).  A table made over a parameter box holds every area
 * only if it holds for every cushion of the box: each area is checked, as above, at every
 * parameter point -- the nominal one, the grid of the box (rebuilt from the box, not taken from
 * the table's list) and the points adapt's local search added (the table's list) -- with the
 * cushion of that point, exactly the points adapt's own inspection saw; an area's verdict is its
 * worst over the points, with the point named.  The box is the table's, or, given the adaptation
 * case (opts.case_path: an inspector who trusts nothing), the case's: its `uncertainty:` block and
 * its `model:` loaded by adapt's own loader (model_ref.h, SHA-256 checked).  A table whose box
 * differs from the case's, or whose listed grid is not its box's, FAILs the box check (the areas
 * are then checked over the case's box).  A calibrated model's fitted values are applied to the
 * cushion file: the case's model when given, else the table's record of it.
 */
#ifndef CU_ADAPT_VERIFY_H
#define CU_ADAPT_VERIFY_H

#include "adapt_table.h"
#include "error.h"

typedef enum { CU_VERIFY_PASS = 0, CU_VERIFY_FAIL, CU_VERIFY_INCONCLUSIVE } cu_verify_verdict;
const char *cu_verify_verdict_name(cu_verify_verdict v); /* "PASS", "FAIL", "INCONCLUSIVE" */

typedef struct {
    int grid;             /* n x n grid per box (2..15), default 7 */
    int local_iters;      /* compass-search iterations per quantity, default 12 */
    double claim_tol_rel; /* the table's worst case may be beaten by this much before it is "understated" */
    double error_factor;  /* PASS needs the margin to exceed error_factor x error (the standard's, else 1) */
    int jobs;
    struct cu_progress *progress; /* a bar over the areas (progress.h); NULL: none */
    const char *case_path;        /* the adaptation case whose parameter box (and model) to check
                                   * against; NULL: the table's own box */
} cu_verify_opts;

void cu_verify_opts_default(cu_verify_opts *o);

/* One simulated point as the inspector sees it. */
typedef struct {
    double area_m2, mass_kg, velocity_m_s;
    int ok;                     /* the run finished */
    int consistent;             /* with error bars: both runs ended alike */
    double accel_g, err_accel_g;
    double clearance_m, err_clearance_m;
    int ground_contact;
    double stability, err_stability; /* NaN when the scene cannot tip */
    int end;                    /* cu_end_reason of the run, -1 when it did not finish */
} cu_verify_point;

typedef struct {
    cu_verify_verdict verdict;
    char reason[320];
    cu_verify_point accel, clearance, stability; /* the worst points found, with error bars */
    cu_verify_verdict v_accel, v_clearance, v_stability, v_claims, v_overlap;
    double overlap_area_m2;    /* the smallest vent Eq. 4 gives to estimates in this area's core */
    int failed_runs;           /* runs that did not finish */
    long sims;
    int point;                 /* the parameter point of the verdict (0: nominal; the only one without a box) */
} cu_verify_area;

typedef struct {
    cu_verify_verdict verdict;
    int coverage_ok, provenance_ok, overlap_ok, box_ok;
    char coverage_note[320], provenance_note[512], overlap_note[320], box_note[512];
    /* what was verified against, with full SHA-256 (the report's cover lists them) */
    char cushion_path[CU_PATH_MAX], cushion_sha256[65], standard_path[CU_PATH_MAX], standard_sha256[65];
    char case_path[CU_PATH_MAX], case_sha256[65], model_path[CU_PATH_MAX], model_sha256[65]; /* "" none */
    /* the parameter points every area was checked at (n_points = 1, n_params = 0 without a box) */
    int box_from_case;         /* the box is the case file's (else the table's) */
    int n_params, n_points, n_grid_points;
    char param_keys[CU_UNC_MAX_PARAMS][96];
    double *points;            /* n_points x n_params */
    char limits_note[320];
    cu_adapt_limits limits;    /* what the areas were judged against */
    int n_areas;
    cu_verify_area *areas;     /* the table's order */
    int n_pass, n_fail, n_inconclusive;
    long sims;                 /* the runs of the areas' checks, a run shared by two areas in both */
    long sims_run;             /* the runs made (each once; -1: not counted) */
} cu_verify_result;

/* cushion_path: the cushion file the inspector trusts; standard_path may be NULL. */
cu_status cu_adapt_verify(const cu_adapt_table *t, const char *cushion_path, const char *standard_path,
                          const cu_verify_opts *o, cu_verify_result *r, cu_error *err);
void cu_verify_result_free(cu_verify_result *r);

/* The areas' checks (and coverage, overlap) of a table still in memory, for the cushion it was
 * made for and against its own limits: what `cushion adapt` runs on its own table so that the
 * inspector's sampler has had its say before the table is written (adapt_run.c).  Provenance is
 * not checked (no file). */
cu_status cu_adapt_verify_areas(const cu_adapt_table *t, const cu_cushion *cushion, const cu_verify_opts *o,
                                cu_verify_result *r, cu_error *err);

/* verification.json ({"verification": {...}}, docs/adaptation.md) */
void cu_verify_write_json(FILE *fp, const cu_adapt_table *t, const char *table_path, const char *table_sha256,
                          const cu_verify_result *r);
void cu_verify_print(FILE *fp, const cu_adapt_table *t, const cu_verify_result *r);

#endif
