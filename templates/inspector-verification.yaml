# templates/inspector-verification.yaml -- what an inspector files after re-running a manufacturer's
# assessment: the verdicts, the independent check of the settings table, the numerical trust of each
# verdict and the checksums of everything that was used.  No design charts of the adaptation.
# Keys: docs/report.md.
template:
  name: inspector-verification
  kind: dossier
  description: Inspection report -- independent re-run and verification.
document:
  title: Verification report
  subject: Independent verification of a rescue cushion assessment
  keywords: rescue cushion, inspection, verification, DIN 14151-3
  number_headings: true
  contents: true
sections:
  - id: cover
    title: Verification report
    issuer: Inspection -- independent re-run with Cushion
    fields: [cushion, manufacturer, standard, edition, case, scenes, date, program]
    statement: >-
      The inspector re-ran the assessment from the input files listed here, whose checksums identify them,
      and checked the settings table independently of how it was made.
  - {id: summary, title: Verdicts of the re-run, intro: true, matrix: true}
  - {id: verification, title: Verification of the settings table}
  - {id: uncertainty, title: Verdicts over the uncertain inputs}
  - {id: numerics, title: Numerical trust of each verdict}
  - {id: scenes, title: Scenes, charts: [acceleration, penetration, stability]}
  - {id: validation, title: Validation against drop tests}
  - {id: appendix, title: "Appendix: inputs and standard values", parts: [inputs, standard, settings]}
