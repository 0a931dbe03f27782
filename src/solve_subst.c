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

/* Sparse pseudo-division in Z[...]: while deg_x R >= d, R = I R -
   lc_x(R) x^(m-d) T; returns the number of passes.  R = I^k F - Q T. */
static slong zprem(fmpz_mpoly_t R, const fmpz_mpoly_t F,
                   const fmpz_mpoly_t T, const fmpz_mpoly_t I, slong x,
                   slong d, const fmpz_mpoly_ctx_t zctx)
{
    slong m, k = 0, v = x;
    ulong e;
    fmpz_mpoly_t c, g, mono;

    fmpz_mpoly_init(c, zctx);
    fmpz_mpoly_init(g, zctx);
    fmpz_mpoly_init(mono, zctx);
    fmpz_mpoly_set(R, F, zctx);
    while ((m = fmpz_mpoly_degree_si(R, x, zctx)) >= d)
    {
        e = (ulong) m;
        fmpz_mpoly_get_coeff_vars_ui(c, R, &v, &e, 1, zctx);
        fmpz_mpoly_gen(mono, x, zctx);
        fmpz_mpoly_pow_ui(mono, mono, m - d, zctx);
        fmpz_mpoly_mul(g, c, mono, zctx);
        fmpz_mpoly_mul(g, g, T, zctx);
        fmpz_mpoly_mul(R, R, I, zctx);
        fmpz_mpoly_sub(R, R, g, zctx);
        k++;
    }
    fmpz_mpoly_clear(c, zctx);
    fmpz_mpoly_clear(g, zctx);
    fmpz_mpoly_clear(mono, zctx);
    return k;
}

/* Sparse pseudo-division: while deg_x r >= deg_x t, replace r by
   I r - lc_x(r) x^(m-d) t.  Each pass multiplies r by I (nonzero on the
   branch) and subtracts a multiple of t, so where t = 0 and I != 0 the
   result vanishes iff f does.  With a numeric I the result is the
   remainder f - q t itself (k = 0).  The passes run on the integer
   parts: with f = cf F, t = ct T and I = ct I_T, the pseudo-remainder R
   = I_T^k F - Q T of F by T gives r = I^k f - q t = cf ct^k R (q = cf
   ct^(k-1) Q); with a numeric I_T = i0, r = f - q t = cf R / i0^k. */
slong orb_solve_prem_count(fmpq_mpoly_t r, const fmpq_mpoly_t f,
                           const fmpq_mpoly_t t, slong x,
                           const fmpq_mpoly_ctx_t ctx)
{
    const fmpz_mpoly_ctx_struct * zctx = ctx->zctx;
    slong d = fmpq_mpoly_degree_si(t, x, ctx), k, v = x;
    ulong e;
    fmpz_mpoly_t I, R;
    fmpq_t scale;
    fmpz_t i0;
    int numeric;

    if (d <= 0 || fmpq_mpoly_degree_si(f, x, ctx) < d)
    {
        fmpq_mpoly_set(r, f, ctx);
        return 0;
    }
    fmpz_mpoly_init(I, zctx);
    fmpz_mpoly_init(R, zctx);
    fmpq_init(scale);
    fmpz_init(i0);
    e = (ulong) d;
    fmpz_mpoly_get_coeff_vars_ui(I, t->zpoly, &v, &e, 1, zctx);
    numeric = fmpz_mpoly_is_fmpz(I, zctx);
    k = zprem(R, f->zpoly, t->zpoly, I, x, d, zctx);
    fmpq_set(scale, f->content);
    if (numeric)
    {
        fmpz_mpoly_get_fmpz(i0, I, zctx);
        fmpz_pow_ui(i0, i0, k);
        fmpq_div_fmpz(scale, scale, i0);
    }
    else
    {
        fmpq_t p;
        fmpq_init(p);
        fmpq_pow_si(p, t->content, k);
        fmpq_mul(scale, scale, p);
        fmpq_clear(p);
    }
    fmpz_mpoly_swap(r->zpoly, R, zctx);
    fmpq_set(r->content, scale);
    fmpq_mpoly_reduce(r, ctx);
    fmpz_mpoly_clear(I, zctx);
    fmpz_mpoly_clear(R, zctx);
    fmpq_clear(scale);
    fmpz_clear(i0);
    return numeric ? 0 : k;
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
