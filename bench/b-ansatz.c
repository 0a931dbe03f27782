/*
    b-ansatz.c: the degree-1 ansatz gamma3 = c0 + c1*gamma1 end to end
    (derive with orb_derive, solve with orb_solve), with the size of the
    case tree (steps, branches) and the peak memory of the process:
      (d1f) the fluid model (10), A = 1, B = 1, C = 17/10 (target 5 s),
            the solve capped at MAXSTEPS steps;
      (d1h) the heavy gyrostat, A = 1, B = 1, C = 17/10;
      (d1c) the fluid model, A = 1, B = 5/4, C = 17/10 (target 5 s),
            capped as (d1f);
      (d1s) the fluid model, all parameters symbolic (target 60 s), when
            ORBITAL_BENCH_LONG is set: the solve stopped at 60 s, with
            the branches closed and open then;
      (rat) the rational gamma3 = (c0 + c1*gamma1)/(1 + d*gamma1) on the
            heavy gyrostat, A = 1, B = 1, C = 17/10 (no target);
      (d2h, d2c) the degree-2 ansatz gamma3 = c0 + c1*gamma1 +
            c2*gamma1^2 on the heavy gyrostat and the fluid model, A = 1,
            B = 5/4, C = 17/10 (no target).
    The solve runs orb_solve_default_threads() workers (ORBITAL_THREADS);
    its wall time and its CPU time over all workers are both printed.
    Prints "name value unit" lines (bench/run.sh).
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/resource.h>
#include "cli.h"
#include "derive.h"
#include "solve.h"

#define MAXSTEPS 30000

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* CPU time of the process (all threads), in ms. */
static double cpu_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static long peak_kb(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

/* Derives (and, if solve, solves) ansatz on the model file with set and
   prints its rows under tag. */
static void row_ansatz(const char * tag, const char * file,
                       const char * set, const char * ansatz, int solve,
                       double seconds)
{
    orb_model_t m;
    orb_ansatz_t a;
    orb_derived_t d;
    orb_err_t err;
    double t0, t1, t2;

    orb_model_init(m);
    orb_ansatz_init(a);
    err->msg[0] = '\0';
    if (orb_ansatz_parse_poly(a, ansatz, err) || cli_model(m, file, NULL)
        || (set != NULL && orb_ansatz_set_list(a, m, set, err))
        || orb_ansatz_bind(a, m, err))
    {
        printf("%s: %s\n", tag, err->msg);
        orb_ansatz_clear(a);
        orb_model_clear(m);
        return;
    }
    t0 = now_ms();
    if (orb_derive(d, m, a, 0, err))
    {
        printf("%s: %s\n", tag, err->msg);
        orb_ansatz_clear(a);
        orb_model_clear(m);
        return;
    }
    t1 = now_ms();
    printf("derive.%-23s %12.2f ms\n", tag, t1 - t0);
    printf("equations.%-20s %12ld eqs\n", tag, (long) d->sys->neqs);
    printf("unknowns.%-21s %12ld vars\n", tag, (long) d->sys->nvars);
    if (solve)
    {
        orb_solve_opts_t o;
        orb_solve_result_t res;
        int st;
        double c0, c1;
        orb_solve_opts_init(o);
        o->max_steps = MAXSTEPS;
        o->max_seconds = seconds;
        orb_solve_result_init(res, d->sys);
        c0 = cpu_ms();
        st = orb_solve(res, d->sys, o);
        t2 = now_ms();
        c1 = cpu_ms();
        printf("solve.%-24s %12.2f ms\n", tag, t2 - t1);
        printf("solve_cpu.%-20s %12.2f ms\n", tag, c1 - c0);
        printf("workers.%-22s %12ld threads\n", tag, (long) o->threads);
        printf("steps.%-24s %12ld steps\n", tag, (long) res->steps);
        printf("branches.%-21s %12ld %s\n", tag, (long) res->len,
               orb_solve_status_word(st, res->limit));
        printf("open.%-25s %12ld branches\n", tag, (long) res->nopen);
        orb_solve_result_clear(res);
    }
    printf("peak_memory.%-18s %12ld KB\n", tag, peak_kb());
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);
}

/* row_ansatz for the degree-1 ansatz. */
static void row(const char * tag, const char * file, const char * set,
                int solve, double seconds)
{
    row_ansatz(tag, file, set, "gamma3 = c0 + c1*gamma1", solve, seconds);
}

int main(void)
{
    row("d1h", "data/models/heavy-gyrostat.model", "A=1,B=1,C=17/10", 1, 0);
    row_ansatz("rat", "data/models/heavy-gyrostat.model", "A=1,B=1,C=17/10",
               "gamma3 = (c0 + c1*gamma1)/(1 + d*gamma1)", 1, 0);
    row("d1f", NULL, "A=1,B=1,C=17/10", 1, 0);
    row("d1c", NULL, "A=1,B=5/4,C=17/10", 1, 0);
    row_ansatz("d2h", "data/models/heavy-gyrostat.model", "A=1,B=5/4,C=17/10",
               "gamma3 = c0 + c1*gamma1 + c2*gamma1^2", 1, 0);
    row_ansatz("d2c", NULL, "A=1,B=5/4,C=17/10",
               "gamma3 = c0 + c1*gamma1 + c2*gamma1^2", 1, 0);
    if (getenv("ORBITAL_BENCH_LONG") != NULL)
        row("d1s", NULL, NULL, 1, 60);
    else
        printf("d1s: all symbolic skipped (set ORBITAL_BENCH_LONG=1)\n");
    return 0;
}
