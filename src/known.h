/*
    known.h: classical solutions as ground truth (data/known/NAME.txt, format
    in doc/known.md), and their exact comparison with the branches of a
    coefficient system.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef KNOWN_H
#define KNOWN_H

#include "derive.h"
#include "solve.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One known solution as read from its file.  Text fields are malloc'ed
   (NULL when absent). */
typedef struct
{
    char * path;
    char * name, * title, * source, * model, * ansatz, * set, * convention,
         * orbit, * needs, * note;
    int expect;                 /* ORB_MATCH_* the golden test asserts for
                                   exactly one branch (expect = ...) */
    int circulating;            /* case = circulating (else generic) */
    slong nconst;               /* the constants of the ansatz */
    char ** consts;
    slong nparam;               /* family parameters (param = a, b) */
    char ** param;
    slong nrel;                 /* relations NAME = EXPR, in file order */
    char ** rel_lhs, ** rel_rhs;
    slong * rel_line;
}
orb_known_struct;
typedef orb_known_struct orb_known_t[1];

void orb_known_init(orb_known_t k);
void orb_known_clear(orb_known_t k);

/* Reads the known-solution file path into k (initialised, empty).  Errors
   name "path:line:column: reason": an unknown or repeated key, a missing
   '=', a malformed value, a relation whose left side is neither a parameter
   of doc/models.md nor a constant of the ansatz (given before it) or whose right side does not parse or uses a name that
   is neither a parameter nor a family parameter, a missing required key
   (name, source, model, ansatz, case, relation).  Returns 0, or 1 with
   err set. */
int orb_known_read(orb_known_t k, const char * path, orb_err_t err);

/* Sets m and a (initialised) to the model and ansatz of k: its model
   file (relative to root unless absolute; root may be NULL), its ansatz,
   its set list (orb_ansatz_set_list), then every relation whose right
   side is a constant once the values known so far are substituted (B = A
   with A given), repeated until nothing changes; finally orb_ansatz_bind.
   Returns 0, or 1 with err set. */
int orb_known_model(orb_model_t m, orb_ansatz_t a, const orb_known_t k,
                    const char * root, orb_err_t err);

#define ORB_MATCH_NONE      0   /* the branch is not shown to match */
#define ORB_MATCH_EQUAL     1   /* family in branch, same dimension */
#define ORB_MATCH_SUBFAMILY 2   /* family in branch, smaller dimension */
#define ORB_MATCH_INSIDE    3   /* branch satisfies every relation */

/* The result of comparing k with the branches of one system. */
typedef struct
{
    int parametrised;       /* the relations solve the system exactly */
    int sign;               /* circulating: the sign of S used (+1, -1) */
    slong dim;              /* dimension of the family (-1 unknown) */
    char why[512];          /* why nothing matched or what was not done */
    slong nb;
    int * kind;             /* per branch, ORB_MATCH_* */
}
orb_known_match_struct;
typedef orb_known_match_struct orb_known_match_t[1];

void orb_known_match_init(orb_known_match_t r);
void orb_known_match_clear(orb_known_match_t r);

/* Compares k with the branches of res, the solution of S (d->sys, or
   d->circ for a circulating k) derived from m.  Exact throughout: the
   relations of k, with the values of m substituted, are substituted into
   the equations of S (r->parametrised: the family solves S) and into the
   relations, triangular relations and nonzero conditions of each branch
   (EQUAL or SUBFAMILY: the generic member of the family lies in the
   branch, dimension compared by the exact rank of the Jacobian at a
   random rational point from rs); when the relations use no family
   parameter, each is substituted by the branch instead (INSIDE: the
   branch satisfies them).  For the circulating system the coefficients
   of S are computed on the family as the square root of lambda1 W (both
   signs tried).  Returns 0, or 1 with err set (a relation that does not
   fit m: a given value it contradicts, a name m knows nothing of). */
int orb_known_match(orb_known_match_t r, const orb_known_t k,
                    const orb_derived_t d, const orb_model_t m,
                    const orb_ansatz_t a,
                    const orb_polysys_t S, const orb_solve_result_t res,
                    orb_rand_t rs, orb_err_t err);

/* Sets vals[0..d->sys->nvars) to a random rational member of the family
   of k (free names and family parameters small rationals from rs, |c| <=
   1/2), the values of m substituted.  Returns 0, or 1 with err set. */
int orb_known_point(fmpq * vals, const orb_known_t k, const orb_derived_t d,
                    const orb_model_t m, const orb_ansatz_t a, const orb_polysys_t S,
                    orb_rand_t rs, orb_err_t err);

/* Returns a short word for a match kind ("equal", ...). */
const char * orb_known_match_word(int kind);

#ifdef __cplusplus
}
#endif

#endif
