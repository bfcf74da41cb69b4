/* The inspector's report says what it verified (issue 11, section 6): the verdict on its cover
 * and the full SHA-256 of the settings table, the cushion and the standard it checked against. */
#include <stdio.h>
#include <string.h>

#include "tst.h"

static int has_sha_of(const char *text, const char *file)
{
    char buf[512], cmd[1400];
    snprintf(cmd, sizeof cmd, "sha256sum '%s' | cut -c1-64", file);
    if (tst_run(buf, sizeof buf, "%s", cmd) != 0)
        return 0;
    buf[64] = '\0';
    return strlen(buf) == 64 && strstr(text, buf) != NULL;
}

TEST(verification_report_cover_has_verdict_and_full_checksums)
{
    char dir[1200], buf[1 << 16], table[1300], pdf[1300];
    snprintf(dir, sizeof dir, "%s/verify-report", tst_tmpdir());
    CHECK_INT(tst_run(buf, sizeof buf,
                      "'%s' adapt cases/demonstrator/adapt-wide-vents.yaml --areas 1x1 --no-maps --no-sensitivity "
                      "--quiet --out '%s'",
                      tst_cushion_bin(), dir),
              0);
    snprintf(table, sizeof table, "%s/adaptation.yaml", dir);
    CHECK_INT(tst_run(buf, sizeof buf,
                      "'%s' verify '%s' --cushion cases/demonstrator/cushion-wide-vents.yaml --standard "
                      "standards/paper-demonstrator.yaml --grid 2 --pdf --quiet",
                      tst_cushion_bin(), table),
              0);
    snprintf(pdf, sizeof pdf, "%s/verification.pdf", dir);
    /* the cover (page 1): the verdict and what it rests on */
    CHECK_INT(tst_run(buf, sizeof buf, "pdftotext -l 1 '%s' - | tr -d '\\n'", pdf), 0);
    CHECK(strstr(buf, "Overall verdict") != NULL);
    CHECK(strstr(buf, "PASS") != NULL);
    CHECK(strstr(buf, "areas of the settings table") != NULL);
    CHECK(has_sha_of(buf, table));
    CHECK(has_sha_of(buf, "cases/demonstrator/cushion-wide-vents.yaml"));
    CHECK(has_sha_of(buf, "standards/paper-demonstrator.yaml"));
}
