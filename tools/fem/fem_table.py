#!/usr/bin/env python3
"""Figures of FEM records for docs/fem-comparison.md: peak ground force (tared), its
continuous 3 ms clip, maximum penetration, pulse duration, maximum tilt.

    tools/fem/fem_table.py RECORD.csv...

Tare: the mean of the first 20 ms (the impactor's free fall; the cushion's weight).
3 ms clip (continuous): the highest level the force stays above for 3 ms without a break,
max over t of min F on [t, t + 3 ms].  Duration: from the first to the last sample above 5 %
of the peak.  Printed as one markdown row per record.
"""
import csv
import os
import sys


def figures(path):
    rows = [r for r in csv.reader(open(path)) if r and not r[0].startswith("#")]
    head = [h.strip() for h in rows[0]]
    data = [[float(x) for x in r] for r in rows[1:]]
    col = {h.split(" [")[0]: i for i, h in enumerate(head)}
    t = [r[0] for r in data]
    dt = t[1] - t[0]
    F = [r[col["F_plate"]] for r in data]
    n0 = max(1, int(round(0.020 / dt)))
    tare = sum(F[:n0]) / n0
    F = [f - tare for f in F]
    peak = max(F)
    w = max(1, int(round(0.003 / dt)))
    clip = max(min(F[k:k + w + 1]) for k in range(len(F) - w))
    above = [k for k, f in enumerate(F) if f > 0.05 * peak]
    dur = (above[-1] - above[0]) * dt
    ends_inside = above[-1] < len(F) - 1
    pen = max(r[col["x_pen"]] for r in data)
    tilt = max(r[col["tilt"]] for r in data) if "tilt" in col else float("nan")
    return peak, clip, pen, dur, ends_inside, tilt


def main(argv):
    if not argv:
        sys.exit(__doc__)
    print("| record | peak N | 3 ms clip N | max penetration m | duration s | max tilt deg |")
    print("|---|---|---|---|---|---|")
    for p in argv:
        peak, clip, pen, dur, inside, tilt = figures(p)
        print("| %s | %.0f | %.0f | %.3f | %.3f%s | %.2f |" % (
            os.path.basename(p)[:-4], peak, clip, pen, dur, "" if inside else " (record ends)", tilt))


if __name__ == "__main__":
    main(sys.argv[1:])
