/* test_progress.c -- the progress bar: its text, its silence off a terminal, its stages. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "progress.h"
#include "tst.h"

typedef struct {
    double t_s;
} fake_clock;

static double fake_now(void *ctx) { return ((fake_clock *)ctx)->t_s; }

TEST(progress_format_shows_count_share_and_time_left)
{
    char b[256];
    cu_progress_format(b, sizeof b, "verify", 10, 40, 5.0, 10);
    /* 10 of 40 in 5 s: 30 left at 2 per second is 15 s */
    CHECK(strstr(b, "verify") != NULL);
    CHECK(strstr(b, "[##........]") != NULL);
    CHECK(strstr(b, "10/40") != NULL);
    CHECK(strstr(b, " 25 %") != NULL);
    CHECK(strstr(b, "15 s left") != NULL);
    /* nothing done yet: no estimate; all done: none either */
    cu_progress_format(b, sizeof b, "verify", 0, 40, 5.0, 10);
    CHECK(strstr(b, "left") == NULL);
    CHECK(strstr(b, "[..........]") != NULL);
    cu_progress_format(b, sizeof b, "verify", 40, 40, 20.0, 10);
    CHECK(strstr(b, "left") == NULL);
    CHECK(strstr(b, "[##########] 40/40 100 %") != NULL);
    /* long runs in minutes, then hours */
    cu_progress_format(b, sizeof b, "adapt", 1, 11, 60.0, 10);
    CHECK(strstr(b, "10 min left") != NULL);
    cu_progress_format(b, sizeof b, "adapt", 1, 101, 600.0, 10);
    CHECK(strstr(b, "16.7 h left") != NULL);
    /* more reported than the total is shown as the total */
    cu_progress_format(b, sizeof b, "x", 50, 40, 1.0, 10);
    CHECK(strstr(b, "40/40") != NULL);
}

TEST(progress_is_silent_when_the_stream_is_not_a_terminal)
{
    char path[512];
    snprintf(path, sizeof path, "%s/progress.txt", tst_tmpdir());
    FILE *fp = fopen(path, "w+");
    CHECK(fp != NULL);
    if (!fp)
        return;
    cu_progress *p = cu_progress_open(fp);
    CHECK(p == NULL);
    /* NULL is a valid bar that does nothing */
    cu_progress_begin(p, "stage", 3);
    cu_progress_add(p, 1);
    cu_progress_report(p, "stage", 2, 3);
    cu_progress_end(p);
    cu_progress_close(p);
    fflush(fp);
    CHECK_INT(ftell(fp), 0);
    fclose(fp);
    remove(path); /* other tests count what is left in the directory */
}

TEST(progress_draws_stages_redraws_sparingly_and_ends_lines)
{
    char *mem = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&mem, &len);
    CHECK(fp != NULL);
    if (!fp)
        return;
    fake_clock clk = {100.0};
    cu_progress *p = cu_progress_open_clock(fp, fake_now, &clk);
    CHECK(p != NULL);
    cu_progress_begin(p, "calibrate", 4);
    clk.t_s += 0.01;
    cu_progress_add(p, 1); /* too soon after the first drawing: not drawn */
    clk.t_s += 1.99;
    cu_progress_add(p, 1); /* 2 of 4 after 2 s: 2 s left */
    fflush(fp);
    CHECK(strstr(mem, "1/4") == NULL);
    CHECK(strstr(mem, "2/4  50 %  2 s left") != NULL);
    cu_progress_add(p, 2); /* the last item is always drawn, and the line ended */
    /* a second stage through the adapt-style callback */
    cu_progress_report(p, "maps", 0, 2);
    clk.t_s += 3.0;
    cu_progress_report(p, "maps", 2, 2);
    cu_progress_close(p);
    fclose(fp);
    CHECK(strstr(mem, "4/4 100 %\n") != NULL || strstr(mem, "4/4 100 % ") != NULL);
    CHECK(strstr(mem, "maps") != NULL);
    CHECK(strstr(mem, "2/2 100 %") != NULL);
    /* two stages, two ended lines, and nothing after the last */
    int nl = 0;
    for (size_t i = 0; i < len; i++)
        nl += mem[i] == '\n';
    CHECK_INT(nl, 2);
    CHECK(len > 0 && mem[len - 1] == '\n');
    free(mem);
}
