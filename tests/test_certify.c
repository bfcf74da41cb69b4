/* test_certify.c -- the fail-safe verdict rule at its boundaries, the scene decision (solver
 * failure, check run, energy audit, ground contact, tip-over, envelope at a breakpoint), case
 * files (vent policies, restrictions, overrides, bad input) and `cushion certify` itself
 * (exit status, output files, byte-identical results for --jobs 1 and 2). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "case.h"
#include "certify.h"
#include "certify_output.h"
#include "certify_series.h"
#include "solver.h"
#include "standard.h"
#include "tst.h"

/* ---- the rule ------------------------------------------------------------------------- */

TEST(certify_rule_boundaries)
{
    /* PASS needs the distance to the limit to exceed the error */
    CHECK_INT(cu_verdict_rule(1.0, 0.5, 1.0), CU_VERDICT_PASS);
    CHECK_INT(cu_verdict_rule(0.5000001, 0.5, 1.0), CU_VERDICT_PASS);
    CHECK_INT(cu_verdict_rule(0.5, 0.5, 1.0), CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(cu_verdict_rule(0.4, 0.5, 1.0), CU_VERDICT_INCONCLUSIVE);   /* inside, within the error */
    CHECK_INT(cu_verdict_rule(-0.4, 0.5, 1.0), CU_VERDICT_INCONCLUSIVE);  /* outside, within the error */
    CHECK_INT(cu_verdict_rule(-0.5000001, 0.5, 1.0), CU_VERDICT_FAIL);
    CHECK_INT(cu_verdict_rule(1e-12, 0.0, 1.0), CU_VERDICT_PASS);         /* just inside, exact */
    CHECK_INT(cu_verdict_rule(-1e-12, 0.0, 1.0), CU_VERDICT_FAIL);        /* just outside, exact */
    CHECK_INT(cu_verdict_rule(0.0, 0.0, 1.0), CU_VERDICT_INCONCLUSIVE);   /* on the limit */
    CHECK_INT(cu_verdict_rule(0.9, 0.5, 2.0), CU_VERDICT_INCONCLUSIVE);   /* the factor widens the band */
    CHECK_INT(cu_verdict_rule(1.1, 0.5, 2.0), CU_VERDICT_PASS);
    CHECK_INT(cu_verdict_rule(10.0, INFINITY, 1.0), CU_VERDICT_INCONCLUSIVE); /* no error bar: never PASS */
    CHECK_INT(cu_verdict_rule(-10.0, INFINITY, 1.0), CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(cu_verdict_rule(NAN, 0.1, 1.0), CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(cu_verdict_rule(1.0, NAN, 1.0), CU_VERDICT_INCONCLUSIVE);
}

/* ---- the scene decision on synthetic runs ---------------------------------------------- */

#define STD_HEAD                                                                                    \
    "standard:\n"                                                                                   \
    "  name: test\n"                                                                                \
    "  edition: test\n"                                                                             \
    "  gravity: {value: 9.81 m/s^2, source: t, status: assumed}\n"                                  \
    "  criteria:\n"                                                                                 \
    "    clip_acceleration:\n"                                                                      \
    "      deciding: true\n"                                                                        \
    "      clip: {value: continuous, source: t, status: assumed}\n"                                 \
    "      duration: {value: 3 ms, source: t, status: assumed}\n"                                   \
    "      lumped_region: {value: lowest, source: t, status: assumed}\n"                            \
    "      limits:\n"                                                                               \
    "        head: {value: 80 g, source: t, status: secondary}\n"                                   \
    "        chest: {value: 60 g, source: t, status: secondary}\n"                                  \
    "    hic15: {deciding: false, limit: {value: 700, source: t, status: assumed}}\n"               \
    "    ground_contact: {allowed: false, min_clearance: {value: 0 m, source: t, status: assumed}}\n" \
    "    tip_over: {allowed: false, min_stability_margin: {value: 0, source: t, status: assumed}}\n"
#define STD_ENVELOPE                                                                                \
    "    envelope:\n"                                                                               \
    "      deciding: true\n"                                                                        \
    "      curves:\n"                                                                               \
    "        - {id: din, region: chest, deciding: true, interpolation: step, points: [[3 ms, 60 g], [150 ms, 60 g]], source: t, status: assumed}\n"
#define STD_TAIL                                                                                    \
    "  matrix:\n"                                                                                   \
    "    drops: [{height: {value: 16 m, source: t, status: assumed}}]\n"                            \
    "    masses: [{value: 150 kg, source: t, status: assumed}]\n"                                   \
    "    positions: [{centre: true, source: t, status: assumed}]\n"                                 \
    "    impactors: [{shape: sphere, radius: {value: 0.3 m, source: t, status: assumed}}]\n"         \
    "  numerics:\n"                                                                                 \
    "    energy_residual_max: {value: 1e-6, source: t, status: assumed}\n"                          \
    "    error_factor: {value: 1, source: t, status: assumed}\n"                                    \
    "    error_estimate: {value: rerun_100x_tighter, source: t, status: assumed}\n"

static cu_standard *test_std(int with_envelope)
{
    cu_standard *s = calloc(1, sizeof *s);
    const char *t = with_envelope ? STD_HEAD STD_ENVELOPE STD_TAIL : STD_HEAD STD_TAIL;
    cu_error err;
    if (cu_standard_load_string(t, strlen(t), "test-std.yaml", s, &err) != CU_OK)
        tst_fail(__FILE__, __LINE__, "test standard: %d:%d %s", err.line, err.column, err.message);
    return s;
}

/* A finished, trustworthy run: clip level `clip` with error `err_g`, 0.5 m clearance, HIC 300. */
static void synth(cu_cert_scene *sc, double clip, double err_g)
{
    memset(sc, 0, sizeof *sc);
    sc->sim_status = CU_OK;
    sc->scene.cushion.height_m = 1.7;
    sc->scene.cushion.n_chambers = 2;
    sc->scene.cushion.fabric_thickness_m = 1e-3;
    sc->res.end = CU_END_REST;
    sc->res.energy_residual_rel = 1e-10;
    sc->res.has_hic = 1;
    sc->res.hic15 = 300.0;
    sc->res.min_clearance_m = 0.5;
    sc->res.peak_accel_g = clip + 5.0;
    sc->res.clip3ms_accel_g = clip;
    sc->res.tip.applicable = 0;
    sc->errs.consistent = sc->errs.tol_refined = sc->errs.cap_refined = 1;
    sc->errs.peak_accel_g = sc->errs.clip3ms_accel_g = sc->errs.clip3ms_cumulative_accel_g = err_g;
    sc->errs.hic15 = 0.01;
    sc->errs.min_clearance_m = 1e-6;
    sc->errs.min_stability_margin = NAN;
    sc->clip_figure = clip;
}

static int limit_of(const cu_standard *s, const char *id)
{
    int i = cu_standard_find_limit(s, id);
    if (i < 0)
        tst_fail(__FILE__, __LINE__, "no limit %s", id);
    return i < 0 ? 0 : i;
}

TEST(certify_scene_clip_just_inside_outside_within_error)
{
    cu_standard *s = test_std(0);
    cu_cert_scene *sc = calloc(1, sizeof *sc);
    int ic = limit_of(s, "clip_acceleration.chest");

    synth(sc, 59.99, 1e-3); /* just inside, error well below the distance */
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_PASS);
    CHECK_INT(sc->governing, ic);
    CHECK_NEAR(sc->check[ic].margin, 0.01, 1e-12);
    CHECK_NEAR(sc->check[ic].margin_rel, 0.01 / 60.0, 1e-14);

    synth(sc, 60.01, 1e-3); /* just outside, beyond the error */
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_FAIL);
    CHECK_INT(sc->governing, ic);
    CHECK_INT(sc->check[limit_of(s, "clip_acceleration.head")].verdict, CU_VERDICT_PASS);
    CHECK(strstr(sc->reason, "clip_acceleration.chest violated") != NULL);

    synth(sc, 59.995, 0.01); /* inside, but the error could cross the limit */
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(sc->governing, ic);

    synth(sc, 60.005, 0.01); /* outside, within the error: not a FAIL either */
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);

    synth(sc, NAN, 1e-3); /* no clip level (contact shorter than 3 ms) */
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);

    /* an informative criterion far outside does not decide */
    synth(sc, 50.0, 1e-3);
    sc->res.hic15 = 5000.0;
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->check[limit_of(s, "hic15")].verdict, CU_VERDICT_FAIL);
    CHECK_INT(sc->verdict, CU_VERDICT_PASS);
    free(sc);
    free(s);
}

TEST(certify_scene_untrustworthy_runs_are_inconclusive)
{
    cu_standard *s = test_std(0);
    cu_cert_scene *sc = calloc(1, sizeof *sc);

    synth(sc, 30.0, 1e-4); /* figures far inside: only the numerics can stop a PASS */
    sc->sim_status = CU_ESOLVER;
    snprintf(sc->sim_message, sizeof sc->sim_message, "solver: step limit reached");
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(sc->governing, -1);
    CHECK(strstr(sc->governing_text, "numerics") != NULL);
    CHECK(strstr(sc->reason, "step limit") != NULL);

    synth(sc, 30.0, 1e-4);
    sc->res.end = CU_END_MAX_TIME; /* the run did not finish the impact */
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);

    synth(sc, 30.0, 1e-4);
    sc->errs.consistent = 0; /* the check run disagrees */
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);
    CHECK(strstr(sc->governing_text, "check run") != NULL);
    CHECK(strstr(sc->reason, "ended differently") != NULL);

    /* a check that could not refine the tolerance or the step cap: the reason says which */
    synth(sc, 30.0, 1e-4);
    sc->errs.consistent = sc->errs.tol_refined = 0;
    sc->errs.ref_rtol = 1e-13;
    sc->res.run.rtol = 5e-13;
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);
    CHECK(strstr(sc->reason, "not 10x finer") != NULL && strstr(sc->reason, "5e-13") != NULL);
    synth(sc, 30.0, 1e-4);
    sc->errs.consistent = sc->errs.cap_refined = 0;
    sc->errs.run_max_step_s = 2e-3;
    sc->errs.check_max_step_s = 2e-3;
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);
    CHECK(strstr(sc->reason, "step cap 2 ms is not half the run's 2 ms") != NULL);

    synth(sc, 30.0, 1e-4);
    sc->res.energy_residual_rel = 2e-6; /* above the standard's 1e-6 */
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);
    CHECK(strstr(sc->governing_text, "energy") != NULL);

    synth(sc, 30.0, 1e-4);
    sc->res.energy_residual_rel = 0.9e-6; /* just within */
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_PASS);

    /* even a clear violation is not called FAIL on a run that cannot be trusted */
    synth(sc, 90.0, 1e-4);
    sc->res.energy_residual_rel = 1e-3;
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);
    free(sc);
    free(s);
}

TEST(certify_scene_ground_contact_and_tip_over)
{
    cu_standard *s = test_std(0);
    cu_cert_scene *sc = calloc(1, sizeof *sc);
    int ig = limit_of(s, "ground_contact.min_clearance"), it = limit_of(s, "tip_over.min_stability_margin");

    synth(sc, 40.0, 1e-4);
    sc->res.ground_contact = 1;
    sc->res.end = CU_END_GROUND;
    sc->res.min_clearance_m = 1e-12; /* rounding: ground contact decides, not the sign */
    sc->res.ground_contact_time_s = 0.1;
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->check[ig].verdict, CU_VERDICT_FAIL);
    CHECK_INT(sc->verdict, CU_VERDICT_FAIL);
    CHECK_INT(sc->governing, ig);

    synth(sc, 40.0, 1e-4);
    sc->res.min_clearance_m = 2e-3; /* just above the 0 m margin, error 1e-6 */
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->check[ig].verdict, CU_VERDICT_PASS);
    CHECK_INT(sc->governing, ig); /* 2 mm of 1.697 m is the smallest relative margin */
    CHECK_NEAR(sc->check[ig].margin_rel, 2e-3 / 1.697, 1e-12);

    /* central, level, no horizontal speed: tip-over not applicable */
    synth(sc, 40.0, 1e-4);
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->check[it].applicable, 0);
    CHECK_INT(sc->check[it].verdict, CU_VERDICT_NA);

    synth(sc, 40.0, 1e-4);
    sc->res.tip.applicable = 1;
    sc->res.tip.min_margin = -0.05;
    sc->res.tip.tipped = 1;
    sc->errs.min_stability_margin = 0.01;
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->check[it].verdict, CU_VERDICT_FAIL);
    CHECK_INT(sc->verdict, CU_VERDICT_FAIL);

    synth(sc, 40.0, 1e-4);
    sc->res.tip.applicable = 1;
    sc->res.tip.min_margin = 0.005; /* inside, within its error */
    sc->errs.min_stability_margin = 0.01;
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->check[it].verdict, CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(sc->governing, it);
    free(sc);
    free(s);
}

/* The envelope at the 3 ms breakpoint of the step curve: c(T) = 70 g below 3 ms, `level` from 3 ms. */
static void envelope_case(const cu_standard *s, cu_cert_scene *sc, double level, double err_g)
{
    synth(sc, level, err_g);
    double *c = malloc(s->n_grid * sizeof *c);
    for (size_t k = 0; k < s->n_grid; k++)
        c[k] = s->grid_s[k] < 3e-3 ? 70.0 : level;
    cu_error e;
    sc->env_ok[0] = cu_envelope_check(&s->curves[0].curve, s->grid_s, c, s->n_grid, &sc->env[0], &e) == CU_OK;
    free(c);
    cu_certify_decide_scene(s, sc);
}

TEST(certify_scene_envelope_at_breakpoint)
{
    cu_standard *s = test_std(1);
    cu_cert_scene *sc = calloc(1, sizeof *sc);
    int ie = limit_of(s, "envelope.din"), ic = limit_of(s, "clip_acceleration.chest");
    CHECK(s->n_curves == 1);

    envelope_case(s, sc, 59.99, 1e-3);
    CHECK(sc->env_ok[0]);
    CHECK_INT(sc->check[ie].verdict, CU_VERDICT_PASS);
    CHECK_NEAR(sc->check[ie].at_T_s, 3e-3, 1e-15);
    CHECK_NEAR(sc->check[ie].margin, 0.01, 1e-12);
    CHECK_INT(sc->verdict, CU_VERDICT_PASS);
    CHECK_INT(sc->governing, ic); /* tie with the clip limit: the first in the standard's order */

    envelope_case(s, sc, 60.01, 1e-3);
    CHECK_INT(sc->check[ie].verdict, CU_VERDICT_FAIL);
    CHECK_INT(sc->verdict, CU_VERDICT_FAIL);

    envelope_case(s, sc, 59.9995, 1e-3);
    CHECK_INT(sc->check[ie].verdict, CU_VERDICT_INCONCLUSIVE);

    /* no clip curve at all: the envelope cannot be claimed */
    synth(sc, 50.0, 1e-3);
    cu_certify_decide_scene(s, sc);
    CHECK_INT(sc->check[ie].verdict, CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(sc->verdict, CU_VERDICT_INCONCLUSIVE);
    free(sc);
    free(s);
}

/* ---- case files ------------------------------------------------------------------------- */

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        tst_fail(__FILE__, __LINE__, "cannot write %s", path);
        return;
    }
    fputs(text, f);
    fclose(f);
}

/* A case file in the temporary directory using the bundled heavy cushion (declared 55 kg, over
 * the standard's 50 kg) and standard; body goes after the cushion/standard keys. */
static void write_case(const char *path, const char *standard, const char *body)
{
    char cwd[1024], text[8192];
    if (!getcwd(cwd, sizeof cwd))
        cwd[0] = '\0';
    snprintf(text, sizeof text,
             "certify:\n"
             "  cushion: %s/cases/sp16/cushion-heavy.yaml\n"
             "  standard: %s%s%s\n"
             "%s",
             cwd, standard[0] == '/' ? "" : cwd, standard[0] == '/' ? "" : "/", standard, body);
    write_file(path, text);
}

static char *tmp_path(char *buf, size_t size, const char *name)
{
    snprintf(buf, size, "%s/%s", tst_tmpdir(), name);
    return buf;
}

/* A settings-table reader for the tests: vent area proportional to the mass. */
static cu_status prop_area(void *ctx, const cu_vent_query *q, double *area, cu_error *err)
{
    (void)err;
    *area = *(const double *)ctx * q->mass_kg;
    return CU_OK;
}

static double per_kg_ok = 0.002, per_kg_bad = 0.1;

static cu_status table_loader(const char *path, const cu_ynode *ref, const cu_cushion *c, const cu_ambient *a,
                              cu_vent_policy *p, cu_error *err)
{
    (void)ref;
    (void)c;
    (void)a;
    (void)err;
    p->area_for = prop_area;
    p->ctx = strstr(path, "bad") ? &per_kg_bad : &per_kg_ok;
    snprintf(p->description, sizeof p->description, "test table");
    return CU_OK;
}

TEST(certify_case_adaptive_vent_policy_hook)
{
    char path[1200];
    cu_case *cs = calloc(1, sizeof *cs);
    cu_certification cert;
    cu_error err;
    cu_case_hooks hooks = {table_loader};
    write_case(tmp_path(path, sizeof path, "adaptive.yaml"), "standards/din14151-3.yaml",
               "  vents: {table: table.yaml}\n  restrict: {positions: [centre], impactors: [sphere]}\n");
    CHECK_INT(cu_case_load(path, &hooks, cs, &err), CU_OK);
    CHECK_INT(cs->vents.kind, CU_VENTS_TABLE);
    CHECK(strstr(cs->vents.path, "table.yaml") != NULL);
    CHECK_INT(cu_certify_prepare(cs, &cert, &err), CU_OK);
    CHECK_INT(cert.n_scenes, 3);
    for (size_t i = 0; i < cert.n_scenes; i++)
        CHECK_NEAR(cert.scenes[i].scene.vent_area_m2, 0.002 * cert.scenes[i].scene.impactor.mass_kg, 1e-15);
    cu_certification_free(&cert);
    cu_case_free(cs);

    /* without a reader the table form is refused, at the table key */
    CHECK_INT(cu_case_load(path, NULL, cs, &err), CU_EINPUT);
    CHECK(strstr(err.message, "not available") != NULL);
    CHECK_INT(err.line, 4);
    cu_case_free(cs);

    /* an area outside the cushion's range is bad input, not a result */
    write_case(tmp_path(path, sizeof path, "adaptive-bad.yaml"), "standards/din14151-3.yaml",
               "  vents: {table: bad-table.yaml}\n");
    CHECK_INT(cu_case_load(path, &hooks, cs, &err), CU_OK);
    CHECK_INT(cu_certify_prepare(cs, &cert, &err), CU_EINPUT);
    CHECK(strstr(err.message, "outside the cushion's range") != NULL);
    cu_certification_free(&cert);
    cu_case_free(cs);
    free(cs);
}

TEST(certify_case_restrict_and_override)
{
    char path[1200];
    cu_case *cs = calloc(1, sizeof *cs);
    cu_error err;
    write_case(tmp_path(path, sizeof path, "override.yaml"), "standards/din14151-3.yaml",
               "  vents: {opening: 50 %}\n"
               "  restrict: {masses: [150 kg, 50 kg], positions: [centre, wall], impactors: [plate]}\n"
               "  overrides:\n"
               "    - {limit: clip_acceleration.chest, value: 55 g, reason: stricter test}\n"
               "    - {limit: hic15, deciding: true, reason: make HIC count}\n"
               "    - {limit: declared.cushion_mass, max: 60 kg, reason: new edition}\n");
    CHECK_INT(cu_case_load(path, NULL, cs, &err), CU_OK);
    const cu_standard *s = cs->std;
    int ic = cu_standard_find_limit(s, "clip_acceleration.chest"), ih = cu_standard_find_limit(s, "hic15");
    CHECK(ic >= 0 && s->limits[ic].value == 55.0 && s->limits[ic].overridden && s->limits[ic].original_value == 60.0);
    CHECK(s->limits[ic].prov.status == CU_PROV_ASSUMED && strstr(s->limits[ic].prov.source, "stricter test"));
    CHECK(ih >= 0 && cu_std_limit_decides(&s->limits[ih]));
    CHECK(s->declared[0].max.value == 60.0);
    CHECK_INT(cs->n_overrides, 3);
    CHECK_NEAR(cs->vents.area_m2, 0.5, 1e-15);
    cu_certification cert;
    CHECK_INT(cu_certify_prepare(cs, &cert, &err), CU_OK);
    CHECK_INT(cert.n_scenes, 4);
    CHECK(strcmp(cert.scenes[0].id, "150kg-16m-centre-plate") == 0);
    CHECK(strcmp(cert.scenes[3].id, "50kg-16m-wall-plate") == 0);
    CHECK_INT(cert.declared[0].verdict, CU_VERDICT_PASS);
    CHECK_NEAR(cert.declared[0].margin_max, 5.0, 1e-12);
    cu_certification_free(&cert);
    cu_case_free(cs);
    free(cs);
}

typedef struct {
    const char *name;
    const char *body;
    int line;            /* expected error line in the case file (0: do not check) */
    const char *message;
} bad_case_file;

static const bad_case_file bad_cases[] = {
    {"vent_area_outside", "  vents: {area: 2 m^2}\n", 4, "within the cushion's range"},
    {"vent_area_no_unit", "  vents: {area: 0.3}\n", 4, "with its unit"},
    {"vents_missing", "  solver: {rtol: 1e-8}\n", 2, "missing required key 'vents'"},
    {"table_not_available", "  vents: {table: t.yaml}\n", 4, "not available"},
    {"override_unknown_limit", "  vents: {area: 0.3 m^2}\n  overrides:\n    - {limit: clip.knee, value: 5 g, reason: x}\n", 6,
     "expected a limit of the standard"},
    {"override_without_reason", "  vents: {area: 0.3 m^2}\n  overrides:\n    - {limit: hic15, value: 500}\n", 6,
     "missing required key 'reason'"},
    {"override_without_unit", "  vents: {area: 0.3 m^2}\n  overrides:\n    - {limit: clip_acceleration.head, value: 70, reason: x}\n",
     6, "without a unit"},
    {"restrict_unknown_position", "  vents: {area: 0.3 m^2}\n  restrict: {positions: [corner]}\n", 5,
     "expected a position of the standard's matrix"},
    {"restrict_unknown_mass", "  vents: {area: 0.3 m^2}\n  restrict: {masses: [80 kg]}\n", 5, "expected a mass"},
    {"case_gravity", "  vents: {area: 0.3 m^2}\n  ambient: {gravity: 9.8 m/s^2}\n", 5, "gravity of a certification"},
    {"unknown_key", "  vents: {area: 0.3 m^2}\n  colour: red\n", 5, "unknown key 'colour'"},
};

TEST(certify_case_bad_files)
{
    cu_case *cs = calloc(1, sizeof *cs);
    for (size_t i = 0; i < sizeof bad_cases / sizeof bad_cases[0]; i++) {
        const bad_case_file *b = &bad_cases[i];
        char path[1200], name[128];
        snprintf(name, sizeof name, "bad-%s.yaml", b->name);
        write_case(tmp_path(path, sizeof path, name), "standards/din14151-3.yaml", b->body);
        cu_error err;
        cu_error_clear(&err);
        cu_status st = cu_case_load(path, NULL, cs, &err);
        if (st != CU_EINPUT)
            tst_fail(__FILE__, __LINE__, "%s: status %d, expected CU_EINPUT", b->name, st);
        if (b->line && err.line != b->line)
            tst_fail(__FILE__, __LINE__, "%s: line %d, expected %d (%s)", b->name, err.line, b->line, err.message);
        if (err.column <= 0)
            tst_fail(__FILE__, __LINE__, "%s: no column", b->name);
        if (strcmp(err.file, path))
            tst_fail(__FILE__, __LINE__, "%s: file '%s'", b->name, err.file);
        if (!strstr(err.message, b->message))
            tst_fail(__FILE__, __LINE__, "%s: message '%s' lacks '%s'", b->name, err.message, b->message);
        cu_case_free(cs);
    }
    free(cs);
}

/* A case on the DIN standard with body's keys, loaded into cs and prepared into cert: 0 on success. */
static int prepare_din(const char *name, const char *body, cu_case *cs, cu_certification *cert)
{
    char path[1200];
    cu_error err;
    write_case(tmp_path(path, sizeof path, name), "standards/din14151-3.yaml", body);
    CHECK_INT(cu_case_load(path, NULL, cs, &err), CU_OK);
    CHECK_INT(cu_certify_prepare(cs, cert, &err), CU_OK);
    return cert->n_scenes ? 0 : -1;
}

TEST(certify_real_solver_failure_and_max_time_are_inconclusive)
{
    cu_case *cs = calloc(1, sizeof *cs);
    cu_error err;
    cu_certification cert;
    /* a step limit far too small: the run fails */
    if (prepare_din("steps.yaml",
                    "  vents: {area: 0.5 m^2}\n  solver: {max_steps: 20}\n"
                    "  restrict: {masses: [150 kg], positions: [centre], impactors: [sphere]}\n",
                    cs, &cert))
        goto out;
    CHECK_INT(cu_certify_run(&cert, 1, &err), CU_OK);
    CHECK_INT(cert.n_scenes, 1);
    CHECK(cert.scenes[0].sim_status != CU_OK);
    CHECK_INT(cert.scenes[0].verdict, CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(cert.overall, CU_VERDICT_FAIL); /* the declared cushion mass (55 kg > 50 kg) fails anyway */
    cu_certification_free(&cert);
    cu_case_free(cs);

    /* the impact cut short at max_time: no result, never a PASS */
    if (prepare_din("steps.yaml",
                    "  vents: {area: 0.5 m^2}\n  solver: {max_time: 20 ms}\n"
                    "  restrict: {masses: [150 kg], positions: [centre], impactors: [sphere]}\n"
                    "  overrides: [{limit: declared.cushion_mass, max: 60 kg, reason: test}]\n",
                    cs, &cert))
        goto out;
    CHECK_INT(cu_certify_run(&cert, 1, &err), CU_OK);
    CHECK_INT(cert.scenes[0].res.end, CU_END_MAX_TIME);
    CHECK_INT(cert.scenes[0].verdict, CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(cert.overall, CU_VERDICT_INCONCLUSIVE);
    cu_certification_free(&cert);
    cu_case_free(cs);
out:
    free(cs);
}

/* The re-run on doubt of a scene at a loose tolerance: the first run's step cap was widened
 * (solver.h) and its energy audit failed (1.2e-3 of the impact energy at rtol 1e-3 on the SP 16
 * central 150 kg); the re-run at rtol/100 holds the cap at the default tolerance's (2 ms here),
 * passes the audit, and the scene keeps the case's settings for whoever copies it. */
TEST(certify_rerun_on_doubt_holds_the_step_cap_a_loose_tolerance_widened)
{
    cu_case *cs = calloc(1, sizeof *cs);
    cu_error err;
    cu_certification cert;
    if (prepare_din("loose.yaml",
                    "  vents: {area: 0.3 m^2}\n  solver: {rtol: 1e-3}\n"
                    "  restrict: {masses: [150 kg], positions: [centre], impactors: [sphere]}\n",
                    cs, &cert))
        goto out;
    CHECK_INT(cu_certify_run(&cert, 1, &err), CU_OK);
    const cu_cert_scene *sc = &cert.scenes[0];
    CHECK(sc->refined_from_rtol == 1e-3);
    CHECK(strstr(sc->refine_cause, "energy") != NULL);
    CHECK(sc->energy_ok);
    CHECK(sc->errs.run_max_step_s <= 2e-3);
    CHECK(sc->errs.check_max_step_s * 2.0 <= sc->errs.run_max_step_s * (1.0 + 1e-12));
    CHECK(sc->scene.solver.rtol == 1e-3);
    CHECK_INT(sc->scene.solver.max_step_auto, 1);
    /* what the first run had: the widened cap, 4.6x the default at 1e-3 (10^4^(1/6)) */
    CHECK(cu_solver_run_cap_s(&sc->scene.solver, CU_METHOD_RK8PD, sc->scene.cushion.height_m,
                              sc->scene.impact_velocity_m_s) > 4.0 * sc->errs.run_max_step_s);
    cu_certification_free(&cert);
    cu_case_free(cs);
out:
    free(cs);
}

/* series.json from the elements the workers formatted (cu_certify_run with after_scene set) is
 * byte for byte the file the writer formats itself, also for a scene whose run failed. */
TEST(certify_series_formatted_on_workers_same_bytes)
{
    cu_case *cs = calloc(1, sizeof *cs);
    cu_error err;
    cu_certification cert;
    if (prepare_din("series.yaml",
                    "  vents: {area: 0.5 m^2}\n"
                    "  restrict: {masses: [150 kg, 50 kg], positions: [centre], impactors: [sphere]}\n",
                    cs, &cert))
        goto out;
    cert.after_scene = cu_cert_series_format_scene;
    CHECK_INT(cu_certify_run(&cert, 2, &err), CU_OK);
    CHECK_INT(cert.n_scenes, 2);
    /* a failed run as the second scene: its element carries "series": null */
    cert.scenes[1].sim_status = CU_EINTERNAL;
    CHECK_INT(cu_cert_series_format_scene(&cert.scenes[1]), 0);
    char *a = NULL, *b = NULL;
    size_t na = 0, nb = 0;
    FILE *fa = open_memstream(&a, &na);
    cu_cert_series_json(fa, &cert);
    fclose(fa);
    for (size_t i = 0; i < cert.n_scenes; i++) {
        CHECK(cert.scenes[i].series_text != NULL);
        free(cert.scenes[i].series_text);
        cert.scenes[i].series_text = NULL;
    }
    FILE *fb = open_memstream(&b, &nb);
    cu_cert_series_json(fb, &cert);
    fclose(fb);
    CHECK(na > 1000);
    CHECK_INT(na, nb);
    CHECK(na == nb && memcmp(a, b, na) == 0);
    CHECK(strstr(a, "\"series\":null") != NULL);
    free(a);
    free(b);
    cu_certification_free(&cert);
    cu_case_free(cs);
out:
    free(cs);
}

/* ---- the program ------------------------------------------------------------------------ */

static long file_size(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fclose(f);
    return n;
}

static int count_lines(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    int n = 0, c;
    while ((c = fgetc(f)) != EOF)
        n += c == '\n';
    fclose(f);
    return n;
}

TEST(cli_certify_jobs_1_and_2_byte_identical)
{
    static char buf[65536];
    char d1[1200], d2[1200];
    tmp_path(d1, sizeof d1, "sp16-j1");
    tmp_path(d2, sizeof d2, "sp16-j2");
    int rc1 = tst_run(buf, sizeof buf, "'%s' certify cases/sp16/certify.yaml --jobs 1 --out '%s'", tst_cushion_bin(), d1);
    CHECK_INT(rc1, 0); /* the large cushion passes every scene, the edge included (docs/certify.md) */
    CHECK(strstr(buf, "overall: PASS") != NULL);
    CHECK(strstr(buf, "24 PASS, 0 FAIL, 0 INCONCLUSIVE") != NULL);
    int rc2 = tst_run(buf, sizeof buf, "'%s' certify cases/sp16/certify.yaml --jobs 2 --out '%s' --quiet", tst_cushion_bin(),
                      d2);
    CHECK_INT(rc2, 0);
    CHECK(strstr(buf, "overall") == NULL); /* --quiet */
    char cmd[8000];
    snprintf(cmd, sizeof cmd,
             "cmp '%s/results.json' '%s/results.json' && cmp '%s/results.csv' '%s/results.csv' && "
             "cmp '%s/series.json' '%s/series.json'",
             d1, d2, d1, d2, d1, d2);
    CHECK_INT(tst_run(buf, sizeof buf, "%s", cmd), 0);
    char p[1300];
    snprintf(p, sizeof p, "%s/results.json", d1);
    CHECK(file_size(p) > 100000);
    CHECK(file_size(p) < 1000000); /* the time series are in series.json (issue 14) */
    snprintf(p, sizeof p, "%s/series.json", d1);
    CHECK(file_size(p) > 1000000);
    /* the impact's series are not in the results (the tip-over summary keeps its short tilt
     * history): no acceleration series there, one per scene in series.json */
    CHECK_INT(tst_run(buf, sizeof buf, "grep -c '\"accel_g\": *\\[' '%s/results.json'", d1), 1); /* none: exit 1 */
    CHECK_INT(tst_run(buf, sizeof buf, "grep -q '\"accel_g\":\\[' '%s/series.json'", d1), 0);
    snprintf(p, sizeof p, "%s/results.csv", d1);
    CHECK_INT(count_lines(p), 25); /* a header and the 24 scenes */
    snprintf(p, sizeof p, "%s/timing.json", d2);
    CHECK(file_size(p) > 0);
    /* the timing file differs in its jobs entry: it is not part of the results */
    snprintf(cmd, sizeof cmd, "grep -c '\"jobs\": 2' '%s/timing.json'", d2);
    CHECK_INT(tst_run(buf, sizeof buf, "%s", cmd), 0);
    /* provenance in the results */
    snprintf(cmd, sizeof cmd, "grep -c '\"sha256\": \"[0-9a-f]\\{64\\}\"' '%s/results.json'", d1);
    CHECK_INT(tst_run(buf, sizeof buf, "%s", cmd), 0);
    CHECK(atoi(buf) == 3); /* case, standard, cushion */
}

TEST(cli_certify_pass_exit_0_and_json_stdout)
{
    static char buf[1 << 20];
    char path[1200], out[1200];
    /* 0.1 m^2: the 150 kg body at the centre keeps 0.18 m of clearance at 45.7 g (funnel slope 1.54) */
    write_case(tmp_path(path, sizeof path, "pass.yaml"), "standards/din14151-3.yaml",
               "  vents: {area: 0.1 m^2}\n"
               "  restrict: {masses: [150 kg], positions: [centre], impactors: [sphere]}\n"
               "  overrides: [{limit: declared.cushion_mass, max: 60 kg, reason: test of the exit status}]\n");
    tmp_path(out, sizeof out, "pass-out");
    int rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s' --json - 2>/dev/null", tst_cushion_bin(), path, out);
    CHECK_INT(rc, 0);
    CHECK(buf[0] == '{');
    CHECK(strstr(buf, "\"format\": \"cushion-certify-results\"") != NULL);
    CHECK(strstr(buf, "\"verdict\": \"PASS\"") != NULL);
    CHECK(strstr(buf, "\"override_reason\": \"test of the exit status\"") == NULL); /* a declared check, listed in overrides */
    CHECK(strstr(buf, "\"reason\": \"test of the exit status\"") != NULL);

    /* a stricter limit by override turns it into a FAIL: exit 1 */
    write_case(path, "standards/din14151-3.yaml",
               "  vents: {area: 0.1 m^2}\n"
               "  restrict: {masses: [150 kg], positions: [centre], impactors: [sphere]}\n"
               "  overrides: [{limit: declared.cushion_mass, max: 60 kg, reason: test},\n"
               "              {limit: clip_acceleration.chest, value: 40 g, reason: stricter}]\n");
    rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s'", tst_cushion_bin(), path, out);
    CHECK_INT(rc, 1);
    CHECK(strstr(buf, "clip_acceleration.chest violated") != NULL);
}

TEST(cli_certify_bad_input_exit_2)
{
    static char buf[16384];
    char spath[1200], cpath[1200], out[1200], want[1400];
    tmp_path(out, sizeof out, "bad-out");
    /* an unknown criterion in the standard: reported in the standard file, with line and column */
    FILE *in = fopen("standards/din14151-3.yaml", "r");
    FILE *o = fopen(tmp_path(spath, sizeof spath, "bad-std.yaml"), "w");
    int line = 0, bad_line = 0;
    char l[2048];
    while (in && o && fgets(l, sizeof l, in)) {
        line++;
        if (!bad_line && !strncmp(l, "    hic36:", 10)) {
            fputs("    hic99:\n", o);
            bad_line = line;
        } else {
            fputs(l, o);
        }
    }
    if (in)
        fclose(in);
    if (o)
        fclose(o);
    CHECK(bad_line > 0);
    write_case(tmp_path(cpath, sizeof cpath, "bad-std-case.yaml"), spath, "  vents: {area: 0.3 m^2}\n");
    int rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s'", tst_cushion_bin(), cpath, out);
    CHECK_INT(rc, 2);
    snprintf(want, sizeof want, "%s:%d:5: field 'standard.criteria.hic99': unknown criterion 'hic99'", spath, bad_line);
    if (!strstr(buf, want))
        tst_fail(__FILE__, __LINE__, "stderr lacks \"%s\": %s", want, buf);
    CHECK(access(out, F_OK) != 0); /* nothing written */

    /* a settings table that is not there: reported at the `table` key */
    write_case(cpath, "standards/din14151-3.yaml", "  vents: {table: no-such-adaptation.yaml}\n");
    rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s'", tst_cushion_bin(), cpath, out);
    CHECK_INT(rc, 2);
    CHECK(strstr(buf, "no-such-adaptation.yaml") != NULL);
    snprintf(want, sizeof want, "%s:4:", cpath);
    CHECK(strstr(buf, want) != NULL);

    rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --jobs 0", tst_cushion_bin(), cpath);
    CHECK_INT(rc, 2);
    rc = tst_run(buf, sizeof buf, "'%s' certify no-such-case.yaml", tst_cushion_bin());
    CHECK_INT(rc, 2);
    CHECK(strstr(buf, "no-such-case.yaml") != NULL);
    CHECK(access(out, F_OK) != 0);
}
