/*
    derive_setup.c: the unknowns of a derivation, the check of given values,
    the ansatz as expressions, and the storage of orb_derived_t.
*/
#include <stdlib.h>
#include <string.h>
#include "derive_impl.h"

/* GCC 12 at -O2 warns, wrongly, that the one-element FLINT arrays inside
   orb_derived_struct are 8 bytes long when passed on. */
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif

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
    fmpq_mpoly_clear(d->rho_den, d->full_ctx);
    fmpq_clear(d->rho_scale);
    fmpq_mpoly_clear(d->g, d->full_ctx);
    fmpq_mpoly_clear(d->g_den, d->full_ctx);
    fmpq_mpoly_clear(d->F_den, d->full_ctx);
    fmpq_mpoly_clear(d->D_den, d->full_ctx);
    fmpq_mpoly_clear(d->W_den, d->full_ctx);
    fmpq_mpoly_ctx_clear(d->full_ctx);
    orb_polysys_clear(d->sys);
    orb_polysys_clear(d->circ);
    fmpq_clear(d->c_value);
    free(d->note);
    d->note = NULL;
}

int orb_derived_rational(const orb_derived_t d)
{
    return !fmpq_mpoly_is_one(d->g_den, d->full_ctx);
}

int orb_derived_is_circle(const orb_derived_t d)
{
    return d->g_deg == 0 && !d->square && !orb_derived_rational(d);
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
    for (i = 0; i < orb_model_nparams(m); i++)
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
                if ((i = (int) orb_model_param_find(m, nm[j])) >= 0)
                    occurs[i] = 1;
            sym_names_free(nm, n);
        }
        sym_free(e);
    }
}

/* Names of the unknowns: the parameters that m leaves unknown, in the
   fixed order A, B, C, those occurring in V or l (a parameter the model
   does not use is not an unknown), f, h, the model's declared parameters
   that occur; then the constants of a without a value (c's value comes
   from m).  Sets *nmodel; returns the number. */
slong _orb_derive_unknown_names(const char ** names, slong * nmodel,
                                const orb_model_t m,
                                const orb_ansatz_t a)
{
    int occurs[ORB_NPARAMS_MAX];
    slong n = 0, k;
    int i;
    occurring(occurs, m);
    for (i = 0; i < ORB_P_CC; i++)
        if (!m->known[i] && (occurs[i] || i <= ORB_P_C || i >= ORB_P_F))
            names[n++] = orb_param_names[i];
    /* the model's declared parameters, after h */
    for (i = ORB_NPARAMS; i < orb_model_nparams(m); i++)
        if (!m->known[i] && occurs[i])
            names[n++] = orb_model_param_name(m, i);
    *nmodel = n;
    for (k = 0; k < a->nconst; k++)
        if (strcmp(a->names[k], "c") == 0 ? !m->known[ORB_P_CC]
                                          : !a->known[k])
            names[n++] = a->names[k];
    return n;
}

/* Refuses degenerate given values: a zero moment of inertia, c^2 >= 1
   when the ansatz uses c. */
int _orb_derive_check_values(const orb_model_t m, const orb_ansatz_t a,
                             orb_err_t err)
{
    int i;
    for (i = ORB_P_A; i <= ORB_P_C; i++)
        if (m->known[i] && fmpq_sgn(m->value + i) <= 0)
            return orb_err_set(err, "%s = %s: a moment of inertia must be"
                               " positive", orb_param_names[i], m->text[i]);
    if (m->known[ORB_P_CC] && orb_ansatz_const_index(a, "c") >= 0)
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

/* Sets *g, *g1, *g2 to g, g', g'' of the ansatz, known constants by
   value. */
void _orb_derive_ansatz_exprs(xb_t b, sym_expr * g, sym_expr * g1,
                              sym_expr * g2, const orb_model_t m,
                              const orb_ansatz_t a)
{
    sym_expr * v = malloc(sizeof(sym_expr) * (a->nconst + 1));
    sym_expr * x = malloc(sizeof(sym_expr) * (a->nconst + 1));
    slong k, n = 0;
    *g = xb_parse(b, "%s", a->rhs);
    for (k = 0; k < a->nconst; k++)
    {
        int isc = strcmp(a->names[k], "c") == 0;
        if (isc ? !m->known[ORB_P_CC] : !a->known[k])
            continue;
        v[n] = xb_sym(b, a->names[k]);
        x[n] = NULL;
        if (sym_set_fmpq(x + n, isc ? m->value + ORB_P_CC : a->value + k)
            != SYM_OK)
            b->status = SYM_ERR_OTHER;
        n++;
    }
    *g = xb_subs(b, *g, n, v, x);
    for (k = 0; k < n; k++)
    {
        sym_free(v[k]);
        sym_free(x[k]);
    }
    free(v);
    free(x);
    *g1 = xb_diff(b, xb_copy(b, *g), ORB_GAMMA1);
    *g2 = xb_diff(b, xb_copy(b, *g1), ORB_GAMMA1);
}

/* Sets up d (contexts, systems, polynomials) for the unknowns names. */
void _orb_derived_init(orb_derived_struct * d, const char ** names,
                       slong nu, int square)
{
    memset(d, 0, sizeof(*d));
    fmpq_init(d->c_value);
    orb_polysys_init(d->sys, nu, names);
    names[nu] = "r0"; names[nu + 1] = "r1"; names[nu + 2] = "r2";
    names[nu + 3] = "r3"; names[nu + 4] = "t0"; names[nu + 5] = "t1";
    names[nu + 6] = "t2";
    orb_polysys_init(d->circ, nu + 7, names);
    names[nu] = ORB_GAMMA1;
    names[nu + 1] = ORB_GAMMA2;
    names[nu + 2] = ORB_GAMMA3;
    d->square = square != 0;
    fmpq_mpoly_ctx_init(d->full_ctx, nu + 2 + d->square, ORD_LEX);
    fmpq_mpoly_init(d->P, d->full_ctx);
    fmpq_mpoly_init(d->Pd, d->full_ctx);
    fmpq_mpoly_init(d->F, d->full_ctx);
    fmpq_mpoly_init(d->D, d->full_ctx);
    fmpq_mpoly_init(d->W, d->full_ctx);
    fmpq_mpoly_init(d->lambda1, d->full_ctx);
    fmpq_mpoly_init(d->lambda1W, d->full_ctx);
    fmpq_mpoly_init(d->rho_den, d->full_ctx);
    fmpq_mpoly_one(d->rho_den, d->full_ctx);
    fmpq_init(d->rho_scale);
    fmpq_one(d->rho_scale);
    fmpq_mpoly_init(d->g, d->full_ctx);
    fmpq_mpoly_init(d->g_den, d->full_ctx);
    fmpq_mpoly_one(d->g_den, d->full_ctx);
    fmpq_mpoly_init(d->F_den, d->full_ctx);
    fmpq_mpoly_one(d->F_den, d->full_ctx);
    fmpq_mpoly_init(d->D_den, d->full_ctx);
    fmpq_mpoly_one(d->D_den, d->full_ctx);
    fmpq_mpoly_init(d->W_den, d->full_ctx);
    fmpq_mpoly_one(d->W_den, d->full_ctx);
}

