/*
    jacobi.h: the Jacobi elliptic functions sn, cn, dn of a real argument u
    and a real parameter m = k^2 in [0, 1), and their Taylor jets in u, as
    Arb balls, from Arb's theta functions (doc/jacobi.md).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef ORB_JACOBI_H
#define ORB_JACOBI_H

#include "orbital_libs.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Sets K to a ball containing the complete elliptic integral
   K(m) = int_0^{pi/2} dt / sqrt(1 - m sin^2 t), every m in the ball; K is
   indeterminate unless m < 1 is proven. */
void orb_jacobi_k(arb_t K, const arb_t m, slong prec);

/* Sets Kp to a ball containing K'(m) = K(1 - m), computed without forming
   1 - m; Kp is indeterminate unless m > 0 is proven. */
void orb_jacobi_kp(arb_t Kp, const arb_t m, slong prec);

/* Sets sn, cn, dn to balls containing sn(u|m), cn(u|m), dn(u|m) for every
   u and m in the input balls.  All three are indeterminate unless
   0 <= m < 1 is proven and u is finite.  For exact u and m the relative
   accuracy is about prec bits, also for |u| large (u is reduced modulo 2K
   at the extra precision this needs) and near the zeros of sn and cn
   (unless u is within about 2^(-2 prec) of a nonzero one).  Aliasing is
   allowed. */
void orb_jacobi_sncndn(arb_t sn, arb_t cn, arb_t dn, const arb_t u,
                       const arb_t m, slong prec);

/* Sets sn[0..len-1], cn[0..len-1], dn[0..len-1] to balls containing the
   Taylor coefficients in h of sn(u + h|m), cn(u + h|m), dn(u + h|m) (so
   sn[1] = cn(u) dn(u)), for every u and m in the balls; indeterminate
   under the conditions of orb_jacobi_sncndn.  The three vectors must not
   overlap each other; u and m may alias their entries. */
void orb_jacobi_jet(arb_ptr sn, arb_ptr cn, arb_ptr dn, const arb_t u,
                    const arb_t m, slong len, slong prec);

/* Given balls s0, c0, d0 containing sn(u|m), cn(u|m), dn(u|m), sets the
   first len Taylor coefficients of sn, cn, dn at u to balls containing
   them, by the recurrences of sn' = cn dn, cn' = -sn dn, dn' = -m sn cn.
   The three vectors must not overlap each other; s0, c0, d0 and m may
   alias their entries. */
void orb_jacobi_jet_ode(arb_ptr sn, arb_ptr cn, arb_ptr dn, const arb_t s0,
                        const arb_t c0, const arb_t d0, const arb_t m,
                        slong len, slong prec);

/* Internal (jacobi_theta.c).  For 0 < m < 1 and finite u, sets sn, cn,
   dn (length len) to balls containing the jets, from the theta quotients
   at the precision that the reduction of u modulo 2K needs; not narrowed
   by the bounds that orb_jacobi_jet applies. */
void _orb_jacobi_jet_theta(arb_ptr sn, arb_ptr cn, arb_ptr dn,
                           const arb_t u, const arb_t m, slong len,
                           slong prec);

/* Internal.  Returns 1 if |u| < 2^-(prec/2 + 10) is certain, where
   sn(u) = u +- |u|^3 has relative accuracy prec + 20 bits. */
int _orb_jacobi_tiny(const arb_t u, slong prec);

#ifdef __cplusplus
}
#endif

#endif
