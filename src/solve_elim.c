/*
    solve_elim.c: the eliminant of two polynomials of a branch in the same
    two unknowns, added as an equation.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include "solve.h"

/* Sets x, y (x < y) to the two unknowns of p and returns 1 if p has
   exactly two, else returns 0. */
static int two_unknowns(slong * x, slong * y, const fmpq_mpoly_t p,
                        slong * deg, const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, v, k = 0;
    fmpq_mpoly_degrees_si(deg, p, ctx);
    for (v = 0; v < n; v++)
    {
        if (deg[v] <= 0)
            continue;
        if (k == 0)
            *x = v;
        else if (k == 1)
            *y = v;
        else
            return 0;
        k++;
    }
    return k == 2;
}

typedef struct
{
    const fmpq_mpoly_struct * p;
    slong x, y;
}
cand_struct;

int orb_solve_add_eliminant(orb_branch_t b, const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, i, j, k, m = 0, x, y;
    slong total = b->eqs->len + b->tri->len;
    slong * deg = flint_malloc(sizeof(slong) * n);
    cand_struct * c = flint_malloc(sizeof(cand_struct)
                                   * (total > 0 ? total : 1));
    const fmpq_mpoly_struct * p = NULL, * q = NULL;
    slong bx = 0, bcost = 0;
    int done = 0;

    for (i = 0; i < total; i++)
    {
        const fmpq_mpoly_struct * e = i < b->eqs->len ? b->eqs->p + i
                                      : b->tri->p + (i - b->eqs->len);
        if (!two_unknowns(&x, &y, e, deg, ctx))
            continue;
        if (orb_branch_tri_univariate(b, x, ctx)
                || orb_branch_tri_univariate(b, y, ctx))
            continue;
        c[m].p = e;
        c[m].x = x;
        c[m].y = y;
        m++;
    }
    /* the pair and the unknown to eliminate with the smallest Sylvester
       matrix; the unknown kept must not be a main unknown yet */
    for (i = 0; i < m; i++)
        for (j = i + 1; j < m; j++)
        {
            if (c[i].x != c[j].x || c[i].y != c[j].y)
                continue;
            for (k = 0; k < 2; k++)
            {
                slong ex = k == 0 ? c[i].x : c[i].y;
                slong ky = k == 0 ? c[i].y : c[i].x;
                slong cost;
                if (orb_branch_tri_index(b, ky) >= 0)
                    continue;
                cost = fmpq_mpoly_degree_si(c[i].p, ex, ctx)
                       + fmpq_mpoly_degree_si(c[j].p, ex, ctx);
                if (p == NULL || cost < bcost)
                {
                    p = c[i].p;
                    q = c[j].p;
                    bx = ex;
                    bcost = cost;
                }
            }
        }
    if (p != NULL)
    {
        fmpq_mpoly_t r;
        fmpq_mpoly_init(r, ctx);
        if (fmpq_mpoly_resultant(r, p, q, bx, ctx)
                && !fmpq_mpoly_is_zero(r, ctx))
        {
            orb_solve_pvec_push(b->eqs, r, ctx);
            done = 1;
        }
        fmpq_mpoly_clear(r, ctx);
    }
    flint_free(deg);
    flint_free(c);
    return done;
}
