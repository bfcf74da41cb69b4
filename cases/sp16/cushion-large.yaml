# cases/sp16/cushion-large.yaml -- the SP 16 example made larger so that one passive vent setting
# passes the whole DIN 14151-3 test matrix, the edge impacts included (cases/sp16/certify.yaml).
#
# ILLUSTRATIVE PARAMETERS, like cushion.yaml (the 3.5 m x 3.5 m x 1.7 m example, whose sources
# and assumptions this file shares unless said here).  What differs, and why:
#   - 4.0 m x 4.0 m x 2.5 m instead of 3.5 x 3.5 x 1.7: ASSUMED, within the standard's minima
#     (landing area 3.5 m x 3.5 m, height 1.7 m; standards/din14151-3.yaml).  The extra height
#     is stroke: with the FEM-calibrated funnel slope (1.54, cushion.yaml) the top sheet engages
#     less of the body and the cushion is softer, so the 150 kg body needs more depth: at 2.0 m
#     it reaches the ground at the wall and on the edge (measured 2026-12-18: 16 PASS, 8 FAIL);
#     the wider base holds the cushion down against tip-over, which the taller body makes worse
#     (2.5 m on a 3.5 m base tips under the 150 kg body on the edge).
#   - bulkhead opening 0.12 m^2 instead of 0.05: ASSUMED (no source for either).  A larger
#     opening lets the lower chamber's air work sooner.
#   - mass 49 kg: ASSUMED, the parts' sum in lighter fabrics than cushion.yaml's (at its 0.40 and
#     0.55 kg/m^2 this size would weigh 57 kg, over the standard's 50 kg):
#       envelope (top, bottom, 4 sides: 72 m^2) + bulkhead (16 m^2) = 88 m^2
#         at 0.34 kg/m^2 (a light polyurethane-coated polyamide)                   29.9 kg
#       frame tubes, 0.2 m diameter: 2 rings of 16 m + 4 posts of 2.5 m = 42 m,
#         26.4 m^2 at 0.45 kg/m^2 (a lighter pressure-bearing weave)               11.9 kg
#       8 vents with closures at 0.35 kg                                           2.8 kg
#       inlet valves, handles, carrying straps, seam tapes                        4.5 kg
#       sum                                                                       49.1 kg -> 49 kg
#     The cushion's weight holds it down on the edge: at 46 kg the 150 kg edge impacts are
#     INCONCLUSIVE (stability margin 0.012-0.022), at 49 kg they pass with 0.064-0.073.
#   - chambers of 1.25 m each (two of the same height, as in cushion.yaml).
# Every key is documented in docs/input.md.
cushion:
  name: SP 16 example, large
  size: {width: 4.0 m, length: 4.0 m, height: 2.5 m}
  mass: 49 kg                     # the parts' sum, see above
  chambers:                       # top to bottom; one entry = single-chamber cushion
    - {name: upper, height: 1.25 m}
    - {name: lower, height: 1.25 m}
  bulkhead: {opening_area: 0.12 m^2, discharge_coefficient: 0.6}
  vents: {chamber: upper, count: 8, area: {min: 0.0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.6}  # area: all vents together
  leakage: {effective_area: 0.01 m^2}          # seams + fabric permeability, per the paper Sec. 3.2.3
  inlet_valves: {area: 0.1 m^2}                # one-way refill from ambient when p < p_ambient
  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}
  # CALIBRATED for cushion.yaml and carried over (same fabric, same construction; no FEM of
  # this file's cushion): funnel slope 1.54, interval 1.539 .. 1.859 -- see cushion.yaml.
  top_sheet: {funnel_slope: 1.54}
  initial_overpressure: 0 Pa                   # pneumatic-frame cushions start at ambient; fan types do not
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
