/* t-timesol.c: the closed-form time solution on gamma3 = c against the
   multiprecision integrator of (1) from the same initial state at t = 10
   periods (25 digits), its Euler-Poisson residual in balls at 100 random
   times, the integrals h and f along it, its period, and T against
   statement 5 of the certificate.  Points of the A = B branch with two real
   roots (cn form) and four real roots (sn^2 form). */
#include "branch_find.h"
#include "testtimesol.h"

static const char * base = "K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,"
                           "J23=0,J33=1/3";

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
    int i, checks;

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
    checks = test_timesol_check(ts, c, fh, st);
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
