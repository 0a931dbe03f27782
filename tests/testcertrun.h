/*
    testcertrun.h: a certificate of a branch at a point, with the model,
    the derivation and the solution it was made from, for the tests of
    certificates on orbits other than the circle and of their closed form
    (t-certify-curve-period, t-timesol-curve).
*/
#ifndef TESTCERTRUN_H
#define TESTCERTRUN_H

#include "branch_find.h"
#include "certify.h"
#include "testutil.h"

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
   perturb is not NULL) at 30 digits into r, a branch of the circulating
   system when circulating = 1. */
static inline void test_certify_run_sys(cert_run_struct * r,
                                        const char * model, const char * fix,
                                        const char * ansatz, const char * id,
                                        const char * set,
                                        const char * perturb, int circulating)
{
    const orb_branch_struct * b;
    TEST_ASSERT(orb_branch_find_sys(r->m, r->d, r->res, &b, model, fix,
                                    ansatz, id, circulating, "t") == 0,
                "branch %s", id);
    orb_cert_init(r->c);
    r->c->in.circulating = circulating;
    r->c->in.branch = id;
    r->c->in.fix = fix;
    r->c->in.ansatz = ansatz;
    r->c->in.model = model;
    r->c->in.set = set;
    r->c->in.perturb = perturb;
    r->c->in.digits = 30;
    TEST_ASSERT(orb_cert_point_from_inputs(r->c, b, r->d, "t") == 0,
                "point %s", set);
    orb_certify(r->c, r->m, r->d, b);
}

/* test_certify_run_sys of the generic system. */
static inline void test_certify_run(cert_run_struct * r,
                                    const char * model, const char * fix,
                                    const char * ansatz, const char * id,
                                    const char * set, const char * perturb)
{
    test_certify_run_sys(r, model, fix, ansatz, id, set, perturb, 0);
}

/* Frees what test_certify_run set. */
static inline void test_cert_release(cert_run_struct * r)
{
    orb_cert_clear(r->c);
    orb_solve_result_clear(r->res);
    orb_derived_clear(r->d);
    orb_model_clear(r->m);
}

#endif
