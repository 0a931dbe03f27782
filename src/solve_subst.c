/*
    solve_subst.c: substitution of a rational expression for an unknown
    (denominators cleared) and pseudo-division by a triangular relation.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include "solve.h"

/* Coefficient of x^k in f (free of x). */
static void coeff_x(fmpq_mpoly_t c, const fmpq_mpoly_t f, slong x, ulong k,
                    const fmpq_mpoly_ctx_t ctx)
{
    slong v = x;
    fmpq_mpoly_get_coeff_vars_ui(c, f, &v, &k, 1, ctx);
}

void orb_solve_subst(fmpq_mpoly_t r, const fmpq_mpoly_t f, slong x,
                     const fmpq_mpoly_t n, const fmpq_mpoly_t d,
                     const fmpq_mpoly_ctx_t ctx)
{
    slong D = fmpq_mpoly_degree_si(f, x, ctx), k;
    fmpq_mpoly_struct * np, * dp;
    fmpq_mpoly_t c, t, s;

    if (D <= 0)
    {
        fmpq_mpoly_set(r, f, ctx);
        return;
    }
    np = malloc(sizeof(fmpq_mpoly_struct) * (D + 1));
    dp = malloc(sizeof(fmpq_mpoly_struct) * (D + 1));
    for (k = 0; k <= D; k++)
    {
        fmpq_mpoly_init(np + k, ctx);
        fmpq_mpoly_init(dp + k, ctx);
        if (k == 0)
        {
            fmpq_mpoly_one(np, ctx);
            fmpq_mpoly_one(dp, ctx);
        }
        else
        {
            fmpq_mpoly_mul(np + k, np + k - 1, n, ctx);
            fmpq_mpoly_mul(dp + k, dp + k - 1, d, ctx);
        }
    }
    fmpq_mpoly_init(c, ctx);
    fmpq_mpoly_init(t, ctx);
    fmpq_mpoly_init(s, ctx);
    for (k = 0; k <= D; k++)
    {
        coeff_x(c, f, x, k, ctx);
        if (fmpq_mpoly_is_zero(c, ctx))
            continue;
        fmpq_mpoly_mul(t, c, np + k, ctx);
        fmpq_mpoly_mul(t, t, dp + D - k, ctx);
        fmpq_mpoly_add(s, s, t, ctx);
    }
    fmpq_mpoly_swap(r, s, ctx);
    for (k = 0; k <= D; k++)
    {
        fmpq_mpoly_clear(np + k, ctx);
        fmpq_mpoly_clear(dp + k, ctx);
    }
    free(np);
    free(dp);
    fmpq_mpoly_clear(c, ctx);
    fmpq_mpoly_clear(t, ctx);
    fmpq_mpoly_clear(s, ctx);
}

/* Sparse pseudo-division: while deg_x r >= deg_x t, replace r by
   I r - lc_x(r) x^(m-d) t.  Each pass multiplies r by I (nonzero on the
   branch) and subtracts a multiple of t, so where t = 0 and I != 0 the
   result vanishes iff f does.  With a numeric I the passes divide the
   subtracted multiple by I instead (k = 0: the remainder). */
slong orb_solve_prem_count(fmpq_mpoly_t r, const fmpq_mpoly_t f,
                           const fmpq_mpoly_t t, slong x,
                           const fmpq_mpoly_ctx_t ctx)
{
    slong d = fmpq_mpoly_degree_si(t, x, ctx), m, k = 0;
    fmpq_mpoly_t I, c, g;

    fmpq_mpoly_set(r, f, ctx);
    if (d <= 0 || fmpq_mpoly_degree_si(r, x, ctx) < d)
        return 0;
    fmpq_mpoly_init(I, ctx);
    fmpq_mpoly_init(c, ctx);
    fmpq_mpoly_init(g, ctx);
    coeff_x(I, t, x, d, ctx);
    if (fmpq_mpoly_is_fmpq(I, ctx))
    {
        /* a numeric initial: the remainder itself, r = f - q t */
        fmpq_t i0;
        fmpq_init(i0);
        fmpq_mpoly_get_fmpq(i0, I, ctx);
        while ((m = fmpq_mpoly_degree_si(r, x, ctx)) >= d)
        {
            coeff_x(c, r, x, m, ctx);
            fmpq_mpoly_scalar_div_fmpq(c, c, i0, ctx);
            fmpq_mpoly_gen(g, x, ctx);
            fmpq_mpoly_pow_ui(g, g, m - d, ctx);
            fmpq_mpoly_mul(g, g, c, ctx);
            fmpq_mpoly_mul(g, g, t, ctx);
            fmpq_mpoly_sub(r, r, g, ctx);
        }
        fmpq_clear(i0);
    }
    else while ((m = fmpq_mpoly_degree_si(r, x, ctx)) >= d)
    {
        coeff_x(c, r, x, m, ctx);
        fmpq_mpoly_gen(g, x, ctx);
        fmpq_mpoly_pow_ui(g, g, m - d, ctx);
        fmpq_mpoly_mul(g, g, c, ctx);
        fmpq_mpoly_mul(g, g, t, ctx);
        fmpq_mpoly_mul(r, r, I, ctx);
        fmpq_mpoly_sub(r, r, g, ctx);
        k++;
    }
    fmpq_mpoly_clear(I, ctx);
    fmpq_mpoly_clear(c, ctx);
    fmpq_mpoly_clear(g, ctx);
    return k;
}

void orb_solve_prem(fmpq_mpoly_t r, const fmpq_mpoly_t f,
                    const fmpq_mpoly_t t, slong x,
                    const fmpq_mpoly_ctx_t ctx)
{
    orb_solve_prem_count(r, f, t, x, ctx);
    if (fmpq_mpoly_degree_si(t, x, ctx) > 0 && !fmpq_mpoly_is_zero(r, ctx))
        fmpq_mpoly_make_monic(r, r, ctx);
}

/* The set is proper (the main unknown of T_j does not occur in T_k, k <
   j), so reducing by the last relation first never raises the degree in
   a main unknown already reduced. */
void orb_branch_reduce(fmpq_mpoly_t r, const fmpq_mpoly_t f,
                       const orb_branch_t b, const fmpq_mpoly_ctx_t ctx)
{
    slong j;
    fmpq_mpoly_set(r, f, ctx);
    for (j = b->tri->len - 1; j >= 0 && !fmpq_mpoly_is_zero(r, ctx); j--)
        orb_solve_prem(r, r, b->tri->p + j, b->tri_var[j], ctx);
}
