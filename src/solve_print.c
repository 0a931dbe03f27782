/*
    solve_print.c: text of branches (relations "x = expr"), their canonical
    text and content-derived id, and printing.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include "solve.h"

/* A growable string. */
typedef struct
{
    char * s;
    size_t len, alloc;
}
sbuf;

static void sb_add(sbuf * b, const char * t)
{
    size_t n = strlen(t);
    if (b->len + n + 1 > b->alloc)
    {
        b->alloc = 2 * (b->len + n + 1);
        b->s = realloc(b->s, b->alloc);
    }
    memcpy(b->s + b->len, t, n + 1);
    b->len += n;
}

static void sb_add_poly(sbuf * b, const fmpq_mpoly_t p,
                        const char * const * names,
                        const fmpq_mpoly_ctx_t ctx)
{
    char * t = fmpq_mpoly_get_str_pretty(p, (const char **) names, ctx);
    sb_add(b, t);
    flint_free(t);
}

char * orb_branch_rel_str(const orb_branch_t b, slong i,
                          const char * const * names,
                          const fmpq_mpoly_ctx_t ctx)
{
    sbuf s = { NULL, 0, 0 };
    int frac = !fmpq_mpoly_is_one(b->rel_den->p + i, ctx);
    sb_add(&s, names[b->rel_var[i]]);
    sb_add(&s, " = ");
    if (frac && fmpq_mpoly_length(b->rel_num->p + i, ctx) > 1)
    {
        sb_add(&s, "(");
        sb_add_poly(&s, b->rel_num->p + i, names, ctx);
        sb_add(&s, ")");
    }
    else
        sb_add_poly(&s, b->rel_num->p + i, names, ctx);
    if (frac)
    {
        sb_add(&s, "/(");
        sb_add_poly(&s, b->rel_den->p + i, names, ctx);
        sb_add(&s, ")");
    }
    return s.s;
}

static int cmp_str(const void * a, const void * b)
{
    return strcmp(*(char * const *) a, *(char * const *) b);
}

/* Appends the sorted lines of the n strings v[] (freed) to s. */
static void add_sorted(sbuf * s, const char * head, char ** v, slong n)
{
    slong i;
    qsort(v, n, sizeof(char *), cmp_str);
    sb_add(s, head);
    for (i = 0; i < n; i++)
    {
        sb_add(s, v[i]);
        sb_add(s, ";");
        free(v[i]);
    }
    sb_add(s, "\n");
}

static char * poly_str(const fmpq_mpoly_t p, const char * const * names,
                       const fmpq_mpoly_ctx_t ctx)
{
    sbuf s = { NULL, 0, 0 };
    sb_add(&s, "");
    sb_add_poly(&s, p, names, ctx);
    return s.s;
}

char * orb_branch_canonical_str(const orb_branch_t b,
                                const char * const * names,
                                const fmpq_mpoly_ctx_t ctx)
{
    sbuf s = { NULL, 0, 0 };
    slong n = FLINT_MAX(FLINT_MAX(b->nrel, b->tri->len),
                        FLINT_MAX(b->nz->len, b->eqs->len)), i;
    char ** v = malloc(sizeof(char *) * (n > 0 ? n : 1));

    sb_add(&s, "");
    for (i = 0; i < b->nrel; i++)
        v[i] = orb_branch_rel_str(b, i, names, ctx);
    add_sorted(&s, "rel:", v, b->nrel);
    for (i = 0; i < b->tri->len; i++)
        v[i] = poly_str(b->tri->p + i, names, ctx);
    add_sorted(&s, "tri:", v, b->tri->len);
    for (i = 0; i < b->nz->len; i++)
        v[i] = poly_str(b->nz->p + i, names, ctx);
    add_sorted(&s, "nonzero:", v, b->nz->len);
    for (i = 0; i < b->eqs->len; i++)
        v[i] = poly_str(b->eqs->p + i, names, ctx);
    add_sorted(&s, "open:", v, b->eqs->len);
    free(v);
    return s.s;
}

/* 64-bit FNV-1a hash of the canonical text, in hex. */
void orb_branch_set_id(orb_branch_t b, const char * const * names,
                       const fmpq_mpoly_ctx_t ctx)
{
    char * s = orb_branch_canonical_str(b, names, ctx);
    unsigned long long h = 14695981039346656037ULL;
    const unsigned char * p;
    for (p = (const unsigned char *) s; *p; p++)
    {
        h ^= *p;
        h *= 1099511628211ULL;
    }
    sprintf(b->id, "%016llx", h);
    free(s);
}

static void print_list(FILE * fp, const char * head,
                       const orb_solve_pvec_t v, const char * tail,
                       const char * const * names,
                       const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    char * t;
    for (i = 0; i < v->len; i++)
    {
        t = fmpq_mpoly_get_str_pretty(v->p + i, (const char **) names, ctx);
        fprintf(fp, "  %s%s%s\n", head, t, tail);
        flint_free(t);
    }
}

void orb_branch_fprint(FILE * fp, const orb_branch_t b,
                       const char * const * names,
                       const fmpq_mpoly_ctx_t ctx)
{
    slong i, j;
    char * t;
    fprintf(fp, "branch %s%s: dim %ld, free:", b->id,
            b->open ? " (OPEN, unfinished)" : "", (long) orb_branch_dim(b));
    for (i = 0; i < b->nvars; i++)
        if (!orb_branch_is_dependent(b, i))
            fprintf(fp, " %s", names[i]);
    fprintf(fp, "\n");
    if (b->limit_of[0] != '\0')
        fprintf(fp, "  in the closure of branch %s (limits of its points "
                "where a denominator of it vanishes)\n", b->limit_of);
    for (i = 0; i < b->nrel; i++)
    {
        t = orb_branch_rel_str(b, i, names, ctx);
        fprintf(fp, "  %s\n", t);
        free(t);
    }
    for (j = 0; j < b->tri->len; j++)
    {
        t = fmpq_mpoly_get_str_pretty(b->tri->p + j, (const char **) names,
                                      ctx);
        fprintf(fp, "  %s = 0  (in %s)\n", t, names[b->tri_var[j]]);
        flint_free(t);
    }
    print_list(fp, "", b->nz, " != 0", names, ctx);
    print_list(fp, "open: ", b->eqs, " = 0", names, ctx);
}

const char * orb_solve_status_word(int status, const char * limit)
{
    if (status == ORB_SOLVE_COMPLETE)
        return "complete";
    if (limit != NULL && strcmp(limit, "time limit") == 0)
        return "INCOMPLETE (time limit)";
    if (limit != NULL && strcmp(limit, "branch limit") == 0)
        return "INCOMPLETE (branch limit)";
    return "INCOMPLETE (step limit)";
}

void orb_solve_result_fprint(FILE * fp, const orb_solve_result_t res)
{
    slong i;
    fprintf(fp, "%s: %ld branches (%ld open, %ld in the closure of "
            "another), %ld steps, %ld redundant removed\n",
            orb_solve_status_word(res->status, res->limit), (long) res->len,
            (long) res->nopen, (long) res->nlimit, (long) res->steps,
            (long) res->nredundant);
    for (i = 0; i < res->len; i++)
        orb_branch_fprint(fp, res->b + i, (const char * const *) res->names,
                          res->ctx);
}
