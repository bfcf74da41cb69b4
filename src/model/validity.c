/* validity.c -- the validity domain of the lumped model (see validity.h, docs/model.md). */
#include "validity.h"

#include <math.h>
#include <stdio.h>

/* a body faster than this outruns the pressure waves that keep a chamber's pressure uniform */
#define MACH "beyond Mach 0.3 of the body the pressure in a chamber is no longer uniform (lumped model)"
#define LUMPED                                                                                      \
    "fabric sheets thin against the cushion and a pressure that equalises within a chamber during " \
    "the impact"

static const cu_valid_range RANGES[CU_VALID_COUNT] = {
    [CU_VALID_BODY_MASS] = {"body mass", 0.5, 1000.0, "kg", 1.0,
                            "a rigid body much heavier than the cushion's air and fabric; the standards test up to "
                            "150 kg"},
    [CU_VALID_IMPACT_SPEED] = {"impact speed", 0.0, 100.0, "m/s", 1.0, MACH},
    [CU_VALID_HORIZONTAL_SPEED] = {"horizontal speed", 0.0, 100.0, "m/s", 1.0, MACH},
    [CU_VALID_BODY_SIZE] = {"body size", 1e-3, 10.0, "m", 1.0,
                            "the contact geometry of a rigid sphere or plate on a fabric sheet"},
    [CU_VALID_CUSHION_SIZE] = {"cushion width and length", 0.1, 30.0, "m", 1.0, LUMPED},
    [CU_VALID_CUSHION_HEIGHT] = {"cushion and chamber height", 0.01, 10.0, "m", 1.0, LUMPED},
    [CU_VALID_CUSHION_MASS] = {"cushion mass", 0.1, 10000.0, "kg", 1.0,
                               "the cushion's own mass enters only the tip-over and ground-reaction balance"},
    [CU_VALID_AMBIENT_PRESSURE] = {"ambient pressure", 30e3, 150e3, "kPa", 1e3,
                                   "air as an ideal gas, from sea level to about 9 km altitude"},
    [CU_VALID_TEMPERATURE] = {"ambient temperature", 200.0, 400.0, "K", 1.0,
                              "air as an ideal gas with a constant ratio of specific heats (within 1 % in this "
                              "range)"},
    [CU_VALID_OVERPRESSURE] = {"initial overpressure", 0.0, 200e3, "kPa", 1e3,
                               "an inflated fabric cushion; the orifice and leakage laws are calibrated for "
                               "gauge pressures of a few kPa to 2 bar"},
    [CU_VALID_FRAME_PRESSURE] = {"frame pressure", 0.0, 1e6, "kPa", 1e3,
                                 "an inflated fabric tube; beyond 10 bar no fabric frame holds"},
};

const cu_valid_range *cu_validity_range(cu_valid_what what)
{
    return what >= 0 && what < CU_VALID_COUNT ? &RANGES[what] : NULL;
}

int cu_validity_check(cu_valid_what what, double value, char *msg, size_t size)
{
    const cu_valid_range *r = cu_validity_range(what);
    if (!r || (isfinite(value) && value >= r->min && value <= r->max))
        return 0;
    snprintf(msg, size,
             "%.6g %s: outside the model's validity domain for the %s, %.6g to %.6g %s: %s (docs/model.md, "
             "\"Validity domain\")",
             value / r->unit_factor, r->unit, r->name, r->min / r->unit_factor, r->max / r->unit_factor, r->unit,
             r->reason);
    return -1;
}

typedef struct {
    cu_valid_what what;
    double value;
    const char *field;
    int in_cushion; /* the value comes from the cushion file */
} item;

cu_status cu_validity_scene(const cu_scene *s, cu_error *err)
{
    const cu_cushion *c = &s->cushion;
    const cu_impactor *b = &s->impactor;
    item it[16 + CU_MAX_CHAMBERS];
    int n = 0;
    it[n++] = (item){CU_VALID_BODY_MASS, b->mass_kg, "scene.impactor.mass", 0};
    if (b->shape == CU_SHAPE_SPHERE) {
        it[n++] = (item){CU_VALID_BODY_SIZE, b->radius_m, "scene.impactor.radius", 0};
    } else {
        it[n++] = (item){CU_VALID_BODY_SIZE, b->width_m, "scene.impactor.width", 0};
        it[n++] = (item){CU_VALID_BODY_SIZE, b->length_m, "scene.impactor.length", 0};
    }
    it[n++] = (item){CU_VALID_IMPACT_SPEED, s->impact_velocity_m_s, "scene.drop", 0};
    it[n++] = (item){CU_VALID_HORIZONTAL_SPEED, s->horizontal_velocity_m_s, "scene.drop.horizontal_velocity", 0};
    it[n++] = (item){CU_VALID_AMBIENT_PRESSURE, s->ambient.pressure_Pa, "ambient.pressure", 0};
    it[n++] = (item){CU_VALID_TEMPERATURE, s->ambient.temperature_K, "ambient.temperature", 0};
    it[n++] = (item){CU_VALID_CUSHION_SIZE, c->width_m, "cushion.size.width", 1};
    it[n++] = (item){CU_VALID_CUSHION_SIZE, c->length_m, "cushion.size.length", 1};
    it[n++] = (item){CU_VALID_CUSHION_HEIGHT, c->height_m, "cushion.size.height", 1};
    for (int i = 0; i < c->n_chambers && i < CU_MAX_CHAMBERS; i++)
        it[n++] = (item){CU_VALID_CUSHION_HEIGHT, c->chamber[i].height_m, "cushion.chambers.height", 1};
    it[n++] = (item){CU_VALID_CUSHION_MASS, c->mass_kg, "cushion.mass", 1};
    it[n++] = (item){CU_VALID_OVERPRESSURE, c->initial_overpressure_Pa, "cushion.initial_overpressure", 1};
    it[n++] = (item){CU_VALID_FRAME_PRESSURE, c->frame_pressure_Pa, "cushion.frame.pressure", 1};
    for (int i = 0; i < n; i++) {
        char msg[CU_ERR_TEXT - 160];
        if (cu_validity_check(it[i].what, it[i].value, msg, sizeof msg) == 0)
            continue;
        const char *file = it[i].in_cushion && s->cushion_path[0] ? s->cushion_path : s->path;
        return cu_error_set(err, CU_EINPUT, file, 0, 0, it[i].field, "scene '%.100s': %s", s->name, msg);
    }
    return CU_OK;
}
