/* compare_exact.c: the printed family substituted into the system. */
#include <stdlib.h>
#include <string.h>
#include "compare_internal.h"

/* Returns 1 if id is one of the space-separated words of list. */
static int in_list(const char * list, const char * id)
{
    size_t n = strlen(id);
    const char * p = list;
    while ((p = strstr(p, id)) != NULL)
    {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
        p += n;
    }
    return 0;
}

/* Builds the branch of the printed relations NAME = EXPR (the f relation
   from formula alt_f: 0 as printed, 1 read as the constant of (4)) in
   the unknowns of S.  Returns 0, or 1 if a relation cannot be used (msg
   says which). */
static int printed_branch(orb_branch_t b, const orb_cmp_formula_struct * fm,
                          size_t nf, int alt_f, const char * skip,
                          const orb_polysys_t S, char * msg, size_t len)
{
    sym_expr * vars = malloc(sizeof(sym_expr) * S->nvars);
    sym_expr k22 = NULL, k11 = NULL;
    fmpq_mpoly_t n, d;
    size_t i;
    slong j;
    int bad = 0;

    for (j = 0; j < S->nvars; j++)
        sym_symbol(vars + j, S->names[j]);
    sym_symbol(&k22, "K22");
    sym_symbol(&k11, "K11");
    fmpq_mpoly_init(n, S->ctx);
    fmpq_mpoly_init(d, S->ctx);
    for (i = 0; i < nf && !bad; i++)
    {
        const char * x = fm[i].e->lhs;
        sym_expr xs = NULL, val = NULL, v2 = NULL, num = NULL, den = NULL;
        slong xi;
        if (strcmp(fm[i].e->id, "18") == 0 && fm[i].alt != alt_f)
            continue;
        if (strstr(fm[i].e->id, ".alt") != NULL)
            continue;           /* an alternative reading */
        if (skip != NULL && in_list(skip, fm[i].e->id))
            continue;           /* left to the derivation */
        if (fm[i].alt)
            x = "f";
        xi = orb_polysys_var(S, x);
        if (xi < 0)
            continue;           /* not of the form NAME = EXPR */
        /* value = x - (lhs - rhs); K22 = K11 by (16) */
        sym_symbol(&xs, x);
        sym_sub(&val, xs, fm[i].F);
        sym_subs(&v2, val, k22, k11);
        if (sym_numer_denom(&num, &den, v2) != SYM_OK
            || sym_get_fmpq_mpoly(n, num, vars, S->nvars, S->ctx) != SYM_OK
            || sym_get_fmpq_mpoly(d, den, vars, S->nvars, S->ctx) != SYM_OK)
        {
            bad = 1;
            snprintf(msg, len, "relation %s: %s", fm[i].e->id,
                     sym_last_error());
        }
        else if (orb_branch_is_dependent(b, xi))
        {
            bad = 1;
            snprintf(msg, len, "%s is fixed twice", x);
        }
        else if (!orb_branch_add_nonzero(b, d, S->ctx)
                 || !orb_branch_substitute(b, xi, n, d, S->ctx))
        {
            bad = 1;
            snprintf(msg, len, "relation %s: a denominator vanishes",
                     fm[i].e->id);
        }
        sym_free(xs); sym_free(val); sym_free(v2);
        sym_free(num); sym_free(den);
    }
    fmpq_mpoly_clear(n, S->ctx);
    fmpq_mpoly_clear(d, S->ctx);
    for (j = 0; j < S->nvars; j++)
        sym_free(vars[j]);
    free(vars);
    sym_free(k22);
    sym_free(k11);
    return bad;
}

/* Appends p, factored over Q, to buf (at *used, of size alloc). */
static void put_factored(char * buf, size_t * used, size_t alloc,
                         const fmpq_mpoly_t p, const char * const * names,
                         const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_factor_t f;
    slong i;
    fmpq_mpoly_factor_init(f, ctx);
    if (!fmpq_mpoly_factor(f, p, ctx) || f->num == 0)
    {
        char * t = fmpq_mpoly_get_str_pretty(p, (const char **) names, ctx);
        *used += snprintf(buf + *used, alloc - *used, "(%s)", t);
        flint_free(t);
    }
    else
    {
        char * c = fmpq_get_str(NULL, 10, f->constant);
        *used += snprintf(buf + *used, alloc - *used, "%s", c);
        flint_free(c);
        for (i = 0; i < f->num && *used < alloc; i++)
        {
            char * t = fmpq_mpoly_get_str_pretty(f->poly + i,
                                                 (const char **) names, ctx);
            *used += snprintf(buf + *used, alloc - *used, "*(%s)", t);
            if (fmpz_cmp_ui(f->exp + i, 1) > 0 && *used < alloc)
                *used += snprintf(buf + *used, alloc - *used, "^%ld",
                                  (long) fmpz_get_si(f->exp + i));
            flint_free(t);
        }
    }
    if (*used >= alloc)
        *used = alloc - 1;
    fmpq_mpoly_factor_clear(f, ctx);
}

/* The derived values of the contradicted NAME = EXPR formulas: every
   other printed relation (12)-(19) is imposed, the system is reduced by
   them and solved for what is left.  Writes the result to fix (a
   malloc'ed text, or NULL if nothing is contradicted). */
static void corrections(char ** fix, const orb_cmp_formula_struct * fm,
                        size_t nf, const orb_derived_t d)
{
    char skip[256] = "";
    orb_branch_t b;
    orb_polysys_t R;
    fmpq_mpoly_t r;
    char msg[256];
    size_t i, used = 0, alloc = 1 << 16;
    slong j, k;

    *fix = NULL;
    for (i = 0; i < nf; i++)
        if (fm[i].differ > 0 && !fm[i].alt
            && strstr(fm[i].e->id, ".alt") == NULL
            && orb_polysys_var(d->sys, fm[i].e->lhs) >= 0
            && strlen(skip) + strlen(fm[i].e->id) + 2 < sizeof(skip))
        {
            strcat(skip, " ");
            strcat(skip, fm[i].e->id);
        }
    if (skip[0] == '\0')
        return;
    orb_branch_init(b, d->sys->nvars);
    if (printed_branch(b, fm, nf, 0, skip, d->sys, msg, sizeof(msg)))
    {
        orb_branch_clear(b, d->sys->ctx);
        return;
    }
    orb_polysys_init(R, d->sys->nvars, (const char * const *) d->sys->names);
    fmpq_mpoly_init(r, d->sys->ctx);
    for (j = 0; j < d->sys->neqs; j++)
    {
        fmpq_mpoly_set(r, d->sys->eqs + j, d->sys->ctx);
        for (k = 0; k < b->nrel; k++)
            orb_solve_subst(r, r, b->rel_var[k], b->rel_num->p + k,
                            b->rel_den->p + k, d->sys->ctx);
        if (!fmpq_mpoly_is_zero(r, d->sys->ctx))
            orb_polysys_add_eq(R, r, d->sys->eq_origin[j]);
    }
    for (k = 0; k < b->nz->len; k++)
        orb_polysys_add_nonzero(R, b->nz->p + k, "printed denominator");
    *fix = malloc(alloc);
    used = snprintf(*fix, alloc, "With every other printed relation of"
                    " (12)-(19) imposed, %ld equations of the system remain;"
                    " solved for the contradicted unknowns:\n\n",
                    (long) R->neqs);
    {
        /* eliminate each contradicted unknown x from an equation of
           degree 1 in x and free of the others still unsolved */
        int solved[ORB_CMP_MAXF] = { 0 };
        size_t q, q2;
        int progress = 1;
        fmpq_mpoly_t a, c0;
        fmpq_mpoly_init(a, R->ctx);
        fmpq_mpoly_init(c0, R->ctx);
        while (progress)
        {
            progress = 0;
            for (q = 0; q < nf && !progress; q++)
            {
                slong x = orb_polysys_var(R, fm[q].e->lhs);
                if (fm[q].differ == 0 || fm[q].alt || x < 0 || solved[q]
                    || strstr(fm[q].e->id, ".alt") != NULL)
                    continue;
                for (j = 0; j < R->neqs && !progress; j++)
                {
                    int other = 0;
                    ulong e1 = 1, e0 = 0;
                    if (fmpq_mpoly_degree_si(R->eqs + j, x, R->ctx) != 1)
                        continue;
                    for (q2 = 0; q2 < nf; q2++)
                    {
                        slong y = orb_polysys_var(R, fm[q2].e->lhs);
                        if (q2 != q && fm[q2].differ > 0 && !fm[q2].alt
                            && strstr(fm[q2].e->id, ".alt") == NULL
                            && y >= 0 && !solved[q2]
                            && fmpq_mpoly_degree_si(R->eqs + j, y, R->ctx)
                               > 0)
                            other = 1;
                    }
                    if (other)
                        continue;
                    fmpq_mpoly_get_coeff_vars_ui(a, R->eqs + j, &x, &e1, 1,
                                                 R->ctx);
                    fmpq_mpoly_get_coeff_vars_ui(c0, R->eqs + j, &x, &e0, 1,
                                                 R->ctx);
                    fmpq_mpoly_neg(c0, c0, R->ctx);
                    {
                        /* lowest terms for printing */
                        fmpq_mpoly_t g;
                        fmpq_mpoly_init(g, R->ctx);
                        if (fmpq_mpoly_gcd(g, c0, a, R->ctx)
                            && !fmpq_mpoly_is_zero(g, R->ctx))
                        {
                            fmpq_mpoly_div(c0, c0, g, R->ctx);
                            fmpq_mpoly_div(a, a, g, R->ctx);
                        }
                        fmpq_mpoly_clear(g, R->ctx);
                    }
                    {
                        /* the denominator monic: a canonical form */
                        fmpq_t lc;
                        fmpq_init(lc);
                        fmpq_mpoly_get_term_coeff_fmpq(lc, a, 0, R->ctx);
                        fmpq_mpoly_scalar_div_fmpq(c0, c0, lc, R->ctx);
                        fmpq_mpoly_scalar_div_fmpq(a, a, lc, R->ctx);
                        fmpq_clear(lc);
                    }
                    used += snprintf(*fix + used, alloc - used, "    %s = ",
                                     R->names[x]);
                    put_factored(*fix, &used, alloc, c0,
                                 (const char * const *) R->names, R->ctx);
                    used += snprintf(*fix + used, alloc - used, "\n"
                                     "        / ");
                    put_factored(*fix, &used, alloc, a,
                                 (const char * const *) R->names, R->ctx);
                    used += snprintf(*fix + used, alloc - used, "\n\n");
                    if (used >= alloc)
                        used = alloc - 1;
                    for (k = 0; k < R->neqs; k++)
                        if (k != j)
                            orb_solve_subst(R->eqs + k, R->eqs + k, x, c0, a,
                                            R->ctx);
                    /* (a non-zero: the printed denominators and the
                       parameters are non-zero on the family) */
                    fmpq_mpoly_zero(R->eqs + j, R->ctx);
                    solved[q] = 1;
                    progress = 1;
                }
            }
        }
        for (j = 0, k = 0; j < R->neqs; j++)
            k += !fmpq_mpoly_is_zero(R->eqs + j, R->ctx);
        if (used < alloc)
            used += snprintf(*fix + used, alloc - used, "%s\n", k == 0
                             ? "and then every equation vanishes: these are"
                               " the derived formulas on the printed family."
                             : "but further equations remain: the printed"
                               " relations leave no such solution.");
        fmpq_mpoly_clear(a, R->ctx);
        fmpq_mpoly_clear(c0, R->ctx);
    }
    fmpq_mpoly_clear(r, d->sys->ctx);
    orb_polysys_clear(R);
    orb_branch_clear(b, d->sys->ctx);
}

int orb_cmp_exact(char msg[2][1024], char ** fix,
                  const orb_cmp_formula_struct * fm, size_t nf,
                  orb_err_t err)
{
    orb_model_t m;
    orb_derived_t d;
    int alt;

    orb_model_init(m);
    if (orb_derive_circle(d, m, 0, err))
    {
        orb_model_clear(m);
        return 1;
    }
    for (alt = 0; alt < 2; alt++)
    {
        orb_branch_t b;
        slong i, fails = 0;
        size_t used;
        orb_branch_init(b, d->sys->nvars);
        if (printed_branch(b, fm, nf, alt, NULL, d->sys, msg[alt], 1024))
        {
            orb_branch_clear(b, d->sys->ctx);
            continue;
        }
        used = 0;
        msg[alt][0] = '\0';
        for (i = 0; i < d->sys->neqs; i++)
            if (!orb_branch_check(b, d->sys->eqs + i, 1, d->sys->ctx))
            {
                if (fails++ < 12)
                    used += snprintf(msg[alt] + used, 1024 - used, "%s%s",
                                     fails > 1 ? "; " : "",
                                     d->sys->eq_origin[i]);
                if (used >= 1024)
                    used = 1023;
            }
        if (fails == 0)
            snprintf(msg[alt], 1024, "all %ld equations vanish (proven by"
                     " exact back-substitution)", (long) d->sys->neqs);
        else
        {
            char tmp[1024];
            snprintf(tmp, sizeof(tmp), "%ld of %ld equations do not vanish"
                     " (exact): %s%s", (long) fails, (long) d->sys->neqs,
                     msg[alt], fails > 12 ? "; ..." : "");
            memcpy(msg[alt], tmp, 1024);
        }
        orb_branch_clear(b, d->sys->ctx);
    }
    corrections(fix, fm, nf, d);
    orb_derived_clear(d);
    orb_model_clear(m);
    return 0;
}
