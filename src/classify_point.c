/*
    classify_point.c: sample points of branches with triangular relations.
    A triangular relation T(x, ...) = 0 rarely has a rational root at
    random rational values of the other unknowns, so orb_branch_point gives
    up on such branches.  Here each relation, with the values before it put
    in, is solved for its main unknown: a rational root when it has one
    (the point is then exact), else a real root enclosed by Arb and rounded
    to a rational.  Such a point is near the branch, not on it: it serves
    the numerical confirmation of a motion only, and says so.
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

/* Sets y to a real root of z, chosen at random among them: exact if z has
   a rational root (those are preferred), else the midpoint of an Arb
   enclosure at ROOT_PREC bits.  Returns 0 exact, 1 rounded, -1 if z has
   no real root. */
static int real_root(fmpq_t y, const fmpz_poly_t z, orb_rand_t r)
{
    fmpz_poly_factor_t fac;
    slong i, j, nrat = 0, nreal = 0, pick;
    fmpq * real;
    int res = -1;
    fmpz_poly_factor_init(fac);
    fmpz_poly_factor(fac, z);
    for (i = 0; i < fac->num; i++)
        nrat += fmpz_poly_degree(fac->p + i) == 1;
    if (nrat > 0)
    {
        pick = (slong) (orb_rand_u64(r) % (ulong) nrat);
        for (i = 0; i < fac->num; i++)
            if (fmpz_poly_degree(fac->p + i) == 1 && pick-- == 0)
            {
                /* a x + b: x = -b/a */
                fmpq_set_fmpz_frac(y, fac->p[i].coeffs + 0,
                                   fac->p[i].coeffs + 1);
                fmpq_neg(y, y);
                res = 0;
                break;
            }
        fmpz_poly_factor_clear(fac);
        return res;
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

int orb_branch_point_near(fmpq * vals, const orb_branch_t b,
                          const char * const * names,
                          const fmpq_mpoly_ctx_t ctx, orb_rand_t r)
{
    slong n = ctx->zctx->minfo->nvars, ntri = b->tri->len, i, k, done = 0;
    int * known = malloc(sizeof(int) * (n > 0 ? n : 1));
    int * solved = calloc(ntri > 0 ? ntri : 1, sizeof(int));
    int rounded = 0, bad = 0, progress = 1;
    fmpz_poly_t z;

    fmpz_poly_init(z);
    /* free values as orb_branch_point draws them; the triangular
       unknowns are then overwritten */
    orb_branch_draw_free(vals, NULL, b, names, r);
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
