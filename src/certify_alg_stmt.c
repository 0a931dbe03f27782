/*
    certify_alg_stmt.c: statements 2, 3 and 6 of a certificate at a real
    algebraic point (certify.h, doc/certificate.md, "Algebraic points").
    An equation is proven to vanish by its exact reduction to 0 modulo the
    branch at the point (orb_cert_alg_zero), with its ball containing 0;
    a condition is proven nonzero by its ball excluding 0.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include "certify.h"

/* Adds the ball of p (in ctx, the unknowns first) at the point of c,
   named name, with the exact value 0 when zero is set. */
static void add_value(orb_cert_stmt_struct * st, const char * name,
                      const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx,
                      const orb_cert_t c, int zero, arb_t v)
{
    fmpq_t q;
    fmpq_init(q);
    orb_cert_mpoly_arb(v, p, c->alg->x, ctx,
                       c->prec + orb_cert_guard_bits(p, ctx));
    orb_cert_add_ball(st, name, v, zero ? q : NULL);
    fmpq_clear(q);
}

void orb_cert_alg_equations(orb_cert_t c, const orb_derived_t d)
{
    orb_cert_stmt_struct * st = c->st + 1;
    const orb_polysys_struct * S = d->sys;
    orb_cert_alg_struct * a = c->alg;
    slong i, bad = -1, open = -1, wide = -1;
    char name[96];
    mag_t tol, r;
    arb_t v;

    st->status = ORB_CERT_NOTPROVEN;
    if (!c->point_ok)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the point"
                 " is undefined (%s)", c->point_why);
        return;
    }
    arb_init(v);
    mag_init(tol);
    mag_init(r);
    mag_set_ui(tol, 10);
    mag_pow_ui_lower(tol, tol, c->in.digits);
    mag_inv_lower(tol, tol);
    /* the point itself */
    for (i = 0; i < S->nvars; i++)
        if (a->kind[i] != 0)
        {
            snprintf(name, sizeof(name), "the point: %s", S->names[i]);
            arb_set_round(v, a->x + i, c->prec);
            orb_cert_add_ball(st, name, v, NULL);
        }
    for (i = 0; i < S->neqs; i++)
    {
        int z = orb_cert_alg_zero(a, S->eqs + i, S->ctx);
        snprintf(name, sizeof(name), "equation %ld (%s)", (long) i + 1,
                 S->eq_origin[i]);
        add_value(st, name, S->eqs + i, S->ctx, c, z, v);
        arb_get_mag(r, v);
        if (bad < 0 && !arb_contains_zero(v))
            bad = i;
        if (open < 0 && !z)
            open = i;
        if (wide < 0 && mag_cmp(r, tol) > 0)
            wide = i;
    }
    if (bad >= 0)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: the ball of"
                 " equation %ld (%s) excludes 0 at the algebraic point",
                 (long) bad + 1, S->eq_origin[bad]);
    }
    else if (open >= 0)
        snprintf(st->reason, sizeof(st->reason), "not proven: equation %ld"
                 " (%s) does not reduce to 0 modulo the branch at the"
                 " algebraic point (its ball contains 0)", (long) open + 1,
                 S->eq_origin[open]);
    else if (wide >= 0)
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of"
                 " equation %ld contains 0 but its radius exceeds 10^-%ld at"
                 " %ld bits (precision too low); it is exactly 0",
                 (long) wide + 1, (long) c->in.digits, (long) c->prec);
    else
    {
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven: at the algebraic"
                 " point (the triangular unknowns real roots of their"
                 " relations, isolated by Arb) each of the %ld equations,"
                 " with the free values put in and the relations x = N/D"
                 " substituted, has pseudo-remainder 0 by the triangular"
                 " relations (exact; the denominators and initials are"
                 " nonzero there by their balls), and its Arb ball contains"
                 " 0 with |ball| <= 10^-%ld", (long) S->neqs,
                 (long) c->in.digits);
    }
    arb_clear(v);
    mag_clear(tol);
    mag_clear(r);
}

/* Returns 1 if p (in d->full_ctx, free of gamma2 and gamma3) is shown
   nonzero at the point of c at some dyadic gamma1: a ball excluding 0. */
static int nonzero_somewhere(const fmpq_mpoly_t p, const orb_cert_t c,
                             const orb_derived_t d)
{
    slong nf = fmpq_mpoly_ctx_nvars(d->full_ctx);
    slong nu = orb_derived_nunknowns(d), i, k;
    arb_ptr x = _arb_vec_init(nf);
    arb_t v;
    int found = 0;
    arb_init(v);
    for (i = 0; i < nu; i++)
        arb_set(x + i, c->alg->x + i);
    for (k = 1; k < 16 && !found; k++)
    {
        arb_set_si(x + nu, (k % 2 ? 1 : -1) * (k / 2 + 1));
        arb_mul_2exp_si(x + nu, x + nu, -3);
        orb_cert_mpoly_arb(v, p, x, d->full_ctx,
                           c->prec + orb_cert_guard_bits(p, d->full_ctx));
        found = !arb_contains_zero(v);
    }
    arb_clear(v);
    _arb_vec_clear(x, nf);
    return found;
}

/* The conditions not identically zero on the orbit at the algebraic
   point: returns -1 if each is shown nonzero, else the first one not
   shown (*zero = 1 if it reduces to 0 exactly). */
static slong orbit_unshown(int * zero, const orb_cert_t c,
                           const orb_derived_t d)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    fmpq_mpoly_struct q[4];
    slong i, k, found = -1, np = d->square ? 4 : 2;
    for (k = 0; k < 4; k++)
        fmpq_mpoly_init(q + k, ctx);
    *zero = 0;
    for (i = 0; i < d->norbit && found < 0; i++)
    {
        int shown = 0, z = 1;
        /* the parts of 1, gamma2 (and gamma3, gamma2 gamma3 on gamma3^2 =
           g) on the orbit */
        if (d->square)
            orb_reduce_orbit_sq(q, d->orbit[i].poly, d->g, ctx);
        else
            orb_reduce_orbit_frac(q, q + 1, d->orbit[i].poly, d->g,
                                  d->g_den, ctx);
        for (k = 0; k < np && !shown; k++)
            shown = nonzero_somewhere(q + k, c, d);
        for (k = 0; k < np && !shown && z; k++)
            z = orb_cert_alg_zero(c->alg, q + k, ctx);
        if (!shown)
        {
            found = i;
            *zero = z;
        }
    }
    for (k = 0; k < 4; k++)
        fmpq_mpoly_clear(q + k, ctx);
    return found;
}

void orb_cert_alg_nonzero(orb_cert_t c, const orb_derived_t d,
                          const orb_branch_t b)
{
    orb_cert_stmt_struct * st = c->st + 2;
    const orb_polysys_struct * S = d->sys;
    slong i, n = 0, z;
    int worst = 0, zero;
    char name[160], first[160] = "";
    arb_t v;

    if (!c->point_ok)
    {
        st->status = ORB_CERT_NOTPROVEN;
        snprintf(st->reason, sizeof(st->reason), "not proven: %s",
                 c->point_why);
        return;
    }
    arb_init(v);
    for (i = 0; i < b->nz->len + S->nnonzero; i++)
    {
        const fmpq_mpoly_struct * p = orb_cert_condition(name, sizeof(name),
                                                         i, b, S);
        int r = 0;
        add_value(st, name, p, S->ctx, c, 0, v);
        if (arb_contains_zero(v))
            r = orb_cert_alg_zero_gcd(c->alg, p, S->ctx) ? 1 : 2;
        n++;
        if ((r == 1 && worst != 1) || (r == 2 && worst == 0))
        {
            strcpy(first, name);
            worst = r;
        }
    }
    arb_clear(v);
    st->status = worst == 1 ? ORB_CERT_DISPROVEN : worst == 2
                 ? ORB_CERT_NOTPROVEN : ORB_CERT_PROVEN;
    if (worst == 1)
        snprintf(st->reason, sizeof(st->reason), "disproven: the %s"
                 " vanishes at the algebraic point (exact: its reduction r"
                 " modulo the branch is 0, or r and the last triangular"
                 " relation T it involves share a factor whose cofactor in"
                 " T is nonzero there, or r divides T over the values"
                 " before it with a quotient nonzero there): the point is"
                 " degenerate", first);
    else if (worst == 2)
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of"
                 " %s contains 0 at %ld bits, and it does not reduce to 0"
                 " modulo the branch at the point", first, (long) c->prec);
    else
        snprintf(st->reason, sizeof(st->reason), "proven: each of the %ld"
                 " conditions has an Arb ball excluding 0 at the algebraic"
                 " point", (long) n);
    if (st->status == ORB_CERT_DISPROVEN)
        return;
    z = orbit_unshown(&zero, c, d);
    if (z >= 0 && zero)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: %s vanishes"
                 " identically on the orbit at the algebraic point (exact"
                 " reduction): (5) is not defined on it", d->orbit[z].name);
    }
    else if (z >= 0)
    {
        st->status = ORB_CERT_NOTPROVEN;
        snprintf(st->reason, sizeof(st->reason), "not proven: %s, reduced"
                 " modulo the orbit, is not shown nonzero at the algebraic"
                 " point (no ball at gamma1 = +-k/8 excludes 0)",
                 d->orbit[z].name);
    }
    else
    {
        size_t len = strlen(st->reason);
        snprintf(st->reason + len, sizeof(st->reason) - len, "; the %ld"
                 " conditions not identically zero on the orbit (rho,"
                 " 2D(U + h), the cleared denominators), reduced modulo the"
                 " orbit, are not: each has a ball excluding 0 at some"
                 " gamma1 = +-k/8", (long) d->norbit);
    }
}

void orb_cert_alg_direct(orb_cert_t c, const orb_polysys_t D)
{
    orb_cert_stmt_struct * st = c->st + 5;
    slong k, open = -1, bad = -1;
    arb_t v;
    arb_init(v);
    for (k = 0; k < D->neqs && bad < 0; k++)
    {
        if (orb_cert_alg_zero(c->alg, D->eqs + k, D->ctx))
            continue;
        orb_cert_mpoly_arb(v, D->eqs + k, c->alg->x, D->ctx, c->prec
                           + orb_cert_guard_bits(D->eqs + k, D->ctx));
        if (!arb_contains_zero(v))
            bad = k;
        else if (open < 0)
            open = k;
    }
    arb_clear(v);
    if (bad >= 0)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: the equation"
                 " %s of the direct route from (1) has a ball excluding 0"
                 " at the algebraic point", D->eq_origin[bad]);
    }
    else if (open >= 0)
    {
        st->status = ORB_CERT_NOTPROVEN;
        snprintf(st->reason, sizeof(st->reason), "not proven: the equation"
                 " %s of the direct route from (1) does not reduce to 0"
                 " modulo the branch at the algebraic point (its ball"
                 " contains 0)", D->eq_origin[open]);
    }
    else
    {
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven: the %ld"
                 " equations of the direct route from (1) (omega = psidot"
                 " gamma + gamma1dot (T x gamma) on the orbit, the Euler"
                 " equations reduced modulo it; (5) is not used) reduce to"
                 " 0 modulo the branch at the algebraic point (exact):"
                 " (1) holds identically along the orbit",
                 (long) D->neqs);
    }
}

/* Returns 1 if a condition of b or S whose unknowns are all triangular
   is shown to vanish at the point of c, its name in name. */
static int fibre_zero(char * name, size_t len, const orb_cert_t c,
                      const orb_branch_t b, const orb_polysys_struct * S)
{
    slong i, v;
    int zero = 0;
    arb_t x;
    arb_init(x);
    for (i = 0; i < b->nz->len + S->nnonzero && !zero; i++)
    {
        const fmpq_mpoly_struct * p = orb_cert_condition(name, len, i, b, S);
        int tri = 1;
        for (v = 0; v < S->nvars && tri; v++)
            tri = c->alg->kind[v] == 1
                  || fmpq_mpoly_degree_si(p, v, S->ctx) <= 0;
        if (!tri)
            continue;
        orb_cert_mpoly_arb(x, p, c->alg->x, S->ctx,
                           c->prec + orb_cert_guard_bits(p, S->ctx));
        zero = arb_contains_zero(x)
               && orb_cert_alg_zero_gcd(c->alg, p, S->ctx);
    }
    arb_clear(x);
    return zero;
}

int orb_cert_alg_degenerate(char * name, size_t len, const fmpq * vals,
                            const orb_branch_t b, const orb_derived_t d,
                            int fibre)
{
    orb_cert_t c;
    int degenerate = 0;
    orb_cert_init(c);
    c->in.digits = 30;
    c->prec = orb_cert_prec(c->in.digits);
    orb_cert_alg_request(c, b, d->sys);
    if (name != NULL && len > 0)
        name[0] = '\0';
    if (orb_cert_point(c, b, d, vals, NULL) != 0)
        degenerate = 0;
    else if (fibre)
        degenerate = fibre_zero(name, len, c, b, d->sys);
    else if (c->point_ok)
    {
        orb_cert_alg_nonzero(c, d, b);
        degenerate = c->st[2].status == ORB_CERT_DISPROVEN;
        if (degenerate && name != NULL)
            snprintf(name, len, "%s", c->st[2].reason);
    }
    else
    {
        /* a denominator of the relations not shown nonzero: zero? */
        slong k;
        for (k = 0; k < b->nrel && !degenerate; k++)
            degenerate = orb_cert_alg_zero_gcd(c->alg, b->rel_den->p + k,
                                               d->sys->ctx);
        if (degenerate && name != NULL)
            snprintf(name, len, "%s", c->point_why);
    }
    orb_cert_clear(c);
    return degenerate;
}
