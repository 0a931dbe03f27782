/*
    solve_arc.c: a closed branch X shown to lie in the closure of a closed
    branch Y of larger dimension where a denominator of Y vanishes on X,
    by an arc of Y ending at the generic point of X.

    The setting.  The relations and triangular relations of Y vanish on X
    and the initials of Y do not (checked by the caller), but some
    denominator of Y vanishes on X, so the generic point p of X is not a
    point of U(Y) (solve_contain.c).  It is in the closure of Y if it is
    the limit of points of Y, and this is shown by an arc

        u(t) = p + t v + t^2 w ,   t -> 0 ,

    in the free unknowns u of Y, with the dependent unknowns of Y following
    their relations y_i = N_i(u) / D_i(u).  The unknowns occurring in a
    triangular relation of Y are held at their value on X (the arc does not
    move them), so the triangular relations of Y, which vanish on X, hold
    along the arc; every other free unknown u_j of Y moves, with unknown
    coefficients v_j, w_j.

    The conditions on v, w.  Write p, v, w over the function field of X:
    the free unknowns of X stay symbols, the dependent ones are replaced by
    their relations (denominators of X cleared: they are nonzero on X).
    Every nonzero condition g of Y (an irreducible factor; each D_i is a
    constant times a product of them) becomes a polynomial g(u(t)) in t.
    The arc is given an order o_g for each: the coefficients of t^0 ..
    t^(o_g - 1) vanish (equations) and that of t^o_g does not (a nonzero
    condition).  Then D_i(u(t)) has the order b_i = sum of e_g o_g over
    the factors g^e_g of D_i, and the arc is asked for
        N_i(u(t)) - y*_i D_i(u(t)) = O(t^(b_i + 1)),
    y*_i the value of y_i at p: the coefficients of t^0 .. t^b_i vanish.
    Then y_i(u(t)) - y*_i = O(t) for every i, and every nonzero condition
    of Y holds for small t != 0: the points of the arc lie in Y and tend
    to p.  The order o_g is tried at the lowest power whose coefficient
    does not vanish on X (the generic order) and, for the factors that
    vanish on X, also one higher (a special direction, as in x2 = t^2 w2,
    x6 = t v6 reaching x2 x5 = -x2 - x6^2 at x2 = x6 = 0 with any x5).

    For each choice of orders these equations and conditions, together
    with the triangular relations and nonzero conditions of X, form a
    polynomial system that orb_solve decomposes (with a step limit; its
    redundancy check there is the set test, so this file is not entered
    again).  If a closed branch B of it leaves every free unknown of X free
    and constrains them only by triangular relations, as many as those of
    X and in the unknowns of X alone, or (without triangular relations) if
    the map from B to the free unknowns of X has a Jacobian of full rank
    at a rational point of B, then B projects onto a dense subset of X: for the generic point of X there is an arc, so the generic point
    of X, hence X, lies in the closure of Y.  Every closed branch of
    orb_solve is a set of solutions on its own, so this holds even when
    the step limit is hit.

    X is taken with at most one triangular relation: one irreducible
    polynomial defines an irreducible set over Q, while two or more may
    not (x^2 = 2, y^2 = 2 is x = y or x = -y), and a dense subset of one
    part of X would not prove the claim for the other.

    The test is sufficient only: arcs of higher order, or other orders,
    are not tried, and a branch not shown contained is kept, which never
    loses solutions.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdio.h>
#include <stdlib.h>
#include <flint/fmpq_mat.h>
#include "solve.h"

#define ARC_MAX_STEPS 4000
#define ARC_MAX_BRANCHES 400
#define ARC_ALL_SUBSETS 3       /* up to this many vanishing factors */

/* The unknowns of the arc systems: x_j (j < n), v_j (n + j), w_j
   (2n + j), t (3n). */
typedef struct
{
    slong n;
    fmpq_mpoly_ctx_t big;
    int * moves;                /* 1 if x_j moves along the arc */
    fmpq_mpoly_struct * shift;  /* x_j + t v_j + t^2 w_j, or x_j */
    fmpq_mpoly_struct * xnum;   /* relations of X in big, by unknown */
    fmpq_mpoly_struct * xden;
    slong * xrel;               /* index of the relation of x_j, or -1 */
    orb_branch_t xtri;          /* the triangular relations of X in big */
    slong ng;                   /* the nonzero factors g of Y: */
    fmpq_mpoly_struct * garc;   /*   g(u(t)) */
    slong * gen;                /*   generic order on X */
    slong nr;                   /* the relations of Y: */
    fmpq_mpoly_struct * earc;   /*   N_i(u(t)) - y*_i D_i(u(t)), cleared */
    slong * mult;               /*   mult[i * ng + k]: exponent of g_k */
}
arc_struct;

/* Sets r to f of ctx read in big (the same unknowns x_j). */
static void to_big(fmpq_mpoly_t r, const fmpq_mpoly_t f, arc_struct * a,
                   const fmpq_mpoly_ctx_t ctx)
{
    slong * c = malloc(sizeof(slong) * a->n), j;
    for (j = 0; j < a->n; j++)
        c[j] = j;
    fmpq_mpoly_compose_fmpq_mpoly_gen(r, f, c, ctx, a->big);
    free(c);
}

/* Drops the terms of r of degree > K in t. */
static void truncate_t(fmpq_mpoly_t r, slong K, arc_struct * a)
{
    slong i, t = 3 * a->n, len = fmpq_mpoly_length(r, a->big);
    ulong * exp;
    fmpq_mpoly_t s;
    fmpq_t c;

    if (fmpq_mpoly_degree_si(r, t, a->big) <= K)
        return;
    exp = malloc(sizeof(ulong) * (t + 1));
    fmpq_mpoly_init(s, a->big);
    fmpq_init(c);
    for (i = 0; i < len; i++)
        if (fmpq_mpoly_get_term_var_exp_si(r, i, t, a->big) <= K)
        {
            fmpq_mpoly_get_term_exp_ui(exp, r, i, a->big);
            fmpq_mpoly_get_term_coeff_fmpq(c, r, i, a->big);
            fmpq_mpoly_push_term_fmpq_ui(s, c, exp, a->big);
        }
    fmpq_mpoly_sort_terms(s, a->big);
    fmpq_mpoly_combine_like_terms(s, a->big);
    fmpq_mpoly_swap(r, s, a->big);
    fmpq_clear(c);
    fmpq_mpoly_clear(s, a->big);
    free(exp);
}

/* Sets r = f(x_j = shift_j), f of big, up to terms of degree > K in t. */
static void shift_var(fmpq_mpoly_t r, const fmpq_mpoly_t f, slong j,
                      slong K, arc_struct * a)
{
    slong d = fmpq_mpoly_degree_si(f, j, a->big), k;
    fmpq_mpoly_t pw, c, s;
    ulong e;

    if (d <= 0)
    {
        fmpq_mpoly_set(r, f, a->big);
        return;
    }
    fmpq_mpoly_init(pw, a->big);
    fmpq_mpoly_init(c, a->big);
    fmpq_mpoly_init(s, a->big);
    fmpq_mpoly_one(pw, a->big);
    for (k = 0; k <= d; k++)
    {
        e = k;
        fmpq_mpoly_get_coeff_vars_ui(c, f, &j, &e, 1, a->big);
        if (!fmpq_mpoly_is_zero(c, a->big))
        {
            fmpq_mpoly_mul(c, c, pw, a->big);
            truncate_t(c, K, a);
            fmpq_mpoly_add(s, s, c, a->big);
        }
        if (k < d)
        {
            fmpq_mpoly_mul(pw, pw, a->shift + j, a->big);
            truncate_t(pw, K, a);
        }
    }
    fmpq_mpoly_swap(r, s, a->big);
    fmpq_mpoly_clear(pw, a->big);
    fmpq_mpoly_clear(c, a->big);
    fmpq_mpoly_clear(s, a->big);
}

/* Sets r[k] = f_k(u(t)) at the generic point of X, up to terms of degree
   > K in t, for the m polynomials f_k of ctx, all multiplied by one and
   the same product of denominators of X (nonzero on X). */
static void along_arc(fmpq_mpoly_struct * r, const fmpq_mpoly_struct * f,
                      slong m, slong K, arc_struct * a,
                      const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t s, pw;
    slong j, k;

    for (k = 0; k < m; k++)
    {
        to_big(r + k, f + k, a, ctx);
        for (j = 0; j < a->n; j++)
            if (a->moves[j])
                shift_var(r + k, r + k, j, K, a);
    }

    fmpq_mpoly_init(s, a->big);
    fmpq_mpoly_init(pw, a->big);
    for (j = 0; j < a->n; j++)
    {
        slong e = 0, d;
        if (a->xrel[j] < 0)
            continue;
        for (k = 0; k < m; k++)
        {
            d = fmpq_mpoly_degree_si(r + k, j, a->big);
            if (d > e)
                e = d;
        }
        if (e == 0)
            continue;
        for (k = 0; k < m; k++)
        {
            d = fmpq_mpoly_degree_si(r + k, j, a->big);
            if (d < 0)
                continue;       /* zero */
            orb_solve_subst(s, r + k, j, a->xnum + j, a->xden + j, a->big);
            if (!fmpq_mpoly_pow_ui(pw, a->xden + j, e - d, a->big))
                flint_abort();
            fmpq_mpoly_mul(r + k, s, pw, a->big);
        }
    }
    fmpq_mpoly_clear(s, a->big);
    fmpq_mpoly_clear(pw, a->big);
}

/* Sets c to the coefficient of t^k of f, reduced by the triangular
   relations of X; returns 1 if it is nonzero (does not vanish on X). */
static int coeff_t(fmpq_mpoly_t c, const fmpq_mpoly_t f, ulong k,
                   arc_struct * a)
{
    slong t = 3 * a->n;
    fmpq_mpoly_get_coeff_vars_ui(c, f, &t, &k, 1, a->big);
    orb_branch_reduce(c, c, a->xtri, a->big);
    return !fmpq_mpoly_is_zero(c, a->big);
}

/* Returns the lowest power t^k, k <= K, whose coefficient in f does not
   vanish on X; -1 if there is none. */
static slong lowest(const fmpq_mpoly_t f, slong K, arc_struct * a)
{
    fmpq_mpoly_t c;
    slong k, d = fmpq_mpoly_degree_si(f, 3 * a->n, a->big), r = -1;
    fmpq_mpoly_init(c, a->big);
    for (k = 0; k <= d && k <= K && r < 0; k++)
        if (coeff_t(c, f, k, a))
            r = k;
    fmpq_mpoly_clear(c, a->big);
    return r;
}

/* Sets up the arc of Y at X; returns 0 if no arc of this kind exists (a
   nonzero condition of Y vanishes identically along every such arc, or a
   denominator of Y is not a product of its recorded factors). */
static int arc_init(arc_struct * a, const orb_branch_t x,
                    const orb_branch_t y, const fmpq_mpoly_ctx_t ctx)
{
    slong n = x->nvars, j, k, N = 3 * n + 1, K;
    fmpq_mpoly_t tv, q, r;
    int ok = 1;

    a->n = n;
    fmpq_mpoly_ctx_init(a->big, N, ctx->zctx->minfo->ord);
    fmpq_mpoly_init(tv, a->big);
    fmpq_mpoly_init(q, a->big);
    a->moves = malloc(sizeof(int) * n);
    a->shift = malloc(sizeof(fmpq_mpoly_struct) * n);
    a->xnum = malloc(sizeof(fmpq_mpoly_struct) * n);
    a->xden = malloc(sizeof(fmpq_mpoly_struct) * n);
    a->xrel = malloc(sizeof(slong) * n);
    for (j = 0; j < n; j++)
    {
        fmpq_mpoly_init(a->shift + j, a->big);
        fmpq_mpoly_init(a->xnum + j, a->big);
        fmpq_mpoly_init(a->xden + j, a->big);
        fmpq_mpoly_gen(a->shift + j, j, a->big);
        a->moves[j] = !orb_branch_is_dependent(y, j) && !orb_branch_in_tri(y, j, ctx);
        if (a->moves[j])
        {
            /* + t v_j + t^2 w_j */
            fmpq_mpoly_gen(tv, 3 * n, a->big);
            fmpq_mpoly_gen(q, 2 * n + j, a->big);
            fmpq_mpoly_mul(q, q, tv, a->big);
            fmpq_mpoly_gen(tv, n + j, a->big);
            fmpq_mpoly_add(q, q, tv, a->big);
            fmpq_mpoly_gen(tv, 3 * n, a->big);
            fmpq_mpoly_mul(q, q, tv, a->big);
            fmpq_mpoly_add(a->shift + j, a->shift + j, q, a->big);
        }
        a->xrel[j] = orb_branch_rel_index(x, j);
        if (a->xrel[j] >= 0)
        {
            to_big(a->xnum + j, x->rel_num->p + a->xrel[j], a, ctx);
            to_big(a->xden + j, x->rel_den->p + a->xrel[j], a, ctx);
        }
    }
    fmpq_mpoly_clear(tv, a->big);
    fmpq_mpoly_clear(q, a->big);

    orb_branch_init(a->xtri, N);
    fmpq_mpoly_init(r, a->big);
    for (j = 0; j < x->tri->len; j++)
    {
        to_big(r, x->tri->p + j, a, ctx);
        orb_solve_pvec_push(a->xtri->tri, r, a->big);
        a->xtri->tri_var[j] = x->tri_var[j];
    }

    a->ng = y->nz->len;
    a->nr = y->nrel;
    a->garc = malloc(sizeof(fmpq_mpoly_struct) * (a->ng + 1));
    a->gen = malloc(sizeof(slong) * (a->ng + 1));
    a->earc = malloc(sizeof(fmpq_mpoly_struct) * (a->nr + 1));
    a->mult = calloc(a->nr * a->ng + 1, sizeof(slong));
    for (k = 0; k < a->ng; k++)
        fmpq_mpoly_init(a->garc + k, a->big);
    for (j = 0; j < a->nr; j++)
        fmpq_mpoly_init(a->earc + j, a->big);

    /* D_j = constant * prod g_k^mult */
    for (j = 0; j < a->nr && ok; j++)
    {
        fmpq_mpoly_t d;
        fmpq_mpoly_init(d, ctx);
        fmpq_mpoly_set(d, y->rel_den->p + j, ctx);
        for (k = 0; k < a->ng; k++)
            while (!fmpq_mpoly_is_fmpq(d, ctx)
                   && fmpq_mpoly_divides(d, d, y->nz->p + k, ctx))
                a->mult[j * a->ng + k]++;
        ok = fmpq_mpoly_is_fmpq(d, ctx);
        fmpq_mpoly_clear(d, ctx);
    }

    /* the generic orders, expanding only as far as needed */
    for (k = 0; k < a->ng && ok; k++)
    {
        slong full = 2 * fmpq_mpoly_total_degree_si(y->nz->p + k, ctx);
        a->gen[k] = -1;
        for (K = 2; a->gen[k] < 0; K *= 2)
        {
            along_arc(a->garc + k, y->nz->p + k, 1, K, a, ctx);
            a->gen[k] = lowest(a->garc + k, K, a);
            if (K >= full)
                break;
        }
        ok = (a->gen[k] >= 0);
    }

    /* the relations, up to the highest order tried */
    K = 0;
    for (j = 0; j < a->nr && ok; j++)
    {
        slong b = 0;
        for (k = 0; k < a->ng; k++)
            b += a->mult[j * a->ng + k] * (a->gen[k] + 1);
        K = FLINT_MAX(K, b);
    }
    for (k = 0; k < a->ng && ok; k++)
        K = FLINT_MAX(K, a->gen[k] + 1);
    for (k = 0; k < a->ng && ok; k++)
        along_arc(a->garc + k, y->nz->p + k, 1, K, a, ctx);
    for (j = 0; j < a->nr && ok; j++)
    {
        fmpq_mpoly_struct f[2], e[2];
        slong yv = y->rel_var[j];

        fmpq_mpoly_init(f + 0, ctx);
        fmpq_mpoly_init(f + 1, ctx);
        fmpq_mpoly_set(f + 0, y->rel_num->p + j, ctx);
        fmpq_mpoly_set(f + 1, y->rel_den->p + j, ctx);
        fmpq_mpoly_init(e + 0, a->big);
        fmpq_mpoly_init(e + 1, a->big);
        along_arc(e, f, 2, K, a, ctx);
        /* N - y* D, y* = xnum/xden on X (cleared) or x_yv */
        if (a->xrel[yv] >= 0)
        {
            fmpq_mpoly_mul(a->earc + j, e + 0, a->xden + yv, a->big);
            fmpq_mpoly_mul(r, e + 1, a->xnum + yv, a->big);
        }
        else
        {
            fmpq_mpoly_set(a->earc + j, e + 0, a->big);
            fmpq_mpoly_gen(r, yv, a->big);
            fmpq_mpoly_mul(r, r, e + 1, a->big);
        }
        fmpq_mpoly_sub(a->earc + j, a->earc + j, r, a->big);
        fmpq_mpoly_clear(f + 0, ctx);
        fmpq_mpoly_clear(f + 1, ctx);
        fmpq_mpoly_clear(e + 0, a->big);
        fmpq_mpoly_clear(e + 1, a->big);
    }
    fmpq_mpoly_clear(r, a->big);
    return ok;
}

static void arc_clear(arc_struct * a)
{
    slong j;
    for (j = 0; j < a->n; j++)
    {
        fmpq_mpoly_clear(a->shift + j, a->big);
        fmpq_mpoly_clear(a->xnum + j, a->big);
        fmpq_mpoly_clear(a->xden + j, a->big);
    }
    for (j = 0; j < a->ng; j++)
        fmpq_mpoly_clear(a->garc + j, a->big);
    for (j = 0; j < a->nr; j++)
        fmpq_mpoly_clear(a->earc + j, a->big);
    free(a->moves);
    free(a->shift);
    free(a->xnum);
    free(a->xden);
    free(a->xrel);
    free(a->garc);
    free(a->gen);
    free(a->earc);
    free(a->mult);
    orb_branch_clear(a->xtri, a->big);
    fmpq_mpoly_ctx_clear(a->big);
}

/* Adds the coefficients of t^lo .. t^hi of f as equations to S; returns
   0 if one of them is a nonzero constant (no arc). */
static int add_coeffs(orb_polysys_t S, const fmpq_mpoly_t f, slong lo,
                      slong hi, const char * origin, arc_struct * a)
{
    fmpq_mpoly_t c;
    slong k;
    int ok = 1;
    fmpq_mpoly_init(c, a->big);
    for (k = lo; k <= hi && ok; k++)
        if (coeff_t(c, f, k, a))
        {
            if (fmpq_mpoly_is_fmpq(c, a->big))
                ok = 0;
            else
                orb_polysys_add_eq(S, c, origin);
        }
    fmpq_mpoly_clear(c, a->big);
    return ok;
}

/* Sets r to the value at pt of the partial derivative in x_k of num/den;
   returns 0 if den vanishes at pt. */
static int eval_partial(fmpq_t r, const fmpq_mpoly_t num,
                        const fmpq_mpoly_t den, slong k, fmpq * const * pt,
                        const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t dn, dd;
    fmpq_t n0, d0, n1, d1;
    int ok;
    fmpq_mpoly_init(dn, ctx);
    fmpq_mpoly_init(dd, ctx);
    fmpq_init(n0); fmpq_init(d0); fmpq_init(n1); fmpq_init(d1);
    fmpq_mpoly_derivative(dn, num, k, ctx);
    fmpq_mpoly_derivative(dd, den, k, ctx);
    fmpq_mpoly_evaluate_all_fmpq(n0, num, pt, ctx);
    fmpq_mpoly_evaluate_all_fmpq(d0, den, pt, ctx);
    fmpq_mpoly_evaluate_all_fmpq(n1, dn, pt, ctx);
    fmpq_mpoly_evaluate_all_fmpq(d1, dd, pt, ctx);
    ok = !fmpq_is_zero(d0);
    if (ok)
    {
        /* (n1 d0 - n0 d1) / d0^2 */
        fmpq_mul(n1, n1, d0);
        fmpq_mul(n0, n0, d1);
        fmpq_sub(r, n1, n0);
        fmpq_mul(d0, d0, d0);
        fmpq_div(r, r, d0);
    }
    fmpq_clear(n0); fmpq_clear(d0); fmpq_clear(n1); fmpq_clear(d1);
    fmpq_mpoly_clear(dn, ctx);
    fmpq_mpoly_clear(dd, ctx);
    return ok;
}

/* Returns 1 if B (no triangular relations) maps onto a dense subset of
   the space of the free unknowns of X (none triangular): the Jacobian of
   the map, at some rational point of B, has full rank.  The rank at a
   point is at most the generic rank, so full rank there proves it. */
static int jacobian_full_rank(const orb_branch_t B, const orb_branch_t x,
                              arc_struct * a)
{
    slong N = 3 * a->n + 1, nw = 0, j, k, row, col, try;
    slong * w = malloc(sizeof(slong) * N), * f = malloc(sizeof(slong) * N);
    slong nf = 0;
    fmpq * pt = _fmpq_vec_init(N);
    fmpq ** ptr = malloc(sizeof(fmpq *) * N);
    flint_rand_t st;
    int full = 0;

    for (j = 0; j < a->n; j++)
        if (!orb_branch_is_dependent(x, j))
            w[nw++] = j;
    for (j = 0; j < N; j++)
    {
        ptr[j] = pt + j;
        if (!orb_branch_is_dependent(B, j))
            f[nf++] = j;
    }
    flint_randinit(st);
    for (try = 0; try < 8 && !full && nw <= nf; try++)
    {
        fmpq_mat_t J;
        fmpq_t val;
        int ok = 1;
        for (j = 0; j < N; j++)
            fmpq_set_si(pt + j, (slong) n_randint(st, 199) - 99,
                        1 + n_randint(st, 7));
        for (k = 0; k < B->nz->len && ok; k++)
        {
            fmpq_init(val);
            fmpq_mpoly_evaluate_all_fmpq(val, B->nz->p + k, ptr, a->big);
            ok = !fmpq_is_zero(val);
            fmpq_clear(val);
        }
        if (!ok)
            continue;
        fmpq_mat_init(J, nw, nf);
        fmpq_init(val);
        for (row = 0; row < nw && ok; row++)
        {
            slong i = orb_branch_rel_index(B, w[row]);
            for (col = 0; col < nf && ok; col++)
            {
                if (i >= 0)
                    ok = eval_partial(val, B->rel_num->p + i,
                                      B->rel_den->p + i, f[col], ptr,
                                      a->big);
                else
                    fmpq_set_si(val, f[col] == w[row], 1);
                fmpq_set(fmpq_mat_entry(J, row, col), val);
            }
        }
        if (ok)
            full = (fmpq_mat_rref(J, J) == nw);
        fmpq_clear(val);
        fmpq_mat_clear(J);
    }
    flint_randclear(st);
    _fmpq_vec_clear(pt, N);
    free(ptr);
    free(w);
    free(f);
    return full;
}

/* Returns 1 if the closed branch B of the arc system projects onto a dense
   subset of X (see the head of the file). */
static int dominates(const orb_branch_t B, const orb_branch_t x,
                     arc_struct * a)
{
    slong j, k, ntri = 0;
    for (j = 0; j < a->n; j++)
        if (!orb_branch_is_dependent(x, j) && orb_branch_is_dependent(B, j))
            return B->tri->len == 0 && x->tri->len == 0
                   && jacobian_full_rank(B, x, a);
    for (k = 0; k < B->tri->len; k++)
    {
        if (B->tri_var[k] >= a->n)
            continue;
        for (j = a->n; j < 3 * a->n + 1; j++)
            if (fmpq_mpoly_degree_si(B->tri->p + k, j, a->big) > 0)
                return 0;
        ntri++;
    }
    return ntri == x->tri->len;
}

/* Returns 1 if an arc with the orders ord[] of the factors of Y exists. */
static int try_orders(arc_struct * a, const slong * ord,
                      const orb_branch_t x, const fmpq_mpoly_ctx_t ctx)
{
    orb_polysys_t S;
    slong N = 3 * a->n + 1, j, k;
    char ** names = malloc(sizeof(char *) * N);
    fmpq_mpoly_t r, c;
    int ok = 1, found = 0;

    for (j = 0; j < N; j++)
    {
        names[j] = malloc(24);
        if (j < 3 * a->n)
            sprintf(names[j], "%c%ld", "xvw"[j / a->n], (long) (j % a->n));
        else
            sprintf(names[j], "t");
    }
    orb_polysys_init(S, N, (const char * const *) names);
    for (j = 0; j < N; j++)
        free(names[j]);
    free(names);

    fmpq_mpoly_init(r, a->big);
    fmpq_mpoly_init(c, a->big);
    for (j = 0; j < a->xtri->tri->len; j++)
        orb_polysys_add_eq(S, a->xtri->tri->p + j, "triangular relation of X");
    for (j = 0; j < x->nz->len; j++)
    {
        to_big(r, x->nz->p + j, a, ctx);
        orb_polysys_add_nonzero(S, r, "nonzero on X");
    }
    for (k = 0; k < a->ng && ok; k++)
    {
        ok = add_coeffs(S, a->garc + k, a->gen[k], ord[k] - 1,
                        "order of a factor of Y", a);
        if (ok && coeff_t(c, a->garc + k, ord[k], a))
            orb_polysys_add_nonzero(S, c, "order of a factor of Y");
        else
            ok = 0;
    }
    for (j = 0; j < a->nr && ok; j++)
    {
        slong b = 0;
        for (k = 0; k < a->ng; k++)
            b += a->mult[j * a->ng + k] * ord[k];
        ok = add_coeffs(S, a->earc + j, 0, b, "limit of a relation of Y", a);
    }
    if (ok)
    {
        orb_solve_result_t res;
        orb_solve_opts_t opts;
        orb_solve_opts_init(opts);
        opts->max_steps = ARC_MAX_STEPS;
        opts->max_branches = ARC_MAX_BRANCHES;
        opts->containment = ORB_CONTAIN_SET;
        opts->threads = 1;     /* capped: keep the open set fixed */
        orb_solve_result_init(res, S);
        orb_solve(res, S, opts);
        for (j = 0; j < res->len && !found; j++)
            if (!res->b[j].open)
                found = dominates(res->b + j, x, a);
        orb_solve_result_clear(res);
    }
    fmpq_mpoly_clear(r, a->big);
    fmpq_mpoly_clear(c, a->big);
    orb_polysys_clear(S);
    return found;
}

int orb_branch_in_closure_by_arc(const orb_branch_t x, const orb_branch_t y,
                                 const fmpq_mpoly_ctx_t ctx)
{
    arc_struct a;
    slong k, nv = 0, * van, * ord;
    ulong s, nsub;
    int found = 0;

    /* with two or more triangular relations X may be reducible over Q
       (x^2 = 2, y^2 = 2 is x = y or x = -y), and an arc to one part
       would not reach the other */
    if (x->open || y->open || orb_branch_dim(x) >= orb_branch_dim(y)
            || x->tri->len > 1)
        return 0;
    if (!arc_init(&a, x, y, ctx))
    {
        arc_clear(&a);
        return 0;
    }
    van = malloc(sizeof(slong) * (a.ng + 1));
    ord = malloc(sizeof(slong) * (a.ng + 1));
    for (k = 0; k < a.ng; k++)
        if (a.gen[k] > 0)
            van[nv++] = k;
    /* all subsets of the vanishing factors raised by one, or (many of
       them) none and each one alone */
    nsub = nv <= ARC_ALL_SUBSETS ? UWORD(1) << nv : (ulong) nv + 1;
    for (s = 0; s < nsub && !found; s++)
    {
        for (k = 0; k < a.ng; k++)
            ord[k] = a.gen[k];
        for (k = 0; k < nv; k++)
            if (nv <= ARC_ALL_SUBSETS ? (s >> k) & 1 : s == (ulong) k + 1)
                ord[van[k]]++;
        found = try_orders(&a, ord, x, ctx);
    }
    free(van);
    free(ord);
    arc_clear(&a);
    return found;
}
