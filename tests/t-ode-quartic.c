/*
    t-ode-quartic.c: a potential beyond the paper's quadratic one (quartic
    monomials and a sextic one added to a generic paper model, and a
    general non-symmetric L): energy, |gamma|^2 and the cyclic integral are
    still conserved by both integrators over [0, 50], and double agrees
    with MPFR at 32 digits up to the conditioning (see t-ode-generic.c).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <math.h>
#include "verify.h"
#include "testutil.h"

#define NT 3
static const double ts[NT] = {10, 25, 50};
#define PREF 106    /* 32 digits, the reference for double */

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

static double
drift(const vfy_stats_t st)
{
    return max_nan(max_nan(st->max_energy_drift, st->max_sphere_drift),
                   st->max_cyclic_drift);
}

int
main(void)
{
    static const int ex[4][3] = {{4, 0, 0}, {1, 2, 1}, {0, 3, 1},
                                 {0, 0, 6}};
    flint_rand_t state;
    fmpq ABC[3], s[3], k[3], K[9], J[9];
    fmpq_t c;
    vfy_system_t sys;
    vfy_stats_t sd, sm;
    double y0[6], y1[6], yd[6 * NT], yp[6 * NT], F0[3], F1[3];
    double err, kappa[NT], bound, nrm, worst = 0;
    mpfr_t m0[6], ms[6 * NT];
    int i, j, l, iter;

    flint_randinit(state);
    flint_randseed(state, test_seed("t-ode-quartic"), 6);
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
        mpfr_init2(m0[i], 53);
    for (i = 0; i < 6 * NT; i++)
        mpfr_init2(ms[i], 200);
    vfy_system_init(sys);

    for (iter = 0; iter < 2; iter++)
    {
        if (iter == 0)
        {
            vfy_paper_randtest(ABC, s, k, K, J, state);
            vfy_system_set_paper(sys, ABC, s, k, K, J);
            for (j = 0; j < 4; j++)
            {
                fmpq_set_si(c, (slong) n_randint(state, 2049) - 1024, 1024);
                vfy_system_add_term(sys, c, ex[j][0], ex[j][1], ex[j][2]);
            }
        }
        else
            vfy_system_randtest(sys, state, 8, 4);
        vfy_state_randtest(y0, state);

        if (vfy_ode_d(yd, sys, y0, ts, NT, 1e-15, sd))
        {
            fail_inputs(sys, y0);
            TEST_FAIL("vfy_ode_d failed");
        }
        vfy_integrals_d(F0, sys, y0);
        vfy_integrals_d(F1, sys, yd + 6 * (NT - 1));
        err = fabs(F1[0] - F0[0]) / max_nan(1, fabs(F0[0]));
        err = max_nan(err, drift(sd));
        worst = max_nan(worst, err);
        if (!(err <= 1e-12))
        {
            fail_inputs(sys, y0);
            TEST_FAIL("double: energy drift %.3e (stats %.3e %.3e %.3e)",
                      err, sd->max_energy_drift, sd->max_sphere_drift,
                      sd->max_cyclic_drift);
        }

        for (i = 0; i < 6; i++)
            mpfr_set_d(m0[i], y0[i], MPFR_RNDN);
        if (vfy_ode_mpfr(ms, sys, (const mpfr_t *) m0, ts, NT, PREF, sm)
                || !(drift(sm) <= 1e-29))
        {
            fail_inputs(sys, y0);
            TEST_FAIL("mpfr 32 digits: drift %.3e", drift(sm));
        }

        /* double against MPFR at each time, up to the growth kappa of
           perturbations up to that time */
        for (j = 0; j < NT; j++)
            kappa[j] = 0;
        for (l = 0; l < 2; l++)
        {
            for (i = 0; i < 6; i++)
                y1[i] = y0[i] * (1 + 1e-9 * (2.0 * n_randint(state, 2) - 1));
            vfy_ode_d(yp, sys, y1, ts, NT, 1e-15, sm);
            for (j = 0; j < NT; j++)
                for (i = 0; i < 6; i++)
                    kappa[j] = max_nan(kappa[j], fabs(yp[6 * j + i]
                                       - yd[6 * j + i]) / 1e-9);
        }
        for (j = 0; j < NT; j++)
        {
            bound = (kappa[j] <= 100) ? 1e-12 : 1e-14 * kappa[j];
            err = nrm = 0;
            for (i = 0; i < 6; i++)
            {
                double r = mpfr_get_d(ms[6 * j + i], MPFR_RNDN);

                err = max_nan(err, fabs(yd[6 * j + i] - r));
                nrm = max_nan(nrm, fabs(r));
            }
            err /= nrm;
            if (!(err <= bound))
            {
                fail_inputs(sys, y0);
                TEST_FAIL("double vs mpfr at t = %g: %.3e (kappa %.1e)",
                          ts[j], err, kappa[j]);
            }
            printf("t-ode-quartic: system %d, t = %g: double vs 32 digits "
                   "%.1e (kappa %.1e)\n", iter, ts[j], err, kappa[j]);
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
        mpfr_clear(m0[i]);
    for (i = 0; i < 6 * NT; i++)
        mpfr_clear(ms[i]);
    flint_randclear(state);
    flint_cleanup();
    printf("t-ode-quartic: PASS (max drift of the integrals in double "
           "%.1e)\n", worst);
    return 0;
}
