# tests/data/sp16-cushion-pocket.yaml -- the SP 16 example of cases/sp16/cushion.yaml pinned for
# test_adapt_uncert.c (the bundled file's funnel slope may be recalibrated), changed so that the
# smallest clearance of a light body (45-55 kg at 14-15 m/s, sphere, centre) has a pocket inside a
# box of the bulkhead opening: inflated to 15 kPa above ambient, with a fixed vent of 0.3 m^2 (so
# every setting is that vent) and a bulkhead opening of 0.005 m^2 (the box's lower end).  Between
# about 0.04 and 0.065 m^2 of bulkhead the body's rebound changes (a bounce more or less) and the
# clearance drops from about 0.85 m to 0.61 m; at 0.005 and 0.115 m^2 it is 0.83 and 0.88 m.
cushion:
  name: SP 16 example, 15 kPa, fixed vent, small bulkhead (test)
  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}
  mass: 44 kg
  chambers:
    - {name: upper, height: 0.85 m}
    - {name: lower, height: 0.85 m}
  bulkhead: {opening_area: 0.005 m^2, discharge_coefficient: 0.6}
  vents: {chamber: upper, count: 8, area: {min: 0.3 m^2, max: 0.3 m^2}, discharge_coefficient: 0.6}
  leakage: {effective_area: 0.01 m^2}
  inlet_valves: {area: 0.1 m^2}
  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}
  initial_overpressure: 15000 Pa
  top_sheet: {funnel_slope: 1}
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
