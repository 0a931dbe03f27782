/*
    testorbit.h: a motion of (1) on an orbit curve, for the tests of the
    ansaetze (t-ansatz, t-ansatz-bs, t-ansatz-rational) and of the
    certificates on them (t-certify-curve, t-certify-curve-period).
*/
#ifndef TESTORBIT_H
#define TESTORBIT_H

#include <math.h>
#include <stdlib.h>
#include "classify.h"

/* Integrates (1) over [0, 20] from the state on the orbit c at gamma1 =
   g1 (gamma3 = g(gamma1), or gamma3^2 = g(gamma1) with gamma3 of sign s3
   when sq), gamma1dot of sign sv, constants f and h; returns max |gamma3
   - g(gamma1)| (|gamma3^2 - g(gamma1)| when sq), or -1 if there is no
   state or the integration failed. */
static inline double test_orbit_drift(const vfy_system_t sys,
                                      const orb_curve_struct * c, double g1,
                                      int sq, int s3, int sv, double f,
                                      double h)
{
    enum { NT = 200 };
    double y0[6], ts[NT], * ys = malloc(sizeof(double) * 6 * NT), dr = 0;
    vfy_stats_t stats;
    int i, bad = sq ? orb_orbit_state_sq(y0, sys, c, g1, 1, s3, sv, f, h)
                    : orb_orbit_state(y0, sys, c, g1, 1, sv, f, h);
    if (bad)
    {
        free(ys);
        return -1.0;
    }
    for (i = 0; i < NT; i++)
        ts[i] = 20.0 * (i + 1) / NT;
    if (vfy_ode_d(ys, sys, y0, ts, NT, 1e-15, stats))
        dr = -1.0;
    for (i = 0; i < NT && dr >= 0; i++)
    {
        double z = ys[6 * i + 2];
        dr = fmax(dr, fabs((sq ? z * z : z) - orb_orbit_g(c, ys[6 * i])));
    }
    free(ys);
    return dr;
}

/* The time (1) takes from the state on the orbit c at gamma1 = q (gamma2
   of sign s2, gamma1dot of sign sv, constants f and h; gamma3 = s3
   sqrt(g) when sq, the orbit gamma3^2 = g) for gamma1 to come back to q
   moving the same way (with keep2 also with gamma2 of the sign s2):
   sampled on 4000 steps over [0, 1.5 T] (T an estimate of the period),
   then three Newton steps on gamma1(t) = q.  Returns -1 if there is no
   state, the integration fails or gamma1 does not come back. */
static inline double test_orbit_return_time_signs(const vfy_system_t sys,
                                                  const orb_curve_struct * c,
                                                  double q, int sq, int s2,
                                                  int s3, int sv, int keep2,
                                                  double f, double h,
                                                  double T)
{
    enum { NS = 4000 };
    double y0[6], y[6], dy[6], t = -1.0, prev, g, * ts, * ys;
    vfy_stats_t stats;
    int i, it;
    if (sq ? orb_orbit_state_sq(y0, sys, c, q, s2, s3, sv, f, h)
           : orb_orbit_state(y0, sys, c, q, s2, sv, f, h))
        return -1.0;
    ts = malloc(sizeof(double) * NS);
    ys = malloc(sizeof(double) * 6 * NS);
    for (i = 0; i < NS; i++)
        ts[i] = 1.5 * T * (i + 1) / NS;
    if (vfy_ode_d(ys, sys, y0, ts, NS, 1e-15, stats) == 0)
    {
        prev = ys[0];
        for (i = 1; i < NS && t < 0; i++)
        {
            g = ys[6 * i];
            if ((sv > 0 ? prev < q && g >= q : prev > q && g <= q)
                && (!keep2 || ys[6 * i + 1] * s2 > 0))
                t = ts[i - 1] + (ts[i] - ts[i - 1]) * (q - prev) / (g - prev);
            prev = g;
        }
    }
    for (it = 0; it < 3 && t > 0; it++)
    {
        if (vfy_ode_d(y, sys, y0, &t, 1, 1e-15, stats))
            t = -1.0;
        else
        {
            vfy_rhs_d(dy, sys, y);
            t -= (y[0] - q) / dy[0];
        }
    }
    free(ts);
    free(ys);
    return t;
}

/* test_orbit_return_time_signs with gamma2, gamma3 and gamma1dot > 0. */
static inline double test_orbit_return_time(const vfy_system_t sys,
                                            const orb_curve_struct * c,
                                            double q, int sq, double f,
                                            double h, double T)
{
    return test_orbit_return_time_signs(sys, c, q, sq, 1, 1, 1, 0, f, h,
                                        T);
}

#endif
