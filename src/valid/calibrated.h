/* calibrated.h -- the result of `cushion calibrate` as a file other runs can name
 * (`model: calibrated.yaml`): the fitted parameters with their covariance, the nominal cushion
 * they apply to, and the provenance (case file, nominal cushion file, every data file, each with
 * its SHA-256).  Format: docs/validation.md, "The calibrated model file".
 *
 * The parameters are kept apart from the cushion they produce so that a study of the parameter
 * uncertainty can draw values from (value, covariance) and apply them to the nominal cushion
 * with cu_cal_apply, exactly as the calibration did.
 */
#ifndef CU_CALIBRATED_H
#define CU_CALIBRATED_H

#include <stdio.h>

#include "calibrate.h"

typedef struct {
    char test[CU_NAME_MAX];
    char file[CU_PATH_MAX]; /* as the case resolved it */
    char sha256[65];
} cu_calibrated_data;

typedef struct {
    char path[CU_PATH_MAX];            /* the file loaded */
    char program[64];                  /* "cushion 0.1.0" */
    char case_name[CU_NAME_MAX], case_file[CU_PATH_MAX], case_sha256[65];
    char nominal_cushion_file[CU_PATH_MAX], nominal_cushion_sha256[65]; /* "" when inline in the case */
    int fit_channel;                   /* CU_DT_GROUND_FORCE or CU_DT_ACCEL */
    int n;
    cu_cal_param param[CU_CAL_NPARAM];
    double nominal[CU_CAL_NPARAM], value[CU_CAL_NPARAM], std_error[CU_CAL_NPARAM];
    double lower[CU_CAL_NPARAM], upper[CU_CAL_NPARAM];
    /* calibrate --per-record found the tests disagreeing beyond their noise (model-form error):
     * the interval to carry on is the hull, not the estimate's standard error (calibrate.h) */
    int tests_disagree[CU_CAL_NPARAM];
    double hull_low[CU_CAL_NPARAM], hull_high[CU_CAL_NPARAM];
    double cov[CU_CAL_NPARAM][CU_CAL_NPARAM], corr[CU_CAL_NPARAM][CU_CAL_NPARAM]; /* NaN: not identifiable */
    int identifiable;
    double condition, ci_level, dof_eff;
    cu_cushion nominal_cushion;        /* what the parameters apply to */
    cu_cushion cushion;                /* nominal_cushion with the fitted values (cu_cal_apply) */
    cu_ambient ambient;
    size_t n_data;
    cu_calibrated_data *data;
} cu_calibrated;

/* Write the calibrated model file for this calibration.  Reads every data file, the case file
 * and the nominal cushion file for their SHA-256 first (CU_EIO / CU_EINPUT when one cannot be
 * read, and then nothing is written). */
cu_status cu_calibrated_write(FILE *fp, const cu_validation *vc, const cu_cal_result *r, cu_error *err);

/* Load one.  CU_EINPUT with file, line, column and field on anything malformed: unknown or
 * repeated parameters, a value outside its bounds, a covariance of the wrong shape or not
 * symmetric, a negative variance.  c holds nothing to free after a failure. */
cu_status cu_calibrated_load(const char *path, cu_calibrated *c, cu_error *err);
void cu_calibrated_free(cu_calibrated *c);

#endif
