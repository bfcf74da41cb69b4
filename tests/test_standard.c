/* test_standard.c -- standard files: the bundled ones load and every number has its provenance;
 * broken files give CU_EINPUT at the right line and column with a clear message. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "standard.h"
#include "tst.h"

/* A small valid standard, line by line (line numbers in the comments). */
static const char *const GOOD[] = {
    "standard:",                                                                            /* 1 */
    "  name: test standard",                                                                /* 2 */
    "  edition: test",                                                                      /* 3 */
    "  gravity: {value: 9.81 m/s^2, source: test, status: assumed}",                        /* 4 */
    "  criteria:",                                                                          /* 5 */
    "    clip_acceleration:",                                                               /* 6 */
    "      deciding: true",                                                                 /* 7 */
    "      clip: {value: continuous, source: test, status: assumed}",                       /* 8 */
    "      duration: {value: 3 ms, source: test, status: assumed}",                         /* 9 */
    "      lumped_region: {value: lowest, source: test, status: assumed}",                  /* 10 */
    "      limits:",                                                                        /* 11 */
    "        chest: {value: 60 g, source: test, status: secondary}",                        /* 12 */
    "        head: {value: 80 g, source: test, status: secondary}",                         /* 13 */
    "    envelope:",                                                                        /* 14 */
    "      deciding: true",                                                                 /* 15 */
    "      curves:",                                                                        /* 16 */
    "        - {id: din, region: chest, deciding: true, interpolation: step, points: [[3 ms, 60 g], [150 ms, 60 g]], source: test, status: assumed}", /* 17 */
    "        - {id: hic, derived_from: hic15, deciding: false, source: test, status: assumed}", /* 18 */
    "    hic15: {deciding: false, limit: {value: 700, source: test, status: assumed}}",     /* 19 */
    "    ground_contact: {allowed: false, min_clearance: {value: 0 m, source: test, status: assumed}}", /* 20 */
    "    tip_over: {allowed: false, min_stability_margin: {value: 0, source: test, status: assumed}}", /* 21 */
    "  declared:",                                                                          /* 22 */
    "    - {quantity: cushion_mass, max: {value: 50 kg, source: test, status: secondary}}", /* 23 */
    "  matrix:",                                                                            /* 24 */
    "    drops: [{name: h16, height: {value: 16 m, source: test, status: assumed}}]",       /* 25 */
    "    masses: [{value: 150 kg, source: test, status: assumed}, {value: 50 kg, source: test, status: assumed}]", /* 26 */
    "    positions: [{centre: true, source: test, status: assumed}, {name: wall, from_wall: {value: 25 cm, source: test, status: assumed}}]", /* 27 */
    "    impactors: [{shape: sphere, radius: {value: 0.3 m, source: test, status: assumed}}]", /* 28 */
    "  numerics:",                                                                          /* 29 */
    "    energy_residual_max: {value: 1e-6, source: test, status: assumed}",                /* 30 */
    "    error_factor: {value: 1, source: test, status: assumed}",                          /* 31 */
    "    error_estimate: {value: rerun_100x_tighter, source: test, status: assumed}",       /* 32 */
};
#define N_GOOD ((int)(sizeof GOOD / sizeof GOOD[0]))

/* The good text with line `line` (1-based) replaced by `repl` and line `line2` by `repl2`
 * (NULL: unchanged). */
static char *text_with2(int line, const char *repl, int line2, const char *repl2)
{
    size_t cap = 16;
    for (int i = 0; i < N_GOOD; i++)
        cap += strlen(GOOD[i]) + 1;
    cap += (repl ? strlen(repl) + 1 : 0) + (repl2 ? strlen(repl2) + 1 : 0);
    char *t = malloc(cap);
    if (!t)
        return NULL;
    t[0] = '\0';
    for (int i = 0; i < N_GOOD; i++) {
        strcat(t, i + 1 == line && repl ? repl : i + 1 == line2 && repl2 ? repl2 : GOOD[i]);
        strcat(t, "\n");
    }
    return t;
}

static char *text_with(int line, const char *repl)
{
    return text_with2(line, repl, 0, NULL);
}

static cu_status load_text(const char *text, cu_standard *s, cu_error *err)
{
    return cu_standard_load_string(text, strlen(text), "std.yaml", s, err);
}

TEST(standard_minimal_loads)
{
    cu_standard *s = calloc(1, sizeof *s);
    char *t = text_with(0, NULL);
    cu_error err;
    cu_status st = load_text(t, s, &err);
    if (st)
        tst_fail(__FILE__, __LINE__, "%s:%d:%d: %s", err.file, err.line, err.column, err.message);
    CHECK_INT(st, CU_OK);
    CHECK_INT(s->n_regions, 2);
    CHECK_INT(s->n_curves, 2);
    CHECK_INT(s->n_loads, 2);
    CHECK_INT(cu_standard_matrix_size(s), 4);
    CHECK_NEAR(s->clip_duration.value, 3e-3, 1e-15);
    CHECK(strcmp(s->loads[0].name, "150kg-h16") == 0);
    CHECK(strcmp(s->positions[0].name, "centre") == 0);
    CHECK(strcmp(s->positions[1].name, "wall") == 0);
    /* limits: 2 regions, 2 curves, hic15, clearance, stability */
    CHECK_INT(s->n_limits, 7);
    CHECK(cu_standard_find_limit(s, "clip_acceleration.chest") >= 0);
    CHECK(cu_standard_find_limit(s, "envelope.din") >= 0);
    CHECK(cu_standard_find_limit(s, "hic15") >= 0);
    CHECK(cu_standard_find_limit(s, "ground_contact.min_clearance") >= 0);
    CHECK(cu_standard_find_limit(s, "tip_over.min_stability_margin") >= 0);
    CHECK(cu_standard_find_limit(s, "no.such") < 0);
    int ih = cu_standard_find_limit(s, "hic15");
    CHECK(ih >= 0 && !cu_std_limit_decides(&s->limits[ih]));
    int ig = cu_standard_find_limit(s, "ground_contact.min_clearance");
    CHECK(ig >= 0 && s->limits[ig].lower && cu_std_limit_decides(&s->limits[ig]));
    /* the derived curve: (700 / min(T, 15 ms))^0.4, exact at every grid duration > 0 */
    const cu_limit_curve *hc = &s->curves[1].curve;
    CHECK(s->curves[1].derived_from == 15);
    for (size_t k = 0; k < s->n_grid; k++) {
        double T = s->grid_s[k];
        if (T <= 0)
            continue;
        double want = pow(700.0 / (T < 0.015 ? T : 0.015), 0.4);
        CHECK_REL(cu_limit_curve_eval(hc, T), want, 1e-12);
    }
    /* the grid holds the step curve's breakpoints exactly */
    int has3 = 0;
    for (size_t k = 0; k < s->n_grid; k++)
        has3 |= s->grid_s[k] == 0.003;
    CHECK(has3);
    free(t);
    free(s);
}

TEST(standard_lumped_region_choice)
{
    cu_standard *s = calloc(1, sizeof *s);
    char *t = text_with(10, "      lumped_region: {value: head, source: test, status: assumed}");
    cu_error err;
    CHECK_INT(load_text(t, s, &err), CU_OK);
    int ic = cu_standard_find_limit(s, "clip_acceleration.chest"), ih = cu_standard_find_limit(s, "clip_acceleration.head");
    int ie = cu_standard_find_limit(s, "envelope.din");
    /* held against the head only: the chest limit and the chest curve are reported, not deciding */
    CHECK(ic >= 0 && !cu_std_limit_decides(&s->limits[ic]));
    CHECK(ih >= 0 && cu_std_limit_decides(&s->limits[ih]));
    CHECK(ie >= 0 && !cu_std_limit_decides(&s->limits[ie]));
    free(t);
    t = text_with(10, NULL);
    CHECK_INT(load_text(t, s, &err), CU_OK);
    ic = cu_standard_find_limit(s, "clip_acceleration.chest");
    ih = cu_standard_find_limit(s, "clip_acceleration.head");
    /* lowest: every region's limit applies, so the lowest governs */
    CHECK(cu_std_limit_decides(&s->limits[ic]) && cu_std_limit_decides(&s->limits[ih]));
    free(t);
    free(s);
}

typedef struct {
    const char *name;
    int line;             /* replaced line and expected error line */
    const char *repl;
    int line2;            /* a second replaced line (0: none) */
    const char *repl2;
    int err_line;         /* 0: same as line */
    const char *marker;   /* expected column: first occurrence of marker in the error line + 1 */
    const char *field;    /* part of the field path ("" = do not check) */
    const char *message;  /* part of the message */
} bad_std;

static const bad_std bad[] = {
    {"unknown_criterion", 19, "    peak_jerk: {deciding: false}", 0, NULL, 0, "peak_jerk", "criteria.peak_jerk",
     "unknown criterion 'peak_jerk'"},
    {"limit_without_unit", 12, "        chest: {value: 60, source: test, status: secondary}", 0, NULL, 0, "60,",
     "limits.chest.value", "without a unit"},
    {"bare_number_no_provenance", 12, "        chest: 60 g", 0, NULL, 0, "60 g", "limits.chest",
     "carries its provenance"},
    {"missing_source", 12, "        chest: {value: 60 g, status: secondary}", 0, NULL, 0, "{value", "limits.chest.source",
     "missing required key 'source'"},
    {"missing_status", 23, "    - {quantity: cushion_mass, max: {value: 50 kg, source: old edition}}", 0, NULL, 0, "{value",
     "max.status", "missing required key 'status'"},
    {"bad_status", 12, "        chest: {value: 60 g, source: test, status: guessed}", 0, NULL, 0, "guessed", "chest.status",
     "verified"},
    {"empty_masses", 26, "    masses: []", 0, NULL, 0, "[]", "matrix.masses", "empty list"},
    {"empty_impactors", 28, "    impactors: []", 0, NULL, 0, "[]", "matrix.impactors", "empty list"},
    {"empty_matrix", 25, "    loads: []", 26, "    # no masses", 0, "[]", "matrix.loads", "empty list"},
    {"no_loads", 26, "    ground_friction: {value: 0.3, source: test, status: assumed}", 0, NULL, 25, "drops", "matrix",
     "empty matrix"},
    {"duration_without_unit", 17,
     "        - {id: din, region: chest, deciding: true, interpolation: step, points: [[3, 60 g], [150 ms, 60 g]], source: test, status: assumed}", 0, NULL,
     0, "3, 60", "points", "duration written with its unit"},
    {"level_without_unit", 17,
     "        - {id: din, region: chest, deciding: true, interpolation: step, points: [[3 ms, 60], [150 ms, 60 g]], source: test, status: assumed}", 0, NULL,
     0, "60]", "points", "level written with its unit"},
    {"curve_unknown_region", 17,
     "        - {id: din, region: knee, deciding: true, interpolation: step, points: [[3 ms, 60 g], [150 ms, 60 g]], source: test, status: assumed}", 0, NULL,
     0, "knee", "region", "expected a body region"},
    {"curve_not_increasing", 17,
     "        - {id: din, region: chest, deciding: true, interpolation: step, points: [[3 ms, 60 g], [2 ms, 60 g]], source: test, status: assumed}", 0, NULL,
     0, "[2 ms", "points", "increase"},
    {"derived_from_missing_criterion", 18,
     "        - {id: hic, derived_from: hic36, deciding: false, source: test, status: assumed}", 0, NULL, 0, "hic36",
     "derived_from", "criteria.hic36 is not defined"},
    {"acceleration_wrong_dimension", 12, "        chest: {value: 60 m, source: test, status: secondary}", 0, NULL, 0, "60 m",
     "chest.value", "acceleration"},
    {"unknown_declared_quantity", 23, "    - {quantity: colour, max: {value: 50 kg, source: t, status: assumed}}", 0, NULL, 0,
     "colour", "quantity", "cushion_mass"},
    {"unknown_key", 3, "  editon: test", 0, NULL, 0, "editon", "standard.editon", "unknown key 'editon'"},
    {"error_factor_below_one", 31, "    error_factor: {value: 0.5, source: test, status: assumed}", 0, NULL, 0, "0.5",
     "error_factor.value", ""},
};
#define N_BAD ((int)(sizeof bad / sizeof bad[0]))

TEST(standard_bad_files_give_position_and_message)
{
    cu_standard *s = calloc(1, sizeof *s);
    for (int i = 0; i < N_BAD; i++) {
        const bad_std *b = &bad[i];
        char *t = text_with2(b->line, b->repl, b->line2, b->repl2);
        cu_error err;
        cu_error_clear(&err);
        cu_status st = load_text(t, s, &err);
        int el = b->err_line ? b->err_line : b->line;
        const char *ltext = el == b->line ? b->repl : GOOD[el - 1];
        const char *m = strstr(ltext, b->marker);
        int col = m ? (int)(m - ltext) + 1 : -1;
        if (st != CU_EINPUT)
            tst_fail(__FILE__, __LINE__, "%s: status %d, expected CU_EINPUT", b->name, st);
        if (err.line != el || err.column != col)
            tst_fail(__FILE__, __LINE__, "%s: error at %d:%d, expected %d:%d (%s)", b->name, err.line, err.column, el,
                     col, err.message);
        if (strcmp(err.file, "std.yaml"))
            tst_fail(__FILE__, __LINE__, "%s: file '%s'", b->name, err.file);
        if (b->field[0] && !strstr(err.field, b->field))
            tst_fail(__FILE__, __LINE__, "%s: field '%s' lacks '%s'", b->name, err.field, b->field);
        if (!strstr(err.message, b->message))
            tst_fail(__FILE__, __LINE__, "%s: message '%s' lacks '%s'", b->name, err.message, b->message);
        free(t);
    }
    free(s);
}

static void check_prov(const char *what, const cu_provenance *p)
{
    if (!p->source[0])
        tst_fail(__FILE__, __LINE__, "%s: no source", what);
    if ((int)p->status < CU_PROV_VERIFIED || p->status > CU_PROV_ASSUMED)
        tst_fail(__FILE__, __LINE__, "%s: status %d", what, (int)p->status);
    if (p->line <= 0)
        tst_fail(__FILE__, __LINE__, "%s: provenance without a file position (a default, not from the file)", what);
    /* an assumption says whose it is (issue 11: statuses that say what they are) */
    if (p->status == CU_PROV_ASSUMED && !p->by[0])
        tst_fail(__FILE__, __LINE__, "%s: assumed without `by`", what);
    /* "secondary" means a third party citing the standard: its source must name the standard (or the
     * official requirements it reports), not only the project's brief or the paper's own choices */
    if (p->status == CU_PROV_SECONDARY && !strstr(p->source, "DIN 14151-3") && !strstr(p->source, "official") &&
        !strstr(p->source, "SP 16"))
        tst_fail(__FILE__, __LINE__, "%s: secondary, but the source cites no standard: %s", what, p->source);
}

static void check_bundled(const char *path)
{
    cu_standard *s = calloc(1, sizeof *s);
    cu_error err;
    cu_status st = cu_standard_load(path, s, &err);
    if (st) {
        tst_fail(__FILE__, __LINE__, "%s: %s:%d:%d: %s", path, err.file, err.line, err.column, err.message);
        free(s);
        return;
    }
    check_prov("gravity", &s->gravity.prov);
    CHECK_NEAR(s->gravity.value, 9.81, 1e-12);
    check_prov("clip definition", &s->clip_kind_prov);
    check_prov("clip duration", &s->clip_duration.prov);
    check_prov("lumped region", &s->lumped_prov);
    CHECK(s->lumped_lowest);
    for (int i = 0; i < s->n_limits; i++)
        check_prov(s->limits[i].id, &s->limits[i].prov);
    for (int i = 0; i < s->n_curves; i++)
        check_prov(s->curves[i].id, &s->curves[i].prov);
    for (int i = 0; i < s->n_declared; i++) {
        if (s->declared[i].has_min)
            check_prov(s->declared[i].id, &s->declared[i].min.prov);
        if (s->declared[i].has_max)
            check_prov(s->declared[i].id, &s->declared[i].max.prov);
    }
    for (int i = 0; i < s->n_loads; i++) {
        check_prov(s->loads[i].name, &s->loads[i].mass.prov);
        check_prov(s->loads[i].name, &s->loads[i].drop.prov);
    }
    for (int i = 0; i < s->n_positions; i++)
        check_prov(s->positions[i].name, &s->positions[i].prov);
    for (int i = 0; i < s->n_impactors; i++) {
        check_prov(s->impactors[i].name, &s->impactors[i].prov[0]);
        if (s->impactors[i].imp.shape == CU_SHAPE_PLATE)
            check_prov(s->impactors[i].name, &s->impactors[i].prov[1]);
    }
    check_prov("ground_friction", &s->ground_friction.prov);
    check_prov("energy_residual_max", &s->energy_residual_max.prov);
    check_prov("error_factor", &s->error_factor.prov);
    check_prov("error_estimate", &s->error_estimate_prov);
    /* nothing here is verified against a standard's own text */
    for (int i = 0; i < s->n_limits; i++)
        CHECK(s->limits[i].prov.status != CU_PROV_VERIFIED);
    free(s);
}

TEST(standard_bundled_files_have_provenance_everywhere)
{
    check_bundled("standards/din14151-3.yaml");
    check_bundled("standards/paper-demonstrator.yaml");
}

TEST(standard_din_contents)
{
    cu_standard *s = calloc(1, sizeof *s);
    cu_error err;
    CHECK_INT(cu_standard_load("standards/din14151-3.yaml", s, &err), CU_OK);
    CHECK_INT(cu_standard_matrix_size(s), 24); /* 3 masses x 1 drop x (3 positions + the edge) x 2 impactors */
    /* matrix.edge_distance: the edge joins the positions, on the right wall line, with its provenance */
    CHECK_INT(s->has_edge, 1);
    CHECK_INT(s->n_positions, 4);
    CHECK(strcmp(s->positions[3].name, "edge") == 0);
    CHECK_INT(s->positions[3].pos.kind, CU_POS_FROM_WALL);
    CHECK_INT(s->positions[3].pos.side, CU_SIDE_RIGHT);
    CHECK_NEAR(s->positions[3].pos.distance_m, 0.0, 0.0);
    CHECK_INT(s->positions[3].prov.status, CU_PROV_ASSUMED);
    CHECK(strstr(s->positions[3].prov.source, "frame tube") != NULL);
    /* the conservative reading of "not longer than 3 ms" decides (issue 11) */
    CHECK_INT(s->clip_kind, CU_CLIP_CUMULATIVE);
    CHECK_INT(s->clip_kind_prov.status, CU_PROV_ASSUMED);
    CHECK_NEAR(s->clip_duration.value, 3e-3, 1e-15);
    int ih = cu_standard_find_limit(s, "clip_acceleration.head"), ic = cu_standard_find_limit(s, "clip_acceleration.chest"),
        ip = cu_standard_find_limit(s, "clip_acceleration.pelvis");
    CHECK(ih >= 0 && ic >= 0 && ip >= 0);
    if (ih >= 0 && ic >= 0 && ip >= 0) {
        CHECK_NEAR(s->limits[ih].value, 80.0, 0.0);
        CHECK_NEAR(s->limits[ic].value, 60.0, 0.0);
        CHECK_NEAR(s->limits[ip].value, 60.0, 0.0);
    }
    int i15 = cu_standard_find_limit(s, "hic15"), i36 = cu_standard_find_limit(s, "hic36");
    CHECK(i15 >= 0 && !cu_std_limit_decides(&s->limits[i15]) && s->limits[i15].value == 700.0);
    CHECK(i36 >= 0 && !cu_std_limit_decides(&s->limits[i36]) && s->limits[i36].value == 1000.0);
    int id = cu_standard_find_limit(s, "envelope.din_3ms_chest"), it = cu_standard_find_limit(s, "envelope.tolerance_40_50g");
    CHECK(id >= 0 && cu_std_limit_decides(&s->limits[id]));
    CHECK(it >= 0 && !cu_std_limit_decides(&s->limits[it]));
    CHECK_INT(s->declared[0].quantity, CU_DECL_CUSHION_MASS);
    CHECK(s->declared[0].has_max && s->declared[0].max.value == 50.0 && s->declared[0].max.prov.status == CU_PROV_ASSUMED);
    /* the friction coefficient is the paper's arbitrary FEM value, not the standard's */
    CHECK_INT(s->ground_friction.prov.status, CU_PROV_ASSUMED);
    CHECK(strstr(s->ground_friction.prov.by, "paper") != NULL);
    CHECK_NEAR(s->loads[0].drop.value, 16.0, 0.0);
    CHECK_NEAR(s->loads[1].mass.value, 75.0, 0.0);
    free(s);
}

/* matrix.edge_distance adds an "edge" position on the right wall line, with its provenance; a
 * bare number without provenance, or a position already named "edge", is bad input. */
TEST(standard_edge_distance_adds_the_edge_position)
{
    static const char *imp = "    impactors: [{shape: sphere, radius: {value: 0.3 m, source: test, status: assumed}}]";
    char repl[512];
    cu_standard *s = calloc(1, sizeof *s);
    cu_error err;
    snprintf(repl, sizeof repl, "%s\n    edge_distance: {value: 5 cm, source: edge test, status: secondary}", imp);
    char *t = text_with2(28, repl, 0, NULL);
    cu_status st = load_text(t, s, &err);
    if (st)
        tst_fail(__FILE__, __LINE__, "%s:%d:%d: %s", err.file, err.line, err.column, err.message);
    CHECK_INT(st, CU_OK);
    CHECK_INT(s->has_edge, 1);
    CHECK_INT(s->n_positions, 3);
    CHECK(strcmp(s->positions[2].name, "edge") == 0);
    CHECK_NEAR(s->positions[2].pos.distance_m, 0.05, 1e-15);
    CHECK_INT(s->positions[2].prov.status, CU_PROV_SECONDARY);
    CHECK(strcmp(s->positions[2].prov.source, "edge test") == 0);
    CHECK_INT(cu_standard_matrix_size(s), 6); /* 2 masses x 3 positions x 1 impactor */
    free(t);

    snprintf(repl, sizeof repl, "%s\n    edge_distance: 5 cm", imp);
    t = text_with2(28, repl, 0, NULL);
    CHECK_INT(load_text(t, s, &err), CU_EINPUT);
    CHECK_INT(err.line, 29);
    CHECK(strstr(err.message, "provenance") != NULL);
    free(t);

    snprintf(repl, sizeof repl, "%s\n    edge_distance: {value: 0 m, source: test, status: assumed}", imp);
    t = text_with2(28, repl, 27,
                   "    positions: [{name: edge, from_wall: {value: 10 cm, source: test, status: assumed}}]");
    CHECK_INT(load_text(t, s, &err), CU_EINPUT);
    CHECK(strstr(err.message, "not used before") != NULL);
    free(t);
    free(s);
}
