/*
    canonical.c: a printed form of a rational expression that depends only
    on its value: numerator and denominator expanded over Q in the
    alphabetically sorted symbols, in lex order, denominator monic.  (GiNaC's
    own printing orders terms by hash values that may change between runs.)
*/
#include <stdlib.h>
#include <string.h>
#include "orbital.h"

int orb_get_str_canonical(char ** out, const sym_expr e, orb_err_t err)
{
    sym_expr num = NULL, den = NULL, * vars = NULL;
    char ** names = NULL;
    size_t n = 0, i;
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t p, q;
    fmpq_t lc;
    char * ps, * qs;
    int bad = 0;

    *out = NULL;
    if (sym_numer_denom(&num, &den, e) != SYM_OK
        || sym_symbols(&names, &n, e) != SYM_OK)
    {
        sym_free(num);
        sym_free(den);
        return orb_err_set(err, "canonical form: %s", sym_last_error());
    }
    vars = malloc(sizeof(sym_expr) * (n + 1));
    for (i = 0; i < n; i++)
        sym_symbol(vars + i, names[i]);
    if (n == 0)     /* a constant: one variable that does not occur */
        sym_symbol(vars, "orbital_none");
    fmpq_mpoly_ctx_init(ctx, n > 0 ? n : 1, ORD_LEX);
    fmpq_mpoly_init(p, ctx);
    fmpq_mpoly_init(q, ctx);
    fmpq_init(lc);
    if (sym_get_fmpq_mpoly(p, num, vars, n ? n : 1, ctx) != SYM_OK
        || sym_get_fmpq_mpoly(q, den, vars, n ? n : 1, ctx) != SYM_OK)
        bad = orb_err_set(err, "canonical form: not a rational function"
                          " (%s)", sym_last_error());
    else if (fmpq_mpoly_is_zero(q, ctx))
        bad = orb_err_set(err, "canonical form: zero denominator");
    if (!bad)
    {
        const char ** nm = (const char **) names;
        const char * dummy[1] = { "x" };
        fmpq_mpoly_get_term_coeff_fmpq(lc, q, 0, ctx);
        fmpq_mpoly_scalar_div_fmpq(p, p, lc, ctx);
        fmpq_mpoly_scalar_div_fmpq(q, q, lc, ctx);
        ps = fmpq_mpoly_get_str_pretty(p, n ? nm : dummy, ctx);
        qs = fmpq_mpoly_get_str_pretty(q, n ? nm : dummy, ctx);
        *out = malloc(strlen(ps) + strlen(qs) + 8);
        if (fmpq_mpoly_is_one(q, ctx))
            sprintf(*out, "%s", ps);
        else
            sprintf(*out, "(%s)/(%s)", ps, qs);
        flint_free(ps);
        flint_free(qs);
    }
    fmpq_clear(lc);
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_clear(q, ctx);
    fmpq_mpoly_ctx_clear(ctx);
    for (i = 0; i < (n ? n : 1); i++)
        sym_free(vars[i]);
    free(vars);
    sym_names_free(names, n);
    sym_free(num);
    sym_free(den);
    return bad;
}
