# tests/data/sp16-geometric/cushion.yaml -- the SP 16 example cushion as it was before the FEM
# calibration (cases/sp16/cushion.yaml at 79a1ba0, 2026-12-18): the geometric funnel slope 1.
# PINNED FOR TESTS whose premise was built on it (a wall scene with about a centimetre of
# clearance at 0.5 m^2, tip-over trends without ground contact, ...): they test mechanisms
# (uncertainty rules, calibration round trips, tip-over physics), not the bundled cushion's
# calibration, which cases/sp16/cushion.yaml carries (1.54, docs/fem-comparison.md).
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
  top_sheet: {funnel_slope: 1}               # the geometric default (pinned)
  initial_overpressure: 0 Pa                   # pneumatic-frame cushions start at ambient; fan types do not
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
