/*
    solve_work.c: the work list of open branches, shared by one or more
    worker threads.

    What happens to a branch depends on the branch only, so several
    workers close the same branches as a single one, in another order;
    orb_solve then sorts them into a canonical order (dimension, number of
    conditions, id) before the redundancy removal.  Two closed branches
    with the same id have the same canonical text, so which comes first
    does not matter.  So the result does not depend on the number of
    threads, as long as no limit is hit.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <pthread.h>
#include "solve_work.h"

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* A progress line at most once a second (the lock held). */
static void report(orb_solve_work_struct * w, int last)
{
    double t = now_ms();
    if (w->progress == NULL || (!last && t - w->last_ms < 1000))
        return;
    w->last_ms = t;
    fprintf(w->progress, "solve: %ld steps, %ld branches open, %ld closed"
            " (%.1f s)\n", (long) w->steps, (long) (w->todo.len + w->busy),
            (long) w->closed.len, (t - w->start_ms) * 1e-3);
    fflush(w->progress);
}

void orb_solve_items_push(orb_solve_items_struct * s, orb_branch_t b)
{
    if (s->len == s->alloc)
    {
        s->alloc = s->alloc ? 2 * s->alloc : 16;
        s->b = realloc(s->b, sizeof(orb_branch_struct) * s->alloc);
    }
    s->b[s->len++] = *b;
}

/* The factor split of  f_1 ... f_k = 0 :  f_1 = 0 | f_1 != 0, f_2 = 0 |
   ... | f_1 ... f_{k-1} != 0, f_k = 0 .  The cases are disjoint and
   their union is the solution set.  Pushed last case first, so that the
   first case is worked on first. */
static void push_factor_split(orb_solve_items_struct * out,
                              const orb_branch_t b,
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
        orb_solve_items_push(out, c);
    }
}

/* One step on b (which is consumed): the branches it leads to are pushed
   onto out, the one to work on first last; a solved b is kept, with its
   id set, and 1 returned. */
static int process(orb_solve_items_struct * out, orb_branch_t b,
                   orb_solve_pvec_t fac, const orb_solve_work_struct * w)
{
    const fmpq_mpoly_ctx_struct * ctx = w->res->ctx;
    orb_branch_t alt;
    int r = orb_solve_normalise(b, fac, ctx);

    if (r == ORB_NORM_DEAD)
    {
        orb_branch_clear(b, ctx);
        return 0;
    }
    if (r == ORB_NORM_SPLIT)
    {
        push_factor_split(out, b, fac, ctx);
        orb_solve_pvec_clear(fac, ctx);
        orb_branch_clear(b, ctx);
        return 0;
    }
    if (b->eqs->len == 0)
    {
        b->open = 0;
        orb_branch_set_id(b, (const char * const *) w->res->names, ctx);
        return 1;
    }
    orb_branch_init(alt, b->nvars);
    r = orb_solve_step(b, alt, ctx);
    if (r & ORB_STEP_ALT)
        orb_solve_items_push(out, alt);
    else
        orb_branch_clear(alt, ctx);
    if (r & ORB_STEP_ALIVE)
        orb_solve_items_push(out, b);
    else
        orb_branch_clear(b, ctx);
    return 0;
}

#define SPAWN_MS 20

static void * worker(void * arg);

static void * worker_thread(void * arg)
{
    worker(arg);
    flint_cleanup();
    return NULL;
}

/* Starts the other workers (the lock held): only once the list holds two
   branches and the run has lasted SPAWN_MS, so that a small system is
   solved without them (waking them costs more than they save there). */
static void spawn(orb_solve_work_struct * w)
{
    while (w->started + 1 < w->nthreads
           && pthread_create(w->th + w->started, NULL, worker_thread, w)
              == 0)
        w->started++;
    w->nthreads = w->started + 1;     /* no second try if one failed */
}

/* The worker loop: pop a branch, process it without the lock, push what
   it leads to.  Ends when the list is empty and no worker holds a branch
   (everything is done), or when a limit is hit (then the branches left
   stay on the list, and those being processed are pushed back as they
   come). */
static void * worker(void * arg)
{
    orb_solve_work_struct * w = arg;
    const fmpq_mpoly_ctx_struct * ctx = w->res->ctx;
    orb_solve_items_struct out = { NULL, 0, 0 };
    orb_solve_pvec_t fac;
    orb_branch_t b;
    slong i;
    int closed;

    orb_solve_pvec_init(fac);
    pthread_mutex_lock(&w->lock);
    for (;;)
    {
        if (w->stop)
            break;
        if (w->todo.len == 0)
        {
            if (w->busy == 0)
                break;
            pthread_cond_wait(&w->cond, &w->lock);
            continue;
        }
        if (w->steps >= w->max_steps)
            w->limit_what = "step limit";
        else if (w->todo.len + w->busy + w->closed.len > w->max_branches)
            w->limit_what = "branch limit";
        else if (w->max_ms > 0 && now_ms() - w->start_ms >= w->max_ms)
            w->limit_what = "time limit";
        if (w->limit_what != NULL)
        {
            w->stop = 1;
            break;
        }
        w->steps++;
        *b = w->todo.b[--w->todo.len];
        w->busy++;
        pthread_mutex_unlock(&w->lock);

        out.len = 0;
        closed = process(&out, b, fac, w);

        pthread_mutex_lock(&w->lock);
        if (closed)
            orb_solve_items_push(&w->closed, b);
        for (i = 0; i < out.len; i++)
            orb_solve_items_push(&w->todo, out.b + i);
        w->busy--;
        if (w->started + 1 < w->nthreads && w->todo.len >= 2
            && now_ms() - w->start_ms >= SPAWN_MS)
            spawn(w);
        report(w, 0);
        pthread_cond_broadcast(&w->cond);
    }
    pthread_cond_broadcast(&w->cond);
    pthread_mutex_unlock(&w->lock);
    free(out.b);
    orb_solve_pvec_clear(fac, ctx);
    return NULL;
}

typedef struct
{
    void * (* fn)(void *);
    void * arg;
}
task_struct;

static void * task_thread(void * arg)
{
    task_struct * t = arg;
    t->fn(t->arg);
    flint_cleanup();
    return NULL;
}

void orb_solve_parallel(void * (* fn)(void *), void * arg, slong nthreads)
{
    task_struct t;
    pthread_t * th;
    slong i, started = 0;
    t.fn = fn;
    t.arg = arg;
    th = malloc(sizeof(pthread_t) * (nthreads > 1 ? nthreads - 1 : 1));
    for (i = 0; i + 1 < nthreads; i++)
        if (pthread_create(th + started, NULL, task_thread, &t) == 0)
            started++;
    fn(arg);
    for (i = 0; i < started; i++)
        pthread_join(th[i], NULL);
    free(th);
}

void orb_solve_work_run(orb_solve_work_struct * w, slong nthreads)
{
    slong i;
    pthread_mutex_init(&w->lock, NULL);
    pthread_cond_init(&w->cond, NULL);
    w->busy = 0;
    w->stop = 0;
    w->limit_what = NULL;
    w->start_ms = w->last_ms = now_ms();
    w->nthreads = nthreads > 1 ? nthreads : 1;
    w->started = 0;
    w->th = malloc(sizeof(pthread_t) * w->nthreads);
    worker(w);
    for (i = 0; i < w->started; i++)
        pthread_join(w->th[i], NULL);
    free(w->th);
    if (w->start_ms + 1000 < now_ms())
        report(w, 1);
    pthread_cond_destroy(&w->cond);
    pthread_mutex_destroy(&w->lock);
}
