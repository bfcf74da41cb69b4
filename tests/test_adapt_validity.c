/* adapt refuses an adaptation domain outside the model's validity domain (issue 16, item 8): the
 * scenes it builds in code are held to the same domain as the scenes read from files. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "tst.h"

TEST(adapt_refuses_a_domain_outside_the_model)
{
    char cwd[900], path[1200], buf[8192];
    if (!getcwd(cwd, sizeof cwd))
        return;
    static const struct {
        const char *domain, *want;
    } bad[] = {
        {"    mass: {min: 5 kg, max: 2500 kg}\n    velocity: {min: 5 m/s, max: 15 m/s}\n", "body mass"},
        {"    mass: {min: 5 kg, max: 25 kg}\n    velocity: {min: 5 m/s, max: 150 m/s}\n", "impact speed"},
        /* inside, but the errors take the lightest body below the domain's 0.5 kg */
        {"    mass: {min: 0.6 kg, max: 25 kg}\n    velocity: {min: 5 m/s, max: 15 m/s}\n", "0.5 to 1000 kg"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        snprintf(path, sizeof path, "%s/adapt-domain-%zu.yaml", tst_tmpdir(), i);
        FILE *f = fopen(path, "w");
        CHECK(f != NULL);
        if (!f)
            return;
        fprintf(f,
                "adapt:\n  name: t\n  cushion: %s/cases/demonstrator/cushion-wide-vents.yaml\n"
                "  standard: %s/standards/paper-demonstrator.yaml\n  impactor: {shape: plate, width: 0.25 m, "
                "length: 0.25 m}\n  domain:\n%s  errors: {mass: 2.5 kg, velocity: 0.5 m/s}\n",
                cwd, cwd, bad[i].domain);
        fclose(f);
        int rc = tst_run(buf, sizeof buf, "'%s' adapt '%s' --areas 1x1 --no-maps --no-sensitivity --quiet --out '%s.out'",
                         tst_cushion_bin(), path, path);
        CHECK_INT(rc, 2);
        if (!strstr(buf, bad[i].want) || !strstr(buf, ":7:"))
            tst_fail(__FILE__, __LINE__, "case %zu: %s", i, buf);
    }
}
