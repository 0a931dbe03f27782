/*
    t-certify-curve.c: certificates on orbits other than the circle
    (src/certify_curve.c).
    - The plane gamma3 = c0 + c1*gamma1 on the heavy gyrostat with A = B =
      C = 1 (k and s along the normal): all six statements proven, and
      the round trip through recheck.  Statement 4's ball for gamma1dot^2
      agrees with the state the classification integrates
      (orb_orbit_state, doubles), and that state keeps to the plane under
      (1); statement 5's period T agrees with the time gamma1 takes in (1)
      to come back to statement 4's gamma1 (within 1e-9; T moved by 1e-6
      of itself does not).
    - With a free value perturbed (off the branch), statement 2 and
      statement 6 (the direct route from (1), exact) are disproven, and
      statement 4 is not proven (the orbit need not be invariant there).
    - The rational gamma3 = c0/(1 + d*gamma1) (branch with d = 0) and the
      square gamma3^2 = a0 + a1*gamma1 (Bobylev-Steklov, a0 = 0): a
      motion proven, and statements 5 (T against (1) for the quotient as
      for the plane; for the square in t-certify-curve-period) and 6;
      for the square with s1 perturbed statement 6 is disproven.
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

/* Finds the first genuine branch of (file, fix, ansatz) whose free
   unknowns are exactly those of set, certifies it at set and returns the
   statuses as "012..." in st; writes path when not NULL. */
static void run(char * st, const char * fix, const char * ansatz,
                const char * set, const char * perturb, const char * path,
                double * gball, double * gstate)
{
    orb_model_t m, m2;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b = NULL;
    orb_rand_t r;
    orb_cert_t c;
    fmpq * vals;
    int * given, k;
    slong i;
    char id[32];
    const char * file = "data/models/heavy-gyrostat.model";

    /* the branch: solve once to learn the ids, then find it by id */
    {
        orb_ansatz_t a;
        orb_err_t err;
        orb_model_init(m);
        orb_ansatz_init(a);
        TEST_ASSERT(orb_ansatz_parse_poly(a, ansatz, err) == 0
                    && orb_model_read_file(m, file, err) == 0
                    && orb_ansatz_set_list(a, m, fix, err) == 0
                    && orb_ansatz_bind(a, m, err) == 0
                    && orb_derive(d, m, a, 0, err) == 0, "%s", err->msg);
        orb_solve_result_init(res, d->sys);
        TEST_ASSERT(orb_solve(res, d->sys, NULL) == ORB_SOLVE_COMPLETE,
                    "incomplete");
        vals = _fmpq_vec_init(d->sys->nvars + 1);
        given = calloc(d->sys->nvars + 1, sizeof(int));
        id[0] = '\0';
        orb_rand_init(r, 1);
        for (i = 0; i < res->len && id[0] == '\0'; i++)
        {
            orb_class_t cl;
            memset(given, 0, sizeof(int) * (d->sys->nvars + 1));
            if (orb_branch_values(vals, given, set, d->sys, res->b + i,
                                  "probe") != 0)
                continue;
            orb_class_init(cl, d->sys->nvars);
            orb_classify(cl, res->b + i, d, m, 20, r);
            if (cl->kind == ORB_CLASS_GENUINE)
                strcpy(id, res->b[i].id);
            orb_class_clear(cl);
        }
        TEST_ASSERT(id[0] != '\0', "%s: no genuine branch with free %s",
                    ansatz, set);
        _fmpq_vec_clear(vals, d->sys->nvars + 1);
        free(given);
        orb_solve_result_clear(res);
        orb_derived_clear(d);
        orb_ansatz_clear(a);
        orb_model_clear(m);
    }
    TEST_ASSERT(orb_branch_find(m, d, res, &b, file, fix, ansatz, id, "t")
                == 0, "branch %s", id);
    orb_cert_init(c);
    c->in.branch = id;
    c->in.fix = fix;
    c->in.ansatz = ansatz;
    c->in.model = file;
    c->in.set = set;
    c->in.digits = 30;
    c->in.perturb = perturb;
    TEST_ASSERT(orb_cert_point_from_inputs(c, b, d, "t") == 0, "point");
    orb_certify(c, m, d, b);
    for (k = 0; k < ORB_CERT_NSTMT; k++)
        st[k] = '0' + c->st[k].status;
    st[ORB_CERT_NSTMT] = '\0';
    printf("t-certify-curve: %s, branch %s at %s%s%s: statuses %s\n",
           ansatz, id, set, perturb ? ", perturbed " : "",
           perturb ? perturb : "", st);
    if (c->st[3].status == ORB_CERT_PROVEN && !d->square)
    {
        /* statement 4's gamma1dot^2 against the classification's state,
           statement 5's period against the return time of gamma1 */
        vfy_system_t sys;
        orb_err_t err;
        orb_curve_struct cv;
        fmpq * gq = _fmpq_vec_init(ORB_ORBIT_NCOEFFS(d));
        double * gc = malloc(sizeof(double) * ORB_ORBIT_NCOEFFS(d));
        double y[6], g1 = 0, v, dr, f, h;
        for (k = 0; k < c->st[3].nballs; k++)
            if (gball != NULL
                && strcmp(c->st[3].balls[k].name, "gamma1dot^2") == 0)
                *gball = arf_get_d(arb_midref(c->st[3].balls[k].ball),
                                   ARF_RND_NEAR);
            else if (strcmp(c->st[3].balls[k].name, "gamma1") == 0)
                g1 = arf_get_d(arb_midref(c->st[3].balls[k].ball),
                               ARF_RND_NEAR);
        orb_model_init(m2);
        orb_model_set_point(m2, m, d, c->point);
        f = fmpq_get_d(m2->value + ORB_P_F);
        h = fmpq_get_d(m2->value + ORB_P_H);
        vfy_system_init(sys);
        TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s", err->msg);
        TEST_ASSERT(orb_orbit_coeffs_at(gc, gq, &cv, d, c->point) == 0,
                    "g at the point");
        if (gball != NULL)
        {
            TEST_ASSERT(orb_orbit_state(y, sys, &cv, g1, 1, 1, f, h) == 0,
                        "no state at the certified gamma1");
            v = y[1] * y[5] - y[2] * y[4];  /* gamma1dot = gamma2 w3 -
                                               gamma3 w2 */
            *gstate = v * v;
            dr = test_orbit_drift(sys, &cv, g1, 0, 1, 1, f, h);
            printf("t-certify-curve: gamma1dot^2 at gamma1 = %g: ball"
                   " %.15g, state %.15g; (1) from it keeps to the orbit"
                   " within %.1e\n", g1, *gball, *gstate, dr);
            TEST_ASSERT(dr >= 0 && dr <= 1e-9, "drift %g", dr);
        }
        if (c->st[4].status == ORB_CERT_PROVEN)
        {
            const arb_struct * Tb = orb_cert_find_ball(c, 4, "T");
            double T, t;
            TEST_ASSERT(Tb != NULL, "statement 5 proven without T");
            T = arf_get_d(arb_midref(Tb), ARF_RND_NEAR);
            t = test_orbit_return_time(sys, &cv, g1, 0, f, h, T);
            printf("t-certify-curve: T = %.16f (radius %.1e), return time"
                   " of gamma1 to %g in (1) %.16f, difference %.1e\n", T,
                   mag_get_d(arb_radref(Tb)), g1, t, fabs(t - T));
            TEST_ASSERT(t > 0 && fabs(t - T) <= 1e-9, "the period"
                        " disagrees: T = %.16g, (1) %.16g", T, t);
            TEST_ASSERT(fabs(t - T * (1 + 1e-6)) > 1e-9, "T moved by 1e-6"
                        " of itself still agrees");
        }
        vfy_system_clear(sys);
        orb_model_clear(m2);
        _fmpq_vec_clear(gq, ORB_ORBIT_NCOEFFS(d));
        free(gc);
    }
    if (path != NULL)
        TEST_ASSERT(orb_cert_write(c, path) == 0, "write %s", path);
    orb_cert_clear(c);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
}

int main(void)
{
    char st[8], path[64];
    double gb = 0, gs = 0;
    snprintf(path, sizeof(path), "/tmp/t-certify-curve-%ld.json",
             (long) getpid());

    run(st, "A=1,B=1,C=1", "gamma3 = c0 + c1*gamma1",
        "s3=-1/2,k3=1/3,c0=1/4,c1=1/5", NULL, path, &gb, &gs);
    TEST_ASSERT(strcmp(st, "000000") == 0, "plane: statuses %s", st);
    TEST_ASSERT(fabs(gb - gs) <= 1e-12 * fabs(gb) && gb > 0, "gamma1dot^2:"
                " ball %g, state %g", gb, gs);
    TEST_ASSERT(vfy_recheck_file(path, stdout) == 0, "recheck");
    remove(path);

    run(st, "A=1,B=1,C=1", "gamma3 = c0 + c1*gamma1",
        "s3=-1/2,k3=1/3,c0=1/4,c1=1/5", "k3=1/1000", NULL, NULL, NULL);
    TEST_ASSERT(st[1] == '1' && st[3] == '2' && st[5] == '1', "perturbed:"
                " statuses %s", st);

    run(st, "A=1,B=1,C=17/10", "gamma3 = c0/(1 + d*gamma1)",
        "s3=-1/2,f=1/3,c0=1/4", NULL, path, NULL, NULL);
    TEST_ASSERT(strcmp(st, "000000") == 0, "rational: statuses %s", st);
    TEST_ASSERT(vfy_recheck_file(path, stdout) == 0, "recheck rational");
    remove(path);

    run(st, "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0",
        "gamma3^2 = a0 + a1*gamma1", "s1=1,a1=-1/2", NULL, NULL, NULL, NULL);
    TEST_ASSERT(strcmp(st, "000000") == 0, "square: statuses %s", st);
    run(st, "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0",
        "gamma3^2 = a0 + a1*gamma1", "s1=1,a1=-1/2", "s1=1/1000", NULL, NULL,
        NULL);
    TEST_ASSERT(st[1] == '1' && st[5] == '1', "square perturbed: statuses"
                " %s", st);
    printf("t-certify-curve: all checks pass\n");
    return 0;
}
