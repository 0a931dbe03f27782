/*
    t-ode-top.c: the integrators against exact solutions.  The torque-free
    symmetric top (A = B, V = 0, l = 0): r is constant, (p, q) turns at the
    rate n = (C - A) r / A, and gamma, fixed in space, is gamma0 turned
    about the angular momentum I omega0 by -|I omega0| t / A, then about e3
    by n t.  Also the permanent rotation of an asymmetric body about a
    principal axis, and the sleeping heavy top, an equilibrium.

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

#define NT 4
static const double ts[NT] = {0, 10, 25, 50};

/* y = exact state of the symmetric top at time t, at the precision of y */
static void
top_exact(mpfr_t * y, double A, double C, const double y0[6], double t)
{
    mpfr_prec_t prec = mpfr_get_prec(y[0]) + 32;
    mpfr_t a, c, n, th, cs, sn, M[3], m, u[3], v[3], d, x;
    int i, j;

    mpfr_inits2(prec, a, c, n, th, cs, sn, m, d, x, (mpfr_ptr) 0);
    for (i = 0; i < 3; i++)
    {
        mpfr_init2(M[i], prec);
        mpfr_init2(u[i], prec);
        mpfr_init2(v[i], prec);
    }
    mpfr_set_d(a, A, MPFR_RNDN);
    mpfr_set_d(c, C, MPFR_RNDN);

    /* M = I omega0 / |I omega0|, th = -|I omega0| t / A */
    mpfr_mul_d(M[0], a, y0[3], MPFR_RNDN);
    mpfr_mul_d(M[1], a, y0[4], MPFR_RNDN);
    mpfr_mul_d(M[2], c, y0[5], MPFR_RNDN);
    mpfr_hypot(m, M[0], M[1], MPFR_RNDN);
    mpfr_hypot(m, m, M[2], MPFR_RNDN);
    for (i = 0; i < 3; i++)
        mpfr_div(M[i], M[i], m, MPFR_RNDN);
    mpfr_mul_d(th, m, -t, MPFR_RNDN);
    mpfr_div(th, th, a, MPFR_RNDN);
    mpfr_sin_cos(sn, cs, th, MPFR_RNDN);

    /* u = gamma0 cos th + (M x gamma0) sin th + M (M.gamma0)(1 - cos th) */
    mpfr_set_zero(d, 1);
    for (i = 0; i < 3; i++)
    {
        mpfr_mul_d(x, M[i], y0[i], MPFR_RNDN);
        mpfr_add(d, d, x, MPFR_RNDN);
    }
    mpfr_ui_sub(x, 1, cs, MPFR_RNDN);
    mpfr_mul(d, d, x, MPFR_RNDN);
    for (i = 0; i < 3; i++)
    {
        int i1 = (i + 1) % 3, i2 = (i + 2) % 3;

        mpfr_mul_d(v[i], M[i1], y0[i2], MPFR_RNDN);
        mpfr_mul_d(x, M[i2], y0[i1], MPFR_RNDN);
        mpfr_sub(v[i], v[i], x, MPFR_RNDN);
        mpfr_mul(v[i], v[i], sn, MPFR_RNDN);
        mpfr_mul_d(x, cs, y0[i], MPFR_RNDN);
        mpfr_add(v[i], v[i], x, MPFR_RNDN);
        mpfr_fma(u[i], M[i], d, v[i], MPFR_RNDN);
    }

    /* turn u and omega0 about e3 by n t, n = (C - A) r / A */
    mpfr_sub(n, c, a, MPFR_RNDN);
    mpfr_mul_d(n, n, y0[5], MPFR_RNDN);
    mpfr_div(n, n, a, MPFR_RNDN);
    mpfr_mul_d(th, n, t, MPFR_RNDN);
    mpfr_sin_cos(sn, cs, th, MPFR_RNDN);
    for (i = 0; i < 2; i++)
    {
        mpfr_t * z = (i == 0) ? u : v;

        if (i == 1)
            for (j = 0; j < 3; j++)
                mpfr_set_d(v[j], y0[3 + j], MPFR_RNDN);
        mpfr_mul(x, z[0], cs, MPFR_RNDN);
        mpfr_mul(d, z[1], sn, MPFR_RNDN);
        mpfr_sub(y[3 * i], x, d, MPFR_RNDN);
        mpfr_mul(x, z[0], sn, MPFR_RNDN);
        mpfr_mul(d, z[1], cs, MPFR_RNDN);
        mpfr_add(y[3 * i + 1], x, d, MPFR_RNDN);
        mpfr_set(y[3 * i + 2], z[2], MPFR_RNDN);
    }

    mpfr_clears(a, c, n, th, cs, sn, m, d, x, (mpfr_ptr) 0);
    for (i = 0; i < 3; i++)
    {
        mpfr_clear(M[i]);
        mpfr_clear(u[i]);
        mpfr_clear(v[i]);
    }
}

static double
rel_err_d(const double * y, mpfr_t * ref)
{
    double e = 0, m = 0, r;
    int i;

    for (i = 0; i < 6; i++)
    {
        r = mpfr_get_d(ref[i], MPFR_RNDN);
        e = max_nan(e, fabs(y[i] - r));
        m = max_nan(m, fabs(r));
    }
    return e / m;
}

static double
rel_err_mpfr(mpfr_t * y, mpfr_t * ref)
{
    mpfr_t d;
    double e = 0, m = 0;
    int i;

    mpfr_init2(d, mpfr_get_prec(ref[0]));
    for (i = 0; i < 6; i++)
    {
        mpfr_sub(d, y[i], ref[i], MPFR_RNDN);
        e = max_nan(e, fabs(mpfr_get_d(d, MPFR_RNDN)));
        m = max_nan(m, fabs(mpfr_get_d(ref[i], MPFR_RNDN)));
    }
    mpfr_clear(d);
    return e / m;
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
    double y0[6], ys[6 * NT], A, C, r, err, worst_d = 0, worst_m = 0;
    mpfr_t ref[6], m0[6], ms[6 * NT];
    slong iter, steps = 0;
    int i, j;

    flint_randinit(state);
    flint_randseed(state, test_seed("t-ode-top"), 4);
    vfy_system_init(sys);
    for (i = 0; i < 6; i++)
    {
        mpfr_init2(ref[i], 250);    /* outputs finer than the 150 bits */
        mpfr_init2(m0[i], 53);
    }
    for (i = 0; i < 6 * NT; i++)
        mpfr_init2(ms[i], 250);

    /* symmetric tops, double and MPFR at 150 bits */
    for (iter = 0; iter < 4; iter++)
    {
        vfy_system_clear(sys);
        vfy_system_init(sys);
        fmpq_set_si(sys->I + 0, 1048576 + n_randint(state, 1048577),
                    1048576);
        fmpq_set(sys->I + 1, sys->I + 0);
        fmpq_set_si(sys->I + 2, 1048576 + n_randint(state, 1048577),
                    1048576);
        A = fmpq_get_d(sys->I + 0);
        C = fmpq_get_d(sys->I + 2);
        vfy_state_randtest(y0, state);

        if (vfy_ode_d(ys, sys, y0, ts, NT, 1e-15, st))
        {
            fail_inputs(sys, y0);
            TEST_FAIL("vfy_ode_d failed");
        }
        steps += st->steps;
        for (j = 0; j < NT; j++)
        {
            top_exact(ref, A, C, y0, ts[j]);
            err = rel_err_d(ys + 6 * j, ref);
            worst_d = max_nan(worst_d, err);
            if (!(err <= 1e-12))
            {
                fail_inputs(sys, y0);
                TEST_FAIL("symmetric top, double, t = %g: rel err %.3e",
                          ts[j], err);
            }
        }

        if (iter >= 2)
            continue;
        for (i = 0; i < 6; i++)
            mpfr_set_d(m0[i], y0[i], MPFR_RNDN);
        if (vfy_ode_mpfr(ms, sys, (const mpfr_t *) m0, ts, NT, 150, st))
        {
            fail_inputs(sys, y0);
            TEST_FAIL("vfy_ode_mpfr failed");
        }
        for (j = 0; j < NT; j++)
        {
            top_exact(ref, A, C, y0, ts[j]);
            err = rel_err_mpfr(ms + 6 * j, ref);
            worst_m = max_nan(worst_m, err);
            if (!(err <= 1e-35))
            {
                fail_inputs(sys, y0);
                TEST_FAIL("symmetric top, mpfr 150, t = %g: rel err %.3e",
                          ts[j], err);
            }
        }
    }

    /* permanent rotation about e3 of an asymmetric body: omega = r e3,
       gamma1 + i gamma2 turns by -r t */
    vfy_system_clear(sys);
    vfy_system_init(sys);
    fmpq_set_si(sys->I + 0, 5, 4);
    fmpq_set_si(sys->I + 1, 3, 2);
    fmpq_set_si(sys->I + 2, 7, 4);
    vfy_state_randtest(y0, state);
    y0[3] = y0[4] = 0;
    r = y0[5];
    if (vfy_ode_d(ys, sys, y0, ts, NT, 1e-15, st))
    {
        fail_inputs(sys, y0);
        TEST_FAIL("vfy_ode_d failed (permanent rotation)");
    }
    for (j = 0; j < NT; j++)
    {
        double e[6];

        e[0] = y0[0] * cos(r * ts[j]) + y0[1] * sin(r * ts[j]);
        e[1] = y0[1] * cos(r * ts[j]) - y0[0] * sin(r * ts[j]);
        e[2] = y0[2];
        e[3] = e[4] = 0;
        e[5] = r;
        err = 0;
        for (i = 0; i < 6; i++)
            err = max_nan(err, fabs(ys[6 * j + i] - e[i]));
        if (!(err <= 1e-12))
        {
            fail_inputs(sys, y0);
            TEST_FAIL("permanent rotation, t = %g: err %.3e", ts[j], err);
        }
    }

    /* the sleeping top: V = gamma3, gamma = e3, omega = r e3, at rest */
    fmpq_set(sys->I + 1, sys->I + 0);
    {
        fmpq_t c;

        fmpq_init(c);
        fmpq_one(c);
        vfy_system_add_term(sys, c, 0, 0, 1);
        fmpq_clear(c);
    }
    y0[0] = y0[1] = 0;
    y0[2] = 1;
    if (vfy_ode_d(ys, sys, y0, ts, NT, 1e-15, st) || st->steps != NT - 1)
    {
        fail_inputs(sys, y0);
        TEST_FAIL("sleeping top: %ld steps", (long) st->steps);
    }
    for (j = 0; j < NT; j++)
        for (i = 0; i < 6; i++)
            if (ys[6 * j + i] != y0[i])
            {
                fail_inputs(sys, y0);
                TEST_FAIL("sleeping top moved, t = %g", ts[j]);
            }
    for (i = 0; i < 6; i++)
        mpfr_set_d(m0[i], y0[i], MPFR_RNDN);
    if (vfy_ode_mpfr(ms, sys, (const mpfr_t *) m0, ts, NT, 150, st)
            || mpfr_cmp_d(ms[6 * NT - 1], r) != 0
            || mpfr_cmp_d(ms[6 * NT - 4], 1) != 0)
    {
        fail_inputs(sys, y0);
        TEST_FAIL("sleeping top moved (mpfr)");
    }

    vfy_system_clear(sys);
    for (i = 0; i < 6; i++)
    {
        mpfr_clear(ref[i]);
        mpfr_clear(m0[i]);
    }
    for (i = 0; i < 6 * NT; i++)
        mpfr_clear(ms[i]);
    flint_randclear(state);
    flint_cleanup();
    printf("t-ode-top: PASS (symmetric top t <= 50: max rel err double "
           "%.1e, mpfr150 %.1e; %ld double steps)\n", worst_d, worst_m,
           (long) steps);
    return 0;
}
