# cases/sp16/edge-150kg-16m.yaml -- impact on the edge itself: 150 kg from 16 m, the body's lowest
# point on the right wall line, i.e. on the frame tube, passive vents.
# Cushion: cushion.yaml (illustrative parameters, see there).  150 kg: the paper's worst case (Sec. 1).
# Why this scene: the 2024 hotel fire of issue 3/12, where the mat flipped after the first jumper hit
# its edge; jumpers land on the frame tube or within a hand's width of it (issue 12).  The
# tip-over model (docs/model.md Sec. 11.2) puts the load on the tube's outer half: a lever
# outside the base.
# ASSUMED: the body is a rigid sphere of 0.3 m radius (the paper's safe assumption, Sec. 4.2);
# the vent setting is the small cushion's certification case's (certify-fails-edge.yaml), not a product's value.
scene:
  name: impact on the edge (frame tube), 150 kg from 16 m, passive vents
  cushion: cushion.yaml
  impactor: {shape: sphere, mass: 150 kg, radius: 0.3 m}
  drop: {height: 16 m}            # height of the body's lowest point above the ground
  vents: {area: 0.5 m^2}
  position: {from_wall: 0 m, wall: right}
  outputs: [summary]
