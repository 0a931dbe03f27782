/*
    t-orbital.c: the orbital equation (5)-(6) as built, checked by second
    routes: lambda(gamma) against a direct divergence of (1/D) w, the
    derivatives along the sphere against differentiation of the explicit
    gamma2 = sqrt(1 - gamma1^2 - gamma3^2), special cases that must vanish,
    and the cyclic-constant identity f_(4) = f + (tr K)/4.
*/
#include <math.h>
#include <string.h>
#include "orbital.h"
#include "expr_build.h"
#include "testutil.h"

static sym_expr P(const char * text)
{
    sym_expr e;
    TEST_ASSERT(sym_parse(&e, text) == SYM_OK, "parse '%s': %s", text,
                sym_last_error());
    return e;
}

static int is_zero(const sym_expr e)
{
    int z;
    TEST_ASSERT(sym_is_zero(&z, e) == SYM_OK, "is_zero: %s",
                sym_last_error());
    return z;
}

/* lambda = D^2 sum_i d/dgamma_i (w_i / D), differentiated directly. */
static void check_lambda(const orb_model_t m, const orb_orbital_t eq)
{
    xb_t b;
    sym_expr w[3], direct, diff;
    const char * g[3] = { ORB_GAMMA1, ORB_GAMMA2, ORB_GAMMA3 };
    const char * D = "(A*gamma1^2 + B*gamma2^2 + C*gamma3^2)";
    int i;
    xb_init(b);
    /* w = gamma x (I gamma x l), written out componentwise afresh */
    w[0] = xb_parse(b, "(gamma2*((A*gamma1)*(%s) - (B*gamma2)*(%s))"
                    " - gamma3*((C*gamma3)*(%s) - (A*gamma1)*(%s)))/%s",
                    m->l[1], m->l[0], m->l[0], m->l[2], D);
    w[1] = xb_parse(b, "(gamma3*((B*gamma2)*(%s) - (C*gamma3)*(%s))"
                    " - gamma1*((A*gamma1)*(%s) - (B*gamma2)*(%s)))/%s",
                    m->l[2], m->l[1], m->l[1], m->l[0], D);
    w[2] = xb_parse(b, "(gamma1*((C*gamma3)*(%s) - (A*gamma1)*(%s))"
                    " - gamma2*((B*gamma2)*(%s) - (C*gamma3)*(%s)))/%s",
                    m->l[0], m->l[2], m->l[2], m->l[1], D);
    direct = xb_parse(b, "0");
    for (i = 0; i < 3; i++)
        direct = xb_add(b, direct, xb_diff(b, w[i], g[i]));
    direct = xb_mul(b, xb_parse(b, "%s^2", D), direct);
    diff = xb_normal(b, xb_sub(b, direct, xb_copy(b, eq->lambda)));
    TEST_ASSERT(b->status == SYM_OK, "lambda: %s", b->msg);
    TEST_ASSERT(is_zero(diff), "lambda differs from the direct divergence");
    sym_free(diff);
}

/* dU/dgamma1 on the sphere (as (5) uses it) against differentiating U with
   gamma2 = sqrt(1 - gamma1^2 - gamma3^2) substituted, at random points. */
static void check_sphere_derivative(const orb_orbital_t eq, orb_rand_t r)
{
    xb_t b;
    sym_expr g2 = NULL, root, Uexp, d1, d1ref, vars[2];
    int i;
    xb_init(b);
    sym_symbol(&g2, ORB_GAMMA2);
    root = xb_parse(b, "sqrt(1 - gamma1^2 - gamma3^2)");
    Uexp = xb_subs(b, xb_copy(b, eq->U), 1, &g2, &root);
    d1ref = xb_diff(b, Uexp, ORB_GAMMA1);
    d1 = xb_subs(b, xb_sub(b, xb_diff(b, xb_copy(b, eq->U), ORB_GAMMA1),
                 xb_mul(b, xb_parse(b, "gamma1/gamma2"),
                        xb_diff(b, xb_copy(b, eq->U), ORB_GAMMA2))),
                 1, &g2, &root);
    TEST_ASSERT(b->status == SYM_OK, "%s", b->msg);
    sym_symbol(vars, ORB_GAMMA1);
    sym_symbol(vars + 1, ORB_GAMMA3);
    for (i = 0; i < 20; i++)
    {
        double pt[2], a, c;
        pt[0] = 0.6 * ((orb_rand_u64(r) >> 11) * 0x1p-53) - 0.3;
        pt[1] = 0.6 * ((orb_rand_u64(r) >> 11) * 0x1p-53) - 0.3;
        TEST_ASSERT(sym_eval_d(&a, d1, 2, vars, pt) == SYM_OK
                    && sym_eval_d(&c, d1ref, 2, vars, pt) == SYM_OK,
                    "eval: %s", sym_last_error());
        TEST_ASSERT(fabs(a - c) <= 1e-12 * (1 + fabs(c)),
                    "dU/dgamma1 at (%g, %g): %.17g vs %.17g", pt[0], pt[1],
                    a, c);
    }
    sym_free(vars[0]);
    sym_free(vars[1]);
    sym_free(d1);
    sym_free(d1ref);
    sym_free(root);
    sym_free(g2);
}

int main(void)
{
    orb_model_t m;
    orb_orbital_t eq;
    orb_err_t err;
    orb_rand_t r;
    ulong seed = test_seed("t-orbital");
    sym_expr e;

    orb_rand_init(r, seed);

    /* the fully symbolic fluid model */
    orb_model_init(m);
    TEST_ASSERT(orb_orbital_build(eq, m, ORB_U_ROUTH, err) == 0, "%s",
                err->msg);
    check_lambda(m, eq);
    orb_orbital_clear(eq);

    /* a numeric model: sphere derivatives */
    TEST_ASSERT(orb_model_set_list(m, "A=3/2,B=5/4,C=17/10,s1=1/3,s2=-1/5,"
                "s3=2/7,k1=1/2,k2=1/3,k3=-1/4,K11=1/5,K12=1/6,K13=1/7,"
                "K22=-1/3,K23=1/9,K33=1/2,J11=1/4,J12=-1/8,J13=1/3,"
                "J22=1/5,J23=1/6,J33=-1/7,f=2/3,h=5", err) == 0, "%s",
                err->msg);
    TEST_ASSERT(orb_orbital_build(eq, m, ORB_U_ROUTH, err) == 0, "%s",
                err->msg);
    check_sphere_derivative(eq, r);
    orb_orbital_clear(eq);
    orb_model_clear(m);

    /* another l: the heavy gyrostat, symbolic */
    orb_model_init(m);
    TEST_ASSERT(orb_model_read_file(m, "data/models/heavy-gyrostat.model",
                                    err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_orbital_build(eq, m, ORB_U_ROUTH, err) == 0, "%s",
                err->msg);
    check_lambda(m, eq);
    orb_orbital_clear(eq);
    orb_model_clear(m);

    /* l = 0: lambda vanishes identically; with f = 0 too the radical term
       of (5) is zero */
    orb_model_init(m);
    TEST_ASSERT(orb_model_set_list(m, "k1=0,k2=0,k3=0,K11=0,K12=0,K13=0,"
                "K22=0,K23=0,K33=0,f=0", err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_orbital_build(eq, m, ORB_U_ROUTH, err) == 0, "%s",
                err->msg);
    TEST_ASSERT(is_zero(eq->lambda), "lambda != 0 for l = 0");
    TEST_ASSERT(is_zero(eq->radical_factor), "radical factor != 0");
    orb_orbital_clear(eq);
    orb_model_clear(m);

    /* the cyclic constant: (I w + k + Kbar g/2).g - (I w + l).g equals
       (tr K)/4 |g|^2 identically, Kbar = (tr K)/2 - K */
    e = P("(k1 + (((K11+K22+K33)/2 - K11)*gamma1 - K12*gamma2 - K13*gamma3)/2)"
          "*gamma1 + (k2 + (-K12*gamma1 + ((K11+K22+K33)/2 - K22)*gamma2"
          " - K23*gamma3)/2)*gamma2 + (k3 + (-K13*gamma1 - K23*gamma2"
          " + ((K11+K22+K33)/2 - K33)*gamma3)/2)*gamma3"
          " - (k1 - (K11*gamma1 + K12*gamma2 + K13*gamma3)/2)*gamma1"
          " - (k2 - (K12*gamma1 + K22*gamma2 + K23*gamma3)/2)*gamma2"
          " - (k3 - (K13*gamma1 + K23*gamma2 + K33*gamma3)/2)*gamma3"
          " - (K11 + K22 + K33)/4*(gamma1^2 + gamma2^2 + gamma3^2)");
    TEST_ASSERT(is_zero(e), "f_(4) - f != (tr K)/4 on the sphere");
    sym_free(e);

    /* (5) along motions of (1): three trials must pass, and the printed U
       must fail, at the seed of this run */
    {
        orb_cr_opts_t o;
        orb_cr_result_t res;
        int t;
        orb_model_init(m);
        orb_cr_opts_init(o);
        for (t = 0; t < 3; t++)
        {
            TEST_ASSERT(orb_check_reduced_trial(res, m, r, o, err) == 0,
                        "%s", err->msg);
            TEST_ASSERT(res->points >= 5 && res->max_rel <= 1e-9,
                        "trial %d: residual %g over %ld points", t,
                        res->max_rel, res->points);
            TEST_ASSERT(res->max_rel_flipped > 1e-4,
                        "trial %d: the sign of the radical does not matter"
                        " (%g)", t, res->max_rel_flipped);
        }
        o->u_kind = ORB_U_PRINTED;
        TEST_ASSERT(orb_check_reduced_trial(res, m, r, o, err) == 0, "%s",
                    err->msg);
        TEST_ASSERT(res->max_rel > 1e-3, "printed U passes: %g",
                    res->max_rel);
        orb_model_clear(m);
    }
    printf("t-orbital: all checks pass\n");
    return 0;
}
