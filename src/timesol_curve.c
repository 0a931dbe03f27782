/*
    timesol_curve.c: the closed form of a motion on a curve gamma3 =
    g(gamma1) other than the circle (doc/time-solution.md, "Curves").

    At the point g = c + c1 x must be a polynomial of degree <= 1 (so
    that gamma2^2 = r(x) = 1 - x^2 - g^2 is a quadratic, -lr (x - r_a)(x -
    r_b), lr = 1 + c1^2), and gamma1dot^2 = G = num/den (exact, from
    orb_cert_curve_speed) a polynomial of degree 2, 3 or 4 over a
    constant once the common factor of num and den is cancelled, with
    simple roots, and r must divide num exactly.  Then the Jacobi forms
    of the circle apply with general roots: four real roots, the sn^2
    form in the cyclic order; a cubic, the same with the fourth root at
    infinity (r1' = inf for the motion [e1, e2], r4' = inf for [e2, e3],
    the factor of that root a constant -1, so G = -a3 prod (x - e_j)); a
    quadratic, both r1' and r4' at infinity (m = 0: x = e1 + (e2 - e1)
    sin^2 u); two real roots and a complex pair, the cn form of Byrd and
    Friedman 259.00.  Since r_a, r_b are roots of G, gamma2 = kap J/den
    with J a product of two of 1, sn, cn, dn, and v/gamma2 = (dx/dt)/
    gamma2 = rho (sn cn dn / J)/den is analytic through gamma2 = 0.
    omega = psidot gamma + (-c1, 0, 1) v/gamma2 (Poisson: gamma x omega
    = v (1, -(x + g c1)/gamma2, c1) = d gamma/dt on the curve), psidot
    from the cyclic constant.  The orbit gamma3^2 = P goes to
    orb_timesol_set_sq (timesol_sq.c).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <arb_fmpz_poly.h>
#include "timesol.h"

slong orb_timesol_roots(acb_ptr r, const fmpq_poly_t p, slong prec)
{
    fmpz_poly_t z;
    slong k, n = 0;
    fmpz_poly_init(z);
    fmpq_poly_get_numerator(z, p);
    arb_fmpz_poly_complex_roots(r, z, 0, prec);
    for (k = 0; k < fmpz_poly_degree(z); k++)
        n += acb_is_real(r + k);
    fmpz_poly_clear(z);
    return n;
}

/* Sets g to gamma3 = g(gamma1) at the point of c; returns NULL, or why
   it is not a polynomial of degree <= 1 (written to why). */
static const char * curve_of(fmpq_poly_t g, const orb_cert_t c,
                             const orb_derived_t d, char * why, size_t len)
{
    fmpq_poly_t M;
    fmpq_poly_init(M);
    orb_cert_univ(g, d->g, c, d);
    orb_cert_univ(M, d->g_den, c, d);
    if (fmpq_poly_degree(M) > 0)
        snprintf(why, len, "gamma3 = N/M with M of degree %ld at the"
                 " point: not a polynomial curve; not implemented",
                 (long) fmpq_poly_degree(M));
    else if (fmpq_poly_is_zero(M))
        snprintf(why, len, "the denominator of gamma3 = N/M vanishes at"
                 " the point");
    else
    {
        fmpq_poly_div(g, g, M);
        if (fmpq_poly_degree(g) > 1)
            snprintf(why, len, "gamma3 = g(gamma1) with g of degree %ld at"
                     " the point: gamma2^2 = 1 - gamma1^2 - g^2 has degree"
                     " %ld > 2; not implemented",
                     (long) fmpq_poly_degree(g),
                     (long) 2 * fmpq_poly_degree(g));
        else
            why[0] = '\0';
    }
    fmpq_poly_clear(M);
    return why[0] ? why : NULL;
}

int orb_timesol_motion_roots(acb_ptr rt, slong * nreal, slong * ia,
                             arb_ptr rb, const fmpq_poly_t num,
                             const fmpq_poly_t r, const fmpq_t q, slong prec,
                             char * why, size_t len)
{
    acb_ptr rr = _acb_vec_init(2);
    arb_t qb;
    slong k;
    int ok = orb_timesol_roots(rr, r, prec + 20) == 2;
    arb_init(qb);
    *nreal = orb_timesol_roots(rt, num, prec + 20);
    *ia = -1;
    if (!ok)
        snprintf(why, len, "the roots of gamma2^2 are not shown real");
    else
    {
        arb_set(rb + 0, acb_realref(rr + 0));
        arb_set(rb + 1, acb_realref(rr + 1));
        arb_set_fmpq(qb, q, prec);
        for (k = 0; k + 1 < *nreal; k++)
            if (arb_lt(acb_realref(rt + k), qb)
                && arb_gt(acb_realref(rt + k + 1), qb))
                *ia = k;
    }
    arb_clear(qb);
    _acb_vec_clear(rr, 2);
    return ok;
}

int orb_timesol_elliptic(const fmpq_poly_t num, const fmpq_poly_t den,
                         char * why, size_t len)
{
    fmpq_poly_t t;
    slong n = fmpq_poly_degree(num);
    int ok = 0;
    if (fmpq_poly_degree(den) != 0)
        snprintf(why, len, "gamma1dot^2 = num/den keeps a denominator of"
                 " degree %ld after exact cancellation: not a polynomial;"
                 " not implemented", (long) fmpq_poly_degree(den));
    else if (n < 2 || n > 4)
        snprintf(why, len, "gamma1dot^2 is of degree %ld after exact"
                 " cancellation: not elliptic or trigonometric (degree 2,"
                 " 3 or 4 needed)", (long) n);
    else
    {
        fmpq_poly_init(t);
        fmpq_poly_derivative(t, num);
        fmpq_poly_gcd(t, num, t);
        if (fmpq_poly_degree(t) > 0)
            snprintf(why, len, "gamma1dot^2 has a multiple root (exact)");
        else
            ok = 1;
        fmpq_poly_clear(t);
    }
    return ok;
}

/* Sets num, den to gamma1dot^2 on the curve with their common factor
   cancelled, and r to gamma2^2 = 1 - x^2 - g^2; returns 1 if G is a
   quadratic, cubic or quartic over a constant, square-free, with r
   dividing num, else 0 with the reason in why. */
static int speed_of(fmpq_poly_t num, fmpq_poly_t den, fmpq_poly_t r,
                    const fmpq_poly_t g, const orb_cert_t c,
                    const orb_derived_t d, char * why, size_t len)
{
    const char * odd = orb_cert_curve_speed(num, den, c, d);
    fmpq_poly_t t;
    int ok = 0;
    fmpq_poly_init(t);
    fmpq_poly_gcd(t, num, den);
    fmpq_poly_div(num, num, t);
    fmpq_poly_div(den, den, t);
    fmpq_poly_mul(r, g, g);
    fmpq_poly_zero(t);
    fmpq_poly_set_coeff_si(t, 2, 1);
    fmpq_poly_add(r, r, t);
    fmpq_poly_neg(r, r);
    fmpq_poly_set_si(t, 1);
    fmpq_poly_add(r, r, t);                 /* 1 - x^2 - g^2 */
    if (odd != NULL)
        snprintf(why, len, "gamma1dot^2 depends on the sign of gamma2 (%s)",
                 odd);
    else if (orb_timesol_elliptic(num, den, why, len))
    {
        fmpq_poly_rem(t, num, r);
        if (!fmpq_poly_is_zero(t))
            snprintf(why, len, "the roots of gamma2^2 = 1 - gamma1^2 -"
                     " gamma3^2 are not roots of gamma1dot^2 (exact):"
                     " gamma2 is no product of sn, cn, dn over the"
                     " denominator; not implemented");
        else
            ok = 1;
    }
    fmpq_poly_clear(t);
    return ok;
}

int orb_timesol_set_curve(orb_timesol_t ts, const orb_cert_t c,
                          const orb_model_t m, const orb_derived_t d,
                          slong prec, char * why, size_t len)
{
    fmpq_poly_t g, num, den, r;
    acb_ptr rt = _acb_vec_init(4);
    arb_ptr p = _arb_vec_init(4), rb = _arb_vec_init(2);
    arb_t lead, lr, q;
    fmpq_t x;
    int q4[4] = { 1, 1, 1, 1 };
    slong n = 0, nreal = 0, ia = -1, i;
    int ok = 0;

    fmpq_poly_init(g);
    fmpq_poly_init(num);
    fmpq_poly_init(den);
    fmpq_poly_init(r);
    arb_init(lead);
    arb_init(lr);
    arb_init(q);
    fmpq_init(x);
    if (d->square)
    {
        ok = !orb_timesol_set_sq(ts, c, m, d, prec, why, len);
        goto done;
    }
    if (curve_of(g, c, d, why, len) != NULL
        || !speed_of(num, den, r, g, c, d, why, len)
        || orb_timesol_set_system(ts, c, m, d, why, len))
        goto done;
    n = fmpq_poly_degree(num);
    if (!orb_timesol_motion_roots(rt, &nreal, &ia, rb, num, r, c->curve_q,
                                  prec, why, len))
        goto done;
    /* lead: G = lead prod (q_j x - p_j); lr = 1 + c1^2 */
    fmpq_poly_get_coeff_fmpq(x, num, n);
    arb_set_fmpq(lead, x, prec);
    fmpq_poly_get_coeff_fmpq(x, den, 0);
    arb_set_fmpq(q, x, prec);
    arb_div(lead, lead, q, prec);
    fmpq_poly_get_coeff_fmpq(x, r, 2);
    fmpq_neg(x, x);
    arb_set_fmpq(lr, x, prec);
    if (n == 4 && nreal == 4 && ia >= 0 && ia <= 2)
    {
        orb_timesol_primed(p, rt, ia);
        ok = orb_timesol_set_sn2(ts, p, NULL, lead, rb, lr, prec, why,
                                 len);
    }
    else if (n == 3 && nreal == 3 && ia >= 0)
    {
        /* the fourth root at infinity, before e1 or after e3 */
        q4[ia == 0 ? 0 : 3] = 0;
        for (i = 0; i < 3; i++)
            arb_set(p + i + (ia == 0), acb_realref(rt + i));
        arb_neg(lead, lead);
        ok = orb_timesol_set_sn2(ts, p, q4, lead, rb, lr, prec, why, len);
    }
    else if (n == 2 && nreal == 2 && ia == 0)
    {
        /* both outer roots at infinity: m = 0, S = sin^2 */
        q4[0] = q4[3] = 0;
        arb_set(p + 1, acb_realref(rt + 0));
        arb_set(p + 2, acb_realref(rt + 1));
        ok = orb_timesol_set_sn2(ts, p, q4, lead, rb, lr, prec, why, len);
    }
    else if (n == 4 && nreal == 2 && ia == 0)
    {
        if (!arb_overlaps(acb_realref(rt + 0), rb + 0)
            || !arb_overlaps(acb_realref(rt + 1), rb + 1))
            snprintf(why, len, "the two real roots of G are not shown to be"
                     " the roots of gamma2^2");
        else
        {
            orb_timesol_set_cn(ts, rt, lead, lr, prec);
            ok = 1;
        }
    }
    else
        snprintf(why, len, "root configuration (degree %ld, %ld real roots,"
                 " motion after root %ld) not implemented", (long) n,
                 (long) nreal, (long) ia + 1);
    ts->curve = 1;
    ts->prec = prec;
    fmpq_poly_get_coeff_fmpq(ts->c, g, 0);
    fmpq_poly_get_coeff_fmpq(ts->c1, g, 1);
    /* a motion one way keeps sigma = sign(gamma2 gamma1dot), which
       statement 4 gives; the form has gamma1dot > 0 for small t > 0, so
       there gamma2 has the sign sigma: for sigma = -1 kap and rho (of
       v/gamma2) change sign together, v unchanged */
    if (ok && c->curve_dir * c->curve_s2 < 0)
    {
        arb_neg(ts->kap, ts->kap);
        arb_neg(ts->rho, ts->rho);
        ts->s2 = -1;
    }
    if (ok)
        ok = orb_timesol_finish(ts, num, den, prec, why, len);
done:
    _acb_vec_clear(rt, 4);
    _arb_vec_clear(p, 4);
    _arb_vec_clear(rb, 2);
    fmpq_poly_clear(g);
    fmpq_poly_clear(num);
    fmpq_poly_clear(den);
    fmpq_poly_clear(r);
    arb_clear(lead);
    arb_clear(lr);
    arb_clear(q);
    fmpq_clear(x);
    return !ok;
}
