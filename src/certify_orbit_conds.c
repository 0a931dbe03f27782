/*
    certify_orbit_conds.c: the conditions "not identically zero on the
    orbit" of a derivation (rho, 2D(U + h), the factors of the cleared
    denominators) at the exact point of a certificate.  Where one of them
    vanishes identically on the orbit, (5) is not defined there and the
    coefficient system says nothing about the motion.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include "certify.h"

/* p with the unknowns 0..nvars-1 of d->full_ctx set to the point. */
static void at_point(fmpq_mpoly_t r, const fmpq_mpoly_t p, const orb_cert_t c,
                     const orb_derived_t d)
{
    slong i;
    fmpq_mpoly_set(r, p, d->full_ctx);
    for (i = 0; i < orb_derived_nunknowns(d); i++)
        fmpq_mpoly_evaluate_one_fmpq(r, r, i, c->point + i, d->full_ctx);
}

slong orb_cert_orbit_zero(const orb_cert_t c, const orb_derived_t d)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    fmpq_mpoly_t g, gd, p;
    fmpq_mpoly_struct q[4];
    slong i, k, found = -1;
    fmpq_mpoly_init(g, ctx);
    fmpq_mpoly_init(gd, ctx);
    fmpq_mpoly_init(p, ctx);
    for (k = 0; k < 4; k++)
        fmpq_mpoly_init(q + k, ctx);
    at_point(g, d->g, c, d);
    at_point(gd, d->g_den, c, d);
    for (i = 0; i < d->norbit && found < 0; i++)
    {
        int zero = 1;
        at_point(p, d->orbit[i].poly, c, d);
        if (d->square)
            orb_reduce_orbit_sq(q, p, g, ctx);
        else
        {
            orb_reduce_orbit_frac(q, q + 1, p, g, gd, ctx);
            fmpq_mpoly_zero(q + 2, ctx);
            fmpq_mpoly_zero(q + 3, ctx);
        }
        for (k = 0; k < 4; k++)
            zero = zero && fmpq_mpoly_is_zero(q + k, ctx);
        if (zero)
            found = i;
    }
    for (k = 0; k < 4; k++)
        fmpq_mpoly_clear(q + k, ctx);
    fmpq_mpoly_clear(g, ctx);
    fmpq_mpoly_clear(gd, ctx);
    fmpq_mpoly_clear(p, ctx);
    return found;
}
