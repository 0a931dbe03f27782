/*
    expr_build.h: a compact way to write formulas over sym_expr.  Every
    function consumes (frees) its sym_expr arguments and returns a new
    expression, or NULL once any step has failed; the first failure's status
    and message stay in the builder.  So a formula is written as nested calls
    and checked once at the end.
*/
#ifndef EXPR_BUILD_H
#define EXPR_BUILD_H

#include "sym.h"

typedef struct
{
    int status;             /* SYM_OK until something fails */
    char msg[512];          /* sym_last_error() of the first failure */
}
xb_struct;
typedef xb_struct xb_t[1];

void xb_init(xb_t b);
/* Parses text (printf-style format; %s arguments are pasted inside
   parentheses by the caller as needed). */
sym_expr xb_parse(xb_t b, const char * fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Returns a new copy of e, which is not consumed. */
sym_expr xb_copy(xb_t b, const sym_expr e);
sym_expr xb_sym(xb_t b, const char * name);
sym_expr xb_add(xb_t b, sym_expr x, sym_expr y);
sym_expr xb_sub(xb_t b, sym_expr x, sym_expr y);
sym_expr xb_mul(xb_t b, sym_expr x, sym_expr y);
sym_expr xb_div(xb_t b, sym_expr x, sym_expr y);
sym_expr xb_neg(xb_t b, sym_expr x);
sym_expr xb_pow_si(xb_t b, sym_expr x, long n);
sym_expr xb_sqrt(xb_t b, sym_expr x);
/* Derivative of x (consumed) in the symbol called name. */
sym_expr xb_diff(xb_t b, sym_expr x, const char * name);
sym_expr xb_expand(xb_t b, sym_expr x);
sym_expr xb_normal(xb_t b, sym_expr x);
/* x with the symbols vars[i] replaced by vals[i] (vars, vals not
   consumed). */
sym_expr xb_subs(xb_t b, sym_expr x, size_t n, const sym_expr * vars,
                 const sym_expr * vals);

#endif
