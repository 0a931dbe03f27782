/*
    b-ode.c: time of one integration of a generic random paper model to
    t = 50, in double (tol 1e-15) and in MPFR at 40 digits (133 bits).
    Prints "name value" lines; the value is the median over the runs, in
    milliseconds.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "verify.h"

static double
now_ms(void)
{
    struct timespec t;

    clock_gettime(CLOCK_MONOTONIC, &t);
    return 1e3 * t.tv_sec + 1e-6 * t.tv_nsec;
}

static int
cmp_double(const void * a, const void * b)
{
    double x = *(const double *) a, y = *(const double *) b;

    return (x > y) - (x < y);
}

int
main(void)
{
    flint_rand_t state;
    fmpq ABC[3], s[3], k[3], K[9], J[9];
    vfy_system_t sys;
    vfy_stats_t st;
    double y0[6], ys[6], T = 50, t0, times[21];
    mpfr_t m0[6], ms[6];
    int i, r, status = 0;

    flint_randinit(state);
    for (i = 0; i < 9; i++)
    {
        fmpq_init(K + i);
        fmpq_init(J + i);
        if (i < 3)
        {
            fmpq_init(ABC + i);
            fmpq_init(s + i);
            fmpq_init(k + i);
        }
    }
    vfy_system_init(sys);
    vfy_paper_randtest(ABC, s, k, K, J, state);
    vfy_system_set_paper(sys, ABC, s, k, K, J);
    vfy_state_randtest(y0, state);

    for (r = 0; r < 21; r++)
    {
        t0 = now_ms();
        status |= vfy_ode_d(ys, sys, y0, &T, 1, 1e-15, st);
        times[r] = now_ms() - t0;
    }
    qsort(times, 21, sizeof(double), cmp_double);
    printf("ode_double_t50_ms %.4f\n", times[10]);

    for (i = 0; i < 6; i++)
    {
        mpfr_init2(m0[i], 53);
        mpfr_set_d(m0[i], y0[i], MPFR_RNDN);
        mpfr_init2(ms[i], 133);
    }
    for (r = 0; r < 3; r++)
    {
        t0 = now_ms();
        status |= vfy_ode_mpfr(ms, sys, (const mpfr_t *) m0, &T, 1, 133, st);
        times[r] = now_ms() - t0;
    }
    qsort(times, 3, sizeof(double), cmp_double);
    printf("ode_mpfr40_t50_ms %.3f\n", times[1]);

    for (i = 0; i < 6; i++)
    {
        mpfr_clear(m0[i]);
        mpfr_clear(ms[i]);
    }
    vfy_system_clear(sys);
    for (i = 0; i < 9; i++)
    {
        fmpq_clear(K + i);
        fmpq_clear(J + i);
        if (i < 3)
        {
            fmpq_clear(ABC + i);
            fmpq_clear(s + i);
            fmpq_clear(k + i);
        }
    }
    flint_randclear(state);
    flint_cleanup();
    return status;
}
