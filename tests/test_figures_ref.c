/* test_figures_ref.c -- the whole figure set of every bundled scene, against recorded values.
 *
 * Speed work (issue 14) must not move a figure: this test simulates each scene of
 * cases/sp16, cases/demonstrator and tests/extreme with HIC and the clip curve and compares
 * every figure of cu_sim_result with tests/data/figures_ref.txt to 1e-9 relative.
 *
 * Where the reference comes from: it was written by this same test, run with
 * CUSHION_RECORD_FIGURES=tests/data/figures_ref.txt, on main at 0754ada (before any speed
 * change), and re-recorded when the dynamic tip-over model (issue 12) and the 44 kg SP 16 example
 * cushion came in: only the tip-over figures moved then (the 8 tip_* lines of the scenes that need
 * the check), every other figure was unchanged to 1e-9.  Re-recorded (issue 14, branch speedsolve)
 * when the subsonic flow function became one pow instead of two (gas.c, psi): the right-hand side
 * rounds differently in the last bits, which moves the adaptive step sequence, so every figure
 * moved by its own discretisation noise: peaks and 3 ms clips by <= 4e-7 relative, HIC by <= 2.6e-6,
 * clip-curve levels by <= 2.1e-5 (2.6e-4 on the huge-vents pressure-noise scene), window times
 * (t_peak, HIC t1/t2) by <= 1.8e-3 on flat maxima.  Re-recorded again (same branch) for the quintic
 * Hermite dense output and the step cap of min(2 ms, 1/50 of the pulse's time scale) instead of
 * 1 ms (solver.c): peaks and 3 ms clips moved by <= 2.3e-6 relative (SP 16 150 kg: 5e-8 since
 * main), HIC by <= 1.1e-5, clip-curve levels by <= 9.2e-5 -- towards the converged values: the
 * largest, on m5.7-v5.5-open at 10 ms, was 1.3e-3 g off the rtol 1e-12 reference with the cubic
 * and is 1.8e-5 g off now -- window times by <= 1.3e-3, energy residuals within 1e-13 ... 3.1e-7;
 * the stiff huge-vents scene (bsimp, which keeps the cubic and 1 ms) by <= 2e-13.  Re-recorded
 * once more (issue 17, on the merge of both) when the demonstrator cushion took the
 * FEM-calibrated funnel slope 1.07 (was the geometric 1): the scenes of cases/demonstrator and
 * the demonstrator-based tests/extreme scenes moved (peak force -5 %, penetration +6 % on
 * m10.7-v5.5-open), the SP 16 scenes did not.  Re-recorded (issue 13/17 reliability, 2026-12-18)
 * for the event fixes in solver.c -- the located chamber-top state put on the near side, a lift-off
 * next to a chamber top, the rest during a pass through the weight: 15 figures moved by more than
 * 1e-9 of their scale, the largest the 30th clip-curve level (the longest duration, near zero
 * after the pulse) by 5.2e-6 of its scale on the SP 16 150 kg scenes, the low-drop HIC by 4.9e-9;
 * every other figure within 1e-9.  Re-recorded (issue 17, same day) when the SP 16 cushions took
 * the FEM-calibrated funnel slope 1.54 (was the geometric 1): every cases/sp16 scene and the SP 16
 * based tests/extreme scenes moved (150 kg at the centre: peak force 82.0 -> 55.4 kN, clearance
 * 0.47 m -> 0.9 mm); the demonstrator scenes did not.  Re-recorded (issue 13 cost, 2026-12-18)
 * for the tip-over load factor's new search (tipover.c: runs decided by energy in the conservative
 * tail, regula falsi on the energy excess) and the record's RK4 steps capped at the tail's step:
 * two figures moved, the stability margin of tests/extreme/edge-impact.yaml by 1.9e-7 and of
 * horizontal-slope.yaml by 5.1e-7 relative -- both within the search's resolution (lambda to
 * 1e-6), every other figure within 1e-12.  Once more (same day) when the search took the factor-1
 * run's energy excess as its first interpolation point, and with two new figures, the load
 * factor and the tilt margin: since then the load factor and a margin set by it are compared to
 * the search's resolution, not to 1e-9 (see figures()).  It is a regression check, not a statement of truth: when a change is meant to move figures (a model
 * fix), re-record it in that commit and say so.
 *
 * Values whose scale is not their own (a time near 0, a margin crossing 0) are compared to
 * 1e-9 of a scale: max(|ref|, scale of the quantity). */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "simulate.h"
#include "tipover.h"
#include "tst.h"

#define REF_FILE "tests/data/figures_ref.txt"
#define FIG_MAX 160

typedef struct {
    char key[48];
    double v;
    double scale; /* absolute floor of the comparison */
    double rel;   /* relative tolerance: 1e-9, or a search's own resolution */
} fig;

static int add(fig *f, int n, const char *key, double v, double scale)
{
    if (n >= FIG_MAX)
        return n;
    snprintf(f[n].key, sizeof f[n].key, "%s", key);
    f[n].v = v;
    f[n].scale = scale;
    f[n].rel = 1e-9;
    return n + 1;
}

/* Every figure a scene reports, with the scale its comparison uses. */
static int figures(const cu_sim_result *r, fig *f)
{
    int n = 0;
    const double ts = 1e-3;  /* times: 1 ms is the smallest scale that matters */
    n = add(f, n, "peak_force_N", r->peak_force_N, 1.0);
    n = add(f, n, "t_peak_s", r->t_peak_s, ts);
    n = add(f, n, "peak_ground_force_N", r->peak_ground_force_N, 1.0);
    n = add(f, n, "clip3ms_force_N", r->clip3ms_force_N, 1.0);
    n = add(f, n, "peak_accel_g", r->peak_accel_g, 1e-3);
    n = add(f, n, "clip3ms_accel_g", r->clip3ms_accel_g, 1e-3);
    n = add(f, n, "clip3ms_t_start_s", r->clip3ms_t_start_s, ts);
    n = add(f, n, "clip3ms_cumulative_accel_g", r->clip3ms_cumulative_accel_g, 1e-3);
    n = add(f, n, "hic15", r->hic15, 1e-3);
    n = add(f, n, "hic15_t1_s", r->hic15_t1_s, ts);
    n = add(f, n, "hic15_t2_s", r->hic15_t2_s, ts);
    n = add(f, n, "hic36", r->hic36, 1e-3);
    n = add(f, n, "hic36_t1_s", r->hic36_t1_s, ts);
    n = add(f, n, "hic36_t2_s", r->hic36_t2_s, ts);
    n = add(f, n, "max_penetration_m", r->max_penetration_m, 1e-3);
    n = add(f, n, "min_clearance_m", r->min_clearance_m, 1e-3);
    n = add(f, n, "ground_contact", r->ground_contact, 1.0);
    n = add(f, n, "ground_contact_time_s", r->ground_contact_time_s, ts);
    n = add(f, n, "ground_contact_velocity_m_s", r->ground_contact_velocity_m_s, 1e-3);
    n = add(f, n, "rebound_velocity_m_s", r->rebound_velocity_m_s, 1e-3);
    n = add(f, n, "end", r->end, 1.0);
    n = add(f, n, "duration_s", r->duration_s, ts);
    /* the residual is itself a relative error near rounding: compared to 1e-9 absolute */
    n = add(f, n, "energy_residual_rel", r->energy_residual_rel, 1.0);
    for (int i = 0; i < r->n_ch; i++) {
        char k[48];
        snprintf(k, sizeof k, "peak_pressure_Pa_%d", i);
        n = add(f, n, k, r->peak_pressure_Pa[i], 1.0);
    }
    n = add(f, n, "tip_applicable", r->tip.applicable, 1.0);
    /* The margin is min(1 - 1/lambda*, tilt margin), and lambda* is found by a search to a
     * relative CU_TIP_LAMBDA_RTOL: any value in its last bracket is right, so the load factor and
     * a margin set by it are compared to that resolution (twice it: 1 - 1/lambda moves by
     * dlambda / lambda^2); the tilt margin, an integration's result, to 1e-9. */
    double lam = r->tip.load_factor, lrel = 2.0 * CU_TIP_LAMBDA_RTOL;
    n = add(f, n, "tip_min_margin", r->tip.min_margin, 1e-3);
    if (isfinite(lam) && lam > 0 && fabs(r->tip.min_margin - (1.0 - 1.0 / lam)) < 1e-12)
        f[n - 1].rel = lrel / fmin(lam, 1.0) / fmax(fabs(r->tip.min_margin), 1e-3);
    n = add(f, n, "tip_load_factor", isfinite(lam) ? lam : 1e300, 1.0);
    f[n - 1].rel = lrel;
    n = add(f, n, "tip_tilt_margin", r->tip.tilt_margin, 1e-3);
    n = add(f, n, "tip_t_min_margin_s", r->tip.t_min_margin_s, ts);
    n = add(f, n, "tip_tipped", r->tip.tipped, 1.0);
    n = add(f, n, "tip_time_s", r->tip.tip_time_s, ts);
    n = add(f, n, "n_clip", r->n_clip, 1.0);
    for (int k = 0; k < r->n_clip; k++) {
        char key[48];
        snprintf(key, sizeof key, "clip_cont_g_%d", k);
        n = add(f, n, key, r->clip_cont_g[k], 1e-3);
        snprintf(key, sizeof key, "clip_cum_g_%d", k);
        n = add(f, n, key, r->clip_cum_g[k], 1e-3);
    }
    return n;
}

static int is_scene_file(const char *dir, const char *name)
{
    if (!strstr(name, ".yaml"))
        return 0;
    if (strcmp(dir, "tests/extreme") == 0)
        return 1;
    /* the bundled cases' scene files; the others are cushions, certifications, adaptations */
    return strncmp(name, "m", 1) == 0 || strncmp(name, "central", 7) == 0 || strncmp(name, "offcentre", 9) == 0 ||
           strncmp(name, "plate", 5) == 0 || strncmp(name, "vents", 5) == 0 || strncmp(name, "wall", 4) == 0;
}

static int cmp_str(const void *a, const void *b) { return strcmp(a, b); }

static int scene_list(char (*names)[256], int max)
{
    const char *dirs[3] = {"cases/sp16", "cases/demonstrator", "tests/extreme"};
    int n = 0;
    for (int d = 0; d < 3; d++) {
        DIR *dp = opendir(dirs[d]);
        for (struct dirent *de; dp && (de = readdir(dp)) && n < max;)
            if (is_scene_file(dirs[d], de->d_name))
                snprintf(names[n++], 256, "%s/%.200s", dirs[d], de->d_name);
        if (dp)
            closedir(dp);
    }
    qsort(names, (size_t)n, sizeof names[0], cmp_str);
    return n;
}

static int run_scene(const char *path, cu_sim_result *r)
{
    cu_scene s;
    cu_error e;
    cu_error_clear(&e);
    if (cu_scene_load(path, &s, &e) != CU_OK)
        return -1;
    cu_sim_opts o = {CU_SIM_HIC | CU_SIM_CLIP_CURVE, 0.0};
    return cu_simulate(&s, &o, r, NULL, &e) == CU_OK ? 0 : -2;
}

static void record(const char *out)
{
    static char names[128][256];
    int n = scene_list(names, 128);
    FILE *f = fopen(out, "w");
    if (!f) {
        tst_fail(__FILE__, __LINE__, "cannot write %s", out);
        return;
    }
    fprintf(f, "# scene figure value (written by tests/test_figures_ref.c, CUSHION_RECORD_FIGURES)\n");
    static fig fs[FIG_MAX];
    for (int i = 0; i < n; i++) {
        cu_sim_result r;
        int st = run_scene(names[i], &r);
        if (st == -1)
            continue; /* not a scene file */
        fprintf(f, "%s status %d\n", names[i], st);
        if (st)
            continue;
        int nf = figures(&r, fs);
        for (int k = 0; k < nf; k++)
            fprintf(f, "%s %s %.17g\n", names[i], fs[k].key, fs[k].v);
    }
    fclose(f);
}

TEST(bundled_scene_figures_match_recorded_reference)
{
    const char *rec = getenv("CUSHION_RECORD_FIGURES");
    if (rec && *rec) {
        record(rec);
        return;
    }
    FILE *f = fopen(REF_FILE, "r");
    CHECK(f != NULL);
    if (!f)
        return;
    char line[512], cur[256] = "", scene[256], key[64];
    static fig fs[FIG_MAX];
    int nf = 0, ok_scene = 0, n_scenes = 0, n_figs = 0;
    double v;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || sscanf(line, "%255s %63s %lf", scene, key, &v) != 3)
            continue;
        if (strcmp(scene, cur) != 0) {
            snprintf(cur, sizeof cur, "%s", scene);
            cu_sim_result r;
            int st = run_scene(scene, &r);
            ok_scene = st == 0;
            nf = ok_scene ? figures(&r, fs) : 0;
            n_scenes++;
        }
        if (strcmp(key, "status") == 0) {
            int st = ok_scene ? 0 : 1;
            if ((v == 0) != (st == 0))
                tst_fail(__FILE__, __LINE__, "%s: simulation status changed (recorded %g)", scene, v);
            continue;
        }
        int found = 0;
        for (int k = 0; k < nf && !found; k++) {
            if (strcmp(fs[k].key, key) != 0)
                continue;
            found = 1;
            n_figs++;
            double a = fs[k].v;
            if (isnan(v) || isnan(a)) {
                if (isnan(v) != isnan(a))
                    tst_fail(__FILE__, __LINE__, "%s %s = %.17g, recorded %.17g", scene, key, a, v);
                continue;
            }
            double tol = fs[k].rel * fmax(fabs(v), fs[k].scale);
            if (!(fabs(a - v) <= tol))
                tst_fail(__FILE__, __LINE__, "%s %s = %.17g, recorded %.17g (off by %.3g relative)", scene, key, a,
                         v, fabs(a - v) / fmax(fabs(v), fs[k].scale));
        }
        if (!found && ok_scene)
            tst_fail(__FILE__, __LINE__, "%s: figure %s not computed any more", scene, key);
    }
    fclose(f);
    CHECK(n_scenes >= 30);
    CHECK(n_figs >= 1000);
}
