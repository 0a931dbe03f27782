/*
    t-solve-arc.c: the arc test of solve_arc.c on branches written by hand,
    where the answer is known, in both directions.

    Y: y = z^2/x, w = z^2/x (x != 0), free x, z, u; its closure is
    {x y = z^2, y = w}.  Where x = z = 0 it contains exactly the points
    with y = w, reached by x = t^2 a, z = t b (y = w = b^2/a): an arc of
    order 2 in x.  So, all lying where the denominator x vanishes and all
    satisfying the cleared relations of Y:
      {x = z = 0, y = w}              (u free)  in the closure;
      {x = z = u = 0, y = w}                    in the closure;
      {x = z = u = 0}                 (y, w free) not: arcs reach only its
                                      part y = w, which must not be
                                      mistaken for the whole;
      {x = z = 0, y = w, u = 1}                 in the closure.
    And Y2: y = (-x - v^2)/x (free x, v) contains {x = 0, v = 0}
    (y free) in its closure only along x = t^2 a, v = t b.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <string.h>
#include "solve.h"
#include "testutil.h"

#define NV 6    /* x y z w u v */

static const char * names[NV] = { "x", "y", "z", "w", "u", "v" };

static void parse(fmpq_mpoly_t p, const char * s, const fmpq_mpoly_ctx_t ctx)
{
    if (fmpq_mpoly_set_str_pretty(p, s, names, ctx))
        TEST_FAIL("cannot parse %s", s);
}

static slong var(const char * s)
{
    slong i;
    for (i = 0; i < NV; i++)
        if (strcmp(names[i], s) == 0)
            return i;
    TEST_FAIL("no unknown %s", s);
    return -1;
}

/* Sets b to the closed branch with nonzero factors nz ("f;g", may be
   empty) and relations rels ("x=num/den;..." in solving order, each
   den a product of the nonzero factors). */
static void make_branch(orb_branch_t b, const char * nz, const char * rels,
                        const fmpq_mpoly_ctx_t ctx)
{
    char buf[512], * tok, * save;
    fmpq_mpoly_t n, d;
    fmpq_mpoly_init(n, ctx);
    fmpq_mpoly_init(d, ctx);
    orb_branch_init(b, NV);
    strcpy(buf, nz);
    for (tok = strtok_r(buf, ";", &save); tok; tok = strtok_r(NULL, ";", &save))
    {
        parse(n, tok, ctx);
        TEST_ASSERT(orb_branch_add_nonzero(b, n, ctx), "nonzero %s", tok);
    }
    strcpy(buf, rels);
    for (tok = strtok_r(buf, ";", &save); tok; tok = strtok_r(NULL, ";", &save))
    {
        char * eq = strchr(tok, '='), * sl;
        TEST_ASSERT(eq != NULL, "relation %s", tok);
        *eq = '\0';
        sl = strchr(eq + 1, '/');
        if (sl != NULL)
        {
            *sl = '\0';
            parse(d, sl + 1, ctx);
        }
        else
            fmpq_mpoly_one(d, ctx);
        parse(n, eq + 1, ctx);
        TEST_ASSERT(orb_branch_substitute(b, var(tok), n, d, ctx),
                    "relation %s", tok);
    }
    b->open = 0;
    fmpq_mpoly_clear(n, ctx);
    fmpq_mpoly_clear(d, ctx);
}

static void check(const char * xnz, const char * xrels, const char * ynz,
                  const char * yrels, int expect, const fmpq_mpoly_ctx_t ctx)
{
    orb_branch_t x, y;
    int got;
    make_branch(x, xnz, xrels, ctx);
    make_branch(y, ynz, yrels, ctx);
    got = orb_branch_in_closure_by_arc(x, y, ctx);
    if (got != expect)
        TEST_FAIL("{%s} in the closure of {%s}: got %d, expected %d",
                  xrels, yrels, got, expect);
    got = orb_branch_contained(x, y, ORB_CONTAIN_CLOSURE, ctx);
    if (got != (expect ? ORB_CONTAIN_BY_ARC : 0))
        TEST_FAIL("orb_branch_contained({%s}, {%s}): got %d, expected %d",
                  xrels, yrels, got, expect);
    TEST_ASSERT(!orb_branch_contained(x, y, ORB_CONTAIN_SET, ctx),
                "{%s} is not a subset of {%s}", xrels, yrels);
    orb_branch_clear(x, ctx);
    orb_branch_clear(y, ctx);
}

int main(void)
{
    fmpq_mpoly_ctx_t ctx;
    const char * Y = "y=z^2/x;w=z^2/x";
    fmpq_mpoly_ctx_init(ctx, NV, ORD_LEX);

    check("", "x=0;z=0;y=w", "x", Y, 1, ctx);
    check("", "x=0;z=0;u=0;y=w", "x", Y, 1, ctx);
    check("", "x=0;z=0;u=0", "x", Y, 0, ctx);
    check("", "x=0;z=0;u=1;y=w", "x", Y, 1, ctx);
    check("", "x=0;v=0", "x", "y=-x-v^2/x", 1, ctx);
    /* a point where y = z^2/x has no limit at all: z stays nonzero */
    check("", "x=0;z=1;w=y", "x", Y, 0, ctx);

    fmpq_mpoly_ctx_clear(ctx);
    printf("t-solve-arc: PASS (6 pairs)\n");
    return 0;
}
