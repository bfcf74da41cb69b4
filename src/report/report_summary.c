/* report_summary.c -- the verdict matrix: one row per scene with its governing criterion and
 * margin; the declared-data checks; and (option `matrix`) every criterion group of every scene
 * as a verdict word with its smallest margin. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_int.h"

#define MINUS "\xe2\x88\x92"

/* "55.5 g", "0.470 m", "320" */
static void with_unit(char *buf, size_t size, double v, const char *unit, int sig)
{
    char n[64];
    cu_rp_num(n, sizeof n, v, sig);
    if (unit && *unit && isfinite(v))
        snprintf(buf, size, "%.40s %.20s", n, unit);
    else
        snprintf(buf, size, "%s", n);
}

/* "+4.51 g (7.5 %)" */
void cu_rp_margin_text(char *buf, size_t size, const cu_rp_crit *c)
{
    if (!isfinite(c->margin)) {
        snprintf(buf, size, "%s", isnan(c->margin) ? "n/a" : "unbounded");
        return;
    }
    char a[64], rel[64] = "";
    cu_rp_num(a, sizeof a, fabs(c->margin), 3);
    if (isfinite(c->margin_rel))
        snprintf(rel, sizeof rel, " (%s%.1f %%)", c->margin_rel < 0 ? MINUS : "+", fabs(100.0 * c->margin_rel));
    snprintf(buf, size, "%s%s%s%s%s", c->margin < 0 ? MINUS : "+", a, *c->unit ? " " : "", c->unit, rel);
}

void cu_rp_margin_abs(char *buf, size_t size, const cu_rp_crit *c)
{
    if (!isfinite(c->margin)) {
        snprintf(buf, size, "%s", isnan(c->margin) ? "n/a" : "unbounded");
        return;
    }
    char a[64];
    cu_rp_num(a, sizeof a, fabs(c->margin), 3);
    snprintf(buf, size, "%s%s%s%s", c->margin < 0 ? MINUS : "+", a, *c->unit ? " " : "", c->unit);
}

void cu_rp_margin_rel(char *buf, size_t size, const cu_rp_crit *c)
{
    if (!isfinite(c->margin_rel))
        snprintf(buf, size, "n/a");
    else
        snprintf(buf, size, "%s%.1f %%", c->margin_rel < 0 ? MINUS : "+", fabs(100.0 * c->margin_rel));
}

void cu_rp_value_text(char *buf, size_t size, const cu_rp_crit *c)
{
    char v[64], e[64];
    cu_rp_num(v, sizeof v, c->value, 4);
    if (isfinite(c->error) || isinf(c->error)) {
        cu_rp_num(e, sizeof e, c->error, 2);
        snprintf(buf, size, "%s \xc2\xb1 %s%s%s", v, e, *c->unit ? " " : "", c->unit);
    } else {
        snprintf(buf, size, "%s%s%s", v, *c->unit ? " " : "", c->unit);
    }
}

static int has_any_verdict(const cu_rp *r)
{
    for (int i = 0; i < r->nscenes; i++)
        if (r->scenes[i].verdict[0] || r->scenes[i].ncrit > 0)
            return 1;
    return 0;
}

static cu_status nomem(cu_error *err) { return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory"); }

static cu_status scene_table(cu_rp *r, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 8, err);
    if (!t)
        return err->status;
    cu_status st;
    /* the scene column as wide as the SP 16 matrix's longest id at 7 pt
     * ("150kg-16m-off-centre-sphere", 109 pt) and the verdict's as "INCONCLUSIVE" in bold: a word
     * is never cut (textbreak.h) and these should not need shrinking either */
    if ((st = cu_table_column(t, 0, "Scene", 2.6, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Governing criterion", 2.15, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 2, "Value", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 3, "Error", 0.85, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 4, "Limit", 0.95, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 5, "Margin", 0.95, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 6, "Rel.", 0.92, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 7, "Verdict", 1.45, CU_ALIGN_CENTER, 0, err)))
        return st;
    cu_table_font_size(t, 7.0);
    cu_table_compact(t, 1);
    for (int i = 0; i < r->nscenes; i++) {
        const cu_rp_scene *s = &r->scenes[i];
        int row = cu_table_add_row(t);
        if (row < 0)
            return nomem(err);
        if ((st = cu_table_set(t, row, 0, s->id, err)))
            return st;
        if (s->governing >= 0) {
            const cu_rp_crit *c = &s->crit[s->governing];
            char v[64], e[64], lim[64], m[96], rel[32];
            with_unit(v, sizeof v, c->value, c->unit, 4);
            cu_rp_num(e, sizeof e, c->error, 2);
            with_unit(lim, sizeof lim, c->limit, c->unit, 3);
            cu_rp_margin_abs(m, sizeof m, c);
            cu_rp_margin_rel(rel, sizeof rel, c);
            if ((st = cu_table_set(t, row, 1, c->name, err)) || (st = cu_table_set(t, row, 2, v, err)) ||
                (st = cu_table_set(t, row, 3, e, err)) ||
                (st = cu_table_setf(t, row, 4, err, "%s %s", c->is_min ? "\xe2\x89\xa5" : "\xe2\x89\xa4", lim)) ||
                (st = cu_table_set(t, row, 5, m, err)) || (st = cu_table_set(t, row, 6, rel, err)))
                return st;
        } else if ((st = cu_table_set(t, row, 1, s->governing_text[0] ? s->governing_text : "\xe2\x80\x94", err))) {
            return st;
        }
        st = s->verdict[0] ? cu_table_verdict(t, row, 7, s->verdict, err) : cu_table_set(t, row, 7, "not judged", err);
        if (st)
            return st;
    }
    return cu_rp_table_block(r, t, "Verdict of each scene, with its governing criterion and margin", err);
}

/* Declared-data checks: the cushion's own data against the standard, no simulation. */
static cu_status declared_table(cu_rp *r, const cu_jval *list, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 5, err);
    if (!t)
        return err->status;
    cu_status st;
    if ((st = cu_table_column(t, 0, "Declared quantity", 1.8, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Cushion", 0.9, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 2, "Requirement", 1.1, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(t, 3, "Provenance", 1.0, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 4, "Verdict", 1.0, CU_ALIGN_CENTER, 0, err)))
        return st;
    cu_table_font_size(t, 7.8);
    for (size_t i = 0; i < cu_jv_size(list); i++) {
        const cu_jval *d = cu_jv_item(list, i);
        const char *q = cu_jv_get_string(d, "quantity"), *unit = cu_jv_get_string(d, "unit");
        const char *w = cu_rp_verdict_word(cu_jv_get_string(d, "verdict"));
        const cu_jval *mn = cu_jv_get(d, "min"), *mx = cu_jv_get(d, "max");
        char v[64], req[128] = "", a[64];
        with_unit(v, sizeof v, cu_jv_get_number(d, "value"), unit, 4);
        const char *status = NULL;
        if (cu_jv_is(mn, CU_JOBJECT)) {
            with_unit(a, sizeof a, cu_jv_get_number(mn, "value"), unit, 4);
            snprintf(req, sizeof req, "\xe2\x89\xa5 %s", a);
            status = cu_jv_get_string(mn, "status");
        }
        if (cu_jv_is(mx, CU_JOBJECT)) {
            with_unit(a, sizeof a, cu_jv_get_number(mx, "value"), unit, 4);
            size_t k = strlen(req);
            snprintf(req + k, sizeof req - k, "%s\xe2\x89\xa4 %s", k ? ", " : "", a);
            status = cu_jv_get_string(mx, "status");
        }
        char qn[96];
        snprintf(qn, sizeof qn, "%s", q ? q : "?");
        for (char *p = qn; *p; p++)
            if (*p == '_')
                *p = ' ';
        int row = cu_table_add_row(t);
        if (row < 0)
            return nomem(err);
        if ((st = cu_table_set(t, row, 0, qn, err)) || (st = cu_table_set(t, row, 1, v, err)) ||
            (st = cu_table_set(t, row, 2, req, err)) ||
            (st = cu_table_set(t, row, 3, status ? status : "not stated", err)) ||
            (st = w ? cu_table_verdict(t, row, 4, w, err) : cu_table_set(t, row, 4, "not judged", err)))
            return st;
    }
    return cu_rp_table_block(r, t, "Declared data of the cushion against the standard (no simulation)", err);
}

/* ---- the criterion matrix --------------------------------------------------------------- */

#define MAX_GROUPS 8

static int rank(const char *verdict)
{
    return !strcmp(verdict, "FAIL") ? 3 : !strcmp(verdict, "INCONCLUSIVE") ? 2 : !strcmp(verdict, "PASS") ? 1 : 0;
}

/* The deciding criterion groups (the part of a check id before the first '.'), in order. */
static int groups(const cu_rp *r, const char *g[], int max)
{
    int n = 0;
    for (int i = 0; i < r->nscenes; i++)
        for (int k = 0; k < r->scenes[i].ncrit; k++) {
            const cu_rp_crit *c = &r->scenes[i].crit[k];
            if (!c->deciding)
                continue;
            int seen = 0;
            for (int j = 0; j < n; j++)
                seen |= !strcmp(g[j], c->group);
            if (!seen && n < max)
                g[n++] = c->group;
        }
    return n;
}

static cu_status matrix_table(cu_rp *r, cu_error *err)
{
    const char *g[MAX_GROUPS];
    int ng = groups(r, g, MAX_GROUPS);
    if (ng < 2)
        return CU_OK;
    cu_table *m = cu_rp_table(r, ng + 1, err);
    if (!m)
        return err->status;
    cu_table_font_size(m, 7.6);
    cu_status st;
    if ((st = cu_table_column(m, 0, "Scene", 2.2, CU_ALIGN_LEFT, 0, err)))
        return st;
    for (int j = 0; j < ng; j++)
        if ((st = cu_table_column(m, j + 1, cu_rp_group_name(g[j]), 1.0, CU_ALIGN_CENTER, 0, err)))
            return st;
    for (int i = 0; i < r->nscenes; i++) {
        const cu_rp_scene *s = &r->scenes[i];
        int row = cu_table_add_row(m);
        if (row < 0)
            return nomem(err);
        if ((st = cu_table_set(m, row, 0, s->id, err)))
            return st;
        for (int j = 0; j < ng; j++) {
            /* the worst verdict of the group, and its smallest relative margin */
            const cu_rp_crit *worst = NULL;
            for (int k = 0; k < s->ncrit; k++) {
                const cu_rp_crit *c = &s->crit[k];
                if (!c->deciding || strcmp(c->group, g[j]))
                    continue;
                if (!worst || rank(c->verdict) > rank(worst->verdict) ||
                    (rank(c->verdict) == rank(worst->verdict) && c->margin_rel < worst->margin_rel))
                    worst = c;
            }
            if (!worst) {
                st = cu_table_set(m, row, j + 1, "not applicable", err);
            } else {
                char cell[96];
                if (isfinite(worst->margin_rel))
                    snprintf(cell, sizeof cell, "%s\n%s%.1f %%", worst->verdict[0] ? worst->verdict : "\xe2\x80\x94",
                             worst->margin_rel < 0 ? MINUS : "+", fabs(100 * worst->margin_rel));
                else
                    snprintf(cell, sizeof cell, "%s", worst->verdict[0] ? worst->verdict : "n/a");
                st = cu_table_set(m, row, j + 1, cell, err);
                if (!st && worst->verdict[0])
                    st = cu_table_fill(m, row, j + 1, cu_verdict_tint(worst->verdict), err);
            }
            if (st)
                return st;
        }
    }
    return cu_rp_table_block(r, m,
                             "Verdict matrix: each deciding criterion of each scene, with the smallest relative "
                             "margin among its limits (body regions, limit curves)",
                             err);
}

cu_status cu_rp_summary(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err)
{
    *present = 0;
    const cu_jval *declared = cu_jv_get(r->R, "declared_checks");
    if ((r->nscenes == 0 || !has_any_verdict(r)) && cu_jv_size(declared) == 0)
        return CU_OK;
    *present = 1;
    cu_status st = cu_rp_section_start(r, title, err);
    if (st)
        return st;
    int npass = 0, nfail = 0, ninc = 0;
    for (int i = 0; i < r->nscenes; i++) {
        const char *v = r->scenes[i].verdict;
        npass += !strcmp(v, "PASS");
        nfail += !strcmp(v, "FAIL");
        ninc += !strcmp(v, "INCONCLUSIVE");
    }
    int dfail = 0;
    for (size_t i = 0; i < cu_jv_size(declared); i++) {
        const char *w = cu_rp_verdict_word(cu_jv_get_string(cu_jv_item(declared, i), "verdict"));
        dfail += w && !strcmp(w, "FAIL");
    }
    const char *overall = cu_rp_overall(r);
    const char *std = cu_rp_standard_name(r);
    char decl[256] = "";
    if (cu_jv_size(declared))
        snprintf(decl, sizeof decl, " Of the %zu declared-data checks, <b>%d</b> failed.", cu_jv_size(declared), dfail);
    if ((st = cu_rp_para(r, err,
                         "%d scene%s %s assessed%s%s: <b>%d</b> passed, <b>%d</b> failed and <b>%d</b> %s "
                         "inconclusive.%s%s%s%s",
                         r->nscenes, r->nscenes == 1 ? "" : "s", r->nscenes == 1 ? "was" : "were",
                         std ? " against " : "", std ? cu_rp_esc(r, std) : "", npass, nfail, ninc,
                         ninc == 1 ? "is" : "are", decl, *overall ? " The overall verdict is <b>" : "", overall,
                         *overall ? "</b>." : "")))
        return st;
    if (cu_rp_opt_bool(sec, "intro", 1) &&
        (st = cu_rp_para(r, err,
                         "A scene <b>passes</b> when every deciding criterion holds and the numerical error of each "
                         "deciding figure is smaller than its distance to the limit; it <b>fails</b> when a limit "
                         "is violated by more than the error, and it is <b>inconclusive</b> when the error could "
                         "cross a limit, the solver did not finish, or the energy audit does not hold. The margin "
                         "is the distance to the limit on the safe side, in the criterion's unit and relative to "
                         "the limit; the governing criterion is the deciding one closest to its limit. The "
                         "overall verdict is PASS only when every scene and every declared-data check passes.")))
        return st;
    if (r->nscenes > 0 && has_any_verdict(r) && (st = scene_table(r, err)))
        return st;
    /* why a scene did not pass, in the results' words */
    for (int i = 0; i < r->nscenes; i++) {
        const cu_rp_scene *s = &r->scenes[i];
        if (s->reason[0] && strcmp(s->verdict, "PASS") &&
            (st = cu_rp_note(r, err, "<b>%s</b>: %s", cu_rp_esc(r, s->id), cu_rp_esc(r, s->reason))))
            return st;
    }
    if (cu_jv_size(declared) && (st = declared_table(r, declared, err)))
        return st;
    if (cu_rp_opt_bool(sec, "matrix", 1) && (st = matrix_table(r, err)))
        return st;
    return CU_OK;
}
