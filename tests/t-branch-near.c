/*
    t-branch-near.c: sample points of branches with triangular relations
    (orb_branch_point_near, src/classify_point.c), on systems whose real
    points are known:
    - x^2 + y^2 = 2: a point for every |y| < 1 (x = +-sqrt(2 - y^2)),
      rounded, with |x^2 + y^2 - 2| < 2^-140 and both signs of x seen;
    - x^2 + y^2 = 2, z^2 = x y + 3: two branches, x = (z^2 - 3)/y with
      y^4 - 2 y^2 + (z^2 - 3)^2 = 0, no real y for the drawn |z| <= 1, and
      y = 0 with the two relations x^2 = 2, z^2 = 3, always a point;
    - x^2 + y^2 + 1 = 0: never a point;
    - x^2 = 16 t^6, y = 2 t^2 (the solver splits it: no triangular
      relation left): always an exact point.
    orb_branch_point_exact, on the same kind of systems, must give points
    exactly on the branch or none:
    - x^2 + y^2 = 2: every draw (y searched where 2 - y^2 is no square),
      both signs of x; with y fixed at 1/2 (7/4 no square) none;
    - x^2 + y^2 = 3: none (3 is no sum of two rational squares);
    - x^2 y^2 - 289/180 x^2 + 49/36 y^2 = 0, a conic in (x, 1/y) whose
      smallest rational points have y = +-17/30: every draw.
    The value of each equation at the point is computed exactly.
*/
#include <string.h>
#include "classify.h"
#include "testutil.h"

#define NV 4

static const char * names[NV] = { "x", "y", "z", "t" };

/* Solves the system eqs ("p;q;..."), returns its branches in res. */
static void solve_text(orb_solve_result_t res, orb_polysys_t S,
                       const char * eqs)
{
    char buf[256], * tok, * save;
    fmpq_mpoly_t p;
    orb_polysys_init(S, NV, names);
    fmpq_mpoly_init(p, S->ctx);
    strcpy(buf, eqs);
    for (tok = strtok_r(buf, ";", &save); tok; tok = strtok_r(NULL, ";", &save))
    {
        TEST_ASSERT(fmpq_mpoly_set_str_pretty(p, tok, names, S->ctx) == 0,
                    "cannot parse %s", tok);
        orb_polysys_add_eq(S, p, tok);
    }
    fmpq_mpoly_clear(p, S->ctx);
    orb_solve_result_init(res, S);
    TEST_ASSERT(orb_solve(res, S, NULL) == ORB_SOLVE_COMPLETE,
                "%s: incomplete", eqs);
}

/* |p(vals)| as a double, log2 (or -10000 for 0). */
static double log2_abs(const fmpq_mpoly_t p, const fmpq * vals,
                       const fmpq_mpoly_ctx_t ctx)
{
    fmpq_t v;
    fmpq * ptr[NV];
    double l;
    slong i;
    fmpq_init(v);
    for (i = 0; i < NV; i++)
        ptr[i] = (fmpq *) vals + i;
    fmpq_mpoly_evaluate_all_fmpq(v, p, ptr, ctx);
    if (fmpq_is_zero(v))
        l = -10000.0;
    else
        l = (double) fmpz_bits(fmpq_numref(v)) - fmpz_bits(fmpq_denref(v));
    fmpq_clear(v);
    return l;
}

/* Draws n points of every branch of eqs; returns how many were points
   (status 0 or 3), counting exact ones in *nexact and the sign changes of
   x in *neg; each equation within 2^-140 at each point. */
static slong draw_fixed(const char * eqs, slong n, slong * nexact,
                        slong * neg, int exact, const char * fix,
                        orb_rand_t r)
{
    orb_solve_result_t res;
    orb_polysys_t S;
    fmpq * vals = _fmpq_vec_init(NV);
    int fixed[NV] = {0, 0, 0, 0};
    slong i, k, j, got = 0;
    solve_text(res, S, eqs);
    *nexact = *neg = 0;
    for (i = 0; i < res->len; i++)
        for (k = 0; k < n; k++)
        {
            int st;
            if (fix != NULL)
            {
                fixed[1] = 1;
                TEST_ASSERT(fmpq_set_str(vals + 1, fix, 10) == 0, "%s", fix);
            }
            st = exact ? orb_branch_point_exact(vals, fixed, res->b + i,
                                                names, S->ctx, r)
                       : orb_branch_point_near(vals, res->b + i, names,
                                               S->ctx, r);
            TEST_ASSERT(st == 0 || st == 1 || (st == 3 && !exact),
                        "status %d", st);
            if (st == 1)
                continue;
            got++;
            *nexact += (st == 0);
            *neg += fmpq_sgn(vals + 0) < 0;
            for (j = 0; j < S->neqs; j++)
            {
                double l = log2_abs(S->eqs + j, vals, S->ctx);
                TEST_ASSERT(l < -140.0 && (st == 3 || l == -10000.0),
                            "%s: equation %ld is 2^%g at the point (status"
                            " %d)", eqs, (long) j, l, st);
            }
        }
    _fmpq_vec_clear(vals, NV);
    orb_solve_result_clear(res);
    orb_polysys_clear(S);
    return got;
}

static slong draw(const char * eqs, slong n, slong * nexact, slong * neg,
                  orb_rand_t r)
{
    return draw_fixed(eqs, n, nexact, neg, 0, NULL, r);
}

int main(void)
{
    orb_rand_t r;
    slong got, nexact, neg;
    orb_rand_init(r, test_seed("t-branch-near"));

    got = draw("x^2 + y^2 - 2", 60, &nexact, &neg, r);
    printf("t-branch-near: x^2 + y^2 = 2: %ld points of 60, %ld exact, %ld"
           " with x < 0\n", (long) got, (long) nexact, (long) neg);
    TEST_ASSERT(got == 60, "a circle point missing (y is drawn in [-1, 1])");
    TEST_ASSERT(neg > 0 && neg < got, "one sign of x only");

    got = draw("x^2 + y^2 - 2;z^2 - x*y - 3", 40, &nexact, &neg, r);
    printf("t-branch-near: with z^2 = x y + 3: %ld points of 2 x 40\n",
           (long) got);
    TEST_ASSERT(got == 40, "not exactly the 40 points of the branch y = 0");

    got = draw("x^2 + y^2 + 1", 30, &nexact, &neg, r);
    TEST_ASSERT(got == 0, "a real point of x^2 + y^2 + 1 = 0");

    got = draw("x^2 - 16*t^6;y - 2*t^2", 30, &nexact, &neg, r);
    printf("t-branch-near: x^2 = 16 t^6, y = 2 t^2: %ld points, %ld exact\n",
           (long) got, (long) nexact);
    TEST_ASSERT(got == 60 && nexact == 60, "x = +-4 t^3 is rational");

    got = draw_fixed("x^2 + y^2 - 2", 40, &nexact, &neg, 1, NULL, r);
    printf("t-branch-near: exact points of x^2 + y^2 = 2: %ld of 40, %ld"
           " with x < 0\n", (long) got, (long) neg);
    TEST_ASSERT(got == 40 && nexact == 40, "an exact circle point missing");
    TEST_ASSERT(neg > 0 && neg < got, "one sign of x only");
    got = draw_fixed("x^2 + y^2 - 2", 10, &nexact, &neg, 1, "1/2", r);
    TEST_ASSERT(got == 0, "y = 1/2 was fixed: 2 - 1/4 is no square");
    got = draw_fixed("x^2 + y^2 - 3", 10, &nexact, &neg, 1, NULL, r);
    TEST_ASSERT(got == 0, "a rational point of x^2 + y^2 = 3");
    got = draw_fixed("x^2*y^2 - 289/180*x^2 + 49/36*y^2", 20, &nexact, &neg,
                     1, NULL, r);
    printf("t-branch-near: exact points of x^2 y^2 - 289/180 x^2 + 49/36"
           " y^2 = 0: %ld of 20, %ld with x < 0\n", (long) got, (long) neg);
    TEST_ASSERT(got >= 20 && nexact == got, "an exact point of the conic"
                " missing");
    TEST_ASSERT(neg > 0, "only the point x = y = 0 of the conic");
    printf("t-branch-near: all checks pass\n");
    return 0;
}
