# validation-centre.yaml -- the OpenRadioss FEM records (issue 17, tools/fem/) as drop tests for
# `cushion calibrate`.  THE RECORDS ARE FEM RESULTS, NOT MEASUREMENTS; each file's header
# names the deck, the OpenRadioss commit, the mesh and the run time.
# Written by tools/fem/make_validation.py.
validation:
  name: FEM records (OpenRadioss)
  cushion: ../../sp16/cushion.yaml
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
    - name: central-150kg-16m-h0.1
      data: central-150kg-16m-h0.1.csv
      impactor: {shape: sphere, mass: 150 kg, radius: 0.3 m}
      impact_velocity: 16.7501 m/s
      vents: {area: 0.3 m^2}
    - name: central-75kg-16m-h0.1
      data: central-75kg-16m-h0.1.csv
      impactor: {shape: sphere, mass: 75 kg, radius: 0.3 m}
      impact_velocity: 16.7501 m/s
      vents: {area: 0.3 m^2}
    - name: offcentre-150kg-16m-h0.1
      data: offcentre-150kg-16m-h0.1.csv
      impactor: {shape: sphere, mass: 150 kg, radius: 0.3 m}
      impact_velocity: 16.7501 m/s
      vents: {area: 0.3 m^2}
      position: {x: 0.25 m, y: 0 m}
    - name: offcentre-75kg-16m-h0.1
      data: offcentre-75kg-16m-h0.1.csv
      impactor: {shape: sphere, mass: 75 kg, radius: 0.3 m}
      impact_velocity: 16.7501 m/s
      vents: {area: 0.3 m^2}
      position: {x: 0.25 m, y: 0 m}
