/*
    derive_circulating.c: the perfect-square (circulating) case of the
    split of the radical (doc/ansatz.md, doc/ansatz-circle.md).

    On the orbit (5) reads Pn/Pd + sigma sqrt(R) F = 0 with R = rho^3/(D^2
    W), rho = rn/(kappa m) (rn = d->lambda1, m = d->rho_den a monic square,
    kappa = d->rho_scale > 0; m = kappa = 1 unless gamma3^2 = g).  Outside
    the generic split (Pn = F = 0) sigma sqrt(R) is a function on the orbit
    (an element of its function field K), so (5) holds in K with some
    choice of the square root, and that is equivalent to its square

        Q = Pn^2 m^3 D^2 W - rn'^3 Pd^2 F^2 = 0 in K,   rn' = rn/kappa,

    an identity free of the sign: given Q = 0 and F != 0, S = -Pn m^2 D W/
    (Pd rn' F) lies in K and satisfies S^2 = rn' W m, the square root that
    (5) needs.  Q, reduced on the orbit, gives the circulating system in
    the unknowns of the generic one.  Q = 0 also holds on the generic
    system; the solver's branches of it are the union of both cases.

    For the circle gamma3 = c (deg g = 0) the system is written instead
    with the square root as unknowns, S = r0 + r1 g1 + r2 g1^2 + r3 g1^3 +
    gamma2 (t0 + t1 g1 + t2 g1^2) (lambda1 W has degree <= 6 for every
    model, so this S is general): Pn D W + Pd lambda1 S F = 0 and S^2 =
    lambda1 W.  Both forms have the same solutions in the parameters
    (tests/t-circulating.c compares them); the S form keeps the degrees
    low where S is small, and Q avoids 7 or more unknowns where it is not.
*/
#include <stdlib.h>
#include <string.h>
#include "derive.h"

#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif

/* Appends to d->circ the nonzero conditions of d->sys (the moments, the
   plane, the square-free conditions of gamma3^2 = g), which the argument
   of the split needs in both cases. */
static void copy_conditions(orb_derived_t d)
{
    slong nu = d->sys->nvars, i, k;
    slong * map = malloc(sizeof(slong) * (nu > 0 ? nu : 1));
    fmpq_mpoly_t p;
    for (k = 0; k < nu; k++)
        map[k] = k;
    fmpq_mpoly_init(p, d->circ->ctx);
    for (i = 0; i < d->sys->nnonzero; i++)
    {
        fmpq_mpoly_compose_fmpq_mpoly_gen(p, d->sys->nonzero + i, map,
                                          d->sys->ctx, d->circ->ctx);
        orb_polysys_add_nonzero(d->circ, p, d->sys->nonzero_origin[i]);
    }
    fmpq_mpoly_clear(p, d->circ->ctx);
    free(map);
}

/* The circle: the S form, in the unknowns plus r0..r3, t0..t2. */
static void s_form(orb_derived_t d)
{
    static const char * const sn[7] =
        { "r0", "r1", "r2", "r3", "t0", "t1", "t2" };
    slong nu = d->sys->nvars, nc = nu + 9, i, k;
    slong * map = malloc(sizeof(slong) * (nu + 2));
    const char ** names = malloc(sizeof(char *) * (nu + 7));
    fmpq_mpoly_ctx_t cctx;
    fmpq_mpoly_t P, Pd, F, D, W, L, S, t, u, g;
    fmpq_mpoly_struct * in[6] = { d->P, d->Pd, d->F, d->D, d->W, d->lambda1 };
    fmpq_mpoly_struct * out[6];

    for (i = 0; i < nu; i++)
        names[i] = d->sys->names[i];
    for (i = 0; i < 7; i++)
        names[nu + i] = sn[i];
    orb_polysys_clear(d->circ);
    orb_polysys_init(d->circ, nu + 7, names);
    free(names);
    fmpq_mpoly_ctx_init(cctx, nc, ORD_LEX);
    for (i = 0; i < nu; i++)
        map[i] = i;
    map[nu] = nu + 7;           /* gamma1 */
    map[nu + 1] = nu + 8;       /* gamma2 */
    fmpq_mpoly_init(P, cctx); fmpq_mpoly_init(Pd, cctx);
    fmpq_mpoly_init(F, cctx); fmpq_mpoly_init(D, cctx);
    fmpq_mpoly_init(W, cctx); fmpq_mpoly_init(L, cctx);
    fmpq_mpoly_init(S, cctx); fmpq_mpoly_init(t, cctx);
    fmpq_mpoly_init(u, cctx);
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
    orb_polysys_add_orbit_parts(d->circ, NULL, t, g, NULL, cctx, "E");
    /* S^2 - lambda1 W */
    fmpq_mpoly_mul(t, S, S, cctx);
    fmpq_mpoly_mul(u, L, W, cctx);
    fmpq_mpoly_sub(t, t, u, cctx);
    orb_polysys_add_orbit_parts(d->circ, NULL, t, g, NULL, cctx, "S");
    for (i = 0; i < 6; i++)
        fmpq_mpoly_clear(out[i], cctx);
    fmpq_mpoly_clear(S, cctx); fmpq_mpoly_clear(t, cctx);
    fmpq_mpoly_clear(u, cctx);
    fmpq_mpoly_clear(g, cctx);
    fmpq_mpoly_ctx_clear(cctx);
    free(map);
}

/* Parts on a polynomial orbit gamma3 = g (gamma2^2 = r): x = x0 +
   gamma2 x1, kept reduced through the products below. */
typedef struct
{
    fmpq_mpoly_t p[2];
}
orbit_elt;

static void elt_init(orbit_elt * x, const fmpq_mpoly_t f,
                     const orb_derived_t d)
{
    fmpq_mpoly_init(x->p[0], d->full_ctx);
    fmpq_mpoly_init(x->p[1], d->full_ctx);
    orb_reduce_orbit(x->p[0], x->p[1], f, d->g, d->full_ctx);
}

static void elt_clear(orbit_elt * x, const fmpq_mpoly_ctx_t c)
{
    fmpq_mpoly_clear(x->p[0], c);
    fmpq_mpoly_clear(x->p[1], c);
}

/* x = x y modulo gamma2^2 = r: (x0 y0 + r x1 y1) + gamma2 (x0 y1 + x1 y0),
   the parts of the product reduced on the orbit. */
static void elt_mul(orbit_elt * x, const orbit_elt * y, const fmpq_mpoly_t r,
                    const fmpq_mpoly_ctx_t c)
{
    fmpq_mpoly_t a, b, t;
    fmpq_mpoly_init(a, c);
    fmpq_mpoly_init(b, c);
    fmpq_mpoly_init(t, c);
    fmpq_mpoly_mul(a, x->p[0], y->p[0], c);
    fmpq_mpoly_mul(t, x->p[1], y->p[1], c);
    fmpq_mpoly_mul(t, t, r, c);
    fmpq_mpoly_add(a, a, t, c);
    fmpq_mpoly_mul(b, x->p[0], y->p[1], c);
    fmpq_mpoly_mul(t, x->p[1], y->p[0], c);
    fmpq_mpoly_add(b, b, t, c);
    fmpq_mpoly_swap(x->p[0], a, c);
    fmpq_mpoly_swap(x->p[1], b, c);
    fmpq_mpoly_clear(a, c);
    fmpq_mpoly_clear(b, c);
    fmpq_mpoly_clear(t, c);
}

/* x = x times f (reduced on the orbit) k times. */
static void elt_mul_poly(orbit_elt * x, const fmpq_mpoly_t f, slong k,
                         const fmpq_mpoly_t r, const orb_derived_t d)
{
    orbit_elt y;
    elt_init(&y, f, d);
    for (; k > 0; k--)
        elt_mul(x, &y, r, d->full_ctx);
    elt_clear(&y, d->full_ctx);
}

/* The parts q[0], q[1] of Q (below) on a polynomial orbit, each factor
   reduced first and every product reduced at once: the normal form
   modulo gamma2^2 = r is unique, so these are the parts of Q reduced
   after expansion, without Q's high powers of gamma2. */
static void q_parts_polynomial(fmpq_mpoly_struct * q, const fmpq_mpoly_t L,
                               const orb_derived_t d)
{
    const fmpq_mpoly_ctx_struct * c = d->full_ctx;
    slong nv = fmpq_mpoly_ctx_nvars(c);
    orbit_elt a, b;
    fmpq_mpoly_t r, one;
    fmpq_mpoly_init(r, c);
    fmpq_mpoly_init(one, c);
    fmpq_mpoly_gen(r, nv - 2, c);
    fmpq_mpoly_mul(r, r, r, c);
    fmpq_mpoly_neg(r, r, c);
    fmpq_mpoly_add_si(r, r, 1, c);
    fmpq_mpoly_mul(one, d->g, d->g, c);
    fmpq_mpoly_sub(r, r, one, c);       /* r = 1 - gamma1^2 - g^2 */
    fmpq_mpoly_one(one, c);
    /* a = (P D F_den)^2 W rho_den^3 */
    elt_init(&a, one, d);
    elt_mul_poly(&a, d->P, 2, r, d);
    elt_mul_poly(&a, d->D, 2, r, d);
    elt_mul_poly(&a, d->F_den, 2, r, d);
    elt_mul_poly(&a, d->W, 1, r, d);
    elt_mul_poly(&a, d->rho_den, 3, r, d);
    /* b = L^3 (Pd F D_den)^2 W_den */
    elt_init(&b, one, d);
    elt_mul_poly(&b, L, 3, r, d);
    elt_mul_poly(&b, d->Pd, 2, r, d);
    elt_mul_poly(&b, d->F, 2, r, d);
    elt_mul_poly(&b, d->D_den, 2, r, d);
    elt_mul_poly(&b, d->W_den, 1, r, d);
    fmpq_mpoly_sub(q + 0, a.p[0], b.p[0], c);
    fmpq_mpoly_sub(q + 1, a.p[1], b.p[1], c);
    elt_clear(&a, c);
    elt_clear(&b, c);
    fmpq_mpoly_clear(r, c);
    fmpq_mpoly_clear(one, c);
}

/* Q = Pn^2 m^3 D^2 W - rn'^3 Pd^2 F^2 on the orbit, in the unknowns of
   d->sys; on a rational orbit, with D, W, F the numerators and their
   denominators Dd, Wd, Fd nonzero there, Pn^2 m^3 D^2 W Fd^2 - rn'^3 Pd^2
   F^2 Dd^2 Wd (m = rho_den, the denominator of rho). */
static void q_form(orb_derived_t d)
{
    static const char * const part4[4] = { "Q00", "Q10", "Q01", "Q11" },
                      * const part2[2] = { "Q0", "Q1" };
    slong nu = d->sys->nvars, np = d->square ? 4 : 2, k;
    const fmpq_mpoly_ctx_struct * c = d->full_ctx;
    fmpq_mpoly_t t, u, L;
    fmpq_mpoly_struct q[4];

    fmpq_mpoly_init(t, c);
    fmpq_mpoly_init(u, c);
    fmpq_mpoly_init(L, c);
    fmpq_mpoly_scalar_div_fmpq(L, d->lambda1, d->rho_scale, c);
    for (k = 0; k < np; k++)
        fmpq_mpoly_init(q + k, c);
    if (!orb_derived_rational(d) && !d->square)
    {
        q_parts_polynomial(q, L, d);
        goto system;
    }
    fmpq_mpoly_mul(t, d->P, d->D, c);
    fmpq_mpoly_mul(t, t, d->F_den, c);
    fmpq_mpoly_mul(t, t, t, c);
    fmpq_mpoly_mul(t, t, d->W, c);
    fmpq_mpoly_pow_ui(u, d->rho_den, 3, c);
    fmpq_mpoly_mul(t, t, u, c);
    fmpq_mpoly_pow_ui(u, L, 3, c);
    fmpq_mpoly_mul(L, d->Pd, d->F, c);
    fmpq_mpoly_mul(L, L, d->D_den, c);
    fmpq_mpoly_mul(L, L, L, c);
    fmpq_mpoly_mul(u, u, L, c);
    fmpq_mpoly_mul(u, u, d->W_den, c);
    fmpq_mpoly_sub(t, t, u, c);
    orb_derived_reduce(q, t, d);
system:
    orb_polysys_clear(d->circ);
    orb_polysys_init(d->circ, nu, (const char * const *) d->sys->names);
    for (k = 0; k < np; k++)
    {
        orb_polysys_add_coeffs(d->circ, q + k, c, -1,
                               d->square ? part4[k] : part2[k]);
        fmpq_mpoly_clear(q + k, c);
    }
    fmpq_mpoly_clear(t, c);
    fmpq_mpoly_clear(u, c);
    fmpq_mpoly_clear(L, c);
}

void _orb_derive_circulating(orb_derived_t d, int flags)
{
    if (orb_derived_is_circle(d)
        && !(flags & ORB_DERIVE_SQUARED))
        s_form(d);
    else
        q_form(d);
    copy_conditions(d);
}

slong orb_derived_nunknowns(const orb_derived_t d)
{
    return fmpq_mpoly_ctx_nvars(d->full_ctx) - 2 - (d->square != 0);
}

int orb_derived_use_circulating(orb_derived_t d)
{
    orb_polysys_struct t;
    if (d->circ->neqs == 0)
        return 1;
    t = *d->sys;
    *d->sys = *d->circ;
    *d->circ = t;
    return 0;
}
