/*
    classify_orbit.c: motions on an orbit gamma3 = g(gamma1) (or gamma3^2 =
    g(gamma1)) of the sphere, g a polynomial or a quotient of two, from
    the integrals alone, and their check by integrating (1).  The circle
    (verify/circle_motion.c) is the case of a constant g; this file is
    its generalisation and does not use (5).
*/
#include <math.h>
#include <stdlib.h>
#include "classify.h"

/* p(x) and p'(x) for p = c[0] + c[1] x + ... + c[deg] x^deg. */
static void poly_eval(double * p, double * pp, const double * c, slong deg,
                      double x)
{
    slong k;
    *p = 0.0;
    *pp = 0.0;
    for (k = deg; k >= 0; k--)
    {
        *pp = *pp * x + *p;
        *p = *p * x + c[k];
    }
}

/* g(x) and g'(x) for the curve g (NaN where its denominator vanishes). */
static void g_eval(double * g, double * gp, const orb_curve_struct * c,
                   double x)
{
    double m, mp;
    poly_eval(g, gp, c->num, c->dn, x);
    if (c->den == NULL)
        return;
    poly_eval(&m, &mp, c->den, c->dd, x);
    if (m == 0.0)
    {
        *g = *gp = NAN;
        return;
    }
    *gp = (*gp * m - *g * mp) / (m * m);
    *g /= m;
}

void orb_curve_poly(orb_curve_struct * c, const double * gc, slong deg)
{
    c->num = gc;
    c->dn = deg;
    c->den = NULL;
    c->dd = 0;
}

double orb_orbit_g(const orb_curve_struct * c, double x)
{
    double g, gp;
    g_eval(&g, &gp, c, x);
    return g;
}

/* energy - h at the state with gamma1dot = v: omega = psidot gamma +
   v N1 with N1 = T x gamma (T the tangent per unit gamma1dot), psidot
   from the cyclic constant (b = f - l.gamma). */
static double energy_at(double w[3], const vfy_system_t sys,
                        const double g[3], const double N1[3], double b,
                        double D, double v, double h)
{
    double in[3], y[6], gIN = 0.0, psid;
    int i;
    for (i = 0; i < 3; i++)
        gIN += g[i] * fmpq_get_d(sys->I + i) * N1[i];
    psid = (b - v * gIN) / D;
    for (i = 0; i < 3; i++)
    {
        w[i] = psid * g[i] + v * N1[i];
        y[i] = g[i];
        y[3 + i] = w[i];
    }
    vfy_integrals_d(in, sys, y);
    return in[0] - h;
}

/* The state at gamma1 = g1, gamma3 = g3 with dgamma3/dgamma1 = gp (see
   orb_orbit_state). */
static int state_at(double y[6], const vfy_system_t sys, double g1,
                    double g3, double gp, int s2, int sv, double f,
                    double h)
{
    double g[3], T[3], N1[3], w[3], r2, D = 0.0, lg = 0.0;
    double e0, ep, em, a, v2, v;
    int i, j;

    r2 = 1.0 - g1 * g1 - g3 * g3;
    if (!(r2 > 0.0))
        return 1;
    g[0] = g1;
    g[1] = (s2 < 0 ? -1.0 : 1.0) * sqrt(r2);
    g[2] = g3;
    /* d gamma/dt = gamma1dot T on the orbit (gamma.T = 0) */
    T[0] = 1.0;
    T[1] = -(g1 + g3 * gp) / g[1];
    T[2] = gp;
    /* gamma x (T x gamma) = T on the unit sphere: the Poisson equations
       d gamma/dt = gamma x omega hold with omega = psidot gamma + v N1 */
    for (i = 0; i < 3; i++)
    {
        int p = (i + 1) % 3, q = (i + 2) % 3;
        N1[i] = T[p] * g[q] - T[q] * g[p];
    }
    for (i = 0; i < 3; i++)
    {
        double li = fmpq_get_d(sys->k + i);
        for (j = 0; j < 3; j++)
            li += fmpq_get_d(&sys->L[i][j]) * g[j];
        lg += li * g[i];
        D += fmpq_get_d(sys->I + i) * g[i] * g[i];
    }
    /* the energy at fixed cyclic constant is even in v: a v^2 + e0 */
    e0 = energy_at(w, sys, g, N1, f - lg, D, 0.0, h);
    ep = energy_at(w, sys, g, N1, f - lg, D, 1.0, h);
    em = energy_at(w, sys, g, N1, f - lg, D, -1.0, h);
    a = 0.5 * (ep + em) - e0;
    if (!(a > 0.0) || fabs(ep - em) > 1e-9 * (fabs(ep) + fabs(em) + 1.0))
        return 1;
    v2 = -e0 / a;
    if (!(v2 > 0.0))
        return 1;
    v = (sv < 0 ? -1.0 : 1.0) * sqrt(v2);
    energy_at(w, sys, g, N1, f - lg, D, v, h);
    for (i = 0; i < 3; i++)
    {
        y[i] = g[i];
        y[3 + i] = w[i];
    }
    return 0;
}

int orb_orbit_state(double y[6], const vfy_system_t sys,
                    const orb_curve_struct * gc, double g1, int s2, int sv,
                    double f, double h)
{
    double g3, gp;
    g_eval(&g3, &gp, gc, g1);
    return state_at(y, sys, g1, g3, gp, s2, sv, f, h);
}

int orb_orbit_state_sq(double y[6], const vfy_system_t sys,
                       const orb_curve_struct * gc, double g1, int s2,
                       int s3, int sv, double f, double h)
{
    double P, Pp, g3;
    g_eval(&P, &Pp, gc, g1);
    if (!(P > 0.0))
        return 1;
    g3 = (s3 < 0 ? -1.0 : 1.0) * sqrt(P);
    return state_at(y, sys, g1, g3, Pp / (2.0 * g3), s2, sv, f, h);
}

/* The distance of y from the orbit: |gamma3 - g(gamma1)|, or |gamma3^2 -
   g(gamma1)| when sq; infinite where g is not defined. */
static double off_orbit(const double * y, const orb_curve_struct * gc,
                        int sq)
{
    double g = orb_orbit_g(gc, y[0]), e = fabs((sq ? y[2] * y[2] : y[2]) - g);
    return isnan(e) ? HUGE_VAL : e;
}

/* orb_orbit_drift (sq = 0, s3 ignored) and one sign s3 of gamma3 for
   orb_orbit_drift_sq. */
static int drift_run(double * drift, double * g1, const vfy_system_t sys,
                     const orb_curve_struct * gc, double f, double h,
                     double tmax, int sq, int s3, int sv)
{
    enum { NSCAN = 399, NT = 400 };
    double best = 0.0, bestg = 0.0, y0[6], * ts, * ys;
    vfy_stats_t stats;
    int i, found = 0, arc = 0, bad;

    for (i = 1; i <= NSCAN; i++)
    {
        double g = 2.0 * i / (NSCAN + 1) - 1.0, y[6], v, g3;
        g3 = orb_orbit_g(gc, g);
        if (sq ? (g3 > 0.0 && 1.0 - g * g - g3 > 0.0)
               : 1.0 - g * g - g3 * g3 > 0.0)
            arc = 1;
        if (sq ? orb_orbit_state_sq(y, sys, gc, g, 1, s3, sv, f, h)
               : orb_orbit_state(y, sys, gc, g, 1, sv, f, h))
            continue;
        v = fabs(y[1] * y[5] - y[2] * y[4]);    /* |gamma1dot| */
        if (!found || v > best)
        {
            best = v;
            bestg = g;
            found = 1;
        }
    }
    if (!found)
        return arc ? 1 : 3;
    *g1 = bestg;
    if (sq)
        orb_orbit_state_sq(y0, sys, gc, bestg, 1, s3, sv, f, h);
    else
        orb_orbit_state(y0, sys, gc, bestg, 1, sv, f, h);
    ts = malloc(sizeof(double) * NT);
    ys = malloc(sizeof(double) * 6 * NT);
    for (i = 0; i < NT; i++)
        ts[i] = tmax * (i + 1) / NT;
    bad = vfy_ode_d(ys, sys, y0, ts, NT, 1e-14, stats);
    *drift = 0.0;
    for (i = 0; i < NT && !bad; i++)
        *drift = fmax(*drift, off_orbit(ys + 6 * i, gc, sq));
    free(ts);
    free(ys);
    return bad ? 2 : 0;
}

int orb_orbit_drift(double * drift, double * g1, const vfy_system_t sys,
                    const orb_curve_struct * gc, double f, double h,
                    double tmax)
{
    return drift_run(drift, g1, sys, gc, f, h, tmax, 0, 1, 1);
}

int orb_orbit_drift_sq(double * drift, double * g1, const vfy_system_t sys,
                       const orb_curve_struct * gc, double f, double h,
                       double tmax)
{
    double dr[2], gs[2];
    int st[2], k;
    for (k = 0; k < 2; k++)
        st[k] = drift_run(dr + k, gs + k, sys, gc, f, h, tmax, 1,
                          k == 0 ? 1 : -1, 1);
    if (st[0] == 2 || st[1] == 2)
        return 2;
    if (st[0] != 0 && st[1] != 0)
        return st[0] == 1 || st[1] == 1 ? 1 : 3;
    *drift = 0.0;
    for (k = 1; k >= 0; k--)
        if (st[k] == 0)
        {
            *drift = fmax(*drift, dr[k]);
            *g1 = gs[k];
        }
    return 0;
}

int orb_orbit_drift_oneway(double * drift, double * g1, int * sv,
                           const vfy_system_t sys,
                           const orb_curve_struct * gc, int sq, double f,
                           double h, double tmax)
{
    double dr, gs;
    int k, st, any = 0, failed = 0, arc = 0;
    for (k = 0; k < (sq ? 4 : 2); k++)
    {
        int s3 = (k & 2) ? -1 : 1, v = (k & 1) ? -1 : 1;
        st = drift_run(&dr, &gs, sys, gc, f, h, tmax, sq, s3, v);
        failed |= (st == 2);
        arc |= (st == 1);
        if (st == 0 && (!any || dr < *drift))
        {
            *drift = dr;
            *g1 = gs;
            *sv = v;
            any = 1;
        }
    }
    if (any)
        return 0;
    return failed ? 2 : arc ? 1 : 3;
}
