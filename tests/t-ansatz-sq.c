/*
    t-ansatz-sq.c: the ansatz gamma3^2 = P(gamma1) (doc/ansatz.md).
    - orb_reduce_orbit_sq: p and p00 + gamma2 p10 + gamma3 p01 + gamma2
      gamma3 p11 agree exactly at rational points of the orbit (random p,
      random P adjusted through a random rational point of the sphere).
    - gamma3^2 = c^2: P is a square, the tool derives gamma3 = c (the same
      system, the note says so); the four-way split forced anyway
      (ORB_DERIVE_SPLIT_ALWAYS) gives Pn, F whose values at gamma3 = c give
      the equations of gamma3 = c, and at gamma3 = -c those of gamma3 = c
      with c -> -c (the sign of c).
    - The Bobylev-Steklov branch: tests/t-ansatz-bs.c.
    - Bad texts refused with their column.
*/
#include <math.h>
#include <string.h>
#include "classify.h"
#include "testutil.h"

#define HEAVY "data/models/heavy-gyrostat.model"

/* A random rational point (x, y, z) of the unit sphere. */
static void sphere_point(fmpq * x, flint_rand_t st)
{
    fmpq_t u, v, n, t;
    fmpq_init(u); fmpq_init(v); fmpq_init(n); fmpq_init(t);
    fmpq_randtest(u, st, 4);
    fmpq_randtest(v, st, 4);
    fmpq_mul(n, u, u);
    fmpq_addmul(n, v, v);
    fmpq_add_si(t, n, 1);               /* 1 + u^2 + v^2 */
    fmpq_mul_2exp(x + 0, u, 1);
    fmpq_div(x + 0, x + 0, t);
    fmpq_mul_2exp(x + 1, v, 1);
    fmpq_div(x + 1, x + 1, t);
    fmpq_sub_si(x + 2, n, 1);
    fmpq_neg(x + 2, x + 2);
    fmpq_div(x + 2, x + 2, t);
    fmpq_clear(u); fmpq_clear(v); fmpq_clear(n); fmpq_clear(t);
}

static void check_reduce(flint_rand_t st)
{
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t p, g, rec, m;
    fmpq_mpoly_struct q[4];
    fmpq pt[5], * ptr[5];
    fmpq_t a, b;
    int i, k;
    /* x1, x2 (unknowns), gamma1, gamma2, gamma3 */
    fmpq_mpoly_ctx_init(ctx, 5, ORD_LEX);
    fmpq_mpoly_init(p, ctx); fmpq_mpoly_init(g, ctx);
    fmpq_mpoly_init(rec, ctx); fmpq_mpoly_init(m, ctx);
    for (k = 0; k < 4; k++)
        fmpq_mpoly_init(q + k, ctx);
    for (k = 0; k < 5; k++)
    {
        fmpq_init(pt + k);
        ptr[k] = pt + k;
    }
    fmpq_init(a); fmpq_init(b);
    for (i = 0; i < 60; i++)
    {
        fmpq_randtest(pt + 0, st, 6);
        fmpq_randtest(pt + 1, st, 6);
        sphere_point(pt + 2, st);
        fmpq_mpoly_randtest_bound(p, st, 12, 10, 5, ctx);
        /* g in x1, x2, gamma1 with g(point) = gamma3^2 there */
        fmpq_mpoly_randtest_bound(g, st, 5, 10, 3, ctx);
        fmpq_mpoly_evaluate_one_fmpq(g, g, 3, pt + 3, ctx);
        fmpq_mpoly_evaluate_one_fmpq(g, g, 4, pt + 4, ctx);
        fmpq_mpoly_evaluate_all_fmpq(a, g, ptr, ctx);
        fmpq_mpoly_sub_fmpq(g, g, a, ctx);
        fmpq_mul(a, pt + 4, pt + 4);
        fmpq_mpoly_add_fmpq(g, g, a, ctx);
        orb_reduce_orbit_sq(q, p, g, ctx);
        fmpq_mpoly_zero(rec, ctx);
        for (k = 0; k < 4; k++)
        {
            TEST_ASSERT(fmpq_mpoly_degree_si(q + k, 3, ctx) <= 0
                        && fmpq_mpoly_degree_si(q + k, 4, ctx) <= 0,
                        "gamma2 or gamma3 left in part %d (iteration %d)",
                        k, i);
            fmpq_mpoly_one(m, ctx);
            if (k & 1)
                fmpq_mpoly_gen(m, 3, ctx);
            if (k & 2)
            {
                fmpq_mpoly_t t;
                fmpq_mpoly_init(t, ctx);
                fmpq_mpoly_gen(t, 4, ctx);
                fmpq_mpoly_mul(m, m, t, ctx);
                fmpq_mpoly_clear(t, ctx);
            }
            fmpq_mpoly_mul(m, m, q + k, ctx);
            fmpq_mpoly_add(rec, rec, m, ctx);
        }
        fmpq_mpoly_evaluate_all_fmpq(a, p, ptr, ctx);
        fmpq_mpoly_evaluate_all_fmpq(b, rec, ptr, ctx);
        TEST_ASSERT(fmpq_equal(a, b), "reduction differs at a point of the"
                    " orbit (iteration %d)", i);
    }
    printf("t-ansatz-sq: reduction exact at 60 rational points of random"
           " orbits\n");
    fmpq_clear(a); fmpq_clear(b);
    for (k = 0; k < 5; k++)
        fmpq_clear(pt + k);
    for (k = 0; k < 4; k++)
        fmpq_mpoly_clear(q + k, ctx);
    fmpq_mpoly_clear(p, ctx); fmpq_mpoly_clear(g, ctx);
    fmpq_mpoly_clear(rec, ctx); fmpq_mpoly_clear(m, ctx);
    fmpq_mpoly_ctx_clear(ctx);
}

/* Derives text on the model file (or the default) with set; returns the
   status, err set. */
static int derive(orb_derived_t d, const char * file, const char * set,
                  const char * text, int flags, orb_err_t err)
{
    orb_model_t m;
    orb_ansatz_t a;
    int bad;
    orb_model_init(m);
    orb_ansatz_init(a);
    bad = orb_ansatz_parse_poly(a, text, err)
          || (file != NULL && orb_model_read_file(m, file, err))
          || orb_ansatz_set_list(a, m, set, err)
          || orb_ansatz_bind(a, m, err)
          || orb_derive(d, m, a, flags, err);
    orb_ansatz_clear(a);
    orb_model_clear(m);
    return bad;
}

static int cmp_str(const void * x, const void * y)
{
    return strcmp(*(char * const *) x, *(char * const *) y);
}

/* The sorted monic printed polynomials of S. */
static char ** printed(const orb_polysys_t S)
{
    char ** s = malloc(sizeof(char *) * (S->neqs + 1));
    slong i;
    for (i = 0; i < S->neqs; i++)
        s[i] = fmpq_mpoly_get_str_pretty(S->eqs + i,
                                         (const char **) S->names, S->ctx);
    qsort(s, S->neqs, sizeof(char *), cmp_str);
    return s;
}

/* The two systems have the same equations (as sets of monic
   polynomials); the names of T are used for both. */
static void same_system(const orb_polysys_t S, orb_polysys_t T,
                        const char * what)
{
    char ** s, ** t;
    slong i;
    TEST_ASSERT(S->neqs == T->neqs, "%s: %ld equations, not %ld", what,
                (long) S->neqs, (long) T->neqs);
    s = printed(S);
    t = printed(T);
    for (i = 0; i < S->neqs; i++)
    {
        TEST_ASSERT(strcmp(s[i], t[i]) == 0, "%s: equations differ:\n  %s\n"
                    "  %s", what, s[i], t[i]);
        flint_free(s[i]);
        flint_free(t[i]);
    }
    free(s);
    free(t);
}

/* gamma3^2 = c^2 against gamma3 = c, for one model. */
static void check_csq(const char * file, const char * set)
{
    orb_derived_t dq, dc, dr;
    orb_err_t err;
    orb_polysys_t E;
    slong nu, cv, k, i;
    fmpq_mpoly_ctx_t c2;
    int sgn;

    TEST_ASSERT(derive(dc, file, set, "gamma3 = c", 0, err) == 0, "%s",
                err->msg);
    TEST_ASSERT(derive(dq, file, set, "gamma3^2 = c^2", 0, err) == 0, "%s",
                err->msg);
    TEST_ASSERT(dq->note != NULL && strstr(dq->note, "gamma3 = c and"
                " gamma3 = -(c)") != NULL, "note: %s", dq->note);
    same_system(dq->sys, dc->sys, "gamma3^2 = c^2 as derived");
    /* the four-way split forced: Pn, F in gamma1, gamma2, gamma3 */
    TEST_ASSERT(derive(dr, file, set, "gamma3^2 = c^2",
                       ORB_DERIVE_SPLIT_ALWAYS, err) == 0, "%s", err->msg);
    nu = dr->sys->nvars;
    cv = orb_polysys_var(dr->sys, "c");
    TEST_ASSERT(dr->square && nu == dc->sys->nvars && cv >= 0, "layout");
    fmpq_mpoly_ctx_init(c2, nu + 2, ORD_LEX);
    for (sgn = 1; sgn >= -1; sgn -= 2)
    {
        const fmpq_mpoly_struct * src[2] = { dr->P, dr->F };
        fmpq_mpoly_t v, g, p0, p1;
        fmpq_mpoly_struct * vals[64];
        fmpq_mpoly_init(v, c2); fmpq_mpoly_init(g, c2);
        fmpq_mpoly_init(p0, c2); fmpq_mpoly_init(p1, c2);
        TEST_ASSERT(nu + 3 <= 64, "too many unknowns");
        for (k = 0; k < nu + 3; k++)
        {
            vals[k] = malloc(sizeof(fmpq_mpoly_struct));
            fmpq_mpoly_init(vals[k], c2);
            fmpq_mpoly_gen(vals[k], k < nu + 2 ? k : cv, c2);
        }
        /* gamma3 -> sgn c (vals[nu + 2] is c) */
        if (sgn < 0)
            fmpq_mpoly_neg(vals[nu + 2], vals[nu + 2], c2);
        fmpq_mpoly_gen(g, cv, c2);
        orb_polysys_init(E, nu, (const char * const *) dc->sys->names);
        for (i = 0; i < 2; i++)
        {
            fmpq_mpoly_compose_fmpq_mpoly(v, src[i], vals, dr->full_ctx,
                                          c2);
            orb_reduce_orbit(p0, p1, v, g, c2);
            orb_polysys_add_coeffs(E, p0, c2, -1, "0");
            orb_polysys_add_coeffs(E, p1, c2, -1, "1");
        }
        if (sgn > 0)
            same_system(E, dc->sys, "gamma3 = c from the split");
        else
        {
            /* gamma3 = c with c -> -c */
            orb_polysys_t M;
            fmpq_mpoly_struct ** sub = malloc(sizeof(void *) * nu);
            fmpq_mpoly_t w;
            orb_polysys_init(M, nu, (const char * const *) dc->sys->names);
            fmpq_mpoly_init(w, M->ctx);
            for (k = 0; k < nu; k++)
            {
                sub[k] = malloc(sizeof(fmpq_mpoly_struct));
                fmpq_mpoly_init(sub[k], M->ctx);
                fmpq_mpoly_gen(sub[k], k, M->ctx);
                if (k == cv)
                    fmpq_mpoly_neg(sub[k], sub[k], M->ctx);
            }
            for (i = 0; i < dc->sys->neqs; i++)
            {
                fmpq_mpoly_compose_fmpq_mpoly(w, dc->sys->eqs + i, sub,
                                              M->ctx, M->ctx);
                fmpq_mpoly_make_monic(w, w, M->ctx);
                orb_polysys_add_eq(M, w, "mirror");
            }
            same_system(E, M, "gamma3 = -c from the split against gamma3"
                        " = c with c -> -c");
            for (k = 0; k < nu; k++)
            {
                fmpq_mpoly_clear(sub[k], M->ctx);
                free(sub[k]);
            }
            free(sub);
            fmpq_mpoly_clear(w, M->ctx);
            orb_polysys_clear(M);
        }
        orb_polysys_clear(E);
        for (k = 0; k < nu + 3; k++)
        {
            fmpq_mpoly_clear(vals[k], c2);
            free(vals[k]);
        }
        fmpq_mpoly_clear(v, c2); fmpq_mpoly_clear(g, c2);
        fmpq_mpoly_clear(p0, c2); fmpq_mpoly_clear(p1, c2);
    }
    printf("t-ansatz-sq: gamma3^2 = c^2 (%s, %s): gamma3 = c, %ld"
           " equations; the split at gamma3 = +c and -c gives it and its"
           " mirror c -> -c\n", file ? file : "fluid", set,
           (long) dc->sys->neqs);
    fmpq_mpoly_ctx_clear(c2);
    orb_derived_clear(dq);
    orb_derived_clear(dc);
    orb_derived_clear(dr);
}

/* text is refused (by the parser, or by orb_derive when parse = 0) with a
   message containing what. */
static void expect_refused(const char * text, int parse, const char * what)
{
    orb_ansatz_t a;
    orb_derived_t d;
    orb_model_t m;
    orb_err_t err;
    int bad;
    orb_ansatz_init(a);
    orb_model_init(m);
    bad = orb_ansatz_parse_poly(a, text, err);
    TEST_ASSERT(bad == parse, "'%s': parse status %d", text, bad);
    if (!parse)
    {
        bad = orb_ansatz_bind(a, m, err) || orb_derive(d, m, a, 0, err);
        TEST_ASSERT(bad, "'%s' accepted", text);
    }
    TEST_ASSERT(strstr(err->msg, what) != NULL, "'%s': message '%s'", text,
                err->msg);
    orb_ansatz_clear(a);
    orb_model_clear(m);
}

int main(void)
{
    flint_rand_t st;
    ulong seed = test_seed("t-ansatz-sq");
    orb_ansatz_t a;
    orb_err_t err;

    flint_randinit(st);
    flint_randseed(st, seed, seed + 1);
    orb_ansatz_init(a);
    TEST_ASSERT(orb_ansatz_parse_poly(a, "gamma3 ^ 2 = a0 + a1*gamma1", err)
                == 0 && a->square && a->nconst == 2 && a->degree == 1,
                "gamma3^2 = a0 + a1*gamma1: %s", err->msg);
    orb_ansatz_clear(a);
    expect_refused("gamma3^2 = 1/9", 1, "column 12: gamma3^2 = 1/9: P is a"
                   " number");
    expect_refused("gamma3^3 = a", 1, "column 8: only gamma3 = P and"
                   " gamma3^2 = P");
    expect_refused("gamma3^2 = sin(gamma1)", 1, "column 12: unknown"
                   " function");
    expect_refused("gamma3^2 = a0 + gamma3", 1, "column 17: gamma3 on the"
                   " right");
    expect_refused("gamma3^2 = a0/gamma1", 1, "column 14: gamma3^2 = P needs a"
                   " polynomial");
    expect_refused("gamma3^2 = a0", 0, "constant in gamma1 and not a"
                   " square");
    expect_refused("gamma3^2 = 2*(a + gamma1)^2", 0, "repeated factor");
    expect_refused("gamma3^2 = 1 - gamma1^2", 0, "gamma2^2 = 1 - gamma1^2 -"
                   " P is constant");
    expect_refused("gamma3^2 = a - gamma1^2", 0, "gamma2^2 = 1 - gamma1^2 -"
                   " P is constant");
    expect_refused("gamma3^2 = b*(1 - gamma1^2)", 0, "multiple of 1 -"
                   " gamma1^2");
    expect_refused("gamma3^2 = (gamma1 + 1/2)^2", 0, "two curves gamma3 ="
                   " gamma1 + 1/2 and");
    check_reduce(st);
    check_csq(NULL, "A=1,B=1,C=17/10");
    check_csq(HEAVY, "A=1,B=5/4,C=17/10");
    flint_randclear(st);
    printf("t-ansatz-sq: all checks pass\n");
    return 0;
}
