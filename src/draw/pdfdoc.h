/* pdfdoc.h -- A4 PDF documents: flowing text, charts and tables, "page N of M", bookmarks.
 *
 * A document is built as a list of blocks (headings, paragraphs, drawings, tables, page
 * breaks) and laid out only when it is written: the layout pass measures every block with
 * pango on the PDF surface itself and breaks pages, so the page count is known before the
 * first footer ("page 1 of M") is drawn.  Paragraphs break between lines, tables between rows
 * (the header row repeats on each page), a heading never ends a page (it moves with the
 * start of the block after it), a drawing is never split nor parted from its caption, and a
 * keep group (cu_pdfdoc_keep_begin) stays on one page.  Lines break at spaces only, never inside
 * an identifier (textbreak.h).
 *
 * Reproducible output: the PDF creation and modification dates are set from meta.date, so the
 * same document gives byte-identical files (cairo 1.16 otherwise writes the clock time).
 * The file is written through cu_atomic_open/commit: a failed run leaves no partial PDF.
 *
 * Blocks borrow charts, tables and drawing callbacks' user data: they must stay alive until
 * cu_pdfdoc_write() returns.  Texts are copied.  Headings and captions are plain text; the
 * paragraph functions take pango markup (<b>, <i>, <sub>, <sup>, <span ...>).
 */
#ifndef CU_PDFDOC_H
#define CU_PDFDOC_H

#include <stddef.h>

#include "chart.h"
#include "error.h"

#define CU_A4_WIDTH_PT 595.28
#define CU_A4_HEIGHT_PT 841.89
/* The text body: 20 mm margins left and right, 25 mm top, 22 mm bottom. */
#define CU_PAGE_LEFT_PT 56.69
#define CU_PAGE_TOP_PT 70.87
#define CU_PAGE_BOTTOM_PT (CU_A4_HEIGHT_PT - 62.36)
#define CU_BODY_WIDTH_PT (CU_A4_WIDTH_PT - 2 * CU_PAGE_LEFT_PT)
#define CU_BODY_HEIGHT_PT (CU_PAGE_BOTTOM_PT - CU_PAGE_TOP_PT)

typedef struct {
    const char *title, *author, *subject, *keywords; /* PDF metadata; NULL: none */
    /* "YYYY-MM-DD" or "YYYY-MM-DDThh:mm[:ss][Z|+hh:mm|-hh:mm]": the creation and modification
     * date written into the PDF.  NULL: cairo writes the current time (not reproducible). */
    const char *date;
    const char *header_left;  /* running header; NULL: the title */
    const char *header_right; /* NULL: the date part of meta.date, or nothing */
    const char *footer_left;  /* NULL: "cushion <version>" */
    int number_headings;      /* 1: headings get "1", "1.2", "1.2.3" in front */
    int cover;                /* 1: page 1 is a cover: no running header, no rule */
} cu_pdfdoc_meta;

typedef struct cu_pdfdoc cu_pdfdoc;

/* A new empty document; strings of meta are copied.  CU_EINPUT for a malformed date. */
cu_status cu_pdfdoc_new(const cu_pdfdoc_meta *meta, cu_pdfdoc **doc, cu_error *err);
void cu_pdfdoc_free(cu_pdfdoc *doc);

/* Every block function fails with CU_EINPUT or CU_ENOMEM; a failure is also remembered, and
 * cu_pdfdoc_write() then refuses to write the document (returning the first error). */

/* Heading of level 1..3 (plain text); it is also a bookmark, nested by level. */
cu_status cu_pdfdoc_heading(cu_pdfdoc *doc, int level, const char *text, cu_error *err);
/* A paragraph of body text in pango markup. */
cu_status cu_pdfdoc_paragraph(cu_pdfdoc *doc, const char *markup, cu_error *err);
/* Small grey text (notes, sources, figure captions) in pango markup; keep_with_next = 1 puts
 * it on the page of the block that follows (a caption above its figure). */
cu_status cu_pdfdoc_note(cu_pdfdoc *doc, const char *markup, int keep_with_next, cu_error *err);
/* A figure caption under the drawing just added (pango markup, small grey text): the drawing
 * and its caption go on the same page (the drawing moves to the next page when its caption
 * would not fit under it). */
cu_status cu_pdfdoc_caption(cu_pdfdoc *doc, const char *markup, cu_error *err);
/* Vertical space in points (dropped at the top of a page). */
cu_status cu_pdfdoc_space(cu_pdfdoc *doc, double pt, cu_error *err);
cu_status cu_pdfdoc_page_break(cu_pdfdoc *doc, cu_error *err);
/* A drawing of the full body width and the given height (<= CU_BODY_HEIGHT_PT), placed at the
 * cursor or on the next page when it does not fit. */
cu_status cu_pdfdoc_drawing(cu_pdfdoc *doc, double height_pt, cu_draw_fn fn, void *user, cu_error *err);
/* The same drawing allowed to shrink down to min_height_pt when it is in a keep group that
 * would not fit on one page at the heights asked for: the group's flexible drawings give up
 * height in proportion to what each may give, just enough for the group to fit (a group that
 * does not fit even then keeps the heights asked for and flows on).  The callback is told the
 * height it got. */
cu_status cu_pdfdoc_drawing_flex(cu_pdfdoc *doc, double height_pt, double min_height_pt, cu_draw_fn fn, void *user,
                                 cu_error *err);
cu_status cu_pdfdoc_chart(cu_pdfdoc *doc, const cu_chart *chart, double height_pt, cu_error *err);
/* A table of the full body width, split between rows across pages. */
cu_status cu_pdfdoc_table(cu_pdfdoc *doc, const cu_table *table, cu_error *err);
/* A table of contents (headings of level 1 and 2 with their page numbers) at this point. */
cu_status cu_pdfdoc_contents(cu_pdfdoc *doc, cu_error *err);

/* Keep the blocks added from keep_begin to keep_end on one page: when they do not fit in what
 * is left of the current page they start on a new one, so that a scene of the dossier (heading,
 * table, figures with their captions) is read without turning a page, and two short groups
 * still share a page.  A group taller than a page starts on a new page and flows on like any
 * other blocks.  Groups do not nest (CU_EINPUT). */
cu_status cu_pdfdoc_keep_begin(cu_pdfdoc *doc, cu_error *err);
cu_status cu_pdfdoc_keep_end(cu_pdfdoc *doc, cu_error *err);

/* Where the layout put things, for the page budget of the report and its tests: a mark is the
 * number of blocks added so far; after cu_pdfdoc_write(), cu_pdfdoc_pages_of() gives the first
 * and last page holding any of the blocks added between the marks from (inclusive) and to
 * (exclusive), and returns 0 (pages 0) when none of them was placed. */
size_t cu_pdfdoc_mark(const cu_pdfdoc *doc);
int cu_pdfdoc_pages_of(const cu_pdfdoc *doc, size_t from, size_t to, int *first, int *last);

/* Lay out, draw and write the PDF to path (parent directories are created).  pages (may be
 * NULL) gets the page count.  CU_EIO when the file cannot be written; the document can be
 * written again. */
cu_status cu_pdfdoc_write(cu_pdfdoc *doc, const char *path, int *pages, cu_error *err);

/* Escape text for use inside pango markup (& < > " '); the result is malloc'ed (NULL when out
 * of memory). */
char *cu_markup_escape(const char *text);

/* Render one drawing alone into a PNG of w_pt x h_pt points at dpi dots per inch, on white,
 * written atomically (the same callback as a PDF drawing, e.g. cu_chart_draw_cb). */
cu_status cu_png_write(const char *path, double w_pt, double h_pt, double dpi, cu_draw_fn fn, void *user,
                       cu_error *err);

#endif
