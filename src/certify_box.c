/* certify_box.c: a box of free values: the balls of the unknowns over
   it, and statements 2 and 3 for every point of it (certify.h).

   A box unknown x_i in [lo_i, hi_i] is the ball of that interval; a
   dependent is its relation num/den evaluated over the box.  A
   polynomial is evaluated over the box twice, naively (term by term in
   the balls) and in the mean value form p(m) + sum dp/dx_i (box) (x_i -
   m_i) about the midpoint m, and the two balls intersected: both contain
   p at every point of the box. */
#include <stdlib.h>
#include <string.h>
#include "certify.h"

void orb_cert_box_eval(arb_t res, const fmpq_mpoly_t p, const orb_cert_t c,
                       const fmpq_mpoly_ctx_t ctx, slong prec)
{
    const orb_cert_box_struct * x = c->box;
    slong nv = ctx->zctx->minfo->nvars, i;
    arb_ptr mid = _arb_vec_init(nv + 1);
    fmpq_mpoly_t dp;
    arb_t t, u, w;
    arb_init(t);
    arb_init(u);
    arb_init(w);
    fmpq_mpoly_init(dp, ctx);
    orb_cert_mpoly_arb(res, p, x->x, ctx, prec);
    for (i = 0; i < nv; i++)
        if (i < c->nvars)
            arb_set_fmpq(mid + i, c->point + i, prec + 256);
        else
            arb_set(mid + i, x->x + i);
    orb_cert_mpoly_arb(t, p, mid, ctx, prec);
    for (i = 0; i < c->nvars; i++)
    {
        if (!x->vary[i] || fmpq_mpoly_degree_si(p, i, ctx) <= 0)
            continue;
        fmpq_mpoly_derivative(dp, p, i, ctx);
        orb_cert_mpoly_arb(u, dp, x->x, ctx, prec);
        arb_sub(w, x->x + i, mid + i, prec);
        arb_addmul(t, u, w, prec);
    }
    if (arb_intersection(u, res, t, prec))
        arb_swap(res, u);
    fmpq_mpoly_clear(dp, ctx);
    arb_clear(t);
    arb_clear(u);
    arb_clear(w);
    _arb_vec_clear(mid, nv + 1);
}

void orb_cert_box_subst(fmpq_mpoly_t P, fmpq_mpoly_t D,
                        const fmpq_mpoly_t p, const orb_cert_t c,
                        const orb_derived_t d, const orb_branch_t b)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    slong nu = c->nvars, i, k, e;
    slong * map = malloc(sizeof(slong) * (nu + 1));
    fmpq_mpoly_t n, m, t;
    fmpq_t q;
    fmpq_mpoly_init(n, ctx);
    fmpq_mpoly_init(m, ctx);
    fmpq_mpoly_init(t, ctx);
    fmpq_init(q);
    for (i = 0; i < nu; i++)
        map[i] = i;
    fmpq_mpoly_set(P, p, ctx);
    fmpq_mpoly_one(D, ctx);
    for (i = 0; i < nu; i++)
        if (!orb_branch_is_dependent(b, i) && !c->box->var[i])
            fmpq_mpoly_evaluate_one_fmpq(P, P, i, c->point + i, ctx);
    for (k = 0; k < b->nrel; k++)
    {
        slong v = b->rel_var[k];
        e = fmpq_mpoly_degree_si(P, v, ctx);
        if (e <= 0)
            continue;
        fmpq_mpoly_compose_fmpq_mpoly_gen(n, b->rel_num->p + k, map,
                                          d->sys->ctx, ctx);
        fmpq_mpoly_compose_fmpq_mpoly_gen(m, b->rel_den->p + k, map,
                                          d->sys->ctx, ctx);
        for (i = 0; i < nu; i++)
            if (!orb_branch_is_dependent(b, i) && !c->box->var[i])
            {
                fmpq_mpoly_evaluate_one_fmpq(n, n, i, c->point + i, ctx);
                fmpq_mpoly_evaluate_one_fmpq(m, m, i, c->point + i, ctx);
            }
        orb_solve_subst(t, P, v, n, m, ctx);
        fmpq_mpoly_swap(t, P, ctx);
        fmpq_mpoly_pow_ui(t, m, e, ctx);
        fmpq_mpoly_mul(D, D, t, ctx);
    }
    if (fmpq_mpoly_is_fmpq(D, ctx))
    {
        fmpq_mpoly_get_fmpq(q, D, ctx);
        fmpq_mpoly_scalar_div_fmpq(P, P, q, ctx);
        fmpq_mpoly_one(D, ctx);
    }
    fmpq_mpoly_clear(n, ctx);
    fmpq_mpoly_clear(m, ctx);
    fmpq_mpoly_clear(t, ctx);
    fmpq_clear(q);
    free(map);
}

void orb_cert_box_univ(arb_poly_t r, const fmpq_mpoly_t P, const arb_t D,
                       const orb_cert_t c, const orb_derived_t d,
                       slong prec)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    slong g1 = c->nvars, k, n = fmpq_mpoly_degree_si(P, g1, ctx);
    fmpq_mpoly_t C;
    arb_t v;
    fmpq_mpoly_init(C, ctx);
    arb_init(v);
    arb_poly_zero(r);
    for (k = 0; k <= n; k++)
    {
        ulong e = k;
        fmpq_mpoly_get_coeff_vars_ui(C, P, &g1, &e, 1, ctx);
        orb_cert_box_eval(v, C, c, ctx, prec + orb_cert_guard_bits(C, ctx));
        arb_div(v, v, D, prec);
        arb_poly_set_coeff_arb(r, k, v);
    }
    fmpq_mpoly_clear(C, ctx);
    arb_clear(v);
}

/* Returns 1 if p has positive degree in a box unknown. */
static int on_box(const fmpq_mpoly_t p, const orb_cert_t c,
                  const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    for (i = 0; i < c->nvars; i++)
        if (c->box->var[i] && fmpq_mpoly_degree_si(p, i, ctx) > 0)
            return 1;
    return 0;
}

void orb_cert_box_prepare(orb_cert_t c, const orb_derived_t d,
                          const orb_branch_t b)
{
    orb_cert_box_struct * x = c->box;
    const orb_polysys_struct * S = d->sys;
    slong i, k, p2 = c->prec + 256;
    arb_t n, m;
    if (x->x == NULL)
        x->x = _arb_vec_init(x->nalloc + 2);
    x->den_bad = -1;
    for (i = 0; i < c->nvars; i++)
        if (x->var[i])
        {
            arb_init(n);
            arb_set_fmpq(n, x->lo + i, p2);
            arb_set_fmpq(x->x + i, x->hi + i, p2);
            arb_union(x->x + i, x->x + i, n, p2);
            arb_clear(n);
        }
        else
            arb_set_fmpq(x->x + i, c->point + i, p2);
    if (!c->point_ok)
        return;
    arb_init(n);
    arb_init(m);
    for (k = 0; k < b->nrel; k++)
    {
        const fmpq_mpoly_struct * pn = b->rel_num->p + k,
                                * pd = b->rel_den->p + k;
        slong v = b->rel_var[k], g = FLINT_MAX(
            orb_cert_guard_bits(pn, S->ctx), orb_cert_guard_bits(pd, S->ctx));
        x->vary[v] = on_box(pn, c, S->ctx) || on_box(pd, c, S->ctx);
        if (!x->vary[v])
            continue;
        orb_cert_box_eval(n, pn, c, S->ctx, p2 + g);
        orb_cert_box_eval(m, pd, c, S->ctx, p2 + g);
        if (on_box(pd, c, S->ctx) && arb_contains_zero(m) && x->den_bad < 0)
            x->den_bad = k;
        arb_div(x->x + v, n, m, p2);
    }
    arb_clear(n);
    arb_clear(m);
}

void orb_cert_box_equations(orb_cert_t c, const orb_derived_t d,
                            const orb_branch_t b)
{
    orb_cert_stmt_struct * st = c->st + 1;
    const orb_polysys_struct * S = d->sys;
    slong i, bad = -1, nden = 0;
    arb_t v;
    char name[160];

    st->status = ORB_CERT_NOTPROVEN;
    if (!c->point_ok)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the midpoint"
                 " of the box is undefined (%s)", c->point_why);
        return;
    }
    arb_init(v);
    for (i = 0; i < S->neqs; i++)
    {
        orb_cert_box_eval(v, S->eqs + i, c, S->ctx, c->prec
                          + orb_cert_guard_bits(S->eqs + i, S->ctx));
        snprintf(name, sizeof(name), "equation %ld (%s)", (long) i + 1,
                 S->eq_origin[i]);
        orb_cert_add_ball(st, name, v, NULL);
        if (bad < 0 && !arb_contains_zero(v))
            bad = i;
    }
    for (i = 0; i < b->nrel; i++)
        if (on_box(b->rel_den->p + i, c, S->ctx))
        {
            orb_cert_box_eval(v, b->rel_den->p + i, c, S->ctx, c->prec
                              + orb_cert_guard_bits(b->rel_den->p + i,
                                                    S->ctx));
            snprintf(name, sizeof(name), "denominator of the relation of"
                     " %s", S->names[b->rel_var[i]]);
            orb_cert_add_ball(st, name, v, NULL);
            nden++;
        }
    arb_clear(v);
    if (bad >= 0)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: the ball of"
                 " %s over the box excludes 0: it vanishes at no point of"
                 " the box", st->balls[bad].name);
    }
    else if (c->st[0].status != ORB_CERT_PROVEN)
        snprintf(st->reason, sizeof(st->reason), "not proven: over a box"
                 " it rests on statement 1, which is not proven");
    else if (c->box->den_bad >= 0)
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of"
                 " the denominator of the relation of %s over the box"
                 " contains 0; split the box",
                 S->names[b->rel_var[c->box->den_bad]]);
    else
    {
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven for every point"
                 " of the box: by statement 1 each of the %ld equations"
                 " vanishes identically once the relations are substituted,"
                 " so wherever their denominators are nonzero (%ld depend on"
                 " the box, their balls over it exclude 0); the equations'"
                 " balls over the box contain 0 (the bound 10^-%ld on their"
                 " radius is for a point, not a box)", (long) S->neqs,
                 (long) nden, (long) c->in.digits);
    }
}

void orb_cert_box_nonzero(orb_cert_t c, const orb_derived_t d,
                          const orb_branch_t b)
{
    orb_cert_stmt_struct * st = c->st + 2;
    const orb_polysys_struct * S = d->sys;
    slong i, z, n = b->nz->len + S->nnonzero;
    int r, worst = 0;
    char name[160], first[160] = "";
    arb_t v;
    fmpq_t q;

    if (!c->point_ok)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: at the"
                 " midpoint of the box, a point of it, %s; it is a product"
                 " of nonzero conditions of the branch", c->point_why);
        return;
    }
    arb_init(v);
    fmpq_init(q);
    for (i = 0; i < n; i++)
    {
        const fmpq_mpoly_struct * p = orb_cert_condition(name, sizeof(name),
                                                         i, b, S);
        orb_cert_eval_exact(q, p, c->point, c->nvars, S->ctx);
        orb_cert_box_eval(v, p, c, S->ctx, c->prec
                          + orb_cert_guard_bits(p, S->ctx));
        orb_cert_add_ball(st, name, v, NULL);
        r = fmpq_is_zero(q) ? 1 : arb_contains_zero(v) ? 2 : 0;
        if (r > worst)
        {
            worst = r;
            strcpy(first, name);
        }
    }
    arb_clear(v);
    fmpq_clear(q);
    st->status = ORB_CERT_NOTPROVEN;
    if (worst == 1)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: the %s"
                 " vanishes at the midpoint of the box (exact): the box"
                 " contains a degenerate point", first);
    }
    else if (worst == 2)
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of"
                 " the %s over the box contains 0 (at the midpoint it is"
                 " nonzero); split the box", first);
    else if (c->box->den_bad >= 0)
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of"
                 " the denominator of the relation of %s over the box"
                 " contains 0; split the box",
                 S->names[b->rel_var[c->box->den_bad]]);
    else if ((z = orb_cert_orbit_zero(c, d)) >= 0)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: %s vanishes"
                 " identically on the orbit at the midpoint of the box"
                 " (exact): (5) is not defined there", d->orbit[z].name);
    }
    else if ((z = orb_cert_box_orbit_unproven(c, d, b)) >= 0)
        snprintf(st->reason, sizeof(st->reason), "not proven: %s is not"
                 " shown not identically zero on the orbit over the box (no"
                 " coefficient of it reduced modulo the circle has a ball"
                 " excluding 0); split the box", d->orbit[z].name);
    else
    {
        st->status = ORB_CERT_PROVEN;
        if (n == 0)
            snprintf(st->reason, sizeof(st->reason), "proven: the branch"
                     " and the system record no nonzero conditions"
                     " (vacuous), and no denominator of a relation depends"
                     " on the box or vanishes");
        else
            snprintf(st->reason, sizeof(st->reason), "proven for every"
                     " point of the box: the Arb ball of each of the %ld"
                     " conditions over the box excludes 0, and so do those"
                     " of the relations' denominators that depend on it;"
                     " the %ld conditions not identically zero on the orbit"
                     " (rho, 2D(U + h), the cleared denominators) are not at"
                     " any point of it (a coefficient reduced modulo the"
                     " circle has a ball excluding 0)",
                     (long) n, (long) d->norbit);
    }
}
