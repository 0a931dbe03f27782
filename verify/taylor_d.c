/*
    taylor_d.c: the Taylor series integrator of (1) in double.

    The Taylor coefficients x_n of the solution at the current point come
    from the recurrences obtained by equating powers of the time in (1):
    every product in the vector field is a Cauchy product of series, and
    each monomial of grad V is built from cached powers gamma_i^e, one
    series product per power and per monomial.

    Order and step size follow A. Jorba and M. Zou (Experiment. Math. 14,
    2005): order p = -log(tol)/2 + 1, and h the largest step with
    |x_j| h^j <= tol |y| h for the last two coefficients j = p-1, p, times
    a safety factor.  The first omitted term x_{p+1} is then checked
    against the same bound; a step that fails is shrunk (and counted as
    rejected).  Steps are cut to land exactly on the output times.  The
    state is accumulated with compensated summation, so that the rounding
    of y + (increment) does not build up over the steps.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <float.h>
#include <math.h>
#include "verify_impl.h"

typedef struct
{
    slong N;            /* coefficients 0 .. N-1 of every series */
    double * mem;
    double * x[6];      /* gamma, omega */
    double * P[3];      /* I omega + k + L gamma */
    double * R[3];      /* L^T omega - grad V */
    double ** pw[3];    /* pw[i][e] = gamma_i^e, e = 0 .. emax_i */
    double ** u;        /* u[m] = gamma1^a gamma2^b */
    double ** v;        /* v[m] = u[m] gamma3^c, the monomial m */
    int * uconv, * vconv;
    double * ecoef;     /* Vcoef[term] * mult of each grad V entry */
}
eng_struct;

static void
eng_init(eng_struct * E, const _vfy_plan_struct * pl,
         const _vfy_sysd_struct * S, slong N)
{
    slong nser, m, e, pos;
    double * one;
    int i;

    nser = 6 + 3 + 3 + 1 + 2 * pl->nmono;
    for (i = 0; i < 3; i++)
        nser += pl->emax[i];
    E->N = N;
    E->mem = flint_calloc(nser * N, sizeof(double));
    pos = 0;
#define NEXT (E->mem + N * (pos++))
    for (i = 0; i < 6; i++)
        E->x[i] = NEXT;
    for (i = 0; i < 3; i++)
    {
        E->P[i] = NEXT;
        E->R[i] = NEXT;
    }
    one = NEXT;
    one[0] = 1;
    for (i = 0; i < 3; i++)
    {
        E->pw[i] = flint_malloc((pl->emax[i] + 2) * sizeof(double *));
        E->pw[i][0] = one;
        E->pw[i][1] = E->x[i];
        for (e = 2; e <= (slong) pl->emax[i]; e++)
            E->pw[i][e] = NEXT;
    }

    E->u = flint_malloc((pl->nmono + 1) * sizeof(double *));
    E->v = flint_malloc((pl->nmono + 1) * sizeof(double *));
    E->uconv = flint_malloc((pl->nmono + 1) * sizeof(int));
    E->vconv = flint_malloc((pl->nmono + 1) * sizeof(int));
    for (m = 0; m < pl->nmono; m++)
    {
        const ulong * ex = pl->mexp[m];

        E->uconv[m] = (ex[0] != 0 && ex[1] != 0);
        if (E->uconv[m])
            E->u[m] = NEXT;
        else
            E->u[m] = (ex[0] == 0) ? E->pw[1][ex[1]] : E->pw[0][ex[0]];
        E->vconv[m] = (ex[2] != 0 && (ex[0] != 0 || ex[1] != 0));
        if (E->vconv[m])
            E->v[m] = NEXT;
        else
            E->v[m] = (ex[2] == 0) ? E->u[m] : E->pw[2][ex[2]];
    }
#undef NEXT

    E->ecoef = flint_malloc((pl->nent + 1) * sizeof(double));
    for (m = 0; m < pl->nent; m++)
        E->ecoef[m] = S->c[pl->term[m]] * (double) pl->mult[m];
}

static void
eng_clear(eng_struct * E)
{
    int i;

    for (i = 0; i < 3; i++)
        flint_free(E->pw[i]);
    flint_free(E->u);
    flint_free(E->v);
    flint_free(E->uconv);
    flint_free(E->vconv);
    flint_free(E->ecoef);
    flint_free(E->mem);
}

/* coefficient n of the product of the series a and b */
static double
conv(const double * a, const double * b, slong n)
{
    double s = 0;
    slong j;

    for (j = 0; j <= n; j++)
        s += a[j] * b[n - j];
    return s;
}

/* c += coefficient n of the cross product of the series a and b */
static void
cross_conv(double c[3], double * const a[3], double * const b[3], slong n)
{
    double s0 = 0, s1 = 0, s2 = 0;
    slong j;

    for (j = 0; j <= n; j++)
    {
        s0 += a[1][j] * b[2][n - j] - a[2][j] * b[1][n - j];
        s1 += a[2][j] * b[0][n - j] - a[0][j] * b[2][n - j];
        s2 += a[0][j] * b[1][n - j] - a[1][j] * b[0][n - j];
    }
    c[0] += s0;
    c[1] += s1;
    c[2] += s2;
}

/* Sets the coefficients 1 .. N-1 from coefficient 0 of x. */
static void
eng_coeffs(eng_struct * E, const _vfy_plan_struct * pl,
           const _vfy_sysd_struct * S)
{
    double G[3], A[3], T[3];
    double * const * g = E->x, * const * w = E->x + 3;
    slong n, m, e;
    int i, j;

    for (n = 0; n + 1 < E->N; n++)
    {
        for (i = 0; i < 3; i++)
        {
            E->P[i][n] = S->I[i] * w[i][n] + (n == 0 ? S->k[i] : 0);
            for (j = 0; j < 3; j++)
                E->P[i][n] += S->L[i][j] * g[j][n];
        }

        for (i = 0; i < 3; i++)
            for (e = 2; e <= (slong) pl->emax[i]; e++)
                E->pw[i][e][n] = conv(E->pw[i][e - 1], g[i], n);
        for (m = 0; m < pl->nmono; m++)
        {
            const ulong * ex = pl->mexp[m];

            if (E->uconv[m])
                E->u[m][n] = conv(E->pw[0][ex[0]], E->pw[1][ex[1]], n);
            if (E->vconv[m])
                E->v[m][n] = conv(E->u[m], E->pw[2][ex[2]], n);
        }
        G[0] = G[1] = G[2] = 0;
        for (m = 0; m < pl->nent; m++)
            G[pl->comp[m]] += E->ecoef[m] * E->v[pl->mono[m]][n];
        for (i = 0; i < 3; i++)
        {
            E->R[i][n] = -G[i];
            for (j = 0; j < 3; j++)
                E->R[i][n] += S->L[j][i] * w[j][n];
        }

        /* A = [gamma x omega]_n,
           T = [P x omega + R x gamma]_n - L A */
        A[0] = A[1] = A[2] = 0;
        T[0] = T[1] = T[2] = 0;
        cross_conv(A, g, w, n);
        cross_conv(T, E->P, w, n);
        cross_conv(T, E->R, g, n);
        for (i = 0; i < 3; i++)
        {
            for (j = 0; j < 3; j++)
                T[i] -= S->L[i][j] * A[j];
            g[i][n + 1] = A[i] / (n + 1);
            w[i][n + 1] = T[i] / (S->I[i] * (n + 1));
        }
    }
}

/* log of the max norm of coefficient n; -HUGE_VAL if zero, NaN if not
   finite */
static double
log_norm(const eng_struct * E, slong n)
{
    double m = 0;
    int c;

    for (c = 0; c < 6; c++)
    {
        if (!isfinite(E->x[c][n]))
            return NAN;
        m = FLINT_MAX(m, fabs(E->x[c][n]));
    }
    return (m == 0) ? -HUGE_VAL : log(m);
}

static void
update_drift(vfy_stats_t st, const double I0[3], const double I1[3])
{
    double d;

    d = fabs(I1[0] - I0[0]) / FLINT_MAX(1, fabs(I0[0]));
    st->max_energy_drift = FLINT_MAX(st->max_energy_drift, d);
    d = fabs(I1[1] - I0[1]);
    st->max_sphere_drift = FLINT_MAX(st->max_sphere_drift, d);
    d = fabs(I1[2] - I0[2]) / FLINT_MAX(1, fabs(I0[2]));
    st->max_cyclic_drift = FLINT_MAX(st->max_cyclic_drift, d);
}

int
vfy_ode_d(double * ys, const vfy_system_t sys, const double y0[6],
          const double * ts, slong n, double tol, vfy_stats_t stats)
{
    _vfy_sysd_struct S;
    _vfy_plan_struct pl;
    eng_struct E;
    double t = 0, y[6], ylo[6], I0[3], I1[3], lts, lnp1, h, rem;
    double * lnrm;
    slong p, i = 0, c, j;
    int hit, status = 0;

    stats->steps = stats->rejected = 0;
    stats->max_energy_drift = 0;
    stats->max_sphere_drift = 0;
    stats->max_cyclic_drift = 0;

    if (!(tol > 0))
        tol = DBL_EPSILON;
    p = _vfy_taylor_order(log(tol));
    _vfy_sysd_init(&S, sys);
    _vfy_plan_init(&pl, sys);
    eng_init(&E, &pl, &S, p + 2);
    lnrm = flint_malloc((p + 2) * sizeof(double));

    for (c = 0; c < 6; c++)
    {
        y[c] = y0[c];
        ylo[c] = 0;
        if (!isfinite(y[c]))
            status = 1;
    }
    _vfy_integrals_sysd(I0, &S, y);

    while (status == 0 && i < n)
    {
        if (!(ts[i] >= t))          /* decreasing or NaN time */
        {
            status = 1;
            break;
        }
        if (ts[i] == t)
        {
            for (c = 0; c < 6; c++)
                ys[6 * i + c] = y[c];
            i++;
            continue;
        }

        for (c = 0; c < 6; c++)
            E.x[c][0] = y[c];
        eng_coeffs(&E, &pl, &S);
        for (j = 0; j < p + 2; j++)
        {
            lnrm[j] = log_norm(&E, j);
            if (isnan(lnrm[j]))
                status = 1;
        }
        if (status)
            break;

        lts = log(tol) + (lnrm[0] > -HUGE_VAL ? lnrm[0] : 0);
        h = _vfy_step_size(lnrm[p - 1], lnrm[p], p, lts);
        rem = ts[i] - t;
        hit = (h >= rem);
        if (hit)
            h = rem;

        /* the first omitted term: |x_{p+1}| h^(p+1) <= tol scale h */
        lnp1 = lnrm[p + 1];
        while (lnp1 + p * log(h) > lts)
        {
            stats->rejected++;
            h = 0.9 * exp((lts - lnp1) / p);
            hit = 0;
        }
        if (!hit)
            h = (t + h) - t;
        /* a step cut short by an output time may be tiny: only the error
           control's step size can underflow */
        if (!hit && !(h > ldexp(1.0, -40) * (1 + fabs(t))))
        {
            status = 1;
            break;
        }

        /* y += sum_{j >= 1} x_j h^j (Horner), the rounding error of the
           addition being carried to the next step (TwoSum) */
        for (c = 0; c < 6; c++)
        {
            double d = E.x[c][p], sum, bb;

            for (j = p - 1; j >= 1; j--)
                d = d * h + E.x[c][j];
            d = d * h + ylo[c];
            sum = y[c] + d;
            bb = sum - y[c];
            ylo[c] = (y[c] - (sum - bb)) + (d - bb);
            y[c] = sum;
            if (!isfinite(sum))
                status = 1;
        }
        if (status)
            break;
        t = hit ? ts[i] : t + h;
        stats->steps++;
        _vfy_integrals_sysd(I1, &S, y);
        update_drift(stats, I0, I1);
    }

    /* nothing misleading on failure */
    if (status)
        for ( ; i < n; i++)
            for (c = 0; c < 6; c++)
                ys[6 * i + c] = NAN;

    flint_free(lnrm);
    eng_clear(&E);
    _vfy_plan_clear(&pl);
    _vfy_sysd_clear(&S);
    return status;
}
