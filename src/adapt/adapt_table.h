/* adapt_table.h -- the settings table of the adaptive cushion: `out/<case>/adaptation.yaml`.
 *
 * The file a cushion controller loads and an inspector receives (format: docs/adaptation.md).
 * It holds the domain, the estimation errors, every adaptation area's core and enlarged bounds,
 * its vent setting and what governs it, its worst cases with the points where they occur and
 * their error bars, a grid of predictions over its box at its setting (for `cushion lookup`),
 * the passive reference and the provenance (SHA-256 of the case, cushion and standard files,
 * program version, solver and optimiser settings).  Numbers are written with 17 significant
 * digits, so a table read back is bit-identical to the one written; `null` stands for "not
 * applicable" (a scene that cannot tip) or "none" (no acceleration limit).
 *
 * The lookup rule (paper Eq. 4): an estimate (m, v) inside the domain falls into the enlarged
 * boxes of one to four areas (more when the errors exceed an area's width); it gets the smallest
 * vent area among them.  An estimate outside the domain is refused: no extrapolation.
 */
#ifndef CU_ADAPT_TABLE_H
#define CU_ADAPT_TABLE_H

#include <stdio.h>

#include "adapt.h"
#include "adapt_case.h"
#include "calibrate.h"
#include "case.h"
#include "config.h"
#include "error.h"
#include "uncert.h"

#define CU_ADAPT_TABLE_FORMAT 1

typedef struct {
    int k, l;                       /* mass index, velocity index (0-based) */
    double m_lo, m_hi, v_lo, v_hi;  /* the core: [m_k, m_k+1] x [v_l, v_l+1] */
    cu_adapt_box box;               /* enlarged by delta and epsilon (masses and speeds kept > 0) */
    cu_adapt_robust_result r;       /* the setting and its worst cases (r.box == box) */
} cu_adapt_area;

/* The passive reference: one vent for the domain's worst case (heaviest, fastest), Eq. 2 there. */
typedef struct {
    double mass_kg, velocity_m_s;
    cu_adapt_optimum opt;
} cu_adapt_passive;

/* The parameter box of a table made with parameter uncertainty (adapt_uncert.h), as written in
 * the table (`parameter_uncertainty:`) and read back: every uncertain parameter with its
 * distribution, box and provenance, the calibrated model when the case named one, and every
 * parameter point the printed settings were inspected at -- what `cushion verify` checks each
 * area over (adapt_verify.h). */
typedef struct {
    cu_uncert u;                    /* parameters, distributions, correlations, robust levels (uncert.h);
                                     * nominal values as in the case (the fitted cushion's) */
    char model_path[CU_PATH_MAX];   /* the case's `model:` file, "" when none */
    char model_sha256[65];
    int model_n;                    /* fitted values, applied to the cushion file as calibrate did */
    cu_cal_param model_param[CU_CAL_NPARAM];
    double model_value[CU_CAL_NPARAM];
    int n_points;                   /* the inspected parameter points: nominal, grid, then those the */
    int n_grid_points;              /*   local search added (n_grid_points = nominal + grid) */
    double *points;                 /* n_points x u.n (SI, the parameters' order) */
} cu_adapt_pbox;

typedef struct {
    int format;
    char name[CU_NAME_MAX];
    char program_version[32];
    char case_path[CU_PATH_MAX], case_sha256[65];
    char cushion_name[CU_NAME_MAX], cushion_path[CU_PATH_MAX], cushion_sha256[65];
    double vent_area_min_m2, vent_area_max_m2;
    double cushion_height_m, cushion_width_m, cushion_length_m;
    char standard_name[CU_NAME_MAX], standard_edition[CU_NAME_MAX];
    char standard_path[CU_PATH_MAX], standard_sha256[65];
    cu_adapt_limits limits;
    char limits_source[256];
    cu_ambient ambient;             /* of the scenes; its gravity turns a drop height into a speed */
    cu_impactor impactor;           /* mass unused */
    double pos_x_m, pos_y_m;
    char position_text[128];
    double ground_slope_rad, ground_friction, horizontal_velocity_m_s;
    cu_solver_opts solver;
    cu_adapt_opts opts;

    double mass_min_kg, mass_max_kg, vel_min_m_s, vel_max_m_s;
    int domain_from_heights;
    double height_min_m, height_max_m;
    double delta_kg, epsilon_m_s;
    int n_mass_areas, n_vel_areas;
    double mass_edges_kg[CU_ADAPT_MAX_AREAS + 1], vel_edges_m_s[CU_ADAPT_MAX_AREAS + 1];
    cu_adapt_area *areas;           /* n_mass_areas * n_vel_areas, index k * n_vel_areas + l */

    cu_adapt_passive passive;
    long sims_total;                /* simulations behind the table (areas and passive) */
    /* parameter uncertainty of the cushion (adapt_uncert.h): where each area's worst case lies in
     * the parameter box; NULL without an `uncertainty:` block (and in a table read back) */
    struct cu_adapt_unc *unc;
    /* the parameter box, written into the table and read back (NULL: made without uncertainty) */
    cu_adapt_pbox *pbox;
} cu_adapt_table;

/* Set up an empty table for a case: header, provenance, domain, edges and the areas' bounds
 * (no settings yet).  K, L override the case's areas when > 0. */
cu_status cu_adapt_table_init(cu_adapt_table *t, const cu_adapt_case *c, int K, int L, cu_error *err);
void cu_adapt_table_free(cu_adapt_table *t); /* the areas; the struct may be reused after init */

/* A scene for evaluations of this table: the given cushion with the table's ambient, impactor,
 * position, ground and solver.  The cushion must be the table's (checked by the callers). */
void cu_adapt_table_scene(const cu_adapt_table *t, const cu_cushion *cushion, cu_scene *s);

/* Does this cushion match the table's (vent range, size)?  0 yes; -1 no, with the reason in msg. */
int cu_adapt_table_cushion_matches(const cu_adapt_table *t, const cu_cushion *c, char *msg, size_t size);

/* Do two parameter boxes state the same uncertainty (parameters, distributions, boxes, nominal
 * values, correlations, levels, model)?  0 yes; -1 no, the first difference in msg.  Either may be
 * NULL (no box). */
int cu_adapt_pbox_differs(const cu_adapt_pbox *a, const cu_adapt_pbox *b, char *msg, size_t size);
/* A box from an adaptation case (its uncertainty and model; no points).  NULL without parameters
 * or out of memory (*oom set). */
cu_adapt_pbox *cu_adapt_pbox_from_case(const cu_adapt_case *c, int *oom);
void cu_adapt_pbox_free(cu_adapt_pbox *b); /* NULL is allowed */

cu_status cu_adapt_table_write(FILE *fp, const cu_adapt_table *t, cu_error *err);
cu_status cu_adapt_table_save(const char *path, const cu_adapt_table *t, cu_error *err); /* atomic */
/* Read a table written by cu_adapt_table_write.  CU_EINPUT with file:line:col when it is not one. */
cu_status cu_adapt_table_read(const char *path, cu_adapt_table *t, cu_error *err);

/* ---- lookup (Eq. 4) ---------------------------------------------------------------------- */

#define CU_ADAPT_LOOKUP_MAX 16

typedef struct {
    double value, error; /* error NaN when not known */
} cu_adapt_pred;

typedef struct {
    int in_domain;
    int n_in;                          /* areas whose enlarged box holds the estimate */
    int in[CU_ADAPT_LOOKUP_MAX];       /* their indices (the first CU_ADAPT_LOOKUP_MAX) */
    int core;                          /* the area whose core holds the estimate (ties: lower index) */
    int chosen;                        /* the smallest vent among n_in (ties: lower index) */
    double area_m2, opening;
    /* at the estimate, interpolated in the chosen area's grid */
    double force_N, accel_g, clearance_m, stability;
    /* a bound on the worst over the error box (estimate +- delta, epsilon) within the chosen
     * area's box: that area's worst case over its box with its error bar */
    double worst_force_N, worst_accel_g, worst_clearance_m, worst_stability;
    int error_box_inside;              /* the whole error box lies in the chosen area's box */
    double fallback_area_m2;           /* the smallest vent area of the table */
    cu_adapt_printed printed;          /* the setting as printed (exactly area_m2) */
    int safe;                          /* 0: "no safe setting" (an area holding the estimate has none) */
} cu_adapt_lookup_result;

/* 0: in the domain, r filled; -1: outside the domain (r->in_domain = 0, fallback set). */
int cu_adapt_table_lookup(const cu_adapt_table *t, double mass_kg, double velocity_m_s, cu_adapt_lookup_result *r);

/* The smallest vent area of any area of the table. */
double cu_adapt_table_min_area(const cu_adapt_table *t);

/* The vent policy of a certification case (case.h, `vents: {table: FILE}`): Eq. 4 on the
 * query's mass and impact velocity (the controller knows nothing else: position and impactor
 * are not inputs); outside the domain the smallest vent of the table.  The cushion of the case
 * must be the table's (vent range, size; else CU_EINPUT at ref). */
cu_status cu_adapt_table_vent_loader(const char *path, const cu_ynode *ref, const cu_cushion *cushion,
                                     const cu_ambient *ambient, cu_vent_policy *policy, cu_error *err);

#endif
