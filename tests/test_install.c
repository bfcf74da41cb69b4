/* test_install.c -- cushion as a Unix tool: the man page and the bash completion agree with the
 * program's own help (so neither can drift), the data search path (datapath.h) takes its
 * directories in the documented order, and `make install DESTDIR=...` gives a program that runs
 * a bundled case from another directory, a library an example program links against through
 * pkg-config, and `make uninstall` leaves nothing behind. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "datapath.h"
#include "tst.h"

#define MAX_VERBS 32
#define MAX_OPTS 64
#define OPT_LEN 32

typedef struct {
    int n;
    char o[MAX_OPTS][OPT_LEN];
} optset;

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (s) {
        size_t got = fread(s, 1, (size_t)n, f);
        s[got] = '\0';
    }
    fclose(f);
    return s;
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

static int has_opt(const optset *s, const char *o)
{
    for (int i = 0; i < s->n; i++)
        if (!strcmp(s->o[i], o))
            return 1;
    return 0;
}

static void add_opt(optset *s, const char *o, size_t len)
{
    char buf[OPT_LEN];
    if (len >= OPT_LEN)
        len = OPT_LEN - 1;
    memcpy(buf, o, len);
    buf[len] = '\0';
    if (!has_opt(s, buf) && s->n < MAX_OPTS)
        snprintf(s->o[s->n++], OPT_LEN, "%s", buf);
}

static int opt_char(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; }

/* every "--name" in text (between text and end; end NULL: to the NUL) */
static void collect_opts(const char *text, const char *end, optset *s)
{
    if (!end)
        end = text + strlen(text);
    for (const char *p = text; p + 2 < end; p++) {
        if (p[0] == '-' && p[1] == '-' && p[2] >= 'a' && p[2] <= 'z' && (p == text || p[-1] != '-')) {
            const char *q = p + 2;
            while (q < end && opt_char(*q))
                q++;
            while (q[-1] == '-')
                q--;
            add_opt(s, p, (size_t)(q - p));
            p = q - 1;
        }
    }
}

/* roff to plain text: \- is '-', font changes and \e vanish */
static void unroff(char *s)
{
    char *w = s;
    for (char *r = s; *r;) {
        if (r[0] == '\\' && r[1] == '-') {
            *w++ = '-';
            r += 2;
        } else if (r[0] == '\\' && r[1] == 'f' && r[2]) {
            r += 3;
        } else if (r[0] == '\\' && r[1] == 'e') {
            *w++ = '\\';
            r += 2;
        } else {
            *w++ = *r++;
        }
    }
    *w = '\0';
}

/* The start of the line ".SH NAME" / ".SS NAME" (exactly), NULL when absent. */
static const char *find_heading(const char *text, const char *macro, const char *name)
{
    char want[128];
    snprintf(want, sizeof want, "\n%.8s %.100s\n", macro, name);
    const char *p = strstr(text, want);
    return p ? p + 1 : NULL;
}

/* The end of the block that starts at p: the next line beginning with one of the macros. */
static const char *block_end(const char *p, const char *m1, const char *m2)
{
    const char *q = strchr(p, '\n');
    while (q) {
        if (!strncmp(q + 1, m1, strlen(m1)) || (m2 && !strncmp(q + 1, m2, strlen(m2))))
            return q + 1;
        q = strchr(q + 1, '\n');
    }
    return p + strlen(p);
}

/* The exit statuses named in the first "Exit " sentence (a bit per digit 0-9); 0 when none. */
static unsigned exit_digits(const char *text, const char *end)
{
    const char *p = text;
    if (!end)
        end = text + strlen(text);
    for (; (p = strstr(p, "Exit ")) && p < end; p++) {
        const char *q = p + 5;
        if (!strncmp(q, "status: ", 8))
            q += 8;
        if (*q < '0' || *q > '9')
            continue;
        unsigned bits = 0;
        for (; q < end && !(q[0] == '.' && (q[1] == '\0' || q[1] == '\n' || q[1] == ' ')); q++)
            if (*q >= '0' && *q <= '9' && (q[-1] == ' ' || q[-1] == '\n') && (q[1] == ' ' || q[1] == ','))
                bits |= 1u << (*q - '0');
        return bits;
    }
    return 0;
}

/* The verbs that `cushion --help` lists. */
static int help_verbs(char verbs[MAX_VERBS][32])
{
    static char buf[16384];
    if (tst_run(buf, sizeof buf, "'%s' --help", tst_cushion_bin()) != 0) {
        tst_fail(__FILE__, __LINE__, "cushion --help failed: %s", buf);
        return 0;
    }
    const char *p = strstr(buf, "\nverbs:\n");
    int n = 0;
    if (!p)
        return 0;
    for (p += 8; p[0] == ' ' && p[1] == ' ' && n < MAX_VERBS;) {
        const char *q = p + 2;
        size_t len = strcspn(q, " \n");
        snprintf(verbs[n++], 32, "%.*s", (int)len, q);
        p = strchr(q, '\n');
        if (!p)
            break;
        p++;
    }
    return n;
}

static int verb_help(const char *verb, char *buf, size_t size)
{
    int rc = tst_run(buf, size, "'%s' help %s", tst_cushion_bin(), verb);
    if (rc != 0)
        tst_fail(__FILE__, __LINE__, "cushion help %s: exit %d", verb, rc);
    return rc;
}

static void compare_sets(const char *what, const char *verb, const optset *a, const char *an, const optset *b,
                         const char *bn)
{
    for (int i = 0; i < a->n; i++)
        if (!has_opt(b, a->o[i]))
            tst_fail(__FILE__, __LINE__, "%s %s: %s in %s but not in %s", what, verb, a->o[i], an, bn);
}

TEST(man_page_has_every_verb_option_and_exit_status_of_the_help)
{
    char verbs[MAX_VERBS][32];
    int nv = help_verbs(verbs);
    CHECK(nv >= 9);
    char *man = slurp("man/cushion.1");
    CHECK(man != NULL);
    if (!man)
        return;
    unroff(man);
    const char *commands = find_heading(man, ".SH", "COMMANDS");
    const char *synopsis = find_heading(man, ".SH", "SYNOPSIS");
    const char *examples = find_heading(man, ".SH", "EXAMPLES");
    CHECK(commands && synopsis && examples);
    if (!commands || !synopsis || !examples) {
        free(man);
        return;
    }
    const char *commands_end = block_end(commands, ".SH", NULL);
    const char *synopsis_end = block_end(synopsis, ".SH", NULL);
    const char *examples_end = block_end(examples, ".SH", NULL);
    static char help[16384];
    for (int v = 0; v < nv; v++) {
        verb_help(verbs[v], help, sizeof help);
        optset h = {0}, m = {0}, syn = {0}, src = {0};
        collect_opts(help, NULL, &h);
        /* the verb's section under COMMANDS */
        const char *sec = find_heading(man, ".SS", verbs[v]);
        if (!sec || sec < commands || sec > commands_end) {
            tst_fail(__FILE__, __LINE__, "man page: no section '.SS %s' under COMMANDS", verbs[v]);
            continue;
        }
        const char *sec_end = block_end(sec, ".SS", ".SH");
        collect_opts(sec, sec_end, &m);
        compare_sets("man page COMMANDS", verbs[v], &h, "the help", &m, "the man page");
        compare_sets("man page COMMANDS", verbs[v], &m, "the man page", &h, "the help");
        /* the verb's lines in the SYNOPSIS: from ".B cushion VERB" to the next .br */
        char head[64];
        snprintf(head, sizeof head, "\n.B cushion %.31s\n", verbs[v]);
        const char *s = strstr(synopsis, head);
        if (!s || s > synopsis_end) {
            tst_fail(__FILE__, __LINE__, "man page: no SYNOPSIS line for %s", verbs[v]);
        } else {
            const char *e = strstr(s + 1, "\n.br\n");
            collect_opts(s, e && e < synopsis_end ? e : synopsis_end, &syn);
            compare_sets("man page SYNOPSIS", verbs[v], &h, "the help", &syn, "the synopsis");
            compare_sets("man page SYNOPSIS", verbs[v], &syn, "the synopsis", &h, "the help");
        }
        /* the exit statuses the help names are in the man page (which may name more: the help of
         * convergence names only 1) */
        unsigned he = exit_digits(help, NULL), me = exit_digits(sec, sec_end);
        CHECK(me != 0);
        if (he & ~me)
            tst_fail(__FILE__, __LINE__, "%s: exit statuses of the help (0x%x) missing from the man page (0x%x)",
                     verbs[v], he, me);
        /* an example of every verb */
        snprintf(head, sizeof head, "cushion %.31s ", verbs[v]);
        const char *ex = strstr(examples, head);
        if (!ex || ex > examples_end)
            tst_fail(__FILE__, __LINE__, "man page: no example of %s", verbs[v]);
        /* and the help itself names every option its verb parses (src/cli/cmd_VERB.c) */
        char path[128];
        snprintf(path, sizeof path, "src/cli/cmd_%.31s.c", verbs[v]);
        char *code = slurp(path);
        if (code) {
            for (const char *p = code; (p = strstr(p, "\"--")); p++) {
                const char *q = p + 1;
                size_t len = 2;
                while (opt_char(q[len]))
                    len++;
                if (q[len] == '"')
                    add_opt(&src, q, len);
            }
            compare_sets("options parsed by", path, &src, "the code", &h, "the help");
            CHECK(src.n > 0);
            free(code);
        }
    }
    /* every .SS under COMMANDS is a verb of the program */
    for (const char *p = commands; (p = strstr(p, "\n.SS ")) && p < commands_end; p++) {
        char name[32];
        snprintf(name, sizeof name, "%.*s", (int)strcspn(p + 5, "\n"), p + 5);
        int known = 0;
        for (int v = 0; v < nv; v++)
            known |= !strcmp(name, verbs[v]);
        if (!known)
            tst_fail(__FILE__, __LINE__, "man page: section %s is not a verb of cushion --help", name);
    }
    /* the program's global options and exit statuses; the data files and their variables */
    static char global[16384];
    tst_run(global, sizeof global, "'%s' --help", tst_cushion_bin());
    CHECK(strstr(synopsis, "--help") && strstr(synopsis, "--version"));
    /* the page's header names the program's version */
    static char version[256];
    tst_run(version, sizeof version, "'%s' --version", tst_cushion_bin());
    version[strcspn(version, "\n")] = '\0';
    char th[300];
    snprintf(th, sizeof th, "\"%.250s\"", version);
    const char *thl = strstr(man, "\n.TH CUSHION 1 ");
    CHECK(thl && strstr(thl, th) && strstr(thl, th) < strchr(thl + 1, '\n'));
    const char *es = find_heading(man, ".SH", "EXIT STATUS");
    CHECK(es != NULL);
    if (es) {
        const char *ee = block_end(es, ".SH", NULL);
        for (const char *d = "0123"; *d; d++) {
            char item[16];
            snprintf(item, sizeof item, "\n.B %c\n", *d);
            const char *hit = strstr(es, item);
            if (!hit || hit > ee)
                tst_fail(__FILE__, __LINE__, "man page EXIT STATUS: no entry %c", *d);
        }
    }
    for (const char *d = strstr(global, "exit status:"); d && *d && *d != '\n'; d++)
        if (*d >= '0' && *d <= '9' && d[1] == ' ') {
            char item[16];
            snprintf(item, sizeof item, "\n.B %c\n", *d);
            CHECK(strstr(man, item) != NULL);
        }
    const char *files = find_heading(man, ".SH", "FILES"), *env = find_heading(man, ".SH", "ENVIRONMENT");
    CHECK(files && env);
    if (files && env) {
        CHECK(strstr(env, "CUSHION_DATA") && strstr(env, "CUSHION_TEMPLATES"));
        static const char *const dirs[] = {"share/cushion/standards/", "share/cushion/templates/",
                                           "share/cushion/schemas/", "share/cushion/cases/"};
        for (size_t i = 0; i < sizeof dirs / sizeof dirs[0]; i++)
            if (!strstr(files, dirs[i]))
                tst_fail(__FILE__, __LINE__, "man page FILES: %s missing", dirs[i]);
    }
    free(man);
    /* the page formats without warnings */
    static char out[8192];
    if (tst_run(out, sizeof out, "command -v groff") == 0) {
        CHECK_INT(tst_run(out, sizeof out, "groff -man -ww -z man/cushion.1"), 0);
        if (out[0])
            tst_fail(__FILE__, __LINE__, "groff warns: %s", out);
    }
}

/* Complete `WORDS...` (the last is the word being completed) with completion/cushion.bash. */
static int complete(char *buf, size_t size, const char *words)
{
    return tst_run(buf, size,
                   "bash -c 'source completion/cushion.bash; COMP_WORDS=(%s); COMP_CWORD=$((${#COMP_WORDS[@]}-1)); "
                   "_cushion; printf \"%%s\\n\" \"${COMPREPLY[@]}\"'",
                   words);
}

static int has_line(const char *buf, const char *line)
{
    size_t n = strlen(line);
    for (const char *p = buf; (p = strstr(p, line)); p++)
        if ((p == buf || p[-1] == '\n') && (p[n] == '\n' || p[n] == '\0'))
            return 1;
    return 0;
}

TEST(bash_completion_offers_the_programs_verbs_options_and_yaml_files)
{
    char verbs[MAX_VERBS][32];
    int nv = help_verbs(verbs);
    static char buf[65536], help[16384];
    char words[512];
    snprintf(words, sizeof words, "%s \"\"", tst_cushion_bin());
    CHECK_INT(complete(buf, sizeof buf, words), 0);
    for (int v = 0; v < nv; v++)
        if (!has_line(buf, verbs[v]))
            tst_fail(__FILE__, __LINE__, "completion of the verb: %s missing", verbs[v]);
    CHECK(has_line(buf, "help") && has_line(buf, "--version"));
    for (int v = 0; v < nv; v++) {
        verb_help(verbs[v], help, sizeof help);
        optset h = {0}, c = {0};
        collect_opts(help, NULL, &h);
        snprintf(words, sizeof words, "%.400s %.31s --", tst_cushion_bin(), verbs[v]);
        CHECK_INT(complete(buf, sizeof buf, words), 0);
        collect_opts(buf, NULL, &c);
        add_opt(&h, "--help", 6);
        compare_sets("completion", verbs[v], &h, "the help", &c, "the completion");
        compare_sets("completion", verbs[v], &c, "the completion", &h, "the help");
    }
    /* operands and option values */
    snprintf(words, sizeof words, "%s certify cases/sp16/cert", tst_cushion_bin());
    complete(buf, sizeof buf, words);
    CHECK(has_line(buf, "cases/sp16/certify.yaml") && has_line(buf, "cases/sp16/certify-heavy-cushion.yaml"));
    snprintf(words, sizeof words, "%s certify cases/sp16/", tst_cushion_bin());
    complete(buf, sizeof buf, words);
    CHECK(has_line(buf, "cases/sp16/cushion.yaml"));
    snprintf(words, sizeof words, "%s metrics cases/demonstrator/droptests/m10.7-v7-o", tst_cushion_bin());
    complete(buf, sizeof buf, words);
    CHECK(has_line(buf, "cases/demonstrator/droptests/m10.7-v7-open.csv"));
    snprintf(words, sizeof words, "%s verify t.yaml --standard standards/", tst_cushion_bin());
    complete(buf, sizeof buf, words);
    CHECK(has_line(buf, "standards/din14151-3.yaml") && has_line(buf, "standards/paper-demonstrator.yaml"));
    snprintf(words, sizeof words, "%s metrics x.csv --unit \"\"", tst_cushion_bin());
    complete(buf, sizeof buf, words);
    CHECK(has_line(buf, "kN") && has_line(buf, "N") && has_line(buf, "g") && !has_line(buf, "UNIT"));
    snprintf(words, sizeof words, "%s simulate x.yaml --out tes", tst_cushion_bin());
    complete(buf, sizeof buf, words);
    CHECK(has_line(buf, "tests") && !has_line(buf, "tests/tst.h"));
    snprintf(words, sizeof words, "%s help cer", tst_cushion_bin());
    complete(buf, sizeof buf, words);
    CHECK(has_line(buf, "certify"));
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        tst_fail(__FILE__, __LINE__, "cannot write %s", path);
        return;
    }
    fputs(text, f);
    fclose(f);
}

TEST(datapath_case_directory_then_cushion_data_then_share)
{
    char root[512], a[700], b[700], out[1024], file[800];
    snprintf(root, sizeof root, "%s/datapath", tst_tmpdir());
    snprintf(a, sizeof a, "%s/case", root);
    snprintf(b, sizeof b, "%s/data", root);
    char cmd[2200];
    static char buf[4096];
    snprintf(cmd, sizeof cmd, "mkdir -p '%s' '%s/standards' '%s/templates'", a, b, b);
    CHECK_INT(tst_run(buf, sizeof buf, "%s", cmd), 0);
    snprintf(file, sizeof file, "%s/x.yaml", b);
    write_text(file, "in the data root\n");
    snprintf(file, sizeof file, "%s/standards/x.yaml", b);
    write_text(file, "in the data root's standards\n");
    snprintf(file, sizeof file, "%s/templates/t.yaml", b);
    write_text(file, "a template\n");
    char case_file[800];
    snprintf(case_file, sizeof case_file, "%s/certify.yaml", a);

    const char *old = getenv(CU_DATA_ENV);
    char *saved = old ? strdup(old) : NULL;
    char list[1500];
    snprintf(list, sizeof list, "%s/nowhere:%s", root, b);
    setenv(CU_DATA_ENV, list, 1);
    /* not next to the case: the kind's subdirectory of the data root, before the root itself */
    CHECK_INT(cu_datapath_resolve(case_file, "x.yaml", "standards", out, sizeof out), 0);
    snprintf(file, sizeof file, "%s/standards/x.yaml", b);
    CHECK(!strcmp(out, file));
    CHECK_INT(cu_datapath_resolve(case_file, "x.yaml", NULL, out, sizeof out), 0);
    snprintf(file, sizeof file, "%s/x.yaml", b);
    CHECK(!strcmp(out, file));
    /* next to the case: that one wins */
    snprintf(file, sizeof file, "%s/x.yaml", a);
    write_text(file, "next to the case\n");
    CHECK_INT(cu_datapath_resolve(case_file, "x.yaml", "standards", out, sizeof out), 0);
    CHECK(!strcmp(out, file));
    /* a bundled template by name */
    CHECK_INT(cu_datapath_find("templates", "t.yaml", out, sizeof out), 0);
    snprintf(file, sizeof file, "%s/templates/t.yaml", b);
    CHECK(!strcmp(out, file));
    /* nowhere: 1, and the file as the case names it, for the caller's message */
    CHECK_INT(cu_datapath_resolve(case_file, "missing.yaml", "standards", out, sizeof out), 1);
    snprintf(file, sizeof file, "%s/missing.yaml", a);
    CHECK(!strcmp(out, file));
    CHECK_INT(cu_datapath_find("templates", "missing.yaml", out, sizeof out), 1);
    /* an absolute name is kept; a name that does not fit is -1 */
    CHECK_INT(cu_datapath_resolve(case_file, "/abs/x.yaml", "standards", out, sizeof out), 0);
    CHECK(!strcmp(out, "/abs/x.yaml"));
    char tiny[8];
    CHECK_INT(cu_datapath_resolve(case_file, "x.yaml", "standards", tiny, sizeof tiny), -1);
    /* the search path as text: $CUSHION_DATA first, the compiled-in share directory last */
    char where[4096];
    cu_datapath_describe(where, sizeof where);
    CHECK(!strncmp(where, list, strlen(list)));
    size_t wl = strlen(where), sl = strlen(cu_datapath_share_dir());
    CHECK(wl > sl && !strcmp(where + wl - sl, cu_datapath_share_dir()));
    /* without $CUSHION_DATA the repository's standards are found next to the program */
    unsetenv(CU_DATA_ENV);
    CHECK_INT(cu_datapath_resolve(case_file, "din14151-3.yaml", "standards", out, sizeof out), 0);
    CHECK(strstr(out, "standards/din14151-3.yaml") != NULL);
    if (saved) {
        setenv(CU_DATA_ENV, saved, 1);
        free(saved);
    }
}

/* The build the suite runs (make test exports CUSHION_BUILD; make sanitize uses build-san). */
static const char *build_dir(void)
{
    const char *b = getenv("CUSHION_BUILD");
    return b && *b ? b : "build";
}

static const char *bin_path(void)
{
    const char *b = tst_cushion_bin();
    return !strncmp(b, "./", 2) ? b + 2 : b;
}

TEST(install_into_destdir_runs_from_elsewhere_links_and_uninstalls)
{
    char dest[512], pre[700], share[800], here[512], cmd[8192];
    static char buf[1 << 18];
    snprintf(dest, sizeof dest, "%s/destdir", tst_tmpdir());
    snprintf(pre, sizeof pre, "%s/usr/local", dest);
    snprintf(share, sizeof share, "%s/share/cushion", pre);
    snprintf(here, sizeof here, "%s/elsewhere", tst_tmpdir());
    /* the child make must not join the jobserver of the make running this suite */
    int rc = tst_run(buf, sizeof buf,
                     "env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s install DESTDIR='%s' BUILD='%s' BIN='%s'", dest,
                     build_dir(), bin_path());
    CHECK_INT(rc, 0);
    if (rc != 0) {
        tst_fail(__FILE__, __LINE__, "make install: %s", buf);
        return;
    }
    static const char *const files[] = {
        "bin/cushion", "lib/cushion/cushion-draw.so", "share/man/man1/cushion.1", "share/bash-completion/completions/cushion", "lib/libcushion.a",
        "lib/pkgconfig/cushion.pc", "include/cushion/cushion.h", "include/cushion/certify.h",
        "share/cushion/standards/din14151-3.yaml", "share/cushion/templates/manufacturer-dossier.yaml",
        "share/cushion/templates/fire-service-placard.yaml", "share/cushion/cases/sp16/certify.yaml",
        "share/cushion/cases/sp16/certify-heavy-cushion.yaml",
        "share/cushion/cases/demonstrator/droptests/m10.7-v7-open.csv",
        "share/doc/cushion/examples/cushion-example.c"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char p[1200];
        snprintf(p, sizeof p, "%s/%s", pre, files[i]);
        if (!exists(p))
            tst_fail(__FILE__, __LINE__, "not installed: %s", files[i]);
    }
    snprintf(cmd, sizeof cmd, "cmp man/cushion.1 '%s/share/man/man1/cushion.1' && test -x '%s/bin/cushion'", pre, pre);
    CHECK_INT(tst_run(buf, sizeof buf, "%s", cmd), 0);

    /* the installed program, from another directory, without the variables of the search path */
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", here);
    CHECK_INT(tst_run(buf, sizeof buf, "%s", cmd), 0);
    const char *clean = "env -u CUSHION_DATA -u CUSHION_TEMPLATES";
    rc = tst_run(buf, sizeof buf, "cd '%s' && %s '%s/bin/cushion' certify '%s/cases/sp16/certify.yaml' --jobs 2 --out sp16",
                 here, clean, pre, share);
    /* the bundled example passes every scene, the edge included (docs/certify.md) */
    CHECK_INT(rc, 0);
    CHECK(strstr(buf, "overall: PASS -- 24 scenes: 24 PASS, 0 FAIL, 0 INCONCLUSIVE; declared data: 0 of 4 checks FAIL") != NULL);
    /* the heavy example fails its declared mass too */
    rc = tst_run(buf, sizeof buf, "cd '%s' && %s '%s/bin/cushion' certify '%s/cases/sp16/certify-heavy-cushion.yaml' --jobs 2 --out heavy",
                 here, clean, pre, share);
    CHECK_INT(rc, 1);
    CHECK(strstr(buf, "declared data: 1 of 4 checks FAIL") != NULL);
    const char *decl = strstr(buf, "declared.cushion_mass");
    CHECK(decl && strstr(decl, "55 kg") && strstr(decl, "FAIL") && strstr(decl, "FAIL") < strchr(decl, '\n'));

    /* a case of one's own that names the standard by its file name alone: found in the installed
     * share directory; the dossier's template too */
    char case_path[800], text[2048];
    snprintf(case_path, sizeof case_path, "%s/mine.yaml", here);
    snprintf(text, sizeof text,
             "certify:\n  name: my cushion\n  cushion: %s/cases/sp16/cushion-large.yaml\n  standard: din14151-3.yaml\n"
             "  vents: {area: 0.25 m^2}\n  restrict: {masses: [150 kg], positions: [wall], impactors: [sphere]}\n",
             share);
    write_text(case_path, text);
    rc = tst_run(buf, sizeof buf, "cd '%s' && %s '%s/bin/cushion' certify mine.yaml --out mine --pdf --quiet", here, clean,
                 pre);
    CHECK_INT(rc, 0);
    snprintf(cmd, sizeof cmd, "cd '%s' && test -s mine/dossier.pdf && grep -c 'share/cushion/standards/din14151-3.yaml' mine/results.json", here);
    CHECK_INT(tst_run(buf, sizeof buf, "%s", cmd), 0);
    /* $CUSHION_DATA comes before the share directory */
    snprintf(cmd, sizeof cmd, "mkdir -p '%s/data/standards' && cp standards/din14151-3.yaml '%s/data/standards/'", here, here);
    CHECK_INT(tst_run(buf, sizeof buf, "%s", cmd), 0);
    rc = tst_run(buf, sizeof buf, "cd '%s' && CUSHION_DATA='%s/data' '%s/bin/cushion' certify mine.yaml --out mine2 --quiet",
                 here, here, pre);
    CHECK_INT(rc, 0);
    snprintf(cmd, sizeof cmd, "grep -c 'elsewhere/data/standards/din14151-3.yaml' '%s/mine2/results.json'", here);
    CHECK_INT(tst_run(buf, sizeof buf, "%s", cmd), 0);
    /* a standard found nowhere: bad input, at the key, naming the file */
    snprintf(text, sizeof text,
             "certify:\n  name: x\n  cushion: %s/cases/sp16/cushion.yaml\n  standard: no-such-standard.yaml\n"
             "  vents: {area: 0.5 m^2}\n",
             share);
    write_text(case_path, text);
    rc = tst_run(buf, sizeof buf, "cd '%s' && %s '%s/bin/cushion' certify mine.yaml --out mine3", here, clean, pre);
    CHECK_INT(rc, 2);
    CHECK(strstr(buf, "mine.yaml:4:") && strstr(buf, "no-such-standard.yaml"));

    /* the library: the installed example builds with pkg-config and agrees with the program */
    const char *cc = getenv("CUSHION_CC"), *ldflags = getenv("CUSHION_LDFLAGS");
    snprintf(cmd, sizeof cmd,
             "export PKG_CONFIG_PATH='%s/lib/pkgconfig' && %s -std=c11 -Wall -Wextra -Werror "
             "'%s/share/doc/cushion/examples/cushion-example.c' -o '%s/cushion-example' "
             "$(pkg-config --cflags --libs cushion) %s",
             pre, cc && *cc ? cc : "cc", pre, here, ldflags ? ldflags : "");
    rc = tst_run(buf, sizeof buf, "%s", cmd);
    CHECK_INT(rc, 0);
    if (rc != 0)
        tst_fail(__FILE__, __LINE__, "building the example: %s", buf);
    /* a one-area settings table for the lookup, by the installed program (the wide-vent
     * demonstrator: the narrow-vent one has no safe setting for the whole domain) */
    rc = tst_run(buf, sizeof buf,
                 "cd '%s' && %s '%s/bin/cushion' adapt '%s/cases/demonstrator/adapt-wide-vents.yaml' --areas 1x1 --no-maps "
                 "--no-sensitivity --quiet --out ad",
                 here, clean, pre, share);
    CHECK_INT(rc, 0);
    snprintf(text, sizeof text,
             "certify:\n  name: my cushion\n  cushion: %s/cases/sp16/cushion-large.yaml\n  standard: din14151-3.yaml\n"
             "  vents: {area: 0.25 m^2}\n  restrict: {masses: [150 kg], positions: [wall], impactors: [sphere]}\n",
             share);
    write_text(case_path, text);
    /* a program of one's own has no share directory next to it: $CUSHION_DATA names it */
    rc = tst_run(buf, sizeof buf,
                 "cd '%s' && CUSHION_DATA='%s' ./cushion-example '%s/cases/sp16/central-150kg-16m.yaml' mine.yaml "
                 "ad/adaptation.yaml 10 8",
                 here, share, share);
    CHECK_INT(rc, 0);
    const char *c1 = strstr(buf, "clip 3 ms: "), *c2 = strstr(buf, "clip 3 ms from the samples: ");
    CHECK(c1 && c2);
    if (c1 && c2) {
        double a = atof(c1 + 11), b = atof(c2 + 28);
        CHECK(a > 10.0 && a < 100.0);
        CHECK_NEAR(a, b, 1e-4);
    }
    CHECK(strstr(buf, "certify: 1 scenes, 1 PASS, 0 FAIL, 0 INCONCLUSIVE, overall PASS") != NULL);
    const char *lk = strstr(buf, "vent area ");
    static char prog[16384];
    rc = tst_run(prog, sizeof prog, "cd '%s' && '%s/bin/cushion' lookup --table ad/adaptation.yaml --mass 10 --velocity 8 --json",
                 here, pre);
    CHECK_INT(rc, 0);
    const char *pa = strstr(prog, "\"area_m2\": ");
    CHECK(lk && pa);
    if (lk && pa)
        CHECK_NEAR(atof(lk + 10), atof(pa + 11), 1e-4);

    /* uninstall leaves no file */
    rc = tst_run(buf, sizeof buf, "env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s uninstall DESTDIR='%s' BUILD='%s' BIN='%s'",
                 dest, build_dir(), bin_path());
    CHECK_INT(rc, 0);
    snprintf(cmd, sizeof cmd, "find '%s' -type f", dest);
    CHECK_INT(tst_run(buf, sizeof buf, "%s", cmd), 0);
    if (buf[0])
        tst_fail(__FILE__, __LINE__, "left after make uninstall: %.400s", buf);
}
