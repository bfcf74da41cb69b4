/* test_geom_eval.c -- the area table's evaluation and the resampling's interpolation of issue 14
 * against the ones they replaced.
 *
 * cu_geom_eval finds the table's node from x * (1 / dx) and keeps the division only where the
 * quotient is within 1e-9 of an integer, and cu_geom_eval_depths evaluates several chamber tops
 * in one loop.  Both must give the old numbers to the bit: the right-hand side reads them, and a
 * last-bit change moves the adaptive steps and with them every figure (docs/metrics.md, "What
 * cannot be done").  The oracle below is the evaluation as it was, division first.  The
 * resampling, whose samples feed no step, reads the table without divisions (cu_geom_eval_rows)
 * and the dense output in powers of s: those agree with the right-hand side's forms to a rounding,
 * and the full series and the force-only one with each other to the bit. */
#include <math.h>
#include <string.h>

#include "config.h"
#include "geom.h"
#include "model.h"
#include "solver.h"
#include "tst.h"

static void eval_by_division(const cu_geom *g, double x, double *A_out, double *V_out)
{
    if (x < 0.0) {
        *A_out = *V_out = 0.0;
        return;
    }
    if (x >= g->x_max_m) {
        int k = CU_GEOM_NODES - 1;
        *A_out = g->A[k];
        *V_out = g->V[k] + g->A[k] * (x - g->x_max_m);
        return;
    }
    double u = x / g->dx_m;
    int k = (int)u;
    if (k > CU_GEOM_NODES - 2)
        k = CU_GEOM_NODES - 2;
    double dx = g->dx_m, t = (x - k * dx) / dx;
    double a0 = g->A[k], a1 = g->A[k + 1], d0 = g->dA[k] * dx, d1 = g->dA[k + 1] * dx;
    double c2 = 3.0 * (a1 - a0) - 2.0 * d0 - d1;
    double c3 = 2.0 * (a0 - a1) + d0 + d1;
    *A_out = a0 + t * (d0 + t * (c2 + t * c3));
    *V_out = g->V[k] + dx * t * (a0 + t * (d0 / 2.0 + t * (c2 / 3.0 + t * c3 / 4.0)));
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

TEST(geom_eval_is_the_division_form_bit_for_bit)
{
    cu_scene sc;
    cu_error e;
    CHECK_INT(cu_scene_load("cases/sp16/central-150kg-16m.yaml", &sc, &e), CU_OK);
    static cu_geom g;
    CHECK_INT(cu_geom_build(&g, &sc.cushion, &sc.impactor, 0.0, 0.0, sc.cushion.height_m, &e), CU_OK);
    unsigned long long st = 42;
    long bad = 0, n = 0;
    for (int k = 0; k < CU_GEOM_NODES + 2; k++) {
        /* at each node and at the neighbouring doubles, where the quotient's integer part is
         * decided by its last bits, then at random points of the interval after it */
        double xk = k * g.dx_m;
        double x = xk;
        for (int s = 0; s < 8; s++)
            x = nextafter(x, -INFINITY);
        for (int s = 0; s < 40; s++) {
            double xs[2] = {x, xk + g.dx_m * ((double)(st >> 11) / 9007199254740992.0)};
            st = st * 6364136223846793005ULL + 1442695040888963407ULL;
            for (int q = 0; q < 2; q++) {
                double A, V, A0, V0;
                cu_geom_eval(&g, xs[q], &A, &V);
                eval_by_division(&g, xs[q], &A0, &V0);
                bad += !same_bits(A, A0) || !same_bits(V, V0);
                n++;
            }
            x = nextafter(x, INFINITY);
        }
    }
    CHECK(n > 20000);
    CHECK_INT(bad, 0);
    /* several tops at once: each the single evaluation's numbers */
    double depth[3] = {0.0, 0.45, sc.cushion.height_m}, A[3], V[3];
    for (int s = 0; s < 1000; s++) {
        double x = -0.1 + 2.2 * sc.cushion.height_m * s / 1000.0;
        cu_geom_eval_depths(&g, x, depth, 3, A, V);
        for (int i = 0; i < 3; i++) {
            double A1, V1;
            cu_geom_eval(&g, x - depth[i], &A1, &V1);
            CHECK(same_bits(A[i], A1) && same_bits(V[i], V1));
        }
    }
}

/* The SP 16 150 kg scene's model and trajectory, with the given method (CU_METHOD_AUTO: the
 * scene's own). */
static void solve_sp16(cu_model *m, cu_traj *tr, cu_method method)
{
    cu_scene sc;
    cu_error e;
    CHECK_INT(cu_scene_load("cases/sp16/central-150kg-16m.yaml", &sc, &e), CU_OK);
    if (method != CU_METHOD_AUTO)
        sc.solver.method = method;
    CHECK_INT(cu_model_init(m, &sc, &e), CU_OK);
    cu_run run;
    cu_traj_init(tr, m->dim);
    CHECK_INT(cu_solve(m, &sc.solver, tr, &run, &e), CU_OK);
    CHECK(tr->n > 10);
}

/* The resampling's one call a step (cu_traj_interp_step_some) gives, at every point, the numbers
 * of one cu_traj_interp_s call at its fraction i (1 / q), bit for bit, and its times are those of
 * the division form t0 + h i / q to a rounding -- on the quintic dense output of rk8pd and on the
 * cubic of bsimp (no second derivatives).  And the power form (Horner) the dense output is
 * evaluated in is the interpolant cu_traj_interp gives at that time to a rounding of the state. */
TEST(step_interpolation_is_the_pointwise_one_bit_for_bit)
{
    for (int method = 0; method < 2; method++) {
        static cu_model m;
        cu_traj tr;
        solve_sp16(&m, &tr, method ? CU_METHOD_BSIMP : CU_METHOD_AUTO);
        int idx[CU_MAX_STATE], n_idx = cu_model_force_state(&m, idx);
        long bad = 0, far = 0, pts = 0;
        for (size_t k = 0; k + 1 < tr.n; k++) {
            double t0 = tr.t[k], h = tr.t[k + 1] - t0;
            if (!(h > 0))
                continue;
            int q = 1 + (int)(k % 23) * 5; /* 1 (no interior point) ... 111 points a step */
            double ys[112 * CU_MAX_STATE], y[CU_MAX_STATE], yt[CU_MAX_STATE], ts[112];
            cu_traj_interp_step_some(&tr, k, q, idx, n_idx, ys, ts);
            for (int i = 1; i < q; i++) {
                double si = cu_traj_sample_s(i, 1.0 / q);
                cu_traj_interp_s(&tr, k, si, y);
                for (int j = 0; j < n_idx; j++)
                    bad += !same_bits(ys[(i - 1) * m.dim + idx[j]], y[idx[j]]);
                bad += !same_bits(ts[i - 1], t0 + h * si); /* the resampling's sample time */
                far += !(fabs(ts[i - 1] - (t0 + h * i / q)) <= 4e-16 * fabs(tr.t[k + 1]));
                cu_traj_interp(&tr, k, t0 + h * i / q, yt);
                for (int j = 0; j < n_idx; j++) {
                    /* the same interpolant at (nearly) the same time: x to ~1e-15 of the cushion's
                     * height, U to ~1e-15 of its scale, both far below any figure's 1e-9 */
                    int c = idx[j];
                    double slope = fabs(tr.f[k * m.dim + c]) + fabs(tr.f[(k + 1) * m.dim + c]);
                    far += !(fabs(y[c] - yt[c]) <= 1e-14 * m.scale[c] + 4e-16 * fabs(tr.t[k + 1]) * slope);
                }
                pts++;
            }
        }
        CHECK(pts > 1000);
        CHECK_INT(bad, 0);
        CHECK_INT(far, 0);
        cu_traj_free(&tr);
    }
}

/* The resampling's batched forces (cu_model_force_rows) are cu_model_force_p's at every row, and
 * the pressures' maxima the largest of its pressures, to a rounding (the table's t from a product,
 * not the division the right-hand side keeps: ~1e-16 of the force's scale, far below the figures'
 * 1e-9) -- over batches of every size around the internal one, on states from the SP 16 scene's
 * own trajectory, chamber tops and the table's nodes included.  And one row alone (the step ends,
 * stride 0) is the same number as inside a batch, bit for bit: the full series and the
 * force-only one read the same samples. */
TEST(batched_forces_are_the_single_ones_to_a_rounding)
{
    static cu_model m;
    cu_traj tr;
    solve_sp16(&m, &tr, CU_METHOD_AUTO);
    int idx[CU_MAX_STATE], n_idx = cu_model_force_state(&m, idx);
    static double ys[300 * CU_MAX_STATE];
    double F[300];
    long bad = 0, off = 0, rows = 0;
    double Fscale = 0.0;
    for (size_t k = 0; k < tr.n; k++)
        Fscale = fmax(Fscale, fabs(cu_model_force(&m, tr.y + k * m.dim)));
    for (size_t k = 0; k + 1 < tr.n; k += 3) {
        int q = 1 + (int)(k * 37 % 250); /* 1 ... 250 rows: one batch, a few, a partial last one */
        if (!(tr.t[k + 1] > tr.t[k]))
            continue;
        cu_traj_interp_step_some(&tr, k, q + 1, idx, n_idx, ys, NULL);
        if (k % 2 == 0) /* a row on a table node exactly, where the product may pick either interval */
            ys[m.ix] = 100 * m.geom.dx_m;
        double pmax[CU_MAX_CHAMBERS], pref[CU_MAX_CHAMBERS];
        for (int i = 0; i < m.n_ch; i++)
            pmax[i] = pref[i] = 0.0;
        cu_model_force_rows(&m, ys, (size_t)m.dim, (size_t)q, F, pmax);
        for (int r = 0; r < q; r++) {
            double p[CU_MAX_CHAMBERS], one, pone[CU_MAX_CHAMBERS] = {0};
            double Fp = cu_model_force_p(&m, ys + (size_t)r * m.dim, p);
            off += !(fabs(F[r] - Fp) <= 1e-14 * Fscale);
            cu_model_force_rows(&m, ys + (size_t)r * m.dim, 0, 1, &one, pone);
            bad += !same_bits(F[r], one);
            for (int i = 0; i < m.n_ch; i++)
                if (p[i] > pref[i])
                    pref[i] = p[i];
            rows++;
        }
        for (int i = 0; i < m.n_ch; i++)
            off += !(fabs(pmax[i] - pref[i]) <= 1e-14 * pref[i]);
    }
    CHECK(rows > 1000);
    CHECK_INT(bad, 0);
    CHECK_INT(off, 0);
    cu_traj_free(&tr);
}
