/* convergence.c -- work-precision study of one scene. */
#include "convergence.h"
#include "progress.h"

#include <math.h>
#include <string.h>
#include <time.h>

#include "chart.h"
#include "json.h"
#include "pdfdoc.h"

#define CU_CONV_SAMPLE_S 5e-6
#define CU_CONV_REF_RTOL 1e-12
#define CU_CONV_REF_MAX_STEP_S 1e-4 /* s: the reference's step cap (0.1 ms) */

static const char *fig_names[CU_FIG_COUNT] = {"clip3ms_accel_g", "clip3ms_cumulative_accel_g", "peak_accel_g",
                                              "hic15", "hic36", "max_penetration_m", "min_clearance_m",
                                              "rebound_velocity_m_s", "min_stability_margin"};

const char *cu_fig_name(int fig) { return fig >= 0 && fig < CU_FIG_COUNT ? fig_names[fig] : "?"; }

void cu_fig_values(const cu_sim_result *r, double v[CU_FIG_COUNT])
{
    v[CU_FIG_CLIP] = r->clip3ms_accel_g;
    v[CU_FIG_CLIP_CUM] = r->clip3ms_cumulative_accel_g;
    v[CU_FIG_PEAK] = r->peak_accel_g;
    v[CU_FIG_HIC15] = r->has_hic ? r->hic15 : NAN;
    v[CU_FIG_HIC36] = r->has_hic ? r->hic36 : NAN;
    v[CU_FIG_PENETRATION] = r->max_penetration_m;
    v[CU_FIG_CLEARANCE] = r->min_clearance_m;
    v[CU_FIG_REBOUND] = r->end == CU_END_SEPARATED ? r->rebound_velocity_m_s : NAN;
    v[CU_FIG_STABILITY] = r->tip.applicable ? r->tip.min_margin : NAN;
}

double cu_fig_scale(int fig, const double ref[CU_FIG_COUNT])
{
    /* Floors: accelerations against 1 g, HIC against 1, lengths against the penetration,
     * speeds against 0.1 m/s, the (dimensionless) margin against 1. */
    double a = fabs(ref[fig]);
    switch (fig) {
    case CU_FIG_CLIP:
    case CU_FIG_CLIP_CUM:
    case CU_FIG_PEAK: return fmax(a, 1.0);
    case CU_FIG_HIC15:
    case CU_FIG_HIC36: return fmax(a, 1.0);
    case CU_FIG_CLEARANCE: return fmax(a, fmax(fabs(ref[CU_FIG_PENETRATION]), 1e-3));
    case CU_FIG_PENETRATION: return fmax(a, 1e-3);
    case CU_FIG_REBOUND: return fmax(a, 0.1);
    default: return fmax(a, 1.0);
    }
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static cu_status run(const cu_scene *base, cu_method m, double rtol, cu_sim_result *r, double *wall, cu_error *err)
{
    cu_scene s = *base;
    s.solver.method = m;
    s.solver.rtol = rtol;
    cu_sim_opts o = {CU_SIM_HIC, CU_CONV_SAMPLE_S};
    double t0 = now_s();
    cu_status st = cu_simulate(&s, &o, r, NULL, err);
    if (wall)
        *wall = now_s() - t0;
    return st;
}

/* How closely the two reference runs must agree, per figure: HIC is maximised over windows
 * whose ends are sample times, so it moves with the sample grid by O((dt/W)^2) ~ 1e-5. */
static double agree_tol(int fig) { return fig == CU_FIG_HIC15 || fig == CU_FIG_HIC36 ? 1e-4 : CU_CONV_AGREE; }

static double max_rel_diff(const double a[CU_FIG_COUNT], const double ref[CU_FIG_COUNT], double rel[CU_FIG_COUNT])
{
    double mx = 0.0;
    for (int f = 0; f < CU_FIG_COUNT; f++) {
        if (isnan(ref[f]) && isnan(a[f])) {
            if (rel)
                rel[f] = NAN;
            continue;
        }
        double d = (isnan(ref[f]) || isnan(a[f])) ? INFINITY : fabs(a[f] - ref[f]) / cu_fig_scale(f, ref);
        if (rel)
            rel[f] = d;
        if (d > mx)
            mx = d;
    }
    return mx;
}

cu_status cu_convergence_run(const cu_scene *scene, const cu_method *methods, int n_methods, const double *rtols,
                             int n_rtols, int repeat, cu_conv_study *S, cu_progress *progress, cu_error *err)
{
    memset(S, 0, sizeof *S);
    snprintf(S->scene, sizeof S->scene, "%s", scene->name);
    if (n_methods * n_rtols > CU_CONV_MAX_POINTS || n_methods < 1 || n_rtols < 1)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, NULL, "1 to %d method/tolerance pairs expected",
                            CU_CONV_MAX_POINTS);
    if (repeat < 1)
        repeat = 1;
    cu_scene ref_scene = *scene;
    /* the step budget: 20x for rtol 1e-12, 20x more for the 0.1 ms cap below (20x the 2 ms default) */
    ref_scene.solver.max_steps = scene->solver.max_steps * 20 * 20;
    /* The reference must be much finer than every discretisation the study measures, the step
     * cap included: at the scene's cap the dense output of an implicit method (cubic Hermite)
     * alone is off by ~1e-5 in the 3 ms clip, whatever the tolerance. */
    if (!(ref_scene.solver.max_step_s > 0) || ref_scene.solver.max_step_s > CU_CONV_REF_MAX_STEP_S)
        ref_scene.solver.max_step_s = CU_CONV_REF_MAX_STEP_S;
    ref_scene.solver.max_step_auto = 0; /* a hard cap (rtol 1e-12 would not widen it anyway) */
    cu_sim_result r;
    S->ref_rtol = CU_CONV_REF_RTOL;
    cu_progress_begin(progress, "convergence", (size_t)(2 + n_methods * n_rtols));
    if (run(&ref_scene, CU_METHOD_AUTO, S->ref_rtol, &r, NULL, err) != CU_OK)
        return cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver", "reference run failed: %s", err->message);
    cu_progress_add(progress, 1);
    S->ref_method = r.run.method;
    cu_fig_values(&r, S->ref_value);
    S->check_method = S->ref_method == CU_METHOD_RK8PD ? CU_METHOD_BSIMP : CU_METHOD_RK8PD;
    cu_sim_result rc;
    if (run(&ref_scene, S->check_method, S->ref_rtol, &rc, NULL, err) != CU_OK)
        return cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver", "confirming reference run (%s) failed: %s",
                            cu_method_name(S->check_method), err->message);
    cu_progress_add(progress, 1);
    double vc[CU_FIG_COUNT];
    cu_fig_values(&rc, vc);
    double dis[CU_FIG_COUNT];
    S->check_disagreement = max_rel_diff(vc, S->ref_value, dis);
    int bad = -1;
    for (int f = 0; f < CU_FIG_COUNT; f++)
        if (!isnan(dis[f]) && !(dis[f] <= agree_tol(f)))
            bad = f;
    if (bad >= 0)
        return cu_error_set(err, CU_ESOLVER, NULL, 0, 0, "solver",
                            "the reference (%s) and its confirmation (%s) at rtol %g disagree on %s by %.3g "
                            "(relative): no trustworthy reference, study stopped",
                            cu_method_name(S->ref_method), cu_method_name(S->check_method), S->ref_rtol,
                            cu_fig_name(bad), dis[bad]);
    for (int i = 0; i < n_methods; i++) {
        for (int k = 0; k < n_rtols; k++, cu_progress_add(progress, 1)) {
            cu_conv_point *p = &S->pt[S->n++];
            p->method = methods[i];
            p->rtol = rtols[k];
            cu_error e;
            cu_error_clear(&e);
            double wall;
            /* warm-up: caches, page faults, lazily built GSL state */
            if (run(scene, p->method, p->rtol, &r, &wall, &e) != CU_OK) {
                p->ok = 0;
                snprintf(p->error, sizeof p->error, "%.200s", e.message);
                continue;
            }
            p->ok = 1;
            p->wall_s = INFINITY;
            for (int rep = 0; rep < repeat; rep++) {
                if (run(scene, p->method, p->rtol, &r, &wall, &e) != CU_OK)
                    break;
                if (wall < p->wall_s)
                    p->wall_s = wall;
            }
            p->steps = r.run.steps;
            p->rhs_evals = r.run.rhs_evals;
            p->stiff_switch = r.run.stiff_switch;
            p->energy_residual = r.energy_residual_rel;
            cu_fig_values(&r, p->value);
            p->max_rel_err = max_rel_diff(p->value, S->ref_value, p->rel_err);
        }
    }
    return CU_OK;
}

const cu_conv_point *cu_convergence_equal_accuracy(const cu_conv_study *s, cu_method m, double target)
{
    const cu_conv_point *best = NULL;
    for (int i = 0; i < s->n; i++) {
        const cu_conv_point *p = &s->pt[i];
        if (p->method != m || !p->ok || !(p->rel_err[CU_FIG_CLIP] <= target))
            continue;
        if (!best || p->wall_s < best->wall_s)
            best = p;
    }
    return best;
}

void cu_convergence_print(FILE *fp, const cu_conv_study *s)
{
    fprintf(fp, "convergence: %s\n", s->scene);
    fprintf(fp, "reference: %s at rtol %g, confirmed by %s (largest relative difference %.2e)\n",
            cu_method_name(s->ref_method), s->ref_rtol, cu_method_name(s->check_method), s->check_disagreement);
    fprintf(fp, "  clip %.9g g, peak %.9g g, clearance %.9g m\n", s->ref_value[CU_FIG_CLIP], s->ref_value[CU_FIG_PEAK],
            s->ref_value[CU_FIG_CLEARANCE]);
    fprintf(fp, "%-8s %7s %10s %8s %9s %10s %10s %10s %10s %9s\n", "method", "rtol", "time_ms", "steps", "rhs_evals",
            "err_clip", "err_peak", "err_clear", "err_max", "energy");
    for (int i = 0; i < s->n; i++) {
        const cu_conv_point *p = &s->pt[i];
        if (!p->ok) {
            fprintf(fp, "%-8s %7.0e   failed: %s\n", cu_method_name(p->method), p->rtol, p->error);
            continue;
        }
        fprintf(fp, "%-8s %7.0e %10.3f %8ld %9lu %10.2e %10.2e %10.2e %10.2e %9.1e%s\n", cu_method_name(p->method),
                p->rtol, 1e3 * p->wall_s, p->steps, p->rhs_evals, p->rel_err[CU_FIG_CLIP], p->rel_err[CU_FIG_PEAK],
                p->rel_err[CU_FIG_CLEARANCE], p->max_rel_err, p->energy_residual, p->stiff_switch ? " (stiff)" : "");
    }
}

void cu_convergence_json(FILE *fp, const cu_conv_study *s)
{
    cu_json j;
    cu_json_init(&j, fp, 1);
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "scene", s->scene);
    cu_json_key(&j, "reference");
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "method", cu_method_name(s->ref_method));
    cu_json_kv_string(&j, "confirmed_by", cu_method_name(s->check_method));
    cu_json_kv_number(&j, "rtol", s->ref_rtol);
    cu_json_kv_number(&j, "disagreement_rel", s->check_disagreement);
    for (int f = 0; f < CU_FIG_COUNT; f++)
        cu_json_kv_number(&j, cu_fig_name(f), s->ref_value[f]);
    cu_json_end_object(&j);
    cu_json_key(&j, "runs");
    cu_json_begin_array(&j);
    for (int i = 0; i < s->n; i++) {
        const cu_conv_point *p = &s->pt[i];
        cu_json_begin_object(&j);
        cu_json_kv_string(&j, "method", cu_method_name(p->method));
        cu_json_kv_number(&j, "rtol", p->rtol);
        cu_json_kv_bool(&j, "ok", p->ok);
        if (!p->ok) {
            cu_json_kv_string(&j, "error", p->error);
            cu_json_end_object(&j);
            continue;
        }
        cu_json_kv_number(&j, "wall_s", p->wall_s);
        cu_json_kv_int(&j, "steps", p->steps);
        cu_json_kv_int(&j, "rhs_evals", (long)p->rhs_evals);
        cu_json_kv_bool(&j, "stiff_switch", p->stiff_switch);
        cu_json_kv_number(&j, "energy_residual_rel", p->energy_residual);
        cu_json_kv_number(&j, "max_rel_err", p->max_rel_err);
        cu_json_key(&j, "rel_err");
        cu_json_begin_object(&j);
        for (int f = 0; f < CU_FIG_COUNT; f++)
            cu_json_kv_number(&j, cu_fig_name(f), p->rel_err[f]);
        cu_json_end_object(&j);
        cu_json_end_object(&j);
    }
    cu_json_end_array(&j);
    cu_json_end_object(&j);
}

void cu_convergence_csv(FILE *fp, const cu_conv_study *s)
{
    fprintf(fp, "method,rtol,ok,wall_s,steps,rhs_evals,energy_residual_rel,max_rel_err");
    for (int f = 0; f < CU_FIG_COUNT; f++)
        fprintf(fp, ",err_%s", cu_fig_name(f));
    fputc('\n', fp);
    for (int i = 0; i < s->n; i++) {
        const cu_conv_point *p = &s->pt[i];
        fprintf(fp, "%s,%g,%d,%.6g,%ld,%lu,%.6g,%.6g", cu_method_name(p->method), p->rtol, p->ok, p->wall_s, p->steps,
                p->rhs_evals, p->energy_residual, p->max_rel_err);
        for (int f = 0; f < CU_FIG_COUNT; f++)
            fprintf(fp, ",%.6g", p->rel_err[f]);
        fputc('\n', fp);
    }
}

cu_status cu_convergence_png(const cu_conv_study *s, const char *path, cu_error *err)
{
    cu_chart *c = cu_chart_new();
    if (!c)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (chart)");
    cu_status st = cu_chart_title(c, "Work-precision: 3 ms clip error against run time", err);
    if (!st)
        st = cu_chart_axis(c, CU_AXIS_X, "Run time", "ms", 1, err);
    if (!st)
        st = cu_chart_axis(c, CU_AXIS_Y, "Relative error of the 3 ms clip", NULL, 1, err);
    for (int m = 1; m < CU_METHOD_COUNT && !st; m++) {
        double x[CU_CONV_MAX_POINTS], y[CU_CONV_MAX_POINTS];
        size_t n = 0;
        for (int i = 0; i < s->n; i++) {
            const cu_conv_point *p = &s->pt[i];
            if ((int)p->method != m || !p->ok)
                continue;
            /* an error below the reference's own agreement is not resolved: plot it at that floor */
            x[n] = 1e3 * p->wall_s;
            y[n] = fmax(p->rel_err[CU_FIG_CLIP], fmax(s->check_disagreement, 1e-14));
            n++;
        }
        if (n)
            st = cu_chart_line(c, cu_method_name((cu_method)m), x, y, n, NULL, err);
    }
    if (!st)
        st = cu_png_write(path, 480, 320, 150, cu_chart_draw_cb, c, err);
    cu_chart_free(c);
    return st;
}
