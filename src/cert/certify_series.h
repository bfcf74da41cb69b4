/* certify_series.h -- the time series of a certification, series.json next to results.json.
 *
 * The decimated series (sim_output.h cu_series_json, CU_CERT_SERIES_POINTS per scene) were most
 * of results.json (7.7 MB of the SP 16 case) and of the CPU of writing it (issue 14): they live
 * in their own compact file of the same atomic output set, so that results.json stays small
 * enough to read by eye.  Format (docs/certify.md, "Series"):
 *   {"format": "cushion-series", "format_version": 1,
 *    "scenes": [{"index": i, "id": ..., "name": ..., "series": {...} or null}, ...]}
 * in the order of results.json's scenes.  Byte-identical for any --jobs, like results.json.
 */
#ifndef CU_CERTIFY_SERIES_H
#define CU_CERTIFY_SERIES_H

#include <stdio.h>

#include "certify.h"

#define CU_SERIES_FORMAT "cushion-series"
#define CU_SERIES_FORMAT_VERSION 1
#define CU_CERT_SERIES_POINTS 1500 /* per scene */

/* Writes a scene's element from its series_text when a worker formatted it (cu_certify_run with
 * cert->after_scene = cu_cert_series_format_scene), else formats it here. */
void cu_cert_series_json(FILE *fp, const cu_certification *cert);

/* Formats the scene's element of "scenes" into sc->series_text (replacing one made before):
 * what the workers of cu_certify_run do so that the main thread only copies bytes (issue 14:
 * formatting 6 MB of numbers was a quarter of the SP 16 run, all of it serial).  0, or -1 when
 * out of memory (series_text stays NULL and cu_cert_series_json formats the scene itself). */
int cu_cert_series_format_scene(cu_cert_scene *sc);

#endif
