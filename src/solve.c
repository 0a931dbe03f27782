/*
    solve.c: the driver of the exact solver: a work list of open branches,
    each step normalising a branch, splitting it by the factors of an
    equation, or eliminating one unknown.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "solve.h"
#include "solve_work.h"

void orb_solve_opts_init(orb_solve_opts_t opts)
{
    opts->max_branches = 10000;
    opts->max_steps = 100000;
    opts->containment = ORB_CONTAIN_CLOSURE;
    opts->threads = orb_solve_default_threads();
    opts->progress = NULL;
    opts->max_seconds = 0;
}

int orb_solve_threads_parse(slong * n, const char * text)
{
    char * end;
    long v;
    if (text == NULL || *text == '\0')
        return 0;
    v = strtol(text, &end, 10);
    if (*end != '\0' || v < 1 || v > ORB_SOLVE_MAX_THREADS)
        return 0;
    *n = v;
    return 1;
}

slong orb_solve_default_threads(void)
{
    slong t;
    long n;
    if (orb_solve_threads_parse(&t, getenv("ORBITAL_THREADS")))
        return t;
    n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > ORB_SOLVE_MAX_THREADS ? ORB_SOLVE_MAX_THREADS : n;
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
    res->limit = NULL;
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

static void result_push(orb_solve_result_t res, orb_branch_t b)
{
    if (res->len == res->alloc)
    {
        res->alloc = res->alloc ? 2 * res->alloc : 16;
        res->b = realloc(res->b, sizeof(orb_branch_struct) * res->alloc);
    }
    res->b[res->len++] = *b;
}

int orb_solve(orb_solve_result_t res, const orb_polysys_t S,
              const orb_solve_opts_t opts)
{
    orb_solve_opts_t def;
    const fmpq_mpoly_ctx_struct * ctx = res->ctx;
    orb_solve_work_struct w;
    orb_branch_t b;
    slong i;
    int alive = 1;

    if (opts == NULL)
    {
        orb_solve_opts_init(def);
        opts = def;
    }
    memset(&w, 0, sizeof(w));
    w.res = res;
    w.max_steps = opts->max_steps;
    w.max_branches = opts->max_branches;
    w.progress = opts->progress;
    w.max_ms = opts->max_seconds > 0 ? opts->max_seconds * 1e3 : 0;
    orb_solve_factor_cache_start(ctx);

    orb_branch_init(b, S->nvars);
    for (i = 0; i < S->neqs; i++)
        if (!fmpq_mpoly_is_zero(S->eqs + i, ctx))
            orb_solve_pvec_push(b->eqs, S->eqs + i, ctx);
    for (i = 0; i < S->nnonzero && alive; i++)
        alive = orb_branch_add_nonzero(b, S->nonzero + i, ctx);
    if (alive)
        orb_solve_items_push(&w.todo, b);
    else
        orb_branch_clear(b, ctx);

    orb_solve_work_run(&w, opts->threads);
    res->steps = w.steps;
    if (w.limit_what != NULL)
    {
        res->status = ORB_SOLVE_INCOMPLETE;
        res->limit = w.limit_what;
    }

    /* the closed branches in the order they came; the redundancy removal
       sorts them into its canonical order */
    for (i = 0; i < w.closed.len; i++)
        result_push(res, w.closed.b + i);
    free(w.closed.b);

    res->nredundant = orb_solve_remove_redundant(res, opts->containment,
                                                opts->threads);
    orb_solve_factor_cache_stop();

    /* unfinished branches are reported, never dropped */
    for (i = 0; i < w.todo.len; i++)
    {
        w.todo.b[i].open = 1;
        orb_branch_set_id(w.todo.b + i, (const char * const *) res->names,
                          ctx);
        result_push(res, w.todo.b + i);
        res->nopen++;
    }
    free(w.todo.b);
    return res->status;
}
