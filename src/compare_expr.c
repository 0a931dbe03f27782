/* compare_expr.c: printed formulas as expressions in the parameters. */
#include <stdlib.h>
#include <string.h>
#include "compare_internal.h"

int orb_cmp_defs_init(orb_cmp_defs_t D, const orb_paper_t p, orb_err_t err)
{
    size_t i;
    D->n = 0;
    D->sym = malloc(sizeof(sym_expr) * (p->n + 1));
    D->val = malloc(sizeof(sym_expr) * (p->n + 1));
    for (i = 0; i < p->n; i++)
    {
        const orb_paper_entry_struct * e = p->entry + i;
        sym_expr v = NULL;
        if (e->kind != ORB_PAPER_DEFINITION)
            continue;
        if (sym_parse(&v, e->rhs) != SYM_OK)
            return orb_err_set(err, "paper entry %s: %s", e->id,
                               sym_last_error());
        /* earlier definitions may occur in later ones */
        if (D->n > 0)
        {
            sym_expr w = NULL;
            if (sym_subs_list(&w, v, D->n, D->sym, D->val) != SYM_OK)
                return orb_err_set(err, "paper entry %s: %s", e->id,
                                   sym_last_error());
            sym_free(v);
            v = w;
        }
        sym_symbol(D->sym + D->n, e->lhs);
        D->val[D->n] = v;
        D->n++;
    }
    return 0;
}

void orb_cmp_defs_clear(orb_cmp_defs_t D)
{
    size_t i;
    for (i = 0; i < D->n; i++)
    {
        sym_free(D->sym[i]);
        sym_free(D->val[i]);
    }
    free(D->sym);
    free(D->val);
}

int orb_cmp_formula(sym_expr * res, const char * lhs, const char * rhs,
                    const orb_cmp_defs_t D, orb_err_t err)
{
    sym_expr l = NULL, r = NULL, d = NULL;
    int st = sym_parse(&l, lhs);
    if (st == SYM_OK)
        st = sym_parse(&r, rhs);
    if (st == SYM_OK)
        st = sym_sub(&d, l, r);
    sym_free(l);
    sym_free(r);
    if (st == SYM_OK && D->n > 0)
    {
        sym_expr w = NULL;
        st = sym_subs_list(&w, d, D->n, D->sym, D->val);
        sym_free(d);
        d = w;
    }
    if (st != SYM_OK)
    {
        sym_free(d);
        return orb_err_set(err, "formula '%s = %s': %s", lhs, rhs,
                           sym_last_error());
    }
    *res = d;
    return 0;
}

int orb_cmp_number(fmpq_t x, const sym_expr e)
{
    sym_expr num = NULL, den = NULL, v = NULL;
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t a, b;
    int bad = 1;
    fmpq_mpoly_ctx_init(ctx, 1, ORD_LEX);
    fmpq_mpoly_init(a, ctx);
    fmpq_mpoly_init(b, ctx);
    sym_symbol(&v, "orbital_none");
    if (sym_numer_denom(&num, &den, e) == SYM_OK
        && sym_get_fmpq_mpoly(a, num, &v, 1, ctx) == SYM_OK
        && sym_get_fmpq_mpoly(b, den, &v, 1, ctx) == SYM_OK
        && fmpq_mpoly_is_fmpq(a, ctx) && fmpq_mpoly_is_fmpq(b, ctx)
        && !fmpq_mpoly_is_zero(b, ctx))
    {
        fmpq_t u;
        fmpq_init(u);
        fmpq_mpoly_get_fmpq(x, a, ctx);
        fmpq_mpoly_get_fmpq(u, b, ctx);
        fmpq_div(x, x, u);
        fmpq_clear(u);
        bad = 0;
    }
    sym_free(num);
    sym_free(den);
    sym_free(v);
    fmpq_mpoly_clear(a, ctx);
    fmpq_mpoly_clear(b, ctx);
    fmpq_mpoly_ctx_clear(ctx);
    return bad;
}
