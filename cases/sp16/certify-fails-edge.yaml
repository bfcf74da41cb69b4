# cases/sp16/certify-fails-edge.yaml -- an example that FAILS, for a stated reason: the SP 16
# example cushion (cushion.yaml, 3.5 m x 3.5 m x 1.7 m, 44 kg) with passive vents against
# DIN 14151-3 (standards/din14151-3.yaml).  The reason: on the edge of the cushion (the standard's
# matrix.edge_distance, 0 m: on the frame tube) the 150 kg sphere reaches the ground and the
# 150 kg plate tips the cushion over (FAIL); the side walls wrinkle under the 75 kg bodies there
# (INCONCLUSIVE).  Every scene off the edge passes.  `cushion certify
# cases/sp16/certify-fails-edge.yaml`; keys in docs/certify.md.
#
# The vent setting is a fixed, passive one: ASSUMED, chosen for this example, not a product's
# value.  A single passive setting has to serve every mass of the matrix (150, 75 and 50 kg):
# large vents let the heavy body through to the ground, small ones make the light body's
# deceleration high -- the conflict the paper's adaptive cushion addresses.  With this model,
# 0.3 m^2 (the bundled scenes' value) keeps the 75 and 50 kg bodies above 60 g, 0.6 m^2 lets the
# 150 kg body reach the ground 25 cm from the wall; 0.5 m^2 keeps every scene off the edge inside
# its limits (the 150 kg wall impact by about a centimetre of clearance).  On the edge no vent
# area of this cushion passes: from 0 to 0.35 m^2 the 150 kg body tips it over, from 0.25 m^2 up
# the 150 kg sphere reaches the ground (docs/certify.md).  A larger cushion that passes:
# certify.yaml.  The same matrix with the edge and sloped-ground scenes as single runs:
# edge-150kg-16m.yaml, slope-150kg-16m.yaml.  To certify an adaptive cushion, name its settings
# table instead: vents: {table: adaptation.yaml}.
certify:
  name: SP 16 example, passive vents 0.5 m^2 (fails on the edge)
  date: 2026-12-13                # the dossier's date (from the input, so a re-run gives the same bytes)
  cushion: cushion.yaml
  standard: ../../standards/din14151-3.yaml
  vents: {area: 0.5 m^2}
  solver: {method: auto, rtol: 1e-8}
