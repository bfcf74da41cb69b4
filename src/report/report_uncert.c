/* report_uncert.c -- the dossier's section on what the verdict is worth over what we do not
 * know (docs/uncertainty.md): the uncertain inputs with their provenance, the nominal, robust and
 * probabilistic verdict of every scene, and for the governing scene a tornado chart of its
 * governing criterion and the distribution of that criterion's reserve against the limit.
 * Present only when the results carry an "uncertainty" member. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_int.h"
#include "units.h"

static cu_status params_table(cu_rp *r, const cu_jval *params, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 5, err);
    if (!t)
        return err->status;
    cu_status st;
    if ((st = cu_table_column(t, 0, "Input", 2.2, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Distribution", 1.7, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 2, "Box (robust)", 1.3, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 3, "Provenance, nature", 0.8, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 4, "Reason", 3.0, CU_ALIGN_LEFT, 0, err)))
        return st;
    cu_table_font_size(t, 7.4);
    for (size_t i = 0; i < cu_jv_size(params); i++) {
        const cu_jval *p = cu_jv_item(params, i);
        const char *key = cu_jv_get_string(p, "key"), *dist = cu_jv_get_string(p, "distribution"),
                   *unit = cu_jv_get_string(p, "unit"), *prov = cu_jv_get_string(p, "provenance"),
                   *why = cu_jv_get_string(p, "reason"), *nat = cu_jv_get_string(p, "nature");
        char a[32], b[32], lo[32], hi[32], d[160];
        const char *u = unit && *unit ? cu_rp_unit(r, unit) : "";
        if (dist && !strcmp(dist, "uniform"))
            snprintf(d, sizeof d, "uniform %s-%s %s", cu_rp_num(a, sizeof a, cu_jv_get_number(p, "min"), 4),
                     cu_rp_num(b, sizeof b, cu_jv_get_number(p, "max"), 4), u);
        else
            snprintf(d, sizeof d, "%s, mean %s, sd %s %s", dist ? dist : "?",
                     cu_rp_num(a, sizeof a, cu_jv_get_number(p, "mean"), 4),
                     cu_rp_num(b, sizeof b, cu_jv_get_number(p, "sd"), 3), u);
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        if ((st = cu_table_set(t, row, 0, key ? key : "?", err)) || (st = cu_table_set(t, row, 1, d, err)) ||
            (st = cu_table_setf(t, row, 2, err, "%s-%s %s",
                                cu_rp_num(lo, sizeof lo, cu_jv_get_number(p, "box_min"), 4),
                                cu_rp_num(hi, sizeof hi, cu_jv_get_number(p, "box_max"), 4), u)) ||
            /* the nature decides how a partly failing box reads (epistemic: INCONCLUSIVE); results
             * of an older version have none: every parameter was variable then */
            (st = cu_table_setf(t, row, 3, err, "%s, %s", prov ? prov : "not stated", nat ? nat : "variable")) ||
            (st = cu_table_set(t, row, 4, why ? why : "", err)))
            return st;
        if (prov && !strcmp(prov, "assumed") && (st = cu_table_bold(t, row, 3, 1, err)))
            return st;
    }
    return cu_rp_table_block(r, t, "The uncertain inputs, their distributions and the box of the robust verdict",
                             err);
}

static cu_status verdict_table(cu_rp *r, const cu_jval *scenes, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 6, err);
    if (!t)
        return err->status;
    cu_status st;
    if ((st = cu_table_column(t, 0, "Scene", 2.2, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Nominal", 0.9, CU_ALIGN_CENTER, 0, err)) ||
        (st = cu_table_column(t, 2, "Robust", 0.9, CU_ALIGN_CENTER, 0, err)) ||
        (st = cu_table_column(t, 3, "P(fail) upper bound", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 4, "Probabilistic", 0.9, CU_ALIGN_CENTER, 0, err)) ||
        (st = cu_table_column(t, 5, "Governing criterion (worst reserve)", 2.4, CU_ALIGN_LEFT, 0, err)))
        return st;
    cu_table_font_size(t, 7.4);
    for (size_t i = 0; i < cu_jv_size(scenes); i++) {
        const cu_jval *s = cu_jv_item(scenes, i);
        const char *gov = cu_jv_get_string(s, "governing");
        double worst = NAN;
        const char *unit = "";
        const cu_jval *crit = cu_jv_get(s, "criteria");
        for (size_t k = 0; gov && k < cu_jv_size(crit); k++) {
            const cu_jval *c = cu_jv_item(crit, k);
            const char *lim = cu_jv_get_string(c, "limit");
            if (lim && !strcmp(lim, gov)) {
                worst = cu_jv_get_number(c, "worst_reserve");
                unit = cu_jv_get_string(c, "unit");
            }
        }
        char pf[32], w[32];
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        const char *id = cu_jv_get_string(s, "id");
        if ((st = cu_table_set(t, row, 0, id ? id : "?", err)) ||
            (st = cu_table_verdict(t, row, 1, cu_rp_verdict_word(cu_jv_get_string(s, "nominal_verdict")), err)) ||
            (st = cu_table_verdict(t, row, 2, cu_rp_verdict_word(cu_jv_get_string(s, "robust_verdict")), err)) ||
            (st = cu_table_set(t, row, 3, cu_rp_num(pf, sizeof pf, cu_round_safe(cu_jv_get_number(s, "failure_probability_bound"), 3, 1), 3),
                               err)) ||
            (st = cu_table_verdict(t, row, 4, cu_rp_verdict_word(cu_jv_get_string(s, "probabilistic_verdict")),
                                   err)) ||
            (st = cu_table_setf(t, row, 5, err, "%s (%s %s)", gov ? gov : "none",
                                cu_rp_num(w, sizeof w, worst, 3), unit && *unit ? cu_rp_unit(r, unit) : "")))
            return st;
    }
    return cu_rp_table_block(r, t, "Verdicts over the uncertainty, scene by scene", err);
}

/* The scene whose governing criterion has the smallest worst reserve, and that criterion. */
static const cu_jval *governing(const cu_jval *scenes, const cu_jval **crit_out)
{
    const cu_jval *best = NULL, *bc = NULL;
    double bw = INFINITY;
    for (size_t i = 0; i < cu_jv_size(scenes); i++) {
        const cu_jval *s = cu_jv_item(scenes, i);
        const char *gov = cu_jv_get_string(s, "governing");
        const cu_jval *crit = cu_jv_get(s, "criteria");
        for (size_t k = 0; gov && k < cu_jv_size(crit); k++) {
            const cu_jval *c = cu_jv_item(crit, k);
            const char *lim = cu_jv_get_string(c, "limit");
            double w = cu_jv_get_number(c, "worst_reserve");
            if (lim && !strcmp(lim, gov) && isfinite(w) && (!best || w < bw)) {
                best = s;
                bc = c;
                bw = w;
            }
        }
    }
    *crit_out = bc;
    return best;
}

static cu_status tornado(cu_rp *r, const cu_jval *params, const cu_jval *s, const cu_jval *c, cu_error *err)
{
    size_t n = cu_jv_size(params), nl = 0, nh = 0;
    double *lo = cu_rp_numbers(r, cu_jv_get(c, "tornado_q05"), &nl);
    double *hi = cu_rp_numbers(r, cu_jv_get(c, "tornado_q95"), &nh);
    if (!lo || !hi || nl != n || nh != n || n == 0)
        return CU_OK;
    cu_chart *ch = cu_rp_chart(r, err);
    if (!ch)
        return err->status;
    const char *unit = cu_jv_get_string(c, "unit");
    cu_status st;
    if ((st = cu_chart_axis(ch, CU_AXIS_X, "reserve (margin less the error bar)", unit, 0, err)) ||
        (st = cu_chart_axis(ch, CU_AXIS_Y, "input", NULL, 0, err)) ||
        (st = cu_chart_axis_range(ch, CU_AXIS_Y, 0.0, (double)n + 1.0, err)))
        return st;
    cu_chart_legend(ch, CU_LEGEND_NONE);
    double nominal = cu_jv_get_number(c, "nominal_reserve");
    cu_series_style bar = cu_series_default(0);
    bar.width_pt = 6.0;
    bar.dash = 0;
    for (size_t i = 0; i < n; i++) {
        double y = (double)(n - i);
        double xs[2] = {lo[i], hi[i]}, ys[2] = {y, y};
        const char *key = cu_jv_get_string(cu_jv_item(params, i), "key");
        if (isfinite(xs[0]) && isfinite(xs[1]) &&
            ((st = cu_chart_line(ch, key, xs, ys, 2, &bar, err)) ||
             (st = cu_chart_annotate(ch, 0.5 * (xs[0] + xs[1]), y, key ? key : "?", 0, 7, err))))
            return st;
    }
    if ((st = cu_chart_vline(ch, 0.0, "limit", CU_REF_LIMIT, err)) ||
        (isfinite(nominal) && (st = cu_chart_vline(ch, nominal, "nominal", CU_REF_GUIDE, err))))
        return st;
    char cap[600];
    snprintf(cap, sizeof cap,
             "Tornado of %s in scene %s: the reserve when one input is at its 5 %% (one end) or 95 %% (other "
             "end) quantile and the others are nominal; left of the limit line the criterion fails.",
             cu_rp_esc(r, cu_jv_get_string(c, "limit")), cu_rp_esc(r, cu_jv_get_string(s, "id")));
    return cu_rp_figure(r, ch, 190, "uncertainty-tornado", cap, err);
}

static cu_status histogram(cu_rp *r, const cu_jval *s, const cu_jval *c, cu_error *err)
{
    size_t nb = 0;
    double *h = cu_rp_numbers(r, cu_jv_get(c, "histogram"), &nb);
    double a = cu_jv_get_number(c, "histogram_min"), b = cu_jv_get_number(c, "histogram_max");
    if (!h || nb == 0 || !isfinite(a) || !isfinite(b))
        return CU_OK;
    double *x = cu_rp_alloc(r, (2 * nb + 2) * sizeof(double), err), *y = cu_rp_alloc(r, (2 * nb + 2) * sizeof(double), err);
    if (!x || !y)
        return err->status;
    double w = b > a ? (b - a) / (double)nb : 1.0;
    size_t m = 0;
    x[m] = a, y[m++] = 0.0;
    for (size_t i = 0; i < nb; i++) {
        x[m] = a + w * (double)i, y[m++] = h[i];
        x[m] = a + w * (double)(i + 1), y[m++] = h[i];
    }
    x[m] = a + w * (double)nb, y[m++] = 0.0;
    cu_chart *ch = cu_rp_chart(r, err);
    if (!ch)
        return err->status;
    cu_status st;
    if ((st = cu_chart_axis(ch, CU_AXIS_X, "reserve", cu_jv_get_string(c, "unit"), 0, err)) ||
        (st = cu_chart_axis(ch, CU_AXIS_Y, "Monte Carlo samples", NULL, 0, err)) ||
        (st = cu_chart_line(ch, "samples", x, y, m, NULL, err)) ||
        (st = cu_chart_vline(ch, 0.0, "limit", CU_REF_LIMIT, err)))
        return st;
    cu_chart_legend(ch, CU_LEGEND_NONE);
    char cap[600], pf[32], lo[32], hi[32];
    snprintf(cap, sizeof cap,
             "Distribution of the reserve of %s in scene %s over the Monte Carlo samples; P(fail) of the criterion "
             "%s, 95 %% interval %s-%s. Samples without a result are not drawn (they count as failures).",
             cu_rp_esc(r, cu_jv_get_string(c, "limit")), cu_rp_esc(r, cu_jv_get_string(s, "id")),
             cu_rp_num(pf, sizeof pf, cu_jv_get_number(c, "failure_probability"), 3),
             cu_rp_num(lo, sizeof lo, cu_round_safe(cu_jv_get_number(c, "failure_probability_lower"), 3, 0), 3),
             cu_rp_num(hi, sizeof hi, cu_round_safe(cu_jv_get_number(c, "failure_probability_upper"), 3, 1), 3));
    return cu_rp_figure(r, ch, 190, "uncertainty-histogram", cap, err);
}

cu_status cu_rp_uncertainty(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err)
{
    (void)sec;
    *present = 0;
    const cu_jval *u = cu_jv_get(r->R, "uncertainty");
    if (!cu_jv_is(u, CU_JOBJECT))
        return CU_OK;
    *present = 1;
    const cu_jval *params = cu_jv_get(u, "parameters"), *scenes = cu_jv_get(u, "scenes");
    cu_status st = cu_rp_section_start(r, title, err);
    if (st)
        return st;
    char tgt[32];
    const char *rv = cu_rp_verdict_word(cu_jv_get_string(u, "robust_verdict")),
               *pv = cu_rp_verdict_word(cu_jv_get_string(u, "probabilistic_verdict"));
    if ((st = cu_rp_para(r, err,
                         "The nominal verdict holds for the inputs as written. Over the uncertain inputs below, the "
                         "<b>robust</b> verdict is %s (the worst case over the box, searched on a grid of %ld levels "
                         "per input and by a local search from the grid's worst point) and the <b>probabilistic</b> "
                         "verdict is %s (P(fail) by Monte Carlo, %ld samples per scene, exact Clopper-Pearson "
                         "bounds, target %s). The verdict a user acts on is PASS only when all three pass. A "
                         "<i>variable</i> input takes every value of its box, and one failing value is a robust "
                         "FAIL; an <i>epistemic</i> input is one fixed value we do not know: a box holding values "
                         "that pass and values that fail is robust INCONCLUSIVE (knowing the value decides), and "
                         "FAIL only when every value tried fails; over it P(fail) is a degree of belief, not a "
                         "frequency. Method: docs/uncertainty.md.",
                         rv ? rv : "?", (long)cu_jv_get_number(u, "robust_levels"), pv ? pv : "?",
                         (long)cu_jv_get_number(u, "samples_per_scene"),
                         cu_rp_num(tgt, sizeof tgt, cu_jv_get_number(u, "target_failure_probability"), 3))) ||
        (st = params_table(r, params, err)) || (st = verdict_table(r, scenes, err)))
        return st;
    /* a robust verdict of the epistemic rule says which values pass and which fail: what to find out */
    for (size_t i = 0; i < cu_jv_size(scenes); i++) {
        const cu_jval *sc = cu_jv_item(scenes, i);
        const char *id = cu_jv_get_string(sc, "id"), *why = cu_jv_get_string(sc, "robust_reason"),
                   *v = cu_rp_verdict_word(cu_jv_get_string(sc, "robust_verdict"));
        if (cu_jv_bool(cu_jv_get(sc, "robust_epistemic_rule"), 0) && why &&
            (st = cu_rp_para(r, err, "<b>%s</b>, robust %s: %s.", cu_rp_esc(r, id ? id : "?"), v ? v : "?",
                             cu_rp_esc(r, why))))
            return st;
    }
    const cu_jval *c = NULL, *s = governing(scenes, &c);
    if (s && c) {
        if ((st = cu_pdfdoc_heading(r->doc, 2, "What moves the governing criterion", err)) ||
            (st = tornado(r, params, s, c, err)) || (st = histogram(r, s, c, err)))
            return st;
    }
    return CU_OK;
}
