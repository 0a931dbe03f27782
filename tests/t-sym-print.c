/*
    t-sym-print.c: tests of sym_get_str: text, LaTeX and C output as exact
    strings on small cases, the C output of random expressions read back by
    a small evaluator of C arithmetic and compared with sym_eval_d, and the
    failures.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <math.h>
#include <string.h>
#include "sym.h"
#include "testutil.h"

static long checks = 0;
#define CHECK(cond, ...) \
    do { checks++; TEST_ASSERT(cond, __VA_ARGS__); } while (0)

static sym_expr pool[1024];
static size_t npool = 0;

static sym_expr P(const char * s)
{
    sym_expr e;
    int st = sym_parse(&e, s);
    TEST_ASSERT(st == SYM_OK, "parse '%s': %s", s, sym_last_error());
    TEST_ASSERT(npool < sizeof(pool) / sizeof(pool[0]), "pool full");
    pool[npool++] = e;
    return e;
}

static void check_str(const char * in, int format, const char * want)
{
    char * s = NULL;
    int st = sym_get_str(&s, P(in), format);
    CHECK(st == SYM_OK, "print '%s': %s", in, sym_last_error());
    CHECK(strcmp(s, want) == 0, "'%s' in format %d: got '%s', expected "
          "'%s'", in, format, s, want);
    sym_str_free(s);
}

/* ---- a small evaluator of the C subset the printer writes ---- */

static const char * cp;
static double cx, cy;

static double c_sum(void);

static void c_skip(void)
{
    while (*cp == ' ')
        cp++;
}

static double c_atom(void)
{
    double v;
    c_skip();
    if (*cp == '(')
    {
        cp++;
        v = c_sum();
        c_skip();
        TEST_ASSERT(*cp == ')', "C: expected ) at '%s'", cp);
        cp++;
        return v;
    }
    if (*cp == '-')
    {
        cp++;
        return -c_atom();
    }
    if (strncmp(cp, "sqrt(", 5) == 0 || strncmp(cp, "fabs(", 5) == 0
        || strncmp(cp, "pow(", 4) == 0)
    {
        int f = cp[0];
        double a, b = 0.0;
        cp = strchr(cp, '(') + 1;
        a = c_sum();
        c_skip();
        if (f == 'p')
        {
            TEST_ASSERT(*cp == ',', "C: expected , at '%s'", cp);
            cp++;
            b = c_sum();
            c_skip();
        }
        TEST_ASSERT(*cp == ')', "C: expected ) at '%s'", cp);
        cp++;
        return f == 's' ? sqrt(a) : f == 'f' ? fabs(a) : pow(a, b);
    }
    if (*cp == 'x' || *cp == 'y')
        return *cp++ == 'x' ? cx : cy;
    {
        char * end;
        TEST_ASSERT(*cp >= '0' && *cp <= '9', "C: bad atom '%s'", cp);
        v = strtod(cp, &end);
        TEST_ASSERT(strchr(cp, '.') != NULL && strchr(cp, '.') < end,
                    "C: number without '.0' at '%s'", cp);
        cp = end;
        return v;
    }
}

static double c_prod(void)
{
    double v = c_atom();
    for (;;)
    {
        c_skip();
        if (*cp == '*')
        {
            cp++;
            v *= c_atom();
        }
        else if (*cp == '/')
        {
            cp++;
            v /= c_atom();
        }
        else
            return v;
    }
}

static double c_sum(void)
{
    double v = c_prod();
    for (;;)
    {
        c_skip();
        if (*cp == '+')
        {
            cp++;
            v += c_prod();
        }
        else if (*cp == '-' && cp[1] == ' ')
        {
            cp++;
            v -= c_prod();
        }
        else
            return v;
    }
}

static double c_eval(const char * s, double x, double y)
{
    double v;
    cp = s;
    cx = x;
    cy = y;
    v = c_sum();
    c_skip();
    TEST_ASSERT(*cp == '\0', "C: trailing '%s' in '%s'", cp, s);
    return v;
}

/* ---- tests ---- */

static void test_text_latex(void)
{
    check_str("(x + 1)^2", SYM_FORMAT_TEXT, "(1+x)^2");
    check_str("x^(-2)", SYM_FORMAT_TEXT, "x^(-2)");
    check_str("1.25*sqrt(x)", SYM_FORMAT_TEXT, "5/4*sqrt(x)");
    check_str("abs(x)^3", SYM_FORMAT_TEXT, "abs(x)^3");
    check_str("-7/3", SYM_FORMAT_TEXT, "-7/3");
    check_str("0", SYM_FORMAT_TEXT, "0");
    check_str("x^2", SYM_FORMAT_LATEX, "x^{2}");
    check_str("1/x", SYM_FORMAT_LATEX, "\\frac{1}{x}");
    check_str("sqrt(x)", SYM_FORMAT_LATEX, "\\sqrt{x}");
    check_str("5/4", SYM_FORMAT_LATEX, "\\frac{5}{4}");
    check_str("abs(x)", SYM_FORMAT_LATEX, "{|x|}");
    check_str("(x+1)^2", SYM_FORMAT_LATEX, "{(1+x)}^{2}");
}

static void test_c_strings(void)
{
    static const char * const cases[][2] = {
        {"x^2", "x*x"}, {"x^3", "x*x*x"}, {"x^4", "x*x*x*x"},
        {"x^5", "pow(x, 5.0)"}, {"x^-1", "1.0/x"}, {"x^-2", "1.0/(x*x)"},
        {"x^-5", "1.0/pow(x, 5.0)"}, {"sqrt(x)", "sqrt(x)"},
        {"x^(3/2)", "x*sqrt(x)"}, {"x^(5/2)", "x*x*sqrt(x)"},
        {"x^(-1/2)", "1.0/sqrt(x)"}, {"x^(-3/2)", "1.0/(x*sqrt(x))"},
        {"abs(x)", "fabs(x)"}, {"-x", "-x"}, {"-3", "-3.0"}, {"0", "0.0"},
        {"7/3", "7.0/3.0"}, {"-7/3", "-7.0/3.0"}, {"2*x", "2.0*x"},
        {"x/3", "(1.0/3.0)*x"}, {"-x/3", "-(1.0/3.0)*x"},
        {"3/(2*x)", "(3.0/2.0)/x"}, {"x + 1/2", "x + 1.0/2.0"},
        {"1 - x", "-x + 1.0"}, {"(x+1)^2", "pow(x + 1.0, 2.0)"},
        {"sqrt(x+1)", "sqrt(x + 1.0)"},
        {"(x+1)^(3/2)", "(x + 1.0)*sqrt(x + 1.0)"},
        {"(x+1)/(x-1)", "(x + 1.0)/(x - 1.0)"}, {"sqrt(2)", "sqrt(2.0)"},
        {"sqrt(x^2+1)^5", "pow(x*x + 1.0, 2.0)*sqrt(x*x + 1.0)"},
        {"123456789012345678901234567890*x",
         "123456789012345678901234567890.0*x"},
        {"1.5e-20", "3.0/200000000000000000000.0"}};
    for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++)
        check_str(cases[i][0], SYM_FORMAT_C, cases[i][1]);
}

/* A step of a 64-bit linear congruential generator. */
static unsigned long long lcg(unsigned long long r)
{
    return r * 6364136223846793005ULL + 1442695040888963407ULL;
}

/* Random expressions in x, y: the C text read back equals sym_eval_d. */
static void test_c_random(unsigned long seed)
{
    static const char * const atoms[] = {
        "x", "y", "(x + 1/3)", "sqrt(x^2 + 1)", "abs(y - 2)", "(x*y + 7/2)",
        "(y^2 + 1)^(-1)", "x^(3/2)", "2/5", "(x - y)^5", "y^(-3)",
        "sqrt(x)^(-3)", "(1 + x)^(5/2)"};
    const size_t na = sizeof(atoms) / sizeof(atoms[0]);
    unsigned long long r = lcg(seed);
    sym_expr vars[2];
    vars[0] = P("x");
    vars[1] = P("y");
    for (int it = 0; it < 200; it++)
    {
        char buf[512], * s;
        size_t k = 0;
        double vals[2], d, c;
        int nt = 1 + (int) ((r >> 33) % 4);
        for (int i = 0; i < nt; i++)
        {
            r = lcg(r);
            k += (size_t) snprintf(buf + k, sizeof(buf) - k, "%s%d*%s*%s",
                                   i ? " + " : "",
                                   (int) ((r >> 40) % 11) - 5,
                                   atoms[(r >> 20) % na],
                                   atoms[(r >> 50) % na]);
        }
        r = lcg(r);
        vals[0] = 0.25 + (double) ((r >> 30) % 1000) / 250.0;
        vals[1] = -2.0 + (double) ((r >> 45) % 1000) / 200.0;
        if (vals[1] == 0.0)
            vals[1] = 0.5;
        CHECK(sym_get_str(&s, P(buf), SYM_FORMAT_C) == SYM_OK, "C of %s: %s",
              buf, sym_last_error());
        CHECK(sym_eval_d(&d, P(buf), 2, vars, vals) == SYM_OK, "eval %s: %s",
              buf, sym_last_error());
        c = c_eval(s, vals[0], vals[1]);
        CHECK(fabs(c - d) <= 1e-9 * (1.0 + fabs(d)), "%s -> %s at (%g, %g):"
              " C %.17g, eval %.17g", buf, s, vals[0], vals[1], c, d);
        sym_str_free(s);
    }
}

static void test_failures(void)
{
    static const char * const bad[] = {"x^y", "x^(1/3)", "2^x",
                                       "(x+1)^(-2/3)"};
    char * s = NULL;
    for (size_t i = 0; i < sizeof(bad) / sizeof(bad[0]); i++)
    {
        CHECK(sym_get_str(&s, P(bad[i]), SYM_FORMAT_C) == SYM_ERR_DOMAIN
              && s == NULL, "C of %s should fail", bad[i]);
        CHECK(strstr(sym_last_error(), "cannot print in C") != NULL, "%s",
              sym_last_error());
        /* text and LaTeX print anything */
        CHECK(sym_get_str(&s, P(bad[i]), SYM_FORMAT_TEXT) == SYM_OK, "text");
        sym_str_free(s);
        s = NULL;
        CHECK(sym_get_str(&s, P(bad[i]), SYM_FORMAT_LATEX) == SYM_OK, "tex");
        sym_str_free(s);
        s = NULL;
    }
    CHECK(sym_get_str(&s, P("x"), 99) == SYM_ERR_DOMAIN && s == NULL,
          "unknown format");
    CHECK(sym_get_str(NULL, P("x"), SYM_FORMAT_TEXT) == SYM_ERR_DOMAIN,
          "NULL out");
    CHECK(sym_get_str(&s, NULL, SYM_FORMAT_TEXT) == SYM_ERR_DOMAIN,
          "NULL expression");
    sym_str_free(NULL);
}

int main(void)
{
    unsigned long seed = test_seed("t-sym-print");
    test_text_latex();
    test_c_strings();
    test_c_random(seed);
    test_failures();
    for (size_t i = 0; i < npool; i++)
        sym_free(pool[i]);
    printf("t-sym-print: %ld checks passed\n", checks);
    return 0;
}
