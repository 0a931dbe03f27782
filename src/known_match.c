/* known_match.c: a known family against the branches of a system,
   exact (known.h). */
#include <stdlib.h>
#include <string.h>
#include <flint/fmpq_mat.h>
#include "known_impl.h"

/* Returns 1 if p (in S's context) vanishes on the family. */
static int fam_zero(const fmpq_mpoly_t p, const orb_fam_struct * F,
                    const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t r;
    int z;
    fmpq_mpoly_init(r, F->ctx);
    orb_fam_embed(r, p, F->nS, 0, F, ctx);
    orb_fam_subst(r, F);
    z = fmpq_mpoly_is_zero(r, F->ctx);
    fmpq_mpoly_clear(r, F->ctx);
    return z;
}

/* Returns 1 if the generic member of the family lies in b. */
static int fam_in_branch(const orb_fam_struct * F, const orb_branch_t b,
                         const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t r;
    slong i;
    int ok = !b->open;
    fmpq_mpoly_init(r, ctx);
    for (i = 0; i < b->nrel && ok; i++)
    {
        fmpq_mpoly_gen(r, b->rel_var[i], ctx);
        fmpq_mpoly_mul(r, r, b->rel_den->p + i, ctx);
        fmpq_mpoly_sub(r, r, b->rel_num->p + i, ctx);
        ok = fam_zero(r, F, ctx);
    }
    for (i = 0; i < b->tri->len && ok; i++)
        ok = fam_zero(b->tri->p + i, F, ctx);
    for (i = 0; i < b->nz->len && ok; i++)
        ok = !fam_zero(b->nz->p + i, F, ctx);
    fmpq_mpoly_clear(r, ctx);
    return ok;
}

/* The dimension of the family: the exact rank of the Jacobian of the map
   (free names) -> (unknowns 0..nmod-1) at a random rational point. */
static slong fam_dim(const orb_fam_struct * F, slong nmod, orb_rand_t rs)
{
    slong nf = F->nS + F->np, i, j, try_, rank = -1;
    fmpq * pt = _fmpq_vec_init(F->nC);
    fmpq_t a, b, t;
    fmpq_mpoly_t dn, dd;
    fmpq ** ptr = malloc(sizeof(fmpq *) * F->nC);
    fmpq_mat_t J;
    fmpq_init(a); fmpq_init(b); fmpq_init(t);
    fmpq_mpoly_init(dn, F->ctx); fmpq_mpoly_init(dd, F->ctx);
    fmpq_mat_init(J, nmod, nf);
    for (i = 0; i < F->nC; i++)
        ptr[i] = pt + i;
    for (try_ = 0; try_ < 10 && rank < 0; try_++)
    {
        int bad = 0;
        for (i = 0; i < nf; i++)
            orb_rand_fmpq(pt + i, rs, -2, 2, 97, 1);
        fmpq_mat_zero(J);
        for (i = 0; i < nmod && !bad; i++)
        {
            slong e = orb_fam_find(F, i);
            if (e < 0)
            {
                fmpq_one(fmpq_mat_entry(J, i, i));
                continue;
            }
            fmpq_mpoly_evaluate_all_fmpq(b, F->den + e, ptr, F->ctx);
            if (fmpq_is_zero(b))
                bad = 1;
            for (j = 0; j < nf && !bad; j++)
            {
                fmpq_mpoly_derivative(dn, F->num + e, j, F->ctx);
                fmpq_mpoly_derivative(dd, F->den + e, j, F->ctx);
                fmpq_mpoly_evaluate_all_fmpq(a, dn, ptr, F->ctx);
                fmpq_mpoly_evaluate_all_fmpq(t, F->den + e, ptr, F->ctx);
                fmpq_mul(a, a, t);
                fmpq_mpoly_evaluate_all_fmpq(t, dd, ptr, F->ctx);
                fmpq_mpoly_evaluate_all_fmpq(b, F->num + e, ptr, F->ctx);
                fmpq_submul(a, t, b);
                fmpq_mpoly_evaluate_all_fmpq(t, F->den + e, ptr, F->ctx);
                fmpq_mul(t, t, t);
                fmpq_div(fmpq_mat_entry(J, i, j), a, t);
            }
        }
        if (!bad)
            rank = fmpq_mat_rref(J, J);
    }
    fmpq_mat_clear(J);
    fmpq_mpoly_clear(dn, F->ctx); fmpq_mpoly_clear(dd, F->ctx);
    fmpq_clear(a); fmpq_clear(b); fmpq_clear(t);
    _fmpq_vec_clear(pt, F->nC);
    free(ptr);
    return rank;
}

/* INSIDE: every relation of k (no family parameter) vanishes on b. */
static int branch_inside(const orb_known_t k, const orb_model_t m,
                         const orb_ansatz_t a,
                         const orb_polysys_t S, const orb_branch_t b,
                         orb_err_t err)
{
    orb_fam_struct F;
    sym_expr * v;
    fmpq_mpoly_t n, d;
    slong i, * c;
    int ok = !b->open;
    orb_fam_init(&F, S->nvars, k->nparam);
    v = orb_fam_syms(&F, S, k);
    fmpq_mpoly_init(n, F.ctx); fmpq_mpoly_init(d, F.ctx);
    c = calloc(F.nC, sizeof(slong));
    for (i = 0; i < S->nvars; i++)
        c[i] = i;
    for (i = 0; i < k->nrel && ok; i++)
    {
        slong x = orb_polysys_var(S, k->rel_lhs[i]);
        int pi = orb_param_index(k->rel_lhs[i]);
        if (orb_fam_rel(n, d, k, i, m, a, v, &F, err))
        {
            ok = -1;
            break;
        }
        {
            fmpq_mpoly_t lhs, nd;
            fmpq_mpoly_init(lhs, F.ctx);
            fmpq_mpoly_init(nd, S->ctx);
            if (x >= 0)
                fmpq_mpoly_gen(lhs, x, F.ctx);
            else if (pi >= 0 && m->known[pi])
                fmpq_mpoly_set_fmpq(lhs, m->value + pi, F.ctx);
            else if (pi < 0 && orb_ansatz_const_index(a, k->rel_lhs[i]) >= 0)
                fmpq_mpoly_set_fmpq(lhs, a->value
                    + orb_ansatz_const_index(a, k->rel_lhs[i]), F.ctx);
            fmpq_mpoly_mul(lhs, lhs, d, F.ctx);
            fmpq_mpoly_sub(lhs, lhs, n, F.ctx);
            fmpq_mpoly_compose_fmpq_mpoly_gen(nd, lhs, c, F.ctx, S->ctx);
            ok = orb_branch_check(b, nd, 1, S->ctx);
            fmpq_mpoly_clear(lhs, F.ctx);
            fmpq_mpoly_clear(nd, S->ctx);
        }
    }
    free(c);
    fmpq_mpoly_clear(n, F.ctx); fmpq_mpoly_clear(d, F.ctx);
    for (i = 0; i < F.nC; i++)
        sym_free(v[i]);
    free(v);
    orb_fam_clear(&F);
    return ok;
}

void orb_known_match_init(orb_known_match_t r)
{
    memset(r, 0, sizeof(orb_known_match_struct));
    r->dim = -1;
}

void orb_known_match_clear(orb_known_match_t r)
{
    free(r->kind);
    orb_known_match_init(r);
}

const char * orb_known_match_word(int kind)
{
    static const char * const w[] =
    {
        "no match",
        "equal: the known family lies in the branch, same dimension",
        "subfamily: the known family lies in the branch",
        "inside: the branch satisfies every relation"
    };
    return w[kind];
}

int orb_known_match(orb_known_match_t r, const orb_known_t k,
                    const orb_derived_t d, const orb_model_t m,
                    const orb_ansatz_t a,
                    const orb_polysys_t S, const orb_solve_result_t res,
                    orb_rand_t rs, orb_err_t err)
{
    slong i;
    int sign, bad = 0;
    orb_known_match_clear(r);
    r->nb = res->len;
    r->kind = calloc(res->len > 0 ? res->len : 1, sizeof(int));
    /* the S form of the circle has the square root as unknowns (both
       signs are tried); (5) squared, for the other ansaetze, has none */
    int sform = k->circulating && S->nvars > d->sys->nvars;
    for (sign = 1; sign >= (sform ? -1 : 1) && !bad; sign -= 2)
    {
        orb_fam_struct F;
        int solves = 1;
        orb_fam_init(&F, S->nvars, k->nparam);
        bad = orb_fam_build(&F, k, m, a, S, err);
        if (!bad && sform && orb_fam_square(&F, d, S, sign, r->why))
            solves = 0;
        for (i = 0; i < S->neqs && solves && !bad; i++)
            solves = fam_zero(S->eqs + i, &F, S->ctx);
        if (!bad && solves)
        {
            r->parametrised = 1;
            r->sign = sign;
            r->dim = fam_dim(&F, d->sys->nvars, rs);
            for (i = 0; i < res->len; i++)
                if (fam_in_branch(&F, res->b + i, S->ctx))
                    r->kind[i] = (orb_branch_dim(res->b + i) == r->dim)
                                 ? ORB_MATCH_EQUAL : ORB_MATCH_SUBFAMILY;
        }
        orb_fam_clear(&F);
    }
    if (!bad && !r->parametrised && r->why[0] == '\0')
        snprintf(r->why, sizeof(r->why), "the relations of %s do not solve"
                 " the %ld equations of the system", k->name,
                 (long) S->neqs);
    for (i = 0; i < res->len && !bad && k->nparam == 0; i++)
        if (r->kind[i] == ORB_MATCH_NONE)
        {
            int in = branch_inside(k, m, a, S, res->b + i, err);
            bad = (in < 0);
            if (in > 0)
                r->kind[i] = ORB_MATCH_INSIDE;
        }
    return bad;
}

int orb_known_point(fmpq * vals, const orb_known_t k, const orb_derived_t d,
                    const orb_model_t m, const orb_ansatz_t a,
                    const orb_polysys_t S,
                    orb_rand_t rs, orb_err_t err)
{
    orb_fam_struct F;
    fmpq * pt;
    fmpq ** ptr;
    fmpq_t x, y;
    slong i, try_;
    int bad;
    orb_fam_init(&F, S->nvars, k->nparam);
    if (orb_fam_build(&F, k, m, a, S, err))
    {
        orb_fam_clear(&F);
        return 1;
    }
    pt = _fmpq_vec_init(F.nC);
    ptr = malloc(sizeof(fmpq *) * F.nC);
    fmpq_init(x);
    fmpq_init(y);
    for (i = 0; i < F.nC; i++)
        ptr[i] = pt + i;
    for (bad = 1, try_ = 0; try_ < 20 && bad; try_++)
    {
        bad = 0;
        for (i = 0; i < F.nS + F.np; i++)
        {
            orb_rand_fmpq(pt + i, rs, -1, 1, 16, 1);
            if (strcmp(S->names[i < F.nS ? i : 0], "c") == 0 && i < F.nS)
                fmpq_div_2exp(pt + i, pt + i, 1);   /* |c| <= 1/2 */
        }
        for (i = 0; i < d->sys->nvars && !bad; i++)
        {
            slong e = orb_fam_find(&F, i);
            if (e < 0)
            {
                fmpq_set(vals + i, pt + i);
                continue;
            }
            fmpq_mpoly_evaluate_all_fmpq(y, F.den + e, ptr, F.ctx);
            fmpq_mpoly_evaluate_all_fmpq(x, F.num + e, ptr, F.ctx);
            if (fmpq_is_zero(y))
                bad = 1;
            else
                fmpq_div(vals + i, x, y);
        }
    }
    fmpq_clear(x);
    fmpq_clear(y);
    _fmpq_vec_clear(pt, F.nC);
    free(ptr);
    orb_fam_clear(&F);
    if (bad)
        return orb_err_set(err, "%s: no point of the family found (every"
                           " try made a denominator vanish)", k->path);
    return 0;
}
