/*
    certify_alg.c: the real algebraic point of a certificate on a branch
    with triangular relations (certify.h, doc/certificate.md, "Algebraic
    points").

    Where the triangular relations fix irrational numbers (c1^2 = 50/153)
    a branch has no rational point.  Its points are still exact objects:
    with the free unknowns rational, each triangular relation T_k (the
    values before it put in) is a polynomial in its unknown x_k with
    coefficients known as balls; Arb isolates its roots (each disc holds
    exactly one root of every polynomial in those balls, so of T_k), the
    real ones are proven real by conjugate symmetry, and the one nearest
    the value given is the point's x_k.  Equalities are decided exactly
    by reduction modulo the branch at the point (orb_cert_alg_zero),
    inequalities by balls.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include <acb_poly.h>
#include "certify.h"

void orb_cert_alg_free(orb_cert_alg_struct * a)
{
    slong k;
    if (a == NULL)
        return;
    free(a->approx);
    _fmpq_vec_clear(a->hint, a->nu);
    free(a->kind);
    if (a->x != NULL)
        _arb_vec_clear(a->x, a->nu);
    for (k = 0; a->ctx != NULL && k < a->nrel; k++)
    {
        fmpq_mpoly_clear(a->rel_num + k, a->ctx);
        fmpq_mpoly_clear(a->rel_den + k, a->ctx);
    }
    for (k = 0; a->ctx != NULL && k < a->ntri; k++)
        fmpq_mpoly_clear(a->tri + k, a->ctx);
    for (k = 0; a->mctx != NULL && k < a->nrel; k++)
    {
        fmpq_mpoly_clear(a->mnum + k, a->mctx);
        fmpq_mpoly_clear(a->mden + k, a->mctx);
    }
    for (k = 0; a->mctx != NULL && k < a->ntri; k++)
        fmpq_mpoly_clear(a->mtri + k, a->mctx);
    free(a->rel_num);
    free(a->rel_den);
    free(a->tri);
    free(a->mnum);
    free(a->mden);
    free(a->mtri);
    free(a->rel_var);
    free(a->tri_var);
    free(a);
}

/* Allocates c->alg for the unknowns of S, once. */
void orb_cert_alg_alloc(orb_cert_t c, const orb_polysys_t S)
{
    if (c->alg != NULL)
        return;
    c->alg = calloc(1, sizeof(orb_cert_alg_struct));
    c->alg->nu = S->nvars;
    c->alg->approx = calloc(S->nvars + 1, sizeof(int));
    c->alg->hint = _fmpq_vec_init(S->nvars);
    c->alg->kind = calloc(S->nvars + 1, sizeof(int));
}

void orb_cert_alg_request(orb_cert_t c, const orb_branch_t b,
                          const orb_polysys_t S)
{
    slong k;
    orb_cert_alg_alloc(c, S);
    for (k = 0; k < b->tri->len; k++)
        c->alg->approx[b->tri_var[k]] = 1;
}

int orb_cert_specialise_ball(arb_poly_t r, const fmpq_mpoly_t p, slong v,
                             arb_srcptr x, const int * known, slong nu,
                             const fmpq_mpoly_ctx_t ctx, slong prec)
{
    slong len = fmpq_mpoly_length(p, ctx), i, j;
    ulong * e = malloc(sizeof(ulong) * (nu + 1));
    fmpq_t q;
    arb_t t, u;
    int ok = 1;
    fmpq_init(q);
    arb_init(t);
    arb_init(u);
    arb_poly_zero(r);
    for (i = 0; i < len && ok; i++)
    {
        fmpq_mpoly_get_term_coeff_fmpq(q, p, i, ctx);
        fmpq_mpoly_get_term_exp_ui(e, p, i, ctx);
        arb_set_fmpq(t, q, prec);
        for (j = 0; j < nu && ok; j++)
            if (e[j] != 0 && j != v)
            {
                ok = known[j];
                arb_pow_ui(u, x + j, e[j], prec);
                arb_mul(t, t, u, prec);
            }
        arb_poly_get_coeff_arb(u, r, (slong) e[v]);
        arb_add(u, u, t, prec);
        arb_poly_set_coeff_arb(r, (slong) e[v], u);
    }
    fmpq_clear(q);
    arb_clear(t);
    arb_clear(u);
    free(e);
    return ok;
}

int orb_cert_ball_roots(acb_ptr r, const arb_poly_t P, slong prec)
{
    slong deg = arb_poly_degree(P), i, j;
    acb_poly_t Q;
    acb_t cj;
    int res = 0;
    acb_poly_init(Q);
    acb_init(cj);
    acb_poly_set_arb_poly(Q, P);
    if (deg < 1 || arb_contains_zero(P->coeffs + deg)
        || acb_poly_find_roots(r, Q, NULL, 0, prec) < deg)
        res = 1;
    /* a disc that meets the real axis and whose mirror image meets no
       other disc holds a real root (the conjugate of its root is a root
       in its mirror image); one off the axis holds a non-real root */
    for (i = 0; i < deg && res == 0; i++)
    {
        if (!arb_contains_zero(acb_imagref(r + i)))
            continue;
        acb_conj(cj, r + i);
        for (j = 0; j < deg; j++)
            if (j != i && acb_overlaps(cj, r + j))
                break;
        if (j < deg)
            res = 1;
        else
            arb_zero(acb_imagref(r + i));
    }
    acb_poly_clear(Q);
    acb_clear(cj);
    return res;
}

/* Sets y to the real root of the real polynomial P (ball coefficients,
   the leading one excluding 0) nearest h.  Returns 0, 1 if the roots
   were not isolated or their reality not decided at prec, 2 if P has no
   real root, 3 if no root is proven nearest. */
static int nearest_real_root(arb_t y, const arb_poly_t P, const fmpq_t h,
                             slong prec)
{
    slong deg = arb_poly_degree(P), i, best = -1, nreal = 0;
    acb_ptr r = _acb_vec_init(deg);
    arb_ptr dist = _arb_vec_init(deg);
    arb_t hb;
    int res;
    arb_init(hb);
    res = orb_cert_ball_roots(r, P, prec);
    arb_set_fmpq(hb, h, prec);
    for (i = 0; i < deg && res == 0; i++)
        if (acb_is_real(r + i))
        {
            nreal++;
            arb_sub(dist + i, acb_realref(r + i), hb, prec);
            arb_abs(dist + i, dist + i);
            if (best < 0 || arb_lt(dist + i, dist + best))
                best = i;
        }
    if (res == 0 && nreal == 0)
        res = 2;
    for (i = 0; i < deg && res == 0; i++)
        if (acb_is_real(r + i) && i != best
            && !arb_lt(dist + best, dist + i))
            res = 3;
    if (res == 0)
        arb_set(y, acb_realref(r + best));
    _acb_vec_clear(r, deg);
    _arb_vec_clear(dist, deg);
    arb_clear(hb);
    return res;
}

void orb_cert_alg_put_free(fmpq_mpoly_t r, const orb_cert_alg_struct * a,
                           const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx)
{
    slong i;
    fmpq_mpoly_set(r, p, ctx);
    for (i = 0; i < a->nu; i++)
        if (a->kind[i] == 0 && fmpq_mpoly_degree_si(r, i, ctx) > 0)
            fmpq_mpoly_evaluate_one_fmpq(r, r, i, a->hint + i, ctx);
}

/* Solves the triangular relations given (the free values put in) one by
   one, each for its unknown once the others in it are known, into
   a->tri and a->tri_var in the order solved; 1 after printing a
   problem. */
static int solve_chain(orb_cert_t c, const orb_branch_t b,
                       const fmpq_mpoly_struct * given,
                       const orb_polysys_struct * S, const char * job)
{
    orb_cert_alg_struct * a = c->alg;
    slong ntri = b->tri->len, k, done = 0, i;
    int * known = malloc(sizeof(int) * (a->nu + 1));
    int * solved = calloc(ntri + 1, sizeof(int));
    int progress = 1, bad = 0;
    arb_poly_t P;
    arb_poly_init(P);
    for (i = 0; i < a->nu; i++)
        known[i] = a->kind[i] == 0;
    while (done < ntri && progress && !bad)
    {
        progress = 0;
        for (k = 0; k < ntri && !bad; k++)
        {
            slong v = b->tri_var[k], deg, try;
            int r = 1;
            if (solved[k]
                || !orb_cert_specialise_ball(P, given + k, v, a->x, known,
                                             a->nu, a->ctx, a->prec))
                continue;
            deg = arb_poly_degree(P);
            if (deg < 1 || arb_contains_zero(P->coeffs + deg))
            {
                if (job != NULL)
                    fprintf(stderr, "orbital: %s: the triangular relation"
                            " in %s of branch %s has an initial not shown"
                            " nonzero at the values given\n", job,
                            S->names[v], b->id);
                bad = 1;
                break;
            }
            for (try = 0; try < 3 && r == 1; try++)
                r = nearest_real_root(a->x + v, P, a->hint + v,
                                      a->prec << try);
            if (r != 0)
            {
                if (job != NULL)
                    fprintf(stderr, "orbital: %s: the triangular relation"
                            " in %s of branch %s %s (at the values"
                            " given)\n", job, S->names[v], b->id, r == 1
                            ? "has roots that Arb"
                            " did not isolate" : r == 2 ? "has no real root"
                            : "has no real root proven nearest the value"
                            " given");
                bad = 1;
                break;
            }
            a->tri_var[done] = v;
            fmpq_mpoly_set(a->tri + done, given + k, a->ctx);
            known[v] = 1;
            solved[k] = 1;
            done++;
            progress = 1;
        }
    }
    if (!bad && done < ntri)
    {
        if (job != NULL)
            fprintf(stderr, "orbital: %s: the triangular relations of"
                    " branch %s cannot be solved one by one at the values"
                    " given\n", job, b->id);
        bad = 1;
    }
    arb_poly_clear(P);
    free(known);
    free(solved);
    return bad;
}

int orb_cert_alg_point(orb_cert_t c, const orb_branch_t b,
                       const orb_derived_t d, const char * job)
{
    const orb_polysys_struct * S = d->sys;
    orb_cert_alg_struct * a = c->alg;
    slong i, k;
    fmpq_mpoly_struct * tmp;
    arb_t n, m;

    if (b->tri->len == 0)
    {
        if (job != NULL)
            fprintf(stderr, "orbital: %s: branch %s has no triangular"
                    " relation: give its free unknowns as numbers, not"
                    " ~VALUE\n", job, b->id);
        return 1;
    }
    if (orb_derived_is_circle(d) || c->in.circulating
        || c->in.force != NULL || c->in.perturb != NULL)
    {
        if (job != NULL)
            fprintf(stderr, "orbital: %s: an algebraic point (~VALUE) is"
                    " certified on an orbit gamma3 = g(gamma1) or gamma3^2 ="
                    " g(gamma1) other than the circle, not on %s\n", job,
                    orb_derived_is_circle(d) ? "the circle gamma3 = c"
                    : c->in.circulating ? "the circulating system"
                    : "a point changed by --force or --perturb");
        return 1;
    }
    for (i = 0; i < S->nvars; i++)
        a->kind[i] = orb_branch_is_dependent(b, i) ? 2 : 0;
    for (k = 0; k < b->tri->len; k++)
        a->kind[b->tri_var[k]] = 1;
    for (i = 0; i < S->nvars; i++)
        if (a->approx[i] && a->kind[i] != 1)
        {
            if (job != NULL)
                fprintf(stderr, "orbital: %s: %s=~ : %s is not the"
                        " unknown of a triangular relation of branch %s"
                        " (give it as a number)\n", job, S->names[i],
                        S->names[i], b->id);
            return 1;
        }
    /* the values given are the hints; the triangular ones are replaced */
    for (i = 0; i < S->nvars; i++)
    {
        fmpq_set(a->hint + i, c->point + i);
        if (a->kind[i] != 0)
            fmpq_zero(c->point + i);
    }
    a->ctx = S->ctx;
    a->prec = (c->in.prec > 0 ? c->in.prec : orb_cert_prec(c->in.digits))
              + 256;
    a->x = _arb_vec_init(S->nvars);
    for (i = 0; i < S->nvars; i++)
        if (a->kind[i] == 0)
            arb_set_fmpq(a->x + i, c->point + i, a->prec);
    a->nrel = b->nrel;
    a->ntri = b->tri->len;
    a->rel_var = malloc(sizeof(slong) * (a->nrel + 1));
    a->tri_var = malloc(sizeof(slong) * (a->ntri + 1));
    a->rel_num = malloc(sizeof(fmpq_mpoly_struct) * (a->nrel + 1));
    a->rel_den = malloc(sizeof(fmpq_mpoly_struct) * (a->nrel + 1));
    a->tri = malloc(sizeof(fmpq_mpoly_struct) * (a->ntri + 1));
    for (k = 0; k < a->nrel; k++)
    {
        a->rel_var[k] = b->rel_var[k];
        fmpq_mpoly_init(a->rel_num + k, S->ctx);
        fmpq_mpoly_init(a->rel_den + k, S->ctx);
        orb_cert_alg_put_free(a->rel_num + k, a, b->rel_num->p + k,
                              S->ctx);
        orb_cert_alg_put_free(a->rel_den + k, a, b->rel_den->p + k,
                              S->ctx);
    }
    /* a dependent whose relation the free values make a number is
       rational: exact, like a free value (its relation is then not
       substituted, the value being put in) */
    for (k = 0; k < a->nrel; k++)
    {
        fmpq_t nq, dq;
        slong v = a->rel_var[k];
        if (!fmpq_mpoly_is_fmpq(a->rel_num + k, S->ctx)
            || !fmpq_mpoly_is_fmpq(a->rel_den + k, S->ctx))
            continue;
        fmpq_init(nq);
        fmpq_init(dq);
        fmpq_mpoly_get_fmpq(nq, a->rel_num + k, S->ctx);
        fmpq_mpoly_get_fmpq(dq, a->rel_den + k, S->ctx);
        if (!fmpq_is_zero(dq))
        {
            fmpq_div(c->point + v, nq, dq);
            fmpq_set(a->hint + v, c->point + v);
            arb_set_fmpq(a->x + v, c->point + v, a->prec);
            a->kind[v] = 0;
        }
        fmpq_clear(nq);
        fmpq_clear(dq);
    }
    /* the relations with the free values put in (tmp), solved in order
       into a->tri */
    tmp = malloc(sizeof(fmpq_mpoly_struct) * (a->ntri + 1));
    for (k = 0; k < a->ntri; k++)
    {
        fmpq_mpoly_init(a->tri + k, S->ctx);
        fmpq_mpoly_init(tmp + k, S->ctx);
        orb_cert_alg_put_free(tmp + k, a, b->tri->p + k, S->ctx);
    }
    k = solve_chain(c, b, tmp, S, job);
    for (i = 0; i < a->ntri; i++)
        fmpq_mpoly_clear(tmp + i, S->ctx);
    free(tmp);
    if (k)
        return 1;
    /* the dependents, as balls */
    arb_init(n);
    arb_init(m);
    for (k = 0; k < a->nrel && c->point_ok; k++)
    {
        if (a->kind[a->rel_var[k]] == 0)
            continue;
        orb_cert_mpoly_arb(n, a->rel_num + k, a->x, S->ctx, a->prec);
        orb_cert_mpoly_arb(m, a->rel_den + k, a->x, S->ctx, a->prec);
        if (arb_contains_zero(m))
        {
            c->point_ok = 0;
            snprintf(c->point_why, sizeof(c->point_why), "the denominator"
                     " of the relation of %s is not shown nonzero at the"
                     " algebraic point (its ball contains 0)",
                     S->names[a->rel_var[k]]);
        }
        else
            arb_div(a->x + a->rel_var[k], n, m, a->prec);
    }
    arb_clear(n);
    arb_clear(m);
    return 0;
}

/* Maps the relations of a into ctx (its first a->nu variables the
   unknowns), once per context. */
static void map_to(orb_cert_alg_struct * a, const fmpq_mpoly_ctx_struct * ctx)
{
    slong nv = ctx->zctx->minfo->nvars, i, k;
    slong * map;
    if (a->mctx == ctx)
        return;
    for (k = 0; a->mctx != NULL && k < a->nrel; k++)
    {
        fmpq_mpoly_clear(a->mnum + k, a->mctx);
        fmpq_mpoly_clear(a->mden + k, a->mctx);
    }
    for (k = 0; a->mctx != NULL && k < a->ntri; k++)
        fmpq_mpoly_clear(a->mtri + k, a->mctx);
    if (a->mnum == NULL)
    {
        a->mnum = malloc(sizeof(fmpq_mpoly_struct) * (a->nrel + 1));
        a->mden = malloc(sizeof(fmpq_mpoly_struct) * (a->nrel + 1));
        a->mtri = malloc(sizeof(fmpq_mpoly_struct) * (a->ntri + 1));
    }
    map = malloc(sizeof(slong) * (a->nu + 1));
    for (i = 0; i < a->nu; i++)
        map[i] = i < nv ? i : -1;
    for (k = 0; k < a->nrel; k++)
    {
        fmpq_mpoly_init(a->mnum + k, ctx);
        fmpq_mpoly_init(a->mden + k, ctx);
        fmpq_mpoly_compose_fmpq_mpoly_gen(a->mnum + k, a->rel_num + k, map,
                                          a->ctx, ctx);
        fmpq_mpoly_compose_fmpq_mpoly_gen(a->mden + k, a->rel_den + k, map,
                                          a->ctx, ctx);
    }
    for (k = 0; k < a->ntri; k++)
    {
        fmpq_mpoly_init(a->mtri + k, ctx);
        fmpq_mpoly_compose_fmpq_mpoly_gen(a->mtri + k, a->tri + k, map,
                                          a->ctx, ctx);
    }
    free(map);
    a->mctx = ctx;
}

void orb_cert_alg_reduce(fmpq_mpoly_t r, orb_cert_alg_struct * a,
                         const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx)
{
    slong k;
    map_to(a, ctx);
    orb_cert_alg_put_free(r, a, p, ctx);
    for (k = 0; k < a->nrel; k++)
        if (fmpq_mpoly_degree_si(r, a->rel_var[k], ctx) > 0)
            orb_solve_subst(r, r, a->rel_var[k], a->mnum + k, a->mden + k,
                            ctx);
    for (k = a->ntri - 1; k >= 0; k--)
        if (fmpq_mpoly_degree_si(r, a->tri_var[k], ctx)
            >= fmpq_mpoly_degree_si(a->mtri + k, a->tri_var[k], ctx))
            orb_solve_prem_count(r, r, a->mtri + k, a->tri_var[k], ctx);
}

int orb_cert_alg_zero(orb_cert_alg_struct * a, const fmpq_mpoly_t p,
                      const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t r;
    int zero;
    fmpq_mpoly_init(r, ctx);
    orb_cert_alg_reduce(r, a, p, ctx);
    zero = fmpq_mpoly_is_zero(r, ctx);
    fmpq_mpoly_clear(r, ctx);
    return zero;
}

int orb_cert_alg_norm(fmpq_mpoly_t N, orb_cert_alg_struct * a,
                      const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx)
{
    slong k;
    int ok = 1;
    orb_cert_alg_reduce(N, a, p, ctx);
    for (k = a->ntri - 1; k >= 0 && ok; k--)
        if (fmpq_mpoly_degree_si(N, a->tri_var[k], ctx) > 0)
            ok = fmpq_mpoly_resultant(N, N, a->mtri + k, a->tri_var[k], ctx);
    return ok && !fmpq_mpoly_is_zero(N, ctx);
}

char * orb_cert_point_str(const orb_cert_t c, slong i)
{
    const orb_cert_alg_struct * a = c->alg;
    char * s, * t, * h;
    slong k;
    if (a == NULL || a->kind == NULL || a->kind[i] == 0)
    {
        t = fmpq_get_str(NULL, 10, c->point + i);
        s = strdup(t);
        flint_free(t);
        return s;
    }
    if (a->kind[i] == 2 || a->x == NULL)
        return strdup("algebraic, from the relations");
    for (k = 0; k < a->ntri && a->tri_var[k] != i; k++)
        ;
    t = fmpq_mpoly_get_str_pretty(a->tri + k, (const char **) c->names,
                                  a->ctx);
    h = fmpq_get_str(NULL, 10, a->hint + i);
    s = malloc(strlen(t) + strlen(h) + 64);
    sprintf(s, "the real root of %s nearest %s", t, h);
    flint_free(t);
    flint_free(h);
    return s;
}

/* Returns 1 if the ball of h (in ctx, the unknowns first, free of the
   other variables) at the point of a excludes 0. */
static int nonzero_at(const orb_cert_alg_struct * a, const fmpq_mpoly_t h,
                      const fmpq_mpoly_ctx_t ctx)
{
    slong nv = ctx->zctx->minfo->nvars, i;
    arb_ptr x = _arb_vec_init(nv);
    arb_t v;
    int ok;
    arb_init(v);
    for (i = 0; i < a->nu && i < nv; i++)
        arb_set(x + i, a->x + i);
    orb_cert_mpoly_arb(v, h, x, ctx, a->prec);
    ok = !arb_contains_zero(v);
    arb_clear(v);
    _arb_vec_clear(x, nv);
    return ok;
}

int orb_cert_alg_zero_gcd(orb_cert_alg_struct * a, const fmpq_mpoly_t p,
                          const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t r, g, h;
    slong k;
    int zero = 0;
    fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_init(g, ctx);
    fmpq_mpoly_init(h, ctx);
    orb_cert_alg_reduce(r, a, p, ctx);
    zero = fmpq_mpoly_is_zero(r, ctx);
    /* the last relation whose unknown r involves */
    for (k = a->ntri - 1; k >= 0; k--)
        if (fmpq_mpoly_degree_si(r, a->tri_var[k], ctx) > 0)
            break;
    if (!zero && k >= 0 && fmpq_mpoly_gcd(g, r, a->mtri + k, ctx)
        && fmpq_mpoly_degree_si(g, a->tri_var[k], ctx) > 0
        && fmpq_mpoly_divides(h, a->mtri + k, g, ctx))
    {
        /* T = g h with h != 0 at the point: g, so r and p, vanish there */
        zero = nonzero_at(a, h, ctx);
    }
    if (!zero && k >= 0)
    {
        /* r a factor of T over the values before it: I^e T = Q r + rem
           with rem 0 at the point (reduced by the earlier relations) and
           Q(point) != 0 gives r = 0 there, T vanishing */
        fmpq_mpoly_t rem;
        slong xv = a->tri_var[k], e;
        fmpq_mpoly_init(rem, ctx);
        e = orb_solve_prem_count(rem, a->mtri + k, r, xv, ctx);
        if (orb_cert_alg_zero(a, rem, ctx))
        {
            ulong dx = (ulong) fmpq_mpoly_degree_si(r, xv, ctx);
            fmpq_mpoly_t I;
            fmpq_mpoly_init(I, ctx);
            fmpq_mpoly_get_coeff_vars_ui(I, r, &xv, &dx, 1, ctx);
            fmpq_mpoly_pow_ui(I, I, (ulong) e, ctx);
            fmpq_mpoly_mul(g, I, a->mtri + k, ctx);
            fmpq_mpoly_sub(g, g, rem, ctx);
            zero = fmpq_mpoly_divides(h, g, r, ctx)
                   && nonzero_at(a, h, ctx);
            fmpq_mpoly_clear(I, ctx);
        }
        fmpq_mpoly_clear(rem, ctx);
    }
    fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_clear(g, ctx);
    fmpq_mpoly_clear(h, ctx);
    return zero;
}
