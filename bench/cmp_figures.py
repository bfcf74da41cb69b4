#!/usr/bin/env python3
"""bench/cmp_figures.py OLD_CUSHION NEW_CUSHION SCENE.yaml... -- every number two builds report.

Runs `cushion simulate SCENE --json -` with both programs and compares every number of the two
result objects (figures, clip curves, error bars, tip-over histories), each relative to the scale
of the figure it belongs to: its own magnitude, at least 1 ms for a time, 1e-3 for a level in g or
a length, 1 for an energy residual (already relative) or a margin; an error bar and a clip-curve
level on the scale of their figure (the peak, the penetration).  Solver statistics (steps, right-
hand sides, CPU) are printed, not compared.  Prints the largest difference per scene and overall;
V=1 lists every number that differs by more than 1e-9.  Issue 14: a speed change must leave every
figure within 1e-9 of the build before it, e.g.

    git archive HEAD | tar -x -C /tmp/old && make -C /tmp/old -j2
    python3 bench/cmp_figures.py /tmp/old/cushion ./cushion cases/sp16/*-16m.yaml \
        cases/demonstrator/m*.yaml tests/extreme/*.yaml
"""
import json
import math
import os
import subprocess
import sys

VERBOSE = os.environ.get("V")
STATS = {"cpu_s", "steps", "event_steps", "rhs_evals"}


def leaves(d, path=""):
    if isinstance(d, dict):
        for k, v in d.items():
            yield from leaves(v, path + "." + k if path else k)
    elif isinstance(d, list):
        for i, v in enumerate(d):
            yield from leaves(v, "%s[%d]" % (path, i))
    else:
        yield path, d


def scale_of(path, d):
    last = path.split(".")[-1].split("[")[0]

    def fig(k):
        v = d.get(k)
        return abs(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else 0.0

    if path.startswith("clip_curve.continuous") or path.startswith("clip_curve.cumulative"):
        return max(fig("peak_accel_g"), 1e-3)
    if path.startswith("clip_curve.durations"):
        return 1e-3
    if path.startswith("numerical_error."):
        if last in ("clip_curve_g", "sampling_accel_g", "floor_accel_g"):
            return max(fig("peak_accel_g"), 1e-3)
        if last == "floor_length_m":
            return max(fig("max_penetration_m"), 1e-3)
        if last in d:
            return max(fig(last), 1e-3)
        return 1e-3
    if last == "energy_residual_rel" or "margin" in last:
        return 1.0
    if last.endswith("_N") or last.endswith("_Pa") or last.endswith("_J"):
        return 1.0
    return 1e-3  # times (s), lengths (m), speeds (m/s), levels (g), angles (rad)


def run(prog, scene):
    p = subprocess.run([prog, "simulate", scene, "--json", "-"], capture_output=True, text=True)
    if p.returncode not in (0, 1):
        return None, p.returncode
    return json.loads(p.stdout), p.returncode


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    old, new, scenes = sys.argv[1], sys.argv[2], sys.argv[3:]
    worst = (0.0, "", "")
    for sc in scenes:
        a, ra = run(old, sc)
        b, rb = run(new, sc)
        if a is None or b is None or ra != rb:
            print("%s: exit status %s vs %s" % (sc, ra, rb))
            worst = (math.inf, sc, "exit status")
            continue
        la, lb = dict(leaves(a)), dict(leaves(b))
        if la.keys() != lb.keys():
            print("%s: keys differ: %s" % (sc, sorted(set(la) ^ set(lb))))
            worst = (math.inf, sc, "keys")
        sw = (0.0, "")
        for k, x in la.items():
            if k.split(".")[-1] in STATS or k not in lb:
                continue
            y = lb[k]
            if isinstance(x, (bool, str)) or x is None or y is None or isinstance(y, (bool, str)):
                if x != y:
                    print("  %s %s: %r vs %r" % (sc, k, x, y))
                    sw = (math.inf, k)
                continue
            r = abs(x - y) / max(abs(x), abs(y), scale_of(k, a))
            if r > 1e-9 and VERBOSE:
                print("  %s %s: %.17g vs %.17g  (%.2e)" % (sc, k, x, y, r))
            if r > sw[0]:
                sw = (r, k)
        st = lambda d, k: d.get("solver", {}).get(k)
        print("%-50s largest %.2e %-40s steps %s/%s rhs %s/%s" % (sc, sw[0], sw[1], st(a, "steps"), st(b, "steps"),
                                                              st(a, "rhs_evals"), st(b, "rhs_evals")))
        if sw[0] > worst[0]:
            worst = (sw[0], sc, sw[1])
    print("LARGEST: %.3e  %s  %s" % worst)
    sys.exit(0 if worst[0] <= 1e-9 else 1)


main()
