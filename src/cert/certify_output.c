/* certify_output.c -- tables, JSON and CSV of a certification (keys: docs/certify.md). */
#include "certify_output.h"
#include "uncert_run.h"

#include <math.h>
#include <string.h>

#include "certify_series.h"
#include "fsutil.h"
#include "json.h"
#include "sim_output.h"
#include "version.h"

#define RESULTS_FORMAT "cushion-certify-results"
#define RESULTS_FORMAT_VERSION 1
#define TIMING_FORMAT "cushion-certify-timing"

/* ---- inputs ----------------------------------------------------------------------------- */

static cu_status add_input(cu_cert_inputs *out, const char *role, const char *path, cu_error *err)
{
    if (!path || !path[0] || out->n >= CU_CERT_MAX_INPUTS)
        return CU_OK;
    cu_cert_input *in = &out->in[out->n];
    snprintf(in->role, sizeof in->role, "%s", role);
    snprintf(in->path, sizeof in->path, "%s", path);
    cu_status st = cu_sha256_file(path, in->sha256, err);
    if (st)
        return st;
    out->n++;
    return CU_OK;
}

cu_status cu_cert_hash_inputs(const cu_case *cs, cu_cert_inputs *out, cu_error *err)
{
    memset(out, 0, sizeof *out);
    cu_status st = add_input(out, "case", cs->path, err);
    if (!st)
        st = add_input(out, "standard", cs->standard_path, err);
    if (!st)
        st = add_input(out, "cushion", cs->cushion_path, err);
    if (!st && cs->vents.kind == CU_VENTS_TABLE)
        st = add_input(out, "vent_table", cs->vents.path, err);
    if (!st && cs->model_path[0])
        st = add_input(out, "calibrated_model", cs->model_path, err);
    return st;
}

/* ---- JSON helpers ----------------------------------------------------------------------- */

static void kv_prov(cu_json *j, const cu_provenance *p)
{
    cu_json_kv_string(j, "source", p->source);
    cu_json_kv_string(j, "status", cu_prov_status_name(p->status));
    if (p->by[0])
        cu_json_kv_string(j, "by", p->by);
}

static void kv_value(cu_json *j, const char *key, const cu_std_value *v)
{
    cu_json_key(j, key);
    cu_json_begin_object(j);
    cu_json_kv_real(j, "value", v->value);
    kv_prov(j, &v->prov);
    cu_json_end_object(j);
}

static void num_array(cu_json *j, const char *key, const double *v, size_t n)
{
    cu_json_key(j, key);
    cu_json_begin_array(j);
    for (size_t i = 0; i < n; i++)
        cu_json_number(j, v[i]);
    cu_json_end_array(j);
}

static const char *drop_kind_name(cu_drop_kind k)
{
    return k == CU_DROP_HEIGHT ? "height" : k == CU_DROP_HEIGHT_ABOVE_TOP ? "height_above_top" : "impact_velocity";
}

static const char *limit_kind_name(cu_limit_kind k)
{
    switch (k) {
    case CU_LIM_CLIP: return "clip";
    case CU_LIM_ENVELOPE: return "envelope";
    case CU_LIM_HIC15: return "hic15";
    case CU_LIM_HIC36: return "hic36";
    case CU_LIM_CLEARANCE: return "clearance";
    case CU_LIM_STABILITY: return "stability";
    }
    return "unknown";
}

/* A readable name of a limit ("continuous 3 ms clip, chest limit"). */
static void limit_title(const cu_standard *s, const cu_std_limit *l, char *buf, size_t size)
{
    switch (l->kind) {
    case CU_LIM_CLIP:
        snprintf(buf, size, "%s %.3g ms clip acceleration, %s limit", cu_clip_kind_name(s->clip_kind),
                 s->clip_duration.value * 1e3, s->region_name[l->region]);
        break;
    case CU_LIM_ENVELOPE:
        snprintf(buf, size, "envelope: %s", s->curves[l->curve].curve.name);
        break;
    case CU_LIM_HIC15: snprintf(buf, size, "HIC15"); break;
    case CU_LIM_HIC36: snprintf(buf, size, "HIC36"); break;
    case CU_LIM_CLEARANCE: snprintf(buf, size, "minimum clearance to the ground"); break;
    case CU_LIM_STABILITY: snprintf(buf, size, "minimum stability margin (tip-over)"); break;
    }
}

/* ---- results.json ----------------------------------------------------------------------- */

static void json_standard(cu_json *j, const cu_standard *s)
{
    cu_json_key(j, "standard");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "name", s->name);
    cu_json_kv_string(j, "edition", s->edition);
    cu_json_kv_string(j, "description", s->description);
    cu_json_kv_string(j, "file", s->path);
    kv_value(j, "gravity_m_s2", &s->gravity);
    if (s->has_clip) {
        cu_json_key(j, "clip");
        cu_json_begin_object(j);
        cu_json_kv_string(j, "definition", cu_clip_kind_name(s->clip_kind));
        cu_json_kv_string(j, "definition_source", s->clip_kind_prov.source);
        cu_json_kv_string(j, "definition_status", cu_prov_status_name(s->clip_kind_prov.status));
        if (s->clip_kind_prov.by[0])
            cu_json_kv_string(j, "definition_by", s->clip_kind_prov.by);
        kv_value(j, "duration_s", &s->clip_duration);
        cu_json_end_object(j);
        cu_json_key(j, "lumped_region");
        cu_json_begin_object(j);
        cu_json_kv_string(j, "value", s->lumped_lowest ? "lowest" : s->region_name[s->lumped_region]);
        kv_prov(j, &s->lumped_prov);
        cu_json_end_object(j);
    } else {
        cu_json_kv_null(j, "clip");
        cu_json_kv_null(j, "lumped_region");
    }
    cu_json_key(j, "regions");
    cu_json_begin_array(j);
    for (int i = 0; i < s->n_regions; i++)
        cu_json_string(j, s->region_name[i]);
    cu_json_end_array(j);
    if (s->has_envelope)
        cu_json_kv_string(j, "envelope_clip", cu_clip_kind_name(s->envelope_clip_kind));
    else
        cu_json_kv_null(j, "envelope_clip");

    cu_json_key(j, "numerics");
    cu_json_begin_object(j);
    kv_value(j, "energy_residual_max", &s->energy_residual_max);
    kv_value(j, "error_factor", &s->error_factor);
    cu_json_key(j, "error_estimate");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "value", "rerun_100x_tighter");
    kv_prov(j, &s->error_estimate_prov);
    cu_json_end_object(j);
    cu_json_end_object(j);

    cu_json_key(j, "matrix");
    cu_json_begin_object(j);
    cu_json_kv_bool(j, "factorial", s->loads_factorial);
    cu_json_key(j, "loads");
    cu_json_begin_array(j);
    for (int i = 0; i < s->n_loads; i++) {
        const cu_std_load *L = &s->loads[i];
        cu_json_begin_object(j);
        cu_json_kv_string(j, "name", L->name);
        kv_value(j, "mass_kg", &L->mass);
        cu_json_kv_string(j, "drop_kind", drop_kind_name(L->drop_kind));
        kv_value(j, L->drop_kind == CU_DROP_VELOCITY ? "drop_m_s" : "drop_m", &L->drop);
        cu_json_end_object(j);
    }
    cu_json_end_array(j);
    cu_json_key(j, "positions");
    cu_json_begin_array(j);
    for (int i = 0; i < s->n_positions; i++) {
        const cu_std_position *P = &s->positions[i];
        char d[128];
        cu_position_describe(&P->pos, d, sizeof d);
        cu_json_begin_object(j);
        cu_json_kv_string(j, "name", P->name);
        cu_json_kv_string(j, "description", d);
        kv_prov(j, &P->prov);
        cu_json_end_object(j);
    }
    cu_json_end_array(j);
    cu_json_key(j, "impactors");
    cu_json_begin_array(j);
    for (int i = 0; i < s->n_impactors; i++) {
        const cu_std_impactor *I = &s->impactors[i];
        cu_json_begin_object(j);
        cu_json_kv_string(j, "name", I->name);
        cu_json_kv_string(j, "shape", I->imp.shape == CU_SHAPE_SPHERE ? "sphere" : "plate");
        if (I->imp.shape == CU_SHAPE_SPHERE) {
            cu_std_value r = {I->imp.radius_m, I->prov[0]};
            kv_value(j, "radius_m", &r);
        } else {
            cu_std_value w = {I->imp.width_m, I->prov[0]}, l = {I->imp.length_m, I->prov[1]};
            kv_value(j, "width_m", &w);
            kv_value(j, "length_m", &l);
        }
        cu_json_end_object(j);
    }
    cu_json_end_array(j);
    kv_value(j, "horizontal_velocity_m_s", &s->horizontal_velocity);
    kv_value(j, "ground_slope_rad", &s->ground_slope);
    kv_value(j, "ground_friction", &s->ground_friction);
    cu_json_end_object(j);
    cu_json_end_object(j);
}

static void json_limits(cu_json *j, const cu_standard *s)
{
    cu_json_key(j, "limits");
    cu_json_begin_array(j);
    for (int i = 0; i < s->n_limits; i++) {
        const cu_std_limit *l = &s->limits[i];
        cu_json_begin_object(j);
        cu_json_kv_string(j, "id", l->id);
        cu_json_kv_string(j, "criterion", l->criterion);
        cu_json_kv_string(j, "kind", limit_kind_name(l->kind));
        cu_json_kv_bool(j, "deciding", l->deciding);
        cu_json_kv_bool(j, "applies", l->applies);
        cu_json_kv_bool(j, "decides", cu_std_limit_decides(l));
        cu_json_kv_string(j, "bound", l->lower ? "lower" : "upper");
        cu_json_kv_real(j, "value", l->value);
        cu_json_kv_string(j, "unit", l->unit);
        if (l->region >= 0)
            cu_json_kv_string(j, "region", s->region_name[l->region]);
        else
            cu_json_kv_null(j, "region");
        if (l->curve >= 0)
            cu_json_kv_string(j, "curve", s->curves[l->curve].id);
        else
            cu_json_kv_null(j, "curve");
        kv_prov(j, &l->prov);
        cu_json_kv_bool(j, "overridden", l->overridden);
        if (l->overridden) {
            cu_json_kv_real(j, "original_value", l->original_value);
            cu_json_kv_bool(j, "original_deciding", l->original_deciding);
            cu_json_kv_string(j, "original_source", l->original_prov.source);
            cu_json_kv_string(j, "original_status", cu_prov_status_name(l->original_prov.status));
            cu_json_kv_string(j, "override_reason", l->override_reason);
        }
        cu_json_end_object(j);
    }
    cu_json_end_array(j);

    cu_json_key(j, "limit_curves");
    cu_json_begin_array(j);
    for (int i = 0; i < s->n_curves; i++) {
        const cu_std_curve *c = &s->curves[i];
        cu_json_begin_object(j);
        cu_json_kv_string(j, "id", c->id);
        cu_json_kv_string(j, "name", c->curve.name);
        if (c->region_name[0])
            cu_json_kv_string(j, "region", c->region_name);
        else
            cu_json_kv_null(j, "region");
        cu_json_kv_bool(j, "deciding", c->curve.deciding);
        cu_json_kv_string(j, "interpolation", c->curve.interp == CU_LIMIT_STEP ? "step" : "linear");
        if (c->derived_from)
            cu_json_kv_string(j, "derived_from", c->derived_from == 15 ? "hic15" : "hic36");
        else
            cu_json_kv_null(j, "derived_from");
        num_array(j, "T_s", c->curve.T_s, c->curve.n);
        num_array(j, "level_g", c->curve.level, c->curve.n);
        kv_prov(j, &c->prov);
        cu_json_end_object(j);
    }
    cu_json_end_array(j);
    num_array(j, "clip_grid_s", s->grid_s, s->n_grid);
}

static void json_case(cu_json *j, const cu_case *cs, const cu_cert_inputs *inputs)
{
    cu_json_key(j, "case");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "id", cs->id);
    cu_json_kv_string(j, "name", cs->name);
    if (cs->date[0])
        cu_json_kv_string(j, "date", cs->date);
    else
        cu_json_kv_null(j, "date");
    cu_json_kv_string(j, "file", cs->path);
    cu_json_end_object(j);

    cu_json_key(j, "inputs");
    cu_json_begin_array(j);
    for (int i = 0; inputs && i < inputs->n; i++) {
        cu_json_begin_object(j);
        cu_json_kv_string(j, "role", inputs->in[i].role);
        cu_json_kv_string(j, "file", inputs->in[i].path);
        cu_json_kv_string(j, "sha256", inputs->in[i].sha256);
        cu_json_end_object(j);
    }
    cu_json_end_array(j);

    const cu_cushion *c = &cs->cushion;
    cu_json_key(j, "cushion");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "name", c->name);
    if (cs->cushion_path[0])
        cu_json_kv_string(j, "file", cs->cushion_path);
    else
        cu_json_kv_null(j, "file");
    cu_json_kv_number(j, "mass_kg", c->mass_kg);
    cu_json_kv_number(j, "width_m", c->width_m);
    cu_json_kv_number(j, "length_m", c->length_m);
    cu_json_kv_number(j, "height_m", c->height_m);
    cu_json_kv_int(j, "chambers", c->n_chambers);
    cu_json_kv_number(j, "vent_area_min_m2", c->vent_area_min_m2);
    cu_json_kv_number(j, "vent_area_max_m2", c->vent_area_max_m2);
    cu_json_end_object(j);

    cu_json_key(j, "vents");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "kind", cu_vent_kind_name(cs->vents.kind));
    cu_json_kv_string(j, "description", cs->vents.description);
    if (cs->vents.kind == CU_VENTS_TABLE) {
        cu_json_kv_null(j, "area_m2");
        cu_json_kv_string(j, "table", cs->vents.path);
    } else {
        cu_json_kv_number(j, "area_m2", cs->vents.area_m2);
        cu_json_kv_null(j, "table");
    }
    if (cs->vents.kind == CU_VENTS_OPENING)
        cu_json_kv_number(j, "opening", cs->vents.opening);
    else
        cu_json_kv_null(j, "opening");
    cu_json_end_object(j);

    cu_json_key(j, "ambient");
    cu_json_begin_object(j);
    cu_json_kv_number(j, "pressure_Pa", cs->ambient.pressure_Pa);
    cu_json_kv_number(j, "temperature_K", cs->ambient.temperature_K);
    cu_json_kv_number(j, "gravity_m_s2", cs->ambient.gravity_m_s2);
    cu_json_kv_number(j, "cushion_file_gravity_m_s2", cs->cushion_gravity_m_s2);
    cu_json_end_object(j);

    cu_json_key(j, "solver");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "method", cu_method_name(cs->solver.method));
    cu_json_kv_number(j, "rtol", cs->solver.rtol);
    cu_json_kv_int(j, "max_steps", cs->solver.max_steps);
    cu_json_kv_number(j, "max_time_s", cs->solver.max_time_s);
    cu_json_kv_number(j, "max_step_s", cs->solver.max_step_s);
    cu_json_kv_bool(j, "max_step_auto", cs->solver.max_step_auto);
    cu_json_kv_number(j, "flow_regularisation_Pa", cs->solver.flow_reg_dp_Pa);
    cu_json_end_object(j);

    cu_json_kv_bool(j, "restricted", cs->restricted);
    cu_json_key(j, "overrides");
    cu_json_begin_array(j);
    for (int i = 0; i < cs->n_overrides; i++) {
        const cu_case_override *o = &cs->overrides[i];
        cu_json_begin_object(j);
        cu_json_kv_string(j, "limit", o->target);
        if (o->has_value) {
            cu_json_kv_string(j, "field", o->field);
            cu_json_kv_real(j, "old_value", o->old_value);
            cu_json_kv_real(j, "new_value", o->new_value);
        }
        if (o->has_deciding) {
            cu_json_kv_bool(j, "old_deciding", o->old_deciding);
            cu_json_kv_bool(j, "new_deciding", o->new_deciding);
        }
        cu_json_kv_string(j, "reason", o->reason);
        cu_json_kv_int(j, "line", o->line);
        cu_json_kv_int(j, "column", o->column);
        cu_json_end_object(j);
    }
    cu_json_end_array(j);
}

static void json_declared(cu_json *j, const cu_certification *cert)
{
    const cu_standard *s = cert->cs->std;
    cu_json_key(j, "declared_checks");
    cu_json_begin_array(j);
    for (int i = 0; i < s->n_declared; i++) {
        const cu_std_declared *d = &s->declared[i];
        const cu_cert_declared *r = &cert->declared[i];
        cu_json_begin_object(j);
        cu_json_kv_string(j, "id", d->id);
        cu_json_kv_string(j, "quantity", cu_decl_quantity_name(d->quantity));
        cu_json_kv_number(j, "value", r->value);
        cu_json_kv_string(j, "unit", r->unit);
        if (d->has_min)
            kv_value(j, "min", &d->min);
        else
            cu_json_kv_null(j, "min");
        if (d->has_max)
            kv_value(j, "max", &d->max);
        else
            cu_json_kv_null(j, "max");
        cu_json_kv_real(j, "margin_min", r->margin_min);
        cu_json_kv_real(j, "margin_max", r->margin_max);
        cu_json_kv_real(j, "margin_rel", r->margin_rel);
        cu_json_kv_string(j, "verdict", cu_verdict_name(r->verdict));
        cu_json_end_object(j);
    }
    cu_json_end_array(j);
}

static void json_scene(cu_json *j, const cu_certification *cert, const cu_cert_scene *sc)
{
    const cu_standard *s = cert->cs->std;
    const cu_scene *x = &sc->scene;
    cu_json_begin_object(j);
    cu_json_kv_int(j, "index", (long)sc->index);
    cu_json_kv_string(j, "id", sc->id);
    cu_json_kv_string(j, "name", x->name);
    cu_json_kv_string(j, "load", s->loads[sc->load].name);
    cu_json_kv_number(j, "mass_kg", x->impactor.mass_kg);
    cu_json_key(j, "drop");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "kind", drop_kind_name(x->drop_kind));
    cu_json_kv_number(j, "value", x->drop_value);
    cu_json_kv_real(j, "height_m", x->drop_kind == CU_DROP_HEIGHT ? x->drop_value : NAN);
    cu_json_end_object(j);
    cu_json_kv_number(j, "impact_velocity_m_s", x->impact_velocity_m_s);
    cu_json_kv_number(j, "horizontal_velocity_m_s", x->horizontal_velocity_m_s);
    cu_json_kv_number(j, "ground_slope_rad", x->ground_slope_rad);
    cu_json_kv_number(j, "ground_friction", x->ground_friction);
    cu_json_key(j, "position");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "name", s->positions[sc->position].name);
    cu_json_kv_string(j, "description", sc->position_text);
    cu_json_kv_number(j, "x_m", x->pos_x_m);
    cu_json_kv_number(j, "y_m", x->pos_y_m);
    cu_json_end_object(j);
    cu_json_key(j, "impactor");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "name", s->impactors[sc->impactor].name);
    cu_json_kv_string(j, "shape", x->impactor.shape == CU_SHAPE_SPHERE ? "sphere" : "plate");
    cu_json_kv_number(j, "mass_kg", x->impactor.mass_kg);
    if (x->impactor.shape == CU_SHAPE_SPHERE) {
        cu_json_kv_number(j, "radius_m", x->impactor.radius_m);
    } else {
        cu_json_kv_number(j, "width_m", x->impactor.width_m);
        cu_json_kv_number(j, "length_m", x->impactor.length_m);
    }
    cu_json_end_object(j);
    cu_json_kv_number(j, "vent_area_m2", x->vent_area_m2);

    cu_json_kv_string(j, "verdict", cu_verdict_name(sc->verdict));
    cu_json_kv_string(j, "governing", sc->governing_text);
    cu_json_kv_string(j, "reason", sc->reason);

    cu_json_key(j, "run");
    cu_json_begin_object(j);
    cu_json_kv_string(j, "status", sc->sim_status == CU_OK ? "ok" : "failed");
    if (sc->sim_status == CU_OK)
        cu_json_kv_null(j, "message");
    else
        cu_json_kv_string(j, "message", sc->sim_message);
    cu_json_kv_bool(j, "finished", sc->finished);
    cu_json_kv_bool(j, "check_consistent", sc->consistent);
    cu_json_kv_real(j, "energy_residual_rel", sc->sim_status == CU_OK ? sc->res.energy_residual_rel : NAN);
    cu_json_kv_bool(j, "energy_ok", sc->energy_ok);
    if (sc->refined_from_rtol > 0) {
        cu_json_kv_number(j, "refined_from_rtol", sc->refined_from_rtol);
        cu_json_kv_string(j, "refine_cause", sc->refine_cause);
    } else {
        cu_json_kv_null(j, "refined_from_rtol");
        cu_json_kv_null(j, "refine_cause");
    }
    cu_json_kv_number(j, "rtol", sc->refined_from_rtol > 0 ? sc->refined_from_rtol / CU_CERT_REFINE_FACTOR
                                                            : sc->scene.solver.rtol);
    cu_json_end_object(j);

    cu_json_key(j, "clip");
    cu_json_begin_object(j);
    if (s->has_clip) {
        cu_json_kv_string(j, "definition", cu_clip_kind_name(s->clip_kind));
        cu_json_kv_number(j, "duration_s", s->clip_duration.value);
    } else {
        cu_json_kv_null(j, "definition");
        cu_json_kv_null(j, "duration_s");
    }
    cu_json_kv_real(j, "level_g", sc->clip_figure);
    cu_json_end_object(j);

    cu_json_key(j, "checks");
    cu_json_begin_array(j);
    for (int i = 0; i < s->n_limits; i++) {
        const cu_cert_check *ck = &sc->check[i];
        const cu_std_limit *l = &s->limits[i];
        char name[200];
        limit_title(s, l, name, sizeof name);
        cu_json_begin_object(j);
        cu_json_kv_string(j, "id", l->id);
        cu_json_kv_string(j, "name", name);
        cu_json_kv_bool(j, "deciding", cu_std_limit_decides(l));
        cu_json_kv_bool(j, "applicable", ck->applicable);
        cu_json_kv_bool(j, "lower", l->lower);
        cu_json_kv_real(j, "value", ck->figure);
        cu_json_kv_real(j, "error", ck->error);
        cu_json_kv_real(j, "limit", ck->limit);
        cu_json_kv_string(j, "unit", l->unit);
        cu_json_kv_real(j, "margin", ck->margin);
        cu_json_kv_real(j, "margin_rel", ck->margin_rel);
        cu_json_kv_real(j, "at_T_s", ck->at_T_s);
        cu_json_kv_string(j, "verdict", cu_verdict_name(ck->verdict));
        cu_json_kv_bool(j, "governs", sc->governing == i);
        cu_json_kv_string(j, "note", ck->note);
        cu_json_end_object(j);
    }
    cu_json_end_array(j);

    cu_json_key(j, "envelope");
    cu_json_begin_array(j);
    for (int c = 0; c < s->n_curves && sc->sim_status == CU_OK; c++) {
        const cu_envelope_result *v = &sc->env[c];
        int li = -1;
        for (int i = 0; i < s->n_limits; i++)
            if (s->limits[i].kind == CU_LIM_ENVELOPE && s->limits[i].curve == c)
                li = i;
        cu_json_begin_object(j);
        cu_json_kv_string(j, "curve", s->curves[c].id);
        cu_json_kv_bool(j, "evaluated", sc->env_ok[c]);
        if (sc->env_ok[c]) {
            cu_json_kv_real(j, "min_margin_g", v->min_margin);
            cu_json_kv_real(j, "min_margin_T_s", v->min_margin_T_s);
            cu_json_kv_real(j, "limit_at_min_g", v->limit_at_min);
            cu_json_kv_real(j, "level_at_min_g", v->level_at_min);
            cu_json_kv_real(j, "min_margin_rel", v->min_margin_rel);
            cu_json_kv_real(j, "min_margin_rel_T_s", v->min_margin_rel_T_s);
            cu_json_kv_int(j, "checked", (long)v->checked);
            cu_json_kv_int(j, "uncovered", (long)v->uncovered);
            cu_json_kv_bool(j, "exact", v->exact);
            cu_json_kv_bool(j, "holds", v->holds);
        }
        cu_json_kv_bool(j, "governs", li >= 0 && sc->governing == li);
        cu_json_end_object(j);
    }
    cu_json_end_array(j);

    if (sc->sim_status == CU_OK && sc->clip_cont && sc->clip_cum) {
        cu_json_key(j, "clip_curve");
        cu_json_begin_object(j);
        num_array(j, "continuous_g", sc->clip_cont, s->n_grid);
        num_array(j, "cumulative_g", sc->clip_cum, s->n_grid);
        cu_json_end_object(j);
    } else {
        cu_json_kv_null(j, "clip_curve");
    }

    if (sc->sim_status == CU_OK) {
        cu_sim_result r = sc->res;
        r.run.cpu_s = NAN; /* timings are not results (timing.json has them) */
        cu_json_key(j, "summary");
        cu_json_begin_object(j);
        cu_sim_result_json_members(j, &r);
        cu_json_end_object(j);
        cu_json_key(j, "numerical_error");
        cu_json_begin_object(j);
        cu_sim_errors_json_members(j, &sc->errs);
        cu_json_end_object(j);
    } else {
        cu_json_kv_null(j, "summary");
        cu_json_kv_null(j, "numerical_error");
    }
    /* the time series are in series.json (certify_series.h) */
    cu_json_end_object(j);
}

void cu_cert_results_json(FILE *fp, const cu_certification *cert, const cu_cert_inputs *inputs)
{
    const cu_case *cs = cert->cs;
    cu_json j;
    cu_json_init(&j, fp, 1);
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "format", RESULTS_FORMAT);
    cu_json_kv_int(&j, "format_version", RESULTS_FORMAT_VERSION);
    cu_json_key(&j, "program");
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "name", "cushion");
    cu_json_kv_string(&j, "version", CU_VERSION);
    cu_json_end_object(&j);
    json_case(&j, cs, inputs);
    json_standard(&j, cs->std);
    json_limits(&j, cs->std);
    json_declared(&j, cert);
    cu_json_key(&j, "scenes");
    cu_json_begin_array(&j);
    for (size_t i = 0; i < cert->n_scenes; i++)
        json_scene(&j, cert, &cert->scenes[i]);
    cu_json_end_array(&j);
    /* the verdict a user acts on holds over what we do not know: with an uncertainty block it is
     * PASS only when the nominal, robust and probabilistic verdicts all pass (uncert_run.h) */
    cu_json_kv_string(&j, "verdict", cu_verdict_name(cu_unc_combined(cert->overall, cert->unc)));
    cu_json_kv_string(&j, "nominal_verdict", cu_verdict_name(cert->overall));
    if (cert->unc) {
        cu_json_key(&j, "uncertainty");
        cu_unc_result_json(&j, cert->unc, cert);
    }
    cu_json_key(&j, "counts");
    cu_json_begin_object(&j);
    cu_json_kv_int(&j, "scenes", (long)cert->n_scenes);
    cu_json_kv_int(&j, "pass", (long)cert->n_pass);
    cu_json_kv_int(&j, "fail", (long)cert->n_fail);
    cu_json_kv_int(&j, "inconclusive", (long)cert->n_inconclusive);
    cu_json_kv_int(&j, "declared_checks", cs->std->n_declared);
    cu_json_kv_int(&j, "declared_fail", cert->n_declared_fail);
    cu_json_end_object(&j);
    cu_json_end_object(&j);
    fputc('\n', fp);
}

/* ---- results.csv ------------------------------------------------------------------------ */

static void csv_num(FILE *fp, double v)
{
    if (isnan(v))
        fputs(",", fp);
    else if (isinf(v))
        fputs(v > 0 ? ",inf" : ",-inf", fp);
    else
        fprintf(fp, ",%.9g", v);
}

/* A text cell; quoted when it holds a comma, a quote or a line break. */
static void csv_text(FILE *fp, const char *t, int first)
{
    if (!first)
        fputc(',', fp);
    if (!strpbrk(t, ",\"\n\r")) {
        fputs(t, fp);
        return;
    }
    fputc('"', fp);
    for (const char *c = t; *c; c++) {
        if (*c == '"')
            fputc('"', fp);
        fputc(*c, fp);
    }
    fputc('"', fp);
}

void cu_cert_results_csv(FILE *fp, const cu_certification *cert)
{
    const cu_standard *s = cert->cs->std;
    fputs("index,id,load,mass_kg,drop_kind,drop_value,impact_velocity_m_s,position,x_m,y_m,impactor,vent_area_m2,"
          "verdict,governing,governing_margin_rel,end_reason,energy_residual_rel,peak_accel_g,clip_level_g,hic15,hic36,"
          "max_penetration_m,min_clearance_m,ground_contact,min_stability_margin,tipped",
          fp);
    for (int i = 0; i < s->n_limits; i++)
        fprintf(fp, ",%s.figure,%s.error,%s.margin,%s.margin_rel,%s.verdict", s->limits[i].id, s->limits[i].id,
                s->limits[i].id, s->limits[i].id, s->limits[i].id);
    fputc('\n', fp);
    for (size_t k = 0; k < cert->n_scenes; k++) {
        const cu_cert_scene *sc = &cert->scenes[k];
        const cu_scene *x = &sc->scene;
        const cu_sim_result *r = &sc->res;
        int ok = sc->sim_status == CU_OK;
        fprintf(fp, "%zu", sc->index);
        csv_text(fp, sc->id, 0);
        csv_text(fp, s->loads[sc->load].name, 0);
        csv_num(fp, x->impactor.mass_kg);
        csv_text(fp, drop_kind_name(x->drop_kind), 0);
        csv_num(fp, x->drop_value);
        csv_num(fp, x->impact_velocity_m_s);
        csv_text(fp, s->positions[sc->position].name, 0);
        csv_num(fp, x->pos_x_m);
        csv_num(fp, x->pos_y_m);
        csv_text(fp, s->impactors[sc->impactor].name, 0);
        csv_num(fp, x->vent_area_m2);
        csv_text(fp, cu_verdict_name(sc->verdict), 0);
        csv_text(fp, sc->governing_text, 0);
        csv_num(fp, sc->governing >= 0 ? sc->check[sc->governing].margin_rel : NAN);
        csv_text(fp, ok ? cu_end_reason_name(r->end) : "failed", 0);
        csv_num(fp, ok ? r->energy_residual_rel : NAN);
        csv_num(fp, ok ? r->peak_accel_g : NAN);
        csv_num(fp, sc->clip_figure);
        csv_num(fp, ok && r->has_hic ? r->hic15 : NAN);
        csv_num(fp, ok && r->has_hic ? r->hic36 : NAN);
        csv_num(fp, ok ? r->max_penetration_m : NAN);
        csv_num(fp, ok ? r->min_clearance_m : NAN);
        fprintf(fp, ",%d", ok ? r->ground_contact : 0);
        csv_num(fp, ok && r->tip.applicable ? r->tip.min_margin : NAN);
        fprintf(fp, ",%d", ok ? r->tip.tipped : 0);
        for (int i = 0; i < s->n_limits; i++) {
            const cu_cert_check *ck = &sc->check[i];
            csv_num(fp, ck->figure);
            csv_num(fp, ck->error);
            csv_num(fp, ck->margin);
            csv_num(fp, ck->margin_rel);
            csv_text(fp, cu_verdict_name(ck->verdict), 0);
        }
        fputc('\n', fp);
    }
}

/* ---- timing ----------------------------------------------------------------------------- */

void cu_cert_timing_json(FILE *fp, const cu_certification *cert)
{
    cu_json j;
    cu_json_init(&j, fp, 1);
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "format", TIMING_FORMAT);
    cu_json_kv_int(&j, "jobs", cert->jobs);
    cu_json_kv_number(&j, "wall_s", cert->wall_s);
    double cpu = 0.0;
    for (size_t i = 0; i < cert->n_scenes; i++)
        if (isfinite(cert->scenes[i].cpu_s))
            cpu += cert->scenes[i].cpu_s;
    cu_json_kv_number(&j, "solver_cpu_s", cpu);
    cu_json_key(&j, "scenes");
    cu_json_begin_array(&j);
    for (size_t i = 0; i < cert->n_scenes; i++) {
        const cu_cert_scene *sc = &cert->scenes[i];
        cu_json_begin_object(&j);
        cu_json_kv_string(&j, "id", sc->id);
        cu_json_kv_number(&j, "wall_s", sc->wall_s);
        cu_json_kv_real(&j, "solver_cpu_s", sc->cpu_s);
        cu_json_kv_real(&j, "check_run_cpu_s", sc->sim_status == CU_OK ? sc->errs.cpu_s : NAN);
        cu_json_kv_int(&j, "steps", sc->sim_status == CU_OK ? sc->res.run.steps : 0);
        cu_json_end_object(&j);
    }
    cu_json_end_array(&j);
    cu_json_end_object(&j);
    fputc('\n', fp);
}

void cu_cert_print_timing(FILE *fp, const cu_certification *cert)
{
    double cpu = 0.0, slowest = 0.0;
    size_t si = 0;
    for (size_t i = 0; i < cert->n_scenes; i++) {
        if (isfinite(cert->scenes[i].cpu_s))
            cpu += cert->scenes[i].cpu_s;
        if (cert->scenes[i].wall_s > slowest) {
            slowest = cert->scenes[i].wall_s;
            si = i;
        }
    }
    fprintf(fp, "time: %.2f s wall on %d thread%s, %.2f s solver cpu", cert->wall_s, cert->jobs,
            cert->jobs == 1 ? "" : "s", cpu);
    if (cert->n_scenes)
        fprintf(fp, "; slowest scene %s %.2f s", cert->scenes[si].id, slowest);
    fputc('\n', fp);
}

/* ---- the table -------------------------------------------------------------------------- */

/* The deciding envelope check with the smallest margin, -1 when none. */
static int tightest_envelope(const cu_standard *s, const cu_cert_scene *sc)
{
    int best = -1;
    for (int i = 0; i < s->n_limits; i++) {
        const cu_std_limit *l = &s->limits[i];
        if (l->kind != CU_LIM_ENVELOPE || !cu_std_limit_decides(l))
            continue;
        double m = sc->check[i].margin;
        if (best < 0 || isnan(m) || (!isnan(sc->check[best].margin) && m < sc->check[best].margin))
            best = i;
    }
    return best;
}

static int first_of(const cu_standard *s, cu_limit_kind k)
{
    for (int i = 0; i < s->n_limits; i++)
        if (s->limits[i].kind == k)
            return i;
    return -1;
}

void cu_cert_print_table(FILE *fp, const cu_certification *cert)
{
    const cu_case *cs = cert->cs;
    const cu_standard *s = cs->std;
    fprintf(fp, "certification: %s  (%s)\n", cs->name, cs->path);
    fprintf(fp, "  standard   %s\n             edition: %s  (%s)\n", s->name, s->edition, s->path);
    fprintf(fp, "  cushion    %s  (%s), mass %.6g kg, %.6g m x %.6g m x %.6g m\n", cs->cushion.name,
            cs->cushion_path[0] ? cs->cushion_path : "inline", cs->cushion.mass_kg, cs->cushion.width_m,
            cs->cushion.length_m, cs->cushion.height_m);
    fprintf(fp, "  vents      %s\n", cs->vents.description);
    fprintf(fp, "  numerics   %s, rtol %.3g; error bar = 2 |f(run) - f(check)| + sampling + floor; PASS needs margin > "
                "%.3g x error; energy audit <= %.3g\n",
            cu_method_name(cs->solver.method), cs->solver.rtol, s->error_factor.value, s->energy_residual_max.value);
    if (s->has_clip) {
        fprintf(fp, "  limits     %s clip over %.6g ms, held against %s:", cu_clip_kind_name(s->clip_kind),
                s->clip_duration.value * 1e3,
                s->lumped_lowest ? "every region (the lowest governs)" : s->region_name[s->lumped_region]);
        for (int i = 0; i < s->n_limits; i++) {
            const cu_std_limit *l = &s->limits[i];
            if (l->kind == CU_LIM_CLIP)
                fprintf(fp, " %s %.6g g%s%s", s->region_name[l->region], l->value, cu_std_limit_decides(l) ? "" : " (informative)",
                        l->overridden ? " (overridden)" : "");
        }
        fputc('\n', fp);
    }
    for (int i = 0; i < cs->n_overrides; i++)
        fprintf(fp, "  override   %s: %s\n", cs->overrides[i].target, cs->overrides[i].reason);
    if (cs->restricted)
        fprintf(fp, "  matrix     restricted by the case: %zu of %zu scenes\n", cert->n_scenes, cu_standard_matrix_size(s));

    int ic = first_of(s, CU_LIM_CLIP), ih = first_of(s, CU_LIM_HIC15), ig = first_of(s, CU_LIM_CLEARANCE),
        it = first_of(s, CU_LIM_STABILITY);
    fprintf(fp, "\n %3s  %-34s %7s %8s %8s %8s %13s %8s %7s %7s  %-12s  %s\n", "#", "scene", "v0 m/s", "vent m^2",
            "clip g", "+-error", "envelope g", "clear. m", "stab.", "HIC15", "verdict", "governing (margin)");
    for (size_t k = 0; k < cert->n_scenes; k++) {
        const cu_cert_scene *sc = &cert->scenes[k];
        const cu_sim_result *r = &sc->res;
        int ok = sc->sim_status == CU_OK;
        char clip[16] = "-", cerr[16] = "-", env[24] = "-", clear[16] = "-", stab[16] = "-", hic[16] = "-", gov[200];
        if (ok && ic >= 0 && !isnan(sc->check[ic].figure)) {
            snprintf(clip, sizeof clip, "%.2f", sc->check[ic].figure);
            snprintf(cerr, sizeof cerr, "%.1e", sc->check[ic].error);
        }
        int ie = tightest_envelope(s, sc);
        if (ok && ie >= 0 && !isnan(sc->check[ie].margin))
            snprintf(env, sizeof env, "%+.2f@%.3gms", sc->check[ie].margin, sc->check[ie].at_T_s * 1e3);
        if (ok && ig >= 0)
            snprintf(clear, sizeof clear, r->ground_contact ? "GROUND" : "%.4f", r->min_clearance_m);
        if (ok && it >= 0)
            snprintf(stab, sizeof stab, !r->tip.applicable ? "n/a" : r->tip.tipped ? "TIPPED" : "%.3f", r->tip.min_margin);
        if (ok && ih >= 0 && r->has_hic)
            snprintf(hic, sizeof hic, "%.1f", r->hic15);
        if (sc->governing >= 0)
            snprintf(gov, sizeof gov, "%s (%+.1f %%)", sc->governing_text, 100.0 * sc->check[sc->governing].margin_rel);
        else
            snprintf(gov, sizeof gov, "%s", sc->governing_text);
        fprintf(fp, " %3zu  %-34s %7.3f %8.4f %8s %8s %13s %8s %7s %7s  %-12s  %s\n", k + 1, sc->id,
                sc->scene.impact_velocity_m_s, sc->scene.vent_area_m2, clip, cerr, env, clear, stab, hic,
                cu_verdict_name(sc->verdict), gov);
    }
    int any = 0;
    for (size_t k = 0; k < cert->n_scenes; k++) {
        const cu_cert_scene *sc = &cert->scenes[k];
        if (sc->verdict == CU_VERDICT_PASS)
            continue;
        if (!any++)
            fprintf(fp, "\n");
        fprintf(fp, " %3zu  %s: %s\n", k + 1, cu_verdict_name(sc->verdict), sc->reason);
    }
    if (s->n_declared) {
        fprintf(fp, "\ndeclared data (no simulation):\n");
        for (int i = 0; i < s->n_declared; i++) {
            const cu_std_declared *d = &s->declared[i];
            const cu_cert_declared *r = &cert->declared[i];
            char bounds[96] = "";
            if (d->has_min && d->has_max)
                snprintf(bounds, sizeof bounds, "%.6g .. %.6g %s", d->min.value, d->max.value, r->unit);
            else if (d->has_min)
                snprintf(bounds, sizeof bounds, ">= %.6g %s", d->min.value, r->unit);
            else
                snprintf(bounds, sizeof bounds, "<= %.6g %s", d->max.value, r->unit);
            fprintf(fp, "  %-28s %10.6g %-4s %-22s %-5s [%s]\n", d->id, r->value, r->unit, bounds,
                    cu_verdict_name(r->verdict),
                    cu_prov_status_name(d->has_max ? d->max.prov.status : d->min.prov.status));
        }
    }
    fprintf(fp, "\noverall: %s -- %zu scenes: %zu PASS, %zu FAIL, %zu INCONCLUSIVE", cu_verdict_name(cert->overall),
            cert->n_scenes, cert->n_pass, cert->n_fail, cert->n_inconclusive);
    if (s->n_declared)
        fprintf(fp, "; declared data: %d of %d checks FAIL", cert->n_declared_fail, s->n_declared);
    fputc('\n', fp);
}

/* ---- files ------------------------------------------------------------------------------ */

cu_status cu_cert_write_outputs(const cu_certification *cert, const cu_cert_inputs *inputs, const char *dir,
                                const char *json_path, cu_error *err)
{
    enum { F_JSON, F_CSV, F_TIMING, F_SERIES, F_EXTRA, F_N };
    char paths[F_N][CU_PATH_MAX + 32];
    int want[F_N] = {0};
    if (dir && dir[0]) {
        snprintf(paths[F_JSON], sizeof paths[F_JSON], "%s/results.json", dir);
        snprintf(paths[F_CSV], sizeof paths[F_CSV], "%s/results.csv", dir);
        snprintf(paths[F_TIMING], sizeof paths[F_TIMING], "%s/timing.json", dir);
        snprintf(paths[F_SERIES], sizeof paths[F_SERIES], "%s/series.json", dir);
        want[F_JSON] = want[F_CSV] = want[F_TIMING] = want[F_SERIES] = 1;
    }
    if (json_path && json_path[0] && strcmp(json_path, "-")) {
        snprintf(paths[F_EXTRA], sizeof paths[F_EXTRA], "%s", json_path);
        want[F_EXTRA] = 1;
    }
    cu_atomic_file af[F_N];
    int opened[F_N] = {0};
    cu_status st = CU_OK;
    for (int f = 0; f < F_N && !st; f++) {
        if (!want[f])
            continue;
        st = cu_atomic_open(&af[f], paths[f], err);
        if (st)
            break;
        opened[f] = 1;
        if (f == F_JSON || f == F_EXTRA)
            cu_cert_results_json(af[f].fp, cert, inputs);
        else if (f == F_CSV)
            cu_cert_results_csv(af[f].fp, cert);
        else if (f == F_SERIES)
            cu_cert_series_json(af[f].fp, cert);
        else
            cu_cert_timing_json(af[f].fp, cert);
    }
    if (st) {
        for (int f = 0; f < F_N; f++)
            if (opened[f])
                cu_atomic_abort(&af[f]);
        return st;
    }
    /* the first failure is the error; the others are named in it, not lost behind the last */
    char others[512] = "";
    for (int f = 0; f < F_N; f++) {
        if (!opened[f])
            continue;
        cu_error e2;
        cu_status cst = cu_atomic_commit(&af[f], st ? &e2 : err);
        if (cst && st) {
            size_t n = strlen(others);
            snprintf(others + n, sizeof others - n, "%s%.200s", n ? ", " : "", paths[f]);
        }
        if (cst && !st)
            st = cst;
    }
    if (st && others[0]) {
        size_t n = strlen(err->message);
        snprintf(err->message + n, sizeof err->message - n, " (not written either: %s)", others);
    }
    return st;
}
