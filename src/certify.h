/*
    certify.h: certified parameter sets of a branch of the gamma3 = c
    system, in arbitrary precision, with a certificate (doc/certificate.md)
    that orbital recheck verifies by a second path.

    Six statements are decided at an exact rational point of the branch:
      1 the relations solve the coefficient system (exact, FLINT);
      2 every equation vanishes at the point (exact, and Arb balls);
      3 every nonzero condition is nonzero there (exact, and Arb balls);
      4 a real motion exists on the circle (rigorous root isolation);
      5 the elliptic modulus and the period of that motion (balls);
      6 the Euler equations of (1) along the orbit (residual balls).
    Each ends proven, disproven or not proven, with a reason.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef CERTIFY_H
#define CERTIFY_H

#include "derive.h"
#include "solve.h"
#include <arb.h>
#include <acb.h>
#include <flint/fmpq_poly.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ORB_CERT_PROVEN     0
#define ORB_CERT_DISPROVEN  1
#define ORB_CERT_NOTPROVEN  2
#define ORB_CERT_NSTMT      6
#define ORB_CERT_SCHEMA     1

extern const char * const orb_cert_status_names[3];
extern const char * const orb_cert_titles[ORB_CERT_NSTMT];

/* A named ball, with the exact rational value when one is known. */
typedef struct
{
    char * name;
    arb_t ball;
    char * exact;           /* "p/q", or NULL */
}
orb_cert_ball_struct;

typedef struct
{
    int status;
    char reason[512];
    slong nballs, alloc;
    orb_cert_ball_struct * balls;
}
orb_cert_stmt_struct;

/* The inputs as given (strings; NULL when absent). */
typedef struct
{
    const char * branch, * fix, * ansatz, * model, * set, * force,
               * perturb;
    slong digits;
    slong prec;             /* 0: the default from digits */
}
orb_cert_input_struct;

typedef struct
{
    orb_cert_input_struct in;
    slong prec;             /* working precision in bits */
    char hash[32];          /* of the derived system, "fnv1a64:..." */
    slong neqs, nvars;
    char ** names;          /* the unknowns */
    fmpq * point;           /* their exact values */
    int point_ok;           /* 0: dependents undefined (a den vanishes) */
    char point_why[256];    /* why, when point_ok = 0 */
    orb_cert_stmt_struct st[ORB_CERT_NSTMT];
    double ms;
    /* found by statement 4, used by 5 and 6 */
    int motion;             /* 1 if a motion interval was proven */
    fmpq_t cval;            /* c at the point */
    fmpq_poly_t Gnum, Gden; /* gamma1dot^2 = Gnum/Gden (in gamma1) */
    slong nroots, nreal, ia;/* roots of Gnum; motion between real roots
                               ia and ia + 1 */
    acb_ptr roots;
}
orb_cert_struct;
typedef orb_cert_struct orb_cert_t[1];

void orb_cert_init(orb_cert_t c);
void orb_cert_clear(orb_cert_t c);

/* Appends a ball (copied) named name, with exact value ex (may be NULL)
   to statement st. */
void orb_cert_add_ball(orb_cert_stmt_struct * st, const char * name,
                       const arb_t x, const fmpq_t ex);

/* Returns the default working precision for digits decimal digits. */
slong orb_cert_prec(slong digits);

/* FNV-1a (64 bit) of the equations of S printed in order, as 16 hex
   digits written to out (17 bytes); the same system text gives the same
   hash on every platform. */
void orb_cert_system_hash(char * out, const orb_polysys_t S);

/* Sets c->point from the free values vals (given for the free unknowns)
   through the relations of b, then applies in->force (NAME=VALUE, a
   dependent set by hand) and in->perturb (NAME=EPS added to a free
   unknown, dependents kept).  A return value of 0 guarantees c->point is
   set (c->point_ok = 0 if a denominator vanished: then statement 3 is
   disproven with the reason); 1 means bad input, printed with job. */
int orb_cert_point(orb_cert_t c, const orb_branch_t b, const orb_derived_t d,
                   const fmpq * vals, const char * job);

/* Decides the six statements at c->point (set by orb_cert_point) for the
   branch b of d, model m, at precision c->prec.  A status "proven" is
   only set on an exact or rigorous ball argument; a return value of 0
   guarantees every statement has a status and reason. */
int orb_certify(orb_cert_t c, const orb_model_t m, const orb_derived_t d,
                const orb_branch_t b);

/* Statements, each setting c->st[k] (certify*.c). */
void orb_cert_stmt_system(orb_cert_t c, const orb_derived_t d,
                          const orb_branch_t b);
void orb_cert_stmt_equations(orb_cert_t c, const orb_derived_t d);
void orb_cert_stmt_nonzero(orb_cert_t c, const orb_derived_t d,
                           const orb_branch_t b);
void orb_cert_stmt_motion(orb_cert_t c, const orb_derived_t d);
void orb_cert_stmt_period(orb_cert_t c);
void orb_cert_stmt_orbit(orb_cert_t c, const orb_model_t m,
                         const orb_derived_t d);

/* Returns guard bits for evaluating p in Arb: the bits of its largest
   coefficient numerator and of its length, plus 10. */
slong orb_cert_guard_bits(const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx);
/* Sets res to a ball containing p (in ctx, whose variables have the
   values x[]) at prec bits, term by term. */
void orb_cert_mpoly_arb(arb_t res, const fmpq_mpoly_t p, arb_srcptr x,
                        const fmpq_mpoly_ctx_t ctx, slong prec);

/* Sets q to the exact rational value of the arf x. */
void orb_cert_arf_fmpq(fmpq_t q, const arf_t x);
/* Sets q to a multiple of 2^-64 near a + (b - a) t; a return value of 1
   guarantees a < q < b (every point of the balls a, b). */
int orb_cert_dyadic_inside(fmpq_t q, const arb_t a, const arb_t b,
                           const fmpq_t t, slong prec);

/* Writes c as JSON (doc/certificate.md) to fp. */
void orb_cert_fprint_json(FILE * fp, const orb_cert_t c);
/* Sets q to the exact rational value of the arf x. */
void orb_cert_arf_fmpq(fmpq_t q, const arf_t x);
/* Sets q to a multiple of 2^-64 near a + (b - a) t; a return value of 1
   guarantees a < q < b (every point of the balls a, b). */
int orb_cert_dyadic_inside(fmpq_t q, const arb_t a, const arb_t b,
                           const fmpq_t t, slong prec);

/* Writes c as JSON to path whole or not at all (temporary file, then
   rename).  Returns 0, or 1 after printing why. */
int orb_cert_write(const orb_cert_t c, const char * path);
/* Prints a short text summary of c to fp. */
void orb_cert_fprint_text(FILE * fp, const orb_cert_t c);

/* Certifies every point of a sweep of branch in->branch: the lines of the
   file points (NAME=VALUE,... each) or the grid "NAME=lo:hi:n,..." (exact
   rationals, first name slowest), each on top of in->set, taking only the
   points i, i + n, i + 2n, ... (1-based) of the shard i/n.  Writes one
   certificate per line (JSON) to out (whole or not at all) or to standard
   output, with progress on stderr when it is a terminal.  Returns 0 when
   every statement of every point is proven, 3 when some is not, 1 or 2
   on failure (message printed). */
int orb_certify_sweep(const orb_cert_input_struct * in, const char * points,
                      const char * grid, long shard_i, long shard_n,
                      const char * out);

/* Sets *mid and *rad (malloc'ed) to decimal strings with x contained in
   [mid - rad, mid + rad], midpoint to n digits (arb_get_str). */
void orb_cert_ball_strs(char ** mid, char ** rad, const arb_t x, slong n);

#ifdef __cplusplus
}
#endif

#endif
