/* cushion.h -- the public API of libcushion: the one header a controller, a GUI or another
 * program includes.  Installed as <cushion/cushion.h>; build with
 *
 *     cc prog.c $(pkg-config --cflags --libs cushion)
 *
 * It gathers the declarations of the library headers a caller needs (installed beside it in
 * include/cushion/) and adds two small helpers.  A complete example: docs/examples/cushion-example.c.
 *
 * Conventions (docs/design.md): SI units everywhere, the unit in the name (mass_kg, area_m2); every
 * fallible call returns a cu_status and fills a cu_error (file, line, column, field, message;
 * cu_error_format() makes it one line); the library never prints or exits; a workspace or result
 * is used by one thread; *_free() releases what *_load() or *_prepare() allocated, also after a
 * failure.  Call gsl_set_error_handler_off() once at start-up: GSL's default handler aborts the
 * process, and the library checks every GSL return code itself.
 *
 * The calls, in the order of the workflow:
 *
 *   load a scene      cu_scene_load(path, &scene, &err)                     config.h
 *                     (or a cushion file alone: cu_cushion_load)
 *   simulate          cu_simulate(&scene, &opts, &res, &series, &err)       simulate.h
 *                     res: peak and 3 ms clip acceleration, HIC, clearance, ground contact,
 *                     tip-over margin; series: the dense samples (cu_series_free)
 *   error bars        cu_simulate_with_errors (errest.h): the same run and the numerical
 *                     error of every deciding figure
 *   metrics           cu_metric_peak, cu_metric_clip_continuous, cu_metric_clip_cumulative,
 *                     cu_metric_hic, cu_clip_curve on any cu_signal {t, y, n}   metrics.h
 *   certify           cu_case_load(path, cu_certify_hooks(), cs, &err)       case.h
 *                     cu_certify_prepare(cs, &cert, &err)                   certify.h
 *                     cu_certify_run(&cert, jobs, &err); cert.overall, cert.scenes[i].verdict
 *                     cu_cert_write_outputs(...) writes results.json         certify_output.h
 *                     cu_certification_free(&cert); cu_case_free(cs)
 *   look up a setting cu_adapt_table_read(path, &table, &err)               adapt_table.h
 *                     cu_adapt_table_lookup(&table, mass_kg, velocity_m_s, &r): the vent area
 *                     for an estimated jumper (paper Eq. 4); cu_adapt_table_free(&table)
 *                     cu_drop_impact_velocity (config.h) turns a drop height into the speed
 *   dossier           cu_report_write(results_json, template, out_pdf, png_dir, &err) report.h
 *   data files        cu_datapath_resolve, cu_datapath_find: the search path for standards and
 *                     templates (datapath.h)
 */
#ifndef CU_CUSHION_H
#define CU_CUSHION_H

#include "version.h"

#include "error.h"
#include "units.h"

#include "config.h"
#include "model.h"
#include "simulate.h"
#include "errest.h"
#include "metrics.h"

#include "standard.h"
#include "case.h"
#include "certify.h"
#include "certify_output.h"

#include "adapt_table.h"

#include "datapath.h"
#include "report.h"

/* The version of this API; it changes with CU_VERSION (version.h). */
#define CU_API_VERSION CU_VERSION

/* The case hooks a certification needs to read `vents: {table: FILE}` (an adaptive cushion's
 * settings table, adapt_table.h), as `cushion certify` uses them. */
static inline const cu_case_hooks *cu_certify_hooks(void)
{
    static const cu_case_hooks hooks = {cu_adapt_table_vent_loader};
    return &hooks;
}

#endif
