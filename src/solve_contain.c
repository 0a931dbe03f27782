/*
    solve_contain.c: exact back-substitution into a branch and the
    redundancy check between branches.

    What "contained" means.  For a closed branch Y write
      U(Y) = { relations x_i = num_i/den_i hold, T_j = 0 for all j,
               every den_i != 0, every initial of T_j != 0 },
    so that Y = U(Y) minus the zeros of the other nonzero conditions.
    A polynomial "vanishes on X" if it reduces to 0 on X (substitute the
    relations of X, pseudo-reduce by the triangular relations of X).

    X lies generically in Y (ORB_CONTAIN_SET) if every relation
    den_i x_i - num_i and every T_j of Y vanishes on X and no nonzero
    condition of Y vanishes on X: the generic point of X is a point of Y.

    X lies in the closure of Y (ORB_CONTAIN_CLOSURE) if the relations and
    triangular relations of Y vanish on X and no den_i and no initial of
    Y vanishes on X: the generic point of X is in U(Y).  U(Y) lies in the
    closure of Y because the remaining nonzero conditions of Y only remove
    a nowhere dense subset of U(Y) (Y is parametrised by its free unknowns
    over the open set where the denominators and initials do not vanish;
    with triangular relations this assumes, as the solver checks by
    pseudo-reduction, that no condition vanishes on a whole component).
    When a denominator of Y vanishes on X (e.g. X = {a = 0, b = 0} next
    to Y = {x = -b/a}) the generic point of X is not in U(Y); it may still
    be a limit of points of Y, and solve_arc.c looks for an arc of Y
    ending there (here a = t, b = -x t): X then lies in the closure of Y
    (ORB_CONTAIN_BY_ARC).  The whole test is sufficient, not necessary: a
    branch not shown contained is kept, as a special branch.

    A closed branch is redundant if it is contained (in Y, or in U(Y)) in
    a branch Y of larger or equal dimension listed before it (branches
    sorted by decreasing dimension, then fewer conditions, then id); equal
    dimension and containment means both have the same closure (a
    duplicate).  Removing it does not change the closure of the union of
    the branches, and every point of it is still described by the
    relations of Y.  A branch shown in the closure of Y by an arc only is
    not removed: the relations of Y do not describe its points (a
    denominator vanishes there).  It is kept and marked with the id of Y
    (limit_of): not an irreducible component of the solution set, but a
    family of special members of one.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include <pthread.h>
#include "solve.h"
#include "solve_work.h"

/* r = f on b: relations substituted, reduced by the triangular set. */
static void on_branch(fmpq_mpoly_t r, const fmpq_mpoly_t f,
                      const orb_branch_t b, const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    fmpq_mpoly_set(r, f, ctx);
    for (i = 0; i < b->nrel; i++)
        orb_solve_subst(r, r, b->rel_var[i], b->rel_num->p + i,
                        b->rel_den->p + i, ctx);
    orb_branch_reduce(r, r, b, ctx);
}

int orb_branch_check(const orb_branch_t b, const fmpq_mpoly_struct * p,
                     slong n, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t r;
    slong i;
    int ok = 1;
    fmpq_mpoly_init(r, ctx);
    for (i = 0; i < n && ok; i++)
    {
        on_branch(r, p + i, b, ctx);
        ok = fmpq_mpoly_is_zero(r, ctx);
    }
    fmpq_mpoly_clear(r, ctx);
    return ok;
}

/* Returns 1 if g does not vanish on b. */
static int nonvanishing(const orb_branch_t b, const fmpq_mpoly_t g,
                        const fmpq_mpoly_ctx_t ctx)
{
    return !orb_branch_check(b, g, 1, ctx);
}

/* Returns the indices of the relations of y, shortest (numerator plus
   denominator) first (free with flint_free). */
static slong * relations_by_size(const orb_branch_t y,
                                 const fmpq_mpoly_ctx_t ctx)
{
    slong n = y->nrel, i, j, t;
    slong * ord = flint_malloc(sizeof(slong) * (n > 0 ? n : 1));
    slong * len = flint_malloc(sizeof(slong) * (n > 0 ? n : 1));
    for (i = 0; i < n; i++)
    {
        ord[i] = i;
        len[i] = fmpq_mpoly_length(y->rel_num->p + i, ctx)
                 + fmpq_mpoly_length(y->rel_den->p + i, ctx);
    }
    /* insertion sort, stable: n is the number of unknowns */
    for (i = 1; i < n; i++)
        for (j = i; j > 0 && len[ord[j - 1]] > len[ord[j]]; j--)
        {
            t = ord[j];
            ord[j] = ord[j - 1];
            ord[j - 1] = t;
        }
    flint_free(len);
    return ord;
}

/* orb_branch_contained, with the arc test only if arcs is set. */
static int contained(const orb_branch_t x, const orb_branch_t y, int mode,
                     int arcs, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t r, I;
    slong i, d, * order;
    int ok = 1;

    if (mode == ORB_CONTAIN_NONE || x->open || y->open)
        return 0;
    fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_init(I, ctx);
    /* a conjunction: the triangular relations and the short relations
       first, as they are the quickest to fail */
    ok = orb_branch_check(x, y->tri->p, y->tri->len, ctx);
    order = relations_by_size(y, ctx);
    for (i = 0; i < y->nrel && ok; i++)
    {
        slong k = order[i];
        fmpq_mpoly_gen(r, y->rel_var[k], ctx);
        fmpq_mpoly_mul(r, r, y->rel_den->p + k, ctx);
        fmpq_mpoly_sub(r, r, y->rel_num->p + k, ctx);
        ok = orb_branch_check(x, r, 1, ctx);
    }
    flint_free(order);
    if (ok && mode == ORB_CONTAIN_SET)
    {
        for (i = 0; i < y->nz->len && ok; i++)
            ok = nonvanishing(x, y->nz->p + i, ctx);
    }
    else if (ok)
    {
        int dens = 1;
        for (i = 0; i < y->nrel && dens; i++)
            dens = nonvanishing(x, y->rel_den->p + i, ctx);
        for (i = 0; i < y->tri->len && ok; i++)
        {
            slong v = y->tri_var[i];
            ulong e;
            d = fmpq_mpoly_degree_si(y->tri->p + i, v, ctx);
            e = d;
            fmpq_mpoly_get_coeff_vars_ui(I, y->tri->p + i, &v, &e, 1, ctx);
            ok = nonvanishing(x, I, ctx);
        }
        if (ok && !dens)
            ok = arcs && orb_branch_in_closure_by_arc(x, y, ctx)
                 ? ORB_CONTAIN_BY_ARC : 0;
    }
    fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_clear(I, ctx);
    return ok;
}

int orb_branch_contained(const orb_branch_t x, const orb_branch_t y,
                         int mode, const fmpq_mpoly_ctx_t ctx)
{
    return contained(x, y, mode, 1, ctx);
}

static int cmp_branch(const void * a, const void * b)
{
    const orb_branch_struct * x = a, * y = b;
    slong dx = orb_branch_dim(x), dy = orb_branch_dim(y);
    if (dx != dy)
        return dx > dy ? -1 : 1;
    if (x->nz->len != y->nz->len)
        return x->nz->len < y->nz->len ? -1 : 1;
    return strcmp(x->id, y->id);
}

/* The redundancy checks of closed branch j against those before it:
   each j depends on the branches before it only (never on whether they
   are redundant themselves), so different j may be checked at once. */
static void check_one(orb_solve_result_t res, char * dead, slong j, int mode)
{
    slong i;
    for (i = 0; i < j && !dead[j]; i++)
    {
        /* once a limit, only a plain containment changes anything */
        int r = contained(res->b + j, res->b + i, mode,
                          res->b[j].limit_of[0] == '\0', res->ctx);
        if (r == ORB_CONTAIN_BY_ARC)
            memcpy(res->b[j].limit_of, res->b[i].id,
                   sizeof(res->b[j].limit_of));
        else if (r)
            dead[j] = 1;
    }
}

typedef struct
{
    orb_solve_result_struct * res;
    char * dead;
    slong n, next;
    int mode;
    pthread_mutex_t lock;
}
checks_struct;

static void * checker(void * arg)
{
    checks_struct * c = arg;
    slong j;
    for (;;)
    {
        pthread_mutex_lock(&c->lock);
        j = c->next < c->n ? c->next++ : -1;
        pthread_mutex_unlock(&c->lock);
        if (j < 0)
            break;
        check_one(c->res, c->dead, j, c->mode);
    }
    return NULL;
}

slong orb_solve_remove_redundant(orb_solve_result_t res, int mode,
                                 slong threads)
{
    slong n = res->len - res->nopen, i, k, removed = 0;
    checks_struct c;

    if (n > 1)
        qsort(res->b, n, sizeof(orb_branch_struct), cmp_branch);
    if (mode == ORB_CONTAIN_NONE || n < 2)
        return 0;
    c.res = res;
    c.dead = calloc(n, 1);
    c.n = n;
    c.next = 1;
    c.mode = mode;
    pthread_mutex_init(&c.lock, NULL);
    /* a few branches are checked faster than threads start */
    orb_solve_parallel(checker, &c, n < 8 ? 1 : FLINT_MIN(threads, n - 1));
    pthread_mutex_destroy(&c.lock);
    for (i = k = 0; i < res->len; i++)
    {
        if (i < n && c.dead[i])
        {
            orb_branch_clear(res->b + i, res->ctx);
            removed++;
        }
        else
            res->b[k++] = res->b[i];
    }
    res->len = k;
    res->nlimit = 0;
    for (i = 0; i < res->len; i++)
        res->nlimit += (!res->b[i].open && res->b[i].limit_of[0] != '\0');
    free(c.dead);
    return removed;
}
