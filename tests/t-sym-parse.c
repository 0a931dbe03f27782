/*
    t-sym-parse.c: tests of sym_parse and sym_parse_strict: exact decimal
    literals, names as symbols, syntax errors with line and column,
    unknown names in strict mode, and the error state functions.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <string.h>
#include "sym.h"
#include "testutil.h"

static long checks = 0;
#define CHECK(cond, ...) \
    do { checks++; TEST_ASSERT(cond, __VA_ARGS__); } while (0)

static sym_expr pool[1024];
static size_t npool = 0;

/* Keeps e to be freed at the end. */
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

/* 1 if a - b is zero (after normalisation). */
static int same(sym_expr a, sym_expr b)
{
    sym_expr d;
    int z;
    TEST_ASSERT(sym_sub(&d, a, b) == SYM_OK, "sub");
    TEST_ASSERT(sym_is_zero(&z, d) == SYM_OK, "is_zero");
    sym_free(d);
    return z;
}

/* Checks that e prints as text exactly as want. */
static void check_text(sym_expr e, const char * want)
{
    char * s;
    CHECK(sym_get_str(&s, e, SYM_FORMAT_TEXT) == SYM_OK, "get_str");
    CHECK(strcmp(s, want) == 0, "text '%s', expected '%s'", s, want);
    sym_str_free(s);
}

/* Checks that parsing text fails with status st; for parse errors also
   the line, the column and the message (when msg is not NULL). */
static void check_fail(const char * text, int st, size_t line, size_t col,
                       const char * msg)
{
    sym_expr e = NULL;
    int r = sym_parse(&e, text);
    CHECK(r == st, "parse '%s' gave %d (%s), expected %d", text, r,
          sym_last_error(), st);
    CHECK(e == NULL, "output written on failure");
    CHECK(sym_last_error_line() == line && sym_last_error_column() == col,
          "'%s': line %zu column %zu, expected %zu %zu (%s)", text,
          sym_last_error_line(), sym_last_error_column(), line, col,
          sym_last_error());
    if (msg != NULL)
        CHECK(strcmp(sym_last_error(), msg) == 0, "message '%s', "
              "expected '%s'", sym_last_error(), msg);
}

static void test_numbers(void)
{
    static const char * const cases[][2] = {
        {"1.25", "5/4"}, {"1e-3", "1/1000"}, {"0.1", "1/10"},
        {"1E+2", "100"}, {"2.5e-3", "1/400"}, {".5", "1/2"}, {"5.", "5"},
        {"00012.500", "25/2"}, {"6.674e-11", "3337/50000000000000"},
        {"0.000", "0"}, {"-0.75", "-3/4"}, {"1e0", "1"},
        {"3.14159265358979323846264338327950288419716939937510",
         "31415926535897932384626433832795028841971693993751/"
         "10000000000000000000000000000000000000000000000000"},
        {"123456789012345678901234567890",
         "123456789012345678901234567890"},
        {"2^3^2", "512"}, {"2^-1", "1/2"}, {"-2^2", "-4"},
        {"(1/3 + 1/6) * 4", "2"}, {"sqrt(4)", "2"}, {"abs(-3/2)", "3/2"},
        {"3 # a comment", "3"}, {"1 +\n 2 # c\n + 3", "6"}};
    for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++)
        check_text(P(cases[i][0]), cases[i][1]);
    /* 1e-3 * 1000 is exactly 1: no floating point entered */
    check_text(P("1e-3 * 1000 - 1"), "0");
    check_text(P("0.1 + 0.2 - 0.3"), "0");
}

static void test_names(void)
{
    sym_expr x, a;
    CHECK(sym_symbol(&x, "x") == SYM_OK, "symbol");
    keep(x);
    CHECK(same(P("x"), x), "parsed x is the symbol x");
    CHECK(same(P("x + x"), P("2*x")), "x + x");
    /* I, Pi, Euler, Catalan are plain symbols, not GiNaC constants */
    CHECK(sym_symbol(&a, "I") == SYM_OK, "symbol I");
    keep(a);
    check_text(P("I*I"), "I^2");
    check_text(P("Pi - Pi"), "0");
    CHECK(!same(P("Euler"), P("Catalan")), "Euler, Catalan distinct");
    CHECK(same(P("x_1 + _y2"), P("_y2 + x_1")), "underscores in names");
    CHECK(same(P("sqrt(x)^2"), x), "sqrt");
    CHECK(same(P("x^(1/2)"), P("sqrt(x)")), "x^(1/2) is sqrt(x)");
    CHECK(same(P("-x^2"), P("-(x^2)")), "-x^2 = -(x^2)");
    CHECK(same(P("a/b/c"), P("a/(b*c)")), "/ is left-associative");
    CHECK(same(P("a-b-c"), P("a-(b+c)")), "- is left-associative");
    CHECK(same(P("+x - -x"), P("2*x")), "unary signs");
    CHECK(same(P("x^-2*x^2"), P("1")), "negative exponent");
    /* the text form parses back to the same expression */
    {
        static const char * const rt[] = {
            "3/2*x*y^2/(z^3*w) - 7", "(x+1)^5 - 2*x^(3/2) + x^(-1/2)/y",
            "abs(x - y)^3 + sqrt(x^2 + y^2)", "-x^(-1) - 1/3"};
        for (size_t i = 0; i < sizeof(rt) / sizeof(rt[0]); i++)
        {
            sym_expr e = P(rt[i]);
            char * s;
            CHECK(sym_get_str(&s, e, SYM_FORMAT_TEXT) == SYM_OK, "text");
            CHECK(same(P(s), e), "round trip of '%s' via '%s'", rt[i], s);
            sym_str_free(s);
        }
    }
}

static void test_errors(void)
{
    char deep[2 * 1100 + 2];
    sym_expr e;
    check_fail("a + * b", SYM_ERR_PARSE, 1, 5,
               "parse error at line 1, column 5: unexpected '*'");
    check_fail("x +\n  y *\n  (z + )", SYM_ERR_PARSE, 3, 8,
               "parse error at line 3, column 8: unexpected ')'");
    check_fail("x +\n\n# comment\n\t* y", SYM_ERR_PARSE, 4, 2, NULL);
    check_fail("x y", SYM_ERR_PARSE, 1, 3,
               "parse error at line 1, column 3: unexpected name 'y'");
    check_fail("x - 3 4", SYM_ERR_PARSE, 1, 7, NULL);
    check_fail("", SYM_ERR_PARSE, 1, 1,
               "parse error at line 1, column 1: unexpected end of input");
    check_fail("x -", SYM_ERR_PARSE, 1, 4, NULL);
    check_fail("(x + 1", SYM_ERR_PARSE, 1, 7, "parse error at line 1, "
               "column 7: expected ')' but found end of input");
    check_fail("x)", SYM_ERR_PARSE, 1, 2, NULL);
    check_fail("x**2", SYM_ERR_PARSE, 1, 3, NULL);
    check_fail("x @ y", SYM_ERR_PARSE, 1, 3,
               "parse error at line 1, column 3: invalid character '@'");
    check_fail("x + \xc3\xa9", SYM_ERR_PARSE, 1, 5, NULL);
    check_fail(" 2e", SYM_ERR_PARSE, 1, 2,
               "parse error at line 1, column 2: malformed number '2e'");
    check_fail("1..2", SYM_ERR_PARSE, 1, 1, NULL);
    check_fail("1.2.3", SYM_ERR_PARSE, 1, 1, NULL);
    check_fail("1e+", SYM_ERR_PARSE, 1, 1, NULL);
    check_fail("1e100001", SYM_ERR_PARSE, 1, 1, NULL);
    check_fail("y + sin(x)", SYM_ERR_PARSE, 1, 5, "parse error at line 1, "
               "column 5: unknown function 'sin'");
    check_fail("sqrt(x, y)", SYM_ERR_PARSE, 1, 1, "parse error at line 1, "
               "column 1: sqrt takes 1 argument, not 2");
    check_fail("abs()", SYM_ERR_PARSE, 1, 5, NULL);
    check_fail("{x, y}", SYM_ERR_PARSE, 1, 1, NULL);
    check_fail("x == y", SYM_ERR_PARSE, 1, 3, NULL);
    memset(deep, '(', 1100);
    deep[1100] = 'x';
    memset(deep + 1101, ')', 1100);
    deep[2201] = '\0';
    check_fail(deep, SYM_ERR_PARSE, 1, 1001, NULL);
    CHECK(strstr(sym_last_error(), "nested too deeply") != NULL, "%s",
          sym_last_error());
    deep[990] = 'x';
    memset(deep + 991, ')', 990);
    deep[1981] = '\0';
    e = P(deep);    /* 990 levels are fine */
    check_text(e, "x");
    /* not syntax errors: other statuses, line and column 0 */
    check_fail("1/0", SYM_ERR_DIVZERO, 0, 0,
               "division by zero at line 1, column 2");
    check_fail("y + 1/(x - x)", SYM_ERR_DIVZERO, 0, 0, NULL);
    check_fail("0^(-1)", SYM_ERR_DIVZERO, 0, 0, NULL);
    check_fail("0^0", SYM_ERR_DOMAIN, 0, 0, NULL);
    check_fail("sqrt(-4)", SYM_ERR_DOMAIN, 0, 0, NULL);
    check_fail("(-8)^(1/3)", SYM_ERR_DOMAIN, 0, 0, NULL);
    check_fail(NULL, SYM_ERR_DOMAIN, 0, 0, NULL);
    CHECK(sym_parse(NULL, "x") == SYM_ERR_DOMAIN, "NULL res");
}

static void test_strict(void)
{
    const char * const xy[] = {"x", "y"};
    sym_expr e = NULL;
    int st;
    CHECK(sym_parse_strict(&e, "x*y + sqrt(x) - abs(y)/3.5", xy, 2)
          == SYM_OK, "strict ok: %s", sym_last_error());
    keep(e);
    CHECK(same(e, P("x*y + sqrt(x) - 2/7*abs(y)")), "strict value");
    e = NULL;
    st = sym_parse_strict(&e, "x + z", xy, 2);
    CHECK(st == SYM_ERR_PARSE && e == NULL, "unknown name: %d", st);
    CHECK(strcmp(sym_last_error(), "parse error at line 1, column 5: "
                 "unknown name 'z'") == 0, "%s", sym_last_error());
    CHECK(sym_last_error_line() == 1 && sym_last_error_column() == 5,
          "strict position");
    st = sym_parse_strict(&e, "x\n  + y*qq", xy, 2);
    CHECK(st == SYM_ERR_PARSE && sym_last_error_line() == 2
          && sym_last_error_column() == 7
          && strstr(sym_last_error(), "unknown name 'qq'") != NULL,
          "strict multi-line: %s", sym_last_error());
    /* an unknown name is reported even if the syntax fails later */
    st = sym_parse_strict(&e, "w + * x", xy, 2);
    CHECK(st == SYM_ERR_PARSE && sym_last_error_column() == 1, "first");
    /* no names allowed at all */
    CHECK(sym_parse_strict(&e, "3 + 4", NULL, 0) == SYM_OK, "no names");
    keep(e);
    check_text(e, "7");
    CHECK(sym_parse_strict(&e, "x", NULL, 0) == SYM_ERR_PARSE, "no x");
    CHECK(sym_parse_strict(&e, "x + * y", xy, 2) == SYM_ERR_PARSE
          && sym_last_error_column() == 5, "strict syntax error");
    CHECK(sym_parse_strict(&e, "x", NULL, 2) == SYM_ERR_DOMAIN,
          "NULL allowed with nallowed > 0");
}

int main(void)
{
    CHECK(strcmp(sym_last_error(), "") == 0, "no error yet");
    CHECK(sym_last_error_line() == 0 && sym_last_error_column() == 0,
          "no position yet");
    test_numbers();
    test_names();
    test_errors();
    test_strict();
    /* a later failure of another kind clears the position */
    {
        sym_expr q;
        CHECK(sym_parse(&q, "a + * b") == SYM_ERR_PARSE, "parse error");
        CHECK(sym_symbol(&q, "1x") == SYM_ERR_DOMAIN, "bad name");
        CHECK(sym_last_error_line() == 0, "line reset");
    }
    for (size_t i = 0; i < npool; i++)
        sym_free(pool[i]);
    printf("t-sym-parse: %ld checks passed\n", checks);
    return 0;
}
