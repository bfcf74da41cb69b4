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
 *    error bar's check run is timed on its own line), and the solve-only work-precision table
 *    that bench/scipy_peer.py compares with (printed, and written to build/bench-ours.txt).
 */
#include <dirent.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>

#include "adapt_memo.h"
#include "adapt_run.h"
#include "case.h"
#include "certify.h"
#include "certify_output.h"
#include "certify_series.h"
#include "config.h"
#include "convergence.h"
#include "errest.h"
#include "metrics.h"
#include "simulate.h"

#define SCENE_RUNS 51
#define SCENE_WARMUP_S 0.3
#define CERTIFY_REPEATS 3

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

/* Median wall time (ms) of SCENE_RUNS in-process runs of cu_simulate_ws after SCENE_WARMUP_S of
 * warm-up runs, and the median thread CPU time in *cpu_ms (less sensitive to a loaded machine);
 * -1 on failure.  ws NULL: every run allocates its own metrics workspace, as cu_simulate does. */
static double scene_median_ms_gc(const cu_scene *s, unsigned what, cu_metrics_ws *ws, cu_geom_cache *gc,
                                 double *cpu_ms);
static double scene_median_ms_full(const cu_scene *s, const cu_sim_opts *opts, cu_metrics_ws *ws,
                                   cu_geom_cache *gc, double *cpu_ms);

static double scene_median_ms(const cu_scene *s, unsigned what, cu_metrics_ws *ws, double *cpu_ms)
{
    return scene_median_ms_gc(s, what, ws, NULL, cpu_ms);
}

/* The same with the geometry cache gc as well (NULL: tables built per run). */
static double scene_median_ms_gc(const cu_scene *s, unsigned what, cu_metrics_ws *ws, cu_geom_cache *gc,
                                 double *cpu_ms)
{
    cu_sim_opts o = {what, 0.0};
    return scene_median_ms_full(s, &o, ws, gc, cpu_ms);
}

/* With the options o as they are (the check run's halved sampling). */
static double scene_median_ms_opts(const cu_scene *s, const cu_sim_opts *o, double *cpu_ms)
{
    return scene_median_ms_full(s, o, NULL, NULL, cpu_ms);
}

static double scene_median_ms_full(const cu_scene *s, const cu_sim_opts *opts, cu_metrics_ws *ws,
                                   cu_geom_cache *gc, double *cpu_ms)
{
    cu_sim_opts o = *opts;
    cu_sim_result r;
    cu_error e;
    *cpu_ms = -1.0;
    /* Warm-up: runs for SCENE_WARMUP_S first.  One run was not enough: the first figure of a
     * process (scene_ms) came out 1.2-1.5 ms in about one process of four, thread CPU time
     * included, while every later figure of the same process and the same runs in a loop of
     * their own stayed at 0.96-1.0 ms -- the processor (a virtual machine's) reaching its clock
     * only after some tens of milliseconds of work, longer than the 25 timed runs took. */
    double tw = now_s();
    do {
        if (cu_simulate_cached(s, &o, ws, gc, &r, NULL, &e) != CU_OK)
            return -1.0;
    } while (now_s() - tw < SCENE_WARMUP_S);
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
    /* the error bar's check run as cu_simulate_with_errors makes it (errest.c: rtol/100, half the
     * step cap that applied, half the sampling): not in scene_ms */
    cu_scene tight;
    cu_sim_opts run_o = {CU_SIM_HIC, 0.0}, chk_o;
    cu_sim_check_settings(s, &run_o, &tight, &chk_o);
    w = scene_median_ms_opts(&tight, &chk_o, &cpu);
    printf("  error bar's check run (rtol/100), reported apart: %.3f ms (CPU %.3f ms)\n", w, cpu);
}

/* Solve-only work-precision on the scene, for bench/scipy_peer.py: per method and rtol the
 * smallest solve CPU time over repeats and the relative errors of the peak and the 3 ms clip
 * against an rtol 1e-12 run with a 0.1 ms cap, all resampled at 5 us so sampling stays below the
 * errors.  Method auto (the default: rk8pd here) is printed; the other explicit Runge-Kutta
 * methods (rkck, rkf45) go to the file too, because the peer takes the fastest of scipy's methods
 * at each accuracy and so is compared with the fastest of Cushion's as well as with the default. */
static void work_precision_rows(FILE *f, cu_scene s, const cu_sim_result *ref, cu_method method, int print)
{
    cu_sim_opts o = {0, 5e-6};
    cu_sim_result r;
    cu_error e;
    s.solver.method = method;
    const double tol[9] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11};
    for (int k = 0; k < 9; k++) {
        s.solver.rtol = tol[k];
        double best = -1.0;
        for (int i = 0; i < 15; i++) {
            if (cu_simulate(&s, &o, &r, NULL, &e) != CU_OK) {
                best = -1.0; /* r is the failed run's: no row */
                break;
            }
            if (best < 0 || r.run.cpu_s < best)
                best = r.run.cpu_s;
        }
        if (best < 0)
            continue;
        double ep = fabs(r.peak_accel_g - ref->peak_accel_g) / ref->peak_accel_g;
        double ec = fabs(r.clip3ms_accel_g - ref->clip3ms_accel_g) / ref->clip3ms_accel_g;
        fprintf(f, "%.0e %.6e %.3e %.3e %s\n", tol[k], best, ep, ec, cu_method_name(method));
        if (print)
            printf("  rtol %-6.0e solve %7.3f ms CPU  %4ld steps  %5lu rhs evals  peak error %.1e  3 ms clip error %.1e\n",
                   tol[k], 1e3 * best, r.run.steps, r.run.rhs_evals, ep, ec);
    }
}

static void write_work_precision(const cu_scene *base, const char *path)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return;
    cu_sim_opts o = {0, 5e-6};
    cu_scene s = *base;
    cu_sim_result ref;
    cu_error e;
    s.solver.rtol = 1e-12;
    s.solver.max_steps *= 100;
    s.solver.max_step_s = 1e-4; /* the reference of tests/test_errbar.c: no cap error left */
    s.solver.max_step_auto = 0;
    if (cu_simulate(&s, &o, &ref, NULL, &e) != CU_OK) {
        fclose(f);
        return;
    }
    s.solver.max_step_s = base->solver.max_step_s;
    s.solver.max_step_auto = base->solver.max_step_auto; /* the default cap, widening at a loose rtol */
    fprintf(f, "# rtol solve_cpu_s peak_rel_err clip_rel_err method (Cushion; auto ran %s)\n",
            cu_method_name(ref.run.method));
    printf("\n== work-precision: the same scene, solve only, default step cap, 5 us sampling, against rtol 1e-12\n"
           "  (error falling as the work grows: the tolerance, not the cap, governs; method auto, the default)\n");
    fprintf(f, "t_end_s %.17g\nreference %.17g %.17g\n", ref.duration_s, ref.peak_accel_g, ref.clip3ms_accel_g);
    work_precision_rows(f, s, &ref, CU_METHOD_AUTO, 1);
    work_precision_rows(f, s, &ref, CU_METHOD_RKCK, 0);
    work_precision_rows(f, s, &ref, CU_METHOD_RKF45, 0);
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

static void certify_scaling(void);
static double children_cpu_s(void);
static void adapt_scaling(const char *bin);
static void adapt_stages(void);
typedef struct adapt_figs adapt_figs;
static void adapt_report(const adapt_figs *f, const char *key);
static void cost_against_size(const char *cs, const adapt_figs *f5);
static void startup_cost(const char *bin);

int main(void)
{
    gsl_set_error_handler_off();
    const char *bin = getenv("CUSHION_BIN");
    if (!bin)
        bin = "./cushion";
    if (getenv("CUSHION_BENCH_ADAPT_ONLY")) { /* the in-process adapt lines alone (issue 14's adapt goal) */
        adapt_stages();
        return 0;
    }
    if (getenv("CUSHION_BENCH_SCALING_ONLY")) { /* the lines of the parallel part alone (speedpar) */
        certify_scaling();
        adapt_scaling(bin);
        startup_cost(bin);
        return 0;
    }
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
        certify_scaling();
        /* issue 13: the robust + probabilistic certification of the bundled example (goal: under a
         * minute on 2 cores); the simulation count is read back from its results */
        static const struct {
            const char *file, *line;
        } unc[] = {{"certify-uncertainty", "uncertainty_certify_s"},
                   {"certify-uncertainty-full", "uncertainty_full_certify_s"}};
        for (int k = 0; k < 2; k++) {
            printf("\n== certify with uncertainty: cases/sp16/%s.yaml, --jobs 2\n", unc[k].file);
            snprintf(cmd, sizeof cmd,
                     "%s certify cases/sp16/%s.yaml --jobs 2 --out /tmp/cushion-bench-cu >/dev/null 2>&1", bin,
                     unc[k].file);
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
            printf("  %.2f s wall, %ld simulations (robust + Monte Carlo + sensitivity; a scene proved to "
                   "FAIL stops early)\n", tu, sims);
            printf("%s: %.2f\n", unc[k].line, tu);
        }
    }
    if (has_verb(bin, "adapt")) {
        printf("\n== adapt: robust tables with maps and sensitivity, as processes (wall time and CPU of the program, --jobs 2)\n");
        const char *cases[2] = {"cases/demonstrator/adapt.yaml", "cases/sp16/adapt.yaml"};
        const char *areas[3] = {"3x3", "5x5", "8x8"};
        for (int c = 0; c < 2; c++)
            for (int a = 0; a < 3; a++) {
                if (c == 1 && a == 2)
                    continue; /* SP 16 8x8: minutes; the growth shows on the demonstrator */
                snprintf(cmd, sizeof cmd, "%s adapt %s --areas %s --jobs 2 --out /tmp/cushion-bench-a%d%d >/dev/null 2>&1",
                         bin, cases[c], areas[a], c, a);
                double c0 = children_cpu_s(), t = timed(cmd), cpu = children_cpu_s() - c0;
                printf("  %-32s %s  %8.2f s wall  %8.2f s CPU\n", cases[c], areas[a], t, cpu);
            }
        if (has_verb(bin, "lookup")) {
            snprintf(cmd, sizeof cmd,
                     "for i in $(seq 20); do %s lookup --table /tmp/cushion-bench-a01/adaptation.yaml --mass 15kg "
                     "--velocity 10m/s >/dev/null 2>&1; done", bin);
            double t = timed(cmd);
            printf("  lookup: %.2f ms per call (process start included, mean of 20)\n", t > 0 ? 1e3 * t / 20 : -1.0);
        }
        adapt_scaling(bin);
        adapt_stages();
        startup_cost(bin);
    }
    return 0;
}

/* ---- issue 14, the parallel part (speedpar): load-independent thread scaling ------------------ */

/* One in-process certification of the SP 16 matrix on `jobs` threads, outputs written to dir:
 * wall time, and the CPU time of the critical path -- the calling thread's CPU outside the pool
 * (prepare, hashing, writing results.json/series.json) plus the busiest pool thread's CPU.  On an
 * idle machine with `jobs` cores the run lasts that long; unlike wall time, it does not depend
 * on what else the machine runs.  0 on success. */
static int certify_once(int jobs, const char *dir, double *wall_s, double *critical_cpu_s, double *cpu_total_s)
{
    cu_error e;
    cu_error_clear(&e);
    cu_case *cs = calloc(1, sizeof *cs);
    cu_cert_inputs *in = calloc(1, sizeof *in);
    cu_certification cert;
    memset(&cert, 0, sizeof cert);
    int rc = -1;
    if (!cs || !in || cu_case_load("cases/sp16/certify.yaml", NULL, cs, &e) != CU_OK)
        goto done;
    char cmd[512];
    snprintf(cmd, sizeof cmd, "mkdir -p %s", dir);
    if (system(cmd) != 0)
        goto done;
    double t0 = now_s(), c0 = thread_cpu_s();
    struct timespec p0;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &p0);
    if (cu_certify_prepare(cs, &cert, &e) != CU_OK || cu_cert_hash_inputs(cs, in, &e) != CU_OK)
        goto done;
    cert.after_scene = cu_cert_series_format_scene;
    if (cu_certify_run(&cert, jobs, &e) != CU_OK || cu_cert_write_outputs(&cert, in, dir, NULL, &e) != CU_OK)
        goto done;
    struct timespec p1;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &p1);
    *wall_s = now_s() - t0;
    *critical_cpu_s = thread_cpu_s() - c0 - cert.pool_cpu_caller_s + cert.pool_cpu_max_s;
    *cpu_total_s = (double)(p1.tv_sec - p0.tv_sec) + 1e-9 * (double)(p1.tv_nsec - p0.tv_nsec);
    rc = 0;
done:
    if (rc)
        printf("  certify --jobs %d failed: %s\n", jobs, e.message);
    cu_certification_free(&cert);
    if (cs)
        cu_case_free(cs);
    free(cs);
    free(in);
    return rc;
}

/* `certify_scaling: X` -- wall(1 thread) / wall(2 threads), the fastest of three runs each, and
 * `certify_scaling_cpu: X` -- CPU(1 thread) / critical-path CPU(2 threads), the scaling an idle
 * two-core machine shows (issue 14: >= 1.8). */
static void certify_scaling(void)
{
    double la[3] = {-1, -1, -1};
    FILE *fp = fopen("/proc/loadavg", "r");
    if (fp) {
        if (fscanf(fp, "%lf %lf %lf", &la[0], &la[1], &la[2]) != 3)
            la[0] = -1;
        fclose(fp);
    }
    printf("\n== certify scaling: SP 16 matrix in-process, 1 and 2 threads (load average %.2f)\n", la[0]);
    /* the fastest of CERTIFY_REPEATS runs each, 1 and 2 threads alternating: one run of each read
     * 1.81-1.90 from one `make bench` to the next on this shared machine, the first of a process
     * also paying for the processor's clock (scene_cost) */
    double w1 = INFINITY, k1 = INFINITY, t1 = INFINITY, w2 = INFINITY, k2 = INFINITY, t2 = INFINITY;
    for (int rep = 0; rep < CERTIFY_REPEATS; rep++) {
        double w, k, t;
        if (certify_once(1, "/tmp/cushion-bench-s1", &w, &k, &t))
            return;
        if (w < w1)
            w1 = w, k1 = k, t1 = t;
        if (certify_once(2, "/tmp/cushion-bench-s2", &w, &k, &t))
            return;
        if (w < w2)
            w2 = w, k2 = k, t2 = t;
    }
    (void)k1;
    printf("  fastest of %d runs each, alternating\n", CERTIFY_REPEATS);
    printf("  1 thread : %.3f s wall, %.3f s CPU\n", w1, t1);
    printf("  2 threads: %.3f s wall, %.3f s CPU, critical path (serial part + busiest thread) %.3f s CPU\n", w2, t2, k2);
    printf("certify_scaling: %.2f\n", w2 > 0 ? w1 / w2 : 0.0);
    printf("certify_scaling_cpu: %.2f\n", k2 > 0 ? t1 / k2 : 0.0);
}

/* CPU seconds (user + system) of the children that ended so far. */
static double children_cpu_s(void)
{
    struct rusage ru;
    if (getrusage(RUSAGE_CHILDREN, &ru))
        return 0.0;
    return (double)(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * (double)(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

/* The first integer after `"key": ` in a file, or -1. */
static long json_long(const char *path, const char *key)
{
    FILE *fp = fopen(path, "r");
    if (!fp)
        return -1;
    char line[1024], pat[128];
    snprintf(pat, sizeof pat, " \"%s\": %%ld", key);
    long v = -1;
    while (v < 0 && fgets(line, sizeof line, fp))
        if (sscanf(line, pat, &v) != 1)
            v = -1;
    fclose(fp);
    return v;
}

/* issue 14: adapt's cost is linear in areas and in map points.  CPU time of the program (not wall:
 * it does not depend on the machine's load) per area of the table alone (--no-maps
 * --no-sensitivity) at several sizes, then per map point from a 3x3 run with maps (11 x 11
 * points of the case) less the 3x3 table.  `adapt_cpu_per_area_s: X` is the mean over the sizes. */
static void adapt_scaling(const char *bin)
{
    printf("\n== adapt cost per area and per map point: cases/demonstrator/adapt.yaml, --jobs 2, CPU time\n");
    const char *sizes[3] = {"2x2", "3x3", "5x5"};
    int areas[3] = {4, 9, 25};
    double per_area_sum = 0.0, table3 = -1.0;
    int n_ok = 0;
    char cmd[1024];
    for (int i = 0; i < 3; i++) {
        snprintf(cmd, sizeof cmd,
                 "%s adapt cases/demonstrator/adapt.yaml --areas %s --no-maps --no-sensitivity --jobs 2 --quiet "
                 "--out /tmp/cushion-bench-as%d >/dev/null 2>&1", bin, sizes[i], i);
        double c0 = children_cpu_s(), t = timed(cmd), cpu = children_cpu_s() - c0;
        if (t < 0) {
            printf("  %s failed\n", sizes[i]);
            continue;
        }
        char p[256];
        snprintf(p, sizeof p, "/tmp/cushion-bench-as%d/adaptation.json", i);
        long sims = json_long(p, "simulations_table");
        printf("  table %s: %6.2f s CPU, %6.3f s CPU per area, %5ld simulations (%.0f per area)\n", sizes[i], cpu,
               cpu / areas[i], sims, sims > 0 ? (double)sims / areas[i] : 0.0);
        per_area_sum += cpu / areas[i];
        n_ok++;
        if (i == 1)
            table3 = cpu;
    }
    if (n_ok)
        printf("adapt_cpu_per_area_s: %.3f\n", per_area_sum / n_ok);
    snprintf(cmd, sizeof cmd,
             "%s adapt cases/demonstrator/adapt.yaml --areas 3x3 --no-sensitivity --jobs 2 --quiet "
             "--out /tmp/cushion-bench-am >/dev/null 2>&1", bin);
    double c0 = children_cpu_s(), t = timed(cmd), cpu = children_cpu_s() - c0;
    long sims = json_long("/tmp/cushion-bench-am/adaptation.json", "simulations_maps");
    if (t >= 0 && table3 > 0) {
        double per = (cpu - table3) / 121.0;
        printf("  maps 11 x 11 on the 3x3 table: %.2f s CPU beyond the table, %.4f s CPU per map point, %ld simulations\n",
               cpu - table3, per, sims);
        printf("adapt_cpu_per_map_point_s: %.4f\n", per);
    }
}

/* issue 14: process start-up of verbs that draw nothing (goal < 10 ms), as the CPU time of 50
 * runs each (wall time on a loaded machine mostly measures the queue). */
static void startup_cost(const char *bin)
{
    printf("\n== start-up: CPU per process, mean of 50 runs\n");
    const char *what[3] = {"--version", "lookup --table /tmp/cushion-bench-as1/adaptation.yaml --mass 15kg --velocity 10m/s",
                           "simulate cases/sp16/central-150kg-16m.yaml"};
    const char *key[3] = {"startup_version_cpu_ms", "startup_lookup_cpu_ms", "simulate_cpu_ms"};
    for (int i = 0; i < 3; i++) {
        char cmd[1024];
        snprintf(cmd, sizeof cmd, "for i in $(seq 50); do %s %s >/dev/null 2>&1; done", bin, what[i]);
        double c0 = children_cpu_s(), w = timed(cmd), cpu = children_cpu_s() - c0;
        printf("  cushion %-40.40s %6.2f ms CPU, %6.2f ms wall\n", what[i], 1e3 * cpu / 50, 1e3 * w / 50);
        printf("%s: %.2f\n", key[i], 1e3 * cpu / 50);
    }
}

/* ---- issue 14, the adapt goal: SP 16 5x5 with maps and sensitivity on 2 threads -------------- */

struct adapt_figs {
    cu_adapt_cost table, maps, sens[2];
    long table_sims, maps_sims, sens_sims[2]; /* as the files count them: the runs each result rests on */
    int n_sens, areas, points;
};

/* One in-process `cushion adapt` of case_path with K x L areas (maps map_n x map_n, 0: none;
 * sens: the sensitivity studies of the case) on jobs threads; share: the stages share the runs of
 * the case's scene (cu_adapt_case_memo_alloc, as `cushion adapt` runs them), else each its own; 0 ok. */
static int adapt_inproc(const char *case_path, int K, int L, int map_n, int sens, int jobs, int share, adapt_figs *f)
{
    memset(f, 0, sizeof *f);
    cu_adapt_memo *memo = share ? cu_adapt_case_memo_alloc() : NULL;
    cu_adapt_case *c = malloc(sizeof *c);
    cu_adapt_table *t = calloc(1, sizeof *t);
    cu_error e;
    cu_error_clear(&e);
    int rc = -1;
    if (!c || !t || cu_adapt_case_load(case_path, c, &e) || cu_adapt_table_init(t, c, K, L, &e)) {
        printf("  %s: %s\n", case_path, e.message);
        goto out;
    }
    c->map_nm = c->map_nv = map_n;
    if (cu_adapt_compute_table_shared(c, t, jobs, NULL, NULL, memo, &f->table, &e))
        goto fail;
    f->table_sims = t->sims_total;
    f->areas = K * L;
    if (map_n > 0) {
        cu_adapt_maps m;
        if (cu_adapt_compute_maps_shared(c, t, jobs, NULL, NULL, memo, &m, &e))
            goto fail;
        f->maps = m.cost;
        f->maps_sims = m.sims;
        f->points = map_n * map_n;
        cu_adapt_maps_free(&m);
    }
    for (int alt = 0; sens && alt < 2 && c->sens_nm > 0; alt++) {
        if (alt ? !c->has_alt_position : !c->has_alt_impactor)
            continue;
        cu_adapt_sens sv;
        if (cu_adapt_compute_sensitivity_shared(c, t, alt, jobs, NULL, NULL, memo, &sv, &e))
            goto fail;
        f->sens[f->n_sens] = sv.cost;
        f->sens_sims[f->n_sens++] = sv.sims;
        cu_adapt_sens_free(&sv);
    }
    rc = 0;
    goto out;
fail:
    printf("  %s %dx%d: %s\n", case_path, K, L, e.message);
out:
    if (t)
        cu_adapt_table_free(t);
    free(t);
    free(c);
    cu_adapt_memo_free(memo);
    return rc;
}

static void stage_line(const char *name, long sims, const cu_adapt_cost *k)
{
    printf("  %-26s %6ld runs behind the results, %6ld made  %6.2f s CPU  %6.2f s critical path\n", name, sims,
           k->sims_run, k->cpu_s, k->critical_s);
}

/* The adapt goal of issue 14, in-process (so that each stage is measured on its own): the runs per
 * stage, the CPU of all threads and the critical path (calling thread outside the pools plus each
 * pool's busiest thread: the wall time on an idle 2-core machine, whatever the load of this one).
 * Then the cost against the size: the table at 3x3, 5x5 and 8x8 areas and the maps at 6x6, 11x11
 * and 16x16 points, CPU per area and per point, and the straight line through the three sizes. */
static void adapt_stages(void)
{
    const char *cs = "cases/sp16/adapt.yaml";
    adapt_figs f, f_shared;
    for (int share = 1; share >= 0; share--) {
        printf("\n== adapt %s 5x5 with maps (11 x 11) and sensitivity, in-process, --jobs 2 (issue 14: < 5 s)%s\n", cs,
               share ? ",\n   the stages sharing the runs of the case's scene (cu_adapt_case_memo_alloc), as `cushion adapt` runs them"
                     : ",\n   each stage on its own, without the shared runs (as before cu_adapt_case_memo_alloc)");
        if (adapt_inproc(cs, 5, 5, 11, 1, 2, share, share ? &f_shared : &f))
            return;
        adapt_report(share ? &f_shared : &f, share ? "adapt_sp16_shared" : "adapt_sp16");
    }
    cost_against_size(cs, &f);
}

/* the stage lines of one run and its totals as `KEY_cpu_s:` and `KEY_critical_s:` lines */
static void adapt_report(const adapt_figs *fp, const char *key)
{
    adapt_figs f = *fp;
    stage_line("table (areas + inspector)", f.table_sims, &f.table);
    stage_line("maps", f.maps_sims, &f.maps);
    double cpu = f.table.cpu_s + f.maps.cpu_s, crit = f.table.critical_s + f.maps.critical_s;
    long made = f.table.sims_run + f.maps.sims_run;
    for (int i = 0; i < f.n_sens; i++) {
        stage_line(i ? "sensitivity (study 2)" : "sensitivity (study 1)", f.sens_sims[i], &f.sens[i]);
        cpu += f.sens[i].cpu_s;
        crit += f.sens[i].critical_s;
        made += f.sens[i].sims_run;
    }
    printf("  total: %ld runs made, %.2f s CPU, %.2f s critical path on 2 threads\n", made, cpu, crit);
    printf("%s_cpu_s: %.2f\n", key, cpu);
    printf("%s_critical_s: %.2f\n", key, crit);
}

/* the table at 3 sizes and the maps at 3 sizes, f: the 5x5 run with 11 x 11 maps done already */
static void cost_against_size(const char *cs, const adapt_figs *f5)
{
    adapt_figs f = *f5;
    printf("\n== adapt cost against size: %s, --jobs 2, in-process CPU (all threads)\n", cs);
    const int kk[3] = {3, 5, 8}, mp[3] = {6, 11, 16};
    double xa[3], ya[3], xp[3], yp[3];
    int na = 0, np = 0;
    for (int i = 0; i < 3; i++) {
        adapt_figs g;
        if (kk[i] == 5) {
            g = f; /* the run above */
        } else if (adapt_inproc(cs, kk[i], kk[i], 0, 0, 2, 0, &g)) {
            continue;
        }
        printf("  table %dx%d: %3d areas  %6.2f s CPU  %6.3f s CPU per area  %4.0f runs per area behind the results, "
               "%4.0f made  %5.2f ms CPU per run made\n", kk[i], kk[i], g.areas, g.table.cpu_s, g.table.cpu_s / g.areas,
               (double)g.table_sims / g.areas, (double)g.table.sims_run / g.areas,
               g.table.sims_run > 0 ? 1e3 * g.table.cpu_s / g.table.sims_run : 0.0);
        xa[na] = g.areas;
        ya[na++] = g.table.cpu_s;
    }
    for (int i = 0; i < 3; i++) {
        adapt_figs g;
        if (mp[i] == 11) {
            g = f;
        } else if (adapt_inproc(cs, 3, 3, mp[i], 0, 2, 0, &g)) {
            continue;
        }
        printf("  maps %2dx%-2d: %3d points %6.2f s CPU  %6.4f s CPU per point %5.1f runs per point  %5.2f ms CPU per run\n",
               mp[i], mp[i], g.points, g.maps.cpu_s, g.maps.cpu_s / g.points, (double)g.maps.sims_run / g.points,
               g.maps.sims_run > 0 ? 1e3 * g.maps.cpu_s / g.maps.sims_run : 0.0);
        xp[np] = g.points;
        yp[np++] = g.maps.cpu_s;
    }
    /* The table: CPU = areas x runs per area x CPU per run; both factors are printed above and
     * stay put across the sizes, so the cost is linear in the areas -- lower where neighbours share
     * runs.  The maps: the straight line through the three sizes and the largest residual. */
    if (na >= 2) {
        double rmin = INFINITY, rmax = 0;
        for (int i = 0; i < na; i++) {
            rmin = fmin(rmin, ya[i] / xa[i]);
            rmax = fmax(rmax, ya[i] / xa[i]);
        }
        printf("  table: %.3f-%.3f s CPU per area over %d sizes (runs per area and CPU per run constant: linear in the "
               "areas; where the boxes' sample points coincide -- 5x5, the errors are half an area -- neighbours share "
               "runs and an area costs less)\n", rmin, rmax, na);
        printf("adapt_cpu_per_area_max_s: %.3f\n", rmax);
    }
    if (np >= 2) {
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (int i = 0; i < np; i++) {
            sx += xp[i];
            sy += yp[i];
            sxx += xp[i] * xp[i];
            sxy += xp[i] * yp[i];
        }
        double a = (np * sxy - sx * sy) / (np * sxx - sx * sx), b = (sy - a * sx) / np, dev = 0;
        for (int i = 0; i < np; i++)
            dev = fmax(dev, fabs(a * xp[i] + b - yp[i]) / yp[i]);
        printf("  maps: CPU = %.5f s x points %+.3f s, largest deviation of a size from the line %.1f %%\n", a, b,
               100 * dev);
        printf("adapt_cpu_per_map_point_fit_s: %.5f\n", a);
    }
}
