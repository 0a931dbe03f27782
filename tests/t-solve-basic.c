/*
    t-solve-basic.c: the exact solver on systems with a decomposition known
    by hand.
*/
#include <string.h>
#include "polysys.h"
#include "solve.h"
#include "testutil.h"

static slong ntests = 0;

/* Builds the system in the comma-separated unknowns vars from the
   ';'-separated equations eqs and conditions nz (may be NULL). */
static void build(orb_polysys_t S, const char * vars, const char * eqs,
                  const char * nz)
{
    char buf[1024], * names[32], * tok, * save;
    fmpq_mpoly_t p;
    slong n = 0;
    int pass;

    strcpy(buf, vars);
    for (tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",",
                                                             &save))
        names[n++] = tok;
    orb_polysys_init(S, n, (const char * const *) names);
    fmpq_mpoly_init(p, S->ctx);
    for (pass = 0; pass < 2; pass++)
    {
        const char * src = pass == 0 ? eqs : nz;
        if (src == NULL)
            continue;
        strcpy(buf, src);
        for (tok = strtok_r(buf, ";", &save); tok;
             tok = strtok_r(NULL, ";", &save))
        {
            if (fmpq_mpoly_set_str_pretty(p, tok,
                                          (const char **) S->names, S->ctx))
                TEST_FAIL("cannot parse %s", tok);
            if (pass == 0)
                orb_polysys_add_eq(S, p, "test");
            else
                orb_polysys_add_nonzero(S, p, "test");
        }
    }
    fmpq_mpoly_clear(p, S->ctx);
}

/* Returns 1 if some branch of res has a relation printing as rel. */
static int has_rel(const orb_solve_result_t res, const char * rel)
{
    slong i, j;
    int found = 0;
    for (i = 0; i < res->len; i++)
        for (j = 0; j < res->b[i].nrel; j++)
        {
            char * s = orb_branch_rel_str(res->b + i, j,
                                          (const char * const *) res->names,
                                          res->ctx);
            found |= (strcmp(s, rel) == 0);
            free(s);
        }
    return found;
}

/* Solves, checks completeness, branch count, dimensions (dims[] sorted
   decreasing, as the result is), number of triangular relations and the
   exact back-substitution of every equation into every branch. */
static void run(const char * vars, const char * eqs, const char * nz,
                slong nb, const slong * dims, slong ntri, const char * rel,
                slong nlimit)
{
    orb_polysys_t S;
    orb_solve_result_t res;
    slong i, t = 0;

    build(S, vars, eqs, nz);
    orb_solve_result_init(res, S);
    TEST_ASSERT(orb_solve(res, S, NULL) == ORB_SOLVE_COMPLETE,
                "incomplete on %s", eqs);
    if (res->len != nb)
    {
        orb_solve_result_fprint(stderr, res);
        TEST_FAIL("%s: %ld branches, expected %ld", eqs, (long) res->len,
                  (long) nb);
    }
    for (i = 0; i < nb; i++)
    {
        TEST_ASSERT(orb_branch_dim(res->b + i) == dims[i],
                    "%s: branch %ld has dim %ld", eqs, (long) i,
                    (long) orb_branch_dim(res->b + i));
        TEST_ASSERT(orb_branch_check(res->b + i, S->eqs, S->neqs, res->ctx),
                    "%s: back-substitution fails on branch %ld", eqs,
                    (long) i);
        TEST_ASSERT(!res->b[i].open, "open branch");
        t += res->b[i].tri->len;
    }
    TEST_ASSERT(t == ntri, "%s: %ld triangular relations", eqs, (long) t);
    if (res->nlimit != nlimit)
    {
        orb_solve_result_fprint(stderr, res);
        TEST_FAIL("%s: %ld branches in the closure of another, expected %ld",
                  eqs, (long) res->nlimit, (long) nlimit);
    }
    if (rel != NULL && !has_rel(res, rel))
    {
        orb_solve_result_fprint(stderr, res);
        TEST_FAIL("%s: no relation %s", eqs, rel);
    }
    orb_solve_result_clear(res);
    orb_polysys_clear(S);
    ntests++;
}

/* The same system with the equations in another order gives the same
   branch ids. */
static void check_ids(const char * vars, const char * e1, const char * e2)
{
    orb_polysys_t S, T;
    orb_solve_result_t r, q;
    slong i;

    build(S, vars, e1, NULL);
    build(T, vars, e2, NULL);
    orb_solve_result_init(r, S);
    orb_solve_result_init(q, T);
    orb_solve(r, S, NULL);
    orb_solve(q, T, NULL);
    TEST_ASSERT(r->len == q->len, "ids: branch counts differ");
    for (i = 0; i < r->len; i++)
        TEST_ASSERT(strcmp(r->b[i].id, q->b[i].id) == 0,
                    "ids differ: %s %s", r->b[i].id, q->b[i].id);
    orb_solve_result_clear(r);
    orb_solve_result_clear(q);
    orb_polysys_clear(S);
    orb_polysys_clear(T);
    ntests++;
}

static void check_limit(void)
{
    orb_polysys_t S;
    orb_solve_result_t res;
    orb_solve_opts_t opts;

    build(S, "x,y,z", "x*y;y*z;z*x", NULL);
    orb_solve_result_init(res, S);
    orb_solve_opts_init(opts);
    opts->max_steps = 3;
    TEST_ASSERT(orb_solve(res, S, opts) == ORB_SOLVE_INCOMPLETE,
                "limit not reported");
    TEST_ASSERT(res->status == ORB_SOLVE_INCOMPLETE && res->nopen > 0,
                "open branches not kept");
    TEST_ASSERT(res->b[res->len - 1].open, "open branch not last");
    orb_solve_result_clear(res);
    orb_polysys_clear(S);
    ntests++;
}

int main(void)
{
    static const slong d1[] = { 1 }, d11[] = { 1, 1 }, d111[] = { 1, 1, 1 };
    static const slong d322[] = { 3, 2, 2 }, d0[] = { 0 }, d2[] = { 2 };
    static const slong d21[] = { 2, 1 };

    run("x,y", "x*y;x*(y-1)", NULL, 1, d1, 0, "x = 0", 0);
    run("x,y,z", "x*y;y*z;z*x", NULL, 3, d111, 0, NULL, 0);
    run("x,y", "x^2-y^2", NULL, 2, d11, 0, "x = -y", 0);
    run("x,y", "x^2-y^2", NULL, 2, d11, 0, "x = y", 0);
    /* solved for b (constant coefficient): no split needed */
    run("a,b,x", "a*x+b", NULL, 1, d2, 0, "b = -a*x", 0);
    /* solved for a: a = -b*c/x, x != 0; the special cases x = 0 with
       b = 0 or c = 0 are limits of it (arcs x = t, b = -a t / c): the
       surface is irreducible, and they are kept, marked as such */
    run("a,b,c,x", "a*x+b*c", NULL, 3, d322, 0, "a = -b*c/(x)", 2);
    run("a,b,c,x", "a*x+b*c", NULL, 3, d322, 0, "b = 0", 2);
    /* x = 0, z = 0 with any y is a limit of y = -1 - z^2/x only along
       x = t^2 w, z = t v (an arc of order 2 in x) */
    run("x,y,z", "x*y+x+z^2", NULL, 2, d21, 0, "z = 0", 1);
    /* y = w, z = x w: its closure meets x = z = 0 in y = w only; the
       line y = w + 1 there is a component of its own */
    run("x,y,z,w", "x*y-z;x*w-z;(y-w-1)*(y-w)", NULL, 2, d21, 0,
        "y = w + 1", 0);
    run("x,y", "x*y", "x", 1, d1, 0, "y = 0", 0);
    run("x,y", "x*y;x-1", "y", 0, NULL, 0, NULL, 0);
    run("x,y", "x-1;x-2", NULL, 0, NULL, 0, NULL, 0);
    run("x,y", "x*y-1;x", NULL, 0, NULL, 0, NULL, 0);
    run("x,y", "x^2+y^2-1", NULL, 1, d1, 1, NULL, 0);
    run("x,y", "x^2-2;y^2-3", NULL, 1, d0, 2, NULL, 0);
    run("x,y,z", "x^2+y^2-1;x*z-1", NULL, 1, d1, 1, "x = 1/(z)", 0);
    run("x,y,z", "(x^2+y^2-1)*z", "z", 1, d2, 1, NULL, 0);
    /* the plane x = 0 absorbs the limit points of {y = 0, x != 0} */
    run("x,y,z", "x*y;x*z*(z-1)", NULL, 3, (const slong[]) { 2, 1, 1 }, 0,
        "x = 0", 0);
    check_ids("x,y,z", "x*y;y*z;z*x", "z*x;x*y;y*z");
    check_limit();
    printf("t-solve-basic: PASS (%ld systems)\n", (long) ntests);
    return 0;
}
