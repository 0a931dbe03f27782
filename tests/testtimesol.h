/*
    testtimesol.h: the checks of a closed-form time solution (src/timesol.h)
    shared by t-timesol (the circle) and t-timesol-curve (other orbits):
    the multiprecision integrator of (1) from the closed form's state at t
    = 0, at 10 T and 10.37 T; the Euler-Poisson residual in balls, the
    integrals h and f and the period at 100 random times; T against
    statement 5 of the certificate.
*/
#ifndef TESTTIMESOL_H
#define TESTTIMESOL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "timesol.h"
#include "testutil.h"

#define PREC 256

/* y (6 mpfr at PREC) = midpoints of the balls x */
static inline void to_mpfr(mpfr_t * y, arb_srcptr x)
{
    int i;
    for (i = 0; i < 6; i++)
        arf_get_mpfr(y[i], arb_midref(x + i), MPFR_RNDN);
}

/* Returns max_i |x_i - y_i| / max(1, |x_i|) as a double (x balls). */
static inline double rel_diff(arb_srcptr x, const mpfr_t * y)
{
    double worst = 0;
    arb_t t, s;
    int i;
    arb_init(t);
    arb_init(s);
    for (i = 0; i < 6; i++)
    {
        arb_set_interval_mpfr(s, y[i], y[i], PREC);
        arb_sub(t, x + i, s, PREC);
        arb_abs(t, t);
        {
            double e = arf_get_d(arb_midref(t), ARF_RND_UP)
                       + mag_get_d(arb_radref(t));
            double a = fabs(arf_get_d(arb_midref(x + i), ARF_RND_NEAR));
            e /= a > 1 ? a : 1;
            if (e > worst)
                worst = e;
        }
    }
    arb_clear(t);
    arb_clear(s);
    return worst;
}

/* Runs the checks on ts, built from the certificate c, named fh in the
   messages (random times from st); returns the number of checks. */
static inline int test_timesol_check(const orb_timesol_t ts,
                                     const orb_cert_t c, const char * fh,
                                     flint_rand_t st)
{
    arb_ptr y = _arb_vec_init(12), z = _arb_vec_init(12), r = _arb_vec_init(6);
    mpfr_t y0[6], y1[12], in[3];
    arb_t t, e;
    double tend[2], worst, wres = 0;
    vfy_stats_t stats;
    int i, k, checks = 0;

    if (getenv("T_TIMESOL_PRINT"))
        orb_timesol_fprint(stdout, ts, 20);
    /* T two ways: statement 5 and the closed form */
    for (i = 0; i < c->st[4].nballs; i++)
        if (strcmp(c->st[4].balls[i].name, "T") == 0)
        {
            TEST_ASSERT(arb_overlaps(c->st[4].balls[i].ball, ts->T),
                        "%s: T differs from statement 5", fh);
            checks++;
        }
    arb_init(t);
    arb_init(e);
    /* the integrator of (1) from the closed form's state at t = 0 */
    for (i = 0; i < 6; i++)
    {
        mpfr_init2(y0[i], PREC);
        mpfr_init2(y1[i], PREC);
        mpfr_init2(y1[6 + i], PREC);
    }
    for (i = 0; i < 3; i++)
        mpfr_init2(in[i], PREC);
    arb_zero(t);
    orb_timesol_state(y, ts, t, PREC);
    to_mpfr(y0, y);
    /* at 10 periods, and 0.37 of a period later (a time where the motion
       in the other direction is elsewhere) */
    arb_mul_ui(t, ts->T, 10, PREC);
    tend[0] = arf_get_d(arb_midref(t), ARF_RND_NEAR);
    arb_mul_ui(t, ts->T, 1037, PREC);
    arb_div_ui(t, t, 100, PREC);
    tend[1] = arf_get_d(arb_midref(t), ARF_RND_NEAR);
    TEST_ASSERT(vfy_ode_mpfr(y1, ts->sys, y0, tend, 2, 120, stats) == 0,
                "%s: integration failed", fh);
    worst = 0;
    for (k = 0; k < 2; k++)
    {
        double e;
        arb_set_d(t, tend[k]);
        orb_timesol_state(y, ts, t, PREC);
        e = rel_diff(y, y1 + 6 * k);
        TEST_ASSERT(e < 1e-25, "%s: closed form and integrator differ by"
                    " %.3g at t = %.6f", fh, e, tend[k]);
        worst = e > worst ? e : worst;
        checks++;
    }
    /* residual of (1), the integrals, and the period, at random times */
    for (k = 0; k < 100; k++)
    {
        double tr = 20.0 * arf_get_d(arb_midref(ts->T), ARF_RND_NEAR)
                    * n_randint(st, 1u << 30) / (double) (1u << 30);
        arb_set_d(t, tr);
        orb_timesol_state_jet(z, ts, t, 2, PREC);
        for (i = 0; i < 6; i++)
            arb_set(y + i, z + 2 * i);
        vfy_rhs_arb(r, ts->sys, y, PREC);
        for (i = 0; i < 6; i++)
        {
            double rad;
            arb_sub(e, z + 2 * i + 1, r + i, PREC);
            TEST_ASSERT(arb_contains_zero(e), "%s: residual %d excludes 0 at"
                        " t = %.17g", fh, i, tr);
            rad = mag_get_d(arb_radref(e)) + fabs(arf_get_d(arb_midref(e),
                                                            ARF_RND_UP));
            TEST_ASSERT(rad < 1e-60, "%s: residual %d ball too wide (%.3g)",
                        fh, i, rad);
            if (rad > wres)
                wres = rad;
        }
        to_mpfr(y0, y);
        vfy_integrals_mpfr(in, ts->sys, y0);
        for (i = 0; i < 3; i += 2)
        {
            mpq_t q;
            mpfr_t tol;
            mpq_init(q);
            mpfr_init2(tol, 53);
            mpfr_set_ui_2exp(tol, 1, -180, MPFR_RNDN);
            fmpq_get_mpq(q, i == 0 ? ts->h : ts->f);
            mpfr_sub_q(in[i], in[i], q, MPFR_RNDN);
            mpq_clear(q);
            TEST_ASSERT(mpfr_cmpabs(in[i], tol) < 0, "%s: %s"
                        " differs by %.3g at t = %.17g", fh, i == 0 ?
                        "energy - h" : "cyclic - f",
                        mpfr_get_d(in[i], MPFR_RNDN), tr);
            mpfr_clear(tol);
        }
        /* the state repeats after state_period T */
        arb_mul_si(e, ts->T, ts->state_period, PREC);
        arb_add(e, e, t, PREC);
        orb_timesol_state(r, ts, e, PREC);
        for (i = 0; i < 6; i++)
            TEST_ASSERT(arb_overlaps(r + i, y + i), "%s: not periodic with"
                        " %ld T (component %d)", fh,
                        (long) ts->state_period, i);
        checks += 9;
    }
    printf("  %s: kind %s, m = %.6f, T = %.6f, state period %ld T;"
           " integrator at 10 T, 10.37 T: %.2g; widest residual ball"
           " %.2g\n", fh, ts->kind == ORB_TS_SN2 ? "sn^2" : "cn",
           arf_get_d(arb_midref(ts->m), ARF_RND_NEAR),
           arf_get_d(arb_midref(ts->T), ARF_RND_NEAR),
           (long) ts->state_period, worst, wres);
    for (i = 0; i < 6; i++)
    {
        mpfr_clear(y0[i]);
        mpfr_clear(y1[i]);
        mpfr_clear(y1[6 + i]);
    }
    for (i = 0; i < 3; i++)
        mpfr_clear(in[i]);
    arb_clear(t);
    arb_clear(e);
    _arb_vec_clear(y, 12);
    _arb_vec_clear(z, 12);
    _arb_vec_clear(r, 6);
    return checks;
}

#endif
