/*
    direct_circle.c: the conditions for gamma3 = g(gamma1) (the circle
    gamma3 = c the case of a constant g) from (1) directly, as direct.h
    describes, and for gamma3^2 = P(gamma1).  It shares with the first
    route only the symbolic layer and the reduction modulo the orbit; (5),
    U and lambda are not used.
*/
#include <stdio.h>
#include <stdlib.h>
#include "direct.h"
#include "derive.h"
#include "expr_build.h"

static const char * const gname[3] = { "gamma1", "gamma2", "gamma3" };

/* dX/dgamma1 along the orbit of X(gamma1, gamma2, v), and gamma3 when
   t3 is not NULL: dX/dgamma1 + t2 dX/dgamma2 (+ t3 dX/dgamma3) with t2 =
   dgamma2/dgamma1 and t3 = dgamma3/dgamma1 (X not consumed). */
static sym_expr along(xb_t b, const sym_expr X, const sym_expr t2,
                      const sym_expr t3)
{
    sym_expr r = xb_add(b, xb_diff(b, xb_copy(b, X), "gamma1"),
                        xb_mul(b, xb_copy(b, t2),
                               xb_diff(b, xb_copy(b, X), "gamma2")));
    if (t3 != NULL)
        r = xb_add(b, r, xb_mul(b, xb_copy(b, t3),
                                xb_diff(b, xb_copy(b, X), "gamma3")));
    return r;
}

/* d/dt along the orbit of X: v dX/dgamma1 along the orbit plus vdot
   dX/dv (X not consumed). */
static sym_expr dt(xb_t b, const sym_expr X, const sym_expr vdot,
                   const sym_expr t2, const sym_expr t3)
{
    return xb_add(b, xb_mul(b, xb_sym(b, "v"), along(b, X, t2, t3)),
                  xb_mul(b, xb_copy(b, vdot), xb_diff(b, xb_copy(b, X),
                                                       "v")));
}

/* Cross product r = x times y (inputs not consumed). */
static void cross(xb_t b, sym_expr r[3], sym_expr const x[3],
                  sym_expr const y[3])
{
    int i;
    for (i = 0; i < 3; i++)
    {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        r[i] = xb_sub(b, xb_mul(b, xb_copy(b, x[j]), xb_copy(b, y[k])),
                      xb_mul(b, xb_copy(b, x[k]), xb_copy(b, y[j])));
    }
}

static void free3(sym_expr x[3])
{
    int i;
    for (i = 0; i < 3; i++)
        sym_free(x[i]);
}

/* The expression of the polynomial q in the variables vars of ctx. */
static sym_expr poly_expr(xb_t b, const fmpq_mpoly_t q,
                          const sym_expr * vars, const fmpq_mpoly_ctx_t ctx)
{
    sym_expr e = NULL;
    if (b->status == SYM_OK
        && sym_set_fmpq_mpoly(&e, q, vars, fmpq_mpoly_ctx_nvars(ctx), ctx)
           != SYM_OK)
    {
        b->status = SYM_ERR_OTHER;
        snprintf(b->msg, sizeof(b->msg), "%s", sym_last_error());
    }
    return e;
}

/* Sets c[k] to the coefficient of v^k (v the last variable of vctx) in
   the numerator of e as a reduced fraction, k = 0, 1, 2; returns the
   degree of the numerator in v, or -1 with msg set. */
static slong v_coeffs(fmpq_mpoly_struct * c, const sym_expr e,
                      const sym_expr * vars, const fmpq_mpoly_ctx_t vctx,
                      const char * what, char * msg, size_t msglen)
{
    slong nv = fmpq_mpoly_ctx_nvars(vctx), vi = nv - 1, deg = -1;
    ulong k;
    fmpq_mpoly_t n, d;
    fmpq_mpoly_init(n, vctx);
    fmpq_mpoly_init(d, vctx);
    if (sym_get_fmpq_mpoly_frac(n, d, e, vars, nv, vctx) != SYM_OK)
        snprintf(msg, msglen, "%s: %s", what, sym_last_error());
    else
    {
        deg = fmpq_mpoly_degree_si(n, vi, vctx);
        if (deg < 0)
            deg = 0;
        for (k = 0; k < 3; k++)
            fmpq_mpoly_get_coeff_vars_ui(c + k, n, &vi, &k, 1, vctx);
    }
    fmpq_mpoly_clear(n, vctx);
    fmpq_mpoly_clear(d, vctx);
    return deg;
}

int vfy_direct_circle(orb_polysys_t S, slong nu, const char * const * names,
                      const char * V, const char * const * l,
                      slong nknown, const char * const * known,
                      const fmpq * values, char * msg, size_t msglen)
{
    return vfy_direct_orbit(S, nu, names, V, l, "c", nknown, known, values,
                            msg, msglen);
}

/* Appends the coefficients in gamma1 of the four parts of p (in fctx:
   unknowns, gamma1, gamma2, gamma3) modulo gamma3^2 = P, gamma2^2 = 1 -
   gamma1^2 - P, with origins "STEM00" ... "STEM11". */
static void add_parts_sq(orb_polysys_t S, const fmpq_mpoly_t p,
                         const fmpq_mpoly_t P, const fmpq_mpoly_ctx_t fctx,
                         const char * stem)
{
    static const char * const suffix[4] = { "00", "10", "01", "11" };
    fmpq_mpoly_struct q[4];
    char origin[48];
    int k;
    for (k = 0; k < 4; k++)
        fmpq_mpoly_init(q + k, fctx);
    orb_reduce_orbit_sq(q, p, P, fctx);
    for (k = 0; k < 4; k++)
    {
        snprintf(origin, sizeof(origin), "%s%s", stem, suffix[k]);
        orb_polysys_add_coeffs(S, q + k, fctx, -1, origin);
        fmpq_mpoly_clear(q + k, fctx);
    }
}

/* The direct route on gamma3 = g (square = 0) or gamma3^2 = g (square =
   1, gamma3 then a variable of the fractions, reduced at the end), for
   both signs of gamma1dot (oneway = 0) or for one (oneway = 1).  When vel
   is not NULL, vel[2i] and vel[2i + 1] (in octx, whose variables are
   those of the fractions: unknowns, gamma1, gamma2, gamma3) are set to
   the even and odd parts E, O of Euler equation i + 1 before any
   reduction: times a denominator free of v it reads E + O v = 0. */
static int direct(orb_polysys_t S, slong nu, const char * const * names,
                  const char * V, const char * const * l, const char * gtext,
                  int square, int oneway, slong nknown,
                  const char * const * known, const fmpq * values,
                  char * msg, size_t msglen, fmpq_mpoly_struct * vel,
                  const fmpq_mpoly_ctx_struct * octx)
{
    xb_t b;
    sym_expr * kv = malloc(sizeof(sym_expr) * (nknown + 1));
    sym_expr * kx = malloc(sizeof(sym_expr) * (nknown + 1));
    sym_expr * fv = malloc(sizeof(sym_expr) * (nu + 4));
    slong * map = malloc(sizeof(slong) * (nu + 4));
    slong nf = nu + 2 + (square != 0);  /* unknowns, gamma1, gamma2(, 3) */
    sym_expr Vx, lx[3], gV[3], Lm[3][3], g[3], I[3], w[3], M[3], t1[3],
             t2[3], t3[3], t4[3], T[3], N[3], cx, gpx, g3, D, psid, En, G,
             vdot, Px = NULL;
    fmpq_mpoly_ctx_t fctx, vctx;
    fmpq_mpoly_t p, Gn, Gd, gp, gd;
    fmpq_mpoly_struct r[3];
    slong i, j;
    int bad = 0;

    if (msglen > 0)
        msg[0] = '\0';
    orb_polysys_init(S, nu, names);
    xb_init(b);
    for (i = 0; i < nknown; i++)
    {
        kv[i] = xb_sym(b, known[i]);
        kx[i] = NULL;
        if (sym_set_fmpq(kx + i, values + i) != SYM_OK)
            b->status = SYM_ERR_OTHER;
    }
    /* the orbit gamma3 = g(gamma1), g' = dg/dgamma1; on gamma3^2 = g,
       gamma3 stays a symbol and gamma3' = g'/(2 gamma3) */
    g3 = xb_sym(b, "gamma3");
    cx = xb_subs(b, xb_parse(b, "%s", gtext), nknown, kv, kx);
    gpx = xb_diff(b, xb_copy(b, cx), "gamma1");
    if (square)
    {
        Px = cx;
        cx = xb_copy(b, g3);
        gpx = xb_div(b, gpx, xb_mul(b, xb_parse(b, "2"), xb_copy(b, g3)));
    }
    /* the model in R^3, then on the circle */
    Vx = xb_subs(b, xb_parse(b, "%s", V), nknown, kv, kx);
    for (i = 0; i < 3; i++)
        lx[i] = xb_subs(b, xb_parse(b, "%s", l[i]), nknown, kv, kx);
    for (j = 0; j < 3; j++)
    {
        gV[j] = xb_subs(b, xb_diff(b, xb_copy(b, Vx), gname[j]), 1, &g3,
                        &cx);
        for (i = 0; i < 3; i++)
            Lm[i][j] = xb_subs(b, xb_diff(b, xb_copy(b, lx[i]), gname[j]),
                               1, &g3, &cx);
    }
    Vx = xb_subs(b, Vx, 1, &g3, &cx);
    for (i = 0; i < 3; i++)
    {
        lx[i] = xb_subs(b, lx[i], 1, &g3, &cx);
        I[i] = xb_subs(b, xb_parse(b, "%c", "ABC"[i]), nknown, kv, kx);
    }
    g[0] = xb_sym(b, "gamma1");
    g[1] = xb_sym(b, "gamma2");
    g[2] = xb_copy(b, cx);
    /* the tangent T = dgamma/dgamma1 = (1, -(gamma1 + g g')/gamma2, g');
       gamma' = v T with v = gamma1dot, and gamma x N = T for N = T x gamma
       (|gamma| = 1, gamma.T = 0), so the Poisson equations gamma' = gamma x
       omega hold with omega = psidot gamma + v N; psidot from the cyclic
       integral f = (I omega + l).gamma (for the circle N is (0, 0,
       1/gamma2) plus a multiple of gamma: the same omega) */
    T[0] = xb_parse(b, "1");
    T[1] = xb_div(b, xb_neg(b, xb_add(b, xb_sym(b, "gamma1"),
                  xb_mul(b, xb_copy(b, cx), xb_copy(b, gpx)))),
                  xb_sym(b, "gamma2"));
    T[2] = xb_copy(b, gpx);
    cross(b, N, T, g);
    D = xb_add(b, xb_add(b, xb_mul(b, xb_copy(b, I[0]), xb_parse(b,
               "gamma1^2")), xb_mul(b, xb_copy(b, I[1]), xb_parse(b,
               "gamma2^2"))), xb_mul(b, xb_copy(b, I[2]),
               xb_pow_si(b, xb_copy(b, cx), 2)));
    psid = xb_subs(b, xb_parse(b, "f"), nknown, kv, kx);
    for (i = 0; i < 3; i++)
        psid = xb_sub(b, psid, xb_mul(b, xb_add(b, xb_copy(b, lx[i]),
                      xb_mul(b, xb_mul(b, xb_sym(b, "v"), xb_copy(b, N[i])),
                             xb_copy(b, I[i]))), xb_copy(b, g[i])));
    psid = xb_div(b, psid, xb_copy(b, D));
    for (i = 0; i < 3; i++)
        w[i] = xb_add(b, xb_mul(b, xb_copy(b, psid), xb_copy(b, g[i])),
                      xb_mul(b, xb_sym(b, "v"), xb_copy(b, N[i])));
    /* gamma1dot^2 = G from the energy integral 1/2 omega.I omega + V = h */
    En = xb_sub(b, xb_copy(b, Vx), xb_subs(b, xb_parse(b, "h"), nknown, kv,
                                           kx));
    for (i = 0; i < 3; i++)
        En = xb_add(b, En, xb_mul(b, xb_parse(b, "1/2"), xb_mul(b,
                    xb_copy(b, I[i]), xb_pow_si(b, xb_copy(b, w[i]), 2))));
    /* fractions in (unknowns, gamma1, gamma2, v): reduced, so the same up
       to constant factors as GiNaC's normal form, which the monic
       coefficients do not see */
    for (i = 0; i < nu; i++)
        fv[i] = xb_sym(b, names[i]);
    fv[nu] = xb_sym(b, "gamma1");
    fv[nu + 1] = xb_sym(b, "gamma2");
    if (square)
        fv[nu + 2] = xb_sym(b, "gamma3");
    fv[nf] = xb_sym(b, "v");
    fmpq_mpoly_ctx_init(fctx, nf, ORD_LEX);
    fmpq_mpoly_ctx_init(vctx, nf + 1, ORD_LEX);
    fmpq_mpoly_init(p, fctx);
    fmpq_mpoly_init(gp, fctx);
    fmpq_mpoly_init(gd, fctx);
    if (b->status == SYM_OK
        && sym_get_fmpq_mpoly_frac(gp, gd, square ? Px : cx, fv, nf, fctx)
           != SYM_OK)
    {
        snprintf(msg, msglen, "the orbit: %s", sym_last_error());
        bad = 1;
    }
    fmpq_mpoly_init(Gn, vctx);
    fmpq_mpoly_init(Gd, vctx);
    for (i = 0; i < 3; i++)
        fmpq_mpoly_init(r + i, vctx);
    for (i = 0; i < nf; i++)
        map[i] = i;
    map[nf] = -1;               /* v does not occur */
    G = NULL;
    if (b->status == SYM_OK && !bad)
    {
        /* gamma1dot^2 = G = -r0/r2 from the energy r0 + r1 v + r2 v^2 */
        if (v_coeffs(r, En, fv, vctx, "the energy", msg, msglen) != 2
            || !fmpq_mpoly_is_zero(r + 1, vctx))
        {
            if (msg[0] == '\0')
                snprintf(msg, msglen, "the energy is not even and"
                         " quadratic in gamma1dot");
            bad = 1;
        }
        else
        {
            fmpq_mpoly_neg(Gn, r, vctx);
            fmpq_mpoly_gcd(Gd, Gn, r + 2, vctx);
            fmpq_mpoly_div(Gn, Gn, Gd, vctx);
            fmpq_mpoly_div(Gd, r + 2, Gd, vctx);
            G = xb_div(b, poly_expr(b, Gn, fv, vctx),
                       poly_expr(b, Gd, fv, vctx));
        }
    }
    sym_free(En);
    vdot = xb_mul(b, xb_parse(b, "1/2"), along(b, G, T[1],
                                               square ? gpx : NULL));
    /* the Euler equations: I omega' = (I omega + l) x omega
       - L (gamma x omega) + (L^T omega) x gamma + gamma x grad V */
    for (i = 0; i < 3; i++)
        M[i] = xb_add(b, xb_mul(b, xb_copy(b, I[i]), xb_copy(b, w[i])),
                      xb_copy(b, lx[i]));
    cross(b, t1, M, w);
    cross(b, t2, g, w);
    for (i = 0; i < 3; i++)
    {
        t3[i] = xb_parse(b, "0");
        t4[i] = xb_parse(b, "0");
        for (j = 0; j < 3; j++)
        {
            t3[i] = xb_add(b, t3[i], xb_mul(b, xb_copy(b, Lm[i][j]),
                                            xb_copy(b, t2[j])));
            t4[i] = xb_add(b, t4[i], xb_mul(b, xb_copy(b, Lm[j][i]),
                                            xb_copy(b, w[j])));
        }
    }
    free3(t2);
    cross(b, t2, t4, g);        /* (L^T omega) x gamma */
    free3(t4);
    cross(b, t4, g, gV);        /* gamma x grad V */
    for (i = 0; i < 3 && !bad; i++)
    {
        sym_expr res = xb_sub(b, xb_mul(b, xb_copy(b, I[i]),
                                        dt(b, w[i], vdot, T[1],
                                           square ? gpx : NULL)),
            xb_add(b, xb_add(b, xb_sub(b, xb_copy(b, t1[i]),
                   xb_copy(b, t3[i])), xb_copy(b, t2[i])),
                   xb_copy(b, t4[i])));
        char what[16];
        int k;
        snprintf(what, sizeof(what), "Euler %ld", i + 1);
        if (b->status != SYM_OK
            || v_coeffs(r, res, fv, vctx, what, msg, msglen) < 0)
            bad = 1;
        sym_free(res);
        /* even: the numerator of r0 + r2 G reduced; odd: r1 */
        if (!bad)
        {
            fmpq_mpoly_mul(r, r, Gd, vctx);
            fmpq_mpoly_mul(r + 2, r + 2, Gn, vctx);
            fmpq_mpoly_add(r, r, r + 2, vctx);
        }
        if (!bad && vel != NULL)
        {
            fmpq_mpoly_compose_fmpq_mpoly_gen(vel + 2 * i, r, map, vctx,
                                              octx);
            fmpq_mpoly_mul(r + 2, r + 1, Gd, vctx);
            fmpq_mpoly_compose_fmpq_mpoly_gen(vel + 2 * i + 1, r + 2, map,
                                              vctx, octx);
        }
        if (!bad && oneway)
        {
            /* one sign of v: (r0 Gd + r2 Gn)^2 - r1^2 Gn Gd */
            fmpq_mpoly_mul(r, r, r, vctx);
            fmpq_mpoly_mul(r + 1, r + 1, r + 1, vctx);
            fmpq_mpoly_mul(r + 1, r + 1, Gn, vctx);
            fmpq_mpoly_mul(r + 1, r + 1, Gd, vctx);
            fmpq_mpoly_sub(r, r, r + 1, vctx);
        }
        if (!bad)
        {
            fmpq_mpoly_gcd(r + 2, r, Gd, vctx);
            fmpq_mpoly_div(r, r, r + 2, vctx);
        }
        for (k = 0; k < (oneway ? 1 : 2) && !bad; k++)
        {
            fmpq_mpoly_compose_fmpq_mpoly_gen(p, r + k, map, vctx, fctx);
            snprintf(what, sizeof(what), "E%ld%s/", i + 1,
                     oneway ? "oneway" : k ? "odd" : "even");
            if (square)
                add_parts_sq(S, p, gp, fctx, what);
            else
                orb_polysys_add_orbit_parts(S, NULL, p, gp, gd, fctx, what);
        }
    }
    if (b->status != SYM_OK && !bad)
    {
        bad = 1;
        snprintf(msg, msglen, "direct route: %s", b->msg);
    }
    fmpq_mpoly_clear(p, fctx);
    fmpq_mpoly_clear(gp, fctx);
    fmpq_mpoly_clear(gd, fctx);
    fmpq_mpoly_clear(Gn, vctx);
    fmpq_mpoly_clear(Gd, vctx);
    for (i = 0; i < 3; i++)
        fmpq_mpoly_clear(r + i, vctx);
    fmpq_mpoly_ctx_clear(fctx);
    fmpq_mpoly_ctx_clear(vctx);
    for (i = 0; i <= nf; i++)
        sym_free(fv[i]);
    for (i = 0; i < nknown; i++)
    {
        sym_free(kv[i]);
        sym_free(kx[i]);
    }
    free(kv); free(kx); free(fv); free(map);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            sym_free(Lm[i][j]);
    free3(lx); free3(gV); free3(g); free3(I); free3(w); free3(M);
    free3(t1); free3(t2); free3(t3); free3(t4); free3(T); free3(N);
    sym_free(cx); sym_free(gpx); sym_free(g3); sym_free(Px); sym_free(D);
    sym_free(psid); sym_free(G);
    sym_free(vdot); sym_free(Vx);
    if (bad)
        orb_polysys_clear(S);
    return bad;
}

int vfy_direct_orbit(orb_polysys_t S, slong nu, const char * const * names,
                     const char * V, const char * const * l,
                     const char * gtext, slong nknown,
                     const char * const * known, const fmpq * values,
                     char * msg, size_t msglen)
{
    return direct(S, nu, names, V, l, gtext, 0, 0, nknown, known, values,
                  msg, msglen, NULL, NULL);
}

int vfy_direct_orbit_sq(orb_polysys_t S, slong nu,
                        const char * const * names, const char * V,
                        const char * const * l, const char * ptext,
                        slong nknown, const char * const * known,
                        const fmpq * values, char * msg, size_t msglen)
{
    return direct(S, nu, names, V, l, ptext, 1, 0, nknown, known, values,
                  msg, msglen, NULL, NULL);
}

int vfy_direct_oneway(orb_polysys_t S, slong nu, const char * const * names,
                      const char * V, const char * const * l,
                      const char * gtext, int square, slong nknown,
                      const char * const * known, const fmpq * values,
                      char * msg, size_t msglen)
{
    return direct(S, nu, names, V, l, gtext, square, 1, nknown, known,
                  values, msg, msglen, NULL, NULL);
}

/* direct() for the ansatz a on the model m, the values known to both
   put in. */
static int direct_ansatz(orb_polysys_t S, slong nu,
                         const char * const * names, const orb_model_t m,
                         const orb_ansatz_t a, int oneway, char * msg,
                         size_t msglen, fmpq_mpoly_struct * vel,
                         const fmpq_mpoly_ctx_struct * octx)
{
    const char ** kn = malloc(sizeof(char *)
                              * (ORB_NPARAMS_MAX + a->nconst + 1));
    fmpq * kv = malloc(sizeof(fmpq) * (ORB_NPARAMS_MAX + a->nconst + 1));
    slong nk = orb_ansatz_known_list(kn, kv, m, a);
    int bad = direct(S, nu, names, m->V, (const char * const *) m->l,
                     a->rhs, a->square, oneway, nk, kn, kv, msg, msglen,
                     vel, octx);
    free(kn);
    free(kv);
    return bad;
}

int vfy_direct_ansatz(orb_polysys_t S, slong nu, const char * const * names,
                      const orb_model_t m, const orb_ansatz_t a, int oneway,
                      char * msg, size_t msglen)
{
    return direct_ansatz(S, nu, names, m, a, oneway, msg, msglen, NULL,
                         NULL);
}

int vfy_direct_velocity(orb_polysys_t S, fmpq_mpoly_struct * EO,
                        const fmpq_mpoly_ctx_t ctx, slong nu,
                        const char * const * names, const orb_model_t m,
                        const orb_ansatz_t a, char * msg, size_t msglen)
{
    if (fmpq_mpoly_ctx_nvars(ctx) != nu + 2 + (a->square != 0))
    {
        snprintf(msg, msglen, "the context has %ld variables, not the"
                 " unknowns and gamma", (long) fmpq_mpoly_ctx_nvars(ctx));
        return 1;
    }
    return direct_ansatz(S, nu, names, m, a, 1, msg, msglen, EO, ctx);
}

int vfy_direct_on_circ(const orb_branch_t b, const orb_polysys_t D1,
                       const orb_derived_t d)
{
    slong nu = d->sys->nvars, nc = d->circ->nvars, k;
    slong * map = malloc(sizeof(slong) * (nu > 0 ? nu : 1));
    fmpq_mpoly_struct * e;
    int szero = nc > nu, ok;
    for (k = nu; k < nc && szero; k++)
    {
        slong ri = orb_branch_rel_index(b, k);
        szero = ri >= 0 && fmpq_mpoly_is_zero(b->rel_num->p + ri,
                                              d->circ->ctx);
    }
    if (szero)
    {
        free(map);
        return -1;
    }
    for (k = 0; k < nu; k++)
        map[k] = k;
    e = malloc(sizeof(fmpq_mpoly_struct) * (D1->neqs > 0 ? D1->neqs : 1));
    for (k = 0; k < D1->neqs; k++)
    {
        fmpq_mpoly_init(e + k, d->circ->ctx);
        fmpq_mpoly_compose_fmpq_mpoly_gen(e + k, D1->eqs + k, map, D1->ctx,
                                          d->circ->ctx);
    }
    ok = orb_branch_check(b, e, D1->neqs, d->circ->ctx);
    for (k = 0; k < D1->neqs; k++)
        fmpq_mpoly_clear(e + k, d->circ->ctx);
    free(e);
    free(map);
    return ok;
}
