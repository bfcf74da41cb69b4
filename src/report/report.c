/* report.c -- the dossier: sources, template, document, sections (report.h). */
#include "report.h"

#include "certify_series.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "datapath.h"
#include "fsutil.h"
#include "report_int.h"
#include "version.h"

/* ---- the sections a template may name --------------------------------------------------- */

typedef struct {
    const char *id;
    cu_rp_section_fn fn;
    const char *title;            /* default heading */
    const char *const *opts;      /* template keys besides id and title, NULL-terminated */
} section_def;

static const char *const NO_OPTS[] = {NULL};
static const char *const COVER_OPTS[] = {"issuer", "subtitle", "statement", "fields", "inputs", NULL};
static const char *const SUMMARY_OPTS[] = {"matrix", "intro", NULL};
static const char *const SCENE_OPTS[] = {"charts", NULL};
static const char *const APPX_OPTS[] = {"parts", NULL};
static const char *const PLACARD_OPTS[] = {"masses", "heights", "floors", "instruction", "warning", NULL};

static const section_def SECTIONS[] = {
    {"cover", cu_rp_cover, "Compliance dossier", COVER_OPTS},
    {"summary", cu_rp_summary, "Summary of verdicts", SUMMARY_OPTS},
    {"scenes", cu_rp_scenes, "Test scenes", SCENE_OPTS},
    {"adaptation", cu_rp_adaptation, "Adaptive vent settings", NO_OPTS},
    {"sensitivity", cu_rp_sensitivity, "Sensitivity studies", NO_OPTS},
    {"verification", cu_rp_verification, "Verification of the settings table", NO_OPTS},
    {"uncertainty", cu_rp_uncertainty, "Verdicts over the uncertain inputs", NO_OPTS},
    {"numerics", cu_rp_numerics, "Numerical accuracy", NO_OPTS},
    {"validation", cu_rp_validation, "Validation against drop tests", NO_OPTS},
    {"appendix", cu_rp_appendix, "Appendix: inputs, standard values and settings", APPX_OPTS},
    {"placard", cu_rp_placard, "Vent settings for the rescue cushion", PLACARD_OPTS},
};
#define N_SECTIONS ((int)(sizeof SECTIONS / sizeof SECTIONS[0]))

/* Companion files looked for next to the results (docs/report.md). */
static const char *const COMPANIONS[] = {"maps.json",        "adaptation.json", "sensitivity.json",
                                         "verification.json", "convergence.json", "calibration.json",
                                         "validation.json",   "series.json",      NULL};

/* ---- small helpers ---------------------------------------------------------------------- */

static cu_status nomem(cu_error *err) { return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory"); }

_Static_assert(CU_RP_MAX_SOURCES == CU_REPORT_MAX_WITH + 8,
               "report_int.h: room for the results, every --with file and the companions");

static void vformat(char *buf, size_t size, const char *fmt, va_list ap) { vsnprintf(buf, size, fmt, ap); }

cu_status cu_rp_para(cu_rp *r, cu_error *err, const char *fmt, ...)
{
    char buf[8192];
    va_list ap;
    va_start(ap, fmt);
    vformat(buf, sizeof buf, fmt, ap);
    va_end(ap);
    return cu_pdfdoc_paragraph(r->doc, buf, err);
}

cu_status cu_rp_note(cu_rp *r, cu_error *err, const char *fmt, ...)
{
    char buf[8192];
    va_list ap;
    va_start(ap, fmt);
    vformat(buf, sizeof buf, fmt, ap);
    va_end(ap);
    return cu_pdfdoc_note(r->doc, buf, 0, err);
}

/* PNG of a chart: the chart's own title is set for the image only. */
static cu_status write_png(cu_rp *r, const cu_chart *c, double w, double h, const char *name, cu_error *err)
{
    if (!r->png_dir || !name)
        return CU_OK;
    char path[CU_ERR_PATH + 64];
    snprintf(path, sizeof path, "%s/%s.png", r->png_dir, name);
    cu_status st = cu_png_write(path, w, h, 150.0, cu_chart_draw_cb, (void *)c, err);
    if (st == CU_OK)
        r->pngs++;
    return st;
}

cu_status cu_rp_figure(cu_rp *r, cu_chart *chart, double height_pt, const char *png_name, const char *caption,
                       cu_error *err)
{
    cu_status st = write_png(r, chart, CU_BODY_WIDTH_PT, height_pt, png_name, err);
    if (st)
        return st;
    /* in the PDF the caption names the figure; the title was for the PNG */
    if ((st = cu_chart_title(chart, NULL, err)) || (st = cu_pdfdoc_chart(r->doc, chart, height_pt, err)))
        return st;
    r->figures++;
    char buf[4096];
    snprintf(buf, sizeof buf, "<b>Figure %d</b> \xe2\x80\x94 %s", r->figures, caption ? caption : "");
    return cu_pdfdoc_caption(r->doc, buf, err);
}

/* Charts side by side in one drawing, equal widths with a gutter between them. */
typedef struct {
    const cu_chart *c[CU_RP_ROW_MAX];
    int n;
} chart_row;

#define ROW_GAP_PT 14.0

static void draw_row(cairo_t *cr, double x, double y, double w, double h, void *user)
{
    const chart_row *p = user;
    double each = (w - (p->n - 1) * ROW_GAP_PT) / p->n;
    for (int k = 0; k < p->n; k++)
        cu_chart_draw(p->c[k], cr, x + k * (each + ROW_GAP_PT), y, each, h);
}

cu_status cu_rp_figure_row(cu_rp *r, cu_chart *const *charts, const char *const *png_names, int n, double height_pt,
                           double min_height_pt, const char *caption, cu_error *err)
{
    if (n < 1 || n > CU_RP_ROW_MAX)
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "a figure row holds 1 to %d charts, not %d",
                            CU_RP_ROW_MAX, n);
    chart_row *p = cu_rp_alloc(r, sizeof *p, err);
    if (!p)
        return CU_ENOMEM;
    p->n = n;
    cu_status st = CU_OK;
    for (int k = 0; k < n && !st; k++) {
        p->c[k] = charts[k];
        /* each chart alone, wider than its share of a row: a PNG is looked at by itself */
        if (png_names && png_names[k])
            st = write_png(r, charts[k], CU_BODY_WIDTH_PT * (n == 1 ? 1.0 : 0.75), height_pt, png_names[k], err);
        if (!st)
            st = cu_chart_title(charts[k], NULL, err);
    }
    if (st || (st = cu_pdfdoc_drawing_flex(r->doc, height_pt, min_height_pt, draw_row, p, err)))
        return st;
    r->figures++;
    char buf[4096];
    snprintf(buf, sizeof buf, "<b>Figure %d</b> \xe2\x80\x94 %s", r->figures, caption ? caption : "");
    return cu_pdfdoc_caption(r->doc, buf, err);
}

cu_status cu_rp_figure_pair(cu_rp *r, cu_chart *left, cu_chart *right, double height_pt, const char *png_name,
                            const char *caption, cu_error *err)
{
    cu_chart *two[2] = {left, right};
    char a[256], b[256];
    snprintf(a, sizeof a, "%s-a", png_name ? png_name : "");
    snprintf(b, sizeof b, "%s-b", png_name ? png_name : "");
    const char *names[2] = {a, b};
    return cu_rp_figure_row(r, two, png_name ? names : NULL, 2, height_pt, height_pt, caption, err);
}

cu_status cu_rp_section_start(cu_rp *r, const char *title, cu_error *err)
{
    cu_status st = cu_pdfdoc_page_break(r->doc, err);
    return st ? st : cu_pdfdoc_heading(r->doc, 1, title, err);
}

cu_status cu_rp_table_block(cu_rp *r, const cu_table *t, const char *caption, cu_error *err)
{
    r->tables++;
    char buf[4096];
    snprintf(buf, sizeof buf, "<b>Table %d</b> \xe2\x80\x94 %s", r->tables, caption ? caption : "");
    cu_status st = cu_pdfdoc_note(r->doc, buf, 1, err);
    if (st)
        return st;
    return cu_pdfdoc_table(r->doc, t, err);
}

const char *cu_rp_opt_text(const cu_ynode *sec, const char *key, const char *dflt)
{
    if (!sec || cu_ynode_kind(sec) != CU_YMAPPING)
        return dflt;
    cu_ynode n = cu_ymap_find(sec, key);
    const char *t = cu_ynode_present(&n) ? cu_ynode_text(&n) : NULL;
    return t ? t : dflt;
}

int cu_rp_opt_bool(const cu_ynode *sec, const char *key, int dflt)
{
    int v = dflt;
    if (!sec || cu_ynode_kind(sec) != CU_YMAPPING)
        return dflt;
    cu_error e;
    if (cu_ymap_bool(sec, key, CU_OPTIONAL, &v, &e) != CU_OK)
        return dflt;
    return v;
}

/* ---- paths ------------------------------------------------------------------------------ */

static int file_exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static void dir_of(const char *path, char *dir, size_t size)
{
    snprintf(dir, size, "%s", path);
    char *slash = strrchr(dir, '/');
    if (slash == dir)
        dir[1] = '\0';
    else if (slash)
        *slash = '\0';
    else
        snprintf(dir, size, ".");
}

void cu_report_default_out(const char *results_json, const char *name, char *path, size_t size)
{
    char dir[CU_ERR_PATH];
    dir_of(results_json, dir, sizeof dir);
    snprintf(path, size, "%.900s/%.100s", dir, name ? name : "dossier.pdf");
}

cu_status cu_report_find_template(const char *name, char *path, size_t size, cu_error *err)
{
    char cand[2][CU_ERR_PATH], file[128];
    int n = 0;
    const char *env = getenv("CUSHION_TEMPLATES");
    if (env && *env)
        snprintf(cand[n++], CU_ERR_PATH, "%.900s/%.100s.yaml", env, name);
    snprintf(cand[n++], CU_ERR_PATH, "templates/%.100s.yaml", name);
    for (int i = 0; i < n; i++)
        if (file_exists(cand[i])) {
            snprintf(path, size, "%s", cand[i]);
            return CU_OK;
        }
    /* then the data search path: $CUSHION_DATA, next to the program, the installed share directory */
    snprintf(file, sizeof file, "%.100s.yaml", name);
    if (cu_datapath_find("templates", file, path, size) == 0)
        return CU_OK;
    char where[900];
    cu_datapath_describe(where, sizeof where);
    return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "template",
                        "no template '%s' found (looked in $CUSHION_TEMPLATES, ./templates and the data "
                        "directories %s); give one with --template FILE",
                        name, where);
}

/* ---- sources ---------------------------------------------------------------------------- */

static cu_status check_format(const cu_rp_source *s, cu_error *err);

static cu_status add_source(cu_rp *r, const char *path, const char *role, cu_error *err)
{
    for (int i = 0; i < r->nsrc; i++)
        if (strcmp(r->src[i].path, path) == 0)
            return CU_OK;
    if (r->nsrc >= CU_RP_MAX_SOURCES)
        return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL, "too many data files (at most %d)", CU_RP_MAX_SOURCES);
    cu_rp_source *s = &r->src[r->nsrc];
    memset(s, 0, sizeof *s);
    snprintf(s->path, sizeof s->path, "%s", path);
    const char *base = strrchr(path, '/');
    snprintf(s->shown, sizeof s->shown, "%s", base ? base + 1 : path);
    snprintf(s->role, sizeof s->role, "%s", role);
    cu_status st = cu_jdoc_load(path, &s->doc, err);
    if (st)
        return st;
    st = cu_sha256_file(path, s->sha256, err);
    if (st) {
        cu_jdoc_free(s->doc);
        return st;
    }
    s->root = cu_jdoc_root(s->doc);
    if (!cu_jv_is(s->root, CU_JOBJECT)) {
        cu_jv_error(s->doc, s->root, NULL, err, "expected a JSON object at the top, got %s", cu_jv_describe(s->root));
        cu_jdoc_free(s->doc);
        return CU_EINPUT;
    }
    if ((st = check_format(s, err)) != CU_OK) {
        cu_jdoc_free(s->doc);
        return st;
    }
    r->nsrc++;
    return CU_OK;
}

/* Only JSON that cushion wrote, of a format this version reads: a dossier drawn from other data
 * would look like a certificate without being one.  Certification results carry "format" and
 * "format_version", validation results "kind"; the other writers are known by their top keys. */
static cu_status check_format(const cu_rp_source *s, cu_error *err)
{
    const cu_jval *v = s->root;
    const cu_jval *f = cu_jv_get(v, "format");
    if (f) {
        const char *t = cu_jv_string(f);
        /* certify's results, or the time series it writes next to them (certify_series.h) */
        if (!t || (strcmp(t, "cushion-certify-results") && strcmp(t, CU_SERIES_FORMAT)))
            return cu_jv_error(s->doc, f, "format", err,
                               "expected the format 'cushion-certify-results' (a file of `cushion certify`) or '%s' "
                               "(its time series), got '%.60s'",
                               CU_SERIES_FORMAT, t ? t : cu_jv_describe(f));
        const cu_jval *fv = cu_jv_get(v, "format_version");
        if (!cu_jv_is_number(fv) || cu_jv_number(fv) != 1.0)
        {
            char got[64];
            if (cu_jv_is_number(fv))
                snprintf(got, sizeof got, "%.6g", cu_jv_number(fv));
            else
                snprintf(got, sizeof got, "%s", fv ? cu_jv_describe(fv) : "none");
            return cu_jv_error(s->doc, fv ? fv : f, "format_version", err,
                               "expected format_version 1 (the version this program reads), got %s", got);
        }
        return CU_OK;
    }
    const cu_jval *k = cu_jv_get(v, "kind");
    if (k) {
        const char *t = cu_jv_string(k);
        if (!t || strcmp(t, "cushion-validation"))
            return cu_jv_error(s->doc, k, "kind", err,
                               "expected the kind 'cushion-validation' (a file of `cushion calibrate`), got '%.60s'",
                               t ? t : cu_jv_describe(k));
        return CU_OK;
    }
    static const char *const MARKS[] = {"adaptation", "maps", "areas", "sensitivity", "verification", "validation",
                                        "calibration", NULL};
    for (const char *const *m = MARKS; *m; m++)
        if (cu_jv_is(cu_jv_get(v, *m), CU_JOBJECT) || cu_jv_is(cu_jv_get(v, *m), CU_JARRAY))
            return CU_OK;
    if (cu_jv_get(v, "runs") && cu_jv_get(v, "reference"))
        return CU_OK;
    /* `cushion simulate --json`: one scene's figures */
    if (cu_jv_is(cu_jv_get(v, "scene"), CU_JSTRING) && cu_jv_is_number(cu_jv_get(v, "peak_accel_g")))
        return CU_OK;
    return cu_jv_error(s->doc, v, NULL, err,
                       "not a file of cushion: expected certification results (\"format\": "
                       "\"cushion-certify-results\") or the JSON of simulate, convergence, adapt, verify or "
                       "calibrate");
}

/* What a companion file is, from its keys (for the list of inputs). */
static void name_role(cu_rp_source *s)
{
    const cu_jval *v = s->root;
    const char *fmt = cu_jv_string(cu_jv_get(v, "format"));
    if (fmt && !strcmp(fmt, "cushion-series"))
        snprintf(s->role, sizeof s->role, "time series");
    else if (cu_jv_get(v, "runs") && cu_jv_get(v, "reference"))
        snprintf(s->role, sizeof s->role, "convergence study");
    else if (cu_jv_get(v, "adaptation") || cu_jv_get(v, "maps") || cu_jv_get(v, "areas"))
        snprintf(s->role, sizeof s->role, "adaptation results");
    else if (cu_jv_get(v, "sensitivity"))
        snprintf(s->role, sizeof s->role, "sensitivity studies");
    else if (cu_jv_get(v, "verification"))
        snprintf(s->role, sizeof s->role, "verification");
    else if (cu_jv_get(v, "validation") || cu_jv_get(v, "calibration"))
        snprintf(s->role, sizeof s->role, "validation");
}

/* ---- template --------------------------------------------------------------------------- */

static const char *const TOP_KEYS[] = {"template", "document", "sections", NULL};
static const char *const TEMPLATE_KEYS[] = {"name", "kind", "description", NULL};
static const char *const DOC_KEYS[] = {"title", "subject", "author", "keywords", "date", "number_headings",
                                       "contents", "header", NULL};
static const char *const KINDS[] = {"dossier", "placard", NULL};

static const section_def *find_section(const char *id)
{
    for (int i = 0; i < N_SECTIONS; i++)
        if (strcmp(SECTIONS[i].id, id) == 0)
            return &SECTIONS[i];
    return NULL;
}

static cu_status section_id(const cu_ynode *item, char *id, size_t size, cu_error *err)
{
    cu_status st;
    if (cu_ynode_kind(item) == CU_YSCALAR)
        st = cu_ynode_string(item, id, size, err);
    else if (cu_ynode_kind(item) == CU_YMAPPING)
        st = cu_ymap_string(item, "id", CU_REQUIRED, id, size, err);
    else
        return cu_ynode_error(item, err, "expected a section id or a mapping with 'id'");
    if (st)
        return st;
    if (!find_section(id)) {
        char list[512] = "";
        for (int i = 0; i < N_SECTIONS; i++) {
            strncat(list, SECTIONS[i].id, sizeof list - strlen(list) - 1);
            if (i + 1 < N_SECTIONS)
                strncat(list, ", ", sizeof list - strlen(list) - 1);
        }
        cu_ynode at = cu_ynode_kind(item) == CU_YMAPPING ? cu_ymap_find(item, "id") : *item;
        return cu_ynode_error(&at, err, "unknown section '%s' (sections: %s)", id, list);
    }
    return CU_OK;
}

static cu_status check_template(cu_rp *r, int *placard, cu_error *err)
{
    cu_ynode *t = &r->troot;
    cu_status st;
    if ((st = cu_ynode_expect(t, CU_YMAPPING, err)) || (st = cu_ymap_check_keys(t, TOP_KEYS, err)))
        return st;
    cu_ynode tm = cu_ymap_find(t, "template"), dm = cu_ymap_find(t, "document");
    if ((st = cu_ymap_check_keys(&tm, TEMPLATE_KEYS, err)) || (st = cu_ymap_check_keys(&dm, DOC_KEYS, err)))
        return st;
    int kind = 0;
    if ((st = cu_ymap_enum(&tm, "kind", CU_OPTIONAL, KINDS, &kind, err)))
        return st;
    *placard = kind == 1;
    int b;
    if ((st = cu_ymap_bool(&dm, "number_headings", CU_OPTIONAL, &b, err)) ||
        (st = cu_ymap_bool(&dm, "contents", CU_OPTIONAL, &b, err)))
        return st;
    cu_ynode secs;
    if ((st = cu_ymap_get(t, "sections", CU_REQUIRED, &secs, err)) ||
        (st = cu_ynode_expect(&secs, CU_YSEQUENCE, err)))
        return st;
    if (cu_yseq_size(&secs) == 0)
        return cu_ynode_error(&secs, err, "a template needs at least one section");
    int seen[N_SECTIONS] = {0};
    for (size_t i = 0; i < cu_yseq_size(&secs); i++) {
        cu_ynode it = cu_yseq_item(&secs, i);
        char id[64];
        if ((st = section_id(&it, id, sizeof id, err)))
            return st;
        const section_def *def = find_section(id);
        int k = (int)(def - SECTIONS);
        if (seen[k])
            return cu_ynode_error(&it, err, "section '%s' appears twice", id);
        seen[k] = 1;
        if (!strcmp(id, "cover") && i != 0)
            return cu_ynode_error(&it, err, "the cover must be the first section");
        if ((strcmp(id, "placard") == 0) != (*placard != 0))
            return cu_ynode_error(&it, err, *placard ? "a placard template has only the section 'placard'"
                                                     : "section 'placard' needs template.kind: placard");
        if (cu_ynode_kind(&it) == CU_YMAPPING) {
            const char *allowed[16];
            int n = 0;
            allowed[n++] = "id";
            allowed[n++] = "title";
            for (const char *const *o = def->opts; *o && n < 15; o++)
                allowed[n++] = *o;
            allowed[n] = NULL;
            if ((st = cu_ymap_check_keys(&it, allowed, err)))
                return st;
        }
    }
    return CU_OK;
}

/* ---- dates ------------------------------------------------------------------------------ */

/* The date of the document: caller, template, results (case.date, date); "now" = the clock. */
static cu_status resolve_date(cu_rp *r, const char *given, cu_error *err)
{
    cu_ynode dm = cu_ymap_find(&r->troot, "document");
    cu_ynode dn = cu_ymap_find(&dm, "date");
    const char *d = given;
    if (!d && cu_ynode_present(&dn))
        d = cu_ynode_text(&dn);
    if (!d)
        d = cu_rp_text(r, "case.date");
    if (!d)
        d = cu_rp_text(r, "date");
    r->date[0] = r->date_text[0] = '\0';
    if (!d) {
        /* no date anywhere: a fixed one keeps the file reproducible, and the cover says so */
        snprintf(r->date, sizeof r->date, "2000-01-01");
        snprintf(r->date_text, sizeof r->date_text, "not stated in the inputs");
        return CU_OK;
    }
    if (!strcmp(d, "now")) {
        time_t now = time(NULL);
        struct tm tmv;
        gmtime_r(&now, &tmv);
        strftime(r->date, sizeof r->date, "%Y-%m-%dT%H:%M:%SZ", &tmv);
        snprintf(r->date_text, sizeof r->date_text, "%.10s (clock time of the run)", r->date);
        return CU_OK;
    }
    /* checked here, where it is known whose date it is: the command line's, the template's or
     * the results' (pdfdoc would refuse it later without knowing) */
    cu_pdfdoc *probe = NULL;
    cu_pdfdoc_meta pm;
    memset(&pm, 0, sizeof pm);
    pm.date = d;
    cu_error e;
    cu_error_clear(&e);
    int bad = strlen(d) >= sizeof r->date || cu_pdfdoc_new(&pm, &probe, &e) != CU_OK;
    cu_pdfdoc_free(probe);
    if (bad) {
        char why[CU_ERR_TEXT];
        if (strlen(d) >= sizeof r->date)
            snprintf(why, sizeof why, "date '%.60s...' is too long", d);
        else
            snprintf(why, sizeof why, "%s", e.message);
        if (given)
            return cu_error_set(err, CU_EINPUT, "", 0, 0, "--date", "%s (given on the command line)", why);
        if (cu_ynode_present(&dn))
            return cu_ynode_error(&dn, err, "%s", why);
        const cu_jval *jv = cu_jv_path(r->R, "case.date");
        if (!jv)
            jv = cu_jv_get(r->R, "date");
        return cu_jv_error(r->src[0].doc, jv, jv == cu_jv_get(r->R, "date") ? "date" : "case.date", err, "%s", why);
    }
    snprintf(r->date, sizeof r->date, "%s", d);
    snprintf(r->date_text, sizeof r->date_text, "%.10s", d);
    return CU_OK;
}

/* ---- the report ------------------------------------------------------------------------- */

static void rp_free(cu_rp *r)
{
    cu_pdfdoc_free(r->doc);
    for (size_t i = r->nowned; i-- > 0;)
        r->owned[i].free_fn(r->owned[i].p);
    free(r->owned);
    for (int i = 0; i < r->nsrc; i++)
        cu_jdoc_free(r->src[i].doc);
    cu_yaml_free(r->tpl);
    free(r->scenes);
    free(r);
}

static const char *doc_text(cu_rp *r, const char *key, const char *dflt)
{
    cu_ynode dm = cu_ymap_find(&r->troot, "document");
    return cu_rp_opt_text(&dm, key, dflt);
}

static cu_status load_inputs(cu_rp *r, const char *results_json, const cu_report_opts *o, int *placard,
                             cu_error *err)
{
    cu_status st = add_source(r, results_json, "results", err);
    if (st)
        return st;
    r->R = r->src[0].root;
    for (int i = 0; i < o->n_with && i < CU_REPORT_MAX_WITH && o->with[i]; i++) {
        if ((st = add_source(r, o->with[i], "companion", err)))
            return st;
        name_role(&r->src[r->nsrc - 1]);
    }
    if (!o->no_discover) {
        char dir[CU_ERR_PATH];
        dir_of(results_json, dir, sizeof dir);
        for (const char *const *c = COMPANIONS; *c; c++) {
            char p[CU_ERR_PATH + 64];
            snprintf(p, sizeof p, "%s/%s", dir, *c);
            if (file_exists(p) && strcmp(p, results_json) != 0) {
                if ((st = add_source(r, p, "companion", err)))
                    return st;
                name_role(&r->src[r->nsrc - 1]);
            }
        }
    }
    char tpath[CU_ERR_PATH];
    if (o->template_path)
        snprintf(tpath, sizeof tpath, "%s", o->template_path);
    else if ((st = cu_report_find_template("manufacturer-dossier", tpath, sizeof tpath, err)))
        return st;
    snprintf(r->tpl_path, sizeof r->tpl_path, "%s", tpath);
    if ((st = cu_yaml_load(tpath, NULL, &r->tpl, err)) || (st = cu_sha256_file(tpath, r->tpl_sha, err)))
        return st;
    r->troot = cu_yaml_root(r->tpl);
    if ((st = check_template(r, placard, err)))
        return st;
    return cu_rp_read_scenes(r, err);
}

cu_status cu_report_write_opts(const char *results_json, const cu_report_opts *opts, cu_report_info *info,
                               cu_error *err)
{
    cu_report_opts none;
    memset(&none, 0, sizeof none);
    const cu_report_opts *o = opts ? opts : &none;
    if (info)
        memset(info, 0, sizeof *info);
    cu_rp *r = calloc(1, sizeof *r);
    if (!r)
        return nomem(err);
    r->png_dir = o->png_dir;
    int placard = 0;
    cu_status st = load_inputs(r, results_json, o, &placard, err);
    if (!st)
        st = resolve_date(r, o->date, err);
    if (st) {
        rp_free(r);
        return st;
    }

    const char *cushion = cu_rp_cushion_name(r);
    if (!cushion)
        cushion = cu_rp_text(r, "scene");
    snprintf(r->cushion, sizeof r->cushion, "%s", cushion ? cushion : "");
    const char *title = doc_text(r, "title", placard ? "Vent settings" : "Compliance dossier");
    snprintf(r->title, sizeof r->title, "%s", title);
    char full_title[2 * CU_RP_NAME + 8];
    if (r->cushion[0])
        snprintf(full_title, sizeof full_title, "%s \xe2\x80\x94 %s", title, r->cushion);
    else
        snprintf(full_title, sizeof full_title, "%s", title);
    const char *manufacturer = cu_rp_manufacturer(r);
    char footer[160];
    snprintf(footer, sizeof footer, "cushion %s \xc2\xb7 results SHA-256 %.12s", CU_VERSION, r->src[0].sha256);
    cu_pdfdoc_meta meta = {
        .title = full_title,
        .author = doc_text(r, "author", manufacturer && *manufacturer ? manufacturer : "cushion " CU_VERSION),
        .subject = doc_text(r, "subject", "Safety certification of a pneumatic rescue cushion"),
        .keywords = doc_text(r, "keywords", "rescue cushion, jumping cushion, certification, DIN 14151-3"),
        .date = r->date[0] ? r->date : NULL,
        .header_left = full_title,
        .header_right = r->date[0] && strcmp(r->date_text, "not stated in the inputs") ? r->date_text : "",
        .footer_left = footer,
        .number_headings = 0,
        .cover = 0,
    };
    cu_ynode dm = cu_ymap_find(&r->troot, "document");
    int numbered = !placard, contents = !placard;
    cu_ymap_bool(&dm, "number_headings", CU_OPTIONAL, &numbered, err);
    cu_ymap_bool(&dm, "contents", CU_OPTIONAL, &contents, err);
    meta.number_headings = numbered;
    cu_ynode secs = cu_ymap_find(&r->troot, "sections");
    cu_ynode first = cu_yseq_item(&secs, 0);
    char id0[64] = "";
    section_id(&first, id0, sizeof id0, err);
    meta.cover = !strcmp(id0, "cover");
    st = cu_pdfdoc_new(&meta, &r->doc, err);
    if (st) {
        /* the date is the only thing pdfdoc can refuse here: point at where it came from */
        if (st == CU_EINPUT && !err->file[0])
            snprintf(err->file, sizeof err->file, "%s", r->tpl_path);
        rp_free(r);
        return st;
    }

    char omitted[512] = "";
    for (size_t i = 0; i < cu_yseq_size(&secs) && st == CU_OK; i++) {
        cu_ynode it = cu_yseq_item(&secs, i);
        char id[64];
        if ((st = section_id(&it, id, sizeof id, err)))
            break;
        const section_def *def = find_section(id);
        const char *stitle = cu_rp_opt_text(&it, "title", def->title);
        int present = 0;
        st = def->fn(r, &it, stitle, &present, err);
        if (st)
            break;
        if (present) {
            r->sections++;
            if (!strcmp(id, "cover") && contents) {
                st = cu_pdfdoc_contents(r->doc, err);
                if (!st)
                    st = cu_pdfdoc_page_break(r->doc, err);
            }
        } else {
            if (omitted[0])
                strncat(omitted, ",", sizeof omitted - strlen(omitted) - 1);
            strncat(omitted, id, sizeof omitted - strlen(omitted) - 1);
        }
    }
    if (!st && r->sections == 0)
        st = cu_error_set(err, CU_EINPUT, results_json, 0, 0, NULL,
                          "the results hold the data of none of the template's sections (%s)", omitted);
    char out[CU_ERR_PATH];
    if (o->out_pdf)
        snprintf(out, sizeof out, "%s", o->out_pdf);
    else if (o->out_dir)
        snprintf(out, sizeof out, "%s/%s", o->out_dir, placard ? "placard.pdf" : "dossier.pdf");
    else
        cu_report_default_out(results_json, placard ? "placard.pdf" : "dossier.pdf", out, sizeof out);
    int pages = 0;
    if (!st)
        st = cu_pdfdoc_write(r->doc, out, &pages, err);
    if (!st && placard && pages != 1)
        st = cu_error_set(err, CU_EINTERNAL, out, 0, 0, NULL, "the placard took %d pages instead of one", pages);
    if (!st && info) {
        snprintf(info->pdf, sizeof info->pdf, "%s", out);
        info->pages = pages;
        info->sections = r->sections;
        info->figures = r->figures;
        info->tables = r->tables;
        info->pngs = r->pngs;
        snprintf(info->omitted, sizeof info->omitted, "%s", omitted);
        /* where the layout put the scenes: the page budget the tests hold it to */
        info->scenes_laid_out = 0;
        info->scene_first_page = info->scene_last_page = info->scene_max_pages = 0;
        for (int i = 0; i < r->nscenes; i++) {
            int first, last;
            if (r->scenes[i].mark1 <= r->scenes[i].mark0 ||
                !cu_pdfdoc_pages_of(r->doc, r->scenes[i].mark0, r->scenes[i].mark1, &first, &last))
                continue;
            if (!info->scenes_laid_out++ || first < info->scene_first_page)
                info->scene_first_page = first;
            if (last > info->scene_last_page)
                info->scene_last_page = last;
            if (last - first + 1 > info->scene_max_pages)
                info->scene_max_pages = last - first + 1;
        }
    }
    rp_free(r);
    return st;
}

cu_status cu_report_write(const char *results_json, const char *template_path, const char *out_pdf,
                          const char *png_dir, cu_error *err)
{
    cu_report_opts o;
    memset(&o, 0, sizeof o);
    o.template_path = template_path;
    o.out_pdf = out_pdf;
    o.png_dir = png_dir;
    return cu_report_write_opts(results_json, &o, NULL, err);
}
