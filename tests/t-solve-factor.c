/* t-solve-factor.c: the factors of orb_solve_factors with the cache on
   (first call, then a hit) equal those computed without it, and those of
   FLINT's factorisation (monic, distinct, in its order), for random
   products of random polynomials, some of degree at most 1 in each
   unknown; a cache started for one context is not used for another. */
#include <stdio.h>
#include <flint/fmpq_mpoly_factor.h>
#include "solve.h"
#include "testutil.h"

/* Sets v to the distinct monic non-constant factors of p by FLINT. */
static void flint_factors(orb_solve_pvec_t v, const fmpq_mpoly_t p,
                          const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_factor_t f;
    fmpq_mpoly_t g;
    slong i, j;
    orb_solve_pvec_clear(v, ctx);
    fmpq_mpoly_factor_init(f, ctx);
    fmpq_mpoly_init(g, ctx);
    if (!fmpq_mpoly_factor(f, p, ctx))
        TEST_FAIL("fmpq_mpoly_factor failed");
    for (i = 0; i < f->num; i++)
    {
        int seen = 0;
        if (fmpq_mpoly_is_fmpq(f->poly + i, ctx))
            continue;
        fmpq_mpoly_make_monic(g, f->poly + i, ctx);
        for (j = 0; j < v->len && !seen; j++)
            seen = fmpq_mpoly_equal(v->p + j, g, ctx);
        if (!seen)
            orb_solve_pvec_push(v, g, ctx);
    }
    fmpq_mpoly_clear(g, ctx);
    fmpq_mpoly_factor_clear(f, ctx);
}

/* 1 if v and w hold the same polynomials in the same order */
static int same(const orb_solve_pvec_t v, const orb_solve_pvec_t w,
                const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    if (v->len != w->len)
        return 0;
    for (i = 0; i < v->len; i++)
        if (!fmpq_mpoly_equal(v->p + i, w->p + i, ctx))
            return 0;
    return 1;
}

int main(void)
{
    flint_rand_t st;
    fmpq_mpoly_ctx_t ctx, ctx2;
    fmpq_mpoly_t p, q;
    orb_solve_pvec_t a, b, c, ref;
    slong k, hits = 0;

    flint_randinit(st);
    flint_randseed(st, test_seed("t-solve-factor"), 1);
    fmpq_mpoly_ctx_init(ctx, 4, ORD_LEX);
    fmpq_mpoly_ctx_init(ctx2, 4, ORD_LEX);
    fmpq_mpoly_init(p, ctx);
    fmpq_mpoly_init(q, ctx);
    orb_solve_pvec_init(a);
    orb_solve_pvec_init(b);
    orb_solve_pvec_init(c);
    orb_solve_pvec_init(ref);
    for (k = 0; k < 200; k++)
    {
        slong j, nf = 1 + n_randint(st, 3);
        /* exponents below 2: degree at most 1 in each unknown */
        slong eb = n_randint(st, 2) ? 2 : 3;
        fmpq_mpoly_one(p, ctx);
        for (j = 0; j < nf; j++)
        {
            do
                fmpq_mpoly_randtest_bound(q, st, 1 + n_randint(st, 5), 8, eb,
                                          ctx);
            while (fmpq_mpoly_is_zero(q, ctx));
            fmpq_mpoly_mul(p, p, q, ctx);
            if (n_randint(st, 3) == 0)
                fmpq_mpoly_mul(p, p, q, ctx);      /* a repeated factor */
        }
        orb_solve_factor_cache_stop();
        orb_solve_factors(a, p, ctx);              /* no cache */
        orb_solve_factor_cache_start(ctx);
        orb_solve_factors(b, p, ctx);              /* computed, stored */
        orb_solve_factors(c, p, ctx);              /* a hit */
        TEST_ASSERT(same(a, b, ctx) && same(a, c, ctx), "k = %ld: the cached"
                    " factors differ", (long) k);
        if (!fmpq_mpoly_is_fmpq(p, ctx))
        {
            flint_factors(ref, p, ctx);
            TEST_ASSERT(same(a, ref, ctx), "k = %ld: the factors differ from"
                        " FLINT's", (long) k);
        }
        for (j = 0; j < a->len; j++)
        {
            fmpq_t lc;
            fmpq_init(lc);
            fmpq_mpoly_get_term_coeff_fmpq(lc, a->p + j, 0, ctx);
            TEST_ASSERT(fmpq_is_one(lc) && !fmpq_mpoly_is_fmpq(a->p + j, ctx),
                        "k = %ld: factor %ld not monic or constant", (long) k,
                        (long) j);
            fmpq_clear(lc);
        }
        /* the product of the factors divides p and has every root of p */
        fmpq_mpoly_one(q, ctx);
        for (j = 0; j < a->len; j++)
            fmpq_mpoly_mul(q, q, a->p + j, ctx);
        TEST_ASSERT(fmpq_mpoly_is_fmpq(p, ctx) || fmpq_mpoly_divides(q, p, q,
                    ctx), "k = %ld: the factors do not divide p", (long) k);
        hits++;
    }
    /* started for ctx2: calls in ctx compute (no entry of ctx2 is used) */
    orb_solve_factor_cache_start(ctx2);
    orb_solve_factors(b, p, ctx);
    TEST_ASSERT(same(a, b, ctx), "another context");
    orb_solve_factor_cache_stop();
    orb_solve_pvec_clear(a, ctx);
    orb_solve_pvec_clear(b, ctx);
    orb_solve_pvec_clear(c, ctx);
    orb_solve_pvec_clear(ref, ctx);
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_clear(q, ctx);
    fmpq_mpoly_ctx_clear(ctx);
    fmpq_mpoly_ctx_clear(ctx2);
    flint_randclear(st);
    printf("t-solve-factor: %ld products, cached and uncached factors equal\n",
           (long) hits);
    return 0;
}
