/* test_startup.c -- the program loads the drawing stack only for verbs that draw (issue 14;
 * src/cli/draw_api.h): its own start-up needs no cairo, pango or fontconfig, the drawing verbs
 * find cushion-draw.so, and a missing module is an error that names it and leaves no files. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tst.h"

TEST(startup_program_links_no_drawing_library)
{
    static char buf[16384];
    /* the dynamic loader lists what the program itself needs, without running it */
    int rc = tst_run(buf, sizeof buf, "LD_TRACE_LOADED_OBJECTS=1 %s", tst_cushion_bin());
    CHECK_INT(rc, 0);
    CHECK(strstr(buf, "libgsl") != NULL);
    CHECK(strstr(buf, "libyaml") != NULL);
    CHECK(strstr(buf, "libcairo") == NULL);
    CHECK(strstr(buf, "libpango") == NULL);
    CHECK(strstr(buf, "libfontconfig") == NULL);
    CHECK(strstr(buf, "libfreetype") == NULL);
}

TEST(startup_missing_drawing_module_is_an_error_leaving_nothing)
{
    static char buf[16384];
    const char *dir = tst_tmpdir();
    char case_path[600];
    snprintf(case_path, sizeof case_path, "%s/one.yaml", dir);
    FILE *fp = fopen(case_path, "w");
    CHECK(fp != NULL);
    if (!fp)
        return;
    fprintf(fp, "certify:\n  name: one scene\n  cushion: %s/cases/sp16/cushion.yaml\n"
                "  standard: %s/standards/din14151-3.yaml\n  vents: {area: 0.5 m^2}\n"
                "  restrict: {masses: [150 kg], positions: [centre], impactors: [sphere]}\n",
            getenv("PWD") ? getenv("PWD") : ".", getenv("PWD") ? getenv("PWD") : ".");
    fclose(fp);
    int rc = tst_run(buf, sizeof buf, "CUSHION_DRAW_MODULE=%s/no-such-module.so %s certify %s --out %s/nomod --pdf --quiet",
                     dir, tst_cushion_bin(), case_path, dir);
    CHECK(rc != 0);
    CHECK(strstr(buf, "drawing module") != NULL);
    CHECK(strstr(buf, "no-such-module.so") != NULL);
    CHECK_INT(tst_run(buf, sizeof buf, "test -e %s/nomod", dir), 1);
    /* the same run without --pdf draws nothing and needs no module */
    rc = tst_run(buf, sizeof buf, "CUSHION_DRAW_MODULE=%s/no-such-module.so %s certify %s --out %s/nomod --quiet", dir,
                 tst_cushion_bin(), case_path, dir);
    CHECK(rc == 0 || rc == 1);
    CHECK_INT(tst_run(buf, sizeof buf, "test -s %s/nomod/results.json", dir), 0);
    /* and with the module found as usual, the dossier is written */
    rc = tst_run(buf, sizeof buf, "%s certify %s --out %s/withmod --pdf --quiet", tst_cushion_bin(), case_path, dir);
    CHECK(rc == 0 || rc == 1);
    CHECK_INT(tst_run(buf, sizeof buf, "test -s %s/withmod/dossier.pdf", dir), 0);
}
