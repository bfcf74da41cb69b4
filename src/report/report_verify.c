/* report_verify.c -- the inspector's verification of a settings table (`cushion verify`): the
 * table-wide checks (coverage, provenance, overlap rule) and each area's verdict with its worst
 * point and margins. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_int.h"

static const cu_jval *verification(const cu_rp *r)
{
    const cu_jval *v = cu_rp_find(r, "verification", NULL);
    return cu_jv_is(v, CU_JOBJECT) ? v : NULL;
}

/* {"ok": true, "note": "..."} or a bare boolean */
static cu_status check_row(cu_table *t, const char *what, const cu_jval *c, cu_error *err)
{
    if (!c)
        return CU_OK;
    int ok = cu_jv_is(c, CU_JBOOL) ? cu_jv_bool(c, 0) : cu_jv_bool(cu_jv_get(c, "ok"), -1);
    if (ok < 0)
        return CU_OK;
    const char *note = cu_jv_get_string(c, "note");
    int row = cu_table_add_row(t);
    if (row < 0)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    cu_status st = cu_table_set(t, row, 0, what, err);
    if (!st)
        st = cu_table_set(t, row, 1, note ? note : ok ? "holds" : "does not hold", err);
    if (!st)
        st = cu_table_verdict(t, row, 2, ok ? "PASS" : "FAIL", err);
    return st;
}

cu_status cu_rp_verification(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err)
{
    (void)sec;
    *present = 0;
    const cu_jval *v = verification(r);
    const cu_jval *areas = cu_jv_get(v, "areas");
    if (!v || (cu_jv_size(areas) == 0 && !cu_jv_get(v, "coverage")))
        return CU_OK;
    *present = 1;
    cu_status st;
    if ((st = cu_rp_section_start(r, title, err)))
        return st;
    const char *verdict = cu_rp_verdict_word(cu_jv_get_string(v, "verdict"));
    const char *tpath = cu_jv_string(cu_jv_path(v, "table.path"));
    if ((st = cu_rp_para(r, err,
                         "The settings table%s%s%s was checked independently of how it was made: every area with its "
                         "stated vent opening was searched for the worst 3 ms clip acceleration, the smallest "
                         "clearance and the smallest stability margin over its enlarged box, with a sampler of "
                         "its own (a fine grid refined locally).%s%s%s",
                         tpath ? " <tt>" : "", tpath ? cu_rp_esc(r, tpath) : "", tpath ? "</tt>" : "",
                         verdict ? " Verdict of the verification: <b>" : "", verdict ? verdict : "",
                         verdict ? "</b>." : "")))
        return st;
    cu_table *t = cu_rp_table(r, 3, err);
    if (!t)
        return err->status;
    if ((st = cu_table_column(t, 0, "Check of the table", 1.5, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 1, "Finding", 3.4, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(t, 2, "Result", 1.0, CU_ALIGN_CENTER, 0, err)) ||
        (st = check_row(t, "Coverage of the domain", cu_jv_get(v, "coverage"), err)) ||
        (st = check_row(t, "Provenance matches the cushion", cu_jv_get(v, "provenance"), err)) ||
        (st = check_row(t, "Overlap rule (Eq. 4)", cu_jv_get(v, "overlap"), err)))
        return st;
    if (cu_table_rows(t) > 0 && (st = cu_rp_table_block(r, t, "Table-wide checks", err)))
        return st;
    const cu_jval *lim = cu_jv_get(v, "limits");
    const char *lsrc = cu_jv_get_string(lim, "source");
    if (lim) {
        char a[32], b[32], dur[32] = "3", sm[32] = "n/a";
        double g = cu_jv_get_number(lim, "clip_accel_g"), cm = cu_jv_get_number(lim, "clearance_margin_m");
        double smv = cu_jv_get_number(lim, "stability_margin"), T = cu_jv_get_number(lim, "clip_duration_s");
        const char *clip = cu_jv_get_string(lim, "clip");
        if (isfinite(T))
            snprintf(dur, sizeof dur, "%.3g", T * 1e3);
        if (isfinite(smv))
            snprintf(sm, sizeof sm, "%.3g", smv);
        if ((st = cu_rp_para(r, err,
                             "Each area is judged against: the %s clip acceleration over %s ms at most %s g, a "
                             "clearance to the ground of at least %s m, a stability margin of at least %s%s%s%s.",
                             clip ? cu_rp_esc(r, clip) : "", dur, cu_rp_num(a, sizeof a, g, 3),
                             cu_rp_num(b, sizeof b, cm, 3), sm, lsrc ? " (" : "", lsrc ? cu_rp_esc(r, lsrc) : "",
                             lsrc ? ")" : "")))
            return st;
    }
    if (cu_jv_size(areas) == 0)
        return CU_OK;
    cu_table *a = cu_rp_table(r, 7, err);
    if (!a)
        return err->status;
    if ((st = cu_table_column(a, 0, "Area", 0.6, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(a, 1, "Mass / kg, speed / (m/s)", 1.9, CU_ALIGN_LEFT, 1, err)) ||
        (st = cu_table_column(a, 2, "Opening", 0.8, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(a, 3, "Worst clip", 0.9, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(a, 4, "Worst clearance", 1.0, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(a, 5, "Worst point", 1.3, CU_ALIGN_RIGHT, 1, err)) ||
        (st = cu_table_column(a, 6, "Verdict", 1.1, CU_ALIGN_CENTER, 0, err)))
        return st;
    cu_table_font_size(a, 7.4);
    for (size_t i = 0; i < cu_jv_size(areas); i++) {
        const cu_jval *it = cu_jv_item(areas, i);
        int row = cu_table_add_row(a);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        const cu_jval *m = cu_jv_get(it, "mass_kg"), *vv = cu_jv_get(it, "velocity_m_s");
        const char *id = cu_jv_get_string(it, "id");
        char b[4][32];
        double wg = cu_jv_get_number(it, "worst_clip_accel_g"), wc = cu_jv_get_number(it, "worst_clearance_m");
        const cu_jval *at = cu_jv_get(it, "worst_at");
        const char *w = cu_rp_verdict_word(cu_jv_get_string(it, "verdict"));
        if ((st = id ? cu_table_set(a, row, 0, id, err) : cu_table_setf(a, row, 0, err, "%zu", i + 1)) ||
            (st = cu_table_setf(a, row, 1, err, "%.4g\xe2\x80\x93%.4g, %.3g\xe2\x80\x93%.3g",
                                cu_jv_number(cu_jv_item(m, 0)), cu_jv_number(cu_jv_item(m, 1)),
                                cu_jv_number(cu_jv_item(vv, 0)), cu_jv_number(cu_jv_item(vv, 1)))) ||
            (st = cu_table_setf(a, row, 2, err, "%.0f %%", 100 * cu_jv_get_number(it, "opening"))) ||
            (st = cu_table_setf(a, row, 3, err, "%s g", cu_rp_num(b[0], 32, wg, 3))) ||
            (st = cu_table_setf(a, row, 4, err, "%s m", cu_rp_num(b[1], 32, wc, 3))) ||
            (st = at ? cu_table_setf(a, row, 5, err, "%s kg, %s m/s", cu_rp_num(b[2], 32, cu_jv_get_number(at, "mass_kg"), 3),
                                     cu_rp_num(b[3], 32, cu_jv_get_number(at, "velocity_m_s"), 3))
                     : cu_table_set(a, row, 5, "\xe2\x80\x94", err)) ||
            (st = w ? cu_table_verdict(a, row, 6, w, err) : cu_table_set(a, row, 6, "not judged", err)))
            return st;
    }
    if ((st = cu_rp_table_block(r, a, "Every area of the table with its stated setting, checked over its enlarged box",
                                err)))
        return st;
    for (size_t i = 0; i < cu_jv_size(areas); i++) {
        const cu_jval *it = cu_jv_item(areas, i);
        const char *w = cu_rp_verdict_word(cu_jv_get_string(it, "verdict")), *why = cu_jv_get_string(it, "reason");
        const char *id = cu_jv_get_string(it, "id");
        if (w && strcmp(w, "PASS") && why && *why &&
            (st = cu_rp_note(r, err, "<b>Area %s</b> (%s): %s", cu_rp_esc(r, id ? id : "?"), w, cu_rp_esc(r, why))))
            return st;
    }
    return CU_OK;
}
