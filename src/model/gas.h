/* gas.h -- air as an ideal gas and the compressible orifice law.
 *
 * Every flow path of the cushion (vents, bulkhead openings, leakage, inlet valves) is an
 * orifice of effective area Cd*A between two gas states; the mass flow follows the isentropic
 * nozzle law with choking, computed from the donor (higher-pressure) side.  Near dp = 0 the
 * exact law has an infinite slope (mdot ~ sqrt(dp)); a cubic blend over |dp| < dp_reg keeps
 * the right-hand side Lipschitz.  Equations: docs/model.md, section "Gas and flows".
 */
#ifndef CU_GAS_H
#define CU_GAS_H

typedef struct {
    double gamma;       /* ratio of specific heats */
    double R_J_kgK;     /* specific gas constant */
    double cv_J_kgK, cp_J_kgK;
    double crit_ratio;  /* p_down/p_up at which the flow chokes, (2/(g+1))^(g/(g-1)) */
    double choke_coef;  /* sqrt(g) * (2/(g+1))^((g+1)/(2(g-1))) */
    double sub_coef;    /* sqrt(2 g/(g-1)) */
    double exp_1g;      /* 1/g: the flow law's one power (gas.c, psi) */
} cu_gas;

void cu_gas_init(cu_gas *gas, double gamma, double R_J_kgK);

/* Exact isentropic mass flow (kg/s, >= 0) through effective area cda_m2 from an upstream
 * state (p_up, T_up) to a downstream pressure p_down <= p_up. */
double cu_orifice_flow_exact(const cu_gas *gas, double cda_m2, double p_up_Pa, double T_up_K,
                             double p_down_Pa);

/* Regularised mass flow (kg/s) from side 1 to side 2: positive when gas goes 1 -> 2, negative
 * for back-flow; the donor is the side with the higher pressure and its temperature is used.
 * Equals the exact law for |p1 - p2| >= dp_reg_Pa, a cubic odd in dp below (C1 at the seam,
 * finite slope at dp = 0).  dp_reg_Pa <= 0 gives the unregularised law. */
double cu_orifice_flow(const cu_gas *gas, double cda_m2, double p1_Pa, double T1_K, double p2_Pa,
                       double T2_K, double dp_reg_Pa);

/* cu_orifice_flow in two parts, for the paths that join the same two gas states (a chamber's vent,
 * its leakage and its inlet valve all lead to the ambient): what depends on the two states only --
 * the direction, the donor, the pressure ratio's power (the law's one pow), the square roots --
 * once per pair (cu_orifice_pair), then each path's flow from its effective area
 * (cu_orifice_pair_flow).  The same numbers as cu_orifice_flow, bit for bit: the same operations
 * in the same order, only not repeated (issue 14: the pow was a fifth of the run time, and of a
 * chamber's three paths to the ambient two repeated it). */
typedef struct {
    int kind;          /* 0: no flow (equal pressures, unregularised), 1: exact law, 2: regularised cubic */
    double sign;       /* +1: side 1 -> 2, -1: back-flow */
    double p_up_Pa;    /* donor pressure (exact law) */
    double dp_Pa;      /* p_up - p_down */
    double inv_root;   /* sqrt(R T_up), the divisor of every flow */
    double choke;      /* exact law: choke_coef or sub_coef; cubic: choke_coef or sub_coef */
    double root;       /* exact law: sqrt(psi) or 1 (choked); cubic: sqrt(psi) at the seam or 1 */
    double seam_p_Pa;  /* cubic: p_down + dp_reg, where the cubic meets the law */
    double slope_term; /* cubic: the bracket of the law's slope at the seam (or 1 when choked) */
    int zero;          /* the law's value is 0 (psi not positive at the evaluated ratio) */
} cu_flow_pair;

void cu_orifice_pair(const cu_gas *gas, double p1_Pa, double T1_K, double p2_Pa, double T2_K, double dp_reg_Pa,
                     cu_flow_pair *k);
double cu_orifice_pair_flow(const cu_flow_pair *k, double cda_m2, double dp_reg_Pa);

#endif
