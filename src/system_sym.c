/*
    system_sym.c: the discrete symmetries of a coefficient system, proven
    on the system itself, and their action on branches (system_sym.h).

    The group.  A turn R of the body frame by pi about a principal axis
    (R = diag(r1, r2, r3), r_i = +-1, r1 r2 r3 = 1) keeps I diagonal and
    maps a motion (gamma, omega) to (R gamma, R omega), a motion of the
    body with s -> R s, J -> R J R, k -> R k, K -> R K R, the same f and
    h.  Time reversal (t -> -t, omega -> -omega) maps a motion to one of
    the body with k -> -k, K -> -K and f -> -f.  Together (tau = +-1 for
    time reversal): s_i -> r_i s_i, J_ij -> r_i r_j J_ij, k_i -> tau r_i
    k_i, K_ij -> tau r_i r_j K_ij, f -> tau f; A, B, C, h unchanged.  The
    orbit gamma3 = g(gamma1) becomes gamma3 = r3 g(r1 gamma1) (for
    gamma3^2 = g: g(r1 gamma1)), which is again the ansatz when each
    constant c_k of g changes sign as r3 r1^k (r1^k); in the circulating
    case S = r(gamma1) + gamma2 t(gamma1) becomes rho r(r1 gamma1) +
    rho r2 gamma2 t(r1 gamma1), rho = +-1 (both tried).

    Every element is a change of signs of unknowns.  One is used only when
    it is proven to be a symmetry of this very system: the given values
    keep their sign, the ansatz maps onto itself exactly, and every
    equation and every nonzero condition of the system maps to plus or
    minus an equation, a nonzero condition of the system.  Then the
    solution set is mapped onto itself, so the image of every branch must
    lie in a branch of the same dimension (tests/t-symmetry.c checks the
    solver this way), and a family that solves the system lies in a
    branch as it stands: applying these symmetries to a known family
    cannot add a match (doc/known.md).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include "system_sym.h"

void orb_poly_sign_image(fmpq_mpoly_t r, const fmpq_mpoly_t p,
                         const int * eps, const fmpq_mpoly_ctx_t ctx)
{
    slong i, j, n = ctx->zctx->minfo->nvars, len;
    fmpq_mpoly_set(r, p, ctx);
    len = fmpq_mpoly_length(r, ctx);
    for (i = 0; i < len; i++)
    {
        int s = 1;
        for (j = 0; j < n; j++)
            if (eps[j] < 0 && (fmpq_mpoly_get_term_var_exp_si(r, i, j, ctx)
                               & 1))
                s = -s;
        if (s < 0)
            fmpz_neg(r->zpoly->coeffs + i, r->zpoly->coeffs + i);
    }
    fmpq_mpoly_reduce(r, ctx);  /* back to the canonical form */
}

static void vec_image(orb_solve_pvec_t v, const int * eps,
                      const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    for (i = 0; i < v->len; i++)
        orb_poly_sign_image(v->p + i, v->p + i, eps, ctx);
}

void orb_branch_sign_image(orb_branch_t out, const orb_branch_t b,
                           const int * eps, const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    orb_branch_set(out, b, ctx);
    vec_image(out->rel_num, eps, ctx);
    vec_image(out->rel_den, eps, ctx);
    vec_image(out->tri, eps, ctx);
    vec_image(out->nz, eps, ctx);
    vec_image(out->eqs, eps, ctx);
    for (i = 0; i < out->nrel; i++)
        if (eps[out->rel_var[i]] < 0)
            fmpq_mpoly_neg(out->rel_num->p + i, out->rel_num->p + i, ctx);
}

/* The sign of a model parameter (index pi) under (r, tau). */
static int param_sign(int pi, const int * r, int tau)
{
    const char * nm;
    if (pi < 0)
        return 0;
    nm = orb_param_names[pi];
    if (pi == ORB_P_A || pi == ORB_P_B || pi == ORB_P_C || pi == ORB_P_H)
        return 1;
    if (pi == ORB_P_F)
        return tau;
    if (pi == ORB_P_CC)
        return 0;               /* an ansatz constant: from g */
    if (nm[0] == 's')
        return r[nm[1] - '1'];
    if (nm[0] == 'k')
        return tau * r[nm[1] - '1'];
    if (nm[0] == 'K')
        return tau * r[nm[1] - '1'] * r[nm[2] - '1'];
    if (nm[0] == 'J')
        return r[nm[1] - '1'] * r[nm[2] - '1'];
    return 0;
}

/* Returns 1 if +-q is one of v[0..n). */
static int in_up_to_sign(const fmpq_mpoly_t q, const fmpq_mpoly_struct * v,
                         slong n, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t t;
    slong i;
    int found = 0;
    fmpq_mpoly_init(t, ctx);
    fmpq_mpoly_neg(t, q, ctx);
    for (i = 0; i < n && !found; i++)
        found = fmpq_mpoly_equal(q, v + i, ctx)
                || fmpq_mpoly_equal(t, v + i, ctx);
    fmpq_mpoly_clear(t, ctx);
    return found;
}

/* The sign that the turn r gives the ansatz constant of index i, read
   from the first term of the numerator of g (else of its denominator) in
   which it occurs: the orbit maps onto itself only if r3 g(r1 gamma1) =
   g, which make_eps then checks exactly. */
static int const_sign(const orb_derived_t d, slong i, const int * r)
{
    slong nu = d->sys->nvars, part, k;
    for (part = 0; part < 2; part++)
    {
        const fmpq_mpoly_struct * p = part == 0 ? d->g : d->g_den;
        slong len = fmpq_mpoly_length(p, d->full_ctx);
        for (k = 0; k < len; k++)
            if (fmpq_mpoly_get_term_var_exp_si(p, k, i, d->full_ctx))
            {
                slong e = fmpq_mpoly_get_term_var_exp_si(p, k, nu,
                                                         d->full_ctx);
                return (d->square || part == 1 ? 1 : r[2])
                       * (e % 2 ? r[0] : 1);
            }
    }
    return 1;
}

/* Sets eps for (r, tau, rho) on S; returns 0 if it is not a proven
   symmetry of S. */
static int make_eps(int * eps, const int * r, int tau, int rho,
                    const orb_derived_t d, const orb_model_t m,
                    const orb_polysys_t S)
{
    slong nu = d->sys->nvars, nf = fmpq_mpoly_ctx_nvars(d->full_ctx), i, j;
    int * fe = malloc(sizeof(int) * nf), ok = 1;
    fmpq_mpoly_t q;

    /* given values keep their sign */
    for (i = 0; i < ORB_NPARAMS && ok; i++)
        if (m->known[i] && !fmpq_is_zero(m->value + i)
            && param_sign(i, r, tau) < 0)
            ok = 0;
    /* the unknowns: model parameters by name, ansatz constants from g */
    for (i = 0; i < S->nvars && ok; i++)
    {
        const char * nm = S->names[i];
        eps[i] = param_sign(orb_param_index(nm), r, tau);
        if (i >= nu)            /* r0..r3, t0..t2 of the circulating case */
            eps[i] = rho * (nm[0] == 't' ? r[1] : 1)
                     * ((nm[1] - '0') % 2 ? r[0] : 1);
        else if (i >= d->nmodel || eps[i] == 0)
            eps[i] = const_sign(d, i, r);
    }
    /* the ansatz onto itself: r3 g(r1 gamma1) = g (g(r1 gamma1) = g) */
    fmpq_mpoly_init(q, d->full_ctx);
    for (j = 0; j < nf; j++)
        fe[j] = j < nu ? eps[j] : r[j - nu];
    if (ok)
    {
        /* g = N/M: r3 N(image) M = N M(image) */
        fmpq_mpoly_t qd;
        fmpq_mpoly_init(qd, d->full_ctx);
        orb_poly_sign_image(q, d->g, fe, d->full_ctx);
        if (!d->square && r[2] < 0)
            fmpq_mpoly_neg(q, q, d->full_ctx);
        fmpq_mpoly_mul(q, q, d->g_den, d->full_ctx);
        orb_poly_sign_image(qd, d->g_den, fe, d->full_ctx);
        fmpq_mpoly_mul(qd, qd, d->g, d->full_ctx);
        ok = fmpq_mpoly_equal(q, qd, d->full_ctx);
        fmpq_mpoly_clear(qd, d->full_ctx);
    }
    fmpq_mpoly_clear(q, d->full_ctx);
    free(fe);
    /* the system onto itself */
    fmpq_mpoly_init(q, S->ctx);
    for (i = 0; i < S->neqs && ok; i++)
    {
        orb_poly_sign_image(q, S->eqs + i, eps, S->ctx);
        ok = in_up_to_sign(q, S->eqs, S->neqs, S->ctx);
    }
    for (i = 0; i < S->nnonzero && ok; i++)
    {
        orb_poly_sign_image(q, S->nonzero + i, eps, S->ctx);
        ok = in_up_to_sign(q, S->nonzero, S->nnonzero, S->ctx);
    }
    fmpq_mpoly_clear(q, S->ctx);
    return ok;
}

void orb_sym_init(orb_sym_t G, const orb_derived_t d, const orb_model_t m,
                   const orb_polysys_t S)
{
    static const int turns[4][3] =
        { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
    static const char * const turn_name[4] =
        { "", "the turn by pi about axis 1", "the turn by pi about axis 2",
          "the turn by pi about axis 3" };
    int circ = (S == d->circ), tau, t, rho;
    memset(G, 0, sizeof(orb_sym_struct));
    G->nvars = S->nvars;
    for (tau = 1; tau >= -1; tau -= 2)
        for (t = 0; t < 4; t++)
            for (rho = 1; rho >= (circ ? -1 : 1); rho -= 2)
            {
                int * eps = malloc(sizeof(int) * (S->nvars + 1));
                if (G->n < ORB_SYM_MAX
                    && make_eps(eps, turns[t], tau, rho, d, m, S))
                {
                    G->eps[G->n] = eps;
                    snprintf(G->name[G->n], sizeof(G->name[0]), "%s%s%s",
                             tau < 0 ? "time reversal" : "",
                             tau < 0 && t > 0 ? " and " : "", turn_name[t]);
                    G->n++;
                    break;      /* one rho is enough */
                }
                free(eps);
            }
}

void orb_sym_clear(orb_sym_t G)
{
    slong i;
    for (i = 0; i < G->n; i++)
        free(G->eps[i]);
    memset(G, 0, sizeof(orb_sym_struct));
}
