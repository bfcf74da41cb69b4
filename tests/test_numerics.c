/* test_numerics.c -- issue 6: stiff and extreme cases, error bars, stiffness switch, convergence. */
#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "convergence.h"
#include "simulate.h"
#include "scene_util.h"
#include "tst.h"

static int finite_or_nan_ok(const double v[CU_FIG_COUNT])
{
    for (int f = 0; f < CU_FIG_COUNT; f++)
        if (isinf(v[f]))
            return 0;
    return isfinite(v[CU_FIG_CLIP]) || v[CU_FIG_CLEARANCE] <= 1e-9; /* a clip exists unless cut by the ground */
}

TEST(extreme_cases_run_clean_and_methods_agree)
{
    DIR *d = opendir("tests/extreme");
    CHECK(d != NULL);
    if (!d)
        return;
    int n = 0;
    struct dirent *de;
    char names[64][256];
    while ((de = readdir(d)) && n < 64)
        if (strstr(de->d_name, ".yaml"))
            snprintf(names[n++], 256, "tests/extreme/%.200s", de->d_name);
    closedir(d);
    CHECK(n >= 20);
    for (int i = 0; i < n; i++) {
        cu_scene s;
        if (tst_load_scene(names[i], &s))
            continue;
        cu_sim_result ra, re, ri;
        cu_error e;
        /* auto must finish every case with the energy audit holding */
        s.solver.method = CU_METHOD_AUTO;
        cu_error_clear(&e);
        int st = cu_simulate(&s, NULL, &ra, NULL, &e);
        if (st != CU_OK) {
            tst_fail(__FILE__, __LINE__, "%s: auto failed: %s", names[i], e.message);
            continue;
        }
        double va[CU_FIG_COUNT], ve[CU_FIG_COUNT], vi[CU_FIG_COUNT];
        cu_fig_values(&ra, va);
        if (!finite_or_nan_ok(va))
            tst_fail(__FILE__, __LINE__, "%s: non-finite figure", names[i]);
        if (!(ra.energy_residual_rel < 1e-6))
            tst_fail(__FILE__, __LINE__, "%s: energy residual %.3g", names[i], ra.energy_residual_rel);
        /* an explicit and an implicit method agree within their tolerances */
        s.solver.max_steps = 400000;
        s.solver.method = CU_METHOD_RK8PD;
        cu_error_clear(&e);
        if (cu_simulate(&s, NULL, &re, NULL, &e) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "%s: rk8pd failed: %s", names[i], e.message);
            continue;
        }
        /* bsimp is run at 100x the tolerance: its error control delivers about that much less
         * than asked (docs/model.md, Solver) */
        s.solver.method = CU_METHOD_BSIMP;
        s.solver.rtol *= 0.01;
        cu_error_clear(&e);
        if (cu_simulate(&s, NULL, &ri, NULL, &e) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "%s: bsimp failed: %s", names[i], e.message);
            continue;
        }
        cu_fig_values(&re, ve);
        cu_fig_values(&ri, vi);
        CHECK_INT(re.end, ri.end);
        CHECK_INT(re.ground_contact, ri.ground_contact);
        for (int f = 0; f < CU_FIG_COUNT; f++) {
            if (isnan(ve[f]) && isnan(vi[f]))
                continue;
            double scale = cu_fig_scale(f, vi);
            /* rtol 1e-8 plus the floor of the 20 us metric sampling (~1e-7; HIC's sample-time
             * window ends ~1e-5) */
            double tol = (f == CU_FIG_HIC15 || f == CU_FIG_HIC36) ? 1e-4 : 1e-5;
            /* Accelerations also get 1 milli-g absolute: in the stiff free fall (huge vents) the
             * whole pulse is 0.004 g of pressure noise, and the implicit method's large steps
             * resolve that noise in its dense output only to ~1e-4 g. */
            double floor_abs = f <= CU_FIG_PEAK ? 1e-3 : 0.0;
            if (!(fabs(ve[f] - vi[f]) <= tol * scale + floor_abs))
                tst_fail(__FILE__, __LINE__, "%s: %s rk8pd %.10g vs bsimp %.10g", names[i], cu_fig_name(f), ve[f],
                         vi[f]);
        }
        if (ra.ground_contact) {
            CHECK(isfinite(ra.ground_contact_time_s) && ra.ground_contact_time_s > 0);
            CHECK(isfinite(ra.ground_contact_velocity_m_s) && ra.ground_contact_velocity_m_s > 0);
        }
    }
}

TEST(auto_detects_stiffness_and_switches)
{
    cu_scene s;
    if (tst_load_scene("tests/extreme/huge-vents.yaml", &s))
        return;
    cu_sim_result r;
    cu_error e;
    cu_error_clear(&e);
    CHECK(cu_simulate(&s, NULL, &r, NULL, &e) == CU_OK);
    CHECK(r.run.stiff_switch);
    CHECK_INT(r.run.method, CU_METHOD_BSIMP);
    CHECK(r.run.explicit_steps >= 1000); /* one detection window */
    CHECK(r.ground_contact);
    /* the ordinary scene stays explicit */
    if (tst_load_scene("cases/sp16/central-150kg-16m.yaml", &s))
        return;
    CHECK(cu_simulate(&s, NULL, &r, NULL, &e) == CU_OK);
    CHECK(!r.run.stiff_switch);
    CHECK_INT(r.run.method, CU_METHOD_RK8PD);
}

/* The error bars' own test (every deciding figure, 14 scenes, rtol 1e-3 to 1e-8, 1 and 5 ms caps)
 * is tests/test_errbar.c. */

TEST(convergence_study_reference_and_trend)
{
    cu_scene s;
    if (tst_load_scene("cases/demonstrator/m10.7-v5.5-open.yaml", &s))
        return;
    cu_method m[2] = {CU_METHOD_MSBDF, CU_METHOD_RK8PD};
    double tol[3] = {1e-4, 1e-7, 1e-10};
    cu_conv_study *st = malloc(sizeof *st);
    cu_error e;
    cu_error_clear(&e);
    CHECK(cu_convergence_run(&s, m, 2, tol, 3, 1, st, NULL, &e) == CU_OK);
    CHECK(st->check_disagreement <= 1e-4); /* HIC may differ up to 1e-4, every other figure 1e-6 */
    CHECK_INT(st->n, 6);
    for (int i = 0; i < st->n; i++) {
        CHECK(st->pt[i].ok);
        CHECK(st->pt[i].steps > 0 && st->pt[i].rhs_evals > (unsigned long)st->pt[i].steps);
        CHECK(st->pt[i].wall_s > 0);
    }
    /* the multistep method's error falls with its tolerance (it is not step-capped) */
    CHECK(st->pt[0].rel_err[CU_FIG_CLIP] > 10 * st->pt[2].rel_err[CU_FIG_CLIP]);
    CHECK(st->pt[2].rel_err[CU_FIG_CLIP] < 1e-6);
    const cu_conv_point *eq = cu_convergence_equal_accuracy(st, CU_METHOD_MSBDF, 1e-6);
    CHECK(eq != NULL && eq->rel_err[CU_FIG_CLIP] <= 1e-6);
    free(st);
}

TEST(cli_convergence_writes_outputs)
{
    char buf[8192];
    const char *dir = tst_tmpdir();
    int rc = tst_run(buf, sizeof buf,
                     "%s convergence cases/demonstrator/m5.7-v3-open.yaml --methods rk8pd,msbdf --tolerances 1e-4,1e-8 "
                     "--repeat 1 --out %s/conv",
                     tst_cushion_bin(), dir);
    CHECK_INT(rc, 0);
    CHECK(strstr(buf, "reference: ") != NULL);
    CHECK(strstr(buf, "msbdf") != NULL);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "test -s %s/conv/convergence.json && test -s %s/conv/convergence.csv && test -s "
                              "%s/conv/work-precision.png", dir, dir, dir);
    CHECK_INT(tst_run(buf, sizeof buf, "%s", cmd), 0);
    CHECK_INT(tst_run(buf, sizeof buf, "%s convergence cases/demonstrator/m5.7-v3-open.yaml --methods euler",
                      tst_cushion_bin()),
              2);
}

/* issue 8: the clip curve of a scene -- c(0) is the peak, c(3 ms) the 3 ms clip, it never rises,
 * and the cumulative curve lies on or above the continuous one. */
TEST(scene_clip_curve_consistent_with_metrics)
{
    cu_scene s;
    if (tst_load_scene("cases/sp16/central-75kg-16m.yaml", &s))
        return;
    cu_sim_opts o = {CU_SIM_CLIP_CURVE, 0.0};
    cu_sim_result r;
    cu_error e;
    cu_error_clear(&e);
    CHECK(cu_simulate(&s, &o, &r, NULL, &e) == CU_OK);
    CHECK(r.n_clip > 25);
    CHECK_NEAR(r.clip_T_s[0], 0.0, 0);
    CHECK_REL(r.clip_cont_g[0], r.peak_accel_g, 1e-12);
    int k3 = -1;
    for (int k = 0; k < r.n_clip; k++) {
        if (fabs(r.clip_T_s[k] - 3e-3) < 1e-12)
            k3 = k;
        if (k > 0) {
            CHECK(r.clip_T_s[k] > r.clip_T_s[k - 1]);
            CHECK(r.clip_cont_g[k] <= r.clip_cont_g[k - 1] + 1e-12);
        }
        CHECK(r.clip_cum_g[k] >= r.clip_cont_g[k] - 1e-12);
    }
    CHECK(k3 >= 0);
    if (k3 >= 0) {
        CHECK_REL(r.clip_cont_g[k3], r.clip3ms_accel_g, 1e-12);
        CHECK_REL(r.clip_cum_g[k3], r.clip3ms_cumulative_accel_g, 1e-12);
    }
    CHECK(fabs(r.clip_T_s[r.n_clip - 1] - 0.150) < 1e-12);
}

/* The energy parts of the series (the dossier's audit chart) add up to the impact energy at every
 * sample, and each is on the impact's scale (not megajoules of air at rest). */
TEST(energy_parts_sum_to_the_impact_energy)
{
    cu_scene s;
    if (tst_load_scene("cases/sp16/central-150kg-16m.yaml", &s))
        return;
    cu_sim_opts o = {CU_SIM_SERIES, 0.0};
    cu_sim_result r;
    cu_series se;
    cu_error e;
    cu_error_clear(&e);
    CHECK(cu_simulate(&s, &o, &r, &se, &e) == CU_OK);
    double E0 = 0.5 * s.impactor.mass_kg * s.impact_velocity_m_s * s.impact_velocity_m_s;
    double worst = 0.0, vented_end = NAN;
    int n = 0;
    for (size_t k = 0; k < se.n; k++) {
        if (!isfinite(se.energy_J[0][k]))
            continue; /* free-flight tail */
        double sum = 0.0;
        for (int p = 0; p < CU_ENERGY_PARTS; p++) {
            sum += se.energy_J[p][k];
            CHECK(fabs(se.energy_J[p][k]) < 2.0 * E0);
        }
        worst = fmax(worst, fabs(sum - E0));
        vented_end = se.energy_J[3][k];
        n++;
    }
    CHECK(n > 100);
    CHECK(worst < 1e-6 * E0);
    CHECK(vented_end > 0.5 * E0); /* with open vents most of the impact energy leaves with the air */
    cu_series_free(&se);
}

/* Issue 14's shortcuts change no number: the force-only resampling (no CU_SIM_SERIES) gives the
 * force and acceleration series of the full observation, the geometry cache (a miss, then hits,
 * also for an off-centre scene sharing the cache) and the HIC pair give the plain run's figures,
 * all bit for bit. */
TEST(force_only_resampling_and_caches_change_no_bit)
{
    cu_scene s;
    if (tst_load_scene("cases/sp16/central-150kg-16m.yaml", &s))
        return;
    cu_error e;
    cu_error_clear(&e);
    cu_sim_opts full = {CU_SIM_SERIES | CU_SIM_HIC, 0.0}, lean = {CU_SIM_HIC | CU_SIM_CLIP_CURVE, 0.0};
    cu_sim_result rf, rl, rc;
    cu_series sf, sl;
    CHECK(cu_simulate(&s, &full, &rf, &sf, &e) == CU_OK);
    CHECK(cu_simulate(&s, &lean, &rl, &sl, &e) == CU_OK);
    CHECK_INT((int)sf.n, (int)sl.n);
    int same = sf.n == sl.n;
    for (size_t k = 0; same && k < sf.n; k++)
        same = sf.t_s[k] == sl.t_s[k] && sf.force_N[k] == sl.force_N[k] && sf.accel_g[k] == sl.accel_g[k] &&
               sf.ground_force_N[k] == sl.ground_force_N[k];
    CHECK(same);
    CHECK(rf.peak_pressure_Pa[0] == rl.peak_pressure_Pa[0]);
    CHECK(rf.hic15 == rl.hic15 && rf.hic36 == rl.hic36 && rf.hic36_t1_s == rl.hic36_t1_s);
    double h15, h36, a1, a2;
    cu_signal sa = {sl.t_s, sl.accel_g, sl.n};
    CHECK(cu_metric_hic(&sa, 15e-3, &h15, &a1, &a2) == CU_OK);
    CHECK(h15 == rl.hic15 && a1 == rl.hic15_t1_s && a2 == rl.hic15_t2_s);
    CHECK(cu_metric_hic(&sa, 36e-3, &h36, &a1, &a2) == CU_OK);
    CHECK(h36 == rl.hic36 && a1 == rl.hic36_t1_s && a2 == rl.hic36_t2_s);
    cu_series_free(&sf);
    cu_series_free(&sl);

    cu_geom_cache *gc = cu_geom_cache_alloc();
    CHECK(gc != NULL);
    cu_scene off = s;
    off.pos_x_m = 1.5; /* 25 cm from the wall: the funnel meets it, other tables than the centre's */
    cu_sim_result ro, roc;
    CHECK(cu_simulate(&off, &lean, &ro, NULL, &e) == CU_OK);
    cu_scene heavier = s; /* another mass, the same geometry: a hit in the centre's tables */
    heavier.impactor.mass_kg = 1.3 * s.impactor.mass_kg;
    cu_sim_result rh, rhc;
    CHECK(cu_simulate(&heavier, &lean, &rh, NULL, &e) == CU_OK);
    for (int rep = 0; rep < 3; rep++) {
        CHECK(cu_simulate_cached(&s, &lean, NULL, gc, &rc, NULL, &e) == CU_OK);
        CHECK(rc.peak_force_N == rl.peak_force_N && rc.clip3ms_accel_g == rl.clip3ms_accel_g);
        CHECK(rc.hic36 == rl.hic36 && rc.n_clip == rl.n_clip && rc.run.rhs_evals == rl.run.rhs_evals);
        CHECK(cu_simulate_cached(&heavier, &lean, NULL, gc, &rhc, NULL, &e) == CU_OK);
        CHECK(rhc.peak_force_N == rh.peak_force_N && rhc.hic15 == rh.hic15 && rhc.clip_cum_g[5] == rh.clip_cum_g[5]);
        CHECK(cu_simulate_cached(&off, &lean, NULL, gc, &roc, NULL, &e) == CU_OK);
        CHECK(roc.peak_force_N == ro.peak_force_N && roc.clip3ms_accel_g == ro.clip3ms_accel_g);
        CHECK(roc.peak_force_N != rl.peak_force_N); /* the off-centre tables, not the centre's */
    }
    cu_geom_cache_free(gc);
}
