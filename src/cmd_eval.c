/* cmd_eval.c: the eval job, a branch evaluated at given free values. */
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "classify.h"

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

/* Parses "NAME=VALUE,..." into values of the unknowns of S: sets given[i]
   and vals[i].  Returns 0, or 1 after printing the problem. */
static int parse_values(fmpq * vals, int * given, const char * list,
                        const orb_polysys_t S, const orb_branch_t b)
{
    orb_model_t tmp;
    orb_err_t err;
    slong i;
    int k, bad = 0;
    orb_model_init(tmp);
    if (orb_model_set_list(tmp, list, err))
    {
        fprintf(stderr, "orbital: %s\n", err->msg);
        orb_model_clear(tmp);
        return 1;
    }
    for (k = 0; k < ORB_NPARAMS && !bad; k++)
    {
        if (!tmp->known[k])
            continue;
        i = orb_polysys_var(S, orb_param_names[k]);
        if (i < 0)
        {
            fprintf(stderr, "orbital: eval: %s is not an unknown of this"
                    " system (it was fixed before solving)\n",
                    orb_param_names[k]);
            bad = 1;
        }
        else if (orb_branch_is_dependent(b, i))
        {
            fprintf(stderr, "orbital: eval: %s is a dependent unknown of"
                    " branch %s; give values to its free unknowns only\n",
                    orb_param_names[k], b->id);
            bad = 1;
        }
        else
        {
            fmpq_set(vals + i, tmp->value + k);
            given[i] = 1;
        }
    }
    orb_model_clear(tmp);
    return bad;
}

int orb_cmd_eval(int argc, char ** argv)
{
    const char * file = NULL, * fix = NULL, * set = NULL, * id = NULL;
    const char * ansatz = "gamma3 = c";
    int json = 0, i, bad = 0;
    orb_model_t m, m2;
    orb_derived_t d;
    orb_err_t err;
    orb_solve_result_t res;
    const orb_branch_struct * b = NULL;
    fmpq * vals;
    int * given;
    slong j;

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
    orb_model_init(m);
    if (cli_model(m, file, fix) || orb_ansatz_parse(m, ansatz, err))
    {
        if (err->msg[0])
            fprintf(stderr, "orbital: %s\n", err->msg);
        orb_model_clear(m);
        return 2;
    }
    if (orb_derive_circle(d, m, 0, err))
    {
        fprintf(stderr, "orbital: %s\n", err->msg);
        orb_model_clear(m);
        return 1;
    }
    orb_solve_result_init(res, d->sys);
    orb_solve(res, d->sys, NULL);
    for (j = 0; j < res->len && b == NULL; j++)
        if (strcmp(res->b[j].id, id) == 0)
            b = res->b + j;
    if (b == NULL)
    {
        fprintf(stderr, "orbital: eval: no branch %s for this ansatz and"
                " model (orbital solve lists the ids)\n", id);
        bad = 2;
    }
    vals = _fmpq_vec_init(d->sys->nvars + 1);
    given = calloc(d->sys->nvars + 1, sizeof(int));
    if (!bad && parse_values(vals, given, set, d->sys, b))
        bad = 2;
    for (j = 0; j < d->sys->nvars && !bad; j++)
        if (!orb_branch_is_dependent(b, j) && !given[j])
        {
            fprintf(stderr, "orbital: eval: missing a value for the free"
                    " unknown %s\n", d->sys->names[j]);
            bad = 2;
        }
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
            char * s = fmpq_get_str(NULL, 10, m2->value + i);
            if (json)
                printf("%s\"%s\": \"%s\"", i ? ", " : "", orb_param_names[i],
                       s);
            else
                printf("  %-4s = %s\n", orb_param_names[i], s);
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
