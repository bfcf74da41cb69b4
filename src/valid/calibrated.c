/* calibrated.c -- the calibrated model file: write and load (calibrated.h, docs/validation.md). */
#include "calibrated.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config_load.h"
#include "fsutil.h"
#include "version.h"
#include "yamlio.h"

#define TRY(expr)                                                                                   \
    do {                                                                                            \
        cu_status try_st_ = (expr);                                                                 \
        if (try_st_ != CU_OK)                                                                       \
            return try_st_;                                                                         \
    } while (0)

/* Shortest text that reads back as the same double; NaN as null. */
static void num(FILE *fp, double v)
{
    if (!isfinite(v)) {
        fputs(isnan(v) ? "null" : v > 0 ? ".inf" : "-.inf", fp);
        return;
    }
    char buf[40];
    for (int prec = 6; prec <= 17; prec++) {
        snprintf(buf, sizeof buf, "%.*g", prec, v);
        if (strtod(buf, NULL) == v)
            break;
    }
    fputs(buf, fp);
}

static void matrix(FILE *fp, const char *key, const double m[][CU_CAL_NPARAM], int n, int present)
{
    fprintf(fp, "  %s:", key);
    if (!present) {
        fprintf(fp, " null\n");
        return;
    }
    fprintf(fp, "\n");
    for (int a = 0; a < n; a++) {
        fprintf(fp, "    - [");
        for (int b = 0; b < n; b++) {
            if (b)
                fprintf(fp, ", ");
            num(fp, m[a][b]);
        }
        fprintf(fp, "]\n");
    }
}

cu_status cu_calibrated_write(FILE *fp, const cu_validation *vc, const cu_cal_result *r, cu_error *err)
{
    char case_sha[65], cushion_sha[65] = "";
    TRY(cu_sha256_file(vc->path, case_sha, err));
    if (vc->cushion_path[0])
        TRY(cu_sha256_file(vc->cushion_path, cushion_sha, err));
    char (*data_sha)[65] = calloc(vc->n_tests ? vc->n_tests : 1, sizeof *data_sha);
    if (!data_sha)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    for (size_t i = 0; i < vc->n_tests; i++)
        if (cu_sha256_file(vc->test[i].data_path, data_sha[i], err) != CU_OK) {
            free(data_sha);
            return err->status;
        }
    fprintf(fp, "# Calibrated model, written by cushion %s calibrate.  The parameters apply to\n"
                "# nominal_cushion as in the calibration (cu_cal_apply: vent_cd, leakage_area, bulkhead_cd,\n"
                "# funnel_slope replace, exhaust_scale multiplies the vents' coefficient and the leakage).\n"
                "# The covariance holds the estimation error from the records' noise (docs/validation.md);\n"
                "# it does not hold a systematic error of the model's form.\n",
            CU_VERSION);
    fprintf(fp, "calibration:\n  program: ");
    cu_cal_write_yaml_string(fp, "cushion " CU_VERSION);
    fprintf(fp, "\n  case: ");
    cu_cal_write_yaml_string(fp, vc->name);
    fprintf(fp, "\n  case_file: ");
    cu_cal_write_yaml_string(fp, vc->path);
    fprintf(fp, "\n  case_sha256: \"%s\"\n  nominal_cushion_file: ", case_sha);
    if (vc->cushion_path[0]) {
        cu_cal_write_yaml_string(fp, vc->cushion_path);
        fprintf(fp, "\n  nominal_cushion_sha256: \"%s\"\n", cushion_sha);
    } else {
        fprintf(fp, "null\n  nominal_cushion_sha256: null\n");
    }
    fprintf(fp, "  fit_channel: %s\n  weighting: %s\n  data:\n",
            vc->fit_channel == CU_DT_GROUND_FORCE ? "ground_force" : "acceleration",
            vc->weighting == CU_DT_WEIGHT_PEAK ? "peak" : "none");
    for (size_t i = 0; i < vc->n_tests; i++) {
        fprintf(fp, "    - {test: ");
        cu_cal_write_yaml_string(fp, vc->test[i].name);
        fprintf(fp, ", file: ");
        cu_cal_write_yaml_string(fp, vc->test[i].data_path);
        fprintf(fp, ", sha256: \"%s\"}\n", data_sha[i]);
    }
    free(data_sha);
    fprintf(fp, "  parameters:\n");
    for (int a = 0; a < r->n; a++) {
        fprintf(fp, "    - {name: %s, unit: \"%s\", nominal: ", cu_cal_param_name(r->param[a]),
                cu_cal_param_unit(r->param[a]));
        num(fp, r->nominal[a]);
        fprintf(fp, ", value: ");
        num(fp, r->value[a]);
        fprintf(fp, ", std_error: ");
        num(fp, r->std_error[a]);
        fprintf(fp, ", ci_low: ");
        num(fp, r->ci_low[a]);
        fprintf(fp, ", ci_high: ");
        num(fp, r->ci_high[a]);
        fprintf(fp, ", lower: ");
        num(fp, r->lower[a]);
        fprintf(fp, ", upper: ");
        num(fp, r->upper[a]);
        fprintf(fp, ", at_bound: %s", r->at_bound[a] ? "true" : "false");
        if (r->has_records_fit && r->model_form[a]) {
            /* the tests disagree: the hull of the intervals is what a certification carries */
            fprintf(fp, ", tests_disagree: true, hull_low: ");
            num(fp, r->hull_low[a]);
            fprintf(fp, ", hull_high: ");
            num(fp, r->hull_high[a]);
        }
        fprintf(fp, "}\n");
    }
    matrix(fp, "covariance", (const double(*)[CU_CAL_NPARAM])r->cov, r->n, r->identifiable);
    matrix(fp, "correlation", (const double(*)[CU_CAL_NPARAM])r->corr, r->n, r->identifiable);
    fprintf(fp, "  identifiable: %s\n  condition_number: ", r->identifiable ? "true" : "false");
    num(fp, r->condition);
    fprintf(fp, "\n  ci_level: ");
    num(fp, r->ci_level);
    fprintf(fp, "\n  dof_effective: ");
    num(fp, r->dof_eff);
    char warn[2 * CU_CAL_NPARAM * CU_CAL_NPARAM + 4][320];
    int nw = cu_cal_warnings(r, warn, (int)(sizeof warn / sizeof warn[0]));
    fprintf(fp, "\n  warnings:%s\n", nw ? "" : " []");
    for (int k = 0; k < nw; k++) {
        fprintf(fp, "    - ");
        cu_cal_write_yaml_string(fp, warn[k]);
        fprintf(fp, "\n");
    }
    cu_cal_write_cushion_mapping(fp, "nominal_cushion", &vc->cushion, vc->cushion.name);
    cu_cal_write_ambient(fp, &vc->ambient, 17);
    return CU_OK;
}

void cu_calibrated_free(cu_calibrated *c)
{
    if (!c)
        return;
    free(c->data);
    c->data = NULL;
    c->n_data = 0;
}

/* An optional string that may be null: "" then. */
static cu_status opt_string(const cu_ynode *map, const char *key, char *buf, size_t size, cu_error *err)
{
    buf[0] = '\0';
    return cu_ymap_string(map, key, CU_OPTIONAL, buf, size, err);
}

static cu_status read_matrix(const cu_ynode *cal, const char *key, int n, double m[][CU_CAL_NPARAM], int *present,
                             cu_error *err)
{
    cu_ynode node;
    TRY(cu_ymap_get(cal, key, CU_OPTIONAL, &node, err));
    *present = cu_ynode_present(&node);
    for (int a = 0; a < CU_CAL_NPARAM; a++)
        for (int b = 0; b < CU_CAL_NPARAM; b++)
            m[a][b] = NAN;
    if (!*present)
        return CU_OK;
    TRY(cu_ynode_expect(&node, CU_YSEQUENCE, err));
    if (cu_yseq_size(&node) != (size_t)n)
        return cu_ynode_error(&node, err, "expected %d rows (one per parameter), got %zu", n, cu_yseq_size(&node));
    for (int a = 0; a < n; a++) {
        cu_ynode row = cu_yseq_item(&node, (size_t)a);
        TRY(cu_ynode_expect(&row, CU_YSEQUENCE, err));
        if (cu_yseq_size(&row) != (size_t)n)
            return cu_ynode_error(&row, err, "expected %d entries, got %zu", n, cu_yseq_size(&row));
        for (int b = 0; b < n; b++) {
            cu_ynode e = cu_yseq_item(&row, (size_t)b);
            TRY(cu_ynode_number(&e, CU_ANY, &m[a][b], err));
        }
    }
    for (int a = 0; a < n; a++)
        for (int b = 0; b < a; b++)
            if (fabs(m[a][b] - m[b][a]) > 1e-12 * (fabs(m[a][b]) + fabs(m[b][a])) + 1e-300)
                return cu_ynode_error(&node, err, "not symmetric: entry [%d][%d] = %.17g, [%d][%d] = %.17g", a, b,
                                      m[a][b], b, a, m[b][a]);
    return CU_OK;
}

static cu_status calibration_from_node(const cu_ynode *cal, cu_calibrated *c, cu_error *err)
{
    static const char *const keys[] = {"program", "case", "case_file", "case_sha256", "nominal_cushion_file",
                                       "nominal_cushion_sha256", "fit_channel", "weighting", "data", "parameters",
                                       "covariance", "correlation", "identifiable", "condition_number", "ci_level",
                                       "dof_effective", "warnings", NULL};
    static const char *const channels[] = {"ground_force", "acceleration", NULL};
    TRY(cu_ynode_expect(cal, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(cal, keys, err));
    TRY(opt_string(cal, "program", c->program, sizeof c->program, err));
    TRY(cu_ymap_string(cal, "case", CU_REQUIRED, c->case_name, sizeof c->case_name, err));
    TRY(cu_ymap_string(cal, "case_file", CU_REQUIRED, c->case_file, sizeof c->case_file, err));
    TRY(cu_ymap_string(cal, "case_sha256", CU_REQUIRED, c->case_sha256, sizeof c->case_sha256, err));
    TRY(opt_string(cal, "nominal_cushion_file", c->nominal_cushion_file, sizeof c->nominal_cushion_file, err));
    TRY(opt_string(cal, "nominal_cushion_sha256", c->nominal_cushion_sha256, sizeof c->nominal_cushion_sha256, err));
    int ch = 0;
    TRY(cu_ymap_enum(cal, "fit_channel", CU_OPTIONAL, channels, &ch, err));
    c->fit_channel = ch == 1 ? CU_DT_ACCEL : CU_DT_GROUND_FORCE;

    cu_ynode data;
    TRY(cu_ymap_get(cal, "data", CU_REQUIRED, &data, err));
    TRY(cu_ynode_expect(&data, CU_YSEQUENCE, err));
    c->n_data = cu_yseq_size(&data);
    c->data = calloc(c->n_data ? c->n_data : 1, sizeof *c->data);
    if (!c->data)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    for (size_t i = 0; i < c->n_data; i++) {
        static const char *const dkeys[] = {"test", "file", "sha256", NULL};
        cu_ynode d = cu_yseq_item(&data, i);
        TRY(cu_ynode_expect(&d, CU_YMAPPING, err));
        TRY(cu_ymap_check_keys(&d, dkeys, err));
        TRY(cu_ymap_string(&d, "test", CU_REQUIRED, c->data[i].test, sizeof c->data[i].test, err));
        TRY(cu_ymap_string(&d, "file", CU_REQUIRED, c->data[i].file, sizeof c->data[i].file, err));
        TRY(cu_ymap_string(&d, "sha256", CU_REQUIRED, c->data[i].sha256, sizeof c->data[i].sha256, err));
    }

    cu_ynode par;
    TRY(cu_ymap_get(cal, "parameters", CU_REQUIRED, &par, err));
    TRY(cu_ynode_expect(&par, CU_YSEQUENCE, err));
    size_t np = cu_yseq_size(&par);
    if (np < 1 || np > CU_CAL_NPARAM)
        return cu_ynode_error(&par, err, "expected 1 to %d parameters, got %zu", CU_CAL_NPARAM, np);
    c->n = (int)np;
    int seen[CU_CAL_NPARAM] = {0};
    for (int a = 0; a < c->n; a++) {
        static const char *const pkeys[] = {"name",  "unit",     "nominal",        "value",    "std_error",
                                            "ci_low", "ci_high", "lower",          "upper",    "at_bound",
                                            "tests_disagree", "hull_low", "hull_high", NULL};
        cu_ynode p = cu_yseq_item(&par, (size_t)a);
        TRY(cu_ynode_expect(&p, CU_YMAPPING, err));
        TRY(cu_ymap_check_keys(&p, pkeys, err));
        char name[64];
        TRY(cu_ymap_string(&p, "name", CU_REQUIRED, name, sizeof name, err));
        cu_cal_param id[CU_CAL_NPARAM];
        int k = 0;
        cu_error e2;
        cu_ynode pn;
        TRY(cu_ymap_get(&p, "name", CU_REQUIRED, &pn, err));
        if (cu_cal_parse_list(name, id, &k, &e2) != CU_OK || k != 1)
            return cu_ynode_error(&pn, err, "unknown parameter '%s' (known: exhaust_scale, vent_cd, leakage_area, "
                                  "bulkhead_cd, funnel_slope)", name);
        if (seen[id[0]])
            return cu_ynode_error(&pn, err, "'%s' is listed twice", cu_cal_param_name(id[0]));
        seen[id[0]] = 1;
        c->param[a] = id[0];
        TRY(cu_ymap_number(&p, "lower", CU_REQUIRED, CU_ANY, &c->lower[a], err));
        TRY(cu_ymap_number(&p, "upper", CU_REQUIRED, CU_RANGE(c->lower[a], INFINITY, 0), &c->upper[a], err));
        TRY(cu_ymap_number(&p, "nominal", CU_REQUIRED, CU_ANY, &c->nominal[a], err));
        TRY(cu_ymap_number(&p, "value", CU_REQUIRED, CU_RANGE(c->lower[a], c->upper[a], 0), &c->value[a], err));
        c->std_error[a] = NAN;
        TRY(cu_ymap_number(&p, "std_error", CU_OPTIONAL, CU_NONNEG, &c->std_error[a], err));
        c->tests_disagree[a] = 0;
        TRY(cu_ymap_bool(&p, "tests_disagree", CU_OPTIONAL, &c->tests_disagree[a], err));
        c->hull_low[a] = c->hull_high[a] = NAN;
        if (c->tests_disagree[a]) {
            /* inside the parameter's bounds: a hull past them would put coefficients no cushion has
             * into a certification */
            TRY(cu_ymap_number(&p, "hull_low", CU_REQUIRED, CU_RANGE(c->lower[a], c->value[a], 0), &c->hull_low[a],
                               err));
            TRY(cu_ymap_number(&p, "hull_high", CU_REQUIRED, CU_RANGE(c->value[a], c->upper[a], 0), &c->hull_high[a],
                               err));
        }
    }
    int present;
    TRY(cu_ymap_bool(cal, "identifiable", CU_REQUIRED, &c->identifiable, err));
    TRY(read_matrix(cal, "covariance", c->n, c->cov, &present, err));
    if (c->identifiable && !present) {
        cu_ynode cv;
        cu_ymap_get(cal, "covariance", CU_OPTIONAL, &cv, err);
        return cu_ynode_error(&cv, err, "an identifiable calibration needs its covariance");
    }
    for (int a = 0; a < c->n && present; a++)
        if (!(c->cov[a][a] >= 0)) {
            cu_ynode cv;
            cu_ymap_get(cal, "covariance", CU_OPTIONAL, &cv, err);
            return cu_ynode_error(&cv, err, "negative variance %.6g of %s", c->cov[a][a], cu_cal_param_name(c->param[a]));
        }
    TRY(read_matrix(cal, "correlation", c->n, c->corr, &present, err));
    c->condition = c->ci_level = c->dof_eff = NAN;
    TRY(cu_ymap_number(cal, "condition_number", CU_OPTIONAL, CU_ANY, &c->condition, err));
    TRY(cu_ymap_number(cal, "ci_level", CU_OPTIONAL, CU_RANGE(0, 1, CU_MIN_EXCL | CU_MAX_EXCL), &c->ci_level, err));
    TRY(cu_ymap_number(cal, "dof_effective", CU_OPTIONAL, CU_POSITIVE, &c->dof_eff, err));
    return CU_OK;
}

cu_status cu_calibrated_load(const char *path, cu_calibrated *c, cu_error *err)
{
    static const char *const keys[] = {"calibration", "nominal_cushion", "ambient", NULL};
    cu_error_clear(err);
    memset(c, 0, sizeof *c);
    snprintf(c->path, sizeof c->path, "%s", path);
    cu_ydoc *doc;
    TRY(cu_yaml_load(path, NULL, &doc, err));
    cu_ynode root = cu_yaml_root(doc), cal, cus, amb;
    cu_status st = cu_ynode_expect(&root, CU_YMAPPING, err);
    if (!st)
        st = cu_ymap_check_keys(&root, keys, err);
    if (!st)
        st = cu_ymap_get(&root, "calibration", CU_REQUIRED, &cal, err);
    if (!st)
        st = calibration_from_node(&cal, c, err);
    if (!st)
        st = cu_ymap_get(&root, "nominal_cushion", CU_REQUIRED, &cus, err);
    if (!st)
        st = cu_cushion_from_node(&cus, &c->nominal_cushion, err);
    cu_ambient_default(&c->ambient);
    if (!st)
        st = cu_ymap_get(&root, "ambient", CU_OPTIONAL, &amb, err);
    if (!st)
        st = cu_ambient_from_node(&amb, &c->ambient, err);
    cu_yaml_free(doc);
    if (st) {
        cu_calibrated_free(c);
        return st;
    }
    cu_cal_apply(&c->nominal_cushion, c->param, c->value, c->n, &c->cushion);
    return CU_OK;
}
