/*
    direct.h: the second derivation of the conditions for the ansatz
    gamma3 = c, from the equations of motion (1) themselves, without (5).

    On the circle gamma3 = c the Poisson equations give, by (9),
    omega = psidot gamma + (0, 0, gamma1dot/gamma2); the cyclic integral
    gives psidot, the energy integral gamma1dot^2 = G(gamma1, gamma2).  The
    Euler equations of (1) must then hold identically along the circle for
    both signs of gamma1dot: with v = gamma1dot, each component is
    R0 + R1 v + R2 v^2, and R0 + R2 G = 0, R1 = 0.  Each is reduced with
    gamma2^2 = 1 - gamma1^2 - c^2 to p0 + gamma2 p1, and every coefficient of
    every power of gamma1 is an equation.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef DIRECT_H
#define DIRECT_H

#include "polysys.h"
#include "derive.h"
#include "solve.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Sets S (initialised by this function with the nu unknowns names[]) to
   the equations of the direct route for the model V(gamma), l(gamma) =
   (l[0], l[1], l[2]) (texts in gamma1, gamma2, gamma3 and parameter
   names), the parameters known[i] having the values values[i], and
   gamma3 = c (c among the unknowns, or among the known).  Returns 0, or 1
   with msg (of size msglen) set. */
int vfy_direct_circle(orb_polysys_t S, slong nu, const char * const * names,
                      const char * V, const char * const * l,
                      slong nknown, const char * const * known,
                      const fmpq * values, char * msg, size_t msglen);

/* vfy_direct_circle for the orbit gamma3 = g(gamma1), g the text gtext
   (a polynomial in gamma1, or a quotient of two, whose other names are
   unknowns among names[] or known): omega = psidot gamma + gamma1dot (T x gamma), T the tangent (1,
   -(gamma1 + g g')/gamma2, g'), and each Euler equation reduced modulo
   gamma2^2 = 1 - gamma1^2 - g^2.  gtext = "c" gives vfy_direct_circle. */
int vfy_direct_orbit(orb_polysys_t S, slong nu, const char * const * names,
                     const char * V, const char * const * l,
                     const char * gtext, slong nknown,
                     const char * const * known, const fmpq * values,
                     char * msg, size_t msglen);

/* vfy_direct_orbit for the orbit gamma3^2 = P(gamma1), P the text ptext:
   gamma3 stays a variable with gamma3' = P'/(2 gamma3), and each Euler
   equation is reduced modulo gamma3^2 = P and gamma2^2 = 1 - gamma1^2 -
   P into its four parts (1, gamma2, gamma3, gamma2 gamma3), every
   coefficient in gamma1 of each an equation. */
int vfy_direct_orbit_sq(orb_polysys_t S, slong nu,
                        const char * const * names, const char * V,
                        const char * const * l, const char * ptext,
                        slong nknown, const char * const * known,
                        const fmpq * values, char * msg, size_t msglen);

/* The direct route for motions that run one way only (the circulating
   case): with v = gamma1dot, each Euler equation R0 + R1 v + R2 v^2 = 0
   for one sign of v, i.e. (R0 + R2 G)^2 = R1^2 G, its numerator reduced
   modulo the orbit (gamma3 = g, or gamma3^2 = g when square), every
   coefficient in gamma1 of every part an equation.  Otherwise as
   vfy_direct_orbit. */
int vfy_direct_oneway(orb_polysys_t S, slong nu, const char * const * names,
                      const char * V, const char * const * l,
                      const char * gtext, int square, slong nknown,
                      const char * const * known, const fmpq * values,
                      char * msg, size_t msglen);

/* The direct route of the ansatz a on the model m (the values known to
   m and a put in), in the nu unknowns names[] of its system: through
   vfy_direct_orbit_sq for gamma3^2 = P, else vfy_direct_orbit, or
   vfy_direct_oneway when oneway.  Returns 0, or 1 with msg set. */
int vfy_direct_ansatz(orb_polysys_t S, slong nu, const char * const * names,
                      const orb_model_t m, const orb_ansatz_t a, int oneway,
                      char * msg, size_t msglen);

/* The direct route for a motion one way (S, as vfy_direct_ansatz with
   oneway = 1) and the velocity it reads off, in one derivation:
   EO[2i] + EO[2i + 1] v = 0 is Euler equation i + 1 of (1) on the orbit
   of the ansatz a (m and a's known values put in), times a denominator
   free of v = gamma1dot, with v^2 = G from the energy; EO (6 polynomials,
   initialised by the caller) in ctx, whose variables are the nu unknowns
   names[], gamma1, gamma2, and gamma3 for gamma3^2 = P, as in
   d->full_ctx.  So on a motion one way round the orbit gamma1dot =
   -EO[2i]/EO[2i + 1] wherever the odd part EO[2i + 1] is nonzero.
   Returns 0 (clear S), or 1 with msg set. */
int vfy_direct_velocity(orb_polysys_t S, fmpq_mpoly_struct * EO,
                        const fmpq_mpoly_ctx_t ctx, slong nu,
                        const char * const * names, const orb_model_t m,
                        const orb_ansatz_t a, char * msg, size_t msglen);

/* The circulating branch b of d against D1 (vfy_direct_oneway, in the
   unknowns of the generic system): 1 if every equation vanishes on b
   (exact), 0 if not, -1 on the circle's S = 0 branches (U + h = 0 on the
   orbit: no motion to check). */
int vfy_direct_on_circ(const orb_branch_t b, const orb_polysys_t D1,
                       const orb_derived_t d);

#ifdef __cplusplus
}
#endif

#endif
