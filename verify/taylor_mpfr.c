/*
    taylor_mpfr.c: the Taylor series integrator of (1) in MPFR, the same
    method as taylor_d.c (see there) at a working precision of prec plus
    guard bits, with order ~ prec log(2) / 2.  The stepping, the state and
    the integrals are MPFR; the series are Arb vectors used as plain
    floating point numbers (midpoints, radii zero), for Arb's fast dot
    product.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <math.h>
#include "verify_impl.h"

#define GUARD 32
#define RND ARF_RND_NEAR

/* The series live in Arb vectors whose radii stay zero: only midpoints
   (floating point numbers at the working precision, rounded to nearest)
   are used, and every Cauchy product is an arb_approx_dot call, which
   accumulates the terms nearly exactly and rounds once at the end. */
typedef struct
{
    slong N;                /* coefficients 0 .. N-1 of every series */
    slong nmem;
    slong wp;
    arb_ptr mem;
    arb_ptr x[6];           /* gamma, omega */
    arb_ptr P[3];           /* I omega + k + L gamma */
    arb_ptr R[3];           /* L^T omega - grad V */
    arb_ptr * pw[3];        /* pw[i][e] = gamma_i^e */
    arb_ptr * u, * v;       /* u[m] = gamma1^a gamma2^b, v[m] = monomial */
    int * uconv, * vconv;
    arf_struct I[3], k[3], L[3][3];
    arb_ptr ecoef;          /* Vcoef[term] * mult of each grad V entry */
    arb_struct A[3], B[3], C[3];   /* workspace of one order */
    arb_t t1, t2;
}
eng_struct;

static void
eng_init(eng_struct * E, const _vfy_plan_struct * pl,
         const _vfy_sysm_struct * S, slong N, mpfr_prec_t wp)
{
    slong nser, m, e, pos;
    arb_ptr one;
    int i, j;

    nser = 6 + 3 + 3 + 1 + 2 * pl->nmono;
    for (i = 0; i < 3; i++)
        nser += pl->emax[i];
    E->N = N;
    E->wp = wp;
    E->nmem = nser * N;
    E->mem = _arb_vec_init(E->nmem);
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
    arb_one(one);
    for (i = 0; i < 3; i++)
    {
        E->pw[i] = flint_malloc((pl->emax[i] + 2) * sizeof(arb_ptr));
        E->pw[i][0] = one;
        E->pw[i][1] = E->x[i];
        for (e = 2; e <= (slong) pl->emax[i]; e++)
            E->pw[i][e] = NEXT;
    }

    E->u = flint_malloc((pl->nmono + 1) * sizeof(arb_ptr));
    E->v = flint_malloc((pl->nmono + 1) * sizeof(arb_ptr));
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

    for (i = 0; i < 3; i++)
    {
        arf_init(E->I + i);
        arf_set_mpfr(E->I + i, S->I[i]);
        arf_init(E->k + i);
        arf_set_mpfr(E->k + i, S->k[i]);
        for (j = 0; j < 3; j++)
        {
            arf_init(E->L[i] + j);
            arf_set_mpfr(E->L[i] + j, S->L[i][j]);
        }
        arb_init(E->A + i);
        arb_init(E->B + i);
        arb_init(E->C + i);
    }
    arb_init(E->t1);
    arb_init(E->t2);
    E->ecoef = _arb_vec_init(pl->nent + 1);
    for (m = 0; m < pl->nent; m++)
    {
        arf_ptr z = arb_midref(E->ecoef + m);

        arf_set_mpfr(z, S->c[pl->term[m]]);
        arf_mul_ui(z, z, pl->mult[m], wp, RND);
    }
}

static void
eng_clear(eng_struct * E, const _vfy_plan_struct * pl)
{
    int i, j;

    _arb_vec_clear(E->mem, E->nmem);
    _arb_vec_clear(E->ecoef, pl->nent + 1);
    for (i = 0; i < 3; i++)
    {
        flint_free(E->pw[i]);
        arf_clear(E->I + i);
        arf_clear(E->k + i);
        for (j = 0; j < 3; j++)
            arf_clear(E->L[i] + j);
        arb_clear(E->A + i);
        arb_clear(E->B + i);
        arb_clear(E->C + i);
    }
    arb_clear(E->t1);
    arb_clear(E->t2);
    flint_free(E->u);
    flint_free(E->v);
    flint_free(E->uconv);
    flint_free(E->vconv);
}

/* r = initial + (or - if sub) coefficient n of the product of the series
   a and b; r must not alias initial */
static void
conv(arb_ptr r, arb_srcptr initial, int sub, arb_srcptr a, arb_srcptr b,
     slong n, slong wp)
{
    arb_approx_dot(r, initial, sub, a, 1, b + n, -1, n + 1, wp);
}

/* c = initial + coefficient n of the cross product of the series a, b */
static void
cross_conv(arb_ptr c, arb_srcptr initial, arb_ptr const a[3],
           arb_ptr const b[3], slong n, eng_struct * E)
{
    int i, i1, i2;

    for (i = 0; i < 3; i++)
    {
        i1 = (i + 1) % 3;
        i2 = (i + 2) % 3;
        conv(E->t1, initial == NULL ? NULL : initial + i, 0,
             a[i1], b[i2], n, E->wp);
        conv(c + i, E->t1, 1, a[i2], b[i1], n, E->wp);
    }
}

/* Sets the coefficients 1 .. N-1 from coefficient 0 of x. */
static void
eng_coeffs(eng_struct * E, const _vfy_plan_struct * pl)
{
    arb_ptr const * g = E->x, * w = E->x + 3;
    arf_ptr t = arb_midref(E->t2);
    slong n, m, e, wp = E->wp;
    int i, j;

    for (n = 0; n + 1 < E->N; n++)
    {
        for (i = 0; i < 3; i++)
        {
            arf_ptr z = arb_midref(E->P[i] + n);

            arf_mul(z, E->I + i, arb_midref(w[i] + n), wp, RND);
            if (n == 0)
                arf_add(z, z, E->k + i, wp, RND);
            for (j = 0; j < 3; j++)
                arf_addmul(z, E->L[i] + j, arb_midref(g[j] + n), wp, RND);
        }

        for (i = 0; i < 3; i++)
            for (e = 2; e <= (slong) pl->emax[i]; e++)
                conv(E->pw[i][e] + n, NULL, 0, E->pw[i][e - 1], g[i], n,
                     wp);
        for (m = 0; m < pl->nmono; m++)
        {
            const ulong * ex = pl->mexp[m];

            if (E->uconv[m])
                conv(E->u[m] + n, NULL, 0, E->pw[0][ex[0]],
                     E->pw[1][ex[1]], n, wp);
            if (E->vconv[m])
                conv(E->v[m] + n, NULL, 0, E->u[m], E->pw[2][ex[2]], n,
                     wp);
        }
        for (i = 0; i < 3; i++)
        {
            arf_ptr z = arb_midref(E->R[i] + n);

            arf_zero(z);
            for (j = 0; j < 3; j++)
                arf_addmul(z, E->L[j] + i, arb_midref(w[j] + n), wp, RND);
        }
        for (m = 0; m < pl->nent; m++)
        {
            arf_ptr z = arb_midref(E->R[pl->comp[m]] + n);

            arf_mul(t, arb_midref(E->ecoef + m),
                    arb_midref(E->v[pl->mono[m]] + n), wp, RND);
            arf_sub(z, z, t, wp, RND);
        }

        /* A = [gamma x omega]_n,
           C = [P x omega + R x gamma]_n - L A */
        cross_conv(E->A, NULL, g, w, n, E);
        cross_conv(E->B, NULL, E->P, w, n, E);
        cross_conv(E->C, E->B, E->R, g, n, E);
        for (i = 0; i < 3; i++)
        {
            arf_ptr z = arb_midref(E->C + i);

            for (j = 0; j < 3; j++)
            {
                arf_mul(t, E->L[i] + j, arb_midref(E->A + j), wp, RND);
                arf_sub(z, z, t, wp, RND);
            }
            arf_div_ui(arb_midref(g[i] + n + 1), arb_midref(E->A + i),
                       n + 1, wp, RND);
            arf_div(z, z, E->I + i, wp, RND);
            arf_div_ui(arb_midref(w[i] + n + 1), z, n + 1, wp, RND);
        }
    }
}

/* log of the max norm of coefficient n; -HUGE_VAL if zero, NaN if not
   finite */
static double
log_norm(eng_struct * E, slong n)
{
    arf_srcptr m = arb_midref(E->x[0] + n);
    arf_ptr t = arb_midref(E->t1);
    slong e;
    int c;

    for (c = 0; c < 6; c++)
    {
        arf_srcptr z = arb_midref(E->x[c] + n);

        if (!arf_is_finite(z))
            return NAN;
        if (arf_cmpabs(z, m) > 0)
            m = z;
    }
    if (arf_is_zero(m))
        return -HUGE_VAL;
    if (!fmpz_fits_si(ARF_EXPREF(m)))
        return NAN;
    /* m = t 2^e with 1/2 <= |t| < 1 */
    e = fmpz_get_si(ARF_EXPREF(m));
    arf_mul_2exp_si(t, m, -e);
    return log(fabs(arf_get_d(t, ARF_RND_NEAR))) + e * log(2.0);
}

/* the drifts of the integrals I1 from I0, in the stats */
static void
update_drift(vfy_stats_t st, mpfr_t * I0, mpfr_t * I1, mpfr_ptr t)
{
    double d, s;

    mpfr_sub(t, I1[0], I0[0], MPFR_RNDN);
    d = fabs(mpfr_get_d(t, MPFR_RNDN));
    s = FLINT_MAX(1, fabs(mpfr_get_d(I0[0], MPFR_RNDN)));
    st->max_energy_drift = FLINT_MAX(st->max_energy_drift, d / s);
    mpfr_sub(t, I1[1], I0[1], MPFR_RNDN);
    d = fabs(mpfr_get_d(t, MPFR_RNDN));
    st->max_sphere_drift = FLINT_MAX(st->max_sphere_drift, d);
    mpfr_sub(t, I1[2], I0[2], MPFR_RNDN);
    d = fabs(mpfr_get_d(t, MPFR_RNDN));
    s = FLINT_MAX(1, fabs(mpfr_get_d(I0[2], MPFR_RNDN)));
    st->max_cyclic_drift = FLINT_MAX(st->max_cyclic_drift, d / s);
}

int
vfy_ode_mpfr(mpfr_t * ys, const vfy_system_t sys, const mpfr_t * y0,
             const double * ts, slong n, mpfr_prec_t prec,
             vfy_stats_t stats)
{
    mpfr_prec_t wp = prec + GUARD;
    _vfy_sysm_struct S;
    _vfy_plan_struct pl;
    eng_struct E;
    mpfr_t t, h, rem, y[6], I0[3], I1[3];
    arf_t hf, acc;
    double ltol, lts, lnp1, hd, remd, * lnrm;
    slong p, i = 0, c, j;
    int hit, status = 0;

    stats->steps = stats->rejected = 0;
    stats->max_energy_drift = 0;
    stats->max_sphere_drift = 0;
    stats->max_cyclic_drift = 0;

    ltol = -(double) prec * log(2.0);
    p = _vfy_taylor_order(ltol);
    _vfy_sysm_init(&S, sys, wp);
    _vfy_plan_init(&pl, sys);
    eng_init(&E, &pl, &S, p + 2, wp);
    lnrm = flint_malloc((p + 2) * sizeof(double));
    mpfr_init2(t, wp);
    mpfr_init2(h, wp);
    mpfr_init2(rem, wp);
    arf_init(hf);
    arf_init(acc);
    for (c = 0; c < 6; c++)
    {
        mpfr_init2(y[c], wp);
        mpfr_set(y[c], y0[c], MPFR_RNDN);
        if (!mpfr_number_p(y[c]))
            status = 1;
    }
    for (c = 0; c < 3; c++)
    {
        mpfr_init2(I0[c], wp);
        mpfr_init2(I1[c], wp);
    }
    _vfy_integrals_sysm(I0, &S, (const mpfr_t *) y, wp);
    mpfr_set_zero(t, 1);

    while (status == 0 && i < n)
    {
        if (isnan(ts[i]) || mpfr_cmp_d(t, ts[i]) > 0)   /* NaN, decreasing */
        {
            status = 1;
            break;
        }
        if (mpfr_cmp_d(t, ts[i]) == 0)
        {
            for (c = 0; c < 6; c++)
                mpfr_set(ys[6 * i + c], y[c], MPFR_RNDN);
            i++;
            continue;
        }

        for (c = 0; c < 6; c++)
            arf_set_mpfr(arb_midref(E.x[c]), y[c]);
        eng_coeffs(&E, &pl);
        for (j = 0; j < p + 2; j++)
        {
            lnrm[j] = log_norm(&E, j);
            if (isnan(lnrm[j]))
                status = 1;
        }
        if (status)
            break;

        lts = ltol + (lnrm[0] > -HUGE_VAL ? lnrm[0] : 0);
        hd = _vfy_step_size(lnrm[p - 1], lnrm[p], p, lts);
        mpfr_d_sub(rem, ts[i], t, MPFR_RNDN);
        remd = mpfr_get_d(rem, MPFR_RNDN);
        hit = (hd >= remd);
        if (hit)
            hd = remd;

        /* the first omitted term: |x_{p+1}| h^(p+1) <= tol scale h */
        lnp1 = lnrm[p + 1];
        while (lnp1 + p * log(hd) > lts)
        {
            stats->rejected++;
            hd = 0.9 * exp((lts - lnp1) / p);
            hit = 0;
        }
        /* a step cut short by an output time may be tiny: only the error
           control's step size can underflow */
        if (!hit && !(hd > ldexp(1.0, -40)
                             * (1 + fabs(mpfr_get_d(t, MPFR_RNDN)))))
        {
            status = 1;
            break;
        }
        if (hit)
            mpfr_set(h, rem, MPFR_RNDN);
        else
            mpfr_set_d(h, hd, MPFR_RNDN);
        arf_set_mpfr(hf, h);

        for (c = 0; c < 6; c++)
        {
            arf_set(acc, arb_midref(E.x[c] + p));
            for (j = p - 1; j >= 0; j--)
            {
                arf_mul(acc, acc, hf, wp, RND);
                arf_add(acc, acc, arb_midref(E.x[c] + j), wp, RND);
            }
            if (!arf_is_finite(acc))
                status = 1;
            arf_get_mpfr(y[c], acc, MPFR_RNDN);
        }
        if (status)
            break;
        if (hit)
            mpfr_set_d(t, ts[i], MPFR_RNDN);
        else
            mpfr_add(t, t, h, MPFR_RNDN);
        stats->steps++;
        _vfy_integrals_sysm(I1, &S, (const mpfr_t *) y, wp);
        update_drift(stats, I0, I1, rem);
    }

    if (status)
        for ( ; i < n; i++)
            for (c = 0; c < 6; c++)
                mpfr_set_nan(ys[6 * i + c]);

    for (c = 0; c < 6; c++)
        mpfr_clear(y[c]);
    for (c = 0; c < 3; c++)
    {
        mpfr_clear(I0[c]);
        mpfr_clear(I1[c]);
    }
    mpfr_clear(t);
    mpfr_clear(h);
    mpfr_clear(rem);
    arf_clear(hf);
    arf_clear(acc);
    flint_free(lnrm);
    eng_clear(&E, &pl);
    _vfy_plan_clear(&pl);
    _vfy_sysm_clear(&S);
    return status;
}
