/* compare_point.c: the printed formulas at random rational points. */
#include <stdlib.h>
#include <string.h>
#include "compare_internal.h"
/* (orb_cmp_draw_point) Draws the values of the free parameters: A, C in [1/2, 2], c in
   (-9/10, 9/10), the others in [-1, 1], all nonzero. */
void orb_cmp_draw_point(fmpq * vals, char ** names, size_t n, orb_rand_t r)
{
    size_t i;
    for (i = 0; i < n; i++)
    {
        if (strcmp(names[i], "A") == 0 || strcmp(names[i], "C") == 0)
        {
            orb_rand_fmpq(vals + i, r, 1, 4, 32, 1);
            fmpq_div_2exp(vals + i, vals + i, 1);
        }
        else if (strcmp(names[i], "c") == 0)
        {
            fmpq_t t;
            fmpq_init(t);
            orb_rand_fmpq(vals + i, r, -1, 1, 40, 1);
            fmpq_set_si(t, 9, 10);
            fmpq_mul(vals + i, vals + i, t);
            fmpq_clear(t);
        }
        else
            orb_rand_fmpq(vals + i, r, -1, 1, 32, 1);
    }
}

/* Sets *res to e with the names[i] replaced by vals[i]. */
int orb_cmp_subs_values(sym_expr * res, const sym_expr e, char ** names,
                        const fmpq * vals, size_t n)
{
    sym_expr * v = calloc(n + 1, sizeof(sym_expr));
    sym_expr * x = calloc(n + 1, sizeof(sym_expr));
    size_t i;
    int st = SYM_OK;
    for (i = 0; i < n; i++)
    {
        sym_symbol(v + i, names[i]);
        sym_set_fmpq(x + i, vals + i);
    }
    st = sym_subs_list(res, e, n, v, x);
    for (i = 0; i < n; i++)
    {
        sym_free(v[i]);
        sym_free(x[i]);
    }
    free(v);
    free(x);
    return st;
}

/* Evaluates F (already at the point) on branch b of the system S:
   returns ORB_CMP_AGREE, ORB_CMP_NARROW (detail: the unknowns left) or ORB_CMP_DIFFER
   (detail: the value). */
static int on_branch(char * detail, size_t len, const sym_expr F,
                     const orb_branch_t b, const orb_polysys_t S)
{
    sym_expr * v = malloc(sizeof(sym_expr) * (S->nvars + 1));
    sym_expr * x = malloc(sizeof(sym_expr) * (b->nrel + 1));
    sym_expr * all = malloc(sizeof(sym_expr) * (S->nvars + 1));
    sym_expr e = NULL, n = NULL, d = NULL, q = NULL;
    slong i;
    int z = 0, verdict = ORB_CMP_DIFFER;
    char ** names;
    size_t nn = 0;

    for (i = 0; i < S->nvars; i++)
        sym_symbol(all + i, S->names[i]);
    for (i = 0; i < b->nrel; i++)
    {
        v[i] = all[b->rel_var[i]];
        sym_set_fmpq_mpoly(&n, b->rel_num->p + i, all, S->nvars, S->ctx);
        sym_set_fmpq_mpoly(&d, b->rel_den->p + i, all, S->nvars, S->ctx);
        sym_div(x + i, n, d);
        sym_free(n);
        sym_free(d);
    }
    if (sym_subs_list(&e, F, b->nrel, v, x) == SYM_OK
        && sym_normal(&q, e) == SYM_OK && sym_is_zero(&z, q) == SYM_OK)
    {
        if (z)
            verdict = ORB_CMP_AGREE;
        else if (sym_symbols(&names, &nn, q) == SYM_OK)
        {
            if (nn > 0)
            {
                size_t k, used = 0;
                verdict = ORB_CMP_NARROW;
                used += snprintf(detail + used, len - used,
                                 "holds on a sub-family only; the"
                                 " derivation leaves free, among");
                for (k = 0; k < nn && used < len; k++)
                    used += snprintf(detail + used, len - used, " %s",
                                     names[k]);
            }
            else
            {
                char * s = NULL;
                sym_get_str(&s, q, SYM_FORMAT_TEXT);
                snprintf(detail, len, "lhs - rhs = %s", s ? s : "?");
                sym_str_free(s);
            }
            sym_names_free(names, nn);
        }
    }
    else
        snprintf(detail, len, "evaluation failed: %s", sym_last_error());
    sym_free(e);
    sym_free(q);
    for (i = 0; i < b->nrel; i++)
        sym_free(x[i]);
    for (i = 0; i < S->nvars; i++)
        sym_free(all[i]);
    free(v);
    free(x);
    free(all);
    return verdict;
}

void orb_cmp_model_at(orb_model_t m, char ** fnames, const fmpq * vals,
                      size_t nfree)
{
    orb_err_t err;
    size_t i;
    orb_model_init(m);
    for (i = 0; i < nfree; i++)
    {
        char * s = fmpq_get_str(NULL, 10, vals + i);
        orb_model_set(m, fnames[i], s, err);
        flint_free(s);
    }
    orb_model_set(m, "K23", "0", err);
}

int orb_cmp_at_point(orb_cmp_formula_struct * fm, size_t nf, char ** fnames,
                     size_t nfree, fmpq * vals, const char * const * fix,
                     size_t nfix, orb_rand_t r, orb_err_t err)
{
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    sym_expr fixsym[8], fixval[8];
    size_t nfixed = 0;
    int * genuine;
    size_t i;
    slong j;
    int bad = 0;

    orb_cmp_draw_point(vals, fnames, nfree, r);
    orb_cmp_model_at(m, fnames, vals, nfree);
    /* the printed values of the names in fix[], at the point */
    for (i = 0; i < nfix; i++)
    {
        size_t k;
        for (k = 0; k < nf; k++)
            if (!fm[k].alt && strcmp(fm[k].e->lhs, fix[i]) == 0
                && strstr(fm[k].e->id, ".alt") == NULL)
            {
                sym_expr xs = NULL, v = NULL, w = NULL;
                sym_expr q = NULL;
                char * txt = NULL;
                sym_symbol(&xs, fix[i]);
                sym_sub(&v, xs, fm[k].F);
                if (orb_cmp_subs_values(&w, v, fnames, vals, nfree) == SYM_OK
                    && sym_normal(&q, w) == SYM_OK
                    && sym_get_str(&txt, q, SYM_FORMAT_TEXT) == SYM_OK)
                {
                    orb_model_set(m, fix[i], txt, err);
                    fixsym[nfixed] = NULL;
                    sym_symbol(fixsym + nfixed, fix[i]);
                    fixval[nfixed++] = q;
                    q = NULL;
                }
                sym_str_free(txt);
                sym_free(q);
                sym_free(xs);
                sym_free(v);
                sym_free(w);
                break;
            }
    }
    if (orb_derive_circle(d, m, 0, err))
    {
        orb_model_clear(m);
        return 1;
    }
    orb_solve_result_init(res, d->sys);
    if (orb_solve(res, d->sys, NULL) != ORB_SOLVE_COMPLETE)
        bad = orb_err_set(err, "the solver did not finish at a point");
    /* every branch counts: the printed family is an algebraic claim,
       whether its motions are real is a separate question */
    genuine = calloc(res->len + 1, sizeof(int));
    for (j = 0; j < res->len && !bad; j++)
    {
        orb_class_t cl;
        orb_class_init(cl, d->sys->nvars);
        orb_classify(cl, res->b + j, d, m, 1, r);
        genuine[j] = (cl->kind != ORB_CLASS_EQUILIBRIA);
        orb_class_clear(cl);
    }
    /* compare on the family of largest dimension at the point (the
       generic one; special branches would hide a missing freedom) */
    {
        slong maxdim = -1;
        for (j = 0; j < res->len; j++)
            if (genuine[j] && orb_branch_dim(res->b + j) > maxdim)
                maxdim = orb_branch_dim(res->b + j);
        for (j = 0; j < res->len; j++)
            if (genuine[j] && orb_branch_dim(res->b + j) < maxdim)
                genuine[j] = 0;
    }
    for (i = 0; i < nf && !bad; i++)
    {
        sym_expr e = NULL;
        int best = ORB_CMP_DIFFER, any = 0;
        char detail[512] = "", det[512];
        if (orb_cmp_subs_values(&e, fm[i].F, fnames, vals, nfree) != SYM_OK)
        {
            bad = orb_err_set(err, "%s", sym_last_error());
            break;
        }
        {
            /* the normalisation K23 = 0 */
            sym_expr k = NULL, z = NULL, w = NULL;
            sym_symbol(&k, "K23");
            sym_set_si(&z, 0);
            sym_subs(&w, e, k, z);
            sym_free(e);
            sym_free(k);
            sym_free(z);
            e = w;
            if (nfixed > 0)
            {
                sym_subs_list(&w, e, nfixed, fixsym, fixval);
                sym_free(e);
                e = w;
            }
        }
        for (j = 0; j < res->len; j++)
        {
            int v;
            if (!genuine[j])
                continue;
            any = 1;
            det[0] = '\0';
            v = on_branch(det, sizeof(det), e, res->b + j, d->sys);
            if (v < best || detail[0] == '\0')
            {
                if (v <= best)
                    snprintf(detail, sizeof(detail), "%s", det);
                if (v < best)
                    best = v;
            }
        }
        if (!any)
            fm[i].nogen++;
        else if (best == ORB_CMP_AGREE)
            fm[i].agree++;
        else if (best == ORB_CMP_NARROW)
        {
            fm[i].narrow++;
            snprintf(fm[i].detail, sizeof(fm[i].detail), "%s", detail);
        }
        else
        {
            size_t used;
            fm[i].differ++;
            used = snprintf(fm[i].detail, sizeof(fm[i].detail),
                            "%s at", detail);
            for (j = 0; j < (slong) nfree && used < sizeof(fm[i].detail);
                 j++)
            {
                char * s = fmpq_get_str(NULL, 10, vals + j);
                used += snprintf(fm[i].detail + used,
                                 sizeof(fm[i].detail) - used, " %s=%s",
                                 fnames[j], s);
                flint_free(s);
            }
            if (used < sizeof(fm[i].detail))
                snprintf(fm[i].detail + used, sizeof(fm[i].detail) - used,
                         " K23=0");
        }
        sym_free(e);
    }
    free(genuine);
    for (i = 0; i < nfixed; i++)
    {
        sym_free(fixsym[i]);
        sym_free(fixval[i]);
    }
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    return bad;
}
