/* sim_output.c -- formatting of simulation results. */
#include "sim_output.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

static void num_or_null(cu_json *j, const char *key, int present, double v)
{
    if (present)
        cu_json_kv_number(j, key, v);
    else
        cu_json_kv_null(j, key);
}

/* an object of three equally long number arrays */
static void columns_json(cu_json *j, const char *name, const char *const keys[3], const double *const vals[3], int n)
{
    cu_json_key(j, name);
    cu_json_begin_object(j);
    for (int a = 0; a < 3; a++) {
        cu_json_key(j, keys[a]);
        cu_json_begin_array(j);
        for (int k = 0; k < n; k++)
            cu_json_number(j, vals[a][k]);
        cu_json_end_array(j);
    }
    cu_json_end_object(j);
}

/* The dynamic tip-over result (docs/model.md Sec. 11), with the tilt over the impact and the
 * tail after it. */
static void tip_json(cu_json *j, const cu_tip_result *t)
{
    cu_json_key(j, "tip_over");
    cu_json_begin_object(j);
    cu_json_kv_real(j, "stability_margin", t->min_margin);
    cu_json_kv_real(j, "load_factor", t->load_factor);
    cu_json_kv_real(j, "lift_factor", t->lift_factor);
    cu_json_kv_real(j, "tilt_margin", t->tilt_margin);
    cu_json_kv_number(j, "max_tilt_rad", t->max_tilt_rad);
    cu_json_kv_number(j, "max_tilt_time_s", t->t_min_margin_s);
    cu_json_kv_number(j, "max_tilt_rate_rad_s", t->max_tilt_rate_rad_s);
    cu_json_kv_number(j, "no_return_tilt_rad", t->no_return_tilt_rad);
    cu_json_kv_bool(j, "tipped", t->tipped);
    cu_json_kv_real(j, "tip_time_s", t->tip_time_s);
    cu_json_kv_bool(j, "undecided", t->undecided);
    cu_json_kv_bool(j, "slid", t->slid);
    cu_json_kv_real(j, "slide_time_s", t->slide_time_s);
    cu_json_kv_number(j, "slide_distance_m", t->slide_distance_m);
    cu_json_kv_real(j, "jumper_stick_time_s", t->jumper_stick_time_s);
    cu_json_kv_bool(j, "on_frame_tube", t->on_tube);
    cu_json_kv_real(j, "min_wall_margin", t->min_wall_margin);
    cu_json_kv_real(j, "min_wall_margin_time_s", t->t_min_wall_margin_s);
    cu_json_kv_number(j, "coupling_rel", t->coupling_rel);
    cu_json_kv_number(j, "end_time_s", t->end_time_s);
    const char *keys[3] = {"t_s", "tilt_rad", "tilt_rate_rad_s"};
    const double *vals[3] = {t->hist_t_s, t->hist_tilt_rad, t->hist_rate_rad_s};
    columns_json(j, "history", keys, vals, t->n_hist);
    cu_json_end_object(j);
}

void cu_sim_result_json_members(cu_json *j, const cu_sim_result *r)
{
    cu_json_kv_string(j, "scene", r->scene);
    cu_json_kv_number(j, "impact_velocity_m_s", r->impact_velocity_m_s);
    cu_json_kv_number(j, "peak_force_N", r->peak_force_N);
    cu_json_kv_number(j, "clip3ms_force_N", r->clip3ms_force_N);
    cu_json_kv_number(j, "peak_accel_g", r->peak_accel_g);
    cu_json_kv_number(j, "clip3ms_accel_g", r->clip3ms_accel_g);
    cu_json_kv_number(j, "clip3ms_cumulative_accel_g", r->clip3ms_cumulative_accel_g);
    cu_json_kv_number(j, "clip3ms_cumulative_force_N", r->clip3ms_cumulative_force_N);
    cu_json_kv_number(j, "t_peak_s", r->t_peak_s);
    cu_json_kv_number(j, "clip3ms_t_start_s", r->clip3ms_t_start_s); /* the window is [start, start + 3 ms] */
    num_or_null(j, "hic15", r->has_hic, r->hic15);
    num_or_null(j, "hic15_t1_s", r->has_hic, r->hic15_t1_s);
    num_or_null(j, "hic15_t2_s", r->has_hic, r->hic15_t2_s);
    num_or_null(j, "hic36", r->has_hic, r->hic36);
    num_or_null(j, "hic36_t1_s", r->has_hic, r->hic36_t1_s);
    num_or_null(j, "hic36_t2_s", r->has_hic, r->hic36_t2_s);
    cu_json_kv_number(j, "max_penetration_m", r->max_penetration_m);
    cu_json_kv_number(j, "min_clearance_m", r->min_clearance_m);
    cu_json_kv_bool(j, "ground_contact", r->ground_contact);
    num_or_null(j, "ground_contact_time_s", r->ground_contact, r->ground_contact_time_s);
    num_or_null(j, "ground_contact_velocity_m_s", r->ground_contact, r->ground_contact_velocity_m_s);
    num_or_null(j, "rebound_velocity_m_s", r->end == CU_END_SEPARATED, r->rebound_velocity_m_s);
    if (r->n_clip > 0) {
        const char *keys[3] = {"durations_s", "continuous_g", "cumulative_g"};
        const double *vals[3] = {r->clip_T_s, r->clip_cont_g, r->clip_cum_g};
        columns_json(j, "clip_curve", keys, vals, r->n_clip);
    }
    cu_json_key(j, "peak_pressure_Pa");
    cu_json_begin_object(j);
    for (int i = 0; i < r->n_ch; i++)
        cu_json_kv_number(j, r->chamber_name[i], r->peak_pressure_Pa[i]);
    cu_json_end_object(j);
    num_or_null(j, "min_stability_margin", r->tip.applicable, r->tip.min_margin);
    cu_json_kv_bool(j, "tipped", r->tip.tipped);
    num_or_null(j, "tip_time_s", r->tip.tipped, r->tip.tip_time_s);
    if (r->tip.applicable)
        tip_json(j, &r->tip);
    cu_json_kv_number(j, "energy_residual_rel", r->energy_residual_rel);
    cu_json_kv_string(j, "end_reason", cu_end_reason_name(r->end));
    cu_json_kv_number(j, "duration_s", r->duration_s);
    cu_json_key(j, "solver");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "method", cu_method_name(r->run.method));
    cu_json_kv_number(j, "rtol", r->rtol);
    cu_json_kv_int(j, "steps", r->run.steps);
    cu_json_kv_int(j, "event_steps", r->run.event_steps);
    cu_json_kv_int(j, "rhs_evals", (long)r->run.rhs_evals);
    cu_json_kv_bool(j, "stiff_switch", r->run.stiff_switch);
    cu_json_kv_number(j, "cpu_s", r->run.cpu_s);
    cu_json_end_object(j);
}

void cu_sim_result_json(FILE *fp, const cu_sim_result *r, const cu_sim_errors *errs)
{
    cu_json j;
    cu_json_init(&j, fp, 1);
    cu_json_begin_object(&j);
    cu_sim_result_json_members(&j, r);
    if (errs) {
        cu_json_key(&j, "numerical_error");
        cu_json_begin_object(&j);
        cu_sim_errors_json_members(&j, errs);
        cu_json_end_object(&j);
    }
    cu_json_end_object(&j);
}

void cu_series_write_csv(FILE *fp, const cu_series *s, const cu_sim_result *r)
{
    fprintf(fp, "t_s,x_m,v_m_s,a_g,F_N,F_ground_N");
    for (int i = 0; i < s->n_ch; i++)
        fprintf(fp, ",p_%s_Pa", r->chamber_name[i]);
    fprintf(fp, ",clearance_m\n");
    for (size_t k = 0; k < s->n; k++) {
        fprintf(fp, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", s->t_s[k], s->x_m ? s->x_m[k] : NAN, s->v_m_s ? s->v_m_s[k] : NAN,
                s->accel_g[k], s->force_N[k], s->ground_force_N[k]);
        for (int i = 0; i < s->n_ch; i++)
            fprintf(fp, ",%.9g", s->p_Pa[i] ? s->p_Pa[i][k] : NAN);
        fprintf(fp, ",%.9g\n", s->clearance_m ? s->clearance_m[k] : NAN);
    }
}

/* An error bar as printed: rounded up to two significant digits, so that what a reader takes
 * from the line is never smaller than the bar. */
static double round_up_2sig(double err)
{
    if (!(err > 0) || !isfinite(err))
        return err;
    double q = pow(10.0, floor(log10(err)) - 1.0);
    double up = ceil(err / q * (1.0 - 4.0 * DBL_EPSILON)) * q; /* err already on the grid stays */
    return up < err ? nextafter(up + q, INFINITY) : up;
}

/* "value" or "value +- err" with `decimals` decimals.  The bar printed is the error of the number
 * as printed: the numerical bar plus half a unit of the last printed decimal (a bar smaller than
 * the rounding would otherwise hide it), rounded up (round_up_2sig). */
static void vfmt(char *buf, size_t n, int decimals, double v, const cu_sim_errors *e, double err)
{
    int k = snprintf(buf, n, "%10.*f", decimals, v);
    if (e && k > 0 && (size_t)k < n) {
        if (isinf(err))
            snprintf(buf + k, n - k, " +- inf (the check run disagrees)");
        else if (!isnan(err))
            snprintf(buf + k, n - k, " +- %.1e", round_up_2sig(err + 0.5 * pow(10.0, -decimals)));
    }
}

void cu_sim_print_summary(FILE *fp, const cu_sim_result *r, const cu_sim_errors *e)
{
    char b[128];
    fprintf(fp, "scene: %s\n", r->scene);
    fprintf(fp, "  impact velocity        %10.3f m/s\n", r->impact_velocity_m_s);
    vfmt(b, sizeof b, 1, r->peak_force_N, e, e ? e->peak_force_N : NAN);
    fprintf(fp, "  peak force             %s N\n", b);
    vfmt(b, sizeof b, 1, r->clip3ms_force_N, e, e ? e->clip3ms_force_N : NAN);
    fprintf(fp, "  3 ms clip force        %s N\n", b);
    vfmt(b, sizeof b, 1, r->clip3ms_cumulative_force_N, e, e ? e->clip3ms_cumulative_force_N : NAN);
    fprintf(fp, "  3 ms clip force (cum.) %s N\n", b);
    vfmt(b, sizeof b, 3, r->peak_accel_g, e, e ? e->peak_accel_g : NAN);
    fprintf(fp, "  peak acceleration      %s g\n", b);
    vfmt(b, sizeof b, 3, r->clip3ms_accel_g, e, e ? e->clip3ms_accel_g : NAN);
    fprintf(fp, "  3 ms clip (continuous) %s g\n", b);
    vfmt(b, sizeof b, 3, r->clip3ms_cumulative_accel_g, e, e ? e->clip3ms_cumulative_accel_g : NAN);
    fprintf(fp, "  3 ms clip (cumulative) %s g\n", b);
    if (r->has_hic) {
        vfmt(b, sizeof b, 1, r->hic15, e, e ? e->hic15 : NAN);
        fprintf(fp, "  HIC15                  %s\n", b);
        vfmt(b, sizeof b, 1, r->hic36, e, e ? e->hic36 : NAN);
        fprintf(fp, "  HIC36                  %s\n", b);
    }
    vfmt(b, sizeof b, 4, r->max_penetration_m, e, e ? e->max_penetration_m : NAN);
    fprintf(fp, "  max penetration        %s m\n", b);
    vfmt(b, sizeof b, 4, r->min_clearance_m, e, e ? e->min_clearance_m : NAN);
    fprintf(fp, "  min clearance          %s m\n", b);
    if (r->ground_contact)
        fprintf(fp, "  GROUND CONTACT at t = %.4f s with %.2f m/s\n", r->ground_contact_time_s,
                r->ground_contact_velocity_m_s);
    if (r->end == CU_END_SEPARATED) {
        vfmt(b, sizeof b, 4, r->rebound_velocity_m_s, e, e ? e->rebound_velocity_m_s : NAN);
        fprintf(fp, "  rebound velocity       %s m/s\n", b);
    }
    for (int i = 0; i < r->n_ch; i++)
        fprintf(fp, "  peak pressure %-8s %10.0f Pa (%.1f kPa gauge)\n", r->chamber_name[i], r->peak_pressure_Pa[i],
                (r->peak_pressure_Pa[i] - r->ambient_pressure_Pa) / 1000.0);
    if (r->tip.applicable) {
        vfmt(b, sizeof b, 4, r->tip.min_margin, e, e ? e->min_stability_margin : NAN);
        fprintf(fp, "  stability margin       %s (largest tilt %.3g rad at t = %.4f s of %.3g rad no return)%s\n", b,
                r->tip.max_tilt_rad, r->tip.t_min_margin_s, r->tip.no_return_tilt_rad, r->tip.tipped ? "  TIPPED OVER" : "");
        fprintf(fp, "  tip-over load factor   %10.4g%s%s\n", r->tip.load_factor, r->tip.slid ? "  base SLID" : "",
                r->tip.min_wall_margin < 0 ? "  side walls WRINKLE" : "");
    }
    fprintf(fp, "  energy residual        %10.2e of the impact energy\n", r->energy_residual_rel);
    fprintf(fp, "  end                    %s at t = %.4f s\n", cu_end_reason_name(r->end), r->duration_s);
    fprintf(fp, "  solver                 %s, rtol %.0e, %ld steps, %lu rhs evaluations, %.3f s cpu%s\n",
            cu_method_name(r->run.method), r->rtol, r->run.steps, r->run.rhs_evals, r->run.cpu_s,
            r->run.stiff_switch ? " (auto: switched to implicit)" : "");
    if (e)
        fprintf(fp, "  error bars             2 |f(run) - f(check)| + sampling bound + tolerance floor (run's step cap "
                    "%.3g ms; check run at rtol %.0e, step cap %.3g ms, sampling %.3g us)\n",
                1e3 * e->run_max_step_s, e->ref_rtol, 1e3 * e->check_max_step_s, 1e6 * e->check_sample_interval_s);
}

/* One number of a series; in compact output a line break after every 16th, because readers
 * (jsonread.c) find a value's column by scanning its line: one line of megabytes would make
 * reading quadratic.  Whitespace between tokens is valid JSON. */
static void series_number(cu_json *j, double v, size_t i)
{
    cu_json_number(j, v);
    if (!j->pretty && i % 16 == 15)
        fputc('\n', j->fp);
}

static void array_of(cu_json *j, const char *key, const double *v, const size_t *idx, size_t n)
{
    cu_json_key(j, key);
    cu_json_begin_array(j);
    for (size_t i = 0; i < n; i++)
        series_number(j, v[idx[i]], i);
    cu_json_end_array(j);
}

void cu_series_json(cu_json *j, const cu_series *s, const cu_sim_result *r, size_t max_points)
{
    size_t n = s->n, cap = max_points < 4 ? 4 : max_points;
    size_t *idx = n ? malloc((n + 1) * sizeof *idx) : NULL;
    size_t m = 0;
    if (!idx) {
        cu_json_null(j);
        return;
    }
    size_t bucket = n <= cap ? 1 : (2 * n + cap - 1) / cap;
    for (size_t b = 0; b < n; b += bucket) {
        size_t end = b + bucket < n ? b + bucket : n, best = b;
        for (size_t k = b; k < end; k++)
            if (s->accel_g[k] > s->accel_g[best])
                best = k;
        idx[m++] = b;
        if (best != b)
            idx[m++] = best;
    }
    if (idx[m - 1] != n - 1)
        idx[m++] = n - 1;
    cu_json_begin_object(j);
    array_of(j, "t_s", s->t_s, idx, m);
    array_of(j, "accel_g", s->accel_g, idx, m);
    array_of(j, "force_N", s->force_N, idx, m);
    if (s->x_m) {
        array_of(j, "x_m", s->x_m, idx, m);
        array_of(j, "clearance_m", s->clearance_m, idx, m);
        cu_json_key(j, "p_Pa");
        cu_json_begin_object(j);
        for (int c = 0; c < s->n_ch; c++)
            array_of(j, r->chamber_name[c], s->p_Pa[c], idx, m);
        cu_json_end_object(j);
    }
    if (s->stability_margin)
        array_of(j, "stability_margin", s->stability_margin, idx, m);
    if (s->tilt_rad) {
        array_of(j, "tilt_rad", s->tilt_rad, idx, m);
        array_of(j, "tilt_rate_rad_s", s->tilt_rate_rad_s, idx, m);
    }
    if (s->energy_J[0]) {
        static const char *names[CU_ENERGY_PARTS] = {"kinetic", "potential (-m g x)", "stored in the gas",
                                                     "vented (above ambient enthalpy)"};
        double *sum = calloc(m, sizeof *sum);
        if (sum) {
            cu_json_key(j, "energy_J");
            cu_json_begin_object(j);
            for (int p = 0; p < CU_ENERGY_PARTS; p++) {
                cu_json_key(j, names[p]);
                cu_json_begin_array(j);
                for (size_t i = 0; i < m; i++) {
                    sum[i] += s->energy_J[p][idx[i]];
                    series_number(j, s->energy_J[p][idx[i]], i);
                }
                cu_json_end_array(j);
            }
            cu_json_key(j, "sum");
            cu_json_begin_array(j);
            for (size_t i = 0; i < m; i++)
                series_number(j, sum[i], i);
            cu_json_end_array(j);
            cu_json_end_object(j);
        }
        free(sum);
    }
    cu_json_end_object(j);
    free(idx);
}
