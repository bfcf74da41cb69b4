/* test_adapt_safe.c -- the safe side of the adaptation end to end (issue 11, sections 2 and 3):
 * every setting adapt calls feasible passes `verify` as printed, infeasible areas are said and
 * make adapt exit 1, printed settings are rounded toward safety, and lookup's worst case within
 * the estimation error is not beaten by dense sampling.  Small area grids keep it cheap. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adapt.h"
#include "adapt_table.h"
#include "adapt_verify.h"
#include "simulate.h"
#include "tst.h"
#include "tst_adapt.h"

/* `cushion adapt CASE --areas AREAS` into a fresh directory; the table read back.  Returns the
 * exit status (or -1 when the table cannot be read). */
static int adapt_case(const char *case_path, const char *areas, const char *tag, cu_adapt_table *t, char *tab,
                      size_t tabsize)
{
    char dir[1200], buf[8192], opt[64] = "";
    snprintf(dir, sizeof dir, "%s/safe-%s", tst_tmpdir(), tag);
    snprintf(tab, tabsize, "%s/adaptation.yaml", dir);
    if (areas)
        snprintf(opt, sizeof opt, "--areas %s", areas);
    int rc = tst_run(buf, sizeof buf, "'%s' adapt '%s' %s --no-maps --no-sensitivity --jobs 2 --quiet --out '%s' 2>&1",
                     tst_cushion_bin(), case_path, opt, dir);
    cu_error err;
    if (cu_adapt_table_read(tab, t, &err) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "%s: no table (%s): %s", case_path, err.message, buf);
        return -1;
    }
    return rc;
}

/* adapt, then the inspector on the same table: every area adapt calls feasible passes, every
 * other one fails, adapt's exit status says whether there were infeasible areas, and every
 * feasible setting is exactly its printed opening. */
static void adapt_then_verify(const char *case_path, const char *areas, const char *tag, int placard)
{
    cu_adapt_table *t = calloc(1, sizeof *t);
    char tab[1300];
    int rc = adapt_case(case_path, areas, tag, t, tab, sizeof tab);
    if (rc < 0) {
        free(t);
        return;
    }
    int na = t->n_mass_areas * t->n_vel_areas, infeasible = 0;
    for (int i = 0; i < na; i++) {
        const cu_adapt_robust_result *r = &t->areas[i].r;
        int ok = r->feasible && r->printed.ok;
        infeasible += !ok;
        if (!ok) {
            CHECK(r->violated != 0); /* the table says what the least-bad setting violates */
            CHECK_INT(r->governing, CU_GOV_INFEASIBLE);
        }
    }
    CHECK_INT(rc, infeasible ? 1 : 0);
    cu_cushion cu;
    cu_ambient amb;
    cu_ambient_default(&amb);
    cu_error err;
    CHECK_INT(cu_cushion_load(t->cushion_path, &cu, &amb, &err), CU_OK);
    cu_verify_opts vo;
    cu_verify_opts_default(&vo);
    vo.jobs = 2;
    cu_verify_result vr;
    memset(&vr, 0, sizeof vr);
    CHECK_INT(cu_adapt_verify(t, t->cushion_path, t->standard_path[0] ? t->standard_path : NULL, &vo, &vr, &err), CU_OK);
    CHECK(vr.coverage_ok && vr.provenance_ok);
    for (int i = 0; i < na && vr.areas; i++) {
        const cu_adapt_robust_result *r = &t->areas[i].r;
        int ok = r->feasible && r->printed.ok;
        if (ok && vr.areas[i].verdict != CU_VERIFY_PASS)
            tst_fail(__FILE__, __LINE__, "%s area %d,%d: adapt says feasible, verify says %s: %s", case_path,
                     t->areas[i].k + 1, t->areas[i].l + 1, cu_verify_verdict_name(vr.areas[i].verdict),
                     vr.areas[i].reason);
        if (!ok)
            CHECK_INT(vr.areas[i].verdict, CU_VERIFY_FAIL);
        if (ok) {
            /* the placard's text, read back as a crew would, is the verified vent area */
            char txt[64];
            double p;
            cu_adapt_printed_text(&r->printed, txt, sizeof txt);
            CHECK(sscanf(txt, "%lf", &p) == 1);
            CHECK(cu_adapt_printed_area(&cu, p) == r->area_m2);
        }
    }
    CHECK_INT(vr.verdict, infeasible ? CU_VERIFY_FAIL : CU_VERIFY_PASS);
    if (placard) {
        /* the placard of this table: "no safe setting" where the table has none, and every
         * printed opening is one of the table's printed settings */
        char dir[1300], json[1400], pdf[1400], *txt = malloc(65536);
        snprintf(dir, sizeof dir, "%s", tab);
        char *slash = strrchr(dir, '/');
        if (slash)
            *slash = '\0';
        snprintf(json, sizeof json, "%.1300s/adaptation.json", dir);
        snprintf(pdf, sizeof pdf, "%.1300s/placard.pdf", dir);
        CHECK_INT(tst_run(txt, 65536, "'%s' report '%s' --template fire-service-placard --out '%s' 2>&1",
                          tst_cushion_bin(), json, pdf),
                  0);
        CHECK_INT(tst_run(txt, 65536, "pdftotext '%s' -", pdf), 0);
        CHECK((strstr(txt, "NONE") != NULL && strstr(txt, "no safe setting") != NULL) == (infeasible > 0));
        for (char *q = strstr(txt, " %"); q; q = strstr(q + 2, " %")) {
            char *b = q;
            while (b > txt && (b[-1] == '.' || (b[-1] >= '0' && b[-1] <= '9')))
                b--;
            double p;
            if (b == q || sscanf(b, "%lf", &p) != 1)
                continue;
            int known = p == 0.0 || p == 100.0; /* "0 % = vents closed" in the instruction */
            for (int i = 0; i < na && !known; i++)
                known = t->areas[i].r.printed.ok && t->areas[i].r.printed.percent == p;
            if (!known)
                tst_fail(__FILE__, __LINE__, "placard prints %g %%, not a setting of the table", p);
        }
        free(txt);
    }
    cu_verify_result_free(&vr);
    cu_adapt_table_free(t);
    free(t);
}

TEST(adapt_tables_of_every_bundled_case_pass_verify)
{
    static const char *const cases[] = {"cases/demonstrator/adapt.yaml", "cases/demonstrator/adapt-wide-vents.yaml",
                                        "cases/sp16/adapt.yaml", "cases/sp16/adapt-wide-vents.yaml"};
    char tag[32];
    for (int i = 0; i < 4; i++) {
        snprintf(tag, sizeof tag, "bundled-%d", i);
        adapt_then_verify(cases[i], "2x1", tag, 0);
    }
    /* once the bundled configuration itself (5 x 5 areas), the cheapest case */
    adapt_then_verify("cases/demonstrator/adapt.yaml", NULL, "bundled-full", 1);
}

/* A ground-bound setting whose largest safe opening has a fraction of a per cent of at least
 * one half: the printed "%.0f %%" of any setting close to that bound would round up, past the
 * bound.  The printed setting must stay below it, and the naive one must fail. */
TEST(adapt_printed_setting_rounds_toward_safety)
{
    cu_scene s;
    if (tst_adapt_wide_scene(&s, 0, 0))
        return;
    cu_adapt_opts o;
    cu_adapt_opts_default(&o);
    o.inner_grid = 3;
    o.inner_maxeval = 6;
    cu_adapt_box b = {21.0, 24.0, 13.5, 14.75};
    cu_error err;
    int found = 0;
    for (int k = 0; k < 6 && !found; k++) {
        cu_adapt_limits lim;
        cu_adapt_limits_default(&lim);
        lim.accel_limit_g = 60.0;
        lim.clearance_margin_m = 0.004 * k; /* moves the bound continuously */
        cu_adapt_ws *w = cu_adapt_ws_alloc(&s, &lim, &o);
        cu_adapt_robust_result r;
        CHECK_INT(cu_adapt_robust(w, &b, NULL, &r, &err), CU_OK);
        double pub = 100.0 * cu_adapt_opening(&s.cushion, r.bound_m2), frac = pub - floor(pub);
        if (r.feasible && r.boundary_found && (r.governing == CU_GOV_GROUND || r.governing == CU_GOV_CLEARANCE) &&
            frac >= 0.55 && frac <= 0.95) {
            found = 1;
            CHECK(r.printed.ok);
            CHECK(r.printed.percent <= pub); /* on the clearance side of the bound */
            CHECK(r.area_m2 == cu_adapt_printed_area(&s.cushion, r.printed.percent));
            /* the naive rounding of the bound itself is past it: the boundary sample fails there */
            double naive = cu_adapt_printed_area(&s.cushion, round(pub));
            cu_adapt_eval e;
            CHECK_INT(cu_adapt_evaluate(w, naive, r.boundary_mass_kg, r.boundary_velocity_m_s, CU_ADAPT_FINAL, &e, &err),
                      CU_OK);
            CHECK(e.ground_contact || !(e.clearance_m - e.err_clearance_m >= lim.clearance_margin_m));
            /* the printed value itself holds there, error bar included */
            CHECK_INT(cu_adapt_evaluate(w, r.area_m2, r.boundary_mass_kg, r.boundary_velocity_m_s, CU_ADAPT_FINAL, &e,
                                        &err),
                      CU_OK);
            CHECK(!e.ground_contact && e.clearance_m - e.err_clearance_m >= lim.clearance_margin_m);
        }
        cu_adapt_ws_free(w);
    }
    CHECK(found);
}

/* lookup's worst case within the estimation error against a dense sampling of the error box at
 * the chosen setting, at the scene's settings: never on the unsafe side. */
TEST(adapt_lookup_worst_case_is_not_beaten_by_dense_sampling)
{
    cu_adapt_table *t = calloc(1, sizeof *t);
    char tab[1300];
    int rc = adapt_case("cases/demonstrator/adapt-wide-vents.yaml", "2x1", "lookup", t, tab, sizeof tab);
    if (rc < 0) {
        free(t);
        return;
    }
    cu_cushion cu;
    cu_ambient amb;
    cu_ambient_default(&amb);
    cu_error err;
    CHECK_INT(cu_cushion_load(t->cushion_path, &cu, &amb, &err), CU_OK);
    cu_scene s;
    cu_adapt_table_scene(t, &cu, &s);
    s.ambient.gravity_m_s2 = t->ambient.gravity_m_s2;
    cu_adapt_ws *w = cu_adapt_ws_alloc(&s, &t->limits, &t->opts);
    const double est[3][2] = {{7.0, 8.0}, {14.0, 10.0}, {22.0, 12.5}};
    int checked = 0;
    for (int k = 0; k < 3; k++) {
        cu_adapt_lookup_result lk;
        CHECK_INT(cu_adapt_table_lookup(t, est[k][0], est[k][1], &lk), 0);
        if (!lk.safe)
            continue;
        const cu_adapt_box *cb = &t->areas[lk.chosen].r.box;
        double worst_a = -INFINITY, min_c = INFINITY;
        int n = 4;
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++) {
                double m = est[k][0] - t->delta_kg + 2.0 * t->delta_kg * i / (n - 1);
                double v = est[k][1] - t->epsilon_m_s + 2.0 * t->epsilon_m_s * j / (n - 1);
                if (!(m >= cb->m_lo && m <= cb->m_hi && v >= cb->v_lo && v <= cb->v_hi))
                    continue; /* the bound is stated for the part inside the chosen area's box */
                cu_adapt_eval e;
                CHECK_INT(cu_adapt_evaluate(w, lk.area_m2, m, v, CU_ADAPT_FINAL, &e, &err), CU_OK);
                worst_a = fmax(worst_a, e.clip_accel_g);
                min_c = fmin(min_c, e.clearance_m);
            }
        CHECK(worst_a <= lk.worst_accel_g);
        CHECK(min_c >= lk.worst_clearance_m);
        checked++;
    }
    CHECK(checked >= 2);
    cu_adapt_ws_free(w);
    cu_adapt_table_free(t);
    free(t);
}
