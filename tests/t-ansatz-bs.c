/*
    t-ansatz-bs.c: the ansatz gamma3^2 = a0 + a1*gamma1 on the heavy body
    with A = 2C, B = 3/2 C, centre of mass on e1, k = 0 (Bobylev-Steklov;
    source, convention and conditions in data/known/bobylev-steklov.txt).
    - The solver finds a genuine branch with a1 free: a0 = 0, f = 0, h =
      -s1 a1/2 (the members of the family with a0 = 0); every branch is
      exact by back-substitution.
    - A second route: (1) integrated by verify/ from states with gamma3 =
      +sqrt(P) and -sqrt(P) keeps |gamma3^2 - P| <= 1e-9 over [0, 20];
      with f moved by 1e-3 it leaves the orbit.
    - A Bobylev-Steklov motion with a0 = 3/10 (from the formulas of the
      data file) stays on its orbit but leaves every equation of the
      generic system nonzero: it is in the perfect-square case.
*/
#include <math.h>
#include <string.h>
#include "classify.h"
#include "testutil.h"
#include "testorbit.h"

#define HEAVY "data/models/heavy-gyrostat.model"
#define BS_SET "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0"

/* Derives text on the model file (or the default) with set; returns the
   status, err set. */
static int derive(orb_derived_t d, const char * file, const char * set,
                  const char * text, int flags, orb_err_t err)
{
    orb_model_t m;
    orb_ansatz_t a;
    int bad;
    orb_model_init(m);
    orb_ansatz_init(a);
    bad = orb_ansatz_parse_poly(a, text, err)
          || (file != NULL && orb_model_read_file(m, file, err))
          || orb_ansatz_set_list(a, m, set, err)
          || orb_ansatz_bind(a, m, err)
          || orb_derive(d, m, a, flags, err);
    orb_ansatz_clear(a);
    orb_model_clear(m);
    return bad;
}

/* Integrates (1) over [0, 20] from the state on gamma3^2 = P (P = gc[0] +
   gc[1] gamma1) at gamma1 = g1 with signs s3 of gamma3 and sv of
   gamma1dot; returns max |gamma3^2 - P(gamma1)|, or -1 if no state. */
static double drift_sq(const vfy_system_t sys, const double * gc,
                       double g1, int s3, int sv, double f, double h)
{
    orb_curve_struct c;
    orb_curve_poly(&c, gc, 1);
    return test_orbit_drift(sys, &c, g1, 1, s3, sv, f, h);
}

/* The first gamma1 of a 100-point scan with a state; -2 if none. */
static double start_g1(const vfy_system_t sys, const double * gc, int s3,
                       int sv, double f, double h)
{
    double y[6];
    orb_curve_struct c;
    int j;
    orb_curve_poly(&c, gc, 1);
    for (j = 1; j < 100; j++)
        if (!orb_orbit_state_sq(y, sys, &c, 2.0 * j / 100 - 1.0, 1, s3,
                                sv, f, h))
            return 2.0 * j / 100 - 1.0;
    return -2.0;
}

static void check_bobylev_steklov(orb_rand_t r)
{
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    orb_err_t err;
    slong i, a0, a1, fv, s1, hv, nbranch = 0, npts = 0;
    fmpq * vals;

    TEST_ASSERT(derive(d, HEAVY, BS_SET, "gamma3^2 = a0 + a1*gamma1", 0,
                       err) == 0, "%s", err->msg);
    orb_model_init(m);
    TEST_ASSERT(orb_model_read_file(m, HEAVY, err) == 0
                && orb_model_set_list(m, BS_SET, err) == 0, "model");
    orb_solve_result_init(res, d->sys);
    TEST_ASSERT(orb_solve(res, d->sys, NULL) == ORB_SOLVE_COMPLETE,
                "incomplete");
    a0 = orb_polysys_var(d->sys, "a0");
    a1 = orb_polysys_var(d->sys, "a1");
    fv = orb_polysys_var(d->sys, "f");
    hv = orb_polysys_var(d->sys, "h");
    s1 = orb_polysys_var(d->sys, "s1");
    vals = _fmpq_vec_init(d->sys->nvars);
    for (i = 0; i < res->len; i++)
    {
        orb_branch_struct * b = res->b + i;
        int k, ok = 0;
        TEST_ASSERT(orb_branch_check(b, d->sys->eqs, d->sys->neqs,
                                     d->sys->ctx), "branch %s: not exact",
                    b->id);
        if (orb_branch_is_dependent(b, a1) || orb_branch_is_dependent(b, s1)
            || b->tri->len > 0)
            continue;
        for (k = 0; k < 30 && ok < 3; k++)
        {
            orb_model_t m2;
            vfy_system_t sys;
            double gc[2], f, h, g1, dr, dr2;
            int s3;
            if (orb_branch_point(vals, NULL, b,
                                 (const char * const *) d->sys->names,
                                 d->sys->ctx, r))
                continue;
            orb_model_init(m2);
            orb_model_set_point(m2, m, d, vals);
            gc[0] = fmpq_get_d(vals + a0);
            gc[1] = fmpq_get_d(vals + a1);
            f = fmpq_get_d(m2->value + ORB_P_F);
            h = fmpq_get_d(m2->value + ORB_P_H);
            vfy_system_init(sys);
            TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s",
                        err->msg);
            for (s3 = 1; s3 >= -1; s3 -= 2)
            {
                g1 = start_g1(sys, gc, s3, 1, f, h);
                if (g1 < -1.5)
                    continue;
                dr = drift_sq(sys, gc, g1, s3, 1, f, h);
                dr2 = drift_sq(sys, gc, g1, s3, 1, f + 1e-3, h);
                printf("t-ansatz-bs: branch %s at a0 = %g, a1 = %g, f = %g,"
                       " h = %g, gamma3 %s 0, gamma1(0) = %g: max |gamma3^2"
                       " - P| = %.1e; f + 1e-3: %.1e\n", b->id, gc[0], gc[1],
                       f, h, s3 > 0 ? ">" : "<", g1, dr, dr2);
                TEST_ASSERT(dr >= 0 && dr <= 1e-9, "branch %s: gamma3^2"
                            " leaves the orbit (%.3e)", b->id, dr);
                TEST_ASSERT(dr2 < 0 || dr2 > 1e-6, "branch %s: f + 1e-3"
                            " stays on the orbit (%.3e)", b->id, dr2);
                ok++;
            }
            vfy_system_clear(sys);
            orb_model_clear(m2);
        }
        nbranch += (ok > 0);
        npts += ok;
        /* the branch found: a0 = 0, f = 0, h = -s1 a1/2 */
        if (ok > 0)
            TEST_ASSERT(fmpq_is_zero(vals + a0) && fmpq_is_zero(vals + fv),
                        "branch %s: a0 = 0, f = 0 expected", b->id);
        if (ok > 0)
        {
            fmpq_t t;
            fmpq_init(t);
            fmpq_mul(t, vals + s1, vals + a1);
            fmpq_div_2exp(t, t, 1);
            fmpq_neg(t, t);
            TEST_ASSERT(fmpq_equal(t, vals + hv), "h = -s1 a1/2 expected");
            fmpq_clear(t);
        }
    }
    TEST_ASSERT(nbranch >= 1 && npts >= 4, "no genuine branch with a1 free"
                " (%ld branches, %ld runs)", (long) nbranch, (long) npts);
    {
        /* Bobylev-Steklov with a0 != 0: omega = (w1, 0, w3), gamma3 = k w3,
           k = C w1/s1; a1 = -2 C w1^2/s1, f = s1 a0/w1, h = -s1 a0/a1 -
           s1 a1/2.  (1) keeps it on the orbit, the generic system is not
           zero there: the perfect-square case (rho W a square). */
        double w1 = 0.6, sv1 = 0.8, A0 = 0.3, A1, gc[2], f, h, g1, dr;
        fmpq * pt = _fmpq_vec_init(d->sys->nvars);
        fmpq_t x;
        orb_model_t m2;
        vfy_system_t sys;
        int nz = 0, sv;
        char buf[64];
        A1 = -2.0 * w1 * w1 / sv1;
        f = sv1 * A0 / w1;
        h = -sv1 * A0 / A1 - sv1 * A1 / 2.0;
        gc[0] = A0;
        gc[1] = A1;
        orb_model_init(m2);
        orb_model_set_copy(m2, m);
        snprintf(buf, sizeof(buf), "%.17g", f);
        orb_model_set(m2, "f", buf, err);
        snprintf(buf, sizeof(buf), "%.17g", h);
        orb_model_set(m2, "h", buf, err);
        orb_model_set(m2, "s1", "4/5", err);
        vfy_system_init(sys);
        TEST_ASSERT(orb_model_get_system(sys, m2, err) == 0, "%s", err->msg);
        dr = 1.0;
        for (sv = 1; sv >= -1; sv -= 2)
        {
            double d2;
            g1 = start_g1(sys, gc, 1, sv, f, h);
            d2 = g1 < -1.5 ? -1.0 : drift_sq(sys, gc, g1, 1, sv, f, h);
            printf("t-ansatz-bs: Bobylev-Steklov a0 = %g, a1 = %g, f = %g,"
                   " h = %g, gamma1dot %s 0: max |gamma3^2 - P| = %.1e\n",
                   A0, A1, f, h, sv > 0 ? ">" : "<", d2);
            if (d2 >= 0)
                dr = fmin(dr, d2);
        }
        TEST_ASSERT(dr <= 1e-9, "the Bobylev-Steklov motion leaves its"
                    " orbit (%.3e)", dr);
        /* the exact point s1 = 4/5, a0 = 3/10, w1 = 3/5 */
        fmpq_init(x);
        fmpq_set_si(pt + s1, 4, 5);
        fmpq_set_si(pt + a0, 3, 10);
        fmpq_set_si(pt + a1, -9, 10);           /* -2 (9/25)/(4/5) */
        fmpq_set_si(pt + fv, 2, 5);             /* (4/5)(3/10)/(3/5) */
        fmpq_set_si(pt + hv, 47, 75);           /* 4/15 + 9/25 */
        for (i = 0; i < d->sys->neqs; i++)
        {
            fmpq ** pp = malloc(sizeof(fmpq *) * d->sys->nvars);
            slong q;
            for (q = 0; q < d->sys->nvars; q++)
                pp[q] = pt + q;
            fmpq_mpoly_evaluate_all_fmpq(x, d->sys->eqs + i, pp,
                                         d->sys->ctx);
            nz += !fmpq_is_zero(x);
            free(pp);
        }
        printf("t-ansatz-bs: at that point (exact) %d of %ld equations of"
               " the generic system do not vanish\n", nz,
               (long) d->sys->neqs);
        TEST_ASSERT(nz > 0, "the Bobylev-Steklov point with a0 != 0 solves"
                    " the generic system");
        fmpq_clear(x);
        _fmpq_vec_clear(pt, d->sys->nvars);
        vfy_system_clear(sys);
        orb_model_clear(m2);
    }
    _fmpq_vec_clear(vals, d->sys->nvars);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
}

int main(void)
{
    orb_rand_t r;
    ulong seed = test_seed("t-ansatz-bs");
    orb_rand_init(r, seed);
    check_bobylev_steklov(r);
    printf("t-ansatz-bs: all checks pass\n");
    return 0;
}
