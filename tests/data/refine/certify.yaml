# tests/data/refine/certify.yaml -- the wall impacts of 50 kg on the pinned cushion (test_refine.c)
certify:
  name: re-run on doubt
  date: 2026-12-18
  cushion: cushion.yaml
  standard: ../../../standards/din14151-3.yaml
  vents: {area: 0.25 m^2}
  solver: {method: auto, rtol: 1e-8}
  restrict: {masses: [50 kg], positions: [wall], impactors: [sphere]}
