/*
    certify_box_orbit.c: the conditions "not identically zero on the
    orbit" of a derivation (rho, 2D(U + h), the factors of the cleared
    denominators) for every point of a box on the circle.

    A condition p is not identically zero on the circle at a point when
    one coefficient in gamma1 of one part of p reduced modulo the circle
    (p = p0 + gamma2 p1) is nonzero there.  With the relations of the
    branch substituted (the box unknowns left), a coefficient whose Arb
    ball over the box excludes 0 is nonzero at every point of it.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include "certify.h"

/* Returns 1 if some coefficient in gamma1 of q (relations substituted)
   has a ball over the box excluding 0. */
static int part_nonzero(const fmpq_mpoly_t q, const orb_cert_t c,
                        const orb_derived_t d, const orb_branch_t b)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    slong g1 = c->nvars, k, n;
    fmpq_mpoly_t P, D, C;
    arb_t v;
    int ok = 0;
    fmpq_mpoly_init(P, ctx);
    fmpq_mpoly_init(D, ctx);
    fmpq_mpoly_init(C, ctx);
    arb_init(v);
    orb_cert_box_subst(P, D, q, c, d, b);
    n = fmpq_mpoly_degree_si(P, g1, ctx);
    for (k = 0; k <= n && !ok; k++)
    {
        ulong e = k;
        fmpq_mpoly_get_coeff_vars_ui(C, P, &g1, &e, 1, ctx);
        if (fmpq_mpoly_is_zero(C, ctx))
            continue;
        orb_cert_box_eval(v, C, c, ctx, c->prec
                          + orb_cert_guard_bits(C, ctx));
        ok = !arb_contains_zero(v);
    }
    fmpq_mpoly_clear(P, ctx);
    fmpq_mpoly_clear(D, ctx);
    fmpq_mpoly_clear(C, ctx);
    arb_clear(v);
    return ok;
}

slong orb_cert_box_orbit_unproven(const orb_cert_t c, const orb_derived_t d,
                                  const orb_branch_t b)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    fmpq_mpoly_t q0, q1;
    slong i, bad = -1;
    fmpq_mpoly_init(q0, ctx);
    fmpq_mpoly_init(q1, ctx);
    for (i = 0; i < d->norbit && bad < 0; i++)
    {
        orb_reduce_orbit_frac(q0, q1, d->orbit[i].poly, d->g, d->g_den, ctx);
        if (!part_nonzero(q0, c, d, b) && !part_nonzero(q1, c, d, b))
            bad = i;
    }
    fmpq_mpoly_clear(q0, ctx);
    fmpq_mpoly_clear(q1, ctx);
    return bad;
}
