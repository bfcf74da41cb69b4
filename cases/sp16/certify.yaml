# cases/sp16/certify.yaml -- certify the SP 16 example cushion against DIN 14151-3 (as data in
# standards/din14151-3.yaml) with passive vents.  `cushion certify cases/sp16/certify.yaml`;
# keys in docs/certify.md.
#
# The vent setting is a fixed, passive one: ASSUMED, chosen for this example, not a product's
# value.  A single passive setting has to serve every mass of the matrix (150, 75 and 50 kg):
# large vents let the heavy body through to the ground, small ones make the light body's
# deceleration high -- the conflict the paper's adaptive cushion addresses.  With this model,
# 0.3 m^2 (the bundled scenes' value) keeps the 75 and 50 kg bodies above 60 g, 0.6 m^2 lets the
# 150 kg body reach the ground 25 cm from the wall; 0.5 m^2 keeps every scene off the edge inside
# its limits (the 150 kg wall impact by about a centimetre of clearance).  On the edge (the
# standard's matrix.edge_distance, on the frame tube) the 150 kg sphere reaches the ground and the
# side walls wrinkle under the 150 kg plate and the 75 kg bodies: no passive setting of this
# example is safe there (docs/certify.md).  The same matrix with the edge and sloped-ground scenes
# as single runs: edge-150kg-16m.yaml, slope-150kg-16m.yaml.  To certify an adaptive cushion, name
# its settings table instead: vents: {table: adaptation.yaml}.
certify:
  name: SP 16 example, passive vents 0.5 m^2
  date: 2026-12-13                # the dossier's date (from the input, so a re-run gives the same bytes)
  cushion: cushion.yaml
  standard: ../../standards/din14151-3.yaml
  vents: {area: 0.5 m^2}
  solver: {method: auto, rtol: 1e-8}
