/*
    compare_time.h: the paper's time solution (21)-(23) against the
    derivation, at one point of the even family (compare_time.c) and as a
    report section (compare_time_report.c).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef COMPARE_TIME_H
#define COMPARE_TIME_H

#include "compare_internal.h"

#define ORB_CMP_TIME_UNRESOLVED 3   /* a ball too wide to decide */
#define ORB_CMP_TIME_PREC 128       /* bits of the ball checks */
#define ORB_CMP_TIME_LEN 32768      /* bytes of the section */

/* The even family at one point: gamma1dot^2 = G(gamma1) =
   (s2 - gamma1^2)(w0 + w2 gamma1^2)/l0, s2 = 1 - c^2, all exact. */
typedef struct
{
    int ok;                 /* 1: G is set; 0: why says what failed */
    char why[256];
    char point[512];        /* the free parameters, as text */
    fmpq_t s2;              /* 1 - c^2 */
    fmpq_t rate, ratio;     /* printed: (B2 + 2C)K13/B3 and a1/a2 */
    fmpq_t l0, w0, w2;      /* derived: lambda1, W0 = w0 + w2 gamma1^2 */
    fmpq_poly_t G;          /* derived: gamma1dot^2 in gamma1 */
    slong nvars;
    fmpq * val;             /* the unknowns of the derived system */
}
orb_cmp_time_struct;
typedef orb_cmp_time_struct orb_cmp_time_t[1];

void orb_cmp_time_init(orb_cmp_time_t T);
void orb_cmp_time_clear(orb_cmp_time_t T);

/* Sets x to the value of the printed expression expr (auxiliaries of D
   allowed) at the point names[i] = vals[i]; returns 0, or 1 if it is not
   a number there. */
int orb_cmp_printed_at(fmpq_t x, const char * expr, const orb_cmp_defs_t D,
                       char ** fnames, const fmpq * vals, size_t nfree);

/* Sets T at the point fnames[i] = vals[i] (K23 = 0): the printed rate
   (rate_expr) and a1/a2, and, on the derived family of largest dimension
   with J23 = 0 and J13 = j13_expr (printed, evaluated at the point), the
   exact G with T->ok = 1 (or T->ok = 0 and T->why when W, lambda1 are not
   of the even form there).  T must be freshly initialised.  Returns 0, or
   1 with err set. */
int orb_cmp_time_at(orb_cmp_time_t T, const orb_cmp_defs_t D,
                    const char * rate_expr, const char * j13_expr,
                    char ** fnames, size_t nfree, const fmpq * vals,
                    orb_err_t err);

/* Sets lead to the coefficient of gamma1^4 in G, -w2/l0 (T->ok). */
void orb_cmp_time_lead(fmpq_t lead, const orb_cmp_time_t T);
/* Sets rho to 2 W0(0)/W0''(0) = w0/w2 (T->ok): G = -lead (s2 -
   gamma1^2)(gamma1^2 + rho). */
void orb_cmp_time_rho(fmpq_t rho, const orb_cmp_time_t T);
/* Returns the exact sign of G at gamma1 = +-sqrt(x) (T->ok). */
int orb_cmp_time_sign(const orb_cmp_time_t T, const fmpq_t x);

/* Checks the printed closed form of form 21 (a dn(u), u = a rate t,
   modulus sqrt(1 - b^2/a^2)), 22 (b/dn(u), same u and modulus) or 23
   (b cn(u), u = sqrt(a^2 + b^2) rate t, modulus b/sqrt(a^2 + b^2)),
   with a^2 = a2, b^2 = b2 and the rate given, against gamma1dot^2 =
   T->G(gamma1) in balls at prec bits at six times t in [0, 5]; the
   caller ensures a2, b2 > 0 and a modulus in (0, 1).  Returns
   ORB_CMP_AGREE if every residual ball contains 0 and has radius below
   2^(-prec/2), ORB_CMP_DIFFER if one excludes 0 (detail: the residual
   and the time), ORB_CMP_TIME_UNRESOLVED if a residual is too wide. */
int orb_cmp_time_solution(char * detail, size_t len, const orb_cmp_time_t T,
                          int form, const fmpq_t a2, const fmpq_t b2,
                          const fmpq_t rate, slong prec);

/* Sets g to a ball containing the printed gamma1(t) of form (as
   orb_cmp_time_solution); returns 1 if g is finite. */
int orb_cmp_time_value(arb_t g, int form, const fmpq_t a2, const fmpq_t b2,
                       const fmpq_t rate, const arb_t t, slong prec);

/* The rows of the time-solution table, in order. */
enum { ORB_TR_RATE21, ORB_TR_RATE22, ORB_TR_RATE23, ORB_TR_A1, ORB_TR_A2,
       ORB_TR_ALT1A, ORB_TR_ALT1B, ORB_TR_ALT2A, ORB_TR_ALT2B, ORB_TR_23B,
       ORB_TR_23A, ORB_TR_ARG21_1, ORB_TR_ARG21_2, ORB_TR_ARG22_1,
       ORB_TR_ARG22_2, ORB_TR_MOD_1, ORB_TR_MOD_2, ORB_TR_COND_1,
       ORB_TR_COND_2, ORB_TR_RANGE_1, ORB_TR_RANGE_2, ORB_TR_ARG23,
       ORB_TR_MOD23, ORB_TR_COND23, ORB_TR_RANGE23, ORB_CMP_TIME_NROWS };

/* The block id of each row, and the pair {a^2, b^2} it is read with:
   1 sec5.alt1, 2 sec5.alt2, 3 23.a and 23.b, 0 none. */
extern const char * const orb_cmp_time_row_id[ORB_CMP_TIME_NROWS];
extern const int orb_cmp_time_row_pair[ORB_CMP_TIME_NROWS];

/* What the points found for one row. */
typedef struct
{
    long n[4];              /* agrees, narrower, contradicted, undecided
                               (ORB_CMP_AGREE ... ORB_CMP_TIME_UNRESOLVED) */
    long na;                /* points where the form's conditions fail */
    long outside;           /* closed forms: points where gamma1^2 >
                               1 - c^2 all along (b^2 >= 1 - c^2) */
    long kinds[2];          /* conditions: contradictions where the
                               printed conditions hold without a derived
                               motion, and where they fail with one */
    char detail[1024];      /* the first witness, or empty */
}
orb_cmp_time_row_struct;

/* Counts verdict v of row k; keeps why (with the point of T) as the
   detail of the first contradiction, else of the first other non-agreement. */
void orb_cmp_time_note(orb_cmp_time_row_struct * R, int k, int v,
                       const char * why, const orb_cmp_time_t T);
/* Sets lo[], hi[] to the motion intervals of G in x = gamma1^2 within
   [0, 1 - c^2] (exact signs of G at midpoints between its roots 1 - c^2
   and -rho); returns how many (0, 1 or 2).  T->ok must hold. */
int orb_cmp_time_motion(fmpq_t * lo, fmpq_t * hi, const orb_cmp_time_t T);
/* Decides every row at the point T (T->ok) and counts it in R. */
void orb_cmp_time_rows(orb_cmp_time_row_struct * R, const orb_cmp_time_t T);

/* Writes to out (len bytes) the section "The time solution (21)-(23)":
   npoints points of each of the three classes a1/a2 > 0, -(1 - c^2) <
   a1/a2 < 0, a1/a2 < -(1 - c^2) (printed values; drawn from seed), the
   verdicts of the blocks that orb_cmp_time_covers names.  Returns 0, or
   1 with err set. */
int orb_cmp_time(char * out, size_t len, const orb_paper_t p,
                 const orb_cmp_defs_t D, char ** fnames, size_t nfree,
                 fmpq * vals, long npoints, ulong seed, orb_err_t err);

/* Returns 1 if the time-solution section gives id a verdict. */
int orb_cmp_time_covers(const char * id);

#endif
