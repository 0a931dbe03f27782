/*
    certify_curve_back.c: statement 5 on a plane when 2D(U + h) is odd in
    gamma2 and the motion turns back (doc/certificate.md, "Curves").

    As in certify_curve_odd.c, gamma1dot^2 = G_s = R F_s/DD on the half
    sign(gamma2) = s of the orbit, F_s = P0 + s sqrt(R) P1, R = lr (x -
    a)(b - x).  The orbit is a loop: the half + from a to b, then the half
    - from b to a.  Where Q = P0^2 - R P1^2 = F_+ F_- has real roots in (a,
    b), each simple root z is a zero of exactly one F_s (s = + when P0 P1
    < 0 there, - when > 0; decided by balls): a point where the velocity
    vanishes.  The motion through statement 4's state (q on the half s2)
    runs between the nearest such zeros behind and ahead of it along the
    loop, z_b and z_f, passing a or b on the way where the loop does.  Its
    period is twice the time from z_b to z_f, a sum over the pieces of
    that arc, each on one half between two of a, b, z_b, z_f.  Each piece
    is integrated in three parts: the middle one as int dx/sqrt(G_s), the
    end ones with x = end +- L v^2, where G_s vanishes simply:

        int dx/sqrt(G_s) = 2 sqrt(L) int_0^1 dv/sqrt(G_s/|x - end|),

    the vanishing factor divided out exactly: at a root of R by (x - a)
    or (b - x), whose square root is then sqrt(L) v; at a zero z of F_s by
    F_s = Q/F_-s and Q/(x - z) = lc(Q) prod (x - r) over the other roots r
    of Q, on an end part short enough that F_-s has no zero on it.  Every
    integrand is analytic, and Arb's rigorous Gauss-Legendre applies.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <acb_calc.h>
#include <arb_fmpz_poly.h>
#include "certify.h"

#define END_A 0     /* an end of a piece: the root a of R */
#define END_B 1     /* the root b of R */
#define END_Z 2     /* a zero of F_s (a root of Q) */

/* One piece of the arc and what its integrand needs. */
typedef struct
{
    int s;                      /* the half: +1 or -1 */
    int klo, khi;               /* END_A, END_B or END_Z */
    slong zlo, zhi;             /* the root of Q at an END_Z end */
    arb_t lo, hi, a, b, lr, sl;
    arb_poly_struct * P0, * P1, * DD;
    acb_srcptr qr;              /* all roots of Q */
    slong nq;
    arb_srcptr lcq;
    /* the part integrated: [u0, u1] inside [lo, hi], singular at most at
       one end (mode) */
    int mode;                   /* 0 regular, 1 at u0 = lo, 2 at u1 = hi */
    arb_t u0, u1;
}
piece_struct;

/* F_s(x)/(x - z), or /(z - x) when neg, at a zero z = qr[iz] of F_s, as
   Q/((x - z) F_-s) with Q/(x - z) the product over the other roots;
   F_-s from p0 and the product p1 = sqrt(R) P1 already evaluated. */
static void f_over_zero(acb_t f, const acb_t x, const acb_t p0,
                        const acb_t p1, slong iz, int neg,
                        const piece_struct * p, slong prec)
{
    acb_t e, o;
    slong k;
    acb_init(e);
    acb_init(o);
    acb_set_arb(f, p->lcq);
    for (k = 0; k < p->nq; k++)
        if (k != iz)
        {
            acb_sub(e, x, p->qr + k, prec);
            acb_mul(f, f, e, prec);
        }
    if (neg)
        acb_neg(f, f);
    if (p->s > 0)
        acb_sub(o, p0, p1, prec);               /* F_- */
    else
        acb_add(o, p0, p1, prec);               /* F_+ */
    acb_div(f, f, o, prec);
    acb_clear(e);
    acb_clear(o);
}

/* out = the integrand in v in [0, 1] of the part [u0, u1] of the piece:
   L/sqrt(G) (mode 0, x = u0 + L v) or 2 sqrt(L)/sqrt(G/|x - end|) (x =
   end +- L v^2 at the singular end), L = u1 - u0. */
static int piece_fn(acb_ptr out, const acb_t v, void * param, slong order,
                    slong prec)
{
    const piece_struct * p = param;
    acb_t x, d, sa, sb, sr, p0, p1, dd, f, y;
    arb_t L;
    int end = p->mode == 1 ? p->klo : p->mode == 2 ? p->khi : -1;
    if (order > 1)
        flint_abort();          /* not used by acb_calc_integrate */
    acb_init(x); acb_init(d); acb_init(sa); acb_init(sb); acb_init(sr);
    acb_init(p0); acb_init(p1); acb_init(dd); acb_init(f); acb_init(y);
    arb_init(L);
    arb_sub(L, p->u1, p->u0, prec);
    /* d = the distance from the singular end, x */
    if (p->mode == 0)
        acb_mul_arb(d, v, L, prec);
    else
    {
        acb_mul(d, v, v, prec);
        acb_mul_arb(d, d, L, prec);
    }
    if (p->mode == 2)
    {
        acb_neg(x, d);
        acb_add_arb(x, x, p->u1, prec);
    }
    else
        acb_add_arb(x, d, p->u0, prec);
    /* sqrt(x - a), sqrt(b - x): sqrt(L) v at a singular end a or b */
    if (end == END_A)
    {
        arb_sqrt(acb_realref(sa), L, prec);
        arb_zero(acb_imagref(sa));
        acb_mul(sa, sa, v, prec);
    }
    else
    {
        acb_sub_arb(f, x, p->a, prec);
        acb_sqrt_analytic(sa, f, 1, prec);
    }
    if (end == END_B)
    {
        arb_sqrt(acb_realref(sb), L, prec);
        arb_zero(acb_imagref(sb));
        acb_mul(sb, sb, v, prec);
    }
    else
    {
        acb_neg(f, x);
        acb_add_arb(f, f, p->b, prec);
        acb_sqrt_analytic(sb, f, 1, prec);
    }
    acb_mul(sr, sa, sb, prec);
    acb_mul_arb(sr, sr, p->sl, prec);           /* sqrt(R) */
    arb_poly_evaluate_acb(p0, p->P0, x, prec);
    arb_poly_evaluate_acb(p1, p->P1, x, prec);
    arb_poly_evaluate_acb(dd, p->DD, x, prec);
    acb_mul(p1, p1, sr, prec);
    /* y = G, or G over the vanishing factor at the singular end */
    acb_set_arb(y, p->lr);
    if (end != END_A)
    {
        acb_sub_arb(f, x, p->a, prec);
        acb_mul(y, y, f, prec);
    }
    if (end != END_B)
    {
        acb_neg(f, x);
        acb_add_arb(f, f, p->b, prec);
        acb_mul(y, y, f, prec);
    }
    if (end == END_Z)
        f_over_zero(f, x, p0, p1, p->mode == 1 ? p->zlo : p->zhi,
                    p->mode == 2, p, prec);
    else if (p->s > 0)
        acb_add(f, p0, p1, prec);
    else
        acb_sub(f, p0, p1, prec);
    acb_mul(y, y, f, prec);
    acb_div(y, y, dd, prec);
    acb_rsqrt_analytic(out, y, order != 0, prec);
    /* the Jacobian */
    if (p->mode == 0)
        acb_mul_arb(out, out, L, prec);
    else
    {
        arb_sqrt(L, L, prec);
        arb_mul_2exp_si(L, L, 1);
        acb_mul_arb(out, out, L, prec);
    }
    acb_clear(x); acb_clear(d); acb_clear(sa); acb_clear(sb); acb_clear(sr);
    acb_clear(p0); acb_clear(p1); acb_clear(dd); acb_clear(f); acb_clear(y);
    arb_clear(L);
    return 0;
}

/* The integral of piece_fn over v in [0, 1] for the part [u0, u1] with
   the given mode, added to T; returns the status of acb_calc_integrate. */
static int part_time(arb_t T, piece_struct * p, const arb_t u0,
                     const arb_t u1, int mode, slong prec)
{
    acb_t s, lo, hi;
    mag_t tol;
    int r;
    acb_init(s); acb_init(lo); acb_init(hi);
    mag_init(tol);
    arb_set(p->u0, u0);
    arb_set(p->u1, u1);
    p->mode = mode;
    acb_zero(lo);
    acb_one(hi);
    mag_set_ui_2exp_si(tol, 1, -prec);
    r = acb_calc_integrate(s, piece_fn, p, lo, hi, prec, tol, NULL, prec);
    if (!arb_contains_zero(acb_imagref(s)))
        arb_indeterminate(acb_realref(s));
    arb_add(T, T, acb_realref(s), prec);
    acb_clear(s); acb_clear(lo); acb_clear(hi);
    mag_clear(tol);
    return r;
}

/* The time along the piece p, added to T: three parts, the outer ones
   singular at lo and hi, each end part a quarter of the piece or, at a
   zero z of F_s, half the distance from z to the nearest other real root
   of Q if that is less (so that F_-s != 0 on it).  Returns the worst
   status of acb_calc_integrate. */
static int piece_time(arb_t T, piece_struct * p, slong prec)
{
    arb_t q1, q3, w, t;
    slong k, e;
    int r, r2;
    arb_init(q1); arb_init(q3); arb_init(w); arb_init(t);
    arb_sub(w, p->hi, p->lo, prec);
    arb_mul_2exp_si(w, w, -2);
    for (e = 0; e < 2; e++)
    {
        slong iz = e ? p->zhi : p->zlo;
        arb_struct * q = e ? q3 : q1;
        arb_set(q, w);
        if ((e ? p->khi : p->klo) != END_Z)
            continue;
        for (k = 0; k < p->nq; k++)
            if (k != iz && acb_is_real(p->qr + k))
            {
                arb_sub(t, acb_realref(p->qr + k), acb_realref(p->qr + iz),
                        prec);
                arb_abs(t, t);
                arb_mul_2exp_si(t, t, -1);
                if (arb_lt(t, q))
                    arb_set(q, t);
            }
        /* an exact split point: the lower bound of the ball */
        arb_get_lbound_arf(arb_midref(t), q, prec);
        mag_zero(arb_radref(t));
        arb_set(q, t);
    }
    arb_add(q1, p->lo, q1, prec);
    arb_sub(q3, p->hi, q3, prec);
    r = part_time(T, p, p->lo, q1, 1, prec);
    r2 = part_time(T, p, q1, q3, 0, prec);
    r = r != ARB_CALC_SUCCESS ? r : r2;
    r2 = part_time(T, p, q3, p->hi, 2, prec);
    r = r != ARB_CALC_SUCCESS ? r : r2;
    arb_clear(q1); arb_clear(q3); arb_clear(w); arb_clear(t);
    return r;
}

/* Sets the ends of the piece p on its half, which it enters at (kind,
   from) and leaves at the zero zf when ahead, else at the half's end (b
   on the half +, a on the half -). */
static void set_ends(piece_struct * p, int kind, slong from, int ahead,
                     slong zf)
{
    int up = p->s > 0;
    int * kin = up ? &p->klo : &p->khi, * kout = up ? &p->khi : &p->klo;
    slong * zin = up ? &p->zlo : &p->zhi, * zout = up ? &p->zhi : &p->zlo;
    arb_ptr xin = up ? p->lo : p->hi, xout = up ? p->hi : p->lo;
    *kin = kind;
    *zin = from;
    arb_set(xin, kind == END_Z ? acb_realref(p->qr + from)
                               : up ? p->a : p->b);
    *kout = ahead ? END_Z : up ? END_B : END_A;
    *zout = zf;
    arb_set(xout, ahead ? acb_realref(p->qr + zf) : up ? p->b : p->a);
}

/* The loop coordinate of (s, x): x - a on the half +, (b - a) + (b - x)
   on the half -. */
static void loop_at(arb_t L, int s, const arb_t x, const arb_t a,
                    const arb_t b, slong prec)
{
    if (s > 0)
        arb_sub(L, x, a, prec);
    else
    {
        arb_sub(L, b, a, prec);
        arb_add(L, L, b, prec);
        arb_sub(L, L, x, prec);
    }
}

int orb_cert_curve_period_back(orb_cert_stmt_struct * st,
                               const orb_cert_t c, const fmpq_poly_t P0,
                               const fmpq_poly_t P1, const fmpq_poly_t DD,
                               const fmpq_poly_t Q, const fmpq_poly_t R,
                               const arb_t a, const arb_t b, slong prec)
{
    fmpz_poly_t z, dz, g;
    acb_ptr qr;
    arb_poly_t p0, p1, dd;
    arb_ptr Lz;
    int * half;
    slong nq, i, k, zb = -1, zf = -1, np = 0;
    arb_t Lq, w2, v, e, lcq, T, qb;
    piece_struct pc[3];
    const char * why = NULL;
    fmpq_t x;
    int s2 = c->curve_s2, r = ARB_CALC_SUCCESS;

    fmpz_poly_init(z); fmpz_poly_init(dz); fmpz_poly_init(g);
    arb_init(Lq); arb_init(w2); arb_init(v); arb_init(e);
    arb_init(lcq); arb_init(T); arb_init(qb);
    arb_poly_init(p0); arb_poly_init(p1); arb_poly_init(dd);
    fmpq_init(x);
    fmpq_poly_get_numerator(z, Q);
    fmpz_poly_derivative(dz, z);
    fmpz_poly_gcd(g, z, dz);
    nq = fmpz_poly_degree(z);
    qr = _acb_vec_init(nq > 0 ? nq : 1);
    Lz = _arb_vec_init(nq > 0 ? nq : 1);
    half = flint_calloc(nq > 0 ? nq : 1, sizeof(int));
    arb_poly_set_fmpq_poly(p0, P0, prec);
    arb_poly_set_fmpq_poly(p1, P1, prec);
    arb_poly_set_fmpq_poly(dd, DD, prec);
    if (nq > 0)
    {
        fmpq_poly_get_coeff_fmpq(x, Q, nq);
        arb_set_fmpq(lcq, x, prec);
    }
    if (nq <= 0 || fmpz_poly_degree(g) > 0)
        why = "Q = P0^2 - gamma2^2 P1^2 has a repeated root";
    else
        arb_fmpz_poly_complex_roots(qr, z, 0, prec);
    /* the loop: [0, b - a) the half +, [b - a, 2 (b - a)) the half - */
    arb_sub(w2, b, a, prec);
    arb_mul_2exp_si(w2, w2, 1);
    arb_set_fmpq(qb, c->curve_q, prec);
    loop_at(Lq, s2, qb, a, b, prec);
    for (k = 0; k < nq && why == NULL; k++)
    {
        const arb_struct * zr = acb_realref(qr + k);
        if (!acb_is_real(qr + k) || arb_lt(zr, a) || arb_gt(zr, b))
            continue;
        if (!arb_gt(zr, a) || !arb_lt(zr, b))
        {
            why = "a root of Q = P0^2 - gamma2^2 P1^2 is not told apart"
                  " from the roots of gamma2^2";
            break;
        }
        arb_poly_evaluate(v, p0, zr, prec);
        arb_poly_evaluate(e, p1, zr, prec);
        arb_mul(v, v, e, prec);
        if (arb_contains_zero(v))
        {
            why = "at a root of Q the half where gamma1dot^2 vanishes is"
                  " not decided (P0 P1 contains 0)";
            break;
        }
        half[k] = arb_is_negative(v) ? 1 : -1;
        loop_at(Lz + k, half[k], zr, a, b, prec);
        /* forward distance from q, in (0, 2 (b - a)) */
        arb_sub(Lz + k, Lz + k, Lq, prec);
        if (arb_is_negative(Lz + k))
            arb_add(Lz + k, Lz + k, w2, prec);
        else if (!arb_is_positive(Lz + k))
            why = "a zero of gamma1dot^2 is not told apart from statement"
                  " 4's gamma1";
    }
    /* the nearest zero ahead (least distance) and behind (greatest) */
    for (k = 0; k < nq && why == NULL; k++)
    {
        if (half[k] == 0)
            continue;
        if (zf < 0 || arb_lt(Lz + k, Lz + zf))
            zf = k;
        else if (arb_overlaps(Lz + k, Lz + zf))
            why = "two zeros of gamma1dot^2 are not told apart";
        if (zb < 0 || arb_gt(Lz + k, Lz + zb))
            zb = k;
        else if (arb_overlaps(Lz + k, Lz + zb))
            why = "two zeros of gamma1dot^2 are not told apart";
    }
    if (why == NULL && (zf < 0 || zf == zb))
        why = "fewer than two zeros of gamma1dot^2 lie on the orbit";
    if (why == NULL)
    {
        /* the arc from z_b forward to z_f, one piece per half passed */
        int s = half[zb], kind = END_Z;
        slong from = zb;
        for (np = 0; np < 3; np++)
        {
            piece_struct * p = pc + np;
            int ahead = s == half[zf] && (np > 0 || (s > 0
                ? arb_gt(acb_realref(qr + zf), acb_realref(qr + zb))
                : arb_lt(acb_realref(qr + zf), acb_realref(qr + zb))));
            arb_init(p->lo); arb_init(p->hi); arb_init(p->u0);
            arb_init(p->u1); arb_init(p->a); arb_init(p->b); arb_init(p->lr);
            arb_init(p->sl);
            p->s = s;
            arb_set(p->a, a);
            arb_set(p->b, b);
            fmpq_poly_get_coeff_fmpq(x, R, 2);
            fmpq_neg(x, x);
            arb_set_fmpq(p->lr, x, prec);
            arb_sqrt(p->sl, p->lr, prec);
            p->P0 = p0; p->P1 = p1; p->DD = dd;
            p->qr = qr; p->nq = nq; p->lcq = lcq;
            set_ends(p, kind, from, ahead, zf);
            if (ahead)
            {
                np++;
                break;
            }
            kind = s > 0 ? END_B : END_A;
            s = -s;
        }
        if (np > 3 || !(pc[np - 1].klo == END_Z || pc[np - 1].khi == END_Z))
            why = "internal: the arc between the zeros was not closed";
    }
    arb_zero(T);
    for (i = 0; i < np && why == NULL && r == ARB_CALC_SUCCESS; i++)
        r = piece_time(T, pc + i, prec);
    arb_mul_2exp_si(T, T, 1);
    if (why != NULL)
    {
        st->status = ORB_CERT_NOTPROVEN;
        snprintf(st->reason, sizeof(st->reason), "not proven:"
                 " gamma1dot^2 depends on the sign of gamma2 (the odd part"
                 " of 2D(U + h) does not vanish at the point), the motion"
                 " turns back, and %s", why);
    }
    else
    {
        orb_cert_add_ball(st, "the zero of gamma1dot^2 behind statement"
                          " 4's state (gamma1)", acb_realref(qr + zb), NULL);
        orb_cert_add_ball(st, "the zero of gamma1dot^2 ahead of it"
                          " (gamma1)", acb_realref(qr + zf), NULL);
        if (orb_cert_period_verdict(st, T, r, c, prec))
            snprintf(st->reason, sizeof(st->reason), "proven: on the orbit"
                     " gamma1dot^2 = G+- = gamma2^2 (P0 +- gamma2 P1)/DD, G+"
                     " on gamma2 > 0 and G- on gamma2 < 0 (exact; 2D(U + h)"
                     " is odd in gamma2); the simple real roots of Q = P0^2 -"
                     " gamma2^2 P1^2 between the roots a, b of gamma2^2 are"
                     " the zeros of G+ (P0 P1 < 0) or G- (P0 P1 > 0) (exact"
                     " square-free, Arb); the motion turns back at the nearest"
                     " of them behind and ahead of statement 4's state along"
                     " the orbit, passing gamma2 = 0 where the arc does (%ld"
                     " pieces); T = twice the time along that arc, each piece"
                     " (pi/2) int_{-1}^{1} du/sqrt(H) with the zeros at its"
                     " ends divided out, Arb's rigorous Gauss-Legendre at"
                     " %ld bits: the period of gamma1(t), to %ld bits",
                     (long) np, (long) prec,
                     (long) arb_rel_accuracy_bits(T));
    }
    for (i = 0; i < np; i++)
    {
        arb_clear(pc[i].lo); arb_clear(pc[i].hi); arb_clear(pc[i].u0);
        arb_clear(pc[i].u1); arb_clear(pc[i].a); arb_clear(pc[i].b);
        arb_clear(pc[i].lr); arb_clear(pc[i].sl);
    }
    fmpz_poly_clear(z); fmpz_poly_clear(dz); fmpz_poly_clear(g);
    arb_clear(Lq); arb_clear(w2); arb_clear(v); arb_clear(e);
    arb_clear(lcq); arb_clear(T); arb_clear(qb);
    arb_poly_clear(p0); arb_poly_clear(p1); arb_poly_clear(dd);
    fmpq_clear(x);
    _acb_vec_clear(qr, nq > 0 ? nq : 1);
    _arb_vec_clear(Lz, nq > 0 ? nq : 1);
    flint_free(half);
    return st->status == ORB_CERT_PROVEN;
}
