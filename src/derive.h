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

/* An ansatz gamma3 = g(gamma1): g a polynomial in gamma1 whose
   coefficients are polynomials over Q in named constants (gamma3 = c,
   gamma3 = 1/3, gamma3 = c0 + c1*gamma1 + c2*gamma1^2, ...).  The
   constants become unknowns of the system unless given a value; a
   constant called c is the model's parameter c (its value, if given,
   comes from the model), so that gamma3 = c is the circle of
   doc/ansatz-circle.md. */
typedef struct
{
    char * rhs;             /* the right side as given, trimmed */
    size_t rhs_col;         /* its 1-based column in the ansatz text */
    slong nconst;           /* constants, in order of first appearance */
    char ** names;
    int * known;            /* a value given by orb_ansatz_set_list */
    fmpq * value;
    slong degree;           /* degree of g in gamma1 as written */
    int is_number;          /* the right side is a number (in number) */
    fmpq_t number;
    int square;             /* the text is gamma3^2 = P (doc/ansatz.md) */
    int rational;           /* gamma3 = N/M with M of positive degree in
                               gamma1 (doc/ansatz.md, rational ansatz) */
}
orb_ansatz_struct;
typedef orb_ansatz_struct orb_ansatz_t[1];

void orb_ansatz_init(orb_ansatz_t a);
void orb_ansatz_clear(orb_ansatz_t a);

/* Sets a to the ansatz text "gamma3 = P" or "gamma3^2 = P" (then
   a->square is 1).  Refuses, with err naming the 1-based column: a number
   P in gamma3^2 = P (the orbit is two circles or none), another left
   side, a function, gamma2 or gamma3 (or a symbol of (5)) on the right,
   a model parameter other than c used as a constant, a division by
   anything but a number, a power other than a non-negative integer, a
   zero denominator, a syntax error.  Returns 0 or 1. */
int orb_ansatz_parse_poly(orb_ansatz_t a, const char * text, orb_err_t err);

/* Sets a to gamma3 = c (the constant c, value from the model if given). */
void orb_ansatz_set_circle(orb_ansatz_t a);

/* Returns the index of the constant called name in a, or -1. */
slong orb_ansatz_const_index(const orb_ansatz_t a, const char * name);

/* Applies a --set list: a name that is a constant of a (and not a model
   parameter) gives that constant a value, every other name goes to m
   (orb_model_set).  Errors name the column in the list.  Returns 0 or 1
   with err set. */
int orb_ansatz_set_list(orb_ansatz_t a, orb_model_t m, const char * list,
                        orb_err_t err);

/* orb_model_known_list of m followed by the constants of a that have a
   value (c's comes from m): names[] and vals[] need room for
   ORB_NPARAMS_MAX + a->nconst entries; vals are shallow copies, read
   only.  Returns their number. */
slong orb_ansatz_known_list(const char ** names, fmpq * vals,
                            const orb_model_t m, const orb_ansatz_t a);

/* Refuses a constant of a that is a parameter declared by m; then, if
   the right side of a is a number, sets the model's c to it and a to
   gamma3 = c (as orb_ansatz_parse did).  Returns 0, or 1 with err set. */
int orb_ansatz_bind(orb_ansatz_t a, orb_model_t m, orb_err_t err);

/* The derivation for an ansatz gamma3 = g(gamma1) (doc/ansatz.md; the
   circle gamma3 = c in doc/ansatz-circle.md is the case deg g = 0).

   On the orbit (gamma3 = g, gamma3' = g', gamma3'' = g'') equation (5)
   reads
       Pn/Pd + sigma sqrt(R) F = 0,   R = rho^3 / (D^2 W),
   with W = 2 D (U + h) a polynomial, rho = lambda1 + 2 g' lambda2 +
   g'^2 lambda3 (= lambda1 on a circle) and sigma = sign(gamma2 gamma1dot).
   Generic split: sqrt(R) is not a rational function on the orbit unless
   rho W is a perfect square there; when it is not, Pn = 0 and F = 0
   separately (a rational expression equal to sigma F sqrt(R) forces
   F = 0 when sqrt(R) is irrational).  Reducing gamma2^2 = 1 - gamma1^2 -
   g^2 gives Pn = P0 + gamma2 P1, F = F0 + gamma2 F1 with P0, P1, F0, F1
   polynomials in gamma1; since gamma2 is not a rational function of
   gamma1 on a real arc of the orbit (1 - gamma1^2 - g^2 has a negative
   leading coefficient, so it is no square), each of the four vanishes
   identically, i.e. every coefficient of every power of gamma1 vanishes.
   Those coefficients are the equations of sys.

   The circulating case.  For the circle: on a motion that goes round
   the whole circle, gamma2 gamma1dot keeps its sign, so sigma is
   constant; then the split is not forced where lambda1 W is the square of
   a polynomial S = r0 + r1 g1 + r2 g1^2 + r3 g1^3 + gamma2 (t0 + t1 g1 +
   t2 g1^2) on the circle (degree 3 suffices: lambda1 W has degree 6), and
   (5) becomes the single identity  Pn D W + Pd lambda1 S F = 0  (the sign
   of S absorbs sigma).  circ holds, in the unknowns plus r0..r3, t0..t2,
   the coefficients of that identity and of S^2 - lambda1 W, reduced on the
   circle.  Lagrange's regular precession lies here and not in sys.  For
   every other ansatz circ holds (5) squared on the orbit, in the unknowns
   of sys (derive_circulating.c); the Bobylev-Steklov solution lies there
   and, for a0 != 0, not in sys. */
typedef struct
{
    orb_polysys_t sys;          /* the equations in the unknowns */
    slong neq_from[8];          /* how many came from P0, P1, F0, F1; for
                                   gamma3^2 = g from P00, P10, P01, P11,
                                   F00, F10, F01, F11 */
    orb_polysys_t circ;         /* the circulating case, see below */
    fmpq_mpoly_ctx_t full_ctx;  /* unknowns, then gamma1, gamma2 */
    fmpq_mpoly_t P, Pd, F;      /* Pn, Pd and F (numerator) */
    fmpq_mpoly_t D, W, lambda1, lambda1W;  /* W = 2D(U + h); lambda1
                                   holds rho on the orbit (lambda1 itself
                                   when g is constant; for gamma3^2 = g
                                   the numerator of rho) */
    fmpq_mpoly_t rho_den;       /* gamma3^2 = g: rho = lambda1/(rho_scale
                                   rho_den), rho_den a monic square and
                                   rho_scale > 0; else 1 and 1 */
    fmpq_t rho_scale;
    slong norbit;
    orb_orbit_cond_struct * orbit;  /* factors cleared: nonzero on orbit */
    int c_known;                /* g is a number (then in c_value) */
    fmpq_t c_value;
    double build_ms, split_ms;  /* time to build (5) and substitute;
                                   time to clear, reduce and split */
    fmpq_mpoly_t g;             /* the orbit gamma3 = g, in full_ctx (free
                                   of gamma2), known constants by value;
                                   for a rational ansatz its numerator */
    fmpq_mpoly_t g_den;         /* 1, or for a rational ansatz gamma3 =
                                   g/g_den the denominator (monic, of
                                   positive degree in gamma1) */
    fmpq_mpoly_t F_den, D_den, W_den;  /* 1, or for a rational ansatz the
                                   denominators of F, D and W (then F, D,
                                   W and lambda1 hold numerators and
                                   rho_den the denominator of rho) */
    slong g_deg;                /* degree of g in gamma1 (0: a circle);
                                   for a rational ansatz the larger of
                                   the degrees of g and g_den (>= 1) */
    slong nmodel;               /* the unknowns 0..nmodel-1 are the
                                   model's, the others ansatz constants */
    int square;                 /* the orbit is gamma3^2 = g: full_ctx has
                                   a last variable gamma3 after gamma2 */
    char * note;                /* NULL, or how the ansatz was read (a
                                   square g = S^2: derived as gamma3 = S) */
}
orb_derived_struct;
typedef orb_derived_struct orb_derived_t[1];

#define ORB_DERIVE_CIRCULATING 1   /* also fill d->circ */
#define ORB_DERIVE_SQUARED 4       /* the circulating case of the circle
                                      as (5) squared, as for the other
                                      ansaetze (for the comparison test) */
#define ORB_DERIVE_SPLIT_ALWAYS 2  /* gamma3^2 = g with g = S^2: split
                                      into four parts all the same (for
                                      tests: the split is then wrong) */

/* Derives the coefficient system of gamma3 = c for the model m (c and
   every parameter without a value are unknowns): orb_derive with the
   ansatz of orb_ansatz_set_circle.  With flags containing
   ORB_DERIVE_CIRCULATING also the circulating system (costly when many
   parameters are symbolic), else d->circ has no equations.  Returns 0, or
   1 with err set (for example c^2 = 1 given, or a zero moment of
   inertia). */
int orb_derive_circle(orb_derived_t d, const orb_model_t m, int flags,
                      orb_err_t err);
/* Derives the coefficient system of the ansatz a for the model m: the
   parameters without a value and the constants of a without one are the
   unknowns (the model's first, in the order of orb_derive_circle, then
   the constants in order of first appearance).  Records the moments of
   inertia and, when g has degree <= 1 in gamma1 (g = a0 + a1 gamma1),
   1 + a1^2 - a0^2 as parameter conditions (where it vanishes the plane
   gamma3 = g touches the sphere: the orbit is a point); refuses given
   values that leave no such circle.  ORB_DERIVE_CIRCULATING also fills
   d->circ (see _orb_derive_circulating).  Returns 0, or 1 with err set. */
int orb_derive(orb_derived_t d, const orb_model_t m, const orb_ansatz_t a,
               int flags, orb_err_t err);
void orb_derived_clear(orb_derived_t d);
/* Returns 1 if d is a rational ansatz gamma3 = g/g_den (g_den of positive
   degree in gamma1), else 0. */
int orb_derived_rational(const orb_derived_t d);
/* Returns 1 if the orbit of d is a circle gamma3 = c (c a constant or an
   unknown), else 0. */
int orb_derived_is_circle(const orb_derived_t d);
/* Makes the circulating system the one d is about, for jobs that take a
   branch of it (certify --circulating): exchanges d->sys and d->circ, so
   that d->sys holds (5) squared on the orbit (on the circle the S form,
   with the unknowns of S after those of the generic system) and d->circ
   the generic system (neq_from then describes d->circ; a second call
   exchanges them back).  full_ctx keeps the generic unknowns
   (orb_derived_nunknowns).  Returns 0; 1, changing nothing, when
   d->circ has no equations. */
int orb_derived_use_circulating(orb_derived_t d);
/* The number of unknowns of d->full_ctx (its variables before gamma1):
   those of the generic system, also when d->sys is the circle's S form. */
slong orb_derived_nunknowns(const orb_derived_t d);

/* The derivation of gamma3^2 = g (doc/ansatz.md), called by orb_derive
   for a square ansatz.  Returns 0, or 1 with err set. */
int _orb_derive_square(orb_derived_t d, const orb_model_t m,
                       const orb_ansatz_t a, int flags, orb_err_t err);

/* Reduces p (in ctx: unknowns..., gamma1, gamma2, gamma3) modulo
   gamma3^2 = g and gamma2^2 = 1 - gamma1^2 - g (g in ctx, free of gamma2
   and gamma3): sets q[0..3] (free of gamma2, gamma3) with p = q[0] +
   gamma2 q[1] + gamma3 q[2] + gamma2 gamma3 q[3]. */
void orb_reduce_orbit_sq(fmpq_mpoly_struct * q, const fmpq_mpoly_t p,
                         const fmpq_mpoly_t g, const fmpq_mpoly_ctx_t ctx);

/* Sets q[0..] to the parts of p (in d->full_ctx) on the orbit of d: two
   (orb_reduce_orbit) for gamma3 = g, four (orb_reduce_orbit_sq) for
   gamma3^2 = g; returns their number.  q must have room for four. */
slong orb_derived_reduce(fmpq_mpoly_struct * q, const fmpq_mpoly_t p,
                         const orb_derived_t d);

/* Internal: fills d->circ, the circulating case (derive_circulating.c),
   from the polynomials of d: for the circle in the unknowns of d->sys and
   r0..r3, t0..t2 of S (unless flags has ORB_DERIVE_SQUARED), else (5)
   squared on the orbit, in the unknowns of d->sys. */
void _orb_derive_circulating(orb_derived_t d, int flags);

/* Reduces p (in ctx, variables: unknowns..., gamma1, gamma2) modulo
   gamma2^2 = 1 - gamma1^2 - g^2, g in ctx free of gamma2: sets p0, p1
   with p = p0 + gamma2 p1, both free of gamma2. */
void orb_reduce_orbit(fmpq_mpoly_t p0, fmpq_mpoly_t p1,
                      const fmpq_mpoly_t p, const fmpq_mpoly_t g,
                      const fmpq_mpoly_ctx_t ctx);

/* orb_reduce_orbit for the rational orbit gamma3 = g/gd (gd NULL or 1:
   orb_reduce_orbit): gamma2^2 = (gd^2 (1 - gamma1^2) - g^2)/gd^2, and
   sets p0, p1 free of gamma2 with gd^(2t) p = p0 + gamma2 p1 on the
   orbit, t = (degree of p in gamma2) div 2. */
void orb_reduce_orbit_frac(fmpq_mpoly_t p0, fmpq_mpoly_t p1,
                           const fmpq_mpoly_t p, const fmpq_mpoly_t g,
                           const fmpq_mpoly_t gd, const fmpq_mpoly_ctx_t ctx);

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

/* Reduces p modulo the orbit gamma3 = g/gd (orb_reduce_orbit_frac; gd
   NULL for a polynomial g) and appends the coefficients of both parts to
   S (orb_polysys_add_coeffs) with the prefixes "STEM0" and "STEM1".  Sets
   added[0], added[1] to their numbers unless added is NULL; returns the
   sum. */
slong orb_polysys_add_orbit_parts(orb_polysys_t S, slong * added,
                                  const fmpq_mpoly_t p, const fmpq_mpoly_t g,
                                  const fmpq_mpoly_t gd,
                                  const fmpq_mpoly_ctx_t fctx,
                                  const char * stem);

/* Parses an ansatz text for the jobs that handle the circle only:
   "gamma3 = c" or "gamma3 = VALUE" (a constant); orb_ansatz_parse_poly
   reads the general ansatz.  Sets m's c to VALUE in the second form.
   Returns 0, or 1 with err set naming the column. */
int orb_ansatz_parse(orb_model_t m, const char * text, orb_err_t err);

#ifdef __cplusplus
}
#endif

#endif
