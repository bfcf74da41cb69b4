# cases/sp16/slope-150kg-16m.yaml -- the cushion on sloped ground (10 degrees), 150 kg from 16 m
# 25 cm from the downhill (right) wall, leaving the window with 3 m/s, passive vents.
# Cushion: cushion.yaml (illustrative parameters, see there).  150 kg: the paper's worst case (Sec. 1).
# Why this scene: a real cushion flipped on a slope in a 2024 hotel fire (issue 3); 10 degrees is
# below the friction angle atan(0.3) = 16.7 deg, so the base can hold and tipping is the
# question.  2-4 m/s is the horizontal speed of a person leaving a window (issue 12); the model
# takes it, and the downhill direction, towards the same wall (the worst case).
# ASSUMED: slope, speed and the sphere of 0.3 m radius (the paper's safe assumption, Sec. 4.2);
# the vent setting is the small cushion's certification case's (certify-fails-edge.yaml), not a product's value.
scene:
  name: 10 deg slope, 25 cm from the downhill wall, 150 kg from 16 m with 3 m/s, passive vents
  cushion: cushion.yaml
  impactor: {shape: sphere, mass: 150 kg, radius: 0.3 m}
  drop: {height: 16 m, horizontal_velocity: 3 m/s}
  vents: {area: 0.5 m^2}
  position: {from_wall: 25 cm, wall: right}
  ground: {slope: 10 deg}
  outputs: [summary]
