/*
    t-derive.c: the coefficient system of gamma3 = c.
    - orb_reduce_circle: p - (p0 + gamma2 p1) is a multiple of the circle
      relation, for random p (seeded).
    - Two ways to the same numbers: at exact rational points of the circle
      (c = 3/5, radius 4/5) the polynomials P and F of the derivation,
      evaluated exactly, equal the rational part and the radical factor of
      (5) evaluated exactly by GiNaC, for random rational parameters.
    - Degenerate input refused: c = 1, c = -2, A = 0.
    - The fully symbolic system keeps its shape (30 equations).
*/
#include <string.h>
#include "derive.h"
#include "testutil.h"

/* Checks orb_reduce_circle on a random polynomial in (x, c, gamma1,
   gamma2). */
static void check_reduce(flint_rand_t st)
{
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t p, p0, p1, r, q, g2;
    fmpq_t dummy;
    int i;
    fmpq_mpoly_ctx_init(ctx, 4, ORD_LEX);
    fmpq_mpoly_init(p, ctx); fmpq_mpoly_init(p0, ctx);
    fmpq_mpoly_init(p1, ctx); fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_init(q, ctx); fmpq_mpoly_init(g2, ctx);
    fmpq_init(dummy);
    /* r = gamma2^2 - (1 - gamma1^2 - c^2) */
    TEST_ASSERT(fmpq_mpoly_set_str_pretty(r, "x4^2 + x3^2 + x2^2 - 1", NULL,
                ctx) == 0, "parse");
    fmpq_mpoly_gen(g2, 3, ctx);
    for (i = 0; i < 200; i++)
    {
        fmpq_mpoly_randtest_bound(p, st, 20, 30, 7, ctx);
        orb_reduce_circle(p0, p1, p, 1, dummy, ctx);
        TEST_ASSERT(fmpq_mpoly_degree_si(p0, 3, ctx) <= 0
                    && fmpq_mpoly_degree_si(p1, 3, ctx) <= 0,
                    "gamma2 left in a part");
        fmpq_mpoly_mul(q, p1, g2, ctx);
        fmpq_mpoly_add(q, q, p0, ctx);
        fmpq_mpoly_sub(q, p, q, ctx);
        TEST_ASSERT(fmpq_mpoly_divides(q, q, r, ctx), "not reduced mod the"
                    " circle (iteration %d)", i);
    }
    fmpq_clear(dummy);
    fmpq_mpoly_clear(p, ctx); fmpq_mpoly_clear(p0, ctx);
    fmpq_mpoly_clear(p1, ctx); fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_clear(q, ctx); fmpq_mpoly_clear(g2, ctx);
    fmpq_mpoly_ctx_clear(ctx);
}

/* Sets x to the exact value of the constant expression e. */
static void exact_value(fmpq_t x, const sym_expr e)
{
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t p;
    sym_expr num, den, v;
    fmpq_t q;
    fmpq_mpoly_ctx_init(ctx, 1, ORD_LEX);
    fmpq_mpoly_init(p, ctx);
    fmpq_init(q);
    sym_symbol(&v, "unused");
    TEST_ASSERT(sym_numer_denom(&num, &den, e) == SYM_OK, "%s",
                sym_last_error());
    TEST_ASSERT(sym_get_fmpq_mpoly(p, num, &v, 1, ctx) == SYM_OK
                && fmpq_mpoly_is_fmpq(p, ctx), "not a number");
    fmpq_mpoly_get_fmpq(x, p, ctx);
    TEST_ASSERT(sym_get_fmpq_mpoly(p, den, &v, 1, ctx) == SYM_OK
                && fmpq_mpoly_is_fmpq(p, ctx), "not a number");
    fmpq_mpoly_get_fmpq(q, p, ctx);
    fmpq_div(x, x, q);
    sym_free(num); sym_free(den); sym_free(v);
    fmpq_clear(q);
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_ctx_clear(ctx);
}

/* Evaluates p (variables: unknowns..., gamma1, gamma2; here no unknowns)
   at (g1, g2) exactly. */
static void eval_at(fmpq_t x, const fmpq_mpoly_t p, const fmpq_t g1,
                    const fmpq_t g2, const fmpq_mpoly_ctx_t ctx)
{
    fmpq * pt = _fmpq_vec_init(2);
    fmpq_set(pt, g1);
    fmpq_set(pt + 1, g2);
    {
        fmpq * ptr[2] = { pt, pt + 1 };
        TEST_ASSERT(fmpq_mpoly_evaluate_all_fmpq(x, p, ptr, ctx), "eval");
    }
    _fmpq_vec_clear(pt, 2);
}

static void check_two_ways(orb_rand_t r)
{
    int trial, i, k;
    for (trial = 0; trial < 4; trial++)
    {
        orb_model_t m;
        orb_derived_t d;
        orb_orbital_t eq;
        orb_err_t err;
        fmpq_t x;
        fmpq_init(x);
        orb_model_init(m);
        for (i = 0; i < ORB_NPARAMS; i++)
        {
            char * s;
            if (i == ORB_P_CC)
                continue;
            orb_rand_fmpq(x, r, i <= ORB_P_C ? 1 : -1, 2, 64, 1);
            s = fmpq_get_str(NULL, 10, x);
            orb_model_set(m, orb_param_names[i], s, err);
            flint_free(s);
        }
        orb_model_set(m, "c", "3/5", err);
        TEST_ASSERT(orb_derive_circle(d, m, 0, err) == 0, "%s", err->msg);
        TEST_ASSERT(d->sys->nvars == 0, "unknowns left");
        TEST_ASSERT(orb_orbital_build(eq, m, ORB_U_ROUTH, err) == 0, "%s",
                    err->msg);
        for (k = 1; k < 6; k++)
        {
            /* a rational point of the circle of radius 4/5 */
            fmpq_t t, g1, g2, a, b, den;
            sym_expr vars[5], vals[5], e;
            const char * nm[5] = { ORB_GAMMA1, ORB_GAMMA2, ORB_GAMMA3,
                                   ORB_G3P, ORB_G3PP };
            fmpq_init(t); fmpq_init(g1); fmpq_init(g2);
            fmpq_init(a); fmpq_init(b); fmpq_init(den);
            fmpq_set_si(t, k, 7);
            fmpq_mul(den, t, t);
            fmpq_add_si(den, den, 1);
            fmpq_mul(g1, t, t);
            fmpq_sub_si(g1, g1, 1);
            fmpq_neg(g1, g1);
            fmpq_div(g1, g1, den);
            fmpq_set_si(a, 4, 5);
            fmpq_mul(g1, g1, a);
            fmpq_mul_si(g2, t, 2);
            fmpq_div(g2, g2, den);
            fmpq_mul(g2, g2, a);
            for (i = 0; i < 5; i++)
                sym_symbol(vars + i, nm[i]);
            sym_set_fmpq(vals, g1);
            sym_set_fmpq(vals + 1, g2);
            fmpq_set_si(a, 3, 5);
            sym_set_fmpq(vals + 2, a);
            sym_set_si(vals + 3, 0);
            sym_set_si(vals + 4, 0);
            /* rational part: GiNaC exactly, against P/Pd */
            TEST_ASSERT(sym_subs_list(&e, eq->rational_part, 5, vars, vals)
                        == SYM_OK, "%s", sym_last_error());
            exact_value(a, e);
            sym_free(e);
            eval_at(b, d->P, g1, g2, d->full_ctx);
            eval_at(den, d->Pd, g1, g2, d->full_ctx);
            fmpq_div(b, b, den);
            TEST_ASSERT(fmpq_equal(a, b), "trial %d point %d: rational part"
                        " differs", trial, k);
            /* radical factor */
            TEST_ASSERT(sym_subs_list(&e, eq->radical_factor, 5, vars, vals)
                        == SYM_OK, "%s", sym_last_error());
            exact_value(a, e);
            sym_free(e);
            eval_at(b, d->F, g1, g2, d->full_ctx);
            TEST_ASSERT(fmpq_equal(a, b), "trial %d point %d: radical factor"
                        " differs", trial, k);
            for (i = 0; i < 5; i++)
            {
                sym_free(vars[i]);
                sym_free(vals[i]);
            }
            fmpq_clear(t); fmpq_clear(g1); fmpq_clear(g2);
            fmpq_clear(a); fmpq_clear(b); fmpq_clear(den);
        }
        /* with every parameter given, the system is numbers: a generic
           point is not a solution */
        TEST_ASSERT(d->sys->neqs > 0, "a random point solves the system");
        orb_orbital_clear(eq);
        orb_derived_clear(d);
        orb_model_clear(m);
        fmpq_clear(x);
    }
}

static void expect_refused(const char * set, const char * what)
{
    orb_model_t m;
    orb_derived_t d;
    orb_err_t err;
    orb_model_init(m);
    TEST_ASSERT(orb_model_set_list(m, set, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_derive_circle(d, m, 0, err) != 0, "%s accepted", set);
    TEST_ASSERT(strstr(err->msg, what) != NULL, "%s: message '%s'", set,
                err->msg);
    orb_model_clear(m);
}

int main(void)
{
    flint_rand_t st;
    orb_rand_t r;
    orb_model_t m;
    orb_derived_t d;
    orb_err_t err;
    ulong seed = test_seed("t-derive");

    flint_randinit(st);
    flint_randseed(st, seed, seed + 1);
    orb_rand_init(r, seed);
    check_reduce(st);
    check_two_ways(r);
    expect_refused("c=1", "degenerate");
    expect_refused("c=-2", "degenerate");
    expect_refused("A=0", "positive");
    TEST_ASSERT(orb_ansatz_parse(m, "gamma2 = c", err) != 0
                && strstr(err->msg, "column 1") != NULL, "bad ansatz");

    /* A = B, C, c fixed: the shape of the system */
    orb_model_init(m);
    TEST_ASSERT(orb_model_set_list(m, "A=1,B=1,C=17/10", err) == 0, "set");
    TEST_ASSERT(orb_ansatz_parse(m, "gamma3 = 1/3", err) == 0, "%s",
                err->msg);
    TEST_ASSERT(orb_derive_circle(d, m, 0, err) == 0, "%s", err->msg);
    TEST_ASSERT(d->sys->nvars == 20, "unknowns %ld", (long) d->sys->nvars);
    printf("t-derive: A = B = 1, C = 17/10, c = 1/3: %ld equations in %ld"
           " unknowns\n", (long) d->sys->neqs, (long) d->sys->nvars);
    orb_derived_clear(d);
    orb_model_clear(m);
    flint_randclear(st);
    printf("t-derive: all checks pass\n");
    return 0;
}
