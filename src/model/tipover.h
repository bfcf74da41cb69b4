/* tipover.h -- dynamic stability of the cushion under an impact (docs/model.md, Sec. 11).
 *
 * A second pass over the dense samples of the impact: the cushion (fabric, frame, valves and the
 * gas it contains) is a rigid body that can rotate about the base edge P towards which the
 * impact point lies, and whose base can slide along the (possibly sloped) ground.  Moments are
 * taken about P, in the frame of the ground plane, positive when they tilt the cushion over P:
 *
 *   I_P dw/dt = F_t Y(th) - F_n X(th) + M g r_G sin(th + a - phi_G) + M_trip,    th >= 0
 *
 *   contact point (d, h) in the body (d inwards from P, h above the base): X = d cos th - h sin th,
 *   Y = d sin th + h cos th; F_n the contact force normal to the ground plane, F_t the friction
 *   of the sliding jumper along it; r_G, phi_G the centre of mass's distance from P and its angle
 *   from the normal; M_trip the inertial moment of a decelerating sliding base (safe side only).
 *
 * After the impact record the rotation is followed with the jumper resting at the last contact
 * point (or, after a rebound, with whichever of "jumper present" / "absent" tilts more) until the
 * cushion is back on its base, or has passed the tilt of no return th_nr (where the static loads
 * stop restoring: tipped).  Margin = 1 - th_max / th_nr (> 0 safe).
 */
#ifndef CU_TIPOVER_H
#define CU_TIPOVER_H

#include <stddef.h>

#include "config.h"
#include "error.h"
#include "geom.h"

/* the relative resolution of the load factor's search (cu_tip_load_factor) */
#define CU_TIP_LAMBDA_RTOL 1e-6

/* tilt history kept in the result (impact and the tail after it, resampled uniformly in time) */
#define CU_TIP_HIST_N 200

typedef struct {
    int applicable;          /* 0: central impact, level ground, no horizontal speed: cannot tip */
    double min_margin;       /* stability margin: min(1 - 1 / load_factor, tilt_margin); <= 0: tips */
    double load_factor;      /* smallest factor on the destabilising actions that tips it (inf: none does) */
    int load_factor_runs;    /* rigid-body runs its search took (cost; not a figure) */
    double tail_excess_J;    /* where the tail became conservative: kinetic energy beyond the
                              * barrier to th_nr (docs/model.md Sec. 11.3; NaN: it never did) */
    int tail_energy_tips;    /* the energy test there (the load-factor search's rule) says it tips */
    double lift_factor;      /* below this factor the base cannot even lift (restoring / destabilising at th = 0) */
    double tilt_margin;      /* 1 - max tilt / tilt of no return under the real loads (0 if undecided) */
    double t_min_margin_s;   /* time of the largest tilt */
    int tipped;              /* the tilt reached the tilt of no return */
    double tip_time_s;       /* when; NaN if never */
    int undecided;           /* the tail ran out of time before the cushion settled or fell: margin <= 0 */
    double max_tilt_rad, max_tilt_rate_rad_s;
    double no_return_tilt_rad;
    int slid;                /* the base slipped on the ground */
    double slide_time_s;     /* first slip; NaN if never */
    double slide_distance_m; /* how far the base slid (to the end of the tail) */
    double jumper_stick_time_s; /* the jumper's friction has taken its tangential speed; NaN if never */
    double end_time_s;       /* end of the tail */
    double tail_step_s;      /* the RK4 step after the record (and across a free-flight gap) */
    /* the inflated structure (Sec. 11): the side walls carry the moment about the base centre in
     * tension; wall margin 1 - demand / wrinkling moment, its minimum over the impact */
    double min_wall_margin;
    double t_min_wall_margin_s;
    int on_tube;             /* the impact point lies on the frame tube: the load acts there */
    /* neglected coupling: the top's normal speed from the rotation over the impact speed */
    double coupling_rel;
    int n_hist;
    double hist_t_s[CU_TIP_HIST_N], hist_tilt_rad[CU_TIP_HIST_N], hist_rate_rad_s[CU_TIP_HIST_N];
} cu_tip_result;

/* The rigid body and its ground, about the pivot edge. */
typedef struct {
    double half_base_m;         /* B/2: from the pivot edge to the base centre, across the edge */
    double com_height_m;        /* h_G of the structure's centre of mass above the base */
    double mass_kg;             /* structure (fabric, frame, valves): its weight restores */
    double slide_mass_kg;       /* structure + contained gas: inertia of the base's sliding */
    double inertia_pivot_kg_m2; /* about the pivot edge: structure + gas */
    double jumper_mass_kg;
    double friction;            /* jumper on the sheet and base on the ground */
    double slope_rad;           /* ground slope, downhill towards the pivot edge */
    double gravity_m_s2;
    double trip_height_m;       /* lever of the sliding base's inertial force (its mass's highest centre) */
    double destab_factor;       /* factor on every tilting moment term: 1 = the real loads */
} cu_tip_body;

/* What acts after the impact record. */
typedef enum {
    CU_TIP_TAIL_NONE = 0, /* nothing: the closed-form checks */
    CU_TIP_TAIL_REST,     /* the jumper rests at the last contact point */
    CU_TIP_TAIL_WORSE     /* the jumper rebounded: present or absent, whichever tilts more */
} cu_tip_tail;

/* Samples of the loads, linear between samples: the contact force F_n (N, normal to the ground
 * plane) at the point (d, h) of the body; the jumper's tangential speed at t_s[0]. */
typedef struct {
    const double *t_s, *Fn_N, *d_m, *h_m;
    size_t n;
    double u0_m_s;
    cu_tip_tail tail;
    double tail_step_s; /* RK4 step after the record */
    double tail_max_s;  /* undecided after this long */
} cu_tip_loads;

/* Does this scene need the tip-over check at all? */
int cu_tipover_applicable(const cu_scene *s);

/* The body of a scene's cushion for the edge the impact is taken towards (docs/model.md, Sec. 11:
 * centre of mass and moment of inertia from the cushion file, or derived from its geometry). */
void cu_tip_body_from_scene(const cu_scene *s, cu_tip_body *b);

/* Tilt of no return for the static loads F_n, F_t at (d, h) (mode: which jumper load is
 * present): the smallest th in [0, pi/2] where the static moment stops restoring; 0 when it
 * does not restore even upright (the body tips without any impact). */
double cu_tip_no_return_rad(const cu_tip_body *b, double Fn_N, double Ft_N, double d_m, double h_m, cu_tip_tail mode);

/* Integrate the rotation and the sliding.  theta, omega (may be NULL) receive the tilt (rad) and
 * its rate (rad/s) at each load sample. */
cu_status cu_tip_integrate(const cu_tip_body *b, const cu_tip_loads *L, cu_tip_result *res, double *theta,
                           double *omega, cu_error *err);

/* The rigid-body problem of a scene's impact: the body (cu_tip_body_from_scene) and its loads from
 * the dense samples (contact force F_N, penetration x_m at times t_s; separated: the body
 * rebounded), with Fn_N, d_m, h_m (n each, the caller's) receiving the load's normal force and
 * its point in the body.  L points into t_s and those arrays.  Returns 1 when the load bears on
 * the frame tube.  What cu_tipover_eval integrates. */
int cu_tip_loads_from_samples(const cu_scene *s, const cu_geom *geom, const double *t_s, const double *F_N,
                              const double *x_m, size_t n, int separated, cu_tip_body *b, cu_tip_loads *L,
                              double *Fn_N, double *d_m, double *h_m);

/* After cu_tip_integrate of (b, L) into res at factor 1: the load factor lambda* (the smallest
 * factor on the destabilising actions at which it tips, to a relative 1e-6, docs/model.md
 * Sec. 11.3) into res->load_factor, the runs it took, and the margin into res->min_margin.
 * hint (NaN or 0: none): a guess of lambda*, e.g. the main run's for its check run; the search
 * then starts from the bracket hint (1 -+ hint_rel), each end checked by a run, and grows it from
 * an end that proves wrong.  The answer has the same guarantee either way; only the runs differ. */
cu_status cu_tip_load_factor(const cu_tip_body *b, const cu_tip_loads *L, double hint, double hint_rel,
                             cu_tip_result *res, cu_error *err);

/* The scene's check over the impact's dense samples: contact force F (N) and penetration x (m)
 * at times t; separated: the body rebounded (the tail takes the worse of jumper present and
 * absent).  margin, theta, omega (may be NULL) receive 1 - theta / th_nr, the tilt and its rate
 * at each sample. */
cu_status cu_tipover_eval(const cu_scene *s, const cu_geom *geom, const double *t_s, const double *F_N,
                          const double *x_m, size_t n, int separated, cu_tip_result *res, double *margin,
                          double *theta, double *omega, cu_error *err);

/* The same with a guess of the load factor (cu_tip_load_factor's hint, hint_rel); tail_half: the
 * error bar's check run, whose tail step cap is half the run's (50 samples' spacing, at most 1 ms:
 * at a coarse sampling both runs would sit at the 1 ms and the check would not refine it). */
cu_status cu_tipover_eval_hint(const cu_scene *s, const cu_geom *geom, const double *t_s, const double *F_N,
                               const double *x_m, size_t n, int separated, double lf_hint, double lf_hint_rel,
                               int tail_half, cu_tip_result *res, double *margin, double *theta, double *omega,
                               cu_error *err);

#endif
