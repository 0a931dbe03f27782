/*
    emit.h: standalone C code for the closed-form time solution of a
    certified motion (timesol.h, doc/emit.md).  orbital emit writes one C99
    file that evaluates the state (gamma1, gamma2, gamma3, p, q, r) at a
    time t, in double (libm only, a few ulps) or in MPFR (the certificate's
    precision), with Jacobi kernels of its own and argument reduction
    modulo 4K in double-double.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef EMIT_H
#define EMIT_H

#include <stdio.h>
#include "timesol.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ORB_EMIT_DOUBLE 0
#define ORB_EMIT_MPFR   1

/* Where a time solution came from, for the header of the emitted file
   (every string malloc'ed, freed by orb_emit_info_clear; NULL when
   absent). */
typedef struct
{
    char * path;            /* the certificate file */
    char * branch, * hash, * fix, * ansatz, * model, * set;
    slong digits;           /* digits of the certificate */
    slong prec;             /* its precision in bits */
    int oneway;             /* a motion one way round the orbit (of the
                               circulating system): its sigma3 = sign(gamma2
                               gamma3 gamma1dot), +-1; else 0 */
}
orb_emit_info_struct;
typedef orb_emit_info_struct orb_emit_info_t[1];

void orb_emit_info_init(orb_emit_info_t info);
void orb_emit_info_clear(orb_emit_info_t info);

/* Sets ts and info from the certificate file path: re-derives the point
   from the certificate's inputs (as orbital recheck does), requires the
   system hash and statements 4 and 5 to be proven, and calls
   orb_timesol_set_cert at the bits the emitter of kind (ORB_EMIT_DOUBLE
   or ORB_EMIT_MPFR) needs.
   Returns 0 (ts and info set), 1 when the certificate is refused (a
   statement not proven, a motion of no handled form, a differing hash) or
   2 on bad input (file missing or malformed); the reason is printed to
   stderr, prefixed "orbital: emit: PATH". */
int orb_emit_load(orb_timesol_t ts, orb_emit_info_t info, const char * path,
                  int kind);

/* Writes the double-precision file for ts to fp: solution_state(t, y),
   its constants in double-double and its Jacobi kernel tables.  Returns
   0, or 1 with the reason in why (len bytes) when the constants of ts are
   not known to about 2^-110 (rebuild ts at more bits). */
int orb_emit_double(FILE * fp, const orb_timesol_t ts,
                    const orb_emit_info_t info, char * why, size_t len);

/* Writes the MPFR file for ts to fp: solution_state_mpfr(y, t) at
   info->prec bits, accurate to info->digits digits, constants as decimal
   strings.  Returns 0, or 1 with the reason in why when the constants of
   ts are not known to enough bits. */
int orb_emit_mpfr(FILE * fp, const orb_timesol_t ts,
                  const orb_emit_info_t info, char * why, size_t len);

/* Writes the file of kind ORB_EMIT_DOUBLE or ORB_EMIT_MPFR to path whole
   or not at all (temporary file, then rename).  Returns 0, or 1 after
   printing why. */
int orb_emit_write(const char * path, int kind, const orb_timesol_t ts,
                   const orb_emit_info_t info);

/* The emit job: orbital emit CERT.json -o FILE [--precision double|mpfr].
   Exit 0 written, 1 refused, 2 bad input. */
int orb_cmd_emit(int argc, char ** argv);

/* ------------------------------------------------------------------ */
/* Shared by the emitters (emit.c).                                     */

/* Jacobi sn, cn, dn(u|m) in Arb through theta functions with nome q =
   exp(-pi K'/K), independent of timesol's evaluator (for m exactly 0:
   sin, cos, 1, with q = 0 and tau indeterminate). */
typedef struct
{
    arb_t m, K, Kp, kp;     /* m, K(m), K(1 - m), sqrt(1 - m) */
    acb_t tau;              /* i K'/K */
    acb_t t2, t3, t4;       /* theta2, theta3, theta4 at 0 */
    slong prec;
}
orb_emit_jac_struct;
typedef orb_emit_jac_struct orb_emit_jac_t[1];

void orb_emit_jac_init(orb_emit_jac_t J, const arb_t m, slong prec);
void orb_emit_jac_clear(orb_emit_jac_t J);
/* Sets s, c, d to balls containing sn, cn, dn(u|m). */
void orb_emit_jac_eval(arb_t s, arb_t c, arb_t d, const arb_t u,
                       const orb_emit_jac_t J, slong prec);

/* The constants of the state after the Jacobi functions, as balls:
   gamma1 = g0 + E (Z - Z0)/den, den = D0 + b1 (Z - Z0) (Z0 = 0 for sn^2,
   1 for cn), gamma3 = c + c1 g1, and psidot = N/D with N = n0 + g1 (n1 +
   n11 g1 + n12 g2) + n2 g2 + (nw + nw1 g1) v/gamma2, D = d0 + d1 g1 +
   d11 g1^2 (gamma3 and gamma2^2 = 1 - gamma1^2 - gamma3^2 substituted;
   exact rationals from ts->sys; c1 = nw1 = d1 = 0 on the circle).  On
   gamma3^2 = P = p0 + p1 g1 (ts->square): v/gamma2 is replaced by W =
   v/(gamma2 gamma3) = rho W-monomial id (rho = ts->rho4), since C g3
   v/gamma2 = C P W, so nw = -C p0, nw1 = (A/2 - C) p1; c = 0, c1 = p1/2
   (p = psidot g1 - c1 W), gamma3 = kap3 J4 id, gamma2^2 = 1 - g1^2 - P and
   D with C P substituted; l.gamma must be free of gamma3
   (orb_emit_sq_check). */
typedef struct
{
    arb_t g0, E, D0, b1, kap, rho, c, c1, kap3;
    arb_t n0, n1, n2, n11, n12, nw, nw1, d0, d1, d11;
}
orb_emit_consts_struct;
typedef orb_emit_consts_struct orb_emit_consts_t[1];

void orb_emit_consts_init(orb_emit_consts_t k);
void orb_emit_consts_clear(orb_emit_consts_t k);
void orb_emit_consts_set(orb_emit_consts_t k, const orb_timesol_t ts,
                         slong prec);
/* Returns 0 if the emitters handle ts, or 1 with the reason in why: on
   gamma3^2 = P, l.gamma = k.gamma + gamma.L gamma must not involve
   gamma3 (k3 = 0, L_i3 = L_3i = 0). */
int orb_emit_sq_check(const orb_timesol_t ts, char * why, size_t len);

/* Writes the header comment of an emitted file: its origin (info), the
   closed form, the parameter values, the time origin and the accuracy
   claimed (accuracy: one line of text). */
void orb_emit_header(FILE * fp, const orb_timesol_t ts,
                     const orb_emit_info_t info, const char * kind,
                     const char * accuracy);

/* The fixed text of the emitted files (emit_text.c): the double kernel
   (with "@HORNER@" where the unrolled polynomial goes), and the
   SOLUTION_MAIN programs, printf formats taking the state's period in
   units of T (a long). */
extern const char * const orb_emit_double_kernel;
extern const char * const orb_emit_double_main;
extern const char * const orb_emit_mpfr_main;

/* Returns the bits to which x is known relative to |x| (a large value
   for an exact or zero ball). */
slong orb_emit_rel_bits(const arb_t x);

#ifdef __cplusplus
}
#endif

#endif
