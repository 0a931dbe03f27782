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

/* p (in d->full_ctx) with the free values of the point put in. */
static void put_free(fmpq_mpoly_t r, const fmpq_mpoly_t p,
                     const orb_cert_alg_struct * a, const orb_derived_t d)
{
    slong i;
    fmpq_mpoly_set(r, p, d->full_ctx);
    for (i = 0; i < a->nu; i++)
        if (a->kind[i] == 0 && fmpq_mpoly_degree_si(r, i, d->full_ctx) > 0)
            fmpq_mpoly_evaluate_one_fmpq(r, r, i, a->hint + i, d->full_ctx);
}

/* Sets u, *J with p = (u + gamma2 odd)/M^J on the orbit (gamma2^2 =
   R/M^2), in the unknowns and gamma1; returns 1 if odd reduces to 0
   modulo the branch at the point. */
static int parts(fmpq_mpoly_t u, slong * J, const fmpq_mpoly_t p0,
                 const fmpq_mpoly_t R, const fmpq_mpoly_t M, orb_cert_t c,
                 const orb_derived_t d)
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
    put_free(p, p0, c->alg, d);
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

/* Builds gamma1dot^2 = num/den at the point (the header); returns NULL,
   or what was not shown. */
static const char * speed(arb_poly_t num, arb_poly_t den, fmpq_mpoly_t n,
                          fmpq_mpoly_t m, orb_cert_t c,
                          const orb_derived_t d, slong prec)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    const fmpq_mpoly_struct * part[4] = { d->W, d->W_den, d->lambda1,
                                          d->rho_den };
    const char * what[4] = { "2D(U + h)", "the denominator of 2D(U + h)",
                             "rho", "the denominator of rho" };
    slong x = orb_derived_nunknowns(d), J[4], k;
    fmpq_mpoly_t N, M, R, t, u[4];
    const char * bad = NULL;
    fmpq_mpoly_init(N, ctx);
    fmpq_mpoly_init(M, ctx);
    fmpq_mpoly_init(R, ctx);
    fmpq_mpoly_init(t, ctx);
    put_free(N, d->g, c->alg, d);
    put_free(M, d->g_den, c->alg, d);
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
        if (!parts(u[k], J + k, part[k], R, M, c, d) && bad == NULL)
            bad = what[k];
    }
    fmpq_mpoly_mul(n, u[0], R, ctx);
    fmpq_mpoly_mul(n, n, u[3], ctx);
    fmpq_mpoly_scalar_mul_fmpq(n, n, d->rho_scale, ctx);
    fmpq_mpoly_pow_ui(t, M, (ulong) (J[1] + J[2]), ctx);
    fmpq_mpoly_mul(n, n, t, ctx);
    fmpq_mpoly_mul(m, u[1], u[2], ctx);
    fmpq_mpoly_pow_ui(t, M, (ulong) (J[0] + J[3] + 2), ctx);
    fmpq_mpoly_mul(m, m, t, ctx);
    if (bad == NULL && ball_poly(num, n, c, d, prec))
        bad = "the leading coefficient of the numerator of gamma1dot^2";
    if (bad == NULL && ball_poly(den, m, c, d, prec))
        bad = "the leading coefficient of the denominator of gamma1dot^2";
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
   root of P of exactly that multiplicity.
   *alloc entries of *r and *mult are allocated (clear them).  Returns 0,
   or 1 if a step was not shown. */
static int factored_roots(acb_ptr * r, slong ** mult, slong * nr,
                          slong * alloc, const fmpq_mpoly_t p,
                          const arb_poly_t P, orb_cert_t c,
                          const orb_derived_t d, slong prec)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    slong x = orb_derived_nunknowns(d), i, k, n = 0, tot = 0, deg;
    fmpq_mpoly_t N;
    fmpq_poly_t q;
    fmpz_poly_t z;
    fmpz_poly_factor_t fac;
    acb_t v;
    int bad = 0;
    fmpq_mpoly_init(N, ctx);
    fmpq_poly_init(q);
    fmpz_poly_init(z);
    fmpz_poly_factor_init(fac);
    acb_init(v);
    *alloc = 1;
    if (!orb_cert_alg_norm(N, c->alg, p, ctx)
        || !fmpq_mpoly_is_fmpq_poly(N, x, ctx)
        || !fmpq_mpoly_get_fmpq_poly(q, N, x, ctx))
        bad = 1;
    else
    {
        fmpq_poly_get_numerator(z, q);
        fmpz_poly_factor_squarefree(fac, z);
        *alloc = FLINT_MAX(1, fmpz_poly_degree(z));
    }
    *r = _acb_vec_init(*alloc);
    *mult = flint_malloc(sizeof(slong) * *alloc);
    for (i = 0; i < fac->num && !bad; i++)
    {
        deg = fmpz_poly_degree(fac->p + i);
        if (deg < 1)
            continue;
        {
            acb_ptr t = _acb_vec_init(deg);
            arb_fmpz_poly_complex_roots(t, fac->p + i, 0, prec);
            for (k = 0; k < deg; k++)
            {
                slong e = fac->exp[i], j;
                arb_poly_evaluate_acb(v, P, t + k, prec);
                if (!acb_contains_zero(v))
                    continue;
                /* at most the order of the first derivative not 0 there
                   (a root of P's conjugates may raise N's multiplicity) */
                {
                    arb_poly_t D;
                    arb_poly_init(D);
                    arb_poly_set(D, P);
                    for (j = 1; j < e; j++)
                    {
                        arb_poly_derivative(D, D, prec);
                        arb_poly_evaluate_acb(v, D, t + k, prec);
                        if (!acb_contains_zero(v))
                            e = j;
                    }
                    arb_poly_clear(D);
                }
                acb_set(*r + n, t + k);
                (*mult)[n++] = e;
                tot += e;
            }
            _acb_vec_clear(t, deg);
        }
    }
    if (tot != arb_poly_degree(P))
        bad = 1;
    *nr = n;
    fmpq_mpoly_clear(N, ctx);
    fmpq_poly_clear(q);
    fmpz_poly_clear(z);
    fmpz_poly_factor_clear(fac);
    acb_clear(v);
    return bad;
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

void orb_cert_alg_period(orb_cert_t c, const orb_derived_t d)
{
    orb_cert_stmt_struct * st = c->st + 4;
    slong prec = c->prec + 32, n, nr = 0, alloc = 0, ia, ib, k;
    arb_poly_t num, den;
    fmpq_mpoly_t nsym, dsym;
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
    arb_init(q);
    arb_init(v);
    arb_init(T);
    arb_set_fmpq(q, c->curve_q, prec);
    bad = speed(num, den, nsym, dsym, c, d, prec);
    if (bad != NULL)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: %s is not"
                 " shown %s at the algebraic point", bad, strncmp(bad,
                 "the leading", 11) == 0 ? "nonzero" : "even in gamma2 (its"
                 " odd part does not reduce to 0 modulo the branch)");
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
    res = 1;
    for (k = 0; k < 3 && res != 0; k++)
    {
        if (r != NULL)
        {
            _acb_vec_clear(r, alloc);
            flint_free(mult);
        }
        res = factored_roots(&r, &mult, &nr, &alloc, nsym, num, c, d,
                             prec << k);
    }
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
    arb_clear(q);
    arb_clear(v);
    arb_clear(T);
}
