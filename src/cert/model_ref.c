/* model_ref.c -- `model: calibrated.yaml` in a certify or adapt case (model_ref.h).  Moved here
 * from case.c so that both verbs load a calibration through one loader. */
#include "model_ref.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "fsutil.h"

#define TRY(x)                                                                                                 \
    do {                                                                                                       \
        cu_status try_st_ = (x);                                                                               \
        if (try_st_)                                                                                           \
            return try_st_;                                                                                    \
    } while (0)

/* The keys of uncert.c that the parameters of a calibration (calibrate.h) are. */
static const char *cal_key(cu_cal_param p)
{
    switch (p) {
    case CU_CAL_EXHAUST: return "cushion.exhaust_scale";
    case CU_CAL_VENT_CD: return "cushion.vents.discharge_coefficient";
    case CU_CAL_LEAKAGE: return "cushion.leakage.effective_area";
    case CU_CAL_BULKHEAD_CD: return "cushion.bulkhead.discharge_coefficient";
    case CU_CAL_FUNNEL: return "cushion.top_sheet.funnel_slope";
    default: return NULL;
    }
}

/* The calibration must be of this very cushion file: its parameters say nothing about another
 * design (model_ref.h). */
cu_status cu_model_ref_load(const cu_ynode *mn, const char *case_path, const char *cushion_path,
                            cu_cushion *cushion, char *model_path, size_t model_path_size, cu_calibrated *cal,
                            cu_error *err)
{
    char rel[CU_PATH_MAX];
    TRY(cu_ynode_string(mn, rel, sizeof rel, err));
    if (!rel[0])
        return cu_ynode_error(mn, err, "expected a calibrated model file (cushion calibrate's <stem>-calibrated.yaml)");
    if (cu_yaml_resolve_path(case_path, rel, model_path, model_path_size))
        return cu_ynode_error(mn, err, "the model file path is too long");
    {
        cu_ydoc *d; /* a missing file is reported at the `model:` key */
        TRY(cu_yaml_load(model_path, mn, &d, err));
        cu_yaml_free(d);
    }
    TRY(cu_calibrated_load(model_path, cal, err));
    char sha[65] = "";
    if (!cushion_path[0])
        return cu_ynode_error(mn, err, "a calibrated model applies to the cushion file it was calibrated for (%s); "
                              "this case's cushion is inline: name that file",
                              cal->nominal_cushion_file[0] ? cal->nominal_cushion_file : "named in the model file");
    TRY(cu_sha256_file(cushion_path, sha, err));
    if (!cal->nominal_cushion_sha256[0])
        return cu_ynode_error(mn, err,
                              "the calibration in %s names no cushion file (its validation case had the cushion "
                              "inline): it cannot be shown to apply to %s; calibrate against a cushion file",
                              model_path, cushion_path);
    if (strcmp(sha, cal->nominal_cushion_sha256) != 0)
        return cu_ynode_error(mn, err,
                              "the calibrated model applies to the cushion file %s (SHA-256 %.16s...); this case "
                              "certifies %s (SHA-256 %.16s...): a calibration says nothing about another cushion",
                              cal->nominal_cushion_file, cal->nominal_cushion_sha256, cushion_path, sha);
    if (!cal->identifiable)
        return cu_ynode_error(mn, err, "the calibration in %s does not identify its parameters (see its warnings): "
                              "it gives no distribution to certify with", model_path);
    cu_cushion fitted;
    cu_cal_apply(cushion, cal->param, cal->value, cal->n, &fitted);
    *cushion = fitted;
    return CU_OK;
}

/* The calibration's estimation error (normal, with its correlations) joins the uncertainty as an
 * epistemic parameter; a parameter whose tests disagree (calibrate --per-record) joins uniform on
 * the hull instead, as a variable one. */
cu_status cu_model_ref_add_uncert(const cu_ynode *mn, const cu_calibrated *cal, cu_uncert *u, cu_error *err)
{
    int first = u->n;
    for (int j = 0; j < cal->n; j++) {
        const char *key = cal_key(cal->param[j]);
        if (!key)
            return cu_ynode_error(mn, err, "the model file has a parameter this program cannot certify with");
        double v = cal->value[j], se = cal->std_error[j], lo = cal->lower[j], hi = cal->upper[j];
        if (cal->param[j] == CU_CAL_EXHAUST) /* a factor on the fitted cushion, which has v in it already */
            se /= v, lo /= v, hi /= v, v = 1.0;
        char why[320];
        if (cal->tests_disagree[j]) {
            /* model-form error: the tests want different values; the hull of their intervals is
             * what is known, uniformly (no distribution inside it is known) */
            double hl = cal->hull_low[j], hh = cal->hull_high[j];
            if (cal->param[j] == CU_CAL_EXHAUST)
                hl /= cal->value[j], hh /= cal->value[j];
            snprintf(why, sizeof why,
                     "fitted by cushion calibrate to %zu drop tests (%s), which disagree beyond their noise: %s "
                     "uniform on the hull %.6g .. %.6g of their intervals",
                     cal->n_data, cal->case_name, cu_cal_param_name(cal->param[j]), cal->hull_low[j],
                     cal->hull_high[j]);
            /* variable: no single value fits every test, so the spread is the model form's error,
             * which different scenes see differently -- every value of the hull may be the one a
             * scene meets, and each must be safe (the strict robust rule) */
            TRY(cu_uncert_add_uniform(u, key, hl, hh, v, 0, CU_UPROV_CALIBRATED, why, err));
            continue;
        }
        snprintf(why, sizeof why, "fitted by cushion calibrate to %zu drop tests (%s): %s = %.6g +- %.2g (1 sd)",
                 cal->n_data, cal->case_name, cu_cal_param_name(cal->param[j]), cal->value[j], cal->std_error[j]);
        /* epistemic: the tests agree on one value, and the joint estimate's distribution is where
         * that one value lies (the records' noise), not a spread the cushion shows from scene to
         * scene; a box that partly fails leaves the verdict open (docs/uncertainty.md) */
        TRY(cu_uncert_add_normal(u, key, v, se, lo, hi, 1, CU_UPROV_CALIBRATED, why, err));
    }
    for (int j = 0; j < cal->n; j++)
        for (int k = 0; k < j; k++)
            if (cal->corr[j][k] != 0.0 && isfinite(cal->corr[j][k]) && !cal->tests_disagree[j] &&
                !cal->tests_disagree[k]) /* an estimate's correlation says nothing about a hull */
                TRY(cu_uncert_set_correlation(u, first + j, first + k, cal->corr[j][k], err));
    return cu_uncert_finish(u, err);
}
