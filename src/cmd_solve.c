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
"usage: orbital solve --ansatz 'gamma3 = P(gamma1)' [--model FILE]\n"
"                     [--set NAME=VALUE,...] [--json] [--samples N]\n"
"                     [--seed S] [--no-direct] [--normalise]\n"
"                     [--time-limit SECONDS]\n"
"                     [--circulating]\n"
"Derives the coefficient system of the ansatz, splits it into branches\n"
"(every family of solutions, special ones included), checks each branch\n"
"by exact back-substitution into the system and into the equations of\n"
"the direct route from (1) (for gamma3 = c), and classifies it by\n"
"sampling: a real motion confirmed by integrating (1), or the reason why\n"
"not.  The ansatz is as for derive (doc/ansatz.md); --set gives values to\n"
"its constants too.\n"
"When A = B (both given, equal) the body frame may be turned about the\n"
"axis of symmetry: --normalise solves modulo that turn, with K23 = 0 (the\n"
"turn by theta = atan2(K23, K13) maps every member onto one with K23 = 0;\n"
"what remains is the turn by pi, which changes the signs of K13, k1, s1,\n"
"J13, and of K23, k2, s2, J23).\n"
"--circulating also solves the perfect-square case of motions that go\n"
"round the whole orbit (doc/ansatz-circle.md, doc/ansatz.md) and lists its\n"
"branches other than S = 0 (where U + h vanishes on the orbit).\n"
"--time-limit stops the solver after that many seconds (checked between\n"
"its steps, so a long step finishes first): the run is then reported\n"
"INCOMPLETE, its unfinished branches listed as open, and the exit status\n"
"is 1.  While it runs, the steps and the open and closed branches are\n"
"shown on stderr once a second when it is a terminal.\n");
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
    "drifts", "not sampled", "no arc"
};

/* Prints the unfinished branch b (a limit was hit) in text or JSON: its
   equations are not solved, so it is neither checked nor classified. */
static void print_open(const orb_branch_t b, int json, int last)
{
    if (json)
        printf("  {\"id\": \"%s\", \"open\": true, \"equations_left\":"
               " %ld, \"relations\": %ld}%s\n", b->id, (long) b->eqs->len,
               (long) b->nrel, last ? "" : ",");
    else
        printf("branch %s: OPEN (the solver stopped before it was solved)\n"
               "  %ld equations left, %ld relations, %ld triangular"
               " relations, %ld conditions\n", b->id, (long) b->eqs->len,
               (long) b->nrel, (long) b->tri->len, (long) b->nz->len);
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
        if (b->limit_of[0] != '\0')
            printf("  in the closure of branch %s: limits of its points "
                   "where a denominator of it vanishes\n", b->limit_of);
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
        for (i = 0; i < b->tri->len; i++)
        {
            char * s = fmpq_mpoly_get_str_pretty(b->tri->p + i,
                                                 (const char **) names,
                                                 S->ctx);
            printf("  %s = 0  (in %s)\n", s, names[b->tri_var[i]]);
            flint_free(s);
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
            printf(cl->near ? "  sample point (rounded: near the branch,"
                   " not on it):" : "  sample point:");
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
    cli_json_str(stdout, cl->reason);
    printf(", \"dimension\": %ld, \"exact_check\": %s, \"direct_check\": %s,"
           " \"closure_of\": ", (long) orb_branch_dim(b),
           exact ? "true" : "false",
           direct < 0 ? "null" : direct ? "true" : "false");
    if (b->limit_of[0] != '\0')
        printf("\"%s\"", b->limit_of);
    else
        printf("null");
    printf(",\n   \"free\": [");
    for (i = 0; i < S->nvars; i++)
        if (!orb_branch_is_dependent(b, i))
        {
            printf(first ? "" : ", ");
            cli_json_str(stdout, names[i]);
            first = 0;
        }
    printf("],\n   \"relations\": {");
    for (i = 0; i < b->nrel; i++)
    {
        char * s = orb_branch_rel_str(b, i, names, S->ctx);
        char * eq = strstr(s, " = ");
        printf(i ? ", " : "");
        cli_json_str(stdout, names[b->rel_var[i]]);
        printf(": ");
        cli_json_str(stdout, eq ? eq + 3 : s);
        free(s);
    }
    printf("},\n   \"triangular\": [");
    for (i = 0; i < b->tri->len; i++)
    {
        char * s = fmpq_mpoly_get_str_pretty(b->tri->p + i,
                                             (const char **) names, S->ctx);
        printf(i ? ", " : "");
        cli_json_str(stdout, s);
        flint_free(s);
    }
    printf("],\n   \"nonzero\": [");
    for (i = 0; i < b->nz->len; i++)
    {
        char * s = fmpq_mpoly_get_str_pretty(b->nz->p + i,
                                             (const char **) names, S->ctx);
        printf(i ? ", " : "");
        cli_json_str(stdout, s);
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
            cli_json_str(stdout, names[k]);
            printf(": ");
            cli_json_str(stdout, s);
            flint_free(s);
        }
        printf("}, \"sample_on_branch\": %s, \"drift\": %.3e",
               cl->near ? "false" : "true", cl->drift);
    }
    printf("}%s\n", last ? "" : ",");
}

/* Solves the circulating system of d and prints its branches: for the
   circle those with S != 0 (S = 0 makes lambda1 W vanish: U + h = 0 on
   the orbit); for the other ansaetze ((5) squared, in the unknowns of the
   generic system) every branch; each classified with the motion started
   both ways (orb_classify_circ), and checked against the direct route
   from (1) for one-way motions (D1, in the unknowns of the generic
   system, or NULL when it failed).  Returns 1 if a branch fails
   back-substitution or the direct route, or the solver did not finish. */
static int circulating_report(const orb_derived_t d, const orb_model_t m,
                              const orb_polysys_struct * D1, slong samples,
                              orb_rand_t r, double tlimit)
{
    orb_solve_result_t res;
    slong i, k, shown = 0;
    int bad = 0, st, sform = d->circ->nvars > d->sys->nvars;

    orb_solve_result_init(res, d->circ);
    st = cli_solve(res, d->circ, tlimit);
    if (sform)
        printf("circulating case (lambda1*2D(U+h) = S^2 on the orbit, motions"
               " round the whole circle):\n");
    else
        printf("circulating case ((5) squared on the orbit, rho*2D(U+h) a"
               " square there; motions round the whole orbit):\n");
    printf("  %ld equations in %ld unknowns, %s: %ld branches\n\n",
           (long) d->circ->neqs, (long) d->circ->nvars,
           orb_solve_status_word(res->status, res->limit),
           (long) res->len);
    bad = (st != ORB_SOLVE_COMPLETE);
    for (i = 0; i < res->len; i++)
    {
        orb_branch_struct * b = res->b + i;
        orb_class_t cl;
        int szero = sform, exact;
        if (b->open)
        {
            print_open(b, 0, 0);
            printf("\n");
            continue;
        }
        /* S = 0: all of r0..r3, t0..t2 vanish on the branch */
        for (k = d->sys->nvars; k < d->circ->nvars && szero; k++)
        {
            slong ri = orb_branch_rel_index(b, k);
            szero = (ri >= 0
                     && fmpq_mpoly_is_zero(b->rel_num->p + ri,
                                           d->circ->ctx));
        }
        exact = orb_branch_check(b, d->circ->eqs, d->circ->neqs,
                                 d->circ->ctx);
        bad |= !exact;
        if (szero)
            continue;
        shown++;
        printf("circulating branch %s, dimension %ld: back-substitution %s\n",
               b->id, (long) orb_branch_dim(b), exact ? "exact" : "FAILS");
        if (D1 != NULL)
        {
            int dr = vfy_direct_on_circ(b, D1, d);
            bad |= !dr;
            printf("  the direct route from (1) for a motion one way,"
                   " (R0 + R2 G)^2 = R1^2 G: %s\n", dr ? "all its equations"
                   " vanish (exact)" : "FAILS: an equation does not vanish");
        }
        orb_class_init(cl, d->circ->nvars);
        orb_classify_circ(cl, b, d, m, samples, r);
        printf("  %s: %s\n", class_name[cl->kind], cl->reason);
        orb_class_clear(cl);
        orb_branch_fprint(stdout, b, (const char * const *) d->circ->names,
                          d->circ->ctx);
        printf("\n");
    }
    if (shown == 0 && sform)
        printf("  no branch with S != 0: no motion round the circle beyond"
               " those of the generic system\n");
    else if (shown == 0)
        printf("  no branch: (5) has no solution on the orbit\n");
    orb_solve_result_clear(res);
    return bad;
}

int orb_cmd_solve(int argc, char ** argv)
{
    const char * file = NULL, * set = NULL, * ansatz = NULL;
    int json = 0, use_direct = 1, normalise = 0, circ = 0, i, bad = 0, st;
    long samples = 40, seed = 1;
    double tlimit = 0;
    orb_model_t m;
    orb_ansatz_t a;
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
        else if (strcmp(a, "--normalise") == 0)
            normalise = 1;
        else if (strcmp(a, "--circulating") == 0)
            circ = 1;
        else if (strcmp(a, "--model") == 0 || strcmp(a, "--set") == 0
                 || strcmp(a, "--ansatz") == 0 || strcmp(a, "--samples") == 0
                 || strcmp(a, "--seed") == 0 || strcmp(a, "--time-limit") == 0)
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
            else if (strcmp(a, "--time-limit") == 0)
            {
                if (cli_seconds(&tlimit, a, x))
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
    orb_ansatz_init(a);
    err->msg[0] = '\0';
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
    if (normalise)
    {
        if (!m->known[ORB_P_A] || !m->known[ORB_P_B]
            || !fmpq_equal(m->value + ORB_P_A, m->value + ORB_P_B))
        {
            fprintf(stderr, "orbital: solve: --normalise needs A = B given"
                    " (--set A=...,B=... with equal values)\n");
            orb_ansatz_clear(a);
            orb_model_clear(m);
            return 2;
        }
        if (m->known[ORB_P_K23] && !fmpq_is_zero(m->value + ORB_P_K23))
        {
            fprintf(stderr, "orbital: solve: --normalise sets K23 = 0, but"
                    " K23 is given as %s\n", m->text[ORB_P_K23]);
            orb_ansatz_clear(a);
            orb_model_clear(m);
            return 2;
        }
        orb_model_set(m, "K23", "0", err);
    }
    if (orb_derive(d, m, a, circ ? ORB_DERIVE_CIRCULATING : 0, err))
    {
        fprintf(stderr, "orbital: %s\n", err->msg);
        orb_ansatz_clear(a);
        orb_model_clear(m);
        return 1;
    }
    orb_solve_result_init(res, d->sys);
    st = cli_solve(res, d->sys, tlimit);
    t1 = now_ms();
    D->nvars = -1;
    if (use_direct)
    {
        char msg[256];
        int fail = vfy_direct_ansatz(D, d->sys->nvars,
                                     (const char * const *) d->sys->names,
                                     m, a, 0, msg, sizeof(msg));
        if (fail)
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
               " %s: %ld branches (%ld in the closure of another, %ld steps,"
               " %ld redundant removed)\n"
               "  derive and solve %.0f ms, direct route %.0f ms\n\n",
               ansatz, m->name, (long) d->sys->neqs, (long) d->sys->nvars,
               orb_solve_status_word(res->status, res->limit),
               (long) res->len, (long) res->nlimit, (long) res->steps,
               (long) res->nredundant,
               t1 - t0, t2 - t1);
    if (!json && d->note != NULL)
        printf("  %s\n\n", d->note);
    if (!json && normalise)
        printf("  modulo the turn about the axis of symmetry (A = B):"
               " normalised by K23 = 0;\n  a member with (K13, K23) is"
               " turned onto it by theta = atan2(K23, K13)\n\n");
    for (i = 0; i < res->len; i++)
    {
        orb_class_t cl;
        int exact, direct = -1;
        if (res->b[i].open)
        {
            print_open(res->b + i, json, i + 1 == res->len);
            if (!json)
                printf("\n");
            continue;
        }
        exact = orb_branch_check(res->b + i, d->sys->eqs, d->sys->neqs,
                                 d->sys->ctx);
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
    if (circ && !json)
    {
        orb_polysys_t D1;
        int have = 0;
        if (use_direct)
        {
            char msg[256];
            have = !vfy_direct_ansatz(D1, d->sys->nvars,
                                      (const char * const *) d->sys->names,
                                      m, a, 1, msg, sizeof(msg));
            if (!have)
            {
                fprintf(stderr, "orbital: the direct route (one way)"
                        " failed: %s\n", msg);
                bad = 1;
            }
        }
        bad |= circulating_report(d, m, have ? D1 : NULL, samples, r,
                                  tlimit);
        if (have)
            orb_polysys_clear(D1);
    }
    if (D->nvars >= 0)
        orb_polysys_clear(D);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);
    return (bad || st != ORB_SOLVE_COMPLETE) ? 1 : 0;
}
