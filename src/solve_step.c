/*
    solve_step.c: one elimination step on a branch: solve a linear
    equation for an unknown, or make an equation a triangular relation.
    The choice is deterministic (it depends only on the equations).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include "solve.h"

#define NSCORE 8

/* Lexicographic comparison of score vectors. */
static int score_less(const slong * s, const slong * t)
{
    slong i;
    for (i = 0; i < NSCORE; i++)
        if (s[i] != t[i])
            return s[i] < t[i];
    return 0;
}

static void coeff_x(fmpq_mpoly_t c, const fmpq_mpoly_t f, slong x, ulong k,
                    const fmpq_mpoly_ctx_t ctx)
{
    slong v = x;
    fmpq_mpoly_get_coeff_vars_ui(c, f, &v, &k, 1, ctx);
}

/* occ[v] = number of equations of b in which v occurs. */
static void occurrences(slong * occ, const orb_branch_t b,
                        const fmpq_mpoly_ctx_t ctx)
{
    slong i, v, n = b->nvars;
    slong * deg = malloc(sizeof(slong) * (n > 0 ? n : 1));
    for (v = 0; v < n; v++)
        occ[v] = 0;
    for (i = 0; i < b->eqs->len; i++)
    {
        fmpq_mpoly_degrees_si(deg, b->eqs->p + i, ctx);
        for (v = 0; v < n; v++)
            occ[v] += (deg[v] > 0);
    }
    free(deg);
}

/* Finds the best (equation, unknown) with the equation linear in the
   unknown: a nonzero constant or known-nonzero coefficient first, then
   small coefficients, short equations, frequent unknowns. */
static int choose_linear(slong * ei, slong * xi, int * cls,
                         const orb_branch_t b, const slong * occ,
                         const fmpq_mpoly_ctx_t ctx)
{
    slong i, v, best[NSCORE], s[NSCORE];
    fmpq_mpoly_t a;
    int found = 0;

    fmpq_mpoly_init(a, ctx);
    for (i = 0; i < b->eqs->len; i++)
    {
        const fmpq_mpoly_struct * e = b->eqs->p + i;
        for (v = 0; v < b->nvars; v++)
        {
            if (fmpq_mpoly_degree_si(e, v, ctx) != 1)
                continue;
            coeff_x(a, e, v, 1, ctx);
            if (fmpq_mpoly_is_fmpq(a, ctx))
                s[0] = 0;
            else if (found && best[0] == 0)
                s[0] = 2;       /* cannot win on the first key anyway */
            else
                s[0] = orb_branch_known_nonzero(b, a, ctx)
                       || orb_branch_tri_nonzero(b, a, ctx) ? 1 : 2;
            s[1] = fmpq_mpoly_length(a, ctx);
            s[2] = fmpq_mpoly_total_degree_si(a, ctx);
            s[3] = fmpq_mpoly_length(e, ctx);
            s[4] = -occ[v];
            s[5] = v;
            s[6] = i;
            s[7] = 0;
            if (!found || score_less(s, best))
            {
                memcpy(best, s, sizeof(best));
                found = 1;
            }
        }
    }
    fmpq_mpoly_clear(a, ctx);
    if (found)
    {
        *cls = best[0];
        *xi = best[5];
        *ei = best[6];
    }
    return found;
}


/* Linear step on e = a x + c (a, c free of x).  If a is known nonzero,
   x = -c/a.  Otherwise the cases a = 0 (then e = 0 iff c = 0: the
   equations a = 0, c = 0 replace e, written to alt) and a != 0 (x =
   -c/a) cover all solutions. */
static int step_linear(orb_branch_t b, orb_branch_t alt, slong ei, slong x,
                       int cls, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t a, c;
    int ret = 0;

    fmpq_mpoly_init(a, ctx);
    fmpq_mpoly_init(c, ctx);
    coeff_x(a, b->eqs->p + ei, x, 1, ctx);
    coeff_x(c, b->eqs->p + ei, x, 0, ctx);
    fmpq_mpoly_neg(c, c, ctx);
    if (cls == 2)
    {
        orb_branch_set(alt, b, ctx);
        orb_solve_pvec_remove(alt->eqs, ei, ctx);
        orb_solve_pvec_push(alt->eqs, a, ctx);
        orb_solve_pvec_push(alt->eqs, c, ctx);
        ret |= ORB_STEP_ALT;
    }
    orb_solve_pvec_remove(b->eqs, ei, ctx);
    if (orb_branch_add_nonzero(b, a, ctx)
            && orb_branch_substitute(b, x, c, a, ctx))
        ret |= ORB_STEP_ALIVE;
    fmpq_mpoly_clear(a, ctx);
    fmpq_mpoly_clear(c, ctx);
    return ret;
}

/* Number of unknowns occurring in p. */
static slong num_unknowns(const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, v, k = 0;
    slong * deg = flint_malloc(sizeof(slong) * n);
    fmpq_mpoly_degrees_si(deg, p, ctx);
    for (v = 0; v < n; v++)
        k += (deg[v] > 0);
    flint_free(deg);
    return k;
}

#define SMALL_UNKNOWNS 2

/* Returns 1 if e, in x and one other unknown y only, may replace the
   triangular relation of x: y has a triangular relation in y alone, x
   occurs in no other triangular relation, and e has a lower degree in x.
   Each such exchange lowers the degree in x of the relation of x while
   that of y stays, so they cannot go on forever. */
static int lowers_relation(const orb_branch_t b, const fmpq_mpoly_t e,
                           slong x, const fmpq_mpoly_ctx_t ctx)
{
    slong j, y, n = ctx->zctx->minfo->nvars;
    slong jx = orb_branch_tri_index(b, x);
    slong * deg;
    int ok = jx >= 0;

    for (j = 0; j < b->tri->len && ok; j++)
        if (j != jx && fmpq_mpoly_degree_si(b->tri->p + j, x, ctx) > 0)
            ok = 0;
    if (!ok || fmpq_mpoly_degree_si(e, x, ctx)
                   >= fmpq_mpoly_degree_si(b->tri->p + jx, x, ctx))
        return 0;
    deg = flint_malloc(sizeof(slong) * n);
    fmpq_mpoly_degrees_si(deg, e, ctx);
    for (y = 0; y < n && (y == x || deg[y] <= 0); y++)
        ;
    ok = y < n && orb_branch_tri_univariate(b, y, ctx);
    flint_free(deg);
    return ok;
}

/* Finds the best (equation e, unknown x) for a triangular relation: x not
   occurring in the triangular set yet, low degree, short e.  If small is
   set, only equations in at most SMALL_UNKNOWNS unknowns whose initial in
   x is a nonzero constant or nonzero modulo the triangular relations are
   candidates, fewest unknowns first, and x must not occur in the
   triangular set unless e is in x alone or lowers_relation holds (so
   that such steps never hand a triangular relation back and forth
   between two unknowns).  Returns 0 if there is no candidate. */
static int choose_triangular(slong * ei, slong * xi, slong * di, int small,
                             const orb_branch_t b, const slong * occ,
                             const fmpq_mpoly_ctx_t ctx)
{
    slong i, v, d, nu = 0, best[NSCORE], s[NSCORE];
    fmpq_mpoly_t I;
    int found = 0;

    fmpq_mpoly_init(I, ctx);
    for (i = 0; i < b->eqs->len; i++)
    {
        const fmpq_mpoly_struct * e = b->eqs->p + i;
        if (small && (nu = num_unknowns(e, ctx)) > SMALL_UNKNOWNS)
            continue;
        for (v = 0; v < b->nvars; v++)
        {
            d = fmpq_mpoly_degree_si(e, v, ctx);
            if (d <= 0)
                continue;
            s[1] = orb_branch_in_tri(b, v, ctx);
            if (small && nu > 1 && s[1] && !lowers_relation(b, e, v, ctx))
                continue;
            if (small)
            {
                coeff_x(I, e, v, d, ctx);
                if (!fmpq_mpoly_is_fmpq(I, ctx)
                        && !orb_branch_tri_nonzero(b, I, ctx))
                    continue;
            }
            s[0] = small ? nu : 0;  /* fewest unknowns first */
            s[2] = d;
            s[3] = fmpq_mpoly_length(e, ctx);
            s[4] = fmpq_mpoly_total_degree_si(e, ctx);
            s[5] = -occ[v];
            s[6] = v;
            s[7] = i;
            if (!found || score_less(s, best))
            {
                memcpy(best, s, sizeof(best));
                found = 1;
            }
        }
    }
    fmpq_mpoly_clear(I, ctx);
    if (found)
    {
        *di = best[2];
        *xi = best[6];
        *ei = best[7];
    }
    return found;
}

/* The equation ei becomes the triangular relation with main unknown x (of
   degree d in it).  Triangular relations in x are turned back into
   equations (they stay equations of the branch), which keeps the set
   proper.  Initial split: I = 0 (then e = 0 iff its reductum e - I x^d =
   0; written to alt) | I != 0. */
static int step_triangular(orb_branch_t b, orb_branch_t alt, slong ei,
                           slong x, slong d, const fmpq_mpoly_ctx_t ctx)
{
    slong j, k;
    fmpq_mpoly_t I, t;
    int ret = 0;

    fmpq_mpoly_init(I, ctx);
    fmpq_mpoly_init(t, ctx);
    coeff_x(I, b->eqs->p + ei, x, d, ctx);
    if (orb_branch_tri_nonzero(b, I, ctx))
        orb_branch_add_nonzero(b, I, ctx);
    else if (!orb_branch_known_nonzero(b, I, ctx))
    {
        orb_branch_set(alt, b, ctx);
        fmpq_mpoly_gen(t, x, ctx);
        fmpq_mpoly_pow_ui(t, t, d, ctx);
        fmpq_mpoly_mul(t, t, I, ctx);
        fmpq_mpoly_sub(alt->eqs->p + ei, alt->eqs->p + ei, t, ctx);
        orb_solve_pvec_push(alt->eqs, I, ctx);
        ret |= ORB_STEP_ALT;
        orb_branch_add_nonzero(b, I, ctx);
    }

    for (j = k = 0; j < b->tri->len; j++)
    {
        if (fmpq_mpoly_degree_si(b->tri->p + j, x, ctx) > 0)
            orb_solve_pvec_push(b->eqs, b->tri->p + j, ctx);
        else
        {
            fmpq_mpoly_swap(b->tri->p + k, b->tri->p + j, ctx);
            b->tri_var[k] = b->tri_var[j];
            k++;
        }
    }
    while (b->tri->len > k)
        orb_solve_pvec_remove(b->tri, b->tri->len - 1, ctx);
    b->tri_var[b->tri->len] = x;
    orb_solve_pvec_push(b->tri, b->eqs->p + ei, ctx);
    orb_solve_pvec_remove(b->eqs, ei, ctx);
    ret |= ORB_STEP_ALIVE;

    fmpq_mpoly_clear(I, ctx);
    fmpq_mpoly_clear(t, ctx);
    return ret;
}

/* Order of preference: a linear step needing no case split, a
   triangular relation with an initial known nonzero without a split from
   an equation in few unknowns, an eliminant, a linear step with the split
   on its coefficient, any triangular relation. */
int orb_solve_step(orb_branch_t b, orb_branch_t alt,
                   const fmpq_mpoly_ctx_t ctx)
{
    slong ei, x, d, n = b->nvars > 0 ? b->nvars : 1;
    slong * occ = malloc(sizeof(slong) * n);
    int cls, lin, ret;

    occurrences(occ, b, ctx);
    lin = choose_linear(&ei, &x, &cls, b, occ, ctx);
    if (lin && cls < 2)
        ret = step_linear(b, alt, ei, x, cls, ctx);
    else if (choose_triangular(&ei, &x, &d, 1, b, occ, ctx))
        ret = step_triangular(b, alt, ei, x, d, ctx);
    else if (orb_solve_add_eliminant(b, ctx))
        ret = ORB_STEP_ALIVE;
    else if (lin)
        ret = step_linear(b, alt, ei, x, cls, ctx);
    else if (choose_triangular(&ei, &x, &d, 0, b, occ, ctx))
        ret = step_triangular(b, alt, ei, x, d, ctx);
    else
        flint_abort();          /* normalised equations are nonconstant */
    free(occ);
    return ret;
}
