/*
    t-certify-circle-plane.c: certificates on the circle gamma3 = c where
    the circle's own forms do not apply (orb_cert_circle_forms), so that
    statements 4 to 6 take the forms of the plane gamma3 = c + 0 gamma1:
    the fluid model with A = 1, B = 5/4, C = 17/10 (lambda1 not constant
    on the circle), its genuine branch 94b59354b5606334 (c = 0, K23 != 0).
    - With s2, J12 != 0, 2D(U + h) is odd in gamma2: all six statements
      proven, the period T against the time (1) takes for gamma1 to come
      back, moving the same way (within 1e-9; T moved by 1e-6 of itself
      fails), and the round trip through recheck.
    - With s2 = J12 = 0 it is even, lambda1 still not constant: the same.
    - The circle's forms, where they apply, in t-certify.c.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "branch_find.h"
#include "certify.h"
#include "classify.h"
#include "recheck.h"
#include "testutil.h"
#include "testorbit.h"

static const char * fix = "A=1,B=5/4,C=17/10";
static const char * ansatz = "gamma3 = c";
static const char * id = "94b59354b5606334";

/* Certifies the branch at set, checks all six statements, T against (1)
   and recheck; returns T. */
static double check_point(const orb_model_t m, const orb_derived_t d,
                          const orb_branch_t b, const char * set)
{
    orb_cert_t c;
    orb_model_t m2;
    vfy_system_t sys;
    orb_err_t err;
    orb_curve_struct cv;
    fmpq * gq = _fmpq_vec_init(ORB_ORBIT_NCOEFFS(d));
    double * gc = malloc(sizeof(double) * ORB_ORBIT_NCOEFFS(d)), T, t;
    const arb_struct * Tb;
    char path[64];
    FILE * out;
    int k;

    orb_cert_init(c);
    c->in.branch = id;
    c->in.fix = fix;
    c->in.ansatz = ansatz;
    c->in.set = set;
    c->in.digits = 30;
    TEST_ASSERT(orb_cert_point_from_inputs(c, b, d, "t") == 0, "%s", set);
    orb_certify(c, m, d, b);
    TEST_ASSERT(c->circle_plane, "%s: the circle's forms used", set);
    for (k = 0; k < ORB_CERT_NSTMT; k++)
        TEST_ASSERT(c->st[k].status == ORB_CERT_PROVEN, "%s: statement %d:"
                    " %s", set, k + 1, c->st[k].reason);
    Tb = orb_cert_find_ball(c, 4, "T");
    TEST_ASSERT(Tb != NULL, "no T");
    T = arf_get_d(arb_midref(Tb), ARF_RND_NEAR);
    orb_model_init(m2);
    orb_model_set_point(m2, m, d, c->point);
    vfy_system_init(sys);
    TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_orbit_coeffs_at(gc, gq, &cv, d, c->point) == 0, "g");
    t = test_orbit_return_time(sys, &cv, fmpq_get_d(c->curve_q), 0,
                               fmpq_get_d(m2->value + ORB_P_F),
                               fmpq_get_d(m2->value + ORB_P_H), T);
    printf("t-certify-circle-plane: %s: T = %.16f, return time of gamma1"
           " in (1) %.16f, difference %.1e, %.1f ms\n", set, T, t,
           fabs(t - T), c->ms);
    TEST_ASSERT(fabs(t - T) <= 1e-9, "the period disagrees with (1)");
    TEST_ASSERT(fabs(t - T * (1 + 1e-6)) > 1e-9, "the comparison does not"
                " discriminate");
    snprintf(path, sizeof(path), "t-circle-plane-%d.json", (int) getpid());
    TEST_ASSERT(orb_cert_write(c, path) == 0, "write %s", path);
    out = fopen("/dev/null", "w");
    TEST_ASSERT(vfy_recheck_file(path, out) == 0, "recheck %s", path);
    fclose(out);
    remove(path);
    vfy_system_clear(sys);
    orb_model_clear(m2);
    orb_cert_clear(c);
    free(gc);
    _fmpq_vec_clear(gq, ORB_ORBIT_NCOEFFS(d));
    return T;
}

int main(void)
{
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b;

    TEST_ASSERT(orb_branch_find(m, d, res, &b, NULL, fix, ansatz, id, "t")
                == 0, "branch %s", id);
    check_point(m, d, b, "s1=7/8,s2=13/32,k3=-9/32,K13=7/16,K23=-29/32,"
                "K33=11/16,J11=-15/32,J12=27/32,J22=-27/32,J33=1/2,"
                "f=7/16,h=4");
    check_point(m, d, b, "s1=7/8,s2=0,k3=-9/32,K13=7/16,K23=-29/32,"
                "K33=11/16,J11=-15/32,J12=0,J22=-27/32,J33=1/2,f=7/16,h=4");
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    printf("t-certify-circle-plane: all checks pass\n");
    return 0;
}
