/*
    polysys.h: polynomial systems over Q in named unknowns, as the
    coefficient systems of an ansatz are handed to the solver, and the
    branches the solver returns.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef POLYSYS_H
#define POLYSYS_H

#include "orbital_libs.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A system  eqs[i] = 0 (all i),  nonzero[j] != 0 (all j)  in the unknowns
   names[0..nvars-1], which are the variables of ctx in that order (ctx is
   ORD_LEX unless created otherwise).  Each equation and condition carries a
   short text saying where it came from (e.g. "P0, gamma1^4", "D"). */
typedef struct
{
    slong nvars;
    char ** names;
    fmpq_mpoly_ctx_t ctx;
    slong neqs, eqs_alloc;
    fmpq_mpoly_struct * eqs;
    char ** eq_origin;
    slong nnonzero, nonzero_alloc;
    fmpq_mpoly_struct * nonzero;
    char ** nonzero_origin;
}
orb_polysys_struct;
typedef orb_polysys_struct orb_polysys_t[1];

/* Initialises S with no equations in the nvars unknowns names[] (copied). */
void orb_polysys_init(orb_polysys_t S, slong nvars,
                      const char * const * names);
void orb_polysys_clear(orb_polysys_t S);
/* Appends the equation p = 0 (copied) with its origin text. */
void orb_polysys_add_eq(orb_polysys_t S, const fmpq_mpoly_t p,
                        const char * origin);
/* Appends the condition p != 0 (copied) with its origin text. */
void orb_polysys_add_nonzero(orb_polysys_t S, const fmpq_mpoly_t p,
                             const char * origin);
/* Returns the index of the unknown called name, or -1. */
slong orb_polysys_var(const orb_polysys_t S, const char * name);

#ifdef __cplusplus
}
#endif

#endif
