/*
    t-solve-random.c: random systems whose solution set is known by
    construction.

    1. Products of random affine linear forms: the components are the
       consistent affine subspaces cut out by one factor of each equation,
       minus those contained in others (found by rank computations).  The
       solver must return exactly these, with their dimensions.
    2. Unions of random polynomially parametrised components C_k = { x_i =
       p_ki(params) }: the equations are the products of one generator
       x_i - p_ki of each component.  Each C_k must be matched by exactly
       one branch of its dimension lying in it, and every branch must lie
       in some C_k (a branch lying in a C_k of larger dimension is a
       special branch and counted).
    Every branch must satisfy every equation exactly.
*/
#include <string.h>
#include "polysys.h"
#include "solve.h"
#include "testutil.h"

#define NV 5
#define MAXF 3

static slong nspecial = 0, nbranches = 0;

static void make_system(orb_polysys_t S, slong n)
{
    static const char * names[] = { "x1", "x2", "x3", "x4", "x5" };
    orb_polysys_init(S, n, names);
}

/* rows[] of an (n+1)-column integer matrix: coefficients, constant. */
static slong rank_rows(const slong * rows, slong nrows, slong n)
{
    fmpz_mat_t M;
    slong i, j, r;
    if (nrows == 0)
        return 0;
    fmpz_mat_init(M, nrows, n + 1);
    for (i = 0; i < nrows; i++)
        for (j = 0; j <= n; j++)
            fmpz_set_si(fmpz_mat_entry(M, i, j), rows[i * (n + 1) + j]);
    r = fmpz_mat_rank(M);
    fmpz_mat_clear(M);
    return r;
}

static void form_poly(fmpq_mpoly_t p, const slong * row, slong n,
                      const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t g;
    slong j;
    fmpq_mpoly_init(g, ctx);
    fmpq_mpoly_set_si(p, row[n], ctx);
    for (j = 0; j < n; j++)
    {
        fmpq_mpoly_gen(g, j, ctx);
        fmpq_mpoly_scalar_mul_si(g, g, row[j], ctx);
        fmpq_mpoly_add(p, p, g, ctx);
    }
    fmpq_mpoly_clear(g, ctx);
}

static void test_linear(flint_rand_t st)
{
    slong n = 3 + n_randint(st, 3), m = 2 + n_randint(st, 2);
    slong nf[4], form[4][MAXF][NV + 1], i, j, k, c, ncomp = 0;
    slong comp[81][4 * (NV + 1)], crank[81], choice[4], ncho = 1;
    char keep[81];
    orb_polysys_t S;
    orb_solve_result_t res;
    fmpq_mpoly_t e, f;

    make_system(S, n);
    fmpq_mpoly_init(e, S->ctx);
    fmpq_mpoly_init(f, S->ctx);
    for (i = 0; i < m; i++)
    {
        nf[i] = 1 + n_randint(st, MAXF);
        ncho *= nf[i];
        fmpq_mpoly_one(e, S->ctx);
        for (k = 0; k < nf[i]; k++)
        {
            do
            {
                for (j = 0; j <= n; j++)
                    form[i][k][j] = n_randint(st, 3) ? 0
                                  : (slong) n_randint(st, 7) - 3;
            }
            while (rank_rows(form[i][k], 1, n - 1) == 0);
            form_poly(f, form[i][k], n, S->ctx);
            fmpq_mpoly_mul(e, e, f, S->ctx);
        }
        orb_polysys_add_eq(S, e, "random");
    }
    /* expected components: consistent choices, minimal by inclusion */
    for (c = 0; c < ncho; c++)
    {
        slong t = c, ra, rb;
        for (i = 0; i < m; i++)
        {
            choice[i] = t % nf[i];
            t /= nf[i];
            memcpy(comp[ncomp] + i * (n + 1), form[i][choice[i]],
                   sizeof(slong) * (n + 1));
        }
        /* rank of the coefficient part: drop the constant column */
        {
            slong A[4 * NV];
            for (i = 0; i < m; i++)
                for (j = 0; j < n; j++)
                    A[i * n + j] = comp[ncomp][i * (n + 1) + j];
            ra = rank_rows(A, m, n - 1);
        }
        rb = rank_rows(comp[ncomp], m, n);
        if (ra == rb)
            crank[ncomp++] = ra;
    }
    for (i = 0; i < ncomp; i++)
    {
        keep[i] = 1;
        for (j = 0; j < ncomp && keep[i]; j++)
        {
            slong both[8 * (NV + 1)];
            if (j == i)
                continue;
            memcpy(both, comp[i], sizeof(slong) * m * (n + 1));
            memcpy(both + m * (n + 1), comp[j], sizeof(slong) * m * (n + 1));
            /* U_i inside U_j iff U_j's forms are in the span of U_i's */
            if (rank_rows(both, 2 * m, n) == rank_rows(comp[i], m, n)
                && (crank[i] > crank[j] || (crank[i] == crank[j] && j < i)))
                keep[i] = 0;
        }
    }
    orb_solve_result_init(res, S);
    TEST_ASSERT(orb_solve(res, S, NULL) == ORB_SOLVE_COMPLETE, "incomplete");
    for (k = 0; k < res->len; k++)
    {
        slong d = orb_branch_dim(res->b + k), hit = 0;
        TEST_ASSERT(orb_branch_check(res->b + k, S->eqs, S->neqs, res->ctx),
                    "linear: back-substitution");
        for (i = 0; i < ncomp; i++)
        {
            fmpq_mpoly_struct g[4];
            int in;
            if (!keep[i] || n - crank[i] != d)
                continue;
            for (j = 0; j < m; j++)
            {
                fmpq_mpoly_init(g + j, S->ctx);
                form_poly(g + j, comp[i] + j * (n + 1), n, S->ctx);
            }
            in = orb_branch_check(res->b + k, g, m, res->ctx);
            for (j = 0; j < m; j++)
                fmpq_mpoly_clear(g + j, S->ctx);
            hit += in;
        }
        if (hit != 1)
        {
            orb_solve_result_fprint(stderr, res);
            TEST_FAIL("linear: branch %ld matches %ld components", (long) k,
                      (long) hit);
        }
    }
    for (i = c = 0; i < ncomp; i++)
        c += keep[i];
    if (c != res->len)
    {
        orb_solve_result_fprint(stderr, res);
        TEST_FAIL("linear: %ld branches, %ld components", (long) res->len,
                  (long) c);
    }
    nbranches += res->len;
    orb_solve_result_clear(res);
    fmpq_mpoly_clear(e, S->ctx);
    fmpq_mpoly_clear(f, S->ctx);
    orb_polysys_clear(S);
}

/* A random polynomial of degree <= 2 in the unknowns flagged in par. */
static void rand_param_poly(fmpq_mpoly_t p, flint_rand_t st, const int * par,
                            slong n, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t t, g;
    slong k, j, v;
    fmpq_mpoly_init(t, ctx);
    fmpq_mpoly_init(g, ctx);
    fmpq_mpoly_set_si(p, (slong) n_randint(st, 5) - 2, ctx);
    for (k = 0; k < 2; k++)
    {
        fmpq_mpoly_set_si(t, (slong) n_randint(st, 5) - 2, ctx);
        for (j = 0; j < 1 + (slong) n_randint(st, 2); j++)
        {
            do
                v = n_randint(st, n);
            while (!par[v]);
            fmpq_mpoly_gen(g, v, ctx);
            fmpq_mpoly_mul(t, t, g, ctx);
        }
        fmpq_mpoly_add(p, p, t, ctx);
    }
    fmpq_mpoly_clear(t, ctx);
    fmpq_mpoly_clear(g, ctx);
}

static void test_param(flint_rand_t st)
{
    slong n = 4, nc = 2 + n_randint(st, 2), k, i, j, ne = 1, d[3];
    int par[3][NV];
    fmpq_mpoly_struct gen[3][NV];
    slong ng[3], idx[3], c;
    orb_polysys_t S;
    orb_solve_result_t res;
    slong * top;
    fmpq_mpoly_t e, x;

    make_system(S, n);
    fmpq_mpoly_init(e, S->ctx);
    fmpq_mpoly_init(x, S->ctx);
    for (k = 0; k < nc; k++)
    {
        d[k] = nc == 3 ? 2 : 1 + (slong) n_randint(st, 2);
        for (i = 0; i < n; i++)
            par[k][i] = 0;
        for (i = 0; i < d[k]; )
        {
            j = n_randint(st, n);
            if (!par[k][j])
            {
                par[k][j] = 1;
                i++;
            }
        }
        ng[k] = 0;
        for (i = 0; i < n; i++)
        {
            if (par[k][i])
                continue;
            fmpq_mpoly_init(gen[k] + ng[k], S->ctx);
            rand_param_poly(gen[k] + ng[k], st, par[k], n, S->ctx);
            fmpq_mpoly_gen(x, i, S->ctx);
            fmpq_mpoly_sub(gen[k] + ng[k], x, gen[k] + ng[k], S->ctx);
            ng[k]++;
        }
        ne *= ng[k];
    }
    for (c = 0; c < ne; c++)
    {
        slong t = c;
        fmpq_mpoly_one(e, S->ctx);
        for (k = 0; k < nc; k++)
        {
            idx[k] = t % ng[k];
            t /= ng[k];
            fmpq_mpoly_mul(e, e, gen[k] + idx[k], S->ctx);
        }
        orb_polysys_add_eq(S, e, "random");
    }
    orb_solve_result_init(res, S);
    TEST_ASSERT(orb_solve(res, S, NULL) == ORB_SOLVE_COMPLETE, "incomplete");
    top = calloc(nc, sizeof(slong));
    for (i = 0; i < res->len; i++)
    {
        slong bd = orb_branch_dim(res->b + i), in = 0, istop = 0;
        TEST_ASSERT(orb_branch_check(res->b + i, S->eqs, S->neqs, res->ctx),
                    "param: back-substitution");
        for (k = 0; k < nc; k++)
            if (orb_branch_check(res->b + i, gen[k], ng[k], res->ctx))
            {
                in = 1;
                TEST_ASSERT(bd <= d[k], "param: dimension");
                if (bd == d[k])
                {
                    top[k]++;
                    istop = 1;
                }
            }
        if (!in)
        {
            orb_solve_result_fprint(stderr, res);
            TEST_FAIL("param: branch %ld in no component", (long) i);
        }
        nspecial += !istop;
    }
    for (k = 0; k < nc; k++)
        if (top[k] != 1)
        {
            orb_solve_result_fprint(stderr, res);
            TEST_FAIL("param: component %ld has %ld branches", (long) k,
                      (long) top[k]);
        }
    nbranches += res->len;
    free(top);
    orb_solve_result_clear(res);
    for (k = 0; k < nc; k++)
        for (i = 0; i < ng[k]; i++)
            fmpq_mpoly_clear(gen[k] + i, S->ctx);
    fmpq_mpoly_clear(e, S->ctx);
    fmpq_mpoly_clear(x, S->ctx);
    orb_polysys_clear(S);
}

int main(void)
{
    flint_rand_t st;
    unsigned long seed = test_seed("t-solve-random");
    slong iter, nlin = 200, npar = 30;

    flint_randinit(st);
    flint_randseed(st, seed, seed ^ 0x9e3779b9UL);
    for (iter = 0; iter < nlin; iter++)
        test_linear(st);
    for (iter = 0; iter < npar; iter++)
        test_param(st);
    flint_randclear(st);
    printf("t-solve-random: PASS (%ld linear, %ld parametrised systems, "
           "%ld branches, %ld special)\n", (long) nlin, (long) npar,
           (long) nbranches, (long) nspecial);
    return 0;
}
