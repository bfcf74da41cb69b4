/* solver.h -- integrate the cushion model from first contact to the end of the impact.
 *
 * Uses GSL odeiv2 with the method the scene asks for, records every accepted step (time,
 * state, derivative) for dense output, and locates the events of the impact:
 *   maximum compression  v = 0 from above (not terminal)
 *   ground contact       clearance = 0 (terminal, a failure of the scene)
 *   separation           x = 0 on the way up, or the contact force reaching 0 on the way up
 *                        (terminal: the body leaves the top sheet, which cannot pull it)
 *   rest                 |v| < max(0.1 v0, 0.5 m/s) and |F - m g| < 0.1 m g (quasi-static
 *                        settling: the impact is over)
 * Events are found by bisecting on a cubic Hermite guess and re-integrating from the start
 * of the step with the same method and tolerance, until the event function is below rtol
 * times its scale (docs/model.md, "Solver").
 */
#ifndef CU_SOLVER_H
#define CU_SOLVER_H

#include <stddef.h>

#include "config.h"
#include "error.h"
#include "model.h"

/* Accepted steps: t[k], y[k*dim + i], f[k*dim + i] = y', a[k*dim + i] = y'' (a[k*dim] NaN where
 * it could not be had).  With want_mid set before cu_solve, ymid[k*dim + i] is the state
 * integrated to the midpoint of step k (the dense output's check). */
typedef struct {
    int dim;
    size_t n, cap;
    double *t, *y, *f, *a;
    int want_mid;
    double *ymid;
} cu_traj;

void cu_traj_init(cu_traj *tr, int dim);
void cu_traj_free(cu_traj *tr);
/* The dense output: the state at time t inside step k (t[k] <= t <= t[k+1]) from the quintic
 * Hermite interpolant of y, y', y'' at the step's ends (the cubic of y, y' where y'' is missing). */
void cu_traj_interp(const cu_traj *tr, size_t k, double t, double *y);
/* The same for the n_idx components idx[] only (the others of y are left as they are): the same
 * values, bit for bit, for a caller that reads only those (the force-only resampling). */
void cu_traj_interp_some(const cu_traj *tr, size_t k, double t, const int *idx, int n_idx, double *y);
/* The state at the fraction s in [0, 1] of step k: cu_traj_interp's interpolant at t[k] + h s (h =
 * t[k+1] - t[k]) with s given, not computed from a time. */
void cu_traj_interp_s(const cu_traj *tr, size_t k, double s, double *y);
/* The resampling's points inside a step cut into q pieces: point i = 1 .. q-1 at the fraction
 * s_i = i (1 / q) and the time t[k] + h s_i (within a rounding of t[k] + h i / q, without the two
 * divisions a point that form costs). */
static inline double cu_traj_sample_s(int i, double inv_q) { return i * inv_q; }
/* The components idx[] at the q - 1 points i = 1 .. q-1 of step k (cu_traj_sample_s): point i into
 * row i-1 of ys (rows of dim doubles) and its time t[k] + h s_i into ts[i-1] (ts may be NULL), bit
 * for bit what cu_traj_interp_s gives at s_i, for the resampling, which takes exactly these
 * points (one call a step, not a point). */
void cu_traj_interp_step_some(const cu_traj *tr, size_t k, int q, const int *idx, int n_idx, double *ys, double *ts);

typedef enum { CU_END_REST = 0, CU_END_SEPARATED, CU_END_GROUND, CU_END_MAX_TIME } cu_end_reason;
const char *cu_end_reason_name(cu_end_reason r);

typedef struct {
    cu_end_reason end;
    double t_end_s;
    int has_max_compression;
    double t_max_compression_s, x_max_m;
    int ground_contact;
    double t_ground_s, v_ground_m_s;
    double v_rebound_m_s;          /* upward speed at separation; NaN otherwise */
    double energy_residual_rel;    /* max |E - E0| / E_ref over the accepted steps */
    long steps;                    /* accepted steps of the main integration */
    long event_steps;              /* extra steps spent locating events */
    unsigned long rhs_evals;       /* all right-hand-side evaluations incl. Jacobians */
    double cpu_s;
    cu_method method;              /* the method that produced the result */
    double rtol;                   /* the tolerance it ran at (auto's implicit fallback asks 100x more) */
    int stiff_switch;              /* auto: 1 when it fell back to the implicit method */
    long explicit_steps;           /* auto after a switch: steps of the abandoned explicit run */
} cu_run;

/* The largest step a run of `method` takes (auto: its first, explicit run): the scene's
 * solver.max_step, and at most a fiftieth of the pulse's time scale, the time the body takes to
 * cross the cushion (height_m) at its impact speed (at least 1 m/s); times (rtol / 1e-8)^(1/8)
 * for tolerances tighter than 1e-8.  For an explicit Runge-Kutta method
 * both widen by (rtol / 1e-7)^(1/6) above rtol 1e-7 where max_step is the default (max_step_auto); a max_step
 * the scene set keeps min(max_step, T/50), as before the widening.  Implicit and multistep methods take half of the
 * unwidened value (cu_solve).  The error bar's check run halves the cap that applied (errest.c). */
double cu_solver_step_cap_s(const cu_solver_opts *opts, cu_method method, double height_m, double impact_speed_m_s);

/* The cap a run of `method` actually steps under: cu_solver_step_cap_s, halved for the implicit and
 * multistep methods (auto's stiff fallback runs bsimp under the scene's own opts). */
double cu_solver_run_cap_s(const cu_solver_opts *opts, cu_method method, double height_m, double impact_speed_m_s);

/* Integrate; on success traj holds the accepted steps up to the end event. */
cu_status cu_solve(cu_model *m, const cu_solver_opts *opts, cu_traj *traj, cu_run *run, cu_error *err);

#endif
