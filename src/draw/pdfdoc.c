/* pdfdoc.c -- A4 PDF documents with flowing text, charts, tables and bookmarks (pdfdoc.h). */
#include "pdfdoc.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo-pdf.h>
#include <pango/pangocairo.h>

#include "fsutil.h"
#include "version.h"

/* Typography of the body, in points. */
#define BODY_PT 9.5
#define BODY_LEADING 2.2 /* extra space between lines */
#define NOTE_PT 7.8
#define NOTE_BEFORE 3.0
#define PARA_AFTER 5.0
#define BLOCK_AFTER 9.0
#define HEADER_PT 7.5

static const double HEAD_PT[3] = {15.0, 11.5, 10.0};
static const double HEAD_BEFORE[3] = {16.0, 11.0, 8.0};
static const double HEAD_AFTER[3] = {9.0, 5.0, 3.5};
#define H1_RULE_GAP 3.0

/* colours: a dark navy for headings and rules reads as near-black in greyscale print */
static const double NAVY[3] = {0.12, 0.23, 0.37};
static const double TEXT[3] = {0.08, 0.08, 0.08};
static const double GREY[3] = {0.38, 0.38, 0.38};

/* B_KEEP / B_KEEP_END enclose a group of blocks kept on one page (cu_pdfdoc_keep_begin) */
typedef enum { B_HEADING, B_PARA, B_NOTE, B_SPACE, B_BREAK, B_DRAW, B_TABLE, B_TOC, B_KEEP, B_KEEP_END } btype;

typedef struct {
    double top, height, baseline, x; /* relative to the layout's top, points */
} line_box;

typedef struct {
    btype type;
    int level;         /* heading 1..3 */
    char *text;        /* heading text (plain), paragraph / note markup */
    char number[32];   /* heading number "1.2", or "" */
    double height;     /* space, drawing (a flexible drawing: as laid out) */
    double want_h, min_h; /* a drawing: the height asked for, and the least it may shrink to */
    cu_draw_fn fn;
    void *user;
    const cu_table *table;
    int keep_next;
    int keep_prev;     /* caption: stays on the page of the drawing before it */
    /* layout results (valid during cu_pdfdoc_write) */
    PangoLayout *layout;
    line_box *lines;
    int nlines;
    double *row_h, head_h;
    int page;          /* heading: page where it was placed */
    double y;          /* heading: top of the heading on that page */
} block;

/* A piece of one block on one page: lines or rows [a, b) of it, drawn from y down. */
typedef struct {
    int block, page;
    double y;
    int a, b;
} frag;

struct cu_pdfdoc {
    char *title, *author, *subject, *keywords, *date, *header_left, *header_right, *footer_left;
    int number_headings, cover;
    block *b;
    size_t nb, cap;
    int counters[3];
    int in_keep; /* between cu_pdfdoc_keep_begin and _end */
    cu_error first_error; /* the first failed block call, remembered for write */
    /* during write */
    frag *f;
    size_t nf, capf;
    int pages;
};

/* ---- construction ----------------------------------------------------------------------- */

static int copy_opt(const char *s, char **out)
{
    *out = NULL;
    if (!s)
        return 1;
    *out = strdup(s);
    return *out != NULL;
}

static int all_digits(const char *s, int n)
{
    for (int i = 0; i < n; i++)
        if (s[i] < '0' || s[i] > '9')
            return 0;
    return 1;
}

static int num(const char *s, int n)
{
    int v = 0;
    for (int i = 0; i < n; i++)
        v = 10 * v + (s[i] - '0');
    return v;
}

/* Check an ISO 8601 date and bring it to the form cairo turns into a PDF date,
 * "YYYY-MM-DDThh:mm:ss" plus "Z" or "+hh:mm" / "-hh:mm" when a zone was given. */
static int normalise_date(const char *in, char *out, size_t size)
{
    size_t n = strlen(in);
    if (n < 10 || !all_digits(in, 4) || in[4] != '-' || !all_digits(in + 5, 2) || in[7] != '-' ||
        !all_digits(in + 8, 2))
        return 0;
    int y = num(in, 4), mo = num(in + 5, 2), d = num(in + 8, 2);
    static const int mdays[12] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (mo < 1 || mo > 12 || d < 1 || d > mdays[mo - 1])
        return 0;
    int leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    if (mo == 2 && d == 29 && !leap)
        return 0;
    int hh = 0, mm = 0, ss = 0;
    const char *p = in + 10;
    if (*p == 'T') {
        if (strlen(p) < 6 || !all_digits(p + 1, 2) || p[3] != ':' || !all_digits(p + 4, 2))
            return 0;
        hh = num(p + 1, 2);
        mm = num(p + 4, 2);
        p += 6;
        if (*p == ':') {
            if (!all_digits(p + 1, 2) || (p[1] && !p[2]))
                return 0;
            ss = num(p + 1, 2);
            p += 3;
        }
        if (hh > 23 || mm > 59 || ss > 59)
            return 0;
    }
    char zone[8] = "";
    if (*p == 'Z' && p[1] == '\0') {
        snprintf(zone, sizeof zone, "Z");
    } else if ((*p == '+' || *p == '-') && strlen(p) == 6 && all_digits(p + 1, 2) && p[3] == ':' &&
               all_digits(p + 4, 2) && num(p + 1, 2) <= 14 && num(p + 4, 2) <= 59) {
        snprintf(zone, sizeof zone, "%.6s", p);
    } else if (*p != '\0') {
        return 0;
    }
    /* the ranges are checked above; the modulo only tells the compiler the field widths */
    snprintf(out, size, "%04u-%02u-%02uT%02u:%02u:%02u%s", (unsigned)y % 10000u, (unsigned)mo % 100u,
             (unsigned)d % 100u, (unsigned)hh % 100u, (unsigned)mm % 100u, (unsigned)ss % 100u, zone);
    return 1;
}

cu_status cu_pdfdoc_new(const cu_pdfdoc_meta *meta, cu_pdfdoc **out, cu_error *err)
{
    *out = NULL;
    cu_pdfdoc_meta none = {0};
    if (!meta)
        meta = &none;
    char date[40] = "";
    if (meta->date && !normalise_date(meta->date, date, sizeof date))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "date",
                            "'%s' is not an ISO 8601 date (YYYY-MM-DD or YYYY-MM-DDThh:mm:ss)", meta->date);
    cu_pdfdoc *d = calloc(1, sizeof *d);
    if (!d)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    char footer[64];
    snprintf(footer, sizeof footer, "cushion %s", CU_VERSION);
    char day[11] = "";
    if (meta->date)
        snprintf(day, sizeof day, "%.10s", date);
    int ok = copy_opt(meta->title, &d->title) && copy_opt(meta->author, &d->author) &&
             copy_opt(meta->subject, &d->subject) && copy_opt(meta->keywords, &d->keywords) &&
             copy_opt(meta->date ? date : NULL, &d->date) &&
             copy_opt(meta->header_left ? meta->header_left : meta->title, &d->header_left) &&
             copy_opt(meta->header_right ? meta->header_right : day, &d->header_right) &&
             copy_opt(meta->footer_left ? meta->footer_left : footer, &d->footer_left);
    d->number_headings = meta->number_headings != 0;
    d->cover = meta->cover != 0;
    if (!ok) {
        cu_pdfdoc_free(d);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    }
    *out = d;
    return CU_OK;
}

static void release_layout(block *b)
{
    if (b->layout)
        g_object_unref(b->layout);
    b->layout = NULL;
    free(b->lines);
    b->lines = NULL;
    b->nlines = 0;
    free(b->row_h);
    b->row_h = NULL;
}

void cu_pdfdoc_free(cu_pdfdoc *d)
{
    if (!d)
        return;
    for (size_t i = 0; i < d->nb; i++) {
        release_layout(&d->b[i]);
        free(d->b[i].text);
    }
    free(d->b);
    free(d->f);
    free(d->title);
    free(d->author);
    free(d->subject);
    free(d->keywords);
    free(d->date);
    free(d->header_left);
    free(d->header_right);
    free(d->footer_left);
    free(d);
}

/* Record a failure of a block call (the first one wins) and pass it on. */
static cu_status fail(cu_pdfdoc *d, cu_error *err, cu_status st, const char *fmt, const char *arg)
{
    cu_error local;
    cu_error_set(&local, st, NULL, 0, 0, NULL, fmt, arg ? arg : "");
    if (d->first_error.status == CU_OK)
        d->first_error = local;
    if (err)
        *err = local;
    return st;
}

static block *push(cu_pdfdoc *d, btype type, cu_error *err)
{
    if (d->nb == d->cap) {
        size_t nc = d->cap ? 2 * d->cap : 32;
        block *q = realloc(d->b, nc * sizeof *q);
        if (!q) {
            fail(d, err, CU_ENOMEM, "out of memory%s", NULL);
            return NULL;
        }
        d->b = q;
        d->cap = nc;
    }
    block *b = &d->b[d->nb++];
    memset(b, 0, sizeof *b);
    b->type = type;
    return b;
}

cu_status cu_pdfdoc_heading(cu_pdfdoc *d, int level, const char *text, cu_error *err)
{
    if (level < 1 || level > 3)
        return fail(d, err, CU_EINPUT, "heading level must be 1, 2 or 3 ('%s')", text);
    if (!text || !*text)
        return fail(d, err, CU_EINPUT, "heading without text%s", NULL);
    char *t = strdup(text);
    if (!t)
        return fail(d, err, CU_ENOMEM, "out of memory%s", NULL);
    block *b = push(d, B_HEADING, err);
    if (!b) {
        free(t);
        return CU_ENOMEM;
    }
    b->level = level;
    b->text = t;
    b->keep_next = 1;
    d->counters[level - 1]++;
    for (int k = level; k < 3; k++)
        d->counters[k] = 0;
    if (d->number_headings) {
        if (level == 1)
            snprintf(b->number, sizeof b->number, "%d", d->counters[0]);
        else if (level == 2)
            snprintf(b->number, sizeof b->number, "%d.%d", d->counters[0], d->counters[1]);
        else
            snprintf(b->number, sizeof b->number, "%d.%d.%d", d->counters[0], d->counters[1], d->counters[2]);
    }
    return CU_OK;
}

static cu_status add_markup(cu_pdfdoc *d, btype type, const char *markup, int keep_next, cu_error *err)
{
    GError *gerr = NULL;
    if (!markup)
        markup = "";
    if (!pango_parse_markup(markup, -1, 0, NULL, NULL, NULL, &gerr)) {
        char msg[CU_ERR_TEXT];
        snprintf(msg, sizeof msg, "%s", gerr ? gerr->message : "?");
        if (gerr)
            g_error_free(gerr);
        return fail(d, err, CU_EINPUT, "paragraph markup is not valid: %s", msg);
    }
    char *t = strdup(markup);
    if (!t)
        return fail(d, err, CU_ENOMEM, "out of memory%s", NULL);
    block *b = push(d, type, err);
    if (!b) {
        free(t);
        return CU_ENOMEM;
    }
    b->text = t;
    b->keep_next = keep_next != 0;
    return CU_OK;
}

cu_status cu_pdfdoc_paragraph(cu_pdfdoc *d, const char *markup, cu_error *err)
{
    return add_markup(d, B_PARA, markup, 0, err);
}

cu_status cu_pdfdoc_note(cu_pdfdoc *d, const char *markup, int keep_with_next, cu_error *err)
{
    return add_markup(d, B_NOTE, markup, keep_with_next, err);
}

cu_status cu_pdfdoc_caption(cu_pdfdoc *d, const char *markup, cu_error *err)
{
    cu_status st = add_markup(d, B_NOTE, markup, 0, err);
    if (st == CU_OK)
        d->b[d->nb - 1].keep_prev = 1;
    return st;
}

cu_status cu_pdfdoc_space(cu_pdfdoc *d, double pt, cu_error *err)
{
    if (!(pt >= 0.0) || pt > CU_BODY_HEIGHT_PT)
        return fail(d, err, CU_EINPUT, "vertical space out of range%s", NULL);
    block *b = push(d, B_SPACE, err);
    if (!b)
        return CU_ENOMEM;
    b->height = pt;
    return CU_OK;
}

cu_status cu_pdfdoc_page_break(cu_pdfdoc *d, cu_error *err) { return push(d, B_BREAK, err) ? CU_OK : CU_ENOMEM; }

cu_status cu_pdfdoc_drawing(cu_pdfdoc *d, double height_pt, cu_draw_fn fn, void *user, cu_error *err)
{
    return cu_pdfdoc_drawing_flex(d, height_pt, height_pt, fn, user, err);
}

cu_status cu_pdfdoc_drawing_flex(cu_pdfdoc *d, double height_pt, double min_height_pt, cu_draw_fn fn, void *user,
                                 cu_error *err)
{
    if (!fn)
        return fail(d, err, CU_EINPUT, "drawing without a callback%s", NULL);
    if (!(height_pt > 0.0) || height_pt > CU_BODY_HEIGHT_PT)
        return fail(d, err, CU_EINPUT, "drawing height must be in (0, body height]%s", NULL);
    if (!(min_height_pt > 0.0) || min_height_pt > height_pt)
        return fail(d, err, CU_EINPUT, "a drawing's least height must be in (0, its height]%s", NULL);
    block *b = push(d, B_DRAW, err);
    if (!b)
        return CU_ENOMEM;
    b->height = b->want_h = height_pt;
    b->min_h = min_height_pt;
    b->fn = fn;
    b->user = user;
    return CU_OK;
}

cu_status cu_pdfdoc_chart(cu_pdfdoc *d, const cu_chart *chart, double height_pt, cu_error *err)
{
    if (!chart)
        return fail(d, err, CU_EINPUT, "no chart%s", NULL);
    return cu_pdfdoc_drawing(d, height_pt, cu_chart_draw_cb, (void *)chart, err);
}

cu_status cu_pdfdoc_table(cu_pdfdoc *d, const cu_table *table, cu_error *err)
{
    if (!table)
        return fail(d, err, CU_EINPUT, "no table%s", NULL);
    block *b = push(d, B_TABLE, err);
    if (!b)
        return CU_ENOMEM;
    b->table = table;
    return CU_OK;
}

cu_status cu_pdfdoc_contents(cu_pdfdoc *d, cu_error *err) { return push(d, B_TOC, err) ? CU_OK : CU_ENOMEM; }

cu_status cu_pdfdoc_keep_begin(cu_pdfdoc *d, cu_error *err)
{
    if (d->in_keep)
        return fail(d, err, CU_EINPUT, "keep groups do not nest%s", NULL);
    if (!push(d, B_KEEP, err))
        return CU_ENOMEM;
    d->in_keep = 1;
    return CU_OK;
}

cu_status cu_pdfdoc_keep_end(cu_pdfdoc *d, cu_error *err)
{
    if (!d->in_keep)
        return fail(d, err, CU_EINPUT, "keep group ended that was not begun%s", NULL);
    if (!push(d, B_KEEP_END, err))
        return CU_ENOMEM;
    d->in_keep = 0;
    return CU_OK;
}

size_t cu_pdfdoc_mark(const cu_pdfdoc *d) { return d->nb; }

int cu_pdfdoc_pages_of(const cu_pdfdoc *d, size_t from, size_t to, int *first, int *last)
{
    *first = *last = 0;
    for (size_t k = 0; k < d->nf; k++) {
        const frag *f = &d->f[k];
        if ((size_t)f->block < from || (size_t)f->block >= to)
            continue;
        if (!*first || f->page < *first)
            *first = f->page;
        if (f->page > *last)
            *last = f->page;
    }
    return *first > 0;
}

char *cu_markup_escape(const char *text)
{
    if (!text)
        text = "";
    size_t n = 1;
    for (const char *p = text; *p; p++)
        n += *p == '&' ? 5 : (*p == '<' || *p == '>') ? 4 : (*p == '"' || *p == '\'') ? 6 : 1;
    char *out = malloc(n), *o = out;
    if (!out)
        return NULL;
    for (const char *p = text; *p; p++) {
        const char *rep = *p == '&'    ? "&amp;"
                          : *p == '<'  ? "&lt;"
                          : *p == '>'  ? "&gt;"
                          : *p == '"'  ? "&quot;"
                          : *p == '\'' ? "&apos;"
                                       : NULL;
        if (rep) {
            size_t k = strlen(rep);
            memcpy(o, rep, k);
            o += k;
        } else {
            *o++ = *p;
        }
    }
    *o = '\0';
    return out;
}

/* ---- text layouts ----------------------------------------------------------------------- */

static PangoLayout *make_layout(cairo_t *cr, double size, int bold, const char *text, int markup, double width)
{
    PangoLayout *l = pango_cairo_create_layout(cr);
    PangoFontDescription *fd = pango_font_description_new();
    pango_font_description_set_family(fd, CU_FONT_SANS);
    pango_font_description_set_absolute_size(fd, size * PANGO_SCALE);
    pango_font_description_set_weight(fd, bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
    pango_layout_set_font_description(l, fd);
    pango_font_description_free(fd);
    if (markup)
        pango_layout_set_markup(l, text, -1);
    else
        pango_layout_set_text(l, text, -1);
    if (width > 0) {
        /* lines break at spaces only, never inside an identifier (textbreak.h); no word of the
         * dossier comes near the body width, so none needs cutting */
        pango_layout_set_width(l, (int)(width * PANGO_SCALE));
        pango_layout_set_wrap(l, PANGO_WRAP_WORD);
        cu_layout_keep_words(l);
    }
    return l;
}

static double layout_height(PangoLayout *l)
{
    PangoRectangle r;
    pango_layout_get_extents(l, NULL, &r);
    return (double)r.height / PANGO_SCALE;
}

static double layout_width(PangoLayout *l)
{
    PangoRectangle r;
    pango_layout_get_extents(l, NULL, &r);
    return (double)r.width / PANGO_SCALE;
}

/* Split a wrapped layout into its lines, for breaking between them. */
static int measure_lines(block *b)
{
    int n = pango_layout_get_line_count(b->layout);
    b->lines = calloc((size_t)(n > 0 ? n : 1), sizeof *b->lines);
    if (!b->lines)
        return 0;
    PangoLayoutIter *it = pango_layout_get_iter(b->layout);
    int k = 0;
    do {
        int y0, y1;
        PangoRectangle logical;
        pango_layout_iter_get_line_yrange(it, &y0, &y1);
        pango_layout_iter_get_line_extents(it, NULL, &logical);
        b->lines[k].top = (double)y0 / PANGO_SCALE;
        b->lines[k].height = (double)(y1 - y0) / PANGO_SCALE;
        b->lines[k].baseline = (double)pango_layout_iter_get_baseline(it) / PANGO_SCALE;
        b->lines[k].x = (double)logical.x / PANGO_SCALE;
        k++;
    } while (k < n && pango_layout_iter_next_line(it));
    pango_layout_iter_free(it);
    b->nlines = k;
    return 1;
}

static char *heading_text(const block *b, char *buf, size_t size)
{
    if (b->number[0])
        snprintf(buf, size, "%s\xe2\x80\x82%s", b->number, b->text); /* en space */
    else
        snprintf(buf, size, "%s", b->text);
    return buf;
}

#define TOC_TITLE "Contents"
#define TOC_LINE_PT 14.0

static int toc_entries(const cu_pdfdoc *d)
{
    int n = 0;
    for (size_t i = 0; i < d->nb; i++)
        n += d->b[i].type == B_HEADING && d->b[i].level <= 2;
    return n;
}

/* Measure every block: paragraphs into lines, tables into rows. */
static int measure(cu_pdfdoc *d, cairo_t *cr)
{
    char buf[1200];
    for (size_t i = 0; i < d->nb; i++) {
        block *b = &d->b[i];
        release_layout(b);
        switch (b->type) {
        case B_HEADING:
            b->layout = make_layout(cr, HEAD_PT[b->level - 1], 1, heading_text(b, buf, sizeof buf), 0,
                                    CU_BODY_WIDTH_PT);
            b->height = layout_height(b->layout) + (b->level == 1 ? H1_RULE_GAP + 0.6 : 0);
            break;
        case B_PARA:
        case B_NOTE:
            b->layout = make_layout(cr, b->type == B_PARA ? BODY_PT : NOTE_PT, 0, b->text, 1, CU_BODY_WIDTH_PT);
            pango_layout_set_spacing(b->layout, (int)((b->type == B_PARA ? BODY_LEADING : 1.2) * PANGO_SCALE));
            if (!measure_lines(b))
                return 0;
            break;
        case B_TABLE: {
            int n = cu_table_rows(b->table);
            b->row_h = malloc((size_t)(n > 0 ? n : 1) * sizeof *b->row_h);
            if (!b->row_h)
                return 0;
            b->head_h = cu_table_header_height(b->table, cr, CU_BODY_WIDTH_PT);
            for (int r = 0; r < n; r++)
                b->row_h[r] = cu_table_row_height(b->table, cr, CU_BODY_WIDTH_PT, r);
            b->nlines = n;
            break;
        }
        case B_TOC: {
            PangoLayout *t = make_layout(cr, HEAD_PT[0], 1, TOC_TITLE, 0, 0);
            b->head_h = layout_height(t) + H1_RULE_GAP + 0.6 + HEAD_AFTER[0];
            g_object_unref(t);
            b->nlines = toc_entries(d);
            break;
        }
        default:
            break;
        }
    }
    return 1;
}

/* ---- pagination ------------------------------------------------------------------------- */

static int add_frag(cu_pdfdoc *d, int block_i, int page, double y, int a, int b)
{
    if (d->nf == d->capf) {
        size_t nc = d->capf ? 2 * d->capf : 64;
        frag *q = realloc(d->f, nc * sizeof *q);
        if (!q)
            return 0;
        d->f = q;
        d->capf = nc;
    }
    d->f[d->nf++] = (frag){block_i, page, y, a, b};
    return 1;
}

static double caption_height(const cu_pdfdoc *d, size_t i);

/* Height of the smallest piece block i can start a page with (what a heading must keep with). */
static double first_piece(const cu_pdfdoc *d, size_t i, int depth)
{
    if (i >= d->nb || depth > 4)
        return 0;
    const block *b = &d->b[i];
    switch (b->type) {
    case B_HEADING:
        return HEAD_BEFORE[b->level - 1] + b->height + HEAD_AFTER[b->level - 1] + first_piece(d, i + 1, depth + 1);
    case B_PARA:
    case B_NOTE: {
        int k = b->nlines < 2 ? b->nlines : 2;
        double h = k > 0 ? b->lines[k - 1].top + b->lines[k - 1].height - b->lines[0].top : 0;
        return h + (b->keep_next ? first_piece(d, i + 1, depth + 1) : 0);
    }
    case B_DRAW:
        return b->height + caption_height(d, i + 1);
    case B_TABLE: /* the head and two rows: a single row never stands alone under its head */
        return b->head_h + (b->nlines > 0 ? b->row_h[0] : 0) + (b->nlines > 1 ? b->row_h[1] : 0);
    case B_TOC:
        return b->head_h + (b->nlines > 0 ? TOC_LINE_PT : 0);
    case B_KEEP:
    case B_KEEP_END: /* markers take no room: what a heading keeps with is the block after */
        return first_piece(d, i + 1, depth);
    default:
        return 0;
    }
}

/* Lines or rows [a, b) of a splittable block: the height of line k. */
static double piece_height(const block *b, int k)
{
    if (b->type == B_TABLE)
        return b->row_h[k];
    if (b->type == B_TOC)
        return TOC_LINE_PT;
    return b->lines[k].height;
}

/* Height of the caption that follows a drawing (block i), 0 when there is none. */
static double caption_height(const cu_pdfdoc *d, size_t i)
{
    if (i >= d->nb || d->b[i].type != B_NOTE || !d->b[i].keep_prev || d->b[i].nlines == 0)
        return 0;
    const block *c = &d->b[i];
    return NOTE_BEFORE + c->lines[c->nlines - 1].top + c->lines[c->nlines - 1].height - c->lines[0].top;
}

/* Space under a text block: a figure caption ends its figure and gets a block's space, so
 * the next figure does not touch it; other notes sit close to what they annotate. */
static double after_space(const block *b)
{
    if (b->type == B_PARA)
        return PARA_AFTER;
    if (b->type == B_NOTE)
        return b->keep_prev ? BLOCK_AFTER : 3.0;
    return BLOCK_AFTER;
}

/* Height of blocks [a, e) stacked from the top of an empty page, as paginate() places them
 * when nothing breaks: up to the foot of the last one, without the space after it. */
static double stacked_height(const cu_pdfdoc *d, size_t a, size_t e)
{
    double y = 0, foot = 0;
    int at_top = 1;
    for (size_t i = a; i < e; i++) {
        const block *b = &d->b[i];
        switch (b->type) {
        case B_HEADING:
            y += (at_top ? 0 : HEAD_BEFORE[b->level - 1]) + b->height;
            foot = y;
            y += HEAD_AFTER[b->level - 1];
            at_top = 0;
            break;
        case B_SPACE:
            if (!at_top)
                y += b->height;
            break;
        case B_DRAW:
            y += b->height;
            foot = y;
            y += BLOCK_AFTER;
            at_top = 0;
            break;
        case B_PARA:
        case B_NOTE:
        case B_TABLE:
        case B_TOC:
            if (b->type == B_NOTE && !at_top)
                y += NOTE_BEFORE;
            y += b->type == B_TABLE || b->type == B_TOC ? b->head_h : 0;
            for (int k = 0; k < b->nlines; k++)
                y += piece_height(b, k);
            foot = y;
            y += after_space(b);
            at_top = 0;
            break;
        default:
            break;
        }
    }
    return foot;
}

/* Flexible drawings of a keep group that would not fit on a page at the heights asked for
 * shrink, in proportion to what each may give, just enough for the group to fit: a scene's
 * charts are as large as its page allows.  A group that does not fit even at the least heights
 * keeps the heights asked for and flows over pages like any other blocks. */
static void fit_keep_groups(cu_pdfdoc *d)
{
    for (size_t i = 0; i < d->nb; i++)
        if (d->b[i].type == B_DRAW)
            d->b[i].height = d->b[i].want_h;
    for (size_t a = 0; a < d->nb; a++) {
        if (d->b[a].type != B_KEEP)
            continue;
        size_t e = a + 1;
        while (e < d->nb && d->b[e].type != B_KEEP_END)
            e++;
        double excess = stacked_height(d, a + 1, e) - CU_BODY_HEIGHT_PT, slack = 0;
        for (size_t i = a + 1; i < e; i++)
            if (d->b[i].type == B_DRAW)
                slack += d->b[i].want_h - d->b[i].min_h;
        if (excess > 0 && excess <= slack) {
            /* a hair more than the excess: the foot then stays clear of rounding */
            double f = fmin(1.0, (excess + 0.25) / slack);
            for (size_t i = a + 1; i < e; i++)
                if (d->b[i].type == B_DRAW)
                    d->b[i].height = d->b[i].want_h - f * (d->b[i].want_h - d->b[i].min_h);
        }
        a = e;
    }
}

static int paginate(cu_pdfdoc *d)
{
    d->nf = 0;
    int page = 1;
    double y = CU_PAGE_TOP_PT;
    int at_top = 1;
    const double bottom = CU_PAGE_BOTTOM_PT;
    /* where the open keep group began: a group that ends on a later page than it began is laid
     * out once more from the top of a new page (unless it began at a top already, so a group
     * taller than a page flows on and the retry cannot repeat) */
    struct {
        size_t i, nf;
        int page, at_top;
    } keep = {0, 0, 0, 1};
#define NEW_PAGE() (page++, y = CU_PAGE_TOP_PT, at_top = 1)
    for (size_t i = 0; i < d->nb; i++) {
        block *b = &d->b[i];
        switch (b->type) {
        case B_KEEP:
            keep.i = i;
            keep.nf = d->nf;
            keep.page = page;
            keep.at_top = at_top;
            break;
        case B_KEEP_END: {
            int split = 0;
            for (size_t k = keep.nf; k < d->nf; k++)
                split |= d->f[k].page != keep.page;
            if (split && !keep.at_top) {
                d->nf = keep.nf;
                page = keep.page;
                NEW_PAGE();
                keep.page = page;
                keep.at_top = 1;
                i = keep.i; /* the loop goes on with the group's first block, on the new page */
            }
            break;
        }
        case B_BREAK:
            if (!at_top)
                NEW_PAGE();
            break;
        case B_SPACE:
            if (!at_top) {
                y += b->height;
                if (y > bottom)
                    NEW_PAGE();
            }
            break;
        case B_HEADING: {
            int L = b->level - 1;
            double before = at_top ? 0 : HEAD_BEFORE[L];
            double need = before + b->height + HEAD_AFTER[L] + first_piece(d, i + 1, 0);
            if (!at_top && y + need > bottom) {
                NEW_PAGE();
                before = 0;
            }
            y += before;
            b->page = page;
            b->y = y;
            if (!add_frag(d, (int)i, page, y, 0, 1))
                return 0;
            y += b->height + HEAD_AFTER[L];
            at_top = 0;
            break;
        }
        case B_DRAW:
            if (!at_top && y + b->height + caption_height(d, i + 1) > bottom)
                NEW_PAGE();
            if (!add_frag(d, (int)i, page, y, 0, 1))
                return 0;
            y += b->height + BLOCK_AFTER;
            at_top = 0;
            break;
        case B_PARA:
        case B_NOTE:
        case B_TABLE:
        case B_TOC: {
            double head = b->type == B_TABLE || b->type == B_TOC ? b->head_h : 0;
            int n = b->nlines;
            if (b->type == B_NOTE && !at_top)
                y += NOTE_BEFORE;
            double keep = b->keep_next ? first_piece(d, i + 1, 0) : 0;
            double whole = head + keep;
            for (int k = 0; k < n; k++)
                whole += piece_height(b, k);
            /* start on a new page when not even the head and two lines fit (no orphans); a
             * caption stays with the drawing before it, which made room for it */
            if (!at_top && !b->keep_prev && y + fmin(whole, first_piece(d, i, 0)) > bottom)
                NEW_PAGE();
            if (!at_top && b->keep_next && y + whole > bottom)
                NEW_PAGE();
            int k = 0;
            do {
                double y0 = y;
                y += head;
                int a = k;
                while (k < n && (y + piece_height(b, k) <= bottom || (k == a && at_top))) {
                    y += piece_height(b, k);
                    k++;
                }
                /* no widow: the last row or line of a block does not go to a page of its own;
                 * one more moves along when this page keeps two or more */
                if (b->type != B_TOC && k < n && n - k == 1 && k - a > 2) {
                    k--;
                    y -= piece_height(b, k);
                }
                if (!add_frag(d, (int)i, page, y0, a, k))
                    return 0;
                at_top = 0;
                if (k < n)
                    NEW_PAGE(); /* tables and the contents repeat their head there */
            } while (k < n);
            y += after_space(b);
            break;
        }
        }
    }
#undef NEW_PAGE
    /* a trailing page break or space must not leave an empty last page */
    int last = 1;
    for (size_t k = 0; k < d->nf; k++)
        if (d->f[k].page > last)
            last = d->f[k].page;
    d->pages = last;
    return 1;
}

/* ---- drawing ---------------------------------------------------------------------------- */

static void rgb(cairo_t *cr, const double c[3]) { cairo_set_source_rgb(cr, c[0], c[1], c[2]); }

static void show_text(cairo_t *cr, double size, int bold, const char *text, double x, double y, double anchor,
                      const double colour[3])
{
    PangoLayout *l = make_layout(cr, size, bold, text, 0, 0);
    rgb(cr, colour);
    cairo_move_to(cr, x - anchor * layout_width(l), y);
    pango_cairo_show_layout(cr, l);
    g_object_unref(l);
}

static void draw_page_frame(const cu_pdfdoc *d, cairo_t *cr, int page)
{
    const double left = CU_PAGE_LEFT_PT, right = CU_PAGE_LEFT_PT + CU_BODY_WIDTH_PT;
    cairo_save(cr);
    if (!(d->cover && page == 1)) {
        if (d->header_left && *d->header_left)
            show_text(cr, HEADER_PT, 0, d->header_left, left, 32.0, 0, GREY);
        if (d->header_right && *d->header_right)
            show_text(cr, HEADER_PT, 0, d->header_right, right, 32.0, 1, GREY);
        cairo_move_to(cr, left, 44.5);
        cairo_line_to(cr, right, 44.5);
        rgb(cr, NAVY);
        cairo_set_line_width(cr, 0.6);
        cairo_stroke(cr);
    }
    double fy = CU_A4_HEIGHT_PT - 44.0;
    cairo_move_to(cr, left, fy);
    cairo_line_to(cr, right, fy);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 0.4);
    cairo_stroke(cr);
    if (d->footer_left && *d->footer_left)
        show_text(cr, HEADER_PT, 0, d->footer_left, left, fy + 4.0, 0, GREY);
    char buf[64];
    snprintf(buf, sizeof buf, "page %d of %d", page, d->pages);
    show_text(cr, HEADER_PT, 0, buf, right, fy + 4.0, 1, GREY);
    cairo_restore(cr);
}

static void draw_heading(cairo_t *cr, const block *b, double y)
{
    cairo_save(cr);
    rgb(cr, b->level == 3 ? TEXT : NAVY);
    cairo_move_to(cr, CU_PAGE_LEFT_PT, y);
    pango_cairo_show_layout(cr, b->layout);
    if (b->level == 1) {
        double ry = y + layout_height(b->layout) + H1_RULE_GAP;
        cairo_move_to(cr, CU_PAGE_LEFT_PT, ry);
        cairo_line_to(cr, CU_PAGE_LEFT_PT + CU_BODY_WIDTH_PT, ry);
        cairo_set_line_width(cr, 0.6);
        cairo_stroke(cr);
    }
    cairo_restore(cr);
}

static void draw_lines(cairo_t *cr, const block *b, double y, int a, int e)
{
    if (a >= e)
        return;
    cairo_save(cr);
    rgb(cr, b->type == B_NOTE ? GREY : TEXT);
    double top = b->lines[a].top;
    for (int k = a; k < e; k++) {
        PangoLayoutLine *line = pango_layout_get_line_readonly(b->layout, k);
        cairo_move_to(cr, CU_PAGE_LEFT_PT + b->lines[k].x, y + b->lines[k].baseline - top);
        pango_cairo_show_layout_line(cr, line);
    }
    cairo_restore(cr);
}

static void draw_toc(const cu_pdfdoc *d, cairo_t *cr, double y, int a, int e)
{
    const double left = CU_PAGE_LEFT_PT, right = CU_PAGE_LEFT_PT + CU_BODY_WIDTH_PT;
    cairo_save(cr);
    PangoLayout *t = make_layout(cr, HEAD_PT[0], 1, TOC_TITLE, 0, 0);
    rgb(cr, NAVY);
    cairo_move_to(cr, left, y);
    pango_cairo_show_layout(cr, t);
    double ry = y + layout_height(t) + H1_RULE_GAP;
    g_object_unref(t);
    cairo_move_to(cr, left, ry);
    cairo_line_to(cr, right, ry);
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
    y = ry + 0.6 + HEAD_AFTER[0];
    int k = 0;
    char buf[1200], pg[16];
    for (size_t i = 0; i < d->nb; i++) {
        const block *h = &d->b[i];
        if (h->type != B_HEADING || h->level > 2)
            continue;
        if (k >= a && k < e) {
            int bold = h->level == 1;
            double size = h->level == 1 ? BODY_PT : BODY_PT - 0.5;
            double indent = h->level == 1 ? 0 : 18;
            PangoLayout *lt = make_layout(cr, size, bold, heading_text(h, buf, sizeof buf), 0, 0);
            snprintf(pg, sizeof pg, "%d", h->page);
            PangoLayout *lp = make_layout(cr, size, bold, pg, 0, 0);
            double tw = layout_width(lt), pw = layout_width(lp);
            rgb(cr, TEXT);
            cairo_move_to(cr, left + indent, y);
            pango_cairo_show_layout(cr, lt);
            cairo_move_to(cr, right - pw, y);
            pango_cairo_show_layout(cr, lp);
            /* dotted leader from the title to the page number */
            double x0 = left + indent + tw + 4, x1 = right - pw - 4;
            if (x1 > x0 + 6) {
                static const double dots[] = {0.01, 2.6};
                double by = y + (double)pango_layout_get_baseline(lt) / PANGO_SCALE;
                cairo_save(cr);
                cairo_set_dash(cr, dots, 2, 0);
                cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
                cairo_set_line_width(cr, 0.8);
                cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
                cairo_move_to(cr, x0, by);
                cairo_line_to(cr, x1, by);
                cairo_stroke(cr);
                cairo_restore(cr);
            }
            g_object_unref(lt);
            g_object_unref(lp);
            y += TOC_LINE_PT;
        }
        k++;
    }
    cairo_restore(cr);
}

static void add_bookmark(cairo_surface_t *s, int ids[3], const block *b)
{
    char text[1200], link[96];
    heading_text(b, text, sizeof text);
    snprintf(link, sizeof link, "page=%d pos=[%.2f %.2f]", b->page, CU_PAGE_LEFT_PT, b->y);
    int parent = CAIRO_PDF_OUTLINE_ROOT;
    for (int k = b->level - 2; k >= 0; k--)
        if (ids[k] > 0) {
            parent = ids[k];
            break;
        }
    int id = cairo_pdf_surface_add_outline(s, parent, text, link,
                                           b->level == 1 ? CAIRO_PDF_OUTLINE_FLAG_OPEN : 0);
    ids[b->level - 1] = id;
    for (int k = b->level; k < 3; k++)
        ids[k] = 0;
}

static void draw_document(cu_pdfdoc *d, cairo_surface_t *s, cairo_t *cr)
{
    int ids[3] = {0, 0, 0};
    size_t fi = 0;
    for (int page = 1; page <= d->pages; page++) {
        draw_page_frame(d, cr, page);
        for (; fi < d->nf && d->f[fi].page == page; fi++) {
            const frag *f = &d->f[fi];
            const block *b = &d->b[f->block];
            switch (b->type) {
            case B_HEADING:
                draw_heading(cr, b, f->y);
                add_bookmark(s, ids, b);
                break;
            case B_PARA:
            case B_NOTE:
                draw_lines(cr, b, f->y, f->a, f->b);
                break;
            case B_DRAW:
                cairo_save(cr);
                b->fn(cr, CU_PAGE_LEFT_PT, f->y, CU_BODY_WIDTH_PT, b->height, b->user);
                cairo_restore(cr);
                break;
            case B_TABLE:
                cu_table_draw_rows(b->table, cr, CU_PAGE_LEFT_PT, f->y, CU_BODY_WIDTH_PT, f->a, f->b, 1);
                break;
            case B_TOC:
                draw_toc(d, cr, f->y, f->a, f->b);
                break;
            default:
                break;
            }
        }
        cairo_show_page(cr);
    }
}

/* cairo 1.16 asserts (aborts the process) when a stream callback reports a write error in the
 * middle of a PDF, so the callback never reports one: it remembers the first failure, drops
 * every later write, and the caller fails after cairo has finished. */
typedef struct {
    FILE *fp;
    int failed;
    int errno_value;
} sink;

static cairo_status_t write_stream(void *closure, const unsigned char *data, unsigned int length)
{
    sink *k = closure;
    if (k->failed)
        return CAIRO_STATUS_SUCCESS;
    errno = 0;
    if (fwrite(data, 1, length, k->fp) != length) {
        k->failed = 1;
        k->errno_value = errno ? errno : EIO;
    }
    return CAIRO_STATUS_SUCCESS;
}

static cu_status sink_failure(const sink *k, cu_atomic_file *af, const char *what, cu_error *err)
{
    cu_atomic_abort(af);
    return cu_error_set(err, CU_EIO, af->final_path, 0, 0, NULL, "cannot write the %s: %s", what,
                        strerror(k->errno_value));
}

static void set_meta(cairo_surface_t *s, cairo_pdf_metadata_t key, const char *value)
{
    if (value && *value)
        cairo_pdf_surface_set_metadata(s, key, value);
}

cu_status cu_pdfdoc_write(cu_pdfdoc *d, const char *path, int *pages, cu_error *err)
{
    if (pages)
        *pages = 0;
    if (d->first_error.status != CU_OK) {
        if (err)
            *err = d->first_error;
        return d->first_error.status;
    }
    cu_atomic_file af;
    cu_status st = cu_atomic_open(&af, path, err);
    if (st)
        return st;
    sink k = {af.fp, 0, 0};
    cairo_surface_t *s = cairo_pdf_surface_create_for_stream(write_stream, &k, CU_A4_WIDTH_PT, CU_A4_HEIGHT_PT);
    cairo_t *cr = cairo_create(s);
    set_meta(s, CAIRO_PDF_METADATA_TITLE, d->title);
    set_meta(s, CAIRO_PDF_METADATA_AUTHOR, d->author);
    set_meta(s, CAIRO_PDF_METADATA_SUBJECT, d->subject);
    set_meta(s, CAIRO_PDF_METADATA_KEYWORDS, d->keywords);
    char creator[64];
    snprintf(creator, sizeof creator, "cushion %s", CU_VERSION);
    set_meta(s, CAIRO_PDF_METADATA_CREATOR, creator);
    set_meta(s, CAIRO_PDF_METADATA_CREATE_DATE, d->date);
    set_meta(s, CAIRO_PDF_METADATA_MOD_DATE, d->date);

    int ok = measure(d, cr);
    if (ok)
        fit_keep_groups(d);
    ok = ok && paginate(d);
    if (ok)
        draw_document(d, s, cr);
    cairo_status_t cst = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    if (cst == CAIRO_STATUS_SUCCESS)
        cst = cairo_surface_status(s);
    cairo_surface_destroy(s);
    for (size_t i = 0; i < d->nb; i++)
        release_layout(&d->b[i]);
    if (!ok) {
        cu_atomic_abort(&af);
        return cu_error_set(err, CU_ENOMEM, path, 0, 0, NULL, "out of memory while laying out the document");
    }
    if (k.failed)
        return sink_failure(&k, &af, "PDF", err);
    if (cst != CAIRO_STATUS_SUCCESS) {
        cu_atomic_abort(&af);
        return cu_error_set(err, cst == CAIRO_STATUS_WRITE_ERROR ? CU_EIO : CU_EINTERNAL, path, 0, 0, NULL,
                            "PDF output failed: %s", cairo_status_to_string(cst));
    }
    st = cu_atomic_commit(&af, err);
    if (st == CU_OK && pages)
        *pages = d->pages;
    return st;
}

/* ---- PNG export ------------------------------------------------------------------------- */

cu_status cu_png_write(const char *path, double w_pt, double h_pt, double dpi, cu_draw_fn fn, void *user,
                       cu_error *err)
{
    if (!fn || !(w_pt > 0) || !(h_pt > 0) || !(dpi >= 10 && dpi <= 1200))
        return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL, "PNG size %g x %g pt at %g dpi is not drawable", w_pt,
                            h_pt, dpi);
    double scale = dpi / 72.0;
    int wpx = (int)ceil(w_pt * scale), hpx = (int)ceil(h_pt * scale);
    if ((double)wpx * hpx > 1e8)
        return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL, "PNG of %d x %d pixels is too large", wpx, hpx);
    cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, wpx, hpx);
    cairo_t *cr = cairo_create(img);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_scale(cr, scale, scale);
    fn(cr, 0, 0, w_pt, h_pt, user);
    cairo_status_t cst = cairo_status(cr);
    cairo_destroy(cr);
    if (cst != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(img);
        return cu_error_set(err, CU_EINTERNAL, path, 0, 0, NULL, "drawing failed: %s", cairo_status_to_string(cst));
    }
    cu_atomic_file af;
    cu_status st = cu_atomic_open(&af, path, err);
    if (st) {
        cairo_surface_destroy(img);
        return st;
    }
    sink k = {af.fp, 0, 0};
    cst = cairo_surface_write_to_png_stream(img, write_stream, &k);
    cairo_surface_destroy(img);
    if (k.failed)
        return sink_failure(&k, &af, "PNG", err);
    if (cst != CAIRO_STATUS_SUCCESS) {
        cu_atomic_abort(&af);
        return cu_error_set(err, CU_EIO, path, 0, 0, NULL, "PNG output failed: %s", cairo_status_to_string(cst));
    }
    return cu_atomic_commit(&af, err);
}
