/*
    t-complete-singular.c: completeness of the branches of gamma3 = c
    against Singular's minimal associated primes (minAssGTZ).  Singular is
    a declared test dependency (scripts/install-deps.sh): without it this
    test fails.

    For random rational specialisations of A, B, C and c (seeded; three
    with A = B, three with A != B, and two extra cases with c = 0) the
    coefficient system of orb_derive_circle is solved by orb_solve and
    decomposed by Singular.  Each of these has turned out to be a single
    prime; one extra case, A != B random and c left unknown, has several
    (with a triangular relation in c, and primes with c = 1 or c = -1).
    Primes containing one of the system's recorded nonzero conditions
    (here 1 - c^2; reduce(p, std(P)) == 0 in Singular) are set aside.
    Checked:
    - the solver finishes, and every branch satisfies the system exactly;
    - the dimensions of the branches and of the remaining primes agree as
      multisets;
    - every branch lies in a prime of its own dimension: every generator
      of the prime vanishes exactly at 3 random rational points of the
      branch, and also identically on the branch after substituting its
      relations (branches with triangular relations, which have no
      rational points by construction, by the second test only);
    - distinct branches lie in distinct primes.
    Together these say that the branches are the irreducible components.
    - a branch the solver marks as lying in the closure of another
      (limit_of, shown by an arc) is no component: it lies in the prime
      of that other branch and in none of its own dimension, and it is
      left out of the comparison above.
    With ORBITAL_SEED=2 the c-unknown case (A = 11/16, B = 17/16,
    C = 7/8) has such a branch: dimension 7 (K23 = J12 = 0) in the
    closure of a branch of dimension 8 along K23 -> 0 with J12/K23 fixed
    (both with c^2 + 187/9 = 0).
*/
#include <errno.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "classify.h"
#include "testutil.h"

#define NCASES 9   /* 6 random, 2 with c = 0, 1 with c unknown */
#define NPOINTS 3
#define MAXTRY 200

typedef struct
{
    slong dim;
    int aside;                  /* a nonzero condition lies in it */
    slong ngens, alloc;
    fmpq_mpoly_struct * gens;
    slong branch;               /* the branch lying in it, or -1 */
}
prime_struct;

typedef struct
{
    slong len, alloc;
    prime_struct * p;
    double ms;                  /* minAssGTZ alone, Singular's timer */
}
primes_struct;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

static int singular_on_path(void)
{
    return system("command -v Singular > /dev/null 2>&1") == 0;
}

static void primes_clear(primes_struct * P, const fmpq_mpoly_ctx_t ctx)
{
    slong i, j;
    for (i = 0; i < P->len; i++)
    {
        for (j = 0; j < P->p[i].ngens; j++)
            fmpq_mpoly_clear(P->p[i].gens + j, ctx);
        free(P->p[i].gens);
    }
    free(P->p);
    P->len = P->alloc = 0;
    P->p = NULL;
}

/* Writes the polynomials p[0..n-1] separated by commas (0 if n = 0). */
static void write_polys(FILE * fp, const fmpq_mpoly_struct * p, slong n,
                        const orb_polysys_t S)
{
    slong i;
    if (n == 0)
        fprintf(fp, "0");
    for (i = 0; i < n; i++)
    {
        char * s = fmpq_mpoly_get_str_pretty(p + i,
                                             (const char **) S->names,
                                             S->ctx);
        fprintf(fp, "%s\n  %s", i ? "," : "", s);
        flint_free(s);
    }
}

/* Writes a ring declaration over Q in the unknowns of S. */
static void write_ring(FILE * fp, const orb_polysys_t S, const char * name,
                       const char * ord)
{
    slong i;
    fprintf(fp, "ring %s = 0, (", name);
    for (i = 0; i < S->nvars; i++)
        fprintf(fp, "%s%s", i ? "," : "", S->names[i]);
    fprintf(fp, "), %s;\nshort = 0;\n", ord);
}

/* Writes the Singular input for S: its primes, each with its dimension,
   whether a nonzero condition of S lies in it, and its generators. */
static void write_input(FILE * fp, const orb_polysys_t S)
{
    fprintf(fp, "LIB \"primdec.lib\";\n"
            "system(\"--ticks-per-sec\", 1000);\n");
    write_ring(fp, S, "r", "dp");
    fprintf(fp, "ideal I =");
    write_polys(fp, S->eqs, S->neqs, S);
    fprintf(fp, ";\nideal Z");
    if (S->nnonzero > 0)
    {
        fprintf(fp, " =");
        write_polys(fp, S->nonzero, S->nnonzero, S);
    }
    fprintf(fp, ";\n"
            "int t0 = rtimer;\n"
            "list L = minAssGTZ(I);\n"
            "print(\"TIME \" + string(rtimer - t0));\n");
    /* the primes come out (close to) lex Groebner bases: their standard
       bases for the dimension and the reductions are cheap in lp, where
       in dp one of them has taken 13 s */
    write_ring(fp, S, "rl", "lp");
    fprintf(fp, "list L = imap(r, L);\nideal Z = imap(r, Z);\n"
            "int i; int j; int a; ideal G;\n"
            "for (i = 1; i <= size(L); i++)\n"
            "{\n"
            "  G = std(L[i]);\n"
            "  a = 0;\n"
            "  for (j = 1; j <= ncols(Z); j++)\n"
            "  {\n"
            "    if (Z[j] != 0 && reduce(Z[j], G) == 0) { a = 1; }\n"
            "  }\n"
            "  print(\"PRIME \" + string(dim(G)) + \" \" + string(a));\n"
            "  for (j = 1; j <= ncols(L[i]); j++)\n"
            "  {\n"
            "    print(\"GEN \" + string(L[i][j]));\n"
            "  }\n"
            "}\n"
            "print(\"END\");\nquit;\n");
}

/* Runs Singular on S and sets P to its primes (generators in ctx, whose
   variables are those of S).  *wall_ms is the time of the whole run. */
static void singular_primes(primes_struct * P, double * wall_ms,
                            const orb_polysys_t S, const fmpq_mpoly_ctx_t ctx,
                            const char * label)
{
    char dir[] = "/tmp/t-complete-singular-XXXXXX", path[64], cmd[160];
    char * line = NULL;
    size_t cap = 0;
    ssize_t n;
    FILE * fp;
    int ended = 0, st;
    double t0;

    TEST_ASSERT(mkdtemp(dir) != NULL, "mkdtemp: %s", strerror(errno));
    snprintf(path, sizeof(path), "%s/in.sing", dir);
    fp = fopen(path, "w");
    TEST_ASSERT(fp != NULL, "cannot write %s", path);
    write_input(fp, S);
    TEST_ASSERT(fclose(fp) == 0, "cannot write %s", path);
    snprintf(cmd, sizeof(cmd), "Singular -q --no-warn --no-rc %s 2>&1",
             path);

    P->len = P->alloc = 0;
    P->p = NULL;
    P->ms = -1;
    t0 = now_ms();
    fp = popen(cmd, "r");
    TEST_ASSERT(fp != NULL, "cannot run %s", cmd);
    while ((n = getline(&line, &cap, fp)) >= 0)
    {
        while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r'))
            line[--n] = '\0';
        if (ended || n == 0)
        {
            TEST_ASSERT(n == 0, "%s: Singular output after END: %s", label,
                        line);
        }
        else if (strncmp(line, "TIME ", 5) == 0)
            P->ms = atof(line + 5);
        else if (strncmp(line, "PRIME ", 6) == 0)
        {
            prime_struct * q;
            long dim;
            int aside;
            TEST_ASSERT(sscanf(line + 6, "%ld %d", &dim, &aside) == 2,
                        "%s: Singular output: %s", label, line);
            if (P->len == P->alloc)
            {
                P->alloc = 2 * P->alloc + 4;
                P->p = realloc(P->p, sizeof(prime_struct) * P->alloc);
            }
            q = P->p + P->len++;
            q->dim = dim;
            q->aside = aside;
            q->ngens = q->alloc = 0;
            q->gens = NULL;
            q->branch = -1;
        }
        else if (strncmp(line, "GEN ", 4) == 0)
        {
            prime_struct * q = P->p + P->len - 1;
            TEST_ASSERT(P->len > 0, "%s: generator before prime", label);
            if (q->ngens == q->alloc)
            {
                q->alloc = 2 * q->alloc + 8;
                q->gens = realloc(q->gens,
                                  sizeof(fmpq_mpoly_struct) * q->alloc);
            }
            fmpq_mpoly_init(q->gens + q->ngens, ctx);
            if (fmpq_mpoly_set_str_pretty(q->gens + q->ngens, line + 4,
                                          (const char **) S->names, ctx))
                TEST_FAIL("%s: cannot parse Singular's generator %s", label,
                          line + 4);
            q->ngens++;
        }
        else if (strcmp(line, "END") == 0)
            ended = 1;
        else
            TEST_FAIL("%s: unexpected Singular output: %s", label, line);
    }
    free(line);
    st = pclose(fp);
    *wall_ms = now_ms() - t0;
    TEST_ASSERT(st == 0 && ended, "%s: Singular failed (status %d; input "
                "kept in %s)", label, st, path);
    unlink(path);
    rmdir(dir);
}

/* Checks that the strings of S's equations parse back to the same
   polynomials: the names cannot be misread by the parser. */
static void check_round_trip(const orb_polysys_t S, const char * label)
{
    fmpq_mpoly_t q;
    slong i;
    fmpq_mpoly_init(q, S->ctx);
    for (i = 0; i < S->neqs; i++)
    {
        char * s = fmpq_mpoly_get_str_pretty(S->eqs + i,
                                             (const char **) S->names,
                                             S->ctx);
        TEST_ASSERT(fmpq_mpoly_set_str_pretty(q, s, (const char **) S->names,
                    S->ctx) == 0 && fmpq_mpoly_equal(q, S->eqs + i, S->ctx),
                    "%s: equation %ld does not survive printing", label,
                    (long) i);
        flint_free(s);
    }
    fmpq_mpoly_clear(q, S->ctx);
}

/* Returns 1 if every generator of q vanishes at the point v. */
static int vanishes_at(const prime_struct * q, const fmpq * v,
                       const fmpq_mpoly_ctx_t ctx)
{
    slong n = ctx->zctx->minfo->nvars, i;
    fmpq ** ptr = malloc(sizeof(fmpq *) * n);
    fmpq_t x;
    int zero = 1;
    fmpq_init(x);
    for (i = 0; i < n; i++)
        ptr[i] = (fmpq *) v + i;
    for (i = 0; i < q->ngens && zero; i++)
    {
        TEST_ASSERT(fmpq_mpoly_evaluate_all_fmpq(x, q->gens + i, ptr, ctx),
                    "evaluation failed");
        zero = fmpq_is_zero(x);
    }
    fmpq_clear(x);
    free(ptr);
    return zero;
}

static int cmp_slong(const void * a, const void * b)
{
    slong x = *(const slong *) a, y = *(const slong *) b;
    return (x > y) - (x < y);
}

/* Prints the sorted dimensions d[0..n-1] into buf. */
static void dims_str(char * buf, size_t size, slong * d, slong n)
{
    size_t k = 0;
    slong i;
    qsort(d, n, sizeof(slong), cmp_slong);
    buf[0] = '\0';
    for (i = 0; i < n && k + 24 < size; i++)
        k += snprintf(buf + k, size - k, "%s%ld", i ? "," : "", (long) d[i]);
}

typedef struct
{
    slong nbranches, nlimits, nprimes, naside;
    double derive_ms, solve_ms, sing_ms, sing_wall_ms;
}
case_stats;

/* Compares the branches and the primes of one specialisation: A, B, C
   and c from abcc[0..3], c left unknown if csym is nonzero. */
static void check_case(case_stats * cs, const fmpq * abcc, int csym,
                       orb_rand_t r)
{
    static const char * const pn[4] = { "A", "B", "C", "c" };
    char label[160], bd[256], pd[256];
    orb_model_t m;
    orb_err_t err;
    orb_derived_t d;
    orb_solve_result_t res;
    primes_struct P;
    slong i, j, k, np, nb, *bdim, *pdim, *found;
    char (*in)[256], why[640];
    int ok;
    fmpq * pts;
    double t0;
    size_t len = 0;

    orb_model_init(m);
    for (i = 0; i < 4; i++)
    {
        char * s;
        if (i == 3 && csym)
        {
            len += snprintf(label + len, sizeof(label) - len, ",c unknown");
            break;
        }
        s = fmpq_get_str(NULL, 10, abcc + i);
        TEST_ASSERT(orb_model_set(m, pn[i], s, err) == 0, "%s", err->msg);
        len += snprintf(label + len, sizeof(label) - len, "%s%s=%s",
                        i ? "," : "", pn[i], s);
        flint_free(s);
    }
    t0 = now_ms();
    TEST_ASSERT(orb_derive_circle(d, m, 0, err) == 0, "%s: %s", label,
                err->msg);
    cs->derive_ms = now_ms() - t0;
    check_round_trip(d->sys, label);

    orb_solve_result_init(res, d->sys);
    t0 = now_ms();
    TEST_ASSERT(orb_solve(res, d->sys, NULL) == ORB_SOLVE_COMPLETE,
                "%s: the solver did not finish", label);
    cs->solve_ms = now_ms() - t0;

    singular_primes(&P, &cs->sing_wall_ms, d->sys, res->ctx, label);
    cs->sing_ms = P.ms;

    /* dimensions as multisets; primes of dimension -1 (the unit ideal:
       no solution) and those set aside do not count */
    bdim = malloc(sizeof(slong) * (res->len + 1));
    pdim = malloc(sizeof(slong) * (P.len + 1));
    for (i = nb = 0; i < res->len; i++)
    {
        TEST_ASSERT(!res->b[i].open, "%s: open branch", label);
        if (res->b[i].limit_of[0] == '\0')
            bdim[nb++] = orb_branch_dim(res->b + i);
    }
    cs->naside = 0;
    for (j = np = 0; j < P.len; j++)
    {
        if (P.p[j].dim < 0)
            continue;
        if (P.p[j].aside)
            cs->naside++;
        else
            pdim[np++] = P.p[j].dim;
    }
    cs->nbranches = nb;
    cs->nlimits = res->len - nb;
    cs->nprimes = np;
    dims_str(bd, sizeof(bd), bdim, nb);
    dims_str(pd, sizeof(pd), pdim, np);
    printf("t-complete-singular: %s: %ld equations in %ld unknowns; %ld "
           "branches (dims %s) and %ld in the closure of another, %ld primes"
           " (dims %s, %ld set aside); "
           "derive %.0f ms, solve %.0f ms; Singular %.0f ms (minAssGTZ "
           "%.0f ms)\n", label, (long) d->sys->neqs, (long) d->sys->nvars,
           (long) nb, bd, (long) (res->len - nb), (long) np, pd,
           (long) cs->naside,
           cs->derive_ms, cs->solve_ms, cs->sing_wall_ms, cs->sing_ms);
    /* where each branch lies: found[i], the prime of its dimension, and
       in[i], the text of every prime containing it */
    pts = _fmpq_vec_init(NPOINTS * res->ctx->zctx->minfo->nvars);
    found = malloc(sizeof(slong) * (res->len + 1));
    in = malloc(sizeof(*in) * (res->len + 1));
    for (i = 0; i < res->len; i++)
    {
        orb_branch_struct * b = res->b + i;
        slong nv = res->ctx->zctx->minfo->nvars, dim = orb_branch_dim(b);
        int rational = (b->tri->len == 0);
        size_t w = 0;

        TEST_ASSERT(orb_branch_check(b, d->sys->eqs, d->sys->neqs,
                    res->ctx), "%s: branch %s fails back-substitution",
                    label, b->id);
        for (k = 0; rational && k < NPOINTS; k++)
        {
            int t, rc = 1;
            for (t = 0; t < MAXTRY && rc != 0; t++)
                rc = orb_branch_point(pts + k * nv, NULL, b,
                                      (const char * const *) res->names,
                                      res->ctx, r);
            TEST_ASSERT(rc == 0, "%s: branch %s: no point in %d tries",
                        label, b->id, MAXTRY);
        }
        found[i] = -1;
        snprintf(in[i], sizeof(in[i]), "none");
        for (j = 0; j < P.len; j++)
        {
            prime_struct * q = P.p + j;
            int at = 1, exact;
            if (q->dim < 0 || q->aside)
                continue;
            for (k = 0; rational && k < NPOINTS && at; k++)
                at = vanishes_at(q, pts + k * nv, res->ctx);
            exact = orb_branch_check(b, q->gens, q->ngens, res->ctx);
            if (rational && at != exact)
                TEST_FAIL("%s: branch %s, prime %ld: the point test (%d) and"
                          " the identity test (%d) disagree", label, b->id,
                          (long) j, at, exact);
            if (!exact)
                continue;
            if (w < sizeof(in[i]))
                w += snprintf(in[i] + w, sizeof(in[i]) - w, "%s%ld (dim %ld)",
                              w ? ", " : "", (long) j, (long) q->dim);
            if (q->dim != dim)
                continue;
            if (found[i] >= 0)
                TEST_FAIL("%s: branch %s lies in primes %ld and %ld, both "
                          "of dimension %ld", label, b->id, (long) found[i],
                          (long) j, (long) dim);
            found[i] = j;
        }
    }

    /* the comparison: equal dimensions, and a one-to-one correspondence
       of branches and primes of the same dimension by containment */
    ok = (nb == np && memcmp(bdim, pdim, sizeof(slong) * np) == 0);
    if (!ok)
        snprintf(why, sizeof(why), "branch dimensions {%s} differ from those "
                 "of the primes {%s}", bd, pd);
    for (i = 0; i < res->len && ok; i++)
    {
        if (res->b[i].limit_of[0] != '\0')
            continue;
        if (found[i] < 0)
        {
            ok = 0;
            snprintf(why, sizeof(why), "branch %s (dim %ld) lies in no prime "
                     "of its dimension", res->b[i].id,
                     (long) orb_branch_dim(res->b + i));
        }
        else if (P.p[found[i]].branch >= 0)
        {
            ok = 0;
            snprintf(why, sizeof(why), "branches %s and %s lie in the same "
                     "prime %ld", res->b[P.p[found[i]].branch].id,
                     res->b[i].id, (long) found[i]);
        }
        else
            P.p[found[i]].branch = i;
    }
    /* a branch marked as in the closure of Y lies in the prime of Y, and
       in none of its own dimension */
    for (i = 0; i < res->len && ok; i++)
    {
        const orb_branch_struct * b = res->b + i;
        slong y = -1;
        if (b->limit_of[0] == '\0')
            continue;
        for (j = 0; j < res->len; j++)
            if (strcmp(res->b[j].id, b->limit_of) == 0)
                y = j;
        if (found[i] >= 0 || y < 0 || found[y] < 0
                || !orb_branch_check(b, P.p[found[y]].gens,
                                     P.p[found[y]].ngens, res->ctx))
        {
            ok = 0;
            snprintf(why, sizeof(why), "branch %s, marked in the closure of "
                     "%s, does not lie in its prime alone", b->id,
                     b->limit_of);
        }
    }
    if (!ok)
    {
        orb_solve_result_fprint(stderr, res);
        for (j = 0; j < P.len; j++)
            fprintf(stderr, "prime %ld: dim %ld%s, %ld generators\n",
                    (long) j, (long) P.p[j].dim, P.p[j].aside
                    ? " (set aside)" : "", (long) P.p[j].ngens);
        for (i = 0; i < res->len; i++)
            fprintf(stderr, "branch %s (dim %ld) lies in the primes: %s\n",
                    res->b[i].id, (long) orb_branch_dim(res->b + i), in[i]);
        TEST_FAIL("%s: %s", label, why);
    }

    free(found);
    free(in);
    _fmpq_vec_clear(pts, NPOINTS * res->ctx->zctx->minfo->nvars);
    free(bdim);
    free(pdim);
    primes_clear(&P, res->ctx);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
}

/* x random in [1/2, 2], a multiple of 1/16. */
static void rand_moment(fmpq_t x, orb_rand_t r)
{
    orb_rand_fmpq(x, r, 1, 4, 24, 1);
    fmpq_div_2exp(x, x, 1);
}

int main(void)
{
    ulong seed = test_seed("t-complete-singular");
    orb_rand_t r;
    fmpq * v = _fmpq_vec_init(4);
    fmpq_t lim;
    case_stats cs, tot;
    int k, neq = 0, nne = 0;

    if (!singular_on_path())
        TEST_FAIL("Singular is not on PATH; it is a test dependency of "
                  "t-complete-singular (install it with "
                  "scripts/install-deps.sh, Debian package singular)");
    orb_rand_init(r, seed);
    fmpq_init(lim);
    fmpq_set_si(lim, 9, 10);
    memset(&tot, 0, sizeof(tot));
    for (k = 0; k < NCASES; k++)
    {
        /* even cases A = B, odd ones A != B; cases 6 and 7 have c = 0,
           case 8 (A != B) leaves c unknown */
        int csym = (k == 8);
        rand_moment(v + 0, r);
        if (k % 2 == 0 && !csym)
            fmpq_set(v + 1, v + 0);
        else
            do
                rand_moment(v + 1, r);
            while (fmpq_equal(v + 1, v + 0));
        rand_moment(v + 2, r);
        if (k == 6 || k == 7 || csym)
            fmpq_zero(v + 3);
        else
        {
            /* c in (-9/10, 9/10), nonzero, a multiple of 1/50 */
            fmpq_t a;
            fmpq_init(a);
            do
            {
                orb_rand_fmpq(v + 3, r, -9, 9, 90, 1);
                fmpq_set_si(a, 1, 10);
                fmpq_mul(v + 3, v + 3, a);
                fmpq_abs(a, v + 3);
            }
            while (fmpq_cmp(a, lim) >= 0);
            fmpq_clear(a);
        }
        if (fmpq_equal(v + 0, v + 1))
            neq++;
        else
            nne++;
        check_case(&cs, v, csym, r);
        tot.nbranches += cs.nbranches;
        tot.nprimes += cs.nprimes;
        tot.nlimits += cs.nlimits;
        tot.naside += cs.naside;
        tot.derive_ms += cs.derive_ms;
        tot.solve_ms += cs.solve_ms;
        tot.sing_wall_ms += cs.sing_wall_ms;
    }
    TEST_ASSERT(neq >= 2 && nne >= 2, "cases: %d with A = B, %d with A != B",
                neq, nne);
    fmpq_clear(lim);
    _fmpq_vec_clear(v, 4);
    printf("t-complete-singular: PASS (%d cases, %d with A = B; "
           "%ld branches = %ld primes, %ld set aside; %ld branches in the "
           "closure of another; derive %.0f ms, solve "
           "%.0f ms, Singular %.0f ms)\n", NCASES, neq, (long) tot.nbranches,
           (long) tot.nprimes, (long) tot.naside, (long) tot.nlimits,
           tot.derive_ms,
           tot.solve_ms, tot.sing_wall_ms);
    return 0;
}
