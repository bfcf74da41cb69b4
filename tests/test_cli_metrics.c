/* test_cli_metrics.c -- `cushion metrics` on CSV files with known pulses: printed and JSON values,
 * force columns, units, the clip curve, and exit status 2 with file:line:column on bad input. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "tst.h"

static char out[1 << 16];

static const char *tmp_file(char *path, size_t size, const char *name, const char *text)
{
    snprintf(path, size, "%s/%s", tst_tmpdir(), name);
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
    return path;
}

/* The number after "key": in JSON text; NAN when the key is missing or null. */
static double json_num(const char *text, const char *key)
{
    char pat[128];
    snprintf(pat, sizeof pat, "\"%s\": ", key);
    const char *p = strstr(text, pat);
    if (!p)
        return NAN;
    p += strlen(pat);
    char *end;
    double v = strtod(p, &end);
    return end == p ? NAN : v;
}

/* 80 g for 10 ms (plateau) on a zero baseline with 1 us ramps. */
static const char *RECT =
    "# 80 g rectangle, 10 ms\n"
    "t [s],a [g]\n"
    "0,0\n0.020,0\n0.020001,80\n0.030001,80\n0.030002,0\n0.100,0\n";

TEST(cli_metrics_rectangle_json)
{
    char path[512];
    tmp_file(path, sizeof path, "rect.csv", RECT);
    int rc = tst_run(out, sizeof out, "%s metrics %s --json -", tst_cushion_bin(), path);
    CHECK_INT(rc, 0);
    CHECK_NEAR(json_num(out, "peak_accel_g"), 80.0, 1e-12);
    CHECK_NEAR(json_num(out, "clip3ms_accel_g"), 80.0, 1e-12);
    CHECK_NEAR(json_num(out, "clip3ms_cumulative_accel_g"), 80.0, 1e-12);
    CHECK_NEAR(json_num(out, "hic36"), 572.43, 0.01);
    CHECK_NEAR(json_num(out, "hic15"), 572.43, 0.01);
    CHECK_NEAR(json_num(out, "hic36_t1_s"), 0.020001, 1e-12);
    CHECK_NEAR(json_num(out, "hic36_t2_s"), 0.030001, 1e-12);
    CHECK(strstr(out, "\"peak_force_N\"") == NULL); /* not a force column */
    CHECK(strstr(out, "\"clip_curve\"") == NULL);
}

TEST(cli_metrics_table_and_json_file)
{
    char path[512], json[600];
    tmp_file(path, sizeof path, "rect2.csv", RECT);
    snprintf(json, sizeof json, "%s/sub/dir/rect2.json", tst_tmpdir());
    int rc = tst_run(out, sizeof out, "%s metrics %s --json %s", tst_cushion_bin(), path, json);
    CHECK_INT(rc, 0);
    CHECK(strstr(out, "HIC36") != NULL);
    CHECK(strstr(out, "572.43") != NULL);
    CHECK(strstr(out, "clip 3 ms (continuous)") != NULL);
    char buf[8192];
    CHECK(tst_read_text(json, buf, sizeof buf) > 0);
    CHECK_NEAR(json_num(buf, "hic36"), 572.43, 0.01);
}

TEST(cli_metrics_two_humps_continuous_vs_cumulative)
{
    /* Triangles 50 g (0..4 ms) and 40 g (6..10 ms): continuous 3 ms clip 12.5 g, cumulative
     * 5/0.18 = 27.78 g (see test_metrics.c). */
    char path[512];
    tmp_file(path, sizeof path, "humps.csv",
             "time/ms,acc/g\n0,0\n2,50\n4,0\n6,0\n8,40\n10,0\n");
    int rc = tst_run(out, sizeof out, "%s metrics %s --json -", tst_cushion_bin(), path);
    CHECK_INT(rc, 0);
    CHECK_NEAR(json_num(out, "clip3ms_accel_g"), 12.5, 1e-9);
    CHECK_NEAR(json_num(out, "clip3ms_cumulative_accel_g"), 5.0 / 0.18, 1e-9);
    CHECK_NEAR(json_num(out, "peak_accel_g"), 50.0, 0.0);
}

TEST(cli_metrics_force_column_needs_mass)
{
    /* 1.5696 kN on 2 kg (g = 9.81): 80 g; the second column is not the one asked for. */
    char path[512];
    tmp_file(path, sizeof path, "force.csv",
             "t [s],x,F [kN]\n0,9,0\n0.001,9,1.5696\n0.011,9,1.5696\n0.012,9,0\n0.05,9,0\n");
    int rc = tst_run(out, sizeof out, "%s metrics %s --column F --mass 2kg --json -", tst_cushion_bin(),
                     path);
    CHECK_INT(rc, 0);
    CHECK_NEAR(json_num(out, "peak_force_N"), 1569.6, 1e-9);
    CHECK_NEAR(json_num(out, "clip3ms_force_N"), 1569.6, 1e-9);
    CHECK_NEAR(json_num(out, "peak_accel_g"), 80.0, 1e-9);
    CHECK_NEAR(json_num(out, "clip3ms_accel_g"), 80.0, 1e-9);
    CHECK_NEAR(json_num(out, "mass_kg"), 2.0, 0.0);
    /* "2 kg" and a plain number are the same mass; --unit N overrides the header's kN */
    rc = tst_run(out, sizeof out, "%s metrics %s --column F --mass '2 kg' --json -", tst_cushion_bin(), path);
    CHECK_INT(rc, 0);
    CHECK_NEAR(json_num(out, "peak_accel_g"), 80.0, 1e-9);
    rc = tst_run(out, sizeof out, "%s metrics %s --column F --unit N --mass 0.002 --json -",
                 tst_cushion_bin(), path);
    CHECK_INT(rc, 0);
    CHECK_NEAR(json_num(out, "peak_force_N"), 1.5696, 1e-12);
    CHECK_NEAR(json_num(out, "peak_accel_g"), 80.0, 1e-9);
    /* without a mass: exit 2 */
    rc = tst_run(out, sizeof out, "%s metrics %s --column F", tst_cushion_bin(), path);
    CHECK_INT(rc, 2);
    CHECK(strstr(out, "--mass") != NULL);
    rc = tst_run(out, sizeof out, "%s metrics %s --column F --mass heavy", tst_cushion_bin(), path);
    CHECK_INT(rc, 2);
}

TEST(cli_metrics_si_acceleration_and_gravity)
{
    char path[512];
    tmp_file(path, sizeof path, "si.csv", "t,a [m/s^2]\n0,0\n0.001,500\n0.002,500\n0.003,0\n");
    int rc = tst_run(out, sizeof out, "%s metrics %s --gravity 10 --json -", tst_cushion_bin(), path);
    CHECK_INT(rc, 0);
    CHECK_NEAR(json_num(out, "peak_accel_g"), 50.0, 1e-12);
    CHECK_NEAR(json_num(out, "gravity_m_s2"), 10.0, 0.0);
    CHECK_NEAR(json_num(out, "clip3ms_accel_g"), 0.0, 1e-12); /* 3 ms = the whole signal */
    /* unknown unit in the header: exit 2 at the header cell */
    tmp_file(path, sizeof path, "unit.csv", "t,a [furlong]\n0,0\n0.001,5\n");
    rc = tst_run(out, sizeof out, "%s metrics %s", tst_cushion_bin(), path);
    CHECK_INT(rc, 2);
    CHECK(strstr(out, "unit.csv:1:3:") != NULL);
}

TEST(cli_metrics_clip_curve_json)
{
    char path[512];
    tmp_file(path, sizeof path, "rect3.csv", RECT);
    int rc = tst_run(out, sizeof out, "%s metrics %s --clip-curve --json -", tst_cushion_bin(), path);
    CHECK_INT(rc, 0);
    CHECK(strstr(out, "\"clip_curve\"") != NULL);
    const char *d = strstr(out, "\"durations_s\"");
    const char *c = strstr(out, "\"continuous_g\"");
    const char *u = strstr(out, "\"cumulative_g\"");
    CHECK(d && c && u && d < c && c < u);
    if (c) {
        /* the first entry is T = 0: the peak */
        const char *p = strchr(c, '[');
        CHECK(p != NULL);
        if (p)
            CHECK_NEAR(strtod(p + 1, NULL), 80.0, 1e-12);
    }
    rc = tst_run(out, sizeof out, "%s metrics %s --clip-curve", tst_cushion_bin(), path);
    CHECK_INT(rc, 0);
    CHECK(strstr(out, "clip curve") != NULL);
}

/* A logger's clock (1.7e9 s since 1970) instead of 0: the same figures, the times moved by the
 * offset.  Dyadic steps (1/8192 s) make every time difference the same exact number at both
 * origins.  The window searches worked on positions and lost eps |t| ~ 2e-7 s there (HIC15
 * 1.8e-5 off, the 3 ms clip 5e-6 of the peak, the clip curve's cumulative levels 2.3e-4 low). */
TEST(cli_metrics_do_not_depend_on_the_clock_origin)
{
    static char a[1 << 16], b[1 << 16], out2[1 << 16];
    size_t la = 0, lb = 0;
    la += (size_t)snprintf(a + la, sizeof a - la, "t [s],a [g]\n");
    lb += (size_t)snprintf(b + lb, sizeof b - lb, "t [s],a [g]\n");
    for (int i = 0; i < 800; i++) {
        double t = i / 8192.0, x = i / 800.0;
        double y = 60.0 * sin(3.14159265 * x) * (1.0 + 0.3 * sin(9.0 * x)); /* two humps */
        la += (size_t)snprintf(a + la, sizeof a - la, "%.17g,%.17g\n", t, y);
        lb += (size_t)snprintf(b + lb, sizeof b - lb, "%.17g,%.17g\n", 1.7e9 + t, y);
    }
    char pa[512], pb[512];
    tmp_file(pa, sizeof pa, "clock0.csv", a);
    tmp_file(pb, sizeof pb, "clock1.csv", b);
    CHECK_INT(tst_run(out, sizeof out, "%s metrics %s --clip-curve --json -", tst_cushion_bin(), pa), 0);
    CHECK_INT(tst_run(out2, sizeof out2, "%s metrics %s --clip-curve --json -", tst_cushion_bin(), pb), 0);
    const char *same[] = {"peak_accel_g", "clip3ms_accel_g", "clip3ms_cumulative_accel_g", "hic15", "hic36"};
    for (size_t k = 0; k < sizeof same / sizeof *same; k++) {
        double x0 = json_num(out, same[k]), x1 = json_num(out2, same[k]);
        CHECK(isfinite(x0));
        if (!(fabs(x0 - x1) <= 1e-12 * fabs(x0)))
            tst_fail(__FILE__, __LINE__, "%s: %.17g at t0 = 0, %.17g at 1.7e9 s", same[k], x0, x1);
    }
    const char *moved[] = {"peak_time_s", "clip3ms_start_s", "hic15_t1_s", "hic15_t2_s", "hic36_t1_s"};
    for (size_t k = 0; k < sizeof moved / sizeof *moved; k++)
        CHECK_NEAR(json_num(out2, moved[k]) - 1.7e9, json_num(out, moved[k]), 1e-6);
    /* the curve, level by level */
    const char *keys[2] = {"\"continuous_g\"", "\"cumulative_g\""};
    for (int c = 0; c < 2; c++) {
        const char *p = strstr(out, keys[c]), *q = strstr(out2, keys[c]);
        CHECK(p && q);
        if (!p || !q)
            continue;
        p = strchr(p, '[');
        q = strchr(q, '[');
        int n = 0;
        while (p && q && *p != ']' && *q != ']') {
            char *e1, *e2;
            double x0 = strtod(p + 1, &e1), x1 = strtod(q + 1, &e2);
            if (e1 == p + 1 || e2 == q + 1)
                break; /* null: a duration longer than the record, in both */
            if (!(fabs(x0 - x1) <= 1e-12 * 60.0))
                tst_fail(__FILE__, __LINE__, "%s level %d: %.15g at t0 = 0, %.15g at 1.7e9 s", keys[c], n, x0, x1);
            n++;
            p = e1;
            q = e2;
            while (*p == ' ' || *p == '\n')
                p++;
            while (*q == ' ' || *q == '\n')
                q++;
        }
        CHECK(n > 10);
    }
}

TEST(cli_metrics_bad_input_exit_2)
{
    char path[512], json[600];
    tmp_file(path, sizeof path, "bad.csv", "t,a\n0,1\n0.001,x\n");
    snprintf(json, sizeof json, "%s/never.json", tst_tmpdir());
    int rc = tst_run(out, sizeof out, "%s metrics %s --json %s", tst_cushion_bin(), path, json);
    CHECK_INT(rc, 2);
    char want[700];
    snprintf(want, sizeof want, "cushion: %s:3:7:", path);
    CHECK(strstr(out, want) != NULL);
    struct stat sb;
    CHECK(stat(json, &sb) != 0); /* no output file */

    tmp_file(path, sizeof path, "back.csv", "t,a\n0,1\n0.002,2\n0.001,3\n");
    rc = tst_run(out, sizeof out, "%s metrics %s", tst_cushion_bin(), path);
    CHECK_INT(rc, 2);
    CHECK(strstr(out, ":4:1:") != NULL);

    tmp_file(path, sizeof path, "empty.csv", "");
    rc = tst_run(out, sizeof out, "%s metrics %s", tst_cushion_bin(), path);
    CHECK_INT(rc, 2);

    tmp_file(path, sizeof path, "ok.csv", RECT);
    rc = tst_run(out, sizeof out, "%s metrics %s --column nope", tst_cushion_bin(), path);
    CHECK_INT(rc, 2);
    CHECK(strstr(out, "no column 'nope'") != NULL);
    rc = tst_run(out, sizeof out, "%s metrics %s --frobnicate", tst_cushion_bin(), path);
    CHECK_INT(rc, 2);
    rc = tst_run(out, sizeof out, "%s metrics", tst_cushion_bin());
    CHECK_INT(rc, 2);
    rc = tst_run(out, sizeof out, "%s metrics %s/missing.csv", tst_cushion_bin(), tst_tmpdir());
    CHECK_INT(rc, 2);
}
