/*
    t-classify-exact.c: the exact verdicts of the classification
    (classify_exact.c) on branches written by hand, against answers known
    in closed form.  Triangular branches (orb_classify_tri) over the
    system of gamma3 = c (fluid model, A = 11/16, B = 17/16, C = 7/8); the
    two branches of that system with c^2 + 187/9 = 0 that the solver
    finds (tests/t-complete-singular.c, ORBITAL_SEED=2) are shown to have
    no real member.  Planes with numbers for c0, c1 on the whole branch
    (orb_classify_plane), over gamma3 = c and gamma3 = c0 + c1 gamma1.
*/
#include <string.h>
#include "classify.h"
#include "testutil.h"

/* The verdict of orb_classify_plane on the branch with the relations
   rels ("x=expr;..."). */
static void plane(const orb_derived_t d, const char * rels, int expect)
{
    orb_branch_t b;
    fmpq_mpoly_t n, one;
    char buf[256], why[256], * tok, * save;
    int got;
    fmpq_mpoly_init(n, d->sys->ctx);
    fmpq_mpoly_init(one, d->sys->ctx);
    fmpq_mpoly_one(one, d->sys->ctx);
    orb_branch_init(b, d->sys->nvars);
    strcpy(buf, rels);
    for (tok = strtok_r(buf, ";", &save); tok; tok = strtok_r(NULL, ";", &save))
    {
        char * eq = strchr(tok, '=');
        slong x;
        *eq = '\0';
        x = orb_polysys_var(d->sys, tok);
        TEST_ASSERT(x >= 0, "no unknown %s", tok);
        TEST_ASSERT(fmpq_mpoly_set_str_pretty(n, eq + 1,
                    (const char **) d->sys->names, d->sys->ctx) == 0,
                    "cannot parse %s", eq + 1);
        TEST_ASSERT(orb_branch_substitute(b, x, n, one, d->sys->ctx), "%s",
                    rels);
    }
    b->open = 0;
    why[0] = '\0';
    got = orb_classify_plane(why, sizeof(why), b, d);
    if (got != expect)
        TEST_FAIL("plane %s: got %d (%s), expected %d", rels, got, why,
                  expect);
    printf("t-classify-exact: %s: %s\n", rels, got < 0 ? "undecided" : why);
    orb_branch_clear(b, d->sys->ctx);
    fmpq_mpoly_clear(n, d->sys->ctx);
    fmpq_mpoly_clear(one, d->sys->ctx);
}

static void one(const orb_derived_t d, const char * var, const char * tri,
                int expect)
{
    orb_branch_t b;
    fmpq_mpoly_t p;
    char why[256];
    slong x = orb_polysys_var(d->sys, var);
    int got;
    TEST_ASSERT(x >= 0, "no unknown %s", var);
    fmpq_mpoly_init(p, d->sys->ctx);
    TEST_ASSERT(fmpq_mpoly_set_str_pretty(p, tri,
                (const char **) d->sys->names, d->sys->ctx) == 0,
                "cannot parse %s", tri);
    orb_branch_init(b, d->sys->nvars);
    orb_solve_pvec_push(b->tri, p, d->sys->ctx);
    b->tri_var[0] = x;
    b->open = 0;
    why[0] = '\0';
    got = orb_classify_tri(why, sizeof(why), b, d);
    if (got != expect)
        TEST_FAIL("%s = 0 (in %s): got %d (%s), expected %d", tri, var, got,
                  why, expect);
    printf("t-classify-exact: %s = 0: %s\n", tri, got < 0 ? "undecided" : why);
    orb_branch_clear(b, d->sys->ctx);
    fmpq_mpoly_clear(p, d->sys->ctx);
}

int main(void)
{
    orb_model_t m;
    orb_ansatz_t a;
    orb_derived_t d;
    orb_err_t err;
    orb_solve_result_t res;
    slong i, nnonreal = 0;

    orb_model_init(m);
    orb_ansatz_init(a);
    TEST_ASSERT(orb_model_read_file(m, "data/models/fluid.model", err) == 0,
                "%s", err->msg);
    TEST_ASSERT(orb_ansatz_parse_poly(a, "gamma3 = c", err) == 0, "%s",
                err->msg);
    TEST_ASSERT(orb_ansatz_set_list(a, m, "A=11/16,B=17/16,C=7/8", err)
                == 0, "%s", err->msg);
    TEST_ASSERT(orb_derive(d, m, a, 0, err) == 0, "%s", err->msg);

    one(d, "c", "c^2 + 187/9", ORB_CLASS_NONPHYSICAL);
    one(d, "c", "c^2 - 17/3", ORB_CLASS_NOARC);     /* c = +-2.38 */
    one(d, "c", "c^3 - 2", ORB_CLASS_NOARC);        /* c = 1.26 */
    one(d, "c", "c^2 - 1/4", -1);                   /* c = +-1/2 */
    one(d, "c", "c^3 - 3*c + 1", -1);   /* roots -1.88, 0.35, 1.53 */
    one(d, "c", "c^4 - 5*c^2 + 5", ORB_CLASS_NOARC);    /* +-1.18, +-1.90 */
    one(d, "c", "c^4 - 5*c^2 + 3", -1); /* +-0.83, +-2.08 */
    one(d, "K11", "K11^2 + 1", ORB_CLASS_NONPHYSICAL);
    one(d, "K11", "K11^2 - 17/3", -1);  /* |c| matters for c only */
    one(d, "K11", "K11^2 + c^2 - 2", -1);   /* not univariate */

    orb_solve_result_init(res, d->sys);
    TEST_ASSERT(orb_solve(res, d->sys, NULL) == ORB_SOLVE_COMPLETE,
                "incomplete");
    for (i = 0; i < res->len; i++)
    {
        orb_class_t cl;
        orb_rand_t r;
        if (res->b[i].tri->len == 0)
            continue;
        orb_rand_init(r, 1);
        orb_class_init(cl, d->sys->nvars);
        orb_classify(cl, res->b + i, d, m, 5, r);
        printf("t-classify-exact: branch %s: %s\n", res->b[i].id, cl->reason);
        nnonreal += (cl->kind == ORB_CLASS_NONPHYSICAL
                     && strstr(cl->reason, "c^2 + 187/9") != NULL);
        orb_class_clear(cl);
    }
    TEST_ASSERT(nnonreal == 2, "%ld branches shown without a real member,"
                " expected 2", (long) nnonreal);
    orb_solve_result_clear(res);

    plane(d, "c=2", ORB_CLASS_NOARC);
    plane(d, "c=-3/2", ORB_CLASS_NOARC);
    plane(d, "c=1/2", -1);
    plane(d, "c=K11", -1);          /* not one plane on the branch */
    plane(d, "c=K11+3", -1);        /* |c| > 1 at most points: still not
                                       one plane */
    plane(d, "c=K11;K11=5", ORB_CLASS_NOARC);
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);

    orb_model_init(m);
    orb_ansatz_init(a);
    TEST_ASSERT(orb_model_read_file(m, "data/models/fluid.model", err) == 0,
                "%s", err->msg);
    TEST_ASSERT(orb_ansatz_parse_poly(a, "gamma3 = c0 + c1*gamma1", err)
                == 0, "%s", err->msg);
    TEST_ASSERT(orb_ansatz_set_list(a, m, "A=11/16,B=17/16,C=7/8", err)
                == 0, "%s", err->msg);
    TEST_ASSERT(orb_derive(d, m, a, 0, err) == 0, "%s", err->msg);
    plane(d, "c0=2;c1=1", ORB_CLASS_NOARC);         /* 1 + 1 - 4 < 0 */
    plane(d, "c0=1;c1=0", ORB_CLASS_NOARC);         /* touches: a point */
    plane(d, "c0=1;c1=1", -1);                      /* a circle */
    plane(d, "c0=3/2", -1);                         /* c1 free */
    plane(d, "c0=2*c1", -1);    /* 1 - 3 c1^2: the sign depends on c1 */
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);

    /* gamma3^2 = a0 + a1 gamma1: P >= 0 and r = 1 - gamma1^2 - P >= 0 */
    orb_model_init(m);
    orb_ansatz_init(a);
    TEST_ASSERT(orb_model_read_file(m, "data/models/heavy-gyrostat.model",
                                    err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_ansatz_parse_poly(a, "gamma3^2 = a0 + a1*gamma1", err)
                == 0, "%s", err->msg);
    TEST_ASSERT(orb_ansatz_set_list(a, m, "A=2,B=3/2,C=1", err) == 0, "%s",
                err->msg);
    TEST_ASSERT(orb_derive(d, m, a, 0, err) == 0, "%s", err->msg);
    plane(d, "a0=3;a1=1", ORB_CLASS_NOARC);     /* r < 0 everywhere */
    plane(d, "a0=2;a1=2", ORB_CLASS_NOARC);     /* r = -(gamma1 + 1)^2:
                                                   the point (-1, 0, 0) */
    plane(d, "a0=-3;a1=1", ORB_CLASS_NOARC);    /* P >= 0 for gamma1 >= 3 */
    plane(d, "a0=-1;a1=1", ORB_CLASS_NOARC);    /* only gamma1 = 1 */
    plane(d, "a0=-1;a1=-1", ORB_CLASS_NOARC);   /* only gamma1 = -1 */
    plane(d, "a0=0;a1=1", -1);                  /* an arc through 0 */
    plane(d, "a0=1;a1=-1", -1);                 /* gamma1 in [0, 1] */
    plane(d, "a0=-1/2;a1=1", -1);               /* gamma1 in [1/2, ...] */
    plane(d, "a0=a1", -1);                      /* not one orbit */
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);
    printf("t-classify-exact: PASS\n");
    return 0;
}
