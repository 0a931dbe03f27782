/*
    classify_point.c: sample points of branches with triangular relations.
    A triangular relation T(x, ...) = 0 rarely has a rational root at
    random rational values of the other unknowns, so orb_branch_point gives
    up on such branches.  Here each relation, with the values before it put
    in, is solved for its main unknown: a rational root when it has one
    (the point is then exact), else a real root enclosed by Arb and rounded
    to a rational.  Such a point is near the branch, not on it: it serves
    the numerical confirmation of a motion only, and says so.  For a
    certificate (orb_branch_point_exact) only rational roots are taken,
    and where a relation has none at the values drawn, small-height values
    of one of its free unknowns are searched for one that gives it one.
*/
#include <stdlib.h>
#include <flint/fmpz_poly.h>
#include <flint/fmpq_poly.h>
#include "acb.h"
#include "arb_fmpz_poly.h"
#include "classify.h"

/* Working precision of the root enclosures (bits). */
#define ROOT_PREC 160

/* Sets z to T with every unknown but x replaced by its value in vals (the
   unknowns with known[] nonzero), as a primitive integer polynomial in x;
   returns 0 if T involves another unknown without a value, or becomes a
   constant. */
static int specialise(fmpz_poly_t z, const fmpq_mpoly_t T, slong x,
                      const fmpq * vals, const int * known,
                      const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, v;
    fmpq_mpoly_t t;
    fmpq_poly_t q;
    int ok = 1;
    fmpq_mpoly_init(t, ctx);
    fmpq_poly_init(q);
    fmpq_mpoly_set(t, T, ctx);
    for (v = 0; v < n && ok; v++)
    {
        if (v == x || fmpq_mpoly_degree_si(t, v, ctx) <= 0)
            continue;
        if (!known[v])
            ok = 0;
        else
            fmpq_mpoly_evaluate_one_fmpq(t, t, v, vals + v, ctx);
    }
    ok = ok && fmpq_mpoly_is_fmpq_poly(t, x, ctx)
         && fmpq_mpoly_get_fmpq_poly(q, t, x, ctx);
    if (ok)
    {
        fmpq_poly_get_numerator(z, q);
        fmpz_poly_primitive_part(z, z);
        ok = fmpz_poly_degree(z) > 0;
    }
    fmpq_poly_clear(q);
    fmpq_mpoly_clear(t, ctx);
    return ok;
}

/* Sets y to a rational root among the factors fac, chosen at random;
   returns 1 if there is one, else 0 (y unchanged). */
static int pick_rational(fmpq_t y, const fmpz_poly_factor_t fac,
                         orb_rand_t r)
{
    slong i, nrat = 0, pick;
    for (i = 0; i < fac->num; i++)
        nrat += fmpz_poly_degree(fac->p + i) == 1;
    if (nrat == 0)
        return 0;
    pick = (slong) (orb_rand_u64(r) % (ulong) nrat);
    for (i = 0; i < fac->num; i++)
        if (fmpz_poly_degree(fac->p + i) == 1 && pick-- == 0)
        {
            /* a x + b: x = -b/a */
            fmpq_set_fmpz_frac(y, fac->p[i].coeffs + 0, fac->p[i].coeffs + 1);
            fmpq_neg(y, y);
            break;
        }
    return 1;
}

/* Sets y to a rational root of z, chosen at random among them; returns 1
   if z has one, else 0 (y unchanged). */
static int rational_root(fmpq_t y, const fmpz_poly_t z, orb_rand_t r)
{
    fmpz_poly_factor_t fac;
    int res;
    fmpz_poly_factor_init(fac);
    fmpz_poly_factor(fac, z);
    res = pick_rational(y, fac, r);
    fmpz_poly_factor_clear(fac);
    return res;
}

/* Sets y to a real root of z, chosen at random among them: exact if z has
   a rational root (those are preferred), else the midpoint of an Arb
   enclosure at ROOT_PREC bits.  Returns 0 exact, 1 rounded, -1 if z has
   no real root. */
static int real_root(fmpq_t y, const fmpz_poly_t z, orb_rand_t r)
{
    fmpz_poly_factor_t fac;
    slong i, j, nreal = 0, pick;
    fmpq * real;
    int res = -1;
    fmpz_poly_factor_init(fac);
    fmpz_poly_factor(fac, z);
    if (pick_rational(y, fac, r))
    {
        fmpz_poly_factor_clear(fac);
        return 0;
    }
    /* the real roots of every factor, once, as rounded midpoints */
    real = _fmpq_vec_init(fmpz_poly_degree(z));
    for (i = 0; i < fac->num; i++)
    {
        slong d = fmpz_poly_degree(fac->p + i);
        acb_ptr roots = _acb_vec_init(d);
        arb_fmpz_poly_complex_roots(roots, fac->p + i, 0, ROOT_PREC);
        for (j = 0; j < d; j++)
            if (acb_is_real(roots + j))
                arf_get_fmpq(real + nreal++,
                             arb_midref(acb_realref(roots + j)));
        _acb_vec_clear(roots, d);
    }
    if (nreal > 0)
    {
        pick = (slong) (orb_rand_u64(r) % (ulong) nreal);
        fmpq_set(y, real + pick);
        res = 1;
    }
    _fmpq_vec_clear(real, fmpz_poly_degree(z));
    fmpz_poly_factor_clear(fac);
    return res;
}

/* Height bound and number of hits of the search of search_free. */
#define SEARCH_HEIGHT 60
#define SEARCH_HITS   32

/* Returns 1 if unknown v occurs in a solved relation of b. */
static int in_solved(const orb_branch_t b, const int * solved, slong v,
                     const fmpq_mpoly_ctx_t ctx)
{
    slong k;
    for (k = 0; k < b->tri->len; k++)
        if (solved[k] && fmpq_mpoly_degree_si(b->tri->p + k, v, ctx) > 0)
            return 1;
    return 0;
}

/* Relation k has no rational root at the values of vals: looks for
   values p/q (|p|, q <= SEARCH_HEIGHT) of one free unknown y of it, not
   fixed, triangular or in a solved relation, at which it has one.  Sets
   vals[y] to one of the first SEARCH_HITS such values (the first y that
   has any), at random, and z to the relation there; returns 1, or 0 with
   vals unchanged if there is none. */
static int search_free(fmpz_poly_t z, fmpq * vals, const int * fixed,
                       const int * known, const int * solved,
                       const orb_branch_t b, slong k,
                       const fmpq_mpoly_ctx_t ctx, orb_rand_t r)
{
    slong n = ctx->zctx->minfo->nvars, y, p, q, j, nhit;
    const fmpq_mpoly_struct * T = b->tri->p + k;
    fmpq * hit = _fmpq_vec_init(SEARCH_HITS);
    fmpq_t old, root;
    int found = 0;
    fmpq_init(old);
    fmpq_init(root);
    for (y = 0; y < n && !found; y++)
    {
        if (y == b->tri_var[k] || (fixed && fixed[y]) || !known[y]
            || orb_branch_is_dependent(b, y)
            || fmpq_mpoly_degree_si(T, y, ctx) <= 0
            || in_solved(b, solved, y, ctx))
            continue;
        for (j = 0; j < b->tri->len; j++)
            if (b->tri_var[j] == y)
                break;
        if (j < b->tri->len)
            continue;
        fmpq_set(old, vals + y);
        nhit = 0;
        for (q = 1; q <= SEARCH_HEIGHT && nhit < SEARCH_HITS; q++)
            for (p = -SEARCH_HEIGHT; p <= SEARCH_HEIGHT
                 && nhit < SEARCH_HITS; p++)
            {
                if (n_gcd(p < 0 ? -p : p, q) != 1)
                    continue;
                fmpq_set_si(vals + y, p, q);
                if (specialise(z, T, b->tri_var[k], vals, known, ctx)
                    && rational_root(root, z, r))
                    fmpq_set(hit + nhit++, vals + y);
            }
        if (nhit > 0)
        {
            fmpq_set(vals + y, hit + orb_rand_u64(r) % (ulong) nhit);
            found = specialise(z, T, b->tri_var[k], vals, known, ctx);
        }
        else
            fmpq_set(vals + y, old);
    }
    _fmpq_vec_clear(hit, SEARCH_HITS);
    fmpq_clear(old);
    fmpq_clear(root);
    return found;
}

/* orb_branch_point_near (exact = 0) and orb_branch_point_exact. */
static int point_tri(fmpq * vals, const int * fixed, const orb_branch_t b,
                     const char * const * names,
                     const fmpq_mpoly_ctx_t ctx, orb_rand_t r, int exact)
{
    slong n = ctx->zctx->minfo->nvars, ntri = b->tri->len, i, k, done = 0;
    int * known = malloc(sizeof(int) * (n > 0 ? n : 1));
    int * solved = calloc(ntri > 0 ? ntri : 1, sizeof(int));
    int rounded = 0, bad = 0, progress = 1;
    fmpz_poly_t z;

    fmpz_poly_init(z);
    /* free values as orb_branch_point draws them; the triangular
       unknowns are then overwritten */
    orb_branch_draw_free(vals, fixed, b, names, r);
    for (i = 0; i < n; i++)
        known[i] = !orb_branch_is_dependent(b, i);
    for (k = 0; k < ntri; k++)
        known[b->tri_var[k]] = 0;
    while (done < ntri && progress && !bad)
    {
        progress = 0;
        for (k = 0; k < ntri && !bad; k++)
        {
            int st;
            if (solved[k] || !specialise(z, b->tri->p + k, b->tri_var[k],
                                         vals, known, ctx))
                continue;
            if (exact)
                st = rational_root(vals + b->tri_var[k], z, r)
                     || (search_free(z, vals, fixed, known, solved, b, k, ctx,
                                     r)
                         && rational_root(vals + b->tri_var[k], z, r))
                     ? 0 : -1;
            else
                st = real_root(vals + b->tri_var[k], z, r);
            if (st < 0)
                bad = 1;
            rounded |= (st == 1);
            known[b->tri_var[k]] = 1;
            solved[k] = 1;
            done++;
            progress = 1;
        }
    }
    if (done < ntri)
        bad = 1;
    /* the conditions and the dependent unknowns, as orb_branch_point */
    if (!bad)
        bad = orb_branch_point_finish(vals, b, ctx);
    fmpz_poly_clear(z);
    free(known);
    free(solved);
    return bad ? 1 : rounded ? 3 : 0;
}

int orb_branch_point_near(fmpq * vals, const orb_branch_t b,
                          const char * const * names,
                          const fmpq_mpoly_ctx_t ctx, orb_rand_t r)
{
    return point_tri(vals, NULL, b, names, ctx, r, 0);
}

int orb_branch_point_exact(fmpq * vals, const int * fixed,
                           const orb_branch_t b, const char * const * names,
                           const fmpq_mpoly_ctx_t ctx, orb_rand_t r)
{
    return point_tri(vals, fixed, b, names, ctx, r, 1);
}

int orb_branch_point_near_fixed(fmpq * vals, const int * fixed,
                                const orb_branch_t b,
                                const char * const * names,
                                const fmpq_mpoly_ctx_t ctx, orb_rand_t r)
{
    return point_tri(vals, fixed, b, names, ctx, r, 0);
}
