/* report_numerics.c -- numerical accuracy: the error estimate behind every verdict, the energy
 * audit of every scene, and error against run time (work-precision) when a convergence study
 * was run (`cushion convergence`, convergence.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_int.h"

static int any_error_bar(const cu_rp *r)
{
    for (int i = 0; i < r->nscenes; i++)
        for (int k = 0; k < r->scenes[i].ncrit; k++)
            if (!isnan(r->scenes[i].crit[k].error))
                return 1;
    return 0;
}

static int any_residual(const cu_rp *r)
{
    for (int i = 0; i < r->nscenes; i++)
        if (isfinite(cu_jv_get_number(r->scenes[i].result, "energy_residual_rel")) ||
            isfinite(cu_jv_number(cu_jv_path(r->scenes[i].obj, "run.energy_residual_rel"))))
            return 1;
    return 0;
}

/* Convergence studies: companion files that are one, or the results' "convergence" (one study
 * or an array of them). */
static int studies(const cu_rp *r, const cu_jval **out, int max)
{
    int n = 0;
    for (int i = 0; i < r->nsrc && n < max; i++) {
        const cu_jval *root = r->src[i].root;
        if (cu_jv_is(cu_jv_get(root, "runs"), CU_JARRAY) && cu_jv_get(root, "reference"))
            out[n++] = root;
        const cu_jval *c = cu_jv_get(root, "convergence");
        if (cu_jv_is(c, CU_JOBJECT) && cu_jv_get(c, "runs"))
            out[n++] = c;
        for (size_t k = 0; cu_jv_is(c, CU_JARRAY) && k < cu_jv_size(c) && n < max; k++)
            if (cu_jv_get(cu_jv_item(c, k), "runs"))
                out[n++] = cu_jv_item(c, k);
    }
    return n;
}

static cu_status error_table(cu_rp *r, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 6, err);
    if (!t)
        return err->status;
    cu_status st;
    if ((st = cu_table_column(t, 0, "Scene", 2.0, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Deciding figure closest to its error bar", 2.6, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 2, "Value", 1.1, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 3, "Error estimate", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 4, "Margin", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 5, "Margin / error", 1.0, CU_ALIGN_RIGHT, 1, err)))
        return st;
    cu_table_font_size(t, 7.6);
    /* per scene, the deciding figure whose margin is the fewest error bars from its limit: the
     * one that would turn the verdict first */
    for (int i = 0; i < r->nscenes; i++) {
        const cu_rp_scene *s = &r->scenes[i];
        const cu_rp_crit *c = NULL;
        double best = INFINITY;
        for (int k = 0; k < s->ncrit; k++) {
            const cu_rp_crit *x = &s->crit[k];
            if (!x->deciding || isnan(x->error) || isnan(x->margin))
                continue;
            double q = isinf(x->error) ? -INFINITY : x->error > 0 ? fabs(x->margin) / x->error : INFINITY;
            if (!c || q < best) {
                best = q;
                c = x;
            }
        }
        if (!c)
            continue;
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        char v[64], e[64], m[64], q[64];
        cu_rp_num(v, sizeof v, c->value, 5);
        cu_rp_num(e, sizeof e, c->error, 2);
        cu_rp_num(m, sizeof m, c->margin, 3);
        if (isinf(c->error))
            snprintf(q, sizeof q, "0 (no trust)");
        else if (isinf(best))
            snprintf(q, sizeof q, "\xe2\x88\x9e");
        else
            snprintf(q, sizeof q, "%.3g", best);
        const char *u = c->unit;
        if ((st = cu_table_set(t, row, 0, s->id, err)) || (st = cu_table_set(t, row, 1, c->name, err)) ||
            (st = cu_table_setf(t, row, 2, err, "%s%s%s", v, *u ? " " : "", u)) ||
            (st = cu_table_setf(t, row, 3, err, "%s%s%s", e, *u && isfinite(c->error) ? " " : "",
                                isfinite(c->error) ? u : "")) ||
            (st = cu_table_setf(t, row, 4, err, "%s%s%s", m, *u ? " " : "", u)) ||
            (st = cu_table_set(t, row, 5, q, err)))
            return st;
        if (!(best > 1.0) && (st = cu_table_bold(t, row, 5, 1, err)))
            return st;
    }
    if (cu_table_rows(t) == 0)
        return CU_OK;
    const char *method = NULL;
    for (int i = 0; i < r->nscenes && !method; i++)
        method = cu_jv_get_string(r->scenes[i].numerr, "method");
    if ((st = cu_rp_para(r, err,
                         "Every deciding figure carries an estimate of its numerical error%s%s%s. A verdict is "
                         "trusted only when the margin to the limit is larger than the error: a ratio "
                         "margin / error below 1 makes the scene inconclusive. The table lists, for each scene, "
                         "the deciding figure with the smallest ratio; every figure with its error is in the "
                         "scene's criteria table.",
                         method ? " (" : "", method ? cu_rp_esc(r, method) : "", method ? ")" : "")))
        return st;
    return cu_rp_table_block(r, t, "Numerical error behind each verdict", err);
}

/* The energy audit of every run: the residual against the audit limit of the policy. */
static cu_status residual_table(cu_rp *r, cu_error *err)
{
    double tol = cu_jv_number(cu_jv_path(r->R, "standard.numerics.energy_residual_max.value"));
    if (!isfinite(tol))
        tol = cu_jv_number(cu_jv_path(r->R, "policy.energy_residual_max"));
    cu_table *t = cu_rp_table(r, 4, err);
    if (!t)
        return err->status;
    cu_status st;
    if ((st = cu_table_column(t, 0, "Scene", 2.0, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Energy residual", 1.2, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 2, "Audit limit", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 3, "Audit", 1.0, CU_ALIGN_CENTER, 0, err)))
        return st;
    cu_table_font_size(t, 7.6);
    for (int i = 0; i < r->nscenes; i++) {
        const cu_rp_scene *s = &r->scenes[i];
        double v = cu_jv_get_number(s->result, "energy_residual_rel");
        if (!isfinite(v))
            v = cu_jv_number(cu_jv_path(s->obj, "run.energy_residual_rel"));
        if (!isfinite(v))
            continue;
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        char b[32] = "not stated";
        if (isfinite(tol))
            snprintf(b, sizeof b, "%.0e", tol);
        const cu_jval *ok = cu_jv_path(s->obj, "run.energy_ok");
        int holds = ok ? cu_jv_bool(ok, 0) : isfinite(tol) ? v <= tol : -1;
        if ((st = cu_table_set(t, row, 0, s->id, err)) || (st = cu_table_setf(t, row, 1, err, "%.2e", v)) ||
            (st = cu_table_set(t, row, 2, b, err)))
            return st;
        if (holds < 0)
            st = cu_table_set(t, row, 3, "\xe2\x80\x94", err);
        else
            st = cu_table_verdict(t, row, 3, holds ? "PASS" : "FAIL", err);
        if (st)
            return st;
    }
    if (cu_table_rows(t) == 0)
        return CU_OK;
    if ((st = cu_rp_para(r, err,
                         "The model audits its energy: kinetic and potential energy of the body, the internal energy "
                         "of the gas, the work done on the ambient air and the enthalpy vented must add up to the "
                         "impact energy at every step. The residual is the largest departure during the run, "
                         "relative to the impact energy; a run above the audit limit is not trusted and its scene "
                         "is inconclusive.")))
        return st;
    return cu_rp_table_block(r, t, "Energy audit of every run", err);
}

/* points (rtol, time, error) in order of falling tolerance: the line follows the method as it
 * is asked for more accuracy (run times at loose tolerances can be noisy and not monotone) */
static int cmp_run(const void *a, const void *b)
{
    const double *x = a, *y = b;
    return (x[0] < y[0]) - (x[0] > y[0]);
}

static cu_status work_precision(cu_rp *r, const cu_jval *study, int index, cu_error *err)
{
    const cu_jval *runs = cu_jv_get(study, "runs");
    size_t n = cu_jv_size(runs);
    if (n == 0)
        return CU_OK;
    cu_chart *c = cu_rp_chart(r, err);
    if (!c)
        return err->status;
    cu_status st;
    const char *scene = cu_jv_get_string(study, "scene");
    char buf[512];
    snprintf(buf, sizeof buf, "Work-precision%s%s", scene ? ", " : "", scene ? scene : "");
    if ((st = cu_chart_title(c, buf, err)) || (st = cu_chart_axis(c, CU_AXIS_X, "Run time", "s", 1, err)) ||
        (st = cu_chart_axis(c, CU_AXIS_Y, "Largest relative error of the deciding figures", "", 1, err)))
        return st;
    /* methods in order of appearance */
    const char *methods[16];
    int nm = 0;
    for (size_t i = 0; i < n; i++) {
        const char *m = cu_jv_get_string(cu_jv_item(runs, i), "method");
        int seen = 0;
        for (int k = 0; k < nm; k++)
            seen |= m && !strcmp(methods[k], m);
        if (m && !seen && nm < 16)
            methods[nm++] = m;
    }
    static const cu_marker MK[] = {CU_MARKER_CIRCLE, CU_MARKER_SQUARE, CU_MARKER_TRIANGLE, CU_MARKER_DIAMOND,
                                   CU_MARKER_CROSS};
    int lines = 0;
    for (int k = 0; k < nm; k++) {
        double *pts = cu_rp_alloc(r, n * 3 * sizeof *pts, err);
        double *x = cu_rp_alloc(r, n * sizeof *x, err), *y = cu_rp_alloc(r, n * sizeof *y, err);
        if (!pts || !x || !y)
            return err->status;
        size_t m = 0;
        for (size_t i = 0; i < n; i++) {
            const cu_jval *run = cu_jv_item(runs, i);
            const char *mm = cu_jv_get_string(run, "method");
            if (!mm || strcmp(mm, methods[k]) || !cu_jv_bool(cu_jv_get(run, "ok"), 1))
                continue;
            double t = cu_jv_get_number(run, "wall_s"), e = cu_jv_get_number(run, "max_rel_err");
            if (!(t > 0) || !isfinite(e))
                continue;
            pts[3 * m] = cu_jv_get_number(run, "rtol");
            pts[3 * m + 1] = t;
            pts[3 * m + 2] = e > 1e-16 ? e : 1e-16;
            m++;
        }
        if (m == 0)
            continue;
        qsort(pts, m, 3 * sizeof *pts, cmp_run);
        for (size_t i = 0; i < m; i++) {
            x[i] = pts[3 * i + 1];
            y[i] = pts[3 * i + 2];
        }
        cu_series_style sty = cu_series_default(lines);
        sty.marker = MK[lines % 5];
        if ((st = cu_chart_line(c, methods[k], x, y, m, &sty, err)))
            return st;
        lines++;
    }
    if (!lines)
        return CU_OK;
    cu_chart_legend(c, CU_LEGEND_BELOW);
    const cu_jval *ref = cu_jv_get(study, "reference");
    const char *rm = cu_jv_get_string(ref, "method"), *cm = cu_jv_get_string(ref, "confirmed_by");
    char rt[32], dis[32], cap[1024];
    snprintf(cap, sizeof cap,
             "Error against run time%s%s: one line per integration method, one point per tolerance, joined "
             "from the loosest to the tightest. The error is the largest relative error of the deciding figures "
             "against a reference at rtol %s (%s, confirmed by %s, which agrees within %s).",
             scene ? " for " : "", scene ? cu_rp_esc(r, scene) : "",
             cu_rp_num(rt, sizeof rt, cu_jv_get_number(ref, "rtol"), 2), rm ? cu_rp_esc(r, rm) : "?",
             cm ? cu_rp_esc(r, cm) : "?", cu_rp_num(dis, sizeof dis, cu_jv_get_number(ref, "disagreement_rel"), 2));
    snprintf(buf, sizeof buf, "numerics-work-precision-%d", index + 1);
    return cu_rp_figure(r, c, 250, buf, cap, err);
}

cu_status cu_rp_numerics(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err)
{
    (void)sec;
    *present = 0;
    const cu_jval *st_list[8];
    int ns = studies(r, st_list, 8);
    int bars = any_error_bar(r), audit = any_residual(r);
    if (!ns && !bars && !audit)
        return CU_OK;
    *present = 1;
    cu_status st = cu_rp_section_start(r, title, err);
    if (st)
        return st;
    if (bars) {
        if ((st = cu_pdfdoc_heading(r->doc, 2, "Error estimate behind each verdict", err)) ||
            (st = error_table(r, err)))
            return st;
    }
    if (audit) {
        if ((st = cu_pdfdoc_heading(r->doc, 2, "Energy audit", err)) || (st = residual_table(r, err)))
            return st;
    }
    if (ns) {
        if ((st = cu_pdfdoc_heading(r->doc, 2, "Error against run time", err)) ||
            (st = cu_rp_para(r, err,
                             "A convergence study runs one scene with every integration method at a range of "
                             "tolerances and measures the error of the deciding figures against a reference "
                             "solution; the chart shows what accuracy each method buys with its run time.")))
            return st;
        for (int i = 0; i < ns; i++)
            if ((st = work_precision(r, st_list[i], i, err)))
                return st;
    }
    return CU_OK;
}
