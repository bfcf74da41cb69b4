/* test_config.c -- scene and cushion loading: bundled cases, defaults, every key form, bad input. */
#include <math.h>
#include <string.h>
#include <sys/stat.h>

#include "bad_inputs.h"
#include "config.h"
#include "config_load.h"
#include "solver.h"
#include "tst.h"
#include "yamlio.h"

#define PI 3.14159265358979323846

static int load_scene(const char *path, cu_scene *s)
{
    cu_error e;
    if (cu_scene_load(path, s, &e) != CU_OK) {
        char b[2048];
        cu_error_format(&e, b, sizeof b);
        tst_fail(__FILE__, __LINE__, "%s: %s", path, b);
        return -1;
    }
    return 0;
}

/* A scene and its cushion written into a fresh directory of the test run. */
static void write_case(const char *name, const char *scene, const char *cushion, char *scene_path, size_t size)
{
    char dir[1024], p[1200];
    snprintf(dir, sizeof dir, "%s/cfg-ok-%s", tst_tmpdir(), name);
    CHECK(mkdir(dir, 0777) == 0);
    snprintf(p, sizeof p, "%s/cushion.yaml", dir);
    if (cushion)
        CHECK(bad_write_file(p, cushion) == 0);
    snprintf(scene_path, size, "%s/scene.yaml", dir);
    CHECK(bad_write_file(scene_path, scene) == 0);
}

TEST(config_defaults)
{
    cu_ambient a;
    cu_ambient_default(&a);
    CHECK_NEAR(a.pressure_Pa, 101325.0, 0);
    CHECK_NEAR(a.temperature_K, 293.15, 0);
    CHECK_NEAR(a.gravity_m_s2, 9.81, 0);
    CHECK_NEAR(a.gamma, 1.4, 0);
    CHECK_NEAR(a.gas_constant_J_kgK, 287.05, 0);
    cu_solver_opts o;
    cu_solver_default(&o);
    CHECK_INT(o.method, CU_METHOD_AUTO);
    CHECK_NEAR(o.rtol, 1e-8, 0);
    CHECK_INT(o.max_steps, 200000);
    CHECK_NEAR(o.max_time_s, 2.0, 0);
    CHECK_NEAR(o.max_step_s, 2e-3, 0);
    CHECK_INT(o.max_step_auto, 1);
    CHECK_NEAR(o.flow_reg_dp_Pa, 10.0, 0);
}

/* The step cap (docs/model.md, Sec. 8): unchanged at rtol 1e-7 and tighter; looser, an explicit
 * Runge-Kutta run with the default max_step gets both caps widened by (rtol/1e-7)^(1/6); a
 * max_step the scene gives, and the implicit methods, keep the old cap. */
TEST(config_step_cap_widens_only_for_a_default_max_step_and_explicit_methods)
{
    cu_solver_opts o;
    cu_solver_default(&o);
    const double H = 1.7, v = 16.75, T50 = 0.02 * H / v; /* 2.03 ms */
    CHECK_NEAR(cu_solver_step_cap_s(&o, CU_METHOD_AUTO, H, v), 2e-3, 0);
    o.rtol = 1e-10;
    CHECK_REL(cu_solver_step_cap_s(&o, CU_METHOD_RK8PD, H, v), T50 * pow(1e-2, 1.0 / 8.0), 1e-14);
    o.rtol = 1e-7;
    CHECK_NEAR(cu_solver_step_cap_s(&o, CU_METHOD_RK8PD, H, v), 2e-3, 0);
    o.rtol = 1e-6;
    CHECK_REL(cu_solver_step_cap_s(&o, CU_METHOD_RK8PD, H, v), 2e-3 * pow(10.0, 1.0 / 6.0), 1e-14);
    o.rtol = 1e-4; /* widened 1000^(1/6) = sqrt(10) times */
    CHECK_REL(cu_solver_step_cap_s(&o, CU_METHOD_AUTO, H, v), 2e-3 * sqrt(10.0), 1e-14);
    CHECK_REL(cu_solver_step_cap_s(&o, CU_METHOD_RKF45, H, 1.0), 2e-3 * sqrt(10.0), 1e-14); /* max_step x sqrt(10) governs */
    CHECK_NEAR(cu_solver_step_cap_s(&o, CU_METHOD_BSIMP, H, v), 2e-3, 0);
    CHECK_NEAR(cu_solver_step_cap_s(&o, CU_METHOD_MSADAMS, H, v), 2e-3, 0);
    o.max_step_auto = 0;
    CHECK_NEAR(cu_solver_step_cap_s(&o, CU_METHOD_RK8PD, H, v), 2e-3, 0);
    CHECK_REL(cu_solver_step_cap_s(&o, CU_METHOD_RK8PD, H, 40.0), 0.02 * H / 40.0, 1e-14);

    /* the flag as the YAML sets it: a given max_step is a hard cap */
    const char *docs[2] = {"solver: {rtol: 1e-4}\n", "solver: {rtol: 1e-4, max_step: 2 ms}\n"};
    for (int k = 0; k < 2; k++) {
        cu_ydoc *d = NULL;
        cu_error e;
        cu_error_clear(&e);
        cu_solver_opts p;
        cu_solver_default(&p);
        CHECK_INT(cu_yaml_load_string(docs[k], strlen(docs[k]), "solver.yaml", &d, &e), CU_OK);
        if (!d)
            continue;
        cu_ynode root = cu_yaml_root(d), sn = cu_ymap_find(&root, "solver");
        CHECK_INT(cu_solver_from_node(&sn, &p, &e), CU_OK);
        CHECK_INT(p.max_step_auto, k == 0);
        CHECK_NEAR(cu_solver_step_cap_s(&p, CU_METHOD_AUTO, H, v), k == 0 ? 2e-3 * sqrt(10.0) : 2e-3, 1e-15);
        cu_yaml_free(d);
    }
}

TEST(config_method_names_round_trip)
{
    const char *names[] = {"auto", "rk8pd", "rkck", "rkf45", "msadams", "msbdf", "rk4imp", "bsimp"};
    CHECK_INT(CU_METHOD_COUNT, 8);
    for (int i = 0; i < CU_METHOD_COUNT; i++) {
        cu_method m = CU_METHOD_COUNT;
        CHECK(!strcmp(cu_method_name((cu_method)i), names[i]));
        CHECK(cu_method_from_name(names[i], &m) == 0);
        CHECK_INT(m, i);
    }
    cu_method m = CU_METHOD_RKCK;
    CHECK(cu_method_from_name("euler", &m) == -1);
    CHECK_INT(m, CU_METHOD_RKCK);
    CHECK(!strcmp(cu_method_name(CU_METHOD_COUNT), "unknown"));
}

TEST(config_drop_impact_velocity)
{
    CHECK_REL(cu_drop_impact_velocity(CU_DROP_HEIGHT, 16.0, 1.7, 9.81), sqrt(2.0 * 9.81 * 14.3), 1e-15);
    CHECK_REL(cu_drop_impact_velocity(CU_DROP_HEIGHT_ABOVE_TOP, 14.3, 1.7, 9.81), sqrt(2.0 * 9.81 * 14.3), 1e-15);
    CHECK_NEAR(cu_drop_impact_velocity(CU_DROP_VELOCITY, 17.7, 1.7, 9.81), 17.7, 0);
    CHECK_REL(cu_drop_impact_velocity(CU_DROP_HEIGHT, 5.0, 0.0, 1.62), sqrt(2.0 * 1.62 * 5.0), 1e-15);
    CHECK_NEAR(cu_drop_impact_velocity(CU_DROP_HEIGHT, 1.7, 1.7, 9.81), 0.0, 0);
    CHECK(isnan(cu_drop_impact_velocity(CU_DROP_HEIGHT, 1.0, 1.7, 9.81)));
    CHECK(isnan(cu_drop_impact_velocity(CU_DROP_HEIGHT_ABOVE_TOP, 1.0, 1.7, 0.0)));
}

TEST(config_sp16_central_150kg)
{
    cu_scene s;
    if (load_scene("cases/sp16/central-150kg-16m.yaml", &s))
        return;
    CHECK(!strcmp(s.name, "central impact, 150 kg from 16 m, passive vents"));
    CHECK(!strcmp(s.path, "cases/sp16/central-150kg-16m.yaml"));
    CHECK(!strcmp(s.cushion_path, "cases/sp16/cushion.yaml"));
    CHECK_REL(s.impact_velocity_m_s, sqrt(2.0 * 9.81 * 14.3), 1e-12);
    CHECK_INT(s.drop_kind, CU_DROP_HEIGHT);
    CHECK_NEAR(s.drop_value, 16.0, 0);
    CHECK_NEAR(s.horizontal_velocity_m_s, 0.0, 0);
    CHECK_INT(s.impactor.shape, CU_SHAPE_SPHERE);
    CHECK_NEAR(s.impactor.mass_kg, 150.0, 0);
    CHECK_NEAR(s.impactor.radius_m, 0.3, 0);
    CHECK_NEAR(s.vent_area_m2, 0.3, 0);
    CHECK_NEAR(s.pos_x_m, 0.0, 0);
    CHECK_NEAR(s.pos_y_m, 0.0, 0);
    CHECK_NEAR(s.ground_slope_rad, 0.0, 0);
    CHECK_NEAR(s.ground_friction, 0.3, 0);
    CHECK_INT(s.outputs, CU_OUT_SUMMARY | CU_OUT_TIMESERIES);
    CHECK_INT(s.solver.method, CU_METHOD_AUTO);
    CHECK_NEAR(s.solver.rtol, 1e-8, 0);
    CHECK_INT(s.solver.max_steps, 200000);
    CHECK_NEAR(s.ambient.pressure_Pa, 101325.0, 0);
    CHECK_REL(s.ambient.temperature_K, 293.15, 1e-15);
    CHECK_NEAR(s.ambient.gravity_m_s2, 9.81, 0);

    const cu_cushion *c = &s.cushion;
    CHECK(!strcmp(c->name, "SP 16 example"));
    CHECK(!strcmp(c->manufacturer, ""));
    CHECK_NEAR(c->width_m, 3.5, 0);
    CHECK_NEAR(c->length_m, 3.5, 0);
    CHECK_NEAR(c->height_m, 1.7, 0);
    CHECK_NEAR(c->mass_kg, 44.0, 0);
    CHECK_INT(c->n_chambers, 2);
    CHECK(!strcmp(c->chamber[0].name, "upper"));
    CHECK(!strcmp(c->chamber[1].name, "lower"));
    CHECK_NEAR(c->chamber[0].height_m, 0.85, 0);
    CHECK_NEAR(c->chamber[1].height_m, 0.85, 0);
    CHECK_REL(c->chamber[1].dead_volume_m3, 0.005 * 3.5 * 3.5 * 0.85, 1e-12);
    CHECK_NEAR(c->bulkhead_area_m2, 0.05, 0);
    CHECK_NEAR(c->bulkhead_cd, 0.6, 0);
    CHECK_INT(c->vent_chamber, 0);
    CHECK_INT(c->vent_count, 8);
    CHECK_NEAR(c->vent_area_min_m2, 0.0, 0);
    CHECK_NEAR(c->vent_area_max_m2, 1.0, 0);
    CHECK_NEAR(c->vent_cd, 0.6, 0);
    CHECK_INT(c->has_leakage, 1);
    CHECK_NEAR(c->leakage_area_m2, 0.01, 0);
    CHECK_INT(c->has_inlet, 1);
    CHECK_NEAR(c->inlet_area_m2, 0.1, 0);
    CHECK_NEAR(c->inlet_cd, 0.6, 0);
    CHECK_INT(c->inlet_chamber, 0);
    CHECK_NEAR(c->frame_tube_diameter_m, 0.2, 0);
    CHECK_REL(c->frame_pressure_Pa, 30000.0, 1e-15);
    CHECK_NEAR(c->initial_overpressure_Pa, 0.0, 0);
    CHECK_NEAR(c->fabric_thickness_m, 1e-3, 0);
    CHECK_NEAR(c->funnel_slope, 1.54, 0); /* calibrated to the full-scale FEM (docs/fem-comparison.md) */
}

TEST(config_sp16_other_scenes)
{
    cu_scene s;
    if (!load_scene("cases/sp16/central-75kg-16m.yaml", &s)) {
        CHECK_NEAR(s.impactor.mass_kg, 75.0, 0);
        CHECK_INT(s.outputs, CU_OUT_SUMMARY);
        CHECK_REL(s.impact_velocity_m_s, sqrt(2.0 * 9.81 * 14.3), 1e-12);
    }
    if (!load_scene("cases/sp16/central-50kg-16m.yaml", &s))
        CHECK_NEAR(s.impactor.mass_kg, 50.0, 0);
    if (!load_scene("cases/sp16/plate-150kg-16m.yaml", &s)) {
        CHECK_INT(s.impactor.shape, CU_SHAPE_PLATE);
        CHECK_NEAR(s.impactor.width_m, 0.5, 0);
        CHECK_NEAR(s.impactor.length_m, 0.5, 0);
        CHECK_NEAR(s.impactor.mass_kg, 150.0, 0);
    }
    if (!load_scene("cases/sp16/offcentre-150kg-16m.yaml", &s)) {
        CHECK_REL(s.pos_x_m, 0.25, 1e-15);
        CHECK_NEAR(s.pos_y_m, 0.0, 0);
    }
    if (!load_scene("cases/sp16/wall-75kg-16m.yaml", &s)) {
        CHECK_REL(s.pos_x_m, 1.75 - 0.25, 1e-15);
        CHECK_NEAR(s.pos_y_m, 0.0, 0);
        CHECK_NEAR(s.impactor.mass_kg, 75.0, 0);
    }
    if (!load_scene("cases/sp16/vents-closed-150kg-16m.yaml", &s))
        CHECK_NEAR(s.vent_area_m2, 0.0, 0);
}

TEST(config_demonstrator_scenes)
{
    const char *masses[] = {"5.7", "10.7"};
    const char *speeds[] = {"3", "5.5", "7"};
    const double mval[] = {5.7, 10.7}, vval[] = {3.0, 5.5, 7.0};
    int loaded = 0;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 3; j++)
            for (int open = 0; open < 2; open++) {
                char p[256];
                snprintf(p, sizeof p, "cases/demonstrator/m%s-v%s-%s.yaml", masses[i], speeds[j],
                         open ? "open" : "closed");
                cu_scene s;
                if (load_scene(p, &s))
                    continue;
                loaded++;
                CHECK_NEAR(s.impactor.mass_kg, mval[i], 1e-12);
                CHECK_NEAR(s.impactor.radius_m, 0.1, 0);
                CHECK_INT(s.drop_kind, CU_DROP_VELOCITY);
                CHECK_NEAR(s.impact_velocity_m_s, vval[j], 1e-12);
                CHECK_NEAR(s.vent_area_m2, open ? 0.08 : 0.0, 1e-15);
                CHECK_NEAR(s.cushion.width_m, 1.75, 0);
                CHECK_NEAR(s.cushion.height_m, 0.85, 0);
                CHECK_NEAR(s.cushion.mass_kg, 19.2, 1e-12);
                CHECK_INT(s.cushion.n_chambers, 2);
                CHECK_NEAR(s.cushion.chamber[0].height_m, 0.425, 0);
                CHECK_INT(s.cushion.vent_count, 8);
                CHECK_NEAR(s.cushion.frame_tube_diameter_m, 0.1, 0);
                CHECK_INT(s.cushion.has_inlet, 0);
                CHECK_INT(s.cushion.has_leakage, 1);
                CHECK_NEAR(s.cushion.leakage_area_m2, 0.003, 0);
            }
    CHECK_INT(loaded, 12);
}

TEST(config_cushion_load_fills_ambient)
{
    cu_cushion c;
    cu_ambient a;
    cu_error e;
    CHECK(cu_cushion_load("cases/demonstrator/cushion.yaml", &c, &a, &e) == CU_OK);
    CHECK_NEAR(c.bulkhead_area_m2, 0.02, 0);
    CHECK_NEAR(c.vent_area_max_m2, 0.08, 0);
    CHECK_REL(a.temperature_K, 293.15, 1e-15);
    CHECK_NEAR(a.gamma, 1.4, 0);
    CHECK(cu_cushion_load("cases/sp16/cushion.yaml", &c, NULL, &e) == CU_OK);
    CHECK_NEAR(c.width_m, 3.5, 0);
    /* a scene is not a cushion file */
    CHECK(cu_cushion_load("cases/sp16/central-150kg-16m.yaml", &c, NULL, &e) == CU_EINPUT);
    CHECK(!strcmp(e.field, "scene"));
    CHECK(strstr(e.message, "unknown key 'scene'") != NULL);
}

TEST(config_inline_cushion_and_key_forms)
{
    char path[1200];
    write_case("inline",
               "scene:\n"
               "  cushion:\n"
               "    name: one chamber\n"
               "    manufacturer: ACME\n"
               "    size: {width: 2 m, length: 3 m, height: 100 cm}\n"
               "    mass: 20000 g\n"
               "    chambers: [{name: main, height: 1 m, dead_volume: 30 L}]\n"
               "    vents: {chamber: main, count: 2, area: {min: 100 cm^2, max: 500 cm^2}, discharge_coefficient: 65 %}\n"
               "    inlet_valves: {area: 0.02 m^2, discharge_coefficient: 0.7}\n"
               "    frame: {tube_diameter: 15 cm, pressure: 25 kPa}\n"
               "    initial_overpressure: 500 Pa\n"
               "    fabric_thickness: 2 mm\n"
               "    top_sheet: {funnel_slope: 0.5}\n"
               "  impactor: {shape: plate, mass: 80 kg, width: 40 cm, length: 0.6 m}\n"
               "  drop: {height_above_top: 5 m, horizontal_velocity: 2 m/s}\n"
               "  vents: {opening: 25 %}\n"
               "  position: {x: -0.5 m, y: 40 cm}\n"
               "  ground: {slope: 5 deg, friction: 0.5}\n"
               "  ambient: {pressure: 0.95 bar, temperature: 30 degC, gravity: 9.80665, gamma: 1.39, gas_constant: 287 J/(kg*K)}\n"
               "  solver: {method: msbdf, rtol: 1e-6, max_steps: 5000, max_time: 500 ms, max_step: 0.1 ms, flow_regularisation: 0.05 kPa}\n"
               "  outputs: [timeseries]\n",
               NULL, path, sizeof path);
    cu_scene s;
    if (load_scene(path, &s))
        return;
    CHECK(!strcmp(s.name, "scene")); /* default: the file name without extension */
    CHECK(!strcmp(s.cushion_path, ""));
    const cu_cushion *c = &s.cushion;
    CHECK(!strcmp(c->manufacturer, "ACME"));
    CHECK_INT(c->n_chambers, 1);
    CHECK_NEAR(c->height_m, 1.0, 1e-15);
    CHECK_NEAR(c->mass_kg, 20.0, 1e-12);
    CHECK_NEAR(c->chamber[0].dead_volume_m3, 0.03, 1e-15);
    CHECK_NEAR(c->bulkhead_area_m2, 0.0, 0);
    CHECK_NEAR(c->vent_area_min_m2, 0.01, 1e-15);
    CHECK_NEAR(c->vent_area_max_m2, 0.05, 1e-15);
    CHECK_NEAR(c->vent_cd, 0.65, 1e-15);
    CHECK_INT(c->has_leakage, 0);
    CHECK_INT(c->has_inlet, 1);
    CHECK_NEAR(c->inlet_cd, 0.7, 0);
    CHECK_INT(c->inlet_chamber, 0);
    CHECK_NEAR(c->frame_pressure_Pa, 25000.0, 1e-9);
    CHECK_NEAR(c->initial_overpressure_Pa, 500.0, 0);
    CHECK_NEAR(c->fabric_thickness_m, 0.002, 1e-15);
    CHECK_NEAR(c->funnel_slope, 0.5, 0);
    CHECK_INT(s.impactor.shape, CU_SHAPE_PLATE);
    CHECK_NEAR(s.impactor.width_m, 0.4, 1e-15);
    CHECK_INT(s.drop_kind, CU_DROP_HEIGHT_ABOVE_TOP);
    CHECK_REL(s.impact_velocity_m_s, sqrt(2.0 * 9.80665 * 5.0), 1e-12);
    CHECK_NEAR(s.horizontal_velocity_m_s, 2.0, 0);
    CHECK_NEAR(s.vent_area_m2, 0.01 + 0.25 * 0.04, 1e-15);
    CHECK_NEAR(s.pos_x_m, -0.5, 0);
    CHECK_NEAR(s.pos_y_m, 0.4, 1e-15);
    CHECK_REL(s.ground_slope_rad, 5.0 * PI / 180.0, 1e-15);
    CHECK_NEAR(s.ground_friction, 0.5, 0);
    CHECK_NEAR(s.ambient.pressure_Pa, 95000.0, 1e-9);
    CHECK_REL(s.ambient.temperature_K, 303.15, 1e-15);
    CHECK_NEAR(s.ambient.gamma, 1.39, 0);
    CHECK_NEAR(s.ambient.gas_constant_J_kgK, 287.0, 0);
    CHECK_INT(s.solver.method, CU_METHOD_MSBDF);
    CHECK_NEAR(s.solver.rtol, 1e-6, 0);
    CHECK_INT(s.solver.max_steps, 5000);
    CHECK_NEAR(s.solver.max_time_s, 0.5, 1e-15);
    CHECK_NEAR(s.solver.max_step_s, 1e-4, 1e-18);
    CHECK_NEAR(s.solver.flow_reg_dp_Pa, 50.0, 1e-12);
    CHECK_INT(s.outputs, CU_OUT_TIMESERIES);
}

TEST(config_scene_ambient_overrides_cushion_file_key_by_key)
{
    char path[1200];
    write_case("ambient", S1 S2 S3 S4 S5 S6 "  ambient: {pressure: 90 kPa}\n",
               GOOD_CUSHION "ambient: {pressure: 95 kPa, temperature: 30 degC, gravity: 9.8 m/s^2}\n", path,
               sizeof path);
    cu_scene s;
    if (load_scene(path, &s))
        return;
    CHECK_NEAR(s.ambient.pressure_Pa, 90000.0, 1e-9);       /* scene */
    CHECK_REL(s.ambient.temperature_K, 303.15, 1e-15);      /* cushion file */
    CHECK_NEAR(s.ambient.gravity_m_s2, 9.8, 0);             /* cushion file */
    CHECK_NEAR(s.ambient.gamma, 1.4, 0);                    /* default */
    CHECK_REL(s.impact_velocity_m_s, sqrt(2.0 * 9.8 * 14.3), 1e-12);
    CHECK(strstr(s.cushion_path, "/cfg-ok-ambient/cushion.yaml") != NULL);
    CHECK(!strcmp(s.name, "bad input test"));
}

TEST(config_position_forms)
{
    struct {
        const char *yaml;
        double x, y;
    } cases[] = {
        {"centre", 0, 0},
        {"center", 0, 0},
        {"{offset: 25 cm}", 0.25, 0},
        {"{offset: 25 cm, direction: left}", -0.25, 0},
        {"{offset: 0.5 m, direction: back}", 0, 0.5},
        {"{offset: 0.5 m, direction: front}", 0, -0.5},
        {"{from_wall: 25 cm}", 1.5, 0},
        {"{from_wall: 25 cm, wall: left}", -1.5, 0},
        {"{from_wall: 1 m, wall: back}", 0, 0.75},
        {"{from_wall: 1 m, wall: front}", 0, -0.75},
        {"{from_wall: 0 m, wall: right}", 1.75, 0},
        {"{x: 0.3 m, y: -0.2 m}", 0.3, -0.2},
        {"{y: 1 m}", 0, 1.0},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char scene[1024], name[32], path[1200];
        snprintf(scene, sizeof scene, GOOD_SCENE "  position: %s\n", cases[i].yaml);
        snprintf(name, sizeof name, "pos%zu", i);
        write_case(name, scene, GOOD_CUSHION, path, sizeof path);
        cu_scene s;
        if (load_scene(path, &s))
            continue;
        if (fabs(s.pos_x_m - cases[i].x) > 1e-12 || fabs(s.pos_y_m - cases[i].y) > 1e-12)
            tst_fail(__FILE__, __LINE__, "position %s -> (%g, %g), expected (%g, %g)", cases[i].yaml, s.pos_x_m,
                     s.pos_y_m, cases[i].x, cases[i].y);
    }
    /* the same forms through the public position API */
    cu_cushion c;
    memset(&c, 0, sizeof c);
    c.width_m = 2.0;
    c.length_m = 1.0;
    cu_position p = {CU_POS_FROM_WALL, CU_SIDE_BACK, 0.2, 0, 0};
    double x, y;
    CHECK(cu_position_resolve(&p, &c, &x, &y) == 0);
    CHECK_NEAR(y, 0.3, 1e-15);
    p.distance_m = 1.2; /* farther from the back wall than the cushion is long */
    CHECK(cu_position_resolve(&p, &c, &x, &y) == -1);
    char d[128];
    p.distance_m = 0.25;
    cu_position_describe(&p, d, sizeof d);
    CHECK(!strcmp(d, "25 cm from the back wall"));
}

TEST(config_fixed_vents_need_no_setting)
{
    char path[1200];
    write_case("fixedvents", S1 S2 S3 S4 S5,
               "cushion:\n  name: c\n  size: {width: 3 m, length: 3 m, height: 1.5 m}\n  mass: 40 kg\n"
               "  chambers:\n    - {name: main, height: 1.5 m}\n"
               "  vents: {chamber: main, count: 4, area: {min: 0.2 m^2, max: 0.2 m^2}, discharge_coefficient: 0.6}\n"
               "  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}\n",
               path, sizeof path);
    cu_scene s;
    if (load_scene(path, &s))
        return;
    CHECK_NEAR(s.vent_area_m2, 0.2, 0);
    CHECK_INT(s.cushion.has_inlet, 0);
    CHECK_INT(s.cushion.has_leakage, 0);
    CHECK_REL(s.cushion.chamber[0].dead_volume_m3, 0.005 * 3 * 3 * 1.5, 1e-12);
}

TEST(config_bad_inputs_through_library)
{
    for (int i = 0; i < n_bad_cases; i++) {
        const bad_case *c = &bad_cases[i];
        char dir[1024], scene[1200], want_file[1200];
        if (bad_setup(c, "cfg", dir, sizeof dir)) {
            tst_fail(__FILE__, __LINE__, "%s: cannot write the case files", c->name);
            continue;
        }
        snprintf(scene, sizeof scene, "%s/scene.yaml", dir);
        snprintf(want_file, sizeof want_file, "%s/%s", dir, c->in_cushion ? "cushion.yaml" : "scene.yaml");
        int col = bad_expected_column(c);
        if (col <= 0)
            tst_fail(__FILE__, __LINE__, "%s: marker not found in the case text", c->name);
        cu_scene s;
        cu_error e;
        cu_status st = cu_scene_load(scene, &s, &e);
        char got[2048];
        cu_error_format(&e, got, sizeof got);
        if (st != CU_EINPUT) {
            tst_fail(__FILE__, __LINE__, "%s: status %d, expected CU_EINPUT (%s)", c->name, (int)st, got);
            continue;
        }
        if (strcmp(e.file, want_file) || e.line != c->line || e.column != col || strcmp(e.field, c->field) ||
            !strstr(e.message, c->message))
            tst_fail(__FILE__, __LINE__, "%s: got \"%s\", expected %s:%d:%d field '%s' with \"%s\"", c->name, got,
                     want_file, c->line, col, c->field, c->message);
        CHECK(e.line > 0 && e.column > 0);
    }
}

TEST(config_yaml_layer)
{
    const char *text = "a:\n  b: [1, {c: 2 m}]\n  flag: true\n  n: null\n  s: 'x y'\n";
    cu_ydoc *d;
    cu_error e;
    CHECK(cu_yaml_load_string(text, strlen(text), "mem.yaml", &d, &e) == CU_OK);
    if (!d)
        return;
    cu_ynode root = cu_yaml_root(d), a, b;
    CHECK(cu_ymap_get(&root, "a", CU_REQUIRED, &a, &e) == CU_OK);
    CHECK(!strcmp(a.path, "a"));
    CHECK_INT(cu_ymap_size(&a), 4);
    CHECK(cu_ymap_get(&a, "b", CU_REQUIRED, &b, &e) == CU_OK);
    CHECK_INT(cu_ynode_kind(&b), CU_YSEQUENCE);
    CHECK_INT(cu_yseq_size(&b), 2);
    cu_ynode b1 = cu_yseq_item(&b, 1);
    CHECK(!strcmp(b1.path, "a.b[1]"));
    double len = 0;
    CHECK(cu_ymap_quantity(&b1, "c", CU_REQUIRED, CU_DIM_LENGTH, CU_POSITIVE, &len, &e) == CU_OK);
    CHECK_NEAR(len, 2.0, 0);
    CHECK(cu_ymap_quantity(&b1, "c", CU_REQUIRED, CU_DIM_MASS, CU_POSITIVE, &len, &e) == CU_EINPUT);
    CHECK(!strcmp(e.field, "a.b[1].c"));
    CHECK_INT(e.line, 2);
    CHECK_INT(e.column, 14);
    long n = 0;
    cu_ynode b0 = cu_yseq_item(&b, 0);
    CHECK(cu_ynode_int(&b0, 0, 10, &n, &e) == CU_OK);
    CHECK_INT(n, 1);
    CHECK(cu_ynode_int(&b0, 2, 10, &n, &e) == CU_EINPUT);
    CHECK(strstr(e.message, "expected an integer in [2, 10], got '1'") != NULL);
    int flag = 0;
    CHECK(cu_ymap_bool(&a, "flag", CU_REQUIRED, &flag, &e) == CU_OK);
    CHECK_INT(flag, 1);
    CHECK(cu_ymap_bool(&a, "s", CU_REQUIRED, &flag, &e) == CU_EINPUT);
    /* a null value is absent for optional keys and an error for required ones */
    double keep = 42.0;
    CHECK(cu_ymap_number(&a, "n", CU_OPTIONAL, CU_ANY, &keep, &e) == CU_OK);
    CHECK_NEAR(keep, 42.0, 0);
    CHECK(cu_ymap_number(&a, "n", CU_REQUIRED, CU_ANY, &keep, &e) == CU_EINPUT);
    CHECK(strstr(e.message, "has no value") != NULL);
    char s[8];
    CHECK(cu_ymap_string(&a, "s", CU_REQUIRED, s, sizeof s, &e) == CU_OK);
    CHECK(!strcmp(s, "x y"));
    CHECK(cu_ymap_string(&a, "s", CU_REQUIRED, s, 3, &e) == CU_EINPUT);
    static const char *const only_b[] = {"b", NULL};
    CHECK(cu_ymap_check_keys(&a, only_b, &e) == CU_EINPUT);
    CHECK(!strcmp(e.field, "a.flag"));
    CHECK_INT(e.line, 3);
    CHECK_INT(e.column, 3);
    static const char *const one[] = {"flag", "s", NULL};
    int which;
    CHECK(cu_ymap_one_of(&a, one, CU_REQUIRED, &which, &e) == CU_EINPUT);
    static const char *const none[] = {"p", "q", NULL};
    CHECK(cu_ymap_one_of(&a, none, CU_OPTIONAL, &which, &e) == CU_OK);
    CHECK_INT(which, -1);
    CHECK(cu_ymap_one_of(&a, none, CU_REQUIRED, &which, &e) == CU_EINPUT);
    cu_ynode missing = cu_ymap_find(&a, "zzz");
    CHECK_INT(cu_ynode_kind(&missing), CU_YABSENT);
    CHECK(!strcmp(missing.path, "a.zzz"));
    CHECK_INT(missing.line, a.line);
    cu_yaml_free(d);

    const char *multi = "a: 1\n---\nb: 2\n";
    CHECK(cu_yaml_load_string(multi, strlen(multi), "multi.yaml", &d, &e) == CU_EINPUT);
    CHECK_INT(e.line, 2);
    const char *cyc = "a: &x\n  b: *x\n";
    CHECK(cu_yaml_load_string(cyc, strlen(cyc), "cyc.yaml", &d, &e) == CU_EINPUT);
    CHECK(strstr(e.message, "alias") != NULL);
    const char *badkey = "? [1, 2]\n: 3\n";
    CHECK(cu_yaml_load_string(badkey, strlen(badkey), "key.yaml", &d, &e) == CU_EINPUT);
    CHECK(strstr(e.message, "plain text") != NULL);

    CHECK(cu_yaml_load("/nonexistent/dir/x.yaml", NULL, &d, &e) == CU_EINPUT);
    CHECK(!strcmp(e.file, "/nonexistent/dir/x.yaml"));
    CHECK(strstr(e.message, "cannot read") != NULL);

    char out[64];
    CHECK(cu_yaml_resolve_path("cases/sp16/scene.yaml", "cushion.yaml", out, sizeof out) == 0);
    CHECK(!strcmp(out, "cases/sp16/cushion.yaml"));
    CHECK(cu_yaml_resolve_path("scene.yaml", "cushion.yaml", out, sizeof out) == 0);
    CHECK(!strcmp(out, "cushion.yaml"));
    CHECK(cu_yaml_resolve_path("a/scene.yaml", "/abs/c.yaml", out, sizeof out) == 0);
    CHECK(!strcmp(out, "/abs/c.yaml"));
    CHECK(cu_yaml_resolve_path("a/scene.yaml", "cushion.yaml", out, 8) == -1);
}
