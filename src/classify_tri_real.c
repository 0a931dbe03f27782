/*
    classify_tri_real.c: the real points of triangular relations that
    involve their own unknowns alone, enumerated by Arb root isolation and
    each tested exactly against the branch's conditions
    (orb_classify_tri_real, classify.h).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdio.h>
#include <stdlib.h>
#include "classify.h"
#include "certify.h"

/* beyond this many real points the walk gives up */
#define ORB_TRI_REAL_MAX 256

typedef struct
{
    const orb_branch_struct * b;
    const orb_derived_struct * d;
    int * known;            /* unknown i has its ball in x */
    int * used;             /* triangular relation k solved */
    arb_ptr x;              /* balls of the triangular unknowns known */
    fmpq * vals;            /* their hints; the free unknowns 0 */
    slong prec;
    slong npoints;          /* real points reached */
    int fail;               /* 1: not decided (isolation, a point kept) */
    char name[160];         /* the condition shown zero at the first */
}
tri_walk_struct;

/* A real point of all the relations: excluded if a condition in the
   triangular unknowns alone vanishes there (exactly). */
static void leaf(tri_walk_struct * w)
{
    char name[160];
    if (++w->npoints > ORB_TRI_REAL_MAX
        || !orb_cert_alg_degenerate(name, sizeof(name), w->vals, w->b, w->d,
                                    1))
    {
        w->fail = 1;
        return;
    }
    if (w->npoints == 1)
        snprintf(w->name, sizeof(w->name), "%s", name);
}

/* Solves the next relation whose other unknowns are known for each of
   its real roots in turn, down to the last. */
static void walk(tri_walk_struct * w, slong depth)
{
    const orb_branch_struct * b = w->b;
    slong k, v = -1, deg, i;
    arb_poly_t P;
    acb_ptr r;
    if (depth == b->tri->len)
    {
        leaf(w);
        return;
    }
    arb_poly_init(P);
    for (k = 0; k < b->tri->len; k++)
        if (!w->used[k]
            && orb_cert_specialise_ball(P, b->tri->p + k, b->tri_var[k],
                                        w->x, w->known, w->d->sys->nvars,
                                        w->d->sys->ctx, w->prec))
        {
            v = b->tri_var[k];
            break;
        }
    deg = v < 0 ? -1 : arb_poly_degree(P);
    if (deg < 1 || arb_contains_zero(P->coeffs + deg))
    {
        w->fail = 1;
        arb_poly_clear(P);
        return;
    }
    r = _acb_vec_init(deg);
    if (orb_cert_ball_roots(r, P, w->prec) != 0)
        w->fail = 1;
    for (i = 0; i < deg && !w->fail; i++)
    {
        if (!arb_is_zero(acb_imagref(r + i)))
            continue;
        arb_set(w->x + v, acb_realref(r + i));
        arf_get_fmpq(w->vals + v, arb_midref(acb_realref(r + i)));
        w->known[v] = 1;
        w->used[k] = 1;
        walk(w, depth + 1);
        w->known[v] = 0;
        w->used[k] = 0;
    }
    _acb_vec_clear(r, deg);
    arb_poly_clear(P);
}

int orb_classify_tri_real(char * reason, size_t size, const orb_branch_t b,
                          const orb_derived_t d)
{
    const orb_polysys_struct * S = d->sys;
    slong nv = S->nvars, i, k;
    tri_walk_struct w;
    char names[160] = "";
    size_t n = 0;
    int kind = -1;

    if (b->tri->len == 0 || orb_derived_is_circle(d))
        return -1;
    /* the relations must involve triangular unknowns only */
    for (k = 0; k < b->tri->len; k++)
        for (i = 0; i < nv; i++)
        {
            slong j;
            int tri = 0;
            if (fmpq_mpoly_degree_si(b->tri->p + k, i, S->ctx) <= 0)
                continue;
            for (j = 0; j < b->tri->len; j++)
                tri |= b->tri_var[j] == i;
            if (!tri)
                return -1;
        }
    for (k = 0; k < b->tri->len && n < sizeof(names); k++)
        n += snprintf(names + n, sizeof(names) - n, "%s%s", k ? ", " : "",
                      S->names[b->tri_var[k]]);
    w.b = b;
    w.d = d;
    w.known = calloc(nv + 1, sizeof(int));
    w.used = calloc(b->tri->len + 1, sizeof(int));
    w.x = _arb_vec_init(nv);
    w.vals = _fmpq_vec_init(nv);
    w.prec = 256;
    w.npoints = 0;
    w.fail = 0;
    w.name[0] = '\0';
    walk(&w, 0);
    if (!w.fail && w.npoints == 0)
    {
        kind = ORB_CLASS_NONPHYSICAL;
        snprintf(reason, size, "no real member: the triangular relations,"
                 " in %s alone, have no real solution (every root isolated"
                 " by Arb, exact)", names);
    }
    else if (!w.fail)
    {
        kind = ORB_CLASS_NONPHYSICAL;
        snprintf(reason, size, "no real member: the triangular relations,"
                 " in %s alone, have %ld real solutions (every root isolated"
                 " by Arb), and at each a nonzero condition in them vanishes"
                 " exactly (at the first: the %s)", names, (long) w.npoints,
                 w.name);
    }
    free(w.known);
    free(w.used);
    _arb_vec_clear(w.x, nv);
    _fmpq_vec_clear(w.vals, nv);
    return kind;
}
