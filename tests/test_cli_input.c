/* test_cli_input.c -- bad input on the command line: `cushion simulate` on bad files (exit status 2, a message on stderr of the
 * form "cushion: FILE:LINE:COL: field 'FIELD': ...", no output file left behind) and whole-number options of every verb. */
#include <string.h>
#include <unistd.h>

#include "bad_inputs.h"
#include "tst.h"

TEST(cli_simulate_bad_input_exit_2_with_position)
{
    for (int i = 0; i < n_bad_cases; i++) {
        const bad_case *c = &bad_cases[i];
        char dir[1024], scene[1200], out[1200], want_file[1200];
        if (bad_setup(c, "cli", dir, sizeof dir)) {
            tst_fail(__FILE__, __LINE__, "%s: cannot write the case files", c->name);
            continue;
        }
        snprintf(scene, sizeof scene, "%s/scene.yaml", dir);
        snprintf(out, sizeof out, "%s/out.json", dir);
        snprintf(want_file, sizeof want_file, "%s/%s", dir, c->in_cushion ? "cushion.yaml" : "scene.yaml");

        char want[2600];
        if (c->field[0])
            snprintf(want, sizeof want, "cushion: %s:%d:%d: field '%s': ", want_file, c->line,
                     bad_expected_column(c), c->field);
        else
            snprintf(want, sizeof want, "cushion: %s:%d:%d: ", want_file, c->line, bad_expected_column(c));

        char buf[8192];
        int rc = tst_run(buf, sizeof buf, "'%s' simulate '%s' --json '%s' 2>&1 >/dev/null", tst_cushion_bin(),
                         scene, out);
        if (rc == 127 || rc < 0) {
            tst_fail(__FILE__, __LINE__, "cannot run '%s' (status %d): %s", tst_cushion_bin(), rc, buf);
            return;
        }
        if (rc != 2)
            tst_fail(__FILE__, __LINE__, "%s: exit status %d, expected 2; output: %s", c->name, rc, buf);
        if (!strstr(buf, want))
            tst_fail(__FILE__, __LINE__, "%s: stderr lacks \"%s\"; got: %s", c->name, want, buf);
        if (!strstr(buf, c->message))
            tst_fail(__FILE__, __LINE__, "%s: stderr lacks \"%s\"; got: %s", c->name, c->message, buf);
        if (access(out, F_OK) == 0)
            tst_fail(__FILE__, __LINE__, "%s: %s was created", c->name, out);
    }
}

TEST(cli_simulate_missing_scene_file)
{
    char buf[4096], out[1200], missing[1200];
    snprintf(missing, sizeof missing, "%s/no-such-scene.yaml", tst_tmpdir());
    snprintf(out, sizeof out, "%s/no-such-scene.json", tst_tmpdir());
    int rc = tst_run(buf, sizeof buf, "'%s' simulate '%s' --json '%s' 2>&1 >/dev/null", tst_cushion_bin(), missing,
                     out);
    CHECK_INT(rc, 2);
    CHECK(strstr(buf, missing) != NULL);
    CHECK(strstr(buf, "cannot read") != NULL);
    CHECK(access(out, F_OK) != 0);
}

/* Whole-number options take digits only, in every verb (cu_cli_whole): a sign, a leading blank
 * or an empty value is exit 2 with the option named, where strtol alone took " 2" and "+2" as 2
 * and "" as 0 (verify checked, the others did not; a review). */
TEST(cli_whole_number_options_take_digits_only)
{
    static const char *const cmd[][2] = {
        {"certify cases/sp16/certify.yaml --jobs", "--jobs"},
        {"adapt cases/sp16/adapt.yaml --jobs", "--jobs"},
        {"verify cases/sp16/adapt.yaml --jobs", "--jobs"},
        {"convergence cases/sp16/central-150kg-16m.yaml --repeat", "--repeat"},
        {"calibrate cases/demonstrator/validation.yaml --threads", "--threads"},
    };
    static const char *const bad[] = {"'+2'", "' 2'", "''", "2x", "-1"};
    char out[4096];
    for (size_t c = 0; c < sizeof cmd / sizeof cmd[0]; c++)
        for (size_t b = 0; b < sizeof bad / sizeof bad[0]; b++) {
            int rc = tst_run(out, sizeof out, "%s %s %s 2>&1", tst_cushion_bin(), cmd[c][0], bad[b]);
            if (rc != 2 || !strstr(out, cmd[c][1]))
                tst_fail(__FILE__, __LINE__, "%s %s: exit %d, %s", cmd[c][0], bad[b], rc, out);
        }
}
