/* chart.h -- line charts, heat maps and tables drawn with cairo and pango.
 *
 * Report sections describe a chart (axes, series, limit lines, shaded windows, a heat map)
 * and draw it into a rectangle of any cairo context, in points: a PDF page (pdfdoc.h) or a
 * PNG image.  Nothing is drawn until cu_chart_draw(), so one chart object can be drawn into
 * several surfaces and always looks the same.  All data is copied into the chart.
 *
 * Design choices (docs/charts.md):
 *  - lines: the Okabe-Ito palette (safe for the common colour-vision deficiencies), each series
 *    also gets its own dash pattern so lines stay apart in greyscale print;
 *  - maps: viridis (perceptually uniform, monotone lightness), see cu_viridis();
 *  - ticks: Heckbert's nice numbers (ticks.h); the target count follows the chart's size;
 *  - text: pango with "DejaVu Sans" (embedded in the PDF); axis titles read "Title / unit"
 *    (ISO 80000-1 style), "Title / (m/s)" when the unit itself contains a solidus;
 *  - tables: text in every coloured cell, so colour is never the only signal.
 * Texts passed here are plain UTF-8, never pango markup: "&" or "<" in a label is just text.
 */
#ifndef CU_CHART_H
#define CU_CHART_H

#include <stddef.h>

#include <cairo.h>

#include "error.h"
#include "ticks.h"

#define CU_FONT_SANS "DejaVu Sans"
#define CU_FONT_MONO "DejaVu Sans Mono"

typedef struct {
    double r, g, b; /* 0..1, sRGB */
} cu_rgb;

/* Draws something into the rectangle (x, y, w, h) of cr, in the user units of cr (points). */
typedef void (*cu_draw_fn)(cairo_t *cr, double x, double y, double w, double h, void *user);

/* ---- colours ---------------------------------------------------------------------------- */

#define CU_PALETTE_N 7
/* Line colour i (taken modulo CU_PALETTE_N): Okabe-Ito blue, vermillion, bluish green,
 * reddish purple, orange, sky blue, black.  Yellow is left out: too light on white paper. */
cu_rgb cu_palette(int i);
/* Viridis at t in [0, 1] (clamped): linear interpolation in a table of 33 control points. */
cu_rgb cu_viridis(double t);
/* c mixed with white: strength 1 is c itself, 0 is white. */
cu_rgb cu_tint(cu_rgb c, double strength);
/* Relative luminance (Rec. 709 weights on the sRGB values), 0 black .. 1 white. */
double cu_luminance(cu_rgb c);
/* Cell tint for a verdict word: "PASS" green, "FAIL" vermillion, "INCONCLUSIVE" yellow,
 * anything else light grey.  Light enough for black text. */
cu_rgb cu_verdict_tint(const char *word);

/* ---- line charts and heat maps ---------------------------------------------------------- */

typedef struct cu_chart cu_chart;

typedef enum { CU_AXIS_X = 0, CU_AXIS_Y = 1 } cu_axis_id;

typedef enum {
    CU_MARKER_NONE = 0,
    CU_MARKER_CIRCLE,
    CU_MARKER_SQUARE,
    CU_MARKER_TRIANGLE,
    CU_MARKER_DIAMOND,
    CU_MARKER_CROSS
} cu_marker;

typedef enum {
    CU_LEGEND_AUTO = 0, /* inside the plot, in the corner that hides the least data */
    CU_LEGEND_BELOW,    /* under the x axis title, entries side by side */
    CU_LEGEND_NONE
} cu_legend_pos;

typedef enum {
    CU_REF_LIMIT = 0, /* a limit of the standard: black, 1.1 pt, long dash-dot */
    CU_REF_GUIDE      /* a reference (ground line, target): grey, 0.8 pt, short dashes */
} cu_ref_kind;

#define CU_DASH_N 6
typedef struct {
    int colour;        /* palette index; -1: the series number */
    int dash;          /* 0 solid, 1 dashed, 2 dotted, 3 dash-dot, 4 long dash, 5 dash-dot-dot;
                          -1: the series number */
    double width_pt;   /* 0: 1.3 pt */
    cu_marker marker;  /* drawn about every 28 pt along the line, and at lone points */
    int no_line;       /* 1: markers only (needs a marker) */
} cu_series_style;

/* The default style of the k-th series (colour k, dash k, no marker). */
cu_series_style cu_series_default(int k);

cu_chart *cu_chart_new(void); /* NULL when out of memory */
void cu_chart_free(cu_chart *c);

/* Every setter returns CU_ENOMEM or CU_EINPUT (with err filled) on failure.  NULL texts are
 * allowed and mean "none". */
cu_status cu_chart_title(cu_chart *c, const char *title, cu_error *err);
cu_status cu_chart_axis(cu_chart *c, cu_axis_id a, const char *title, const char *unit, int log,
                        cu_error *err);
/* A fixed axis range (ticks inside it) instead of the nice range around the data. */
cu_status cu_chart_axis_range(cu_chart *c, cu_axis_id a, double lo, double hi, cu_error *err);
void cu_chart_legend(cu_chart *c, cu_legend_pos pos);
/* A second scale on the right edge of the plot for the same curves in another unit,
 * y2 = scale * y (scale > 0; a linear y axis): the contact force of a body of mass m in kN next
 * to its acceleration in g (scale m g0 / 1000), so one chart shows both.  Ignored on heat maps
 * and log axes. */
cu_status cu_chart_axis_y2(cu_chart *c, const char *title, const char *unit, double scale, cu_error *err);

/* A polyline through (x[i], y[i]); a non-finite y (or a value <= 0 on a log axis) leaves a
 * gap.  style NULL: cu_series_default(number of series so far).  label NULL: not in legend. */
cu_status cu_chart_line(cu_chart *c, const char *label, const double *x, const double *y, size_t n,
                        const cu_series_style *style, cu_error *err);
/* Horizontal (y = value) or vertical (x = value) line across the plot, labelled on the plot. */
cu_status cu_chart_hline(cu_chart *c, double y, const char *label, cu_ref_kind kind, cu_error *err);
cu_status cu_chart_vline(cu_chart *c, double x, const char *label, cu_ref_kind kind, cu_error *err);
/* Shaded x interval [x0, x1] over the full height (e.g. the 3 ms clip window), and a shaded
 * y band [y0, y1] over the full width; both with an optional label. */
cu_status cu_chart_xspan(cu_chart *c, double x0, double x1, const char *label, cu_error *err);
cu_status cu_chart_yband(cu_chart *c, double y0, double y1, const char *label, cu_error *err);
/* A marked point (x, y) with text set off by (dx_pt, dy_pt) points (y up) and a leader line. */
cu_status cu_chart_annotate(cu_chart *c, double x, double y, const char *text, double dx_pt,
                            double dy_pt, cu_error *err);

/* Heat map of z over a grid: z[j * nx + i] belongs to the cell centred on (x[i], y[j]); x and
 * y strictly increasing (nx, ny >= 1).  Cell edges lie midway between centres (in axis space,
 * so geometric midpoints on a log axis).  A non-finite z is a hatched "no data" cell.  The
 * colour bar on the right is titled "title / unit".  The axes default to the cell edges. */
cu_status cu_chart_heatmap(cu_chart *c, const double *x, size_t nx, const double *y, size_t ny,
                           const double *z, const char *title, const char *unit, cu_error *err);
/* The same with the cell edges given instead of centres: xe[0..nx] and ye[0..ny] strictly
 * increasing, cells of any width (a step surface over areas of unequal size keeps the areas'
 * edges exactly, where edges midway between centres would not). */
cu_status cu_chart_heatmap_edges(cu_chart *c, const double *xe, size_t nx, const double *ye, size_t ny,
                                 const double *z, const char *title, const char *unit, cu_error *err);
/* The heat map's cell edges along axis a in data units (where colours may change): n + 1 values
 * into e for n cells; 0 without a map or when cap is too small. */
size_t cu_chart_heatmap_cell_edges(const cu_chart *c, cu_axis_id a, double *e, size_t cap);
/* Fix the colour range (default: the range of the finite z). */
cu_status cu_chart_heatmap_range(cu_chart *c, double zlo, double zhi, cu_error *err);
/* steps = 1: z is a step surface (few distinct levels): boundaries between areas of different
 * z are drawn, each area carries its value as text, the colour bar has one swatch per level
 * (up to 16 levels; more fall back to a continuous bar).  cell_labels = 1: every cell big
 * enough shows its value.  decimals < 0: chosen from the values. */
void cu_chart_heatmap_style(cu_chart *c, int steps, int cell_labels, int decimals);

/* Mark where the polyline (x[i], y[i]) lies above level (a limit it violates): the time above
 * shaded over the full height, the area between curve and level filled, both in the violation
 * colour, and label (NULL: none) in free space beside the first such interval. */
cu_status cu_chart_exceedance(cu_chart *c, const double *x, const double *y, size_t n, double level,
                              const char *label, cu_error *err);

/* Where a drawing puts things, for tests of the layout: the plot rectangle and its axis ranges,
 * every text box placed on the plot (reference, span and annotation labels, exceedance labels;
 * not the legend) and the exceedance intervals (data units), in device points. */
#define CU_CHART_MAX_LABELS 32
#define CU_CHART_MAX_WINDOWS 8
typedef struct {
    double x, y, w, h;
} cu_chart_box;
typedef struct {
    cu_chart_box plot;
    double x_lo, x_hi, y_lo, y_hi;
    int n_labels;
    cu_chart_box label[CU_CHART_MAX_LABELS];
    int n_windows;
    double window[CU_CHART_MAX_WINDOWS][2];
} cu_chart_geometry;
/* Lay the chart out as cu_chart_draw() would at (x, y, w, h) of cr, leaving no mark on it. */
void cu_chart_measure(const cu_chart *c, cairo_t *cr, double x, double y, double w, double h, cu_chart_geometry *g);

/* Draw the chart into the rectangle (x, y, w, h) of cr (points).  The cairo state is saved
 * and restored.  Drawing problems show up as cairo_status(cr). */
void cu_chart_draw(const cu_chart *c, cairo_t *cr, double x, double y, double w, double h);
/* cu_chart_draw() as a cu_draw_fn, user being the chart. */
void cu_chart_draw_cb(cairo_t *cr, double x, double y, double w, double h, void *chart);

/* ---- text ------------------------------------------------------------------------------- */

/* Let the pango layout l break its lines only where textbreak.h allows (at spaces): every word
 * of its text gets an attribute that forbids breaks inside it.  Call it after the text (or
 * markup) is set; attributes already there (bold, fonts) are kept.  Declared on pango's struct
 * tag so that this header needs no pango include. */
struct _PangoLayout;
void cu_layout_keep_words(struct _PangoLayout *l);

/* ---- tables ----------------------------------------------------------------------------- */

typedef enum { CU_ALIGN_LEFT = 0, CU_ALIGN_CENTER, CU_ALIGN_RIGHT } cu_align;

typedef struct cu_table cu_table;

/* A table of ncols >= 1 columns, no rows yet.  NULL when out of memory or ncols < 1. */
cu_table *cu_table_new(int ncols);
void cu_table_free(cu_table *t);
/* Header text, relative width (weight > 0; columns share the table width in proportion),
 * alignment, and mono = 1 for "DejaVu Sans Mono" cells (numbers line up). */
cu_status cu_table_column(cu_table *t, int col, const char *header, double weight, cu_align align,
                          int mono, cu_error *err);
/* Font size of the cells in points (default 8.5). */
void cu_table_font_size(cu_table *t, double pt);
/* compact = 1: less padding around the cell text (3 pt beside it, 1.9 pt above and below, for
 * 4 and 2.6), so that a table of many short rows -- a scene's criteria -- leaves its page room
 * for the scene's charts. */
void cu_table_compact(cu_table *t, int compact);
/* Append an empty row; returns its index, or -1 when out of memory. */
int cu_table_add_row(cu_table *t);
int cu_table_rows(const cu_table *t);
cu_status cu_table_set(cu_table *t, int row, int col, const char *text, cu_error *err);
cu_status cu_table_setf(cu_table *t, int row, int col, cu_error *err, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
/* Cell background.  CU_EINPUT when the cell has no text yet: colour is never the only
 * signal, so the text comes first. */
cu_status cu_table_fill(cu_table *t, int row, int col, cu_rgb bg, cu_error *err);
cu_status cu_table_bold(cu_table *t, int row, int col, int bold, cu_error *err);
/* Text = word, bold, background cu_verdict_tint(word). */
cu_status cu_table_verdict(cu_table *t, int row, int col, const char *word, cu_error *err);

/* Heights in points at table width w: the header row, row r, and header + all rows. */
double cu_table_header_height(const cu_table *t, cairo_t *cr, double w);
double cu_table_row_height(const cu_table *t, cairo_t *cr, double w, int row);
double cu_table_height(const cu_table *t, cairo_t *cr, double w);
/* Draw the header (when header = 1) and rows [row0, row1) at (x, y) with width w; returns the
 * height drawn.  The closing rule is drawn under the last row drawn. */
double cu_table_draw_rows(const cu_table *t, cairo_t *cr, double x, double y, double w, int row0,
                          int row1, int header);
/* The whole table as a cu_draw_fn (h is not used), user being the table. */
void cu_table_draw_cb(cairo_t *cr, double x, double y, double w, double h, void *table);

#endif
