/*
    t-ansatz-rational.c: the rational ansatz gamma3 = N(gamma1)/M(gamma1).
    - orb_reduce_orbit_frac: M^(2t) p - (p0 + gamma2 p1) is a multiple of
      M^2 gamma2^2 - (M^2 (1 - gamma1^2) - N^2), for random p, N, M
      (seeded); with M = 1 it is orb_reduce_orbit.
    - The numerical layer two ways: on a plane of a genuine branch of the
      heavy gyrostat with A = B = C = 1, the plane written as the
      unreduced quotient (c0 + c1 x)(1 + x/3)/(1 + x/3) gives the same
      states as the polynomial, and (1) keeps both on the orbit; with f
      moved by 1e-3 both drift.
    - gamma3 = c0/(1 + d*gamma1) on the heavy gyrostat with A = B = 1,
      C = 17/10: solved completely; every branch lies exactly on the
      direct route from (1) (verify/direct_circle.c, with the same
      quotient); the genuine branches have d = 0 (proven on the whole
      branch), so the body has no motion on such a curve with d != 0;
      the point orbits c0 = +-1, d = 0 are "no arc" exactly.
    - (c0 + c1*gamma1)/(1 + d*gamma1) on the same body with A = B = C = 1:
      the tangent planes d = 0, c0^2 = 1 + c1^2 (a triangular relation)
      are "no arc" exactly, by the zero discriminant of R.
*/
#include <math.h>
#include <string.h>
#include "classify.h"
#include "direct.h"
#include "testutil.h"
#include "testorbit.h"
#include "testderive.h"

static void check_reduce(flint_rand_t st)
{
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t p, p0, p1, r, q, g2, g, m, a, b;
    fmpq_t zero;
    int i;
    fmpq_init(zero);
    /* variables x1, x2 (unknowns), gamma1, gamma2 */
    fmpq_mpoly_ctx_init(ctx, 4, ORD_LEX);
    fmpq_mpoly_init(p, ctx); fmpq_mpoly_init(p0, ctx);
    fmpq_mpoly_init(p1, ctx); fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_init(q, ctx); fmpq_mpoly_init(g2, ctx);
    fmpq_mpoly_init(g, ctx); fmpq_mpoly_init(m, ctx);
    fmpq_mpoly_init(a, ctx); fmpq_mpoly_init(b, ctx);
    fmpq_mpoly_gen(g2, 3, ctx);
    for (i = 0; i < 60; i++)
    {
        slong t;
        fmpq_mpoly_randtest_bound(p, st, 12, 20, 6, ctx);
        fmpq_mpoly_randtest_bound(g, st, 4, 10, 3, ctx);
        fmpq_mpoly_evaluate_one_fmpq(g, g, 3, zero, ctx);
        do
        {
            fmpq_mpoly_randtest_bound(m, st, 4, 10, 3, ctx);
            fmpq_mpoly_evaluate_one_fmpq(m, m, 3, zero, ctx);
        }
        while (fmpq_mpoly_is_zero(m, ctx));
        orb_reduce_orbit_frac(p0, p1, p, g, m, ctx);
        TEST_ASSERT(fmpq_mpoly_degree_si(p0, 3, ctx) <= 0
                    && fmpq_mpoly_degree_si(p1, 3, ctx) <= 0,
                    "gamma2 left in a part (iteration %d)", i);
        /* r = M^2 gamma2^2 - (M^2 (1 - gamma1^2) - N^2) */
        fmpq_mpoly_gen(q, 2, ctx);
        fmpq_mpoly_mul(q, q, q, ctx);
        fmpq_mpoly_sub_si(q, q, 1, ctx);
        fmpq_mpoly_mul(r, g2, g2, ctx);
        fmpq_mpoly_add(r, r, q, ctx);
        fmpq_mpoly_mul(r, r, m, ctx);
        fmpq_mpoly_mul(r, r, m, ctx);
        fmpq_mpoly_mul(q, g, g, ctx);
        fmpq_mpoly_add(r, r, q, ctx);
        t = fmpq_mpoly_degree_si(p, 3, ctx);
        t = t < 0 ? 0 : t / 2;
        fmpq_mpoly_pow_ui(q, m, 2 * t, ctx);
        fmpq_mpoly_mul(q, q, p, ctx);
        fmpq_mpoly_mul(a, p1, g2, ctx);
        fmpq_mpoly_add(a, a, p0, ctx);
        fmpq_mpoly_sub(q, q, a, ctx);
        TEST_ASSERT(fmpq_mpoly_divides(q, q, r, ctx), "not reduced mod the"
                    " rational orbit (iteration %d)", i);
        /* M = 1 is the polynomial reduction */
        fmpq_mpoly_one(m, ctx);
        orb_reduce_orbit_frac(p0, p1, p, g, m, ctx);
        orb_reduce_orbit(a, b, p, g, ctx);
        TEST_ASSERT(fmpq_mpoly_equal(a, p0, ctx)
                    && fmpq_mpoly_equal(b, p1, ctx), "M = 1 differs from"
                    " the polynomial reduction (iteration %d)", i);
    }
    printf("t-ansatz-rational: orb_reduce_orbit_frac exact on 60 random"
           " (p, N, M)\n");
    fmpq_mpoly_clear(p, ctx); fmpq_mpoly_clear(p0, ctx);
    fmpq_mpoly_clear(p1, ctx); fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_clear(q, ctx); fmpq_mpoly_clear(g2, ctx);
    fmpq_mpoly_clear(g, ctx); fmpq_mpoly_clear(m, ctx);
    fmpq_mpoly_clear(a, ctx); fmpq_mpoly_clear(b, ctx);
    fmpq_mpoly_ctx_clear(ctx);
    fmpq_clear(zero);
}

/* The numerical layer on an unreduced quotient equals the polynomial. */
static void check_curve(orb_rand_t r)
{
    const char * file = "data/models/heavy-gyrostat.model";
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    orb_err_t err;
    slong i, c0, c1, ndone = 0;
    fmpq * vals;

    orb_model_init(m);
    test_derive(d, m, file, "A=1,B=1,C=1", "gamma3 = c0 + c1*gamma1");
    orb_solve_result_init(res, d->sys);
    TEST_ASSERT(orb_solve(res, d->sys, NULL) == ORB_SOLVE_COMPLETE,
                "incomplete");
    c0 = orb_polysys_var(d->sys, "c0");
    c1 = orb_polysys_var(d->sys, "c1");
    vals = _fmpq_vec_init(d->sys->nvars);
    for (i = 0; i < res->len && ndone < 3; i++)
    {
        orb_branch_struct * b = res->b + i;
        int k;
        if (orb_branch_is_dependent(b, c1) || b->tri->len > 0)
            continue;
        for (k = 0; k < 40 && ndone < 3; k++)
        {
            orb_model_t m2;
            vfy_system_t sys;
            orb_curve_struct cp, cq;
            double pc[2], nc[3], mc[2], f, h, dp = -1, dq = -1, d2p, d2q;
            double y1[6], y2[6], g1 = 0, worst = 0;
            int j, s;
            if (orb_branch_point(vals, NULL, b,
                                 (const char * const *) d->sys->names,
                                 d->sys->ctx, r))
                continue;
            orb_model_init(m2);
            orb_model_set_point(m2, m, d, vals);
            pc[0] = fmpq_get_d(vals + c0);
            pc[1] = fmpq_get_d(vals + c1);
            /* (c0 + c1 x)(1 + x/3) over 1 + x/3 */
            nc[0] = pc[0];
            nc[1] = pc[0] / 3 + pc[1];
            nc[2] = pc[1] / 3;
            mc[0] = 1.0;
            mc[1] = 1.0 / 3;
            orb_curve_poly(&cp, pc, 1);
            cq.num = nc; cq.dn = 2; cq.den = mc; cq.dd = 1;
            f = fmpq_get_d(m2->value + ORB_P_F);
            h = fmpq_get_d(m2->value + ORB_P_H);
            vfy_system_init(sys);
            TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s",
                        err->msg);
            for (j = 1; j < 100; j++)
            {
                double x = 2.0 * j / 100 - 1.0;
                int a1 = orb_orbit_state(y1, sys, &cp, x, 1, 1, f, h);
                int a2 = orb_orbit_state(y2, sys, &cq, x, 1, 1, f, h);
                TEST_ASSERT(a1 == a2, "a state on one form only at %g", x);
                for (s = 0; s < 6 && a1 == 0; s++)
                    worst = fmax(worst, fabs(y1[s] - y2[s]));
                if (a1 == 0 && dp < 0)
                {
                    g1 = x;
                    dp = test_orbit_drift(sys, &cp, x, 0, 1, 1, f, h);
                    dq = test_orbit_drift(sys, &cq, x, 0, 1, 1, f, h);
                }
            }
            if (dp >= 0)
            {
                d2p = test_orbit_drift(sys, &cp, g1, 0, 1, 1, f + 1e-3,
                                       h);
                d2q = test_orbit_drift(sys, &cq, g1, 0, 1, 1, f + 1e-3,
                                       h);
                printf("t-ansatz-rational: branch %s, c0 = %g, c1 = %g:"
                       " states of the two forms within %.1e; drift %.1e"
                       " and %.1e, with f + 1e-3 %.1e and %.1e\n", b->id,
                       pc[0], pc[1], worst, dp, dq, d2p, d2q);
                TEST_ASSERT(worst <= 1e-12, "the two forms differ");
                TEST_ASSERT(dp <= 1e-9 && dq <= 1e-9, "drift %g, %g", dp,
                            dq);
                TEST_ASSERT(d2p > 1e-6 && d2q > 1e-6, "f moved: %g, %g",
                            d2p, d2q);
                ndone++;
            }
            vfy_system_clear(sys);
            orb_model_clear(m2);
        }
    }
    TEST_ASSERT(ndone == 3, "only %ld motions checked", (long) ndone);
    _fmpq_vec_clear(vals, d->sys->nvars);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
}

/* gamma3 = c0/(1 + d*gamma1) on the symmetric heavy gyrostat. */
static void check_solve(orb_rand_t r)
{
    const char * file = "data/models/heavy-gyrostat.model";
    orb_model_t m;
    orb_derived_t d;
    orb_polysys_t D;
    orb_solve_result_t res;
    const char * kn[ORB_NPARAMS_MAX];
    fmpq kv[ORB_NPARAMS_MAX];
    char msg[256];
    slong i, nk, dv, ngen = 0, nnoarc = 0;
    fmpq_mpoly_t x;

    orb_model_init(m);
    test_derive(d, m, file, "A=1,B=1,C=17/10",
                "gamma3 = c0/(1 + d*gamma1)");
    TEST_ASSERT(orb_derived_rational(d), "not read as a quotient");
    nk = orb_model_known_list(kn, kv, m);
    TEST_ASSERT(vfy_direct_orbit(D, d->sys->nvars,
                                 (const char * const *) d->sys->names, m->V,
                                 (const char * const *) m->l,
                                 "c0/(1 + d*gamma1)", nk, kn, kv, msg,
                                 sizeof(msg)) == 0, "%s", msg);
    orb_solve_result_init(res, d->sys);
    TEST_ASSERT(orb_solve(res, d->sys, NULL) == ORB_SOLVE_COMPLETE,
                "incomplete");
    dv = orb_polysys_var(d->sys, "d");
    fmpq_mpoly_init(x, d->sys->ctx);
    fmpq_mpoly_gen(x, dv, d->sys->ctx);
    for (i = 0; i < res->len; i++)
    {
        orb_class_t cl;
        orb_class_init(cl, d->sys->nvars);
        TEST_ASSERT(orb_branch_check(res->b + i, D->eqs, D->neqs, D->ctx),
                    "branch %s fails the direct route", res->b[i].id);
        orb_classify(cl, res->b + i, d, m, 40, r);
        if (cl->kind == ORB_CLASS_GENUINE)
        {
            ngen++;
            TEST_ASSERT(orb_branch_check(res->b + i, x, 1, d->sys->ctx),
                        "genuine branch %s with d != 0", res->b[i].id);
        }
        if (cl->kind == ORB_CLASS_NOARC)
        {
            nnoarc++;
            TEST_ASSERT(strstr(cl->reason, "exact") != NULL, "branch %s: no"
                        " arc by sampling only: %s", res->b[i].id,
                        cl->reason);
        }
        orb_class_clear(cl);
    }
    printf("t-ansatz-rational: gamma3 = c0/(1 + d*gamma1), A = B = 1, C ="
           " 17/10: %ld equations, %ld direct; %ld branches on the direct"
           " route, %ld genuine (all with d = 0), %ld without an arc"
           " (exact)\n", (long) d->sys->neqs, (long) D->neqs,
           (long) res->len, (long) ngen, (long) nnoarc);
    TEST_ASSERT(ngen >= 1 && nnoarc == 2, "genuine %ld, no arc %ld",
                (long) ngen, (long) nnoarc);
    fmpq_mpoly_clear(x, d->sys->ctx);
    orb_solve_result_clear(res);
    orb_polysys_clear(D);
    orb_derived_clear(d);
    orb_model_clear(m);
}

/* The tangent planes d = 0, c0^2 = 1 + c1^2 of (c0 + c1*gamma1)/(1 +
   d*gamma1) on the heavy gyrostat with A = B = C = 1: a branch with a
   triangular relation, "no arc" exactly (orb_classify_tangent). */
static void check_tangent(orb_rand_t r)
{
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    slong i, nexact = 0;
    orb_model_init(m);
    test_derive(d, m, "data/models/heavy-gyrostat.model", "A=1,B=1,C=1",
                "gamma3 = (c0 + c1*gamma1)/(1 + d*gamma1)");
    orb_solve_result_init(res, d->sys);
    TEST_ASSERT(orb_solve(res, d->sys, NULL) == ORB_SOLVE_COMPLETE,
                "incomplete");
    for (i = 0; i < res->len; i++)
    {
        orb_class_t cl;
        orb_class_init(cl, d->sys->nvars);
        orb_classify(cl, res->b + i, d, m, 20, r);
        if (cl->kind == ORB_CLASS_NOARC && res->b[i].tri->len > 0
            && strstr(cl->reason, "discriminant zero") != NULL)
            nexact++;
        TEST_ASSERT(cl->kind != ORB_CLASS_NOARC
                    || strstr(cl->reason, "evidence") == NULL, "branch %s:"
                    " no arc by sampling only: %s", res->b[i].id, cl->reason);
        orb_class_clear(cl);
    }
    printf("t-ansatz-rational: (c0 + c1*gamma1)/(1 + d*gamma1), A = B = C ="
           " 1: %ld branches, %ld tangent (exact, with a triangular"
           " relation)\n", (long) res->len, (long) nexact);
    TEST_ASSERT(nexact == 1, "%ld exact tangent branches", (long) nexact);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
}

int main(void)
{
    flint_rand_t st;
    orb_rand_t r;
    unsigned long seed = test_seed("t-ansatz-rational");
    flint_randinit(st);
    flint_randseed(st, seed, seed ^ 0x5a5a5a5aUL);
    orb_rand_init(r, seed);
    check_reduce(st);
    check_curve(r);
    check_solve(r);
    check_tangent(r);
    flint_randclear(st);
    flint_cleanup();
    printf("t-ansatz-rational: all checks pass\n");
    return 0;
}
