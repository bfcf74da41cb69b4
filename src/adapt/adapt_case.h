/* adapt_case.h -- an adaptation case file: what `cushion adapt` computes (keys: docs/adaptation.md).
 *
 *   adapt:
 *     name: demonstrator, plate impactor
 *     cushion: cushion.yaml                     # file (relative to this file) or inline mapping
 *     standard: ../../standards/paper-demonstrator.yaml   # optional: limits, gravity, domain
 *     impactor: {shape: plate, width: 0.25 m, length: 0.25 m}   # no mass: the domain's
 *     position: centre                          # as in a scene file
 *     domain: {mass: {min: 5 kg, max: 25 kg}, velocity: {min: 5 m/s, max: 15 m/s}}
 *                                               # or height: {min: 5 m, max: 16 m} (drop heights)
 *     errors: {mass: 2.5 kg, velocity: 0.5 m/s} # delta and epsilon of the paper's Eq. 3
 *     areas: {mass: 5, velocity: 5}             # K x L adaptation areas
 *     limits: {...}                             # optional, overrides the standard's
 *     optimiser: {...}                          # optional, see cu_adapt_opts
 *     maps: {mass_points: 11, velocity_points: 11}
 *     sensitivity: {grid: {...}, impactor: {...}, position: {...}}
 *     model: calibrated.yaml                    # optional: cushion calibrate's fit of this cushion
 *                                               # file (model_ref.h): fitted values, and their
 *                                               # estimation error joins the uncertainty
 *     uncertainty: {...}                        # optional: the cushion's uncertain parameters,
 *                                               # as in a certify case (adapt_uncert.h)
 *
 * The limits come from the standard when one is named (the lowest deciding clip-acceleration
 * limit, its clip kind and duration, the clearance and stability margins, gravity); `limits:`
 * overrides them key by key; without either, no acceleration limit and margins 0.
 */
#ifndef CU_ADAPT_CASE_H
#define CU_ADAPT_CASE_H

#include "adapt.h"
#include "config.h"
#include "config_load.h"
#include "error.h"
#include "calibrate.h"
#include "standard.h"
#include "uncert.h"

#define CU_ADAPT_MAX_AREAS 32 /* along each axis */
#define CU_ADAPT_MAX_MAP 101  /* map points along each axis */
#define CU_ADAPT_UNC_MAX_POINTS 65 /* parameter points per area: nominal + levels^n (adapt_uncert.h) */
#define CU_ADAPT_UNC_MAX_EXTRA 8   /* parameter points the local search may add to an area (adapt_uncert.h) */

typedef struct {
    char path[CU_PATH_MAX];
    char id[CU_NAME_MAX];           /* the case file's base name without extension */
    char name[CU_NAME_MAX];
    char case_sha256[65];
    char cushion_path[CU_PATH_MAX]; /* "" when inline */
    char cushion_sha256[65];        /* of the cushion file ("" when inline) */
    char standard_path[CU_PATH_MAX]; /* "" when none */
    char standard_sha256[65];
    char standard_name[CU_NAME_MAX];
    char standard_edition[CU_NAME_MAX];

    cu_scene base;                  /* cushion, ambient, impactor shape, position, ground, solver */
    cu_position position;           /* as written */
    char position_text[128];
    cu_adapt_limits limits;
    char limits_source[256];        /* where the limits come from, for the table */
    cu_adapt_opts opts;

    double mass_min_kg, mass_max_kg;
    double vel_min_m_s, vel_max_m_s;
    int domain_from_heights;        /* 1: the velocities come from drop heights */
    double height_min_m, height_max_m;
    double delta_kg, epsilon_m_s;
    int n_mass_areas, n_vel_areas;

    int map_nm, map_nv;             /* 0: no maps */

    int sens_nm, sens_nv;           /* 0: no sensitivity studies */
    int has_alt_impactor;
    cu_impactor alt_impactor;
    int has_alt_position;
    cu_position alt_position;
    double alt_pos_x_m, alt_pos_y_m;
    char alt_position_text[128];

    cu_uncert uncert;               /* `uncertainty:` (cushion keys only) and the model's estimation
                                     * error; n = 0 without either (adapt_uncert.h) */
    /* `model:` (model_ref.h): its fitted values are in base.cushion, their distribution in uncert;
     * the table keeps them so that `cushion verify` rebuilds the fitted cushion from the file */
    char model_path[CU_PATH_MAX];   /* "" when none */
    char model_sha256[65];
    int model_n;
    cu_cal_param model_param[CU_CAL_NPARAM];
    double model_value[CU_CAL_NPARAM];
} cu_adapt_case;

/* CU_EINPUT with file:line:col on any problem. */
cu_status cu_adapt_case_load(const char *path, cu_adapt_case *c, cu_error *err);

/* The limits a standard imposes on an adaptive setting (see above): the lowest deciding clip
 * limit, the envelope curves folded into it, the margins.  CU_EINPUT when a deciding criterion
 * cannot be held by the adaptation (a deciding HIC, an envelope curve the clip does not imply). */
cu_status cu_adapt_limits_from_standard(const cu_standard *std, cu_adapt_limits *l, cu_error *err);

/* "sphere r = 0.1 m", "plate 0.25 m x 0.25 m" */
void cu_adapt_describe_impactor(const cu_impactor *imp, char *buf, size_t size);

/* An impactor mapping without mass: {shape: sphere, radius} or {shape: plate, width, length}. */
cu_status cu_adapt_impactor_from_node(const cu_ynode *node, cu_impactor *imp, cu_error *err);

#endif
