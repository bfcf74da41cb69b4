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
    double exp_2g, exp_g1g, exp_2g1, exp_1g; /* exponents of the flow law: 2/g, (g+1)/g, 2/g - 1, 1/g */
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

#endif
