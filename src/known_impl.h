/* known_impl.h: internal to src/known*.c: a known family as relations
   var = num/den in one context (the unknowns of S, the family parameters,
   gamma1, gamma2); each num, den is free of every related name. */
#ifndef KNOWN_IMPL_H
#define KNOWN_IMPL_H

#include "known.h"

typedef struct
{
    slong n, nC, nS, np;
    slong * var;
    fmpq_mpoly_struct * num, * den;
    fmpq_mpoly_ctx_t ctx;
}
orb_fam_struct;

/* Sets F to no relations in nS unknowns and np parameters. */
void orb_fam_init(orb_fam_struct * F, slong nS, slong np);
void orb_fam_clear(orb_fam_struct * F);
/* Returns the entry of the related variable v, or -1. */
slong orb_fam_find(const orb_fam_struct * F, slong v);
/* p := p on the family (times a power of the denominators). */
void orb_fam_subst(fmpq_mpoly_t p, const orb_fam_struct * F);
/* Embeds p (ctx, nvars variables: unknowns of S first, then gamma1,
   gamma2 when gam) into F->ctx. */
void orb_fam_embed(fmpq_mpoly_t r, const fmpq_mpoly_t p, slong nvars,
                   int gam, const orb_fam_struct * F,
                   const fmpq_mpoly_ctx_t ctx);
/* Returns the symbols of F->ctx (free each with sym_free, the array with
   free). */
sym_expr * orb_fam_syms(const orb_fam_struct * F, const orb_polysys_t S,
                        const orb_known_t k);
/* Sets n/d to the right side of relation i of k, values of m substituted,
   on the family so far.  Returns 0, or 1 with err set. */
int orb_fam_rel(fmpq_mpoly_t n, fmpq_mpoly_t d, const orb_known_t k,
                slong i, const orb_model_t m, const orb_ansatz_t a,
                const sym_expr * v,
                const orb_fam_struct * F, orb_err_t err);
/* Builds F from the relations of k (values of m).  Returns 0, or 1. */
int orb_fam_build(orb_fam_struct * F, const orb_known_t k,
                  const orb_model_t m, const orb_ansatz_t a, const orb_polysys_t S, orb_err_t err);
/* Circulating: relates the coefficients of S to sign * sqrt(lambda1 W)
   on the family.  Returns 0, or 1 with why set (not done). */
int orb_fam_square(orb_fam_struct * F, const orb_derived_t d,
                   const orb_polysys_t S, int sign, char * why);

#endif
