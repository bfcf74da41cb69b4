# cases/demonstrator/cushion-wide-vents.yaml -- the 1:2 demonstrator of cushion.yaml with a wider
# adjustable vent range (0 to 0.4 m^2 instead of 0 to 0.08 m^2), for the adaptation studies of
# cases/demonstrator/adapt-wide-vents.yaml.
#
# WHY: with the bundled range the lumped model's 3 ms clip force falls monotonically with the vent
# area up to 0.08 m^2 everywhere in the paper's domain (5-25 kg, 5-15 m/s) and no constraint is
# reached, so the optimal, robust and passive settings are all "fully open" and adaptation gains
# nothing (docs/paper-comparison.md).  The paper's cushion evidently had a range in which the force
# has an interior minimum (its Fig. 11-14); in this model that needs about 0.2-0.35 m^2.
# ASSUMED: the maximum 0.4 m^2 (8 vents of 0.05 m^2 each); everything else is cushion.yaml's.
cushion:
  name: adaptive rescue cushion demonstrator (1:2 scale), wide vent range
  size: {width: 1.75 m, length: 1.75 m, height: 0.85 m}
  mass: 19.2 kg                   # 10.4 kg fabric + 8.8 kg valves and actuators (paper)
  chambers:                       # top to bottom, equal heights (paper)
    - {name: upper, height: 0.425 m}
    - {name: lower, height: 0.425 m}
  bulkhead: {opening_area: 0.02 m^2, discharge_coefficient: 0.6}          # assumed
  vents: {chamber: upper, count: 8, area: {min: 0 m^2, max: 0.4 m^2}, discharge_coefficient: 0.6}  # max assumed (see above)
  leakage: {effective_area: 0.003 m^2}         # assumed size
  frame: {tube_diameter: 0.1 m, pressure: 0.3 bar}   # diameter from the paper, pressure assumed
  top_sheet: {funnel_slope: 1.07}   # CALIBRATED against the FEM, as in cushion.yaml
  initial_overpressure: 0 Pa
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
