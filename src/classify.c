/* classify.c: sample points of branches and their physical meaning. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "classify.h"
#include "certify.h"

void orb_class_init(orb_class_t cl, slong nvars)
{
    cl->kind = ORB_CLASS_UNSAMPLED;
    cl->reason[0] = '\0';
    cl->samples = 0;
    cl->drift = 0.0;
    cl->g1 = 0.0;
    cl->near = 0;
    cl->nvars = nvars;
    cl->point = _fmpq_vec_init(nvars > 0 ? nvars : 1);
}

void orb_class_clear(orb_class_t cl)
{
    _fmpq_vec_clear(cl->point, cl->nvars > 0 ? cl->nvars : 1);
}

/* Evaluates p at vals; returns 0 if fine. */
static int eval_point(fmpq_t x, const fmpq_mpoly_t p, const fmpq * vals,
                      const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, i;
    fmpq ** ptr = malloc(sizeof(fmpq *) * n);
    int ok;
    for (i = 0; i < n; i++)
        ptr[i] = (fmpq *) vals + i;
    ok = fmpq_mpoly_evaluate_all_fmpq(x, p, ptr, ctx);
    free(ptr);
    return !ok;
}

void orb_branch_draw_free(fmpq * vals, const int * fixed,
                          const orb_branch_t b, const char * const * names,
                          orb_rand_t r)
{
    slong n = b->nvars, i;
    fmpq_t y;
    fmpq_init(y);
    for (i = 0; i < n; i++)
    {
        if (orb_branch_is_dependent(b, i) || (fixed && fixed[i]))
            continue;
        if (strcmp(names[i], "A") == 0 || strcmp(names[i], "B") == 0
            || strcmp(names[i], "C") == 0)
            orb_rand_fmpq(vals + i, r, 1, 2, 64, 1), fmpq_div_2exp(vals + i,
                          vals + i, orb_rand_u64(r) % 2);
        else if (strcmp(names[i], "c") == 0)
        {
            orb_rand_fmpq(vals + i, r, -1, 1, 50, 1);
            fmpq_set_si(y, 9, 10);
            fmpq_mul(vals + i, vals + i, y);
        }
        else
            orb_rand_fmpq(vals + i, r, -1, 1, 64, 1);
    }
    fmpq_clear(y);
}

int orb_branch_point_finish(fmpq * vals, const orb_branch_t b,
                            const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    fmpq_t x, y;
    int bad = 0;
    fmpq_init(x);
    fmpq_init(y);
    for (i = 0; i < b->nz->len && !bad; i++)
        if (eval_point(x, b->nz->p + i, vals, ctx) || fmpq_is_zero(x))
            bad = 1;
    for (i = 0; i < b->nrel && !bad; i++)
    {
        if (eval_point(y, b->rel_den->p + i, vals, ctx) || fmpq_is_zero(y))
            bad = 1;
        else if (eval_point(x, b->rel_num->p + i, vals, ctx))
            bad = 1;
        else
            fmpq_div(vals + b->rel_var[i], x, y);
    }
    fmpq_clear(x);
    fmpq_clear(y);
    return bad;
}

int orb_branch_point(fmpq * vals, const int * fixed, const orb_branch_t b,
                     const char * const * names, const fmpq_mpoly_ctx_t ctx,
                     orb_rand_t r)
{
    if (b->tri->len > 0)
        return 2;
    orb_branch_draw_free(vals, fixed, b, names, r);
    return orb_branch_point_finish(vals, b, ctx);
}

int orb_model_set_point(orb_model_t m2, const orb_model_t m,
                        const orb_derived_t d, const fmpq * vals)
{
    slong i;
    orb_model_set_copy(m2, m);
    for (i = 0; i < d->sys->nvars; i++)
    {
        slong k = orb_model_param_find(m, d->sys->names[i]);
        char * s;
        orb_err_t err;
        if (k < 0)
            continue;           /* an ansatz constant */
        s = fmpq_get_str(NULL, 10, vals + i);
        orb_model_set(m2, d->sys->names[i], s, err);
        flint_free(s);
    }
    return 0;
}

/* Returns 1 if every coefficient of p (in full_ctx), reduced on the
   orbit, vanishes on b: p is identically zero on the orbit there. */
static int zero_on_orbit(const fmpq_mpoly_t p, const orb_branch_t b,
                         const orb_polysys_t Sb, const orb_derived_t d)
{
    static const char * const part[4] = { "even part", "gamma2 part",
                                          "gamma3 part",
                                          "gamma2 gamma3 part" };
    orb_polysys_t S;
    fmpq_mpoly_struct q[4];
    slong nu = d->sys->nvars, k, n;
    int z;

    orb_polysys_init(S, nu, (const char * const *) d->sys->names);
    for (k = 0; k < 4; k++)
        fmpq_mpoly_init(q + k, d->full_ctx);
    n = orb_derived_reduce(q, p, d);
    for (k = 0; k < n; k++)
        orb_polysys_add_coeffs(S, q + k, d->full_ctx, -1, part[k]);
    if (Sb->nvars == nu)
        z = orb_branch_check(b, S->eqs, S->neqs, S->ctx);
    else
    {
        /* a branch of the S form: the unknowns of d->sys come first */
        slong * map = malloc(sizeof(slong) * (nu > 0 ? nu : 1));
        fmpq_mpoly_struct * e = malloc(sizeof(fmpq_mpoly_struct)
                                       * (S->neqs > 0 ? S->neqs : 1));
        for (k = 0; k < nu; k++)
            map[k] = k;
        for (k = 0; k < S->neqs; k++)
        {
            fmpq_mpoly_init(e + k, Sb->ctx);
            fmpq_mpoly_compose_fmpq_mpoly_gen(e + k, S->eqs + k, map,
                                              S->ctx, Sb->ctx);
        }
        z = orb_branch_check(b, e, S->neqs, Sb->ctx);
        for (k = 0; k < S->neqs; k++)
            fmpq_mpoly_clear(e + k, Sb->ctx);
        free(e);
        free(map);
    }
    orb_polysys_clear(S);
    for (k = 0; k < 4; k++)
        fmpq_mpoly_clear(q + k, d->full_ctx);
    return z;
}

int orb_orbit_coeffs_at(double * gc, fmpq * gq, orb_curve_struct * c,
                        const orb_derived_t d, const fmpq * vals)
{
    slong nu = orb_derived_nunknowns(d), g1 = nu, k, n = d->g_deg + 1,
          nall = fmpq_mpoly_ctx_nvars(d->full_ctx);  /* with gamma1, ... */
    fmpq * pt = _fmpq_vec_init(nall);
    fmpq_mpoly_t co;
    int bad = 0;
    for (k = 0; k < nu; k++)
        fmpq_set(pt + k, vals + k);
    fmpq_mpoly_init(co, d->full_ctx);
    for (k = 0; k < 2 * n && !bad; k++)
    {
        ulong e = k % n;
        fmpq_mpoly_get_coeff_vars_ui(co, k < n ? d->g : d->g_den, &g1, &e,
                                     1, d->full_ctx);
        bad = eval_point(gq + k, co, pt, d->full_ctx);
        gc[k] = fmpq_get_d(gq + k);
    }
    c->num = gc;
    c->dn = d->g_deg;
    c->den = orb_derived_rational(d) ? gc + n : NULL;
    c->dd = d->g_deg;
    fmpq_mpoly_clear(co, d->full_ctx);
    _fmpq_vec_clear(pt, nall);
    return bad;
}

/* Integrates (1) at vals along the orbit of d as orb_classify does (one
   way round for oneway): returns -2 if A, B, C are not all positive or the
   orbit is undefined there (or a circle with |c| >= 1), -1 if the model's
   system fails, else the status of the drift run (0: a motion, with
   *drift, *g1 and for oneway *sv set; 3: no arc).  gq, gc and curve are
   the caller's scratch (ORB_ORBIT_NCOEFFS(d) each). */
static int run_at(double * drift, double * g1, int * sv,
                  const orb_derived_t d, const orb_model_t m,
                  const fmpq * vals, fmpq * gq, double * gc,
                  orb_curve_struct * curve, int oneway)
{
    orb_model_t m2;
    vfy_system_t sys;
    orb_err_t err;
    double f, h;
    int st;
    orb_model_init(m2);
    orb_model_set_point(m2, m, d, vals);
    if (fmpq_sgn(m2->value + ORB_P_A) <= 0
        || fmpq_sgn(m2->value + ORB_P_B) <= 0
        || fmpq_sgn(m2->value + ORB_P_C) <= 0
        || orb_orbit_coeffs_at(gc, gq, curve, d, vals)
        || (d->g_deg == 0 && (fmpq_cmp_si(gq, 1) >= 0
                              || fmpq_cmp_si(gq, -1) <= 0)))
    {
        orb_model_clear(m2);
        return -2;
    }
    vfy_system_init(sys);
    st = orb_model_get_system(sys, m2, err);
    f = fmpq_get_d(m2->value + ORB_P_F);
    h = fmpq_get_d(m2->value + ORB_P_H);
    if (st == 0 && oneway)
        st = orb_orbit_drift_oneway(drift, g1, sv, sys, curve, d->square, f,
                                    h, 30.0);
    else if (st == 0 && d->square)
        st = orb_orbit_drift_sq(drift, g1, sys, curve, f, h, 30.0);
    else if (st == 0 && d->g_deg == 0)
        st = vfy_circle_drift(drift, g1, sys, gc[0], f, h, 30.0);
    else if (st == 0)
        st = orb_orbit_drift(drift, g1, sys, curve, f, h, 30.0);
    else
        st = -1;
    vfy_system_clear(sys);
    orb_model_clear(m2);
    return st;
}

int orb_branch_point_moves(const orb_derived_t d, const orb_model_t m,
                           const fmpq * vals, int oneway)
{
    fmpq * gq = _fmpq_vec_init(ORB_ORBIT_NCOEFFS(d));
    double * gc = malloc(sizeof(double) * ORB_ORBIT_NCOEFFS(d));
    orb_curve_struct curve;
    double drift = 1.0, g1;
    int sv = 1, st;
    st = run_at(&drift, &g1, &sv, d, m, vals, gq, gc, &curve, oneway);
    _fmpq_vec_clear(gq, ORB_ORBIT_NCOEFFS(d));
    free(gc);
    return st == 0 && drift <= 1e-8;
}

static void classify(orb_class_t cl, const orb_branch_t b,
                     const orb_polysys_t Sb, const orb_derived_t d,
                     const orb_model_t m, slong nsamples, orb_rand_t r,
                     int oneway)
{
    int sv = 1;
    orb_rand_t rt;
    slong nu = Sb->nvars, s, positive = 0, moving = 0, degenerate = 0;
    fmpq * vals = _fmpq_vec_init(nu > 0 ? nu : 1);
    fmpq * gq = _fmpq_vec_init(ORB_ORBIT_NCOEFFS(d));
    double * gc = malloc(sizeof(double) * ORB_ORBIT_NCOEFFS(d));
    orb_curve_struct curve;
    double worst = 0.0;
    slong noarc = 0;

    if (zero_on_orbit(d->W, b, Sb, d))
    {
        cl->kind = ORB_CLASS_EQUILIBRIA;
        snprintf(cl->reason, sizeof(cl->reason), "U + h vanishes"
                 " identically on the orbit (proven): gamma1dot = 0 there,"
                 " no motion runs along the %s; its points are equilibria"
                 " (permanent rotations) only where the whole gradient of U"
                 " vanishes too, which is not checked", d->g_deg == 0
                 ? "circle" : "orbit");
        _fmpq_vec_clear(vals, nu > 0 ? nu : 1);
        _fmpq_vec_clear(gq, ORB_ORBIT_NCOEFFS(d));
        free(gc);
        return;
    }
    {
        /* the exact verdicts: on the triangular relations, or on a fixed
           plane (for branches without them) */
        int k = b->tri->len > 0
                ? orb_classify_tri(cl->reason, sizeof(cl->reason), b, d)
                : orb_classify_plane(cl->reason, sizeof(cl->reason), b, d);
        if (k < 0 && b->tri->len == 0)
            k = orb_classify_curve(cl->reason, sizeof(cl->reason), b, d);
        if (k < 0 && b->tri->len > 0)
            k = orb_classify_tri_curve(cl->reason, sizeof(cl->reason), b,
                                       d);
        if (k < 0)
            k = orb_classify_tangent(cl->reason, sizeof(cl->reason), b, d);
        if (k >= 0)
        {
            cl->kind = k;
            _fmpq_vec_clear(vals, nu > 0 ? nu : 1);
            _fmpq_vec_clear(gq, ORB_ORBIT_NCOEFFS(d));
            free(gc);
            return;
        }
    }
    /* triangular branches draw from their own stream (seeded by the id),
       so that the samples of the other branches stay as they were */
    orb_rand_init(rt, (ulong) strtoull(b->id, NULL, 16));
    cl->kind = ORB_CLASS_NONPHYSICAL;
    for (s = 0; s < nsamples; s++)
    {
        double drift, g1;
        int st, near = 0;
        if (b->tri->len > 0)
        {
            st = orb_branch_point_near(vals, b,
                                       (const char * const *) Sb->names,
                                       Sb->ctx, rt);
            if (st == 1)
                continue;
            near = (st == 3);
            /* the real algebraic point the rounded roots stand for may
               lie where a nonzero condition vanishes exactly: not a
               point of the branch */
            if (near && Sb == d->sys
                && orb_cert_alg_degenerate(NULL, 0, vals, b, d, 0))
            {
                degenerate++;
                continue;
            }
        }
        else if (orb_branch_point(vals, NULL, b,
                                  (const char * const *) Sb->names,
                                  Sb->ctx, r))
            continue;
        cl->samples++;
        st = run_at(&drift, &g1, &sv, d, m, vals, gq, gc, &curve, oneway);
        if (st == -2)
            continue;
        positive++;
        noarc += (st == 3);
        if (st == 0)
        {
            moving++;
            worst = fmax(worst, drift);
            if (drift <= 1e-8)
            {
                cl->kind = ORB_CLASS_GENUINE;
                cl->near = near;
                cl->drift = drift;
                cl->g1 = g1;
                for (st = 0; st < nu; st++)
                    fmpq_set(cl->point + st, vals + st);
                break;
            }
        }
    }
    if (cl->kind == ORB_CLASS_GENUINE)
        snprintf(cl->reason, sizeof(cl->reason), "real motion at a sample"
                 " point%s: (1) integrated over t in [0, 30] keeps |gamma3%s -"
                 " %s| <= %.1e%s", cl->near ? " (a root of the triangular"
                 " relations rounded to a rational: within 2^-150 of the"
                 " branch, not on it)" : "", d->square ? "^2" : "",
                 orb_derived_is_circle(d) ? "c" : "g(gamma1)", cl->drift,
                 oneway ? (sv > 0 ? " (started with gamma1dot > 0; a motion"
                           " of the circulating case runs one way)"
                           : " (started with gamma1dot < 0; a motion of the"
                           " circulating case runs one way)")
                 : d->square ? " (from gamma3 = +-sqrt(g))" : "");
    else if (moving > 0)
    {
        cl->kind = ORB_CLASS_DRIFT;
        snprintf(cl->reason, sizeof(cl->reason), "real motions at %ld"
                 " sample points, but gamma3 drifts from c (up to %.1e)",
                 (long) moving, worst);
    }
    else if (positive > 0 && noarc == positive)
    {
        cl->kind = ORB_CLASS_NOARC;
        snprintf(cl->reason, sizeof(cl->reason), "the orbit gamma3 ="
                 " g(gamma1) has no arc on the sphere at %ld sample points"
                 " (empty, or a point: a permanent rotation at most):"
                 " evidence, not proof", (long) positive);
    }
    else if (positive > 0)
    {
        cl->kind = ORB_CLASS_NOMOTION;
        snprintf(cl->reason, sizeof(cl->reason), "no real motion at %ld"
                 " sample points with A, B, C > 0 (gamma1dot^2 <= 0 on the"
                 " whole %s): evidence, not proof", (long) positive,
                 d->g_deg == 0 ? "circle" : "orbit");
    }
    else if (cl->samples == 0 && degenerate > 0)
    {
        cl->kind = ORB_CLASS_UNSAMPLED;
        snprintf(cl->reason, sizeof(cl->reason), "triangular relations:"
                 " at each of the %ld real points found a nonzero condition"
                 " vanishes exactly (the real roots are points the branch"
                 " excludes), not sampled", (long) degenerate);
    }
    else if (cl->samples == 0 && b->tri->len > 0)
    {
        cl->kind = ORB_CLASS_UNSAMPLED;
        snprintf(cl->reason, sizeof(cl->reason), "triangular relations:"
                 " no real point at %ld random values of the free unknowns,"
                 " not sampled", (long) nsamples);
    }
    else
        snprintf(cl->reason, sizeof(cl->reason), "A, B, C not all positive"
                 " (or |c| >= 1) at each of %ld sample points: evidence,"
                 " not proof", (long) cl->samples);
    _fmpq_vec_clear(vals, nu > 0 ? nu : 1);
    _fmpq_vec_clear(gq, ORB_ORBIT_NCOEFFS(d));
    free(gc);
}

void orb_classify(orb_class_t cl, const orb_branch_t b,
                  const orb_derived_t d, const orb_model_t m,
                  slong nsamples, orb_rand_t r)
{
    classify(cl, b, d->sys, d, m, nsamples, r, 0);
}

void orb_classify_circ(orb_class_t cl, const orb_branch_t b,
                       const orb_derived_t d, const orb_model_t m,
                       slong nsamples, orb_rand_t r)
{
    classify(cl, b, d->circ, d, m, nsamples, r, 1);
}
