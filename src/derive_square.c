/*
    derive_square.c: the ansatz gamma3^2 = g(gamma1) (doc/ansatz.md).
    gamma3 stays a variable, algebraic over Q(gamma1) on the orbit:
    gamma3' = g'/(2 gamma3), gamma3'' = (2 gamma3^2 g'' - g'^2)/(4
    gamma3^3).  (5) becomes rational in gamma1, gamma2, gamma3; reduced
    with gamma3^2 = g and gamma2^2 = 1 - gamma1^2 - g each polynomial is
    p00 + gamma2 p10 + gamma3 p01 + gamma2 gamma3 p11, and the four parts
    vanish separately outside the exceptions recorded here (g, r =
    1 - gamma1^2 - g or g r a square in R(gamma1)).  A g that is the square
    S^2 of a polynomial is derived as gamma3 = S.
*/
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "derive_impl.h"

#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif

#define TO_FULL(p, e, what) _orb_derive_to_full(p, e, vars, d, what, err)
#define FRAC_FULL(n, q, e, what) \
    _orb_derive_frac_full(n, q, e, vars, d, what, err)

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* Records N (in d->full_ctx, free of gamma1, gamma2, gamma3) as a nonzero
   condition of S named "what = N" (or what alone if long), unless N is a
   number. */
static void add_param_cond(orb_polysys_t S, const orb_derived_t d,
                           const fmpq_mpoly_t N, const char * what,
                           const char ** names)
{
    slong nu = S->nvars, nv = d->full_ctx->zctx->minfo->nvars, i;
    slong * map = malloc(sizeof(slong) * nv);
    char * s = fmpq_mpoly_get_str_pretty(N, names, d->full_ctx);
    char name[160];
    fmpq_mpoly_t p;
    if (!fmpq_mpoly_is_fmpq(N, d->full_ctx))
    {
        fmpq_mpoly_init(p, S->ctx);
        for (i = 0; i < nv; i++)
            map[i] = i < nu ? i : -1;
        fmpq_mpoly_compose_fmpq_mpoly_gen(p, N, map, d->full_ctx, S->ctx);
        if (strlen(s) <= 60)
            snprintf(name, sizeof(name), "%s = %s", what, s);
        else
            snprintf(name, sizeof(name), "%s", what);
        orb_polysys_add_nonzero(S, p, name);
        fmpq_mpoly_clear(p, S->ctx);
    }
    flint_free(s);
    free(map);
}

/* Sets R to the resultant in gamma1 of p and dp/dgamma1 (zero when p is
   free of gamma1): nonzero iff p has its formal degree and no repeated
   factor. */
static void res_deriv(fmpq_mpoly_t R, const fmpq_mpoly_t p,
                      const orb_derived_t d)
{
    slong g1 = d->sys->nvars;
    fmpq_mpoly_t dp;
    fmpq_mpoly_init(dp, d->full_ctx);
    fmpq_mpoly_derivative(dp, p, g1, d->full_ctx);
    if (fmpq_mpoly_is_zero(dp, d->full_ctx)
        || !fmpq_mpoly_resultant(R, p, dp, g1, d->full_ctx))
        fmpq_mpoly_zero(R, d->full_ctx);
    fmpq_mpoly_clear(dp, d->full_ctx);
}

/* The exceptions of doc/ansatz.md: records Res(g, g'), Res(r, r') and,
   for deg g = 2, a1^2 + (a0 + a2)^2 (g not a multiple of 1 - gamma1^2) as
   nonzero conditions; refuses when one is the zero polynomial.  Returns 0
   or 1 with err set. */
static int exceptions(orb_derived_t d, const orb_ansatz_t a,
                      const char ** names, orb_err_t err)
{
    slong g1 = d->sys->nvars;
    fmpq_mpoly_t R, r, c[3];
    int bad = 0, k;
    fmpq_mpoly_init(R, d->full_ctx);
    fmpq_mpoly_init(r, d->full_ctx);
    res_deriv(R, d->g, d);
    if (fmpq_mpoly_is_zero(R, d->full_ctx))
        bad = orb_err_set(err, "gamma3^2 = %s: P has a repeated factor in"
                          " gamma1 without being a square over Q (gamma3 is"
                          " then rational in gamma1 on part of the orbit"
                          " over R): not derived", a->rhs);
    else
        add_param_cond(d->sys, d, R, "Res(P, P')", names);
    fmpq_mpoly_gen(r, g1, d->full_ctx);
    fmpq_mpoly_mul(r, r, r, d->full_ctx);
    fmpq_mpoly_add(r, r, d->g, d->full_ctx);
    fmpq_mpoly_neg(r, r, d->full_ctx);
    fmpq_mpoly_add_si(r, r, 1, d->full_ctx);
    res_deriv(R, r, d);
    if (!bad && fmpq_mpoly_is_zero(R, d->full_ctx))
        bad = orb_err_set(err, "gamma3^2 = %s: gamma2^2 = 1 - gamma1^2 - P"
                          " is constant in gamma1 or has a repeated factor"
                          " (gamma2 is then rational in gamma1 over R, or"
                          " the orbit is singular): not derived", a->rhs);
    else if (!bad)
        add_param_cond(d->sys, d, R, "Res(r, r'), r = 1 - gamma1^2 - P",
                       names);
    if (!bad && d->g_deg == 2)
    {
        for (k = 0; k < 3; k++)
        {
            ulong e = k;
            fmpq_mpoly_init(c[k], d->full_ctx);
            fmpq_mpoly_get_coeff_vars_ui(c[k], d->g, &g1, &e, 1,
                                         d->full_ctx);
        }
        fmpq_mpoly_add(c[0], c[0], c[2], d->full_ctx);
        fmpq_mpoly_mul(c[0], c[0], c[0], d->full_ctx);
        fmpq_mpoly_mul(c[1], c[1], c[1], d->full_ctx);
        fmpq_mpoly_add(R, c[0], c[1], d->full_ctx);
        if (fmpq_mpoly_is_zero(R, d->full_ctx))
            bad = orb_err_set(err, "gamma3^2 = %s: P is a multiple of 1 -"
                              " gamma1^2, the orbit is the planes gamma3 ="
                              " +-k gamma2: not derived", a->rhs);
        else
            add_param_cond(d->sys, d, R, "a1^2 + (a0 + a2)^2 (P not a"
                           " multiple of 1 - gamma1^2)", names);
        for (k = 0; k < 3; k++)
            fmpq_mpoly_clear(c[k], d->full_ctx);
    }
    fmpq_mpoly_clear(R, d->full_ctx);
    fmpq_mpoly_clear(r, d->full_ctx);
    return bad;
}

/* g = S^2: derives gamma3 = S instead (into d, cleared first). */
static int as_root(orb_derived_t d, const orb_model_t m,
                   const orb_ansatz_t a, const fmpq_mpoly_t S,
                   const char ** names, int flags, orb_err_t err)
{
    char * s = fmpq_mpoly_get_str_pretty(S, names, d->full_ctx);
    size_t n = strlen(s) + 4 * strlen(a->rhs) + 400;
    char * text = malloc(n), * note = malloc(n);
    slong nu = d->sys->nvars, i;
    int free_of = 1, bad;
    orb_ansatz_t a2;
    for (i = 0; i < nu; i++)
        free_of &= fmpq_mpoly_degree_si(S, i, d->full_ctx) <= 0;
    snprintf(note, n, "gamma3^2 = %s is (%s)^2: the orbit is gamma3 = %s"
             " and gamma3 = -(%s); derived as gamma3 = %s (the other: the"
             " same system with %s replaced by -(%s))", a->rhs, s, s, s, s,
             s, s);
    orb_derived_clear(d);
    if (free_of)
        bad = orb_err_set(err, "gamma3^2 = %s is (%s)^2: the orbit is the"
                          " two curves gamma3 = %s and gamma3 = -(%s);"
                          " derive each as gamma3 = ...", a->rhs, s, s, s);
    else
    {
        snprintf(text, n, "gamma3 = %s", s);
        orb_ansatz_init(a2);
        bad = orb_ansatz_parse_poly(a2, text, err)
              || orb_derive(d, m, a2, flags, err);
        orb_ansatz_clear(a2);
        if (!bad)
            d->note = note, note = NULL;
    }
    free(note);
    free(text);
    flint_free(s);
    return bad;
}

/* The sign of the leading coefficient of p. */
static int lead_sign(const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_t c;
    int s;
    if (fmpq_mpoly_is_zero(p, ctx))
        return 0;
    fmpq_init(c);
    fmpq_mpoly_get_term_coeff_fmpq(c, p, 0, ctx);
    s = fmpq_sgn(c);
    fmpq_clear(c);
    return s;
}

/* Substitutes the orbit into (5) and fills d's polynomials; returns 0 or
   1 with err set. */
static int on_orbit(orb_derived_t d, const orb_model_t m, xb_t b,
                    const sym_expr * vars, sym_expr * gx, orb_err_t err)
{
    sym_expr subv[2], subx[2], rat, fac, rho, Dx, W, hx;
    sym_expr rn = NULL, rd = NULL;
    orb_orbital_t eq;
    fmpq_mpoly_t t;
    int bad, i;

    if (orb_orbital_build(eq, m, ORB_U_ROUTH, err))
        return 1;
    /* gamma3' = g'/(2 gamma3), gamma3'' = (2 gamma3^2 g'' - g'^2)/(4
       gamma3^3), g' = gx[1], g'' = gx[2] */
    subv[0] = xb_sym(b, ORB_G3P);
    subv[1] = xb_sym(b, ORB_G3PP);
    subx[0] = xb_div(b, xb_copy(b, gx[1]), xb_parse(b, "2*gamma3"));
    subx[1] = xb_div(b, xb_sub(b, xb_mul(b, xb_parse(b, "2*gamma3^2"),
                                         xb_copy(b, gx[2])),
                               xb_pow_si(b, xb_copy(b, gx[1]), 2)),
                     xb_parse(b, "4*gamma3^3"));
    hx = NULL;
    if (orb_model_param_expr(&hx, m, ORB_P_H, 1) != SYM_OK)
        b->status = SYM_ERR_OTHER;
    rat = xb_subs(b, xb_copy(b, eq->rational_part), 2, subv, subx);
    fac = xb_subs(b, xb_copy(b, eq->radical_factor), 2, subv, subx);
    rho = xb_normal(b, xb_subs(b, xb_copy(b, eq->rho), 2, subv, subx));
    Dx = xb_expand(b, xb_copy(b, eq->D));
    W = xb_mul(b, xb_mul(b, xb_parse(b, "2"), xb_copy(b, eq->D)),
               xb_add(b, xb_copy(b, eq->U), hx));
    for (i = 0; i < 2; i++)
    {
        sym_free(subv[i]);
        sym_free(subx[i]);
    }
    orb_orbital_clear(eq);
    bad = b->status != SYM_OK;
    fmpq_mpoly_init(t, d->full_ctx);
    /* rat, fac and W as reduced fractions (the first two are the same up
       to a constant factor as GiNaC's normal form, which the coefficients
       do not see); rho, small, through GiNaC, whose scaling of it is
       kept */
    if (bad)
        orb_err_set(err, "on the orbit: %s", b->msg);
    else if (sym_numer_denom(&rn, &rd, rho) != SYM_OK)
        bad = orb_err_set(err, "normal form: %s", sym_last_error());
    bad = bad || FRAC_FULL(d->P, d->Pd, rat, "the rational part")
          || FRAC_FULL(d->W, t, W, "2D(U + h)");
    if (!bad && !fmpq_mpoly_is_one(t, d->full_ctx))
        bad = orb_err_set(err, "2D(U + h) on the orbit is not a"
                          " polynomial");
    bad = bad || FRAC_FULL(d->F, t, fac, "the radical factor")
          || TO_FULL(d->lambda1, rn, "rho (numerator)")
          || TO_FULL(d->D, Dx, "D");
    if (!bad && !fmpq_mpoly_is_fmpq(t, d->full_ctx))
        bad = orb_err_set(err, "the radical factor of (5) has a"
                          " non-constant denominator");
    bad = bad || TO_FULL(t, rd, "rho (denominator)");
    /* rho = rn/rd with rd a positive number times a square (4 gamma3^2 =
       4 g > 0):
       sqrt(rho W) = sqrt(rn W)/sqrt(rd), and rn > 0 where rho > 0 */
    if (!bad && lead_sign(t, d->full_ctx) < 0)
    {
        fmpq_mpoly_neg(t, t, d->full_ctx);
        fmpq_mpoly_neg(d->lambda1, d->lambda1, d->full_ctx);
    }
    if (!bad)
    {
        fmpq_mpoly_get_term_coeff_fmpq(d->rho_scale, t, 0, d->full_ctx);
        fmpq_mpoly_make_monic(d->rho_den, t, d->full_ctx);
    }
    if (!bad && !fmpq_mpoly_is_square(d->rho_den, d->full_ctx))
        bad = orb_err_set(err, "the denominator of rho on the orbit is not"
                          " a positive multiple of a square");
    fmpq_mpoly_clear(t, d->full_ctx);
    sym_free(rat); sym_free(fac); sym_free(rho); sym_free(Dx); sym_free(W);
    sym_free(rn); sym_free(rd);
    return bad;
}

/* The parts p00, p10, p01, p11 of p, their coefficients into d->sys. */
static void add_parts(orb_derived_t d, const fmpq_mpoly_t p,
                      const char * letter, slong * nfrom)
{
    static const char * const suffix[4] = { "00", "10", "01", "11" };
    fmpq_mpoly_struct q[4];
    char origin[16];
    int k;
    for (k = 0; k < 4; k++)
        fmpq_mpoly_init(q + k, d->full_ctx);
    orb_reduce_orbit_sq(q, p, d->g, d->full_ctx);
    for (k = 0; k < 4; k++)
    {
        snprintf(origin, sizeof(origin), "%s%s", letter, suffix[k]);
        nfrom[k] = orb_polysys_add_coeffs(d->sys, q + k, d->full_ctx, -1,
                                          origin);
        fmpq_mpoly_clear(q + k, d->full_ctx);
    }
}

int _orb_derive_square(orb_derived_t d, const orb_model_t m,
                       const orb_ansatz_t a, int flags, orb_err_t err)
{
    const char ** names = malloc(sizeof(char *) * (ORB_NPARAMS_MAX + 10
                                                   + a->nconst));
    slong nu, nmodel, i;
    sym_expr * vars, gx[3];
    fmpq_mpoly_t S;
    fmpq_mpoly_factor_t fz;
    double t0 = now_ms();
    xb_t b;
    int bad = 0;

    nu = _orb_derive_unknown_names(names, &nmodel, m, a);
    _orb_derived_init(d, names, nu, 1);
    d->nmodel = nmodel;
    vars = malloc(sizeof(sym_expr) * (nu + 3));
    for (i = 0; i < nu + 3; i++)
        sym_symbol(vars + i, names[i]);
    fmpq_mpoly_init(S, d->full_ctx);
    fmpq_mpoly_factor_init(fz, d->full_ctx);
    xb_init(b);
    _orb_derive_ansatz_exprs(b, gx, gx + 1, gx + 2, m, a);
    for (i = ORB_P_A; i <= ORB_P_C && !bad; i++)
        if (m->known[i] && fmpq_sgn(m->value + i) <= 0)
            bad = orb_err_set(err, "%s = %s: a moment of inertia must be"
                              " positive", orb_param_names[i], m->text[i]);
    if (!bad && b->status != SYM_OK)
        bad = orb_err_set(err, "the ansatz: %s", b->msg);
    else if (!bad)
        bad = TO_FULL(d->g, gx[0], "the ansatz");
    if (!bad)
    {
        d->g_deg = fmpq_mpoly_degree_si(d->g, nu, d->full_ctx);
        if (d->g_deg < 0)
            d->g_deg = 0;
    }
    if (!bad && !(flags & ORB_DERIVE_SPLIT_ALWAYS)
        && fmpq_mpoly_sqrt(S, d->g, d->full_ctx))
    {
        bad = as_root(d, m, a, S, names, flags, err);
        for (i = 0; i < 3; i++)
            sym_free(gx[i]);
        fmpq_mpoly_factor_clear(fz, d->full_ctx);
        fmpq_mpoly_clear(S, d->full_ctx);
        for (i = 0; i < nu + 3; i++)
            sym_free(vars[i]);
        free(vars);
        free(names);
        return bad;
    }
    if (!bad && d->g_deg == 0 && !(flags & ORB_DERIVE_SPLIT_ALWAYS))
        bad = orb_err_set(err, "gamma3^2 = %s: P is constant in gamma1 and"
                          " not a square: gamma3 = +-sqrt(P) is a circle,"
                          " use gamma3 = c (c^2 = P)", a->rhs);
    if (!bad)
        _orb_derive_param_conds(d->sys, d, S, NULL);
    if (!bad && !(flags & ORB_DERIVE_SPLIT_ALWAYS))
        bad = exceptions(d, a, names, err);
    if (!bad)
        bad = on_orbit(d, m, b, vars, gx, err);
    for (i = 0; i < 3; i++)
        sym_free(gx[i]);
    d->build_ms = now_ms() - t0;
    t0 = now_ms();
    if (!bad)
    {
        fmpq_mpoly_mul(d->lambda1W, d->W, d->lambda1, d->full_ctx);
        _orb_derived_add_orbit(d, "rho (numerator)", d->lambda1);
        _orb_derived_add_orbit(d, "2D(U + h)", d->W);
        if (fmpq_mpoly_factor(fz, d->Pd, d->full_ctx))
            for (i = 0; i < fz->num; i++)
            {
                char name[64];
                snprintf(name, sizeof(name), "denominator factor %ld",
                         i + 1);
                _orb_derived_add_orbit(d, name, fz->poly + i);
            }
        add_parts(d, d->P, "P", d->neq_from);
        add_parts(d, d->F, "F", d->neq_from + 4);
        if (flags & ORB_DERIVE_CIRCULATING)
            _orb_derive_circulating(d, flags);
    }
    d->split_ms = now_ms() - t0;
    fmpq_mpoly_factor_clear(fz, d->full_ctx);
    fmpq_mpoly_clear(S, d->full_ctx);
    for (i = 0; i < nu + 3; i++)
        sym_free(vars[i]);
    free(vars);
    free(names);
    if (bad)
        orb_derived_clear(d);
    return bad;
}
