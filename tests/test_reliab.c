/* test_reliab.c -- issue 16: full disk, output sets, signals, deep nesting (through the program).
 *
 * A full disk is a file size limit (`ulimit -f` in the child's shell: RLIMIT_FSIZE; the program
 * ignores SIGXFSZ, so a write past the limit fails with EFBIG like a write to a full disk).
 * Signals are sent to a child run.  Nothing here measures time: the denial-of-service check
 * runs the child under a generous CPU limit (RLIMIT_CPU) and asserts where the parser stopped.
 */
#include <dirent.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bad_inputs.h"
#include "tst.h"
#include "certify.h"
#include "json.h"
#include "jsonread.h"
#include "config.h"
#include "validity.h"
#include "yamlio.h"

static int exists(const char *path) { return access(path, F_OK) == 0; }

static long file_size(const char *path)
{
    struct stat sb;
    return stat(path, &sb) == 0 ? (long)sb.st_size : -1;
}

/* Entries of dir whose names contain ".tmp." or ".cushion-staging." (leftovers), recursively. */
static int leftovers(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        if (strstr(e->d_name, ".tmp.") || strstr(e->d_name, ".cushion-staging."))
            n++;
        char sub[2048];
        snprintf(sub, sizeof sub, "%s/%s", dir, e->d_name);
        struct stat sb;
        if (lstat(sub, &sb) == 0 && S_ISDIR(sb.st_mode))
            n += leftovers(sub);
    }
    closedir(d);
    return n;
}

/* A one-scene certification case of the SP 16 example (150 kg sphere at the centre): cheap. */
static void small_case(char *path, size_t size)
{
    char cwd[900], text[4096];
    if (!getcwd(cwd, sizeof cwd))
        snprintf(cwd, sizeof cwd, ".");
    snprintf(path, size, "%s/reliab-case.yaml", tst_tmpdir());
    snprintf(text, sizeof text,
             "certify:\n  name: reliability test\n  cushion: %s/cases/sp16/cushion.yaml\n"
             "  standard: %s/standards/din14151-3.yaml\n  vents: {area: 0.5 m^2}\n"
             "  restrict: {masses: [150 kg], positions: [centre], impactors: [sphere]}\n",
             cwd, cwd);
    bad_write_file(path, text);
}

/* ---- item 1: a PDF on a full disk --------------------------------------------------------- */

TEST(reliab_pdf_on_a_full_disk_is_an_io_error_without_leftovers)
{
    char cs[1100], out[1100], res[1200], pdf[1200], buf[8192];
    small_case(cs, sizeof cs);
    snprintf(out, sizeof out, "%s/pdfdisk", tst_tmpdir());
    int rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s' --quiet --pdf", tst_cushion_bin(), cs, out);
    CHECK(rc == 0 || rc == 1);
    snprintf(res, sizeof res, "%s/results.json", out);
    snprintf(pdf, sizeof pdf, "%s/dossier.pdf", out);
    long size = file_size(pdf);
    CHECK(size > 20000);
    /* limits at a tenth and at a half of the PDF: cairo is stopped early and late in the file */
    for (int k = 0; k < 2; k++) {
        long limit_kb = (k == 0 ? size / 10 : size / 2) / 1024;
        char dir[1200], target[1300];
        snprintf(dir, sizeof dir, "%s/pdfdisk-%d/sub", tst_tmpdir(), k);
        snprintf(target, sizeof target, "%s/d.pdf", dir);
        rc = tst_run(buf, sizeof buf, "ulimit -f %ld; '%s' report '%s' --out '%s'", limit_kb, tst_cushion_bin(), res,
                     target);
        CHECK_INT(rc, 4);
        CHECK(strstr(buf, target) != NULL);
        CHECK(strstr(buf, "File too large") != NULL);
        CHECK(!exists(target));
        CHECK(!exists(dir)); /* the directory the run created is gone again */
        CHECK_INT(leftovers(tst_tmpdir()), 0);
    }
    CHECK_INT(leftovers(out), 0);
}

/* ---- item 4: all outputs or none ----------------------------------------------------------- */

TEST(reliab_certify_writes_all_outputs_or_none)
{
    char cs[1100], out[1100], buf[8192];
    small_case(cs, sizeof cs);
    snprintf(out, sizeof out, "%s/allornone", tst_tmpdir());
    /* a new directory and a limit no results.json fits under: nothing at all is left */
    int rc = tst_run(buf, sizeof buf, "ulimit -f 1; '%s' certify '%s' --out '%s' --quiet", tst_cushion_bin(), cs, out);
    CHECK_INT(rc, 4);
    CHECK(strstr(buf, "results.json") != NULL);
    CHECK(strstr(buf, ".cushion-staging") == NULL); /* the error names the final path */
    CHECK(!exists(out));

    /* an earlier run's files: a failing run replaces none of them */
    rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s' --quiet", tst_cushion_bin(), cs, out);
    CHECK(rc == 0 || rc == 1);
    static const char *names[3] = {"results.json", "results.csv", "timing.json"};
    char path[3][1200];
    long small = 0;
    for (int i = 0; i < 3; i++) {
        snprintf(path[i], sizeof path[i], "%s/%s", out, names[i]);
        long s = file_size(path[i]);
        CHECK(s > 0);
        if (i > 0 && s > small)
            small = s;
        bad_write_file(path[i], "old\n");
    }
    /* results.csv and timing.json fit under this limit, results.json does not */
    long limit_kb = small / 1024 + 2;
    rc = tst_run(buf, sizeof buf, "ulimit -f %ld; '%s' certify '%s' --out '%s' --quiet", limit_kb, tst_cushion_bin(),
                 cs, out);
    CHECK_INT(rc, 4);
    for (int i = 0; i < 3; i++)
        CHECK_INT(file_size(path[i]), 4);
    CHECK_INT(leftovers(out), 0);
}

/* ---- item 5: signals ---------------------------------------------------------------------- */

/* 1 when dir holds a staging directory (the run is past its start and writing there). */
static int staging_present(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    int found = 0;
    struct dirent *e;
    while (!found && (e = readdir(d)) != NULL)
        found = !strncmp(e->d_name, ".cushion-staging.", 17);
    closedir(d);
    return found;
}

/* Start `cushion certify CASE --jobs 2 --out out`, wait until it stages its outputs, send sig;
 * returns the wait status (or -1). */
static int interrupt_run(const char *case_path, const char *out, int sig)
{
    pid_t pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        freopen("/dev/null", "w", stdout);
        freopen("/dev/null", "w", stderr);
        execl(tst_cushion_bin(), tst_cushion_bin(), "certify", case_path, "--jobs", "2", "--out", out, "--pdf",
              (char *)NULL);
        _exit(127);
    }
    /* polls are bounded by a count, not a clock reading: at most 60 s of 1 ms naps */
    struct timespec nap = {0, 1000000};
    int status = 0;
    for (int i = 0; i < 60000 && !staging_present(out); i++) {
        if (waitpid(pid, &status, WNOHANG) == pid)
            return status; /* finished before it could be interrupted: the caller sees no signal */
        nanosleep(&nap, NULL);
    }
    kill(pid, sig);
    if (waitpid(pid, &status, 0) != pid)
        return -1;
    return status;
}

TEST(reliab_sigint_and_sigterm_leave_no_temporaries)
{
    static const int sigs[2] = {SIGTERM, SIGINT};
    for (int k = 0; k < 2; k++) {
        char out[1100];
        snprintf(out, sizeof out, "%s/signal-%d", tst_tmpdir(), k);
        int status = interrupt_run("cases/sp16/certify.yaml", out, sigs[k]);
        CHECK(status != -1 && WIFSIGNALED(status));
        CHECK(status != -1 && WIFSIGNALED(status) && WTERMSIG(status) == sigs[k]);
        /* the output directory was made by the run: with its staging directory, it is gone */
        CHECK(!exists(out));
    }
}

TEST(reliab_leftovers_of_a_killed_run_are_removed_by_the_next)
{
    char cs[1100], out[1100], buf[8192];
    small_case(cs, sizeof cs);
    snprintf(out, sizeof out, "%s/killed", tst_tmpdir());
    int status = interrupt_run("cases/sp16/certify.yaml", out, SIGKILL);
    CHECK(status != -1 && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    CHECK(staging_present(out)); /* SIGKILL cannot be handled */
    int rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s' --quiet", tst_cushion_bin(), cs, out);
    CHECK(rc == 0 || rc == 1);
    CHECK(!staging_present(out));
    CHECK_INT(leftovers(out), 0);
}

/* ---- item 3: deep nesting ------------------------------------------------------------------ */

/* A scene whose first line nests n levels of `open` ... `close`. */
static void deep_file(const char *path, int n, const char *open, const char *close)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return;
    fputs("scene: ", f);
    for (int i = 0; i < n; i++)
        fputs(open, f);
    fputs("1", f);
    for (int i = 0; i < n; i++)
        fputs(close, f);
    fputs("\n", f);
    fclose(f);
}

TEST(reliab_deep_nesting_is_refused_at_the_limit)
{
    static const struct {
        const char *open, *close;
        /* of the level beyond the limit, the 201st counting the top mapping:
         * 1 + strlen("scene: ") + 199 * strlen(open) */
        int col;
    } K[3] = {{"[", "]", 207}, {"{a: ", "}", 804}, {"[[", "]]", 207}};
    for (int k = 0; k < 3; k++) {
        char path[1100], buf[4096], want[64];
        snprintf(path, sizeof path, "%s/deep-%d.yaml", tst_tmpdir(), k);
        deep_file(path, 100000, K[k].open, K[k].close);
        /* generous CPU limit (SIGXCPU beyond it): the quadratic parse took 19-84 s */
        int rc = tst_run(buf, sizeof buf, "ulimit -t 20; '%s' simulate '%s'", tst_cushion_bin(), path);
        CHECK_INT(rc, 2);
        snprintf(want, sizeof want, ":1:%d: ", K[k].col);
        CHECK(strstr(buf, want) != NULL);
        CHECK(strstr(buf, "nested deeper than 200 levels") != NULL);
    }
    /* a few MB of brackets alone */
    char path[1100], buf[4096];
    snprintf(path, sizeof path, "%s/deep-mb.yaml", tst_tmpdir());
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    for (int i = 0; i < 3 * 1000 * 1000; i++)
        fputc('[', f);
    fclose(f);
    CHECK_INT(tst_run(buf, sizeof buf, "ulimit -t 20; '%s' simulate '%s'", tst_cushion_bin(), path), 2);
    CHECK(strstr(buf, ":1:201: ") != NULL);
    /* block nesting on one line is the same limit */
    snprintf(path, sizeof path, "%s/deep-block.yaml", tst_tmpdir());
    f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    for (int i = 0; i < 100000; i++)
        fputs("- ", f);
    fputs("1\n", f);
    fclose(f);
    CHECK_INT(tst_run(buf, sizeof buf, "ulimit -t 20; '%s' simulate '%s'", tst_cushion_bin(), path), 2);
    CHECK(strstr(buf, "nested deeper than 200 levels") != NULL);
}

TEST(reliab_depth_limit_counts_structure_not_text)
{
    /* brackets inside a quoted string are text: 300 of them do not count against the limit */
    char text[4096];
    size_t n = (size_t)snprintf(text, sizeof text, "scene: [\"");
    for (int i = 0; i < 300; i++)
        text[n++] = '[';
    n += (size_t)snprintf(text + n, sizeof text - n, "\", ");
    for (int i = 0; i < 198; i++)
        text[n++] = '[';
    for (int i = 0; i < 198; i++)
        text[n++] = ']';
    n += (size_t)snprintf(text + n, sizeof text - n, "]\n");
    cu_ydoc *d = NULL;
    cu_error err;
    cu_error_clear(&err);
    CHECK_INT(cu_yaml_load_string(text, n, "strings.yaml", &d, &err), CU_OK); /* 200 levels: the limit */
    cu_yaml_free(d);
    /* one more level is refused */
    memmove(text + 9 + 300 + 3 + 1, text + 9 + 300 + 3, n - (9 + 300 + 3) + 1);
    text[9 + 300 + 3] = '[';
    n++;
    text[n - 2] = ']';
    text[n - 1] = ']';
    text[n] = '\n';
    CHECK_INT(cu_yaml_load_string(text, n + 1, "strings.yaml", &d, &err), CU_EINPUT);
    CHECK(strstr(err.message, "nested deeper than 200 levels") != NULL);
    CHECK_INT(err.line, 1);
    /* the stored reproducer: block mappings 206 deep */
    CHECK_INT(cu_yaml_load("tests/data/regress/yaml-nested-200-mappings.yaml", NULL, &d, &err), CU_EINPUT);
    CHECK(strstr(err.message, "nested deeper") != NULL);
    CHECK_INT(err.line, 201);
}

/* ---- item 8: the validity domain and non-finite figures ------------------------------------ */

TEST(reliab_validity_domain_of_built_scenes_and_verdicts)
{
    /* a scene built in code (as certification builds its matrix) is checked the same way */
    char dir[1100], path[1200];
    snprintf(dir, sizeof dir, "%s/validity", tst_tmpdir());
    mkdir(dir, 0777);
    snprintf(path, sizeof path, "%s/cushion.yaml", dir);
    CHECK_INT(bad_write_file(path, GOOD_CUSHION), 0);
    snprintf(path, sizeof path, "%s/scene.yaml", dir);
    CHECK_INT(bad_write_file(path, GOOD_SCENE), 0);
    cu_scene s;
    cu_error err;
    CHECK_INT(cu_scene_load(path, &s, &err), CU_OK);
    CHECK_INT(cu_validity_scene(&s, &err), CU_OK);
    cu_scene heavy = s;
    heavy.impactor.mass_kg = 1e9;
    CHECK_INT(cu_validity_scene(&heavy, &err), CU_EINPUT);
    CHECK(!strcmp(err.field, "scene.impactor.mass"));
    CHECK(strstr(err.message, "0.5 to 1000 kg") != NULL);
    CHECK(!strcmp(err.file, path));
    cu_scene fast = s;
    fast.impact_velocity_m_s = NAN;
    CHECK_INT(cu_validity_scene(&fast, &err), CU_EINPUT);
    CHECK(!strcmp(err.field, "scene.drop"));
    cu_scene tiny = s;
    tiny.cushion.width_m = 1e-9;
    CHECK_INT(cu_validity_scene(&tiny, &err), CU_EINPUT);
    CHECK(!strcmp(err.field, "cushion.size.width"));
    CHECK(strstr(err.file, "cushion.yaml") != NULL);
    /* the domain's edges belong to it */
    char msg[256];
    const cu_valid_range *r = cu_validity_range(CU_VALID_BODY_MASS);
    CHECK(r != NULL);
    CHECK_INT(cu_validity_check(CU_VALID_BODY_MASS, r->max, msg, sizeof msg), 0);
    CHECK_INT(cu_validity_check(CU_VALID_BODY_MASS, nextafter(r->max, INFINITY), msg, sizeof msg), -1);
    CHECK_INT(cu_validity_check(CU_VALID_BODY_MASS, INFINITY, msg, sizeof msg), -1);
    /* a non-finite figure decides nothing */
    CHECK_INT(cu_verdict_rule(-INFINITY, 0.1, 1.0), CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(cu_verdict_rule(INFINITY, 0.1, 1.0), CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(cu_verdict_rule(NAN, 0.1, 1.0), CU_VERDICT_INCONCLUSIVE);
    CHECK_INT(cu_verdict_rule(1.0, 0.1, 1.0), CU_VERDICT_PASS);

    /* the example through the program: refused, no "nan" printed, no output written */
    char buf[4096], out[1200];
    snprintf(path, sizeof path, "%s/fast.yaml", dir);
    CHECK_INT(bad_write_file(path, S1 S2 S3 S4 "  drop: {impact_velocity: 1e6 m/s}\n" S6), 0);
    snprintf(out, sizeof out, "%s/fast-out", dir);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' simulate '%s' --out '%s'", tst_cushion_bin(), path, out), 2);
    CHECK(strstr(buf, "nan") == NULL);
    CHECK(strstr(buf, "validity domain") != NULL);
    CHECK(!exists(out));
}

/* ---- items 6, 9, 10: report inputs, messages, determinism ---------------------------------- */

TEST(reliab_report_refuses_foreign_json_and_blames_the_right_place)
{
    char cs[1100], out[1100], res[1200], buf[8192], path[1200], pdf[1200];
    small_case(cs, sizeof cs);
    snprintf(out, sizeof out, "%s/report-in", tst_tmpdir());
    int rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s' --quiet", tst_cushion_bin(), cs, out);
    CHECK(rc == 0 || rc == 1);
    snprintf(res, sizeof res, "%s/results.json", out);
    snprintf(pdf, sizeof pdf, "%s/foreign.pdf", out);
    static const struct {
        const char *text, *where, *what;
    } bad[] = {
        {"{\"format\": \"something-else\"}", ":1:12: ", "got 'something-else'"},
        {"{\"format\": \"cushion-certify-results\", \"format_version\": 2}", ":1:57: ", "expected format_version 1 (the version this program reads), got 2"},
        {"{\"kind\": \"cushion-other\"}", ":1:10: ", "expected the kind 'cushion-validation'"},
        {"{\"a\": 1}", ":1:1: ", "not a file of cushion"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        snprintf(path, sizeof path, "%s/foreign-%zu.json", out, i);
        CHECK_INT(bad_write_file(path, bad[i].text), 0);
        CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --out '%s'", tst_cushion_bin(), path, pdf), 2);
        CHECK(strstr(buf, bad[i].where) != NULL);
        CHECK(strstr(buf, bad[i].what) != NULL);
        CHECK(!exists(pdf));
    }
    /* timing.json is cushion's, but not a results file */
    snprintf(path, sizeof path, "%s/timing.json", out);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --out '%s'", tst_cushion_bin(), path, pdf), 2);
    CHECK(strstr(buf, "cushion-certify-timing") != NULL);

    /* a bad --date is the command line's fault, a bad template date the template's */
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --date 2026-02-30 --out '%s'", tst_cushion_bin(), res, pdf), 2);
    CHECK(strstr(buf, "field '--date'") != NULL);
    CHECK(strstr(buf, "command line") != NULL);
    CHECK(strstr(buf, ".yaml") == NULL);
    snprintf(path, sizeof path, "%s/bad-date.yaml", out);
    CHECK_INT(bad_write_file(path, "template: {name: t, kind: dossier}\ndocument: {date: 2026-02-30}\nsections: [cover]\n"),
              0);
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --template '%s' --out '%s'", tst_cushion_bin(), res, path, pdf),
              2);
    char want[1300];
    snprintf(want, sizeof want, "%s:2:18: field 'document.date'", path);
    CHECK(strstr(buf, want) != NULL);
    CHECK(!exists(pdf));
}

TEST(reliab_dossier_bytes_do_not_depend_on_the_output_folder)
{
    char cs[1100], a[1100], b[1100], pa[1200], pb[1200], buf[8192];
    small_case(cs, sizeof cs);
    snprintf(a, sizeof a, "%s/det-a", tst_tmpdir());
    snprintf(b, sizeof b, "%s/det-b/deeper/folder", tst_tmpdir());
    int rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s' --quiet --pdf", tst_cushion_bin(), cs, a);
    CHECK(rc == 0 || rc == 1);
    rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --out '%s' --quiet --pdf --jobs 2", tst_cushion_bin(), cs, b);
    CHECK(rc == 0 || rc == 1);
    snprintf(pa, sizeof pa, "%s/dossier.pdf", a);
    snprintf(pb, sizeof pb, "%s/dossier.pdf", b);
    CHECK(file_size(pa) > 0);
    CHECK_INT(tst_run(buf, sizeof buf, "cmp '%s' '%s'", pa, pb), 0);
    /* and the report verb on the same results writes the same bytes */
    char res[1200], pc[1200];
    snprintf(res, sizeof res, "%s/results.json", b);
    snprintf(pc, sizeof pc, "%s/det-c.pdf", tst_tmpdir());
    CHECK_INT(tst_run(buf, sizeof buf, "'%s' report '%s' --out '%s'", tst_cushion_bin(), res, pc), 0);
    CHECK_INT(tst_run(buf, sizeof buf, "cmp '%s' '%s'", pa, pc), 0);
}

TEST(reliab_adapt_write_error_names_the_file_and_leaves_nothing)
{
    char out[1100], buf[8192];
    snprintf(out, sizeof out, "%s/adapt-full/sub", tst_tmpdir());
    int rc = tst_run(buf, sizeof buf,
                     "ulimit -f 1; '%s' adapt cases/demonstrator/adapt-wide-vents.yaml --areas 1x1 --jobs 2 --out '%s' "
                     "--no-maps --no-sensitivity --quiet",
                     tst_cushion_bin(), out);
    CHECK_INT(rc, 4);
    char want[1200];
    snprintf(want, sizeof want, "%s/adaptation.yaml", out);
    CHECK(strstr(buf, want) != NULL);
    CHECK(!exists(out));
    CHECK_INT(leftovers(tst_tmpdir()), 0);
}

/* ---- item 7: every JSON written is valid UTF-8 ---------------------------------------------- */

TEST(reliab_json_writer_never_writes_invalid_utf8)
{
    char path[1100];
    snprintf(path, sizeof path, "%s/utf8.json", tst_tmpdir());
    FILE *f = fopen(path, "w+");
    CHECK(f != NULL);
    if (!f)
        return;
    cu_json j;
    cu_json_init(&j, f, 0);
    cu_json_begin_object(&j);
    cu_json_kv_string(&j, "bad", "a\xff" "b\xc3");          /* a stray byte, a cut sequence */
    cu_json_kv_string(&j, "overlong", "\xc0\xaf\xed\xa0\x80"); /* overlong '/', a surrogate */
    cu_json_kv_string(&j, "good", "Kraft \xc3\xa4 \xe2\x80\x94 \xf0\x9f\x98\x80");
    cu_json_end_object(&j);
    fflush(f);
    rewind(f);
    char text[512];
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = '\0';
    CHECK(strstr(text, "\"a\xef\xbf\xbd" "b\xef\xbf\xbd\"") != NULL);
    CHECK(strstr(text, "Kraft \xc3\xa4 \xe2\x80\x94 \xf0\x9f\x98\x80") != NULL);
    for (const unsigned char *p = (const unsigned char *)text; *p;) {
        size_t k = cu_utf8_sequence(p);
        CHECK(k > 0);
        if (!k)
            break;
        p += k;
    }
    cu_jdoc *d = NULL;
    cu_error err;
    CHECK_INT(cu_jdoc_parse(text, n, "utf8.json", &d, &err), CU_OK);
    cu_jdoc_free(d);
}

TEST(reliab_simulate_outputs_are_one_set)
{
    char out[1100], json[1200], buf[8192];
    snprintf(out, sizeof out, "%s/sim-set/out", tst_tmpdir());
    snprintf(json, sizeof json, "%s/sim-set/extra/copy.json", tst_tmpdir());
    /* the time series does not fit under 20 KB, the JSON does: neither file may appear */
    int rc = tst_run(buf, sizeof buf, "ulimit -f 20; '%s' simulate cases/sp16/central-150kg-16m.yaml --no-error-bars "
                     "--out '%s' --json '%s'", tst_cushion_bin(), out, json);
    CHECK_INT(rc, 4);
    CHECK(strstr(buf, "timeseries.csv") != NULL);
    CHECK(!exists(out));
    CHECK(!exists(json));
    CHECK_INT(leftovers(tst_tmpdir()), 0);
    rc = tst_run(buf, sizeof buf, "'%s' simulate cases/sp16/central-150kg-16m.yaml --no-error-bars --out '%s' --json '%s'",
                 tst_cushion_bin(), out, json);
    CHECK_INT(rc, 0);
    CHECK(exists(json));
    CHECK_INT(leftovers(tst_tmpdir()), 0);
}
