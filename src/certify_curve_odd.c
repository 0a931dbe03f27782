/*
    certify_curve_odd.c: statement 5 on a plane gamma3 = c0 + c1*gamma1
    when gamma1dot^2 depends on the sign of gamma2 (doc/certificate.md,
    "Curves").

    On the orbit gamma2^2 = R = lr (x - a)(b - x) (x = gamma1, lr > 0, a
    quadratic on a plane) and 2D(U + h) = (W0 + gamma2 W1)/Wd, so with
    rho = L/(kappa rd)

        gamma1dot^2 = G+- = R (P0 +- sqrt(R) P1)/DD,
        P0 = kappa rd W0, P1 = kappa rd W1, DD = Wd L,

    G+ on gamma2 > 0 and G- on gamma2 < 0 (exact polynomials at the
    point).  When DD > 0 on [a, b], Q = P0^2 - R P1^2 has no real root
    there and P0 > 0 at statement 4's gamma1 q, both P0 +- sqrt(R) P1 are
    > 0 on [a, b]: the motion runs from a to b with gamma2 > 0 and back
    with gamma2 < 0, passing gamma2 = 0 at the simple roots a and b, and
    the period of gamma1(t) is

        T = int_a^b dx/sqrt(G+) + int_a^b dx/sqrt(G-)
          = (pi/2) int_{-1}^{1} (H+^(-1/2) + H-^(-1/2)) du,

    x = m + h sin(pi u/2), H+- = lr (P0 +- s P1)/DD, s = sqrt(R) =
    sqrt(lr) h cos(pi u/2): analytic in u, so Arb's rigorous Gauss-
    Legendre applies as for the even case.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <acb_calc.h>
#include <arb_fmpz_poly.h>
#include "certify.h"

/* The integrand's data: x = m + h sin(pi u/2), sqrt(gamma2^2) = sl h
   cos(pi u/2), H+- = lr (P0 +- sqrt(gamma2^2) P1)/DD. */
typedef struct
{
    arb_t m, h, lr, sl;          /* x = m + h sin, lr, sqrt(lr) */
    arb_poly_t P0, P1, DD;
}
odd_fn_struct;

/* out = H+^(-1/2) + H-^(-1/2) at u (analytic where the principal square
   roots are). */
static int odd_fn(acb_ptr out, const acb_t u, void * param, slong order,
                  slong prec)
{
    const odd_fn_struct * p = param;
    acb_t x, s, t, p0, p1, dd, y;
    if (order > 1)
        flint_abort();          /* not used by acb_calc_integrate */
    acb_init(x); acb_init(s); acb_init(t); acb_init(p0); acb_init(p1);
    acb_init(dd); acb_init(y);
    acb_mul_2exp_si(t, u, -1);
    acb_sin_cos_pi(x, s, t, prec);
    acb_mul_arb(x, x, p->h, prec);
    acb_add_arb(x, x, p->m, prec);
    acb_mul_arb(s, s, p->h, prec);
    acb_mul_arb(s, s, p->sl, prec);          /* sqrt(R) */
    arb_poly_evaluate_acb(p0, p->P0, x, prec);
    arb_poly_evaluate_acb(p1, p->P1, x, prec);
    arb_poly_evaluate_acb(dd, p->DD, x, prec);
    acb_mul(p1, p1, s, prec);
    acb_add(t, p0, p1, prec);
    acb_mul_arb(t, t, p->lr, prec);
    acb_div(t, t, dd, prec);
    acb_rsqrt_analytic(y, t, order != 0, prec);
    acb_sub(t, p0, p1, prec);
    acb_mul_arb(t, t, p->lr, prec);
    acb_div(t, t, dd, prec);
    acb_rsqrt_analytic(t, t, order != 0, prec);
    acb_add(out, y, t, prec);
    acb_clear(x); acb_clear(s); acb_clear(t); acb_clear(p0); acb_clear(p1);
    acb_clear(dd); acb_clear(y);
    return 0;
}

int orb_cert_odd_integral(arb_t T, const arb_t a, const arb_t b,
                          const arb_t lr, const arb_poly_t P0,
                          const arb_poly_t P1, const arb_poly_t DD,
                          slong prec)
{
    odd_fn_struct q, * p = &q;
    acb_t s, lo, hi;
    mag_t tol;
    int r;
    arb_init(q.m); arb_init(q.h); arb_init(q.lr); arb_init(q.sl);
    arb_poly_init(q.P0); arb_poly_init(q.P1); arb_poly_init(q.DD);
    arb_add(q.m, a, b, prec);
    arb_mul_2exp_si(q.m, q.m, -1);
    arb_sub(q.h, b, a, prec);
    arb_mul_2exp_si(q.h, q.h, -1);
    arb_set(q.lr, lr);
    arb_sqrt(q.sl, q.lr, prec);
    arb_poly_set(q.P0, P0);
    arb_poly_set(q.P1, P1);
    arb_poly_set(q.DD, DD);
    acb_init(s); acb_init(lo); acb_init(hi);
    mag_init(tol);
    acb_set_si(lo, -1);
    acb_one(hi);
    mag_set_ui_2exp_si(tol, 1, -prec);
    r = acb_calc_integrate(s, odd_fn, p, lo, hi, prec, tol, NULL, prec);
    arb_const_pi(T, prec);
    arb_mul_2exp_si(T, T, -1);
    arb_mul(T, T, acb_realref(s), prec);
    if (!arb_contains_zero(acb_imagref(s)))
        arb_indeterminate(T);   /* a real integrand has a real integral */
    acb_clear(s); acb_clear(lo); acb_clear(hi);
    mag_clear(tol);
    arb_clear(q.m); arb_clear(q.h); arb_clear(q.lr); arb_clear(q.sl);
    arb_poly_clear(q.P0); arb_poly_clear(q.P1); arb_poly_clear(q.DD);
    return r;
}

/* Sets a < q < b to the real roots of the quadratic R (balls); returns 1
   if both are isolated on either side of q. */
static int gamma2_roots(arb_t a, arb_t b, const fmpq_poly_t R,
                        const fmpq_t q, slong prec)
{
    fmpz_poly_t z;
    acb_ptr r = _acb_vec_init(2);
    arb_t qb;
    int ok;
    fmpz_poly_init(z);
    arb_init(qb);
    fmpq_poly_get_numerator(z, R);
    arb_fmpz_poly_complex_roots(r, z, 0, prec);
    arb_set_fmpq(qb, q, prec);
    ok = acb_is_real(r) && acb_is_real(r + 1);
    if (ok && arb_lt(acb_realref(r + 1), acb_realref(r)))
        acb_swap(r, r + 1);
    ok = ok && arb_lt(acb_realref(r), qb) && arb_gt(acb_realref(r + 1), qb);
    arb_set(a, acb_realref(r));
    arb_set(b, acb_realref(r + 1));
    _acb_vec_clear(r, 2);
    fmpz_poly_clear(z);
    arb_clear(qb);
    return ok;
}

int orb_cert_curve_period_odd(orb_cert_stmt_struct * st, orb_cert_t c,
                              const orb_derived_t d)
{
    slong prec = c->prec + 32, J;
    fmpq_poly_t R, M, W0, W1, Wd, L, rd, t, Q;
    fmpq_t v;
    arb_t a, b, T;
    const char * why = NULL;
    int r, handled = 1;

    if (d->square || orb_derived_rational(d) || c->curve_dir != 0)
        return 0;
    fmpq_poly_init(R); fmpq_poly_init(M); fmpq_poly_init(W0);
    fmpq_poly_init(W1); fmpq_poly_init(Wd); fmpq_poly_init(L);
    fmpq_poly_init(rd); fmpq_poly_init(t); fmpq_poly_init(Q);
    fmpq_init(v);
    arb_init(a); arb_init(b); arb_init(T);
    orb_cert_gamma2_sq(R, M, c, d);
    /* only 2D(U + h) odd in gamma2, on a plane */
    if (fmpq_poly_degree(R) != 2
        || !orb_cert_orbit_parts(Wd, t, &J, d->W_den, R, M, c, d)
        || !orb_cert_orbit_parts(L, t, &J, d->lambda1, R, M, c, d)
        || !orb_cert_orbit_parts(rd, t, &J, d->rho_den, R, M, c, d))
    {
        handled = 0;
        goto done;
    }
    orb_cert_orbit_parts(W0, W1, &J, d->W, R, M, c, d);
    fmpq_poly_mul(W0, W0, rd);
    fmpq_poly_scalar_mul_fmpq(W0, W0, d->rho_scale);     /* P0 */
    fmpq_poly_mul(W1, W1, rd);
    fmpq_poly_scalar_mul_fmpq(W1, W1, d->rho_scale);     /* P1 */
    fmpq_poly_mul(Wd, Wd, L);                            /* DD */
    fmpq_poly_evaluate_fmpq(v, Wd, c->curve_q);
    if (fmpq_sgn(v) < 0)
    {
        fmpq_poly_neg(W0, W0);
        fmpq_poly_neg(W1, W1);
        fmpq_poly_neg(Wd, Wd);
    }
    /* Q = P0^2 - R P1^2 */
    fmpq_poly_mul(Q, W0, W0);
    fmpq_poly_mul(t, W1, W1);
    fmpq_poly_mul(t, t, R);
    fmpq_poly_sub(Q, Q, t);
    fmpq_poly_evaluate_fmpq(v, W0, c->curve_q);
    if (!gamma2_roots(a, b, R, c->curve_q, prec))
        why = "the roots a < gamma1 < b of gamma2^2 were not isolated";
    else if (!orb_cert_poly_positive(Wd, a, b, c->curve_q, prec))
        why = "the denominator of gamma1dot^2 is not shown nonzero on"
              " [a, b]";
    else if (fmpq_sgn(v) <= 0
             || !orb_cert_poly_positive(Q, a, b, c->curve_q, prec))
    {
        /* G vanishes on the orbit: the motion turns back */
        orb_cert_curve_period_back(st, c, W0, W1, Wd, Q, R, a, b, prec);
        goto done;
    }
    if (why != NULL)
    {
        st->status = ORB_CERT_NOTPROVEN;
        snprintf(st->reason, sizeof(st->reason), "not proven:"
                 " gamma1dot^2 depends on the sign of gamma2 (the odd part"
                 " of 2D(U + h) does not vanish at the point), and %s", why);
        goto done;
    }
    orb_cert_add_ball(st, "a, the turning point below statement 4's"
                      " gamma1", a, NULL);
    orb_cert_add_ball(st, "b, the turning point above statement 4's"
                      " gamma1", b, NULL);
    {
        arb_poly_t P0, P1, DD;
        arb_t lr;
        arb_poly_init(P0); arb_poly_init(P1); arb_poly_init(DD);
        arb_init(lr);
        fmpq_poly_get_coeff_fmpq(v, R, 2);
        fmpq_neg(v, v);
        arb_set_fmpq(lr, v, prec);
        arb_poly_set_fmpq_poly(P0, W0, prec);
        arb_poly_set_fmpq_poly(P1, W1, prec);
        arb_poly_set_fmpq_poly(DD, Wd, prec);
        r = orb_cert_odd_integral(T, a, b, lr, P0, P1, DD, prec);
        arb_poly_clear(P0); arb_poly_clear(P1); arb_poly_clear(DD);
        arb_clear(lr);
    }
    if (orb_cert_period_verdict(st, T, r, c, prec))
        snprintf(st->reason, sizeof(st->reason), "proven: on the orbit"
                 " gamma1dot^2 = G+- = gamma2^2 (P0 +- gamma2 P1)/DD, G+ on"
                 " gamma2 > 0 and G- on gamma2 < 0 (exact; 2D(U + h) is odd"
                 " in gamma2); DD > 0 on [a, b], the roots of gamma2^2"
                 " around statement 4's gamma1, and Q = P0^2 - gamma2^2 P1^2"
                 " has no real root there with P0 > 0 at that gamma1"
                 " (exact, Arb isolation), so the motion runs from a to b"
                 " with gamma2 > 0 and back with gamma2 < 0; T = int_a^b"
                 " (G+^(-1/2) + G-^(-1/2)) dgamma1 = (pi/2) int_{-1}^{1}"
                 " (H+^(-1/2) + H-^(-1/2)) du, gamma1 = (a + b)/2 + (b -"
                 " a)/2 sin(pi u/2), sqrt(gamma2^2) = sqrt(lr) (b - a)/2"
                 " cos(pi u/2), Arb's rigorous Gauss-Legendre at %ld bits:"
                 " the period of gamma1(t), to %ld bits", (long) prec,
                 (long) arb_rel_accuracy_bits(T));
done:
    fmpq_poly_clear(R); fmpq_poly_clear(M); fmpq_poly_clear(W0);
    fmpq_poly_clear(W1); fmpq_poly_clear(Wd); fmpq_poly_clear(L);
    fmpq_poly_clear(rd); fmpq_poly_clear(t); fmpq_poly_clear(Q);
    fmpq_clear(v);
    arb_clear(a); arb_clear(b); arb_clear(T);
    return handled;
}
