/*
    solve_work.h: the solver's work list of open branches, worked on by
    one or more threads (internal to orb_solve).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef ORB_SOLVE_WORK_H
#define ORB_SOLVE_WORK_H

#include <stdio.h>
#include <pthread.h>
#include "solve.h"

/* A stack of branches (pushing moves the struct: the source is no longer
   to be cleared). */
typedef struct
{
    orb_branch_struct * b;
    slong len, alloc;
}
orb_solve_items_struct;

typedef struct
{
    pthread_mutex_t lock;
    pthread_cond_t cond;
    orb_solve_items_struct todo;        /* a stack: the last is taken */
    orb_solve_items_struct closed;      /* solved branches, ids set */
    orb_solve_result_struct * res;      /* names and context only */
    slong steps, max_steps, max_branches;
    slong busy;                         /* branches being processed */
    int stop;
    const char * limit_what;            /* the limit hit, or NULL */
    double max_ms;                      /* wall time; 0: none */
    FILE * progress;                    /* or NULL */
    slong nthreads, started;            /* workers wanted, others started */
    pthread_t * th;
    double start_ms, last_ms;
}
orb_solve_work_struct;

/* Appends b (moved: the caller no longer clears it). */
void orb_solve_items_push(orb_solve_items_struct * s, orb_branch_t b);

/* Runs nthreads workers (the caller being one) on w->todo until it is
   empty, or until w->max_steps steps, w->max_branches branches or
   w->max_ms milliseconds (checked before each step; w->limit_what
   is then set, and every unfinished branch is back on
   w->todo).  The other workers start once the list holds two branches
   and the run has lasted 20 ms.
   Each step is the one of a single worker; closed branches are appended to
   w->closed in no particular order. */
void orb_solve_work_run(orb_solve_work_struct * w, slong nthreads);

/* Runs fn(arg) on nthreads threads at once, the caller being one of them
   (the only one if nthreads <= 1 or no thread can be started), and
   returns when all have returned.  Each started thread frees FLINT's
   caches of its own before it ends. */
void orb_solve_parallel(void * (* fn)(void *), void * arg, slong nthreads);

#endif
