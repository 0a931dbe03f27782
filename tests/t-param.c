/* t-param.c: exact reading of parameter values. */
#include <string.h>
#include "orbital.h"
#include "testutil.h"

static void check_ok(const char * text, const char * expect)
{
    fmpq_t x, y;
    size_t col;
    const char * why;
    fmpq_init(x);
    fmpq_init(y);
    TEST_ASSERT(orb_parse_rational(x, text, &col, &why) == 0,
                "'%s' refused: %s at %zu", text, why, col);
    TEST_ASSERT(fmpq_set_str(y, expect, 10) == 0, "bad expectation");
    fmpq_canonicalise(y);
    TEST_ASSERT(fmpq_equal(x, y), "'%s' read wrongly", text);
    fmpq_clear(x);
    fmpq_clear(y);
}

static void check_bad(const char * text, size_t expect_col,
                      const char * expect_why)
{
    fmpq_t x;
    size_t col;
    const char * why = "";
    fmpq_init(x);
    TEST_ASSERT(orb_parse_rational(x, text, &col, &why) != 0,
                "'%s' accepted", text);
    TEST_ASSERT(col == expect_col, "'%s': column %zu, expected %zu", text,
                col, expect_col);
    TEST_ASSERT(strstr(why, expect_why) != NULL, "'%s': reason '%s'", text,
                why);
    fmpq_clear(x);
}

int main(void)
{
    orb_rand_t r;
    ulong seed = test_seed("t-param");
    long i, n = 0;

    check_ok("17/10", "17/10");
    check_ok("-3", "-3");
    check_ok("+4/6", "2/3");
    check_ok("1.25e-3", "1/800");
    check_ok("0.1", "1/10");
    check_ok("2E3", "2000");
    check_ok(".5", "1/2");
    check_ok("  7 ", "7");
    check_ok("3.14159265358979323846264338327950288419716939937510",
             "314159265358979323846264338327950288419716939937510/"
             "100000000000000000000000000000000000000000000000000");
    check_bad("1/0", 2, "zero denominator");
    check_bad("", 0, "expected a number");
    check_bad("abc", 0, "expected a number");
    check_bad("1.2.3", 3, "unexpected character");
    check_bad("1e", 2, "exponent");
    check_bad("/3", 0, "before '/'");
    check_bad("3/", 2, "after '/'");
    check_bad("1e999999999", 10, "exponent too large");
    check_bad("nan", 0, "expected a number");

    /* random rationals printed and read back */
    orb_rand_init(r, seed);
    for (i = 0; i < 1000; i++)
    {
        fmpq_t x, y;
        size_t col;
        const char * why;
        char * s;
        fmpq_init(x);
        fmpq_init(y);
        orb_rand_fmpq(x, r, -5, 5, 1 + orb_rand_u64(r) % 100000, 0);
        s = fmpq_get_str(NULL, 10, x);
        TEST_ASSERT(orb_parse_rational(y, s, &col, &why) == 0
                    && fmpq_equal(x, y), "round trip of %s", s);
        flint_free(s);
        fmpq_clear(x);
        fmpq_clear(y);
        n++;
    }
    printf("t-param: %ld round trips, all cases pass\n", n);
    return 0;
}
