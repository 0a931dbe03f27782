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
    reader's refusals of malformed files, with file, line and column; the
    relabelling of a file with a frame; and that the frame of
    bobylev-steklov-e3.txt is what makes it match (without it, or with a
    wrong one, nothing matches).
*/
#include <math.h>
#include <string.h>
#include <dirent.h>
#include <unistd.h>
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

/* The stated specialisation of a known file, solved and compared. */
typedef struct
{
    orb_model_t m;
    orb_ansatz_t a;
    orb_derived_t d;
    orb_solve_result_t res;
    orb_known_match_t mr;
    const orb_polysys_struct * S;
}
run_struct;

/* Derives and solves the system of k (asserted) and compares k with its
   branches into R->mr; returns orb_known_match's status (err).  Free R
   with run_clear either way. */
static int run_match(run_struct * R, const orb_known_t k, orb_rand_t rs,
                     orb_err_t err)
{
    orb_model_init(R->m);
    orb_ansatz_init(R->a);
    TEST_ASSERT(orb_known_model(R->m, R->a, k, NULL, err) == 0, "%s: %s",
                k->path, err->msg);
    TEST_ASSERT(orb_derive(R->d, R->m, R->a, k->circulating
                           ? ORB_DERIVE_CIRCULATING : 0, err) == 0, "%s: %s",
                k->path, err->msg);
    R->S = k->circulating ? R->d->circ : R->d->sys;
    orb_solve_result_init(R->res, R->S);
    TEST_ASSERT(orb_solve(R->res, R->S, NULL) == ORB_SOLVE_COMPLETE,
                "%s: solve incomplete", k->path);
    orb_known_match_init(R->mr);
    return orb_known_match(R->mr, k, R->d, R->m, R->a, R->S, R->res, rs,
                           err);
}

static void run_clear(run_struct * R)
{
    orb_known_match_clear(R->mr);
    orb_solve_result_clear(R->res);
    orb_derived_clear(R->d);
    orb_ansatz_clear(R->a);
    orb_model_clear(R->m);
}

/* Asserts what the golden test of k expects of the comparison R (one
   branch of the expected kind), writes that branch's id to id (17 bytes)
   and confirms a member by (1). */
static void confirm_match(char * id, const orb_known_t k, run_struct * R,
                          orb_rand_t rs)
{
    const char * path = k->path;
    orb_model_struct * m = R->m;
    orb_ansatz_struct * a = R->a;
    orb_derived_struct * d = R->d;
    orb_solve_result_struct * res = R->res;
    orb_known_match_struct * mr = R->mr;
    const orb_polysys_struct * S = R->S;
    orb_err_t err;
    slong i, found = -1, nmatch = 0;
    int fixed = 0;
    fmpq * vals;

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
    strcpy(id, res->b[found].id);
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
}

/* Writes to dst the file src with its line starting with key1 replaced by
   line1 (dropped when line1 is NULL), and likewise key2, line2. */
static void variant(const char * dst, const char * src, const char * key1,
                    const char * line1, const char * key2,
                    const char * line2)
{
    FILE * in = fopen(src, "r"), * out = fopen(dst, "w");
    char buf[4096];
    TEST_ASSERT(in != NULL && out != NULL, "%s, %s: cannot open", src, dst);
    while (fgets(buf, sizeof(buf), in))
    {
        const char * key[2] = { key1, key2 }, * line[2] = { line1, line2 };
        int j, hit = 0;
        for (j = 0; j < 2 && !hit; j++)
            if (key[j] && strncmp(buf, key[j], strlen(key[j])) == 0)
            {
                hit = 1;
                if (line[j])
                    fprintf(out, "%s\n", line[j]);
            }
        if (!hit)
            fputs(buf, out);
    }
    fclose(in);
    fclose(out);
}

/* Returns the number of branches of R the known file path matches, its
   relations read with the given values of m (R->m or a variant of it),
   or -1 if the comparison refuses it (why written). */
static slong matches_in(const run_struct * R, const orb_model_t m,
                        const char * path, orb_rand_t rs, char * why,
                        size_t n)
{
    orb_known_t k;
    orb_known_match_t mr;
    orb_err_t err;
    slong i, hits = 0;
    orb_known_init(k);
    orb_known_match_init(mr);
    TEST_ASSERT(orb_known_read(k, path, err) == 0, "%s", err->msg);
    if (orb_known_match(mr, k, R->d, m, R->a, R->S, R->res, rs, err))
    {
        snprintf(why, n, "%s", err->msg);
        hits = -1;
    }
    for (i = 0; hits >= 0 && i < R->res->len; i++)
        hits += mr->kind[i] != ORB_MATCH_NONE;
    if (hits == 0)
        snprintf(why, n, "%s", mr->parametrised ? "solves the system, in"
                 " no branch" : mr->why);
    orb_known_match_clear(mr);
    orb_known_clear(k);
    return hits;
}

/* Reads path into k and solves its system into R (asserted). */
static void run_file(run_struct * R, orb_known_t k, const char * path,
                     orb_rand_t rs)
{
    orb_err_t err;
    orb_known_init(k);
    TEST_ASSERT(orb_known_read(k, path, err) == 0, "%s", err->msg);
    run_match(R, k, rs, err);
}

/* Asserts that the known file path matches no branch of R. */
static void no_match(const run_struct * R, const char * path,
                     const char * what, orb_rand_t rs)
{
    char why[1024];
    slong h = matches_in(R, R->m, path, rs, why, sizeof(why));
    printf("t-known: bobylev-steklov-e3 with %s: no match (%s)\n", what,
           why);
    TEST_ASSERT(h <= 0, "bobylev-steklov-e3 with %s matches %ld branches",
                what, (long) h);
}

/* The frame of bobylev-steklov-e3.txt is what makes it match: without it,
   with the identity, with the sign of the centre of mass's axis turned
   (proper) or with the mirror frame (improper) it does not; the mirror
   frame with a1 restated for it matches; a model whose l is not a vector
   is refused.  Without a frame C = 2*A is read in the tool's axes: the
   set gives that body (A = 1/2), so that the comparison runs instead of
   being refused for a contradiction; the other variants are compared
   with R0, the system of the file src itself. */
static void frame_matters(const char * src, const run_struct * R0,
                          orb_rand_t rs)
{
    static const char * const set = "set = A=1/2,B=3/2,C=1";
    char path[128], why[1024];
    orb_known_t k;
    orb_model_t skew;
    run_struct R;
    slong h;
    snprintf(path, sizeof(path), "/tmp/t-known-frame-%ld.txt",
             (long) getpid());
    variant(path, src, "frame", NULL, "set", set);
    run_file(&R, k, path, rs);
    no_match(&R, path, "no frame", rs);
    variant(path, src, "frame", "frame = e1, e2, e3", "set", set);
    no_match(&R, path, "frame = e1, e2, e3", rs);
    run_clear(&R);
    orb_known_clear(k);
    variant(path, src, "frame", "frame = e3, -e2, e1", NULL, NULL);
    no_match(R0, path, "frame = e3, -e2, e1", rs);
    variant(path, src, "frame", "frame = e3, e2, e1", NULL, NULL);
    no_match(R0, path, "frame = e3, e2, e1", rs);
    variant(path, src, "frame", "frame = e3, e2, e1", "relation   = a1",
            "relation = a1 = -2*A*w3^2/s3");
    h = matches_in(R0, R0->m, path, rs, why, sizeof(why));
    TEST_ASSERT(h == 1, "bobylev-steklov-e3 in the mirror frame e3, e2, e1"
                " with a1 = -2 A w3^2/s3: %ld matches (%s)", (long) h, why);
    printf("t-known: bobylev-steklov-e3 mirrored (frame = e3, e2, e1, a1 ="
           " -2 A w3^2/s3): matches one branch\n");
    /* the heavy gyrostat with l3 = k1: not a component of l */
    orb_model_init(skew);
    orb_model_set_copy(skew, R0->m);
    free(skew->l[2]);
    skew->l[2] = strdup("k1");
    h = matches_in(R0, skew, src, rs, why, sizeof(why));
    TEST_ASSERT(h == -1 && strstr(why, "does not follow"),
                "a frame on a model with l3 = k1: %ld, %s", (long) h, why);
    printf("t-known: a frame on a model that is not the same in both axes:"
           " refused (%s)\n", why);
    orb_model_clear(skew);
    remove(path);
}

/* Runs the golden test of one file, the id of its branch written to id
   (17 bytes, "" if skipped); returns 1 if it ran, 0 if skipped. */
static int golden(char * id, const char * path, orb_rand_t rs)
{
    orb_known_t k;
    orb_err_t err;
    run_struct R;

    id[0] = '\0';
    orb_known_init(k);
    TEST_ASSERT(orb_known_read(k, path, err) == 0, "%s", err->msg);
    if (k->needs)
    {
        printf("t-known: %s: not run: needs %s\n", k->name, k->needs);
        orb_known_clear(k);
        return 0;
    }
    TEST_ASSERT(run_match(&R, k, rs, err) == 0, "%s", err->msg);
    confirm_match(id, k, &R, rs);
    if (strcmp(k->name, "bobylev-steklov-e3") == 0)
    {
        orb_rand_t r2;          /* the files after it draw as before */
        r2->state = rs->state;
        frame_matters(path, &R, r2);
    }
    run_clear(&R);
    orb_known_clear(k);
    return 1;
}

/* A malformed file must be refused with want in the message. */
static void refused(const char * text, const char * want)
{
    char path[128];
    FILE * fp;
    snprintf(path, sizeof(path), "/tmp/%ld-t-known-bad.txt",
             (long) getpid());
    fp = fopen(path, "w");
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

/* The reader relabels every relation of a file with a frame: names on
   both sides, the sign of a left side moved to the right, and the laws of
   doc/known.md for det = -1 (e2, -e3, e1: A' = B, s1' = s2, s2' = -s3,
   k2' = k3, K12' = K23, J13' = J12, f' = -f). */
static void frame_read(void)
{
    static const char * const want[5][2] =
    {
        { "s2", "k3 + 1" }, { "K23", "-J12*f" }, { "B", "C*h" },
        { "s3", "-B" }, { "c", "s1" }
    };
    char path[128];
    orb_known_t k;
    orb_err_t err;
    slong i;
    FILE * fp;
    snprintf(path, sizeof(path), "/tmp/t-known-frame-read-%ld.txt",
             (long) getpid());
    fp = fopen(path, "w");
    TEST_ASSERT(fp != NULL, "cannot write %s", path);
    fputs(HEAD "case = generic\nrelation = s1 = k2 + 1\nrelation = K12 ="
          " J13*f\nrelation = A = B*h\nrelation = s2 = A\nrelation = c ="
          " s3\nframe = e2, -e3, e1\n", fp);
    fclose(fp);
    orb_known_init(k);
    TEST_ASSERT(orb_known_read(k, path, err) == 0, "%s", err->msg);
    TEST_ASSERT(k->nrel == 5 && k->frame->det == -1, "frame_read");
    for (i = 0; i < 5; i++)
    {
        sym_expr a = NULL, b = NULL, d = NULL;
        int z = 0;
        TEST_ASSERT(sym_parse(&a, k->rel_rhs[i]) == SYM_OK
                    && sym_parse(&b, want[i][1]) == SYM_OK
                    && sym_sub(&d, a, b) == SYM_OK
                    && sym_is_zero(&z, d) == SYM_OK, "parse");
        TEST_ASSERT(strcmp(k->rel_lhs[i], want[i][0]) == 0 && z, "relation"
                    " %ld relabelled as %s = %s, expected %s = %s", (long) i,
                    k->rel_lhs[i], k->rel_rhs[i], want[i][0], want[i][1]);
        sym_free(a); sym_free(b); sym_free(d);
    }
    orb_known_clear(k);
    remove(path);
    printf("t-known: a frame with det = -1 relabels both sides of every"
           " relation as doc/known.md says\n");
}

int main(void)
{
    DIR * dir = opendir("data/known");
    struct dirent * e;
    orb_rand_t rs;
    int ran = 0, seen = 0;
    char id[17], bs[17] = "", bs3[17] = "";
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
        ran += golden(id, path, rs);
        if (strcmp(e->d_name, "bobylev-steklov.txt") == 0)
            strcpy(bs, id);
        if (strcmp(e->d_name, "bobylev-steklov-e3.txt") == 0)
            strcpy(bs3, id);
    }
    closedir(dir);
    TEST_ASSERT(bs[0] && strcmp(bs, bs3) == 0, "bobylev-steklov matches"
                " branch '%s', bobylev-steklov-e3 (relabelled) '%s'", bs, bs3);
    printf("t-known: bobylev-steklov and bobylev-steklov-e3 (stated in other"
           " axes) match the same branch %s\n", bs);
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
    refused(HEAD "case = generic\nframe = e1, e2\nrelation = s3 = 1\n",
            "t-known-bad.txt:6:15: frame: 2 axes given, three needed");
    refused(HEAD "case = generic\nframe = e1, -e1, e3\nrelation = s3 = 1\n",
            "t-known-bad.txt:6:13: frame: axis e1 given twice");
    refused(HEAD "case = generic\nframe = e1, x2, e3\nrelation = s3 = 1\n",
            "t-known-bad.txt:6:13: frame: 'x2' is not an axis");
    refused(HEAD "case = generic\nframe = e1 e2 e3 e1\nrelation = s3 = 1\n",
            "t-known-bad.txt:6:18: frame: more than three axes");
    refused(HEAD "case = generic\nframe = e2, e1, e3\nframe = e1, e2, e3\n"
            "relation = s3 = 1\n", "t-known-bad.txt:7:9: key 'frame' given"
            " twice");
    frame_read();
    printf("t-known: %d of %d known solutions recovered; all checks"
           " pass\n", ran, seen);
    return 0;
}
