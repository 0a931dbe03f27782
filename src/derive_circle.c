/*
    derive_circle.c: the coefficient system of the ansatz gamma3 = c.
    derive.h explains why each split keeps every solution.
*/
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "derive.h"
#include "expr_build.h"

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

void orb_derived_clear(orb_derived_t d)
{
    slong i;
    for (i = 0; i < d->norbit; i++)
    {
        free(d->orbit[i].name);
        fmpq_mpoly_clear(d->orbit[i].poly, d->full_ctx);
    }
    free(d->orbit);
    fmpq_mpoly_clear(d->P, d->full_ctx);
    fmpq_mpoly_clear(d->Pd, d->full_ctx);
    fmpq_mpoly_clear(d->F, d->full_ctx);
    fmpq_mpoly_clear(d->D, d->full_ctx);
    fmpq_mpoly_clear(d->W, d->full_ctx);
    fmpq_mpoly_clear(d->lambda1, d->full_ctx);
    fmpq_mpoly_clear(d->lambda1W, d->full_ctx);
    fmpq_mpoly_ctx_clear(d->full_ctx);
    orb_polysys_clear(d->sys);
    orb_polysys_clear(d->circ);
    fmpq_clear(d->c_value);
}

/* Adds an orbit condition (copied). */
static void add_orbit(orb_derived_t d, const char * name,
                      const fmpq_mpoly_t p)
{
    d->orbit = realloc(d->orbit, sizeof(orb_orbit_cond_struct)
                       * (d->norbit + 1));
    d->orbit[d->norbit].name = dup_str(name);
    fmpq_mpoly_init(d->orbit[d->norbit].poly, d->full_ctx);
    fmpq_mpoly_set(d->orbit[d->norbit].poly, p, d->full_ctx);
    d->norbit++;
}

/* Sets p to the polynomial of e in the variables of d->full_ctx. */
static int to_full(fmpq_mpoly_t p, const sym_expr e, const sym_expr * vars,
                   const orb_derived_t d, const char * what, orb_err_t err)
{
    if (sym_get_fmpq_mpoly(p, e, vars, d->full_ctx->zctx->minfo->nvars,
                           d->full_ctx) != SYM_OK)
        return orb_err_set(err, "%s is not polynomial: %s", what,
                           sym_last_error());
    return 0;
}

/* Records in S the parameter-only nonzero conditions: the moments of
   inertia and 1 - c^2 (c^2 = 1 makes the circle a point), for unknowns. */
static void parameter_conditions(orb_polysys_t S)
{
    static const char * const abc[3] = { "A", "B", "C" };
    fmpq_mpoly_t p;
    slong i, v;
    fmpq_mpoly_init(p, S->ctx);
    for (i = 0; i < 3; i++)
        if ((v = orb_polysys_var(S, abc[i])) >= 0)
        {
            fmpq_mpoly_gen(p, v, S->ctx);
            orb_polysys_add_nonzero(S, p, abc[i]);
        }
    if ((v = orb_polysys_var(S, "c")) >= 0)
    {
        fmpq_mpoly_gen(p, v, S->ctx);
        fmpq_mpoly_mul(p, p, p, S->ctx);
        fmpq_mpoly_neg(p, p, S->ctx);
        fmpq_mpoly_add_si(p, p, 1, S->ctx);
        orb_polysys_add_nonzero(S, p, "1 - c^2");
    }
    fmpq_mpoly_clear(p, S->ctx);
}

/* Fills d->circ, the circulating case of derive.h: the coefficients of
   Pn D W + Pd lambda1 S F and of S^2 - lambda1 W on the circle, with
   S = r0 + r1 g1 + r2 g1^2 + r3 g1^3 + gamma2 (t0 + t1 g1 + t2 g1^2). */
static void circulating_system(orb_derived_struct * d, slong cvar)
{
    slong nu = d->sys->nvars, nc = nu + 9, i, k;
    slong * map = malloc(sizeof(slong) * (nu + 2));
    fmpq_mpoly_ctx_t cctx;
    fmpq_mpoly_t P, Pd, F, D, W, L, S, t, u, p0, p1;
    fmpq_mpoly_struct * in[6] = { d->P, d->Pd, d->F, d->D, d->W, d->lambda1 };
    fmpq_mpoly_struct * out[6];

    fmpq_mpoly_ctx_init(cctx, nc, ORD_LEX);
    for (i = 0; i < nu; i++)
        map[i] = i;
    map[nu] = nu + 7;           /* gamma1 */
    map[nu + 1] = nu + 8;       /* gamma2 */
    fmpq_mpoly_init(P, cctx); fmpq_mpoly_init(Pd, cctx);
    fmpq_mpoly_init(F, cctx); fmpq_mpoly_init(D, cctx);
    fmpq_mpoly_init(W, cctx); fmpq_mpoly_init(L, cctx);
    fmpq_mpoly_init(S, cctx); fmpq_mpoly_init(t, cctx);
    fmpq_mpoly_init(u, cctx); fmpq_mpoly_init(p0, cctx);
    fmpq_mpoly_init(p1, cctx);
    out[0] = P; out[1] = Pd; out[2] = F; out[3] = D; out[4] = W; out[5] = L;
    for (i = 0; i < 6; i++)
        fmpq_mpoly_compose_fmpq_mpoly_gen(out[i], in[i], map, d->full_ctx,
                                          cctx);
    /* S */
    fmpq_mpoly_zero(S, cctx);
    for (k = 0; k < 7; k++)
    {
        fmpq_mpoly_gen(t, nu + k, cctx);
        if (k >= 4)
        {
            fmpq_mpoly_gen(u, nu + 8, cctx);
            fmpq_mpoly_mul(t, t, u, cctx);
        }
        fmpq_mpoly_gen(u, nu + 7, cctx);
        fmpq_mpoly_pow_ui(u, u, k >= 4 ? k - 4 : k, cctx);
        fmpq_mpoly_mul(t, t, u, cctx);
        fmpq_mpoly_add(S, S, t, cctx);
    }
    /* Pn D W + Pd lambda1 S F */
    fmpq_mpoly_mul(t, P, D, cctx);
    fmpq_mpoly_mul(t, t, W, cctx);
    fmpq_mpoly_mul(u, Pd, L, cctx);
    fmpq_mpoly_mul(u, u, S, cctx);
    fmpq_mpoly_mul(u, u, F, cctx);
    fmpq_mpoly_add(t, t, u, cctx);
    orb_reduce_circle(p0, p1, t, cvar, d->c_value, cctx);
    orb_polysys_add_coeffs(d->circ, p0, cctx, -1, "E0");
    orb_polysys_add_coeffs(d->circ, p1, cctx, -1, "E1");
    /* S^2 - lambda1 W */
    fmpq_mpoly_mul(t, S, S, cctx);
    fmpq_mpoly_mul(u, L, W, cctx);
    fmpq_mpoly_sub(t, t, u, cctx);
    orb_reduce_circle(p0, p1, t, cvar, d->c_value, cctx);
    orb_polysys_add_coeffs(d->circ, p0, cctx, -1, "S0");
    orb_polysys_add_coeffs(d->circ, p1, cctx, -1, "S1");
    for (i = 0; i < 6; i++)
        fmpq_mpoly_clear(out[i], cctx);
    fmpq_mpoly_clear(S, cctx); fmpq_mpoly_clear(t, cctx);
    fmpq_mpoly_clear(u, cctx); fmpq_mpoly_clear(p0, cctx);
    fmpq_mpoly_clear(p1, cctx);
    fmpq_mpoly_ctx_clear(cctx);
    free(map);
}

/* Sets occurs[i] to 1 for the parameters that occur in V or l of m. */
static void occurring(int * occurs, const orb_model_t m)
{
    const char * texts[4];
    int i, k;
    texts[0] = m->V;
    texts[1] = m->l[0];
    texts[2] = m->l[1];
    texts[3] = m->l[2];
    for (i = 0; i < ORB_NPARAMS; i++)
        occurs[i] = 0;
    for (k = 0; k < 4; k++)
    {
        sym_expr e = NULL;
        char ** nm;
        size_t n, j;
        if (sym_parse(&e, texts[k]) != SYM_OK)
            continue;
        if (sym_symbols(&nm, &n, e) == SYM_OK)
        {
            for (j = 0; j < n; j++)
                if ((i = orb_param_index(nm[j])) >= 0)
                    occurs[i] = 1;
            sym_names_free(nm, n);
        }
        sym_free(e);
    }
}

/* Names of the parameters that m leaves unknown, in the fixed order:
   A, B, C, f, h, c, and those occurring in V or l (a parameter the model
   does not use is not an unknown of the system); returns their number. */
static slong unknown_names(const char ** names, const orb_model_t m)
{
    int occurs[ORB_NPARAMS];
    slong n = 0;
    int i;
    occurring(occurs, m);
    for (i = 0; i < ORB_NPARAMS; i++)
        if (!m->known[i] && (occurs[i] || i <= ORB_P_C || i >= ORB_P_F))
            names[n++] = orb_param_names[i];
    return n;
}

/* Refuses degenerate given values: a zero moment of inertia, c^2 = 1. */
static int check_values(const orb_model_t m, orb_err_t err)
{
    int i;
    for (i = ORB_P_A; i <= ORB_P_C; i++)
        if (m->known[i] && fmpq_sgn(m->value + i) <= 0)
            return orb_err_set(err, "%s = %s: a moment of inertia must be"
                               " positive", orb_param_names[i], m->text[i]);
    if (m->known[ORB_P_CC])
    {
        fmpq_t t;
        int bad;
        fmpq_init(t);
        fmpq_mul(t, m->value + ORB_P_CC, m->value + ORB_P_CC);
        bad = fmpq_cmp_ui(t, 1) >= 0;
        fmpq_clear(t);
        if (bad)
            return orb_err_set(err, "c = %s: degenerate, |c| >= 1 leaves no"
                               " circle gamma3 = c on the sphere (c^2 = 1"
                               " is a point)", m->text[ORB_P_CC]);
    }
    return 0;
}

/* The work of orb_derive_circle. */
static int derive_circle(orb_derived_struct * d, const orb_model_t m,
                         int flags, orb_err_t err)
{
    const char * names[ORB_NPARAMS + 9];
    slong nu = unknown_names(names, m), i, cvar;
    sym_expr vars[ORB_NPARAMS + 2], subv[3], subx[3];
    sym_expr rat, fac, W, lam1, Dx, Pn, Pd, Fn, Fd, hx;
    orb_orbital_t eq;
    fmpq_mpoly_t p0, p1, t;
    fmpq_mpoly_factor_t fz;
    double t0 = now_ms();
    xb_t b;
    int bad = 0;

    memset(d, 0, sizeof(*d));
    fmpq_init(d->c_value);
    orb_polysys_init(d->sys, nu, names);
    names[nu] = "r0"; names[nu + 1] = "r1"; names[nu + 2] = "r2";
    names[nu + 3] = "r3"; names[nu + 4] = "t0"; names[nu + 5] = "t1";
    names[nu + 6] = "t2";
    orb_polysys_init(d->circ, nu + 7, names);
    names[nu] = ORB_GAMMA1;
    names[nu + 1] = ORB_GAMMA2;
    fmpq_mpoly_ctx_init(d->full_ctx, nu + 2, ORD_LEX);
    fmpq_mpoly_init(d->P, d->full_ctx);
    fmpq_mpoly_init(d->Pd, d->full_ctx);
    fmpq_mpoly_init(d->F, d->full_ctx);
    fmpq_mpoly_init(d->D, d->full_ctx);
    fmpq_mpoly_init(d->W, d->full_ctx);
    fmpq_mpoly_init(d->lambda1, d->full_ctx);
    fmpq_mpoly_init(d->lambda1W, d->full_ctx);
    d->c_known = m->known[ORB_P_CC];
    if (d->c_known)
        fmpq_set(d->c_value, m->value + ORB_P_CC);
    if (check_values(m, err) || orb_orbital_build(eq, m, ORB_U_ROUTH, err))
    {
        orb_derived_clear(d);
        return 1;
    }

    /* on the orbit: gamma3 = c, gamma3' = gamma3'' = 0 */
    xb_init(b);
    subv[0] = xb_sym(b, ORB_GAMMA3);
    subv[1] = xb_sym(b, ORB_G3P);
    subv[2] = xb_sym(b, ORB_G3PP);
    subx[0] = NULL;
    if (d->c_known)
        sym_set_fmpq(subx, d->c_value);
    else
        subx[0] = xb_sym(b, "c");
    hx = NULL;
    if (orb_model_param_expr(&hx, m, ORB_P_H, 1) != SYM_OK)
        b->status = SYM_ERR_OTHER;
    subx[1] = xb_parse(b, "0");
    subx[2] = xb_parse(b, "0");
    rat = xb_subs(b, xb_copy(b, eq->rational_part), 3, subv, subx);
    fac = xb_subs(b, xb_copy(b, eq->radical_factor), 3, subv, subx);
    lam1 = xb_subs(b, xb_copy(b, eq->lambda1), 3, subv, subx);
    Dx = xb_subs(b, xb_copy(b, eq->D), 3, subv, subx);
    W = xb_subs(b, xb_mul(b, xb_mul(b, xb_parse(b, "2"),
                                    xb_copy(b, eq->D)),
                          xb_add(b, xb_copy(b, eq->U), hx)),
                3, subv, subx);
    W = xb_normal(b, W);
    for (i = 0; i < 3; i++)
    {
        sym_free(subv[i]);
        sym_free(subx[i]);
    }
    orb_orbital_clear(eq);
    Pn = Pd = Fn = Fd = NULL;
    if (b->status == SYM_OK
        && (sym_numer_denom(&Pn, &Pd, rat) != SYM_OK
            || sym_numer_denom(&Fn, &Fd, fac) != SYM_OK))
        orb_err_set(err, "normal form: %s", sym_last_error()), bad = 1;
    sym_free(rat);
    sym_free(fac);
    d->build_ms = now_ms() - t0;
    t0 = now_ms();
    for (i = 0; i < nu + 2; i++)
        sym_symbol(vars + i, names[i]);
    if (b->status != SYM_OK && !bad)
        bad = orb_err_set(err, "on the orbit: %s", b->msg);

    fmpq_mpoly_init(p0, d->full_ctx);
    fmpq_mpoly_init(p1, d->full_ctx);
    fmpq_mpoly_init(t, d->full_ctx);
    fmpq_mpoly_factor_init(fz, d->full_ctx);
    cvar = d->c_known ? -1 : orb_polysys_var(d->sys, "c");
    if (!bad)
        bad = to_full(d->P, Pn, vars, d, "the rational part", err)
              || to_full(d->F, Fn, vars, d, "the radical factor", err)
              || to_full(d->W, W, vars, d, "2D(U + h)", err)
              || to_full(d->lambda1, lam1, vars, d, "lambda1", err)
              || to_full(d->D, Dx, vars, d, "D", err)
              || to_full(t, Fd, vars, d, "the radical factor", err);
    /* the radical factor is a polynomial: its denominator is a number */
    if (!bad && !fmpq_mpoly_is_fmpq(t, d->full_ctx))
        bad = orb_err_set(err, "the radical factor of (5) has a"
                          " non-constant denominator");
    if (!bad)
        fmpq_mpoly_div(d->F, d->F, t, d->full_ctx);
    if (!bad)
    {
        fmpq_mpoly_mul(d->lambda1W, d->W, d->lambda1, d->full_ctx);
        add_orbit(d, "lambda1", d->lambda1);
        add_orbit(d, "2D(U + h)", d->W);
        /* the cleared denominators: each irreducible factor must not
           vanish identically on the orbit */
        bad = to_full(d->Pd, Pd, vars, d, "the denominator", err);
    }
    if (!bad && fmpq_mpoly_factor(fz, d->Pd, d->full_ctx))
    {
        for (i = 0; i < fz->num; i++)
        {
            char name[64];
            snprintf(name, sizeof(name), "denominator factor %ld", i + 1);
            add_orbit(d, name, fz->poly + i);
        }
    }
    if (!bad)
    {
        /* the four parts and their coefficients */
        orb_reduce_circle(p0, p1, d->P, cvar, d->c_value, d->full_ctx);
        d->neq_from[0] = orb_polysys_add_coeffs(d->sys, p0, d->full_ctx,
                                                -1, "P0");
        d->neq_from[1] = orb_polysys_add_coeffs(d->sys, p1, d->full_ctx,
                                                -1, "P1");
        orb_reduce_circle(p0, p1, d->F, cvar, d->c_value, d->full_ctx);
        d->neq_from[2] = orb_polysys_add_coeffs(d->sys, p0, d->full_ctx,
                                                -1, "F0");
        d->neq_from[3] = orb_polysys_add_coeffs(d->sys, p1, d->full_ctx,
                                                -1, "F1");
        parameter_conditions(d->sys);
        if (flags & ORB_DERIVE_CIRCULATING)
        {
            circulating_system(d, cvar);
            parameter_conditions(d->circ);
        }
    }
    d->split_ms = now_ms() - t0;
    fmpq_mpoly_factor_clear(fz, d->full_ctx);
    fmpq_mpoly_clear(p0, d->full_ctx);
    fmpq_mpoly_clear(p1, d->full_ctx);
    fmpq_mpoly_clear(t, d->full_ctx);
    for (i = 0; i < nu + 2; i++)
        sym_free(vars[i]);
    sym_free(W); sym_free(lam1); sym_free(Dx);
    sym_free(Pn); sym_free(Pd); sym_free(Fn); sym_free(Fd);
    if (bad)
        orb_derived_clear(d);
    return bad;
}

int orb_derive_circle(orb_derived_t d, const orb_model_t m, int flags,
                      orb_err_t err)
{
    return derive_circle(d, m, flags, err);
}
