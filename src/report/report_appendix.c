/* report_appendix.c -- the appendix: the input files with their checksums, the standard's values
 * with their provenance, and the cushion, model and solver settings as the results record them. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_int.h"

static const char *const PARTS[] = {"inputs", "standard", "cushion", "settings", "scenes", NULL};

/* The standard's values with provenance: an array of {id|name, value, unit, source, status}. */
static const cu_jval *standard_values(const cu_rp *r)
{
    static const char *const where[] = {"standard.limits", "standard.values", "limits", NULL};
    for (const char *const *w = where; *w; w++) {
        const cu_jval *v = cu_jv_path(r->R, *w);
        if (cu_jv_is(v, CU_JARRAY) && cu_jv_size(v) > 0)
            return v;
    }
    return NULL;
}

static void scalar_text(const cu_jval *v, char *buf, size_t size)
{
    switch (cu_jv_type(v)) {
    case CU_JSTRING:
        snprintf(buf, size, "%s", cu_jv_string(v));
        break;
    case CU_JNUMBER:
        snprintf(buf, size, "%.6g", cu_jv_number(v));
        break;
    case CU_JBOOL:
        snprintf(buf, size, "%s", cu_jv_bool(v, 0) ? "yes" : "no");
        break;
    default:
        snprintf(buf, size, "\xe2\x80\x94");
        break;
    }
}

/* "vents.area_max_m2" -> "vents . area max / m²": the key as written, with the unit suffix
 * turned into a unit. */
static void readable_key(const char *key, char *buf, size_t size)
{
    static const struct {
        const char *suffix, *unit;
    } U[] = {{"_m2", "m\xc2\xb2"}, {"_m3", "m\xc2\xb3"}, {"_m_s2", "m/s\xc2\xb2"}, {"_m_s", "m/s"},
             {"_kg", "kg"},        {"_Pa", "Pa"},        {"_K", "K"},              {"_s", "s"},
             {"_m", "m"},          {"_N", "N"},          {"_J_kgK", "J/(kg K)"},   {"_g", "g"}};
    size_t n = strlen(key);
    for (size_t i = 0; i < sizeof U / sizeof U[0]; i++) {
        size_t k = strlen(U[i].suffix);
        if (n > k && !strcmp(key + n - k, U[i].suffix)) {
            snprintf(buf, size, "%.*s / %s", (int)(n - k), key, U[i].unit);
            return;
        }
    }
    snprintf(buf, size, "%s", key);
}

/* Every scalar member of obj (nested objects flattened to dotted keys), as rows. */
static cu_status flatten(cu_table *t, const cu_jval *obj, const char *prefix, int depth, cu_error *err)
{
    for (size_t i = 0; i < cu_jv_size(obj); i++) {
        const char *k = cu_jv_key(obj, i);
        const cu_jval *v = cu_jv_value(obj, i);
        char key[512], shown[600], val[512];
        /* timings are not settings, and would make the document depend on the machine */
        size_t kl = strlen(k);
        if ((kl >= 5 && !strcmp(k + kl - 5, "cpu_s")) || (kl >= 6 && !strcmp(k + kl - 6, "wall_s")))
            continue;
        snprintf(key, sizeof key, "%s%s%s", prefix, *prefix ? "." : "", k);
        if (cu_jv_is(v, CU_JOBJECT)) {
            if (depth < 4) {
                cu_status st = flatten(t, v, key, depth + 1, err);
                if (st)
                    return st;
            }
            continue;
        }
        if (cu_jv_is(v, CU_JARRAY)) {
            /* short lists of scalars inline; long ones (series) are not settings */
            size_t n = cu_jv_size(v);
            if (n == 0 || n > 8 || cu_jv_is(cu_jv_item(v, 0), CU_JOBJECT) || cu_jv_is(cu_jv_item(v, 0), CU_JARRAY))
                continue;
            size_t p = 0;
            val[0] = '\0';
            for (size_t j = 0; j < n && p < sizeof val - 64; j++) {
                char one[96];
                scalar_text(cu_jv_item(v, j), one, sizeof one);
                p += (size_t)snprintf(val + p, sizeof val - p, "%s%s", j ? ", " : "", one);
            }
        } else {
            scalar_text(v, val, sizeof val);
        }
        readable_key(key, shown, sizeof shown);
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        cu_status st = cu_table_set(t, row, 0, shown, err);
        if (!st)
            st = cu_table_set(t, row, 1, val, err);
        if (st)
            return st;
    }
    return CU_OK;
}

static cu_table *kv_table(cu_rp *r, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 2, err);
    if (!t || cu_table_column(t, 0, "Setting", 1.6, CU_ALIGN_LEFT, 1, err) ||
        cu_table_column(t, 1, "Value", 2.4, CU_ALIGN_LEFT, 0, err))
        return NULL;
    cu_table_font_size(t, 7.6);
    return t;
}

/* The status cell: verified / secondary as they are; an assumption names who made it, so an
 * inspector sees at a glance which numbers are the standard's and which are someone's choice. */
static cu_status status_cell(cu_table *t, int row, const char *status, const char *by, cu_error *err)
{
    if (!status)
        return cu_table_set(t, row, 2, "not stated", err);
    if (strcmp(status, "assumed") != 0)
        return cu_table_set(t, row, 2, status, err);
    cu_status st = cu_table_setf(t, row, 2, err, "assumed by %s", by && *by ? by : "(not stated)");
    return st ? st : cu_table_bold(t, row, 2, 1, err);
}

static cu_status prov_row(cu_table *t, const char *name, const cu_jval *v, const char *unit, cu_error *err)
{
    const char *src = cu_jv_get_string(v, "source"), *status = cu_jv_get_string(v, "status");
    const char *by = cu_jv_get_string(v, "by");
    const cu_jval *val = cu_jv_get(v, "value");
    char num[128];
    if (cu_jv_is_number(val))
        cu_rp_num(num, sizeof num, cu_jv_number(val), 4);
    else if (cu_jv_string(val))
        snprintf(num, sizeof num, "%s", cu_jv_string(val));
    else
        snprintf(num, sizeof num, "\xe2\x80\x94");
    int row = cu_table_add_row(t);
    if (row < 0)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    cu_status st;
    if ((st = cu_table_set(t, row, 0, name, err)) ||
        (st = cu_table_setf(t, row, 1, err, "%s%s%s", num, unit && *unit ? " " : "", unit ? unit : "")) ||
        (st = status_cell(t, row, status, by, err)) ||
        (st = cu_table_set(t, row, 3, src ? src : "not stated", err)))
        return st;
    return CU_OK;
}

/* The unit a key name carries ("duration_s" -> "s"), for values written {value, source, status}. */
static const char *key_unit(const char *key)
{
    static const struct {
        const char *suffix, *unit;
    } U[] = {{"_m_s2", "m/s\xc2\xb2"}, {"_m_s", "m/s"}, {"_kg", "kg"}, {"_rad", "rad"}, {"_s", "s"}, {"_m", "m"}};
    size_t n = strlen(key);
    for (size_t i = 0; i < sizeof U / sizeof U[0]; i++) {
        size_t k = strlen(U[i].suffix);
        if (n > k && !strcmp(key + n - k, U[i].suffix))
            return U[i].unit;
    }
    return "";
}

/* Every {value, source, status} inside the standard's object, named by its path (list items by
 * their name). */
static cu_status walk_provenance(cu_table *t, const cu_jval *v, const char *path, const char *unit, int depth,
                                 cu_error *err)
{
    if (depth > 6)
        return CU_OK;
    if (cu_jv_is(v, CU_JOBJECT) && cu_jv_get(v, "source") && cu_jv_get(v, "status") && cu_jv_get(v, "value"))
        return prov_row(t, path, v, unit, err);
    cu_status st;
    if (cu_jv_is(v, CU_JOBJECT)) {
        for (size_t i = 0; i < cu_jv_size(v); i++) {
            char p[256];
            snprintf(p, sizeof p, "%s%s%s", path, *path ? "." : "", cu_jv_key(v, i));
            if ((st = walk_provenance(t, cu_jv_value(v, i), p, key_unit(cu_jv_key(v, i)), depth + 1, err)))
                return st;
        }
    } else if (cu_jv_is(v, CU_JARRAY)) {
        for (size_t i = 0; i < cu_jv_size(v); i++) {
            const cu_jval *it = cu_jv_item(v, i);
            const char *name = cu_jv_get_string(it, "name");
            char p[256];
            if (name)
                snprintf(p, sizeof p, "%s[%s]", path, name);
            else
                snprintf(p, sizeof p, "%s[%zu]", path, i);
            if ((st = walk_provenance(t, it, p, unit, depth + 1, err)))
                return st;
        }
    }
    return CU_OK;
}

static cu_status standard_table(cu_rp *r, const cu_jval *vals, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 4, err);
    if (!t)
        return err->status;
    cu_status st;
    if ((st = cu_table_column(t, 0, "Value of the standard", 1.7, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Value", 0.9, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 2, "Status", 0.8, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 3, "Source", 3.2, CU_ALIGN_LEFT, 0, err)))
        return st;
    cu_table_font_size(t, 7.4);
    for (size_t i = 0; i < cu_jv_size(vals); i++) {
        const cu_jval *v = cu_jv_item(vals, i);
        const char *name = cu_jv_get_string(v, "name");
        if (!name)
            name = cu_jv_get_string(v, "id");
        const cu_jval *prov = cu_jv_get(v, "provenance");
        const char *src = cu_jv_get_string(v, "source"), *status = cu_jv_get_string(v, "status");
        const char *by = cu_jv_get_string(v, "by");
        if (!src)
            src = cu_jv_get_string(prov, "source");
        if (!status) {
            status = cu_jv_get_string(prov, "status");
            by = cu_jv_get_string(prov, "by");
        }
        const char *unit = cu_jv_get_string(v, "unit");
        char num[64];
        double x = cu_jv_get_number(v, "value");
        if (isnan(x))
            x = cu_jv_get_number(v, "limit");
        cu_rp_num(num, sizeof num, x, 4);
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        if ((st = cu_table_set(t, row, 0, name ? name : "?", err)) ||
            (st = isfinite(x) ? cu_table_setf(t, row, 1, err, "%s%s%s", num, unit && *unit ? " " : "", unit ? unit : "")
                              : cu_table_set(t, row, 1, "curve", err)) ||
            (st = status_cell(t, row, status, by, err)) ||
            (st = cu_table_set(t, row, 3, src ? src : "not stated", err)))
            return st;
    }
    /* the rest of the standard: gravity, clip definition, the test matrix, the numerical policy,
     * and the bounds of the declared-data checks */
    const cu_jval *std = cu_jv_get(r->R, "standard");
    if (cu_jv_is(std, CU_JOBJECT) && (st = walk_provenance(t, std, "", "", 0, err)))
        return st;
    const cu_jval *decl = cu_jv_get(r->R, "declared_checks");
    for (size_t i = 0; i < cu_jv_size(decl); i++) {
        const cu_jval *d = cu_jv_item(decl, i);
        const char *id = cu_jv_get_string(d, "id"), *unit = cu_jv_get_string(d, "unit");
        static const char *const bounds[2] = {"min", "max"};
        for (int b = 0; b < 2; b++) {
            const cu_jval *v = cu_jv_get(d, bounds[b]);
            char name[160];
            snprintf(name, sizeof name, "%s.%s", id ? id : "declared", bounds[b]);
            if (cu_jv_is(v, CU_JOBJECT) && (st = prov_row(t, name, v, unit, err)))
                return st;
        }
    }
    if ((st = cu_rp_para(r, err,
                             "Every number of the standard file carries its provenance: <i>verified</i> against the "
                             "standard's own text, <i>secondary</i> when a third party cites the standard for it, "
                             "<i>assumed</i> when it is a modelling or engineering choice -- then the table names "
                             "whose choice it is.")))
        return st;
    return cu_rp_table_block(r, t, "Values of the standard with their provenance", err);
}

/* Every input that decides a scene: the test position of the matrix and the load, impactor, speed,
 * ground and vent setting it was run with (issue 15: an inspector re-runs exactly these). */
static cu_status scenes_table(cu_rp *r, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 7, err);
    if (!t)
        return err->status;
    cu_status st;
    if ((st = cu_table_column(t, 0, "Scene", 2.3, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Body", 1.5, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 2, "Test position (x, y from the centre)", 1.85, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 3, "Impact speed", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 4, "Horizontal speed", 0.8, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 5, "Ground (slope, friction)", 1.05, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 6, "Vent area", 0.95, CU_ALIGN_RIGHT, 1, err)))
        return st;
    cu_table_font_size(t, 7.2);
    /* a figure and its unit are joined by a no-break space: a narrow cell shrinks, never splits them */
    for (int i = 0; i < r->nscenes; i++) {
        const cu_jval *o = r->scenes[i].obj;
        const cu_jval *imp = cu_jv_get(o, "impactor"), *pos = cu_jv_get(o, "position");
        const char *shape = cu_jv_get_string(imp, "shape"), *desc = cu_jv_get_string(pos, "description");
        char body[96], size[48], a[32], b[32], c[32], d[32], e[32], f[32], g[32];
        double rad = cu_jv_get_number(imp, "radius_m");
        if (shape && !strcmp(shape, "plate"))
            snprintf(size, sizeof size, "plate %s x %s m", cu_rp_num(a, sizeof a, cu_jv_get_number(imp, "width_m"), 3),
                     cu_rp_num(b, sizeof b, cu_jv_get_number(imp, "length_m"), 3));
        else
            snprintf(size, sizeof size, "%s r\xc2\xa0%s\xc2\xa0m", shape ? shape : "?", cu_rp_num(a, sizeof a, rad, 3));
        snprintf(body, sizeof body, "%s\xc2\xa0kg, %s", cu_rp_num(c, sizeof c, cu_jv_get_number(o, "mass_kg"), 4), size);
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        if ((st = cu_table_set(t, row, 0, r->scenes[i].id, err)) || (st = cu_table_set(t, row, 1, body, err)) ||
            (st = cu_table_setf(t, row, 2, err, "%s (%s, %s m)", desc ? desc : "?",
                                cu_rp_num(a, sizeof a, cu_jv_get_number(pos, "x_m"), 4),
                                cu_rp_num(b, sizeof b, cu_jv_get_number(pos, "y_m"), 4))) ||
            (st = cu_table_setf(t, row, 3, err, "%s\xc2\xa0m/s",
                                cu_rp_num(d, sizeof d, cu_jv_get_number(o, "impact_velocity_m_s"), 5))) ||
            (st = cu_table_setf(t, row, 4, err, "%s\xc2\xa0m/s",
                                cu_rp_num(e, sizeof e, cu_jv_get_number(o, "horizontal_velocity_m_s"), 3))) ||
            (st = cu_table_setf(t, row, 5, err, "%s rad, %s", cu_rp_num(f, sizeof f, cu_jv_get_number(o, "ground_slope_rad"), 3),
                                cu_rp_num(g, sizeof g, cu_jv_get_number(o, "ground_friction"), 3))) ||
            (st = cu_table_setf(t, row, 6, err, "%s\xc2\xa0m\xc2\xb2",
                                cu_rp_num(a, sizeof a, cu_jv_get_number(o, "vent_area_m2"), 4))))
            return st;
    }
    return cu_rp_table_block(r, t, "The scenes of the test matrix and every input that decides them", err);
}

cu_status cu_rp_appendix(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err)
{
    int want[5] = {1, 1, 1, 1, 1};
    cu_status st;
    cu_ynode list = sec ? cu_ymap_find(sec, "parts") : (cu_ynode){0};
    if (cu_ynode_present(&list)) {
        memset(want, 0, sizeof want);
        for (size_t i = 0; i < cu_yseq_size(&list); i++) {
            cu_ynode it = cu_yseq_item(&list, i);
            int k;
            if ((st = cu_ynode_enum(&it, PARTS, &k, err)))
                return st;
            want[k] = 1;
        }
    }
    const cu_jval *vals = standard_values(r);
    const cu_jval *cushion = cu_jv_get(r->R, "cushion");
    const cu_jval *settings[4];
    int nset = 0;
    const cu_jval *solver = cu_jv_get(r->R, "solver");
    if (!solver && r->nscenes > 0)
        solver = cu_jv_get(r->scenes[0].result, "solver");
    if (cu_jv_size(solver))
        settings[nset++] = solver;
    const cu_jval *model = cu_jv_get(r->R, "model");
    if (cu_jv_size(model))
        settings[nset++] = model;
    const cu_jval *ambient = cu_jv_get(r->R, "ambient");
    if (cu_jv_size(ambient))
        settings[nset++] = ambient;
    int has_cushion = cu_jv_size(cushion) > 2; /* more than name and manufacturer */
    int has_scenes = r->nscenes > 0 && cu_jv_get(r->scenes[0].obj, "impactor") != NULL;
    *present = want[0] || (want[1] && vals) || (want[2] && has_cushion) || (want[3] && nset) || (want[4] && has_scenes);
    if (!*present)
        return CU_OK;
    if ((st = cu_rp_section_start(r, title, err)))
        return st;
    if (want[0]) {
        cu_table *in = cu_rp_inputs_table(r, err);
        if (!in)
            return err->status;
        if ((st = cu_pdfdoc_heading(r->doc, 2, "Input files", err)) ||
            (st = cu_rp_para(r, err,
                             "The SHA-256 checksum of a file identifies its content: an inspector who re-runs the "
                             "assessment checks that the files in hand have these checksums.")) ||
            (st = cu_rp_table_block(r, in, "Input files of the run and of this report", err)))
            return st;
    }
    if (want[4] && has_scenes) {
        if ((st = cu_pdfdoc_heading(r->doc, 2, "Scenes", err)) || (st = scenes_table(r, err)))
            return st;
    }
    if (want[1] && vals) {
        if ((st = cu_pdfdoc_heading(r->doc, 2, "Values of the standard", err)) || (st = standard_table(r, vals, err)))
            return st;
    }
    if (want[2] && has_cushion) {
        cu_table *t = kv_table(r, err);
        if (!t)
            return err->status;
        if ((st = flatten(t, cushion, "", 0, err)) || (st = cu_pdfdoc_heading(r->doc, 2, "Cushion", err)) ||
            (st = cu_rp_table_block(r, t, "The cushion as the run used it (SI units)", err)))
            return st;
    }
    if (want[3] && nset) {
        cu_table *t = kv_table(r, err);
        if (!t)
            return err->status;
        static const char *const names[] = {"solver", "model", "ambient"};
        if (solver && (st = flatten(t, solver, names[0], 0, err)))
            return st;
        for (int i = solver ? 1 : 0; i < nset; i++)
            if ((st = flatten(t, settings[i], settings[i] == model ? names[1] : names[2], 0, err)))
                return st;
        if ((st = cu_pdfdoc_heading(r->doc, 2, "Model and solver settings", err)) ||
            (st = cu_rp_table_block(r, t, "Model and solver settings of the run", err)))
            return st;
    }
    return CU_OK;
}
