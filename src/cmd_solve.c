/* cmd_solve.c: the solve job: derive, solve, check, classify. */
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "cli.h"
#include "classify.h"
#include "direct.h"

static void usage(FILE * fp)
{
    fprintf(fp,
"usage: orbital solve --ansatz 'gamma3 = c' [--model FILE]\n"
"                     [--set NAME=VALUE,...] [--json] [--samples N]\n"
"                     [--seed S] [--no-direct]\n"
"Derives the coefficient system of the ansatz, splits it into branches\n"
"(every family of solutions, special ones included), checks each branch\n"
"by exact back-substitution into the system and into the equations of\n"
"the direct route from (1), and classifies it by sampling: a real motion\n"
"confirmed by integrating (1), or the reason why not.\n");
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static const char * const class_name[] =
{
    "genuine", "equilibria", "non-physical", "no real motion",
    "drifts", "not sampled"
};

static void json_str(const char * s)
{
    putchar('"');
    for (; *s; s++)
    {
        if (*s == '"' || *s == '\\')
            putchar('\\');
        putchar(*s);
    }
    putchar('"');
}

/* Prints branch b in text or JSON. */
static void print_branch(const orb_branch_t b, const orb_class_t cl,
                         const orb_polysys_t S, int exact, int direct,
                         int json, int last)
{
    const char * const * names = (const char * const *) S->names;
    slong i, k;
    int first = 1;
    if (!json)
    {
        printf("branch %s: %s, dimension %ld\n", b->id,
               class_name[cl->kind], (long) orb_branch_dim(b));
        printf("  %s\n", cl->reason);
        printf("  back-substitution into the %ld equations: %s\n",
               (long) S->neqs, exact ? "all vanish (exact)" : "FAILS");
        if (direct >= 0)
            printf("  the direct route from (1): %s\n", direct
                   ? "all its equations vanish (exact)" : "FAILS");
        printf("  free:");
        for (i = 0; i < S->nvars; i++)
            if (!orb_branch_is_dependent(b, i))
                printf(" %s", names[i]);
        printf("\n");
        for (i = 0; i < b->nrel; i++)
        {
            char * s = orb_branch_rel_str(b, i, names, S->ctx);
            printf("  %s\n", s);
            free(s);
        }
        for (i = 0; i < b->nz->len; i++)
        {
            char * s = fmpq_mpoly_get_str_pretty(b->nz->p + i,
                                                 (const char **) names,
                                                 S->ctx);
            printf("  %s != 0\n", s);
            flint_free(s);
        }
        if (cl->kind == ORB_CLASS_GENUINE)
        {
            printf("  sample point:");
            for (i = 0; i < S->nvars; i++)
            {
                printf(" %s=", names[i]);
                fmpq_print(cl->point + i);
            }
            printf("\n");
        }
        return;
    }
    printf("  {\"id\": \"%s\", \"genuine\": %s, \"class\": \"%s\","
           " \"reason\": ", b->id,
           cl->kind == ORB_CLASS_GENUINE ? "true" : "false",
           class_name[cl->kind]);
    json_str(cl->reason);
    printf(", \"dimension\": %ld, \"exact_check\": %s, \"direct_check\": %s,"
           "\n   \"free\": [", (long) orb_branch_dim(b),
           exact ? "true" : "false",
           direct < 0 ? "null" : direct ? "true" : "false");
    for (i = 0; i < S->nvars; i++)
        if (!orb_branch_is_dependent(b, i))
        {
            printf(first ? "" : ", ");
            json_str(names[i]);
            first = 0;
        }
    printf("],\n   \"relations\": {");
    for (i = 0; i < b->nrel; i++)
    {
        char * s = orb_branch_rel_str(b, i, names, S->ctx);
        char * eq = strstr(s, " = ");
        printf(i ? ", " : "");
        json_str(names[b->rel_var[i]]);
        printf(": ");
        json_str(eq ? eq + 3 : s);
        free(s);
    }
    printf("},\n   \"nonzero\": [");
    for (i = 0; i < b->nz->len; i++)
    {
        char * s = fmpq_mpoly_get_str_pretty(b->nz->p + i,
                                             (const char **) names, S->ctx);
        printf(i ? ", " : "");
        json_str(s);
        flint_free(s);
    }
    printf("]");
    if (cl->kind == ORB_CLASS_GENUINE)
    {
        printf(",\n   \"sample\": {");
        for (k = 0; k < S->nvars; k++)
        {
            char * s = fmpq_get_str(NULL, 10, cl->point + k);
            printf(k ? ", " : "");
            json_str(names[k]);
            printf(": ");
            json_str(s);
            flint_free(s);
        }
        printf("}, \"drift\": %.3e", cl->drift);
    }
    printf("}%s\n", last ? "" : ",");
}

int orb_cmd_solve(int argc, char ** argv)
{
    const char * file = NULL, * set = NULL, * ansatz = NULL;
    int json = 0, use_direct = 1, i, bad = 0, st;
    long samples = 40, seed = 1;
    orb_model_t m;
    orb_derived_t d;
    orb_err_t err;
    orb_solve_result_t res;
    orb_polysys_t D;
    orb_rand_t r;
    double t0 = now_ms(), t1, t2;

    for (i = 1; i < argc; i++)
    {
        const char * a = argv[i], * x;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
        {
            usage(stdout);
            return 0;
        }
        else if (strcmp(a, "--json") == 0)
            json = 1;
        else if (strcmp(a, "--no-direct") == 0)
            use_direct = 0;
        else if (strcmp(a, "--model") == 0 || strcmp(a, "--set") == 0
                 || strcmp(a, "--ansatz") == 0 || strcmp(a, "--samples") == 0
                 || strcmp(a, "--seed") == 0)
        {
            if ((x = cli_arg(argc, argv, &i)) == NULL)
                return 2;
            if (strcmp(a, "--model") == 0)
                file = x;
            else if (strcmp(a, "--set") == 0)
                set = x;
            else if (strcmp(a, "--ansatz") == 0)
                ansatz = x;
            else if (strcmp(a, "--samples") == 0)
            {
                if (cli_long(&samples, a, x, 1, 100000))
                    return 2;
            }
            else if (cli_long(&seed, a, x, 0, 2147483647L))
                return 2;
        }
        else
        {
            fprintf(stderr, "orbital: solve: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    if (ansatz == NULL)
    {
        fprintf(stderr, "orbital: solve: --ansatz is required\n");
        return 2;
    }
    orb_model_init(m);
    if (cli_model(m, file, set) || orb_ansatz_parse(m, ansatz, err))
    {
        if (ansatz != NULL && err->msg[0])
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
    st = orb_solve(res, d->sys, NULL);
    t1 = now_ms();
    D->nvars = -1;
    if (use_direct)
    {
        const char * kn[ORB_NPARAMS];
        fmpq kv[ORB_NPARAMS];
        slong nk = 0, k;
        char msg[256];
        for (k = 0; k < ORB_NPARAMS; k++)
            if (m->known[k])
            {
                kn[nk] = orb_param_names[k];
                kv[nk] = m->value[k];   /* shallow: read only */
                nk++;
            }
        if (vfy_direct_circle(D, d->sys->nvars,
                              (const char * const *) d->sys->names, m->V,
                              (const char * const *) m->l, nk, kn, kv, msg,
                              sizeof(msg)))
        {
            fprintf(stderr, "orbital: the direct route failed: %s\n", msg);
            D->nvars = -1;
            bad = 1;
        }
    }
    t2 = now_ms();
    orb_rand_init(r, (ulong) seed);
    if (json)
        printf("{\"ansatz\": \"%s\", \"model\": \"%s\", \"status\": \"%s\","
               " \"equations\": %ld, \"branches\": [\n", ansatz, m->name,
               st == ORB_SOLVE_COMPLETE ? "complete" : "incomplete",
               (long) d->sys->neqs);
    else
        printf("solve: ansatz %s, model %s: %ld equations in %ld unknowns;"
               " %s: %ld branches (%ld steps, %ld redundant removed)\n"
               "  derive and solve %.0f ms, direct route %.0f ms\n\n",
               ansatz, m->name, (long) d->sys->neqs, (long) d->sys->nvars,
               st == ORB_SOLVE_COMPLETE ? "complete" : "INCOMPLETE",
               (long) res->len, (long) res->steps, (long) res->nredundant,
               t1 - t0, t2 - t1);
    for (i = 0; i < res->len; i++)
    {
        orb_class_t cl;
        int exact = orb_branch_check(res->b + i, d->sys->eqs, d->sys->neqs,
                                     d->sys->ctx);
        int direct = -1;
        if (D->nvars >= 0)
            direct = orb_branch_check(res->b + i, D->eqs, D->neqs, D->ctx);
        bad |= !exact || direct == 0;
        orb_class_init(cl, d->sys->nvars);
        orb_classify(cl, res->b + i, d, m, samples, r);
        print_branch(res->b + i, cl, d->sys, exact, direct, json,
                     i + 1 == res->len);
        if (!json)
            printf("\n");
        orb_class_clear(cl);
    }
    if (json)
        printf("]}\n");
    if (D->nvars >= 0)
        orb_polysys_clear(D);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    return (bad || st != ORB_SOLVE_COMPLETE) ? 1 : 0;
}
