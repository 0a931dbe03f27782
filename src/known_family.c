/* known_family.c: a known family as exact relations in one context
   (known_impl.h). */
#include <stdlib.h>
#include <string.h>
#include "known_impl.h"

void orb_fam_init(orb_fam_struct * F, slong nS, slong np)
{
    F->n = 0; F->nS = nS; F->np = np; F->nC = nS + np + 2;
    F->var = malloc(sizeof(slong) * F->nC);
    F->num = malloc(sizeof(fmpq_mpoly_struct) * F->nC);
    F->den = malloc(sizeof(fmpq_mpoly_struct) * F->nC);
    fmpq_mpoly_ctx_init(F->ctx, F->nC, ORD_LEX);
}

void orb_fam_clear(orb_fam_struct * F)
{
    slong i;
    for (i = 0; i < F->n; i++)
    {
        fmpq_mpoly_clear(F->num + i, F->ctx);
        fmpq_mpoly_clear(F->den + i, F->ctx);
    }
    free(F->var); free(F->num); free(F->den);
    fmpq_mpoly_ctx_clear(F->ctx);
}

slong orb_fam_find(const orb_fam_struct * F, slong v)
{
    slong i;
    for (i = 0; i < F->n; i++)
        if (F->var[i] == v)
            return i;
    return -1;
}

/* n/d := (n/d)(x = a/b), both multiplied by the same power of b. */
static void subst_ratio(fmpq_mpoly_t n, fmpq_mpoly_t d, slong x,
                        const fmpq_mpoly_t a, const fmpq_mpoly_t b,
                        const fmpq_mpoly_ctx_t ctx)
{
    slong dn = fmpq_mpoly_degree_si(n, x, ctx),
          dd = fmpq_mpoly_degree_si(d, x, ctx), k = dn > dd ? dn : dd;
    fmpq_mpoly_t t;
    if (k <= 0)
        return;
    fmpq_mpoly_init(t, ctx);
    orb_solve_subst(n, n, x, a, b, ctx);
    fmpq_mpoly_pow_ui(t, b, k - (dn < 0 ? 0 : dn), ctx);
    fmpq_mpoly_mul(n, n, t, ctx);
    orb_solve_subst(d, d, x, a, b, ctx);
    fmpq_mpoly_pow_ui(t, b, k - (dd < 0 ? 0 : dd), ctx);
    fmpq_mpoly_mul(d, d, t, ctx);
    fmpq_mpoly_clear(t, ctx);
}

/* p := p on the family (times a power of the denominators). */
void orb_fam_subst(fmpq_mpoly_t p, const orb_fam_struct * F)
{
    slong i;
    for (i = 0; i < F->n; i++)
        orb_solve_subst(p, p, F->var[i], F->num + i, F->den + i, F->ctx);
}

/* Adds v = n/d (n, d free of related names) and substitutes it into the
   entries already there. */
static void fam_add(orb_fam_struct * F, slong v, const fmpq_mpoly_t n,
                    const fmpq_mpoly_t d)
{
    slong i, k = F->n;
    for (i = 0; i < k; i++)
        subst_ratio(F->num + i, F->den + i, v, n, d, F->ctx);
    fmpq_mpoly_init(F->num + k, F->ctx);
    fmpq_mpoly_init(F->den + k, F->ctx);
    fmpq_mpoly_set(F->num + k, n, F->ctx);
    fmpq_mpoly_set(F->den + k, d, F->ctx);
    if (fmpq_mpoly_is_fmpq(d, F->ctx))
    {
        fmpq_t c;
        fmpq_init(c);
        fmpq_mpoly_get_fmpq(c, d, F->ctx);
        fmpq_mpoly_scalar_div_fmpq(F->num + k, n, c, F->ctx);
        fmpq_mpoly_one(F->den + k, F->ctx);
        fmpq_clear(c);
    }
    F->var[k] = v;
    F->n++;
}

/* Embeds p (ctx with nvars variables, the first min(nvars, nS) being
   unknowns of S; extra ones gamma1, gamma2 when gam) into F->ctx. */
void orb_fam_embed(fmpq_mpoly_t r, const fmpq_mpoly_t p, slong nvars,
                  int gam, const orb_fam_struct * F,
                  const fmpq_mpoly_ctx_t ctx)
{
    slong * c = malloc(sizeof(slong) * (nvars > 0 ? nvars : 1)), i;
    for (i = 0; i < nvars; i++)
        c[i] = i;
    if (gam)
    {
        c[nvars - 2] = F->nC - 2;
        c[nvars - 1] = F->nC - 1;
    }
    fmpq_mpoly_compose_fmpq_mpoly_gen(r, p, c, ctx, F->ctx);
    free(c);
}

/* The symbols of C, for parsing. */
sym_expr * orb_fam_syms(const orb_fam_struct * F, const orb_polysys_t S,
                           const orb_known_t k)
{
    sym_expr * v = calloc(F->nC, sizeof(sym_expr));
    slong i;
    for (i = 0; i < F->nS; i++)
        sym_symbol(v + i, S->names[i]);
    for (i = 0; i < F->np; i++)
        sym_symbol(v + F->nS + i, k->param[i]);
    sym_symbol(v + F->nC - 2, "gamma1");
    sym_symbol(v + F->nC - 1, "gamma2");
    return v;
}

/* Sets n/d to the right side of relation i with the values of m. */
int orb_fam_rel(fmpq_mpoly_t n, fmpq_mpoly_t d, const orb_known_t k,
                slong i, const orb_model_t m, const orb_ansatz_t a,
                const sym_expr * v, const orb_fam_struct * F, orb_err_t err)
{
    sym_expr e = NULL, t = NULL, en = NULL, ed = NULL;
    slong j;
    int bad;
    if (sym_parse(&e, k->rel_rhs[i]))
        return orb_err_set(err, "%s:%ld: %s", k->path, (long) k->rel_line[i],
                           sym_last_error());
    for (j = 0; j < ORB_NPARAMS; j++)
        if (m->known[j])
        {
            sym_expr s = NULL, x = NULL;
            sym_symbol(&s, orb_param_names[j]);
            orb_model_param_expr(&x, m, j, 1);
            sym_subs(&t, e, s, x);
            sym_free(e); sym_free(s); sym_free(x);
            e = t;
            t = NULL;
        }
    for (j = 0; j < a->nconst; j++)
        if (a->known[j])
        {
            sym_expr s = NULL, x = NULL;
            sym_symbol(&s, a->names[j]);
            sym_set_fmpq(&x, a->value + j);
            sym_subs(&t, e, s, x);
            sym_free(e); sym_free(s); sym_free(x);
            e = t;
            t = NULL;
        }
    bad = sym_numer_denom(&en, &ed, e)
          || sym_get_fmpq_mpoly(n, en, v, F->nC, F->ctx)
          || sym_get_fmpq_mpoly(d, ed, v, F->nC, F->ctx);
    sym_free(e); sym_free(en); sym_free(ed);
    if (bad)
        return orb_err_set(err, "%s:%ld: relation for %s: %s (a name that is"
                           " neither an unknown of the system, a given value"
                           " nor a family parameter?)", k->path,
                           (long) k->rel_line[i], k->rel_lhs[i],
                           sym_last_error());
    orb_fam_subst(n, F);
    orb_fam_subst(d, F);
    return 0;
}

/* Reconciles E = 0 (E not identically zero) by solving it for a free name
   in which it is linear; returns 0, or 1 if there is none. */
static int fam_solve(orb_fam_struct * F, const fmpq_mpoly_t E)
{
    slong y;
    int ok = 1;
    for (y = F->nS + F->np - 1; y >= 0 && ok; y--)
    {
        fmpq_mpoly_t a, b;
        if (orb_fam_find(F, y) >= 0 || fmpq_mpoly_degree_si(E, y, F->ctx) != 1)
            continue;
        fmpq_mpoly_init(a, F->ctx);
        fmpq_mpoly_init(b, F->ctx);
        fmpq_mpoly_get_coeff_vars_ui(a, E, &y, (ulong[]) {1}, 1, F->ctx);
        fmpq_mpoly_get_coeff_vars_ui(b, E, &y, (ulong[]) {0}, 1, F->ctx);
        fmpq_mpoly_neg(b, b, F->ctx);
        fam_add(F, y, b, a);
        fmpq_mpoly_clear(a, F->ctx);
        fmpq_mpoly_clear(b, F->ctx);
        ok = 0;
    }
    return ok;
}

/* Builds the family from the relations of k; returns 0 or 1 (err). */
int orb_fam_build(orb_fam_struct * F, const orb_known_t k,
                  const orb_model_t m, const orb_ansatz_t a,
                  const orb_polysys_t S, orb_err_t err)
{
    sym_expr * v;
    fmpq_mpoly_t n, d, E;
    slong i;
    int bad = 0;
    orb_err_t e2;
    /* the relations were relabelled: only right for a model that is the
       same in both labellings */
    if (k->has_frame && orb_frame_check_model(m, k->frame, e2))
        return orb_err_set(err, "%s: %s", k->path, e2->msg);
    v = orb_fam_syms(F, S, k);
    fmpq_mpoly_init(n, F->ctx); fmpq_mpoly_init(d, F->ctx);
    fmpq_mpoly_init(E, F->ctx);
    for (i = 0; i < k->nrel && !bad; i++)
    {
        slong x = orb_polysys_var(S, k->rel_lhs[i]), j;
        int pi = orb_param_index(k->rel_lhs[i]);
        if ((bad = orb_fam_rel(n, d, k, i, m, a, v, F, err)))
            break;
        j = x >= 0 ? orb_fam_find(F, x) : -1;
        if (x >= 0 && j < 0)
        {
            fam_add(F, x, n, d);
            continue;
        }
        if (x >= 0)             /* n/d = num_j/den_j */
        {
            fmpq_mpoly_mul(E, n, F->den + j, F->ctx);
            fmpq_mpoly_mul(d, d, F->num + j, F->ctx);
        }
        else if ((pi >= 0 && m->known[pi]) || (pi < 0
                 && orb_ansatz_const_index(a, k->rel_lhs[i]) >= 0
                 && a->known[orb_ansatz_const_index(a, k->rel_lhs[i])]))
        {
            fmpq_mpoly_scalar_mul_fmpq(d, d, pi >= 0 ? m->value + pi
                : a->value + orb_ansatz_const_index(a, k->rel_lhs[i]),
                F->ctx);
            fmpq_mpoly_set(E, n, F->ctx);
        }
        else
        {
            bad = orb_err_set(err, "%s:%ld: %s is neither an unknown of the"
                              " system nor given a value", k->path,
                              (long) k->rel_line[i], k->rel_lhs[i]);
            break;
        }
        fmpq_mpoly_sub(E, E, d, F->ctx);
        if (!fmpq_mpoly_is_zero(E, F->ctx) && fam_solve(F, E))
            bad = orb_err_set(err, "%s:%ld: the relation for %s contradicts"
                              " the given values (and is linear in no free"
                              " name)", k->path, (long) k->rel_line[i],
                              k->rel_lhs[i]);
    }
    fmpq_mpoly_clear(n, F->ctx); fmpq_mpoly_clear(d, F->ctx);
    fmpq_mpoly_clear(E, F->ctx);
    for (i = 0; i < F->nC; i++)
        sym_free(v[i]);
    free(v);
    return bad;
}

/* Circulating: r0..r3 = sign * the coefficients of sqrt(lambda1 W) on the
   family, t0..t2 = 0.  Returns 0, or 1 with why set. */
int orb_fam_square(orb_fam_struct * F, const orb_derived_t d,
                      const orb_polysys_t S, int sign, char * why)
{
    static const char * const rn[] = {"r0", "r1", "r2", "r3"},
                      * const tn[] = {"t0", "t1", "t2"};
    fmpq_mpoly_t p, g, p0, p1, q, co, one;
    slong i, nf = d->sys->nvars + 2, g1 = F->nC - 2;
    int bad = 0;
    for (i = 0; i < F->n; i++)
        if (!fmpq_mpoly_is_one(F->den + i, F->ctx))
        {
            strcpy(why, "S on a family with a non-polynomial"
                   " parametrisation: not done");
            return 1;
        }
    fmpq_mpoly_init(p, F->ctx); fmpq_mpoly_init(g, F->ctx);
    fmpq_mpoly_init(p0, F->ctx); fmpq_mpoly_init(p1, F->ctx);
    fmpq_mpoly_init(q, F->ctx); fmpq_mpoly_init(co, F->ctx);
    fmpq_mpoly_init(one, F->ctx);
    fmpq_mpoly_one(one, F->ctx);
    orb_fam_embed(p, d->lambda1W, nf, 1, F, d->full_ctx);
    orb_fam_embed(g, d->g, nf, 1, F, d->full_ctx);
    orb_fam_subst(p, F);
    orb_fam_subst(g, F);
    orb_reduce_orbit(p0, p1, p, g, F->ctx);
    if (!fmpq_mpoly_is_zero(p1, F->ctx) || !fmpq_mpoly_sqrt(q, p0, F->ctx)
        || fmpq_mpoly_degree_si(q, g1, F->ctx) > 3)
    {
        strcpy(why, "lambda1 W on the family is not the square of a"
               " polynomial in gamma1 of degree <= 3: not done");
        bad = 1;
    }
    if (sign < 0)
        fmpq_mpoly_neg(q, q, F->ctx);
    for (i = 0; i < 4 && !bad; i++)
    {
        ulong e = i;
        slong x = orb_polysys_var(S, rn[i]);
        fmpq_mpoly_get_coeff_vars_ui(co, q, &g1, &e, 1, F->ctx);
        if (x >= 0)
            fam_add(F, x, co, one);
    }
    fmpq_mpoly_zero(co, F->ctx);
    for (i = 0; i < 3 && !bad; i++)
        if (orb_polysys_var(S, tn[i]) >= 0)
            fam_add(F, orb_polysys_var(S, tn[i]), co, one);
    fmpq_mpoly_clear(p, F->ctx); fmpq_mpoly_clear(g, F->ctx);
    fmpq_mpoly_clear(p0, F->ctx); fmpq_mpoly_clear(p1, F->ctx);
    fmpq_mpoly_clear(q, F->ctx); fmpq_mpoly_clear(co, F->ctx);
    fmpq_mpoly_clear(one, F->ctx);
    return bad;
}

