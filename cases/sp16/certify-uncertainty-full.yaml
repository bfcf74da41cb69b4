# The SP 16 example certification (certify.yaml) over the whole test matrix with what the project
# does not know: the same uncertainty block as certify-uncertainty.yaml, which restricts the study
# to the centre and the wall.  Here the edge scenes are in too: the 150 kg ones fail at the
# nominal inputs already (their robust search stops at the nominal run), the 75 kg ones are
# inconclusive there, and the Monte Carlo sampling of both stops at the first look that proves
# P(fail) above the target (docs/uncertainty.md); the 50 kg ones pass and get the whole study.
# Each edge run costs about ten centre runs (the tip-over model).
# Every range below is an assumption of this project (no measurement of this cushion exists),
# stated with its reason.
certify:
  name: SP 16 example, passive vents 0.5 m^2, with parameter uncertainty, full matrix
  date: 2026-12-13
  cushion: cushion.yaml
  standard: ../../standards/din14151-3.yaml
  vents: {area: 0.5 m^2}
  solver: {method: auto, rtol: 1e-8}
  uncertainty:
    target_failure_probability: 1e-3
    confidence: 0.95
    samples: 200
    seed: 1
    robust: {levels: 2, local_evaluations: 8}
    parameters:
      - key: cushion.top_sheet.funnel_slope
        distribution: uniform
        min: 0.8
        max: 1.6
        provenance: assumed
        # The OpenRadioss FEM (docs/fem-comparison.md): on the 1:2 demonstrator 0.99-1.16 (closed
        # vents) and 1.16-1.34 (jointly with the exhaust scale); on this full-scale cushion 1.54 on
        # the centre impacts (the FEM softer than this model at 16.75 m/s; 0.1 and 0.07 m meshes agree).
        reason: "main free parameter (docs/model.md); assumed -20 % below the geometric 1, up to 1.6 above to cover the FEMs (docs/fem-comparison.md: 1.54 at full scale)"
      - key: cushion.vents.discharge_coefficient
        distribution: normal
        mean: 0.6
        sd: 0.05
        min: 0.5
        max: 0.7
        provenance: assumed
        reason: "0.6 is the textbook value of a sharp-edged orifice; fabric vents under a flapping cover are not sharp-edged: +-0.1 as a 2-sigma band"
      - key: cushion.bulkhead.discharge_coefficient
        distribution: normal
        mean: 0.6
        sd: 0.05
        min: 0.5
        max: 0.7
        provenance: assumed
        reason: "as the vents: an orifice value for openings in a flexible bulkhead"
      - key: cushion.leakage.effective_area
        distribution: uniform
        min: 0.005 m^2
        max: 0.02 m^2
        provenance: assumed
        reason: "seams and fabric permeability of the paper's demonstrator scaled to full size; a factor 2 either way"
      - key: scene.ground.friction
        distribution: uniform
        min: 0.2
        max: 0.6
        provenance: assumed
        reason: "the paper's 0.3 was 'chosen arbitrarily' for its FEM; fabric on wet asphalt to dry concrete spans roughly 0.2-0.6"
