/* test_adapt_uncert.c -- the settings table over the cushion's parameter uncertainty (issue 13,
 * adapt_uncert.h): a +-10 % vent discharge coefficient makes an area of the 1:2 demonstrator
 * infeasible that is feasible for the nominal cushion, as a brute-force scan says; and a table
 * made with the uncertainty keeps the limits at parameter points drawn inside the box, checked by
 * plain simulations (not adapt's search). */
#include "tst.h"
#include "tst_adapt.h"

#include "adapt.h"
#include "adapt_case.h"
#include "adapt_run.h"
#include "adapt_table.h"
#include "adapt_uncert.h"
#include "adapt_verify.h"
#include "calibrated.h"
#include "simulate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define PINNED "tests/data/demonstrator-cushion-slope1.yaml"

/* One demonstrator area (plate, centre, 17-21 kg, 9 m/s to vmax) on cushion (relative to the
 * working directory); extra is appended to the adapt mapping (uncertainty:, model:). */
static const char *write_case(const char *name, const char *cushion, double vmax, const char *extra)
{
    static char path[1024];
    char cwd[900];
    if (!getcwd(cwd, sizeof cwd))
        return NULL;
    snprintf(path, sizeof path, "%s/%s.yaml", tst_tmpdir(), name);
    FILE *f = fopen(path, "w");
    if (!f)
        return NULL;
    fprintf(f,
            "adapt:\n  name: %s\n  cushion: %s/%s\n"
            "  standard: %s/standards/paper-demonstrator.yaml\n"
            "  impactor: {shape: plate, width: 0.25 m, length: 0.25 m}\n  position: centre\n"
            "  domain: {mass: {min: 17 kg, max: 21 kg}, velocity: {min: 9 m/s, max: %g m/s}}\n"
            "  errors: {mass: 2.5 kg, velocity: 0.5 m/s}\n  areas: {mass: 1, velocity: 1}\n%s",
            name, cwd, cushion, cwd, vmax, extra ? extra : "");
    fclose(f);
    return path;
}

#define CD_BOX                                                                                                  \
    "  uncertainty:\n    robust: {levels: 2}\n    parameters:\n"                                               \
    "      - {key: cushion.vents.discharge_coefficient, distribution: uniform, min: 0.54, max: 0.66, "        \
    "provenance: assumed, reason: 'fabric vents, +-10 %'}\n"

/* One area of the demonstrator (plate, centre) at 17-21 kg and 9 m/s to vmax; with the vent
 * discharge coefficient uniform on [0.54, 0.66] when cd is set.  The cushion at the geometric
 * funnel slope 1 (the bundled file carries the FEM-calibrated 1.07): the area was chosen where
 * that cushion sits just under its limit (59.65 g against 60 g), which the softer calibrated
 * cushion does not (54.4 g). */
static const char *write_adapt_case(const char *name, double vmax, int cd)
{
    return write_case(name, PINNED, vmax, cd ? CD_BOX : NULL);
}

/* adapt's table of a case (library call, 2 threads). */
static int table_of(const char *path, cu_adapt_case *c, cu_adapt_table *t)
{
    cu_error err;
    cu_error_clear(&err);
    cu_status st = cu_adapt_case_load(path, c, &err);
    if (!st)
        st = cu_adapt_table_init(t, c, 0, 0, &err);
    if (!st)
        st = cu_adapt_compute_table(c, t, 2, NULL, NULL, &err);
    if (st)
        tst_fail(__FILE__, __LINE__, "%s: %s", path, err.message);
    return st == CU_OK;
}

/* One plain run of the case's scene at vent A, (m, v) and discharge coefficient cd (funnel slope
 * when slope is set): the limits' clip acceleration (in the limits' g) and whether the clearance
 * margin holds. */
static double plain_run_at(const cu_adapt_case *c, double A, double m, double v, double cd, int slope, int *clear_ok)
{
    cu_scene *s = malloc(sizeof *s);
    *s = c->base;
    if (slope)
        s->cushion.funnel_slope = cd;
    else
        s->cushion.vent_cd = cd;
    s->impactor.mass_kg = m;
    s->drop_kind = CU_DROP_VELOCITY;
    s->drop_value = s->impact_velocity_m_s = v;
    s->vent_area_m2 = A;
    s->outputs = 0;
    cu_sim_opts so = {0, 0.0};
    cu_sim_result r;
    cu_error err;
    cu_error_clear(&err);
    cu_status st = cu_simulate(s, &so, &r, NULL, &err);
    double gs = s->ambient.gravity_m_s2 / c->limits.gravity_m_s2;
    free(s);
    if (st != CU_OK) {
        *clear_ok = 0;
        return NAN;
    }
    *clear_ok = !r.ground_contact && r.min_clearance_m >= c->limits.clearance_margin_m;
    return (c->limits.clip_cumulative ? r.clip3ms_cumulative_accel_g : r.clip3ms_accel_g) * gs;
}

/* The largest clip acceleration on a 3 x 3 grid of box b at vent A, coefficient (or slope) x;
 * *all_clear: the clearance margin holds at every grid point. */
static double grid_max_accel_at(const cu_adapt_case *c, double A, const cu_adapt_box *b, double x, int slope,
                                int *all_clear)
{
    double amax = -INFINITY;
    *all_clear = 1;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            int ok;
            double a = plain_run_at(c, A, b->m_lo + (b->m_hi - b->m_lo) * i / 2.0,
                                    b->v_lo + (b->v_hi - b->v_lo) * j / 2.0, x, slope, &ok);
            *all_clear &= ok;
            amax = isnan(a) ? INFINITY : fmax(amax, a);
        }
    return amax;
}

TEST(adapt_uncert_discharge_coefficient_makes_an_area_infeasible)
{
    /* At 9-11.9 m/s the vents fully open keep the light, fast corner of the acceleration box just
     * under 60 g for the nominal coefficient 0.6; 10 % less outflow is a stiffer cushion. */
    cu_adapt_case *c = calloc(1, sizeof *c);
    cu_adapt_table *t = calloc(1, sizeof *t);
    const char *path = write_adapt_case("cd-flip", 11.9, 1);
    CHECK(path != NULL);
    if (!path || !table_of(path, c, t))
        goto out;
    CHECK(t->unc != NULL);
    if (!t->unc)
        goto out;
    const cu_adapt_unc_area *ua = &t->unc->areas[0];
    const cu_adapt_robust_result *r = &t->areas[0].r;
    CHECK_INT(ua->n_points, 3); /* nominal, 0.54, 0.66 */
    /* the nominal cushion has a setting of its own (what the table without uncertainty prints) ... */
    CHECK(isfinite(ua->own_area_m2[0]));
    /* ... the box's cushion with the smallest coefficient has none: no placard for the box */
    CHECK(!isfinite(ua->own_area_m2[1]));
    CHECK_INT(ua->deciding_point, 1);
    CHECK_INT(r->feasible, 0);
    CHECK_INT(r->printed.ok, 0);
    CHECK((r->violated & CU_VIOL_ACCEL) != 0);

    /* brute force, by plain runs: the acceleration falls with the vent area, so the vents fully
     * open are the best any setting does; over the acceleration box (the area's box within the
     * domain, enlarged once more by the errors) the nominal coefficient keeps 60 g and a
     * coefficient inside the box does not */
    const cu_adapt_box *ab = &r->accel_box;
    double lim = c->limits.accel_limit_g, A = c->base.cushion.vent_area_max_m2;
    int clear;
    double a_nom = grid_max_accel_at(c, A, ab, 0.6, 0, &clear);
    double a_low = grid_max_accel_at(c, A, ab, 0.54, 0, &clear);
    if (!(a_nom <= lim && a_low > lim))
        tst_fail(__FILE__, __LINE__, "brute force: %.4g g at cd 0.6, %.4g g at 0.54 (limit %g g)", a_nom, a_low, lim);
    /* the table's worst acceleration is at least what the scan found at the failing coefficient */
    CHECK(r->accel.value >= a_low - 1e-6 * a_low);
out:
    cu_adapt_table_free(t);
    free(t);
    free(c);
}

TEST(adapt_uncert_table_holds_at_parameter_points_drawn_inside_the_box)
{
    /* At 9-11 m/s the area is feasible over the whole box; its printed setting must keep every
     * limit for cushions anywhere in the box, not only at the grid's corners: coefficients drawn
     * inside it (a fixed sequence of this test), plain runs on a grid of the area's box
     * (clearance) and of its acceleration box. */
    cu_adapt_case *c = calloc(1, sizeof *c);
    cu_adapt_table *t = calloc(1, sizeof *t);
    const char *path = write_adapt_case("cd-hold", 11.0, 1);
    CHECK(path != NULL);
    if (!path || !table_of(path, c, t))
        goto out;
    const cu_adapt_robust_result *r = &t->areas[0].r;
    CHECK_INT(r->feasible, 1);
    CHECK_INT(r->printed.ok, 1);
    if (!r->feasible)
        goto out;
    /* the worst acceleration of the box of parameters is at the smaller coefficient (less outflow) */
    CHECK(t->unc && t->unc->areas[0].accel.x[0] == 0.54);
    CHECK(t->unc && r->accel.value == t->unc->areas[0].accel.value);
    const double cds[4] = {0.5513, 0.5871, 0.6244, 0.6569};
    double lim = c->limits.accel_limit_g;
    for (int k = 0; k < 4; k++) {
        int clear_box, clear_ab;
        const cu_adapt_box *b = &r->box, *ab = &r->accel_box;
        grid_max_accel_at(c, r->area_m2, b, cds[k], 0, &clear_box);
        double a = grid_max_accel_at(c, r->area_m2, ab, cds[k], 0, &clear_ab);
        CHECK(clear_box);
        if (!(a <= lim))
            tst_fail(__FILE__, __LINE__, "cd %.4f: %.5g g above the limit %g g at the printed setting", cds[k], a, lim);
        /* and the table states a worst case no better than what is found here */
        CHECK(a <= r->accel.value * (1.0 + 1e-3));
    }
out:
    cu_adapt_table_free(t);
    free(t);
    free(c);
}

TEST(adapt_uncert_funnel_slope_moves_the_setting_toward_safety)
{
    /* SP 16, 130-150 kg at 15-17 m/s: the nominal cushion keeps the heavy body off the ground with
     * the vents fully open; a funnel slope up to 1.2 (+20 %) lets it through there, so the table
     * over the slope's box prints a smaller vent, which a brute-force scan confirms. */
    char cwd[900], path[1024];
    CHECK(getcwd(cwd, sizeof cwd) != NULL);
    snprintf(path, sizeof path, "%s/slope.yaml", tst_tmpdir());
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fprintf(f,
            "adapt:\n  name: SP 16, one heavy area\n  cushion: %s/tests/data/sp16-geometric/cushion.yaml\n"
            "  standard: %s/standards/din14151-3.yaml\n  impactor: {shape: sphere, radius: 0.3 m}\n"
            "  position: centre\n  domain: {mass: {min: 130 kg, max: 150 kg}, velocity: {min: 15 m/s, max: 17 m/s}}\n"
            "  errors: {mass: 10 kg, velocity: 0.7 m/s}\n  areas: {mass: 1, velocity: 1}\n"
            "  uncertainty:\n    robust: {levels: 2}\n    parameters:\n"
            "      - {key: cushion.top_sheet.funnel_slope, distribution: uniform, min: 0.8, max: 1.2, "
            "provenance: assumed, reason: 'the main free parameter of the model'}\n",
            cwd, cwd);
    fclose(f);
    cu_adapt_case *c = calloc(1, sizeof *c);
    cu_adapt_table *t = calloc(1, sizeof *t);
    if (!table_of(path, c, t) || !t->unc)
        goto out;
    const cu_adapt_unc_area *ua = &t->unc->areas[0];
    const cu_adapt_robust_result *r = &t->areas[0].r;
    double Amax = c->base.cushion.vent_area_max_m2;
    CHECK(ua->own_area_m2[0] == Amax); /* nominal: fully open */
    CHECK_INT(r->feasible, 1);
    CHECK(r->area_m2 < Amax);          /* over the box: less vent */
    CHECK(r->area_m2 == ua->own_area_m2[2]); /* the steepest funnel's own setting */
    CHECK(ua->clearance.x[0] == 1.2);
    /* brute force on the area's box: fully open, the steepest funnel reaches the ground (the
     * nominal one does not); at the printed setting no slope of a scan over the box does */
    const cu_adapt_box *b = &r->box;
    int clear;
    grid_max_accel_at(c, Amax, b, 1.0, 1, &clear);
    CHECK(clear);
    grid_max_accel_at(c, Amax, b, 1.2, 1, &clear);
    CHECK(!clear);
    for (int k = 0; k <= 4; k++) {
        double slope = 0.8 + 0.1 * k;
        grid_max_accel_at(c, r->area_m2, b, slope, 1, &clear);
        if (!clear)
            tst_fail(__FILE__, __LINE__, "slope %.2f: the printed %.4g m^2 reaches the clearance margin", slope,
                     r->area_m2);
    }
out:
    cu_adapt_table_free(t);
    free(t);
    free(c);
}

TEST(adapt_uncert_rejects_keys_that_are_not_the_cushions)
{
    char cwd[900];
    CHECK(getcwd(cwd, sizeof cwd) != NULL);
    char path[1024];
    snprintf(path, sizeof path, "%s/bad-key.yaml", tst_tmpdir());
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fprintf(f,
            "adapt:\n  name: bad\n  cushion: %s/cases/demonstrator/cushion.yaml\n"
            "  impactor: {shape: plate, width: 0.25 m, length: 0.25 m}\n  position: centre\n"
            "  domain: {mass: {min: 17 kg, max: 21 kg}, velocity: {min: 9 m/s, max: 11 m/s}}\n"
            "  errors: {mass: 2.5 kg, velocity: 0.5 m/s}\n  areas: {mass: 1, velocity: 1}\n"
            "  uncertainty:\n    parameters:\n"
            "      - {key: scene.ground.friction, distribution: uniform, min: 0.2, max: 0.6, "
            "provenance: assumed, reason: 'ground'}\n",
            cwd);
    fclose(f);
    cu_adapt_case *c = calloc(1, sizeof *c);
    cu_error err;
    cu_error_clear(&err);
    CHECK_INT(cu_adapt_case_load(path, c, &err), CU_EINPUT);
    CHECK(strstr(err.message, "scene.ground.friction") != NULL);
    CHECK_INT(err.line, 11); /* the parameter's entry */
    free(c);
}

/* ---- issue 13's last parts for adapt and verify: `model:` in an adaptation case (model_ref.h),
 * the parameter box in the written table and verify over it (adapt_table.h cu_adapt_pbox,
 * adapt_verify.h), the local search over the box (adapt_uncert.h) against a fine scan.  The
 * cushions are pinned (tests/data/): the bundled ones may be recalibrated. */

TEST(adapt_pbox_model_applies_the_calibration_and_its_error)
{
    /* calibrate the pinned cushion's exhaust scale on the synthetic demonstrator records (true
     * 1.4), then name the result in an adaptation case */
    char cwd[900], vcase[1200], out[1200], model[1300], buf[1 << 14], extra[1500];
    CHECK(getcwd(cwd, sizeof cwd) != NULL);
    snprintf(vcase, sizeof vcase, "%s/pbox-validation.yaml", tst_tmpdir());
    FILE *in = fopen("cases/demonstrator/validation.yaml", "r"), *o = fopen(vcase, "w");
    CHECK(in && o);
    if (!in || !o) {
        if (in)
            fclose(in);
        if (o)
            fclose(o);
        return;
    }
    /* the same records, the pinned cushion, paths made absolute */
    char line[2048];
    while (fgets(line, sizeof line, in)) {
        char *k = strstr(line, "cushion: ");
        if (k && strstr(line, "cushion.yaml"))
            fprintf(o, "%.*scushion: %s/%s\n", (int)(k - line), line, cwd, PINNED);
        else if (strstr(line, "droptests/"))
            fprintf(o, "%.*s%s/cases/demonstrator/%s", (int)(strstr(line, "droptests/") - line), line, cwd,
                    strstr(line, "droptests/"));
        else
            fputs(line, o);
    }
    fclose(in);
    fclose(o);
    snprintf(out, sizeof out, "%s/pbox-cal", tst_tmpdir());
    int rc = tst_run(buf, sizeof buf, "'%s' calibrate '%s' --fit exhaust --out '%s' 2>&1", tst_cushion_bin(), vcase,
                     out);
    if (rc != 0) {
        tst_fail(__FILE__, __LINE__, "calibrate: exit %d: %.600s", rc, buf);
        return;
    }
    snprintf(model, sizeof model, "%s/pbox-validation-calibrated.yaml", out);
    cu_calibrated *cal = calloc(1, sizeof *cal);
    cu_error err;
    cu_error_clear(&err);
    CHECK_INT(cu_calibrated_load(model, cal, &err), CU_OK);
    CHECK_INT(cal->n, 1);
    double k = cal->value[0], se = cal->std_error[0];
    CHECK(k > 1.2 && k < 1.6 && se > 0); /* the records' truth is 1.4 */

    snprintf(extra, sizeof extra, "  model: %s\n", model);
    char path[1100]; /* write_case's buffer is reused below */
    const char *pm = write_case("pbox-model", PINNED, 11.0, extra);
    snprintf(path, sizeof path, "%s", pm ? pm : "");
    cu_adapt_case *c = calloc(1, sizeof *c), *c0 = calloc(1, sizeof *c0);
    CHECK_INT(cu_adapt_case_load(path, c, &err), CU_OK);
    const char *p0 = write_case("pbox-nomodel", PINNED, 11.0, NULL);
    CHECK_INT(cu_adapt_case_load(p0, c0, &err), CU_OK);
    /* the fitted values: exhaust_scale multiplies the vents' coefficient and the leakage */
    CHECK_REL(c->base.cushion.vent_cd, k * c0->base.cushion.vent_cd, 1e-12);
    CHECK_REL(c->base.cushion.leakage_area_m2, k * c0->base.cushion.leakage_area_m2, 1e-12);
    /* the estimation error joins the uncertainty: a factor on the fitted cushion */
    CHECK_INT(c->uncert.n, 1);
    CHECK(strcmp(c->uncert.p[0].key, "cushion.exhaust_scale") == 0);
    CHECK_INT(c->uncert.p[0].prov, CU_UPROV_CALIBRATED);
    CHECK_REL(c->uncert.p[0].mean, 1.0, 1e-15);
    CHECK_REL(c->uncert.p[0].sd, se / k, 1e-12);
    CHECK(strcmp(c->model_sha256, "") != 0);
    CHECK_INT(c->model_n, 1);

    /* a table of it carries the model and the box; a verify of it applies the fitted values */
    cu_adapt_table *t = calloc(1, sizeof *t);
    if (table_of(path, c, t)) {
        CHECK(t->pbox != NULL);
        CHECK(t->pbox && t->pbox->model_n == 1 && t->pbox->model_value[0] == k);
        CHECK(t->pbox && t->pbox->n_points == t->pbox->n_grid_points + t->unc->areas[0].n_added);
        cu_verify_opts vo;
        cu_verify_opts_default(&vo);
        vo.jobs = 2;
        cu_verify_result vr;
        CHECK_INT(cu_adapt_verify(t, c->cushion_path, NULL, &vo, &vr, &err), CU_OK);
        CHECK_INT(vr.n_points, t->pbox ? t->pbox->n_points : -1);
        CHECK(strstr(vr.box_note, "fitted values") != NULL);
        /* without a case the fitted values are checked against the model file the table names */
        CHECK(strstr(vr.box_note, "found in that file") != NULL);
        CHECK_INT(vr.box_ok, 1);
        if (t->pbox) {
            /* a fitted value edited in the table: another cushion under every check -- FAIL */
            double k0 = t->pbox->model_value[0];
            t->pbox->model_value[0] = k0 * 1.01;
            cu_verify_result ve;
            CHECK_INT(cu_adapt_verify(t, c->cushion_path, NULL, &vo, &ve, &err), CU_OK);
            CHECK_INT(ve.box_ok, 0);
            CHECK_INT(ve.verdict, CU_VERIFY_FAIL);
            CHECK(strstr(ve.box_note, "not those of its model file") != NULL);
            cu_verify_result_free(&ve);
            t->pbox->model_value[0] = k0;
        }
        /* with the case, the model is loaded and checked again: the same box */
        vo.case_path = path;
        cu_verify_result vc;
        CHECK_INT(cu_adapt_verify(t, NULL, NULL, &vo, &vc, &err), CU_OK);
        CHECK_INT(vc.box_ok, 1);
        CHECK_INT(vc.verdict, vr.verdict);
        CHECK(strcmp(vc.model_sha256, c->model_sha256) == 0);
        cu_verify_result_free(&vc);
        cu_verify_result_free(&vr);
    }
    cu_adapt_table_free(t);
    free(t);

    /* the calibration is of the pinned cushion file: another file is refused at the model key */
    const char *pw = write_case("pbox-model-other", "cases/demonstrator/cushion-wide-vents.yaml", 11.0, extra);
    cu_adapt_case *cw = calloc(1, sizeof *cw);
    CHECK_INT(cu_adapt_case_load(pw, cw, &err), CU_EINPUT);
    CHECK(strstr(err.message, "calibration says nothing about another cushion") != NULL);
    CHECK_INT(err.line, 10);
    cu_calibrated_free(cal);
    free(cal), free(c), free(c0), free(cw);
}

TEST(adapt_pbox_table_round_trip_and_hostile_edits)
{
    cu_adapt_case *c = calloc(1, sizeof *c);
    cu_adapt_table *t = calloc(1, sizeof *t), *back = calloc(1, sizeof *back);
    const char *path = write_case("pbox-rt", PINNED, 11.0, CD_BOX);
    char file[1200], bad[1200], msg[512];
    cu_error err;
    if (!path || !table_of(path, c, t))
        goto out;
    CHECK(t->pbox != NULL);
    if (!t->pbox)
        goto out;
    CHECK_INT(t->pbox->n_grid_points, 3); /* nominal, 0.54, 0.66 */
    CHECK_INT(t->pbox->points[0] == 0.6 && t->pbox->points[1] == 0.54 && t->pbox->points[2] == 0.66, 1);
    snprintf(file, sizeof file, "%s/pbox-rt-table.yaml", tst_tmpdir());
    cu_error_clear(&err);
    CHECK_INT(cu_adapt_table_save(file, t, &err), CU_OK);
    CHECK_INT(cu_adapt_table_read(file, back, &err), CU_OK);
    CHECK(back->pbox != NULL);
    if (!back->pbox)
        goto out;
    /* bit for bit: the box, the distribution, every point */
    CHECK_INT(cu_adapt_pbox_differs(t->pbox, back->pbox, msg, sizeof msg), 0);
    CHECK_INT(back->pbox->n_points, t->pbox->n_points);
    for (int k = 0; k < t->pbox->n_points; k++)
        CHECK(back->pbox->points[k] == t->pbox->points[k]);
    double lo, hi;
    cu_uparam_box(&back->pbox->u, 0, &lo, &hi);
    CHECK(lo == 0.54 && hi == 0.66);
    CHECK_INT(back->pbox->u.p[0].prov, CU_UPROV_ASSUMED);
    CHECK(strcmp(back->pbox->u.p[0].reason, "fabric vents, +-10 %") == 0);

    /* the program: verify of the written table against its own case passes (the box is feasible),
     * against a case with another box it fails and says why */
    {
        static char out[1 << 15];
        char case_copy[1100], vdir[1200];
        snprintf(case_copy, sizeof case_copy, "%s", path);
        snprintf(vdir, sizeof vdir, "%s/pbox-rt-verify", tst_tmpdir());
        int rc = tst_run(out, sizeof out, "'%s' verify '%s' --case '%s' --grid 3 --jobs 2 --out '%s' 2>&1",
                         tst_cushion_bin(), file, case_copy, vdir);
        CHECK_INT(rc, 0);
        CHECK(strstr(out, "parameters: ok -- the table's parameter box is the case's; 3 points checked") != NULL);
        const char *pw = write_case("pbox-rt-other", PINNED, 11.0,
                                    "  uncertainty:\n    robust: {levels: 3}\n    parameters:\n"
                                    "      - {key: cushion.vents.discharge_coefficient, distribution: uniform, "
                                    "min: 0.54, max: 0.66, provenance: assumed, reason: 'fabric vents, +-10 %'}\n");
        rc = tst_run(out, sizeof out, "'%s' verify '%s' --case '%s' --grid 3 --jobs 2 --out '%s' 2>&1",
                     tst_cushion_bin(), file, pw, vdir);
        CHECK_INT(rc, 1);
        CHECK(strstr(out, "parameters: FAIL -- the table's parameter box is not the case's: robust search: 2 levels") !=
              NULL);
        /* the same box, but the case's domain widened to 14 m/s: the table does not cover the
         * case's jumpers, and the case is not the one it was made from (a review found this
         * passing: only the box, model and limits were compared) */
        const char *pwide = write_case("pbox-rt-wide", PINNED, 14.0, CD_BOX);
        rc = tst_run(out, sizeof out, "'%s' verify '%s' --case '%s' --grid 3 --jobs 2 --out '%s' 2>&1",
                     tst_cushion_bin(), file, pwide, vdir);
        CHECK_INT(rc, 1);
        CHECK(strstr(out, "parameters: ok") != NULL);
        CHECK(strstr(out, "provenance: FAIL -- the case file's SHA-256") != NULL);
    }

    /* hand edits the reader must refuse: a box that does not follow from the distribution, a
     * point outside it, a key that is not the cushion's */
    static const char *const edits[][2] = {{"box: [0.54000000000000004", "box: [0.55000000000000004"},
                                           {"      - [0.66000000000000003]", "      - [0.7]"},
                                           {"key: \"cushion.vents.discharge_coefficient\"", "key: \"scene.ground.friction\""},
                                           {"correlation:\n      - [1]", "correlation:\n      - [0.5]"}};
    for (size_t e = 0; e < sizeof edits / sizeof edits[0]; e++) {
        static char text[1 << 20];
        CHECK(tst_read_text(file, text, sizeof text) > 0);
        char *hit = strstr(text, edits[e][0]);
        if (!hit) {
            tst_fail(__FILE__, __LINE__, "'%s' not in the written table", edits[e][0]);
            continue;
        }
        snprintf(bad, sizeof bad, "%s/pbox-bad-%zu.yaml", tst_tmpdir(), e);
        FILE *f = fopen(bad, "w");
        if (!f)
            continue;
        fwrite(text, 1, (size_t)(hit - text), f);
        fputs(edits[e][1], f);
        fputs(hit + strlen(edits[e][0]), f);
        fclose(f);
        cu_adapt_table *tb = calloc(1, sizeof *tb);
        cu_error_clear(&err);
        cu_status st = cu_adapt_table_read(bad, tb, &err);
        if (st != CU_EINPUT)
            tst_fail(__FILE__, __LINE__, "edit %zu (%s): read gives %d, not CU_EINPUT", e, edits[e][1], (int)st);
        CHECK(err.line > 0);
        cu_adapt_table_free(tb);
        free(tb);
    }
    /* an edit the reader accepts but verify must not: the box's nominal vent coefficient moved off
     * the cushion file's 0.6 (point 0 would check another cushion) */
    {
        static char text[1 << 20];
        CHECK(tst_read_text(file, text, sizeof text) > 0);
        const char *from = "nominal: 0.59999999999999998";
        char *hit = strstr(text, from);
        CHECK(hit != NULL);
        snprintf(bad, sizeof bad, "%s/pbox-bad-nominal.yaml", tst_tmpdir());
        FILE *f = hit ? fopen(bad, "w") : NULL;
        if (f) {
            fwrite(text, 1, (size_t)(hit - text), f);
            fputs("nominal: 0.56", f);
            fputs(hit + strlen(from), f);
            fclose(f);
            cu_adapt_table *tb = calloc(1, sizeof *tb);
            cu_error_clear(&err);
            CHECK_INT(cu_adapt_table_read(bad, tb, &err), CU_OK);
            cu_verify_opts vo;
            cu_verify_opts_default(&vo);
            vo.jobs = 2;
            vo.grid = 3;
            cu_verify_result vr;
            if (cu_adapt_verify(tb, c->cushion_path, NULL, &vo, &vr, &err) == CU_OK) {
                CHECK(!vr.box_ok);
                CHECK(strstr(vr.box_note, "is not the cushion's") != NULL);
                CHECK_INT(vr.verdict, CU_VERIFY_FAIL);
                cu_verify_result_free(&vr);
            } else {
                tst_fail(__FILE__, __LINE__, "verify: %s", err.message);
            }
            cu_adapt_table_free(tb);
            free(tb);
        }
    }
out:
    cu_adapt_table_free(t);
    cu_adapt_table_free(back);
    free(t), free(back), free(c);
}

TEST(adapt_pbox_verify_checks_every_point_of_the_box)
{
    /* At 9-11.9 m/s the nominal cushion has a setting (the vents fully open keep 60 g), the box's
     * smallest coefficient 0.54 has none (test_adapt_uncert.c, by brute force).  A table made for
     * the nominal cushion alone passes a verify of the nominal cushion; the same table handed to
     * verify with the box (in the table, or from the case) fails at that point. */
    cu_adapt_case *c = calloc(1, sizeof *c), *cu = calloc(1, sizeof *cu);
    cu_adapt_table *t = calloc(1, sizeof *t), *back = calloc(1, sizeof *back);
    const char *p0 = write_case("pbox-v-nominal", PINNED, 11.9, NULL);
    char nominal_case[1100], file[1200];
    snprintf(nominal_case, sizeof nominal_case, "%s", p0 ? p0 : "");
    const char *pu = write_case("pbox-v-box", PINNED, 11.9, CD_BOX);
    cu_error err;
    cu_error_clear(&err);
    if (!p0 || !pu || !table_of(nominal_case, c, t))
        goto out;
    if (cu_adapt_case_load(pu, cu, &err)) {
        tst_fail(__FILE__, __LINE__, "%s: %s", pu, err.message); /* not a silent pass */
        goto out;
    }
    CHECK_INT(t->areas[0].r.feasible, 1);
    CHECK(t->pbox == NULL);
    cu_verify_opts vo;
    cu_verify_opts_default(&vo);
    vo.jobs = 2;
    cu_verify_result vr;
    CHECK_INT(cu_adapt_verify(t, c->cushion_path, NULL, &vo, &vr, &err), CU_OK);
    CHECK_INT(vr.n_points, 1);
    CHECK_INT(vr.verdict, CU_VERIFY_PASS); /* the nominal cushion: the table holds */
    cu_verify_result_free(&vr);

    /* the inspector's case has the box: the table has none (FAIL), and its area fails at the
     * smallest coefficient, named as parameter point 1 */
    vo.case_path = pu;
    CHECK_INT(cu_adapt_verify(t, NULL, NULL, &vo, &vr, &err), CU_OK);
    CHECK_INT(vr.box_ok, 0);
    CHECK_INT(vr.box_from_case, 1);
    CHECK_INT(vr.n_points, 3);
    CHECK_INT(vr.verdict, CU_VERIFY_FAIL);
    CHECK(vr.areas[0].verdict != CU_VERIFY_PASS);
    CHECK_INT(vr.areas[0].point, 1);
    CHECK(strstr(vr.areas[0].reason, "parameter point 1") != NULL);
    cu_verify_result_free(&vr);

    /* the same box written into the table (as adapt writes it): a standalone verify of the file
     * checks every point without being told */
    int oom = 0;
    t->pbox = cu_adapt_pbox_from_case(cu, &oom);
    CHECK(t->pbox != NULL);
    if (!t->pbox)
        goto out;
    t->pbox->n_grid_points = t->pbox->n_points = cu_adapt_unc_n_points(&cu->uncert);
    t->pbox->points = calloc((size_t)t->pbox->n_points, sizeof(double));
    for (int k = 0; t->pbox->points && k < t->pbox->n_points; k++)
        cu_adapt_unc_point(&cu->uncert, k, &t->pbox->points[k]);
    snprintf(file, sizeof file, "%s/pbox-v.yaml", tst_tmpdir());
    CHECK_INT(cu_adapt_table_save(file, t, &err), CU_OK);
    CHECK_INT(cu_adapt_table_read(file, back, &err), CU_OK);
    vo.case_path = NULL;
    CHECK_INT(cu_adapt_verify(back, c->cushion_path, NULL, &vo, &vr, &err), CU_OK);
    CHECK_INT(vr.box_ok, 1);
    CHECK_INT(vr.n_points, 3);
    CHECK_INT(vr.verdict, CU_VERIFY_FAIL);
    CHECK_INT(vr.areas[0].point, 1);
    /* the worst acceleration found is that of the smallest coefficient, above the limit */
    CHECK(vr.areas[0].accel.accel_g > 60.0);
    cu_verify_result_free(&vr);
    /* with the case too: the boxes agree, the verdict stays */
    vo.case_path = pu;
    CHECK_INT(cu_adapt_verify(back, NULL, NULL, &vo, &vr, &err), CU_OK);
    CHECK_INT(vr.box_ok, 1);
    CHECK_INT(vr.verdict, CU_VERIFY_FAIL);
    cu_verify_result_free(&vr);
    /* and with a case of another box: reported */
    const char *pw = write_case("pbox-v-wider", PINNED, 11.9,
                                "  uncertainty:\n    robust: {levels: 2}\n    parameters:\n"
                                "      - {key: cushion.vents.discharge_coefficient, distribution: uniform, min: 0.5, "
                                "max: 0.66, provenance: assumed, reason: 'wider'}\n");
    vo.case_path = pw;
    CHECK_INT(cu_adapt_verify(back, NULL, NULL, &vo, &vr, &err), CU_OK);
    CHECK_INT(vr.box_ok, 0);
    CHECK(strstr(vr.box_note, "not the case's") != NULL);
    cu_verify_result_free(&vr);
out:
    cu_adapt_table_free(t);
    cu_adapt_table_free(back);
    free(t), free(back), free(c), free(cu);
}

/* ---- the local search ---------------------------------------------------------------------- */

const char *tst_write_pocket_case(const char *name, int local_evals, double margin, int n_mass, char *path,
                                  size_t len)
{
    char cwd[900], lim[128] = "";
    if (!getcwd(cwd, sizeof cwd)) {
        tst_fail(__FILE__, __LINE__, "getcwd failed"); /* a test that cannot set up fails */
        return NULL;
    }
    if (margin >= 0)
        snprintf(lim, sizeof lim, "  limits: {clearance_margin: %g m}\n", margin);
    snprintf(path, len, "%s/%s.yaml", tst_tmpdir(), name);
    FILE *f = fopen(path, "w");
    if (!f) {
        tst_fail(__FILE__, __LINE__, "cannot write %s", path);
        return NULL;
    }
    fprintf(f,
            "adapt:\n  name: %s\n  cushion: %s/tests/data/sp16-cushion-pocket.yaml\n"
            "  standard: %s/standards/din14151-3.yaml\n  impactor: {shape: sphere, radius: 0.3 m}\n"
            "  position: centre\n  domain: {mass: {min: 45 kg, max: 55 kg}, velocity: {min: 14 m/s, max: 15 m/s}}\n"
            "  errors: {mass: 10 kg, velocity: 0.7 m/s}\n  areas: {mass: %d, velocity: 1}\n%s"
            "  uncertainty:\n    robust: {levels: 2, local_evaluations: %d}\n    parameters:\n"
            "      - {key: cushion.bulkhead.opening_area, distribution: uniform, min: 0.005 m^2, max: 0.115 m^2, "
            "provenance: assumed, reason: 'test: a pocket inside the box'}\n",
            name, cwd, cwd, n_mass, lim, local_evals);
    fclose(f);
    return path;
}

/* One area of the pocket case (tst_write_pocket_case); the path in a buffer of its own per call
 * site's name, valid until the next call. */
static const char *write_pocket_case(const char *name, int local_evals, double margin)
{
    static char path[1024];
    return tst_write_pocket_case(name, local_evals, margin, 1, path, sizeof path);
}

/* adapt's own check of the fixed vent at bulkhead opening x: the smallest clearance over the box */
static double clearance_at(const cu_adapt_case *c, const cu_adapt_robust_result *r, double x)
{
    cu_scene *s = malloc(sizeof *s);
    cu_adapt_robust_result *T = malloc(sizeof *T);
    double v = NAN;
    if (s && T) {
        cu_adapt_unc_scene(&c->uncert, &x, &c->base, s);
        cu_adapt_ws *w = cu_adapt_ws_alloc(s, &c->limits, &c->opts);
        int viol;
        cu_error err;
        cu_error_clear(&err);
        if (w && cu_adapt_check_setting(w, r->area_m2, &r->box, &r->accel_box, T, &viol, &err) == CU_OK)
            v = T->clearance.value;
        cu_adapt_ws_free(w);
    }
    free(s);
    free(T);
    return v;
}

TEST(adapt_local_search_finds_the_pocket_the_grid_misses)
{
    cu_adapt_case *c = calloc(1, sizeof *c), *cg = calloc(1, sizeof *cg);
    cu_adapt_table *t = calloc(1, sizeof *t), *tg = calloc(1, sizeof *tg);
    char grid_only[1100];
    const char *pg = write_pocket_case("pocket-grid", 0, -1);
    snprintf(grid_only, sizeof grid_only, "%s", pg ? pg : "");
    const char *pl = write_pocket_case("pocket-local", 12, -1);
    if (!pg || !pl || !table_of(grid_only, cg, tg) || !table_of(pl, c, t))
        goto out;
    const cu_adapt_robust_result *r = &t->areas[0].r, *rg = &tg->areas[0].r;
    const cu_adapt_unc_area *ua = &t->unc->areas[0], *ug = &tg->unc->areas[0];
    /* with the standard's margin (0 m) the pocket keeps the clearance, but the inspection before
     * writing -- verify's own search over the box, whatever local_evaluations says -- meets a
     * point inside the box where the clearance has no error bar (INCONCLUSIVE,
     * test_verify_search.c): neither table prints the vent safe */
    CHECK_INT(r->feasible, 0);
    CHECK_INT(rg->feasible, 0);
    CHECK(strstr(ua->inspect_denied, "of the inspector's search") != NULL);
    CHECK(strstr(ug->inspect_denied, "of the inspector's search") != NULL);
    /* brute force: adapt's own check of the setting at 45 bulkhead openings over the box */
    double scan_min = INFINITY, scan_at = NAN, ends = fmin(clearance_at(c, r, 0.005), clearance_at(c, r, 0.115));
    for (int k = 0; k <= 44; k++) {
        double x = 0.005 + 0.0025 * k, v = clearance_at(c, r, x);
        if (!(v >= scan_min)) {
            scan_min = v;
            scan_at = x;
        }
    }
    printf("  clearance: grid (the box's ends) %.4f m, fine scan %.4f m at %.4f m^2, local search %.4f m at %.5f m^2\n",
           ends, scan_min, scan_at, ua->local[1].value, ua->local[1].x[0]);
    /* without adapt's local search the grid sees the ends only; the table states what its
     * inspection's search found beyond them, the pocket, at a point of that search */
    CHECK_INT(ug->local[1].searched, 0);
    CHECK(ug->inspect_search_points > 0);
    CHECK(rg->clearance.value < ends - 0.1);
    CHECK(ug->clearance.value == rg->clearance.value);
    CHECK_INT(ug->clearance.point, -1);
    CHECK(tst_in_pocket(ug->clearance.x[0]));
    CHECK(scan_min < ends - 0.1);                /* the pocket is there, and deep */
    CHECK(tst_in_pocket(scan_at));
    /* the local search from the grid's worst point finds it, and the table states it */
    CHECK_INT(ua->local[1].searched, 1);
    CHECK_REL(ua->local[1].start_value, ends, 1e-9);
    CHECK(ua->local[1].value < ends - 0.1);
    CHECK(fabs(ua->local[1].value - scan_min) < 0.02);
    CHECK(r->clearance.value <= ua->local[1].value); /* or the inspection's, where it found worse */
    CHECK(ua->clearance.value == r->clearance.value);
    CHECK_INT(ua->clearance.point, -1);
    CHECK(tst_in_pocket(ua->clearance.x[0]));
    CHECK(tst_in_pocket(ua->local[1].x[0]));
    /* it is a worst case of the box: no scan point is worse by more than the scan's resolution */
    CHECK(r->clearance.value >= scan_min - 0.02);
out:
    cu_adapt_table_free(t);
    cu_adapt_table_free(tg);
    free(t), free(tg), free(c), free(cg);
}

TEST(adapt_local_search_point_that_fails_joins_the_set)
{
    /* a clearance margin of 0.7 m: the box's ends keep it (0.83, 0.88 m), the pocket does not;
     * adapt's grid alone finds the fixed vent safe (its inspection does not), the local search
     * finds the pocket, the point joins the set, has no setting of its own (the vent is fixed)
     * and the area has none */
    cu_adapt_case *c = calloc(1, sizeof *c), *cg = calloc(1, sizeof *cg);
    cu_adapt_table *t = calloc(1, sizeof *t), *tg = calloc(1, sizeof *tg);
    char grid_only[1100];
    const char *pg = write_pocket_case("pocket-margin-grid", 0, 0.7);
    snprintf(grid_only, sizeof grid_only, "%s", pg ? pg : "");
    const char *pl = write_pocket_case("pocket-margin-local", 12, 0.7);
    if (!pg || !pl || !table_of(grid_only, cg, tg) || !table_of(pl, c, t))
        goto out;
    /* the grid's setting is unsafe in the pocket; adapt's inspection, which searches the box as
     * verify does, gives it no safe setting even without adapt's own search */
    CHECK(clearance_at(cg, &tg->areas[0].r, 0.055) < 0.7);
    CHECK_INT(tg->areas[0].r.feasible, 0);
    CHECK(strstr(tg->unc->areas[0].inspect_denied, "of the inspector's search") != NULL);
    const cu_adapt_unc_area *ua = &t->unc->areas[0];
    CHECK_INT(t->areas[0].r.feasible, 0);
    CHECK_INT(t->areas[0].r.printed.ok, 0);
    CHECK_INT(ua->n_added, 1);
    CHECK(tst_in_pocket(ua->added_x[0][0]));
    CHECK_INT(ua->deciding_point, ua->n_points - 1); /* the added point has no setting */
    CHECK(!isfinite(ua->own_area_m2[ua->n_points - 1]));
    /* the written table lists the point; verify of the table fails the area */
    CHECK(t->pbox && t->pbox->n_points == t->pbox->n_grid_points + 1);
out:
    cu_adapt_table_free(t);
    cu_adapt_table_free(tg);
    free(t), free(tg), free(c), free(cg);
}
