/* branch_find.c: a branch by id, and its free values (branch_find.h). */
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "branch_find.h"

int orb_branch_find(orb_model_t m, orb_derived_t d, orb_solve_result_t res,
                    const orb_branch_struct ** b, const char * file,
                    const char * fix, const char * ansatz, const char * id,
                    const char * job)
{
    return orb_branch_find_sys(m, d, res, b, file, fix, ansatz, id, 0, job);
}

int orb_branch_find_sys(orb_model_t m, orb_derived_t d,
                        orb_solve_result_t res, const orb_branch_struct ** b,
                        const char * file, const char * fix,
                        const char * ansatz, const char * id,
                        int circulating, const char * job)
{
    orb_err_t err;
    orb_ansatz_t a;
    slong j;

    err->msg[0] = '\0';
    *b = NULL;
    orb_model_init(m);
    orb_ansatz_init(a);
    /* any ansatz of derive: its constants may be fixed like parameters */
    if (orb_ansatz_parse_poly(a, ansatz != NULL ? ansatz : "gamma3 = c", err)
        || cli_model(m, file, NULL)
        || (fix != NULL && orb_ansatz_set_list(a, m, fix, err))
        || orb_ansatz_bind(a, m, err))
    {
        if (err->msg[0])
            fprintf(stderr, "orbital: %s\n", err->msg);
        orb_ansatz_clear(a);
        orb_model_clear(m);
        return 2;
    }
    if (m->nextra > 0)
    {
        /* certificates and emitted code speak of the 24 parameters */
        fprintf(stderr, "orbital: %s: %s declares parameters of its own"
                " (%s%s): %s covers models in the 24 parameters only; use"
                " derive, solve or explore\n", file ? file : "the model",
                m->name, m->extra[0], m->nextra > 1 ? ", ..." : "", job);
        orb_ansatz_clear(a);
        orb_model_clear(m);
        return 2;
    }
    if (orb_derive(d, m, a, circulating ? ORB_DERIVE_CIRCULATING : 0, err))
    {
        fprintf(stderr, "orbital: %s\n", err->msg);
        orb_ansatz_clear(a);
        orb_model_clear(m);
        return 1;
    }
    orb_ansatz_clear(a);
    if (circulating && orb_derived_use_circulating(d))
    {
        fprintf(stderr, "orbital: %s: --circulating: the circulating system"
                " has no equations\n", job);
        orb_derived_clear(d);
        orb_model_clear(m);
        return 2;
    }
    orb_solve_result_init(res, d->sys);
    orb_solve(res, d->sys, NULL);
    for (j = 0; j < res->len && *b == NULL; j++)
        if (strcmp(res->b[j].id, id) == 0)
            *b = res->b + j;
    if (*b == NULL)
    {
        fprintf(stderr, "orbital: %s: no branch %s for this ansatz and"
                " model (orbital solve lists the ids)\n", job, id);
        orb_solve_result_clear(res);
        orb_derived_clear(d);
        orb_model_clear(m);
        return 2;
    }
    return 0;
}

void orb_model_declare_constants(orb_model_t m, const orb_polysys_t S)
{
    slong i;
    for (i = 0; i < S->nvars; i++)
        if (orb_model_param_find(m, S->names[i]) < 0)
        {
            orb_err_t err;
            orb_model_declare(m, S->names[i], err);
        }
}

int orb_branch_values(fmpq * vals, int * given, const char * list,
                      const orb_polysys_t S, const orb_branch_t b,
                      const char * job)
{
    orb_model_t tmp;
    orb_err_t err;
    slong i, k;
    int bad = 0;
    orb_model_init(tmp);
    orb_model_declare_constants(tmp, S);
    if (orb_model_set_list(tmp, list, err))
    {
        fprintf(stderr, "orbital: %s\n", err->msg);
        orb_model_clear(tmp);
        return 1;
    }
    for (k = 0; k < orb_model_nparams(tmp) && !bad; k++)
    {
        const char * nm = orb_model_param_name(tmp, k);
        if (!tmp->known[k])
            continue;
        i = orb_polysys_var(S, nm);
        if (i < 0)
        {
            fprintf(stderr, "orbital: %s: %s is not an unknown of this"
                    " system (it was fixed before solving)\n", job, nm);
            bad = 1;
        }
        else if (orb_branch_is_dependent(b, i))
        {
            fprintf(stderr, "orbital: %s: %s is a dependent unknown of"
                    " branch %s; give values to its free unknowns only\n",
                    job, nm, b->id);
            bad = 1;
        }
        else
        {
            fmpq_set(vals + i, tmp->value + k);
            given[i] = 1;
        }
    }
    orb_model_clear(tmp);
    for (i = 0; i < S->nvars && !bad; i++)
        if (!orb_branch_is_dependent(b, i) && !given[i])
        {
            fprintf(stderr, "orbital: %s: missing a value for the free"
                    " unknown %s\n", job, S->names[i]);
            bad = 1;
        }
    return bad;
}
