/* config_load.c -- cushion and scene files -> validated config structs (keys: docs/input.md). */
#include "config_load.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "validity.h"

#define TRY(expr)                                                                                   \
    do {                                                                                            \
        cu_status try_st_ = (expr);                                                                 \
        if (try_st_ != CU_OK)                                                                       \
            return try_st_;                                                                         \
    } while (0)

#define PI 3.14159265358979323846

/* Chamber heights are written to the millimetre; anything beyond is a typo, not rounding. */
#define HEIGHT_SUM_TOL_M 1e-3
/* A chamber's volume when pressed flat, as a fraction of its volume at rest, when not given. */
#define DEAD_VOLUME_FRACTION 0.005
/* Slack for "on the landing area" so that an impact exactly at a wall survives rounding. */
#define EDGE_TOL_M 1e-9

static const char *const method_names[] = {"auto",    "rk8pd", "rkck",   "rkf45", "msadams",
                                           "msbdf",   "rk4imp", "bsimp", NULL};
static const char *const side_names[] = {"right", "left", "front", "back", NULL};

/* ---- defaults and small helpers -------------------------------------------------------- */

void cu_ambient_default(cu_ambient *amb)
{
    amb->pressure_Pa = 101325.0;
    amb->temperature_K = 293.15;
    amb->gravity_m_s2 = 9.81;
    amb->gamma = 1.4;
    amb->gas_constant_J_kgK = 287.05;
}

void cu_solver_default(cu_solver_opts *opts)
{
    opts->method = CU_METHOD_AUTO;
    opts->rtol = 1e-8;
    opts->max_steps = 200000;
    opts->max_time_s = 2.0;
    opts->max_step_s = 2e-3; /* and at most 1/50 of the pulse's time scale (cu_solver_step_cap_s) */
    opts->max_step_auto = 1; /* both widen at a tolerance looser than 1e-7 */
    opts->flow_reg_dp_Pa = 10.0;
}

const char *cu_method_name(cu_method m)
{
    if ((int)m < 0 || m >= CU_METHOD_COUNT)
        return "unknown";
    return method_names[m];
}

int cu_method_from_name(const char *name, cu_method *m)
{
    for (int i = 0; i < CU_METHOD_COUNT; i++)
        if (name && !strcmp(name, method_names[i])) {
            *m = (cu_method)i;
            return 0;
        }
    return -1;
}

const char *cu_side_name(cu_side s)
{
    if ((int)s < 0 || s > CU_SIDE_BACK)
        return "unknown";
    return side_names[s];
}

double cu_drop_impact_velocity(cu_drop_kind kind, double value, double cushion_height_m, double gravity_m_s2)
{
    double fall_m;
    switch (kind) {
    case CU_DROP_HEIGHT:
        fall_m = value - cushion_height_m;
        break;
    case CU_DROP_HEIGHT_ABOVE_TOP:
        fall_m = value;
        break;
    case CU_DROP_VELOCITY:
        return value;
    default:
        return NAN;
    }
    if (!(fall_m >= 0.0) || !(gravity_m_s2 > 0.0))
        return NAN;
    return sqrt(2.0 * gravity_m_s2 * fall_m);
}

/* A mapping or nothing: optional sub-blocks such as `ground:` may be left out. */
static cu_status expect_map_or_absent(const cu_ynode *n, cu_error *err)
{
    if (!cu_ynode_present(n))
        return CU_OK;
    return cu_ynode_expect(n, CU_YMAPPING, err);
}

static cu_status required_map(const cu_ynode *parent, const char *key, cu_ynode *out, cu_error *err)
{
    TRY(cu_ymap_get(parent, key, CU_REQUIRED, out, err));
    return cu_ynode_expect(out, CU_YMAPPING, err);
}

static cu_status optional_map(const cu_ynode *parent, const char *key, cu_ynode *out, cu_error *err)
{
    TRY(cu_ymap_get(parent, key, CU_OPTIONAL, out, err));
    return expect_map_or_absent(out, err);
}

/* The value of map.key inside the model's validity domain (validity.h), or an error at the key. */
static cu_status in_domain(const cu_ynode *map, const char *key, cu_valid_what what, double value, cu_error *err)
{
    char msg[CU_ERR_TEXT - 64];
    if (cu_validity_check(what, value, msg, sizeof msg) == 0)
        return CU_OK;
    cu_ynode n = cu_ymap_find(map, key);
    return cu_ynode_error(cu_ynode_present(&n) ? &n : map, err, "%s", msg);
}

static cu_status nonempty_name(const cu_ynode *map, const char *key, cu_yneed need, char *buf, size_t size,
                               cu_error *err)
{
    TRY(cu_ymap_string(map, key, need, buf, size, err));
    cu_ynode n = cu_ymap_find(map, key);
    if (cu_ynode_present(&n) && !buf[0])
        return cu_ynode_error(&n, err, "expected a non-empty name");
    return CU_OK;
}

#define CD_RANGE CU_RANGE(0.0, 1.0, CU_MIN_EXCL)

/* ---- ambient, solver ------------------------------------------------------------------- */

cu_status cu_ambient_from_node(const cu_ynode *node, cu_ambient *amb, cu_error *err)
{
    static const char *const keys[] = {"pressure", "temperature", "gravity", "gamma", "gas_constant", NULL};
    TRY(expect_map_or_absent(node, err));
    TRY(cu_ymap_check_keys(node, keys, err));
    TRY(cu_ymap_quantity(node, "pressure", CU_OPTIONAL, CU_DIM_PRESSURE, CU_POSITIVE, &amb->pressure_Pa, err));
    TRY(in_domain(node, "pressure", CU_VALID_AMBIENT_PRESSURE, amb->pressure_Pa, err));
    TRY(cu_ymap_quantity(node, "temperature", CU_OPTIONAL, CU_DIM_TEMPERATURE, CU_POSITIVE,
                         &amb->temperature_K, err));
    TRY(in_domain(node, "temperature", CU_VALID_TEMPERATURE, amb->temperature_K, err));
    TRY(cu_ymap_quantity(node, "gravity", CU_OPTIONAL, CU_DIM_ACCEL, CU_POSITIVE, &amb->gravity_m_s2, err));
    TRY(cu_ymap_number(node, "gamma", CU_OPTIONAL, CU_RANGE(1.0, INFINITY, CU_MIN_EXCL), &amb->gamma, err));
    TRY(cu_ymap_quantity(node, "gas_constant", CU_OPTIONAL, CU_DIM_GAS_CONSTANT, CU_POSITIVE,
                         &amb->gas_constant_J_kgK, err));
    return CU_OK;
}

cu_status cu_solver_from_node(const cu_ynode *node, cu_solver_opts *o, cu_error *err)
{
    static const char *const keys[] = {"method",   "rtol",     "max_steps", "max_time",
                                       "max_step", "flow_regularisation", NULL};
    TRY(expect_map_or_absent(node, err));
    TRY(cu_ymap_check_keys(node, keys, err));
    int m = (int)o->method;
    TRY(cu_ymap_enum(node, "method", CU_OPTIONAL, method_names, &m, err));
    o->method = (cu_method)m;
    TRY(cu_ymap_number(node, "rtol", CU_OPTIONAL, CU_RANGE(0.0, 1e-2, CU_MIN_EXCL), &o->rtol, err));
    TRY(cu_ymap_int(node, "max_steps", CU_OPTIONAL, 1, LONG_MAX, &o->max_steps, err));
    TRY(cu_ymap_quantity(node, "max_time", CU_OPTIONAL, CU_DIM_TIME, CU_POSITIVE, &o->max_time_s, err));
    cu_ynode ms = cu_ymap_find(node, "max_step");
    if (cu_ynode_present(&ms))
        o->max_step_auto = 0; /* the scene's own cap is a hard one */
    TRY(cu_ymap_quantity(node, "max_step", CU_OPTIONAL, CU_DIM_TIME, CU_POSITIVE, &o->max_step_s, err));
    TRY(cu_ymap_quantity(node, "flow_regularisation", CU_OPTIONAL, CU_DIM_PRESSURE, CU_POSITIVE,
                         &o->flow_reg_dp_Pa, err));
    return CU_OK;
}

/* ---- cushion --------------------------------------------------------------------------- */

static int find_chamber(const cu_cushion *c, const char *name)
{
    for (int i = 0; i < c->n_chambers; i++)
        if (!strcmp(c->chamber[i].name, name))
            return i;
    return -1;
}

static cu_status chamber_ref(const cu_ynode *map, const char *key, cu_yneed need, const cu_cushion *c,
                             int *index, cu_error *err)
{
    char name[CU_NAME_MAX];
    TRY(cu_ymap_string(map, key, need, name, sizeof name, err));
    cu_ynode n = cu_ymap_find(map, key);
    if (!cu_ynode_present(&n))
        return CU_OK;
    int k = find_chamber(c, name);
    if (k < 0) {
        char list[CU_MAX_CHAMBERS * (CU_NAME_MAX + 2)];
        size_t len = 0;
        list[0] = '\0';
        for (int i = 0; i < c->n_chambers; i++) {
            size_t nl = strlen(c->chamber[i].name);
            if (len + nl + 3 >= sizeof list)
                break;
            if (i) {
                memcpy(list + len, ", ", 2);
                len += 2;
            }
            memcpy(list + len, c->chamber[i].name, nl + 1);
            len += nl;
        }
        return cu_ynode_error(&n, err, "expected the name of a chamber (%s), got '%s'", list, name);
    }
    *index = k;
    return CU_OK;
}

static cu_status load_chambers(const cu_ynode *cmap, cu_cushion *c, cu_error *err)
{
    static const char *const keys[] = {"name", "height", "dead_volume", NULL};
    cu_ynode seq;
    TRY(cu_ymap_get(cmap, "chambers", CU_REQUIRED, &seq, err));
    TRY(cu_ynode_expect(&seq, CU_YSEQUENCE, err));
    size_t n = cu_yseq_size(&seq);
    if (n < 1 || n > CU_MAX_CHAMBERS)
        return cu_ynode_error(&seq, err, "expected 1 to %d chambers (top to bottom), got %zu", CU_MAX_CHAMBERS, n);
    c->n_chambers = (int)n;
    double sum = 0.0;
    for (size_t i = 0; i < n; i++) {
        cu_ynode ch = cu_yseq_item(&seq, i);
        TRY(cu_ynode_expect(&ch, CU_YMAPPING, err));
        TRY(cu_ymap_check_keys(&ch, keys, err));
        cu_chamber *cc = &c->chamber[i];
        TRY(nonempty_name(&ch, "name", CU_REQUIRED, cc->name, sizeof cc->name, err));
        for (size_t j = 0; j < i; j++)
            if (!strcmp(c->chamber[j].name, cc->name)) {
                cu_ynode nn = cu_ymap_find(&ch, "name");
                return cu_ynode_error(&nn, err, "expected a name not used by another chamber, got '%s' again",
                                      cc->name);
            }
        TRY(cu_ymap_quantity(&ch, "height", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &cc->height_m, err));
        TRY(in_domain(&ch, "height", CU_VALID_CUSHION_HEIGHT, cc->height_m, err));
        double vol = c->width_m * c->length_m * cc->height_m;
        cc->dead_volume_m3 = DEAD_VOLUME_FRACTION * vol;
        TRY(cu_ymap_quantity(&ch, "dead_volume", CU_OPTIONAL, CU_DIM_VOLUME, CU_RANGE(0.0, vol, CU_MIN_EXCL | CU_MAX_EXCL),
                             &cc->dead_volume_m3, err));
        sum += cc->height_m;
    }
    if (fabs(sum - c->height_m) > HEIGHT_SUM_TOL_M)
        return cu_ynode_error(&seq, err,
                              "expected chamber heights that add up to size.height = %.6g m (within 1 mm), "
                              "got %.6g m", c->height_m, sum);
    return CU_OK;
}

cu_status cu_cushion_from_node(const cu_ynode *node, cu_cushion *c, cu_error *err)
{
    static const char *const keys[] = {"name",         "manufacturer", "size",   "mass",
                                       "chambers",     "bulkhead",     "vents",  "leakage",
                                       "inlet_valves", "frame",        "initial_overpressure",
                                       "fabric_thickness", "top_sheet", "centre_of_mass_height",
                                       "radius_of_gyration", NULL};
    static const char *const size_keys[] = {"width", "length", "height", NULL};
    static const char *const bulk_keys[] = {"opening_area", "discharge_coefficient", NULL};
    static const char *const vent_keys[] = {"chamber", "count", "area", "discharge_coefficient", NULL};
    static const char *const range_keys[] = {"min", "max", NULL};
    static const char *const leak_keys[] = {"effective_area", NULL};
    static const char *const inlet_keys[] = {"area", "discharge_coefficient", "chamber", NULL};
    static const char *const frame_keys[] = {"tube_diameter", "pressure", NULL};
    static const char *const top_keys[] = {"funnel_slope", NULL};

    memset(c, 0, sizeof *c);
    TRY(cu_ynode_expect(node, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(node, keys, err));
    TRY(nonempty_name(node, "name", CU_REQUIRED, c->name, sizeof c->name, err));
    TRY(cu_ymap_string(node, "manufacturer", CU_OPTIONAL, c->manufacturer, sizeof c->manufacturer, err));

    cu_ynode size;
    TRY(required_map(node, "size", &size, err));
    TRY(cu_ymap_check_keys(&size, size_keys, err));
    TRY(cu_ymap_quantity(&size, "width", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &c->width_m, err));
    TRY(cu_ymap_quantity(&size, "length", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &c->length_m, err));
    TRY(cu_ymap_quantity(&size, "height", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &c->height_m, err));
    TRY(in_domain(&size, "width", CU_VALID_CUSHION_SIZE, c->width_m, err));
    TRY(in_domain(&size, "length", CU_VALID_CUSHION_SIZE, c->length_m, err));
    TRY(in_domain(&size, "height", CU_VALID_CUSHION_HEIGHT, c->height_m, err));
    TRY(cu_ymap_quantity(node, "mass", CU_REQUIRED, CU_DIM_MASS, CU_POSITIVE, &c->mass_kg, err));
    TRY(in_domain(node, "mass", CU_VALID_CUSHION_MASS, c->mass_kg, err));
    TRY(load_chambers(node, c, err));
    TRY(cu_ymap_quantity(node, "centre_of_mass_height", CU_OPTIONAL, CU_DIM_LENGTH,
                         CU_RANGE(0.0, c->height_m, CU_MIN_EXCL | CU_MAX_EXCL), &c->com_height_m, err));
    TRY(cu_ymap_quantity(node, "radius_of_gyration", CU_OPTIONAL, CU_DIM_LENGTH, CU_POSITIVE,
                         &c->gyration_radius_m, err));

    cu_ynode bulk;
    TRY(cu_ymap_get(node, "bulkhead", c->n_chambers > 1 ? CU_REQUIRED : CU_OPTIONAL, &bulk, err));
    if (c->n_chambers == 1) {
        if (cu_ynode_present(&bulk))
            return cu_ynode_error(&bulk, err, "a single-chamber cushion has no bulkhead; remove this key");
    } else {
        TRY(cu_ynode_expect(&bulk, CU_YMAPPING, err));
        TRY(cu_ymap_check_keys(&bulk, bulk_keys, err));
        TRY(cu_ymap_quantity(&bulk, "opening_area", CU_REQUIRED, CU_DIM_AREA, CU_NONNEG, &c->bulkhead_area_m2, err));
        TRY(cu_ymap_number(&bulk, "discharge_coefficient", CU_REQUIRED, CD_RANGE, &c->bulkhead_cd, err));
    }

    cu_ynode vents, area;
    TRY(required_map(node, "vents", &vents, err));
    TRY(cu_ymap_check_keys(&vents, vent_keys, err));
    TRY(chamber_ref(&vents, "chamber", CU_REQUIRED, c, &c->vent_chamber, err));
    long count = 0;
    TRY(cu_ymap_int(&vents, "count", CU_REQUIRED, 1, INT_MAX, &count, err));
    c->vent_count = (int)count;
    TRY(required_map(&vents, "area", &area, err));
    TRY(cu_ymap_check_keys(&area, range_keys, err));
    TRY(cu_ymap_quantity(&area, "min", CU_REQUIRED, CU_DIM_AREA, CU_NONNEG, &c->vent_area_min_m2, err));
    TRY(cu_ymap_quantity(&area, "max", CU_REQUIRED, CU_DIM_AREA, CU_NONNEG, &c->vent_area_max_m2, err));
    if (c->vent_area_max_m2 < c->vent_area_min_m2) {
        cu_ynode mx = cu_ymap_find(&area, "max");
        return cu_ynode_error(&mx, err, "expected max >= min (%.6g m^2), got '%s'", c->vent_area_min_m2,
                              cu_ynode_text(&mx));
    }
    TRY(cu_ymap_number(&vents, "discharge_coefficient", CU_REQUIRED, CD_RANGE, &c->vent_cd, err));

    cu_ynode leak;
    TRY(optional_map(node, "leakage", &leak, err));
    if (cu_ynode_present(&leak)) {
        TRY(cu_ymap_check_keys(&leak, leak_keys, err));
        TRY(cu_ymap_quantity(&leak, "effective_area", CU_REQUIRED, CU_DIM_AREA, CU_NONNEG, &c->leakage_area_m2, err));
        c->has_leakage = 1;
    }

    cu_ynode inlet;
    TRY(optional_map(node, "inlet_valves", &inlet, err));
    if (cu_ynode_present(&inlet)) {
        TRY(cu_ymap_check_keys(&inlet, inlet_keys, err));
        TRY(cu_ymap_quantity(&inlet, "area", CU_REQUIRED, CU_DIM_AREA, CU_NONNEG, &c->inlet_area_m2, err));
        c->inlet_cd = 0.6;
        TRY(cu_ymap_number(&inlet, "discharge_coefficient", CU_OPTIONAL, CD_RANGE, &c->inlet_cd, err));
        c->inlet_chamber = c->vent_chamber;
        TRY(chamber_ref(&inlet, "chamber", CU_OPTIONAL, c, &c->inlet_chamber, err));
        c->has_inlet = 1;
    }

    cu_ynode frame;
    TRY(required_map(node, "frame", &frame, err));
    TRY(cu_ymap_check_keys(&frame, frame_keys, err));
    double half_side = 0.5 * fmin(c->width_m, c->length_m);
    TRY(cu_ymap_quantity(&frame, "tube_diameter", CU_REQUIRED, CU_DIM_LENGTH,
                         CU_RANGE(0.0, fmin(half_side, c->height_m), CU_MIN_EXCL | CU_MAX_EXCL),
                         &c->frame_tube_diameter_m, err));
    TRY(cu_ymap_quantity(&frame, "pressure", CU_REQUIRED, CU_DIM_PRESSURE, CU_POSITIVE, &c->frame_pressure_Pa, err));
    TRY(in_domain(&frame, "pressure", CU_VALID_FRAME_PRESSURE, c->frame_pressure_Pa, err));

    c->initial_overpressure_Pa = 0.0;
    TRY(cu_ymap_quantity(node, "initial_overpressure", CU_OPTIONAL, CU_DIM_PRESSURE, CU_NONNEG,
                         &c->initial_overpressure_Pa, err));
    TRY(in_domain(node, "initial_overpressure", CU_VALID_OVERPRESSURE, c->initial_overpressure_Pa, err));
    c->fabric_thickness_m = 1e-3;
    TRY(cu_ymap_quantity(node, "fabric_thickness", CU_OPTIONAL, CU_DIM_LENGTH, CU_NONNEG,
                         &c->fabric_thickness_m, err));
    if ((c->n_chambers + 1) * c->fabric_thickness_m >= c->height_m) {
        cu_ynode ft = cu_ymap_find(node, "fabric_thickness");
        return cu_ynode_error(&ft, err, "expected %d sheets of fabric to be thinner than size.height (%.6g m), got %.6g m each",
                              c->n_chambers + 1, c->height_m, c->fabric_thickness_m);
    }

    cu_ynode top;
    TRY(optional_map(node, "top_sheet", &top, err));
    TRY(cu_ymap_check_keys(&top, top_keys, err));
    c->funnel_slope = 1.0;
    TRY(cu_ymap_number(&top, "funnel_slope", CU_OPTIONAL, CU_POSITIVE, &c->funnel_slope, err));
    return CU_OK;
}

/* A whole cushion file: `cushion:` and optionally `ambient:`. */
static cu_status cushion_file(const char *path, const cu_ynode *ref, cu_cushion *c, cu_ambient *amb,
                              cu_error *err)
{
    static const char *const keys[] = {"cushion", "ambient", NULL};
    cu_ydoc *doc;
    TRY(cu_yaml_load(path, ref, &doc, err));
    cu_ynode root = cu_yaml_root(doc), cn, an;
    cu_status st = cu_ynode_expect(&root, CU_YMAPPING, err);
    if (!st)
        st = cu_ymap_check_keys(&root, keys, err);
    if (!st)
        st = cu_ymap_get(&root, "cushion", CU_REQUIRED, &cn, err);
    if (!st)
        st = cu_cushion_from_node(&cn, c, err);
    if (!st)
        st = cu_ymap_get(&root, "ambient", CU_OPTIONAL, &an, err);
    if (!st) {
        cu_ambient tmp;
        cu_ambient_default(&tmp);
        if (amb)
            tmp = *amb;
        st = cu_ambient_from_node(&an, &tmp, err);
        if (!st && amb)
            *amb = tmp;
    }
    cu_yaml_free(doc);
    return st;
}

cu_status cu_cushion_load(const char *path, cu_cushion *cushion, cu_ambient *amb, cu_error *err)
{
    cu_error_clear(err);
    if (amb)
        cu_ambient_default(amb);
    return cushion_file(path, NULL, cushion, amb, err);
}

static void dir_join(const char *dir, const char *rel, char *out, size_t size, int *too_long)
{
    int n;
    if (rel[0] == '/' || !dir[0])
        n = snprintf(out, size, "%s", rel);
    else
        n = snprintf(out, size, "%s/%s", dir, rel);
    *too_long = n < 0 || (size_t)n >= size;
}

cu_status cu_cushion_ref_from_node(const cu_ynode *node, const char *base_dir, cu_cushion *cushion,
                                   cu_ambient *file_amb, char *path_out, size_t path_size, cu_error *err)
{
    cu_ykind k = cu_ynode_kind(node);
    if (k == CU_YMAPPING) {
        if (path_out && path_size)
            path_out[0] = '\0';
        return cu_cushion_from_node(node, cushion, err);
    }
    if (k != CU_YSCALAR) {
        char got[96];
        cu_ynode_describe(node, got, sizeof got);
        return cu_ynode_error(node, err, "expected a cushion file name or an inline cushion mapping, got %s", got);
    }
    const char *rel = cu_ynode_text(node);
    if (!rel[0])
        return cu_ynode_error(node, err, "expected a cushion file name, got an empty text");
    char resolved[CU_PATH_MAX];
    int too_long;
    if (base_dir) {
        dir_join(base_dir, rel, resolved, sizeof resolved, &too_long);
    } else {
        too_long = cu_yaml_resolve_path(cu_yaml_file(node->doc), rel, resolved, sizeof resolved) != 0;
    }
    if (too_long)
        return cu_ynode_error(node, err, "the cushion file path is too long");
    TRY(cushion_file(resolved, node, cushion, file_amb, err));
    if (path_out && path_size)
        snprintf(path_out, path_size, "%s", resolved);
    return CU_OK;
}

/* ---- impactor, position ---------------------------------------------------------------- */

cu_status cu_impactor_from_node(const cu_ynode *node, cu_impactor *imp, cu_error *err)
{
    static const char *const shapes[] = {"sphere", "plate", NULL};
    static const char *const sphere_keys[] = {"shape", "mass", "radius", NULL};
    static const char *const plate_keys[] = {"shape", "mass", "width", "length", NULL};
    memset(imp, 0, sizeof *imp);
    TRY(cu_ynode_expect(node, CU_YMAPPING, err));
    int shape = 0;
    TRY(cu_ymap_enum(node, "shape", CU_REQUIRED, shapes, &shape, err));
    imp->shape = (cu_shape)shape;
    TRY(cu_ymap_check_keys(node, imp->shape == CU_SHAPE_SPHERE ? sphere_keys : plate_keys, err));
    TRY(cu_ymap_quantity(node, "mass", CU_REQUIRED, CU_DIM_MASS, CU_POSITIVE, &imp->mass_kg, err));
    TRY(in_domain(node, "mass", CU_VALID_BODY_MASS, imp->mass_kg, err));
    if (imp->shape == CU_SHAPE_SPHERE) {
        TRY(cu_ymap_quantity(node, "radius", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &imp->radius_m, err));
        TRY(in_domain(node, "radius", CU_VALID_BODY_SIZE, imp->radius_m, err));
    } else {
        TRY(cu_ymap_quantity(node, "width", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &imp->width_m, err));
        TRY(cu_ymap_quantity(node, "length", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &imp->length_m, err));
        TRY(in_domain(node, "width", CU_VALID_BODY_SIZE, imp->width_m, err));
        TRY(in_domain(node, "length", CU_VALID_BODY_SIZE, imp->length_m, err));
    }
    return CU_OK;
}

cu_status cu_position_from_node(const cu_ynode *node, cu_position *pos, cu_error *err)
{
    static const char *const offset_keys[] = {"offset", "direction", NULL};
    static const char *const wall_keys[] = {"from_wall", "wall", NULL};
    static const char *const xy_keys[] = {"x", "y", NULL};
    static const char *const all_keys[] = {"offset", "direction", "from_wall", "wall", "x", "y", NULL};
    memset(pos, 0, sizeof *pos);
    pos->kind = CU_POS_CENTRE;
    cu_ykind k = cu_ynode_kind(node);
    if (k == CU_YABSENT || k == CU_YNULL)
        return CU_OK;
    if (k == CU_YSCALAR) {
        const char *t = cu_ynode_text(node);
        if (!strcmp(t, "centre") || !strcmp(t, "center"))
            return CU_OK;
    }
    if (k != CU_YMAPPING) {
        char got[96];
        cu_ynode_describe(node, got, sizeof got);
        return cu_ynode_error(node, err,
                              "expected centre, or a mapping {offset, direction}, {from_wall, wall} or {x, y}, got %s",
                              got);
    }
    cu_ynode off = cu_ymap_find(node, "offset"), wall = cu_ymap_find(node, "from_wall");
    cu_ynode x = cu_ymap_find(node, "x"), y = cu_ymap_find(node, "y");
    int has_off = cu_ynode_present(&off), has_wall = cu_ynode_present(&wall);
    int has_xy = cu_ynode_present(&x) || cu_ynode_present(&y);
    if (has_off + has_wall + has_xy == 0) {
        TRY(cu_ymap_check_keys(node, all_keys, err));
        return cu_ynode_error(node, err, "expected one of the keys offset, from_wall, x, y");
    }
    if (has_off + has_wall + has_xy > 1)
        return cu_ynode_error(node, err,
                              "expected one form of position ({offset, direction}, {from_wall, wall} or {x, y}), "
                              "got keys of several");
    int side = CU_SIDE_RIGHT;
    if (has_off) {
        TRY(cu_ymap_check_keys(node, offset_keys, err));
        pos->kind = CU_POS_OFFSET;
        TRY(cu_ynode_quantity(&off, CU_DIM_LENGTH, CU_NONNEG, &pos->distance_m, err));
        TRY(cu_ymap_enum(node, "direction", CU_OPTIONAL, side_names, &side, err));
    } else if (has_wall) {
        TRY(cu_ymap_check_keys(node, wall_keys, err));
        pos->kind = CU_POS_FROM_WALL;
        TRY(cu_ynode_quantity(&wall, CU_DIM_LENGTH, CU_NONNEG, &pos->distance_m, err));
        TRY(cu_ymap_enum(node, "wall", CU_OPTIONAL, side_names, &side, err));
    } else {
        TRY(cu_ymap_check_keys(node, xy_keys, err));
        pos->kind = CU_POS_XY;
        TRY(cu_ymap_quantity(node, "x", CU_OPTIONAL, CU_DIM_LENGTH, CU_ANY, &pos->x_m, err));
        TRY(cu_ymap_quantity(node, "y", CU_OPTIONAL, CU_DIM_LENGTH, CU_ANY, &pos->y_m, err));
    }
    pos->side = (cu_side)side;
    return CU_OK;
}

int cu_position_resolve(const cu_position *pos, const cu_cushion *c, double *x_m, double *y_m)
{
    double hw = 0.5 * c->width_m, hl = 0.5 * c->length_m, d = pos->distance_m;
    double x = 0.0, y = 0.0;
    switch (pos->kind) {
    case CU_POS_CENTRE:
        break;
    case CU_POS_OFFSET:
        if (pos->side == CU_SIDE_RIGHT)
            x = d;
        else if (pos->side == CU_SIDE_LEFT)
            x = -d;
        else if (pos->side == CU_SIDE_BACK)
            y = d;
        else
            y = -d;
        break;
    case CU_POS_FROM_WALL:
        if (pos->side == CU_SIDE_RIGHT)
            x = hw - d;
        else if (pos->side == CU_SIDE_LEFT)
            x = d - hw;
        else if (pos->side == CU_SIDE_BACK)
            y = hl - d;
        else
            y = d - hl;
        break;
    case CU_POS_XY:
        x = pos->x_m;
        y = pos->y_m;
        break;
    }
    *x_m = x;
    *y_m = y;
    return (fabs(x) <= hw + EDGE_TOL_M && fabs(y) <= hl + EDGE_TOL_M) ? 0 : -1;
}

void cu_position_describe(const cu_position *pos, char *buf, size_t size)
{
    switch (pos->kind) {
    case CU_POS_CENTRE:
        snprintf(buf, size, "centre");
        break;
    case CU_POS_OFFSET:
        if (pos->distance_m == 0.0)
            snprintf(buf, size, "centre");
        else
            snprintf(buf, size, "%.6g cm %s of centre", pos->distance_m * 100.0,
                     pos->side == CU_SIDE_FRONT ? "in front" : cu_side_name(pos->side));
        break;
    case CU_POS_FROM_WALL:
        snprintf(buf, size, "%.6g cm from the %s wall", pos->distance_m * 100.0, cu_side_name(pos->side));
        break;
    case CU_POS_XY:
        snprintf(buf, size, "x = %.6g m, y = %.6g m", pos->x_m, pos->y_m);
        break;
    }
}

/* ---- scene ----------------------------------------------------------------------------- */

static void file_stem(const char *path, char *out, size_t size)
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    size_t n = strlen(b);
    const char *dot = strrchr(b, '.');
    if (dot && dot != b)
        n = (size_t)(dot - b);
    if (!n) {
        snprintf(out, size, "scene");
        return;
    }
    snprintf(out, size, "%.*s", (int)n, b);
}

static cu_status load_drop(const cu_ynode *scene, cu_scene *s, cu_error *err)
{
    static const char *const keys[] = {"height", "height_above_top", "impact_velocity", "horizontal_velocity",
                                       NULL};
    static const char *const kinds[] = {"height", "height_above_top", "impact_velocity", NULL};
    cu_ynode drop;
    TRY(required_map(scene, "drop", &drop, err));
    TRY(cu_ymap_check_keys(&drop, keys, err));
    int which;
    TRY(cu_ymap_one_of(&drop, kinds, CU_REQUIRED, &which, err));
    s->drop_kind = (cu_drop_kind)which;
    cu_ynode v = cu_ymap_find(&drop, kinds[which]);
    switch (s->drop_kind) {
    case CU_DROP_HEIGHT:
        TRY(cu_ynode_quantity(&v, CU_DIM_LENGTH, CU_POSITIVE, &s->drop_value, err));
        if (!(s->drop_value > s->cushion.height_m))
            return cu_ynode_error(&v, err,
                                  "expected a height above the cushion's height (%.6g m): the height of the "
                                  "body's lowest point above the ground, got '%s'",
                                  s->cushion.height_m, cu_ynode_text(&v));
        break;
    case CU_DROP_HEIGHT_ABOVE_TOP:
        TRY(cu_ynode_quantity(&v, CU_DIM_LENGTH, CU_POSITIVE, &s->drop_value, err));
        break;
    case CU_DROP_VELOCITY:
        TRY(cu_ynode_quantity(&v, CU_DIM_VELOCITY, CU_POSITIVE, &s->drop_value, err));
        break;
    }
    s->horizontal_velocity_m_s = 0.0;
    TRY(cu_ymap_quantity(&drop, "horizontal_velocity", CU_OPTIONAL, CU_DIM_VELOCITY, CU_NONNEG,
                         &s->horizontal_velocity_m_s, err));
    TRY(in_domain(&drop, "horizontal_velocity", CU_VALID_HORIZONTAL_SPEED, s->horizontal_velocity_m_s, err));
    s->impact_velocity_m_s = cu_drop_impact_velocity(s->drop_kind, s->drop_value, s->cushion.height_m,
                                                     s->ambient.gravity_m_s2);
    char msg[CU_ERR_TEXT - 96];
    if (cu_validity_check(CU_VALID_IMPACT_SPEED, s->impact_velocity_m_s, msg, sizeof msg))
        return s->drop_kind == CU_DROP_VELOCITY
                   ? cu_ynode_error(&v, err, "%s", msg)
                   : cu_ynode_error(&v, err, "the impact speed of this drop is %s", msg);
    return CU_OK;
}

cu_status cu_vent_setting_from_node(const cu_ynode *parent, const cu_cushion *c, double *area_m2, double *opening,
                                    cu_error *err)
{
    static const char *const keys[] = {"area", "opening", NULL};
    double lo = c->vent_area_min_m2, hi = c->vent_area_max_m2;
    cu_ynode vents;
    if (opening)
        *opening = NAN;
    /* A cushion whose vents cannot be adjusted needs no setting. */
    TRY(cu_ymap_get(parent, "vents", lo == hi ? CU_OPTIONAL : CU_REQUIRED, &vents, err));
    if (!cu_ynode_present(&vents)) {
        *area_m2 = lo;
        return CU_OK;
    }
    TRY(cu_ynode_expect(&vents, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(&vents, keys, err));
    int which;
    TRY(cu_ymap_one_of(&vents, keys, CU_REQUIRED, &which, err));
    cu_ynode v = cu_ymap_find(&vents, keys[which]);
    if (which == 0) {
        double a;
        TRY(cu_ynode_quantity(&v, CU_DIM_AREA, CU_NONNEG, &a, err));
        if (a < lo || a > hi)
            return cu_ynode_error(&v, err,
                                  "expected a vent area within the cushion's range vents.area = [%.6g, %.6g] m^2, "
                                  "got '%s'", lo, hi, cu_ynode_text(&v));
        *area_m2 = a;
    } else {
        double f;
        TRY(cu_ynode_number(&v, CU_UNIT_INTERVAL, &f, err));
        if (opening)
            *opening = f;
        *area_m2 = f >= 1.0 ? hi : lo + f * (hi - lo);
    }
    return CU_OK;
}

static cu_status load_vents(const cu_ynode *scene, cu_scene *s, cu_error *err)
{
    return cu_vent_setting_from_node(scene, &s->cushion, &s->vent_area_m2, NULL, err);
}

static cu_status load_outputs(const cu_ynode *scene, cu_scene *s, cu_error *err)
{
    static const char *const names[] = {"summary", "timeseries", NULL};
    static const unsigned bits[] = {CU_OUT_SUMMARY, CU_OUT_TIMESERIES};
    cu_ynode out;
    s->outputs = CU_OUT_SUMMARY;
    TRY(cu_ymap_get(scene, "outputs", CU_OPTIONAL, &out, err));
    if (!cu_ynode_present(&out))
        return CU_OK;
    TRY(cu_ynode_expect(&out, CU_YSEQUENCE, err));
    size_t n = cu_yseq_size(&out);
    if (!n)
        return cu_ynode_error(&out, err, "expected a list of at least one of summary, timeseries, got an empty list");
    s->outputs = 0;
    for (size_t i = 0; i < n; i++) {
        cu_ynode it = cu_yseq_item(&out, i);
        int k;
        TRY(cu_ynode_enum(&it, names, &k, err));
        s->outputs |= bits[k];
    }
    return CU_OK;
}

cu_status cu_scene_from_node(const cu_ynode *node, const char *base_dir, cu_scene *s, cu_error *err)
{
    static const char *const keys[] = {"name",     "cushion", "impactor", "drop",   "vents", "position",
                                       "ground",   "ambient", "solver",   "outputs", NULL};
    static const char *const ground_keys[] = {"slope", "friction", NULL};
    memset(s, 0, sizeof *s);
    cu_ambient_default(&s->ambient);
    cu_solver_default(&s->solver);
    const char *file = cu_yaml_file(node->doc);
    snprintf(s->path, sizeof s->path, "%s", file);

    TRY(cu_ynode_expect(node, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(node, keys, err));
    file_stem(file, s->name, sizeof s->name);
    TRY(nonempty_name(node, "name", CU_OPTIONAL, s->name, sizeof s->name, err));

    cu_ynode cn;
    TRY(cu_ymap_get(node, "cushion", CU_REQUIRED, &cn, err));
    TRY(cu_cushion_ref_from_node(&cn, base_dir, &s->cushion, &s->ambient, s->cushion_path,
                                 sizeof s->cushion_path, err));
    cu_ynode amb;
    TRY(cu_ymap_get(node, "ambient", CU_OPTIONAL, &amb, err));
    TRY(cu_ambient_from_node(&amb, &s->ambient, err));

    cu_ynode imp;
    TRY(cu_ymap_get(node, "impactor", CU_REQUIRED, &imp, err));
    TRY(cu_impactor_from_node(&imp, &s->impactor, err));

    TRY(load_drop(node, s, err));
    TRY(load_vents(node, s, err));

    cu_ynode pn;
    cu_position pos;
    TRY(cu_ymap_get(node, "position", CU_OPTIONAL, &pn, err));
    TRY(cu_position_from_node(&pn, &pos, err));
    if (cu_position_resolve(&pos, &s->cushion, &s->pos_x_m, &s->pos_y_m)) {
        char d[128], xy[96] = "";
        cu_position_describe(&pos, d, sizeof d);
        if (pos.kind != CU_POS_XY)
            snprintf(xy, sizeof xy, " (x = %.6g m, y = %.6g m)", s->pos_x_m, s->pos_y_m);
        return cu_ynode_error(&pn, err,
                              "expected a point on the landing area (%.6g m x %.6g m: |x| <= %.6g m, |y| <= %.6g m), "
                              "got %s%s",
                              s->cushion.width_m, s->cushion.length_m, 0.5 * s->cushion.width_m,
                              0.5 * s->cushion.length_m, d, xy);
    }

    cu_ynode ground;
    TRY(optional_map(node, "ground", &ground, err));
    TRY(cu_ymap_check_keys(&ground, ground_keys, err));
    s->ground_slope_rad = 0.0;
    s->ground_friction = 0.3;
    TRY(cu_ymap_quantity(&ground, "slope", CU_OPTIONAL, CU_DIM_ANGLE, CU_RANGE(0.0, 0.5 * PI, CU_MAX_EXCL),
                         &s->ground_slope_rad, err));
    TRY(cu_ymap_number(&ground, "friction", CU_OPTIONAL, CU_NONNEG, &s->ground_friction, err));

    cu_ynode solver;
    TRY(cu_ymap_get(node, "solver", CU_OPTIONAL, &solver, err));
    TRY(cu_solver_from_node(&solver, &s->solver, err));
    TRY(load_outputs(node, s, err));
    return CU_OK;
}

cu_status cu_scene_load(const char *path, cu_scene *scene, cu_error *err)
{
    static const char *const keys[] = {"scene", NULL};
    cu_error_clear(err);
    cu_ydoc *doc;
    TRY(cu_yaml_load(path, NULL, &doc, err));
    cu_ynode root = cu_yaml_root(doc), sn;
    cu_status st = cu_ynode_expect(&root, CU_YMAPPING, err);
    cu_ynode probe = cu_ymap_find(&root, "cushion"), sc = cu_ymap_find(&root, "scene");
    if (!st && cu_ynode_present(&probe) && !cu_ynode_present(&sc)) {
        cu_ynode key = cu_ymap_key(&root, 0);
        st = cu_ynode_error(&key, err,
                            "this looks like a cushion file (top-level key 'cushion'); a scene file has "
                            "the top-level key 'scene' and names its cushion file in scene.cushion");
    }
    if (!st)
        st = cu_ymap_check_keys(&root, keys, err);
    if (!st)
        st = cu_ymap_get(&root, "scene", CU_REQUIRED, &sn, err);
    if (!st)
        st = cu_scene_from_node(&sn, NULL, scene, err);
    cu_yaml_free(doc);
    return st;
}
