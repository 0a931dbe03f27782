/* cmd_derive.c: the derive job, printing the coefficient system. */
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "derive.h"

static void usage(FILE * fp)
{
    fprintf(fp,
"usage: orbital derive --ansatz 'gamma3 = P(gamma1)' [--model FILE]\n"
"                      [--set NAME=VALUE,...] [--json | --latex]\n"
"                      [--circulating]\n"
"Substitutes the ansatz gamma3 = P(gamma1) (P a polynomial whose\n"
"coefficients are numbers or named constants: gamma3 = c, gamma3 = 1/3,\n"
"gamma3 = c0 + c1*gamma1) into (5), clears denominators, reduces gamma2\n"
"on the orbit and prints the coefficient system in the unknown\n"
"parameters and constants (--set gives constants values too):\n"
"each equation with its origin, total degree and number of terms, and\n"
"the non-degeneracy conditions.  --json adds the polynomials.\n"
"'gamma3^2 = P(gamma1)' is read too (doc/ansatz.md).\n"
"--circulating also derives the perfect-square case of the split of the\n"
"radical (motions round the whole orbit; doc/ansatz.md).\n");
}

static void print_json(const orb_derived_t d, const char * ansatz,
                       const orb_model_t m)
{
    const orb_polysys_struct * S = d->sys;
    slong i;
    printf("{\n  \"ansatz\": ");
    cli_json_str(stdout, ansatz);
    printf(",\n  \"model\": ");
    cli_json_str(stdout, m->name);
    printf(",\n  \"unknowns\": [");
    for (i = 0; i < S->nvars; i++)
    {
        printf(i ? ", " : "");
        cli_json_str(stdout, S->names[i]);
    }
    printf("],\n  \"equations\": [\n");
    for (i = 0; i < S->neqs; i++)
    {
        char * s = fmpq_mpoly_get_str_pretty(S->eqs + i,
                       (const char **) S->names, S->ctx);
        printf("    {\"origin\": ");
        cli_json_str(stdout, S->eq_origin[i]);
        printf(", \"degree\": %ld, \"terms\": %ld, \"poly\": ",
               (long) fmpq_mpoly_total_degree_si(S->eqs + i, S->ctx),
               (long) fmpq_mpoly_length(S->eqs + i, S->ctx));
        cli_json_str(stdout, s);
        printf("}%s\n", i + 1 < S->neqs ? "," : "");
        flint_free(s);
    }
    printf("  ],\n  \"nonzero\": [");
    for (i = 0; i < S->nnonzero; i++)
    {
        printf(i ? ", " : "");
        cli_json_str(stdout, S->nonzero_origin[i]);
    }
    printf("],\n  \"nonzero_on_orbit\": [");
    for (i = 0; i < d->norbit; i++)
    {
        printf(i ? ", " : "");
        cli_json_str(stdout, d->orbit[i].name);
    }
    printf("]\n}\n");
}

static void print_text(const orb_derived_t d, const char * ansatz,
                       const orb_model_t m, int latex)
{
    const orb_polysys_struct * S = d->sys;
    slong i;
    printf("derive: ansatz %s, model %s, %ld unknowns:", ansatz, m->name,
           (long) S->nvars);
    for (i = 0; i < S->nvars; i++)
        printf(" %s", S->names[i]);
    printf("\n  (5) on the orbit: %.1f ms; cleared, reduced, split: %.1f ms\n",
           d->build_ms, d->split_ms);
    if (d->note != NULL)
        printf("  %s\n", d->note);
    if (d->square)
        printf("  %ld equations (P00: %ld, P10: %ld, P01: %ld, P11: %ld,"
               " F00: %ld, F10: %ld, F01: %ld, F11: %ld;\n    Pij, Fij:"
               " the part of gamma2^i gamma3^j)\n", (long) S->neqs,
               (long) d->neq_from[0], (long) d->neq_from[1],
               (long) d->neq_from[2], (long) d->neq_from[3],
               (long) d->neq_from[4], (long) d->neq_from[5],
               (long) d->neq_from[6], (long) d->neq_from[7]);
    else
        printf("  %ld equations (P0: %ld, P1: %ld, F0: %ld, F1: %ld)\n",
               (long) S->neqs, (long) d->neq_from[0], (long) d->neq_from[1],
               (long) d->neq_from[2], (long) d->neq_from[3]);
    for (i = 0; i < S->neqs; i++)
    {
        printf("  %3ld  %-16s degree %2ld, %6ld terms", (long) i + 1,
               S->eq_origin[i],
               (long) fmpq_mpoly_total_degree_si(S->eqs + i, S->ctx),
               (long) fmpq_mpoly_length(S->eqs + i, S->ctx));
        if (latex)
        {
            sym_expr e = NULL, * v = malloc(sizeof(sym_expr) * S->nvars);
            char * s = NULL;
            slong j;
            for (j = 0; j < S->nvars; j++)
                sym_symbol(v + j, S->names[j]);
            if (sym_set_fmpq_mpoly(&e, S->eqs + i, v, S->nvars, S->ctx)
                == SYM_OK && sym_get_str(&s, e, SYM_FORMAT_LATEX) == SYM_OK)
                printf("\n       $%s = 0$", s);
            sym_str_free(s);
            sym_free(e);
            for (j = 0; j < S->nvars; j++)
                sym_free(v[j]);
            free(v);
        }
        printf("\n");
    }
    printf("  nonzero:");
    for (i = 0; i < S->nnonzero; i++)
        printf("%s %s", i ? "," : "", S->nonzero_origin[i]);
    printf("\n  not identically zero on the orbit:");
    for (i = 0; i < d->norbit; i++)
        printf("%s %s", i ? "," : "", d->orbit[i].name);
    if (d->circ->neqs == 0)
        printf("\n  circulating case (%s*2D(U+h) a perfect square on the"
               " orbit): not derived\n    (--circulating derives it)\n",
               orb_derived_is_circle(d) ? "lambda1" : "rho");
    else if (orb_derived_is_circle(d))
        printf("\n  circulating case (lambda1*2D(U+h) = S^2 on the orbit, S ="
           " r0 + r1 g1 + r2 g1^2 + r3 g1^3\n    + gamma2 (t0 + t1 g1 + t2"
           " g1^2)): %ld equations in %ld unknowns\n",
           (long) d->circ->neqs, (long) d->circ->nvars);
    else
        printf("\n  circulating case (rho*2D(U+h) a square on the orbit: (5)"
               " squared,\n    Pn^2 D^2 W m^3 = rho'^3 Pd^2 F^2): %ld"
               " equations in %ld unknowns\n", (long) d->circ->neqs,
               (long) d->circ->nvars);
}

int orb_cmd_derive(int argc, char ** argv)
{
    const char * file = NULL, * set = NULL, * ansatz = NULL;
    int json = 0, latex = 0, flags = 0, i, bad;
    orb_model_t m;
    orb_ansatz_t a;
    orb_derived_t d;
    orb_err_t err;

    err->msg[0] = '\0';
    for (i = 1; i < argc; i++)
    {
        const char * a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
        {
            usage(stdout);
            return 0;
        }
        else if (strcmp(a, "--json") == 0)
            json = 1;
        else if (strcmp(a, "--latex") == 0)
            latex = 1;
        else if (strcmp(a, "--circulating") == 0)
            flags |= ORB_DERIVE_CIRCULATING;
        else if (strcmp(a, "--model") == 0 || strcmp(a, "--set") == 0
                 || strcmp(a, "--ansatz") == 0)
        {
            const char * x = cli_arg(argc, argv, &i);
            if (x == NULL)
                return 2;
            if (a[2] == 'm')
                file = x;
            else if (a[2] == 's')
                set = x;
            else
                ansatz = x;
        }
        else
        {
            fprintf(stderr, "orbital: derive: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    if (ansatz == NULL)
    {
        fprintf(stderr, "orbital: derive: --ansatz is required\n");
        return 2;
    }
    if (json && latex)
    {
        fprintf(stderr, "orbital: derive: --json and --latex exclude each"
                " other\n");
        return 2;
    }
    orb_model_init(m);
    orb_ansatz_init(a);
    if (orb_ansatz_parse_poly(a, ansatz, err) || cli_model(m, file, NULL)
        || (set != NULL && orb_ansatz_set_list(a, m, set, err))
        || orb_ansatz_bind(a, m, err))
    {
        if (err->msg[0])
            fprintf(stderr, "orbital: %s\n", err->msg);
        orb_ansatz_clear(a);
        orb_model_clear(m);
        return 2;
    }
    bad = orb_derive(d, m, a, flags, err);
    if (bad)
        fprintf(stderr, "orbital: %s\n", err->msg);
    else
    {
        if (json)
            print_json(d, ansatz, m);
        else
            print_text(d, ansatz, m, latex);
        orb_derived_clear(d);
    }
    orb_ansatz_clear(a);
    orb_model_clear(m);
    return bad ? 1 : 0;
}
