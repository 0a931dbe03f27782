/*
    t-rhs-integrals.c: energy, |gamma|^2 and the cyclic integral are
    constant along the vector field, for any L and any polynomial V (their
    derivative along the flow, by a central difference in MPFR at 300
    bits, vanishes to ~1e-40), and the double and MPFR integrals agree.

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

#define HP 300

static void
fail_inputs(const vfy_system_t sys, const double y[6])
{
    vfy_system_fprint(stderr, sys);
    vfy_state_fprint(stderr, y);
}

int
main(void)
{
    static const char * name[3] = {"energy", "|gamma|^2", "cyclic"};
    flint_rand_t state;
    fmpq ABC[3], s[3], k[3], K[9], J[9];
    fmpq_t c;
    vfy_system_t sys;
    double y[6], F[3], err, scale, worst_dt = 0, worst_dm = 0;
    mpfr_t my[6], mf[6], mp[6], mm[6], Fp[3], Fm[3];
    slong iter, niter = 300;
    int i;

    flint_randinit(state);
    flint_randseed(state, test_seed("t-rhs-integrals"), 3);
    fmpq_init(c);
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
    for (i = 0; i < 6; i++)
    {
        mpfr_init2(my[i], HP);
        mpfr_init2(mf[i], HP);
        mpfr_init2(mp[i], HP);
        mpfr_init2(mm[i], HP);
        if (i < 3)
        {
            mpfr_init2(Fp[i], HP);
            mpfr_init2(Fm[i], HP);
        }
    }
    vfy_system_init(sys);

    /* a hand-computed value: I = (1,2,3), V = gamma1 + 2 gamma2 gamma3^2,
       k = (1,0,0), L = e1 e3^T, omega = (1,1,1), gamma = (1,0,0):
       h = 3 + 1 = 4, |gamma|^2 = 1, f = (I omega + k + L gamma).gamma = 2 */
    fmpq_set_si(sys->I + 1, 2, 1);
    fmpq_set_si(sys->I + 2, 3, 1);
    fmpq_one(sys->k + 0);
    fmpq_one(sys->L[0] + 2);
    fmpq_one(c);
    vfy_system_add_term(sys, c, 1, 0, 0);
    fmpq_set_si(c, 2, 1);
    vfy_system_add_term(sys, c, 0, 1, 2);
    y[0] = 1, y[1] = y[2] = 0, y[3] = y[4] = y[5] = 1;
    vfy_integrals_d(F, sys, y);
    if (F[0] != 4 || F[1] != 1 || F[2] != 2)
    {
        fail_inputs(sys, y);
        TEST_FAIL("integrals %g %g %g, expected 4 1 2", F[0], F[1], F[2]);
    }

    for (iter = 0; iter < niter; iter++)
    {
        if (iter % 3 == 0)
        {
            vfy_paper_randtest(ABC, s, k, K, J, state);
            vfy_system_set_paper(sys, ABC, s, k, K, J);
        }
        else
            vfy_system_randtest(sys, state, 1 + n_randint(state, 8),
                                1 + n_randint(state, 5));
        vfy_state_randtest(y, state);

        for (i = 0; i < 6; i++)
            mpfr_set_d(my[i], y[i], MPFR_RNDN);
        vfy_rhs_mpfr(mf, sys, (const mpfr_t *) my);
        for (i = 0; i < 6; i++)
        {
            mpfr_mul_2si(mp[i], mf[i], -70, MPFR_RNDN);
            mpfr_sub(mm[i], my[i], mp[i], MPFR_RNDN);
            mpfr_add(mp[i], my[i], mp[i], MPFR_RNDN);
        }
        vfy_integrals_mpfr(Fp, sys, (const mpfr_t *) mp);
        vfy_integrals_mpfr(Fm, sys, (const mpfr_t *) mm);
        vfy_integrals_mpfr(mf, sys, (const mpfr_t *) my);
        vfy_integrals_d(F, sys, y);

        for (i = 0; i < 3; i++)
        {
            /* dF/dt ~ (F(y + e f) - F(y - e f)) / (2 e), e = 2^-70 */
            scale = max_nan(1, fabs(F[i]));
            mpfr_sub(Fp[i], Fp[i], Fm[i], MPFR_RNDN);
            mpfr_mul_2si(Fp[i], Fp[i], 69, MPFR_RNDN);
            err = fabs(mpfr_get_d(Fp[i], MPFR_RNDN)) / scale;
            worst_dt = max_nan(worst_dt, err);
            if (!(err <= 1e-35))
            {
                fail_inputs(sys, y);
                TEST_FAIL("d(%s)/dt = %.3e along the flow", name[i], err);
            }
            err = fabs(F[i] - mpfr_get_d(mf[i], MPFR_RNDN)) / scale;
            worst_dm = max_nan(worst_dm, err);
            if (!(err <= 1e-14))
            {
                fail_inputs(sys, y);
                TEST_FAIL("%s: double %.17g vs mpfr, rel err %.3e",
                          name[i], F[i], err);
            }
        }
    }

    vfy_system_clear(sys);
    fmpq_clear(c);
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
    for (i = 0; i < 6; i++)
    {
        mpfr_clear(my[i]);
        mpfr_clear(mf[i]);
        mpfr_clear(mp[i]);
        mpfr_clear(mm[i]);
        if (i < 3)
        {
            mpfr_clear(Fp[i]);
            mpfr_clear(Fm[i]);
        }
    }
    flint_randclear(state);
    flint_cleanup();
    printf("t-rhs-integrals: PASS (%ld systems; max |dF/dt| %.1e, "
           "double vs mpfr %.1e)\n", (long) niter, worst_dt, worst_dm);
    return 0;
}
