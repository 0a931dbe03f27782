/*
    t-branches.c: the branches of gamma3 = c on rational specialisations
    (A, B, C, c fixed; one with A = B, one with A != B, one with c = 0),
    checked three ways:
    - exact back-substitution into the coefficient system;
    - exact back-substitution into the system of the direct route from
      (1) (verify/direct_circle.c), which does not use (5), and of the
      direct route's own branches into the first system;
    - numerically: at 3 random points of every genuine branch, (1)
      integrated from a state on the circle keeps |gamma3 - c| <= 1e-8 for
      t in [0, 30]; with one relation broken by 1e-3, gamma3 drifts by
      more than 1e-6.
*/
#include <math.h>
#include <string.h>
#include "classify.h"
#include "direct.h"
#include "testutil.h"

static int check_spec(const char * set, orb_rand_t r, slong * ngenuine)
{
    orb_model_t m;
    orb_err_t err;
    orb_derived_t d;
    orb_polysys_t D;
    orb_solve_result_t res;
    const char * kn[ORB_NPARAMS_MAX];
    fmpq kv[ORB_NPARAMS_MAX];
    char msg[256];
    slong nk, i, k;

    orb_model_init(m);
    TEST_ASSERT(orb_model_set_list(m, set, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_derive_circle(d, m, 0, err) == 0, "%s", err->msg);
    orb_solve_result_init(res, d->sys);
    TEST_ASSERT(orb_solve(res, d->sys, NULL) == ORB_SOLVE_COMPLETE,
                "%s: incomplete", set);
    nk = orb_model_known_list(kn, kv, m);
    TEST_ASSERT(vfy_direct_circle(D, d->sys->nvars,
                (const char * const *) d->sys->names, m->V,
                (const char * const *) m->l, nk, kn, kv, msg,
                sizeof(msg)) == 0, "%s", msg);
    for (i = 0; i < res->len; i++)
    {
        orb_branch_struct * b = res->b + i;
        orb_class_t cl;
        int p;
        TEST_ASSERT(orb_branch_check(b, d->sys->eqs, d->sys->neqs,
                    d->sys->ctx), "%s: branch %s fails back-substitution",
                    set, b->id);
        TEST_ASSERT(orb_branch_check(b, D->eqs, D->neqs, D->ctx),
                    "%s: branch %s fails the direct route", set, b->id);
        orb_class_init(cl, d->sys->nvars);
        orb_classify(cl, b, d, m, 40, r);
        printf("t-branches: %s: branch %s dim %ld: %s\n", set, b->id,
               (long) orb_branch_dim(b), cl->reason);
        if (cl->kind == ORB_CLASS_GENUINE)
        {
            (*ngenuine)++;
            /* 3 random points, and one relation broken at each */
            for (p = 0; p < 3; p++)
            {
                orb_class_t c2;
                orb_model_t m2;
                vfy_system_t sys;
                double drift, g1, c, f, h;
                fmpq_t eps;
                slong dep;
                orb_class_init(c2, d->sys->nvars);
                orb_classify(c2, b, d, m, 40, r);
                TEST_ASSERT(c2->kind == ORB_CLASS_GENUINE
                            && c2->drift <= 1e-8, "%s: point %d: %s", set,
                            p, c2->reason);
                /* break the last relation by 1e-3 */
                TEST_ASSERT(b->nrel > 0, "no relation to break");
                dep = b->rel_var[b->nrel - 1];
                fmpq_init(eps);
                fmpq_set_si(eps, 1, 1000);
                fmpq_add(c2->point + dep, c2->point + dep, eps);
                fmpq_clear(eps);
                orb_model_init(m2);
                orb_model_set_point(m2, m, d, c2->point);
                vfy_system_init(sys);
                TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s",
                            err->msg);
                c = fmpq_get_d(m2->value + ORB_P_CC);
                f = fmpq_get_d(m2->value + ORB_P_F);
                h = fmpq_get_d(m2->value + ORB_P_H);
                if (vfy_circle_drift(&drift, &g1, sys, c, f, h, 30.0) == 0)
                    TEST_ASSERT(drift > 1e-6, "%s: %s broken by 1e-3, yet"
                                " the drift is only %g", set,
                                d->sys->names[dep], drift);
                printf("t-branches:   point %d: drift %.1e; with %s + 1e-3:"
                       " %.1e\n", p, c2->drift, d->sys->names[dep], drift);
                vfy_system_clear(sys);
                orb_model_clear(m2);
                orb_class_clear(c2);
            }
        }
        orb_class_clear(cl);
    }
    /* the converse: the branches of the direct route's own system solve
       the first route's system, so both routes give the same solution
       set */
    {
        orb_solve_result_t res2;
        orb_solve_result_init(res2, D);
        TEST_ASSERT(orb_solve(res2, D, NULL) == ORB_SOLVE_COMPLETE,
                    "%s: the direct system is not solved", set);
        for (i = 0; i < res2->len; i++)
            TEST_ASSERT(orb_branch_check(res2->b + i, d->sys->eqs,
                        d->sys->neqs, d->sys->ctx), "%s: branch %s of the"
                        " direct route fails the first route", set,
                        res2->b[i].id);
        printf("t-branches: %s: %ld branches from (5), %ld from (1)"
               " directly, each solving the other system\n", set,
               (long) res->len, (long) res2->len);
        orb_solve_result_clear(res2);
    }
    k = res->len;
    orb_polysys_clear(D);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    return (int) k;
}

int main(void)
{
    orb_rand_t r;
    ulong seed = test_seed("t-branches");
    slong ngen = 0;
    int nb;

    orb_rand_init(r, seed);
    nb = check_spec("A=1,B=1,C=17/10,c=1/3", r, &ngen);
    TEST_ASSERT(nb == 1 && ngen == 1, "A = B: %d branches, %ld genuine", nb,
                (long) ngen);
    ngen = 0;
    nb = check_spec("A=1,B=5/4,C=17/10,c=1/3", r, &ngen);
    TEST_ASSERT(nb == 1 && ngen == 0, "A != B: %d branches, %ld genuine",
                nb, (long) ngen);
    ngen = 0;
    nb = check_spec("A=3/2,B=1,C=7/4,c=0", r, &ngen);
    TEST_ASSERT(ngen >= 1, "c = 0, A != B: no genuine branch");
    printf("t-branches: all checks pass\n");
    return 0;
}
