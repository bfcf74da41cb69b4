/* bench_main.c -- `make bench`: speed figures, printed, never asserted.
 *
 * 1. The SP 16 150 kg / 16 m scene: scenes per second, steps and right-hand-side evaluations
 *    per scene at the default tolerance (1e-8) and at 1e-6 and 1e-10.
 * 2. Per method: the run time at equal accuracy (the loosest tolerance reaching 1e-6 relative
 *    error on the 3 ms clip), from a convergence study.
 * 3. The stiff and extreme scenes of tests/extreme: method auto chose, steps, time per case.
 * 4. Whole verbs, timed as processes: certify with --jobs 1 and --jobs 2, adapt tables, lookup.
 * 0. (first) `scene_ms: VALUE`: the median wall time of one whole SP 16 150 kg / 16 m scene
 *    in-process (solve, resampling and every metric: peak, clips, HIC15/36, clip curve; the
 *    error bar's check run is timed on its own line), and the solve-only work-precision data
 *    that bench/scipy_peer.py compares with (written to build/bench-ours.txt).
 */
#include <dirent.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>

#include "config.h"
#include "convergence.h"
#include "metrics.h"
#include "simulate.h"

#define SCENE_RUNS 25

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void scene_rate(const cu_scene *base, double rtol)
{
    cu_scene s = *base;
    s.solver.rtol = rtol;
    cu_sim_result r;
    cu_error e;
    cu_sim_opts o = {CU_SIM_HIC, 0.0};
    cu_simulate(&s, &o, &r, NULL, &e); /* warm-up */
    int n = 0;
    double t0 = now_s(), t = t0;
    while (t - t0 < 2.0 || n < 5) {
        if (cu_simulate(&s, &o, &r, NULL, &e) != CU_OK) {
            printf("  rtol %-6.0e failed: %s\n", rtol, e.message);
            return;
        }
        n++;
        t = now_s();
    }
    printf("  rtol %-6.0e %8.1f scenes/s  %6.2f ms/scene  %6ld steps  %7lu rhs evals  (%s)\n", rtol, n / (t - t0),
           1e3 * (t - t0) / n, r.run.steps, r.run.rhs_evals, cu_method_name(r.run.method));
}

static int cmp_dbl(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_dbl);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static double thread_cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Median wall time (ms) of SCENE_RUNS in-process runs of cu_simulate_ws after one warm-up, and
 * the median thread CPU time in *cpu_ms (less sensitive to a loaded machine); -1 on failure.
 * ws NULL: every run allocates its own metrics workspace, as cu_simulate does. */
static double scene_median_ms_gc(const cu_scene *s, unsigned what, cu_metrics_ws *ws, cu_geom_cache *gc,
                                 double *cpu_ms);

static double scene_median_ms(const cu_scene *s, unsigned what, cu_metrics_ws *ws, double *cpu_ms)
{
    return scene_median_ms_gc(s, what, ws, NULL, cpu_ms);
}

/* The same with the geometry cache gc as well (NULL: tables built per run). */
static double scene_median_ms_gc(const cu_scene *s, unsigned what, cu_metrics_ws *ws, cu_geom_cache *gc,
                                 double *cpu_ms)
{
    cu_sim_opts o = {what, 0.0};
    cu_sim_result r;
    cu_error e;
    *cpu_ms = -1.0;
    if (cu_simulate_cached(s, &o, ws, gc, &r, NULL, &e) != CU_OK)
        return -1.0;
    double w[SCENE_RUNS], c[SCENE_RUNS];
    for (int i = 0; i < SCENE_RUNS; i++) {
        double t0 = now_s(), c0 = thread_cpu_s();
        if (cu_simulate_cached(s, &o, ws, gc, &r, NULL, &e) != CU_OK)
            return -1.0;
        c[i] = 1e3 * (thread_cpu_s() - c0);
        w[i] = 1e3 * (now_s() - t0);
    }
    *cpu_ms = median(c, SCENE_RUNS);
    return median(w, SCENE_RUNS);
}

/* One whole scene (the issue 14 goal: < 1 ms), and the parts around it. */
static void scene_cost(const cu_scene *s)
{
    double cpu;
    double whole = scene_median_ms(s, CU_SIM_HIC | CU_SIM_CLIP_CURVE, NULL, &cpu);
    printf("scene_ms: %.3f\n", whole);
    printf("  median of %d in-process runs of cu_simulate, wall: solve + resampling + peak, 3 ms clips, HIC15/36,\n"
           "  clip curve (thread CPU %.3f ms); on a shared machine compare only figures of one run\n", SCENE_RUNS, cpu);
    cu_metrics_ws *ws = cu_metrics_ws_alloc();
    if (ws) {
        double w = scene_median_ms(s, CU_SIM_HIC | CU_SIM_CLIP_CURVE, ws, &cpu);
        printf("  the same with one metrics workspace kept across scenes (cu_simulate_ws) %.3f ms (CPU %.3f ms)\n", w,
               cpu);
        cu_geom_cache *gc = cu_geom_cache_alloc();
        if (gc) {
            w = scene_median_ms_gc(s, CU_SIM_HIC | CU_SIM_CLIP_CURVE, ws, gc, &cpu);
            printf("  the same with the geometry cache kept too (cu_simulate_cached) %.3f ms (CPU %.3f ms)\n", w,
                   cpu);
            cu_geom_cache_free(gc);
        }
        cu_metrics_ws_free(ws);
    }
    double w = scene_median_ms(s, CU_SIM_HIC, NULL, &cpu);
    printf("  without the clip curve (what certify's scene run computes) %.3f ms (CPU %.3f ms)\n", w, cpu);
    /* the error bar's check run as cu_simulate_with_errors makes it (errest.c): not in scene_ms */
    cu_scene tight = *s;
    tight.solver.rtol = s->solver.rtol / 100.0;
    tight.solver.max_steps = s->solver.max_steps * 4;
    w = scene_median_ms(&tight, CU_SIM_HIC, NULL, &cpu);
    printf("  error bar's check run (rtol/100), reported apart: %.3f ms (CPU %.3f ms)\n", w, cpu);
}

/* Solve-only work-precision of method auto (rk8pd here) on the scene, for bench/scipy_peer.py:
 * per rtol the smallest solve CPU time over repeats and the relative errors of the peak and the
 * 3 ms clip against an rtol 1e-12 run, all resampled at 5 us so sampling stays below the errors. */
static void write_work_precision(const cu_scene *base, const char *path)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return;
    cu_sim_opts o = {0, 5e-6};
    cu_scene s = *base;
    cu_sim_result ref, r;
    cu_error e;
    s.solver.rtol = 1e-12;
    s.solver.max_steps *= 10;
    if (cu_simulate(&s, &o, &ref, NULL, &e) != CU_OK) {
        fclose(f);
        return;
    }
    fprintf(f, "# rtol solve_cpu_s peak_rel_err clip_rel_err (Cushion, method %s)\n", cu_method_name(ref.run.method));
    fprintf(f, "t_end_s %.17g\nreference %.17g %.17g\n", ref.duration_s, ref.peak_accel_g, ref.clip3ms_accel_g);
    const double tol[9] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11};
    for (int k = 0; k < 9; k++) {
        s.solver.rtol = tol[k];
        double best = -1.0;
        for (int i = 0; i < 15; i++) {
            if (cu_simulate(&s, &o, &r, NULL, &e) != CU_OK)
                break;
            if (best < 0 || r.run.cpu_s < best)
                best = r.run.cpu_s;
        }
        if (best < 0)
            continue;
        fprintf(f, "%.0e %.6e %.3e %.3e\n", tol[k], best, fabs(r.peak_accel_g - ref.peak_accel_g) / ref.peak_accel_g,
                fabs(r.clip3ms_accel_g - ref.clip3ms_accel_g) / ref.clip3ms_accel_g);
    }
    fclose(f);
}

/* Wall time of a shell command, or -1 when it exits with status >= 2. */
static double timed(const char *cmd)
{
    double t0 = now_s();
    int st = system(cmd);
    double t = now_s() - t0;
    if (st == -1 || !WIFEXITED(st) || WEXITSTATUS(st) >= 2)
        return -1.0;
    return t;
}

static int has_verb(const char *bin, const char *verb)
{
    char cmd[512];
    snprintf(cmd, sizeof cmd, "%s help %s >/dev/null 2>&1", bin, verb);
    return system(cmd) == 0;
}

int main(void)
{
    gsl_set_error_handler_off();
    const char *bin = getenv("CUSHION_BIN");
    if (!bin)
        bin = "./cushion";
    cu_scene s;
    cu_error e;
    cu_error_clear(&e);
    if (cu_scene_load("cases/sp16/central-150kg-16m.yaml", &s, &e)) {
        fprintf(stderr, "bench: %s\n", e.message);
        return 1;
    }
    printf("== one scene: SP 16, 150 kg from 16 m, default accuracy (issue 14)\n");
    scene_cost(&s);
    const char *wp = getenv("CUSHION_BENCH_OURS");
    write_work_precision(&s, wp ? wp : "build/bench-ours.txt");
    if (getenv("CUSHION_BENCH_SCENE_ONLY"))
        return 0;

    printf("\n== simulate: SP 16, 150 kg from 16 m, sphere, vents 0.3 m^2 (method %s)\n", cu_method_name(s.solver.method));
    scene_rate(&s, 1e-8);
    scene_rate(&s, 1e-6);
    scene_rate(&s, 1e-10);

    printf("\n== equal accuracy: time per scene to reach 1e-6 relative error on the 3 ms clip\n");
    cu_method m[7] = {CU_METHOD_RK8PD, CU_METHOD_RKCK, CU_METHOD_RKF45, CU_METHOD_MSADAMS,
                      CU_METHOD_MSBDF, CU_METHOD_RK4IMP, CU_METHOD_BSIMP};
    double tol[8] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10};
    cu_conv_study *st = malloc(sizeof *st);
    if (st && cu_convergence_run(&s, m, 7, tol, 8, 3, st, NULL, &e) == CU_OK) {
        double best = 0.0;
        for (int i = 0; i < 7; i++) {
            const cu_conv_point *p = cu_convergence_equal_accuracy(st, m[i], 1e-6);
            if (p && (best == 0.0 || p->wall_s < best))
                best = p->wall_s;
        }
        for (int i = 0; i < 7; i++) {
            const cu_conv_point *p = cu_convergence_equal_accuracy(st, m[i], 1e-6);
            if (p)
                printf("  %-8s rtol %-6.0e %8.2f ms  %6ld steps  %8lu rhs evals  clip error %.1e  (%.2fx the fastest)\n",
                       cu_method_name(m[i]), p->rtol, 1e3 * p->wall_s, p->steps, p->rhs_evals,
                       p->rel_err[CU_FIG_CLIP], p->wall_s / best);
            else
                printf("  %-8s does not reach 1e-6 at rtol >= 1e-10\n", cu_method_name(m[i]));
        }
    } else {
        printf("  convergence study failed: %s\n", e.message);
    }
    free(st);

    printf("\n== extreme cases (tests/extreme, method auto, rtol 1e-8)\n");
    DIR *d = opendir("tests/extreme");
    char names[64][256];
    int n = 0;
    for (struct dirent *de; d && (de = readdir(d)) && n < 64;)
        if (strstr(de->d_name, ".yaml"))
            snprintf(names[n++], sizeof names[0], "tests/extreme/%.200s", de->d_name);
    if (d)
        closedir(d);
    qsort(names, (size_t)n, sizeof names[0], (int (*)(const void *, const void *))strcmp);
    for (int i = 0; i < n; i++) {
        cu_scene x;
        cu_sim_result r;
        if (cu_scene_load(names[i], &x, &e) != CU_OK)
            continue;
        double t0 = now_s();
        cu_status stx = cu_simulate(&x, NULL, &r, NULL, &e);
        double dt = now_s() - t0;
        printf("  %-44s %-7s %6ld steps %8lu evals %8.2f ms  %s%s\n", names[i] + 14,
               stx ? "FAILED" : cu_method_name(r.run.method), r.run.steps, r.run.rhs_evals, 1e3 * dt,
               stx ? e.message : cu_end_reason_name(r.end), r.run.stiff_switch ? " (stiff: switched)" : "");
    }

    char cmd[1024];
    if (has_verb(bin, "certify")) {
        printf("\n== certify: full SP 16 matrix\n");
        double t1, t2;
        snprintf(cmd, sizeof cmd, "%s certify cases/sp16/certify.yaml --jobs 1 --out /tmp/cushion-bench-c1 >/dev/null 2>&1", bin);
        t1 = timed(cmd);
        snprintf(cmd, sizeof cmd, "%s certify cases/sp16/certify.yaml --jobs 2 --out /tmp/cushion-bench-c2 >/dev/null 2>&1", bin);
        t2 = timed(cmd);
        printf("  --jobs 1 %.2f s, --jobs 2 %.2f s, speed-up %.2f\n", t1, t2, t2 > 0 ? t1 / t2 : 0.0);
        /* issue 13: the robust + probabilistic certification of the bundled example (goal: under a
         * minute on 2 cores); the simulation count is read back from its results */
        printf("\n== certify with uncertainty: cases/sp16/certify-uncertainty.yaml, --jobs 2\n");
        snprintf(cmd, sizeof cmd,
                 "%s certify cases/sp16/certify-uncertainty.yaml --jobs 2 --out /tmp/cushion-bench-cu >/dev/null 2>&1",
                 bin);
        double tu = timed(cmd);
        long sims = -1;
        FILE *rf = fopen("/tmp/cushion-bench-cu/results.json", "r");
        if (rf) {
            char line[512];
            while (fgets(line, sizeof line, rf))
                if (sscanf(line, " \"simulations\": %ld", &sims) == 1)
                    break;
            fclose(rf);
        }
        printf("  %.2f s wall, %ld simulations (robust + Monte Carlo + sensitivity)\n", tu, sims);
        printf("uncertainty_certify_s: %.2f\n", tu);
    }
    if (has_verb(bin, "adapt")) {
        printf("\n== adapt: robust tables (wall time, --jobs 2)\n");
        const char *cases[2] = {"cases/demonstrator/adapt.yaml", "cases/sp16/adapt.yaml"};
        const char *areas[3] = {"3x3", "5x5", "8x8"};
        for (int c = 0; c < 2; c++)
            for (int a = 0; a < 3; a++) {
                if (c == 1 && a == 2)
                    continue; /* SP 16 8x8: minutes; the growth shows on the demonstrator */
                snprintf(cmd, sizeof cmd, "%s adapt %s --areas %s --jobs 2 --out /tmp/cushion-bench-a%d%d >/dev/null 2>&1",
                         bin, cases[c], areas[a], c, a);
                double t = timed(cmd);
                printf("  %-32s %s  %8.2f s\n", cases[c], areas[a], t);
            }
        if (has_verb(bin, "lookup")) {
            snprintf(cmd, sizeof cmd,
                     "for i in $(seq 20); do %s lookup --table /tmp/cushion-bench-a01/adaptation.yaml --mass 15kg "
                     "--velocity 10m/s >/dev/null 2>&1; done", bin);
            double t = timed(cmd);
            printf("  lookup: %.2f ms per call (process start included, mean of 20)\n", t > 0 ? 1e3 * t / 20 : -1.0);
        }
    }
    return 0;
}
