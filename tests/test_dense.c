/* test_dense.c -- issue 14: the dense output and the step cap.
 *
 * The quintic Hermite interpolant reproduces quintics (and its cubic fallback cubics); the
 * recorded second derivatives are the solution's; a terminal event that lasts less than a step is
 * still found; and with the cap from the pulse's time scale the tolerance, not the cap, sets the
 * work (the work-precision curve is no longer flat). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "model.h"
#include "scene_util.h"
#include "simulate.h"
#include "solver.h"
#include "tst.h"

/* p(t) = sum c_i t^i (i <= 5) and its first two derivatives */
static void quintic(const double c[6], double t, double *p, double *dp, double *ddp)
{
    *p = *dp = *ddp = 0.0;
    for (int i = 5; i >= 0; i--) {
        *ddp = *ddp * t + 2.0 * *dp;
        *dp = *dp * t + *p;
        *p = *p * t + c[i];
    }
}

TEST(quintic_dense_output_reproduces_quintics_and_the_cubic_cubics)
{
    const double c5[6] = {0.3, -1.2, 2.5, 4.0, -3.0, 7.0}; /* a quintic */
    const double c3[6] = {0.3, -1.2, 2.5, 4.0, 0.0, 0.0};  /* a cubic */
    double tk[3] = {0.1, 0.35, 0.45};
    for (int deg = 0; deg < 2; deg++) {
        const double *c = deg == 0 ? c5 : c3;
        cu_traj tr;
        cu_traj_init(&tr, 1);
        tr.n = tr.cap = 3;
        tr.t = tk;
        double y[3], f[3], a[3];
        for (int k = 0; k < 3; k++)
            quintic(c, tk[k], &y[k], &f[k], &a[k]);
        if (deg == 1)
            a[1] = NAN; /* no second derivative at the shared end: both steps use the cubic */
        tr.y = y, tr.f = f, tr.a = a;
        for (size_t k = 0; k < 2; k++)
            for (int j = 0; j <= 8; j++) {
                double t = tk[k] + (tk[k + 1] - tk[k]) * j / 8.0, want, d1, d2, got, some = 0.0;
                quintic(c, t, &want, &d1, &d2);
                cu_traj_interp(&tr, k, t, &got);
                int idx = 0;
                cu_traj_interp_some(&tr, k, t, &idx, 1, &some);
                CHECK_NEAR(got, want, 1e-13 * (1.0 + fabs(want)));
                CHECK(some == got); /* the force-only resampling reads the same numbers */
            }
        if (deg == 1) {
            /* and the cubic really is what was used: a quintic is not reproduced by it */
            double q[3], qf[3], qa[3], want, d1, d2, got;
            for (int k = 0; k < 3; k++)
                quintic(c5, tk[k], &q[k], &qf[k], &qa[k]);
            qa[1] = NAN;
            tr.y = q, tr.f = qf, tr.a = qa;
            double t = 0.5 * (tk[0] + tk[1]);
            quintic(c5, t, &want, &d1, &d2);
            cu_traj_interp(&tr, 0, t, &got);
            CHECK(fabs(got - want) > 1e-9);
        }
    }
}

/* x'' = v' exactly, so the probe's x component must equal the recorded dv/dt (to the probe's
 * rounding, ~1e-9).  And the quintic built from the recorded y'' must be much closer than the
 * cubic to the solution integrated to each step's midpoint (where both errors peak), which it
 * cannot be with wrong second derivatives. */
TEST(recorded_second_derivatives_make_the_dense_output_fine)
{
    cu_scene s;
    if (tst_load_scene("cases/sp16/central-150kg-16m.yaml", &s))
        return;
    s.solver.method = CU_METHOD_RK8PD;
    s.solver.rtol = 1e-12; /* the midpoints then carry no error worth the name */
    cu_model *m = malloc(sizeof *m);
    cu_error e;
    cu_error_clear(&e);
    if (!m || cu_model_init(m, &s, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "model: %s", e.message);
        free(m);
        return;
    }
    cu_traj tr;
    cu_traj_init(&tr, m->dim);
    tr.want_mid = 1;
    cu_run run;
    CHECK(cu_solve(m, &s.solver, &tr, &run, &e) == CU_OK);
    CHECK(tr.n > 50 && tr.a != NULL && tr.ymid != NULL);
    int d = m->dim;
    double worst_q = 0.0, worst_c = 0.0, y[CU_MAX_STATE];
    for (size_t k = 0; tr.a && tr.ymid && k + 1 < tr.n; k++) {
        const double *a = tr.a + k * d, *f = tr.f + k * d;
        CHECK(!isnan(a[0]));
        CHECK_NEAR(a[m->ix], f[m->iv], 1e-7 * fabs(f[m->iv]) + 1e-12);
        double t0 = tr.t[k], h = tr.t[k + 1] - t0;
        if (!(h > 0))
            continue; /* the two sides of a chamber-top cut */
        cu_traj_interp(&tr, k, t0 + 0.5 * h, y);
        for (int i = 0; i < m->n_ch; i++) {
            int u = m->iU[i];
            double y0 = tr.y[k * d + u], y1 = tr.y[(k + 1) * d + u], f0 = f[u], f1 = tr.f[(k + 1) * d + u];
            double cubic = 0.5 * (y0 + y1) + 0.125 * h * (f0 - f1); /* the cubic Hermite at s = 1/2 */
            double mid = tr.ymid[k * d + u];
            worst_q = fmax(worst_q, fabs(y[u] - mid) / m->scale[u]);
            worst_c = fmax(worst_c, fabs(cubic - mid) / m->scale[u]);
        }
    }
    CHECK(worst_c > 0);
    CHECK(worst_q < worst_c / 20);
    cu_traj_free(&tr);
    free(m);
}

/* With the vents open the demonstrator body comes to rest briefly; with 5 ms steps that happens
 * inside one step.  The rest must be found there (before the scan inside a step the run missed it
 * and sank on for 76 ms, 2.9 cm deeper). */
TEST(rest_inside_a_step_is_found)
{
    cu_scene s;
    if (tst_load_scene("cases/demonstrator/m10.7-v7-open.yaml", &s))
        return;
    cu_sim_result a, b;
    cu_error e;
    cu_error_clear(&e);
    cu_sim_opts o = {0, 0.0};
    s.solver.max_step_s = 5e-3;
    s.solver.max_step_auto = 0;
    CHECK(cu_simulate(&s, &o, &a, NULL, &e) == CU_OK);
    cu_scene fine = s;
    fine.solver.max_step_s = 2.5e-4; /* steps far shorter than the rest window */
    CHECK(cu_simulate(&fine, &o, &b, NULL, &e) == CU_OK);
    CHECK_INT(a.end, CU_END_REST);
    CHECK_INT(b.end, CU_END_REST);
    CHECK_REL(a.duration_s, b.duration_s, 1e-4);
    CHECK_REL(a.max_penetration_m, b.max_penetration_m, 1e-6);
}

/* Relative error of the peak and the 3 ms clip against a fine reference, 5 us sampling. */
static double wp_error(const cu_scene *s, const cu_sim_result *ref, long *steps)
{
    cu_sim_opts o = {0, 5e-6};
    cu_sim_result r;
    cu_error e;
    cu_error_clear(&e);
    if (cu_simulate(s, &o, &r, NULL, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "rtol %g: %s", s->solver.rtol, e.message);
        return INFINITY;
    }
    *steps = r.run.steps;
    return fmax(fabs(r.peak_accel_g - ref->peak_accel_g) / ref->peak_accel_g,
                fabs(r.clip3ms_accel_g - ref->clip3ms_accel_g) / ref->clip3ms_accel_g);
}

/* At the default cap the tolerance sets the work and the error (issue 14: the error must fall as
 * the work grows).  SP 16 150 kg: rtol 1e-3 takes 26 steps and is 2.3e-6 off, 1e-6 77 steps and
 * 7e-8, 1e-10 212 steps and 4e-10.  With the cap fixed at 2 ms at every tolerance rtol 1e-3 and
 * 1e-7 took 97 and 110 steps and were both 3e-8 off (the cap governed, a flat curve); with the
 * old 1 ms cap and the cubic 119 and 169 steps, 3e-8 and 5e-8.  Each error is also within 3x of
 * the tolerance asked at 13 tolerances from 1e-3 to 1e-6, the ones between the decades too: with
 * the cap widened as (rtol/1e-7)^(1/3) the decades were within 1x, but rtol 5e-4 was 1e-2 off
 * (20x: one 34 ms step across the peak, whose quintic was 0.54 g off mid-step), 5e-5 9x and 2e-5
 * 16x; with (rtol/1e-7)^(1/6) the worst is 1.8x, at 3e-4. */
TEST(tolerance_not_cap_sets_work_and_error)
{
    cu_scene s;
    if (tst_load_scene("cases/sp16/central-150kg-16m.yaml", &s))
        return;
    cu_scene r = s;
    r.solver.rtol = 1e-12;
    r.solver.max_step_s = 1e-4;
    r.solver.max_step_auto = 0;
    r.solver.max_steps = 4000000;
    cu_sim_opts o = {0, 5e-6};
    cu_sim_result ref;
    cu_error e;
    cu_error_clear(&e);
    if (cu_simulate(&r, &o, &ref, NULL, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "reference: %s", e.message);
        return;
    }
    /* the decades (dec 1) and the tolerances between them */
    const double rtol[] = {1e-3, 5e-4, 3e-4, 2e-4, 1e-4, 5e-5, 3e-5, 2e-5, 1e-5, 5e-6, 3e-6, 2e-6, 1e-6, 1e-8, 1e-10};
    const int dec[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1};
    enum { N = sizeof rtol / sizeof *rtol, I6 = 12 }; /* I6: rtol 1e-6 */
    _Static_assert(sizeof dec / sizeof *dec == N, "one decade flag per tolerance");
    long n[N];
    double err[N];
    int last_dec = -1;
    for (int k = 0; k < N; k++) {
        s.solver.rtol = rtol[k];
        err[k] = wp_error(&s, &ref, &n[k]);
        if (rtol[k] >= 1e-6 && !(err[k] <= 3.0 * rtol[k]))
            tst_fail(__FILE__, __LINE__, "rtol %g: error %.3g beyond 3x the tolerance", rtol[k], err[k]);
        /* more steps for a tighter tolerance: from decade to decade strictly, between them never fewer */
        if (k > 0 && !(n[k] >= n[k - 1]))
            tst_fail(__FILE__, __LINE__, "rtol %g: %ld steps, fewer than %ld at rtol %g", rtol[k], n[k], n[k - 1],
                     rtol[k - 1]);
        if (dec[k]) {
            if (last_dec >= 0 && !(n[k] > n[last_dec]))
                tst_fail(__FILE__, __LINE__, "rtol %g: %ld steps, no more than %ld at rtol %g", rtol[k], n[k],
                         n[last_dec], rtol[last_dec]);
            last_dec = k;
        }
    }
    CHECK(n[0] * 4 < n[N - 1]);         /* a loose tolerance buys speed ... */
    CHECK(err[0] > err[I6]);            /* ... and costs accuracy: 1e-3 against 1e-6 */
    CHECK(rtol[I6] == 1e-6);
    CHECK(err[I6] > 10.0 * err[N - 1]); /* a tight one buys it: 1e-6 against 1e-10 */
    CHECK(err[N - 1] < 1e-9);
}
