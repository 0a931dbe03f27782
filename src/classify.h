/*
    classify.h: what a branch of the gamma3 = c system means physically:
    a sample point of it, and whether a real motion exists there, confirmed
    by integrating (1).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef CLASSIFY_H
#define CLASSIFY_H

#include "derive.h"
#include "solve.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Sets vals[0..nvars-1] to a point of b: each free unknown gets the value
   already in vals if fixed[i] is nonzero, else a random rational (A, B, C
   in [1/2, 2], c in (-9/10, 9/10), others in [-1, 1]); the dependent
   unknowns follow from the relations.  Returns 0, or 1 if a recorded
   nonzero condition or a denominator vanishes at the point, 2 if b has
   triangular relations (no rational point is constructed then). */
int orb_branch_point(fmpq * vals, const int * fixed, const orb_branch_t b,
                     const char * const * names, const fmpq_mpoly_ctx_t ctx,
                     orb_rand_t r);

/* The two halves of orb_branch_point: draws the free unknowns (those
   without a relation, triangular ones included) as it does; then checks
   the nonzero conditions and sets the dependent unknowns, returning 1 if
   a condition or a denominator vanishes, else 0. */
void orb_branch_draw_free(fmpq * vals, const int * fixed,
                          const orb_branch_t b, const char * const * names,
                          orb_rand_t r);
int orb_branch_point_finish(fmpq * vals, const orb_branch_t b,
                            const fmpq_mpoly_ctx_t ctx);
/* A point of b when b has triangular relations: the free unknowns drawn
   as by orb_branch_point, each triangular relation (with the values before
   it put in) solved for its unknown, by a rational root if it has one,
   else by a random real root enclosed by Arb at 160 bits and rounded to a
   rational (the point is then within about 2^-150 of b, not on it).
   Returns 0 for an exact point, 3 for a rounded one, 1 if a relation has
   no real root there, a condition or a denominator vanishes, or the
   relations are not solvable one by one. */
int orb_branch_point_near(fmpq * vals, const orb_branch_t b,
                          const char * const * names,
                          const fmpq_mpoly_ctx_t ctx, orb_rand_t r);
/* orb_branch_point_near with the free unknowns with fixed[i] nonzero
   keeping their values in vals (fixed may be NULL). */
int orb_branch_point_near_fixed(fmpq * vals, const int * fixed,
                                const orb_branch_t b,
                                const char * const * names,
                                const fmpq_mpoly_ctx_t ctx, orb_rand_t r);
/* An exact point of b when b has triangular relations: as
   orb_branch_point_near (the free unknowns with fixed[i] nonzero keep
   their values in vals; fixed may be NULL), but each relation solved by a
   rational root only; where it has none at the values drawn, one free
   unknown of it (not fixed, and in no relation solved before it) is
   searched among the rationals p/q with |p|, q <= 60 for values that
   give it one (a conic with a rational point has infinitely many).
   Returns 0 with vals on b exactly, or 1 if no such point was found or a
   condition or a denominator vanishes. */
int orb_branch_point_exact(fmpq * vals, const int * fixed,
                           const orb_branch_t b, const char * const * names,
                           const fmpq_mpoly_ctx_t ctx, orb_rand_t r);
/* Returns 1 if (1), integrated at the point vals of d's system over t
   in [0, 30] as orb_classify does (one way round for oneway), keeps to
   the orbit within 1e-8: numerical evidence of a motion, no proof. */
int orb_branch_point_moves(const orb_derived_t d, const orb_model_t m,
                           const fmpq * vals, int oneway);
#define ORB_CLASS_GENUINE    0  /* a real motion found and confirmed */
#define ORB_CLASS_EQUILIBRIA 1  /* U + h vanishes identically on the orbit */
#define ORB_CLASS_NONPHYSICAL 2 /* no sample with A, B, C > 0 */
#define ORB_CLASS_NOMOTION   3  /* no sample with a real motion */
#define ORB_CLASS_DRIFT      4  /* a motion, but gamma3 drifts from c */
#define ORB_CLASS_UNSAMPLED  5  /* triangular relations: not sampled */

typedef struct
{
    int kind;
    char reason[512];
    slong samples;          /* points tried */
    double drift;           /* max |gamma3 - c| of the confirming run */
    double g1;              /* its starting gamma1 */
    int near;               /* the point is a rounded root of triangular
                               relations: near the branch, not on it */
    fmpq * point;           /* the confirming point (nvars values) */
    slong nvars;
}
orb_class_struct;
typedef orb_class_struct orb_class_t[1];

void orb_class_init(orb_class_t cl, slong nvars);
void orb_class_clear(orb_class_t cl);

#define ORB_CLASS_NOARC      6  /* the orbit has no arc on the sphere */

/* For a branch b of d->sys with triangular relations: returns
   ORB_CLASS_NONPHYSICAL if one of them is univariate with no real root
   (no real member), ORB_CLASS_NOARC if on a circle gamma3 = c one in c
   has all its real roots with |c| > 1 (no orbit), both proven by Sturm
   sequences, with the reason written; then orb_classify_tri_real; -1 if
   none is shown. */
int orb_classify_tri(char * reason, size_t size, const orb_branch_t b,
                     const orb_derived_t d);
/* For a branch b of d->sys on an orbit other than a circle whose
   triangular relations involve their own unknowns alone (so
   finitely many values of those): walks all their real solutions, each
   relation's roots isolated by Arb with its initial nonzero, and returns
   ORB_CLASS_NONPHYSICAL with the reason written if there is none, or if
   at each (as an algebraic point, exactly) a nonzero condition in those
   unknowns alone vanishes: b then has no real point at all off the parts
   it excludes.  -1 if that is not shown (a root not isolated, an initial
   not shown nonzero, a real point where no such condition is shown zero,
   more than 256 points). */
int orb_classify_tri_real(char * reason, size_t size, const orb_branch_t b,
                          const orb_derived_t d);

/* For a branch b of d->sys without triangular relations on gamma3 = g,
   g of degree at most 1 and not a number: returns ORB_CLASS_NOARC, with
   the reason written, if g is the same plane c0 + c1 gamma1 on the whole
   branch (shown exactly: c_k minus its value at a point of b vanishes on
   b) and 1 + c1^2 - c0^2 <= 0 (no orbit, or a single point); likewise
   for gamma3^2 = a0 + a1 gamma1 with a0, a1 the same numbers on the
   whole branch when that orbit misses the sphere or meets it in isolated
   points (exact rational comparisons); -1 otherwise. */
int orb_classify_plane(char * reason, size_t size, const orb_branch_t b,
                       const orb_derived_t d);
/* For a branch b of d->sys without triangular relations on a curve
   gamma3 = g (g a polynomial of degree >= 2 or a quotient N/M; g a
   polynomial N with M = 1): returns ORB_CLASS_NOARC, with the reason
   written, if the coefficients of N and M are the same numbers on the
   whole branch (exactly, as orb_classify_plane) and R = M^2 (1 -
   gamma1^2) - N^2 = gamma2^2 M^2 has no real root of odd multiplicity
   (then R <= 0 everywhere: no arc, at most isolated points); -1
   otherwise. */
int orb_classify_curve(char * reason, size_t size, const orb_branch_t b,
                       const orb_derived_t d);
/* On a branch with triangular relations, an orbit other than a circle
   gamma3 = c (not gamma3^2 = g) whose gamma2^2 M^2 = R(gamma1) has, on
   the whole branch, numbers as coefficients (each found at a point near
   the branch and proven by exact reduction on it): ORB_CLASS_NOARC with
   the reason when R <= 0 for every gamma1 (exact); on a plane c0 + c1
   gamma1 also when 1 + c1^2 - c0^2 is a negative number on the whole
   branch (shown so), or is negative in Arb at every combination of the
   real roots of univariate triangular relations, the only unknowns it
   involves once the relations are substituted; else -1. */
int orb_classify_tri_curve(char * reason, size_t size, const orb_branch_t b,
                           const orb_derived_t d);
/* For a branch b of d->sys (with or without triangular relations) on a
   curve gamma3 = g that is not a circle: returns ORB_CLASS_NOARC, with
   the reason written, if R = M^2 (1 - gamma1^2) - N^2 has degree 2 in
   gamma1 on the whole branch and its discriminant vanishes on it (both
   exactly, orb_branch_check): R = a (gamma1 - r)^2 with a < 0, a tangent
   orbit; -1 otherwise. */
int orb_classify_tangent(char * reason, size_t size, const orb_branch_t b,
                         const orb_derived_t d);

/* Classifies the branch b of d's generic system, for the model m (which
   gives the values of the parameters that are not unknowns): exactly, U +
   h vanishing identically on the orbit, then the verdicts of
   orb_classify_tri (triangular branches) and orb_classify_plane; then by
   up to nsamples random points, positivity of A, B, C and a real motion
   on the circle, which is integrated over [0, 30] and must keep
   |gamma3 - c| <= 1e-8.  Sampling is evidence, not proof, and the reason
   says so. */
void orb_classify(orb_class_t cl, const orb_branch_t b,
                  const orb_derived_t d, const orb_model_t m,
                  slong nsamples, orb_rand_t r);

/* A curve gamma3 = g(gamma1) in doubles: g = num/den, num of degree dn,
   den of degree dd (den NULL: g = num). */
typedef struct
{
    const double * num;
    slong dn;
    const double * den;
    slong dd;
}
orb_curve_struct;

/* The number of coefficients orb_orbit_coeffs_at writes for d. */
#define ORB_ORBIT_NCOEFFS(d) (2 * ((d)->g_deg + 1))
/* Sets gq[0..d->g_deg] to the coefficients of g (the orbit gamma3 = g or
   gamma3^2 = g; for a rational ansatz its numerator) at the values vals
   of the unknowns of d->sys and gq[d->g_deg + 1..] to those of its
   denominator (1 for a polynomial), gc to them as doubles, and c to the
   curve of gc; gq and gc need ORB_ORBIT_NCOEFFS(d) entries.  Returns 0,
   or 1 if they could not be evaluated. */
int orb_orbit_coeffs_at(double * gc, fmpq * gq, orb_curve_struct * c,
                        const orb_derived_t d, const fmpq * vals);
/* Sets c to the polynomial curve gc[0] + gc[1] x + ... + gc[deg] x^deg
   (gc not copied). */
void orb_curve_poly(orb_curve_struct * c, const double * gc, slong deg);
/* Returns g(x) on the curve c (NaN where its denominator vanishes). */
double orb_orbit_g(const orb_curve_struct * c, double x);

/* Sets y to the state on the orbit gamma3 = g(gamma1) (g the curve gc)
   at gamma1 = g1, with the sign s2 of gamma2 and the sign sv of
   gamma1dot, that has cyclic constant f and energy h: omega = psidot
   gamma + gamma1dot (T x gamma), T = (1, -(g1 + g g')/gamma2, g') the
   tangent, so that the Poisson equations of (1) hold; psidot from f,
   gamma1dot^2 from h.  Returns 0, or 1 if gamma1dot^2 <= 0 there, g is
   not defined there or the point is off the sphere.  For a constant g
   this is the state of vfy_circle_state. */
int orb_orbit_state(double y[6], const vfy_system_t sys,
                    const orb_curve_struct * gc, double g1, int s2, int sv,
                    double f, double h);

/* Looks for a real motion on gamma3 = g(gamma1) with constants f, h
   (gamma1 scanned over (-1, 1) for the largest gamma1dot^2), integrates
   (1) over [0, tmax] and sets *drift to max |gamma3 - g(gamma1)| over 400
   sample times (infinite if the motion reaches a pole of g), *g1 to the
   starting gamma1.  Returns 0; 1 if the orbit has an arc on the sphere
   but no point of it has gamma1dot^2 > 0; 2 if the integrator failed; 3
   if no scanned gamma1 has 1 - gamma1^2 - g^2 > 0 (the orbit is empty or
   a point, as far as the scan sees). */
int orb_orbit_drift(double * drift, double * g1, const vfy_system_t sys,
                    const orb_curve_struct * gc, double f, double h,
                    double tmax);

/* orb_orbit_state on the orbit gamma3^2 = g(gamma1): gamma3 = s3
   sqrt(g(g1)), dgamma3/dgamma1 = g'/(2 gamma3).  Returns 0, or 1 if
   g(g1) <= 0, gamma1dot^2 <= 0 there or the point is off the sphere. */
int orb_orbit_state_sq(double y[6], const vfy_system_t sys,
                       const orb_curve_struct * gc, double g1, int s2,
                       int s3, int sv, double f, double h);

/* orb_orbit_drift on gamma3^2 = g(gamma1): a motion from each sign of
   gamma3 (gamma3 = +sqrt(g) and -sqrt(g), each started where gamma1dot^2
   is largest); sets *drift to max |gamma3^2 - g(gamma1)| over the runs
   made, *g1 to the start of the gamma3 > 0 run if made.  Returns 0 if at
   least one sign gave a run, else as orb_orbit_drift (3: no scanned gamma1
   has 0 < g < 1 - gamma1^2). */
int orb_orbit_drift_sq(double * drift, double * g1, const vfy_system_t sys,
                       const orb_curve_struct * gc, double f, double h,
                       double tmax);

/* For a motion that may run one way only (the circulating case): as
   orb_orbit_drift (sq = 0) or orb_orbit_drift_sq (sq != 0), but started in
   both directions sv = +-1 of gamma1dot (and from both signs of gamma3
   when sq); sets *drift to the smallest drift of the runs made, *g1 and
   *sv to its start.  Returns 0 if a run was made, else 1, 2 or 3 as
   orb_orbit_drift. */
int orb_orbit_drift_oneway(double * drift, double * g1, int * sv,
                           const vfy_system_t sys,
                           const orb_curve_struct * gc, int sq, double f,
                           double h, double tmax);
/* Classifies the branch b of d's circulating system d->circ (either form:
   (5) squared in the unknowns of d->sys, or for the circle the S form,
   whose unknowns of d->sys come first) as orb_classify does, with the
   motion started in both directions (orb_orbit_drift_oneway): such a
   motion runs one way round its orbit.  cl must have room for the
   unknowns of d->circ. */
void orb_classify_circ(orb_class_t cl, const orb_branch_t b,
                       const orb_derived_t d, const orb_model_t m,
                       slong nsamples, orb_rand_t r);
/* Sets m2 to m with the unknowns of d given the values vals (those that
   are model parameters; ansatz constants are not); returns 0. */
int orb_model_set_point(orb_model_t m2, const orb_model_t m,
                        const orb_derived_t d, const fmpq * vals);

#ifdef __cplusplus
}
#endif

#endif
