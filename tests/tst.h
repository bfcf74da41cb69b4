/* tst.h -- the project's small test framework.
 *
 * TEST(name) { ... } defines and registers a test; CHECK* record failures and go on, so one
 * run shows every broken assertion.  The runner (tst_main.c) prints each failure with file and
 * line and ends with the line "N passed, N failed".  `run-tests SUBSTRING` runs matching tests.
 */
#ifndef TST_H
#define TST_H

#include <math.h>
#include <stdio.h>

typedef void (*tst_fn)(void);
void tst_register(const char *name, const char *file, tst_fn fn);
void tst_fail(const char *file, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

#define TEST(name)                                                                                  \
    static void name(void);                                                                         \
    __attribute__((constructor)) static void tst_reg_##name(void) { tst_register(#name, __FILE__, name); } \
    static void name(void)

#define CHECK(cond)                                                                                 \
    do {                                                                                            \
        if (!(cond))                                                                                \
            tst_fail(__FILE__, __LINE__, "CHECK(%s)", #cond);                                       \
    } while (0)

/* |a - b| <= tol (absolute) */
#define CHECK_NEAR(a, b, tol)                                                                       \
    do {                                                                                            \
        double tst_a_ = (a), tst_b_ = (b), tst_t_ = (tol);                                          \
        if (!(fabs(tst_a_ - tst_b_) <= tst_t_))                                                     \
            tst_fail(__FILE__, __LINE__, "%s = %.12g, expected %.12g +- %.3g", #a, tst_a_, tst_b_, tst_t_); \
    } while (0)

/* |a - b| <= rel * |b| */
#define CHECK_REL(a, b, rel)                                                                        \
    do {                                                                                            \
        double tst_a_ = (a), tst_b_ = (b), tst_r_ = (rel);                                          \
        if (!(fabs(tst_a_ - tst_b_) <= tst_r_ * fabs(tst_b_)))                                      \
            tst_fail(__FILE__, __LINE__, "%s = %.12g, expected %.12g (rel %.3g, off by %.3g)", #a,  \
                     tst_a_, tst_b_, tst_r_, fabs(tst_a_ - tst_b_) / fabs(tst_b_));                 \
    } while (0)

#define CHECK_INT(a, b)                                                                             \
    do {                                                                                            \
        long tst_a_ = (long)(a), tst_b_ = (long)(b);                                                \
        if (tst_a_ != tst_b_)                                                                       \
            tst_fail(__FILE__, __LINE__, "%s = %ld, expected %ld", #a, tst_a_, tst_b_);             \
    } while (0)

/* Helpers for tests that run the cushion program (tst_main.c). */
const char *tst_cushion_bin(void);  /* $CUSHION_BIN or ./cushion */
const char *tst_tmpdir(void);       /* a fresh directory for this run */
/* Run a shell command, capture stdout+stderr into buf; returns the exit status (or -1). */
int tst_run(char *buf, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* The file's text into buf (at most size - 1 bytes, NUL-terminated); its length, 0 when it cannot
 * be read. */
size_t tst_read_text(const char *path, char *buf, size_t size);

#endif
