/*
    certify_alg_period.c: statement 5 on gamma3 = g(gamma1) at a real
    algebraic point (certify.h, doc/certificate.md, "Algebraic points").

    gamma1dot^2 = num/den is built as in certify_curve_period.c, but in
    the unknowns and gamma1 (the free values put in, the triangular and
    dependent unknowns kept): gamma2^2 = R/M^2, R = M^2 (1 - x^2) - N^2,
    each part of 2D(U + h) and rho split by the parity in gamma2.  The
    part odd in gamma2 must reduce to 0 modulo the branch at the point
    (exact).  Each coefficient of num and den in gamma1 is exactly 0 by
    the same reduction, or else a ball; the leading ones must exclude 0.
    Arb cannot isolate a multiple root of a ball polynomial, so the roots
    of num come from its norm in Q[gamma1] (factored_roots), with their
    multiplicities.  The motion turns at the real roots a < q < b nearest
    statement 4's q, den has no real root in [a, b], and T = 2 int_a^b
    dx/sqrt(G) is Arb's rigorous Gauss-Legendre as on a rational point.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include <arb_fmpz_poly.h>
#include <flint/fmpz_poly_factor.h>
#include "certify.h"

/* Sets u, *J with p = (u + gamma2 odd)/M^J on the orbit (gamma2^2 =
   R/M^2), in the unknowns and gamma1, and odd_out to odd unless it is
   NULL; returns 1 if odd reduces to 0 modulo the branch at the point. */
static int parts(fmpq_mpoly_t u, fmpq_mpoly_t odd_out, slong * J,
                 const fmpq_mpoly_t p0, const fmpq_mpoly_t R,
                 const fmpq_mpoly_t M, orb_cert_t c, const orb_derived_t d)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    slong v2 = orb_derived_nunknowns(d) + 1, e, j;
    fmpq_mpoly_t p, cj, t, odd;
    ulong ex;
    int even;
    fmpq_mpoly_init(p, ctx);
    fmpq_mpoly_init(cj, ctx);
    fmpq_mpoly_init(t, ctx);
    fmpq_mpoly_init(odd, ctx);
    orb_cert_alg_put_free(p, c->alg, p0, ctx);
    e = fmpq_mpoly_degree_si(p, v2, ctx);
    *J = e < 0 ? 0 : 2 * (e / 2);
    fmpq_mpoly_zero(u, ctx);
    for (j = 0; j <= e; j++)
    {
        ex = (ulong) j;
        fmpq_mpoly_get_coeff_vars_ui(cj, p, &v2, &ex, 1, ctx);
        fmpq_mpoly_pow_ui(t, R, (ulong) (j / 2), ctx);
        fmpq_mpoly_mul(cj, cj, t, ctx);
        fmpq_mpoly_pow_ui(t, M, (ulong) (*J - 2 * (j / 2)), ctx);
        fmpq_mpoly_mul(cj, cj, t, ctx);
        fmpq_mpoly_add(j % 2 ? odd : u, j % 2 ? odd : u, cj, ctx);
    }
    even = fmpq_mpoly_is_zero(odd, ctx)
           || orb_cert_alg_zero(c->alg, odd, ctx);
    if (odd_out != NULL)
        fmpq_mpoly_swap(odd_out, odd, ctx);
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_clear(cj, ctx);
    fmpq_mpoly_clear(t, ctx);
    fmpq_mpoly_clear(odd, ctx);
    return even;
}

/* Sets P to p (in the unknowns and gamma1) at the point as a polynomial in
   gamma1 with ball coefficients, each exactly 0 where p's coefficient
   reduces to 0; returns 0, or 1 if the leading coefficient left is not
   shown nonzero. */
static int ball_poly(arb_poly_t P, const fmpq_mpoly_t p, orb_cert_t c,
                     const orb_derived_t d, slong prec)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    slong x = orb_derived_nunknowns(d), e = fmpq_mpoly_degree_si(p, x, ctx);
    slong j, nf = fmpq_mpoly_ctx_nvars(ctx), i;
    arb_ptr xb = _arb_vec_init(nf);
    fmpq_mpoly_t cj;
    arb_t v;
    ulong ex;
    int top = 1, bad = 0;
    fmpq_mpoly_init(cj, ctx);
    arb_init(v);
    for (i = 0; i < x; i++)
        arb_set(xb + i, c->alg->x + i);
    arb_poly_zero(P);
    for (j = e; j >= 0; j--)
    {
        ex = (ulong) j;
        fmpq_mpoly_get_coeff_vars_ui(cj, p, &x, &ex, 1, ctx);
        if (fmpq_mpoly_is_zero(cj, ctx)
            || (top && orb_cert_alg_zero(c->alg, cj, ctx)))
            continue;
        orb_cert_mpoly_arb(v, cj, xb, ctx, prec + orb_cert_guard_bits(cj,
                                                                     ctx));
        if (top && arb_contains_zero(v))
        {
            bad = 1;
            break;
        }
        if (!top && arb_contains_zero(v) && orb_cert_alg_zero(c->alg, cj,
                                                              ctx))
            continue;
        top = 0;
        arb_poly_set_coeff_arb(P, j, v);
    }
    fmpq_mpoly_clear(cj, ctx);
    arb_clear(v);
    _arb_vec_clear(xb, nf);
    return bad;
}

/* The pieces of gamma1dot^2 for 2D(U + h) odd in gamma2: gamma2^2 = R,
   2D(U + h) = (W0 + gamma2 W1)/Wd, rho = L/(kappa rd) (certify_curve_odd.c),
   in the unknowns and gamma1. */
typedef struct
{
    fmpq_mpoly_t R, W0, W1, Wd, L, rd;
    int odd_w;              /* only 2D(U + h) is odd in gamma2 */
}
odd_parts_struct;

static void odd_parts_init(odd_parts_struct * op, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_init(op->R, ctx);
    fmpq_mpoly_init(op->W0, ctx);
    fmpq_mpoly_init(op->W1, ctx);
    fmpq_mpoly_init(op->Wd, ctx);
    fmpq_mpoly_init(op->L, ctx);
    fmpq_mpoly_init(op->rd, ctx);
    op->odd_w = 0;
}

static void odd_parts_clear(odd_parts_struct * op,
                            const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_clear(op->R, ctx);
    fmpq_mpoly_clear(op->W0, ctx);
    fmpq_mpoly_clear(op->W1, ctx);
    fmpq_mpoly_clear(op->Wd, ctx);
    fmpq_mpoly_clear(op->L, ctx);
    fmpq_mpoly_clear(op->rd, ctx);
}

/* num and den as ball polynomials of n and m (ball_poly): NULL, or the
   leading coefficient not shown nonzero. */
static const char * num_den_balls(arb_poly_t num, arb_poly_t den,
                                  const fmpq_mpoly_t n, const fmpq_mpoly_t m,
                                  orb_cert_t c, const orb_derived_t d,
                                  slong prec)
{
    if (ball_poly(num, n, c, d, prec))
        return "the leading coefficient of the numerator of gamma1dot^2";
    if (ball_poly(den, m, c, d, prec))
        return "the leading coefficient of the denominator of gamma1dot^2";
    return NULL;
}

/* speed on gamma3^2 = g: gamma2^2 = R = 1 - x^2 - g and each part of
   2D(U + h) and rho reduced on the orbit (orb_reduce_orbit_sq), its parts
   with gamma2, gamma3 or gamma2 gamma3 reducing to 0 modulo the branch at
   the point; n = W R rd rho_scale, m = Wd L (rho_den = gamma3^2 becomes
   g), as speed_sq of certify_curve_period.c. */
static const char * speed_sq(arb_poly_t num, arb_poly_t den, fmpq_mpoly_t n,
                             fmpq_mpoly_t m, orb_cert_t c,
                             const orb_derived_t d, slong prec)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    const fmpq_mpoly_struct * part[4] = { d->W, d->W_den, d->lambda1,
                                          d->rho_den };
    const char * what[4] = { "2D(U + h)", "the denominator of 2D(U + h)",
                             "rho", "the denominator of rho" };
    slong x = orb_derived_nunknowns(d), k, j;
    fmpq_mpoly_struct q[4];
    fmpq_mpoly_t R, u[4];
    const char * bad = NULL;
    fmpq_mpoly_init(R, ctx);
    for (j = 0; j < 4; j++)
        fmpq_mpoly_init(q + j, ctx);
    orb_cert_alg_put_free(R, c->alg, d->g, ctx);
    fmpq_mpoly_gen(q, x, ctx);
    fmpq_mpoly_mul(q, q, q, ctx);
    fmpq_mpoly_add(R, R, q, ctx);
    fmpq_mpoly_sub_si(R, R, 1, ctx);
    fmpq_mpoly_neg(R, R, ctx);                  /* 1 - x^2 - g */
    for (k = 0; k < 4; k++)
    {
        fmpq_mpoly_init(u[k], ctx);
        orb_reduce_orbit_sq(q, part[k], d->g, ctx);
        orb_cert_alg_put_free(u[k], c->alg, q, ctx);
        for (j = 1; j < 4; j++)
            if (!fmpq_mpoly_is_zero(q + j, ctx)
                && !orb_cert_alg_zero(c->alg, q + j, ctx) && bad == NULL)
                bad = what[k];
    }
    fmpq_mpoly_mul(n, u[0], R, ctx);
    fmpq_mpoly_mul(n, n, u[3], ctx);
    fmpq_mpoly_scalar_mul_fmpq(n, n, d->rho_scale, ctx);
    fmpq_mpoly_mul(m, u[1], u[2], ctx);
    if (bad == NULL)
        bad = num_den_balls(num, den, n, m, c, d, prec);
    for (k = 0; k < 4; k++)
    {
        fmpq_mpoly_clear(u[k], ctx);
        fmpq_mpoly_clear(q + k, ctx);
    }
    fmpq_mpoly_clear(R, ctx);
    return bad;
}

/* Returns 1 if g (gamma3^2 = g) divides n, both in the unknowns and
   gamma1, at the point: the leading coefficient of g in gamma1 shown
   nonzero there (a ball) and the pseudo-remainder of n by g in gamma1
   reducing to 0 modulo the branch.  The motion then turns in gamma1 only
   at the roots of n, gamma3 = 0 being among them. */
static int sheet_divides(const fmpq_mpoly_t n, orb_cert_t c,
                         const orb_derived_t d, slong prec)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    slong x = orb_derived_nunknowns(d), dg, dr, nf = fmpq_mpoly_ctx_nvars(ctx);
    slong i;
    fmpq_mpoly_t g, r, lg, lr, t;
    arb_ptr xb = _arb_vec_init(nf);
    arb_t v;
    ulong e;
    int ok;
    fmpq_mpoly_init(g, ctx);
    fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_init(lg, ctx);
    fmpq_mpoly_init(lr, ctx);
    fmpq_mpoly_init(t, ctx);
    arb_init(v);
    for (i = 0; i < x; i++)
        arb_set(xb + i, c->alg->x + i);
    orb_cert_alg_put_free(g, c->alg, d->g, ctx);
    fmpq_mpoly_set(r, n, ctx);
    dg = fmpq_mpoly_degree_si(g, x, ctx);
    e = (ulong) dg;
    ok = dg >= 1;
    if (ok)
    {
        fmpq_mpoly_get_coeff_vars_ui(lg, g, &x, &e, 1, ctx);
        orb_cert_mpoly_arb(v, lg, xb, ctx, prec + orb_cert_guard_bits(lg,
                                                                     ctx));
        ok = !arb_contains_zero(v);
    }
    while (ok && (dr = fmpq_mpoly_degree_si(r, x, ctx)) >= dg)
    {
        /* r = lg r - lr x^(dr - dg) g: its term in x^dr cancels */
        e = (ulong) dr;
        fmpq_mpoly_get_coeff_vars_ui(lr, r, &x, &e, 1, ctx);
        fmpq_mpoly_mul(r, r, lg, ctx);
        fmpq_mpoly_gen(t, x, ctx);
        fmpq_mpoly_pow_ui(t, t, (ulong) (dr - dg), ctx);
        fmpq_mpoly_mul(t, t, lr, ctx);
        fmpq_mpoly_mul(t, t, g, ctx);
        fmpq_mpoly_sub(r, r, t, ctx);
    }
    ok = ok && (fmpq_mpoly_is_zero(r, ctx)
                || orb_cert_alg_zero(c->alg, r, ctx));
    fmpq_mpoly_clear(g, ctx);
    fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_clear(lg, ctx);
    fmpq_mpoly_clear(lr, ctx);
    fmpq_mpoly_clear(t, ctx);
    arb_clear(v);
    _arb_vec_clear(xb, nf);
    return ok;
}

/* Builds gamma1dot^2 = num/den at the point (the header); returns NULL,
   or what was not shown. */
static const char * speed(arb_poly_t num, arb_poly_t den, fmpq_mpoly_t n,
                          fmpq_mpoly_t m, odd_parts_struct * op,
                          orb_cert_t c, const orb_derived_t d, slong prec)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    const fmpq_mpoly_struct * part[4] = { d->W, d->W_den, d->lambda1,
                                          d->rho_den };
    const char * what[4] = { "2D(U + h)", "the denominator of 2D(U + h)",
                             "rho", "the denominator of rho" };
    slong x = orb_derived_nunknowns(d), J[4], k;
    fmpq_mpoly_t N, M, R, t, u[4];
    const char * bad = NULL;
    int odd[4];
    if (d->square)
        return speed_sq(num, den, n, m, c, d, prec);
    fmpq_mpoly_init(N, ctx);
    fmpq_mpoly_init(M, ctx);
    fmpq_mpoly_init(R, ctx);
    fmpq_mpoly_init(t, ctx);
    orb_cert_alg_put_free(N, c->alg, d->g, ctx);
    orb_cert_alg_put_free(M, c->alg, d->g_den, ctx);
    fmpq_mpoly_gen(t, x, ctx);
    fmpq_mpoly_mul(t, t, t, ctx);
    fmpq_mpoly_sub_si(t, t, 1, ctx);
    fmpq_mpoly_neg(t, t, ctx);                  /* 1 - x^2 */
    fmpq_mpoly_mul(R, M, M, ctx);
    fmpq_mpoly_mul(R, R, t, ctx);
    fmpq_mpoly_mul(t, N, N, ctx);
    fmpq_mpoly_sub(R, R, t, ctx);
    for (k = 0; k < 4; k++)
    {
        fmpq_mpoly_init(u[k], ctx);
        odd[k] = !parts(u[k], k == 0 ? op->W1 : NULL, J + k, part[k], R,
                        M, c, d);
        if (odd[k] && bad == NULL)
            bad = what[k];
    }
    op->odd_w = odd[0] && !odd[1] && !odd[2] && !odd[3];
    fmpq_mpoly_set(op->R, R, ctx);
    fmpq_mpoly_set(op->W0, u[0], ctx);
    fmpq_mpoly_set(op->Wd, u[1], ctx);
    fmpq_mpoly_set(op->L, u[2], ctx);
    fmpq_mpoly_set(op->rd, u[3], ctx);
    fmpq_mpoly_mul(n, u[0], R, ctx);
    fmpq_mpoly_mul(n, n, u[3], ctx);
    fmpq_mpoly_scalar_mul_fmpq(n, n, d->rho_scale, ctx);
    fmpq_mpoly_pow_ui(t, M, (ulong) (J[1] + J[2]), ctx);
    fmpq_mpoly_mul(n, n, t, ctx);
    fmpq_mpoly_mul(m, u[1], u[2], ctx);
    fmpq_mpoly_pow_ui(t, M, (ulong) (J[0] + J[3] + 2), ctx);
    fmpq_mpoly_mul(m, m, t, ctx);
    if (bad == NULL)
        bad = num_den_balls(num, den, n, m, c, d, prec);
    for (k = 0; k < 4; k++)
        fmpq_mpoly_clear(u[k], ctx);
    fmpq_mpoly_clear(N, ctx);
    fmpq_mpoly_clear(M, ctx);
    fmpq_mpoly_clear(R, ctx);
    fmpq_mpoly_clear(t, ctx);
    return bad;
}

/* Sets *r, *mult, *nr to the roots of p (in the unknowns and gamma1) at
   the point with their multiplicities, P being p there as a ball
   polynomial of degree n: the roots of the norm N of p (orb_cert_alg_norm,
   in Q[gamma1]) isolated exactly with their multiplicities in N (FLINT's
   square-free factorisation, Arb), those where the ball of P excludes 0
   dropped.  The others hold every root of P, each of multiplicity at most
   its multiplicity in N and at most the order of the first derivative of
   P whose ball excludes 0 there; when these bounds add up to n, each is a
   root of P of exactly that multiplicity.  The norm is computed once;
   the roots are isolated and picked at prec, 2 prec and 4 prec.
   *alloc entries of *r and *mult are allocated (clear them).  Returns 0,
   or 1 if a step was not shown. */
static int factored_roots(acb_ptr * r, slong ** mult, slong * nr,
                          slong * alloc, const fmpq_mpoly_t p,
                          const arb_poly_t P, orb_cert_t c,
                          const orb_derived_t d, slong prec)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    slong x = orb_derived_nunknowns(d), i, j, k, n = 0, tot = -1, deg;
    slong emax = 1, try;
    fmpq_mpoly_t N;
    fmpq_poly_t q;
    fmpz_poly_t z;
    fmpz_poly_factor_t fac;
    arb_poly_struct * D = NULL;     /* P and its derivatives */
    acb_t v;
    fmpq_mpoly_init(N, ctx);
    fmpq_poly_init(q);
    fmpz_poly_init(z);
    fmpz_poly_factor_init(fac);
    acb_init(v);
    *alloc = 1;
    /* the norm, exact, once */
    if (orb_cert_alg_norm(N, c->alg, p, ctx)
        && fmpq_mpoly_is_fmpq_poly(N, x, ctx)
        && fmpq_mpoly_get_fmpq_poly(q, N, x, ctx))
    {
        fmpq_poly_get_numerator(z, q);
        fmpz_poly_factor_squarefree(fac, z);
        *alloc = FLINT_MAX(1, fmpz_poly_degree(z));
        for (i = 0; i < fac->num; i++)
            emax = FLINT_MAX(emax, fac->exp[i]);
        D = flint_malloc(sizeof(arb_poly_struct) * emax);
        for (j = 0; j < emax; j++)
        {
            arb_poly_init(D + j);
            if (j == 0)
                arb_poly_set(D, P);
            else
                arb_poly_derivative(D + j, D + j - 1, prec);
        }
        tot = 0;
    }
    *r = _acb_vec_init(*alloc);
    *mult = flint_malloc(sizeof(slong) * *alloc);
    /* the roots of P among the norm's, at rising precision */
    for (try = 0; try < 3 && D != NULL && tot != arb_poly_degree(P); try++)
    {
        slong wp = prec << try;
        n = tot = 0;
        for (i = 0; i < fac->num; i++)
        {
            acb_ptr t;
            deg = fmpz_poly_degree(fac->p + i);
            if (deg < 1)
                continue;
            t = _acb_vec_init(deg);
            arb_fmpz_poly_complex_roots(t, fac->p + i, 0, wp);
            for (k = 0; k < deg; k++)
            {
                slong e = fac->exp[i];
                arb_poly_evaluate_acb(v, D, t + k, wp);
                if (!acb_contains_zero(v))
                    continue;
                /* at most the order of the first derivative not 0 there
                   (a root of P's conjugates may raise N's multiplicity) */
                for (j = 1; j < e; j++)
                {
                    arb_poly_evaluate_acb(v, D + j, t + k, wp);
                    if (!acb_contains_zero(v))
                        e = j;
                }
                acb_set(*r + n, t + k);
                (*mult)[n++] = e;
                tot += e;
            }
            _acb_vec_clear(t, deg);
        }
    }
    *nr = n;
    for (j = 0; D != NULL && j < emax; j++)
        arb_poly_clear(D + j);
    flint_free(D);
    fmpq_mpoly_clear(N, ctx);
    fmpq_poly_clear(q);
    fmpz_poly_clear(z);
    fmpz_poly_factor_clear(fac);
    acb_clear(v);
    return tot != arb_poly_degree(P);
}

/* Sets *ia, *ib to the real roots of r (n of them) nearest q below and
   above; returns 0, 1 if not separated from q or from each other, 2 if
   none is below, 3 if none above. */
static int nearest_pair(slong * ia, slong * ib, acb_srcptr r, slong n,
                        const arb_t q)
{
    slong k;
    *ia = *ib = -1;
    for (k = 0; k < n; k++)
    {
        const arb_struct * x = acb_realref(r + k);
        if (!acb_is_real(r + k))
            continue;
        if (arb_lt(x, q))
        {
            if (*ia < 0 || arb_gt(x, acb_realref(r + *ia)))
                *ia = k;
        }
        else if (arb_gt(x, q))
        {
            if (*ib < 0 || arb_lt(x, acb_realref(r + *ib)))
                *ib = k;
        }
        else
            return 1;
    }
    for (k = 0; k < n; k++)
        if (acb_is_real(r + k) && k != *ia && k != *ib
            && ((*ia >= 0 && arb_lt(acb_realref(r + k), q)
                 && !arb_lt(acb_realref(r + k), acb_realref(r + *ia)))
                || (*ib >= 0 && arb_gt(acb_realref(r + k), q)
                    && !arb_gt(acb_realref(r + k), acb_realref(r + *ib)))))
            return 1;
    return *ia < 0 ? 2 : *ib < 0 ? 3 : 0;
}

/* Returns 1 if den (ball coefficients; dsym the same in the unknowns and
   gamma1) is shown positive at q and without a real root in [a, b]. */
static int den_positive(const arb_poly_t den, const fmpq_mpoly_t dsym,
                        const arb_t a, const arb_t b, const arb_t q,
                        orb_cert_t c, const orb_derived_t d, slong prec)
{
    slong k, nr, alloc;
    acb_ptr r;
    slong * mult;
    arb_t v;
    int ok;
    if (arb_poly_degree(den) < 0)
        return 0;
    arb_init(v);
    arb_poly_evaluate(v, den, q, prec);
    ok = arb_is_positive(v);
    arb_clear(v);
    if (!ok || arb_poly_degree(den) == 0)
        return ok;
    ok = factored_roots(&r, &mult, &nr, &alloc, dsym, den, c, d, prec) == 0;
    for (k = 0; k < nr && ok; k++)
        if (acb_is_real(r + k))
            ok = arb_lt(acb_realref(r + k), a)
                 || arb_gt(acb_realref(r + k), b);
    _acb_vec_clear(r, alloc);
    flint_free(mult);
    return ok;
}

/* Statement 5 when only 2D(U + h) is odd in gamma2 on a plane, at the
   algebraic point: the motion round the orbit of certify_curve_odd.c,
   every exact step there made a ball one (the roots a < q < b of R by
   orb_cert_ball_roots, DD > 0 and Q = P0^2 - R P1^2 > 0 on [a, b] by the
   roots of their norms, P0(q) > 0 by a ball).  Sets st; proven only with
   the ball "T" containing the period. */
static void odd_round(orb_cert_stmt_struct * st, orb_cert_t c,
                      const orb_derived_t d, odd_parts_struct * op,
                      slong prec)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    fmpq_mpoly_t P0, P1, DD, Q, t;
    arb_poly_t R, b0, b1, bd, bq;
    acb_ptr r = _acb_vec_init(2);
    arb_t q, v, T;
    const char * why = NULL;
    int k;
    fmpq_mpoly_init(P0, ctx); fmpq_mpoly_init(P1, ctx);
    fmpq_mpoly_init(DD, ctx); fmpq_mpoly_init(Q, ctx);
    fmpq_mpoly_init(t, ctx);
    arb_poly_init(R); arb_poly_init(b0); arb_poly_init(b1);
    arb_poly_init(bd); arb_poly_init(bq);
    arb_init(q); arb_init(v); arb_init(T);
    arb_set_fmpq(q, c->curve_q, prec);
    fmpq_mpoly_mul(P0, op->W0, op->rd, ctx);
    fmpq_mpoly_scalar_mul_fmpq(P0, P0, d->rho_scale, ctx);
    fmpq_mpoly_mul(P1, op->W1, op->rd, ctx);
    fmpq_mpoly_scalar_mul_fmpq(P1, P1, d->rho_scale, ctx);
    fmpq_mpoly_mul(DD, op->Wd, op->L, ctx);
    if (ball_poly(R, op->R, c, d, prec) || arb_poly_degree(R) != 2
        || ball_poly(bd, DD, c, d, prec))
        why = "gamma2^2 or the denominator of gamma1dot^2 is not shown of"
              " its degree";
    if (why == NULL)
    {
        arb_poly_evaluate(v, bd, q, prec);
        if (arb_is_negative(v))
        {
            fmpq_mpoly_neg(P0, P0, ctx);
            fmpq_mpoly_neg(P1, P1, ctx);
            fmpq_mpoly_neg(DD, DD, ctx);
            arb_poly_neg(bd, bd);
        }
        fmpq_mpoly_mul(Q, P0, P0, ctx);
        fmpq_mpoly_mul(t, P1, P1, ctx);
        fmpq_mpoly_mul(t, t, op->R, ctx);
        fmpq_mpoly_sub(Q, Q, t, ctx);
        if (ball_poly(b0, P0, c, d, prec) || ball_poly(b1, P1, c, d, prec)
            || ball_poly(bq, Q, c, d, prec))
            why = "a leading coefficient of P0, P1 or Q is not shown"
                  " nonzero";
    }
    if (why == NULL && (orb_cert_ball_roots(r, R, prec)
                        || !acb_is_real(r) || !acb_is_real(r + 1)))
        why = "the roots of gamma2^2 were not shown real and simple";
    if (why == NULL && arb_lt(acb_realref(r + 1), acb_realref(r)))
        acb_swap(r, r + 1);
    if (why == NULL && !(arb_lt(acb_realref(r), q)
                         && arb_gt(acb_realref(r + 1), q)))
        why = "the roots a < gamma1 < b of gamma2^2 were not isolated";
    if (why == NULL && !den_positive(bd, DD, acb_realref(r),
                                     acb_realref(r + 1), q, c, d, prec))
        why = "the denominator of gamma1dot^2 is not shown nonzero on [a,"
              " b]";
    if (why == NULL)
    {
        arb_poly_evaluate(v, b0, q, prec);
        if (!arb_is_positive(v)
            || !den_positive(bq, Q, acb_realref(r), acb_realref(r + 1), q,
                             c, d, prec))
            why = "Q = P0^2 - gamma2^2 P1^2 is not shown > 0 on [a, b]: the"
                  " motion may turn back where gamma1dot^2 vanishes, which"
                  " is certified at rational points only";
    }
    st->status = ORB_CERT_NOTPROVEN;
    if (why != NULL)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven:"
                 " gamma1dot^2 depends on the sign of gamma2 (the odd part"
                 " of 2D(U + h) does not reduce to 0 at the algebraic"
                 " point), and %s", why);
        goto done;
    }
    orb_cert_add_ball(st, "a, the turning point below statement 4's"
                      " gamma1", acb_realref(r), NULL);
    orb_cert_add_ball(st, "b, the turning point above statement 4's"
                      " gamma1", acb_realref(r + 1), NULL);
    arb_neg(v, R->coeffs + 2);
    k = orb_cert_odd_integral(T, acb_realref(r), acb_realref(r + 1), v, b0,
                              b1, bd, prec);
    if (orb_cert_period_verdict(st, T, k, c, prec))
        snprintf(st->reason, sizeof(st->reason), "proven: at the algebraic"
                 " point gamma1dot^2 = G+- = gamma2^2 (P0 +- gamma2 P1)/DD,"
                 " G+ on gamma2 > 0 and G- on gamma2 < 0 (2D(U + h) is odd"
                 " in gamma2; each coefficient exactly 0 by reduction"
                 " modulo the branch or an Arb ball); DD > 0 on [a, b], the"
                 " roots of gamma2^2 around statement 4's gamma1, and Q ="
                 " P0^2 - gamma2^2 P1^2 has no real root there (the roots"
                 " of their norms in Q[gamma1]) with P0 > 0 at that gamma1,"
                 " so the motion runs from a to b with gamma2 > 0 and back"
                 " with gamma2 < 0; T = int_a^b (G+^(-1/2) + G-^(-1/2))"
                 " dgamma1 by Arb's rigorous Gauss-Legendre at %ld bits:"
                 " the period of gamma1(t), to %ld bits", (long) prec,
                 (long) arb_rel_accuracy_bits(T));
done:
    fmpq_mpoly_clear(P0, ctx); fmpq_mpoly_clear(P1, ctx);
    fmpq_mpoly_clear(DD, ctx); fmpq_mpoly_clear(Q, ctx);
    fmpq_mpoly_clear(t, ctx);
    arb_poly_clear(R); arb_poly_clear(b0); arb_poly_clear(b1);
    arb_poly_clear(bd); arb_poly_clear(bq);
    arb_clear(q); arb_clear(v); arb_clear(T);
    _acb_vec_clear(r, 2);
}

void orb_cert_alg_period(orb_cert_t c, const orb_derived_t d)
{
    orb_cert_stmt_struct * st = c->st + 4;
    slong prec = c->prec + 32, n, nr = 0, alloc = 0, ia, ib, k;
    arb_poly_t num, den;
    fmpq_mpoly_t nsym, dsym;
    odd_parts_struct op;
    orb_cert_period_fn_struct p;
    acb_ptr r = NULL;
    slong * mult = NULL;
    const char * bad;
    arb_t q, v, T;
    int res;

    st->status = ORB_CERT_NOTPROVEN;
    if (!c->motion)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: no real"
                 " motion (statement 4)");
        return;
    }
    arb_poly_init(num);
    arb_poly_init(den);
    fmpq_mpoly_init(nsym, d->full_ctx);
    fmpq_mpoly_init(dsym, d->full_ctx);
    odd_parts_init(&op, d->full_ctx);
    arb_init(q);
    arb_init(v);
    arb_init(T);
    arb_set_fmpq(q, c->curve_q, prec);
    bad = speed(num, den, nsym, dsym, &op, c, d, prec);
    if (bad != NULL && op.odd_w && !orb_derived_rational(d))
    {
        odd_round(st, c, d, &op, prec);
        goto done;
    }
    if (bad != NULL)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: %s is not"
                 " shown %s at the algebraic point", bad, strncmp(bad,
                 "the leading", 11) == 0 ? "nonzero" : d->square
                 ? "even in gamma2 and gamma3 (its odd parts do not reduce"
                 " to 0 modulo the branch)" : "even in gamma2 (its odd part"
                 " does not reduce to 0 modulo the branch)");
        goto done;
    }
    arb_poly_evaluate(v, den, q, prec);
    if (arb_is_negative(v))
    {
        arb_poly_neg(num, num);
        arb_poly_neg(den, den);
    }
    n = arb_poly_degree(num);
    arb_poly_evaluate(v, num, q, prec);
    if (n < 1 || !arb_is_positive(v))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the"
                 " numerator of gamma1dot^2 is not shown > 0 at statement"
                 " 4's gamma1 with den > 0");
        goto done;
    }
    if (d->square && !sheet_divides(nsym, c, d, prec))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: gamma3^2 ="
                 " P is not shown to divide the numerator of gamma1dot^2 at"
                 " the algebraic point, so P might vanish between its"
                 " roots");
        goto done;
    }
    res = factored_roots(&r, &mult, &nr, &alloc, nsym, num, c, d, prec);
    if (res != 0)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the roots of"
                 " the numerator of gamma1dot^2 (degree %ld) were not told"
                 " apart from those of its conjugates (the roots of its"
                 " norm where its ball contains 0, with their"
                 " multiplicities, do not add up to its degree)",
                 (long) n);
        goto done;
    }
    res = nearest_pair(&ia, &ib, r, nr, q);
    if (res != 0)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: %s", res == 1
                 ? "the real roots of the numerator of gamma1dot^2 were not"
                 " separated from each other and from gamma1 = q" : res == 2
                 ? "the numerator of gamma1dot^2 has no real root below"
                 " statement 4's gamma1" : "the numerator of gamma1dot^2 has"
                 " no real root above statement 4's gamma1");
        goto done;
    }
    orb_cert_add_ball(st, "a, the turning point below statement 4's"
                      " gamma1", acb_realref(r + ia), NULL);
    orb_cert_add_ball(st, "b, the turning point above statement 4's"
                      " gamma1", acb_realref(r + ib), NULL);
    if (mult[ia] > 1 || mult[ib] > 1)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the turning"
                 " point %s is a multiple root of gamma1dot^2: the motion"
                 " tends to it asymptotically (infinite period)",
                 mult[ia] > 1 ? "a" : "b");
        goto done;
    }
    if (!den_positive(den, dsym, acb_realref(r + ia), acb_realref(r + ib),
                      q, c, d, prec))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the"
                 " denominator of gamma1dot^2 is not shown nonzero on [a,"
                 " b]");
        goto done;
    }
    arb_init(p.m);
    arb_init(p.h);
    arb_init(p.lc);
    arb_poly_init(p.den);
    arb_add(p.m, acb_realref(r + ia), acb_realref(r + ib), prec);
    arb_mul_2exp_si(p.m, p.m, -1);
    arb_sub(p.h, acb_realref(r + ib), acb_realref(r + ia), prec);
    arb_mul_2exp_si(p.h, p.h, -1);
    arb_neg(p.lc, num->coeffs + n);
    arb_poly_set(p.den, den);
    p.nr = 0;
    p.r = _acb_vec_init(alloc);
    p.mult = flint_malloc(sizeof(slong) * alloc);
    for (k = 0; k < nr; k++)
        if (k != ia && k != ib)
        {
            acb_set(p.r + p.nr, r + k);
            p.mult[p.nr++] = mult[k];
        }
    k = orb_cert_period_integral(T, &p, prec);
    if (orb_cert_period_verdict(st, T, (int) k, c, prec))
        snprintf(st->reason, sizeof(st->reason), "proven: at the algebraic"
                 " point gamma1dot^2 = G = num/den (degrees %ld, %ld; each"
                 " coefficient exactly 0 by reduction modulo the branch or"
                 " an Arb ball, the leading ones excluding 0); the motion of"
                 " statement 4 turns at the roots a < gamma1 < b of num"
                 " nearest it, both simple (the roots of num's norm in"
                 " Q[gamma1], exactly square-free and isolated by Arb, those"
                 " of num picked by its balls, their multiplicities bounded"
                 " by its derivatives' and adding up to its degree), den > 0"
                 " on [a, b]; T ="
                 " 2 int_a^b dgamma1/sqrt(G) = pi int_{-1}^{1} du/sqrt(H),"
                 " Arb's rigorous Gauss-Legendre at %ld bits: the period of"
                 " gamma1(t), to %ld bits", (long) n,
                 (long) arb_poly_degree(den), (long) prec,
                 (long) arb_rel_accuracy_bits(T));
    arb_clear(p.m);
    arb_clear(p.h);
    arb_clear(p.lc);
    arb_poly_clear(p.den);
    _acb_vec_clear(p.r, alloc);
    flint_free(p.mult);
done:
    if (r != NULL)
        _acb_vec_clear(r, alloc);
    flint_free(mult);
    arb_poly_clear(num);
    arb_poly_clear(den);
    fmpq_mpoly_clear(nsym, d->full_ctx);
    fmpq_mpoly_clear(dsym, d->full_ctx);
    odd_parts_clear(&op, d->full_ctx);
    arb_clear(q);
    arb_clear(v);
    arb_clear(T);
}
