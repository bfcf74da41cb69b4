/* cmd_lookup.c -- `cushion lookup --table TABLE.yaml --mass M (--height H | --velocity V)
 * [--from-wall D] [--json]`: the fire service's question, answered from the table alone. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "adapt_table.h"
#include "cli.h"
#include "json.h"
#include "units.h"

#define USAGE "usage: cushion lookup --table TABLE.yaml --mass M (--height H | --velocity V) [--from-wall D] [--json]\n"

/* An impact point within this distance of the table's counts as the table's. */
#define POSITION_TOL_M 0.10

static int usage(const char *msg)
{
    fprintf(stderr, "cushion lookup: %s\n" USAGE, msg);
    return 2;
}

static int parse(const char *opt, const char *text, cu_dim dim, double *v)
{
    char msg[256];
    if (cu_units_parse(text, dim, v, msg, sizeof msg) != CU_OK) {
        fprintf(stderr, "cushion lookup: %s: %s\n", opt, msg);
        return -1;
    }
    return 0;
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return 1e3 * ts.tv_sec + 1e-6 * ts.tv_nsec;
}

/* Distance of a point from the nearest wall of the landing area. */
static double wall_distance(const cu_adapt_table *t)
{
    return fmin(0.5 * t->cushion_width_m - fabs(t->pos_x_m), 0.5 * t->cushion_length_m - fabs(t->pos_y_m));
}

static void area_id(const cu_adapt_table *t, int i, char *buf, size_t n)
{
    snprintf(buf, n, "(%d,%d)", t->areas[i].k + 1, t->areas[i].l + 1);
}

static void refuse(const cu_adapt_table *t, const char *why, int json)
{
    double fb = cu_adapt_table_min_area(t);
    double range = t->vent_area_max_m2 - t->vent_area_min_m2;
    if (json) {
        cu_json j;
        cu_json_init(&j, stdout, 1);
        cu_json_begin_object(&j);
        cu_json_kv_bool(&j, "refused", 1);
        cu_json_kv_string(&j, "reason", why);
        cu_json_kv_number(&j, "fallback_area_m2", fb);
        cu_json_kv_number(&j, "fallback_opening", range > 0 ? (fb - t->vent_area_min_m2) / range : 0.0);
        cu_json_kv_number(&j, "passive_area_m2", t->passive.opt.area_m2);
        cu_json_end_object(&j);
        fputc('\n', stdout);
    }
    fprintf(stderr,
            "cushion lookup: REFUSED: %s\n"
            "  the table does not extrapolate and gives no setting.  Unverified fallbacks: the smallest vent area of\n"
            "  the table, %.5g m^2 (opening %.1f %%; the stiffest setting of any area: least likely to reach the\n"
            "  ground, harshest on the acceleration), or the passive setting %.5g m^2 (opening %.1f %%).\n"
            "  Neither is verified for this impact.\n",
            why, fb, range > 0 ? 100 * (fb - t->vent_area_min_m2) / range : 0.0, t->passive.opt.area_m2,
            100 * t->passive.opt.opening);
}

int cu_cmd_lookup(int argc, char **argv)
{
    const char *table = NULL, *ms = NULL, *hs = NULL, *vs = NULL, *ws = NULL;
    int json = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char **dst = !strcmp(a, "--table") ? &table : !strcmp(a, "--mass") ? &ms : !strcmp(a, "--height") ? &hs
                         : !strcmp(a, "--velocity") ? &vs : !strcmp(a, "--from-wall") ? &ws : NULL;
        if (dst) {
            if (i + 1 >= argc)
                return usage("an option needs a value");
            *dst = argv[++i];
        } else if (!strcmp(a, "--json")) {
            json = 1;
        } else {
            char m[256];
            snprintf(m, sizeof m, "unknown argument '%s'", a);
            return usage(m);
        }
    }
    if (!table || !ms)
        return usage("--table and --mass are needed");
    if (!hs == !vs)
        return usage("give exactly one of --height (drop height of the body's lowest point) and --velocity");
    double m, h = NAN, v, d = NAN;
    if (parse("--mass", ms, CU_DIM_MASS, &m) || (hs && parse("--height", hs, CU_DIM_LENGTH, &h)) ||
        (vs && parse("--velocity", vs, CU_DIM_VELOCITY, &v)) || (ws && parse("--from-wall", ws, CU_DIM_LENGTH, &d)))
        return 2;
    if (!(m > 0))
        return usage("--mass must be positive");

    double t0 = now_ms();
    cu_adapt_table *t = malloc(sizeof *t);
    if (!t) {
        fprintf(stderr, "cushion lookup: out of memory\n");
        return 1;
    }
    cu_error err;
    cu_error_clear(&err);
    if (cu_adapt_table_read(table, t, &err)) {
        free(t);
        return cu_cli_report_error(&err);
    }
    double t_read = now_ms() - t0;
    int rc = 0;
    char why[512];
    if (hs) {
        if (!(h > t->cushion_height_m)) {
            snprintf(why, sizeof why, "a drop height of %.4g m is not above the cushion (%.4g m high)", h,
                     t->cushion_height_m);
            refuse(t, why, json);
            rc = 1;
            goto done;
        }
        v = cu_drop_impact_velocity(CU_DROP_HEIGHT, h, t->cushion_height_m, t->ambient.gravity_m_s2);
    }
    double dw = wall_distance(t);
    if (ws && fabs(d - dw) > POSITION_TOL_M) {
        snprintf(why, sizeof why,
                 "the table was computed for impacts %s (%.3g m from the nearest wall); an impact %.3g m from the "
                 "wall is outside its assumptions (tolerance %.2g m)",
                 t->position_text, dw, d, POSITION_TOL_M);
        refuse(t, why, json);
        rc = 1;
        goto done;
    }
    double t1 = now_ms();
    cu_adapt_lookup_result r;
    int inside = cu_adapt_table_lookup(t, m, v, &r) == 0;
    double t_lookup = now_ms() - t1;
    if (!inside) {
        snprintf(why, sizeof why,
                 "the estimate %.4g kg at %.4g m/s lies outside the table's domain %.4g-%.4g kg, %.4g-%.4g m/s", m, v,
                 t->mass_min_kg, t->mass_max_kg, t->vel_min_m_s, t->vel_max_m_s);
        refuse(t, why, json);
        rc = 1;
        goto done;
    }
    const cu_adapt_area *c = &t->areas[r.chosen];
    char id[32], core[32], printed[64];
    area_id(t, r.chosen, id, sizeof id);
    cu_adapt_printed_text(&r.printed, printed, sizeof printed);
    if (!r.safe)
        rc = 1; /* the table has no safe setting for this estimate: nothing to act on */
    area_id(t, r.core, core, sizeof core);
    if (json) {
        cu_json j;
        cu_json_init(&j, stdout, 1);
        cu_json_begin_object(&j);
        cu_json_kv_bool(&j, "refused", 0);
        cu_json_kv_number(&j, "mass_kg", m);
        cu_json_kv_number(&j, "velocity_m_s", v);
        cu_json_kv_number(&j, "area_m2", r.area_m2);
        cu_json_kv_number(&j, "opening", r.opening);
        cu_json_kv_bool(&j, "safe", r.safe);
        if (r.safe)
            cu_json_kv_string(&j, "printed_opening", printed);
        else
            cu_json_kv_null(&j, "printed_opening");
        cu_json_kv_string(&j, "chosen_area", id);
        cu_json_kv_string(&j, "core_area", core);
        cu_json_key(&j, "areas");
        cu_json_begin_array(&j);
        for (int i = 0; i < r.n_in && i < CU_ADAPT_LOOKUP_MAX; i++) {
            char b[32];
            area_id(t, r.in[i], b, sizeof b);
            cu_json_string(&j, b);
        }
        cu_json_end_array(&j);
        cu_json_key(&j, "at_estimate");
        cu_json_begin_object(&j);
        cu_json_kv_number(&j, "clip_accel_g", r.accel_g);
        cu_json_kv_number(&j, "clip_force_N", r.force_N);
        cu_json_kv_number(&j, "clearance_m", r.clearance_m);
        if (isfinite(r.stability))
            cu_json_kv_number(&j, "stability_margin", r.stability);
        cu_json_end_object(&j);
        cu_json_key(&j, "worst_within_error");
        cu_json_begin_object(&j);
        cu_json_kv_number(&j, "clip_accel_g", r.worst_accel_g);
        cu_json_kv_number(&j, "clip_force_N", r.worst_force_N);
        cu_json_kv_number(&j, "clearance_m", r.worst_clearance_m);
        if (isfinite(r.worst_stability))
            cu_json_kv_number(&j, "stability_margin", r.worst_stability);
        cu_json_kv_bool(&j, "error_box_inside_area", r.error_box_inside);
        cu_json_end_object(&j);
        cu_json_kv_number(&j, "lookup_ms", t_lookup);
        cu_json_end_object(&j);
        fputc('\n', stdout);
        goto done;
    }
    printf("estimate: %.4g kg at %.4g m/s", m, v);
    if (hs)
        printf(" (free fall from %.4g m onto the %.4g m cushion)", h, t->cushion_height_m);
    if (r.safe)
        printf("\nsetting:  opening %s = vent area %.6g m^2 (area %s)\n", printed, r.area_m2, id);
    else
        printf("\nsetting:  NO SAFE SETTING -- the table has none for an area holding this estimate (least-bad vent "
               "area %.6g m^2, area %s); do not rely on the cushion for this jumper\n",
               r.area_m2, id);
    printf("areas holding the estimate (enlarged by +-%.3g kg, +-%.3g m/s): %d:", t->delta_kg, t->epsilon_m_s, r.n_in);
    for (int i = 0; i < r.n_in && i < CU_ADAPT_LOOKUP_MAX; i++) {
        char b[32];
        area_id(t, r.in[i], b, sizeof b);
        printf(" %s %.5g m^2%s", b, t->areas[r.in[i]].r.area_m2, r.in[i] == r.chosen ? " (chosen)" : "");
    }
    printf("\n  rule (paper Eq. 4): the smallest vent area among them; the estimate's own area is %s\n", core);
    printf("predicted at the estimate (interpolated in area %s's grid):\n", id);
    printf("  clip acceleration %.4g g", r.accel_g);
    if (isfinite(t->limits.accel_limit_g))
        printf(" (limit %.4g g, %.3g ms clip)", t->limits.accel_limit_g, 1e3 * t->limits.clip_duration_s);
    printf(", 3 ms clip force %.5g N, clearance %.4g m", r.force_N, r.clearance_m);
    if (isfinite(r.stability))
        printf(", stability margin %.3g", r.stability);
    printf("\nworst case within the estimation error (+-%.3g kg, +-%.3g m/s), a bound: area %s's worst case over its\n"
           "whole box with its error bar:\n",
           t->delta_kg, t->epsilon_m_s, id);
    /* bounds, rounded toward the unsafe figure so the printed number is still one */
    printf("  clip acceleration %.4g g, 3 ms clip force %.5g N, clearance %.4g m", cu_round_safe(r.worst_accel_g, 4, 1),
           cu_round_safe(r.worst_force_N, 5, 1), cu_round_safe(r.worst_clearance_m, 4, 0));
    if (isfinite(r.worst_stability))
        printf(", stability margin %.3g", cu_round_safe(r.worst_stability, 3, 0));
    printf("\n");
    if (!r.error_box_inside)
        printf("  (the error box reaches beyond area %s's box: bounded for the part inside it; the rest lies in area\n"
               "   %s's box, where `cushion verify` checks this smaller vent (the overlap rule))\n",
               id, core);
    printf("  area %s's verified worst case over its whole box: %.4g g at %.4g kg, %.4g m/s; clearance %.4g m\n", id,
           c->r.accel.value, c->r.accel.mass_kg, c->r.accel.velocity_m_s, c->r.clearance.value);
    printf("table %s (%s); lookup %.3f ms, reading the table %.1f ms\n", table, t->position_text, t_lookup, t_read);
done:
    cu_adapt_table_free(t);
    free(t);
    return rc;
}
