/* model.c -- right-hand side of the lumped cushion model (equations: docs/model.md). */
#include "model.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

static void add_path(cu_model *m, cu_path_kind kind, int a, int b, double cda, int one_way)
{
    if (cda <= 0.0 || m->n_paths >= CU_MAX_PATHS)
        return;
    cu_path *p = &m->path[m->n_paths++];
    p->kind = kind;
    p->a = a;
    p->b = b;
    p->cda_m2 = cda;
    p->one_way = one_way;
    p->pair = -1; /* set once the chamber count is known (cu_model_init_cached) */
}

cu_status cu_model_init(cu_model *m, const cu_scene *s, cu_error *err)
{
    return cu_model_init_cached(m, s, NULL, err);
}

cu_status cu_model_init_cached(cu_model *m, const cu_scene *s, cu_geom_cache *cache, cu_error *err)
{
    const cu_cushion *c = &s->cushion;
    memset(m, 0, sizeof *m);
    if (c->n_chambers < 1 || c->n_chambers > CU_MAX_CHAMBERS)
        return cu_error_set(err, CU_EINPUT, s->path, 0, 0, "cushion.chambers", "1 to %d chambers expected",
                            CU_MAX_CHAMBERS);
    if (!(s->impactor.mass_kg > 0.0))
        return cu_error_set(err, CU_EINPUT, s->path, 0, 0, "scene.impactor.mass", "a positive mass expected");
    m->n_ch = c->n_chambers;
    m->body_mass_kg = s->impactor.mass_kg;
    m->gravity_m_s2 = s->ambient.gravity_m_s2;
    m->p_amb_Pa = s->ambient.pressure_Pa;
    m->T_amb_K = s->ambient.temperature_K;
    m->dp_reg_Pa = s->solver.flow_reg_dp_Pa;
    cu_gas_init(&m->gas, s->ambient.gamma, s->ambient.gas_constant_J_kgK);

    double area = c->width_m * c->length_m;
    m->depth_m[0] = 0.0;
    for (int i = 0; i < m->n_ch; i++) {
        m->depth_m[i + 1] = m->depth_m[i] + c->chamber[i].height_m;
        m->vol0_m3[i] = area * c->chamber[i].height_m + c->chamber[i].dead_volume_m3;
    }
    m->clear0_m = c->height_m - (m->n_ch + 1) * c->fabric_thickness_m;

    /* Flow paths: only those with a non-zero area exist (a closed vent is no path at all). */
    add_path(m, CU_PATH_VENT, c->vent_chamber, -1, c->vent_cd * s->vent_area_m2, 0);
    for (int i = 0; i + 1 < m->n_ch; i++)
        add_path(m, CU_PATH_BULKHEAD, i, i + 1, c->bulkhead_cd * c->bulkhead_area_m2, 0);
    if (c->has_leakage)
        for (int i = 0; i < m->n_ch; i++)
            add_path(m, CU_PATH_LEAK, i, -1, c->leakage_area_m2 * c->chamber[i].height_m / c->height_m, 0);
    if (c->has_inlet)
        add_path(m, CU_PATH_INLET, c->inlet_chamber, -1, c->inlet_cd * c->inlet_area_m2, 1);

    int has_mass[CU_MAX_CHAMBERS] = {0}, to_ambient = 0;
    for (int k = 0; k < m->n_paths; k++) {
        /* every path runs from chamber a to the ambient or to the chamber below (b = a + 1), so
         * the pair of states is named by a and whether b is the ambient */
        cu_path *pth = &m->path[k];
        pth->pair = pth->b < 0 ? pth->a : m->n_ch + pth->a;
        int q = 0;
        while (q < m->n_pairs && m->pair_id[q] != pth->pair)
            q++;
        if (q == m->n_pairs) {
            m->pair_id[q] = pth->pair;
            m->pair_a[q] = pth->a;
            m->pair_b[q] = pth->b;
            m->pair_one_way[q] = 1;
            m->n_pairs++;
        }
        m->pair_one_way[q] &= pth->one_way;
        has_mass[m->path[k].a] = 1;
        if (m->path[k].b >= 0)
            has_mass[m->path[k].b] = 1;
        else
            to_ambient = 1;
    }

    int n = 0;
    m->ix = n++;
    m->iv = n++;
    for (int i = 0; i < m->n_ch; i++) {
        m->im[i] = has_mass[i] ? n++ : -1;
        m->iU[i] = n++;
    }
    m->iE = to_ambient ? n++ : -1;
    m->dim = n;

    double p0 = m->p_amb_Pa + c->initial_overpressure_Pa, T0 = m->T_amb_K;
    double v0 = s->impact_velocity_m_s;
    m->energy_ref_J = 0.5 * m->body_mass_kg * v0 * v0 + m->body_mass_kg * m->gravity_m_s2 * m->clear0_m;
    m->y0[m->ix] = 0.0;
    m->y0[m->iv] = v0;
    m->scale[m->ix] = c->height_m;
    m->scale[m->iv] = fmax(v0, 1.0);
    for (int i = 0; i < m->n_ch; i++) {
        double mass = p0 * m->vol0_m3[i] / (m->gas.R_J_kgK * T0);
        double U = p0 * m->vol0_m3[i] / (m->gas.gamma - 1.0);
        m->mass_const_kg[i] = mass;
        if (m->im[i] >= 0) {
            m->y0[m->im[i]] = mass;
            m->scale[m->im[i]] = mass;
        }
        m->y0[m->iU[i]] = U;
        m->scale[m->iU[i]] = U;
    }
    if (m->iE >= 0) {
        m->y0[m->iE] = 0.0;
        m->scale[m->iE] = m->energy_ref_J;
    }
    return cu_geom_build_cached(cache, &m->geom, c, &s->impactor, s->pos_x_m, s->pos_y_m, c->height_m, err);
}

/* Gas state of every chamber at a state vector; -dV_i/dx into mdvdx. */
typedef struct {
    double V[CU_MAX_CHAMBERS], mdvdx[CU_MAX_CHAMBERS];
    double mass[CU_MAX_CHAMBERS], U[CU_MAX_CHAMBERS], p[CU_MAX_CHAMBERS], T[CU_MAX_CHAMBERS];
} gas_state;

/* Floors of the gas state: trial steps of the integrator may probe states past the physical
 * range; clamping keeps them finite so the error control rejects them instead of the run
 * crashing.  Volume: a fraction of the chamber's initial volume (dimensionless); internal energy
 * in J, mass in kg (both far below any real chamber's: ~1e4 J, ~1 kg). */
#define CU_VMIN_FRAC 1e-9
#define CU_UMIN_J 1e-9
#define CU_MASSMIN_KG 1e-12

/* Chamber i's clamped volume (m^3) from the depression's volumes Vd at the chamber tops, and
 * its clamped internal energy (J): shared by chambers() and cu_model_force_p, so that both give
 * the same pressures to the bit. */
static double chamber_volume(const cu_model *m, int i, const double Vd[])
{
    double V = m->vol0_m3[i] - (Vd[i] - Vd[i + 1]);
    double Vmin = CU_VMIN_FRAC * m->vol0_m3[i];
    return V > Vmin ? V : Vmin;
}

static double chamber_energy(const cu_model *m, int i, const double y[])
{
    double U = y[m->iU[i]];
    return U > CU_UMIN_J ? U : CU_UMIN_J;
}

static void chambers(const cu_model *m, const double y[], gas_state *g)
{
    double x = y[m->ix];
    /* A and Vd at each chamber's top depth; chamber i loses what the depression pushes past
     * its top and gains back what it pushes past its bottom (into the chamber below). */
    double A[CU_MAX_CHAMBERS + 1], Vd[CU_MAX_CHAMBERS + 1];
    cu_geom_eval_depths(&m->geom, x, m->depth_m, m->n_ch + 1, A, Vd);
    for (int i = 0; i < m->n_ch; i++) {
        g->V[i] = chamber_volume(m, i, Vd);
        g->mdvdx[i] = A[i] - A[i + 1];
        double mass = m->im[i] >= 0 ? y[m->im[i]] : m->mass_const_kg[i];
        g->mass[i] = mass > CU_MASSMIN_KG ? mass : CU_MASSMIN_KG;
        g->U[i] = chamber_energy(m, i, y);
        g->p[i] = (m->gas.gamma - 1.0) * g->U[i] / g->V[i];
        g->T[i] = g->U[i] / (g->mass[i] * m->gas.cv_J_kgK);
    }
}

static double force_of(const cu_model *m, const gas_state *g)
{
    double F = 0.0;
    for (int i = 0; i < m->n_ch; i++)
        F += (g->p[i] - m->p_amb_Pa) * g->mdvdx[i];
    return F;
}

int cu_model_rhs(double t, const double y[], double dydt[], void *params)
{
    (void)t;
    cu_model *m = params;
    m->rhs_evals++;
    gas_state g;
    chambers(m, y, &g);
    double v = y[m->iv];
    double F = force_of(m, &g);
    const int nc = m->n_ch;
    /* The chambers' and the ambient's rates summed in locals, in the order the paths come (the
     * same sums to the bit as in dydt[] itself, where every update waited on the one before
     * through memory); dm, dU of chamber i, dE of the ambient. */
    double dm[CU_MAX_CHAMBERS], dU[CU_MAX_CHAMBERS], dE = 0.0;
    for (int i = 0; i < nc; i++) {
        /* dU = -p dV: dV/dt = -mdvdx * v */
        dU[i] = g.p[i] * g.mdvdx[i] * v;
        dm[i] = 0.0;
    }
    const double cp = m->gas.cp_J_kgK;
    /* The part of the orifice law that depends on the two states only, once per pair of states (a
     * chamber's vent and leakage both lead to the ambient), and every pair before any path: the
     * pairs' pows and square roots do not depend on each other, so they overlap in the processor
     * rather than wait in turn behind each path's sums.  The same flows as cu_orifice_flow per
     * path, bit for bit (gas.h).  A pair whose paths are all inlet valves is computed only when a
     * valve is open (below). */
    cu_flow_pair pk[2 * CU_MAX_CHAMBERS];
    for (int q = 0; q < m->n_pairs; q++) {
        const int a = m->pair_a[q], b = m->pair_b[q];
        double pa = g.p[a], pb = b >= 0 ? g.p[b] : m->p_amb_Pa;
        if (m->pair_one_way[q] && pa >= pb)
            continue;
        cu_orifice_pair(&m->gas, pa, g.T[a], pb, b >= 0 ? g.T[b] : m->T_amb_K, m->dp_reg_Pa, &pk[m->pair_id[q]]);
    }
    for (int k = 0; k < m->n_paths; k++) {
        const cu_path *p = &m->path[k];
        double pa = g.p[p->a], Ta = g.T[p->a];
        double pb = p->b >= 0 ? g.p[p->b] : m->p_amb_Pa;
        double Tb = p->b >= 0 ? g.T[p->b] : m->T_amb_K;
        /* An inlet valve lets ambient air into the chamber only: while the chamber's pressure is
         * at or above the ambient's the law would give a flow >= 0 (a -> b), which the valve
         * stops, so the valve is closed and its law not evaluated. */
        if (p->one_way && pa >= pb)
            continue;
        double mdot = cu_orifice_pair_flow(&pk[p->pair], p->cda_m2, m->dp_reg_Pa); /* a -> b */
        if (p->one_way && mdot > 0.0)
            mdot = 0.0;
        double H = mdot * cp * (mdot > 0.0 ? Ta : Tb); /* donor enthalpy */
        dm[p->a] -= mdot;
        dU[p->a] -= H;
        if (p->b >= 0) {
            dm[p->b] += mdot;
            dU[p->b] += H;
        } else {
            dE += H;
        }
    }
    dydt[m->ix] = v;
    dydt[m->iv] = m->gravity_m_s2 - F / m->body_mass_kg;
    int finite = isfinite(dydt[m->iv]);
    for (int i = 0; i < nc; i++) {
        dydt[m->iU[i]] = dU[i];
        if (m->im[i] >= 0)
            dydt[m->im[i]] = dm[i];
        finite &= isfinite(dU[i]) & isfinite(dm[i]);
    }
    if (m->iE >= 0)
        dydt[m->iE] = dE;
    finite &= isfinite(dE) & isfinite(v);
    return finite ? GSL_SUCCESS : GSL_EBADFUNC;
}

int cu_model_jac(double t, const double y[], double *dfdy, double dfdt[], void *params)
{
    cu_model *m = params;
    int n = m->dim;
    double f0[CU_MAX_STATE], f1[CU_MAX_STATE], yp[CU_MAX_STATE];
    int st = cu_model_rhs(t, y, f0, m);
    if (st != GSL_SUCCESS)
        return st;
    memcpy(yp, y, (size_t)n * sizeof *y);
    for (int j = 0; j < n; j++) {
        /* forward difference, step ~ sqrt(machine eps) of the state's own scale */
        double h = 1.5e-8 * fmax(fabs(y[j]), m->scale[j]);
        yp[j] = y[j] + h;
        h = yp[j] - y[j];
        st = cu_model_rhs(t, yp, f1, m);
        yp[j] = y[j];
        if (st != GSL_SUCCESS)
            return st;
        for (int i = 0; i < n; i++)
            dfdy[i * n + j] = (f1[i] - f0[i]) / h;
    }
    for (int i = 0; i < n; i++)
        dfdt[i] = 0.0; /* autonomous */
    return GSL_SUCCESS;
}

/* The same force and pressures as chambers() + force_of(), operation for operation (so the
 * figures do not move by a rounding), without what the force does not need: temperatures,
 * masses and the observation's other fields.  The resampling calls this at every sample. */
double cu_model_force_p(const cu_model *m, const double y[], double p_Pa[])
{
    double x = y[m->ix];
    double A[CU_MAX_CHAMBERS + 1], Vd[CU_MAX_CHAMBERS + 1];
    cu_geom_eval_depths(&m->geom, x, m->depth_m, m->n_ch + 1, A, Vd);
    double F = 0.0;
    for (int i = 0; i < m->n_ch; i++) {
        p_Pa[i] = (m->gas.gamma - 1.0) * chamber_energy(m, i, y) / chamber_volume(m, i, Vd);
        F += (p_Pa[i] - m->p_amb_Pa) * (A[i] - A[i + 1]);
    }
    return F;
}

/* Rows per batch of cu_model_force_rows: the tables' values of a batch stay on the stack. */
#define CU_FORCE_BATCH 64

void cu_model_force_rows(const cu_model *m, const double *ys, size_t stride, size_t count, double *F_out,
                         double *p_max)
{
    double A[CU_MAX_CHAMBERS + 1][CU_FORCE_BATCH], Vd[CU_MAX_CHAMBERS + 1][CU_FORCE_BATCH];
    double pm[CU_MAX_CHAMBERS]; /* the maxima in locals: p_max[] may alias nothing, but the compiler cannot know */
    for (int i = 0; i < m->n_ch; i++)
        pm[i] = p_max[i];
    for (size_t j0 = 0; j0 < count; j0 += CU_FORCE_BATCH) {
        const size_t nb = count - j0 < CU_FORCE_BATCH ? count - j0 : CU_FORCE_BATCH;
        const double *yb = ys + j0 * stride;
        /* the table at each chamber top for the whole batch: long loops without calls, where one
         * state's divisions overlap the next one's */
        for (int i = 0; i <= m->n_ch; i++)
            cu_geom_eval_rows(&m->geom, yb + m->ix, stride, nb, m->depth_m[i], A[i], Vd[i]);
        for (size_t j = 0; j < nb; j++) {
            const double *y = yb + j * stride;
            double Vdj[CU_MAX_CHAMBERS + 1], F = 0.0;
            for (int i = 0; i <= m->n_ch; i++)
                Vdj[i] = Vd[i][j];
            /* cu_model_force_p's operations, in its order */
            for (int i = 0; i < m->n_ch; i++) {
                double p = (m->gas.gamma - 1.0) * chamber_energy(m, i, y) / chamber_volume(m, i, Vdj);
                F += (p - m->p_amb_Pa) * (A[i][j] - A[i + 1][j]);
                if (p > pm[i])
                    pm[i] = p;
            }
            F_out[j0 + j] = F;
        }
    }
    for (int i = 0; i < m->n_ch; i++)
        p_max[i] = pm[i];
}

/* The event functions call this several times a step: the force-only path, without the
 * temperatures and masses the full gas state computes (the same number, cu_model_force_p). */
double cu_model_force(const cu_model *m, const double y[])
{
    double p[CU_MAX_CHAMBERS];
    return cu_model_force_p(m, y, p);
}

void cu_model_observe(const cu_model *m, const double y[], cu_obs *o)
{
    gas_state g;
    chambers(m, y, &g);
    memset(o, 0, sizeof *o);
    o->x_m = y[m->ix];
    o->v_m_s = y[m->iv];
    o->force_N = force_of(m, &g);
    o->accel_g = o->force_N / (m->body_mass_kg * m->gravity_m_s2);
    /* The plate, tared with the cushion standing on it, reads the load the impactor adds.  The
     * fabric is massless (assumption 4) and the gas's vertical momentum is neglected: its centre
     * of mass moves by at most ~H/2 over the ~0.1 s impact, an inertial force of order
     * m_gas H / t^2 ~ 25 kg * 0.85 m / 0.01 s^2 ~ 2 kN on the SP 16, spread over the pulse; the
     * vent jets leave sideways.  So the plate reads the contact force. */
    o->ground_force_N = o->force_N;
    o->clearance_m = m->clear0_m - o->x_m;
    o->kinetic_J = 0.5 * m->body_mass_kg * o->v_m_s * o->v_m_s;
    o->potential_J = -m->body_mass_kg * m->gravity_m_s2 * o->x_m;
    double U = 0.0, V = 0.0;
    for (int i = 0; i < m->n_ch; i++) {
        o->p_Pa[i] = g.p[i];
        o->T_K[i] = g.T[i];
        o->V_m3[i] = g.V[i];
        o->m_kg[i] = g.mass[i];
        U += g.U[i];
        V += g.V[i];
    }
    o->gas_J = U;
    o->ambient_work_J = m->p_amb_Pa * V;
    o->vented_J = m->iE >= 0 ? y[m->iE] : 0.0;
    o->energy_J = o->kinetic_J + o->potential_J + o->gas_J + o->ambient_work_J + o->vented_J;
}

int cu_model_force_state(const cu_model *m, int idx[CU_MAX_STATE])
{
    int n = 0;
    idx[n++] = m->ix;
    for (int i = 0; i < m->n_ch; i++)
        idx[n++] = m->iU[i];
    return n;
}
