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
 * cushion of that point, the points adapt's own inspection saw before its search; an area's verdict is its
 * worst over the points, with the point named.  Then the inspector's own search: per area and per
 * deciding quantity (the clip acceleration when limited, the clearance, the stability margin where
 * the scene can tip), a bounded local search over the box (cu_unc_local_search, the robust rule's
 * NLopt search) from the point of the checked set where that quantity is worst for the area, of
 * the area's worst over its (mass, speed) box at the cushion of a point -- each evaluation is the
 * area's whole check at that cushion, so every point the search visits joins the checked set and
 * the worst verdict wins.  It starts from the inspector's points and sees nothing of adapt's
 * search: a table whose search was weaker, or whose listed points were deleted, is still caught
 * where the worst point lies off the grid.  The box is the table's, or, given the adaptation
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
    int local_evals;              /* the inspector's local search over a parameter box: evaluations
                                   * per quantity; < 0 (default): the box's robust.local_evaluations,
                                   * but at least CU_VERIFY_LOCAL_EVALS_MIN; 0: none (the grid only) */
} cu_verify_opts;

/* The fewest evaluations per quantity the inspector's search makes unless told otherwise: the
 * uncertainty block's own default (uncert.c).  The table's `local_evaluations` is the
 * manufacturer's word; a table written with 0 must not switch off the inspector's search. */
#define CU_VERIFY_LOCAL_EVALS_MIN CU_UNC_LOCAL_EVALS_DEFAULT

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

/* The inspector's local search over the parameter box for one quantity of one area. */
typedef struct {
    int searched;               /* 0: not run (no box, no evaluations, not deciding, or the area failed already) */
    int evals;                  /* parameter points it evaluated (each the area's whole check there) */
    int start_point;            /* the point of the checked set it started from (index into points) */
    double start_value;         /* the quantity's worst over the area's box there */
    double value;               /* the worst any point of the search gave (start_value when none was worse) */
    double x[CU_UNC_MAX_PARAMS];/* where (the start when nothing was worse) */
} cu_verify_search;

typedef struct {
    cu_verify_verdict verdict;
    char reason[320];
    cu_verify_point accel, clearance, stability; /* the worst points found, with error bars */
    cu_verify_verdict v_accel, v_clearance, v_stability, v_claims, v_overlap;
    double overlap_area_m2;    /* the smallest vent Eq. 4 gives to estimates in this area's core */
    int failed_runs;           /* runs that did not finish */
    long sims;
    int point;                 /* the parameter point of the verdict (0: nominal; the only one without a box;
                                * -1: a point of the inspector's own search, values in point_x) */
    double point_x[CU_UNC_MAX_PARAMS]; /* the values of that point (with a box) */
    /* where each worst figure above lies in the box: accel, clearance, stability (index into the
     * result's points, -1 a point of the search) */
    int worst_point[3];
    double worst_x[3][CU_UNC_MAX_PARAMS];
    /* the inspector's own search over the box (clip acceleration, clearance, stability) */
    cu_verify_search search[3];
    int search_points;         /* points the searches evaluated: they joined the checked set */
    double *search_x;          /* search_points x n_params, in the order evaluated */
    long search_sims;          /* their runs (in sims too) */
    char search_note[160];     /* why a search did not run, or what it did */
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
    int local_evals;           /* the inspector's search: evaluations per quantity (0: none) */
    long search_points;        /* points all areas' searches evaluated */
    long search_sims;          /* their runs (in sims too) */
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
 * inspector has had its say before the table is written (adapt_run.c).  With a parameter box
 * (t->pbox) it is cu_adapt_verify's box part: every point of the box's grid and of the table's
 * list, with the cushion of that point applied to *cushion (the nominal one), then the
 * inspector's own search over the box (o->local_evals as in cu_verify_opts).  Provenance and the
 * box's file checks are not made (no file).  One difference to cu_adapt_verify: a stated worst
 * case beaten by the inspector fails no area here (v_claims is reported but not in the verdict):
 * adapt makes it the table's, and a search stopped at such a point would have seen less than
 * verify's of the written table. */
cu_status cu_adapt_verify_areas(const cu_adapt_table *t, const cu_cushion *cushion, const cu_verify_opts *o,
                                cu_verify_result *r, cu_error *err);

/* An inspector's finding p (its value and error bar) as a table's stated worst case w: how adapt
 * makes a worse finding of its inspection the table's (adapt_run.c). */
void cu_verify_worst_from_point(cu_adapt_worst *w, const cu_verify_point *p, double value, double error);

/* verification.json ({"verification": {...}}, docs/adaptation.md) */
void cu_verify_write_json(FILE *fp, const cu_adapt_table *t, const char *table_path, const char *table_sha256,
                          const cu_verify_result *r);
void cu_verify_print(FILE *fp, const cu_adapt_table *t, const cu_verify_result *r);

#endif
