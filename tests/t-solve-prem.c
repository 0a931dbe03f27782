/*
    t-solve-prem.c: orb_solve_prem_count against a direct pseudo-division
    over Q, on random polynomials (seed printed).

    The reference runs the passes r = I r - lc_x(r) x^(m-d) t on the
    rational polynomials themselves (with a numeric I, r = r - lc_x(r)/I
    x^(m-d) t).  Both must give the same polynomial and the same count k,
    and r must be what it claims: deg_x r < d, and t divides I^k f - r.
*/
#include "solve.h"
#include "testutil.h"

#define NV 3

static slong reference(fmpq_mpoly_t r, const fmpq_mpoly_t f,
                       const fmpq_mpoly_t t, slong x,
                       const fmpq_mpoly_ctx_t ctx)
{
    slong d = fmpq_mpoly_degree_si(t, x, ctx), m, k = 0, v = x;
    ulong e = (ulong) d;
    fmpq_mpoly_t I, c, g;
    fmpq_t i0;
    int numeric;

    fmpq_mpoly_set(r, f, ctx);
    if (d <= 0)
        return 0;
    fmpq_mpoly_init(I, ctx);
    fmpq_mpoly_init(c, ctx);
    fmpq_mpoly_init(g, ctx);
    fmpq_init(i0);
    fmpq_mpoly_get_coeff_vars_ui(I, t, &v, &e, 1, ctx);
    numeric = fmpq_mpoly_is_fmpq(I, ctx);
    if (numeric)
        fmpq_mpoly_get_fmpq(i0, I, ctx);
    while ((m = fmpq_mpoly_degree_si(r, x, ctx)) >= d)
    {
        e = (ulong) m;
        fmpq_mpoly_get_coeff_vars_ui(c, r, &v, &e, 1, ctx);
        fmpq_mpoly_gen(g, x, ctx);
        fmpq_mpoly_pow_ui(g, g, m - d, ctx);
        fmpq_mpoly_mul(g, g, c, ctx);
        fmpq_mpoly_mul(g, g, t, ctx);
        if (numeric)
            fmpq_mpoly_scalar_div_fmpq(g, g, i0, ctx);
        else
        {
            fmpq_mpoly_mul(r, r, I, ctx);
            k++;
        }
        fmpq_mpoly_sub(r, r, g, ctx);
    }
    fmpq_mpoly_clear(I, ctx);
    fmpq_mpoly_clear(c, ctx);
    fmpq_mpoly_clear(g, ctx);
    fmpq_clear(i0);
    return k;
}

static void check(flint_rand_t st, slong iter, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t f, t, r, want, I, q;
    slong x = n_randint(st, NV), k, kw, d, v;
    ulong e;

    fmpq_mpoly_init(f, ctx);
    fmpq_mpoly_init(t, ctx);
    fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_init(want, ctx);
    fmpq_mpoly_init(I, ctx);
    fmpq_mpoly_init(q, ctx);
    fmpq_mpoly_randtest_bound(f, st, 1 + n_randint(st, 12), 40,
                              2 + n_randint(st, 6), ctx);
    do
        fmpq_mpoly_randtest_bound(t, st, 1 + n_randint(st, 6), 20,
                                  2 + n_randint(st, 3), ctx);
    while (fmpq_mpoly_degree_si(t, x, ctx) <= 0);
    if (n_randint(st, 3) == 0)
    {
        /* a numeric initial */
        fmpq_mpoly_gen(q, x, ctx);
        fmpq_mpoly_pow_ui(q, q, fmpq_mpoly_degree_si(t, x, ctx) + 1, ctx);
        fmpq_mpoly_scalar_mul_si(q, q, 1 + (slong) n_randint(st, 7), ctx);
        fmpq_mpoly_add(t, t, q, ctx);
    }
    k = orb_solve_prem_count(r, f, t, x, ctx);
    kw = reference(want, f, t, x, ctx);
    if (!fmpq_mpoly_equal(r, want, ctx) || k != kw)
    {
        fmpq_mpoly_print_pretty(f, NULL, ctx);
        printf("\n");
        fmpq_mpoly_print_pretty(t, NULL, ctx);
        printf("\n");
        TEST_FAIL("iteration %ld, x%ld: the remainder or count (%ld, %ld)"
                  " differs", (long) iter, (long) x + 1, (long) k, (long) kw);
    }
    /* what it claims: deg_x r < d and t | I^k f - r */
    d = fmpq_mpoly_degree_si(t, x, ctx);
    TEST_ASSERT(fmpq_mpoly_degree_si(r, x, ctx) < d, "iteration %ld: degree",
                (long) iter);
    v = x;
    e = (ulong) d;
    fmpq_mpoly_get_coeff_vars_ui(I, t, &v, &e, 1, ctx);
    fmpq_mpoly_pow_ui(I, I, k, ctx);
    fmpq_mpoly_mul(q, I, f, ctx);
    fmpq_mpoly_sub(q, q, r, ctx);
    TEST_ASSERT(fmpq_mpoly_divides(q, q, t, ctx), "iteration %ld: t does"
                " not divide I^k f - r", (long) iter);
    /* aliasing: the result written over f */
    fmpq_mpoly_set(q, f, ctx);
    orb_solve_prem_count(q, q, t, x, ctx);
    TEST_ASSERT(fmpq_mpoly_equal(q, r, ctx), "iteration %ld: aliased",
                (long) iter);
    fmpq_mpoly_clear(f, ctx);
    fmpq_mpoly_clear(t, ctx);
    fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_clear(want, ctx);
    fmpq_mpoly_clear(I, ctx);
    fmpq_mpoly_clear(q, ctx);
}

int main(void)
{
    fmpq_mpoly_ctx_t ctx;
    flint_rand_t st;
    slong i;
    unsigned long seed = test_seed("t-solve-prem");

    fmpq_mpoly_ctx_init(ctx, NV, ORD_LEX);
    flint_randinit(st);
    flint_randseed(st, seed, seed ^ 0x27d4eb2dUL);
    for (i = 0; i < 500; i++)
        check(st, i, ctx);
    flint_randclear(st);
    fmpq_mpoly_ctx_clear(ctx);
    flint_cleanup();
    printf("t-solve-prem: PASS (500 random pseudo-divisions)\n");
    return 0;
}
