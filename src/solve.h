/*
    solve.h: exact decomposition of a polynomial system over Q (equations
    = 0, conditions != 0) into branches by case splitting.  No solution is
    lost: every split below covers all solutions of its parent.

    A branch is

      - relations  x_i = num_i / den_i  for the dependent unknowns, in
        solving order, stored fully back-substituted: num_i and den_i only
        involve non-dependent unknowns;
      - triangular relations  T_1 = 0, ..., T_t = 0 , T_j with main
        unknown y_j; the set is proper: y_j does not occur in T_k for k < j,
        and the leading coefficient (initial) of T_j in y_j is recorded
        nonzero;
      - nonzero conditions, kept as distinct monic irreducible factors in
        the non-dependent unknowns (every den_i and every initial is a
        product of them);
      - the remaining equations (none once the branch is closed).

    The free unknowns are the non-dependent ones (main unknowns of the
    triangular relations included); the dimension is their number minus
    the number of triangular relations.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef SOLVE_H
#define SOLVE_H

#include <stdio.h>
#include "polysys.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A growable list of polynomials (all in one context). */
typedef struct
{
    fmpq_mpoly_struct * p;
    slong len, alloc;
}
orb_solve_pvec_struct;
typedef orb_solve_pvec_struct orb_solve_pvec_t[1];

/* Sets v to the empty list. */
void orb_solve_pvec_init(orb_solve_pvec_t v);
void orb_solve_pvec_clear(orb_solve_pvec_t v, const fmpq_mpoly_ctx_t ctx);
/* Appends a copy of p. */
void orb_solve_pvec_push(orb_solve_pvec_t v, const fmpq_mpoly_t p,
                         const fmpq_mpoly_ctx_t ctx);
/* Removes entry i, keeping the order of the others. */
void orb_solve_pvec_remove(orb_solve_pvec_t v, slong i,
                           const fmpq_mpoly_ctx_t ctx);
/* Sets v to a copy of w. */
void orb_solve_pvec_set(orb_solve_pvec_t v, const orb_solve_pvec_t w,
                        const fmpq_mpoly_ctx_t ctx);

/* Sets out to the distinct monic irreducible non-constant factors of p
   (p nonzero), in FLINT's order.  While a factor cache is started for
   ctx, results are remembered and reused (checked by exact equality). */
void orb_solve_factors(orb_solve_pvec_t out, const fmpq_mpoly_t p,
                       const fmpq_mpoly_ctx_t ctx);
/* Starts or stops the cache of orb_solve_factors for ctx; starts nest
   (an inner start keeps the outer cache, for the outer context only, and
   the matching stop leaves it), a stop with none started does nothing.
   orb_solve starts one for its run and stops it. */
void orb_solve_factor_cache_start(const fmpq_mpoly_ctx_t ctx);
void orb_solve_factor_cache_stop(void);

typedef struct
{
    slong nvars;
    slong nrel;                 /* relations x_{rel_var[i]} = num/den */
    slong * rel_var;
    orb_solve_pvec_t rel_num, rel_den;
    slong * tri_var;            /* main unknown of tri.p[j] */
    orb_solve_pvec_t tri;
    orb_solve_pvec_t nz;        /* monic irreducible nonzero factors */
    orb_solve_pvec_t eqs;       /* remaining equations */
    int open;                   /* 1 if not solved to the end */
    char id[17];                /* hex hash of the canonical text */
    char limit_of[17];          /* id of a branch whose closure holds this
                                   one, shown by an arc only (see
                                   solve_arc.c), or "" */
}
orb_branch_struct;
typedef orb_branch_struct orb_branch_t[1];

/* Sets b to the branch with no relations, conditions or equations. */
void orb_branch_init(orb_branch_t b, slong nvars);
void orb_branch_clear(orb_branch_t b, const fmpq_mpoly_ctx_t ctx);
/* Sets b to a copy of c (b initialised). */
void orb_branch_set(orb_branch_t b, const orb_branch_t c,
                    const fmpq_mpoly_ctx_t ctx);
/* Returns 1 if x is a dependent unknown of b. */
int orb_branch_is_dependent(const orb_branch_t b, slong x);
/* Returns 1 if x occurs in a triangular relation of b. */
int orb_branch_in_tri(const orb_branch_t b, slong x,
                      const fmpq_mpoly_ctx_t ctx);
/* Returns the index of the relation of x in b, or -1. */
slong orb_branch_rel_index(const orb_branch_t b, slong x);
/* Returns the dimension (free unknowns minus triangular relations). */
slong orb_branch_dim(const orb_branch_t b);
/* Records p != 0 by its irreducible factors; returns 0 if p is zero (the
   branch is then empty), 1 otherwise. */
int orb_branch_add_nonzero(orb_branch_t b, const fmpq_mpoly_t p,
                           const fmpq_mpoly_ctx_t ctx);
/* Returns 1 if p is a nonzero constant or a product of recorded nonzero
   factors (so p != 0 on b), 0 otherwise. */
int orb_branch_known_nonzero(const orb_branch_t b, const fmpq_mpoly_t p,
                             const fmpq_mpoly_ctx_t ctx);
/* Returns the index of the triangular relation of b with main unknown x,
   or -1. */
slong orb_branch_tri_index(const orb_branch_t b, slong x);
/* Returns the only unknown of p, or -1 if p has none or several; deg
   (room for the number of variables) receives the degrees of p. */
slong orb_solve_single_var(const fmpq_mpoly_t p, slong * deg,
                          const fmpq_mpoly_ctx_t ctx);
/* Returns 1 if b has a triangular relation in x alone. */
int orb_branch_tri_univariate(const orb_branch_t b, slong x,
                              const fmpq_mpoly_ctx_t ctx);
/* Returns 1 if p involves only main unknowns of triangular relations of
   b and is shown nonzero at every point of b: its resultants with the
   triangular relations (last first) end in a known nonzero polynomial.
   0 means unknown. */
int orb_branch_tri_nonzero(const orb_branch_t b, const fmpq_mpoly_t p,
                           const fmpq_mpoly_ctx_t ctx);
/* Sets r to p (nonzero) with every recorded nonzero factor of b divided
   out as often as it divides: p = r times a product of recorded nonzero
   factors, and none of them divides r. */
void orb_branch_strip_nonzero(fmpq_mpoly_t r, const fmpq_mpoly_t p,
                              const orb_branch_t b,
                              const fmpq_mpoly_ctx_t ctx);
/* Cancels the common factors of n/d (d nonzero) and makes d monic: the
   recorded nonzero factors of b by trial division, then, unless d was a
   product of them, the gcd of what is left. */
void orb_branch_cancel_fraction(fmpq_mpoly_t n, fmpq_mpoly_t d,
                                const orb_branch_t b,
                                const fmpq_mpoly_ctx_t ctx);
/* Adds the relation x = n/d (d a product of recorded nonzero factors, n,
   d free of dependent unknowns) and substitutes it everywhere in b;
   triangular relations involving x become equations again.  Returns 0 if
   a nonzero condition became zero (b is then empty), 1 otherwise. */
int orb_branch_substitute(orb_branch_t b, slong x, const fmpq_mpoly_t n,
                          const fmpq_mpoly_t d, const fmpq_mpoly_ctx_t ctx);

/* Sets r = f(x = n/d) * d^deg_x(f). */
void orb_solve_subst(fmpq_mpoly_t r, const fmpq_mpoly_t f, slong x,
                     const fmpq_mpoly_t n, const fmpq_mpoly_t d,
                     const fmpq_mpoly_ctx_t ctx);
/* Sets r = I^k f - q t with I the initial of t in x, deg_x r < deg_x t
   (r = f if t is free of x), not scaled; returns k >= 0 (0 when I is a
   number: r is then the remainder). */
slong orb_solve_prem_count(fmpq_mpoly_t r, const fmpq_mpoly_t f,
                           const fmpq_mpoly_t t, slong x,
                           const fmpq_mpoly_ctx_t ctx);
/* Sets r to a pseudo-remainder of f by t in x: r = I^k f - q t with I the
   initial of t in x, k >= 0, deg_x r < deg_x t; r is made monic. */
void orb_solve_prem(fmpq_mpoly_t r, const fmpq_mpoly_t f,
                    const fmpq_mpoly_t t, slong x,
                    const fmpq_mpoly_ctx_t ctx);
/* Sets r to f pseudo-reduced by the triangular relations of b (last
   first); r = 0 implies f = 0 on b. */
void orb_branch_reduce(fmpq_mpoly_t r, const fmpq_mpoly_t f,
                       const orb_branch_t b, const fmpq_mpoly_ctx_t ctx);

/* Reduces every relation x = N/D of b whose N or D reaches the degree
   of a triangular relation in its main unknown: N, D become N', D' with
   N'/D' = N/D at every point of b and lower degrees; the factors of D'
   are recorded nonzero.  Returns 0 if b is shown empty, 1 otherwise. */
int orb_branch_reduce_relations(orb_branch_t b, const fmpq_mpoly_ctx_t ctx);

#define ORB_NORM_DEAD 0
#define ORB_NORM_OK 1
#define ORB_NORM_SPLIT 2
/* Normalises the equations of b (reduction by the triangular relations,
   nonzero factors and content removed, duplicates dropped, sorted).
   Returns ORB_NORM_DEAD if b is empty, ORB_NORM_SPLIT if an equation has
   several distinct irreducible factors (then removed from b->eqs, its
   factors in fac), ORB_NORM_OK otherwise. */
int orb_solve_normalise(orb_branch_t b, orb_solve_pvec_t fac,
                        const fmpq_mpoly_ctx_t ctx);

/* If two polynomials of b (equations or triangular relations) involve
   the same two unknowns x, y only, neither with a triangular relation in
   itself alone, appends their resultant in x (y having no triangular
   relation) to the equations of b and returns 1; else returns 0.  The
   resultant lies in the ideal of the two, so the solutions stay. */
int orb_solve_add_eliminant(orb_branch_t b, const fmpq_mpoly_ctx_t ctx);

#define ORB_STEP_ALIVE 1
#define ORB_STEP_ALT 2
/* Performs one elimination step on the normalised b (which has equations,
   each irreducible): a linear step x = -b/a or a new triangular relation.
   If the step needs the case split  c = 0 | c != 0  the case c = 0 is
   written to alt (initialised) and ORB_STEP_ALT is set in the return
   value; ORB_STEP_ALIVE is set if b itself is not empty. */
int orb_solve_step(orb_branch_t b, orb_branch_t alt,
                   const fmpq_mpoly_ctx_t ctx);

/* How orb_solve removes redundant branches. */
#define ORB_CONTAIN_CLOSURE 0   /* drop X lying in the closure of Y */
#define ORB_CONTAIN_SET 1       /* drop X lying generically in Y itself */
#define ORB_CONTAIN_NONE 2      /* keep every closed branch */

#define ORB_SOLVE_COMPLETE 0
#define ORB_SOLVE_INCOMPLETE 1  /* a limit was hit; open branches remain */

typedef struct
{
    slong max_branches;         /* open plus closed; default 10000 */
    slong max_steps;            /* default 100000 */
    int containment;            /* default ORB_CONTAIN_CLOSURE */
    slong threads;              /* workers; orb_solve_default_threads() */
    double max_seconds;         /* wall time, checked between steps;
                                   0 (the default): no limit */
    FILE * progress;            /* steps, open and closed branches once a
                                   second (and at the end of a run of more
                                   than a second); default NULL */
}
orb_solve_opts_struct;
typedef orb_solve_opts_struct orb_solve_opts_t[1];

#define ORB_SOLVE_MAX_THREADS 64

/* Sets opts to the defaults. */
void orb_solve_opts_init(orb_solve_opts_t opts);
/* The number of workers by default: ORBITAL_THREADS if it is an integer
   from 1 to ORB_SOLVE_MAX_THREADS, else the number of online processors
   (at most ORB_SOLVE_MAX_THREADS). */
slong orb_solve_default_threads(void);
/* Sets *n and returns 1 if text is an integer from 1 to
   ORB_SOLVE_MAX_THREADS, else returns 0 (text may be NULL). */
int orb_solve_threads_parse(slong * n, const char * text);

typedef struct
{
    slong nvars;
    char ** names;
    fmpq_mpoly_ctx_t ctx;
    slong len, alloc;
    orb_branch_struct * b;      /* closed branches, then open ones */
    slong nopen;
    int status;
    slong steps;
    slong nredundant;           /* closed branches removed as redundant */
    slong nlimit;               /* closed branches with limit_of set */
    const char * limit;         /* the limit hit ("step limit", "branch
                                   limit", "time limit"), or NULL */
}
orb_solve_result_struct;
typedef orb_solve_result_struct orb_solve_result_t[1];

/* Sets res to an empty result for the unknowns of S. */
void orb_solve_result_init(orb_solve_result_t res, const orb_polysys_t S);
void orb_solve_result_clear(orb_solve_result_t res);

/* Sets res (initialised by orb_solve_result_init for S) to branches whose
   union is the solution set of S (up to the redundancy removal of
   opts->containment, which only drops subsets of the closure of the
   union); returns ORB_SOLVE_COMPLETE, or ORB_SOLVE_INCOMPLETE if a limit
   was hit (the unfinished branches are then kept, open, at the end).
   opts may be NULL for the defaults.  With opts->threads workers the
   branches and their order are those of a single worker, unless a limit
   is hit (then which branches are left open depends on the timing).
   Runs of orb_solve from two threads at once are not supported (they
   share the factor cache of orb_solve_factors); a solve inside a solve
   is. */
int orb_solve(orb_solve_result_t res, const orb_polysys_t S,
              const orb_solve_opts_t opts);

/* "complete", or "INCOMPLETE (step limit)", "(branch limit)" or "(time
   limit)" for a result's status and limit (a static string). */
const char * orb_solve_status_word(int status, const char * limit);

/* Returns 1 if every p[i] vanishes identically on b after substituting its
   relations and pseudo-reducing by its triangular relations, else 0. */
int orb_branch_check(const orb_branch_t b, const fmpq_mpoly_struct * p,
                     slong n, const fmpq_mpoly_ctx_t ctx);
/* Returns 1 if x is shown to lie in Y (mode ORB_CONTAIN_SET) or in the
   part U(Y) of its closure (ORB_CONTAIN_CLOSURE), ORB_CONTAIN_BY_ARC
   (mode ORB_CONTAIN_CLOSURE) if x is shown to lie in the closure of Y by
   an arc only; see solve_contain.c.  0 means unknown. */
#define ORB_CONTAIN_BY_ARC 2
int orb_branch_contained(const orb_branch_t x, const orb_branch_t y,
                         int mode, const fmpq_mpoly_ctx_t ctx);
/* Returns 1 if x is shown to lie in the closure of y by an arc of y
   ending at the generic point of x (the relations and triangular
   relations of y vanishing on x, the initials of y not); 0 means unknown.
   See solve_arc.c. */
int orb_branch_in_closure_by_arc(const orb_branch_t x, const orb_branch_t y,
                                 const fmpq_mpoly_ctx_t ctx);
/* Removes from the closed branches of res those contained in another one
   (mode as above), sorts them by dimension (largest first), number of
   conditions, then id, so the result does not depend on the order they
   came in; returns the number removed.  A branch shown in the closure of another
   by an arc only is kept, with limit_of set to that branch's id (it is
   made of limits of the other's points where a denominator of it
   vanishes, which the other's relations do not describe); res->nlimit
   counts them.  The checks of different branches run on up to threads
   threads; the result is the same for every number. */
slong orb_solve_remove_redundant(orb_solve_result_t res, int mode,
                                 slong threads);

/* Sets b->id from the canonical text of b. */
void orb_branch_set_id(orb_branch_t b, const char * const * names,
                       const fmpq_mpoly_ctx_t ctx);
/* Returns "x = expr" for relation i of b (free with free()). */
char * orb_branch_rel_str(const orb_branch_t b, slong i,
                          const char * const * names,
                          const fmpq_mpoly_ctx_t ctx);
/* Returns the canonical text of b: sorted relations, triangular relations
   and nonzero conditions (free with free()). */
char * orb_branch_canonical_str(const orb_branch_t b,
                                const char * const * names,
                                const fmpq_mpoly_ctx_t ctx);
/* Prints b (id, dimension, free unknowns, relations, triangular
   relations, nonzero conditions, open equations) to fp. */
void orb_branch_fprint(FILE * fp, const orb_branch_t b,
                       const char * const * names,
                       const fmpq_mpoly_ctx_t ctx);
/* Prints the status and every branch of res to fp. */
void orb_solve_result_fprint(FILE * fp, const orb_solve_result_t res);

#ifdef __cplusplus
}
#endif

#endif
