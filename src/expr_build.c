/* expr_build.c: the formula builder of expr_build.h. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "expr_build.h"

void xb_init(xb_t b)
{
    b->status = SYM_OK;
    b->msg[0] = '\0';
}

/* Records status st (if it is the first failure) and returns NULL. */
static sym_expr fail(xb_t b, int st)
{
    if (b->status == SYM_OK)
    {
        b->status = st;
        snprintf(b->msg, sizeof(b->msg), "%s", sym_last_error());
    }
    return NULL;
}

/* Finishes a step whose status is st and result *res: on success returns
   *res, otherwise records the failure and returns NULL.  (The result is
   read through a pointer, after the call that set it has returned.) */
static sym_expr done(xb_t b, int st, sym_expr * res)
{
    if (st != SYM_OK)
        return fail(b, st);
    return *res;
}

sym_expr xb_parse(xb_t b, const char * fmt, ...)
{
    va_list ap;
    int n;
    char * text;
    sym_expr res = NULL;
    int st;

    if (b->status != SYM_OK)
        return NULL;
    va_start(ap, fmt);
    n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    text = malloc(n + 1);
    va_start(ap, fmt);
    vsnprintf(text, n + 1, fmt, ap);
    va_end(ap);
    st = sym_parse(&res, text);
    free(text);
    return done(b, st, &res);
}

sym_expr xb_copy(xb_t b, const sym_expr e)
{
    sym_expr res = NULL;
    if (b->status != SYM_OK)
        return NULL;
    if (e == NULL)
        return fail(b, SYM_ERR_OTHER);
    return done(b, sym_copy(&res, e), &res);
}

sym_expr xb_sym(xb_t b, const char * name)
{
    sym_expr res = NULL;
    if (b->status != SYM_OK)
        return NULL;
    return done(b, sym_symbol(&res, name), &res);
}

typedef int (* binop)(sym_expr *, const sym_expr, const sym_expr);

static sym_expr apply2(xb_t b, binop op, sym_expr x, sym_expr y)
{
    sym_expr res = NULL;
    int st;
    if (b->status != SYM_OK || x == NULL || y == NULL)
    {
        sym_free(x);
        sym_free(y);
        return b->status != SYM_OK ? NULL : fail(b, SYM_ERR_OTHER);
    }
    st = op(&res, x, y);
    sym_free(x);
    sym_free(y);
    return done(b, st, &res);
}

sym_expr xb_add(xb_t b, sym_expr x, sym_expr y)
{
    return apply2(b, sym_add, x, y);
}

sym_expr xb_sub(xb_t b, sym_expr x, sym_expr y)
{
    return apply2(b, sym_sub, x, y);
}

sym_expr xb_mul(xb_t b, sym_expr x, sym_expr y)
{
    return apply2(b, sym_mul, x, y);
}

sym_expr xb_div(xb_t b, sym_expr x, sym_expr y)
{
    return apply2(b, sym_div, x, y);
}

typedef int (* unop)(sym_expr *, const sym_expr);

static sym_expr apply1(xb_t b, unop op, sym_expr x)
{
    sym_expr res = NULL;
    int st;
    if (b->status != SYM_OK || x == NULL)
    {
        sym_free(x);
        return b->status != SYM_OK ? NULL : fail(b, SYM_ERR_OTHER);
    }
    st = op(&res, x);
    sym_free(x);
    return done(b, st, &res);
}

sym_expr xb_neg(xb_t b, sym_expr x)
{
    return apply1(b, sym_neg, x);
}

sym_expr xb_sqrt(xb_t b, sym_expr x)
{
    return apply1(b, sym_sqrt, x);
}

sym_expr xb_expand(xb_t b, sym_expr x)
{
    return apply1(b, sym_expand, x);
}

sym_expr xb_normal(xb_t b, sym_expr x)
{
    return apply1(b, sym_normal, x);
}

sym_expr xb_pow_si(xb_t b, sym_expr x, long n)
{
    sym_expr res = NULL;
    int st;
    if (b->status != SYM_OK || x == NULL)
    {
        sym_free(x);
        return b->status != SYM_OK ? NULL : fail(b, SYM_ERR_OTHER);
    }
    st = sym_pow_si(&res, x, n);
    sym_free(x);
    return done(b, st, &res);
}

sym_expr xb_diff(xb_t b, sym_expr x, const char * name)
{
    sym_expr v = xb_sym(b, name), res = NULL;
    int st;
    if (b->status != SYM_OK || x == NULL)
    {
        sym_free(x);
        sym_free(v);
        return b->status != SYM_OK ? NULL : fail(b, SYM_ERR_OTHER);
    }
    st = sym_diff(&res, x, v);
    sym_free(x);
    sym_free(v);
    return done(b, st, &res);
}

sym_expr xb_subs(xb_t b, sym_expr x, size_t n, const sym_expr * vars,
                 const sym_expr * vals)
{
    sym_expr res = NULL;
    int st;
    if (b->status != SYM_OK || x == NULL)
    {
        sym_free(x);
        return b->status != SYM_OK ? NULL : fail(b, SYM_ERR_OTHER);
    }
    st = n ? sym_subs_list(&res, x, n, vars, vals) : sym_copy(&res, x);
    sym_free(x);
    return done(b, st, &res);
}
