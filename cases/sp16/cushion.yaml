# cases/sp16/cushion.yaml -- full-scale SP 16 example: a pneumatic-frame rescue cushion for jumps
# from up to 16 m, two stacked chambers separated by a horizontal bulkhead.
#
# ILLUSTRATIVE PARAMETERS.  This is not the data sheet of any real product.  Where the numbers
# come from:
#   - height 1.7 m: the paper (adaptive-rescue-cushion-paper.txt, Sec. 1) names 170 cm as the
#     typical height of a rescue cushion; two chambers of equal height: the paper's Sec. 3.2.2
#     describes a bulkhead "dividing the airbag horizontally into two chambers of the same height".
#   - 3.5 m x 3.5 m side: twice the paper's 1:2 demonstrator (1.75 m side, Sec. 3.2.2, footnote 1).
#   - frame tube 0.2 m: twice the demonstrator's 0.1 m airframe diameter (Sec. 3.2.2).
#   - 8 vents in the upper chamber: the demonstrator has 8 vents (Sec. 3.2.2); their chamber is assumed.
#   - vents closed = area 0: the paper, Sec. 3.1 ("the minimum effective venting area relates to
#     completely closed valves").
#   - leakage through seams and fabric: its existence is from Sec. 3.2.3 of the paper; its size
#     (0.01 m^2) is ASSUMED.
#   - mass 44 kg: ASSUMED, the sum of the parts below (no product's data sheet); it is the
#     declared mass the standard's 50 kg limit checks.  A light coated fabric:
#       envelope (top, bottom, 4 sides: 48.3 m^2) + bulkhead (12.25 m^2) = 60.55 m^2
#         at 0.40 kg/m^2 (polyurethane-coated polyamide)                         24.2 kg
#       frame tubes, 0.2 m diameter: 2 rings of 14 m + 4 posts of 1.7 m = 34.8 m,
#         21.9 m^2 at 0.55 kg/m^2 (the pressure-bearing tube, a heavier weave)    12.0 kg
#       8 vents with closures at 0.35 kg                                          2.8 kg
#       inlet valves, handles, carrying straps, seam tapes                       4.5 kg
#       sum                                                                      43.5 kg -> 44 kg
#     The same cushion in a heavier PVC-coated polyester (cushion-heavy.yaml, 55 kg) fails that
#     limit: cases/sp16/certify-heavy-cushion.yaml.  The cushion's weight also holds it down
#     against tip-over (docs/model.md): the lighter cushion's stability margins are slightly
#     smaller (150 kg sphere 25 cm from the wall: 0.311 instead of 0.314 at 55 kg; tipped below 0).
#   - ASSUMED, no source: maximum vent area 1.0 m^2 (all vents together), bulkhead
#     opening 0.05 m^2, discharge coefficients 0.6 (a sharp-edged orifice), inlet valves 0.1 m^2,
#     frame pressure 0.3 bar, no initial overpressure (a pneumatic-frame cushion's airbag fills
#     through its inlet valves and starts at ambient pressure).
#   - ambient: standard sea-level pressure, 20 degC; g = 9.81 m/s^2 as in DIN 14151-3 (paper Sec. 2.1).
# Every key is documented in docs/input.md.
cushion:
  name: SP 16 example
  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}
  mass: 44 kg                     # the parts' sum, see above
  chambers:                       # top to bottom; one entry = single-chamber cushion
    - {name: upper, height: 0.85 m}
    - {name: lower, height: 0.85 m}
  bulkhead: {opening_area: 0.05 m^2, discharge_coefficient: 0.6}
  vents: {chamber: upper, count: 8, area: {min: 0.0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.6}  # area: all vents together
  leakage: {effective_area: 0.01 m^2}          # seams + fabric permeability, per the paper Sec. 3.2.3
  inlet_valves: {area: 0.1 m^2}                # one-way refill from ambient when p < p_ambient
  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}
  # CALIBRATED (was the geometric default 1, an assumption): the funnel slope fitted jointly to
  # the four OpenRadioss FEM records of this cushion at the centre and 25 cm off-centre
  # (cases/fem/sp16/validation-centre.yaml, `cushion calibrate ... --fit funnel_slope
  # --per-record`; docs/fem-comparison.md; tests/test_fem.c): 1.541, rated "fair" (0.64-0.77,
  # "poor" 0.30-0.48 at 1).  Fitted record by record: 1.541 (150 kg) and 1.855 (75 kg), outside
  # the joint 95 % interval (1.540 .. 1.542): the records disagree beyond their noise (model-form
  # error), so the interval carried on is the hull of their intervals, 1.539 .. 1.859 (the uncertainty
  # cases take it as 1.53 .. 1.86).
  # THE RECORDS ARE FEM RESULTS (the demonstrator's fabric on a full-scale deck), NOT MEASUREMENTS.
  top_sheet: {funnel_slope: 1.54}
  initial_overpressure: 0 Pa                   # pneumatic-frame cushions start at ambient; fan types do not
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
