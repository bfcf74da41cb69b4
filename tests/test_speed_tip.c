/* test_speed_tip.c -- issue 14: a scene that needs the tip-over check no longer takes the full
 * observation at every sample unless the time series is asked for (CU_SIM_SERIES): the check
 * reads the time, the force and the penetration, which the force-only resampling gives.  Its
 * figures and those three series must be the full run's to the bit. */
#include <math.h>
#include <string.h>

#include "config.h"
#include "scene_util.h"
#include "simulate.h"
#include "tst.h"

static int same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

static void full_and_lean_agree(const char *path, double pos_x_m)
{
    cu_scene s;
    if (tst_load_scene(path, &s))
        return;
    if (pos_x_m != 0.0)
        s.pos_x_m = pos_x_m;
    cu_error e;
    cu_error_clear(&e);
    cu_sim_opts full = {CU_SIM_SERIES | CU_SIM_HIC, 0.0}, lean = {CU_SIM_HIC, 0.0};
    cu_sim_result rf, rl;
    cu_series sf, sl;
    CHECK_INT(cu_simulate(&s, &full, &rf, &sf, &e), CU_OK);
    CHECK_INT(cu_simulate(&s, &lean, &rl, &sl, &e), CU_OK);
    CHECK(rf.tip.applicable && rl.tip.applicable); /* the scene needs the check */
    CHECK(sl.x_m != NULL && sl.v_m_s == NULL && sl.stability_margin != NULL); /* x without the rest */
    CHECK_INT((int)sf.n, (int)sl.n);
    long bad = 0;
    for (size_t k = 0; sl.x_m && sf.n == sl.n && k < sf.n; k++)
        bad += !same(sf.t_s[k], sl.t_s[k]) + !same(sf.force_N[k], sl.force_N[k]) + !same(sf.x_m[k], sl.x_m[k]) +
               !same(sf.stability_margin[k], sl.stability_margin[k]) + !same(sf.tilt_rad[k], sl.tilt_rad[k]);
    CHECK_INT((int)bad, 0);
    const cu_tip_result *a = &rf.tip, *b = &rl.tip;
    CHECK(same(a->min_margin, b->min_margin) && same(a->load_factor, b->load_factor) &&
          same(a->tilt_margin, b->tilt_margin) && same(a->t_min_margin_s, b->t_min_margin_s) &&
          a->tipped == b->tipped && same(a->max_tilt_rad, b->max_tilt_rad) &&
          same(a->min_wall_margin, b->min_wall_margin) && same(a->slide_distance_m, b->slide_distance_m));
    CHECK(a->n_hist == b->n_hist && a->n_hist > 0);
    for (int k = 0; k < a->n_hist && k < b->n_hist; k++)
        bad += !same(a->hist_tilt_rad[k], b->hist_tilt_rad[k]) + !same(a->hist_t_s[k], b->hist_t_s[k]);
    CHECK_INT((int)bad, 0);
    CHECK(same(rf.peak_force_N, rl.peak_force_N) && same(rf.hic36, rl.hic36) &&
          same(rf.peak_pressure_Pa[0], rl.peak_pressure_Pa[0]));
    cu_series_free(&sf);
    cu_series_free(&sl);
}

TEST(tip_scene_without_series_is_the_full_run_bit_for_bit)
{
    full_and_lean_agree("cases/sp16/edge-150kg-16m.yaml", 0.0);
    /* a plate near the wall (the sensitivity study's body): a chamber top cut in the run */
    full_and_lean_agree("cases/sp16/plate-150kg-16m.yaml", 1.5);
}
