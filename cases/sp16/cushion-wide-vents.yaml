# cases/sp16/cushion-wide-vents.yaml -- the SP 16 example (cushion.yaml) with a wider vent range,
# 0 to 3.0 m^2 for all vents together (ASSUMED, like the 1.0 m^2 of cushion.yaml).  With 1.0 m^2 the
# clip force falls monotonically with the vent area for every jumper and the ground is never
# reached, so "fully open" is optimal everywhere and there is nothing to adapt
# (docs/paper-comparison.md); this range reaches the ground-contact limit of the heavy jumpers.
# Everything else as in cushion.yaml (see its comments for the sources).
cushion:
  name: SP 16 example, wide vent range
  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}
  mass: 55 kg
  chambers:                       # top to bottom; one entry = single-chamber cushion
    - {name: upper, height: 0.85 m}
    - {name: lower, height: 0.85 m}
  bulkhead: {opening_area: 0.05 m^2, discharge_coefficient: 0.6}
  vents: {chamber: upper, count: 8, area: {min: 0.0 m^2, max: 3.0 m^2}, discharge_coefficient: 0.6}  # area: all vents together
  leakage: {effective_area: 0.01 m^2}          # seams + fabric permeability, per the paper Sec. 3.2.3
  inlet_valves: {area: 0.1 m^2}                # one-way refill from ambient when p < p_ambient
  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}
  # CALIBRATED for cushion.yaml and carried over (same fabric, same construction; no FEM of
  # this file's cushion): funnel slope 1.54, interval 1.539 .. 1.859 -- see cushion.yaml.
  top_sheet: {funnel_slope: 1.54}
  initial_overpressure: 0 Pa                   # pneumatic-frame cushions start at ambient; fan types do not
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
