/* test_speed_flow.c -- issue 14: the right-hand side computes each pair of gas states' part of the
 * orifice law once (gas.h, cu_orifice_pair) and each path's flow from it.  That must be
 * cu_orifice_flow to the bit: the right-hand side reads it, and a last-bit change moves the
 * adaptive steps and with them every figure (docs/metrics.md, "What cannot be done").  The oracle
 * is cu_orifice_flow itself, which keeps its own code. */
#include <math.h>
#include <string.h>

#include "gas.h"
#include "tst.h"

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* xorshift: reproducible points without the C library's rand() state */
static double uniform(unsigned long long *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return (double)(*s >> 11) / 9007199254740992.0;
}

TEST(pair_flow_is_the_orifice_law_bit_for_bit)
{
    cu_gas g;
    cu_gas_init(&g, 1.4, 287.05);
    unsigned long long st = 7;
    const double cda[4] = {0.6 * 0.3, 0.01, 0.6 * 0.05, 1e-6};
    const double reg[3] = {10.0, 0.0, 1e3};
    long bad = 0, n = 0, regimes[4] = {0, 0, 0, 0}, reversed_choked = 0;
    for (int i = 0; i < 200000; i++) {
        /* around the ambient, where the regularised cubic acts; across the choking ratio; equal
         * pressures; and either side the donor */
        double p1 = 101325.0, p2 = 101325.0;
        int mode = i % 8;
        if (mode == 5) {
            /* reversed and choked: the receiver far above the donor's choking ratio */
            p2 = 101325.0 / (0.1 + 0.4 * uniform(&st));
        } else if (mode == 6) {
            /* a few ulps apart, either way: the subsonic law's psi at its zero */
            p2 = 8e4 + 4e4 * uniform(&st);
            p1 = p2;
            int k = (int)(8.0 * uniform(&st)) - 4;
            for (; k > 0; k--)
                p1 = nextafter(p1, INFINITY);
            for (; k < 0; k++)
                p1 = nextafter(p1, 0.0);
        } else if (mode == 7) {
            p1 = p2 * (1.0 + 1e-12 * (uniform(&st) - 0.5));
        } else if (mode == 0)
            p1 += 20.0 * (uniform(&st) - 0.5);
        else if (mode == 1)
            p1 = 101325.0 / (0.3 + 0.7 * uniform(&st));
        else if (mode == 2)
            p2 = 5e4 + 1e5 * uniform(&st);
        else if (mode == 3)
            p1 = p2 = 8e4 + 4e4 * uniform(&st);
        else
            p1 = p2 * (1.0 + 1e-4 * (uniform(&st) - 0.5));
        double T1 = 250.0 + 100.0 * uniform(&st), T2 = i % 2 ? 293.15 : 200.0 + 200.0 * uniform(&st);
        double dr = reg[i % 3];
        cu_flow_pair k;
        cu_orifice_pair(&g, p1, T1, p2, T2, dr, &k);
        regimes[k.kind]++;
        if (k.kind == 1 && k.choke == g.choke_coef)
            regimes[3]++;
        if (mode == 5)
            reversed_choked += k.kind == 1 && k.choke == g.choke_coef;
        for (int c = 0; c < 4; c++) {
            double want = cu_orifice_flow(&g, cda[c], p1, T1, p2, T2, dr);
            double got = cu_orifice_pair_flow(&k, cda[c], dr);
            bad += !same_bits(want, got);
            n++;
        }
        /* and the pair's part does not depend on which of its paths asked first: a second path
         * with another area after the first gives its own flow */
        bad += !same_bits(cu_orifice_pair_flow(&k, 0.0, dr), cu_orifice_flow(&g, 0.0, p1, T1, p2, T2, dr));
    }
    CHECK(n == 800000);
    CHECK_INT((int)bad, 0);
    /* every branch was taken: the exact law, the cubic, choked */
    CHECK(regimes[1] > 1000 && regimes[2] > 1000 && regimes[3] > 1000);
    CHECK(reversed_choked > 1000); /* the receiver's side choked too (a review found it untested) */
}
