/*
    jacobi_ode.c: Taylor jets of sn, cn, dn from their values, by the
    recurrences of the products in sn' = cn dn, cn' = -sn dn,
    dn' = -m sn cn: with s, c, d the coefficient sequences,
      (k+1) s_{k+1} = sum_i c_i d_{k-i},   (k+1) c_{k+1} = -sum_i s_i d_{k-i},
      (k+1) d_{k+1} = -m sum_i s_i c_{k-i}.
    Each coefficient is a polynomial in the values and m evaluated in ball
    arithmetic, so it encloses the true one when the inputs do.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include "jacobi.h"

void orb_jacobi_jet_ode(arb_ptr sn, arb_ptr cn, arb_ptr dn, const arb_t s0,
                        const arb_t c0, const arb_t d0, const arb_t m,
                        slong len, slong prec)
{
    arb_t mm, s, c, d;
    slong k;

    if (len <= 0)
        return;
    arb_init(mm);
    arb_init(s);
    arb_init(c);
    arb_init(d);
    arb_set(mm, m);
    arb_set(s, s0);
    arb_set(c, c0);
    arb_set(d, d0);
    arb_swap(sn, s);
    arb_swap(cn, c);
    arb_swap(dn, d);
    for (k = 0; k + 1 < len; k++)
    {
        arb_dot(sn + k + 1, NULL, 0, cn, 1, dn + k, -1, k + 1, prec);
        arb_div_ui(sn + k + 1, sn + k + 1, k + 1, prec);
        arb_dot(cn + k + 1, NULL, 1, sn, 1, dn + k, -1, k + 1, prec);
        arb_div_ui(cn + k + 1, cn + k + 1, k + 1, prec);
        arb_dot(dn + k + 1, NULL, 1, sn, 1, cn + k, -1, k + 1, prec);
        arb_mul(dn + k + 1, dn + k + 1, mm, prec);
        arb_div_ui(dn + k + 1, dn + k + 1, k + 1, prec);
    }
    arb_clear(mm);
    arb_clear(s);
    arb_clear(c);
    arb_clear(d);
}
