/*
    solve_relreduce.c: the relations x = N/D of a branch reduced modulo
    its triangular relations, so that their degrees in the main unknowns
    stay below those of the triangular relations.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include "solve.h"

static void coeff_x(fmpq_mpoly_t c, const fmpq_mpoly_t f, slong x, ulong k,
                    const fmpq_mpoly_ctx_t ctx)
{
    slong v = x;
    fmpq_mpoly_get_coeff_vars_ui(c, f, &v, &k, 1, ctx);
}

/* Returns 1 if N or D has degree at least that of some triangular
   relation in its main unknown. */
static int needs_reduction(const fmpq_mpoly_t N, const fmpq_mpoly_t D,
                           const orb_branch_t b, const fmpq_mpoly_ctx_t ctx)
{
    slong j;
    for (j = 0; j < b->tri->len; j++)
    {
        slong y = b->tri_var[j];
        slong d = fmpq_mpoly_degree_si(b->tri->p + j, y, ctx);
        if (fmpq_mpoly_degree_si(N, y, ctx) >= d
                || fmpq_mpoly_degree_si(D, y, ctx) >= d)
            return 1;
    }
    return 0;
}

/* Reduces N/D by the triangular relations, last first, with one power of
   the initial for both: N' = I^k N - q T, D' = I^k D - q' T, so on the
   branch (T = 0, I != 0) N'/D' = N/D and D' = I^k D != 0.  The main
   unknown of T_j does not occur in T_i for i < j, so later reductions
   keep the earlier degrees.  Returns 0 if D' is the zero polynomial (D
   then vanishes on the whole branch: it has no point).  N', D' are not
   cancelled yet. */
static int reduce_fraction(fmpq_mpoly_t N, fmpq_mpoly_t D,
                           const orb_branch_t b, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t I, t, g;
    slong j, kn, kd;
    int alive = 1;

    fmpq_mpoly_init(I, ctx);
    fmpq_mpoly_init(t, ctx);
    fmpq_mpoly_init(g, ctx);
    for (j = b->tri->len - 1; j >= 0 && alive; j--)
    {
        slong y = b->tri_var[j];
        const fmpq_mpoly_struct * T = b->tri->p + j;
        slong d = fmpq_mpoly_degree_si(T, y, ctx);
        if (fmpq_mpoly_degree_si(N, y, ctx) < d
                && fmpq_mpoly_degree_si(D, y, ctx) < d)
            continue;
        coeff_x(I, T, y, d, ctx);
        kn = orb_solve_prem_count(t, N, T, y, ctx);
        fmpq_mpoly_swap(N, t, ctx);
        kd = orb_solve_prem_count(t, D, T, y, ctx);
        fmpq_mpoly_swap(D, t, ctx);
        fmpq_mpoly_pow_ui(g, I, kn > kd ? kn - kd : kd - kn, ctx);
        if (kn > kd)
            fmpq_mpoly_mul(D, D, g, ctx);
        else if (kd > kn)
            fmpq_mpoly_mul(N, N, g, ctx);
        alive = !fmpq_mpoly_is_zero(D, ctx);
    }
    fmpq_mpoly_clear(I, ctx);
    fmpq_mpoly_clear(t, ctx);
    fmpq_mpoly_clear(g, ctx);
    return alive;
}

/* The new denominator equals I^k D on the branch, so it is nonzero at
   every point of it, and so is each of its factors: recording them
   changes no solution (and keeps every denominator a product of
   recorded factors). */
int orb_branch_reduce_relations(orb_branch_t b, const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    int alive = 1;
    if (b->tri->len == 0)
        return 1;
    for (i = 0; i < b->nrel && alive; i++)
    {
        fmpq_mpoly_struct * N = b->rel_num->p + i, * D = b->rel_den->p + i;
        if (!needs_reduction(N, D, b, ctx))
            continue;
        alive = reduce_fraction(N, D, b, ctx)
                && orb_branch_add_nonzero(b, D, ctx);
        if (alive)
            orb_branch_cancel_fraction(N, D, b, ctx);
    }
    return alive;
}
