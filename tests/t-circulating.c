/*
    t-circulating.c: Lagrange's regular precession, the case the generic
    split of the radical cannot see.  For the heavy symmetric top (A = B =
    1, C = 17/10, centre of mass s3 = 1/2 on the axis) on the circle gamma3
    = 1/3:
    - the generic system has no real motion (it forces f = 0 and an energy
      below the potential);
    - the circulating system (lambda1 W = S^2 on the circle) has, besides
      S = 0, a branch with S = r0 constant: h and f tied by one relation;
    - a point of it, with f from that relation, integrated by (1), stays on
      the circle: |gamma3 - c| <= 1e-8 over t in [0, 30], and moving f by
      1e-3 off the relation makes gamma3 drift;
    - the same case written the other way, as (5) squared on the circle
      (the form every other ansatz uses), has the same solutions: every
      branch of the S form satisfies it exactly, and its branches are those
      of the generic system and one per branch of the S form, of the same
      dimension.
*/
#include <math.h>
#include <string.h>
#include "classify.h"
#include "testutil.h"

static const char set[] = "A=1,B=1,C=17/10,s1=0,s2=0,s3=1/2,k1=0,k2=0,"
                          "k3=0,c=1/3";

/* Evaluates p (in f and r0 only, others at zero) at (f, r0) in double. */
static double eval2(const fmpq_mpoly_t p, const orb_polysys_t S, double f,
                    double r0)
{
    slong n = S->nvars, i, fi = orb_polysys_var(S, "f"),
          ri = orb_polysys_var(S, "r0");
    double * x = calloc(n, sizeof(double)), v = 0.0;
    ulong * e = malloc(sizeof(ulong) * n);
    fmpq_t c;
    fmpq_init(c);
    x[fi] = f;
    x[ri] = r0;
    for (i = 0; i < fmpq_mpoly_length(p, S->ctx); i++)
    {
        slong k;
        double t;
        fmpq_mpoly_get_term_coeff_fmpq(c, p, i, S->ctx);
        fmpq_mpoly_get_term_exp_ui(e, p, i, S->ctx);
        t = fmpq_get_d(c);
        for (k = 0; k < n; k++)
            t *= pow(x[k], (double) e[k]);
        v += t;
    }
    fmpq_clear(c);
    free(x);
    free(e);
    return v;
}

/* The S form and (5) squared (ORB_DERIVE_SQUARED) on the circle: each
   branch of the S form lies exactly on (5) squared; the branches of (5)
   squared outside the generic system are as many as those of the S form
   (S = 0 included: U + h = 0 on the circle), with the same dimensions
   (S is fixed up to sign by the parameters where lambda1 W != 0). */
static void two_forms(const orb_model_t m, const orb_derived_t d,
                      const orb_solve_result_t res)
{
    orb_derived_t q;
    orb_solve_result_t rq;
    orb_err_t err;
    slong nu = d->sys->nvars, i, k, ns = 0, nq = 0, ng = 0;
    slong * map = malloc(sizeof(slong) * nu);
    fmpq_mpoly_struct * qe;
    slong dims_s[8], dims_q[8];

    TEST_ASSERT(orb_derive_circle(q, m, ORB_DERIVE_CIRCULATING
                                  | ORB_DERIVE_SQUARED, err) == 0,
                "%s", err->msg);
    TEST_ASSERT(q->circ->nvars == nu, "(5) squared has extra unknowns");
    for (k = 0; k < nu; k++)
        map[k] = k;
    qe = malloc(sizeof(fmpq_mpoly_struct) * q->circ->neqs);
    for (i = 0; i < q->circ->neqs; i++)
    {
        fmpq_mpoly_init(qe + i, d->circ->ctx);
        fmpq_mpoly_compose_fmpq_mpoly_gen(qe + i, q->circ->eqs + i, map,
                                          q->circ->ctx, d->circ->ctx);
    }
    for (i = 0; i < res->len; i++)
    {
        TEST_ASSERT(orb_branch_check(res->b + i, qe, q->circ->neqs,
                                     d->circ->ctx),
                    "S-form branch %s is not on (5) squared", res->b[i].id);
        if (ns < 8)
            dims_s[ns++] = orb_branch_dim(res->b + i);
    }
    orb_solve_result_init(rq, q->circ);
    TEST_ASSERT(orb_solve(rq, q->circ, NULL) == ORB_SOLVE_COMPLETE,
                "(5) squared: incomplete");
    for (i = 0; i < rq->len; i++)
    {
        TEST_ASSERT(orb_branch_check(rq->b + i, q->circ->eqs, q->circ->neqs,
                                     q->circ->ctx), "back-substitution");
        if (orb_branch_check(rq->b + i, q->sys->eqs, q->sys->neqs,
                             q->sys->ctx))
            ng++;
        else if (nq < 8)
            dims_q[nq++] = orb_branch_dim(rq->b + i);
    }
    printf("t-circulating: (5) squared: %ld equations, %ld branches (%ld of"
           " of them in the generic system); the S form: %ld branches\n",
           (long) q->circ->neqs, (long) rq->len, (long) ng, (long) ns);
    TEST_ASSERT(nq == ns, "%ld branches of (5) squared outside the generic"
                " system, %ld of the S form", (long) nq,
                (long) ns);
    for (i = 0; i < nq; i++)
    {
        int hit = 0;
        for (k = 0; k < ns; k++)
            hit |= dims_q[i] == dims_s[k];
        TEST_ASSERT(hit, "a branch of (5) squared of dimension %ld has no"
                    " S-form partner", (long) dims_q[i]);
    }
    for (i = 0; i < q->circ->neqs; i++)
        fmpq_mpoly_clear(qe + i, d->circ->ctx);
    free(qe);
    free(map);
    orb_solve_result_clear(rq);
    orb_derived_clear(q);
}

int main(void)
{
    orb_model_t m;
    orb_err_t err;
    orb_derived_t d;
    orb_solve_result_t res;
    vfy_system_t sys;
    const orb_branch_struct * b = NULL;
    double f, h, r0 = 1.0, drift, g1, lo, hi;
    slong i, hrel;
    int it;

    orb_model_init(m);
    TEST_ASSERT(orb_model_read_file(m, "data/models/heavy-gyrostat.model",
                                    err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_model_set_list(m, set, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_derive_circle(d, m, ORB_DERIVE_CIRCULATING, err) == 0,
                "%s", err->msg);
    orb_solve_result_init(res, d->circ);
    TEST_ASSERT(orb_solve(res, d->circ, NULL) == ORB_SOLVE_COMPLETE,
                "incomplete");
    TEST_ASSERT(res->len == 2, "%ld circulating branches", (long) res->len);
    for (i = 0; i < res->len; i++)
    {
        TEST_ASSERT(orb_branch_check(res->b + i, d->circ->eqs,
                    d->circ->neqs, d->circ->ctx), "back-substitution");
        if (res->b[i].tri->len == 1)
            b = res->b + i;
    }
    TEST_ASSERT(b != NULL, "no branch with a relation between f and r0");
    two_forms(m, d, res);
    /* f from the relation with r0 = 1 (bisection on the root of larger
       modulus), h from its relation */
    lo = 0.0;
    hi = 10.0;
    TEST_ASSERT(eval2(b->tri->p, d->circ, lo, r0)
                * eval2(b->tri->p, d->circ, hi, r0) < 0, "no sign change");
    for (it = 0; it < 200; it++)
    {
        double mid = 0.5 * (lo + hi);
        if (eval2(b->tri->p, d->circ, lo, r0)
            * eval2(b->tri->p, d->circ, mid, r0) <= 0)
            hi = mid;
        else
            lo = mid;
    }
    f = 0.5 * (lo + hi);
    hrel = orb_branch_rel_index(b, orb_polysys_var(d->circ, "h"));
    TEST_ASSERT(hrel >= 0, "h is not dependent");
    h = eval2(b->rel_num->p + hrel, d->circ, f, r0)
        / eval2(b->rel_den->p + hrel, d->circ, f, r0);
    vfy_system_init(sys);
    TEST_ASSERT(orb_model_get_system(sys, m, err) == 0, "%s", err->msg);
    TEST_ASSERT(vfy_circle_drift(&drift, &g1, sys, 1.0 / 3, f, h, 30.0)
                == 0, "no real motion at f = %g, h = %g", f, h);
    printf("t-circulating: regular precession f = %.15g, h = %.15g:"
           " |gamma3 - c| <= %.1e\n", f, h, drift);
    TEST_ASSERT(drift <= 1e-8, "drift %g", drift);
    TEST_ASSERT(vfy_circle_drift(&drift, &g1, sys, 1.0 / 3, f + 1e-3, h,
                                 30.0) == 0, "no motion");
    printf("t-circulating: with f + 1e-3: %.1e\n", drift);
    TEST_ASSERT(drift > 1e-6, "f moved off the relation, no drift");
    vfy_system_clear(sys);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    printf("t-circulating: all checks pass\n");
    return 0;
}
