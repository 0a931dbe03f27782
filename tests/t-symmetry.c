/*
    t-symmetry.c: the branch lists of the solver are invariant under the
    proven symmetries of their systems (system_sym.h), an independent
    check of completeness: the image of every branch must lie in a branch
    of the list of the same dimension, and the images of distinct
    branches in distinct branches.

    The symmetries themselves are checked too: with every parameter but
    A, B, C symbolic all 8 products of a turn by pi about an axis and time
    reversal are proven symmetries of each system; a given value that a
    symmetry would change in sign (c = 1/3 under the turns about axes 1
    and 2, k3 = 1 under time reversal alone) removes it.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <string.h>
#include "system_sym.h"
#include "testutil.h"

static slong ncases = 0, nimages = 0;

/* Solves the system of (model, ansatz, set), checks the number of proven
   symmetries and the invariance of the branch list under them. */
static void check(const char * model, const char * ansatz, const char * set,
                  int circ, slong nsym)
{
    orb_model_t m;
    orb_ansatz_t a;
    orb_derived_t d;
    orb_err_t err;
    orb_solve_result_t res;
    orb_sym_t G;
    const orb_polysys_struct * S;
    slong s, i, j;
    char label[256];

    snprintf(label, sizeof(label), "%s, %s%s, set %s", model, ansatz,
             circ ? " (circulating)" : "", set ? set : "-");
    orb_model_init(m);
    orb_ansatz_init(a);
    TEST_ASSERT(orb_model_read_file(m, model, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_ansatz_parse_poly(a, ansatz, err) == 0, "%s", err->msg);
    if (set != NULL)
        TEST_ASSERT(orb_ansatz_set_list(a, m, set, err) == 0, "%s",
                    err->msg);
    TEST_ASSERT(orb_derive(d, m, a, circ ? ORB_DERIVE_CIRCULATING : 0, err)
                == 0, "%s: %s", label, err->msg);
    S = circ ? d->circ : d->sys;
    orb_solve_result_init(res, S);
    TEST_ASSERT(orb_solve(res, S, NULL) == ORB_SOLVE_COMPLETE,
                "%s: solve incomplete", label);
    orb_sym_init(G, d, m, S);
    if (G->n != nsym)
    {
        for (s = 0; s < G->n; s++)
            fprintf(stderr, "symmetry %ld: %s\n", (long) s, G->name[s]);
        TEST_FAIL("%s: %ld proven symmetries, expected %ld", label,
                  (long) G->n, (long) nsym);
    }
    for (s = 1; s < G->n; s++)
    {
        slong * hit = calloc(res->len + 1, sizeof(slong));
        for (i = 0; i < res->len; i++)
        {
            orb_branch_t im;
            slong found = -1;
            orb_branch_init(im, S->nvars);
            orb_branch_sign_image(im, res->b + i, G->eps[s], res->ctx);
            TEST_ASSERT(orb_branch_check(im, S->eqs, S->neqs, res->ctx),
                        "%s: the image of branch %s by %s does not solve"
                        " the system", label, res->b[i].id, G->name[s]);
            for (j = 0; j < res->len && found < 0; j++)
                if (orb_branch_dim(res->b + j) == orb_branch_dim(res->b + i)
                    && orb_branch_contained(im, res->b + j,
                                            ORB_CONTAIN_CLOSURE, res->ctx))
                    found = j;
            if (found < 0)
            {
                orb_solve_result_fprint(stderr, res);
                TEST_FAIL("%s: the image of branch %s by %s lies in no "
                          "branch of its dimension", label, res->b[i].id,
                          G->name[s]);
            }
            TEST_ASSERT(hit[found]++ == 0, "%s: two branches map into %s"
                        " by %s", label, res->b[found].id, G->name[s]);
            nimages++;
            orb_branch_clear(im, res->ctx);
        }
        free(hit);
    }
    printf("t-symmetry: %s: %ld branches, %ld proven symmetries, the list"
           " invariant\n", label, (long) res->len, (long) G->n);
    ncases++;
    orb_sym_clear(G);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);
}

int main(void)
{
    const char * heavy = "data/models/heavy-gyrostat.model";
    const char * fluid = "data/models/fluid.model";

    check(heavy, "gamma3 = c", "A=1,B=2,C=5/2", 0, 8);
    check(heavy, "gamma3 = c0 + c1*gamma1", "A=1,B=1,C=1", 0, 8);
    check(heavy, "gamma3 = c0/(1 + d*gamma1)", "A=1,B=1,C=17/10", 0, 8);
    check(heavy, "gamma3^2 = a0 + a1*gamma1",
          "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0", 0, 8);
    check(fluid, "gamma3 = c", "A=11/16,B=17/16,C=7/8", 0, 8);
    /* relations reduced modulo triangular ones of degree 12 in c0 */
    check(fluid, "gamma3 = c0 + c1*gamma1", "A=1,B=5/4,C=17/10", 0, 8);
    /* c = 1/3 keeps only the turn about axis 3 (and time reversal) */
    check(fluid, "gamma3 = 1/3", "A=1,B=1,C=17/10", 0, 4);
    /* k3 = 1 (k3 -> tau r3 k3) keeps the turn about axis 3 and time
       reversal combined with the turns about axes 1 and 2 */
    check(heavy, "gamma3 = c", "A=1,B=1,C=17/10,k3=1", 0, 4);
    printf("t-symmetry: PASS (%ld systems, %ld branch images)\n",
           (long) ncases, (long) nimages);
    return 0;
}
