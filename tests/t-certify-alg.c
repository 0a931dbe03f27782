/*
    t-certify-alg.c: certificates at a real algebraic point
    (src/certify_alg*.c), on the degree-1 fluid ansatz gamma3 = c0 +
    c1*gamma1 with A = 1, B = 5/4, C = 17/10.
    - The branch b8218aa7a6b93415 (c1^2 = 5/9, c0^2 = 175/243: no rational
      point) at c0 = ~-0.85, c1 = ~0.75: all six statements proven; the
      balls of c0 and c1 against -sqrt(175/243) and sqrt(5/9) computed
      directly; the period T against the time (1), integrated at the point
      rounded to 2^-150, takes for gamma1 to come back (within 1e-9), T
      moved by 1e-6 of itself failing that; the certificate goes through
      recheck, and with the stated ball of c1 moved it does not; the
      exact test of a value 0 there (c1^2 - 5/9, 2187 c0^2 c1^2 - 875 are
      0; c1 - 3/4, c0^2 - 1/2 are not).
    - The same branch at c0 = ~0.85: the other root, c0 > 0.
    - The branch 7bccf46000cfd9bf (c0^2 c1^2 - 289/180 c0^2 + 49/36 c1^2 =
      0), which has the rational point c1 = 17/30, c0 = 7/12: certified
      there exactly and as the algebraic point c0 = ~0.58, the statuses
      equal and the periods' balls overlapping; there the relation in c0
      splits, and c0 - 7/12 is shown 0 by its common factor with it
      (orb_cert_alg_zero_gcd), c0 + 7/12 and c0 - 1/2 are not.
    - The branch d330383480936b04 (c1^2 = 50/153), where K23 != 0 makes
      2D(U + h) odd in gamma2: at K23 = 1/7 all six statements proven, T
      (both halves of the orbit, G+ and G-) against the return time in
      (1); with K23 = 0, which its condition K23 != 0 forbids, statement 3
      disproven by the exact reduction.
    - The heavy gyrostat with the same A, B, C, branch 2d59c8d1fa68538b
      (c0 a root of c0^4 - 2540/63 c0^2 + 625/81, c1 of a quadratic over
      Q(c0)): all six proven at s1 = 1/3, T against the return time in
      (1), and equal to the T of the mirror image s1 = -1/3, c1 -> -c1
      (gamma1 -> -gamma1).
    - orb_cert_alg_degenerate: on d330383480936b04 at K23 = 0 (its
      condition K23 != 0 fails) and on 5f8fd444027ac3a6 at a root where a
      condition divides its quartic in c0 over Q(c1), not at K23 = 1/7;
      orb_classify_tri_real: on 5f8fd444027ac3a6 all 16 real solutions
      of its relations (in c1, c0 alone) excluded, on b8218aa7a6b93415
      not.
    - gamma3^2 = a0 + a1*gamma1 on the same fluid model, branch
      4826102716aee3e7 (a1^2 = 53125/81648, a0 = 125/108): all six proven
      at a1 = ~0.81, the ball of a1 against sqrt(53125/81648), T against
      the return time in (1) (gamma3 = +-sqrt(a0 + a1 gamma1)), recheck.
    - Refusals: ~VALUE for a free unknown, a value halfway between two
      roots (no root proven nearest), ~VALUE on a branch without
      triangular relations.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "branch_find.h"
#include "certify.h"
#include "classify.h"
#include "recheck.h"
#include "testutil.h"
#include "testorbit.h"

static const char * fix = "A=1,B=5/4,C=17/10";
static const char * ansatz = "gamma3 = c0 + c1*gamma1";

typedef struct
{
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b;
}
found_struct;

static const char * model = NULL;

static void find(found_struct * f, const char * id)
{
    TEST_ASSERT(orb_branch_find(f->m, f->d, f->res, &f->b, model, fix,
                                ansatz, id, "t") == 0, "branch %s", id);
}

static void release(found_struct * f)
{
    orb_solve_result_clear(f->res);
    orb_derived_clear(f->d);
    orb_model_clear(f->m);
}

/* Certifies f's branch at set (30 digits) into c; returns the status of
   orb_cert_point_from_inputs (1: refused). */
static int certify(orb_cert_t c, found_struct * f, const char * set)
{
    orb_cert_init(c);
    c->in.branch = f->b->id;
    c->in.model = model;
    c->in.fix = fix;
    c->in.ansatz = ansatz;
    c->in.set = set;
    c->in.digits = 30;
    if (orb_cert_point_from_inputs(c, f->b, f->d, "t"))
        return 1;
    orb_certify(c, f->m, f->d, f->b);
    return 0;
}

/* orb_cert_alg_degenerate at the values of set (as for certify). */
static int degenerate_at(found_struct * f, const char * set)
{
    const orb_derived_struct * d = f->d;
    orb_cert_t c;
    slong n = f->d->sys->nvars + 1;
    fmpq * vals = _fmpq_vec_init(n);
    int * given = calloc(n, sizeof(int)), r;
    orb_cert_init(c);
    TEST_ASSERT(orb_cert_values(c, vals, given, set, f->d->sys, f->b, "t")
                == 0, "the values %s", set);
    r = orb_cert_alg_degenerate(NULL, 0, vals, f->b, d, 0);
    orb_cert_clear(c);
    _fmpq_vec_clear(vals, n);
    free(given);
    return r;
}

static void all_proven(const orb_cert_t c, const char * what)
{
    int k;
    for (k = 0; k < ORB_CERT_NSTMT; k++)
        TEST_ASSERT(c->st[k].status == ORB_CERT_PROVEN, "%s: statement %d:"
                    " %s", what, k + 1, c->st[k].reason);
}

/* The return time of gamma1 in (1) from statement 4's state, at the
   point of c rounded to its balls' midpoints. */
static double return_time(const orb_cert_t c, found_struct * f, double T)
{
    slong nu = c->nvars, i;
    fmpq * pt = _fmpq_vec_init(nu);
    fmpq * gq = _fmpq_vec_init(ORB_ORBIT_NCOEFFS(f->d));
    double * gc = malloc(sizeof(double) * ORB_ORBIT_NCOEFFS(f->d)), t;
    orb_model_t m2;
    vfy_system_t sys;
    orb_err_t err;
    orb_curve_struct cv;
    for (i = 0; i < nu; i++)
        arf_get_fmpq(pt + i, arb_midref(c->alg->x + i));
    orb_model_init(m2);
    orb_model_set_point(m2, f->m, f->d, pt);
    vfy_system_init(sys);
    TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_orbit_coeffs_at(gc, gq, &cv, f->d, pt) == 0, "g");
    t = test_orbit_return_time_signs(sys, &cv, fmpq_get_d(c->curve_q),
                                     f->d->square, c->curve_s2,
                                     c->curve_s3, 1, 0,
                                     fmpq_get_d(m2->value + ORB_P_F),
                                     fmpq_get_d(m2->value + ORB_P_H), T);
    vfy_system_clear(sys);
    orb_model_clear(m2);
    free(gc);
    _fmpq_vec_clear(gq, ORB_ORBIT_NCOEFFS(f->d));
    _fmpq_vec_clear(pt, nu);
    return t;
}

/* The ball named "the point: NAME" of statement 2 contains s sqrt(q). */
static void point_is(const orb_cert_t c, const char * name, int s,
                     const char * q)
{
    char key[64];
    const arb_struct * x;
    arb_t v;
    fmpq_t r;
    snprintf(key, sizeof(key), "the point: %s", name);
    x = orb_cert_find_ball(c, 1, key);
    TEST_ASSERT(x != NULL, "no ball %s", key);
    arb_init(v);
    fmpq_init(r);
    fmpq_set_str(r, q, 10);
    arb_set_fmpq(v, r, 400);
    arb_sqrt(v, v, 400);
    if (s < 0)
        arb_neg(v, v);
    TEST_ASSERT(arb_overlaps(v, x) && arb_rel_accuracy_bits(x) > 100,
                "%s is not %ssqrt(%s)", name, s < 0 ? "-" : "", q);
    arb_clear(v);
    fmpq_clear(r);
}

/* Writes c to path, rechecks it, then moves the stated ball of c1 and
   rechecks again: that must fail. */
static void recheck_and_tamper(const orb_cert_t c, const char * path)
{
    FILE * fp;
    char * text, * at;
    long n;
    TEST_ASSERT(orb_cert_write(c, path) == 0, "write %s", path);
    TEST_ASSERT(vfy_recheck_file(path, stdout) == 0, "recheck");
    fp = fopen(path, "r");
    fseek(fp, 0, SEEK_END);
    n = ftell(fp);
    rewind(fp);
    text = malloc(n + 1);
    TEST_ASSERT(fread(text, 1, n, fp) == (size_t) n, "read");
    text[n] = '\0';
    fclose(fp);
    at = strstr(text, "\"the point: c1\", \"exact\": null, \"mid\": \"0.7");
    TEST_ASSERT(at != NULL, "the ball of c1 in the certificate");
    at[strlen("\"the point: c1\", \"exact\": null, \"mid\": \"0.7")] = '6';
    fp = fopen(path, "w");
    fputs(text, fp);
    fclose(fp);
    free(text);
    TEST_ASSERT(vfy_recheck_file(path, stdout) != 0, "a moved ball of c1"
                " passed recheck");
    remove(path);
}

int main(void)
{
    found_struct f;
    orb_cert_t c, e;
    const arb_struct * T1, * T2;
    double T, t;
    const char * set = "K13=-1/3,K22=1/2,K33=-1/4,J13=1/7,J33=1/2,h=1,";
    char buf[256];

    find(&f, "b8218aa7a6b93415");
    {
        /* its four real points (c0, c1) are not excluded */
        char why[600];
        TEST_ASSERT(orb_classify_tri_real(why, sizeof(why), f.b, f.d) < 0,
                    "b821: %s", why);
    }
    snprintf(buf, sizeof(buf), "%sc0=~-0.85,c1=~0.75", set);
    TEST_ASSERT(certify(c, &f, buf) == 0, "refused: %s", buf);
    all_proven(c, buf);
    point_is(c, "c1", 1, "5/9");
    point_is(c, "c0", -1, "175/243");
    T1 = orb_cert_find_ball(c, 4, "T");
    T = arf_get_d(arb_midref(T1), ARF_RND_NEAR);
    t = return_time(c, &f, T);
    printf("t-certify-alg: c1^2 = 5/9, c0^2 = 175/243: T = %.16f (%ld"
           " bits), return time of gamma1 in (1) %.16f, difference %.1e,"
           " %.1f ms\n", T, (long) arb_rel_accuracy_bits(T1), t,
           fabs(t - T), c->ms);
    TEST_ASSERT(fabs(t - T) <= 1e-9, "the period disagrees with (1)");
    TEST_ASSERT(fabs(t - T * (1 + 1e-6)) > 1e-9, "the comparison does not"
                " discriminate");
    recheck_and_tamper(c, "t-certify-alg.json");
    {
        /* the exact test of a value 0 at the point */
        const char * zero[3] = { "c1^2 - 5/9", "(c0^2 - 175/243)*K13 + "
                                 "c1^4 - 25/81", "2187*c0^2*c1^2 - 875" };
        const char * nonzero[3] = { "c1 - 3/4", "c0 + c1", "c0^2 - 1/2" };
        fmpq_mpoly_t p;
        int k;
        fmpq_mpoly_init(p, f.d->sys->ctx);
        for (k = 0; k < 3; k++)
        {
            fmpq_mpoly_set_str_pretty(p, zero[k], (const char **)
                                      f.d->sys->names, f.d->sys->ctx);
            TEST_ASSERT(orb_cert_alg_zero(c->alg, p, f.d->sys->ctx),
                        "%s is 0 at the point", zero[k]);
            fmpq_mpoly_set_str_pretty(p, nonzero[k], (const char **)
                                      f.d->sys->names, f.d->sys->ctx);
            TEST_ASSERT(!orb_cert_alg_zero(c->alg, p, f.d->sys->ctx),
                        "%s is not 0 at the point", nonzero[k]);
        }
        fmpq_mpoly_clear(p, f.d->sys->ctx);
    }
    orb_cert_clear(c);

    snprintf(buf, sizeof(buf), "%sc0=~0.85,c1=~0.75", set);
    TEST_ASSERT(certify(c, &f, buf) == 0, "refused: %s", buf);
    point_is(c, "c0", 1, "175/243");
    TEST_ASSERT(c->st[1].status == ORB_CERT_PROVEN, "statement 2");
    orb_cert_clear(c);

    /* refusals */
    snprintf(buf, sizeof(buf), "K13=~-0.33,K22=1/2,K33=-1/4,J13=1/7,"
             "J33=1/2,h=1,c0=~0.85,c1=~0.75");
    TEST_ASSERT(certify(c, &f, buf) == 1, "~ for a free unknown taken");
    orb_cert_clear(c);
    snprintf(buf, sizeof(buf), "%sc0=~0.85,c1=~0", set);
    TEST_ASSERT(certify(c, &f, buf) == 1, "c1 = ~0 lies halfway between"
                " +-sqrt(5/9), yet a root was taken");
    orb_cert_clear(c);
    release(&f);

    find(&f, "7bccf46000cfd9bf");
    snprintf(buf, sizeof(buf), "s1=1/3,s3=1/5,K11=1/7,K22=-1/2,K33=1/4,"
             "J33=1/3,c0=7/12,c1=17/30");
    TEST_ASSERT(certify(e, &f, buf) == 0 && e->alg == NULL, "exact point");
    all_proven(e, buf);
    snprintf(buf, sizeof(buf), "s1=1/3,s3=1/5,K11=1/7,K22=-1/2,K33=1/4,"
             "J33=1/3,c0=~0.58,c1=17/30");
    TEST_ASSERT(certify(c, &f, buf) == 0 && c->alg != NULL, "alg point");
    all_proven(c, buf);
    T1 = orb_cert_find_ball(e, 4, "T");
    T2 = orb_cert_find_ball(c, 4, "T");
    {
        char * s1 = arb_get_str(T1, 25, 0), * s2 = arb_get_str(T2, 25, 0);
        printf("t-certify-alg: c1 = 17/30, c0 = 7/12 exact: T = %s; as an"
               " algebraic point: T = %s\n", s1, s2);
        flint_free(s1);
        flint_free(s2);
    }
    TEST_ASSERT(arb_overlaps(T1, T2), "the two periods differ");
    {
        /* at c1 = 17/30 the relation in c0 splits: c0 - 7/12 does not
           reduce to 0 but shares its factor, whose cofactor c0 + 7/12 is
           nonzero at c0 = 7/12; c0 + 7/12 shares one too, yet its
           cofactor vanishes there, and c0 - 1/2 shares none */
        const char * q[3] = { "c0 - 7/12", "c0 + 7/12", "c0 - 1/2" };
        fmpq_mpoly_t p;
        int k;
        fmpq_mpoly_init(p, f.d->sys->ctx);
        for (k = 0; k < 3; k++)
        {
            fmpq_mpoly_set_str_pretty(p, q[k], (const char **)
                                      f.d->sys->names, f.d->sys->ctx);
            TEST_ASSERT(!orb_cert_alg_zero(c->alg, p, f.d->sys->ctx),
                        "%s reduces to 0", q[k]);
            TEST_ASSERT(orb_cert_alg_zero_gcd(c->alg, p, f.d->sys->ctx)
                        == (k == 0), "%s: the gcd test", q[k]);
        }
        fmpq_mpoly_clear(p, f.d->sys->ctx);
    }
    orb_cert_clear(c);
    orb_cert_clear(e);
    {
        /* ~VALUE on a branch without triangular relations */
        found_struct g;
        TEST_ASSERT(orb_branch_find(g.m, g.d, g.res, &g.b, NULL, fix,
                                    ansatz, "63cb3ef63b138af0", "t") == 0,
                    "branch 63cb3ef63b138af0");
        release(&f);
        f = g;
    }
    {
        const char * pt[2] = { "s1=1/4,s2=1/2,k3=-3/16,K13=3/32,K23=7/8,"
                               "K33=1/4,J11=9/16,J12=-7/8,J22=-1/4,"
                               "J33=-5/8,f=-1/16,h=4",
                               "s1=1/4,s2=~0.5,k3=-3/16,K13=3/32,K23=7/8,"
                               "K33=1/4,J11=9/16,J12=-7/8,J22=-1/4,"
                               "J33=-5/8,f=-1/16,h=4" };
        int k;
        for (k = 0; k < 2; k++)
        {
            orb_cert_init(c);
            c->in.set = pt[k];
            c->in.digits = 30;
            TEST_ASSERT(orb_cert_point_from_inputs(c, f.b, f.d, "t") == k,
                        "%s: %s", pt[k], k ? "~ without triangular"
                        " relations taken" : "refused");
            orb_cert_clear(c);
        }
    }
    release(&f);

    find(&f, "d330383480936b04");
    TEST_ASSERT(certify(c, &f, "k3=1/3,K11=1/5,K23=1/7,K33=1/4,J13=1/3,"
                        "J33=-1/2,f=1/2,h=2,c1=~0.57") == 0, "d330");
    all_proven(c, "c1^2 = 50/153, K23 = 1/7");
    T1 = orb_cert_find_ball(c, 4, "T");
    T = arf_get_d(arb_midref(T1), ARF_RND_NEAR);
    t = return_time(c, &f, T);
    printf("t-certify-alg: c1^2 = 50/153, 2D(U + h) odd in gamma2: T ="
           " %.16f, return time of gamma1 in (1) %.16f, difference %.1e\n",
           T, t, fabs(t - T));
    TEST_ASSERT(fabs(t - T) <= 1e-9, "the period disagrees with (1)");
    orb_cert_clear(c);
    TEST_ASSERT(certify(c, &f, "k3=1/3,K11=1/5,K23=0,K33=1/4,J13=1/3,"
                        "J33=-1/2,f=1/2,h=2,c1=~0.57") == 0, "d330");
    printf("t-certify-alg: K23 = 0 on the branch with K23 != 0: statement"
           " 3 %s\n", orb_cert_status_names[c->st[2].status]);
    TEST_ASSERT(c->st[2].status == ORB_CERT_DISPROVEN
                && strstr(c->st[2].reason, "K23") != NULL, "statement 3:"
                " %s", c->st[2].reason);
    orb_cert_clear(c);
    TEST_ASSERT(degenerate_at(&f, "k3=1/3,K11=1/5,K23=0,K33=1/4,J13=1/3,"
                              "J33=-1/2,f=1/2,h=2,c1=~0.57"), "K23 = 0 not"
                " found degenerate");
    TEST_ASSERT(!degenerate_at(&f, "k3=1/3,K11=1/5,K23=1/7,K33=1/4,J13=1/3,"
                               "J33=-1/2,f=1/2,h=2,c1=~0.57"), "K23 = 1/7"
                " found degenerate");
    release(&f);

    /* a point where a condition divides the quartic in c0 over Q(c1): the
       classification's samples there are not points of the branch */
    find(&f, "5f8fd444027ac3a6");
    TEST_ASSERT(degenerate_at(&f, "s3=3/8,K22=3/8,K33=-7/8,J11=5/16,"
                              "J33=-1/8,c0=~-0.4385196980129,"
                              "c1=~-0.4458190662284"), "5f8f: the point"
                " is not found degenerate");
    {
        /* and so are all 16 real points of its relations in c1, c0 */
        char why[600];
        int k = orb_classify_tri_real(why, sizeof(why), f.b, f.d);
        printf("t-certify-alg: 5f8fd444027ac3a6: %s\n", k < 0 ? "not"
               " decided" : why);
        TEST_ASSERT(k == ORB_CLASS_NONPHYSICAL
                    && strstr(why, "have 16 real solutions") != NULL,
                    "5f8f: every real point excluded not shown: %s", why);
    }
    release(&f);

    /* gamma3^2 = a0 + a1 gamma1 on the fluid model: a1^2 = 53125/81648 */
    ansatz = "gamma3^2 = a0 + a1*gamma1";
    find(&f, "4826102716aee3e7");
    snprintf(buf, sizeof(buf), "K11=-17/32,K33=3/4,J11=-11/16,J33=1/4,"
             "a1=~0.81");
    TEST_ASSERT(certify(c, &f, buf) == 0, "refused: %s", buf);
    all_proven(c, buf);
    point_is(c, "a1", 1, "53125/81648");
    T1 = orb_cert_find_ball(c, 4, "T");
    T = arf_get_d(arb_midref(T1), ARF_RND_NEAR);
    t = return_time(c, &f, T);
    printf("t-certify-alg: gamma3^2 = a0 + a1 gamma1, a1^2 = 53125/81648:"
           " T = %.16f, return time of gamma1 in (1) %.16f, difference"
           " %.1e, %.1f ms\n", T, t, fabs(t - T), c->ms);
    TEST_ASSERT(fabs(t - T) <= 1e-9, "the period disagrees with (1)");
    TEST_ASSERT(fabs(t - T * (1 + 1e-6)) > 1e-9, "the comparison does not"
                " discriminate");
    TEST_ASSERT(orb_cert_write(c, "t-certify-alg-sq.json") == 0, "write");
    TEST_ASSERT(vfy_recheck_file("t-certify-alg-sq.json", stdout) == 0,
                "recheck on gamma3^2 = P");
    remove("t-certify-alg-sq.json");
    orb_cert_clear(c);
    release(&f);
    ansatz = "gamma3 = c0 + c1*gamma1";

    /* the heavy gyrostat: c0 a root of a quartic, c1 of a quadratic over
       Q(c0); the mirror gamma1 -> -gamma1 takes (s1, c1) to (-s1, -c1) */
    model = "data/models/heavy-gyrostat.model";
    find(&f, "2d59c8d1fa68538b");
    TEST_ASSERT(certify(c, &f, "s1=1/3,k3=1/2,c0=~0.4385,c1=~0.4458") == 0,
                "2d59");
    all_proven(c, "heavy gyrostat, s1 = 1/3");
    TEST_ASSERT(certify(e, &f, "s1=-1/3,k3=1/2,c0=~0.4385,c1=~-0.4458")
                == 0, "2d59 mirrored");
    all_proven(e, "heavy gyrostat, s1 = -1/3");
    T1 = orb_cert_find_ball(c, 4, "T");
    T2 = orb_cert_find_ball(e, 4, "T");
    T = arf_get_d(arb_midref(T1), ARF_RND_NEAR);
    t = return_time(c, &f, T);
    printf("t-certify-alg: heavy gyrostat, c0^4 - 2540/63 c0^2 + 625/81 ="
           " 0 and c1 over Q(c0): T = %.16f, its mirror image's T overlaps:"
           " %d, return time in (1) %.16f, difference %.1e, %.1f ms\n", T,
           arb_overlaps(T1, T2), t, fabs(t - T), c->ms);
    TEST_ASSERT(arb_overlaps(T1, T2), "the mirror image has another period");
    TEST_ASSERT(fabs(t - T) <= 1e-9, "the period disagrees with (1)");
    orb_cert_clear(c);
    orb_cert_clear(e);
    release(&f);
    printf("t-certify-alg: all checks pass\n");
    return 0;
}
