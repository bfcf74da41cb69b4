/* tst_main.c -- test runner: runs every registered test, prints failures, ends with
 * "N passed, N failed" and exits non-zero when any test failed. */
#include "tst.h"

#include <gsl/gsl_errno.h>

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#define TST_MAX 1024

static struct {
    const char *name, *file;
    tst_fn fn;
} tests[TST_MAX];
static int n_tests;
static int current_failures;

void tst_register(const char *name, const char *file, tst_fn fn)
{
    if (n_tests < TST_MAX) {
        tests[n_tests].name = name;
        tests[n_tests].file = file;
        tests[n_tests].fn = fn;
        n_tests++;
    }
}

void tst_fail(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    fprintf(stdout, "  %s:%d: ", file, line);
    va_start(ap, fmt);
    vfprintf(stdout, fmt, ap);
    va_end(ap);
    fputc('\n', stdout);
    current_failures++;
}

const char *tst_cushion_bin(void)
{
    const char *b = getenv("CUSHION_BIN");
    return b && *b ? b : "./cushion";
}

static char tmpdir[256];

const char *tst_tmpdir(void)
{
    if (!tmpdir[0]) {
        snprintf(tmpdir, sizeof tmpdir, "/tmp/cushion-tests-XXXXXX");
        if (!mkdtemp(tmpdir)) {
            perror("mkdtemp");
            exit(2);
        }
    }
    return tmpdir;
}

size_t tst_read_text(const char *path, char *buf, size_t size)
{
    FILE *f = fopen(path, "r");
    size_t n = f && size > 0 ? fread(buf, 1, size - 1, f) : 0;
    if (f)
        fclose(f);
    if (size > 0)
        buf[n] = '\0';
    return n;
}

int tst_run(char *buf, size_t size, const char *fmt, ...)
{
    char cmd[4096];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    char full[4200];
    snprintf(full, sizeof full, "(%s) 2>&1", cmd);
    FILE *p = popen(full, "r");
    if (!p)
        return -1;
    size_t n = 0;
    if (buf && size)
        buf[0] = '\0';
    char chunk[4096];
    size_t got;
    while ((got = fread(chunk, 1, sizeof chunk, p)) > 0) {
        if (buf && n + 1 < size) {
            size_t take = got < size - 1 - n ? got : size - 1 - n;
            memcpy(buf + n, chunk, take);
            n += take;
            buf[n] = '\0';
        }
    }
    int st = pclose(p);
    if (st == -1 || !WIFEXITED(st))
        return -1;
    return WEXITSTATUS(st);
}

int main(int argc, char **argv)
{
    const char *filter = argc > 1 ? argv[1] : NULL;
    /* as in the CLI: the library checks GSL's return codes, GSL must not abort the process */
    gsl_set_error_handler_off();
    int passed = 0, failed = 0;
    for (int i = 0; i < n_tests; i++) {
        if (filter && !strstr(tests[i].name, filter) && !strstr(tests[i].file, filter))
            continue;
        current_failures = 0;
        printf("%s (%s)\n", tests[i].name, tests[i].file);
        fflush(stdout);
        tests[i].fn();
        if (current_failures) {
            printf("FAIL %s\n", tests[i].name);
            failed++;
        } else {
            passed++;
        }
        fflush(stdout);
    }
    if (tmpdir[0]) {
        char cmd[300];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
        if (system(cmd) != 0)
            fprintf(stderr, "could not remove %s\n", tmpdir);
    }
    printf("%d passed, %d failed\n", passed, failed);
    /* LeakSanitizer reports from an exit handler and ends the process without flushing stdio */
    fflush(stdout);
    return failed ? 1 : 0;
}
