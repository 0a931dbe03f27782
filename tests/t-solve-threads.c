/*
    t-solve-threads.c: the solver's result does not depend on the number
    of worker threads.

    1. Random systems (products of random sparse polynomials, seed
       printed) and the degree-1 ansatz on the heavy gyrostat are solved
       with 1, 2 and 3 workers: the branches (ids, open flags, limit_of),
       their order, the number of steps and of redundant branches must be
       the same; so must the branches marked as limits of others by an
       arc, on a system that has them.
    2. With a step limit, several workers still take exactly that many
       steps and report the unfinished branches, open, at the end; a time
       limit stops a run too, and each names the limit hit.
*/
#include <string.h>
#include "polysys.h"
#include "solve.h"
#include "testutil.h"
#include "testderive.h"

static slong ncompared = 0;

/* Solves S with the given workers into res (initialised here). */
static int solve_with(orb_solve_result_t res, const orb_polysys_t S,
                      slong threads, slong max_steps)
{
    orb_solve_opts_t o;
    orb_solve_opts_init(o);
    o->threads = threads;
    if (max_steps > 0)
        o->max_steps = max_steps;
    orb_solve_result_init(res, S);
    return orb_solve(res, S, o);
}

static void print_ids(const char * tag, const orb_solve_result_t r)
{
    slong i;
    fprintf(stderr, "%s: %ld branches, %ld steps:", tag, (long) r->len,
            (long) r->steps);
    for (i = 0; i < r->len; i++)
        fprintf(stderr, " %s%s", r->b[i].id, r->b[i].open ? "(open)" : "");
    fprintf(stderr, "\n");
}

/* Fails unless the results are the same branch for branch. */
static void compare(const orb_solve_result_t a, const orb_solve_result_t b,
                    const char * what, slong threads)
{
    slong i;
    int same = a->len == b->len && a->steps == b->steps
               && a->status == b->status && a->nredundant == b->nredundant
               && a->nopen == b->nopen;
    for (i = 0; same && i < a->len; i++)
        same = strcmp(a->b[i].id, b->b[i].id) == 0
               && a->b[i].open == b->b[i].open
               && strcmp(a->b[i].limit_of, b->b[i].limit_of) == 0;
    if (!same)
    {
        print_ids("1 worker", a);
        print_ids("more workers", b);
        TEST_FAIL("%s: %ld workers give another result", what,
                  (long) threads);
    }
    ncompared++;
}

static void check_threads(const orb_polysys_t S, const char * what)
{
    orb_solve_result_t one, more;
    slong t;
    int st = solve_with(one, S, 1, 0);
    TEST_ASSERT(st == ORB_SOLVE_COMPLETE, "%s: not complete", what);
    for (t = 2; t <= 3; t++)
    {
        solve_with(more, S, t, 0);
        compare(one, more, what, t);
        orb_solve_result_clear(more);
    }
    orb_solve_result_clear(one);
}

/* Random systems in 4 unknowns: each equation a product of two random
   polynomials (up to 3 terms, exponents below 3, small coefficients). */
static void check_random(flint_rand_t state, slong iters)
{
    static const char * names[] = { "x1", "x2", "x3", "x4" };
    slong it, i;
    for (it = 0; it < iters; it++)
    {
        orb_polysys_t S;
        fmpq_mpoly_t p, q;
        slong neq = 2 + n_randint(state, 3);
        char what[64];
        orb_polysys_init(S, 4, names);
        fmpq_mpoly_init(p, S->ctx);
        fmpq_mpoly_init(q, S->ctx);
        for (i = 0; i < neq; i++)
        {
            fmpq_mpoly_randtest_bound(p, state, 1 + n_randint(state, 3), 3,
                                      3, S->ctx);
            fmpq_mpoly_randtest_bound(q, state, 1 + n_randint(state, 3), 3,
                                      3, S->ctx);
            fmpq_mpoly_mul(p, p, q, S->ctx);
            if (!fmpq_mpoly_is_zero(p, S->ctx))
                orb_polysys_add_eq(S, p, "random");
        }
        snprintf(what, sizeof(what), "random system %ld", (long) it);
        check_threads(S, what);
        fmpq_mpoly_clear(p, S->ctx);
        fmpq_mpoly_clear(q, S->ctx);
        orb_polysys_clear(S);
    }
}

/* Derived systems with case trees of some size (the fluid one: about
   1200 steps, 8 branches). */
static void check_derived(void)
{
    orb_derived_t d;
    test_derive(d, NULL, "data/models/heavy-gyrostat.model",
                "A=1,B=1,C=17/10", "gamma3 = c0 + c1*gamma1");
    check_threads(d->sys, "heavy gyrostat, degree 1");
    orb_derived_clear(d);
    test_derive(d, NULL, NULL, "A=1,B=1,C=17/10", "gamma3 = c0 + c1*gamma1");
    check_threads(d->sys, "fluid model, degree 1");
    orb_derived_clear(d);
}

/* Branches in the closure of another by an arc only (a = b = 0 next to
   x = -b c/a, and the like), checked on several threads. */
static void check_arcs(void)
{
    static const char * names[] = { "a", "b", "c", "d", "x", "y" };
    static const char * eqs[] = { "a*x + b*c", "c*y + d*b" };
    orb_polysys_t S;
    orb_solve_result_t res;
    fmpq_mpoly_t p;
    slong i, nlimit = 0;
    orb_polysys_init(S, 6, names);
    fmpq_mpoly_init(p, S->ctx);
    for (i = 0; i < 2; i++)
    {
        TEST_ASSERT(fmpq_mpoly_set_str_pretty(p, eqs[i], names, S->ctx) == 0,
                    "cannot parse %s", eqs[i]);
        orb_polysys_add_eq(S, p, "arcs");
    }
    solve_with(res, S, 2, 0);
    for (i = 0; i < res->len; i++)
        nlimit += res->b[i].limit_of[0] != '\0';
    TEST_ASSERT(nlimit > 0 && nlimit == res->nlimit, "%ld branches marked"
                " as limits, %ld counted", (long) nlimit, (long) res->nlimit);
    orb_solve_result_clear(res);
    check_threads(S, "a*x + b*c, c*y + d*b");
    fmpq_mpoly_clear(p, S->ctx);
    orb_polysys_clear(S);
}

static void check_limit(void)
{
    orb_derived_t d;
    orb_solve_result_t res;
    slong i;
    test_derive(d, NULL, "data/models/heavy-gyrostat.model",
                "A=1,B=1,C=17/10", "gamma3 = c0 + c1*gamma1");
    TEST_ASSERT(solve_with(res, d->sys, 2, 40) == ORB_SOLVE_INCOMPLETE,
                "limit not reported");
    TEST_ASSERT(res->steps == 40, "%ld steps, not 40", (long) res->steps);
    TEST_ASSERT(res->limit != NULL && strcmp(res->limit, "step limit") == 0,
                "the limit is not named");
    TEST_ASSERT(res->nopen > 0, "no open branch kept");
    for (i = 0; i < res->len; i++)
        TEST_ASSERT(res->b[i].open == (i >= res->len - res->nopen),
                    "open branch %ld not at the end", (long) i);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    ncompared++;
}

/* A time limit far below the run's time stops it between steps. */
static void check_time_limit(void)
{
    orb_derived_t d;
    orb_solve_result_t res;
    orb_solve_opts_t o;
    test_derive(d, NULL, NULL, "A=1,B=1,C=17/10", "gamma3 = c0 + c1*gamma1");
    orb_solve_opts_init(o);
    o->threads = 2;
    o->max_seconds = 1e-3;
    orb_solve_result_init(res, d->sys);
    TEST_ASSERT(orb_solve(res, d->sys, o) == ORB_SOLVE_INCOMPLETE
                && res->limit != NULL
                && strcmp(res->limit, "time limit") == 0 && res->nopen > 0,
                "the time limit was not hit (%ld steps)", (long) res->steps);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    ncompared++;
}

int main(void)
{
    flint_rand_t state;
    unsigned long seed = test_seed("t-solve-threads");
    flint_randinit(state);
    flint_randseed(state, seed, seed ^ 0x2545f491UL);
    check_random(state, 40);
    check_derived();
    check_arcs();
    check_limit();
    check_time_limit();
    flint_randclear(state);
    flint_cleanup();
    printf("t-solve-threads: %ld comparisons pass\n", (long) ncompared);
    return 0;
}
