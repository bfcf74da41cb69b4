#!/usr/bin/env python3
"""scipy_peer.py -- an independent re-implementation of docs/model.md for one scene, solved with
scipy's solve_ivp, to measure Cushion's solver against a plain scientific-Python one (issue 14).

Scene: cases/sp16/central-150kg-16m.yaml on cases/sp16/cushion.yaml (values copied below, with
the loader's defaults from docs/input.md: dead volume 0.5 %, fabric 1 mm, inlet Cd 0.6 in the
vent chamber, 10 Pa flow regularisation; the cushion file's FEM-calibrated funnel slope 1.54).  Written from the equations of
docs/model.md, not from the C code: sphere depression with a funnel of slope s (Sec. 3), the
257-node monotone cubic Hermite area table with its exactly integrated volume, chamber volumes
and the virtual-work force (Sec. 4), the regularised isentropic orifice law on every path and
the first law per chamber (Sec. 5).

For each method (RK45, DOP853, LSODA, Radau) and tolerance (rtol = atol on the scaled state,
like Cushion's error control) it measures the solve time (thread CPU, minimum over repeats) and
the relative error of the peak acceleration and the 3 ms (continuous) clip, each taken on the
solver's own dense output, against its own reference (DOP853 at rtol 1e-13).  Then for target
errors 1e-4 ... 1e-8 it prints the cheapest scipy run reaching it next to Cushion's (read from
the file the C bench writes: rtol, solve CPU seconds, peak and clip errors, method) and the
ratio, for Cushion's default method (auto) and for the fastest of its explicit methods (auto,
rkck, rkf45), the rule the peer applies to scipy's four; once over every run reaching the target
and once over the runs whose tighter tolerances (same method) all reach it too.

usage: scipy_peer.py [OURS_FILE]
"""
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize_scalar

# ---- scene (cases/sp16/cushion.yaml, central-150kg-16m.yaml) ----------------------------------
W = L = 3.5                 # m, landing area
H = 1.7                     # m, cushion height
HCH = [0.85, 0.85]          # m, chamber heights, top to bottom
DEAD = 0.005                # dead volume fraction of each chamber
T_FAB = 1e-3                # m, fabric thickness
SLOPE = 1.54                # funnel slope: cases/sp16/cushion.yaml's top_sheet.funnel_slope (calibrated)
R_SPH = 0.3                 # m, sphere radius
MASS = 150.0                # kg
G = 9.81                    # m/s^2
P_AMB = 101325.0            # Pa
T_AMB = 293.15              # K
GAMMA, R_GAS = 1.4, 287.05
DP_REG = 10.0               # Pa
V0 = math.sqrt(2 * G * (16.0 - H))
# paths: (chamber a, chamber b or -1 for ambient, Cd*A, one-way into a)
PATHS = [(0, -1, 0.6 * 0.3, False),            # vents, upper chamber, 0.3 m^2
         (0, 1, 0.6 * 0.05, False),            # bulkhead
         (0, -1, 0.01 * 0.85 / 1.7, False),    # leakage, by chamber height
         (1, -1, 0.01 * 0.85 / 1.7, False),
         (0, -1, 0.6 * 0.1, True)]             # inlet valves, ambient -> upper only
CLIP_T = 3e-3

CV = R_GAS / (GAMMA - 1)
CP = GAMMA * CV
RC = (2 / (GAMMA + 1)) ** (GAMMA / (GAMMA - 1))
CHOKE = math.sqrt(GAMMA) * (2 / (GAMMA + 1)) ** ((GAMMA + 1) / (2 * (GAMMA - 1)))
SUB = math.sqrt(2 * GAMMA / (GAMMA - 1))
DEPTH = [0.0, HCH[0], H]
VOL0 = [W * L * h * (1 + DEAD) for h in HCH]
CLEAR0 = H - 3 * T_FAB


# ---- geometry (docs/model.md Sec. 3) ----------------------------------------------------------
def level_radius(x):
    q = math.sqrt(1 + SLOPE * SLOPE)
    phi_t = R_SPH * (1 - 1 / q)
    if x <= phi_t:
        v = 2 * R_SPH * x - x * x
        return math.sqrt(v) if v > 0 else 0.0
    return R_SPH * SLOPE / q + (x - phi_t) / SLOPE


def area_exact(x):
    """Disc of radius r(x) at the centre of the square, clipped by its four walls."""
    if x <= 0:
        return 0.0
    r, a = level_radius(x), W / 2
    A = math.pi * r * r
    if r > a:  # four equal circular segments beyond the walls (they do not overlap for r < a sqrt 2)
        A -= 4 * (r * r * math.acos(a / r) - a * math.sqrt(r * r - a * a))
    return A


NODES = 257
DX = H / (NODES - 1)
TA = np.array([area_exact(k * DX) for k in range(NODES)])
TD = np.zeros(NODES)
for k in range(NODES):
    h = 1e-4 * DX
    s = (area_exact(k * DX + h) - TA[k]) / h
    if k > 0:
        s = 0.5 * (s + (TA[k] - area_exact(k * DX - h)) / h)
    TD[k] = max(s, 0.0)
for k in range(NODES - 1):  # Fritsch-Carlson
    sec = (TA[k + 1] - TA[k]) / DX
    if sec <= 0:
        TD[k] = TD[k + 1] = 0.0
        continue
    al, be = TD[k] / sec, TD[k + 1] / sec
    if al * al + be * be > 9:
        tt = 3 / math.sqrt(al * al + be * be)
        TD[k], TD[k + 1] = tt * al * sec, tt * be * sec
TV = np.zeros(NODES)
for k in range(NODES - 1):
    TV[k + 1] = TV[k] + DX * 0.5 * (TA[k] + TA[k + 1]) + DX * DX * (TD[k] - TD[k + 1]) / 12
# plain floats: indexing a numpy array element by element is several times slower in the rhs
TA, TD, TV = TA.tolist(), TD.tolist(), TV.tolist()


def area_vol(x):
    if x < 0:
        return 0.0, 0.0
    if x >= H:
        return TA[-1], TV[-1] + TA[-1] * (x - H)
    k = min(int(x / DX), NODES - 2)
    t = (x - k * DX) / DX
    a0, a1, d0, d1 = TA[k], TA[k + 1], TD[k] * DX, TD[k + 1] * DX
    c2 = 3 * (a1 - a0) - 2 * d0 - d1
    c3 = 2 * (a0 - a1) + d0 + d1
    A = a0 + t * (d0 + t * (c2 + t * c3))
    V = TV[k] + DX * t * (a0 + t * (d0 / 2 + t * (c2 / 3 + t * c3 / 4)))
    return A, V


# ---- gas (docs/model.md Sec. 5) ---------------------------------------------------------------
def flow_exact(cda, pu, Tu, pd):
    if pu <= pd:
        return 0.0
    r = pd / pu
    sc = cda * pu / math.sqrt(R_GAS * Tu)
    if r <= RC:
        return sc * CHOKE
    s = r ** (2 / GAMMA) - r ** ((GAMMA + 1) / GAMMA)
    return sc * SUB * math.sqrt(s) if s > 0 else 0.0


def flow_slope(cda, pu, Tu, pd):
    r = pd / pu
    k = cda / math.sqrt(R_GAS * Tu)
    s = r ** (2 / GAMMA) - r ** ((GAMMA + 1) / GAMMA)
    ds = (2 / GAMMA) * r ** (2 / GAMMA - 1) - ((GAMMA + 1) / GAMMA) * r ** (1 / GAMMA)
    return k * SUB * (math.sqrt(s) - r * ds / (2 * math.sqrt(s)))


def flow(cda, p1, T1, p2, T2):
    sign = 1.0 if p1 >= p2 else -1.0
    pu, Tu, pd = (p1, T1, p2) if sign > 0 else (p2, T2, p1)
    dp = pu - pd
    if dp >= DP_REG:
        return sign * flow_exact(cda, pu, Tu, pd)
    f = flow_exact(cda, pd + DP_REG, Tu, pd)
    fp = flow_slope(cda, pd + DP_REG, Tu, pd)
    a = (3 * f - fp * DP_REG) / (2 * DP_REG)
    b = (fp * DP_REG - f) / (2 * DP_REG ** 3)
    return sign * (a * dp + b * dp ** 3)


# ---- the ODE: state x, v, m0, U0, m1, U1, E_out ----------------------------------------------
def gas_state(y):
    x = y[0]
    AV = [area_vol(x - d) for d in DEPTH]
    p, T, md = [], [], []
    for i in range(2):
        V = max(VOL0[i] - (AV[i][1] - AV[i + 1][1]), 1e-9 * VOL0[i])
        m = max(y[2 + 2 * i], 1e-12)
        U = max(y[3 + 2 * i], 1e-9)
        p.append((GAMMA - 1) * U / V)
        T.append(U / (m * CV))
        md.append(AV[i][0] - AV[i + 1][0])
    F = sum((p[i] - P_AMB) * md[i] for i in range(2))
    return p, T, md, F


def rhs(t, y):
    p, T, md, F = gas_state(y)
    v = y[1]
    dy = [v, G - F / MASS, 0.0, p[0] * md[0] * v, 0.0, p[1] * md[1] * v, 0.0]
    for a, b, cda, one_way in PATHS:
        pb, Tb = (p[b], T[b]) if b >= 0 else (P_AMB, T_AMB)
        mdot = flow(cda, p[a], T[a], pb, Tb)
        if one_way and mdot > 0:
            mdot = 0.0
        Hf = mdot * CP * (T[a] if mdot > 0 else Tb)
        dy[2 + 2 * a] -= mdot
        dy[3 + 2 * a] -= Hf
        if b >= 0:
            dy[2 + 2 * b] += mdot
            dy[3 + 2 * b] += Hf
        else:
            dy[6] += Hf
    return dy


P0 = P_AMB
Y0 = [0.0, V0]
for i in range(2):
    Y0 += [P0 * VOL0[i] / (R_GAS * T_AMB), P0 * VOL0[i] / (GAMMA - 1)]
Y0.append(0.0)
E_REF = 0.5 * MASS * V0 * V0 + MASS * G * CLEAR0
SCALE = np.array([H, max(V0, 1.0), Y0[2], Y0[3], Y0[4], Y0[5], E_REF])


def rhs_cost_s():
    """Thread CPU seconds of one right-hand-side evaluation (printed next to the results)."""
    y = list(Y0)
    y[0], y[1] = 0.5, 5.0
    c0 = time.thread_time()
    for _ in range(2000):
        rhs(0.0, y)
    return (time.thread_time() - c0) / 2000


def solve(method, rtol, t_end):
    # Cushion's control: eps_abs = eps_rel = rtol on the state scaled per component; scipy's
    # atol is absolute per component, so atol = rtol * scale.
    return solve_ivp(rhs, (0.0, t_end), Y0, method=method, rtol=rtol, atol=rtol * SCALE, dense_output=True)


def accel_g(sol, t):
    ys = sol.sol(np.atleast_1d(t))
    return np.array([gas_state(ys[:, k])[3] / (MASS * G) for k in range(ys.shape[1])])


def figures(sol, t_end):
    """Peak and 3 ms continuous clip of a(t) from the dense output (the pulse has one hump)."""
    ts = np.linspace(0.0, t_end, int(t_end / 2e-4) + 1)
    a = accel_g(sol, ts)
    k = int(np.argmax(a))
    lo, hi = ts[max(k - 1, 0)], ts[min(k + 1, len(ts) - 1)]
    res = minimize_scalar(lambda t: -accel_g(sol, t)[0], bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-12})
    tp, peak = res.x, -res.fun

    def crossing(c, left):
        # a(t) = c on the side of the peak, bracketed by the samples
        idx = range(k, -1, -1) if left else range(k, len(ts))
        prev = tp
        for j in idx:
            if a[j] < c:
                return brentq(lambda t: accel_g(sol, t)[0] - c, min(ts[j], prev), max(ts[j], prev),
                              xtol=1e-15, rtol=1e-15)
            prev = ts[j]
        return ts[0] if left else ts[-1]

    def width(c):
        return crossing(c, False) - crossing(c, True) - CLIP_T

    clip = brentq(width, 0.5 * peak, peak * (1 - 1e-12), xtol=1e-13 * peak, rtol=1e-15)
    return peak, clip


def timed(method, rtol, t_end):
    best, n, t0 = math.inf, 0, time.perf_counter()
    sol = None
    while n < 3 or (time.perf_counter() - t0 < 0.5 and n < 20):
        c0 = time.thread_time()
        sol = solve(method, rtol, t_end)
        best = min(best, time.thread_time() - c0)
        n += 1
    return best, sol


def read_ours(path):
    ours, t_end, ref = [], None, None
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w or w[0].startswith("#"):
                continue
            if w[0] == "t_end_s":
                t_end = float(w[1])
            elif w[0] == "reference":
                ref = (float(w[1]), float(w[2]))
            else:  # rtol, solve s, peak err, clip err, method (auto where the file names none)
                ours.append(tuple(float(v) for v in w[:4]) + (w[4] if len(w) > 4 else "auto",))
    return ours, t_end, ref


def main():
    ours, t_end, ref_ours = read_ours(sys.argv[1]) if len(sys.argv) > 1 else ([], None, None)
    if t_end is None:
        t_end = 0.25
    methods = ["RK45", "DOP853", "LSODA", "Radau"]
    sol = solve("DOP853", 1e-13, t_end)
    if not sol.success:
        print("  scipy peer: reference run failed:", sol.message)
        return 1
    pk_ref, cl_ref = figures(sol, t_end)
    print("  scipy reference (DOP853, rtol 1e-13): peak %.10g g, 3 ms clip %.10g g" % (pk_ref, cl_ref))
    print("  one right-hand side in Python: %.1f us (thread CPU)" % (1e6 * rhs_cost_s()))
    if ref_ours:
        print("  Cushion reference:                     peak %.10g g, 3 ms clip %.10g g  (agree to %.1e, %.1e)"
              % (ref_ours[0], ref_ours[1], abs(ref_ours[0] - pk_ref) / pk_ref, abs(ref_ours[1] - cl_ref) / cl_ref))
    runs = []  # (method, rtol, time, err)
    for m in methods:
        for rtol in [1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10]:
            if m == "Radau" and rtol < 1e-8:
                continue  # minutes per solve in Python; it never wins there
            t, s = timed(m, rtol, t_end)
            if not s.success:
                print("  %-6s rtol %.0e failed: %s" % (m, rtol, s.message))
                continue
            pk, cl = figures(s, t_end)
            err = max(abs(pk - pk_ref) / pk_ref, abs(cl - cl_ref) / cl_ref)
            runs.append((m, rtol, t, err))
            print("  %-6s rtol %-6.0e %9.2f ms  %6d rhs  error %.1e" % (m, rtol, 1e3 * t, s.nfev, err))
    # For each target error, the cheapest run reaching it, by two rules (the same on both
    # sides): "any", every run whose error reaches the target; "all tighter", only a run that
    # every tighter tolerance of the same method reaches it too -- the error is not monotone in
    # rtol, and a lucky loose run (Cushion's rkck at rtol 1e-4 is 2.4e-8 off, 2.1e-7 at 1e-5;
    # scipy's RK45 at 1e-6 6.6e-6, 1.0e-5 at 1e-7) is not an accuracy a user can ask for.  Cushion
    # twice: its default method (auto), and the fastest of its explicit methods (auto, rkck,
    # rkf45: what a user can set as solver.method), the peer's own choice applied to both sides
    # -- on this one scene; rkck and rkf45 are less accurate on slower pulses (docs/model.md
    # Sec. 8).
    def cheapest(rows, e, method, rtol, err, monotone):
        ok = [r for r in rows if err(r) <= e and
              (not monotone or all(err(q) <= e for q in rows if method(q) == method(r) and rtol(q) <= rtol(r)))]
        return min(ok, key=lambda r: r[-1]) if ok else None

    sp_rows = [(m, rt, t, er, t) for (m, rt, t, er) in runs]  # last field: the time to minimise
    oc_rows = [(o[4], o[0], o[1], max(o[2], o[3]), o[1]) for o in ours]
    pools = (("Cushion auto (default)", [o for o in oc_rows if o[0] == "auto"]),
             ("Cushion fastest explicit", oc_rows))
    for monotone, rule in ((False, "any run reaching the error"),
                           (True, "a run only where every tighter tolerance of its method reaches it too")):
        print("\n  equal error in peak and 3 ms clip, time per solve; %s:" % rule)
        print("  %-7s %-24s %-26s %-7s %-26s %s" % ("error", "scipy (fastest method)", pools[0][0], "ratio",
                                                  pools[1][0], "ratio"))
        for e in [1e-4, 1e-5, 1e-6, 1e-7, 1e-8]:
            sp = cheapest(sp_rows, e, lambda r: r[0], lambda r: r[1], lambda r: r[3], monotone)
            s_sp = "%8.2f ms %-6s %.0e" % (1e3 * sp[2], sp[0], sp[1]) if sp else "not reached"
            cols = []
            for _, pool in pools:
                oc = cheapest(pool, e, lambda o: o[0], lambda o: o[1], lambda o: o[3], monotone)
                cols.append("%7.3f ms %-5s %.0e" % (1e3 * oc[2], oc[0], oc[1]) if oc else "not reached")
                cols.append("%.1fx" % (sp[2] / oc[2]) if sp and oc else "-")
            print("  %-7.0e %-24s %-26s %-7s %-26s %s" % (e, s_sp, cols[0], cols[1], cols[2], cols[3]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
