/* bad_inputs.h -- broken scene and cushion files shared by test_config.c (through the library)
 * and test_cli_input.c (through `cushion simulate`).
 *
 * Each case is a scene file and a cushion file written side by side into a fresh directory.
 * The expected error position is given as a line and a marker: the error's column is where the
 * marker first occurs on that line (or an explicit column), so the tables below can be read
 * against the YAML text without counting characters.
 */
#ifndef BAD_INPUTS_H
#define BAD_INPUTS_H

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "tst.h"

#define GOOD_CUSHION                                                                                \
    "cushion:\n"                                                                                    \
    "  name: test cushion\n"                                                                        \
    "  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}\n"                                       \
    "  mass: 55 kg\n"                                                                               \
    "  chambers:\n"                                                                                 \
    "    - {name: upper, height: 0.85 m}\n"                                                         \
    "    - {name: lower, height: 0.85 m}\n"                                                         \
    "  bulkhead: {opening_area: 0.05 m^2, discharge_coefficient: 0.6}\n"                           \
    "  vents: {chamber: upper, count: 8, area: {min: 0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.6}\n" \
    "  leakage: {effective_area: 0.01 m^2}\n"                                                      \
    "  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}\n"

/* The good scene, line by line (line numbers in the comments). */
#define S1 "scene:\n"                                                  /* 1 */
#define S2 "  name: bad input test\n"                                  /* 2 */
#define S3 "  cushion: cushion.yaml\n"                                 /* 3 */
#define S4 "  impactor: {shape: sphere, mass: 150 kg, radius: 0.3 m}\n" /* 4 */
#define S5 "  drop: {height: 16 m}\n"                                  /* 5 */
#define S6 "  vents: {area: 0.3 m^2}\n"                                /* 6 */
#define GOOD_SCENE S1 S2 S3 S4 S5 S6

typedef struct {
    const char *name;
    const char *scene;   /* scene.yaml */
    const char *cushion; /* cushion.yaml */
    int in_cushion;      /* 1: the error is in cushion.yaml, 0: in scene.yaml */
    int line;
    const char *marker;  /* column = first occurrence on that line + 1 ... */
    int column;          /* ... or this, when marker is NULL */
    const char *field;   /* "" when the error is about no field */
    const char *message; /* part of the message */
} bad_case;

static const bad_case bad_cases[] = {
    {"missing_key_flow", S1 S2 S3 "  impactor: {shape: sphere, radius: 0.3 m}\n" S5 S6, GOOD_CUSHION, 0, 4,
     "{shape", 0, "scene.impactor.mass", "missing required key 'mass' (expected a mass (kg))"},
    {"missing_key_block", S1 S2 S3 S4 S6, GOOD_CUSHION, 0, 2, "name", 0, "scene.drop",
     "missing required key 'drop'"},
    {"unknown_key", S1 S2 S3 "  impactor: {shape: sphere, mass: 150 kg, radius: 0.3 m, colour: red}\n" S5 S6,
     GOOD_CUSHION, 0, 4, "colour", 0, "scene.impactor.colour",
     "unknown key 'colour' (allowed here: shape, mass, radius)"},
    {"unknown_top_key", "scenes:\n  name: x\n", GOOD_CUSHION, 0, 1, "scenes", 0, "scenes",
     "unknown key 'scenes' (allowed here: scene)"},
    {"wrong_type_sequence", S1 S2 S3 "  impactor: {shape: sphere, mass: [150, kg], radius: 0.3 m}\n" S5 S6,
     GOOD_CUSHION, 0, 4, "[150", 0, "scene.impactor.mass", "expected a mass (kg), got a sequence"},
    {"wrong_type_scalar", S1 S2 S3 S4 "  drop: 16 m\n" S6, GOOD_CUSHION, 0, 5, "16 m", 0, "scene.drop",
     "expected a mapping, got '16 m'"},
    {"wrong_type_int", S1 S2 S3 S4 S5 S6 "  solver: {max_steps: 1.5}\n", GOOD_CUSHION, 0, 7, "1.5", 0,
     "scene.solver.max_steps", "expected an integer >= 1, got '1.5'"},
    {"wrong_type_enum", S1 S2 S3 "  impactor: {shape: cube, mass: 150 kg, radius: 0.3 m}\n" S5 S6, GOOD_CUSHION, 0,
     4, "cube", 0, "scene.impactor.shape", "expected one of sphere, plate, got 'cube'"},
    {"wrong_dimension", S1 S2 S3 S4 "  drop: {height: 16 kg}\n" S6, GOOD_CUSHION, 0, 5, "16 kg", 0,
     "scene.drop.height", "expected a length (m), got '16 kg'"},
    {"unknown_unit", S1 S2 S3 "  impactor: {shape: sphere, mass: 150 kgs, radius: 0.3 m}\n" S5 S6, GOOD_CUSHION, 0,
     4, "150 kgs", 0, "scene.impactor.mass", "unknown unit 'kgs'"},
    {"negative_mass", S1 S2 S3 "  impactor: {shape: sphere, mass: -5 kg, radius: 0.3 m}\n" S5 S6, GOOD_CUSHION, 0,
     4, "-5 kg", 0, "scene.impactor.mass", "expected a mass (kg) > 0, got '-5 kg'"},
    {"zero_mass", S1 S2 S3 "  impactor: {shape: sphere, mass: 0, radius: 0.3 m}\n" S5 S6, GOOD_CUSHION, 0, 4,
     "0, r", 0, "scene.impactor.mass", "expected a mass (kg) > 0, got '0'"},
    {"vent_area_above_max", S1 S2 S3 S4 S5 "  vents: {area: 1.5 m^2}\n", GOOD_CUSHION, 0, 6, "1.5", 0,
     "scene.vents.area", "expected a vent area within the cushion's range vents.area = [0, 1] m^2, got '1.5 m^2'"},
    {"vent_opening_above_1", S1 S2 S3 S4 S5 "  vents: {opening: 1.2}\n", GOOD_CUSHION, 0, 6, "1.2", 0,
     "scene.vents.opening", "in [0, 1], got '1.2'"},
    {"vents_both_forms", S1 S2 S3 S4 S5 "  vents: {area: 0.3 m^2, opening: 0.5}\n", GOOD_CUSHION, 0, 6, "0.5", 0,
     "scene.vents.opening", "give only one of area, opening"},
    {"drop_two_kinds", S1 S2 S3 S4 "  drop: {height: 16 m, impact_velocity: 17 m/s}\n" S6, GOOD_CUSHION, 0, 5,
     "17 m/s", 0, "scene.drop.impact_velocity", "give only one of height, height_above_top, impact_velocity"},
    {"drop_below_top", S1 S2 S3 S4 "  drop: {height: 1.2 m}\n" S6, GOOD_CUSHION, 0, 5, "1.2 m", 0,
     "scene.drop.height", "above the cushion's height (1.7 m)"},
    {"position_off_area", S1 S2 S3 S4 S5 S6 "  position: {x: 2 m, y: 0 m}\n", GOOD_CUSHION, 0, 7, "{x", 0,
     "scene.position", "expected a point on the landing area"},
    {"rtol_too_large", S1 S2 S3 S4 S5 S6 "  solver: {rtol: 0.5}\n", GOOD_CUSHION, 0, 7, "0.5", 0,
     "scene.solver.rtol", "in (0, 0.01], got '0.5'"},
    {"temperature_below_zero_K", S1 S2 S3 S4 S5 S6 "  ambient: {temperature: -300 degC}\n", GOOD_CUSHION, 0, 7,
     "-300", 0, "scene.ambient.temperature", "expected a temperature (K) > 0"},
    {"missing_cushion_file", S1 S2 "  cushion: nosuch.yaml\n" S4 S5 S6, GOOD_CUSHION, 0, 3, "nosuch.yaml", 0,
     "scene.cushion", "cannot read file"},
    {"yaml_syntax_error", S1 S2 S3 S4 "  drop: {height: 16 m}}\n" S6, GOOD_CUSHION, 0, 5, NULL, 23, "",
     "YAML syntax error"},
    {"duplicate_key_flow", S1 S2 S3 "  impactor: {shape: sphere, mass: 150 kg, mass: 75 kg, radius: 0.3 m}\n" S5 S6,
     GOOD_CUSHION, 0, 4, "mass: 75", 0, "scene.impactor.mass", "duplicate key 'mass' (first given at line 4, column 29)"},
    {"duplicate_key_block", S1 S2 S3 S4 S5 S6 "  drop: {height: 10 m}\n", GOOD_CUSHION, 0, 7, "drop", 0, "scene.drop",
     "duplicate key 'drop' (first given at line 5, column 3)"},
    {"empty_scene_file", "", GOOD_CUSHION, 0, 1, NULL, 1, "", "holds no YAML document"},
    /* errors inside the cushion file are reported there */
    {"cushion_unknown_key", GOOD_SCENE, GOOD_CUSHION "  colour: red\n", 1, 12, "colour", 0, "cushion.colour",
     "unknown key 'colour'"},
    {"cushion_missing_frame", GOOD_SCENE,
     "cushion:\n  name: c\n  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}\n  mass: 55 kg\n"
     "  chambers:\n    - {name: upper, height: 1.7 m}\n"
     "  vents: {chamber: upper, count: 8, area: {min: 0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.6}\n",
     1, 2, "name", 0, "cushion.frame", "missing required key 'frame'"},
    {"cushion_chamber_sum", GOOD_SCENE,
     "cushion:\n  name: c\n  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}\n  mass: 55 kg\n"
     "  chambers:\n    - {name: upper, height: 0.85 m}\n    - {name: lower, height: 0.8 m}\n",
     1, 6, "-", 0, "cushion.chambers", "add up to size.height = 1.7 m (within 1 mm), got 1.65 m"},
    {"cushion_zero_mass", GOOD_SCENE,
     "cushion:\n  name: c\n  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}\n  mass: 0 kg\n", 1, 4, "0 kg", 0,
     "cushion.mass", "expected a mass (kg) > 0, got '0 kg'"},
    {"cushion_vent_chamber", GOOD_SCENE,
     "cushion:\n  name: c\n  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}\n  mass: 55 kg\n"
     "  chambers:\n    - {name: upper, height: 0.85 m}\n    - {name: lower, height: 0.85 m}\n"
     "  bulkhead: {opening_area: 0.05 m^2, discharge_coefficient: 0.6}\n"
     "  vents: {chamber: middle, count: 8, area: {min: 0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.6}\n",
     1, 9, "middle", 0, "cushion.vents.chamber", "expected the name of a chamber (upper, lower), got 'middle'"},
    {"cushion_vent_min_above_max", GOOD_SCENE,
     "cushion:\n  name: c\n  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}\n  mass: 55 kg\n"
     "  chambers:\n    - {name: upper, height: 1.7 m}\n"
     "  vents: {chamber: upper, count: 8, area: {min: 0.5 m^2, max: 0.2 m^2}, discharge_coefficient: 0.6}\n",
     1, 7, "0.2 m^2", 0, "cushion.vents.area.max", "expected max >= min (0.5 m^2)"},
    {"cushion_bulkhead_single_chamber", GOOD_SCENE,
     "cushion:\n  name: c\n  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}\n  mass: 55 kg\n"
     "  chambers:\n    - {name: only, height: 1.7 m}\n"
     "  bulkhead: {opening_area: 0.05 m^2, discharge_coefficient: 0.6}\n",
     1, 7, "{opening", 0, "cushion.bulkhead", "single-chamber cushion has no bulkhead"},
    {"cushion_wrong_dimension", GOOD_SCENE,
     "cushion:\n  name: c\n  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}\n  mass: 55 kg\n"
     "  chambers:\n    - {name: upper, height: 1.7 m}\n"
     "  vents: {chamber: upper, count: 8, area: {min: 0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.6}\n"
     "  frame: {tube_diameter: 0.2 m, pressure: 0.3 m}\n",
     1, 8, "0.3 m", 0, "cushion.frame.pressure", "expected a pressure (Pa), got '0.3 m' (a length)"},
    {"cushion_syntax_error", GOOD_SCENE, "cushion:\n  name: x: y\n", 1, 2, NULL, 10, "", "YAML syntax error"},
    /* outside the model's validity domain (issue 16, docs/model.md section 14) */
    {"outside_speed", S1 S2 S3 S4 "  drop: {impact_velocity: 1e6 m/s}\n" S6, GOOD_CUSHION, 0, 5, "1e6", 0,
     "scene.drop.impact_velocity", "1e+06 m/s: outside the model's validity domain for the impact speed, 0 to 100 m/s"},
    {"outside_speed_from_height", S1 S2 S3 S4 "  drop: {height: 1e6 m}\n" S6, GOOD_CUSHION, 0, 5, "1e6", 0,
     "scene.drop.height", "the impact speed of this drop is 4429.4"},
    {"outside_body_mass", S1 S2 S3 "  impactor: {shape: sphere, mass: 1e9 kg, radius: 0.3 m}\n" S5 S6, GOOD_CUSHION, 0,
     4, "1e9", 0, "scene.impactor.mass", "1e+09 kg: outside the model's validity domain for the body mass, 0.5 to 1000 kg"},
    {"outside_temperature", GOOD_SCENE "  ambient: {temperature: 2000 K}\n", GOOD_CUSHION, 0, 7, "2000", 0,
     "scene.ambient.temperature", "for the ambient temperature, 200 to 400 K"},
    {"outside_cushion_size",  GOOD_SCENE,
     "cushion:\n  name: c\n  size: {width: 1 nm, length: 3.5 m, height: 1.7 m}\n  mass: 55 kg\n"
     "  chambers:\n    - {name: upper, height: 1.7 m}\n"
     "  vents: {chamber: upper, count: 8, area: {min: 0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.6}\n"
     "  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}\n",
     1, 3, "1 nm", 0, "cushion.size.width", "1e-09 m: outside the model's validity domain for the cushion width"},
};
static const int n_bad_cases = (int)(sizeof bad_cases / sizeof bad_cases[0]);

static inline int bad_write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    size_t n = strlen(text);
    int ok = fwrite(text, 1, n, f) == n;
    return (fclose(f) == 0 && ok) ? 0 : -1;
}

/* Write the case's files into tst_tmpdir()/<prefix>-<name>/; dir gets that directory. */
static inline int bad_setup(const bad_case *c, const char *prefix, char *dir, size_t size)
{
    snprintf(dir, size, "%s/%s-%s", tst_tmpdir(), prefix, c->name);
    if (mkdir(dir, 0777) != 0)
        return -1;
    char p[1200];
    snprintf(p, sizeof p, "%s/scene.yaml", dir);
    if (bad_write_file(p, c->scene))
        return -1;
    snprintf(p, sizeof p, "%s/cushion.yaml", dir);
    return bad_write_file(p, c->cushion);
}

/* The column the case expects (1-based), from its marker on its line; 0 when not found. */
static inline int bad_expected_column(const bad_case *c)
{
    if (!c->marker)
        return c->column;
    const char *t = c->in_cushion ? c->cushion : c->scene;
    for (int l = 1; l < c->line && t; l++) {
        t = strchr(t, '\n');
        if (t)
            t++;
    }
    if (!t)
        return 0;
    const char *eol = strchr(t, '\n');
    const char *m = strstr(t, c->marker);
    if (!m || (eol && m > eol))
        return 0;
    return (int)(m - t) + 1;
}

#endif
