/*
    solve.c: the driver of the exact solver: a work list of open branches,
    each step normalising a branch, splitting it by the factors of an
    equation, or eliminating one unknown.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include "solve.h"

void orb_solve_opts_init(orb_solve_opts_t opts)
{
    opts->max_branches = 10000;
    opts->max_steps = 100000;
    opts->containment = ORB_CONTAIN_CLOSURE;
}

void orb_solve_result_init(orb_solve_result_t res, const orb_polysys_t S)
{
    slong i;
    res->nvars = S->nvars;
    res->names = malloc(sizeof(char *) * (S->nvars > 0 ? S->nvars : 1));
    for (i = 0; i < S->nvars; i++)
    {
        size_t n = strlen(S->names[i]) + 1;
        res->names[i] = malloc(n);
        memcpy(res->names[i], S->names[i], n);
    }
    fmpq_mpoly_ctx_init(res->ctx, S->nvars > 0 ? S->nvars : 1,
                        S->ctx->zctx->minfo->ord);
    res->len = res->alloc = 0;
    res->b = NULL;
    res->nopen = 0;
    res->status = ORB_SOLVE_COMPLETE;
    res->steps = 0;
    res->nredundant = 0;
    res->nlimit = 0;
}

void orb_solve_result_clear(orb_solve_result_t res)
{
    slong i;
    for (i = 0; i < res->len; i++)
        orb_branch_clear(res->b + i, res->ctx);
    free(res->b);
    for (i = 0; i < res->nvars; i++)
        free(res->names[i]);
    free(res->names);
    fmpq_mpoly_ctx_clear(res->ctx);
}

/* A stack of branches; pushing moves the struct (the source is no longer
   to be cleared). */
typedef struct
{
    orb_branch_struct * b;
    slong len, alloc;
}
stack_struct;

static void stack_push(stack_struct * s, orb_branch_t b)
{
    if (s->len == s->alloc)
    {
        s->alloc = s->alloc ? 2 * s->alloc : 16;
        s->b = realloc(s->b, sizeof(orb_branch_struct) * s->alloc);
    }
    s->b[s->len++] = *b;
}

static void result_push(orb_solve_result_t res, orb_branch_t b)
{
    stack_struct s;
    s.b = res->b;
    s.len = res->len;
    s.alloc = res->alloc;
    orb_branch_set_id(b, (const char * const *) res->names, res->ctx);
    stack_push(&s, b);
    res->b = s.b;
    res->len = s.len;
    res->alloc = s.alloc;
}

/* The factor split of  f_1 ... f_k = 0 :  f_1 = 0 | f_1 != 0, f_2 = 0 |
   ... | f_1 ... f_{k-1} != 0, f_k = 0 .  The cases are disjoint and
   their union is the solution set.  Pushed last case first, so that the
   first case is worked on first. */
static void push_factor_split(stack_struct * st, orb_branch_t b,
                              const orb_solve_pvec_t fac,
                              const fmpq_mpoly_ctx_t ctx)
{
    slong i, j;
    for (i = fac->len - 1; i >= 0; i--)
    {
        orb_branch_t c;
        orb_branch_init(c, b->nvars);
        orb_branch_set(c, b, ctx);
        for (j = 0; j < i; j++)
            orb_branch_add_nonzero(c, fac->p + j, ctx);
        orb_solve_pvec_push(c->eqs, fac->p + i, ctx);
        stack_push(st, c);
    }
}

int orb_solve(orb_solve_result_t res, const orb_polysys_t S,
              const orb_solve_opts_t opts)
{
    orb_solve_opts_t def;
    const fmpq_mpoly_ctx_struct * ctx = res->ctx;
    stack_struct st = { NULL, 0, 0 };
    orb_solve_pvec_t fac;
    orb_branch_t b;
    slong i, nclosed = 0;
    int alive = 1;

    if (opts == NULL)
    {
        orb_solve_opts_init(def);
        opts = def;
    }
    orb_solve_pvec_init(fac);
    orb_solve_factor_cache_start(ctx);

    orb_branch_init(b, S->nvars);
    for (i = 0; i < S->neqs; i++)
        if (!fmpq_mpoly_is_zero(S->eqs + i, ctx))
            orb_solve_pvec_push(b->eqs, S->eqs + i, ctx);
    for (i = 0; i < S->nnonzero && alive; i++)
        alive = orb_branch_add_nonzero(b, S->nonzero + i, ctx);
    if (alive)
        stack_push(&st, b);
    else
        orb_branch_clear(b, ctx);

    while (st.len > 0)
    {
        int r;
        if (res->steps >= opts->max_steps
                || st.len + nclosed > opts->max_branches)
        {
            res->status = ORB_SOLVE_INCOMPLETE;
            break;
        }
        res->steps++;
        *b = st.b[--st.len];
        r = orb_solve_normalise(b, fac, ctx);
        if (r == ORB_NORM_DEAD)
        {
            orb_branch_clear(b, ctx);
            continue;
        }
        if (r == ORB_NORM_SPLIT)
        {
            push_factor_split(&st, b, fac, ctx);
            orb_solve_pvec_clear(fac, ctx);
            orb_branch_clear(b, ctx);
            continue;
        }
        if (b->eqs->len == 0)
        {
            b->open = 0;
            result_push(res, b);
            nclosed++;
            continue;
        }
        {
            orb_branch_t alt;
            orb_branch_init(alt, b->nvars);
            r = orb_solve_step(b, alt, ctx);
            if (r & ORB_STEP_ALT)
                stack_push(&st, alt);
            else
                orb_branch_clear(alt, ctx);
            if (r & ORB_STEP_ALIVE)
                stack_push(&st, b);
            else
                orb_branch_clear(b, ctx);
        }
    }

    res->nredundant = orb_solve_remove_redundant(res, opts->containment);

    /* unfinished branches are reported, never dropped */
    for (i = 0; i < st.len; i++)
    {
        st.b[i].open = 1;
        result_push(res, st.b + i);
        res->nopen++;
    }
    free(st.b);
    orb_solve_pvec_clear(fac, ctx);
    orb_solve_factor_cache_stop();
    return res->status;
}
