/*
    t-direct.c: the two routes to the conditions of an ansatz agree.
    Route 1 (src/derive_circle.c) goes through the orbital equation (5);
    route 2 (verify/direct_circle.c) uses (1), (9) and the integrals only.
    For models where only f and h are unknown, each system has a single
    solution (f, h) (whether the motion is real is checked elsewhere): the
    two must be equal, and every equation of either system vanish there.
    For gamma3 = c0 + c1*gamma1 (heavy gyrostat, A = B = 1 with C = 17/10
    and C = 1; fluid model, A = B = 1, C = 17/10) and gamma3^2 = a0 +
    a1*gamma1 (the Bobylev-Steklov body A = 2, B = 3/2, C = 1 and the
    heavy A = B = 1, C = 17/10), with every other parameter unknown: each
    branch through (5) solves the direct system, and each branch of the
    direct system solves (5) or is a degenerate orbit that (5) excludes.
*/
#include <string.h>
#include "derive.h"
#include "direct.h"
#include "solve.h"
#include "classify.h"
#include "testutil.h"

/* Sets x to the root of the polynomial p of degree 1 in variable v of
   ctx (and free of the others); returns 0 if p is not of that form. */
static int linear_root(fmpq_t x, const fmpq_mpoly_t p, slong v,
                       const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t c;
    fmpq_t p0, p1;
    int ok;
    if (fmpq_mpoly_degree_si(p, v, ctx) != 1)
        return 0;
    fmpq_mpoly_init(c, ctx);
    fmpq_init(p0);
    fmpq_init(p1);
    fmpq_mpoly_evaluate_one_fmpq(c, p, v, p0, ctx);
    ok = fmpq_mpoly_is_fmpq(c, ctx);
    if (ok)
    {
        fmpq_mpoly_get_fmpq(p0, c, ctx);
        fmpq_one(p1);
        fmpq_mpoly_evaluate_one_fmpq(c, p, v, p1, ctx);
        fmpq_mpoly_get_fmpq(p1, c, ctx);
        fmpq_sub(p1, p1, p0);
        fmpq_div(x, p0, p1);
        fmpq_neg(x, x);
    }
    fmpq_clear(p0);
    fmpq_clear(p1);
    fmpq_mpoly_clear(c, ctx);
    return ok;
}

/* Solves S in the unknowns (f, h) when, as here, some equation is linear
   in f alone and, f substituted, some equation is linear in h; checks that
   every equation vanishes at the point.  Returns 1 with (f, h) set. */
static int solve_fh(fmpq_t f, fmpq_t h, const orb_polysys_t S)
{
    slong i, fi = orb_polysys_var(S, "f"), hi = orb_polysys_var(S, "h");
    fmpq_mpoly_t p;
    fmpq * q[2];
    fmpq_t v;
    int gotf = 0, goth = 0, ok = 1;

    TEST_ASSERT(fi >= 0 && hi >= 0 && S->nvars == 2, "unknowns");
    fmpq_mpoly_init(p, S->ctx);
    fmpq_init(v);
    for (i = 0; i < S->neqs && !gotf; i++)
        if (fmpq_mpoly_degree_si(S->eqs + i, hi, S->ctx) <= 0)
            gotf = linear_root(f, S->eqs + i, fi, S->ctx);
    for (i = 0; i < S->neqs && gotf && !goth; i++)
    {
        fmpq_mpoly_evaluate_one_fmpq(p, S->eqs + i, fi, f, S->ctx);
        goth = linear_root(h, p, hi, S->ctx);
    }
    q[fi] = f;
    q[hi] = h;
    for (i = 0; i < S->neqs && gotf && goth; i++)
    {
        TEST_ASSERT(fmpq_mpoly_evaluate_all_fmpq(v, S->eqs + i, q, S->ctx),
                    "eval");
        if (!fmpq_is_zero(v))
            ok = 0;
    }
    fmpq_clear(v);
    fmpq_mpoly_clear(p, S->ctx);
    return ok && gotf && goth;
}

static void compare(const char * set)
{
    orb_model_t m;
    orb_err_t err;
    orb_derived_t d;
    orb_polysys_t S;
    const char * kn[ORB_NPARAMS_MAX];
    fmpq kv[ORB_NPARAMS_MAX];
    slong nk;
    char msg[256];
    fmpq_t f1, f2, h1, h2;

    orb_model_init(m);
    TEST_ASSERT(orb_model_set_list(m, set, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_derive_circle(d, m, 0, err) == 0, "%s", err->msg);
    nk = orb_model_known_list(kn, kv, m);
    TEST_ASSERT(vfy_direct_circle(S, d->sys->nvars,
                (const char * const *) d->sys->names, m->V,
                (const char * const *) m->l, nk, kn, kv, msg,
                sizeof(msg)) == 0, "%s", msg);
    fmpq_init(f1); fmpq_init(f2);
    fmpq_init(h1); fmpq_init(h2);
    TEST_ASSERT(solve_fh(f1, h1, d->sys), "%s: route 1: no solution", set);
    TEST_ASSERT(solve_fh(f2, h2, S), "%s: route 2: no solution", set);
    TEST_ASSERT(fmpq_equal(f1, f2) && fmpq_equal(h1, h2),
                "%s: the routes disagree", set);
    printf("t-direct: both routes: f = ");
    fmpq_print(f1);
    printf(", h = ");
    fmpq_print(h1);
    printf(" (%ld and %ld equations)\n", (long) d->sys->neqs,
           (long) S->neqs);
    fmpq_clear(f1); fmpq_clear(f2);
    fmpq_clear(h1); fmpq_clear(h2);
    orb_polysys_clear(S);
    orb_derived_clear(d);
    orb_model_clear(m);
}

/* Evaluates every equation of D at vals; returns the number nonzero. */
static slong nonzero_at(const orb_polysys_t D, const fmpq * vals)
{
    fmpq ** ptr = malloc(sizeof(fmpq *) * (D->nvars > 0 ? D->nvars : 1));
    fmpq_t v;
    slong i, n = 0;
    fmpq_init(v);
    for (i = 0; i < D->nvars; i++)
        ptr[i] = (fmpq *) vals + i;
    for (i = 0; i < D->neqs; i++)
    {
        fmpq_mpoly_evaluate_all_fmpq(v, D->eqs + i, ptr, D->ctx);
        n += !fmpq_is_zero(v);
    }
    fmpq_clear(v);
    free(ptr);
    return n;
}

/* The converse: solves the direct system D itself; every branch of it
   either solves the system S through (5) (exactly, on the whole branch)
   or lies where a non-degeneracy condition of S vanishes identically (a
   degenerate orbit, 1 + c1^2 - c0^2 = 0 or P constant), and some branch
   solves S. */
static void converse(const orb_polysys_t D, const orb_polysys_t S,
                     const char * ansatz, const char * set)
{
    orb_solve_result_t r;
    slong j, q, nsolve = 0, nexcl = 0;
    orb_solve_result_init(r, D);
    TEST_ASSERT(orb_solve(r, D, NULL) == ORB_SOLVE_COMPLETE,
                "%s %s: the direct system not solved", ansatz, set);
    for (j = 0; j < r->len; j++)
    {
        slong ex = -1;
        if (orb_branch_check(r->b + j, S->eqs, S->neqs, S->ctx))
        {
            nsolve++;
            continue;
        }
        for (q = 0; q < S->nnonzero && ex < 0; q++)
            if (orb_branch_check(r->b + j, S->nonzero + q, 1, S->ctx))
                ex = q;
        TEST_ASSERT(ex >= 0, "%s %s: branch %s of the direct route solves"
                    " neither (5) nor a degenerate case", ansatz, set,
                    r->b[j].id);
        nexcl++;
    }
    TEST_ASSERT(nsolve > 0, "%s %s: no direct branch solves (5)", ansatz,
                set);
    printf("t-direct: %s, %s: the direct system solved (%ld steps): %ld"
           " branches solve (5), %ld are degenerate orbits\n", ansatz, set,
           (long) r->steps, (long) nsolve, (long) nexcl);
    orb_solve_result_clear(r);
}

/* Reads the model file with set, the ansatz, and derives d (with the
   circulating case when oneway) and D, the direct route (for both signs
   of gamma1dot, or for one when oneway). */
static void two_routes(orb_model_t m, orb_ansatz_t a, orb_derived_t d,
                       orb_polysys_t D, const char * file, const char * set,
                       const char * ansatz, int oneway)
{
    char msg[256];
    orb_err_t err;
    orb_model_init(m);
    orb_ansatz_init(a);
    TEST_ASSERT(orb_model_read_file(m, file, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_model_set_list(m, set, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_ansatz_parse_poly(a, ansatz, err) == 0
                && orb_ansatz_bind(a, m, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_derive(d, m, a, oneway ? ORB_DERIVE_CIRCULATING : 0,
                           err) == 0, "%s", err->msg);
    TEST_ASSERT(vfy_direct_ansatz(D, d->sys->nvars,
                                  (const char * const *) d->sys->names, m, a,
                                  oneway, msg, sizeof(msg)) == 0, "%s", msg);
}

/* The ansatz (gamma3 = c0 + c1*gamma1, or gamma3^2 = a0 + a1*gamma1
   through vfy_direct_orbit_sq) on the model file (set): every branch of
   the system through (5) makes every equation of the direct route vanish
   (exactly, on the whole branch); at rational points of the branches
   without triangular relations the direct equations vanish, and with h
   moved by 1/1000 some do not (the check is not empty); and the
   converse (converse above). */
static void plane(const char * file, const char * set, const char * ansatz,
                  orb_rand_t rs)
{
    orb_model_t m;
    orb_ansatz_t a;
    orb_derived_t d;
    orb_polysys_t D;
    orb_solve_result_t r1;
    slong k, i, npts = 0, hi;
    fmpq * vals;
    two_routes(m, a, d, D, file, set, ansatz, 0);
    orb_solve_result_init(r1, d->sys);
    TEST_ASSERT(orb_solve(r1, d->sys, NULL) == ORB_SOLVE_COMPLETE,
                "%s: incomplete", set);
    vals = _fmpq_vec_init(D->nvars);
    hi = orb_polysys_var(D, "h");
    for (i = 0; i < r1->len; i++)
    {
        TEST_ASSERT(orb_branch_check(r1->b + i, D->eqs, D->neqs, D->ctx),
                    "%s: branch %s of (5) fails the direct route", set,
                    r1->b[i].id);
        for (k = 0; k < 5 && hi >= 0; k++)
        {
            fmpq_t t;
            if (orb_branch_point(vals, NULL, r1->b + i,
                                 (const char * const *) D->names, D->ctx, rs))
                continue;
            TEST_ASSERT(nonzero_at(D, vals) == 0, "%s: a point of %s off the"
                        " direct route", set, r1->b[i].id);
            fmpq_init(t);
            fmpq_set_si(t, 1, 1000);
            fmpq_add(vals + hi, vals + hi, t);
            fmpq_clear(t);
            TEST_ASSERT(nonzero_at(D, vals) > 0 || orb_branch_is_dependent(
                        r1->b + i, hi) == 0, "%s: h moved, still on the"
                        " direct route (%s)", set, r1->b[i].id);
            npts++;
        }
    }
    converse(D, d->sys, ansatz, set);
    TEST_ASSERT(npts > 0, "%s %s: no point checked", ansatz, set);
    printf("t-direct: %s, %s %s: %ld equations through (5), %ld direct; all"
           " %ld branches on the direct route, %ld points checked and"
           " moved\n", ansatz, m->name, set,
           (long) d->sys->neqs, (long) D->neqs, (long) r1->len, (long) npts);
    _fmpq_vec_clear(vals, D->nvars);
    orb_solve_result_clear(r1);
    orb_polysys_clear(D);
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);
}

/* The circulating case of the ansatz on the model file (set): every
   branch of the system through (5) squared (on the circle, those with S
   != 0) makes every equation of the direct route for one-way motions
   vanish (exactly, on the whole branch), and at rational points of them
   with h moved by 1/1000 some do not. */
static void oneway(const char * file, const char * set, const char * ansatz,
                   orb_rand_t rs)
{
    orb_model_t m;
    orb_ansatz_t a;
    orb_derived_t d;
    orb_polysys_t D;
    orb_solve_result_t r1;
    slong k, i, npts = 0, hi, nc, nchecked = 0;
    slong * map;
    fmpq * vals;
    fmpq_mpoly_struct * Dc;
    two_routes(m, a, d, D, file, set, ansatz, 1);
    /* D in the unknowns of the circulating system (those of S after),
       to evaluate at moved points */
    nc = d->circ->nvars;
    map = malloc(sizeof(slong) * D->nvars);
    for (k = 0; k < D->nvars; k++)
        map[k] = k;
    Dc = malloc(sizeof(fmpq_mpoly_struct) * D->neqs);
    for (k = 0; k < D->neqs; k++)
    {
        fmpq_mpoly_init(Dc + k, d->circ->ctx);
        fmpq_mpoly_compose_fmpq_mpoly_gen(Dc + k, D->eqs + k, map, D->ctx,
                                          d->circ->ctx);
    }
    orb_solve_result_init(r1, d->circ);
    TEST_ASSERT(orb_solve(r1, d->circ, NULL) == ORB_SOLVE_COMPLETE,
                "%s: incomplete", set);
    vals = _fmpq_vec_init(nc);
    hi = orb_polysys_var(d->circ, "h");
    for (i = 0; i < r1->len; i++)
    {
        /* on the circle, S = 0 (-1: every unknown of S zero on the
           branch) makes U + h vanish on the orbit: no motion, not a
           branch of the circulating case (orbital solve leaves it out) */
        int on = vfy_direct_on_circ(r1->b + i, D, d);
        if (on < 0)
            continue;
        nchecked++;
        TEST_ASSERT(on == 1, "%s: circulating branch %s fails the one-way"
                    " direct route", set, r1->b[i].id);
        for (k = 0; k < 5 && hi >= 0; k++)
        {
            fmpq_t t;
            slong j, nz = 0;
            if (orb_branch_point(vals, NULL, r1->b + i,
                                 (const char * const *) d->circ->names,
                                 d->circ->ctx, rs))
                continue;
            fmpq_init(t);
            fmpq_set_si(t, 1, 1000);
            fmpq_add(vals + hi, vals + hi, t);
            for (j = 0; j < D->neqs; j++)
            {
                fmpq ** ptr = malloc(sizeof(fmpq *) * nc);
                slong q;
                for (q = 0; q < nc; q++)
                    ptr[q] = vals + q;
                fmpq_mpoly_evaluate_all_fmpq(t, Dc + j, ptr, d->circ->ctx);
                nz += !fmpq_is_zero(t);
                free(ptr);
            }
            fmpq_clear(t);
            TEST_ASSERT(nz > 0 || orb_branch_is_dependent(r1->b + i, hi)
                        == 0, "%s: h moved, still on the one-way direct"
                        " route (%s)", set, r1->b[i].id);
            npts++;
        }
    }
    TEST_ASSERT(npts > 0, "%s %s: no point checked", ansatz, set);
    printf("t-direct: %s, circulating, %s %s: %ld equations of (5) squared,"
           " %ld direct one way; all %ld branches (of %ld) on it, %ld points"
           " moved\n", ansatz, m->name, set, (long) d->circ->neqs,
           (long) D->neqs, (long) nchecked, (long) r1->len, (long) npts);
    for (k = 0; k < D->neqs; k++)
        fmpq_mpoly_clear(Dc + k, d->circ->ctx);
    free(Dc);
    free(map);
    _fmpq_vec_clear(vals, nc);
    orb_solve_result_clear(r1);
    orb_polysys_clear(D);
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);
}

int main(void)
{
    /* the heavy symmetric top, and a symmetric gyrostat with gyroscopic
       and quadratic terms, all but f and h fixed */
    compare("A=1,B=1,C=17/10,c=1/3,s1=0,s2=0,s3=1/2,k1=0,k2=0,k3=0,"
            "K11=0,K12=0,K13=0,K22=0,K23=0,K33=0,J11=0,J12=0,J13=0,"
            "J22=0,J23=0,J33=0");
    compare("A=3/2,B=3/2,C=1,c=-2/7,s1=0,s2=0,s3=1/3,k1=0,k2=0,k3=1/4,"
            "K11=1/5,K12=0,K13=0,K22=1/5,K23=0,K33=-1/2,J11=1/7,J12=0,"
            "J13=0,J22=1/7,J23=0,J33=2/9");
    {
        orb_rand_t rs;
        orb_rand_init(rs, test_seed("t-direct"));
        const char * d1 = "gamma3 = c0 + c1*gamma1";
        plane("data/models/heavy-gyrostat.model", "A=1,B=1,C=17/10", d1, rs);
        plane("data/models/heavy-gyrostat.model", "A=1,B=1,C=1", d1, rs);
        plane("data/models/fluid.model", "A=1,B=1,C=17/10", d1, rs);
        /* the Bobylev-Steklov body, and a symmetric one */
        plane("data/models/heavy-gyrostat.model",
              "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0",
              "gamma3^2 = a0 + a1*gamma1", rs);
        plane("data/models/heavy-gyrostat.model", "A=1,B=1,C=17/10",
              "gamma3^2 = a0 + a1*gamma1", rs);
        /* motions one way: Bobylev-Steklov (its whole family), and the
           circle of the symmetric heavy body */
        oneway("data/models/heavy-gyrostat.model",
               "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0",
               "gamma3^2 = a0 + a1*gamma1", rs);
        oneway("data/models/heavy-gyrostat.model",
               "A=1,B=1,C=17/10,s1=0,s2=0,k1=0,k2=0", "gamma3 = c", rs);
    }
    printf("t-direct: all checks pass\n");
    return 0;
}
