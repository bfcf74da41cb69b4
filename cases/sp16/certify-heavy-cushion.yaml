# cases/sp16/certify-heavy-cushion.yaml -- an example that FAILs, for a stated reason: the SP 16
# example in a heavier fabric (cushion-heavy.yaml, declared mass 55 kg) against DIN 14151-3
# (standards/din14151-3.yaml), which limits the cushion's mass to 50 kg.  The scenes of the test
# matrix come out as they do for certify-fails-edge.yaml, the same cushion in its light fabric
# (the cushion's mass enters the scenes only through the tip-over balance, where a heavier
# cushion is a little more stable): every scene off the edge passes; the declared-data check
# "declared.cushion_mass 55 kg <= 50 kg" fails, and so does the overall verdict (exit status 1).
# `cushion certify cases/sp16/certify-heavy-cushion.yaml`; keys in docs/certify.md.
certify:
  name: SP 16 example in heavy fabric, passive vents 0.5 m^2
  date: 2026-12-13
  cushion: cushion-heavy.yaml
  standard: ../../standards/din14151-3.yaml
  vents: {area: 0.5 m^2}
  solver: {method: auto, rtol: 1e-8}
