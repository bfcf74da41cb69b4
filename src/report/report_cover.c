/* report_cover.c -- the cover page: what was assessed, against what, the overall verdict, and
 * the SHA-256 of every input. */
#include <stdio.h>
#include <string.h>

#include "report_int.h"
#include "version.h"

/* The inputs of the run as the results list them: an array of {path|file, sha256, role}. */
static const cu_jval *run_inputs(const cu_rp *r)
{
    static const char *const where[] = {"inputs", "provenance.inputs", "provenance.files", "provenance.sha256",
                                        "verification.inputs", NULL};
    for (const char *const *w = where; *w; w++) {
        const cu_jval *v = cu_jv_path(r->R, *w);
        if (cu_jv_size(v) > 0)
            return v;
    }
    return NULL;
}

/* Base name for the table: long paths break badly in a narrow column. */
static const char *short_path(const char *p)
{
    size_t n = strlen(p);
    return n > 60 ? p + n - 60 : p;
}

/* One row per input file: role, file, SHA-256.  Also used by the appendix. */
cu_table *cu_rp_inputs_table(cu_rp *r, cu_error *err)
{
    cu_table *t = cu_rp_table(r, 3, err);
    if (!t)
        return NULL;
    if (cu_table_column(t, 0, "Input", 1.05, CU_ALIGN_LEFT, 0, err) ||
        cu_table_column(t, 1, "File", 2.0, CU_ALIGN_LEFT, 0, err) ||
        cu_table_column(t, 2, "SHA-256", 4.3, CU_ALIGN_LEFT, 1, err))
        return NULL;
    cu_table_font_size(t, 6.8);
    const cu_jval *in = run_inputs(r);
    for (size_t i = 0; i < cu_jv_size(in); i++) {
        const cu_jval *it = cu_jv_is(in, CU_JARRAY) ? cu_jv_item(in, i) : cu_jv_value(in, i);
        const char *role = NULL, *path = NULL, *sha = NULL;
        if (cu_jv_is(in, CU_JOBJECT) && cu_jv_string(it)) {
            /* {"cushion.yaml": "ab12..."} */
            path = cu_jv_key(in, i);
            sha = cu_jv_string(it);
        } else {
            role = cu_jv_get_string(it, "role");
            if (!role)
                role = cu_jv_key(in, i);
            path = cu_jv_get_string(it, "path");
            if (!path)
                path = cu_jv_get_string(it, "file");
            sha = cu_jv_get_string(it, "sha256");
        }
        if (!path && !sha)
            continue;
        int row = cu_table_add_row(t);
        if (row < 0 || cu_table_set(t, row, 0, role ? role : "input of the run", err) ||
            cu_table_set(t, row, 1, short_path(path ? path : "?"), err) ||
            cu_table_set(t, row, 2, sha ? sha : "not recorded", err))
            return NULL;
    }
    /* what the report itself read */
    for (int i = 0; i < r->nsrc; i++) {
        int row = cu_table_add_row(t);
        char role[96];
        snprintf(role, sizeof role, "%s (read by the report)", r->src[i].role);
        if (row < 0 || cu_table_set(t, row, 0, role, err) || cu_table_set(t, row, 1, r->src[i].shown, err) ||
            cu_table_set(t, row, 2, r->src[i].sha256, err))
            return NULL;
    }
    for (int i = 0; i < r->nextra; i++) {
        int row = cu_table_add_row(t);
        if (row < 0 || cu_table_set(t, row, 0, r->extra[i].role, err) ||
            cu_table_set(t, row, 1, short_path(r->extra[i].path), err) || cu_table_set(t, row, 2, r->extra[i].sha256, err))
            return NULL;
    }
    int row = cu_table_add_row(t);
    if (row < 0 || cu_table_set(t, row, 0, "report template", err) ||
        cu_table_set(t, row, 1, short_path(r->tpl_path), err) || cu_table_set(t, row, 2, r->tpl_sha, err))
        return NULL;
    return t;
}

static cu_status field_row(cu_table *t, const char *label, const char *value, cu_error *err)
{
    if (!value || !*value)
        return CU_OK;
    int row = cu_table_add_row(t);
    if (row < 0)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    cu_status st = cu_table_set(t, row, 0, label, err);
    if (!st)
        st = cu_table_bold(t, row, 0, 1, err);
    if (!st)
        st = cu_table_set(t, row, 1, value, err);
    return st;
}

static const char *const FIELDS[] = {"cushion", "manufacturer", "standard", "edition", "case",
                                     "scenes",  "date",         "program",  NULL};

cu_status cu_rp_cover(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err)
{
    *present = 1;
    cu_status st;
    const char *issuer = cu_rp_opt_text(sec, "issuer", "Cushion \xc2\xb7 safety certification calculator");
    const char *subtitle = cu_rp_opt_text(sec, "subtitle", NULL);
    if ((st = cu_pdfdoc_space(r->doc, 1, err)))
        return st;
    if ((st = cu_rp_para(r, err, "<span size=\"9728\" foreground=\"#555555\">%s</span>",
                         cu_rp_esc(r, issuer))) ||
        (st = cu_pdfdoc_space(r->doc, 26, err)) ||
        (st = cu_rp_para(r, err, "<span size=\"27648\" weight=\"bold\" foreground=\"#1F3B5E\">%s</span>",
                         cu_rp_esc(r, title))))
        return st;
    const char *sub = subtitle ? subtitle : r->cushion;
    if (sub && *sub && (st = cu_rp_para(r, err, "<span size=\"15360\" foreground=\"#1F3B5E\">%s</span>",
                                        cu_rp_esc(r, sub))))
        return st;
    const char *std = cu_rp_standard_name(r);
    if (std && (st = cu_rp_para(r, err, "<span size=\"11264\">Assessed against %s</span>", cu_rp_esc(r, std))))
        return st;
    if ((st = cu_pdfdoc_space(r->doc, 22, err)))
        return st;

    const char *overall = cu_rp_overall(r);
    if (*overall) {
        cu_table *v = cu_rp_table(r, 2, err);
        if (!v)
            return err->status;
        cu_table_font_size(v, 15.0);
        if ((st = cu_table_column(v, 0, "", 1.3, CU_ALIGN_LEFT, 0, err)) ||
            (st = cu_table_column(v, 1, "", 1.0, CU_ALIGN_CENTER, 0, err)))
            return st;
        int row = cu_table_add_row(v);
        if (row < 0 || (st = cu_table_set(v, row, 0, "Overall verdict", err)) ||
            (st = cu_table_bold(v, row, 0, 1, err)) || (st = cu_table_verdict(v, row, 1, overall, err)))
            return row < 0 ? cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory") : st;
        if ((st = cu_pdfdoc_table(r->doc, v, err)))
            return st;
        /* why, in numbers: scenes and declared-data checks */
        int sf = 0, si = 0, df = 0, nd = (int)cu_jv_size(cu_jv_get(r->R, "declared_checks"));
        for (int i = 0; i < r->nscenes; i++) {
            sf += !strcmp(r->scenes[i].verdict, "FAIL");
            si += !strcmp(r->scenes[i].verdict, "INCONCLUSIVE");
        }
        for (int i = 0; i < nd; i++) {
            const char *w = cu_rp_verdict_word(cu_jv_get_string(cu_jv_item(cu_jv_get(r->R, "declared_checks"), (size_t)i), "verdict"));
            df += w && strcmp(w, "PASS");
        }
        char expl[512], decl[160] = "";
        if (nd)
            snprintf(decl, sizeof decl, "; %d of the %d declared-data checks %s", df, nd,
                     df == 1 ? "does not hold" : "do not hold");
        const cu_jval *areas = cu_jv_path(r->R, "verification.areas");
        if (r->nscenes == 0 && cu_jv_size(areas) > 0) {
            /* an inspector's verification: the verdict is over the table's areas */
            int af = 0, ai = 0, na = (int)cu_jv_size(areas);
            for (int i = 0; i < na; i++) {
                const char *w = cu_rp_verdict_word(cu_jv_get_string(cu_jv_item(areas, (size_t)i), "verdict"));
                af += w && !strcmp(w, "FAIL");
                ai += !w || !strcmp(w, "INCONCLUSIVE");
            }
            snprintf(expl, sizeof expl,
                     "%d of the %d areas of the settings table %s and %d %s inconclusive in the independent "
                     "re-run (every area sampled over its enlarged box).",
                     af, na, af == 1 ? "fails" : "fail", ai, ai == 1 ? "is" : "are");
        } else if (!strcmp(overall, "PASS"))
            snprintf(expl, sizeof expl,
                     "Every scene of the test matrix passed every deciding criterion, each with a margin larger than "
                     "its numerical error%s.",
                     nd ? ", and every declared-data check passed" : "");
        else
            snprintf(expl, sizeof expl, "%d of the %d scenes failed and %d %s inconclusive%s.", sf, r->nscenes, si,
                     si == 1 ? "is" : "are", decl);
        if ((st = cu_rp_note(r, err, "%s", expl)) || (st = cu_pdfdoc_space(r->doc, 10, err)))
            return st;
    }

    cu_table *f = cu_rp_table(r, 2, err);
    if (!f)
        return err->status;
    cu_table_font_size(f, 9.5);
    if ((st = cu_table_column(f, 0, "", 1.0, CU_ALIGN_LEFT, 0, err)) ||
        (st = cu_table_column(f, 1, "", 3.0, CU_ALIGN_LEFT, 0, err)))
        return st;
    cu_ynode fl = sec ? cu_ymap_find(sec, "fields") : (cu_ynode){0};
    size_t nf = cu_yseq_size(&fl);
    for (size_t i = 0; i < (nf ? nf : 8); i++) {
        const char *name = FIELDS[i];
        if (nf) {
            cu_ynode it = cu_yseq_item(&fl, i);
            int k;
            if ((st = cu_ynode_enum(&it, FIELDS, &k, err)))
                return st;
            name = FIELDS[k];
        }
        char buf[512];
        if (!strcmp(name, "cushion"))
            st = field_row(f, "Cushion", r->cushion, err);
        else if (!strcmp(name, "manufacturer"))
            st = field_row(f, "Manufacturer", cu_rp_manufacturer(r), err);
        else if (!strcmp(name, "standard"))
            st = field_row(f, "Standard", std, err);
        else if (!strcmp(name, "edition"))
            st = field_row(f, "Edition", cu_rp_text(r, "standard.edition"), err);
        else if (!strcmp(name, "case")) {
            st = field_row(f, "Case", cu_rp_case_name(r), err);
        } else if (!strcmp(name, "scenes")) {
            if (r->nscenes > 1) {
                snprintf(buf, sizeof buf, "%d scenes of the test matrix", r->nscenes);
                st = field_row(f, "Scope", buf, err);
            }
        } else if (!strcmp(name, "date"))
            st = field_row(f, "Date", r->date_text, err);
        else if (!strcmp(name, "program")) {
            const char *ver = cu_rp_text(r, "program.version");
            if (!ver)
                ver = cu_rp_text(r, "version");
            if (ver && strcmp(ver, CU_VERSION))
                snprintf(buf, sizeof buf, "results by cushion %s, report by cushion %s", ver, CU_VERSION);
            else
                snprintf(buf, sizeof buf, "cushion %s", CU_VERSION);
            st = field_row(f, "Program", buf, err);
        }
        if (st)
            return st;
    }
    if (cu_table_rows(f) > 0 && (st = cu_pdfdoc_table(r->doc, f, err)))
        return st;

    if (cu_rp_opt_bool(sec, "inputs", 1)) {
        cu_table *in = cu_rp_inputs_table(r, err);
        if (!in)
            return err->status;
        if ((st = cu_pdfdoc_space(r->doc, 6, err)) ||
            (st = cu_rp_table_block(r, in, "Inputs and their SHA-256 checksums", err)))
            return st;
    }
    const char *statement = cu_rp_opt_text(sec, "statement", NULL);
    if (statement && (st = cu_rp_note(r, err, "%s", cu_rp_esc(r, statement))))
        return st;
    return cu_pdfdoc_page_break(r->doc, err);
}
