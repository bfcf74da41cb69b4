/* The envelope chart draws and names every limit curve (issue 15): a curve that shares its first
 * point and its number of points with another is still drawn, and curves with the same points
 * share one legend entry that names them all. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "tst.h"

TEST(envelope_chart_names_every_limit_curve)
{
    char cwd[900], std[1200], cs[1200], out[1200], buf[1 << 17];
    if (!getcwd(cwd, sizeof cwd))
        return;
    /* the DIN file with one more informative curve: same first point and length as the chest's */
    snprintf(std, sizeof std, "%s/env-std.yaml", tst_tmpdir());
    CHECK_INT(tst_run(buf, sizeof buf,
                      "sed 's/^        - id: tolerance_40_50g/        - id: custom_falling\\n"
                      "          name: custom falling curve\\n          deciding: false\\n"
                      "          interpolation: linear\\n          points: [[3 ms, 60 g], [150 ms, 45 g]]\\n"
                      "          source: \"test\"\\n          status: assumed\\n          by: \"test\"\\n"
                      "        - id: tolerance_40_50g/' standards/din14151-3.yaml > '%s'",
                      std),
              0);
    snprintf(cs, sizeof cs, "%s/env-case.yaml", tst_tmpdir());
    FILE *f = fopen(cs, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fprintf(f,
            "certify:\n  name: envelope\n  date: 2026-12-13\n  cushion: %s/cases/sp16/cushion.yaml\n  standard: %s\n"
            "  vents: {area: 0.5 m^2}\n  solver: {method: auto, rtol: 1e-6}\n"
            "  restrict: {masses: [75 kg], positions: [centre], impactors: [sphere]}\n",
            cwd, std);
    fclose(f);
    snprintf(out, sizeof out, "%s/env-out", tst_tmpdir());
    int rc = tst_run(buf, sizeof buf, "'%s' certify '%s' --quiet --pdf --out '%s'", tst_cushion_bin(), cs, out);
    CHECK(rc == 0 || rc == 1);
    CHECK_INT(tst_run(buf, sizeof buf, "pdftotext '%s/dossier.pdf' - | tr -s ' \\n' ' '", out), 0);
    CHECK(strstr(buf, "custom falling curve") != NULL);
    /* chest and pelvis have the same points: one line, both named */
    CHECK(strstr(buf, "chest; DIN 14151-3 3 ms rule, pelvis") != NULL);
    CHECK(strstr(buf, "3 ms rule, head") != NULL);
    CHECK(strstr(buf, "human tolerance") != NULL);
    /* the appendix lists the scenes with every input that decides them */
    CHECK(strstr(buf, "The scenes of the test matrix and every input that decides them") != NULL);
    CHECK(strstr(buf, "centre (0, 0 m)") != NULL);
    CHECK(strstr(buf, "assumed by test") != NULL);
}
