/* scene_util.h -- loading a scene file in a test: a failure is a test failure with the reason. */
#ifndef SCENE_UTIL_H
#define SCENE_UTIL_H

#include <stdio.h>
#include <string.h>

#include "config.h"
#include "tst.h"

static inline int tst_load_scene(const char *path, cu_scene *s)
{
    cu_error e;
    cu_error_clear(&e);
    if (cu_scene_load(path, s, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "cannot load %s: %s", path, e.message);
        return -1;
    }
    return 0;
}

/* An SP 16 style impact built in code: the cushion file, a sphere of 0.3 m radius and mass_kg
 * dropped from 16 m (its lowest point above the ground), ground friction 0.3, passive vents
 * vent_m2, the default solver, a summary only; slope > 0 replaces the cushion's funnel slope. */
static inline int tst_sp16_sphere_scene(cu_scene *s, const char *cushion, const char *name, double mass_kg,
                                        double vent_m2, double slope)
{
    memset(s, 0, sizeof *s);
    cu_error err;
    cu_error_clear(&err);
    if (cu_cushion_load(cushion, &s->cushion, &s->ambient, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "cannot load %s: %s", cushion, err.message);
        return -1;
    }
    if (slope > 0)
        s->cushion.funnel_slope = slope;
    snprintf(s->name, sizeof s->name, "%s", name);
    s->impactor.shape = CU_SHAPE_SPHERE;
    s->impactor.mass_kg = mass_kg;
    s->impactor.radius_m = 0.3;
    s->drop_kind = CU_DROP_HEIGHT;
    s->drop_value = 16.0;
    s->impact_velocity_m_s = cu_drop_impact_velocity(CU_DROP_HEIGHT, 16.0, s->cushion.height_m, s->ambient.gravity_m_s2);
    s->ground_friction = 0.3;
    s->vent_area_m2 = vent_m2;
    cu_solver_default(&s->solver);
    s->outputs = CU_OUT_SUMMARY;
    return 0;
}

#endif
