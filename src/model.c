/* model.c: the model's parameters, potential V and vector l. */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include "orbital.h"

static const char default_V[] =
    "s1*gamma1 + s2*gamma2 + s3*gamma3"
    " + (J11*gamma1^2 + J22*gamma2^2 + J33*gamma3^2)/2"
    " + J12*gamma1*gamma2 + J13*gamma1*gamma3 + J23*gamma2*gamma3";
static const char * const default_l[3] =
{
    "k1 - (K11*gamma1 + K12*gamma2 + K13*gamma3)/2",
    "k2 - (K12*gamma1 + K22*gamma2 + K23*gamma3)/2",
    "k3 - (K13*gamma1 + K23*gamma2 + K33*gamma3)/2"
};

static char * dup_str(const char * s)
{
    size_t n = strlen(s) + 1;
    char * r = malloc(n);
    memcpy(r, s, n);
    return r;
}

void orb_model_init(orb_model_t m)
{
    int i;
    m->name = dup_str("fluid");
    for (i = 0; i < ORB_NPARAMS_MAX; i++)
    {
        m->known[i] = 0;
        fmpq_init(m->value + i);
        m->text[i] = NULL;
    }
    m->nextra = 0;
    for (i = 0; i < ORB_MAX_EXTRA; i++)
        m->extra[i] = NULL;
    m->V = dup_str(default_V);
    for (i = 0; i < 3; i++)
        m->l[i] = dup_str(default_l[i]);
}

void orb_model_clear(orb_model_t m)
{
    int i;
    free(m->name);
    for (i = 0; i < ORB_NPARAMS_MAX; i++)
    {
        fmpq_clear(m->value + i);
        free(m->text[i]);
    }
    for (i = 0; i < ORB_MAX_EXTRA; i++)
        free(m->extra[i]);
    free(m->V);
    for (i = 0; i < 3; i++)
        free(m->l[i]);
}

void orb_model_set_copy(orb_model_t dst, const orb_model_t src)
{
    int i;
    if (dst == src)
        return;
    free(dst->name);
    dst->name = dup_str(src->name);
    for (i = 0; i < ORB_NPARAMS_MAX; i++)
    {
        dst->known[i] = src->known[i];
        fmpq_set(dst->value + i, src->value + i);
        free(dst->text[i]);
        dst->text[i] = src->text[i] ? dup_str(src->text[i]) : NULL;
    }
    dst->nextra = src->nextra;
    for (i = 0; i < ORB_MAX_EXTRA; i++)
    {
        free(dst->extra[i]);
        dst->extra[i] = src->extra[i] ? dup_str(src->extra[i]) : NULL;
    }
    free(dst->V);
    dst->V = dup_str(src->V);
    for (i = 0; i < 3; i++)
    {
        free(dst->l[i]);
        dst->l[i] = dup_str(src->l[i]);
    }
}

slong orb_model_nparams(const orb_model_t m)
{
    return ORB_NPARAMS + m->nextra;
}

const char * orb_model_param_name(const orb_model_t m, slong i)
{
    return i < ORB_NPARAMS ? orb_param_names[i] : m->extra[i - ORB_NPARAMS];
}

slong orb_model_param_find(const orb_model_t m, const char * name)
{
    slong i = orb_param_index(name);
    for (i = i >= 0 ? i : 0; i < orb_model_nparams(m); i++)
        if (strcmp(orb_model_param_name(m, i), name) == 0)
            return i;
    return -1;
}

int orb_model_declare(orb_model_t m, const char * name, orb_err_t err)
{
    size_t k;
    if (!(isalpha((unsigned char) name[0]) || name[0] == '_'))
        return orb_err_set(err, "'%s' is not a name", name);
    for (k = 0; name[k] != '\0'; k++)
        if (!isalnum((unsigned char) name[k]) && name[k] != '_')
            return orb_err_set(err, "'%s' is not a name", name);
    if (orb_param_index(name) >= 0)
        return orb_err_set(err, "'%s' is one of the 24 parameters; it needs"
                           " no declaration", name);
    if (strncmp(name, "gamma", 5) == 0 || strcmp(name, "sigma") == 0)
        return orb_err_set(err, "'%s' is reserved for the variables of"
                           " (5)", name);
    if (orb_model_param_find(m, name) >= 0)
        return orb_err_set(err, "'%s' is declared twice", name);
    if (m->nextra >= ORB_MAX_EXTRA)
        return orb_err_set(err, "more than %d declared parameters",
                           ORB_MAX_EXTRA);
    m->extra[m->nextra++] = dup_str(name);
    return 0;
}

int orb_model_set(orb_model_t m, const char * name, const char * text,
                  orb_err_t err)
{
    slong i = orb_model_param_find(m, name);
    size_t col;
    const char * why;
    fmpq_t x;

    if (i < 0)
        return orb_err_set(err, "unknown parameter '%s'", name);
    fmpq_init(x);
    if (orb_parse_rational(x, text, &col, &why))
    {
        fmpq_clear(x);
        return orb_err_set(err, "value of %s, column %zu: %s in '%s'",
                           name, col + 1, why, text);
    }
    fmpq_swap(m->value + i, x);
    fmpq_clear(x);
    m->known[i] = 1;
    free(m->text[i]);
    m->text[i] = dup_str(text);
    return 0;
}

/* Trims spaces from both ends of s[0..n) in place; returns the new start
   and sets *len. */
static const char * trim(const char * s, size_t n, size_t * len)
{
    while (n > 0 && isspace((unsigned char) *s))
        s++, n--;
    while (n > 0 && isspace((unsigned char) s[n - 1]))
        n--;
    *len = n;
    return s;
}

int orb_model_set_list(orb_model_t m, const char * list, orb_err_t err)
{
    const char * p = list;
    while (*p != '\0')
    {
        const char * end = strchr(p, ',');
        const char * eq;
        const char * key, * val;
        size_t n = end ? (size_t) (end - p) : strlen(p), klen, vlen;
        char kbuf[64], * vbuf;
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
        vbuf = malloc(vlen + 1);
        memcpy(vbuf, val, vlen);
        vbuf[vlen] = '\0';
        if (orb_model_set(m, kbuf, vbuf, sub))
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

/* The names an expression of m may use. */
static void allowed_names(const char ** names, size_t * n,
                          const orb_model_t m)
{
    slong i, np = orb_model_nparams(m);
    for (i = 0; i < np; i++)
        names[i] = orb_model_param_name(m, i);
    names[np] = ORB_GAMMA1;
    names[np + 1] = ORB_GAMMA2;
    names[np + 2] = ORB_GAMMA3;
    *n = np + 3;
}

/* Sets *deg to the total degree of e in gamma1, gamma2, gamma3 (scaling
   each by a fresh symbol t and taking the degree in t); returns a SYM_
   status (SYM_ERR_NOTPOLY when e is not polynomial in gamma). */
static int gamma_degree(long * deg, const sym_expr e)
{
    const char * g[3] = { ORB_GAMMA1, ORB_GAMMA2, ORB_GAMMA3 };
    sym_expr vars[3] = { NULL, NULL, NULL }, vals[3] = { NULL, NULL, NULL };
    sym_expr t = NULL, scaled = NULL;
    int i, st;

    st = sym_symbol(&t, "orbital_scale");
    for (i = 0; i < 3 && st == SYM_OK; i++)
    {
        st = sym_symbol(vars + i, g[i]);
        if (st == SYM_OK)
            st = sym_mul(vals + i, vars[i], t);
    }
    if (st == SYM_OK)
        st = sym_subs_list(&scaled, e, 3, vars, vals);
    if (st == SYM_OK)
        st = sym_degree(deg, scaled, t);
    for (i = 0; i < 3; i++)
    {
        sym_free(vars[i]);
        sym_free(vals[i]);
    }
    sym_free(t);
    sym_free(scaled);
    return st;
}

/* The largest degree in gamma of V (as for an ansatz, derive_ansatz.c). */
#define ORB_MODEL_MAX_DEGREE 100

int orb_model_check_expr(const orb_model_t m, const char * what,
                         const char * text, int affine, size_t * col,
                         orb_err_t err)
{
    const char * names[ORB_NPARAMS_MAX + 3];
    size_t n;
    sym_expr e = NULL;
    long deg;
    int st;

    *col = 0;
    allowed_names(names, &n, m);
    st = sym_parse_strict(&e, text, names, n);
    if (st != SYM_OK)
    {
        *col = sym_last_error_column();
        return orb_err_set(err, "%s: %s%s", what, sym_last_error(),
                           strstr(sym_last_error(), "unknown name") != NULL
                           ? " (a coefficient of its own is declared with"
                           " 'params = NAME, ...' first)" : "");
    }
    st = gamma_degree(&deg, e);
    sym_free(e);
    if (st != SYM_OK)
        return orb_err_set(err, "%s is not a polynomial in gamma1, gamma2,"
                           " gamma3 (%s)", what, sym_last_error());
    if (affine && deg > 1)
        return orb_err_set(err, "%s must be affine in gamma (degree %ld)",
                           what, deg);
    if (deg < 0 || deg > ORB_MODEL_MAX_DEGREE)
        return orb_err_set(err, "%s has a degree in gamma above %d (the"
                           " orbital equation would not fit in memory)",
                           what, ORB_MODEL_MAX_DEGREE);
    return 0;
}

int orb_model_validate(const orb_model_t m, orb_err_t err)
{
    static const char * const lname[3] = { "l1", "l2", "l3" };
    size_t col;
    int i;
    if (orb_model_check_expr(m, "V", m->V, 0, &col, err))
        return 1;
    for (i = 0; i < 3; i++)
        if (orb_model_check_expr(m, lname[i], m->l[i], 1, &col, err))
            return 1;
    return 0;
}

int orb_model_param_expr(sym_expr * res, const orb_model_t m, int i,
                         int use_values)
{
    if (use_values && m->known[i])
        return sym_set_fmpq(res, m->value + i);
    return sym_symbol(res, orb_param_names[i]);
}

slong orb_model_known_list(const char ** names, fmpq * vals,
                           const orb_model_t m)
{
    slong k, n = 0;
    for (k = 0; k < orb_model_nparams(m); k++)
        if (m->known[k])
        {
            names[n] = orb_model_param_name(m, k);
            vals[n] = m->value[k];
            n++;
        }
    return n;
}
