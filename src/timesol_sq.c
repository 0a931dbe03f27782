/*
    timesol_sq.c: the closed form of a motion on the orbit gamma3^2 = P
    (doc/time-solution.md, "Curves", "gamma3^2 = P").

    At the point P = p0 + p1 x must be affine (p1 != 0), so that gamma2^2
    = r(x) = 1 - x^2 - P = -(x - r_a)(x - r_b) is a quadratic; gamma1dot^2
    = G = num/den (orb_cert_curve_speed, exact) a polynomial of degree 2
    or 3 over a constant after the cancellation of gcd(num, den), with
    simple roots; r P must divide num exactly (gamma2 = 0 and gamma3 = 0
    are turning points, and not at the same root).  The sn^2 form in
    homogeneous roots (timesol.c) writes each factor q_j x - p_j as a
    constant C_j times 1, sn^2, cn^2, dn^2 over den = b0 + b1 sn^2, b0 =
    [13], b1 = -q1' [23].  gamma3^2 = p1 (x - e), e = -p0/p1 a root of G,
    is then p1 C_j J^2/den with J = 1, sn, cn or dn, and its square root
    is a Jacobi function when den is a square:

    - r1' at infinity (a cubic with the motion [e1, e2], a quadratic):
      b1 = 0, den = b0 is constant, gamma3 = kap3 J/den;
    - r4' at infinity, r1' finite (a cubic with the motion [e2, e3]):
      [14] = [24] = 1, so m = [23]/[13] and den = [13] (1 - m sn^2) =
      [13] dn^2; gamma3 = sqrt(p1 C_j/[13]) J/dn = kap3 J dn/den.

    In both, gamma3 = kap3 J4/den with kap3 = b0 sqrt(p1 C_j/b0) (gamma3
    > 0 for small t > 0; J4 > 0 for small u > 0), and W =
    v/(gamma2 gamma3) = (rho/kap3) (sn cn dn/J2)/J4 = rho4 J5/den with
    rho4 = rho b0/kap3, J5 = (sn cn dn/(J2 J)) (times dn in the second
    case, 1/dn = [13] dn/den): analytic since r P divides G.  A motion one
    way round the orbit (certify --circulating) keeps sigma3 = sign(gamma2
    gamma3 gamma1dot): gamma3 then has the sign sigma3 for small t > 0.
    Refused: a
    quartic G (den = [13] - [23] sn^2 with [23]/[13] != m is no square:
    sqrt(den) branches), the cn form (two real roots: x - r1 is 1 - cn
    over den).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include "timesol.h"

/* Sets P (gamma3^2 = P at the point), num, den (gamma1dot^2, their
   common factor cancelled) and r = 1 - x^2 - P; returns 1 if P is
   affine, G square-free of degree 2 to 4 over a constant and r P
   divides num, else 0 with the reason in why. */
static int sq_speed(fmpq_poly_t P, fmpq_poly_t num, fmpq_poly_t den,
                    fmpq_poly_t r, const orb_cert_t c, const orb_derived_t d,
                    char * why, size_t len)
{
    const char * odd;
    fmpq_poly_t t;
    int ok = 0;
    fmpq_poly_init(t);
    orb_cert_univ(P, d->g, c, d);
    odd = orb_cert_curve_speed(num, den, c, d);
    fmpq_poly_gcd(t, num, den);
    fmpq_poly_div(num, num, t);
    fmpq_poly_div(den, den, t);
    fmpq_poly_set_si(r, 1);
    fmpq_poly_set_coeff_si(r, 2, -1);
    fmpq_poly_sub(r, r, P);                 /* 1 - x^2 - P */
    if (fmpq_poly_degree(P) != 1)
        snprintf(why, len, "gamma3^2 = P with P of degree %ld at the point:"
                 " only an affine P is implemented",
                 (long) fmpq_poly_degree(P));
    else if (odd != NULL)
        snprintf(why, len, "gamma1dot^2 depends on the sign of gamma2 or"
                 " gamma3 (%s)", odd);
    else if (orb_timesol_elliptic(num, den, why, len))
    {
        if (fmpq_poly_rem(t, num, r), !fmpq_poly_is_zero(t))
            snprintf(why, len, "the roots of gamma2^2 = 1 - gamma1^2 - P are"
                     " not roots of gamma1dot^2 (exact): gamma2 is no"
                     " product of sn, cn, dn; not implemented");
        else if (fmpq_poly_rem(t, num, P), !fmpq_poly_is_zero(t))
            snprintf(why, len, "the root of P is not a root of gamma1dot^2"
                     " (exact): gamma3 = sqrt(P) is no product of sn, cn,"
                     " dn; not implemented");
        else if (fmpq_poly_mul(t, r, P), fmpq_poly_rem(t, num, t),
                 !fmpq_poly_is_zero(t))
            snprintf(why, len, "gamma2 and gamma3 vanish at the same root"
                     " of gamma1dot^2: v/(gamma2 gamma3) is not analytic"
                     " there; not implemented");
        else
            ok = 1;
    }
    fmpq_poly_clear(t);
    return ok;
}

/* r = [ij] = p_j q_i - p_i q_j, the roots in homogeneous coordinates
   ((p, 1), or (1, 0) where q = 0) */
static void bracket(arb_t r, arb_srcptr p, const int * q, slong i, slong j,
                    slong prec)
{
    if (!q[i] && !q[j])
        arb_zero(r);
    else if (!q[i])
        arb_set_si(r, -1);
    else if (!q[j])
        arb_one(r);
    else
        arb_sub(r, p + j, p + i, prec);
}

int orb_timesol_set_sq(orb_timesol_t ts, const orb_cert_t c,
                       const orb_model_t m, const orb_derived_t d,
                       slong prec, char * why, size_t len)
{
    static const int jexp[4][3] = { {0,0,0}, {1,0,0}, {0,1,0}, {0,0,1} };
    fmpq_poly_t P, num, den, r;
    acb_ptr rt = _acb_vec_init(4);
    arb_ptr p = _arb_vec_init(4), rb = _arb_vec_init(2);
    arb_t lead, one, t, e, Cj;
    fmpq_t x;
    int q4[4] = { 0, 1, 1, 1 }, ok = 0, s3, i;
    slong n, nreal, ia = -1, j, k;

    fmpq_poly_init(P);
    fmpq_poly_init(num);
    fmpq_poly_init(den);
    fmpq_poly_init(r);
    arb_init(lead);
    arb_init(one);
    arb_init(t);
    arb_init(e);
    arb_init(Cj);
    fmpq_init(x);
    if (!sq_speed(P, num, den, r, c, d, why, len)
        || orb_timesol_set_system(ts, c, m, d, why, len))
        goto done;
    n = fmpq_poly_degree(num);
    if (!orb_timesol_motion_roots(rt, &nreal, &ia, rb, num, r, c->curve_q,
                                  prec, why, len))
        goto done;
    /* lead: G = lead prod (q_j x - p_j), the root at infinity a factor
       -1 for a cubic */
    fmpq_poly_get_coeff_fmpq(x, num, n);
    arb_set_fmpq(lead, x, prec);
    fmpq_poly_get_coeff_fmpq(x, den, 0);
    arb_set_fmpq(t, x, prec);
    arb_div(lead, lead, t, prec);
    arb_one(one);
    if (n == 3 && nreal == 3 && (ia == 0 || ia == 1))
    {
        /* the root at infinity before the motion [e1, e2] or after the
           motion [e2, e3] */
        q4[0] = ia != 0;
        q4[3] = ia == 0;
        for (k = 0; k < 3; k++)
            arb_set(p + k + (ia == 0), acb_realref(rt + k));
        arb_neg(lead, lead);
    }
    else if (n == 2 && nreal == 2 && ia == 0)
    {
        q4[3] = 0;
        arb_set(p + 1, acb_realref(rt + 0));
        arb_set(p + 2, acb_realref(rt + 1));
    }
    else
    {
        if (n == 4)
            snprintf(why, len, "gamma3^2 = P with gamma1dot^2 a quartic: den"
                     " = b0 + b1 Z is no square and sqrt(P) = sqrt(C"
                     " J^2/den) is no product of sn, cn, dn; not"
                     " implemented");
        else
            snprintf(why, len, "root configuration (degree %ld, %ld real"
                     " roots, motion after root %ld) not implemented on"
                     " gamma3^2 = P", (long) n, (long) nreal, (long) ia + 1);
        goto done;
    }
    if (!orb_timesol_set_sn2(ts, p, q4, lead, rb, one, prec, why, len))
        goto done;
    if (q4[0] == 0 && !arb_is_zero(ts->b1))
    {
        snprintf(why, len, "internal: den is not constant");
        goto done;
    }
    /* e = -p0/p1, the root of P: which of r1', ..., r4' */
    fmpq_poly_get_coeff_fmpq(ts->p0, P, 0);
    fmpq_poly_get_coeff_fmpq(ts->p1, P, 1);
    fmpq_div(x, ts->p0, ts->p1);
    fmpq_neg(x, x);
    arb_set_fmpq(e, x, prec);
    j = -1;
    for (k = 0; k < 4; k++)
        if (q4[k] && arb_overlaps(p + k, e))
            j = (j < 0) ? k : 4;
    if (j < 0 || j > 3)
    {
        snprintf(why, len, "the root of P is not told apart from the other"
                 " roots of gamma1dot^2 at %ld bits", (long) prec);
        goto done;
    }
    /* C_j: x - r1' = [12][13], x - r2' = [23][12] S, x - r3' = -[23][13]
       cn^2, x - r4' = -[24][13] dn^2, over den */
    if (j == 0)
    {
        bracket(Cj, p, q4, 0, 1, prec);
        bracket(t, p, q4, 0, 2, prec);
    }
    else if (j == 1)
    {
        bracket(Cj, p, q4, 1, 2, prec);
        bracket(t, p, q4, 0, 1, prec);
    }
    else
    {
        bracket(Cj, p, q4, 1, j, prec);
        bracket(t, p, q4, 0, 2, prec);
        arb_neg(t, t);
    }
    arb_mul(Cj, Cj, t, prec);
    arb_set_fmpq(t, ts->p1, prec);
    arb_mul(t, t, Cj, prec);
    arb_div(t, t, ts->b0, prec);
    if (!arb_is_positive(t))
    {
        snprintf(why, len, "gamma3^2 = P is not shown positive in the"
                 " closed form");
        goto done;
    }
    /* gamma3 > 0 for small t > 0: statement 5 (proven, as emit asks)
       has gamma1dot^2 even in gamma2 and gamma3, so both signs of
       gamma3 start a motion of the point.  A motion one way keeps
       sigma3 = sign(gamma2 gamma3 gamma1dot) (doc/ansatz.md), which
       statement 4 gives; for small t > 0 gamma2 > 0 and gamma1dot > 0,
       so gamma3 has the sign sigma3 there. */
    s3 = c->curve_dir != 0 ? c->curve_s2 * c->curve_s3 * c->curve_dir : 1;
    ts->s3 = s3;
    arb_sqrt(ts->kap3, t, prec);
    arb_mul(ts->kap3, ts->kap3, ts->b0, prec);
    if (s3 < 0)
        arb_neg(ts->kap3, ts->kap3);
    for (i = 0; i < 3; i++)
    {
        ts->e4[i] = jexp[j][i] + (i == 2 && q4[0]);
        ts->e5[i] = ts->e3[i] - jexp[j][i] + (i == 2 && q4[0]);
        if (ts->e5[i] < 0)
        {
            snprintf(why, len, "internal: v/(gamma2 gamma3) is not a"
                     " product of sn, cn, dn");
            goto done;
        }
    }
    arb_mul(ts->rho4, ts->rho, ts->b0, prec);
    arb_div(ts->rho4, ts->rho4, ts->kap3, prec);
    ts->curve = 1;
    ts->square = 1;
    ts->prec = prec;
    fmpq_zero(ts->c);
    fmpq_zero(ts->c1);
    ok = orb_timesol_finish(ts, num, den, prec, why, len);
    /* gamma3 changes sign after T when J4 is sn or cn */
    if (ok && (ts->e4[0] + ts->e4[1]) % 2)
        ts->state_period = 2;
done:
    _acb_vec_clear(rt, 4);
    _arb_vec_clear(p, 4);
    _arb_vec_clear(rb, 2);
    fmpq_poly_clear(P);
    fmpq_poly_clear(num);
    fmpq_poly_clear(den);
    fmpq_poly_clear(r);
    arb_clear(lead);
    arb_clear(one);
    arb_clear(t);
    arb_clear(e);
    arb_clear(Cj);
    fmpq_clear(x);
    return !ok;
}
