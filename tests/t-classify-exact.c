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

/* The exact verdict (orb_classify_tri, then orb_classify_tri_curve) on
   the branch with the relations rels ("x=num|den;...", "|den" optional)
   and the triangular relations tris ("x:poly;...", each univariate). */
static void tri_curve(const orb_derived_t d, const char * rels,
                      const char * tris, int expect)
{
    orb_branch_t b;
    fmpq_mpoly_t n, den;
    char buf[256], why[512], * tok, * save;
    slong j = 0;
    int got;
    fmpq_mpoly_init(n, d->sys->ctx);
    fmpq_mpoly_init(den, d->sys->ctx);
    orb_branch_init(b, d->sys->nvars);
    strcpy(buf, rels);
    for (tok = strtok_r(buf, ";", &save); tok; tok = strtok_r(NULL, ";", &save))
    {
        char * eq = strchr(tok, '='), * bar = strchr(tok, '|');
        slong x;
        *eq = '\0';
        if (bar != NULL)
            *bar = '\0';
        x = orb_polysys_var(d->sys, tok);
        TEST_ASSERT(x >= 0, "no unknown %s", tok);
        TEST_ASSERT(fmpq_mpoly_set_str_pretty(n, eq + 1,
                    (const char **) d->sys->names, d->sys->ctx) == 0
                    && fmpq_mpoly_set_str_pretty(den, bar ? bar + 1 : "1",
                    (const char **) d->sys->names, d->sys->ctx) == 0,
                    "cannot parse %s", eq + 1);
        TEST_ASSERT(orb_branch_substitute(b, x, n, den, d->sys->ctx), "%s",
                    rels);
    }
    strcpy(buf, tris);
    for (tok = strtok_r(buf, ";", &save); tok; tok = strtok_r(NULL, ";", &save))
    {
        char * colon = strchr(tok, ':');
        *colon = '\0';
        TEST_ASSERT(fmpq_mpoly_set_str_pretty(n, colon + 1,
                    (const char **) d->sys->names, d->sys->ctx) == 0,
                    "cannot parse %s", colon + 1);
        orb_solve_pvec_push(b->tri, n, d->sys->ctx);
        b->tri_var[j++] = orb_polysys_var(d->sys, tok);
    }
    b->open = 0;
    why[0] = '\0';
    got = orb_classify_tri(why, sizeof(why), b, d);
    if (got < 0)
        got = orb_classify_tri_curve(why, sizeof(why), b, d);
    if (got != expect)
        TEST_FAIL("%s; %s: got %d (%s), expected %d", rels, tris, got, why,
                  expect);
    printf("t-classify-exact: %s; %s: %s\n", rels, tris, got < 0
           ? "undecided" : why);
    orb_branch_clear(b, d->sys->ctx);
    fmpq_mpoly_clear(n, d->sys->ctx);
    fmpq_mpoly_clear(den, d->sys->ctx);
}

/* Reads the model file, the ansatz with the values set, and derives d. */
static void setup(orb_derived_t d, orb_model_t m, orb_ansatz_t a,
                  const char * file, const char * ansatz, const char * set)
{
    orb_err_t err;
    orb_model_init(m);
    orb_ansatz_init(a);
    TEST_ASSERT(orb_model_read_file(m, file, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_ansatz_parse_poly(a, ansatz, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_ansatz_set_list(a, m, set, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_derive(d, m, a, 0, err) == 0, "%s", err->msg);
}

int main(void)
{
    orb_model_t m;
    orb_ansatz_t a;
    orb_derived_t d;
    orb_solve_result_t res;
    slong i, nnonreal = 0;

    setup(d, m, a, "data/models/fluid.model", "gamma3 = c",
          "A=11/16,B=17/16,C=7/8");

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

    setup(d, m, a, "data/models/fluid.model", "gamma3 = c0 + c1*gamma1",
          "A=11/16,B=17/16,C=7/8");
    plane(d, "c0=2;c1=1", ORB_CLASS_NOARC);         /* 1 + 1 - 4 < 0 */
    plane(d, "c0=1;c1=0", ORB_CLASS_NOARC);         /* touches: a point */
    plane(d, "c0=1;c1=1", -1);                      /* a circle */
    plane(d, "c0=3/2", -1);                         /* c1 free */
    plane(d, "c0=2*c1", -1);    /* 1 - 3 c1^2: the sign depends on c1 */
    /* triangular branches whose orbit is one circle or plane */
    tri_curve(d, "c1=0", "c0:c0^2 - 250/63", ORB_CLASS_NOARC);
    tri_curve(d, "c1=0", "c0:c0^2 - 1/4", -1);
    tri_curve(d, "K11=c0", "c1:c1^2 - 43/27;c0:c0^2 - 1505/9",
              ORB_CLASS_NOARC);                 /* 1 + c1^2 - c0^2 < 0 */
    tri_curve(d, "K11=c0", "c1:c1^2 - 43/27;c0:c0^2 - 2", -1);
    tri_curve(d, "", "c0:c0^4 - 8810/189*c0^2 + 172225/729", -1);
    /* c0^2 = 40.8 or 5.79, c1^2 = 43/27: 1 + c1^2 - c0^2 < 0 at each of
       the 8 real combinations, but not one number */
    tri_curve(d, "", "c1:c1^2 - 43/27;c0:c0^4 - 8810/189*c0^2 + 172225/729",
              ORB_CLASS_NOARC);
    /* c0^2 = 1 or 4: positive at c0 = +-1 */
    tri_curve(d, "", "c1:c1^2 - 43/27;c0:c0^4 - 5*c0^2 + 4", -1);
    /* a relation c0 = 1/(5 c1) substituted: c1 = +-1/10 (c1^2 = -1/100
       is not real), c0^2 = 4, 1 + c1^2 - c0^2 = -2.99 */
    tri_curve(d, "c0=1/5|c1", "c1:c1^4 - 1/10000", ORB_CLASS_NOARC);
    /* c0 = 1/(10 c1): c0^2 = 1, 1 + c1^2 - c0^2 = 1/100 > 0 */
    tri_curve(d, "c0=1/10|c1", "c1:c1^4 - 1/10000", -1);
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);

    /* a parabola gamma3 = c0 + c2 gamma1^2 on a triangular branch */
    setup(d, m, a, "data/models/heavy-gyrostat.model",
          "gamma3 = c0 + c1*gamma1 + c2*gamma1^2", "A=1,B=5/4,C=17/10");
    /* c0 c2 = 7/102, c0^2 = 49/(102^2 c2^2) = 35/18: R = -7/2890 x^4 -
       58/51 x^2 - 17/18 < 0 */
    tri_curve(d, "c1=0;c0=7/102|c2", "c2:c2^2 - 7/2890", ORB_CLASS_NOARC);
    /* c0 c2 = 1/10, c0^2 = 1/25: R = 24/25 - 6/5 x^2 - x^4/4, > 0 at 0 */
    tri_curve(d, "c1=0;c0=1/10|c2", "c2:c2^2 - 1/4", -1);
    tri_curve(d, "c1=0", "c2:c2^2 - 1/4", -1);  /* c0 free: not one curve */
    /* degree 2 in form, a plane on the branch: 1 + c1^2 - c0^2 = -4445/27 */
    tri_curve(d, "c2=0", "c1:c1^2 - 43/27;c0:c0^2 - 1505/9",
              ORB_CLASS_NOARC);
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);

    /* gamma3^2 = a0 + a1 gamma1: P >= 0 and r = 1 - gamma1^2 - P >= 0 */
    setup(d, m, a, "data/models/heavy-gyrostat.model",
          "gamma3^2 = a0 + a1*gamma1", "A=2,B=3/2,C=1");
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
