/*
    rhs_mpfr.c: the vector field (1), its derivative along the flow and
    the first integrals, in MPFR.  Each routine works at the largest
    precision of its outputs plus guard bits and rounds to nearest.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include "verify_impl.h"

#define GUARD 16

typedef mpfr_t vec3[3];

static void
vec_init(vec3 v, mpfr_prec_t prec)
{
    mpfr_init2(v[0], prec);
    mpfr_init2(v[1], prec);
    mpfr_init2(v[2], prec);
    mpfr_set_zero(v[0], 1);
    mpfr_set_zero(v[1], 1);
    mpfr_set_zero(v[2], 1);
}

static void
vec_clear(vec3 v)
{
    mpfr_clear(v[0]);
    mpfr_clear(v[1]);
    mpfr_clear(v[2]);
}

/* c += a x b (sgn = 1) or c -= a x b (sgn = -1); c must not alias a, b */
static void
cross_add(vec3 c, mpfr_srcptr a0, mpfr_srcptr a1, mpfr_srcptr a2,
          mpfr_srcptr b0, mpfr_srcptr b1, mpfr_srcptr b2, int sgn,
          mpfr_ptr t)
{
    mpfr_fmms(t, a1, b2, a2, b1, MPFR_RNDN);
    (sgn > 0 ? mpfr_add : mpfr_sub)(c[0], c[0], t, MPFR_RNDN);
    mpfr_fmms(t, a2, b0, a0, b2, MPFR_RNDN);
    (sgn > 0 ? mpfr_add : mpfr_sub)(c[1], c[1], t, MPFR_RNDN);
    mpfr_fmms(t, a0, b1, a1, b0, MPFR_RNDN);
    (sgn > 0 ? mpfr_add : mpfr_sub)(c[2], c[2], t, MPFR_RNDN);
}

#define CROSS_ADD(c, a, b, sgn, t) \
    cross_add(c, (a)[0], (a)[1], (a)[2], (b)[0], (b)[1], (b)[2], sgn, t)

/* c += L a (sgn = 1) or c -= L a (sgn = -1), with L^T if tr; c must not
   alias a */
static void
matvec_add(vec3 c, const _vfy_sysm_struct * S, mpfr_t * a, int tr, int sgn,
           mpfr_ptr t)
{
    int i, j;

    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
        {
            mpfr_mul(t, tr ? S->L[j][i] : S->L[i][j], a[j], MPFR_RNDN);
            (sgn > 0 ? mpfr_add : mpfr_sub)(c[i], c[i], t, MPFR_RNDN);
        }
}

/* t = gamma1^(e1 - d1) gamma2^(e2 - d2) gamma3^(e3 - d3) */
static void
mono(mpfr_ptr t, mpfr_t * g, const ulong e[3], const int d[3], mpfr_ptr u)
{
    int i;

    mpfr_set_ui(t, 1, MPFR_RNDN);
    for (i = 0; i < 3; i++)
    {
        mpfr_pow_ui(u, g[i], e[i] - d[i], MPFR_RNDN);
        mpfr_mul(t, t, u, MPFR_RNDN);
    }
}

void
_vfy_sysm_init(_vfy_sysm_struct * S, const vfy_system_t sys,
               mpfr_prec_t prec)
{
    slong t;
    int i, j;

    for (i = 0; i < 3; i++)
    {
        mpfr_init2(S->I[i], prec);
        fmpq_get_mpfr(S->I[i], sys->I + i, MPFR_RNDN);
        mpfr_init2(S->k[i], prec);
        fmpq_get_mpfr(S->k[i], sys->k + i, MPFR_RNDN);
        for (j = 0; j < 3; j++)
        {
            mpfr_init2(S->L[i][j], prec);
            fmpq_get_mpfr(S->L[i][j], sys->L[i] + j, MPFR_RNDN);
        }
    }
    S->nterms = sys->nterms;
    S->c = flint_malloc((sys->nterms + 1) * sizeof(mpfr_t));
    for (t = 0; t < sys->nterms; t++)
    {
        mpfr_init2(S->c[t], prec);
        fmpq_get_mpfr(S->c[t], sys->Vcoef + t, MPFR_RNDN);
    }
    S->e = sys->Vexp;
}

void
_vfy_sysm_clear(_vfy_sysm_struct * S)
{
    slong t;
    int i, j;

    for (i = 0; i < 3; i++)
    {
        mpfr_clear(S->I[i]);
        mpfr_clear(S->k[i]);
        for (j = 0; j < 3; j++)
            mpfr_clear(S->L[i][j]);
    }
    for (t = 0; t < S->nterms; t++)
        mpfr_clear(S->c[t]);
    flint_free(S->c);
}

static mpfr_prec_t
max_prec(mpfr_t * v, int n)
{
    mpfr_prec_t p = MPFR_PREC_MIN;
    int i;

    for (i = 0; i < n; i++)
        p = FLINT_MAX(p, mpfr_get_prec(v[i]));
    return p;
}

/* G += grad V(g); if dg is not NULL, dG += Hess V(g) dg */
static void
grad_hess(vec3 G, vec3 dG, const _vfy_sysm_struct * S, mpfr_t * g,
          mpfr_t * dg, mpfr_ptr t, mpfr_ptr u)
{
    slong k;
    int i, j, d[3];

    for (k = 0; k < S->nterms; k++)
    {
        const ulong * e = S->e[k];

        for (i = 0; i < 3; i++)
        {
            if (e[i] == 0)
                continue;
            d[0] = d[1] = d[2] = 0;
            d[i] = 1;
            mono(t, g, e, d, u);
            mpfr_mul(t, t, S->c[k], MPFR_RNDN);
            mpfr_mul_ui(t, t, e[i], MPFR_RNDN);
            mpfr_add(G[i], G[i], t, MPFR_RNDN);
            if (dg == NULL)
                continue;
            for (j = 0; j < 3; j++)
            {
                if (e[j] <= (ulong) d[j])
                    continue;
                d[j]++;
                mono(t, g, e, d, u);
                mpfr_mul(t, t, S->c[k], MPFR_RNDN);
                mpfr_mul_ui(t, t, e[i] * (e[j] - d[j] + 1), MPFR_RNDN);
                mpfr_mul(t, t, dg[j], MPFR_RNDN);
                mpfr_add(dG[i], dG[i], t, MPFR_RNDN);
                d[j]--;
            }
        }
    }
}

/* Working vectors of one evaluation: m = I omega + k + L gamma,
   Q = L^T omega, G = grad V, dy = gamma', dw = omega', and those of the
   second derivative. */
#define NVEC 12
typedef struct
{
    vec3 v[NVEC];
    mpfr_t t, u;
}
work_struct;

enum { M_, Q_, G_, T_, DM_, DQ_, DG_, GAM_, OM_, DY_, DW_, DDG_ };

static void
work_init(work_struct * W, mpfr_prec_t prec)
{
    int i;

    for (i = 0; i < NVEC; i++)
        vec_init(W->v[i], prec);
    mpfr_init2(W->t, prec);
    mpfr_init2(W->u, prec);
}

static void
work_clear(work_struct * W)
{
    int i;

    for (i = 0; i < NVEC; i++)
        vec_clear(W->v[i]);
    mpfr_clear(W->t);
    mpfr_clear(W->u);
}

/* The first derivative at y, and the auxiliary vectors m, Q, G. */
static void
work_rhs(work_struct * W, const _vfy_sysm_struct * s, mpfr_t * y)
{
    mpfr_t * m = W->v[M_], * Q = W->v[Q_], * G = W->v[G_];
    mpfr_t * T = W->v[T_], * g = W->v[GAM_], * w = W->v[OM_];
    mpfr_t * dy = W->v[DY_], * dw = W->v[DW_];
    int i;

    for (i = 0; i < 3; i++)
    {
        mpfr_set(g[i], y[i], MPFR_RNDN);
        mpfr_set(w[i], y[3 + i], MPFR_RNDN);
        mpfr_mul(m[i], s->I[i], w[i], MPFR_RNDN);
        mpfr_add(m[i], m[i], s->k[i], MPFR_RNDN);
    }
    matvec_add(m, s, g, 0, 1, W->t);
    matvec_add(Q, s, w, 1, 1, W->t);
    grad_hess(G, W->v[DG_], s, g, NULL, W->t, W->u);

    /* gamma' = gamma x omega, I omega' = m x omega - L gamma'
       + Q x gamma + gamma x G */
    CROSS_ADD(dy, g, w, 1, W->t);
    CROSS_ADD(T, m, w, 1, W->t);
    matvec_add(T, s, dy, 0, -1, W->t);
    CROSS_ADD(T, Q, g, 1, W->t);
    CROSS_ADD(T, g, G, 1, W->t);
    for (i = 0; i < 3; i++)
        mpfr_div(dw[i], T[i], s->I[i], MPFR_RNDN);
}

void
vfy_rhs_mpfr(mpfr_t * dy, const vfy_system_t sys, const mpfr_t * y)
{
    mpfr_prec_t prec = max_prec(dy, 6) + GUARD;
    _vfy_sysm_struct S;
    work_struct W;
    int i;

    _vfy_sysm_init(&S, sys, prec);
    work_init(&W, prec);
    work_rhs(&W, &S, (mpfr_t *) y);
    for (i = 0; i < 3; i++)
    {
        mpfr_set(dy[i], W.v[DY_][i], MPFR_RNDN);
        mpfr_set(dy[3 + i], W.v[DW_][i], MPFR_RNDN);
    }
    work_clear(&W);
    _vfy_sysm_clear(&S);
}

void
vfy_rhs2_mpfr(mpfr_t * ddy, const vfy_system_t sys, const mpfr_t * y)
{
    mpfr_prec_t prec = max_prec(ddy, 6) + GUARD;
    _vfy_sysm_struct S;
    work_struct W;
    mpfr_t * m, * Q, * G, * T, * dm, * dQ, * dG, * g, * w, * dy, * dw;
    mpfr_t * ddg;
    int i;

    _vfy_sysm_init(&S, sys, prec);
    work_init(&W, prec);
    work_rhs(&W, &S, (mpfr_t *) y);
    m = W.v[M_], Q = W.v[Q_], G = W.v[G_], T = W.v[T_];
    dm = W.v[DM_], dQ = W.v[DQ_], dG = W.v[DG_], g = W.v[GAM_];
    w = W.v[OM_], dy = W.v[DY_], dw = W.v[DW_], ddg = W.v[DDG_];

    /* gamma'' = gamma' x omega + gamma x omega' */
    CROSS_ADD(ddg, dy, w, 1, W.t);
    CROSS_ADD(ddg, g, dw, 1, W.t);

    /* I omega'' = m' x omega + m x omega' - L gamma'' + Q' x gamma
                   + Q x gamma' + gamma' x G + gamma x G' */
    for (i = 0; i < 3; i++)
    {
        mpfr_mul(dm[i], S.I[i], dw[i], MPFR_RNDN);
        mpfr_set_zero(T[i], 1);
        mpfr_set_zero(G[i], 1);
        mpfr_set_zero(dG[i], 1);
    }
    matvec_add(dm, &S, dy, 0, 1, W.t);
    matvec_add(dQ, &S, dw, 1, 1, W.t);
    grad_hess(G, dG, &S, g, dy, W.t, W.u);

    CROSS_ADD(T, dm, w, 1, W.t);
    CROSS_ADD(T, m, dw, 1, W.t);
    matvec_add(T, &S, ddg, 0, -1, W.t);
    CROSS_ADD(T, dQ, g, 1, W.t);
    CROSS_ADD(T, Q, dy, 1, W.t);
    CROSS_ADD(T, dy, G, 1, W.t);
    CROSS_ADD(T, g, dG, 1, W.t);

    for (i = 0; i < 3; i++)
    {
        mpfr_set(ddy[i], ddg[i], MPFR_RNDN);
        mpfr_div(ddy[3 + i], T[i], S.I[i], MPFR_RNDN);
    }
    work_clear(&W);
    _vfy_sysm_clear(&S);
}

void
_vfy_integrals_sysm(mpfr_t * out, const _vfy_sysm_struct * S,
                    const mpfr_t * y, mpfr_prec_t prec)
{
    mpfr_t * g = (mpfr_t *) y, * w = (mpfr_t *) y + 3;
    mpfr_t V, t, u;
    vec3 m;
    slong k;
    int i, d[3] = {0, 0, 0};

    mpfr_init2(V, prec);
    mpfr_init2(t, prec);
    mpfr_init2(u, prec);
    vec_init(m, prec);

    mpfr_set_zero(V, 1);
    for (k = 0; k < S->nterms; k++)
    {
        mono(t, g, S->e[k], d, u);
        mpfr_mul(t, t, S->c[k], MPFR_RNDN);
        mpfr_add(V, V, t, MPFR_RNDN);
    }
    for (i = 0; i < 3; i++)
    {
        mpfr_mul(m[i], S->I[i], w[i], MPFR_RNDN);
        mpfr_add(m[i], m[i], S->k[i], MPFR_RNDN);
    }
    matvec_add(m, S, g, 0, 1, t);

    /* out = (V + 1/2 sum I_i w_i^2, sum g_i^2, sum m_i g_i) */
    mpfr_set_zero(t, 1);
    for (i = 0; i < 3; i++)
    {
        mpfr_mul(u, S->I[i], w[i], MPFR_RNDN);
        mpfr_fma(t, u, w[i], t, MPFR_RNDN);
    }
    mpfr_div_2ui(t, t, 1, MPFR_RNDN);
    mpfr_add(out[0], V, t, MPFR_RNDN);

    mpfr_set_zero(t, 1);
    for (i = 0; i < 3; i++)
        mpfr_fma(t, g[i], g[i], t, MPFR_RNDN);
    mpfr_set(out[1], t, MPFR_RNDN);

    mpfr_set_zero(t, 1);
    for (i = 0; i < 3; i++)
        mpfr_fma(t, m[i], g[i], t, MPFR_RNDN);
    mpfr_set(out[2], t, MPFR_RNDN);

    mpfr_clear(V);
    mpfr_clear(t);
    mpfr_clear(u);
    vec_clear(m);
}

void
vfy_integrals_mpfr(mpfr_t * out, const vfy_system_t sys, const mpfr_t * y)
{
    mpfr_prec_t prec = max_prec(out, 3) + GUARD;
    _vfy_sysm_struct S;

    _vfy_sysm_init(&S, sys, prec);
    _vfy_integrals_sysm(out, &S, y, prec);
    _vfy_sysm_clear(&S);
}
