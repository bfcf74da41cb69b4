# cases/sp16/certify.yaml -- a certification that PASSES: the large SP 16 example
# (cushion-large.yaml: 4.0 m x 4.0 m x 2.0 m, 49 kg) with one passive vent setting against
# DIN 14151-3 (as data in standards/din14151-3.yaml), every scene of the test matrix including the
# impacts on the edge (the standard's matrix.edge_distance, on the frame tube).
# `cushion certify cases/sp16/certify.yaml --pdf`; keys in docs/certify.md.
#
# The vent area 0.44 m^2 is ASSUMED, chosen for this example, not a product's value.  It sits in
# a narrow window, and the margins say so: the 50 kg plate at the centre has a 59.2 g clip
# against 60 g (+1.3 %, the smallest margin of the run), so more than about 0.46 m^2 of vent puts
# the 150 kg body on the edge at the limits of the rigid-body reading (its side walls start to
# wrinkle: INCONCLUSIVE) and less than about 0.43 m^2 puts the light body over 60 g.  The small
# example (cushion.yaml, 3.5 m x 3.5 m x 1.7 m) has no such window: certify-fails-edge.yaml.
certify:
  name: SP 16 example, large, passive vents 0.44 m^2
  date: 2026-12-13                # the dossier's date (from the input, so a re-run gives the same bytes)
  cushion: cushion-large.yaml
  standard: ../../standards/din14151-3.yaml
  vents: {area: 0.44 m^2}
  solver: {method: auto, rtol: 1e-8}
