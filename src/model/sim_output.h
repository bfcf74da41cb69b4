/* sim_output.h -- a simulation result as JSON, CSV and a readable summary. */
#ifndef CU_SIM_OUTPUT_H
#define CU_SIM_OUTPUT_H

#include <stdio.h>

#include "json.h"
#include "errest.h"
#include "simulate.h"

/* The result object (keys documented in README.md; SI units; null where not applicable).
 * Written as the members of an object the caller has opened, so certify can embed it. */
void cu_sim_result_json_members(cu_json *j, const cu_sim_result *r);
/* A complete JSON document; with errs (may be NULL) a "numerical_error" object too. */
void cu_sim_result_json(FILE *fp, const cu_sim_result *r, const cu_sim_errors *errs);
/* Time series: t, x, v, a_g, F, F_ground, p per chamber, clearance (needs CU_SIM_SERIES). */
void cu_series_write_csv(FILE *fp, const cu_series *s, const cu_sim_result *r);
/* The time series as a JSON object of arrays (t_s, accel_g, force_N and, when present, x_m,
 * clearance_m, p_Pa per chamber, stability_margin), decimated to at most about max_points
 * samples for charts: each bucket keeps its first sample and its peak-acceleration sample, so
 * the peak survives.  The caller has written the key. */
void cu_series_json(cu_json *j, const cu_series *s, const cu_sim_result *r, size_t max_points);
/* Human-readable summary; with errs (may be NULL) each deciding figure gets its error bar. */
void cu_sim_print_summary(FILE *fp, const cu_sim_result *r, const cu_sim_errors *errs);

#endif
