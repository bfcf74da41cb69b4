/* progress.c -- see progress.h. */
#include "progress.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define BAR_CELLS 30

struct cu_progress {
    FILE *fp;
    cu_progress_clock_fn clock;
    void *clock_ctx;
    pthread_mutex_t mu;
    char stage[48];
    size_t done, total;
    int open;            /* a stage is drawn and not ended */
    double t0_s, drawn_s; /* stage start, last redraw */
};

static double monotonic_s(void *ctx)
{
    (void)ctx;
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

cu_progress *cu_progress_open_clock(FILE *fp, cu_progress_clock_fn clock, void *clock_ctx)
{
    cu_progress *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    if (pthread_mutex_init(&p->mu, NULL)) {
        free(p);
        return NULL;
    }
    p->fp = fp;
    p->clock = clock ? clock : monotonic_s;
    p->clock_ctx = clock_ctx;
    return p;
}

cu_progress *cu_progress_open(FILE *fp)
{
    if (!fp || !isatty(fileno(fp)))
        return NULL;
    return cu_progress_open_clock(fp, monotonic_s, NULL);
}

/* Whole seconds up to two minutes, then minutes, then hours: an estimate, not a timing. */
static void fmt_duration(char *buf, size_t size, double s)
{
    if (s < 120.0)
        snprintf(buf, size, "%.0f s", ceil(s));
    else if (s < 7200.0)
        snprintf(buf, size, "%.0f min", ceil(s / 60.0));
    else
        snprintf(buf, size, "%.1f h", s / 3600.0);
}

int cu_progress_format(char *buf, size_t size, const char *stage, size_t done, size_t total, double elapsed_s,
                       int bar_width)
{
    if (done > total)
        done = total;
    double share = total > 0 ? (double)done / (double)total : 1.0;
    int fill = (int)floor(share * bar_width);
    char bar[128];
    if (bar_width > (int)sizeof bar - 1)
        bar_width = (int)sizeof bar - 1;
    for (int i = 0; i < bar_width; i++)
        bar[i] = i < fill ? '#' : '.';
    bar[bar_width < 0 ? 0 : bar_width] = '\0';
    char left[48] = "";
    if (done > 0 && done < total && elapsed_s > 0.0) {
        char d[32];
        fmt_duration(d, sizeof d, elapsed_s * (double)(total - done) / (double)done);
        snprintf(left, sizeof left, "  %s left", d);
    }
    return snprintf(buf, size, "  %-18s [%s] %zu/%zu %3.0f %%%s", stage, bar, done, total, floor(100.0 * share), left);
}

/* Draws the line over the previous one; the caller holds the mutex. */
static void draw(cu_progress *p, double now_s)
{
    char line[256];
    int n = cu_progress_format(line, sizeof line, p->stage, p->done, p->total, now_s - p->t0_s, BAR_CELLS);
    /* pad to wipe a longer previous line ("10 s left" -> "9 s left") */
    fprintf(p->fp, "\r%s%*s", line, n < 79 ? 79 - n : 0, "");
    fflush(p->fp);
    p->drawn_s = now_s;
}

static void end_locked(cu_progress *p)
{
    if (!p->open)
        return;
    p->done = p->total;
    draw(p, p->clock(p->clock_ctx));
    fputc('\n', p->fp);
    fflush(p->fp);
    p->open = 0;
}

static void begin_locked(cu_progress *p, const char *stage, size_t total)
{
    end_locked(p);
    snprintf(p->stage, sizeof p->stage, "%s", stage ? stage : "");
    p->done = 0;
    p->total = total;
    p->open = 1;
    p->t0_s = p->clock(p->clock_ctx);
    draw(p, p->t0_s);
}

void cu_progress_begin(cu_progress *p, const char *stage, size_t total)
{
    if (!p)
        return;
    pthread_mutex_lock(&p->mu);
    begin_locked(p, stage, total);
    pthread_mutex_unlock(&p->mu);
}

void cu_progress_add(cu_progress *p, size_t n)
{
    if (!p)
        return;
    pthread_mutex_lock(&p->mu);
    if (p->open) {
        p->done += n;
        double now = p->clock(p->clock_ctx);
        if (p->done >= p->total || now - p->drawn_s >= CU_PROGRESS_REDRAW_S)
            draw(p, now);
    }
    pthread_mutex_unlock(&p->mu);
}

void cu_progress_end(cu_progress *p)
{
    if (!p)
        return;
    pthread_mutex_lock(&p->mu);
    end_locked(p);
    pthread_mutex_unlock(&p->mu);
}

void cu_progress_report(void *ctx, const char *stage, int done, int total)
{
    cu_progress *p = ctx;
    if (!p)
        return;
    pthread_mutex_lock(&p->mu);
    char name[sizeof p->stage];
    snprintf(name, sizeof name, "%s", stage ? stage : "");
    if (!p->open || strcmp(p->stage, name) != 0)
        begin_locked(p, name, total > 0 ? (size_t)total : 0);
    if (done > 0 && (size_t)done > p->done) {
        p->done = (size_t)done;
        double now = p->clock(p->clock_ctx);
        if (p->done >= p->total || now - p->drawn_s >= CU_PROGRESS_REDRAW_S)
            draw(p, now);
    }
    if (p->done >= p->total)
        end_locked(p);
    pthread_mutex_unlock(&p->mu);
}

void cu_progress_close(cu_progress *p)
{
    if (!p)
        return;
    cu_progress_end(p);
    pthread_mutex_destroy(&p->mu);
    free(p);
}
