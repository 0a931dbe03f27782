/*
    solve_branch.c: the branch data of the solver (polynomial lists,
    nonzero conditions, relations and their substitution).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include <flint/fmpq_mpoly_factor.h>
#include "solve.h"

void orb_solve_pvec_init(orb_solve_pvec_t v)
{
    v->p = NULL;
    v->len = v->alloc = 0;
}

void orb_solve_pvec_clear(orb_solve_pvec_t v, const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    for (i = 0; i < v->len; i++)
        fmpq_mpoly_clear(v->p + i, ctx);
    free(v->p);
    v->p = NULL;
    v->len = v->alloc = 0;
}

void orb_solve_pvec_push(orb_solve_pvec_t v, const fmpq_mpoly_t p,
                         const fmpq_mpoly_ctx_t ctx)
{
    if (v->len == v->alloc)
    {
        v->alloc = v->alloc ? 2 * v->alloc : 4;
        v->p = realloc(v->p, sizeof(fmpq_mpoly_struct) * v->alloc);
    }
    fmpq_mpoly_init(v->p + v->len, ctx);
    fmpq_mpoly_set(v->p + v->len, p, ctx);
    v->len++;
}

void orb_solve_pvec_remove(orb_solve_pvec_t v, slong i,
                           const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_clear(v->p + i, ctx);
    memmove(v->p + i, v->p + i + 1,
            sizeof(fmpq_mpoly_struct) * (v->len - i - 1));
    v->len--;
}

void orb_solve_pvec_set(orb_solve_pvec_t v, const orb_solve_pvec_t w,
                        const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    orb_solve_pvec_clear(v, ctx);
    for (i = 0; i < w->len; i++)
        orb_solve_pvec_push(v, w->p + i, ctx);
}

void orb_branch_init(orb_branch_t b, slong nvars)
{
    slong n = nvars > 0 ? nvars : 1;
    b->nvars = nvars;
    b->nrel = 0;
    b->rel_var = malloc(sizeof(slong) * n);
    b->tri_var = malloc(sizeof(slong) * n);
    orb_solve_pvec_init(b->rel_num);
    orb_solve_pvec_init(b->rel_den);
    orb_solve_pvec_init(b->tri);
    orb_solve_pvec_init(b->nz);
    orb_solve_pvec_init(b->eqs);
    b->open = 1;
    b->id[0] = '\0';
    b->limit_of[0] = '\0';
}

void orb_branch_clear(orb_branch_t b, const fmpq_mpoly_ctx_t ctx)
{
    free(b->rel_var);
    free(b->tri_var);
    orb_solve_pvec_clear(b->rel_num, ctx);
    orb_solve_pvec_clear(b->rel_den, ctx);
    orb_solve_pvec_clear(b->tri, ctx);
    orb_solve_pvec_clear(b->nz, ctx);
    orb_solve_pvec_clear(b->eqs, ctx);
}

void orb_branch_set(orb_branch_t b, const orb_branch_t c,
                    const fmpq_mpoly_ctx_t ctx)
{
    slong n = c->nvars > 0 ? c->nvars : 1;
    b->nvars = c->nvars;
    b->nrel = c->nrel;
    memcpy(b->rel_var, c->rel_var, sizeof(slong) * n);
    memcpy(b->tri_var, c->tri_var, sizeof(slong) * n);
    orb_solve_pvec_set(b->rel_num, c->rel_num, ctx);
    orb_solve_pvec_set(b->rel_den, c->rel_den, ctx);
    orb_solve_pvec_set(b->tri, c->tri, ctx);
    orb_solve_pvec_set(b->nz, c->nz, ctx);
    orb_solve_pvec_set(b->eqs, c->eqs, ctx);
    b->open = c->open;
    memcpy(b->id, c->id, sizeof(b->id));
    memcpy(b->limit_of, c->limit_of, sizeof(b->limit_of));
}

int orb_branch_in_tri(const orb_branch_t b, slong x,
                      const fmpq_mpoly_ctx_t ctx)
{
    slong j;
    for (j = 0; j < b->tri->len; j++)
        if (fmpq_mpoly_degree_si(b->tri->p + j, x, ctx) > 0)
            return 1;
    return 0;
}

slong orb_branch_rel_index(const orb_branch_t b, slong x)
{
    slong i;
    for (i = 0; i < b->nrel; i++)
        if (b->rel_var[i] == x)
            return i;
    return -1;
}

int orb_branch_is_dependent(const orb_branch_t b, slong x)
{
    return orb_branch_rel_index(b, x) >= 0;
}

slong orb_branch_dim(const orb_branch_t b)
{
    return b->nvars - b->nrel - b->tri->len;
}

/* Returns 1 if the monic irreducible g is a recorded nonzero factor. */
static int is_nz_factor(const orb_branch_t b, const fmpq_mpoly_t g,
                        const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    for (i = 0; i < b->nz->len; i++)
        if (fmpq_mpoly_equal(b->nz->p + i, g, ctx))
            return 1;
    return 0;
}

/* p != 0 holds iff each irreducible factor of p is nonzero, so recording
   the factors keeps exactly the same set of solutions. */
int orb_branch_add_nonzero(orb_branch_t b, const fmpq_mpoly_t p,
                           const fmpq_mpoly_ctx_t ctx)
{
    orb_solve_pvec_t f;
    slong i;

    if (fmpq_mpoly_is_zero(p, ctx))
        return 0;
    if (fmpq_mpoly_is_fmpq(p, ctx))
        return 1;
    orb_solve_pvec_init(f);
    orb_solve_factors(f, p, ctx);
    for (i = 0; i < f->len; i++)
        if (!is_nz_factor(b, f->p + i, ctx))
            orb_solve_pvec_push(b->nz, f->p + i, ctx);
    orb_solve_pvec_clear(f, ctx);
    return 1;
}

/* Returns 1 if every unknown has degree in g at most its degree in r. */
static int degrees_fit(const slong * dg, const slong * dr, slong n)
{
    slong v;
    for (v = 0; v < n; v++)
        if (dg[v] > dr[v])
            return 0;
    return 1;
}

/* Each division is exact, by a recorded nonzero factor, so p is r times
   a product of them; a factor is divided out until it no longer divides,
   and dividing by one factor never makes another one divide. */
void orb_branch_strip_nonzero(fmpq_mpoly_t r, const fmpq_mpoly_t p,
                              const orb_branch_t b,
                              const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, i;
    slong * dr, * dg;
    fmpq_mpoly_t q;

    fmpq_mpoly_set(r, p, ctx);
    if (b->nz->len == 0 || fmpq_mpoly_is_fmpq(r, ctx))
        return;
    dr = flint_malloc(sizeof(slong) * n);
    dg = flint_malloc(sizeof(slong) * n);
    fmpq_mpoly_init(q, ctx);
    fmpq_mpoly_degrees_si(dr, r, ctx);
    for (i = 0; i < b->nz->len && !fmpq_mpoly_is_fmpq(r, ctx); i++)
    {
        const fmpq_mpoly_struct * g = b->nz->p + i;
        fmpq_mpoly_degrees_si(dg, g, ctx);
        while (degrees_fit(dg, dr, n) && fmpq_mpoly_divides(q, r, g, ctx))
        {
            fmpq_mpoly_swap(r, q, ctx);
            fmpq_mpoly_degrees_si(dr, r, ctx);
        }
    }
    fmpq_mpoly_clear(q, ctx);
    flint_free(dr);
    flint_free(dg);
}

/* The recorded factors are distinct monic irreducibles: p is a product
   of them times a constant iff dividing them out leaves a constant. */
int orb_branch_known_nonzero(const orb_branch_t b, const fmpq_mpoly_t p,
                             const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t r;
    int ok;

    if (fmpq_mpoly_is_zero(p, ctx))
        return 0;
    if (fmpq_mpoly_is_fmpq(p, ctx))
        return 1;
    fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_make_monic(r, p, ctx);
    ok = is_nz_factor(b, r, ctx);
    if (!ok)
    {
        orb_branch_strip_nonzero(r, p, b, ctx);
        ok = fmpq_mpoly_is_fmpq(r, ctx);
    }
    fmpq_mpoly_clear(r, ctx);
    return ok;
}

/* Every irreducible factor of d that is recorded is divided out of n
   and d together as often as it divides both; what is left of d is then
   a constant exactly when d is a product of recorded factors, and then
   n/d is in lowest terms (a common factor would be a product of d's
   irreducible factors).  Otherwise the gcd of what is left is cancelled.
   Finally d is made monic. */
void orb_branch_cancel_fraction(fmpq_mpoly_t n, fmpq_mpoly_t d,
                                const orb_branch_t b,
                                const fmpq_mpoly_ctx_t ctx)
{
    slong nv = ctx->zctx->minfo->nvars, i, k;
    slong * dr = flint_malloc(sizeof(slong) * nv);
    slong * dg = flint_malloc(sizeof(slong) * nv);
    fmpq_mpoly_t rest, q;
    fmpq_t c;

    fmpq_mpoly_init(rest, ctx);
    fmpq_mpoly_init(q, ctx);
    fmpq_init(c);
    fmpq_mpoly_set(rest, d, ctx);
    fmpq_mpoly_degrees_si(dr, rest, ctx);
    for (i = 0; i < b->nz->len && !fmpq_mpoly_is_fmpq(rest, ctx); i++)
    {
        const fmpq_mpoly_struct * g = b->nz->p + i;
        fmpq_mpoly_degrees_si(dg, g, ctx);
        for (k = 0; degrees_fit(dg, dr, nv)
                    && fmpq_mpoly_divides(q, rest, g, ctx); k++)
        {
            fmpq_mpoly_swap(rest, q, ctx);
            fmpq_mpoly_degrees_si(dr, rest, ctx);
        }
        for (; k > 0 && fmpq_mpoly_divides(q, n, g, ctx); k--)
        {
            fmpq_mpoly_swap(n, q, ctx);
            fmpq_mpoly_divides(q, d, g, ctx);
            fmpq_mpoly_swap(d, q, ctx);
        }
    }
    if (!fmpq_mpoly_is_fmpq(rest, ctx))
    {
        fmpq_mpoly_gcd(q, n, d, ctx);
        if (!fmpq_mpoly_is_fmpq(q, ctx))
        {
            fmpq_mpoly_divides(n, n, q, ctx);
            fmpq_mpoly_divides(d, d, q, ctx);
        }
    }
    fmpq_mpoly_get_term_coeff_fmpq(c, d, 0, ctx);
    fmpq_mpoly_scalar_div_fmpq(n, n, c, ctx);
    fmpq_mpoly_scalar_div_fmpq(d, d, c, ctx);
    fmpq_clear(c);
    fmpq_mpoly_clear(rest, ctx);
    fmpq_mpoly_clear(q, ctx);
    flint_free(dr);
    flint_free(dg);
}

/* On the branch x = n/d with d != 0, so f = 0 iff f(n/d) d^k = 0 and
   f != 0 iff f(n/d) d^k != 0: substituting keeps every solution. */
int orb_branch_substitute(orb_branch_t b, slong x, const fmpq_mpoly_t n,
                          const fmpq_mpoly_t d, const fmpq_mpoly_ctx_t ctx)
{
    orb_solve_pvec_t old;
    fmpq_mpoly_t t, u;
    slong i, j, p, q;
    int alive = 1;

    fmpq_mpoly_init(t, ctx);
    fmpq_mpoly_init(u, ctx);

    for (i = 0; i < b->eqs->len; i++)
    {
        orb_solve_subst(t, b->eqs->p + i, x, n, d, ctx);
        fmpq_mpoly_swap(t, b->eqs->p + i, ctx);
    }

    /* triangular relations in x are equations again */
    for (i = j = 0; i < b->tri->len; i++)
    {
        if (fmpq_mpoly_degree_si(b->tri->p + i, x, ctx) > 0)
        {
            orb_solve_subst(t, b->tri->p + i, x, n, d, ctx);
            orb_solve_pvec_push(b->eqs, t, ctx);
        }
        else
        {
            fmpq_mpoly_swap(b->tri->p + j, b->tri->p + i, ctx);
            b->tri_var[j] = b->tri_var[i];
            j++;
        }
    }
    while (b->tri->len > j)
        orb_solve_pvec_remove(b->tri, b->tri->len - 1, ctx);

    /* the nonzero factors first: the fractions below are cancelled by
       them */
    old->p = b->nz->p;
    old->len = b->nz->len;
    old->alloc = b->nz->alloc;
    orb_solve_pvec_init(b->nz);
    for (i = 0; i < old->len && alive; i++)
    {
        orb_solve_subst(t, old->p + i, x, n, d, ctx);
        alive = orb_branch_add_nonzero(b, t, ctx);
    }
    orb_solve_pvec_clear(old, ctx);
    if (alive)
        alive = orb_branch_add_nonzero(b, d, ctx);

    /* x_i = N/D becomes N(n/d) d^q / (D(n/d) d^p) */
    for (i = 0; i < b->nrel && alive; i++)
    {
        fmpq_mpoly_struct * N = b->rel_num->p + i, * D = b->rel_den->p + i;
        p = fmpq_mpoly_degree_si(N, x, ctx);
        q = fmpq_mpoly_degree_si(D, x, ctx);
        if (p <= 0 && q <= 0)
            continue;
        p = FLINT_MAX(p, 0);
        q = FLINT_MAX(q, 0);
        orb_solve_subst(t, N, x, n, d, ctx);
        orb_solve_subst(u, D, x, n, d, ctx);
        fmpq_mpoly_swap(t, N, ctx);
        fmpq_mpoly_swap(u, D, ctx);
        fmpq_mpoly_pow_ui(t, d, p >= q ? p - q : q - p, ctx);
        if (p >= q)
            fmpq_mpoly_mul(D, D, t, ctx);
        else
            fmpq_mpoly_mul(N, N, t, ctx);
        orb_branch_cancel_fraction(N, D, b, ctx);
    }

    b->rel_var[b->nrel] = x;
    fmpq_mpoly_set(t, n, ctx);
    fmpq_mpoly_set(u, d, ctx);
    orb_branch_cancel_fraction(t, u, b, ctx);
    orb_solve_pvec_push(b->rel_num, t, ctx);
    orb_solve_pvec_push(b->rel_den, u, ctx);
    b->nrel++;

    fmpq_mpoly_clear(t, ctx);
    fmpq_mpoly_clear(u, ctx);
    return alive;
}
