/*
    t-solve-singular.c: the branches of random small systems (products of
    random low-degree factors) against the minimal associated primes that
    Singular's minAssGTZ computes.  Singular is a declared test dependency
    (scripts/install-deps.sh): without it this test fails.

    Checked: every branch satisfies every equation exactly; every branch
    lies in some prime (the prime's generators vanish on the branch);
    every prime has exactly one branch of its dimension lying in it, so the
    dimensions of these top branches and of the primes agree as multisets.
    The other branches lie in a prime of larger dimension: special
    branches.  Those the solver marks as in the closure of another
    (limit_of) must be among them; the rest are kept because its
    containment test is only sufficient (counted and printed).

    A branch with several triangular relations may be reducible over Q
    (e.g. x^2 - 3/2 = 0, y^2 - 3/2 = 0 is x = y or x = -y): the solver
    does not factor over algebraic extensions.  A system where such a
    branch lies in no prime is skipped (counted); at least MINCMP of the
    NSYS systems must be compared.
*/
#include <string.h>
#include <unistd.h>
#include "polysys.h"
#include "solve.h"
#include "testutil.h"

#define NSYS 12
#define MINCMP 6
#define MAXP 64
#define MAXG 64

typedef struct
{
    slong dim, ngens;
    fmpq_mpoly_struct gens[MAXG];
}
prime_struct;

/* A random factor: 2-3 terms of degree <= 2 in 2-3 of the n unknowns,
   with a nonconstant term. */
static void rand_factor(fmpq_mpoly_t f, flint_rand_t st, slong n,
                        const fmpq_mpoly_ctx_t ctx)
{
    slong nt = 2 + n_randint(st, 2), k, v[3], i;
    fmpq_mpoly_t t;
    fmpq_mpoly_init(t, ctx);
    for (i = 0; i < 3; i++)
        v[i] = n_randint(st, n);
    do
    {
        fmpq_mpoly_zero(f, ctx);
        for (k = 0; k < nt; k++)
        {
            slong deg = n_randint(st, 3), j;
            fmpq_mpoly_set_si(t, (slong) n_randint(st, 7) - 3, ctx);
            if (fmpq_mpoly_is_zero(t, ctx))
                fmpq_mpoly_one(t, ctx);
            for (j = 0; j < deg; j++)
            {
                fmpq_mpoly_t g;
                fmpq_mpoly_init(g, ctx);
                fmpq_mpoly_gen(g, v[n_randint(st, 3)], ctx);
                fmpq_mpoly_mul(t, t, g, ctx);
                fmpq_mpoly_clear(g, ctx);
            }
            fmpq_mpoly_add(f, f, t, ctx);
        }
    }
    while (fmpq_mpoly_is_fmpq(f, ctx));
    fmpq_mpoly_clear(t, ctx);
}

static void rand_system(orb_polysys_t S, flint_rand_t st)
{
    slong n = 3 + n_randint(st, 4), m = 2 + n_randint(st, 2), i, j, k;
    char * names[6], buf[6][4];
    fmpq_mpoly_t e, f;
    for (i = 0; i < n; i++)
    {
        sprintf(buf[i], "x%ld", (long) i + 1);
        names[i] = buf[i];
    }
    orb_polysys_init(S, n, (const char * const *) names);
    fmpq_mpoly_init(e, S->ctx);
    fmpq_mpoly_init(f, S->ctx);
    for (j = 0; j < m; j++)
    {
        k = 1 + n_randint(st, 3);
        fmpq_mpoly_one(e, S->ctx);
        for (i = 0; i < k; i++)
        {
            rand_factor(f, st, n, S->ctx);
            fmpq_mpoly_mul(e, e, f, S->ctx);
        }
        orb_polysys_add_eq(S, e, "random");
    }
    fmpq_mpoly_clear(e, S->ctx);
    fmpq_mpoly_clear(f, S->ctx);
}

static void write_system(FILE * fp, const orb_polysys_t S, slong k)
{
    slong i;
    fprintf(fp, "ring r%ld = 0, (", (long) k);
    for (i = 0; i < S->nvars; i++)
        fprintf(fp, "%s%s", i ? "," : "", S->names[i]);
    fprintf(fp, "), dp;\nideal I = ");
    for (i = 0; i < S->neqs; i++)
    {
        char * s = fmpq_mpoly_get_str_pretty(S->eqs + i,
                                             (const char **) S->names,
                                             S->ctx);
        fprintf(fp, "%s%s", i ? ", " : "", s);
        flint_free(s);
    }
    fprintf(fp, ";\nlist L = minAssGTZ(I);\nideal P;\nprint(\"SYSTEM %ld\");\n"
            "for (i = 1; i <= size(L); i++)\n{\n  P = L[i];\n"
            "  print(\"PRIME \" + string(dim(std(P))));\n"
            "  for (j = 1; j <= size(P); j++)\n"
            "  { print(\"GEN \" + string(P[j])); }\n}\n", (long) k);
}

static int singular_on_path(void)
{
    return system("command -v Singular > /dev/null 2>&1") == 0;
}

int main(void)
{
    orb_polysys_t S[NSYS];
    prime_struct * P = malloc(sizeof(prime_struct) * MAXP);
    flint_rand_t st;
    char fname[] = "/tmp/t-solve-singular-XXXXXX", cmd[128], line[4096];
    slong k, i, j, np = 0, nbr = 0, nspecial = 0, nprimes = 0;
    FILE * fp;
    int fd, skipped = 0;
    slong nskipped = 0, lspecial = 0, lprimes = 0, llimit = 0, nlimit = 0;
    unsigned long seed = test_seed("t-solve-singular");

    if (!singular_on_path())
        TEST_FAIL("Singular is not on PATH; it is a test dependency "
                  "(install it with scripts/install-deps.sh)");
    flint_randinit(st);
    flint_randseed(st, seed, seed ^ 0x5bd1e995UL);
    for (k = 0; k < NSYS; k++)
        rand_system(S[k], st);

    fd = mkstemp(fname);
    TEST_ASSERT(fd >= 0, "mkstemp");
    fp = fdopen(fd, "w");
    fprintf(fp, "LIB \"primdec.lib\";\nint i; int j;\n");
    for (k = 0; k < NSYS; k++)
    {
        if (k > 0)
            fprintf(fp, "kill r%ld;\n", (long) k - 1);
        write_system(fp, S[k], k);
    }
    fprintf(fp, "print(\"END\");\nquit;\n");
    fclose(fp);
    snprintf(cmd, sizeof(cmd), "Singular -q --no-rc %s", fname);

    fp = popen(cmd, "r");
    TEST_ASSERT(fp != NULL, "cannot run %s", cmd);
    k = -1;
    for (;;)
    {
        int more = (fgets(line, sizeof(line), fp) != NULL);
        line[strcspn(line, "\n")] = '\0';
        if (!more || strncmp(line, "SYSTEM ", 7) == 0
                  || strcmp(line, "END") == 0)
        {
            if (k >= 0)
            {
                /* compare system k with its np primes */
                orb_solve_result_t res;
                slong * top = calloc(np, sizeof(slong));
                orb_solve_result_init(res, S[k]);
                TEST_ASSERT(orb_solve(res, S[k], NULL)
                            == ORB_SOLVE_COMPLETE, "incomplete");
                for (i = 0; i < res->len; i++)
                {
                    orb_branch_struct * b = res->b + i;
                    slong d = orb_branch_dim(b), in = 0, istop = 0;
                    TEST_ASSERT(orb_branch_check(b, S[k]->eqs, S[k]->neqs,
                                                 res->ctx),
                                "system %ld: back-substitution", (long) k);
                    for (j = 0; j < np; j++)
                    {
                        if (P[j].dim < 0 || !orb_branch_check(b, P[j].gens,
                                                P[j].ngens, res->ctx))
                            continue;
                        in = 1;
                        TEST_ASSERT(P[j].dim >= d, "system %ld: branch of "
                                    "dim %ld in a prime of dim %ld",
                                    (long) k, (long) d, (long) P[j].dim);
                        if (P[j].dim == d)
                        {
                            top[j]++;
                            istop = 1;
                        }
                    }
                    if (!in && b->tri->len >= 2)
                    {
                        skipped = 1;
                        break;
                    }
                    if (!in)
                    {
                        orb_solve_result_fprint(stderr, res);
                        TEST_FAIL("system %ld: branch %s in no prime",
                                  (long) k, b->id);
                    }
                    if (b->limit_of[0] != '\0')
                    {
                        TEST_ASSERT(!istop, "system %ld: branch %s, marked "
                                    "in the closure of %s, lies in a prime "
                                    "of its dimension", (long) k, b->id,
                                    b->limit_of);
                        llimit++;
                    }
                    else
                        lspecial += !istop;
                }
                for (j = 0; j < np; j++)
                {
                    if (!skipped && P[j].dim >= 0 && top[j] != 1)
                    {
                        orb_solve_result_fprint(stderr, res);
                        TEST_FAIL("system %ld: prime %ld (dim %ld) has %ld "
                                  "top branches", (long) k, (long) j,
                                  (long) P[j].dim, (long) top[j]);
                    }
                    lprimes += (P[j].dim >= 0);
                    for (i = 0; i < P[j].ngens; i++)
                        fmpq_mpoly_clear(P[j].gens + i, S[k]->ctx);
                }
                if (skipped)
                    nskipped++;
                else
                {
                    nbr += res->len;
                    nspecial += lspecial;
                    nlimit += llimit;
                    nprimes += lprimes;
                }
                lspecial = lprimes = llimit = 0;
                skipped = 0;
                free(top);
                orb_solve_result_clear(res);
            }
            if (!more || strcmp(line, "END") == 0)
                break;
            k = atol(line + 7);
            np = 0;
        }
        else if (strncmp(line, "PRIME ", 6) == 0)
        {
            TEST_ASSERT(k >= 0 && np < MAXP, "Singular output: %s", line);
            P[np].dim = atol(line + 6);
            P[np].ngens = 0;
            np++;
        }
        else if (strncmp(line, "GEN ", 4) == 0)
        {
            prime_struct * q = P + np - 1;
            TEST_ASSERT(np > 0 && q->ngens < MAXG, "Singular: %s", line);
            fmpq_mpoly_init(q->gens + q->ngens, S[k]->ctx);
            if (fmpq_mpoly_set_str_pretty(q->gens + q->ngens, line + 4,
                                          (const char **) S[k]->names,
                                          S[k]->ctx))
                TEST_FAIL("cannot parse Singular's %s", line + 4);
            q->ngens++;
        }
        else if (line[0] != '\0')
            TEST_FAIL("unexpected Singular output: %s", line);
    }
    TEST_ASSERT(pclose(fp) == 0, "Singular failed");
    TEST_ASSERT(k == NSYS - 1, "Singular output stopped at system %ld",
                (long) k);
    unlink(fname);
    TEST_ASSERT(NSYS - nskipped >= MINCMP, "only %ld systems compared",
                (long) (NSYS - nskipped));
    for (k = 0; k < NSYS; k++)
        orb_polysys_clear(S[k]);
    free(P);
    flint_randclear(st);
    printf("t-solve-singular: PASS (%ld systems compared, %ld skipped, "
           "%ld primes, %ld branches, %ld in the closure of another, %ld "
           "other special)\n",
           (long) (NSYS - nskipped), (long) nskipped, (long) nprimes,
           (long) nbr, (long) nlimit, (long) nspecial);
    return 0;
}
