# cases/sp16/certify-fails-edge.yaml -- an example that FAILS, for a stated reason: the SP 16
# example cushion (cushion.yaml, 3.5 m x 3.5 m x 1.7 m, 44 kg, the FEM-calibrated funnel slope
# 1.54) with passive vents against DIN 14151-3 (standards/din14151-3.yaml).  The reason: the
# cushion is too shallow for the 150 kg body where the walls give way -- 25 cm from the wall the
# 150 kg sphere reaches the ground, and on the edge of the cushion (the standard's
# matrix.edge_distance, 0 m: on the frame tube) the 150 kg bodies and the 75 kg sphere do (FAIL).
# Every scene at the centre and off-centre passes.  The OpenRadioss FEM of this cushion shows
# the same at the wall: the body reaches the ground (docs/fem-comparison.md).
# `cushion certify cases/sp16/certify-fails-edge.yaml`; keys in docs/certify.md.
#
# The vent setting is a fixed, passive one: ASSUMED, chosen for this example, not a product's
# value.  A single passive setting has to serve every mass of the matrix (150, 75 and 50 kg):
# large vents let the heavy body through to the ground, small ones make the light body's
# deceleration high -- the conflict the paper's adaptive cushion addresses.  Measured 2026-12-18:
# at 0.1 m^2 the 50 kg body at the centre is at 52.9 g of 60 g and the 150 kg body keeps 0.18 m
# of clearance there; from 0.05 to 0.2 m^2 the 150 kg sphere reaches the ground at the wall and
# on the edge, and from 0.15 m^2 up more scenes at the wall and on the edge do.  A larger
# cushion that passes: certify.yaml.  The same matrix with the edge and sloped-ground scenes as
# single runs: edge-150kg-16m.yaml, slope-150kg-16m.yaml.  To certify an adaptive cushion, name
# its settings table instead: vents: {table: adaptation.yaml}.
certify:
  name: SP 16 example, passive vents 0.1 m^2 (fails at the wall and on the edge)
  date: 2026-12-13                # the dossier's date (from the input, so a re-run gives the same bytes)
  cushion: cushion.yaml
  standard: ../../standards/din14151-3.yaml
  vents: {area: 0.1 m^2}
  solver: {method: auto, rtol: 1e-8}
