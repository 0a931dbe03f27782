/* model_system.c: a model with numeric parameters as the system (1). */
#include <stdlib.h>
#include "orbital.h"
#include "expr_build.h"

/* Converts text (an expression of m) with m's values substituted into a
   polynomial over Q in gamma1, gamma2, gamma3.  Returns 0 or 1 with err
   set naming a parameter that still has no value. */
static int to_gamma_poly(fmpq_mpoly_t p, const orb_model_t m,
                         const char * what, const char * text,
                         const fmpq_mpoly_ctx_t ctx, orb_err_t err)
{
    static const char * const g[3] = { ORB_GAMMA1, ORB_GAMMA2, ORB_GAMMA3 };
    sym_expr vars[ORB_NPARAMS_MAX], vals[ORB_NPARAMS_MAX], gv[3], e;
    size_t n = 0, i, nnames;
    char ** names;
    slong k;
    int st, bad = 0;
    xb_t b;

    xb_init(b);
    for (k = 0; k < orb_model_nparams(m); k++)
        if (m->known[k])
        {
            vars[n] = xb_sym(b, orb_model_param_name(m, k));
            vals[n] = NULL;
            if (sym_set_fmpq(vals + n, m->value + k) != SYM_OK)
                b->status = SYM_ERR_OTHER;
            n++;
        }
    e = xb_subs(b, xb_parse(b, "%s", text), n, vars, vals);
    for (i = 0; i < n; i++)
    {
        sym_free(vars[i]);
        sym_free(vals[i]);
    }
    if (b->status != SYM_OK)
    {
        sym_free(e);
        return orb_err_set(err, "%s: %s", what, b->msg);
    }
    if (sym_symbols(&names, &nnames, e) == SYM_OK)
    {
        for (i = 0; i < nnames && !bad; i++)
            if (orb_model_param_find(m, names[i]) >= 0)
                bad = orb_err_set(err, "%s needs a value for parameter %s",
                                  what, names[i]);
        sym_names_free(names, nnames);
    }
    for (k = 0; k < 3; k++)
        gv[k] = xb_sym(b, g[k]);
    if (!bad)
    {
        st = sym_get_fmpq_mpoly(p, e, gv, 3, ctx);
        if (st != SYM_OK)
            bad = orb_err_set(err, "%s: %s", what, sym_last_error());
    }
    for (k = 0; k < 3; k++)
        sym_free(gv[k]);
    sym_free(e);
    return bad;
}

int orb_model_get_system(vfy_system_t sys, const orb_model_t m,
                         orb_err_t err)
{
    static const int abc[3] = { ORB_P_A, ORB_P_B, ORB_P_C };
    static const char * const lname[3] = { "l1", "l2", "l3" };
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t p;
    fmpq_t c;
    ulong e[3];
    slong t;
    int i, j, bad = 0;

    for (i = 0; i < 3; i++)
        if (!m->known[abc[i]])
            return orb_err_set(err, "the equations of motion need a value"
                               " for %s", orb_param_names[abc[i]]);
    fmpq_mpoly_ctx_init(ctx, 3, ORD_LEX);
    fmpq_mpoly_init(p, ctx);
    fmpq_init(c);
    for (i = 0; i < 3; i++)
        fmpq_set(sys->I + i, m->value + abc[i]);
    for (i = 0; i < 3 && !bad; i++)
    {
        bad = to_gamma_poly(p, m, lname[i], m->l[i], ctx, err);
        fmpq_zero(sys->k + i);
        for (j = 0; j < 3; j++)
            fmpq_zero(&sys->L[i][j]);
        for (t = 0; !bad && t < fmpq_mpoly_length(p, ctx); t++)
        {
            fmpq_mpoly_get_term_coeff_fmpq(c, p, t, ctx);
            fmpq_mpoly_get_term_exp_ui(e, p, t, ctx);
            if (e[0] + e[1] + e[2] == 0)
                fmpq_set(sys->k + i, c);
            else if (e[0] + e[1] + e[2] == 1)
                fmpq_set(&sys->L[i][e[0] ? 0 : e[1] ? 1 : 2], c);
            else
                bad = orb_err_set(err, "%s is not affine in gamma", lname[i]);
        }
    }
    if (!bad)
        bad = to_gamma_poly(p, m, "V", m->V, ctx, err);
    for (t = 0; !bad && t < fmpq_mpoly_length(p, ctx); t++)
    {
        fmpq_mpoly_get_term_coeff_fmpq(c, p, t, ctx);
        fmpq_mpoly_get_term_exp_ui(e, p, t, ctx);
        vfy_system_add_term(sys, c, e[0], e[1], e[2]);
    }
    fmpq_clear(c);
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_ctx_clear(ctx);
    return bad;
}
