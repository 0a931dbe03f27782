/* compare_exact.c: the printed family substituted into the system. */
#include <stdlib.h>
#include <string.h>
#include "compare_internal.h"

/* Builds the branch of the printed relations NAME = EXPR (the f relation
   from formula alt_f: 0 as printed, 1 read as the constant of (4)) in
   the unknowns of S.  Returns 0, or 1 if a relation cannot be used (msg
   says which). */
static int printed_branch(orb_branch_t b, const orb_cmp_formula_struct * fm,
                          size_t nf, int alt_f, const orb_polysys_t S,
                          char * msg, size_t len)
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

int orb_cmp_exact(char msg[2][1024], const orb_cmp_formula_struct * fm,
                  size_t nf, orb_err_t err)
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
        if (printed_branch(b, fm, nf, alt, d->sys, msg[alt], 1024))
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
    orb_derived_clear(d);
    orb_model_clear(m);
    return 0;
}
