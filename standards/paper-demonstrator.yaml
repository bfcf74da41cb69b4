# standards/paper-demonstrator.yaml -- the paper's 1:2 scale laboratory programme as a "standard".
#
# Not a standard of any body: the drop-test programme of the paper's 1:2 demonstrator (masses
# 5-25 kg, impact velocities 5-15 m/s, impacts at the centre and 25 cm from a side wall), with
# limits scaled from the DIN 14151-3 values.  It exists so that a second, different matrix runs
# through the same code (nothing in the program is DIN-specific) and so that the demonstrator's
# measurements can be compared with certification-style verdicts.
#
# SCALED LIMITS ARE ASSUMED.  Scaling rule (Froude similarity at length scale 1/2, the usual rule
# for gravity-driven impacts): velocities scale with sqrt(1/2), accelerations are unchanged, and
# durations scale with sqrt(1/2): the 3 ms rule becomes 2.12 ms, the 30-100 ms tolerance band
# 21.2-70.7 ms.  HIC windows are fixed (15 and 36 ms) in the program, so the informative HIC
# limits are left unscaled.  The old edition's 50 kg cushion-mass limit concerns handling by
# fire fighters, not the impact, so it has no scaled counterpart and is left out.
# Provenance keys as in standards/din14151-3.yaml; keys documented in docs/certify.md.
standard:
  name: paper 1:2 demonstrator programme (scaled DIN 14151-3 limits)
  edition: Faraj et al., adaptive rescue cushion paper; limits scaled by this program
  description: >-
    Masses 5-25 kg at 5-15 m/s (corners and middle of the range), impacts at the centre and 25 cm
    from a side wall of the 1.75 m demonstrator, sphere impactor; Froude-scaled DIN limits.

  gravity: {value: 9.81 m/s^2, source: "the paper, Sec. 2.1 (g = 9.81 m/s^2 as in DIN 14151-3)", status: secondary}

  criteria:
    clip_acceleration:
      deciding: true
      clip: {value: cumulative, source: "the time-above-level reading of the 3 ms rule, conservative (the cumulative clip is never below the continuous one of the paper's Eq. 2, which is reported as informative)", status: assumed, by: "Cushion project (issue 11)"}
      duration: {value: 2.12 ms, source: "DIN 14151-3's 3 ms (the paper, Sec. 2.1) times sqrt(1/2): Froude scaling to the 1:2 model", status: assumed, by: "Cushion project"}
      lumped_region: {value: lowest, source: "Cushion modelling choice: one lumped body acceleration, held against every region's limit (the lowest governs)", status: assumed, by: "Cushion project"}
      limits:
        head:  {value: 80 g, source: "DIN 14151-3 via the paper, Sec. 2.1; unchanged under Froude scaling", status: assumed, by: "Cushion project"}
        chest: {value: 60 g, source: "DIN 14151-3 via the paper, Sec. 2.1; unchanged under Froude scaling", status: assumed, by: "Cushion project"}

    envelope:
      deciding: true
      curves:
        - id: scaled_3ms_head
          name: scaled 3 ms rule (2.12 ms), head
          region: head
          deciding: true
          interpolation: step
          points: [[2.12 ms, 80 g], [150 ms, 80 g]]
          source: "DIN 14151-3 3 ms rule (the paper, Sec. 2.1), duration Froude-scaled by sqrt(1/2)"
          status: assumed
          by: "Cushion project"
        - id: scaled_3ms_chest
          name: scaled 3 ms rule (2.12 ms), chest
          region: chest
          deciding: true
          interpolation: step
          points: [[2.12 ms, 60 g], [150 ms, 60 g]]
          source: "DIN 14151-3 3 ms rule (the paper, Sec. 2.1), duration Froude-scaled by sqrt(1/2)"
          status: assumed
          by: "Cushion project"
        - id: scaled_tolerance
          name: scaled human tolerance band, 50 g at 21.2 ms to 40 g at 70.7 ms (informative)
          deciding: false
          interpolation: linear
          points: [[21.2 ms, 50 g], [70.7 ms, 40 g]]
          source: "the paper, Sec. 2.1, citing Versace (40-50 g for 30-100 ms), durations Froude-scaled by sqrt(1/2)"
          status: assumed
          by: "Cushion project"
        - id: hic15_implied
          name: curve implied by HIC15 <= 700 (derived, informative)
          derived_from: hic15
          deciding: false
          source: "derived: a_lim(T) = (700 / min(T, 15 ms))^0.4 for a constant pulse (issue 8)"
          status: assumed
          by: "Cushion project"

    hic15:
      deciding: false
      limit: {value: 700, source: "informative, unscaled (the program's HIC windows are fixed); the usual automotive HIC15 limit", status: assumed, by: "Cushion project"}
    hic36:
      deciding: false
      limit: {value: 1000, source: "informative, unscaled; the usual automotive HIC36 limit", status: assumed, by: "Cushion project"}

    ground_contact:
      allowed: false
      min_clearance: {value: 0 m, source: "as DIN 14151-3 (issue 3): no ground contact; margin 0 m", status: assumed, by: "Cushion project"}

    tip_over:
      allowed: false
      min_stability_margin: {value: 0, source: "as DIN 14151-3 (issue 3): no tip-over; 0 is the limit of the margin (src/tipover.h)", status: assumed, by: "Cushion project"}

  declared:
    - quantity: landing_width
      min: {value: 1.75 m, source: "half the SP 16 example's 3.5 m; the paper's demonstrator side (Sec. 3.2.2)", status: assumed, by: "Cushion project"}
    - quantity: landing_length
      min: {value: 1.75 m, source: "as landing_width", status: assumed, by: "Cushion project"}
    - quantity: height
      min: {value: 0.85 m, source: "half of 1.7 m; the paper's demonstrator height (Sec. 3.2.2)", status: assumed, by: "Cushion project"}

  matrix:
    loads:
      - name: m5-v5
        mass: {value: 5 kg, source: "the paper's 1:2 programme: masses 5-25 kg (issue 3), lower end", status: assumed, by: "the paper's authors (their 1:2 test programme)"}
        impact_velocity: {value: 5 m/s, source: "the paper's 1:2 programme: 5-15 m/s (issue 3), lower end", status: assumed, by: "the paper's authors (their 1:2 test programme)"}
      - name: m5-v15
        mass: {value: 5 kg, source: "lower end of 5-25 kg", status: assumed, by: "the paper's authors (their 1:2 test programme)"}
        impact_velocity: {value: 15 m/s, source: "upper end of 5-15 m/s", status: assumed, by: "the paper's authors (their 1:2 test programme)"}
      - name: m25-v5
        mass: {value: 25 kg, source: "upper end of 5-25 kg", status: assumed, by: "the paper's authors (their 1:2 test programme)"}
        impact_velocity: {value: 5 m/s, source: "lower end of 5-15 m/s", status: assumed, by: "the paper's authors (their 1:2 test programme)"}
      - name: m25-v15
        mass: {value: 25 kg, source: "upper end of 5-25 kg", status: assumed, by: "the paper's authors (their 1:2 test programme)"}
        impact_velocity: {value: 15 m/s, source: "upper end of 5-15 m/s", status: assumed, by: "the paper's authors (their 1:2 test programme)"}
      - name: m15-v10
        mass: {value: 15 kg, source: "middle of 5-25 kg, chosen here", status: assumed, by: "Cushion project"}
        impact_velocity: {value: 10 m/s, source: "middle of 5-15 m/s, chosen here", status: assumed, by: "Cushion project"}
    positions:
      - name: centre
        centre: true
        source: "the paper's programme: central impacts"
        status: assumed
        by: "the paper's authors (their 1:2 test programme)"
      - name: wall
        from_wall: {value: 25 cm, source: "the paper, Sec. 4.3: 25 cm from a side wall, the study's extreme case", status: assumed, by: "the paper's authors (Sec. 4.3)"}
        wall: right
    impactors:
      - name: sphere
        shape: sphere
        radius: {value: 0.1 m, source: "a ball as in the paper's drop tests (Sec. 3.2.3); the radius is assumed (as cases/demonstrator)", status: assumed, by: "Cushion project"}
    ground_friction: {value: 0.3, source: "the paper, Sec. 3.2: the FEM's friction coefficient, 'chosen arbitrarily to be equal to 0.3'", status: assumed, by: "the paper's authors (Sec. 3.2)"}
    edge_distance: {value: 0 m, source: "as DIN 14151-3 (issue 12): on the wall line, on the frame tube; the paper's FEM case 25 cm from the side wall is the wall position", status: assumed, by: "Cushion project (issue 12)"}

  numerics:
    energy_residual_max: {value: 1e-6, source: "Cushion policy (as standards/din14151-3.yaml)", status: assumed, by: "Cushion project"}
    error_factor: {value: 1, source: "Cushion policy: PASS needs the distance to each limit to exceed 1 x the error bar", status: assumed, by: "Cushion project"}
    error_estimate: {value: rerun_100x_tighter, source: "src/errest.h", status: assumed, by: "Cushion project"}
