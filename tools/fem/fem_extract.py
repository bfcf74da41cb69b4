#!/usr/bin/env python3
"""Turn one OpenRadioss run of a cushion_deck.py deck into a small drop-test
record in the project's CSV format (docs/validation.md "The records"), so that
`cushion calibrate` can load it like a measured drop test.

    tools/fem/fem_extract.py RUNDIR OUT.csv [--name CUSHION] [--every 1]
                             [--commit SHA] [--command TEXT]

RUNDIR holds the deck (NAME_0000.rad, NAME_0001.rad), NAME.json written by
cushion_deck.py, the listings NAME_0000.out / NAME_0001.out and the time
history NAMET01 converted by th_to_csv (NAMET01.csv; run
`th_to_csv NAMET01` in RUNDIR first).

Columns written (units in the headers):
  t [s]            FEM time (first contact at the time given in the header)
  F_plate [N]      ground reaction: the rigid wall's normal impulse, differenced
                   (mean force over each interval), NOT tared: the cushion's
                   weight is in it, the case's `baseline:` removes it
  a_impactor [g]   specific contact force on the impactor (accelerometer:
                   0 in free fall, +1 at rest), from its velocity, differenced
  p_<chamber> [kPa] gauge pressure of each chamber
  x_pen [m]        penetration: depth of the impactor's lowest point below the
                   undeformed top sheet
  tilt [deg]       inclination of the plane through the cushion's bottom corners
  tilt_top [deg]   same through the top corners
"""
import argparse
import csv
import json
import math
import os
import re
import sys

G_N = 9.80665


def die(msg):
    sys.exit("fem_extract.py: " + msg)


def read_th_csv(path):
    """th_to_csv output: a header of labels and rows of numbers (each row ends
    with a comma).  Returns (labels, columns of numbers).  th_to_csv prints a
    fixed list of global-variable names, which can be longer than the number
    of globals the T01 file holds (older files: 12); the TH-group labels end
    in "var N" with N the column's index in the row, which is what `column`
    uses, so the groups are found exactly either way."""
    with open(path) as f:
        rows = list(csv.reader(f))
    head = [h.strip() for h in rows[0] if h.strip() != ""]
    data = [[float(x) for x in r if x.strip() != ""] for r in rows[1:] if r]
    if not data:
        die("%s: no data rows" % path)
    n = min(len(r) for r in data)
    cols = [list(c) for c in zip(*[r[:n] for r in data])]
    return head, cols


def column(head, cols, group, obj):
    """The column of TH group title `group` and object id `obj`."""
    pat = re.compile(r"^%s\s+%d(\s.*)?\svar (\d+)$" % (re.escape(group), obj))
    hits = [pat.match(h) for h in head]
    hits = [h for h in hits if h]
    if len(hits) != 1:
        die("column %s object %d: %d matches in the time history" % (group, obj, len(hits)))
    k = int(hits[0].group(2))
    if k >= len(cols):
        die("column %s object %d: index %d beyond the %d columns" % (group, obj, k, len(cols)))
    return cols[k]


def globals_by_name(head, cols):
    """Global variables by name, when the header's global block matches the data."""
    ngroup = sum(1 for h in head if re.search(r"\svar \d+$", h))
    nglob_labels = len(head) - 1 - ngroup
    nglob_data = len(cols) - 1 - ngroup
    if nglob_labels != nglob_data:
        return {}
    return {head[i].upper(): cols[i] for i in range(1, 1 + nglob_data)}


def resample_uniform(cols, dt):
    """All columns linearly interpolated at t_k = t_0 + k dt up to the last time."""
    t = cols[0]
    n = int(math.floor((t[-1] - t[0]) / dt + 1e-9)) + 1
    grid = [t[0] + k * dt for k in range(n)]
    out = [grid] + [[0.0] * n for _ in cols[1:]]
    j = 0
    for k, tk in enumerate(grid):
        while j + 2 < len(t) and t[j + 1] < tk:
            j += 1
        t0, t1 = t[j], t[j + 1]
        w = (tk - t0) / (t1 - t0) if t1 > t0 else 0.0
        w = min(max(w, 0.0), 1.0)
        for c in range(1, len(cols)):
            y = cols[c]
            out[c][k] = y[j] + w * (y[j + 1] - y[j])
    return out


def diff_mean(t, y):
    """Mean rate of y over each sample interval, centred: (y[k+1]-y[k-1])/(t[k+1]-t[k-1])."""
    n = len(t)
    out = [0.0] * n
    for k in range(n):
        a, b = max(0, k - 1), min(n - 1, k + 1)
        out[k] = (y[b] - y[a]) / (t[b] - t[a]) if t[b] > t[a] else 0.0
    return out


def listing_facts(path):
    facts = {}
    if not os.path.exists(path):
        return facts
    with open(path, errors="replace") as f:
        txt = f.read()
    facts["normal_termination"] = "NORMAL TERMINATION" in txt
    m = re.search(r"TOTAL NUMBER OF CYCLES\s*:\s*(\d+)", txt)
    if m:
        facts["cycles"] = int(m.group(1))
    m = re.search(r"ELAPSED TIME\s*[.:= ]*\s*([0-9.E+-]+)\s*s", txt)
    if m:
        facts["elapsed_s"] = float(m.group(1))
    # energy error column of the cycle printout
    errs = []
    for line in txt.splitlines():
        p = line.split()
        if len(p) >= 8 and p[0].isdigit() and p[3] in ("NODE", "SHELL", "SH_3N", "INTER", "RBODY"):
            pct = [q for q in p if q.endswith("%")]
            if pct:
                try:
                    errs.append(float(pct[0].rstrip("%")))
                except ValueError:
                    pass
    if errs:
        facts["max_abs_energy_error_percent"] = max(abs(e) for e in errs)
    return facts


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("rundir")
    ap.add_argument("out")
    ap.add_argument("--name", default="CUSHION")
    ap.add_argument("--every", type=int, default=1, help="keep every n-th sample")
    ap.add_argument("--dt", type=float, default=1e-4, help="uniform sample interval of the record, s (default 1e-4)")
    ap.add_argument("--commit", default="", help="OpenRadioss commit (for the header)")
    ap.add_argument("--command", default="", help="the deck command line (for the header)")
    a = ap.parse_args(argv)
    R = a.rundir
    info = json.load(open(os.path.join(R, a.name + ".json")))
    head, cols = read_th_csv(os.path.join(R, a.name + "T01.csv"))
    # The engine writes the time history at the first cycle after each interval,
    # so its times are irregular (steps 0.98-1.2 x the interval); a drop-test
    # record needs a uniform grid.  Every column is interpolated linearly onto
    # t_k = k dt; forces and accelerations are then differences of the
    # interpolated impulse and velocity, i.e. means over each interval.
    cols = resample_uniform(cols, a.dt)
    t = cols[0]
    H = info["height_m"]
    # ground reaction from the normal impulse on the wall
    imp = column(head, cols, "TH_RWALL_FNZ", 1)
    F = diff_mean(t, imp)
    late = F[len(F) // 2:]
    if sum(late) < 0:                    # the plate is pressed: make it positive
        F = [-x for x in F]
    master = info["rigid_body_main_node"]
    vz = column(head, cols, "TH_NODE_VZ", master)
    dz = column(head, cols, "TH_NODE_DZ", master)
    g = info["g"]
    acc = [(x + g) / G_N for x in diff_mean(t, vz)]
    z0 = info["impactor_lowest_point_z0_m"]
    xpen = [H - (z0 + d) for d in dz]
    chambers = info["chambers"]
    p = [column(head, cols, "TH_MONV_P", i + 1) for i in range(len(chambers))]
    pamb = info["p_amb_Pa"]
    corners = info["corner_nodes"]
    W, L = info["width_m"], info["length_m"]

    def tilt(nodes):
        zz = [column(head, cols, "TH_NODE_DZ", n) for n in nodes]
        out = []
        for k in range(len(t)):
            z00, zW0, zWL, z0L = (c[k] for c in zz)
            sx = ((zW0 + zWL) - (z00 + z0L)) / (2 * W)
            sy = ((z0L + zWL) - (z00 + zW0)) / (2 * L)
            out.append(math.degrees(math.atan(math.hypot(sx, sy))))
        return out
    tb, tt = tilt(corners[:4]), tilt(corners[4:])
    facts = listing_facts(os.path.join(R, a.name + "_0001.out"))
    # energy balance from the global columns of the time history:
    # d(IE + KE + rotation + contact + hourglass) = external work (gravity, gas pressure)
    allg = globals_by_name(head, cols)
    gl = {key: allg[key] for key in ("INTERNAL ENERGY", "KINETIC ENERGY", "ROTATION ENERGY",
                                     "EXTERNAL WORK", "CONTACT ENERGY", "HOURGLASS ENERGY")
          if key in allg}
    if "INTERNAL ENERGY" in gl and "KINETIC ENERGY" in gl and "EXTERNAL WORK" in gl:
        def stored(k):
            return sum(gl[q][k] for q in gl if q != "EXTERNAL WORK")
        ref = max(gl["KINETIC ENERGY"]) or 1.0
        res = max(abs(stored(k) - stored(0) - (gl["EXTERNAL WORK"][k] - gl["EXTERNAL WORK"][0]))
                  for k in range(len(t)))
        facts["energy_balance_residual_of_max_KE"] = "%.3g" % (res / ref)
    with open(a.out, "w") as f:
        f.write("# FEM RECORD -- OpenRadioss explicit FEM of the cushion, NOT a measurement (issue 17).\n")
        f.write("# Made by tools/fem/fem_extract.py from a deck of tools/fem/cushion_deck.py:\n")
        if a.command:
            f.write("#   %s\n" % a.command)
        f.write("# scene %s, cushion %s\n" % (info["scene"], info["cushion"]))
        if a.commit:
            f.write("# OpenRadioss %s (starter with the open reader + tools/fem/open-reader-fixes.patch, SMP engine)\n" % a.commit)
        f.write("# mesh %g m: %d nodes, %d elements; fabric E11 %.4g Pa, E22 %.4g Pa, rho %.4g kg/m^3\n" % (
            info["mesh_size_m"], info["nodes"], info["elements"], info["fabric"]["E11_Pa"],
            info["fabric"]["E22_Pa"], info["fabric"]["rho_kg_m3"]))
        f.write("# impact %.4g m/s, first contact at t = %.4f s; engine: %s\n" % (
            float(info["impact_velocity_m_s"]), info["first_contact_time_s"],
            ", ".join("%s %s" % (k, v) for k, v in sorted(facts.items()))))
        f.write("# F_plate: rigid-wall reaction, untared (cushion weight included); pressures gauge.\n")
        hdr = ["t [s]", "F_plate [N]", "a_impactor [g]"] + ["p_%s [kPa]" % c for c in chambers] + \
              ["x_pen [m]", "tilt [deg]", "tilt_top [deg]"]
        f.write(",".join(hdr) + "\n")
        for k in range(0, len(t), a.every):
            row = [t[k], F[k], acc[k]] + [(pc[k] - pamb) / 1000 for pc in p] + [xpen[k], tb[k], tt[k]]
            f.write(",".join("%.6g" % v for v in row) + "\n")
    print("%s: %d samples, peak F_plate %.1f N, max x_pen %.3f m" % (
        a.out, (len(t) + a.every - 1) // a.every, max(F), max(xpen)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
