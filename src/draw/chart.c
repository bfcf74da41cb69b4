/* chart.c -- line charts, heat maps and tables on cairo + pangocairo (see chart.h). */
#include "chart.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <pango/pangocairo.h>

#include "textbreak.h"

#define CU_PI 3.14159265358979323846

/* Type sizes (pt) and strokes: small, as in a printed laboratory report. */
#define FS_TICK 7.5
#define FS_AXIS 8.0
#define FS_TITLE 9.0
#define FS_LEGEND 7.5
#define FS_NOTE 7.0
#define TICK_LEN 3.0
#define MARKER_SPACING 28.0
#define MARKER_SIZE 4.4

static const cu_rgb INK = {0.10, 0.10, 0.10};
static const cu_rgb FRAME = {0.30, 0.30, 0.30};
static const cu_rgb GRID = {0.82, 0.82, 0.82};
static const cu_rgb GRID_MINOR = {0.92, 0.92, 0.92};
static const cu_rgb MUTED = {0.35, 0.35, 0.35};

/* ---- colours ---------------------------------------------------------------------------- */

cu_rgb cu_palette(int i)
{
    /* Okabe & Ito (2008), "Color Universal Design"; ordered so that neighbours differ in
     * lightness as well as hue */
    static const cu_rgb p[CU_PALETTE_N] = {
        {0x00 / 255.0, 0x72 / 255.0, 0xB2 / 255.0}, /* blue */
        {0xD5 / 255.0, 0x5E / 255.0, 0x00 / 255.0}, /* vermillion */
        {0x00 / 255.0, 0x9E / 255.0, 0x73 / 255.0}, /* bluish green */
        {0xCC / 255.0, 0x79 / 255.0, 0xA7 / 255.0}, /* reddish purple */
        {0xE6 / 255.0, 0x9F / 255.0, 0x00 / 255.0}, /* orange */
        {0x56 / 255.0, 0xB4 / 255.0, 0xE9 / 255.0}, /* sky blue */
        {0.0, 0.0, 0.0},                            /* black */
    };
    int k = i % CU_PALETTE_N;
    return p[k < 0 ? k + CU_PALETTE_N : k];
}

/* Viridis (van der Walt & Smith, matplotlib, CC0): entries 0, 8, 16, ..., 248 and 255 of the
 * published 256-entry table.  Linear interpolation between these stays within 1.7/255 of the
 * full table in every channel. */
static const double VIRIDIS[33][4] = {
    {0, 0.267004, 0.004874, 0.329415},   {8, 0.277018, 0.050344, 0.375715},
    {16, 0.282327, 0.094955, 0.417331},  {24, 0.282884, 0.135920, 0.453427},
    {32, 0.278826, 0.175490, 0.483397},  {40, 0.270595, 0.214069, 0.507052},
    {48, 0.258965, 0.251537, 0.524736},  {56, 0.244972, 0.287675, 0.537260},
    {64, 0.229739, 0.322361, 0.545706},  {72, 0.214298, 0.355619, 0.551184},
    {80, 0.199430, 0.387607, 0.554642},  {88, 0.185556, 0.418570, 0.556753},
    {96, 0.172719, 0.448791, 0.557885},  {104, 0.160665, 0.478540, 0.558115},
    {112, 0.149039, 0.508051, 0.557250}, {120, 0.137770, 0.537492, 0.554906},
    {128, 0.127568, 0.566949, 0.550556}, {136, 0.120565, 0.596422, 0.543611},
    {144, 0.120638, 0.625828, 0.533488}, {152, 0.132268, 0.655014, 0.519661},
    {160, 0.157851, 0.683765, 0.501686}, {168, 0.196571, 0.711827, 0.479221},
    {176, 0.246070, 0.738910, 0.452024}, {184, 0.304148, 0.764704, 0.419943},
    {192, 0.369214, 0.788888, 0.382914}, {200, 0.440137, 0.811138, 0.340967},
    {208, 0.515992, 0.831158, 0.294279}, {216, 0.595839, 0.848717, 0.243329},
    {224, 0.678489, 0.863742, 0.189503}, {232, 0.762373, 0.876424, 0.137064},
    {240, 0.845561, 0.887322, 0.099702}, {248, 0.926106, 0.897330, 0.104071},
    {255, 0.993248, 0.906157, 0.143936},
};

cu_rgb cu_viridis(double t)
{
    if (!(t > 0.0))
        t = 0.0; /* also NaN */
    if (t > 1.0)
        t = 1.0;
    double pos = t * 255.0;
    int k = 0;
    while (k < 31 && VIRIDIS[k + 1][0] < pos)
        k++;
    double a = VIRIDIS[k][0], b = VIRIDIS[k + 1][0];
    double u = (pos - a) / (b - a);
    return (cu_rgb){VIRIDIS[k][1] + u * (VIRIDIS[k + 1][1] - VIRIDIS[k][1]),
                    VIRIDIS[k][2] + u * (VIRIDIS[k + 1][2] - VIRIDIS[k][2]),
                    VIRIDIS[k][3] + u * (VIRIDIS[k + 1][3] - VIRIDIS[k][3])};
}

cu_rgb cu_tint(cu_rgb c, double s)
{
    return (cu_rgb){1.0 - s * (1.0 - c.r), 1.0 - s * (1.0 - c.g), 1.0 - s * (1.0 - c.b)};
}

double cu_luminance(cu_rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

cu_rgb cu_verdict_tint(const char *word)
{
    if (word && strcmp(word, "PASS") == 0)
        return cu_tint(cu_palette(2), 0.32);
    if (word && strcmp(word, "FAIL") == 0)
        return cu_tint(cu_palette(1), 0.40);
    if (word && strcmp(word, "INCONCLUSIVE") == 0)
        return cu_tint((cu_rgb){0xF0 / 255.0, 0xE4 / 255.0, 0x42 / 255.0}, 0.55);
    return (cu_rgb){0.90, 0.90, 0.90};
}

static void set_rgb(cairo_t *cr, cu_rgb c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

/* ---- text ------------------------------------------------------------------------------- */

typedef struct {
    const char *family;
    double size;
    int bold, italic;
} font;

static PangoLayout *text_layout(cairo_t *cr, font f, const char *text)
{
    PangoLayout *l = pango_cairo_create_layout(cr);
    PangoFontDescription *d = pango_font_description_new();
    pango_font_description_set_family(d, f.family);
    pango_font_description_set_absolute_size(d, f.size * PANGO_SCALE);
    pango_font_description_set_weight(d, f.bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
    pango_font_description_set_style(d, f.italic ? PANGO_STYLE_ITALIC : PANGO_STYLE_NORMAL);
    pango_layout_set_font_description(l, d);
    pango_font_description_free(d);
    pango_layout_set_text(l, text ? text : "", -1); /* plain text: nothing to escape */
    return l;
}

static void layout_size(PangoLayout *l, double *w, double *h)
{
    PangoRectangle logical;
    pango_layout_get_extents(l, NULL, &logical);
    if (w)
        *w = (double)logical.width / PANGO_SCALE;
    if (h)
        *h = (double)logical.height / PANGO_SCALE;
}

static void text_size(cairo_t *cr, font f, const char *text, double *w, double *h)
{
    PangoLayout *l = text_layout(cr, f, text);
    layout_size(l, w, h);
    g_object_unref(l);
}

/* Draw text with its logical box anchored: ax, ay in [0, 1] pick the point of the box
 * (0, 0 top left; 0.5, 0.5 centre; 1, 1 bottom right) placed at (x, y). */
static void draw_text(cairo_t *cr, font f, const char *text, double x, double y, double ax, double ay,
                      cu_rgb colour)
{
    PangoLayout *l = text_layout(cr, f, text);
    double w, h;
    layout_size(l, &w, &h);
    set_rgb(cr, colour);
    cairo_move_to(cr, x - ax * w, y - ay * h);
    pango_cairo_show_layout(cr, l);
    g_object_unref(l);
}

/* Text turned a quarter left (reading upwards), centred on (x, y). */
static void draw_text_up(cairo_t *cr, font f, const char *text, double x, double y, cu_rgb colour)
{
    PangoLayout *l = text_layout(cr, f, text);
    double w, h;
    layout_size(l, &w, &h);
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -CU_PI / 2);
    pango_cairo_update_layout(cr, l);
    set_rgb(cr, colour);
    cairo_move_to(cr, -w / 2, -h / 2);
    pango_cairo_show_layout(cr, l);
    cairo_restore(cr);
    g_object_unref(l);
}

static const font F_TICK = {CU_FONT_SANS, FS_TICK, 0, 0};
static const font F_AXIS = {CU_FONT_SANS, FS_AXIS, 0, 0};
static const font F_TITLE = {CU_FONT_SANS, FS_TITLE, 1, 0};
static const font F_LEGEND = {CU_FONT_SANS, FS_LEGEND, 0, 0};
static const font F_NOTE = {CU_FONT_SANS, FS_NOTE, 0, 0};
static const font F_AREA = {CU_FONT_SANS, 8.0, 1, 0};

/* An axis title reading upwards at x, centred on cy, inside [lo, hi]: on a chart shorter than
 * its title the title's font shrinks (down to 7 pt, the least a reader takes in without effort)
 * and the title moves so that it stays on the chart, rather than running into the figure above
 * or below it. */
static void draw_axis_title_up(cairo_t *cr, const char *text, double x, double cy, double lo, double hi)
{
    font f = F_AXIS;
    double w;
    text_size(cr, f, text, &w, NULL);
    if (w > hi - lo && w > 0)
        f.size = fmax(7.0, f.size * (hi - lo) / w);
    text_size(cr, f, text, &w, NULL);
    cy = fmax(lo + w / 2, fmin(hi - w / 2, cy));
    draw_text_up(cr, f, text, x, cy, INK);
}

/* ---- the chart object ------------------------------------------------------------------- */

typedef struct {
    char *label;
    double *x, *y;
    size_t n;
    cu_series_style st;
} series;

typedef struct {
    double v;
    char *label;
    cu_ref_kind kind;
    int vertical;
} refline;

typedef struct {
    double a, b;
    char *label;
    int vertical; /* 1: an x interval (vertical strip) */
} span;

typedef struct {
    double x, y, dx, dy;
    char *text;
} annot;

/* Where a curve lies above a level: the area between them is filled, the time it lasts shaded. */
typedef struct {
    double *x, *y;
    size_t n;
    double level;
    char *label;
} exceed;

typedef struct {
    char *title, *unit;
    int log, fixed;
    double lo, hi;
} axis;

struct cu_chart {
    char *title;
    axis ax[2];
    /* a second scale on the right edge: y2 = y2_scale * y (cu_chart_axis_y2); 0: none */
    char *y2title, *y2unit;
    double y2_scale;
    cu_legend_pos legend;
    series *s;
    size_t ns, cap_s;
    refline *r;
    size_t nr, cap_r;
    span *sp;
    size_t nsp, cap_sp;
    annot *an;
    size_t nan, cap_an;
    exceed *ex_;
    size_t nex, cap_ex;
    int has_map;
    double *mx, *my, *mz;
    double *ex, *ey; /* cell edges given (nx + 1, ny + 1 values), else NULL: midway between centres */
    size_t nx, ny;
    char *ztitle, *zunit;
    int zfixed;
    double zlo, zhi;
    int steps, cell_labels, decimals;
};

static cu_status nomem(cu_error *err) { return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory"); }

static int dup_text(const char *s, char **out)
{
    *out = NULL;
    if (!s)
        return 1;
    *out = strdup(s);
    return *out != NULL;
}

/* Make room for one more element in a growing array. */
static int reserve(void **p, size_t *cap, size_t n, size_t elem)
{
    if (n < *cap)
        return 1;
    size_t nc = *cap ? 2 * *cap : 8;
    void *q = realloc(*p, nc * elem);
    if (!q)
        return 0;
    *p = q;
    *cap = nc;
    return 1;
}

cu_chart *cu_chart_new(void)
{
    cu_chart *c = calloc(1, sizeof *c);
    if (c)
        c->decimals = -1;
    return c;
}

/* Frees the heat map's grid, values, cell edges and colour-bar title (cu_chart_heatmap replaces them). */
static void clear_map(cu_chart *c)
{
    free(c->mx);
    free(c->my);
    free(c->mz);
    free(c->ex);
    free(c->ey);
    c->ex = c->ey = NULL;
    free(c->ztitle);
    free(c->zunit);
}

void cu_chart_free(cu_chart *c)
{
    if (!c)
        return;
    free(c->title);
    for (int a = 0; a < 2; a++) {
        free(c->ax[a].title);
        free(c->ax[a].unit);
    }
    for (size_t i = 0; i < c->ns; i++) {
        free(c->s[i].label);
        free(c->s[i].x);
        free(c->s[i].y);
    }
    free(c->s);
    for (size_t i = 0; i < c->nr; i++)
        free(c->r[i].label);
    free(c->r);
    for (size_t i = 0; i < c->nsp; i++)
        free(c->sp[i].label);
    free(c->sp);
    for (size_t i = 0; i < c->nan; i++)
        free(c->an[i].text);
    free(c->an);
    for (size_t i = 0; i < c->nex; i++) {
        free(c->ex_[i].x);
        free(c->ex_[i].y);
        free(c->ex_[i].label);
    }
    free(c->ex_);
    free(c->y2title);
    free(c->y2unit);
    clear_map(c);
    free(c);
}

cu_status cu_chart_title(cu_chart *c, const char *title, cu_error *err)
{
    char *t;
    if (!dup_text(title, &t))
        return nomem(err);
    free(c->title);
    c->title = t;
    return CU_OK;
}

/* An axis' title and unit, copied; the old ones are freed only when both copies succeeded. */
static cu_status set_title_unit(char **title_out, char **unit_out, const char *title, const char *unit, cu_error *err)
{
    char *t, *u;
    if (!dup_text(title, &t))
        return nomem(err);
    if (!dup_text(unit, &u)) {
        free(t);
        return nomem(err);
    }
    free(*title_out);
    free(*unit_out);
    *title_out = t;
    *unit_out = u;
    return CU_OK;
}

cu_status cu_chart_axis(cu_chart *c, cu_axis_id a, const char *title, const char *unit, int log,
                        cu_error *err)
{
    if (a != CU_AXIS_X && a != CU_AXIS_Y)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "no axis %d", (int)a);
    cu_status st = set_title_unit(&c->ax[a].title, &c->ax[a].unit, title, unit, err);
    if (st == CU_OK)
        c->ax[a].log = log != 0;
    return st;
}

cu_status cu_chart_axis_range(cu_chart *c, cu_axis_id a, double lo, double hi, cu_error *err)
{
    if (a != CU_AXIS_X && a != CU_AXIS_Y)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "no axis %d", (int)a);
    if (!isfinite(lo) || !isfinite(hi) || !(lo < hi))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "axis range [%g, %g] is not an interval", lo, hi);
    c->ax[a].fixed = 1;
    c->ax[a].lo = lo;
    c->ax[a].hi = hi;
    return CU_OK;
}

void cu_chart_legend(cu_chart *c, cu_legend_pos pos) { c->legend = pos; }

cu_status cu_chart_axis_y2(cu_chart *c, const char *title, const char *unit, double scale, cu_error *err)
{
    if (!(scale > 0.0) || !isfinite(scale))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "second y axis: scale %g must be positive", scale);
    cu_status st = set_title_unit(&c->y2title, &c->y2unit, title, unit, err);
    if (st == CU_OK)
        c->y2_scale = scale;
    return st;
}

cu_series_style cu_series_default(int k)
{
    return (cu_series_style){.colour = k, .dash = k, .width_pt = 0.0, .marker = CU_MARKER_NONE, .no_line = 0};
}

/* Copies of the n points and the label (the chart owns what it draws); 0 when out of memory,
 * with nothing left allocated. */
static int copy_curve(const double *x, const double *y, size_t n, const char *label, double **ox, double **oy,
                      char **olabel)
{
    *ox = malloc(n * sizeof **ox);
    *oy = malloc(n * sizeof **oy);
    *olabel = NULL;
    if (!*ox || !*oy || !dup_text(label, olabel)) {
        free(*ox);
        free(*oy);
        *ox = *oy = NULL;
        return 0;
    }
    memcpy(*ox, x, n * sizeof *x);
    memcpy(*oy, y, n * sizeof *y);
    return 1;
}

cu_status cu_chart_line(cu_chart *c, const char *label, const double *x, const double *y, size_t n,
                        const cu_series_style *style, cu_error *err)
{
    if (n == 0 || !x || !y)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "series '%s' has no points", label ? label : "");
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "series '%s': x[%zu] is not finite",
                                label ? label : "", i);
    cu_series_style st = style ? *style : cu_series_default((int)c->ns);
    if (st.colour < 0)
        st.colour = (int)c->ns;
    if (st.dash < 0)
        st.dash = (int)c->ns;
    if (st.no_line && st.marker == CU_MARKER_NONE)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "series '%s' has neither line nor marker",
                            label ? label : "");
    if (!reserve((void **)&c->s, &c->cap_s, c->ns, sizeof *c->s))
        return nomem(err);
    series s = {.n = n, .st = st};
    if (!copy_curve(x, y, n, label, &s.x, &s.y, &s.label))
        return nomem(err);
    c->s[c->ns++] = s;
    return CU_OK;
}

static cu_status add_ref(cu_chart *c, double v, const char *label, cu_ref_kind kind, int vertical, cu_error *err)
{
    if (!isfinite(v))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "reference line at a non-finite value");
    if (!reserve((void **)&c->r, &c->cap_r, c->nr, sizeof *c->r))
        return nomem(err);
    refline r = {.v = v, .kind = kind, .vertical = vertical};
    if (!dup_text(label, &r.label))
        return nomem(err);
    c->r[c->nr++] = r;
    return CU_OK;
}

cu_status cu_chart_hline(cu_chart *c, double y, const char *label, cu_ref_kind kind, cu_error *err)
{
    return add_ref(c, y, label, kind, 0, err);
}

cu_status cu_chart_vline(cu_chart *c, double x, const char *label, cu_ref_kind kind, cu_error *err)
{
    return add_ref(c, x, label, kind, 1, err);
}

static cu_status add_span(cu_chart *c, double a, double b, const char *label, int vertical, cu_error *err)
{
    if (!isfinite(a) || !isfinite(b))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "shaded interval with a non-finite end");
    if (!reserve((void **)&c->sp, &c->cap_sp, c->nsp, sizeof *c->sp))
        return nomem(err);
    span s = {.a = fmin(a, b), .b = fmax(a, b), .vertical = vertical};
    if (!dup_text(label, &s.label))
        return nomem(err);
    c->sp[c->nsp++] = s;
    return CU_OK;
}

cu_status cu_chart_xspan(cu_chart *c, double x0, double x1, const char *label, cu_error *err)
{
    return add_span(c, x0, x1, label, 1, err);
}

cu_status cu_chart_yband(cu_chart *c, double y0, double y1, const char *label, cu_error *err)
{
    return add_span(c, y0, y1, label, 0, err);
}

cu_status cu_chart_annotate(cu_chart *c, double x, double y, const char *text, double dx_pt, double dy_pt,
                            cu_error *err)
{
    if (!isfinite(x) || !isfinite(y) || !isfinite(dx_pt) || !isfinite(dy_pt))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "annotation at a non-finite position");
    if (!reserve((void **)&c->an, &c->cap_an, c->nan, sizeof *c->an))
        return nomem(err);
    annot a = {.x = x, .y = y, .dx = dx_pt, .dy = dy_pt};
    if (!dup_text(text ? text : "", &a.text))
        return nomem(err);
    c->an[c->nan++] = a;
    return CU_OK;
}

cu_status cu_chart_exceedance(cu_chart *c, const double *x, const double *y, size_t n, double level,
                              const char *label, cu_error *err)
{
    if (n < 2 || !x || !y || !isfinite(level))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "an exceedance needs a curve and a finite level");
    if (!reserve((void **)&c->ex_, &c->cap_ex, c->nex, sizeof *c->ex_))
        return nomem(err);
    exceed e = {.n = n, .level = level};
    if (!copy_curve(x, y, n, label, &e.x, &e.y, &e.label))
        return nomem(err);
    c->ex_[c->nex++] = e;
    return CU_OK;
}

/* The intervals [t0, t1] of the polyline above level, crossings interpolated linearly; up to
 * cap of them into t (pairs); returns how many there are. */
static size_t above_windows(const exceed *e, double (*t)[2], size_t cap)
{
    size_t k = 0;
    int in = 0;
    double start = 0;
    for (size_t i = 0; i < e->n; i++) {
        double yi = e->y[i];
        int up = isfinite(yi) && yi > e->level;
        if (up && !in) {
            start = e->x[i];
            if (i > 0 && isfinite(e->y[i - 1]))
                start = e->x[i - 1] + (e->x[i] - e->x[i - 1]) * (e->level - e->y[i - 1]) / (yi - e->y[i - 1]);
            in = 1;
        } else if (!up && in) {
            double end = e->x[i - 1];
            if (isfinite(yi))
                end = e->x[i - 1] + (e->x[i] - e->x[i - 1]) * (e->level - e->y[i - 1]) / (yi - e->y[i - 1]);
            if (k < cap)
                t[k][0] = start, t[k][1] = end;
            k++;
            in = 0;
        }
    }
    if (in) {
        if (k < cap)
            t[k][0] = start, t[k][1] = e->x[e->n - 1];
        k++;
    }
    return k;
}

static int increasing(const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(v[i]) || (i > 0 && !(v[i] > v[i - 1])))
            return 0;
    }
    return 1;
}

cu_status cu_chart_heatmap(cu_chart *c, const double *x, size_t nx, const double *y, size_t ny, const double *z,
                           const char *title, const char *unit, cu_error *err)
{
    if (nx == 0 || ny == 0 || !x || !y || !z)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "heat map without cells");
    if (!increasing(x, nx) || !increasing(y, ny))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "heat map grid must be finite and strictly increasing");
    double *mx = malloc(nx * sizeof *mx), *my = malloc(ny * sizeof *my), *mz = malloc(nx * ny * sizeof *mz);
    char *t = NULL, *u = NULL;
    if (!mx || !my || !mz || !dup_text(title, &t) || !dup_text(unit, &u)) {
        free(mx);
        free(my);
        free(mz);
        free(t);
        return nomem(err);
    }
    memcpy(mx, x, nx * sizeof *x);
    memcpy(my, y, ny * sizeof *y);
    memcpy(mz, z, nx * ny * sizeof *z);
    clear_map(c);
    c->mx = mx;
    c->my = my;
    c->mz = mz;
    c->nx = nx;
    c->ny = ny;
    c->ztitle = t;
    c->zunit = u;
    c->has_map = 1;
    return CU_OK;
}

cu_status cu_chart_heatmap_edges(cu_chart *c, const double *xe, size_t nx, const double *ye, size_t ny,
                                 const double *z, const char *title, const char *unit, cu_error *err)
{
    if (nx == 0 || ny == 0 || !xe || !ye || !z)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "heat map without cells");
    if (!increasing(xe, nx + 1) || !increasing(ye, ny + 1))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "heat map edges must be finite and strictly increasing");
    double *cx = malloc(nx * sizeof *cx), *cy = malloc(ny * sizeof *cy);
    double *ex = malloc((nx + 1) * sizeof *ex), *ey = malloc((ny + 1) * sizeof *ey);
    cu_status st = cx && cy && ex && ey ? CU_OK : nomem(err);
    if (!st) {
        /* the centres serve what looks cells up (labels); the edges decide the drawing */
        for (size_t i = 0; i < nx; i++)
            cx[i] = 0.5 * (xe[i] + xe[i + 1]);
        for (size_t j = 0; j < ny; j++)
            cy[j] = 0.5 * (ye[j] + ye[j + 1]);
        memcpy(ex, xe, (nx + 1) * sizeof *ex);
        memcpy(ey, ye, (ny + 1) * sizeof *ey);
        st = cu_chart_heatmap(c, cx, nx, cy, ny, z, title, unit, err);
    }
    if (!st) {
        c->ex = ex;
        c->ey = ey;
        ex = ey = NULL;
    }
    free(cx);
    free(cy);
    free(ex);
    free(ey);
    return st;
}

static int cell_edges(const cu_chart *c, int a, int log, double *e);

size_t cu_chart_heatmap_cell_edges(const cu_chart *c, cu_axis_id a, double *e, size_t cap)
{
    if (!c->has_map)
        return 0;
    size_t n = (a == CU_AXIS_X ? c->nx : c->ny) + 1;
    int log = c->ax[a].log;
    if (n > cap || !cell_edges(c, a == CU_AXIS_X ? 0 : 1, log, e))
        return 0;
    for (size_t k = 0; log && k < n; k++)
        e[k] = pow(10.0, e[k]);
    return n;
}

cu_status cu_chart_heatmap_range(cu_chart *c, double zlo, double zhi, cu_error *err)
{
    if (!isfinite(zlo) || !isfinite(zhi) || !(zlo < zhi))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "colour range [%g, %g] is not an interval", zlo, zhi);
    c->zfixed = 1;
    c->zlo = zlo;
    c->zhi = zhi;
    return CU_OK;
}

void cu_chart_heatmap_style(cu_chart *c, int steps, int cell_labels, int decimals)
{
    c->steps = steps != 0;
    c->cell_labels = cell_labels != 0;
    c->decimals = decimals;
}

/* ---- geometry --------------------------------------------------------------------------- */

typedef struct {
    double x, y, w, h;
} rect;

typedef struct {
    double px, py, pw, ph;    /* plot area */
    double u0[2], u1[2];      /* axis range in axis space (log10 for log axes) */
    int log[2];
} frame;

static int axis_value_ok(const frame *f, int a, double v) { return isfinite(v) && (!f->log[a] || v > 0.0); }

static double to_axis(int log, double v) { return log ? log10(v) : v; }

static double dev_x(const frame *f, double v)
{
    return f->px + (to_axis(f->log[0], v) - f->u0[0]) / (f->u1[0] - f->u0[0]) * f->pw;
}

static double dev_y(const frame *f, double v)
{
    return f->py + f->ph - (to_axis(f->log[1], v) - f->u0[1]) / (f->u1[1] - f->u0[1]) * f->ph;
}

/* axis-space coordinate to device */
static double ux_dev(const frame *f, double u) { return f->px + (u - f->u0[0]) / (f->u1[0] - f->u0[0]) * f->pw; }
static double uy_dev(const frame *f, double u)
{
    return f->py + f->ph - (u - f->u0[1]) / (f->u1[1] - f->u0[1]) * f->ph;
}

/* Liang-Barsky: clip the segment to r; 0 when nothing is left.  Device coordinates of far
 * off-scale data would overflow cairo's fixed point, so lines are clipped here first. */
static int clip_segment(rect r, double *x0, double *y0, double *x1, double *y1)
{
    double dx = *x1 - *x0, dy = *y1 - *y0;
    double p[4] = {-dx, dx, -dy, dy};
    double q[4] = {*x0 - r.x, r.x + r.w - *x0, *y0 - r.y, r.y + r.h - *y0};
    double t0 = 0.0, t1 = 1.0;
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0)
                return 0;
            continue;
        }
        double t = q[i] / p[i];
        if (p[i] < 0.0) {
            if (t > t1)
                return 0;
            if (t > t0)
                t0 = t;
        } else {
            if (t < t0)
                return 0;
            if (t < t1)
                t1 = t;
        }
    }
    double ax = *x0 + t0 * dx, ay = *y0 + t0 * dy;
    *x1 = *x0 + t1 * dx;
    *y1 = *y0 + t1 * dy;
    *x0 = ax;
    *y0 = ay;
    return 1;
}

static int rect_overlap(rect a, rect b)
{
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

static int rect_inside(rect a, rect outer)
{
    return a.x >= outer.x - 0.01 && a.y >= outer.y - 0.01 && a.x + a.w <= outer.x + outer.w + 0.01 &&
           a.y + a.h <= outer.y + outer.h + 0.01;
}

#define MAX_PLACED 128
typedef struct {
    rect r[MAX_PLACED];
    int n;
    int legend; /* r[0] is the inside legend */
} placed;

static int hits_placed(const placed *p, rect r)
{
    for (int i = 0; i < p->n; i++)
        if (rect_overlap(p->r[i], r))
            return 1;
    return 0;
}

static void place(placed *p, rect r)
{
    if (p->n < MAX_PLACED)
        p->r[p->n++] = r;
}

/* ---- ranges ----------------------------------------------------------------------------- */

typedef struct {
    double lo, hi;
    int any;
} range;

static void widen(range *r, double v, int log)
{
    if (!isfinite(v) || (log && !(v > 0.0)))
        return;
    if (!r->any) {
        r->lo = r->hi = v;
        r->any = 1;
    } else {
        r->lo = fmin(r->lo, v);
        r->hi = fmax(r->hi, v);
    }
}

/* Cell edges of a heat-map grid in axis space (n + 1 values). */
static int map_edges(const double *v, size_t n, int log, double *e)
{
    for (size_t i = 0; i < n; i++)
        if (log && !(v[i] > 0.0))
            return 0;
    if (n == 1) {
        double u = to_axis(log, v[0]);
        double half = log ? 0.5 : (u == 0.0 ? 0.5 : 0.05 * fabs(u));
        e[0] = u - half;
        e[1] = u + half;
        return 1;
    }
    for (size_t i = 1; i < n; i++)
        e[i] = 0.5 * (to_axis(log, v[i - 1]) + to_axis(log, v[i]));
    e[0] = to_axis(log, v[0]) - (e[1] - to_axis(log, v[0]));
    e[n] = to_axis(log, v[n - 1]) + (to_axis(log, v[n - 1]) - e[n - 1]);
    return 1;
}

/* Cell edges of the chart's heat map along axis a in axis space: the given ones, else
 * midway between centres. */
static int cell_edges(const cu_chart *c, int a, int log, double *e)
{
    const double *given = a == 0 ? c->ex : c->ey;
    size_t n = a == 0 ? c->nx : c->ny;
    if (!given)
        return map_edges(a == 0 ? c->mx : c->my, n, log, e);
    for (size_t i = 0; i <= n; i++) {
        if (log && !(given[i] > 0.0))
            return 0;
        e[i] = to_axis(log, given[i]);
    }
    return 1;
}

static range data_range(const cu_chart *c, int a)
{
    range r = {0, 0, 0};
    int log = c->ax[a].log;
    for (size_t i = 0; i < c->ns; i++) {
        const series *s = &c->s[i];
        for (size_t k = 0; k < s->n; k++) {
            if (!isfinite(s->y[k]))
                continue;
            widen(&r, a == 0 ? s->x[k] : s->y[k], log);
        }
    }
    for (size_t i = 0; i < c->nr; i++)
        if (c->r[i].vertical == (a == 0))
            widen(&r, c->r[i].v, log);
    for (size_t i = 0; i < c->nsp; i++)
        if (c->sp[i].vertical == (a == 0)) {
            widen(&r, c->sp[i].a, log);
            widen(&r, c->sp[i].b, log);
        }
    for (size_t i = 0; i < c->nan; i++)
        widen(&r, a == 0 ? c->an[i].x : c->an[i].y, log);
    return r;
}

/* The axis ticks for axis a with about target ticks.  Heat maps span exactly their cells. */
static void axis_ticks(const cu_chart *c, int a, int target, cu_ticks *t)
{
    const axis *ax = &c->ax[a];
    double lo, hi;
    int inside = 0;
    if (ax->fixed) {
        lo = ax->lo;
        hi = ax->hi;
        inside = 1;
    } else if (c->has_map) {
        size_t n = a == 0 ? c->nx : c->ny;
        double *e = malloc((n + 1) * sizeof *e);
        if (e && cell_edges(c, a, ax->log, e)) {
            lo = ax->log ? pow(10.0, e[0]) : e[0];
            hi = ax->log ? pow(10.0, e[n]) : e[n];
            inside = 1;
        } else {
            lo = ax->log ? 1.0 : 0.0;
            hi = ax->log ? 10.0 : 1.0;
        }
        free(e);
    } else {
        range r = data_range(c, a);
        lo = r.any ? r.lo : (ax->log ? 1.0 : 0.0);
        hi = r.any ? r.hi : (ax->log ? 10.0 : 1.0);
        /* a reference line on the end of the range would vanish into the frame: leave room */
        for (size_t i = 0; i < c->nr && r.any && hi > lo; i++) {
            if (c->r[i].vertical != (a == 0))
                continue;
            double v = c->r[i].v, tol = 1e-9 * fmax(fabs(lo), fabs(hi));
            if (ax->log) {
                double f = pow(hi / lo, 0.03);
                if (fabs(v - hi) <= tol)
                    hi *= f;
                if (fabs(v - lo) <= tol)
                    lo /= f;
            } else {
                double pad = 0.03 * (hi - lo);
                if (fabs(v - hi) <= tol)
                    hi += pad;
                if (fabs(v - lo) <= tol)
                    lo -= pad;
            }
        }
    }
    cu_status st;
    if (ax->log) {
        if (!(lo > 0.0))
            lo = hi > 0.0 ? hi / 10.0 : 1.0;
        if (!(hi > 0.0))
            hi = lo * 10.0;
        /* a kept range loses the widened end decades below, so one more major may be asked for:
         * 0.1 .. 150 ms is labelled at 0.1, 1, 10 and 100, not only at 1 and 100 */
        st = cu_ticks_log(lo, hi, inside ? target + 1 : target, t, NULL);
        if (st == CU_OK && inside) {
            /* keep the given range; drop ticks outside it */
            int k = 0;
            for (int i = 0; i < t->n; i++) {
                if (t->v[i] < lo * (1 - 1e-9) || t->v[i] > hi * (1 + 1e-9))
                    continue;
                t->v[k] = t->v[i];
                t->major[k] = t->major[i];
                t->label[k] = t->label[i];
                k++;
            }
            t->n = k;
            t->lo = lo;
            t->hi = hi;
        }
    } else {
        st = inside ? cu_ticks_inside(lo, hi, target, t, NULL) : cu_ticks_linear(lo, hi, target, t, NULL);
    }
    if (st != CU_OK) {
        /* an unusable range (e.g. 1e308 wide): show the unit interval rather than nothing */
        cu_ticks_linear(0.0, 1.0, target, t, NULL);
        if (ax->log)
            cu_ticks_log(1.0, 10.0, target, t, NULL);
    }
}

/* "Title / unit", "Title / (m/s)" when the unit holds a solidus or a space, or the title. */
static void axis_label(const char *title, const char *unit, char *buf, size_t size)
{
    if (!title)
        title = "";
    if (unit && *unit) {
        int paren = strchr(unit, '/') || strchr(unit, ' ');
        snprintf(buf, size, paren ? "%s / (%s)" : "%s / %s", title, unit);
    } else {
        snprintf(buf, size, "%s", title);
    }
}

/* ---- line styles ------------------------------------------------------------------------ */

static void set_dash(cairo_t *cr, int k)
{
    static const double d1[] = {5.5, 2.5};
    static const double d2[] = {1.1, 2.0};
    static const double d3[] = {6.0, 2.0, 1.2, 2.0};
    static const double d4[] = {11.0, 3.0};
    static const double d5[] = {6.0, 2.0, 1.2, 2.0, 1.2, 2.0};
    switch (((k % CU_DASH_N) + CU_DASH_N) % CU_DASH_N) {
    case 1: cairo_set_dash(cr, d1, 2, 0); break;
    case 2: cairo_set_dash(cr, d2, 2, 0); break;
    case 3: cairo_set_dash(cr, d3, 4, 0); break;
    case 4: cairo_set_dash(cr, d4, 2, 0); break;
    case 5: cairo_set_dash(cr, d5, 6, 0); break;
    default: cairo_set_dash(cr, NULL, 0, 0); break;
    }
}

static void ref_style(cairo_t *cr, cu_ref_kind kind, cu_rgb *colour)
{
    static const double limit[] = {10.0, 2.5, 2.0, 2.5};
    static const double guide[] = {3.0, 2.0};
    if (kind == CU_REF_LIMIT) {
        *colour = (cu_rgb){0, 0, 0};
        cairo_set_line_width(cr, 1.1);
        cairo_set_dash(cr, limit, 4, 0);
    } else {
        *colour = (cu_rgb){0.45, 0.45, 0.45};
        cairo_set_line_width(cr, 0.8);
        cairo_set_dash(cr, guide, 2, 0);
    }
}

static double series_width(const series *s) { return s->st.width_pt > 0 ? s->st.width_pt : 1.3; }

static void draw_marker(cairo_t *cr, cu_marker m, double x, double y, cu_rgb colour)
{
    double r = MARKER_SIZE / 2;
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_new_path(cr);
    switch (m) {
    case CU_MARKER_CIRCLE: cairo_arc(cr, x, y, r, 0, 2 * CU_PI); break;
    case CU_MARKER_SQUARE: cairo_rectangle(cr, x - r * 0.9, y - r * 0.9, 1.8 * r, 1.8 * r); break;
    case CU_MARKER_TRIANGLE:
        cairo_move_to(cr, x, y - 1.15 * r);
        cairo_line_to(cr, x + r, y + 0.75 * r);
        cairo_line_to(cr, x - r, y + 0.75 * r);
        cairo_close_path(cr);
        break;
    case CU_MARKER_DIAMOND:
        cairo_move_to(cr, x, y - 1.2 * r);
        cairo_line_to(cr, x + r, y);
        cairo_line_to(cr, x, y + 1.2 * r);
        cairo_line_to(cr, x - r, y);
        cairo_close_path(cr);
        break;
    case CU_MARKER_CROSS:
        cairo_move_to(cr, x - r, y - r);
        cairo_line_to(cr, x + r, y + r);
        cairo_move_to(cr, x - r, y + r);
        cairo_line_to(cr, x + r, y - r);
        set_rgb(cr, colour);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
        cairo_restore(cr);
        return;
    default: cairo_restore(cr); return;
    }
    set_rgb(cr, colour);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, 0.5);
    cairo_stroke(cr);
    cairo_restore(cr);
}

/* ---- drawing the parts ------------------------------------------------------------------ */

static void draw_series(cairo_t *cr, const frame *f, const series *s, int k)
{
    rect clip = {f->px - 2, f->py - 2, f->pw + 4, f->ph + 4};
    cu_rgb col = cu_palette(s->st.colour);
    if (!s->st.no_line) {
        cairo_save(cr);
        cairo_new_path(cr);
        int pen = 0;
        double lx = 0, ly = 0;
        for (size_t i = 0; i + 1 < s->n; i++) {
            if (!axis_value_ok(f, 0, s->x[i]) || !axis_value_ok(f, 1, s->y[i]) ||
                !axis_value_ok(f, 0, s->x[i + 1]) || !axis_value_ok(f, 1, s->y[i + 1])) {
                pen = 0;
                continue;
            }
            double x0 = dev_x(f, s->x[i]), y0 = dev_y(f, s->y[i]);
            double x1 = dev_x(f, s->x[i + 1]), y1 = dev_y(f, s->y[i + 1]);
            if (!clip_segment(clip, &x0, &y0, &x1, &y1)) {
                pen = 0;
                continue;
            }
            if (!pen || fabs(x0 - lx) > 1e-9 || fabs(y0 - ly) > 1e-9)
                cairo_move_to(cr, x0, y0);
            cairo_line_to(cr, x1, y1);
            lx = x1;
            ly = y1;
            pen = 1;
        }
        set_rgb(cr, col);
        cairo_set_line_width(cr, series_width(s));
        cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
        cairo_set_line_cap(cr, s->st.dash % CU_DASH_N == 2 ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
        set_dash(cr, s->st.dash);
        cairo_stroke(cr);
        cairo_restore(cr);
    }
    /* markers at data points about MARKER_SPACING apart, phase-shifted per series so markers
     * of series sampled on one grid do not sit on top of each other; isolated points always */
    double since = MARKER_SPACING - 7.0 * (k % 4);
    double px = 0, py = 0;
    int have_prev = 0;
    for (size_t i = 0; i < s->n; i++) {
        int ok = axis_value_ok(f, 0, s->x[i]) && axis_value_ok(f, 1, s->y[i]);
        if (!ok) {
            have_prev = 0;
            continue;
        }
        double x = dev_x(f, s->x[i]), y = dev_y(f, s->y[i]);
        int inside = x >= f->px - 0.5 && x <= f->px + f->pw + 0.5 && y >= f->py - 0.5 && y <= f->py + f->ph + 0.5;
        if (have_prev)
            since += hypot(x - px, y - py);
        int prev_ok = i > 0 && axis_value_ok(f, 0, s->x[i - 1]) && axis_value_ok(f, 1, s->y[i - 1]);
        int next_ok = i + 1 < s->n && axis_value_ok(f, 0, s->x[i + 1]) && axis_value_ok(f, 1, s->y[i + 1]);
        int lone = !prev_ok && !next_ok;
        if (inside && s->st.marker != CU_MARKER_NONE && (since >= MARKER_SPACING || lone || s->st.no_line)) {
            draw_marker(cr, s->st.marker, x, y, col);
            since = 0;
        } else if (inside && lone && s->st.marker == CU_MARKER_NONE) {
            cairo_new_path(cr);
            cairo_arc(cr, x, y, series_width(s), 0, 2 * CU_PI);
            set_rgb(cr, col);
            cairo_fill(cr);
        }
        px = x;
        py = y;
        have_prev = 1;
    }
}

/* A label on a white box so gridlines and shading do not run through the letters. */
static void boxed_label(cairo_t *cr, font f, const char *text, rect r, cu_rgb colour)
{
    cairo_save(cr);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_rectangle(cr, r.x - 1.5, r.y, r.w + 3, r.h);
    cairo_fill(cr);
    draw_text(cr, f, text, r.x, r.y, 0, 0, colour);
    cairo_restore(cr);
}

/* 1 when a curve or a reference line of the chart runs through r (device space). */
static int hits_lines(const frame *f, const cu_chart *c, rect r)
{
    for (size_t i = 0; i < c->ns; i++) {
        const series *s = &c->s[i];
        for (size_t k = 0; k + 1 < s->n; k++) {
            if (!axis_value_ok(f, 0, s->x[k]) || !axis_value_ok(f, 1, s->y[k]) || !axis_value_ok(f, 0, s->x[k + 1]) ||
                !axis_value_ok(f, 1, s->y[k + 1]))
                continue;
            double x0 = dev_x(f, s->x[k]), y0 = dev_y(f, s->y[k]), x1 = dev_x(f, s->x[k + 1]), y1 = dev_y(f, s->y[k + 1]);
            if (clip_segment(r, &x0, &y0, &x1, &y1))
                return 1;
        }
    }
    for (size_t i = 0; i < c->nr; i++) {
        const refline *l = &c->r[i];
        if (!axis_value_ok(f, l->vertical ? 0 : 1, l->v))
            continue;
        double d = l->vertical ? dev_x(f, l->v) : dev_y(f, l->v);
        if (l->vertical ? d > r.x && d < r.x + r.w : d > r.y && d < r.y + r.h)
            return 1;
    }
    return 0;
}

/* The first candidate inside the plot clear of labels placed and of every curve and line; else
 * the first clear of labels; else the first inside; else the first. */
static rect choose_rect(const placed *p, const frame *f, const cu_chart *c, const rect *cand, int n)
{
    rect plot = {f->px, f->py, f->pw, f->ph};
    for (int i = 0; i < n; i++)
        if (rect_inside(cand[i], plot) && !hits_placed(p, cand[i]) && !hits_lines(f, c, cand[i]))
            return cand[i];
    for (int i = 0; i < n; i++)
        if (rect_inside(cand[i], plot) && !hits_placed(p, cand[i]))
            return cand[i];
    for (int i = 0; i < n; i++)
        if (rect_inside(cand[i], plot))
            return cand[i];
    return cand[0];
}

/* Where the label of a vertical feature (line at X, or strip [X0, X1]) goes: beside it at the
 * top of the plot, moving down past labels already there. */
static rect vertical_label_rect(const placed *p, const frame *f, const cu_chart *c, double X0, double X1, double w,
                                double h)
{
    rect cand[20];
    int n = 0;
    for (int k = 0; k < 10; k++) {
        double y = f->py + 3 + k * (h + 1.5);
        cand[n++] = (rect){X1 + 3, y, w, h};
        cand[n++] = (rect){X0 - 3 - w, y, w, h};
    }
    return choose_rect(p, f, c, cand, n);
}

static void span_device(const frame *f, const span *s, double *a, double *b)
{
    int ax = s->vertical ? 0 : 1;
    double lo = s->a, hi = s->b;
    if (f->log[ax]) {
        /* a strip reaching down to 0 on a log axis starts at the axis end */
        if (!(hi > 0.0)) {
            *a = *b = NAN;
            return;
        }
        if (!(lo > 0.0))
            lo = pow(10.0, f->u0[ax]);
    }
    if (s->vertical) {
        *a = dev_x(f, lo);
        *b = dev_x(f, hi);
    } else {
        *a = dev_y(f, hi);
        *b = dev_y(f, lo);
    }
}

static void fill_spans(cairo_t *cr, const frame *f, const cu_chart *c)
{
    static const cu_rgb shade = {0.88, 0.90, 0.93};
    cairo_save(cr);
    cairo_rectangle(cr, f->px, f->py, f->pw, f->ph);
    cairo_clip(cr);
    for (size_t i = 0; i < c->nsp; i++) {
        double a, b;
        span_device(f, &c->sp[i], &a, &b);
        if (!isfinite(a) || !isfinite(b))
            continue;
        a = fmax(fmin(a, 1e5), -1e5);
        b = fmax(fmin(b, 1e5), -1e5);
        cairo_new_path(cr);
        if (c->sp[i].vertical)
            cairo_rectangle(cr, a, f->py, fmax(b - a, 0.4), f->ph);
        else
            cairo_rectangle(cr, f->px, a, f->pw, fmax(b - a, 0.4));
        set_rgb(cr, shade);
        cairo_fill(cr);
        /* thin edges keep a narrow window visible after photocopying */
        cairo_set_line_width(cr, 0.4);
        cairo_set_source_rgb(cr, 0.55, 0.58, 0.62);
        if (c->sp[i].vertical) {
            cairo_move_to(cr, a, f->py);
            cairo_line_to(cr, a, f->py + f->ph);
            cairo_move_to(cr, b, f->py);
            cairo_line_to(cr, b, f->py + f->ph);
        } else {
            cairo_move_to(cr, f->px, a);
            cairo_line_to(cr, f->px + f->pw, a);
            cairo_move_to(cr, f->px, b);
            cairo_line_to(cr, f->px + f->pw, b);
        }
        cairo_stroke(cr);
    }
    cairo_restore(cr);
}

static void draw_grid(cairo_t *cr, const frame *f, const cu_ticks *tx, const cu_ticks *ty)
{
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    for (int pass = 0; pass < 2; pass++) { /* minor grid first, majors over it */
        for (int a = 0; a < 2; a++) {
            const cu_ticks *t = a == 0 ? tx : ty;
            for (int i = 0; i < t->n; i++) {
                if (t->major[i] != pass)
                    continue;
                double d = a == 0 ? dev_x(f, t->v[i]) : dev_y(f, t->v[i]);
                if (a == 0 && (d < f->px + 0.3 || d > f->px + f->pw - 0.3))
                    continue;
                if (a == 1 && (d < f->py + 0.3 || d > f->py + f->ph - 0.3))
                    continue;
                cairo_new_path(cr);
                if (a == 0) {
                    cairo_move_to(cr, d, f->py);
                    cairo_line_to(cr, d, f->py + f->ph);
                } else {
                    cairo_move_to(cr, f->px, d);
                    cairo_line_to(cr, f->px + f->pw, d);
                }
                set_rgb(cr, pass ? GRID : GRID_MINOR);
                cairo_set_line_width(cr, pass ? 0.4 : 0.3);
                cairo_stroke(cr);
            }
        }
    }
    cairo_restore(cr);
}

static void draw_axes(cairo_t *cr, const frame *f, const cu_ticks *tx, const cu_ticks *ty)
{
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    set_rgb(cr, FRAME);
    cairo_set_line_width(cr, 0.6);
    cairo_rectangle(cr, f->px, f->py, f->pw, f->ph);
    cairo_stroke(cr);
    char buf[96];
    for (int i = 0; i < tx->n; i++) {
        double d = dev_x(f, tx->v[i]);
        if (d < f->px - 0.5 || d > f->px + f->pw + 0.5)
            continue;
        double len = tx->major[i] ? TICK_LEN : TICK_LEN * 0.6;
        cairo_move_to(cr, d, f->py + f->ph);
        cairo_line_to(cr, d, f->py + f->ph + len);
        cairo_stroke(cr);
        if (tx->label[i]) {
            cu_ticks_label_pretty(tx, i, buf, sizeof buf);
            draw_text(cr, F_TICK, buf, d, f->py + f->ph + TICK_LEN + 1.5, 0.5, 0, INK);
            set_rgb(cr, FRAME);
        }
    }
    for (int i = 0; i < ty->n; i++) {
        double d = dev_y(f, ty->v[i]);
        if (d < f->py - 0.5 || d > f->py + f->ph + 0.5)
            continue;
        double len = ty->major[i] ? TICK_LEN : TICK_LEN * 0.6;
        cairo_move_to(cr, f->px, d);
        cairo_line_to(cr, f->px - len, d);
        cairo_stroke(cr);
        if (ty->label[i]) {
            cu_ticks_label_pretty(ty, i, buf, sizeof buf);
            draw_text(cr, F_TICK, buf, f->px - TICK_LEN - 2, d, 1, 0.5, INK);
            set_rgb(cr, FRAME);
        }
    }
    cairo_restore(cr);
}

/* The second scale on the plot's right edge, its title against the drawing's right edge. */
static void draw_axis_y2(cairo_t *cr, const frame *f, const cu_chart *c, const cu_ticks *t2, double right, double top,
                         double bottom)
{
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    set_rgb(cr, FRAME);
    cairo_set_line_width(cr, 0.6);
    char buf[256];
    double x = f->px + f->pw;
    for (int i = 0; i < t2->n; i++) {
        double d = dev_y(f, t2->v[i] / c->y2_scale);
        if (d < f->py - 0.5 || d > f->py + f->ph + 0.5)
            continue;
        cairo_move_to(cr, x, d);
        cairo_line_to(cr, x + (t2->major[i] ? TICK_LEN : TICK_LEN * 0.6), d);
        cairo_stroke(cr);
        if (t2->label[i]) {
            cu_ticks_label_pretty(t2, i, buf, sizeof buf);
            draw_text(cr, F_TICK, buf, x + TICK_LEN + 2, d, 0, 0.5, INK);
            set_rgb(cr, FRAME);
        }
    }
    axis_label(c->y2title, c->y2unit, buf, sizeof buf);
    if (*buf) {
        double th;
        text_size(cr, F_AXIS, buf, NULL, &th);
        draw_axis_title_up(cr, buf, right - th / 2, f->py + f->ph / 2, top, bottom);
    }
    cairo_restore(cr);
}

static void draw_refs(cairo_t *cr, const frame *f, const cu_chart *c, placed *p)
{
    for (size_t i = 0; i < c->nr; i++) {
        const refline *r = &c->r[i];
        int a = r->vertical ? 0 : 1;
        if (!axis_value_ok(f, a, r->v))
            continue;
        double d = r->vertical ? dev_x(f, r->v) : dev_y(f, r->v);
        if (r->vertical ? (d < f->px - 0.1 || d > f->px + f->pw + 0.1) : (d < f->py - 0.1 || d > f->py + f->ph + 0.1))
            continue;
        cu_rgb col;
        cairo_save(cr);
        ref_style(cr, r->kind, &col);
        set_rgb(cr, col);
        cairo_new_path(cr);
        if (r->vertical) {
            cairo_move_to(cr, d, f->py);
            cairo_line_to(cr, d, f->py + f->ph);
        } else {
            cairo_move_to(cr, f->px, d);
            cairo_line_to(cr, f->px + f->pw, d);
        }
        cairo_stroke(cr);
        cairo_restore(cr);
        if (!r->label || !*r->label)
            continue;
        double w, h;
        text_size(cr, F_NOTE, r->label, &w, &h);
        rect box;
        if (r->vertical) {
            box = vertical_label_rect(p, f, c, d, d, w, h);
        } else {
            /* just above or below its line, at the right end first, then along the line to
             * free space */
            static const double at[7] = {1.0, 0.0, 0.5, 0.75, 0.25, 0.9, 0.1};
            rect cand[14];
            for (int k = 0; k < 7; k++) {
                double x0 = f->px + 4 + at[k] * (f->pw - 8 - w);
                cand[2 * k] = (rect){x0, d - 1.0 - h, w, h};
                cand[2 * k + 1] = (rect){x0, d + 1.0, w, h};
            }
            box = choose_rect(p, f, c, cand, 14);
        }
        place(p, box);
        boxed_label(cr, F_NOTE, r->label, box, r->kind == CU_REF_LIMIT ? INK : MUTED);
    }
}

static void draw_span_labels(cairo_t *cr, const frame *f, const cu_chart *c, placed *p)
{
    rect plot = {f->px, f->py, f->pw, f->ph};
    for (size_t i = 0; i < c->nsp; i++) {
        const span *s = &c->sp[i];
        if (!s->label || !*s->label)
            continue;
        double a, b;
        span_device(f, s, &a, &b);
        if (!isfinite(a) || !isfinite(b))
            continue;
        double w, h;
        text_size(cr, F_NOTE, s->label, &w, &h);
        rect box;
        if (s->vertical) {
            if (b < f->px || a > f->px + f->pw)
                continue;
            box = vertical_label_rect(p, f, c, a, b, w, h);
            /* a strip wide enough holds its own label */
            if (b - a > w + 6) {
                rect in = {0.5 * (a + b) - w / 2, f->py + 3, w, h};
                if (rect_inside(in, plot) && !hits_placed(p, in) && !hits_lines(f, c, in))
                    box = in;
            }
        } else {
            if (a > f->py + f->ph || b < f->py)
                continue;
            rect cand[4] = {{f->px + 4, a + 1.5, w, h}, {f->px + 4, a - 1.5 - h, w, h},
                            {f->px + f->pw - 4 - w, a + 1.5, w, h}, {f->px + 4, b + 1.5, w, h}};
            box = choose_rect(p, f, c, cand, 4);
        }
        place(p, box);
        boxed_label(cr, F_NOTE, s->label, box, MUTED);
    }
}

static void draw_annotations(cairo_t *cr, const frame *f, const cu_chart *c, placed *p)
{
    /* the offset asked for first, then mirrored and farther ones, until the text is clear of
     * the curves and of what is placed */
    static const double mul[10][2] = {{1, 1},    {-1, 1}, {1, -1},   {-1, -1},  {2, 1.5},
                                      {-2, 1.5}, {1, 3},  {-1, 3},   {2.5, -2}, {-2.5, -2}};
    for (size_t i = 0; i < c->nan; i++) {
        const annot *an = &c->an[i];
        if (!axis_value_ok(f, 0, an->x) || !axis_value_ok(f, 1, an->y))
            continue;
        double x = dev_x(f, an->x), y = dev_y(f, an->y);
        if (x < f->px - 0.5 || x > f->px + f->pw + 0.5 || y < f->py - 0.5 || y > f->py + f->ph + 0.5)
            continue;
        double w, h;
        text_size(cr, F_NOTE, an->text, &w, &h);
        rect cand[10];
        for (int k = 0; k < 10; k++) {
            double dx = an->dx * mul[k][0], dy = (fabs(an->dy) > 1 ? an->dy : 6.0) * mul[k][1];
            double tx = x + dx, ty = y - dy;
            cand[k] = (rect){dx >= 0 ? tx + 1 : tx - 1 - w, ty - h / 2, w, h};
        }
        rect box = choose_rect(p, f, c, cand, 10);
        /* the leader ends on the side of the box facing the point */
        double tx = box.x + box.w / 2 < x ? box.x + box.w + 1 : box.x - 1, ty = box.y + box.h / 2;
        cairo_save(cr);
        cairo_set_dash(cr, NULL, 0, 0);
        set_rgb(cr, INK);
        cairo_set_line_width(cr, 0.5);
        double len = hypot(tx - x, ty - y);
        if (len > 3.0) {
            cairo_move_to(cr, x + (tx - x) / len * 2.4, y + (ty - y) / len * 2.4);
            cairo_line_to(cr, tx, ty);
            cairo_stroke(cr);
        }
        cairo_new_path(cr);
        cairo_arc(cr, x, y, 2.2, 0, 2 * CU_PI);
        cairo_set_line_width(cr, 0.8);
        cairo_stroke(cr);
        cairo_restore(cr);
        place(p, box);
        boxed_label(cr, F_NOTE, an->text, box, INK);
    }
}

static const cu_rgb VIOLATION = {0.78, 0.12, 0.08};

/* Exceedances: the time above the level shaded over the full height, and the area between the
 * curve and the level filled, both in the violation colour (under the curves). */
static void fill_exceedances(cairo_t *cr, const frame *f, const cu_chart *c)
{
    cairo_save(cr);
    cairo_rectangle(cr, f->px, f->py, f->pw, f->ph);
    cairo_clip(cr);
    for (size_t i = 0; i < c->nex; i++) {
        const exceed *e = &c->ex_[i];
        if (!axis_value_ok(f, 1, e->level))
            continue;
        double win[16][2];
        size_t nw = above_windows(e, win, 16);
        double L = dev_y(f, e->level);
        for (size_t k = 0; k < nw && k < 16; k++) {
            if (!axis_value_ok(f, 0, win[k][0]) || !axis_value_ok(f, 0, win[k][1]))
                continue;
            double a = fmax(dev_x(f, win[k][0]), f->px - 1), b = fmin(dev_x(f, win[k][1]), f->px + f->pw + 1);
            cairo_rectangle(cr, a, f->py, fmax(b - a, 0.6), f->ph);
            cairo_set_source_rgba(cr, VIOLATION.r, VIOLATION.g, VIOLATION.b, 0.12);
            cairo_fill(cr);
        }
        /* the polygon: along the curve where it is above, back along the level */
        cairo_new_path(cr);
        int open = 0;
        double x_first = 0, x_last = 0;
        for (size_t k = 0; k < e->n; k++) {
            int ok = axis_value_ok(f, 0, e->x[k]) && axis_value_ok(f, 1, e->y[k]);
            int up = ok && e->y[k] > e->level;
            double X = ok ? dev_x(f, e->x[k]) : 0, Y = ok ? dev_y(f, e->y[k]) : 0;
            if (up && !open) {
                x_first = X;
                if (k > 0 && axis_value_ok(f, 1, e->y[k - 1]) && axis_value_ok(f, 0, e->x[k - 1])) {
                    double t = (e->level - e->y[k - 1]) / (e->y[k] - e->y[k - 1]);
                    x_first = dev_x(f, e->x[k - 1]) + t * (X - dev_x(f, e->x[k - 1]));
                }
                cairo_move_to(cr, x_first, L);
                open = 1;
            }
            if (up) {
                cairo_line_to(cr, X, Y);
                x_last = X;
            } else if (open) {
                if (ok) {
                    double t = (e->level - e->y[k - 1]) / (e->y[k] - e->y[k - 1]);
                    x_last = dev_x(f, e->x[k - 1]) + t * (X - dev_x(f, e->x[k - 1]));
                }
                cairo_line_to(cr, x_last, L);
                cairo_close_path(cr);
                open = 0;
            }
        }
        if (open) {
            cairo_line_to(cr, x_last, L);
            cairo_close_path(cr);
        }
        cairo_set_source_rgba(cr, VIOLATION.r, VIOLATION.g, VIOLATION.b, 0.45);
        cairo_fill(cr);
    }
    cairo_restore(cr);
}

/* The label of each exceedance, in the violation colour, in free space beside its window. */
static void draw_exceed_labels(cairo_t *cr, const frame *f, const cu_chart *c, placed *p)
{
    for (size_t i = 0; i < c->nex; i++) {
        const exceed *e = &c->ex_[i];
        double win[1][2];
        if (!e->label || !*e->label || above_windows(e, win, 1) == 0 || !axis_value_ok(f, 1, e->level) ||
            !axis_value_ok(f, 0, win[0][0]) || !axis_value_ok(f, 0, win[0][1]))
            continue;
        double w, h;
        text_size(cr, F_NOTE, e->label, &w, &h);
        double a = dev_x(f, win[0][0]), b = dev_x(f, win[0][1]), L = dev_y(f, e->level);
        /* beside the window first; then anywhere on the plot, nearest to the window first,
         * joined to it by a leader */
        enum { NC = 16 + 13 * 24 };
        rect cand[NC];
        double dist[NC];
        int n = 0;
        for (int k = 0; k < 4; k++) {
            double yk = L - h - 4 - k * (h + 3), yb = L + 4 + k * (h + 3);
            cand[n++] = (rect){b + 4, yk, w, h};
            cand[n++] = (rect){a - 4 - w, yk, w, h};
            cand[n++] = (rect){b + 4, yb, w, h};
            cand[n++] = (rect){a - 4 - w, yb, w, h};
        }
        for (int k = 0; k < n; k++)
            dist[k] = -1.0; /* these keep their order, ahead of the scan */
        int rows = (int)fmin(24.0, floor((f->ph - 4) / (h + 3)));
        for (int i = 0; i <= 12; i++)
            for (int j = 0; j < rows; j++) {
                rect q = {f->px + 2 + i * (f->pw - 4 - w) / 12.0, f->py + 2 + j * (h + 3), w, h};
                dist[n] = hypot(q.x + w / 2 - 0.5 * (a + b), q.y + h / 2 - L);
                cand[n++] = q;
            }
        /* insertion sort of the scan by distance (a few hundred candidates) */
        for (int k = 17; k < n; k++)
            for (int m = k; m > 16 && dist[m] < dist[m - 1]; m--) {
                rect tr = cand[m];
                double td = dist[m];
                cand[m] = cand[m - 1], dist[m] = dist[m - 1];
                cand[m - 1] = tr, dist[m - 1] = td;
            }
        rect box = choose_rect(p, f, c, cand, n);
        double mx = 0.5 * (a + b), ex = fmax(box.x, fmin(mx, box.x + box.w)), ey = box.y + box.h < L ? box.y + box.h : box.y;
        if (hypot(ex - mx, ey - L) > 10.0) {
            cairo_save(cr);
            cairo_set_source_rgb(cr, VIOLATION.r, VIOLATION.g, VIOLATION.b);
            cairo_set_line_width(cr, 0.5);
            cairo_move_to(cr, ex, ey);
            cairo_line_to(cr, mx, L);
            cairo_stroke(cr);
            cairo_restore(cr);
        }
        place(p, box);
        boxed_label(cr, F_NOTE, e->label, box, VIOLATION);
    }
}

/* ---- legend ----------------------------------------------------------------------------- */

#define LEG_SAMPLE 20.0
#define LEG_PAD 4.0

static int legend_entries(const cu_chart *c)
{
    int n = 0;
    for (size_t i = 0; i < c->ns; i++)
        n += c->s[i].label && *c->s[i].label;
    return n;
}

static void legend_sample(cairo_t *cr, const series *s, double x, double y)
{
    cu_rgb col = cu_palette(s->st.colour);
    if (!s->st.no_line) {
        cairo_save(cr);
        cairo_new_path(cr);
        cairo_move_to(cr, x, y);
        cairo_line_to(cr, x + LEG_SAMPLE, y);
        set_rgb(cr, col);
        cairo_set_line_width(cr, series_width(s));
        cairo_set_line_cap(cr, s->st.dash % CU_DASH_N == 2 ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
        set_dash(cr, s->st.dash);
        cairo_stroke(cr);
        cairo_restore(cr);
    }
    if (s->st.marker != CU_MARKER_NONE)
        draw_marker(cr, s->st.marker, x + LEG_SAMPLE / 2, y, col);
}

/* Size of the stacked (inside) legend. */
static void legend_box_size(cairo_t *cr, const cu_chart *c, double *w, double *h)
{
    double mw = 0, th = 0;
    int n = 0;
    for (size_t i = 0; i < c->ns; i++) {
        if (!c->s[i].label || !*c->s[i].label)
            continue;
        double tw, hh;
        text_size(cr, F_LEGEND, c->s[i].label, &tw, &hh);
        mw = fmax(mw, tw);
        th = fmax(th, hh);
        n++;
    }
    *w = 2 * LEG_PAD + LEG_SAMPLE + 4 + mw;
    *h = 2 * LEG_PAD + n * (th + 1.0) - 1.0;
}

static void draw_legend_box(cairo_t *cr, const cu_chart *c, rect box)
{
    cairo_save(cr);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.92);
    cairo_rectangle(cr, box.x, box.y, box.w, box.h);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.70, 0.70, 0.70);
    cairo_set_line_width(cr, 0.4);
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_stroke(cr);
    double y = box.y + LEG_PAD;
    for (size_t i = 0; i < c->ns; i++) {
        if (!c->s[i].label || !*c->s[i].label)
            continue;
        double tw, th;
        text_size(cr, F_LEGEND, c->s[i].label, &tw, &th);
        legend_sample(cr, &c->s[i], box.x + LEG_PAD, y + th / 2);
        draw_text(cr, F_LEGEND, c->s[i].label, box.x + LEG_PAD + LEG_SAMPLE + 4, y, 0, 0, INK);
        y += th + 1.0;
    }
    cairo_restore(cr);
}

/* Below the plot: entries side by side, wrapped to the width; a label wider than the width
 * itself wraps onto lines of its own (at spaces, textbreak.h), so a narrow chart's legend stays
 * inside the chart instead of running into its neighbour.  Returns the height needed and draws
 * when draw != 0. */
static double legend_below(cairo_t *cr, const cu_chart *c, double x, double y, double width, int draw)
{
    double cx = x, cy = y, rowh = 0;
    double avail = fmax(width - LEG_SAMPLE - 4, 20);
    for (size_t i = 0; i < c->ns; i++) {
        if (!c->s[i].label || !*c->s[i].label)
            continue;
        PangoLayout *l = text_layout(cr, F_LEGEND, c->s[i].label);
        double tw, th, line_h;
        layout_size(l, &tw, &line_h);
        if (tw > avail) {
            pango_layout_set_width(l, (int)(avail * PANGO_SCALE));
            pango_layout_set_wrap(l, PANGO_WRAP_WORD);
            cu_layout_keep_words(l);
            layout_size(l, &tw, NULL);
        }
        layout_size(l, NULL, &th);
        double ew = LEG_SAMPLE + 4 + tw;
        if (cx > x && cx + ew > x + width) {
            cx = x;
            cy += rowh + 2;
            rowh = 0;
        }
        if (draw) {
            legend_sample(cr, &c->s[i], cx, cy + line_h / 2);
            set_rgb(cr, INK);
            cairo_move_to(cr, cx + LEG_SAMPLE + 4, cy);
            pango_cairo_show_layout(cr, l);
        }
        g_object_unref(l);
        rowh = fmax(rowh, th);
        cx += ew + 12;
    }
    return cy + rowh - y;
}

/* How much a legend box at r would hide: data lines sampled every 2 pt, reference lines,
 * labels (weighted heavily). */
static double legend_cost(const frame *f, const cu_chart *c, const placed *p, rect r)
{
    double cost = 0;
    rect clip = {f->px, f->py, f->pw, f->ph};
    for (size_t i = 0; i < c->ns; i++) {
        const series *s = &c->s[i];
        for (size_t k = 0; k + 1 < s->n || (s->n == 1 && k == 0); k++) {
            size_t k1 = s->n == 1 ? 0 : k + 1;
            if (!axis_value_ok(f, 0, s->x[k]) || !axis_value_ok(f, 1, s->y[k]) ||
                !axis_value_ok(f, 0, s->x[k1]) || !axis_value_ok(f, 1, s->y[k1]))
                continue;
            double x0 = dev_x(f, s->x[k]), y0 = dev_y(f, s->y[k]), x1 = dev_x(f, s->x[k1]), y1 = dev_y(f, s->y[k1]);
            if (!clip_segment(clip, &x0, &y0, &x1, &y1))
                continue;
            double len = hypot(x1 - x0, y1 - y0);
            int m = (int)fmin(len / 2.0, 2000.0) + 1;
            for (int j = 0; j <= m; j++) {
                double u = (double)j / m, px = x0 + u * (x1 - x0), py = y0 + u * (y1 - y0);
                if (px >= r.x && px <= r.x + r.w && py >= r.y && py <= r.y + r.h)
                    cost += 1;
            }
            if (s->n == 1)
                break;
        }
    }
    for (size_t i = 0; i < c->nr; i++) {
        const refline *rl = &c->r[i];
        if (!axis_value_ok(f, rl->vertical ? 0 : 1, rl->v))
            continue;
        double d = rl->vertical ? dev_x(f, rl->v) : dev_y(f, rl->v);
        if (rl->vertical ? (d >= r.x && d <= r.x + r.w) : (d >= r.y && d <= r.y + r.h))
            cost += 10;
    }
    for (int i = 0; i < p->n; i++)
        if (rect_overlap(p->r[i], r))
            cost += 1000;
    return cost;
}

/* ---- heat map --------------------------------------------------------------------------- */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

typedef struct {
    double lo, hi;       /* colour range */
    double *levels;      /* steps: the distinct finite values, ascending */
    int nlev;            /* 0: continuous colouring */
    int any_nan;
    int decimals;        /* for value labels */
    cu_ticks zt;         /* colour-bar ticks (continuous) */
} zscale;

/* Decimals that print every value exactly (to 1e-6 of the last digit), at most 4. */
static int exact_decimals(const double *v, size_t n)
{
    for (int d = 0; d <= 4; d++) {
        double s = pow(10.0, d);
        int ok = 1;
        for (size_t i = 0; i < n && ok; i++) {
            if (!isfinite(v[i]))
                continue;
            double q = v[i] * s;
            ok = fabs(q - round(q)) <= 1e-6 * fmax(1.0, fabs(q));
        }
        if (ok)
            return d;
    }
    return 4;
}

static void zscale_free(zscale *z) { free(z->levels); }

static int zscale_make(const cu_chart *c, int bar_ticks, zscale *z)
{
    memset(z, 0, sizeof *z);
    size_t n = c->nx * c->ny;
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(c->mz[i])) {
            z->any_nan = 1;
            continue;
        }
        lo = fmin(lo, c->mz[i]);
        hi = fmax(hi, c->mz[i]);
    }
    if (c->zfixed) {
        lo = c->zlo;
        hi = c->zhi;
    } else if (!(lo <= hi)) {
        lo = 0;
        hi = 1;
    }
    cu_ticks_inside(lo, hi, bar_ticks, &z->zt, NULL);
    z->lo = z->zt.lo;
    z->hi = z->zt.hi;
    if (c->steps) {
        double *v = malloc((n ? n : 1) * sizeof *v);
        if (!v)
            return 0;
        size_t m = 0;
        for (size_t i = 0; i < n; i++)
            if (isfinite(c->mz[i]))
                v[m++] = c->mz[i];
        qsort(v, m, sizeof *v, cmp_double);
        size_t u = 0;
        for (size_t i = 0; i < m; i++)
            if (u == 0 || v[i] != v[u - 1])
                v[u++] = v[i];
        if (u >= 1 && u <= 16) {
            z->levels = v;
            z->nlev = (int)u;
        } else {
            free(v);
        }
    }
    if (c->decimals >= 0)
        z->decimals = c->decimals;
    else if (z->nlev)
        z->decimals = exact_decimals(z->levels, (size_t)z->nlev);
    else
        z->decimals = z->zt.decimals + 1;
    return 1;
}

static int level_index(const zscale *z, double v)
{
    int a = 0, b = z->nlev - 1;
    while (a < b) {
        int m = (a + b) / 2;
        if (z->levels[m] < v)
            a = m + 1;
        else
            b = m;
    }
    return a;
}

static cu_rgb z_colour(const zscale *z, double v)
{
    if (z->nlev)
        return cu_viridis(z->nlev == 1 ? 0.5 : (double)level_index(z, v) / (z->nlev - 1));
    return cu_viridis((v - z->lo) / (z->hi - z->lo));
}

static void z_text(const zscale *z, double v, char *buf, size_t size)
{
    snprintf(buf, size, "%.*f", z->decimals, v);
    if (strcmp(buf, "-0") == 0 || (buf[0] == '-' && strspn(buf + 1, "0.") == strlen(buf + 1)))
        memmove(buf, buf + 1, strlen(buf));
}

static cu_rgb text_on(cu_rgb bg) { return cu_luminance(bg) > 0.45 ? INK : (cu_rgb){1, 1, 1}; }

static void hatch(cairo_t *cr, double x0, double y0, double x1, double y1)
{
    cairo_save(cr);
    cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
    cairo_clip_preserve(cr);
    cairo_set_source_rgb(cr, 0.93, 0.93, 0.93);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.62, 0.62, 0.62);
    cairo_set_line_width(cr, 0.4);
    for (double s = x0 - (y1 - y0); s < x1; s += 3.5) {
        cairo_move_to(cr, s, y1);
        cairo_line_to(cr, s + (y1 - y0), y0);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
}

/* index of the cell holding device coordinate d, edges ascending in ed[0..n]; -1 outside */
static int find_cell(const double *ed, size_t n, double d)
{
    if (d < ed[0] || d > ed[n])
        return -1;
    size_t a = 0, b = n;
    while (b - a > 1) {
        size_t m = (a + b) / 2;
        if (ed[m] <= d)
            a = m;
        else
            b = m;
    }
    return (int)a;
}

static void draw_heatmap(cairo_t *cr, const frame *f, const cu_chart *c, const zscale *z)
{
    size_t nx = c->nx, ny = c->ny;
    double *ex = malloc((nx + 1) * sizeof *ex), *ey = malloc((ny + 1) * sizeof *ey);
    int *comp = NULL;
    if (!ex || !ey || !cell_edges(c, 0, f->log[0], ex) || !cell_edges(c, 1, f->log[1], ey))
        goto done;
    /* edges to device; y edges then descend, so flip to keep them ascending for lookups */
    for (size_t i = 0; i <= nx; i++)
        ex[i] = ux_dev(f, ex[i]);
    for (size_t j = 0; j <= ny; j++)
        ey[j] = uy_dev(f, ey[j]);
    cairo_save(cr);
    cairo_rectangle(cr, f->px, f->py, f->pw, f->ph);
    cairo_clip(cr);
    for (size_t j = 0; j < ny; j++) {
        for (size_t i = 0; i < nx; i++) {
            double v = c->mz[j * nx + i];
            double x0 = ex[i], x1 = ex[i + 1], y0 = ey[j + 1], y1 = ey[j];
            if (!isfinite(v)) {
                hatch(cr, x0, y0, x1, y1);
                continue;
            }
            /* each cell reaches 1 pt into its right and upper neighbours, which are painted
             * later: their crisp edge then lies on this colour, never on the white paper, so
             * no hairline seams show between abutting cells (on screen or in the PNG) */
            cairo_rectangle(cr, x0, y0 - 1.0, x1 - x0 + 1.0, y1 - y0 + 1.0);
            set_rgb(cr, z_colour(z, v));
            cairo_fill(cr);
        }
    }
    char buf[64];
    if (z->nlev) {
        /* boundaries between areas of different value: white under black, visible on any colour */
        cairo_new_path(cr);
        for (size_t j = 0; j < ny; j++)
            for (size_t i = 0; i < nx; i++) {
                double v = c->mz[j * nx + i];
                if (i + 1 < nx) {
                    double w = c->mz[j * nx + i + 1];
                    if (isfinite(v) != isfinite(w) || (isfinite(v) && v != w)) {
                        cairo_move_to(cr, ex[i + 1], ey[j]);
                        cairo_line_to(cr, ex[i + 1], ey[j + 1]);
                    }
                }
                if (j + 1 < ny) {
                    double w = c->mz[(j + 1) * nx + i];
                    if (isfinite(v) != isfinite(w) || (isfinite(v) && v != w)) {
                        cairo_move_to(cr, ex[i], ey[j + 1]);
                        cairo_line_to(cr, ex[i + 1], ey[j + 1]);
                    }
                }
            }
        cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_set_line_width(cr, 2.0);
        cairo_stroke_preserve(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 0.8);
        cairo_stroke(cr);

        /* one value label per connected area, at the cell nearest the area's centroid, when
         * the text fits inside the area */
        comp = malloc(nx * ny * sizeof *comp);
        int *queue = malloc(nx * ny * sizeof *queue);
        if (comp && queue) {
            for (size_t k = 0; k < nx * ny; k++)
                comp[k] = -1;
            int ncomp = 0, labels = 0;
            for (size_t start = 0; start < nx * ny && labels < 60; start++) {
                if (comp[start] >= 0 || !isfinite(c->mz[start]))
                    continue;
                double v = c->mz[start];
                int qa = 0, qb = 0;
                queue[qb++] = (int)start;
                comp[start] = ncomp;
                double sx = 0, sy = 0;
                while (qa < qb) {
                    int k = queue[qa++];
                    size_t i = (size_t)k % nx, j = (size_t)k / nx;
                    sx += 0.5 * (ex[i] + ex[i + 1]);
                    sy += 0.5 * (ey[j] + ey[j + 1]);
                    int nb[4] = {i > 0 ? k - 1 : -1, i + 1 < nx ? k + 1 : -1, j > 0 ? k - (int)nx : -1,
                                 j + 1 < ny ? k + (int)nx : -1};
                    for (int q = 0; q < 4; q++)
                        if (nb[q] >= 0 && comp[nb[q]] < 0 && c->mz[nb[q]] == v) {
                            comp[nb[q]] = ncomp;
                            queue[qb++] = nb[q];
                        }
                }
                sx /= qb;
                sy /= qb;
                int best = queue[0];
                double bd = INFINITY;
                for (int q = 0; q < qb; q++) {
                    size_t i = (size_t)queue[q] % nx, j = (size_t)queue[q] / nx;
                    double d = hypot(0.5 * (ex[i] + ex[i + 1]) - sx, 0.5 * (ey[j] + ey[j + 1]) - sy);
                    if (d < bd) {
                        bd = d;
                        best = queue[q];
                    }
                }
                size_t bi = (size_t)best % nx, bj = (size_t)best / nx;
                double cx = 0.5 * (ex[bi] + ex[bi + 1]), cy = 0.5 * (ey[bj] + ey[bj + 1]);
                z_text(z, v, buf, sizeof buf);
                double w, h;
                text_size(cr, F_AREA, buf, &w, &h);
                /* the y edges descend in device space: look the corners up on the flipped axis */
                int fits = 1;
                for (int corner = 0; corner < 4 && fits; corner++) {
                    double qx = cx + (corner & 1 ? w / 2 + 1 : -w / 2 - 1);
                    double qy = cy + (corner & 2 ? h / 2 : -h / 2);
                    int ci = find_cell(ex, nx, qx);
                    int cj = -1;
                    for (size_t j = 0; j < ny; j++)
                        if (qy <= ey[j] && qy >= ey[j + 1])
                            cj = (int)j;
                    fits = ci >= 0 && cj >= 0 && comp[(size_t)cj * nx + (size_t)ci] == ncomp;
                }
                if (fits) {
                    draw_text(cr, F_AREA, buf, cx, cy, 0.5, 0.5, text_on(z_colour(z, v)));
                    labels++;
                }
                ncomp++;
            }
        }
        free(queue);
    } else if (c->cell_labels) {
        for (size_t j = 0; j < ny; j++)
            for (size_t i = 0; i < nx; i++) {
                double v = c->mz[j * nx + i];
                if (!isfinite(v))
                    continue;
                z_text(z, v, buf, sizeof buf);
                double w, h;
                text_size(cr, F_NOTE, buf, &w, &h);
                if (w + 2 > ex[i + 1] - ex[i] || h > ey[j] - ey[j + 1])
                    continue;
                draw_text(cr, F_NOTE, buf, 0.5 * (ex[i] + ex[i + 1]), 0.5 * (ey[j] + ey[j + 1]), 0.5, 0.5,
                          text_on(z_colour(z, v)));
            }
    }
    cairo_restore(cr);
done:
    free(ex);
    free(ey);
    free(comp);
}

#define CB_GAP 10.0
#define CB_WIDTH 9.0
#define NODATA_H 16.0

/* Width of the colour bar with its labels and title. */
static double colourbar_width(cairo_t *cr, const cu_chart *c, const zscale *z)
{
    double lw = 0, h;
    char buf[96];
    if (z->nlev) {
        for (int k = 0; k < z->nlev; k++) {
            double w;
            z_text(z, z->levels[k], buf, sizeof buf);
            text_size(cr, F_TICK, buf, &w, &h);
            lw = fmax(lw, w);
        }
    } else {
        for (int i = 0; i < z->zt.n; i++) {
            double w;
            cu_ticks_label(&z->zt, i, buf, sizeof buf);
            text_size(cr, F_TICK, buf, &w, &h);
            lw = fmax(lw, w);
        }
    }
    if (z->any_nan) {
        double w;
        text_size(cr, F_TICK, "no data", &w, &h);
        lw = fmax(lw, w);
    }
    char title[256];
    axis_label(c->ztitle, c->zunit, title, sizeof title);
    double th = 0;
    if (*title)
        text_size(cr, F_AXIS, title, NULL, &th);
    return CB_GAP + CB_WIDTH + 2.5 + 2 + lw + (*title ? 5 + th : 0) + 2;
}

static void draw_colourbar(cairo_t *cr, const frame *f, const cu_chart *c, const zscale *z, double right)
{
    double x = f->px + f->pw + CB_GAP;
    double top = f->py, bottom = f->py + f->ph - (z->any_nan ? NODATA_H + 4 : 0);
    double lx = x + CB_WIDTH + 2.5 + 2, lw = 0;
    char buf[96];
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    if (z->nlev) {
        double sh = fmin((bottom - top) / z->nlev, 18.0);
        for (int k = 0; k < z->nlev; k++) {
            int lev = z->nlev - 1 - k; /* highest level on top */
            double y = top + k * sh;
            cairo_rectangle(cr, x, y, CB_WIDTH, sh);
            set_rgb(cr, z_colour(z, z->levels[lev]));
            cairo_fill_preserve(cr);
            set_rgb(cr, FRAME);
            cairo_set_line_width(cr, 0.4);
            cairo_stroke(cr);
            z_text(z, z->levels[lev], buf, sizeof buf);
            double w;
            text_size(cr, F_TICK, buf, &w, NULL);
            lw = fmax(lw, w);
            draw_text(cr, F_TICK, buf, lx, y + sh / 2, 0, 0.5, INK);
        }
        bottom = top + z->nlev * sh;
    } else {
        cairo_pattern_t *g = cairo_pattern_create_linear(0, bottom, 0, top);
        for (int k = 0; k < 33; k++) {
            cu_rgb col = cu_viridis(VIRIDIS[k][0] / 255.0);
            cairo_pattern_add_color_stop_rgb(g, VIRIDIS[k][0] / 255.0, col.r, col.g, col.b);
        }
        cairo_rectangle(cr, x, top, CB_WIDTH, bottom - top);
        cairo_set_source(cr, g);
        cairo_fill(cr);
        cairo_pattern_destroy(g);
        cairo_rectangle(cr, x, top, CB_WIDTH, bottom - top);
        set_rgb(cr, FRAME);
        cairo_set_line_width(cr, 0.5);
        cairo_stroke(cr);
        for (int i = 0; i < z->zt.n; i++) {
            double y = bottom - (z->zt.v[i] - z->lo) / (z->hi - z->lo) * (bottom - top);
            cairo_move_to(cr, x + CB_WIDTH, y);
            cairo_line_to(cr, x + CB_WIDTH + 2.5, y);
            set_rgb(cr, FRAME);
            cairo_set_line_width(cr, 0.5);
            cairo_stroke(cr);
            cu_ticks_label(&z->zt, i, buf, sizeof buf);
            double w;
            text_size(cr, F_TICK, buf, &w, NULL);
            lw = fmax(lw, w);
            draw_text(cr, F_TICK, buf, lx, y, 0, 0.5, INK);
        }
    }
    if (z->any_nan) {
        double y = f->py + f->ph - NODATA_H;
        hatch(cr, x, y, x + CB_WIDTH, y + NODATA_H);
        cairo_rectangle(cr, x, y, CB_WIDTH, NODATA_H);
        set_rgb(cr, FRAME);
        cairo_set_line_width(cr, 0.4);
        cairo_stroke(cr);
        double w;
        text_size(cr, F_TICK, "no data", &w, NULL);
        lw = fmax(lw, w);
        draw_text(cr, F_TICK, "no data", lx, y + NODATA_H / 2, 0, 0.5, INK);
    }
    char title[256];
    axis_label(c->ztitle, c->zunit, title, sizeof title);
    if (*title) {
        double th;
        text_size(cr, F_AXIS, title, NULL, &th);
        double tx = fmin(lx + lw + 5 + th / 2, right - th / 2);
        draw_text_up(cr, F_AXIS, title, tx, 0.5 * (top + bottom), INK);
    }
    cairo_restore(cr);
}

/* ---- layout and the whole chart --------------------------------------------------------- */

static int clampi(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }

static double max_label_width(cairo_t *cr, const cu_ticks *t, double *height)
{
    double mw = 0, mh = 0;
    char buf[96];
    for (int i = 0; i < t->n; i++) {
        if (!t->label[i])
            continue;
        cu_ticks_label_pretty(t, i, buf, sizeof buf);
        double w, h;
        text_size(cr, F_TICK, buf, &w, &h);
        mw = fmax(mw, w);
        mh = fmax(mh, h);
    }
    if (height)
        *height = mh;
    return mw;
}

/* Plot area and ticks for the rectangle, with the legend below the plot or not. */
static void layout(cairo_t *cr, const cu_chart *c, const zscale *z, double x, double y, double w, double h,
                   int legend_below_plot, frame *f, cu_ticks *tx, cu_ticks *ty, cu_ticks *t2, double *legend_y)
{
    char xt[256], yt[256];
    axis_label(c->ax[0].title, c->ax[0].unit, xt, sizeof xt);
    axis_label(c->ax[1].title, c->ax[1].unit, yt, sizeof yt);
    double title_h = 0, xt_h = 0, yt_h = 0;
    if (c->title && *c->title)
        text_size(cr, F_TITLE, c->title, NULL, &title_h);
    if (*xt)
        text_size(cr, F_AXIS, xt, NULL, &xt_h);
    if (*yt)
        text_size(cr, F_AXIS, yt, NULL, &yt_h);
    double right = z ? colourbar_width(cr, c, z) : 0;

    double top = title_h > 0 ? title_h + 6 : 5;
    double ph_guess = fmax(h - top - 40, 20);
    axis_ticks(c, 1, clampi((int)(ph_guess / 28.0), 5, 10), ty);
    double tick_h;
    double ylw = max_label_width(cr, ty, &tick_h);
    double left = (yt_h > 0 ? yt_h + 4 : 0) + ylw + 2 + TICK_LEN + 1;
    /* the second scale: nice ticks inside the left axis' range times the scale, so both read
     * the same curve; its labels and title take the room right of the plot */
    t2->n = 0;
    if (c->y2_scale > 0 && !c->ax[1].log && !z &&
        cu_ticks_inside(ty->lo * c->y2_scale, ty->hi * c->y2_scale, ty->n, t2, NULL) == CU_OK) {
        char y2t[256];
        axis_label(c->y2title, c->y2unit, y2t, sizeof y2t);
        double y2t_h = 0;
        if (*y2t)
            text_size(cr, F_AXIS, y2t, NULL, &y2t_h);
        right = TICK_LEN + 2 + max_label_width(cr, t2, NULL) + (y2t_h > 0 ? 4 + y2t_h : 0) + 1;
    } else {
        t2->n = 0; /* a failed cu_ticks_inside may have left ticks */
    }
    double pw_guess = fmax(w - left - right - 8, 20);
    axis_ticks(c, 0, clampi((int)(pw_guess / 55.0), 4, 10), tx);
    double xlh;
    max_label_width(cr, tx, &xlh);
    if (xlh == 0)
        xlh = tick_h;
    /* room for half of the last x label past the plot's right edge */
    double right_pad = 4;
    if (!z && t2->n == 0 && tx->n > 0 && tx->label[tx->n - 1]) {
        char buf[96];
        cu_ticks_label_pretty(tx, tx->n - 1, buf, sizeof buf);
        double lw;
        text_size(cr, F_TICK, buf, &lw, NULL);
        right_pad = fmax(right_pad, lw / 2 + 1);
    }
    double bottom = TICK_LEN + 1.5 + xlh + (xt_h > 0 ? 3 + xt_h : 0) + 2;
    double leg_h = 0;
    if (legend_below_plot)
        leg_h = legend_below(cr, c, x + left, 0, fmax(w - left - right - right_pad, 20), 0) + 6;
    f->px = x + left;
    f->py = y + top;
    f->pw = fmax(w - left - fmax(right, right_pad), 10);
    f->ph = fmax(h - top - bottom - leg_h, 10);
    *legend_y = f->py + f->ph + bottom + 4;
    for (int a = 0; a < 2; a++) {
        const cu_ticks *t = a == 0 ? tx : ty;
        f->log[a] = t->log;
        f->u0[a] = to_axis(t->log, t->lo);
        f->u1[a] = to_axis(t->log, t->hi);
        if (!(f->u1[a] > f->u0[a]))
            f->u1[a] = f->u0[a] + 1;
    }
}

static void draw_chart(const cu_chart *c, cairo_t *cr, double x, double y, double w, double h, cu_chart_geometry *g)
{
    cairo_save(cr);
    cairo_new_path(cr);
    zscale zs, *z = NULL;
    if (c->has_map) {
        if (zscale_make(c, clampi((int)(h / 34.0), 3, 8), &zs))
            z = &zs;
    }
    int nleg = legend_entries(c);
    frame f;
    cu_ticks tx, ty, t2;
    double legend_y;
    int below = nleg > 0 && c->legend == CU_LEGEND_BELOW;
    layout(cr, c, z, x, y, w, h, below, &f, &tx, &ty, &t2, &legend_y);

    /* inside legend: the cheapest corner; when every corner hides data, move it below */
    rect legend_rect = {0, 0, 0, 0};
    int inside = 0;
    placed p = {.n = 0};
    if (nleg > 0 && c->legend == CU_LEGEND_AUTO) {
        double lw, lh;
        legend_box_size(cr, c, &lw, &lh);
        rect cand[4] = {{f.px + f.pw - 5 - lw, f.py + 5, lw, lh},
                        {f.px + 5, f.py + 5, lw, lh},
                        {f.px + f.pw - 5 - lw, f.py + f.ph - 5 - lh, lw, lh},
                        {f.px + 5, f.py + f.ph - 5 - lh, lw, lh}};
        double best = INFINITY;
        for (int k = 0; k < 4; k++) {
            double cost = legend_cost(&f, c, &p, cand[k]);
            if (lw > f.pw * 0.6 || lh > f.ph * 0.6)
                cost = INFINITY;
            if (cost < best) {
                best = cost;
                legend_rect = cand[k];
            }
        }
        if (best == 0) {
            inside = 1;
            place(&p, legend_rect); /* on-plot labels keep clear of the legend */
            p.legend = 1;
        } else {
            below = 1;
            layout(cr, c, z, x, y, w, h, 1, &f, &tx, &ty, &t2, &legend_y);
        }
    }

    if (z)
        draw_heatmap(cr, &f, c, z);
    fill_spans(cr, &f, c);
    fill_exceedances(cr, &f, c);
    if (!z)
        draw_grid(cr, &f, &tx, &ty);
    cairo_save(cr);
    cairo_rectangle(cr, f.px, f.py, f.pw, f.ph);
    cairo_clip(cr);
    for (size_t i = 0; i < c->ns; i++)
        draw_series(cr, &f, &c->s[i], (int)i);
    cairo_restore(cr);
    draw_axes(cr, &f, &tx, &ty);
    if (t2.n > 0)
        draw_axis_y2(cr, &f, c, &t2, x + w, y, y + h);
    draw_exceed_labels(cr, &f, c, &p); /* first: the violation's label gets the best free place */
    draw_annotations(cr, &f, c, &p);
    draw_refs(cr, &f, c, &p);
    draw_span_labels(cr, &f, c, &p);

    char buf[256];
    axis_label(c->ax[0].title, c->ax[0].unit, buf, sizeof buf);
    if (*buf) {
        double xlh;
        max_label_width(cr, &tx, &xlh);
        draw_text(cr, F_AXIS, buf, f.px + f.pw / 2, f.py + f.ph + TICK_LEN + 1.5 + xlh + 3, 0.5, 0, INK);
    }
    axis_label(c->ax[1].title, c->ax[1].unit, buf, sizeof buf);
    if (*buf) {
        double th;
        text_size(cr, F_AXIS, buf, NULL, &th);
        draw_axis_title_up(cr, buf, x + th / 2, f.py + f.ph / 2, y, y + h);
    }
    if (c->title && *c->title) {
        /* a title too long for the chart ends in an ellipsis rather than running off it */
        PangoLayout *l = text_layout(cr, F_TITLE, c->title);
        pango_layout_set_width(l, (int)(fmax(x + w - f.px, 10.0) * PANGO_SCALE));
        pango_layout_set_ellipsize(l, PANGO_ELLIPSIZE_END);
        set_rgb(cr, INK);
        cairo_move_to(cr, f.px, y);
        pango_cairo_show_layout(cr, l);
        g_object_unref(l);
    }
    if (z)
        draw_colourbar(cr, &f, c, z, x + w);
    if (inside)
        draw_legend_box(cr, c, legend_rect);
    else if (below)
        legend_below(cr, c, f.px, legend_y, f.pw, 1);
    if (z)
        zscale_free(z);
    cairo_restore(cr);
    if (g) {
        memset(g, 0, sizeof *g);
        g->plot = (cu_chart_box){f.px, f.py, f.pw, f.ph};
        g->x_lo = f.log[0] ? pow(10.0, f.u0[0]) : f.u0[0];
        g->x_hi = f.log[0] ? pow(10.0, f.u1[0]) : f.u1[0];
        g->y_lo = f.log[1] ? pow(10.0, f.u0[1]) : f.u0[1];
        g->y_hi = f.log[1] ? pow(10.0, f.u1[1]) : f.u1[1];
        for (int k = p.legend; k < p.n && g->n_labels < CU_CHART_MAX_LABELS; k++)
            g->label[g->n_labels++] = (cu_chart_box){p.r[k].x, p.r[k].y, p.r[k].w, p.r[k].h};
        for (size_t i = 0; i < c->nex; i++) {
            double win[CU_CHART_MAX_WINDOWS][2];
            size_t nw = above_windows(&c->ex_[i], win, CU_CHART_MAX_WINDOWS);
            for (size_t k = 0; k < nw && k < CU_CHART_MAX_WINDOWS && g->n_windows < CU_CHART_MAX_WINDOWS; k++) {
                g->window[g->n_windows][0] = win[k][0];
                g->window[g->n_windows++][1] = win[k][1];
            }
        }
    }
}

void cu_chart_draw(const cu_chart *c, cairo_t *cr, double x, double y, double w, double h)
{
    draw_chart(c, cr, x, y, w, h, NULL);
}

void cu_chart_measure(const cu_chart *c, cairo_t *cr, double x, double y, double w, double h, cu_chart_geometry *g)
{
    /* drawn into a group that is thrown away: the layout (text metrics of cr's surface) without
     * a mark on it */
    cairo_push_group(cr);
    draw_chart(c, cr, x, y, w, h, g);
    cairo_pattern_destroy(cairo_pop_group(cr));
}

void cu_chart_draw_cb(cairo_t *cr, double x, double y, double w, double h, void *chart)
{
    cu_chart_draw((const cu_chart *)chart, cr, x, y, w, h);
}

/* ---- tables ----------------------------------------------------------------------------- */

#define CELL_PAD_X 4.0
#define CELL_PAD_Y 2.6
/* cu_table_compact: what a dense table of one line per row can spare */
#define CELL_PAD_X_COMPACT 3.0
#define CELL_PAD_Y_COMPACT 1.9

typedef struct {
    char *text;
    int has_fill, bold;
    cu_rgb fill;
} cell;

struct cu_table {
    int ncols;
    char **head;
    double *weight;
    cu_align *align;
    int *mono;
    cell *cells; /* nrows * ncols */
    int nrows, cap;
    double font_pt;
    double pad_x, pad_y;
};

cu_table *cu_table_new(int ncols)
{
    if (ncols < 1)
        return NULL;
    cu_table *t = calloc(1, sizeof *t);
    if (!t)
        return NULL;
    t->ncols = ncols;
    t->head = calloc((size_t)ncols, sizeof *t->head);
    t->weight = malloc((size_t)ncols * sizeof *t->weight);
    t->align = calloc((size_t)ncols, sizeof *t->align);
    t->mono = calloc((size_t)ncols, sizeof *t->mono);
    t->font_pt = 8.5;
    t->pad_x = CELL_PAD_X;
    t->pad_y = CELL_PAD_Y;
    if (!t->head || !t->weight || !t->align || !t->mono) {
        cu_table_free(t);
        return NULL;
    }
    for (int i = 0; i < ncols; i++)
        t->weight[i] = 1.0;
    return t;
}

void cu_table_free(cu_table *t)
{
    if (!t)
        return;
    if (t->head)
        for (int i = 0; i < t->ncols; i++)
            free(t->head[i]);
    for (int k = 0; k < t->nrows * t->ncols; k++)
        free(t->cells[k].text);
    free(t->cells);
    free(t->head);
    free(t->weight);
    free(t->align);
    free(t->mono);
    free(t);
}

cu_status cu_table_column(cu_table *t, int col, const char *header, double weight, cu_align align, int mono,
                          cu_error *err)
{
    if (col < 0 || col >= t->ncols)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "table has no column %d", col);
    if (!(weight > 0.0) || !isfinite(weight))
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "column %d: width weight %g must be positive", col,
                            weight);
    char *h;
    if (!dup_text(header, &h))
        return nomem(err);
    free(t->head[col]);
    t->head[col] = h;
    t->weight[col] = weight;
    t->align[col] = align;
    t->mono[col] = mono != 0;
    return CU_OK;
}

void cu_table_compact(cu_table *t, int compact)
{
    t->pad_x = compact ? CELL_PAD_X_COMPACT : CELL_PAD_X;
    t->pad_y = compact ? CELL_PAD_Y_COMPACT : CELL_PAD_Y;
}

void cu_table_font_size(cu_table *t, double pt)
{
    if (pt > 2.0 && pt < 40.0)
        t->font_pt = pt;
}

int cu_table_add_row(cu_table *t)
{
    if (t->nrows == t->cap) {
        int nc = t->cap ? 2 * t->cap : 16;
        cell *q = realloc(t->cells, (size_t)nc * (size_t)t->ncols * sizeof *q);
        if (!q)
            return -1;
        t->cells = q;
        t->cap = nc;
    }
    memset(t->cells + (size_t)t->nrows * (size_t)t->ncols, 0, (size_t)t->ncols * sizeof *t->cells);
    return t->nrows++;
}

int cu_table_rows(const cu_table *t) { return t->nrows; }

static cell *table_cell(cu_table *t, int row, int col, cu_error *err)
{
    if (row < 0 || row >= t->nrows || col < 0 || col >= t->ncols) {
        cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "table has no cell (%d, %d)", row, col);
        return NULL;
    }
    return &t->cells[(size_t)row * (size_t)t->ncols + (size_t)col];
}

cu_status cu_table_set(cu_table *t, int row, int col, const char *text, cu_error *err)
{
    cell *c = table_cell(t, row, col, err);
    if (!c)
        return CU_EINPUT;
    char *s;
    if (!dup_text(text, &s))
        return nomem(err);
    free(c->text);
    c->text = s;
    return CU_OK;
}

cu_status cu_table_setf(cu_table *t, int row, int col, cu_error *err, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    return cu_table_set(t, row, col, buf, err);
}

cu_status cu_table_fill(cu_table *t, int row, int col, cu_rgb bg, cu_error *err)
{
    cell *c = table_cell(t, row, col, err);
    if (!c)
        return CU_EINPUT;
    if (!c->text || !*c->text)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL,
                            "cell (%d, %d) is coloured but has no text: colour must not be the only signal", row,
                            col);
    c->has_fill = 1;
    c->fill = bg;
    return CU_OK;
}

cu_status cu_table_bold(cu_table *t, int row, int col, int bold, cu_error *err)
{
    cell *c = table_cell(t, row, col, err);
    if (!c)
        return CU_EINPUT;
    c->bold = bold != 0;
    return CU_OK;
}

cu_status cu_table_verdict(cu_table *t, int row, int col, const char *word, cu_error *err)
{
    cu_status st = cu_table_set(t, row, col, word, err);
    if (st)
        return st;
    st = cu_table_fill(t, row, col, cu_verdict_tint(word), err);
    if (st)
        return st;
    return cu_table_bold(t, row, col, 1, err);
}

static double col_x(const cu_table *t, double w, int col)
{
    double sum = 0, before = 0;
    for (int i = 0; i < t->ncols; i++) {
        sum += t->weight[i];
        if (i < col)
            before += t->weight[i];
    }
    return w * before / sum;
}

#define MIN_CELL_PT 6.0

void cu_layout_keep_words(PangoLayout *l)
{
    const char *text = pango_layout_get_text(l);
    size_t len = strlen(text), pos = 0, a, b;
    PangoAttrList *old = pango_layout_get_attributes(l);
    PangoAttrList *list = old ? pango_attr_list_copy(old) : pango_attr_list_new();
    while (cu_text_next_word(text, len, &pos, &a, &b)) {
        PangoAttribute *at = pango_attr_allow_breaks_new(FALSE);
        at->start_index = (guint)a;
        at->end_index = (guint)b;
        pango_attr_list_change(list, at);
    }
    pango_layout_set_attributes(l, list);
    pango_attr_list_unref(list);
}

/* Width of the widest word of text (textbreak.h: what lies between spaces) in font f. */
static double widest_word(cairo_t *cr, font f, const char *text)
{
    double widest = 0.0;
    char word[256];
    size_t len = strlen(text), pos = 0, a, b;
    while (cu_text_next_word(text, len, &pos, &a, &b)) {
        size_t k = b - a < sizeof word ? b - a : sizeof word - 1;
        memcpy(word, text + a, k);
        word[k] = '\0';
        double w;
        text_size(cr, f, word, &w, NULL);
        widest = fmax(widest, w);
    }
    return widest;
}

/* header = 1: the header row, always in the proportional face.  Lines break at spaces only
 * (textbreak.h): an identifier is never cut, neither at its underscores or hyphens nor with a
 * hyphen inside a word.  A word wider than the cell makes the cell's font smaller instead, down
 * to MIN_CELL_PT and, for a word that does not fit even then, as far as that word needs: a small
 * identifier reads, a cut one reads as another name. */
static PangoLayout *cell_layout(const cu_table *t, cairo_t *cr, int col, const char *text, int bold, int header,
                                double cw)
{
    font f = {t->mono[col] && !header ? CU_FONT_MONO : CU_FONT_SANS, t->font_pt, bold, 0};
    double avail = fmax(cw - 2 * t->pad_x, 4.0);
    double widest = widest_word(cr, f, text);
    while (f.size > MIN_CELL_PT && widest > avail) {
        f.size = fmax(MIN_CELL_PT, f.size - 0.25);
        widest = widest_word(cr, f, text);
    }
    if (widest > avail) /* text width scales with the size: one step to the size that fits */
        f.size = fmax(2.0, f.size * avail / widest);
    PangoLayout *l = text_layout(cr, f, text);
    pango_layout_set_width(l, (int)(avail * PANGO_SCALE));
    pango_layout_set_wrap(l, PANGO_WRAP_WORD);
    cu_layout_keep_words(l);
    pango_layout_set_alignment(l, t->align[col] == CU_ALIGN_RIGHT    ? PANGO_ALIGN_RIGHT
                                  : t->align[col] == CU_ALIGN_CENTER ? PANGO_ALIGN_CENTER
                                                                     : PANGO_ALIGN_LEFT);
    return l;
}

/* row -1 is the header */
static double row_height(const cu_table *t, cairo_t *cr, double w, int row)
{
    double hmax = 0;
    for (int col = 0; col < t->ncols; col++) {
        const char *text;
        int bold;
        if (row < 0) {
            text = t->head[col];
            bold = 1;
        } else {
            const cell *c = &t->cells[(size_t)row * (size_t)t->ncols + (size_t)col];
            text = c->text;
            bold = c->bold;
        }
        double cw = col_x(t, w, col + 1) - col_x(t, w, col);
        PangoLayout *l = cell_layout(t, cr, col, text ? text : " ", bold, row < 0, cw);
        double h;
        layout_size(l, NULL, &h);
        g_object_unref(l);
        hmax = fmax(hmax, h);
    }
    return hmax + 2 * t->pad_y;
}

static int has_header(const cu_table *t)
{
    for (int i = 0; i < t->ncols; i++)
        if (t->head[i] && *t->head[i])
            return 1;
    return 0;
}

double cu_table_header_height(const cu_table *t, cairo_t *cr, double w)
{
    return has_header(t) ? row_height(t, cr, w, -1) : 0.0;
}

double cu_table_row_height(const cu_table *t, cairo_t *cr, double w, int row)
{
    if (row < 0 || row >= t->nrows)
        return 0.0;
    return row_height(t, cr, w, row);
}

double cu_table_height(const cu_table *t, cairo_t *cr, double w)
{
    double h = cu_table_header_height(t, cr, w);
    for (int r = 0; r < t->nrows; r++)
        h += row_height(t, cr, w, r);
    return h;
}

static void rule(cairo_t *cr, double x0, double x1, double y, double width, double grey)
{
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x1, y);
    cairo_set_source_rgb(cr, grey, grey, grey);
    cairo_set_line_width(cr, width);
    cairo_stroke(cr);
}

static void draw_row(const cu_table *t, cairo_t *cr, double x, double y, double w, int row, double rh)
{
    for (int col = 0; col < t->ncols; col++) {
        double cx0 = x + col_x(t, w, col), cx1 = x + col_x(t, w, col + 1);
        const char *text;
        int bold;
        cu_rgb fg = INK;
        if (row < 0) {
            text = t->head[col];
            bold = 1;
        } else {
            const cell *c = &t->cells[(size_t)row * (size_t)t->ncols + (size_t)col];
            text = c->text;
            bold = c->bold;
            if (c->has_fill) {
                cairo_rectangle(cr, cx0 + 0.6, y + 0.6, cx1 - cx0 - 1.2, rh - 1.2);
                set_rgb(cr, c->fill);
                cairo_fill(cr);
                fg = text_on(c->fill);
            }
        }
        if (!text || !*text)
            continue;
        PangoLayout *l = cell_layout(t, cr, col, text, bold, row < 0, cx1 - cx0);
        set_rgb(cr, fg);
        cairo_move_to(cr, cx0 + t->pad_x, y + t->pad_y);
        pango_cairo_show_layout(cr, l);
        g_object_unref(l);
    }
}

double cu_table_draw_rows(const cu_table *t, cairo_t *cr, double x, double y, double w, int row0, int row1,
                          int header)
{
    if (row0 < 0)
        row0 = 0;
    if (row1 > t->nrows)
        row1 = t->nrows;
    cairo_save(cr);
    cairo_set_dash(cr, NULL, 0, 0);
    double y0 = y;
    /* booktabs-like: heavy rules above and below, a light one under the header, hairlines
     * between rows */
    if (header && has_header(t)) {
        double hh = row_height(t, cr, w, -1);
        cairo_rectangle(cr, x, y, w, hh);
        cairo_set_source_rgb(cr, 0.93, 0.93, 0.93);
        cairo_fill(cr);
        draw_row(t, cr, x, y, w, -1, hh);
        rule(cr, x, x + w, y, 0.9, 0.15);
        y += hh;
        rule(cr, x, x + w, y, 0.5, 0.15);
    } else {
        rule(cr, x, x + w, y, 0.9, 0.15);
    }
    for (int r = row0; r < row1; r++) {
        double rh = row_height(t, cr, w, r);
        draw_row(t, cr, x, y, w, r, rh);
        y += rh;
        if (r + 1 < row1)
            rule(cr, x, x + w, y, 0.25, 0.78);
    }
    rule(cr, x, x + w, y, 0.9, 0.15);
    cairo_restore(cr);
    return y - y0;
}

void cu_table_draw_cb(cairo_t *cr, double x, double y, double w, double h, void *table)
{
    (void)h;
    const cu_table *t = table;
    cu_table_draw_rows(t, cr, x, y, w, 0, t->nrows, 1);
}
