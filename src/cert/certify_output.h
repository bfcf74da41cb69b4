/* certify_output.h -- a certification as a readable table, results.json, results.csv and
 * timing.json (the JSON and CSV keys are a contract: docs/certify.md, "Results").
 *
 * results.json and results.csv hold no timings and nothing that depends on the number of
 * threads: they are byte-identical for any --jobs.  Timings go to timing.json and stdout.
 */
#ifndef CU_CERTIFY_OUTPUT_H
#define CU_CERTIFY_OUTPUT_H

#include <stdio.h>

#include "certify.h"

#define CU_CERT_MAX_INPUTS 8

typedef struct {
    char role[32];             /* "case", "standard", "cushion", "vent_table" */
    char path[CU_PATH_MAX];
    char sha256[65];
} cu_cert_input;

typedef struct {
    int n;
    cu_cert_input in[CU_CERT_MAX_INPUTS];
} cu_cert_inputs;

/* SHA-256 of every input file of the case (an inline cushion has no file). */
cu_status cu_cert_hash_inputs(const cu_case *cs, cu_cert_inputs *out, cu_error *err);

/* The verdict matrix, the declared-data checks and the overall verdict. */
void cu_cert_print_table(FILE *fp, const cu_certification *cert);
/* Wall and cpu times (not in the results). */
void cu_cert_print_timing(FILE *fp, const cu_certification *cert);

void cu_cert_results_json(FILE *fp, const cu_certification *cert, const cu_cert_inputs *inputs);
void cu_cert_results_csv(FILE *fp, const cu_certification *cert);
void cu_cert_timing_json(FILE *fp, const cu_certification *cert);

/* Write DIR/results.json, DIR/results.csv, DIR/timing.json and, when json_path is given and is
 * not "-", json_path too.  All files go to temporaries and are renamed together at the end:
 * on an error none is left half-written. */
cu_status cu_cert_write_outputs(const cu_certification *cert, const cu_cert_inputs *inputs, const char *dir,
                                const char *json_path, cu_error *err);

#endif
