/* simulate.c -- run a scene and measure the impact. */
#include "simulate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "metrics.h"

/* After separation the body flies free: the accelerometer reads 0.  The signal is extended by
 * this much zero so that windows (3 ms clip, HIC, the clip curve up to 150 ms) may reach past
 * a short contact. */
#define CU_FREE_FLIGHT_TAIL_S 0.15

void cu_series_free(cu_series *s)
{
    if (!s)
        return;
    free(s->t_s);
    free(s->force_N);
    free(s->accel_g);
    free(s->ground_force_N);
    free(s->x_m);
    free(s->v_m_s);
    free(s->clearance_m);
    free(s->stability_margin);
    free(s->tilt_rad);
    free(s->tilt_rate_rad_s);
    for (int i = 0; i < CU_ENERGY_PARTS; i++)
        free(s->energy_J[i]);
    for (int i = 0; i < CU_MAX_CHAMBERS; i++)
        free(s->p_Pa[i]);
    memset(s, 0, sizeof *s);
}

/* full: every series of CU_SIM_SERIES; want_x: the penetration too without the others (the
 * tip-over check reads t, F and x only).  block: the series of a run nobody keeps (run_block),
 * carved out of it -- the plate's force is the contact force's array itself. */
static int series_alloc(cu_series *s, size_t n, int n_ch, int full, int want_x, double *block)
{
    memset(s, 0, sizeof *s);
    s->n_ch = n_ch;
    if (block) {
        s->t_s = block;
        s->force_N = s->ground_force_N = block + n;
        s->accel_g = block + 2 * n;
        s->x_m = want_x ? block + 3 * n : NULL;
        return 0;
    }
    s->t_s = malloc(n * sizeof(double));
    s->force_N = malloc(n * sizeof(double));
    s->accel_g = malloc(n * sizeof(double));
    s->ground_force_N = malloc(n * sizeof(double));
    int ok = s->t_s && s->force_N && s->accel_g && s->ground_force_N;
    if (want_x || full) {
        s->x_m = malloc(n * sizeof(double));
        ok = ok && s->x_m;
    }
    if (full) {
        s->v_m_s = malloc(n * sizeof(double));
        s->clearance_m = malloc(n * sizeof(double));
        ok = ok && s->v_m_s && s->clearance_m;
        for (int i = 0; i < n_ch; i++) {
            s->p_Pa[i] = malloc(n * sizeof(double));
            ok = ok && s->p_Pa[i];
        }
        for (int i = 0; i < CU_ENERGY_PARTS; i++) {
            s->energy_J[i] = malloc(n * sizeof(double));
            ok = ok && s->energy_J[i];
        }
    }
    return ok ? 0 : -1;
}

/* One sample at state y: the force as the resampling computes it at every point
 * (cu_model_force_rows), the acceleration F (1 / (m g)) with inv_W = 1 / (m g), and with the full
 * series the rest of the observation.  The force and acceleration do not come from the
 * observation, so that the full series and the force-only one hold the same numbers. */
static void sample(const cu_model *m, cu_series *s, size_t j, double t, const double *y, int full,
                   double inv_W, double *peak_p)
{
    double F;
    cu_model_force_rows(m, y, 0, 1, &F, peak_p);
    s->t_s[j] = t;
    s->force_N[j] = F;
    s->accel_g[j] = F * inv_W;
    s->ground_force_N[j] = F; /* the plate reads the contact force (cu_model_observe) */
    if (s->x_m)
        s->x_m[j] = y[m->ix]; /* = cu_model_observe's x_m */
    if (!full)
        return;
    cu_obs o;
    cu_model_observe(m, y, &o);
    s->v_m_s[j] = o.v_m_s;
    s->clearance_m[j] = o.clearance_m;
    for (int i = 0; i < m->n_ch; i++)
        s->p_Pa[i][j] = o.p_Pa[i];
    /* Relative to the cushion at rest: U + p_amb V changes by megajoules of air that merely
     * leaves at ambient enthalpy; what counts is the part above that, c_p T_amb per kg gone. */
    double M = 0.0, M0 = 0.0, U0 = 0.0, V0 = 0.0;
    for (int i = 0; i < m->n_ch; i++) {
        M += o.m_kg[i];
        M0 += m->mass_const_kg[i];
        U0 += m->y0[m->iU[i]];
        V0 += m->vol0_m3[i];
    }
    double gone = m->gas.cp_J_kgK * m->T_amb_K * (M0 - M);
    double vented = o.vented_J - gone;
    double stored = (o.gas_J + o.ambient_work_J) - (U0 + m->p_amb_Pa * V0) + gone;
    double parts[CU_ENERGY_PARTS] = {o.kinetic_J, o.potential_J, stored, vented};
    for (int i = 0; i < CU_ENERGY_PARTS; i++)
        s->energy_J[i][j] = parts[i];
}

/* Samples of the dense resampling (every accepted step cut into pieces no longer than dt, and
 * the free-flight tail's two) and the most pieces of one step. */
static size_t resample_count(const cu_traj *tr, double dt, int tail, size_t *qmax_out)
{
    size_t n = 1, qmax = 1;
    for (size_t k = 0; k + 1 < tr->n; k++) {
        double h = tr->t[k + 1] - tr->t[k];
        size_t q = (size_t)fmax(1.0, ceil(h / dt));
        n += q;
        qmax = q > qmax ? q : qmax;
    }
    if (qmax_out)
        *qmax_out = qmax;
    return tail ? n + 2 : n;
}

/* The sampling bound's terms of a step: the larger of *ma and the largest |a[c+1] - 2 a[c] +
 * a[c-1]| / 8 over c in [c0, c1), and the same of F into *mF.  The running maxima stay in
 * registers (kept in the series, they were loaded and stored at every sample), one per series in
 * one loop, and the division by 8 is made once, on the largest: a non-decreasing function of it,
 * so the same number as the largest quotient. */
static void max_second_diffs(const double *a, const double *F, size_t c0, size_t c1, double *ma, double *mF)
{
    double xa = 0.0, xF = 0.0;
    if (c0 < c1) {
        double a0 = a[c0 - 1], a1 = a[c0], F0 = F[c0 - 1], F1 = F[c0]; /* the window slides */
        for (size_t c = c0; c < c1; c++) {
            double a2 = a[c + 1], F2 = F[c + 1];
            double da = fabs(a2 - 2.0 * a1 + a0), dF = fabs(F2 - 2.0 * F1 + F0);
            xa = da > xa ? da : xa;
            xF = dF > xF ? dF : xF;
            a0 = a1, a1 = a2, F0 = F1, F1 = F2;
        }
    }
    xa /= 8.0;
    xF /= 8.0;
    *ma = xa > *ma ? xa : *ma;
    *mF = xF > *mF ? xF : *mF;
}

/* Dense resampling: every accepted step cut into pieces no longer than dt, n samples and at most
 * qmax pieces a step (resample_count, which the caller has run to size the block).  block: the series
 * memory (series_alloc), NULL: arrays of their own. */
static cu_status resample(const cu_model *m, const cu_traj *tr, double dt, int full, int want_x, int tail,
                          size_t n, size_t qmax, double *block, cu_series *s, double *peak_p, cu_error *err)
{
    /* Without the full series a step is resampled in batches: its interior points interpolated
     * in one call (cu_traj_interp_step_some) into the rows of ys, the step's end state after them,
     * and the forces of all rows in one call (cu_model_force_rows) into Fq -- the same numbers as
     * point by point, with the calls and the table look-ups' waits of 5000 points overlapped. */
    double *ys = full ? NULL : malloc(qmax * ((size_t)tr->dim + 1) * sizeof *ys); /* qmax >= 1 */
    double *Fq = ys ? ys + qmax * (size_t)tr->dim : NULL;
    if (series_alloc(s, n, m->n_ch, full, want_x, block) || (!full && !ys)) {
        free(ys);
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (time series)");
    }
    double y[CU_MAX_STATE];
    /* Without the full series only the force's inputs need interpolating. */
    int idx[CU_MAX_STATE], n_idx = cu_model_force_state(m, idx);
    /* one product a sample, not a division (the same in both branches, so that the full series
     * and the force-only one agree to the bit) */
    const double inv_W = 1.0 / (m->body_mass_kg * m->gravity_m_s2);
    size_t j = 0;
    sample(m, s, j++, tr->t[0], tr->y, full, inv_W, peak_p);
    for (size_t k = 0; k + 1 < tr->n; k++) {
        double t0 = tr->t[k], h = tr->t[k + 1] - t0;
        if (h <= 0.0) {
            /* the two sides of a discontinuity recorded at one time (solver.c): a jump, drawn as
             * a rise over a picosecond so that time stays strictly increasing */
            memcpy(y, tr->y + (k + 1) * tr->dim, tr->dim * sizeof *y);
            sample(m, s, j, s->t_s[j - 1] + 1e-12 * fmax(1.0, fabs(t0)), y, full, inv_W, peak_p);
            j++;
            continue;
        }
        int q = (int)fmax(1.0, ceil(h / dt));
        size_t first = j - 1; /* the sample at the step's start */
        if (!full) {
            cu_traj_interp_step_some(tr, k, q, idx, n_idx, ys, s->t_s + j); /* the times too */
            memcpy(ys + (size_t)(q - 1) * tr->dim, tr->y + (k + 1) * tr->dim, tr->dim * sizeof *ys);
            cu_model_force_rows(m, ys, (size_t)tr->dim, (size_t)q, Fq, peak_p);
            /* sample()'s force-only branch, series by series (each loop without a branch) */
            const size_t uq = (size_t)q;
            for (size_t i = 0; i < uq; i++) {
                s->force_N[j + i] = Fq[i];
                s->accel_g[j + i] = Fq[i] * inv_W;
            }
            if (s->ground_force_N != s->force_N) /* the run block's are one array */
                memcpy(s->ground_force_N + j, Fq, uq * sizeof *Fq); /* the plate reads the contact force */
            if (s->x_m) /* the row's x: the interpolant's, as the full branch takes it */
                for (size_t i = 0; i < uq; i++)
                    s->x_m[j + i] = ys[i * (size_t)tr->dim + m->ix];
            s->t_s[j + uq - 1] = tr->t[k + 1]; /* the step's end at its own time */
            j += uq;
        } else {
            const double iq = 1.0 / q;
            for (int i = 1; i <= q; i++) {
                /* the points and times cu_traj_interp_step_some takes */
                double si = cu_traj_sample_s(i, iq), t = i == q ? tr->t[k + 1] : t0 + h * si;
                if (i == q)
                    memcpy(y, tr->y + (k + 1) * tr->dim, tr->dim * sizeof *y);
                else
                    cu_traj_interp_s(tr, k, si, y);
                sample(m, s, j++, t, y, full, inv_W, peak_p);
            }
        }
        if (tr->ymid) {
            /* the dense output's own error, at the midpoint where the quintic Hermite's is largest */
            double p[CU_MAX_CHAMBERS], W = m->body_mass_kg * m->gravity_m_s2;
            cu_traj_interp(tr, k, t0 + 0.5 * h, y);
            double Fi = cu_model_force_p(m, y, p), Ft = cu_model_force_p(m, tr->ymid + k * tr->dim, p);
            s->interp_bound_accel_g = fmax(s->interp_bound_accel_g, fabs(Fi / W - Ft / W));
            s->interp_bound_force_N = fmax(s->interp_bound_force_N, fabs(Fi - Ft));
        }
        /* second differences centred inside the step */
        max_second_diffs(s->accel_g, s->force_N, first + 1, j - 1, &s->sampling_bound_accel_g, &s->sampling_bound_force_N);
    }
    if (tail) {
        /* free flight after separation: zero force from just after the end (known: nothing
         * touches the body) */
        double te = s->t_s[j - 1];
        double tt[2] = {te + 1e-9, te + CU_FREE_FLIGHT_TAIL_S};
        for (int i = 0; i < 2; i++) {
            s->t_s[j] = tt[i];
            s->force_N[j] = 0.0;
            s->accel_g[j] = 0.0;
            s->ground_force_N[j] = 0.0;
            if (s->x_m)
                s->x_m[j] = NAN;
            if (full) {
                s->v_m_s[j] = NAN;
                s->clearance_m[j] = NAN;
                /* the model stops at separation: what the chambers do afterwards was never
                 * computed, so it is not known -- not ambient, not the last value (a chart
                 * shows a gap, the CSV nan, the JSON null) */
                for (int c = 0; c < m->n_ch; c++)
                    s->p_Pa[c][j] = NAN;
                for (int c = 0; c < CU_ENERGY_PARTS; c++)
                    s->energy_J[c][j] = NAN; /* the body has left: the audit ended at separation */
            }
            j++;
        }
    }
    free(ys);
    s->n = j;
    s->sample_interval_s = dt;
    return CU_OK;
}

/* A run whose series nobody keeps (no series asked for) holds its samples -- t, F, a, with the
 * tip-over check x and the check's three results -- and, without a workspace from the caller, the
 * metrics' scratch in one block.  Several blocks of a scene, each freed at its end, made glibc
 * return the heap's top to the kernel after every scene and fault the pages in again at the next
 * (issue 14: 117 page faults, a tenth of a scene): its trim threshold follows the largest block
 * freed.  NULL when the series is kept (cu_series arrays of their own) or out of memory
 * (*ws_bytes 0 then).  *ws_mem: where the scratch starts. */
static double *run_block(size_t n, int tip, int own_ws, void **ws_mem, size_t *ws_bytes)
{
    size_t nser = (tip ? 7 : 3) * n; /* t, F, a; x and the three tip-over series */
    nser += nser % 2;                /* the scratch 16-byte aligned, as malloc's */
    *ws_bytes = own_ws ? cu_metric_impact_scratch(n, CU_CLIP_CURVE_N, 1) : 0;
    double *b = malloc(nser * sizeof(double) + *ws_bytes);
    if (!b)
        *ws_bytes = 0;
    *ws_mem = b ? b + nser : NULL;
    return b;
}

cu_status cu_simulate(const cu_scene *scene, const cu_sim_opts *opts, cu_sim_result *r, cu_series *out_series,
                      cu_error *err)
{
    return cu_simulate_ws(scene, opts, NULL, r, out_series, err);
}

cu_status cu_simulate_ws(const cu_scene *scene, const cu_sim_opts *opts, cu_metrics_ws *mws, cu_sim_result *r,
                         cu_series *out_series, cu_error *err)
{
    return cu_simulate_cached(scene, opts, mws, NULL, r, out_series, err);
}

cu_status cu_simulate_cached(const cu_scene *scene, const cu_sim_opts *opts, cu_metrics_ws *mws,
                             cu_geom_cache *gcache, cu_sim_result *r, cu_series *out_series, cu_error *err)
{
    return cu_simulate_cached_hint(scene, opts, NAN, 0.0, mws, gcache, r, out_series, err);
}

cu_status cu_simulate_cached_hint(const cu_scene *scene, const cu_sim_opts *opts, double tip_lf_hint,
                                  double tip_lf_hint_rel, cu_metrics_ws *mws, cu_geom_cache *gcache,
                                  cu_sim_result *r, cu_series *out_series, cu_error *err)
{
    cu_metrics_ws *own_ws = NULL;
    double *block = NULL; /* run_block */
    cu_sim_opts def = {CU_SIM_HIC, 0.0};
    if (!opts)
        opts = &def;
    memset(r, 0, sizeof *r);
    snprintf(r->scene, sizeof r->scene, "%s", scene->name);
    r->impact_velocity_m_s = scene->impact_velocity_m_s;
    r->rtol = scene->solver.rtol;
    r->rebound_velocity_m_s = NAN;

    cu_model *m = malloc(sizeof *m);
    if (!m)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (model)");
    cu_status st = cu_model_init_cached(m, scene, gcache, err);
    if (st) {
        free(m);
        return st;
    }
    cu_traj tr;
    cu_traj_init(&tr, m->dim);
    tr.want_mid = (opts->what & CU_SIM_DENSE_CHECK) != 0;
    st = cu_solve(m, &scene->solver, &tr, &r->run, err);
    cu_series series;
    memset(&series, 0, sizeof series);
    if (st)
        goto done;

    r->end = r->run.end;
    r->duration_s = r->run.t_end_s;
    r->energy_residual_rel = r->run.energy_residual_rel;
    r->max_penetration_m = r->run.x_max_m;
    r->min_clearance_m = m->clear0_m - r->run.x_max_m;
    r->ground_contact = r->run.ground_contact;
    r->ground_contact_time_s = r->run.ground_contact ? r->run.t_ground_s : NAN;
    r->ground_contact_velocity_m_s = r->run.ground_contact ? r->run.v_ground_m_s : NAN;
    r->rebound_velocity_m_s = r->run.v_rebound_m_s;
    r->n_ch = m->n_ch;
    r->ambient_pressure_Pa = m->p_amb_Pa;
    for (int i = 0; i < m->n_ch; i++) {
        snprintf(r->chamber_name[i], CU_NAME_MAX, "%s", scene->cushion.chamber[i].name);
        r->peak_pressure_Pa[i] = 0.0;
    }

    double dt = opts->sample_interval_s > 0 ? opts->sample_interval_s : CU_DEFAULT_SAMPLE_S;
    int tip = cu_tipover_applicable(scene);
    /* the tip-over check reads the time, the force and the penetration only: without CU_SIM_SERIES
     * those come from the force-only resampling, which gives the full series' numbers to the bit
     * (issue 14: the full observation at every sample was most of an edge scene's resampling) */
    int full = (opts->what & CU_SIM_SERIES) != 0;
    const int tail = r->end == CU_END_SEPARATED;
    size_t qmax, nb = resample_count(&tr, dt, tail, &qmax), ws_bytes = 0;
    void *ws_mem = NULL;
    if (!out_series && !full && !(block = run_block(nb, tip, !mws, &ws_mem, &ws_bytes))) {
        st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (time series)");
        goto done;
    }
    st = resample(m, &tr, dt, full, tip, tail, nb, qmax, block, &series, r->peak_pressure_Pa, err);
    if (st)
        goto done;
    if (tip) {
        if (block) {
            series.stability_margin = block + 4 * nb;
            series.tilt_rad = block + 5 * nb;
            series.tilt_rate_rad_s = block + 6 * nb;
        } else {
            series.stability_margin = malloc(series.n * sizeof(double));
            series.tilt_rad = malloc(series.n * sizeof(double));
            series.tilt_rate_rad_s = malloc(series.n * sizeof(double));
        }
        if (!series.stability_margin || !series.tilt_rad || !series.tilt_rate_rad_s) {
            st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (stability margin)");
            goto done;
        }
        st = cu_tipover_eval_hint(scene, &m->geom, series.t_s, series.force_N, series.x_m, series.n,
                                  r->end == CU_END_SEPARATED, tip_lf_hint, tip_lf_hint_rel,
                                  (opts->what & CU_SIM_TIP_TAIL_HALF) != 0, &r->tip,
                                  series.stability_margin, series.tilt_rad, series.tilt_rate_rad_s, err);
        if (st)
            goto done;
    } else {
        r->tip.min_margin = r->tip.t_min_margin_s = r->tip.tip_time_s = NAN;
    }

    /* One scratch buffer for every metric: per-call buffers of this size are fresh pages each
     * time (issue 14: page faults were 8 % of a scene); without the caller's, it is the run
     * block's (run_block). */
    if (!mws && !(mws = own_ws = ws_mem ? cu_metrics_ws_lend(ws_mem, ws_bytes) : cu_metrics_ws_alloc())) {
        st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (metrics)");
        goto done;
    }
    /* The durations of the clip curve: 0, log-spaced from 0.1 ms to 150 ms, and the breakpoints of
     * the usual limit curves (DIN's 3 ms, the paper's 30-100 ms) so the curve is exact there. */
    double T[CU_CLIP_CURVE_N];
    int m2 = 0;
    if (opts->what & CU_SIM_CLIP_CURVE) {
        int n = 0;
        T[n++] = 0.0;
        for (int k = 0; k <= 25 && n < CU_CLIP_CURVE_N - 5; k++)
            T[n++] = 1e-4 * pow(10.0, k / 8.0);
        T[n++] = 3e-3, T[n++] = 30e-3, T[n++] = 50e-3, T[n++] = 100e-3, T[n++] = 150e-3;
        for (int i = 1; i < n; i++) /* insertion sort, then drop near-duplicates */
            for (int k = i; k > 0 && T[k - 1] > T[k]; k--) {
                double tmp = T[k];
                T[k] = T[k - 1];
                T[k - 1] = tmp;
            }
        for (int i = 0; i < n; i++)
            if (m2 == 0 || T[i] > T[m2 - 1] * (1 + 1e-9))
                T[m2++] = T[i];
        while (m2 > 0 && T[m2 - 1] > series.t_s[series.n - 1] - series.t_s[0])
            m2--; /* a duration longer than the record has no clip */
        memcpy(r->clip_T_s, T, (size_t)m2 * sizeof *T);
    }
    /* Every figure is computed once, on the acceleration (issue 14): the force is m g times it
     * sample by sample (accel_g = F * (1 / (m g)), one product with the same factor everywhere,
     * monotone: the force's first largest sample is at or after the acceleration's), its clips
     * are m g times the acceleration's (to a rounding, 1e-16 relative), and the plate reads the
     * contact force (ground_force_N = force_N). */
    cu_signal sa = {series.t_s, series.accel_g, series.n};
    cu_impact_req q = {3e-3, {0.0, 0.0}, r->clip_T_s, (size_t)m2};
    if (opts->what & CU_SIM_HIC)
        q.hic_W_s[0] = 15e-3, q.hic_W_s[1] = 36e-3;
    cu_impact_figs fg;
    st = cu_metric_impact_ws(mws, &sa, &q, &fg, r->clip_cont_g, r->clip_cum_g);
    if (st == CU_ENOMEM) {
        st = cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (metrics)");
        goto done;
    }
    st = CU_OK; /* an invalid signal (a non-finite sample) gives NaN figures, which no verdict passes */
    const double W = m->body_mass_kg * m->gravity_m_s2;
    if (isnan(fg.peak)) {
        r->peak_force_N = r->t_peak_s = r->peak_accel_g = r->peak_ground_force_N = NAN;
    } else {
        /* the force's own first largest sample: where the acceleration ties by a rounding of the
         * product, the force may still tell two samples apart.  Searched from the acceleration's
         * first peak on: a = F (1/(m g)) rounds a larger F to an equal or larger a, so a sample
         * with the largest F has the largest a, at or after that peak. */
        size_t im = cu_metric_first_largest(series.force_N, series.n, fg.i_peak);
        r->peak_force_N = series.force_N[im];
        r->t_peak_s = series.t_s[im];
        r->peak_accel_g = fg.peak;
        r->peak_ground_force_N = r->peak_force_N;
    }
    /* A signal shorter than the window (a contact cut short by ground contact) has no clip:
     * NaN, which every verdict treats as not passing. */
    r->clip3ms_accel_g = fg.clip;
    r->clip3ms_t_start_s = fg.clip_t_start;
    r->clip3ms_force_N = W * fg.clip;
    r->clip3ms_cumulative_accel_g = fg.clip_cum;
    r->clip3ms_cumulative_force_N = W * fg.clip_cum;
    if (fg.curve_ok)
        r->n_clip = m2;
    if (opts->what & CU_SIM_HIC) {
        r->has_hic = 1;
        r->hic15 = fg.hic[0][0], r->hic15_t1_s = fg.hic[0][1], r->hic15_t2_s = fg.hic[0][2];
        r->hic36 = fg.hic[1][0], r->hic36_t1_s = fg.hic[1][1], r->hic36_t2_s = fg.hic[1][2];
    }
done:
    cu_metrics_ws_free(own_ws);
    if (block)
        free(block); /* the series' arrays, the scratch: nothing in it was handed out */
    else if (out_series && st == CU_OK)
        *out_series = series;
    else
        cu_series_free(&series);
    cu_traj_free(&tr);
    free(m);
    return st;
}
