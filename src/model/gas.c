/* gas.c -- ideal-gas constants and the regularised compressible orifice law. */
#include "gas.h"

#include <math.h>

void cu_gas_init(cu_gas *gas, double gamma, double R_J_kgK)
{
    gas->gamma = gamma;
    gas->R_J_kgK = R_J_kgK;
    gas->cv_J_kgK = R_J_kgK / (gamma - 1.0);
    gas->cp_J_kgK = gamma * gas->cv_J_kgK;
    gas->crit_ratio = pow(2.0 / (gamma + 1.0), gamma / (gamma - 1.0));
    gas->choke_coef = sqrt(gamma) * pow(2.0 / (gamma + 1.0), (gamma + 1.0) / (2.0 * (gamma - 1.0)));
    gas->sub_coef = sqrt(2.0 * gamma / (gamma - 1.0));
    gas->exp_2g = 2.0 / gamma;
    gas->exp_g1g = (gamma + 1.0) / gamma;
    gas->exp_2g1 = 2.0 / gamma - 1.0;
    gas->exp_1g = 1.0 / gamma;
}

/* psi(r) = r^(2/g) - r^((g+1)/g), the subsonic flow function (mdot ~ p_up sqrt(psi)).  The
 * exponents are the ones cu_gas_init computed, bit for bit the same as dividing here.  (Writing
 * psi with one pow, q (q - r) with q = r^(1/g), is cheaper but rounds differently, and any
 * change in the last bit of the right-hand side moves the adaptive step sequence and so the
 * figures by up to the tolerance, ~1e-8: measured on the bundled scenes, issue 14.) */
static double psi(const cu_gas *gas, double r) { return pow(r, gas->exp_2g) - pow(r, gas->exp_g1g); }

double cu_orifice_flow_exact(const cu_gas *gas, double cda_m2, double p_up, double T_up, double p_down)
{
    if (cda_m2 <= 0.0 || p_up <= p_down)
        return 0.0;
    double r = p_down / p_up;
    double scale = cda_m2 * p_up / sqrt(gas->R_J_kgK * T_up);
    if (r <= gas->crit_ratio)
        return scale * gas->choke_coef;
    double s = psi(gas, r);
    return s > 0.0 ? scale * gas->sub_coef * sqrt(s) : 0.0;
}

/* d(mdot)/d(p_up) at fixed p_down and T_up, subsonic branch (used only at the blend seam,
 * which lies far above the choking ratio for any sensible dp_reg). */
static double exact_slope(const cu_gas *gas, double cda_m2, double p_up, double T_up, double p_down)
{
    double r = p_down / p_up;
    double k = cda_m2 / sqrt(gas->R_J_kgK * T_up);
    if (r <= gas->crit_ratio)
        return k * gas->choke_coef;
    double s = psi(gas, r);
    double ds = gas->exp_2g * pow(r, gas->exp_2g1) - gas->exp_g1g * pow(r, gas->exp_1g);
    /* d/dp_up [p_up sqrt(psi(p_down/p_up))] = sqrt(psi) - r psi'(r) / (2 sqrt(psi)) */
    return k * gas->sub_coef * (sqrt(s) - r * ds / (2.0 * sqrt(s)));
}

double cu_orifice_flow(const cu_gas *gas, double cda_m2, double p1, double T1, double p2, double T2,
                       double dp_reg)
{
    if (cda_m2 <= 0.0)
        return 0.0;
    double sign = p1 >= p2 ? 1.0 : -1.0;
    double p_up = sign > 0 ? p1 : p2, T_up = sign > 0 ? T1 : T2, p_dn = sign > 0 ? p2 : p1;
    double dp = p_up - p_dn;
    if (dp >= dp_reg || dp_reg <= 0.0)
        return sign * cu_orifice_flow_exact(gas, cda_m2, p_up, T_up, p_dn);
    /* Odd cubic a dp + b dp^3 matching value f and slope f' of the exact law at dp_reg. */
    double f = cu_orifice_flow_exact(gas, cda_m2, p_dn + dp_reg, T_up, p_dn);
    double fp = exact_slope(gas, cda_m2, p_dn + dp_reg, T_up, p_dn);
    double a = (3.0 * f - fp * dp_reg) / (2.0 * dp_reg);
    double b = (fp * dp_reg - f) / (2.0 * dp_reg * dp_reg * dp_reg);
    return sign * (a * dp + b * dp * dp * dp);
}
