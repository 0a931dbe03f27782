/*
    derive_impl.h: internal functions shared by the files of the
    derivation (derive.c, derive_setup.c); not part of the interface.
*/
#ifndef DERIVE_IMPL_H
#define DERIVE_IMPL_H

#include "derive.h"
#include "expr_build.h"

/* Writes to names[] the unknowns of the derivation of a for m (the
   model's first, *nmodel of them, then the constants of a without a
   value); names must have room for ORB_NPARAMS_MAX + 9 + a->nconst
   entries.
   Returns their number. */
slong _orb_derive_unknown_names(const char ** names, slong * nmodel,
                                const orb_model_t m, const orb_ansatz_t a);
/* Returns 1 with err set if m gives a non-positive moment of inertia, or
   c with c^2 >= 1 while a uses c; else 0. */
int _orb_derive_check_values(const orb_model_t m, const orb_ansatz_t a,
                             orb_err_t err);
/* Sets *g, *g1, *g2 to g, g', g'' of a (known constants by value). */
void _orb_derive_ansatz_exprs(xb_t b, sym_expr * g, sym_expr * g1,
                              sym_expr * g2, const orb_model_t m,
                              const orb_ansatz_t a);
/* Initialises d for the nu unknowns names[] (names must have room for
   nu + 7 entries; on return names[nu], names[nu + 1] are gamma1, gamma2,
   and names[nu + 2] is gamma3 when square is nonzero: full_ctx then has
   the variable gamma3 last). */
void _orb_derived_init(orb_derived_struct * d, const char ** names,
                       slong nu, int square);
/* Adds to d an orbit condition (copied). */
void _orb_derived_add_orbit(orb_derived_t d, const char * name,
                            const fmpq_mpoly_t p);
/* Sets p to the polynomial of e in the variables vars of d->full_ctx;
   returns 0, or 1 with err set (what names e). */
int _orb_derive_to_full(fmpq_mpoly_t p, const sym_expr e,
                        const sym_expr * vars, const orb_derived_t d,
                        const char * what, orb_err_t err);
/* Sets num/den to e as a reduced fraction (den monic) in the variables
   vars of d->full_ctx (sym_get_fmpq_mpoly_frac); returns 0, or 1 with
   err set (what names e). */
int _orb_derive_frac_full(fmpq_mpoly_t num, fmpq_mpoly_t den,
                          const sym_expr e, const sym_expr * vars,
                          const orb_derived_t d, const char * what,
                          orb_err_t err);
/* Records in S the moments of inertia as nonzero conditions, and N
   (name, in d->full_ctx, free of gamma1..) unless name is NULL or N is a
   number. */
void _orb_derive_param_conds(orb_polysys_t S, const orb_derived_t d,
                             const fmpq_mpoly_t N, const char * name);

#endif
