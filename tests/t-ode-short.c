/*
    t-ode-short.c: the Taylor integrators agree with the vector field over
    a short time h: (y(h) - y - h y') / (h^2 / 2) = y'' + O(h), with y' and
    y'' from vfy_rhs_* and vfy_rhs2_*.  Random general systems (any L, V of
    degree up to 6, so every kind of monomial series is exercised).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <math.h>
#include "verify.h"
#include "testutil.h"

#define HP 300

static double
max_nan(double a, double b)
{
    return (isnan(a) || isnan(b)) ? NAN : (a > b ? a : b);
}

static void
fail_inputs(const vfy_system_t sys, const double y[6])
{
    vfy_system_fprint(stderr, sys);
    vfy_state_fprint(stderr, y);
}

int
main(void)
{
    flint_rand_t state;
    vfy_system_t sys;
    vfy_stats_t st;
    double y[6], yh[6], d1[6], d2[6], h, err, nrm, worst_d = 0, worst_m = 0;
    mpfr_t my[6], myh[6], m1[6], m2[6];
    slong iter, niter = 30;
    int i;

    flint_randinit(state);
    flint_randseed(state, test_seed("t-ode-short"), 8);
    for (i = 0; i < 6; i++)
    {
        mpfr_init2(my[i], HP);
        mpfr_init2(myh[i], HP);
        mpfr_init2(m1[i], HP);
        mpfr_init2(m2[i], HP);
    }
    vfy_system_init(sys);

    for (iter = 0; iter < niter; iter++)
    {
        vfy_system_randtest(sys, state, 1 + n_randint(state, 12),
                            n_randint(state, 7));
        vfy_state_randtest(y, state);

        /* double, h = 2^-14 */
        h = ldexp(1.0, -14);
        vfy_rhs_d(d1, sys, y);
        vfy_rhs2_d(d2, sys, y);
        if (vfy_ode_d(yh, sys, y, &h, 1, 1e-15, st))
        {
            fail_inputs(sys, y);
            TEST_FAIL("vfy_ode_d failed");
        }
        err = nrm = 0;
        for (i = 0; i < 6; i++)
        {
            double q = (yh[i] - y[i] - h * d1[i]) / (h * h / 2);

            err = max_nan(err, fabs(q - d2[i]));
            nrm = max_nan(nrm, fabs(d2[i]));
        }
        err /= nrm;
        worst_d = max_nan(worst_d, err);
        if (!(err <= 1e-2))
        {
            fail_inputs(sys, y);
            TEST_FAIL("double: (y(h) - y - h y')/(h^2/2) vs y'': %.3e", err);
        }

        /* MPFR at 300 bits, h = 2^-40 */
        h = ldexp(1.0, -40);
        for (i = 0; i < 6; i++)
            mpfr_set_d(my[i], y[i], MPFR_RNDN);
        vfy_rhs_mpfr(m1, sys, (const mpfr_t *) my);
        vfy_rhs2_mpfr(m2, sys, (const mpfr_t *) my);
        if (vfy_ode_mpfr(myh, sys, (const mpfr_t *) my, &h, 1, HP, st))
        {
            fail_inputs(sys, y);
            TEST_FAIL("vfy_ode_mpfr failed");
        }
        err = nrm = 0;
        for (i = 0; i < 6; i++)
        {
            mpfr_sub(myh[i], myh[i], my[i], MPFR_RNDN);
            mpfr_mul_2si(m1[i], m1[i], -40, MPFR_RNDN);
            mpfr_sub(myh[i], myh[i], m1[i], MPFR_RNDN);
            mpfr_mul_2si(myh[i], myh[i], 81, MPFR_RNDN);
            mpfr_sub(myh[i], myh[i], m2[i], MPFR_RNDN);
            err = max_nan(err, fabs(mpfr_get_d(myh[i], MPFR_RNDN)));
            nrm = max_nan(nrm, fabs(mpfr_get_d(m2[i], MPFR_RNDN)));
        }
        err /= nrm;
        worst_m = max_nan(worst_m, err);
        if (!(err <= 1e-9))
        {
            fail_inputs(sys, y);
            TEST_FAIL("mpfr: (y(h) - y - h y')/(h^2/2) vs y'': %.3e", err);
        }
    }

    vfy_system_clear(sys);
    for (i = 0; i < 6; i++)
    {
        mpfr_clear(my[i]);
        mpfr_clear(myh[i]);
        mpfr_clear(m1[i]);
        mpfr_clear(m2[i]);
    }
    flint_randclear(state);
    flint_cleanup();
    printf("t-ode-short: PASS (%ld systems; max rel err double %.1e, "
           "mpfr %.1e)\n", (long) niter, worst_d, worst_m);
    return 0;
}
