/* circle_motion.c: motions on the circle gamma3 = c, integrated. */
#include <math.h>
#include <stdlib.h>
#include "verify.h"

/* energy - h at the state with gamma1dot = v (other data fixed) */
static double energy_at(const vfy_system_t sys, const double g[3],
                        double b, double D, double c, double v, double h,
                        double w[3])
{
    double in[3], y[6], psid;
    int i;
    psid = (b - fmpq_get_d(sys->I + 2) * c * v / g[1]) / D;
    for (i = 0; i < 3; i++)
        w[i] = psid * g[i];
    w[2] += v / g[1];
    for (i = 0; i < 3; i++)
    {
        y[i] = g[i];
        y[3 + i] = w[i];
    }
    vfy_integrals_d(in, sys, y);
    return in[0] - h;
}

int vfy_circle_state(double y[6], const vfy_system_t sys, double c,
                     double g1, int s2, int sv, double f, double h)
{
    double g[3], r2 = 1.0 - g1 * g1 - c * c, D = 0.0, lg = 0.0, w[3];
    double e0, ep, em, a, v2, v;
    int i, j;

    if (r2 <= 0.0)
        return 1;
    g[0] = g1;
    g[1] = (s2 < 0 ? -1.0 : 1.0) * sqrt(r2);
    g[2] = c;
    for (i = 0; i < 3; i++)
    {
        double li = fmpq_get_d(sys->k + i);
        for (j = 0; j < 3; j++)
            li += fmpq_get_d(&sys->L[i][j]) * g[j];
        lg += li * g[i];
        D += fmpq_get_d(sys->I + i) * g[i] * g[i];
    }
    /* psidot D = f - l.gamma - C c v / gamma2 makes the cyclic constant
       f for every v; the energy is then a v^2 + e0 */
    e0 = energy_at(sys, g, f - lg, D, c, 0.0, h, w);
    ep = energy_at(sys, g, f - lg, D, c, 1.0, h, w);
    em = energy_at(sys, g, f - lg, D, c, -1.0, h, w);
    a = 0.5 * (ep + em) - e0;
    if (!(a > 0.0) || fabs(ep - em) > 1e-9 * (fabs(ep) + fabs(em) + 1.0))
        return 1;
    v2 = -e0 / a;
    if (!(v2 > 0.0))
        return 1;
    v = (sv < 0 ? -1.0 : 1.0) * sqrt(v2);
    energy_at(sys, g, f - lg, D, c, v, h, w);
    for (i = 0; i < 3; i++)
    {
        y[i] = g[i];
        y[3 + i] = w[i];
    }
    return 0;
}

int vfy_circle_drift(double * drift, double * g1, const vfy_system_t sys,
                     double c, double f, double h, double tmax)
{
    enum { NSCAN = 199, NT = 400 };
    double best = 0.0, bestg = 0.0, y0[6], * ts, * ys, rad;
    vfy_stats_t stats;
    int i, found = 0, bad;

    rad = sqrt(1.0 - c * c);
    for (i = 1; i <= NSCAN; i++)
    {
        double g = rad * (2.0 * i / (NSCAN + 1) - 1.0), y[6], v;
        if (vfy_circle_state(y, sys, c, g, 1, 1, f, h))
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
        return 1;
    *g1 = bestg;
    vfy_circle_state(y0, sys, c, bestg, 1, 1, f, h);
    ts = malloc(sizeof(double) * NT);
    ys = malloc(sizeof(double) * 6 * NT);
    for (i = 0; i < NT; i++)
        ts[i] = tmax * (i + 1) / NT;
    bad = vfy_ode_d(ys, sys, y0, ts, NT, 1e-14, stats);
    *drift = 0.0;
    for (i = 0; i < NT && !bad; i++)
        *drift = fmax(*drift, fabs(ys[6 * i + 2] - c));
    free(ts);
    free(ys);
    return bad ? 2 : 0;
}
