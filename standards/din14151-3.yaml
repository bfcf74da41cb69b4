# standards/din14151-3.yaml -- the DIN 14151-3 (jumping cushions, SP 16) test matrix and limits as data.
#
# The full DIN text is not public.  Every number below therefore carries its provenance:
#   source:  where the number comes from (document and section, or why it was chosen);
#   status:  verified  -- checked against the standard's own text;
#            secondary -- taken from a third party that cites the standard (e.g. the paper citing
#                         DIN 14151-3); the number is the standard's as far as that source reports it;
#            assumed   -- a modelling or engineering choice, not a value of the standard; `by:` says
#                         whose choice it is (this project, the paper's authors, ...), `source:` why.
# Nothing here is `verified`: no one on the project has checked the DIN text itself.  A value whose
# only source is this project's own brief (issue 3) is an assumption of the project, not `secondary`.
#
# "The paper" is Faraj et al., the adaptive rescue cushion paper (adaptive-rescue-cushion-paper.txt).
# "Issue 3" is the project's requirement for certification (it lists what the standard file holds).
# The keys are documented in docs/certify.md ("Standard files").  Accelerations are written in g,
# multiples of this file's `gravity`.
standard:
  name: DIN 14151-3 jumping cushion SP 16 (reconstructed from secondary sources)
  edition: not verified -- values as cited by the paper, Sec. 2.1, and issue 3
  description: >-
    Deceleration limits with the 3 ms rule, no ground contact, no tip-over, and the test matrix
    16 m drop height, 150 / 75 / 50 kg, centre / 25 cm off-centre / 25 cm from a side wall,
    sphere and plate impactors.

  gravity: {value: 9.81 m/s^2, source: "the paper, Sec. 2.1: DIN 14151-3 uses g = 9.81 m/s^2", status: secondary}

  criteria:
    clip_acceleration:
      deciding: true
      clip: {value: cumulative, source: "'may not act for longer than 3 ms' (the paper, Sec. 2.1, citing DIN 14151-3) read as the total time above the level, the usual and conservative reading: the cumulative clip is never below the continuous one, and for a pulse with several humps it is higher.  The paper's Eq. 2 reading (held without interruption) is reported as informative", status: assumed, by: "Cushion project (issue 11)"}
      duration: {value: 3 ms, source: "the paper, Sec. 2.1, citing DIN 14151-3: the limits may be exceeded for no longer than 3 ms", status: secondary}
      lumped_region: {value: lowest, source: "Cushion modelling choice: the lumped model gives one body acceleration; it is held against every region's limit, so the lowest (60 g) governs -- the conservative choice (issue 3)", status: assumed, by: "Cushion modelling"}
      limits:
        head:   {value: 80 g, source: "the paper, Sec. 2.1, citing DIN 14151-3", status: secondary}
        chest:  {value: 60 g, source: "the paper, Sec. 2.1, citing DIN 14151-3", status: secondary}
        pelvis: {value: 60 g, source: "the paper, Sec. 2.1, citing DIN 14151-3", status: secondary}

    envelope:
      deciding: true
      curves:
        - id: din_3ms_head
          name: DIN 14151-3 3 ms rule, head
          region: head
          deciding: true
          interpolation: step
          points: [[3 ms, 80 g], [150 ms, 80 g]]
          source: "the paper, Sec. 2.1, citing DIN 14151-3: 80 g may be exceeded for no longer than 3 ms; as a step from 3 ms to the end of the 150 ms duration grid (issue 8)"
          status: secondary
        - id: din_3ms_chest
          name: DIN 14151-3 3 ms rule, chest
          region: chest
          deciding: true
          interpolation: step
          points: [[3 ms, 60 g], [150 ms, 60 g]]
          source: "the paper, Sec. 2.1, citing DIN 14151-3: 60 g may be exceeded for no longer than 3 ms"
          status: secondary
        - id: din_3ms_pelvis
          name: DIN 14151-3 3 ms rule, pelvis
          region: pelvis
          deciding: true
          interpolation: step
          points: [[3 ms, 60 g], [150 ms, 60 g]]
          source: "the paper, Sec. 2.1, citing DIN 14151-3: 60 g may be exceeded for no longer than 3 ms"
          status: secondary
        - id: tolerance_40_50g
          name: human tolerance, 40-50 g for 30-100 ms (informative)
          deciding: false
          interpolation: linear
          points: [[30 ms, 50 g], [100 ms, 40 g]]
          source: "the paper, Sec. 2.1, citing Versace: 40-50 g held for 30-100 ms can be considered safe; read here as 50 g at 30 ms falling linearly to 40 g at 100 ms; a literature value, not one of the standard"
          status: assumed
          by: "Cushion project: the paper's literature value, read as a line"
        - id: hic15_implied
          name: curve implied by HIC15 <= 700 for a constant pulse (derived, informative)
          derived_from: hic15
          deciding: false
          source: "derived, not from a document: a constant pulse of level a lasting T has HIC = a^2.5 min(T, W), so a_lim(T) = (700 / min(T, 15 ms))^0.4 (issue 8)"
          status: assumed
          by: "Cushion project (issue 8)"
        - id: hic36_implied
          name: curve implied by HIC36 <= 1000 for a constant pulse (derived, informative)
          derived_from: hic36
          deciding: false
          source: "derived, not from a document: a_lim(T) = (1000 / min(T, 36 ms))^0.4 (issue 8)"
          status: assumed
          by: "Cushion project (issue 8)"

    hic15:
      deciding: false
      limit: {value: 700, source: "issue 3: informative criterion; 700 is the usual automotive HIC15 limit, not a value of DIN 14151-3", status: assumed, by: "Cushion project (issue 3)"}
    hic36:
      deciding: false
      limit: {value: 1000, source: "issue 3: informative criterion; 1000 is the usual automotive HIC36 limit, not a value of DIN 14151-3", status: assumed, by: "Cushion project (issue 3)"}

    ground_contact:
      allowed: false
      min_clearance: {value: 0 m, source: "issue 3: the body must not reach the ground; a clearance margin of 0 m is this program's default", status: assumed, by: "Cushion project (issue 3)"}

    tip_over:
      allowed: false
      min_stability_margin: {value: 0, source: "issue 3: the cushion must not tip over; 0 is the tip-over limit of the dynamic stability margin min(1 - 1/lambda*, 1 - max tilt / tilt of no return), docs/model.md Sec. 11", status: assumed, by: "Cushion project (issue 3)"}

  declared:
    - quantity: cushion_mass
      max: {value: 50 kg, source: "the project's brief (issue 3) reports a 50 kg mass limit of an old edition of DIN 14151-3 without a citable source; neither the edition nor the number is checked", status: assumed, by: "Cushion project brief (issue 3)"}
    - quantity: landing_width
      min: {value: 3.5 m, source: "the size of the bundled SP 16 example (twice the paper's 1:2 demonstrator, Sec. 3.2.2); the standard's own minimum is not verified", status: assumed, by: "Cushion project"}
    - quantity: landing_length
      min: {value: 3.5 m, source: "as landing_width", status: assumed, by: "Cushion project"}
    - quantity: height
      min: {value: 1.7 m, source: "the paper, Sec. 1: 170 cm is the typical height of a rescue cushion; as a minimum it is an assumption", status: assumed, by: "Cushion project"}

  matrix:
    drops:
      - name: 16m
        height: {value: 16 m, source: "SP 16: jumps from up to 16 m (issue 3; the paper, Sec. 1); height of the body's lowest point above the ground", status: secondary}
    masses:
      - {value: 150 kg, source: "the paper, Sec. 1: the worst case of the impacting mass 'indicated in official requirements at the level of 150 kg'", status: secondary}
      - {value: 75 kg, source: "the project's brief (issue 3): a dummy mass said to be used in DIN 14151-3 tests; no citable source", status: assumed, by: "Cushion project brief (issue 3)"}
      - {value: 50 kg, source: "issue 3: a light body, for rebound", status: assumed, by: "Cushion project brief (issue 3)"}
    positions:
      - name: centre
        centre: true
        source: "issue 3: impact at the centre of the landing area"
        status: assumed
        by: "Cushion project brief (issue 3)"
      - name: off-centre
        offset: {value: 25 cm, source: "issue 3: 25 cm off-centre", status: assumed, by: "Cushion project brief (issue 3)"}
        direction: right
      - name: wall
        from_wall: {value: 25 cm, source: "the paper, Sec. 4.3: 'within this study the extreme case where the impactor lands 25 cm from the side wall ... was analyzed' -- the study's choice, not a position the paper attributes to the standard", status: assumed, by: "the paper's authors (Sec. 4.3)"}
        wall: right
    impactors:
      - name: sphere
        shape: sphere
        radius: {value: 0.3 m, source: "the paper, Sec. 4.2, recommends the sphere as the safe assumption; the radius is assumed", status: assumed, by: "Cushion project"}
      - name: plate
        shape: plate
        width: {value: 0.5 m, source: "the paper, Sec. 4.2, compares a plate impactor; its size is assumed", status: assumed, by: "Cushion project"}
        length: {value: 0.5 m, source: "as width", status: assumed, by: "Cushion project"}
    ground_friction: {value: 0.3, source: "the paper, Sec. 3.2: the FEM's Coulomb friction coefficient, 'chosen arbitrarily to be equal to 0.3'; not a value of the standard", status: assumed, by: "the paper's authors (Sec. 3.2)"}
    edge_distance: {value: 0 m, source: "issue 12: jumpers land on the frame tube or within a hand's width of it, and the mat of the 2024 hotel fire flipped after the first jumper hit its edge; 0 m = on the wall line, on the frame tube (docs/model.md Sec. 11). Not a value of DIN 14151-3", status: assumed, by: "Cushion project (issue 12)"}

  numerics:
    energy_residual_max: {value: 1e-6, source: "Cushion policy: a run whose energy audit residual (docs/model.md Sec. 7) exceeds 1e-6 of the impact energy is not trusted", status: assumed, by: "Cushion project"}
    error_factor: {value: 1, source: "Cushion policy: PASS needs the distance to every limit to exceed 1 x the numerical error bar", status: assumed, by: "Cushion project"}
    error_estimate: {value: rerun_100x_tighter, source: "src/errest.h: 2 |f(rtol) - f(rtol/100)| plus a sampling bound", status: assumed, by: "Cushion project"}
