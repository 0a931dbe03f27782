/*
    t-solve-chain.c: the rules on unknowns fixed by triangular relations:
    nonzero modulo the relations (iterated resultants), the eliminant of
    two equations in the same two unknowns, and a small system in which
    they spare the solver its case splits.
*/
#include <string.h>
#include "polysys.h"
#include "solve.h"
#include "testutil.h"

static const char * names[] = { "x", "y", "z" };

static void set(fmpq_mpoly_t p, const char * s, const fmpq_mpoly_ctx_t ctx)
{
    if (fmpq_mpoly_set_str_pretty(p, s, names, ctx))
        TEST_FAIL("cannot parse %s", s);
}

/* Appends the triangular relation s with main unknown x to b. */
static void add_tri(orb_branch_t b, const char * s, slong x,
                    const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t p;
    fmpq_mpoly_init(p, ctx);
    set(p, s, ctx);
    b->tri_var[b->tri->len] = x;
    orb_solve_pvec_push(b->tri, p, ctx);
    fmpq_mpoly_clear(p, ctx);
}

static void check_nonzero(const orb_branch_t b, const char * s, int want,
                          const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t p;
    fmpq_mpoly_init(p, ctx);
    set(p, s, ctx);
    TEST_ASSERT(orb_branch_tri_nonzero(b, p, ctx) == want,
                "tri_nonzero(%s) should be %d", s, want);
    fmpq_mpoly_clear(p, ctx);
}

/* On y^2 = 2, x^2 = y: x - y and x - 1 never vanish (x = y would give
   y = y^2 = 2), x^2 - y and x^4 - 2 always do; z is not fixed. */
static void test_tri_nonzero(const fmpq_mpoly_ctx_t ctx)
{
    orb_branch_t b;
    orb_branch_init(b, 3);
    add_tri(b, "y^2 - 2", 1, ctx);
    check_nonzero(b, "y + 1", 1, ctx);
    check_nonzero(b, "x + 1", 0, ctx);
    add_tri(b, "x^2 - y", 0, ctx);
    check_nonzero(b, "x - y", 1, ctx);
    check_nonzero(b, "x - 1", 1, ctx);
    check_nonzero(b, "x*y + 1", 1, ctx);
    check_nonzero(b, "x^2 - y", 0, ctx);
    check_nonzero(b, "x^4 - 2", 0, ctx);
    check_nonzero(b, "z", 0, ctx);
    check_nonzero(b, "x - z", 0, ctx);
    orb_branch_clear(b, ctx);
}

/* x^2 + x*y + y^2 = 3 and x^2*y = 2: the eliminant is their resultant in
   one unknown, a polynomial in the other alone; none once y is fixed by
   a relation in y alone. */
static void test_eliminant(const fmpq_mpoly_ctx_t ctx)
{
    orb_branch_t b;
    fmpq_mpoly_t p, q, r;
    slong v, k;
    int same = 0;

    orb_branch_init(b, 3);
    fmpq_mpoly_init(p, ctx);
    fmpq_mpoly_init(q, ctx);
    fmpq_mpoly_init(r, ctx);
    set(p, "x^2 + x*y + y^2 - 3", ctx);
    set(q, "x^2*y - 2", ctx);
    orb_solve_pvec_push(b->eqs, p, ctx);
    orb_solve_pvec_push(b->eqs, q, ctx);
    TEST_ASSERT(orb_solve_add_eliminant(b, ctx) == 1, "no eliminant");
    TEST_ASSERT(b->eqs->len == 3, "eliminant not appended");
    for (v = 0; v < 2 && !same; v++)
    {
        fmpq_mpoly_t s;
        fmpq_mpoly_init(s, ctx);
        TEST_ASSERT(fmpq_mpoly_resultant(s, p, q, v, ctx), "resultant");
        fmpq_mpoly_make_monic(s, s, ctx);
        fmpq_mpoly_make_monic(r, b->eqs->p + 2, ctx);
        same = fmpq_mpoly_equal(r, s, ctx);
        fmpq_mpoly_clear(s, ctx);
    }
    TEST_ASSERT(same, "the eliminant is not a resultant of the two");
    for (k = v = 0; v < 3; v++)
        k += fmpq_mpoly_degree_si(r, v, ctx) > 0;
    TEST_ASSERT(k == 1, "the eliminant is not univariate");

    orb_solve_pvec_remove(b->eqs, 2, ctx);
    add_tri(b, "y^2 - 2", 1, ctx);
    TEST_ASSERT(orb_solve_add_eliminant(b, ctx) == 0,
                "eliminant with y fixed");
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_clear(q, ctx);
    fmpq_mpoly_clear(r, ctx);
    orb_branch_clear(b, ctx);
}

/* y^2 = 2 with (y + 1) x^2 = 3 and (x*y + 1) z = 1: the initial y + 1
   and the coefficient x*y + 1 are nonzero on y^2 = 2 (and x^2 = 3/(y+1)),
   so no case split is needed: 4 steps, one branch.  Without the rules
   the splits y + 1 = 0 and x*y + 1 = 0 cost steps of their own. */
static void test_solve(void)
{
    const char * nm[] = { "x", "y", "z" };
    const char * eqs[] = { "y^2 - 2", "y*x^2 + x^2 - 3", "x*y*z + z - 1" };
    orb_polysys_t S;
    orb_solve_result_t res;
    fmpq_mpoly_t p;
    slong i;

    orb_polysys_init(S, 3, nm);
    fmpq_mpoly_init(p, S->ctx);
    for (i = 0; i < 3; i++)
    {
        if (fmpq_mpoly_set_str_pretty(p, eqs[i], nm, S->ctx))
            TEST_FAIL("cannot parse %s", eqs[i]);
        orb_polysys_add_eq(S, p, "test");
    }
    orb_solve_result_init(res, S);
    TEST_ASSERT(orb_solve(res, S, NULL) == ORB_SOLVE_COMPLETE, "incomplete");
    TEST_ASSERT(res->len == 1, "%ld branches, 1 expected", (long) res->len);
    TEST_ASSERT(orb_branch_check(res->b, S->eqs, S->neqs, res->ctx),
                "the branch fails the system");
    TEST_ASSERT(res->b->tri->len == 2, "two triangular relations expected");
    TEST_ASSERT(res->steps <= 4, "%ld steps, at most 4 expected",
                (long) res->steps);
    orb_solve_result_clear(res);
    fmpq_mpoly_clear(p, S->ctx);
    orb_polysys_clear(S);
}

int main(void)
{
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_ctx_init(ctx, 3, ORD_LEX);
    test_tri_nonzero(ctx);
    test_eliminant(ctx);
    fmpq_mpoly_ctx_clear(ctx);
    test_solve();
    printf("t-solve-chain: PASS\n");
    return 0;
}
