#!/usr/bin/python3
"""iso18571_reference.py -- an independent, slow numpy rendering of the ISO/TS 18571 rating.

It exists to cross-check src/valid/iso18571.c, which it shares no code with: where the C code carries
the path sums forward through a two-row DTW, this builds the whole accumulated-cost matrix and
back-tracks the warping path explicitly.  It prints the scores of the analytic cases that
tests/test_iso18571.c checks (those expected values were produced by this script):

    /usr/bin/python3 tools/iso18571_reference.py

Formulas and parameters: docs/iso18571.md.
"""

import numpy as np

A0, B0, KZ = 0.05, 0.5, 2.0
EPS_P, KP = 0.2, 1.0
EPS_M, KM = 0.5, 1.0
EPS_S, KS = 2.0, 1.0
BAND = 0.1
W = (0.4, 0.2, 0.2, 0.2)


def pearson(a, b):
    if np.std(a) == 0 or np.std(b) == 0:
        return 1.0 if np.array_equal(a, b) else 0.0
    return float(np.corrcoef(a, b)[0, 1])


def score(e, eps, k):
    return 1.0 if e <= 0 else 0.0 if e >= eps else ((eps - e) / eps) ** k


def rate(T, C, dt):
    n = len(T)
    tn = np.max(np.abs(T))
    a, b = A0 * tn, B0 * tn
    d = np.abs(C - T)
    c = ((b - d) / (b - a)) ** KZ
    c[d < a] = 1.0
    c[d > b] = 0.0
    Z = c.mean()

    best, shift = pearson(T, C), 0
    for m in range(1, int(np.floor(EPS_P * n)) + 1):
        lag = pearson(T[:-m], C[m:])
        if lag > best:
            best, shift = lag, m
        lead = pearson(T[m:], C[:-m])
        if lead > best:
            best, shift = lead, -m
    m, limit = abs(shift), EPS_P * n
    EP = 1.0 if m == 0 else 0.0 if m >= limit else ((limit - m) / limit) ** KP
    Ts, Cs = (T[:n - m], C[m:]) if shift >= 0 else (T[m:], C[:n - m])

    L = len(Ts)
    r = min(L, max(1, int(np.ceil(BAND * L))))
    D = np.full((L, L), np.inf)
    for i in range(L):
        for j in range(max(0, i - r + 1), min(L, i + r)):
            cost = (Cs[i] - Ts[j]) ** 2
            if i == 0 and j == 0:
                D[i, j] = cost
                continue
            prev = min(D[i - 1, j] if i > 0 else np.inf,
                       D[i, j - 1] if j > 0 else np.inf,
                       D[i - 1, j - 1] if i > 0 and j > 0 else np.inf)
            D[i, j] = cost + prev
    i = j = L - 1
    path = [(i, j)]
    while i > 0 or j > 0:
        cand = []
        if i > 0:
            cand.append((D[i - 1, j], i - 1, j))
        if j > 0:
            cand.append((D[i, j - 1], i, j - 1))
        if i > 0 and j > 0:
            cand.append((D[i - 1, j - 1], i - 1, j - 1))
        _, i, j = cand[int(np.argmin([q[0] for q in cand]))]
        path.append((i, j))
    P = np.array(path[::-1])
    xw, yw = Cs[P[:, 0]], Ts[P[:, 1]]
    e_mag = np.abs(xw - yw).sum() / np.abs(yw).sum()
    EM = score(e_mag, EPS_M, KM)

    def smooth_slope(v):
        g = np.gradient(v, dt)
        s = np.empty(L)
        for k in range(L):
            h = min(4, k, L - 1 - k)
            s[k] = g[k - h:k + h + 1].mean()
        return s

    st, sc = smooth_slope(Ts), smooth_slope(Cs)
    e_slope = np.abs(sc - st).sum() / np.abs(st).sum()
    ES = score(e_slope, EPS_S, KS)
    R = W[0] * Z + W[1] * EP + W[2] * EM + W[3] * ES
    return Z, EP, EM, ES, R, shift


def main():
    dt = 1e-4
    t = np.arange(600) * dt

    def g(tc, s):
        return np.exp(-0.5 * ((t - tc) / s) ** 2)

    cases = {
        "A: 0.9 g(32.5 ms, 5 ms) vs g(30 ms, 4 ms)": (g(0.03, 0.004), 0.9 * g(0.0325, 0.005)),
        "B: g(27,4) - 0.4 g(37,4) vs g(30,4) - 0.5 g(40,3)":
            (g(0.03, 0.004) - 0.5 * g(0.04, 0.003), g(0.027, 0.004) - 0.4 * g(0.037, 0.004)),
        "C: 0.8 cos(150 t - 0.3) + 0.1 t / 60 ms vs cos(150 t) (sloped ends)":
            (np.cos(150.0 * t), 0.8 * np.cos(150.0 * t - 0.3) + 0.1 * t / 0.06),
    }
    for name, (T, C) in cases.items():
        print("%s: Z %.12f EP %.12f EM %.12f ES %.12f R %.12f shift %d" % ((name,) + rate(T, C, dt)))
    tp = np.arange(1500) * dt
    print("published check: R %.12f" % rate(np.sin(20 * tp), 1.3 * np.sin(20 * tp), dt)[4])


if __name__ == "__main__":
    main()
