/*
    timesol_eval.c: the state (gamma, omega) of the closed form at a time,
    as Taylor series in t with ball coefficients, and its printed form
    (on gamma3 = c + c1 gamma1 and on gamma3^2 = P, timesol.h).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <arb_poly.h>
#include "timesol.h"
#include "jacobi.h"

typedef struct
{
    slong n, prec;
    arb_ptr tmp;
}
ser_struct;

/* r = a b (series of length n; r may alias a or b) */
static void smul(arb_ptr r, arb_srcptr a, arb_srcptr b, ser_struct * S)
{
    _arb_poly_mullow(S->tmp, a, S->n, b, S->n, S->n, S->prec);
    _arb_vec_set(r, S->tmp, S->n);
}

/* r = a / b */
static void sdiv(arb_ptr r, arb_srcptr a, arb_srcptr b, ser_struct * S)
{
    _arb_poly_div_series(S->tmp, a, S->n, b, S->n, S->n, S->prec);
    _arb_vec_set(r, S->tmp, S->n);
}

/* r = x q */
static void smul_q(arb_ptr r, arb_srcptr x, const fmpq * q, ser_struct * S)
{
    slong i;
    for (i = 0; i < S->n; i++)
    {
        arb_mul_fmpz(r + i, x + i, fmpq_numref(q), S->prec);
        arb_div_fmpz(r + i, r + i, fmpq_denref(q), S->prec);
    }
}

/* r = kap sn^e[0] cn^e[1] dn^e[2] / den */
static void mono(arb_ptr r, const arb_t kap, const int e[3],
                 arb_srcptr const f[3], arb_srcptr den, ser_struct * S)
{
    int i, k;
    _arb_vec_zero(r, S->n);
    arb_set(r, kap);
    for (i = 0; i < 3; i++)
        for (k = 0; k < e[i]; k++)
            smul(r, r, f[i], S);
    sdiv(r, r, den, S);
}

void orb_timesol_state_jet(arb_ptr y, const orb_timesol_t ts, const arb_t t,
                           slong len, slong prec)
{
    arb_ptr v = _arb_vec_init(12 * len), sn = v, cn = v + len,
            dn = v + 2 * len, Z = v + 3 * len, den = v + 4 * len,
            w3 = v + 5 * len, D = v + 6 * len, lg = v + 7 * len,
            li = v + 8 * len, psid = v + 9 * len, tt = v + 10 * len,
            w4 = v + 11 * len;
    arb_srcptr f[3];
    arb_ptr g[3];
    ser_struct S;
    arb_t u, wk;
    slong k;
    int i, j;

    S.n = len;
    S.prec = prec;
    S.tmp = _arb_vec_init(len);
    arb_init(u);
    arb_init(wk);
    for (i = 0; i < 3; i++)
        g[i] = y + i * len;
    /* Jacobi functions as series in t: coefficient k scales by w^k */
    arb_mul(u, ts->w, t, prec);
    orb_jacobi_jet(sn, cn, dn, u, ts->m, len, prec);
    arb_one(wk);
    for (k = 1; k < len; k++)
    {
        arb_mul(wk, wk, ts->w, prec);
        arb_mul(sn + k, sn + k, wk, prec);
        arb_mul(cn + k, cn + k, wk, prec);
        arb_mul(dn + k, dn + k, wk, prec);
    }
    f[0] = sn;
    f[1] = cn;
    f[2] = dn;
    if (ts->kind == ORB_TS_SN2)
        smul(Z, sn, sn, &S);
    else
        _arb_vec_set(Z, cn, len);
    /* gamma1 = (a0 + a1 Z)/(b0 + b1 Z) */
    _arb_vec_scalar_mul(den, Z, len, ts->b1, prec);
    arb_add(den, den, ts->b0, prec);
    _arb_vec_scalar_mul(g[0], Z, len, ts->a1, prec);
    arb_add(g[0], g[0], ts->a0, prec);
    sdiv(g[0], g[0], den, &S);
    mono(g[1], ts->kap, ts->e2, f, den, &S);
    mono(w3, ts->rho, ts->e3, f, den, &S);
    if (ts->square)
    {
        /* gamma3 = kap3 J4/den, W = rho4 J5/den */
        mono(g[2], ts->kap3, ts->e4, f, den, &S);
        mono(w4, ts->rho4, ts->e5, f, den, &S);
    }
    else
    {
        /* gamma3 = c + c1 gamma1 */
        smul_q(g[2], g[0], ts->c1, &S);
        arb_set_fmpq(u, ts->c, prec);
        arb_add(g[2], g[2], u, prec);
    }
    /* D = A g1^2 + B g2^2 + C c^2 */
    _arb_vec_zero(D, len);
    for (i = 0; i < 3; i++)
    {
        smul(tt, g[i], g[i], &S);
        smul_q(tt, tt, ts->sys->I + i, &S);
        _arb_vec_add(D, D, tt, len, prec);
    }
    /* lg = (k + L gamma).gamma */
    _arb_vec_zero(lg, len);
    for (i = 0; i < 3; i++)
    {
        _arb_vec_zero(li, len);
        arb_set_fmpq(li, ts->sys->k + i, prec);
        for (j = 0; j < 3; j++)
        {
            smul_q(tt, g[j], ts->sys->L[i] + j, &S);
            _arb_vec_add(li, li, tt, len, prec);
        }
        smul(tt, li, g[i], &S);
        _arb_vec_add(lg, lg, tt, len, prec);
    }
    if (ts->square)
    {
        /* psidot = (f - lg - C gamma3 w3 + A (p1/2) gamma1 W)/D */
        smul_q(tt, g[0], ts->p1, &S);
        smul_q(tt, tt, ts->sys->I + 0, &S);
        smul(tt, tt, w4, &S);
        _arb_vec_scalar_mul_2exp_si(tt, tt, len, -1);
        smul_q(li, g[2], ts->sys->I + 2, &S);
        smul(li, li, w3, &S);
        _arb_vec_sub(tt, li, tt, len, prec);
    }
    else
    {
        /* psidot = (f - lg - (C gamma3 - A c1 gamma1) w3)/D */
        smul_q(tt, g[0], ts->c1, &S);
        smul_q(tt, tt, ts->sys->I + 0, &S);
        smul_q(li, g[2], ts->sys->I + 2, &S);
        _arb_vec_sub(tt, li, tt, len, prec);
        smul(tt, tt, w3, &S);
    }
    _arb_vec_add(psid, lg, tt, len, prec);
    _arb_vec_neg(psid, psid, len);
    arb_set_fmpq(u, ts->f, prec);
    arb_add(psid, psid, u, prec);
    sdiv(psid, psid, D, &S);
    /* omega = psidot gamma + (-c1, 0, 1) w3; on gamma3^2 = P, + (-(p1/2)
       W, 0, w3) */
    for (i = 0; i < 3; i++)
        smul(y + (3 + i) * len, psid, g[i], &S);
    _arb_vec_add(y + 5 * len, y + 5 * len, w3, len, prec);
    if (ts->square)
    {
        smul_q(tt, w4, ts->p1, &S);
        _arb_vec_scalar_mul_2exp_si(tt, tt, len, -1);
    }
    else
        smul_q(tt, w3, ts->c1, &S);
    _arb_vec_sub(y + 3 * len, y + 3 * len, tt, len, prec);
    _arb_vec_clear(v, 12 * len);
    _arb_vec_clear(S.tmp, len);
    arb_clear(u);
    arb_clear(wk);
}

void orb_timesol_state(arb_ptr y, const orb_timesol_t ts, const arb_t t,
                       slong prec)
{
    orb_timesol_state_jet(y, ts, t, 1, prec);
}

static void pr(FILE * fp, const char * name, const arb_t x, slong digits)
{
    char * s = arb_get_str(x, digits, 0);
    fprintf(fp, "  %-6s = %s\n", name, s);
    flint_free(s);
}

static void pr_mono(FILE * fp, const char * k, const int e[3])
{
    static const char * const nm[3] = { "sn", "cn", "dn" };
    int i, any = 0;
    fprintf(fp, "%s", k);
    for (i = 0; i < 3; i++)
        if (e[i])
        {
            fprintf(fp, " %s", nm[i]);
            any = 1;
        }
    if (!any)
        fprintf(fp, " 1");
}

void orb_timesol_fprint(FILE * fp, const orb_timesol_t ts, slong digits)
{
    const char * Z = ts->kind == ORB_TS_SN2 ? "sn(u|m)^2" : "cn(u|m)";
    fprintf(fp, "closed form on gamma3%s = %s (u = w t, sn, cn, dn of"
            " (u|m)):\n  gamma1 = (a0 + a1 Z)/(b0 + b1 Z), Z = %s\n"
            "  gamma2 = ", ts->square ? "^2" : "", ts->square ? "p0 + p1"
            " gamma1" : ts->curve ? "c + c1 gamma1" : "c", Z);
    pr_mono(fp, "kap", ts->e2);
    fprintf(fp, " / (b0 + b1 Z)\n  gamma1dot/gamma2 = ");
    pr_mono(fp, "rho", ts->e3);
    fprintf(fp, " / (b0 + b1 Z)\n");
    if (ts->square)
    {
        fprintf(fp, "  gamma3 = ");
        pr_mono(fp, "kap3", ts->e4);
        fprintf(fp, " / (b0 + b1 Z), W = gamma1dot/(gamma2 gamma3) = ");
        pr_mono(fp, "rho4", ts->e5);
        fprintf(fp, " / (b0 + b1 Z)\n");
    }
    fprintf(fp, "  %s\n"
            "  t = 0 at gamma1 = g_lo, gamma1 increasing, gamma2 %s 0 just"
            " after; gamma2 %s; the state has period %s\n", ts->s2 > 0
            ? ">" : "<", ts->square
            ? "omega = psidot gamma + (-(p1/2) W, 0, gamma1dot/gamma2),"
              " psidot = (f - l.gamma - C gamma3 gamma1dot/gamma2 + A (p1/2)"
              " gamma1 W)/D" : ts->curve
            ? "omega = psidot gamma + (-c1, 0, 1) gamma1dot/gamma2, psidot"
              " = (f - l.gamma - (C gamma3 - A c1 gamma1) gamma1dot/gamma2)"
              "/D" : "omega = psidot gamma + (0, 0, gamma1dot/gamma2), psidot"
              " = (f - l.gamma - C c gamma1dot/gamma2)/D",
            ts->cross_lo || ts->cross_hi ? "changes sign through 0"
                                         : "keeps its sign",
            ts->state_period == 2 ? "2T" : "T");
    pr(fp, "m", ts->m, digits);
    pr(fp, "K(m)", ts->K, digits);
    pr(fp, "T", ts->T, digits);
    pr(fp, "w", ts->w, digits);
    pr(fp, "a0", ts->a0, digits);
    pr(fp, "a1", ts->a1, digits);
    pr(fp, "b0", ts->b0, digits);
    pr(fp, "b1", ts->b1, digits);
    pr(fp, "kap", ts->kap, digits);
    pr(fp, "rho", ts->rho, digits);
    pr(fp, "g_lo", ts->g_lo, digits);
    pr(fp, "g_hi", ts->g_hi, digits);
    if (ts->square)
    {
        char * s = fmpq_get_str(NULL, 10, ts->p0);
        char * s1 = fmpq_get_str(NULL, 10, ts->p1);
        pr(fp, "kap3", ts->kap3, digits);
        pr(fp, "rho4", ts->rho4, digits);
        fprintf(fp, "  p0     = %s\n  p1     = %s\n", s, s1);
        flint_free(s);
        flint_free(s1);
    }
    else if (ts->curve)
    {
        char * s = fmpq_get_str(NULL, 10, ts->c);
        char * s1 = fmpq_get_str(NULL, 10, ts->c1);
        fprintf(fp, "  c      = %s\n  c1     = %s\n", s, s1);
        flint_free(s);
        flint_free(s1);
    }
    {
        static const char * const nm[6] = { "gamma1", "gamma2", "gamma3",
                                             "p", "q", "r" };
        arb_ptr y = _arb_vec_init(6);
        arb_t t;
        int i;
        arb_init(t);
        orb_timesol_state(y, ts, t, ts->prec);
        fprintf(fp, "initial state (t = 0):\n");
        for (i = 0; i < 6; i++)
            pr(fp, nm[i], y + i, digits);
        arb_clear(t);
        _arb_vec_clear(y, 6);
    }
}
