/*
    t-sym-frac.c: tests of sym_get_fmpq_mpoly_frac, a rational expression
    as a reduced fraction of fmpq_mpoly.  Random rational expressions
    (sums, products, quotients, integer powers, shared subexpressions)
    give the fraction of GiNaC's normal form up to a constant factor, in
    lowest terms with a monic denominator; fractions built with a known
    common factor come back with it cancelled; anything that is not a
    rational function in the variables is refused with a message naming
    it and the outputs untouched.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <string.h>
#include "sym.h"
#include "testutil.h"

static long checks = 0;
#define CHECK(cond, ...) \
    do { checks++; TEST_ASSERT(cond, __VA_ARGS__); } while (0)

static const char * names[4] = {"x", "y", "z", "w"};

static sym_expr P(const char * s)
{
    sym_expr e;
    int st = sym_parse(&e, s);
    TEST_ASSERT(st == SYM_OK, "parse '%s': %s", s, sym_last_error());
    return e;
}

static void print_expr(const char * what, const sym_expr e)
{
    char * s = NULL;
    if (sym_get_str(&s, e, SYM_FORMAT_TEXT) == SYM_OK)
        fprintf(stderr, "%s = %s\n", what, s);
    sym_str_free(s);
}

static void print_frac(const char * what, const fmpq_mpoly_t n,
                       const fmpq_mpoly_t d, const fmpq_mpoly_ctx_t ctx)
{
    char * a = fmpq_mpoly_get_str_pretty(n, names, ctx);
    char * b = fmpq_mpoly_get_str_pretty(d, names, ctx);
    fprintf(stderr, "%s = (%s) / (%s)\n", what, a, b);
    flint_free(a);
    flint_free(b);
}

/* A random rational expression of the given depth over x, y, z; sub is a
   subexpression that may be used again (shared). */
static sym_expr rand_expr(flint_rand_t st, int depth, const sym_expr * vars,
                          const sym_expr sub)
{
    sym_expr a, b, r = NULL;
    ulong k = depth <= 0 ? 0 : n_randint(st, 9);
    if (k == 0 || k == 1)
    {
        if (n_randint(st, 3) == 0)
        {
            fmpq_t q;
            fmpq_init(q);
            fmpz_set_si(fmpq_numref(q), (slong) n_randint(st, 11) - 5);
            fmpz_set_ui(fmpq_denref(q), 1 + n_randint(st, 4));
            fmpq_canonicalise(q);
            sym_set_fmpq(&r, q);
            fmpq_clear(q);
        }
        else
            sym_copy(&r, vars[n_randint(st, 3)]);
        return r;
    }
    if (k == 2 && sub != NULL)
    {
        sym_copy(&r, sub);
        return r;
    }
    a = rand_expr(st, depth - 1, vars, sub);
    b = rand_expr(st, depth - 1, vars, sub);
    switch (k)
    {
        case 2: case 3: sym_add(&r, a, b); break;
        case 4: sym_sub(&r, a, b); break;
        case 5: sym_mul(&r, a, b); break;
        case 6:
            /* a quotient, unless b is the number 0 */
            if (sym_div(&r, a, b) != SYM_OK)
                sym_copy(&r, a);
            break;
        case 7:
            if (sym_pow_si(&r, a, (long) n_randint(st, 4)) != SYM_OK)
                sym_copy(&r, b);
            break;
        default:
            if (sym_pow_si(&r, a, -1 - (long) n_randint(st, 2)) != SYM_OK)
                sym_copy(&r, b);
            break;
    }
    sym_free(a);
    sym_free(b);
    return r;
}

/* Checks that n/d is in lowest terms with d monic. */
static void check_reduced(const fmpq_mpoly_t n, const fmpq_mpoly_t d,
                          const fmpq_mpoly_ctx_t ctx, int it)
{
    fmpq_mpoly_t g;
    fmpq_t lc;
    fmpq_mpoly_init(g, ctx);
    fmpq_init(lc);
    fmpq_mpoly_gcd(g, n, d, ctx);
    CHECK(fmpq_mpoly_is_one(g, ctx), "%d: not in lowest terms", it);
    fmpq_mpoly_get_term_coeff_fmpq(lc, d, 0, ctx);
    CHECK(fmpq_is_one(lc), "%d: denominator not monic", it);
    fmpq_clear(lc);
    fmpq_mpoly_clear(g, ctx);
}

/* Returns 1 if a = k b for a nonzero number k. */
static int equal_up_to_constant(const fmpq_mpoly_t a, const fmpq_mpoly_t b,
                                const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t x, y;
    int r;
    if (fmpq_mpoly_is_zero(a, ctx) || fmpq_mpoly_is_zero(b, ctx))
        return fmpq_mpoly_is_zero(a, ctx) && fmpq_mpoly_is_zero(b, ctx);
    fmpq_mpoly_init(x, ctx);
    fmpq_mpoly_init(y, ctx);
    fmpq_mpoly_make_monic(x, a, ctx);
    fmpq_mpoly_make_monic(y, b, ctx);
    r = fmpq_mpoly_equal(x, y, ctx);
    fmpq_mpoly_clear(x, ctx);
    fmpq_mpoly_clear(y, ctx);
    return r;
}

static void test_random(flint_rand_t st, const sym_expr * vars,
                        const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t n, d, gn, gd, s, t;
    int it, done = 0;
    fmpq_mpoly_init(n, ctx);
    fmpq_mpoly_init(d, ctx);
    fmpq_mpoly_init(gn, ctx);
    fmpq_mpoly_init(gd, ctx);
    fmpq_mpoly_init(s, ctx);
    fmpq_mpoly_init(t, ctx);
    for (it = 0; it < 400; it++)
    {
        sym_expr sub = rand_expr(st, 2, vars, NULL);
        sym_expr e = rand_expr(st, 2 + (int) n_randint(st, 4), vars, sub);
        sym_expr en = NULL, ed = NULL;
        int r = sym_get_fmpq_mpoly_frac(n, d, e, vars, 3, ctx);
        int g = sym_numer_denom(&en, &ed, e);
        if (g != SYM_OK)
        {
            /* a denominator that vanishes identically: refused too */
            CHECK(r == SYM_ERR_DIVZERO, "%d: GiNaC refused (%d), the"
                  " fraction gave %d", it, g, r);
        }
        else
        {
            if (r != SYM_OK)
                print_expr("e", e);
            CHECK(r == SYM_OK, "%d: %s", it, sym_last_error());
            CHECK(sym_get_fmpq_mpoly(gn, en, vars, 3, ctx) == SYM_OK
                  && sym_get_fmpq_mpoly(gd, ed, vars, 3, ctx) == SYM_OK,
                  "%d: GiNaC's normal form is not polynomial", it);
            check_reduced(n, d, ctx, it);
            /* the same value, and the same fraction up to a constant */
            fmpq_mpoly_mul(s, n, gd, ctx);
            fmpq_mpoly_mul(t, gn, d, ctx);
            if (!fmpq_mpoly_equal(s, t, ctx))
            {
                print_expr("e", e);
                print_frac("fraction", n, d, ctx);
                print_frac("GiNaC", gn, gd, ctx);
            }
            CHECK(fmpq_mpoly_equal(s, t, ctx), "%d: another value", it);
            CHECK(equal_up_to_constant(n, gn, ctx)
                  && equal_up_to_constant(d, gd, ctx),
                  "%d: not GiNaC's fraction up to a constant", it);
            done += !fmpq_mpoly_is_fmpq(d, ctx);
        }
        sym_free(en);
        sym_free(ed);
        sym_free(e);
        sym_free(sub);
    }
    /* the random expressions did exercise fractions */
    CHECK(done > 100, "only %d non-polynomial fractions", done);
    fmpq_mpoly_clear(n, ctx);
    fmpq_mpoly_clear(d, ctx);
    fmpq_mpoly_clear(gn, ctx);
    fmpq_mpoly_clear(gd, ctx);
    fmpq_mpoly_clear(s, ctx);
    fmpq_mpoly_clear(t, ctx);
}

/* p r / (q r) + s / (q u), unexpanded, with p, q, r, s, u random: the
   result is (p u + s) / (q u) reduced; and a sum over q r whose
   numerator is a multiple of r. */
static void test_structure(flint_rand_t st, const sym_expr * vars,
                           const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t p[5], n, d, en, ed, g;
    int it, i;
    for (i = 0; i < 5; i++)
        fmpq_mpoly_init(p[i], ctx);
    fmpq_mpoly_init(n, ctx);
    fmpq_mpoly_init(d, ctx);
    fmpq_mpoly_init(en, ctx);
    fmpq_mpoly_init(ed, ctx);
    fmpq_mpoly_init(g, ctx);
    for (it = 0; it < 40; it++)
    {
        sym_expr x[5], e, t;
        for (i = 0; i < 5; i++)
        {
            do
                fmpq_mpoly_randtest_bound(p[i], st, 1 + n_randint(st, 6),
                                          20, 1 + n_randint(st, 4), ctx);
            while (fmpq_mpoly_is_zero(p[i], ctx));
            CHECK(sym_set_fmpq_mpoly(x + i, p[i], vars, 3, ctx) == SYM_OK,
                  "set");
        }
        /* e = x0 x2 / (x1 x2) + x3 / (x1 x4) */
        sym_mul(&e, x[0], x[2]);
        sym_div(&t, e, x[1]);
        sym_free(e);
        sym_div(&e, t, x[2]);
        sym_free(t);
        t = e;
        {
            sym_expr a, b;
            sym_div(&a, x[3], x[1]);
            sym_div(&b, a, x[4]);
            sym_add(&e, t, b);
            sym_free(a);
            sym_free(b);
        }
        sym_free(t);
        CHECK(sym_get_fmpq_mpoly_frac(n, d, e, vars, 3, ctx) == SYM_OK,
              "%d: %s", it, sym_last_error());
        check_reduced(n, d, ctx, it);
        fmpq_mpoly_mul(en, p[0], p[4], ctx);
        fmpq_mpoly_add(en, en, p[3], ctx);
        fmpq_mpoly_mul(ed, p[1], p[4], ctx);
        fmpq_mpoly_gcd(g, en, ed, ctx);
        fmpq_mpoly_div(en, en, g, ctx);
        fmpq_mpoly_div(ed, ed, g, ctx);
        fmpq_mpoly_mul(en, en, d, ctx);
        fmpq_mpoly_mul(ed, ed, n, ctx);
        CHECK(fmpq_mpoly_equal(en, ed, ctx), "%d: another value", it);
        sym_free(e);
        /* (p0 p2 - p3) / (p1 p2) + p3 / (p1 p2) = p0 / p1: the sum must
           cancel p2 */
        fmpq_mpoly_mul(en, p[0], p[2], ctx);
        fmpq_mpoly_sub(en, en, p[3], ctx);
        sym_free(x[0]);
        CHECK(sym_set_fmpq_mpoly(x, en, vars, 3, ctx) == SYM_OK, "set");
        sym_mul(&t, x[1], x[2]);
        {
            sym_expr a, b;
            sym_div(&a, x[0], t);
            sym_div(&b, x[3], t);
            sym_add(&e, a, b);
            sym_free(a);
            sym_free(b);
        }
        sym_free(t);
        CHECK(sym_get_fmpq_mpoly_frac(n, d, e, vars, 3, ctx) == SYM_OK,
              "%d: %s", it, sym_last_error());
        check_reduced(n, d, ctx, it);
        fmpq_mpoly_mul(en, p[0], d, ctx);
        fmpq_mpoly_mul(ed, p[1], n, ctx);
        CHECK(fmpq_mpoly_equal(en, ed, ctx), "%d: another value", it);
        for (i = 0; i < 5; i++)
            sym_free(x[i]);
        sym_free(e);
    }
    for (i = 0; i < 5; i++)
        fmpq_mpoly_clear(p[i], ctx);
    fmpq_mpoly_clear(n, ctx);
    fmpq_mpoly_clear(d, ctx);
    fmpq_mpoly_clear(en, ctx);
    fmpq_mpoly_clear(ed, ctx);
    fmpq_mpoly_clear(g, ctx);
}

static void test_errors(const sym_expr * vars, const fmpq_mpoly_ctx_t ctx)
{
    static const char * const bad[][3] = {
        {"sqrt(x)", "sqrt(x)", ""}, {"x^(1/3)/y", "x^(1/3)", ""},
        {"x + w", "w", ""}, {"abs(y)*x + 1", "abs(y)", ""},
        {"1/(x + y)^(3/2)", ")^(-3/2)", ""}, {"x^y", "x^y", ""},
        {"2^(1/2)*x", "sqrt(2)", ""},
        {"1/(x*(x + 1) - x^2 - x) + y", "division by zero: (", "DIVZERO"},
        {"(y*(y + 1) - y^2 - y)/(x*(x + 1) - x^2 - x)", "division by zero",
         "DIVZERO"}};
    fmpq_mpoly_t n, d, keep;
    sym_expr dup[3], e;
    size_t i;
    fmpq_mpoly_init(n, ctx);
    fmpq_mpoly_init(d, ctx);
    fmpq_mpoly_init(keep, ctx);
    fmpq_mpoly_set_str_pretty(keep, "x*y + 1", names, ctx);
    for (i = 0; i < sizeof(bad) / sizeof(bad[0]); i++)
    {
        int want = bad[i][2][0] ? SYM_ERR_DIVZERO : SYM_ERR_NOTPOLY, r;
        fmpq_mpoly_set(n, keep, ctx);
        fmpq_mpoly_set(d, keep, ctx);
        e = P(bad[i][0]);
        r = sym_get_fmpq_mpoly_frac(n, d, e, vars, 3, ctx);
        CHECK(r == want, "'%s' gave %d", bad[i][0], r);
        CHECK(strstr(sym_last_error(), bad[i][1]) != NULL, "'%s': message"
              " '%s' does not name %s", bad[i][0], sym_last_error(),
              bad[i][1]);
        CHECK(fmpq_mpoly_equal(n, keep, ctx)
              && fmpq_mpoly_equal(d, keep, ctx), "outputs untouched");
        sym_free(e);
    }
    e = P("x/y");
    CHECK(sym_get_fmpq_mpoly_frac(n, n, e, vars, 3, ctx) == SYM_ERR_DOMAIN,
          "num and den the same");
    CHECK(sym_get_fmpq_mpoly_frac(n, d, e, vars, 2, ctx) == SYM_ERR_DOMAIN,
          "nvars does not match the context");
    dup[0] = vars[0];
    dup[1] = vars[1];
    dup[2] = vars[0];
    CHECK(sym_get_fmpq_mpoly_frac(n, d, e, dup, 3, ctx) == SYM_ERR_DOMAIN,
          "duplicate variable");
    CHECK(sym_get_fmpq_mpoly_frac(n, d, NULL, vars, 3, ctx)
          == SYM_ERR_DOMAIN, "NULL expression");
    sym_free(e);
    /* zero, numbers, and a fraction whose denominator is a number */
    e = P("(x + 1)^2 - x^2 - 2*x - 1");
    CHECK(sym_get_fmpq_mpoly_frac(n, d, e, vars, 3, ctx) == SYM_OK
          && fmpq_mpoly_is_zero(n, ctx) && fmpq_mpoly_is_one(d, ctx),
          "zero is 0/1");
    sym_free(e);
    e = P("(3*x + 6*y)/(4*(x + 2*y)*z^2)");
    fmpq_mpoly_set_str_pretty(keep, "3/4", names, ctx);
    CHECK(sym_get_fmpq_mpoly_frac(n, d, e, vars, 3, ctx) == SYM_OK
          && fmpq_mpoly_equal(n, keep, ctx), "3/4 / z^2: numerator");
    fmpq_mpoly_set_str_pretty(keep, "z^2", names, ctx);
    CHECK(fmpq_mpoly_equal(d, keep, ctx), "3/4 / z^2: denominator");
    sym_free(e);
    fmpq_mpoly_clear(n, ctx);
    fmpq_mpoly_clear(d, ctx);
    fmpq_mpoly_clear(keep, ctx);
}

int main(void)
{
    unsigned long seed = test_seed("t-sym-frac");
    flint_rand_t state;
    fmpq_mpoly_ctx_t ctx;
    sym_expr vars[3];
    int i;
    flint_randinit(state);
    flint_randseed(state, seed, seed ^ 0x9e3779b97f4a7c15UL);
    fmpq_mpoly_ctx_init(ctx, 3, ORD_LEX);
    for (i = 0; i < 3; i++)
        vars[i] = P(names[i]);
    test_random(state, vars, ctx);
    test_structure(state, vars, ctx);
    test_errors(vars, ctx);
    for (i = 0; i < 3; i++)
        sym_free(vars[i]);
    fmpq_mpoly_ctx_clear(ctx);
    flint_randclear(state);
    flint_cleanup();
    printf("t-sym-frac: %ld checks passed\n", checks);
    return 0;
}
