/* config.h -- the validated input of a simulation: cushion, ambient, impactor, scene.
 *
 * Everything here is in SI units (the unit is in each field's name).  These structs are
 * filled by the loaders in config_load.c from YAML (see README.md for the keys) or built
 * directly by tests and by the certification/adaptation layers, which vary a few fields of
 * a base scene.  They are plain values: copy them freely, no pointers inside.
 */
#ifndef CU_CONFIG_H
#define CU_CONFIG_H

#include "error.h"

#define CU_MAX_CHAMBERS 4
#define CU_NAME_MAX 128
#define CU_PATH_MAX 1024

typedef struct {
    char name[CU_NAME_MAX];
    double height_m;       /* chamber height at rest */
    double dead_volume_m3; /* volume left when the chamber is fully pressed flat (> 0 keeps p finite) */
} cu_chamber;

typedef struct {
    char name[CU_NAME_MAX];
    char manufacturer[CU_NAME_MAX]; /* "" when not given */
    double width_m, length_m, height_m; /* outer size; landing area = width x length */
    double mass_kg;                     /* cushion's own mass (tip-over, ground reaction) */
    /* tip-over body (docs/model.md Sec. 11); 0 = derived from the geometry and the mass */
    double com_height_m;                /* centre of mass above the base */
    double gyration_radius_m;           /* about the centre of mass, axis parallel to a base edge */
    int n_chambers;                     /* 1..CU_MAX_CHAMBERS, stacked top (0) to bottom */
    cu_chamber chamber[CU_MAX_CHAMBERS];

    /* Bulkhead openings between every pair of adjacent chambers (both directions). */
    double bulkhead_area_m2; /* 0: closed bulkhead (no flow path) */
    double bulkhead_cd;

    /* Side vents: one chamber, total area of all vents together, set per scene in [min, max]. */
    int vent_chamber;          /* index into chamber[] */
    int vent_count;            /* number of vents (informative: the area is the total) */
    double vent_area_min_m2, vent_area_max_m2;
    double vent_cd;

    /* Leakage through seams and fabric, both directions, to ambient; already an effective
     * area (discharge coefficient 1), split over the chambers in proportion to their height. */
    int has_leakage;
    double leakage_area_m2;

    /* One-way inlet valves: ambient into inlet_chamber only, when that chamber is below ambient. */
    int has_inlet;
    double inlet_area_m2, inlet_cd;
    int inlet_chamber;

    /* Inflated frame around the top edges (tip-over model, edge impacts). */
    double frame_tube_diameter_m;
    double frame_pressure_Pa; /* gauge */

    double initial_overpressure_Pa; /* gauge pressure of every chamber at the moment of impact */
    double fabric_thickness_m;      /* one sheet; (n_chambers + 1) sheets lie between body and ground */
    double funnel_slope;            /* slope dz/dr of the top sheet around the impactor (see docs/model.md) */
} cu_cushion;

typedef struct {
    double pressure_Pa;
    double temperature_K;
    double gravity_m_s2;
    double gamma;              /* ratio of specific heats of air */
    double gas_constant_J_kgK; /* specific gas constant of air */
} cu_ambient;

typedef enum { CU_SHAPE_SPHERE = 0, CU_SHAPE_PLATE = 1 } cu_shape;

typedef struct {
    cu_shape shape;
    double mass_kg;
    double radius_m;          /* sphere */
    double width_m, length_m; /* plate, edges parallel to the cushion's */
} cu_impactor;

typedef enum {
    CU_METHOD_AUTO = 0,
    CU_METHOD_RK8PD,
    CU_METHOD_RKCK,
    CU_METHOD_RKF45,
    CU_METHOD_MSADAMS,
    CU_METHOD_MSBDF,
    CU_METHOD_RK4IMP,
    CU_METHOD_BSIMP,
    CU_METHOD_COUNT
} cu_method;

typedef struct {
    cu_method method;
    double rtol;               /* relative tolerance; absolute tolerances are rtol x a per-state scale */
    long max_steps;            /* a run needing more steps is a failure */
    double max_time_s;         /* end of the simulated time after impact */
    double max_step_s;         /* cap on the step (cu_solver_step_cap_s) */
    int max_step_auto;         /* 1: max_step is the default's, and the cap widens with a tolerance
                                * looser than 1e-7; 0: the scene or the caller set it, no widening */
    double flow_reg_dp_Pa;     /* orifice-law regularisation width near dp = 0 */
} cu_solver_opts;

/* What a scene asks for; anything not asked for is not computed. */
enum {
    CU_OUT_SUMMARY = 1u << 0,
    CU_OUT_TIMESERIES = 1u << 1,
};

typedef enum { CU_DROP_HEIGHT = 0, CU_DROP_HEIGHT_ABOVE_TOP, CU_DROP_VELOCITY } cu_drop_kind;

typedef struct {
    char name[CU_NAME_MAX];
    char path[CU_PATH_MAX];         /* scene file ("" when built in code) */
    char cushion_path[CU_PATH_MAX]; /* resolved cushion file ("" when inline) */
    cu_cushion cushion;
    cu_ambient ambient;
    cu_impactor impactor;

    /* Impact point relative to the centre of the landing area (x along width, y along length). */
    double pos_x_m, pos_y_m;

    cu_drop_kind drop_kind;
    double drop_value;           /* the given height (m) or velocity (m/s) */
    double impact_velocity_m_s;  /* vertical speed at first contact with the top sheet (resolved) */
    double horizontal_velocity_m_s;

    double ground_slope_rad;
    double ground_friction;

    double vent_area_m2;         /* resolved; within [vent_area_min_m2, vent_area_max_m2] */
    cu_solver_opts solver;
    unsigned outputs;
} cu_scene;

/* Defaults used when a key is absent (documented in README.md). */
void cu_ambient_default(cu_ambient *amb);
void cu_solver_default(cu_solver_opts *opts);

/* Load a scene file; the cushion file it names is read too.  CU_EINPUT with err filled
 * (file, line, column, field, what was expected) on any problem. */
cu_status cu_scene_load(const char *path, cu_scene *scene, cu_error *err);

/* Load a cushion file (keys "cushion" and optionally "ambient"). amb may be NULL. */
cu_status cu_cushion_load(const char *path, cu_cushion *cushion, cu_ambient *amb, cu_error *err);

/* Impact speed at the top sheet for a free fall from rest (no air drag: conservative). */
double cu_drop_impact_velocity(cu_drop_kind kind, double value, double cushion_height_m,
                               double gravity_m_s2);

const char *cu_method_name(cu_method m);
int cu_method_from_name(const char *name, cu_method *m); /* 0 ok, -1 unknown */

#endif
