/*
    derive.c: the coefficient system of an ansatz gamma3 = g(gamma1).
    derive.h and doc/ansatz.md explain why each split keeps every
    solution; gamma3 = c (doc/ansatz-circle.md) is the case deg g = 0.
*/
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "derive_impl.h"

/* GCC 12 at -O2 warns, wrongly, that the one-element FLINT arrays inside
   orb_derived_struct are 8 bytes long when passed on. */
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static char * dup_str(const char * s)
{
    size_t n = strlen(s) + 1;
    char * r = malloc(n);
    memcpy(r, s, n);
    return r;
}

void _orb_derived_add_orbit(orb_derived_t d, const char * name,
                            const fmpq_mpoly_t p)
{
    d->orbit = realloc(d->orbit, sizeof(orb_orbit_cond_struct)
                       * (d->norbit + 1));
    d->orbit[d->norbit].name = dup_str(name);
    fmpq_mpoly_init(d->orbit[d->norbit].poly, d->full_ctx);
    fmpq_mpoly_set(d->orbit[d->norbit].poly, p, d->full_ctx);
    d->norbit++;
}

int _orb_derive_to_full(fmpq_mpoly_t p, const sym_expr e,
                        const sym_expr * vars, const orb_derived_t d,
                        const char * what, orb_err_t err)
{
    if (sym_get_fmpq_mpoly(p, e, vars, d->full_ctx->zctx->minfo->nvars,
                           d->full_ctx) != SYM_OK)
        return orb_err_set(err, "%s is not polynomial: %s", what,
                           sym_last_error());
    return 0;
}

int _orb_derive_frac_full(fmpq_mpoly_t num, fmpq_mpoly_t den,
                          const sym_expr e, const sym_expr * vars,
                          const orb_derived_t d, const char * what,
                          orb_err_t err)
{
    if (sym_get_fmpq_mpoly_frac(num, den, e, vars,
                                d->full_ctx->zctx->minfo->nvars,
                                d->full_ctx) != SYM_OK)
        return orb_err_set(err, "%s is not a rational function: %s", what,
                           sym_last_error());
    return 0;
}

/* Sets N to 1 + a1^2 - a0^2 for g = a0 + a1 gamma1 (in full_ctx) and name
   to its printed form ("1 - c^2" for g = c). */
static void plane_condition(fmpq_mpoly_t N, char * name, size_t len,
                            const orb_derived_t d, const char * const * nm)
{
    slong g1 = d->full_ctx->zctx->minfo->nvars - 2;
    fmpq_mpoly_t a0, a1;
    ulong e;
    char * s0, * s1;
    int p0, p1;
    fmpq_mpoly_init(a0, d->full_ctx);
    fmpq_mpoly_init(a1, d->full_ctx);
    e = 0;
    fmpq_mpoly_get_coeff_vars_ui(a0, d->g, &g1, &e, 1, d->full_ctx);
    e = 1;
    fmpq_mpoly_get_coeff_vars_ui(a1, d->g, &g1, &e, 1, d->full_ctx);
    s0 = fmpq_mpoly_get_str_pretty(a0, (const char **) nm, d->full_ctx);
    s1 = fmpq_mpoly_get_str_pretty(a1, (const char **) nm, d->full_ctx);
    p0 = !fmpq_mpoly_is_gen(a0, -1, d->full_ctx);
    p1 = !fmpq_mpoly_is_gen(a1, -1, d->full_ctx);
    if (fmpq_mpoly_is_zero(a1, d->full_ctx))
        snprintf(name, len, "1 - %s%s%s^2", p0 ? "(" : "", s0,
                 p0 ? ")" : "");
    else
        snprintf(name, len, "1 + %s%s%s^2 - %s%s%s^2", p1 ? "(" : "", s1,
                 p1 ? ")" : "", p0 ? "(" : "", s0, p0 ? ")" : "");
    fmpq_mpoly_mul(N, a1, a1, d->full_ctx);
    fmpq_mpoly_mul(a0, a0, a0, d->full_ctx);
    fmpq_mpoly_sub(N, N, a0, d->full_ctx);
    fmpq_mpoly_add_si(N, N, 1, d->full_ctx);
    flint_free(s0);
    flint_free(s1);
    fmpq_mpoly_clear(a0, d->full_ctx);
    fmpq_mpoly_clear(a1, d->full_ctx);
}

/* Records p (in full_ctx, free of gamma1, gamma2, gamma3) as a nonzero
   condition of S (whose unknowns are those of d->sys) named name, unless
   p is a number. */
static void add_param_nonzero(orb_polysys_t S, const orb_derived_t d,
                              const fmpq_mpoly_t p, const char * name)
{
    slong nu = d->sys->nvars, nv = fmpq_mpoly_ctx_nvars(d->full_ctx), k;
    slong * map;
    fmpq_mpoly_t q;
    if (fmpq_mpoly_is_fmpq(p, d->full_ctx))
        return;
    map = malloc(sizeof(slong) * nv);
    for (k = 0; k < nv; k++)
        map[k] = k < nu ? k : -1;
    fmpq_mpoly_init(q, S->ctx);
    fmpq_mpoly_compose_fmpq_mpoly_gen(q, p, map, d->full_ctx, S->ctx);
    orb_polysys_add_nonzero(S, q, name);
    fmpq_mpoly_clear(q, S->ctx);
    free(map);
}

void _orb_derive_param_conds(orb_polysys_t S, const orb_derived_t d,
                             const fmpq_mpoly_t N, const char * name)
{
    static const char * const abc[3] = { "A", "B", "C" };
    slong i, v;
    fmpq_mpoly_t p;
    fmpq_mpoly_init(p, S->ctx);
    for (i = 0; i < 3; i++)
        if ((v = orb_polysys_var(S, abc[i])) >= 0)
        {
            fmpq_mpoly_gen(p, v, S->ctx);
            orb_polysys_add_nonzero(S, p, abc[i]);
        }
    fmpq_mpoly_clear(p, S->ctx);
    if (name != NULL)
        add_param_nonzero(S, d, N, name);
}

/* For gamma3 = g/g_den: folds a number g_den into g; refuses a
   denominator that is free of gamma1 but not a number (possible once
   values are given); records that g_den is not identically zero in
   gamma1 and that g and g_den have no common factor (doc/ansatz.md, the
   rational ansatz).  Returns 0, or 1 with err
   set. */
static int rational_orbit(orb_derived_t d, const orb_ansatz_t a,
                          orb_err_t err)
{
    slong g1 = d->sys->nvars, k, deg;
    fmpq_mpoly_t co;
    int numeric = 0;
    if (fmpq_mpoly_is_fmpq(d->g_den, d->full_ctx))
    {
        fmpq_t v;
        fmpq_init(v);
        fmpq_mpoly_get_fmpq(v, d->g_den, d->full_ctx);
        fmpq_mpoly_scalar_div_fmpq(d->g, d->g, v, d->full_ctx);
        fmpq_mpoly_one(d->g_den, d->full_ctx);
        fmpq_clear(v);
        return 0;
    }
    deg = fmpq_mpoly_degree_si(d->g_den, g1, d->full_ctx);
    if (deg <= 0)
        return orb_err_set(err, "gamma3 = %s: with the values given the"
                           " denominator is free of gamma1 but not a"
                           " number; write the coefficients of gamma1 as"
                           " polynomials in the constants", a->rhs);
    /* g_den vanishes identically in gamma1 only where all its
       coefficients do: nothing to record when one is a nonzero number,
       else the leading one must not vanish (a lower degree of g_den is
       another ansatz) */
    fmpq_mpoly_init(co, d->full_ctx);
    for (k = 0; k <= deg && !numeric; k++)
    {
        ulong e = k;
        fmpq_mpoly_get_coeff_vars_ui(co, d->g_den, &g1, &e, 1, d->full_ctx);
        numeric = fmpq_mpoly_is_fmpq(co, d->full_ctx)
                  && !fmpq_mpoly_is_zero(co, d->full_ctx);
    }
    if (!numeric)
    {
        ulong e = deg;
        fmpq_mpoly_get_coeff_vars_ui(co, d->g_den, &g1, &e, 1, d->full_ctx);
        add_param_nonzero(d->sys, d, co, "leading coefficient of the"
                          " ansatz denominator");
    }
    /* where N and M share a factor the orbit is that of a smaller ansatz
       (gamma3 = c where c1 = c0 d in (c0 + c1 gamma1)/(1 + d gamma1)):
       excluded, as the plane condition excludes the point orbit */
    if (fmpq_mpoly_resultant(co, d->g, d->g_den, g1, d->full_ctx))
        add_param_nonzero(d->sys, d, co, "Res(N, M) in gamma1 (gamma3 ="
                          " N/M in lowest terms)");
    fmpq_mpoly_clear(co, d->full_ctx);
    return 0;
}

/* On a polynomial orbit: W, rho and D are polynomials and F has a number
   as denominator (then F_den := 1).  Returns 0, or 1 with err set. */
static int polynomial_parts(orb_derived_t d, orb_err_t err)
{
    if (!fmpq_mpoly_is_one(d->W_den, d->full_ctx))
        return orb_err_set(err, "2D(U + h) on the orbit is not a"
                           " polynomial");
    if (!fmpq_mpoly_is_one(d->rho_den, d->full_ctx))
        return orb_err_set(err, "rho on the orbit is not a polynomial");
    if (!fmpq_mpoly_is_one(d->D_den, d->full_ctx))
        return orb_err_set(err, "D on the orbit is not a polynomial");
    if (!fmpq_mpoly_is_fmpq(d->F_den, d->full_ctx))
        return orb_err_set(err, "the radical factor of (5) has a"
                           " non-constant denominator");
    fmpq_mpoly_one(d->F_den, d->full_ctx);
    return 0;
}

/* Records each irreducible factor of den that depends on gamma1 and is
   not yet an orbit condition (up to a constant) as "orbit denominator
   factor i". */
static void add_den_factors(orb_derived_t d, const fmpq_mpoly_t den)
{
    slong g1 = d->sys->nvars, i, j;
    fmpq_mpoly_factor_t fz;
    fmpq_mpoly_t q;
    fmpq_mpoly_factor_init(fz, d->full_ctx);
    fmpq_mpoly_init(q, d->full_ctx);
    if (fmpq_mpoly_factor(fz, den, d->full_ctx))
        for (i = 0; i < fz->num; i++)
        {
            int seen = fmpq_mpoly_degree_si(fz->poly + i, g1, d->full_ctx)
                       <= 0;
            fmpq_mpoly_make_monic(q, fz->poly + i, d->full_ctx);
            for (j = 0; j < d->norbit && !seen; j++)
            {
                fmpq_mpoly_t t;
                fmpq_mpoly_init(t, d->full_ctx);
                fmpq_mpoly_make_monic(t, d->orbit[j].poly, d->full_ctx);
                seen = fmpq_mpoly_equal(t, q, d->full_ctx);
                fmpq_mpoly_clear(t, d->full_ctx);
            }
            if (!seen)
            {
                char name[64];
                slong n = 1;
                for (j = 0; j < d->norbit; j++)
                    n += strncmp(d->orbit[j].name, "orbit denominator", 17)
                         == 0;
                snprintf(name, sizeof(name), "orbit denominator factor %ld",
                         n);
                _orb_derived_add_orbit(d, name, q);
            }
        }
    fmpq_mpoly_clear(q, d->full_ctx);
    fmpq_mpoly_factor_clear(fz, d->full_ctx);
}

#define TO_FULL(p, e, what) _orb_derive_to_full(p, e, vars, d, what, err)
#define FRAC_FULL(n, q, e, what) \
    _orb_derive_frac_full(n, q, e, vars, d, what, err)

/* The work of orb_derive. */
static int derive(orb_derived_struct * d, const orb_model_t m,
                  const orb_ansatz_t a, int flags, orb_err_t err)
{
    const char ** names = malloc(sizeof(char *) * (ORB_NPARAMS_MAX + 9
                                                   + a->nconst));
    slong nu, i;
    sym_expr * vars, subv[3], subx[3];
    sym_expr rat, fac, W, rho, Dx, hx;
    orb_orbital_t eq;
    fmpq_mpoly_t p0, p1, t, N;
    fmpq_mpoly_factor_t fz;
    double t0 = now_ms();
    char nname[256];
    xb_t b;
    int bad = 0;

    nu = _orb_derive_unknown_names(names, &i, m, a);
    _orb_derived_init(d, names, nu, 0);
    d->nmodel = i;
    vars = malloc(sizeof(sym_expr) * (nu + 2));
    for (i = 0; i < nu + 2; i++)
        sym_symbol(vars + i, names[i]);
    fmpq_mpoly_init(p0, d->full_ctx);
    fmpq_mpoly_init(p1, d->full_ctx);
    fmpq_mpoly_init(t, d->full_ctx);
    fmpq_mpoly_init(N, d->full_ctx);
    fmpq_mpoly_factor_init(fz, d->full_ctx);
    xb_init(b);
    _orb_derive_ansatz_exprs(b, subx, subx + 1, subx + 2, m, a);
    if (b->status != SYM_OK)
        bad = orb_err_set(err, "the ansatz: %s", b->msg);
    else if (FRAC_FULL(d->g, d->g_den, subx[0], "the ansatz"))
        bad = 1;
    else
        bad = rational_orbit(d, a, err);
    if (!bad)
    {
        d->g_deg = fmpq_mpoly_degree_si(d->g, nu, d->full_ctx);
        if (fmpq_mpoly_degree_si(d->g_den, nu, d->full_ctx) > d->g_deg)
            d->g_deg = fmpq_mpoly_degree_si(d->g_den, nu, d->full_ctx);
        if (d->g_deg < 0)
            d->g_deg = 0;
        d->c_known = fmpq_mpoly_is_fmpq(d->g, d->full_ctx);
        if (d->c_known)
            fmpq_mpoly_get_fmpq(d->c_value, d->g, d->full_ctx);
        if (d->g_deg <= 1 && !orb_derived_rational(d))
            plane_condition(N, nname, sizeof(nname), d, names);
        bad = _orb_derive_check_values(m, a, err);
    }
    if (!bad && d->g_deg <= 1 && !orb_derived_rational(d)
        && fmpq_mpoly_is_fmpq(N, d->full_ctx))
    {
        fmpq_t v;
        fmpq_init(v);
        fmpq_mpoly_get_fmpq(v, N, d->full_ctx);
        if (fmpq_sgn(v) <= 0)
        {
            char * s = fmpq_get_str(NULL, 10, v);
            bad = orb_err_set(err, "gamma3 = %s: degenerate, %s = %s leaves"
                              " no circle on the sphere (= 0: the plane"
                              " touches it, the orbit is a point)", a->rhs,
                              nname, s);
            flint_free(s);
        }
        fmpq_clear(v);
    }
    if (!bad)
        bad = orb_orbital_build(eq, m, ORB_U_ROUTH, err);
    if (bad)
    {
        for (i = 0; i < 3; i++)
            sym_free(subx[i]);
        goto cleanup;
    }

    /* on the orbit: gamma3 = g, gamma3' = g', gamma3'' = g'' */
    subv[0] = xb_sym(b, ORB_GAMMA3);
    subv[1] = xb_sym(b, ORB_G3P);
    subv[2] = xb_sym(b, ORB_G3PP);
    hx = NULL;
    if (orb_model_param_expr(&hx, m, ORB_P_H, 1) != SYM_OK)
        b->status = SYM_ERR_OTHER;
    rat = xb_subs(b, xb_copy(b, eq->rational_part), 3, subv, subx);
    fac = xb_subs(b, xb_copy(b, eq->radical_factor), 3, subv, subx);
    rho = xb_subs(b, xb_copy(b, eq->rho), 3, subv, subx);
    Dx = xb_subs(b, xb_copy(b, eq->D), 3, subv, subx);
    W = xb_subs(b, xb_mul(b, xb_mul(b, xb_parse(b, "2"),
                                    xb_copy(b, eq->D)),
                          xb_add(b, xb_copy(b, eq->U), hx)),
                3, subv, subx);
    rho = xb_expand(b, rho);
    for (i = 0; i < 3; i++)
    {
        sym_free(subv[i]);
        sym_free(subx[i]);
    }
    orb_orbital_clear(eq);
    /* reduced fractions in FLINT: the same up to a constant factor as
       GiNaC's normal form, which the coefficients do not see (monic) */
    if (b->status != SYM_OK)
        bad = orb_err_set(err, "on the orbit: %s", b->msg);
    else
        bad = FRAC_FULL(d->P, d->Pd, rat, "the rational part")
              || FRAC_FULL(d->F, d->F_den, fac, "the radical factor")
              || FRAC_FULL(d->W, d->W_den, W, "2D(U + h)");
    sym_free(rat);
    sym_free(fac);
    d->build_ms = now_ms() - t0;
    t0 = now_ms();
    if (!bad)
        bad = FRAC_FULL(d->lambda1, d->rho_den, rho, "rho")
              || FRAC_FULL(d->D, d->D_den, Dx, "D");
    /* on a polynomial orbit these are polynomials; on a rational one
       their denominators divide powers of g_den (nonzero on the orbit) */
    if (!bad && !orb_derived_rational(d))
        bad = polynomial_parts(d, err);
    if (!bad)
    {
        fmpq_mpoly_mul(d->lambda1W, d->W, d->lambda1, d->full_ctx);
        _orb_derived_add_orbit(d, d->g_deg == 0 ? "lambda1" : "rho",
                               d->lambda1);
        _orb_derived_add_orbit(d, "2D(U + h)", d->W);
    }
    /* the cleared denominators: each irreducible factor must not vanish
       identically on the orbit */
    if (!bad && fmpq_mpoly_factor(fz, d->Pd, d->full_ctx))
    {
        for (i = 0; i < fz->num; i++)
        {
            char name[64];
            snprintf(name, sizeof(name), "denominator factor %ld", i + 1);
            _orb_derived_add_orbit(d, name, fz->poly + i);
        }
    }
    if (!bad && orb_derived_rational(d))
    {
        fmpq_mpoly_struct * den[5] = { d->g_den, d->F_den, d->D_den,
                                       d->W_den, d->rho_den };
        for (i = 0; i < 5; i++)
            add_den_factors(d, den[i]);
    }
    if (!bad)
    {
        /* the four parts and their coefficients */
        orb_polysys_add_orbit_parts(d->sys, d->neq_from, d->P, d->g,
                                    d->g_den, d->full_ctx, "P");
        orb_polysys_add_orbit_parts(d->sys, d->neq_from + 2, d->F, d->g,
                                    d->g_den, d->full_ctx, "F");
        _orb_derive_param_conds(d->sys, d, N,
                                d->g_deg <= 1 ? nname : NULL);
        if (flags & ORB_DERIVE_CIRCULATING)
            _orb_derive_circulating(d, flags);
    }
    d->split_ms = now_ms() - t0;
    sym_free(W); sym_free(rho); sym_free(Dx);
cleanup:
    fmpq_mpoly_factor_clear(fz, d->full_ctx);
    fmpq_mpoly_clear(p0, d->full_ctx);
    fmpq_mpoly_clear(p1, d->full_ctx);
    fmpq_mpoly_clear(t, d->full_ctx);
    fmpq_mpoly_clear(N, d->full_ctx);
    for (i = 0; i < nu + 2; i++)
        sym_free(vars[i]);
    free(vars);
    free(names);
    if (bad)
        orb_derived_clear(d);
    return bad;
}

int orb_derive(orb_derived_t d, const orb_model_t m, const orb_ansatz_t a,
               int flags, orb_err_t err)
{
    if (a->square)
        return _orb_derive_square(d, m, a, flags, err);
    return derive(d, m, a, flags, err);
}
