/*
    t-certify-curve-period.c: statement 5 on an orbit other than the
    circle (src/certify_curve_period.c), the period T of gamma1(t), against
    the motion itself and against the elliptic period of the circle.
    - The ansatz gamma3 = c0 + c1*gamma1 on the heavy gyrostat with A = B
      = 1, C = 17/10, on a branch that is the great circle c0 = c1 = 0 (G
      cubic, H not constant): T against the time (1), integrated by
      verify/ from statement 4's state, takes for gamma1 to come back to
      that gamma1 in the same direction (within 1e-9); T changed by 1e-6
      of itself fails that comparison; the certificate goes through
      recheck.  (The plane with G quadratic and the quotient are compared
      so in t-certify-curve.)
    - The fluid model with the ansatz gamma3 = c0 + c1*gamma1 at the
      point of the circle certificate of the README (the branch has c0 =
      1/3, c1 = 0; G quartic): the quadrature's ball overlaps the ball of
      the circle code, 2 sqrt(lambda1/|a|) g K(m).
    - The independent period of recheck (verify/recheck_curve_period.c,
      4 K(m)/sqrt(S) from the roots of the exact gamma1dot^2, K by the
      AGM) against the quadrature's T: the plane gamma3 = c0 + c1*gamma1
      of the heavy gyrostat with A = B = C = 1 (G quadratic), the great
      circle above (cubic), the fluid plane (quartic, four real roots):
      the balls overlap, the independent one to at least the bits asked;
      a certificate with T moved by 2^-100 of itself fails recheck (on
      the heavy gyrostat).  And every case of the independent period
      (degree 2; 3 on either interval; 4 real roots on each of the three
      intervals; two real roots and a complex pair) on polynomials with
      known roots, a constant denominator and a common factor to cancel,
      against a trapezoidal rule in double (within 1e-11); and the cases
      it leaves to the quadrature (a denominator with a root, degree 6, a
      repeated root: 0) or refuses (G(q) < 0: -1).
    - The Bobylev-Steklov orbit gamma3^2 = a1*gamma1 (heavy body, A = 2,
      B = 3/2, C = 1, s1 = 1, a1 = -1/2): T against the return time in (1)
      from statement 4's state with gamma3 > 0, whose motion turns at
      gamma2 = 0 below and at gamma3 = 0 above, where it passes to
      gamma3 < 0 (b = 0 checked); the certificate goes through recheck.
    - gamma1dot^2 odd in gamma2 (the great circle with s2 = 1/5, h = 2):
      G+ on gamma2 > 0 and G- on gamma2 < 0, T = the sum of both halves'
      times, against the return time in (1) and through recheck; at h =
      1/4 and h = 0 the motion turns back at zeros of 2D(U + h), T twice
      the time along the arc between them, against (1) too.
    - Refusals, with their reasons: no motion (a free value moved off the
      branch).
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <flint/profiler.h>
#include "branch_find.h"
#include "certify.h"
#include "classify.h"
#include "recheck.h"
#include "testutil.h"
#include "testorbit.h"
#include "testcertrun.h"

static const char * heavy = "data/models/heavy-gyrostat.model";
static const char * bs_fix = "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0";
static const char * fluid_fix = "A=1,B=1,C=17/10,K11=1/2,K13=1/3,K23=0,"
                                "K33=1/5,J11=1/7,J13=0,J23=0,J33=1/3";

/* Certifies as test_certify_run, printing the status of statement 5. */
static void certify(cert_run_struct * r, const char * model,
                    const char * fix, const char * ansatz, const char * id,
                    const char * set, const char * perturb)
{
    test_certify_run(r, model, fix, ansatz, id, set, perturb);
    printf("t-certify-curve-period: %s, branch %s at %s: statement 5 %s\n",
           ansatz, id, set, orb_cert_status_names[r->c->st[4].status]);
}

/* The independent period of r at twice its precision overlaps the
   quadrature's T, to at least the bits the digits ask; returns the
   degree of gamma1dot^2. */
static slong independent(const cert_run_struct * r)
{
    const arb_struct * Tq = orb_cert_find_ball(r->c, 4, "T");
    fmpq_poly_t num, den;
    arb_t T, diff;
    slong k, deg = -1, need = (slong) (r->c->in.digits * 3.33);
    timeit_t tm;
    int res = 0;
    char * s, * sd;
    fmpq_poly_init(num);
    fmpq_poly_init(den);
    arb_init(T);
    arb_init(diff);
    TEST_ASSERT(r->c->st[4].status == ORB_CERT_PROVEN && Tq != NULL
                && orb_cert_curve_speed(num, den, r->c, r->d) == NULL,
                "statement 5: %s", r->c->st[4].reason);
    timeit_start(tm);
    for (k = 0; k < 100; k++)
        res = vfy_curve_period_elliptic(T, &deg, num, den, r->c->curve_q,
                                        2 * r->c->prec);
    timeit_stop(tm);
    arb_sub(diff, T, Tq, 2 * r->c->prec);
    s = arb_get_str(T, 40, 0);
    sd = arb_get_str(diff, 3, 0);
    printf("t-certify-curve-period: independent T = %s (degree %ld, %ld"
           " bits, %.2f ms), T - quadrature = %s\n", s, (long) deg,
           (long) arb_rel_accuracy_bits(T), tm->wall / 100.0, sd);
    flint_free(sd);
    flint_free(s);
    TEST_ASSERT(res == 1, "the independent period is not computed (%d,"
                " degree %ld)", res, (long) deg);
    TEST_ASSERT(arb_overlaps(T, Tq), "the independent period differs from"
                " the quadrature's");
    TEST_ASSERT(arb_rel_accuracy_bits(T) >= need, "the independent period"
                " to %ld bits only", (long) arb_rel_accuracy_bits(T));
    fmpq_poly_clear(num);
    fmpq_poly_clear(den);
    arb_clear(T);
    arb_clear(diff);
    return deg;
}

/* A certificate of r with T moved by 2^-100 of itself fails recheck. */
static void moved_T_fails(cert_run_struct * r, const char * path)
{
    orb_cert_stmt_struct * st = r->c->st + 4;
    slong k;
    for (k = 0; k < st->nballs; k++)
        if (strcmp(st->balls[k].name, "T") == 0)
        {
            arb_t e;
            arb_init(e);
            arb_mul_2exp_si(e, st->balls[k].ball, -100);
            arb_add(st->balls[k].ball, st->balls[k].ball, e, r->c->prec);
            arb_clear(e);
        }
    TEST_ASSERT(orb_cert_write(r->c, path) == 0, "write %s", path);
    TEST_ASSERT(vfy_recheck_file(path, stdout) == 1, "recheck of a moved T");
    remove(path);
}

/* p(x) in double. */
static double eval_d(const fmpq_poly_t p, double x)
{
    double y = 0;
    slong k;
    fmpq_t cf;
    fmpq_init(cf);
    for (k = fmpq_poly_degree(p); k >= 0; k--)
    {
        fmpq_poly_get_coeff_fmpq(cf, p, k);
        y = y * x + fmpq_get_d(cf);
    }
    fmpq_clear(cf);
    return y;
}

/* 2 int_a^b dx/sqrt(G), G = num/den, by the trapezoidal rule in theta
   after x = (a + b)/2 + (b - a)/2 sin(theta) (G/((x - a)(b - x)) is
   smooth: the rule converges geometrically), in double. */
static double trapezoid_period(const fmpq_poly_t num, const fmpq_poly_t den,
                               double a, double b)
{
    const double pi = 3.14159265358979323846;
    double s = 0, m = (a + b) / 2, h = (b - a) / 2;
    slong i, n = 2000;
    for (i = 0; i < n; i++)
    {
        double th = -pi / 2 + pi * (i + 0.5) / n, x = m + h * sin(th);
        /* dx/sqrt(G) = h cos(th) dth/sqrt(G) */
        s += h * cos(th) / sqrt(eval_d(num, x) / eval_d(den, x));
    }
    return 2 * s * pi / n;
}

/* The independent period of num/den = k (x - r0)...(x - r_{deg-1}) /
   den0 times (x + 7)/(x + 7) (a common factor to cancel), r given as
   strings, between real roots a < q < b, against trapezoid_period
   (within 1e-11 of itself); a pair of complex roots u +- iv given as
   "u" "v" after the real ones when cplx. */
static void synthetic(const char * lc, const char * den0, int nr,
                      const char * const * r, int cplx, const char * q,
                      double a, double b)
{
    fmpq_poly_t num, den, f;
    fmpq_t t;
    arb_t T;
    slong deg;
    int k, res;
    double Tt;
    fmpq_poly_init(num);
    fmpq_poly_init(den);
    fmpq_poly_init(f);
    fmpq_init(t);
    arb_init(T);
    fmpq_set_str(t, lc, 10);
    fmpq_poly_set_fmpq(num, t);
    for (k = 0; k < nr; k++)
    {
        fmpq_set_str(t, r[k], 10);
        fmpq_neg(t, t);
        fmpq_poly_set_fmpq(f, t);
        fmpq_poly_set_coeff_si(f, 1, 1);
        fmpq_poly_mul(num, num, f);
    }
    if (cplx)
    {
        fmpq_t u, v;                    /* (x - u)^2 + v^2 */
        fmpq_init(u);
        fmpq_init(v);
        fmpq_set_str(u, r[nr], 10);
        fmpq_set_str(v, r[nr + 1], 10);
        fmpq_poly_set_coeff_si(f, 2, 1);
        fmpq_mul_si(t, u, -2);
        fmpq_poly_set_coeff_fmpq(f, 1, t);
        fmpq_mul(u, u, u);
        fmpq_mul(v, v, v);
        fmpq_add(t, u, v);
        fmpq_poly_set_coeff_fmpq(f, 0, t);
        fmpq_poly_mul(num, num, f);
        fmpq_clear(u);
        fmpq_clear(v);
    }
    fmpq_set_str(t, den0, 10);
    fmpq_poly_set_fmpq(den, t);
    Tt = trapezoid_period(num, den, a, b);
    fmpq_poly_set_si(f, 7);
    fmpq_poly_set_coeff_si(f, 1, 1);
    fmpq_poly_mul(num, num, f);
    fmpq_poly_mul(den, den, f);
    fmpq_set_str(t, q, 10);
    res = vfy_curve_period_elliptic(T, &deg, num, den, t, 128);
    printf("t-certify-curve-period: synthetic, degree %ld%s on [%g, %g]:"
           " independent T = %.15f, trapezoid %.15f\n", (long) deg,
           cplx ? " (a complex pair)" : "", a, b,
           arf_get_d(arb_midref(T), ARF_RND_NEAR), Tt);
    TEST_ASSERT(res == 1 && fabs(arf_get_d(arb_midref(T), ARF_RND_NEAR)
                                 - Tt) <= 1e-11 * Tt
                && arb_rel_accuracy_bits(T) > 100, "synthetic period");
    fmpq_poly_clear(num);
    fmpq_poly_clear(den);
    fmpq_poly_clear(f);
    fmpq_clear(t);
    arb_clear(T);
}

/* The time (1) takes, from statement 4's state of r (gamma1 = q, gamma2
   > 0, gamma1dot > 0; on the circulating system statement 4's signs),
   for gamma1 to come back to q moving the same way; with drift not NULL
   instead *drift, the largest distance from the orbit over [0, 20] from
   that state with gamma1dot of sign sv (and 0 is returned). */
/* 1 while the motions checked turn back with 2D(U + h) odd in gamma2:
   gamma1 then passes q upwards on both halves, and only the crossing on
   statement 4's half closes a period. */
static int keep_half = 0;

static double return_time(const cert_run_struct * r, double T, int sv,
                          double * drift)
{
    orb_model_t m2;
    vfy_system_t sys;
    orb_err_t err;
    orb_curve_struct cv;
    fmpq * gq = _fmpq_vec_init(ORB_ORBIT_NCOEFFS(r->d));
    double * gc = malloc(sizeof(double) * ORB_ORBIT_NCOEFFS(r->d)), t;

    orb_model_init(m2);
    orb_model_set_point(m2, r->m, r->d, r->c->point);
    vfy_system_init(sys);
    TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_orbit_coeffs_at(gc, gq, &cv, r->d, r->c->point) == 0,
                "g at the point");
    if (drift != NULL)
    {
        TEST_ASSERT(r->c->curve_s2 == 1, "statement 4 chose gamma2 < 0");
        *drift = test_orbit_drift(sys, &cv, fmpq_get_d(r->c->curve_q),
                                  r->d->square, r->c->curve_s3, sv,
                                  fmpq_get_d(m2->value + ORB_P_F),
                                  fmpq_get_d(m2->value + ORB_P_H));
        TEST_ASSERT(*drift >= 0, "no motion from statement 4's state");
        t = 0;
    }
    else if (r->c->in.circulating || keep_half)
        t = test_orbit_return_time_signs(sys, &cv,
                                         fmpq_get_d(r->c->curve_q),
                                         r->d->square, r->c->curve_s2,
                                         r->c->curve_s3, r->c->curve_dir
                                         ? r->c->curve_dir : 1, keep_half,
                                         fmpq_get_d(m2->value + ORB_P_F),
                                         fmpq_get_d(m2->value + ORB_P_H), T);
    else
        t = test_orbit_return_time(sys, &cv, fmpq_get_d(r->c->curve_q),
                                   r->d->square,
                                   fmpq_get_d(m2->value + ORB_P_F),
                                   fmpq_get_d(m2->value + ORB_P_H), T);
    TEST_ASSERT(t > 0 || drift != NULL, "gamma1 does not come back");
    free(gc);
    _fmpq_vec_clear(gq, ORB_ORBIT_NCOEFFS(r->d));
    vfy_system_clear(sys);
    orb_model_clear(m2);
    return t;
}

/* Statement 5 of r proven, its T against the return time in (1); writes
   and rechecks the certificate when path is not NULL. */
static void against_ode(cert_run_struct * r, const char * path)
{
    const arb_struct * Tb = orb_cert_find_ball(r->c, 4, "T");
    double T, t;
    TEST_ASSERT(r->c->st[4].status == ORB_CERT_PROVEN && Tb != NULL,
                "statement 5: %s", r->c->st[4].reason);
    T = arf_get_d(arb_midref(Tb), ARF_RND_NEAR);
    t = return_time(r, T, 1, NULL);
    printf("t-certify-curve-period: T = %.16f (radius %.1e, %ld bits),"
           " return time of gamma1 in (1) %.16f, difference %.1e\n", T,
           mag_get_d(arb_radref(Tb)), (long) arb_rel_accuracy_bits(Tb), t,
           fabs(t - T));
    TEST_ASSERT(fabs(t - T) <= 1e-9, "the period disagrees: T = %.16g, (1)"
                " %.16g", T, t);
    TEST_ASSERT(fabs(t - T * (1 + 1e-6)) > 1e-9, "T moved by 1e-6 of itself"
                " still agrees: the comparison does not discriminate");
    if (path != NULL)
    {
        TEST_ASSERT(orb_cert_write(r->c, path) == 0, "write %s", path);
        TEST_ASSERT(vfy_recheck_file(path, stdout) == 0, "recheck");
        remove(path);
    }
}

/* A motion one way, a branch of the circulating system: all six
   statements proven; (1) from statement 4's state with gamma1dot of the
   certified sign keeps to the orbit, with the other sign it leaves it; T
   against the return time and the independent period (G of degree deg);
   the certificate goes through recheck. */
static void circulating(const char * fix, const char * ansatz,
                        const char * id, const char * set, slong deg,
                        const char * path)
{
    cert_run_struct r;
    double keep, rev;
    int k;
    test_certify_run_sys(&r, heavy, fix, ansatz, id, set, NULL, 1);
    for (k = 0; k < ORB_CERT_NSTMT; k++)
        TEST_ASSERT(r.c->st[k].status == ORB_CERT_PROVEN, "circulating %s:"
                    " statement %d: %s", set, k + 1, r.c->st[k].reason);
    TEST_ASSERT(r.c->curve_dir == 1 || r.c->curve_dir == -1, "no direction");
    return_time(&r, 1.0, r.c->curve_dir, &keep);
    return_time(&r, 1.0, -r.c->curve_dir, &rev);
    printf("t-certify-curve-period: circulating %s: gamma1dot %s 0 at"
           " gamma1 = %g; (1) over [0, 20] stays within %.1e of the orbit,"
           " reversed %.1e\n", set, r.c->curve_dir > 0 ? ">" : "<",
           fmpq_get_d(r.c->curve_q), keep, rev);
    TEST_ASSERT(keep <= 1e-12, "the certified direction leaves the orbit");
    TEST_ASSERT(rev >= 1e-4, "the reversed direction keeps to the orbit");
    against_ode(&r, path);
    TEST_ASSERT(independent(&r) == deg, "circulating: G not of degree %ld",
                (long) deg);
    test_cert_release(&r);
}

/* Statement 5 of the great circle at h, decided again as for a motion one
   way: proven when the motion turns where gamma2 = 0 (h = 2), not proven
   when it turns back at a root of 2D(U + h) (h = 1/4, b = 3/4). */
static void one_way_turns(const char * set, int turns_at_gamma2)
{
    cert_run_struct r;
    certify(&r, heavy, "A=1,B=1,C=17/10", "gamma3 = c0 + c1*gamma1",
            "fb1a962589a1d3a7", set, NULL);
    TEST_ASSERT(r.c->st[4].status == ORB_CERT_PROVEN, "statement 5: %s",
                r.c->st[4].reason);
    r.c->in.circulating = 1;
    r.c->curve_dir = 1;
    orb_cert_curve_period(r.c, r.d);
    printf("t-certify-curve-period: %s as a motion one way: %s\n", set,
           r.c->st[4].reason);
    TEST_ASSERT(turns_at_gamma2 ? r.c->st[4].status == ORB_CERT_PROVEN
                : r.c->st[4].status == ORB_CERT_NOTPROVEN
                  && strstr(r.c->st[4].reason, "the turning point b is not"
                            " shown to be a root of gamma2^2") != NULL,
                "a motion one way turning at %s", turns_at_gamma2
                ? "gamma2 = 0" : "a root of 2D(U + h)");
    test_cert_release(&r);
}

/* Statement 5 of (model, fix, ansatz, id, set, perturb) not proven, with
   a reason containing why. */
static void refused(const char * model, const char * fix,
                    const char * ansatz, const char * id, const char * set,
                    const char * perturb, const char * why)
{
    cert_run_struct r;
    certify(&r, model, fix, ansatz, id, set, perturb);
    TEST_ASSERT(r.c->st[4].status == ORB_CERT_NOTPROVEN
                && strstr(r.c->st[4].reason, why) != NULL, "statement 5:"
                " %s (expected not proven: ...%s...)",
                r.c->st[4].reason, why);
    printf("t-certify-curve-period:   %s\n", r.c->st[4].reason);
    test_cert_release(&r);
}

int main(void)
{
    cert_run_struct r, o;
    char path[64], fix[256];
    int k;
    snprintf(path, sizeof(path), "/tmp/t-certify-curve-period-%ld.json",
             (long) getpid());

    /* the great circle through the same ansatz, G cubic */
    certify(&r, heavy, "A=1,B=1,C=17/10", "gamma3 = c0 + c1*gamma1",
            "fb1a962589a1d3a7", "s1=1/3,s2=0,k3=1/7,h=2", NULL);
    against_ode(&r, path);
    TEST_ASSERT(independent(&r) == 3, "the great circle: G not cubic");
    moved_T_fails(&r, path);
    test_cert_release(&r);

    /* the Bobylev-Steklov orbit gamma3^2 = a1 gamma1 (a0 = 0): one
       turning point is gamma3 = 0, where the motion passes from gamma3 >
       0 to gamma3 < 0, the other gamma2 = 0 */
    certify(&r, heavy, "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0",
            "gamma3^2 = a0 + a1*gamma1", "c09f51a529d7fb2b", "s1=1,a1=-1/2",
            NULL);
    against_ode(&r, path);
    TEST_ASSERT(arb_contains_zero(orb_cert_find_ball(r.c, 4, "b, the turning"
                                                  " point above statement"
                                                  " 4's gamma1")),
                "Bobylev-Steklov: the upper turning point is not gamma3 = 0"
                " (gamma1 = 0)");
    TEST_ASSERT(independent(&r) == 3, "Bobylev-Steklov: G not cubic");
    test_cert_release(&r);

    /* Bobylev-Steklov with a0 != 0, one way round: P > 0 on the whole
       orbit (it keeps to one sheet), and P = 0 inside it (it passes to
       the other sheet there) */
    circulating(bs_fix, "gamma3^2 = a0 + a1*gamma1", "adca71928888333b",
                "f=1,a0=1/2,a1=1/4", 3, path);
    circulating(bs_fix, "gamma3^2 = a0 + a1*gamma1", "adca71928888333b",
                "f=1,a0=1/4,a1=-1/2", 3, path);
    /* Lagrange's regular precession (the circle's S form, A = B = 1, C =
       17/10, s1 = s2 = k1 = k2 = 0), both directions: G quadratic */
    circulating("A=1,B=1,C=17/10,s1=0,s2=0,k1=0,k2=0", "gamma3 = c",
                "56b2e3d880d27690", "k3=1/2,f=1,c=1/3,r0=1", 2, path);
    circulating("A=1,B=1,C=17/10,s1=0,s2=0,k1=0,k2=0", "gamma3 = c",
                "56b2e3d880d27690", "k3=1/2,f=1,c=1/3,r0=-1", 2, path);
    /* the a0 = 0 members in the circulating system: both ways */
    test_certify_run_sys(&r, heavy, "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,"
                         "s3=0", "gamma3^2 = a0 + a1*gamma1",
                         "7d45656c8f902a06", "s1=1,a1=-1/2", NULL, 1);
    for (k = 0; k < ORB_CERT_NSTMT; k++)
        TEST_ASSERT(r.c->st[k].status == ORB_CERT_PROVEN, "a0 = 0 in the"
                    " circulating system: statement %d: %s", k + 1,
                    r.c->st[k].reason);
    TEST_ASSERT(r.c->curve_dir == 0 && strstr(r.c->st[3].reason, "both"
                " directions") != NULL, "a0 = 0: %s", r.c->st[3].reason);
    printf("t-certify-curve-period: a0 = 0 in the circulating system: T ="
           " %.16f, both directions\n", arf_get_d(arb_midref(
               orb_cert_find_ball(r.c, 4, "T")), ARF_RND_NEAR));
    test_cert_release(&r);
    one_way_turns("s1=1/3,s2=0,k3=1/7,h=2", 1);
    one_way_turns("s1=1/3,s2=0,k3=1/7,h=1/4", 0);

    /* the plane of the heavy gyrostat, G quadratic */
    certify(&r, heavy, "A=1,B=1,C=1", "gamma3 = c0 + c1*gamma1",
            "8754135cb9cd5298", "s3=-1/2,k3=1/3,c0=1/4,c1=1/5", NULL);
    TEST_ASSERT(independent(&r) == 2, "the plane: G not quadratic");
    moved_T_fails(&r, path);
    test_cert_release(&r);

    /* G quartic: the quadrature against the elliptic period (the
       certificate keeps a pointer to its inputs: fix outlives it) */
    snprintf(fix, sizeof(fix), "%s,k1=4030/21429", fluid_fix);
    certify(&r, NULL, fix, "gamma3 = c0 + c1*gamma1", "419b61e3a6a6a648",
            "s1=458528797/2642581422,h=2", NULL);
    certify(&o, NULL, "A=1,B=1,C=17/10", "gamma3 = 1/3", "4bcc03c18ef06ea0",
            "K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,J23=0,J33=1/3,"
            "f=1/2,h=2", NULL);
    TEST_ASSERT(r.c->st[4].status == ORB_CERT_PROVEN
                && o.c->st[4].status == ORB_CERT_PROVEN, "quartic: %s; %s",
                r.c->st[4].reason, o.c->st[4].reason);
    {
        const arb_struct * a = orb_cert_find_ball(r.c, 4, "T"),
                         * b = orb_cert_find_ball(o.c, 4, "T");
        char * sa = arb_get_str(a, 35, 0), * sb = arb_get_str(b, 35, 0);
        printf("t-certify-curve-period: quartic: quadrature T = %s, elliptic"
               " T = %s\n", sa, sb);
        TEST_ASSERT(arb_overlaps(a, b), "the two periods differ");
        flint_free(sa);
        flint_free(sb);
    }
    TEST_ASSERT(independent(&r) == 4, "the fluid plane: G not quartic");
    moved_T_fails(&r, path);
    test_cert_release(&r);
    test_cert_release(&o);

    /* every case of the independent period on known polynomials */
    {
        const char * r2[] = { "-1/3", "1/2" }, * r3[] = { "-1", "1/5", "2" },
            * r4[] = { "-2", "-1/2", "1/3", "3/2" },
            * r22[] = { "-1/2", "1/3", "1/5", "3/4" };
        synthetic("-5/2", "3", 2, r2, 0, "0", -1.0 / 3, 0.5);
        synthetic("3/7", "2", 3, r3, 0, "0", -1, 0.2);
        synthetic("-3/7", "2", 3, r3, 0, "1", 0.2, 2);
        synthetic("-2", "5", 4, r4, 0, "-1", -2, -0.5);
        synthetic("2", "5", 4, r4, 0, "0", -0.5, 1.0 / 3);
        synthetic("-2", "5", 4, r4, 0, "1", 1.0 / 3, 1.5);
        synthetic("-2", "5", 2, r22, 1, "0", -0.5, 1.0 / 3);
    }
    /* not the elliptic case: 0, recheck falls back on the quadrature */
    {
        fmpq_poly_t n, e;
        fmpq_t q;
        arb_t T;
        slong deg;
        fmpq_poly_init(n);
        fmpq_poly_init(e);
        fmpq_init(q);
        arb_init(T);
        fmpq_poly_set_str(n, "3  1 0 -1");          /* 1 - x^2 */
        fmpq_poly_set_str(e, "2  3 1");             /* 3 + x */
        TEST_ASSERT(vfy_curve_period_elliptic(T, &deg, n, e, q, 64) == 0,
                    "a denominator with a root taken for a constant");
        fmpq_poly_set_str(e, "1  2");
        TEST_ASSERT(vfy_curve_period_elliptic(T, &deg, n, e, q, 64) == 1
                    && deg == 2, "1 - x^2 over 2");
        fmpq_poly_set_str(n, "7  1 0 0 0 0 0 -1");  /* 1 - x^6 */
        TEST_ASSERT(vfy_curve_period_elliptic(T, &deg, n, e, q, 64) == 0
                    && deg == 6, "degree 6 taken for an elliptic case");
        fmpq_poly_set_str(n, "5  -4 0 3 0 1");      /* (x^2 + 4)(x^2 - 1) */
        fmpq_poly_neg(n, n);
        TEST_ASSERT(vfy_curve_period_elliptic(T, &deg, n, e, q, 64) == 1,
                    "(1 - x^2)(x^2 + 4) over 2");
        fmpq_poly_set_str(n, "4  0 1 0 -1");        /* x (1 - x^2) */
        fmpq_poly_mul(n, n, n);
        TEST_ASSERT(vfy_curve_period_elliptic(T, &deg, n, e, q, 64) == 0,
                    "a repeated root taken for an elliptic case");
        fmpq_set_si(q, 1, 2);
        fmpq_poly_set_str(n, "4  0 -1 0 1");        /* x^3 - x, < 0 at 1/2 */
        TEST_ASSERT(vfy_curve_period_elliptic(T, &deg, n, e, q, 64) == -1,
                    "G(q) < 0 not refused");
        fmpq_poly_clear(n);
        fmpq_poly_clear(e);
        fmpq_clear(q);
        arb_clear(T);
    }

    /* 2D(U + h) odd in gamma2 (s2 != 0): G+ on gamma2 > 0, G- on gamma2 <
       0, the motion round the great circle; T against (1) */
    certify(&r, heavy, "A=1,B=1,C=17/10", "gamma3 = c0 + c1*gamma1",
            "fb1a962589a1d3a7", "s1=1/3,s2=1/5,k3=1/7,h=2", NULL);
    TEST_ASSERT(strstr(r.c->st[4].reason, "G+ on gamma2 > 0") != NULL,
                "odd in gamma2: %s", r.c->st[4].reason);
    against_ode(&r, path);
    test_cert_release(&r);

    /* at h = 1/4 and h = 0 the motion turns back where 2D(U + h) = 0,
       the arc passing gamma2 = 0 (h = 1/4) or not; T against (1) */
    keep_half = 1;
    for (k = 0; k < 2; k++)
    {
        certify(&r, heavy, "A=1,B=1,C=17/10", "gamma3 = c0 + c1*gamma1",
                "fb1a962589a1d3a7", k ? "s1=1/3,s2=1/5,k3=1/7,h=0"
                : "s1=1/3,s2=1/5,k3=1/7,h=1/4", NULL);
        TEST_ASSERT(strstr(r.c->st[4].reason, "turns back at the nearest")
                    != NULL, "turning back: %s", r.c->st[4].reason);
        against_ode(&r, path);
        test_cert_release(&r);
    }
    keep_half = 0;
    refused(heavy, "A=1,B=1,C=1", "gamma3 = c0 + c1*gamma1",
            "8754135cb9cd5298", "s3=-1/2,k3=1/3,c0=1/4,c1=1/5",
            "k3=1/1000", "no real motion (statement 4)");
    printf("t-certify-curve-period: all checks pass\n");
    return 0;
}
