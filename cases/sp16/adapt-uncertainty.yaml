# cases/sp16/adapt-uncertainty.yaml -- the SP 16 table of adapt.yaml, made safe for the cushion as it
# may be: the worst case of every area is taken over the estimation box and the box of the two
# parameters below (docs/adaptation.md, "Parameter uncertainty").  Every point of the parameter
# grid (nominal + 2^2 corners) solves each area's robust problem, so this table costs about five
# times adapt.yaml's; no maps, no sensitivity studies (they would be the nominal cushion's).
# Both ranges are assumptions of this project (as in certify-uncertainty.yaml), not measurements.
adapt:
  name: SP 16 example, sphere impactor, 5 x 5 areas, funnel slope and vent coefficient uncertain
  cushion: cushion.yaml
  standard: ../../standards/din14151-3.yaml
  impactor: {shape: sphere, radius: 0.3 m}
  position: centre
  domain:
    mass: {min: 50 kg, max: 150 kg}
    height: {min: 5 m, max: 16 m}
  errors: {mass: 10 kg, velocity: 0.7 m/s}
  areas: {mass: 5, velocity: 5}
  maps: {mass_points: 0, velocity_points: 0}
  uncertainty:
    robust: {levels: 2}
    parameters:
      - key: cushion.top_sheet.funnel_slope
        distribution: uniform
        min: 1.53
        max: 1.86
        provenance: calibrated
        # The OpenRadioss FEM of the full-scale cushion (docs/fem-comparison.md): fitted jointly to
        # the centre and off-centre records 1.541 (the bundled value), record by record 1.541 (150 kg)
        # and 1.855 (75 kg), outside the joint interval -- the hull of their intervals, 1.539-1.859,
        # rounded outwards, is carried here as a uniform range (a model-form spread has no known
        # distribution inside it).
        reason: "calibrated to the full-scale OpenRadioss FEM records (cases/fem/sp16/validation-centre.yaml, calibrate --per-record): hull 1.539-1.859 of the joint and the record-by-record 95 % intervals, rounded outwards; FEM results, not measurements"
      - key: cushion.vents.discharge_coefficient
        distribution: uniform
        min: 0.54
        max: 0.66
        provenance: assumed
        reason: "fabric vents under a flapping cover are not sharp-edged orifices: 0.6 +-10 %"
