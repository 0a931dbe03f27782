/*
    cmd_run.c: the main job on the built-in default, the paper's case.
    Build (5) for the fluid model and verify it against integrated motions
    of (1), in double and at 40 digits, and show that the printed
    (unsquared) U fails the same test; solve gamma3 = c; compare the
    printed conditions; certify a point, emit its time solution as C and
    check it (run_time.c).
*/
#include <errno.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include "cli.h"
#include "classify.h"
#include "compare.h"
#include "run.h"

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* Runs one series and prints its summary line; returns 1 if its outcome
   is not the expected one (all pass, or for the printed U, all fail). */
static int series(const char * what, const orb_model_t m, long trials,
                  long digits, int u_kind)
{
    orb_cr_opts_t o;
    orb_cr_summary_t s;
    double t0 = now_ms();
    int expect_pass = (u_kind == ORB_U_ROUTH), ok;

    orb_cr_opts_init(o);
    o->trials = trials;
    o->digits = digits;
    o->u_kind = u_kind;
    orb_check_reduced_run(s, m, o, NULL);
    ok = expect_pass ? (s->passed == s->trials) : (s->passed == 0);
    printf("  %-34s %3ld/%ld pass, residual %.1e .. %.1e  (%.1f s)  %s\n",
           what, s->passed, s->trials, s->best, s->worst,
           (now_ms() - t0) / 1e3, ok ? "as expected" : "UNEXPECTED");
    if (s->errors > 0)
        printf("  %-34s %ld trials where (5) is undefined: %s\n", "",
               s->errors, s->first_error);
    if (expect_pass)
        printf("  %-34s residual >= %.1e: the sign rule matters\n",
               "  same, radical sign reversed:", s->flipped);
    return !ok;
}

/* Solves gamma3 = c with every parameter symbolic and prints a summary
   of the branches by class; returns 1 if a branch fails its exact
   back-substitution. */
static int solve_summary(const orb_model_t m)
{
    static const char * const names[] = { "genuine", "equilibria",
        "non-physical", "no real motion", "drifting", "not sampled" };
    orb_derived_t d;
    orb_solve_result_t res;
    orb_err_t err;
    orb_rand_t r;
    long count[6] = { 0, 0, 0, 0, 0, 0 };
    double t0 = now_ms();
    slong i;
    int bad = 0, st;

    if (orb_derive_circle(d, m, 0, err))
    {
        fprintf(stderr, "orbital: %s\n", err->msg);
        return 1;
    }
    orb_solve_result_init(res, d->sys);
    st = cli_solve(res, d->sys, 0);
    printf("3. gamma3 = c, all 24 parameters symbolic: %ld equations,"
           " solved %s into %ld branches\n   (%.1f s).  Every branch checked"
           " by exact back-substitution: ", (long) d->sys->neqs,
           st == ORB_SOLVE_COMPLETE ? "completely" : "INCOMPLETELY",
           (long) res->len, (now_ms() - t0) / 1e3);
    orb_rand_init(r, 1);
    for (i = 0; i < res->len; i++)
    {
        orb_class_t cl;
        bad |= !orb_branch_check(res->b + i, d->sys->eqs, d->sys->neqs,
                                 d->sys->ctx);
        orb_class_init(cl, d->sys->nvars);
        orb_classify(cl, res->b + i, d, m, 20, r);
        count[cl->kind]++;
        orb_class_clear(cl);
    }
    printf("%s.\n   Classes:", bad ? "SOME FAIL" : "all pass");
    for (i = 0; i < 6; i++)
        if (count[i])
            printf(" %ld %s;", count[i], names[i]);
    printf(" (orbital solve --ansatz 'gamma3 = c' lists them)\n\n");
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    return bad || st != ORB_SOLVE_COMPLETE;
}

/* Writes out/comparison.md and prints its verdict lines. */
static int compare_summary(void)
{
    const char * path = "out/comparison.md", * tmp = "out/comparison.md.tmp";
    orb_err_t err;
    FILE * fp;
    char line[4096];
    int bad;

    if (mkdir("out", 0777) != 0 && errno != EEXIST)
    {
        fprintf(stderr, "orbital: out: %s\n", strerror(errno));
        return 1;
    }
    fp = fopen(tmp, "w");
    if (fp == NULL)
        return 1;
    bad = orb_compare_paper(fp, "data/paper/conditions.txt", 3, 1, err);
    fclose(fp);
    if (bad || rename(tmp, path) != 0)
    {
        fprintf(stderr, "orbital: compare: %s\n", err->msg);
        remove(tmp);
        return 1;
    }
    printf("4. The printed conditions (12)-(19) against the derivation"
           " (%s):\n", path);
    fp = fopen(path, "r");
    while (fp != NULL && fgets(line, sizeof(line), fp) != NULL)
    {
        if (strncmp(line, "- f as in", 9) == 0)
            printf("   family, %s", line + 2);
        else if (strncmp(line, "### With", 8) == 0)
            printf("   with the paper's values for what the derivation"
                   " leaves free:\n");
        else if (line[0] == '|' && (strstr(line, "| contradicted")
                 || strstr(line, "| narrower")))
        {
            char * id = line + 2, * e = strchr(id, '|');
            char * v = strstr(line, strstr(line, "| contradicted")
                              ? "| contradicted" : "| narrower");
            char * ve = strchr(v + 2, '(');
            if (e && ve)
                printf("   %.*s: %.*s\n", (int) (e - id - 1), id,
                       (int) (ve - v - 3), v + 2);
        }
    }
    if (fp != NULL)
        fclose(fp);
    printf("\n");
    return 0;
}

int orb_cmd_run(int argc, char ** argv)
{
    orb_model_t m;
    orb_orbital_t eq;
    orb_err_t err;
    double t0;
    int bad = 0;

    if (argc > 1 && (strcmp(argv[1], "--help") == 0
                     || strcmp(argv[1], "-h") == 0))
    {
        printf("usage: orbital run\nRuns the main job on the paper's case"
               " (see README.md).\n");
        return 0;
    }
    if (argc > 1)
    {
        fprintf(stderr, "orbital: run takes no arguments\n");
        return 2;
    }
    orb_model_init(m);
    printf("orbital %s: the paper's model (10), a gyrostat in an ideal"
           " fluid\n\n", ORB_VERSION);
    t0 = now_ms();
    if (orb_orbital_build(eq, m, ORB_U_ROUTH, err))
    {
        fprintf(stderr, "orbital: %s\n", err->msg);
        orb_model_clear(m);
        return 1;
    }
    orb_orbital_clear(eq);
    printf("1. The orbital equation (5)-(6), all 24 parameters symbolic:"
           " built in %.1f ms.\n", now_ms() - t0);
    printf("   Settled: U = -V - (f - l.gamma)^2/(2D) (the printed U lacks"
           " the square);\n"
           "   f = (I omega + l).gamma = f_(4) - (tr K)/4;\n"
           "   the radical [rho^3/(2D^3(U+h))]^(1/2) is taken with the sign"
           " of gamma2*gamma1dot,\n"
           "   i.e. it stands for rho*gamma2/(D*gamma1dot).\n\n");
    printf("2. (5) evaluated along motions of (1) integrated independently"
           " (random generic\n   parameters and initial states; residual"
           " relative to the largest term):\n");
    bad |= series("double, Routh's U:", m, 100, 0, ORB_U_ROUTH);
    bad |= series("40 digits, Routh's U:", m, 10, 40, ORB_U_ROUTH);
    bad |= series("double, the printed U:", m, 20, 0, ORB_U_PRINTED);
    printf("\n");
    bad |= solve_summary(m);
    bad |= compare_summary();
    bad |= orb_run_time_solution();
    printf("%s\n", bad ? "orbital: SOME RESULT WAS NOT AS EXPECTED"
           : "All results as expected.  (5) holds with Routh's U and fails"
             " with the printed U;\nthe branches of gamma3 = c pass exact"
             " back-substitution; the verdicts on the\nprinted conditions"
             " are in out/comparison.md; a certified motion's closed form,"
             " emitted\nas C in out/solution.c, agrees with the integrator"
             " of (1).");
    orb_model_clear(m);
    return bad;
}
