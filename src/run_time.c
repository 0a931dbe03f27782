/*
    run_time.c: the last step of the main job.  A default point of the
    A = B branch of gamma3 = c (the paper's case at A = B = 1, C = 17/10,
    c = 1/3) is certified (out/certificate.json); its closed-form time
    solution is emitted as standalone C (out/solution.c), compiled, run,
    and checked against the integrator of (1) started from the same state
    and against the Arb reference of the closed form.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "branch_find.h"
#include "emit.h"
#include "run.h"

#define RUN_FIX    "A=1,B=1,C=17/10"
#define RUN_ANSATZ "gamma3 = 1/3"
#define RUN_BRANCH "4bcc03c18ef06ea0"
#define RUN_SET    "K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,J23=0," \
                   "J33=1/3,f=1/2,h=2"
#define RUN_N      400

/* Certifies the default point at 30 digits into path; returns 0 if every
   statement is proven and the file was written. */
static int certify_default(const char * path)
{
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b;
    orb_cert_t c;
    fmpq * vals;
    int * given, k, bad;

    if (orb_branch_find(m, d, res, &b, NULL, RUN_FIX, RUN_ANSATZ, RUN_BRANCH,
                        "orbital: run"))
        return 1;
    vals = _fmpq_vec_init(d->sys->nvars + 1);
    given = calloc(d->sys->nvars + 1, sizeof(int));
    orb_cert_init(c);
    c->in.branch = RUN_BRANCH;
    c->in.fix = RUN_FIX;
    c->in.ansatz = RUN_ANSATZ;
    c->in.set = RUN_SET;
    c->in.digits = 30;
    bad = orb_branch_values(vals, given, RUN_SET, d->sys, b, "orbital: run")
          || orb_cert_point(c, b, d, vals, "orbital: run");
    if (!bad)
    {
        orb_certify(c, m, d, b);
        for (k = 0; k < ORB_CERT_NSTMT; k++)
            bad |= c->st[k].status != ORB_CERT_PROVEN;
        printf("5. A certified point of the A = B branch %s (A = B = 1,"
               " C = 17/10, c = 1/3,\n   %s):\n   all six statements %s at"
               " 30 digits (%s; orbital recheck re-checks it).\n",
               RUN_BRANCH, RUN_SET, bad ? "NOT proven" : "proven", path);
        if (!bad)
            bad = orb_cert_write(c, path);
    }
    orb_cert_clear(c);
    _fmpq_vec_clear(vals, d->sys->nvars + 1);
    free(given);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    return bad;
}

/* Reads RUN_N + 1 lines "t y0 .. y5" from the emitted program; returns the
   number read. */
static long read_states(double * ts, double * ys, FILE * in)
{
    long n = 0;
    while (n <= RUN_N && fscanf(in, "%lf %lf %lf %lf %lf %lf %lf", ts + n,
                                ys + 6 * n, ys + 6 * n + 1, ys + 6 * n + 2,
                                ys + 6 * n + 3, ys + 6 * n + 4,
                                ys + 6 * n + 5) == 7)
        n++;
    return n;
}

int orb_run_time_solution(void)
{
    const char * cert = "out/certificate.json", * src = "out/solution.c";
    orb_timesol_t ts;
    orb_emit_info_t info;
    double * tt, * ys, * yo, y0[6], T, worst_ode = 0, worst_ulp = 0;
    double big[6] = { 0, 0, 0, 0, 0, 0 };
    char cmd[512];
    vfy_stats_t stats;
    arb_ptr yr;
    arb_t t;
    FILE * in;
    long n, i;
    int j, bad = 0;

    if (certify_default(cert))
        return 1;
    orb_timesol_init(ts);
    orb_emit_info_init(info);
    if (orb_emit_load(ts, info, cert, ORB_EMIT_DOUBLE)
        || orb_emit_write(src, ORB_EMIT_DOUBLE, ts, info))
    {
        orb_timesol_clear(ts);
        orb_emit_info_clear(info);
        return 1;
    }
    printf("   Its closed form (doc/time-solution.md):\n");
    orb_timesol_fprint(stdout, ts, 12);
    T = arf_get_d(arb_midref(ts->T), ARF_RND_NEAR);
    snprintf(cmd, sizeof(cmd), "cc -std=c99 -O2 -Wall -Wextra -Werror"
             " -pedantic -DSOLUTION_MAIN %s -o out/solution -lm", src);
    if (system(cmd) != 0)
    {
        fprintf(stderr, "orbital: run: compiling %s failed\n", src);
        orb_timesol_clear(ts);
        orb_emit_info_clear(info);
        return 1;
    }
    snprintf(cmd, sizeof(cmd), "out/solution 0 %.17g %d", 10 * T, RUN_N);
    tt = malloc(sizeof(double) * (RUN_N + 1));
    ys = malloc(sizeof(double) * 6 * (RUN_N + 1));
    yo = malloc(sizeof(double) * 6 * (RUN_N + 1));
    in = popen(cmd, "r");
    n = in ? read_states(tt, ys, in) : 0;
    if (in == NULL || pclose(in) != 0 || n != RUN_N + 1)
        bad = 1;
    /* the integrator of (1) from the emitted state at t = 0 */
    for (j = 0; j < 6 && !bad; j++)
        y0[j] = ys[j];
    bad = bad || vfy_ode_d(yo, ts->sys, y0, tt, n, 1e-15, stats);
    yr = _arb_vec_init(6);
    arb_init(t);
    for (i = 0; i < n && !bad; i++)
    {
        arb_set_d(t, tt[i]);
        orb_timesol_state(yr, ts, t, 128);
        for (j = 0; j < 6; j++)
        {
            double r = arf_get_d(arb_midref(yr + j), ARF_RND_NEAR);
            big[j] = fmax(big[j], fabs(r));
            worst_ode = fmax(worst_ode, fabs(yo[6 * i + j] - ys[6 * i + j]));
        }
    }
    for (i = 0; i < n && !bad; i++)
    {
        arb_set_d(t, tt[i]);
        orb_timesol_state(yr, ts, t, 128);
        for (j = 0; j < 6; j++)
        {
            double r = arf_get_d(arb_midref(yr + j), ARF_RND_NEAR);
            double ulp = big[j] > 0 ? ldexp(1.0, ilogb(big[j]) - 52) : 1;
            worst_ulp = fmax(worst_ulp, fabs(ys[6 * i + j] - r) / ulp);
        }
    }
    if (bad)
        fprintf(stderr, "orbital: run: running out/solution or the"
                " integrator failed\n");
    else
        printf("   Emitted as standalone C (%s), compiled with cc -std=c99"
               " -pedantic and run at\n   %ld times over 10 periods (T ="
               " %.6f): within %.1f ulps of the Arb reference,\n   and"
               " %.1e from the integrator of (1) started from its state"
               " at t = 0.\n\n", src, n, T, worst_ulp, worst_ode);
    bad = bad || worst_ulp > 8 || worst_ode > 1e-9;
    arb_clear(t);
    _arb_vec_clear(yr, 6);
    free(tt);
    free(ys);
    free(yo);
    orb_timesol_clear(ts);
    orb_emit_info_clear(info);
    return bad;
}
