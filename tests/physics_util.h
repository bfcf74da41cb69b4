/* physics_util.h -- scenes built in code for the physics tests (no YAML involved). */
#ifndef PHYSICS_UTIL_H
#define PHYSICS_UTIL_H

#include <math.h>
#include <string.h>

#include "config.h"

/* A single-chamber cuboid cushion, sealed, with a plate covering the whole top. */
static inline void phys_piston_scene(cu_scene *s)
{
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "piston");
    cu_cushion *c = &s->cushion;
    double A = 0.6567, W = sqrt(A);
    c->width_m = c->length_m = W;
    c->height_m = 0.9144;
    c->mass_kg = 50.0;
    c->n_chambers = 1;
    snprintf(c->chamber[0].name, CU_NAME_MAX, "main");
    c->chamber[0].height_m = 0.9144;
    c->chamber[0].dead_volume_m3 = 0.0;
    c->vent_cd = 0.6;
    c->vent_area_max_m2 = 1.0;
    c->vent_count = 1;
    c->initial_overpressure_Pa = 101369.6 - 101325.0;
    c->funnel_slope = 1.0;
    c->frame_tube_diameter_m = 0.1;
    s->ambient = (cu_ambient){101325.0, 293.15, 9.81, 1.4, 287.05};
    s->impactor.shape = CU_SHAPE_PLATE;
    s->impactor.mass_kg = 680.3886;
    s->impactor.width_m = s->impactor.length_m = 1.2 * W; /* larger than the top: clipped to it */
    s->drop_kind = CU_DROP_VELOCITY;
    s->drop_value = s->impact_velocity_m_s = 8.5344;
    s->ground_friction = 0.3;
    s->solver = (cu_solver_opts){CU_METHOD_RK8PD, 1e-10, 200000, 2.0, 1e-3, 0, 10.0};
    s->outputs = CU_OUT_SUMMARY;
}

/* A full-scale two-chamber cushion like the bundled SP 16 example, built in code. */
static inline void phys_sp16_scene(cu_scene *s, double body_kg, double v_m_s, double vent_m2)
{
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "sp16 in code");
    cu_cushion *c = &s->cushion;
    c->width_m = c->length_m = 3.5;
    c->height_m = 1.7;
    c->mass_kg = 55.0;
    c->n_chambers = 2;
    for (int i = 0; i < 2; i++) {
        snprintf(c->chamber[i].name, CU_NAME_MAX, i ? "lower" : "upper");
        c->chamber[i].height_m = 0.85;
        c->chamber[i].dead_volume_m3 = 0.005 * 3.5 * 3.5 * 0.85;
    }
    c->bulkhead_area_m2 = 0.05;
    c->bulkhead_cd = 0.6;
    c->vent_chamber = 0;
    c->vent_count = 8;
    c->vent_area_min_m2 = 0.0;
    c->vent_area_max_m2 = 1.0;
    c->vent_cd = 0.6;
    c->has_leakage = 1;
    c->leakage_area_m2 = 0.01;
    c->has_inlet = 1;
    c->inlet_area_m2 = 0.1;
    c->inlet_cd = 0.6;
    c->inlet_chamber = 0;
    c->frame_tube_diameter_m = 0.2;
    c->frame_pressure_Pa = 0.3e5;
    c->fabric_thickness_m = 0.001;
    c->funnel_slope = 1.0;
    s->ambient = (cu_ambient){101325.0, 293.15, 9.81, 1.4, 287.05};
    s->impactor.shape = CU_SHAPE_SPHERE;
    s->impactor.mass_kg = body_kg;
    s->impactor.radius_m = 0.3;
    s->drop_kind = CU_DROP_VELOCITY;
    s->drop_value = s->impact_velocity_m_s = v_m_s;
    s->ground_friction = 0.3;
    s->vent_area_m2 = vent_m2;
    s->solver = (cu_solver_opts){CU_METHOD_RK8PD, 1e-8, 200000, 2.0, 1e-3, 0, 10.0};
    s->outputs = CU_OUT_SUMMARY;
}

/* Remove every flow path: a conservative system. */
static inline void phys_seal(cu_scene *s)
{
    s->vent_area_m2 = 0.0;
    s->cushion.has_leakage = 0;
    s->cushion.has_inlet = 0;
    s->cushion.bulkhead_area_m2 = 0.0;
}

#endif
