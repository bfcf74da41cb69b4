# validation-closed.yaml -- the OpenRadioss FEM records (issue 17, tools/fem/) as drop tests for
# `cushion calibrate`.  THE RECORDS ARE FEM RESULTS, NOT MEASUREMENTS; each file's header
# names the deck, the OpenRadioss commit, the mesh and the run time.
# Written by tools/fem/make_validation.py.
validation:
  name: FEM records (OpenRadioss), vents closed
  cushion: ../../demonstrator/cushion.yaml
  filter: {cfc: 60, padding: mirror, pad_length: 10 ms}
  baseline: 20 ms               # the FEM's 30 ms of free fall: tare (cushion weight) removed
  onset: {threshold: 5 %}
  window: {before: 10 %, after: 25 %}
  fit_channel: ground_force
  weighting: peak
  columns:
    ground_force: F_plate
    acceleration: a_impactor
    pressure: {upper: p_upper, lower: p_lower}
  tests:
    - name: m10.7-v3-closed-h0.05
      data: m10.7-v3-closed-h0.05.csv
      impactor: {shape: sphere, mass: 10.7 kg, radius: 0.1 m}
      impact_velocity: 3 m/s
      vents: {area: 0 m^2}
    - name: m10.7-v5.5-closed-h0.05
      data: m10.7-v5.5-closed-h0.05.csv
      impactor: {shape: sphere, mass: 10.7 kg, radius: 0.1 m}
      impact_velocity: 5.5 m/s
      vents: {area: 0 m^2}
    - name: m10.7-v7-closed-h0.05
      data: m10.7-v7-closed-h0.05.csv
      impactor: {shape: sphere, mass: 10.7 kg, radius: 0.1 m}
      impact_velocity: 7 m/s
      vents: {area: 0 m^2}
    - name: m5.7-v3-closed-h0.05
      data: m5.7-v3-closed-h0.05.csv
      impactor: {shape: sphere, mass: 5.7 kg, radius: 0.1 m}
      impact_velocity: 3 m/s
      vents: {area: 0 m^2}
    - name: m5.7-v5.5-closed-h0.05
      data: m5.7-v5.5-closed-h0.05.csv
      impactor: {shape: sphere, mass: 5.7 kg, radius: 0.1 m}
      impact_velocity: 5.5 m/s
      vents: {area: 0 m^2}
    - name: m5.7-v7-closed-h0.05
      data: m5.7-v7-closed-h0.05.csv
      impactor: {shape: sphere, mass: 5.7 kg, radius: 0.1 m}
      impact_velocity: 7 m/s
      vents: {area: 0 m^2}
