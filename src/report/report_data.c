/* report_data.c -- reading the results JSON for the report: scenes, criteria, verdicts, and
 * the number formats every section uses.  This file is the one place that knows the key names
 * of the results written by the other modules (docs/report.md, "What the report reads"). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "fsutil.h"
#include "report_int.h"

/* ---- numbers ---------------------------------------------------------------------------- */

char *cu_rp_num(char *buf, size_t size, double v, int sig)
{
    if (isnan(v)) {
        snprintf(buf, size, "n/a");
        return buf;
    }
    if (isinf(v)) {
        snprintf(buf, size, v > 0 ? "unbounded" : "\xe2\x88\x92unbounded");
        return buf;
    }
    if (sig < 1)
        sig = 1;
    double a = fabs(v);
    if (a == 0.0) {
        snprintf(buf, size, "0");
        return buf;
    }
    if (a < 1e-4 || a >= 1e7) {
        char tmp[64];
        snprintf(tmp, sizeof tmp, "%.*e", sig - 1, v);
        /* 1.35e-10 -> 1.35×10⁻¹⁰ would need markup-free superscripts: keep the e-form, it is
         * unambiguous in tables */
        snprintf(buf, size, "%s", tmp);
        return buf;
    }
    int mag = (int)floor(log10(a));
    int dec = sig - 1 - mag;
    if (dec < 0)
        dec = 0;
    /* rounding can carry into the next decade (9.996 -> 10.00): one digit fewer then */
    double r = round(a * pow(10, dec)) / pow(10, dec);
    if (r >= pow(10, mag + 1) && dec > 0)
        dec--;
    snprintf(buf, size, "%.*f", dec, v);
    return buf;
}

const char *cu_rp_unit(cu_rp *r, const char *unit)
{
    if (!unit)
        return NULL;
    static const char *const SUP[] = {"\xe2\x81\xb0", "\xc2\xb9", "\xc2\xb2", "\xc2\xb3", "\xe2\x81\xb4",
                                      "\xe2\x81\xb5", "\xe2\x81\xb6", "\xe2\x81\xb7", "\xe2\x81\xb8", "\xe2\x81\xb9"};
    char buf[256];
    size_t n = 0;
    for (const char *p = unit; *p && n < sizeof buf - 8; p++) {
        if (*p == '^') {
            if (p[1] == '-') {
                memcpy(buf + n, "\xe2\x81\xbb", 3); /* superscript minus */
                n += 3;
                p++;
            }
            while (p[1] >= '0' && p[1] <= '9' && n < sizeof buf - 8) {
                const char *sup = SUP[p[1] - '0'];
                size_t k = strlen(sup);
                memcpy(buf + n, sup, k);
                n += k;
                p++;
            }
            continue;
        }
        buf[n++] = *p;
    }
    buf[n] = '\0';
    char *out = cu_rp_strdup(r, buf);
    return out ? out : unit;
}

char *cu_rp_fix(char *buf, size_t size, double v, int decimals)
{
    if (isnan(v))
        snprintf(buf, size, "n/a");
    else if (isinf(v))
        snprintf(buf, size, v > 0 ? "unbounded" : "\xe2\x88\x92unbounded");
    else
        snprintf(buf, size, "%.*f", decimals, v);
    return buf;
}

/* ---- lookups ---------------------------------------------------------------------------- */

const cu_jval *cu_rp_find(const cu_rp *r, const char *key, const cu_rp_source **src)
{
    for (int i = 0; i < r->nsrc; i++) {
        const cu_jval *v = cu_jv_get(r->src[i].root, key);
        if (v && !cu_jv_is(v, CU_JNULL)) {
            if (src)
                *src = &r->src[i];
            return v;
        }
    }
    return NULL;
}

const char *cu_rp_text(const cu_rp *r, const char *path)
{
    const char *s = cu_jv_string(cu_jv_path(r->R, path));
    return s && *s ? s : NULL;
}

/* The first of the paths that holds a text, in the results first, then in the companions (an
 * inspector's verification names no cushion, the adaptation results next to it do). */
static const char *first_text(const cu_rp *r, const char *const *paths)
{
    for (int i = 0; i < r->nsrc; i++)
        for (const char *const *p = paths; *p; p++) {
            const char *t = cu_jv_string(cu_jv_path(r->src[i].root, *p));
            if (t && *t)
                return t;
        }
    return NULL;
}

const char *cu_rp_cushion_name(const cu_rp *r)
{
    static const char *const P[] = {"cushion.name", "cushion", "adaptation.cushion", "validation.cushion", NULL};
    return first_text(r, P);
}

const char *cu_rp_standard_name(const cu_rp *r)
{
    static const char *const P[] = {"standard.name", "standard", "adaptation.standard", NULL};
    return first_text(r, P);
}

const char *cu_rp_case_name(const cu_rp *r)
{
    static const char *const P[] = {"case.name", "adaptation.name", "validation.case", "verification.table.name",
                                    "case.file", NULL};
    return first_text(r, P);
}

void cu_rp_note_file(cu_rp *r, const char *path, const char *sha256, const char *role)
{
    if (r->nextra >= (int)(sizeof r->extra / sizeof r->extra[0]))
        return;
    for (int i = 0; i < r->nextra; i++)
        if (!strcmp(r->extra[i].path, path))
            return;
    snprintf(r->extra[r->nextra].path, sizeof r->extra[0].path, "%s", path);
    snprintf(r->extra[r->nextra].sha256, sizeof r->extra[0].sha256, "%s", sha256);
    snprintf(r->extra[r->nextra].role, sizeof r->extra[0].role, "%s", role);
    r->nextra++;
}

const char *cu_rp_verdict_word(const char *s)
{
    if (!s)
        return NULL;
    if (!strcasecmp(s, "pass") || !strcasecmp(s, "passed"))
        return "PASS";
    if (!strcasecmp(s, "fail") || !strcasecmp(s, "failed"))
        return "FAIL";
    if (!strcasecmp(s, "inconclusive"))
        return "INCONCLUSIVE";
    return NULL;
}

const char *cu_rp_overall(const cu_rp *r)
{
    const char *v = cu_rp_verdict_word(cu_jv_get_string(r->R, "verdict"));
    if (!v)
        v = cu_rp_verdict_word(cu_jv_get_string(r->R, "overall_verdict"));
    if (!v)
        v = cu_rp_verdict_word(cu_jv_string(cu_jv_path(r->R, "summary.verdict")));
    if (!v) /* an inspector's verification.json keeps its verdict inside "verification" */
        v = cu_rp_verdict_word(cu_jv_string(cu_jv_path(r->R, "verification.verdict")));
    return v ? v : "";
}

const cu_jval *cu_rp_adaptation_data(const cu_rp *r)
{
    const cu_jval *a = cu_rp_find(r, "adaptation", NULL);
    if (cu_jv_is(a, CU_JOBJECT))
        return a;
    for (int i = 0; i < r->nsrc; i++)
        if (cu_jv_is(cu_jv_get(r->src[i].root, "maps"), CU_JOBJECT) ||
            cu_jv_is(cu_jv_get(r->src[i].root, "areas"), CU_JARRAY))
            return r->src[i].root;
    return NULL;
}

double *cu_rp_numbers(cu_rp *r, const cu_jval *arr, size_t *n)
{
    double *v = NULL;
    cu_error e;
    *n = 0;
    if (!cu_jv_is(arr, CU_JARRAY) || cu_jv_size(arr) == 0)
        return NULL;
    if (cu_jv_numbers(NULL, arr, NULL, &v, n, &e) != CU_OK)
        return NULL;
    if (!cu_rp_own(r, v, free)) {
        *n = 0;
        return NULL;
    }
    return v;
}

double *cu_rp_series(cu_rp *r, const cu_jval *series, const char *key, size_t *n, cu_error *err)
{
    (void)err;
    return cu_rp_numbers(r, cu_jv_get(series, key), n);
}

/* First number among the keys (NULL-terminated); NaN when none is there. */
static double pick_number(const cu_jval *o, ...)
{
    va_list ap;
    va_start(ap, o);
    double v = NAN;
    for (const char *k; (k = va_arg(ap, const char *));) {
        const cu_jval *x = cu_jv_get(o, k);
        if (x && !cu_jv_is(x, CU_JNULL)) {
            v = cu_jv_number(x);
            break;
        }
    }
    va_end(ap);
    return v;
}

static const char *pick_text(const cu_jval *o, ...)
{
    va_list ap;
    va_start(ap, o);
    const char *v = NULL;
    for (const char *k; (k = va_arg(ap, const char *));) {
        const char *s = cu_jv_get_string(o, k);
        if (s && *s) {
            v = s;
            break;
        }
    }
    va_end(ap);
    return v;
}

/* ---- criteria --------------------------------------------------------------------------- */

/* Readable names and units of the figures the simulation reports. */
static const struct {
    const char *key, *name, *unit;
    int is_min;
} FIGURES[] = {
    {"clip3ms_accel_g", "3 ms clip acceleration (continuous)", "g", 0},
    {"clip3ms_cumulative_accel_g", "3 ms clip acceleration (cumulative)", "g", 0},
    {"peak_accel_g", "peak acceleration", "g", 0},
    {"hic15", "HIC15", "", 0},
    {"hic36", "HIC36", "", 0},
    {"min_clearance_m", "minimum clearance to the ground", "m", 1},
    {"max_penetration_m", "maximum penetration", "m", 0},
    {"min_stability_margin", "minimum stability margin", "", 1},
    {"clip3ms_force_N", "3 ms clip force", "N", 0},
    {"rebound_velocity_m_s", "rebound velocity", "m/s", 0},
};
#define N_FIGURES ((int)(sizeof FIGURES / sizeof FIGURES[0]))

static int figure_index(const char *key)
{
    for (int i = 0; i < N_FIGURES; i++)
        if (!strcmp(FIGURES[i].key, key))
            return i;
    return -1;
}

/* The kind of a check from its id (docs/certify.md: "clip_acceleration.chest", "envelope.<curve>",
 * "hic15", "ground_contact.min_clearance", "tip_over.min_stability_margin") or, for results
 * that name the simulate figure instead, from that key. */
static cu_rp_kind kind_of(const char *key)
{
    static const struct {
        const char *prefix;
        cu_rp_kind kind;
    } K[] = {{"clip_acceleration", CU_RP_K_CLIP}, {"clip3ms", CU_RP_K_CLIP},     {"envelope", CU_RP_K_ENVELOPE},
             {"hic", CU_RP_K_HIC},                {"ground_contact", CU_RP_K_CLEARANCE}, {"min_clearance", CU_RP_K_CLEARANCE},
             {"tip_over", CU_RP_K_STABILITY},     {"min_stability", CU_RP_K_STABILITY}};
    for (size_t i = 0; i < sizeof K / sizeof K[0]; i++)
        if (!strncmp(key, K[i].prefix, strlen(K[i].prefix)))
            return K[i].kind;
    return CU_RP_K_OTHER;
}

const char *cu_rp_group_name(const char *group)
{
    static const struct {
        const char *group, *name;
    } G[] = {{"clip_acceleration", "Clip acceleration"},
             {"envelope", "Limit curves"},
             {"hic15", "HIC15"},
             {"hic36", "HIC36"},
             {"ground_contact", "Ground clearance"},
             {"tip_over", "Stability (tip-over)"},
             {"clip3ms_accel_g", "Clip acceleration"},
             {"min_clearance_m", "Ground clearance"},
             {"min_stability_margin", "Stability (tip-over)"}};
    for (size_t i = 0; i < sizeof G / sizeof G[0]; i++)
        if (!strcmp(group, G[i].group))
            return G[i].name;
    return group;
}

/* The limit of the standard with this id in the results' flattened list (root "limits"). */
static const cu_jval *limit_by_id(const cu_jval *root, const char *id)
{
    const cu_jval *l = cu_jv_get(root, "limits");
    for (size_t i = 0; i < cu_jv_size(l); i++) {
        const char *x = cu_jv_get_string(cu_jv_item(l, i), "id");
        if (x && !strcmp(x, id))
            return cu_jv_item(l, i);
    }
    return NULL;
}

/* 0: the check does not apply to the scene (left out). */
static int read_criterion(const cu_jval *root, const cu_jval *c, const char *key_hint, cu_rp_crit *k)
{
    memset(k, 0, sizeof *k);
    if (!cu_jv_bool(cu_jv_get(c, "applicable"), 1))
        return 0;
    const char *key = pick_text(c, "id", "key", "criterion", NULL);
    snprintf(k->key, sizeof k->key, "%s", key ? key : key_hint ? key_hint : "");
    snprintf(k->group, sizeof k->group, "%.*s", (int)strcspn(k->key, "."), k->key);
    k->kind = kind_of(k->key);
    const char *fig = pick_text(c, "figure", "quantity", NULL);
    int fi = figure_index(fig ? fig : k->key);
    const char *name = pick_text(c, "name", "title", NULL);
    snprintf(k->name, sizeof k->name, "%s", name ? name : fi >= 0 ? FIGURES[fi].name : k->key);
    const char *unit = pick_text(c, "unit", NULL);
    snprintf(k->unit, sizeof k->unit, "%s", unit ? unit : fi >= 0 ? FIGURES[fi].unit : "");
    const cu_jval *lim = limit_by_id(root, k->key);
    const char *region = pick_text(c, "region", NULL);
    if (!region)
        region = pick_text(lim, "region", NULL);
    snprintf(k->region, sizeof k->region, "%s", region ? region : "");
    const char *note = pick_text(c, "note", NULL);
    snprintf(k->note, sizeof k->note, "%s", note ? note : "");
    k->value = pick_number(c, "value", "figure_value", NULL);
    k->limit = pick_number(c, "limit", "limit_value", NULL);
    k->error = pick_number(c, "error", "numerical_error", NULL);
    k->margin = pick_number(c, "margin", NULL);
    k->margin_rel = pick_number(c, "margin_rel", NULL);
    const cu_jval *lower = cu_jv_get(c, "lower");
    if (lower)
        k->is_min = cu_jv_bool(lower, 0);
    else
        k->is_min = fi >= 0 ? FIGURES[fi].is_min : k->kind == CU_RP_K_CLEARANCE || k->kind == CU_RP_K_STABILITY;
    if (isnan(k->margin) && isfinite(k->value) && isfinite(k->limit))
        k->margin = k->is_min ? k->value - k->limit : k->limit - k->value;
    if (isnan(k->margin_rel) && isfinite(k->margin) && isfinite(k->limit) && k->limit != 0)
        k->margin_rel = k->margin / fabs(k->limit);
    k->deciding = cu_jv_bool(cu_jv_get(c, "deciding"), 1);
    k->governs = cu_jv_bool(cu_jv_get(c, "governs"), 0);
    const char *v = cu_rp_verdict_word(pick_text(c, "verdict", NULL));
    snprintf(k->verdict, sizeof k->verdict, "%s", v ? v : "");
    return 1;
}

static void read_criteria(const cu_jval *root, const cu_jval *list, cu_rp_scene *s)
{
    if (cu_jv_is(list, CU_JARRAY)) {
        for (size_t i = 0; i < cu_jv_size(list) && s->ncrit < CU_RP_MAX_CRIT; i++)
            if (cu_jv_is(cu_jv_item(list, i), CU_JOBJECT))
                s->ncrit += read_criterion(root, cu_jv_item(list, i), NULL, &s->crit[s->ncrit]);
    } else if (cu_jv_is(list, CU_JOBJECT)) {
        for (size_t i = 0; i < cu_jv_size(list) && s->ncrit < CU_RP_MAX_CRIT; i++)
            if (cu_jv_is(cu_jv_value(list, i), CU_JOBJECT))
                s->ncrit += read_criterion(root, cu_jv_value(list, i), cu_jv_key(list, i), &s->crit[s->ncrit]);
    }
}

/* ---- scenes ----------------------------------------------------------------------------- */

static void describe_position(const cu_jval *pos, cu_rp_scene *s)
{
    s->position[0] = '\0';
    if (cu_jv_string(pos)) {
        snprintf(s->position, sizeof s->position, "%s", cu_jv_string(pos));
        s->off_centre = strcasecmp(s->position, "centre") && strcasecmp(s->position, "center");
        return;
    }
    if (!cu_jv_is(pos, CU_JOBJECT))
        return;
    const char *name = pick_text(pos, "description", "name", NULL);
    if (name)
        snprintf(s->position, sizeof s->position, "%s", name);
    double x = pick_number(pos, "x_m", NULL), y = pick_number(pos, "y_m", NULL);
    if (isfinite(x) || isfinite(y))
        s->off_centre = (isfinite(x) && x != 0) || (isfinite(y) && y != 0);
}

static void read_scene(const cu_jval *root, const cu_jval *o, int index, const cu_jval *ext_series,
                       cu_rp_scene *s)
{
    memset(s, 0, sizeof *s);
    s->obj = o;
    s->governing = -1;
    /* a scene either nests its simulate summary or is one ("cushion simulate --json") */
    s->result = cu_jv_get(o, "result");
    if (!s->result)
        s->result = cu_jv_get(o, "summary");
    if (!cu_jv_is(s->result, CU_JOBJECT))
        s->result = o;
    s->series = cu_jv_get(o, "series");
    if (!cu_jv_is(s->series, CU_JOBJECT))
        s->series = cu_jv_get(s->result, "series");
    if (!cu_jv_is(s->series, CU_JOBJECT))
        s->series = ext_series; /* certify writes them to series.json (certify_series.h) */
    if (!cu_jv_is(s->series, CU_JOBJECT) || !cu_jv_get(s->series, "t_s"))
        s->series = NULL;
    s->numerr = cu_jv_get(o, "numerical_error");
    if (!cu_jv_is(s->numerr, CU_JOBJECT))
        s->numerr = cu_jv_get(s->result, "numerical_error");
    if (!cu_jv_is(s->numerr, CU_JOBJECT))
        s->numerr = NULL;
    const char *id = pick_text(o, "id", NULL);
    if (id)
        snprintf(s->id, sizeof s->id, "%s", id);
    else
        snprintf(s->id, sizeof s->id, "S%d", index + 1);
    const char *name = pick_text(o, "name", "scene", NULL);
    if (!name)
        name = pick_text(s->result, "scene", NULL);
    snprintf(s->name, sizeof s->name, "%s", name ? name : s->id);
    const char *v = cu_rp_verdict_word(pick_text(o, "verdict", NULL));
    snprintf(s->verdict, sizeof s->verdict, "%s", v ? v : "");
    const char *why = pick_text(o, "reason", "verdict_reason", NULL);
    snprintf(s->reason, sizeof s->reason, "%s", why ? why : "");
    const char *gt = pick_text(o, "governing", NULL);
    snprintf(s->governing_text, sizeof s->governing_text, "%s", gt ? gt : "");
    s->clip_duration_s = cu_jv_number(cu_jv_path(o, "clip.duration_s"));
    if (!(s->clip_duration_s > 0))
        s->clip_duration_s = cu_jv_number(cu_jv_path(root, "standard.clip.duration_s.value"));
    if (!(s->clip_duration_s > 0))
        s->clip_duration_s = 0.003;

    const cu_jval *imp = cu_jv_get(o, "impactor");
    const char *shape = cu_jv_is(imp, CU_JOBJECT) ? pick_text(imp, "shape", NULL) : cu_jv_string(imp);
    if (!shape)
        shape = pick_text(o, "shape", NULL);
    snprintf(s->shape, sizeof s->shape, "%s", shape ? shape : "");
    s->mass_kg = pick_number(imp, "mass_kg", NULL);
    if (isnan(s->mass_kg))
        s->mass_kg = pick_number(o, "mass_kg", NULL);
    s->drop_height_m = pick_number(o, "drop_height_m", "height_m", NULL);
    if (isnan(s->drop_height_m))
        s->drop_height_m = pick_number(cu_jv_get(o, "drop"), "height_m", NULL);
    s->impact_velocity_m_s = pick_number(s->result, "impact_velocity_m_s", NULL);
    describe_position(cu_jv_get(o, "position"), s);
    /* the stability margin is computed exactly for the scenes that can tip */
    if (isnan(s->impact_velocity_m_s))
        s->impact_velocity_m_s = pick_number(o, "impact_velocity_m_s", NULL);
    const cu_jval *msm = cu_jv_get(s->result, "min_stability_margin");
    if (msm && cu_jv_is_number(msm))
        s->off_centre = 1;
    if (s->series && cu_jv_get(s->series, "stability_margin"))
        s->off_centre = 1;

    read_criteria(root, cu_jv_get(o, "checks"), s);
    if (s->ncrit == 0)
        read_criteria(root, cu_jv_get(o, "criteria"), s);
    for (int i = 0; i < s->ncrit; i++)
        if (s->crit[i].governs || (s->governing_text[0] && !strcmp(s->crit[i].key, s->governing_text)))
            s->governing = i;
    /* "numerics: ..." -- the numerical error decided, not a limit */
    if (s->governing < 0 && s->governing_text[0])
        return;
    if (s->governing < 0) {
        /* the governing criterion is the deciding one closest to its limit */
        double best = INFINITY;
        for (int i = 0; i < s->ncrit; i++) {
            double m = s->crit[i].margin_rel;
            if (s->crit[i].deciding && isfinite(m) && m < best) {
                best = m;
                s->governing = i;
            }
        }
    }
}

/* The series of scene i of the results in a series.json found next to them (a companion with
 * format "cushion-series"): the entry at the same place, if it names the same scene. */
static const cu_jval *series_of(const cu_rp *r, const cu_jval *scene, size_t i)
{
    for (int k = 0; k < r->nsrc; k++) {
        const char *fmt = cu_jv_string(cu_jv_get(r->src[k].root, "format"));
        if (!fmt || strcmp(fmt, "cushion-series"))
            continue;
        const cu_jval *e = cu_jv_item(cu_jv_get(r->src[k].root, "scenes"), i);
        const char *a = cu_jv_string(cu_jv_get(e, "id")), *b = cu_jv_string(cu_jv_get(scene, "id"));
        if (a && b && !strcmp(a, b))
            return cu_jv_get(e, "series");
    }
    return NULL;
}

cu_status cu_rp_read_scenes(cu_rp *r, cu_error *err)
{
    const cu_jval *list = cu_jv_get(r->R, "scenes");
    size_t n = cu_jv_size(list);
    int single = 0;
    if (!cu_jv_is(list, CU_JARRAY) || n == 0) {
        /* the output of `cushion simulate --json` is one scene */
        if (cu_jv_get(r->R, "peak_accel_g") && cu_jv_get(r->R, "scene")) {
            single = 1;
            n = 1;
        } else {
            return CU_OK;
        }
    }
    r->scenes = calloc(n, sizeof *r->scenes);
    if (!r->scenes)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    for (size_t i = 0; i < n; i++) {
        const cu_jval *o = single ? r->R : cu_jv_item(list, i);
        if (!cu_jv_is(o, CU_JOBJECT))
            return cu_jv_error(r->src[0].doc, o, "scenes", err, "scene %zu: expected an object, got %s", i,
                               cu_jv_describe(o));
        read_scene(r->R, o, (int)i, series_of(r, o, i), &r->scenes[r->nscenes++]);
    }
    return CU_OK;
}

/* ---- the cushion file ------------------------------------------------------------------- */

const char *cu_rp_manufacturer(cu_rp *r)
{
    if (r->manufacturer_read)
        return r->manufacturer[0] ? r->manufacturer : NULL;
    r->manufacturer_read = 1;
    const char *m = cu_rp_text(r, "cushion.manufacturer");
    if (m) {
        snprintf(r->manufacturer, sizeof r->manufacturer, "%s", m);
        return r->manufacturer;
    }
    /* the results name the cushion file and its checksum: read the key from the file itself,
     * but only when it is still the file the run used */
    const char *file = cu_rp_text(r, "cushion.file");
    if (!file)
        file = cu_rp_text(r, "validation.cushion_file");
    if (!file)
        return NULL;
    const char *want = NULL;
    const cu_jval *in = cu_jv_get(r->R, "inputs");
    for (size_t i = 0; i < cu_jv_size(in); i++) {
        const cu_jval *it = cu_jv_item(in, i);
        const char *f = cu_jv_get_string(it, "file");
        if (!f)
            f = cu_jv_get_string(it, "path");
        if (f && !strcmp(f, file))
            want = cu_jv_get_string(it, "sha256");
    }
    char have[65];
    cu_error e;
    if (cu_sha256_file(file, have, &e) != CU_OK || (want && strcmp(have, want)))
        return NULL;
    cu_rp_note_file(r, file, have, "cushion file (read by the report)");
    cu_ydoc *doc;
    if (cu_yaml_load(file, NULL, &doc, &e) != CU_OK)
        return NULL;
    cu_ynode root = cu_yaml_root(doc);
    cu_ynode c = cu_ymap_find(&root, "cushion");
    cu_ynode mn = cu_ymap_find(&c, "manufacturer");
    const char *t = cu_ynode_present(&mn) ? cu_ynode_text(&mn) : NULL;
    if (t)
        snprintf(r->manufacturer, sizeof r->manufacturer, "%s", t);
    cu_yaml_free(doc);
    return r->manufacturer[0] ? r->manufacturer : NULL;
}

char *cu_rp_glue(char *out, size_t size, const char *in)
{
    size_t k = 0;
    if (!size)
        return out;
    for (; *in && k + 3 < size; in++) {
        if (*in == ' ') {
            memcpy(out + k, "\xc2\xa0", 2); /* U+00A0 */
            k += 2;
        } else {
            out[k++] = *in;
        }
    }
    out[k] = '\0';
    return out;
}
