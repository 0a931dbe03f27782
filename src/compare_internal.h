/* compare_internal.h: private parts of the paper comparison. */
#ifndef COMPARE_INTERNAL_H
#define COMPARE_INTERNAL_H

#include "compare.h"
#include "classify.h"

/* The auxiliary quantities (B1, B2, ..., a1, a2) of the paper, each
   expressed in the parameters only. */
typedef struct
{
    size_t n;
    sym_expr * sym, * val;
}
orb_cmp_defs_struct;
typedef orb_cmp_defs_struct orb_cmp_defs_t[1];

/* Reads the definitions of p into D (in file order; each may use earlier
   ones).  Returns 0, or 1 with err set. */
int orb_cmp_defs_init(orb_cmp_defs_t D, const orb_paper_t p, orb_err_t err);
void orb_cmp_defs_clear(orb_cmp_defs_t D);
/* Sets *res to lhs - rhs with every auxiliary replaced by its value in
   the parameters.  Returns 0, or 1 with err set. */
int orb_cmp_formula(sym_expr * res, const char * lhs, const char * rhs,
                    const orb_cmp_defs_t D, orb_err_t err);

/* Sets x to the value of the constant expression e; returns 0, or 1 if
   e is not a rational number. */
int orb_cmp_number(fmpq_t x, const sym_expr e);

#define ORB_CMP_MAXF 64

enum { ORB_CMP_AGREE, ORB_CMP_NARROW, ORB_CMP_DIFFER };

/* One printed formula and what the comparison found. */
typedef struct
{
    const orb_paper_entry_struct * e;
    sym_expr F;             /* lhs - rhs in the parameters */
    int alt;                /* 1 for the f_(4) reading of (18) */
    long agree, narrow, differ, nogen;
    char detail[512];       /* the witness or the freedom found */
}
orb_cmp_formula_struct;

/* Draws one random point of the nfree printed free parameters fnames[]
   (values in vals), fixes K23 = 0 and the nfix names fix[] to their
   printed values there, solves the system and updates the verdict counts
   of the nf formulas.  Returns 0, or 1 with err set. */
int orb_cmp_at_point(orb_cmp_formula_struct * fm, size_t nf, char ** fnames,
                     size_t nfree, fmpq * vals, const char * const * fix,
                     size_t nfix, orb_rand_t r, orb_err_t err);
/* Substitutes the printed relations of the form NAME = EXPR into the
   fully symbolic coefficient system and writes what vanishes to msg[0]
   (f as printed) and msg[1] (f read as the constant of (4)); sets *fix
   to the derived formulas (malloc'ed text, or NULL) of the NAME = EXPR
   formulas fm marks contradicted, all other printed relations imposed.
   Returns 0, or 1 with err set. */
int orb_cmp_exact(char msg[2][1024], char ** fix,
                  const orb_cmp_formula_struct * fm, size_t nf,
                  orb_err_t err);
/* Draws values for the printed free parameters names[0..n-1]: A, C in
   [1/2, 2], c in (-9/10, 9/10), the others in [-1, 1], all nonzero. */
void orb_cmp_draw_point(fmpq * vals, char ** names, size_t n, orb_rand_t r);
/* Initialises m to the fluid model with names[i] = vals[i] and K23 = 0
   (the turn about the axis fixed as the paper fixes it). */
void orb_cmp_model_at(orb_model_t m, char ** fnames, const fmpq * vals,
                      size_t nfree);
/* Sets *res to e with names[i] replaced by vals[i]; returns a SYM_
   status. */
int orb_cmp_subs_values(sym_expr * res, const sym_expr e, char ** names,
                        const fmpq * vals, size_t n);
/* Writes to out what the time-solution forms (21)-(23) need (an even
   quartic) on the derived family at npoints random points, and whether
   the printed J13 and J23 = 0 give it.  Returns 0, or 1 with err set. */
int orb_cmp_quartic(char * out, size_t len, const orb_cmp_formula_struct * fm,
                    size_t nf, char ** fnames, size_t nfree, fmpq * vals,
                    long npoints, ulong seed, orb_err_t err);

/* Writes the Markdown report: fm the verdicts with the printed free
   parameters only, fm2 those with the nfix names fix[] also given their
   printed values; time_text (or NULL) the section of compare_time.h,
   whose blocks then leave the list of what is not compared. */
void orb_cmp_report(FILE * out, const orb_paper_t p,
                    const orb_cmp_formula_struct * fm,
                    const orb_cmp_formula_struct * fm2, size_t nf,
                    const char * const * fix, size_t nfix,
                    long npoints, ulong seed, char msg[2][1024],
                    const char * fix_text, const char * quartic_text,
                    const char * time_text);

#endif
