# cases/sp16/cushion-heavy.yaml -- the SP 16 example (cushion.yaml) in a heavier fabric: a
# pneumatic-frame rescue cushion for jumps from up to 16 m, two stacked chambers separated by a
# horizontal bulkhead.  Only the mass differs from cushion.yaml.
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
#   - mass 55 kg: ASSUMED, the sum of the parts below.  The same cushion as cushion.yaml, made
#     of a heavier PVC-coated polyester:
#       envelope + bulkhead, 60.55 m^2 at 0.55 kg/m^2                            33.3 kg
#       frame tubes, 21.9 m^2 at 0.65 kg/m^2                                     14.2 kg
#       8 vents with closures at 0.35 kg                                          2.8 kg
#       inlet valves, handles, carrying straps, seam tapes                       4.5 kg
#       sum                                                                      54.8 kg -> 55 kg
#     55 kg exceeds the 50 kg limit of standards/din14151-3.yaml: certify-heavy-cushion.yaml
#     FAILs on the declared mass although every scene of the matrix passes.
#   - ASSUMED, no source: maximum vent area 1.0 m^2 (all vents together), bulkhead
#     opening 0.05 m^2, discharge coefficients 0.6 (a sharp-edged orifice), inlet valves 0.1 m^2,
#     frame pressure 0.3 bar, no initial overpressure (a pneumatic-frame cushion's airbag fills
#     through its inlet valves and starts at ambient pressure).
#   - ambient: standard sea-level pressure, 20 degC; g = 9.81 m/s^2 as in DIN 14151-3 (paper Sec. 2.1).
# Every key is documented in docs/input.md.
cushion:
  name: SP 16 example, heavy fabric
  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}
  mass: 55 kg                     # the parts' sum, see above
  chambers:                       # top to bottom; one entry = single-chamber cushion
    - {name: upper, height: 0.85 m}
    - {name: lower, height: 0.85 m}
  bulkhead: {opening_area: 0.05 m^2, discharge_coefficient: 0.6}
  vents: {chamber: upper, count: 8, area: {min: 0.0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.6}  # area: all vents together
  leakage: {effective_area: 0.01 m^2}          # seams + fabric permeability, per the paper Sec. 3.2.3
  inlet_valves: {area: 0.1 m^2}                # one-way refill from ambient when p < p_ambient
  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}
  # CALIBRATED for cushion.yaml and carried over (same fabric, same construction; no FEM of
  # this file's cushion): funnel slope 1.54, interval 1.539 .. 1.859 -- see cushion.yaml.
  top_sheet: {funnel_slope: 1.54}
  initial_overpressure: 0 Pa                   # pneumatic-frame cushions start at ambient; fan types do not
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
