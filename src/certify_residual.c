/* certify_residual.c: the residual of the Euler equations of (1) and of
   the energy along the orbit on the circle gamma3 = c, built once
   symbolically for statement 6 (certify_orbit.c, certify.h).

   With v = gamma1dot and gamma1dot^2 = G(gamma1) (statement 4): omega =
   psidot gamma + (0, 0, v/gamma2), psidot = (f - l.gamma - C c
   v/gamma2)/D, D = gamma.I gamma; along the motion d/dt = v (d/dgamma1 -
   gamma1/gamma2 d/dgamma2) + vdot d/dv with vdot = G'/2.  The residual of
   I omega' = (I omega + l) x omega - L (gamma x omega) + (L^T omega) x
   gamma + gamma x grad V, and of the energy 1/2 omega.I omega + V - h. */
#include "certify.h"
#include "expr_build.h"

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

int orb_cert_residual(sym_expr res[4], const orb_model_t m2,
                      const orb_cert_t c, int cvary, xb_t b)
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
    if (cvary)
        cx = xb_sym(b, "c");
    else if (sym_set_fmpq(&cx, c->cval) != SYM_OK)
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
        if (!m2->known[ORB_P_A + i])    /* varies over a box */
            I[i] = xb_sym(b, orb_param_names[ORB_P_A + i]);
        else if (sym_set_fmpq(I + i, m2->value + ORB_P_A + i) != SYM_OK)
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
    if (c->box != NULL)
        G = xb_parse(b, "%s", c->box->gtext);
    else
    {
        gs = fmpq_poly_get_str_pretty(c->Gnum, "gamma1");
        ds = fmpq_poly_get_str_pretty(c->Gden, "gamma1");
        G = xb_parse(b, "(%s)/(%s)", gs, ds);
        flint_free(gs);
        flint_free(ds);
    }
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

