/*
    t-rhs-paper.c: the general form of the vector field (l = k - K gamma/2,
    V = s.gamma + gamma.J gamma/2) agrees with (1) as printed, with Kbar.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <math.h>
#include "verify.h"
#include "testutil.h"

/* max that propagates NaN (fmax drops it) */
static double
max_nan(double a, double b)
{
    return (isnan(a) || isnan(b)) ? NAN : (a > b ? a : b);
}

static void
print_paper(const fmpq * ABC, const fmpq * s, const fmpq * k,
            const fmpq * K, const fmpq * J, const double y[6])
{
    int i;

    fprintf(stderr, "ABC s k =");
    for (i = 0; i < 3; i++)
    {
        fprintf(stderr, " ");
        fmpq_fprint(stderr, ABC + i);
    }
    for (i = 0; i < 3; i++)
    {
        fprintf(stderr, " ");
        fmpq_fprint(stderr, s + i);
    }
    for (i = 0; i < 3; i++)
    {
        fprintf(stderr, " ");
        fmpq_fprint(stderr, k + i);
    }
    fprintf(stderr, "\nK J =");
    for (i = 0; i < 9; i++)
    {
        fprintf(stderr, " ");
        fmpq_fprint(stderr, K + i);
    }
    for (i = 0; i < 9; i++)
    {
        fprintf(stderr, " ");
        fmpq_fprint(stderr, J + i);
    }
    fprintf(stderr, "\n");
    vfy_state_fprint(stderr, y);
}

int
main(void)
{
    flint_rand_t state;
    fmpq ABC[3], s[3], k[3], K[9], J[9];
    vfy_system_t sys;
    double y[6], d1[6], d2[6], err, nrm, worst = 0;
    slong iter, niter = 1000;
    int i;

    flint_randinit(state);
    flint_randseed(state, test_seed("t-rhs-paper"), 1);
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

    for (iter = 0; iter < niter; iter++)
    {
        vfy_paper_randtest(ABC, s, k, K, J, state);
        vfy_state_randtest(y, state);
        if (iter % 4 == 1)          /* larger states too */
            for (i = 0; i < 6; i++)
                y[i] *= 10;
        vfy_system_set_paper(sys, ABC, s, k, K, J);
        vfy_rhs_d(d1, sys, y);
        vfy_rhs_paper_d(d2, ABC, s, k, K, J, y);

        err = nrm = 0;
        for (i = 0; i < 6; i++)
        {
            err = max_nan(err, fabs(d1[i] - d2[i]));
            nrm = max_nan(nrm, fabs(d2[i]));
        }
        err /= max_nan(nrm, 1e-300);
        worst = max_nan(worst, err);
        if (!(err <= 1e-14))
        {
            print_paper(ABC, s, k, K, J, y);
            TEST_FAIL("general and printed forms differ: rel err %.3e",
                      err);
        }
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
    printf("t-rhs-paper: PASS (%ld systems, max rel diff %.2e)\n",
           (long) niter, worst);
    return 0;
}
