/*
    t-ode-generic.c: a generic paper model (B != A, full symmetric K and J,
    s and k nonzero) over t in [0, 50]: the integrals are conserved in
    double and in MPFR, double agrees with MPFR at 60 digits, and MPFR at
    40 digits agrees with 60 digits to more than 30 digits.

    Such a system is in general chaotic: an error e in the state at some
    time grows to up to kappa e at t = 50, where kappa is measured here by
    perturbing the initial state.  The double run is held to 1e-12 when
    kappa <= 100, as any double integrator could not do better than about
    kappa times rounding; beyond, to 1e-14 kappa (a notice is printed).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <math.h>
#include "verify.h"
#include "testutil.h"

#define NT 3
static const double ts[NT] = {0, 20, 50};
#define P40 133     /* bits of 40 digits */
#define P60 200     /* bits of 60 digits */

static double
max_nan(double a, double b)
{
    return (isnan(a) || isnan(b)) ? NAN : (a > b ? a : b);
}

/* max norm of a - b over max norm of b */
static double
rel_d(const double * a, mpfr_t * b)
{
    double e = 0, m = 0, r;
    int i;

    for (i = 0; i < 6; i++)
    {
        r = mpfr_get_d(b[i], MPFR_RNDN);
        e = max_nan(e, fabs(a[i] - r));
        m = max_nan(m, fabs(r));
    }
    return e / m;
}

static double
rel_mpfr(mpfr_t * a, mpfr_t * b)
{
    mpfr_t d;
    double e = 0, m = 0;
    int i;

    mpfr_init2(d, mpfr_get_prec(b[0]));
    for (i = 0; i < 6; i++)
    {
        mpfr_sub(d, a[i], b[i], MPFR_RNDN);
        e = max_nan(e, fabs(mpfr_get_d(d, MPFR_RNDN)));
        m = max_nan(m, fabs(mpfr_get_d(b[i], MPFR_RNDN)));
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

static mpfr_t *
mvec(slong n, mpfr_prec_t prec)
{
    mpfr_t * v = flint_malloc(n * sizeof(mpfr_t));
    slong i;

    for (i = 0; i < n; i++)
        mpfr_init2(v[i], prec);
    return v;
}

static void
mvec_clear(mpfr_t * v, slong n)
{
    slong i;

    for (i = 0; i < n; i++)
        mpfr_clear(v[i]);
    flint_free(v);
}

int
main(void)
{
    flint_rand_t state;
    fmpq ABC[3], s[3], k[3], K[9], J[9];
    vfy_system_t sys;
    vfy_stats_t sd, s40, s60;
    double y0[6], y1[6], yd[6 * NT], yp[6 * NT], F0[3], F1[3];
    double kappa[NT], err, bound, e40, ef;
    mpfr_t * m0, * m40, * m60;
    int i, j, l;

    flint_randinit(state);
    flint_randseed(state, test_seed("t-ode-generic"), 5);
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
    m0 = mvec(6, 53);
    m40 = mvec(6 * NT, P60 + 64);
    m60 = mvec(6 * NT, P60 + 64);

    vfy_paper_randtest(ABC, s, k, K, J, state);
    vfy_state_randtest(y0, state);
    vfy_system_set_paper(sys, ABC, s, k, K, J);

    /* double: integrals conserved */
    if (vfy_ode_d(yd, sys, y0, ts, NT, 1e-15, sd))
    {
        fail_inputs(sys, y0);
        TEST_FAIL("vfy_ode_d failed");
    }
    vfy_integrals_d(F0, sys, y0);
    vfy_integrals_d(F1, sys, yd + 6 * (NT - 1));
    ef = max_nan(fabs(F1[0] - F0[0]) / max_nan(1, fabs(F0[0])),
                 fabs(F1[2] - F0[2]) / max_nan(1, fabs(F0[2])));
    ef = max_nan(ef, fabs(F1[1] - F0[1]));
    ef = max_nan(ef, sd->max_energy_drift);
    ef = max_nan(ef, sd->max_sphere_drift);
    ef = max_nan(ef, sd->max_cyclic_drift);
    if (!(ef <= 1e-12) || sd->steps < 50)
    {
        fail_inputs(sys, y0);
        TEST_FAIL("double: integral drift %.3e, %ld steps", ef,
                  (long) sd->steps);
    }

    /* kappa[j]: growth of perturbations of size 1e-9 up to ts[j] */
    for (j = 0; j < NT; j++)
        kappa[j] = 0;
    for (l = 0; l < 3; l++)
    {
        for (i = 0; i < 6; i++)
            y1[i] = y0[i] * (1 + 1e-9 * (2.0 * n_randint(state, 2) - 1));
        vfy_ode_d(yp, sys, y1, ts, NT, 1e-15, s40);
        for (j = 0; j < NT; j++)
            for (i = 0; i < 6; i++)
                kappa[j] = max_nan(kappa[j],
                                   fabs(yp[6 * j + i] - yd[6 * j + i]) / 1e-9);
    }

    /* MPFR at 60 and 40 digits */
    for (i = 0; i < 6; i++)
        mpfr_set_d(m0[i], y0[i], MPFR_RNDN);
    if (vfy_ode_mpfr(m60, sys, (const mpfr_t *) m0, ts, NT, P60, s60)
            || vfy_ode_mpfr(m40, sys, (const mpfr_t *) m0, ts, NT, P40,
                            s40))
    {
        fail_inputs(sys, y0);
        TEST_FAIL("vfy_ode_mpfr failed");
    }
    ef = max_nan(s40->max_energy_drift, s40->max_sphere_drift);
    ef = max_nan(ef, s40->max_cyclic_drift);
    if (!(ef <= 1e-38))
    {
        fail_inputs(sys, y0);
        TEST_FAIL("mpfr 40 digits: integral drift %.3e", ef);
    }

    for (j = 0; j < NT; j++)
    {
        bound = (kappa[j] <= 100) ? 1e-12 : 1e-14 * kappa[j];
        err = rel_d(yd + 6 * j, m60 + 6 * j);
        e40 = rel_mpfr(m40 + 6 * j, m60 + 6 * j);
        if (!(err <= bound) || !(e40 <= 1e-30))
        {
            fail_inputs(sys, y0);
            TEST_FAIL("t = %g: double vs 60 digits %.3e (bound %.1e, "
                      "kappa %.1e), 40 vs 60 digits %.3e", ts[j], err,
                      bound, kappa[j], e40);
        }
        if (j > 0)
            printf("t-ode-generic: t = %g: double vs 60 digits %.1e "
                   "(kappa %.1e%s), 40 vs 60 digits %.1e\n", ts[j], err,
                   kappa[j], kappa[j] > 100 ? ", chaotic" : "", e40);
    }

    printf("t-ode-generic: PASS (steps double %ld, 40 digits %ld, "
           "60 digits %ld; max drift double %.1e)\n", (long) sd->steps,
           (long) s40->steps, (long) s60->steps,
           max_nan(sd->max_energy_drift, sd->max_cyclic_drift));

    mvec_clear(m0, 6);
    mvec_clear(m40, 6 * NT);
    mvec_clear(m60, 6 * NT);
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
    return 0;
}
