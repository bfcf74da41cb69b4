/* cushion_draw.c -- the one symbol of cushion-draw.so (src/cli/draw_api.h): the table of the
 * drawing functions the program calls.  The module is linked from this file, the drawing objects
 * and the core library they use; src/cli/drawmod/cushion_draw.map keeps everything else local. */
#include "draw_api.h"
#include "version.h"

const cu_draw_api cu_draw_api_v1 = {
    .size = sizeof(cu_draw_api),
    .version = CU_VERSION,
    .layout = CU_DRAW_LAYOUT,
    .report_write = cu_report_write,
    .report_write_opts = cu_report_write_opts,
    .report_find_template = cu_report_find_template,
    .report_default_out = cu_report_default_out,
    .chart_new = cu_chart_new,
    .chart_free = cu_chart_free,
    .chart_title = cu_chart_title,
    .chart_axis = cu_chart_axis,
    .chart_line = cu_chart_line,
    .chart_draw_cb = cu_chart_draw_cb,
    .png_write = cu_png_write,
};
