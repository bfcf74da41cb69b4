/* test_tipover.c -- the dynamic tip-over model (docs/model.md Sec. 11) behaves as physics says.
 * Closed forms on the rigid body: a box kicked by a horizontal impulse tips exactly at the
 * energy barrier and reaches the energy's largest tilt below it; a box on a slope tips
 * statically at tan a = B / H and slides at tan a = mu.  Through the simulation: a central
 * impact without horizontal speed never tips; the margin falls towards the edge, with the
 * horizontal speed, the slope, a lighter cushion and a narrower base; a heavier jumper on the
 * edge tips a light cushion more readily; the full-size magnitudes of issue 12.  And the wall
 * effect: the same impact 25 cm from a wall wets less area and goes deeper than at the centre. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "geom.h"
#include "model.h"
#include "simulate.h"
#include "scene_util.h"
#include "tipover.h"
#include "tst.h"

#define DEG (3.14159265358979323846 / 180.0)

/* The SP 16 example in its heavy fabric (cushion-heavy.yaml, 55 kg: the hand computations below
 * use that mass), a 75 kg sphere (r 0.3 m) from 16 m, passive vents 0.3 m^2, at the centre. */
static int base_scene(cu_scene *s)
{
    /* The geometric funnel slope these tests were built with: at the bundled, FEM-calibrated 1.54
     * the 75 kg body at 0.3 m^2 reaches the ground 25 cm from the wall, which ends the run and
     * confounds the tip-over trends with ground contact (they test the tip-over model, not the
     * calibration). */
    return tst_sp16_sphere_scene(s, "cases/sp16/cushion-heavy.yaml", "tip-over test", 75.0, 0.3, 1.0);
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
    double *mg = malloc(ser.n * sizeof *mg), *th = malloc(ser.n * sizeof *th);
    cu_tip_result *tr = malloc(sizeof *tr);
    CHECK_INT(cu_tipover_eval(&s, &m->geom, ser.t_s, ser.force_N, ser.x_m, ser.n, 0, tr, mg, th, NULL, &err),
              CU_OK);
    CHECK_INT(tr->tipped, 0);
    CHECK_INT(tr->slid, 0);
    CHECK(isinf(tr->load_factor)); /* nothing destabilises it at any factor */
    CHECK_NEAR(tr->min_margin, 1.0, 1e-12);
    double thmax = 0;
    for (size_t k = 0; k < ser.n; k++)
        thmax = fmax(thmax, fabs(th[k]));
    CHECK_NEAR(thmax, 0.0, 1e-15); /* pressed onto its base the whole time */
    free(tr);
    free(th);
    double peakF = 0;
    for (size_t k = 0; k < ser.n; k++)
        if (ser.force_N[k] > peakF)
            peakF = ser.force_N[k];
    CHECK(peakF > 1e4); /* a real impact, not an empty signal */
    free(mg);
    free(m);
    cu_series_free(&ser);
}

TEST(tipover_margin_falls_towards_the_edge)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.horizontal_velocity_m_s = 3.0;
    /* 1.5 m = 25 cm from the right wall; 1.7 m is on the frame tube (r_f = 0.1 m) */
    const double x[] = {0.0, 0.5, 1.0, 1.5, 1.7};
    double m[5];
    for (int i = 0; i < 5; i++) {
        s.pos_x_m = x[i];
        m[i] = min_margin(&s, NULL);
    }
    check_falls("impact point towards the edge", m, 5);
    /* the same along the other axis (towards the back wall): a square cushion, the same margin */
    s.pos_x_m = 0.0;
    s.pos_y_m = 1.0;
    CHECK_REL(min_margin(&s, NULL), m[2], 1e-9);
    /* without horizontal speed on level ground a load inside the base cannot lift it: margin 1 */
    s.horizontal_velocity_m_s = 0.0;
    s.pos_y_m = 0.0;
    s.pos_x_m = 1.5;
    CHECK_NEAR(min_margin(&s, NULL), 1.0, 0.0);
}

TEST(tipover_margin_falls_with_horizontal_speed)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.pos_x_m = 1.5;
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

TEST(tipover_margin_falls_as_the_cushion_gets_lighter)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.pos_x_m = 1.5;
    s.horizontal_velocity_m_s = 3.0;
    const double mass[] = {55.0, 30.0, 15.0, 5.0};
    double m[4];
    for (int i = 0; i < 4; i++) {
        s.cushion.mass_kg = mass[i];
        m[i] = min_margin(&s, NULL);
    }
    check_falls("cushion mass", m, 4);
}

/* ---- closed forms on the rigid body (cu_tip_integrate) ---------------------------------- */

/* A rigid box B x H (centre of mass at H/2), mass M, I_G = M (B^2 + H^2) / 12 (a solid box). */
static void box_body(cu_tip_body *b, double B, double H, double M)
{
    memset(b, 0, sizeof *b);
    b->half_base_m = 0.5 * B;
    b->com_height_m = 0.5 * H;
    b->mass_kg = M;
    b->slide_mass_kg = M;
    b->inertia_pivot_kg_m2 = M * (B * B + H * H) / 12.0 + M * (0.25 * B * B + 0.25 * H * H);
    b->jumper_mass_kg = 1e12; /* a "jumper" whose sliding speed no friction can take: a pure force */
    b->friction = 0.5;
    b->gravity_m_s2 = 9.81;
    b->trip_height_m = 0.5 * H;
    b->destab_factor = 1.0;
}

/* A horizontal impulse J at height h through the pivot's vertical (d = 0), applied as the
 * friction 0.5 P of a normal force P over tau = 1e-9 s. */
static int box_kick(const cu_tip_body *b, double J, double h, cu_tip_result *r)
{
    double tau = 1e-9, P = J / (b->friction * tau);
    double t[2] = {0.0, tau}, Fn[2] = {P, P}, d[2] = {0.0, 0.0}, hh[2] = {h, h};
    cu_tip_loads L = {t, Fn, d, hh, 2, 1.0, CU_TIP_TAIL_NONE, 1e-3, 60.0};
    cu_error err;
    if (cu_tip_integrate(b, &L, r, NULL, NULL, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "integration failed: %s", err.message);
        return -1;
    }
    return r->tipped;
}

TEST(tipover_box_impulse_tips_at_the_energy_barrier)
{
    cu_tip_body b;
    const double B = 3.5, H = 1.7, M = 50.0, h = 1.2;
    box_body(&b, B, H, M);
    double r = sqrt(0.25 * B * B + 0.25 * H * H), barrier = M * 9.81 * (r - 0.5 * H);
    /* tips exactly when (J h)^2 / (2 I_P) > M g (r - H/2) */
    double J_closed = sqrt(2.0 * b.inertia_pivot_kg_m2 * barrier) / h;
    cu_tip_result *res = malloc(sizeof *res);
    CHECK_INT(box_kick(&b, 0.999 * J_closed, h, res), 0);
    CHECK_INT(box_kick(&b, 1.001 * J_closed, h, res), 1);
    double lo = 0.9 * J_closed, hi = 1.1 * J_closed;
    for (int it = 0; it < 40 && hi - lo > 1e-8 * J_closed; it++) {
        double mid = 0.5 * (lo + hi);
        if (box_kick(&b, mid, h, res))
            hi = mid;
        else
            lo = mid;
    }
    CHECK_REL(0.5 * (lo + hi), J_closed, 1e-6);
    /* the tilt of no return is the centre of mass over the edge: atan(B / H) */
    CHECK_NEAR(res->no_return_tilt_rad, atan(B / H), 1e-9);

    /* below it, the largest tilt from energy: M g r (cos(phi - th) - cos phi) = (J h)^2 / (2 I_P) */
    double J = 0.6 * J_closed, phi = atan(B / H), w0 = J * h / b.inertia_pivot_kg_m2;
    double th_closed = phi - acos(cos(phi) + b.inertia_pivot_kg_m2 * w0 * w0 / (2.0 * M * 9.81 * r));
    CHECK_INT(box_kick(&b, J, h, res), 0);
    CHECK_NEAR(res->max_tilt_rad, th_closed, 1e-6);
    CHECK_NEAR(res->max_tilt_rate_rad_s, w0, 1e-6 * w0);
    CHECK_NEAR(res->tilt_margin, 1.0 - th_closed / phi, 1e-6);
    CHECK(res->t_min_margin_s > 0.05); /* the peak comes long after the kick */
    CHECK_INT(res->slid, 0);           /* friction 0.5 on the ground holds the kick's 0.5 P */
    free(res);
}

TEST(tipover_box_on_a_slope_tips_and_slides_at_the_closed_forms)
{
    cu_tip_body b;
    const double B = 3.5, H = 1.7, M = 50.0;
    box_body(&b, B, H, M);
    /* static tip-over: the centre of mass passes over the downhill edge when tan a > B / H */
    double ac = atan(B / H);
    b.slope_rad = ac * (1.0 - 1e-6);
    double nr = cu_tip_no_return_rad(&b, 0, 0, 0, 0, CU_TIP_TAIL_NONE);
    CHECK(nr > 0.0);
    CHECK_NEAR(nr, ac - b.slope_rad, 1e-12);
    b.slope_rad = ac * (1.0 + 1e-6);
    CHECK_NEAR(cu_tip_no_return_rad(&b, 0, 0, 0, 0, CU_TIP_TAIL_NONE), 0.0, 0.0);
    b.slope_rad = 20.0 * DEG;
    CHECK_NEAR(cu_tip_no_return_rad(&b, 0, 0, 0, 0, CU_TIP_TAIL_NONE), ac - 20.0 * DEG, 1e-12);

    /* sliding: the base slips when tan a > mu (nothing else acts) */
    double t[2] = {0.0, 0.01}, z[2] = {0.0, 0.0}, hh[2] = {H, H};
    cu_tip_loads L = {t, z, z, hh, 2, 0.0, CU_TIP_TAIL_NONE, 1e-3, 1.0};
    cu_tip_result *r = malloc(sizeof *r);
    cu_error err;
    b.friction = 0.3;
    b.slope_rad = atan(0.3) * (1.0 - 1e-6);
    CHECK_INT(cu_tip_integrate(&b, &L, r, NULL, NULL, &err), CU_OK);
    CHECK_INT(r->slid, 0);
    CHECK_INT(r->tipped, 0);
    CHECK_NEAR(r->slide_distance_m, 0.0, 0.0);
    b.slope_rad = atan(0.3) * (1.0 + 1e-6);
    CHECK_INT(cu_tip_integrate(&b, &L, r, NULL, NULL, &err), CU_OK);
    CHECK_INT(r->slid, 1);
    CHECK_NEAR(r->slide_time_s, 0.0, 0.0);
    CHECK_INT(r->tipped, 0);
    /* and it slides as a block on a plane: s = g (sin a - mu cos a) t^2 / 2 over the record */
    b.slope_rad = 25.0 * DEG;
    L.tail_max_s = 1e-9;
    CHECK_INT(cu_tip_integrate(&b, &L, r, NULL, NULL, &err), CU_OK);
    double acc = 9.81 * (sin(b.slope_rad) - 0.3 * cos(b.slope_rad));
    CHECK(r->slide_distance_m >= 0.5 * acc * 0.01 * 0.01 * (1.0 - 1e-9));
    /* on a slope steeper than tan a = B / H the box tips with no load at all */
    b.slope_rad = ac * 1.01;
    CHECK_INT(cu_tip_integrate(&b, &L, r, NULL, NULL, &err), CU_OK);
    CHECK_INT(r->tipped, 1);
    CHECK(r->min_margin <= 0.0);
    free(r);
}

TEST(tipover_load_factor_is_the_static_overturning_factor)
{
    /* A box on a slope, nothing else: the destabilising action is its weight's component along
     * the slope; it tips when lambda h_G sin a = (B/2) cos a, so 1 - 1/lambda* = 1 - tan a H / B. */
    cu_scene s;
    memset(&s, 0, sizeof s);
    cu_tip_body b;
    box_body(&b, 3.5, 1.7, 50.0);
    b.slope_rad = 10.0 * DEG;
    double t[2] = {0.0, 0.01}, z[2] = {0.0, 0.0}, hh[2] = {1.7, 1.7};
    /* the factor at which it tips statically, by hand: */
    double lam = 1.75 / (0.85 * tan(b.slope_rad));
    cu_tip_result *r = malloc(sizeof *r);
    cu_error err;
    cu_tip_loads L = {t, z, z, hh, 2, 0.0, CU_TIP_TAIL_NONE, 1e-3, 5.0};
    b.destab_factor = lam * (1.0 - 1e-6);
    CHECK_INT(cu_tip_integrate(&b, &L, r, NULL, NULL, &err), CU_OK);
    CHECK_INT(r->tipped, 0);
    b.destab_factor = lam * (1.0 + 1e-6);
    CHECK_INT(cu_tip_integrate(&b, &L, r, NULL, NULL, &err), CU_OK);
    CHECK_INT(r->tipped, 1);
    free(r);
}

/* ---- trends through the simulation ------------------------------------------------------- */

static cu_tip_result sim_tip(const cu_scene *s)
{
    cu_sim_result r;
    cu_error err;
    cu_sim_opts o = {0, 0.0};
    if (cu_simulate(s, &o, &r, NULL, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "simulation failed: %s", err.message);
        r.tip.min_margin = NAN;
    }
    return r.tip;
}

TEST(tipover_margin_falls_with_slope)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.pos_x_m = 0.25;
    const double a[] = {0.0, 5.0, 10.0, 15.0};
    double m[4];
    for (int i = 0; i < 4; i++) {
        s.ground_slope_rad = a[i] * DEG;
        m[i] = min_margin(&s, NULL);
    }
    check_falls("ground slope", m, 4);
}

TEST(tipover_margin_falls_as_the_cushion_gets_taller_than_wide)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.horizontal_velocity_m_s = 3.0;
    /* the same 1.7 m height on a narrower base, 25 cm from the right wall */
    const double w[] = {4.5, 3.5, 2.8, 2.2};
    double m[4];
    for (int i = 0; i < 4; i++) {
        s.cushion.width_m = s.cushion.length_m = w[i];
        s.pos_x_m = 0.5 * w[i] - 0.25;
        m[i] = min_margin(&s, NULL);
    }
    check_falls("height over width", m, 4);
}

TEST(tipover_heavier_jumper_at_the_edge_tips_a_light_cushion_more_readily)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.cushion.mass_kg = 10.0;
    s.pos_x_m = 0.5 * s.cushion.width_m; /* on the wall line: on the frame tube */
    s.impactor.mass_kg = 50.0;
    cu_tip_result a = sim_tip(&s);
    s.impactor.mass_kg = 150.0;
    cu_tip_result b = sim_tip(&s);
    CHECK_INT(a.on_tube, 1);
    CHECK(b.min_margin < a.min_margin);
    CHECK(b.load_factor < a.load_factor);
    CHECK(b.no_return_tilt_rad < a.no_return_tilt_rad); /* the heavier one raises the combined centre */
    /* and on the tube the light cushion does tip under the heavy jumper */
    CHECK_INT(b.tipped, 1);
    CHECK(b.min_margin < 0.0);
    CHECK(isfinite(b.tip_time_s) && b.tip_time_s > 0.0);
}

/* The full-size case of issue 12: 150 kg, 25 cm from the wall, 2-4 m/s horizontal, cushion mass
 * 5-200 kg.  The figures are in docs/model.md Sec. 11; here: finite, ordered, and the mass
 * dependence strong (the load factor more than doubles from 5 to 200 kg). */
TEST(tipover_full_size_magnitudes)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.impactor.mass_kg = 150.0;
    s.vent_area_m2 = 0.5;
    s.pos_x_m = 1.5;
    const double u[] = {2.0, 3.0, 4.0};
    double m[3];
    for (int i = 0; i < 3; i++) {
        s.horizontal_velocity_m_s = u[i];
        cu_tip_result t = sim_tip(&s);
        m[i] = t.min_margin;
        CHECK_INT(t.tipped, 0);
        CHECK(t.min_margin > 0.3 && t.min_margin < 0.95);
    }
    check_falls("full size, horizontal speed", m, 3);
    s.horizontal_velocity_m_s = 3.0;
    const double M[] = {200.0, 100.0, 50.0, 20.0, 5.0};
    double mm[5], lf[5];
    for (int i = 0; i < 5; i++) {
        s.cushion.mass_kg = M[i];
        cu_tip_result t = sim_tip(&s);
        mm[i] = t.min_margin;
        lf[i] = t.load_factor;
    }
    check_falls("full size, cushion mass", mm, 5);
    CHECK(lf[0] > 2.0 * lf[4]);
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

/* The cushion file's tip-over keys: given, they replace the derived centre of mass and inertia;
 * the defaults follow the geometry (a box shell with the tube on top: centre above H/2). */
TEST(tipover_body_keys_and_derived_defaults)
{
    cu_scene s;
    if (base_scene(&s))
        return;
    s.pos_x_m = 1.5;
    cu_tip_body b;
    cu_tip_body_from_scene(&s, &b);
    double H = s.cushion.height_m, B = s.cushion.width_m, M = s.cushion.mass_kg;
    CHECK(b.com_height_m > 0.5 * H && b.com_height_m < H);
    CHECK_NEAR(b.half_base_m, 0.5 * B, 0.0);
    /* the gas: rho V at ambient (no overpressure), rho = p / (R T) */
    double Mgas = s.ambient.pressure_Pa / (s.ambient.gas_constant_J_kgK * s.ambient.temperature_K) * B * B * H;
    CHECK_REL(b.slide_mass_kg, M + Mgas, 1e-12);
    /* I_P exceeds the point masses' part: the structure has its own inertia about G */
    CHECK(b.inertia_pivot_kg_m2 > M * (0.25 * B * B + b.com_height_m * b.com_height_m) + Mgas * 0.25 * (B * B + H * H));
    s.cushion.com_height_m = 0.5;
    s.cushion.gyration_radius_m = 1.2;
    cu_tip_body_from_scene(&s, &b);
    CHECK_NEAR(b.com_height_m, 0.5, 0.0);
    CHECK_REL(b.inertia_pivot_kg_m2, M * 1.44 + M * (0.25 * B * B + 0.25) + Mgas * 0.25 * (B * B + H * H), 1e-12);
    /* a lower centre of mass restores more: the margin of a tipping-prone case rises */
    s.horizontal_velocity_m_s = 3.0;
    s.cushion.com_height_m = s.cushion.gyration_radius_m = 0.0;
    double m_def = min_margin(&s, NULL);
    s.cushion.com_height_m = 0.3;
    CHECK(min_margin(&s, NULL) > m_def);
}
