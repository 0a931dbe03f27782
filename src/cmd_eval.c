/* cmd_eval.c: the eval job, a branch evaluated at given free values. */
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "classify.h"
#include "branch_find.h"

static void usage(FILE * fp)
{
    fprintf(fp,
"usage: orbital eval --branch ID --set NAME=VALUE,...\n"
"                    [--ansatz 'gamma3 = c'] [--model FILE] [--fix LIST]\n"
"                    [--json]\n"
"Solves the system of the ansatz (default gamma3 = c) for the model\n"
"(--model, and --fix NAME=VALUE,... for parameters fixed before solving,\n"
"as --set of the solve job), finds the branch ID that solve printed, and\n"
"evaluates it at the values --set gives to its free unknowns: all 24\n"
"parameters are printed, exact rationals for rational input.  A value\n"
"given for a dependent unknown is refused; missing free values are named.\n");
}

int orb_cmd_eval(int argc, char ** argv)
{
    const char * file = NULL, * fix = NULL, * set = NULL, * id = NULL;
    const char * ansatz = "gamma3 = c";
    int json = 0, i, bad = 0;
    orb_model_t m, m2;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b = NULL;
    fmpq * vals;
    int * given;

    for (i = 1; i < argc; i++)
    {
        const char * a = argv[i], * x;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
        {
            usage(stdout);
            return 0;
        }
        if (strcmp(a, "--json") == 0)
        {
            json = 1;
            continue;
        }
        if (strcmp(a, "--branch") && strcmp(a, "--set") && strcmp(a, "--fix")
            && strcmp(a, "--model") && strcmp(a, "--ansatz"))
        {
            fprintf(stderr, "orbital: eval: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        }
        if ((x = cli_arg(argc, argv, &i)) == NULL)
            return 2;
        if (strcmp(a, "--branch") == 0) id = x;
        else if (strcmp(a, "--set") == 0) set = x;
        else if (strcmp(a, "--fix") == 0) fix = x;
        else if (strcmp(a, "--model") == 0) file = x;
        else ansatz = x;
    }
    if (id == NULL || set == NULL)
    {
        fprintf(stderr, "orbital: eval: --branch and --set are required\n");
        return 2;
    }
    if ((bad = orb_branch_find(m, d, res, &b, file, fix, ansatz, id,
                               "eval")) != 0)
        return bad;
    vals = _fmpq_vec_init(d->sys->nvars + 1);
    given = calloc(d->sys->nvars + 1, sizeof(int));
    if (orb_branch_values(vals, given, set, d->sys, b, "eval"))
        bad = 2;
    if (!bad && orb_branch_point(vals, given, b,
                                 (const char * const *) d->sys->names,
                                 d->sys->ctx, NULL))
    {
        fprintf(stderr, "orbital: eval: branch %s is degenerate at these"
                " values (a non-zero condition or a denominator vanishes)\n",
                id);
        bad = 1;
    }
    if (!bad)
    {
        orb_model_init(m2);
        orb_model_set_point(m2, m, d, vals);
        printf(json ? "{" : "branch %s at the given values:\n", id);
        for (i = 0; i < ORB_NPARAMS; i++)
        {
            char * s;
            if (i == ORB_P_CC && !m->known[i]
                && orb_polysys_var(d->sys, "c") < 0)
                continue;       /* an ansatz without c */
            s = fmpq_get_str(NULL, 10, m2->value + i);
            if (json)
                printf("%s\"%s\": \"%s\"", i ? ", " : "", orb_param_names[i],
                       s);
            else
                printf("  %-4s = %s\n", orb_param_names[i], s);
            flint_free(s);
        }
        /* the ansatz constants that are unknowns (c0, c1, ...) */
        for (i = 0; i < d->sys->nvars; i++)
            if (i >= d->nmodel && orb_param_index(d->sys->names[i]) < 0)
            {
                char * s = fmpq_get_str(NULL, 10, vals + i);
                if (json)
                    printf(", \"%s\": \"%s\"", d->sys->names[i], s);
                else
                    printf("  %-4s = %s\n", d->sys->names[i], s);
                flint_free(s);
            }
        if (json)
            printf("}\n");
        orb_model_clear(m2);
    }
    _fmpq_vec_clear(vals, d->sys->nvars + 1);
    free(given);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    return bad;
}
