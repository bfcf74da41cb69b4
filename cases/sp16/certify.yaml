# cases/sp16/certify.yaml -- a certification that PASSES: the large SP 16 example
# (cushion-large.yaml: 4.0 m x 4.0 m x 2.5 m, 49 kg, the FEM-calibrated funnel slope 1.54) with one
# passive vent setting against DIN 14151-3 (as data in standards/din14151-3.yaml), every scene of
# the test matrix including the impacts on the edge (the standard's matrix.edge_distance, on the
# frame tube).  `cushion certify cases/sp16/certify.yaml --pdf`; keys in docs/certify.md.
#
# The vent area 0.25 m^2 is ASSUMED, chosen for this example, not a product's value.  Measured
# 2026-12-18 with this cushion: 0.2, 0.25 and 0.3 m^2 pass all 24 scenes, 0.44 m^2 puts the 150 kg
# sphere on the edge on the ground.  The smallest margins of the run are on the edge with 150 kg:
# clearance 0.085 m (+3.4 %) for the sphere, stability margin 0.073 for the plate.  This PASS is
# the nominal model's at the calibrated slope: at the upper end of the slope's interval (1.86) the
# two 150 kg edge impacts reach the ground (FAIL); certify-uncertainty.yaml shows what the verdict
# is worth over the interval.  The small example (cushion.yaml, 3.5 m x 3.5 m x 1.7 m) has no
# passing setting: certify-fails-edge.yaml.
certify:
  name: SP 16 example, large, passive vents 0.25 m^2
  date: 2026-12-13                # the dossier's date (from the input, so a re-run gives the same bytes)
  cushion: cushion-large.yaml
  standard: ../../standards/din14151-3.yaml
  vents: {area: 0.25 m^2}
  solver: {method: auto, rtol: 1e-8}
