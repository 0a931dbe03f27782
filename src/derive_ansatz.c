/*
    derive_ansatz.c: the ansatz gamma3 = P(gamma1), P a polynomial in
    gamma1 whose coefficients are polynomials over Q in named constants:
    parsing (every refusal names its column), values of constants, and
    the circle gamma3 = c as one case; also a quotient N/M of two such
    polynomials (a rational ansatz).  doc/ansatz.md describes the use.
*/
#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include "derive.h"

static char * dup_n(const char * s, size_t n)
{
    char * r = malloc(n + 1);
    memcpy(r, s, n);
    r[n] = '\0';
    return r;
}

void orb_ansatz_init(orb_ansatz_t a)
{
    memset(a, 0, sizeof(*a));
    fmpq_init(a->number);
}

void orb_ansatz_clear(orb_ansatz_t a)
{
    slong i;
    for (i = 0; i < a->nconst; i++)
        free(a->names[i]);
    free(a->names);
    free(a->known);
    if (a->value != NULL)
        _fmpq_vec_clear(a->value, a->nconst > 0 ? a->nconst : 1);
    free(a->rhs);
    fmpq_clear(a->number);
    memset(a, 0, sizeof(*a));
}

/* Adds the constant name (n bytes) unless present. */
static void add_const(orb_ansatz_t a, const char * name, size_t n)
{
    slong i;
    for (i = 0; i < a->nconst; i++)
        if (strlen(a->names[i]) == n && strncmp(a->names[i], name, n) == 0)
            return;
    a->names = realloc(a->names, sizeof(char *) * (a->nconst + 1));
    a->names[a->nconst++] = dup_n(name, n);
}

/* Allocates known[] and value[] for the constants found. */
static void alloc_values(orb_ansatz_t a)
{
    a->known = calloc(a->nconst > 0 ? a->nconst : 1, sizeof(int));
    a->value = _fmpq_vec_init(a->nconst > 0 ? a->nconst : 1);
}

void orb_ansatz_set_circle(orb_ansatz_t a)
{
    orb_ansatz_clear(a);
    orb_ansatz_init(a);
    a->rhs = dup_n("c", 1);
    a->rhs_col = 1;
    add_const(a, "c", 1);
    alloc_values(a);
    a->degree = 0;
}

/* Checks the exponent after the '^' at s[k]: it must be a non-negative
   integer, so that the text is a rational function of gamma1 and the
   constants.  Returns NULL if fine, else the reason. */
static const char * check_exponent(const char * s, size_t k)
{
    size_t j = k + 1;
    int paren;
    while (isspace((unsigned char) s[j]))
        j++;
    paren = (s[j] == '(');
    if (paren)
        j++;
    while (isspace((unsigned char) s[j]))
        j++;
    if (!isdigit((unsigned char) s[j]))
        return "the exponent must be a non-negative integer (write 1/x^n"
               " for a negative power)";
    while (isdigit((unsigned char) s[j]))
        j++;
    while (isspace((unsigned char) s[j]))
        j++;
    if (s[j] == '.' || isalpha((unsigned char) s[j])
        || (paren && s[j] != ')'))
        return "the exponent must be a non-negative integer (write 1/x^n"
               " for a negative power)";
    return NULL;
}

/* The 0-based offset in s of the first '/' whose divisor names something
   (a name, or a parenthesised expression with one), or -1. */
static long named_division(const char * s)
{
    size_t k;
    for (k = 0; s[k] != '\0'; k++)
    {
        size_t j = k + 1, depth = 0;
        if (s[k] != '/')
            continue;
        while (isspace((unsigned char) s[j]))
            j++;
        if (isalpha((unsigned char) s[j]) || s[j] == '_')
            return (long) k;
        if (s[j] != '(')
            continue;
        for (; s[j] != '\0'; j++)
        {
            if (s[j] == '(')
                depth++;
            else if (s[j] == ')' && --depth == 0)
                break;
            else if (isalpha((unsigned char) s[j]) || s[j] == '_')
                return (long) k;
        }
    }
    return -1;
}

/* Scans the right side rhs (starting at column col0 of the text): names
   and operators.  Returns 0, or 1 with err set. */
static int scan_rhs(orb_ansatz_t a, const char * rhs, size_t col0,
                    orb_err_t err)
{
    size_t k = 0;
    while (rhs[k] != '\0')
    {
        char ch = rhs[k];
        size_t col = col0 + k;
        if (isalpha((unsigned char) ch) || ch == '_')
        {
            size_t s = k, n, j;
            char name[64];
            while (isalnum((unsigned char) rhs[k]) || rhs[k] == '_')
                k++;
            n = k - s;
            for (j = k; isspace((unsigned char) rhs[j]); j++)
                ;
            snprintf(name, sizeof(name), "%.*s", (int) n, rhs + s);
            if (rhs[j] == '(')
                return orb_err_set(err, "--ansatz, column %zu: unknown"
                                   " function '%s' (the right side must be"
                                   " a rational function of gamma1)", col,
                                   name);
            if (strcmp(name, ORB_GAMMA1) == 0)
                continue;
            if (strcmp(name, ORB_GAMMA2) == 0
                || strcmp(name, ORB_GAMMA3) == 0)
                return orb_err_set(err, "--ansatz, column %zu: %s on the"
                                   " right side (gamma3 must be given as a"
                                   " function of gamma1 alone)", col,
                                   name);
            if (strcmp(name, ORB_G3P) == 0 || strcmp(name, ORB_G3PP) == 0
                || strcmp(name, ORB_SIGMA) == 0)
                return orb_err_set(err, "--ansatz, column %zu: '%s' is a"
                                   " symbol of (5); choose another name for"
                                   " an ansatz constant", col, name);
            if (orb_param_index(name) >= 0 && strcmp(name, "c") != 0)
                return orb_err_set(err, "--ansatz, column %zu: '%s' is a"
                                   " parameter of the model; choose another"
                                   " name for an ansatz constant", col,
                                   name);
            if (n >= sizeof(name))
                return orb_err_set(err, "--ansatz, column %zu: name too"
                                   " long", col);
            add_const(a, rhs + s, n);
            continue;
        }
        if (ch == '*' && rhs[k + 1] == '*')
            return orb_err_set(err, "--ansatz, column %zu: write powers"
                               " with '^'", col);
        if (ch == '^')
        {
            const char * why = check_exponent(rhs, k);
            if (why != NULL)
                return orb_err_set(err, "--ansatz, column %zu: %s", col,
                                   why);
        }
        else if (ch == '#')
            return orb_err_set(err, "--ansatz, column %zu: unexpected '#'",
                               col);
        k++;
    }
    return 0;
}

/* The largest total degree of N and M in gamma1 and the constants. */
#define ORB_ANSATZ_MAX_DEGREE 100

/* Sets a->degree and a->rational and checks that the text is a
   polynomial in gamma1 with coefficients polynomial in the constants, or
   (gamma3 = N/M only) a quotient of two such with M of positive degree in
   gamma1. */
static int check_poly(orb_ansatz_t a, orb_err_t err)
{
    sym_expr e = NULL, * v = malloc(sizeof(sym_expr) * (a->nconst + 1));
    fmpq_mpoly_ctx_t ctx;
    fmpq_mpoly_t p, q;
    slong i, x = a->nconst;
    long dc = named_division(a->rhs);
    size_t col = a->rhs_col + (dc >= 0 ? (size_t) dc : 0);
    int st, bad = 0;

    if ((st = sym_parse(&e, a->rhs)) != SYM_OK)
    {
        size_t c = sym_last_error_column();
        if (c > 0)
            orb_err_set(err, "--ansatz, column %zu: %s", a->rhs_col + c - 1,
                        sym_last_error());
        else
            orb_err_set(err, "--ansatz, column %zu: %s", a->rhs_col,
                        sym_last_error());
        free(v);
        return 1;
    }
    for (i = 0; i < a->nconst; i++)
        sym_symbol(v + i, a->names[i]);
    sym_symbol(v + a->nconst, ORB_GAMMA1);
    fmpq_mpoly_ctx_init(ctx, a->nconst + 1, ORD_LEX);
    fmpq_mpoly_init(p, ctx);
    fmpq_mpoly_init(q, ctx);
    st = sym_get_fmpq_mpoly_frac(p, q, e, v, a->nconst + 1, ctx);
    if (st != SYM_OK)
        bad = orb_err_set(err, "--ansatz, column %zu: not a rational"
                          " function of gamma1 and the constants (%s)", col,
                          sym_last_error());
    else if (!fmpq_mpoly_is_fmpq(q, ctx)
             && fmpq_mpoly_degree_si(q, x, ctx) <= 0)
        bad = orb_err_set(err, "--ansatz, column %zu: division by an"
                          " expression in the constants alone: write the"
                          " coefficients of gamma1 as polynomials in the"
                          " constants (for c0/d use one constant)", col);
    else if (!fmpq_mpoly_is_fmpq(q, ctx) && a->square)
        bad = orb_err_set(err, "--ansatz, column %zu: gamma3^2 = P needs a"
                          " polynomial P in gamma1 (a quotient is read for"
                          " gamma3 = N/M only)", col);
    else if (fmpq_mpoly_total_degree_si(p, ctx) > ORB_ANSATZ_MAX_DEGREE
             || fmpq_mpoly_total_degree_si(q, ctx) > ORB_ANSATZ_MAX_DEGREE)
        bad = orb_err_set(err, "--ansatz, column %zu: total degree above"
                          " %d in gamma1 and the constants (the derived"
                          " system would not fit in memory)", a->rhs_col,
                          ORB_ANSATZ_MAX_DEGREE);
    else
    {
        a->rational = !fmpq_mpoly_is_fmpq(q, ctx);
        a->degree = fmpq_mpoly_degree_si(p, x, ctx);
        if (a->rational && fmpq_mpoly_degree_si(q, x, ctx) > a->degree)
            a->degree = fmpq_mpoly_degree_si(q, x, ctx);
        if (a->degree < 0)
            a->degree = 0;
    }
    fmpq_mpoly_clear(p, ctx);
    fmpq_mpoly_clear(q, ctx);
    fmpq_mpoly_ctx_clear(ctx);
    for (i = 0; i <= a->nconst; i++)
        sym_free(v[i]);
    free(v);
    sym_free(e);
    return bad;
}

int orb_ansatz_parse_poly(orb_ansatz_t a, const char * text, orb_err_t err)
{
    const char * p = text, * rhs;
    size_t len, col;
    const char * why;

    orb_ansatz_clear(a);
    orb_ansatz_init(a);
    while (isspace((unsigned char) *p))
        p++;
    if (strncmp(p, "gamma3", 6) != 0)
        return orb_err_set(err, "--ansatz, column %zu: expected 'gamma3 ="
                           " ...'", (size_t) (p - text) + 1);
    p += 6;
    while (isspace((unsigned char) *p))
        p++;
    if (*p == '^')
    {
        /* gamma3^2 = P */
        p++;
        while (isspace((unsigned char) *p))
            p++;
        if (*p != '2' || isalnum((unsigned char) p[1]) || p[1] == '.')
            return orb_err_set(err, "--ansatz, column %zu: only gamma3 = P"
                               " and gamma3^2 = P are supported",
                               (size_t) (p - text) + 1);
        a->square = 1;
        p++;
        while (isspace((unsigned char) *p))
            p++;
    }
    if (*p != '=')
        return orb_err_set(err, "--ansatz, column %zu: expected '='",
                           (size_t) (p - text) + 1);
    rhs = p + 1;
    while (isspace((unsigned char) *rhs))
        rhs++;
    len = strlen(rhs);
    while (len > 0 && isspace((unsigned char) rhs[len - 1]))
        len--;
    if (len == 0)
        return orb_err_set(err, "--ansatz, column %zu: expected a"
                           " polynomial in gamma1", (size_t) (rhs - text)
                           + 1);
    a->rhs = dup_n(rhs, len);
    a->rhs_col = (size_t) (rhs - text) + 1;
    /* a number, read as an exact decimal or fraction like --set */
    if (orb_parse_rational(a->number, a->rhs, &col, &why) == 0
        && a->square)
        return orb_err_set(err, "--ansatz, column %zu: gamma3^2 = %s: P is"
                           " a number, the orbit is the two circles gamma3"
                           " = +-sqrt(P) (or none): use gamma3 = VALUE or"
                           " gamma3 = c", a->rhs_col, a->rhs);
    if (orb_parse_rational(a->number, a->rhs, &col, &why) == 0)
    {
        a->is_number = 1;
        alloc_values(a);
        return 0;
    }
    if (strspn(a->rhs, "0123456789./eE+-") == len)
        return orb_err_set(err, "--ansatz, column %zu: %s in '%s'",
                           a->rhs_col + col, why, a->rhs);
    if (scan_rhs(a, a->rhs, a->rhs_col, err))
        return 1;
    alloc_values(a);
    return check_poly(a, err);
}

slong orb_ansatz_const_index(const orb_ansatz_t a, const char * name)
{
    slong i;
    for (i = 0; i < a->nconst; i++)
        if (strcmp(a->names[i], name) == 0)
            return i;
    return -1;
}

/* Trims s[0..n); returns the start, sets *len. */
static const char * trim(const char * s, size_t n, size_t * len)
{
    while (n > 0 && isspace((unsigned char) *s))
        s++, n--;
    while (n > 0 && isspace((unsigned char) s[n - 1]))
        n--;
    *len = n;
    return s;
}

int orb_ansatz_set_list(orb_ansatz_t a, orb_model_t m, const char * list,
                        orb_err_t err)
{
    const char * p = list;
    while (*p != '\0')
    {
        const char * end = strchr(p, ',');
        const char * eq, * key, * val;
        size_t n = end ? (size_t) (end - p) : strlen(p), klen, vlen, col;
        char kbuf[64], * vbuf;
        const char * why;
        slong i;
        orb_err_t sub;

        eq = memchr(p, '=', n);
        if (eq == NULL)
            return orb_err_set(err, "--set, column %zu: expected NAME=VALUE",
                               (size_t) (p - list) + 1);
        key = trim(p, eq - p, &klen);
        val = trim(eq + 1, n - (eq + 1 - p), &vlen);
        if (klen == 0 || klen >= sizeof(kbuf))
            return orb_err_set(err, "--set, column %zu: bad parameter name",
                               (size_t) (p - list) + 1);
        memcpy(kbuf, key, klen);
        kbuf[klen] = '\0';
        if (orb_set_list_repeats(list, key, klen))
            return orb_err_set(err, "--set, column %zu: %s is given twice",
                               (size_t) (key - list) + 1, kbuf);
        vbuf = dup_n(val, vlen);
        i = orb_param_index(kbuf) < 0 ? orb_ansatz_const_index(a, kbuf) : -1;
        if (i >= 0 && orb_parse_rational(a->value + i, vbuf, &col, &why))
        {
            orb_err_set(err, "--set, column %zu: value of %s, column %zu: %s"
                        " in '%s'", (size_t) (key - list) + 1, kbuf, col + 1,
                        why, vbuf);
            free(vbuf);
            return 1;
        }
        if (i >= 0)
            a->known[i] = 1;
        else if (orb_model_set(m, kbuf, vbuf, sub))
        {
            free(vbuf);
            return orb_err_set(err, "--set, column %zu: %s",
                               (size_t) (key - list) + 1, sub->msg);
        }
        free(vbuf);
        p = end ? end + 1 : p + n;
    }
    return 0;
}

int orb_ansatz_bind(orb_ansatz_t a, orb_model_t m, orb_err_t err)
{
    slong k;
    for (k = 0; k < a->nconst; k++)
        if (orb_model_param_find(m, a->names[k]) >= ORB_NPARAMS)
            return orb_err_set(err, "--ansatz: '%s' is a parameter declared"
                               " by the model %s; choose another name for"
                               " an ansatz constant", a->names[k], m->name);
    if (a->is_number)
    {
        /* gamma3 = VALUE is gamma3 = c with c given */
        char * t = a->rhs;
        a->rhs = NULL;
        if (orb_model_set(m, "c", t, err))
        {
            free(t);
            return 1;
        }
        free(t);
        orb_ansatz_set_circle(a);
    }
    return 0;
}

slong orb_ansatz_known_list(const char ** names, fmpq * vals,
                            const orb_model_t m, const orb_ansatz_t a)
{
    slong n = orb_model_known_list(names, vals, m), k;
    for (k = 0; k < a->nconst; k++)
        if (a->known[k] && strcmp(a->names[k], "c") != 0)
        {
            names[n] = a->names[k];
            vals[n] = a->value[k];      /* shallow: read only */
            n++;
        }
    return n;
}
