/*
    t-sym-eval.c: tests of sym_eval_d, sym_eval_arb and the compiled
    programs: exact values, Arb balls containing the double result for
    exactly representable inputs and the value at every point of the input
    balls, agreement of programs with the one-shot evaluators, and the
    domain failures (missing symbol, zero denominator, negative square
    root, overflow).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <math.h>
#include <string.h>
#include <time.h>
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

static sym_expr V[3];   /* x, y, z */

static int contains_d(const arb_t r, double d)
{
    arb_t t;
    int c;
    arb_init(t);
    arb_set_d(t, d);
    c = arb_contains(r, t);
    arb_clear(t);
    return c;
}

static double ev(const char * s, double x, double y)
{
    double vals[2] = {x, y}, r;
    int st = sym_eval_d(&r, P(s), 2, V, vals);
    TEST_ASSERT(st == SYM_OK, "eval_d '%s': %s", s, sym_last_error());
    return r;
}

/* Checks that evaluating s at (x, y) in double fails with SYM_ERR_DOMAIN
   and a message containing msg, leaving the result alone. */
static void ev_fail(const char * s, double x, double y, const char * msg)
{
    double vals[2] = {x, y}, r = 12345.0;
    int st = sym_eval_d(&r, P(s), 2, V, vals);
    CHECK(st == SYM_ERR_DOMAIN && r == 12345.0, "eval_d '%s' at (%g, %g) "
          "gave %d", s, x, y, st);
    CHECK(strstr(sym_last_error(), msg) != NULL, "'%s': message '%s'", s,
          sym_last_error());
}

/* Checks that evaluating s at the balls (x, y) fails with
   SYM_ERR_DOMAIN, leaving the result alone. */
static void arb_fail(const char * s, const char * x, const char * y)
{
    arb_t r;
    arb_ptr vals = _arb_vec_init(2);
    int st;
    arb_init(r);
    arb_set_si(r, 7);
    arb_set_str(vals, x, 64);
    arb_set_str(vals + 1, y, 64);
    st = sym_eval_arb(r, P(s), 2, V, vals, 64);
    CHECK(st == SYM_ERR_DOMAIN, "eval_arb '%s' at %s, %s gave %d", s, x, y,
          st);
    CHECK(arb_equal_si(r, 7), "result untouched");
    arb_clear(r);
    _arb_vec_clear(vals, 2);
}

static void test_double(void)
{
    double x[3] = {1.5, 2.0, 3.0}, r;
    CHECK(ev("x^2*y - 3/4*sqrt(x) + abs(y)/x", 4.0, -2.0) == -33.0,
          "exact value");
    CHECK(ev("(x + y)^3 - x^(-2)", 2.0, -1.0) == 0.75, "powers");
    CHECK(fabs(ev("x^(1/3)", 8.0, 0.0) - 2.0) < 1e-15, "cube root");
    CHECK(ev("x^(2/3)", 0.0, 0.0) == 0.0, "0^(2/3)");
    CHECK(ev("x^(5/2)", 4.0, 0.0) == 32.0, "x^(5/2)");
    CHECK(ev("x^(-3/2)", 4.0, 0.0) == 0.125, "x^(-3/2)");
    CHECK(ev("1.5e-3*x", 1000.0, 0.0) == 1.5, "decimal constant");
    CHECK(ev("x/10^400", 1.0, 0.0) == 0.0, "underflow to 0 is finite");
    CHECK(sym_eval_d(&r, P("sqrt(2) + 1/3"), 0, NULL, NULL) == SYM_OK
          && fabs(r - 1.74754689570642) < 1e-13, "no variables");
    CHECK(sym_eval_d(&r, P("x + y^2*z"), 3, V, x) == SYM_OK && r == 13.5,
          "three variables");
    ev_fail("x + z", 1.0, 2.0, "z");
    ev_fail("1/x", 0.0, 1.0, "division by zero");
    ev_fail("y + 1/(x - y)", 2.0, 2.0, "division by zero");
    ev_fail("x^(-5)", 0.0, 1.0, "division by zero");
    ev_fail("sqrt(x)", -1.0, 0.0, "square root of a negative");
    ev_fail("x^(3/2)", -4.0, 0.0, "square root of a negative");
    ev_fail("x^(1/3)", -8.0, 0.0, "negative");
    ev_fail("x^(-1/3)", 0.0, 0.0, "division by zero");
    ev_fail("x^1000", 10.0, 0.0, "non-finite");
    ev_fail("10^400*x", 1.0, 0.0, "non-finite");
    ev_fail("x*y", NAN, 1.0, "non-finite");
    ev_fail("x^y", 2.0, 2.0, "exponent");
    {
        sym_expr bad[2];
        bad[0] = V[0];
        bad[1] = P("2*y");
        CHECK(sym_eval_d(&r, P("x"), 2, bad, x) == SYM_ERR_DOMAIN,
              "variable not a symbol");
        bad[1] = V[0];
        CHECK(sym_eval_d(&r, P("x"), 2, bad, x) == SYM_ERR_DOMAIN,
              "duplicate variable");
    }
    CHECK(sym_eval_d(&r, P("x"), 2, V, NULL) == SYM_ERR_DOMAIN, "NULL vals");
    CHECK(sym_eval_d(NULL, P("x"), 2, V, x) == SYM_ERR_DOMAIN, "NULL res");
    CHECK(sym_eval_d(&r, NULL, 2, V, x) == SYM_ERR_DOMAIN, "NULL e");
}

/* Integer polynomials at dyadic points small enough that double
   arithmetic is exact: the Arb ball contains the double result. */
static void test_exact_points(flint_rand_t state)
{
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t p;
    arb_ptr balls = _arb_vec_init(3);
    arb_t r;
    arb_init(r);
    fmpq_mpoly_ctx_init(ctx, 3, ORD_LEX);
    fmpq_mpoly_init(p, ctx);
    for (int it = 0; it < 100; it++)
    {
        sym_expr e;
        double vals[3], d;
        fmpz_mpoly_randtest_bound(p->zpoly, state, 1 + n_randint(state, 20),
                                  8, 4, ctx->zctx);
        fmpq_one(p->content);
        CHECK(sym_set_fmpq_mpoly(&e, p, V, 3, ctx) == SYM_OK, "set");
        keep(e);
        for (int i = 0; i < 3; i++)
        {
            vals[i] = ((double) n_randint(state, 17) - 8.0) / 8.0;
            arb_set_d(balls + i, vals[i]);
        }
        CHECK(sym_eval_d(&d, e, 3, V, vals) == SYM_OK, "eval_d: %s",
              sym_last_error());
        CHECK(sym_eval_arb(r, e, 3, V, balls, 128) == SYM_OK, "eval_arb");
        CHECK(contains_d(r, d), "ball does not contain %.17g", d);
        CHECK(arb_is_exact(r), "exact inputs, exact result");
    }
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_ctx_clear(ctx);
    arb_clear(r);
    _arb_vec_clear(balls, 3);
}

/* Non-polynomial expressions: the ball at wide inputs contains the value
   at sample points of the inputs, and its midpoint is near the double
   result. */
static void test_balls(flint_rand_t state)
{
    static const char * const exprs[] = {
        "x^2*y - 3/4*sqrt(x) + abs(y - 1)/x",
        "sqrt(x^2 + y^2)^3 - (x + 1/3)^(-2)*y",
        "x^(1/3)*y^(-2) + x^(5/2)", "(x*y + 7/2)^7/(1 + x^2)"};
    arb_ptr wide = _arb_vec_init(2), pt = _arb_vec_init(2);
    arb_t r, rp;
    arb_init(r);
    arb_init(rp);
    for (size_t k = 0; k < sizeof(exprs) / sizeof(exprs[0]); k++)
    {
        sym_expr e = P(exprs[k]);
        for (int it = 0; it < 20; it++)
        {
            double mid[2], d;
            for (int i = 0; i < 2; i++)
            {
                /* centres in [0.5, 2.5], radius 2^-10 */
                mid[i] = 0.5 + (double) n_randint(state, 1 << 11) / 1024.0;
                arb_set_d(wide + i, mid[i]);
                mag_set_ui_2exp_si(arb_radref(wide + i), 1, -10);
            }
            CHECK(sym_eval_arb(r, e, 2, V, wide, 64) == SYM_OK, "wide: %s",
                  sym_last_error());
            CHECK(arb_is_finite(r), "finite");
            for (int s = 0; s < 5; s++)
            {
                for (int i = 0; i < 2; i++)
                {
                    /* an exact point of the input ball: mid + j 2^-19 */
                    double off = ((double) n_randint(state, 1025) - 512.0)
                                 * ldexp(1.0, -19);
                    arb_set_d(pt + i, mid[i] + off);
                    CHECK(arb_contains(wide + i, pt + i), "sample point");
                }
                CHECK(sym_eval_arb(rp, e, 2, V, pt, 256) == SYM_OK, "point");
                CHECK(arb_contains(r, rp), "%s: the wide ball misses the "
                      "value at a point", exprs[k]);
            }
            CHECK(sym_eval_d(&d, e, 2, V, mid) == SYM_OK, "double");
            arb_set_d(pt, mid[0]);
            arb_set_d(pt + 1, mid[1]);
            CHECK(sym_eval_arb(rp, e, 2, V, pt, 128) == SYM_OK, "mid");
            CHECK(fabs(arf_get_d(arb_midref(rp), ARF_RND_NEAR) - d)
                  <= 1e-12 * (1.0 + fabs(d)), "%s: double %.17g", exprs[k],
                  d);
        }
    }
    arb_clear(r);
    arb_clear(rp);
    _arb_vec_clear(wide, 2);
    _arb_vec_clear(pt, 2);
}

static void test_arb_fail(void)
{
    arb_t r;
    arb_ptr vals = _arb_vec_init(2);
    arb_init(r);
    arb_fail("1/x", "[0.5 +/- 1]", "1");
    arb_fail("1/(x - y)", "2", "2");
    arb_fail("y/x^3", "[0 +/- 1e-30]", "1");
    arb_fail("sqrt(x)", "[-0.1 +/- 0.2]", "1");
    arb_fail("sqrt(x)", "-1", "1");
    arb_fail("x^(1/3)", "-8", "1");
    arb_fail("x^(1/3)", "[0 +/- 0.5]", "1");
    arb_fail("x^(-2/3)", "0", "1");
    arb_fail("x + z", "1", "1");
    arb_fail("x^y", "1", "1");
    /* zero exactly is a non-negative ball */
    arb_zero(vals);
    arb_set_si(vals + 1, 8);
    CHECK(sym_eval_arb(r, P("sqrt(x) + x^(2/3) + y^(1/3)"), 2, V, vals, 64)
          == SYM_OK && arb_contains_si(r, 2), "sqrt(0) + 8^(1/3)");
    CHECK(sym_eval_arb(r, P("x"), 2, V, vals, 1) == SYM_ERR_DOMAIN,
          "precision 1");
    CHECK(sym_eval_arb(r, P("x"), 2, V, NULL, 64) == SYM_ERR_DOMAIN,
          "NULL vals");
    arb_clear(r);
    _arb_vec_clear(vals, 2);
}

static void test_prog(void)
{
    sym_expr es[3];
    sym_prog p = NULL, q = NULL;
    double vals[3] = {0.75, -1.25, 2.5}, out[3];
    arb_ptr balls = _arb_vec_init(3), aout = _arb_vec_init(3);
    arb_t a;
    arb_init(a);
    es[0] = P("(x + y)^2 + (x + y)^3 - sqrt(z)");
    es[1] = P("abs(y)^(3/2)/(x*z) + 5/7");
    es[2] = P("(x + y)^2*z^(1/3)");
    CHECK(sym_compile_vec(&p, 3, es, 3, V) == SYM_OK, "compile_vec: %s",
          sym_last_error());
    CHECK(sym_prog_nout(p) == 3 && sym_prog_nvars(p) == 3, "sizes");
    CHECK(sym_prog_eval_d(out, p, vals) == SYM_OK, "prog eval_d");
    for (int i = 0; i < 3; i++)
    {
        double d;
        arb_set_d(balls + i, vals[i]);
        mag_set_ui_2exp_si(arb_radref(balls + i), 1, -20);
        CHECK(sym_eval_d(&d, es[i], 3, V, vals) == SYM_OK && d == out[i],
              "program and sym_eval_d differ on output %d", i);
    }
    CHECK(sym_prog_eval_arb(aout, p, balls, 80) == SYM_OK, "prog arb");
    for (int i = 0; i < 3; i++)
    {
        CHECK(sym_eval_arb(a, es[i], 3, V, balls, 80) == SYM_OK, "arb");
        CHECK(arb_equal(a, aout + i), "program and sym_eval_arb differ");
    }
    /* common subexpressions are shared: x, y, x+y, ^2, ^3, + */
    CHECK(sym_compile(&q, P("(x + y)^2 + (x + y)^3"), 2, V) == SYM_OK,
          "compile");
    CHECK(sym_prog_length(q) == 6, "length %zu", sym_prog_length(q));
    sym_prog_free(q);
    /* failures leave outputs alone */
    out[0] = 99.0;
    vals[2] = -1.0;
    CHECK(sym_prog_eval_d(out, p, vals) == SYM_ERR_DOMAIN && out[0] == 99.0,
          "sqrt of negative z");
    arb_set_si(aout, 3);
    arb_set_str(balls + 2, "[0 +/- 0.1]", 64);
    CHECK(sym_prog_eval_arb(aout, p, balls, 64) == SYM_ERR_DOMAIN
          && arb_equal_si(aout, 3), "ball z contains 0");
    CHECK(sym_prog_eval_arb(aout, p, balls, 0) == SYM_ERR_DOMAIN, "prec 0");
    CHECK(sym_prog_eval_d(out, p, NULL) == SYM_ERR_DOMAIN, "NULL vals");
    CHECK(sym_prog_eval_d(out, NULL, vals) == SYM_ERR_DOMAIN, "NULL p");
    q = NULL;
    CHECK(sym_compile(&q, P("x + w"), 3, V) == SYM_ERR_DOMAIN && q == NULL,
          "missing symbol");
    CHECK(strstr(sym_last_error(), "w") != NULL, "%s", sym_last_error());
    CHECK(sym_compile_vec(&q, 1, NULL, 3, V) == SYM_ERR_DOMAIN, "NULL es");
    CHECK(sym_prog_nout(NULL) == 0 && sym_prog_nvars(NULL) == 0
          && sym_prog_length(NULL) == 0, "NULL program");
    sym_prog_free(p);
    sym_prog_free(NULL);
    arb_clear(a);
    _arb_vec_clear(balls, 3);
    _arb_vec_clear(aout, 3);
}

/* A polynomial of 1771 terms, compiled once, evaluated many times. */
static void test_large(void)
{
    sym_expr e, f;
    sym_prog p;
    double vals[3], d, ref;
    arb_ptr balls = _arb_vec_init(3);
    arb_t a;
    clock_t t0;
    int n = 300;
    arb_init(a);
    CHECK(sym_expand(&e, P("(x + 2*y + z/3 + 1)^20")) == SYM_OK, "expand");
    keep(e);
    f = P("(x + 2*y + z/3 + 1)^20");
    t0 = clock();
    CHECK(sym_compile(&p, e, 3, V) == SYM_OK, "compile large");
    for (int i = 0; i < n; i++)
    {
        vals[0] = 0.01 * i;
        vals[1] = 0.002 * i;
        vals[2] = 0.5;
        CHECK(sym_prog_eval_d(&d, p, vals) == SYM_OK, "eval large");
        CHECK(sym_eval_d(&ref, f, 3, V, vals) == SYM_OK, "eval factored");
        CHECK(fabs(d - ref) <= 1e-12 * (1.0 + fabs(ref)), "large: %.17g vs "
              "%.17g", d, ref);
    }
    for (int i = 0; i < 3; i++)
        arb_set_d(balls + i, vals[i]);
    CHECK(sym_prog_eval_arb(a, p, balls, 128) == SYM_OK, "arb large");
    CHECK(contains_d(a, ref) || fabs(ref - arf_get_d(arb_midref(a),
          ARF_RND_NEAR)) <= 1e-10 * fabs(ref), "arb large");
    printf("t-sym-eval: %zu instructions, %d double evaluations in %.3f s\n",
           sym_prog_length(p), n,
           (double) (clock() - t0) / CLOCKS_PER_SEC);
    sym_prog_free(p);
    arb_clear(a);
    _arb_vec_clear(balls, 3);
}

int main(void)
{
    unsigned long seed = test_seed("t-sym-eval");
    flint_rand_t state;
    flint_randinit(state);
    flint_randseed(state, seed, seed ^ 0x5851f42d4c957f2dUL);
    V[0] = P("x");
    V[1] = P("y");
    V[2] = P("z");
    test_double();
    test_exact_points(state);
    test_balls(state);
    test_arb_fail();
    test_prog();
    test_large();
    for (size_t i = 0; i < npool; i++)
        sym_free(pool[i]);
    flint_randclear(state);
    flint_cleanup();
    printf("t-sym-eval: %ld checks passed\n", checks);
    return 0;
}
