/* cmd_equation.c: the equation job, printing (5)-(6) for a model. */
#include <stdlib.h>
#include <string.h>
#include "cli.h"

static void usage(FILE * fp)
{
    fprintf(fp,
"usage: orbital equation [--model FILE] [--set NAME=VALUE,...]\n"
"                        [--format text|latex|c|canonical] [--printed-U]\n"
"Prints the terms of the orbital equation (5), the radicand of its square\n"
"root, and the quantities of (6), for the model (default: the paper's\n"
"fluid model (10), all parameters symbolic).  (5) reads\n"
"  term1 + ... + term7 + sigma*sqrt(radicand)*radical_factor = 0,\n"
"sigma the sign of gamma2*gamma1dot.  --format canonical prints each\n"
"rational quantity expanded, in a form that depends on its value only.\n");
}

#define FORMAT_CANONICAL (-1)

/* Prints "name = expr" in format fmt; returns 1 on failure. */
static int show(const char * name, const sym_expr e, int fmt)
{
    char * s;
    if (fmt == FORMAT_CANONICAL)
    {
        orb_err_t err;
        if (orb_get_str_canonical(&s, e, err))
        {
            fprintf(stderr, "orbital: printing %s: %s\n", name, err->msg);
            return 1;
        }
        printf("%s = %s\n", name, s);
        free(s);
        return 0;
    }
    if (sym_get_str(&s, e, fmt) != SYM_OK)
    {
        fprintf(stderr, "orbital: printing %s: %s\n", name,
                sym_last_error());
        return 1;
    }
    printf("%s = %s\n", name, s);
    sym_str_free(s);
    return 0;
}

int orb_cmd_equation(int argc, char ** argv)
{
    const char * file = NULL, * set = NULL;
    int fmt = SYM_FORMAT_TEXT, u_kind = ORB_U_ROUTH, i, bad = 0;
    orb_model_t m;
    orb_orbital_t eq;
    orb_err_t err;
    char name[32];

    for (i = 1; i < argc; i++)
    {
        const char * a = argv[i], * x;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
        {
            usage(stdout);
            return 0;
        }
        else if (strcmp(a, "--printed-U") == 0)
            u_kind = ORB_U_PRINTED;
        else if (strcmp(a, "--model") == 0 || strcmp(a, "--set") == 0
                 || strcmp(a, "--format") == 0)
        {
            if ((x = cli_arg(argc, argv, &i)) == NULL)
                return 2;
            if (a[2] == 'm')
                file = x;
            else if (a[2] == 's')
                set = x;
            else if (strcmp(x, "text") == 0)
                fmt = SYM_FORMAT_TEXT;
            else if (strcmp(x, "latex") == 0)
                fmt = SYM_FORMAT_LATEX;
            else if (strcmp(x, "c") == 0)
                fmt = SYM_FORMAT_C;
            else if (strcmp(x, "canonical") == 0)
                fmt = FORMAT_CANONICAL;
            else
            {
                fprintf(stderr, "orbital: --format: expected text, latex"
                        " or c, not '%s'\n", x);
                return 2;
            }
        }
        else
        {
            fprintf(stderr, "orbital: equation: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    orb_model_init(m);
    if (cli_model(m, file, set))
    {
        orb_model_clear(m);
        return 2;
    }
    if (orb_orbital_build(eq, m, u_kind, err))
    {
        fprintf(stderr, "orbital: %s\n", err->msg);
        orb_model_clear(m);
        return 1;
    }
    printf("# orbital equation (5) for model %s\n", m->name);
    printf("# (5): term1 + ... + term7 + sigma*sqrt(radicand)*radical_factor"
           " = 0,\n#      sigma = sign(gamma2*gamma1dot)\n");
    for (i = 0; i < ORB_NTERMS - 1 && !bad; i++)
    {
        snprintf(name, sizeof(name), "term%d", i + 1);
        bad = show(name, eq->term[i], fmt);
    }
    bad = bad || show("radicand", eq->radicand, fmt)
              || show("radical_factor", eq->radical_factor, fmt)
              || show("D", eq->D, fmt) || show("U", eq->U, fmt)
              || show("rho", eq->rho, fmt)
              || show("lambda", eq->lambda, fmt);
    orb_orbital_clear(eq);
    orb_model_clear(m);
    return bad;
}
