/*
    cmd_run.c: the main job on the built-in default, the paper's case.
    At this stage of the chain: build (5) for the fluid model and verify it
    against integrated motions of (1), in double and at 40 digits, and show
    that the printed (unsquared) U fails the same test.
*/
#include <string.h>
#include <time.h>
#include "cli.h"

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
    printf("\n%s\n", bad ? "orbital: SOME RESULT WAS NOT AS EXPECTED"
           : "All results as expected: (5) holds with Routh's U, and fails"
             " with the printed U.");
    orb_model_clear(m);
    return bad;
}
