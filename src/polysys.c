/* polysys.c: polynomial systems in named unknowns. */
#include <stdlib.h>
#include <string.h>
#include "polysys.h"

static char * dup_str(const char * s)
{
    size_t n = strlen(s) + 1;
    char * r = malloc(n);
    memcpy(r, s, n);
    return r;
}

void orb_polysys_init(orb_polysys_t S, slong nvars,
                      const char * const * names)
{
    slong i;
    S->nvars = nvars;
    S->names = malloc(sizeof(char *) * (nvars > 0 ? nvars : 1));
    for (i = 0; i < nvars; i++)
        S->names[i] = dup_str(names[i]);
    fmpq_mpoly_ctx_init(S->ctx, nvars > 0 ? nvars : 1, ORD_LEX);
    S->neqs = S->eqs_alloc = 0;
    S->eqs = NULL;
    S->eq_origin = NULL;
    S->nnonzero = S->nonzero_alloc = 0;
    S->nonzero = NULL;
    S->nonzero_origin = NULL;
}

void orb_polysys_clear(orb_polysys_t S)
{
    slong i;
    for (i = 0; i < S->neqs; i++)
    {
        fmpq_mpoly_clear(S->eqs + i, S->ctx);
        free(S->eq_origin[i]);
    }
    for (i = 0; i < S->nnonzero; i++)
    {
        fmpq_mpoly_clear(S->nonzero + i, S->ctx);
        free(S->nonzero_origin[i]);
    }
    free(S->eqs);
    free(S->eq_origin);
    free(S->nonzero);
    free(S->nonzero_origin);
    for (i = 0; i < S->nvars; i++)
        free(S->names[i]);
    free(S->names);
    fmpq_mpoly_ctx_clear(S->ctx);
}

/* Appends a copy of p with origin to the list (*v, *orig, *n, *alloc). */
static void push(fmpq_mpoly_struct ** v, char *** orig, slong * n,
                 slong * alloc, const fmpq_mpoly_t p, const char * origin,
                 const fmpq_mpoly_ctx_t ctx)
{
    if (*n == *alloc)
    {
        *alloc = *alloc ? 2 * *alloc : 8;
        *v = realloc(*v, sizeof(fmpq_mpoly_struct) * *alloc);
        *orig = realloc(*orig, sizeof(char *) * *alloc);
    }
    fmpq_mpoly_init(*v + *n, ctx);
    fmpq_mpoly_set(*v + *n, p, ctx);
    (*orig)[*n] = dup_str(origin ? origin : "");
    (*n)++;
}

void orb_polysys_add_eq(orb_polysys_t S, const fmpq_mpoly_t p,
                        const char * origin)
{
    push(&S->eqs, &S->eq_origin, &S->neqs, &S->eqs_alloc, p, origin, S->ctx);
}

void orb_polysys_add_nonzero(orb_polysys_t S, const fmpq_mpoly_t p,
                             const char * origin)
{
    push(&S->nonzero, &S->nonzero_origin, &S->nnonzero, &S->nonzero_alloc,
         p, origin, S->ctx);
}

slong orb_polysys_var(const orb_polysys_t S, const char * name)
{
    slong i;
    for (i = 0; i < S->nvars; i++)
        if (strcmp(S->names[i], name) == 0)
            return i;
    return -1;
}
