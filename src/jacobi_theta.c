/*
    jacobi_theta.c: the jets of sn, cn, dn from theta functions.

    With K = K(m), K' = K(1 - m), tau = i K'/K and z = u/(2K), in Arb's
    convention theta_j(z, tau) (argument pi z, q = exp(pi i tau)):
      sn = (t3/t2) theta1(z)/theta4(z),  cn = (t4/t2) theta2(z)/theta4(z),
      dn = (t4/t3) theta3(z)/theta4(z),  t_j = theta_j(0, tau).
    Here z is real and tau on the imaginary axis, so every theta value is
    real and the real part of Arb's complex enclosure encloses it.  z is
    first reduced to z - n, n an integer: theta1 and theta2 change sign
    under z -> z + 1, theta3 and theta4 do not.  The quotients are taken
    as power series in z (acb_modular_theta_jet gives the Taylor
    coefficients in z) and rescaled to u.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <acb_modular.h>
#include <arb_poly.h>
#include "jacobi.h"

/* Returns b >= 0 with |x| < 2^b for the midpoint x of a (0 if it is 0). */
static slong mid_bits(const arb_t a)
{
    slong b;
    if (arf_is_zero(arb_midref(a)) || !arf_is_finite(arb_midref(a)))
        return 0;
    b = arf_abs_bound_lt_2exp_si(arb_midref(a));
    return FLINT_MAX(b, 0);
}

int _orb_jacobi_tiny(const arb_t u, slong prec)
{
    mag_t r;
    int t;
    mag_init(r);
    arb_get_mag(r, u);
    t = mag_cmp_2exp_si(r, -(prec / 2 + 10)) < 0;
    mag_clear(r);
    return t;
}

/* Sets n to the integer nearest z = u/(2K) and d to the distance of
   z - n to {0, 1/2, -1/2} (the zeros of sn and cn), at the midpoint of u
   and precision lp. */
static void reduce_mid(fmpz_t n, arb_t d, const arb_t u, const arb_t K,
                       slong lp)
{
    arb_t z;
    arb_init(z);
    arb_set_arf(z, arb_midref(u));
    arb_div(z, z, K, lp);
    arb_mul_2exp_si(z, z, -1);
    if (arf_is_finite(arb_midref(z)))
        arf_get_fmpz(n, arb_midref(z), ARF_RND_NEAR);
    else
        fmpz_zero(n);
    arb_sub_fmpz(z, z, n, lp);
    arb_abs(z, z);
    arb_one(d);
    arb_mul_2exp_si(d, d, -1);
    arb_sub(d, d, z, lp);
    arb_min(d, d, z, lp);
    arb_clear(z);
}

/* Chooses n (z is reduced to u/(2K) - n) and the precisions: wk for K and
   u/(2K), wp for the theta functions, from a pass at low precision at the
   midpoint of u (repeated at higher precision if needed).  wp covers the
   bits lost when z - n is near 0 or +-1/2 (up to 2 prec of them; fewer
   for tiny u, where orb_jacobi_jet uses sn = u +- |u|^3) and when tau is
   far from i; wk adds the bits of |u|. */
static void plan(fmpz_t n, slong * wk, slong * wp, const arb_t u,
                 const arb_t m, slong len, slong prec)
{
    arb_t K, t, d;
    arf_t lb;
    slong e, lp, loss, tb;

    arb_init(K);
    arb_init(t);
    arb_init(d);
    arf_init(lb);
    e = mid_bits(u);
    lp = 64 + e;
    orb_jacobi_k(K, m, lp);
    reduce_mid(n, d, u, K, lp);
    if (!arb_is_positive(d) && !arb_is_zero(u))
    {
        orb_jacobi_k(K, m, lp + 2 * prec);
        reduce_mid(n, d, u, K, lp + 2 * prec);
    }
    if (arb_is_zero(u))
        loss = 0;
    else if (arb_is_positive(d))
    {
        arb_get_lbound_arf(lb, d, lp);
        loss = 2 - arf_abs_bound_lt_2exp_si(lb);
        loss = FLINT_MIN(FLINT_MAX(loss, 0), 2 * prec);
    }
    else
        loss = 2 * prec;
    if (fmpz_is_zero(n) && _orb_jacobi_tiny(u, prec))
        loss = FLINT_MIN(loss, prec / 2 + 16);  /* sn by sn_tiny */
    orb_jacobi_kp(t, m, lp);
    arb_div(t, t, K, lp);                   /* Im tau */
    tb = mid_bits(t);
    arb_inv(t, t, lp);
    tb = FLINT_MAX(tb, mid_bits(t));
    *wp = prec + 16 + FLINT_BIT_COUNT(len) + tb + loss;
    *wk = *wp + e;
    arb_clear(K);
    arb_clear(t);
    arb_clear(d);
    arf_clear(lb);
}

/* Sets the jets from the theta quotients, z = u/(2K) - n (m > 0). */
static void jet_reduced(arb_ptr sn, arb_ptr cn, arb_ptr dn,
                        const arb_t u, const arb_t m, const fmpz_t n,
                        slong len, slong wk, slong wp)
{
    arb_t K, t;
    acb_t z, tau, c1, c2, c3, c4;
    acb_ptr th;
    arb_ptr a;
    slong k;

    arb_init(K);
    arb_init(t);
    acb_init(z);
    acb_init(tau);
    acb_init(c1);
    acb_init(c2);
    acb_init(c3);
    acb_init(c4);
    th = _acb_vec_init(4 * len);
    a = _arb_vec_init(4 * len);
    orb_jacobi_k(K, m, wk);
    orb_jacobi_kp(t, m, wp);
    arb_div(acb_imagref(tau), t, K, wp);    /* tau = i K'/K */
    arb_mul_2exp_si(t, K, 1);
    arb_div(t, u, t, wk);
    arb_sub_fmpz(t, t, n, wk);
    arb_set_round(acb_realref(z), t, wp);
    acb_modular_theta_jet(th, th + len, th + 2 * len, th + 3 * len, z, tau,
                          len, wp);
    acb_zero(z);
    acb_modular_theta(c1, c2, c3, c4, z, tau, wp);
    for (k = 0; k < 4 * len; k++)
        arb_set(a + k, acb_realref(th + k));
    _arb_poly_div_series(sn, a, len, a + 3 * len, len, len, wp);
    _arb_poly_div_series(cn, a + len, len, a + 3 * len, len, len, wp);
    _arb_poly_div_series(dn, a + 2 * len, len, a + 3 * len, len, len, wp);
    arb_div(t, acb_realref(c3), acb_realref(c2), wp);
    _arb_vec_scalar_mul(sn, sn, len, t, wp);
    arb_div(t, acb_realref(c4), acb_realref(c2), wp);
    _arb_vec_scalar_mul(cn, cn, len, t, wp);
    arb_div(t, acb_realref(c4), acb_realref(c3), wp);
    _arb_vec_scalar_mul(dn, dn, len, t, wp);
    /* coefficients in z to coefficients in u: z = u/(2K) */
    arb_mul_2exp_si(K, K, 1);
    arb_inv(K, K, wp);
    arb_set(t, K);
    for (k = 1; k < len; k++)
    {
        arb_mul(sn + k, sn + k, t, wp);
        arb_mul(cn + k, cn + k, t, wp);
        arb_mul(dn + k, dn + k, t, wp);
        arb_mul(t, t, K, wp);
    }
    if (fmpz_is_odd(n))
    {
        _arb_vec_neg(sn, sn, len);
        _arb_vec_neg(cn, cn, len);
    }
    _acb_vec_clear(th, 4 * len);
    _arb_vec_clear(a, 4 * len);
    arb_clear(K);
    arb_clear(t);
    acb_clear(z);
    acb_clear(tau);
    acb_clear(c1);
    acb_clear(c2);
    acb_clear(c3);
    acb_clear(c4);
}

void _orb_jacobi_jet_theta(arb_ptr sn, arb_ptr cn, arb_ptr dn,
                           const arb_t u, const arb_t m, slong len,
                           slong prec)
{
    fmpz_t n;
    slong wk, wp;
    fmpz_init(n);
    plan(n, &wk, &wp, u, m, len, prec);
    jet_reduced(sn, cn, dn, u, m, n, len, wk, wp);
    fmpz_clear(n);
}
