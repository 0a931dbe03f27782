/*
    t-paper-time.c: the comparison of the time solution (21)-(23) at one
    random point (src/compare_time.h).

    The derived G = gamma1dot^2 of the even family is computed a second
    and a third way: through orbital certify's point and Gnum/Gden, and by
    evaluating the unreduced W and lambda1 at rational gamma1 with gamma2
    reduced by polynomial remainder; its gamma1^4 coefficient and 2 W0(0) /
    W0''(0) must come back.  A rate 1.01 times the printed one must be
    found contradicted (the quartic and the closed forms), the printed one
    not.
*/
#include <string.h>
#include "compare_time.h"
#include "certify.h"
#include "testutil.h"

static void print_point(char ** fn, const fmpq * vals, size_t n)
{
    size_t i;
    fflush(stdout);
    fprintf(stderr, "point:");
    for (i = 0; i < n; i++)
    {
        fprintf(stderr, " %s=", fn[i]);
        fmpq_fprint(stderr, vals + i);
    }
    fprintf(stderr, " K23=0\n");
}

/* Sets g to G(q) = gamma2^2 W/lambda1 at gamma1 = q, the unknowns at pt,
   from the unreduced W, lambda1: gamma2 is reduced by the remainder
   modulo gamma2^2 - (s2 - q^2); returns 0 if the gamma2 part vanishes. */
static int g_direct(fmpq_t g, const orb_derived_t d, const fmpq * pt,
                    const fmpq_t s2, const fmpq_t q)
{
    slong nu = d->sys->nvars, i;
    fmpq_poly_struct v[64], * pv[64];
    fmpq_poly_t w, l, m;
    fmpq_t r2, e;
    int bad = 0;
    TEST_ASSERT(nu + 2 <= 64, "too many unknowns");
    for (i = 0; i < nu + 2; i++)
    {
        fmpq_poly_init(v + i);
        pv[i] = v + i;
    }
    for (i = 0; i < nu; i++)
        fmpq_poly_set_fmpq(v + i, pt + i);
    fmpq_poly_set_fmpq(v + nu, q);          /* gamma1 = q */
    fmpq_poly_set_coeff_si(v + nu + 1, 1, 1);   /* gamma2 = x */
    fmpq_poly_init(w);
    fmpq_poly_init(l);
    fmpq_poly_init(m);
    fmpq_init(r2);
    fmpq_init(e);
    fmpq_mpoly_compose_fmpq_poly(w, d->W, pv, d->full_ctx);
    fmpq_mpoly_compose_fmpq_poly(l, d->lambda1, pv, d->full_ctx);
    fmpq_mul(r2, q, q);
    fmpq_sub(r2, s2, r2);                   /* gamma2^2 */
    fmpq_neg(e, r2);
    fmpq_poly_set_fmpq(m, e);
    fmpq_poly_set_coeff_si(m, 2, 1);
    fmpq_poly_rem(w, w, m);
    fmpq_poly_rem(l, l, m);
    if (fmpq_poly_degree(w) > 0 || fmpq_poly_degree(l) > 0)
        bad = 1;
    else
    {
        fmpq_poly_get_coeff_fmpq(g, w, 0);
        fmpq_poly_get_coeff_fmpq(e, l, 0);
        fmpq_mul(g, g, r2);
        fmpq_div(g, g, e);
    }
    for (i = 0; i < nu + 2; i++)
        fmpq_poly_clear(v + i);
    fmpq_poly_clear(w);
    fmpq_poly_clear(l);
    fmpq_poly_clear(m);
    fmpq_clear(r2);
    fmpq_clear(e);
    return bad;
}

int main(void)
{
    ulong seed = test_seed("t-paper-time");
    orb_paper_t p;
    orb_cmp_defs_t D;
    orb_err_t err;
    const orb_paper_entry_struct * fe, * er, * ej;
    char * fn[ORB_NPARAMS];
    fmpq vals[ORB_NPARAMS];
    size_t nf = 0, i;
    orb_rand_t r;
    orb_cmp_time_t T;
    fmpq_t lead, rho, x, y, q, v13;
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b = NULL;
    orb_cert_t c;
    slong j;

    orb_paper_init(p);
    TEST_ASSERT(!orb_paper_read_file(p, "data/paper/conditions.txt"),
                "%s", p->err);
    TEST_ASSERT(!orb_cmp_defs_init(D, p, err), "%s", err->msg);
    fe = orb_paper_find(p, "free");
    er = orb_paper_find(p, "21.rate");
    ej = orb_paper_find(p, "17.J13.alt");
    TEST_ASSERT(fe && er && ej, "entries missing");
    for (i = 0; i < fe->nnames; i++)
        fn[nf++] = fe->names[i];
    fn[nf++] = "A";
    fn[nf++] = "C";
    fn[nf++] = "c";
    for (i = 0; i < nf; i++)
        fmpq_init(vals + i);
    fmpq_init(lead);
    fmpq_init(rho);
    fmpq_init(x);
    fmpq_init(y);
    fmpq_init(q);
    fmpq_init(v13);
    orb_rand_init(r, seed);
    orb_cmp_draw_point(vals, fn, nf, r);
    orb_cmp_time_init(T);
    TEST_ASSERT(!orb_cmp_time_at(T, D, er->rhs, ej->rhs, fn, nf, vals, err),
                "%s", err->msg);
    if (!T->ok)
        print_point(fn, vals, nf);
    TEST_ASSERT(T->ok, "G not of the even form: %s", T->why);
    orb_cmp_time_lead(lead, T);
    orb_cmp_time_rho(rho, T);

    /* second way: certify's point and Gnum/Gden on the same family */
    orb_cmp_model_at(m, fn, vals, nf);
    TEST_ASSERT(!orb_derive_circle(d, m, 0, err), "%s", err->msg);
    orb_solve_result_init(res, d->sys);
    orb_solve(res, d->sys, NULL);
    for (j = 0; j < res->len; j++)
        if (b == NULL || orb_branch_dim(res->b + j) > orb_branch_dim(b))
            b = res->b + j;
    TEST_ASSERT(b != NULL, "no family");
    TEST_ASSERT(!orb_cmp_printed_at(v13, ej->rhs, D, fn, vals, nf),
                "J13 not a number");
    {
        fmpq * fv = _fmpq_vec_init(d->sys->nvars);
        j = orb_polysys_var(d->sys, "J13");
        TEST_ASSERT(j >= 0 && !orb_branch_is_dependent(b, j),
                    "J13 is not free on the family");
        fmpq_set(fv + j, v13);              /* J23 stays 0 */
        orb_cert_init(c);
        c->prec = 128;
        TEST_ASSERT(!orb_cert_point(c, b, d, fv, "t-paper-time")
                    && c->point_ok, "certify: no point");
        _fmpq_vec_clear(fv, d->sys->nvars);
    }
    for (j = 0; j < d->sys->nvars; j++)
        TEST_ASSERT(fmpq_equal(c->point + j, T->val + j),
                    "the value of %s differs from certify's",
                    d->sys->names[j]);
    orb_cert_stmt_motion(c, d);
    TEST_ASSERT(fmpq_poly_degree(c->Gnum) == 4
                && fmpq_poly_degree(c->Gden) == 0, "certify: G of degree"
                " %ld/%ld", (long) fmpq_poly_degree(c->Gnum),
                (long) fmpq_poly_degree(c->Gden));
    fmpq_poly_get_coeff_fmpq(x, c->Gnum, 4);
    fmpq_poly_get_coeff_fmpq(y, c->Gden, 0);
    fmpq_div(x, x, y);
    if (!fmpq_equal(x, lead))
    {
        print_point(fn, vals, nf);
        TEST_FAIL("leading coefficient: compare_time %s, certify %s",
                  fmpq_get_str(NULL, 10, lead), fmpq_get_str(NULL, 10, x));
    }
    /* Gnum = (s2 - g^2)(w0 + w2 g^2): w0/w2 = -Gnum[0]/(s2 Gnum[4]) */
    fmpq_poly_get_coeff_fmpq(x, c->Gnum, 0);
    fmpq_poly_get_coeff_fmpq(y, c->Gnum, 4);
    fmpq_div(x, x, y);
    fmpq_div(x, x, T->s2);
    fmpq_neg(x, x);
    if (!fmpq_equal(x, rho))
    {
        print_point(fn, vals, nf);
        TEST_FAIL("2 W0(0)/W0''(0): compare_time %s, certify %s",
                  fmpq_get_str(NULL, 10, rho), fmpq_get_str(NULL, 10, x));
    }
    /* third way: the unreduced W, lambda1 at five rational gamma1 (G has
       degree 4, so five values fix it) */
    for (j = 0; j < 5; j++)
    {
        fmpq_set_si(q, 2 * j - 3, 7);
        TEST_ASSERT(!g_direct(x, d, c->point, T->s2, q), "gamma2 part");
        fmpq_poly_evaluate_fmpq(y, T->G, q);
        if (!fmpq_equal(x, y))
        {
            print_point(fn, vals, nf);
            TEST_FAIL("G(%ld/7): compare_time %s, direct %s",
                      (long) (2 * j - 3), fmpq_get_str(NULL, 10, y),
                      fmpq_get_str(NULL, 10, x));
        }
    }

    /* the printed rate and a rate 1.01 times it, on every row */
    {
        orb_cmp_time_row_struct R[ORB_CMP_TIME_NROWS];
        int form, k, pair;
        fmpq_t a2, b2;
        char det[300];
        fmpq_init(a2);
        fmpq_init(b2);
        fmpq_add(x, T->ratio, T->s2);
        if (fmpq_sgn(T->ratio) > 0)
        {
            form = 23;                      /* 23.a, 23.b */
            fmpq_set(a2, T->ratio);
            fmpq_set(b2, T->s2);
            k = ORB_TR_ARG23;
        }
        else if (fmpq_sgn(x) > 0)
        {
            form = 21;                      /* sec5.alt1 */
            fmpq_set(a2, T->s2);
            fmpq_neg(b2, T->ratio);
            k = ORB_TR_ARG21_1;
        }
        else
        {
            form = 21;                      /* sec5.alt2 */
            fmpq_neg(a2, T->ratio);
            fmpq_set(b2, T->s2);
            k = ORB_TR_ARG21_2;
        }
        pair = orb_cmp_time_row_pair[k];
        printf("t-paper-time: form (%d), pair %d at", form, pair);
        for (i = 0; i < nf; i++)
        {
            printf(" %s=", fn[i]);
            fmpq_print(vals + i);
        }
        printf("\n");
        TEST_ASSERT(orb_cmp_time_solution(det, sizeof(det), T, form, a2, b2,
                        T->rate, ORB_CMP_TIME_PREC) == ORB_CMP_AGREE,
                    "the printed rate: %s", det);
        memset(R, 0, sizeof(R));
        orb_cmp_time_rows(R, T);
        TEST_ASSERT(R[ORB_TR_RATE21].n[ORB_CMP_AGREE] == 1
                    && R[ORB_TR_A1].n[ORB_CMP_AGREE] == 1
                    && R[k].n[ORB_CMP_AGREE] == 1, "the printed rows");
        fmpq_set_si(y, 101, 100);
        fmpq_mul(T->rate, T->rate, y);
        TEST_ASSERT(orb_cmp_time_solution(det, sizeof(det), T, form, a2, b2,
                        T->rate, ORB_CMP_TIME_PREC) == ORB_CMP_DIFFER,
                    "a rate 1.01 times the printed one not contradicted");
        printf("t-paper-time: rate * 1.01: %s\n", det);
        memset(R, 0, sizeof(R));
        orb_cmp_time_rows(R, T);
        TEST_ASSERT(R[ORB_TR_RATE21].n[ORB_CMP_DIFFER] == 1
                    && R[ORB_TR_RATE23].n[ORB_CMP_DIFFER] == 1
                    && R[k].n[ORB_CMP_DIFFER] == 1
                    && strstr(R[k].detail, "gamma1dot^2 - G") != NULL,
                    "rows with rate * 1.01: %s", R[k].detail);
        /* and a wrong a1/a2 moves the second root */
        fmpq_mul(T->ratio, T->ratio, y);
        memset(R, 0, sizeof(R));
        orb_cmp_time_rows(R, T);
        TEST_ASSERT(R[ORB_TR_A1].n[ORB_CMP_DIFFER] == 1
                    && R[ORB_TR_ALT1B].n[ORB_CMP_DIFFER] == 1
                    && R[ORB_TR_ALT1A].n[ORB_CMP_AGREE] == 1,
                    "rows with a1/a2 * 1.01");
        fmpq_clear(a2);
        fmpq_clear(b2);
    }

    orb_cert_clear(c);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    orb_cmp_time_clear(T);
    fmpq_clear(lead);
    fmpq_clear(rho);
    fmpq_clear(x);
    fmpq_clear(y);
    fmpq_clear(q);
    fmpq_clear(v13);
    for (i = 0; i < nf; i++)
        fmpq_clear(vals + i);
    orb_cmp_defs_clear(D);
    orb_paper_clear(p);
    printf("t-paper-time: PASS\n");
    return 0;
}
