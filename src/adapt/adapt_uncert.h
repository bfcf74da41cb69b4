/* adapt_uncert.h -- the robust settings table over what we do not know about the cushion
 * (issue 13; docs/adaptation.md "Parameter uncertainty", docs/uncertainty.md).
 *
 * An adaptation case may carry the `uncertainty:` block of a certification case (uncert.h),
 * restricted to keys of the cushion (`cushion.vents.discharge_coefficient`,
 * `cushion.top_sheet.funnel_slope`, ...): the mass and the speed are the table's own axes, and a
 * scene key (the ground) is not a property of the cushion whose placard is printed.  The paper's
 * worst case over the estimation box B (Eq. 3, delta and epsilon) is then taken over B x P, P the
 * parameters' robust box (cu_uparam_box), by the robust rule of uncert_run.h:
 *
 *   the parameter points  the nominal point and a full grid of `robust.levels` per parameter
 *                         over P (levels^n points, corners included);
 *   per point             Eq. 3 as adapt solves it (cu_adapt_robust): each point's own setting;
 *   the setting           the smallest of those settings that passes, at every parameter point,
 *                         the check adapt applies to its own setting (worst-case search over B,
 *                         re-run with error bars at the scene's settings, cu_adapt_check_setting);
 *                         the lookup rule prefers the smaller vent, and clearance and tip-over are
 *                         kept by every smaller vent (adapt.h), so only the acceleration limit can
 *                         reject a smaller candidate;
 *   infeasible            when some parameter point has no safe setting, or no candidate holds at
 *                         every point: no placard can be safe for the whole box.
 *   local search          per criterion (clip acceleration when limited, clearance, stability when
 *                         the scene can tip), a bounded local maximisation over P of the criterion's
 *                         worst over B at the chosen setting, from the worst grid point, by the
 *                         robust rule's NLopt search (cu_unc_local_search, `robust.local_evaluations`
 *                         check runs each): the grid misses an interior worst case.  A point where
 *                         the setting fails joins the parameter points (with its own setting as a
 *                         candidate) and the choice is made again; without room for it
 *                         (CU_ADAPT_UNC_MAX_EXTRA) the area is infeasible.
 * Every printed setting is finally inspected (adapt_run.c) as a standalone `cushion verify` with
 * its default options inspects it: at every parameter point -- nominal, grid and the points the
 * local search added -- by the independent sampler of `cushion verify` with the cushion of that
 * point, then by the inspector's own local search over the box from its own worst points
 * (adapt_verify.h), at least CU_VERIFY_LOCAL_EVALS_MIN evaluations per quantity whatever
 * `robust.local_evaluations` says; the table keeps the box and those points, so verify repeats it.
 *
 * The area's result (cu_adapt_robust_result) states the worst over B x P for each quantity; the
 * parameter point of each worst case is kept here (adaptation.json).
 */
#ifndef CU_ADAPT_UNCERT_H
#define CU_ADAPT_UNCERT_H

#include <stdio.h>

#include "adapt.h"
#include "adapt_case.h"
#include "adapt_table.h"
#include "json.h"
#include "uncert.h"



/* The worst case of one quantity over B x P at the area's setting. */
typedef struct {
    double value;                 /* as in the area's result (with its error bar there) */
    double x[CU_UNC_MAX_PARAMS];  /* the parameter point (SI, the block's order) */
    int point;                    /* index of that point (0: nominal); -1: a point of the local search */
} cu_adapt_unc_worst;

/* One criterion's local search at the chosen setting. */
typedef struct {
    int searched;                 /* 0: not run (criterion not limited or not applicable, no evaluations) */
    int evals;                    /* check runs */
    int start_point;              /* the point of the set it started from: the set's worst as the grid left it */
    double start_value, value;    /* the criterion's worst over B there, and the worst any search found */
    double x[CU_UNC_MAX_PARAMS];  /* where (the start when nothing was worse) */
    int violated;                 /* CU_VIOL_* of the setting at a point it found (0: none) */
} cu_adapt_unc_local;

typedef struct {
    int n_points;                 /* parameter points of the set: nominal, grid, then those added */
    int n_added;                  /* added by the local search (points n_points - n_added ...) */
    double added_x[CU_ADAPT_UNC_MAX_EXTRA][CU_UNC_MAX_PARAMS];
    int own_feasible;             /* points with a safe setting of their own */
    int chosen_point;             /* the point whose own setting was taken; -1: none */
    double own_area_m2[CU_ADAPT_UNC_MAX_POINTS + CU_ADAPT_UNC_MAX_EXTRA]; /* each point's own printed setting; NaN: none */
    int deciding_point;           /* infeasible: the point that has no setting, or rejects the candidates */
    cu_adapt_unc_worst force, accel, clearance, stability;
    cu_adapt_unc_local local[3];  /* clip acceleration, clearance, stability (last round) */
    int rounds;                   /* choices made (1 + points added) */
    long local_evals;             /* check runs of every local search of the area */
    /* the inspection before the table is written (adapt_run.c): the points its own search over
     * the box evaluated, their runs, and why it gave the area no safe setting ("" when it did not) */
    int inspect_search_points;
    long inspect_search_sims;
    char inspect_denied[320];
} cu_adapt_unc_area;

/* What a table made with parameter uncertainty carries besides the areas' results: one
 * allocation (free() releases it; the table does, adapt_table.c). */
typedef struct cu_adapt_unc {
    cu_uncert u;
    int n_areas;
    cu_adapt_unc_area areas[];    /* the table's order */
} cu_adapt_unc;

/* Number of parameter points of the grid set (0 without parameters) and the k-th one (0: nominal). */
int cu_adapt_unc_n_points(const cu_uncert *u);
void cu_adapt_unc_point(const cu_uncert *u, int k, double *x);

/* The points every printed setting of a table is inspected at: the grid set, then every point the
 * local search added in any area (each area's in the table's order).  0 without parameters. */
int cu_adapt_unc_n_inspected(const struct cu_adapt_unc *x);
void cu_adapt_unc_inspected_point(const struct cu_adapt_unc *x, int k, double *p);
/* The cushion c at parameter point p (SI, the block's order), applied to *base. */
cu_status cu_adapt_unc_apply_cushion(const cu_uncert *u, const double *p, const cu_cushion *base, cu_cushion *out,
                                     cu_error *err);
/* The base scene with the parameters at x. */
void cu_adapt_unc_scene(const cu_uncert *u, const double *x, const cu_scene *base, cu_scene *out);

/* One area: fills r (as cu_adapt_robust would, worst cases over B x P) and a. */
cu_status cu_adapt_unc_area_solve(const cu_adapt_case *c, const cu_adapt_box *box, const cu_adapt_box *accel_box,
                                  cu_adapt_robust_result *r, cu_adapt_unc_area *a, cu_error *err);

/* Attach an empty cu_adapt_unc to a table set up for case c (cu_adapt_table_init done). */
cu_status cu_adapt_unc_table_init(const cu_adapt_case *c, cu_adapt_table *t, cu_error *err);

/* After the areas are solved: the table's parameter box (t->pbox) gets the inspected points. */
cu_status cu_adapt_unc_table_finish(cu_adapt_table *t, cu_error *err);

/* The parameter box and what the searches found, for the terminal (nothing without a box). */
void cu_adapt_unc_print(FILE *f, const cu_adapt_table *t);

/* The "parameter_uncertainty" member of one area in adaptation.json (caller writes the key);
 * inspected: the table's inspection ran (it does exactly when optimiser.final_check is on), else
 * its "inspection" is null. */
void cu_adapt_unc_area_json(cu_json *j, const cu_adapt_unc *x, int area, int inspected);
/* The table-wide "parameter_uncertainty" member: the parameters and their boxes. */
void cu_adapt_unc_json(cu_json *j, const cu_adapt_unc *x);

#endif
