/* draw_load.c -- the drawing functions of the program, forwarded to cushion-draw.so (draw_api.h).
 *
 * The module is looked up on every call instead of being kept in a variable: a second dlopen of
 * the same file only returns the handle of the first (the module stays loaded until exit, as
 * fontconfig's caches would anyway), so nothing global is needed, and the few calls a drawing
 * verb makes cost a few system calls each.  Order: $CUSHION_DRAW_MODULE alone when set; next to
 * the program; <program directory>/../lib/cushion (an installation, also relocated or under
 * DESTDIR); the build directory and $(LIBDIR)/cushion as compiled in. */
#include "draw_api.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h> /* access */

#include "datapath.h"
#include "version.h"

#ifndef CU_DRAW_BUILD_DIR
#define CU_DRAW_BUILD_DIR "build"
#endif
#ifndef CU_DRAW_LIBDIR
#define CU_DRAW_LIBDIR "/usr/local/lib/cushion"
#endif

#define CU_DRAW_ENV "CUSHION_DRAW_MODULE"

static cu_status open_module(const char *path, const cu_draw_api **out, cu_error *err)
{
    *out = NULL;
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *why = dlerror();
        return cu_error_set(err, CU_EINTERNAL, path, 0, 0, NULL, "cannot load the drawing module: %.400s",
                            why ? why : "unknown error");
    }
    const cu_draw_api *d = dlsym(h, CU_DRAW_API_SYMBOL);
    if (!d || d->size != sizeof *d || strcmp(d->version, CU_VERSION) || d->layout != CU_DRAW_LAYOUT)
        return cu_error_set(err, CU_EINTERNAL, path, 0, 0, NULL,
                            "the drawing module is not the one of this program (cushion %s): reinstall cushion",
                            CU_VERSION);
    *out = d;
    return CU_OK;
}

/* The module in *out, or an error (*out NULL).  A module found but not loadable is an error, not
 * a reason to try the next place: a broken installation must not draw with another build's code. */
static cu_status draw_api(const cu_draw_api **out, cu_error *err)
{
    *out = NULL;
    const char *env = getenv(CU_DRAW_ENV);
    if (env && *env)
        return open_module(env, out, err);
    char cand[4][CU_ERR_PATH];
    int n = 0;
    char exe[CU_ERR_PATH];
    if (cu_program_dir(exe, sizeof exe) == 0) {
        snprintf(cand[n++], CU_ERR_PATH, "%.900s/%s", exe, CU_DRAW_MODULE_NAME);
        snprintf(cand[n++], CU_ERR_PATH, "%.900s/../lib/cushion/%s", exe, CU_DRAW_MODULE_NAME);
    }
    snprintf(cand[n++], CU_ERR_PATH, "%.900s/%s", CU_DRAW_BUILD_DIR, CU_DRAW_MODULE_NAME);
    snprintf(cand[n++], CU_ERR_PATH, "%.900s/%s", CU_DRAW_LIBDIR, CU_DRAW_MODULE_NAME);
    char tried[4 * 220] = "";
    for (int i = 0; i < n; i++) {
        if (access(cand[i], R_OK) == 0)
            return open_module(cand[i], out, err);
        size_t len = strlen(tried);
        snprintf(tried + len, sizeof tried - len, "%s%.200s", i ? ", " : "", cand[i]);
    }
    return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL,
                        "the drawing module is in none of %s (set " CU_DRAW_ENV " or reinstall cushion)", tried);
}

cu_status cu_report_write(const char *results_json, const char *template_path, const char *out_pdf,
                          const char *png_dir, cu_error *err)
{
    const cu_draw_api *d;
    cu_status st = draw_api(&d, err);
    return st ? st : d->report_write(results_json, template_path, out_pdf, png_dir, err);
}

cu_status cu_report_write_opts(const char *results_json, const cu_report_opts *opts, cu_report_info *info,
                               cu_error *err)
{
    const cu_draw_api *d;
    cu_status st = draw_api(&d, err);
    return st ? st : d->report_write_opts(results_json, opts, info, err);
}

cu_status cu_report_find_template(const char *name, char *path, size_t size, cu_error *err)
{
    const cu_draw_api *d;
    cu_status st = draw_api(&d, err);
    return st ? st : d->report_find_template(name, path, size, err);
}

/* Without the module: an empty path; the drawing call that follows reports the error. */
void cu_report_default_out(const char *results_json, const char *name, char *path, size_t size)
{
    const cu_draw_api *d;
    draw_api(&d, NULL);
    if (d)
        d->report_default_out(results_json, name, path, size);
    else if (size)
        path[0] = '\0';
}

/* Without the module: NULL, as when out of memory (the caller's chart fails). */
cu_chart *cu_chart_new(void)
{
    const cu_draw_api *d;
    draw_api(&d, NULL);
    return d ? d->chart_new() : NULL;
}

/* A chart exists only when the module made it, so the module is there to free it. */
void cu_chart_free(cu_chart *c)
{
    const cu_draw_api *d = NULL;
    if (c)
        draw_api(&d, NULL);
    if (d)
        d->chart_free(c);
}

cu_status cu_chart_title(cu_chart *c, const char *title, cu_error *err)
{
    const cu_draw_api *d;
    cu_status st = draw_api(&d, err);
    return st ? st : d->chart_title(c, title, err);
}

cu_status cu_chart_axis(cu_chart *c, cu_axis_id a, const char *title, const char *unit, int log, cu_error *err)
{
    const cu_draw_api *d;
    cu_status st = draw_api(&d, err);
    return st ? st : d->chart_axis(c, a, title, unit, log, err);
}

cu_status cu_chart_line(cu_chart *c, const char *label, const double *x, const double *y, size_t n,
                        const cu_series_style *style, cu_error *err)
{
    const cu_draw_api *d;
    cu_status st = draw_api(&d, err);
    return st ? st : d->chart_line(c, label, x, y, n, style, err);
}

/* Called back by the module's cu_png_write with a chart the module made. */
void cu_chart_draw_cb(cairo_t *cr, double x, double y, double w, double h, void *chart)
{
    const cu_draw_api *d;
    draw_api(&d, NULL);
    if (d)
        d->chart_draw_cb(cr, x, y, w, h, chart);
}

cu_status cu_png_write(const char *path, double w_pt, double h_pt, double dpi, cu_draw_fn fn, void *user,
                       cu_error *err)
{
    const cu_draw_api *d;
    cu_status st = draw_api(&d, err);
    return st ? st : d->png_write(path, w_pt, h_pt, dpi, fn, user, err);
}
