/* test_report.c -- the PDF dossier (report.h) end to end: a real certification run of a small
 * matrix, an adaptation settings table written and read by the settings-table module, and a
 * validation result built from a real simulation; the PDFs are checked with poppler's pdfinfo,
 * pdffonts, pdftotext and pdftoppm.  Sections must appear exactly when their data is there. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cairo.h>

#include "adapt_case.h"
#include "adapt_run.h"
#include "adapt_table.h"
#include "config.h"
#include "fsutil.h"
#include "json.h"
#include "jsonread.h"
#include "pdfdoc.h"
#include "report.h"
#include "report_int.h"
#include "sim_output.h"
#include "simulate.h"
#include "ticks.h"
#include "tst.h"

#define DATE "2024-05-14"
#define BIG (1 << 20)

/* ---- helpers ---------------------------------------------------------------------------- */

static char *out_buf(void)
{
    static char *b;
    if (!b)
        b = malloc(BIG);
    return b;
}

static int write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return 0;
    fputs(text, f);
    return fclose(f) == 0;
}

/* rel (from the repository root, where the tests run) as an absolute path */
static void repo_path(const char *rel, char *out, size_t size)
{
    char cwd[900];
    if (getcwd(cwd, sizeof cwd))
        snprintf(out, size, "%s/%s", cwd, rel);
    else
        snprintf(out, size, "%s", rel);
}

/* pdftotext of the whole document (or one page when page > 0) into out_buf(). */
static const char *pdf_text(const char *pdf, int page)
{
    char *b = out_buf();
    if (page > 0)
        tst_run(b, BIG, "pdftotext -f %d -l %d '%s' -", page, page, pdf);
    else
        tst_run(b, BIG, "pdftotext '%s' -", pdf);
    return b;
}

static int pdf_pages(const char *pdf)
{
    char buf[4096];
    if (tst_run(buf, sizeof buf, "pdfinfo '%s'", pdf) != 0)
        return -1;
    const char *p = strstr(buf, "Pages:");
    return p ? atoi(p + 6) : -1;
}

static int same_bytes(const char *a, const char *b)
{
    FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
    int same = fa && fb;
    while (same) {
        int ca = fgetc(fa), cb = fgetc(fb);
        if (ca != cb)
            same = 0;
        if (ca == EOF || cb == EOF)
            break;
    }
    if (fa)
        fclose(fa);
    if (fb)
        fclose(fb);
    return same;
}

static int exists(const char *path) { return access(path, F_OK) == 0; }

/* Fraction of the pixels of a PNG that are not near white; -1 when it cannot be read. */
static double ink(const char *png)
{
    cairo_surface_t *s = cairo_image_surface_create_from_png(png);
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(s);
        return -1;
    }
    cairo_surface_flush(s);
    int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    int stride = cairo_image_surface_get_stride(s);
    const unsigned char *d = cairo_image_surface_get_data(s);
    long n = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const unsigned char *px = d + (size_t)y * (size_t)stride + 4 * (size_t)x;
            if (px[0] < 230 || px[1] < 230 || px[2] < 230)
                n++;
        }
    cairo_surface_destroy(s);
    return w > 0 && h > 0 ? (double)n / ((double)w * h) : 0;
}

/* A certification case of the SP 16 example in its heavy fabric (declared 55 kg, over the
 * standard's 50 kg) restricted to 150 kg, sphere, the given positions. */
static int certify(const char *name, const char *positions, char *results, size_t size)
{
    char cushion[1024], standard[1024], case_path[1200], out[1100], text[4096];
    repo_path("cases/sp16/cushion-heavy.yaml", cushion, sizeof cushion);
    repo_path("standards/din14151-3.yaml", standard, sizeof standard);
    snprintf(case_path, sizeof case_path, "%s/%s.yaml", tst_tmpdir(), name);
    snprintf(out, sizeof out, "%.900s/%.100s", tst_tmpdir(), name);
    snprintf(text, sizeof text,
             "certify:\n  name: report test %s\n  cushion: %s\n  standard: %s\n  vents: {area: 0.5 m^2}\n"
             "  restrict: {masses: [150 kg], positions: [%s], impactors: [sphere]}\n",
             name, cushion, standard, positions);
    if (!write_text(case_path, text))
        return 0;
    char buf[8192];
    int rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s' --quiet", tst_cushion_bin(), case_path, out);
    snprintf(results, size, "%.1100s/results.json", out);
    if ((rc != 0 && rc != 1) || !exists(results)) {
        tst_fail(__FILE__, __LINE__, "certify failed (%d): %s", rc, buf);
        return 0;
    }
    return 1;
}

/* ---- a certification dossier ------------------------------------------------------------ */

TEST(report_certification_dossier)
{
    char results[1200], pdf[1300], png[1300], buf[16384];
    if (!certify("cert-offc", "centre, off-centre", results, sizeof results))
        return;
    snprintf(pdf, sizeof pdf, "%s/cert-offc/dossier.pdf", tst_tmpdir());
    snprintf(png, sizeof png, "%s/cert-offc/png", tst_tmpdir());
    int rc = tst_run(buf, sizeof buf, "'%s' report '%s' --date " DATE " --png '%s'", tst_cushion_bin(), results, png);
    CHECK_INT(rc, 0);
    CHECK(strstr(buf, "dossier.pdf") != NULL);
    CHECK(exists(pdf));

    /* metadata and page count */
    CHECK_INT(tst_run(buf, sizeof buf, "pdfinfo '%s'", pdf), 0);
    CHECK(strstr(buf, "Title:") && strstr(buf, "Compliance dossier") && strstr(buf, "SP 16 example"));
    CHECK(strstr(buf, "Subject:") && strstr(buf, "Safety certification"));
    CHECK(strstr(buf, "Author:") != NULL);
    CHECK(strstr(buf, "Keywords:") && strstr(buf, "rescue cushion"));
    CHECK(strstr(buf, "CreationDate:") && strstr(buf, "May 14") && strstr(buf, "2024"));
    int pages = pdf_pages(pdf);
    CHECK(pages >= 6);

    /* every font embedded, DejaVu among them */
    CHECK_INT(tst_run(buf, sizeof buf, "pdffonts '%s'", pdf), 0);
    CHECK(strstr(buf, "DejaVuSans") != NULL);
    CHECK(strstr(buf, "DejaVuSansMono") != NULL);
    int fonts = 0, embedded = 0;
    for (char *line = strtok(buf, "\n"); line; line = strtok(NULL, "\n")) {
        if (strstr(line, "+DejaVu")) {
            fonts++;
            /* columns: name type encoding emb sub uni object id */
            embedded += strstr(line, " yes yes ") != NULL || strstr(line, " yes no ") != NULL;
        }
    }
    CHECK(fonts >= 2);
    CHECK_INT(embedded, fonts);

    /* section titles and the verdict words of this run */
    const char *text = pdf_text(pdf, 0);
    static const char *const titles[] = {"Contents", "Summary of verdicts", "Test scenes", "Numerical accuracy",
                                         "Appendix: inputs, standard values and settings", "Overall verdict",
                                         "Inputs and their SHA-256 checksums", "Values of the standard"};
    for (size_t i = 0; i < sizeof titles / sizeof titles[0]; i++)
        if (!strstr(text, titles[i]))
            tst_fail(__FILE__, __LINE__, "'%s' missing from the dossier", titles[i]);
    cu_jdoc *doc;
    cu_error e;
    CHECK(cu_jdoc_load(results, &doc, &e) == CU_OK);
    if (!doc)
        return;
    const cu_jval *root = cu_jdoc_root(doc);
    const char *overall = cu_jv_get_string(root, "verdict");
    CHECK(overall && strstr(text, overall));
    const cu_jval *scenes = cu_jv_get(root, "scenes");
    CHECK_INT(cu_jv_size(scenes), 2);
    for (size_t i = 0; i < cu_jv_size(scenes); i++) {
        const cu_jval *s = cu_jv_item(scenes, i);
        const char *id = cu_jv_get_string(s, "id"), *v = cu_jv_get_string(s, "verdict");
        CHECK(id && strstr(text, id));
        CHECK(v && strstr(text, v));
    }
    /* the declared cushion mass (55 kg against 50 kg) fails: its word is printed */
    CHECK(strstr(text, "cushion mass") != NULL);
    CHECK(strstr(text, "FAIL") != NULL);
    /* the SHA-256 of every input the run recorded */
    const cu_jval *in = cu_jv_get(root, "inputs");
    CHECK(cu_jv_size(in) >= 3);
    for (size_t i = 0; i < cu_jv_size(in); i++) {
        const char *sha = cu_jv_get_string(cu_jv_item(in, i), "sha256");
        char first[24];
        snprintf(first, sizeof first, "%.20s", sha ? sha : "?");
        CHECK(strstr(text, first) != NULL);
    }
    /* an off-centre scene: the tilt over time is shown next to the acceleration (a scene page,
     * beyond what the whole text's buffer may hold) */
    int tilt_page = 0;
    for (int pg = 1; pg <= pages && !tilt_page; pg++)
        if (strstr(pdf_text(pdf, pg), "tilt about the base edge"))
            tilt_page = pg;
    CHECK(tilt_page > 0);
    /* layout (issue 15): a scene's heading, criteria table and figures with their captions on one
     * page each (one page per scene: was three), and no identifier cut at a line's end, neither
     * with a hyphen inside a word nor after an underscore */
    int scene_pages = 0, cut = 0;
    for (int pg = 1; pg <= pages; pg++) {
        const char *t = pdf_text(pdf, pg);
        scene_pages += strstr(t, "Criteria of scene") || strstr(t, "Time t"); /* a scene's table or charts */
        for (const char *u = strchr(t, '_'); u; u = strchr(u + 1, '_')) {
            const char *q = u + 1;
            while (*q >= 'a' && *q <= 'z')
                q++;
            cut += q > u + 1 && q[0] == '-' && q[1] == '\n';
            cut += q == u + 1 && q[0] == '\n'; /* "min_" at the end of a line */
        }
    }
    CHECK_INT(scene_pages, 2);
    CHECK_INT(cut, 0);
    for (size_t i = 0; i < cu_jv_size(scenes); i++) {
        const char *id = cu_jv_get_string(cu_jv_item(scenes, i), "id");
        char head[160], crit[160], acc[160];
        snprintf(head, sizeof head, "Scene %s", id ? id : "?");
        snprintf(crit, sizeof crit, "Criteria of scene %s", id ? id : "?");
        snprintf(acc, sizeof acc, "acceleration of scene %s", id ? id : "?");
        int on = 0;
        for (int pg = 1; pg <= pages; pg++) {
            const char *t = pdf_text(pdf, pg);
            if (strstr(t, crit))
                on = pg;
        }
        CHECK(on > 0);
        const char *t = on ? pdf_text(pdf, on) : "";
        /* the table, the acceleration caption, the other charts' caption, on one page; the
         * contact force is the acceleration chart's right-hand scale (the series' force is the
         * acceleration times the body's weight), not a chart of its own */
        CHECK(strstr(t, head) && strstr(t, acc) && strstr(t, "maximum penetration"));
        CHECK(strstr(t, "Contact force F / kN") != NULL);
    }
    text = pdf_text(pdf, 0);
    /* no data for these */
    CHECK(strstr(text, "Validation against drop tests") == NULL);
    CHECK(strstr(text, "Adaptive vent settings") == NULL);
    CHECK(strstr(text, "Sensitivity studies") == NULL);
    /* page N of M */
    char pn[64];
    snprintf(pn, sizeof pn, "page 1 of %d", pages);
    CHECK(strstr(text, pn) != NULL);
    cu_jdoc_free(doc);

    /* the charts as PNGs */
    char p[1500];
    snprintf(p, sizeof p, "%s/scene-150kg-16m-centre-sphere-acceleration.png", png);
    CHECK(exists(p));
    CHECK(ink(p) > 0.02);
    snprintf(p, sizeof p, "%s/scene-150kg-16m-off-centre-sphere-tilt.png", png);
    CHECK(exists(p));
    snprintf(p, sizeof p, "%s/scene-150kg-16m-centre-sphere-tilt.png", png);
    CHECK(!exists(p)); /* a central impact on level ground without horizontal speed: not checked */
    snprintf(p, sizeof p, "%s/scene-150kg-16m-centre-sphere-envelope.png", png);
    CHECK(exists(p));
    snprintf(p, sizeof p, "%s/limit-curves.png", png);
    CHECK(exists(p));
    snprintf(p, sizeof p, "%s/scene-150kg-16m-centre-sphere-pressure.png", png);
    CHECK(exists(p));
    snprintf(p, sizeof p, "%s/scene-150kg-16m-centre-sphere-force.png", png);
    CHECK(!exists(p)); /* the force reads off the acceleration chart's right-hand scale */
    /* a force that is not the acceleration times one constant gets its chart back (the first
     * scene's first force sample changed; the second scene untouched) */
    char alt[1400];
    snprintf(alt, sizeof alt, "%s/cert-offc-force", tst_tmpdir());
    CHECK_INT(tst_run(buf, sizeof buf,
                      "mkdir -p '%s' && cp '%s' '%s/' && sed '0,/\"force_N\":\\[0,/s//\"force_N\":[5000,/' "
                      "'%s/cert-offc/series.json' > '%s/series.json' && '%s' report '%s/results.json' --date " DATE
                      " --png '%s/png'",
                      alt, results, alt, tst_tmpdir(), alt, tst_cushion_bin(), alt, alt),
              0);
    snprintf(p, sizeof p, "%s/png/scene-150kg-16m-centre-sphere-force.png", alt);
    CHECK(exists(p));
    snprintf(p, sizeof p, "%s/png/scene-150kg-16m-off-centre-sphere-force.png", alt);
    CHECK(!exists(p));

    /* every page has something on it; the scene pages carry charts */
    char pre[1400];
    snprintf(pre, sizeof pre, "%s/cert-offc/page", tst_tmpdir());
    CHECK_INT(tst_run(buf, sizeof buf, "pdftoppm -r 30 -png '%s' '%s'", pdf, pre), 0);
    double most = 0;
    for (int k = 1; k <= pages; k++) {
        snprintf(p, sizeof p, "%s-%0*d.png", pre, pages >= 10 ? 2 : 1, k);
        double f = ink(p);
        if (!(f > 0.003))
            tst_fail(__FILE__, __LINE__, "page %d looks blank (ink %.4f)", k, f);
        most = fmax(most, f);
    }
    CHECK(most > 0.05);

    /* reproducible: the same inputs in process give the same bytes */
    char again[1400];
    snprintf(again, sizeof again, "%s/cert-offc/again.pdf", tst_tmpdir());
    cu_report_opts o;
    memset(&o, 0, sizeof o);
    o.out_pdf = again;
    o.date = DATE;
    cu_report_info info;
    CHECK(cu_report_write_opts(results, &o, &info, &e) == CU_OK);
    CHECK_INT(info.pages, pages);
    CHECK(same_bytes(pdf, again));
    CHECK(strstr(info.omitted, "validation") != NULL);
    CHECK(strstr(info.omitted, "scenes") == NULL);
}

/* The bundled SP 16 certification (24 scenes, the edge scenes with their tilt): every scene on
 * one page of its own or shared, so the dossier is at most one page per scene longer than the
 * same dossier without its scenes section, plus the section's opening page (heading, intro and
 * the key of the limit curves).  Was 59 pages against 11 without scenes: two per scene. */
TEST(report_bundled_dossier_one_page_per_scene)
{
    char out[1100], results[1200], pdf[1300], tpl[1200], bare[1300], buf[8192];
    snprintf(out, sizeof out, "%s/sp16-pages", tst_tmpdir());
    int rc = tst_run(buf, sizeof buf, "'%s' certify cases/sp16/certify.yaml --jobs 2 --quiet --out '%s'",
                     tst_cushion_bin(), out);
    CHECK_INT(rc, 0);
    snprintf(results, sizeof results, "%s/results.json", out);
    cu_jdoc *doc;
    cu_error e;
    CHECK(cu_jdoc_load(results, &doc, &e) == CU_OK);
    if (!doc)
        return;
    int nscenes = (int)cu_jv_size(cu_jv_get(cu_jdoc_root(doc), "scenes"));
    CHECK(nscenes >= 20);
    cu_report_opts o;
    memset(&o, 0, sizeof o);
    snprintf(pdf, sizeof pdf, "%s/dossier.pdf", out);
    o.out_pdf = pdf;
    o.date = DATE;
    cu_report_info info;
    CHECK(cu_report_write_opts(results, &o, &info, &e) == CU_OK);
    CHECK_INT(info.scenes_laid_out, nscenes);
    CHECK_INT(info.scene_max_pages, 1);
    /* the scenes take at most one page each between the front and the back matter */
    CHECK(info.scene_first_page > 1 && info.scene_last_page - info.scene_first_page + 1 <= nscenes);
    /* the same results without the scenes section */
    snprintf(tpl, sizeof tpl, "%s/no-scenes.yaml", out);
    CHECK(write_text(tpl, "template: {name: no-scenes, kind: dossier}\n"
                          "document: {title: Compliance dossier, number_headings: true, contents: true}\n"
                          "sections: [cover, summary, numerics, appendix]\n"));
    snprintf(bare, sizeof bare, "%s/bare.pdf", out);
    o.out_pdf = bare;
    o.template_path = tpl;
    cu_report_info info0;
    CHECK(cu_report_write_opts(results, &o, &info0, &e) == CU_OK);
    CHECK_INT(info0.scenes_laid_out, 0);
    CHECK(info.pages <= info0.pages + nscenes + 1);
    /* page by page: each scene's heading, criteria table and figure captions together */
    const cu_jval *sc = cu_jv_get(cu_jdoc_root(doc), "scenes");
    int pg = info.scene_first_page;
    for (int i = 0; i < nscenes; i++) {
        const char *id = cu_jv_get_string(cu_jv_item(sc, (size_t)i), "id");
        char crit[160], acc[160];
        snprintf(crit, sizeof crit, "Criteria of scene %s:", id ? id : "?");
        snprintf(acc, sizeof acc, "acceleration of scene %s ", id ? id : "?");
        while (pg <= info.scene_last_page && !strstr(pdf_text(pdf, pg), crit))
            pg++;
        const char *t = pg <= info.scene_last_page ? pdf_text(pdf, pg) : "";
        if (!strstr(t, crit) || !strstr(t, acc) || !strstr(t, "maximum penetration"))
            tst_fail(__FILE__, __LINE__, "scene %s: table and figures not on one page", id ? id : "?");
    }
    cu_jdoc_free(doc);
}

/* Centre impacts only: no scene can tip, so nothing about stability; no measured data, so no
 * validation section. */
TEST(report_sections_follow_the_data)
{
    char results[1200], pdf[1300], png[1300], buf[8192];
    if (!certify("cert-centre", "centre", results, sizeof results))
        return;
    snprintf(pdf, sizeof pdf, "%s/cert-centre/dossier.pdf", tst_tmpdir());
    snprintf(png, sizeof png, "%s/cert-centre/png", tst_tmpdir());
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --date " DATE " --png '%s'", tst_cushion_bin(), results, png), 0);
    const char *text = pdf_text(pdf, 0);
    CHECK(strstr(text, "Test scenes") != NULL);
    CHECK(strstr(text, "Stability margin") == NULL);
    CHECK(strstr(text, "Stability (tip-over)") == NULL); /* no column in the verdict matrix */
    CHECK(strstr(text, "Validation against drop tests") == NULL);
    char p[1500];
    snprintf(p, sizeof p, "%s/scene-150kg-16m-centre-sphere-stability.png", png);
    CHECK(!exists(p));
    snprintf(p, sizeof p, "%s/scene-150kg-16m-centre-sphere-acceleration.png", png);
    CHECK(exists(p));
    CHECK(strstr(text, "Error against run time") == NULL);

    /* a convergence study next to the results (the keys of `cushion convergence`) is found and
     * gives the work-precision chart */
    char conv[1300];
    snprintf(conv, sizeof conv, "%s/cert-centre/convergence.json", tst_tmpdir());
    FILE *f = fopen(conv, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    cu_json j;
    cu_json_init(&j, f, 1);
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "scene", "MARKERSTUDY scene");
    cu_json_key(&j, "reference");
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "method", "rk8pd");
    cu_json_kv_string(&j, "confirmed_by", "bsimp");
    cu_json_kv_number(&j, "rtol", 1e-12);
    cu_json_kv_number(&j, "disagreement_rel", 3e-9);
    cu_json_end_object(&j);
    cu_json_key(&j, "runs");
    cu_json_begin_array(&j);
    static const char *const methods[2] = {"rk8pd", "bsimp"};
    for (int m = 0; m < 2; m++)
        for (int k = 3; k <= 9; k += 2) {
            cu_json_begin_object(&j);
            cu_json_kv_string(&j, "method", methods[m]);
            cu_json_kv_number(&j, "rtol", pow(10.0, -k));
            cu_json_kv_bool(&j, "ok", 1);
            cu_json_kv_number(&j, "wall_s", (m ? 3e-3 : 1e-3) * (1 + 0.4 * k));
            cu_json_kv_number(&j, "max_rel_err", pow(10.0, -k + 1 - m));
            cu_json_end_object(&j);
        }
    cu_json_end_array(&j);
    cu_json_end_object(&j);
    CHECK(fclose(f) == 0);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --date " DATE " --png '%s'", tst_cushion_bin(), results, png), 0);
    text = pdf_text(pdf, 0);
    CHECK(strstr(text, "Error against run time") != NULL);
    CHECK(strstr(text, "MARKERSTUDY") != NULL);
    snprintf(p, sizeof p, "%s/numerics-work-precision-1.png", png);
    CHECK(exists(p) && ink(p) > 0.02);
    /* the input list names it with its checksum */
    char sha[65];
    cu_error e;
    CHECK(cu_sha256_file(conv, sha, &e) == CU_OK);
    char first[24];
    snprintf(first, sizeof first, "%.20s", sha);
    CHECK(strstr(text, first) != NULL);

    /* the inspector's template leaves out what it does not name and keeps its own titles */
    char ins[1300];
    snprintf(ins, sizeof ins, "%s/cert-centre/inspector.pdf", tst_tmpdir());
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --template inspector-verification --out '%s' --date " DATE,
                      tst_cushion_bin(), results, ins),
              0);
    text = pdf_text(ins, 0);
    CHECK(strstr(text, "Verification report") != NULL);
    CHECK(strstr(text, "Verdicts of the re-run") != NULL);
    CHECK(strstr(text, "Numerical trust of each verdict") != NULL);
    /* the settings table was not verified in this run */
    CHECK(strstr(text, "Verification of the settings table") == NULL);
}

/* ---- validation ------------------------------------------------------------------------- */

static void write_curve(cu_json *j, const char *key, const double *t, const double *y, size_t n, double scale,
                        double ripple)
{
    cu_json_key(j, key);
    cu_json_begin_object(j);
    cu_json_key(j, "t_s");
    cu_json_begin_array(j);
    for (size_t i = 0; i < n; i += 4)
        cu_json_number(j, t[i]);
    cu_json_end_array(j);
    cu_json_key(j, "values");
    cu_json_begin_array(j);
    for (size_t i = 0; i < n; i += 4)
        cu_json_number(j, scale * y[i] + ripple * sin(900.0 * t[i]));
    cu_json_end_array(j);
    cu_json_end_object(j);
}

/* Validation results in the keys of `cushion calibrate` (docs/report.md), the curves from a real
 * simulation of a demonstrator drop; measured = false leaves the measured data out. */
static int write_validation(const char *path, int measured)
{
    cu_scene sc;
    cu_error e;
    if (cu_scene_load("cases/demonstrator/m5.7-v3-open.yaml", &sc, &e) != CU_OK)
        return 0;
    cu_sim_opts so = {CU_SIM_SERIES, 0};
    cu_sim_result res;
    cu_series ser;
    memset(&ser, 0, sizeof ser);
    if (cu_simulate(&sc, &so, &res, &ser, &e) != CU_OK)
        return 0;
    FILE *f = fopen(path, "w");
    if (!f) {
        cu_series_free(&ser);
        return 0;
    }
    cu_json j;
    cu_json_init(&j, f, 1);
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "kind", "cushion-validation");
    cu_json_key(&j, "validation");
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "case", "report test validation");
    cu_json_kv_string(&j, "cushion", "demonstrator for the report test");
    cu_json_kv_string(&j, "data_note", "made by tests/test_report.c from the model: not a measurement");
    cu_json_key(&j, "parameters");
    cu_json_begin_array(&j);
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "name", "exhaust_scale");
    cu_json_kv_string(&j, "unit", "");
    cu_json_kv_number(&j, "nominal", 1.0);
    cu_json_kv_number(&j, "value", 1.03);
    cu_json_kv_number(&j, "ci_low", 1.01);
    cu_json_kv_number(&j, "ci_high", 1.05);
    cu_json_end_object(&j);
    cu_json_end_array(&j);
    cu_json_key(&j, "tests");
    cu_json_begin_array(&j);
    for (int k = 0; k < 2; k++) {
        cu_json_begin_object(&j);
        cu_json_kv_string(&j, "name", k ? "drop B" : "drop A");
        cu_json_kv_string(&j, "quantity", "Contact force");
        cu_json_kv_string(&j, "unit", "N");
        if (measured) {
            write_curve(&j, "measured", ser.t_s, ser.force_N, ser.n, 1.02 + 0.01 * k, 4.0);
            write_curve(&j, "simulated", ser.t_s, ser.force_N, ser.n, 1.0, 0.0);
            cu_json_key(&j, "rating");
            cu_json_begin_object(&j);
            cu_json_kv_number(&j, "corridor", 0.97);
            cu_json_kv_number(&j, "phase", 1.0);
            cu_json_kv_number(&j, "magnitude", 0.95);
            cu_json_kv_number(&j, "slope", 0.91);
            cu_json_kv_number(&j, "overall", 0.96);
            cu_json_kv_string(&j, "grade", "excellent");
            cu_json_end_object(&j);
        }
        cu_json_end_object(&j);
    }
    cu_json_end_array(&j);
    cu_json_end_object(&j);
    cu_json_end_object(&j);
    cu_series_free(&ser);
    return fclose(f) == 0;
}

TEST(report_validation_only_with_measured_data)
{
    char dir[1024], json[1100], pdf[1100], buf[4096];
    snprintf(dir, sizeof dir, "%s/valid", tst_tmpdir());
    cu_error e;
    CHECK(cu_mkdir_p(dir, &e) == CU_OK);
    snprintf(json, sizeof json, "%s/validation-results.json", dir);
    snprintf(pdf, sizeof pdf, "%s/validation.pdf", dir);
    CHECK(write_validation(json, 1));
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --out '%s' --date " DATE, tst_cushion_bin(), json, pdf), 0);
    const char *text = pdf_text(pdf, 0);
    CHECK(strstr(text, "Validation against drop tests") != NULL);
    CHECK(strstr(text, "ISO/TS 18571") != NULL);
    CHECK(strstr(text, "excellent") != NULL);
    CHECK(strstr(text, "drop A") && strstr(text, "drop B"));
    CHECK(strstr(text, "exhaust_scale") != NULL);
    CHECK(strstr(text, "demonstrator for the report test") != NULL);

    /* the same results without measured curves: no validation section */
    CHECK(write_validation(json, 0));
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --out '%s' --date " DATE, tst_cushion_bin(), json, pdf), 0);
    CHECK(strstr(buf, "validation") != NULL); /* "left out for want of data: ...validation..." */
    text = pdf_text(pdf, 0);
    CHECK(strstr(text, "Validation against drop tests") == NULL);
    CHECK(strstr(text, "ISO/TS 18571") == NULL);
}

/* ---- adaptation: a settings table through its own writer and reader --------------------- */

/* Openings that fall with speed and rise with mass, so the placard has several settings. */
static double opening_of(int k, int l) { return fmin(1.0, fmax(0.0, 0.15 + 0.17 * k - 0.08 * l)); }

static int write_adaptation(const char *dir, char *table_path, size_t size, cu_adapt_table *t)
{
    cu_adapt_case *c = calloc(1, sizeof *c);
    cu_error e;
    int ok = c && cu_adapt_case_load("cases/sp16/adapt.yaml", c, &e) == CU_OK &&
             cu_adapt_table_init(t, c, 5, 5, &e) == CU_OK;
    if (!ok) {
        tst_fail(__FILE__, __LINE__, "adaptation case: %s", e.message);
        free(c);
        return 0;
    }
    for (int i = 0; i < t->n_mass_areas * t->n_vel_areas; i++) {
        cu_adapt_area *a = &t->areas[i];
        double o = opening_of(a->k, a->l);
        a->r.box = a->box;
        /* the setting is its printed opening (one decimal), as adapt writes it */
        a->r.printed.ok = 1;
        a->r.printed.digits = 1;
        a->r.printed.percent = round(1000.0 * o) / 10.0;
        o = a->r.printed.percent / 100.0;
        a->r.opening = o;
        a->r.area_m2 = t->vent_area_min_m2 + o * (t->vent_area_max_m2 - t->vent_area_min_m2);
        a->r.feasible = 1;
        a->r.converged = 1;
        a->r.governing = CU_GOV_GROUND;
        a->r.bound_m2 = a->r.area_m2;
        a->r.force.value = 4e4 + 1e3 * a->l;
        a->r.accel.value = 30.0 + 3.0 * a->l - 1.0 * a->k;
        a->r.clearance.value = 0.05 + 0.02 * a->k;
        a->r.stability.value = NAN;
        a->r.force.error = a->r.accel.error = a->r.clearance.error = a->r.stability.error = NAN;
        a->r.force.mass_kg = a->r.accel.mass_kg = a->r.clearance.mass_kg = a->box.m_hi;
        a->r.force.velocity_m_s = a->r.accel.velocity_m_s = a->r.clearance.velocity_m_s = a->box.v_hi;
        a->r.stability.mass_kg = a->r.stability.velocity_m_s = NAN;
        /* the predictions over the box that `cushion lookup` interpolates */
        a->r.grid_n = 3;
        for (int q = 0; q < 3; q++) {
            a->r.grid_mass_kg[q] = a->box.m_lo + q * (a->box.m_hi - a->box.m_lo) / 2;
            a->r.grid_velocity_m_s[q] = a->box.v_lo + q * (a->box.v_hi - a->box.v_lo) / 2;
        }
        for (int q = 0; q < 3; q++)
            for (int w = 0; w < 3; w++) {
                a->r.grid_force_N[q][w] = a->r.force.value * (0.9 + 0.05 * w);
                a->r.grid_accel_g[q][w] = a->r.accel.value * (0.9 + 0.05 * w);
                a->r.grid_clearance_m[q][w] = a->r.clearance.value * (1.1 - 0.05 * w);
                a->r.grid_stability[q][w] = NAN;
            }
    }
    t->passive.opt.area_m2 = t->vent_area_min_m2 + 0.2 * (t->vent_area_max_m2 - t->vent_area_min_m2);
    t->passive.opt.opening = 0.2;
    t->passive.opt.feasible = 1;
    t->passive.mass_kg = t->mass_max_kg;
    t->passive.velocity_m_s = t->vel_max_m_s;
    snprintf(table_path, size, "%s/adaptation.yaml", dir);
    ok = cu_adapt_table_save(table_path, t, &e) == CU_OK;
    if (!ok)
        tst_fail(__FILE__, __LINE__, "table save: %s", e.message);
    char sha[65];
    ok = ok && cu_sha256_file(table_path, sha, &e) == CU_OK;
    /* maps on a 6 x 5 grid, smooth and different for each kind */
    enum { NM = 6, NV = 5 };
    double m[NM], v[NV], pf[NM * NV], pa[NM * NV], pc[NM * NV], oa[NM * NV], oo[NM * NV], of[NM * NV], og[NM * NV];
    double ra[NM * NV], ro[NM * NV], rf[NM * NV], rg[NM * NV], rc[NM * NV], red_o[NM * NV], red_r[NM * NV];
    double cf[NM * NV], cg[NM * NV], red_c[NM * NV];
    int pok[NM * NV], ofe[NM * NV], ogv[NM * NV], rok[NM * NV], rar[NM * NV];
    for (int i = 0; i < NM; i++)
        m[i] = t->mass_min_kg + i * (t->mass_max_kg - t->mass_min_kg) / (NM - 1);
    for (int j = 0; j < NV; j++)
        v[j] = t->vel_min_m_s + j * (t->vel_max_m_s - t->vel_min_m_s) / (NV - 1);
    for (int j = 0; j < NV; j++)
        for (int i = 0; i < NM; i++) {
            int k = j * NM + i;
            pa[k] = 20 + 2.0 * v[j] - 0.05 * m[i];
            oa[k] = 0.8 * pa[k] - 0.02 * m[i];
            rg[k] = 0.9 * pa[k];
            og[k] = oa[k];
            pf[k] = pa[k] * m[i] * 9.81;
            of[k] = oa[k] * m[i] * 9.81;
            rf[k] = rg[k] * m[i] * 9.81;
            pc[k] = rc[k] = 0.2;
            oo[k] = ro[k] = opening_of(i * 5 / NM, j);
            oa[k] = ra[k] = 0.5;
            red_o[k] = 1 - of[k] / pf[k];
            red_r[k] = 1 - rf[k] / pf[k];
            cg[k] = 1.3 * pa[k];
            cf[k] = cg[k] * m[i] * 9.81;
            red_c[k] = 1 - of[k] / cf[k];
            pok[k] = ofe[k] = rok[k] = 1;
            ogv[k] = CU_GOV_OBJECTIVE;
            rar[k] = 0;
        }
    /* the objective map fields are the ones the maps writer reads */
    cu_adapt_maps M = {.nm = NM, .nv = NV, .mass_kg = m, .vel_m_s = v, .passive_force_N = pf, .passive_accel_g = pa,
                       .passive_clearance_m = pc, .passive_ok = pok, .optimal_area_m2 = oa, .optimal_opening = oo,
                       .optimal_force_N = of, .optimal_accel_g = og, .optimal_feasible = ofe, .optimal_gov = ogv,
                       .robust_area_m2 = ra, .robust_opening = ro, .robust_force_N = rf, .robust_accel_g = rg,
                       .robust_clearance_m = rc, .robust_ok = rok, .robust_area = rar, .optimal_reduction = red_o,
                       .robust_reduction = red_r, .closed_force_N = cf, .closed_accel_g = cg,
                       .optimal_reduction_closed = red_c};
    char json[1100];
    snprintf(json, sizeof json, "%s/adaptation.json", dir);
    FILE *f = ok ? fopen(json, "w") : NULL;
    if (!f) {
        free(c);
        return 0;
    }
    cu_adapt_write_json(f, t, sha, &M, NULL, 0);
    ok = fclose(f) == 0;
    free(c);
    return ok;
}

TEST(report_placard_and_adaptation)
{
    char dir[1024], table[1100], json[1100], pdf[1100], buf[8192];
    snprintf(dir, sizeof dir, "%s/adapt", tst_tmpdir());
    cu_error e;
    CHECK(cu_mkdir_p(dir, &e) == CU_OK);
    cu_adapt_table t;
    memset(&t, 0, sizeof t);
    if (!write_adaptation(dir, table, sizeof table, &t)) {
        cu_adapt_table_free(&t);
        return;
    }
    snprintf(json, sizeof json, "%s/adaptation.json", dir);
    snprintf(pdf, sizeof pdf, "%s/placard.pdf", dir);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --template fire-service-placard --date " DATE,
                      tst_cushion_bin(), json),
              0);
    CHECK(exists(pdf));
    CHECK_INT(pdf_pages(pdf), 1);
    char sha[65];
    CHECK(cu_sha256_file(table, sha, &e) == CU_OK);
    const char *text = pdf_text(pdf, 0);
    CHECK(strstr(text, "SP 16 example") != NULL);
    CHECK(strstr(text, sha) != NULL);
    CHECK(strstr(text, "Estimate the jumper") != NULL);
    CHECK(strstr(text, "2.") && strstr(text, "Find the row")); /* the steps, numbered */
    CHECK(strstr(text, "floor 5") != NULL);
    /* each cell is the settings table's own lookup: the openings it gives for the rows and
     * columns of the placard are printed (floor n: sill at 3 n + 1 m) */
    cu_adapt_table rt;
    if (cu_adapt_table_read(table, &rt, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "settings table: %s:%d: %s", e.file, e.line, e.message);
        cu_adapt_table_free(&t);
        return;
    }
    int checked = 0;
    for (int fl = 1; fl <= 5; fl++) {
        double h = 3.0 * fl + 1.0, v = sqrt(2 * rt.ambient.gravity_m_s2 * (h - rt.cushion_height_m));
        for (double mkg = 50; mkg <= 150; mkg += 10) {
            cu_adapt_lookup_result lk;
            if (cu_adapt_table_lookup(&rt, mkg, v, &lk) != 0)
                continue;
            char cell[32];
            cu_adapt_printed_text(&lk.printed, cell, sizeof cell); /* exactly the table's printed setting */
            if (!strstr(text, cell))
                tst_fail(__FILE__, __LINE__, "placard lacks '%s' (%g kg, floor %d)", cell, mkg, fl);
            checked++;
        }
    }
    CHECK(checked > 10);
    cu_adapt_table_free(&rt);
    /* the placard renders with ink */
    char pre[1200], p[1300];
    snprintf(pre, sizeof pre, "%s/placard", dir);
    CHECK_INT(tst_run(buf, sizeof buf, "pdftoppm -r 30 -png '%s' '%s'", pdf, pre), 0);
    snprintf(p, sizeof p, "%s-1.png", pre);
    CHECK(ink(p) > 0.05);

    /* an inspector's verification of the table next to it (the keys of `cushion verify`): one
     * area fails */
    char vjson[1100];
    snprintf(vjson, sizeof vjson, "%s/verification.json", dir);
    CHECK(write_text(vjson,
                     "{\"verification\": {\"verdict\": \"FAIL\", \"table\": {\"path\": \"adaptation.yaml\"},\n"
                     " \"coverage\": {\"ok\": true, \"note\": \"the areas cover the domain without gaps\"},\n"
                     " \"provenance\": {\"ok\": true, \"note\": \"cushion file matches\"},\n"
                     " \"overlap\": {\"ok\": true, \"note\": \"smallest vent rule holds\"},\n"
                     " \"limits\": {\"clip_accel_g\": 60, \"clip\": \"continuous\", \"clip_duration_s\": 0.003,\n"
                     "   \"clearance_margin_m\": 0, \"stability_margin\": 0, \"source\": \"the standard\"},\n"
                     " \"areas\": [\n"
                     "  {\"id\": \"1,1\", \"mass_kg\": [50, 70], \"velocity_m_s\": [8, 9.8], \"opening\": 0.15,\n"
                     "   \"verdict\": \"PASS\", \"reason\": \"\", \"worst_clip_accel_g\": 41.5, \"worst_clearance_m\": 0.2,\n"
                     "   \"worst_at\": {\"mass_kg\": 50, \"velocity_m_s\": 9.8}},\n"
                     "  {\"id\": \"1,2\", \"mass_kg\": [50, 70], \"velocity_m_s\": [9.8, 11.5], \"opening\": 0.07,\n"
                     "   \"verdict\": \"FAIL\", \"reason\": \"MARKERREASON clip 61.2 g above 60 g\",\n"
                     "   \"worst_clip_accel_g\": 61.2, \"worst_clearance_m\": 0.3,\n"
                     "   \"worst_at\": {\"mass_kg\": 50, \"velocity_m_s\": 11.5}}]}}\n"));

    /* the dossier of the same run: maps, reductions, steps, the settings table, the verification */
    char dossier[1100], png[1100];
    snprintf(dossier, sizeof dossier, "%s/dossier.pdf", dir);
    snprintf(png, sizeof png, "%s/png", dir);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --png '%s' --date " DATE, tst_cushion_bin(), json, png), 0);
    text = pdf_text(dossier, 0);
    CHECK(strstr(text, "Adaptive vent settings") != NULL);
    CHECK(strstr(text, "Reduction against the reference cushions") != NULL);
    CHECK(strstr(text, "Robust vent settings") != NULL);
    CHECK(strstr(text, "The settings table") != NULL);
    CHECK(strstr(text, "Summary of verdicts") == NULL); /* an adaptation run judges no scenes */
    CHECK(strstr(text, "Verification of the settings table") != NULL);
    CHECK(strstr(text, "Coverage of the domain") != NULL);
    CHECK(strstr(text, "MARKERREASON") != NULL);
    CHECK(strstr(text, "FAIL") != NULL);
    static const char *const maps[] = {"adaptation-passive", "adaptation-closed", "adaptation-optimal",
                                       "adaptation-robust", "adaptation-reduction-robust",
                                       "adaptation-reduction-optimal-closed", "adaptation-robust-steps"};
    for (size_t i = 0; i < sizeof maps / sizeof maps[0]; i++) {
        snprintf(p, sizeof p, "%s/%s.png", png, maps[i]);
        if (!exists(p) || !(ink(p) > 0.2))
            tst_fail(__FILE__, __LINE__, "heat map %s missing or empty", maps[i]);
    }
    cu_adapt_table_free(&t);
}

/* ---- errors ----------------------------------------------------------------------------- */

TEST(report_bad_inputs_are_reported)
{
    char dir[1024], p[1100], tpl[1100], out[1100];
    snprintf(dir, sizeof dir, "%s/bad", tst_tmpdir());
    cu_error e;
    CHECK(cu_mkdir_p(dir, &e) == CU_OK);
    snprintf(p, sizeof p, "%s/results.json", dir);
    snprintf(out, sizeof out, "%s/x.pdf", dir);
    CHECK(write_text(p, "{\"scenes\": [\n  {\"id\": \"a\",}\n]}"));
    CHECK(cu_report_write(p, NULL, out, NULL, &e) == CU_EINPUT);
    CHECK_INT(e.line, 2);
    CHECK(strstr(e.message, "trailing comma") != NULL);
    CHECK(!exists(out));

    CHECK(write_text(p, "{\"scene\": \"x\", \"peak_accel_g\": 10}"));
    snprintf(tpl, sizeof tpl, "%s/t.yaml", dir);
    CHECK(write_text(tpl, "document: {title: T}\nsections:\n  - cover\n  - {id: summery}\n"));
    CHECK(cu_report_write(p, tpl, out, NULL, &e) == CU_EINPUT);
    CHECK_INT(e.line, 4);
    CHECK(strstr(e.message, "unknown section 'summery'") && strstr(e.message, "summary"));
    CHECK(write_text(tpl, "sections: [summary, cover]\n"));
    CHECK(cu_report_write(p, tpl, out, NULL, &e) == CU_EINPUT);
    CHECK(strstr(e.message, "cover must be the first") != NULL);
    CHECK(write_text(tpl, "template: {kind: placard}\nsections: [summary]\n"));
    CHECK(cu_report_write(p, tpl, out, NULL, &e) == CU_EINPUT);
    CHECK(write_text(tpl, "sections: [{id: scenes, charts: [acceleration, colour]}]\n"));
    CHECK(cu_report_write(p, tpl, out, NULL, &e) == CU_EINPUT);
    CHECK(strstr(e.message, "colour") != NULL);
    CHECK(write_text(tpl, "document: {date: 14.05.2024}\nsections: [cover]\n"));
    CHECK(cu_report_write(p, tpl, out, NULL, &e) == CU_EINPUT);
    CHECK(strstr(e.message, "ISO 8601") != NULL);
    CHECK(!exists(out));
    /* a template whose sections have no data at all */
    CHECK(write_text(tpl, "sections: [adaptation, validation]\n"));
    CHECK(cu_report_write(p, tpl, out, NULL, &e) == CU_EINPUT);
    CHECK(strstr(e.message, "none of the template's sections") != NULL);
    CHECK(!exists(out));
    CHECK(cu_report_write("/nonexistent/results.json", NULL, out, NULL, &e) == CU_EINPUT);
}

/* ---- pieces ----------------------------------------------------------------------------- */

TEST(report_number_formats)
{
    char b[64];
    CHECK(strcmp(cu_rp_num(b, sizeof b, 55.4854, 3), "55.5") == 0);
    CHECK(strcmp(cu_rp_num(b, sizeof b, 0.011, 4), "0.01100") == 0);
    CHECK(strcmp(cu_rp_num(b, sizeof b, 9.996, 3), "10.0") == 0);
    CHECK(strcmp(cu_rp_num(b, sizeof b, -1234.5, 3), "-1235") == 0 || strcmp(b, "-1234") == 0);
    CHECK(strcmp(cu_rp_num(b, sizeof b, 1.35e-10, 3), "1.35e-10") == 0);
    CHECK(strcmp(cu_rp_num(b, sizeof b, NAN, 3), "n/a") == 0);
    CHECK(strcmp(cu_rp_num(b, sizeof b, INFINITY, 3), "unbounded") == 0);
    CHECK(strcmp(cu_rp_num(b, sizeof b, 0.0, 3), "0") == 0);
    CHECK(strcmp(cu_rp_verdict_word("pass"), "PASS") == 0);
    CHECK(strcmp(cu_rp_verdict_word("INCONCLUSIVE"), "INCONCLUSIVE") == 0);
    CHECK(cu_rp_verdict_word("n/a") == NULL);
}

/* A fixed axis range keeps nice ticks inside it ([4, 26]: 5, 10, ..., 25, not just 10 and 20). */
TEST(report_heat_map_axis_ticks)
{
    cu_ticks t;
    CHECK_INT(cu_ticks_inside(4.0, 26.0, 5, &t, NULL), CU_OK);
    CHECK_NEAR(t.step, 5.0, 0);
    CHECK_INT(t.n, 5);
    CHECK_NEAR(t.v[0], 5.0, 0);
    CHECK_INT(cu_ticks_inside(37.5, 157.5, 7, &t, NULL), CU_OK);
    CHECK_NEAR(t.step, 20.0, 0);
}

static void big_block(cairo_t *cr, double x, double y, double w, double h, void *user)
{
    (void)user;
    cairo_rectangle(cr, x, y, w, h);
    cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
    cairo_fill(cr);
}

/* A caption stays on the page of its drawing: a drawing that fits but whose caption would not
 * moves to the next page with it. */
TEST(report_caption_stays_with_its_figure)
{
    cu_error e;
    cu_pdfdoc_meta meta = {.title = "caption test", .date = DATE};
    cu_pdfdoc *d;
    CHECK(cu_pdfdoc_new(&meta, &d, &e) == CU_OK);
    if (!d)
        return;
    cu_chart *c = cu_chart_new();
    double x[2] = {0, 1}, y[2] = {0, 1};
    CHECK(cu_chart_title(c, "MARKERCHART", &e) == CU_OK);
    CHECK(cu_chart_line(c, "line", x, y, 2, NULL, &e) == CU_OK);
    /* fill the first page to leave room for the chart, not for chart and caption */
    double room = CU_BODY_HEIGHT_PT;
    CHECK(cu_pdfdoc_drawing(d, room - 200.0 - 9.0, big_block, NULL, &e) == CU_OK);
    CHECK(cu_pdfdoc_chart(d, c, 196.0, &e) == CU_OK);
    CHECK(cu_pdfdoc_caption(d, "MARKERCAPTION of the figure, long enough to need a line of its own", &e) == CU_OK);
    char pdf[1100];
    snprintf(pdf, sizeof pdf, "%s/caption.pdf", tst_tmpdir());
    int pages;
    CHECK(cu_pdfdoc_write(d, pdf, &pages, &e) == CU_OK);
    CHECK_INT(pages, 2);
    const char *t1 = pdf_text(pdf, 1);
    CHECK(strstr(t1, "MARKERCHART") == NULL && strstr(t1, "MARKERCAPTION") == NULL);
    const char *t2 = pdf_text(pdf, 2);
    CHECK(strstr(t2, "MARKERCHART") && strstr(t2, "MARKERCAPTION"));
    cu_pdfdoc_free(d);
    cu_chart_free(c);
}

/* The output of `cushion simulate --json` is one scene without verdicts: its figures, no
 * summary of verdicts. */
TEST(report_of_a_single_simulation)
{
    char dir[1024], json[1100], pdf[1100], buf[4096];
    snprintf(dir, sizeof dir, "%s/sim", tst_tmpdir());
    cu_error e;
    CHECK(cu_mkdir_p(dir, &e) == CU_OK);
    snprintf(json, sizeof json, "%s/result.json", dir);
    snprintf(pdf, sizeof pdf, "%s/dossier.pdf", dir);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' simulate cases/sp16/central-75kg-16m.yaml --json '%s'", tst_cushion_bin(),
                      json),
              0);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --date " DATE, tst_cushion_bin(), json), 0);
    CHECK(strstr(buf, "summary") != NULL); /* left out: no verdicts */
    const char *text = pdf_text(pdf, 0);
    CHECK(strstr(text, "Figures of scene") != NULL);
    CHECK(strstr(text, "HIC15") != NULL);
    CHECK(strstr(text, "central impact, 75 kg from 16 m") != NULL);
    CHECK(strstr(text, "Summary of verdicts") == NULL);
    CHECK(strstr(text, "Overall verdict") == NULL);
    CHECK(strstr(text, "PASS") == NULL && strstr(text, "FAIL") == NULL);
}
