/* certify_box_input.c: values NAME=[lo,hi] in --set, the box of a
   certificate, and NAME=~VALUE, an algebraic point (certify.h). */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include "certify.h"
#include "branch_find.h"

void orb_cert_box_free(orb_cert_box_struct * x)
{
    if (x == NULL)
        return;
    free(x->var);
    free(x->vary);
    _fmpq_vec_clear(x->lo, x->nalloc);
    _fmpq_vec_clear(x->hi, x->nalloc);
    if (x->x != NULL)
        _arb_vec_clear(x->x, x->nalloc + 2);
    arb_poly_clear(x->gnum);
    arb_poly_clear(x->gden);
    free(x->gtext);
    if (x->sel_roots != NULL)
        _acb_vec_clear(x->sel_roots, x->sel_nroots);
    if (x->mroots != NULL)
        _acb_vec_clear(x->mroots, x->sel_nroots);
    if (x->droots != NULL)
        _acb_vec_clear(x->droots, x->sel_nroots * x->n);
    if (x->dw != NULL)
        _arb_vec_clear(x->dw, x->n);
    free(x);
}

/* Prints "orbital: job: --set, column col: ..." and returns 1. */
static int bad_at(const char * job, size_t col, const char * fmt,
                  const char * a, const char * b)
{
    fprintf(stderr, "orbital: %s: --set, column %zu: ", job, col);
    fprintf(stderr, fmt, a, b);
    fprintf(stderr, "\n");
    return 1;
}

/* Checks that the brackets of list are balanced and not nested. */
static int check_brackets(const char * list, const char * job)
{
    size_t i, open = 0;
    int depth = 0;
    for (i = 0; list[i] != '\0'; i++)
    {
        if (list[i] == '[')
        {
            if (depth)
                return bad_at(job, i + 1, "'[' inside an interval (an"
                              " interval is [lo,hi])%s%s", "", "");
            depth = 1;
            open = i;
        }
        else if (list[i] == ']')
        {
            if (!depth)
                return bad_at(job, i + 1, "unbalanced ']' (no '['"
                              " before it)%s%s", "", "");
            depth = 0;
        }
    }
    if (depth)
        return bad_at(job, open + 1, "unbalanced '[' (no ']' closes"
                      " it)%s%s", "", "");
    return 0;
}

/* Parses the end [s, s + n) of an interval of name at column col. */
static int parse_end(fmpq_t x, const char * s, size_t n, size_t col,
                     const char * which, const char * name,
                     const char * job)
{
    char * t = malloc(n + 1), msg[160];
    const char * why;
    size_t at;
    int r;
    memcpy(t, s, n);
    t[n] = '\0';
    r = orb_parse_rational(x, t, &at, &why);
    if (r)
    {
        snprintf(msg, sizeof(msg), "%s in the %s end of the interval of",
                 why, which);
        bad_at(job, col + at, "%s %s", msg, name);
    }
    free(t);
    return r;
}

/* Copies the name of the item starting at p (its '=' at eq), without
   the spaces around it, into key (at most size - 1 characters); returns
   the start of the name. */
static const char * item_key(char * key, size_t size, const char * p,
                             const char * eq)
{
    size_t klen;
    while (p < eq && isspace((unsigned char) *p))
        p++;
    klen = eq - p;
    while (klen > 0 && isspace((unsigned char) p[klen - 1]))
        klen--;
    if (klen >= size)
        klen = size - 1;
    memcpy(key, p, klen);
    key[klen] = '\0';
    return p;
}

/* The record of one name: the last item for it wins. */
typedef struct
{
    int interval;
    fmpq_t lo, hi;
}
rec_t;

/* Reads the items of list; intervals are recorded in rec[] (by
   parameter index) and overwritten in out by their lower end, padded
   with spaces so that the columns of later items stay the same. */
static int read_items(rec_t * rec, char * out, const char * list,
                      const char * job)
{
    const char * p = list;
    while (*p != '\0')
    {
        const char * end = p, * eq, * v, * ve, * comma;
        char key[64];
        int k;
        while (*end != '\0' && *end != ',')
            end += *end == '[' ? strcspn(end, "]") : 1;
        eq = memchr(p, '=', end - p);
        if (eq == NULL)
        {
            p = *end ? end + 1 : end;
            continue;       /* orb_model_set_list names the problem */
        }
        v = eq + 1;
        while (v < end && isspace((unsigned char) *v))
            v++;
        ve = end;
        while (ve > v && isspace((unsigned char) ve[-1]))
            ve--;
        p = item_key(key, sizeof(key), p, eq);
        k = orb_param_index(key);
        if (memchr(v, '[', ve - v) == NULL)
        {
            if (k >= 0)
                rec[k].interval = 0;
            p = *end ? end + 1 : end;
            continue;
        }
        comma = memchr(v, ',', ve - v);
        if (*v != '[' || ve[-1] != ']' || comma == NULL
            || memchr(comma + 1, ',', ve - comma - 1) != NULL)
            return bad_at(job, (size_t) (v - list) + 1, "expected"
                          " [lo,hi] (two numbers) as the value of %s%s",
                          key, "");
        if (k < 0)
            return bad_at(job, (size_t) (p - list) + 1, "unknown"
                          " parameter '%s'%s", key, "");
        if (parse_end(rec[k].lo, v + 1, comma - v - 1,
                      (size_t) (v - list) + 2, "lower", key, job)
            || parse_end(rec[k].hi, comma + 1, ve - comma - 2,
                         (size_t) (comma - list) + 2, "upper", key, job))
            return 1;
        if (fmpq_cmp(rec[k].lo, rec[k].hi) > 0)
        {
            char * a = fmpq_get_str(NULL, 10, rec[k].lo);
            char * b = fmpq_get_str(NULL, 10, rec[k].hi);
            char msg[200];
            snprintf(msg, sizeof(msg), "%.80s > hi = %.80s", a, b);
            flint_free(a);
            flint_free(b);
            return bad_at(job, (size_t) (v - list) + 1, "the interval of"
                          " %s is empty: lo = %s (an interval needs lo <="
                          " hi)", key, msg);
        }
        rec[k].interval = 1;
        {
            /* the lower end in place of the interval */
            size_t off = v - list, n = ve - v, lo = comma - v - 1;
            memset(out + off, ' ', n);
            memcpy(out + off, v + 1, lo);
        }
        p = *end ? end + 1 : end;
    }
    return 0;
}

int orb_cert_alg_mark(orb_cert_t c, char * out, const char * list,
                      const orb_polysys_t S, const char * job)
{
    const char * p = list;
    while (*p != '\0')
    {
        const char * end = p, * eq, * v;
        char key[64];
        slong i;
        while (*end != '\0' && *end != ',')
            end += *end == '[' ? strcspn(end, "]") : 1;
        eq = memchr(p, '=', end - p);
        v = eq == NULL ? end : eq + 1;
        while (v < end && isspace((unsigned char) *v))
            v++;
        if (eq == NULL || v == end || *v != '~')
        {
            p = *end ? end + 1 : end;
            continue;
        }
        p = item_key(key, sizeof(key), p, eq);
        i = orb_polysys_var(S, key);
        if (i < 0)
        {
            fprintf(stderr, "orbital: %s: --set, column %zu: '%s' is not"
                    " an unknown of the system (only an unknown of a"
                    " triangular relation is given as ~VALUE)\n", job,
                    (size_t) (p - list) + 1, key);
            return 1;
        }
        orb_cert_alg_alloc(c, S);
        c->alg->approx[i] = 1;
        out[v - list] = ' ';
        p = *end ? end + 1 : end;
    }
    return 0;
}

int orb_cert_values(orb_cert_t c, fmpq * vals, int * given,
                    const char * list, const orb_polysys_t S,
                    const orb_branch_t b, const char * job)
{
    rec_t rec[ORB_NPARAMS];
    char * out;
    slong i, nbox = 0;
    int k, bad, any = 0;

    if (check_brackets(list, job))
        return 1;
    for (k = 0; k < ORB_NPARAMS; k++)
    {
        rec[k].interval = 0;
        fmpq_init(rec[k].lo);
        fmpq_init(rec[k].hi);
    }
    out = strdup(list);
    bad = read_items(rec, out, list, job)
          || orb_cert_alg_mark(c, out, list, S, job);
    if (!bad)
        bad = orb_branch_values(vals, given, out, S, b, job);
    for (k = 0; k < ORB_NPARAMS && !bad; k++)
        if (rec[k].interval)
        {
            any = 1;
            nbox += !fmpq_equal(rec[k].lo, rec[k].hi);
        }
    if (!bad && nbox > 0 && (c->in.force != NULL || c->in.perturb != NULL))
    {
        fprintf(stderr, "orbital: %s: --force and --perturb take a point,"
                " not a box: give the free values as numbers\n", job);
        bad = 1;
    }
    if (!bad && any)
    {
        orb_cert_box_struct * x = calloc(1, sizeof(orb_cert_box_struct));
        x->nalloc = S->nvars;
        x->var = calloc(S->nvars + 1, sizeof(int));
        x->vary = calloc(S->nvars + 1, sizeof(int));
        x->lo = _fmpq_vec_init(S->nvars);
        x->hi = _fmpq_vec_init(S->nvars);
        x->den_bad = -1;
        arb_poly_init(x->gnum);
        arb_poly_init(x->gden);
        for (k = 0; k < ORB_NPARAMS; k++)
        {
            if (!rec[k].interval)
                continue;
            i = orb_polysys_var(S, orb_param_names[k]);
            fmpq_set(x->lo + i, rec[k].lo);
            fmpq_set(x->hi + i, rec[k].hi);
            fmpq_add(vals + i, rec[k].lo, rec[k].hi);
            fmpq_div_2exp(vals + i, vals + i, 1);
            if (!fmpq_equal(rec[k].lo, rec[k].hi))
            {
                x->var[i] = x->vary[i] = 1;
                x->n++;
            }
        }
        if (x->n == 0)
            orb_cert_box_free(x);   /* only [q,q]: the point q */
        else
            c->box = x;
    }
    for (k = 0; k < ORB_NPARAMS; k++)
    {
        fmpq_clear(rec[k].lo);
        fmpq_clear(rec[k].hi);
    }
    free(out);
    return bad;
}
