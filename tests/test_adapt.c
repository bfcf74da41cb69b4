/* test_adapt.c -- adaptive vent settings (paper Eq. 2-4): the optimiser against brute force, the
 * robust setting against a dense check of its box, the lookup rule, the table file, and the
 * three verbs (adapt, verify, lookup).  The 1:2 demonstrator with the wide vent range
 * (cases/demonstrator/cushion-wide-vents.yaml) is used: its clip force has interior minima and
 * ground contact bounds the vent for heavy fast spheres, so every branch of the method is hit. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "adapt.h"
#include "adapt_run.h"
#include "adapt_table.h"
#include "simulate.h"
#include "tst.h"
#include "tst_adapt.h"

#define WIDE "cases/demonstrator/cushion-wide-vents.yaml"

int tst_adapt_wide_scene(cu_scene *s, int plate, double from_wall_m)
{
    memset(s, 0, sizeof *s);
    cu_ambient_default(&s->ambient);
    cu_solver_default(&s->solver);
    cu_error err;
    if (cu_cushion_load(WIDE, &s->cushion, &s->ambient, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "cannot load %s: %s", WIDE, err.message);
        return -1;
    }
    snprintf(s->name, sizeof s->name, "test");
    if (plate) {
        s->impactor.shape = CU_SHAPE_PLATE;
        s->impactor.width_m = s->impactor.length_m = 0.25;
    } else {
        s->impactor.shape = CU_SHAPE_SPHERE;
        s->impactor.radius_m = 0.1;
    }
    s->impactor.mass_kg = 10.0;
    s->drop_kind = CU_DROP_VELOCITY;
    s->drop_value = s->impact_velocity_m_s = 7.0;
    s->vent_area_m2 = s->cushion.vent_area_min_m2;
    s->ground_friction = 0.3;
    if (from_wall_m > 0)
        s->pos_x_m = 0.5 * s->cushion.width_m - from_wall_m;
    return 0;
}

/* Brute force: a dense scan upwards from A_min to the first vent that violates a constraint
 * (the safe interval of adapt.h), the smallest clip force on it. */
static double brute_force(cu_adapt_ws *w, const cu_scene *s, double m, double v, int n, double *A_best)
{
    double best = INFINITY, a0 = s->cushion.vent_area_min_m2, a1 = s->cushion.vent_area_max_m2;
    cu_error err;
    *A_best = NAN;
    for (int i = 0; i <= n; i++) {
        double A = a0 + (a1 - a0) * i / n;
        cu_adapt_eval e;
        if (cu_adapt_evaluate(w, A, m, v, CU_ADAPT_INNER, &e, &err) != CU_OK)
            return NAN;
        if (!(e.status == CU_OK && e.clear_ok && e.tip_ok))
            break;
        if (e.clip_force_N < best) {
            best = e.clip_force_N;
            *A_best = A;
        }
    }
    return best;
}

/* The Eq. 2 points of the tests below: two interior minima, one at the edge of ground contact,
 * one fully open. */
typedef struct {
    int plate;
    double m, v;
    int at_ground_edge; /* the optimum sits where ground contact starts */
} eq2_pt;
static const eq2_pt eq2_pts[] = {{0, 25, 15, 1}, {0, 10, 8, 0}, {1, 12, 7, 0}, {1, 5, 15, 0}};

/* A workspace for Eq. 2 on s at the default limits, without the final check, refining to
 * refine_res (0: the table's exact refinement); NULL fails the test. */
static cu_adapt_ws *eq2_ws(const cu_scene *s, double refine_res)
{
    cu_adapt_limits lim;
    cu_adapt_limits_default(&lim);
    cu_adapt_opts o;
    cu_adapt_opts_default(&o);
    CHECK(o.refine_res == 0.0); /* a table's settings are refined to xtol, vents anywhere */
    o.final_check = 0;
    o.refine_res = refine_res;
    cu_adapt_ws *w = cu_adapt_ws_alloc(s, &lim, &o);
    CHECK(w != NULL);
    return w;
}

TEST(adapt_eq2_optimum_matches_dense_scan)
{
    const size_t n_pts = sizeof eq2_pts / sizeof eq2_pts[0];
    for (size_t k = 0; k < n_pts; k++) {
        const eq2_pt *pt = &eq2_pts[k];
        cu_scene s;
        if (tst_adapt_wide_scene(&s, pt->plate, 0))
            return;
        cu_adapt_ws *w = eq2_ws(&s, 0.0);
        cu_adapt_optimum r;
        cu_error err;
        if (!w)
            return;
        CHECK_INT(cu_adapt_optimal(w, pt->m, pt->v, &r, &err), CU_OK);
        double Ab, Fb = brute_force(w, &s, pt->m, pt->v, 400, &Ab);
        CHECK(r.feasible);
        CHECK(r.at.clear_ok && r.at.tip_ok);
        /* never worse than the dense scan by more than 0.5 %, and the scan cannot beat it either */
        CHECK_REL(r.at.clip_force_N, Fb, 0.005);
        CHECK(r.at.clip_force_N <= Fb * 1.005);
        if (pt->at_ground_edge) {
            CHECK_INT(r.governing, CU_GOV_GROUND);
            /* just above the optimum the sphere reaches the ground */
            cu_adapt_eval e;
            CHECK_INT(cu_adapt_evaluate(w, r.area_m2 + 0.002, pt->m, pt->v, CU_ADAPT_INNER, &e, &err), CU_OK);
            CHECK(e.ground_contact);
            CHECK(r.area_m2 < r.bound_m2 + 1e-12);
        } else {
            CHECK(r.governing != CU_GOV_GROUND && r.governing != CU_GOV_INFEASIBLE);
        }
        cu_adapt_ws_free(w);
    }
}

/* The maps' and studies' Eq. 2 refines to the figures' resolution (CU_ADAPT_FIGURE_RES) on a grid
 * a quarter of it apart: the figure must stay the optimum the table's refinement finds -- the
 * same governing constraint, the clip force within the loops' own noise (REFINE_GAIN x inner_rtol
 * = 1e-5) of it, never past the boundary -- for fewer runs.  The points of the dense-scan test. */
TEST(adapt_eq2_figures_resolution_finds_the_tables_refinements_optimum)
{
    long sims[2] = {0, 0};
    for (size_t k = 0; k < sizeof eq2_pts / sizeof eq2_pts[0]; k++) {
        cu_scene s;
        if (tst_adapt_wide_scene(&s, eq2_pts[k].plate, 0))
            return;
        cu_adapt_optimum r[2];
        for (int g = 0; g < 2; g++) {
            cu_adapt_ws *w = eq2_ws(&s, g ? CU_ADAPT_FIGURE_RES : 0.0);
            cu_error err;
            if (!w)
                return;
            CHECK_INT(cu_adapt_optimal(w, eq2_pts[k].m, eq2_pts[k].v, &r[g], &err), CU_OK);
            sims[g] += r[g].sims;
            cu_adapt_ws_free(w);
        }
        CHECK(r[1].feasible);
        CHECK_INT(r[1].governing, r[0].governing);
        CHECK(r[1].at.clear_ok && r[1].at.tip_ok);
        CHECK(r[1].area_m2 <= r[1].bound_m2);
        CHECK_REL(r[1].at.clip_force_N, r[0].at.clip_force_N, 1e-5);
    }
    printf("  Eq. 2 at 4 points: %ld runs at the figures' resolution, %ld at the table's\n", sims[1], sims[0]);
    CHECK(sims[1] < sims[0]);
}

TEST(adapt_eq2_respects_the_stability_margin)
{
    /* 25 cm from the wall: choose the stability limit between the margins at the two ends of
     * the vent range, so that tip-over decides, and check the optimum keeps it */
    cu_scene s;
    if (tst_adapt_wide_scene(&s, 0, 0.25))
        return;
    /* a vertical load inside the base cannot lift a rigid cushion (docs/model.md Sec. 11): the
     * jumper's horizontal speed is what tip-over acts on here */
    s.horizontal_velocity_m_s = 2.0;
    cu_adapt_limits lim;
    cu_adapt_limits_default(&lim);
    cu_adapt_opts o;
    cu_adapt_opts_default(&o);
    o.final_check = 0;
    double m = 15, v = 10;
    cu_adapt_ws *w0 = cu_adapt_ws_alloc(&s, &lim, &o);
    cu_adapt_eval lo, hi;
    cu_error err;
    CHECK_INT(cu_adapt_evaluate(w0, s.cushion.vent_area_min_m2, m, v, CU_ADAPT_INNER, &lo, &err), CU_OK);
    CHECK_INT(cu_adapt_evaluate(w0, s.cushion.vent_area_max_m2, m, v, CU_ADAPT_INNER, &hi, &err), CU_OK);
    cu_adapt_ws_free(w0);
    CHECK(isfinite(lo.stability_margin) && lo.stability_margin > hi.stability_margin);
    lim.stability_margin = 0.5 * (lo.stability_margin + hi.stability_margin);
    cu_adapt_ws *w = cu_adapt_ws_alloc(&s, &lim, &o);
    cu_adapt_optimum r;
    CHECK_INT(cu_adapt_optimal(w, m, v, &r, &err), CU_OK);
    CHECK(r.feasible);
    CHECK(r.at.stability_margin >= lim.stability_margin);
    if (r.governing == CU_GOV_TIP) {
        cu_adapt_eval e;
        CHECK_INT(cu_adapt_evaluate(w, r.area_m2 + 0.002, m, v, CU_ADAPT_INNER, &e, &err), CU_OK);
        CHECK(e.stability_margin < lim.stability_margin);
    } else {
        /* otherwise the objective's own minimum lies inside the stable vents */
        CHECK_INT(r.governing, CU_GOV_OBJECTIVE);
    }
    double Ab, Fb = brute_force(w, &s, m, v, 400, &Ab);
    CHECK(r.at.clip_force_N <= Fb * 1.005);
    cu_adapt_ws_free(w);
}

TEST(adapt_robust_setting_never_reaches_the_ground_in_its_box)
{
    cu_scene s;
    if (tst_adapt_wide_scene(&s, 0, 0))
        return;
    cu_adapt_limits lim;
    cu_adapt_limits_default(&lim);
    cu_adapt_opts o;
    cu_adapt_opts_default(&o);
    cu_adapt_ws *w = cu_adapt_ws_alloc(&s, &lim, &o);
    cu_adapt_box b = {19.5, 25.5, 12.5, 15.5};
    cu_adapt_robust_result r;
    cu_error err;
    CHECK_INT(cu_adapt_robust(w, &b, NULL, &r, &err), CU_OK);
    CHECK(r.feasible && r.converged && r.final_safe);
    CHECK_INT(r.governing, CU_GOV_GROUND); /* the heavy fast corner bounds the vent */
    cu_adapt_ws_free(w);
    /* dense check at the scene's own settings, independent of the optimiser's cache */
    int n = 9, contacts = 0;
    double worst_F = 0, min_clear = INFINITY;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            cu_scene t = s;
            t.impactor.mass_kg = b.m_lo + (b.m_hi - b.m_lo) * i / (n - 1);
            t.impact_velocity_m_s = t.drop_value = b.v_lo + (b.v_hi - b.v_lo) * j / (n - 1);
            t.vent_area_m2 = r.area_m2;
            cu_sim_opts so = {0, 0.0};
            cu_sim_result res;
            CHECK_INT(cu_simulate(&t, &so, &res, NULL, &err), CU_OK);
            contacts += res.ground_contact;
            worst_F = fmax(worst_F, res.clip3ms_force_N);
            min_clear = fmin(min_clear, res.min_clearance_m);
        }
    CHECK_INT(contacts, 0);
    CHECK(min_clear >= 0.0);
    /* the stated worst case is the worst the dense check sees (to the search's tolerance) */
    CHECK(worst_F <= r.force.value * (1 + 1e-4));
    CHECK(r.clearance.value <= min_clear + 1e-4);
}

/* A case struct for synthetic tables (no simulation). */
static void synthetic_case(cu_adapt_case *c)
{
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "synthetic");
    snprintf(c->path, sizeof c->path, "synthetic.yaml");
    if (tst_adapt_wide_scene(&c->base, 1, 0))
        return;
    cu_adapt_limits_default(&c->limits);
    c->limits.accel_limit_g = 60;
    snprintf(c->limits_source, sizeof c->limits_source, "test");
    snprintf(c->position_text, sizeof c->position_text, "centre");
    cu_adapt_opts_default(&c->opts);
    c->mass_min_kg = 5;
    c->mass_max_kg = 25;
    c->vel_min_m_s = 5;
    c->vel_max_m_s = 15;
    c->delta_kg = 2.5;
    c->epsilon_m_s = 0.5;
    c->n_mass_areas = c->n_vel_areas = 5;
}

/* Fill every area with a made-up setting and a 2 x 2 grid over its box. */
static void synthetic_settings(cu_adapt_table *t)
{
    int na = t->n_mass_areas * t->n_vel_areas;
    for (int i = 0; i < na; i++) {
        cu_adapt_area *a = &t->areas[i];
        cu_adapt_robust_result *r = &a->r;
        /* printed openings with one decimal (the wide-vent cushion: 0-0.4 m^2) */
        r->printed.ok = 1;
        r->printed.digits = 1;
        r->printed.percent = 25.0 + 2.5 * a->k + 0.7 * a->l + 0.1 * ((a->k * 7 + a->l * 3) % 5);
        r->area_m2 = 0.4 * r->printed.percent / 100.0;
        r->opening = r->area_m2 / 0.4;
        r->feasible = r->converged = r->final_safe = 1;
        r->governing = CU_GOV_OBJECTIVE;
        r->bound_m2 = 0.4;
        r->grid_n = 2;
        r->grid_mass_kg[0] = a->box.m_lo;
        r->grid_mass_kg[1] = a->box.m_hi;
        r->grid_velocity_m_s[0] = a->box.v_lo;
        r->grid_velocity_m_s[1] = a->box.v_hi;
        for (int p = 0; p < 2; p++)
            for (int q = 0; q < 2; q++) {
                r->grid_force_N[p][q] = 100 * r->grid_mass_kg[p] * r->grid_velocity_m_s[q];
                r->grid_accel_g[p][q] = 2 * r->grid_velocity_m_s[q];
                r->grid_clearance_m[p][q] = 0.5 - 0.01 * r->grid_mass_kg[p];
                r->grid_stability[p][q] = NAN;
            }
        cu_adapt_worst *ws[4] = {&r->force, &r->accel, &r->clearance, &r->stability};
        for (int q = 0; q < 4; q++) {
            ws[q]->value = q == 3 ? NAN : 1.0 + q;
            ws[q]->error = q == 3 ? NAN : 1e-6;
            ws[q]->mass_kg = q == 3 ? NAN : a->box.m_hi;
            ws[q]->velocity_m_s = q == 3 ? NAN : a->box.v_hi;
            ws[q]->end = q == 3 ? -1 : CU_END_REST;
        }
    }
    t->passive.mass_kg = 25;
    t->passive.velocity_m_s = 15;
    t->passive.opt.area_m2 = 0.3;
    t->passive.opt.opening = 0.75;
    t->passive.opt.feasible = 1;
    t->passive.opt.final.clip_force_N = 12000;
    t->passive.opt.final.err_force_N = t->passive.opt.final.err_accel_g = NAN;
    t->passive.opt.final.err_clearance_m = t->passive.opt.final.stability_margin = NAN;
}

TEST(adapt_lookup_rule_smallest_vent_of_the_overlapping_areas)
{
    cu_adapt_case *c = malloc(sizeof *c);
    cu_adapt_table *t = malloc(sizeof *t);
    cu_error err;
    synthetic_case(c);
    CHECK_INT(cu_adapt_table_init(t, c, 0, 0, &err), CU_OK);
    synthetic_settings(t);
    /* mass edges 5, 9, 13, ...; velocity edges 5, 7, 9, ...: (9, 7) is a corner of four areas */
    cu_adapt_lookup_result r;
    CHECK_INT(cu_adapt_table_lookup(t, 9.0, 7.0, &r), 0);
    CHECK_INT(r.n_in, 4);
    double amin = INFINITY;
    for (int i = 0; i < r.n_in; i++)
        amin = fmin(amin, t->areas[r.in[i]].r.area_m2);
    CHECK(r.area_m2 == amin);
    CHECK(r.area_m2 == t->areas[0].r.area_m2); /* area (1,1) has the smallest of the four */
    /* the areas are 4 kg wide and the mass error 2.5 kg: (19, 12) lies in three boxes along the
     * mass (k = 2, 3, 4) and one along the speed; the smallest of the three vents is chosen */
    CHECK_INT(cu_adapt_table_lookup(t, 19.0, 12.0, &r), 0);
    CHECK_INT(r.n_in, 3);
    CHECK_INT(r.core, 3 * 5 + 3);
    int want = 2 * 5 + 3;
    for (int k = 3; k <= 4; k++)
        if (t->areas[k * 5 + 3].r.area_m2 < t->areas[want].r.area_m2)
            want = k * 5 + 3;
    CHECK_INT(r.chosen, want);
    CHECK(!r.error_box_inside);
    /* near a corner of the domain, away from the inner edges: one area, the error box inside it */
    CHECK_INT(cu_adapt_table_lookup(t, 5.5, 6.0, &r), 0);
    CHECK_INT(r.n_in, 1);
    CHECK_INT(r.chosen, 0);
    CHECK(r.error_box_inside);
    /* near one edge only: two areas, the smaller vent wins even though the core is the other */
    CHECK_INT(cu_adapt_table_lookup(t, 12.0, 12.0, &r), 0);
    CHECK_INT(r.n_in, 2);
    CHECK_INT(r.core, 1 * 5 + 3);
    CHECK_INT(r.chosen, 1 * 5 + 3);
    CHECK_INT(cu_adapt_table_lookup(t, 14.0, 12.0, &r), 0);
    CHECK_INT(r.n_in, 2);
    CHECK_INT(r.core, 2 * 5 + 3);
    CHECK_INT(r.chosen, 1 * 5 + 3);
    /* interpolation in the chosen area's grid reproduces a bilinear field exactly */
    const cu_adapt_area *a = &t->areas[r.chosen];
    CHECK_REL(r.force_N, 100 * 14.0 * 12.0, 1e-12);
    CHECK(a->box.m_hi >= 14.0);
    /* outside the domain: refused, with the smallest vent as the fallback */
    CHECK_INT(cu_adapt_table_lookup(t, 26.0, 10.0, &r), -1);
    CHECK(!r.in_domain);
    CHECK(r.fallback_area_m2 == cu_adapt_table_min_area(t));
    CHECK_INT(cu_adapt_table_lookup(t, 10.0, 4.9, &r), -1);
    cu_adapt_table_free(t);
    free(t);
    free(c);
}

TEST(adapt_table_file_round_trip_is_exact)
{
    cu_adapt_case *c = malloc(sizeof *c);
    cu_adapt_table *t = malloc(sizeof *t), *u = malloc(sizeof *u);
    cu_error err;
    synthetic_case(c);
    CHECK_INT(cu_adapt_table_init(t, c, 3, 2, &err), CU_OK);
    synthetic_settings(t);
    t->areas[1].r.area_m2 = 0.1 / 3.0; /* a number that needs all 17 digits */
    t->solver.max_step_auto = 1; /* read back as written; absent, it reads 0 (below) */
    char p1[1200], p2[1200];
    snprintf(p1, sizeof p1, "%s/adapt-rt1.yaml", tst_tmpdir());
    snprintf(p2, sizeof p2, "%s/adapt-rt2.yaml", tst_tmpdir());
    CHECK_INT(cu_adapt_table_save(p1, t, &err), CU_OK);
    CHECK_INT(cu_adapt_table_read(p1, u, &err), CU_OK);
    CHECK_INT(u->n_mass_areas, 3);
    CHECK_INT(u->n_vel_areas, 2);
    CHECK(u->areas[1].r.area_m2 == 0.1 / 3.0);
    CHECK_INT(u->solver.max_step_auto, t->solver.max_step_auto);
    CHECK(isnan(u->areas[0].r.stability.value));
    CHECK(isinf(u->limits.accel_limit_g) == 0 && u->limits.accel_limit_g == 60);
    CHECK_INT(cu_adapt_table_save(p2, u, &err), CU_OK);
    char buf[512];
    CHECK_INT(tst_run(buf, sizeof buf, "cmp '%s' '%s'", p1, p2), 0);
    /* a table written before the cap could widen does not name the flag: its runs had it unwidened */
    char p3[1200];
    snprintf(p3, sizeof p3, "%s/adapt-rt3.yaml", tst_tmpdir());
    CHECK_INT(tst_run(buf, sizeof buf, "grep -v 'max_step_auto:' '%s' > '%s'", p1, p3), 0);
    cu_adapt_table_free(u);
    CHECK_INT(cu_adapt_table_read(p3, u, &err), CU_OK);
    CHECK_INT(u->solver.max_step_auto, 0);
    cu_adapt_table_free(t);
    cu_adapt_table_free(u);
    free(t);
    free(u);
    free(c);
}

TEST(adapt_lookup_cli_refuses_outside_the_domain)
{
    cu_adapt_case *c = malloc(sizeof *c);
    cu_adapt_table *t = malloc(sizeof *t);
    cu_error err;
    synthetic_case(c);
    CHECK_INT(cu_adapt_table_init(t, c, 0, 0, &err), CU_OK);
    synthetic_settings(t);
    char path[1200], buf[8192];
    snprintf(path, sizeof path, "%s/adapt-lookup.yaml", tst_tmpdir());
    CHECK_INT(cu_adapt_table_save(path, t, &err), CU_OK);
    const char *bin = tst_cushion_bin();
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' lookup --table '%s' --mass 14kg --velocity 12m/s 2>&1", bin, path), 0);
    CHECK(strstr(buf, "opening") != NULL);
    CHECK(strstr(buf, "(2,4)") != NULL);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' lookup --table '%s' --mass 40kg --velocity 12m/s 2>&1", bin, path), 1);
    CHECK(strstr(buf, "REFUSED") != NULL && strstr(buf, "outside the table's domain") != NULL);
    CHECK(strstr(buf, "fallback") != NULL);
    /* a drop height: 0.85 m cushion, v = sqrt(2 g (h - H)); 60 m is far too fast for 15 m/s */
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' lookup --table '%s' --mass 10kg --height 60m 2>&1", bin, path), 1);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' lookup --table '%s' --mass 10kg --height 5m 2>&1", bin, path), 0);
    /* another impact point than the table's */
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' lookup --table '%s' --mass 10kg --velocity 8m/s --from-wall 25cm 2>&1",
                      bin, path),
              1);
    CHECK(strstr(buf, "REFUSED") != NULL);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' lookup --table '%s' --mass 10kg 2>&1", bin, path), 2);
    cu_adapt_table_free(t);
    free(t);
    free(c);
}

/* path relative to the working directory (the repository) made absolute */
static const char *abs_path(const char *rel, char *buf, size_t size)
{
    char cwd[2048];
    if (!getcwd(cwd, sizeof cwd))
        return NULL;
    snprintf(buf, size, "%s/%s", cwd, rel);
    return buf;
}

/* A small case file for the CLI tests: coarse searches.  sphere: heavy and fast, where ground
 * contact bounds the vent; else a plate at moderate speed (an interior optimum). */
static int write_small_case(const char *path, int maps, int sphere)
{
    char cushion[4096];
    if (!abs_path(WIDE, cushion, sizeof cushion))
        return -1;
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fprintf(f,
            "adapt:\n"
            "  name: test case\n"
            "  cushion: %s\n"
            "  impactor: %s\n"
            "  domain: %s\n"
            "  errors: {mass: 1 kg, velocity: 0.25 m/s}\n"
            "  areas: {mass: %d, velocity: 1}\n"
            "  limits: {acceleration: 60 g, clearance_margin: 0 m}\n"
            "  optimiser: {inner_grid: 3, inner_maxeval: 6, scan_points: 7}\n"
            "  maps: {mass_points: %d, velocity_points: %d}\n",
            cushion, sphere ? "{shape: sphere, radius: 0.1 m}" : "{shape: plate, width: 0.25 m, length: 0.25 m}",
            sphere ? "{mass: {min: 21 kg, max: 24 kg}, velocity: {min: 13.5 m/s, max: 14.75 m/s}}"
                   : "{mass: {min: 10 kg, max: 14 kg}, velocity: {min: 6 m/s, max: 8 m/s}}",
            maps ? 2 : 1, maps ? 3 : 0, maps ? 3 : 0);
    if (maps)
        fprintf(f, "  sensitivity: {grid: {mass_points: 2, velocity_points: 2}, impactor: {shape: sphere, radius: 0.1 m}}\n");
    return fclose(f);
}

/* Copy src to dst with the first occurrence of "key: <value>" given a new value. */
static int edit_first(const char *src, const char *dst, const char *key, double old_v, double new_v)
{
    char buf[1024];
    return tst_run(buf, sizeof buf, "sed '0,/%s: %.17g/s//%s: %.17g/' '%s' > '%s.tmp' && mv '%s.tmp' '%s'", key, old_v,
                   key, new_v, src, dst, dst, dst);
}

TEST(adapt_verify_catches_a_tampered_table)
{
    char dir[1200], cas[1300], tab[1300], bad[1300], bad2[1300], buf[16384], cushion[4096];
    snprintf(dir, sizeof dir, "%s/adapt-verify", tst_tmpdir());
    snprintf(cas, sizeof cas, "%s/case.yaml", tst_tmpdir());
    snprintf(tab, sizeof tab, "%s/adaptation.yaml", dir);
    snprintf(bad, sizeof bad, "%s/t1/adaptation.yaml", dir);
    snprintf(bad2, sizeof bad2, "%s/t2/adaptation.yaml", dir);
    CHECK(abs_path(WIDE, cushion, sizeof cushion) != NULL);
    CHECK_INT(write_small_case(cas, 0, 1), 0);
    const char *bin = tst_cushion_bin();
    int rc = tst_run(buf, sizeof buf, "'%s' adapt '%s' --out '%s' --quiet 2>&1", bin, cas, dir);
    CHECK_INT(rc, 0);
    if (rc)
        return;
    rc = tst_run(buf, sizeof buf, "'%s' verify '%s' --cushion '%s' --grid 4 --quiet 2>&1", bin, tab, cushion);
    CHECK_INT(rc, 0); /* the honest table passes */
    cu_adapt_table t;
    cu_error err;
    CHECK_INT(cu_adapt_table_read(tab, &t, &err), CU_OK);
    const cu_adapt_robust_result *r = &t.areas[0].r;
    CHECK_INT(r->governing, CU_GOV_GROUND); /* so venting more than stated reaches the ground */
    /* the tampered setting is a printed one, so only the physics can catch it */
    cu_cushion cu;
    cu_ambient amb;
    cu_ambient_default(&amb);
    CHECK_INT(cu_cushion_load(WIDE, &cu, &amb, &err), CU_OK);
    double A = r->area_m2, p2 = round(1.1 * r->printed.percent), A2 = cu_adapt_printed_area(&cu, p2);
    CHECK(r->printed.ok && A2 < t.vent_area_max_m2 && A2 > A);
    CHECK_INT(tst_run(buf, sizeof buf, "mkdir -p '%s/t1' '%s/t2'", dir, dir), 0);
    /* 1: one area made to vent 10 % more, by hand */
    CHECK_INT(edit_first(tab, bad, "vent_area_m2", A, A2), 0);
    CHECK_INT(edit_first(bad, bad, "opening_percent", r->printed.percent, p2), 0);
    cu_adapt_table u;
    CHECK_INT(cu_adapt_table_read(bad, &u, &err), CU_OK);
    CHECK(u.areas[0].r.area_m2 == A2); /* the edit took */
    rc = tst_run(buf, sizeof buf, "'%s' verify '%s' --cushion '%s' --grid 4 2>&1", bin, bad, cushion);
    CHECK_INT(rc, 1);
    CHECK(strstr(buf, "FAIL") != NULL);
    /* 2: the same with the table's claims edited to match (clearance 0, a huge acceleration):
     * only verify's own search of the box can find the ground contact */
    CHECK_INT(edit_first(bad, bad2, "value_m", r->clearance.value, 0.0), 0);
    CHECK_INT(edit_first(bad2, bad2, "value_g", r->accel.value, 1000.0), 0);
    cu_adapt_table u2;
    CHECK_INT(cu_adapt_table_read(bad2, &u2, &err), CU_OK);
    CHECK(u2.areas[0].r.clearance.value == 0.0 && u2.areas[0].r.accel.value == 1000.0);
    rc = tst_run(buf, sizeof buf, "'%s' verify '%s' --cushion '%s' --grid 4 2>&1", bin, bad2, cushion);
    CHECK_INT(rc, 1);
    CHECK(strstr(buf, "ground contact") != NULL);
    /* the wrong cushion file is a provenance failure */
    rc = tst_run(buf, sizeof buf, "'%s' verify '%s' --cushion cases/demonstrator/cushion.yaml --grid 2 2>&1", bin, tab);
    CHECK_INT(rc, 1);
    CHECK(strstr(buf, "provenance: FAIL") != NULL);
    cu_adapt_table_free(&t);
    cu_adapt_table_free(&u);
    cu_adapt_table_free(&u2);
}

TEST(adapt_results_identical_for_any_jobs)
{
    char cas[1300], d1[1300], d2[1300], buf[8192];
    snprintf(cas, sizeof cas, "%s/case-jobs.yaml", tst_tmpdir());
    snprintf(d1, sizeof d1, "%s/adapt-j1", tst_tmpdir());
    snprintf(d2, sizeof d2, "%s/adapt-j2", tst_tmpdir());
    CHECK_INT(write_small_case(cas, 1, 0), 0);
    const char *bin = tst_cushion_bin();
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' adapt '%s' --jobs 1 --out '%s' --quiet 2>&1", bin, cas, d1), 0);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' adapt '%s' --jobs 2 --out '%s' --quiet 2>&1", bin, cas, d2), 0);
    const char *files[] = {"adaptation.yaml", "adaptation.json", "maps.csv", "sensitivity.csv"};
    for (int i = 0; i < 4; i++) {
        int rc = tst_run(buf, sizeof buf, "cmp '%s/%s' '%s/%s' 2>&1", d1, files[i], d2, files[i]);
        if (rc)
            tst_fail(__FILE__, __LINE__, "%s differs between --jobs 1 and --jobs 2: %s", files[i], buf);
    }
}

TEST(adapt_case_errors_point_at_the_key)
{
    char cas[1300], buf[8192];
    snprintf(cas, sizeof cas, "%s/case-bad.yaml", tst_tmpdir());
    FILE *f = fopen(cas, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    char cushion[4096];
    abs_path(WIDE, cushion, sizeof cushion);
    fprintf(f, "adapt:\n  cushion: %s\n  impactor: {shape: sphere, radius: 0.1 m, mass: 5 kg}\n", cushion);
    fclose(f);
    int rc = tst_run(buf, sizeof buf, "'%s' adapt '%s' --out '%s/x' 2>&1", tst_cushion_bin(), cas, tst_tmpdir());
    CHECK_INT(rc, 2);
    CHECK(strstr(buf, ":3:") != NULL && strstr(buf, "mass") != NULL);
    f = fopen(cas, "w");
    if (!f)
        return;
    fprintf(f, "adapt:\n  cushion: %s\n  impactor: {shape: sphere, radius: 0.1 m}\n", cushion);
    fclose(f);
    rc = tst_run(buf, sizeof buf, "'%s' adapt '%s' --out '%s/x' 2>&1", tst_cushion_bin(), cas, tst_tmpdir());
    CHECK_INT(rc, 2);
    CHECK(strstr(buf, "domain") != NULL);
}

TEST(adapt_limits_hold_the_strictest_clearance_and_stability_limit)
{
    /* two clearance (stability) limits: the larger margin is held, in either order */
    static cu_standard std;
    memset(&std, 0, sizeof std);
    std.gravity.value = 9.81;
    std.n_limits = 4;
    const double v[4] = {0.05, 0.02, 0.1, 0.3};
    const cu_limit_kind k[4] = {CU_LIM_CLEARANCE, CU_LIM_CLEARANCE, CU_LIM_STABILITY, CU_LIM_STABILITY};
    for (int i = 0; i < 4; i++) {
        std.limits[i].kind = k[i];
        std.limits[i].value = v[i];
        std.limits[i].lower = 1;
        std.limits[i].curve = -1;
        std.limits[i].deciding = std.limits[i].applies = 1;
    }
    cu_adapt_limits l;
    cu_error err;
    cu_error_clear(&err);
    CHECK(cu_adapt_limits_from_standard(&std, &l, &err) == CU_OK);
    CHECK_NEAR(l.clearance_margin_m, 0.05, 1e-15);
    CHECK_NEAR(l.stability_margin, 0.3, 1e-15);
}
