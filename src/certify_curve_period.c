/*
    certify_curve_period.c: statement 5 of a certificate on an orbit
    gamma3 = g(gamma1), g a polynomial or a quotient N/M other than a
    constant, or gamma3^2 = g(gamma1): the period of gamma1(t)
    (doc/certificate.md, "Curves").

    At the point every parameter is rational, and on the orbit (x =
    gamma1, gamma2^2 = R/M^2, R = M^2 (1 - x^2) - N^2; M = 1 for a
    polynomial) gamma1dot^2 = 2D(U + h) gamma2^2/rho is a rational
    function G = num/den of x alone when the gamma2-odd parts vanish,
    built exactly (on gamma3^2 = g: gamma2^2 = 1 - x^2 - g, the parts odd
    in gamma2 or gamma3 must vanish, and g must divide num).  The motion
    through statement 4's gamma1 = q (G(q) > 0) turns at the real roots
    a < q < b of num nearest q when both are simple and den has no root
    on [a, b]; its period is

        T = 2 int_a^b dx/sqrt(G) = pi int_{-1}^{1} du/sqrt(H(x(u))),
        x(u) = (a + b)/2 + (b - a)/2 sin(pi u/2),

    G = (x - a)(b - x) H, H = -lc(num) prod (x - r)^m / den over the other
    roots r of num (multiplicity m): analytic and positive on [a, b].  The
    integral is Arb's rigorous Gauss-Legendre (acb_calc_integrate).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include <acb_calc.h>
#include <arb_fmpz_poly.h>
#include <flint/fmpz_poly_factor.h>
#include "certify.h"

typedef orb_cert_period_fn_struct period_fn_struct;

/* out = 1/sqrt(H(x(u))) at the ball u; analytic (order 1) where the
   principal square root is: acb_rsqrt_analytic and acb_div make the
   value non-finite otherwise. */
static int period_fn(acb_ptr out, const acb_t u, void * param, slong order,
                     slong prec)
{
    const period_fn_struct * p = param;
    acb_t x, t, y;
    slong k;
    if (order > 1)
        flint_abort();          /* not used by acb_calc_integrate */
    acb_init(x);
    acb_init(t);
    acb_init(y);
    acb_mul_2exp_si(t, u, -1);
    acb_sin_pi(t, t, prec);
    acb_mul_arb(x, t, p->h, prec);
    acb_add_arb(x, x, p->m, prec);
    acb_set_arb(y, p->lc);
    for (k = 0; k < p->nr; k++)
    {
        acb_sub(t, x, p->r + k, prec);
        acb_pow_ui(t, t, p->mult[k], prec);
        acb_mul(y, y, t, prec);
    }
    arb_poly_evaluate_acb(t, p->den, x, prec);
    acb_div(y, y, t, prec);
    acb_rsqrt_analytic(out, y, order != 0, prec);
    acb_clear(x);
    acb_clear(t);
    acb_clear(y);
    return 0;
}

/* on_orbit, the odd part kept (certify.h). */
int orb_cert_orbit_parts(fmpq_poly_t n, fmpq_poly_t odd, slong * J,
                         const fmpq_mpoly_t p, const fmpq_poly_t R,
                         const fmpq_poly_t M, const orb_cert_t c,
                         const orb_derived_t d)
{
    slong v2 = orb_derived_nunknowns(d) + 1;
    slong e = fmpq_mpoly_degree_si(p, v2, d->full_ctx);
    slong j;
    ulong ex;
    int even;
    fmpq_mpoly_t cj;
    fmpq_poly_t pj, t;
    fmpq_mpoly_init(cj, d->full_ctx);
    fmpq_poly_init(pj);
    fmpq_poly_init(t);
    fmpq_poly_zero(n);
    fmpq_poly_zero(odd);
    *J = e < 0 ? 0 : 2 * (e / 2);
    for (j = 0; j <= e; j++)
    {
        ex = (ulong) j;
        fmpq_mpoly_get_coeff_vars_ui(cj, p, &v2, &ex, 1, d->full_ctx);
        orb_cert_univ(pj, cj, c, d);
        /* gamma2^j = R^(j/2) (gamma2) / M^(2 (j/2)) */
        fmpq_poly_pow(t, R, j / 2);
        fmpq_poly_mul(pj, pj, t);
        fmpq_poly_pow(t, M, *J - 2 * (j / 2));
        fmpq_poly_mul(pj, pj, t);
        fmpq_poly_add(j % 2 ? odd : n, j % 2 ? odd : n, pj);
    }
    even = fmpq_poly_is_zero(odd);
    fmpq_mpoly_clear(cj, d->full_ctx);
    fmpq_poly_clear(pj);
    fmpq_poly_clear(t);
    return even;
}

/* Sets n, *J with p = n/M^J on the orbit at the point of c (gamma2^2 =
   R/M^2); returns 1 if the gamma2-odd part of p vanishes there (exact),
   0 if not. */
static int on_orbit(fmpq_poly_t n, slong * J, const fmpq_mpoly_t p,
                    const fmpq_poly_t R, const fmpq_poly_t M,
                    const orb_cert_t c, const orb_derived_t d)
{
    fmpq_poly_t odd;
    int even;
    fmpq_poly_init(odd);
    even = orb_cert_orbit_parts(n, odd, J, p, R, M, c, d);
    fmpq_poly_clear(odd);
    return even;
}

/* Sets n to p on the orbit gamma3^2 = g at the point of c; returns 1 if
   the parts odd in gamma2 or gamma3 vanish there (exact), 0 if not. */
static int on_orbit_sq(fmpq_poly_t n, const fmpq_mpoly_t p,
                       const orb_cert_t c, const orb_derived_t d)
{
    fmpq_mpoly_struct q[4];
    fmpq_poly_t t;
    int k, even = 1;
    fmpq_poly_init(t);
    for (k = 0; k < 4; k++)
        fmpq_mpoly_init(q + k, d->full_ctx);
    orb_reduce_orbit_sq(q, p, d->g, d->full_ctx);
    orb_cert_univ(n, q + 0, c, d);
    for (k = 1; k < 4; k++)
    {
        orb_cert_univ(t, q + k, c, d);
        even = even && fmpq_poly_is_zero(t);
    }
    for (k = 0; k < 4; k++)
        fmpq_mpoly_clear(q + k, d->full_ctx);
    fmpq_poly_clear(t);
    return even;
}

/* gamma2^2 on the orbit (certify.h). */
void orb_cert_gamma2_sq(fmpq_poly_t R, fmpq_poly_t M, const orb_cert_t c,
                        const orb_derived_t d)
{
    fmpq_poly_t N, m, t;
    fmpq_poly_init(N);
    fmpq_poly_init(m);
    fmpq_poly_init(t);
    orb_cert_univ(N, d->g, c, d);
    orb_cert_univ(m, d->g_den, c, d);
    fmpq_poly_set_si(t, 1);
    fmpq_poly_set_coeff_si(t, 2, -1);       /* 1 - x^2 */
    if (d->square)
        fmpq_poly_sub(R, t, N);
    else
    {
        fmpq_poly_mul(R, m, m);
        fmpq_poly_mul(R, R, t);
        fmpq_poly_mul(t, N, N);
        fmpq_poly_sub(R, R, t);
    }
    if (M != NULL)
        fmpq_poly_swap(M, m);
    fmpq_poly_clear(N);
    fmpq_poly_clear(m);
    fmpq_poly_clear(t);
}

/* orb_cert_curve_speed on gamma3^2 = g: gamma2^2 = r = 1 - x^2 - g and
   G = (W/W_den) r rho_scale rho_den/lambda1, each part even in gamma2
   and gamma3 (rho_den = gamma3^2 becomes g). */
static const char * speed_sq(fmpq_poly_t num, fmpq_poly_t den,
                             const orb_cert_t c, const orb_derived_t d)
{
    const fmpq_mpoly_struct * part[4] = { d->W, d->W_den, d->lambda1,
                                          d->rho_den };
    const char * what[4] = { "2D(U + h)", "the denominator of 2D(U + h)",
                             "rho", "the denominator of rho" };
    fmpq_poly_t r, u[4];
    const char * bad = NULL;
    slong k;
    fmpq_poly_init(r);
    orb_cert_gamma2_sq(r, NULL, c, d);               /* r = 1 - x^2 - g */
    for (k = 0; k < 4; k++)
    {
        fmpq_poly_init(u[k]);
        if (!on_orbit_sq(u[k], part[k], c, d) && bad == NULL)
            bad = what[k];
    }
    fmpq_poly_mul(num, u[0], r);
    fmpq_poly_mul(num, num, u[3]);
    fmpq_poly_scalar_mul_fmpq(num, num, d->rho_scale);
    fmpq_poly_mul(den, u[1], u[2]);
    for (k = 0; k < 4; k++)
        fmpq_poly_clear(u[k]);
    fmpq_poly_clear(r);
    return bad;
}

/* Sets num, den with gamma1dot^2 = num/den on the orbit at the point
   (certify.h). */
const char * orb_cert_curve_speed(fmpq_poly_t num, fmpq_poly_t den,
                                  const orb_cert_t c, const orb_derived_t d)
{
    const fmpq_mpoly_struct * part[4] = { d->W, d->W_den, d->lambda1,
                                          d->rho_den };
    const char * what[4] = { "2D(U + h)", "the denominator of 2D(U + h)",
                             "rho", "the denominator of rho" };
    fmpq_poly_t M, R, t, u[4];
    slong J[4], k;
    const char * bad = NULL;
    fmpq_t v;
    if (d->square)
    {
        bad = speed_sq(num, den, c, d);
        fmpq_init(v);
        fmpq_poly_evaluate_fmpq(v, den, c->curve_q);
        if (fmpq_sgn(v) < 0)
        {
            fmpq_poly_neg(num, num);
            fmpq_poly_neg(den, den);
        }
        fmpq_clear(v);
        return bad;
    }
    fmpq_poly_init(M);
    fmpq_poly_init(R);
    fmpq_poly_init(t);
    fmpq_init(v);
    orb_cert_gamma2_sq(R, M, c, d);              /* R = M^2 (1 - x^2) - N^2 */
    for (k = 0; k < 4; k++)
    {
        fmpq_poly_init(u[k]);
        if (!on_orbit(u[k], J + k, part[k], R, M, c, d) && bad == NULL)
            bad = what[k];
    }
    /* G = (W/W_den) (R/M^2) rho_scale rho_den/lambda1 */
    fmpq_poly_mul(num, u[0], R);
    fmpq_poly_mul(num, num, u[3]);
    fmpq_poly_scalar_mul_fmpq(num, num, d->rho_scale);
    fmpq_poly_pow(t, M, J[1] + J[2]);
    fmpq_poly_mul(num, num, t);
    fmpq_poly_mul(den, u[1], u[2]);
    fmpq_poly_pow(t, M, J[0] + J[3] + 2);
    fmpq_poly_mul(den, den, t);
    fmpq_poly_evaluate_fmpq(v, den, c->curve_q);
    if (fmpq_sgn(v) < 0)
    {
        fmpq_poly_neg(num, num);
        fmpq_poly_neg(den, den);
    }
    for (k = 0; k < 4; k++)
        fmpq_poly_clear(u[k]);
    fmpq_poly_clear(M);
    fmpq_poly_clear(R);
    fmpq_poly_clear(t);
    fmpq_clear(v);
    return bad;
}

/* Sets p->r, p->mult, p->nr to every complex root of num with its
   multiplicity (exact square-free factorisation, roots isolated by Arb
   at prec), and *ia, *ib to the indices of the real roots nearest q
   below and above it; returns 0, 1 if the isolation did not separate
   them at prec (try a higher one), 2 if no real root lies below q, 3 if
   none lies above. */
static int turning_points(period_fn_struct * p, slong * ia, slong * ib,
                          const fmpq_poly_t num, const fmpq_t q, slong prec)
{
    fmpz_poly_t z;
    fmpz_poly_factor_t fac;
    arb_t qb;
    slong i, k, n = 0, deg;
    int res = 0;
    fmpz_poly_init(z);
    fmpz_poly_factor_init(fac);
    arb_init(qb);
    arb_set_fmpq(qb, q, prec);
    fmpq_poly_get_numerator(z, num);
    fmpz_poly_factor_squarefree(fac, z);
    deg = fmpz_poly_degree(z);
    p->r = _acb_vec_init(deg);
    p->mult = flint_malloc(sizeof(slong) * (deg > 0 ? deg : 1));
    for (i = 0; i < fac->num; i++)
    {
        slong dk = fmpz_poly_degree(fac->p + i);
        arb_fmpz_poly_complex_roots(p->r + n, fac->p + i, 0, prec);
        for (k = 0; k < dk; k++)
            p->mult[n + k] = fac->exp[i];
        n += dk;
    }
    p->nr = n;
    *ia = *ib = -1;
    for (k = 0; k < n && res == 0; k++)
    {
        const arb_struct * x = acb_realref(p->r + k);
        slong * s;
        if (!acb_is_real(p->r + k))
            continue;
        if (arb_lt(x, qb))
            s = ia;
        else if (arb_gt(x, qb))
            s = ib;
        else
        {
            res = 1;
            break;
        }
        if (*s < 0 || (s == ia ? arb_gt(x, acb_realref(p->r + *s))
                               : arb_lt(x, acb_realref(p->r + *s))))
            *s = k;
        else if (arb_overlaps(x, acb_realref(p->r + *s)))
            res = 1;
    }
    /* the nearest ones must be shown nearer than every other real root */
    for (k = 0; k < n && res == 0; k++)
        if (acb_is_real(p->r + k) && k != *ia && k != *ib
            && ((*ia >= 0 && arb_lt(acb_realref(p->r + k), qb)
                 && !arb_lt(acb_realref(p->r + k), acb_realref(p->r + *ia)))
                || (*ib >= 0 && arb_gt(acb_realref(p->r + k), qb)
                    && !arb_gt(acb_realref(p->r + k),
                               acb_realref(p->r + *ib)))))
            res = 1;
    if (res == 0 && *ia < 0)
        res = 2;
    else if (res == 0 && *ib < 0)
        res = 3;
    fmpz_poly_clear(z);
    fmpz_poly_factor_clear(fac);
    arb_clear(qb);
    return res;
}

/* Swaps roots i and j of p (and their multiplicities). */
static void to_end(period_fn_struct * p, slong i, slong j)
{
    slong t = p->mult[i];
    acb_swap(p->r + i, p->r + j);
    p->mult[i] = p->mult[j];
    p->mult[j] = t;
}

int orb_cert_period_integral(arb_t T, orb_cert_period_fn_struct * p,
                             slong prec)
{
    acb_t s, lo, hi;
    mag_t tol;
    int r;
    acb_init(s);
    acb_init(lo);
    acb_init(hi);
    mag_init(tol);
    acb_set_si(lo, -1);
    acb_one(hi);
    mag_set_ui_2exp_si(tol, 1, -prec);
    r = acb_calc_integrate(s, period_fn, p, lo, hi, prec, tol, NULL, prec);
    arb_const_pi(T, prec);
    arb_mul(T, T, acb_realref(s), prec);
    if (!arb_contains_zero(acb_imagref(s)))
        arb_indeterminate(T);   /* a real integrand has a real integral */
    acb_clear(s);
    acb_clear(lo);
    acb_clear(hi);
    mag_clear(tol);
    return r;
}

/* The reason of a proven statement 5. */
static void proven_reason(orb_cert_stmt_struct * st, const fmpq_poly_t num,
                          const fmpq_poly_t den, const arb_t T, slong prec)
{
    snprintf(st->reason, sizeof(st->reason), "proven: on the orbit"
             " gamma1dot^2 = G = num/den (exact, degrees %d,"
             " %d); the motion of statement 4 turns at the roots a < gamma1"
             " < b of num nearest it, both simple (exact square-free"
             " factorisation, Arb isolation), den > 0 on [a, b]; T = 2"
             " int_a^b dgamma1/sqrt(G) = pi int_{-1}^{1} du/sqrt(H),"
             " gamma1 = (a + b)/2 + (b - a)/2 sin(pi u/2), G = (gamma1 -"
             " a)(b - gamma1) H, Arb's rigorous Gauss-Legendre at %d bits:"
             " the period of gamma1(t), to %d bits",
             (int) fmpq_poly_degree(num), (int) fmpq_poly_degree(den),
             (int) prec, (int) arb_rel_accuracy_bits(T));
}

/* Returns 1 if P = gamma3^2 divides num exactly at the point: then num
   != 0 on (a, b) keeps P > 0 there (P > 0 at statement 4's gamma1), and
   the motion passes from gamma3 > 0 to gamma3 < 0 only at a turning
   point of gamma1. */
static int sheet_turns(const fmpq_poly_t num, const orb_cert_t c,
                       const orb_derived_t d)
{
    fmpq_poly_t P, q, r;
    int ok;
    fmpq_poly_init(P);
    fmpq_poly_init(q);
    fmpq_poly_init(r);
    orb_cert_univ(P, d->g, c, d);
    ok = !fmpq_poly_is_zero(P);
    if (ok)
    {
        fmpq_poly_divrem(q, r, num, P);
        ok = fmpq_poly_is_zero(r);
    }
    fmpq_poly_clear(P);
    fmpq_poly_clear(q);
    fmpq_poly_clear(r);
    return ok;
}

/* Returns 1 if the simple root x (a ball) of num is shown to be a root
   of gamma2^2 (of R = M^2 (1 - x^2) - N^2, or 1 - x^2 - P), or of P on
   gamma3^2 = P, at the point of c: with g = gcd(num, that product) and
   num = g h, x is a root of exactly one of g and h, so h(x) != 0 (ball)
   makes it one of g.  A motion one way turns in gamma1 only there. */
static int orbit_turns(const fmpq_poly_t num, const arb_t x,
                       const orb_cert_t c, const orb_derived_t d, slong prec)
{
    fmpq_poly_t R, t;
    arb_t v;
    int ok;
    fmpq_poly_init(R);
    fmpq_poly_init(t);
    arb_init(v);
    orb_cert_gamma2_sq(R, NULL, c, d);
    if (d->square)
    {
        orb_cert_univ(t, d->g, c, d);
        fmpq_poly_mul(R, R, t);             /* times P */
    }
    fmpq_poly_gcd(t, num, R);
    ok = fmpq_poly_degree(t) > 0;
    if (ok)
    {
        arb_poly_t h;
        arb_poly_init(h);
        fmpq_poly_div(t, num, t);
        arb_poly_set_fmpq_poly(h, t, prec);
        arb_poly_evaluate(v, h, x, prec);
        ok = !arb_contains_zero(v);
        arb_poly_clear(h);
    }
    fmpq_poly_clear(R);
    fmpq_poly_clear(t);
    arb_clear(v);
    return ok;
}

int orb_cert_period_verdict(orb_cert_stmt_struct * st, const arb_t T,
                            int status, const orb_cert_t c, slong prec)
{
    slong need = (slong) (c->in.digits * 3.3219280948873623);
    orb_cert_add_ball(st, "T", T, NULL);
    st->status = ORB_CERT_NOTPROVEN;
    if (status != ARB_CALC_SUCCESS || !arb_is_finite(T)
        || !arb_is_positive(T))
        snprintf(st->reason, sizeof(st->reason), "not proven: the"
                 " integration of the period did not converge at %ld bits"
                 " (acb_calc_integrate status %d)", (long) prec, status);
    else if (arb_rel_accuracy_bits(T) < need)
        snprintf(st->reason, sizeof(st->reason), "not proven: T is known to"
                 " %ld bits only, %ld digits need %ld (precision too low)",
                 (long) arb_rel_accuracy_bits(T), (long) c->in.digits,
                 (long) need);
    else
        st->status = ORB_CERT_PROVEN;
    return st->status == ORB_CERT_PROVEN;
}

/* Statement 5 on a curve: "proven" only with the ball T containing the
   period of gamma1(t) (certify.h). */
void orb_cert_curve_period(orb_cert_t c, const orb_derived_t d)
{
    orb_cert_stmt_struct * st = c->st + 4;
    slong prec = c->prec + 32, ia = -1, ib = -1, k, try;
    fmpq_poly_t num, den;
    period_fn_struct p;
    const char * odd;
    arb_t T, a, b;
    int r = 1, ok;

    st->status = ORB_CERT_NOTPROVEN;
    if (!c->motion)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: no real"
                 " motion (statement 4)");
        return;
    }
    fmpq_poly_init(num);
    fmpq_poly_init(den);
    arb_init(T);
    arb_init(a);
    arb_init(b);
    odd = orb_cert_curve_speed(num, den, c, d);
    if (odd != NULL && orb_cert_curve_period_odd(st, c, d))
        goto done;
    if (odd != NULL)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven:"
                 " gamma1dot^2 depends on the sign of gamma2%s (the odd part"
                 " of %s does not vanish at the point)", d->square
                 ? " or gamma3" : "", odd);
        goto done;
    }
    if (d->square && !sheet_turns(num, c, d))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: gamma3^2 ="
                 " P does not divide the numerator of gamma1dot^2 exactly,"
                 " so P might vanish between its roots");
        goto done;
    }
    {
        fmpq_t v;
        fmpq_init(v);
        fmpq_poly_evaluate_fmpq(v, num, c->curve_q);
        ok = fmpq_sgn(v) > 0;
        fmpq_clear(v);
    }
    if (!ok)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the exact"
                 " gamma1dot^2 is not > 0 at statement 4's gamma1");
        goto done;
    }
    for (try = 0; try < 4 && r == 1; try++)
    {
        if (try > 0)
        {
            _acb_vec_clear(p.r, p.nr);
            flint_free(p.mult);
        }
        r = turning_points(&p, &ia, &ib, num, c->curve_q, prec << try);
    }
    if (r != 0)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: %s", r == 1
                 ? "the real roots of the numerator of gamma1dot^2 were not"
                 " separated from each other and from gamma1 = q" : r == 2
                 ? "the numerator of gamma1dot^2 has no real root below"
                 " statement 4's gamma1" : "the numerator of gamma1dot^2 has"
                 " no real root above statement 4's gamma1");
        goto roots;
    }
    arb_set(a, acb_realref(p.r + ia));
    arb_set(b, acb_realref(p.r + ib));
    orb_cert_add_ball(st, "a, the turning point below statement 4's"
                      " gamma1", a, NULL);
    orb_cert_add_ball(st, "b, the turning point above statement 4's"
                      " gamma1", b, NULL);
    if (p.mult[ia] > 1 || p.mult[ib] > 1)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the turning"
                 " point %s is a root of multiplicity %ld of gamma1dot^2:"
                 " the motion tends to it asymptotically (infinite period)",
                 p.mult[ia] > 1 ? "a" : "b",
                 (long) (p.mult[ia] > 1 ? p.mult[ia] : p.mult[ib]));
        goto roots;
    }
    if (!orb_cert_poly_positive(den, a, b, c->curve_q, prec))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the"
                 " denominator of gamma1dot^2 (rho, and M for a quotient) is"
                 " not shown nonzero on [a, b]");
        goto roots;
    }
    if (c->curve_dir != 0 && (!orbit_turns(num, a, c, d, prec)
                              || !orbit_turns(num, b, c, d, prec)))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the turning"
                 " point %s is not shown to be a root of gamma2^2%s: a"
                 " motion one way turns in gamma1 only there",
                 orbit_turns(num, a, c, d, prec) ? "b" : "a", d->square
                 ? " or of gamma3^2" : "");
        goto roots;
    }
    /* H: the other roots, -lc(num), den as balls */
    arb_init(p.m);
    arb_init(p.h);
    arb_init(p.lc);
    arb_poly_init(p.den);
    arb_add(p.m, a, b, prec);
    arb_mul_2exp_si(p.m, p.m, -1);
    arb_sub(p.h, b, a, prec);
    arb_mul_2exp_si(p.h, p.h, -1);
    {
        fmpq_t lc;
        fmpq_init(lc);
        fmpq_poly_get_coeff_fmpq(lc, num, fmpq_poly_degree(num));
        arb_set_fmpq(p.lc, lc, prec);
        arb_neg(p.lc, p.lc);
        fmpq_clear(lc);
    }
    arb_poly_set_fmpq_poly(p.den, den, prec);
    /* a and b to the end, out of the product */
    to_end(&p, ia, p.nr - 1);
    to_end(&p, ib == p.nr - 1 ? ia : ib, p.nr - 2);
    p.nr -= 2;
    k = orb_cert_period_integral(T, &p, prec);
    p.nr += 2;
    if (orb_cert_period_verdict(st, T, (int) k, c, prec))
    {
        proven_reason(st, num, den, T, prec);
        if (c->curve_dir != 0)
        {
            size_t n = strlen(st->reason);
            snprintf(st->reason + n, sizeof(st->reason) - n, "; a and b"
                     " are roots of gamma2^2%s (exact gcd, Arb), the only"
                     " places where a motion one way turns in gamma1",
                     d->square ? " or gamma3^2" : "");
        }
    }
    arb_clear(p.m);
    arb_clear(p.h);
    arb_clear(p.lc);
    arb_poly_clear(p.den);
roots:
    _acb_vec_clear(p.r, p.nr);
    flint_free(p.mult);
done:
    fmpq_poly_clear(num);
    fmpq_poly_clear(den);
    arb_clear(T);
    arb_clear(a);
    arb_clear(b);
}
