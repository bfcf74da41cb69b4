/* cmd_metrics.c -- `cushion metrics FILE.csv [--column NAME] [--unit g|m/s^2|N|kN --mass M]
 *                  [--gravity G] [--cfc CLASS [--cfc-pad KIND]] [--json FILE|-] [--clip-curve]`
 *
 * Impact metrics of a measured or exported time history: peak, continuous and cumulative 3 ms
 * clips, HIC15, HIC36 and optionally the clip curve.  A force column is turned into the body
 * acceleration a = F / (m g) (what a body-mounted accelerometer reads, in g).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cfc.h"
#include "cli.h"
#include "csv.h"
#include "envelope.h"
#include "fsutil.h"
#include "json.h"
#include "metrics.h"

#define USAGE                                                                                  \
    "usage: cushion metrics FILE.csv [--column NAME] [--unit g|m/s^2|N|kN --mass M] "          \
    "[--gravity G] [--cfc CLASS [--cfc-pad KIND]] [--json FILE|-] [--clip-curve]"

#define CLIP_T_S 0.003

typedef struct {
    const char *file;
    const char *column;  /* NULL: the second column */
    const char *unit;    /* NULL: the header's unit, else g */
    const char *mass;    /* text as given */
    const char *gravity; /* text as given */
    const char *json;    /* NULL, "-" (stdout) or a path */
    int clip_curve;
    const char *cfc;     /* --cfc: SAE J211 class to filter the column with, NULL: none */
    const char *cfc_pad; /* --cfc-pad: none, mirror (default), odd, constant */
} metrics_args;

/* Options: a new one is one setter and one table row. */
typedef struct {
    const char *name;
    int takes_value;
    void (*set)(metrics_args *a, const char *value);
} metrics_option;

static void set_column(metrics_args *a, const char *v) { a->column = v; }
static void set_unit(metrics_args *a, const char *v) { a->unit = v; }
static void set_mass(metrics_args *a, const char *v) { a->mass = v; }
static void set_gravity(metrics_args *a, const char *v) { a->gravity = v; }
static void set_json(metrics_args *a, const char *v) { a->json = v; }
static void set_cfc(metrics_args *a, const char *v) { a->cfc = v; }
static void set_cfc_pad(metrics_args *a, const char *v) { a->cfc_pad = v; }
static void set_clip_curve(metrics_args *a, const char *v)
{
    (void)v;
    a->clip_curve = 1;
}

static const metrics_option options[] = {
    {"--column", 1, set_column},   {"--unit", 1, set_unit}, {"--mass", 1, set_mass},
    {"--gravity", 1, set_gravity}, {"--json", 1, set_json}, {"--clip-curve", 0, set_clip_curve},
    {"--cfc", 1, set_cfc},         {"--cfc-pad", 1, set_cfc_pad},
};

static int usage_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* A usage or option error: the message, then the usage line; exit status 2. */
static int usage_error(const char *fmt, ...)
{
    cu_error err;
    cu_error_clear(&err);
    va_list ap;
    va_start(ap, fmt);
    char msg[CU_ERR_TEXT];
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    cu_error_set(&err, CU_EINPUT, NULL, 0, 0, NULL, "%s", msg);
    int rc = cu_cli_report_error(&err);
    fprintf(stderr, "%s\n", USAGE);
    return rc;
}

static int parse_args(int argc, char **argv, metrics_args *a)
{
    memset(a, 0, sizeof *a);
    for (int i = 1; i < argc; i++) {
        const char *s = argv[i];
        if (s[0] == '-' && s[1]) {
            const metrics_option *o = NULL;
            for (size_t k = 0; k < sizeof options / sizeof options[0]; k++)
                if (!strcmp(s, options[k].name))
                    o = &options[k];
            if (!o)
                return usage_error("metrics: unknown option '%s'", s);
            const char *v = NULL;
            if (o->takes_value) {
                if (i + 1 >= argc)
                    return usage_error("metrics: option %s needs a value", s);
                v = argv[++i];
            }
            o->set(a, v);
        } else if (!a->file) {
            a->file = s;
        } else {
            return usage_error("metrics: only one input file ('%s' is a second one)", s);
        }
    }
    if (!a->file)
        return usage_error("metrics: a CSV file is needed");
    return 0;
}

/* "80", "80kg", "80 kg" -> 80 (kg); suffix = the unit word accepted after the number. */
static int parse_quantity(const char *text, const char *suffix, double *v)
{
    char *end;
    *v = strtod(text, &end);
    if (end == text || !isfinite(*v))
        return -1;
    while (*end == ' ')
        end++;
    if (*end && strcmp(end, suffix) != 0)
        return -1;
    return 0;
}

typedef enum { Q_ACCEL_G, Q_ACCEL_SI, Q_FORCE } quantity;

/* Unit text -> kind and factor to the base unit of the kind (g, m/s^2 or N). */
static int parse_unit(const char *u, quantity *q, double *factor)
{
    *factor = 1.0;
    if (!strcmp(u, "g")) {
        *q = Q_ACCEL_G;
    } else if (!strcmp(u, "m/s^2") || !strcmp(u, "m/s2") || !strcmp(u, "m s^-2") ||
               !strcmp(u, "m/s\xc2\xb2")) {
        *q = Q_ACCEL_SI;
    } else if (!strcmp(u, "N")) {
        *q = Q_FORCE;
    } else if (!strcmp(u, "kN")) {
        *q = Q_FORCE;
        *factor = 1e3;
    } else {
        return -1;
    }
    return 0;
}

typedef struct {
    double peak_g, peak_t;
    double clip_g, clip_start, clip_cum_g;
    int have_clip; /* the signal lasts at least 3 ms */
    double hic15, hic15_t1, hic15_t2, hic36, hic36_t1, hic36_t2;
    int force;
    double peak_N, clip_N;
    double *T, *cc, *cu; /* clip curve, NULL when not asked for */
    size_t nT;
} metrics_out;

static void json_or_null(cu_json *j, const char *key, int have, double v)
{
    if (have)
        cu_json_kv_number(j, key, v);
    else
        cu_json_kv_null(j, key);
}

static void write_json(FILE *fp, const metrics_args *a, const cu_csv *csv, size_t col,
                       const char *unit, double mass, double g0, const metrics_out *m)
{
    cu_json j;
    cu_json_init(&j, fp, 1);
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "file", a->file);
    cu_json_kv_string(&j, "column", csv->col[col].name);
    cu_json_kv_string(&j, "unit", unit);
    cu_json_kv_int(&j, "samples", (long)csv->n_rows);
    cu_json_kv_number(&j, "duration_s", csv->col[0].v[csv->n_rows - 1] - csv->col[0].v[0]);
    cu_json_kv_number(&j, "gravity_m_s2", g0);
    if (a->cfc) {
        cu_json_kv_number(&j, "cfc", strtod(a->cfc, NULL));
        cu_json_kv_string(&j, "cfc_padding", a->cfc_pad ? a->cfc_pad : "mirror");
    } else {
        cu_json_kv_null(&j, "cfc");
    }
    json_or_null(&j, "mass_kg", m->force, mass);
    cu_json_kv_number(&j, "peak_accel_g", m->peak_g);
    cu_json_kv_number(&j, "peak_time_s", m->peak_t);
    json_or_null(&j, "clip3ms_accel_g", m->have_clip, m->clip_g);
    json_or_null(&j, "clip3ms_start_s", m->have_clip, m->clip_start);
    json_or_null(&j, "clip3ms_cumulative_accel_g", m->have_clip, m->clip_cum_g);
    cu_json_kv_number(&j, "hic15", m->hic15);
    cu_json_kv_number(&j, "hic15_t1_s", m->hic15_t1);
    cu_json_kv_number(&j, "hic15_t2_s", m->hic15_t2);
    cu_json_kv_number(&j, "hic36", m->hic36);
    cu_json_kv_number(&j, "hic36_t1_s", m->hic36_t1);
    cu_json_kv_number(&j, "hic36_t2_s", m->hic36_t2);
    if (m->force) {
        cu_json_kv_number(&j, "peak_force_N", m->peak_N);
        json_or_null(&j, "clip3ms_force_N", m->have_clip, m->clip_N);
    }
    if (m->T) {
        cu_json_key(&j, "clip_curve");
        cu_json_begin_object(&j);
        const char *keys[3] = {"durations_s", "continuous_g", "cumulative_g"};
        const double *vals[3] = {m->T, m->cc, m->cu};
        for (int q = 0; q < 3; q++) {
            cu_json_key(&j, keys[q]);
            cu_json_begin_array(&j);
            for (size_t k = 0; k < m->nT; k++)
                cu_json_number(&j, vals[q][k]); /* NaN (beyond the signal) -> null */
            cu_json_end_array(&j);
        }
        cu_json_end_object(&j);
    }
    cu_json_end_object(&j); /* ends the line too (pretty mode) */
}

static void print_table(FILE *fp, const metrics_args *a, const cu_csv *csv, size_t col,
                        const char *unit, double mass, const metrics_out *m)
{
    const double *t = csv->col[0].v;
    fprintf(fp, "%s: column '%s' [%s], %zu samples, %.6g .. %.6g s\n", a->file, csv->col[col].name,
            unit, csv->n_rows, t[0], t[csv->n_rows - 1]);
    if (a->cfc)
        fprintf(fp, "  filtered with CFC %s (SAE J211-1), %s padding of %g ms\n", a->cfc,
                a->cfc_pad ? a->cfc_pad : "mirror", 1e3 * CU_CFC_DEFAULT_PAD_S);
    if (m->force)
        fprintf(fp, "  body acceleration a = F / (m g) with m = %g kg\n", mass);
    fprintf(fp, "  %-26s %10.3f g    at %.3f ms\n", "peak", m->peak_g, m->peak_t * 1e3);
    if (m->have_clip) {
        fprintf(fp, "  %-26s %10.3f g    from %.3f ms\n", "clip 3 ms (continuous)", m->clip_g,
                m->clip_start * 1e3);
        fprintf(fp, "  %-26s %10.3f g\n", "clip 3 ms (cumulative)", m->clip_cum_g);
    } else {
        fprintf(fp, "  %-26s %10s      (signal shorter than 3 ms)\n", "clip 3 ms", "n/a");
    }
    fprintf(fp, "  %-26s %10.2f      window %.3f .. %.3f ms\n", "HIC15", m->hic15, m->hic15_t1 * 1e3,
            m->hic15_t2 * 1e3);
    fprintf(fp, "  %-26s %10.2f      window %.3f .. %.3f ms\n", "HIC36", m->hic36, m->hic36_t1 * 1e3,
            m->hic36_t2 * 1e3);
    if (m->force) {
        fprintf(fp, "  %-26s %10.1f N\n", "peak force", m->peak_N);
        if (m->have_clip)
            fprintf(fp, "  %-26s %10.1f N\n", "clip 3 ms force", m->clip_N);
    }
    if (m->T) {
        fprintf(fp, "\n  clip curve: level held for at least T\n  %12s %16s %16s\n", "T [ms]",
                "continuous [g]", "cumulative [g]");
        for (size_t k = 0; k < m->nT; k++) {
            if (isnan(m->cc[k]))
                fprintf(fp, "  %12.4f %16s %16s\n", m->T[k] * 1e3, "-", "-");
            else
                fprintf(fp, "  %12.4f %16.3f %16.3f\n", m->T[k] * 1e3, m->cc[k], m->cu[k]);
        }
    }
}

/* The metrics themselves; CU_OK or an error in err.  A logger's clock far from 0 is the
 * library's to handle (metrics.c, from_origin: times counted from the first sample). */
static cu_status compute(const cu_signal *acc, const cu_signal *force, int want_curve, metrics_out *m,
                         cu_error *err)
{
    double dur = acc->t[acc->n - 1] - acc->t[0];
    m->peak_g = cu_metric_peak(acc, &m->peak_t);
    m->have_clip = dur >= CLIP_T_S;
    cu_status st = CU_OK;
    if (m->have_clip) {
        st = cu_metric_clip_continuous(acc, CLIP_T_S, &m->clip_g, &m->clip_start);
        if (!st)
            st = cu_metric_clip_cumulative(acc, CLIP_T_S, &m->clip_cum_g);
    }
    if (!st)
        st = cu_metric_hic(acc, 0.015, &m->hic15, &m->hic15_t1, &m->hic15_t2);
    if (!st)
        st = cu_metric_hic(acc, 0.036, &m->hic36, &m->hic36_t1, &m->hic36_t2);
    if (!st && force) {
        m->force = 1;
        m->peak_N = cu_metric_peak(force, NULL);
        if (m->have_clip)
            st = cu_metric_clip_continuous(force, CLIP_T_S, &m->clip_N, NULL);
    }
    if (!st && want_curve) {
        st = cu_envelope_grid(NULL, 0, 0, &m->T, &m->nT, err);
        if (!st) {
            m->cc = malloc(m->nT * sizeof *m->cc);
            m->cu = malloc(m->nT * sizeof *m->cu);
            if (!m->cc || !m->cu)
                return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
            st = cu_clip_curve(acc, m->T, m->nT, m->cc, m->cu);
        }
    }
    if (st && err->status == CU_OK)
        cu_error_set(err, st, NULL, 0, 0, NULL, "metrics failed (status %d)", (int)st);
    return st;
}

typedef struct {
    const metrics_args *a;
    const cu_csv *csv;
    size_t col;
    const char *unit;
    double mass, g0;
    const metrics_out *m;
} json_job;

static void write_json_job(FILE *fp, const void *user)
{
    const json_job *k = user;
    write_json(fp, k->a, k->csv, k->col, k->unit, k->mass, k->g0, k->m);
}

int cu_cmd_metrics(int argc, char **argv)
{
    metrics_args a;
    int rc = parse_args(argc, argv, &a);
    if (rc)
        return rc;

    cu_error err;
    cu_error_clear(&err);
    double g0 = 9.81, mass = NAN;
    if (a.gravity && (parse_quantity(a.gravity, "m/s^2", &g0) || !(g0 > 0)))
        return usage_error("metrics: --gravity '%s': expected a value > 0 in m/s^2", a.gravity);
    if (a.mass && (parse_quantity(a.mass, "kg", &mass) || !(mass > 0)))
        return usage_error("metrics: --mass '%s': expected a mass > 0 in kg (80, 80kg or 80 kg)", a.mass);

    cu_csv csv;
    if (cu_csv_read(a.file, &csv, &err) != CU_OK)
        return cu_cli_report_error(&err);
    size_t col = 1;
    if (a.column && cu_csv_column(&csv, a.column, &col, &err) != CU_OK) {
        cu_csv_free(&csv);
        return cu_cli_report_error(&err);
    }
    if (col == 0) {
        cu_error_set(&err, CU_EINPUT, csv.path, csv.header_line, csv.col[0].column, NULL,
                     "column '%s' is the time column", csv.col[0].name);
        cu_csv_free(&csv);
        return cu_cli_report_error(&err);
    }
    const char *unit = a.unit ? a.unit : csv.col[col].unit[0] ? csv.col[col].unit : "g";
    quantity q;
    double factor;
    if (parse_unit(unit, &q, &factor)) {
        if (a.unit)
            cu_error_set(&err, CU_EINPUT, NULL, 0, 0, NULL,
                         "metrics: --unit '%s' not understood (g, m/s^2, N or kN)", unit);
        else
            cu_error_set(&err, CU_EINPUT, csv.path, csv.header_line, csv.col[col].column, NULL,
                         "unit '%s' of column '%s' not understood (g, m/s^2, N or kN; or give --unit)",
                         unit, csv.col[col].name);
        cu_csv_free(&csv);
        return cu_cli_report_error(&err);
    }
    if (q == Q_FORCE && !a.mass) {
        cu_error_set(&err, CU_EINPUT, NULL, 0, 0, NULL,
                     "metrics: column '%s' is a force (%s): --mass M is needed to turn it into an "
                     "acceleration",
                     csv.col[col].name, unit);
        cu_csv_free(&csv);
        return cu_cli_report_error(&err);
    }
    if (q != Q_FORCE && a.mass) {
        cu_error_set(&err, CU_EINPUT, NULL, 0, 0, NULL,
                     "metrics: --mass is for a force column; column '%s' is an acceleration (%s)",
                     csv.col[col].name, unit);
        cu_csv_free(&csv);
        return cu_cli_report_error(&err);
    }

    /* ---- --cfc CLASS [--cfc-pad KIND]: filter the column before the metrics (issue 7) ---- */
    if (a.cfc_pad && !a.cfc) {
        cu_error_set(&err, CU_EINPUT, NULL, 0, 0, NULL, "metrics: --cfc-pad needs --cfc CLASS");
        cu_csv_free(&csv);
        return cu_cli_report_error(&err);
    }
    if (a.cfc) {
        char *end;
        double cls = strtod(a.cfc, &end);
        cu_cfc_padding pad = cu_cfc_padding_default();
        double dt;
        cu_status fst = CU_OK;
        if (*end || !(cls > 0) || !isfinite(cls))
            fst = cu_error_set(&err, CU_EINPUT, NULL, 0, 0, NULL,
                               "metrics: --cfc '%s': expected a channel frequency class > 0 (60, 180, 600, 1000)",
                               a.cfc);
        if (!fst && a.cfc_pad)
            fst = cu_cfc_pad_from_name(a.cfc_pad, &pad.kind, &err);
        /* time stamps written with few digits jitter; 1 % of the step is still one sampling rate */
        if (!fst && (fst = cu_cfc_check_uniform(csv.col[0].v, csv.n_rows, 0.01, &dt, &err)) != CU_OK)
            snprintf(err.file, sizeof err.file, "%s", a.file);
        if (!fst && (fst = cu_cfc_filter(csv.col[col].v, csv.n_rows, dt, cls, pad, csv.col[col].v, &err)) != CU_OK)
            snprintf(err.file, sizeof err.file, "%s", a.file);
        if (fst) {
            cu_csv_free(&csv);
            return cu_cli_report_error(&err);
        }
    }
    /* ---- end of --cfc ---- */

    const size_t n = csv.n_rows;
    double *ag = malloc(n * sizeof *ag), *fN = q == Q_FORCE ? malloc(n * sizeof *fN) : NULL;
    metrics_out m;
    memset(&m, 0, sizeof m);
    if (!ag || (q == Q_FORCE && !fN)) {
        cu_error_set(&err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        rc = cu_cli_report_error(&err);
        goto done;
    }
    for (size_t i = 0; i < n; i++) {
        double v = csv.col[col].v[i] * factor;
        if (q == Q_FORCE) {
            fN[i] = v;
            ag[i] = v / (mass * g0);
        } else {
            ag[i] = q == Q_ACCEL_SI ? v / g0 : v;
        }
    }
    cu_signal acc = {csv.col[0].v, ag, n}, force = {csv.col[0].v, fN, n};
    if (compute(&acc, q == Q_FORCE ? &force : NULL, a.clip_curve, &m, &err) != CU_OK) {
        if (!err.file[0])
            snprintf(err.file, sizeof err.file, "%s", a.file);
        rc = cu_cli_report_error(&err);
        goto done;
    }

    if (a.json && !strcmp(a.json, "-")) {
        write_json(stdout, &a, &csv, col, unit, mass, g0, &m);
    } else {
        if (a.json) {
            /* a set of one file, so that a killed run leaves only a staging directory (fsutil.h) */
            json_job job = {&a, &csv, col, unit, mass, g0, &m};
            cu_outset set;
            cu_outset_begin(&set);
            cu_status st = cu_outset_write(&set, a.json, write_json_job, &job, &err);
            if (!st)
                st = cu_outset_commit(&set, &err);
            if (st)
                rc = cu_cli_report_staged(&set, &err);
            cu_outset_abort(&set);
            if (st)
                goto done;
        }
        print_table(stdout, &a, &csv, col, unit, mass, &m);
    }
done:
    free(ag);
    free(fN);
    free(m.T);
    free(m.cc);
    free(m.cu);
    cu_csv_free(&csv);
    return rc;
}
