/*
    t-cyclic.c: the two cyclic constants along integrated motions of (1).
    The printed (4), f4 = (I omega + k + 1/2 Kbar gamma).gamma, and the one
    orbital uses, f = (I omega + l).gamma with l = k - 1/2 K gamma, are both
    conserved, and f4 - f = (tr K)/4 on the sphere.
*/
#include <math.h>
#include "orbital.h"
#include "testutil.h"

int main(void)
{
    flint_rand_t st;
    fmpq ABC[3], s[3], k[3], K[9], J[9];
    vfy_system_t sys;
    vfy_stats_t stats;
    double y0[6], ys[6 * 10], ts[10], worst = 0.0;
    ulong seed = test_seed("t-cyclic");
    int trial, i, j, a, b;

    flint_randinit(st);
    flint_randseed(st, seed, seed ^ 0x5bd1e995UL);
    for (i = 0; i < 3; i++)
    {
        fmpq_init(ABC + i);
        fmpq_init(s + i);
        fmpq_init(k + i);
    }
    for (i = 0; i < 9; i++)
    {
        fmpq_init(K + i);
        fmpq_init(J + i);
    }
    for (trial = 0; trial < 20; trial++)
    {
        double Kd[9], trK, f4_0 = 0.0;
        vfy_paper_randtest(ABC, s, k, K, J, st);
        vfy_system_init(sys);
        vfy_system_set_paper(sys, ABC, s, k, K, J);
        vfy_state_randtest(y0, st);
        for (i = 0; i < 10; i++)
            ts[i] = 3.0 * (i + 1);
        TEST_ASSERT(vfy_ode_d(ys, sys, y0, ts, 10, 1e-14, stats) == 0,
                    "integration failed");
        for (i = 0; i < 9; i++)
            Kd[i] = fmpq_get_d(K + i);
        trK = Kd[0] + Kd[4] + Kd[8];
        for (j = -1; j < 10; j++)
        {
            const double * y = (j < 0) ? y0 : ys + 6 * j;
            double in[3], f4 = 0.0;
            vfy_integrals_d(in, sys, y);
            for (a = 0; a < 3; a++)
            {
                /* (I omega + k + 1/2 Kbar gamma)_a, Kbar = trK/2 - K */
                double m = fmpq_get_d(ABC + a) * y[3 + a] + fmpq_get_d(k + a)
                           + 0.25 * trK * y[a];
                for (b = 0; b < 3; b++)
                    m -= 0.5 * Kd[3 * a + b] * y[b];
                f4 += m * y[a];
            }
            if (j < 0)
                f4_0 = f4;
            TEST_ASSERT(fabs(f4 - in[2] - trK / 4) <= 1e-13,
                        "trial %d, sample %d: f4 - f = %.17g, tr K/4 = %.17g",
                        trial, j, f4 - in[2], trK / 4);
            TEST_ASSERT(fabs(f4 - f4_0) <= 1e-12 * (1 + fabs(f4_0)),
                        "trial %d: f4 not conserved", trial);
            worst = fmax(worst, fabs(f4 - in[2] - trK / 4));
        }
        vfy_system_clear(sys);
    }
    for (i = 0; i < 3; i++)
    {
        fmpq_clear(ABC + i);
        fmpq_clear(s + i);
        fmpq_clear(k + i);
    }
    for (i = 0; i < 9; i++)
    {
        fmpq_clear(K + i);
        fmpq_clear(J + i);
    }
    flint_randclear(st);
    printf("t-cyclic: 20 motions, |f4 - f - tr K/4| <= %.1e\n", worst);
    return 0;
}
