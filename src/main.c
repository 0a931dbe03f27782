/* main.c: the orbital command-line tool. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "orbital.h"
#include "emit.h"
#include "explore.h"
#include "solve.h"

static void usage(FILE * fp)
{
    fprintf(fp,
"orbital " ORB_VERSION ": Yehia's orbital equation for a gyrostat under\n"
"potential and gyroscopic forces (a rigid body in an ideal fluid).\n"
"\n"
"usage: orbital COMMAND [OPTIONS]   (orbital COMMAND --help for more)\n"
"  run             the main job on the paper's case\n"
"  check-reduced   test (5) along integrated motions of (1)\n"
"  equation        print (5)-(6) for a model\n"
"  derive          the coefficient system of an ansatz\n"
"  solve           its branches, checked and classified\n"
"  explore         a full run of an ansatz with a report (known solutions)\n"
"  compare         the paper's conditions (12)-(19) against them\n"
"  eval            a branch at given values of its free unknowns\n"
"  certify         a certified parameter set of a branch\n"
"  recheck         re-check a certificate by a second path\n"
"  emit            standalone C code of a certified motion's time solution\n"
"  version         print the version\n");
}

/* Returns 1 after a message if ORBITAL_THREADS is set but not an integer
   from 1 to ORB_SOLVE_MAX_THREADS (the solver would ignore it). */
static int bad_threads(void)
{
    const char * e = getenv("ORBITAL_THREADS");
    slong n;
    if (e == NULL || orb_solve_threads_parse(&n, e))
        return 0;
    fprintf(stderr, "orbital: ORBITAL_THREADS: '%s' is not an integer from 1"
            " to %d (the number of the solver's worker threads)\n", e,
            ORB_SOLVE_MAX_THREADS);
    return 1;
}

int main(int argc, char ** argv)
{
    if (argc < 2)
    {
        usage(stderr);
        return 2;
    }
    if (bad_threads())
        return 2;
    if (strcmp(argv[1], "run") == 0)
        return orb_cmd_run(argc - 1, argv + 1);
    if (strcmp(argv[1], "check-reduced") == 0)
        return orb_cmd_check_reduced(argc - 1, argv + 1);
    if (strcmp(argv[1], "eval") == 0)
        return orb_cmd_eval(argc - 1, argv + 1);
    if (strcmp(argv[1], "certify") == 0)
        return orb_cmd_certify(argc - 1, argv + 1);
    if (strcmp(argv[1], "recheck") == 0)
        return orb_cmd_recheck(argc - 1, argv + 1);
    if (strcmp(argv[1], "emit") == 0)
        return orb_cmd_emit(argc - 1, argv + 1);
    if (strcmp(argv[1], "compare") == 0)
        return orb_cmd_compare(argc - 1, argv + 1);
    if (strcmp(argv[1], "explore") == 0)
        return orb_cmd_explore(argc - 1, argv + 1);
    if (strcmp(argv[1], "solve") == 0)
        return orb_cmd_solve(argc - 1, argv + 1);
    if (strcmp(argv[1], "derive") == 0)
        return orb_cmd_derive(argc - 1, argv + 1);
    if (strcmp(argv[1], "equation") == 0)
        return orb_cmd_equation(argc - 1, argv + 1);
    if (strcmp(argv[1], "version") == 0 || strcmp(argv[1], "--version") == 0)
    {
        printf("orbital %s\n", ORB_VERSION);
        return 0;
    }
    if (strcmp(argv[1], "help") == 0 || strcmp(argv[1], "--help") == 0)
    {
        usage(stdout);
        return 0;
    }
    fprintf(stderr, "orbital: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return 2;
}
