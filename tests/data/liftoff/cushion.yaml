# tests/data/liftoff/cushion.yaml -- the large SP 16 example (cases/sp16/cushion-large.yaml as of
# 2026-12-18) at one point of its uncertainty box (certify-uncertainty.yaml), pinned here for
# tests/test_liftoff.c: funnel slope 1.8254, vent Cd 0.6394, bulkhead Cd 0.5682, leakage
# 0.01038 m^2.  With a 50 kg plate at the centre the contact force reaches zero on the way up
# just before the plate leaves the lower chamber's footprint (x = 1.25 m): a lift-off next to a
# chamber top, which the solver once lost when it cut the step at the top.
cushion:
  name: SP 16 example, large
  size: {width: 4.0 m, length: 4.0 m, height: 2.5 m}
  mass: 49 kg                     # the parts' sum, see above
  chambers:                       # top to bottom; one entry = single-chamber cushion
    - {name: upper, height: 1.25 m}
    - {name: lower, height: 1.25 m}
  bulkhead: {opening_area: 0.12 m^2, discharge_coefficient: 0.5682240075823518}
  vents: {chamber: upper, count: 8, area: {min: 0.0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.6393794150889938}  # area: all vents together
  leakage: {effective_area: 0.010379444406129644 m^2}          # seams + fabric permeability, per the paper Sec. 3.2.3
  inlet_valves: {area: 0.1 m^2}                # one-way refill from ambient when p < p_ambient
  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}
  # CALIBRATED for cushion.yaml and carried over (same fabric, same construction; no FEM of
  # this file's cushion): funnel slope 1.54, interval 1.54 .. 1.86 -- see cushion.yaml.
  top_sheet: {funnel_slope: 1.8254264489148855}
  initial_overpressure: 0 Pa                   # pneumatic-frame cushions start at ambient; fan types do not
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
