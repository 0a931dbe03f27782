/*
    system_sym.h: the turns by pi about the principal axes and time
    reversal as proven symmetries of a coefficient system (system_sym.c),
    and their action on polynomials and branches.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef SYSTEM_SYM_H
#define SYSTEM_SYM_H

#include "derive.h"
#include "solve.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ORB_SYM_MAX 8

/* G->n sign changes x -> eps x of the unknowns of a system, the identity
   first, each with its name ("" for the identity). */
typedef struct
{
    slong n, nvars;
    int * eps[ORB_SYM_MAX];
    char name[ORB_SYM_MAX][80];
}
orb_sym_struct;
typedef orb_sym_struct orb_sym_t[1];

/* Sets G to those of the 8 products of a turn by pi about a principal
   axis and time reversal that are proven symmetries of S (d->sys or
   d->circ, derived from m): the given values keep their sign, the ansatz
   maps onto itself, and every equation and nonzero condition of S maps
   to plus or minus one of them, all checked exactly. */
void orb_sym_init(orb_sym_t G, const orb_derived_t d, const orb_model_t m,
                  const orb_polysys_t S);
void orb_sym_clear(orb_sym_t G);

/* Sets r = p(eps_1 x_1, ..., eps_n x_n) (eps_i = +-1). */
void orb_poly_sign_image(fmpq_mpoly_t r, const fmpq_mpoly_t p,
                         const int * eps, const fmpq_mpoly_ctx_t ctx);

/* Sets out (initialised) to the image {eps x : x in b} of b. */
void orb_branch_sign_image(orb_branch_t out, const orb_branch_t b,
                           const int * eps, const fmpq_mpoly_ctx_t ctx);

#ifdef __cplusplus
}
#endif

#endif
