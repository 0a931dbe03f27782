/* explore_branch.c: one branch of a run as the report shows it. */
#include <stdlib.h>
#include <string.h>
#include "explore.h"

void orb_xstrs_push(orb_xstrs_struct * v, const char * s)
{
    v->s = realloc(v->s, sizeof(char *) * (v->n + 1));
    v->s[v->n++] = strdup(s);
}

static void xstrs_clear(orb_xstrs_struct * v)
{
    slong i;
    for (i = 0; i < v->n; i++)
        free(v->s[i]);
    free(v->s);
    v->s = NULL;
    v->n = 0;
}

void _orb_xbranch_clear(orb_xbranch_struct * b)
{
    xstrs_clear(&b->rel); xstrs_clear(&b->tri); xstrs_clear(&b->nz);
    xstrs_clear(&b->rel_tex); xstrs_clear(&b->tri_tex);
    xstrs_clear(&b->match);
    free(b->free_names);
}

/* LaTeX of num/den (polynomials of S) through the symbolic layer. */
static char * tex_ratio(const fmpq_mpoly_t num, const fmpq_mpoly_t den,
                        const orb_polysys_t S)
{
    sym_expr * v = calloc(S->nvars, sizeof(sym_expr)), n = NULL, d = NULL,
             q = NULL;
    char * out = NULL, * r;
    slong i;
    for (i = 0; i < S->nvars; i++)
        sym_symbol(v + i, S->names[i]);
    if (sym_set_fmpq_mpoly(&n, num, v, S->nvars, S->ctx) == 0
        && (den == NULL || sym_set_fmpq_mpoly(&d, den, v, S->nvars,
                                              S->ctx) == 0)
        && (den == NULL || sym_div(&q, n, d) == 0)
        && sym_get_str(&out, den ? q : n, SYM_FORMAT_LATEX) == 0)
    {
        r = strdup(out);
        sym_str_free(out);
    }
    else
        r = strdup("\\text{(not printable)}");
    sym_free(n); sym_free(d); sym_free(q);
    for (i = 0; i < S->nvars; i++)
        sym_free(v[i]);
    free(v);
    return r;
}

/* Returns a LaTeX name: K13 -> K_{13}, gamma1 -> \gamma_{1}, r0 -> r_{0}. */
static void tex_name(char * out, size_t n, const char * s)
{
    size_t k = strcspn(s, "0123456789");
    if (s[k] && k > 0)
        snprintf(out, n, "%s%.*s_{%s}", strncmp(s, "gamma", 5) ? ""
                 : "\\", (int) k, s, s + k);
    else
        snprintf(out, n, "%s", s);
}

void _orb_xbranch_set(orb_xbranch_struct * x, const orb_branch_t b,
                      const orb_polysys_t S, int circ)
{
    const char * const * names = (const char * const *) S->names;
    char buf[64];
    size_t len = 1;
    slong i;
    memset(x, 0, sizeof(orb_xbranch_struct));
    x->circ = circ;
    x->cls = -1;
    x->direct = -1;
    x->open = b->open;
    strcpy(x->id, b->id);
    strcpy(x->limit_of, b->limit_of);
    x->dim = orb_branch_dim(b);
    /* an unsolved branch is not checked: its equations are not solved,
       and substituting its relations into the system may swell */
    x->exact = !b->open && orb_branch_check(b, S->eqs, S->neqs, S->ctx);
    x->free_names = calloc(1, 1);
    for (i = 0; i < S->nvars; i++)
        if (!orb_branch_is_dependent(b, i))
        {
            len += strlen(names[i]) + 1;
            x->free_names = realloc(x->free_names, len);
            if (x->free_names[0])
                strcat(x->free_names, " ");
            strcat(x->free_names, names[i]);
        }
    for (i = 0; i < b->nrel; i++)
    {
        char * s = orb_branch_rel_str(b, i, names, S->ctx), * t, * u;
        orb_xstrs_push(&x->rel, s);
        free(s);
        t = tex_ratio(b->rel_num->p + i, b->rel_den->p + i, S);
        tex_name(buf, sizeof(buf), names[b->rel_var[i]]);
        u = malloc(strlen(t) + strlen(buf) + 8);
        sprintf(u, "%s &= %s", buf, t);
        orb_xstrs_push(&x->rel_tex, u);
        free(t);
        free(u);
    }
    for (i = 0; i < b->tri->len; i++)
    {
        char * s = fmpq_mpoly_get_str_pretty(b->tri->p + i,
                                             (const char **) names, S->ctx),
             * t = tex_ratio(b->tri->p + i, NULL, S), * u;
        char * w = malloc(strlen(s) + 8);
        sprintf(w, "%s = 0", s);
        orb_xstrs_push(&x->tri, w);
        u = malloc(strlen(t) + 8);
        sprintf(u, "%s &= 0", t);
        orb_xstrs_push(&x->tri_tex, u);
        flint_free(s);
        free(t); free(u); free(w);
    }
    for (i = 0; i < b->nz->len; i++)
    {
        char * s = fmpq_mpoly_get_str_pretty(b->nz->p + i,
                                             (const char **) names, S->ctx);
        orb_xstrs_push(&x->nz, s);
        flint_free(s);
    }
}
