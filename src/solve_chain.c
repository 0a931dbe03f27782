/*
    solve_chain.c: the triangular relations of a branch as a chain: which
    unknowns they fix, and nonzero tests modulo them by iterated
    resultants.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include "solve.h"

slong orb_branch_tri_index(const orb_branch_t b, slong x)
{
    slong j;
    for (j = 0; j < b->tri->len; j++)
        if (b->tri_var[j] == x)
            return j;
    return -1;
}

int orb_branch_tri_univariate(const orb_branch_t b, slong x,
                              const fmpq_mpoly_ctx_t ctx)
{
    slong j = orb_branch_tri_index(b, x), n = ctx->zctx->minfo->nvars;
    slong * deg;
    int uni;
    if (j < 0)
        return 0;
    deg = flint_malloc(sizeof(slong) * n);
    uni = orb_solve_single_var(b->tri->p + j, deg, ctx) == x;
    flint_free(deg);
    return uni;
}

/* Returns 1 if every unknown of p is the main unknown of a triangular
   relation of b (and p has one at least). */
static int in_tri_unknowns(const orb_branch_t b, const fmpq_mpoly_t p,
                           const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, v;
    slong * deg = flint_malloc(sizeof(slong) * n);
    int ok = !fmpq_mpoly_is_fmpq(p, ctx);
    fmpq_mpoly_degrees_si(deg, p, ctx);
    for (v = 0; v < n && ok; v++)
    {
        if (deg[v] <= 0)
            continue;
        ok = orb_branch_tri_index(b, v) >= 0;
    }
    flint_free(deg);
    return ok;
}

/* The resultant of p and T_j in y_j lies in the ideal (p, T_j): it is
   u p + v T_j, so it vanishes wherever p and T_j do.  Going through the
   relations last first (y_j does not occur in T_k for k < j), the final
   r lies in the ideal of p and all T_j: if p vanished at a point of b, r
   would vanish there too. */
int orb_branch_tri_nonzero(const orb_branch_t b, const fmpq_mpoly_t p,
                           const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t r;
    slong j;
    int ok = 1;

    if (b->tri->len == 0 || !in_tri_unknowns(b, p, ctx))
        return 0;
    fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_set(r, p, ctx);
    for (j = b->tri->len - 1; j >= 0 && ok; j--)
    {
        slong y = b->tri_var[j];
        if (fmpq_mpoly_degree_si(r, y, ctx) <= 0)
            continue;
        ok = fmpq_mpoly_resultant(r, r, b->tri->p + j, y, ctx)
             && !fmpq_mpoly_is_zero(r, ctx);
    }
    ok = ok && orb_branch_known_nonzero(b, r, ctx);
    fmpq_mpoly_clear(r, ctx);
    return ok;
}
