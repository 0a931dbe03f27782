/*
    recheck_curve_period.c: statement 5 of a certificate on a curve
    gamma3 = g(gamma1) re-checked by a path independent of certify's
    quadrature (recheck.h, doc/certificate.md, "recheck").

    On the orbit gamma1dot^2 = G = num/den (exact).  After cancelling
    gcd(num, den), when den is a constant and num square-free of degree 2
    to 4, G = c prod (x - r) and the period between the real roots a < q
    < b of num around q is T = 2 int_a^b dx/sqrt(G) = 4 K(m)/sqrt(S),
    K(m) = pi/(2 agm(1, sqrt(1 - m))), with (r1 < r2 < ... the real
    roots):
    - degree 2: m = 0, S = |c| (T = 2 pi/sqrt(|c|));
    - degree 3, three real roots: S = |c| (r3 - r1), m = (r2 - r1)/(r3 -
      r1) on [r1, r2], (r3 - r2)/(r3 - r1) on [r2, r3];
    - degree 4, four real roots: S = |c| (r3 - r1)(r4 - r2), m = (r3 -
      r2)(r4 - r1)/((r3 - r1)(r4 - r2)) on [r2, r3], (r2 - r1)(r4 - r3)/
      ((r3 - r1)(r4 - r2)) on [r1, r2] or [r3, r4];
    - degree 4, two real roots a < b and a pair z, conj(z): A = |b - z|,
      B = |a - z|, S = |c| A B, m = ((b - a)^2 - (A - B)^2)/(4 A B).
    (A cubic with one real root has no bounded motion.)  K(m) is never
    evaluated by acb_elliptic_k (certify's circle uses it): orb_jacobi_k
    gives it by the AGM.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <string.h>
#include <arb_fmpz_poly.h>
#include "recheck.h"
#include "jacobi.h"

/* Sets m, S of the case of the header from the roots r (nreal real ones
   first, ascending, then z, conj(z)), the interval [r_i, r_{i+1}] and
   |c|. */
static void modulus(arb_t m, arb_t S, const acb_struct * r, slong deg,
                    slong nreal, slong i, const arb_t c, slong prec)
{
    arb_t u, v, w;
    arb_init(u);
    arb_init(v);
    arb_init(w);
#define RE(k) acb_realref(r + (k))
    if (deg == 2)
    {
        arb_zero(m);
        arb_set(S, c);
    }
    else if (deg == 3)
    {
        arb_sub(u, RE(2), RE(0), prec);
        arb_mul(S, c, u, prec);
        if (i == 0)
            arb_sub(v, RE(1), RE(0), prec);
        else
            arb_sub(v, RE(2), RE(1), prec);
        arb_div(m, v, u, prec);
    }
    else if (nreal == 4)
    {
        arb_sub(u, RE(2), RE(0), prec);
        arb_sub(w, RE(3), RE(1), prec);
        arb_mul(u, u, w, prec);                 /* (r3 - r1)(r4 - r2) */
        arb_mul(S, c, u, prec);
        if (i == 1)
        {
            arb_sub(v, RE(2), RE(1), prec);
            arb_sub(w, RE(3), RE(0), prec);
        }
        else
        {
            arb_sub(v, RE(1), RE(0), prec);
            arb_sub(w, RE(3), RE(2), prec);
        }
        arb_mul(v, v, w, prec);
        arb_div(m, v, u, prec);
    }
    else
    {
        acb_t t;
        acb_init(t);
        acb_sub_arb(t, r + 2, RE(1), prec);
        acb_abs(u, t, prec);                    /* A = |b - z| */
        acb_sub_arb(t, r + 2, RE(0), prec);
        acb_abs(v, t, prec);                    /* B = |a - z| */
        arb_mul(w, u, v, prec);
        arb_mul(S, c, w, prec);
        arb_sub(u, u, v, prec);
        arb_sqr(u, u, prec);
        arb_sub(v, RE(1), RE(0), prec);
        arb_sqr(v, v, prec);
        arb_sub(v, v, u, prec);
        arb_mul_2exp_si(w, w, 2);
        arb_div(m, v, w, prec);
        acb_clear(t);
    }
#undef RE
    arb_clear(u);
    arb_clear(v);
    arb_clear(w);
}

/* A return value of 1 guarantees that T contains the period (recheck.h). */
int vfy_curve_period_elliptic(arb_t T, slong * deg, const fmpq_poly_t num,
                              const fmpq_poly_t den, const fmpq_t q,
                              slong prec)
{
    fmpq_poly_t n, e, g;
    fmpz_poly_t z;
    fmpq_t c, v;
    arb_t qb, cb, m, S;
    acb_ptr r = NULL;
    slong k, nreal = 0, i = -1;
    int res = 0;
    fmpq_poly_init(n);
    fmpq_poly_init(e);
    fmpq_poly_init(g);
    fmpz_poly_init(z);
    fmpq_init(c);
    fmpq_init(v);
    arb_init(qb);
    arb_init(cb);
    arb_init(m);
    arb_init(S);
    arb_indeterminate(T);
    fmpq_poly_gcd(g, num, den);
    fmpq_poly_div(n, num, g);
    fmpq_poly_div(e, den, g);
    *deg = fmpq_poly_degree(n);
    if (fmpq_poly_degree(e) != 0 || *deg < 2 || *deg > 4)
        goto done;
    fmpq_poly_derivative(g, n);
    fmpq_poly_gcd(g, n, g);
    if (fmpq_poly_degree(g) != 0)
        goto done;                      /* a repeated root */
    res = -1;
    fmpq_poly_get_coeff_fmpq(c, n, *deg);
    fmpq_poly_get_coeff_fmpq(v, e, 0);
    fmpq_div(c, c, v);                  /* G = c prod (x - r) */
    k = fmpq_sgn(v);
    fmpq_poly_evaluate_fmpq(v, n, q);
    if (fmpq_sgn(v) * k <= 0)
        goto done;                      /* G(q) > 0 is not the case */
    /* the real roots first, ascending and disjoint, then the pairs */
    fmpq_poly_get_numerator(z, n);
    r = _acb_vec_init(*deg);
    arb_fmpz_poly_complex_roots(r, z, 0, prec);
    arb_set_fmpq(qb, q, prec);
    for (k = 0; k < *deg && acb_is_real(r + k); k++)
        nreal++;
    for (k = 0; k + 1 < nreal; k++)
        if (arb_lt(acb_realref(r + k), qb)
            && arb_gt(acb_realref(r + k + 1), qb))
            i = k;
    if (i < 0 || (*deg == 3 && nreal != 3) || (*deg == 4 && nreal < 2))
        goto done;
    fmpq_abs(c, c);
    arb_set_fmpq(cb, c, prec);
    modulus(m, S, r, *deg, nreal, i, cb, prec);
    orb_jacobi_k(T, m, prec);           /* by the AGM */
    arb_rsqrt(S, S, prec);
    arb_mul(T, T, S, prec);
    arb_mul_2exp_si(T, T, 2);           /* 4 K(m)/sqrt(S) */
    if (arb_is_finite(T) && arb_is_positive(T))
        res = 1;
done:
    if (r != NULL)
        _acb_vec_clear(r, *deg);
    fmpq_poly_clear(n);
    fmpq_poly_clear(e);
    fmpq_poly_clear(g);
    fmpz_poly_clear(z);
    fmpq_clear(c);
    fmpq_clear(v);
    arb_clear(qb);
    arb_clear(cb);
    arb_clear(m);
    arb_clear(S);
    return res;
}

/* The stated ball "T" of the statement object e loaded into T (the arb
   dump) and dec (mid +/- rad); returns the JSON line of the ball, or 0
   if there is none that loads. */
static long stated_T(arb_t T, arb_t dec, const vfy_json_struct * e)
{
    const vfy_json_struct * bl = vfy_json_get(e, "balls");
    slong k;
    for (k = 0; bl != NULL && bl->type == VFY_JSON_ARRAY && k < bl->n; k++)
    {
        const vfy_json_struct * b = bl->kids + k,
            * nm = vfy_json_get(b, "name"), * dump = vfy_json_get(b, "arb"),
            * mid = vfy_json_get(b, "mid"), * rad = vfy_json_get(b, "rad");
        char * txt;
        int ok;
        if (nm == NULL || nm->type != VFY_JSON_STRING
            || strcmp(nm->str, "T") != 0 || dump == NULL || mid == NULL
            || rad == NULL || dump->type != VFY_JSON_STRING
            || mid->type != VFY_JSON_STRING || rad->type != VFY_JSON_STRING
            || !vfy_arb_dump_ok(dump->str)
            || arb_load_str(T, dump->str) != 0)
            continue;
        txt = flint_malloc(strlen(mid->str) + strlen(rad->str) + 8);
        sprintf(txt, "%s +/- %s", mid->str, rad->str);
        ok = arb_set_str(dec, txt, 4 * arb_bits(T) + 64) == 0;
        flint_free(txt);
        if (ok)
            return b->line;
    }
    return 0;
}

/* A return value of 0 guarantees the stated T contains the independent
   period, or said tells that it was not computed (recheck.h). */
int vfy_recheck_curve_period(char * said, size_t len,
                             const vfy_json_struct * e, const orb_cert_t c,
                             const orb_derived_t d, const char * path)
{
    fmpq_poly_t num, den;
    arb_t T, Ts, dec;
    slong deg = -1;
    long line;
    int r = 0, bad = 0;
    char msg[400];
    said[0] = '\0';
    if (c->st[4].status != ORB_CERT_PROVEN
        || orb_cert_find_ball(c, 4, "T") == NULL
        || orb_cert_find_ball(c, 4, "m") != NULL)
        return 0;                       /* not a proven curve period */
    fmpq_poly_init(num);
    fmpq_poly_init(den);
    arb_init(T);
    arb_init(Ts);
    arb_init(dec);
    if (orb_cert_curve_speed(num, den, c, d) == NULL)
        r = vfy_curve_period_elliptic(T, &deg, num, den, c->curve_q,
                                      c->prec);
    line = stated_T(Ts, dec, e);
    if (r == 1 && line > 0
        && (!arb_contains(Ts, T) || !arb_contains(dec, T)))
    {
        snprintf(msg, sizeof(msg), "statement 5, 'T': the stated ball (%s)"
                 " does not contain the period 4 K(m)/sqrt(S) of the exact"
                 " gamma1dot^2 (degree %ld, K by the AGM) at %ld bits",
                 !arb_contains(Ts, T) ? "arb dump" : "decimal",
                 (long) deg, (long) c->prec);
        bad = vfy_cert_problem("recheck", path, line, msg);
    }
    else if (r == 1 && line > 0)
        snprintf(said, len, "; statement 5's T contains the elliptic"
                 " period of the exact gamma1dot^2 (degree %ld, K(m) by the"
                 " AGM)", (long) deg);
    else
        snprintf(said, len, "; statement 5's T rechecked at 2P by the same"
                 " quadrature only (gamma1dot^2 %s)", r == -1
                 ? "of degree <= 4 but its roots not separated" : deg < 0
                 ? "not built" : "not a polynomial of degree 2 to 4 with"
                 " simple roots over a constant");
    fmpq_poly_clear(num);
    fmpq_poly_clear(den);
    arb_clear(T);
    arb_clear(Ts);
    arb_clear(dec);
    return bad;
}
