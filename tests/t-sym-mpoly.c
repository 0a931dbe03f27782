/*
    t-sym-mpoly.c: tests of the conversions between expressions and
    fmpq_mpoly: random polynomials with large coefficients round-trip
    exactly (directly, through printed text, through FLINT's own printer),
    expression arithmetic agrees with FLINT's, and non-polynomials are
    refused with a message naming the offending part.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <string.h>
#include "sym.h"
#include "testutil.h"

static long checks = 0;
#define CHECK(cond, ...) \
    do { checks++; TEST_ASSERT(cond, __VA_ARGS__); } while (0)

static sym_expr pool[4096];
static size_t npool = 0;

static sym_expr keep(sym_expr e)
{
    TEST_ASSERT(npool < sizeof(pool) / sizeof(pool[0]), "pool full");
    pool[npool++] = e;
    return e;
}

static sym_expr P(const char * s)
{
    sym_expr e;
    int st = sym_parse(&e, s);
    TEST_ASSERT(st == SYM_OK, "parse '%s': %s", s, sym_last_error());
    return keep(e);
}

static const char * names[3] = {"x", "y", "z"};

static void print_poly(const char * what, const fmpq_mpoly_t p,
                       const fmpq_mpoly_ctx_t ctx)
{
    char * s = fmpq_mpoly_get_str_pretty(p, names, ctx);
    fprintf(stderr, "%s = %s\n", what, s);
    flint_free(s);
}

/* Converts e to a polynomial, which must succeed. */
static void get(fmpq_mpoly_t p, sym_expr e, sym_expr * vars, size_t n,
                const fmpq_mpoly_ctx_t ctx)
{
    int st = sym_get_fmpq_mpoly(p, e, vars, n, ctx);
    TEST_ASSERT(st == SYM_OK, "get_fmpq_mpoly: %s", sym_last_error());
}

static sym_expr set(const fmpq_mpoly_t p, sym_expr * vars, size_t n,
                    const fmpq_mpoly_ctx_t ctx)
{
    sym_expr e;
    int st = sym_set_fmpq_mpoly(&e, p, vars, n, ctx);
    TEST_ASSERT(st == SYM_OK, "set_fmpq_mpoly: %s", sym_last_error());
    return keep(e);
}

static void test_random(flint_rand_t state, sym_expr * vars)
{
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t p, q, r, s;
    fmpq_mpoly_ctx_init(ctx, 3, ORD_DEGREVLEX);
    fmpq_mpoly_init(p, ctx);
    fmpq_mpoly_init(q, ctx);
    fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_init(s, ctx);
    for (int it = 0; it < 60; it++)
    {
        sym_expr e, f, g;
        char * str;
        fmpq_mpoly_randtest_bound(p, state, 1 + n_randint(state, 30),
                                  1 + n_randint(state, 300),
                                  1 + n_randint(state, 8), ctx);
        fmpq_mpoly_randtest_bound(q, state, 1 + n_randint(state, 10),
                                  1 + n_randint(state, 100),
                                  1 + n_randint(state, 5), ctx);
        /* polynomial -> expression -> polynomial */
        e = set(p, vars, 3, ctx);
        get(r, e, vars, 3, ctx);
        if (!fmpq_mpoly_equal(p, r, ctx))
        {
            print_poly("p", p, ctx);
            print_poly("r", r, ctx);
        }
        CHECK(fmpq_mpoly_equal(p, r, ctx), "round trip %d", it);
        /* through our text output and the parser */
        CHECK(sym_get_str(&str, e, SYM_FORMAT_TEXT) == SYM_OK, "text");
        get(r, P(str), vars, 3, ctx);
        CHECK(fmpq_mpoly_equal(p, r, ctx), "text round trip: %s", str);
        sym_str_free(str);
        /* through FLINT's printer and the parser */
        str = fmpq_mpoly_get_str_pretty(p, names, ctx);
        get(r, P(str), vars, 3, ctx);
        CHECK(fmpq_mpoly_equal(p, r, ctx), "FLINT text: %s", str);
        flint_free(str);
        /* arithmetic: expression product vs FLINT product */
        f = set(q, vars, 3, ctx);
        CHECK(sym_mul(&g, e, f) == SYM_OK, "mul");
        keep(g);
        get(r, g, vars, 3, ctx);
        fmpq_mpoly_mul(s, p, q, ctx);
        CHECK(fmpq_mpoly_equal(r, s, ctx), "product %d", it);
        CHECK(sym_sub(&g, e, f) == SYM_OK, "sub");
        keep(g);
        get(r, g, vars, 3, ctx);
        fmpq_mpoly_sub(s, p, q, ctx);
        CHECK(fmpq_mpoly_equal(r, s, ctx), "difference %d", it);
        /* derivative vs FLINT's */
        CHECK(sym_diff(&g, e, vars[1]) == SYM_OK, "diff");
        keep(g);
        get(r, g, vars, 3, ctx);
        fmpq_mpoly_derivative(s, p, 1, ctx);
        CHECK(fmpq_mpoly_equal(r, s, ctx), "derivative %d", it);
    }
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_clear(q, ctx);
    fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_clear(s, ctx);
    fmpq_mpoly_ctx_clear(ctx);
}

static void test_fixed(sym_expr * vars)
{
    fmpq_mpoly_ctx_t ctx, ctx2;
    fmpq_mpoly_t p, r;
    sym_expr yx[2], e;
    fmpq_mpoly_ctx_init(ctx, 3, ORD_LEX);
    fmpq_mpoly_ctx_init(ctx2, 2, ORD_LEX);
    fmpq_mpoly_init(p, ctx);
    fmpq_mpoly_init(r, ctx);
    /* not expanded: (x + y)^5 */
    get(r, P("(x + y)^5 - z*(x - 1/2)^2"), vars, 3, ctx);
    fmpq_mpoly_set_str_pretty(p, "(x + y)^5 - z*(x - 1/2)^2", names, ctx);
    CHECK(fmpq_mpoly_equal(p, r, ctx), "expanded on input");
    /* exact large numbers */
    get(r, P("(2^300 + 1)/3^100*x*y^7 - 10^50/7"), vars, 3, ctx);
    fmpq_mpoly_set_str_pretty(p, "(2^300 + 1)/3^100*x*y^7 - 10^50/7",
                              names, ctx);
    CHECK(fmpq_mpoly_equal(p, r, ctx), "big coefficients");
    e = set(p, vars, 3, ctx);
    CHECK(sym_sub(&e, e, P("(2^300 + 1)/3^100*x*y^7 - 10^50/7")) == SYM_OK,
          "sub");
    keep(e);
    get(r, e, vars, 3, ctx);
    CHECK(fmpq_mpoly_is_zero(r, ctx), "big coefficients back");
    /* constant and zero */
    get(r, P("7/3"), vars, 3, ctx);
    CHECK(fmpq_mpoly_length(r, ctx) == 1, "constant");
    fmpq_mpoly_zero(p, ctx);
    e = set(p, vars, 3, ctx);
    get(r, e, vars, 3, ctx);
    CHECK(fmpq_mpoly_is_zero(r, ctx), "zero");
    get(r, P("x - x + (y+1)^2 - y^2 - 2*y - 1"), vars, 3, ctx);
    CHECK(fmpq_mpoly_is_zero(r, ctx), "cancels to zero");
    /* variable order follows vars[] */
    yx[0] = vars[1];
    yx[1] = vars[0];
    {
        fmpq_mpoly_t a, b;
        const char * ab[2] = {"y", "x"};
        fmpq_mpoly_init(a, ctx2);
        fmpq_mpoly_init(b, ctx2);
        get(a, P("3*x^2*y + y^5"), yx, 2, ctx2);
        fmpq_mpoly_set_str_pretty(b, "3*x^2*y + y^5", ab, ctx2);
        CHECK(fmpq_mpoly_equal(a, b, ctx2), "variable order");
        /* the reverse conversion may take any expressions as values */
        {
            sym_expr vals[2], w;
            vals[0] = P("x + 1");
            vals[1] = P("2");
            CHECK(sym_set_fmpq_mpoly(&w, a, vals, 2, ctx2) == SYM_OK, "set");
            keep(w);
            CHECK(sym_sub(&w, w, P("12*(x + 1) + (x + 1)^5")) == SYM_OK,
                  "sub");
            keep(w);
            CHECK(sym_expand(&w, w) == SYM_OK, "expand");
            keep(w);
            get(r, w, vars, 3, ctx);
            CHECK(fmpq_mpoly_is_zero(r, ctx), "evaluation by set");
        }
        fmpq_mpoly_clear(a, ctx2);
        fmpq_mpoly_clear(b, ctx2);
    }
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_ctx_clear(ctx);
    fmpq_mpoly_ctx_clear(ctx2);
}

static void test_errors(sym_expr * vars)
{
    static const char * const bad[][2] = {
        {"1/x", "x^(-1)"}, {"sqrt(x)", "sqrt(x)"}, {"x^(1/2)", "sqrt(x)"},
        {"x + w", "w"}, {"abs(y)*x", "abs(y)"}, {"x^(3/2) + 1", "x^(3/2)"},
        {"1/(x + y)", ")^(-1)"}, {"x^y", "x^y"},
        {"2^(1/2)*x", "sqrt(2)"}};
    fmpq_mpoly_ctx_t ctx, ctx2;
    fmpq_mpoly_t p, keepp;
    sym_expr dup[3], notsym[3], e;
    fmpq_mpoly_ctx_init(ctx, 3, ORD_LEX);
    fmpq_mpoly_ctx_init(ctx2, 2, ORD_LEX);
    fmpq_mpoly_init(p, ctx);
    fmpq_mpoly_init(keepp, ctx);
    fmpq_mpoly_set_str_pretty(keepp, "x*y + 1", names, ctx);
    for (size_t i = 0; i < sizeof(bad) / sizeof(bad[0]); i++)
    {
        int st;
        fmpq_mpoly_set(p, keepp, ctx);
        st = sym_get_fmpq_mpoly(p, P(bad[i][0]), vars, 3, ctx);
        CHECK(st == SYM_ERR_NOTPOLY, "'%s' gave %d", bad[i][0], st);
        CHECK(strstr(sym_last_error(), bad[i][1]) != NULL, "'%s': message "
              "'%s' does not name %s", bad[i][0], sym_last_error(),
              bad[i][1]);
        CHECK(fmpq_mpoly_equal(p, keepp, ctx), "output untouched");
    }
    /* a non-polynomial that expands to a polynomial is fine */
    get(p, P("x^(-2)*x^3 + (x + 1)/(x + 1)"), vars, 3, ctx);
    CHECK(sym_get_fmpq_mpoly(p, P("x"), vars, 2, ctx) == SYM_ERR_DOMAIN,
          "nvars does not match the context");
    dup[0] = vars[0];
    dup[1] = vars[1];
    dup[2] = vars[0];
    CHECK(sym_get_fmpq_mpoly(p, P("x"), dup, 3, ctx) == SYM_ERR_DOMAIN,
          "duplicate variable");
    notsym[0] = vars[0];
    notsym[1] = P("2*y");
    notsym[2] = vars[2];
    CHECK(sym_get_fmpq_mpoly(p, P("x"), notsym, 3, ctx) == SYM_ERR_DOMAIN,
          "variable not a symbol");
    CHECK(sym_get_fmpq_mpoly(p, NULL, vars, 3, ctx) == SYM_ERR_DOMAIN,
          "NULL expression");
    CHECK(sym_set_fmpq_mpoly(&e, keepp, vars, 2, ctx) == SYM_ERR_DOMAIN,
          "set: nvars does not match");
    CHECK(sym_set_fmpq_mpoly(&e, keepp, NULL, 3, ctx) == SYM_ERR_DOMAIN,
          "set: NULL vars");
    CHECK(sym_set_fmpq_mpoly(NULL, keepp, vars, 3, ctx) == SYM_ERR_DOMAIN,
          "set: NULL res");
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_clear(keepp, ctx);
    fmpq_mpoly_ctx_clear(ctx);
    fmpq_mpoly_ctx_clear(ctx2);
}

int main(void)
{
    unsigned long seed = test_seed("t-sym-mpoly");
    flint_rand_t state;
    sym_expr vars[3];
    flint_randinit(state);
    flint_randseed(state, seed, seed ^ 0x9e3779b97f4a7c15UL);
    for (int i = 0; i < 3; i++)
        vars[i] = P(names[i]);
    test_random(state, vars);
    test_fixed(vars);
    test_errors(vars);
    for (size_t i = 0; i < npool; i++)
        sym_free(pool[i]);
    flint_randclear(state);
    flint_cleanup();
    printf("t-sym-mpoly: %ld checks passed\n", checks);
    return 0;
}
