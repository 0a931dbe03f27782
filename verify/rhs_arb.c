/*
    rhs_arb.c: the vector field (1) in Arb balls, the same formula as
    rhs.c: gamma' = gamma x omega, I omega' = m x omega - L gamma' +
    (L^T omega) x gamma + gamma x grad V, m = I omega + k + L gamma.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include "verify.h"

/* c = a x b (c not aliased with a or b) */
static void cross(arb_ptr c, arb_srcptr a, arb_srcptr b, slong prec)
{
    int i;
    for (i = 0; i < 3; i++)
    {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        arb_mul(c + i, a + j, b + k, prec);
        arb_submul(c + i, a + k, b + j, prec);
    }
}

/* z += x q */
static void addmul_q(arb_t z, const arb_t x, const fmpq_t q, slong prec)
{
    arb_t t;
    arb_init(t);
    arb_mul_fmpz(t, x, fmpq_numref(q), prec);
    arb_div_fmpz(t, t, fmpq_denref(q), prec);
    arb_add(z, z, t, prec);
    arb_clear(t);
}

/* c = L a, or L^T a if tr (c not aliased with a) */
static void lmul(arb_ptr c, const vfy_system_t sys, arb_srcptr a, int tr,
                 slong prec)
{
    int i, j;
    for (i = 0; i < 3; i++)
    {
        arb_zero(c + i);
        for (j = 0; j < 3; j++)
            addmul_q(c + i, a + j,
                            tr ? sys->L[j] + i : sys->L[i] + j, prec);
    }
}

void vfy_rhs_arb(arb_ptr dy, const vfy_system_t sys, arb_srcptr y,
                 slong prec)
{
    arb_srcptr g = y, w = y + 3;
    arb_ptr m = _arb_vec_init(15), Q = m + 3, G = m + 6, T = m + 9,
            u = m + 12;
    arb_t t, p;
    slong k;
    int i, j;

    arb_init(t);
    arb_init(p);
    lmul(m, sys, g, 0, prec);
    for (i = 0; i < 3; i++)
    {
        addmul_q(m + i, w + i, sys->I + i, prec);
        arb_set_fmpq(p, sys->k + i, prec);
        arb_add(m + i, m + i, p, prec);
    }
    lmul(Q, sys, w, 1, prec);
    /* G = grad V */
    for (k = 0; k < sys->nterms; k++)
        for (i = 0; i < 3; i++)
        {
            const ulong * e = sys->Vexp[k];
            if (e[i] == 0)
                continue;
            arb_set_fmpq(t, sys->Vcoef + k, prec);
            arb_mul_ui(t, t, e[i], prec);
            for (j = 0; j < 3; j++)
            {
                arb_pow_ui(p, g + j, e[j] - (j == i), prec);
                arb_mul(t, t, p, prec);
            }
            arb_add(G + i, G + i, t, prec);
        }
    cross(T, g, w, prec);               /* gamma' */
    cross(dy + 3, m, w, prec);
    lmul(u, sys, T, 0, prec);
    _arb_vec_sub(dy + 3, dy + 3, u, 3, prec);
    cross(u, Q, g, prec);
    _arb_vec_add(dy + 3, dy + 3, u, 3, prec);
    cross(u, g, G, prec);
    _arb_vec_add(dy + 3, dy + 3, u, 3, prec);
    for (i = 0; i < 3; i++)
    {
        arb_set(dy + i, T + i);
        arb_div_fmpz(dy + 3 + i, dy + 3 + i, fmpq_numref(sys->I + i), prec);
        arb_mul_fmpz(dy + 3 + i, dy + 3 + i, fmpq_denref(sys->I + i), prec);
    }
    arb_clear(t);
    arb_clear(p);
    _arb_vec_clear(m, 15);
}
