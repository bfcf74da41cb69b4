/* test_layers.c -- the include rule of the layers (tools/check_layers.c, src/LAYERS): the real
 * tree keeps it, and the check itself fails on planted trees that break it, naming file:line.
 * The program is built by `make test` into $CUSHION_BUILD (default build). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "tst.h"

static const char *checker(char *buf, size_t size)
{
    const char *b = getenv("CUSHION_BUILD");
    snprintf(buf, size, "%s/check-layers", b && *b ? b : "build");
    return buf;
}

/* Writes root/rel (its folder made first); 0 on failure. */
static int plant(const char *root, const char *rel, const char *text)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", root, rel);
    char *slash = strrchr(path, '/');
    *slash = '\0';
    mkdir(path, 0755); /* one folder level is all a planted tree uses */
    *slash = '/';
    FILE *fp = fopen(path, "w");
    if (!fp)
        return 0;
    fputs(text, fp);
    return fclose(fp) == 0;
}

/* A small tree that keeps the rule: low below high, b.c of high using a.h of low. */
static int good_tree(char *root, size_t size, const char *name)
{
    snprintf(root, size, "%s/layers-%s", tst_tmpdir(), name);
    mkdir(root, 0755);
    return plant(root, "LAYERS", "# bottom first\nlow/\nhigh/\ntop.h\n") &&
           plant(root, "low/a.h", "#ifndef A_H\n#define A_H\nint a(void);\n#endif\n") &&
           plant(root, "low/a.c", "#include \"a.h\"\n/* #include \"b.h\" would be upward: a comment is no include */\n"
                                  "static const char *s = \"/* not a comment\";\nint a(void) { return s[0]; }\n") &&
           plant(root, "high/b.h", "#include \"a.h\"\nint b(void);\n") &&
           plant(root, "high/b.c", "#include \"b.h\"\n#include <stdio.h>\nint b(void) { return a(); }\n") &&
           plant(root, "top.h", "#include \"b.h\"\n");
}

static int check(const char *root, char *out, size_t size)
{
    char bin[512];
    return tst_run(out, size, "%s '%s'", checker(bin, sizeof bin), root);
}

TEST(layers_the_source_tree_includes_only_down_its_layers)
{
    char bin[512], out[8192];
    int rc = tst_run(out, sizeof out, "%s src", checker(bin, sizeof bin));
    CHECK_INT(rc, 0);
    if (rc != 0)
        printf("%s", out);
    CHECK(strstr(out, "every include points down") != NULL);
}

TEST(layers_check_passes_a_tree_that_keeps_the_rule)
{
    char root[512], out[4096];
    CHECK(good_tree(root, sizeof root, "good"));
    CHECK_INT(check(root, out, sizeof out), 0);
    CHECK(strstr(out, "5 files in 3 layers") != NULL);
}

TEST(layers_check_fails_on_an_upward_include_naming_file_and_line)
{
    char root[512], out[4096], want[600];
    CHECK(good_tree(root, sizeof root, "up"));
    CHECK(plant(root, "low/a.c", "#include \"a.h\"\n#include \"b.h\"\nint a(void) { return 0; }\n"));
    CHECK_INT(check(root, out, sizeof out), 1);
    snprintf(want, sizeof want, "%s/low/a.c:2: upward include: \"b.h\" is in layer high, above this file's layer low",
             root);
    CHECK(strstr(out, want) != NULL);
    /* the public header on top may not be included from below either */
    CHECK(plant(root, "low/a.c", "#include \"a.h\"\n"));
    CHECK(plant(root, "high/b.c", "#include \"top.h\"\n"));
    CHECK_INT(check(root, out, sizeof out), 1);
    CHECK(strstr(out, "high/b.c:1: upward include: \"top.h\"") != NULL);
}

TEST(layers_check_names_a_file_outside_every_layer_folder)
{
    char root[512], out[4096];
    CHECK(good_tree(root, sizeof root, "flat"));
    CHECK(plant(root, "progress.c", "#include \"a.h\"\n"));
    CHECK(plant(root, "extra/e.h", "int e;\n"));
    CHECK_INT(check(root, out, sizeof out), 1);
    CHECK(strstr(out, "/progress.c: in no layer") != NULL);
    CHECK(strstr(out, "/extra/e.h: in no layer") != NULL);
    CHECK(strstr(out, "2 problems") != NULL);
}

TEST(layers_check_fails_on_a_cycle_inside_a_layer_unless_it_is_listed)
{
    char root[512], out[4096];
    CHECK(good_tree(root, sizeof root, "cycle"));
    CHECK(plant(root, "high/c.h", "int c(void);\n"));
    CHECK(plant(root, "high/c.c", "#include \"c.h\"\n#include \"d.h\"\nint c(void) { return d(); }\n"));
    CHECK(plant(root, "high/d.h", "int d(void);\n"));
    CHECK(plant(root, "high/d.c", "#include \"d.h\"\n#include \"b.h\"\n#include \"c.h\"\nint d(void) { return 0; }\n"));
    CHECK_INT(check(root, out, sizeof out), 1);
    CHECK(strstr(out, "high/c.c:2: include cycle in layer high among c d") != NULL);
    CHECK(strstr(out, "high/d.c:3: include cycle in layer high among c d") != NULL);
    /* a known cycle is accepted, and named */
    CHECK(plant(root, "LAYERS", "low/\nhigh/\ntop.h\nknown-cycle d c\n"));
    CHECK_INT(check(root, out, sizeof out), 0);
    CHECK(strstr(out, "note: known cycle in layer high") != NULL);
    /* ... but a listed cycle that is gone is an error, so the list cannot outlive the cycles */
    CHECK(plant(root, "high/d.c", "#include \"d.h\"\nint d(void) { return 0; }\n"));
    CHECK_INT(check(root, out, sizeof out), 1);
    CHECK(strstr(out, "known-cycle d c ...: no such cycle any more") != NULL);
}

TEST(layers_check_fails_on_an_unknown_or_twice_named_header)
{
    char root[512], out[4096];
    CHECK(good_tree(root, sizeof root, "names"));
    CHECK(plant(root, "high/a.h", "int a2;\n"));
    CHECK(plant(root, "high/b.c", "#include \"b.h\"\n#include \"nowhere.h\"\n"));
    CHECK_INT(check(root, out, sizeof out), 1);
    CHECK(strstr(out, "low/a.h: the same name as") != NULL);
    CHECK(strstr(out, "high/b.c:2: includes \"nowhere.h\", which is no header of the layers") != NULL);
    /* a layer the list names but the tree lacks (a typo, a folder emptied by a move) */
    CHECK(plant(root, "LAYERS", "low/\nhigh/\ntop.h\nmissing/\n"));
    CHECK_INT(check(root, out, sizeof out), 1);
    CHECK(strstr(out, "layer missing/ has no .c or .h file") != NULL);
    /* and an unreadable layer list is an error of its own (exit 2), not a pass */
    CHECK(plant(root, "LAYERS", "low/ high/\n"));
    CHECK_INT(check(root, out, sizeof out), 2);
}

/* The global symbols an object file defines (want 'D') or needs (want 'U'), one per line in out. */
static int symbols(const char *object, char want, char *out, size_t size)
{
    static const char defined[] = "TDBRCGSV";
    char buf[65536];
    if (tst_run(buf, sizeof buf, "nm -P '%s'", object) != 0)
        return 0;
    out[0] = '\0';
    size_t n = 0;
    char *save = NULL;
    for (char *line = strtok_r(buf, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        char name[256], type;
        if (sscanf(line, "%255s %c", name, &type) != 2)
            continue;
        int match = want == 'U' ? type == 'U' : strchr(defined, type) != NULL;
        if (match && n + strlen(name) + 2 < size)
            n += (size_t)snprintf(out + n, size - n, "%s\n", name);
    }
    return 1;
}

/* The cycle issue 15 named: report.c calls the readers of report_data.c, so those must not call
 * back into report.c (they own what they make through report_mem.c).  Includes cannot show it --
 * every report file includes report_int.h -- so the objects are asked. */
TEST(layers_report_data_calls_nothing_of_the_report_driver)
{
    const char *b = getenv("CUSHION_BUILD");
    char data_o[512], driver_o[512];
    snprintf(data_o, sizeof data_o, "%s/src/report/report_data.o", b && *b ? b : "build");
    snprintf(driver_o, sizeof driver_o, "%s/src/report/report.o", b && *b ? b : "build");
    static char needs[65536], defines[65536];
    CHECK(symbols(data_o, 'U', needs, sizeof needs));
    CHECK(symbols(driver_o, 'D', defines, sizeof defines));
    /* not vacuous: the readers do own memory, and the driver does define the report */
    CHECK(strstr(needs, "\ncu_rp_own\n") || strncmp(needs, "cu_rp_own\n", 10) == 0);
    CHECK(strstr(defines, "cu_report_write_opts\n") != NULL);
    char *save = NULL;
    for (char *name = strtok_r(needs, "\n", &save); name; name = strtok_r(NULL, "\n", &save)) {
        char key[300];
        snprintf(key, sizeof key, "\n%s\n", name);
        int back = strstr(defines, key) != NULL || (strncmp(defines, key + 1, strlen(key + 1)) == 0);
        if (back)
            tst_fail(__FILE__, __LINE__, "report_data.c calls %s of report.c: a cycle (src/report/README.md)", name);
    }
}
