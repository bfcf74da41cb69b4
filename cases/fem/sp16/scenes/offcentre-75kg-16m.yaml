# cases/fem/sp16/scenes/offcentre-75kg-16m.yaml -- the FEM reference case of issue 17 that the
# bundled scenes do not have: 75 kg 25 cm off-centre from 16 m on the SP 16 cushion, as
# cases/sp16/offcentre-150kg-16m.yaml with the 75 kg body (sphere 0.3 m, passive vents 0.3 m^2).
scene:
  name: impact 25 cm off-centre, 75 kg from 16 m, passive vents
  cushion: ../../../sp16/cushion.yaml
  impactor: {shape: sphere, mass: 75 kg, radius: 0.3 m}
  drop: {height: 16 m}            # height of the body's lowest point above the ground
  vents: {area: 0.3 m^2}
  position: {offset: 25 cm, direction: right}
  outputs: [summary]
