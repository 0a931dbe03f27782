/*
    solve_norm.c: normalisation of the equations of a branch.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <flint/fmpq_mpoly_factor.h>
#include "solve.h"

static __thread const fmpq_mpoly_ctx_struct * sort_ctx;

/* Smaller equations first: fewer terms, lower degree, then FLINT order. */
static int cmp_eq(const void * a, const void * b)
{
    const fmpq_mpoly_struct * p = a, * q = b;
    slong lp = fmpq_mpoly_length(p, sort_ctx);
    slong lq = fmpq_mpoly_length(q, sort_ctx);
    slong dp, dq;
    if (lp != lq)
        return lp < lq ? -1 : 1;
    dp = fmpq_mpoly_total_degree_si(p, sort_ctx);
    dq = fmpq_mpoly_total_degree_si(q, sort_ctx);
    if (dp != dq)
        return dp < dq ? -1 : 1;
    return fmpq_mpoly_cmp(p, q, sort_ctx);
}

static int in_list(const orb_solve_pvec_t v, const fmpq_mpoly_t p,
                   const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    for (i = 0; i < v->len; i++)
        if (fmpq_mpoly_equal(v->p + i, p, ctx))
            return 1;
    return 0;
}

slong orb_solve_single_var(const fmpq_mpoly_t p, slong * deg,
                          const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, v, x = -1;
    fmpq_mpoly_degrees_si(deg, p, ctx);
    for (v = 0; v < n; v++)
    {
        if (deg[v] <= 0)
            continue;
        if (x >= 0)
            return -1;
        x = v;
    }
    return x;
}

/* Returns 1 if two of the distinct monic irreducible polynomials in v
   involve one and the same unknown only.  Two such polynomials in x have
   no common root (their gcd is 1), so the equations have no solution. */
static int univariate_clash(const orb_solve_pvec_t v,
                            const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, i, x;
    slong * deg = flint_malloc(sizeof(slong) * n);
    char * seen = flint_calloc(n, 1);
    int clash = 0;
    for (i = 0; i < v->len && !clash; i++)
    {
        x = orb_solve_single_var(v->p + i, deg, ctx);
        if (x < 0)
            continue;
        clash = seen[x];
        seen[x] = 1;
    }
    flint_free(deg);
    flint_free(seen);
    return clash;
}

/* Replaces the equations of v that involve one and the same unknown x
   only by their gcd (a univariate polynomial vanishes at a value of x iff
   all of them do, so the solutions are the same).  Returns 0 if some gcd
   is a constant (no common root: no solution), 1 otherwise. */
static int merge_univariate(orb_solve_pvec_t v, const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, i, k, x;
    slong * deg = flint_malloc(sizeof(slong) * n);
    slong * first = flint_malloc(sizeof(slong) * n);
    fmpq_mpoly_t g;
    int alive = 1;

    fmpq_mpoly_init(g, ctx);
    for (x = 0; x < n; x++)
        first[x] = -1;
    for (i = k = 0; i < v->len; i++)
    {
        x = orb_solve_single_var(v->p + i, deg, ctx);
        if (x >= 0 && first[x] >= 0
                && fmpq_mpoly_gcd(g, v->p + first[x], v->p + i, ctx))
        {
            fmpq_mpoly_swap(v->p + first[x], g, ctx);
            alive = alive && !fmpq_mpoly_is_fmpq(v->p + first[x], ctx);
            continue;
        }
        if (x >= 0 && first[x] < 0)
            first[x] = k;
        fmpq_mpoly_swap(v->p + k, v->p + i, ctx);
        k++;
    }
    while (v->len > k)
        orb_solve_pvec_remove(v, v->len - 1, ctx);
    fmpq_mpoly_clear(g, ctx);
    flint_free(deg);
    flint_free(first);
    return alive;
}

/* Why each change keeps every solution of the branch:
   - pseudo-reduction by the triangular relations: r = I^k e - q T with
     I != 0 and T = 0 on the branch, so r = 0 iff e = 0;
   - a factor that is a recorded nonzero condition, or a constant, cannot
     vanish, so e = 0 iff the product of the other factors vanishes; if no
     factor is left, e = 0 has no solution on the branch;
   - repeated factors: g^k = 0 iff g = 0;
   - a nonzero condition reducing to 0 vanishes on the whole branch;
   - the relations are reduced by orb_branch_reduce_relations, which
     keeps their values at every point of the branch;
   - equations in one and the same unknown only vanish together iff
     their gcd does; two distinct irreducible ones have no common
     solution. */
int orb_solve_normalise(orb_branch_t b, orb_solve_pvec_t fac,
                        const fmpq_mpoly_ctx_t ctx)
{
    orb_solve_pvec_t out, flist;
    fmpq_mpoly_t r;
    slong i, j, split = -1;
    int status = ORB_NORM_OK;

    fmpq_mpoly_init(r, ctx);
    orb_solve_pvec_init(out);
    orb_solve_pvec_init(flist);

    if (!orb_branch_reduce_relations(b, ctx))
    {
        status = ORB_NORM_DEAD;
        goto cleanup;
    }
    if (b->tri->len > 0)
    {
        for (i = 0; i < b->nz->len; i++)
        {
            orb_branch_reduce(r, b->nz->p + i, b, ctx);
            if (fmpq_mpoly_is_zero(r, ctx))
            {
                status = ORB_NORM_DEAD;
                goto cleanup;
            }
        }
    }

    if (!merge_univariate(b->eqs, ctx))
    {
        status = ORB_NORM_DEAD;
        goto cleanup;
    }

    for (i = 0; i < b->eqs->len; i++)
    {
        orb_branch_reduce(r, b->eqs->p + i, b, ctx);
        if (fmpq_mpoly_is_zero(r, ctx))
            continue;
        if (fmpq_mpoly_is_fmpq(r, ctx))
        {
            status = ORB_NORM_DEAD;
            goto cleanup;
        }
        /* the factors of r that are not recorded nonzero are those of r
           with the recorded ones divided out */
        orb_branch_strip_nonzero(r, r, b, ctx);
        orb_solve_pvec_clear(fac, ctx);
        if (!fmpq_mpoly_is_fmpq(r, ctx))
            orb_solve_factors(flist, r, ctx);
        else
            orb_solve_pvec_clear(flist, ctx);
        for (j = 0; j < flist->len; j++)
        {
            const fmpq_mpoly_struct * g = flist->p + j;
            if (!in_list(b->nz, g, ctx) && !in_list(fac, g, ctx))
                orb_solve_pvec_push(fac, g, ctx);
        }
        if (fac->len == 0)
        {
            status = ORB_NORM_DEAD;
            goto cleanup;
        }
        if (fac->len > 1)
        {
            /* keep the factor list, pass the other equations on as they
               are */
            split = i;
            status = ORB_NORM_SPLIT;
            for (j = i + 1; j < b->eqs->len; j++)
                orb_solve_pvec_push(out, b->eqs->p + j, ctx);
            break;
        }
        if (!in_list(out, fac->p + 0, ctx))
            orb_solve_pvec_push(out, fac->p + 0, ctx);
    }
    if (split < 0 && univariate_clash(out, ctx))
    {
        status = ORB_NORM_DEAD;
        goto cleanup;
    }
    if (split < 0)
        orb_solve_pvec_clear(fac, ctx);
    else
    {
        /* sort the factors for a deterministic order of the cases */
        sort_ctx = ctx;
        qsort(fac->p, fac->len, sizeof(fmpq_mpoly_struct), cmp_eq);
    }
    sort_ctx = ctx;
    if (out->len > 1)
        qsort(out->p, out->len, sizeof(fmpq_mpoly_struct), cmp_eq);
    orb_solve_pvec_clear(b->eqs, ctx);
    *b->eqs = *out;
    orb_solve_pvec_init(out);

cleanup:
    if (status == ORB_NORM_DEAD)
        orb_solve_pvec_clear(fac, ctx);
    orb_solve_pvec_clear(out, ctx);
    orb_solve_pvec_clear(flist, ctx);
    fmpq_mpoly_clear(r, ctx);
    return status;
}
