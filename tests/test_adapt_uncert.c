/* test_adapt_uncert.c -- the settings table over the cushion's parameter uncertainty (issue 13,
 * adapt_uncert.h): a +-10 % vent discharge coefficient makes an area of the 1:2 demonstrator
 * infeasible that is feasible for the nominal cushion, as a brute-force scan says; and a table
 * made with the uncertainty keeps the limits at parameter points drawn inside the box, checked by
 * plain simulations (not adapt's search). */
#include "tst.h"

#include "adapt.h"
#include "adapt_case.h"
#include "adapt_run.h"
#include "adapt_table.h"
#include "adapt_uncert.h"
#include "simulate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The demonstrator cushion at the geometric funnel slope 1 (the bundled file carries the
 * FEM-calibrated 1.07): the area below was chosen where that cushion sits just under its limit
 * (59.65 g against 60 g), which the softer calibrated cushion does not (54.4 g). */
static const char *demo_cushion_slope1(void)
{
    static char path[1024];
    snprintf(path, sizeof path, "%s/demonstrator-cushion-slope1.yaml", tst_tmpdir());
    FILE *in = fopen("cases/demonstrator/cushion.yaml", "r"), *out = fopen(path, "w");
    int found = 0;
    char line[1024];
    while (in && out && fgets(line, sizeof line, in)) {
        if (strncmp(line, "  top_sheet:", 12) == 0) {
            fputs("  top_sheet: {funnel_slope: 1}\n", out);
            found = 1;
        } else {
            fputs(line, out);
        }
    }
    if (in)
        fclose(in);
    if (out)
        fclose(out);
    if (!found)
        tst_fail(__FILE__, __LINE__, "cases/demonstrator/cushion.yaml has no top_sheet line to set");
    return path;
}

/* One area of the demonstrator (plate, centre) at 17-21 kg and 9 m/s to vmax; with the vent
 * discharge coefficient uniform on [0.54, 0.66] when cd is set. */
static const char *write_adapt_case(const char *name, double vmax, int cd)
{
    static char path[1024];
    char cwd[900];
    if (!getcwd(cwd, sizeof cwd))
        return NULL;
    const char *cushion = demo_cushion_slope1();
    snprintf(path, sizeof path, "%s/%s.yaml", tst_tmpdir(), name);
    FILE *f = fopen(path, "w");
    if (!f)
        return NULL;
    fprintf(f,
            "adapt:\n  name: %s\n  cushion: %s\n"
            "  standard: %s/standards/paper-demonstrator.yaml\n"
            "  impactor: {shape: plate, width: 0.25 m, length: 0.25 m}\n  position: centre\n"
            "  domain: {mass: {min: 17 kg, max: 21 kg}, velocity: {min: 9 m/s, max: %g m/s}}\n"
            "  errors: {mass: 2.5 kg, velocity: 0.5 m/s}\n  areas: {mass: 1, velocity: 1}\n",
            name, cushion, cwd, vmax);
    if (cd)
        fprintf(f, "  uncertainty:\n    robust: {levels: 2}\n    parameters:\n"
                   "      - {key: cushion.vents.discharge_coefficient, distribution: uniform, min: 0.54, max: 0.66, "
                   "provenance: assumed, reason: 'fabric vents, +-10 %%'}\n");
    fclose(f);
    return path;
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
