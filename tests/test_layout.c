/* test_layout.c -- the page layout of issue 15: the line-break rule (textbreak.h) on its own and
 * in the pango layouts of paragraphs, table cells and legends (no break inside an identifier,
 * a cell too narrow for a word shrinks its font), keep groups and flexible drawings of pdfdoc
 * (a group on one page, two small ones sharing a page, a group taller than a page flowing on),
 * and the second y scale of a chart. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <pango/pangocairo.h>

#include "chart.h"
#include "pdfdoc.h"
#include "textbreak.h"
#include "tst.h"

/* ---- the rule --------------------------------------------------------------------------- */

TEST(textbreak_only_at_spaces)
{
    const char *t = "min_clearance_m of 150kg-16m-edge-sphere, out/sp16/results.json";
    size_t n = strlen(t);
    CHECK(cu_text_may_break(t, n, 0));
    for (size_t i = 1; i < n; i++) {
        int at_word_start = t[i - 1] == ' ' && t[i] != ' ';
        if (cu_text_may_break(t, n, i) != at_word_start)
            tst_fail(__FILE__, __LINE__, "break at %zu ('%.6s') is %d", i, t + i, cu_text_may_break(t, n, i));
    }
    /* inside each identifier: after '_', '-', '/', '.', and inside the words */
    CHECK(!cu_text_may_break(t, n, 4));                                   /* min_|clearance */
    CHECK(!cu_text_may_break(t, n, (size_t)(strstr(t, "16m-") - t) + 4)); /* 16m-|edge */
    CHECK(!cu_text_may_break(t, n, (size_t)(strstr(t, "sp16/") - t)));   /* out/|sp16 */
    CHECK(cu_text_may_break(t, n, (size_t)(strstr(t, "of") - t)));
    CHECK(!cu_text_may_break(t, n, n)); /* past the end */
    /* a no-break space keeps a figure and its unit together */
    const char *u = "48.85\xc2\xa0g limit";
    CHECK(!cu_text_may_break(u, strlen(u), 5) && !cu_text_may_break(u, strlen(u), 7));
    CHECK(cu_text_may_break(u, strlen(u), 9));

    /* the words are the runs between spaces, line ends and tabs */
    const char *w = "  a_b\tc-d\n\ne/f  ";
    size_t pos = 0, a, b;
    const char *expect[] = {"a_b", "c-d", "e/f"};
    int k = 0;
    while (cu_text_next_word(w, strlen(w), &pos, &a, &b)) {
        CHECK(k < 3);
        if (k < 3)
            CHECK(b - a == strlen(expect[k]) && !strncmp(w + a, expect[k], b - a));
        k++;
    }
    CHECK_INT(k, 3);
    CHECK_INT((long)pos, (long)strlen(w));
    pos = 0;
    CHECK(!cu_text_next_word("   ", 3, &pos, &a, &b));
}

/* Every line of a wrapped layout begins where the rule allows. */
static int lines_follow_rule(PangoLayout *l, int *nlines)
{
    const char *text = pango_layout_get_text(l);
    size_t n = strlen(text);
    int ok = 1;
    *nlines = pango_layout_get_line_count(l);
    for (int i = 0; i < *nlines; i++) {
        PangoLayoutLine *line = pango_layout_get_line_readonly(l, i);
        if (!cu_text_may_break(text, n, (size_t)line->start_index))
            ok = 0;
    }
    return ok;
}

TEST(textbreak_pango_layout_never_cuts_an_identifier)
{
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 10, 10);
    cairo_t *cr = cairo_create(s);
    static const char *const texts[] = {
        "the check ground_contact.min_clearance of scene 150kg-16m-off-centre-sphere read out/sp16/results.json",
        "<b>envelope:</b> curve implied by HIC15 &lt;= 700 for tip_over.min_stability_margin, cushion-large.yaml"};
    for (int markup = 0; markup < 2; markup++) {
        PangoLayout *l = pango_cairo_create_layout(cr);
        PangoFontDescription *fd = pango_font_description_from_string("DejaVu Sans 9");
        pango_layout_set_font_description(l, fd);
        pango_font_description_free(fd);
        if (markup)
            pango_layout_set_markup(l, texts[1], -1);
        else
            pango_layout_set_text(l, texts[0], -1);
        /* narrow: every word on a line of its own, the long ones wider than the line */
        pango_layout_set_width(l, 60 * PANGO_SCALE);
        pango_layout_set_wrap(l, PANGO_WRAP_WORD);
        int plain_lines;
        lines_follow_rule(l, &plain_lines);
        cu_layout_keep_words(l);
        int lines;
        CHECK(lines_follow_rule(l, &lines));
        CHECK(lines >= 6);            /* it did wrap, at the spaces */
        CHECK(plain_lines > lines);   /* pango alone breaks inside them (after '-', '/', '.') */
        g_object_unref(l);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(s);
}

TEST(table_cell_shrinks_rather_than_cutting_an_identifier)
{
    cu_error e;
    cu_table *t = cu_table_new(2);
    CHECK(t != NULL);
    if (!t)
        return;
    CHECK_INT(cu_table_column(t, 0, "Check", 1, CU_ALIGN_LEFT, 0, &e), CU_OK);
    CHECK_INT(cu_table_column(t, 1, "Value", 1, CU_ALIGN_RIGHT, 1, &e), CU_OK);
    int r0 = cu_table_add_row(t), r1 = cu_table_add_row(t), r2 = cu_table_add_row(t);
    CHECK_INT(cu_table_set(t, r0, 0, "ok", &e), CU_OK);
    CHECK_INT(cu_table_set(t, r1, 0, "ground_contact.min_clearance", &e), CU_OK);
    CHECK_INT(cu_table_set(t, r2, 0, "minimum clearance to the ground of the body", &e), CU_OK);
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 10, 10);
    cairo_t *cr = cairo_create(s);
    /* 160 pt: a column of 80 pt, narrower than the identifier at 8.5 pt */
    double h0 = cu_table_row_height(t, cr, 160, r0), h1 = cu_table_row_height(t, cr, 160, r1),
           h2 = cu_table_row_height(t, cr, 160, r2);
    CHECK(h1 <= h0 + 1e-9); /* one line, in a smaller font: not cut in two */
    CHECK(h2 > 1.8 * h0);   /* words wrap at their spaces */
    cu_table_compact(t, 1);
    CHECK(cu_table_row_height(t, cr, 160, r0) < h0); /* less padding */
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    cu_table_free(t);
}

/* ---- keep groups ------------------------------------------------------------------------ */

static void box(cairo_t *cr, double x, double y, double w, double h, void *user)
{
    (void)user;
    cairo_rectangle(cr, x, y, w, h);
    cairo_set_source_rgb(cr, 0.7, 0.7, 0.7);
    cairo_fill(cr);
}

/* A new empty document (the test fails and returns NULL when it cannot be made). */
static cu_pdfdoc *new_doc(const char *title)
{
    cu_error e;
    cu_pdfdoc_meta meta = {.title = title, .date = "2024-01-01"};
    cu_pdfdoc *d = NULL;
    if (cu_pdfdoc_new(&meta, &d, &e) != CU_OK)
        tst_fail(__FILE__, __LINE__, "cu_pdfdoc_new: %s", e.message);
    return d;
}

/* Pages of the blocks between two marks. */
static void span(const cu_pdfdoc *d, size_t a, size_t b, int *first, int *last)
{
    if (!cu_pdfdoc_pages_of(d, a, b, first, last))
        tst_fail(__FILE__, __LINE__, "blocks [%zu, %zu) were not placed", a, b);
}

TEST(pdfdoc_keep_group_refuses_bad_nesting)
{
    cu_error e;
    cu_pdfdoc *d = new_doc("keep");
    if (!d)
        return;
    CHECK_INT(cu_pdfdoc_keep_end(d, &e), CU_EINPUT); /* an end needs a begin */
    char path[1024];
    snprintf(path, sizeof path, "%s/layout/bad.pdf", tst_tmpdir());
    CHECK_INT(cu_pdfdoc_write(d, path, NULL, &e), CU_EINPUT); /* remembered: nothing written */
    cu_pdfdoc_free(d);
    if (!(d = new_doc("keep")))
        return;
    CHECK_INT(cu_pdfdoc_keep_begin(d, &e), CU_OK);
    CHECK_INT(cu_pdfdoc_keep_begin(d, &e), CU_EINPUT); /* groups do not nest */
    cu_pdfdoc_free(d);
}

TEST(pdfdoc_keep_group_stays_on_one_page)
{
    cu_error e;
    cu_pdfdoc *d = new_doc("keep");
    if (!d)
        return;
    const double H = CU_BODY_HEIGHT_PT;
    /* a third of a page, then a group of a quarter page: it fits, stays on page 1 */
    CHECK_INT(cu_pdfdoc_drawing(d, H / 3, box, NULL, &e), CU_OK);
    size_t g1 = cu_pdfdoc_mark(d);
    CHECK_INT(cu_pdfdoc_keep_begin(d, &e), CU_OK);
    CHECK_INT(cu_pdfdoc_heading(d, 2, "Scene one", &e), CU_OK);
    CHECK_INT(cu_pdfdoc_drawing(d, H / 4, box, NULL, &e), CU_OK);
    CHECK_INT(cu_pdfdoc_caption(d, "Figure 1 -- one", &e), CU_OK);
    CHECK_INT(cu_pdfdoc_keep_end(d, &e), CU_OK);
    /* two thirds of a page with a heading: would split on page 1, so it moves whole to page 2 */
    size_t g2 = cu_pdfdoc_mark(d);
    CHECK_INT(cu_pdfdoc_keep_begin(d, &e), CU_OK);
    CHECK_INT(cu_pdfdoc_heading(d, 2, "Scene two", &e), CU_OK);
    CHECK_INT(cu_pdfdoc_paragraph(d, "What was dropped how.", &e), CU_OK);
    CHECK_INT(cu_pdfdoc_drawing(d, H / 3, box, NULL, &e), CU_OK);
    CHECK_INT(cu_pdfdoc_caption(d, "Figure 2 -- two", &e), CU_OK);
    CHECK_INT(cu_pdfdoc_drawing(d, H / 3, box, NULL, &e), CU_OK);
    CHECK_INT(cu_pdfdoc_caption(d, "Figure 3 -- three", &e), CU_OK);
    CHECK_INT(cu_pdfdoc_keep_end(d, &e), CU_OK);
    /* a small group after it shares page 2 */
    size_t g3 = cu_pdfdoc_mark(d);
    CHECK_INT(cu_pdfdoc_keep_begin(d, &e), CU_OK);
    CHECK_INT(cu_pdfdoc_heading(d, 2, "Scene three", &e), CU_OK);
    CHECK_INT(cu_pdfdoc_drawing(d, H / 8, box, NULL, &e), CU_OK);
    CHECK_INT(cu_pdfdoc_keep_end(d, &e), CU_OK);
    /* a group taller than a page starts on a new page and flows on */
    size_t g4 = cu_pdfdoc_mark(d);
    CHECK_INT(cu_pdfdoc_keep_begin(d, &e), CU_OK);
    CHECK_INT(cu_pdfdoc_heading(d, 2, "Scene four", &e), CU_OK);
    for (int k = 0; k < 3; k++)
        CHECK_INT(cu_pdfdoc_drawing(d, H / 2.2, box, NULL, &e), CU_OK);
    CHECK_INT(cu_pdfdoc_keep_end(d, &e), CU_OK);
    size_t end = cu_pdfdoc_mark(d);
    char path[1024];
    snprintf(path, sizeof path, "%s/layout/keep.pdf", tst_tmpdir());
    int pages = 0;
    CHECK_INT(cu_pdfdoc_write(d, path, &pages, &e), CU_OK);
    int f, l;
    span(d, g1, g2, &f, &l);
    CHECK(f == 1 && l == 1);
    span(d, g2, g3, &f, &l);
    CHECK(f == 2 && l == 2); /* moved whole, not split */
    span(d, g3, g4, &f, &l);
    CHECK(f == 2 && l == 2); /* shares the page */
    span(d, g4, end, &f, &l);
    CHECK(f == 3 && l == 4); /* too tall for one page: from the top of one, flowing on */
    CHECK_INT(pages, 4);
    CHECK(!cu_pdfdoc_pages_of(d, end, end + 5, &f, &l) && f == 0 && l == 0);
    cu_pdfdoc_free(d);
}

TEST(pdfdoc_flexible_drawings_shrink_to_fit_their_group)
{
    cu_error e;
    const double H = CU_BODY_HEIGHT_PT;
    double got[3] = {0, 0, 0};
    for (int variant = 0; variant < 3; variant++) {
        cu_pdfdoc *d = new_doc("flex");
        if (!d)
            return;
        CHECK_INT(cu_pdfdoc_drawing_flex(d, 100, 120, box, NULL, &e), CU_EINPUT); /* least > asked */
        cu_pdfdoc_free(d);
        if (!(d = new_doc("flex")))
            return;
        size_t a = cu_pdfdoc_mark(d);
        cu_pdfdoc_keep_begin(d, &e);
        CHECK_INT(cu_pdfdoc_heading(d, 2, "Scene", &e), CU_OK);
        /* 0: fits as asked; 1: 60 pt too tall, may give 100; 2: may give only 20 */
        double want = variant == 0 ? H / 2 - 40 : H / 2 + 10, least = variant == 2 ? want - 10 : want - 50;
        CHECK_INT(cu_pdfdoc_drawing_flex(d, want, least, box, NULL, &e), CU_OK);
        CHECK_INT(cu_pdfdoc_drawing_flex(d, want, least, box, NULL, &e), CU_OK);
        cu_pdfdoc_keep_end(d, &e);
        size_t b = cu_pdfdoc_mark(d);
        char path[1024];
        snprintf(path, sizeof path, "%s/layout/flex%d.pdf", tst_tmpdir(), variant);
        int pages = 0;
        CHECK_INT(cu_pdfdoc_write(d, path, &pages, &e), CU_OK);
        int f, l;
        span(d, a, b, &f, &l);
        got[variant] = (double)(l - f + 1);
        CHECK_INT(pages, variant == 2 ? 2 : 1); /* shrinking 20 pt each cannot make it fit */
        cu_pdfdoc_free(d);
    }
    CHECK(got[0] == 1 && got[1] == 1 && got[2] == 2);
}

/* ---- a second y scale ------------------------------------------------------------------- */

TEST(chart_second_y_scale_takes_room_on_the_right)
{
    cu_error e;
    double x[3] = {0, 50, 100}, y[3] = {0, 48.8, 0};
    cu_chart *a = cu_chart_new(), *b = cu_chart_new();
    CHECK(a && b);
    if (!a || !b)
        return;
    for (int k = 0; k < 2; k++) {
        cu_chart *c = k ? b : a;
        CHECK_INT(cu_chart_axis(c, CU_AXIS_X, "Time t", "ms", 0, &e), CU_OK);
        CHECK_INT(cu_chart_axis(c, CU_AXIS_Y, "Acceleration a", "g", 0, &e), CU_OK);
        CHECK_INT(cu_chart_line(c, "a", x, y, 3, NULL, &e), CU_OK);
    }
    CHECK_INT(cu_chart_axis_y2(b, "Contact force F", "kN", 0.0, &e), CU_EINPUT);
    CHECK_INT(cu_chart_axis_y2(b, "Contact force F", "kN", NAN, &e), CU_EINPUT);
    CHECK_INT(cu_chart_axis_y2(b, "Contact force F", "kN", 150 * 9.80665e-3, &e), CU_OK);
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 600, 300);
    cairo_t *cr = cairo_create(s);
    cu_chart_geometry ga, gb;
    cu_chart_measure(a, cr, 0, 0, 400, 200, &ga);
    cu_chart_measure(b, cr, 0, 0, 400, 200, &gb);
    /* the same left axis and range, the plot narrower by the right-hand scale's labels and title */
    CHECK_NEAR(gb.plot.x, ga.plot.x, 1e-9);
    CHECK_NEAR(gb.y_hi, ga.y_hi, 1e-9);
    CHECK(gb.plot.w < ga.plot.w - 20);
    CHECK(gb.plot.x + gb.plot.w < 400 - 20);
    cu_chart_draw(b, cr, 0, 0, 400, 200);
    CHECK(cairo_status(cr) == CAIRO_STATUS_SUCCESS);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    cu_chart_free(a);
    cu_chart_free(b);
}
