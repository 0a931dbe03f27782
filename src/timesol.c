/*
    timesol.c: the closed form of gamma1(t) on the circle gamma3 = c, from
    the roots of G(x) = gamma1dot^2 = a (x - r1)(x - r2)(x - r3)(x - r4)/L0.

    Four real roots (kind SN2).  Name the roots r1', r2', r3', r4' in the
    cyclic order of the real projective line so that the motion interval
    is [r2', r3'] (for [r2, r3]: r1..r4; [r3, r4]: r2, r3, r4, r1; [r1, r2]:
    r4, r1, r2, r3).  With S = sn^2(u|m),
      x = (r2'(r3' - r1') - r1'(r3' - r2') S) / ((r3' - r1') - (r3' - r2') S),
      m = (r3' - r2')(r4' - r1') / ((r3' - r1')(r4' - r2')),
    one finds, writing den for the denominator,
      x - r1' =  (r2' - r1')(r3' - r1')      / den,
      x - r2' =  (r3' - r2')(r2' - r1') S    / den,
      x - r3' = -(r3' - r2')(r3' - r1') cn^2 / den,
      x - r4' = -(r4' - r2')(r3' - r1') dn^2 / den,
    dx/du = 2 (r3' - r2')(r3' - r1')(r2' - r1') sn cn dn / den^2, hence
    (dx/du)^2 = 4 (x - r1')(x - r2')(r3' - x)(r4' - x)/((r3' - r1')(r4' - r2'))
    and u = w t with w^2 = (a/L0)(r3' - r1')(r4' - r2')/4 > 0.  The
    denominator keeps its sign on S in [0, 1] because (r3' - r2')/(r3' - r1')
    < 1.  Since +-s = +-sqrt(1 - c^2) are two of the roots, gamma2^2 =
    -(x - s)(x + s) is the product of two of the factors above: gamma2 =
    kap J / den with J a product of two of 1, sn, cn, dn, which follows
    gamma2 through 0 with its sign.

    Two real roots (kind CN): they are -s < s, with the pair b1 +- i a1;
    A^2 = (s - b1)^2 + a1^2, B^2 = (s + b1)^2 + a1^2 and (Byrd & Friedman
    259.00) x = (s B - s A - (s B + s A) cn) / ((A + B) + (A - B) cn),
    m = ((2s)^2 - (A - B)^2)/(4 A B), w^2 = |a/L0| A B; gamma2 = sqrt(A B)
    2s sn / den, v/gamma2 = 2 w sqrt(A B) dn / den.

    The same two forms serve the curves of timesol_curve.c, with general
    roots, gamma2^2 = -lr (x - r_a)(x - r_b) for two of them, and for a
    cubic the root r1' or r4' at infinity, for a quadratic both (m = 0:
    sn = sin, cn = cos, dn = 1) (homogeneous roots: the differences rj' -
    ri' become [ij] = p_j q_i - p_i q_j, q = 0 there).

    The construction checks itself: at sample times, in balls, gamma1dot^2
    = G(gamma1), |gamma|^2 = 1, gamma3 = c + c1 gamma1 (on gamma3^2 = P,
    timesol_sq.c: gamma3^2 = P(gamma1)) and d gamma/dt = gamma x omega.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <string.h>
#include <arb_fmpz_poly.h>
#include "timesol.h"
#include "jacobi.h"
#include "classify.h"

void orb_timesol_init(orb_timesol_t ts)
{
    memset(ts, 0, sizeof(orb_timesol_struct));
    ts->s2 = ts->s3 = 1;
    arb_init(ts->m);
    arb_init(ts->K);
    arb_init(ts->T);
    arb_init(ts->w);
    arb_init(ts->a0);
    arb_init(ts->a1);
    arb_init(ts->b0);
    arb_init(ts->b1);
    arb_init(ts->kap);
    arb_init(ts->rho);
    arb_init(ts->g_lo);
    arb_init(ts->g_hi);
    fmpq_init(ts->c);
    fmpq_init(ts->c1);
    fmpq_init(ts->f);
    fmpq_init(ts->h);
    fmpq_init(ts->p0);
    fmpq_init(ts->p1);
    arb_init(ts->kap3);
    arb_init(ts->rho4);
    vfy_system_init(ts->sys);
}

void orb_timesol_clear(orb_timesol_t ts)
{
    arb_clear(ts->m);
    arb_clear(ts->K);
    arb_clear(ts->T);
    arb_clear(ts->w);
    arb_clear(ts->a0);
    arb_clear(ts->a1);
    arb_clear(ts->b0);
    arb_clear(ts->b1);
    arb_clear(ts->kap);
    arb_clear(ts->rho);
    arb_clear(ts->g_lo);
    arb_clear(ts->g_hi);
    fmpq_clear(ts->c);
    fmpq_clear(ts->c1);
    fmpq_clear(ts->f);
    fmpq_clear(ts->h);
    fmpq_clear(ts->p0);
    fmpq_clear(ts->p1);
    arb_clear(ts->kap3);
    arb_clear(ts->rho4);
    vfy_system_clear(ts->sys);
}

/* Returns the index j < n of the only finite root r[j] (q[j] != 0, q
   NULL: all finite) overlapping x, or -1. */
static slong which_root(arb_srcptr r, const int * q, slong n, const arb_t x)
{
    slong j, k = -1;
    for (j = 0; j < n; j++)
        if ((q == NULL || q[j]) && arb_overlaps(r + j, x))
        {
            if (k >= 0)
                return -1;
            k = j;
        }
    return k;
}

/* r = [ij] = p_j q_i - p_i q_j (homogeneous coordinates of the roots:
   (p[j], 1), or (1, 0) where q[j] = 0, at infinity; q NULL: all finite) */
static void bracket(arb_t r, arb_srcptr p, const int * q, slong i, slong j,
                    slong prec)
{
    int qi = q == NULL || q[i], qj = q == NULL || q[j];
    if (!qi && !qj)
        arb_zero(r);
    else if (!qi)
        arb_set_si(r, -1);
    else if (!qj)
        arb_one(r);
    else
        arb_sub(r, p + j, p + i, prec);
}

int orb_timesol_set_sn2(orb_timesol_t ts, arb_srcptr p, const int * q,
                        const arb_t lead, arb_srcptr rr, const arb_t lr,
                        slong prec, char * why, size_t len)
{
    arb_t d21, d20, d10, d31, t, Cj[4];
    static const int jexp[4][3] = { {0,0,0}, {1,0,0}, {0,1,0}, {0,0,1} };
    slong ja, jb, i;
    int ok = 1;

    arb_init(d21);
    arb_init(d20);
    arb_init(d10);
    arb_init(d31);
    arb_init(t);
    for (i = 0; i < 4; i++)
        arb_init(Cj[i]);
    bracket(d21, p, q, 1, 2, prec);
    bracket(d20, p, q, 0, 2, prec);
    bracket(d10, p, q, 0, 1, prec);
    bracket(d31, p, q, 1, 3, prec);
    ts->kind = ORB_TS_SN2;
    /* a0 = p2' [13], a1 = -p1' [23], b0 = q2' [13], b1 = -q1' [23] */
    arb_mul(ts->a0, p + 1, d20, prec);
    if (q != NULL && !q[0])
        arb_one(ts->a1);
    else
        arb_set(ts->a1, p + 0);
    arb_mul(ts->a1, ts->a1, d21, prec);
    arb_neg(ts->a1, ts->a1);
    arb_set(ts->b0, d20);
    if (q != NULL && !q[0])
        arb_zero(ts->b1);
    else
        arb_neg(ts->b1, d21);
    bracket(t, p, q, 0, 3, prec);
    arb_mul(ts->m, d21, t, prec);
    arb_mul(t, d20, d31, prec);
    arb_div(ts->m, ts->m, t, prec);
    arb_mul(t, t, lead, prec);
    arb_abs(t, t);
    arb_sqrt(ts->w, t, prec);
    arb_mul_2exp_si(ts->w, ts->w, -1);
    /* q_j x - p_j = Cj[j] (1, S, cn^2, dn^2)[j] / den */
    arb_mul(Cj[0], d10, d20, prec);
    arb_mul(Cj[1], d21, d10, prec);
    arb_mul(Cj[2], d21, d20, prec);
    arb_neg(Cj[2], Cj[2]);
    arb_mul(Cj[3], d31, d20, prec);
    arb_neg(Cj[3], Cj[3]);
    ja = which_root(p, q, 4, rr + 0);
    jb = which_root(p, q, 4, rr + 1);
    if (ja < 0 || jb < 0 || ja == jb)
    {
        snprintf(why, len, "the roots of gamma2^2 are not told apart from"
                 " the other roots of G at %ld bits", (long) prec);
        ok = 0;
        goto done;
    }
    arb_mul(t, Cj[ja], Cj[jb], prec);
    arb_neg(t, t);
    if (lr != NULL)
        arb_mul(t, t, lr, prec);
    if (!arb_is_positive(t))
    {
        snprintf(why, len, "gamma2^2 = -lr (x - r_a)(x - r_b) is not shown"
                 " positive in the closed form");
        ok = 0;
        goto done;
    }
    arb_sqrt(ts->kap, t, prec);
    if (arb_is_negative(d20))
        arb_neg(ts->kap, ts->kap);
    else if (!arb_is_positive(d20))
    {
        snprintf(why, len, "the sign of r3' - r1' is not decided");
        ok = 0;
        goto done;
    }
    for (i = 0; i < 3; i++)
    {
        ts->e2[i] = jexp[ja][i] + jexp[jb][i];
        ts->e3[i] = 1 - ts->e2[i];
    }
    /* rho = 2 w (r3' - r2')(r3' - r1')(r2' - r1') / kap */
    arb_mul(t, d21, d20, prec);
    arb_mul(t, t, d10, prec);
    arb_mul(t, t, ts->w, prec);
    arb_mul_2exp_si(t, t, 1);
    arb_div(ts->rho, t, ts->kap, prec);
    arb_set(ts->g_lo, p + 1);
    arb_set(ts->g_hi, p + 2);
    ts->cross_lo = (ja == 1 || jb == 1);
    ts->cross_hi = (ja == 2 || jb == 2);
    /* gamma1 has period 2K in u */
    orb_jacobi_k(ts->K, ts->m, prec);
    arb_div(ts->T, ts->K, ts->w, prec);
    arb_mul_2exp_si(ts->T, ts->T, 1);
done:
    arb_clear(d21);
    arb_clear(d20);
    arb_clear(d10);
    arb_clear(d31);
    arb_clear(t);
    for (i = 0; i < 4; i++)
        arb_clear(Cj[i]);
    return ok;
}

void orb_timesol_set_cn(orb_timesol_t ts, acb_srcptr r, const arb_t lead,
                        const arb_t lr, slong prec)
{
    arb_t A, B, t, u, r21;
    const arb_struct * r1 = acb_realref(r + 0), * r2 = acb_realref(r + 1),
                     * b1 = acb_realref(r + 2), * a1 = acb_imagref(r + 2);
    arb_init(A);
    arb_init(B);
    arb_init(t);
    arb_init(u);
    arb_init(r21);
    arb_sqr(u, a1, prec);
    arb_sub(t, r2, b1, prec);
    arb_sqr(t, t, prec);
    arb_add(A, t, u, prec);
    arb_sqrt(A, A, prec);
    arb_sub(t, r1, b1, prec);
    arb_sqr(t, t, prec);
    arb_add(B, t, u, prec);
    arb_sqrt(B, B, prec);
    arb_sub(r21, r2, r1, prec);
    ts->kind = ORB_TS_CN;
    /* a0 = r2 B + r1 A, a1 = -(r2 B - r1 A), b0 = A + B, b1 = A - B */
    arb_mul(t, r2, B, prec);
    arb_mul(u, r1, A, prec);
    arb_add(ts->a0, t, u, prec);
    arb_sub(ts->a1, u, t, prec);
    arb_add(ts->b0, A, B, prec);
    arb_sub(ts->b1, A, B, prec);
    /* m = ((r2 - r1)^2 - (A - B)^2)/(4 A B) */
    arb_sqr(t, r21, prec);
    arb_sqr(u, ts->b1, prec);
    arb_sub(t, t, u, prec);
    arb_mul(u, A, B, prec);
    arb_div(ts->m, t, u, prec);
    arb_mul_2exp_si(ts->m, ts->m, -2);
    /* w = sqrt(|lead| A B) */
    arb_mul(t, u, lead, prec);
    arb_abs(t, t);
    arb_sqrt(ts->w, t, prec);
    arb_sqrt(u, u, prec);                /* sqrt(A B) */
    arb_mul(ts->kap, u, r21, prec);
    arb_mul(ts->rho, u, ts->w, prec);
    arb_mul_2exp_si(ts->rho, ts->rho, 1);
    if (lr != NULL)
    {
        /* gamma2^2 = lr (r1 - x)(x - r2): kap sqrt(lr), rho / sqrt(lr) */
        arb_sqrt(t, lr, prec);
        arb_mul(ts->kap, ts->kap, t, prec);
        arb_div(ts->rho, ts->rho, t, prec);
    }
    ts->e2[0] = 1;
    ts->e2[1] = ts->e2[2] = 0;
    ts->e3[0] = ts->e3[1] = 0;
    ts->e3[2] = 1;
    arb_set(ts->g_lo, r1);
    arb_set(ts->g_hi, r2);
    ts->cross_lo = ts->cross_hi = 1;
    /* gamma1 has period 4K in u */
    orb_jacobi_k(ts->K, ts->m, prec);
    arb_div(ts->T, ts->K, ts->w, prec);
    arb_mul_2exp_si(ts->T, ts->T, 2);
    arb_clear(A);
    arb_clear(B);
    arb_clear(t);
    arb_clear(u);
    arb_clear(r21);
}

/* Checks the closed form against G, the sphere, the curve and the
   Poisson equations at a few times; returns 1 if every check holds in
   balls. */
static int self_check(const orb_timesol_t ts, const fmpq_poly_t Gnum,
                      const fmpq_poly_t Gden, slong prec, char * why,
                      size_t len)
{
    static const int num[5] = { 1, 3, 5, 7, 11 };
    arb_ptr y = _arb_vec_init(12);
    arb_t t, G, x, e;
    arb_poly_t gn, gd;
    int k, i, ok = 1;
    arb_init(t);
    arb_init(G);
    arb_init(x);
    arb_init(e);
    arb_poly_init(gn);
    arb_poly_init(gd);
    arb_poly_set_fmpq_poly(gn, Gnum, prec);
    arb_poly_set_fmpq_poly(gd, Gden, prec);
    for (k = 0; k < 5 && ok; k++)
    {
        arb_mul_si(t, ts->T, num[k], prec);
        arb_div_si(t, t, 13, prec);
        orb_timesol_state_jet(y, ts, t, 2, prec);
        /* gamma1dot^2 - G(gamma1) */
        arb_poly_evaluate(G, gn, y + 0, prec);
        arb_poly_evaluate(x, gd, y + 0, prec);
        arb_div(G, G, x, prec);
        arb_sqr(e, y + 1, prec);
        arb_sub(e, e, G, prec);
        ok = arb_contains_zero(e);
        /* gamma1^2 + gamma2^2 + gamma3^2 - 1 */
        arb_sqr(e, y + 0, prec);
        arb_addmul(e, y + 2, y + 2, prec);
        arb_addmul(e, y + 4, y + 4, prec);
        arb_sub_ui(e, e, 1, prec);
        ok = ok && arb_contains_zero(e);
        if (ts->square)
        {
            /* gamma3^2 - (p0 + p1 gamma1) */
            arb_set_fmpq(x, ts->p1, prec);
            arb_mul(x, x, y + 0, prec);
            arb_set_fmpq(e, ts->p0, prec);
            arb_add(x, x, e, prec);
            arb_sqr(e, y + 4, prec);
            arb_sub(e, e, x, prec);
        }
        else
        {
            /* gamma3 - (c + c1 gamma1) */
            arb_set_fmpq(x, ts->c1, prec);
            arb_mul(x, x, y + 0, prec);
            arb_set_fmpq(e, ts->c, prec);
            arb_add(x, x, e, prec);
            arb_sub(e, y + 4, x, prec);
        }
        ok = ok && arb_contains_zero(e);
        /* d gamma/dt = gamma x omega */
        for (i = 0; i < 3 && ok; i++)
        {
            int p = (i + 1) % 3, q = (i + 2) % 3;
            arb_mul(e, y + 2 * p, y + 2 * (3 + q), prec);
            arb_submul(e, y + 2 * q, y + 2 * (3 + p), prec);
            arb_sub(e, e, y + 2 * i + 1, prec);
            ok = arb_contains_zero(e);
        }
        if (!ok)
            snprintf(why, len, "internal: the closed form fails its own"
                     " check at t = %d T/13", num[k]);
    }
    _arb_vec_clear(y, 12);
    arb_clear(t);
    arb_clear(G);
    arb_clear(x);
    arb_clear(e);
    arb_poly_clear(gn);
    arb_poly_clear(gd);
    return ok;
}

int orb_timesol_finish(orb_timesol_t ts, const fmpq_poly_t Gnum,
                       const fmpq_poly_t Gden, slong prec, char * why,
                       size_t len)
{
    arb_t s;
    int ok;
    arb_init(s);
    arb_sub_ui(s, ts->m, 1, prec);
    ok = arb_is_nonnegative(ts->m) && arb_is_negative(s)
         && arb_is_finite(ts->T);
    arb_clear(s);
    if (!ok)
    {
        snprintf(why, len, "the modulus or the period is not decided at"
                 " %ld bits", (long) prec);
        return 0;
    }
    ts->state_period = (ts->cross_lo + ts->cross_hi == 1) ? 2 : 1;
    return self_check(ts, Gnum, Gden, prec, why, len);
}

void orb_timesol_primed(arb_ptr p, acb_srcptr r, slong ia)
{
    static const int perm[3][4] = { {3,0,1,2}, {0,1,2,3}, {1,2,3,0} };
    slong i;
    for (i = 0; i < 4; i++)
        arb_set(p + i, acb_realref(r + perm[ia][i]));
}

int orb_timesol_set_system(orb_timesol_t ts, const orb_cert_t c,
                           const orb_model_t m, const orb_derived_t d,
                           char * why, size_t len)
{
    orb_model_t m2;
    orb_err_t err;
    int bad;
    orb_model_init(m2);
    orb_model_set_point(m2, m, d, c->point);
    bad = orb_model_get_system(ts->sys, m2, err);
    if (bad)
        snprintf(why, len, "%s", err->msg);
    fmpq_set(ts->f, m2->value + ORB_P_F);
    fmpq_set(ts->h, m2->value + ORB_P_H);
    orb_model_clear(m2);
    return bad;
}

int orb_timesol_set_cert(orb_timesol_t ts, const orb_cert_t c,
                         const orb_model_t m, const orb_derived_t d,
                         slong prec, char * why, size_t len)
{
    fmpz_poly_t z;
    fmpq_t q;
    acb_ptr r;
    arb_ptr p;
    arb_t lead, s;
    slong n;
    int ok = 0;

    if (!c->motion || c->st[3].status != ORB_CERT_PROVEN
        || c->st[4].status != ORB_CERT_PROVEN)
    {
        snprintf(why, len, "statements 4 and 5 of the certificate are not"
                 " both proven");
        return 1;
    }
    /* a motion one way on the circle (Lagrange's precession) is a curve
       certificate: gamma1dot^2 quadratic, its direction stated */
    if (!orb_derived_is_circle(d) || c->in.circulating)
        return orb_timesol_set_curve(ts, c, m, d, prec, why, len);
    if (fmpq_poly_degree(c->Gnum) != 4 || fmpq_poly_degree(c->Gden) != 0)
    {
        snprintf(why, len, "gamma1dot^2 is not a quartic over a constant;"
                 " not implemented");
        return 1;
    }
    if (orb_timesol_set_system(ts, c, m, d, why, len))
        return 1;
    fmpq_set(ts->c, c->cval);
    ts->prec = prec;

    fmpz_poly_init(z);
    fmpq_init(q);
    arb_init(lead);
    arb_init(s);
    fmpq_poly_get_numerator(z, c->Gnum);
    n = fmpz_poly_degree(z);
    r = _acb_vec_init(n);
    p = _arb_vec_init(4);
    arb_fmpz_poly_complex_roots(r, z, 0, prec + 20);
    /* lead = a / L0 */
    fmpq_poly_get_coeff_fmpq(q, c->Gnum, 4);
    arb_set_fmpq(lead, q, prec);
    fmpq_poly_get_coeff_fmpq(q, c->Gden, 0);
    arb_set_fmpq(s, q, prec);
    arb_div(lead, lead, s, prec);
    /* s = sqrt(1 - c^2) */
    fmpq_mul(q, c->cval, c->cval);
    fmpq_sub_si(q, q, 1);
    fmpq_neg(q, q);
    arb_set_fmpq(s, q, prec);
    arb_sqrt(s, s, prec);
    if (c->nreal == 4 && c->ia >= 0 && c->ia <= 2)
    {
        arb_ptr rr = _arb_vec_init(2);
        orb_timesol_primed(p, r, c->ia);
        arb_set(rr + 0, s);
        arb_neg(rr + 1, s);
        ok = orb_timesol_set_sn2(ts, p, NULL, lead, rr, NULL, prec, why,
                                 len);
        _arb_vec_clear(rr, 2);
    }
    else if (c->nreal == 2 && c->ia == 0)
    {
        arb_t ms;
        arb_init(ms);
        arb_neg(ms, s);
        if (!arb_overlaps(acb_realref(r + 0), ms)
            || !arb_overlaps(acb_realref(r + 1), s))
            snprintf(why, len, "the two real roots of G are not shown to be"
                     " +-sqrt(1 - c^2)");
        else
        {
            orb_timesol_set_cn(ts, r, lead, NULL, prec);
            ok = 1;
        }
        arb_clear(ms);
    }
    else
        snprintf(why, len, "root configuration (%ld real, motion after"
                 " root %ld) not implemented", (long) c->nreal,
                 (long) c->ia + 1);
    if (ok)
        ok = orb_timesol_finish(ts, c->Gnum, c->Gden, prec, why, len);
    _acb_vec_clear(r, n);
    _arb_vec_clear(p, 4);
    fmpz_poly_clear(z);
    fmpq_clear(q);
    arb_clear(lead);
    arb_clear(s);
    return !ok;
}
