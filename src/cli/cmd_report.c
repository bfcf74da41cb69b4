/* cmd_report.c -- `cushion report RESULTS.json [--template FILE|NAME] [--out FILE] [--png DIR]
 *                   [--with FILE]... [--date DATE|now] [--no-discover]` */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "fsutil.h"
#include "report.h"

#define USAGE                                                                                                \
    "usage: cushion report RESULTS.json [--template FILE|NAME] [--out FILE] [--png DIR] [--with FILE]...\n" \
    "                      [--date DATE|now] [--no-discover]\n"

static int usage(const char *msg)
{
    fprintf(stderr, "cushion report: %s\n" USAGE, msg);
    return 2;
}

/* A bundled template may be named without path or extension. */
static int template_path(const char *arg, char *buf, size_t size, cu_error *err)
{
    if (strchr(arg, '/') || strstr(arg, ".yaml") || strstr(arg, ".yml")) {
        snprintf(buf, size, "%s", arg);
        return 0;
    }
    return cu_report_find_template(arg, buf, size, err) == CU_OK ? 0 : -1;
}

int cu_cmd_report(int argc, char **argv)
{
    cu_report_opts o;
    memset(&o, 0, sizeof o);
    const char *results = NULL, *tpl = NULL;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--template") || !strcmp(a, "--out") || !strcmp(a, "--png") || !strcmp(a, "--with") ||
            !strcmp(a, "--date")) {
            if (i + 1 >= argc)
                return usage("an option needs a value");
            const char *v = argv[++i];
            if (!strcmp(a, "--template"))
                tpl = v;
            else if (!strcmp(a, "--out"))
                o.out_pdf = v;
            else if (!strcmp(a, "--png"))
                o.png_dir = v;
            else if (!strcmp(a, "--date"))
                o.date = v;
            else if (o.n_with < CU_REPORT_MAX_WITH)
                o.with[o.n_with++] = v;
            else
                return usage("too many --with files");
        } else if (!strcmp(a, "--no-discover")) {
            o.no_discover = 1;
        } else {
            char m[256];
            if (cu_cli_operand(a, &results, "results file", m, sizeof m))
                return usage(m);
        }
    }
    if (!results)
        return usage("a results file is needed");
    cu_error err;
    cu_error_clear(&err);
    char tbuf[1024];
    if (tpl) {
        if (template_path(tpl, tbuf, sizeof tbuf, &err))
            return cu_cli_report_error(&err);
        o.template_path = tbuf;
    }
    /* the PDF and the PNGs are one output set (fsutil.h) */
    char out_stage[1100], png_stage[1100];
    const char *png_dir = o.png_dir;
    cu_outset set;
    cu_outset_begin(&set);
    cu_status st;
    if (o.out_pdf) {
        st = cu_outset_add(&set, o.out_pdf, out_stage, sizeof out_stage, &err);
        o.out_pdf = out_stage;
    } else {
        char dir[1024];
        cu_report_default_out(results, "", dir, sizeof dir);
        size_t n = strlen(dir);
        if (n > 1 && dir[n - 1] == '/')
            dir[n - 1] = '\0';
        st = cu_outset_add_dir(&set, dir, out_stage, sizeof out_stage, &err);
        o.out_dir = out_stage;
    }
    if (!st && png_dir) {
        st = cu_outset_add_dir(&set, png_dir, png_stage, sizeof png_stage, &err);
        o.png_dir = png_stage;
    }
    cu_report_info info;
    if (!st)
        st = cu_report_write_opts(results, &o, &info, &err);
    if (!st) {
        /* what was written, by its final name */
        cu_error pe;
        snprintf(pe.file, sizeof pe.file, "%s", info.pdf);
        pe.message[0] = '\0';
        cu_outset_unstage(&set, &pe);
        snprintf(info.pdf, sizeof info.pdf, "%s", pe.file);
        st = cu_outset_commit(&set, &err);
    }
    if (st) {
        int rc = cu_cli_report_staged(&set, &err);
        cu_outset_abort(&set);
        return rc;
    }
    printf("wrote %s (%d page%s, %d section%s, %d figure%s, %d table%s)\n", info.pdf, info.pages,
           info.pages == 1 ? "" : "s", info.sections, info.sections == 1 ? "" : "s", info.figures,
           info.figures == 1 ? "" : "s", info.tables, info.tables == 1 ? "" : "s");
    if (info.omitted[0])
        printf("left out for want of data: %s\n", info.omitted);
    if (o.png_dir)
        printf("wrote %d PNG%s to %s\n", info.pngs, info.pngs == 1 ? "" : "s", png_dir);
    return 0;
}
