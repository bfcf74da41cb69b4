/* standard.h -- a certification standard as data: criteria, limits, limit curves, declared-data
 * checks, the test matrix and the numerical-verdict policy (keys: docs/certify.md).
 *
 * Every number of a standard file carries its provenance, written as a mapping
 *     {value: 80 g, source: "the paper, Sec. 2.1, citing DIN 14151-3", status: secondary}
 * with status verified | secondary | assumed; a bare number is an error, and so is a dimensional
 * value written without its unit.  Accelerations are in g (multiples of the standard's gravity).
 * Nothing in the code is specific to one standard: the regions, the clip duration, the curves
 * and the matrix all come from the file.
 *
 * The loader flattens the criteria into one list of limits (cu_std_limit), each with a stable id
 * such as "clip_acceleration.chest", "envelope.din_3ms_chest", "hic15",
 * "ground_contact.min_clearance" or "tip_over.min_stability_margin"; a certification case
 * overrides limits by these ids and the results report one check per limit.
 *
 * A cu_standard is large (limit curves of up to CU_LIMIT_MAX_POINTS points): allocate it on the
 * heap.  It holds no pointers; copy it freely.
 */
#ifndef CU_STANDARD_H
#define CU_STANDARD_H

#include <stddef.h>

#include "config.h"
#include "config_load.h"
#include "envelope.h"
#include "error.h"

#define CU_STD_TEXT 512
#define CU_STD_ID 64
#define CU_STD_MAX_REGIONS 8
#define CU_STD_MAX_CURVES 16
#define CU_STD_MAX_LIMITS (CU_STD_MAX_REGIONS + CU_STD_MAX_CURVES + 8)
#define CU_STD_MAX_DECLARED 16
#define CU_STD_MAX_AXIS 32
#define CU_STD_MAX_LOADS 256
#define CU_STD_MAX_GRID 1024

typedef enum { CU_PROV_VERIFIED = 0, CU_PROV_SECONDARY, CU_PROV_ASSUMED } cu_prov_status;
const char *cu_prov_status_name(cu_prov_status s); /* "verified", "secondary", "assumed" */

/* Where a number comes from; file position for messages and reports. */
typedef struct {
    char source[CU_STD_TEXT];
    cu_prov_status status;
    /* who made an assumption (the project, a named engineer, the manufacturer); optional, but
     * "assumed" without it is shown as "by: not stated" in the dossier (issue 11, provenance) */
    char by[CU_STD_ID * 2];
    int line, column;
} cu_provenance;

/* A number with its provenance, in SI (accelerations in g). */
typedef struct {
    double value;
    cu_provenance prov;
} cu_std_value;

typedef enum { CU_CLIP_CONTINUOUS = 0, CU_CLIP_CUMULATIVE = 1 } cu_clip_kind;
const char *cu_clip_kind_name(cu_clip_kind k); /* "continuous", "cumulative" */

typedef enum {
    CU_LIM_CLIP = 0,   /* clip acceleration at the criterion's duration <= a region's limit (g) */
    CU_LIM_ENVELOPE,   /* clip curve <= a limit curve; the figure is the smallest margin (g) */
    CU_LIM_HIC15,      /* HIC15 <= limit */
    CU_LIM_HIC36,      /* HIC36 <= limit */
    CU_LIM_CLEARANCE,  /* minimum clearance >= limit (m); ground contact violates it */
    CU_LIM_STABILITY   /* minimum stability margin >= limit (dimensionless); tipping violates it */
} cu_limit_kind;

typedef struct {
    char id[CU_STD_ID * 2];    /* "clip_acceleration.chest" */
    char criterion[CU_STD_ID]; /* "clip_acceleration", "envelope", "hic15", ... */
    cu_limit_kind kind;
    int deciding;              /* part of the verdict (before the region rule below) */
    int applies;               /* 0: a body region the lumped acceleration is not held against */
    int region;                /* CLIP, ENVELOPE: index into regions, -1 = the whole body */
    int curve;                 /* ENVELOPE: index into curves, else -1 */
    int lower;                 /* 1: the figure must be >= value; 0: <= value */
    double value;              /* SI or g; NaN for ENVELOPE (the curve is the limit) */
    char unit[16];             /* "g", "m", "" */
    cu_provenance prov;
    /* set by a case's override */
    int overridden;
    double original_value;
    int original_deciding;
    cu_provenance original_prov;
    char override_reason[CU_STD_TEXT];
} cu_std_limit;

typedef struct {
    char id[CU_STD_ID];
    char region_name[CU_STD_ID];  /* "" = whole body */
    int derived_from;             /* 0, or 15 / 36: derived from that HIC criterion */
    cu_provenance prov;           /* one provenance for all points of the curve */
    cu_limit_curve curve;         /* name, deciding, interpolation, points; status = prov status */
} cu_std_curve;

typedef enum {
    CU_DECL_CUSHION_MASS = 0, /* kg */
    CU_DECL_LANDING_WIDTH,    /* m */
    CU_DECL_LANDING_LENGTH,   /* m */
    CU_DECL_LANDING_AREA,     /* m^2 */
    CU_DECL_HEIGHT            /* m */
} cu_decl_quantity;
const char *cu_decl_quantity_name(cu_decl_quantity q);

typedef struct {
    char id[CU_STD_ID * 2];  /* "declared.cushion_mass" */
    cu_decl_quantity quantity;
    int has_min, has_max;
    cu_std_value min, max;
} cu_std_declared;

/* One load of the matrix: a mass and how it arrives (drop height, fall, or velocity). */
typedef struct {
    char name[CU_STD_ID];
    cu_std_value mass;     /* kg */
    cu_drop_kind drop_kind;
    cu_std_value drop;     /* m or m/s, per drop_kind */
} cu_std_load;

typedef struct {
    char name[CU_STD_ID];
    cu_position pos;
    cu_provenance prov;    /* of the distance or coordinates; of the choice for the centre */
} cu_std_position;

typedef struct {
    char name[CU_STD_ID];
    cu_impactor imp;       /* mass_kg unused (comes from the load) */
    cu_provenance prov[2]; /* radius, or width and length */
} cu_std_impactor;

typedef struct {
    char path[CU_PATH_MAX];
    char name[CU_NAME_MAX];
    char edition[CU_NAME_MAX];
    char description[CU_STD_TEXT];
    cu_std_value gravity;            /* m/s^2: the g unit, and the free fall of the matrix */

    /* clip_acceleration */
    int has_clip;
    cu_clip_kind clip_kind;
    cu_provenance clip_kind_prov;
    cu_std_value clip_duration;      /* s */
    int lumped_lowest;               /* 1: held against every region */
    int lumped_region;               /* else the region index */
    cu_provenance lumped_prov;
    int n_regions;
    char region_name[CU_STD_MAX_REGIONS][CU_STD_ID];

    /* envelope */
    int has_envelope;
    cu_clip_kind envelope_clip_kind; /* the clip criterion's definition unless the envelope says */
    int n_curves;
    cu_std_curve curves[CU_STD_MAX_CURVES];
    size_t n_grid;                   /* durations of the clip curve: cu_envelope_grid of the curves */
    double grid_s[CU_STD_MAX_GRID];

    /* all limits, flattened, in file order of the criteria */
    int n_limits;
    cu_std_limit limits[CU_STD_MAX_LIMITS];

    int n_declared;
    cu_std_declared declared[CU_STD_MAX_DECLARED];

    /* matrix: loads x positions x impactors */
    int loads_factorial;             /* 1: built from masses x drops */
    int n_masses, n_drops;           /* when factorial */
    int n_loads;
    cu_std_load loads[CU_STD_MAX_LOADS];
    int n_positions;
    cu_std_position positions[CU_STD_MAX_AXIS];
    int n_impactors;
    cu_std_impactor impactors[CU_STD_MAX_AXIS];
    cu_std_value horizontal_velocity; /* m/s, default 0 */
    cu_std_value ground_slope;        /* rad, default 0 */
    cu_std_value ground_friction;     /* default 0.3 */
    int has_edge;                     /* matrix.edge_distance given: positions[] ends with "edge" */
    cu_std_value edge_distance;       /* m from the right wall */

    /* numerical-verdict policy */
    cu_std_value energy_residual_max; /* relative */
    cu_std_value error_factor;        /* PASS needs margin > error_factor x error */
    cu_provenance error_estimate_prov;
} cu_standard;

/* Load and validate a standard file.  CU_EINPUT with file:line:col, field and what was expected
 * on any problem: unknown keys or criteria, a number without provenance, a dimensional value
 * without its unit, an empty matrix, a bad curve, ... */
cu_status cu_standard_load(const char *path, cu_standard *std, cu_error *err);

/* The same from YAML text in memory (name is used as the file name in messages). */
cu_status cu_standard_load_string(const char *text, size_t len, const char *name, cu_standard *std,
                                  cu_error *err);

/* Index of the limit with this id, -1 when none. */
int cu_standard_find_limit(const cu_standard *std, const char *id);

/* Does the limit take part in the verdict (deciding and, for a region, held against)? */
int cu_std_limit_decides(const cu_std_limit *l);

/* Number of scenes of the full matrix. */
size_t cu_standard_matrix_size(const cu_standard *std);

#endif
