# The passing SP 16 example certification (certify.yaml: cushion-large.yaml, vents 0.25 m^2) with
# what the project does not know: the verdict at the nominal inputs, the robust verdict over the
# box of the assumptions and the probability of failure over their distributions
# (docs/uncertainty.md).  Every range below is an assumption of this project or the FEM
# calibration's (no measurement of this cushion exists), stated with its reason.
certify:
  name: SP 16 example, large, passive vents 0.25 m^2, with parameter uncertainty
  date: 2026-12-13
  cushion: cushion-large.yaml
  standard: ../../standards/din14151-3.yaml
  vents: {area: 0.25 m^2}
  solver: {method: auto, rtol: 1e-8}
  # The edge impacts cost about ten centre runs each (the tip-over tail): this study, run by
  # `make run`, covers the centre and the wall; certify-uncertainty-full.yaml adds the edge.
  restrict: {positions: [centre, wall]}
  uncertainty:
    target_failure_probability: 1e-3
    confidence: 0.95
    samples: 200
    seed: 1
    robust: {levels: 2, local_evaluations: 8}
    parameters:
      - key: cushion.top_sheet.funnel_slope
        distribution: uniform
        min: 1.53
        max: 1.86
        # variable: the records disagree beyond their noise (tests_disagree) -- no single slope
        # fits both, so the spread is the model form's error, which scenes of other masses and
        # positions meet differently; every slope of the hull may be the one a scene sees, and
        # each must be safe (docs/uncertainty.md, "Nature")
        nature: variable
        provenance: calibrated
        # The OpenRadioss FEM of the full-scale cushion (docs/fem-comparison.md): fitted jointly to
        # the centre and off-centre records 1.541 (the bundled value), record by record 1.541 (150 kg)
        # and 1.855 (75 kg), outside the joint interval -- the hull of their intervals, 1.539-1.859,
        # rounded outwards, is carried here as a uniform range (a model-form spread has no known
        # distribution inside it).
        reason: "calibrated to the full-scale OpenRadioss FEM records (cases/fem/sp16/validation-centre.yaml, calibrate --per-record): hull 1.539-1.859 of the joint and the record-by-record 95 % intervals, rounded outwards; FEM results, not measurements"
      - key: cushion.vents.discharge_coefficient
        distribution: normal
        mean: 0.6
        sd: 0.05
        min: 0.5
        max: 0.7
        # epistemic: the coefficient of these vents is one value we do not know (the geometry of
        # the sewn openings is the design's, the same in every cushion made to it; their spread
        # from unit to unit is small against +-0.1); the lumped model takes one constant value for
        # every scene, and this is the uncertainty of that value, not a spread between jumps.  A
        # box that partly fails is then INCONCLUSIVE, not FAIL: a measurement of the vents decides
        nature: epistemic
        provenance: assumed
        reason: "0.6 is the textbook value of a sharp-edged orifice; fabric vents under a flapping cover are not sharp-edged: +-0.1 as a 2-sigma band"
      - key: cushion.bulkhead.discharge_coefficient
        distribution: normal
        mean: 0.6
        sd: 0.05
        min: 0.5
        max: 0.7
        # epistemic, for the reason of the vents: one opening of the design, one unknown value
        nature: epistemic
        provenance: assumed
        reason: "as the vents: an orifice value for openings in a flexible bulkhead"
      - key: cushion.leakage.effective_area
        distribution: uniform
        min: 0.005 m^2
        max: 0.02 m^2
        # variable: the seams and the fabric's permeability differ from unit to unit, grow with
        # wear and change when the fabric is wet; a certificate covers every cushion of the design
        # over its service life, so every leakage in the band occurs and must be safe
        nature: variable
        provenance: assumed
        reason: "seams and fabric permeability of the paper's demonstrator scaled to full size; a factor 2 either way"
      - key: scene.ground.friction
        distribution: uniform
        min: 0.2
        max: 0.6
        # variable: the ground differs from operation to operation
        nature: variable
        provenance: assumed
        reason: "the paper's 0.3 was 'chosen arbitrarily' for its FEM; fabric on wet asphalt to dry concrete spans roughly 0.2-0.6"
