/* adapt.h -- optimal and robust vent settings of the adaptive cushion (paper Eq. 2-4).
 *
 * The vent area A (the only control) is chosen before the jump from an estimated mass m and
 * impact speed v.  Three problems, all over A in [A_min, A_max] of the cushion:
 *
 *   Eq. 2  optimal:  minimise F(A; m, v), the continuous 3 ms clip of the contact force, for a
 *                    known (m, v), subject to every deciding criterion: no ground contact
 *                    (clearance >= margin), no tip-over (stability margin >= margin, for scenes
 *                    that can tip) and the limits' clip acceleration <= the limit (the envelope
 *                    folded into it, adapt_case.h); at the final check each with its error bar.
 *   Eq. 3  robust:   minimise max over a box B = [m_lo, m_hi] x [v_lo, v_hi] of F(A; m, v),
 *                    subject to the constraints holding everywhere in B.
 *   passive:         Eq. 2 at the domain's worst case (heaviest mass, highest speed).
 *
 * Feasible set.  Clearance and tip-over are read with their physical structure: a larger vent lets
 * more air out, so the cushion is softer and the body goes deeper; clearance (and, in the
 * tip-over model, the stability margin) fall as A grows.  The feasible set is therefore taken
 * as the interval [A_min, A_ub], A_ub being the smallest vent area at which some constraint
 * fails (found by a scan from A_min upwards and bisection).  Where the model shows a vent that
 * is feasible again above a failing one (a body that bounces is declared "at rest" and its later
 * sinking is not simulated, see docs/adaptation.md), that vent is *not* used: every setting
 * chosen here is safe together with every smaller vent area.  The lookup rule (Eq. 4, the
 * smallest vent among overlapping areas) relies on exactly this.  The acceleration limit, which a
 * smaller vent does not keep, cuts candidates out of that interval, and in Eq. 3 it is held over
 * the larger box the lookup rule really serves (cu_adapt_robust's accel_box).  The setting is
 * finally moved to a printable opening that itself passes every check (cu_adapt_printed).
 *
 * Method (docs/adaptation.md explains why it finds the global optimum): a coarse scan of A
 * brackets the minimum of the objective over [A_min, A_ub]; NLopt's COBYLA refines around the
 * best scan points in the auxiliary-variable form (minimise t subject to F_s(A) <= t for every
 * sample point s, and the constraints as inequality constraints); the best feasible point is
 * tracked here (COBYLA in NLopt 2.7.1 returns the last point it evaluated) and re-checked
 * against every sample point afterwards.  For Eq. 3 the samples come from an exchange method:
 * start with a 3 x 3 sample of B, solve, search B for the worst case at the candidate vent
 * (a grid refined by NLopt's BOBYQA for each worst-case quantity), add what is worse than the
 * samples, repeat until the search finds nothing worse.
 *
 * Loops run the solver at a looser setting (opts.inner_*); the worst points of every result are
 * re-checked at the scene's own tolerance with error bars (errest.h).  A workspace caches every
 * simulation it ran and is used by one thread.
 */
#ifndef CU_ADAPT_H
#define CU_ADAPT_H

#include <stddef.h>

#include "config.h"
#include "error.h"

/* What a setting must satisfy; filled from a standard (or an adaptation case's `limits:`). */
typedef struct {
    double accel_limit_g;      /* deciding limit on the 3 ms clip of the body acceleration; INFINITY: none */
    int clip_cumulative;       /* 1: the limit applies to the cumulative clip, 0: continuous */
    double clip_duration_s;    /* duration of that clip (3 ms in DIN 14151-3; the objective is always 3 ms) */
    double clearance_margin_m; /* smallest clearance allowed between the body and the ground */
    double stability_margin;   /* smallest stability margin allowed (tip-over model), scenes that can tip */
    double gravity_m_s2;       /* the standard's g (unit of the acceleration limit) */
} cu_adapt_limits;

void cu_adapt_limits_default(cu_adapt_limits *l); /* no accel limit, continuous 3 ms, 0 m, 0, 9.81 */

typedef struct {
    int scan_points;         /* vent levels of the coarse scan over [A_min, A_max] (>= 3) */
    int bisect_steps;        /* bisection steps on the feasibility boundary */
    int inner_grid;          /* n x n grid of the worst-case search in a box (2..CU_ADAPT_GRID_MAX) */
    int inner_maxeval;       /* BOBYQA evaluations per worst-case quantity */
    int local_maxeval;       /* COBYLA evaluations per refinement */
    int max_rounds;          /* exchange rounds of the robust problem */
    double xtol;             /* tolerance on A as a fraction of A_max - A_min */
    double ftol_rel;         /* a worst case found in the box counts as new when it beats the samples by this */
    double inner_rtol;       /* solver tolerance inside the loops (never tighter than the scene's) */
    double inner_max_step_s; /* solver step cap inside the loops (never smaller than the scene's) */
    double inner_sample_s;   /* dense resampling interval inside the loops */
    int final_check;         /* 1: re-check the worst points at the scene's settings with error bars */
    double actuator_tol_m2;  /* the vents may open this much more than set: constraints are held at A + tol */
    double refine_res;       /* > 0, figures only (the maps and the studies, CU_ADAPT_FIGURE_RES): the
                              * refinement resolves the vent to this fraction of the range (never finer
                              * than xtol) and runs vents on a grid a quarter of it apart; 0 (default,
                              * a table's settings): to xtol, vents anywhere */
} cu_adapt_opts;

/* The resolution of the figures' refinement (the maps' and the sensitivity studies' Eq. 2), as a
 * fraction of the vent range: where the minimum is interior the clip force is flat to the loops'
 * noise over it, where a constraint decides the bisection's boundary (to xtol) is the answer
 * (docs/adaptation.md, "Speed").  A table's settings are refined to xtol (refine_res 0). */
#define CU_ADAPT_FIGURE_RES 5e-4

void cu_adapt_opts_default(cu_adapt_opts *o);

#define CU_ADAPT_GRID_MAX 9

typedef enum { CU_ADAPT_INNER = 0, CU_ADAPT_FINAL = 1 } cu_adapt_level;

/* One simulation of the base scene at (A, m, v). */
typedef struct {
    double area_m2, mass_kg, velocity_m_s;
    int level;                 /* cu_adapt_level */
    cu_status status;          /* CU_OK, or the simulation failed (counts as violating everything) */
    double clip_force_N;       /* continuous 3 ms clip of the contact force: the objective */
    double clip_accel_g;       /* the limits' clip (kind, duration) of the acceleration, in the limits' g */
    double peak_accel_g;       /* limits' g */
    double clearance_m;        /* smallest clearance; 0 at ground contact */
    double stability_margin;   /* NaN when the scene cannot tip */
    int ground_contact;
    int end;                   /* cu_end_reason */
    int clear_ok, tip_ok;      /* the constraints hold at this point */
    int accel_ok;              /* clip_accel_g <= the limit (1 without a limit) */
    /* error bars, FINAL level only (NaN at INNER) */
    double err_force_N, err_accel_g, err_clearance_m, err_stability;
    int consistent;            /* FINAL: the check run ended the same way */
} cu_adapt_eval;

/* Criteria a setting can violate (bit flags of the `violated` members and the table's list). */
enum {
    CU_VIOL_GROUND = 1,    /* ground contact (or a run that did not finish) */
    CU_VIOL_CLEARANCE = 2, /* clearance below the margin */
    CU_VIOL_TIP = 4,       /* stability margin below its limit */
    CU_VIOL_ACCEL = 8,     /* clip acceleration above the limit (the envelope folds into it, adapt_case.c) */
    CU_VIOL_OVERLAP = 16   /* a smaller vent the lookup rule hands to this area's estimates fails in its box */
};
#define CU_VIOL_COUNT 5
const char *cu_adapt_viol_name(int bit_index); /* "ground_contact", ..., "clip_acceleration", "overlap_rule" */


/* "clearance_margin, clip_acceleration" ("" for none). */
void cu_adapt_viol_text(int bits, char *buf, size_t size);

/* The printed setting: the opening in per cent with `digits` decimals, exactly the vent area
 * of the result (area = A_min + percent / 100 (A_max - A_min)); chosen so that this printed value
 * itself keeps every constraint (docs/adaptation.md, "Rounding toward the safe side"). */
typedef struct {
    int ok;                    /* a printable setting passed the checks; 0: "no safe setting" */
    int digits;                /* decimals of the per cent value, 0..CU_ADAPT_PRINT_DIGITS_MAX */
    double percent;            /* a multiple of 10^-digits */
} cu_adapt_printed;
#define CU_ADAPT_PRINT_DIGITS_MAX 3
/* "42 %" / "41.9 %" into buf. */
void cu_adapt_printed_text(const cu_adapt_printed *p, char *buf, size_t size);

/* What decided a setting. */
typedef enum {
    CU_GOV_OBJECTIVE = 0, /* an interior minimum of the (worst-case) clip force */
    CU_GOV_GROUND,        /* the largest vent without ground contact */
    CU_GOV_CLEARANCE,     /* the largest vent keeping the clearance margin */
    CU_GOV_TIP,           /* the largest vent without tip-over (stability margin) */
    CU_GOV_OPEN,          /* the vents fully open: no constraint reached */
    CU_GOV_CLOSED,        /* the vents closed: the force grows with the vent area */
    CU_GOV_INFEASIBLE,    /* no vent area satisfies the constraints (even A_min fails) */
    CU_GOV_COUNT
} cu_adapt_gov;

const char *cu_adapt_gov_name(cu_adapt_gov g);             /* "ground_contact", ... */
int cu_adapt_gov_from_name(const char *name, cu_adapt_gov *g); /* 0 ok, -1 unknown */

typedef struct {
    double m_lo, m_hi, v_lo, v_hi; /* kg, m/s */
} cu_adapt_box;

typedef struct cu_adapt_ws cu_adapt_ws;

/* base: the scene whose cushion, impactor shape, position, ground and solver are used; its
 * mass, drop and vent setting are replaced at every evaluation.  NULL when out of memory. */
cu_adapt_ws *cu_adapt_ws_alloc(const cu_scene *base, const cu_adapt_limits *lim, const cu_adapt_opts *opts);
void cu_adapt_ws_free(cu_adapt_ws *w); /* NULL is allowed */
long cu_adapt_ws_sims(const cu_adapt_ws *w);  /* simulations run by this workspace so far */
const cu_scene *cu_adapt_ws_base(const cu_adapt_ws *w);

/* Share the runs of w with every other workspace given the same memo (adapt_memo.h; NULL: stop
 * sharing): they must have been made with the same base scene, limits and options, since a run
 * is looked up by (A, m, v, level) alone.  The memo must outlive the runs of w. */
struct cu_adapt_memo;
void cu_adapt_ws_share(cu_adapt_ws *w, struct cu_adapt_memo *memo);

/* Evaluate (cached: the same arguments never simulate twice).  Only memory exhaustion is an
 * error; a failed simulation is reported in out->status. */
cu_status cu_adapt_evaluate(cu_adapt_ws *w, double area_m2, double mass_kg, double velocity_m_s,
                            cu_adapt_level level, cu_adapt_eval *out, cu_error *err);

/* ---- Eq. 2 and the passive reference ------------------------------------------------------ */

typedef struct {
    double area_m2, opening;   /* opening = (A - A_min) / (A_max - A_min), 0 for a fixed vent */
    int feasible;              /* 0: even A_min violates a constraint (area_m2 = A_min then) */
    cu_adapt_gov governing;
    double bound_m2;           /* A_ub, the largest safe vent area (A_max when no constraint is reached) */
    cu_adapt_eval at;          /* inner-level evaluation at the optimum */
    cu_adapt_eval final;       /* scene-level evaluation with error bars (opts.final_check) */
    cu_adapt_eval final_con;   /* the same at A + actuator tolerance, where the constraints are held */
    int final_safe;            /* final_con keeps the constraints, final the acceleration limit, error bars included */
    int backoffs;              /* steps the setting was moved to pass the final check */
    int violated;              /* CU_VIOL_* bits at the setting (0 when feasible) */
    long sims;                 /* simulations this call ran */
} cu_adapt_optimum;

cu_status cu_adapt_optimal(cu_adapt_ws *w, double mass_kg, double velocity_m_s, cu_adapt_optimum *r,
                           cu_error *err);

/* ---- Eq. 3 ----------------------------------------------------------------------------- */

typedef struct {
    double value;              /* at the scene's settings when final-checked, else inner level */
    double error;              /* error bar (NaN without final check) */
    double mass_kg, velocity_m_s;
    int end;                   /* end reason of that simulation */
} cu_adapt_worst;

typedef struct {
    cu_adapt_box box;
    cu_adapt_box accel_box;    /* where the acceleration limit must hold: box enlarged once more (Eq. 4) */
    double area_m2, opening;
    int feasible, converged, rounds;
    cu_adapt_gov governing;
    double bound_m2;
    cu_adapt_worst force;      /* max clip force in the box, N */
    cu_adapt_worst accel;      /* max clip acceleration (limits' clip and g) */
    cu_adapt_worst clearance;  /* min clearance, m */
    cu_adapt_worst stability;  /* min stability margin; value NaN when the scene cannot tip */
    int samples;               /* sample points of the final discrete problem */
    /* where the safe interval ends (boundary_found = 0: nothing fails up to A_max) */
    int boundary_found;
    double boundary_fail_m2;   /* smallest vent area found to fail ... */
    double boundary_mass_kg, boundary_velocity_m_s; /* ... and the point where it fails */
    int final_safe;            /* the final check passed (error bars included) */
    int backoffs;              /* steps the setting was moved (down for clearance, up for acceleration) */
    int violated;              /* CU_VIOL_* bits at the setting (0 when feasible): the least-bad setting's */
    cu_adapt_printed printed;  /* the setting as printed (placard, lookup, dossier) */
    /* the worst-case search grid at the chosen vent (inner level), [i mass][j velocity] */
    int grid_n;
    double grid_mass_kg[CU_ADAPT_GRID_MAX], grid_velocity_m_s[CU_ADAPT_GRID_MAX];
    double grid_force_N[CU_ADAPT_GRID_MAX][CU_ADAPT_GRID_MAX];
    double grid_accel_g[CU_ADAPT_GRID_MAX][CU_ADAPT_GRID_MAX];
    double grid_clearance_m[CU_ADAPT_GRID_MAX][CU_ADAPT_GRID_MAX];
    double grid_stability[CU_ADAPT_GRID_MAX][CU_ADAPT_GRID_MAX];
    long sims;
} cu_adapt_robust_result;

/* accel_box (NULL: box) is where the acceleration limit must hold: the lookup rule hands this
 * setting to every estimate in box, so true values lie up to one more estimation error outside
 * it (docs/adaptation.md, "The acceleration limit and Eq. 4"); the other constraints and the
 * objective are over box. */
cu_status cu_adapt_robust(cu_adapt_ws *w, const cu_adapt_box *box, const cu_adapt_box *accel_box,
                          cu_adapt_robust_result *r, cu_error *err);

/* The worst case over box at a fixed vent area (the inner problem of Eq. 3): an n x n grid
 * (opts.inner_grid) refined by BOBYQA for each quantity, at the inner level; the acceleration
 * also over r->accel_box when that is set and larger.  Fills the worst-case and grid members of
 * r (area_m2 is set to A); nothing else. */
cu_status cu_adapt_worst_case(cu_adapt_ws *w, double area_m2, const cu_adapt_box *box,
                              cu_adapt_robust_result *r, cu_error *err);

/* Hook for the table over parameter uncertainty (adapt_uncert.c): adapt's own check of a given
 * setting A -- the worst-case search over box (the acceleration over accel_box, NULL: box) and
 * the re-run of the worst points at the scene's settings with error bars.  r is reset and gets
 * the worst cases and grids; *viol the CU_VIOL_* bits (0: the setting holds). */
cu_status cu_adapt_check_setting(cu_adapt_ws *w, double area_m2, const cu_adapt_box *box, const cu_adapt_box *accel_box,
                                 cu_adapt_robust_result *r, int *viol, cu_error *err);

/* The vent area of a printed opening (per cent of [A_min, A_max]); the one formula adapt, verify
 * and lookup share, so a printed value and its area agree bit for bit. */
double cu_adapt_printed_area(const cu_cushion *c, double percent);

/* Opening fraction of a vent area on this cushion. */
double cu_adapt_opening(const cu_cushion *c, double area_m2);

/* Node i of n >= 2 evenly spaced over [lo, hi], the last one hi exactly (no rounding of
 * lo + (hi - lo)): the grids of the worst-case searches, the inspector and the maps. */
double cu_adapt_grid_value(double lo, double hi, int i, int n);

/* The case's scene at one evaluation point: *base with vent area A_m2, impactor mass m_kg and
 * impact speed v_m_s (a velocity drop), no outputs.  s may be base. */
void cu_adapt_scene_at(const cu_scene *base, double A_m2, double m_kg, double v_m_s, cu_scene *s);

#endif
