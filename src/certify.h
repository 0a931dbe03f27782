/*
    certify.h: certified parameter sets of a branch of the gamma3 = c
    system (and, statements 4 to 6 in certify_curve*.c, of any other
    ansatz), in arbitrary precision, with a certificate (doc/certificate.md)
    that orbital recheck verifies by a second path.

    Six statements are decided at an exact rational point of the branch:
      1 the relations solve the coefficient system (exact, FLINT);
      2 every equation vanishes at the point (exact, and Arb balls);
      3 every nonzero condition is nonzero there (exact, and Arb balls);
      4 a real motion exists on the circle (rigorous root isolation);
      5 the elliptic modulus and the period of that motion (balls);
      6 the Euler equations of (1) along the orbit (residual balls).
    Each ends proven, disproven or not proven, with a reason.  Free
    unknowns may be given as intervals [lo,hi]: then every statement is
    about every point of the box (certify_box*.c).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef CERTIFY_H
#define CERTIFY_H

#include "derive.h"
#include "solve.h"
#include "expr_build.h"
#include <arb.h>
#include <acb.h>
#include <arb_poly.h>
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
/* The titles of statements 4 to 6 on an orbit other than the circle
   (certify_curve.c). */
extern const char * const orb_cert_curve_titles[3];
/* Those of a branch of the circulating system (certify --circulating). */
extern const char * const orb_cert_circ_titles[3];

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
    char reason[1024];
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
    int circulating;        /* 1: a branch of the circulating system,
                               statements 4 to 6 for a motion one way */
}
orb_cert_input_struct;

/* A box: the free unknowns given as intervals lo < hi (certify_box*.c).
   The exact point of the certificate is then the box's midpoint. */
typedef struct
{
    slong n;                /* unknowns given as intervals lo < hi */
    slong nalloc;           /* entries of var, vary, lo, hi (nvars) */
    int * var;              /* var[i] = 1 for those */
    int * vary;             /* unknown i varies over the box (a box
                               unknown, or a dependent of one) */
    fmpq * lo, * hi;        /* the intervals (nvars each) */
    arb_ptr x;              /* every unknown over the box, then gamma1,
                               gamma2 (0) */
    slong den_bad;          /* first relation whose denominator's ball
                               contains 0 over the box, or -1 */
    int gamma_odd;          /* statement 4: 1 if W or lambda1 is odd in
                               gamma2 somewhere in the box */
    arb_poly_t gnum, gden;  /* G = gnum/gden over the box (ball coeffs) */
    char * gtext;           /* G as text in the box unknowns and gamma1 */
    acb_ptr sel_roots;      /* the roots as isolated at sel_prec */
    slong sel_nroots, sel_nreal;
    acb_ptr mroots;         /* the roots at the midpoint (nroots), or NULL */
    acb_ptr droots;         /* d root_i / d x_j over the box, box unknown
                               j: droots[j nroots + i], or NULL */
    arb_ptr dw;             /* x_j - m_j over the box (n of them) */
}
orb_cert_box_struct;

/* A real algebraic point (certify_alg*.c): the free unknowns rational,
   each triangular unknown the real root of its triangular relation (the
   values before it put in) nearest the value given as NAME=~VALUE, the
   dependent unknowns from the relations.  Nothing about it is rounded:
   its balls enclose it, and an equation vanishes at it exactly when it
   reduces to 0 modulo the branch there (orb_cert_alg_zero). */
typedef struct
{
    slong nu;               /* unknowns of the system */
    int * approx;           /* approx[i]: unknown i was given as ~VALUE */
    fmpq * hint;            /* the values given (nu): exact for the free
                               unknowns, the hints of the triangular ones */
    int * kind;             /* 0 free, 1 triangular, 2 dependent (nu) */
    slong prec;             /* of the balls x */
    arb_ptr x;              /* every unknown as a ball (nu) */
    /* the branch with the free values put in, in the system's ctx */
    const fmpq_mpoly_ctx_struct * ctx;
    slong nrel, ntri;
    slong * rel_var, * tri_var; /* tri_var in the order solved */
    fmpq_mpoly_struct * rel_num, * rel_den, * tri;
    /* the same mapped into the last context asked for */
    const fmpq_mpoly_ctx_struct * mctx;
    fmpq_mpoly_struct * mnum, * mden, * mtri;
}
orb_cert_alg_struct;

typedef struct
{
    orb_cert_input_struct in;
    orb_cert_box_struct * box;  /* NULL: a point */
    orb_cert_alg_struct * alg;  /* NULL: a rational point */
    slong sel_prec;         /* box: precision of the choice of sample
                               points (0: prec; recheck: the stated P) */
    slong prec;             /* working precision in bits */
    char hash[32];          /* of the derived system, "fnv1a64:..." */
    slong neqs, nvars;
    char ** names;          /* the unknowns */
    fmpq * point;           /* their exact values */
    int point_ok;           /* 0: dependents undefined (a den vanishes) */
    char point_why[256];    /* why, when point_ok = 0 */
    orb_cert_stmt_struct st[ORB_CERT_NSTMT];
    const char * title[ORB_CERT_NSTMT];  /* orb_cert_titles, or for an
                                   orbit other than the circle those of
                                   certify_curve.c for 4 to 6 */
    double ms;
    /* found by statement 4, used by 5 and 6 */
    int motion;             /* 1 if a motion interval was proven */
    int circle_plane;       /* 1: on the circle, statements 4 to 6 in the
                               forms of the plane (orb_cert_circle_forms) */
    fmpq_t cval;            /* c at the point */
    fmpq_poly_t Gnum, Gden; /* gamma1dot^2 = Gnum/Gden (in gamma1) */
    slong nroots, nreal, ia;/* roots of Gnum; motion between real roots
                               ia and ia + 1 */
    acb_ptr roots;
    fmpq_t curve_q;         /* another orbit: the gamma1 of statement 4's
                               state (when c->motion = 1) */
    int curve_s2, curve_s3; /* the signs of gamma2 and gamma3 there */
    int curve_dir;          /* circulating: the sign of gamma1dot there
                               (0 when not shown) */
}
orb_cert_struct;
typedef orb_cert_struct orb_cert_t[1];

void orb_cert_init(orb_cert_t c);
void orb_cert_clear(orb_cert_t c);
/* Frees the box x (from orb_cert_values); NULL does nothing. */
void orb_cert_box_free(orb_cert_box_struct * x);

/* Parses list (NAME=VALUE or NAME=[lo,hi], comma separated) as
   orb_branch_values does, an interval standing for its midpoint in vals;
   intervals with lo < hi become the box c->box (with lo = hi, the point
   lo).  A return value of 0 guarantees vals, given as orb_branch_values
   and c->box set; 1 means bad input (malformed or unbalanced brackets,
   lo > hi, an interval with --force or --perturb), printed with job. */
int orb_cert_values(orb_cert_t c, fmpq * vals, int * given,
                    const char * list, const orb_polysys_t S,
                    const orb_branch_t b, const char * job);

/* Appends a ball (copied) named name, with exact value ex (may be NULL)
   to statement st. */
void orb_cert_add_ball(orb_cert_stmt_struct * st, const char * name,
                       const arb_t x, const fmpq_t ex);

/* Returns the ball named name of statement k (0-based) of c, or NULL if
   it has none. */
const arb_struct * orb_cert_find_ball(const orb_cert_t c, int k,
                                      const char * name);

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

/* orb_cert_values on c->in.set, then orb_cert_point: the same guarantees
   (c->point and c->box set by the inputs); 1 means bad input, printed
   with job. */
int orb_cert_point_from_inputs(orb_cert_t c, const orb_branch_t b,
                               const orb_derived_t d, const char * job);

/* Decides the six statements at c->point (set by orb_cert_point) for the
   branch b of d, model m, at precision c->prec.  A status "proven" is
   only set on an exact or rigorous ball argument; a return value of 0
   guarantees every statement has a status and reason. */
int orb_certify(orb_cert_t c, const orb_model_t m, const orb_derived_t d,
                const orb_branch_t b);

/* Returns the index in d->orbit of the first condition "not identically
   zero on the orbit" that is identically zero on the orbit at the exact
   point of c (reduced modulo the orbit with the point's values), or -1
   when none is (certify_orbit_conds.c). */
slong orb_cert_orbit_zero(const orb_cert_t c, const orb_derived_t d);

/* Returns -1 if every condition "not identically zero on the orbit" of
   d is shown so at every point of the box of c (on the circle): one
   coefficient in gamma1 of a part of it reduced modulo the circle, the
   relations of b substituted, has an Arb ball over the box excluding 0
   (certify_box_orbit.c); else the index of the first one not shown. */
slong orb_cert_box_orbit_unproven(const orb_cert_t c, const orb_derived_t d,
                                  const orb_branch_t b);

/* Statements 4 to 6 (and their titles) on an orbit other than the
   circle (certify_curve.c): a real motion proven at a dyadic gamma1 by
   balls, its period (orb_cert_curve_period), the direct route from (1)
   exact at the point (for gamma3 = g(gamma1)).  Reads the ansatz from
   c->in. */
void orb_cert_curve_statements(orb_cert_t c, const orb_model_t m,
                               const orb_derived_t d);

/* Statement 5 on an orbit gamma3 = g(gamma1) or N/M other than the
   circle (certify_curve_period.c): a status "proven" guarantees that the
   ball "T" contains the period of gamma1(t) for the motion through
   statement 4's state (gamma1 = c->curve_q), turning at the simple roots
   "a" < c->curve_q < "b" (balls) of the numerator of gamma1dot^2 (on
   gamma3^2 = P also P dividing it exactly).  Not proven whenever a step
   cannot be shown. */
void orb_cert_curve_period(orb_cert_t c, const orb_derived_t d);
/* Sets num, den with gamma1dot^2 = num/den exactly on the orbit gamma3 =
   g(gamma1) or gamma3^2 = g(gamma1) at the point of c (no common factor
   cancelled; den > 0 at c->curve_q once statement 4 has set it); returns
   NULL, or the name of a part whose part odd in gamma2 (or gamma3) does
   not vanish (then num/den is not gamma1dot^2). */
const char * orb_cert_curve_speed(fmpq_poly_t num, fmpq_poly_t den,
                                  const orb_cert_t c, const orb_derived_t d);

/* Parses the ansatz of c's inputs, with the constants --fix gives, into
   a (initialised here); returns 0 (clear a), or 1 with msg set. */
int orb_cert_ansatz(orb_ansatz_t a, const orb_cert_t c, char * msg,
                    size_t len);
/* The direction of a motion one way round the orbit at the state x (the
   point, gamma1, gamma2, and gamma3 on gamma3^2 = P, as balls; G the
   ball of its gamma1dot^2), read off (1) by the parts EO of
   vfy_direct_velocity (certify_curve_dir.c): returns
   +1 or -1 when each Euler equation that fixes the sign of gamma1dot
   there (E + O gamma1dot = 0 on the orbit with O's ball excluding 0)
   gives gamma1dot = -E/O of that sign with its square overlapping G, and
   at least one does (their balls added to st, the reason in why); else
   0 with why saying what was not shown. */
int orb_cert_curve_direction(orb_cert_stmt_struct * st, char * why,
                             size_t len, arb_srcptr x, const arb_t G,
                             const fmpq_mpoly_struct * EO,
                             const orb_derived_t d, slong prec);
/* Sets R to the numerator of gamma2^2 on the orbit at the point of c,
   and M (when not NULL) to M at the point: gamma2^2 = R/M^2 with R = M^2
   (1 - x^2) - N^2 on gamma3 = N/M (M = 1 for a polynomial), R = 1 - x^2 -
   P on gamma3^2 = P. */
void orb_cert_gamma2_sq(fmpq_poly_t R, fmpq_poly_t M, const orb_cert_t c,
                        const orb_derived_t d);
/* Sets n, odd, *J with p = (n + gamma2 odd)/M^J on the orbit gamma3 =
   N/M at the point of c (gamma2^2 = R/M^2, exact); returns 1 if odd is
   0. */
int orb_cert_orbit_parts(fmpq_poly_t n, fmpq_poly_t odd, slong * J,
                         const fmpq_mpoly_t p, const fmpq_poly_t R,
                         const fmpq_poly_t M, const orb_cert_t c,
                         const orb_derived_t d);
/* Statement 5 of certify_curve_odd.c when gamma1dot^2 vanishes on the
   orbit (certify_curve_back.c): P0, P1, DD, Q, R as there, a < b the
   roots of R.  The motion turns back at the zeros of G+- (simple roots
   of Q in (a, b)) nearest statement 4's state along the orbit; st is set,
   proven (returns 1) only with the ball "T" containing the period of
   gamma1(t). */
int orb_cert_curve_period_back(orb_cert_stmt_struct * st,
                               const orb_cert_t c, const fmpq_poly_t P0,
                               const fmpq_poly_t P1, const fmpq_poly_t DD,
                               const fmpq_poly_t Q, const fmpq_poly_t R,
                               const arb_t a, const arb_t b, slong prec);
/* Adds the ball "T" to st and decides it as a period: proven (returns 1,
   the reason left to the caller) when the integration reported success
   (status ARB_CALC_SUCCESS) and T is finite, > 0 and known to the digits
   of c; else not proven with the reason set (returns 0). */
int orb_cert_period_verdict(orb_cert_stmt_struct * st, const arb_t T,
                            int status, const orb_cert_t c, slong prec);
/* Statement 5 on a plane gamma3 = c0 + c1*gamma1 when 2D(U + h) is odd
   in gamma2 at the point (certify_curve_odd.c): gamma1dot^2 = G+ on
   gamma2 > 0 and G- on gamma2 < 0, the motion round the orbit between
   the roots a < b of gamma2^2, T = int_a^b dgamma1 (G+^(-1/2) + G-^(-1/2)).
   Returns 0 when it does not apply (st untouched), else 1 with st set:
   proven only with the ball "T" containing that period. */
int orb_cert_curve_period_odd(orb_cert_stmt_struct * st, orb_cert_t c,
                              const orb_derived_t d);
/* Sets r to the univariate polynomial in gamma1 of p (full_ctx, free of
   gamma2) at the point of c (certify_motion.c). */
void orb_cert_univ(fmpq_poly_t r, const fmpq_mpoly_t p, const orb_cert_t c,
                   const orb_derived_t d);
/* Returns 1 if den is proven positive at q and without a real root in
   the hull of the balls a, b (so positive on it), 0 if not shown. */
int orb_cert_poly_positive(const fmpq_poly_t den, const arb_t a,
                           const arb_t b, const fmpq_t q, slong prec);

/* Algebraic points (certify_alg*.c).  orb_cert_alg_mark records the
   items NAME=~VALUE of list in c->alg (allocated here when there is one)
   and blanks their '~' in out (a copy of list) so that the values read
   as numbers; returns 1 after printing a problem (job, column). */
int orb_cert_alg_mark(orb_cert_t c, char * out, const char * list,
                      const orb_polysys_t S, const char * job);
/* Asks for the algebraic point of b (c->alg, every triangular unknown
   approximate) before orb_cert_point, whose values are then the hints. */
void orb_cert_alg_request(orb_cert_t c, const orb_branch_t b,
                          const orb_polysys_t S);
/* Builds the point of c->alg on b once c->point holds the free values:
   each triangular relation solved by Arb root isolation, the root nearest
   the value given taken when it is proven nearest, the dependents as
   balls.  Returns 0 (c->point_ok = 0 with point_why if a denominator is
   not shown nonzero), or 1 after printing why the inputs give no such
   point (job; nothing is printed when job is NULL). */
int orb_cert_alg_point(orb_cert_t c, const orb_branch_t b,
                       const orb_derived_t d, const char * job);
void orb_cert_alg_free(orb_cert_alg_struct * a);
/* Allocates c->alg for the unknowns of S (nothing approximate yet),
   unless it is set. */
void orb_cert_alg_alloc(orb_cert_t c, const orb_polysys_t S);
/* Sets r to p (in ctx, nu unknowns) with every unknown but v replaced by
   its ball x[i], as a polynomial in v; unknowns without a ball yet
   (known[i] = 0) must not occur.  Returns 0 if one does. */
int orb_cert_specialise_ball(arb_poly_t r, const fmpq_mpoly_t p, slong v,
                             arb_srcptr x, const int * known, slong nu,
                             const fmpq_mpoly_ctx_t ctx, slong prec);
/* Isolates the deg roots of the real polynomial P (ball coefficients,
   every real polynomial in them) into r: returns 0 when the leading
   coefficient excludes 0 and Arb isolated them all, each disc holding
   exactly one root, the real ones (a disc meeting the axis whose mirror
   image meets no other) with imaginary part exactly 0 and the others
   with one excluding 0; 1 otherwise. */
int orb_cert_ball_roots(acb_ptr r, const arb_poly_t P, slong prec);
/* Sets r to p (in ctx, whose first unknowns are the system's) with the
   exact values of the point's rational unknowns put in. */
void orb_cert_alg_put_free(fmpq_mpoly_t r, const orb_cert_alg_struct * a,
                           const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx);
/* Returns 1 if p (in ctx, whose first unknowns are the system's; other
   variables such as gamma1 are kept as they are) vanishes at the point
   of a exactly: the free values put in, the relations x = N/D
   substituted (times D^deg), and the pseudo-remainder by the triangular
   relations (last solved first) is 0.  The denominators and initials
   are nonzero at the point (checked when it was built), so a 0 proves
   it; a 1 is never returned otherwise.  0 means "not shown zero". */
int orb_cert_alg_zero(orb_cert_alg_struct * a, const fmpq_mpoly_t p,
                      const fmpq_mpoly_ctx_t ctx);
/* Returns 1 if p (as orb_cert_alg_zero) is shown to vanish at the point:
   its reduction r is 0 (orb_cert_alg_zero), or with T the last triangular
   relation
   whose unknown r involves, g = gcd(r, T) of positive degree in it and
   h = T/g, a ball of h excluding 0 there proves g, so r and p, zero
   (T = g h vanishes at the point); or with I^e T = Q r + rem (pseudo-
   division in that unknown), rem reducing to 0 and a ball of Q excluding
   0 there (r a factor of T over the values before it).  0 means "not
   shown". */
int orb_cert_alg_zero_gcd(orb_cert_alg_struct * a, const fmpq_mpoly_t p,
                          const fmpq_mpoly_ctx_t ctx);
/* Sets r to that reduction of p (r = 0 proves p = 0 at the point; r is p
   times a nonzero number there otherwise). */
void orb_cert_alg_reduce(fmpq_mpoly_t r, orb_cert_alg_struct * a,
                         const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx);
/* Sets N to the norm of p at the point: the reduction of p, then its
   resultant with each triangular relation in its unknown (last solved
   first), free of the unknowns; every root of p at the point (in the
   variables left, gamma1) is a root of N, with at most N's multiplicity.
   Returns 1, or 0 if a resultant failed or N is 0. */
int orb_cert_alg_norm(fmpq_mpoly_t N, orb_cert_alg_struct * a,
                      const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx);
/* The text of unknown i of the point of c in a certificate: its exact
   rational value, or for an algebraic point "the real root of T nearest
   V" (triangular) and "from the relations" (dependent). */
char * orb_cert_point_str(const orb_cert_t c, slong i);
/* Statements 2, 3 and 6 at an algebraic point (certify_alg_stmt.c). */
void orb_cert_alg_equations(orb_cert_t c, const orb_derived_t d);
void orb_cert_alg_nonzero(orb_cert_t c, const orb_derived_t d,
                          const orb_branch_t b);
/* Returns 1 if the real algebraic point of b whose free unknowns are
   vals and whose triangular unknowns are the real roots of their
   relations nearest vals (as certify --set NAME=~VALUE) is proven,
   exactly, to lie where a nonzero condition vanishes or where (5) is
   undefined on the orbit (statement 3 disproven there), with the reason
   in name (len bytes; NULL for none); 0 when that is not shown or no such
   point is built (nothing is printed).  With fibre set only the
   conditions in the triangular unknowns alone are tried, the name of the
   one shown zero in name: then every point of b with those values of the
   triangular unknowns is excluded, whatever the free values. */
int orb_cert_alg_degenerate(char * name, size_t len, const fmpq * vals,
                            const orb_branch_t b, const orb_derived_t d,
                            int fibre);
void orb_cert_alg_direct(orb_cert_t c, const orb_polysys_t D);
/* Statement 5 on gamma3 = g(gamma1) at an algebraic point
   (certify_alg_period.c): gamma1dot^2 = num/den built in the point's
   unknowns and gamma1, each coefficient an exact zero or a ball
   excluding 0, the roots of num isolated by Arb; proven as
   orb_cert_curve_period is. */
void orb_cert_alg_period(orb_cert_t c, const orb_derived_t d);

/* The integrand of a period T = pi int_{-1}^{1} du/sqrt(H(x(u))), x(u) =
   m + h sin(pi u/2), H = lc prod (x - r)^mult over the nr roots r / den
   (certify_curve_period.c). */
typedef struct
{
    arb_t m, h, lc;
    acb_ptr r;
    slong * mult;
    slong nr;
    arb_poly_t den;
}
orb_cert_period_fn_struct;
/* Sets T to that integral (Arb's rigorous Gauss-Legendre at prec);
   returns the status of acb_calc_integrate. */
int orb_cert_period_integral(arb_t T, orb_cert_period_fn_struct * p,
                             slong prec);

/* Sets name to the name of nonzero condition i of statement 3 (those of
   b first, then those of S) and returns it. */
const fmpq_mpoly_struct * orb_cert_condition(char * name, size_t len,
                                              slong i, const orb_branch_t b,
                                              const orb_polysys_t S);

/* Sets T = int_a^b (G+^(-1/2) + G-^(-1/2)) dgamma1 for 2D(U + h) odd in
   gamma2 on a plane (certify_curve_odd.c): gamma2^2 = lr (x - a)(b - x),
   G+- = gamma2^2 (P0 +- gamma2 P1)/DD, as (pi/2) int_{-1}^{1} (H+^(-1/2)
   + H-^(-1/2)) du, x = (a + b)/2 + (b - a)/2 sin(pi u/2), by Arb's
   rigorous Gauss-Legendre at prec; returns the status of
   acb_calc_integrate. */
int orb_cert_odd_integral(arb_t T, const arb_t a, const arb_t b,
                          const arb_t lr, const arb_poly_t P0,
                          const arb_poly_t P1, const arb_poly_t DD,
                          slong prec);

/* Statements, each setting c->st[k] (certify*.c). */
void orb_cert_stmt_system(orb_cert_t c, const orb_derived_t d,
                          const orb_branch_t b);
void orb_cert_stmt_equations(orb_cert_t c, const orb_derived_t d);
void orb_cert_stmt_nonzero(orb_cert_t c, const orb_derived_t d,
                           const orb_branch_t b);
void orb_cert_stmt_motion(orb_cert_t c, const orb_derived_t d);
/* Returns 1 if, at the rational point of c on the circle gamma3 = c, the
   circle's forms of statements 4 to 6 apply: 2D(U + h) and lambda1 even in
   gamma2 there and gamma1dot^2 = (1 - c^2 - gamma1^2) W0/L0 a quartic
   over a constant (or c^2 >= 1, or W0 or L0 zero: the circle's
   disproofs); 0 when the plane gamma3 = c + 0 gamma1's forms are used
   instead (exact, independent of the precision). */
int orb_cert_circle_forms(orb_cert_t c, const orb_derived_t d);
void orb_cert_stmt_period(orb_cert_t c);
void orb_cert_stmt_orbit(orb_cert_t c, const orb_model_t m,
                         const orb_derived_t d);

/* Box mode (c->box set, certify_box*.c).  orb_cert_box_prepare sets the
   balls of every unknown over the box and checks the relations'
   denominators; the statements 2, 3, 4 call their box versions. */
void orb_cert_box_prepare(orb_cert_t c, const orb_derived_t d,
                          const orb_branch_t b);
void orb_cert_box_equations(orb_cert_t c, const orb_derived_t d,
                            const orb_branch_t b);
void orb_cert_box_nonzero(orb_cert_t c, const orb_derived_t d,
                          const orb_branch_t b);
void orb_cert_box_motion(orb_cert_t c, const orb_derived_t d,
                         const orb_branch_t b);
/* Sets res to a ball containing p (in ctx: the unknowns first, perhaps
   gamma1, gamma2) at every point of the box: the naive ball intersected
   with the mean value form about the midpoint. */
void orb_cert_box_eval(arb_t res, const fmpq_mpoly_t p, const orb_cert_t c,
                       const fmpq_mpoly_ctx_t ctx, slong prec);
/* A polynomial in gamma1 whose coefficients are polynomials in the box
   unknowns, for evaluation over the box (certify_box_roots.c). */
typedef struct
{
    slong n, nv;            /* degree; box unknowns */
    arb_ptr cm, cb;         /* coefficients at the midpoint, over the box */
    arb_ptr db;             /* their derivatives in box unknown j over the
                               box: db[j (n + 1) + k] */
    arb_ptr w;              /* x_j - m_j over the box */
}
orb_cert_bpoly_struct;
typedef orb_cert_bpoly_struct orb_cert_bpoly_t[1];

/* Sets p from P (full_ctx, in the box unknowns and gamma1) at prec. */
void orb_cert_bpoly_init(orb_cert_bpoly_t p, const fmpq_mpoly_t P,
                         const orb_cert_t c, const orb_derived_t d,
                         slong prec);
void orb_cert_bpoly_clear(orb_cert_bpoly_t p);
/* Sets res to a ball containing p (deriv = 0) or dp/dgamma1 (deriv = 1)
   at the exact point z for every point of the box. */
void orb_cert_bpoly_eval(acb_t res, const orb_cert_bpoly_t p, const acb_t z,
                         int deriv, slong prec);
/* Encloses the roots of p for every point of the box (degree n, leading
   coefficient's ball excluding 0): a return value of 1 guarantees that,
   at every point of the box, p has exactly *nreal real roots, all
   simple, the i-th in the real ball roots[i] (increasing, imaginary part
   exactly 0), and its other n - *nreal roots non-real, one in each of
   roots[*nreal..n) (disjoint boxes off the real axis).  0: not proven
   (roots are set only on 1). */
int orb_cert_box_roots(acb_ptr roots, slong * nreal,
                       const orb_cert_bpoly_t p, slong prec);
/* Sets res to a ball containing -(dp/dx_j)/(dp/dgamma1) at z (a ball)
   for every point of the box, box unknown j: the derivative of a simple
   root of p in z by x_j; returns 0 if dp/dgamma1 is not shown nonzero. */
int orb_cert_bpoly_droot(acb_t res, const orb_cert_bpoly_t p, const acb_t z,
                         slong j, slong prec);
/* Encloses the roots of (s2 - gamma1^2) W for every point of the box
   (s2 = 1 - c^2 over it): -sqrt(s2), sqrt(s2) and those of W
   (orb_cert_box_roots), all disjoint; a return value of 1 guarantees
   roots and *nreal as orb_cert_box_roots. */
int orb_cert_box_all_roots(acb_ptr roots, slong * nreal,
                           const orb_cert_bpoly_t W, const arb_t s2,
                           slong prec);
/* Sets c->box->mroots (the roots at the midpoint) and droots (their
   derivatives over the box, -(dW/dx_j)/W' or dS2/dx_j / (2 root)), and
   narrows c->roots by the mean value form; statement 5 then narrows m
   and g.  Leaves mroots or droots NULL where not shown. */
void orb_cert_box_root_motion(orb_cert_t c, const fmpq_mpoly_t S2,
                              const orb_cert_bpoly_t w, const arb_t s2,
                              const orb_derived_t d);
/* Narrows the balls m and g of statement 5 over the box by the mean value
   form about the midpoint (certify_box_period.c): both keep containing
   m and g at every point of the box. */
void orb_cert_box_modulus(arb_t m, arb_t g, const orb_cert_t c, slong prec);
/* Returns 1 if every polynomial of the ball polynomial p is positive on
   the hull of the balls a < b (evaluated on it and on 64 pieces), 0 if
   not shown. */
int orb_cert_box_positive(const arb_poly_t p, const arb_t a, const arb_t b,
                          slong prec);
/* Sets P, D (in full_ctx, p too) with p = P/D at every point of the box
   where D != 0, P and D polynomials in the box unknowns (and gamma1,
   gamma2): the other free unknowns set to their values, the relations x
   = n/d substituted, each d^deg_x into D (exact; D = 1 if constant). */
void orb_cert_box_subst(fmpq_mpoly_t P, fmpq_mpoly_t D,
                        const fmpq_mpoly_t p, const orb_cert_t c,
                        const orb_derived_t d, const orb_branch_t b);
/* Sets r to the polynomial in gamma1 of P/D (full_ctx; P free of gamma2,
   D of gamma1 and gamma2, the ball D over the box), its coefficients
   balls over the box. */
void orb_cert_box_univ(arb_poly_t r, const fmpq_mpoly_t P, const arb_t D,
                       const orb_cert_t c, const orb_derived_t d,
                       slong prec);
/* Sets r to p evaluated exactly at vals (one value per variable of
   ctx, nvars of them). */
void orb_cert_eval_exact(fmpq_t r, const fmpq_mpoly_t p, const fmpq * vals,
                         slong nvars, const fmpq_mpoly_ctx_t ctx);

/* Sets res[0..3] to the residual of the three Euler equations of (1)
   and of energy - h along the orbit on the circle (certify_residual.c),
   in gamma1, gamma2, v = gamma1dot and the parameters m2 leaves unknown
   (and c if cvary); G is c->Gnum/c->Gden, or c->box->gtext over a box.
   Returns 0, or 1 with b->msg set. */
int orb_cert_residual(sym_expr res[4], const orb_model_t m2,
                      const orb_cert_t c, int cvary, xb_t b);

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
