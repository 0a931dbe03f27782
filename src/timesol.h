/*
    timesol.h: the closed-form time solution of a motion on the circle
    gamma3 = c, in Jacobi elliptic functions, with Arb balls for every
    constant (doc/time-solution.md).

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
    vfy_system_t sys;       /* the numeric system (1) at the point, exact */
    slong state_period;     /* 1 or 2: the state's period in units of T */
}
orb_timesol_struct;
typedef orb_timesol_struct orb_timesol_t[1];

void orb_timesol_init(orb_timesol_t ts);
void orb_timesol_clear(orb_timesol_t ts);

/* Sets ts from the certified point c of the derived system d of model m
   (statements 4 and 5 of c proven), computing every constant at prec bits.
   A return value of 0 guarantees the constants are balls containing the
   exact values of the formulas above; as a consistency check (evidence,
   not a proof of the identity), gamma1dot^2 - G(gamma1) and |gamma|^2 - 1
   were found to contain 0 in balls at 5 sample times.  1 means the motion
   is not of a handled form or failed that check, with the reason written
   to why (len bytes). */
int orb_timesol_set_cert(orb_timesol_t ts, const orb_cert_t c,
                         const orb_model_t m, const orb_derived_t d,
                         slong prec, char * why, size_t len);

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
