# cases/fem/sp16/scenes/wall-150kg-16m.yaml -- the FEM reference case of issue 17 that the
# bundled scenes do not have: 150 kg 25 cm from the wall from 16 m on the SP 16 cushion, as
# cases/sp16/wall-75kg-16m.yaml with the 150 kg body (sphere 0.3 m, passive vents 0.3 m^2).
scene:
  name: impact 25 cm from the right wall, 150 kg from 16 m, passive vents
  cushion: ../../../sp16/cushion.yaml
  impactor: {shape: sphere, mass: 150 kg, radius: 0.3 m}
  drop: {height: 16 m}            # height of the body's lowest point above the ground
  vents: {area: 0.3 m^2}
  position: {from_wall: 25 cm, wall: right}
  outputs: [summary]
