#!/usr/bin/env python3
"""Write a `cushion calibrate` case file (docs/validation.md) for FEM records
made by run-case.sh / fem_extract.py, one test per record.

    tools/fem/make_validation.py OUT.yaml CUSHION.yaml RECORD.csv:SCENE.yaml ...

Each record is paired with the scene it was made from (impactor, vent setting,
position).  The impact velocity is the scene's (the FEM deck lets the impactor
fall freely to exactly that speed at first contact).  Paths in the output are
relative to OUT.yaml's folder.  The channels: F_plate (ground force, the fit
channel), a_impactor, the chamber pressures.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cushion_deck as cd  # noqa: E402


def fmt_num(x):
    return ("%.6g" % x)


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    out, cushion, pairs = argv[0], argv[1], argv[2:]
    base = os.path.dirname(os.path.abspath(out))
    rel = lambda p: os.path.relpath(os.path.abspath(p), base)  # noqa: E731
    tests = []
    chambers = None
    for pr in pairs:
        rec, scene = pr.split(":", 1)
        s = cd.read_scene(scene)
        doc = cd.load_yaml(scene)["scene"]
        if chambers is None:
            chambers = [n for n, _ in s["chambers"]]
        imp = s["impactor"]
        if imp["shape"] == "sphere":
            imps = "{shape: sphere, mass: %s kg, radius: %s m}" % (fmt_num(imp["mass"]), fmt_num(imp["radius"]))
        else:
            imps = "{shape: plate, mass: %s kg, width: %s m, length: %s m}" % (
                fmt_num(imp["mass"]), fmt_num(imp["width"]), fmt_num(imp["length"]))
        t = ["    - name: %s" % os.path.splitext(os.path.basename(rec))[0],
             "      data: %s" % rel(rec),
             "      impactor: %s" % imps,
             "      impact_velocity: %s m/s" % fmt_num(s["v0"]),
             "      vents: {area: %s m^2}" % fmt_num(s["vent_area"])]
        if s["xp"] or s["yp"]:
            t.append("      position: {x: %s m, y: %s m}" % (fmt_num(s["xp"]), fmt_num(s["yp"])))
        tests.append("\n".join(t))
        del doc
    lines = [
        "# %s -- the OpenRadioss FEM records (issue 17, tools/fem/) as drop tests for" % os.path.basename(out),
        "# `cushion calibrate`.  THE RECORDS ARE FEM RESULTS, NOT MEASUREMENTS; each file's header",
        "# names the deck, the OpenRadioss commit, the mesh and the run time.",
        "# Written by tools/fem/make_validation.py.",
        "validation:",
        "  name: FEM records (OpenRadioss)",
        "  cushion: %s" % rel(cushion),
        "  filter: {cfc: 60, padding: mirror, pad_length: 10 ms}",
        "  baseline: 20 ms               # the FEM's 30 ms of free fall: tare (cushion weight) removed",
        "  onset: {threshold: 5 %}",
        "  window: {before: 10 %, after: 25 %}",
        "  fit_channel: ground_force",
        "  weighting: peak",
        "  columns:",
        "    ground_force: F_plate",
        "    acceleration: a_impactor",
        "    pressure: {%s}" % ", ".join("%s: p_%s" % (c, c) for c in chambers),
        "  tests:",
    ] + tests
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("%s: %d tests" % (out, len(tests)))


if __name__ == "__main__":
    main(sys.argv[1:])
