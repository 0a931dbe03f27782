/* certify_orbit.c: statement 6, the Euler equations of (1) along the
   orbit.

   On the circle gamma3 = c, with v = gamma1dot and gamma1dot^2 = G(gamma1)
   (statement 4): omega = psidot gamma + (0, 0, v/gamma2), psidot = (f -
   l.gamma - C c v/gamma2)/D, D = gamma.I gamma; along the motion d/dt =
   v (d/dgamma1 - gamma1/gamma2 d/dgamma2) + vdot d/dv with vdot = G'/2.
   The residual of I omega' = (I omega + l) x omega - L (gamma x omega) +
   (L^T omega) x gamma + gamma x grad V, and of the energy 1/2 omega.I
   omega + V - h, is built once symbolically (exact rationals for the
   parameters) and evaluated in Arb at sample points of the motion. */
#include <stdlib.h>
#include <string.h>
#include "certify.h"
#include "classify.h"
#include "expr_build.h"

#define NSAMPLES 20
#define NRES 4

static const char * const gname[3] = { "gamma1", "gamma2", "gamma3" };

/* d/dt along the circle of X(gamma1, gamma2, v) (X not consumed). */
static sym_expr ddt(xb_t b, const sym_expr X, const sym_expr vdot)
{
    sym_expr along = xb_sub(b, xb_diff(b, xb_copy(b, X), "gamma1"),
                            xb_mul(b, xb_parse(b, "gamma1/gamma2"),
                                   xb_diff(b, xb_copy(b, X), "gamma2")));
    return xb_add(b, xb_mul(b, xb_sym(b, "v"), along),
                  xb_mul(b, xb_copy(b, vdot),
                         xb_diff(b, xb_copy(b, X), "v")));
}

/* r = x cross y (inputs not consumed). */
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

static void free_n(sym_expr * x, int n)
{
    int i;
    for (i = 0; i < n; i++)
        sym_free(x[i]);
}

/* Builds the NRES residual expressions in gamma1, gamma2, v; returns 0 or
   1 with b->msg set. */
static int build(sym_expr res[NRES], const orb_model_t m2,
                 const orb_cert_t c, xb_t b)
{
    sym_expr kv[ORB_NPARAMS], kx[ORB_NPARAMS], V, l[3], gV[3], L[3][3],
             g[3], I[3], w[3], M[3], t1[3], t2[3], t3[3], t4[3], cx, g3,
             D, psid, G, vdot;
    char * gs, * ds;
    int i, j, n = 0;

    for (i = 0; i < ORB_NPARAMS; i++)
        if (m2->known[i])
        {
            kv[n] = xb_sym(b, orb_param_names[i]);
            kx[n] = NULL;
            if (sym_set_fmpq(kx + n, m2->value + i) != SYM_OK)
                b->status = SYM_ERR_OTHER;
            n++;
        }
    cx = NULL;
    if (sym_set_fmpq(&cx, c->cval) != SYM_OK)
        b->status = SYM_ERR_OTHER;
    g3 = xb_sym(b, "gamma3");
    V = xb_subs(b, xb_parse(b, "%s", m2->V), n, kv, kx);
    for (i = 0; i < 3; i++)
        l[i] = xb_subs(b, xb_parse(b, "%s", m2->l[i]), n, kv, kx);
    for (j = 0; j < 3; j++)
    {
        gV[j] = xb_subs(b, xb_diff(b, xb_copy(b, V), gname[j]), 1, &g3,
                        &cx);
        for (i = 0; i < 3; i++)
            L[i][j] = xb_subs(b, xb_diff(b, xb_copy(b, l[i]), gname[j]), 1,
                              &g3, &cx);
    }
    V = xb_subs(b, V, 1, &g3, &cx);
    for (i = 0; i < 3; i++)
    {
        l[i] = xb_subs(b, l[i], 1, &g3, &cx);
        I[i] = NULL;
        if (sym_set_fmpq(I + i, m2->value + ORB_P_A + i) != SYM_OK)
            b->status = SYM_ERR_OTHER;
    }
    g[0] = xb_sym(b, "gamma1");
    g[1] = xb_sym(b, "gamma2");
    g[2] = xb_copy(b, cx);
    D = xb_parse(b, "0");
    for (i = 0; i < 3; i++)
        D = xb_add(b, D, xb_mul(b, xb_copy(b, I[i]),
                                xb_pow_si(b, xb_copy(b, g[i]), 2)));
    psid = xb_subs(b, xb_parse(b, "f"), n, kv, kx);
    for (i = 0; i < 3; i++)
        psid = xb_sub(b, psid, xb_mul(b, xb_copy(b, l[i]),
                                      xb_copy(b, g[i])));
    psid = xb_sub(b, psid, xb_mul(b, xb_mul(b, xb_copy(b, I[2]),
                  xb_copy(b, cx)), xb_parse(b, "v/gamma2")));
    psid = xb_div(b, psid, D);
    for (i = 0; i < 3; i++)
        w[i] = xb_mul(b, xb_copy(b, psid), xb_copy(b, g[i]));
    w[2] = xb_add(b, w[2], xb_parse(b, "v/gamma2"));
    sym_free(psid);
    gs = fmpq_poly_get_str_pretty(c->Gnum, "gamma1");
    ds = fmpq_poly_get_str_pretty(c->Gden, "gamma1");
    G = xb_parse(b, "(%s)/(%s)", gs, ds);
    flint_free(gs);
    flint_free(ds);
    vdot = xb_mul(b, xb_parse(b, "1/2"), xb_diff(b, G, "gamma1"));
    for (i = 0; i < 3; i++)
        M[i] = xb_add(b, xb_mul(b, xb_copy(b, I[i]), xb_copy(b, w[i])),
                      xb_copy(b, l[i]));
    cross(b, t1, M, w);                 /* (I omega + l) x omega */
    cross(b, t2, g, w);                 /* gamma x omega */
    for (i = 0; i < 3; i++)
    {
        t3[i] = xb_parse(b, "0");
        t4[i] = xb_parse(b, "0");
        for (j = 0; j < 3; j++)
        {
            t3[i] = xb_add(b, t3[i], xb_mul(b, xb_copy(b, L[i][j]),
                                            xb_copy(b, t2[j])));
            t4[i] = xb_add(b, t4[i], xb_mul(b, xb_copy(b, L[j][i]),
                                            xb_copy(b, w[j])));
        }
    }
    free_n(t2, 3);
    cross(b, t2, t4, g);                /* (L^T omega) x gamma */
    free_n(t4, 3);
    cross(b, t4, g, gV);                /* gamma x grad V */
    for (i = 0; i < 3; i++)
        res[i] = xb_sub(b, xb_mul(b, xb_copy(b, I[i]), ddt(b, w[i], vdot)),
                        xb_add(b, xb_add(b, xb_sub(b, xb_copy(b, t1[i]),
                               xb_copy(b, t3[i])), xb_copy(b, t2[i])),
                               xb_copy(b, t4[i])));
    res[3] = xb_sub(b, V, xb_subs(b, xb_parse(b, "h"), n, kv, kx));
    for (i = 0; i < 3; i++)
        res[3] = xb_add(b, res[3], xb_mul(b, xb_parse(b, "1/2"),
                        xb_mul(b, xb_copy(b, I[i]),
                               xb_pow_si(b, xb_copy(b, w[i]), 2))));
    free_n(kv, n);
    free_n(kx, n);
    free_n(l, 3);
    free_n(gV, 3);
    for (i = 0; i < 3; i++)
        free_n(L[i], 3);
    free_n(g, 3);
    free_n(I, 3);
    free_n(w, 3);
    free_n(M, 3);
    free_n(t1, 3);
    free_n(t2, 3);
    free_n(t3, 3);
    free_n(t4, 3);
    sym_free(cx);
    sym_free(g3);
    sym_free(vdot);
    return b->status != SYM_OK;
}

/* Evaluates the residuals at gamma1 = q for the four sign choices s of
   (gamma2, v): sets r[NRES s + k].  Returns 0, or 1. */
static int at_point(arb_ptr r, const sym_prog prog, const fmpq_t q,
                    const orb_cert_t c)
{
    arb_struct x[3];
    arb_struct out[NRES];
    fmpq_t t, u;
    int s, k, bad = 0;
    for (k = 0; k < 3; k++)
        arb_init(x + k);
    for (k = 0; k < NRES; k++)
        arb_init(out + k);
    fmpq_init(t);
    fmpq_init(u);
    fmpq_mul(u, q, q);
    fmpq_mul(t, c->cval, c->cval);
    fmpq_add(t, t, u);
    fmpq_sub_si(t, t, 1);
    fmpq_neg(t, t);                     /* gamma2^2 = 1 - c^2 - q^2 */
    fmpq_poly_evaluate_fmpq(u, c->Gnum, q);
    {
        fmpq_t dd;
        fmpq_init(dd);
        fmpq_poly_evaluate_fmpq(dd, c->Gden, q);
        fmpq_div(u, u, dd);             /* G(q) */
        fmpq_clear(dd);
    }
    if (fmpq_sgn(t) <= 0 || fmpq_sgn(u) <= 0)
        bad = 1;
    for (s = 0; s < 4 && !bad; s++)
    {
        arb_set_fmpq(x + 0, q, c->prec);
        arb_set_fmpq(x + 1, t, c->prec);
        arb_sqrt(x + 1, x + 1, c->prec);
        arb_set_fmpq(x + 2, u, c->prec);
        arb_sqrt(x + 2, x + 2, c->prec);
        if (s & 1)
            arb_neg(x + 1, x + 1);
        if (s & 2)
            arb_neg(x + 2, x + 2);
        if (sym_prog_eval_arb(out, prog, x, c->prec) != SYM_OK)
            bad = 1;
        for (k = 0; k < NRES && !bad; k++)
            arb_set(r + NRES * s + k, out + k);
    }
    for (k = 0; k < 3; k++)
        arb_clear(x + k);
    for (k = 0; k < NRES; k++)
        arb_clear(out + k);
    fmpq_clear(t);
    fmpq_clear(u);
    return bad;
}

void orb_cert_stmt_orbit(orb_cert_t c, const orb_model_t m,
                         const orb_derived_t d)
{
    static const char * const comp[NRES] =
    {
        "Euler 1", "Euler 2", "Euler 3", "energy - h"
    };
    orb_cert_stmt_struct * st = c->st + 5;
    sym_expr res[NRES], vars[3];
    sym_prog prog = NULL;
    orb_model_t m2;
    xb_t b;
    arb_ptr r;
    fmpq_t q, t;
    mag_t tol, rad;
    slong k, i, bad = -1, wide = -1, tdig = c->in.digits - 10;
    char name[128];

    st->status = ORB_CERT_NOTPROVEN;
    if (!c->motion)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: no motion"
                 " interval (statement 4)");
        return;
    }
    orb_model_init(m2);
    orb_model_set_point(m2, m, d, c->point);
    xb_init(b);
    if (build(res, m2, c, b))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: building the"
                 " residual failed: %.400s", b->msg);
        orb_model_clear(m2);
        return;
    }
    orb_model_clear(m2);
    sym_symbol(vars + 0, "gamma1");
    sym_symbol(vars + 1, "gamma2");
    sym_symbol(vars + 2, "v");
    if (sym_compile_vec(&prog, NRES, res, 3, vars) != SYM_OK)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: compiling the"
                 " residual failed: %s", sym_last_error());
        free_n(res, NRES);
        free_n(vars, 3);
        return;
    }
    free_n(res, NRES);
    free_n(vars, 3);
    r = _arb_vec_init(4 * NRES);
    fmpq_init(q);
    fmpq_init(t);
    mag_init(tol);
    mag_init(rad);
    mag_set_ui(tol, 10);
    mag_pow_ui_lower(tol, tol, tdig > 0 ? tdig : 0);
    mag_inv_lower(tol, tol);
    for (k = 0; k < NSAMPLES && bad < 0; k++)
    {
        /* q near ra + (rb - ra) (2k + 1) / (2 NSAMPLES) */
        fmpq_set_si(t, 2 * k + 1, 2 * NSAMPLES);
        if (!orb_cert_dyadic_inside(q, acb_realref(c->roots + c->ia),
                                    acb_realref(c->roots + c->ia + 1), t,
                                    c->prec))
        {
            snprintf(st->reason, sizeof(st->reason), "not proven: sample"
                     " %ld not shown inside the interval", (long) k + 1);
            goto done;
        }
        arb_set_fmpq(r, q, c->prec);
        snprintf(name, sizeof(name), "sample %ld: gamma1", (long) k + 1);
        orb_cert_add_ball(st, name, r, q);
        if (at_point(r, prog, q, c))
        {
            snprintf(st->reason, sizeof(st->reason), "not proven: the"
                     " residual could not be evaluated at sample %ld (%s)",
                     (long) k + 1, sym_last_error());
            goto done;
        }
        for (i = 0; i < 4 * NRES; i++)
        {
            snprintf(name, sizeof(name), "sample %ld, gamma2 %c 0, gamma1dot"
                     " %c 0: %s residual", (long) k + 1,
                     (i / NRES) & 1 ? '<' : '>', (i / NRES) & 2 ? '<' : '>',
                     comp[i % NRES]);
            orb_cert_add_ball(st, name, r + i, NULL);
            arb_get_mag(rad, r + i);
            if (bad < 0 && !arb_contains_zero(r + i))
                bad = st->nballs - 1;
            if (wide < 0 && mag_cmp(rad, tol) > 0)
                wide = st->nballs - 1;
        }
    }
    if (bad >= 0)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: the ball of"
                 " the %s excludes 0: (1) fails there",
                 st->balls[bad].name);
    }
    else if (wide >= 0)
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of"
                 " the %s contains 0 but exceeds 10^-%ld (precision too"
                 " low)", st->balls[wide].name, (long) tdig);
    else
    {
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven: at %d rational"
                 " sample points gamma1 inside the motion interval, for both"
                 " signs of gamma2 and of gamma1dot = +-sqrt(G), each"
                 " component of the Euler equations of (1) and energy - h"
                 " lies in a ball containing 0 of radius <= 10^-%ld: the"
                 " residual is bounded by that there (balls bound, they"
                 " cannot show an exact zero)", NSAMPLES, (long) tdig);
    }
done:
    _arb_vec_clear(r, 4 * NRES);
    fmpq_clear(q);
    fmpq_clear(t);
    mag_clear(tol);
    mag_clear(rad);
    sym_prog_free(prog);
}
