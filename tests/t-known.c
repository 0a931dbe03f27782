/*
    t-known.c: golden tests against data/known/ (doc/known.md).
    For every file whose ansatz the tool handles: derive and solve the
    stated specialisation through the library, check exactly that the
    known family solves the coefficient system and lies in a branch
    (substituted into its relations, triangular relations and nonzero
    conditions; dimension by an exact Jacobian rank), and confirm a random
    member numerically by integrating (1): on the circle for a motion
    (|gamma3 - c| <= 1e-8 over [0, 30], and drifting with f moved by 1e-3),
    a fixed state for a permanent rotation (and moving with mu moved).  A
    known solution the tool does not find fails with its name.  Then the
    reader's refusals of malformed files, with file, line and column.
*/
#include <math.h>
#include <string.h>
#include <dirent.h>
#include "classify.h"
#include "known.h"
#include "testutil.h"

/* max |y(t) - y(0)| over [0, 20] from y0. */
static double fixed_drift(const vfy_system_t sys, const double y0[6])
{
    double ts[40], ys[240], w = 0.0;
    vfy_stats_t st;
    int i, j;
    for (i = 0; i < 40; i++)
        ts[i] = 0.5 * (i + 1);
    TEST_ASSERT(vfy_ode_d(ys, sys, y0, ts, 40, 1e-15, st) == 0,
                "integrator failed");
    for (i = 0; i < 40; i++)
        for (j = 0; j < 6; j++)
            w = fmax(w, fabs(ys[6 * i + j] - y0[j]));
    return w;
}

/* min over the direction sv of max |gamma3(t) - c| over [0, 30] from the
   state on the circle at gamma1 = g1 with constants f, h; 1 if none. */
static double circle_drift(const vfy_system_t sys, double c, double g1,
                           double f, double h)
{
    double ts[200], ys[1200], y[6], best = 1.0;
    vfy_stats_t st;
    int i, sv;
    for (i = 0; i < 200; i++)
        ts[i] = 0.15 * (i + 1);
    for (sv = -1; sv <= 1; sv += 2)
    {
        double w = 0.0;
        if (vfy_circle_state(y, sys, c, g1, 1, sv, f, h)
            || vfy_ode_d(ys, sys, y, ts, 200, 1e-15, st))
            continue;
        for (i = 0; i < 200; i++)
            w = fmax(w, fabs(ys[6 * i + 2] - c));
        best = fmin(best, w);
    }
    return best;
}

/* The numerical confirmation of a member vals of k in the circulating
   case of a non-constant orbit: (1) integrated from the orbit, started in
   both directions, keeps it in one (<= 1e-8 over [0, 30]); with f moved by
   1e-3 it leaves. */
static void confirm_oneway(const orb_known_t k, const orb_derived_t d,
                           const orb_model_t m, const fmpq * vals)
{
    orb_model_t m2;
    orb_err_t err;
    vfy_system_t sys;
    fmpq * gq = _fmpq_vec_init(ORB_ORBIT_NCOEFFS(d));
    double * gc = malloc(sizeof(double) * ORB_ORBIT_NCOEFFS(d));
    orb_curve_struct curve;
    double f, h, drift, drift2, g1;
    int sv;
    orb_model_init(m2);
    orb_model_set_point(m2, m, d, vals);
    vfy_system_init(sys);
    TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_orbit_coeffs_at(gc, gq, &curve, d, vals) == 0, "%s: g at the"
                " member", k->name);
    f = fmpq_get_d(m2->value + ORB_P_F);
    h = fmpq_get_d(m2->value + ORB_P_H);
    TEST_ASSERT(orb_orbit_drift_oneway(&drift, &g1, &sv, sys, &curve,
                                       d->square, f, h, 30.0) == 0,
                "%s: no motion at the member", k->name);
    TEST_ASSERT(orb_orbit_drift_oneway(&drift2, &g1, &sv, sys, &curve,
                                       d->square, f + 1e-3, h, 30.0) == 0,
                "%s: no motion with f moved", k->name);
    printf("t-known: %s: (1) from the orbit of a member, started both ways,"
           " keeps it to %.1e over [0, 30] (with f + 1e-3: %.1e)\n",
           k->name, drift, drift2);
    TEST_ASSERT(drift <= 1e-8 && drift2 > 1e-6, "%s: drift %g, moved %g",
                k->name, drift, drift2);
    _fmpq_vec_clear(gq, ORB_ORBIT_NCOEFFS(d));
    free(gc);
    vfy_system_clear(sys);
    orb_model_clear(m2);
}

/* The numerical confirmation of a member vals of k on the system of d. */
static void confirm(const orb_known_t k, const orb_derived_t d,
                    const orb_model_t m, const fmpq * vals, int fixed)
{
    orb_model_t m2;
    orb_err_t err;
    vfy_system_t sys;
    double c, f, h, drift, g1;
    orb_model_init(m2);
    orb_model_set_point(m2, m, d, vals);
    vfy_system_init(sys);
    TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s", err->msg);
    {
        /* c = g at the point (the orbit is a circle here) */
        slong n = d->sys->nvars, i;
        fmpq * pt = _fmpq_vec_init(n + 2);
        fmpq ** ptr = malloc(sizeof(fmpq *) * (n + 2));
        fmpq_t g;
        fmpq_init(g);
        for (i = 0; i < n + 2; i++)
        {
            if (i < n)
                fmpq_set(pt + i, vals + i);
            ptr[i] = pt + i;
        }
        TEST_ASSERT(d->g_deg == 0, "%s: not a circle", k->name);
        fmpq_mpoly_evaluate_all_fmpq(g, d->g, ptr, d->full_ctx);
        c = fmpq_get_d(g);
        fmpq_clear(g);
        free(ptr);
        _fmpq_vec_clear(pt, n + 2);
    }
    f = fmpq_get_d(m2->value + ORB_P_F);
    h = fmpq_get_d(m2->value + ORB_P_H);
    if (fixed)
    {
        /* omega = mu gamma at a point of the circle, mu from f */
        double y[6], I[3], kk[3], D = 0, kg = 0, in[3], s = sqrt(1 - c * c);
        int i;
        y[0] = s * cos(0.7); y[1] = s * sin(0.7); y[2] = c;
        for (i = 0; i < 3; i++)
        {
            I[i] = fmpq_get_d(m2->value + ORB_P_A + i);
            kk[i] = fmpq_get_d(m2->value + ORB_P_K1 + i);
            D += I[i] * y[i] * y[i];
            kg += kk[i] * y[i];
        }
        for (i = 0; i < 3; i++)
            y[3 + i] = (f - kg) / D * y[i];
        vfy_integrals_d(in, sys, y);
        TEST_ASSERT(fabs(in[0] - h) <= 1e-12 * fmax(1, fabs(h)),
                    "%s: energy %.17g of the rotation, h = %.17g", k->name,
                    in[0], h);
        drift = fixed_drift(sys, y);
        printf("t-known: %s: omega = mu gamma stays fixed over [0, 20]:"
               " max |y(t) - y(0)| = %.1e\n", k->name, drift);
        TEST_ASSERT(drift <= 1e-9, "%s: the permanent rotation moves (%g)",
                    k->name, drift);
        for (i = 3; i < 6; i++)
            y[i] *= 1.001;
        drift = fixed_drift(sys, y);
        TEST_ASSERT(drift > 1e-6, "%s: mu moved by 0.1%%, still fixed (%g)",
                    k->name, drift);
    }
    else
    {
        /* from the point of largest gamma1dot^2, both directions */
        TEST_ASSERT(vfy_circle_drift(&drift, &g1, sys, c, f, h, 30.0) == 0,
                    "%s: no real motion at c = %g, f = %g, h = %g", k->name,
                    c, f, h);
        drift = circle_drift(sys, c, g1, f, h);
        printf("t-known: %s: (1) integrated over [0, 30] from gamma1 = %.3f"
               " keeps |gamma3 - c| <= %.1e\n", k->name, g1, drift);
        TEST_ASSERT(drift <= 1e-8, "%s: drift %g", k->name, drift);
        drift = circle_drift(sys, c, g1, f + 1e-3, h);
        TEST_ASSERT(drift > 1e-6, "%s: f + 1e-3 does not drift (%g)",
                    k->name, drift);
    }
    vfy_system_clear(sys);
    orb_model_clear(m2);
}

/* Returns 1 if W = 2D(U + h) vanishes identically on the circle at the
   point vals (exact): gamma1dot = 0, the member is a fixed point. */
static int w_zero(const orb_derived_t d, const fmpq * vals)
{
    slong n = d->sys->nvars, i;
    fmpq * pt = _fmpq_vec_init(n + 2);
    fmpq ** ptr = malloc(sizeof(fmpq *) * (n + 2));
    fmpq_mpoly_t p0, p1;
    fmpq_t x;
    int z = 1, j;
    fmpq_init(x);
    fmpq_mpoly_init(p0, d->full_ctx);
    fmpq_mpoly_init(p1, d->full_ctx);
    orb_reduce_orbit(p0, p1, d->W, d->g, d->full_ctx);
    for (i = 0; i < n + 2; i++)
    {
        if (i < n)
            fmpq_set(pt + i, vals + i);
        ptr[i] = pt + i;
    }
    for (j = 1; j <= 3 && z; j++)      /* three values of gamma1 */
    {
        fmpq_set_si(pt + n, j, 7);
        fmpq_mpoly_evaluate_all_fmpq(x, p0, ptr, d->full_ctx);
        z = fmpq_is_zero(x);
        fmpq_mpoly_evaluate_all_fmpq(x, p1, ptr, d->full_ctx);
        z = z && fmpq_is_zero(x);
    }
    fmpq_mpoly_clear(p0, d->full_ctx);
    fmpq_mpoly_clear(p1, d->full_ctx);
    fmpq_clear(x);
    free(ptr);
    _fmpq_vec_clear(pt, n + 2);
    return z;
}

static const char * const class_name[] =
{
    "genuine", "equilibria", "non-physical", "no real motion", "drifts",
    "not sampled", "no arc"
};

/* Runs the golden test of one file; returns 1 if it ran, 0 if skipped. */
static int golden(const char * path, orb_rand_t rs)
{
    orb_known_t k;
    orb_model_t m;
    orb_ansatz_t a;
    orb_err_t err;
    orb_derived_t d;
    orb_solve_result_t res;
    orb_known_match_t mr;
    const orb_polysys_struct * S;
    slong i, found = -1, nmatch = 0;
    int fixed = 0;
    fmpq * vals;

    orb_known_init(k);
    TEST_ASSERT(orb_known_read(k, path, err) == 0, "%s", err->msg);
    if (k->needs)
    {
        printf("t-known: %s: not run: needs %s\n", k->name, k->needs);
        orb_known_clear(k);
        return 0;
    }
    orb_model_init(m);
    orb_ansatz_init(a);
    TEST_ASSERT(orb_known_model(m, a, k, NULL, err) == 0, "%s: %s", path,
                err->msg);
    TEST_ASSERT(orb_derive(d, m, a, k->circulating ? ORB_DERIVE_CIRCULATING
                           : 0, err) == 0, "%s: %s", path, err->msg);
    S = k->circulating ? d->circ : d->sys;
    orb_solve_result_init(res, S);
    TEST_ASSERT(orb_solve(res, S, NULL) == ORB_SOLVE_COMPLETE,
                "%s: solve incomplete", path);
    orb_known_match_init(mr);
    TEST_ASSERT(orb_known_match(mr, k, d, m, a, S, res, rs, err) == 0, "%s",
                err->msg);
    TEST_ASSERT(mr->parametrised || k->nparam == 0, "%s: the known"
                " solution %s does not"
                " solve the %s coefficient system exactly: %s", path,
                k->name, k->circulating ? "circulating" : "generic",
                mr->why);
    for (i = 0; i < res->len; i++)
    {
        if (mr->kind[i] == ORB_MATCH_NONE)
            continue;
        nmatch++;
        printf("t-known: %s: branch %s (dimension %ld): %s (family"
               " dimension %ld%s)\n", k->name, res->b[i].id,
               (long) orb_branch_dim(res->b + i),
               orb_known_match_word(mr->kind[i]), (long) mr->dim,
               k->circulating && S->nvars > d->sys->nvars
               ? (mr->sign > 0 ? ", S = +sqrt" : ", S = -sqrt") : "");
        if (found < 0 || mr->kind[i] == ORB_MATCH_EQUAL)
            found = i;
    }
    TEST_ASSERT(found >= 0, "%s: the tool does not find the known solution"
                " %s: no branch of the %s system (%ld branches) contains"
                " it", path, k->name, k->circulating ? "circulating"
                : "generic", (long) res->len);
    TEST_ASSERT(k->expect == ORB_MATCH_NONE || (nmatch == 1
                && mr->kind[found] == k->expect), "%s: expected exactly one"
                " branch '%s', found %ld matching branches, the best '%s'",
                path, orb_known_match_word(k->expect), (long) nmatch,
                orb_known_match_word(mr->kind[found]));
    vals = _fmpq_vec_init(d->sys->nvars);
    if (!k->circulating)
    {
        orb_class_t cl;
        orb_class_init(cl, d->sys->nvars);
        orb_classify(cl, res->b + found, d, m, 40, rs);
        printf("t-known: %s: that branch is classified %s\n", k->name,
               class_name[cl->kind]);
        fixed = (cl->kind == ORB_CLASS_EQUILIBRIA);
        /* no parametrisation: the classification's point of the branch */
        TEST_ASSERT(mr->parametrised || cl->kind == ORB_CLASS_GENUINE,
                    "%s: the matching branch is %s, no motion to confirm",
                    k->name, class_name[cl->kind]);
        for (i = 0; i < d->sys->nvars && !mr->parametrised; i++)
            fmpq_set(vals + i, cl->point + i);
        orb_class_clear(cl);
    }
    if (mr->parametrised)
        TEST_ASSERT(orb_known_point(vals, k, d, m, a, S, rs, err) == 0, "%s",
                    err->msg);
    if (d->g_deg == 0)
    {
        fixed |= w_zero(d, vals);
        confirm(k, d, m, vals, fixed);
    }
    else if (k->circulating)
        confirm_oneway(k, d, m, vals);
    else
    {
        /* not a circle: the classification's integration of (1) on the
           orbit, at a sample point of the matching branch */
        orb_class_t cl;
        orb_class_init(cl, d->sys->nvars);
        orb_classify(cl, res->b + found, d, m, 40, rs);
        printf("t-known: %s: %s\n", k->name, cl->reason);
        TEST_ASSERT(cl->kind == ORB_CLASS_GENUINE, "%s: the branch is %s",
                    k->name, class_name[cl->kind]);
        orb_class_clear(cl);
    }
    _fmpq_vec_clear(vals, d->sys->nvars);
    orb_known_match_clear(mr);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);
    orb_known_clear(k);
    return 1;
}

/* A malformed file must be refused with want in the message. */
static void refused(const char * text, const char * want)
{
    const char * path = "/tmp/t-known-bad.txt";
    FILE * fp = fopen(path, "w");
    orb_known_t k;
    orb_err_t err;
    TEST_ASSERT(fp != NULL, "cannot write %s", path);
    fputs(text, fp);
    fclose(fp);
    orb_known_init(k);
    TEST_ASSERT(orb_known_read(k, path, err) == 1, "accepted: %s", text);
    TEST_ASSERT(strstr(err->msg, want) != NULL, "message '%s' lacks '%s'",
                err->msg, want);
    orb_known_clear(k);
    remove(path);
}

/* U + h = 0 on the whole circle (the "equilibria" class) is weaker than
   Staude's condition: for A = B = 1, C = 17/10, k = 0, c = 1/2, f = 1 and
   h with U + h = 0 on the circle, omega = mu gamma is a permanent
   rotation only for s3 = mu^2 (C - A) c; with s3 = 1 it moves. */
static void equilibria_vs_staude(void)
{
    double C = 1.7, c = 0.5, f = 1.0, D = 1 - c * c + C * c * c, mu = f / D,
           s3[2], y[6], drift[2];
    int i, j;
    s3[0] = mu * mu * (C - 1) * c;
    s3[1] = 1.0;
    for (j = 0; j < 2; j++)
    {
        orb_model_t m;
        orb_err_t err;
        vfy_system_t sys;
        char set[256];
        double in[3], h = s3[j] * c + f * f / (2 * D);
        orb_model_init(m);
        TEST_ASSERT(orb_model_read_file(m, "data/models/heavy-gyrostat"
                    ".model", err) == 0, "%s", err->msg);
        snprintf(set, sizeof(set), "A=1,B=1,C=17/10,s1=0,s2=0,k1=0,k2=0,"
                 "k3=0,s3=%.17g", s3[j]);
        TEST_ASSERT(orb_model_set_list(m, set, err) == 0, "%s", err->msg);
        vfy_system_init(sys);
        TEST_ASSERT(orb_model_get_system(sys, m, err) == 0, "%s", err->msg);
        y[0] = sqrt(1 - c * c); y[1] = 0; y[2] = c;
        for (i = 0; i < 3; i++)
            y[3 + i] = mu * y[i];
        vfy_integrals_d(in, sys, y);
        TEST_ASSERT(fabs(in[0] - h) < 1e-12 && fabs(in[2] - f) < 1e-12,
                    "h, f of the state");
        drift[j] = fixed_drift(sys, y);
        vfy_system_clear(sys);
        orb_model_clear(m);
    }
    printf("t-known: U + h = 0 on gamma3 = 1/2: with Staude's s3 = %.4f the"
           " state stays (%.1e); with s3 = 1 it moves (%.1e)\n", s3[0],
           drift[0], drift[1]);
    TEST_ASSERT(drift[0] <= 1e-9 && drift[1] > 1e-3, "equilibria check");
}

#define HEAD "name = x\nsource = y\nmodel = m\nansatz = gamma3 = c\n"

int main(void)
{
    DIR * dir = opendir("data/known");
    struct dirent * e;
    orb_rand_t rs;
    int ran = 0, seen = 0;
    setvbuf(stdout, NULL, _IOLBF, 0);
    orb_rand_init(rs, test_seed("t-known"));
    TEST_ASSERT(dir != NULL, "data/known: cannot open (run from the root)");
    while ((e = readdir(dir)) != NULL)
    {
        char path[512];
        size_t n = strlen(e->d_name);
        if (n < 5 || strcmp(e->d_name + n - 4, ".txt") != 0)
            continue;
        snprintf(path, sizeof(path), "data/known/%s", e->d_name);
        seen++;
        ran += golden(path, rs);
    }
    closedir(dir);
    equilibria_vs_staude();
    TEST_ASSERT(ran >= 3, "only %d of %d known solutions ran", ran, seen);
    refused(HEAD "case = generic\nrelation = s3 = 1 +\n",
            "t-known-bad.txt:6:");
    refused(HEAD "case = generic\nrelation = s9 = 1\n",
            "t-known-bad.txt:6:12: relation: 's9' is not a parameter");
    refused(HEAD "case = generic\nrelation = s3 = mu\n", "unknown name 'mu'");
    refused(HEAD "case = sideways\nrelation = s3 = 1\n",
            "t-known-bad.txt:5:8: case must be");
    refused(HEAD "case = generic\ncolour = red\n",
            "t-known-bad.txt:6:1: unknown key 'colour'");
    refused(HEAD "name = z\ncase = generic\n", "t-known-bad.txt:5:8: key"
            " 'name' given twice");
    refused(HEAD "case = generic\nrelation s3\n",
            "t-known-bad.txt:6:1: expected 'key = value'");
    refused(HEAD "case = generic\nparam = A\n", "t-known-bad.txt:6:9:"
            " param 'A' must be a new name");
    refused(HEAD "case = generic\nset = A=1/0\n", "zero denominator");
    refused("name = x\nmodel = m\nansatz = gamma3 = c\ncase = generic\n"
            "relation = s3 = 1\n", "required key 'source' missing");
    refused(HEAD "case = generic\n", "no relation given");
    refused(HEAD "case = generic\nexpect = maybe\nrelation = s3 = 1\n",
            "t-known-bad.txt:6:10: expect must be");
    printf("t-known: %d of %d known solutions recovered; all checks"
           " pass\n", ran, seen);
    return 0;
}
