/*
    timesol.h: the closed-form time solution of a motion on the circle
    gamma3 = c, or on the curve gamma3 = c + c1 gamma1 (timesol_curve.c),
    in Jacobi elliptic functions, with Arb balls for every constant
    (doc/time-solution.md).

    From a certified point (statements 4 and 5 proven, gamma1dot^2 =
    G(gamma1) = a (x - r1)(x - r2)(x - r3)(x - r4) / L0, L0 constant):

      u = w t,  Z = sn^2(u|m)  (kind ORB_TS_SN2: four real roots), or
                Z = cn(u|m)    (kind ORB_TS_CN: two real roots, +-sqrt(1-c^2),
                                and a complex pair),
      gamma1 = (a0 + a1 Z) / (b0 + b1 Z),
      gamma2 = kap sn^e2[0] cn^e2[1] dn^e2[2] / (b0 + b1 Z),
      gamma3 = c,
      v/gamma2 = rho sn^e3[0] cn^e3[1] dn^e3[2] / (b0 + b1 Z)
                 (v = gamma1dot; analytic where gamma2 passes through 0),
      psidot = (f - l.gamma - C c v/gamma2) / D,  D = A g1^2 + B g2^2 + C c^2,
      omega = psidot gamma + (0, 0, v/gamma2)      (9).

    On the curve gamma3 = c + c1 gamma1 (a certificate of another orbit,
    ts->curve = 1; G of degree 2 to 4 over a constant, the roots of
    gamma2^2 = 1 - gamma1^2 - gamma3^2 roots of G) the same forms hold
    with general roots (a cubic: one root at infinity; a quadratic: two,
    and m = 0), gamma3 = c + c1 gamma1, and

      psidot = (f - l.gamma - (C gamma3 - A c1 gamma1) v/gamma2) / D,
      omega = psidot gamma + (-c1, 0, 1) v/gamma2,

    D = A g1^2 + B g2^2 + C g3^2; for c1 = 0 these are the circle's.

    On the orbit gamma3^2 = P = p0 + p1 gamma1 (ts->square = 1, also
    ts->curve = 1; timesol_sq.c: P affine, G of degree 2 or 3, a root at
    infinity, so that den is b0 or b0 dn^2)

      gamma3 = kap3 sn^e4[0] cn^e4[1] dn^e4[2] / (b0 + b1 Z),
      W = v/(gamma2 gamma3) = rho4 sn^e5[0] cn^e5[1] dn^e5[2] / (b0 + b1 Z),
      psidot = (f - l.gamma - C gamma3 v/gamma2 + A (p1/2) gamma1 W) / D,
      omega = psidot gamma + (-(p1/2) W, 0, v/gamma2),

    (gamma3' = dgamma3/dgamma1 = p1/(2 gamma3) in place of c1; ts->c,
    ts->c1 are 0).

    Time origin and direction: t = 0 at the lower turning point gamma1 =
    g_lo, gamma1 increasing for small t > 0, gamma2 > 0 for small t > 0
    (gamma2(0) = 0 when g_lo = -sqrt(1 - c^2)).  gamma1 has period T in t;
    the whole state has period T, or 2T when gamma2 changes sign on the
    way (every function above has period 4K in u).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef TIMESOL_H
#define TIMESOL_H

#include "certify.h"
#include "verify.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ORB_TS_SN2  1
#define ORB_TS_CN   2

typedef struct
{
    int kind;
    slong prec;             /* bits the balls were computed at */
    arb_t m, K, T, w;       /* parameter m = k^2, K(m), period of gamma1 in
                               t, and u = w t */
    arb_t a0, a1, b0, b1;   /* gamma1 = (a0 + a1 Z)/(b0 + b1 Z) */
    arb_t kap, rho;
    int e2[3], e3[3];       /* exponents of sn, cn, dn */
    arb_t g_lo, g_hi;       /* the turning points */
    int cross_lo, cross_hi; /* 1 if gamma2 passes through 0 there */
    fmpq_t c, f, h;         /* exact */
    int curve;              /* 1: from a certificate of another orbit */
    fmpq_t c1;              /* gamma3 = c + c1 gamma1 (0 on the circle) */
    int square;             /* 1: on gamma3^2 = p0 + p1 gamma1 */
    fmpq_t p0, p1;          /* exact, 0 unless square */
    arb_t kap3, rho4;       /* gamma3 = kap3 J4/den, W = rho4 J5/den */
    int e4[3], e5[3];       /* exponents of sn, cn, dn in J4, J5 */
    vfy_system_t sys;       /* the numeric system (1) at the point, exact */
    slong state_period;     /* 1 or 2: the state's period in units of T */
    int s2, s3;             /* the signs of gamma2 and (on gamma3^2 = P)
                               gamma3 for small t > 0: +1, or -1 for a
                               motion one way that has them so */
}
orb_timesol_struct;
typedef orb_timesol_struct orb_timesol_t[1];

void orb_timesol_init(orb_timesol_t ts);
void orb_timesol_clear(orb_timesol_t ts);

/* Sets ts from the certified point c of the derived system d of model m
   (statements 4 and 5 of c proven), computing every constant at prec bits
   (on an orbit other than the circle through orb_timesol_set_curve).
   A return value of 0 guarantees the constants are balls containing the
   exact values of the formulas above; as a consistency check (evidence,
   not a proof of the identity), gamma1dot^2 - G(gamma1) and |gamma|^2 - 1
   were found to contain 0 in balls at 5 sample times.  1 means the motion
   is not of a handled form or failed that check, with the reason written
   to why (len bytes). */
int orb_timesol_set_cert(orb_timesol_t ts, const orb_cert_t c,
                         const orb_model_t m, const orb_derived_t d,
                         slong prec, char * why, size_t len);

/* orb_timesol_set_cert for a certificate on an orbit gamma3 = g(gamma1)
   other than the circle (timesol_curve.c; statements 4 and 5 of c
   proven, as orb_timesol_set_cert checks), with the same guarantee; 1
   with the reason in why when the motion is not of a handled form
   (on gamma3^2 = P through orb_timesol_set_sq; g of degree > 1 or a
   quotient with a non-constant denominator at the point, gamma1dot^2
   not of degree 2 to 4 over a constant after exact cancellation, a
   multiple root, the roots of gamma2^2 not roots of gamma1dot^2). */
int orb_timesol_set_curve(orb_timesol_t ts, const orb_cert_t c,
                          const orb_model_t m, const orb_derived_t d,
                          slong prec, char * why, size_t len);

/* orb_timesol_set_curve on the orbit gamma3^2 = P (timesol_sq.c), with
   the same guarantee (the self-check with gamma3^2 - P(gamma1) in place
   of gamma3 - g(gamma1)); 1 with the reason in why when P is not affine
   at the point, G is not of degree 2 to 4 over a constant with simple
   roots, gamma2^2 or P does not divide G, they share a root, or the
   root configuration makes gamma3 = sqrt(P) no product of sn, cn, dn
   over den (a quartic G, the cn form). */
int orb_timesol_set_sq(orb_timesol_t ts, const orb_cert_t c,
                       const orb_model_t m, const orb_derived_t d,
                       slong prec, char * why, size_t len);

/* Shared by timesol.c and timesol_curve.c.  The sn^2 form from the four
   roots p[] in primed order, q[j] = 0 where p[j] stands for a root at
   infinity (r1' or r4': of a cubic one, of a quadratic both; q NULL for
   a quartic), lead the factor of G = lead prod (q_j x - p_j) (p_j = 1
   where q_j = 0), rr[0..1] the roots of gamma2^2 = -lr (x - rr[0])(x -
   rr[1]) (lr NULL: 1); returns 1, or 0 with the reason in why.  The
   constants are balls containing the exact ones. */
int orb_timesol_set_sn2(orb_timesol_t ts, arb_srcptr p, const int * q,
                        const arb_t lead, arb_srcptr rr, const arb_t lr,
                        slong prec, char * why, size_t len);
/* Sets r to the complex roots of p (of its integer numerator), sorted
   as arb_fmpz_poly_complex_roots: the real ones first, ascending, each
   ball containing one root; returns the number of real ones. */
slong orb_timesol_roots(acb_ptr r, const fmpq_poly_t p, slong prec);
/* Sets rt to the roots of num (as orb_timesol_roots; *nreal the real
   ones), rb to the two roots of r = gamma2^2 and *ia to the index of the
   real root of num just below q when the next one lies above it (-1
   otherwise): the motion through gamma1 = q; returns 1, or 0 with the
   reason in why if the roots of r are not shown real. */
int orb_timesol_motion_roots(acb_ptr rt, slong * nreal, slong * ia,
                             arb_ptr rb, const fmpq_poly_t num,
                             const fmpq_poly_t r, const fmpq_t q, slong prec,
                             char * why, size_t len);
/* Returns 1 if gamma1dot^2 = num/den (their common factor cancelled) is
   a polynomial of degree 2, 3 or 4 with simple roots (exact), else 0
   with the reason in why. */
int orb_timesol_elliptic(const fmpq_poly_t num, const fmpq_poly_t den,
                         char * why, size_t len);
/* The cn form from r[0] < r[1] real and r[2] = b1 + i a1, with lead and
   lr as orb_timesol_set_sn2 (gamma2^2 = -lr (x - r[0])(x - r[1])). */
void orb_timesol_set_cn(orb_timesol_t ts, acb_srcptr r, const arb_t lead,
                        const arb_t lr, slong prec);
/* Sets p[0..3] to the real parts of the four real roots r[0..3]
   (ascending) in the primed order of the motion after root ia (0, 1 or
   2): r1', r2', r3', r4' with the motion [r2', r3']. */
void orb_timesol_primed(arb_ptr p, acb_srcptr r, slong ia);
/* Sets ts->sys, ts->f, ts->h to the system (1) at the point of c
   (exact); returns 0, or 1 with the reason in why. */
int orb_timesol_set_system(orb_timesol_t ts, const orb_cert_t c,
                           const orb_model_t m, const orb_derived_t d,
                           char * why, size_t len);
/* Returns 1 if m is in [0, 1), T finite and the closed form passes its
   self-check at 5 times against G = Gnum/Gden (balls); else 0 with the
   reason in why.  Sets ts->state_period. */
int orb_timesol_finish(orb_timesol_t ts, const fmpq_poly_t Gnum,
                       const fmpq_poly_t Gden, slong prec, char * why,
                       size_t len);

/* Sets y[0..5] = (gamma1, gamma2, gamma3, p, q, r) at time t to balls
   containing the exact state of the closed form, at prec bits. */
void orb_timesol_state(arb_ptr y, const orb_timesol_t ts, const arb_t t,
                       slong prec);

/* Sets y[6 * len] to the Taylor coefficients in t at t of the six state
   components (y + j * len: component j, len coefficients), rigorous. */
void orb_timesol_state_jet(arb_ptr y, const orb_timesol_t ts, const arb_t t,
                           slong len, slong prec);

/* Prints the closed form of ts (the formulas and the constants to digits
   digits) to fp, for a reader. */
void orb_timesol_fprint(FILE * fp, const orb_timesol_t ts, slong digits);

#ifdef __cplusplus
}
#endif

#endif
