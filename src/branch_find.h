/*
    branch_find.h: a branch of the system of an ansatz (gamma3 = c by
    default) found by its id, and values for its free unknowns, as the
    eval and certify jobs take them.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef BRANCH_FIND_H
#define BRANCH_FIND_H

#include "derive.h"
#include "solve.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Sets m from --model FILE and --fix LIST (either may be NULL; LIST may
   also give ansatz constants) and the ansatz text (NULL: gamma3 = c; any
   ansatz of orb_ansatz_parse_poly), derives d (generic system), solves it into res and sets *b
   to the branch of res with the given id.  A return value of 0 guarantees
   that m, d and res are initialised (clear them) and *b points into res;
   otherwise a message prefixed by job was printed, nothing is left to
   clear, and the value is the exit code (2 bad input, 1 derivation
   failure). */
int orb_branch_find(orb_model_t m, orb_derived_t d, orb_solve_result_t res,
                    const orb_branch_struct ** b, const char * file,
                    const char * fix, const char * ansatz, const char * id,
                    const char * job);

/* orb_branch_find, for circulating = 1 a branch of the circulating
   system ((5) squared, on the circle the S form; d->sys is then that
   system, orb_derived_use_circulating). */
int orb_branch_find_sys(orb_model_t m, orb_derived_t d,
                        orb_solve_result_t res, const orb_branch_struct ** b,
                        const char * file, const char * fix,
                        const char * ansatz, const char * id,
                        int circulating, const char * job);

/* Declares in m (as orb_model_declare) every unknown of S that is not a
   parameter of m (the ansatz constants), so that orb_model_set_list
   reads values for them too. */
void orb_model_declare_constants(orb_model_t m, const orb_polysys_t S);

/* Parses "NAME=VALUE,..." (list; NAME a parameter or an ansatz constant)
   into values of the unknowns of S and
   checks that every free unknown of b got one.  A return value of 0
   guarantees that vals[i] holds the given value of every free unknown i
   and given[i] = 1 exactly for those; otherwise the problem (unknown or
   dependent name, missing value, malformed number) was printed with the
   prefix job. */
int orb_branch_values(fmpq * vals, int * given, const char * list,
                      const orb_polysys_t S, const orb_branch_t b,
                      const char * job);

#ifdef __cplusplus
}
#endif

#endif
