/* test_tipover.c -- the tip-over model behaves as physics says, through the simulation: a central
 * impact without horizontal speed never tips; the stability margin falls as the impact point
 * moves towards a wall, as the horizontal speed and the ground slope grow and as the cushion gets
 * lighter; hand-computed static cases of cu_tipover_margin match.  And the wall effect: the same
 * impact 25 cm from a wall wets less area and goes deeper than at the centre. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "geom.h"
#include "model.h"
#include "simulate.h"
#include "tipover.h"
#include "tst.h"

#define DEG (3.14159265358979323846 / 180.0)

/* The SP 16 example in its heavy fabric (cushion-heavy.yaml, 55 kg: the hand computations below
 * use that mass), a 75 kg sphere (r 0.3 m) from 16 m, passive vents 0.3 m^2, at the centre. */
static int base_scene(cu_scene *s)
{
    memset(s, 0, sizeof *s);
    cu_error err;
    if (cu_cushion_load("cases/sp16/cushion-heavy.yaml", &s->cushion, &s->ambient, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "cannot load the SP 16 cushion: %s", err.message);
        return -1;
    }
    snprintf(s->name, sizeof s->name, "tip-over test");
    s->impactor.shape = CU_SHAPE_SPHERE;
    s->impactor.mass_kg = 75.0;
    s->impactor.radius_m = 0.3;
    s->drop_kind = CU_DROP_HEIGHT;
    s->drop_value = 16.0;
    s->impact_velocity_m_s = cu_drop_impact_velocity(CU_DROP_HEIGHT, 16.0, s->cushion.height_m, s->ambient.gravity_m_s2);
    s->ground_friction = 0.3;
    s->vent_area_m2 = 0.3;
    cu_solver_default(&s->solver);
    s->outputs = CU_OUT_SUMMARY;
    return 0;
}

static double min_margin(const cu_scene *s, int *tipped)
{
    cu_sim_result r;
    cu_error err;
    cu_sim_opts o = {0, 0.0};
    if (cu_simulate(s, &o, &r, NULL, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "simulation failed: %s", err.message);
        return NAN;
    }
    if (!r.tip.applicable)
        tst_fail(__FILE__, __LINE__, "tip-over check not applied (x = %g, u = %g, slope = %g)", s->pos_x_m,
                 s->horizontal_velocity_m_s, s->ground_slope_rad);
    if (tipped)
        *tipped = r.tip.tipped;
    return r.tip.min_margin;
}

/* Strictly decreasing, and each value finite. */
static void check_falls(const char *what, const double *m, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(m[i]))
            tst_fail(__FILE__, __LINE__, "%s: margin %d is %g", what, i, m[i]);
    for (int i = 1; i < n; i++)
        if (!(m[i] < m[i - 1]))
            tst_fail(__FILE__, __LINE__, "%s: margin does not fall: %.6g then %.6g", what, m[i - 1], m[i]);
}

TEST(tipover_central_impact_never_tips)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    CHECK_INT(cu_tipover_applicable(&s), 0);
    cu_sim_result r;
    cu_series ser;
    cu_error err;
    cu_sim_opts o = {CU_SIM_SERIES, 0.0};
    CHECK_INT(cu_simulate(&s, &o, &r, &ser, &err), CU_OK);
    CHECK_INT(r.tip.applicable, 0);
    CHECK_INT(r.tip.tipped, 0);
    /* evaluated anyway over the whole impact, the margin stays 1: no overturning moment */
    cu_model *m = malloc(sizeof *m);
    CHECK_INT(cu_model_init(m, &s, &err), CU_OK);
    double *dp = malloc(ser.n * sizeof *dp), *mg = malloc(ser.n * sizeof *mg);
    for (size_t k = 0; k < ser.n; k++)
        dp[k] = ser.p_Pa[0][k] - s.ambient.pressure_Pa;
    cu_tip_result tr;
    CHECK_INT(cu_tipover_eval(&s, &m->geom, ser.t_s, ser.force_N, ser.x_m, dp, ser.n, &tr, mg, &err), CU_OK);
    CHECK_INT(tr.tipped, 0);
    CHECK_NEAR(tr.min_margin, 1.0, 1e-9);
    double peakF = 0;
    for (size_t k = 0; k < ser.n; k++)
        if (ser.force_N[k] > peakF)
            peakF = ser.force_N[k];
    CHECK(peakF > 1e4); /* a real impact, not an empty signal */
    free(dp);
    free(mg);
    free(m);
    cu_series_free(&ser);
}

TEST(tipover_margin_falls_towards_the_wall)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    const double x[] = {0.25, 0.75, 1.25, 1.5}; /* 1.5 m = 25 cm from the right wall */
    double m[4];
    for (int i = 0; i < 4; i++) {
        s.pos_x_m = x[i];
        m[i] = min_margin(&s, NULL);
    }
    check_falls("impact point towards the wall", m, 4);
    CHECK(m[0] < 1.0);
    /* the same along the other axis (towards the back wall) */
    s.pos_x_m = 0.0;
    s.pos_y_m = 0.25;
    double a = min_margin(&s, NULL);
    s.pos_y_m = 1.5;
    double b = min_margin(&s, NULL);
    CHECK(b < a);
    CHECK_REL(a, m[0], 1e-6); /* a square cushion: the same margin either way */
}

TEST(tipover_margin_falls_with_horizontal_speed)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.pos_x_m = 0.25;
    const double u[] = {0.0, 2.0, 4.0, 6.0};
    double m[4];
    for (int i = 0; i < 4; i++) {
        s.horizontal_velocity_m_s = u[i];
        m[i] = min_margin(&s, NULL);
    }
    check_falls("horizontal speed", m, 4);
    /* at the centre, horizontal speed alone makes the check apply and lowers the margin below 1 */
    s.pos_x_m = 0.0;
    s.horizontal_velocity_m_s = 3.0;
    CHECK(cu_tipover_applicable(&s));
    CHECK(min_margin(&s, NULL) < 1.0);
}

TEST(tipover_margin_falls_with_slope)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.pos_x_m = 0.25;
    const double a[] = {0.0, 5.0, 10.0, 20.0};
    double m[4];
    for (int i = 0; i < 4; i++) {
        s.ground_slope_rad = a[i] * DEG;
        m[i] = min_margin(&s, NULL);
    }
    check_falls("ground slope", m, 4);
}

TEST(tipover_margin_falls_as_the_cushion_gets_lighter)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.pos_x_m = 1.5;
    const double mass[] = {55.0, 30.0, 15.0, 5.0};
    double m[4];
    for (int i = 0; i < 4; i++) {
        s.cushion.mass_kg = mass[i];
        m[i] = min_margin(&s, NULL);
    }
    check_falls("cushion mass", m, 4);
}

TEST(tipover_steep_slope_tips_in_the_simulation)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    /* The cushion's own weight on a steep slope: with the frame's moment the SP 16 example holds
     * at 60 deg (margin 1 - M_o/M_c = 0.235 by hand before the impact) and tips at 75 deg
     * (margin -0.52), before the impact builds any wall tension. */
    cu_sim_result r;
    cu_error err;
    cu_sim_opts o = {0, 0.0};
    s.ground_slope_rad = 60.0 * DEG;
    CHECK_INT(cu_simulate(&s, &o, &r, NULL, &err), CU_OK);
    CHECK_INT(r.tip.applicable, 1);
    CHECK_INT(r.tip.tipped, 0);
    CHECK(isnan(r.tip.tip_time_s));
    CHECK_NEAR(r.tip.min_margin, 0.2350706, 1e-7);
    s.ground_slope_rad = 75.0 * DEG;
    CHECK_INT(cu_simulate(&s, &o, &r, NULL, &err), CU_OK);
    CHECK_INT(r.tip.tipped, 1);
    CHECK(r.tip.min_margin < -0.5);
    CHECK(isfinite(r.tip.tip_time_s) && r.tip.tip_time_s >= 0.0 && r.tip.tip_time_s <= r.duration_s);
}

TEST(tipover_static_hand_computed)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.pos_x_m = 1.0; /* any off-centre point: the edge is the right one */
    /* No impact, on a slope: the rigid box.  Frame pressure 0: tips when tan(a) > 2 W_e / H with
     * W_e = B / 2, i.e. tan(a) > B / H = 3.5 / 1.7. */
    s.cushion.frame_pressure_Pa = 0.0;
    double ac = atan(3.5 / 1.7);
    s.ground_slope_rad = ac * 0.99;
    CHECK(cu_tipover_margin(&s, 0, 0, 0, 0, 0, 0) > 0.0);
    s.ground_slope_rad = ac * 1.01;
    CHECK(cu_tipover_margin(&s, 0, 0, 0, 0, 0, 0) < 0.0);
    s.ground_slope_rad = ac;
    CHECK_NEAR(cu_tipover_margin(&s, 0, 0, 0, 0, 0, 0), 0.0, 1e-12);
    s.ground_slope_rad = 30.0 * DEG;
    CHECK_NEAR(cu_tipover_margin(&s, 0, 0, 0, 0, 0, 0), 1.0 - tan(30.0 * DEG) * 1.7 / 3.5, 1e-12);

    /* With the frame (0.3 bar, tube 0.2 m), 30 deg, no impact, by hand:
     *   M_o = sin 30 * 55 kg * 9.81 * 1.7 m / 2              = 229.30875 N m
     *   M_frame = (pi/2) * 30000 Pa * (0.1 m)^3               =  47.12389 N m
     *   M_c = 55 * 9.81 * cos 30 * 1.75 m + M_frame           = 864.83590 N m
     *   margin = 1 - M_o / M_c                                =   0.7348529 */
    s.cushion.frame_pressure_Pa = 30000.0;
    CHECK_NEAR(cu_tipover_margin(&s, 0, 0, 0, 0, 0, 0), 0.7348529, 1e-7);

    /* An impact on level ground: F = 20 kN at penetration 0.5 m, wetted area 0.8 m^2 whose
     * centroid is 1 m towards the edge, no friction.  By hand (B = D = 3.5 m):
     *   M_o = 20000 N * 1 m                                    = 20000 N m
     *   M_walls = (F/A) (B D - A) B (B/3 + D) / (2 (B + D))    = 333958.33 N m
     *   M_c = M_walls + 55 * 9.81 * 1.75 + M_frame             = 334949.67 N m
     *   margin                                                 = 0.9402895 */
    s.ground_slope_rad = 0.0;
    CHECK_NEAR(cu_tipover_margin(&s, 20000.0, 0.5, 20000.0 / 0.8, 0.8, 1.0, 0.0), 0.9402895, 1e-7);
    /* friction of a sliding jumper adds F_h (H - x) to the overturning moment */
    double with_fh = cu_tipover_margin(&s, 20000.0, 0.5, 20000.0 / 0.8, 0.8, 1.0, 6000.0);
    CHECK_NEAR(with_fh, 1.0 - (20000.0 + 6000.0 * 1.2) / 334949.66972, 1e-7);
}

TEST(tipover_wall_effect_less_area_deeper_penetration)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    /* the wetted area at the same depth: the wall cuts the funnel */
    double x = 0.4;
    double a_c = cu_geom_area_exact(&s.cushion, &s.impactor, 0.0, 0.0, x);
    double a_w = cu_geom_area_exact(&s.cushion, &s.impactor, 1.5, 0.0, x);
    CHECK(a_w < a_c);
    /* the funnel 25 cm from the wall: at most the half-disc towards the centre plus the strip
     * of 25 cm to the wall, so well below the centre's area at this depth */
    CHECK(a_w < 0.8 * a_c);

    cu_sim_result rc, rw;
    cu_error err;
    cu_sim_opts o = {CU_SIM_HIC, 0.0};
    CHECK_INT(cu_simulate(&s, &o, &rc, NULL, &err), CU_OK);
    s.pos_x_m = 1.5;
    CHECK_INT(cu_simulate(&s, &o, &rw, NULL, &err), CU_OK);
    /* softer near the wall: lower deceleration, deeper penetration, less clearance */
    CHECK(rw.max_penetration_m > rc.max_penetration_m + 0.1);
    CHECK(rw.min_clearance_m < rc.min_clearance_m - 0.1);
    CHECK(rw.clip3ms_accel_g < rc.clip3ms_accel_g - 5.0);
    CHECK(rw.peak_accel_g < rc.peak_accel_g);
    CHECK(rw.tip.applicable && !rc.tip.applicable);
}
