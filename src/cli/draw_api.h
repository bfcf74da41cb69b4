/* draw_api.h -- the drawing code (report, chart, pdfdoc: cairo, pango, fontconfig) as a module
 * of its own, cushion-draw.so, that the program opens only when a verb draws (issue 14).
 *
 * Loading cairo/pango and their ~35 libraries took most of the start-up of every verb, also of
 * those that draw nothing (simulate, metrics, lookup, ...): 4.1 ms of CPU of the 4.5 ms of
 * `cushion --version`.  The program is linked without them; src/cli/draw_load.c defines the
 * drawing functions the program calls (the report.h calls of the verbs and the chart.h calls of
 * convergence.c) as forwarders to this table, which the module exports as its only symbol.
 * libcushion.a still holds the drawing code itself: a program of one's own links it directly.
 */
#ifndef CU_DRAW_API_H
#define CU_DRAW_API_H

#include <stddef.h>

#include "chart.h"
#include "error.h"
#include "pdfdoc.h"
#include "report.h"

#define CU_DRAW_API_SYMBOL "cu_draw_api_v1"
#define CU_DRAW_MODULE_NAME "cushion-draw.so"

typedef struct {
    /* what the program and the module must agree on: a module of another build is refused */
    size_t size;              /* sizeof(cu_draw_api) */
    const char *version;      /* CU_VERSION */
    size_t layout;            /* CU_DRAW_LAYOUT of the module's build */
    cu_status (*report_write)(const char *results_json, const char *template_path, const char *out_pdf,
                              const char *png_dir, cu_error *err);
    cu_status (*report_write_opts)(const char *results_json, const cu_report_opts *opts, cu_report_info *info,
                                   cu_error *err);
    cu_status (*report_find_template)(const char *name, char *path, size_t size, cu_error *err);
    void (*report_default_out)(const char *results_json, const char *name, char *path, size_t size);
    cu_chart *(*chart_new)(void);
    void (*chart_free)(cu_chart *c);
    cu_status (*chart_title)(cu_chart *c, const char *title, cu_error *err);
    cu_status (*chart_axis)(cu_chart *c, cu_axis_id a, const char *title, const char *unit, int log, cu_error *err);
    cu_status (*chart_line)(cu_chart *c, const char *label, const double *x, const double *y, size_t n,
                            const cu_series_style *style, cu_error *err);
    void (*chart_draw_cb)(cairo_t *cr, double x, double y, double w, double h, void *chart);
    cu_status (*png_write)(const char *path, double w_pt, double h_pt, double dpi, cu_draw_fn fn, void *user,
                           cu_error *err);
} cu_draw_api;

/* The sizes of the structures that cross the boundary, folded into one number. */
#define CU_DRAW_LAYOUT                                                                                      \
    (sizeof(cu_error) * 1000003u + sizeof(cu_report_opts) * 1009u + sizeof(cu_report_info) * 31u +        \
     sizeof(cu_series_style))

#endif
