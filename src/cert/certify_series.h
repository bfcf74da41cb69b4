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

void cu_cert_series_json(FILE *fp, const cu_certification *cert);

#endif
