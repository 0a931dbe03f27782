/*
    t-rhs-rhs2.c: the second derivative along the flow against central
    differences of the vector field (in double, loosely, and in MPFR,
    tightly), and the double routines against the MPFR ones.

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

#define HP 300      /* bits of the MPFR reference */

static double
rel_diff(const double * a, const double * b, int n)
{
    double err = 0, nrm = 0;
    int i;

    for (i = 0; i < n; i++)
    {
        err = max_nan(err, fabs(a[i] - b[i]));
        nrm = max_nan(nrm, fabs(b[i]));
    }
    return err / max_nan(nrm, 1e-300);
}

static void
fail_inputs(const vfy_system_t sys, const double y[6])
{
    vfy_system_fprint(stderr, sys);
    vfy_state_fprint(stderr, y);
}

static void
get_d(double * d, mpfr_t * v, int n)
{
    int i;

    for (i = 0; i < n; i++)
        d[i] = mpfr_get_d(v[i], MPFR_RNDN);
}

int
main(void)
{
    flint_rand_t state;
    fmpq ABC[3], s[3], k[3], K[9], J[9];
    vfy_system_t sys;
    double y[6], dy[6], d2[6], yp[6], ym[6], fp[6], fm[6], fd[6], r[6];
    double e, err, worst[4] = {0, 0, 0, 0};
    mpfr_t my[6], mf[6], mp[6], mm[6], m2[6], eps;
    slong iter, niter = 300;
    int i;

    flint_randinit(state);
    flint_randseed(state, test_seed("t-rhs-rhs2"), 2);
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
        mpfr_init2(m2[i], HP);
    }
    mpfr_init2(eps, HP);
    vfy_system_init(sys);

    for (iter = 0; iter < niter; iter++)
    {
        if (iter % 2 == 0)
        {
            vfy_paper_randtest(ABC, s, k, K, J, state);
            vfy_system_set_paper(sys, ABC, s, k, K, J);
        }
        else    /* any L, V of degree up to 5 */
            vfy_system_randtest(sys, state, 1 + n_randint(state, 8),
                                1 + n_randint(state, 5));
        vfy_state_randtest(y, state);

        /* double: rhs2 against a central difference along the flow */
        vfy_rhs_d(dy, sys, y);
        vfy_rhs2_d(d2, sys, y);
        e = 1e-5;
        for (i = 0; i < 6; i++)
        {
            yp[i] = y[i] + e * dy[i];
            ym[i] = y[i] - e * dy[i];
        }
        vfy_rhs_d(fp, sys, yp);
        vfy_rhs_d(fm, sys, ym);
        for (i = 0; i < 6; i++)
            fd[i] = (fp[i] - fm[i]) / (2 * e);
        err = rel_diff(d2, fd, 6);
        worst[0] = max_nan(worst[0], err);
        if (!(err <= 1e-7))
        {
            fail_inputs(sys, y);
            TEST_FAIL("rhs2_d vs finite difference: rel err %.3e", err);
        }

        /* MPFR: rhs and rhs2 against the double ones */
        for (i = 0; i < 6; i++)
            mpfr_set_d(my[i], y[i], MPFR_RNDN);
        vfy_rhs_mpfr(mf, sys, (const mpfr_t *) my);
        vfy_rhs2_mpfr(m2, sys, (const mpfr_t *) my);
        get_d(r, mf, 6);
        err = rel_diff(dy, r, 6);
        worst[1] = max_nan(worst[1], err);
        if (!(err <= 1e-14))
        {
            fail_inputs(sys, y);
            TEST_FAIL("rhs_d vs rhs_mpfr: rel err %.3e", err);
        }
        get_d(r, m2, 6);
        err = rel_diff(d2, r, 6);
        worst[2] = max_nan(worst[2], err);
        if (!(err <= 1e-13))
        {
            fail_inputs(sys, y);
            TEST_FAIL("rhs2_d vs rhs2_mpfr: rel err %.3e", err);
        }

        /* MPFR: rhs2 against a central difference with step 2^-70 */
        mpfr_set_ui_2exp(eps, 1, -70, MPFR_RNDN);
        for (i = 0; i < 6; i++)
        {
            mpfr_mul(mp[i], mf[i], eps, MPFR_RNDN);
            mpfr_sub(mm[i], my[i], mp[i], MPFR_RNDN);
            mpfr_add(mp[i], my[i], mp[i], MPFR_RNDN);
        }
        vfy_rhs_mpfr(mf, sys, (const mpfr_t *) mp);
        vfy_rhs_mpfr(mp, sys, (const mpfr_t *) mm);
        for (i = 0; i < 6; i++)
        {
            mpfr_sub(mf[i], mf[i], mp[i], MPFR_RNDN);
            mpfr_mul_2ui(mf[i], mf[i], 69, MPFR_RNDN);
            mpfr_sub(mf[i], mf[i], m2[i], MPFR_RNDN);
        }
        get_d(fd, mf, 6);
        get_d(r, m2, 6);
        err = e = 0;
        for (i = 0; i < 6; i++)
        {
            err = max_nan(err, fabs(fd[i]));
            e = max_nan(e, fabs(r[i]));
        }
        err /= max_nan(e, 1e-300);
        worst[3] = max_nan(worst[3], err);
        if (!(err <= 1e-35))
        {
            fail_inputs(sys, y);
            TEST_FAIL("rhs2_mpfr vs finite difference: rel err %.3e", err);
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
    for (i = 0; i < 6; i++)
    {
        mpfr_clear(my[i]);
        mpfr_clear(mf[i]);
        mpfr_clear(mp[i]);
        mpfr_clear(mm[i]);
        mpfr_clear(m2[i]);
    }
    mpfr_clear(eps);
    flint_randclear(state);
    flint_cleanup();
    printf("t-rhs-rhs2: PASS (%ld systems; max rel err: fd %.1e, "
           "rhs d/mpfr %.1e, rhs2 d/mpfr %.1e, fd mpfr %.1e)\n",
           (long) niter, worst[0], worst[1], worst[2], worst[3]);
    return 0;
}
