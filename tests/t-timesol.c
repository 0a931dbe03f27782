/* t-timesol.c: the closed-form time solution on gamma3 = c against the
   multiprecision integrator of (1) from the same initial state at t = 10
   periods (25 digits), its Euler-Poisson residual in balls at 100 random
   times, the integrals h and f along it, its period, and T against
   statement 5 of the certificate.  Points of the A = B branch with two real
   roots (cn form) and four real roots (sn^2 form). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "branch_find.h"
#include "timesol.h"
#include "testutil.h"

#define PREC 256

static const char * base = "K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,"
                           "J23=0,J33=1/3";

/* y (6 mpfr at PREC) = midpoints of the balls x */
static void to_mpfr(mpfr_t * y, arb_srcptr x)
{
    int i;
    for (i = 0; i < 6; i++)
        arf_get_mpfr(y[i], arb_midref(x + i), MPFR_RNDN);
}

/* Returns max_i |x_i - y_i| / max(1, |x_i|) as a double (x balls). */
static double rel_diff(arb_srcptr x, const mpfr_t * y)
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

static int check_point(const orb_model_t m, const orb_derived_t d,
                       const orb_branch_t b, const char * base,
                       const char * fh, int kind, slong period,
                       flint_rand_t st)
{
    orb_cert_t c;
    orb_timesol_t ts;
    char set[512], why[512];
    fmpq * vals = _fmpq_vec_init(d->sys->nvars + 1);
    int * given = calloc(d->sys->nvars + 1, sizeof(int));
    arb_ptr y = _arb_vec_init(12), z = _arb_vec_init(12), r = _arb_vec_init(6);
    mpfr_t y0[6], y1[12], in[3];
    arb_t t, e;
    double tend[2], worst, wres = 0;
    vfy_stats_t stats;
    int i, k, checks = 0;

    snprintf(set, sizeof(set), "%s,%s", base, fh);
    orb_cert_init(c);
    c->in.branch = "4bcc03c18ef06ea0";
    c->in.fix = "A=1,B=1,C=17/10";
    c->in.ansatz = "gamma3 = 1/3";
    c->in.set = set;
    c->in.digits = 40;
    TEST_ASSERT(orb_branch_values(vals, given, set, d->sys, b, "t") == 0,
                "values %s", set);
    TEST_ASSERT(orb_cert_point(c, b, d, vals, "t") == 0, "point");
    orb_certify(c, m, d, b);
    for (i = 0; i < ORB_CERT_NSTMT; i++)
        TEST_ASSERT(c->st[i].status == ORB_CERT_PROVEN, "%s: statement %d:"
                    " %s", fh, i + 1, c->st[i].reason);
    orb_timesol_init(ts);
    TEST_ASSERT(orb_timesol_set_cert(ts, c, m, d, PREC, why, sizeof(why))
                == 0, "%s: %s", fh, why);
    TEST_ASSERT(ts->kind == kind && ts->state_period == period, "%s: kind"
                " %d, state period %ld, expected %d, %ld", fh, ts->kind,
                (long) ts->state_period, kind, (long) period);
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
           " integrator at 10 T, 10.37 T: %.2g; widest residual ball %.2g\n", fh,
           ts->kind == ORB_TS_SN2 ? "sn^2" : "cn",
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
    orb_timesol_clear(ts);
    orb_cert_clear(c);
    _fmpq_vec_clear(vals, d->sys->nvars + 1);
    free(given);
    return checks;
}

int main(void)
{
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b;
    flint_rand_t st;
    int checks = 0;

    flint_randinit(st);
    flint_randseed(st, test_seed("t-timesol"), 1);
    TEST_ASSERT(orb_branch_find(m, d, res, &b, NULL, "A=1,B=1,C=17/10",
                                "gamma3 = 1/3", "4bcc03c18ef06ea0", "t")
                == 0, "branch not found");
    /* two real roots; then four with the motion [-s, s], [-s, r2] (gamma2
       through 0 at one end: state period 2T), [r3, s], and [r3, r4] =
       [-s, s] with both other roots below */
    checks += check_point(m, d, b, base, "f=1/2,h=2", ORB_TS_CN, 1, st);
    checks += check_point(m, d, b, base, "f=1/2,h=1/2", ORB_TS_SN2, 1, st);
    checks += check_point(m, d, b, "K11=1,K13=1/2,K23=0,K33=2,J11=-1,J13=1,"
                          "J23=0,J33=1", "f=1/2,h=0", ORB_TS_SN2, 2, st);
    checks += check_point(m, d, b, "K11=1,K13=-1,K23=0,K33=1/2,J11=1/2,"
                          "J13=1,J23=0,J33=-1", "f=2,h=3", ORB_TS_SN2, 2, st);
    checks += check_point(m, d, b, "K11=-2,K13=1,K23=0,K33=-1,J11=0,J13=0,"
                          "J23=0,J33=1", "f=-1,h=3", ORB_TS_SN2, 1, st);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    flint_randclear(st);
    printf("t-timesol: %d checks pass (integrator at 10 periods, residual"
           " balls, integrals, period)\n", checks);
    return 0;
}
