/*
    jacobi.c: sn, cn, dn and their jets in u: the domain, the special
    cases (u = 0, m = 0, m touching 0) and the narrowing of the theta
    results (jacobi_theta.c) by bounds that hold for real u:
    |sn|, |cn| <= 1, sqrt(1 - m) <= dn <= 1, |sn(u) - u| <= |u|^3, and the
    jets from the values (jacobi_ode.c).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include "jacobi.h"

/* Replaces x, a ball containing a point of b, by b if x is not finite,
   else by its intersection with b unless b contains it. */
static void meet(arb_t x, const arb_t b, arb_t t, slong prec)
{
    if (!arb_is_finite(x))
        arb_set(x, b);
    else if (!arb_contains(b, x) && arb_intersection(t, x, b, prec))
        arb_swap(x, t);
}

/* Narrows sn, cn to [-1, 1] and dn to [sqrt(1 - m), 1]. */
static void clamp(arb_t sn, arb_t cn, arb_t dn, const arb_t m, slong prec)
{
    arb_t b, t;
    arb_init(b);
    arb_init(t);
    arb_zero_pm_one(b);
    meet(sn, b, t, prec);
    meet(cn, b, t, prec);
    arb_sub_si(b, m, 1, prec);
    arb_neg(b, b);
    arb_sqrt(b, b, prec);
    arb_one(t);
    arb_union(b, b, t, prec);
    meet(dn, b, t, prec);
    arb_clear(b);
    arb_clear(t);
}

/* For tiny u narrows sn to u +- |u|^3, which holds for real u and
   0 <= m < 1 by Taylor's theorem: sn(0) = sn''(0) = 0, sn'(0) = 1 and
   |sn'''| = |cn dn (6 m sn^2 - 1 - m)| < 4.  theta1 near 0 has absolute,
   not relative, accuracy; this bound has relative accuracy |u|^2. */
static void sn_tiny(arb_t sn, const arb_t u, slong prec)
{
    arb_t b, t;
    mag_t r;
    arb_init(b);
    arb_init(t);
    mag_init(r);
    arb_get_mag(r, u);
    mag_pow_ui(r, r, 3);
    arb_set(b, u);
    arb_add_error_mag(b, r);
    meet(sn, b, t, prec);
    arb_clear(b);
    arb_clear(t);
    mag_clear(r);
}

/* Narrows the coefficients 1..len-1 to those from the values by the
   recurrences (orb_jacobi_jet_ode), both enclosures. */
static void meet_ode(arb_ptr sn, arb_ptr cn, arb_ptr dn, const arb_t m,
                     slong len, slong prec)
{
    arb_ptr s, c, d;
    arb_t t;
    slong k;

    s = _arb_vec_init(len);
    c = _arb_vec_init(len);
    d = _arb_vec_init(len);
    arb_init(t);
    orb_jacobi_jet_ode(s, c, d, sn, cn, dn, m, len, prec);
    for (k = 1; k < len; k++)
    {
        meet(sn + k, s + k, t, prec);
        meet(cn + k, c + k, t, prec);
        meet(dn + k, d + k, t, prec);
    }
    _arb_vec_clear(s, len);
    _arb_vec_clear(c, len);
    _arb_vec_clear(d, len);
    arb_clear(t);
}

/* For m in [0, 1) containing 0: am(u) = int_0^u dn lies between
   u sqrt(1 - m) and u, as dn lies in [sqrt(1 - m), 1]; sn = sin am,
   cn = cos am, dn = sqrt(1 - m sn^2). */
static void values_amplitude(arb_t sn, arb_t cn, arb_t dn, const arb_t u,
                             const arb_t m, slong prec)
{
    arb_t s, one;
    arb_init(s);
    arb_init(one);
    arb_sub_si(s, m, 1, prec);
    arb_neg(s, s);
    arb_sqrt(s, s, prec);
    arb_one(one);
    arb_union(s, s, one, prec);
    arb_mul(s, s, u, prec);
    arb_sin_cos(sn, cn, s, prec);
    arb_one(dn);
    clamp(sn, cn, dn, m, prec);
    arb_sqr(s, sn, prec);
    arb_mul(s, s, m, prec);
    arb_sub_si(s, s, 1, prec);
    arb_neg(s, s);
    arb_sqrt(dn, s, prec);
    arb_clear(s);
    arb_clear(one);
}

void orb_jacobi_jet(arb_ptr sn, arb_ptr cn, arb_ptr dn, const arb_t u0,
                    const arb_t m0, slong len, slong prec)
{
    arb_t u, m, t;
    slong wp;

    if (len <= 0)
        return;
    arb_init(u);
    arb_init(m);
    arb_init(t);
    arb_set(u, u0);
    arb_set(m, m0);
    arb_sub_si(t, m, 1, prec);
    if (!arb_is_finite(u) || !arb_is_nonnegative(m) || !arb_is_negative(t))
    {
        _arb_vec_indeterminate(sn, len);
        _arb_vec_indeterminate(cn, len);
        _arb_vec_indeterminate(dn, len);
    }
    else if (arb_is_zero(u))
    {
        arb_zero(sn);
        arb_one(cn);
        arb_one(dn);
        orb_jacobi_jet_ode(sn, cn, dn, sn, cn, dn, m, len, prec);
    }
    else if (arb_is_positive(m))
    {
        _orb_jacobi_jet_theta(sn, cn, dn, u, m, len, prec);
        wp = prec + 16;
        clamp(sn, cn, dn, m, wp);
        if (_orb_jacobi_tiny(u, prec))
            sn_tiny(sn, u, wp);
        if (len > 1)
            meet_ode(sn, cn, dn, m, len, wp);
        _arb_vec_set_round(sn, sn, len, prec);
        _arb_vec_set_round(cn, cn, len, prec);
        _arb_vec_set_round(dn, dn, len, prec);
    }
    else
    {
        if (arb_is_zero(m))
        {
            arb_sin_cos(sn, cn, u, prec);
            arb_one(dn);
        }
        else
            values_amplitude(sn, cn, dn, u, m, prec);
        orb_jacobi_jet_ode(sn, cn, dn, sn, cn, dn, m, len, prec);
    }
    arb_clear(u);
    arb_clear(m);
    arb_clear(t);
}

void orb_jacobi_sncndn(arb_t sn, arb_t cn, arb_t dn, const arb_t u,
                       const arb_t m, slong prec)
{
    orb_jacobi_jet(sn, cn, dn, u, m, 1, prec);
}
