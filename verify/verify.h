/*
    verify.h: the independent checks.  The equations of motion (1) of a
    gyrostat under potential and gyroscopic forces, integrated numerically
    in double and in multiprecision (MPFR), with their first integrals.

    The general system.  With l(gamma) = k + L gamma (any 3x3 L) and a
    polynomial potential V(gamma), (1) is the Euler-Poincare equation of
    the Lagrangian  1/2 omega.I omega + l(gamma).omega - V(gamma):

        I omega' = (I omega + l) x omega - L (gamma x omega)
                   + (L^T omega) x gamma + gamma x grad V,
        gamma'   = gamma x omega.

    For the paper's model, L = -K/2 (K symmetric), and this is (1) as
    printed with Kbar = (tr K)/2 - K.  Integrals: energy
    1/2 omega.I omega + V = h, |gamma|^2 = 1, cyclic (I omega + l).gamma = f.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef VERIFY_H
#define VERIFY_H

#include <stdio.h>
#include "orbital_libs.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A numeric instance of (1), all data exact rationals.  The potential is
   V = sum_i Vcoef[i] gamma1^Vexp[i][0] gamma2^Vexp[i][1] gamma3^Vexp[i][2]. */
typedef struct
{
    fmpq I[3];          /* A, B, C */
    fmpq k[3];          /* l = k + L gamma */
    fmpq L[3][3];
    slong nterms;
    fmpq * Vcoef;
    ulong (* Vexp)[3];
}
vfy_system_struct;
typedef vfy_system_struct vfy_system_t[1];

/* Initialises sys to I = (1,1,1), l = 0, V = 0. */
void vfy_system_init(vfy_system_t sys);
/* Frees the memory of sys, which must be initialised again before use. */
void vfy_system_clear(vfy_system_t sys);
/* Appends the term c gamma1^e1 gamma2^e2 gamma3^e3 to V. */
void vfy_system_add_term(vfy_system_t sys, const fmpq_t c,
                         ulong e1, ulong e2, ulong e3);
/* Sets sys to the paper's model (10): I = diag(A,B,C), l = k - K gamma/2,
   V = s.gamma + gamma.J gamma/2; K and J given as symmetric 3x3 (the
   previous contents of sys are discarded). */
void vfy_system_set_paper(vfy_system_t sys, const fmpq * ABC,
                          const fmpq * s, const fmpq * k,
                          const fmpq * K /* 9, row major */,
                          const fmpq * J /* 9, row major */);

/* Sets ABC, s, k (3 entries each), K, J (9 each, row major) to a random
   paper model: A, B, C in [1, 2], every other entry in [-1, 1], K and J
   symmetric, all multiples of 2^-20 (so exact in double). */
void vfy_paper_randtest(fmpq * ABC, fmpq * s, fmpq * k, fmpq * K,
                        fmpq * J, flint_rand_t state);
/* Sets sys to a random general system: A, B, C in [1, 2], the entries of
   k and of L (not symmetric) in [-1, 1], and V a sum of nterms monomials
   of degree <= deg with coefficients in [-1, 1]; all multiples of 2^-20. */
void vfy_system_randtest(vfy_system_t sys, flint_rand_t state, slong nterms,
                         ulong deg);
/* Prints the data of sys to f, one line each for I, k, L, V. */
void vfy_system_fprint(FILE * f, const vfy_system_t sys);

/* State vector y = (gamma1, gamma2, gamma3, p, q, r). */

/* Sets y to a random state: gamma a unit vector (to rounding), omega in
   [-1, 1]^3. */
void vfy_state_randtest(double y[6], flint_rand_t state);
/* Prints y to f on one line, 17 significant digits. */
void vfy_state_fprint(FILE * f, const double y[6]);

/* Sets dy to the right-hand side of (1), general form above, in double. */
void vfy_rhs_d(double dy[6], const vfy_system_t sys, const double y[6]);
/* Sets dy to the right-hand side of (1) exactly as printed (with Kbar),
   for the paper's model data (K, J symmetric, row major); a second route
   to the same vector field, agreeing with vfy_rhs_d to rounding. */
void vfy_rhs_paper_d(double dy[6], const fmpq * ABC, const fmpq * s,
                     const fmpq * k, const fmpq * K, const fmpq * J,
                     const double y[6]);
/* Sets ddy to the second time derivative of the state along (1). */
void vfy_rhs2_d(double ddy[6], const vfy_system_t sys, const double y[6]);
/* Sets out = (energy h, |gamma|^2, cyclic f) at the state y. */
void vfy_integrals_d(double out[3], const vfy_system_t sys,
                     const double y[6]);

/* Multiprecision versions: same meaning, computed with a few guard bits
   above the largest precision of the outputs and rounded to nearest. */
/* Sets dy (6 mpfr_t) to the right-hand side of (1) at y (6 mpfr_t). */
void vfy_rhs_mpfr(mpfr_t * dy, const vfy_system_t sys, const mpfr_t * y);
/* Sets dy (6 balls) to balls containing the right-hand side of (1) at
   every state in the balls y (the same formula as vfy_rhs_d). */
void vfy_rhs_arb(arb_ptr dy, const vfy_system_t sys, arb_srcptr y,
                 slong prec);
/* Sets ddy (6 mpfr_t) to the second time derivative along (1) at y. */
void vfy_rhs2_mpfr(mpfr_t * ddy, const vfy_system_t sys, const mpfr_t * y);
/* Sets out (3 mpfr_t) to (energy h, |gamma|^2, cyclic f) at y. */
void vfy_integrals_mpfr(mpfr_t * out, const vfy_system_t sys,
                        const mpfr_t * y);

/* Statistics of one integration. */
typedef struct
{
    slong steps;
    slong rejected;
    double max_energy_drift;    /* max |h(t) - h(0)| / max(1, |h(0)|) */
    double max_sphere_drift;    /* max ||gamma(t)|^2 - |gamma(0)|^2|,
                                   = max ||gamma|^2 - 1| for unit gamma */
    double max_cyclic_drift;    /* max |f(t) - f(0)| / max(1, |f(0)|) */
}
vfy_stats_struct;
typedef vfy_stats_struct vfy_stats_t[1];

/* Integrates (1) in double from y0 at t = 0 and writes the state at the
   nondecreasing times ts[0..n-1] >= 0 to ys[6*i ... 6*i+5].  Adaptive,
   high-order Taylor series method with local error per unit time below
   tol relative to the state's size (the max norm of y, or 1 if y = 0);
   tol <= 0 means DBL_EPSILON; 1e-15 gives results at the rounding level.
   The integration steps exactly onto every ts[i] (ts[i] = 0 gives y0).
   The integrals' drifts in stats are measured after every step.
   Returns 0 on success; nonzero, with NaN in every ys not reached, if the
   state or a Taylor coefficient became non-finite, if the step size that
   the error control asks for fell below 2^-40 (1 + |t|), or if ts is
   decreasing or NaN.  Prints nothing: the caller reports. */
int vfy_ode_d(double * ys, const vfy_system_t sys, const double y0[6],
              const double * ts, slong n, double tol, vfy_stats_t stats);
/* As vfy_ode_d, in MPFR: y0 and ys are arrays of 6 and 6*n initialised
   mpfr_t of any precisions (each ys rounded to its own); local tolerance
   2^-prec per unit time, order ~ prec log(2) / 2, working precision prec
   + 32 bits, time kept exactly.  Returns 0 on success; as vfy_ode_d on
   failure (NaN in the ys not reached). */
int vfy_ode_mpfr(mpfr_t * ys, const vfy_system_t sys, const mpfr_t * y0,
                 const double * ts, slong n, mpfr_prec_t prec,
                 vfy_stats_t stats);

/* ------------------------------------------------------------------ */
/* Motions on the circle gamma3 = c, from the integrals alone.          */

/* Sets y to the state on the circle gamma3 = c at gamma1 = g1, with the
   sign s2 (+1 or -1) of gamma2 and the sign sv of gamma1dot, that has
   cyclic constant f and energy h: omega = psidot gamma + (0, 0,
   gamma1dot/gamma2) (the Poisson equations on the circle), psidot from
   f, gamma1dot^2 from h (solved numerically from the energy, a quadratic
   in gamma1dot).  Returns 0, or 1 if gamma1dot^2 <= 0 there (no real
   motion through that point) or the point is off the circle. */
int vfy_circle_state(double y[6], const vfy_system_t sys, double c,
                     double g1, int s2, int sv, double f, double h);
/* Looks for a real motion on the circle gamma3 = c with constants f, h
   (gamma1 scanned over the circle for the largest gamma1dot^2), integrates
   (1) from it over [0, tmax] and sets *drift to max |gamma3(t) - c| over
   400 sample times and *g1 to the starting gamma1.  Returns 0, or 1 if no
   point of the circle has gamma1dot^2 > 0, 2 if the integrator failed. */
int vfy_circle_drift(double * drift, double * g1, const vfy_system_t sys,
                     double c, double f, double h, double tmax);

#ifdef __cplusplus
}
#endif

#endif
