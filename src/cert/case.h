/* case.h -- a certification case: one cushion configuration against one standard
 * (keys: docs/certify.md, "Case files").
 *
 *   certify:
 *     name: SP 16 example, passive vents 0.3 m^2
 *     cushion: cushion.yaml                    # file (relative to the case file) or inline mapping
 *     standard: ../../standards/din14151-3.yaml
 *     vents: {area: 0.3 m^2}                   # or {opening: 40 %}, or {table: adaptation.yaml}
 *     solver: {method: auto, rtol: 1e-8}       # optional, as in a scene file
 *     restrict: {masses: [150 kg], positions: [centre, wall], impactors: [sphere], loads: [..]}
 *     model: calibrated.yaml                   # optional: the fitted parameters of `cushion calibrate`
 *     uncertainty: {parameters: [...], ...}   # optional: uncert.h, docs/uncertainty.md
 *     overrides:
 *       - {limit: clip_acceleration.chest, value: 55 g, reason: "..."}
 *       - {limit: hic15, deciding: true, reason: "..."}
 *       - {limit: declared.cushion_mass, max: 60 kg, reason: "..."}
 *
 * Vents.  How the vent area of each scene is chosen is a cu_vent_policy.  The passive forms
 * (`area`, `opening`) are built in.  The adaptive form `{table: FILE}` is read by a loader that
 * the caller passes in cu_case_hooks (the settings-table code of issue 4); without one, a case
 * with `table:` is an input error that says so.  The loader fills a policy whose area_for
 * callback answers, for one impact (mass, impact velocity, impact point, impactor), the vent area
 * to use.  area_for is called once per scene while the matrix is expanded, from one thread,
 * before any scene runs, so it need not be thread-safe; its answer must lie within the
 * cushion's [vents.area.min, vents.area.max] (checked by the caller).
 */
#ifndef CU_CASE_H
#define CU_CASE_H

#include "config.h"
#include "error.h"
#include "standard.h"
#include "uncert.h"
#include "yamlio.h"

typedef enum { CU_VENTS_AREA = 0, CU_VENTS_OPENING, CU_VENTS_TABLE } cu_vent_kind;
const char *cu_vent_kind_name(cu_vent_kind k); /* "area", "opening", "table" */

/* One impact, as the vent policy sees it. */
typedef struct {
    double mass_kg;
    double impact_velocity_m_s;     /* vertical, at first contact */
    double horizontal_velocity_m_s;
    double pos_x_m, pos_y_m;        /* impact point from the centre of the landing area */
    const cu_impactor *impactor;    /* shape and size (mass_kg as above) */
    const cu_cushion *cushion;
    const cu_ambient *ambient;
} cu_vent_query;

typedef struct {
    cu_vent_kind kind;
    char description[256];     /* "passive: fixed area 0.3 m^2", "adaptive: settings table t.yaml" */
    char path[CU_PATH_MAX];    /* TABLE: the table file (its SHA-256 goes into the results) */
    double area_m2;            /* AREA: the area; OPENING: the resulting area */
    double opening;            /* OPENING: the fraction of [min, max] */
    /* TABLE: the adaptive policy, filled by the loader */
    cu_status (*area_for)(void *ctx, const cu_vent_query *q, double *area_m2, cu_error *err);
    void (*release)(void *ctx); /* may be NULL */
    void *ctx;
} cu_vent_policy;

/* Reads a settings table named by `vents: {table: FILE}`.  path is resolved against the case
 * file; ref is the `table` node (report a file that cannot be read there, cf. cu_yaml_load).
 * Fill policy->area_for, ->ctx, ->release and ->description; kind and path are set already. */
typedef cu_status (*cu_vent_table_loader)(const char *path, const cu_ynode *ref, const cu_cushion *cushion,
                                          const cu_ambient *ambient, cu_vent_policy *policy, cu_error *err);

typedef struct {
    cu_vent_table_loader vent_table; /* NULL: `table:` is refused as not available */
} cu_case_hooks;

/* The vent area for one impact: the passive area, or the policy's answer, checked against the
 * cushion's range (CU_EINPUT when outside). */
cu_status cu_vent_policy_area(const cu_vent_policy *p, const cu_vent_query *q, double *area_m2, cu_error *err);
void cu_vent_policy_release(cu_vent_policy *p);

#define CU_CASE_MAX_OVERRIDES 32

/* One override, as applied (the standard's limit carries the new value and provenance too). */
typedef struct {
    char target[CU_STD_ID * 2]; /* limit id or declared id */
    char reason[CU_STD_TEXT];
    int line, column;           /* in the case file */
    int has_value;
    char field[8];              /* "value" for a limit, "min" or "max" for a declared check */
    double old_value, new_value;
    int has_deciding;
    int old_deciding, new_deciding;
} cu_case_override;

typedef struct {
    char path[CU_PATH_MAX];
    char date[32];                   /* `date:` of the case (YYYY-MM-DD), "" when not given: the dossier's date */
    char id[CU_NAME_MAX];            /* "<directory>-<stem>" of the case file, e.g. sp16-certify */
    char name[CU_NAME_MAX];
    char cushion_path[CU_PATH_MAX];  /* "" when inline */
    cu_cushion cushion;
    cu_ambient ambient;              /* the cushion's, with the standard's gravity */
    double cushion_gravity_m_s2;     /* what the cushion file said (informative) */
    char standard_path[CU_PATH_MAX];
    cu_standard *std;                /* owned; overrides applied */
    cu_vent_policy vents;
    cu_solver_opts solver;
    /* which entries of the standard's matrix take part (restrict:) */
    int restricted;
    unsigned char use_load[CU_STD_MAX_LOADS];
    unsigned char use_position[CU_STD_MAX_AXIS];
    unsigned char use_impactor[CU_STD_MAX_AXIS];
    int n_overrides;
    cu_case_override overrides[CU_CASE_MAX_OVERRIDES];
    cu_uncert *uncert;               /* owned; NULL when the case has no `uncertainty:` block */
    char model_path[CU_PATH_MAX];    /* `model:` -- a calibrated model file (calibrated.h), "" when none:
                                      * its fitted values are in `cushion`, their distribution in `uncert` */
} cu_case;

/* Load a case file and the files it names (cushion, standard, vent table).  hooks may be NULL.
 * CU_EINPUT with file:line:col on any problem.  cu_case_free() afterwards, also on failure. */
cu_status cu_case_load(const char *path, const cu_case_hooks *hooks, cu_case *cs, cu_error *err);
void cu_case_free(cu_case *cs);

#endif
