/* cmd_check_reduced.c: the check-reduced job. */
#include <string.h>
#include "cli.h"

static void usage(FILE * fp)
{
    fprintf(fp,
"usage: orbital check-reduced [--trials N] [--digits D] [--seed S]\n"
"                             [--model FILE] [--set NAME=VALUE,...]\n"
"                             [--tmax T] [--printed-U]\n"
"Integrates (1) for random generic parameters and initial states and\n"
"evaluates the orbital equation (5) along each motion.  A trial passes\n"
"when the residual relative to the largest term of (5) is at most 1e-9\n"
"(double) or 10^-(D-15) (--digits D).  --printed-U uses the printed,\n"
"unsquared U of (6) instead of Routh's.  Exit 0 only if all trials pass.\n");
}

int orb_cmd_check_reduced(int argc, char ** argv)
{
    orb_cr_opts_t o;
    orb_cr_summary_t s;
    orb_model_t base;
    const char * file = NULL, * set = NULL;
    long v;
    int i;

    orb_cr_opts_init(o);
    for (i = 1; i < argc; i++)
    {
        const char * a = argv[i], * x;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
        {
            usage(stdout);
            return 0;
        }
        else if (strcmp(a, "--printed-U") == 0)
            o->u_kind = ORB_U_PRINTED;
        else if (strcmp(a, "--trials") == 0 || strcmp(a, "--digits") == 0
                 || strcmp(a, "--seed") == 0 || strcmp(a, "--tmax") == 0)
        {
            if ((x = cli_arg(argc, argv, &i)) == NULL)
                return 2;
            if (strcmp(a, "--trials") == 0)
            {
                if (cli_long(&v, a, x, 1, 1000000)) return 2;
                o->trials = v;
            }
            else if (strcmp(a, "--digits") == 0)
            {
                if (cli_long(&v, a, x, 16, 10000)) return 2;
                o->digits = v;
            }
            else if (strcmp(a, "--seed") == 0)
            {
                if (cli_long(&v, a, x, 0, 2147483647L)) return 2;
                o->seed = (ulong) v;
            }
            else
            {
                if (cli_long(&v, a, x, 1, 1000)) return 2;
                o->tmax = (double) v;
            }
        }
        else if (strcmp(a, "--model") == 0)
        {
            if ((file = cli_arg(argc, argv, &i)) == NULL)
                return 2;
        }
        else if (strcmp(a, "--set") == 0)
        {
            if ((set = cli_arg(argc, argv, &i)) == NULL)
                return 2;
        }
        else
        {
            fprintf(stderr, "orbital: check-reduced: unknown option '%s'\n",
                    a);
            usage(stderr);
            return 2;
        }
    }
    orb_model_init(base);
    if (cli_model(base, file, set))
    {
        orb_model_clear(base);
        return 2;
    }
    for (i = ORB_P_A; i <= ORB_P_C; i++)
        if (base->known[i] && fmpq_sgn(base->value + i) <= 0)
        {
            fprintf(stderr, "orbital: check-reduced: %s = %s: a moment of"
                    " inertia must be positive\n", orb_param_names[i],
                    base->text[i]);
            orb_model_clear(base);
            return 2;
        }
    printf("check-reduced: model %s, %s U, %s, seed %lu, t in [0, %g]\n",
           base->name, o->u_kind == ORB_U_ROUTH ? "Routh's (squared)"
           : "the printed (unsquared)",
           o->digits ? "MPFR" : "double", (unsigned long) o->seed,
           o->tmax);
    if (o->digits)
        printf("  working precision %ld digits\n", o->digits);
    orb_check_reduced_run(s, base, o, stdout);
    if (s->errors < s->trials)
        printf("check-reduced: %ld of %ld trials pass; residual per trial"
               " from %.2e to %.2e (tolerance %.0e)\n", s->passed,
               s->trials, s->best, s->worst, s->tol);
    else
        printf("check-reduced: 0 of %ld trials pass; none could be"
               " evaluated\n", s->trials);
    if (s->errors > 0)
        printf("check-reduced: %ld trials where (5) could not be evaluated;"
               " the first: %s\n", s->errors, s->first_error);
    if (s->errors < s->trials)
        printf("check-reduced: with the radical's sign reversed every"
               " trial's residual is at least %.1e\n", s->flipped);
    orb_model_clear(base);
    return s->passed == s->trials ? 0 : 1;
}
