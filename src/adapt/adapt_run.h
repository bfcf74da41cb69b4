/* adapt_run.h -- `cushion adapt` as a library call: the settings table, the maps and the
 * sensitivity studies of an adaptation case, on a pool of threads.
 *
 * Every task (one adaptation area, the passive reference, one map point, one sensitivity
 * point) has its own workspace and writes only its own slot; nothing is reduced across tasks.
 * The results are therefore identical, bit for bit, for any number of threads.
 */
#ifndef CU_ADAPT_RUN_H
#define CU_ADAPT_RUN_H

#include <stdio.h>

#include "adapt.h"
#include "adapt_case.h"
#include "adapt_table.h"
#include "error.h"

/* Called under a lock after each finished task: done of total in the stage named. */
typedef void (*cu_adapt_progress_fn)(void *ctx, const char *stage, int done, int total);

/* Run n tasks fn(ctx, i) on up to jobs threads; the first failure (lowest index among those
 * that ran) is reported.  jobs <= 1 runs in the calling thread. */
typedef cu_status (*cu_adapt_task_fn)(void *ctx, int i, cu_error *err);
cu_status cu_adapt_parallel(int n, int jobs, cu_adapt_task_fn fn, void *ctx, const char *stage,
                            cu_adapt_progress_fn progress, void *progress_ctx, cu_error *err);

/* The table: every area's robust setting (Eq. 3) and the passive reference, then the inspector's
 * sampler on it (docs/adaptation.md).  The areas share their runs (adapt_memo.h): overlapping
 * boxes sample common points, and each is run once. */
cu_status cu_adapt_compute_table(const cu_adapt_case *c, cu_adapt_table *t, int jobs, cu_adapt_progress_fn progress,
                                 void *progress_ctx, cu_error *err);

/* What a stage really cost (timing and counts for `make bench`, never in a file: the files count
 * the runs each result rests on, the same for any number of threads). */
typedef struct {
    long sims_run;     /* simulations made, each shared run once (-1: not known) */
    double cpu_s;      /* CPU of the process during the stage, all threads */
    double critical_s; /* the calling thread's CPU outside the pools plus each pool's busiest thread
                        * and the table memo's waits for a run another thread was making (none
                        * measured: neighbours sharing runs are tasks apart): how long the stage
                        * takes on an idle machine with that many cores */
} cu_adapt_cost;

/* The runs of the case's own scene (its base scene, limits and loop settings) shared by the
 * stages of one adaptation run: the maps' points and the sensitivity studies' base reality
 * repeat runs of the table and of each other (SP 16 5x5: 945 of 6950 runs of that scene after
 * the table's own sharing).  Free it with cu_adapt_memo_free (adapt_memo.h) after the last stage;
 * NULL when out of memory (then nothing is shared, the results are the same). */
struct cu_adapt_memo *cu_adapt_case_memo_alloc(void);

/* cu_adapt_compute_table with its runs shared through memo (NULL: among its own areas only) and
 * its cost in *cost (may be NULL). */
cu_status cu_adapt_compute_table_shared(const cu_adapt_case *c, cu_adapt_table *t, int jobs,
                                        cu_adapt_progress_fn progress, void *progress_ctx, struct cu_adapt_memo *memo,
                                        cu_adapt_cost *cost, cu_error *err);

/* Maps on an nm x nv grid over the domain; arrays indexed [j * nm + i] at (mass[i], vel[j]). */
typedef struct {
    int nm, nv;
    double *mass_kg, *vel_m_s;
    double *passive_force_N, *passive_accel_g, *passive_clearance_m;
    int *passive_ok;                  /* no ground contact (margin) and no tip-over */
    double *optimal_area_m2, *optimal_opening, *optimal_force_N, *optimal_accel_g;
    int *optimal_feasible, *optimal_gov;
    double *robust_area_m2, *robust_opening, *robust_force_N, *robust_accel_g, *robust_clearance_m;
    int *robust_ok, *robust_area;     /* constraints hold; the area Eq. 4 chose */
    double *optimal_reduction, *robust_reduction; /* 1 - F / F_passive (clip force) */
    double *closed_force_N, *closed_accel_g;      /* vents closed (A_min): a second reference */
    double *optimal_reduction_closed;             /* 1 - F_optimal / F_closed */
    long sims;
    cu_adapt_cost cost;                           /* what the maps cost (sims_run = sims unless shared) */
} cu_adapt_maps;

cu_status cu_adapt_compute_maps(const cu_adapt_case *c, const cu_adapt_table *t, int jobs,
                                cu_adapt_progress_fn progress, void *progress_ctx, cu_adapt_maps *maps, cu_error *err);
/* ... with the runs shared through memo (cu_adapt_case_memo_alloc; NULL: none) */
cu_status cu_adapt_compute_maps_shared(const cu_adapt_case *c, const cu_adapt_table *t, int jobs,
                                       cu_adapt_progress_fn progress, void *progress_ctx, struct cu_adapt_memo *memo,
                                       cu_adapt_maps *maps, cu_error *err);
void cu_adapt_maps_free(cu_adapt_maps *m);

/* One sensitivity study: the case's assumption (base) against an alternative (alt): the
 * impactor's shape (paper Sec. 4.2) or the impact point (Sec. 4.3).  On an nm x nv grid: the
 * optimal vent for each, and what happens when the setting made for one meets the other. */
typedef struct {
    double area_base_m2, area_alt_m2;      /* Eq. 2 optimum under each assumption */
    int feasible_base, feasible_alt;
    double force_base_N, force_alt_N;      /* clip force at its own optimum */
    double passive_base_N, passive_alt_N;  /* clip force with the passive vent, each reality */
    /* reality base, setting made for alt / reality alt, setting made for base */
    cu_adapt_eval wrong_on_base, wrong_on_alt;
} cu_adapt_sens_point;

typedef struct {
    char what[16];                         /* "impactor" or "position" */
    char base_label[128], alt_label[128];
    int nm, nv;
    double *mass_kg, *vel_m_s;
    cu_adapt_sens_point *pt;               /* [j * nm + i] */
    long sims;
    cu_adapt_cost cost;                    /* what the study cost (sims_run = sims unless shared) */
} cu_adapt_sens;

cu_status cu_adapt_compute_sensitivity(const cu_adapt_case *c, const cu_adapt_table *t, int alt_position, int jobs,
                                       cu_adapt_progress_fn progress, void *progress_ctx, cu_adapt_sens *s,
                                       cu_error *err);
/* ... with the base reality's runs shared through memo (NULL: none) */
cu_status cu_adapt_compute_sensitivity_shared(const cu_adapt_case *c, const cu_adapt_table *t, int alt_position,
                                              int jobs, cu_adapt_progress_fn progress, void *progress_ctx,
                                              struct cu_adapt_memo *memo, cu_adapt_sens *s, cu_error *err);
void cu_adapt_sens_free(cu_adapt_sens *s);

/* The companion JSON for the dossier (docs/adaptation.md): the areas, the maps and the studies.
 * maps and sens (n_sens of them) may be NULL / 0. */
void cu_adapt_write_json(FILE *fp, const cu_adapt_table *t, const char *table_sha256, const cu_adapt_maps *maps,
                         const cu_adapt_sens *sens, int n_sens);
void cu_adapt_write_maps_csv(FILE *fp, const cu_adapt_maps *m);
void cu_adapt_write_sens_csv(FILE *fp, const cu_adapt_sens *sens, int n_sens, const cu_adapt_limits *lim);

/* Human-readable summaries for stdout. */
void cu_adapt_print_table(FILE *fp, const cu_adapt_table *t);
void cu_adapt_print_maps(FILE *fp, const cu_adapt_maps *m);
void cu_adapt_print_sensitivity(FILE *fp, const cu_adapt_sens *s, const cu_adapt_limits *lim);

#endif
