# templates/fire-service-placard.yaml -- one A4 page kept with the cushion: the vent opening to set for
# a jumper of a given body mass from a given floor, read off the settings table (lookup rule, paper
# Eq. 4).  Keys: docs/report.md.
template:
  name: fire-service-placard
  kind: placard
  description: Placard with the vent settings by body mass and floor.
document:
  title: Vent settings
  subject: Vent settings of an adaptive rescue cushion for the fire service
  keywords: rescue cushion, vent settings, fire service
  number_headings: false
  contents: false
sections:
  - id: placard
    title: Vent settings for jumpers
    # rows: body masses over the settings table's domain (or list them: masses: [50 kg, 60 kg, ...]);
    # columns: the floor jumped from, at the height of its window sill above the ground
    floors: {first: 1, count: 5, storey_height: 3 m, sill_height: 1 m}
    instruction:
      - Estimate the jumper's body mass and the floor they will jump from.
      - Find the row of the mass and the column of the floor.
      - Before the jump, turn the vent control to the opening printed in that cell, exactly as printed
        (0 % = vents closed, 100 % = vents fully open). Do not round it or interpolate between cells.
      - "A red cell marked NONE has no safe setting: the cushion cannot catch that jumper within its limits."
    warning: >-
      A grey cell marked with a dash is outside the settings table: there is no setting for that jumper.
