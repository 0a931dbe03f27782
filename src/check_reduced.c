/*
    check_reduced.c: the orbital equation (5) against true motions of (1).

    For random generic parameters and initial states, (1) is integrated by
    verify/ (which knows nothing of (5)); at sample points of the trajectory
    gamma3' = dgamma3/dgamma1 and gamma3'' are computed exactly from the
    state and the vector field (gamma3' = g3dot/g1dot, gamma3'' =
    (g3ddot g1dot - g3dot g1ddot)/g1dot^3), and the left side of (5) is
    evaluated.  A correct (5) leaves a residual at rounding level relative to
    its largest term.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "orbital.h"

/* Symbols at which the terms of (5) are evaluated. */
enum { V_G1, V_G2, V_G3, V_G3P, V_G3PP, V_SIGMA, V_F, V_H, NV };
static const char * const vname[NV] =
{
    ORB_GAMMA1, ORB_GAMMA2, ORB_GAMMA3, ORB_G3P, ORB_G3PP, ORB_SIGMA,
    "f", "h"
};

int orb_radical_sign(double gamma2, double gamma1dot)
{
    return ((gamma2 > 0) == (gamma1dot > 0)) ? 1 : -1;
}

/* Gives every parameter of (1) that --set left open a random value: A, B,
   C in [1, 2], the rest (the model's declared ones too) in [-1, 1] and
   nonzero. */
static void random_parameters(orb_model_t m, const orb_model_t base,
                              orb_rand_t r)
{
    slong i;
    char buf[64];
    orb_err_t err;
    for (i = 0; i < orb_model_nparams(base); i++)
    {
        fmpq_t x;
        char * s;
        if (base->known[i] || (i >= ORB_P_F && i < ORB_NPARAMS))
            continue;
        fmpq_init(x);
        if (i <= ORB_P_C)
            orb_rand_fmpq(x, r, 1, 2, 1024, 1);
        else
            orb_rand_fmpq(x, r, -1, 1, 1024, 1);
        s = fmpq_get_str(NULL, 10, x);
        snprintf(buf, sizeof(buf), "%s", s);
        flint_free(s);
        orb_model_set(m, orb_model_param_name(base, i), buf, err);
        fmpq_clear(x);
    }
}

/* Sets y0 to a random state: gamma a random unit vector (from a random
   rational direction), omega in [-1, 1]^3. */
static void random_direction(double g[3], double w[3], orb_rand_t r)
{
    double n;
    int i;
    do
    {
        for (i = 0; i < 3; i++)
            g[i] = 2.0 * (orb_rand_u64(r) >> 11) * 0x1p-53 - 1.0;
        n = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    }
    while (n < 0.25 || n > 1.0);
    for (i = 0; i < 3; i++)
    {
        g[i] /= n;
        w[i] = 2.0 * (orb_rand_u64(r) >> 11) * 0x1p-53 - 1.0;
    }
}

void orb_cr_opts_init(orb_cr_opts_t o)
{
    memset(o, 0, sizeof(*o));
    o->trials = 100;
    o->digits = 0;
    o->seed = 1;
    o->u_kind = ORB_U_ROUTH;
    o->tmax = 20.0;
    o->nsamples = 40;
}

/* One trial in double.  Sets res->max_rel (largest residual relative to
   the largest term over the points used), res->max_rel_flipped (the same
   with sigma reversed), res->points.  Returns 0, or
   1 with err set. */
static int trial_double(orb_cr_result_t res, const sym_prog terms,
                        const vfy_system_t sys, orb_rand_t r,
                        const orb_cr_opts_t o, orb_err_t err)
{
    double y0[6], in[3], * ts, * ys;
    vfy_stats_t stats;
    slong j;
    int bad = 0;

    random_direction(y0, y0 + 3, r);
    vfy_integrals_d(in, sys, y0);
    ts = malloc(sizeof(double) * o->nsamples);
    ys = malloc(sizeof(double) * 6 * o->nsamples);
    for (j = 0; j < o->nsamples; j++)
        ts[j] = o->tmax * (j + 1) / o->nsamples;
    if (vfy_ode_d(ys, sys, y0, ts, o->nsamples, 1e-14, stats))
        bad = orb_err_set(err, "the integrator of (1) failed");
    res->max_rel = 0.0;
    res->max_rel_flipped = 0.0;
    res->points = 0;
    res->energy_drift = stats->max_energy_drift;
    res->cyclic_drift = stats->max_cyclic_drift;
    for (j = 0; j < o->nsamples && !bad; j++)
    {
        double * y = ys + 6 * j, dy[6], ddy[6], pt[NV], val[ORB_NTERMS];
        double sum[2], big;
        double speed;
        int k, s;
        vfy_rhs_d(dy, sys, y);
        vfy_rhs2_d(ddy, sys, y);
        speed = sqrt(dy[0] * dy[0] + dy[1] * dy[1] + dy[2] * dy[2]);
        /* gamma3' is singular where gamma1 turns: keep points where
           gamma1 moves at a fair fraction of the speed */
        if (fabs(dy[0]) < 0.25 * speed || fabs(y[1]) < 1e-3)
            continue;
        pt[V_G1] = y[0];
        pt[V_G2] = y[1];
        pt[V_G3] = y[2];
        pt[V_G3P] = dy[2] / dy[0];
        pt[V_G3PP] = (ddy[2] * dy[0] - dy[2] * ddy[0])
                     / (dy[0] * dy[0] * dy[0]);
        pt[V_F] = in[2];
        pt[V_H] = in[0];
        for (s = 0; s < 2 && !bad; s++)
        {
            pt[V_SIGMA] = orb_radical_sign(y[1], dy[0]) * (s ? -1 : 1);
            sum[s] = 0.0;
            big = 0.0;
            if (sym_prog_eval_d(val, terms, pt) != SYM_OK)
            {
                bad = orb_err_set(err, "evaluating (5): %s",
                                  sym_last_error());
                break;
            }
            for (k = 0; k < ORB_NTERMS; k++)
            {
                sum[s] += val[k];
                big = fmax(big, fabs(val[k]));
            }
            sum[s] = fabs(sum[s]) / big;
        }
        res->max_rel = fmax(res->max_rel, sum[0]);
        res->max_rel_flipped = fmax(res->max_rel_flipped, sum[1]);
        res->points++;
    }
    free(ts);
    free(ys);
    return bad;
}

/* Sets x to the Arb ball of exactly the MPFR value v. */
static void arb_set_mpfr_exact(arb_t x, const mpfr_t v)
{
    arf_set_mpfr(arb_midref(x), v);
    mag_zero(arb_radref(x));
}

/* One trial at o->digits digits, as trial_double. */
static int trial_mpfr(orb_cr_result_t res, const sym_prog terms,
                      const vfy_system_t sys, orb_rand_t r,
                      const orb_cr_opts_t o, orb_err_t err)
{
    mpfr_prec_t prec = (mpfr_prec_t) (o->digits * 3.3219280948873623) + 32;
    double g[3], w[3], * ts;
    mpfr_t y0[6], in[3], * ys, dy[6], ddy[6], t, u;
    arb_ptr pt, val;
    arb_t sum, absv, bound;
    arf_t big;
    vfy_stats_t stats;
    slong j;
    int i, bad = 0;

    random_direction(g, w, r);
    mpfr_inits2(prec, t, u, (mpfr_ptr) 0);
    for (i = 0; i < 6; i++)
    {
        mpfr_init2(y0[i], prec);
        mpfr_init2(dy[i], prec);
        mpfr_init2(ddy[i], prec);
    }
    /* the direction in double, normalised at full precision */
    mpfr_set_ui(u, 0, MPFR_RNDN);
    for (i = 0; i < 3; i++)
    {
        mpfr_set_d(y0[i], g[i], MPFR_RNDN);
        mpfr_fma(u, y0[i], y0[i], u, MPFR_RNDN);
        mpfr_set_d(y0[3 + i], w[i], MPFR_RNDN);
    }
    mpfr_sqrt(u, u, MPFR_RNDN);
    for (i = 0; i < 3; i++)
        mpfr_div(y0[i], y0[i], u, MPFR_RNDN);
    for (i = 0; i < 3; i++)
        mpfr_init2(in[i], prec);
    vfy_integrals_mpfr(in, sys, y0);

    ts = malloc(sizeof(double) * o->nsamples);
    ys = malloc(sizeof(mpfr_t) * 6 * o->nsamples);
    for (j = 0; j < o->nsamples; j++)
    {
        ts[j] = o->tmax * (j + 1) / o->nsamples;
        for (i = 0; i < 6; i++)
            mpfr_init2(ys[6 * j + i], prec);
    }
    if (vfy_ode_mpfr(ys, sys, y0, ts, o->nsamples, prec, stats))
        bad = orb_err_set(err, "the integrator of (1) failed");
    pt = _arb_vec_init(NV);
    val = _arb_vec_init(ORB_NTERMS);
    arb_init(bound); arb_init(sum); arb_init(absv);
    arf_init(big);
    res->max_rel = 0.0;
    res->max_rel_flipped = 0.0;
    res->points = 0;
    res->energy_drift = stats->max_energy_drift;
    res->cyclic_drift = stats->max_cyclic_drift;
    for (j = 0; j < o->nsamples && !bad; j++)
    {
        mpfr_t * y = ys + 6 * j;
        double rel[2], speed;
        int k, s;
        vfy_rhs_mpfr(dy, sys, y);
        vfy_rhs2_mpfr(ddy, sys, y);
        speed = sqrt(mpfr_get_d(dy[0], MPFR_RNDN) * mpfr_get_d(dy[0], MPFR_RNDN)
                   + mpfr_get_d(dy[1], MPFR_RNDN) * mpfr_get_d(dy[1], MPFR_RNDN)
                   + mpfr_get_d(dy[2], MPFR_RNDN) * mpfr_get_d(dy[2], MPFR_RNDN));
        if (fabs(mpfr_get_d(dy[0], MPFR_RNDN)) < 0.25 * speed
            || fabs(mpfr_get_d(y[1], MPFR_RNDN)) < 1e-3)
            continue;
        for (i = 0; i < 3; i++)
            arb_set_mpfr_exact(pt + V_G1 + i, y[i]);
        mpfr_div(t, dy[2], dy[0], MPFR_RNDN);
        arb_set_mpfr_exact(pt + V_G3P, t);
        mpfr_mul(t, ddy[2], dy[0], MPFR_RNDN);
        mpfr_mul(u, dy[2], ddy[0], MPFR_RNDN);
        mpfr_sub(t, t, u, MPFR_RNDN);
        mpfr_div(t, t, dy[0], MPFR_RNDN);
        mpfr_div(t, t, dy[0], MPFR_RNDN);
        mpfr_div(t, t, dy[0], MPFR_RNDN);
        arb_set_mpfr_exact(pt + V_G3PP, t);
        arb_set_mpfr_exact(pt + V_F, in[2]);
        arb_set_mpfr_exact(pt + V_H, in[0]);
        for (s = 0; s < 2 && !bad; s++)
        {
            int sg = orb_radical_sign(mpfr_get_d(y[1], MPFR_RNDN),
                                      mpfr_get_d(dy[0], MPFR_RNDN));
            arb_set_si(pt + V_SIGMA, s ? -sg : sg);
            arb_zero(sum);
            arf_zero(big);
            if (sym_prog_eval_arb(val, terms, pt, prec + 32) != SYM_OK)
            {
                bad = orb_err_set(err, "evaluating (5): %s",
                                  sym_last_error());
                break;
            }
            for (k = 0; k < ORB_NTERMS; k++)
            {
                arb_add(sum, sum, val + k, prec + 32);
                arb_abs(absv, val + k);
                if (arf_cmp(arb_midref(absv), big) > 0)
                    arf_set(big, arb_midref(absv));
            }
            /* an upper bound of |sum| over the largest term's size */
            arb_abs(sum, sum);
            arb_get_ubound_arf(arb_midref(bound), sum, prec);
            arf_div(arb_midref(bound), arb_midref(bound), big, 53,
                    ARF_RND_UP);
            rel[s] = arf_get_d(arb_midref(bound), ARF_RND_UP);
        }
        res->max_rel = fmax(res->max_rel, rel[0]);
        res->max_rel_flipped = fmax(res->max_rel_flipped, rel[1]);
        res->points++;
    }
    _arb_vec_clear(pt, NV);
    _arb_vec_clear(val, ORB_NTERMS);
    arb_clear(bound); arb_clear(sum); arb_clear(absv);
    arf_clear(big);
    for (j = 0; j < o->nsamples; j++)
        for (i = 0; i < 6; i++)
            mpfr_clear(ys[6 * j + i]);
    for (i = 0; i < 6; i++)
    {
        mpfr_clear(y0[i]);
        mpfr_clear(dy[i]);
        mpfr_clear(ddy[i]);
    }
    for (i = 0; i < 3; i++)
        mpfr_clear(in[i]);
    mpfr_clears(t, u, (mpfr_ptr) 0);
    free(ts);
    free(ys);
    return bad;
}

int orb_check_reduced_trial(orb_cr_result_t res, const orb_model_t base,
                            orb_rand_t r, const orb_cr_opts_t o,
                            orb_err_t err)
{
    orb_model_t m;
    orb_orbital_t eq;
    vfy_system_t sys;
    int bad;

    orb_model_init(m);
    orb_model_set_copy(m, base);
    random_parameters(m, base, r);
    vfy_system_init(sys);
    bad = orb_model_get_system(sys, m, err);
    if (!bad)
        bad = orb_orbital_build(eq, m, o->u_kind, err);
    if (!bad)
    {
        sym_expr vars[NV];
        sym_prog terms = NULL;
        int i;
        for (i = 0; i < NV; i++)
            sym_symbol(vars + i, vname[i]);
        if (sym_compile_vec(&terms, ORB_NTERMS, eq->term, NV, vars)
            != SYM_OK)
            bad = orb_err_set(err, "compiling (5): %s", sym_last_error());
        else if (o->digits > 0)
            bad = trial_mpfr(res, terms, sys, r, o, err);
        else
            bad = trial_double(res, terms, sys, r, o, err);
        sym_prog_free(terms);
        for (i = 0; i < NV; i++)
            sym_free(vars[i]);
        orb_orbital_clear(eq);
    }
    vfy_system_clear(sys);
    orb_model_clear(m);
    return bad;
}
