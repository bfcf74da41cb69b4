# tests/data/demonstrator-cushion-slope1.yaml -- the 1:2 demonstrator of cases/demonstrator/cushion.yaml
# pinned for the tests of adapt over parameter uncertainty (test_adapt_uncert.c): at the geometric
# funnel slope 1, so that those tests do not move when the bundled file is recalibrated.
# cases/demonstrator/cushion.yaml -- the paper's 1:2 scale laboratory demonstrator of the adaptive
# rescue cushion (adaptive-rescue-cushion-paper.txt, Sec. 3.2.2 and Fig. 4, 8).
#
# FROM THE PAPER:
#   - airbag height 0.85 m, side length 1.75 m, airframe (frame tube) diameter 0.1 m (Sec. 3.2.2);
#   - a horizontal bulkhead divides the airbag into two chambers of the same height (Sec. 3.2.2);
#   - 8 vents with actuators (Sec. 3.2.2: "8 vents' actuators");
#   - mass: fabric 10.4 kg + adaptive valves with actuators 8.8 kg = 19.2 kg (Sec. 3.2.2);
#   - closed vents have zero venting area (Sec. 3.1: "the minimum effective venting area relates
#     to completely closed valves");
#   - leakage exists (seams and fabric permeability, Sec. 3.2.3) but the paper gives no number.
# ASSUMED (the paper gives no value; plausible choices, see docs/model.md):
#   - maximum total vent area 0.08 m^2 (all 8 vents fully open);
#   - bulkhead opening 0.02 m^2; discharge coefficients 0.6 (sharp-edged orifices);
#   - leakage effective area 0.003 m^2;
#   - vents in the upper chamber; no inlet valves (none are described for the demonstrator);
#   - frame pressure 0.3 bar; fabric thickness 1 mm (the default); start at ambient pressure.
# Every key is documented in docs/input.md.
cushion:
  name: adaptive rescue cushion demonstrator (1:2 scale)
  size: {width: 1.75 m, length: 1.75 m, height: 0.85 m}
  mass: 19.2 kg                   # 10.4 kg fabric + 8.8 kg valves and actuators (paper)
  chambers:                       # top to bottom, equal heights (paper)
    - {name: upper, height: 0.425 m}
    - {name: lower, height: 0.425 m}
  bulkhead: {opening_area: 0.02 m^2, discharge_coefficient: 0.6}          # assumed
  vents: {chamber: upper, count: 8, area: {min: 0 m^2, max: 0.08 m^2}, discharge_coefficient: 0.6}  # max assumed
  leakage: {effective_area: 0.003 m^2}         # assumed size
  frame: {tube_diameter: 0.1 m, pressure: 0.3 bar}   # diameter from the paper, pressure assumed
  # the geometric default (the bundled file carries the FEM-calibrated 1.07)
  top_sheet: {funnel_slope: 1}
  initial_overpressure: 0 Pa
ambient: {pressure: 101325 Pa, temperature: 20 degC, gravity: 9.81 m/s^2}
