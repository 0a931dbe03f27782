/*
    compare_time.c: the time solution (21)-(23) at one point.

    At a random rational point of the printed free parameters (K23 = 0) the
    derived family of largest dimension is taken with the evenness
    conditions the forms need (J23 = 0 and J13 as in 17.J13.alt, see
    compare_quartic.c); every unknown then has an exact value and, on the
    circle, gamma1dot^2 = G(gamma1) = (1 - c^2 - gamma1^2) W0(gamma1)/L0
    with W0 = w0 + w2 gamma1^2 and L0 = lambda1 constant (B = A).  The
    printed quadratures claim G = rate^2 (a^2 - gamma1^2)(gamma1^2 - b^2)
    (forms (21), (22)) or rate^2 (a^2 + gamma1^2)(b^2 - gamma1^2) (form
    (23)); here the exact G is set, and the printed closed forms a dn(u),
    b/dn(u), b cn(u) are checked against it in Arb balls.
*/
#include <stdlib.h>
#include <string.h>
#include "compare_time.h"
#include <arb_poly.h>
#include "jacobi.h"

void orb_cmp_time_init(orb_cmp_time_t T)
{
    memset(T, 0, sizeof(*T));
    fmpq_init(T->s2);
    fmpq_init(T->rate);
    fmpq_init(T->ratio);
    fmpq_init(T->l0);
    fmpq_init(T->w0);
    fmpq_init(T->w2);
    fmpq_poly_init(T->G);
}

void orb_cmp_time_clear(orb_cmp_time_t T)
{
    fmpq_clear(T->s2);
    fmpq_clear(T->rate);
    fmpq_clear(T->ratio);
    fmpq_clear(T->l0);
    fmpq_clear(T->w0);
    fmpq_clear(T->w2);
    fmpq_poly_clear(T->G);
    _fmpq_vec_clear(T->val, T->nvars);
    T->nvars = 0;
}

int orb_cmp_printed_at(fmpq_t x, const char * expr, const orb_cmp_defs_t D,
                       char ** fnames, const fmpq * vals, size_t nfree)
{
    sym_expr F = NULL, w = NULL;
    orb_err_t err;
    int bad = orb_cmp_formula(&F, expr, "0", D, err)
              || orb_cmp_subs_values(&w, F, fnames, vals, nfree) != SYM_OK
              || orb_cmp_number(x, w);
    sym_free(F);
    sym_free(w);
    return bad;
}

/* Sets r to the polynomial in gamma1 of p (full_ctx of d, free of gamma2)
   with the unknowns at val. */
static void at_point(fmpq_poly_t r, const fmpq_mpoly_t p, const fmpq * val,
                     const orb_derived_t d)
{
    slong nu = d->sys->nvars, i;
    fmpq_poly_struct * v = malloc(sizeof(fmpq_poly_struct) * (nu + 2));
    fmpq_poly_struct ** pv = malloc(sizeof(fmpq_poly_struct *) * (nu + 2));
    for (i = 0; i < nu + 2; i++)
    {
        fmpq_poly_init(v + i);
        pv[i] = v + i;
        if (i < nu)
            fmpq_poly_set_fmpq(v + i, val + i);
    }
    fmpq_poly_set_coeff_si(v + nu, 1, 1);
    fmpq_mpoly_compose_fmpq_poly(r, p, pv, d->full_ctx);
    for (i = 0; i < nu + 2; i++)
        fmpq_poly_clear(v + i);
    free(v);
    free(pv);
}

/* Sets the values of the unknowns on branch b with the free ones at the
   printed J13 (v13) and J23 = 0; returns 0, or 1 with T->why set. */
static int family_values(orb_cmp_time_t T, const orb_branch_t b,
                         const orb_polysys_t S, const fmpq_t v13)
{
    slong i, k;
    fmpq_t num, den;
    T->nvars = S->nvars;
    T->val = _fmpq_vec_init(S->nvars);
    if (b->tri->len > 0)
    {
        snprintf(T->why, sizeof(T->why), "the family has triangular"
                 " relations");
        return 1;
    }
    for (i = 0; i < S->nvars; i++)
    {
        if (orb_branch_is_dependent(b, i))
            continue;
        if (strcmp(S->names[i], "J13") == 0)
            fmpq_set(T->val + i, v13);
        else if (strcmp(S->names[i], "J23") != 0)
        {
            snprintf(T->why, sizeof(T->why), "the family leaves %s free"
                     " besides J13, J23", S->names[i]);
            return 1;
        }
    }
    fmpq_init(num);
    fmpq_init(den);
    for (k = 0; k < b->nrel; k++)
    {
        fmpq * const * pv = malloc(sizeof(fmpq *) * (S->nvars + 1));
        fmpq ** q = (fmpq **) pv;
        for (i = 0; i < S->nvars; i++)
            q[i] = T->val + i;
        fmpq_mpoly_evaluate_all_fmpq(num, b->rel_num->p + k, pv, S->ctx);
        fmpq_mpoly_evaluate_all_fmpq(den, b->rel_den->p + k, pv, S->ctx);
        free(q);
        if (fmpq_is_zero(den))
        {
            snprintf(T->why, sizeof(T->why), "the relation of %s has a"
                     " zero denominator", S->names[b->rel_var[k]]);
            break;
        }
        fmpq_div(T->val + b->rel_var[k], num, den);
    }
    fmpq_clear(num);
    fmpq_clear(den);
    return k < b->nrel;
}

int orb_cmp_time_at(orb_cmp_time_t T, const orb_cmp_defs_t D,
                    const char * rate_expr, const char * j13_expr,
                    char ** fnames, size_t nfree, const fmpq * vals,
                    orb_err_t err)
{
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b = NULL;
    fmpq_mpoly_t p0, p1;
    fmpq_poly_t w0, w1, l0, l1;
    fmpq_t v13, c;
    size_t i;
    slong j, used = 0;

    T->ok = 0;
    T->why[0] = '\0';
    fmpq_init(v13);
    fmpq_init(c);
    for (i = 0; i < nfree; i++)
        if (strcmp(fnames[i], "c") == 0)
            fmpq_set(c, vals + i);
    fmpq_mul(T->s2, c, c);
    fmpq_sub_si(T->s2, T->s2, 1);
    fmpq_neg(T->s2, T->s2);
    for (i = 0; i < nfree && used + 1 < (slong) sizeof(T->point); i++)
    {
        char * s = fmpq_get_str(NULL, 10, vals + i);
        used += snprintf(T->point + used, sizeof(T->point) - used, "%s%s=%s",
                         i ? " " : "", fnames[i], s);
        flint_free(s);
    }
    if (orb_cmp_printed_at(T->rate, rate_expr, D, fnames, vals, nfree)
        || orb_cmp_printed_at(T->ratio, "a1/a2", D, fnames, vals, nfree)
        || orb_cmp_printed_at(v13, j13_expr, D, fnames, vals, nfree))
    {
        fmpq_clear(v13);
        fmpq_clear(c);
        return orb_err_set(err, "time solution: a printed value is not a"
                           " number at %s", T->point);
    }
    orb_cmp_model_at(m, fnames, vals, nfree);
    if (orb_derive_circle(d, m, 0, err))
    {
        orb_model_clear(m);
        fmpq_clear(v13);
        fmpq_clear(c);
        return 1;
    }
    orb_solve_result_init(res, d->sys);
    orb_solve(res, d->sys, NULL);
    for (j = 0; j < res->len; j++)
        if (b == NULL || orb_branch_dim(res->b + j) > orb_branch_dim(b))
            b = res->b + j;
    fmpq_mpoly_init(p0, d->full_ctx);
    fmpq_mpoly_init(p1, d->full_ctx);
    fmpq_poly_init(w0);
    fmpq_poly_init(w1);
    fmpq_poly_init(l0);
    fmpq_poly_init(l1);
    if (b == NULL)
        snprintf(T->why, sizeof(T->why), "no derived family");
    else if (!family_values(T, b, d->sys, v13))
    {
        orb_reduce_circle(p0, p1, d->W, -1, d->c_value, d->full_ctx);
        at_point(w0, p0, T->val, d);
        at_point(w1, p1, T->val, d);
        orb_reduce_circle(p0, p1, d->lambda1, -1, d->c_value, d->full_ctx);
        at_point(l0, p0, T->val, d);
        at_point(l1, p1, T->val, d);
        if (!fmpq_poly_is_zero(w1) || !fmpq_poly_is_zero(l1))
            snprintf(T->why, sizeof(T->why), "gamma1dot^2 depends on the"
                     " sign of gamma2");
        else if (fmpq_poly_degree(l0) != 0)
            snprintf(T->why, sizeof(T->why), "lambda1 is not constant on"
                     " the circle");
        else if (fmpq_poly_degree(w0) != 2)
            snprintf(T->why, sizeof(T->why), "W0 has degree %ld, not 2",
                     (long) fmpq_poly_degree(w0));
        else
        {
            fmpq_t z;
            fmpq_init(z);
            fmpq_poly_get_coeff_fmpq(z, w0, 1);
            if (!fmpq_is_zero(z))
                snprintf(T->why, sizeof(T->why), "W0 is not even");
            else
            {
                fmpq_poly_t t;
                fmpq_poly_init(t);
                fmpq_poly_get_coeff_fmpq(T->w0, w0, 0);
                fmpq_poly_get_coeff_fmpq(T->w2, w0, 2);
                fmpq_poly_get_coeff_fmpq(T->l0, l0, 0);
                fmpq_poly_set_fmpq(t, T->s2);
                fmpq_poly_set_coeff_si(t, 2, -1);
                fmpq_poly_mul(T->G, t, w0);
                fmpq_poly_scalar_div_fmpq(T->G, T->G, T->l0);
                T->ok = 1;
                fmpq_poly_clear(t);
            }
            fmpq_clear(z);
        }
    }
    fmpq_mpoly_clear(p0, d->full_ctx);
    fmpq_mpoly_clear(p1, d->full_ctx);
    fmpq_poly_clear(w0);
    fmpq_poly_clear(w1);
    fmpq_poly_clear(l0);
    fmpq_poly_clear(l1);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    fmpq_clear(v13);
    fmpq_clear(c);
    return 0;
}

void orb_cmp_time_lead(fmpq_t lead, const orb_cmp_time_t T)
{
    fmpq_div(lead, T->w2, T->l0);
    fmpq_neg(lead, lead);
}

void orb_cmp_time_rho(fmpq_t rho, const orb_cmp_time_t T)
{
    fmpq_div(rho, T->w0, T->w2);
}

int orb_cmp_time_sign(const orb_cmp_time_t T, const fmpq_t x)
{
    /* G(sqrt(x)) = (s2 - x)(w0 + w2 x)/l0 */
    fmpq_t a, b;
    int s;
    fmpq_init(a);
    fmpq_init(b);
    fmpq_sub(a, T->s2, x);
    fmpq_mul(b, T->w2, x);
    fmpq_add(b, b, T->w0);
    fmpq_mul(a, a, b);
    fmpq_div(a, a, T->l0);
    s = fmpq_sgn(a);
    fmpq_clear(a);
    fmpq_clear(b);
    return s;
}

/* Sets g, gd to balls containing the printed gamma1(t) of form and its
   t-derivative (a2, b2, rate exact; 0 < m < 1 checked by the caller). */
static void closed_form(arb_t g, arb_t gd, int form, const fmpq_t a2,
                        const fmpq_t b2, const fmpq_t rate, const arb_t t,
                        slong prec)
{
    arb_t a, b, w, u, m, x;
    arb_ptr sn = _arb_vec_init(2), cn = _arb_vec_init(2),
            dn = _arb_vec_init(2);
    fmpq_t q;
    arb_init(a);
    arb_init(b);
    arb_init(w);
    arb_init(u);
    arb_init(m);
    arb_init(x);
    fmpq_init(q);
    arb_set_fmpq(a, a2, prec);
    arb_sqrt(a, a, prec);
    arb_set_fmpq(b, b2, prec);
    arb_sqrt(b, b, prec);
    if (form == 23)
    {
        /* u = sqrt(a^2 + b^2) rate t, modulus b/sqrt(a^2 + b^2) */
        fmpq_add(q, a2, b2);
        arb_set_fmpq(w, q, prec);
        arb_sqrt(w, w, prec);
        fmpq_div(q, b2, q);
    }
    else
    {
        /* u = a rate t, modulus sqrt(1 - b^2/a^2) */
        arb_set(w, a);
        fmpq_div(q, b2, a2);
        fmpq_sub_si(q, q, 1);
        fmpq_neg(q, q);
    }
    arb_set_fmpq(m, q, prec);
    arb_mul_fmpz(w, w, fmpq_numref(rate), prec);
    arb_div_fmpz(w, w, fmpq_denref(rate), prec);
    arb_mul(u, w, t, prec);
    orb_jacobi_jet(sn, cn, dn, u, m, 2, prec);
    if (form == 21)
    {
        arb_mul(g, a, dn, prec);                /* a dn(u) */
        arb_mul(gd, a, dn + 1, prec);
    }
    else if (form == 22)
    {
        arb_div(g, b, dn, prec);                /* b/dn(u) */
        arb_sqr(x, dn, prec);
        arb_div(gd, dn + 1, x, prec);
        arb_mul(gd, gd, b, prec);
        arb_neg(gd, gd);
    }
    else
    {
        arb_mul(g, b, cn, prec);                /* b cn(u) */
        arb_mul(gd, b, cn + 1, prec);
    }
    arb_mul(gd, gd, w, prec);
    _arb_vec_clear(sn, 2);
    _arb_vec_clear(cn, 2);
    _arb_vec_clear(dn, 2);
    arb_clear(a);
    arb_clear(b);
    arb_clear(w);
    arb_clear(u);
    arb_clear(m);
    arb_clear(x);
    fmpq_clear(q);
}

int orb_cmp_time_solution(char * detail, size_t len, const orb_cmp_time_t T,
                          int form, const fmpq_t a2, const fmpq_t b2,
                          const fmpq_t rate, slong prec)
{
    static const slong tn[] = { 0, 1, 1, 7, 3, 5 };
    static const slong td[] = { 1, 8, 3, 10, 2, 1 };
    arb_poly_t G;
    arb_t t, g, gd, r;
    int verdict = ORB_CMP_AGREE;
    size_t k;

    arb_poly_init(G);
    arb_init(t);
    arb_init(g);
    arb_init(gd);
    arb_init(r);
    arb_poly_set_fmpq_poly(G, T->G, prec);
    detail[0] = '\0';
    for (k = 0; k < sizeof(tn) / sizeof(tn[0]); k++)
    {
        arb_set_si(t, tn[k]);
        arb_div_si(t, t, td[k], prec);
        closed_form(g, gd, form, a2, b2, rate, t, prec);
        arb_poly_evaluate(r, G, g, prec);
        arb_submul(r, gd, gd, prec);
        arb_neg(r, r);                          /* gamma1dot^2 - G */
        if (!arb_contains_zero(r))
        {
            char * s = arb_get_str(r, 10, ARB_STR_NO_RADIUS);
            snprintf(detail, len, "gamma1dot^2 - G(gamma1) = %s at t ="
                     " %ld/%ld", s, (long) tn[k], (long) td[k]);
            flint_free(s);
            verdict = ORB_CMP_DIFFER;
            break;
        }
        if (mag_cmp_2exp_si(arb_radref(r), -prec / 2) > 0)
        {
            snprintf(detail, len, "the residual at t = %ld/%ld is not"
                     " resolved", (long) tn[k], (long) td[k]);
            verdict = ORB_CMP_TIME_UNRESOLVED;
            break;
        }
    }
    arb_poly_clear(G);
    arb_clear(t);
    arb_clear(g);
    arb_clear(gd);
    arb_clear(r);
    return verdict;
}

int orb_cmp_time_value(arb_t g, int form, const fmpq_t a2, const fmpq_t b2,
                       const fmpq_t rate, const arb_t t, slong prec)
{
    arb_t gd;
    arb_init(gd);
    closed_form(g, gd, form, a2, b2, rate, t, prec);
    arb_clear(gd);
    return arb_is_finite(g);
}
