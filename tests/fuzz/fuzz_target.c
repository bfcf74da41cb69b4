/* fuzz_target.c -- libFuzzer entry point for one input loader, chosen at build time with
 * -DCU_FUZZ_<NAME> (make fuzz builds one binary per loader; see tests/fuzz/README).
 *
 * The loaders read files, so each input is written to a private directory first.  That
 * directory links the bundled SP 16 files and the standards, so that a scene naming
 * "cushion.yaml" or a case naming a standard reaches the code behind the reference.
 * A loader may refuse an input (that is its job); it must never crash, leak or hang.
 */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "adapt_case.h"
#include "adapt_table.h"
#include "case.h"
#include "config.h"
#include "csv.h"
#include "droptest.h"
#include "jsonread.h"
#include "standard.h"
#include "yamlio.h"

/* The harness's own state (a test program, not the library): its directory and input file. */
static char work_dir[400], input_path[512];

/* the links and the input go with the process */
static void remove_work(void)
{
    DIR *d = opendir(work_dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        char p[1400];
        snprintf(p, sizeof p, "%s/%s", work_dir, e->d_name);
        if (e->d_name[0] != '.' || strlen(e->d_name) > 2)
            unlink(p);
    }
    closedir(d);
    rmdir(work_dir);
}

static void link_dir(const char *dir, const char *work)
{
    char cwd[512];
    if (!getcwd(cwd, sizeof cwd))
        return;
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.')
            continue;
        char from[1400], to[1400];
        snprintf(from, sizeof from, "%s/%s/%s", cwd, dir, e->d_name);
        snprintf(to, sizeof to, "%s/%s", work, e->d_name);
        if (symlink(from, to) != 0) {
            /* a name both directories have: the first one stays */
        }
    }
    closedir(d);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    gsl_set_error_handler_off();
    const char *tmp = getenv("TMPDIR");
    snprintf(work_dir, sizeof work_dir, "%s/cushion-fuzz-%ld", tmp && *tmp ? tmp : "/tmp", (long)getpid());
    if (mkdir(work_dir, 0777) != 0)
        return 0;
    atexit(remove_work);
    link_dir("cases/sp16", work_dir);
    link_dir("standards", work_dir);
    snprintf(input_path, sizeof input_path, "%s/fuzz-input.%s", work_dir,
#ifdef CU_FUZZ_CSV
             "csv"
#elif defined(CU_FUZZ_JSON)
             "json"
#else
             "yaml"
#endif
    );
    return 0;
}

#ifndef CU_FUZZ_YAML
static int write_input(const uint8_t *data, size_t size)
{
    FILE *f = fopen(input_path, "wb");
    if (!f)
        return -1;
    size_t n = fwrite(data, 1, size, f);
    return fclose(f) == 0 && n == size ? 0 : -1;
}
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    cu_error err;
    cu_error_clear(&err);
#ifdef CU_FUZZ_YAML
    cu_ydoc *d = NULL;
    if (cu_yaml_load_string((const char *)data, size, "fuzz.yaml", &d, &err) == CU_OK)
        cu_yaml_free(d);
    return 0;
#else
    if (write_input(data, size))
        return 0;
#endif
#if defined(CU_FUZZ_SCENE)
    cu_scene s;
    (void)cu_scene_load(input_path, &s, &err);
#elif defined(CU_FUZZ_CUSHION)
    cu_cushion c;
    cu_ambient a;
    cu_ambient_default(&a);
    (void)cu_cushion_load(input_path, &c, &a, &err);
#elif defined(CU_FUZZ_CASE)
    cu_case *cs = calloc(1, sizeof *cs);
    if (cs) {
        cu_case_hooks hooks = {cu_adapt_table_vent_loader};
        (void)cu_case_load(input_path, &hooks, cs, &err);
        cu_case_free(cs);
        free(cs);
    }
#elif defined(CU_FUZZ_STANDARD)
    cu_standard *st = calloc(1, sizeof *st);
    if (st) {
        (void)cu_standard_load(input_path, st, &err);
        free(st);
    }
#elif defined(CU_FUZZ_ADAPT_CASE)
    cu_adapt_case *c = malloc(sizeof *c);
    if (c) {
        (void)cu_adapt_case_load(input_path, c, &err);
        free(c);
    }
#elif defined(CU_FUZZ_ADAPT_TABLE)
    cu_adapt_table *t = calloc(1, sizeof *t);
    if (t) {
        (void)cu_adapt_table_read(input_path, t, &err);
        cu_adapt_table_free(t);
        free(t);
    }
#elif defined(CU_FUZZ_VALIDATION)
    cu_validation *vc = calloc(1, sizeof *vc);
    if (vc) {
        if (cu_validation_load(input_path, vc, &err) == CU_OK)
            cu_validation_free(vc);
        free(vc);
    }
#elif defined(CU_FUZZ_CSV)
    cu_csv csv;
    if (cu_csv_read(input_path, &csv, &err) == CU_OK)
        cu_csv_free(&csv);
#elif defined(CU_FUZZ_JSON)
    cu_jdoc *j = NULL;
    if (cu_jdoc_load(input_path, &j, &err) == CU_OK)
        cu_jdoc_free(j);
#elif !defined(CU_FUZZ_YAML)
#error "define one CU_FUZZ_<target> (see tests/fuzz/README)"
#endif
    return 0;
}
