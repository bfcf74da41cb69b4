/* case.c -- certification case files -> cu_case (keys: docs/certify.md, "Case files"). */
#include "case.h"

#include "calibrated.h"
#include "fsutil.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config_load.h"
#include "datapath.h"
#include "units.h"

#define TRY(expr)                                                                                   \
    do {                                                                                            \
        cu_status try_st_ = (expr);                                                                 \
        if (try_st_ != CU_OK)                                                                       \
            return try_st_;                                                                         \
    } while (0)

/* A vent area a policy returns may differ from the range ends by rounding. */
#define VENT_RANGE_SLACK 1e-12

const char *cu_vent_kind_name(cu_vent_kind k)
{
    switch (k) {
    case CU_VENTS_AREA: return "area";
    case CU_VENTS_OPENING: return "opening";
    case CU_VENTS_TABLE: return "table";
    }
    return "unknown";
}

cu_status cu_vent_policy_area(const cu_vent_policy *p, const cu_vent_query *q, double *area_m2, cu_error *err)
{
    const cu_cushion *c = q->cushion;
    double a = p->area_m2;
    if (p->kind == CU_VENTS_TABLE) {
        if (!p->area_for)
            return cu_error_set(err, CU_EINTERNAL, p->path, 0, 0, NULL, "the vent table policy has no area_for");
        TRY(p->area_for(p->ctx, q, &a, err));
    }
    double lo = c->vent_area_min_m2, hi = c->vent_area_max_m2, slack = VENT_RANGE_SLACK * (hi > 1.0 ? hi : 1.0);
    if (!isfinite(a) || a < lo - slack || a > hi + slack)
        return cu_error_set(err, CU_EINPUT, p->kind == CU_VENTS_TABLE ? p->path : "", 0, 0, NULL,
                            "the vent policy (%s) gives %.6g m^2 for %.6g kg at %.6g m/s, outside the cushion's "
                            "range vents.area = [%.6g, %.6g] m^2",
                            p->description, a, q->mass_kg, q->impact_velocity_m_s, lo, hi);
    *area_m2 = a < lo ? lo : (a > hi ? hi : a);
    return CU_OK;
}

void cu_vent_policy_release(cu_vent_policy *p)
{
    if (p && p->release && p->ctx)
        p->release(p->ctx);
    if (p) {
        p->ctx = NULL;
        p->release = NULL;
        p->area_for = NULL;
    }
}

void cu_case_free(cu_case *cs)
{
    if (!cs)
        return;
    cu_vent_policy_release(&cs->vents);
    free(cs->std);
    cs->std = NULL;
    free(cs->uncert);
    cs->uncert = NULL;
}

/* Text that may be cut at the buffer's end (descriptions, provenance of overrides). */
static void set_text(char *buf, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void set_text(char *buf, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, size, fmt, ap);
    va_end(ap);
}

/* "<directory>-<stem>" (cases/sp16/certify.yaml -> sp16-certify): every bundled case is a
 * certify.yaml, and out/<id> must not be shared by two of them. */
static void file_stem(const char *path, char *out, size_t size)
{
    const char *b = strrchr(path, '/');
    const char *base = b ? b + 1 : path;
    size_t n = strlen(base);
    const char *dot = strrchr(base, '.');
    if (dot && dot != base)
        n = (size_t)(dot - base);
    if (!n) {
        snprintf(out, size, "case");
        return;
    }
    const char *d = b, *dir = NULL;
    size_t nd = 0;
    if (b && b > path) {
        dir = b;
        while (dir > path && dir[-1] != '/')
            dir--;
        nd = (size_t)(d - dir);
        if ((nd == 1 && dir[0] == '.') || (nd == 2 && dir[0] == '.' && dir[1] == '.'))
            nd = 0;
    }
    if (nd)
        snprintf(out, size, "%.*s-%.*s", (int)nd, dir, (int)n, base);
    else
        snprintf(out, size, "%.*s", (int)n, base);
}


/* ---- vents ------------------------------------------------------------------------------ */

static cu_status load_vents(const cu_ynode *node, const cu_case_hooks *hooks, cu_case *cs, cu_error *err)
{
    static const char *const keys[] = {"area", "opening", "table", NULL};
    const cu_cushion *c = &cs->cushion;
    double lo = c->vent_area_min_m2, hi = c->vent_area_max_m2;
    cu_vent_policy *p = &cs->vents;
    memset(p, 0, sizeof *p);
    TRY(cu_ynode_expect(node, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(node, keys, err));
    int which = -1;
    TRY(cu_ymap_one_of(node, keys, CU_REQUIRED, &which, err));
    cu_ynode v = cu_ymap_find(node, keys[which]);
    if (which == 0) {
        if (cu_ynode_kind(&v) == CU_YSCALAR && cu_units_is_plain_number(cu_ynode_text(&v)))
            return cu_ynode_error(&v, err, "expected an area written with its unit (e.g. '%s m^2'), got '%s'",
                                  cu_ynode_text(&v), cu_ynode_text(&v));
        double a;
        TRY(cu_ynode_quantity(&v, CU_DIM_AREA, CU_NONNEG, &a, err));
        if (a < lo || a > hi)
            return cu_ynode_error(&v, err,
                                  "expected a vent area within the cushion's range vents.area = [%.6g, %.6g] m^2, "
                                  "got '%s'",
                                  lo, hi, cu_ynode_text(&v));
        p->kind = CU_VENTS_AREA;
        p->area_m2 = a;
        snprintf(p->description, sizeof p->description, "passive: fixed vent area %.6g m^2", a);
    } else if (which == 1) {
        double f;
        TRY(cu_ynode_number(&v, CU_UNIT_INTERVAL, &f, err));
        p->kind = CU_VENTS_OPENING;
        p->opening = f;
        p->area_m2 = f >= 1.0 ? hi : lo + f * (hi - lo);
        snprintf(p->description, sizeof p->description, "passive: vent opening %.6g %% (area %.6g m^2)", 100.0 * f,
                 p->area_m2);
    } else {
        char rel[CU_PATH_MAX];
        TRY(cu_ynode_string(&v, rel, sizeof rel, err));
        if (!rel[0])
            return cu_ynode_error(&v, err, "expected a settings table file name, got an empty text");
        p->kind = CU_VENTS_TABLE;
        if (cu_yaml_resolve_path(cs->path, rel, p->path, sizeof p->path))
            return cu_ynode_error(&v, err, "the table file path is too long");
        set_text(p->description, sizeof p->description, "adaptive: settings table %s", rel);
        if (!hooks || !hooks->vent_table)
            return cu_ynode_error(&v, err,
                                  "adaptive vent tables are not available in this build (no settings-table reader "
                                  "is linked to certify); use {area: ...} or {opening: ...}");
        TRY(hooks->vent_table(p->path, &v, &cs->cushion, &cs->ambient, p, err));
        if (!p->area_for)
            return cu_ynode_error(&v, err, "the settings table reader gave no vent policy");
    }
    return CU_OK;
}

/* ---- restrict --------------------------------------------------------------------------- */

static cu_status name_list(const cu_ynode *list, const char *what, const char *names, size_t stride, int n,
                           unsigned char *use, cu_error *err)
{
    TRY(cu_ynode_expect(list, CU_YSEQUENCE, err));
    if (cu_yseq_size(list) == 0)
        return cu_ynode_error(list, err, "expected at least one %s name, got an empty list", what);
    unsigned char sel[CU_STD_MAX_LOADS] = {0};
    for (size_t i = 0; i < cu_yseq_size(list); i++) {
        cu_ynode it = cu_yseq_item(list, i);
        char nm[CU_STD_ID];
        TRY(cu_ynode_string(&it, nm, sizeof nm, err));
        int found = -1;
        for (int k = 0; k < n; k++)
            if (!strcmp(names + (size_t)k * stride, nm))
                found = k;
        if (found < 0) {
            char allowed[400] = "";
            for (int k = 0; k < n; k++) {
                if (k)
                    strncat(allowed, ", ", sizeof allowed - strlen(allowed) - 1);
                strncat(allowed, names + (size_t)k * stride, sizeof allowed - strlen(allowed) - 1);
            }
            return cu_ynode_error(&it, err, "expected a %s of the standard's matrix (%s), got '%s'", what, allowed, nm);
        }
        sel[found] = 1;
    }
    for (int k = 0; k < n; k++)
        use[k] = use[k] && sel[k];
    return CU_OK;
}

static cu_status load_restrict(const cu_ynode *node, cu_case *cs, cu_error *err)
{
    static const char *const keys[] = {"masses", "loads", "positions", "impactors", NULL};
    const cu_standard *s = cs->std;
    for (int i = 0; i < s->n_loads; i++)
        cs->use_load[i] = 1;
    for (int i = 0; i < s->n_positions; i++)
        cs->use_position[i] = 1;
    for (int i = 0; i < s->n_impactors; i++)
        cs->use_impactor[i] = 1;
    if (!cu_ynode_present(node))
        return CU_OK;
    TRY(cu_ynode_expect(node, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(node, keys, err));
    cs->restricted = 1;
    cu_ynode ms = cu_ymap_find(node, "masses");
    if (cu_ynode_present(&ms)) {
        TRY(cu_ynode_expect(&ms, CU_YSEQUENCE, err));
        if (cu_yseq_size(&ms) == 0)
            return cu_ynode_error(&ms, err, "expected at least one mass, got an empty list");
        unsigned char sel[CU_STD_MAX_LOADS] = {0};
        for (size_t i = 0; i < cu_yseq_size(&ms); i++) {
            cu_ynode it = cu_yseq_item(&ms, i);
            double m;
            TRY(cu_ynode_quantity(&it, CU_DIM_MASS, CU_POSITIVE, &m, err));
            int any = 0;
            for (int k = 0; k < s->n_loads; k++)
                if (fabs(s->loads[k].mass.value - m) <= 1e-9 * m) {
                    sel[k] = 1;
                    any = 1;
                }
            if (!any)
                return cu_ynode_error(&it, err, "expected a mass of the standard's matrix, got '%s'", cu_ynode_text(&it));
        }
        for (int k = 0; k < s->n_loads; k++)
            cs->use_load[k] = cs->use_load[k] && sel[k];
    }
    cu_ynode ln = cu_ymap_find(node, "loads"), pn = cu_ymap_find(node, "positions"), in = cu_ymap_find(node, "impactors");
    if (cu_ynode_present(&ln))
        TRY(name_list(&ln, "load", s->loads[0].name, sizeof s->loads[0], s->n_loads, cs->use_load, err));
    if (cu_ynode_present(&pn))
        TRY(name_list(&pn, "position", s->positions[0].name, sizeof s->positions[0], s->n_positions, cs->use_position,
                      err));
    if (cu_ynode_present(&in))
        TRY(name_list(&in, "impactor", s->impactors[0].name, sizeof s->impactors[0], s->n_impactors, cs->use_impactor,
                      err));
    int nl = 0, np = 0, ni = 0;
    for (int i = 0; i < s->n_loads; i++)
        nl += cs->use_load[i];
    for (int i = 0; i < s->n_positions; i++)
        np += cs->use_position[i];
    for (int i = 0; i < s->n_impactors; i++)
        ni += cs->use_impactor[i];
    if (nl * np * ni == 0)
        return cu_ynode_error(node, err, "empty matrix: the restriction leaves no scene (%d loads, %d positions, %d "
                                         "impactors)",
                              nl, np, ni);
    return CU_OK;
}

/* ---- overrides -------------------------------------------------------------------------- */

static cu_status override_value(const cu_ynode *map, const char *key, cu_dim dim, cu_yrange range, double *out,
                                cu_error *err)
{
    cu_ynode v = cu_ymap_find(map, key);
    if (!cu_dim_equal(dim, CU_DIM_NONE) && cu_ynode_kind(&v) == CU_YSCALAR && cu_units_is_plain_number(cu_ynode_text(&v))) {
        char want[96];
        cu_dim_describe(dim, want, sizeof want);
        return cu_ynode_error(&v, err, "expected %s written with its unit, got '%s' without a unit", want,
                              cu_ynode_text(&v));
    }
    return cu_ynode_quantity(&v, dim, range, out, err);
}

static void override_prov(cu_provenance *p, const cu_case *cs, const cu_ynode *at, const char *reason)
{
    set_text(p->source, sizeof p->source, "override in %s: %s", cs->path, reason);
    p->status = CU_PROV_ASSUMED;
    p->line = at->line;
    p->column = at->column;
}

static cu_status load_override(const cu_ynode *o, cu_case *cs, cu_error *err)
{
    static const char *const limit_keys[] = {"limit", "value", "deciding", "reason", NULL};
    static const char *const decl_keys[] = {"limit", "min", "max", "reason", NULL};
    static const cu_dim decl_dims[] = {CU_DIM_MASS, CU_DIM_LENGTH, CU_DIM_LENGTH, CU_DIM_AREA, CU_DIM_LENGTH};
    cu_standard *s = cs->std;
    TRY(cu_ynode_expect(o, CU_YMAPPING, err));
    if (cs->n_overrides >= CU_CASE_MAX_OVERRIDES)
        return cu_ynode_error(o, err, "expected at most %d overrides", CU_CASE_MAX_OVERRIDES);
    cu_case_override *ov = &cs->overrides[cs->n_overrides];
    memset(ov, 0, sizeof *ov);
    ov->line = o->line;
    ov->column = o->column;
    TRY(cu_ymap_string(o, "limit", CU_REQUIRED, ov->target, sizeof ov->target, err));
    cu_ynode tn = cu_ymap_find(o, "limit");
    for (int i = 0; i < cs->n_overrides; i++)
        if (!strcmp(cs->overrides[i].target, ov->target))
            return cu_ynode_error(&tn, err, "expected each limit to be overridden once, got '%s' again", ov->target);
    int li = cu_standard_find_limit(s, ov->target), di = -1;
    for (int i = 0; i < s->n_declared; i++)
        if (!strcmp(s->declared[i].id, ov->target))
            di = i;
    if (li < 0 && di < 0) {
        char list[600] = "";
        for (int i = 0; i < s->n_limits; i++) {
            if (i)
                strncat(list, ", ", sizeof list - strlen(list) - 1);
            strncat(list, s->limits[i].id, sizeof list - strlen(list) - 1);
        }
        for (int i = 0; i < s->n_declared; i++) {
            strncat(list, ", ", sizeof list - strlen(list) - 1);
            strncat(list, s->declared[i].id, sizeof list - strlen(list) - 1);
        }
        return cu_ynode_error(&tn, err, "expected a limit of the standard (%s), got '%s'", list, ov->target);
    }
    TRY(cu_ymap_check_keys(o, li >= 0 ? limit_keys : decl_keys, err));
    TRY(cu_ymap_string(o, "reason", CU_REQUIRED, ov->reason, sizeof ov->reason, err));
    if (!ov->reason[0]) {
        cu_ynode rn = cu_ymap_find(o, "reason");
        return cu_ynode_error(&rn, err, "expected a non-empty reason: an override must say why");
    }
    if (li >= 0) {
        cu_std_limit *l = &s->limits[li];
        cu_ynode vn = cu_ymap_find(o, "value"), dn = cu_ymap_find(o, "deciding");
        if (!cu_ynode_present(&vn) && !cu_ynode_present(&dn))
            return cu_ynode_error(o, err, "expected 'value' or 'deciding' (or both) to override");
        if (cu_ynode_present(&vn)) {
            if (l->kind == CU_LIM_ENVELOPE)
                return cu_ynode_error(&vn, err, "a limit curve has no single value to override (only 'deciding')");
            cu_dim dim = l->kind == CU_LIM_CLIP ? CU_DIM_ACCEL_G
                         : l->kind == CU_LIM_CLEARANCE ? CU_DIM_LENGTH
                                                       : CU_DIM_NONE;
            cu_yrange range = l->kind == CU_LIM_STABILITY ? CU_RANGE(0.0, 1.0, CU_MAX_EXCL)
                              : l->kind == CU_LIM_CLEARANCE ? CU_NONNEG
                                                            : CU_POSITIVE;
            double v;
            TRY(override_value(o, "value", dim, range, &v, err));
            ov->has_value = 1;
            snprintf(ov->field, sizeof ov->field, "value");
            ov->old_value = l->value;
            ov->new_value = v;
            l->value = v;
            override_prov(&l->prov, cs, &vn, ov->reason);
        }
        if (cu_ynode_present(&dn)) {
            int d;
            TRY(cu_ynode_bool(&dn, &d, err));
            ov->has_deciding = 1;
            ov->old_deciding = l->deciding;
            ov->new_deciding = d;
            l->deciding = d;
            if (!ov->has_value)
                override_prov(&l->prov, cs, &dn, ov->reason);
        }
        l->overridden = 1;
        snprintf(l->override_reason, sizeof l->override_reason, "%s", ov->reason);
    } else {
        cu_std_declared *d = &s->declared[di];
        cu_ynode mn = cu_ymap_find(o, "min"), xn = cu_ymap_find(o, "max");
        int hmin = cu_ynode_present(&mn), hmax = cu_ynode_present(&xn);
        if (hmin == hmax)
            return cu_ynode_error(o, err, "expected one of 'min' or 'max' to override a declared-data check");
        const char *key = hmin ? "min" : "max";
        int has = hmin ? d->has_min : d->has_max;
        if (!has)
            return cu_ynode_error(hmin ? &mn : &xn, err, "the standard's %s has no '%s' to override", d->id, key);
        double v;
        TRY(override_value(o, key, decl_dims[d->quantity], CU_NONNEG, &v, err));
        cu_std_value *sv = hmin ? &d->min : &d->max;
        ov->has_value = 1;
        snprintf(ov->field, sizeof ov->field, "%s", key);
        ov->old_value = sv->value;
        ov->new_value = v;
        sv->value = v;
        override_prov(&sv->prov, cs, hmin ? &mn : &xn, ov->reason);
    }
    cs->n_overrides++;
    return CU_OK;
}

/* ---- the matrix against this cushion ---------------------------------------------------- */

static cu_status check_matrix(const cu_case *cs, cu_error *err)
{
    const cu_standard *s = cs->std;
    const cu_cushion *c = &cs->cushion;
    for (int i = 0; i < s->n_positions; i++) {
        double x, y;
        if (cs->use_position[i] && cu_position_resolve(&s->positions[i].pos, c, &x, &y)) {
            char d[128];
            cu_position_describe(&s->positions[i].pos, d, sizeof d);
            return cu_error_set(err, CU_EINPUT, s->path, s->positions[i].prov.line, s->positions[i].prov.column,
                                "standard.matrix.positions",
                                "position '%s' (%s: x = %.6g m, y = %.6g m) is not on the landing area of the "
                                "cushion '%s' (%.6g m x %.6g m)",
                                s->positions[i].name, d, x, y, c->name, c->width_m, c->length_m);
        }
    }
    for (int i = 0; i < s->n_loads; i++) {
        const cu_std_load *L = &s->loads[i];
        if (cs->use_load[i] && L->drop_kind == CU_DROP_HEIGHT && !(L->drop.value > c->height_m))
            return cu_error_set(err, CU_EINPUT, s->path, L->drop.prov.line, L->drop.prov.column, "standard.matrix",
                                "load '%s': drop height %.6g m is not above the cushion's height %.6g m", L->name,
                                L->drop.value, c->height_m);
    }
    return CU_OK;
}

/* ---- uncertainty ------------------------------------------------------------------------- */

/* The keys of uncert.c that the parameters of a calibration (calibrate.h) are. */
static const char *cal_key(cu_cal_param p)
{
    switch (p) {
    case CU_CAL_EXHAUST: return "cushion.exhaust_scale";
    case CU_CAL_VENT_CD: return "cushion.vents.discharge_coefficient";
    case CU_CAL_LEAKAGE: return "cushion.leakage.effective_area";
    case CU_CAL_BULKHEAD_CD: return "cushion.bulkhead.discharge_coefficient";
    case CU_CAL_FUNNEL: return "cushion.top_sheet.funnel_slope";
    default: return NULL;
    }
}

/* `model: FILE`: the case's cushion takes the calibrated values, and the calibration's estimation
 * error (normal, with its covariance) becomes part of the uncertainty.  The calibration must be of
 * this very cushion file: its parameters say nothing about another design. */
static cu_status load_model(const cu_ynode *mn, cu_case *cs, cu_calibrated *cal, cu_error *err)
{
    char rel[CU_PATH_MAX];
    TRY(cu_ynode_string(mn, rel, sizeof rel, err));
    if (!rel[0])
        return cu_ynode_error(mn, err, "expected a calibrated model file (cushion calibrate's <stem>-calibrated.yaml)");
    if (cu_yaml_resolve_path(cs->path, rel, cs->model_path, sizeof cs->model_path))
        return cu_ynode_error(mn, err, "the model file path is too long");
    {
        cu_ydoc *d; /* a missing file is reported at the `model:` key */
        TRY(cu_yaml_load(cs->model_path, mn, &d, err));
        cu_yaml_free(d);
    }
    TRY(cu_calibrated_load(cs->model_path, cal, err));
    char sha[65] = "";
    if (!cs->cushion_path[0])
        return cu_ynode_error(mn, err, "a calibrated model applies to the cushion file it was calibrated for (%s); "
                              "this case's cushion is inline: name that file",
                              cal->nominal_cushion_file[0] ? cal->nominal_cushion_file : "named in the model file");
    TRY(cu_sha256_file(cs->cushion_path, sha, err));
    if (cal->nominal_cushion_sha256[0] && strcmp(sha, cal->nominal_cushion_sha256) != 0)
        return cu_ynode_error(mn, err,
                              "the calibrated model applies to the cushion file %s (SHA-256 %.16s...); this case "
                              "certifies %s (SHA-256 %.16s...): a calibration says nothing about another cushion",
                              cal->nominal_cushion_file, cal->nominal_cushion_sha256, cs->cushion_path, sha);
    if (!cal->identifiable)
        return cu_ynode_error(mn, err, "the calibration in %s does not identify its parameters (see its warnings): "
                              "it gives no distribution to certify with", cs->model_path);
    cu_cushion fitted;
    cu_cal_apply(&cs->cushion, cal->param, cal->value, cal->n, &fitted);
    cs->cushion = fitted;
    return CU_OK;
}

/* The calibration's estimation error (normal, with its correlations) joins the uncertainty. */
static cu_status add_model_params(const cu_ynode *mn, cu_case *cs, const cu_calibrated *cal, cu_error *err)
{
    if (!cs->uncert) {
        cs->uncert = calloc(1, sizeof *cs->uncert);
        if (!cs->uncert)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (uncertainty)");
        cu_uncert_defaults(cs->uncert);
        snprintf(cs->uncert->path, sizeof cs->uncert->path, "%s", cs->path);
        cs->uncert->line = mn->line;
        cs->uncert->column = mn->column;
    }
    int first = cs->uncert->n;
    for (int j = 0; j < cal->n; j++) {
        const char *key = cal_key(cal->param[j]);
        if (!key)
            return cu_ynode_error(mn, err, "the model file has a parameter this program cannot certify with");
        double v = cal->value[j], se = cal->std_error[j], lo = cal->lower[j], hi = cal->upper[j];
        if (cal->param[j] == CU_CAL_EXHAUST) /* a factor on the fitted cushion, which has v in it already */
            se /= v, lo /= v, hi /= v, v = 1.0;
        char why[320];
        if (cal->tests_disagree[j]) {
            /* model-form error: the tests want different values; the hull of their intervals is
             * what is known, uniformly (no distribution inside it is known) */
            double hl = cal->hull_low[j], hh = cal->hull_high[j];
            if (cal->param[j] == CU_CAL_EXHAUST)
                hl /= cal->value[j], hh /= cal->value[j];
            snprintf(why, sizeof why,
                     "fitted by cushion calibrate to %zu drop tests (%s), which disagree beyond their noise: %s "
                     "uniform on the hull %.6g .. %.6g of their intervals",
                     cal->n_data, cal->case_name, cu_cal_param_name(cal->param[j]), cal->hull_low[j],
                     cal->hull_high[j]);
            TRY(cu_uncert_add_uniform(cs->uncert, key, hl, hh, v, CU_UPROV_CALIBRATED, why, err));
            continue;
        }
        snprintf(why, sizeof why, "fitted by cushion calibrate to %zu drop tests (%s): %s = %.6g +- %.2g (1 sd)",
                 cal->n_data, cal->case_name, cu_cal_param_name(cal->param[j]), cal->value[j], cal->std_error[j]);
        TRY(cu_uncert_add_normal(cs->uncert, key, v, se, lo, hi, CU_UPROV_CALIBRATED, why, err));
    }
    for (int j = 0; j < cal->n; j++)
        for (int k = 0; k < j; k++)
            if (cal->corr[j][k] != 0.0 && isfinite(cal->corr[j][k]) && !cal->tests_disagree[j] &&
                !cal->tests_disagree[k]) /* an estimate's correlation says nothing about a hull */
                TRY(cu_uncert_set_correlation(cs->uncert, first + j, first + k, cal->corr[j][k], err));
    return cu_uncert_finish(cs->uncert, err);
}

/* The nominal values of the uncertain keys are those every scene of the matrix shares: the
 * cushion, the ambient and the standard's ground friction (keys that differ from scene to scene
 * are relative factors, uncert.c). */
static cu_status load_uncertainty(const cu_ynode *cn, cu_case *cs, cu_error *err)
{
    cu_ynode un, mn;
    TRY(cu_ymap_get(cn, "uncertainty", CU_OPTIONAL, &un, err));
    TRY(cu_ymap_get(cn, "model", CU_OPTIONAL, &mn, err));
    cu_calibrated *cal = NULL;
    cu_status st = CU_OK;
    if (cu_ynode_present(&mn)) {
        /* first the fitted values: the block's nominal values are those of the calibrated cushion */
        cal = calloc(1, sizeof *cal);
        if (!cal)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (model)");
        st = load_model(&mn, cs, cal, err);
    }
    if (!st && cu_ynode_present(&un)) {
        cu_scene *base = calloc(1, sizeof *base);
        cs->uncert = calloc(1, sizeof *cs->uncert);
        if (!base || !cs->uncert)
            st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (uncertainty)");
        else {
            base->cushion = cs->cushion;
            base->ambient = cs->ambient;
            base->ground_friction = cs->std->ground_friction.value;
            st = cu_uncert_load(&un, base, cs->uncert, err);
            if (!st)
                snprintf(cs->uncert->path, sizeof cs->uncert->path, "%s", cs->path);
        }
        free(base);
    }
    if (!st && cal)
        st = add_model_params(&mn, cs, cal, err);
    if (cal) {
        cu_calibrated_free(cal);
        free(cal);
    }
    return st;
}

/* ---- the file --------------------------------------------------------------------------- */

static cu_status load_case(cu_ydoc *doc, const cu_case_hooks *hooks, cu_case *cs, cu_error *err)
{
    static const char *const top_keys[] = {"certify", NULL};
    static const char *const keys[] = {"name", "date", "cushion", "standard", "vents", "ambient", "solver",
                                       "restrict", "overrides", "model", "uncertainty", NULL};
    cu_ynode root = cu_yaml_root(doc), cn;
    TRY(cu_ynode_expect(&root, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(&root, top_keys, err));
    TRY(cu_ymap_get(&root, "certify", CU_REQUIRED, &cn, err));
    TRY(cu_ynode_expect(&cn, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(&cn, keys, err));
    snprintf(cs->name, sizeof cs->name, "%s", cs->id);
    TRY(cu_ymap_string(&cn, "name", CU_OPTIONAL, cs->name, sizeof cs->name, err));
    if (!cs->name[0]) {
        cu_ynode n = cu_ymap_find(&cn, "name");
        return cu_ynode_error(&n, err, "expected a non-empty name");
    }

    /* the date the dossier carries: from the input, never the clock, so runs are reproducible */
    cs->date[0] = '\0';
    TRY(cu_ymap_string(&cn, "date", CU_OPTIONAL, cs->date, sizeof cs->date, err));
    if (cs->date[0]) {
        int y, mo, d;
        char tail;
        if (sscanf(cs->date, "%4d-%2d-%2d%c", &y, &mo, &d, &tail) != 3 || mo < 1 || mo > 12 || d < 1 || d > 31) {
            cu_ynode n = cu_ymap_find(&cn, "date");
            return cu_ynode_error(&n, err, "expected a date YYYY-MM-DD, got '%s'", cs->date);
        }
    }

    /* the cushion and its ambient; the case may change pressure and temperature */
    cu_ynode cushion;
    cu_ambient_default(&cs->ambient);
    TRY(cu_ymap_get(&cn, "cushion", CU_REQUIRED, &cushion, err));
    TRY(cu_cushion_ref_from_node(&cushion, NULL, &cs->cushion, &cs->ambient, cs->cushion_path, sizeof cs->cushion_path,
                                 err));
    cu_ynode amb;
    TRY(cu_ymap_get(&cn, "ambient", CU_OPTIONAL, &amb, err));
    cu_ynode gk = cu_ymap_find(&amb, "gravity");
    if (cu_ynode_present(&gk))
        return cu_ynode_error(&gk, err, "the gravity of a certification is the standard's (its 'gravity' key); "
                                        "leave it out here");
    TRY(cu_ambient_from_node(&amb, &cs->ambient, err));
    cs->cushion_gravity_m_s2 = cs->ambient.gravity_m_s2;

    /* the standard */
    cu_ynode sn;
    TRY(cu_ymap_get(&cn, "standard", CU_REQUIRED, &sn, err));
    char rel[CU_PATH_MAX];
    TRY(cu_ynode_string(&sn, rel, sizeof rel, err));
    if (!rel[0])
        return cu_ynode_error(&sn, err, "expected a standard file name, got an empty text");
    if (cu_datapath_resolve(cs->path, rel, "standards", cs->standard_path, sizeof cs->standard_path) < 0)
        return cu_ynode_error(&sn, err, "the standard file path is too long");
    cs->std = calloc(1, sizeof *cs->std);
    if (!cs->std)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (standard)");
    {
        /* a missing standard file is reported at the `standard:` key */
        cu_ydoc *sd;
        TRY(cu_yaml_load(cs->standard_path, &sn, &sd, err));
        cu_yaml_free(sd);
    }
    TRY(cu_standard_load(cs->standard_path, cs->std, err));
    cs->ambient.gravity_m_s2 = cs->std->gravity.value;

    cu_ynode vn;
    TRY(cu_ymap_get(&cn, "vents", CU_REQUIRED, &vn, err));
    TRY(load_vents(&vn, hooks, cs, err));

    cu_solver_default(&cs->solver);
    cu_ynode so;
    TRY(cu_ymap_get(&cn, "solver", CU_OPTIONAL, &so, err));
    TRY(cu_solver_from_node(&so, &cs->solver, err));

    cu_ynode rn;
    TRY(cu_ymap_get(&cn, "restrict", CU_OPTIONAL, &rn, err));
    TRY(load_restrict(&rn, cs, err));

    cu_ynode on;
    TRY(cu_ymap_get(&cn, "overrides", CU_OPTIONAL, &on, err));
    if (cu_ynode_present(&on)) {
        TRY(cu_ynode_expect(&on, CU_YSEQUENCE, err));
        for (size_t i = 0; i < cu_yseq_size(&on); i++) {
            cu_ynode o = cu_yseq_item(&on, i);
            TRY(load_override(&o, cs, err));
        }
    }
    TRY(check_matrix(cs, err));
    return load_uncertainty(&cn, cs, err);
}

cu_status cu_case_load(const char *path, const cu_case_hooks *hooks, cu_case *cs, cu_error *err)
{
    cu_error_clear(err);
    memset(cs, 0, sizeof *cs);
    snprintf(cs->path, sizeof cs->path, "%s", path);
    file_stem(path, cs->id, sizeof cs->id);
    cu_ydoc *doc;
    TRY(cu_yaml_load(path, NULL, &doc, err));
    cu_status st = load_case(doc, hooks, cs, err);
    cu_yaml_free(doc);
    return st;
}
