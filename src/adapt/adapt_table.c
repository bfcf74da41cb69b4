/* adapt_table.c -- the settings table: set-up, YAML writer and reader, lookup (Eq. 4), and the
 * vent policy for certification cases. */
#include "adapt_table.h"

#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>

#include "fsutil.h"
#include "solver.h"
#include "version.h"
#include "yamlio.h"

#define TRY(x)                                                                                      \
    do {                                                                                            \
        cu_status st_ = (x);                                                                        \
        if (st_)                                                                                    \
            return st_;                                                                             \
    } while (0)

/* ---- set-up ------------------------------------------------------------------------------ */

static double edge(double lo, double hi, int i, int n) { return i == n ? hi : lo + (hi - lo) * i / n; }

cu_status cu_adapt_table_init(cu_adapt_table *t, const cu_adapt_case *c, int K, int L, cu_error *err)
{
    memset(t, 0, sizeof *t);
    t->format = CU_ADAPT_TABLE_FORMAT;
    snprintf(t->name, sizeof t->name, "%s", c->name);
    snprintf(t->program_version, sizeof t->program_version, "%s", CU_VERSION);
    snprintf(t->case_path, sizeof t->case_path, "%s", c->path);
    snprintf(t->case_sha256, sizeof t->case_sha256, "%s", c->case_sha256);
    const cu_scene *s = &c->base;
    snprintf(t->cushion_name, sizeof t->cushion_name, "%s", s->cushion.name);
    snprintf(t->cushion_path, sizeof t->cushion_path, "%s", c->cushion_path);
    snprintf(t->cushion_sha256, sizeof t->cushion_sha256, "%s", c->cushion_sha256);
    t->vent_area_min_m2 = s->cushion.vent_area_min_m2;
    t->vent_area_max_m2 = s->cushion.vent_area_max_m2;
    t->cushion_height_m = s->cushion.height_m;
    t->cushion_width_m = s->cushion.width_m;
    t->cushion_length_m = s->cushion.length_m;
    snprintf(t->standard_name, sizeof t->standard_name, "%s", c->standard_name);
    snprintf(t->standard_edition, sizeof t->standard_edition, "%s", c->standard_edition);
    snprintf(t->standard_path, sizeof t->standard_path, "%s", c->standard_path);
    snprintf(t->standard_sha256, sizeof t->standard_sha256, "%s", c->standard_sha256);
    t->limits = c->limits;
    snprintf(t->limits_source, sizeof t->limits_source, "%s", c->limits_source);
    t->ambient = s->ambient;
    t->impactor = s->impactor;
    t->impactor.mass_kg = 0.0;
    t->pos_x_m = s->pos_x_m;
    t->pos_y_m = s->pos_y_m;
    snprintf(t->position_text, sizeof t->position_text, "%s", c->position_text);
    t->ground_slope_rad = s->ground_slope_rad;
    t->ground_friction = s->ground_friction;
    t->horizontal_velocity_m_s = s->horizontal_velocity_m_s;
    t->solver = s->solver;
    t->opts = c->opts;
    t->mass_min_kg = c->mass_min_kg;
    t->mass_max_kg = c->mass_max_kg;
    t->vel_min_m_s = c->vel_min_m_s;
    t->vel_max_m_s = c->vel_max_m_s;
    t->domain_from_heights = c->domain_from_heights;
    t->height_min_m = c->domain_from_heights ? c->height_min_m : NAN;
    t->height_max_m = c->domain_from_heights ? c->height_max_m : NAN;
    t->delta_kg = c->delta_kg;
    t->epsilon_m_s = c->epsilon_m_s;
    t->n_mass_areas = K > 0 ? K : c->n_mass_areas;
    t->n_vel_areas = L > 0 ? L : c->n_vel_areas;
    if (t->n_mass_areas > CU_ADAPT_MAX_AREAS || t->n_vel_areas > CU_ADAPT_MAX_AREAS)
        return cu_error_set(err, CU_EINPUT, NULL, 0, 0, "areas", "at most %d adaptation areas along each axis",
                            CU_ADAPT_MAX_AREAS);
    for (int i = 0; i <= t->n_mass_areas; i++)
        t->mass_edges_kg[i] = edge(t->mass_min_kg, t->mass_max_kg, i, t->n_mass_areas);
    for (int j = 0; j <= t->n_vel_areas; j++)
        t->vel_edges_m_s[j] = edge(t->vel_min_m_s, t->vel_max_m_s, j, t->n_vel_areas);
    int n = t->n_mass_areas * t->n_vel_areas;
    t->areas = calloc((size_t)n, sizeof *t->areas);
    if (!t->areas)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (adaptation areas)");
    for (int k = 0; k < t->n_mass_areas; k++)
        for (int l = 0; l < t->n_vel_areas; l++) {
            cu_adapt_area *a = &t->areas[k * t->n_vel_areas + l];
            a->k = k;
            a->l = l;
            a->m_lo = t->mass_edges_kg[k];
            a->m_hi = t->mass_edges_kg[k + 1];
            a->v_lo = t->vel_edges_m_s[l];
            a->v_hi = t->vel_edges_m_s[l + 1];
            /* enlarged by the estimation errors; masses and speeds stay positive */
            a->box.m_lo = fmax(a->m_lo - t->delta_kg, 1e-3 * a->m_lo);
            a->box.m_hi = a->m_hi + t->delta_kg;
            a->box.v_lo = fmax(a->v_lo - t->epsilon_m_s, 1e-3 * a->v_lo);
            a->box.v_hi = a->v_hi + t->epsilon_m_s;
            a->r.box = a->box;
        }
    if (c->uncert.n > 0) {
        int oom = 0;
        t->pbox = cu_adapt_pbox_from_case(c, &oom);
        if (oom)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (parameter box)");
    }
    return CU_OK;
}

/* ---- the parameter box ------------------------------------------------------------------- */

cu_adapt_pbox *cu_adapt_pbox_from_case(const cu_adapt_case *c, int *oom)
{
    *oom = 0;
    if (c->uncert.n <= 0)
        return NULL;
    cu_adapt_pbox *b = calloc(1, sizeof *b);
    if (!b) {
        *oom = 1;
        return NULL;
    }
    b->u = c->uncert;
    snprintf(b->model_path, sizeof b->model_path, "%s", c->model_path);
    snprintf(b->model_sha256, sizeof b->model_sha256, "%s", c->model_sha256);
    b->model_n = c->model_n;
    memcpy(b->model_param, c->model_param, sizeof b->model_param);
    memcpy(b->model_value, c->model_value, sizeof b->model_value);
    return b;
}

void cu_adapt_pbox_free(cu_adapt_pbox *b)
{
    if (b)
        free(b->points);
    free(b);
}

static int pdiff(double a, double b)
{
    if (isnan(a) || isnan(b))
        return isnan(a) != isnan(b);
    if (isinf(a) || isinf(b))
        return a != b;
    return fabs(a - b) > 1e-12 * fmax(1.0, fmax(fabs(a), fabs(b)));
}

int cu_adapt_pbox_differs(const cu_adapt_pbox *a, const cu_adapt_pbox *b, char *msg, size_t size)
{
    if (!a || !b) {
        if (!a && !b)
            return 0;
        snprintf(msg, size, "%s", a ? "the table has a parameter box, the case none"
                                    : "the case has a parameter box (uncertainty: or model:), the table none");
        return -1;
    }
    const cu_uncert *u = &a->u, *v = &b->u;
    if (u->n != v->n) {
        snprintf(msg, size, "%d uncertain parameters against %d", u->n, v->n);
        return -1;
    }
    for (int i = 0; i < u->n; i++) {
        const cu_uparam *p = &u->p[i], *q = &v->p[i];
        double plo, phi, qlo, qhi;
        cu_uparam_box(u, i, &plo, &phi);
        cu_uparam_box(v, i, &qlo, &qhi);
        if (strcmp(p->key, q->key)) {
            snprintf(msg, size, "parameter %d is %s against %s", i + 1, p->key, q->key);
            return -1;
        }
        if (p->dist != q->dist || p->relative != q->relative || pdiff(p->a, q->a) || pdiff(p->b, q->b) ||
            pdiff(p->lo, q->lo) || pdiff(p->hi, q->hi) || p->lo_given != q->lo_given || p->hi_given != q->hi_given) {
            snprintf(msg, size, "%s: another distribution (%s %.6g, %.6g on [%.6g, %.6g] against %s %.6g, %.6g on "
                     "[%.6g, %.6g])", p->key, cu_dist_kind_name(p->dist), p->mean, p->sd, p->lo, p->hi,
                     cu_dist_kind_name(q->dist), q->mean, q->sd, q->lo, q->hi);
            return -1;
        }
        if (pdiff(plo, qlo) || pdiff(phi, qhi)) {
            snprintf(msg, size, "%s: box [%.6g, %.6g] against [%.6g, %.6g]", p->key, plo, phi, qlo, qhi);
            return -1;
        }
        if (pdiff(p->nominal, q->nominal)) {
            snprintf(msg, size, "%s: nominal %.9g against %.9g", p->key, p->nominal, q->nominal);
            return -1;
        }
        for (int j = 0; j < u->n; j++)
            if (pdiff(u->corr[i][j], v->corr[i][j])) {
                snprintf(msg, size, "correlation of %s and %s: %.6g against %.6g", p->key, u->p[j].key,
                         u->corr[i][j], v->corr[i][j]);
                return -1;
            }
    }
    if (u->robust_levels != v->robust_levels || u->robust_local_evals != v->robust_local_evals ||
        pdiff(u->robust_tail, v->robust_tail)) {
        snprintf(msg, size, "robust search: %d levels, %d local evaluations, tail %.3g against %d, %d, %.3g",
                 u->robust_levels, u->robust_local_evals, u->robust_tail, v->robust_levels, v->robust_local_evals,
                 v->robust_tail);
        return -1;
    }
    if (strcmp(a->model_sha256, b->model_sha256) || a->model_n != b->model_n) {
        snprintf(msg, size, "calibrated model %s%.16s against %s%.16s", a->model_sha256[0] ? "SHA-256 " : "none",
                 a->model_sha256, b->model_sha256[0] ? "SHA-256 " : "none", b->model_sha256);
        return -1;
    }
    for (int j = 0; j < a->model_n; j++)
        if (a->model_param[j] != b->model_param[j] || pdiff(a->model_value[j], b->model_value[j])) {
            snprintf(msg, size, "fitted %s %.9g against %.9g", cu_cal_param_name(a->model_param[j]),
                     a->model_value[j], b->model_value[j]);
            return -1;
        }
    return 0;
}

void cu_adapt_table_free(cu_adapt_table *t)
{
    free(t->areas);
    t->areas = NULL;
    free(t->unc); /* parameter uncertainty: one allocation (adapt_uncert.c) */
    t->unc = NULL;
    cu_adapt_pbox_free(t->pbox);
    t->pbox = NULL;
}

void cu_adapt_table_scene(const cu_adapt_table *t, const cu_cushion *cushion, cu_scene *s)
{
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "%s", t->name);
    s->cushion = *cushion;
    s->ambient = t->ambient;
    s->impactor = t->impactor;
    s->impactor.mass_kg = t->mass_max_kg;
    s->pos_x_m = t->pos_x_m;
    s->pos_y_m = t->pos_y_m;
    s->drop_kind = CU_DROP_VELOCITY;
    s->drop_value = s->impact_velocity_m_s = t->vel_max_m_s;
    s->horizontal_velocity_m_s = t->horizontal_velocity_m_s;
    s->ground_slope_rad = t->ground_slope_rad;
    s->ground_friction = t->ground_friction;
    s->vent_area_m2 = cushion->vent_area_min_m2;
    s->solver = t->solver;
    s->outputs = 0;
}

static int rel_differs(double a, double b) { return fabs(a - b) > 1e-9 * fmax(1.0, fmax(fabs(a), fabs(b))); }

int cu_adapt_table_cushion_matches(const cu_adapt_table *t, const cu_cushion *c, char *msg, size_t size)
{
    if (rel_differs(c->vent_area_min_m2, t->vent_area_min_m2) || rel_differs(c->vent_area_max_m2, t->vent_area_max_m2)) {
        snprintf(msg, size, "the cushion's vent range [%.6g, %.6g] m^2 is not the table's [%.6g, %.6g] m^2",
                 c->vent_area_min_m2, c->vent_area_max_m2, t->vent_area_min_m2, t->vent_area_max_m2);
        return -1;
    }
    if (rel_differs(c->height_m, t->cushion_height_m) || rel_differs(c->width_m, t->cushion_width_m) ||
        rel_differs(c->length_m, t->cushion_length_m)) {
        snprintf(msg, size, "the cushion's size %.6g x %.6g x %.6g m is not the table's %.6g x %.6g x %.6g m",
                 c->width_m, c->length_m, c->height_m, t->cushion_width_m, t->cushion_length_m, t->cushion_height_m);
        return -1;
    }
    return 0;
}

/* ---- writer ------------------------------------------------------------------------------ */

static void wnum(FILE *f, double v)
{
    if (!isfinite(v))
        fputs("null", f);
    else if (v == 0.0)
        fputs("0", f); /* -0 and 0 alike */
    else
        fprintf(f, "%.17g", v);
}

static void wstr(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\')
            fprintf(f, "\\%c", *p);
        else if (*p < 0x20)
            fprintf(f, "\\x%02x", *p);
        else
            fputc(*p, f);
    }
    fputc('"', f);
}

static void wkv(FILE *f, int ind, const char *key, double v)
{
    fprintf(f, "%*s%s: ", ind, "", key);
    wnum(f, v);
    fputc('\n', f);
}

static void wks(FILE *f, int ind, const char *key, const char *s)
{
    fprintf(f, "%*s%s: ", ind, "", key);
    wstr(f, s);
    fputc('\n', f);
}

static void wpair(FILE *f, int ind, const char *key, double a, double b)
{
    fprintf(f, "%*s%s: [", ind, "", key);
    wnum(f, a);
    fputs(", ", f);
    wnum(f, b);
    fputs("]\n", f);
}

static void wlist(FILE *f, const double *x, int n)
{
    fputc('[', f);
    for (int i = 0; i < n; i++) {
        if (i)
            fputs(", ", f);
        wnum(f, x[i]);
    }
    fputc(']', f);
}

static const char *end_name(int end) { return end < 0 ? "failed" : cu_end_reason_name((cu_end_reason)end); }

static void wworst(FILE *f, int ind, const char *key, const char *vkey, const char *ekey, const cu_adapt_worst *w)
{
    if (!isfinite(w->mass_kg)) {
        fprintf(f, "%*s%s: null\n", ind, "", key);
        return;
    }
    fprintf(f, "%*s%s: {%s: ", ind, "", key, vkey);
    wnum(f, w->value);
    fprintf(f, ", %s: ", ekey);
    wnum(f, w->error);
    fputs(", mass_kg: ", f);
    wnum(f, w->mass_kg);
    fputs(", velocity_m_s: ", f);
    wnum(f, w->velocity_m_s);
    fprintf(f, ", end: %s}\n", end_name(w->end));
}

static void wgrid(FILE *f, int ind, const char *key, int n, double g[][CU_ADAPT_GRID_MAX])
{
    fprintf(f, "%*s%s:\n", ind, "", key);
    for (int i = 0; i < n; i++) {
        fprintf(f, "%*s- ", ind + 2, "");
        wlist(f, g[i], n);
        fputc('\n', f);
    }
}

static void weval(FILE *f, int ind, const char *key, const cu_adapt_eval *e)
{
    fprintf(f, "%*s%s: {clip_force_N: ", ind, "", key);
    wnum(f, e->clip_force_N);
    fputs(", clip_force_error_N: ", f);
    wnum(f, e->err_force_N);
    fputs(", clip_accel_g: ", f);
    wnum(f, e->clip_accel_g);
    fputs(", clip_accel_error_g: ", f);
    wnum(f, e->err_accel_g);
    fputs(", clearance_m: ", f);
    wnum(f, e->clearance_m);
    fputs(", clearance_error_m: ", f);
    wnum(f, e->err_clearance_m);
    fputs(", stability_margin: ", f);
    wnum(f, e->stability_margin);
    fprintf(f, ", ground_contact: %s, end: %s}\n", e->ground_contact ? "true" : "false", end_name(e->end));
}

static const char *tf(int b) { return b ? "true" : "false"; }

/* `parameter_uncertainty:` -- the box every setting holds over, with what it rests on; the
 * numbers with 17 digits, so that the box read back is the box adapt searched (bit for bit). */
static void wpbox(FILE *f, const cu_adapt_pbox *b)
{
    const cu_uncert *u = &b->u;
    fputs("  parameter_uncertainty:\n", f);
    fprintf(f, "    robust: {levels: %d, local_evaluations: %d, tail: ", u->robust_levels, u->robust_local_evals);
    wnum(f, u->robust_tail);
    fputs("}\n    parameters:\n", f);
    for (int i = 0; i < u->n; i++) {
        const cu_uparam *p = &u->p[i];
        double lo, hi;
        cu_uparam_box(u, i, &lo, &hi);
        fputs("      - {key: ", f);
        wstr(f, p->key);
        fputs(", unit: ", f);
        wstr(f, p->unit);
        fprintf(f, ", distribution: %s, relative: %s, a: ", cu_dist_kind_name(p->dist), tf(p->relative));
        wnum(f, p->a);
        fputs(", b: ", f);
        wnum(f, p->b);
        fputs(", mean: ", f);
        wnum(f, p->mean);
        fputs(", sd: ", f);
        wnum(f, p->sd);
        fputs(", min: ", f);
        wnum(f, p->lo);
        fputs(", max: ", f);
        wnum(f, p->hi);
        fprintf(f, ", min_given: %s, max_given: %s, nominal: ", tf(p->lo_given), tf(p->hi_given));
        wnum(f, p->nominal);
        fputs(", box: ", f);
        double bx[2] = {lo, hi};
        wlist(f, bx, 2);
        fprintf(f, ", provenance: %s, reason: ", cu_uprov_name(p->prov));
        wstr(f, p->reason);
        fputs("}\n", f);
    }
    fputs("    correlation:\n", f);
    for (int i = 0; i < u->n; i++) {
        fputs("      - ", f);
        wlist(f, u->corr[i], u->n);
        fputc('\n', f);
    }
    if (b->model_path[0]) {
        fputs("    model:\n      file: ", f);
        wstr(f, b->model_path);
        fputs("\n      sha256: ", f);
        wstr(f, b->model_sha256);
        fputs("\n      fitted:\n", f);
        for (int j = 0; j < b->model_n; j++) {
            fprintf(f, "        - {parameter: %s, value: ", cu_cal_param_name(b->model_param[j]));
            wnum(f, b->model_value[j]);
            fputs("}\n", f);
        }
    } else {
        fputs("    model: null\n", f);
    }
    /* the points the settings were inspected at: nominal and grid (they follow from the box), then
     * those the local search added */
    fprintf(f, "    grid_points: %d\n    points:\n", b->n_grid_points);
    for (int k = 0; k < b->n_points; k++) {
        fputs("      - ", f);
        wlist(f, b->points + (size_t)k * (size_t)u->n, u->n);
        fputc('\n', f);
    }
}

cu_status cu_adapt_table_write(FILE *f, const cu_adapt_table *t, cu_error *err)
{
    (void)err;
    fprintf(f, "# Cushion adaptive vent settings table, format %d (docs/adaptation.md).\n", t->format);
    fprintf(f, "# Written by cushion %s.  SI units; null = not applicable or none.  Any edit is found by\n"
               "# `cushion verify`, which checks every setting independently of how it was made.\n",
            t->program_version);
    fputs("adaptation_table:\n", f);
    fprintf(f, "  format: %d\n", t->format);
    wks(f, 2, "name", t->name);
    fputs("  program: {name: cushion, version: ", f);
    wstr(f, t->program_version);
    fputs("}\n  provenance:\n    case: {file: ", f);
    wstr(f, t->case_path);
    fputs(", sha256: ", f);
    wstr(f, t->case_sha256);
    fputs("}\n    cushion: {name: ", f);
    wstr(f, t->cushion_name);
    fputs(", file: ", f);
    wstr(f, t->cushion_path);
    fputs(", sha256: ", f);
    wstr(f, t->cushion_sha256);
    fputs("}\n", f);
    if (t->standard_path[0]) {
        fputs("    standard: {name: ", f);
        wstr(f, t->standard_name);
        fputs(", edition: ", f);
        wstr(f, t->standard_edition);
        fputs(", file: ", f);
        wstr(f, t->standard_path);
        fputs(", sha256: ", f);
        wstr(f, t->standard_sha256);
        fputs("}\n", f);
    } else {
        fputs("    standard: null\n", f);
    }
    fputs("  cushion:\n", f);
    wkv(f, 4, "vent_area_min_m2", t->vent_area_min_m2);
    wkv(f, 4, "vent_area_max_m2", t->vent_area_max_m2);
    wkv(f, 4, "width_m", t->cushion_width_m);
    wkv(f, 4, "length_m", t->cushion_length_m);
    wkv(f, 4, "height_m", t->cushion_height_m);
    fputs("  ambient:\n", f);
    wkv(f, 4, "pressure_Pa", t->ambient.pressure_Pa);
    wkv(f, 4, "temperature_K", t->ambient.temperature_K);
    wkv(f, 4, "gravity_m_s2", t->ambient.gravity_m_s2);
    wkv(f, 4, "gamma", t->ambient.gamma);
    wkv(f, 4, "gas_constant_J_kgK", t->ambient.gas_constant_J_kgK);
    fputs("  limits:\n", f);
    wkv(f, 4, "clip_accel_g", t->limits.accel_limit_g);
    fprintf(f, "    clip: %s\n", t->limits.clip_cumulative ? "cumulative" : "continuous");
    wkv(f, 4, "clip_duration_s", t->limits.clip_duration_s);
    wkv(f, 4, "clearance_margin_m", t->limits.clearance_margin_m);
    wkv(f, 4, "stability_margin", t->limits.stability_margin);
    wkv(f, 4, "gravity_m_s2", t->limits.gravity_m_s2);
    wks(f, 4, "source", t->limits_source);
    fputs("  scene:\n", f);
    if (t->impactor.shape == CU_SHAPE_SPHERE) {
        fputs("    impactor: {shape: sphere, radius_m: ", f);
        wnum(f, t->impactor.radius_m);
    } else {
        fputs("    impactor: {shape: plate, width_m: ", f);
        wnum(f, t->impactor.width_m);
        fputs(", length_m: ", f);
        wnum(f, t->impactor.length_m);
    }
    fputs("}\n    position: {x_m: ", f);
    wnum(f, t->pos_x_m);
    fputs(", y_m: ", f);
    wnum(f, t->pos_y_m);
    fputs(", description: ", f);
    wstr(f, t->position_text);
    fputs("}\n", f);
    wkv(f, 4, "ground_slope_rad", t->ground_slope_rad);
    wkv(f, 4, "ground_friction", t->ground_friction);
    wkv(f, 4, "horizontal_velocity_m_s", t->horizontal_velocity_m_s);
    fputs("  solver:\n", f);
    fprintf(f, "    method: %s\n", cu_method_name(t->solver.method));
    wkv(f, 4, "rtol", t->solver.rtol);
    fprintf(f, "    max_steps: %ld\n", t->solver.max_steps);
    wkv(f, 4, "max_time_s", t->solver.max_time_s);
    wkv(f, 4, "max_step_s", t->solver.max_step_s);
    fprintf(f, "    max_step_auto: %s\n", tf(t->solver.max_step_auto));
    wkv(f, 4, "flow_regularisation_Pa", t->solver.flow_reg_dp_Pa);
    const cu_adapt_opts *o = &t->opts;
    fputs("  optimiser:\n", f);
    fputs("    method: \"scan + bisection of the safe interval, NLopt COBYLA min-max refinement; exchange method "
          "with grid + NLopt BOBYQA worst-case search\"\n", f);
    int nv[3];
    nlopt_version(&nv[0], &nv[1], &nv[2]);
    fprintf(f, "    nlopt_version: \"%d.%d.%d\"\n", nv[0], nv[1], nv[2]);
    fprintf(f, "    scan_points: %d\n    bisect_steps: %d\n    inner_grid: %d\n    inner_maxeval: %d\n"
               "    local_maxeval: %d\n    max_rounds: %d\n",
            o->scan_points, o->bisect_steps, o->inner_grid, o->inner_maxeval, o->local_maxeval, o->max_rounds);
    wkv(f, 4, "xtol", o->xtol);
    wkv(f, 4, "ftol", o->ftol_rel);
    wkv(f, 4, "inner_rtol", o->inner_rtol);
    wkv(f, 4, "inner_max_step_s", o->inner_max_step_s);
    wkv(f, 4, "inner_sample_s", o->inner_sample_s);
    fprintf(f, "    final_check: %s\n", tf(o->final_check));
    wkv(f, 4, "actuator_tolerance_m2", o->actuator_tol_m2);
    fputs("  domain:\n", f);
    wpair(f, 4, "mass_kg", t->mass_min_kg, t->mass_max_kg);
    wpair(f, 4, "velocity_m_s", t->vel_min_m_s, t->vel_max_m_s);
    if (t->domain_from_heights)
        wpair(f, 4, "drop_height_m", t->height_min_m, t->height_max_m);
    else
        fputs("    drop_height_m: null\n", f);
    fputs("  estimation_error: {mass_kg: ", f);
    wnum(f, t->delta_kg);
    fputs(", velocity_m_s: ", f);
    wnum(f, t->epsilon_m_s);
    fputs("}\n  lookup_rule: smallest_vent_area\n", f);
    fprintf(f, "  areas_grid: {mass: %d, velocity: %d}\n", t->n_mass_areas, t->n_vel_areas);
    fputs("  mass_edges_kg: ", f);
    wlist(f, t->mass_edges_kg, t->n_mass_areas + 1);
    fputs("\n  velocity_edges_m_s: ", f);
    wlist(f, t->vel_edges_m_s, t->n_vel_areas + 1);
    fputc('\n', f);
    const cu_adapt_passive *p = &t->passive;
    fputs("  passive:\n", f);
    wkv(f, 4, "mass_kg", p->mass_kg);
    wkv(f, 4, "velocity_m_s", p->velocity_m_s);
    wkv(f, 4, "vent_area_m2", p->opt.area_m2);
    wkv(f, 4, "opening", p->opt.opening);
    fprintf(f, "    feasible: %s\n    governing: %s\n", tf(p->opt.feasible), cu_adapt_gov_name(p->opt.governing));
    wkv(f, 4, "bound_m2", p->opt.bound_m2);
    weval(f, 4, "at_worst_case", t->opts.final_check ? &p->opt.final : &p->opt.at);
    fprintf(f, "    final_check: {safe: %s, backoffs: %d}\n", tf(p->opt.final_safe), p->opt.backoffs);
    fprintf(f, "    simulations: %ld\n", p->opt.sims);
    fprintf(f, "  simulations_total: %ld\n", t->sims_total);
    if (t->pbox)
        wpbox(f, t->pbox);
    fputs("  areas:\n", f);
    int n = t->n_mass_areas * t->n_vel_areas;
    for (int i = 0; i < n; i++) {
        const cu_adapt_area *a = &t->areas[i];
        const cu_adapt_robust_result *r = &a->r;
        fprintf(f, "    - index: [%d, %d]\n", a->k, a->l);
        wpair(f, 6, "mass_kg", a->m_lo, a->m_hi);
        wpair(f, 6, "velocity_m_s", a->v_lo, a->v_hi);
        wpair(f, 6, "box_mass_kg", a->box.m_lo, a->box.m_hi);
        wpair(f, 6, "box_velocity_m_s", a->box.v_lo, a->box.v_hi);
        wpair(f, 6, "accel_box_mass_kg", r->accel_box.m_lo, r->accel_box.m_hi);
        wpair(f, 6, "accel_box_velocity_m_s", r->accel_box.v_lo, r->accel_box.v_hi);
        wkv(f, 6, "vent_area_m2", r->area_m2);
        wkv(f, 6, "opening", r->opening);
        fprintf(f, "      feasible: %s\n      converged: %s\n      governing: %s\n", tf(r->feasible),
                tf(r->converged), cu_adapt_gov_name(r->governing));
        wkv(f, 6, "bound_m2", r->bound_m2);
        if (r->boundary_found) {
            fputs("      boundary: {fails_at_m2: ", f);
            wnum(f, r->boundary_fail_m2);
            fputs(", mass_kg: ", f);
            wnum(f, r->boundary_mass_kg);
            fputs(", velocity_m_s: ", f);
            wnum(f, r->boundary_velocity_m_s);
            fputs("}\n", f);
        } else {
            fputs("      boundary: null\n", f);
        }
        wworst(f, 6, "worst_clip_force", "value_N", "error_N", &r->force);
        wworst(f, 6, "worst_clip_accel", "value_g", "error_g", &r->accel);
        wworst(f, 6, "min_clearance", "value_m", "error_m", &r->clearance);
        wworst(f, 6, "min_stability_margin", "value", "error", &r->stability);
        fprintf(f, "      final_check: {safe: %s, backoffs: %d}\n", tf(r->final_safe), r->backoffs);
        char viol[128];
        cu_adapt_viol_text(r->violated, viol, sizeof viol);
        fprintf(f, "      violated: [%s]\n", viol);
        /* the setting as printed: vent_area_m2 is exactly this value (cu_adapt_printed_area) */
        fprintf(f, "      placard_setting: {safe: %s, opening_percent: ", tf(r->printed.ok));
        wnum(f, r->printed.percent);
        fprintf(f, ", digits: %d}\n", r->printed.digits);
        fprintf(f, "      rounds: %d\n      samples: %d\n      simulations: %ld\n", r->rounds, r->samples, r->sims);
        fputs("      grid:\n        mass_kg: ", f);
        wlist(f, r->grid_mass_kg, r->grid_n);
        fputs("\n        velocity_m_s: ", f);
        wlist(f, r->grid_velocity_m_s, r->grid_n);
        fputc('\n', f);
        wgrid(f, 8, "clip_force_N", r->grid_n, (double (*)[CU_ADAPT_GRID_MAX])r->grid_force_N);
        wgrid(f, 8, "clip_accel_g", r->grid_n, (double (*)[CU_ADAPT_GRID_MAX])r->grid_accel_g);
        wgrid(f, 8, "clearance_m", r->grid_n, (double (*)[CU_ADAPT_GRID_MAX])r->grid_clearance_m);
        if (isfinite(r->stability.mass_kg))
            wgrid(f, 8, "stability_margin", r->grid_n, (double (*)[CU_ADAPT_GRID_MAX])r->grid_stability);
        else
            fputs("        stability_margin: null\n", f);
    }
    return ferror(f) ? cu_error_set(err, CU_EIO, NULL, 0, 0, NULL, "write error (settings table)") : CU_OK;
}

cu_status cu_adapt_table_save(const char *path, const cu_adapt_table *t, cu_error *err)
{
    cu_atomic_file af;
    TRY(cu_atomic_open(&af, path, err));
    cu_status st = cu_adapt_table_write(af.fp, t, err);
    if (st) {
        cu_atomic_abort(&af);
        /* the writer knows only its stream: name the file */
        if (err && !err->file[0])
            snprintf(err->file, sizeof err->file, "%s", path);
        return st;
    }
    return cu_atomic_commit(&af, err);
}

/* ---- reader ------------------------------------------------------------------------------ */

/* A number that must be there but may be null (-> NaN). */
static cu_status rnum(const cu_ynode *map, const char *key, double *out, cu_error *err)
{
    cu_ynode n;
    TRY(cu_ymap_get(map, key, CU_OPTIONAL, &n, err));
    if (cu_ynode_kind(&n) == CU_YABSENT)
        return cu_ynode_error(map, err, "missing key '%s'", key);
    if (cu_ynode_kind(&n) == CU_YNULL) {
        *out = NAN;
        return CU_OK;
    }
    return cu_ynode_number(&n, CU_ANY, out, err);
}

static cu_status rnum_item(const cu_ynode *n, double *out, cu_error *err)
{
    if (cu_ynode_kind(n) == CU_YNULL) {
        *out = NAN;
        return CU_OK;
    }
    return cu_ynode_number(n, CU_ANY, out, err);
}

static cu_status rlist(const cu_ynode *map, const char *key, double *out, int n, cu_error *err)
{
    cu_ynode s;
    TRY(cu_ymap_get(map, key, CU_REQUIRED, &s, err));
    TRY(cu_ynode_expect(&s, CU_YSEQUENCE, err));
    if ((int)cu_yseq_size(&s) != n)
        return cu_ynode_error(&s, err, "expected %d numbers, got %d", n, (int)cu_yseq_size(&s));
    for (int i = 0; i < n; i++) {
        cu_ynode it = cu_yseq_item(&s, (size_t)i);
        TRY(rnum_item(&it, &out[i], err));
    }
    return CU_OK;
}

static cu_status rpair(const cu_ynode *map, const char *key, double *a, double *b, cu_error *err)
{
    double x[2];
    TRY(rlist(map, key, x, 2, err));
    *a = x[0];
    *b = x[1];
    return CU_OK;
}

static cu_status rstr(const cu_ynode *map, const char *key, char *buf, size_t size, cu_error *err)
{
    return cu_ymap_string(map, key, CU_REQUIRED, buf, size, err);
}

static cu_status rinteger(const cu_ynode *map, const char *key, long lo, long hi, int *out, cu_error *err)
{
    long v;
    TRY(cu_ymap_int(map, key, CU_REQUIRED, lo, hi, &v, err));
    *out = (int)v;
    return CU_OK;
}

static cu_status rmap(const cu_ynode *parent, const char *key, const char *const *keys, cu_ynode *out, cu_error *err)
{
    TRY(cu_ymap_get(parent, key, CU_REQUIRED, out, err));
    TRY(cu_ynode_expect(out, CU_YMAPPING, err));
    return cu_ymap_check_keys(out, keys, err);
}

static const char *const end_names[] = {"rest", "separated", "ground_contact", "max_time", "failed", NULL};

static cu_status rend(const cu_ynode *map, int *end, cu_error *err)
{
    int e = 0;
    TRY(cu_ymap_enum(map, "end", CU_REQUIRED, end_names, &e, err));
    /* the names of cu_end_reason_name, in enum order, then "failed" */
    *end = e == 4 ? -1 : e;
    return CU_OK;
}

static cu_status rworst(const cu_ynode *map, const char *key, const char *vkey, const char *ekey, cu_adapt_worst *w,
                        cu_error *err)
{
    cu_ynode n;
    TRY(cu_ymap_get(map, key, CU_OPTIONAL, &n, err));
    if (cu_ynode_kind(&n) == CU_YABSENT)
        return cu_ynode_error(map, err, "missing key '%s'", key);
    if (cu_ynode_kind(&n) == CU_YNULL) {
        w->value = w->error = w->mass_kg = w->velocity_m_s = NAN;
        w->end = -1;
        return CU_OK;
    }
    const char *keys[] = {vkey, ekey, "mass_kg", "velocity_m_s", "end", NULL};
    TRY(cu_ynode_expect(&n, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(&n, keys, err));
    TRY(rnum(&n, vkey, &w->value, err));
    TRY(rnum(&n, ekey, &w->error, err));
    TRY(rnum(&n, "mass_kg", &w->mass_kg, err));
    TRY(rnum(&n, "velocity_m_s", &w->velocity_m_s, err));
    return rend(&n, &w->end, err);
}

static cu_status rgrid(const cu_ynode *map, const char *key, int n, double g[][CU_ADAPT_GRID_MAX], int nullable,
                       cu_error *err)
{
    cu_ynode s;
    TRY(cu_ymap_get(map, key, CU_OPTIONAL, &s, err));
    if (cu_ynode_kind(&s) == CU_YABSENT)
        return cu_ynode_error(map, err, "missing key '%s'", key);
    if (cu_ynode_kind(&s) == CU_YNULL && nullable) {
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                g[i][j] = NAN;
        return CU_OK;
    }
    TRY(cu_ynode_expect(&s, CU_YSEQUENCE, err));
    if ((int)cu_yseq_size(&s) != n)
        return cu_ynode_error(&s, err, "expected %d rows, got %d", n, (int)cu_yseq_size(&s));
    for (int i = 0; i < n; i++) {
        cu_ynode row = cu_yseq_item(&s, (size_t)i);
        TRY(cu_ynode_expect(&row, CU_YSEQUENCE, err));
        if ((int)cu_yseq_size(&row) != n)
            return cu_ynode_error(&row, err, "expected %d numbers, got %d", n, (int)cu_yseq_size(&row));
        for (int j = 0; j < n; j++) {
            cu_ynode it = cu_yseq_item(&row, (size_t)j);
            TRY(rnum_item(&it, &g[i][j], err));
        }
    }
    return CU_OK;
}

static cu_status rgov(const cu_ynode *map, cu_adapt_gov *g, cu_error *err)
{
    char buf[64];
    TRY(rstr(map, "governing", buf, sizeof buf, err));
    if (cu_adapt_gov_from_name(buf, g)) {
        cu_ynode n = cu_ymap_find(map, "governing");
        return cu_ynode_error(&n, err, "unknown governing constraint '%s'", buf);
    }
    return CU_OK;
}

static cu_status reval(const cu_ynode *map, const char *key, cu_adapt_eval *e, cu_error *err)
{
    static const char *const keys[] = {"clip_force_N", "clip_force_error_N", "clip_accel_g", "clip_accel_error_g",
                                       "clearance_m", "clearance_error_m", "stability_margin", "ground_contact",
                                       "end", NULL};
    cu_ynode n;
    TRY(rmap(map, key, keys, &n, err));
    memset(e, 0, sizeof *e);
    TRY(rnum(&n, "clip_force_N", &e->clip_force_N, err));
    TRY(rnum(&n, "clip_force_error_N", &e->err_force_N, err));
    TRY(rnum(&n, "clip_accel_g", &e->clip_accel_g, err));
    TRY(rnum(&n, "clip_accel_error_g", &e->err_accel_g, err));
    TRY(rnum(&n, "clearance_m", &e->clearance_m, err));
    TRY(rnum(&n, "clearance_error_m", &e->err_clearance_m, err));
    TRY(rnum(&n, "stability_margin", &e->stability_margin, err));
    TRY(cu_ymap_bool(&n, "ground_contact", CU_REQUIRED, &e->ground_contact, err));
    return rend(&n, &e->end, err);
}

static cu_status rfinal(const cu_ynode *map, int *safe, int *backoffs, cu_error *err)
{
    static const char *const keys[] = {"safe", "backoffs", NULL};
    cu_ynode n;
    TRY(rmap(map, "final_check", keys, &n, err));
    TRY(cu_ymap_bool(&n, "safe", CU_REQUIRED, safe, err));
    return rinteger(&n, "backoffs", 0, 1000, backoffs, err);
}

static cu_status rviolated(const cu_ynode *map, int *bits, cu_error *err)
{
    cu_ynode l;
    TRY(cu_ymap_get(map, "violated", CU_REQUIRED, &l, err));
    TRY(cu_ynode_expect(&l, CU_YSEQUENCE, err));
    *bits = 0;
    for (size_t i = 0; i < cu_yseq_size(&l); i++) {
        cu_ynode it = cu_yseq_item(&l, i);
        const char *txt = cu_ynode_text(&it);
        int b = 0;
        while (b < CU_VIOL_COUNT && !(txt && !strcmp(txt, cu_adapt_viol_name(b))))
            b++;
        if (b == CU_VIOL_COUNT)
            return cu_ynode_error(&it, err, "unknown criterion '%s'", txt ? txt : "");
        *bits |= 1 << b;
    }
    return CU_OK;
}

static cu_status rprinted(const cu_ynode *map, cu_adapt_printed *p, cu_error *err)
{
    static const char *const keys[] = {"safe", "opening_percent", "digits", NULL};
    cu_ynode n;
    TRY(rmap(map, "placard_setting", keys, &n, err));
    TRY(cu_ymap_bool(&n, "safe", CU_REQUIRED, &p->ok, err));
    TRY(rnum(&n, "opening_percent", &p->percent, err));
    TRY(rinteger(&n, "digits", 0, CU_ADAPT_PRINT_DIGITS_MAX, &p->digits, err));
    if (!(p->percent >= 0.0 && p->percent <= 100.0)) {
        cu_ynode x = cu_ymap_find(&n, "opening_percent");
        return cu_ynode_error(&x, err, "expected an opening of 0 to 100 %%");
    }
    return CU_OK;
}

static cu_status read_area(const cu_ynode *n, const cu_adapt_table *t, cu_adapt_area *a, cu_error *err)
{
    static const char *const keys[] = {"index", "mass_kg", "velocity_m_s", "box_mass_kg", "box_velocity_m_s",
                                       "accel_box_mass_kg", "accel_box_velocity_m_s",
                                       "vent_area_m2", "opening", "feasible", "converged", "governing",
                                       "bound_m2", "boundary", "worst_clip_force", "worst_clip_accel",
                                       "min_clearance", "min_stability_margin", "final_check", "violated",
                                       "placard_setting", "rounds",
                                       "samples", "simulations", "grid", NULL};
    static const char *const bkeys[] = {"fails_at_m2", "mass_kg", "velocity_m_s", NULL};
    static const char *const gkeys[] = {"mass_kg", "velocity_m_s", "clip_force_N", "clip_accel_g", "clearance_m",
                                        "stability_margin", NULL};
    TRY(cu_ynode_expect(n, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(n, keys, err));
    cu_adapt_robust_result *r = &a->r;
    double idx[2];
    TRY(rlist(n, "index", idx, 2, err));
    a->k = (int)idx[0];
    a->l = (int)idx[1];
    if (idx[0] != a->k || idx[1] != a->l || a->k < 0 || a->k >= t->n_mass_areas || a->l < 0 || a->l >= t->n_vel_areas) {
        cu_ynode in = cu_ymap_find(n, "index");
        return cu_ynode_error(&in, err, "expected an area index [0..%d, 0..%d]", t->n_mass_areas - 1,
                              t->n_vel_areas - 1);
    }
    TRY(rpair(n, "mass_kg", &a->m_lo, &a->m_hi, err));
    TRY(rpair(n, "velocity_m_s", &a->v_lo, &a->v_hi, err));
    TRY(rpair(n, "box_mass_kg", &a->box.m_lo, &a->box.m_hi, err));
    TRY(rpair(n, "box_velocity_m_s", &a->box.v_lo, &a->box.v_hi, err));
    TRY(rpair(n, "accel_box_mass_kg", &r->accel_box.m_lo, &r->accel_box.m_hi, err));
    TRY(rpair(n, "accel_box_velocity_m_s", &r->accel_box.v_lo, &r->accel_box.v_hi, err));
    r->box = a->box;
    TRY(rnum(n, "vent_area_m2", &r->area_m2, err));
    TRY(rnum(n, "opening", &r->opening, err));
    TRY(cu_ymap_bool(n, "feasible", CU_REQUIRED, &r->feasible, err));
    TRY(cu_ymap_bool(n, "converged", CU_REQUIRED, &r->converged, err));
    TRY(rgov(n, &r->governing, err));
    TRY(rnum(n, "bound_m2", &r->bound_m2, err));
    cu_ynode b;
    TRY(cu_ymap_get(n, "boundary", CU_OPTIONAL, &b, err));
    if (cu_ynode_present(&b)) {
        TRY(cu_ynode_expect(&b, CU_YMAPPING, err));
        TRY(cu_ymap_check_keys(&b, bkeys, err));
        r->boundary_found = 1;
        TRY(rnum(&b, "fails_at_m2", &r->boundary_fail_m2, err));
        TRY(rnum(&b, "mass_kg", &r->boundary_mass_kg, err));
        TRY(rnum(&b, "velocity_m_s", &r->boundary_velocity_m_s, err));
    }
    TRY(rworst(n, "worst_clip_force", "value_N", "error_N", &r->force, err));
    TRY(rworst(n, "worst_clip_accel", "value_g", "error_g", &r->accel, err));
    TRY(rworst(n, "min_clearance", "value_m", "error_m", &r->clearance, err));
    TRY(rworst(n, "min_stability_margin", "value", "error", &r->stability, err));
    TRY(rfinal(n, &r->final_safe, &r->backoffs, err));
    TRY(rviolated(n, &r->violated, err));
    TRY(rprinted(n, &r->printed, err));
    TRY(rinteger(n, "rounds", 0, 1000, &r->rounds, err));
    TRY(rinteger(n, "samples", 0, 1000000, &r->samples, err));
    long sims;
    TRY(cu_ymap_int(n, "simulations", CU_REQUIRED, 0, 1000000000L, &sims, err));
    r->sims = sims;
    cu_ynode g;
    TRY(rmap(n, "grid", gkeys, &g, err));
    cu_ynode gm;
    TRY(cu_ymap_get(&g, "mass_kg", CU_REQUIRED, &gm, err));
    TRY(cu_ynode_expect(&gm, CU_YSEQUENCE, err));
    r->grid_n = (int)cu_yseq_size(&gm);
    if (r->grid_n < 2 || r->grid_n > CU_ADAPT_GRID_MAX)
        return cu_ynode_error(&gm, err, "expected 2 to %d grid points, got %d", CU_ADAPT_GRID_MAX, r->grid_n);
    TRY(rlist(&g, "mass_kg", r->grid_mass_kg, r->grid_n, err));
    TRY(rlist(&g, "velocity_m_s", r->grid_velocity_m_s, r->grid_n, err));
    TRY(rgrid(&g, "clip_force_N", r->grid_n, r->grid_force_N, 0, err));
    TRY(rgrid(&g, "clip_accel_g", r->grid_n, r->grid_accel_g, 0, err));
    TRY(rgrid(&g, "clearance_m", r->grid_n, r->grid_clearance_m, 0, err));
    TRY(rgrid(&g, "stability_margin", r->grid_n, r->grid_stability, 1, err));
    return CU_OK;
}

/* ---- reading the parameter box ------------------------------------------------------------ */

static int slot_of(const char *key)
{
    for (size_t i = 0; cu_uparam_key(i); i++)
        if (!strcmp(cu_uparam_key(i), key))
            return (int)i;
    return -1;
}

static int near_rel(double a, double b) { return fabs(a - b) <= 1e-12 * fmax(1.0, fmax(fabs(a), fabs(b))); }

/* One parameter as wpbox wrote it.  Everything a hand edit could make inconsistent is checked:
 * the box must follow from the distribution, the nominal lie in it. */
static cu_status rparam(const cu_ynode *it, const cu_uncert *u, cu_uparam *p, cu_error *err)
{
    static const char *const keys[] = {"key", "unit", "distribution", "relative", "a", "b", "mean", "sd", "min",
                                       "max", "min_given", "max_given", "nominal", "box", "provenance", "reason",
                                       NULL};
    static const char *const dists[] = {"uniform", "normal", "lognormal", NULL};
    static const char *const provs[] = {"measured", "calibrated", "assumed", NULL};
    memset(p, 0, sizeof *p);
    p->line = it->line;
    p->column = it->column;
    TRY(cu_ynode_expect(it, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(it, keys, err));
    TRY(rstr(it, "key", p->key, sizeof p->key, err));
    if ((p->slot = slot_of(p->key)) < 0 || strncmp(p->key, "cushion.", 8) != 0)
        return cu_ynode_error(it, err, "'%s' is not a parameter of the cushion that can be uncertain", p->key);
    TRY(rstr(it, "unit", p->unit, sizeof p->unit, err));
    int d, pv;
    TRY(cu_ymap_enum(it, "distribution", CU_REQUIRED, dists, &d, err));
    TRY(cu_ymap_enum(it, "provenance", CU_REQUIRED, provs, &pv, err));
    p->dist = (cu_dist_kind)d;
    p->prov = (cu_uprov)pv;
    TRY(cu_ymap_bool(it, "relative", CU_REQUIRED, &p->relative, err));
    TRY(cu_ymap_bool(it, "min_given", CU_REQUIRED, &p->lo_given, err));
    TRY(cu_ymap_bool(it, "max_given", CU_REQUIRED, &p->hi_given, err));
    TRY(rnum(it, "a", &p->a, err));
    TRY(rnum(it, "b", &p->b, err));
    TRY(rnum(it, "mean", &p->mean, err));
    TRY(rnum(it, "sd", &p->sd, err));
    TRY(rnum(it, "min", &p->lo, err));
    TRY(rnum(it, "max", &p->hi, err));
    TRY(rnum(it, "nominal", &p->nominal, err));
    TRY(rstr(it, "reason", p->reason, sizeof p->reason, err));
    double box[2];
    TRY(rlist(it, "box", box, 2, err));
    /* null is an open side */
    if (isnan(p->lo))
        p->lo = -INFINITY;
    if (isnan(p->hi))
        p->hi = INFINITY;
    if ((p->lo_given && !isfinite(p->lo)) || (p->hi_given && !isfinite(p->hi)) || !(p->hi > p->lo))
        return cu_ynode_error(it, err, "%s: expected min < max (a given side finite)", p->key);
    if (!isfinite(p->a) || !isfinite(p->b) || (p->dist != CU_DIST_UNIFORM && !(p->b > 0)) ||
        (p->dist == CU_DIST_UNIFORM && (p->a != p->lo || p->b != p->hi || !p->lo_given || !p->hi_given)))
        return cu_ynode_error(it, err, "%s: the distribution's parameters a, b are not those of a %s distribution",
                              p->key, dists[d]);
    if (!(p->nominal >= p->lo && p->nominal <= p->hi))
        return cu_ynode_error(it, err, "%s: the nominal value %.9g is outside [%.9g, %.9g]", p->key, p->nominal, p->lo,
                              p->hi);
    /* the box as the program computes it from the distribution, not as the file says */
    cu_uncert one = *u;
    one.n = 1;
    one.p[0] = *p;
    double lo, hi;
    cu_uparam_box(&one, 0, &lo, &hi);
    if (!near_rel(lo, box[0]) || !near_rel(hi, box[1]))
        return cu_ynode_error(it, err, "%s: the box [%.9g, %.9g] does not follow from the distribution ([%.9g, %.9g])",
                              p->key, box[0], box[1], lo, hi);
    return CU_OK;
}

static cu_status rpbox(const cu_ynode *n, const char *path, int n_areas, cu_adapt_pbox *b, cu_error *err)
{
    static const char *const keys[] = {"robust", "parameters", "correlation", "model", "grid_points", "points", NULL};
    static const char *const rkeys[] = {"levels", "local_evaluations", "tail", NULL};
    static const char *const mkeys[] = {"file", "sha256", "fitted", NULL};
    static const char *const fkeys[] = {"parameter", "value", NULL};
    cu_uncert *u = &b->u;
    cu_uncert_defaults(u);
    snprintf(u->path, sizeof u->path, "%s", path);
    u->line = n->line;
    u->column = n->column;
    TRY(cu_ynode_expect(n, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(n, keys, err));
    cu_ynode r, m, ps, c;
    TRY(rmap(n, "robust", rkeys, &r, err));
    long lv, le;
    TRY(cu_ymap_int(&r, "levels", CU_REQUIRED, 2, CU_ADAPT_UNC_MAX_POINTS - 1, &lv, err));
    TRY(cu_ymap_int(&r, "local_evaluations", CU_REQUIRED, 0, 100000, &le, err));
    u->robust_levels = (int)lv;
    u->robust_local_evals = (int)le;
    TRY(rnum(&r, "tail", &u->robust_tail, err));
    if (!(u->robust_tail > 0 && u->robust_tail < 0.5))
        return cu_ynode_error(&r, err, "expected a tail in (0, 0.5), got %g", u->robust_tail);
    TRY(cu_ymap_get(n, "parameters", CU_REQUIRED, &ps, err));
    TRY(cu_ynode_expect(&ps, CU_YSEQUENCE, err));
    size_t np = cu_yseq_size(&ps);
    if (np < 1 || np > CU_UNC_MAX_PARAMS)
        return cu_ynode_error(&ps, err, "expected 1 to %d parameters, got %zu", CU_UNC_MAX_PARAMS, np);
    for (size_t i = 0; i < np; i++) {
        cu_ynode it = cu_yseq_item(&ps, i);
        TRY(rparam(&it, u, &u->p[i], err));
        for (size_t j = 0; j < i; j++)
            if (u->p[j].slot == u->p[i].slot)
                return cu_ynode_error(&it, err, "'%s' is listed twice", u->p[i].key);
        u->n = (int)i + 1;
    }
    TRY(cu_ymap_get(n, "correlation", CU_REQUIRED, &c, err));
    TRY(cu_ynode_expect(&c, CU_YSEQUENCE, err));
    if ((int)cu_yseq_size(&c) != u->n)
        return cu_ynode_error(&c, err, "expected a %d x %d correlation matrix", u->n, u->n);
    for (int i = 0; i < u->n; i++) {
        cu_ynode row = cu_yseq_item(&c, (size_t)i);
        TRY(cu_ynode_expect(&row, CU_YSEQUENCE, err));
        if ((int)cu_yseq_size(&row) != u->n)
            return cu_ynode_error(&row, err, "expected %d numbers, got %d", u->n, (int)cu_yseq_size(&row));
        for (int j = 0; j < u->n; j++) {
            cu_ynode x = cu_yseq_item(&row, (size_t)j);
            TRY(cu_ynode_number(&x, CU_ANY, &u->corr[i][j], err));
        }
    }
    for (int i = 0; i < u->n; i++)
        for (int j = 0; j < u->n; j++) {
            double rho = u->corr[i][j];
            if (i == j ? rho != 1.0 : !(fabs(rho) < 1.0) || rho != u->corr[j][i])
                return cu_ynode_error(&c, err, "not a correlation matrix at [%d, %d]", i + 1, j + 1);
            if (i != j && rho != 0.0)
                u->correlated = 1;
        }
    TRY(cu_uncert_finish(u, err));
    TRY(cu_ymap_get(n, "model", CU_OPTIONAL, &m, err));
    if (cu_ynode_kind(&m) == CU_YMAPPING) {
        TRY(cu_ymap_check_keys(&m, mkeys, err));
        TRY(rstr(&m, "file", b->model_path, sizeof b->model_path, err));
        TRY(rstr(&m, "sha256", b->model_sha256, sizeof b->model_sha256, err));
        cu_ynode fl;
        TRY(cu_ymap_get(&m, "fitted", CU_REQUIRED, &fl, err));
        TRY(cu_ynode_expect(&fl, CU_YSEQUENCE, err));
        if (cu_yseq_size(&fl) < 1 || cu_yseq_size(&fl) > CU_CAL_NPARAM)
            return cu_ynode_error(&fl, err, "expected 1 to %d fitted parameters", CU_CAL_NPARAM);
        for (size_t j = 0; j < cu_yseq_size(&fl); j++) {
            cu_ynode it = cu_yseq_item(&fl, j);
            TRY(cu_ynode_expect(&it, CU_YMAPPING, err));
            TRY(cu_ymap_check_keys(&it, fkeys, err));
            char name[64];
            TRY(rstr(&it, "parameter", name, sizeof name, err));
            int k = -1;
            for (int q = 0; q < CU_CAL_NPARAM; q++)
                if (!strcmp(name, cu_cal_param_name((cu_cal_param)q)))
                    k = q;
            if (k < 0)
                return cu_ynode_error(&it, err, "unknown fitted parameter '%s'", name);
            b->model_param[j] = (cu_cal_param)k;
            TRY(rnum(&it, "value", &b->model_value[j], err));
            if (!isfinite(b->model_value[j]) || !(b->model_value[j] > 0))
                return cu_ynode_error(&it, err, "expected a positive fitted value");
            b->model_n = (int)j + 1;
        }
    } else if (cu_ynode_kind(&m) != CU_YNULL && cu_ynode_kind(&m) != CU_YABSENT) {
        return cu_ynode_error(&m, err, "expected the calibrated model (file, sha256, fitted) or null");
    }
    long ng;
    int max_points = CU_ADAPT_UNC_MAX_POINTS + n_areas * CU_ADAPT_UNC_MAX_EXTRA;
    TRY(cu_ymap_int(n, "grid_points", CU_REQUIRED, 1, max_points, &ng, err));
    b->n_grid_points = (int)ng;
    cu_ynode pl;
    TRY(cu_ymap_get(n, "points", CU_REQUIRED, &pl, err));
    TRY(cu_ynode_expect(&pl, CU_YSEQUENCE, err));
    int npts = (int)cu_yseq_size(&pl);
    if (npts < b->n_grid_points || npts > max_points)
        return cu_ynode_error(&pl, err, "expected %d to %d parameter points, got %d", b->n_grid_points, max_points,
                              npts);
    b->points = calloc((size_t)npts * (size_t)u->n, sizeof *b->points);
    if (!b->points)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (parameter points)");
    b->n_points = npts;
    for (int k = 0; k < npts; k++) {
        cu_ynode it = cu_yseq_item(&pl, (size_t)k);
        double *x = b->points + (size_t)k * (size_t)u->n;
        TRY(cu_ynode_expect(&it, CU_YSEQUENCE, err));
        if ((int)cu_yseq_size(&it) != u->n)
            return cu_ynode_error(&it, err, "expected %d numbers, got %d", u->n, (int)cu_yseq_size(&it));
        for (int i = 0; i < u->n; i++) {
            cu_ynode xi = cu_yseq_item(&it, (size_t)i);
            TRY(cu_ynode_number(&xi, CU_ANY, &x[i], err));
            double lo, hi;
            cu_uparam_box(u, i, &lo, &hi);
            /* the nominal point may lie outside the robust box of an open distribution: its support */
            if (!(x[i] >= fmin(lo, u->p[i].nominal) - 1e-12 * fabs(lo) &&
                  x[i] <= fmax(hi, u->p[i].nominal) + 1e-12 * fabs(hi)))
                return cu_ynode_error(&xi, err, "%s = %.9g is outside the box [%.9g, %.9g]", u->p[i].key, x[i], lo,
                                      hi);
        }
    }
    return CU_OK;
}

static cu_status read_table(const cu_ydoc *doc, const char *path, cu_adapt_table *t, cu_error *err)
{
    static const char *const root_keys[] = {"adaptation_table", NULL};
    static const char *const keys[] = {"format", "name", "program", "provenance", "cushion", "ambient", "limits",
                                       "scene", "solver", "optimiser", "domain", "estimation_error",
                                       "lookup_rule", "areas_grid", "mass_edges_kg", "velocity_edges_m_s",
                                       "passive", "simulations_total", "parameter_uncertainty", "areas", NULL};
    static const char *const prog_keys[] = {"name", "version", NULL};
    static const char *const prov_keys[] = {"case", "cushion", "standard", NULL};
    static const char *const file_keys[] = {"file", "sha256", NULL};
    static const char *const cfile_keys[] = {"name", "file", "sha256", NULL};
    static const char *const sfile_keys[] = {"name", "edition", "file", "sha256", NULL};
    static const char *const cush_keys[] = {"vent_area_min_m2", "vent_area_max_m2", "width_m", "length_m", "height_m",
                                            NULL};
    static const char *const amb_keys[] = {"pressure_Pa", "temperature_K", "gravity_m_s2", "gamma",
                                           "gas_constant_J_kgK", NULL};
    static const char *const lim_keys[] = {"clip_accel_g", "clip", "clip_duration_s", "clearance_margin_m",
                                           "stability_margin", "gravity_m_s2", "source", NULL};
    static const char *const scene_keys[] = {"impactor", "position", "ground_slope_rad", "ground_friction",
                                             "horizontal_velocity_m_s", NULL};
    static const char *const imp_keys[] = {"shape", "radius_m", "width_m", "length_m", NULL};
    static const char *const pos_keys[] = {"x_m", "y_m", "description", NULL};
    static const char *const solv_keys[] = {"method", "rtol", "max_steps", "max_time_s", "max_step_s",
                                            "max_step_auto", "flow_regularisation_Pa", NULL};
    static const char *const opt_keys[] = {"method", "nlopt_version", "scan_points", "bisect_steps", "inner_grid",
                                           "inner_maxeval", "local_maxeval", "max_rounds", "xtol", "ftol",
                                           "inner_rtol", "inner_max_step_s", "inner_sample_s", "final_check",
                                           "actuator_tolerance_m2", NULL};
    static const char *const dom_keys[] = {"mass_kg", "velocity_m_s", "drop_height_m", NULL};
    static const char *const err_keys[] = {"mass_kg", "velocity_m_s", NULL};
    static const char *const ag_keys[] = {"mass", "velocity", NULL};
    static const char *const pas_keys[] = {"mass_kg", "velocity_m_s", "vent_area_m2", "opening", "feasible",
                                           "governing", "bound_m2", "at_worst_case", "final_check", "simulations",
                                           NULL};
    static const char *const clips[] = {"continuous", "cumulative", NULL};
    static const char *const shapes[] = {"sphere", "plate", NULL};
    static const char *const rules[] = {"smallest_vent_area", NULL};

    cu_ynode root = cu_yaml_root(doc), a, n, m;
    TRY(cu_ynode_expect(&root, CU_YMAPPING, err));
    TRY(cu_ymap_check_keys(&root, root_keys, err));
    TRY(rmap(&root, "adaptation_table", keys, &a, err));
    TRY(rinteger(&a, "format", CU_ADAPT_TABLE_FORMAT, CU_ADAPT_TABLE_FORMAT, &t->format, err));
    TRY(rstr(&a, "name", t->name, sizeof t->name, err));
    TRY(rmap(&a, "program", prog_keys, &n, err));
    TRY(rstr(&n, "version", t->program_version, sizeof t->program_version, err));
    TRY(rmap(&a, "provenance", prov_keys, &n, err));
    TRY(rmap(&n, "case", file_keys, &m, err));
    TRY(rstr(&m, "file", t->case_path, sizeof t->case_path, err));
    TRY(rstr(&m, "sha256", t->case_sha256, sizeof t->case_sha256, err));
    TRY(rmap(&n, "cushion", cfile_keys, &m, err));
    TRY(rstr(&m, "name", t->cushion_name, sizeof t->cushion_name, err));
    TRY(rstr(&m, "file", t->cushion_path, sizeof t->cushion_path, err));
    TRY(rstr(&m, "sha256", t->cushion_sha256, sizeof t->cushion_sha256, err));
    TRY(cu_ymap_get(&n, "standard", CU_OPTIONAL, &m, err));
    if (cu_ynode_present(&m)) {
        TRY(cu_ynode_expect(&m, CU_YMAPPING, err));
        TRY(cu_ymap_check_keys(&m, sfile_keys, err));
        TRY(rstr(&m, "name", t->standard_name, sizeof t->standard_name, err));
        TRY(rstr(&m, "edition", t->standard_edition, sizeof t->standard_edition, err));
        TRY(rstr(&m, "file", t->standard_path, sizeof t->standard_path, err));
        TRY(rstr(&m, "sha256", t->standard_sha256, sizeof t->standard_sha256, err));
    }
    TRY(rmap(&a, "cushion", cush_keys, &n, err));
    TRY(rnum(&n, "vent_area_min_m2", &t->vent_area_min_m2, err));
    TRY(rnum(&n, "vent_area_max_m2", &t->vent_area_max_m2, err));
    TRY(rnum(&n, "width_m", &t->cushion_width_m, err));
    TRY(rnum(&n, "length_m", &t->cushion_length_m, err));
    TRY(rnum(&n, "height_m", &t->cushion_height_m, err));
    TRY(rmap(&a, "ambient", amb_keys, &n, err));
    TRY(rnum(&n, "pressure_Pa", &t->ambient.pressure_Pa, err));
    TRY(rnum(&n, "temperature_K", &t->ambient.temperature_K, err));
    TRY(rnum(&n, "gravity_m_s2", &t->ambient.gravity_m_s2, err));
    TRY(rnum(&n, "gamma", &t->ambient.gamma, err));
    TRY(rnum(&n, "gas_constant_J_kgK", &t->ambient.gas_constant_J_kgK, err));
    TRY(rmap(&a, "limits", lim_keys, &n, err));
    TRY(rnum(&n, "clip_accel_g", &t->limits.accel_limit_g, err));
    if (isnan(t->limits.accel_limit_g))
        t->limits.accel_limit_g = INFINITY;
    int clip = 0;
    TRY(cu_ymap_enum(&n, "clip", CU_REQUIRED, clips, &clip, err));
    t->limits.clip_cumulative = clip;
    TRY(rnum(&n, "clip_duration_s", &t->limits.clip_duration_s, err));
    TRY(rnum(&n, "clearance_margin_m", &t->limits.clearance_margin_m, err));
    TRY(rnum(&n, "stability_margin", &t->limits.stability_margin, err));
    TRY(rnum(&n, "gravity_m_s2", &t->limits.gravity_m_s2, err));
    TRY(rstr(&n, "source", t->limits_source, sizeof t->limits_source, err));
    TRY(rmap(&a, "scene", scene_keys, &n, err));
    TRY(rmap(&n, "impactor", imp_keys, &m, err));
    int shape = 0;
    TRY(cu_ymap_enum(&m, "shape", CU_REQUIRED, shapes, &shape, err));
    t->impactor.shape = shape ? CU_SHAPE_PLATE : CU_SHAPE_SPHERE;
    if (shape) {
        TRY(rnum(&m, "width_m", &t->impactor.width_m, err));
        TRY(rnum(&m, "length_m", &t->impactor.length_m, err));
    } else {
        TRY(rnum(&m, "radius_m", &t->impactor.radius_m, err));
    }
    TRY(rmap(&n, "position", pos_keys, &m, err));
    TRY(rnum(&m, "x_m", &t->pos_x_m, err));
    TRY(rnum(&m, "y_m", &t->pos_y_m, err));
    TRY(rstr(&m, "description", t->position_text, sizeof t->position_text, err));
    TRY(rnum(&n, "ground_slope_rad", &t->ground_slope_rad, err));
    TRY(rnum(&n, "ground_friction", &t->ground_friction, err));
    TRY(rnum(&n, "horizontal_velocity_m_s", &t->horizontal_velocity_m_s, err));
    TRY(rmap(&a, "solver", solv_keys, &n, err));
    char meth[32];
    TRY(rstr(&n, "method", meth, sizeof meth, err));
    if (cu_method_from_name(meth, &t->solver.method)) {
        cu_ynode mn = cu_ymap_find(&n, "method");
        return cu_ynode_error(&mn, err, "unknown solver method '%s'", meth);
    }
    TRY(rnum(&n, "rtol", &t->solver.rtol, err));
    TRY(cu_ymap_int(&n, "max_steps", CU_REQUIRED, 1, 1000000000L, &t->solver.max_steps, err));
    TRY(rnum(&n, "max_time_s", &t->solver.max_time_s, err));
    TRY(rnum(&n, "max_step_s", &t->solver.max_step_s, err));
    /* whether the cap widens at a loose tolerance (solver.h); a table written before the widening
     * does not say, and its runs had the cap unwidened */
    t->solver.max_step_auto = 0;
    TRY(cu_ymap_bool(&n, "max_step_auto", CU_OPTIONAL, &t->solver.max_step_auto, err));
    TRY(rnum(&n, "flow_regularisation_Pa", &t->solver.flow_reg_dp_Pa, err));
    TRY(rmap(&a, "optimiser", opt_keys, &n, err));
    cu_adapt_opts *o = &t->opts;
    TRY(rinteger(&n, "scan_points", 3, 129, &o->scan_points, err));
    TRY(rinteger(&n, "bisect_steps", 0, 40, &o->bisect_steps, err));
    TRY(rinteger(&n, "inner_grid", 2, CU_ADAPT_GRID_MAX, &o->inner_grid, err));
    TRY(rinteger(&n, "inner_maxeval", 0, 1000, &o->inner_maxeval, err));
    TRY(rinteger(&n, "local_maxeval", 0, 1000, &o->local_maxeval, err));
    TRY(rinteger(&n, "max_rounds", 1, 50, &o->max_rounds, err));
    TRY(rnum(&n, "xtol", &o->xtol, err));
    TRY(rnum(&n, "ftol", &o->ftol_rel, err));
    TRY(rnum(&n, "inner_rtol", &o->inner_rtol, err));
    TRY(rnum(&n, "inner_max_step_s", &o->inner_max_step_s, err));
    TRY(rnum(&n, "inner_sample_s", &o->inner_sample_s, err));
    TRY(cu_ymap_bool(&n, "final_check", CU_REQUIRED, &o->final_check, err));
    TRY(rnum(&n, "actuator_tolerance_m2", &o->actuator_tol_m2, err));
    TRY(rmap(&a, "domain", dom_keys, &n, err));
    TRY(rpair(&n, "mass_kg", &t->mass_min_kg, &t->mass_max_kg, err));
    TRY(rpair(&n, "velocity_m_s", &t->vel_min_m_s, &t->vel_max_m_s, err));
    TRY(cu_ymap_get(&n, "drop_height_m", CU_OPTIONAL, &m, err));
    t->domain_from_heights = cu_ynode_present(&m);
    t->height_min_m = t->height_max_m = NAN;
    if (t->domain_from_heights)
        TRY(rpair(&n, "drop_height_m", &t->height_min_m, &t->height_max_m, err));
    if (!(t->mass_max_kg > t->mass_min_kg && t->mass_min_kg > 0) || !(t->vel_max_m_s > t->vel_min_m_s && t->vel_min_m_s > 0))
        return cu_ynode_error(&n, err, "expected a domain with 0 < min < max for mass and velocity");
    TRY(rmap(&a, "estimation_error", err_keys, &n, err));
    TRY(rnum(&n, "mass_kg", &t->delta_kg, err));
    TRY(rnum(&n, "velocity_m_s", &t->epsilon_m_s, err));
    int rule = 0;
    TRY(cu_ymap_enum(&a, "lookup_rule", CU_REQUIRED, rules, &rule, err));
    TRY(rmap(&a, "areas_grid", ag_keys, &n, err));
    TRY(rinteger(&n, "mass", 1, CU_ADAPT_MAX_AREAS, &t->n_mass_areas, err));
    TRY(rinteger(&n, "velocity", 1, CU_ADAPT_MAX_AREAS, &t->n_vel_areas, err));
    TRY(rlist(&a, "mass_edges_kg", t->mass_edges_kg, t->n_mass_areas + 1, err));
    TRY(rlist(&a, "velocity_edges_m_s", t->vel_edges_m_s, t->n_vel_areas + 1, err));
    TRY(rmap(&a, "passive", pas_keys, &n, err));
    cu_adapt_passive *p = &t->passive;
    TRY(rnum(&n, "mass_kg", &p->mass_kg, err));
    TRY(rnum(&n, "velocity_m_s", &p->velocity_m_s, err));
    TRY(rnum(&n, "vent_area_m2", &p->opt.area_m2, err));
    TRY(rnum(&n, "opening", &p->opt.opening, err));
    TRY(cu_ymap_bool(&n, "feasible", CU_REQUIRED, &p->opt.feasible, err));
    TRY(rgov(&n, &p->opt.governing, err));
    TRY(rnum(&n, "bound_m2", &p->opt.bound_m2, err));
    TRY(reval(&n, "at_worst_case", &p->opt.final, err));
    TRY(rfinal(&n, &p->opt.final_safe, &p->opt.backoffs, err));
    long sims;
    TRY(cu_ymap_int(&n, "simulations", CU_REQUIRED, 0, 1000000000L, &sims, err));
    p->opt.sims = sims;
    TRY(cu_ymap_int(&a, "simulations_total", CU_REQUIRED, 0, 1000000000000L, &t->sims_total, err));
    cu_ynode ar;
    TRY(cu_ymap_get(&a, "areas", CU_REQUIRED, &ar, err));
    TRY(cu_ynode_expect(&ar, CU_YSEQUENCE, err));
    int na = t->n_mass_areas * t->n_vel_areas;
    if ((int)cu_yseq_size(&ar) != na)
        return cu_ynode_error(&ar, err, "expected %d areas (%d x %d), got %d", na, t->n_mass_areas, t->n_vel_areas,
                              (int)cu_yseq_size(&ar));
    t->areas = calloc((size_t)na, sizeof *t->areas);
    if (!t->areas)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (adaptation areas)");
    unsigned char *seen = calloc((size_t)na, 1);
    if (!seen)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    cu_status st = CU_OK;
    for (int i = 0; i < na && !st; i++) {
        cu_ynode it = cu_yseq_item(&ar, (size_t)i);
        cu_adapt_area tmp;
        memset(&tmp, 0, sizeof tmp);
        st = read_area(&it, t, &tmp, err);
        if (st)
            break;
        int ix = tmp.k * t->n_vel_areas + tmp.l;
        if (seen[ix]) {
            cu_ynode in = cu_ymap_find(&it, "index");
            st = cu_ynode_error(&in, err, "area [%d, %d] appears twice", tmp.k, tmp.l);
            break;
        }
        seen[ix] = 1;
        t->areas[ix] = tmp;
    }
    free(seen);
    cu_ynode pu;
    if (!st)
        st = cu_ymap_get(&a, "parameter_uncertainty", CU_OPTIONAL, &pu, err);
    if (!st && cu_ynode_present(&pu)) {
        if (!(t->pbox = calloc(1, sizeof *t->pbox)))
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (parameter box)");
        st = rpbox(&pu, path, na, t->pbox, err);
    }
    return st;
}

cu_status cu_adapt_table_read(const char *path, cu_adapt_table *t, cu_error *err)
{
    memset(t, 0, sizeof *t);
    cu_ydoc *doc = NULL;
    TRY(cu_yaml_load(path, NULL, &doc, err));
    cu_status st = read_table(doc, path, t, err);
    cu_yaml_free(doc);
    if (st)
        cu_adapt_table_free(t);
    return st;
}

/* ---- lookup ------------------------------------------------------------------------------ */

double cu_adapt_table_min_area(const cu_adapt_table *t)
{
    double a = INFINITY;
    int n = t->n_mass_areas * t->n_vel_areas;
    for (int i = 0; i < n; i++)
        if (t->areas[i].r.area_m2 < a)
            a = t->areas[i].r.area_m2;
    return a;
}

static int in_box(const cu_adapt_box *b, double m, double v)
{
    return m >= b->m_lo && m <= b->m_hi && v >= b->v_lo && v <= b->v_hi;
}

/* Bilinear interpolation in an area's grid (clamped to it). */
static double interp(const cu_adapt_robust_result *r, double g[][CU_ADAPT_GRID_MAX], double m, double v)
{
    int n = r->grid_n;
    const double *gm = r->grid_mass_kg, *gv = r->grid_velocity_m_s;
    m = fmin(fmax(m, gm[0]), gm[n - 1]);
    v = fmin(fmax(v, gv[0]), gv[n - 1]);
    int i = 0, j = 0;
    while (i < n - 2 && m > gm[i + 1])
        i++;
    while (j < n - 2 && v > gv[j + 1])
        j++;
    double dm = gm[i + 1] - gm[i], dv = gv[j + 1] - gv[j];
    double s = dm > 0 ? (m - gm[i]) / dm : 0.0, u = dv > 0 ? (v - gv[j]) / dv : 0.0;
    return (1 - s) * (1 - u) * g[i][j] + s * (1 - u) * g[i + 1][j] + (1 - s) * u * g[i][j + 1] + s * u * g[i + 1][j + 1];
}

/* A bound from a worst case with its error bar (up: the bad side is larger).  No bar (NaN: a
 * loop-tolerance table) adds nothing; an infinite one (the check run failed) bounds nothing,
 * and the bound is infinite on the bad side rather than the bare figure. */
static double bound_of(const cu_adapt_worst *w, int up)
{
    double e = isnan(w->error) ? 0.0 : fabs(w->error);
    return up ? w->value + e : w->value - e;
}

int cu_adapt_table_lookup(const cu_adapt_table *t, double m, double v, cu_adapt_lookup_result *r)
{
    memset(r, 0, sizeof *r);
    r->core = r->chosen = -1;
    r->fallback_area_m2 = cu_adapt_table_min_area(t);
    r->area_m2 = r->opening = r->force_N = r->accel_g = r->clearance_m = r->stability = NAN;
    r->worst_force_N = r->worst_accel_g = r->worst_clearance_m = r->worst_stability = NAN;
    if (!(m >= t->mass_min_kg && m <= t->mass_max_kg && v >= t->vel_min_m_s && v <= t->vel_max_m_s))
        return -1;
    r->in_domain = 1;
    int n = t->n_mass_areas * t->n_vel_areas;
    for (int i = 0; i < n; i++) {
        const cu_adapt_area *a = &t->areas[i];
        if (r->core < 0 && m >= a->m_lo && m <= a->m_hi && v >= a->v_lo && v <= a->v_hi)
            r->core = i;
        if (!in_box(&a->box, m, v))
            continue;
        if (r->n_in < CU_ADAPT_LOOKUP_MAX)
            r->in[r->n_in] = i;
        r->n_in++;
        /* Eq. 4: the smallest vent area among the enlarged areas holding the estimate */
        if (r->chosen < 0 || a->r.area_m2 < t->areas[r->chosen].r.area_m2)
            r->chosen = i;
    }
    if (r->chosen < 0)
        return -1; /* cannot happen when the cores tile the domain */
    const cu_adapt_robust_result *c = &t->areas[r->chosen].r;
    r->area_m2 = c->area_m2;
    r->opening = c->opening;
    double (*gf)[CU_ADAPT_GRID_MAX] = (double (*)[CU_ADAPT_GRID_MAX])c->grid_force_N;
    double (*ga)[CU_ADAPT_GRID_MAX] = (double (*)[CU_ADAPT_GRID_MAX])c->grid_accel_g;
    double (*gc)[CU_ADAPT_GRID_MAX] = (double (*)[CU_ADAPT_GRID_MAX])c->grid_clearance_m;
    double (*gs)[CU_ADAPT_GRID_MAX] = (double (*)[CU_ADAPT_GRID_MAX])c->grid_stability;
    r->force_N = interp(c, gf, m, v);
    r->accel_g = interp(c, ga, m, v);
    r->clearance_m = interp(c, gc, m, v);
    r->stability = interp(c, gs, m, v);
    const cu_adapt_box *b = &c->box;
    double m0 = m - t->delta_kg, m1 = m + t->delta_kg, v0 = v - t->epsilon_m_s, v1 = v + t->epsilon_m_s;
    r->error_box_inside = m0 >= b->m_lo && m1 <= b->m_hi && v0 >= b->v_lo && v1 <= b->v_hi;
    /* The worst case within the estimation error is a bound, not an interpolation: the chosen
     * area's worst case over its whole box (found by the exchange method, re-run at the scene's
     * settings) plus its error bar.  An interpolant between grid nodes can sit on either side of
     * the truth; the box's worst case cannot be beaten inside the box without `verify` failing
     * the table's claims. */
    r->worst_force_N = bound_of(&c->force, 1);
    r->worst_accel_g = bound_of(&c->accel, 1);
    r->worst_clearance_m = bound_of(&c->clearance, 0);
    r->worst_stability = bound_of(&c->stability, 0);
    /* Safe to act on: the chosen area's printed setting passed its checks, and every area whose
     * box holds the estimate (among them the one whose core does) has a safe setting. */
    r->printed = c->printed;
    r->safe = c->printed.ok && c->feasible;
    for (int i = 0; i < n; i++)
        if (in_box(&t->areas[i].box, m, v) && !(t->areas[i].r.feasible && t->areas[i].r.printed.ok))
            r->safe = 0;
    return 0;
}

/* ---- the vent policy of a certification case ---------------------------------------------- */

static cu_status policy_area(void *ctx, const cu_vent_query *q, double *area_m2, cu_error *err)
{
    (void)err;
    const cu_adapt_table *t = ctx;
    cu_adapt_lookup_result r;
    *area_m2 = cu_adapt_table_lookup(t, q->mass_kg, q->impact_velocity_m_s, &r) == 0 ? r.area_m2 : r.fallback_area_m2;
    return CU_OK;
}

static void policy_release(void *ctx)
{
    cu_adapt_table *t = ctx;
    if (t)
        cu_adapt_table_free(t);
    free(t);
}

cu_status cu_adapt_table_vent_loader(const char *path, const cu_ynode *ref, const cu_cushion *cushion,
                                     const cu_ambient *ambient, cu_vent_policy *policy, cu_error *err)
{
    (void)ambient;
    FILE *f = fopen(path, "rb");
    if (!f)
        return cu_ynode_error(ref, err, "cannot read the settings table '%s'", path);
    fclose(f);
    cu_adapt_table *t = malloc(sizeof *t);
    if (!t)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (settings table)");
    cu_status st = cu_adapt_table_read(path, t, err);
    if (st) {
        free(t);
        return st;
    }
    char msg[256];
    if (cu_adapt_table_cushion_matches(t, cushion, msg, sizeof msg)) {
        policy_release(t);
        return cu_ynode_error(ref, err, "settings table '%s' is not for this cushion: %s", path, msg);
    }
    policy->area_for = policy_area;
    policy->release = policy_release;
    policy->ctx = t;
    snprintf(policy->description, sizeof policy->description,
             "adaptive: table %.80s (%dx%d areas, Eq. 4 on mass and speed; outside its domain the "
             "smallest vent, %.4g m^2)",
             path, t->n_mass_areas % 100, t->n_vel_areas % 100, cu_adapt_table_min_area(t));
    return CU_OK;
}
