/*
    derive.h: from the orbital equation (5) and an ansatz to the polynomial
    coefficient system in the unknown parameters.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef DERIVE_H
#define DERIVE_H

#include "orbital.h"
#include "polysys.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A condition that must not vanish identically on the orbit: a polynomial
   in gamma1, gamma2 and the unknowns (the variables of full_ctx). */
typedef struct
{
    char * name;
    fmpq_mpoly_t poly;
}
orb_orbit_cond_struct;

/* The derivation for the ansatz gamma3 = c.

   On the orbit (gamma3 = c, gamma3' = gamma3'' = 0) equation (5) reads
       Pn/Pd + sigma sqrt(R) F = 0,   R = lambda1^3 / (D^2 W),
   with W = 2 D (U + h) a polynomial and sigma = sign(gamma2 gamma1dot).
   Generic split: sqrt(R) is not a rational function on the orbit unless
   lambda1 W is a perfect square there; when it is not, Pn = 0 and F = 0
   separately (a rational expression equal to sigma F sqrt(R) forces
   F = 0 when sqrt(R) is irrational).  Reducing gamma2^2 = 1 - gamma1^2 -
   c^2 gives Pn = P0 + gamma2 P1, F = F0 + gamma2 F1 with P0, P1, F0, F1
   polynomials in gamma1; since gamma2 is not a rational function of
   gamma1 on the circle, each of the four vanishes identically, i.e. every
   coefficient of every power of gamma1 vanishes.  Those coefficients are
   the equations of sys.

   The circulating case.  On a motion that goes round the whole circle,
   gamma2 gamma1dot keeps its sign, so sigma is constant; then the split is
   not forced where lambda1 W is the square of a polynomial
   S = r0 + r1 g1 + r2 g1^2 + r3 g1^3 + gamma2 (t0 + t1 g1 + t2 g1^2) on
   the circle (degree 3 suffices: lambda1 W has degree 6), and (5) becomes
   the single identity  Pn D W + Pd lambda1 S F = 0  (the sign of S absorbs
   sigma).  circ holds, in the unknowns plus r0..r3, t0..t2, the
   coefficients of that identity and of S^2 - lambda1 W, reduced on the
   circle.  Lagrange's regular precession lies here and not in sys. */
typedef struct
{
    orb_polysys_t sys;          /* the equations in the unknowns */
    slong neq_from[4];          /* how many came from P0, P1, F0, F1 */
    orb_polysys_t circ;         /* the circulating case, see below */
    fmpq_mpoly_ctx_t full_ctx;  /* unknowns, then gamma1, gamma2 */
    fmpq_mpoly_t P, Pd, F;      /* Pn, Pd and F (numerator) */
    fmpq_mpoly_t D, W, lambda1, lambda1W;  /* W = 2D(U + h) */
    slong norbit;
    orb_orbit_cond_struct * orbit;  /* factors cleared: nonzero on orbit */
    int c_known;                /* c has a value (then in c_value) */
    fmpq_t c_value;
    double build_ms, split_ms;  /* time to build (5) and substitute;
                                   time to clear, reduce and split */
}
orb_derived_struct;
typedef orb_derived_struct orb_derived_t[1];

#define ORB_DERIVE_CIRCULATING 1   /* also fill d->circ */

/* Derives the coefficient system of gamma3 = c for the model m (c and
   every parameter without a value are unknowns); with flags containing
   ORB_DERIVE_CIRCULATING also the circulating system (costly when many
   parameters are symbolic), else d->circ has no equations.  Returns 0, or
   1 with err set (for example c^2 = 1 given, or a zero moment of
   inertia). */
int orb_derive_circle(orb_derived_t d, const orb_model_t m, int flags,
                      orb_err_t err);
void orb_derived_clear(orb_derived_t d);

/* Reduces p (in full_ctx, variables: unknowns..., gamma1, gamma2) modulo
   gamma2^2 = 1 - gamma1^2 - c^2 (c a variable of index cvar, or the value
   cval when cvar < 0): sets p0, p1 with p = p0 + gamma2 p1, both free of
   gamma2. */
void orb_reduce_circle(fmpq_mpoly_t p0, fmpq_mpoly_t p1,
                       const fmpq_mpoly_t p, slong cvar, const fmpq_t cval,
                       const fmpq_mpoly_ctx_t full_ctx);

/* Appends to S the coefficient of gamma1^k in p, for every k of the given
   parity (0 even, 1 odd, -1 all), each made monic, with the origin
   "prefix, gamma1^k".  p is in fctx: the unknowns of S, then gamma1, then
   gamma2, which must not occur.  Returns the number of equations added. */
slong orb_polysys_add_coeffs(orb_polysys_t S, const fmpq_mpoly_t p,
                             const fmpq_mpoly_ctx_t fctx, int parity,
                             const char * prefix);

/* Parses an ansatz text; at present only "gamma3 = c" or "gamma3 = VALUE"
   (a constant).  Sets m's c to VALUE in the second form.  Returns 0, or 1
   with err set naming the column. */
int orb_ansatz_parse(orb_model_t m, const char * text, orb_err_t err);

#ifdef __cplusplus
}
#endif

#endif
