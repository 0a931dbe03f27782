/*
    t-ansatz.c: the general ansatz gamma3 = P(gamma1).
    - orb_reduce_orbit: p - (p0 + gamma2 p1) is a multiple of gamma2^2 -
      (1 - gamma1^2 - g^2), for random p and random g (seeded).
    - gamma3 = c0 + c1*gamma1 with c1 = 0 given (orb_ansatz_set_list) is
      exactly the system of gamma3 = c, as a set of monic polynomials with
      c0 read as c, and with the same nonzero conditions; on the fluid
      model with A, B, C fixed and on the heavy gyrostat fully symbolic.
    - A second route for a non-constant g: on the heavy gyrostat with
      A = B = C = 1 the solver finds branches with c1 free; at random
      points of them (1), integrated by verify/ from a state on the orbit
      with the branch's f and h, keeps |gamma3 - g(gamma1)| <= 1e-9 over
      t in [0, 20]; with f moved by 1e-3 the drift exceeds 1e-6.
    - Bad texts refused with their column: a function, a division by
      constants alone or by zero, a fractional or negative power, a
      quotient in gamma3^2 = P, a model parameter as a constant, gamma2 or
      gamma3 on the right (quotients N/M: tests/t-ansatz-rational.c).
*/
#include <math.h>
#include <string.h>
#include "classify.h"
#include "testutil.h"
#include "testorbit.h"
#include "testderive.h"

static void check_reduce(flint_rand_t st)
{
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t p, p0, p1, r, q, g2, g;
    fmpq_t zero;
    int i;
    fmpq_init(zero);
    /* variables x1, x2 (unknowns), gamma1, gamma2 */
    fmpq_mpoly_ctx_init(ctx, 4, ORD_LEX);
    fmpq_mpoly_init(p, ctx); fmpq_mpoly_init(p0, ctx);
    fmpq_mpoly_init(p1, ctx); fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_init(q, ctx); fmpq_mpoly_init(g2, ctx);
    fmpq_mpoly_init(g, ctx);
    fmpq_mpoly_gen(g2, 3, ctx);
    for (i = 0; i < 100; i++)
    {
        fmpq_mpoly_randtest_bound(p, st, 15, 20, 6, ctx);
        /* g free of gamma2: random in x1, x2, gamma1 */
        fmpq_mpoly_randtest_bound(g, st, 4, 10, 3, ctx);
        fmpq_mpoly_evaluate_one_fmpq(g, g, 3, zero, ctx);
        orb_reduce_orbit(p0, p1, p, g, ctx);
        TEST_ASSERT(fmpq_mpoly_degree_si(p0, 3, ctx) <= 0
                    && fmpq_mpoly_degree_si(p1, 3, ctx) <= 0,
                    "gamma2 left in a part (iteration %d)", i);
        /* r = gamma2^2 + gamma1^2 + g^2 - 1 */
        fmpq_mpoly_mul(r, g, g, ctx);
        fmpq_mpoly_mul(q, g2, g2, ctx);
        fmpq_mpoly_add(r, r, q, ctx);
        fmpq_mpoly_gen(q, 2, ctx);
        fmpq_mpoly_mul(q, q, q, ctx);
        fmpq_mpoly_add(r, r, q, ctx);
        fmpq_mpoly_sub_si(r, r, 1, ctx);
        fmpq_mpoly_mul(q, p1, g2, ctx);
        fmpq_mpoly_add(q, q, p0, ctx);
        fmpq_mpoly_sub(q, p, q, ctx);
        TEST_ASSERT(fmpq_mpoly_divides(q, q, r, ctx), "not reduced mod the"
                    " orbit (iteration %d)", i);
    }
    fmpq_mpoly_clear(p, ctx); fmpq_mpoly_clear(p0, ctx);
    fmpq_mpoly_clear(p1, ctx); fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_clear(q, ctx); fmpq_mpoly_clear(g2, ctx);
    fmpq_mpoly_clear(g, ctx);
    fmpq_mpoly_ctx_clear(ctx);
    fmpq_clear(zero);
}

static int cmp_str(const void * x, const void * y)
{
    return strcmp(*(char * const *) x, *(char * const *) y);
}

/* Sets *out to the sorted printed polynomials of p[0..n) (names of S). */
static char ** printed(const fmpq_mpoly_struct * p, slong n,
                       const orb_polysys_t names)
{
    char ** s = malloc(sizeof(char *) * (n > 0 ? n : 1));
    slong i;
    for (i = 0; i < n; i++)
    {
        fmpq_mpoly_t q;
        fmpq_mpoly_init(q, names->ctx);
        fmpq_mpoly_make_monic(q, p + i, names->ctx);
        s[i] = fmpq_mpoly_get_str_pretty(q, (const char **) names->names,
                                         names->ctx);
        fmpq_mpoly_clear(q, names->ctx);
    }
    qsort(s, n, sizeof(char *), cmp_str);
    return s;
}

/* gamma3 = c0 + c1 gamma1 with c1 = 0 against gamma3 = c. */
static void check_special(const char * file, const char * set,
                          const char * cval)
{
    orb_derived_t d1, dc;
    char set1[256], setc[256], ** s1, ** sc;
    slong i, n;
    snprintf(set1, sizeof(set1), "%s%sc1=0%s%s", set, set[0] ? "," : "",
             cval ? ",c0=" : "", cval ? cval : "");
    snprintf(setc, sizeof(setc), "%s%s%s", set, cval ? ",c=" : "",
             cval ? cval : "");
    test_derive(d1, NULL, file, set1, "gamma3 = c0 + c1*gamma1");
    test_derive(dc, NULL, file, setc, "gamma3 = c");
    n = dc->sys->nvars;
    TEST_ASSERT(d1->sys->nvars == n && (cval != NULL
                || (strcmp(d1->sys->names[n - 1], "c0") == 0
                    && strcmp(dc->sys->names[n - 1], "c") == 0)),
                "%s: unknowns differ", set);
    for (i = 0; i + (cval == NULL) < n; i++)
        TEST_ASSERT(strcmp(d1->sys->names[i], dc->sys->names[i]) == 0,
                    "%s: unknown %ld differs", set, (long) i);
    TEST_ASSERT(d1->sys->neqs == dc->sys->neqs, "%s: %ld equations, not"
                " %ld", set, (long) d1->sys->neqs, (long) dc->sys->neqs);
    /* the same contexts (ORD_LEX, n variables): print both with dc's
       names, so c0 reads as c */
    s1 = printed(d1->sys->eqs, d1->sys->neqs, dc->sys);
    sc = printed(dc->sys->eqs, dc->sys->neqs, dc->sys);
    for (i = 0; i < dc->sys->neqs; i++)
        TEST_ASSERT(strcmp(s1[i], sc[i]) == 0, "%s: equation sets differ:"
                    "\n  %s\n  %s", set, s1[i], sc[i]);
    for (i = 0; i < dc->sys->neqs; i++)
    {
        flint_free(s1[i]);
        flint_free(sc[i]);
    }
    free(s1);
    free(sc);
    TEST_ASSERT(d1->sys->nnonzero == dc->sys->nnonzero, "%s: nonzero", set);
    s1 = printed(d1->sys->nonzero, d1->sys->nnonzero, dc->sys);
    sc = printed(dc->sys->nonzero, dc->sys->nnonzero, dc->sys);
    for (i = 0; i < dc->sys->nnonzero; i++)
    {
        TEST_ASSERT(strcmp(s1[i], sc[i]) == 0, "%s: conditions differ: %s,"
                    " %s", set, s1[i], sc[i]);
        flint_free(s1[i]);
        flint_free(sc[i]);
    }
    free(s1);
    free(sc);
    printf("t-ansatz: c0 + c1*gamma1 at c1 = 0 is gamma3 = c (%s%s): %ld"
           " equations in %ld unknowns\n", file ? file : "fluid, ",
           set, (long) dc->sys->neqs, (long) n);
    orb_derived_clear(d1);
    orb_derived_clear(dc);
}

/* The second route: motions of (1) on the branches with c1 free. */
/* (1) from the plane gc[0] + gc[1] gamma1 (test_orbit_drift). */
static double drift_from(const vfy_system_t sys, const double * gc,
                         double g1, double f, double h)
{
    orb_curve_struct c;
    orb_curve_poly(&c, gc, 1);
    return test_orbit_drift(sys, &c, g1, 0, 1, 1, f, h);
}

static void check_motions(orb_rand_t r)
{
    const char * file = "data/models/heavy-gyrostat.model";
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    orb_err_t err;
    slong i, c1, nchecked = 0, nbranch = 0;
    fmpq * vals;

    test_derive(d, NULL, file, "A=1,B=1,C=1", "gamma3 = c0 + c1*gamma1");
    orb_model_init(m);
    TEST_ASSERT(orb_model_read_file(m, file, err) == 0
                && orb_model_set_list(m, "A=1,B=1,C=1", err) == 0, "model");
    orb_solve_result_init(res, d->sys);
    TEST_ASSERT(orb_solve(res, d->sys, NULL) == ORB_SOLVE_COMPLETE,
                "incomplete");
    c1 = orb_polysys_var(d->sys, "c1");
    TEST_ASSERT(c1 >= 0, "c1 not an unknown");
    vals = _fmpq_vec_init(d->sys->nvars);
    for (i = 0; i < res->len; i++)
    {
        orb_branch_struct * b = res->b + i;
        int k, ok = 0;
        if (orb_branch_is_dependent(b, c1) || b->tri->len > 0)
            continue;           /* c1 fixed on the branch (c1 = 0 here) */
        for (k = 0; k < 40 && ok < 3; k++)
        {
            orb_model_t m2;
            vfy_system_t sys;
            double gc[2], f, h, g1, dr, dr2;
            fmpq_t t;
            slong j, v;
            if (orb_branch_point(vals, NULL, b,
                                 (const char * const *) d->sys->names,
                                 d->sys->ctx, r))
                continue;
            v = orb_polysys_var(d->sys, "c0");
            orb_model_init(m2);
            orb_model_set_point(m2, m, d, vals);
            gc[0] = fmpq_get_d(vals + v);
            gc[1] = fmpq_get_d(vals + c1);
            f = fmpq_get_d(m2->value + ORB_P_F);
            h = fmpq_get_d(m2->value + ORB_P_H);
            vfy_system_init(sys);
            TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s",
                        err->msg);
            /* a point of the orbit where the motion is real */
            dr = -1.0;
            for (j = 1; j < 100 && dr < 0; j++)
            {
                g1 = 2.0 * j / 100 - 1.0;
                dr = drift_from(sys, gc, g1, f, h);
            }
            if (dr >= 0)
            {
                fmpq_init(t);
                printf("t-ansatz: branch %s at c0 = %g, c1 = %g, f = %g,"
                       " h = %g, gamma1(0) = %g: max |gamma3 - g| = %.1e",
                       b->id, gc[0], gc[1], f, h, g1, dr);
                TEST_ASSERT(dr <= 1e-9, "\nbranch %s: gamma3 leaves the"
                            " orbit (%.3e)", b->id, dr);
                /* the same with f moved: the check can fail */
                dr2 = drift_from(sys, gc, g1, f + 1e-3, h);
                printf("; f + 1e-3: %.1e\n", dr2);
                TEST_ASSERT(dr2 < 0 || dr2 > 1e-6, "branch %s: f + 1e-3"
                            " stays on the orbit (%.3e)", b->id, dr2);
                fmpq_clear(t);
                ok++;
            }
            vfy_system_clear(sys);
            orb_model_clear(m2);
        }
        nchecked += ok;
        nbranch += (ok > 0);
    }
    TEST_ASSERT(nbranch >= 1 && nchecked >= 3, "no branch with c1 free has"
                " a real motion (%ld branches, %ld points)", (long) nbranch,
                (long) nchecked);
    _fmpq_vec_clear(vals, d->sys->nvars);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
}

/* A route independent of the g' terms: for A = B = C = 1 every turn of
   the frame is a symmetry.  A point (s', k', f, h, c) of the gamma3 = c
   system, turned about e2 by cos = 3/5, sin = 4/5 (s = R^T s', k = R^T
   k'), lies on gamma3 = c0 + c1 gamma1 with c0 = c/cos, c1 = sin/cos; it
   must solve the degree-1 system exactly. */
static void check_turned(orb_rand_t r)
{
    const char * file = "data/models/heavy-gyrostat.model";
    orb_derived_t dc, d1;
    orb_solve_result_t res;
    slong i, j, k, n = 0;
    fmpq * v, * w;
    fmpq_t co, si, x, y;
    const char * pair[3][2] = { { "s1", "s3" }, { "k1", "k3" }, { NULL } };

    test_derive(dc, NULL, file, "A=1,B=1,C=1", "gamma3 = c");
    test_derive(d1, NULL, file, "A=1,B=1,C=1",
                "gamma3 = c0 + c1*gamma1");
    orb_solve_result_init(res, dc->sys);
    TEST_ASSERT(orb_solve(res, dc->sys, NULL) == ORB_SOLVE_COMPLETE, "inc");
    v = _fmpq_vec_init(dc->sys->nvars);
    w = _fmpq_vec_init(d1->sys->nvars);
    fmpq_init(co); fmpq_init(si); fmpq_init(x); fmpq_init(y);
    fmpq_set_si(co, 3, 5);
    fmpq_set_si(si, 4, 5);
    for (i = 0; i < res->len; i++)
        for (k = 0; k < 5; k++)
        {
            if (orb_branch_point(v, NULL, res->b + i,
                                 (const char * const *) dc->sys->names,
                                 dc->sys->ctx, r))
                continue;
            /* same names, except c -> c0, c1 */
            for (j = 0; j < d1->sys->nvars; j++)
            {
                slong q = orb_polysys_var(dc->sys, d1->sys->names[j]);
                if (q >= 0)
                    fmpq_set(w + j, v + q);
            }
            fmpq_div(w + orb_polysys_var(d1->sys, "c0"),
                     v + orb_polysys_var(dc->sys, "c"), co);
            fmpq_div(w + orb_polysys_var(d1->sys, "c1"), si, co);
            for (j = 0; pair[j][0] != NULL; j++)
            {
                /* (a1, a3) = R^T (a1', a3'), R = [[co, 0, -si], [0, 1, 0],
                   [si, 0, co]]: gamma3' = -si gamma1 + co gamma3 */
                slong p1 = orb_polysys_var(dc->sys, pair[j][0]);
                slong p3 = orb_polysys_var(dc->sys, pair[j][1]);
                fmpq_mul(x, co, v + p1);
                fmpq_submul(x, si, v + p3);
                fmpq_mul(y, si, v + p1);
                fmpq_addmul(y, co, v + p3);
                fmpq_set(w + orb_polysys_var(d1->sys, pair[j][0]), x);
                fmpq_set(w + orb_polysys_var(d1->sys, pair[j][1]), y);
            }
            for (j = 0; j < d1->sys->neqs; j++)
            {
                fmpq ** pt = malloc(sizeof(fmpq *) * d1->sys->nvars);
                slong q;
                for (q = 0; q < d1->sys->nvars; q++)
                    pt[q] = w + q;
                TEST_ASSERT(fmpq_mpoly_evaluate_all_fmpq(x, d1->sys->eqs + j,
                            pt, d1->sys->ctx), "eval");
                free(pt);
                TEST_ASSERT(fmpq_is_zero(x), "branch %s of gamma3 = c,"
                            " turned: equation %s of the degree-1 system"
                            " does not vanish", res->b[i].id,
                            d1->sys->eq_origin[j]);
            }
            n++;
        }
    TEST_ASSERT(n >= 5, "too few turned points (%ld)", (long) n);
    printf("t-ansatz: %ld points of gamma3 = c turned by (3/5, 4/5) solve"
           " the degree-1 system exactly\n", (long) n);
    fmpq_clear(co); fmpq_clear(si); fmpq_clear(x); fmpq_clear(y);
    _fmpq_vec_clear(v, dc->sys->nvars);
    _fmpq_vec_clear(w, d1->sys->nvars);
    orb_solve_result_clear(res);
    orb_derived_clear(dc);
    orb_derived_clear(d1);
}

/* text is refused with a message containing col and what. */
static void expect_refused(const char * text, const char * col,
                           const char * what)
{
    orb_ansatz_t a;
    orb_err_t err;
    orb_ansatz_init(a);
    TEST_ASSERT(orb_ansatz_parse_poly(a, text, err) != 0, "'%s' accepted",
                text);
    TEST_ASSERT(strstr(err->msg, col) != NULL && strstr(err->msg, what)
                != NULL, "'%s': message '%s'", text, err->msg);
    orb_ansatz_clear(a);
}

static void check_parse(void)
{
    orb_ansatz_t a;
    orb_err_t err;
    orb_ansatz_init(a);
    TEST_ASSERT(orb_ansatz_parse_poly(a, "gamma3 = a*gamma1^2 + b0 + 1/2"
                " + a*b0", err) == 0, "%s", err->msg);
    TEST_ASSERT(a->nconst == 2 && strcmp(a->names[0], "a") == 0
                && strcmp(a->names[1], "b0") == 0 && a->degree == 2,
                "constants in order of first appearance, degree 2");
    TEST_ASSERT(orb_ansatz_parse_poly(a, " gamma3=0.25 ", err) == 0
                && a->is_number && fmpq_cmp_si(a->number, 0) > 0, "number");
    orb_ansatz_clear(a);
    expect_refused("gamma3 = sin(gamma1)", "column 10", "unknown function");
    expect_refused("gamma3 = 1 + sqrt(gamma1)", "column 14", "unknown"
                   " function");
    expect_refused("gamma3 = gamma1/a", "column 16", "division");
    expect_refused("gamma3 = (c0 + gamma1)/(a - a)", "column", "division by"
                   " zero");
    expect_refused("gamma3^2 = c0/(2 + gamma1)", "column 14", "needs a"
                   " polynomial");
    expect_refused("gamma3 = gamma1^(1/2)", "column 16", "exponent");
    expect_refused("gamma3 = gamma1^-1", "column 16", "exponent");
    expect_refused("gamma3 = A*gamma1", "column 10", "parameter of the"
                   " model");
    expect_refused("gamma3 = c0 + s1*gamma1", "column 15", "'s1'");
    expect_refused("gamma3 = 1 - gamma3^2", "column 14", "gamma3 on the"
                   " right");
    expect_refused("gamma3 = gamma2", "column 10", "gamma2 on the right");
    expect_refused("gamma2 = c", "column 1", "expected 'gamma3");
    expect_refused("gamma3 = 1/0", "column 12", "zero denominator");
    expect_refused("gamma3 = c0 + ", "column", "");
}

int main(void)
{
    flint_rand_t st;
    orb_rand_t r;
    ulong seed = test_seed("t-ansatz");

    flint_randinit(st);
    flint_randseed(st, seed, seed + 1);
    orb_rand_init(r, seed);
    check_parse();
    check_reduce(st);
    check_special(NULL, "A=1,B=1,C=17/10", NULL);
    check_special(NULL, "A=1,B=5/4,C=17/10", "1/3");
    check_special("data/models/heavy-gyrostat.model", "", NULL);
    {
        /* the constants join the unknowns after the model's, in order of
           first appearance */
        orb_derived_t d;
        slong n;
        test_derive(d, NULL, "data/models/heavy-gyrostat.model",
                    "A=1,B=1,C=1",
               "gamma3 = b*gamma1 + a");
        n = d->sys->nvars;
        TEST_ASSERT(n == d->nmodel + 2 && strcmp(d->sys->names[n - 2], "b")
                    == 0 && strcmp(d->sys->names[n - 1], "a") == 0,
                    "order of the constants");
        orb_derived_clear(d);
    }
    check_turned(r);
    check_motions(r);
    flint_randclear(st);
    printf("t-ansatz: all checks pass\n");
    return 0;
}
