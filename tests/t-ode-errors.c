/*
    t-ode-errors.c: the integrators fail cleanly (nonzero, NaN in every
    output not reached) on a non-finite initial state, on decreasing
    output times, on a state so large that the step size underflows or
    the Taylor coefficients overflow; and handle repeated times and t = 0.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <math.h>
#include "verify.h"
#include "testutil.h"

#define NT 4

static void
fail_inputs(const vfy_system_t sys, const double y[6])
{
    vfy_system_fprint(stderr, sys);
    vfy_state_fprint(stderr, y);
}

/* runs both integrators; checks the return value and that the outputs
   from index first_nan on are NaN (first_nan = NT if none should be) */
static void
check(const vfy_system_t sys, const double y0[6], const double * ts,
      int expect_fail, int first_nan, const char * what)
{
    vfy_stats_t st;
    double ys[6 * NT];
    mpfr_t m0[6], ms[6 * NT];
    int i, r, rm;

    for (i = 0; i < 6; i++)
    {
        mpfr_init2(m0[i], 53);
        mpfr_set_d(m0[i], y0[i], MPFR_RNDN);
    }
    for (i = 0; i < 6 * NT; i++)
        mpfr_init2(ms[i], 100);

    r = vfy_ode_d(ys, sys, y0, ts, NT, 1e-15, st);
    rm = vfy_ode_mpfr(ms, sys, (const mpfr_t *) m0, ts, NT, 100, st);
    if ((r != 0) != expect_fail || (rm != 0) != expect_fail)
    {
        fail_inputs(sys, y0);
        TEST_FAIL("%s: returned %d (double), %d (mpfr)", what, r, rm);
    }
    for (i = 0; i < 6 * NT; i++)
    {
        int nan_expected = (i / 6 >= first_nan);

        if ((isnan(ys[i]) != 0) != nan_expected
                || (mpfr_nan_p(ms[i]) != 0) != nan_expected)
        {
            fail_inputs(sys, y0);
            TEST_FAIL("%s: output %d: %g", what, i, ys[i]);
        }
    }

    for (i = 0; i < 6; i++)
        mpfr_clear(m0[i]);
    for (i = 0; i < 6 * NT; i++)
        mpfr_clear(ms[i]);
}

int
main(void)
{
    flint_rand_t state;
    fmpq ABC[3], s[3], k[3], K[9], J[9];
    vfy_system_t sys;
    vfy_stats_t st;
    double y0[6], y[6], ys[6 * NT];
    const double ts_ok[NT] = {0, 0, 1, 1};
    const double ts_dec[NT] = {0, 2, 1, 3};
    const double ts_nan[NT] = {0, 1, NAN, 3};
    int i;

    flint_randinit(state);
    flint_randseed(state, test_seed("t-ode-errors"), 7);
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

    /* repeated times and t = 0: y0 itself, then equal states */
    check(sys, y0, ts_ok, 0, NT, "repeated times");
    vfy_ode_d(ys, sys, y0, ts_ok, NT, 1e-15, st);
    for (i = 0; i < 6; i++)
        if (ys[i] != y0[i] || ys[6 + i] != y0[i] || ys[12 + i] != ys[18 + i])
        {
            fail_inputs(sys, y0);
            TEST_FAIL("repeated times: outputs differ");
        }
    if (st->steps < 1)
        TEST_FAIL("no step taken");

    check(sys, y0, ts_dec, 1, 2, "decreasing times");
    check(sys, y0, ts_nan, 1, 2, "NaN time");

    for (i = 0; i < 6; i++)
        y[i] = y0[i];
    y[4] = NAN;
    check(sys, y, ts_ok, 1, 0, "NaN state");
    y[4] = INFINITY;
    check(sys, y, ts_ok, 1, 0, "infinite state");

    /* |omega| ~ 1e13: steps ~ 1e-14, below 2^-40 (1 + t) */
    y[4] = 1e13;
    check(sys, y, ts_ok + 1, 1, 1, "step size underflow");
    /* |omega| ~ 1e200: the coefficients overflow */
    y[4] = 1e200;
    check(sys, y, ts_ok + 1, 1, 1, "overflow");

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
    printf("t-ode-errors: PASS (7 cases, double and mpfr)\n");
    return 0;
}
