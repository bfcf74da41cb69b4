/* droptest.c -- validation cases, measured drop-test records and the model's side (droptest.h,
 * docs/validation.md). */
#include "droptest.h"

#include <errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config_load.h"
#include "csv.h"
#include "fsutil.h"
#include "units.h"

#define TRY(expr)                                                                                   \
    do {                                                                                            \
        cu_status try_st_ = (expr);                                                                 \
        if (try_st_ != CU_OK)                                                                       \
            return try_st_;                                                                         \
    } while (0)

#define PI 3.14159265358979323846

/* Sampling steps may deviate this much from the record's step (time stamps rounded when the
 * file was written); a step longer than GAP_FACTOR steps is a gap. */
#define STEP_REL_TOL 0.01
#define GAP_FACTOR 1.5
/* Fewest samples a baseline and a comparison window must have. */
#define MIN_BASELINE_SAMPLES 10
#define MIN_WINDOW_SAMPLES 20
/* The model is simulated this far beyond the end of the window, so that the zero-phase filter
 * sees model output, not the held last value, wherever it reaches into the window. */
#define SIM_MARGIN_S 0.05

/* ---- small helpers ------------------------------------------------------------------------ */

static void file_stem(const char *path, char *out, size_t size)
{
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    size_t n = strlen(b);
    const char *dot = strrchr(b, '.');
    if (dot && dot != b)
        n = (size_t)(dot - b);
    snprintf(out, size, "%.*s", (int)(n ? n : 10), n ? b : "validation");
}

static void where_of(const cu_ynode *n, cu_dt_where *w)
{
    w->line = n->line;
    w->column = n->column;
    snprintf(w->field, sizeof w->field, "%s", n->path);
}

static cu_status optional_map(const cu_ynode *parent, const char *key, cu_ynode *out, cu_error *err)
{
    TRY(cu_ymap_get(parent, key, CU_OPTIONAL, out, err));
    if (cu_ynode_present(out))
        TRY(cu_ynode_expect(out, CU_YMAPPING, err));
    return CU_OK;
}

int cu_dt_channel_count(const cu_validation *vc) { return 2 + vc->cushion.n_chambers; }

const char *cu_dt_channel_name(const cu_validation *vc, int ch, char *buf, size_t size)
{
    if (ch == CU_DT_GROUND_FORCE)
        snprintf(buf, size, "ground_force");
    else if (ch == CU_DT_ACCEL)
        snprintf(buf, size, "acceleration");
    else
        snprintf(buf, size, "pressure_%s", vc->cushion.chamber[ch - CU_DT_PRESSURE].name);
    return buf;
}

const char *cu_dt_channel_unit(int ch)
{
    return ch == CU_DT_GROUND_FORCE ? "N" : ch == CU_DT_ACCEL ? "m/s^2" : "Pa";
}

static cu_dim channel_dim(int ch)
{
    return ch == CU_DT_GROUND_FORCE ? CU_DIM_FORCE : ch == CU_DT_ACCEL ? CU_DIM_ACCEL : CU_DIM_PRESSURE;
}

static const char *channel_what(int ch)
{
    return ch == CU_DT_GROUND_FORCE ? "the ground reaction force" : ch == CU_DT_ACCEL ? "the impactor's acceleration"
                                                                                      : "a chamber pressure";
}

cu_status cu_dt_unit_factor(int ch, const char *unit, double *factor, const char *file, int line, int column,
                            cu_error *err)
{
    if (ch == CU_DT_ACCEL && (!strcmp(unit, "g") || !strcmp(unit, "G") || !strcmp(unit, "g_n"))) {
        *factor = CU_DT_G_STANDARD;
        return CU_OK;
    }
    char text[96], msg[CU_ERR_TEXT];
    snprintf(text, sizeof text, "1 %s", unit);
    double v;
    cu_dim d;
    if (cu_units_parse_any(text, &v, &d, msg, sizeof msg) != CU_OK)
        return cu_error_set(err, CU_EINPUT, file, line, column, NULL, "unit '%s' not understood: %s", unit, msg);
    cu_dim want = channel_dim(ch);
    if (!cu_dim_equal(d, want)) {
        char got[96], exp[96];
        cu_dim_describe(d, got, sizeof got);
        cu_dim_describe(want, exp, sizeof exp);
        return cu_error_set(err, CU_EINPUT, file, line, column, NULL,
                            "unit '%s' is %s; %s needs %s%s", unit, got, channel_what(ch), exp,
                            ch == CU_DT_ACCEL ? " or g" : "");
    }
    if (!(v > 0.0) || !isfinite(v))
        return cu_error_set(err, CU_EINPUT, file, line, column, NULL, "unit '%s' has no positive size", unit);
    *factor = v;
    return CU_OK;
}

/* ---- the case file ------------------------------------------------------------------------ */

/* A length written as a fraction of the pulse ("10 %", 0.1) or as a time ("5 ms"). */
static cu_status span_from_node(const cu_ynode *n, cu_dt_span *s, cu_error *err)
{
    const char *t = cu_ynode_text(n);
    if (!t)
        return cu_ynode_error(n, err, "expected a fraction of the pulse duration (e.g. 10 %%) or a time (e.g. 5 ms)");
    char msg[CU_ERR_TEXT];
    double v;
    cu_dim d;
    if (cu_units_parse_any(t, &v, &d, msg, sizeof msg) != CU_OK)
        return cu_ynode_error(n, err, "%s", msg);
    if (cu_dim_equal(d, CU_DIM_NONE))
        s->is_fraction = 1;
    else if (cu_dim_equal(d, CU_DIM_TIME))
        s->is_fraction = 0;
    else
        return cu_ynode_error(n, err, "expected a fraction of the pulse duration (e.g. 10 %%) or a time (e.g. 5 ms), got '%s'", t);
    if (!(v >= 0.0))
        return cu_ynode_error(n, err, "expected a length >= 0, got '%s'", t);
    s->value = v;
    return CU_OK;
}

/* `columns:` mapping: ground_force, acceleration, pressure {chamber: column}.  Fills only what
 * is present (a test's mapping overrides the case's key by key). */
static cu_status columns_from_node(const cu_ynode *map, const cu_cushion *c, char col[][CU_NAME_MAX],
                                   cu_dt_where *where, cu_error *err)
{
    static const char *const keys[] = {"ground_force", "acceleration", "pressure", NULL};
    if (!cu_ynode_present(map))
        return CU_OK;
    TRY(cu_ynode_expect(map, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(map, keys, err));
    for (int ch = 0; ch < 2; ch++) {
        cu_ynode n = cu_ymap_find(map, keys[ch]);
        if (!cu_ynode_present(&n))
            continue;
        TRY(cu_ynode_string(&n, col[ch], CU_NAME_MAX, err));
        if (!col[ch][0])
            return cu_ynode_error(&n, err, "expected a column name, got an empty text");
        where_of(&n, &where[ch]);
    }
    cu_ynode p;
    TRY(optional_map(map, "pressure", &p, err));
    for (size_t k = 0; k < cu_ymap_size(&p); k++) {
        cu_ynode key = cu_ymap_key(&p, k), val = cu_ymap_value(&p, k);
        const char *chname = cu_ynode_text(&key);
        int found = -1;
        for (int i = 0; i < c->n_chambers; i++)
            if (chname && !strcmp(chname, c->chamber[i].name))
                found = i;
        if (found < 0) {
            char list[512] = "";
            size_t m = 0;
            for (int i = 0; i < c->n_chambers && m < sizeof list; i++)
                m += (size_t)snprintf(list + m, sizeof list - m, "%s'%s'", i ? ", " : "", c->chamber[i].name);
            return cu_ynode_error(&key, err, "expected a chamber of the cushion (%s), got '%s'", list,
                                  chname ? chname : "?");
        }
        if (!cu_ynode_present(&val))
            continue;
        int ch = CU_DT_PRESSURE + found;
        TRY(cu_ynode_string(&val, col[ch], CU_NAME_MAX, err));
        if (!col[ch][0])
            return cu_ynode_error(&val, err, "expected a column name, got an empty text");
        where_of(&val, &where[ch]);
    }
    return CU_OK;
}

/* `units:` mapping: ground_force, acceleration, pressure (one unit for every chamber). */
static cu_status units_from_node(const cu_ynode *map, int n_ch, char unit[][64], cu_error *err)
{
    static const char *const keys[] = {"ground_force", "acceleration", "pressure", NULL};
    if (!cu_ynode_present(map))
        return CU_OK;
    TRY(cu_ynode_expect(map, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(map, keys, err));
    for (int k = 0; k < 3; k++) {
        cu_ynode n = cu_ymap_find(map, keys[k]);
        if (!cu_ynode_present(&n))
            continue;
        char u[64];
        TRY(cu_ynode_string(&n, u, sizeof u, err));
        int ch = k < 2 ? k : CU_DT_PRESSURE;
        double f;
        cu_error tmp;
        if (cu_dt_unit_factor(ch, u, &f, NULL, 0, 0, &tmp) != CU_OK)
            return cu_ynode_error(&n, err, "%s", tmp.message);
        if (k < 2)
            snprintf(unit[k], 64, "%s", u);
        else
            for (int i = 0; i < n_ch; i++)
                snprintf(unit[CU_DT_PRESSURE + i], 64, "%s", u);
    }
    return CU_OK;
}

static cu_status vents_from_node(const cu_ynode *test, const cu_cushion *c, cu_droptest *t, cu_error *err)
{
    return cu_vent_setting_from_node(test, c, &t->vent_area_m2, &t->vent_opening, err);
}

static cu_status test_from_node(const cu_ynode *n, const cu_validation *vc, char case_col[][CU_NAME_MAX],
                                const cu_dt_where *case_where, char case_unit[][64], cu_droptest *t,
                                cu_error *err)
{
    static const char *const keys[] = {"name",  "data",     "impactor", "impact_velocity", "vents",
                                       "position", "columns", "units",  NULL};
    TRY(cu_ynode_expect(n, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(n, keys, err));
    where_of(n, &t->where);
    cu_ynode data;
    TRY(cu_ymap_get(n, "data", CU_REQUIRED, &data, err));
    TRY(cu_ynode_string(&data, t->data_rel, sizeof t->data_rel, err));
    if (!t->data_rel[0])
        return cu_ynode_error(&data, err, "expected the name of a CSV file, got an empty text");
    if (cu_yaml_resolve_path(vc->path, t->data_rel, t->data_path, sizeof t->data_path))
        return cu_ynode_error(&data, err, "the data file path is too long");
    file_stem(t->data_rel, t->name, sizeof t->name);
    TRY(cu_ymap_string(n, "name", CU_OPTIONAL, t->name, sizeof t->name, err));
    if (!t->name[0]) {
        cu_ynode nn = cu_ymap_find(n, "name");
        return cu_ynode_error(&nn, err, "expected a non-empty name");
    }
    cu_ynode imp;
    TRY(cu_ymap_get(n, "impactor", CU_REQUIRED, &imp, err));
    TRY(cu_impactor_from_node(&imp, &t->impactor, err));
    TRY(cu_ymap_quantity(n, "impact_velocity", CU_REQUIRED, CU_DIM_VELOCITY, CU_POSITIVE, &t->impact_velocity_m_s,
                         err));
    TRY(vents_from_node(n, &vc->cushion, t, err));
    cu_ynode pn;
    cu_position pos;
    TRY(cu_ymap_get(n, "position", CU_OPTIONAL, &pn, err));
    TRY(cu_position_from_node(&pn, &pos, err));
    if (cu_position_resolve(&pos, &vc->cushion, &t->pos_x_m, &t->pos_y_m))
        return cu_ynode_error(&pn, err, "expected a point on the landing area (|x| <= %.6g m, |y| <= %.6g m)",
                              0.5 * vc->cushion.width_m, 0.5 * vc->cushion.length_m);
    memcpy(t->col, case_col, sizeof t->col);
    memcpy(t->col_where, case_where, sizeof t->col_where);
    memcpy(t->unit, case_unit, sizeof t->unit);
    cu_ynode cols, units;
    TRY(cu_ymap_get(n, "columns", CU_OPTIONAL, &cols, err));
    TRY(columns_from_node(&cols, &vc->cushion, t->col, t->col_where, err));
    TRY(cu_ymap_get(n, "units", CU_OPTIONAL, &units, err));
    TRY(units_from_node(&units, vc->cushion.n_chambers, t->unit, err));
    if (!t->col[vc->fit_channel][0])
        return cu_ynode_error(n, err, "test '%s' names no column for %s, which the fit uses (columns.%s)", t->name,
                              channel_what(vc->fit_channel),
                              vc->fit_channel == CU_DT_GROUND_FORCE ? "ground_force" : "acceleration");
    return CU_OK;
}

static cu_status validation_from_node(const cu_ynode *node, cu_validation *vc, cu_error *err)
{
    static const char *const keys[] = {"name",      "cushion",     "ambient", "solver", "filter",  "baseline",
                                       "onset",     "pulse_end",   "window",  "fit_channel", "weighting",
                                       "columns",   "units",       "tests",   NULL};
    static const char *const filter_keys[] = {"cfc", "padding", "pad_length", NULL};
    static const char *const onset_keys[] = {"threshold", "noise_factor", "refine", NULL};
    static const char *const window_keys[] = {"before", "after", NULL};
    static const char *const fit_names[] = {"ground_force", "acceleration", NULL};
    static const char *const weight_names[] = {"peak", "none", NULL};

    TRY(cu_ynode_expect(node, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(node, keys, err));
    file_stem(vc->path, vc->name, sizeof vc->name);
    TRY(cu_ymap_string(node, "name", CU_OPTIONAL, vc->name, sizeof vc->name, err));

    cu_ynode cn;
    cu_ambient_default(&vc->ambient);
    TRY(cu_ymap_get(node, "cushion", CU_REQUIRED, &cn, err));
    if (cu_ynode_kind(&cn) == CU_YSCALAR)
        snprintf(vc->cushion_rel, sizeof vc->cushion_rel, "%s", cu_ynode_text(&cn));
    TRY(cu_cushion_ref_from_node(&cn, NULL, &vc->cushion, &vc->ambient, vc->cushion_path, sizeof vc->cushion_path,
                                 err));
    cu_ynode amb, solver;
    TRY(cu_ymap_get(node, "ambient", CU_OPTIONAL, &amb, err));
    TRY(cu_ambient_from_node(&amb, &vc->ambient, err));
    cu_solver_default(&vc->solver);
    TRY(cu_ymap_get(node, "solver", CU_OPTIONAL, &solver, err));
    TRY(cu_solver_from_node(&solver, &vc->solver, err));
    /* the calibration's runs have no check run, so nothing would see what a step cap widened at a
     * loose tolerance costs (solver.h): they keep the unwidened cap */
    vc->solver.max_step_auto = 0;

    /* filter */
    vc->cfc = 60.0;
    vc->padding = cu_cfc_padding_default();
    cu_ynode filter;
    TRY(optional_map(node, "filter", &filter, err));
    TRY(cu_ymap_check_keys(&filter, filter_keys, err));
    cu_ynode cfc = cu_ymap_find(&filter, "cfc");
    if (cu_ynode_present(&cfc)) {
        const char *t = cu_ynode_text(&cfc);
        if (t && !strcmp(t, "none"))
            vc->cfc = 0.0;
        else
            TRY(cu_ynode_number(&cfc, CU_POSITIVE, &vc->cfc, err));
    }
    cu_ynode pad = cu_ymap_find(&filter, "padding");
    if (cu_ynode_present(&pad)) {
        static const char *const pads[] = {"none", "mirror", "odd", "constant", NULL};
        int k;
        TRY(cu_ynode_enum(&pad, pads, &k, err));
        TRY(cu_cfc_pad_from_name(pads[k], &vc->padding.kind, err));
    }
    TRY(cu_ymap_quantity(&filter, "pad_length", CU_OPTIONAL, CU_DIM_TIME, CU_NONNEG, &vc->padding.length_s, err));

    vc->baseline_s = 0.020;
    TRY(cu_ymap_quantity(node, "baseline", CU_OPTIONAL, CU_DIM_TIME, CU_NONNEG, &vc->baseline_s, err));

    cu_ynode onset;
    TRY(optional_map(node, "onset", &onset, err));
    TRY(cu_ymap_check_keys(&onset, onset_keys, err));
    vc->onset_fraction = 0.05;
    vc->onset_noise_factor = 5.0;
    TRY(cu_ymap_number(&onset, "threshold", CU_OPTIONAL, CU_RANGE(0.0, 0.5, CU_MIN_EXCL), &vc->onset_fraction, err));
    TRY(cu_ymap_number(&onset, "noise_factor", CU_OPTIONAL, CU_NONNEG, &vc->onset_noise_factor, err));
    vc->onset_refine_s = 0.005;
    TRY(cu_ymap_quantity(&onset, "refine", CU_OPTIONAL, CU_DIM_TIME, CU_RANGE(0.0, 0.1, 0), &vc->onset_refine_s, err));
    vc->end_fraction = 0.05;
    TRY(cu_ymap_number(node, "pulse_end", CU_OPTIONAL, CU_RANGE(0.0, 0.9, 0), &vc->end_fraction, err));

    cu_ynode window;
    TRY(optional_map(node, "window", &window, err));
    TRY(cu_ymap_check_keys(&window, window_keys, err));
    vc->before = (cu_dt_span){1, 0.10};
    vc->after = (cu_dt_span){1, 0.25};
    cu_ynode wb = cu_ymap_find(&window, "before"), wa = cu_ymap_find(&window, "after");
    if (cu_ynode_present(&wb))
        TRY(span_from_node(&wb, &vc->before, err));
    if (cu_ynode_present(&wa))
        TRY(span_from_node(&wa, &vc->after, err));

    int k = 0;
    TRY(cu_ymap_enum(node, "fit_channel", CU_OPTIONAL, fit_names, &k, err));
    vc->fit_channel = k == 0 ? CU_DT_GROUND_FORCE : CU_DT_ACCEL;
    k = 0;
    TRY(cu_ymap_enum(node, "weighting", CU_OPTIONAL, weight_names, &k, err));
    vc->weighting = (cu_dt_weighting)k;

    char case_col[CU_DT_MAX_CH][CU_NAME_MAX];
    char case_unit[CU_DT_MAX_CH][64];
    cu_dt_where case_where[CU_DT_MAX_CH];
    memset(case_col, 0, sizeof case_col);
    memset(case_unit, 0, sizeof case_unit);
    memset(case_where, 0, sizeof case_where);
    cu_ynode cols, units;
    TRY(cu_ymap_get(node, "columns", CU_OPTIONAL, &cols, err));
    TRY(columns_from_node(&cols, &vc->cushion, case_col, case_where, err));
    TRY(cu_ymap_get(node, "units", CU_OPTIONAL, &units, err));
    TRY(units_from_node(&units, vc->cushion.n_chambers, case_unit, err));

    cu_ynode tests;
    TRY(cu_ymap_get(node, "tests", CU_REQUIRED, &tests, err));
    TRY(cu_ynode_expect(&tests, CU_YSEQUENCE, err));
    size_t nt = cu_yseq_size(&tests);
    if (!nt)
        return cu_ynode_error(&tests, err, "expected a list of at least one drop test, got an empty list");
    vc->test = calloc(nt, sizeof *vc->test);
    if (!vc->test)
        return cu_error_set(err, CU_ENOMEM, vc->path, 0, 0, NULL, "out of memory");
    vc->n_tests = nt;
    for (size_t i = 0; i < nt; i++) {
        cu_ynode it = cu_yseq_item(&tests, i);
        TRY(test_from_node(&it, vc, case_col, case_where, case_unit, &vc->test[i], err));
        for (size_t j = 0; j < i; j++)
            if (!strcmp(vc->test[j].name, vc->test[i].name)) {
                cu_ynode nn = cu_ymap_find(&it, "name");
                return cu_ynode_error(cu_ynode_present(&nn) ? &nn : &it, err,
                                      "test name '%s' is used twice (also tests[%zu]); names must be unique",
                                      vc->test[i].name, j);
            }
    }
    return CU_OK;
}

cu_status cu_validation_load(const char *path, cu_validation *vc, cu_error *err)
{
    static const char *const keys[] = {"validation", NULL};
    cu_error_clear(err);
    memset(vc, 0, sizeof *vc);
    snprintf(vc->path, sizeof vc->path, "%s", path);
    cu_ydoc *doc;
    TRY(cu_yaml_load(path, NULL, &doc, err));
    cu_ynode root = cu_yaml_root(doc), vn;
    cu_status st = cu_ynode_expect(&root, CU_YMAPPING, err);
    if (!st)
        st = cu_ymap_check_keys(&root, keys, err);
    if (!st)
        st = cu_ymap_get(&root, "validation", CU_REQUIRED, &vn, err);
    if (!st)
        st = validation_from_node(&vn, vc, err);
    cu_yaml_free(doc);
    if (st)
        cu_validation_free(vc);
    return st;
}

void cu_validation_free(cu_validation *vc)
{
    if (!vc)
        return;
    free(vc->test);
    vc->test = NULL;
    vc->n_tests = 0;
}

/* ---- reading a record ------------------------------------------------------------------------ */

void cu_dt_record_free(cu_dt_record *rec)
{
    if (!rec)
        return;
    for (int c = 0; c < CU_DT_MAX_CH; c++)
        free(rec->y[c]);
    memset(rec, 0, sizeof *rec);
}

/* The leading comment lines ('#' ...) of a file, without the '#' and one blank. */
static void read_note(const char *path, char *note, size_t size)
{
    note[0] = '\0';
    FILE *fp = fopen(path, "r");
    if (!fp)
        return;
    char line[1024];
    size_t n = 0;
    while (fgets(line, sizeof line, fp)) {
        char *s = line;
        while (*s == ' ' || *s == '\t')
            s++;
        if (*s == '\n' || *s == '\r' || !*s)
            continue;
        if (*s != '#')
            break;
        s++;
        if (*s == ' ')
            s++;
        size_t len = strcspn(s, "\r\n");
        if (n + len + 2 >= size)
            break;
        if (n)
            note[n++] = '\n';
        memcpy(note + n, s, len);
        n += len;
        note[n] = '\0';
    }
    fclose(fp);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Uniform sampling: every step within STEP_REL_TOL of the median step; longer steps are gaps. */
static cu_status check_time(const cu_csv *csv, double *dt_out, cu_error *err)
{
    size_t n = csv->n_rows;
    const double *t = csv->col[0].v;
    double *steps = malloc((n - 1) * sizeof *steps);
    if (!steps)
        return cu_error_set(err, CU_ENOMEM, csv->path, 0, 0, NULL, "out of memory");
    for (size_t k = 0; k + 1 < n; k++)
        steps[k] = t[k + 1] - t[k];
    qsort(steps, n - 1, sizeof *steps, cmp_double);
    double med = steps[(n - 1) / 2];
    free(steps);
    for (size_t k = 0; k + 1 < n; k++) {
        double h = t[k + 1] - t[k];
        if (h > GAP_FACTOR * med)
            return cu_error_set(err, CU_EINPUT, csv->path, csv->line[k + 1], 1, NULL,
                                "gap in the record: %.6g s from line %d (t = %.9g s) to line %d (t = %.9g s), "
                                "the sampling step is %.6g s",
                                h, csv->line[k], t[k], csv->line[k + 1], t[k + 1], med);
        if (fabs(h - med) > STEP_REL_TOL * med)
            return cu_error_set(err, CU_EINPUT, csv->path, csv->line[k + 1], 1, NULL,
                                "irregular sampling: step %.6g s from line %d to line %d, the record's step is "
                                "%.6g s (steps must agree to %g %%)",
                                h, csv->line[k], csv->line[k + 1], med, 100 * STEP_REL_TOL);
    }
    *dt_out = (t[n - 1] - t[0]) / (double)(n - 1);
    return CU_OK;
}

/* Column of channel ch and its SI factor. */
static cu_status find_channel(const cu_validation *vc, const cu_droptest *t, const cu_csv *csv, int ch,
                              size_t *index, double *factor, cu_error *err)
{
    char chn[64];
    cu_dt_channel_name(vc, ch, chn, sizeof chn);
    int j = cu_csv_find(csv, t->col[ch]);
    if (j <= 0) {
        char list[CU_ERR_TEXT / 2];
        size_t m = 0;
        list[0] = '\0';
        for (size_t k = 0; k < csv->n_cols && m < sizeof list; k++)
            m += (size_t)snprintf(list + m, sizeof list - m, "%s'%s'", k ? ", " : "", csv->col[k].name);
        return cu_error_set(err, CU_EINPUT, csv->path, csv->header_line, 1, NULL,
                            "%s: the case file (%s:%d:%d, %s) names the column '%s' for %s; the columns are %s",
                            j == 0 ? "the first column is the time" : "no such column", vc->path,
                            t->col_where[ch].line, t->col_where[ch].column, t->col_where[ch].field, t->col[ch],
                            chn, list);
    }
    const cu_csv_col *c = &csv->col[j];
    double fh = 0.0, fc = 0.0;
    if (c->unit[0])
        TRY(cu_dt_unit_factor(ch, c->unit, &fh, csv->path, csv->header_line, c->column, err));
    if (t->unit[ch][0]) {
        cu_error tmp;
        if (cu_dt_unit_factor(ch, t->unit[ch], &fc, vc->path, t->where.line, t->where.column, &tmp) != CU_OK)
            return cu_error_set(err, CU_EINPUT, vc->path, t->where.line, t->where.column, t->where.field, "%s",
                                tmp.message);
    }
    if (c->unit[0] && t->unit[ch][0] && fabs(fh - fc) > 1e-9 * fh)
        return cu_error_set(err, CU_EINPUT, csv->path, csv->header_line, c->column, NULL,
                            "column '%s': the header gives the unit '%s', the case file (%s, units) '%s'", c->name,
                            c->unit, vc->path, t->unit[ch]);
    if (!c->unit[0] && !t->unit[ch][0])
        return cu_error_set(err, CU_EINPUT, csv->path, csv->header_line, c->column, NULL,
                            "column '%s' (%s) has no unit: write it in the header, e.g. '%s [%s]', or give "
                            "units.%s in the case file",
                            c->name, chn, c->name, cu_dt_channel_unit(ch),
                            ch >= CU_DT_PRESSURE ? "pressure" : chn);
    *index = (size_t)j;
    *factor = c->unit[0] ? fh : fc;
    return CU_OK;
}

/* First upward crossing of level by y after index `from`, interpolated (sample units); -1 when
 * none. */
static double first_crossing_up(const double *y, size_t from, size_t n, double level)
{
    for (size_t k = from + 1; k < n; k++)
        if (y[k] >= level && y[k - 1] < level)
            return (double)(k - 1) + (level - y[k - 1]) / (y[k] - y[k - 1]);
    return -1.0;
}

static double first_crossing_down(const double *y, size_t from, size_t n, double level)
{
    for (size_t k = from + 1; k < n; k++)
        if (y[k] <= level && y[k - 1] > level)
            return (double)(k - 1) + (y[k - 1] - level) / (y[k - 1] - y[k]);
    return -1.0;
}

cu_status cu_droptest_read(const cu_validation *vc, size_t i, cu_dt_record *rec, cu_error *err)
{
    const cu_droptest *t = &vc->test[i];
    memset(rec, 0, sizeof *rec);
    FILE *probe = fopen(t->data_path, "r");
    if (!probe)
        return cu_error_set(err, CU_EINPUT, vc->path, t->where.line, t->where.column, t->where.field,
                            "test '%s': cannot read the data file '%s': %s", t->name, t->data_path,
                            strerror(errno));
    fclose(probe);
    cu_csv csv;
    cu_status st = cu_csv_read(t->data_path, &csv, err);
    if (st)
        return st;
    read_note(t->data_path, rec->note, sizeof rec->note);
    const int nch = cu_dt_channel_count(vc);
    size_t index[CU_DT_MAX_CH];
    double factor[CU_DT_MAX_CH];
    for (int ch = 0; ch < nch && !st; ch++)
        if (t->col[ch][0]) {
            st = find_channel(vc, t, &csv, ch, &index[ch], &factor[ch], err);
            rec->has[ch] = 1;
        }
    if (!st && csv.n_rows < 2 * MIN_WINDOW_SAMPLES)
        st = cu_error_set(err, CU_EINPUT, csv.path, csv.line[csv.n_rows - 1], 1, NULL,
                          "only %zu samples: a drop-test record needs at least %d", csv.n_rows,
                          2 * MIN_WINDOW_SAMPLES);
    double dt = 0.0;
    if (!st)
        st = check_time(&csv, &dt, err);
    if (st) {
        cu_csv_free(&csv);
        return st;
    }
    const size_t n = csv.n_rows;
    const double *raw[CU_DT_MAX_CH] = {0};
    double *conv[CU_DT_MAX_CH] = {0};
    for (int ch = 0; ch < nch && !st; ch++) {
        if (!rec->has[ch])
            continue;
        conv[ch] = malloc(n * sizeof(double));
        if (!conv[ch]) {
            st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
            break;
        }
        for (size_t k = 0; k < n; k++)
            conv[ch][k] = csv.col[index[ch]].v[k] * factor[ch];
        raw[ch] = conv[ch];
    }
    char note[sizeof rec->note];
    memcpy(note, rec->note, sizeof note);
    if (!st)
        st = cu_droptest_process(vc, i, csv.col[0].v[0], dt, n, raw, t->data_path, csv.line, rec, err);
    if (!st)
        memcpy(rec->note, note, sizeof note);
    for (int ch = 0; ch < CU_DT_MAX_CH; ch++)
        free(conv[ch]);
    cu_csv_free(&csv);
    return st;
}

/* Line of sample k in messages: the CSV's line when known, else 0 (in-memory records). */
static int line_of(const int *line, size_t k) { return line ? line[k] : 0; }

cu_status cu_droptest_process(const cu_validation *vc, size_t i, double t0_s, double dt, size_t n,
                              const double *const raw_in[CU_DT_MAX_CH], const char *src, const int *line,
                              cu_dt_record *rec, cu_error *err)
{
    const cu_droptest *t = &vc->test[i];
    const int nch = cu_dt_channel_count(vc);
    cu_status st = CU_OK;
    memset(rec, 0, sizeof *rec);
    for (int ch = 0; ch < nch; ch++)
        rec->has[ch] = raw_in[ch] != NULL;
    if (!rec->has[vc->fit_channel])
        return cu_error_set(err, CU_EINPUT, vc->path, t->where.line, t->where.column, t->where.field,
                            "test '%s': the fit channel is not recorded", t->name);
    if (n < 2 * MIN_WINDOW_SAMPLES)
        return cu_error_set(err, CU_EINPUT, src, line_of(line, n ? n - 1 : 0), 1, NULL,
                            "only %zu samples: a drop-test record needs at least %d", n, 2 * MIN_WINDOW_SAMPLES);
    rec->n = n;
    rec->t0_s = t0_s;
    rec->dt_s = dt;
    size_t nb = vc->baseline_s > 0 ? (size_t)floor(vc->baseline_s / dt + 1e-9) : 0;
    if (nb > n / 2) {
        st = cu_error_set(err, CU_EINPUT, vc->path, 0, 0, "validation.baseline",
                          "the baseline (%.6g s) is longer than half the record '%s' (%.6g s)", vc->baseline_s,
                          src, dt * (double)(n - 1));
        memset(rec, 0, sizeof *rec);
        return st;
    }
    if (vc->baseline_s > 0 && nb < MIN_BASELINE_SAMPLES) {
        st = cu_error_set(err, CU_EINPUT, vc->path, 0, 0, "validation.baseline",
                          "the baseline (%.6g s) holds only %zu samples of '%s' (step %.6g s); at least %d are needed",
                          vc->baseline_s, nb, src, dt, MIN_BASELINE_SAMPLES);
        memset(rec, 0, sizeof *rec);
        return st;
    }
    rec->n_baseline = nb;
    double *raw = malloc(n * sizeof *raw);
    if (!raw) {
        memset(rec, 0, sizeof *rec);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    for (int ch = 0; ch < nch && !st; ch++) {
        if (!rec->has[ch])
            continue;
        rec->y[ch] = malloc(n * sizeof(double));
        if (!rec->y[ch]) {
            st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
            break;
        }
        const double *v = raw_in[ch];
        double mean = 0.0;
        for (size_t k = 0; k < nb; k++)
            mean += v[k];
        rec->baseline[ch] = nb ? mean / (double)nb : 0.0;
        for (size_t k = 0; k < n; k++)
            raw[k] = v[k] - rec->baseline[ch];
        if (vc->cfc > 0) {
            if (cu_cfc_filter(raw, n, dt, vc->cfc, vc->padding, rec->y[ch], err) != CU_OK) {
                char msg[CU_ERR_TEXT];
                snprintf(msg, sizeof msg, "%s", err->message);
                st = cu_error_set(err, CU_EINPUT, src, 0, 0, NULL, "filtering column '%s' with CFC %g: %s",
                                  t->col[ch], vc->cfc, msg);
            }
        } else {
            memcpy(rec->y[ch], raw, n * sizeof *raw);
        }
        if (!st && nb >= 2) {
            double m = 0.0, s = 0.0;
            for (size_t k = 0; k < nb; k++)
                m += rec->y[ch][k];
            m /= (double)nb;
            for (size_t k = 0; k < nb; k++)
                s += (rec->y[ch][k] - m) * (rec->y[ch][k] - m);
            rec->noise_sd[ch] = sqrt(s / (double)(nb - 1));
        }
    }
    free(raw);
    if (st) {
        cu_dt_record_free(rec);
        return st;
    }

    /* onset, peak, end of the pulse, window (docs/validation.md, "Alignment") */
    const int f = vc->fit_channel;
    const double *y = rec->y[f];
    size_t ip = 0;
    for (size_t k = 1; k < n; k++)
        if (y[k] > y[ip])
            ip = k;
    rec->peak = y[ip];
    rec->t_peak_s = rec->t0_s + (double)ip * dt;
    const char *fname = f == CU_DT_GROUND_FORCE ? "ground force" : "acceleration";
    const char *funit = cu_dt_channel_unit(f);
    rec->threshold = fmax(vc->onset_fraction * rec->peak, vc->onset_noise_factor * rec->noise_sd[f]);
    if (!(rec->peak > 0.0) || rec->threshold >= rec->peak) {
        st = cu_error_set(err, CU_EINPUT, src, line_of(line, ip), 1, NULL,
                          "the %s never rises clearly above the noise: peak %.6g %s, %g x the baseline's noise "
                          "sd = %.6g %s", fname, rec->peak, funit, vc->onset_noise_factor,
                          vc->onset_noise_factor * rec->noise_sd[f], funit);
        goto out;
    }
    double kon = first_crossing_up(y, 0, ip + 1, rec->threshold);
    if (y[0] >= rec->threshold || kon < 0) {
        st = cu_error_set(err, CU_EINPUT, src, line_of(line, 0), 1, NULL,
                          "the record starts above the onset threshold (%.6g %s): it needs pre-trigger data "
                          "before the impact", rec->threshold, funit);
        goto out;
    }
    rec->onset_s = rec->t0_s + kon * dt;
    if (nb && kon < (double)nb) {
        st = cu_error_set(err, CU_EINPUT, src, line_of(line, (size_t)kon), 1, NULL,
                          "the impact (onset at t = %.6g s) begins inside the baseline (the first %.6g s of the "
                          "record): record more pre-trigger data or shorten validation.baseline",
                          rec->onset_s, vc->baseline_s);
        goto out;
    }
    double rest = f == CU_DT_GROUND_FORCE ? t->impactor.mass_kg * vc->ambient.gravity_m_s2 : vc->ambient.gravity_m_s2;
    double level = rest + vc->end_fraction * (rec->peak - rest);
    if (level >= rec->peak)
        level = vc->end_fraction * rec->peak;
    double kend = first_crossing_down(y, ip, n, level);
    rec->end_found = kend >= 0;
    if (kend < 0)
        kend = (double)(n - 1);
    rec->end_s = rec->t0_s + kend * dt;
    double dur = rec->end_s - rec->onset_s;
    double before = vc->before.is_fraction ? vc->before.value * dur : vc->before.value;
    double after = vc->after.is_fraction ? vc->after.value * dur : vc->after.value;
    double a = ceil((rec->onset_s - before - rec->t0_s) / dt - 1e-9);
    double b = floor((rec->end_s + after - rec->t0_s) / dt + 1e-9) + 1.0;
    rec->w0 = a < 0 ? 0 : (size_t)a;
    rec->w1 = b > (double)n ? n : (size_t)b;
    if (rec->w1 < rec->w0 + MIN_WINDOW_SAMPLES)
        st = cu_error_set(err, CU_EINPUT, src, line_of(line, rec->w0), 1, NULL,
                          "the comparison window holds only %zu samples (from t = %.6g s); at least %d are needed",
                          rec->w1 > rec->w0 ? rec->w1 - rec->w0 : 0, rec->t0_s + (double)rec->w0 * dt,
                          MIN_WINDOW_SAMPLES);
out:
    if (st)
        cu_dt_record_free(rec);
    return st;
}

/* ---- the model's side ------------------------------------------------------------------------ */

void cu_droptest_scene(const cu_validation *vc, size_t i, const cu_cushion *cushion, cu_scene *s)
{
    const cu_droptest *t = &vc->test[i];
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "%s", t->name);
    snprintf(s->path, sizeof s->path, "%s", vc->path);
    snprintf(s->cushion_path, sizeof s->cushion_path, "%s", vc->cushion_path);
    s->cushion = *cushion;
    s->ambient = vc->ambient;
    s->impactor = t->impactor;
    s->pos_x_m = t->pos_x_m;
    s->pos_y_m = t->pos_y_m;
    s->drop_kind = CU_DROP_VELOCITY;
    s->drop_value = t->impact_velocity_m_s;
    s->impact_velocity_m_s = t->impact_velocity_m_s;
    s->horizontal_velocity_m_s = 0.0;
    s->ground_slope_rad = 0.0;
    s->ground_friction = 0.3;
    s->vent_area_m2 = t->vent_area_m2;
    s->solver = vc->solver;
    s->outputs = CU_OUT_SUMMARY;
}

void cu_dt_sim_free(cu_dt_sim *sim)
{
    if (!sim)
        return;
    for (int c = 0; c < CU_DT_MAX_CH; c++)
        free(sim->y[c]);
    memset(sim, 0, sizeof *sim);
}

/* Channel ch of a dense model series at sample j, in the channel's SI unit. */
static double series_value(const cu_series *s, int ch, size_t j, double mass_kg)
{
    if (ch == CU_DT_GROUND_FORCE)
        return s->ground_force_N[j];
    if (ch == CU_DT_ACCEL)
        return s->force_N[j] / mass_kg;
    int c = ch - CU_DT_PRESSURE;
    return s->p_Pa[c] ? s->p_Pa[c][j] - s->p_Pa[c][0] : 0.0;
}

/* The model's channel at model time tau: 0 before contact, linear between dense samples, the
 * last value after the end -- NaN where the model computed nothing (chamber pressures in the
 * free-flight tail after a separation, simulate.h).  *hint keeps the search position for rising
 * tau. */
static double model_at(const cu_series *s, int ch, double tau, double mass_kg, size_t *hint)
{
    if (tau <= 0.0)
        return tau < 0.0 ? 0.0 : series_value(s, ch, 0, mass_kg);
    size_t n = s->n;
    if (tau >= s->t_s[n - 1])
        return series_value(s, ch, n - 1, mass_kg);
    size_t k = *hint;
    if (k >= n - 1 || s->t_s[k] > tau)
        k = 0;
    while (k + 1 < n - 1 && s->t_s[k + 1] <= tau)
        k++;
    *hint = k;
    double t0 = s->t_s[k], t1 = s->t_s[k + 1];
    double y0 = series_value(s, ch, k, mass_kg), y1 = series_value(s, ch, k + 1, mass_kg);
    if (!(t1 > t0))
        return y1;
    return y0 + (y1 - y0) * (tau - t0) / (t1 - t0);
}

/* Sample channel ch at tau_k = tau0 + k dt (k < n) and filter like the record.  Samples from
 * the first one the model did not compute on are NaN, and only the computed part is filtered
 * (a filter would smear an invented continuation into it); *n_computed (when not NULL) is the
 * count of computed samples. */
static cu_status grid_channel(const cu_validation *vc, const cu_series *s, int ch, double mass_kg, double tau0,
                              double dt, size_t n, double *out, double *tmp, size_t *n_computed, cu_error *err)
{
    size_t hint = 0, m = n;
    for (size_t k = 0; k < n; k++) {
        tmp[k] = model_at(s, ch, tau0 + (double)k * dt, mass_kg, &hint);
        if (m == n && isnan(tmp[k]))
            m = k;
    }
    for (size_t k = m; k < n; k++)
        out[k] = NAN;
    if (n_computed)
        *n_computed = m;
    if (vc->cfc > 0 && m >= 2)
        return cu_cfc_filter(tmp, m, dt, vc->cfc, vc->padding, out, err);
    memcpy(out, tmp, m * sizeof *out);
    return CU_OK;
}

/* Sum of squares over the window of the fit channel with the model shifted by `shift`. */
static cu_status shift_cost(const cu_validation *vc, const cu_series *ser, const cu_dt_record *rec, double mass,
                            double shift, double *buf, double *tmp, double *cost, cu_error *err)
{
    const int f = vc->fit_channel;
    TRY(grid_channel(vc, ser, f, mass, rec->t0_s - shift, rec->dt_s, rec->n, buf, tmp, NULL, err));
    double s = 0.0;
    for (size_t k = rec->w0; k < rec->w1; k++)
        s += (buf[k] - rec->y[f][k]) * (buf[k] - rec->y[f][k]);
    *cost = s;
    return CU_OK;
}

/* Least-squares shift within [s0 - R, s0 + R]: the best of 17 grid points, then golden-section
 * search in the bracket around it down to 1e-8 s. */
static cu_status refine_shift(const cu_validation *vc, const cu_series *ser, const cu_dt_record *rec, double mass,
                              double s0, double *best, int *at_limit, double *buf, double *tmp, cu_error *err)
{
    const double R = vc->onset_refine_s;
    enum { NG = 17 };
    double c[NG], h = 2.0 * R / (NG - 1);
    int ib = 0;
    for (int k = 0; k < NG; k++) {
        TRY(shift_cost(vc, ser, rec, mass, s0 - R + k * h, buf, tmp, &c[k], err));
        if (c[k] < c[ib])
            ib = k;
    }
    double a = s0 - R + (ib > 0 ? ib - 1 : 0) * h, b = s0 - R + (ib < NG - 1 ? ib + 1 : NG - 1) * h;
    const double g = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = b - g * (b - a), x2 = a + g * (b - a), f1, f2;
    TRY(shift_cost(vc, ser, rec, mass, x1, buf, tmp, &f1, err));
    TRY(shift_cost(vc, ser, rec, mass, x2, buf, tmp, &f2, err));
    while (b - a > 1e-8) {
        if (f1 <= f2) {
            b = x2, x2 = x1, f2 = f1;
            x1 = b - g * (b - a);
            TRY(shift_cost(vc, ser, rec, mass, x1, buf, tmp, &f1, err));
        } else {
            a = x1, x1 = x2, f1 = f2;
            x2 = a + g * (b - a);
            TRY(shift_cost(vc, ser, rec, mass, x2, buf, tmp, &f2, err));
        }
    }
    *best = 0.5 * (a + b);
    *at_limit = fabs(*best - s0) > R - 2e-8;
    return CU_OK;
}

/* Run the scene with the time series; max_time covers model time t_need. */
static cu_status run_scene(cu_scene *scene, double t_need, cu_sim_result *res, cu_series *ser, cu_error *err)
{
    scene->solver.max_time_s = t_need;
    cu_sim_opts opts = {CU_SIM_SERIES, 0.0};
    memset(ser, 0, sizeof *ser);
    return cu_simulate(scene, &opts, res, ser, err);
}

cu_status cu_droptest_simulate(const cu_validation *vc, size_t i, const cu_cushion *cushion,
                               const cu_dt_record *rec, cu_dt_sim *sim, cu_error *err)
{
    const cu_droptest *t = &vc->test[i];
    memset(sim, 0, sizeof *sim);
    cu_scene scene;
    cu_droptest_scene(vc, i, cushion, &scene);
    const size_t n = rec->n;
    const double dt = rec->dt_s;
    const double t_wend = rec->t0_s + (double)(rec->w1 - 1) * dt;
    const double mass = t->impactor.mass_kg;
    const int f = vc->fit_channel;

    /* Model time needed: the window's end after the onset plus the model's own delay from
     * contact to the onset crossing (not known before the run: rerun once when short). */
    double need = (t_wend - rec->onset_s) + vc->onset_refine_s + SIM_MARGIN_S;
    cu_sim_result res;
    cu_series ser;
    cu_status st = CU_OK;
    double *tmp = malloc(n * sizeof *tmp), *buf = malloc(n * sizeof *buf);
    if (!tmp || !buf) {
        free(tmp);
        free(buf);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    double cross = 0.0;
    for (int attempt = 0; attempt < 3; attempt++) {
        st = run_scene(&scene, need, &res, &ser, err);
        if (st)
            goto fail;
        /* grid A: onset at model time 0; find the filtered model's own crossing */
        st = grid_channel(vc, &ser, f, mass, rec->t0_s - rec->onset_s, dt, n, buf, tmp, NULL, err);
        if (st)
            goto fail;
        double k = first_crossing_up(buf, 0, n, rec->threshold);
        if (k < 0 || buf[0] >= rec->threshold) {
            double pk = -INFINITY;
            for (size_t j = 0; j < n; j++)
                pk = fmax(pk, buf[j]);
            st = cu_error_set(err, CU_EINPUT, vc->path, t->where.line, t->where.column, t->where.field,
                              "test '%s': the simulated %s never reaches the onset threshold %.6g %s (its peak: "
                              "%.6g %s), so it cannot be aligned with the record",
                              t->name, f == CU_DT_GROUND_FORCE ? "ground force" : "acceleration", rec->threshold,
                              cu_dt_channel_unit(f), pk, cu_dt_channel_unit(f));
            goto fail;
        }
        cross = (rec->t0_s - rec->onset_s) + k * dt;
        double want = (t_wend - rec->onset_s) + fmax(cross, 0.0) + vc->onset_refine_s + SIM_MARGIN_S;
        if (res.end != CU_END_MAX_TIME || res.duration_s >= want - 1e-9 || attempt == 2)
            break;
        cu_series_free(&ser);
        need = want + SIM_MARGIN_S;
    }
    sim->crossing_s = cross;
    sim->shift_s = rec->onset_s - cross;
    if (vc->onset_refine_s > 0) {
        double best;
        st = refine_shift(vc, &ser, rec, mass, sim->shift_s, &best, &sim->refine_at_limit, buf, tmp, err);
        if (st)
            goto fail;
        sim->refine_s = best - sim->shift_s;
        sim->shift_s = best;
    }
    sim->end = res.end;
    sim->t_end_s = res.duration_s;
    sim->peak_ground_force_N = res.peak_ground_force_N;
    sim->peak_force_N = res.peak_force_N;
    /* After a separation the series carries a free-flight tail of zero force: that is the model
     * too; after rest the held value is the body lying still.  Ground contact or max_time before
     * the window's end leave part of the window without a model. */
    sim->covers_window = !((res.end == CU_END_GROUND || res.end == CU_END_MAX_TIME) &&
                           res.duration_s + sim->shift_s < t_wend);
    for (int ch = 0; ch < cu_dt_channel_count(vc); ch++) {
        if (!rec->has[ch])
            continue;
        sim->y[ch] = malloc(n * sizeof(double));
        if (!sim->y[ch]) {
            st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
            goto fail;
        }
        st = grid_channel(vc, &ser, ch, mass, rec->t0_s - sim->shift_s, dt, n, sim->y[ch], tmp,
                          &sim->n_computed[ch], err);
        if (st)
            goto fail;
        sim->has[ch] = 1;
    }
    cu_series_free(&ser);
    free(tmp);
    free(buf);
    return CU_OK;
fail:
    cu_series_free(&ser);
    free(tmp);
    free(buf);
    cu_dt_sim_free(sim);
    return st;
}

/* ---- synthetic records ----------------------------------------------------------------------- */

void cu_dt_synth_opts_default(cu_dt_synth_opts *o)
{
    memset(o, 0, sizeof *o);
    o->rate_Hz = 10000.0;
    o->pre_s = 0.030;
    o->length_s = 0.300;
    o->seed = 1;
    o->hum_Hz = 50.0;
    o->noise_sd[CU_DT_GROUND_FORCE] = 3.0;
    o->hum_amp[CU_DT_GROUND_FORCE] = 1.5;
    o->offset[CU_DT_GROUND_FORCE] = 4.0;
    o->noise_sd[CU_DT_ACCEL] = 0.3;
    for (int c = CU_DT_PRESSURE; c < CU_DT_MAX_CH; c++)
        o->noise_sd[c] = 15.0;
    for (int c = 0; c < CU_DT_MAX_CH; c++)
        o->decimals[c] = 6;
}

/* The model part of a synthetic record: simulated, offsets, hum and noise added, SI units. */
cu_status cu_droptest_synth_raw(const cu_validation *vc, size_t i, const cu_cushion *truth,
                                const cu_dt_synth_opts *o, size_t n, double *const raw[CU_DT_MAX_CH],
                                double *contact_s, cu_error *err)
{
    const cu_droptest *t = &vc->test[i];
    if (!(o->rate_Hz > 0) || !(o->length_s > o->pre_s) || !(o->pre_s >= 0))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "synthetic record: bad rate or lengths");
    const int nch = cu_dt_channel_count(vc);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!rng)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    gsl_rng_set(rng, o->seed);
    double dt = 1.0 / o->rate_Hz;
    double contact = o->pre_s + gsl_rng_uniform(rng) * dt;
    double phase[CU_DT_MAX_CH];
    for (int ch = 0; ch < CU_DT_MAX_CH; ch++)
        phase[ch] = 2.0 * PI * gsl_rng_uniform(rng);
    if (contact_s)
        *contact_s = contact;

    cu_scene scene;
    cu_droptest_scene(vc, i, truth, &scene);
    cu_sim_result res;
    cu_series ser;
    cu_status st = run_scene(&scene, (double)n * dt - o->pre_s + dt, &res, &ser, err);
    if (st) {
        gsl_rng_free(rng);
        return st;
    }
    size_t hint[CU_DT_MAX_CH] = {0};
    double p_amb_gauge = scene.cushion.initial_overpressure_Pa; /* transducers read gauge pressure */
    /* sample by sample, channels inside: the order the generator's draws have always had, so a
     * seed keeps giving the same record */
    for (size_t k = 0; k < n; k++) {
        double tk = (double)k * dt, tau = tk - contact;
        for (int ch = 0; ch < nch; ch++) {
            if (!t->col[ch][0] || !raw[ch])
                continue;
            double v = model_at(&ser, ch, tau, t->impactor.mass_kg, &hint[ch]);
            /* a record needs a value where the model computed none (the pressures after a
             * separation): the truth here is a cushion vented to ambient, gauge 0, as a real
             * one is soon after the body has left */
            if (isnan(v) && ch >= CU_DT_PRESSURE)
                v = 0.0;
            if (ch >= CU_DT_PRESSURE)
                v += p_amb_gauge;
            v += o->offset[ch] + o->hum_amp[ch] * sin(2.0 * PI * o->hum_Hz * tk + phase[ch]);
            if (o->noise_sd[ch] > 0)
                v += gsl_ran_gaussian(rng, o->noise_sd[ch]);
            raw[ch][k] = v;
        }
    }
    cu_series_free(&ser);
    gsl_rng_free(rng);
    return CU_OK;
}

cu_status cu_droptest_synthesize(const cu_validation *vc, size_t i, const cu_cushion *truth,
                                 const cu_dt_synth_opts *o, const char *note, double *contact_s, cu_error *err)
{
    const cu_droptest *t = &vc->test[i];
    if (!(o->rate_Hz > 0) || !(o->length_s > o->pre_s) || !(o->pre_s >= 0))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "synthetic record: bad rate or lengths");
    const int nch = cu_dt_channel_count(vc);
    double factor[CU_DT_MAX_CH];
    for (int ch = 0; ch < nch; ch++) {
        factor[ch] = 1.0;
        if (t->col[ch][0] && o->unit[ch][0])
            TRY(cu_dt_unit_factor(ch, o->unit[ch], &factor[ch], NULL, 0, 0, err));
    }
    double dt = 1.0 / o->rate_Hz;
    size_t n = (size_t)floor(o->length_s * o->rate_Hz + 0.5);
    double *raw[CU_DT_MAX_CH] = {0};
    cu_status st = CU_OK;
    for (int ch = 0; ch < nch && !st; ch++)
        if (t->col[ch][0] && !(raw[ch] = malloc(n * sizeof(double))))
            st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    if (!st)
        st = cu_droptest_synth_raw(vc, i, truth, o, n, raw, contact_s, err);
    cu_atomic_file af;
    if (!st)
        st = cu_atomic_open(&af, t->data_path, err);
    if (st) {
        for (int ch = 0; ch < CU_DT_MAX_CH; ch++)
            free(raw[ch]);
        return st;
    }
    FILE *fp = af.fp;
    if (note && *note) {
        const char *p = note;
        while (*p) {
            size_t len = strcspn(p, "\n");
            fprintf(fp, "# %.*s\n", (int)len, p);
            p += len;
            if (*p == '\n')
                p++;
        }
    }
    fprintf(fp, "t [s]");
    for (int ch = 0; ch < nch; ch++)
        if (t->col[ch][0])
            fprintf(fp, ",%s [%s]", t->col[ch], o->unit[ch][0] ? o->unit[ch] : cu_dt_channel_unit(ch));
    fprintf(fp, "\n");
    for (size_t k = 0; k < n; k++) {
        fprintf(fp, "%.6f", (double)k * dt);
        for (int ch = 0; ch < nch; ch++)
            if (t->col[ch][0])
                fprintf(fp, ",%.*f", (int)o->decimals[ch], raw[ch][k] / factor[ch]);
        fprintf(fp, "\n");
    }
    for (int ch = 0; ch < CU_DT_MAX_CH; ch++)
        free(raw[ch]);
    if (ferror(fp)) {
        cu_atomic_abort(&af);
        return cu_error_set(err, CU_EIO, t->data_path, 0, 0, NULL, "write error");
    }
    return cu_atomic_commit(&af, err);
}
