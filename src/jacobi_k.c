/*
    jacobi_k.c: the quarter periods K(m) and K'(m) = K(1 - m) by the
    arithmetic-geometric mean, K(m) = pi / (2 agm(1, sqrt(1 - m))) and
    K'(m) = pi / (2 agm(1, sqrt(m))); K' this way needs no 1 - (1 - m),
    which keeps it accurate for small m.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include "jacobi.h"

/* Sets r to pi / (2 agm(1, x)). */
static void quarter_period(arb_t r, const arb_t x, slong prec)
{
    arb_t one;
    arb_init(one);
    arb_one(one);
    arb_agm(r, one, x, prec);
    arb_const_pi(one, prec);
    arb_div(r, one, r, prec);
    arb_mul_2exp_si(r, r, -1);
    arb_clear(one);
}

void orb_jacobi_k(arb_t K, const arb_t m, slong prec)
{
    arb_t t;
    arb_init(t);
    arb_sub_si(t, m, 1, prec);
    arb_neg(t, t);
    if (arb_is_positive(t))
    {
        arb_sqrt(t, t, prec);
        quarter_period(K, t, prec);
    }
    else
        arb_indeterminate(K);
    arb_clear(t);
}

void orb_jacobi_kp(arb_t Kp, const arb_t m, slong prec)
{
    arb_t t;
    arb_init(t);
    if (arb_is_positive(m))
    {
        arb_sqrt(t, m, prec);
        quarter_period(Kp, t, prec);
    }
    else
        arb_indeterminate(Kp);
    arb_clear(t);
}
