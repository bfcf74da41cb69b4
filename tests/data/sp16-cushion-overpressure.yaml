# tests/data/sp16-cushion-overpressure.yaml -- the SP 16 example of cases/sp16/cushion.yaml pinned
# for test_adapt_pbox.c (the bundled file's funnel slope may be recalibrated), inflated to 15 kPa
# above ambient: between about 12 and 20 kPa the smallest clearance of a light body is not
# monotone in the initial overpressure (a bounce more or less), so the worst over that range lies
# inside it, where a grid of its ends cannot see it.
cushion:
  name: SP 16 example, 15 kPa initial overpressure (test)
  size: {width: 3.5 m, length: 3.5 m, height: 1.7 m}
  mass: 44 kg
  chambers:
    - {name: upper, height: 0.85 m}
    - {name: lower, height: 0.85 m}
  bulkhead: {opening_area: 0.05 m^2, discharge_coefficient: 0.6}
  vents: {chamber: upper, count: 8, area: {min: 0.0 m^2, max: 1.0 m^2}, discharge_coefficient: 0.6}
  leakage: {effective_area: 0.01 m^2}
  inlet_valves: {area: 0.1 m^2}
  frame: {tube_diameter: 0.2 m, pressure: 0.3 bar}
  initial_overpressure: 15000 Pa
  top_sheet: {funnel_slope: 1}
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
