/* Results JSON prints the shortest number that reads back to the computed double (issue 15). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "json.h"
#include "tst.h"

static void print_number(double v, char *out, size_t size)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    cu_json j;
    cu_json_init(&j, f, 0);
    cu_json_number(&j, v);
    fclose(f);
    snprintf(out, size, "%s", buf ? buf : "");
    free(buf);
}

TEST(json_numbers_round_trip_and_are_short)
{
    char s[64];
    unsigned long x = 88172645463325252ul;
    int exact = 0;
    for (int i = 0; i < 20000; i++) {
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        double v = ldexp((double)(x >> 11), (int)(x % 120) - 90) * ((x & 1) ? -1.0 : 1.0);
        print_number(v, s, sizeof s);
        exact += strtod(s, NULL) == v;
    }
    CHECK_INT(exact, 20000);
    print_number(0.1, s, sizeof s);
    CHECK(strcmp(s, "0.1") == 0);
    print_number(1.0 / 3.0, s, sizeof s);
    CHECK(strtod(s, NULL) == 1.0 / 3.0 && strlen(s) <= 19);
    print_number(-0.0, s, sizeof s);
    CHECK(strcmp(s, "0") == 0);
    print_number(NAN, s, sizeof s);
    CHECK(strcmp(s, "null") == 0);
}
