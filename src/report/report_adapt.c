/* report_adapt.c -- the adaptive cushion: heat maps of the passive, optimal and robust clip
 * acceleration over (m, v), the reduction against passive, the robust step surface with the
 * adaptation areas (paper Fig. 11-13), the settings table; and the sensitivity studies (sphere vs
 * plate, centre vs wall: paper Fig. 14-17). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adapt.h"
#include "report_int.h"
#include "units.h"

/* ---- finding the data ------------------------------------------------------------------- */

typedef struct {
    double *m, *v;
    size_t nm, nv;
} grid;

static int read_grid(cu_rp *r, const cu_jval *a, grid *g)
{
    const cu_jval *gr = cu_jv_get(a, "grid");
    if (!gr)
        gr = a;
    g->m = cu_rp_numbers(r, cu_jv_get(gr, "mass_kg"), &g->nm);
    g->v = cu_rp_numbers(r, cu_jv_get(gr, "velocity_m_s"), &g->nv);
    if (!g->m || !g->v)
        return 0;
    for (size_t i = 1; i < g->nm; i++)
        if (!(g->m[i] > g->m[i - 1]))
            return 0;
    for (size_t j = 1; j < g->nv; j++)
        if (!(g->v[j] > g->v[j - 1]))
            return 0;
    return 1;
}

/* A map over the grid, z[j * nm + i] at (m[i], v[j]): a flat array of nm * nv numbers, or an
 * array of nv rows of nm numbers.  NULL when absent or of the wrong size. */
static double *read_map(cu_rp *r, const cu_jval *maps, const char *key, const grid *g, double scale, cu_error *err)
{
    const cu_jval *z = cu_jv_get(maps, key);
    if (!cu_jv_is(z, CU_JARRAY))
        return NULL;
    size_t need = g->nm * g->nv;
    double *out = cu_rp_alloc(r, need * sizeof *out, err);
    if (!out)
        return NULL;
    if (cu_jv_size(z) == need && !cu_jv_is(cu_jv_item(z, 0), CU_JARRAY)) {
        for (size_t k = 0; k < need; k++)
            out[k] = cu_jv_number(cu_jv_item(z, k)) * scale;
        return out;
    }
    if (cu_jv_size(z) != g->nv)
        return NULL;
    for (size_t j = 0; j < g->nv; j++) {
        const cu_jval *row = cu_jv_item(z, j);
        if (cu_jv_size(row) != g->nm)
            return NULL;
        for (size_t i = 0; i < g->nm; i++)
            out[j * g->nm + i] = cu_jv_number(cu_jv_item(row, i)) * scale;
    }
    return out;
}

static void finite_range(const double *z, size_t n, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    for (size_t k = 0; k < n; k++)
        if (isfinite(z[k])) {
            *lo = fmin(*lo, z[k]);
            *hi = fmax(*hi, z[k]);
        }
}

static cu_chart *map_chart(cu_rp *r, const grid *g, const double *z, const char *title, const char *bar,
                           const char *unit, double zlo, double zhi, cu_error *err)
{
    cu_chart *c = cu_rp_chart(r, err);
    if (!c || cu_chart_title(c, title, err) || cu_chart_axis(c, CU_AXIS_X, "Body mass m", "kg", 0, err) ||
        cu_chart_axis(c, CU_AXIS_Y, "Impact speed v", "m/s", 0, err) ||
        cu_chart_heatmap(c, g->m, g->nm, g->v, g->nv, z, bar, unit, err))
        return NULL;
    if (isfinite(zlo) && isfinite(zhi) && zhi > zlo && cu_chart_heatmap_range(c, zlo, zhi, err))
        return NULL;
    return c;
}

/* The adaptation areas: [m_lo, m_hi] x [v_lo, v_hi] and the opening of each. */
typedef struct {
    double m0, m1, v0, v1, opening, area_m2, worst_g, worst_clear_m;
    const char *governing, *printed, *violated;
    int safe;
} area;

/* The worst case with its error bar from an area's "worst_*" object (value, error). */
static double worst_bound(const cu_jval *it, const char *key, int up)
{
    const cu_jval *w = cu_jv_get(it, key);
    double v = cu_jv_get_number(w, "value"), e = cu_jv_get_number(w, "error");
    if (!isfinite(e))
        e = 0.0;
    return up ? v + e : v - e;
}

static int read_areas(cu_rp *r, const cu_jval *a, area **out, cu_error *err)
{
    const cu_jval *list = cu_jv_get(a, "areas");
    size_t n = cu_jv_size(list);
    *out = NULL;
    if (!n)
        return 0;
    area *ar = cu_rp_alloc(r, n * sizeof *ar, err);
    if (!ar)
        return -1;
    int k = 0;
    for (size_t i = 0; i < n; i++) {
        const cu_jval *it = cu_jv_item(list, i);
        const cu_jval *m = cu_jv_get(it, "mass_kg"), *v = cu_jv_get(it, "velocity_m_s");
        area x;
        x.m0 = cu_jv_number(cu_jv_item(m, 0));
        x.m1 = cu_jv_number(cu_jv_item(m, 1));
        x.v0 = cu_jv_number(cu_jv_item(v, 0));
        x.v1 = cu_jv_number(cu_jv_item(v, 1));
        x.opening = cu_jv_get_number(it, "opening");
        x.area_m2 = cu_jv_get_number(it, "area_m2");
        x.worst_g = worst_bound(it, "worst_accel", 1);
        x.worst_clear_m = worst_bound(it, "worst_clearance", 0);
        x.governing = cu_jv_get_string(it, "governing");
        x.printed = cu_jv_get_string(it, "printed_opening");
        x.violated = cu_jv_get_string(it, "violated");
        x.safe = cu_jv_bool(cu_jv_get(it, "placard_safe"), 0); /* absent (an older file): not shown as safe */
        if (!isfinite(x.m0) || !isfinite(x.m1) || !isfinite(x.v0) || !isfinite(x.v1) || !isfinite(x.opening))
            continue;
        ar[k++] = x;
    }
    *out = ar;
    return k;
}

static cu_status area_outlines(cu_rp *r, cu_chart *c, const area *ar, int n, cu_error *err)
{
    cu_series_style sty = {.colour = 6, .dash = 0, .width_pt = 0.9};
    for (int k = 0; k < n; k++) {
        double *x = cu_rp_alloc(r, 5 * sizeof *x, err), *y = cu_rp_alloc(r, 5 * sizeof *y, err);
        if (!x || !y)
            return err->status;
        double xs[5] = {ar[k].m0, ar[k].m1, ar[k].m1, ar[k].m0, ar[k].m0};
        double ys[5] = {ar[k].v0, ar[k].v0, ar[k].v1, ar[k].v1, ar[k].v0};
        memcpy(x, xs, sizeof xs);
        memcpy(y, ys, sizeof ys);
        cu_status st = cu_chart_line(c, k == 0 ? "adaptation area" : NULL, x, y, 5, &sty, err);
        if (st)
            return st;
    }
    return CU_OK;
}

static int cmp_dbl(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Sorted distinct values of v[0..n) in place; returns their count. */
static int distinct(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_dbl);
    int k = 0;
    for (int i = 0; i < n; i++)
        if (k == 0 || v[i] != v[k - 1])
            v[k++] = v[i];
    return k;
}

int cu_rp_step_grid(const double (*box)[4], const double *value, int n, double *me, int *nm, double *ve, int *nv,
                    double *z, int cap)
{
    if (n < 1 || 2 * n > cap)
        return -1;
    for (int k = 0; k < n; k++) {
        me[2 * k] = box[k][0];
        me[2 * k + 1] = box[k][1];
        ve[2 * k] = box[k][2];
        ve[2 * k + 1] = box[k][3];
    }
    *nm = distinct(me, 2 * n);
    *nv = distinct(ve, 2 * n);
    if (*nm < 2 || *nv < 2 || (*nm - 1) * (*nv - 1) > cap)
        return -1;
    for (int j = 0; j + 1 < *nv; j++)
        for (int i = 0; i + 1 < *nm; i++) {
            /* the area holding the cell's centre; areas tile without overlap, so one at most */
            double cm = 0.5 * (me[i] + me[i + 1]), cv = 0.5 * (ve[j] + ve[j + 1]);
            double v = NAN;
            for (int k = 0; k < n && isnan(v); k++)
                if (cm > box[k][0] && cm < box[k][1] && cv > box[k][2] && cv < box[k][3])
                    v = value[k];
            z[j * (*nm - 1) + i] = v;
        }
    return 0;
}

/* The robust step surface over the adaptation areas themselves: colours change exactly at the
 * areas' edges (a map sampled on its own grid changes colour midway between grid points). */
static cu_chart *step_chart(cu_rp *r, const area *ar, int na, cu_error *err)
{
    int cap = 4 * na + 4;
    double (*box)[4] = cu_rp_alloc(r, (size_t)na * sizeof *box, err);
    double *val = cu_rp_alloc(r, (size_t)na * sizeof *val, err), *me = cu_rp_alloc(r, (size_t)cap * sizeof *me, err);
    double *ve = cu_rp_alloc(r, (size_t)cap * sizeof *ve, err);
    double *z = cu_rp_alloc(r, (size_t)cap * (size_t)cap * sizeof *z, err);
    if (!box || !val || !me || !ve || !z)
        return NULL;
    for (int k = 0; k < na; k++) {
        box[k][0] = ar[k].m0;
        box[k][1] = ar[k].m1;
        box[k][2] = ar[k].v0;
        box[k][3] = ar[k].v1;
        /* the opening in % to 0.1, as the settings table prints it; an unsafe area has none */
        val[k] = ar[k].safe ? round(ar[k].opening * 1000.0) / 10.0 : NAN;
    }
    int nm, nv;
    if (cu_rp_step_grid((const double (*)[4])box, val, na, me, &nm, ve, &nv, z, cap * cap)) {
        cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "the adaptation areas do not form a grid of boxes");
        return NULL;
    }
    cu_chart *c = cu_rp_chart(r, err);
    if (!c || cu_chart_title(c, "Robust vent opening (step surface)", err) ||
        cu_chart_axis(c, CU_AXIS_X, "Body mass m", "kg", 0, err) ||
        cu_chart_axis(c, CU_AXIS_Y, "Impact speed v", "m/s", 0, err) ||
        cu_chart_heatmap_edges(c, me, (size_t)(nm - 1), ve, (size_t)(nv - 1), z, "Vent opening", "%", err))
        return NULL;
    return c;
}

static cu_status areas_table(cu_rp *r, const area *ar, int n, double delta, double eps, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 6, err);
    if (!t)
        return err->status;
    cu_status st;
    if ((st = cu_table_column(t, 0, "Body mass / kg", 1.2, CU_ALIGN_LEFT, 1, err)) ||
        (st = cu_table_column(t, 1, "Impact speed / (m/s)", 1.3, CU_ALIGN_LEFT, 1, err)) ||
        (st = cu_table_column(t, 2, "Vent opening", 0.9, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 3, "Worst 3 ms clip", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 4, "Worst clearance", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 5, "Governing", 1.3, CU_ALIGN_LEFT, 0, err)))
        return st;
    cu_table_font_size(t, 7.6);
    for (int k = 0; k < n; k++) {
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        char gov[160];
        if (ar[k].safe)
            snprintf(gov, sizeof gov, "%s", ar[k].governing ? ar[k].governing : "\xe2\x80\x94");
        else
            snprintf(gov, sizeof gov, "NO SAFE SETTING (violates %s)",
                     ar[k].violated && *ar[k].violated ? ar[k].violated : "a criterion");
        for (char *p = gov; *p; p++)
            if (*p == '_')
                *p = ' ';
        if ((st = cu_table_setf(t, row, 0, err, "%.4g \xe2\x80\x93 %.4g", ar[k].m0, ar[k].m1)) ||
            (st = cu_table_setf(t, row, 1, err, "%.3g \xe2\x80\x93 %.3g", ar[k].v0, ar[k].v1)) ||
            (st = ar[k].safe && ar[k].printed ? cu_table_set(t, row, 2, ar[k].printed, err)
                                              : cu_table_set(t, row, 2, "none", err)) ||
            /* bounds (error bar included), rounded toward the unsafe figure: up for the
             * acceleration, down for the clearance */
            (st = isfinite(ar[k].worst_g) ? cu_table_setf(t, row, 3, err, "%.3g g", cu_round_safe(ar[k].worst_g, 3, 1))
                                          : cu_table_set(t, row, 3, "n/a", err)) ||
            (st = isfinite(ar[k].worst_clear_m)
                      ? cu_table_setf(t, row, 4, err, "%.3g m", cu_round_safe(ar[k].worst_clear_m, 3, 0))
                      : cu_table_set(t, row, 4, "n/a", err)) ||
            (st = cu_table_set(t, row, 5, gov, err)))
            return st;
    }
    char cap[256], x[32], y[32];
    if (isfinite(delta) && isfinite(eps))
        snprintf(cap, sizeof cap,
                 "The settings table: one vent opening per adaptation area, valid for estimates within "
                 "\xc2\xb1%s kg and \xc2\xb1%s m/s of the area",
                 cu_rp_num(x, sizeof x, delta, 2), cu_rp_num(y, sizeof y, eps, 2));
    else
        snprintf(cap, sizeof cap, "The settings table: one vent opening per adaptation area");
    return cu_rp_table_block(r, t, cap, err);
}

cu_status cu_rp_adaptation(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err)
{
    (void)sec;
    *present = 0;
    const cu_jval *a = cu_rp_adaptation_data(r);
    if (!a)
        return CU_OK;
    grid g = {0};
    int have_grid = read_grid(r, a, &g);
    const cu_jval *maps = cu_jv_get(a, "maps");
    /* the clip maps: passive, vents closed (a second reference), optimal, robust */
    enum { NCLIP = 4, NRED = 3 };
    static const char *const clip_key[NCLIP] = {"passive_clip_accel_g", "closed_clip_accel_g", "optimal_clip_accel_g",
                                                "robust_clip_accel_g"};
    static const char *const clip_title[NCLIP] = {"Passive cushion: 3 ms clip acceleration",
                                                  "Vents closed: 3 ms clip acceleration",
                                                  "Optimal setting (Eq. 2): 3 ms clip acceleration",
                                                  "Robust setting (Eq. 3-4): 3 ms clip acceleration"};
    static const char *const clip_png[NCLIP] = {"adaptation-passive", "adaptation-closed", "adaptation-optimal",
                                                "adaptation-robust"};
    static const char *const red_key[NRED] = {"optimal_reduction", "robust_reduction", "optimal_reduction_vs_closed"};
    static const char *const red_title[NRED] = {"Reduction of the clip force, optimal against passive",
                                                "Reduction of the clip force, robust against passive",
                                                "Reduction of the clip force, optimal against vents closed"};
    static const char *const red_png[NRED] = {"adaptation-reduction-optimal", "adaptation-reduction-robust",
                                              "adaptation-reduction-optimal-closed"};
    static const char *const red_fig[NRED] = {" (paper Fig. 11)", " (paper Fig. 13)", ""};
    static const char *const red_ref[NRED] = {"passive", "passive", "closed"};
    double *clip[NCLIP] = {NULL}, *red[NRED] = {NULL}, *steps = NULL;
    int unsafe = 0;
    if (have_grid) {
        for (int k = 0; k < NCLIP; k++)
            clip[k] = read_map(r, maps, clip_key[k], &g, 1, err);
        for (int k = 0; k < NRED; k++)
            red[k] = read_map(r, maps, red_key[k], &g, 100, err);
        steps = read_map(r, maps, "robust_opening", &g, 100, err);
        double *ok = read_map(r, maps, "passive_ok", &g, 1, err);
        if (err->status == CU_ENOMEM)
            return CU_ENOMEM;
        /* a vent is set to 0.1 %: optimiser noise below that is not a setting of its own */
        for (size_t k = 0; steps && k < g.nm * g.nv; k++)
            if (isfinite(steps[k]))
                steps[k] = round(steps[k] * 10.0) / 10.0;
        /* where the passive vent is not safe, a reduction against it means nothing: no data */
        for (size_t k = 0; ok && k < g.nm * g.nv; k++)
            if (ok[k] == 0) {
                unsafe++;
                for (int q = 0; q < 2; q++)
                    if (red[q])
                        red[q][k] = NAN;
            }
    }
    area *ar;
    int na = read_areas(r, a, &ar, err);
    if (na < 0)
        return err->status;
    int any = na > 0 || steps;
    for (int k = 0; k < NCLIP; k++)
        any |= clip[k] != NULL;
    for (int k = 0; k < NRED; k++)
        any |= red[k] != NULL;
    if (!any)
        return CU_OK;
    *present = 1;
    cu_status st;
    if ((st = cu_rp_section_start(r, title, err)))
        return st;
    double delta = cu_jv_get_number(a, "delta_kg"), eps = cu_jv_get_number(a, "epsilon_m_s");
    char d1[32], d2[32];
    if ((st = cu_rp_para(r, err,
                         "The adaptive cushion sets its vents before the jump from an estimated body mass and "
                         "impact speed. The <i>optimal</i> setting (paper Eq. 2) minimises the 3 ms clip of the "
                         "contact force for a known mass and speed; the <i>robust</i> setting (Eq. 3-4) is one vent "
                         "opening per adaptation area that holds for every estimate within the estimation errors "
                         "%s%s%s%s%s; the <i>passive</i> cushion has one fixed vent chosen for the worst case of the "
                         "domain. All three keep the body off the ground.",
                         isfinite(delta) ? "(\xc2\xb1" : "", isfinite(delta) ? cu_rp_num(d1, 32, delta, 2) : "",
                         isfinite(delta) ? " kg, \xc2\xb1" : "", isfinite(eps) ? cu_rp_num(d2, 32, eps, 2) : "",
                         isfinite(delta) && isfinite(eps) ? " m/s)" : "")))
        return st;

    /* one colour scale for every clip map, so they compare by colour */
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < NCLIP; k++)
        if (clip[k]) {
            double a0, a1;
            finite_range(clip[k], g.nm * g.nv, &a0, &a1);
            lo = fmin(lo, a0);
            hi = fmax(hi, a1);
        }
    int nmaps = 0;
    for (int k = 0; k < NCLIP; k++) {
        if (!clip[k])
            continue;
        if (nmaps == 0 && (st = cu_pdfdoc_heading(r->doc, 2, "Clip acceleration over mass and speed", err)))
            return st;
        cu_chart *c = map_chart(r, &g, clip[k], clip_title[k], "3 ms clip", "g", lo, hi, err);
        if (!c)
            return err->status;
        int robust = k == NCLIP - 1 && na > 0;
        if (robust && (st = area_outlines(r, c, ar, na, err)))
            return st;
        if (robust)
            cu_chart_legend(c, CU_LEGEND_BELOW);
        char cap[768], extra[160] = "";
        if (k == 0 && unsafe)
            snprintf(extra, sizeof extra, "; at %d of the %zu points the passive vent lets the body reach the ground or "
                     "the cushion tip",
                     unsafe, g.nm * g.nv);
        snprintf(cap, sizeof cap, "%s over body mass and impact speed; the same colour scale in every map%s%s.",
                 clip_title[k], robust ? "; black: the adaptation areas" : "", extra);
        if ((st = cu_rp_figure(r, c, 235, clip_png[k], cap, err)))
            return st;
        nmaps++;
    }
    int nred = 0;
    for (int k = 0; k < NRED; k++) {
        if (!red[k])
            continue;
        if (nred++ == 0 && (st = cu_pdfdoc_heading(r->doc, 2, "Reduction against the reference cushions", err)))
            return st;
        double a0, a1;
        finite_range(red[k], g.nm * g.nv, &a0, &a1);
        cu_chart *c = map_chart(r, &g, red[k], red_title[k], "Reduction", "%", fmin(a0, 0.0), a1, err);
        if (!c)
            return err->status;
        char cap[768], x0[32], x1[32];
        snprintf(cap, sizeof cap,
                 "%s%s: 100 %% \xc3\x97 (1 \xe2\x88\x92 F/F<sub>%s</sub>) of the 3 ms clip force; from %s %% to "
                 "%s %% over the domain%s.",
                 red_title[k], red_fig[k], red_ref[k], cu_rp_num(x0, 32, a0, 3), cu_rp_num(x1, 32, a1, 3),
                 k < 2 && unsafe ? "; hatched: the passive vent is not safe there, so there is nothing to compare" : "");
        if ((st = cu_rp_figure(r, c, 225, red_png[k], cap, err)))
            return st;
    }
    if (steps) {
        if ((st = cu_pdfdoc_heading(r->doc, 2, "Robust vent settings", err)))
            return st;
        cu_chart *c = na > 0 ? step_chart(r, ar, na, err)
                             : map_chart(r, &g, steps, "Robust vent opening (step surface)", "Vent opening", "%",
                                         NAN, NAN, err);
        if (!c)
            return err->status;
        /* one cell per area: each area's value at its centre, clear of the outlines on its edges,
         * also when there are too many levels for one label per level */
        cu_chart_heatmap_style(c, 1, na > 0, -1);
        if (na > 0 && (st = area_outlines(r, c, ar, na, err)))
            return st;
        cu_chart_legend(c, CU_LEGEND_BELOW);
        if ((st = cu_rp_figure(r, c, 240, "adaptation-robust-steps",
                               "The robust vent opening over body mass and impact speed (paper Fig. 12): one "
                               "setting per adaptation area, each area outlined; where enlarged areas overlap the "
                               "smallest opening applies (Eq. 4).",
                               err)))
            return st;
    }
    if (na > 0 && (st = areas_table(r, ar, na, delta, eps, err)))
        return st;
    return CU_OK;
}

/* ---- sensitivity ------------------------------------------------------------------------ */

/* studies: [{title, caption, x: {name, unit, values: [...]}, y: {name, unit},
 *            series: [{label, values: [...]}]}] and tables: [{title, columns: [...], rows: [[...]]}] */
static cu_status study_chart(cu_rp *r, const cu_jval *s, int index, cu_error *err)
{
    const cu_jval *x = cu_jv_get(s, "x"), *y = cu_jv_get(s, "y"), *series = cu_jv_get(s, "series");
    size_t nx;
    double *xv = cu_rp_numbers(r, cu_jv_get(x, "values"), &nx);
    if (!xv || nx < 2 || cu_jv_size(series) == 0)
        return CU_OK;
    cu_chart *c = cu_rp_chart(r, err);
    if (!c)
        return err->status;
    const char *title = cu_jv_get_string(s, "title");
    cu_status st;
    if ((st = cu_chart_title(c, title, err)) ||
        (st = cu_chart_axis(c, CU_AXIS_X, cu_jv_get_string(x, "name"), cu_rp_unit(r, cu_jv_get_string(x, "unit")), 0,
                            err)) ||
        (st = cu_chart_axis(c, CU_AXIS_Y, cu_jv_get_string(y, "name"), cu_rp_unit(r, cu_jv_get_string(y, "unit")), 0,
                            err)))
        return st;
    static const cu_marker MK[] = {CU_MARKER_CIRCLE, CU_MARKER_SQUARE, CU_MARKER_TRIANGLE, CU_MARKER_DIAMOND};
    int lines = 0;
    for (size_t k = 0; k < cu_jv_size(series); k++) {
        const cu_jval *sv = cu_jv_item(series, k);
        size_t n;
        double *yv = cu_rp_numbers(r, cu_jv_get(sv, "values"), &n);
        if (!yv || n != nx)
            continue;
        cu_series_style sty = cu_series_default(lines);
        sty.marker = MK[lines % 4];
        if ((st = cu_chart_line(c, cu_jv_get_string(sv, "label"), xv, yv, n, &sty, err)))
            return st;
        lines++;
    }
    if (!lines)
        return CU_OK;
    /* curves that differ only by optimiser noise would get an axis of 0.0799988 to 0.08: show
     * them on an axis of 10 % either side instead */
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < cu_jv_size(series); k++) {
        size_t n;
        double *yv = cu_rp_numbers(r, cu_jv_get(cu_jv_item(series, k), "values"), &n);
        for (size_t i = 0; yv && i < n; i++)
            if (isfinite(yv[i])) {
                lo = fmin(lo, yv[i]);
                hi = fmax(hi, yv[i]);
            }
    }
    double mag = fmax(fabs(lo), fabs(hi));
    if (isfinite(lo) && mag > 0 && hi - lo < 1e-3 * mag &&
        (st = cu_chart_axis_range(c, CU_AXIS_Y, lo >= 0 ? fmax(0.0, 0.9 * lo) : 1.1 * lo, 1.1 * hi, err)))
        return st;
    cu_chart_legend(c, CU_LEGEND_BELOW);
    const char *caption = cu_jv_get_string(s, "caption");
    char name[64];
    snprintf(name, sizeof name, "sensitivity-%d", index + 1);
    return cu_rp_figure(r, c, 220, name, cu_rp_esc(r, caption ? caption : title ? title : ""), err);
}

static cu_status generic_table(cu_rp *r, const cu_jval *tb, cu_error *err)
{
    const cu_jval *cols = cu_jv_get(tb, "columns"), *rows = cu_jv_get(tb, "rows");
    int nc = (int)cu_jv_size(cols);
    if (nc < 1 || nc > 12 || cu_jv_size(rows) == 0)
        return CU_OK;
    cu_table *t = cu_rp_table(r, nc, err);
    if (!t)
        return err->status;
    cu_status st;
    for (int j = 0; j < nc; j++)
        if ((st = cu_table_column(t, j, cu_rp_unit(r, cu_jv_string(cu_jv_item(cols, (size_t)j))), j == 0 ? 1.6 : 1.0,
                                  j == 0 ? CU_ALIGN_LEFT : CU_ALIGN_RIGHT, j > 0, err)))
            return st;
    cu_table_font_size(t, 7.2);
    for (size_t i = 0; i < cu_jv_size(rows); i++) {
        const cu_jval *row = cu_jv_item(rows, i);
        int k = cu_table_add_row(t);
        if (k < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        for (int j = 0; j < nc && (size_t)j < cu_jv_size(row); j++) {
            const cu_jval *v = cu_jv_item(row, (size_t)j);
            char buf[256];
            if (cu_jv_is_number(v))
                snprintf(buf, sizeof buf, "%.4g", cu_jv_number(v));
            else if (cu_jv_string(v))
                snprintf(buf, sizeof buf, "%s", cu_jv_string(v));
            else if (cu_jv_is(v, CU_JBOOL))
                snprintf(buf, sizeof buf, "%s", cu_jv_bool(v, 0) ? "yes" : "no");
            else
                snprintf(buf, sizeof buf, "\xe2\x80\x94");
            if ((st = cu_table_set(t, k, j, buf, err)))
                return st;
            const char *w = cu_rp_verdict_word(buf);
            if (w && (st = cu_table_verdict(t, k, j, w, err)))
                return st;
        }
    }
    const char *title = cu_jv_get_string(tb, "title");
    return cu_rp_table_block(r, t, cu_rp_esc(r, title ? title : ""), err);
}

cu_status cu_rp_sensitivity(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err)
{
    (void)sec;
    *present = 0;
    const cu_jval *s = cu_rp_find(r, "sensitivity", NULL);
    const cu_jval *studies = cu_jv_get(s, "studies"), *tables = cu_jv_get(s, "tables");
    if (cu_jv_size(studies) == 0 && cu_jv_size(tables) == 0)
        return CU_OK;
    *present = 1;
    cu_status st;
    if ((st = cu_rp_section_start(r, title, err)) ||
        (st = cu_rp_para(r, err,
                         "How much the optimal vent setting depends on what the program assumes about the jumper: "
                         "the shape of the body (a sphere, the paper's safe assumption, against a plate) and the "
                         "impact point (the centre against 25 cm from a side wall), and what happens when the "
                         "settings made for one assumption meet the other.")))
        return st;
    for (size_t i = 0; i < cu_jv_size(studies); i++)
        if ((st = study_chart(r, cu_jv_item(studies, i), (int)i, err)))
            return st;
    for (size_t i = 0; i < cu_jv_size(tables); i++)
        if ((st = generic_table(r, cu_jv_item(tables, i), err)))
            return st;
    return CU_OK;
}
