/*
    t-certify-curve-period.c: statement 5 on an orbit other than the
    circle (src/certify_curve_period.c), the period T of gamma1(t), against
    the motion itself and against the elliptic period of the circle.
    - The ansatz gamma3 = c0 + c1*gamma1 on the heavy gyrostat with A = B
      = 1, C = 17/10, on a branch that is the great circle c0 = c1 = 0 (G
      cubic, H not constant): T against the time (1), integrated by
      verify/ from statement 4's state, takes for gamma1 to come back to
      that gamma1 in the same direction (within 1e-9); T changed by 1e-6
      of itself fails that comparison; the certificate goes through
      recheck.  (The plane with G quadratic and the quotient are compared
      so in t-certify-curve.)
    - The fluid model with the ansatz gamma3 = c0 + c1*gamma1 at the
      point of the circle certificate of the README (the branch has c0 =
      1/3, c1 = 0; G quartic): the quadrature's ball overlaps the ball of
      the circle code, 2 sqrt(lambda1/|a|) g K(m).
    - Refusals, with their reasons: gamma3^2 = P; gamma1dot^2 odd in
      gamma2 (s2 != 0); no motion (a free value moved off the branch).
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

static const char * heavy = "data/models/heavy-gyrostat.model";
static const char * fluid_fix = "A=1,B=1,C=17/10,K11=1/2,K13=1/3,K23=0,"
                                "K33=1/5,J11=1/7,J13=0,J23=0,J33=1/3";

/* A certificate with what it was made from. */
typedef struct
{
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    orb_cert_t c;
}
cert_run_struct;

/* Certifies branch id of (model, fix, ansatz) at set (perturbed when
   perturb is not NULL) at 30 digits into r. */
static void certify(cert_run_struct * r, const char * model,
                    const char * fix, const char * ansatz, const char * id,
                    const char * set, const char * perturb)
{
    const orb_branch_struct * b;
    fmpq * vals;
    int * given;
    TEST_ASSERT(orb_branch_find(r->m, r->d, r->res, &b, model, fix, ansatz,
                                id, "t") == 0, "branch %s", id);
    vals = _fmpq_vec_init(r->d->sys->nvars + 1);
    given = calloc(r->d->sys->nvars + 1, sizeof(int));
    orb_cert_init(r->c);
    r->c->in.branch = id;
    r->c->in.fix = fix;
    r->c->in.ansatz = ansatz;
    r->c->in.model = model;
    r->c->in.set = set;
    r->c->in.perturb = perturb;
    r->c->in.digits = 30;
    TEST_ASSERT(orb_cert_values(r->c, vals, given, set, r->d->sys, b, "t")
                == 0 && orb_cert_point(r->c, b, r->d, vals, "t") == 0,
                "point %s", set);
    orb_certify(r->c, r->m, r->d, b);
    printf("t-certify-curve-period: %s, branch %s at %s: statement 5 %s\n",
           ansatz, id, set, orb_cert_status_names[r->c->st[4].status]);
    _fmpq_vec_clear(vals, r->d->sys->nvars + 1);
    free(given);
}

static void release(cert_run_struct * r)
{
    orb_cert_clear(r->c);
    orb_solve_result_clear(r->res);
    orb_derived_clear(r->d);
    orb_model_clear(r->m);
}

/* The time (1) takes, from statement 4's state of r (gamma1 = q, gamma2
   > 0, gamma1dot > 0), for gamma1 to come back to q moving upwards. */
static double return_time(const cert_run_struct * r, double T)
{
    orb_model_t m2;
    vfy_system_t sys;
    orb_err_t err;
    orb_curve_struct cv;
    fmpq * gq = _fmpq_vec_init(ORB_ORBIT_NCOEFFS(r->d));
    double * gc = malloc(sizeof(double) * ORB_ORBIT_NCOEFFS(r->d)), t;

    orb_model_init(m2);
    orb_model_set_point(m2, r->m, r->d, r->c->point);
    vfy_system_init(sys);
    TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_orbit_coeffs_at(gc, gq, &cv, r->d, r->c->point) == 0,
                "g at the point");
    t = test_orbit_return_time(sys, &cv, fmpq_get_d(r->c->curve_q),
                               fmpq_get_d(m2->value + ORB_P_F),
                               fmpq_get_d(m2->value + ORB_P_H), T);
    TEST_ASSERT(t > 0, "gamma1 does not come back");
    free(gc);
    _fmpq_vec_clear(gq, ORB_ORBIT_NCOEFFS(r->d));
    vfy_system_clear(sys);
    orb_model_clear(m2);
    return t;
}

/* Statement 5 of r proven, its T against the return time in (1); writes
   and rechecks the certificate when path is not NULL. */
static void against_ode(cert_run_struct * r, const char * path)
{
    const arb_struct * Tb = orb_cert_find_ball(r->c, 4, "T");
    double T, t;
    TEST_ASSERT(r->c->st[4].status == ORB_CERT_PROVEN && Tb != NULL,
                "statement 5: %s", r->c->st[4].reason);
    T = arf_get_d(arb_midref(Tb), ARF_RND_NEAR);
    t = return_time(r, T);
    printf("t-certify-curve-period: T = %.16f (radius %.1e, %ld bits),"
           " return time of gamma1 in (1) %.16f, difference %.1e\n", T,
           mag_get_d(arb_radref(Tb)), (long) arb_rel_accuracy_bits(Tb), t,
           fabs(t - T));
    TEST_ASSERT(fabs(t - T) <= 1e-9, "the period disagrees: T = %.16g, (1)"
                " %.16g", T, t);
    TEST_ASSERT(fabs(t - T * (1 + 1e-6)) > 1e-9, "T moved by 1e-6 of itself"
                " still agrees: the comparison does not discriminate");
    if (path != NULL)
    {
        TEST_ASSERT(orb_cert_write(r->c, path) == 0, "write %s", path);
        TEST_ASSERT(vfy_recheck_file(path, stdout) == 0, "recheck");
        remove(path);
    }
}

/* Statement 5 of (model, fix, ansatz, id, set, perturb) not proven, with
   a reason containing why. */
static void refused(const char * model, const char * fix,
                    const char * ansatz, const char * id, const char * set,
                    const char * perturb, const char * why)
{
    cert_run_struct r;
    certify(&r, model, fix, ansatz, id, set, perturb);
    TEST_ASSERT(r.c->st[4].status == ORB_CERT_NOTPROVEN
                && strstr(r.c->st[4].reason, why) != NULL, "statement 5:"
                " %s (expected not proven: ...%s...)",
                r.c->st[4].reason, why);
    printf("t-certify-curve-period:   %s\n", r.c->st[4].reason);
    release(&r);
}

int main(void)
{
    cert_run_struct r, o;
    char path[64];
    snprintf(path, sizeof(path), "/tmp/t-certify-curve-period-%ld.json",
             (long) getpid());

    /* the great circle through the same ansatz, G cubic */
    certify(&r, heavy, "A=1,B=1,C=17/10", "gamma3 = c0 + c1*gamma1",
            "fb1a962589a1d3a7", "s1=1/3,s2=0,k3=1/7,h=2", NULL);
    against_ode(&r, path);
    release(&r);

    /* G quartic: the quadrature against the elliptic period */
    {
        char fix[256];
        snprintf(fix, sizeof(fix), "%s,k1=4030/21429", fluid_fix);
        certify(&r, NULL, fix, "gamma3 = c0 + c1*gamma1",
                "419b61e3a6a6a648", "s1=458528797/2642581422,h=2", NULL);
    }
    certify(&o, NULL, "A=1,B=1,C=17/10", "gamma3 = 1/3", "4bcc03c18ef06ea0",
            "K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,J23=0,J33=1/3,"
            "f=1/2,h=2", NULL);
    TEST_ASSERT(r.c->st[4].status == ORB_CERT_PROVEN
                && o.c->st[4].status == ORB_CERT_PROVEN, "quartic: %s; %s",
                r.c->st[4].reason, o.c->st[4].reason);
    {
        const arb_struct * a = orb_cert_find_ball(r.c, 4, "T"),
                         * b = orb_cert_find_ball(o.c, 4, "T");
        char * sa = arb_get_str(a, 35, 0), * sb = arb_get_str(b, 35, 0);
        printf("t-certify-curve-period: quartic: quadrature T = %s, elliptic"
               " T = %s\n", sa, sb);
        TEST_ASSERT(arb_overlaps(a, b), "the two periods differ");
        flint_free(sa);
        flint_free(sb);
    }
    release(&r);
    release(&o);

    /* refusals */
    refused(heavy, "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0",
            "gamma3^2 = a0 + a1*gamma1", "c09f51a529d7fb2b", "s1=1,a1=-1/2",
            NULL, "not for gamma3^2 = P");
    refused(heavy, "A=1,B=1,C=17/10", "gamma3 = c0 + c1*gamma1",
            "fb1a962589a1d3a7", "s1=1/3,s2=1/5,k3=1/7,h=2", NULL,
            "depends on the sign of gamma2");
    refused(heavy, "A=1,B=1,C=1", "gamma3 = c0 + c1*gamma1",
            "8754135cb9cd5298", "s3=-1/2,k3=1/3,c0=1/4,c1=1/5",
            "k3=1/1000", "no real motion (statement 4)");
    printf("t-certify-curve-period: all checks pass\n");
    return 0;
}
