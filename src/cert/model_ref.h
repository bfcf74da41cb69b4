/* model_ref.h -- `model: calibrated.yaml` in a case file (certify and adapt alike,
 * docs/uncertainty.md "A calibrated model").
 *
 * A case names the file `cushion calibrate` wrote.  The calibration holds only for the cushion
 * file it was fitted for: the case's cushion must be that very file (SHA-256 compared; an inline
 * cushion is refused), and a calibration that does not identify its parameters is refused.  The
 * cushion then takes the fitted values (cu_cal_apply, as the calibration applied them) and the
 * estimation error joins the uncertainty: each fitted parameter a normal distribution (mean the
 * fitted value, sd its standard error, truncated to the fit's bounds, provenance `calibrated`),
 * correlated as the fit's correlation matrix says, `nature: epistemic` (one value, unknown); a
 * parameter whose tests disagree (`tests_disagree`) joins uniform on the hull, `variable` (the
 * model form's spread, which every scene may meet).  exhaust_scale becomes the factor
 * `cushion.exhaust_scale` on the fitted cushion (mean 1, sd = standard error / value).
 * One loader for both verbs, so that a certification and a placard of one calibrated cushion
 * rest on the same model. */
#ifndef CU_MODEL_REF_H
#define CU_MODEL_REF_H

#include <stddef.h>

#include "calibrated.h"
#include "config.h"
#include "error.h"
#include "uncert.h"
#include "yamlio.h"

/* mn: the `model:` node of the case file case_path; cushion_path: the case's cushion file ("" when
 * inline).  Loads the calibration into cal (cu_calibrated_free afterwards, also on failure), checks
 * it, replaces *cushion by the fitted one and writes the resolved file name to model_path.  The
 * errors are reported at the `model:` key (CU_EINPUT). */
cu_status cu_model_ref_load(const cu_ynode *mn, const char *case_path, const char *cushion_path,
                            cu_cushion *cushion, char *model_path, size_t model_path_size, cu_calibrated *cal,
                            cu_error *err);

/* The calibration's estimation error joins u: u holds the case's `uncertainty:` block, or
 * cu_uncert_defaults() when the case has none (its path and position are then the model key's).
 * Refuses a key that is both calibrated and in the block.  Ends with cu_uncert_finish. */
cu_status cu_model_ref_add_uncert(const cu_ynode *mn, const cu_calibrated *cal, cu_uncert *u, cu_error *err);

#endif
