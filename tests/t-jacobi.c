/*
    t-jacobi.c: tests of the Jacobi elliptic functions (src/jacobi.h).
    Each quantity is checked by a second route: the identities
    sn^2 + cn^2 = 1, dn^2 + m sn^2 = 1 and the addition theorems at random
    (u, m); known values (u = K, K/2, 0; m = 0; m near 1 against tanh and
    sech to second order in 1 - m); the value at every point of input
    balls; jets against cn dn etc., the second-order equations, the jets
    from the values by orb_jacobi_jet_ode, and a Taylor integration of
    sn' = cn dn, cn' = -sn dn, dn' = -m sn cn from u = 0 done here;
    K and K' against acb_elliptic_k and Legendre's relation; tiny u against
    u +- |u|^3; 320 bits of relative accuracy at 333 bits for |u| <= 1e4 K
    (and a few |u| up to 1e12), also next to the zeros of sn and cn, and
    overlap of the results at 100 and 333 bits; mpmath at 10 random points,
    40 digits (skipped if python3 with mpmath is missing).  The last line
    gives the time of one orb_jacobi_sncndn at 128 and 3333 bits.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <string.h>
#include <time.h>
#include <acb_elliptic.h>
#include "jacobi.h"
#include "testutil.h"

static long checks = 0;
#define CHECK(cond, ...) \
    do { checks++; TEST_ASSERT(cond, __VA_ARGS__); } while (0)

/* The ball as a string for failure messages (not freed: abort follows). */
static char * S(const arb_t x)
{
    return arb_get_str(x, 40, 0);
}

/* Sets x = k / 2^e exactly for a random k in [0, hi 2^e]. */
static void rand_dyadic(arb_t x, flint_rand_t st, double hi, slong e)
{
    fmpz_t k;
    fmpz_init(k);
    fmpz_set_ui(k, n_randint(st, (ulong) (hi * (double) (UWORD(1) << e))
                                 + 1));
    arb_set_fmpz(x, k);
    arb_mul_2exp_si(x, x, -e);
    fmpz_clear(k);
}

/* A random exact m in [0, hi] and u in [-U, U]. */
static void rand_um(arb_t u, arb_t m, flint_rand_t st, double U, double hi)
{
    rand_dyadic(m, st, hi, 40);
    rand_dyadic(u, st, U, 30);
    if (n_randint(st, 2))
        arb_neg(u, u);
}

/* Returns whether |x - y| <= tol (1 + |y|) for the midpoints. */
static int close_mid(const arb_t x, const arb_t y, double tol, slong prec)
{
    arb_t d, b, e;
    int r;
    arb_init(d);
    arb_init(b);
    arb_init(e);
    arb_get_mid_arb(d, x);
    arb_get_mid_arb(b, y);
    arb_sub(d, d, b, prec);
    arb_abs(d, d);                          /* |x - y| */
    arb_abs(b, b);
    arb_add_ui(b, b, 1, prec);
    arb_set_d(e, tol);
    arb_mul(b, b, e, prec);                 /* tol (1 + |y|) */
    r = arb_le(d, b);
    arb_clear(d);
    arb_clear(b);
    arb_clear(e);
    return r;
}

/* sn^2 + cn^2 = 1, dn^2 + m sn^2 = 1 and the addition theorems. */
static void test_identities(flint_rand_t st)
{
    arb_t u, v, w, m, s1, c1, d1, s2, c2, d2, s3, c3, d3, t, a, D;
    slong i, prec;

    arb_init(u); arb_init(v); arb_init(w); arb_init(m); arb_init(t);
    arb_init(s1); arb_init(c1); arb_init(d1); arb_init(s2); arb_init(c2);
    arb_init(d2); arb_init(s3); arb_init(c3); arb_init(d3); arb_init(a);
    arb_init(D);
    for (i = 0; i < 60; i++)
    {
        prec = 64 + n_randint(st, 200);
        rand_um(u, m, st, i < 30 ? 8.0 : 2000.0, i % 3 ? 0.999 : 1e-6);
        rand_dyadic(v, st, 8.0, 30);
        orb_jacobi_sncndn(s1, c1, d1, u, m, prec);
        arb_sqr(t, s1, prec);
        arb_addmul(t, c1, c1, prec);
        CHECK(arb_contains_si(t, 1), "sn^2 + cn^2 = %s at u = %s, m = %s",
              S(t), S(u), S(m));
        arb_sqr(t, s1, prec);
        arb_mul(t, t, m, prec);
        arb_addmul(t, d1, d1, prec);
        CHECK(arb_contains_si(t, 1), "dn^2 + m sn^2 = %s at u = %s, m = %s",
              S(t), S(u), S(m));
        orb_jacobi_sncndn(s2, c2, d2, v, m, prec);
        arb_add(w, u, v, prec);
        orb_jacobi_sncndn(s3, c3, d3, w, m, prec);
        /* D = 1 - m sn^2 u sn^2 v */
        arb_mul(D, s1, s2, prec);
        arb_sqr(D, D, prec);
        arb_mul(D, D, m, prec);
        arb_sub_si(D, D, 1, prec);
        arb_neg(D, D);
        arb_mul(a, s1, c2, prec);
        arb_mul(a, a, d2, prec);
        arb_mul(t, s2, c1, prec);
        arb_addmul(a, t, d1, prec);
        arb_div(a, a, D, prec);
        CHECK(arb_overlaps(a, s3), "sn(u+v) = %s, addition theorem %s at"
              " u = %s, v = %s, m = %s", S(s3), S(a), S(u), S(v), S(m));
        arb_mul(a, c1, c2, prec);
        arb_mul(t, s1, d1, prec);
        arb_mul(t, t, s2, prec);
        arb_submul(a, t, d2, prec);
        arb_div(a, a, D, prec);
        CHECK(arb_overlaps(a, c3), "cn(u+v) = %s, addition theorem %s at"
              " u = %s, v = %s, m = %s", S(c3), S(a), S(u), S(v), S(m));
        arb_mul(a, d1, d2, prec);
        arb_mul(t, s1, c1, prec);
        arb_mul(t, t, s2, prec);
        arb_mul(t, t, c2, prec);
        arb_submul(a, t, m, prec);
        arb_div(a, a, D, prec);
        CHECK(arb_overlaps(a, d3), "dn(u+v) = %s, addition theorem %s at"
              " u = %s, v = %s, m = %s", S(d3), S(a), S(u), S(v), S(m));
        /* aliasing: sn written over u, dn over m */
        arb_set(s3, u);
        arb_set(d3, m);
        orb_jacobi_sncndn(s3, c3, d3, s3, d3, prec);
        CHECK(arb_equal(s3, s1) && arb_equal(c3, c1) && arb_equal(d3, d1),
              "aliased call differs at u = %s, m = %s", S(u), S(m));
    }
    arb_clear(u); arb_clear(v); arb_clear(w); arb_clear(m); arb_clear(t);
    arb_clear(s1); arb_clear(c1); arb_clear(d1); arb_clear(s2);
    arb_clear(c2); arb_clear(d2); arb_clear(s3); arb_clear(c3);
    arb_clear(d3); arb_clear(a); arb_clear(D);
}

/* The balls for u in [u1, u2], m in [m1, m2] contain the values at the
   corners and the centre (m1 = 0, m2 a power of 2: m in [0, m2] exactly,
   the route of m touching 0). */
static void check_box(const arb_t u1, const arb_t u2, const arb_t m1,
                      const arb_t m2, slong prec)
{
    arb_t U, M, s, c, d, sp, cp, dp, up, mp, t;
    int i, j;

    arb_init(U); arb_init(M); arb_init(s); arb_init(c); arb_init(d);
    arb_init(sp); arb_init(cp); arb_init(dp); arb_init(up); arb_init(mp);
    arb_init(t);
    arb_set_interval_arf(U, arb_midref(u1), arb_midref(u2), prec);
    if (arb_is_zero(m1))
    {
        /* [0, m2] exactly: m2 is a power of 2 */
        arb_mul_2exp_si(M, m2, -1);
        mag_set_ui_2exp_si(arb_radref(M), 1,
                           arf_abs_bound_lt_2exp_si(arb_midref(M)) - 1);
        CHECK(arb_is_nonnegative(M) && arb_contains_si(M, 0), "M = %s",
              S(M));
    }
    else
        arb_set_interval_arf(M, arb_midref(m1), arb_midref(m2), prec);
    orb_jacobi_sncndn(s, c, d, U, M, prec);
    CHECK(arb_is_finite(s) && arb_is_finite(c) && arb_is_finite(d),
          "not finite for u in %s, m in %s", S(U), S(M));
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
        {
            arb_add(up, u1, u2, 2 * prec);
            arb_mul_2exp_si(up, up, -1);
            arb_set(up, i == 0 ? u1 : i == 1 ? u2 : up);
            arb_add(mp, m1, m2, 2 * prec);
            arb_mul_2exp_si(mp, mp, -1);
            arb_set(mp, j == 0 ? m1 : j == 1 ? m2 : mp);
            orb_jacobi_sncndn(sp, cp, dp, up, mp, prec);
            CHECK(arb_contains(s, sp) && arb_contains(c, cp)
                  && arb_contains(d, dp), "ball result sn %s, cn %s, dn %s"
                  " for u in %s, m in %s misses u = %s, m = %s: %s %s %s",
                  S(s), S(c), S(d), S(U), S(M), S(up), S(mp), S(sp), S(cp),
                  S(dp));
        }
    arb_sqr(t, s, prec);
    arb_addmul(t, c, c, prec);
    CHECK(arb_contains_si(t, 1), "ball sn^2 + cn^2 = %s", S(t));
    arb_clear(U); arb_clear(M); arb_clear(s); arb_clear(c); arb_clear(d);
    arb_clear(sp); arb_clear(cp); arb_clear(dp); arb_clear(up);
    arb_clear(mp); arb_clear(t);
}

/* Input balls of nonzero radius, m touching 0, tiny m, the domain. */
static void test_balls(flint_rand_t st)
{
    arb_t u1, u2, m1, m2, s, c, d, t;
    slong i, prec = 128;

    arb_init(u1); arb_init(u2); arb_init(m1); arb_init(m2); arb_init(s);
    arb_init(c); arb_init(d); arb_init(t);
    for (i = 0; i < 20; i++)
    {
        rand_um(u1, m1, st, i < 10 ? 6.0 : 3000.0, 0.99);
        rand_dyadic(u2, st, 1e-3, 40);
        arb_add(u2, u2, u1, prec);
        rand_dyadic(m2, st, i % 2 ? 1e-3 : 1e-12, 50);
        arb_add(m2, m2, m1, prec);
        if (i % 4 == 3)
        {
            arb_zero(m1);                   /* m touches 0 */
            arb_one(m2);
            arb_mul_2exp_si(m2, m2, -(slong) (3 + n_randint(st, 40)));
        }
        check_box(u1, u2, m1, m2, prec);
    }
    /* tiny m > 0 (theta route): |sn - sin u| <= m |u|, like dn ~ 1 */
    for (i = 0; i < 10; i++)
    {
        rand_dyadic(u1, st, 50.0, 30);
        arb_one(m1);
        arb_mul_2exp_si(m1, m1, -(slong) (30 + n_randint(st, 3000)));
        orb_jacobi_sncndn(s, c, d, u1, m1, prec);
        arb_sin_cos(u2, m2, u1, prec);
        arb_mul(t, m1, u1, prec);
        arb_add_error(u2, t);
        arb_add_error(m2, t);
        CHECK(arb_overlaps(s, u2) && arb_overlaps(c, m2), "tiny m: sn %s,"
              " cn %s vs sin, cos %s, %s at u = %s, m = %s", S(s), S(c),
              S(u2), S(m2), S(u1), S(m1));
        CHECK(arb_rel_accuracy_bits(s) > prec - 20, "tiny m: sn = %s at"
              " u = %s, m = %s", S(s), S(u1), S(m1));
    }
    /* outside 0 <= m < 1 or u not finite: indeterminate */
    arb_set_d(u1, 0.5);
    arb_one(m1);
    arb_mul_2exp_si(m1, m1, -40);
    arb_neg(m1, m1);
    orb_jacobi_sncndn(s, c, d, u1, m1, prec);
    CHECK(!arb_is_finite(s) && !arb_is_finite(c) && !arb_is_finite(d),
          "m < 0 gives %s", S(s));
    arb_one(m1);
    orb_jacobi_sncndn(s, c, d, u1, m1, prec);
    CHECK(!arb_is_finite(s), "m = 1 gives %s", S(s));
    arb_set_d(m1, 0.9);
    mag_set_d(arb_radref(m1), 0.2);
    orb_jacobi_sncndn(s, c, d, u1, m1, prec);
    CHECK(!arb_is_finite(s), "m = 0.9 +- 0.2 gives %s", S(s));
    arb_set_d(m1, 0.5);
    arb_pos_inf(u1);
    orb_jacobi_sncndn(s, c, d, u1, m1, prec);
    CHECK(!arb_is_finite(s), "u = inf gives %s", S(s));
    arb_clear(u1); arb_clear(u2); arb_clear(m1); arb_clear(m2);
    arb_clear(s); arb_clear(c); arb_clear(d); arb_clear(t);
}

/* K and its odd multiples, K/2, m = 0, u = 0. */
static void test_known(flint_rand_t st)
{
    arb_t u, m, K, s, c, d, t, kp;
    fmpz_t j;
    slong i, prec;

    arb_init(u); arb_init(m); arb_init(K); arb_init(s); arb_init(c);
    arb_init(d); arb_init(t); arb_init(kp);
    fmpz_init(j);
    for (i = 0; i < 30; i++)
    {
        prec = 64 + n_randint(st, 300);
        rand_dyadic(m, st, 0.999, 40);
        orb_jacobi_k(K, m, prec + 20);
        arb_sub_si(kp, m, 1, prec);
        arb_neg(kp, kp);
        arb_sqrt(kp, kp, prec);             /* k' = sqrt(1 - m) */
        orb_jacobi_sncndn(s, c, d, K, m, prec);
        CHECK(arb_contains_si(s, 1) && arb_contains_si(c, 0)
              && arb_overlaps(d, kp), "at u = K: sn %s, cn %s, dn %s (k' ="
              " %s), m = %s", S(s), S(c), S(d), S(kp), S(m));
        CHECK(mag_cmp_2exp_si(arb_radref(c), 12 - prec) < 0, "cn(K) = %s at"
              " %ld bits, m = %s", S(c), (long) prec, S(m));
        /* u = (4j + 1) K and (4j + 3) K */
        fmpz_set_ui(j, 4 * n_randint(st, 2500) + 1 + 2 * (i % 2));
        orb_jacobi_k(K, m, prec + 40);
        arb_mul_fmpz(u, K, j, prec + 40);
        orb_jacobi_sncndn(s, c, d, u, m, prec);
        CHECK(arb_contains_si(s, i % 2 ? -1 : 1) && arb_contains_si(c, 0)
              && arb_overlaps(d, kp), "at u = %s K: sn %s, cn %s, dn %s,"
              " m = %s", fmpz_get_str(NULL, 10, j), S(s), S(c), S(d), S(m));
        /* u = K/2: sn = 1/sqrt(1 + k'), cn = sqrt(k'/(1 + k')),
           dn = sqrt(k') */
        orb_jacobi_k(K, m, prec);
        arb_mul_2exp_si(u, K, -1);
        orb_jacobi_sncndn(s, c, d, u, m, prec);
        arb_add_ui(t, kp, 1, prec);
        arb_rsqrt(t, t, prec);
        CHECK(arb_overlaps(s, t), "sn(K/2) = %s, 1/sqrt(1 + k') = %s,"
              " m = %s", S(s), S(t), S(m));
        arb_add_ui(t, kp, 1, prec);
        arb_div(t, kp, t, prec);
        arb_sqrt(t, t, prec);
        CHECK(arb_overlaps(c, t), "cn(K/2) = %s, sqrt(k'/(1 + k')) = %s,"
              " m = %s", S(c), S(t), S(m));
        arb_sqrt(t, kp, prec);
        CHECK(arb_overlaps(d, t), "dn(K/2) = %s, sqrt(k') = %s, m = %s",
              S(d), S(t), S(m));
        /* u = 0 */
        arb_zero(u);
        orb_jacobi_sncndn(s, c, d, u, m, prec);
        CHECK(arb_is_zero(s) && arb_is_one(c) && arb_is_one(d),
              "at u = 0: %s %s %s, m = %s", S(s), S(c), S(d), S(m));
        /* m = 0 */
        rand_um(u, m, st, 1000.0, 0.0);
        orb_jacobi_sncndn(s, c, d, u, m, prec);
        arb_sin_cos(t, kp, u, prec);
        CHECK(arb_overlaps(s, t) && arb_overlaps(c, kp) && arb_is_one(d),
              "m = 0: %s %s %s against sin, cos %s %s at u = %s", S(s),
              S(c), S(d), S(t), S(kp), S(u));
    }
    arb_clear(u); arb_clear(m); arb_clear(K); arb_clear(s); arb_clear(c);
    arb_clear(d); arb_clear(t); arb_clear(kp);
    fmpz_clear(j);
}

/* Tiny u, 2^-3prec < |u| < 2^-prec/2: sn(u) = u +- |u|^3 to prec bits
   relative, the second jet coefficient -(1 + m) u/2 too. */
static void test_tiny(flint_rand_t st)
{
    arb_t u, m, t, r;
    arb_ptr s, c, d;
    slong i, prec;

    arb_init(u); arb_init(m); arb_init(t); arb_init(r);
    s = _arb_vec_init(3); c = _arb_vec_init(3); d = _arb_vec_init(3);
    for (i = 0; i < 20; i++)
    {
        prec = 64 + n_randint(st, 300);
        rand_um(u, m, st, 1.0, i % 2 ? 0.999 : 1e-3);
        arb_mul_2exp_si(u, u, -(slong) (prec / 2 + n_randint(st,
                                                              5 * prec / 2)));
        if (arb_is_zero(u) || arb_is_zero(m))
            continue;
        orb_jacobi_jet(s, c, d, u, m, 3, prec);
        arb_pow_ui(r, u, 3, prec);
        arb_set(t, u);
        arb_add_error(t, r);                /* u +- |u|^3 */
        CHECK(arb_overlaps(s, t) && arb_rel_accuracy_bits(s) >= prec - 8
              && arb_rel_accuracy_bits(s + 2) >= prec - 8, "tiny u = %s,"
              " m = %s: sn %s, coefficient 2 %s", S(u), S(m), S(s),
              S(s + 2));
    }
    arb_clear(u); arb_clear(m); arb_clear(t); arb_clear(r);
    _arb_vec_clear(s, 3); _arb_vec_clear(c, 3); _arb_vec_clear(d, 3);
}

/* m = 1 - m1, m1 = 1e-10: sn, cn, dn against tanh, sech, sech and their
   first-order terms in m1 (DLMF 22.10.ii); the remainder is below
   m1^2 cosh^4 u / 50 for the u here. */
static void test_near_one(void)
{
    static const double us[] = {0.25, 0.5, 1.0, 2.0, 3.0, 4.0, 6.0};
    arb_t u, m1, m, s, c, d, T, Sc, A, B, t, tol;
    slong i, prec = 128;

    arb_init(u); arb_init(m1); arb_init(m); arb_init(s); arb_init(c);
    arb_init(d); arb_init(T); arb_init(Sc); arb_init(A); arb_init(B);
    arb_init(t); arb_init(tol);
    arb_set_str(m1, "1e-10", prec);
    arb_sub_si(m, m1, 1, prec);
    arb_neg(m, m);
    for (i = 0; i < (slong) (sizeof(us) / sizeof(us[0])); i++)
    {
        arb_set_d(u, us[i]);
        orb_jacobi_sncndn(s, c, d, u, m, prec);
        arb_tanh(T, u, prec);
        arb_sech(Sc, u, prec);
        arb_sinh_cosh(A, B, u, prec);
        arb_mul(A, A, B, prec);             /* sinh cosh */
        arb_pow_ui(tol, B, 4, prec);
        arb_mul(tol, tol, m1, prec);
        arb_mul(tol, tol, m1, prec);
        arb_div_ui(tol, tol, 50, prec);
        arb_add(B, A, u, prec);
        arb_sub(A, A, u, prec);
        arb_mul_2exp_si(A, A, -2);
        arb_mul_2exp_si(B, B, -2);
        /* the zeroth order: |sn - tanh| <= m1/4 */
        arb_sub(t, s, T, prec);
        arb_abs(t, t);
        arb_submul_ui(t, m1, 1, prec);
        CHECK(arb_is_negative(t), "sn = %s too far from tanh = %s at u = %s",
              S(s), S(T), S(u));
        /* sn - tanh - m1 A sech^2 */
        arb_sqr(t, Sc, prec);
        arb_mul(t, t, A, prec);
        arb_mul(t, t, m1, prec);
        arb_add(t, t, T, prec);
        arb_sub(t, s, t, prec);
        arb_abs(t, t);
        CHECK(arb_le(t, tol), "sn = %s: second-order remainder %s > %s at"
              " u = %s", S(s), S(t), S(tol), S(u));
        /* cn - sech + m1 A tanh sech */
        arb_mul(t, A, T, prec);
        arb_mul(t, t, Sc, prec);
        arb_mul(t, t, m1, prec);
        arb_sub(t, Sc, t, prec);
        arb_sub(t, c, t, prec);
        arb_abs(t, t);
        CHECK(arb_le(t, tol), "cn = %s: second-order remainder %s > %s at"
              " u = %s", S(c), S(t), S(tol), S(u));
        /* dn - sech - m1 B tanh sech */
        arb_mul(t, B, T, prec);
        arb_mul(t, t, Sc, prec);
        arb_mul(t, t, m1, prec);
        arb_add(t, Sc, t, prec);
        arb_sub(t, d, t, prec);
        arb_abs(t, t);
        CHECK(arb_le(t, tol), "dn = %s: second-order remainder %s > %s at"
              " u = %s", S(d), S(t), S(tol), S(u));
    }
    arb_clear(u); arb_clear(m1); arb_clear(m); arb_clear(s); arb_clear(c);
    arb_clear(d); arb_clear(T); arb_clear(Sc); arb_clear(A); arb_clear(B);
    arb_clear(t); arb_clear(tol);
}

/* K, K' against acb_elliptic_k, and Legendre's relation
   E K' + E' K - K K' = pi/2 with acb_elliptic_e. */
static void test_k(flint_rand_t st)
{
    arb_t m, K, Kp, t, l;
    acb_t z, w, E, Ep;
    slong i, prec;

    arb_init(m); arb_init(K); arb_init(Kp); arb_init(t); arb_init(l);
    acb_init(z); acb_init(w); acb_init(E); acb_init(Ep);
    for (i = 0; i < 20; i++)
    {
        prec = 64 + n_randint(st, 400);
        rand_dyadic(m, st, 0.999999, 40);
        if (arb_is_zero(m))
            continue;
        orb_jacobi_k(K, m, prec);
        orb_jacobi_kp(Kp, m, prec);
        acb_set_arb(z, m);
        acb_elliptic_k(w, z, prec);
        acb_elliptic_e(E, z, prec);
        CHECK(arb_overlaps(K, acb_realref(w)) && arb_rel_accuracy_bits(K)
              > prec - 8, "K = %s, acb_elliptic_k = %s at m = %s", S(K),
              S(acb_realref(w)), S(m));
        acb_sub_si(z, z, 1, prec);
        acb_neg(z, z);
        acb_elliptic_k(w, z, prec);
        acb_elliptic_e(Ep, z, prec);
        CHECK(arb_overlaps(Kp, acb_realref(w)), "K' = %s, acb_elliptic_k"
              " = %s at m = %s", S(Kp), S(acb_realref(w)), S(m));
        arb_mul(l, acb_realref(E), Kp, prec);
        arb_addmul(l, acb_realref(Ep), K, prec);
        arb_submul(l, K, Kp, prec);
        arb_const_pi(t, prec);
        arb_mul_2exp_si(t, t, -1);
        CHECK(arb_overlaps(l, t), "Legendre: %s at m = %s", S(l), S(m));
    }
    arb_set_si(m, 1);
    orb_jacobi_k(K, m, 64);
    arb_zero(m);
    orb_jacobi_kp(Kp, m, 64);
    CHECK(!arb_is_finite(K) && !arb_is_finite(Kp), "K(1) = %s, K'(0) = %s",
          S(K), S(Kp));
    arb_clear(m); arb_clear(K); arb_clear(Kp); arb_clear(t); arb_clear(l);
    acb_clear(z); acb_clear(w); acb_clear(E); acb_clear(Ep);
}

/* Jets: value, first and second coefficients, the jets from the values. */
static void test_jets(flint_rand_t st)
{
    arb_ptr s, c, d, s2, c2, d2;
    arb_t u, m, t, r;
    slong i, k, len, prec = 128;

    s = _arb_vec_init(16); c = _arb_vec_init(16); d = _arb_vec_init(16);
    s2 = _arb_vec_init(16); c2 = _arb_vec_init(16); d2 = _arb_vec_init(16);
    arb_init(u); arb_init(m); arb_init(t); arb_init(r);
    for (i = 0; i < 40; i++)
    {
        len = 3 + n_randint(st, 14);
        rand_um(u, m, st, i < 20 ? 6.0 : 5000.0, i % 4 ? 0.999 : 0.0);
        orb_jacobi_jet(s, c, d, u, m, len, prec);
        orb_jacobi_sncndn(s2, c2, d2, u, m, prec);
        CHECK(arb_overlaps(s, s2) && arb_overlaps(c, c2)
              && arb_overlaps(d, d2), "jet values at u = %s, m = %s", S(u),
              S(m));
        arb_mul(t, c, d, prec);
        CHECK(arb_overlaps(s + 1, t), "sn' = %s, cn dn = %s at u = %s,"
              " m = %s", S(s + 1), S(t), S(u), S(m));
        arb_mul(t, s, d, prec);
        arb_neg(t, t);
        CHECK(arb_overlaps(c + 1, t), "cn' = %s, -sn dn = %s at u = %s,"
              " m = %s", S(c + 1), S(t), S(u), S(m));
        arb_mul(t, s, c, prec);
        arb_mul(t, t, m, prec);
        arb_neg(t, t);
        CHECK(arb_overlaps(d + 1, t), "dn' = %s, -m sn cn = %s at u = %s,"
              " m = %s", S(d + 1), S(t), S(u), S(m));
        /* sn'' = -(1 + m) sn + 2 m sn^3 */
        arb_sqr(t, s, prec);
        arb_mul(t, t, m, prec);
        arb_mul_2exp_si(t, t, 1);
        arb_sub_si(t, t, 1, prec);
        arb_sub(t, t, m, prec);
        arb_mul(t, t, s, prec);
        arb_mul_2exp_si(r, s + 2, 1);
        CHECK(arb_overlaps(r, t), "sn'' = %s, %s at u = %s, m = %s", S(r),
              S(t), S(u), S(m));
        /* cn'' = (2m - 1) cn - 2 m cn^3 */
        arb_sqr(t, c, prec);
        arb_mul(t, t, m, prec);
        arb_sub(t, m, t, prec);
        arb_mul_2exp_si(t, t, 1);
        arb_sub_si(t, t, 1, prec);
        arb_mul(t, t, c, prec);
        arb_mul_2exp_si(r, c + 2, 1);
        CHECK(arb_overlaps(r, t), "cn'' = %s, %s at u = %s, m = %s", S(r),
              S(t), S(u), S(m));
        /* dn'' = (2 - m) dn - 2 dn^3 */
        arb_sqr(t, d, prec);
        arb_mul_2exp_si(t, t, 1);
        arb_add(t, t, m, prec);
        arb_sub_si(t, t, 2, prec);
        arb_neg(t, t);
        arb_mul(t, t, d, prec);
        arb_mul_2exp_si(r, d + 2, 1);
        CHECK(arb_overlaps(r, t), "dn'' = %s, %s at u = %s, m = %s", S(r),
              S(t), S(u), S(m));
        /* the jets from the values, aliased */
        orb_jacobi_jet_ode(s2, c2, d2, s2, c2, d2, m, len, prec);
        for (k = 0; k < len; k++)
            CHECK(arb_overlaps(s + k, s2 + k) && arb_overlaps(c + k, c2 + k)
                  && arb_overlaps(d + k, d2 + k), "coefficient %ld: theta"
                  " %s %s %s, from the values %s %s %s at u = %s, m = %s",
                  (long) k, S(s + k), S(c + k), S(d + k), S(s2 + k),
                  S(c2 + k), S(d2 + k), S(u), S(m));
        CHECK(arb_rel_accuracy_bits(s + len - 1) > prec - 30
              || arb_is_zero(m), "jet accuracy %ld at u = %s, m = %s,"
              " len %ld", (long) arb_rel_accuracy_bits(s + len - 1), S(u),
              S(m), (long) len);
    }
    _arb_vec_clear(s, 16); _arb_vec_clear(c, 16); _arb_vec_clear(d, 16);
    _arb_vec_clear(s2, 16); _arb_vec_clear(c2, 16); _arb_vec_clear(d2, 16);
    arb_clear(u); arb_clear(m); arb_clear(t); arb_clear(r);
}

#define NT 40   /* order of the Taylor steps */

/* The Taylor coefficients s, c, d (length n) of the solution of the ODE
   through s[0], c[0], d[0]: this test's own recurrence, midpoints only. */
static void ode_coeffs(arb_ptr s, arb_ptr c, arb_ptr d, const arb_t m,
                       slong n, slong prec)
{
    arb_t a, b, e;
    slong k, i;
    arb_init(a); arb_init(b); arb_init(e);
    for (k = 0; k + 1 < n; k++)
    {
        arb_zero(a); arb_zero(b); arb_zero(e);
        for (i = 0; i <= k; i++)
        {
            arb_addmul(a, c + i, d + k - i, prec);
            arb_addmul(b, s + i, d + k - i, prec);
            arb_addmul(e, s + i, c + k - i, prec);
        }
        arb_div_ui(s + k + 1, a, k + 1, prec);
        arb_div_ui(c + k + 1, b, k + 1, prec);
        arb_neg(c + k + 1, c + k + 1);
        arb_mul(e, e, m, prec);
        arb_div_ui(d + k + 1, e, k + 1, prec);
        arb_neg(d + k + 1, d + k + 1);
        arb_get_mid_arb(s + k + 1, s + k + 1);
        arb_get_mid_arb(c + k + 1, c + k + 1);
        arb_get_mid_arb(d + k + 1, d + k + 1);
    }
    arb_clear(a); arb_clear(b); arb_clear(e);
}

/* Sets y to the polynomial p (length n) at h, midpoint only; y must not
   alias p. */
static void horner(arb_t y, arb_srcptr p, slong n, const arb_t h,
                   slong prec)
{
    slong k;
    arb_zero(y);
    for (k = n - 1; k >= 0; k--)
    {
        arb_mul(y, y, h, prec);
        arb_add(y, y, p + k, prec);
    }
    arb_get_mid_arb(y, y);
}

/* Jets against a Taylor integration of the ODE from u = 0 (order NT,
   steps <= 1/8, 224 bits, no error bounds): 40 digits agree. */
static void test_taylor(flint_rand_t st)
{
    arb_ptr s, c, d, js, jc, jd;
    arb_t u, m, h;
    slong i, k, n, prec = 224, len = 8;

    s = _arb_vec_init(NT); c = _arb_vec_init(NT); d = _arb_vec_init(NT);
    js = _arb_vec_init(len); jc = _arb_vec_init(len); jd = _arb_vec_init(len);
    arb_init(u); arb_init(m); arb_init(h);
    for (i = 0; i < 8; i++)
    {
        rand_um(u, m, st, 6.0, 0.99);
        n = 1 + (slong) (8 * arf_get_d(arb_midref(u), ARF_RND_NEAR)
                         * (arf_sgn(arb_midref(u)) < 0 ? -1 : 1));
        arb_div_si(h, u, n, prec);
        arb_get_mid_arb(h, h);
        arb_zero(s); arb_one(c); arb_one(d);
        for (k = 0; k < n; k++)
        {
            ode_coeffs(s, c, d, m, NT, prec);
            horner(js, s, NT, h, prec);
            horner(jc, c, NT, h, prec);
            horner(jd, d, NT, h, prec);
            arb_swap(s, js);
            arb_swap(c, jc);
            arb_swap(d, jd);
        }
        ode_coeffs(s, c, d, m, len, prec);  /* the jet at n h */
        arb_mul_si(h, h, n, prec);
        orb_jacobi_jet(js, jc, jd, h, m, len, prec);
        for (k = 0; k < len; k++)
            CHECK(close_mid(js + k, s + k, 1e-40, prec)
                  && close_mid(jc + k, c + k, 1e-40, prec)
                  && close_mid(jd + k, d + k, 1e-40, prec), "coefficient"
                  " %ld: %s %s %s, integrated %s %s %s at u = %s, m = %s",
                  (long) k, S(js + k), S(jc + k), S(jd + k), S(s + k),
                  S(c + k), S(d + k), S(h), S(m));
    }
    _arb_vec_clear(s, NT); _arb_vec_clear(c, NT); _arb_vec_clear(d, NT);
    _arb_vec_clear(js, len); _arb_vec_clear(jc, len);
    _arb_vec_clear(jd, len);
    arb_clear(u); arb_clear(m); arb_clear(h);
}

/* Returns the least relative accuracy of the three balls. */
static slong acc3(const arb_t s, const arb_t c, const arb_t d)
{
    slong a = arb_rel_accuracy_bits(s);
    a = FLINT_MIN(a, arb_rel_accuracy_bits(c));
    return FLINT_MIN(a, arb_rel_accuracy_bits(d));
}

/* At 333 bits (100 digits), |u| <= 1e4 K (and a few up to 1e12), m in
   [0, 0.999]: 320 bits of relative accuracy, also next to the zeros of sn
   and cn; the results at 100 bits (30 digits) overlap. */
static void test_accuracy(flint_rand_t st)
{
    arb_t u, m, K, s, c, d, s2, c2, d2;
    slong i, a, amin = WORD_MAX, zmin = WORD_MAX, lmin = WORD_MAX;
    slong prec = 333;

    arb_init(u); arb_init(m); arb_init(K); arb_init(s); arb_init(c);
    arb_init(d); arb_init(s2); arb_init(c2); arb_init(d2);
    for (i = 0; i < 40; i++)
    {
        rand_dyadic(m, st, 0.999, 40);
        orb_jacobi_k(K, m, 53);
        if (i < 30)
            rand_dyadic(u, st, 1e4 * arf_get_d(arb_midref(K), ARF_RND_UP),
                        30);
        else
            rand_dyadic(u, st, 1e12, 20);   /* beyond what is needed */
        if (i % 2)
            arb_neg(u, u);
        orb_jacobi_sncndn(s, c, d, u, m, prec);
        a = acc3(s, c, d);
        amin = FLINT_MIN(amin, a);
        CHECK(a >= 320, "accuracy %ld bits at u = %s, m = %s: %s %s %s",
              (long) a, S(u), S(m), S(s), S(c), S(d));
        orb_jacobi_sncndn(s2, c2, d2, u, m, 100);
        a = acc3(s2, c2, d2);
        lmin = FLINT_MIN(lmin, a);
        CHECK(arb_overlaps(s, s2) && arb_overlaps(c, c2)
              && arb_overlaps(d, d2) && a >= 80, "100 and 333 bits differ"
              " at u = %s, m = %s: %s %s %s", S(u), S(m), S(s2), S(c2),
              S(d2));
        /* next to a zero: u = 2 j K (of sn) or (2 j + 1) K (of cn),
           rounded to prec + 60 bits */
        orb_jacobi_k(K, m, prec + 80);
        arb_mul_ui(u, K, 2 * (1 + n_randint(st, 5000)) + i % 2, prec + 80);
        arb_set_round(u, u, prec + 60);
        arb_get_mid_arb(u, u);
        orb_jacobi_sncndn(s, c, d, u, m, prec);
        a = acc3(s, c, d);
        zmin = FLINT_MIN(zmin, a);
        CHECK(a >= 320, "accuracy %ld bits next to a zero, u = %s, m = %s:"
              " %s %s %s", (long) a, S(u), S(m), S(s), S(c), S(d));
    }
    printf("t-jacobi: at 333 bits, |u| <= 1e12: least relative accuracy"
           " %ld bits (%ld next to zeros of sn, cn); at 100 bits %ld\n",
           (long) amin, (long) zmin, (long) lmin);
    arb_clear(u); arb_clear(m); arb_clear(K); arb_clear(s); arb_clear(c);
    arb_clear(d); arb_clear(s2); arb_clear(c2); arb_clear(d2);
}

/* mpmath's ellipfun at 10 random points (60 digits): 40 digits agree. */
static void test_mpmath(flint_rand_t st)
{
    char cmd[4096], line[1024], * p, * q;
    FILE * f;
    arb_t u, m, s, c, d, x;
    slong i, n = 10, prec = 200, un[10], mn[10], got = 0;
    size_t len;

    len = (size_t) snprintf(cmd, sizeof(cmd), "python3 -c 'import sys,"
        " mpmath as M; M.mp.dps = 60; a = sys.argv[1:]; print(\"mpmath\")"
        "\nfor i in range(0,"
        " len(a), 2):\n u = M.mpf(int(a[i])) / 2**30; m = M.mpf(int(a[i +"
        " 1])) / 2**40\n print(\" \".join(M.nstr(M.ellipfun(f, u, m=m), 50)"
        " for f in (\"sn\", \"cn\", \"dn\")))'");
    for (i = 0; i < n; i++)
    {
        un[i] = (slong) n_randint(st, UWORD(1) << 40) - (WORD(1) << 39);
        if (i < 5)
            un[i] /= 1 << 6;                /* |u| < 8, then < 512 */
        mn[i] = (slong) n_randint(st, (ulong) (0.999 * (double) (WORD(1)
                                                              << 40)));
        len += (size_t) snprintf(cmd + len, sizeof(cmd) - len, " %ld %ld",
                                 (long) un[i], (long) mn[i]);
    }
    snprintf(cmd + len, sizeof(cmd) - len, " 2>/dev/null");
    arb_init(u); arb_init(m); arb_init(s); arb_init(c); arb_init(d);
    arb_init(x);
    f = popen(cmd, "r");
    if (f == NULL || fgets(line, sizeof(line), f) == NULL
        || strcmp(line, "mpmath\n") != 0)
    {
        if (f != NULL)
            pclose(f);
        printf("t-jacobi: python3 with mpmath not found, mpmath comparison"
               " skipped\n");
        goto done;
    }
    for (i = 0; i < n && fgets(line, sizeof(line), f) != NULL; i++)
    {
        arb_set_si(u, un[i]);
        arb_mul_2exp_si(u, u, -30);
        arb_set_si(m, mn[i]);
        arb_mul_2exp_si(m, m, -40);
        orb_jacobi_sncndn(s, c, d, u, m, prec);
        p = line;
        for (q = strtok(p, " \n"), len = 0; q != NULL && len < 3;
             q = strtok(NULL, " \n"), len++)
        {
            TEST_ASSERT(arb_set_str(x, q, prec) == 0, "mpmath gave '%s'", q);
            CHECK(close_mid(len == 0 ? s : len == 1 ? c : d, x, 1e-40, prec),
                  "%s = %s, mpmath %s at u = %s, m = %s", len == 0 ? "sn"
                  : len == 1 ? "cn" : "dn", S(len == 0 ? s : len == 1 ? c
                  : d), q, S(u), S(m));
        }
        TEST_ASSERT(len == 3, "mpmath line '%s'", line);
        got++;
    }
    TEST_ASSERT(pclose(f) == 0 && got == n, "python3 failed (%ld lines)",
                (long) got);
    printf("t-jacobi: mpmath agrees to 40 digits at %ld points\n",
           (long) got);
done:
    arb_clear(u); arb_clear(m); arb_clear(s); arb_clear(c); arb_clear(d);
    arb_clear(x);
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double) t.tv_sec + 1e-9 * (double) t.tv_nsec;
}

/* Sets *t to the time of one call at prec (repeated for >= dt seconds). */
static void time_one(double * t, slong prec, double dt)
{
    arb_t u, m, s, c, d;
    double t0;
    slong n = 0;
    arb_init(u); arb_init(m); arb_init(s); arb_init(c); arb_init(d);
    arb_set_d(u, 1234.5678);
    arb_set_d(m, 0.7);
    orb_jacobi_sncndn(s, c, d, u, m, prec);
    t0 = now();
    do
    {
        orb_jacobi_sncndn(s, c, d, u, m, prec);
        n++;
    }
    while (now() - t0 < dt);
    *t = (now() - t0) / (double) n;
    arb_clear(u); arb_clear(m); arb_clear(s); arb_clear(c); arb_clear(d);
}

static void timing(double * t128, double * t3333)
{
    time_one(t128, 128, 0.05);
    time_one(t3333, 3333, 0.1);
}

int main(void)
{
    unsigned long seed = test_seed("t-jacobi");
    flint_rand_t st;
    double t128, t3333;

    flint_randinit(st);
    flint_randseed(st, seed, seed ^ 0x2545f491UL);
    test_identities(st);
    test_balls(st);
    test_known(st);
    test_tiny(st);
    test_near_one();
    test_k(st);
    test_jets(st);
    test_taylor(st);
    test_accuracy(st);
    test_mpmath(st);
    timing(&t128, &t3333);
    flint_randclear(st);
    flint_cleanup();
    printf("t-jacobi: all %ld checks pass; one orb_jacobi_sncndn takes"
           " %.1f us at 128 bits, %.1f us at 3333 bits\n", checks,
           t128 * 1e6, t3333 * 1e6);
    return 0;
}
