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
    gas->exp_1g = 1.0 / gamma;
}

/* psi(r) = r^(2/g) - r^((g+1)/g), the subsonic flow function (mdot ~ p_up sqrt(psi)), written
 * with one pow: q = r^(1/g) gives r^(2/g) = q^2 and r^((g+1)/g) = q r, so psi = q (q - r).  The
 * pow was most of the right-hand side (issue 14: two per flow path, a fifth of a scene); the
 * product rounds differently from two pows and so moved the bundled figures by up to ~1e-8
 * relative (through the adaptive step sequence), re-recorded deliberately.  *q_out gets q for a
 * caller that needs the slope too. */
static double psi(const cu_gas *gas, double r, double *q_out)
{
    double q = pow(r, gas->exp_1g);
    *q_out = q;
    return q * (q - r);
}

double cu_orifice_flow_exact(const cu_gas *gas, double cda_m2, double p_up, double T_up, double p_down)
{
    if (cda_m2 <= 0.0 || p_up <= p_down)
        return 0.0;
    double r = p_down / p_up;
    double scale = cda_m2 * p_up / sqrt(gas->R_J_kgK * T_up);
    if (r <= gas->crit_ratio)
        return scale * gas->choke_coef;
    double q, s = psi(gas, r, &q);
    return s > 0.0 ? scale * gas->sub_coef * sqrt(s) : 0.0;
}

/* The exact flow f and its slope d(mdot)/d(p_up) at fixed p_down and T_up (used only at the blend
 * seam, which lies far above the choking ratio for any sensible dp_reg), from one pow. */
static void exact_and_slope(const cu_gas *gas, double cda_m2, double p_up, double T_up, double p_down, double *f,
                            double *fp)
{
    double r = p_down / p_up;
    double k = cda_m2 / sqrt(gas->R_J_kgK * T_up);
    if (r <= gas->crit_ratio) {
        *f = k * p_up * gas->choke_coef;
        *fp = k * gas->choke_coef;
        return;
    }
    double q, s = psi(gas, r, &q);
    if (!(s > 0.0)) {
        *f = *fp = 0.0;
        return;
    }
    /* psi'(r) = (2/g) r^(2/g - 1) - ((g+1)/g) r^(1/g) = q ((2/g) q / r - (g+1)/g) */
    double ds = q * (2.0 * gas->exp_1g * q / r - (1.0 + gas->exp_1g));
    double rs = sqrt(s);
    *f = k * p_up * gas->sub_coef * rs;
    /* d/dp_up [p_up sqrt(psi(p_down/p_up))] = sqrt(psi) - r psi'(r) / (2 sqrt(psi)) */
    *fp = k * gas->sub_coef * (rs - r * ds / (2.0 * rs));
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
    double f, fp;
    exact_and_slope(gas, cda_m2, p_dn + dp_reg, T_up, p_dn, &f, &fp);
    double a = (3.0 * f - fp * dp_reg) / (2.0 * dp_reg);
    double b = (fp * dp_reg - f) / (2.0 * dp_reg * dp_reg * dp_reg);
    return sign * (a * dp + b * dp * dp * dp);
}

/* cu_orifice_flow's branches, split where the effective area enters: every product and quotient
 * below is the one cu_orifice_flow / cu_orifice_flow_exact / exact_and_slope form, in their order
 * ((cda p_up) / root, then x coef, then x sqrt(psi); k = cda / root, then x p_seam x coef x
 * sqrt(psi) and (k coef) x the slope's bracket), with a choked flow's missing square root as a
 * factor 1, which is exact.  tests/test_physics.c holds the two forms to the same bits. */
/* The law's state for the upstream pressure pu > p_dn (the real one, or the regularisation's
 * seam): the root of R T_up, the coefficient, and sqrt(psi) in k->root (1, exact, when choked;
 * zero when psi rounds to nothing).  Returns 1 when nothing more is to be done (choked or no
 * flow); else psi and its q through sp, q. */
static int law_at(const cu_gas *gas, double pu, double T_up, double p_dn, cu_flow_pair *k, double *sp, double *q)
{
    double r = p_dn / pu;
    k->inv_root = sqrt(gas->R_J_kgK * T_up);
    if (r <= gas->crit_ratio) {
        k->choke = gas->choke_coef;
        return 1;
    }
    *sp = psi(gas, r, q);
    k->choke = gas->sub_coef;
    if (!(*sp > 0.0)) {
        k->zero = 1;
        return 1;
    }
    k->root = sqrt(*sp);
    return 0;
}

void cu_orifice_pair(const cu_gas *gas, double p1, double T1, double p2, double T2, double dp_reg,
                     cu_flow_pair *k)
{
    double sign = p1 >= p2 ? 1.0 : -1.0;
    double p_up = sign > 0 ? p1 : p2, T_up = sign > 0 ? T1 : T2, p_dn = sign > 0 ? p2 : p1;
    double dp = p_up - p_dn;
    k->sign = sign;
    k->dp_Pa = dp;
    k->zero = 0;
    k->root = 1.0;
    k->slope_term = 1.0;
    double sp, q;
    if (dp >= dp_reg || dp_reg <= 0.0) {
        k->kind = 1;
        k->p_up_Pa = p_up;
        if (p_up <= p_dn)
            k->zero = 1;
        else
            law_at(gas, p_up, T_up, p_dn, k, &sp, &q);
        return;
    }
    k->kind = 2;
    double pu = p_dn + dp_reg;
    k->seam_p_Pa = pu;
    if (law_at(gas, pu, T_up, p_dn, k, &sp, &q))
        return;
    /* the slope of the exact law at the seam, as exact_and_slope forms it */
    double r = p_dn / pu;
    double ds = q * (2.0 * gas->exp_1g * q / r - (1.0 + gas->exp_1g));
    double rs = k->root;
    k->slope_term = rs - r * ds / (2.0 * rs);
}

double cu_orifice_pair_flow(const cu_flow_pair *k, double cda_m2, double dp_reg)
{
    if (cda_m2 <= 0.0)
        return 0.0;
    if (k->kind == 1) {
        if (k->zero)
            return k->sign * 0.0;
        double scale = cda_m2 * k->p_up_Pa / k->inv_root;
        return k->sign * (scale * k->choke * k->root);
    }
    double f = 0.0, fp = 0.0;
    if (!k->zero) {
        double kk = cda_m2 / k->inv_root;
        f = kk * k->seam_p_Pa * k->choke * k->root;
        fp = kk * k->choke * k->slope_term;
    }
    double dp = k->dp_Pa;
    double a = (3.0 * f - fp * dp_reg) / (2.0 * dp_reg);
    double b = (fp * dp_reg - f) / (2.0 * dp_reg * dp_reg * dp_reg);
    return k->sign * (a * dp + b * dp * dp * dp);
}
