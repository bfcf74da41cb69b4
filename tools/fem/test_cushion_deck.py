#!/usr/bin/env python3
"""Checks of the deck generator's mesh that OpenRadioss's starter would otherwise
find the hard way (it refuses open monitored volumes) or not at all (a wrong
volume).  Runs without OpenRadioss:

    python3 tools/fem/test_cushion_deck.py        (exit status 0 = all passed)
"""
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cushion_deck as cd  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
failures = []


def check(cond, msg):
    if not cond:
        failures.append(msg)
        print("FAIL:", msg)


def edges(elems):
    cnt = {}
    for e in elems:
        for k in range(len(e)):
            a, b = e[k], e[(k + 1) % len(e)]
            key = (min(a, b), max(a, b))
            cnt[key] = cnt.get(key, 0) + 1
    return cnt


def enclosed_volume(m, elems):
    """Volume of a closed surface; each element oriented away from the centroid
    of the surface's nodes (the surfaces here are star-shaped about it)."""
    ids = sorted({n for e in elems for n in e})
    c = [sum(m.nodes[i - 1][k] for i in ids) / len(ids) for k in range(3)]
    vol = 0.0
    for e in elems:
        P = [[m.nodes[i - 1][k] - c[k] for k in range(3)] for i in e]
        tris = [(P[0], P[1], P[2])] if len(P) == 3 else [(P[0], P[1], P[2]), (P[0], P[2], P[3])]
        for a, b, d in tris:
            det = (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0])
                   + a[2] * (b[0] * d[1] - b[1] * d[0]))
            vol += abs(det) / 6.0
    return vol


def chamber_elems(m, s, c):
    nch = len(s["chambers"])
    names = ["top" if c == 0 else "bulkhead%d" % c, "wall_c%d_x" % (c + 1), "wall_c%d_y" % (c + 1),
             "bottom" if c == nch - 1 else "bulkhead%d" % (c + 1)]
    return [e for n in names for e in m.parts[n]["elems"]]


def run(scene, h):
    s = cd.read_scene(os.path.join(ROOT, scene))
    s["fabric_mass"] = 10.0
    m, info = cd.build_mesh(s, h, 0.03)
    W, L, H = s["W"], s["L"], s["H"]
    tag = "%s h=%g" % (scene, h)
    z = H
    for c, (name, hc) in enumerate(s["chambers"]):
        el = chamber_elems(m, s, c)
        bad = [k for k, v in edges(el).items() if v != 2]
        check(not bad, "%s: chamber %s surface not closed (%d edges not shared by two elements)"
              % (tag, name, len(bad)))
        v = enclosed_volume(m, el)
        check(abs(v - W * L * hc) < 1e-9 * W * L * hc + 1e-12,
              "%s: chamber %s volume %.9g, expected %.9g" % (tag, name, v, W * L * hc))
        z -= hc
    tube = m.parts["frame_x"]["elems"] + m.parts["frame_y"]["elems"]
    bad = [k for k, v in edges(tube).items() if v != 2]
    check(not bad, "%s: frame tube not closed (%d edges)" % (tag, len(bad)))
    r = s["frame_d"] / 2
    n = info["nphi"]
    eo = info["frame_axis_offset"]
    axis = 2 * (W + L) - 8 * eo
    vt = 0.5 * n * r * r * math.sin(2 * math.pi / n) * axis    # mitred polygonal tube
    # the polygon's corner points lie on the circle, so at the mitre the
    # polygon cross-section is exact: volume = section x axis length
    v = 0.0
    ids = sorted({q for e in tube for q in e})
    check(all(m.nodes[i - 1][2] <= H + 1e-12 for i in ids), "%s: frame above the top sheet" % tag)
    # enclosed volume of the (non-convex, torus-like) tube: divergence theorem
    # with outward normals taken from the tube axis
    for part, vd in (("frame_x", 0), ("frame_y", 1)):
        for e in m.parts[part]["elems"]:
            P = [m.nodes[i - 1] for i in e]
            cen = [sum(p[k] for p in P) / len(P) for k in range(3)]
            tris = [(P[0], P[1], P[2])] if len(P) == 3 else [(P[0], P[1], P[2]), (P[0], P[2], P[3])]
            for a, b, d in tris:
                u = [b[k] - a[k] for k in range(3)]
                w = [d[k] - a[k] for k in range(3)]
                nrm = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
                # outward = away from the axis point nearest the centroid
                ax = [min(max(cen[0], eo), W - eo), min(max(cen[1], eo), L - eo), H - r]
                out = [cen[k] - ax[k] for k in range(3)]
                sgn = 1.0 if sum(nrm[k] * out[k] for k in range(3)) > 0 else -1.0
                g = [(a[k] + b[k] + d[k]) / 3 for k in range(3)]
                v += sgn * sum(g[k] * nrm[k] for k in range(3)) / 6.0
    check(abs(v - vt) < 1e-6 * vt, "%s: frame volume %.6g, expected %.6g" % (tag, v, vt))
    # the tube is sewn to the top sheet along y = r etc. and to the walls at z = H - r
    top_nodes = {q for e in m.parts["top"]["elems"] for q in e}
    shared = top_nodes & set(ids)
    stations = len(ids) // n
    check(len(shared) == stations, "%s: %d top-sheet nodes on the tube, expected %d" % (tag, len(shared), stations))
    walls = {q for p in m.parts for q in (e2 for el in m.parts[p]["elems"] for e2 in el) if p.startswith("wall")}
    check(not (walls & set(ids)), "%s: frame tube nodes on a wall" % tag)
    # fabric area = box + bulkheads + tube surface
    nb = len(s["chambers"]) - 1
    a_box = 2 * W * L + 2 * (W + L) * H + nb * W * L
    a_tube = n * 2 * r * math.sin(math.pi / n) * axis
    area = sum(cd.elem_area(m, e) for p in m.parts.values() if p["kind"] != "impactor" for e in p["elems"])
    check(abs(area - a_box - a_tube) < 1e-6 * area, "%s: fabric area %.6g, expected %.6g" % (tag, area, a_box + a_tube))
    # the deck is written and names every part it refers to
    with tempfile.TemporaryDirectory() as d:
        p = cd.write_deck(s, m, info, d, "T", 0.1, 1e-4, {})
        txt = open(os.path.join(d, "T_0000.rad")).read()
        check(txt.count("/MONVOL/COMMU1/") == len(s["chambers"]), "%s: one COMMU1 per chamber" % tag)
        check(abs(p["rho_kg_m3"] * area * s["t_fabric"] - 10.0) < 1e-9, "%s: fabric mass" % tag)
        for line in txt.splitlines():
            if len(line) > 100 and not line.startswith("#"):
                check(False, "%s: deck line longer than 100 characters: %r" % (tag, line[:40]))
                break
    # impactor starts above the sheet and reaches it at the scene's speed
    v0 = s["v0"]
    check(abs(info["v_start"] ** 2 + 2 * s["g"] * info["gap0"] - v0 * v0) < 1e-9 * v0 * v0,
          "%s: free fall to the impact speed" % tag)


for scene, h in (("cases/demonstrator/m10.7-v5.5-open.yaml", 0.05),
                 ("cases/demonstrator/m5.7-v3-closed.yaml", 0.025),
                 ("cases/sp16/wall-75kg-16m.yaml", 0.1),
                 ("cases/sp16/plate-150kg-16m.yaml", 0.1)):
    run(scene, h)
print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
