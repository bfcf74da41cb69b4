/* report_int.h -- shared by the report_*.c files: the report being built, its data sources,
 * the scene model read from the results, and small helpers.  Not a public API (report.h is).
 *
 * Every section is a function that first asks whether the run has its data, and only then adds
 * its heading and blocks; it sets *present = 0 and adds nothing otherwise.  Charts and tables
 * are owned by the report (cu_rp_chart / cu_rp_table) because the document borrows them until
 * it is written.  The readers of the results JSON (report_data.c) are the only place that
 * knows the key names of the other modules' files (docs/report.md lists them).
 */
#ifndef CU_REPORT_INT_H
#define CU_REPORT_INT_H

#include <stddef.h>

#include "chart.h"
#include "error.h"
#include "jsonread.h"
#include "pdfdoc.h"
#include "yamlio.h"

/* the results, the files given with --with (CU_REPORT_MAX_WITH) and the companions found beside
 * them; a number, not that sum, because this header stays below report.h (report.c checks it) */
#define CU_RP_MAX_SOURCES 16
#define CU_RP_MAX_CRIT 24
#define CU_RP_NAME 256

/* A JSON file read by the report. */
typedef struct {
    cu_jdoc *doc;
    const cu_jval *root;
    char path[CU_ERR_PATH];
    /* as printed: the file name alone, so the same inputs give the same PDF whatever folder the
     * run wrote to (and the staging directory of an output set never shows) */
    char shown[256];
    char sha256[65];
    char role[48]; /* "results", "convergence", "adaptation maps", ... (what it was read as) */
} cu_rp_source;

/* What a criterion limits (from the check id of the results, docs/certify.md). */
typedef enum {
    CU_RP_K_OTHER = 0,
    CU_RP_K_CLIP,      /* clip acceleration against a level (g) */
    CU_RP_K_ENVELOPE,  /* clip curve against a limit curve (g, at the worst duration) */
    CU_RP_K_HIC,
    CU_RP_K_CLEARANCE, /* minimum clearance to the ground (m) */
    CU_RP_K_STABILITY  /* minimum stability margin (tip-over) */
} cu_rp_kind;

/* One criterion of a scene's verdict. */
typedef struct {
    char key[64];      /* "clip_acceleration.chest", "clip3ms_accel_g", ... */
    char group[64];    /* the criterion the key belongs to: "clip_acceleration", "hic15", ... */
    char region[48];   /* body region of an acceleration limit, "" when none */
    char note[192];    /* why a check is inconclusive, ground contact, ... */
    cu_rp_kind kind;
    char name[128];    /* readable: "3 ms clip acceleration" */
    char unit[24];     /* "g", "m", "" */
    double value, limit, error;
    double margin, margin_rel; /* distance to the limit, positive on the safe side */
    int is_min;        /* 1: the value must stay above the limit (clearance, stability) */
    int deciding;
    int governs;       /* the results name this check as the scene's governing one */
    char verdict[16];  /* PASS / FAIL / INCONCLUSIVE, or "" when the file gives none */
} cu_rp_crit;

/* One scene of the results. */
typedef struct {
    const cu_jval *obj;      /* the scene's object in the results */
    const cu_jval *result;   /* its simulate summary (the keys of `cushion simulate --json`) */
    const cu_jval *series;   /* decimated time series (sim_output.h cu_series_json), or NULL */
    const cu_jval *numerr;   /* numerical error estimates (errest.h), or NULL */
    char id[64], name[CU_RP_NAME];
    char verdict[16];
    char reason[512];        /* why this verdict (one line), "" if the results say nothing */
    char governing_text[160]; /* the results' governing criterion ("numerics: ..." when the
                                 numerical error decided), "" when none */
    double clip_duration_s;  /* duration of the clip criterion (3 ms when not stated) */
    char shape[16];          /* "sphere", "plate", "" */
    double mass_kg, drop_height_m, impact_velocity_m_s;
    char position[128];      /* "centre", "25 cm off-centre", ... */
    int off_centre;          /* 1: the stability margin applies */
    int ncrit;
    cu_rp_crit crit[CU_RP_MAX_CRIT];
    int governing;           /* index into crit[], -1 when unknown */
    /* the scene's blocks in the document, [mark0, mark1) of cu_pdfdoc_mark (both 0: none) */
    size_t mark0, mark1;
} cu_rp_scene;

typedef struct {
    void *p;
    void (*free_fn)(void *);
} cu_rp_owned;

typedef struct cu_rp {
    /* inputs */
    cu_rp_source src[CU_RP_MAX_SOURCES];
    int nsrc;
    const cu_jval *R;        /* root of the results (src[0]) */
    cu_ydoc *tpl;
    cu_ynode troot;
    char tpl_path[CU_ERR_PATH];
    char tpl_sha[65];
    /* the document */
    cu_pdfdoc *doc;
    const char *png_dir;
    int pngs, figures, tables, sections;
    char date[40];           /* ISO date given to the PDF, "" when the clock is used */
    char date_text[64];      /* as printed */
    char title[CU_RP_NAME], cushion[CU_RP_NAME];
    char manufacturer[CU_RP_NAME];
    int manufacturer_read;
    /* other files the report read (the cushion file for its manufacturer, a settings table) */
    struct {
        char path[CU_ERR_PATH], sha256[65], role[48];
    } extra[4];
    int nextra;
    /* the scenes, read once */
    cu_rp_scene *scenes;
    int nscenes;
    /* owned objects, freed after the write */
    cu_rp_owned *owned;
    size_t nowned, capowned;
} cu_rp;

/* limit curves drawn in one envelope chart (the standard allows CU_STD_MAX_CURVES) */
#define CU_RP_MAX_CURVE_GROUPS 16

typedef cu_status (*cu_rp_section_fn)(cu_rp *r, const cu_ynode *sec, const char *title, int *present,
                                      cu_error *err);

/* ---- sections (report_*.c) -------------------------------------------------------------- */

cu_status cu_rp_cover(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err);
cu_status cu_rp_summary(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err);
cu_status cu_rp_scenes(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err);
cu_status cu_rp_adaptation(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err);
/* The step surface of n adaptation areas (box[k] = {m0, m1, v0, v1}, value[k]) as a grid whose
 * cell edges are the areas' edges: *nm mass edges into me, *nv speed edges into ve (each array
 * 2 n long), z[j (nm - 1) + i] the value of the area holding cell (i, j), NaN for none (cap
 * cells at most).  0, or -1 when n < 1 or the grid needs more room. */
int cu_rp_step_grid(const double (*box)[4], const double *value, int n, double *me, int *nm, double *ve, int *nv,
                    double *z, int cap);
cu_status cu_rp_sensitivity(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err);
cu_status cu_rp_verification(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err);
cu_status cu_rp_numerics(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err);
cu_status cu_rp_validation(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err);
cu_status cu_rp_appendix(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err);
cu_status cu_rp_placard(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err);
cu_status cu_rp_uncertainty(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err);

/* ---- data (report_data.c) --------------------------------------------------------------- */

/* Read the scenes of the results into r->scenes (none is fine). */
cu_status cu_rp_read_scenes(cu_rp *r, cu_error *err);
/* The first source whose root has `key` (results first, then the companions); NULL if none.
 * *src (may be NULL) gets that source. */
const cu_jval *cu_rp_find(const cu_rp *r, const char *key, const cu_rp_source **src);
/* A text from the results by path ("cushion.name"), or NULL. */
const char *cu_rp_text(const cu_rp *r, const char *path);
/* What the run was about, from whichever results wrote it (certify, adapt, calibrate,
 * simulate); NULL when the results do not say. */
const char *cu_rp_cushion_name(const cu_rp *r);
const char *cu_rp_standard_name(const cu_rp *r);
const char *cu_rp_case_name(const cu_rp *r);
/* Note a file the report read besides the JSON sources (listed with the inputs). */
void cu_rp_note_file(cu_rp *r, const char *path, const char *sha256, const char *role);
/* The overall verdict of the run ("" when the results have none). */
const char *cu_rp_overall(const cu_rp *r);
/* The adaptation results (settings table areas, maps): the results' "adaptation", or a
 * companion file whose root holds "maps" or "areas"; NULL when the run made none. */
const cu_jval *cu_rp_adaptation_data(const cu_rp *r);
/* Canonical verdict word for a verdict string of the results, NULL if it is none. */
const char *cu_rp_verdict_word(const char *s);
/* Readable name of a criterion group ("clip_acceleration" -> "3 ms clip"). */
const char *cu_rp_group_name(const char *group);
/* The cushion's manufacturer: the results' cushion.manufacturer, else read from the cushion
 * file the results name when its SHA-256 is the one they recorded; NULL when unknown. */
const char *cu_rp_manufacturer(cu_rp *r);
/* Numbers of a series member ("accel_g") of a scene; NULL when absent.  Owned by r. */
double *cu_rp_series(cu_rp *r, const cu_jval *series, const char *key, size_t *n, cu_error *err);
/* Numbers of an array anywhere; NULL when absent or not numbers.  Owned by r. */
double *cu_rp_numbers(cu_rp *r, const cu_jval *arr, size_t *n);

/* ---- owned objects (report_mem.c) ------------------------------------------------------- */

/* Keep p until the report is freed. */
int cu_rp_own(cu_rp *r, void *p, void (*free_fn)(void *));
cu_chart *cu_rp_chart(cu_rp *r, cu_error *err);
cu_table *cu_rp_table(cu_rp *r, int ncols, cu_error *err);
void *cu_rp_alloc(cu_rp *r, size_t bytes, cu_error *err); /* zeroed, owned */
char *cu_rp_strdup(cu_rp *r, const char *s);
/* Text escaped for pango markup, owned by r ("" when out of memory). */
const char *cu_rp_esc(cu_rp *r, const char *text);

/* ---- document helpers (report.c) -------------------------------------------------------- */

/* A chart of the body width with its caption ("Figure N -- caption", markup) under it; with a
 * PNG directory it is also written as <png_dir>/<png_name>.png. */
cu_status cu_rp_figure(cu_rp *r, cu_chart *chart, double height_pt, const char *png_name, const char *caption,
                       cu_error *err);
/* Two charts side by side, one caption; PNGs <png_name>-a.png and -b.png. */
cu_status cu_rp_figure_pair(cu_rp *r, cu_chart *left, cu_chart *right, double height_pt, const char *png_name,
                            const char *caption, cu_error *err);
/* n (1..CU_RP_ROW_MAX) charts side by side in equal widths, one caption; chart k also as the
 * PNG <png_names[k]>.png (png_names NULL: none).  In a keep group (pdfdoc.h) the row may shrink
 * to min_height_pt so that the group fits its page. */
#define CU_RP_ROW_MAX 3
cu_status cu_rp_figure_row(cu_rp *r, cu_chart *const *charts, const char *const *png_names, int n, double height_pt,
                           double min_height_pt, const char *caption, cu_error *err);
/* The heading of a section (level 1) at the top of a new page (no page when already at the top). */
cu_status cu_rp_section_start(cu_rp *r, const char *title, cu_error *err);
/* A table with its caption above it ("Table N -- caption"). */
cu_status cu_rp_table_block(cu_rp *r, const cu_table *t, const char *caption, cu_error *err);
cu_status cu_rp_para(cu_rp *r, cu_error *err, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
cu_status cu_rp_note(cu_rp *r, cu_error *err, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* Template options of a section: a string (or dflt), a bool (or dflt). */
const char *cu_rp_opt_text(const cu_ynode *sec, const char *key, const char *dflt);
int cu_rp_opt_bool(const cu_ynode *sec, const char *key, int dflt);

/* ---- shared pieces of sections ---------------------------------------------------------- */

/* "+4.51 g (7.5 %)": a criterion's margin (report_summary.c). */
void cu_rp_margin_text(char *buf, size_t size, const cu_rp_crit *c);
/* The two parts of it: "+4.51 g" and "+7.5 %" ("n/a" when unknown). */
void cu_rp_margin_abs(char *buf, size_t size, const cu_rp_crit *c);
void cu_rp_margin_rel(char *buf, size_t size, const cu_rp_crit *c);
/* "55.49 ± 0.012 g": a criterion's value with its error bar when known. */
void cu_rp_value_text(char *buf, size_t size, const cu_rp_crit *c);
/* Input files with their SHA-256: the run's (from the results) and the report's own
 * (report_cover.c).  NULL on failure (err set). */
cu_table *cu_rp_inputs_table(cu_rp *r, cu_error *err);

/* ---- number formatting (report_data.c) -------------------------------------------------- */

/* v with sig significant digits, no exponent for 1e-4 <= |v| < 1e7 ("55.5", "0.470",
 * "1.35e-10"); "n/a" for NaN, "unbounded" for infinity. Returns buf. */
char *cu_rp_num(char *buf, size_t size, double v, int sig);
/* A unit as written in data files ("m^2", "m/s^2") with superscripts ("m²"); owned by r. */
const char *cu_rp_unit(cu_rp *r, const char *unit);
/* v with a fixed number of decimals ("n/a" for NaN). */
char *cu_rp_fix(char *buf, size_t size, double v, int decimals);
/* in with every space a no-break space (U+00A0): a figure and its unit ("16.573 m/s",
 * "\xe2\x89\xa4 80.0 g") are then one word that a narrow table cell shrinks rather than wraps apart
 * (textbreak.h breaks lines at ASCII spaces only).  Returns out. */
char *cu_rp_glue(char *out, size_t size, const char *in);

#endif
