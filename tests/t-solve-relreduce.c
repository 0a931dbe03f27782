/*
    t-solve-relreduce.c: relations x = N/D reduced modulo the triangular
    relations of their branch: the degrees fall below those of the
    relations, the value is the same at every point of the branch (shown
    exactly by a pseudo-remainder and numerically at the four points), the
    new denominator is recorded nonzero, and a denominator vanishing on
    the whole branch empties it.
*/
#include <math.h>
#include <string.h>
#include "solve.h"
#include "testutil.h"

#define NV 4
static const char * names[NV] = { "x", "y", "z", "w" };

static void set(fmpq_mpoly_t p, const char * s, const fmpq_mpoly_ctx_t ctx)
{
    if (fmpq_mpoly_set_str_pretty(p, s, names, ctx))
        TEST_FAIL("cannot parse %s", s);
}

/* The branch y^2 = 2, (y + 3) x^2 - y x - 5 = 0 (initial y + 3 recorded
   nonzero), z free, with the relation w = N/D. */
static void branch(orb_branch_t b, const fmpq_mpoly_t N,
                   const fmpq_mpoly_t D, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t p;
    fmpq_mpoly_init(p, ctx);
    orb_branch_init(b, NV);
    set(p, "y^2 - 2", ctx);
    b->tri_var[0] = 1;
    orb_solve_pvec_push(b->tri, p, ctx);
    set(p, "(y + 3)*x^2 - y*x - 5", ctx);
    b->tri_var[1] = 0;
    orb_solve_pvec_push(b->tri, p, ctx);
    set(p, "y + 3", ctx);
    orb_branch_add_nonzero(b, p, ctx);
    orb_branch_add_nonzero(b, D, ctx);
    b->rel_var[0] = 3;
    orb_solve_pvec_push(b->rel_num, N, ctx);
    orb_solve_pvec_push(b->rel_den, D, ctx);
    b->nrel = 1;
    fmpq_mpoly_clear(p, ctx);
}

/* p at the point v, in doubles. */
static double eval_d(const fmpq_mpoly_t p, const double * v,
                     const fmpq_mpoly_ctx_t ctx)
{
    slong i, k, len = fmpq_mpoly_length(p, ctx);
    ulong e[NV];
    fmpq_t c;
    double s = 0;
    fmpq_init(c);
    for (i = 0; i < len; i++)
    {
        double t;
        fmpq_mpoly_get_term_coeff_fmpq(c, p, i, ctx);
        fmpq_mpoly_get_term_exp_ui(e, p, i, ctx);
        t = fmpq_get_d(c);
        for (k = 0; k < NV; k++)
            t *= pow(v[k], (double) e[k]);
        s += t;
    }
    fmpq_clear(c);
    return s;
}

/* A random polynomial in x, y, z of degree up to 4 in each of x, y. */
static void random_poly(fmpq_mpoly_t p, flint_rand_t st,
                        const fmpq_mpoly_ctx_t ctx)
{
    slong i, n = 2 + n_randint(st, 8);
    ulong e[NV];
    fmpq_t c;
    fmpq_init(c);
    fmpq_mpoly_zero(p, ctx);
    for (i = 0; i < n; i++)
    {
        e[0] = n_randint(st, 5);
        e[1] = n_randint(st, 5);
        e[2] = n_randint(st, 2);
        e[3] = 0;
        fmpq_set_si(c, (slong) n_randint(st, 19) - 9, 1 + n_randint(st, 4));
        fmpq_mpoly_set_coeff_fmpq_ui(p, c, e, ctx);
    }
    if (fmpq_mpoly_is_zero(p, ctx))
        fmpq_mpoly_one(p, ctx);
    fmpq_clear(c);
}

static void check_random(flint_rand_t st, slong iter,
                         const fmpq_mpoly_ctx_t ctx)
{
    orb_branch_t b;
    fmpq_mpoly_t N, D, r, t;
    int ys, xs;

    fmpq_mpoly_init(N, ctx);
    fmpq_mpoly_init(D, ctx);
    fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_init(t, ctx);
    random_poly(N, st, ctx);
    do
    {
        random_poly(D, st, ctx);
        branch(b, N, D, ctx);
        orb_branch_reduce(r, D, b, ctx);
        if (fmpq_mpoly_is_zero(r, ctx))
            orb_branch_clear(b, ctx);
    }
    while (fmpq_mpoly_is_zero(r, ctx));
    TEST_ASSERT(orb_branch_reduce_relations(b, ctx) == 1,
                "iteration %ld: branch emptied", (long) iter);
    /* degrees below those of the triangular relations */
    TEST_ASSERT(fmpq_mpoly_degree_si(b->rel_num->p, 0, ctx) < 2
                && fmpq_mpoly_degree_si(b->rel_num->p, 1, ctx) < 2
                && fmpq_mpoly_degree_si(b->rel_den->p, 0, ctx) < 2
                && fmpq_mpoly_degree_si(b->rel_den->p, 1, ctx) < 2,
                "iteration %ld: degrees not reduced", (long) iter);
    /* N' D - N D' lies in the ideal: its pseudo-remainder is zero */
    fmpq_mpoly_mul(r, b->rel_num->p, D, ctx);
    fmpq_mpoly_mul(t, N, b->rel_den->p, ctx);
    fmpq_mpoly_sub(r, r, t, ctx);
    orb_branch_reduce(t, r, b, ctx);
    TEST_ASSERT(fmpq_mpoly_is_zero(t, ctx), "iteration %ld: N'/D' != N/D"
                " on the branch", (long) iter);
    TEST_ASSERT(orb_branch_known_nonzero(b, b->rel_den->p, ctx),
                "iteration %ld: the new denominator is not recorded",
                (long) iter);
    /* the same values at the four points of the branch */
    for (ys = -1; ys <= 1; ys += 2)
        for (xs = -1; xs <= 1; xs += 2)
        {
            double v[NV], y = ys * sqrt(2.0), a = y + 3, q, u;
            v[1] = y;
            v[0] = (y + xs * sqrt(y * y + 20 * a)) / (2 * a);
            v[2] = 0.75;
            v[3] = 0;
            if (fabs(eval_d(D, v, ctx)) < 1e-6)
                continue;
            q = eval_d(N, v, ctx) / eval_d(D, v, ctx);
            u = eval_d(b->rel_num->p, v, ctx)
                / eval_d(b->rel_den->p, v, ctx);
            TEST_ASSERT(fabs(q - u) <= 1e-8 * (1 + fabs(q)),
                        "iteration %ld: %g against %g at x = %g, y = %g",
                        (long) iter, q, u, v[0], v[1]);
        }
    orb_branch_clear(b, ctx);
    fmpq_mpoly_clear(N, ctx);
    fmpq_mpoly_clear(D, ctx);
    fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_clear(t, ctx);
}

/* A denominator that is a multiple of y^2 - 2 vanishes on the whole
   branch: the branch has no point. */
static void check_dead(const fmpq_mpoly_ctx_t ctx)
{
    orb_branch_t b;
    fmpq_mpoly_t N, D;
    fmpq_mpoly_init(N, ctx);
    fmpq_mpoly_init(D, ctx);
    set(N, "x + z", ctx);
    set(D, "(y^2 - 2)*(z + 1)", ctx);
    branch(b, N, D, ctx);
    TEST_ASSERT(orb_branch_reduce_relations(b, ctx) == 0,
                "a denominator vanishing on the branch was kept");
    orb_branch_clear(b, ctx);
    fmpq_mpoly_clear(N, ctx);
    fmpq_mpoly_clear(D, ctx);
}

/* With a numeric initial the reduction is the remainder: w = y^3 z
   becomes w = 2 y z. */
static void check_exact(const fmpq_mpoly_ctx_t ctx)
{
    orb_branch_t b;
    fmpq_mpoly_t N, D, want;
    fmpq_mpoly_init(N, ctx);
    fmpq_mpoly_init(D, ctx);
    fmpq_mpoly_init(want, ctx);
    set(N, "y^3*z", ctx);
    set(D, "1", ctx);
    set(want, "2*y*z", ctx);
    branch(b, N, D, ctx);
    TEST_ASSERT(orb_branch_reduce_relations(b, ctx) == 1, "emptied");
    TEST_ASSERT(fmpq_mpoly_equal(b->rel_num->p, want, ctx)
                && fmpq_mpoly_is_one(b->rel_den->p, ctx),
                "y^3 z on y^2 = 2 is not 2 y z");
    orb_branch_clear(b, ctx);
    fmpq_mpoly_clear(N, ctx);
    fmpq_mpoly_clear(D, ctx);
    fmpq_mpoly_clear(want, ctx);
}

int main(void)
{
    fmpq_mpoly_ctx_t ctx;
    flint_rand_t st;
    slong i;
    unsigned long seed = test_seed("t-solve-relreduce");

    fmpq_mpoly_ctx_init(ctx, NV, ORD_LEX);
    flint_randinit(st);
    flint_randseed(st, seed, seed ^ 0x5bd1e995UL);
    for (i = 0; i < 200; i++)
        check_random(st, i, ctx);
    check_dead(ctx);
    check_exact(ctx);
    flint_randclear(st);
    fmpq_mpoly_ctx_clear(ctx);
    flint_cleanup();
    printf("t-solve-relreduce: PASS (200 random relations, 2 cases)\n");
    return 0;
}
