/* report_valid.c -- validation against drop tests: the fitted parameters with their confidence
 * intervals, measured against simulated curves of every test, and the ISO/TS 18571 ratings.
 * Present only when the run was given measured data. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_int.h"

static const cu_jval *validation(const cu_rp *r)
{
    const cu_jval *v = cu_rp_find(r, "validation", NULL);
    if (!cu_jv_is(v, CU_JOBJECT))
        v = cu_rp_find(r, "calibration", NULL);
    return cu_jv_is(v, CU_JOBJECT) ? v : NULL;
}

/* A curve {t_s: [...], values: [...]} in ms and the given scale; 0 when absent. */
static size_t curve(cu_rp *r, const cu_jval *c, double scale, double **t_ms, double **y, cu_error *err)
{
    size_t nt, ny;
    double *t = cu_rp_numbers(r, cu_jv_get(c, "t_s"), &nt);
    double *v = cu_rp_numbers(r, cu_jv_get(c, "values"), &ny);
    if (!t || !v || nt != ny || nt < 2)
        return 0;
    *t_ms = cu_rp_alloc(r, nt * sizeof **t_ms, err);
    *y = cu_rp_alloc(r, nt * sizeof **y, err);
    if (!*t_ms || !*y)
        return 0;
    for (size_t i = 0; i < nt; i++) {
        (*t_ms)[i] = t[i] * 1e3;
        (*y)[i] = v[i] * scale;
    }
    return nt;
}

/* The overlay chart of one test (NULL with err clear when the test has no curves to compare);
 * cap gets its caption. */
static cu_chart *overlay(cu_rp *r, const cu_jval *test, char *cap, size_t capsize, cu_error *err)
{
    const char *unit = cu_jv_get_string(test, "unit");
    double scale = 1.0;
    const char *shown = unit ? unit : "";
    if (unit && !strcmp(unit, "N")) {
        scale = 1e-3;
        shown = "kN";
    }
    double *tm, *ym, *ts, *ys;
    size_t nm = curve(r, cu_jv_get(test, "measured"), scale, &tm, &ym, err);
    size_t ns = curve(r, cu_jv_get(test, "simulated"), scale, &ts, &ys, err);
    if (!nm || !ns)
        return NULL;
    cu_chart *c = cu_rp_chart(r, err);
    if (!c)
        return NULL;
    const char *name = cu_jv_get_string(test, "name"), *q = cu_jv_get_string(test, "quantity");
    char title[256];
    snprintf(title, sizeof title, "%s, %s", q ? q : "measured and simulated", name ? name : "");
    cu_series_style meas = cu_series_default(6);
    meas.width_pt = 1.0;
    cu_series_style sim = cu_series_default(0);
    sim.dash = 1;
    if (cu_chart_title(c, title, err) || cu_chart_axis(c, CU_AXIS_X, "Time t", "ms", 0, err) ||
        cu_chart_axis(c, CU_AXIS_Y, q ? q : "Signal", cu_rp_unit(r, shown), 0, err) ||
        cu_chart_line(c, "measured", tm, ym, nm, &meas, err) || cu_chart_line(c, "simulated", ts, ys, ns, &sim, err))
        return NULL;
    double *tn, *yn;
    size_t nn = curve(r, cu_jv_get(test, "nominal"), scale, &tn, &yn, err);
    if (nn) {
        cu_series_style nom = cu_series_default(1);
        nom.dash = 2;
        if (cu_chart_line(c, "before calibration", tn, yn, nn, &nom, err))
            return NULL;
    }
    const cu_jval *rt = cu_jv_get(test, "rating");
    char rv[32];
    snprintf(cap, capsize, "<b>%s</b>: R = %s%s%s", cu_rp_esc(r, name ? name : "?"),
             rt ? cu_rp_num(rv, sizeof rv, cu_jv_get_number(rt, "overall"), 3) : "n/a",
             cu_jv_get_string(rt, "grade") ? " " : "", cu_jv_get_string(rt, "grade") ? cu_jv_get_string(rt, "grade") : "");
    return c;
}

/* The overlays two by two. */
static cu_status overlays(cu_rp *r, const cu_jval *tests, cu_error *err)
{
    cu_chart *pending = NULL;
    char pcap[512] = "", cap[512];
    int pair = 0;
    int nominal = 0;
    for (size_t i = 0; i < cu_jv_size(tests); i++)
        nominal |= cu_jv_get(cu_jv_item(tests, i), "nominal") != NULL;
    char legend[256];
    snprintf(legend, sizeof legend, "measured (solid black) against simulated (dashed)%s; ISO/TS 18571 rating R",
             nominal ? " and the model before calibration (dotted)" : "");
    for (size_t i = 0; i <= cu_jv_size(tests); i++) {
        cu_chart *c = i < cu_jv_size(tests) ? overlay(r, cu_jv_item(tests, i), cap, sizeof cap, err) : NULL;
        if (err->status)
            return err->status;
        if (!c && i < cu_jv_size(tests))
            continue;
        if (pending && (c || i == cu_jv_size(tests))) {
            char name[64], both[1400];
            snprintf(name, sizeof name, "validation-%d", ++pair);
            cu_status st;
            if (c) {
                snprintf(both, sizeof both, "Left %s, right %s: %s.", pcap, cap, legend);
                st = cu_rp_figure_pair(r, pending, c, 185, name, both, err);
                c = NULL;
            } else {
                snprintf(both, sizeof both, "%s: %s.", pcap, legend);
                st = cu_rp_figure(r, pending, 200, name, both, err);
            }
            if (st)
                return st;
            pending = NULL;
        }
        if (c) {
            pending = c;
            snprintf(pcap, sizeof pcap, "%s", cap);
        }
    }
    return CU_OK;
}

static cu_status ratings_table(cu_rp *r, const cu_jval *tests, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 7, err);
    if (!t)
        return err->status;
    cu_status st;
    static const char *const head[7] = {"Test", "Corridor Z", "Phase E_P", "Magnitude E_M", "Slope E_S",
                                        "Overall R", "Grade"};
    for (int j = 0; j < 7; j++)
        if ((st = cu_table_column(t, j, head[j], j == 0 ? 2.0 : 1.0, j == 0 ? CU_ALIGN_LEFT : CU_ALIGN_RIGHT,
                                  j > 0 && j < 6, err)))
            return st;
    static const char *const keys[5] = {"corridor", "phase", "magnitude", "slope", "overall"};
    for (size_t i = 0; i < cu_jv_size(tests); i++) {
        const cu_jval *it = cu_jv_item(tests, i), *rt = cu_jv_get(it, "rating");
        if (!rt)
            continue;
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        const char *name = cu_jv_get_string(it, "name");
        if ((st = cu_table_set(t, row, 0, name ? name : "?", err)))
            return st;
        for (int k = 0; k < 5; k++) {
            char b[32];
            if ((st = cu_table_set(t, row, k + 1, cu_rp_fix(b, sizeof b, cu_jv_get_number(rt, keys[k]), 3), err)))
                return st;
        }
        const char *g = cu_jv_get_string(rt, "grade");
        if ((st = cu_table_set(t, row, 6, g ? g : "\xe2\x80\x94", err)))
            return st;
    }
    if (cu_table_rows(t) == 0)
        return CU_OK;
    return cu_rp_table_block(r, t,
                             "ISO/TS 18571 ratings of every test (weights 0.4 corridor, 0.2 phase, 0.2 magnitude, "
                             "0.2 slope; excellent above 0.94, good above 0.8, fair above 0.58)",
                             err);
}

static cu_status parameters_table(cu_rp *r, const cu_jval *params, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 4, err);
    if (!t)
        return err->status;
    cu_status st;
    if ((st = cu_table_column(t, 0, "Parameter", 2.0, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Nominal", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 2, "Fitted", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 3, "95 % confidence interval", 1.8, CU_ALIGN_RIGHT, 1, err)))
        return st;
    for (size_t i = 0; i < cu_jv_size(params); i++) {
        const cu_jval *p = cu_jv_item(params, i);
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        const char *name = cu_jv_get_string(p, "name"), *unit = cu_jv_get_string(p, "unit");
        char a[32], b[32], c[32], d[32];
        if ((st = cu_table_setf(t, row, 0, err, "%s%s%s", name ? name : "?", unit && *unit ? " / " : "",
                                unit && *unit ? unit : "")) ||
            (st = cu_table_set(t, row, 1, cu_rp_num(a, 32, cu_jv_get_number(p, "nominal"), 4), err)) ||
            (st = cu_table_set(t, row, 2, cu_rp_num(b, 32, cu_jv_get_number(p, "value"), 4), err)) ||
            (st = cu_table_setf(t, row, 3, err, "%s \xe2\x80\xa6 %s", cu_rp_num(c, 32, cu_jv_get_number(p, "ci_low"), 4),
                                cu_rp_num(d, 32, cu_jv_get_number(p, "ci_high"), 4))))
            return st;
    }
    return cu_rp_table_block(r, t, "Calibrated model parameters", err);
}

cu_status cu_rp_validation(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err)
{
    (void)sec;
    *present = 0;
    const cu_jval *v = validation(r);
    const cu_jval *tests = cu_jv_get(v, "tests");
    int measured = 0;
    for (size_t i = 0; i < cu_jv_size(tests); i++)
        measured |= cu_jv_get(cu_jv_item(tests, i), "measured") != NULL || cu_jv_get(cu_jv_item(tests, i), "rating") != NULL;
    if (!measured)
        return CU_OK;
    *present = 1;
    cu_status st;
    if ((st = cu_rp_section_start(r, title, err)))
        return st;
    const char *note = cu_jv_get_string(v, "data_note");
    if ((st = cu_rp_para(r, err,
                         "The lumped model was calibrated against measured drop tests by least squares on the "
                         "parameters below, then each test was compared with the calibrated model: measured and "
                         "simulated curves, and the ISO/TS 18571 objective rating of their agreement.")))
        return st;
    if (note && (st = cu_rp_note(r, err, "<b>About the data:</b> %s", cu_rp_esc(r, note))))
        return st;
    const cu_jval *params = cu_jv_get(v, "parameters");
    if (cu_jv_size(params) && (st = parameters_table(r, params, err)))
        return st;
    if ((st = ratings_table(r, tests, err)))
        return st;
    return overlays(r, tests, err);
}
