/*
    t-sym-arith.c: tests of construction, arithmetic, substitution,
    differentiation, expansion, normal form, degree and coefficients, and
    the queries of sym.h.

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

/* Checks status st == SYM_OK and keeps the result. */
static sym_expr ok(int st, sym_expr * e, const char * what)
{
    TEST_ASSERT(st == SYM_OK, "%s: %d %s", what, st, sym_last_error());
    checks++;
    return keep(*e);
}

static int same(sym_expr a, sym_expr b)
{
    sym_expr d;
    int z;
    TEST_ASSERT(sym_sub(&d, a, b) == SYM_OK, "sub");
    TEST_ASSERT(sym_is_zero(&z, d) == SYM_OK, "is_zero: %s",
                sym_last_error());
    sym_free(d);
    return z;
}

/* The text of e, in one of 4 rotating buffers. */
static char * text(sym_expr e)
{
    static char buf[4][4096];
    static int k = 0;
    char * s;
    TEST_ASSERT(sym_get_str(&s, e, SYM_FORMAT_TEXT) == SYM_OK, "text");
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof(buf[k]), "%s", s);
    sym_str_free(s);
    return buf[k];
}

/* A small random generator (xorshift64*). */
static unsigned long long rng;
static unsigned long rnd(unsigned long n)
{
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return (unsigned long) ((rng * 2685821657736338717ULL) >> 33) % n;
}

/* A random expression in x, y: a polynomial plus a square root and an
   inverse of polynomials. */
static sym_expr random_expr(void)
{
    char buf[512];
    size_t k = 0;
    int nt = 1 + (int) rnd(4);
    for (int i = 0; i < nt; i++)
        k += (size_t) snprintf(buf + k, sizeof(buf) - k,
                               "%s%ld*x^%lu*y^%lu", i ? " + " : "",
                               (long) rnd(19) - 9, rnd(4), rnd(3));
    k += (size_t) snprintf(buf + k, sizeof(buf) - k,
                           " + %lu*sqrt(x^2 + %lu) - 1/(y^2 + %lu*x + 1)",
                           rnd(3), 1 + rnd(5), rnd(3));
    return P(buf);
}

static void test_construct(void)
{
    sym_expr a, b, c;
    fmpq_t q;
    CHECK(strcmp(text(ok(sym_set_si(&a, -42), &a, "set_si")), "-42") == 0,
          "set_si");
    fmpq_init(q);
    fmpz_ui_pow_ui(fmpq_numref(q), 2, 200);
    fmpz_neg(fmpq_numref(q), fmpq_numref(q));
    fmpz_ui_pow_ui(fmpq_denref(q), 3, 50);
    b = ok(sym_set_fmpq(&b, q), &b, "set_fmpq");
    CHECK(strcmp(text(b), "-16069380442589902755419620923411626025222029937"
                 "82792835301376/717897987691852588770249") == 0,
          "set_fmpq: %s", text(b));
    fmpq_clear(q);
    c = ok(sym_copy(&c, P("x + 1")), &c, "copy");
    CHECK(same(c, P("1 + x")), "copy");
    CHECK(sym_symbol(&a, "x1_") == SYM_OK, "symbol");
    keep(a);
    CHECK(sym_symbol(&a, "1x") == SYM_ERR_DOMAIN, "bad name 1x");
    CHECK(sym_symbol(&a, "") == SYM_ERR_DOMAIN, "empty name");
    CHECK(sym_symbol(&a, "a-b") == SYM_ERR_DOMAIN, "bad name a-b");
    CHECK(sym_symbol(&a, NULL) == SYM_ERR_DOMAIN, "NULL name");
    CHECK(sym_copy(&a, NULL) == SYM_ERR_DOMAIN, "NULL expression");
    CHECK(sym_set_fmpq(&a, NULL) == SYM_ERR_DOMAIN, "NULL fmpq");
    sym_free(NULL);
}

static void test_arith(void)
{
    sym_expr x = P("x"), y = P("y"), r = NULL, t;
    sym_expr zero = P("0"), two = P("2"), half = P("1/2");
    CHECK(same(ok(sym_add(&r, x, y), &r, "add"), P("y + x")), "add");
    CHECK(same(ok(sym_sub(&r, x, y), &r, "sub"), P("x - y")), "sub");
    CHECK(same(ok(sym_mul(&r, x, y), &r, "mul"), P("x*y")), "mul");
    CHECK(same(ok(sym_div(&r, x, y), &r, "div"), P("x/y")), "div");
    CHECK(same(ok(sym_neg(&r, x), &r, "neg"), P("-x")), "neg");
    CHECK(same(ok(sym_pow(&r, x, half), &r, "pow"), P("sqrt(x)")), "pow");
    CHECK(same(ok(sym_pow_si(&r, x, -3), &r, "pow_si"), P("1/x^3")),
          "pow_si");
    CHECK(same(ok(sym_sqrt(&r, P("4*x^2")), &r, "sqrt"), P("2*sqrt(x^2)")),
          "sqrt");
    CHECK(strcmp(text(ok(sym_sqrt(&r, P("9/4")), &r, "sqrt")), "3/2") == 0,
          "sqrt of a square");
    t = ok(sym_mul(&r, ok(sym_add(&r, x, y), &r, "a"),
                   ok(sym_sub(&r, x, y), &r, "b")), &r, "m");
    CHECK(same(t, P("x^2 - y^2")), "(x+y)(x-y)");
    r = NULL;
    CHECK(sym_div(&r, x, zero) == SYM_ERR_DIVZERO && r == NULL, "x/0");
    CHECK(strstr(sym_last_error(), "division by zero") != NULL, "msg");
    CHECK(sym_div(&r, x, P("y - y")) == SYM_ERR_DIVZERO, "x/(y-y)");
    CHECK(sym_pow_si(&r, zero, -1) == SYM_ERR_DIVZERO, "0^-1");
    CHECK(sym_pow(&r, zero, P("-2")) == SYM_ERR_DIVZERO, "0^-2");
    CHECK(sym_pow_si(&r, zero, 0) == SYM_ERR_DOMAIN, "0^0");
    CHECK(sym_sqrt(&r, P("-4")) == SYM_ERR_DOMAIN, "sqrt(-4)");
    CHECK(sym_pow(&r, P("-8"), P("1/3")) == SYM_ERR_DOMAIN, "(-8)^(1/3)");
    CHECK(same(ok(sym_pow(&r, P("-8"), two), &r, "(-8)^2"), P("64")),
          "(-8)^2");
    r = NULL;
    CHECK(sym_add(&r, x, NULL) == SYM_ERR_DOMAIN && r == NULL, "NULL b");
    CHECK(sym_mul(NULL, x, y) == SYM_ERR_DOMAIN, "NULL res");
}

static void test_subs_diff(void)
{
    sym_expr x = P("x"), y = P("y"), z = P("z"), r = NULL;
    sym_expr vars[3], vals[3];
    CHECK(same(ok(sym_subs(&r, P("x^2 + y"), x, P("y + 1")), &r, "subs"),
               P("(y + 1)^2 + y")), "subs");
    CHECK(sym_subs(&r, P("1/x"), x, P("0")) == SYM_ERR_DIVZERO,
          "subs pole");
    CHECK(sym_subs(&r, P("x"), P("2*x"), y) == SYM_ERR_DOMAIN,
          "subs non-symbol");
    vars[0] = x; vars[1] = y; vals[0] = y; vals[1] = x;
    CHECK(same(ok(sym_subs_list(&r, P("x - 2*y"), 2, vars, vals), &r,
                  "subs_list"), P("y - 2*x")), "simultaneous subs");
    CHECK(same(ok(sym_subs_list(&r, P("x + z"), 0, NULL, NULL), &r,
                  "subs_list 0"), P("x + z")), "subs none");
    vars[2] = x; vals[2] = z;
    CHECK(sym_subs_list(&r, P("x"), 3, vars, vals) == SYM_ERR_DOMAIN,
          "duplicate variable");
    CHECK(sym_subs_list(&r, P("x"), 1, NULL, vals) == SYM_ERR_DOMAIN,
          "NULL vars");
    CHECK(same(ok(sym_diff(&r, P("x^3*y + sqrt(x)"), x), &r, "diff"),
               P("3*x^2*y + 1/(2*sqrt(x))")), "diff");
    CHECK(same(ok(sym_diff(&r, P("abs(x)"), x), &r, "diff abs"),
               P("x/abs(x)")), "d abs(x) = x/abs(x) for real x");
    CHECK(same(ok(sym_diff(&r, P("y^2"), x), &r, "diff 0"), P("0")),
          "diff const");
    CHECK(sym_diff(&r, P("x"), P("x + 1")) == SYM_ERR_DOMAIN,
          "diff by non-symbol");
    /* product rule, random factors */
    for (int i = 0; i < 25; i++)
    {
        sym_expr f = random_expr(), g = random_expr(), fg, df, dg, a, b, s;
        fg = ok(sym_mul(&fg, f, g), &fg, "fg");
        df = ok(sym_diff(&df, f, x), &df, "df");
        dg = ok(sym_diff(&dg, g, x), &dg, "dg");
        a = ok(sym_mul(&a, df, g), &a, "df g");
        b = ok(sym_mul(&b, f, dg), &b, "f dg");
        s = ok(sym_add(&s, a, b), &s, "sum");
        CHECK(same(ok(sym_diff(&r, fg, x), &r, "d(fg)"), s),
              "product rule: f = %s", text(f));
        /* mixed partials commute */
        a = ok(sym_diff(&a, f, x), &a, "fx");
        a = ok(sym_diff(&a, a, y), &a, "fxy");
        b = ok(sym_diff(&b, f, y), &b, "fy");
        b = ok(sym_diff(&b, b, x), &b, "fyx");
        CHECK(same(a, b), "mixed partials");
    }
}

static void test_normal(void)
{
    sym_expr r = NULL, n = NULL, d = NULL, bad;
    int z;
    r = ok(sym_normal(&r, P("(x^2 - 1)/(x - 1)")), &r, "normal");
    CHECK(strcmp(text(r), text(P("x + 1"))) == 0, "normal: %s", text(r));
    CHECK(same(ok(sym_normal(&r, P("1/x + 1/y")), &r, "normal"),
               P("(x + y)/(x*y)")), "normal sum");
    bad = P("1/((x + 1)^2 - x^2 - 2*x - 1)");
    r = NULL;
    CHECK(sym_normal(&r, bad) == SYM_ERR_DIVZERO && r == NULL,
          "normal of 1/0: %s", sym_last_error());
    CHECK(sym_is_zero(&z, bad) == SYM_ERR_DIVZERO, "is_zero of 1/0");
    z = sym_numer_denom(&n, &d, bad);
    CHECK(z == SYM_ERR_DIVZERO && n == NULL && d == NULL,
          "numer_denom of 1/0: %d %s", z, sym_last_error());
    CHECK(sym_numer_denom(&n, &d, P("x/y + 1/x")) == SYM_OK, "numer_denom");
    keep(n);
    keep(d);
    CHECK(same(n, P("x^2 + y")) && same(d, P("x*y")), "num %s", text(n));
    CHECK(sym_numer_denom(&n, NULL, P("x")) == SYM_ERR_DOMAIN, "NULL den");
    r = ok(sym_expand(&r, P("(x + 1)^2 - (x - 1)^2")), &r, "expand");
    CHECK(strcmp(text(r), text(P("4*x"))) == 0, "expand: %s", text(r));
    CHECK(sym_is_zero(&z, P("x - x")) == SYM_OK && z == 1, "x - x");
    CHECK(sym_is_zero(&z, P("(x+1)^2 - x^2 - 2*x - 1")) == SYM_OK && z,
          "expanded zero");
    CHECK(sym_is_zero(&z, P("(x^2-1)/(x-1) - x - 1")) == SYM_OK && z,
          "rational zero");
    CHECK(sym_is_zero(&z, P("x - 1/1000000")) == SYM_OK && z == 0, "x");
    CHECK(sym_is_zero(NULL, P("x")) == SYM_ERR_DOMAIN, "NULL result");
}

static void test_degree_coeff(void)
{
    sym_expr x = P("x"), y = P("y"), e, r = NULL, s;
    long d;
    CHECK(sym_degree(&d, P("(x + 1)^3*y"), x) == SYM_OK && d == 3, "deg");
    CHECK(sym_degree(&d, P("(x + 1)^3*y"), y) == SYM_OK && d == 1, "deg");
    CHECK(sym_degree(&d, P("sqrt(y)*x^2 + abs(y)"), x) == SYM_OK && d == 2,
          "deg with non-polynomial coefficients");
    CHECK(sym_degree(&d, P("0"), x) == SYM_OK && d == 0, "deg 0");
    CHECK(sym_degree(&d, P("(x^2-1)/(x-1)"), x) == SYM_ERR_NOTPOLY,
          "unnormalised quotient");
    CHECK(sym_degree(&d, P("1/x"), x) == SYM_ERR_NOTPOLY, "deg 1/x");
    CHECK(strstr(sym_last_error(), "x^(-1)") != NULL, "%s",
          sym_last_error());
    CHECK(sym_degree(&d, P("sqrt(x)"), x) == SYM_ERR_NOTPOLY, "sqrt");
    CHECK(sym_degree(&d, P("x^2 + abs(x)"), x) == SYM_ERR_NOTPOLY, "abs");
    CHECK(sym_degree(&d, P("1/(x + 1)"), x) == SYM_ERR_NOTPOLY, "1/(x+1)");
    CHECK(sym_degree(&d, P("x"), P("2*x")) == SYM_ERR_DOMAIN, "non-symbol");
    CHECK(sym_degree(NULL, P("x"), x) == SYM_ERR_DOMAIN, "NULL deg");
    /* the coefficients reconstruct the expanded expression */
    e = P("(x + 2*y - 1/3)^5*(x - y)");
    CHECK(sym_degree(&d, e, x) == SYM_OK && d == 6, "deg 6");
    s = P("0");
    for (long k = 0; k <= d; k++)
    {
        sym_expr c, t, xk;
        long dc;
        c = ok(sym_coeff(&c, e, x, k), &c, "coeff");
        xk = ok(sym_pow_si(&xk, x, k), &xk, "x^k");
        t = ok(sym_mul(&t, c, xk), &t, "c x^k");
        s = ok(sym_add(&s, s, t), &s, "acc");
        CHECK(sym_degree(&dc, c, x) == SYM_OK && dc == 0, "coeff free of x");
    }
    CHECK(same(s, e), "coefficient sum");
    CHECK(strcmp(text(ok(sym_coeff(&r, e, x, 6), &r, "lc")), "1") == 0,
          "leading coefficient");
    CHECK(strcmp(text(ok(sym_coeff(&r, e, x, 7), &r, "c7")), "0") == 0,
          "beyond degree");
    CHECK(same(ok(sym_coeff(&r, P("x + 2*y/x"), x, -1), &r, "c-1"),
               P("2*y")), "Laurent coefficient");
    CHECK(strcmp(text(ok(sym_coeff(&r, e, x, 1L << 40), &r, "big")), "0")
          == 0, "huge index");
    r = NULL;
    CHECK(sym_coeff(&r, P("sqrt(x) + x"), x, 1) == SYM_ERR_NOTPOLY
          && r == NULL, "coeff of non-polynomial");
    CHECK(sym_coeff(&r, P("x"), P("1"), 1) == SYM_ERR_DOMAIN, "non-symbol");
}

static void test_queries(void)
{
    char ** names = NULL;
    size_t n = 99;
    int h;
    CHECK(sym_has(&h, P("x^2 + y"), P("x")) == SYM_OK && h == 1, "has x");
    CHECK(sym_has(&h, P("x^2 + y"), P("z")) == SYM_OK && h == 0, "no z");
    CHECK(sym_has(&h, P("x^2 + y"), NULL) == SYM_ERR_DOMAIN, "NULL var");
    CHECK(sym_symbols(&names, &n, P("b*a + c^2 + sqrt(a) + 3"))
          == SYM_OK && n == 3, "symbols");
    CHECK(strcmp(names[0], "a") == 0 && strcmp(names[1], "b") == 0
          && strcmp(names[2], "c") == 0, "sorted names");
    sym_names_free(names, n);
    CHECK(sym_symbols(&names, &n, P("7/2")) == SYM_OK && n == 0
          && names == NULL, "no symbols");
    sym_names_free(NULL, 0);
    CHECK(sym_symbols(NULL, &n, P("x")) == SYM_ERR_DOMAIN, "NULL names");
}

int main(void)
{
    rng = test_seed("t-sym-arith") * 2654435761ULL + 1;
    test_construct();
    test_arith();
    test_subs_diff();
    test_normal();
    test_degree_coeff();
    test_queries();
    for (size_t i = 0; i < npool; i++)
        sym_free(pool[i]);
    printf("t-sym-arith: %ld checks passed\n", checks);
    return 0;
}
