/*
    testutil.h: shared helpers of the test programs.  Random tests take their
    seed from ORBITAL_SEED (default below), print it, and print every input
    before failing.
*/
#ifndef TESTUTIL_H
#define TESTUTIL_H

#include <stdio.h>
#include <stdlib.h>
#include "orbital_libs.h"

#define TEST_DEFAULT_SEED 20261214UL

/* Returns the seed of this run (ORBITAL_SEED or the default), printed. */
static inline unsigned long test_seed(const char * name)
{
    const char * s = getenv("ORBITAL_SEED");
    unsigned long seed = s ? strtoul(s, NULL, 10) : TEST_DEFAULT_SEED;
    printf("%s: seed %lu (set ORBITAL_SEED to change)\n", name, seed);
    return seed;
}

#define TEST_FAIL(...) \
    do { \
        fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__); \
        fprintf(stderr, __VA_ARGS__); \
        fprintf(stderr, "\n"); \
        abort(); \
    } while (0)

#define TEST_ASSERT(cond, ...) \
    do { if (!(cond)) TEST_FAIL(__VA_ARGS__); } while (0)

#endif
