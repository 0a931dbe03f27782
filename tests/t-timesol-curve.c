/* t-timesol-curve.c: the closed-form time solution on a curve gamma3 =
   c + c1 gamma1 other than the circle (src/timesol_curve.c), on the
   certificates of t-certify-curve-period:
   - the great circle c0 = c1 = 0 of the heavy gyrostat with A = B = 1,
     C = 17/10, taken as the plane gamma3 = c0 + c1*gamma1 (G cubic: the
     sn^2 form with a root at infinity, before the motion's roots at s1 =
     1/3, h = 2 (the motion [-1, 1]), after them at s1 = -1/3, h = 0
     (the motion [0, 1], state period 2T));
   - the fluid model at the point of the README's circle certificate as
     the plane (c0 = 1/3, c1 = 0, G quartic, the cn form);
   - the plane gamma3 = 1/4 + gamma1/5 of the heavy gyrostat with A = B =
     C = 1 (G quadratic: m = 0, and c1 != 0);
   - the quotient gamma3 = c0/(1 + d*gamma1) of the heavy gyrostat with
     A = B = 1, C = 17/10 on its branch d = 0 (M = 1 at the point, G
     quadratic).
   For each, the checks of testtimesol.h (the multiprecision integrator
   of (1) from the closed form's state at t = 0 to 10 T and 10.37 T, the
   residual of (1) in balls, h, f and the period at random times, T
   against statement 5), and the closed form against the integrator of
   (1) in double started from the state orb_orbit_state builds on the
   curve at statement 4's gamma1 (gamma2 > 0, gamma1dot > 0), at 60 times
   over 1.5 T.  The quartic also against the closed form of the circle
   certificate of the same motion.  On the orbit gamma3^2 = P
   (src/timesol_sq.c): the Bobylev-Steklov motion of the heavy body A =
   2, B = 3/2, C = 1, s = (1, 0, 0), gamma3^2 = -gamma1/2 (G cubic, the
   root at infinity first, gamma3 = kap3 cn/den, den constant), with the
   same checks (the
   double integration from orb_orbit_state_sq's state, gamma3 > 0 as
   statement 4), and gamma3 passing from + to - at the turning point b =
   0 (t = T/2); and its mirror image s1 = -1, gamma3^2 = gamma1/2 (the
   motion [e2, e3] of a cubic, the root at infinity last, den = [13]
   dn^2, gamma3 = kap3 sn dn/den, from + to - at a = 0, t = T).  No
   certified point on gamma3^2 = P that is refused is known here (the
   refusals are in src/timesol_sq.c). */
#include <math.h>
#include <flint/profiler.h>
#include "classify.h"
#include "testcertrun.h"
#include "testtimesol.h"

/* The state of ts at the double t, as doubles. */
static void state_d(double * y, const orb_timesol_t ts, double t)
{
    arb_ptr z = _arb_vec_init(6);
    arb_t tt;
    int i;
    arb_init(tt);
    arb_set_d(tt, t);
    orb_timesol_state(z, ts, tt, PREC);
    for (i = 0; i < 6; i++)
        y[i] = arf_get_d(arb_midref(z + i), ARF_RND_NEAR);
    arb_clear(tt);
    _arb_vec_clear(z, 6);
}

/* The time in (0, T/2) at which gamma1 of ts is q (gamma1 increases
   there), by bisection. */
static double time_at(const orb_timesol_t ts, double q)
{
    double lo = 0, hi = arf_get_d(arb_midref(ts->T), ARF_RND_NEAR) / 2;
    double y[6];
    int k;
    for (k = 0; k < 60; k++)
    {
        state_d(y, ts, (lo + hi) / 2);
        if (y[0] < q)
            lo = (lo + hi) / 2;
        else
            hi = (lo + hi) / 2;
    }
    return (lo + hi) / 2;
}

/* sigma3 = sign(gamma2 gamma3 gamma1dot) of statement 4's state on a
   branch of the circulating system (a motion one way keeps it; on
   gamma3 = g, gamma3 is left out), else 1. */
static int sigma3(const cert_run_struct * r)
{
    return r->c->curve_dir != 0 ? r->c->curve_s2 * r->c->curve_s3
                                  * r->c->curve_dir : 1;
}

/* Integrates (1) in double from the state on the curve at statement 4's
   gamma1 = q (orb_orbit_state: gamma2 > 0, gamma1dot > 0; gamma3 of the
   sign sigma3 on gamma3^2 = P, gamma2 of the sign sigma on gamma3 = g, as
   in the closed form) and returns
   the largest difference from the closed form at t_q + t, t_q the time
   the closed form reaches q, over t = 0 and 60 times in (0, 1.5 T]. */
static double against_orbit_state(const cert_run_struct * r,
                                  const orb_timesol_t ts)
{
    enum { NT = 60 };
    fmpq * gq = _fmpq_vec_init(ORB_ORBIT_NCOEFFS(r->d));
    double * gc = malloc(sizeof(double) * ORB_ORBIT_NCOEFFS(r->d));
    double y0[6], y[6], tq, q = fmpq_get_d(r->c->curve_q), worst = 0;
    double T = arf_get_d(arb_midref(ts->T), ARF_RND_NEAR), tt[NT], ys[6 * NT];
    orb_curve_struct cv;
    vfy_stats_t stats;
    int i, k;
    TEST_ASSERT(orb_orbit_coeffs_at(gc, gq, &cv, r->d, r->c->point) == 0,
                "g at the point");
    if (ts->square)
        TEST_ASSERT(orb_orbit_state_sq(y0, ts->sys, &cv, q, 1, sigma3(r), 1,
                                       fmpq_get_d(ts->f),
                                       fmpq_get_d(ts->h)) == 0,
                    "no state at gamma1 = %g", q);
    else
        TEST_ASSERT(orb_orbit_state(y0, ts->sys, &cv, q, sigma3(r), 1,
                                    fmpq_get_d(ts->f), fmpq_get_d(ts->h))
                    == 0, "no state at gamma1 = %g", q);
    tq = time_at(ts, q);
    state_d(y, ts, tq);
    for (k = 0; k < 6; k++)
        worst = fmax(worst, fabs(y[k] - y0[k]));
    for (i = 0; i < NT; i++)
        tt[i] = 1.5 * T * (i + 1) / NT;
    TEST_ASSERT(vfy_ode_d(ys, ts->sys, y0, tt, NT, 1e-15, stats) == 0,
                "the integration failed");
    for (i = 0; i < NT; i++)
    {
        state_d(y, ts, tq + tt[i]);
        for (k = 0; k < 6; k++)
            worst = fmax(worst, fabs(y[k] - ys[6 * i + k]));
    }
    free(gc);
    _fmpq_vec_clear(gq, ORB_ORBIT_NCOEFFS(r->d));
    return worst;
}

/* On gamma3^2 = P: gamma3 vanishes at t0 = T/2 (J4 has cn: at the upper
   turning point) or t0 = T (J4 has sn: at the lower one), and is > 0
   (the form's sign) on (t0 - T, t0), < 0 on (t0, t0 + T), 0 at t0
   where gamma1 is the root of P (balls); returns the number of checks. */
static int sign_change(const orb_timesol_t ts)
{
    arb_ptr y = _arb_vec_init(6);
    arb_t t, t0, e;
    fmpq_t q;
    int k, checks = 0;
    arb_init(t);
    arb_init(t0);
    arb_init(e);
    fmpq_init(q);
    TEST_ASSERT(ts->e4[0] + ts->e4[1] == 1, "gamma3 = kap3 J4/den: J4 has"
                " neither sn nor cn");
    arb_mul_2exp_si(t0, ts->T, ts->e4[1] ? -1 : 0);
    for (k = 1; k < 40; k++)
    {
        /* t0 -+ k T/40 */
        arb_mul_ui(e, ts->T, k, PREC);
        arb_div_ui(e, e, 40, PREC);
        arb_sub(t, t0, e, PREC);
        orb_timesol_state(y, ts, t, PREC);
        TEST_ASSERT(arb_is_positive(y + 2), "gamma3 not > 0 at t0 - %d"
                    " T/40", k);
        arb_add(t, t0, e, PREC);
        orb_timesol_state(y, ts, t, PREC);
        TEST_ASSERT(arb_is_negative(y + 2), "gamma3 not < 0 at t0 + %d"
                    " T/40", k);
        checks += 2;
    }
    orb_timesol_state(y, ts, t0, PREC);
    fmpq_div(q, ts->p0, ts->p1);
    fmpq_neg(q, q);
    arb_set_fmpq(e, q, PREC);
    arb_sub(e, e, y + 0, PREC);
    TEST_ASSERT(arb_contains_zero(y + 2) && arb_contains_zero(e),
                "at t0: gamma3 not 0, or gamma1 not the root of P");
    printf("  gamma3 > 0 on (t0 - T, t0), < 0 on (t0, t0 + T), t0 = %s,"
           " gamma3 = 0 and gamma1 = -p0/p1 at t0 (balls, 79 times)\n",
           ts->e4[1] ? "T/2" : "T");
    arb_clear(t);
    arb_clear(t0);
    arb_clear(e);
    fmpq_clear(q);
    _arb_vec_clear(y, 6);
    return checks + 1;
}

/* On gamma3^2 = P with P > 0 on the whole orbit (J4 is 1 or dn): gamma3
   has the sign s at 80 times over [0, 2T] (balls); returns the number of
   checks. */
static int one_sheet(const orb_timesol_t ts, int s)
{
    arb_ptr y = _arb_vec_init(6);
    arb_t t;
    int k;
    arb_init(t);
    for (k = 0; k <= 80; k++)
    {
        arb_mul_ui(t, ts->T, k, PREC);
        arb_div_ui(t, t, 40, PREC);
        orb_timesol_state(y, ts, t, PREC);
        TEST_ASSERT(s > 0 ? arb_is_positive(y + 2) : arb_is_negative(y + 2),
                    "gamma3 not of the sign %d at %d T/40", s, k);
    }
    printf("  gamma3 %s 0 at 81 times over [0, 2T] (balls): one sheet\n",
           s > 0 ? ">" : "<");
    arb_clear(t);
    _arb_vec_clear(y, 6);
    return 81;
}

/* The closed form of r (kind, state period), checked. */
static int check_curve(const cert_run_struct * r, const char * tag,
                       int kind, slong period, flint_rand_t st)
{
    orb_timesol_t ts;
    char why[512];
    int checks;
    double dev;
    timeit_t tm;
    TEST_ASSERT(r->c->st[3].status == ORB_CERT_PROVEN
                && r->c->st[4].status == ORB_CERT_PROVEN, "%s: %s; %s",
                tag, r->c->st[3].reason, r->c->st[4].reason);
    orb_timesol_init(ts);
    timeit_start(tm);
    TEST_ASSERT(orb_timesol_set_cert(ts, r->c, r->m, r->d, PREC, why,
                                     sizeof(why)) == 0, "%s: %s", tag, why);
    timeit_stop(tm);
    printf("  %s: the closed form at %d bits in %ld ms\n", tag, PREC,
           (long) tm->wall);
    TEST_ASSERT(ts->curve && ts->kind == kind
                && ts->state_period == period, "%s: kind %d, state period"
                " %ld", tag, ts->kind, (long) ts->state_period);
    if (getenv("T_TIMESOL_PRINT"))
        orb_timesol_fprint(stdout, ts, 20);
    {
        /* the signs the form states for small t > 0 (emit's header) */
        double y[6];
        state_d(y, ts, arf_get_d(arb_midref(ts->T), ARF_RND_NEAR) / 8);
        TEST_ASSERT(y[1] * ts->s2 > 0 && (!ts->square || y[2] * ts->s3 > 0)
                    && (ts->square ? ts->s3 : ts->s2) == sigma3(r), "%s:"
                    " gamma2 = %g, gamma3 = %g at T/8, stated signs %d, %d",
                    tag, y[1], y[2], ts->s2, ts->s3);
    }
    checks = test_timesol_check(ts, r->c, tag, st);
    dev = against_orbit_state(r, ts);
    printf("  %s: (1) in double from orb_orbit_state at gamma1 = %g,"
           " over 1.5 T: within %.2g\n", tag, fmpq_get_d(r->c->curve_q),
           dev);
    TEST_ASSERT(dev < 1e-10, "%s: the closed form and (1) from the curve's"
                " state differ by %.3g", tag, dev);
    if (ts->square && ts->e4[0] + ts->e4[1] == 0)
        checks += one_sheet(ts, sigma3(r));
    else if (ts->square)
        checks += sign_change(ts);
    orb_timesol_clear(ts);
    return checks + 1;
}

/* The closed forms of two certificates of the same motion agree at 7
   times over 10 T (balls overlap). */
static void same_motion(const cert_run_struct * a, const cert_run_struct * b)
{
    orb_timesol_t s, u;
    arb_ptr y = _arb_vec_init(6), z = _arb_vec_init(6);
    arb_t t;
    char why[512];
    int i, k;
    orb_timesol_init(s);
    orb_timesol_init(u);
    arb_init(t);
    TEST_ASSERT(orb_timesol_set_cert(s, a->c, a->m, a->d, PREC, why,
                                     sizeof(why)) == 0
                && orb_timesol_set_cert(u, b->c, b->m, b->d, PREC, why,
                                        sizeof(why)) == 0, "%s", why);
    for (k = 0; k < 7; k++)
    {
        arb_mul_ui(t, s->T, 10 * k + 1, PREC);
        arb_div_ui(t, t, 7, PREC);
        orb_timesol_state(y, s, t, PREC);
        orb_timesol_state(z, u, t, PREC);
        for (i = 0; i < 6; i++)
            TEST_ASSERT(arb_overlaps(y + i, z + i), "the plane and the"
                        " circle differ at time %d, component %d", k, i);
    }
    printf("  the fluid plane and the circle certificate: the same state at"
           " 7 times over 10 T (balls overlap)\n");
    arb_clear(t);
    _arb_vec_clear(y, 6);
    _arb_vec_clear(z, 6);
    orb_timesol_clear(s);
    orb_timesol_clear(u);
}

/* The certificates of the checks: model, fix, ansatz, branch, set, the
   tag, the kind and the state period expected. */
typedef struct
{
    const char * model, * fix, * ansatz, * id, * set, * tag;
    int kind;
    slong period;
    int circulating;        /* a branch of the circulating system */
}
curve_case;

static const curve_case cases[] = {
    { "data/models/heavy-gyrostat.model", "A=1,B=1,C=17/10",
      "gamma3 = c0 + c1*gamma1", "fb1a962589a1d3a7",
      "s1=1/3,s2=0,k3=1/7,h=2", "great circle as a plane (cubic)",
      ORB_TS_SN2, 1, 0 },
    /* the motion [0, 1], the root at infinity after it, gamma2 through 0
       at gamma1 = 1 only */
    { "data/models/heavy-gyrostat.model", "A=1,B=1,C=17/10",
      "gamma3 = c0 + c1*gamma1", "fb1a962589a1d3a7",
      "s1=-1/3,s2=0,k3=1/7,h=0", "the same, s1 = -1/3, h = 0 (cubic)",
      ORB_TS_SN2, 2, 0 },
    { NULL, "A=1,B=1,C=17/10,K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,"
      "J23=0,J33=1/3,k1=4030/21429", "gamma3 = c0 + c1*gamma1",
      "419b61e3a6a6a648", "s1=458528797/2642581422,h=2",
      "fluid circle point as a plane (quartic)", ORB_TS_CN, 1, 0 },
    { "data/models/heavy-gyrostat.model", "A=1,B=1,C=1",
      "gamma3 = c0 + c1*gamma1", "8754135cb9cd5298",
      "s3=-1/2,k3=1/3,c0=1/4,c1=1/5",
      "the plane 1/4 + gamma1/5 (quadratic)", ORB_TS_SN2, 1, 0 },
    /* the quotient on its branch d = 0 (M constant) */
    { "data/models/heavy-gyrostat.model", "A=1,B=1,C=17/10",
      "gamma3 = c0/(1 + d*gamma1)", "40ce11057b92e3c8",
      "s3=-1/2,f=1/3,c0=1/4", "the quotient at d = 0 (quadratic)",
      ORB_TS_SN2, 1, 0 },
    /* gamma3^2 = P: Bobylev-Steklov (gamma2 and gamma3 change sign,
       state period 2T) */
    { "data/models/heavy-gyrostat.model",
      "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0", "gamma3^2 = a0 + a1*gamma1",
      "c09f51a529d7fb2b", "s1=1,a1=-1/2",
      "Bobylev-Steklov, gamma3^2 = -gamma1/2 (cubic)", ORB_TS_SN2, 2, 0 },
    /* its mirror image s1 = -1: the motion [e2, e3], the root at infinity
       last, den = [13] dn^2, gamma3 = kap3 sn dn/den */
    { "data/models/heavy-gyrostat.model",
      "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0", "gamma3^2 = a0 + a1*gamma1",
      "c09f51a529d7fb2b", "s1=-1,a1=1/2",
      "the mirror, gamma3^2 = gamma1/2 (cubic)", ORB_TS_SN2, 2, 0 },
    /* Bobylev-Steklov with a0 != 0, motions one way (certify
       --circulating): P > 0 on the whole orbit, sigma3 = 1 and, with f
       reversed, -1; and P = 0 inside the orbit, gamma3 through 0 */
    { "data/models/heavy-gyrostat.model",
      "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0", "gamma3^2 = a0 + a1*gamma1",
      "adca71928888333b", "f=1,a0=1/2,a1=1/4",
      "one way, gamma3^2 = 1/2 + gamma1/4 (cubic)", ORB_TS_SN2, 1, 1 },
    { "data/models/heavy-gyrostat.model",
      "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0", "gamma3^2 = a0 + a1*gamma1",
      "adca71928888333b", "f=-1,a0=1/2,a1=1/4",
      "one way the other way round, f = -1 (cubic)", ORB_TS_SN2, 1, 1 },
    { "data/models/heavy-gyrostat.model",
      "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0", "gamma3^2 = a0 + a1*gamma1",
      "adca71928888333b", "f=1,a0=1/4,a1=-1/2",
      "one way, gamma3^2 = 1/4 - gamma1/2 (cubic)", ORB_TS_SN2, 2, 1 },
    /* Lagrange's regular precession (the circle's S form): G quadratic,
       sign(gamma2 gamma1dot) = 1 and -1 */
    { "data/models/heavy-gyrostat.model", "A=1,B=1,C=17/10,s1=0,s2=0,k1=0,"
      "k2=0", "gamma3 = c", "56b2e3d880d27690", "k3=1/2,f=1,c=1/3,r0=1",
      "Lagrange's precession (quadratic)", ORB_TS_SN2, 1, 1 },
    { "data/models/heavy-gyrostat.model", "A=1,B=1,C=17/10,s1=0,s2=0,k1=0,"
      "k2=0", "gamma3 = c", "56b2e3d880d27690", "k3=1/2,f=1,c=1/3,r0=-1",
      "Lagrange's precession the other way round", ORB_TS_SN2, 1, 1 }
};

int main(void)
{
    cert_run_struct r, o;
    flint_rand_t st;
    int checks = 0;
    size_t k;

    flint_randinit(st);
    flint_randseed(st, test_seed("t-timesol-curve"), 1);
    for (k = 0; k < sizeof(cases) / sizeof(cases[0]); k++)
    {
        const curve_case * e = cases + k;
        test_certify_run_sys(&r, e->model, e->fix, e->ansatz, e->id, e->set,
                             NULL, e->circulating);
        checks += check_curve(&r, e->tag, e->kind, e->period, st);
        if (e->model == NULL)
        {
            /* the same motion as the circle certificate of the README */
            test_certify_run(&o, NULL, "A=1,B=1,C=17/10", "gamma3 = 1/3",
                             "4bcc03c18ef06ea0", "K11=1/2,K13=1/3,K23=0,"
                             "K33=1/5,J11=1/7,J13=0,J23=0,J33=1/3,f=1/2,"
                             "h=2", NULL);
            same_motion(&r, &o);
            test_cert_release(&o);
        }
        test_cert_release(&r);
    }
    flint_randclear(st);
    printf("t-timesol-curve: %d checks pass\n", checks);
    return 0;
}
