/* report.h -- the PDF dossier of a run: `cushion report`, and `--pdf` of certify, adapt, verify.
 *
 * A report turns the JSON results of a run into an A4 PDF (pdfdoc.h, chart.h).  A template
 * (the YAML files in templates/, keys in docs/report.md) chooses the sections, their order and titles, and
 * the cover data.  Each section reads its data from the results and is left out when the run
 * did not compute that data: a dossier never shows an empty section.
 *
 * Data sources: the results file itself, plus companion JSON files -- given explicitly
 * (opts.with) or found next to the results under the names listed in docs/report.md
 * (convergence.json, maps.json, ...).  Every file that went into the dossier is listed with its
 * SHA-256 on the cover and in the appendix.
 *
 * Reproducible: the document date comes from the input (template `document.date`, then the
 * results' case date), never from the clock unless the template or the caller says "now";
 * the same inputs then give a byte-identical PDF.
 */
#ifndef CU_REPORT_H
#define CU_REPORT_H

#include "error.h"

#define CU_REPORT_MAX_WITH 8

typedef struct {
    const char *template_path; /* NULL: templates/manufacturer-dossier.yaml (see cu_report_find_template) */
    const char *out_pdf;       /* NULL: dossier.pdf (placard.pdf for a placard) next to the results */
    const char *out_dir;       /* with out_pdf NULL: the default file name in this directory instead */
    const char *png_dir;       /* NULL: no PNGs; else every chart also as DIR/<name>.png */
    const char *date;          /* NULL: from the input; "now": the clock; else an ISO 8601 date */
    const char *with[CU_REPORT_MAX_WITH]; /* companion JSON files, NULL-terminated or n_with */
    int n_with;
    int no_discover;           /* 1: do not look for companion files next to the results */
} cu_report_opts;

typedef struct {
    char pdf[1024];            /* the file written */
    int pages;
    int sections;              /* sections present in the document (the cover counts) */
    int figures, tables;
    int pngs;                  /* PNG files written */
    char omitted[512];         /* ids of template sections left out for want of data, comma-separated */
    /* the layout of the scenes section: how many scenes it laid out, the first and last page
     * holding a scene, and the most pages one scene takes (1: every scene on one page) */
    int scenes_laid_out;
    int scene_first_page, scene_last_page, scene_max_pages;
} cu_report_info;

/* Write the dossier of results_json with the template at template_path (NULL: the default)
 * to out_pdf (NULL: next to the results), and every chart as a PNG into png_dir (NULL: none).
 * CU_EINPUT for bad results or template files (with file, line, column), CU_EIO when a file
 * cannot be written (no partial PDF is left). */
cu_status cu_report_write(const char *results_json, const char *template_path, const char *out_pdf,
                          const char *png_dir, cu_error *err);

/* The same with every option; info (may be NULL) says what was written. */
cu_status cu_report_write_opts(const char *results_json, const cu_report_opts *opts, cu_report_info *info,
                               cu_error *err);

/* Path of a bundled template by name ("manufacturer-dossier", "inspector-verification",
 * "fire-service-placard"): $CUSHION_TEMPLATES/<name>.yaml, else templates/<name>.yaml under the
 * working directory, else the data search path of datapath.h ($CUSHION_DATA, next to the
 * program, the installed share directory).  CU_EINPUT when none exists. */
cu_status cu_report_find_template(const char *name, char *path, size_t size, cu_error *err);

/* The default output path: dossier.pdf (or `name`) in the directory of results_json. */
void cu_report_default_out(const char *results_json, const char *name, char *path, size_t size);

#endif
