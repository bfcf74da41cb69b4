/* progress.h -- a progress bar with an estimate of the time left, for long runs.
 *
 * A cu_progress draws on one stream, and only when that stream is a terminal: opened on a pipe
 * or file it is NULL, and every function takes NULL and does nothing, so callers need no test
 * and logs stay clean.  Work is counted in stages ("table", "verify", ...): begin a stage with
 * its total, add finished items from any thread (a mutex guards the count and the drawing), end
 * it.  The time left is the elapsed time of the stage scaled by the share still to do; the line
 * is redrawn at most every CU_PROGRESS_REDRAW_S so that many small items do not flood the
 * terminal.
 */
#ifndef CU_PROGRESS_H
#define CU_PROGRESS_H

#include <stddef.h>
#include <stdio.h>

#define CU_PROGRESS_REDRAW_S 0.1

typedef struct cu_progress cu_progress;
typedef double (*cu_progress_clock_fn)(void *ctx); /* seconds, never decreasing */

/* A bar on fp when fp is a terminal (isatty), else NULL.  Also NULL when out of memory: a bar
 * is never worth failing a run for. */
cu_progress *cu_progress_open(FILE *fp);
/* A bar on fp whatever fp is, timed by clock (tests: a fake clock and a memory stream). */
cu_progress *cu_progress_open_clock(FILE *fp, cu_progress_clock_fn clock, void *clock_ctx);
void cu_progress_close(cu_progress *p); /* ends an open stage */

/* A new stage of total items: the count and the clock start again. */
void cu_progress_begin(cu_progress *p, const char *stage, size_t total);
/* n more items done (thread-safe). */
void cu_progress_add(cu_progress *p, size_t n);
/* The stage is over: the line is drawn complete and ended. */
void cu_progress_end(cu_progress *p);
/* Matches cu_adapt_progress_fn (adapt_run.h): ctx is a cu_progress (or NULL); a new stage name
 * begins a stage, done == total ends it. */
void cu_progress_report(void *ctx, const char *stage, int done, int total);

/* The bar's text, without the carriage return: "  stage   [#####.....]  12/40  30 %  2 s left".
 * elapsed_s is the stage's time so far; "left" appears once something is done and not all
 * is; bar_width cells of bar.  Returns strlen of what it wrote (snprintf's rules). */
int cu_progress_format(char *buf, size_t size, const char *stage, size_t done, size_t total, double elapsed_s,
                       int bar_width);

#endif
