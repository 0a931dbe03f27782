/*
    sym.h: a pure-C interface to GiNaC.

    Expressions are opaque handles (sym_expr).  Every function that can fail
    returns an int status: SYM_OK (0) on success, a SYM_ERR_* code otherwise.
    No C++ exception crosses this interface.  After a failure,
    sym_last_error() gives a readable message (for parse errors with line and
    column, also available through sym_last_error_line/column).

    Ownership: every sym_expr written to an output argument is new and owned
    by the caller, who frees it with sym_free.  On failure nothing is written
    to the output and nothing needs freeing.  Strings returned through
    char ** outputs are malloc'ed; free them with sym_str_free (or free).

    Symbols are identified by name: the same name always denotes the same
    symbol throughout the process.  Symbols are real (GiNaC realsymbol), so
    conjugate(x) = x and d/dx abs(x) = x/abs(x).  Numbers are exact
    rationals; a NULL handle or pointer argument is SYM_ERR_DOMAIN.  The
    interface is not thread safe.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef SYM_H
#define SYM_H

#include <stddef.h>
#include "orbital_libs.h"

#ifdef __cplusplus
extern "C" {
#endif

enum
{
    SYM_OK = 0,
    SYM_ERR_PARSE,      /* bad syntax or unknown name in strict parsing */
    SYM_ERR_DIVZERO,    /* division by zero (or a pole) */
    SYM_ERR_NOTPOLY,    /* expression is not a polynomial in the variables */
    SYM_ERR_DOMAIN,     /* argument outside what the function accepts */
    SYM_ERR_ALLOC,      /* out of memory */
    SYM_ERR_OTHER       /* anything else GiNaC threw */
};

enum
{
    SYM_FORMAT_TEXT = 0,    /* GiNaC's plain notation: a*b^2+3/2*c */
    SYM_FORMAT_LATEX,       /* LaTeX, as GiNaC's latex printer writes it */
    SYM_FORMAT_C            /* C99 double expression: only +,-,*,/ ,
                               sqrt(), fabs(), pow(b, n.0) for integer
                               powers above 4 or of compound bases;
                               numbers written as doubles (3.0, 1.0/3.0) */
};

typedef struct sym_expr_struct sym_expr_struct;
typedef sym_expr_struct * sym_expr;

/* Returns the message of the last failure in this thread of control
   (never NULL; "" after a success-only history). */
const char * sym_last_error(void);
/* Returns the line (1-based) of the last failure if it was a parse error,
   else 0. */
size_t sym_last_error_line(void);
/* Returns the column (1-based, in bytes) of the last failure if it was a
   parse error, else 0. */
size_t sym_last_error_column(void);

/* Frees an expression; sym_free(NULL) does nothing. */
void sym_free(sym_expr e);
/* Frees a string returned by this interface. */
void sym_str_free(char * s);

/* Sets *res to the expression parsed from text.  Names are symbols; the
   functions sqrt and abs are recognised.  Decimal literals are read as
   exact rationals (1.25 -> 5/4), so no floating point enters.  On a syntax
   error returns SYM_ERR_PARSE with line and column.
   Syntax: + - * / ^ (right-associative, binding tighter than unary -, so
   -x^2 = -(x^2) and 2^-1 = 1/2), parentheses, names [A-Za-z_][A-Za-z0-9_]*
   (I, Pi, Euler, Catalan are ordinary symbols too), numbers 12, 1.25, .5,
   1e-3, 2.5E+4, and '#' comments to the end of the line.  Any other
   function name is a parse error.  A division by zero in the text (1/0,
   1/(x-x), 0^-1) is SYM_ERR_DIVZERO, 0^0 and a non-integer power of a
   negative number (sqrt(-4)) SYM_ERR_DOMAIN; their messages give the
   position. */
int sym_parse(sym_expr * res, const char * text);
/* As sym_parse, but any name not among the nallowed names in allowed[]
   is a SYM_ERR_PARSE error naming it ("unknown name 'z'", with its line
   and column); function names (sqrt, abs) need not be listed. */
int sym_parse_strict(sym_expr * res, const char * text,
                     const char * const * allowed, size_t nallowed);

/* Sets *res to the symbol with the given name (must be an identifier). */
int sym_symbol(sym_expr * res, const char * name);
/* Sets *res to the integer n. */
int sym_set_si(sym_expr * res, long n);
/* Sets *res to the exact rational x. */
int sym_set_fmpq(sym_expr * res, const fmpq_t x);
/* Sets *res to a copy of e. */
int sym_copy(sym_expr * res, const sym_expr e);

/* Arithmetic.  sym_div returns SYM_ERR_DIVZERO when b is the number 0.
   sym_pow_si with a negative exponent of 0 is SYM_ERR_DIVZERO too.  In
   the powers, 0 to a negative power is SYM_ERR_DIVZERO; 0^0 and a
   non-integer power of a negative number are SYM_ERR_DOMAIN. */
/* Sets *res to a + b. */
int sym_add(sym_expr * res, const sym_expr a, const sym_expr b);
/* Sets *res to a - b. */
int sym_sub(sym_expr * res, const sym_expr a, const sym_expr b);
/* Sets *res to a * b. */
int sym_mul(sym_expr * res, const sym_expr a, const sym_expr b);
/* Sets *res to a / b; SYM_ERR_DIVZERO if b is the number 0. */
int sym_div(sym_expr * res, const sym_expr a, const sym_expr b);
/* Sets *res to -a. */
int sym_neg(sym_expr * res, const sym_expr a);
/* Sets *res to base^expo. */
int sym_pow(sym_expr * res, const sym_expr base, const sym_expr expo);
/* Sets *res to base^n. */
int sym_pow_si(sym_expr * res, const sym_expr base, long n);
/* Sets *res to the square root a^(1/2). */
int sym_sqrt(sym_expr * res, const sym_expr a);

/* Sets *res to e with the symbol var replaced by value; a power that
   becomes a pole (1/x at x = 0) is SYM_ERR_DIVZERO. */
int sym_subs(sym_expr * res, const sym_expr e, const sym_expr var,
             const sym_expr value);
/* Sets *res to e with the symbols vars[i] replaced by values[i], all at
   once (x -> y, y -> x swaps); a symbol given twice is SYM_ERR_DOMAIN. */
int sym_subs_list(sym_expr * res, const sym_expr e, size_t n,
                  const sym_expr * vars, const sym_expr * values);
/* Sets *res to the partial derivative of e with respect to the symbol
   var. */
int sym_diff(sym_expr * res, const sym_expr e, const sym_expr var);
/* Sets *res to the expanded form of e. */
int sym_expand(sym_expr * res, const sym_expr e);
/* Sets *res to GiNaC's normal form of e (a single fraction, common factors
   cancelled); SYM_ERR_DIVZERO if a denominator vanishes identically. */
int sym_normal(sym_expr * res, const sym_expr e);
/* Sets *num and *den to numerator and denominator of the normal form of e
   (both polynomial when e is rational); SYM_ERR_DIVZERO if the
   denominator vanishes identically. */
int sym_numer_denom(sym_expr * num, sym_expr * den, const sym_expr e);
/* Sets *deg to the degree of e in var (e is expanded first; e must be
   polynomial in var, else SYM_ERR_NOTPOLY; coefficients may be anything
   free of var).  The degree of 0 is 0. */
int sym_degree(long * deg, const sym_expr e, const sym_expr var);
/* Sets *res to the coefficient of var^n in e (e expanded first; e must be
   a polynomial in var and 1/var, else SYM_ERR_NOTPOLY; n may be
   negative). */
int sym_coeff(sym_expr * res, const sym_expr e, const sym_expr var, long n);

/* Sets *result to 1 if e is identically zero after normalisation, else 0. */
int sym_is_zero(int * result, const sym_expr e);
/* Sets *result to 1 if e contains the symbol (or subexpression) var,
   else 0. */
int sym_has(int * result, const sym_expr e, const sym_expr var);
/* Sets *names (malloc'ed array of malloc'ed strings, sorted) and *n to the
   names of all symbols in e (*names is NULL when there are none).  Free
   with sym_names_free. */
int sym_symbols(char *** names, size_t * n, const sym_expr e);
/* Frees the n names and the array from sym_symbols; NULL does nothing. */
void sym_names_free(char ** names, size_t n);

/* Sets *out to e printed in the given SYM_FORMAT_*.  The C format accepts
   only symbols, rationals, +, *, integer and half-integer powers and abs;
   anything else is SYM_ERR_DOMAIN, as is an unknown format. */
int sym_get_str(char ** out, const sym_expr e, int format);

/* Sets res to e as a polynomial over Q in the nvars symbols vars[] (in that
   order, matching ctx, which must have nvars variables).  e is expanded;
   any other symbol, negative or fractional power, or function is
   SYM_ERR_NOTPOLY (the message names the offending part). */
int sym_get_fmpq_mpoly(fmpq_mpoly_t res, const sym_expr e,
                       const sym_expr * vars, size_t nvars,
                       const fmpq_mpoly_ctx_t ctx);
/* Sets num/den (distinct) to e, built of rationals, the symbols vars[],
   +, * and integer powers, as a fraction over Q in lowest terms with den
   monic (so unique); anything else is SYM_ERR_NOTPOLY, 0^-k
   SYM_ERR_DIVZERO. */
int sym_get_fmpq_mpoly_frac(fmpq_mpoly_t num, fmpq_mpoly_t den,
                            const sym_expr e, const sym_expr * vars,
                            size_t nvars, const fmpq_mpoly_ctx_t ctx);
/* Sets *res to the expression of the polynomial p in the symbols vars[]
   (nvars must match ctx; any expressions may stand for the variables). */
int sym_set_fmpq_mpoly(sym_expr * res, const fmpq_mpoly_t p,
                       const sym_expr * vars, size_t nvars,
                       const fmpq_mpoly_ctx_t ctx);

/* Sets *res to e evaluated in double arithmetic with vars[i] = vals[i].
   Every symbol of e must be among vars (else SYM_ERR_DOMAIN); a division
   by zero or sqrt of a negative number is SYM_ERR_DOMAIN, and so is any
   non-finite value on the way (overflow, NaN input): the result is always
   finite.  Powers p/q other than integers and halves use pow() and need a
   base >= 0.  For repeated evaluation use sym_compile. */
int sym_eval_d(double * res, const sym_expr e, size_t n,
               const sym_expr * vars, const double * vals);
/* Sets res to a ball containing the value of e at vars[i] in vals[i], for
   every choice of points in the balls, evaluated with Arb at prec bits.
   A ball denominator containing zero, or a sqrt argument (or base of a
   power p/q, q >= 3) not certainly non-negative, gives SYM_ERR_DOMAIN, as
   does prec < 2. */
int sym_eval_arb(arb_t res, const sym_expr e, size_t n,
                 const sym_expr * vars, const arb_srcptr vals, slong prec);

/* Compiled evaluation: expressions translated once into a flat program
   (common subexpressions shared) that is evaluated without walking GiNaC
   objects.  Results and failures are those of sym_eval_d/sym_eval_arb.
   The evaluators touch no GiNaC data; on failure they record the message
   as every function does. */
typedef struct sym_prog_struct sym_prog_struct;
typedef sym_prog_struct * sym_prog;

/* Sets *res to a program computing e from the n symbols vars[]; a symbol
   of e not among vars, a symbolic or irrational exponent or a function
   other than abs is SYM_ERR_DOMAIN. */
int sym_compile(sym_prog * res, const sym_expr e, size_t n,
                const sym_expr * vars);
/* As sym_compile for the m expressions es[] at once (m outputs). */
int sym_compile_vec(sym_prog * res, size_t m, const sym_expr * es,
                    size_t n, const sym_expr * vars);
/* Returns the number of outputs of p. */
size_t sym_prog_nout(const sym_prog p);
/* Returns the number of input variables of p. */
size_t sym_prog_nvars(const sym_prog p);
/* Returns the number of instructions of p (its size). */
size_t sym_prog_length(const sym_prog p);
/* Sets res[0..nout-1] to the outputs of p in double at vars[i] = vals[i];
   failures as sym_eval_d; on failure res is untouched. */
int sym_prog_eval_d(double * res, const sym_prog p, const double * vals);
/* Sets res[0..nout-1] to balls containing the outputs of p for all points
   of the balls vals[], at prec bits; failures as sym_eval_arb; on failure
   res is untouched. */
int sym_prog_eval_arb(arb_ptr res, const sym_prog p, arb_srcptr vals,
                      slong prec);
/* Frees p; sym_prog_free(NULL) does nothing. */
void sym_prog_free(sym_prog p);

#ifdef __cplusplus
}
#endif

#endif
