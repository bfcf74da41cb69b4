# tests/data/liftoff/plate-50kg.yaml -- 50 kg plate, centre, 16 m, vents 0.25 m^2 (test_liftoff.c)
scene:
  name: lift-off next to the chamber top
  cushion: cushion.yaml
  impactor: {shape: plate, mass: 50 kg, width: 0.5 m, length: 0.5 m}
  drop: {height: 16 m}
  vents: {area: 0.25 m^2}
  solver: {method: auto, rtol: 1e-8}
  outputs: [summary]
