/*
    rhs.c: the vector field (1), its derivative along the flow and the
    first integrals, in double.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include "verify_impl.h"

static void
cross(double c[3], const double a[3], const double b[3])
{
    double c0 = a[1] * b[2] - a[2] * b[1];
    double c1 = a[2] * b[0] - a[0] * b[2];
    double c2 = a[0] * b[1] - a[1] * b[0];

    c[0] = c0;
    c[1] = c1;
    c[2] = c2;
}

/* c = L a, or L^T a if tr, with the L of S */
static void
lmul(double c[3], const _vfy_sysd_struct * S, const double a[3], int tr)
{
    int i;

    for (i = 0; i < 3; i++)
    {
        if (tr)
            c[i] = S->L[0][i] * a[0] + S->L[1][i] * a[1] + S->L[2][i] * a[2];
        else
            c[i] = S->L[i][0] * a[0] + S->L[i][1] * a[1] + S->L[i][2] * a[2];
    }
}

/* c = M a */
static void
mat3vec(double c[3], double M[3][3], const double a[3])
{
    int i;

    for (i = 0; i < 3; i++)
        c[i] = M[i][0] * a[0] + M[i][1] * a[1] + M[i][2] * a[2];
}

static double
ipow(double x, ulong n)
{
    double r = 1.0;

    for ( ; n > 0; n--)
        r *= x;
    return r;
}

/* gamma1^(e1 - d1) gamma2^(e2 - d2) gamma3^(e3 - d3), exponents >= 0 */
static double
mono(const double g[3], const ulong e[3], const int d[3])
{
    return ipow(g[0], e[0] - d[0]) * ipow(g[1], e[1] - d[1])
         * ipow(g[2], e[2] - d[2]);
}

void
_vfy_sysd_init(_vfy_sysd_struct * S, const vfy_system_t sys)
{
    slong t;
    int i, j;

    for (i = 0; i < 3; i++)
    {
        S->I[i] = fmpq_get_d(sys->I + i);
        S->k[i] = fmpq_get_d(sys->k + i);
        for (j = 0; j < 3; j++)
            S->L[i][j] = fmpq_get_d(sys->L[i] + j);
    }
    S->nterms = sys->nterms;
    S->c = flint_malloc((sys->nterms + 1) * sizeof(double));
    for (t = 0; t < sys->nterms; t++)
        S->c[t] = fmpq_get_d(sys->Vcoef + t);
    S->e = sys->Vexp;
}

void
_vfy_sysd_clear(_vfy_sysd_struct * S)
{
    flint_free(S->c);
}

/* G = grad V(g); if dg is not NULL, also dG = Hess V(g) dg */
static void
grad_hess(double G[3], double dG[3], const _vfy_sysd_struct * S,
          const double g[3], const double * dg)
{
    slong t;
    int i, j, d[3];

    for (i = 0; i < 3; i++)
        G[i] = dG[i] = 0;

    for (t = 0; t < S->nterms; t++)
    {
        const ulong * e = S->e[t];

        for (i = 0; i < 3; i++)
        {
            if (e[i] == 0)
                continue;
            d[0] = d[1] = d[2] = 0;
            d[i] = 1;
            G[i] += S->c[t] * e[i] * mono(g, e, d);
            if (dg == NULL)
                continue;
            for (j = 0; j < 3; j++)
            {
                if (e[j] <= (ulong) d[j])
                    continue;
                d[j]++;
                dG[i] += S->c[t] * e[i] * (e[j] - d[j] + 1)
                         * mono(g, e, d) * dg[j];
                d[j]--;
            }
        }
    }
}

/* dy = f(y); the auxiliary vectors of the formula are returned too */
static void
rhs_parts(double dy[6], double m[3], double Q[3], double G[3],
          const _vfy_sysd_struct * S, const double y[6])
{
    const double * g = y, * w = y + 3;
    double T[3], u[3], v[3], dG[3];
    int i;

    lmul(m, S, g, 0);
    for (i = 0; i < 3; i++)
        m[i] += S->I[i] * w[i] + S->k[i];
    lmul(Q, S, w, 1);
    grad_hess(G, dG, S, g, NULL);

    cross(dy, g, w);                /* gamma' = gamma x omega */
    cross(T, m, w);
    lmul(u, S, dy, 0);
    cross(v, Q, g);
    for (i = 0; i < 3; i++)
        T[i] += v[i] - u[i];
    cross(v, g, G);
    for (i = 0; i < 3; i++)
        dy[3 + i] = (T[i] + v[i]) / S->I[i];
}

void
_vfy_rhs_sysd(double dy[6], const _vfy_sysd_struct * S, const double y[6])
{
    double m[3], Q[3], G[3];

    rhs_parts(dy, m, Q, G, S, y);
}

void
vfy_rhs_d(double dy[6], const vfy_system_t sys, const double y[6])
{
    _vfy_sysd_struct S;

    _vfy_sysd_init(&S, sys);
    _vfy_rhs_sysd(dy, &S, y);
    _vfy_sysd_clear(&S);
}

void
vfy_rhs2_d(double ddy[6], const vfy_system_t sys, const double y[6])
{
    _vfy_sysd_struct S;
    const double * g = y, * w = y + 3;
    double dy[6], m[3], Q[3], G[3], dm[3], dQ[3], dG[3], T[3], u[3];
    const double * dg = dy, * dw = dy + 3;
    int i;

    _vfy_sysd_init(&S, sys);
    rhs_parts(dy, m, Q, G, &S, y);

    /* gamma'' = gamma' x omega + gamma x omega' */
    cross(ddy, dg, w);
    cross(u, g, dw);
    for (i = 0; i < 3; i++)
        ddy[i] += u[i];

    /* I omega'' = m' x omega + m x omega' - L gamma'' + Q' x gamma
                   + Q x gamma' + gamma' x G + gamma x G' */
    lmul(dm, &S, dg, 0);
    for (i = 0; i < 3; i++)
        dm[i] += S.I[i] * dw[i];
    lmul(dQ, &S, dw, 1);
    grad_hess(G, dG, &S, g, dg);

    cross(T, dm, w);
    cross(u, m, dw);
    for (i = 0; i < 3; i++)
        T[i] += u[i];
    lmul(u, &S, ddy, 0);
    for (i = 0; i < 3; i++)
        T[i] -= u[i];
    cross(u, dQ, g);
    for (i = 0; i < 3; i++)
        T[i] += u[i];
    cross(u, Q, dg);
    for (i = 0; i < 3; i++)
        T[i] += u[i];
    cross(u, dg, G);
    for (i = 0; i < 3; i++)
        T[i] += u[i];
    cross(u, g, dG);
    for (i = 0; i < 3; i++)
        ddy[3 + i] = (T[i] + u[i]) / S.I[i];

    _vfy_sysd_clear(&S);
}

void
_vfy_integrals_sysd(double out[3], const _vfy_sysd_struct * S,
                    const double y[6])
{
    const double * g = y, * w = y + 3;
    double V = 0, m[3];
    slong t;
    int i, d[3] = {0, 0, 0};

    for (t = 0; t < S->nterms; t++)
        V += S->c[t] * mono(g, S->e[t], d);

    lmul(m, S, g, 0);
    out[0] = V;
    out[1] = 0;
    out[2] = 0;
    for (i = 0; i < 3; i++)
    {
        m[i] += S->I[i] * w[i] + S->k[i];
        out[0] += 0.5 * S->I[i] * w[i] * w[i];
        out[1] += g[i] * g[i];
        out[2] += m[i] * g[i];
    }
}

void
vfy_integrals_d(double out[3], const vfy_system_t sys, const double y[6])
{
    _vfy_sysd_struct S;

    _vfy_sysd_init(&S, sys);
    _vfy_integrals_sysd(out, &S, y);
    _vfy_sysd_clear(&S);
}

void
vfy_rhs_paper_d(double dy[6], const fmpq * ABC, const fmpq * s,
                const fmpq * k, const fmpq * K, const fmpq * J,
                const double y[6])
{
    const double * g = y, * w = y + 3;
    double Kb[3][3], Jd[3][3], m[3], u[3], T[3], tr;
    int i, j;

    tr = fmpq_get_d(K + 0) + fmpq_get_d(K + 4) + fmpq_get_d(K + 8);
    for (i = 0; i < 3; i++)
    {
        for (j = 0; j < 3; j++)
        {
            Kb[i][j] = -fmpq_get_d(K + 3 * i + j);
            Jd[i][j] = fmpq_get_d(J + 3 * i + j);
        }
        Kb[i][i] += tr / 2;
    }

    /* gamma' = -omega x gamma */
    cross(dy, w, g);
    for (i = 0; i < 3; i++)
        dy[i] = -dy[i];

    /* I omega' = -omega x (I omega + k + Kbar gamma)
                  + gamma x (s + J gamma) */
    mat3vec(m, Kb, g);
    mat3vec(u, Jd, g);
    for (i = 0; i < 3; i++)
    {
        m[i] += fmpq_get_d(ABC + i) * w[i] + fmpq_get_d(k + i);
        u[i] += fmpq_get_d(s + i);
    }
    cross(T, w, m);
    cross(m, g, u);
    for (i = 0; i < 3; i++)
        dy[3 + i] = (m[i] - T[i]) / fmpq_get_d(ABC + i);
}
