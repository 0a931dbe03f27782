/*
    system.c: the exact data of a system (1), and the bookkeeping of
    grad V that the integrators share.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <math.h>
#include "verify_impl.h"

void
vfy_system_init(vfy_system_t sys)
{
    int i, j;

    for (i = 0; i < 3; i++)
    {
        fmpq_init(sys->I + i);
        fmpq_one(sys->I + i);
        fmpq_init(sys->k + i);
        for (j = 0; j < 3; j++)
            fmpq_init(sys->L[i] + j);
    }
    sys->nterms = 0;
    sys->Vcoef = NULL;
    sys->Vexp = NULL;
}

void
vfy_system_clear(vfy_system_t sys)
{
    slong t;
    int i, j;

    for (i = 0; i < 3; i++)
    {
        fmpq_clear(sys->I + i);
        fmpq_clear(sys->k + i);
        for (j = 0; j < 3; j++)
            fmpq_clear(sys->L[i] + j);
    }
    for (t = 0; t < sys->nterms; t++)
        fmpq_clear(sys->Vcoef + t);
    flint_free(sys->Vcoef);
    flint_free(sys->Vexp);
    sys->nterms = 0;
    sys->Vcoef = NULL;
    sys->Vexp = NULL;
}

void
vfy_system_add_term(vfy_system_t sys, const fmpq_t c,
                    ulong e1, ulong e2, ulong e3)
{
    slong n = sys->nterms;

    sys->Vcoef = flint_realloc(sys->Vcoef, (n + 1) * sizeof(fmpq));
    sys->Vexp = flint_realloc(sys->Vexp, (n + 1) * sizeof(ulong[3]));
    fmpq_init(sys->Vcoef + n);
    fmpq_set(sys->Vcoef + n, c);
    sys->Vexp[n][0] = e1;
    sys->Vexp[n][1] = e2;
    sys->Vexp[n][2] = e3;
    sys->nterms = n + 1;
}

void
vfy_system_set_paper(vfy_system_t sys, const fmpq * ABC,
                     const fmpq * s, const fmpq * k,
                     const fmpq * K, const fmpq * J)
{
    fmpq_t c;
    int i, j;

    vfy_system_clear(sys);
    vfy_system_init(sys);
    fmpq_init(c);

    for (i = 0; i < 3; i++)
    {
        fmpq_set(sys->I + i, ABC + i);
        fmpq_set(sys->k + i, k + i);
        for (j = 0; j < 3; j++)
        {
            fmpq_div_2exp(sys->L[i] + j, K + 3 * i + j, 1);
            fmpq_neg(sys->L[i] + j, sys->L[i] + j);
        }
    }

    /* s.gamma */
    for (i = 0; i < 3; i++)
        vfy_system_add_term(sys, s + i, i == 0, i == 1, i == 2);

    /* gamma.J gamma / 2 = sum_i J_ii g_i^2 / 2 + sum_{i<j} J_ij g_i g_j */
    for (i = 0; i < 3; i++)
    {
        fmpq_div_2exp(c, J + 4 * i, 1);
        vfy_system_add_term(sys, c, 2 * (i == 0), 2 * (i == 1),
                            2 * (i == 2));
    }
    for (i = 0; i < 3; i++)
    {
        for (j = i + 1; j < 3; j++)
        {
            /* the symmetric J is read as (J_ij + J_ji) / 2 */
            fmpq_add(c, J + 3 * i + j, J + 3 * j + i);
            fmpq_div_2exp(c, c, 1);
            vfy_system_add_term(sys, c, (i == 0) + (j == 0),
                                (i == 1) + (j == 1), (i == 2) + (j == 2));
        }
    }

    fmpq_clear(c);
}

/* Index of the exponent vector e in P->mexp, appended if new. */
static slong
_plan_mono(_vfy_plan_struct * P, const ulong e[3])
{
    slong m;
    int i;

    for (m = 0; m < P->nmono; m++)
        if (P->mexp[m][0] == e[0] && P->mexp[m][1] == e[1]
                && P->mexp[m][2] == e[2])
            return m;

    for (i = 0; i < 3; i++)
    {
        P->mexp[m][i] = e[i];
        if (e[i] > P->emax[i])
            P->emax[i] = e[i];
    }
    P->nmono = m + 1;
    return m;
}

void
_vfy_plan_init(_vfy_plan_struct * P, const vfy_system_t sys)
{
    slong t, cap = 3 * sys->nterms + 1;
    ulong e[3];
    int i;

    P->nmono = 0;
    P->nent = 0;
    P->mexp = flint_malloc(cap * sizeof(ulong[3]));
    P->term = flint_malloc(cap * sizeof(slong));
    P->comp = flint_malloc(cap * sizeof(int));
    P->mono = flint_malloc(cap * sizeof(slong));
    P->mult = flint_malloc(cap * sizeof(ulong));
    P->emax[0] = P->emax[1] = P->emax[2] = 0;

    for (t = 0; t < sys->nterms; t++)
    {
        if (fmpq_is_zero(sys->Vcoef + t))
            continue;
        for (i = 0; i < 3; i++)
        {
            if (sys->Vexp[t][i] == 0)
                continue;
            e[0] = sys->Vexp[t][0];
            e[1] = sys->Vexp[t][1];
            e[2] = sys->Vexp[t][2];
            e[i]--;
            P->term[P->nent] = t;
            P->comp[P->nent] = i;
            P->mult[P->nent] = sys->Vexp[t][i];
            P->mono[P->nent] = _plan_mono(P, e);
            P->nent++;
        }
    }
}

void
_vfy_plan_clear(_vfy_plan_struct * P)
{
    flint_free(P->mexp);
    flint_free(P->term);
    flint_free(P->comp);
    flint_free(P->mono);
    flint_free(P->mult);
}

slong
_vfy_taylor_order(double log_tol)
{
    slong p = (slong) ceil(-log_tol / 2 + 1);

    return FLINT_MAX(p, 6);
}

double
_vfy_step_size(double log_nrm_pm1, double log_nrm_p, slong p,
               double log_tol_scale)
{
    const double safety = 0.9;
    double lh = HUGE_VAL;

    /* |x_j| h^(j-1) <= tol * scale */
    if (log_nrm_pm1 > -HUGE_VAL)
        lh = (log_tol_scale - log_nrm_pm1) / (p - 2);
    if (log_nrm_p > -HUGE_VAL)
        lh = FLINT_MIN(lh, (log_tol_scale - log_nrm_p) / (p - 1));

    return (lh == HUGE_VAL) ? HUGE_VAL : safety * exp(lh);
}
