#!/usr/bin/env python3
"""Check fem_extract.py on a made-up time history whose record is known in closed
form (no OpenRadioss needed): a ground impulse growing as a quadratic, a body
decelerating uniformly, chamber pressures, a cushion tilting at a known rate.

    python3 tools/fem/test_fem_extract.py        (exit status 0 = passed)
"""
import csv
import json
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fem_extract as fx  # noqa: E402

fails = []


def check(c, msg):
    if not c:
        fails.append(msg)
        print("FAIL:", msg)


with tempfile.TemporaryDirectory() as d:
    W = L = 2.0
    H = 1.0
    g = 9.81
    info = {"scene": "s.yaml", "cushion": "c.yaml", "mesh_size_m": 0.05, "nodes": 10, "elements": 5,
            "fabric": {"E11_Pa": 1, "E22_Pa": 1, "rho_kg_m3": 1}, "impact_velocity_m_s": "5",
            "first_contact_time_s": 0.0, "rigid_body_main_node": 99, "g": g,
            "impactor_lowest_point_z0_m": H + 0.01, "chambers": ["upper", "lower"],
            "p_amb_Pa": 101325.0, "corner_nodes": [1, 2, 3, 4, 5, 6, 7, 8],
            "width_m": W, "length_m": L, "height_m": H}
    json.dump(info, open(os.path.join(d, "CUSHION.json"), "w"))
    dt = 1e-4
    n = 200
    heads = ["time"]

    def lab(group, obj, k):
        return "%-40s %10d name%30s var %d" % (group, obj, "", k)
    cols = {}
    F0, decel, v0, tilt_rate = 1000.0, 50.0, -5.0, 0.01     # N/s... see below
    groups = [("TH_RWALL_FNZ", 1, lambda t: -(F0 * t + 2e4 * t * t))]   # force = -(F0 + 4e4 t), sign flipped by the wall
    groups += [("TH_NODE_VZ", 99, lambda t: v0 + decel * t),
               ("TH_NODE_DZ", 99, lambda t: -0.01 + v0 * t + 0.5 * decel * t * t)]
    groups += [("TH_MONV_P", 1, lambda t: 101325.0 + 1000 * t), ("TH_MONV_P", 2, lambda t: 101325.0 + 500 * t),
               ("TH_MONV_P", 3, lambda t: 131325.0)]
    # bottom corners 1..4 at (0,0), (W,0), (W,L), (0,L): the x = W edge lifts
    for node, lift in ((1, 0), (2, 1), (3, 1), (4, 0), (5, 0), (6, 0), (7, 0), (8, 0)):
        groups.append(("TH_NODE_DZ", node, (lambda lf: lambda t: lf * tilt_rate * t * W)(lift)))
    # the layout th_to_csv writes for the QA reference RBPLIT01: 15 global
    # labels but 12 global values per row, then the groups, labelled
    # "... var N" with N the index in the row; every row ends with a comma
    heads += ["INTERNAL ENERGY", "KINETIC ENERGY", "X-MOMENTUM", "Y-MOMENTUM", "Z-MOMENTUM", "MASS",
              "TIME STEP", "ROTATION ENERGY", "EXTERNAL WORK", "SPRING ENERGY", "CONTACT ENERGY",
              "HOURGLASS ENERGY", "ELASTIC CONTACT ENERGY", "FRICTIONAL CONTACT ENERGY",
              "DAMPING CONTACT ENERGY"]
    k = 13
    for gname, obj, f in groups:
        heads.append(lab(gname, obj, k))
        k += 1
    with open(os.path.join(d, "CUSHIONT01.csv"), "w") as f:
        f.write(",".join('"%s"' % h for h in heads) + "\n")
        for i in range(n):
            # like the engine: written at the first cycle after each interval, so
            # the times are irregular (0 .. 0.2 dt late); the record must be uniform
            t = i * dt + (0.2 * dt * ((i * 7919) % 13) / 13 if i else 0.0)
            f.write(",".join(["%.12e" % t] + ["%.6e" % (7.0 + q) for q in range(12)] +
                             ["%.12e" % gg[2](t) for gg in groups]) + ",\n")
    out = os.path.join(d, "rec.csv")
    fx.main([d, out])
    rows = [r for r in csv.reader(open(out)) if r and not r[0].startswith("#")]
    head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    check(head[:3] == ["t [s]", "F_plate [N]", "a_impactor [g]"], "header %r" % head)
    steps = [data[k + 1][0] - data[k][0] for k in range(len(data) - 1)]
    check(max(abs(h - dt) for h in steps) < 1e-9, "uniform record grid (steps %g .. %g)" % (min(steps), max(steps)))
    i = 100
    t = data[i][0]
    # linear interpolation of the quadratic impulse: force error <= 2e4 dt^2 / 8 / dt = 0.25 N
    check(abs(data[i][1] - (F0 + 4e4 * t)) < 1e-3 * F0, "ground force %g vs %g" % (data[i][1], F0 + 4e4 * t))
    check(abs(data[i][2] - (decel + g) / 9.80665) < 1e-5, "acceleration %g" % data[i][2])
    check(abs(data[i][3] - t) < 1e-9 and abs(data[i][4] - 0.5 * t) < 1e-9, "gauge pressures in kPa")
    zlow = H + 0.01 + (-0.01 + v0 * t + 0.5 * decel * t * t)
    check(abs(data[i][5] - (H - zlow)) < 1e-9, "penetration %g vs %g" % (data[i][5], H - zlow))
    slope = tilt_rate * t * W / W
    check(abs(data[i][6] / math.degrees(math.atan(slope)) - 1) < 1e-5, "tilt %g" % data[i][6])
    check(abs(data[i][7]) < 1e-12, "top tilt 0")
print("%d failed" % len(fails))
sys.exit(1 if fails else 0)
