/* model.h -- the lumped (control-volume) cushion model as an ODE system.
 *
 * State vector, assembled from the parts the scene has (docs/model.md, "State"):
 *   x   penetration of the impactor's lowest point below the undeformed top sheet, m (down +)
 *   v   its velocity dx/dt, m/s
 *   m_i gas mass of chamber i, kg       -- only for chambers with at least one flow path
 *   U_i internal energy of chamber i, J -- every chamber
 *   E_out enthalpy carried out of the cushion by all flows to ambient, J -- only when some
 *         path connects to ambient; it closes the energy audit.
 * A sealed chamber keeps its initial mass as a constant.  The right-hand side follows the
 * first law for each chamber (adiabatic walls, donor enthalpy on every flow) and Newton's
 * second law for the impactor with the virtual-work force F = sum_i (p_i - p_amb)(-dV_i/dx).
 */
#ifndef CU_MODEL_H
#define CU_MODEL_H

#include "config.h"
#include "error.h"
#include "gas.h"
#include "geom.h"

#define CU_MAX_STATE (2 + 2 * CU_MAX_CHAMBERS + 1)
#define CU_MAX_PATHS (3 * CU_MAX_CHAMBERS + 2)

typedef enum { CU_PATH_VENT, CU_PATH_BULKHEAD, CU_PATH_LEAK, CU_PATH_INLET } cu_path_kind;

/* A flow path from chamber a to chamber b (b = -1: ambient). */
typedef struct {
    cu_path_kind kind;
    int a, b;
    double cda_m2;  /* discharge coefficient x area */
    int one_way;    /* inlet valve: only b -> a (ambient into chamber) */
    int pair;       /* the two gas states it joins: chamber a and the ambient share index a, the
                     * bulkhead below chamber a has n_ch + a (cu_model_rhs computes each pair's
                     * part of the orifice law once, gas.h cu_orifice_pair) */
} cu_path;

typedef struct {
    /* layout of the state vector */
    int dim;
    int ix, iv, iE;                 /* iE = -1 when there is no flow to ambient */
    int im[CU_MAX_CHAMBERS];        /* -1: constant mass */
    int iU[CU_MAX_CHAMBERS];
    int n_ch;

    /* parameters */
    double body_mass_kg, gravity_m_s2;
    double p_amb_Pa, T_amb_K;
    cu_gas gas;
    double depth_m[CU_MAX_CHAMBERS + 1]; /* depth of each chamber's top below the top sheet; [n_ch] = H */
    double vol0_m3[CU_MAX_CHAMBERS];     /* volume at rest incl. dead volume */
    double mass_const_kg[CU_MAX_CHAMBERS];
    double clear0_m;                     /* clearance at x = 0: H - (n_ch + 1) fabric thickness */
    double dp_reg_Pa;
    int n_paths;
    cu_path path[CU_MAX_PATHS];
    /* the pairs of gas states the paths join (cu_path.pair), in the order first used: the pair's
     * index, its chamber a and b (-1: ambient), and whether all its paths are inlet valves */
    int n_pairs;
    int pair_id[CU_MAX_PATHS], pair_a[CU_MAX_PATHS], pair_b[CU_MAX_PATHS], pair_one_way[CU_MAX_PATHS];
    cu_geom geom;

    /* initial state and scales for the error control */
    double y0[CU_MAX_STATE];
    double scale[CU_MAX_STATE];
    double energy_ref_J;                 /* denominator of the energy residual */

    unsigned long rhs_evals;             /* counter; the model is a per-thread workspace */
} cu_model;

/* Everything an observer wants at one state. */
typedef struct {
    double x_m, v_m_s;
    double force_N;              /* contact force on the impactor */
    double accel_g;              /* accelerometer reading force / (m g) */
    double ground_force_N;       /* force plate under the cushion, tared (docs/model.md) */
    double clearance_m;
    double p_Pa[CU_MAX_CHAMBERS], T_K[CU_MAX_CHAMBERS], V_m3[CU_MAX_CHAMBERS], m_kg[CU_MAX_CHAMBERS];
    double energy_J;             /* the audited total: kinetic + potential + gas + ambient work + out */
    /* its parts (docs/model.md, Energy audit) */
    double kinetic_J, potential_J, gas_J, ambient_work_J, vented_J;
} cu_obs;

/* Set the model up for a scene (builds the geometry tables).  Fails with CU_EINPUT on
 * inconsistent data the loader could not see (e.g. a built-in scene). */
cu_status cu_model_init(cu_model *m, const cu_scene *scene, cu_error *err);
/* The same with the geometry tables from cache (geom.h; NULL: built here).  Same model. */
cu_status cu_model_init_cached(cu_model *m, const cu_scene *scene, cu_geom_cache *cache, cu_error *err);

/* GSL-compatible right-hand side and finite-difference Jacobian; params = cu_model *. */
int cu_model_rhs(double t, const double y[], double dydt[], void *params);
int cu_model_jac(double t, const double y[], double *dfdy, double dfdt[], void *params);

void cu_model_observe(const cu_model *m, const double y[], cu_obs *o);

/* Contact force only (cheaper than a full observation). */
double cu_model_force(const cu_model *m, const double y[]);

/* Contact force (N, the return value) and every chamber's absolute pressure (p_Pa[n_ch]): the
 * same numbers as cu_model_observe's, bit for bit, from the state components x and U_i only
 * (cu_model_force_state lists them).  For the dense resampling, which needs nothing else. */
double cu_model_force_p(const cu_model *m, const double y[], double p_Pa[]);
/* The resampling's force: cu_model_force_p at count states, the rows of ys (stride doubles apart;
 * only the components cu_model_force_state lists are read): the forces into F_out[0..count), each
 * chamber's pressure folded into p_max[] (raised where larger).  In batches whose table look-ups
 * run in one loop, without the table's divisions (cu_geom_eval_rows): within a rounding of
 * cu_model_force_p (~1e-16 relative), not to the bit -- the samples feed no step of the
 * integration, so the figures move by that rounding only (issue 14). */
void cu_model_force_rows(const cu_model *m, const double *ys, size_t stride, size_t count, double *F_out,
                         double *p_max);

/* The state components cu_model_force_p reads (x, then U of each chamber) into idx; returns
 * their count.  A caller interpolating the state may interpolate only these. */
int cu_model_force_state(const cu_model *m, int idx[CU_MAX_STATE]);

#endif
