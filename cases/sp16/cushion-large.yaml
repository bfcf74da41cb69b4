# cases/sp16/cushion-large.yaml -- the SP 16 example made larger so that one passive vent setting
# passes the whole DIN 14151-3 test matrix, the edge impacts included (cases/sp16/certify.yaml).
#
# ILLUSTRATIVE PARAMETERS, like cushion.yaml (the 3.5 m x 3.5 m x 1.7 m example, whose sources
# and assumptions this file shares unless said here).  What differs, and why:
#   - 4.0 m x 4.0 m x 2.0 m instead of 3.5 x 3.5 x 1.7: ASSUMED, within the standard's minima
#     (landing area 3.5 m x 3.5 m, height 1.7 m; standards/din14151-3.yaml).  The extra height
#     is stroke: on the edge (on the frame tube) the 150 kg body of the small example reaches the
#     ground; the wider base holds the cushion down against tip-over, which the taller body alone
#     makes worse (2.0 m on a 3.5 m base tips under the 150 kg body on the edge).
#   - bulkhead opening 0.12 m^2 instead of 0.05: ASSUMED (no source for either).  A larger
#     opening lets the lower chamber's air work sooner: the 50 kg plate at the centre stays
#     below 60 g with a vent small enough to hold the 150 kg body on the edge.
#   - mass 49 kg: ASSUMED, the parts' sum in a lighter fabric than cushion.yaml's (at 0.40 kg/m^2
#     this size would weigh 53 kg, over the standard's 50 kg):
#       envelope (top, bottom, 4 sides: 64 m^2) + bulkhead (16 m^2) = 80 m^2
#         at 0.35 kg/m^2 (a lighter polyurethane-coated polyamide)                28.0 kg
#       frame tubes, 0.2 m diameter: 2 rings of 16 m + 4 posts of 2.0 m = 40 m,
#         25.1 m^2 at 0.55 kg/m^2                                                 13.8 kg
#       8 vents with closures at 0.35 kg                                           2.8 kg
#       inlet valves, handles, carrying straps, seam tapes                        4.5 kg
#       sum                                                                       49.1 kg -> 49 kg
#   - chambers of 1.0 m each (two of the same height, as in cushion.yaml).
# Every key is documented in docs/input.md.
cushion:
  name: SP 16 example, large
  size: {width: 4.0 m, length: 4.0 m, height: 2.0 m}
  mass: 49 kg                     # the parts' sum, see above
  chambers:                       # top to bottom; one entry = single-chamber cushion
    - {name: upper, height: 1.0 m}
    - {name: lower, height: 1.0 m}
  bulkhead: {opening_area: 0.12 m^2, discharge_coefficient: 0.6}
  vents: {chamber: upper, count: 8, area: {min: 0.0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.6}  # area: all vents together
  leakage: {effective_area: 0.01 m^2}          # seams + fabric permeability, per the paper Sec. 3.2.3
  inlet_valves: {area: 0.1 m^2}                # one-way refill from ambient when p < p_ambient
  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}
  initial_overpressure: 0 Pa                   # pneumatic-frame cushions start at ambient; fan types do not
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
