/*
    derive_circle.c: the circle gamma3 = c as a case of orb_derive, and
    the circulating (perfect-square) case, derived for a constant g only.
    derive.h and doc/ansatz-circle.md explain why each split keeps every
    solution.
*/
#include <stdlib.h>
#include "derive.h"

/* GCC 12 at -O2 warns, wrongly, that the one-element FLINT arrays inside
   orb_derived_struct are 8 bytes long when passed on. */
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif

/* Fills d->circ, the circulating case of derive.h: the coefficients of
   Pn D W + Pd lambda1 S F and of S^2 - lambda1 W on the circle, with
   S = r0 + r1 g1 + r2 g1^2 + r3 g1^3 + gamma2 (t0 + t1 g1 + t2 g1^2). */
void _orb_derive_circulating(orb_derived_t d)
{
    slong nu = d->sys->nvars, nc = nu + 9, i, k;
    slong * map = malloc(sizeof(slong) * (nu + 2));
    fmpq_mpoly_ctx_t cctx;
    fmpq_mpoly_t P, Pd, F, D, W, L, S, t, u, p0, p1, g;
    fmpq_mpoly_struct * in[6] = { d->P, d->Pd, d->F, d->D, d->W, d->lambda1 };
    fmpq_mpoly_struct * out[6];

    fmpq_mpoly_ctx_init(cctx, nc, ORD_LEX);
    for (i = 0; i < nu; i++)
        map[i] = i;
    map[nu] = nu + 7;           /* gamma1 */
    map[nu + 1] = nu + 8;       /* gamma2 */
    fmpq_mpoly_init(P, cctx); fmpq_mpoly_init(Pd, cctx);
    fmpq_mpoly_init(F, cctx); fmpq_mpoly_init(D, cctx);
    fmpq_mpoly_init(W, cctx); fmpq_mpoly_init(L, cctx);
    fmpq_mpoly_init(S, cctx); fmpq_mpoly_init(t, cctx);
    fmpq_mpoly_init(u, cctx); fmpq_mpoly_init(p0, cctx);
    fmpq_mpoly_init(p1, cctx);
    fmpq_mpoly_init(g, cctx);
    fmpq_mpoly_compose_fmpq_mpoly_gen(g, d->g, map, d->full_ctx, cctx);
    out[0] = P; out[1] = Pd; out[2] = F; out[3] = D; out[4] = W; out[5] = L;
    for (i = 0; i < 6; i++)
        fmpq_mpoly_compose_fmpq_mpoly_gen(out[i], in[i], map, d->full_ctx,
                                          cctx);
    /* S */
    fmpq_mpoly_zero(S, cctx);
    for (k = 0; k < 7; k++)
    {
        fmpq_mpoly_gen(t, nu + k, cctx);
        if (k >= 4)
        {
            fmpq_mpoly_gen(u, nu + 8, cctx);
            fmpq_mpoly_mul(t, t, u, cctx);
        }
        fmpq_mpoly_gen(u, nu + 7, cctx);
        fmpq_mpoly_pow_ui(u, u, k >= 4 ? k - 4 : k, cctx);
        fmpq_mpoly_mul(t, t, u, cctx);
        fmpq_mpoly_add(S, S, t, cctx);
    }
    /* Pn D W + Pd lambda1 S F */
    fmpq_mpoly_mul(t, P, D, cctx);
    fmpq_mpoly_mul(t, t, W, cctx);
    fmpq_mpoly_mul(u, Pd, L, cctx);
    fmpq_mpoly_mul(u, u, S, cctx);
    fmpq_mpoly_mul(u, u, F, cctx);
    fmpq_mpoly_add(t, t, u, cctx);
    orb_reduce_orbit(p0, p1, t, g, cctx);
    orb_polysys_add_coeffs(d->circ, p0, cctx, -1, "E0");
    orb_polysys_add_coeffs(d->circ, p1, cctx, -1, "E1");
    /* S^2 - lambda1 W */
    fmpq_mpoly_mul(t, S, S, cctx);
    fmpq_mpoly_mul(u, L, W, cctx);
    fmpq_mpoly_sub(t, t, u, cctx);
    orb_reduce_orbit(p0, p1, t, g, cctx);
    orb_polysys_add_coeffs(d->circ, p0, cctx, -1, "S0");
    orb_polysys_add_coeffs(d->circ, p1, cctx, -1, "S1");
    for (i = 0; i < 6; i++)
        fmpq_mpoly_clear(out[i], cctx);
    fmpq_mpoly_clear(S, cctx); fmpq_mpoly_clear(t, cctx);
    fmpq_mpoly_clear(u, cctx); fmpq_mpoly_clear(p0, cctx);
    fmpq_mpoly_clear(p1, cctx);
    fmpq_mpoly_clear(g, cctx);
    fmpq_mpoly_ctx_clear(cctx);
    free(map);
}

int orb_derive_circle(orb_derived_t d, const orb_model_t m, int flags,
                      orb_err_t err)
{
    orb_ansatz_t a;
    int r;
    orb_ansatz_init(a);
    orb_ansatz_set_circle(a);
    r = orb_derive(d, m, a, flags, err);
    orb_ansatz_clear(a);
    return r;
}
