/* standard.c -- standard files -> cu_standard (keys: docs/certify.md, "Standard files"). */
#include "standard.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "units.h"
#include "yamlio.h"

#define TRY(expr)                                                                                   \
    do {                                                                                            \
        cu_status try_st_ = (expr);                                                                 \
        if (try_st_ != CU_OK)                                                                       \
            return try_st_;                                                                         \
    } while (0)

#define PI 3.14159265358979323846

static const char *const status_names[] = {"verified", "secondary", "assumed", NULL};
static const char *const clip_names[] = {"continuous", "cumulative", NULL};
static const char *const decl_names[] = {"cushion_mass", "landing_width", "landing_length", "landing_area",
                                         "height", NULL};
static const char *const criterion_names[] = {"clip_acceleration", "envelope", "hic15", "hic36",
                                              "ground_contact", "tip_over", NULL};

const char *cu_prov_status_name(cu_prov_status s)
{
    return (int)s >= 0 && s <= CU_PROV_ASSUMED ? status_names[s] : "unknown";
}

const char *cu_clip_kind_name(cu_clip_kind k)
{
    return k == CU_CLIP_CUMULATIVE ? "cumulative" : "continuous";
}

const char *cu_decl_quantity_name(cu_decl_quantity q)
{
    return (int)q >= 0 && q <= CU_DECL_HEIGHT ? decl_names[q] : "unknown";
}

/* ---- provenance and values ------------------------------------------------------------- */

static cu_status read_prov(const cu_ynode *map, cu_provenance *p, cu_error *err)
{
    memset(p, 0, sizeof *p);
    p->line = map->line;
    p->column = map->column;
    TRY(cu_ymap_string(map, "source", CU_REQUIRED, p->source, sizeof p->source, err));
    cu_ynode s = cu_ymap_find(map, "source");
    if (!p->source[0])
        return cu_ynode_error(&s, err, "expected a non-empty source (where the value comes from)");
    int st = 0;
    TRY(cu_ymap_enum(map, "status", CU_REQUIRED, status_names, &st, err));
    p->status = (cu_prov_status)st;
    TRY(cu_ymap_string(map, "by", CU_OPTIONAL, p->by, sizeof p->by, err));
    return CU_OK;
}


static int dimensionless(cu_dim d)
{
    return cu_dim_equal(d, CU_DIM_NONE);
}

/* {value: X, source: S, status: T}: X of dimension dim (with its unit unless dimensionless). */
static cu_status read_value_node(const cu_ynode *n, cu_dim dim, cu_yrange range, cu_std_value *out, cu_error *err)
{
    static const char *const keys[] = {"value", "source", "status", "by", NULL};
    char want[96];
    cu_dim_describe(dim, want, sizeof want);
    if (cu_ynode_kind(n) != CU_YMAPPING) {
        char got[96];
        cu_ynode_describe(n, got, sizeof got);
        return cu_ynode_error(n, err,
                              "expected {value: %s, source: ..., status: verified|secondary|assumed}: every number "
                              "in a standard carries its provenance, got %s",
                              want, got);
    }
    TRY(cu_ymap_check_keys(n, keys, err));
    cu_ynode v;
    TRY(cu_ymap_get(n, "value", CU_REQUIRED, &v, err));
    if (!dimensionless(dim) && cu_ynode_kind(&v) == CU_YSCALAR && cu_units_is_plain_number(cu_ynode_text(&v))) {
        char unit[48];
        cu_dim_unit(dim, unit, sizeof unit);
        return cu_ynode_error(&v, err, "expected %s written with its unit (e.g. '%s %s'), got '%s' without a unit",
                              want, cu_ynode_text(&v), unit, cu_ynode_text(&v));
    }
    TRY(cu_ynode_quantity(&v, dim, range, &out->value, err));
    return read_prov(n, &out->prov, err);
}

/* By key; CU_OPTIONAL leaves *out alone when absent (*present = 0). */
static cu_status read_value(const cu_ynode *map, const char *key, cu_yneed need, cu_dim dim, cu_yrange range,
                            cu_std_value *out, int *present, cu_error *err)
{
    cu_ynode n;
    TRY(cu_ymap_get(map, key, need, &n, err));
    if (present)
        *present = cu_ynode_present(&n);
    if (!cu_ynode_present(&n))
        return CU_OK;
    return read_value_node(&n, dim, range, out, err);
}

/* {value: NAME, source, status} with NAME one of names (names NULL: any identifier; *which = -1). */
static cu_status read_choice(const cu_ynode *map, const char *key, const char *const *names, int *which,
                             char *text, size_t text_size, cu_provenance *prov, cu_error *err)
{
    static const char *const keys[] = {"value", "source", "status", "by", NULL};
    cu_ynode n;
    TRY(cu_ymap_get(map, key, CU_REQUIRED, &n, err));
    if (cu_ynode_kind(&n) != CU_YMAPPING) {
        char got[96];
        cu_ynode_describe(&n, got, sizeof got);
        return cu_ynode_error(&n, err,
                              "expected {value: ..., source: ..., status: verified|secondary|assumed}: every choice "
                              "in a standard carries its provenance, got %s",
                              got);
    }
    TRY(cu_ymap_check_keys(&n, keys, err));
    if (names) {
        TRY(cu_ymap_enum(&n, "value", CU_REQUIRED, names, which, err));
    } else {
        *which = -1;
        TRY(cu_ymap_string(&n, "value", CU_REQUIRED, text, text_size, err));
    }
    return read_prov(&n, prov, err);
}

static cu_status read_id(const cu_ynode *map, const char *key, cu_yneed need, char *buf, size_t size, cu_error *err)
{
    TRY(cu_ymap_string(map, key, need, buf, size, err));
    cu_ynode n = cu_ymap_find(map, key);
    if (!cu_ynode_present(&n))
        return CU_OK;
    if (!buf[0])
        return cu_ynode_error(&n, err, "expected a non-empty name");
    for (const char *c = buf; *c; c++)
        if (!(isalnum((unsigned char)*c) || *c == '_' || *c == '-' || *c == '.'))
            return cu_ynode_error(&n, err,
                                  "expected a name of letters, digits, '_', '-' and '.', got '%s'", buf);
    return CU_OK;
}

static cu_status expect_list(const cu_ynode *n, const char *what, cu_error *err)
{
    TRY(cu_ynode_expect(n, CU_YSEQUENCE, err));
    if (cu_yseq_size(n) == 0)
        return cu_ynode_error(n, err, "expected at least one %s, got an empty list", what);
    return CU_OK;
}

/* ---- limits ----------------------------------------------------------------------------- */

static cu_std_limit *add_limit(cu_standard *s, const char *criterion, const char *sub, cu_limit_kind kind)
{
    if (s->n_limits >= CU_STD_MAX_LIMITS)
        return NULL;
    cu_std_limit *l = &s->limits[s->n_limits++];
    memset(l, 0, sizeof *l);
    snprintf(l->criterion, sizeof l->criterion, "%s", criterion);
    if (sub && *sub)
        snprintf(l->id, sizeof l->id, "%s.%s", criterion, sub);
    else
        snprintf(l->id, sizeof l->id, "%s", criterion);
    l->kind = kind;
    l->region = -1;
    l->curve = -1;
    l->applies = 1;
    return l;
}

int cu_standard_find_limit(const cu_standard *std, const char *id)
{
    for (int i = 0; i < std->n_limits; i++)
        if (!strcmp(std->limits[i].id, id))
            return i;
    return -1;
}

int cu_std_limit_decides(const cu_std_limit *l)
{
    return l->deciding && l->applies;
}

size_t cu_standard_matrix_size(const cu_standard *std)
{
    return (size_t)std->n_loads * (size_t)std->n_positions * (size_t)std->n_impactors;
}

/* ---- criteria --------------------------------------------------------------------------- */

typedef struct {
    cu_std_value limit[CU_STD_MAX_REGIONS];
    int clip_deciding;
    int has_hic[2], hic_deciding[2];
    cu_std_value hic[2];
    int has_ground, ground_allowed;
    cu_std_value min_clearance;
    int has_tip, tip_allowed;
    cu_std_value min_margin;
    int env_deciding;
} crit_tmp;

static cu_status load_clip(const cu_ynode *n, cu_standard *s, crit_tmp *t, cu_error *err)
{
    static const char *const keys[] = {"deciding", "clip", "duration", "lumped_region", "limits", NULL};
    TRY(cu_ynode_expect(n, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(n, keys, err));
    s->has_clip = 1;
    TRY(cu_ymap_bool(n, "deciding", CU_REQUIRED, &t->clip_deciding, err));
    int k = 0;
    TRY(read_choice(n, "clip", clip_names, &k, NULL, 0, &s->clip_kind_prov, err));
    s->clip_kind = (cu_clip_kind)k;
    TRY(read_value(n, "duration", CU_REQUIRED, CU_DIM_TIME, CU_RANGE(0.0, 10.0, CU_MIN_EXCL), &s->clip_duration,
                   NULL, err));
    cu_ynode lim;
    TRY(cu_ymap_get(n, "limits", CU_REQUIRED, &lim, err));
    TRY(cu_ynode_expect(&lim, CU_YMAPPING, err));
    size_t nr = cu_ymap_size(&lim);
    if (nr == 0)
        return cu_ynode_error(&lim, err, "expected at least one body region with its limit, got none");
    if (nr > CU_STD_MAX_REGIONS)
        return cu_ynode_error(&lim, err, "expected at most %d body regions, got %zu", CU_STD_MAX_REGIONS, nr);
    for (size_t i = 0; i < nr; i++) {
        cu_ynode key = cu_ymap_key(&lim, i), val = cu_ymap_value(&lim, i);
        const char *name = cu_ynode_text(&key);
        if (!name || !name[0] || strlen(name) >= CU_STD_ID || !strcmp(name, "lowest"))
            return cu_ynode_error(&key, err, "expected a body region name (not 'lowest', under %d characters)",
                                  CU_STD_ID);
        snprintf(s->region_name[i], CU_STD_ID, "%s", name);
        TRY(read_value_node(&val, CU_DIM_ACCEL_G, CU_POSITIVE, &t->limit[i], err));
    }
    s->n_regions = (int)nr;
    char region[CU_STD_ID] = "";
    int dummy;
    TRY(read_choice(n, "lumped_region", NULL, &dummy, region, sizeof region, &s->lumped_prov, err));
    if (!strcmp(region, "lowest")) {
        s->lumped_lowest = 1;
        s->lumped_region = -1;
    } else {
        s->lumped_lowest = 0;
        s->lumped_region = -1;
        for (int i = 0; i < s->n_regions; i++)
            if (!strcmp(region, s->region_name[i]))
                s->lumped_region = i;
        if (s->lumped_region < 0) {
            cu_ynode ln = cu_ymap_find(n, "lumped_region"), lv = cu_ymap_find(&ln, "value");
            char list[256] = "lowest";
            for (int i = 0; i < s->n_regions; i++) {
                strncat(list, ", ", sizeof list - strlen(list) - 1);
                strncat(list, s->region_name[i], sizeof list - strlen(list) - 1);
            }
            return cu_ynode_error(&lv, err, "expected one of %s, got '%s'", list, region);
        }
    }
    return CU_OK;
}

static int region_applies(const cu_standard *s, int region)
{
    return region < 0 || s->lumped_lowest || region == s->lumped_region;
}

static cu_status load_hic(const cu_ynode *n, int which, crit_tmp *t, cu_error *err)
{
    static const char *const keys[] = {"deciding", "limit", NULL};
    TRY(cu_ynode_expect(n, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(n, keys, err));
    t->has_hic[which] = 1;
    TRY(cu_ymap_bool(n, "deciding", CU_REQUIRED, &t->hic_deciding[which], err));
    return read_value(n, "limit", CU_REQUIRED, CU_DIM_NONE, CU_POSITIVE, &t->hic[which], NULL, err);
}

static cu_status load_ground(const cu_ynode *n, crit_tmp *t, cu_error *err)
{
    static const char *const keys[] = {"allowed", "min_clearance", NULL};
    TRY(cu_ynode_expect(n, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(n, keys, err));
    t->has_ground = 1;
    TRY(cu_ymap_bool(n, "allowed", CU_REQUIRED, &t->ground_allowed, err));
    return read_value(n, "min_clearance", CU_REQUIRED, CU_DIM_LENGTH, CU_NONNEG, &t->min_clearance, NULL, err);
}

static cu_status load_tip(const cu_ynode *n, crit_tmp *t, cu_error *err)
{
    static const char *const keys[] = {"allowed", "min_stability_margin", NULL};
    TRY(cu_ynode_expect(n, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(n, keys, err));
    t->has_tip = 1;
    TRY(cu_ymap_bool(n, "allowed", CU_REQUIRED, &t->tip_allowed, err));
    return read_value(n, "min_stability_margin", CU_REQUIRED, CU_DIM_NONE, CU_RANGE(0.0, 1.0, CU_MAX_EXCL),
                      &t->min_margin, NULL, err);
}

/* A limit-curve point [duration, level]. */
static cu_status read_point(const cu_ynode *p, double *T, double *a, cu_error *err)
{
    if (cu_ynode_kind(p) != CU_YSEQUENCE || cu_yseq_size(p) != 2) {
        char got[96];
        cu_ynode_describe(p, got, sizeof got);
        return cu_ynode_error(p, err, "expected a point [duration, level], e.g. [3 ms, 60 g], got %s", got);
    }
    cu_ynode tn = cu_yseq_item(p, 0), an = cu_yseq_item(p, 1);
    if (cu_ynode_kind(&tn) == CU_YSCALAR && cu_units_is_plain_number(cu_ynode_text(&tn)))
        return cu_ynode_error(&tn, err, "expected a duration written with its unit (e.g. '%s ms'), got '%s'",
                              cu_ynode_text(&tn), cu_ynode_text(&tn));
    if (cu_ynode_kind(&an) == CU_YSCALAR && cu_units_is_plain_number(cu_ynode_text(&an)))
        return cu_ynode_error(&an, err, "expected a level written with its unit (e.g. '%s g'), got '%s'",
                              cu_ynode_text(&an), cu_ynode_text(&an));
    TRY(cu_ynode_quantity(&tn, CU_DIM_TIME, CU_NONNEG, T, err));
    return cu_ynode_quantity(&an, CU_DIM_ACCEL_G, CU_POSITIVE, a, err);
}

static cu_status load_curve(const cu_ynode *cn, cu_standard *s, cu_std_curve *c, const crit_tmp *t,
                            double *T, double *a, size_t *np, cu_error *err)
{
    static const char *const keys[] = {"id", "name", "region", "deciding", "interpolation", "points",
                                       "derived_from", "source", "status", "by", NULL};
    static const char *const interp_names[] = {"step", "linear", NULL};
    static const char *const derived_names[] = {"hic15", "hic36", NULL};
    TRY(cu_ynode_expect(cn, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(cn, keys, err));
    memset(c, 0, sizeof *c);
    TRY(read_id(cn, "id", CU_REQUIRED, c->id, sizeof c->id, err));
    for (int i = 0; i < s->n_curves; i++)
        if (!strcmp(s->curves[i].id, c->id)) {
            cu_ynode idn = cu_ymap_find(cn, "id");
            return cu_ynode_error(&idn, err, "expected a curve id not used before, got '%s' again", c->id);
        }
    char name[128];
    snprintf(name, sizeof name, "%s", c->id);
    TRY(cu_ymap_string(cn, "name", CU_OPTIONAL, name, sizeof name, err));
    cu_ynode rn = cu_ymap_find(cn, "region");
    if (cu_ynode_present(&rn)) {
        TRY(cu_ynode_string(&rn, c->region_name, sizeof c->region_name, err));
        int found = 0;
        for (int i = 0; i < s->n_regions; i++)
            if (!strcmp(s->region_name[i], c->region_name))
                found = 1;
        if (!found) {
            char list[256] = "";
            for (int i = 0; i < s->n_regions; i++) {
                if (i)
                    strncat(list, ", ", sizeof list - strlen(list) - 1);
                strncat(list, s->region_name[i], sizeof list - strlen(list) - 1);
            }
            return cu_ynode_error(&rn, err,
                                  "expected a body region of criteria.clip_acceleration.limits (%s), got '%s'",
                                  list[0] ? list : "none defined", c->region_name);
        }
    }
    int deciding = 0;
    TRY(cu_ymap_bool(cn, "deciding", CU_REQUIRED, &deciding, err));
    TRY(read_prov(cn, &c->prov, err));
    cu_ynode dn = cu_ymap_find(cn, "derived_from");
    cu_ynode pn = cu_ymap_find(cn, "points"), in = cu_ymap_find(cn, "interpolation");
    *np = 0;
    if (cu_ynode_present(&dn)) {
        if (cu_ynode_present(&pn))
            return cu_ynode_error(&pn, err, "a derived curve has no points of its own (derived_from is given)");
        if (cu_ynode_present(&in))
            return cu_ynode_error(&in, err, "a derived curve has no interpolation of its own (derived_from is given)");
        int w = 0;
        TRY(cu_ynode_enum(&dn, derived_names, &w, err));
        if (!t->has_hic[w])
            return cu_ynode_error(&dn, err, "expected a criterion of this standard, got '%s' (criteria.%s is not defined)",
                                  derived_names[w], derived_names[w]);
        c->derived_from = w == 0 ? 15 : 36;
        snprintf(c->curve.name, sizeof c->curve.name, "%s", name);
        c->curve.deciding = deciding;
        return CU_OK;
    }
    int interp = 0;
    TRY(cu_ymap_enum(cn, "interpolation", CU_REQUIRED, interp_names, &interp, err));
    TRY(cu_ymap_get(cn, "points", CU_REQUIRED, &pn, err));
    TRY(expect_list(&pn, "point [duration, level]", err));
    size_t n = cu_yseq_size(&pn);
    if (n > CU_LIMIT_MAX_POINTS)
        return cu_ynode_error(&pn, err, "expected at most %d points, got %zu", CU_LIMIT_MAX_POINTS, n);
    for (size_t i = 0; i < n; i++) {
        cu_ynode p = cu_yseq_item(&pn, i);
        TRY(read_point(&p, &T[i], &a[i], err));
        if (i > 0 && !(T[i] > T[i - 1]))
            return cu_ynode_error(&p, err, "expected durations that increase from point to point, got %g s after %g s",
                                  T[i], T[i - 1]);
    }
    cu_error e2;
    cu_error_clear(&e2);
    if (cu_limit_curve_init(&c->curve, name, c->prov.source, cu_prov_status_name(c->prov.status), deciding,
                            (cu_limit_interp)interp, T, a, n, &e2) != CU_OK)
        return cu_ynode_error(&pn, err, "%s", e2.message);
    *np = n;
    return CU_OK;
}

static cu_status load_envelope(const cu_ynode *n, cu_standard *s, crit_tmp *t, cu_error *err)
{
    static const char *const keys[] = {"deciding", "clip", "curves", NULL};
    TRY(cu_ynode_expect(n, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(n, keys, err));
    s->has_envelope = 1;
    TRY(cu_ymap_bool(n, "deciding", CU_REQUIRED, &t->env_deciding, err));
    s->envelope_clip_kind = s->has_clip ? s->clip_kind : CU_CLIP_CONTINUOUS;
    cu_ynode kn = cu_ymap_find(n, "clip");
    if (cu_ynode_present(&kn)) {
        int k = 0;
        cu_provenance p;
        TRY(read_choice(n, "clip", clip_names, &k, NULL, 0, &p, err));
        s->envelope_clip_kind = (cu_clip_kind)k;
    } else if (!s->has_clip) {
        return cu_ynode_error(n, err,
                              "missing required key 'clip' (the clip definition of the envelope: there is no "
                              "clip_acceleration criterion to take it from)");
    }
    cu_ynode cl;
    TRY(cu_ymap_get(n, "curves", CU_REQUIRED, &cl, err));
    TRY(expect_list(&cl, "limit curve", err));
    size_t nc = cu_yseq_size(&cl);
    if (nc > CU_STD_MAX_CURVES)
        return cu_ynode_error(&cl, err, "expected at most %d curves, got %zu", CU_STD_MAX_CURVES, nc);
    double *T = malloc(CU_LIMIT_MAX_POINTS * sizeof *T), *a = malloc(CU_LIMIT_MAX_POINTS * sizeof *a);
    cu_limit_curve *explicit_curves = malloc(CU_STD_MAX_CURVES * sizeof *explicit_curves);
    cu_status st = CU_OK;
    if (!T || !a || !explicit_curves)
        st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (limit curves)");
    size_t n_explicit = 0;
    for (size_t i = 0; !st && i < nc; i++) {
        cu_ynode cn = cu_yseq_item(&cl, i);
        size_t np = 0;
        st = load_curve(&cn, s, &s->curves[s->n_curves], t, T, a, &np, err);
        if (!st) {
            if (!s->curves[s->n_curves].derived_from)
                explicit_curves[n_explicit++] = s->curves[s->n_curves].curve;
            s->n_curves++;
        }
    }
    /* The duration grid holds every breakpoint of the explicit curves; a derived curve is then
     * sampled on that grid, so its breakpoints are grid points too and the grid is final. */
    double *grid = NULL;
    size_t ng = 0;
    if (!st) {
        cu_error e2;
        cu_error_clear(&e2);
        if (cu_envelope_grid(explicit_curves, n_explicit, 0, &grid, &ng, &e2) != CU_OK)
            st = cu_ynode_error(&cl, err, "%s", e2.message);
        else if (ng > CU_STD_MAX_GRID || ng > CU_LIMIT_MAX_POINTS)
            st = cu_ynode_error(&cl, err, "the curves need a grid of %zu durations, more than %d", ng,
                                CU_LIMIT_MAX_POINTS);
    }
    if (!st) {
        s->n_grid = ng;
        memcpy(s->grid_s, grid, ng * sizeof *grid);
        for (int i = 0; !st && i < s->n_curves; i++) {
            cu_std_curve *c = &s->curves[i];
            if (!c->derived_from)
                continue;
            int w = c->derived_from == 15 ? 0 : 1;
            char name[128];
            snprintf(name, sizeof name, "%s", c->curve.name);
            int deciding = c->curve.deciding;
            cu_error e2;
            cu_error_clear(&e2);
            cu_ynode cn = cu_yseq_item(&cl, (size_t)i);
            if (cu_limit_curve_hic(&c->curve, name, t->hic[w].value, c->derived_from * 1e-3, grid, ng, &e2) != CU_OK) {
                st = cu_ynode_error(&cn, err, "%s", e2.message);
                break;
            }
            c->curve.deciding = deciding;
            snprintf(c->curve.status, sizeof c->curve.status, "%s", cu_prov_status_name(c->prov.status));
        }
    }
    free(grid);
    free(T);
    free(a);
    free(explicit_curves);
    return st;
}

/* ---- declared-data checks --------------------------------------------------------------- */

static cu_status load_declared(const cu_ynode *n, cu_standard *s, cu_error *err)
{
    static const char *const keys[] = {"id", "quantity", "min", "max", NULL};
    static const cu_dim dims[] = {CU_DIM_MASS, CU_DIM_LENGTH, CU_DIM_LENGTH, CU_DIM_AREA, CU_DIM_LENGTH};
    TRY(expect_list(n, "declared-data check", err));
    size_t nd = cu_yseq_size(n);
    if (nd > CU_STD_MAX_DECLARED)
        return cu_ynode_error(n, err, "expected at most %d declared-data checks, got %zu", CU_STD_MAX_DECLARED, nd);
    for (size_t i = 0; i < nd; i++) {
        cu_ynode d = cu_yseq_item(n, i);
        TRY(cu_ynode_expect(&d, CU_YMAPPING, err));
        TRY(cu_ymap_check_keys(&d, keys, err));
        cu_std_declared *x = &s->declared[s->n_declared];
        memset(x, 0, sizeof *x);
        int q = 0;
        TRY(cu_ymap_enum(&d, "quantity", CU_REQUIRED, decl_names, &q, err));
        x->quantity = (cu_decl_quantity)q;
        char id[CU_STD_ID];
        snprintf(id, sizeof id, "%s", decl_names[q]);
        TRY(read_id(&d, "id", CU_OPTIONAL, id, sizeof id, err));
        snprintf(x->id, sizeof x->id, "declared.%s", id);
        for (int j = 0; j < s->n_declared; j++)
            if (!strcmp(s->declared[j].id, x->id))
                return cu_ynode_error(&d, err, "expected a declared-data check with a new id, got '%s' again (give 'id')",
                                      id);
        TRY(read_value(&d, "min", CU_OPTIONAL, dims[q], CU_NONNEG, &x->min, &x->has_min, err));
        TRY(read_value(&d, "max", CU_OPTIONAL, dims[q], CU_NONNEG, &x->max, &x->has_max, err));
        if (!x->has_min && !x->has_max)
            return cu_ynode_error(&d, err, "expected a 'min' or a 'max' (or both) for the declared %s", decl_names[q]);
        if (x->has_min && x->has_max && x->min.value > x->max.value) {
            cu_ynode mn = cu_ymap_find(&d, "max");
            return cu_ynode_error(&mn, err, "expected max >= min");
        }
        s->n_declared++;
    }
    return CU_OK;
}

/* ---- matrix ----------------------------------------------------------------------------- */

static const char *const drop_keys[] = {"height", "height_above_top", "impact_velocity", NULL};

/* One of height / height_above_top / impact_velocity, with provenance, in map. */
static cu_status read_drop(const cu_ynode *map, cu_drop_kind *kind, cu_std_value *v, cu_error *err)
{
    int which = -1;
    TRY(cu_ymap_one_of(map, drop_keys, CU_REQUIRED, &which, err));
    *kind = (cu_drop_kind)which;
    cu_dim dim = which == CU_DROP_VELOCITY ? CU_DIM_VELOCITY : CU_DIM_LENGTH;
    return read_value(map, drop_keys[which], CU_REQUIRED, dim, CU_POSITIVE, v, NULL, err);
}

/* Names are built with vsnprintf: a too-long name is cut, which is harmless (names are checked
 * for uniqueness afterwards). */
static void set_name(char *buf, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void set_name(char *buf, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, size, fmt, ap);
    va_end(ap);
}

static void fmt_num(char *buf, size_t size, double v)
{
    snprintf(buf, size, "%.6g", v);
}

static void drop_name(char *buf, size_t size, cu_drop_kind k, double v)
{
    char num[32];
    fmt_num(num, sizeof num, v);
    if (k == CU_DROP_HEIGHT)
        snprintf(buf, size, "h%sm", num);
    else if (k == CU_DROP_HEIGHT_ABOVE_TOP)
        snprintf(buf, size, "f%sm", num);
    else
        snprintf(buf, size, "v%sm_s", num);
}

static cu_status unique_name(const cu_ynode *at, const char *name, const char (*names)[CU_STD_ID], size_t stride,
                             int n, cu_error *err)
{
    const char *p = (const char *)names;
    for (int i = 0; i < n; i++)
        if (!strcmp(p + (size_t)i * stride, name))
            return cu_ynode_error(at, err, "expected a name not used before in this list, got '%s' again (give 'name')",
                                  name);
    return CU_OK;
}

static cu_status load_loads(const cu_ynode *mx, cu_standard *s, cu_error *err)
{
    static const char *const load_keys[] = {"name", "mass", "height", "height_above_top", "impact_velocity", NULL};
    static const char *const dkeys[] = {"name", "height", "height_above_top", "impact_velocity", NULL};
    cu_ynode masses = cu_ymap_find(mx, "masses"), drops = cu_ymap_find(mx, "drops"), loads = cu_ymap_find(mx, "loads");
    int hm = cu_ynode_present(&masses), hd = cu_ynode_present(&drops), hl = cu_ynode_present(&loads);
    if (hl && (hm || hd)) {
        cu_ynode at = hm ? masses : drops;
        return cu_ynode_error(&at, err, "expected either 'loads' or 'masses' with 'drops', not both forms");
    }
    if (!hl && !(hm && hd)) {
        if (hm || hd) {
            return cu_ynode_error(mx, err, "empty matrix: missing required key '%s' (masses and drops go together)",
                                  hm ? "drops" : "masses");
        }
        return cu_ynode_error(mx, err, "empty matrix: expected 'masses' and 'drops', or 'loads'");
    }
    if (hl) {
        TRY(expect_list(&loads, "load {mass, height|height_above_top|impact_velocity} (empty matrix)", err));
        size_t n = cu_yseq_size(&loads);
        if (n > CU_STD_MAX_LOADS)
            return cu_ynode_error(&loads, err, "expected at most %d loads, got %zu", CU_STD_MAX_LOADS, n);
        for (size_t i = 0; i < n; i++) {
            cu_ynode ln = cu_yseq_item(&loads, i);
            TRY(cu_ynode_expect(&ln, CU_YMAPPING, err));
            TRY(cu_ymap_check_keys(&ln, load_keys, err));
            cu_std_load *L = &s->loads[i];
            memset(L, 0, sizeof *L);
            TRY(read_value(&ln, "mass", CU_REQUIRED, CU_DIM_MASS, CU_POSITIVE, &L->mass, NULL, err));
            TRY(read_drop(&ln, &L->drop_kind, &L->drop, err));
            char mn[32], dn[48];
            fmt_num(mn, sizeof mn, L->mass.value);
            drop_name(dn, sizeof dn, L->drop_kind, L->drop.value);
            set_name(L->name, sizeof L->name, "%skg-%s", mn, dn);
            TRY(read_id(&ln, "name", CU_OPTIONAL, L->name, sizeof L->name, err));
            TRY(unique_name(&ln, L->name, &s->loads[0].name, sizeof s->loads[0], (int)i, err));
        }
        s->n_loads = (int)n;
        s->loads_factorial = 0;
        return CU_OK;
    }
    TRY(expect_list(&masses, "mass (empty matrix)", err));
    TRY(expect_list(&drops, "drop {height|height_above_top|impact_velocity} (empty matrix)", err));
    size_t nm = cu_yseq_size(&masses), nd = cu_yseq_size(&drops);
    if (nm > CU_STD_MAX_AXIS)
        return cu_ynode_error(&masses, err, "expected at most %d masses, got %zu", CU_STD_MAX_AXIS, nm);
    if (nd > CU_STD_MAX_LOADS / CU_STD_MAX_AXIS)
        return cu_ynode_error(&drops, err, "expected at most %d drops, got %zu", CU_STD_MAX_LOADS / CU_STD_MAX_AXIS, nd);
    cu_std_load drop_tmp[CU_STD_MAX_LOADS / CU_STD_MAX_AXIS];
    for (size_t j = 0; j < nd; j++) {
        cu_ynode dn = cu_yseq_item(&drops, j);
        TRY(cu_ynode_expect(&dn, CU_YMAPPING, err));
        TRY(cu_ymap_check_keys(&dn, dkeys, err));
        cu_std_load *D = &drop_tmp[j];
        memset(D, 0, sizeof *D);
        TRY(read_drop(&dn, &D->drop_kind, &D->drop, err));
        drop_name(D->name, sizeof D->name, D->drop_kind, D->drop.value);
        TRY(read_id(&dn, "name", CU_OPTIONAL, D->name, sizeof D->name, err));
        TRY(unique_name(&dn, D->name, &drop_tmp[0].name, sizeof drop_tmp[0], (int)j, err));
    }
    s->n_loads = 0;
    for (size_t i = 0; i < nm; i++) {
        cu_ynode mn = cu_yseq_item(&masses, i);
        cu_std_value m;
        TRY(read_value_node(&mn, CU_DIM_MASS, CU_POSITIVE, &m, err));
        for (size_t k = 0; k < i; k++)
            if (s->loads[k * nd].mass.value == m.value)
                return cu_ynode_error(&mn, err, "expected a mass not listed before, got %.6g kg again", m.value);
        char num[32];
        fmt_num(num, sizeof num, m.value);
        for (size_t j = 0; j < nd; j++) {
            cu_std_load *L = &s->loads[s->n_loads++];
            *L = drop_tmp[j];
            L->mass = m;
            set_name(L->name, sizeof L->name, "%skg-%s", num, drop_tmp[j].name);
        }
    }
    s->n_masses = (int)nm;
    s->n_drops = (int)nd;
    s->loads_factorial = 1;
    return CU_OK;
}

static cu_status load_positions(const cu_ynode *pl, cu_standard *s, cu_error *err)
{
    static const char *const side_names[] = {"right", "left", "front", "back", NULL};
    static const char *const keys[] = {"name", "centre", "offset", "direction", "from_wall", "wall", "x", "y",
                                       "source", "status", "by", NULL};
    TRY(expect_list(pl, "position (empty matrix)", err));
    size_t n = cu_yseq_size(pl);
    if (n > CU_STD_MAX_AXIS)
        return cu_ynode_error(pl, err, "expected at most %d positions, got %zu", CU_STD_MAX_AXIS, n);
    for (size_t i = 0; i < n; i++) {
        cu_ynode p = cu_yseq_item(pl, i);
        TRY(cu_ynode_expect(&p, CU_YMAPPING, err));
        TRY(cu_ymap_check_keys(&p, keys, err));
        cu_std_position *P = &s->positions[i];
        memset(P, 0, sizeof *P);
        cu_ynode c = cu_ymap_find(&p, "centre"), o = cu_ymap_find(&p, "offset"), w = cu_ymap_find(&p, "from_wall");
        cu_ynode x = cu_ymap_find(&p, "x"), y = cu_ymap_find(&p, "y");
        int hc = cu_ynode_present(&c), ho = cu_ynode_present(&o), hw = cu_ynode_present(&w);
        int hxy = cu_ynode_present(&x) || cu_ynode_present(&y);
        if (hc + ho + hw + hxy != 1)
            return cu_ynode_error(&p, err,
                                  "expected exactly one form of position: centre: true, offset (+ direction), "
                                  "from_wall (+ wall) or x/y");
        cu_ynode src = cu_ymap_find(&p, "source"), sts = cu_ymap_find(&p, "status");
        if (!hc && (cu_ynode_present(&src) || cu_ynode_present(&sts))) {
            cu_ynode at = cu_ynode_present(&src) ? src : sts;
            return cu_ynode_error(&at, err, "source/status here belong to a centre position; the distance or "
                                            "coordinates carry their own provenance");
        }
        cu_ynode dir = cu_ymap_find(&p, "direction"), wall = cu_ymap_find(&p, "wall");
        if (!ho && cu_ynode_present(&dir))
            return cu_ynode_error(&dir, err, "'direction' goes with 'offset'");
        if (!hw && cu_ynode_present(&wall))
            return cu_ynode_error(&wall, err, "'wall' goes with 'from_wall'");
        int side = CU_SIDE_RIGHT;
        cu_std_value v;
        char num[32], nm[CU_STD_ID];
        if (hc) {
            int yes = 0;
            TRY(cu_ynode_bool(&c, &yes, err));
            if (!yes)
                return cu_ynode_error(&c, err, "expected 'centre: true' (leave the entry out otherwise)");
            P->pos.kind = CU_POS_CENTRE;
            TRY(read_prov(&p, &P->prov, err));
            snprintf(nm, sizeof nm, "centre");
        } else if (ho) {
            TRY(read_value_node(&o, CU_DIM_LENGTH, CU_NONNEG, &v, err));
            TRY(cu_ymap_enum(&p, "direction", CU_OPTIONAL, side_names, &side, err));
            P->pos.kind = CU_POS_OFFSET;
            P->pos.distance_m = v.value;
            P->prov = v.prov;
            fmt_num(num, sizeof num, v.value * 100.0);
            snprintf(nm, sizeof nm, "offset%scm-%s", num, side_names[side]);
        } else if (hw) {
            TRY(read_value_node(&w, CU_DIM_LENGTH, CU_NONNEG, &v, err));
            TRY(cu_ymap_enum(&p, "wall", CU_OPTIONAL, side_names, &side, err));
            P->pos.kind = CU_POS_FROM_WALL;
            P->pos.distance_m = v.value;
            P->prov = v.prov;
            fmt_num(num, sizeof num, v.value * 100.0);
            snprintf(nm, sizeof nm, "wall%scm-%s", num, side_names[side]);
        } else {
            cu_std_value vx = {.value = 0.0, .prov = {.status = CU_PROV_ASSUMED}}, vy = vx;
            int px = 0, py = 0;
            TRY(read_value(&p, "x", CU_OPTIONAL, CU_DIM_LENGTH, CU_ANY, &vx, &px, err));
            TRY(read_value(&p, "y", CU_OPTIONAL, CU_DIM_LENGTH, CU_ANY, &vy, &py, err));
            P->pos.kind = CU_POS_XY;
            P->pos.x_m = vx.value;
            P->pos.y_m = vy.value;
            P->prov = px ? vx.prov : vy.prov;
            char nx[32], ny[32];
            fmt_num(nx, sizeof nx, vx.value);
            fmt_num(ny, sizeof ny, vy.value);
            set_name(nm, sizeof nm, "x%s-y%s", nx, ny);
        }
        P->pos.side = (cu_side)side;
        snprintf(P->name, sizeof P->name, "%s", nm);
        TRY(read_id(&p, "name", CU_OPTIONAL, P->name, sizeof P->name, err));
        TRY(unique_name(&p, P->name, &s->positions[0].name, sizeof s->positions[0], (int)i, err));
    }
    s->n_positions = (int)n;
    return CU_OK;
}

/* matrix.edge_distance: an impact that close to the right wall joins the positions as "edge"
 * (jumpers land on the frame tube or within a hand's width of it; docs/model.md Sec. 11) */
static cu_status load_edge(const cu_ynode *mx, cu_standard *s, cu_error *err)
{
    int present = 0;
    TRY(read_value(mx, "edge_distance", CU_OPTIONAL, CU_DIM_LENGTH, CU_NONNEG, &s->edge_distance, &present, err));
    s->has_edge = present;
    if (!present)
        return CU_OK;
    cu_ynode at = cu_ymap_find(mx, "edge_distance");
    if (s->n_positions >= CU_STD_MAX_AXIS)
        return cu_ynode_error(&at, err, "expected at most %d positions with the edge, got %d and the edge",
                              CU_STD_MAX_AXIS, s->n_positions);
    cu_std_position *P = &s->positions[s->n_positions];
    memset(P, 0, sizeof *P);
    P->pos.kind = CU_POS_FROM_WALL;
    P->pos.distance_m = s->edge_distance.value;
    P->pos.side = CU_SIDE_RIGHT;
    P->prov = s->edge_distance.prov;
    snprintf(P->name, sizeof P->name, "edge");
    TRY(unique_name(&at, P->name, &s->positions[0].name, sizeof s->positions[0], s->n_positions, err));
    s->n_positions++;
    return CU_OK;
}

static cu_status load_impactors(const cu_ynode *il, cu_standard *s, cu_error *err)
{
    static const char *const shapes[] = {"sphere", "plate", NULL};
    static const char *const sphere_keys[] = {"name", "shape", "radius", NULL};
    static const char *const plate_keys[] = {"name", "shape", "width", "length", NULL};
    TRY(expect_list(il, "impactor (empty matrix)", err));
    size_t n = cu_yseq_size(il);
    if (n > CU_STD_MAX_AXIS)
        return cu_ynode_error(il, err, "expected at most %d impactors, got %zu", CU_STD_MAX_AXIS, n);
    for (size_t i = 0; i < n; i++) {
        cu_ynode p = cu_yseq_item(il, i);
        TRY(cu_ynode_expect(&p, CU_YMAPPING, err));
        cu_std_impactor *I = &s->impactors[i];
        memset(I, 0, sizeof *I);
        int shape = 0;
        TRY(cu_ymap_enum(&p, "shape", CU_REQUIRED, shapes, &shape, err));
        TRY(cu_ymap_check_keys(&p, shape == 0 ? sphere_keys : plate_keys, err));
        I->imp.shape = (cu_shape)shape;
        cu_std_value v;
        if (shape == 0) {
            TRY(read_value(&p, "radius", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &v, NULL, err));
            I->imp.radius_m = v.value;
            I->prov[0] = v.prov;
        } else {
            TRY(read_value(&p, "width", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &v, NULL, err));
            I->imp.width_m = v.value;
            I->prov[0] = v.prov;
            TRY(read_value(&p, "length", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &v, NULL, err));
            I->imp.length_m = v.value;
            I->prov[1] = v.prov;
        }
        snprintf(I->name, sizeof I->name, "%s", shapes[shape]);
        TRY(read_id(&p, "name", CU_OPTIONAL, I->name, sizeof I->name, err));
        TRY(unique_name(&p, I->name, &s->impactors[0].name, sizeof s->impactors[0], (int)i, err));
    }
    s->n_impactors = (int)n;
    return CU_OK;
}

static void default_value(cu_std_value *v, double value, const char *source)
{
    memset(v, 0, sizeof *v);
    v->value = value;
    snprintf(v->prov.source, sizeof v->prov.source, "%s", source);
    v->prov.status = CU_PROV_ASSUMED;
}

static cu_status load_matrix(const cu_ynode *mx, cu_standard *s, cu_error *err)
{
    static const char *const keys[] = {"masses", "drops", "loads", "positions", "impactors", "horizontal_velocity",
                                       "ground_slope", "ground_friction", "edge_distance", NULL};
    TRY(cu_ynode_expect(mx, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(mx, keys, err));
    TRY(load_loads(mx, s, err));
    cu_ynode pl, il;
    TRY(cu_ymap_get(mx, "positions", CU_REQUIRED, &pl, err));
    TRY(load_positions(&pl, s, err));
    TRY(load_edge(mx, s, err));
    TRY(cu_ymap_get(mx, "impactors", CU_REQUIRED, &il, err));
    TRY(load_impactors(&il, s, err));
    default_value(&s->horizontal_velocity, 0.0, "Cushion default: no horizontal speed (docs/input.md)");
    default_value(&s->ground_slope, 0.0, "Cushion default: level ground (docs/input.md)");
    default_value(&s->ground_friction, 0.3, "Cushion default 0.3, the paper's value (docs/input.md)");
    TRY(read_value(mx, "horizontal_velocity", CU_OPTIONAL, CU_DIM_VELOCITY, CU_NONNEG, &s->horizontal_velocity, NULL,
                   err));
    TRY(read_value(mx, "ground_slope", CU_OPTIONAL, CU_DIM_ANGLE, CU_RANGE(0.0, 0.5 * PI, CU_MAX_EXCL),
                   &s->ground_slope, NULL, err));
    TRY(read_value(mx, "ground_friction", CU_OPTIONAL, CU_DIM_NONE, CU_NONNEG, &s->ground_friction, NULL, err));
    return CU_OK;
}

static cu_status load_numerics(const cu_ynode *n, cu_standard *s, cu_error *err)
{
    static const char *const keys[] = {"energy_residual_max", "error_factor", "error_estimate", NULL};
    static const char *const estimates[] = {"rerun_100x_tighter", NULL};
    TRY(cu_ynode_expect(n, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(n, keys, err));
    TRY(read_value(n, "energy_residual_max", CU_REQUIRED, CU_DIM_NONE, CU_RANGE(0.0, 1.0, CU_MIN_EXCL),
                   &s->energy_residual_max, NULL, err));
    TRY(read_value(n, "error_factor", CU_REQUIRED, CU_DIM_NONE, CU_RANGE(1.0, 1e6, 0), &s->error_factor, NULL, err));
    int w = 0;
    return read_choice(n, "error_estimate", estimates, &w, NULL, 0, &s->error_estimate_prov, err);
}

/* ---- the file ----------------------------------------------------------------------------- */

static cu_status load_criteria(const cu_ynode *cr, cu_standard *s, cu_error *err)
{
    TRY(cu_ynode_expect(cr, CU_YMAPPING, err));
    size_t n = cu_ymap_size(cr);
    if (n == 0)
        return cu_ynode_error(cr, err, "expected at least one criterion, got none");
    for (size_t i = 0; i < n; i++) {
        cu_ynode k = cu_ymap_key(cr, i);
        const char *name = cu_ynode_text(&k);
        int ok = 0;
        for (int j = 0; criterion_names[j]; j++)
            if (!strcmp(name, criterion_names[j]))
                ok = 1;
        if (!ok)
            return cu_ynode_error(&k, err,
                                  "unknown criterion '%.80s' (known criteria: clip_acceleration, envelope, hic15, "
                                  "hic36, ground_contact, tip_over)",
                                  name);
    }
    crit_tmp *t = calloc(1, sizeof *t);
    if (!t)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    cu_status st = CU_OK;
    cu_ynode c = cu_ymap_find(cr, "clip_acceleration");
    if (cu_ynode_present(&c))
        st = load_clip(&c, s, t, err);
    const char *hic_keys[2] = {"hic15", "hic36"};
    for (int w = 0; w < 2 && !st; w++) {
        cu_ynode h = cu_ymap_find(cr, hic_keys[w]);
        if (cu_ynode_present(&h))
            st = load_hic(&h, w, t, err);
    }
    cu_ynode g = cu_ymap_find(cr, "ground_contact"), tp = cu_ymap_find(cr, "tip_over"),
             ev = cu_ymap_find(cr, "envelope");
    if (!st && cu_ynode_present(&g))
        st = load_ground(&g, t, err);
    if (!st && cu_ynode_present(&tp))
        st = load_tip(&tp, t, err);
    if (!st && cu_ynode_present(&ev))
        st = load_envelope(&ev, s, t, err);
    if (st) {
        free(t);
        return st;
    }

    /* the flattened limits, in a fixed order */
    for (int i = 0; i < s->n_regions && s->has_clip; i++) {
        cu_std_limit *l = add_limit(s, "clip_acceleration", s->region_name[i], CU_LIM_CLIP);
        l->deciding = t->clip_deciding;
        l->region = i;
        l->applies = region_applies(s, i);
        l->value = t->limit[i].value;
        l->prov = t->limit[i].prov;
        snprintf(l->unit, sizeof l->unit, "g");
    }
    for (int i = 0; i < s->n_curves; i++) {
        cu_std_curve *cv = &s->curves[i];
        cu_std_limit *l = add_limit(s, "envelope", cv->id, CU_LIM_ENVELOPE);
        l->deciding = t->env_deciding && cv->curve.deciding;
        l->curve = i;
        l->region = -1;
        for (int r = 0; r < s->n_regions; r++)
            if (cv->region_name[0] && !strcmp(cv->region_name, s->region_name[r]))
                l->region = r;
        l->applies = region_applies(s, l->region);
        l->value = NAN;
        l->prov = cv->prov;
        snprintf(l->unit, sizeof l->unit, "g");
    }
    for (int w = 0; w < 2; w++) {
        if (!t->has_hic[w])
            continue;
        cu_std_limit *l = add_limit(s, hic_keys[w], NULL, w == 0 ? CU_LIM_HIC15 : CU_LIM_HIC36);
        l->deciding = t->hic_deciding[w];
        l->value = t->hic[w].value;
        l->prov = t->hic[w].prov;
    }
    if (t->has_ground) {
        cu_std_limit *l = add_limit(s, "ground_contact", "min_clearance", CU_LIM_CLEARANCE);
        l->deciding = !t->ground_allowed;
        l->lower = 1;
        l->value = t->min_clearance.value;
        l->prov = t->min_clearance.prov;
        snprintf(l->unit, sizeof l->unit, "m");
    }
    if (t->has_tip) {
        cu_std_limit *l = add_limit(s, "tip_over", "min_stability_margin", CU_LIM_STABILITY);
        l->deciding = !t->tip_allowed;
        l->lower = 1;
        l->value = t->min_margin.value;
        l->prov = t->min_margin.prov;
    }
    for (int i = 0; i < s->n_limits; i++) {
        s->limits[i].original_value = s->limits[i].value;
        s->limits[i].original_deciding = s->limits[i].deciding;
        s->limits[i].original_prov = s->limits[i].prov;
    }
    free(t);
    return CU_OK;
}

static cu_status load_doc(cu_ydoc *doc, cu_standard *s, cu_error *err)
{
    static const char *const top_keys[] = {"standard", NULL};
    static const char *const keys[] = {"name",     "edition", "description", "gravity", "criteria",
                                       "declared", "matrix",  "numerics",    NULL};
    cu_ynode root = cu_yaml_root(doc), sn;
    TRY(cu_ynode_expect(&root, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(&root, top_keys, err));
    TRY(cu_ymap_get(&root, "standard", CU_REQUIRED, &sn, err));
    TRY(cu_ynode_expect(&sn, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(&sn, keys, err));
    TRY(cu_ymap_string(&sn, "name", CU_REQUIRED, s->name, sizeof s->name, err));
    TRY(cu_ymap_string(&sn, "edition", CU_REQUIRED, s->edition, sizeof s->edition, err));
    TRY(cu_ymap_string(&sn, "description", CU_OPTIONAL, s->description, sizeof s->description, err));
    if (!s->name[0]) {
        cu_ynode n = cu_ymap_find(&sn, "name");
        return cu_ynode_error(&n, err, "expected a non-empty name");
    }
    TRY(read_value(&sn, "gravity", CU_REQUIRED, CU_DIM_ACCEL, CU_POSITIVE, &s->gravity, NULL, err));
    cu_ynode cr, dn, mx, nu;
    TRY(cu_ymap_get(&sn, "criteria", CU_REQUIRED, &cr, err));
    TRY(load_criteria(&cr, s, err));
    TRY(cu_ymap_get(&sn, "declared", CU_OPTIONAL, &dn, err));
    if (cu_ynode_present(&dn))
        TRY(load_declared(&dn, s, err));
    TRY(cu_ymap_get(&sn, "matrix", CU_REQUIRED, &mx, err));
    TRY(load_matrix(&mx, s, err));
    TRY(cu_ymap_get(&sn, "numerics", CU_REQUIRED, &nu, err));
    return load_numerics(&nu, s, err);
}

static cu_status load_common(cu_ydoc *doc, const char *path, cu_standard *s, cu_error *err)
{
    memset(s, 0, sizeof *s);
    snprintf(s->path, sizeof s->path, "%s", path);
    s->lumped_region = -1;
    cu_status st = load_doc(doc, s, err);
    cu_yaml_free(doc);
    return st;
}

cu_status cu_standard_load(const char *path, cu_standard *std, cu_error *err)
{
    cu_error_clear(err);
    cu_ydoc *doc;
    TRY(cu_yaml_load(path, NULL, &doc, err));
    return load_common(doc, path, std, err);
}

cu_status cu_standard_load_string(const char *text, size_t len, const char *name, cu_standard *std, cu_error *err)
{
    cu_error_clear(err);
    cu_ydoc *doc;
    TRY(cu_yaml_load_string(text, len, name, &doc, err));
    return load_common(doc, name, std, err);
}
