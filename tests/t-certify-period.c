/*
    t-certify-period.c: the certified period against the motion itself.
    The certificate's period T of gamma1(t) (statement 5, from the roots of
    the quartic and K(m)) is compared with the return time of gamma1 in a
    motion of (1) integrated by verify/ from the same point: they must
    agree to 1e-9.
*/
#include <math.h>
#include <string.h>
#include "certify.h"
#include "branch_find.h"
#include "classify.h"
#include "testutil.h"

static const char * set = "K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,"
                          "J23=0,J33=1/3,f=1/2,h=2";

int main(void)
{
    orb_model_t m, m2;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b;
    orb_cert_t c;
    vfy_system_t sys;
    vfy_stats_t stats;
    orb_err_t err;
    fmpq * vals;
    int * given;
    double T = 0.0, y0[6], y[6], dy[6], t, prev, g;
    double * ts, * ys;
    slong i, n = 4000;
    int found = 0, it;

    TEST_ASSERT(orb_branch_find(m, d, res, &b, NULL, "A=1,B=1,C=17/10",
                                "gamma3 = 1/3", "4bcc03c18ef06ea0", "t")
                == 0, "branch not found");
    vals = _fmpq_vec_init(d->sys->nvars + 1);
    given = calloc(d->sys->nvars + 1, sizeof(int));
    orb_cert_init(c);
    c->in.branch = "4bcc03c18ef06ea0";
    c->in.fix = "A=1,B=1,C=17/10";
    c->in.ansatz = "gamma3 = 1/3";
    c->in.set = set;
    c->in.digits = 30;
    TEST_ASSERT(orb_branch_values(vals, given, set, d->sys, b, "t") == 0,
                "values");
    TEST_ASSERT(orb_cert_point(c, b, d, vals, "t") == 0, "point");
    orb_certify(c, m, d, b);
    TEST_ASSERT(c->st[4].status == 0, "statement 5 not proven: %s",
                c->st[4].reason);
    for (i = 0; i < c->st[4].nballs; i++)
        if (strcmp(c->st[4].balls[i].name, "T") == 0)
        {
            T = arf_get_d(arb_midref(c->st[4].balls[i].ball), ARF_RND_NEAR);
            found = 1;
        }
    TEST_ASSERT(found, "no ball T in statement 5");

    /* the motion from gamma1 = 0, gamma2 > 0, gamma1dot > 0 */
    orb_model_init(m2);
    orb_model_set_point(m2, m, d, c->point);
    vfy_system_init(sys);
    TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s", err->msg);
    TEST_ASSERT(vfy_circle_state(y0, sys, 1.0 / 3, 0.0, 1, 1,
                fmpq_get_d(m2->value + ORB_P_F),
                fmpq_get_d(m2->value + ORB_P_H)) == 0, "no state");
    ts = malloc(sizeof(double) * n);
    ys = malloc(sizeof(double) * 6 * n);
    for (i = 0; i < n; i++)
        ts[i] = 1.5 * T * (i + 1) / n;
    TEST_ASSERT(vfy_ode_d(ys, sys, y0, ts, n, 1e-15, stats) == 0, "ode");
    /* first time gamma1 crosses 0 upwards again with gamma2 > 0 */
    t = -1.0;
    prev = y0[0];
    for (i = 1; i < n && t < 0; i++)
    {
        g = ys[6 * i];
        if (prev < 0 && g >= 0 && ys[6 * i + 1] > 0)
            t = ts[i - 1] + (ts[i] - ts[i - 1]) * (-prev) / (g - prev);
        prev = g;
    }
    TEST_ASSERT(t > 0, "gamma1 does not return");
    /* Newton steps on gamma1(t) = 0 */
    for (it = 0; it < 3; it++)
    {
        TEST_ASSERT(vfy_ode_d(y, sys, y0, &t, 1, 1e-15, stats) == 0, "ode");
        vfy_rhs_d(dy, sys, y);
        t -= y[0] / dy[0];
    }
    printf("t-certify-period: certified T = %.15f, return time of gamma1"
           " in (1) = %.15f, difference %.1e\n", T, t, fabs(t - T));
    TEST_ASSERT(fabs(t - T) <= 1e-9, "the period disagrees");
    free(ts);
    free(ys);
    vfy_system_clear(sys);
    orb_model_clear(m2);
    orb_cert_clear(c);
    _fmpq_vec_clear(vals, d->sys->nvars + 1);
    free(given);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    printf("t-certify-period: all checks pass\n");
    return 0;
}
