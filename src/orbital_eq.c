/*
    orbital_eq.c: Yehia's orbital equation (5) with (6), built for a model.

    The formulas are the paper's, with two settled differences (see
    doc/orbital-equation.md): U is Routh's amended potential
    U = -V - (f - l.gamma)^2/(2D) (the printed U lacks the square), and f is
    the cyclic constant f = (I omega + l).gamma of (9), which on the sphere
    equals the printed (4) minus (tr K)/4.  The radical of (5) carries an
    explicit sign symbol sigma (see orb_radical_sign).
*/
#include <stdlib.h>
#include <string.h>
#include "orbital.h"
#include "expr_build.h"

const char * const orb_orbital_term_names[ORB_NTERMS] =
{
    "ABCD gamma2^2 gamma3''",
    "ABC^2 (1 - gamma3^2) gamma3",
    "ABC gamma1 [(A + 2C) gamma3^2 - A] gamma3'",
    "ABC gamma3 [C - (C + 2A) gamma1^2] gamma3'^2",
    "-A^2 BC gamma1 (1 - gamma1^2) gamma3'^3",
    "-(rho/D) {...}",
    "rho/(2(U + h)) [...]",
    "[rho^3/(2 D^3 (U + h))]^(1/2) {f [...] + lambda}"
};

/* The printed terms of (5), in placeholder symbols for the quantities of
   (6): D, rho, U, dU1 = dU/dgamma1, dU3 = dU/dgamma3, lam1..lam3, lam. */
static const char * const term_text[ORB_NTERMS] =
{
    "A*B*C*xD*gamma2^2*gamma3pp",
    "A*B*C^2*(1 - gamma3^2)*gamma3",
    "A*B*C*gamma1*((A + 2*C)*gamma3^2 - A)*gamma3p",
    "A*B*C*gamma3*(C - (C + 2*A)*gamma1^2)*gamma3p^2",
    "-A^2*B*C*gamma1*(1 - gamma1^2)*gamma3p^3",
    "-xrho/xD*(C*gamma3*((A - B)*(A + B - C)*gamma1^2"
        " + B*(B - C)*(1 - gamma3^2))"
        " + A*gamma1*(B*(A - B)*(1 - gamma1^2)"
        " + (B - C)*(B + C - A)*gamma3^2)*gamma3p)",
    "xrho/(2*(xU + h))*((xlam2 + xlam3*gamma3p)*xdU1"
        " - (xlam1 + xlam2*gamma3p)*xdU3)",
    NULL
};

static const char radical_factor_text[] =
    "f*((A - B)*(A + B - C)*gamma1^2 - B*(A - B + C)"
    " - (B - C)*(B + C - A)*gamma3^2) + xlam";

enum { X_D, X_RHO, X_U, X_DU1, X_DU3, X_LAM1, X_LAM2, X_LAM3, X_LAM, NX };
static const char * const xname[NX] =
{
    "xD", "xrho", "xU", "xdU1", "xdU3", "xlam1", "xlam2", "xlam3", "xlam"
};

/* Derivative of e along the sphere, in gamma1 or gamma3 (name), with
   gamma2 = gamma2(gamma1, gamma3): d/dgi = d/dgi - (gi/gamma2) d/dgamma2. */
static sym_expr sphere_diff(xb_t b, const sym_expr e, const char * name)
{
    return xb_sub(b, xb_diff(b, xb_copy(b, e), name),
                  xb_mul(b, xb_parse(b, "%s/gamma2", name),
                         xb_diff(b, xb_copy(b, e), ORB_GAMMA2)));
}

/* lambda(gamma) = D^2 div[(1/D) gamma x (I gamma x l)]
               = D div w - grad D . w,  w = gamma x (I gamma x l),
   the divergence taken in R^3 and then read on the sphere. */
static sym_expr lambda_of(xb_t b, const orb_model_t m, const sym_expr D)
{
    const char * g[3] = { ORB_GAMMA1, ORB_GAMMA2, ORB_GAMMA3 };
    const char * Ig[3] = { "A*gamma1", "B*gamma2", "C*gamma3" };
    sym_expr w[3], div, gradw;
    int i;

    for (i = 0; i < 3; i++)
    {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        /* u = I gamma x l,  w_i = g_j u_k - g_k u_j */
        w[i] = xb_parse(b,
            "%s*((%s)*(%s) - (%s)*(%s)) - %s*((%s)*(%s) - (%s)*(%s))",
            g[j], Ig[i], m->l[j], Ig[j], m->l[i],
            g[k], Ig[k], m->l[i], Ig[i], m->l[k]);
    }
    div = xb_add(b, xb_add(b, xb_diff(b, xb_copy(b, w[0]), g[0]),
                           xb_diff(b, xb_copy(b, w[1]), g[1])),
                 xb_diff(b, xb_copy(b, w[2]), g[2]));
    gradw = xb_add(b, xb_add(b,
                xb_mul(b, xb_parse(b, "2*A*gamma1"), w[0]),
                xb_mul(b, xb_parse(b, "2*B*gamma2"), w[1])),
            xb_mul(b, xb_parse(b, "2*C*gamma3"), w[2]));
    return xb_sub(b, xb_mul(b, xb_copy(b, D), div), gradw);
}

void orb_orbital_clear(orb_orbital_t eq)
{
    int i;
    for (i = 0; i < ORB_NTERMS; i++)
        sym_free(eq->term[i]);
    sym_free(eq->radicand);
    sym_free(eq->radical_factor);
    sym_free(eq->rational_part);
    sym_free(eq->D);
    sym_free(eq->U);
    sym_free(eq->rho);
    sym_free(eq->lambda1);
    sym_free(eq->lambda2);
    sym_free(eq->lambda3);
    sym_free(eq->lambda);
    memset(eq, 0, sizeof(*eq));
}

/* Substitutes the known parameter values of m into *e. */
static void set_known(xb_t b, sym_expr * e, const orb_model_t m)
{
    sym_expr vars[ORB_NPARAMS_MAX], vals[ORB_NPARAMS_MAX];
    size_t n = 0, i;
    slong p;
    for (p = 0; p < orb_model_nparams(m); p++)
        if (m->known[p])
        {
            vars[n] = xb_sym(b, orb_model_param_name(m, p));
            vals[n] = NULL;
            if (b->status == SYM_OK
                && sym_set_fmpq(vals + n, m->value + p) != SYM_OK)
                b->status = SYM_ERR_OTHER;
            n++;
        }
    *e = xb_subs(b, *e, n, vars, vals);
    for (i = 0; i < n; i++)
    {
        sym_free(vars[i]);
        sym_free(vals[i]);
    }
}

int orb_orbital_build(orb_orbital_t eq, const orb_model_t m, int u_kind,
                      orb_err_t err)
{
    xb_t b;
    sym_expr x[NX], xs[NX], sum;
    int i;

    memset(eq, 0, sizeof(*eq));
    if (orb_model_validate(m, err))
        return 1;
    xb_init(b);
    x[X_D] = xb_parse(b, "A*gamma1^2 + B*gamma2^2 + C*gamma3^2");
    x[X_LAM1] = xb_parse(b, "C*(B*(1 - gamma3^2) + (A - B)*gamma1^2)");
    x[X_LAM2] = xb_parse(b, "A*C*gamma1*gamma3");
    x[X_LAM3] = xb_parse(b, "A*(B*(1 - gamma1^2) + (C - B)*gamma3^2)");
    x[X_RHO] = xb_add(b, xb_copy(b, x[X_LAM1]),
                      xb_add(b, xb_mul(b, xb_parse(b, "2*gamma3p"),
                                       xb_copy(b, x[X_LAM2])),
                             xb_mul(b, xb_parse(b, "gamma3p^2"),
                                    xb_copy(b, x[X_LAM3]))));
    x[X_U] = xb_parse(b, "-(%s) - (f - (%s)*gamma1 - (%s)*gamma2"
                      " - (%s)*gamma3)^%d/(2*(A*gamma1^2 + B*gamma2^2"
                      " + C*gamma3^2))", m->V, m->l[0], m->l[1], m->l[2],
                      u_kind == ORB_U_PRINTED ? 1 : 2);
    x[X_DU1] = sphere_diff(b, x[X_U], ORB_GAMMA1);
    x[X_DU3] = sphere_diff(b, x[X_U], ORB_GAMMA3);
    x[X_LAM] = lambda_of(b, m, x[X_D]);
    for (i = 0; i < NX; i++)
        xs[i] = xb_sym(b, xname[i]);

    sum = NULL;
    for (i = 0; i < ORB_NTERMS - 1; i++)
    {
        eq->term[i] = xb_subs(b, xb_parse(b, "%s", term_text[i]), NX, xs, x);
        set_known(b, &eq->term[i], m);
        sum = (i == 0) ? xb_copy(b, eq->term[i])
                       : xb_add(b, sum, xb_copy(b, eq->term[i]));
    }
    eq->rational_part = sum;
    eq->radical_factor = xb_subs(b, xb_parse(b, "%s", radical_factor_text),
                                 NX, xs, x);
    eq->radicand = xb_div(b, xb_pow_si(b, xb_copy(b, x[X_RHO]), 3),
                          xb_mul(b, xb_mul(b, xb_parse(b, "2"),
                                 xb_pow_si(b, xb_copy(b, x[X_D]), 3)),
                                 xb_add(b, xb_copy(b, x[X_U]),
                                        xb_parse(b, "h"))));
    set_known(b, &eq->radical_factor, m);
    set_known(b, &eq->radicand, m);
    eq->term[ORB_NTERMS - 1] = xb_mul(b, xb_mul(b, xb_sym(b, ORB_SIGMA),
                                      xb_sqrt(b, xb_copy(b, eq->radicand))),
                                      xb_copy(b, eq->radical_factor));
    eq->D = x[X_D];
    eq->U = x[X_U];
    eq->rho = x[X_RHO];
    eq->lambda1 = x[X_LAM1];
    eq->lambda2 = x[X_LAM2];
    eq->lambda3 = x[X_LAM3];
    eq->lambda = x[X_LAM];
    sym_free(x[X_DU1]);
    sym_free(x[X_DU3]);
    for (i = 0; i < NX; i++)
        sym_free(xs[i]);
    set_known(b, &eq->D, m);
    set_known(b, &eq->U, m);
    set_known(b, &eq->rho, m);
    set_known(b, &eq->lambda1, m);
    set_known(b, &eq->lambda2, m);
    set_known(b, &eq->lambda3, m);
    set_known(b, &eq->lambda, m);
    if (b->status != SYM_OK)
    {
        orb_orbital_clear(eq);
        return orb_err_set(err, "building the orbital equation: %s",
                           b->msg);
    }
    return 0;
}
