/* t-solve-nonzero.c: orb_branch_known_nonzero and orb_branch_strip_nonzero
   against the definition by factorisation, on random products of recorded
   nonzero factors, repeated ones, constants and other polynomials. */
#include <stdio.h>
#include <flint/fmpq_mpoly_factor.h>
#include "solve.h"
#include "testutil.h"

/* 1 if every irreducible factor of p (nonzero) is recorded nonzero in b */
static int by_factors(const orb_branch_t b, const fmpq_mpoly_t p,
                      const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_factor_t f;
    fmpq_mpoly_t g;
    slong i, j;
    int ok = 1;
    fmpq_mpoly_factor_init(f, ctx);
    fmpq_mpoly_init(g, ctx);
    if (!fmpq_mpoly_factor(f, p, ctx))
        TEST_FAIL("fmpq_mpoly_factor failed");
    for (i = 0; i < f->num && ok; i++)
    {
        int seen = 0;
        if (fmpq_mpoly_is_fmpq(f->poly + i, ctx))
            continue;
        fmpq_mpoly_make_monic(g, f->poly + i, ctx);
        for (j = 0; j < b->nz->len && !seen; j++)
            seen = fmpq_mpoly_equal(b->nz->p + j, g, ctx);
        ok = seen;
    }
    fmpq_mpoly_clear(g, ctx);
    fmpq_mpoly_factor_clear(f, ctx);
    return ok;
}

static void random_poly(fmpq_mpoly_t q, flint_rand_t st,
                        const fmpq_mpoly_ctx_t ctx)
{
    do
        fmpq_mpoly_randtest_bound(q, st, 1 + n_randint(st, 4), 6,
                                  2 + n_randint(st, 2), ctx);
    while (fmpq_mpoly_is_fmpq(q, ctx));
}

int main(void)
{
    flint_rand_t st;
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t p, q, r, s;
    fmpq_t c;
    slong k, j, known = 0;

    flint_randinit(st);
    flint_randseed(st, test_seed("t-solve-nonzero"), 1);
    fmpq_mpoly_ctx_init(ctx, 4, ORD_LEX);
    fmpq_mpoly_init(p, ctx);
    fmpq_mpoly_init(q, ctx);
    fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_init(s, ctx);
    fmpq_init(c);
    for (k = 0; k < 200; k++)
    {
        orb_branch_t b;
        slong nrec = n_randint(st, 4);
        orb_branch_init(b, 4);
        for (j = 0; j < nrec; j++)
        {
            random_poly(q, st, ctx);
            orb_branch_add_nonzero(b, q, ctx);
        }
        /* p = constant * recorded factors (some repeated) * maybe more */
        fmpq_randtest_not_zero(c, st, 8);
        fmpq_mpoly_set_fmpq(p, c, ctx);
        for (j = 0; j < b->nz->len; j++)
        {
            ulong e = n_randint(st, 3);
            fmpq_mpoly_pow_ui(q, b->nz->p + j, e, ctx);
            fmpq_mpoly_mul(p, p, q, ctx);
        }
        if (n_randint(st, 2))
        {
            random_poly(q, st, ctx);
            fmpq_mpoly_mul(p, p, q, ctx);
        }
        known += by_factors(b, p, ctx);
        TEST_ASSERT(orb_branch_known_nonzero(b, p, ctx)
                    == by_factors(b, p, ctx), "k = %ld: known_nonzero"
                    " differs from the factors", (long) k);
        /* strip: p = r * (recorded factors), none of which divides r */
        orb_branch_strip_nonzero(r, p, b, ctx);
        TEST_ASSERT(!fmpq_mpoly_is_zero(r, ctx)
                    && fmpq_mpoly_divides(s, p, r, ctx)
                    && by_factors(b, s, ctx), "k = %ld: p / r is not a"
                    " product of recorded factors", (long) k);
        for (j = 0; j < b->nz->len; j++)
            TEST_ASSERT(fmpq_mpoly_is_fmpq(r, ctx)
                        || !fmpq_mpoly_divides(s, r, b->nz->p + j, ctx),
                        "k = %ld: recorded factor %ld still divides r",
                        (long) k, (long) j);
        /* aliased */
        fmpq_mpoly_set(s, p, ctx);
        orb_branch_strip_nonzero(s, s, b, ctx);
        TEST_ASSERT(fmpq_mpoly_equal(s, r, ctx), "k = %ld: aliasing",
                    (long) k);
        orb_branch_clear(b, ctx);
    }
    fmpq_clear(c);
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_clear(q, ctx);
    fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_clear(s, ctx);
    fmpq_mpoly_ctx_clear(ctx);
    flint_randclear(st);
    printf("t-solve-nonzero: 200 products (%ld known nonzero), as by"
           " factorisation\n", (long) known);
    return 0;
}
