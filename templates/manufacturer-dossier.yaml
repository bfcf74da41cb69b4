# templates/manufacturer-dossier.yaml -- the full compliance dossier a manufacturer files with the
# certification body: every section the run has data for, in the order a reviewer reads them.
# Keys: docs/report.md.  A section whose data the run did not compute is left out.
template:
  name: manufacturer-dossier
  kind: dossier
  description: Compliance dossier of one cushion configuration against a standard.
document:
  title: Compliance dossier
  subject: Safety certification of a pneumatic rescue cushion (draft for the certification body)
  keywords: rescue cushion, jumping cushion, DIN 14151-3, certification, simulation
  number_headings: true
  contents: true
sections:
  - id: cover
    title: Compliance dossier
    issuer: Cushion safety certification calculator
    fields: [cushion, manufacturer, standard, edition, case, scenes, date, program]
    statement: >-
      Draft for review. The verdicts come from a lumped (control-volume) model of the cushion, with a
      numerical error bar on every deciding figure; the values of the standard carry their provenance in the
      appendix. Values marked "assumed" are choices of the program, not of the standard.
  - {id: summary, title: Summary of verdicts}
  - {id: scenes, title: Test scenes}
  - {id: adaptation, title: Adaptive vent settings}
  - {id: sensitivity, title: Sensitivity studies}
  - {id: verification, title: Verification of the settings table}
  - {id: uncertainty, title: Verdicts over the uncertain inputs}
  - {id: numerics, title: Numerical accuracy}
  - {id: validation, title: Validation against drop tests}
  - {id: appendix, title: "Appendix: inputs, standard values and settings"}
