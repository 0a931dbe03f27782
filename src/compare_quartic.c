/*
    compare_quartic.c: what the time-solution forms (21)-(23) need.

    Their quadratures integrate 1/sqrt of a quartic even in gamma1.  On the
    circle gamma1dot^2 = gamma2^2 W / lambda1, with lambda1 = C A (1 - c^2)
    a constant when B = A; so the forms need W = W0(gamma1) + gamma2
    W1(gamma1) (reduced on the circle) with W1 = 0 and W0 even.  At random
    rational points of the printed free parameters (K23 = 0) the derived
    family of largest dimension is substituted into W and these conditions
    are solved; the printed J13 and J23 = 0 are checked against them.
*/
#include <stdlib.h>
#include <string.h>
#include "compare_internal.h"

/* Maps p (in the unknowns of S) into the full context of d (unknowns,
   gamma1, gamma2). */
static void to_full_ctx(fmpq_mpoly_t r, const fmpq_mpoly_t p,
                        const orb_derived_t d)
{
    slong n = d->sys->nvars, i;
    slong * map = malloc(sizeof(slong) * (n + 1));
    for (i = 0; i < n; i++)
        map[i] = i;
    if (n > 0)
        fmpq_mpoly_compose_fmpq_mpoly_gen(r, p, map, d->sys->ctx,
                                          d->full_ctx);
    else
    {
        fmpq_t c;
        fmpq_init(c);
        fmpq_mpoly_get_fmpq(c, p, d->sys->ctx);
        fmpq_mpoly_set_fmpq(r, c, d->full_ctx);
        fmpq_clear(c);
    }
    free(map);
}

/* Sets x to the value at the point of the right side of formula f
   (NAME = EXPR); returns 0, or 1 if it is not a number. */
static int printed_value(fmpq_t x, const orb_cmp_formula_struct * f,
                         char ** fnames, const fmpq * vals, size_t nfree)
{
    sym_expr xs = NULL, v = NULL, w = NULL;
    int bad;
    sym_symbol(&xs, f->e->lhs);
    sym_sub(&v, xs, f->F);
    bad = orb_cmp_subs_values(&w, v, fnames, vals, nfree) != SYM_OK
          || orb_cmp_number(x, w);
    sym_free(xs);
    sym_free(v);
    sym_free(w);
    return bad;
}

int orb_cmp_quartic(char * out, size_t len, const orb_cmp_formula_struct * fm,
                    size_t nf, char ** fnames, size_t nfree, fmpq * vals,
                    long npoints, ulong seed, orb_err_t err)
{
    long pt, holds[4] = { 0, 0, 0, 0 }, tried = 0;
    size_t used = 0, q;
    slong cand[4], ncand = 0, j23 = -1, c;
    orb_rand_t r;
    int bad = 0;

    for (q = 0; q < nf; q++)
    {
        if (fm[q].alt)
            continue;
        if (strcmp(fm[q].e->lhs, "J13") == 0 && ncand < 4)
            cand[ncand++] = (slong) q;
        if (strcmp(fm[q].e->lhs, "J23") == 0 && j23 < 0)
            j23 = (slong) q;
    }

    orb_rand_init(r, seed + 1000);
    for (pt = 0; pt < npoints && !bad; pt++)
    {
        orb_model_t m;
        orb_derived_t d;
        orb_solve_result_t res, res2;
        orb_polysys_t E;
        fmpq_mpoly_t W0, W1, t, n, den;
        const orb_branch_struct * b = NULL;
        slong j, k, cvar;

        orb_cmp_draw_point(vals, fnames, nfree, r);
        orb_cmp_model_at(m, fnames, vals, nfree);
        if (orb_derive_circle(d, m, 0, err))
        {
            orb_model_clear(m);
            return 1;
        }
        orb_solve_result_init(res, d->sys);
        orb_solve(res, d->sys, NULL);
        for (j = 0; j < res->len; j++)
            if (b == NULL || orb_branch_dim(res->b + j) > orb_branch_dim(b))
                b = res->b + j;
        fmpq_mpoly_init(W0, d->full_ctx);
        fmpq_mpoly_init(W1, d->full_ctx);
        fmpq_mpoly_init(t, d->full_ctx);
        fmpq_mpoly_init(n, d->full_ctx);
        fmpq_mpoly_init(den, d->full_ctx);
        fmpq_mpoly_set(t, d->W, d->full_ctx);
        for (k = 0; b != NULL && k < b->nrel; k++)
        {
            to_full_ctx(n, b->rel_num->p + k, d);
            to_full_ctx(den, b->rel_den->p + k, d);
            orb_solve_subst(t, t, b->rel_var[k], n, den, d->full_ctx);
        }
        cvar = -1;
        orb_reduce_circle(W0, W1, t, cvar, d->c_value, d->full_ctx);
        orb_polysys_init(E, d->sys->nvars,
                         (const char * const *) d->sys->names);
        orb_polysys_add_coeffs(E, W1, d->full_ctx, -1, "gamma2 part");
        orb_polysys_add_coeffs(E, W0, d->full_ctx, 1, "odd part");
        tried++;
        orb_solve_result_init(res2, E);
        orb_solve(res2, E, NULL);
        /* each reading of J13, with the printed J23, against E */
        for (c = 0; c < ncand; c++)
        {
            fmpq_t v13, v23;
            slong i13 = orb_polysys_var(E, "J13"),
                  i23 = orb_polysys_var(E, "J23");
            fmpq_mpoly_t q1;
            int ok = 1;
            fmpq_init(v13);
            fmpq_init(v23);
            ok = !printed_value(v13, fm + cand[c], fnames, vals, nfree)
                 && (j23 < 0
                     || !printed_value(v23, fm + j23, fnames, vals, nfree));
            fmpq_mpoly_init(q1, E->ctx);
            for (k = 0; k < E->neqs && ok; k++)
            {
                fmpq_mpoly_set(q1, E->eqs + k, E->ctx);
                if (i13 >= 0)
                    fmpq_mpoly_evaluate_one_fmpq(q1, q1, i13, v13, E->ctx);
                if (i23 >= 0)
                    fmpq_mpoly_evaluate_one_fmpq(q1, q1, i23, v23, E->ctx);
                ok = fmpq_mpoly_is_zero(q1, E->ctx);
            }
            holds[c] += ok;
            fmpq_mpoly_clear(q1, E->ctx);
            fmpq_clear(v13);
            fmpq_clear(v23);
        }
        if (pt == 0)
        {
            used += snprintf(out + used, len - used, "At the first point,"
                             " the evenness conditions (%ld polynomial"
                             " equations) solve to:\n\n", (long) E->neqs);
            for (j = 0; j < res2->len && used < len; j++)
                for (k = 0; k < res2->b[j].nrel && used < len; k++)
                {
                    char * s = orb_branch_rel_str(res2->b + j, k,
                                   (const char * const *) E->names, E->ctx);
                    used += snprintf(out + used, len - used,
                                     "    branch %ld: %s\n", (long) j + 1, s);
                    free(s);
                }
            if (used < len)
                used += snprintf(out + used, len - used, "\n");
        }
        orb_solve_result_clear(res2);
        orb_polysys_clear(E);
        fmpq_mpoly_clear(W0, d->full_ctx);
        fmpq_mpoly_clear(W1, d->full_ctx);
        fmpq_mpoly_clear(t, d->full_ctx);
        fmpq_mpoly_clear(n, d->full_ctx);
        fmpq_mpoly_clear(den, d->full_ctx);
        orb_solve_result_clear(res);
        orb_derived_clear(d);
        orb_model_clear(m);
    }
    for (c = 0; c < ncand && used < len; c++)
        used += snprintf(out + used, len - used, "- J13 as in %s%s, with"
                         " J23 = 0 of (17): the evenness conditions hold at"
                         " %ld of %ld points%s\n", fm[cand[c]].e->id,
                         strstr(fm[cand[c]].e->id, ".alt")
                         ? " (the alternative reading)" : " (as printed)",
                         holds[c], tried, holds[c] == tried
                         ? ": J13 and J23 = 0 are the extra conditions the"
                           " forms need, beyond the family" : "");
    return bad;
}
