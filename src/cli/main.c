/* main.c -- the cushion program: dispatches to the verbs (src/cli/cmd_*.c). */
#include <gsl/gsl_errno.h>
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "fsutil.h"
#include "version.h"

typedef struct {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *summary;
    const char *usage; /* shown by `cushion help VERB` */
} verb;

static const verb verbs[] = {
    {"simulate", cu_cmd_simulate, "run one scene and print its impact metrics",
     "usage: cushion simulate SCENE.yaml [--json FILE|-] [--csv FILE] [--out DIR] [--no-error-bars]\n"
     "\n"
     "Runs the lumped cushion model for the scene (docs/input.md for the YAML keys) and prints a\n"
     "summary; every deciding figure carries its numerical error (a re-run at rtol/100, half the\n"
     "step cap and half the sampling interval, plus a sampling bound and a tolerance floor,\n"
     "docs/model.md; --no-error-bars skips the re-run).  --json writes the result object\n"
     "(\"-\" for stdout), --csv the time series (t, x, v, a_g, F, F_ground, p per chamber,\n"
     "clearance); --out DIR puts result.json and timeseries.csv there.  Files are written\n"
     "atomically.  Exit 0 ok, 2 bad input, 3 solver failure.\n"},
    {"metrics", cu_cmd_metrics, "impact metrics of a measured or exported time history",
     "usage: cushion metrics FILE.csv [--column NAME] [--unit g|m/s^2|N|kN --mass M] [--gravity G]\n"
     "                       [--cfc CLASS [--cfc-pad KIND]] [--clip-curve] [--json FILE|-]\n"
     "\n"
     "Reads a CSV time history (first column time, in s unless its header says ms or us) and prints\n"
     "peak, continuous and cumulative 3 ms clips, HIC15 and HIC36, exact for the piecewise-linear\n"
     "signal (docs/metrics.md).  A force column (--unit N) needs --mass.  --cfc filters first with\n"
     "the SAE J211 / ISO 6487 channel frequency class (60, 180, 600, 1000; docs/cfc.md);\n"
     "--clip-curve adds the clip level for every duration up to 150 ms.\n"},
    {"convergence", cu_cmd_convergence, "numerical error against run time for every solver and tolerance",
     "usage: cushion convergence SCENE.yaml [--methods LIST] [--tolerances LIST] [--repeat N] [--out DIR]\n"
     "\n"
     "Computes a reference at rtol 1e-12 and a 0.1 ms step cap (confirmed by a second method), then\n"
     "for every method (default: all seven GSL steppers) and tolerance (default 1e-3 ... 1e-12) the\n"
     "minimum run time of N repeats (default 3) after a warm-up, steps, right-hand-side\n"
     "evaluations, the error of every deciding figure and the energy residual.  Writes\n"
     "convergence.json, convergence.csv and work-precision.png to DIR (default out/<scene>).\n"
     "Exit 1 when the reference is not confirmed.  On a terminal a progress bar with the time left\n"
     "goes to stderr.\n"},
    {"certify", cu_cmd_certify, "run a standard's test matrix on a cushion: fail-safe verdicts", "usage: cushion certify CASE.yaml [--jobs N] [--out DIR] [--json FILE|-] [--quiet] [--pdf]\n\nRuns every scene of the standard's test matrix named by the case file (docs/certify.md) with\nerror bars and decides each: PASS only when every deciding criterion holds by more than its\nnumerical error, FAIL when violated beyond it, INCONCLUSIVE otherwise (also when a run did not\nfinish or its energy audit fails).  --jobs N runs N scenes in parallel (results identical for\nany N).  Writes results.json, results.csv and timing.json to DIR (default out/<case directory>-<case file name>);\n--json also writes the results to FILE (\"-\": stdout, the table goes to stderr); --quiet prints\nno table; --pdf adds the dossier (cushion report).  All files or none (README, Promises).\nWith an uncertainty block, a progress bar with the time left goes to stderr when it is a terminal.\nExit 0 PASS, 1 FAIL or INCONCLUSIVE, 2 bad input, 3 solver failure, 4 an output could not be written.\n"},
    {"adapt", cu_cmd_adapt, "robust adaptive vent settings table (paper Eq. 2-4)", "usage: cushion adapt CASE.yaml [--areas KxL] [--jobs N] [--out DIR] [--no-maps] [--no-sensitivity] [--quiet] [--pdf]\n\nComputes the passive reference, the robust vent setting of every adaptation area (Eq. 3; the\nlookup rule is Eq. 4), the maps passive vs optimal (Eq. 2) vs robust and the sensitivity studies\nof the case (docs/adaptation.md).  Writes adaptation.yaml (the settings table), adaptation.json,\nmaps.csv and sensitivity.csv to DIR (default out/<case directory>-<case file name>).  --jobs N\nthreads (results identical for any N); a progress bar on stderr when it is a terminal.  Exit 0 ok,\n1 an area has no safe setting, 2 bad input.  --pdf adds dossier.pdf and the fire-service\nplacard.pdf.\n"},
    {"verify", cu_cmd_verify, "check a settings table independently (the inspector)", "usage: cushion verify TABLE.yaml --cushion FILE [--case CASE.yaml] [--standard FILE] [--grid N] [--local-evaluations N] [--jobs N] [--out DIR] [--json FILE|-] [--quiet] [--pdf]\n\nChecks every area of the table with its stated vent setting, independently of how the table was\nmade: an N x N grid (default 7) over its enlarged box refined by a compass search of its own, for\nthe worst clip acceleration, the smallest clearance and stability margin, re-run with error bars;\nPASS, FAIL or INCONCLUSIVE per area.  A table made over a parameter box is checked at every\nparameter point of the box (nominal, grid, the points adapt's local search added) with the\ncushion of that point, then searched between them by the inspector's own local search from\nits worst points (--local-evaluations N per quantity; default the box's robust.local_evaluations,\nat least 24; 0: none); --case CASE.yaml takes the box, the calibrated model and the cushion file\nfrom the adaptation case instead (--cushion may then be left out), and FAILs a table whose box\nis not the case's.  Also: the areas cover the domain without gaps, the cushion\nfile's SHA-256 matches the table's, the overlap rule (Eq. 4) is safe, the table does not understate\nits worst cases.  Limits: the standard's when --standard is given, else the table's.  Writes\nverification.json to DIR (default: the table's directory); --pdf adds verification.pdf (the\ninspector's report).  Exit 0 PASS, 1 otherwise, 2 bad input.  On a terminal a progress bar\nwith the time left goes to stderr.\n"},

    {"lookup", cu_cmd_lookup, "the vent setting for an estimated jumper, from a settings table", "usage: cushion lookup --table TABLE.yaml --mass M (--height H | --velocity V) [--from-wall D] [--json]\n\nPrints the vent setting (opening and area) for the estimated mass and drop height (or impact\nspeed), the adaptation areas the estimate falls in (the smallest vent among them is used, paper\nEq. 4) and the predicted clip acceleration, clearance and stability margin at the estimate and at\nthe worst case within the table's estimation errors.  No simulation: the table alone.  An estimate\noutside the table's domain, or an impact point other than the table's (--from-wall, 0.1 m\ntolerance), is refused with the safe fallback.  Exit 0 ok, 1 refused, 2 bad input.\n"},
    {"calibrate", cu_cmd_calibrate, "fit the model to drop tests, rate it (ISO/TS 18571)", "usage: cushion calibrate CASE.yaml [--fit LIST] [--per-record] [--out DIR] [--threads N] [--pdf]\n\nFits exhaust_scale (default) or the listed parameters (exhaust_scale, vent_cd, leakage_area,\nbulkhead_cd, funnel_slope) to all drop tests of the validation case jointly, prints the values\nwith 95 % confidence intervals and the ISO/TS 18571 ratings; --per-record also fits each test\nalone and warns when those estimates fall outside the joint interval (model-form error); writes <stem>.json,\n<stem>-cushion.yaml and <stem>-overlay/*.csv to DIR (default out/<case directory>); --pdf adds\n<stem>.pdf, the dossier with the validation section.  See docs/validation.md.\nExit 0 ok, 2 bad input, 3 solver failure.  On a terminal a progress bar with the time left goes\nto stderr.\n"},
    {"report", cu_cmd_report, "the PDF dossier of a run (templates/*.yaml)", "usage: cushion report RESULTS.json [--template FILE|NAME] [--out FILE] [--png DIR] [--with FILE]... [--date DATE|now] [--no-discover]\n\nWrites the PDF dossier of the results (default: dossier.pdf next to them) with the sections\nthe template names (default templates/manufacturer-dossier.yaml; NAME: a bundled template such\nas inspector-verification or fire-service-placard); a section whose data the run did not\ncompute is left out.  --with adds companion JSON (convergence, adaptation, validation); files\nof those names next to the results are read too unless --no-discover.  --png DIR writes every\nchart as a PNG.  --date sets the document date (default: from the template or the case;\n\"now\" = the clock).  Keys and data: docs/report.md.\n"},};
static const int n_verbs = (int)(sizeof verbs / sizeof verbs[0]);

int cu_cli_operand(const char *arg, const char **slot, const char *noun, char *msg, size_t size)
{
    if (arg[0] == '-' && arg[1]) {
        snprintf(msg, size, "unknown option '%s'", arg);
        return -1;
    }
    if (*slot) {
        snprintf(msg, size, "only one %s", noun);
        return -1;
    }
    *slot = arg;
    return 0;
}

int cu_cli_report_error(const cu_error *err)
{
    char buf[2048];
    cu_error_format(err, buf, sizeof buf);
    fprintf(stderr, "cushion: %s\n", buf);
    switch (err->status) {
    case CU_EINPUT:
        return 2;
    case CU_ESOLVER:
        return 3;
    case CU_EIO:
        return 4; /* apart from a FAIL (1): a run that could not write its outputs proved nothing */
    default:
        return 1;
    }
}

int cu_cli_report_staged(const cu_outset *set, cu_error *err)
{
    cu_outset_unstage(set, err);
    return cu_cli_report_error(err);
}

static void print_help(FILE *f)
{
    fprintf(f, "cushion %s -- safety certification calculator for pneumatic rescue cushions\n\n", CU_VERSION);
    fprintf(f, "usage: cushion VERB [ARGS]   (cushion help VERB for details)\n\nverbs:\n");
    for (int i = 0; i < n_verbs; i++)
        fprintf(f, "  %-12s %s\n", verbs[i].name, verbs[i].summary);
    fprintf(f, "\noptions: --help, --version\nexit status: 0 ok, 1 a check failed, 2 bad input or usage, 3 solver failure,\n"
            "             4 an output could not be written (no output of the run is left)\n");
}

static const verb *find_verb(const char *name)
{
    for (int i = 0; i < n_verbs; i++)
        if (strcmp(verbs[i].name, name) == 0)
            return &verbs[i];
    return NULL;
}

int main(int argc, char **argv)
{
    /* GSL's default handler aborts the process; the library checks every return code instead. */
    gsl_set_error_handler_off();
    /* an interrupted run removes its temporaries and staging directories (fsutil.h) */
    cu_cleanup_on_signals();
    if (argc < 2) {
        print_help(stderr);
        return 2;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        print_help(stdout);
        return 0;
    }
    if (!strcmp(argv[1], "--version")) {
        printf("cushion %s\n", CU_VERSION);
        return 0;
    }
    if (!strcmp(argv[1], "help")) {
        if (argc < 3) {
            print_help(stdout);
            return 0;
        }
        const verb *v = find_verb(argv[2]);
        if (!v) {
            fprintf(stderr, "cushion: unknown verb '%s'\n", argv[2]);
            return 2;
        }
        fputs(v->usage, stdout);
        return 0;
    }
    const verb *v = find_verb(argv[1]);
    if (!v) {
        fprintf(stderr, "cushion: unknown verb '%s' (cushion --help lists them)\n", argv[1]);
        return 2;
    }
    for (int i = 2; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(v->usage, stdout);
            return 0;
        }
    return v->run(argc - 1, argv + 1);
}
int cu_cli_whole(const char *s, long lo, long hi, int *out)
{
    char *end;
    if (!isdigit((unsigned char)*s))
        return -1;
    long v = strtol(s, &end, 10);
    if (*end || v < lo || v > hi)
        return -1;
    *out = (int)v;
    return 0;
}

