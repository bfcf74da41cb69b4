/* adapt_case.c -- loading an adaptation case file. */
#include "adapt_case.h"

#include "validity.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "datapath.h"
#include "fsutil.h"
#include "model_ref.h"
#include "yamlio.h"

#define TRY(x)                                                                                      \
    do {                                                                                            \
        cu_status st_ = (x);                                                                        \
        if (st_)                                                                                    \
            return st_;                                                                             \
    } while (0)

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

cu_status cu_adapt_limits_from_standard(const cu_standard *std, cu_adapt_limits *l, cu_error *err)
{
    cu_adapt_limits_default(l);
    l->gravity_m_s2 = std->gravity.value;
    if (std->has_clip) {
        l->clip_cumulative = std->clip_kind == CU_CLIP_CUMULATIVE;
        l->clip_duration_s = std->clip_duration.value;
    }
    int have_clear = 0, have_stab = 0;
    for (int i = 0; i < std->n_limits; i++) {
        const cu_std_limit *x = &std->limits[i];
        /* ground contact and tip-over are always constraints of an adaptive setting (the paper's
         * basic condition); the standard gives the margins */
        if (x->kind == CU_LIM_CLIP && cu_std_limit_decides(x) && x->value < l->accel_limit_g)
            l->accel_limit_g = x->value;
        /* of several clearance (stability) limits the strictest is held, not the last listed */
        else if (x->kind == CU_LIM_CLEARANCE && isfinite(x->value)) {
            l->clearance_margin_m = have_clear ? fmax(l->clearance_margin_m, x->value) : x->value;
            have_clear = 1;
        } else if (x->kind == CU_LIM_STABILITY && isfinite(x->value)) {
            l->stability_margin = have_stab ? fmax(l->stability_margin, x->value) : x->value;
            have_stab = 1;
        }
    }
    /* Every other deciding criterion must be held too.  A deciding envelope curve is held through
     * the clip limit: the clip curve c(T) does not increase with T (envelope.h), so for every T at
     * or above the clip duration c(T) <= c(T_clip) <= the limit; the curve holds when the limit is
     * at most the curve's lowest level (a sufficient condition, exact for the flat step curves of
     * the bundled standards).  The continuous clip never exceeds the cumulative one, so a
     * cumulative limit also holds a continuous curve, not the other way round.  What cannot be
     * held that way is refused rather than left out. */
    for (int i = 0; i < std->n_limits; i++) {
        const cu_std_limit *x = &std->limits[i];
        if (!cu_std_limit_decides(x))
            continue;
        if (x->kind == CU_LIM_HIC15 || x->kind == CU_LIM_HIC36)
            return cu_error_set(err, CU_EINPUT, std->path, x->prov.line, x->prov.column, NULL,
                                "the standard's deciding criterion %s cannot be held by an adaptive setting yet "
                                "(adapt holds the clip acceleration, the envelope, ground contact and tip-over)",
                                x->id);
        if (x->kind != CU_LIM_ENVELOPE || x->curve < 0 || x->curve >= std->n_curves)
            continue;
        const cu_limit_curve *cv = &std->curves[x->curve].curve;
        int env_cum = std->envelope_clip_kind == CU_CLIP_CUMULATIVE;
        if (cv->n < 1 || cv->T_s[0] < l->clip_duration_s * (1.0 - 1e-9) || (env_cum && !l->clip_cumulative))
            return cu_error_set(err, CU_EINPUT, std->path, x->prov.line, x->prov.column, NULL,
                                "the deciding envelope curve %s (from %.4g ms, %s clip) is not implied by a %s "
                                "%.4g ms clip limit, the only form in which adapt holds an envelope",
                                x->id, 1e3 * (cv->n ? cv->T_s[0] : NAN), env_cum ? "cumulative" : "continuous",
                                l->clip_cumulative ? "cumulative" : "continuous", 1e3 * l->clip_duration_s);
        for (size_t k = 0; k < cv->n; k++)
            if (cv->level[k] < l->accel_limit_g)
                l->accel_limit_g = cv->level[k];
    }
    return CU_OK;
}

void cu_adapt_describe_impactor(const cu_impactor *imp, char *buf, size_t size)
{
    if (imp->shape == CU_SHAPE_SPHERE)
        snprintf(buf, size, "sphere r = %.4g m", imp->radius_m);
    else
        snprintf(buf, size, "plate %.4g m x %.4g m", imp->width_m, imp->length_m);
}

cu_status cu_adapt_impactor_from_node(const cu_ynode *node, cu_impactor *imp, cu_error *err)
{
    static const char *const keys[] = {"shape", "radius", "width", "length", NULL};
    static const char *const shapes[] = {"sphere", "plate", NULL};
    TRY(cu_ynode_expect(node, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(node, keys, err));
    memset(imp, 0, sizeof *imp);
    int shape = 0;
    TRY(cu_ymap_enum(node, "shape", CU_REQUIRED, shapes, &shape, err));
    imp->shape = shape ? CU_SHAPE_PLATE : CU_SHAPE_SPHERE;
    cu_ynode r = cu_ymap_find(node, "radius"), wd = cu_ymap_find(node, "width"), ln = cu_ymap_find(node, "length");
    if (imp->shape == CU_SHAPE_SPHERE) {
        if (cu_ynode_present(&wd) || cu_ynode_present(&ln))
            return cu_ynode_error(cu_ynode_present(&wd) ? &wd : &ln, err,
                                  "a sphere has a radius, not a width or length");
        TRY(cu_ymap_quantity(node, "radius", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &imp->radius_m, err));
    } else {
        if (cu_ynode_present(&r))
            return cu_ynode_error(&r, err, "a plate has a width and a length, not a radius");
        TRY(cu_ymap_quantity(node, "width", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &imp->width_m, err));
        TRY(cu_ymap_quantity(node, "length", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &imp->length_m, err));
    }
    return CU_OK;
}

static cu_status optional_map(const cu_ynode *parent, const char *key, cu_ynode *out, cu_error *err)
{
    TRY(cu_ymap_get(parent, key, CU_OPTIONAL, out, err));
    if (cu_ynode_present(out))
        TRY(cu_ynode_expect(out, CU_YMAPPING, err));
    return CU_OK;
}

/* {min, max} of one dimension, min < max (or equal when allow_equal). */
static cu_status range_node(const cu_ynode *map, const char *key, cu_dim dim, cu_yrange r, double *lo, double *hi,
                            cu_error *err)
{
    static const char *const keys[] = {"min", "max", NULL};
    cu_ynode n;
    TRY(cu_ymap_get(map, key, CU_REQUIRED, &n, err));
    TRY(cu_ynode_expect(&n, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(&n, keys, err));
    TRY(cu_ymap_quantity(&n, "min", CU_REQUIRED, dim, r, lo, err));
    TRY(cu_ymap_quantity(&n, "max", CU_REQUIRED, dim, r, hi, err));
    if (!(*hi > *lo)) {
        cu_ynode mx = cu_ymap_find(&n, "max");
        return cu_ynode_error(&mx, err, "expected max > min (%.6g), got %.6g", *lo, *hi);
    }
    return CU_OK;
}

static void position_text(const cu_position *p, char *buf, size_t size)
{
    cu_position_describe(p, buf, size);
}

static cu_status resolve_position(const cu_ynode *pn, const cu_position *pos, const cu_cushion *c, double *x,
                                  double *y, cu_error *err)
{
    if (cu_position_resolve(pos, c, x, y)) {
        char d[128];
        cu_position_describe(pos, d, sizeof d);
        return cu_ynode_error(pn, err, "expected a point on the landing area (|x| <= %.6g m, |y| <= %.6g m), got %s",
                              0.5 * c->width_m, 0.5 * c->length_m, d);
    }
    return CU_OK;
}

/* Append at most n bytes of src to out (size bytes, NUL-terminated). */
static void append(char *out, size_t size, const char *src, size_t n)
{
    size_t len = strlen(out), k = strlen(src);
    if (k > n)
        k = n;
    if (len + k + 1 > size)
        k = size - len - 1;
    memcpy(out + len, src, k);
    out[len + k] = '\0';
}

static void file_id(const char *path, char *out, size_t size)
{
    /* "<directory>-<stem>": cases/sp16/adapt.yaml -> sp16-adapt (every example is an adapt.yaml) */
    const char *slash = strrchr(path, '/');
    const char *base = slash ? slash + 1 : path;
    const char *dot = strrchr(base, '.');
    size_t nb = dot && dot != base ? (size_t)(dot - base) : strlen(base);
    out[0] = '\0';
    if (slash && slash > path) {
        const char *d = slash;
        while (d > path && d[-1] != '/')
            d--;
        size_t nd = (size_t)(slash - d);
        if (nd > 0 && !(nd == 1 && d[0] == '.') && !(nd == 2 && d[0] == '.' && d[1] == '.')) {
            append(out, size, d, nd);
            append(out, size, "-", 1);
        }
    }
    append(out, size, base, nb);
}

static cu_status load_limits(const cu_ynode *adapt, cu_adapt_case *c, cu_error *err)
{
    static const char *const keys[] = {"acceleration", "clip", "clip_duration", "clearance_margin",
                                       "stability_margin", NULL};
    static const char *const clips[] = {"continuous", "cumulative", NULL};
    cu_ynode n;
    TRY(optional_map(adapt, "limits", &n, err));
    if (!cu_ynode_present(&n))
        return CU_OK;
    TRY(cu_ymap_check_keys(&n, keys, err));
    cu_adapt_limits *l = &c->limits;
    TRY(cu_ymap_quantity(&n, "acceleration", CU_OPTIONAL, CU_DIM_ACCEL_G, CU_POSITIVE, &l->accel_limit_g, err));
    int clip = l->clip_cumulative;
    TRY(cu_ymap_enum(&n, "clip", CU_OPTIONAL, clips, &clip, err));
    l->clip_cumulative = clip;
    TRY(cu_ymap_quantity(&n, "clip_duration", CU_OPTIONAL, CU_DIM_TIME, CU_RANGE(0.0, 0.1, CU_MIN_EXCL),
                         &l->clip_duration_s, err));
    TRY(cu_ymap_quantity(&n, "clearance_margin", CU_OPTIONAL, CU_DIM_LENGTH, CU_NONNEG, &l->clearance_margin_m, err));
    TRY(cu_ymap_number(&n, "stability_margin", CU_OPTIONAL, CU_RANGE(-1.0, 1.0, 0), &l->stability_margin, err));
    size_t len = strlen(c->limits_source);
    snprintf(c->limits_source + len, sizeof c->limits_source - len, "%s", len ? ", overridden by the case's limits" : "the case's limits");
    return CU_OK;
}

static cu_status load_optimiser(const cu_ynode *adapt, cu_adapt_opts *o, cu_error *err)
{
    static const char *const keys[] = {"scan_points", "bisect_steps", "inner_grid", "inner_maxeval",
                                       "local_maxeval", "max_rounds", "xtol", "ftol", "inner_rtol",
                                       "inner_max_step", "inner_sample", "final_check",
                                       "actuator_tolerance", NULL};
    cu_ynode n;
    TRY(optional_map(adapt, "optimiser", &n, err));
    if (!cu_ynode_present(&n))
        return CU_OK;
    TRY(cu_ymap_check_keys(&n, keys, err));
    long v;
    struct {
        const char *key;
        int *dst;
        long lo, hi;
    } ints[] = {
        {"scan_points", &o->scan_points, 3, 129},    {"bisect_steps", &o->bisect_steps, 0, 40},
        {"inner_grid", &o->inner_grid, 2, CU_ADAPT_GRID_MAX}, {"inner_maxeval", &o->inner_maxeval, 0, 1000},
        {"local_maxeval", &o->local_maxeval, 0, 1000}, {"max_rounds", &o->max_rounds, 1, 50},
    };
    for (size_t i = 0; i < sizeof ints / sizeof ints[0]; i++) {
        v = *ints[i].dst;
        TRY(cu_ymap_int(&n, ints[i].key, CU_OPTIONAL, ints[i].lo, ints[i].hi, &v, err));
        *ints[i].dst = (int)v;
    }
    TRY(cu_ymap_number(&n, "xtol", CU_OPTIONAL, CU_RANGE(1e-9, 0.1, 0), &o->xtol, err));
    TRY(cu_ymap_number(&n, "ftol", CU_OPTIONAL, CU_RANGE(0.0, 0.1, 0), &o->ftol_rel, err));
    TRY(cu_ymap_number(&n, "inner_rtol", CU_OPTIONAL, CU_RANGE(1e-13, 1e-2, 0), &o->inner_rtol, err));
    TRY(cu_ymap_quantity(&n, "inner_max_step", CU_OPTIONAL, CU_DIM_TIME, CU_POSITIVE, &o->inner_max_step_s, err));
    TRY(cu_ymap_quantity(&n, "inner_sample", CU_OPTIONAL, CU_DIM_TIME, CU_RANGE(1e-7, 1e-3, 0), &o->inner_sample_s, err));
    TRY(cu_ymap_bool(&n, "final_check", CU_OPTIONAL, &o->final_check, err));
    TRY(cu_ymap_quantity(&n, "actuator_tolerance", CU_OPTIONAL, CU_DIM_AREA, CU_NONNEG, &o->actuator_tol_m2, err));
    return CU_OK;
}

static cu_status grid_points(const cu_ynode *n, int *nm, int *nv, long lo, cu_error *err)
{
    static const char *const keys[] = {"mass_points", "velocity_points", NULL};
    TRY(cu_ymap_check_keys(n, keys, err));
    long a = *nm, b = *nv;
    TRY(cu_ymap_int(n, "mass_points", CU_OPTIONAL, lo, CU_ADAPT_MAX_MAP, &a, err));
    TRY(cu_ymap_int(n, "velocity_points", CU_OPTIONAL, lo, CU_ADAPT_MAX_MAP, &b, err));
    if ((a == 0) != (b == 0))
        return cu_ynode_error(n, err, "mass_points and velocity_points must both be 0 (no map) or both >= 2");
    if (a == 1 || b == 1)
        return cu_ynode_error(n, err, "a map needs at least 2 points along each axis");
    *nm = (int)a;
    *nv = (int)b;
    return CU_OK;
}

/* The keys an adaptation can take: the cushion's own (cushion.*); the mass and the speed are the
 * table's axes and a scene key is not a property of the cushion whose placard is printed.  Every
 * parameter point solves an area's robust problem: their number is bounded (adapt_uncert.h). */
static cu_status check_uncertainty(const cu_uncert *u, cu_error *err)
{
    for (int i = 0; i < u->n; i++) {
        const cu_uparam *p = &u->p[i];
        /* a factor (relative: true) on a cushion key is a factor on the one cushion of the table */
        if (strncmp(p->key, "cushion.", 8) != 0)
            return cu_error_set(err, CU_EINPUT, u->path, p->line, p->column, "uncertainty",
                                "an adaptation takes the uncertainty of the cushion's own parameters (cushion.*), "
                                "not %s: the mass and the speed are the table's axes, the scene is not the cushion's",
                                p->key);
    }
    long points = 1;
    for (int i = 0; i < u->n && points < CU_ADAPT_UNC_MAX_POINTS; i++)
        points *= u->robust_levels;
    if (u->n > 0 && 1 + points > CU_ADAPT_UNC_MAX_POINTS)
        return cu_error_set(err, CU_EINPUT, u->path, u->line, u->column, "uncertainty",
                            "%d parameters at %d levels are more than %d parameter points per area: every point "
                            "solves the area's robust problem; fewer parameters or levels",
                            u->n, u->robust_levels, CU_ADAPT_UNC_MAX_POINTS - 1);
    return CU_OK;
}

static cu_status load_model(const cu_ynode *a, cu_adapt_case *c, cu_ynode *mn, cu_calibrated *cal, cu_error *err);

static cu_status load_case(const cu_ydoc *doc, const char *path, cu_adapt_case *c, cu_standard *std, cu_ynode *mn,
                           cu_calibrated *cal, cu_error *err)
{
    static const char *const root_keys[] = {"adapt", NULL};
    static const char *const keys[] = {"name",     "cushion", "standard", "impactor",  "position",
                                       "ground",   "horizontal_velocity", "ambient", "solver",
                                       "domain",   "errors",  "areas",    "limits",    "optimiser",
                                       "maps",     "sensitivity", "uncertainty", "model", NULL};
    cu_ynode root = cu_yaml_root(doc);
    TRY(cu_ynode_expect(&root, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(&root, root_keys, err));
    cu_ynode a;
    TRY(cu_ymap_get(&root, "adapt", CU_REQUIRED, &a, err));
    TRY(cu_ynode_expect(&a, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(&a, keys, err));

    snprintf(c->path, sizeof c->path, "%s", path);
    file_id(path, c->id, sizeof c->id);
    snprintf(c->name, sizeof c->name, "%s", c->id);
    TRY(cu_ymap_string(&a, "name", CU_OPTIONAL, c->name, sizeof c->name, err));
    TRY(cu_sha256_file(path, c->case_sha256, err));

    cu_scene *s = &c->base;
    memset(s, 0, sizeof *s);
    cu_ambient_default(&s->ambient);
    cu_solver_default(&s->solver);
    snprintf(s->name, sizeof s->name, "%s", c->name);
    snprintf(s->path, sizeof s->path, "%s", path);
    cu_ynode cn;
    TRY(cu_ymap_get(&a, "cushion", CU_REQUIRED, &cn, err));
    TRY(cu_cushion_ref_from_node(&cn, NULL, &s->cushion, &s->ambient, c->cushion_path, sizeof c->cushion_path, err));
    snprintf(s->cushion_path, sizeof s->cushion_path, "%s", c->cushion_path);
    if (c->cushion_path[0])
        TRY(cu_sha256_file(c->cushion_path, c->cushion_sha256, err));
    cu_ynode amb;
    TRY(cu_ymap_get(&a, "ambient", CU_OPTIONAL, &amb, err));
    TRY(cu_ambient_from_node(&amb, &s->ambient, err));
    TRY(load_model(&a, c, mn, cal, err));

    /* the standard: limits, gravity, default domain */
    cu_adapt_limits_default(&c->limits);
    c->limits.gravity_m_s2 = s->ambient.gravity_m_s2;
    int have_std = 0;
    cu_ynode sn = cu_ymap_find(&a, "standard");
    if (cu_ynode_present(&sn)) {
        char rel[CU_PATH_MAX];
        TRY(cu_ynode_string(&sn, rel, sizeof rel, err));
        if (cu_datapath_resolve(path, rel, "standards", c->standard_path, sizeof c->standard_path) < 0)
            return cu_ynode_error(&sn, err, "path too long");
        FILE *f = fopen(c->standard_path, "rb");
        if (!f)
            return cu_ynode_error(&sn, err, "cannot read the standard file '%s'", c->standard_path);
        fclose(f);
        TRY(cu_standard_load(c->standard_path, std, err));
        TRY(cu_sha256_file(c->standard_path, c->standard_sha256, err));
        snprintf(c->standard_name, sizeof c->standard_name, "%s", std->name);
        snprintf(c->standard_edition, sizeof c->standard_edition, "%s", std->edition);
        TRY(cu_adapt_limits_from_standard(std, &c->limits, err));
        s->ambient.gravity_m_s2 = std->gravity.value; /* as a certification case does */
        snprintf(c->limits_source, sizeof c->limits_source, "the standard (%.200s)", std->name);
        have_std = 1;
    }
    TRY(load_limits(&a, c, err));
    if (!c->limits_source[0])
        snprintf(c->limits_source, sizeof c->limits_source, "defaults: no acceleration limit, margins 0");

    cu_ynode in;
    TRY(cu_ymap_get(&a, "impactor", CU_REQUIRED, &in, err));
    TRY(cu_adapt_impactor_from_node(&in, &s->impactor, err));

    cu_ynode pn;
    TRY(cu_ymap_get(&a, "position", CU_OPTIONAL, &pn, err));
    TRY(cu_position_from_node(&pn, &c->position, err));
    TRY(resolve_position(&pn, &c->position, &s->cushion, &s->pos_x_m, &s->pos_y_m, err));
    position_text(&c->position, c->position_text, sizeof c->position_text);

    static const char *const ground_keys[] = {"slope", "friction", NULL};
    cu_ynode gn;
    TRY(optional_map(&a, "ground", &gn, err));
    TRY(cu_ymap_check_keys(&gn, ground_keys, err));
    s->ground_slope_rad = 0.0;
    s->ground_friction = 0.3;
    TRY(cu_ymap_quantity(&gn, "slope", CU_OPTIONAL, CU_DIM_ANGLE, CU_RANGE(0.0, 0.5 * M_PI, CU_MAX_EXCL),
                         &s->ground_slope_rad, err));
    TRY(cu_ymap_number(&gn, "friction", CU_OPTIONAL, CU_NONNEG, &s->ground_friction, err));
    TRY(cu_ymap_quantity(&a, "horizontal_velocity", CU_OPTIONAL, CU_DIM_VELOCITY, CU_NONNEG,
                         &s->horizontal_velocity_m_s, err));
    cu_ynode sv;
    TRY(cu_ymap_get(&a, "solver", CU_OPTIONAL, &sv, err));
    TRY(cu_solver_from_node(&sv, &s->solver, err));

    /* the domain */
    double H = s->cushion.height_m, g = s->ambient.gravity_m_s2;
    cu_ynode dn;
    TRY(optional_map(&a, "domain", &dn, err));
    if (cu_ynode_present(&dn)) {
        static const char *const dkeys[] = {"mass", "velocity", "height", NULL};
        static const char *const vkeys[] = {"velocity", "height", NULL};
        TRY(cu_ymap_check_keys(&dn, dkeys, err));
        TRY(range_node(&dn, "mass", CU_DIM_MASS, CU_POSITIVE, &c->mass_min_kg, &c->mass_max_kg, err));
        int which;
        TRY(cu_ymap_one_of(&dn, vkeys, CU_REQUIRED, &which, err));
        if (which == 0) {
            TRY(range_node(&dn, "velocity", CU_DIM_VELOCITY, CU_POSITIVE, &c->vel_min_m_s, &c->vel_max_m_s, err));
        } else {
            TRY(range_node(&dn, "height", CU_DIM_LENGTH, CU_RANGE(H, INFINITY, CU_MIN_EXCL), &c->height_min_m,
                           &c->height_max_m, err));
            c->domain_from_heights = 1;
            c->vel_min_m_s = cu_drop_impact_velocity(CU_DROP_HEIGHT, c->height_min_m, H, g);
            c->vel_max_m_s = cu_drop_impact_velocity(CU_DROP_HEIGHT, c->height_max_m, H, g);
        }
    } else if (have_std) {
        c->mass_min_kg = c->vel_min_m_s = INFINITY;
        c->mass_max_kg = c->vel_max_m_s = -INFINITY;
        for (int i = 0; i < std->n_loads; i++) {
            const cu_std_load *L = &std->loads[i];
            double v = cu_drop_impact_velocity(L->drop_kind, L->drop.value, H, g);
            c->mass_min_kg = fmin(c->mass_min_kg, L->mass.value);
            c->mass_max_kg = fmax(c->mass_max_kg, L->mass.value);
            c->vel_min_m_s = fmin(c->vel_min_m_s, v);
            c->vel_max_m_s = fmax(c->vel_max_m_s, v);
        }
        if (!(c->mass_max_kg > c->mass_min_kg) || !(c->vel_max_m_s > c->vel_min_m_s))
            return cu_ynode_error(&a, err,
                                  "the standard's test matrix spans no (mass, velocity) range (%.6g-%.6g kg, "
                                  "%.6g-%.6g m/s): give 'domain'",
                                  c->mass_min_kg, c->mass_max_kg, c->vel_min_m_s, c->vel_max_m_s);
    } else {
        return cu_ynode_error(&a, err, "missing key 'domain' (needed when no standard is named)");
    }

    static const char *const ekeys[] = {"mass", "velocity", NULL};
    cu_ynode en;
    TRY(optional_map(&a, "errors", &en, err));
    TRY(cu_ymap_check_keys(&en, ekeys, err));
    TRY(cu_ymap_quantity(&en, "mass", CU_OPTIONAL, CU_DIM_MASS, CU_NONNEG, &c->delta_kg, err));
    TRY(cu_ymap_quantity(&en, "velocity", CU_OPTIONAL, CU_DIM_VELOCITY, CU_NONNEG, &c->epsilon_m_s, err));
    /* every body the table serves, with the estimation errors around the domain, lies inside the
     * model's validity domain (validity.h): the search runs over the enlarged box */
    {
        const double ends[4] = {c->mass_min_kg - c->delta_kg, c->mass_max_kg + c->delta_kg,
                                c->vel_min_m_s - c->epsilon_m_s, c->vel_max_m_s + c->epsilon_m_s};
        for (int k = 0; k < 4; k++) {
            char msg[400];
            if (cu_validity_check(k < 2 ? CU_VALID_BODY_MASS : CU_VALID_IMPACT_SPEED, ends[k], msg, sizeof msg)) {
                const cu_ynode *at = cu_ynode_present(&dn) ? &dn : &a;
                return cu_ynode_error(at, err, "the adaptation domain enlarged by its errors reaches %s", msg);
            }
        }
    }

    static const char *const akeys[] = {"mass", "velocity", NULL};
    cu_ynode an;
    TRY(optional_map(&a, "areas", &an, err));
    TRY(cu_ymap_check_keys(&an, akeys, err));
    long K = 5, Lv = 5;
    TRY(cu_ymap_int(&an, "mass", CU_OPTIONAL, 1, CU_ADAPT_MAX_AREAS, &K, err));
    TRY(cu_ymap_int(&an, "velocity", CU_OPTIONAL, 1, CU_ADAPT_MAX_AREAS, &Lv, err));
    c->n_mass_areas = (int)K;
    c->n_vel_areas = (int)Lv;

    cu_adapt_opts_default(&c->opts);
    TRY(load_optimiser(&a, &c->opts, err));

    c->map_nm = c->map_nv = 11;
    cu_ynode maps;
    TRY(optional_map(&a, "maps", &maps, err));
    if (cu_ynode_present(&maps))
        TRY(grid_points(&maps, &c->map_nm, &c->map_nv, 0, err));

    cu_ynode sen;
    TRY(optional_map(&a, "sensitivity", &sen, err));
    if (cu_ynode_present(&sen)) {
        static const char *const skeys[] = {"grid", "impactor", "position", NULL};
        TRY(cu_ymap_check_keys(&sen, skeys, err));
        c->sens_nm = c->sens_nv = 5;
        cu_ynode sg;
        TRY(optional_map(&sen, "grid", &sg, err));
        if (cu_ynode_present(&sg))
            TRY(grid_points(&sg, &c->sens_nm, &c->sens_nv, 2, err));
        cu_ynode si = cu_ymap_find(&sen, "impactor");
        if (cu_ynode_present(&si)) {
            TRY(cu_adapt_impactor_from_node(&si, &c->alt_impactor, err));
            c->has_alt_impactor = 1;
        }
        cu_ynode sp = cu_ymap_find(&sen, "position");
        if (cu_ynode_present(&sp)) {
            TRY(cu_position_from_node(&sp, &c->alt_position, err));
            TRY(resolve_position(&sp, &c->alt_position, &s->cushion, &c->alt_pos_x_m, &c->alt_pos_y_m, err));
            position_text(&c->alt_position, c->alt_position_text, sizeof c->alt_position_text);
            c->has_alt_position = 1;
        }
        if (!c->has_alt_impactor && !c->has_alt_position)
            return cu_ynode_error(&sen, err, "expected 'impactor' and/or 'position' to compare with");
    }

    /* the base scene starts from a valid impact so it loads and checks like any scene; every
     * evaluation then sets its own mass and speed */
    cu_adapt_scene_at(s, s->cushion.vent_area_min_m2, c->mass_max_kg, c->vel_max_m_s, s);

    /* the cushion's parameter uncertainty: its nominal values are the cushion file's, or the
     * calibrated cushion's when the case names a model */
    cu_ynode un;
    TRY(cu_ymap_get(&a, "uncertainty", CU_OPTIONAL, &un, err));
    if (cu_ynode_present(&un)) {
        TRY(cu_uncert_load(&un, s, &c->uncert, err));
        snprintf(c->uncert.path, sizeof c->uncert.path, "%s", path);
    }
    if (cu_ynode_present(mn)) {
        if (!cu_ynode_present(&un)) {
            cu_uncert_defaults(&c->uncert);
            snprintf(c->uncert.path, sizeof c->uncert.path, "%s", path);
            c->uncert.line = mn->line;
            c->uncert.column = mn->column;
        }
        TRY(cu_model_ref_add_uncert(mn, cal, &c->uncert, err));
    }
    if (c->uncert.n > 0)
        TRY(check_uncertainty(&c->uncert, err));
    return CU_OK;
}

/* `model:` first, before the cushion is used: the fitted values make the case's cushion (the
 * cushion file's SHA-256 stays the table's provenance; the model file's is kept beside it). */
static cu_status load_model(const cu_ynode *a, cu_adapt_case *c, cu_ynode *mn, cu_calibrated *cal, cu_error *err)
{
    TRY(cu_ymap_get(a, "model", CU_OPTIONAL, mn, err));
    if (!cu_ynode_present(mn))
        return CU_OK;
    TRY(cu_model_ref_load(mn, c->path, c->cushion_path, &c->base.cushion, c->model_path, sizeof c->model_path, cal,
                          err));
    TRY(cu_sha256_file(c->model_path, c->model_sha256, err));
    c->model_n = cal->n;
    for (int j = 0; j < cal->n; j++) {
        c->model_param[j] = cal->param[j];
        c->model_value[j] = cal->value[j];
    }
    return CU_OK;
}

cu_status cu_adapt_case_load(const char *path, cu_adapt_case *c, cu_error *err)
{
    memset(c, 0, sizeof *c);
    cu_ydoc *doc = NULL;
    TRY(cu_yaml_load(path, NULL, &doc, err));
    cu_standard *std = malloc(sizeof *std);
    if (!std) {
        cu_yaml_free(doc);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (standard)");
    }
    cu_calibrated *cal = calloc(1, sizeof *cal);
    cu_status st = CU_OK;
    if (!cal)
        st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (model)");
    cu_ynode mn;
    memset(&mn, 0, sizeof mn);
    if (!st)
        st = load_case(doc, path, c, std, &mn, cal, err);
    if (cal)
        cu_calibrated_free(cal);
    free(cal);
    free(std);
    cu_yaml_free(doc);
    return st;
}
