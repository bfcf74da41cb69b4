# tests/data/refine/cushion.yaml -- the large SP 16 example (cases/sp16/cushion-large.yaml as of
# 2026-12-18) at a corner of its uncertainty box (certify-uncertainty.yaml): funnel slope 1.86,
# vent and bulkhead Cd 0.7, leakage 0.0125 m^2; pinned for tests/test_refine.c.  The 50 kg sphere
# 25 cm from the wall has an energy-audit residual of 1.3e-6 at rtol 1e-8 (over the standard's
# 1e-6) and 4.3e-9 at 1e-10.
cushion:
  name: SP 16 example, large
  size: {width: 4.0 m, length: 4.0 m, height: 2.5 m}
  mass: 49 kg                     # the parts' sum, see above
  chambers:                       # top to bottom; one entry = single-chamber cushion
    - {name: upper, height: 1.25 m}
    - {name: lower, height: 1.25 m}
  bulkhead: {opening_area: 0.12 m^2, discharge_coefficient: 0.7}
  vents: {chamber: upper, count: 8, area: {min: 0.0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.7}  # area: all vents together
  leakage: {effective_area: 0.0125 m^2}          # seams + fabric permeability, per the paper Sec. 3.2.3
  inlet_valves: {area: 0.1 m^2}                # one-way refill from ambient when p < p_ambient
  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}
  # CALIBRATED for cushion.yaml and carried over (same fabric, same construction; no FEM of
  # this file's cushion): funnel slope 1.54, interval 1.54 .. 1.86 -- see cushion.yaml.
  top_sheet: {funnel_slope: 1.86}
  initial_overpressure: 0 Pa                   # pneumatic-frame cushions start at ambient; fan types do not
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
