/*
    t-circulating-parts.c: the circulating system of a polynomial orbit
    gamma3 = g(gamma1), built by products reduced modulo gamma2^2 = 1 -
    gamma1^2 - g^2 one factor at a time, equals the one from (5) squared
    expanded in full and reduced once: the same equations, in the same
    order, exactly.
*/
#include "testutil.h"
#include "testderive.h"

/* (5) squared expanded: Pn^2 m^3 D^2 W Fd^2 - rn'^3 Pd^2 F^2 Dd^2 Wd. */
static void q_expanded(fmpq_mpoly_t t, const orb_derived_t d)
{
    const fmpq_mpoly_ctx_struct * c = d->full_ctx;
    fmpq_mpoly_t u, L;
    fmpq_mpoly_init(u, c);
    fmpq_mpoly_init(L, c);
    fmpq_mpoly_mul(t, d->P, d->D, c);
    fmpq_mpoly_mul(t, t, d->F_den, c);
    fmpq_mpoly_pow_ui(t, t, 2, c);
    fmpq_mpoly_mul(t, t, d->W, c);
    fmpq_mpoly_pow_ui(u, d->rho_den, 3, c);
    fmpq_mpoly_mul(t, t, u, c);
    fmpq_mpoly_scalar_div_fmpq(L, d->lambda1, d->rho_scale, c);
    fmpq_mpoly_pow_ui(u, L, 3, c);
    fmpq_mpoly_mul(L, d->Pd, d->F, c);
    fmpq_mpoly_mul(L, L, d->D_den, c);
    fmpq_mpoly_pow_ui(L, L, 2, c);
    fmpq_mpoly_mul(u, u, L, c);
    fmpq_mpoly_mul(u, u, d->W_den, c);
    fmpq_mpoly_sub(t, t, u, c);
    fmpq_mpoly_clear(u, c);
    fmpq_mpoly_clear(L, c);
}

static void check(const char * file, const char * set, const char * text)
{
    orb_derived_t d;
    orb_polysys_t S;
    fmpq_mpoly_t t, q0, q1;
    const fmpq_mpoly_ctx_struct * c;
    slong i;

    test_derive_flags(d, NULL, file, set, text, ORB_DERIVE_CIRCULATING);
    c = d->full_ctx;
    fmpq_mpoly_init(t, c);
    fmpq_mpoly_init(q0, c);
    fmpq_mpoly_init(q1, c);
    q_expanded(t, d);
    orb_reduce_orbit(q0, q1, t, d->g, c);
    TEST_ASSERT(!fmpq_mpoly_is_zero(q1, c), "%s: the gamma2 part of (5)"
                " squared vanishes: the case does not test the products",
                text);
    orb_polysys_init(S, d->sys->nvars, (const char * const *) d->sys->names);
    orb_polysys_add_coeffs(S, q0, c, -1, "Q0");
    orb_polysys_add_coeffs(S, q1, c, -1, "Q1");
    TEST_ASSERT(S->neqs == d->circ->neqs, "%s: %ld equations expanded, %ld"
                " by reduced products", text, (long) S->neqs,
                (long) d->circ->neqs);
    for (i = 0; i < S->neqs; i++)
        TEST_ASSERT(fmpq_mpoly_equal(S->eqs + i, d->circ->eqs + i,
                                     d->circ->ctx),
                    "%s: equation %ld (%s) differs", text, (long) i,
                    S->eq_origin[i]);
    printf("t-circulating-parts: %s on %s: %ld equations equal\n", text,
           file, (long) S->neqs);
    orb_polysys_clear(S);
    fmpq_mpoly_clear(t, c);
    fmpq_mpoly_clear(q0, c);
    fmpq_mpoly_clear(q1, c);
    orb_derived_clear(d);
}

int main(void)
{
    const char * heavy = "data/models/heavy-gyrostat.model";
    check(heavy, "A=1,B=1,C=1", "gamma3 = c0 + c1*gamma1");
    check(heavy, "A=1,B=2,C=5/2,k1=0,k2=0", "gamma3 = c0 + c1*gamma1");
    check(heavy, "A=1,B=1,C=1,k1=0,k2=0,k3=0", "gamma3 = c0 + c2*gamma1^2");
    printf("t-circulating-parts: PASS\n");
    return 0;
}
