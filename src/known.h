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

/* A relabelling of the axes (frame = e3, -e2, e1): the source's axis i is
   sign[i] times the tool's axis perm[i] (0-based), a signed permutation;
   det is its determinant, +1 or -1.  doc/known.md gives the law by which
   each parameter name follows it. */
typedef struct
{
    int perm[3], sign[3], det;
}
orb_frame_struct;
typedef orb_frame_struct orb_frame_t[1];

/* Sets fr to the frame written in text ("e3, -e2, e1": three axes e1, e2,
   e3, each once, optionally signed, separated by commas or blanks).
   Returns 0, or 1 with err set and *col the 0-based offset in text of the
   offending token (a wrong count, a repeated axis, an unknown token). */
int orb_frame_parse(orb_frame_t fr, const char * text, size_t * col,
                    orb_err_t err);

/* Writes fr to buf (at most n bytes, n >= 16 is enough) as it is written
   in a file: "e3, -e2, e1". */
void orb_frame_get_str(char * buf, size_t n, const orb_frame_t fr);

/* Sets inv to the inverse of fr (aliasing allowed). */
void orb_frame_inverse(orb_frame_t inv, const orb_frame_t fr);

/* Returns the index j of the tool's parameter such that the source's
   parameter i is *sign times parameter j of the tool (orb_param_names):
   A, B, C permuted, s, k, K, J as vectors and symmetric tensors (k, K
   and f times det as well: omega is a pseudovector), h, c unchanged. */
int orb_frame_param(int * sign, int i, const orb_frame_t fr);

/* Sets *out (malloc'ed; free with free) to the expression text, written
   in the source's parameter names, rewritten exactly in the tool's (every
   parameter name replaced at once by orb_frame_param; other names kept).
   Returns 0, or 1 with err set (text does not parse). */
int orb_frame_map_expr(char ** out, const char * text, const orb_frame_t fr,
                       orb_err_t err);

/* Returns 0 if the model m (its V and l as written) is the same model in
   both labellings: V(gamma'; p') = V(gamma; p) and l_i(gamma'; p') = det
   sign[i] l_perm[i](gamma; p), with gamma'_i = sign[i] gamma_perm[i] and
   p' the source's parameters (orb_frame_param), checked exactly; else 1
   with err saying which part is not. */
int orb_frame_check_model(const orb_model_t m, const orb_frame_t fr,
                          orb_err_t err);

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
    int has_frame;              /* frame = ... given: the relations were */
    orb_frame_t frame;          /* written in the source's axes and are */
                                /* mapped on reading (orb_frame_map_expr) */
}
orb_known_struct;
typedef orb_known_struct orb_known_t[1];

void orb_known_init(orb_known_t k);
void orb_known_clear(orb_known_t k);

/* Reads the known-solution file path into k (initialised, empty).  Errors
   name "path:line:column: reason": an unknown or repeated key, a missing
   '=', a malformed value, a relation whose left side is neither a parameter
   of doc/models.md nor a constant of the ansatz (given before it) or whose right side does not parse or uses a name that
   is neither a parameter nor a family parameter, a malformed or repeated
   frame, a missing required key (name, source, model, ansatz, case,
   relation).  With a frame, every relation is then rewritten in the
   tool's axes: its left side by orb_frame_param (a sign moves to the
   right side), its right side by orb_frame_map_expr.  Returns 0, or 1
   with err set. */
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
   fit m: a given value it contradicts, a name m knows nothing of; a
   frame for a model that orb_frame_check_model refuses). */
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
