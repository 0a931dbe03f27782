/*
    solve_factor.c: the distinct monic irreducible factors of a polynomial,
    remembered during one run of the solver.

    Every normalisation of a branch factors each of its equations again,
    and most of them are unchanged since the branch's previous step, or
    shared with its sibling branches.  While orb_solve runs, the results
    are kept in a direct-mapped table keyed by a hash of the polynomial
    and its context; a hit is confirmed by exact equality (same context,
    fmpq_mpoly_equal), so the factors returned are always those of p.
    The solver's worker threads share the table under a lock (the
    factorisation itself runs outside it).  Starts nest: a solve inside a
    solve (the containment test's arcs) keeps the outer table, and calls
    in its own context compute.  The outermost start and stop run while
    no other thread factors (orb_solve, outside its workers).  Outside
    orb_solve nothing is kept.  Before FLINT's factorisation a
    cheap test proves most equations of the solver irreducible: they are
    of degree 1 in some unknown.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <pthread.h>
#include "solve.h"

#define TABLE 4096

typedef struct
{
    const fmpq_mpoly_ctx_struct * ctx;
    ulong hash;
    fmpq_mpoly_t p;
    orb_solve_pvec_t fac;
    int used;
}
entry_struct;

static entry_struct * table = NULL;
static const fmpq_mpoly_ctx_struct * table_ctx = NULL;
static slong depth = 0;         /* starts not yet stopped */
static pthread_mutex_t table_lock = PTHREAD_MUTEX_INITIALIZER;

static ulong mix(ulong h, ulong x)
{
    h ^= x + UWORD(0x9e3779b97f4a7c15) + (h << 6) + (h >> 2);
    return h;
}

/* A hash of p: its length, bits, exponent words and coefficients modulo
   a prime. */
static ulong poly_hash(const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx)
{
    const fmpz_mpoly_struct * z = p->zpoly;
    slong N = mpoly_words_per_exp(z->bits, ctx->zctx->minfo), i;
    const ulong prime = UWORD(2305843009213693951);     /* 2^61 - 1 */
    ulong h = mix(0, (ulong) z->length);
    h = mix(h, (ulong) z->bits);
    h = mix(h, fmpz_fdiv_ui(fmpq_numref(p->content), prime));
    h = mix(h, fmpz_fdiv_ui(fmpq_denref(p->content), prime));
    for (i = 0; i < N * z->length; i++)
        h = mix(h, z->exps[i]);
    for (i = 0; i < z->length; i++)
        h = mix(h, fmpz_fdiv_ui(z->coeffs + i, prime));
    return h;
}

void orb_solve_factor_cache_start(const fmpq_mpoly_ctx_t ctx)
{
    pthread_mutex_lock(&table_lock);
    if (depth++ == 0)
    {
        table = calloc(TABLE, sizeof(entry_struct));
        table_ctx = ctx;
    }
    pthread_mutex_unlock(&table_lock);
}

void orb_solve_factor_cache_stop(void)
{
    slong i;
    pthread_mutex_lock(&table_lock);
    if (depth > 0 && --depth == 0)
    {
        for (i = 0; i < TABLE; i++)
            if (table[i].used)
            {
                fmpq_mpoly_clear(table[i].p, table_ctx);
                orb_solve_pvec_clear(table[i].fac, table_ctx);
            }
        free(table);
        table = NULL;
        table_ctx = NULL;
    }
    pthread_mutex_unlock(&table_lock);
}

/* Returns 1 if p is shown irreducible by a cheap test, 0 if not shown.
   If p = a x + b with a, b free of x and a != 0, any factorisation of p
   has one factor free of x, which divides a and b: so p is irreducible
   when gcd(a, b) is a constant.  The x with the shortest a is tried. */
static int linear_irreducible(const fmpq_mpoly_t p,
                              const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, v, x = -1, best = 0;
    slong * deg = flint_malloc(sizeof(slong) * n);
    fmpq_mpoly_t a, b, g;
    ulong e;
    int irr = 0;

    fmpq_mpoly_degrees_si(deg, p, ctx);
    fmpq_mpoly_init(a, ctx);
    fmpq_mpoly_init(b, ctx);
    fmpq_mpoly_init(g, ctx);
    for (v = 0; v < n && !irr; v++)
    {
        if (deg[v] != 1)
            continue;
        e = 1;
        fmpq_mpoly_get_coeff_vars_ui(a, p, &v, &e, 1, ctx);
        if (fmpq_mpoly_is_fmpq(a, ctx))
            irr = 1;
        else if (x < 0 || fmpq_mpoly_length(a, ctx) < best)
        {
            x = v;
            best = fmpq_mpoly_length(a, ctx);
        }
    }
    if (!irr && x >= 0)
    {
        e = 1;
        fmpq_mpoly_get_coeff_vars_ui(a, p, &x, &e, 1, ctx);
        e = 0;
        fmpq_mpoly_get_coeff_vars_ui(b, p, &x, &e, 1, ctx);
        irr = !fmpq_mpoly_is_zero(b, ctx)
              && fmpq_mpoly_gcd(g, a, b, ctx) && fmpq_mpoly_is_fmpq(g, ctx);
    }
    fmpq_mpoly_clear(a, ctx);
    fmpq_mpoly_clear(b, ctx);
    fmpq_mpoly_clear(g, ctx);
    flint_free(deg);
    return irr;
}

/* Sets out to the factors of p, computed. */
static void compute(orb_solve_pvec_t out, const fmpq_mpoly_t p,
                    const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_factor_t f;
    fmpq_mpoly_t g;
    slong i, j;
    if (!fmpq_mpoly_is_fmpq(p, ctx) && linear_irreducible(p, ctx))
    {
        fmpq_mpoly_init(g, ctx);
        fmpq_mpoly_make_monic(g, p, ctx);
        orb_solve_pvec_push(out, g, ctx);
        fmpq_mpoly_clear(g, ctx);
        return;
    }
    fmpq_mpoly_factor_init(f, ctx);
    fmpq_mpoly_init(g, ctx);
    if (!fmpq_mpoly_factor(f, p, ctx))
        flint_abort();
    for (i = 0; i < f->num; i++)
    {
        int seen = 0;
        if (fmpq_mpoly_is_fmpq(f->poly + i, ctx))
            continue;
        fmpq_mpoly_make_monic(g, f->poly + i, ctx);
        for (j = 0; j < out->len && !seen; j++)
            seen = fmpq_mpoly_equal(out->p + j, g, ctx);
        if (!seen)
            orb_solve_pvec_push(out, g, ctx);
    }
    fmpq_mpoly_clear(g, ctx);
    fmpq_mpoly_factor_clear(f, ctx);
}

void orb_solve_factors(orb_solve_pvec_t out, const fmpq_mpoly_t p,
                       const fmpq_mpoly_ctx_t ctx)
{
    entry_struct * e;
    ulong h;
    int hit = 0;

    orb_solve_pvec_clear(out, ctx);
    orb_solve_pvec_init(out);
    if (table == NULL || table_ctx != ctx)
    {
        compute(out, p, ctx);
        return;
    }
    h = poly_hash(p, ctx);
    e = table + (h % TABLE);
    pthread_mutex_lock(&table_lock);
    if (e->used && e->hash == h && fmpq_mpoly_equal(e->p, p, ctx))
    {
        orb_solve_pvec_set(out, e->fac, ctx);
        hit = 1;
    }
    pthread_mutex_unlock(&table_lock);
    if (hit)
        return;
    compute(out, p, ctx);
    pthread_mutex_lock(&table_lock);
    if (e->used)
    {
        fmpq_mpoly_clear(e->p, ctx);
        orb_solve_pvec_clear(e->fac, ctx);
    }
    e->used = 1;
    e->hash = h;
    e->ctx = ctx;
    fmpq_mpoly_init(e->p, ctx);
    fmpq_mpoly_set(e->p, p, ctx);
    orb_solve_pvec_init(e->fac);
    orb_solve_pvec_set(e->fac, out, ctx);
    pthread_mutex_unlock(&table_lock);
}
