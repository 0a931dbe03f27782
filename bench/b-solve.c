/*
    b-solve.c: end to end, model to branches: building (5), deriving the
    coefficient system of gamma3 = c (orb_derive_circle) and solving it
    (orb_solve), for
      (a) all 24 parameters symbolic (one run),
      (b) A = 1, B = 1, C = 17/10, c = 1/3 (median of 5 runs),
      (c) A = 1, B = 5/4, C = 17/10, c = 1/3 (median of 5 runs).
    Prints "name value unit" lines; bench/run.sh compares them with the
    peers (bench/peer_sympy.py, bench/peer_singular.sh).
*/
#include <stdio.h>
#include <time.h>
#include "derive.h"
#include "solve.h"

#define MAXREPS 9

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static double median(double * t, int n)
{
    int i, j;
    for (i = 0; i < n; i++)
        for (j = i + 1; j < n; j++)
            if (t[j] < t[i])
            {
                double x = t[i];
                t[i] = t[j];
                t[j] = x;
            }
    return t[n / 2];
}

/* Runs derive + solve reps times for the model with the values set (NULL:
   all symbolic) and prints the medians under the name tag. */
static void row(const char * tag, const char * set, int reps)
{
    double td[MAXREPS], ts[MAXREPS], te[MAXREPS];
    slong neqs = 0, nbr = 0, nvars = 0;
    int i, status = ORB_SOLVE_COMPLETE;

    for (i = 0; i < reps; i++)
    {
        orb_model_t m;
        orb_err_t err;
        orb_derived_t d;
        orb_solve_result_t res;
        double t0, t1;

        orb_model_init(m);
        if (set != NULL && orb_model_set_list(m, set, err))
        {
            printf("%s: %s\n", tag, err->msg);
            orb_model_clear(m);
            return;
        }
        t0 = now_ms();
        if (orb_derive_circle(d, m, 0, err))
        {
            printf("%s: %s\n", tag, err->msg);
            orb_model_clear(m);
            return;
        }
        t1 = now_ms();
        orb_solve_result_init(res, d->sys);
        status = orb_solve(res, d->sys, NULL);
        te[i] = now_ms() - t0;
        td[i] = t1 - t0;
        ts[i] = te[i] - td[i];
        neqs = d->sys->neqs;
        nvars = d->sys->nvars;
        nbr = res->len;
        orb_solve_result_clear(res);
        orb_derived_clear(d);
        orb_model_clear(m);
    }
    printf("derive.%-23s %12.2f ms\n", tag, median(td, reps));
    printf("solve.%-24s %12.2f ms\n", tag, median(ts, reps));
    printf("derive_solve.%-17s %12.2f ms\n", tag, median(te, reps));
    printf("equations.%-20s %12ld eqs\n", tag, (long) neqs);
    printf("unknowns.%-21s %12ld vars\n", tag, (long) nvars);
    printf("branches.%-21s %12ld %s\n", tag, (long) nbr,
           status == ORB_SOLVE_COMPLETE ? "complete" : "INCOMPLETE");
    printf("runs.%-25s %12d runs\n", tag, reps);
}

int main(void)
{
    row("b", "A=1,B=1,C=17/10,c=1/3", 5);
    row("c", "A=1,B=5/4,C=17/10,c=1/3", 5);
    row("a", NULL, 1);
    return 0;
}
