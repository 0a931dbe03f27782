/*
    t-model-declared.c: a model's declared parameters are unknowns like
    the 24.  tests/data/declared.model writes a coefficient q of its own
    where tests/data/declared-j33.model writes J33: for gamma3 = c and for
    gamma3 = c0 + c1*gamma1 the two derive the same system up to the name
    (every equation and nonzero condition, mapped q -> J33 and made monic,
    is one of the other's), and the solver finds the same number of
    branches.  With q given a value the declared model derives the system
    of declared-j33 with J33 given that value.
*/
#include <string.h>
#include "derive.h"
#include "solve.h"
#include "testutil.h"
#include "testderive.h"

/* Returns 1 if every polynomial of p[0..n) in S, renamed into T (q ->
   J33, other names kept) and made monic, is, made monic, one of
   t[0..nt). */
static int contained(const fmpq_mpoly_struct * p, slong n,
                     const orb_polysys_t S, const fmpq_mpoly_struct * t,
                     slong nt, const orb_polysys_t T)
{
    slong * map = malloc(sizeof(slong) * S->nvars), i, j;
    fmpq_mpoly_t x, y;
    int ok = 1;
    for (i = 0; i < S->nvars; i++)
    {
        map[i] = orb_polysys_var(T, strcmp(S->names[i], "q") == 0 ? "J33"
                                 : S->names[i]);
        TEST_ASSERT(map[i] >= 0, "%s has no counterpart", S->names[i]);
    }
    fmpq_mpoly_init(x, T->ctx);
    fmpq_mpoly_init(y, T->ctx);
    for (i = 0; i < n && ok; i++)
    {
        int found = 0;
        fmpq_mpoly_compose_fmpq_mpoly_gen(x, p + i, map, S->ctx, T->ctx);
        fmpq_mpoly_make_monic(x, x, T->ctx);
        for (j = 0; j < nt && !found; j++)
        {
            fmpq_mpoly_make_monic(y, t + j, T->ctx);
            found = fmpq_mpoly_equal(x, y, T->ctx);
        }
        ok = found;
    }
    fmpq_mpoly_clear(x, T->ctx);
    fmpq_mpoly_clear(y, T->ctx);
    free(map);
    return ok;
}

static void compare(const char * text, const char * set_q,
                    const char * set_j)
{
    orb_derived_t dq, dj;
    orb_solve_result_t rq, rj;
    test_derive(dq, NULL, "tests/data/declared.model", set_q, text);
    test_derive(dj, NULL, "tests/data/declared-j33.model", set_j, text);
    TEST_ASSERT(dq->sys->nvars == dj->sys->nvars, "%s: %ld and %ld unknowns",
                text, (long) dq->sys->nvars, (long) dj->sys->nvars);
    TEST_ASSERT(dq->sys->neqs == dj->sys->neqs
                && contained(dq->sys->eqs, dq->sys->neqs, dq->sys,
                             dj->sys->eqs, dj->sys->neqs, dj->sys),
                "%s (%s): the equations differ", text, set_q);
    TEST_ASSERT(dq->sys->nnonzero == dj->sys->nnonzero
                && contained(dq->sys->nonzero, dq->sys->nnonzero, dq->sys,
                             dj->sys->nonzero, dj->sys->nnonzero, dj->sys),
                "%s (%s): the conditions differ", text, set_q);
    orb_solve_result_init(rq, dq->sys);
    orb_solve_result_init(rj, dj->sys);
    TEST_ASSERT(orb_solve(rq, dq->sys, NULL) == ORB_SOLVE_COMPLETE
                && orb_solve(rj, dj->sys, NULL) == ORB_SOLVE_COMPLETE,
                "%s: incomplete", text);
    TEST_ASSERT(rq->len == rj->len, "%s: %ld and %ld branches", text,
                (long) rq->len, (long) rj->len);
    printf("t-model-declared: %s, %s: %ld equations in %ld unknowns, the"
           " same as with J33; %ld branches each\n", text, set_q,
           (long) dq->sys->neqs, (long) dq->sys->nvars, (long) rq->len);
    orb_solve_result_clear(rq);
    orb_solve_result_clear(rj);
    orb_derived_clear(dq);
    orb_derived_clear(dj);
}

int main(void)
{
    compare("gamma3 = c", "A=1,B=1,C=17/10", "A=1,B=1,C=17/10");
    compare("gamma3 = c0 + c1*gamma1", "A=1,B=1,C=1", "A=1,B=1,C=1");
    compare("gamma3 = c", "A=1,B=1,C=17/10,q=2/5", "A=1,B=1,C=17/10,J33=2/5");
    flint_cleanup();
    printf("t-model-declared: all checks pass\n");
    return 0;
}
