/*
    classify_exact.c: the exact verdicts of the classification that need
    no sampling.  On branches with triangular relations, which have no
    rational points to sample: a univariate triangular relation with no
    real root leaves no real member, and on a circle gamma3 = c one in c
    whose real roots all have |c| > 1 leaves no orbit on the sphere
    (Sturm sequences over Z); so does one in an ansatz constant u of any
    other orbit that is, on the whole branch, the circle gamma3 = u.  On a
    plane gamma3 = c0 + c1 gamma1 whose c0, c1 are numbers on the whole
    branch: 1 + c1^2 - c0^2 < 0 leaves no orbit (the plane misses the
    sphere), = 0 a single point.  On any other curve gamma3 = N/M (M = 1
    for a polynomial) fixed on the branch: no arc when M^2 (1 - gamma1^2)
    - N^2 has no real root of odd multiplicity; on any branch, a
    quadratic R with zero discriminant (a tangent orbit).  On triangular
    branches the same for a plane or curve whose 1 + c1^2 - c0^2 or
    whose coefficients of R are numbers on the branch (found at a point
    near it, proven by exact reduction).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include <flint/fmpz_poly.h>
#include <flint/fmpq_poly.h>
#include <arb_fmpz_poly.h>
#include "classify.h"
#include "certify.h"

/* Sets z to the primitive integer multiple of T (univariate in x). */
static int univariate(fmpz_poly_t z, const fmpq_mpoly_t T, slong x,
                      const fmpq_mpoly_ctx_t ctx)
{
    fmpq_poly_t q;
    int ok;
    fmpq_poly_init(q);
    ok = fmpq_mpoly_is_fmpq_poly(T, x, ctx)
         && fmpq_mpoly_get_fmpq_poly(q, T, x, ctx);
    if (ok)
    {
        fmpq_poly_get_numerator(z, q);
        fmpz_poly_primitive_part(z, z);
    }
    fmpq_poly_clear(q);
    return ok && fmpz_poly_degree(z) > 0;
}

/* The number of real roots of the squarefree z in (-1, 1), or -1 if z
   vanishes at 1 or -1: the positive roots of (1 + y)^d z((1 - y)/(1 + y)). */
static slong roots_in_unit_interval(const fmpz_poly_t z)
{
    slong d = fmpz_poly_degree(z), k, nneg, npos;
    fmpz_poly_t q, a, b, t;
    fmpz_t v, w;
    int ends;
    fmpz_init(v);
    fmpz_init(w);
    fmpz_set_si(v, 1);
    fmpz_poly_evaluate_fmpz(v, z, v);
    fmpz_set_si(w, -1);
    fmpz_poly_evaluate_fmpz(w, z, w);
    ends = fmpz_is_zero(v) || fmpz_is_zero(w);
    fmpz_clear(v);
    fmpz_clear(w);
    if (ends)
        return -1;
    fmpz_poly_init(q);
    fmpz_poly_init(a);
    fmpz_poly_init(b);
    fmpz_poly_init(t);
    for (k = 0; k <= d; k++)
    {
        /* z_k (1 - y)^k (1 + y)^(d - k) */
        fmpz_poly_zero(a);
        fmpz_poly_zero(b);
        fmpz_poly_set_coeff_si(a, 0, 1);
        fmpz_poly_set_coeff_si(a, 1, -1);
        fmpz_poly_set_coeff_si(b, 0, 1);
        fmpz_poly_set_coeff_si(b, 1, 1);
        fmpz_poly_pow(a, a, k);
        fmpz_poly_pow(b, b, d - k);
        fmpz_poly_mul(t, a, b);
        fmpz_poly_scalar_mul_fmpz(t, t, z->coeffs + k);
        fmpz_poly_add(q, q, t);
    }
    /* q(0) = z(1) != 0, and q is squarefree as z is */
    _fmpz_poly_num_real_roots_sturm(&nneg, &npos, q->coeffs, q->length);
    fmpz_poly_clear(q);
    fmpz_poly_clear(a);
    fmpz_poly_clear(b);
    fmpz_poly_clear(t);
    return npos;
}

/* Sets c (in the unknowns of d->sys) to the coefficient of gamma1^k in p
   (in d->full_ctx, free of gamma2 and gamma3). */
static void gamma1_coeff(fmpq_mpoly_t c, const fmpq_mpoly_t p, slong k,
                         const orb_derived_t d)
{
    slong nu = d->sys->nvars, nf = fmpq_mpoly_ctx_nvars(d->full_ctx), i;
    slong * map = malloc(sizeof(slong) * nf);
    ulong ek = (ulong) k;
    fmpq_mpoly_t e;
    for (i = 0; i < nf; i++)
        map[i] = i < nu ? i : -1;
    fmpq_mpoly_init(e, d->full_ctx);
    fmpq_mpoly_get_coeff_vars_ui(e, p, &nu, &ek, 1, d->full_ctx);
    fmpq_mpoly_compose_fmpq_mpoly_gen(c, e, map, d->full_ctx, d->sys->ctx);
    fmpq_mpoly_clear(e, d->full_ctx);
    free(map);
}

/* Returns 1 if the coefficients of gamma1^from, gamma1^(from + 1), ... in
   p (in d->full_ctx) all vanish on b (exact), 0 if not shown. */
static int coeffs_vanish(const fmpq_mpoly_t p, slong from,
                         const orb_branch_t b, const orb_derived_t d)
{
    slong k, deg = fmpq_mpoly_degree_si(p, d->sys->nvars, d->full_ctx);
    fmpq_mpoly_t c;
    int ok = 1;
    fmpq_mpoly_init(c, d->sys->ctx);
    for (k = from; k <= deg && ok; k++)
    {
        gamma1_coeff(c, p, k, d);
        ok = fmpq_mpoly_is_zero(c, d->sys->ctx)
             || orb_branch_check(b, c, 1, d->sys->ctx);
    }
    fmpq_mpoly_clear(c, d->sys->ctx);
    return ok;
}

/* Returns 1 if on b the orbit of d is the circle gamma3 = x (x an unknown
   of d->sys): gamma3 = N/M (M = 1 for a polynomial) and every coefficient
   in gamma1 of N - x M vanishes on b (exact); 0 if not shown, and for
   gamma3^2 = g. */
static int orbit_is_circle_of(const orb_branch_t b, const orb_derived_t d,
                              slong x)
{
    fmpq_mpoly_t e, c;
    int ok;
    if (d->square)
        return 0;
    fmpq_mpoly_init(e, d->full_ctx);
    fmpq_mpoly_init(c, d->full_ctx);
    fmpq_mpoly_gen(c, x, d->full_ctx);
    fmpq_mpoly_mul(c, c, d->g_den, d->full_ctx);
    fmpq_mpoly_sub(e, d->g, c, d->full_ctx);        /* N - x M */
    ok = coeffs_vanish(e, 0, b, d);
    fmpq_mpoly_clear(e, d->full_ctx);
    fmpq_mpoly_clear(c, d->full_ctx);
    return ok;
}

int orb_classify_tri(char * reason, size_t size, const orb_branch_t b,
                     const orb_derived_t d)
{
    const orb_polysys_struct * S = d->sys;
    fmpz_poly_t z;
    slong j;
    int kind = -1;
    fmpz_poly_init(z);
    for (j = 0; j < b->tri->len && kind < 0; j++)
    {
        slong x = b->tri_var[j];
        char * s;
        if (!univariate(z, b->tri->p + j, x, S->ctx))
            continue;
        s = fmpq_mpoly_get_str_pretty(b->tri->p + j,
                                      (const char **) S->names, S->ctx);
        if (fmpz_poly_num_real_roots(z) == 0)
        {
            kind = ORB_CLASS_NONPHYSICAL;
            snprintf(reason, size, "no real member: %s = 0 has no real"
                     " root (Sturm, exact)", s);
        }
        else if (orb_derived_is_circle(d)
                 && strcmp(S->names[x], "c") == 0
                 && roots_in_unit_interval(z) == 0)
        {
            kind = ORB_CLASS_NOARC;
            snprintf(reason, size, "no orbit on the sphere: every real"
                     " root of %s = 0 has |c| > 1 (Sturm, exact)", s);
        }
        else if (!orb_derived_is_circle(d) && roots_in_unit_interval(z) == 0
                 && orbit_is_circle_of(b, d, x))
        {
            kind = ORB_CLASS_NOARC;
            snprintf(reason, size, "no orbit on the sphere: on the whole"
                     " branch the orbit is the circle gamma3 = %s (exact),"
                     " and every real root of %s = 0 has |%s| > 1 (Sturm,"
                     " exact)", S->names[x], s, S->names[x]);
        }
        flint_free(s);
    }
    fmpz_poly_clear(z);
    if (kind < 0)
        kind = orb_classify_tri_real(reason, size, b, d);
    return kind;
}

/* Returns 1 if p has a variable that b leaves free (b without triangular
   relations): then p is not constant on b. */
static int has_free_var(const fmpq_mpoly_t p, const orb_branch_t b,
                        const fmpq_mpoly_ctx_t ctx)
{
    slong x;
    for (x = 0; x < b->nvars; x++)
        if (!orb_branch_is_dependent(b, x)
                && fmpq_mpoly_degree_si(p, x, ctx) > 0)
            return 1;
    return 0;
}

/* The orbit gamma3^2 = a0 + a1 gamma1 (a1 != 0) on the sphere, decided
   exactly: its points are the gamma1 with P = a0 + a1 gamma1 >= 0 and r =
   1 - gamma1^2 - P >= 0.  r is concave with vertex v = -a1/2 and
   discriminant a1^2 + 4 (1 - a0); at the root p = -a0/a1 of P, r(p) = 1 -
   p^2.  With a1 > 0 (P >= 0 right of p) the set is empty iff r has no
   real root, or r(p) < 0 with p right of v (p beyond the larger root),
   and a single point iff r(p) = 0 there; a1 < 0 mirrors it.  Writes the
   reason and returns ORB_CLASS_NOARC for an empty orbit or isolated
   points, -1 when it has an arc. */
static int square_verdict(char * reason, size_t size, const fmpq_t a0,
                          const fmpq_t a1)
{
    fmpq_t disc, p, rp, v, t;
    int kind = -1, side;
    char * s0 = fmpq_get_str(NULL, 10, a0), * s1 = fmpq_get_str(NULL, 10, a1);
    if (fmpq_is_zero(a1))
    {
        flint_free(s0);
        flint_free(s1);
        return -1;
    }
    fmpq_init(disc); fmpq_init(p); fmpq_init(rp); fmpq_init(v);
    fmpq_init(t);
    fmpq_mul(disc, a1, a1);
    fmpq_set_si(t, 1, 1);
    fmpq_sub(t, t, a0);
    fmpq_mul_2exp(t, t, 2);
    fmpq_add(disc, disc, t);
    fmpq_div(p, a0, a1);
    fmpq_neg(p, p);
    fmpq_mul(rp, p, p);
    fmpq_neg(rp, rp);
    fmpq_add_si(rp, rp, 1);
    fmpq_div_2exp(v, a1, 1);
    fmpq_neg(v, v);
    side = fmpq_cmp(p, v) * fmpq_sgn(a1);   /* > 0: p beyond the far root */
    if (fmpq_sgn(disc) < 0)
    {
        kind = ORB_CLASS_NOARC;
        snprintf(reason, size, "gamma3^2 = %s + (%s) gamma1 on the whole"
                 " branch: 1 - gamma1^2 - P < 0 for every gamma1 (exact):"
                 " no orbit on the sphere", s0, s1);
    }
    else if (fmpq_sgn(disc) == 0)
    {
        /* r >= 0 at gamma1 = v only: the points gamma2 = 0, gamma3 =
           +-sqrt(P(v)) if P(v) >= 0 */
        fmpq_mul(t, a1, v);
        fmpq_add(t, t, a0);
        kind = ORB_CLASS_NOARC;
        snprintf(reason, size, "gamma3^2 = %s + (%s) gamma1 on the whole"
                 " branch: 1 - gamma1^2 - P <= 0, zero at one gamma1 only"
                 " (exact): %s", s0, s1, fmpq_sgn(t) < 0 ? "no orbit on"
                 " the sphere" : "the orbit is isolated points (permanent"
                 " rotations at most)");
    }
    else if (side > 0 && fmpq_sgn(rp) <= 0)
    {
        kind = ORB_CLASS_NOARC;
        snprintf(reason, size, "gamma3^2 = %s + (%s) gamma1 on the whole"
                 " branch: P >= 0 and 1 - gamma1^2 - P >= 0 %s (exact)%s",
                 s0, s1, fmpq_sgn(rp) < 0 ? "nowhere together"
                 : "together at one point only", fmpq_sgn(rp) < 0
                 ? ": no orbit on the sphere" : ": the orbit is a point"
                 " (a permanent rotation at most)");
    }
    fmpq_clear(disc); fmpq_clear(p); fmpq_clear(rp); fmpq_clear(v);
    fmpq_clear(t);
    flint_free(s0);
    flint_free(s1);
    return kind;
}

/* Sets q[0..2n) to the values of the coefficients of gamma1^0..n-1 in g
   and then in g_den on b, n = d->g_deg + 1, when each of them is one
   number on the whole branch (proven: no free unknown of b occurs in it
   and it minus its value at a point of b vanishes on b); returns 1 then,
   else 0. */
static int fixed_coeffs(fmpq * q, const orb_branch_t b, const orb_derived_t d)
{
    const orb_polysys_struct * S = d->sys;
    slong nu = S->nvars, nf = fmpq_mpoly_ctx_nvars(d->full_ctx), n, k, t;
    slong * map = malloc(sizeof(slong) * nf);
    fmpq * vals = _fmpq_vec_init(nu > 0 ? nu : 1);
    fmpq ** ptr = malloc(sizeof(fmpq *) * (nu > 0 ? nu : 1));
    fmpq_mpoly_struct * c;
    fmpq_mpoly_t e;
    orb_rand_t r;
    int ok = 1, found = 0;

    n = d->g_deg + 1;
    c = malloc(sizeof(fmpq_mpoly_struct) * 2 * n);
    for (k = 0; k < nf; k++)
        map[k] = k < nu ? k : -1;
    for (k = 0; k < nu; k++)
        ptr[k] = vals + k;
    fmpq_mpoly_init(e, d->full_ctx);
    for (k = 0; k < 2 * n; k++)
    {
        ulong ek = k % n;
        fmpq_mpoly_init(c + k, S->ctx);
        fmpq_mpoly_get_coeff_vars_ui(e, k < n ? d->g : d->g_den, &nu, &ek, 1,
                                     d->full_ctx);
        fmpq_mpoly_compose_fmpq_mpoly_gen(c + k, e, map, d->full_ctx,
                                          S->ctx);
        ok = ok && !has_free_var(c + k, b, S->ctx);
    }
    /* its own stream: the caller's sampling is left as it was */
    orb_rand_init(r, 1);
    for (t = 0; t < 20 && ok && !found; t++)
        found = (orb_branch_point(vals, NULL, b,
                                  (const char * const *) S->names, S->ctx,
                                  r) == 0);
    ok = ok && found;
    for (k = 0; k < 2 * n && ok; k++)
    {
        fmpq_mpoly_evaluate_all_fmpq(q + k, c + k, ptr, S->ctx);
        fmpq_mpoly_sub_fmpq(c + k, c + k, q + k, S->ctx);
        ok = orb_branch_check(b, c + k, 1, S->ctx);
    }
    for (k = 0; k < 2 * n; k++)
        fmpq_mpoly_clear(c + k, S->ctx);
    free(c);
    fmpq_mpoly_clear(e, d->full_ctx);
    _fmpq_vec_clear(vals, nu > 0 ? nu : 1);
    free(ptr);
    free(map);
    return ok;
}

int orb_classify_plane(char * reason, size_t size, const orb_branch_t b,
                       const orb_derived_t d)
{
    slong n = d->g_deg + 1;
    fmpq * q;
    fmpq_t N, a1;
    int kind = -1;

    if ((d->square ? d->g_deg != 1 : d->g_deg > 1) || b->tri->len > 0
            || fmpq_mpoly_is_fmpq(d->g, d->full_ctx)
            || orb_derived_rational(d))
        return -1;
    q = _fmpq_vec_init(2 * n);
    fmpq_init(N);
    fmpq_init(a1);
    if (fixed_coeffs(q, b, d))
    {
        char * s0, * s1, * sn;
        if (n > 1)
            fmpq_set(a1, q + 1);
        s0 = fmpq_get_str(NULL, 10, q + 0);
        s1 = fmpq_get_str(NULL, 10, a1);
        fmpq_mul(N, a1, a1);
        fmpq_add_si(N, N, 1);
        fmpq_submul(N, q + 0, q + 0);
        sn = fmpq_get_str(NULL, 10, N);
        if (d->square)
            kind = square_verdict(reason, size, q + 0, a1);
        else if (fmpq_sgn(N) <= 0 && d->g_deg == 0)
        {
            kind = ORB_CLASS_NOARC;
            snprintf(reason, size, "gamma3 = %s on the whole branch: 1 -"
                     " c^2 = %s (exact)%s", s0, sn, fmpq_sgn(N) < 0
                     ? ", |c| > 1: no orbit on the sphere"
                     : ", |c| = 1: the orbit is a point (a permanent"
                     " rotation at most)");
        }
        else if (fmpq_sgn(N) <= 0)
        {
            kind = ORB_CLASS_NOARC;
            snprintf(reason, size, "the plane gamma3 = %s + (%s) gamma1 on"
                     " the whole branch %s the sphere: 1 + c1^2 - c0^2 = %s"
                     " (exact)%s", s0, s1, fmpq_sgn(N) < 0 ? "misses"
                     : "touches", sn, fmpq_sgn(N) < 0 ? ", no orbit"
                     : ", the orbit is a point (a permanent rotation at"
                     " most)");
        }
        flint_free(s0);
        flint_free(s1);
        flint_free(sn);
    }
    fmpq_clear(N);
    fmpq_clear(a1);
    _fmpq_vec_clear(q, 2 * n);
    return kind;
}

/* The verdict on R = gamma2^2 M^2 = M^2 (1 - gamma1^2) - N^2 when R is
   one polynomial of Q[gamma1] on the whole branch (how that was shown is
   said by how): ORB_CLASS_NOARC with the reason when R <= 0 everywhere
   (leading coefficient < 0, no real root of odd multiplicity: Sturm,
   exact), else -1. */
static int r_verdict(char * reason, size_t size, const fmpq_poly_t R,
                     int m_is_one, const char * how)
{
    fmpz_poly_t z;
    fmpz_poly_factor_t fac;
    slong k;
    int kind = -1, odd_root = 0;
    if (fmpq_poly_is_zero(R))
        return -1;
    fmpz_poly_init(z);
    fmpz_poly_factor_init(fac);
    fmpq_poly_get_numerator(z, R);
    /* the leading coefficient of R is negative for real N, M != 0
       (doc/ansatz.md); R <= 0 everywhere iff no real root has odd
       multiplicity */
    if (fmpz_sgn(fmpz_poly_lead(z)) < 0)
    {
        fmpz_poly_factor_squarefree(fac, z);
        for (k = 0; k < fac->num; k++)
            if (fac->exp[k] % 2 == 1
                && fmpz_poly_num_real_roots(fac->p + k) > 0)
                odd_root = 1;
        if (!odd_root)
        {
            char * s = fmpq_poly_get_str_pretty(R, "gamma1");
            kind = ORB_CLASS_NOARC;
            snprintf(reason, size, "%s, and there gamma2^2%s = %s <= 0"
                     " for every gamma1 (no real root of odd multiplicity:"
                     " Sturm, exact): no arc on the sphere, at most"
                     " isolated points (permanent rotations)", how,
                     m_is_one ? "" : " M^2", s);
            flint_free(s);
        }
    }
    fmpz_poly_factor_clear(fac);
    fmpz_poly_clear(z);
    return kind;
}

int orb_classify_curve(char * reason, size_t size, const orb_branch_t b,
                       const orb_derived_t d)
{
    slong n = d->g_deg + 1, k;
    fmpq * q;
    fmpq_poly_t N, M, R, t;
    int kind = -1;

    if (d->square || b->tri->len > 0
            || (d->g_deg <= 1 && !orb_derived_rational(d)))
        return -1;
    q = _fmpq_vec_init(2 * n);
    if (!fixed_coeffs(q, b, d))
    {
        _fmpq_vec_clear(q, 2 * n);
        return -1;
    }
    fmpq_poly_init(N); fmpq_poly_init(M); fmpq_poly_init(R);
    fmpq_poly_init(t);
    for (k = 0; k < n; k++)
    {
        fmpq_poly_set_coeff_fmpq(N, k, q + k);
        fmpq_poly_set_coeff_fmpq(M, k, q + n + k);
    }
    /* gamma2^2 M^2 = R = M^2 (1 - gamma1^2) - N^2 on the curve */
    fmpq_poly_set_coeff_si(t, 0, 1);
    fmpq_poly_set_coeff_si(t, 2, -1);
    fmpq_poly_mul(R, M, M);
    fmpq_poly_mul(R, R, t);
    fmpq_poly_mul(t, N, N);
    fmpq_poly_sub(R, R, t);
    if (!fmpq_poly_is_zero(M))
        kind = r_verdict(reason, size, R, fmpq_poly_is_one(M),
                         "the orbit is the same curve on the whole branch");
    fmpq_poly_clear(N); fmpq_poly_clear(M); fmpq_poly_clear(R);
    fmpq_poly_clear(t);
    _fmpq_vec_clear(q, 2 * n);
    return kind;
}

/* Sets v to the number p is on the whole of b, found at the point vals
   (exact, or rounded within about 2^-150 of b when rounded: then the
   simplest rational within 2^-100 of p there) and proven by p - v
   vanishing on b (exact); returns 1 then, 0 if not shown. */
static int constant_on(fmpq_t v, const fmpq_mpoly_t p, const fmpq * vals,
                       int rounded, const orb_branch_t b,
                       const fmpq_mpoly_ctx_t ctx)
{
    slong nu = fmpq_mpoly_ctx_nvars(ctx), k;
    fmpq ** ptr = malloc(sizeof(fmpq *) * (nu > 0 ? nu : 1));
    fmpq_mpoly_t e;
    fmpq_t w, lo, hi;
    int ok;
    for (k = 0; k < nu; k++)
        ptr[k] = (fmpq *) vals + k;
    fmpq_init(w);
    fmpq_mpoly_evaluate_all_fmpq(w, p, ptr, ctx);
    if (rounded)
    {
        fmpq_init(lo);
        fmpq_init(hi);
        fmpq_set_si(lo, 1, 1);
        fmpq_div_2exp(lo, lo, 100);
        fmpq_add(hi, w, lo);
        fmpq_sub(lo, w, lo);
        fmpq_simplest_between(v, lo, hi);
        fmpq_clear(lo);
        fmpq_clear(hi);
    }
    else
        fmpq_set(v, w);
    fmpq_mpoly_init(e, ctx);
    fmpq_mpoly_sub_fmpq(e, p, v, ctx);
    ok = orb_branch_check(b, e, 1, ctx);
    fmpq_mpoly_clear(e, ctx);
    fmpq_clear(w);
    free(ptr);
    return ok;
}

/* Returns 1 if the coefficients of gamma1^2, gamma1^3, ... in the
   polynomial g of d vanish on b (exact): the orbit is a plane there. */
static int plane_on(const orb_branch_t b, const orb_derived_t d)
{
    return coeffs_vanish(d->g, 2, b, d);
}

#define ROOT_COMBOS_MAX 256

/* Returns 1 if p < 0 at every real point of b, shown so: p with the
   relations of b substituted (each cleared by an even power of its
   denominator, nonzero on b) must involve the unknowns of univariate
   triangular relations only, and its Arb ball at every combination of
   their real roots (arb_fmpz_poly_complex_roots, as many as Sturm
   counts, at most ROOT_COMBOS_MAX combinations) must be negative.  The real points of b are among those
   combinations. */
static int negative_at_roots(const fmpq_mpoly_t p, const orb_branch_t b,
                             const fmpq_mpoly_ctx_t ctx, slong prec)
{
    slong n = fmpq_mpoly_ctx_nvars(ctx), ntri = b->tri->len, i, j, k;
    slong ncomb = 1, * nreal = flint_calloc(ntri > 0 ? ntri : 1,
                                              sizeof(slong));
    slong * nalloc = flint_calloc(ntri > 0 ? ntri : 1, sizeof(slong));
    acb_ptr * roots = flint_calloc(ntri > 0 ? ntri : 1, sizeof(acb_ptr));
    arb_ptr x = _arb_vec_init(n > 0 ? n : 1);
    fmpq_mpoly_t q, t;
    fmpz_poly_t z;
    arb_t v;
    int ok = ntri > 0;
    fmpq_mpoly_init(q, ctx);
    fmpq_mpoly_init(t, ctx);
    fmpz_poly_init(z);
    arb_init(v);
    fmpq_mpoly_set(q, p, ctx);
    for (i = 0; i < b->nrel; i++)
    {
        slong xv = b->rel_var[i], e = fmpq_mpoly_degree_si(q, xv, ctx);
        if (e <= 0)
            continue;
        orb_solve_subst(t, q, xv, b->rel_num->p + i, b->rel_den->p + i, ctx);
        if (e % 2)
            fmpq_mpoly_mul(t, t, b->rel_den->p + i, ctx);
        fmpq_mpoly_swap(q, t, ctx);
    }
    for (k = 0; k < n && ok; k++)
    {
        int tri = 0;
        for (j = 0; j < ntri; j++)
            tri |= (b->tri_var[j] == k);
        ok = tri || fmpq_mpoly_degree_si(q, k, ctx) <= 0;
    }
    for (j = 0; j < ntri && ok; j++)
    {
        slong dj, m = 0;
        ok = univariate(z, b->tri->p + j, b->tri_var[j], ctx);
        if (!ok)
            break;
        dj = fmpz_poly_degree(z);
        roots[j] = _acb_vec_init(dj);
        nalloc[j] = dj;
        arb_fmpz_poly_complex_roots(roots[j], z, 0, prec);
        for (k = 0; k < dj; k++)
            if (acb_is_real(roots[j] + k))
                acb_swap(roots[j] + m++, roots[j] + k);
        nreal[j] = m;
        ncomb *= m > 0 ? m : 1;
        /* every real root enclosed: as many as Sturm counts (exact) */
        ok = m > 0 && m == fmpz_poly_num_real_roots(z)
             && ncomb <= ROOT_COMBOS_MAX;
    }
    for (i = 0; i < ncomb && ok; i++)
    {
        slong r = i;
        for (j = 0; j < ntri; j++)
        {
            arb_set(x + b->tri_var[j], acb_realref(roots[j] + r % nreal[j]));
            r /= nreal[j];
        }
        orb_cert_mpoly_arb(v, q, x, ctx, prec);
        ok = arb_is_negative(v);
    }
    for (j = 0; j < ntri; j++)
        if (roots[j] != NULL)
            _acb_vec_clear(roots[j], nalloc[j]);
    fmpq_mpoly_clear(q, ctx);
    fmpq_mpoly_clear(t, ctx);
    fmpz_poly_clear(z);
    arb_clear(v);
    _arb_vec_clear(x, n > 0 ? n : 1);
    flint_free(roots);
    flint_free(nreal);
    flint_free(nalloc);
    return ok;
}

int orb_classify_tri_curve(char * reason, size_t size, const orb_branch_t b,
                           const orb_derived_t d)
{
    const orb_polysys_struct * S = d->sys;
    slong nu = S->nvars, k, deg, t;
    fmpq * vals;
    fmpq_mpoly_t R, e, c;
    fmpq_poly_t Rq;
    fmpq_t v;
    orb_rand_t r;
    int kind = -1, ok = 1, st = 1;

    if (d->square || b->tri->len == 0 || orb_derived_is_circle(d))
        return -1;
    vals = _fmpq_vec_init(nu > 0 ? nu : 1);
    fmpq_mpoly_init(R, d->full_ctx);
    fmpq_mpoly_init(e, d->full_ctx);
    fmpq_mpoly_init(c, S->ctx);
    fmpq_poly_init(Rq);
    fmpq_init(v);
    /* R = M^2 (1 - gamma1^2) - N^2 */
    fmpq_mpoly_gen(e, nu, d->full_ctx);
    fmpq_mpoly_mul(e, e, e, d->full_ctx);
    fmpq_mpoly_sub_si(e, e, 1, d->full_ctx);
    fmpq_mpoly_neg(e, e, d->full_ctx);
    fmpq_mpoly_mul(R, d->g_den, d->g_den, d->full_ctx);
    fmpq_mpoly_mul(R, R, e, d->full_ctx);
    fmpq_mpoly_mul(e, d->g, d->g, d->full_ctx);
    fmpq_mpoly_sub(R, R, e, d->full_ctx);
    /* a point of b: its own stream, the caller's sampling left as it was */
    orb_rand_init(r, 1);
    for (t = 0; t < 20 && st != 0 && st != 3; t++)
        st = orb_branch_point_near(vals, b, (const char * const *) S->names,
                                   S->ctx, r);
    ok = (st == 0 || st == 3);
    deg = fmpq_mpoly_degree_si(R, nu, d->full_ctx);
    for (k = 0; k <= deg && ok; k++)
    {
        gamma1_coeff(c, R, k, d);
        ok = constant_on(v, c, vals, st == 3, b, S->ctx);
        fmpq_poly_set_coeff_fmpq(Rq, k, v);
    }
    if (ok)
        kind = r_verdict(reason, size, Rq, fmpq_mpoly_is_one(d->g_den,
                         d->full_ctx), "on the whole branch (its triangular"
                         " relations) the coefficients of gamma2^2 M^2 in"
                         " gamma1 are numbers (shown exactly)");
    else if ((st == 0 || st == 3) && d->g_deg >= 1
             && fmpq_mpoly_is_one(d->g_den, d->full_ctx)
             && plane_on(b, d))
    {
        /* a plane c0 + c1 gamma1 misses the sphere iff 1 + c1^2 - c0^2 <
           0 (the discriminant of R over 4) */
        fmpq_mpoly_t c1;
        fmpq_mpoly_init(c1, S->ctx);
        gamma1_coeff(c, d->g, 0, d);
        gamma1_coeff(c1, d->g, 1, d);
        fmpq_mpoly_mul(c, c, c, S->ctx);
        fmpq_mpoly_mul(c1, c1, c1, S->ctx);
        fmpq_mpoly_sub(c, c1, c, S->ctx);
        fmpq_mpoly_add_si(c, c, 1, S->ctx);         /* 1 + c1^2 - c0^2 */
        if (constant_on(v, c, vals, st == 3, b, S->ctx))
        {
            if (fmpq_sgn(v) < 0)
            {
                char * sv = fmpq_get_str(NULL, 10, v);
                kind = ORB_CLASS_NOARC;
                snprintf(reason, size, "the plane misses the sphere on the"
                         " whole branch: 1 + c1^2 - c0^2 = %s there (shown"
                         " exactly on its triangular relations): no orbit",
                         sv);
                flint_free(sv);
            }
        }
        else if (negative_at_roots(c, b, S->ctx, 128))
        {
            kind = ORB_CLASS_NOARC;
            snprintf(reason, size, "the plane misses the sphere on the"
                     " whole branch: 1 + c1^2 - c0^2 < 0 at every"
                     " combination of the real roots of its triangular"
                     " relations (Arb enclosures at 128 bits): no orbit");
        }
        fmpq_mpoly_clear(c1, S->ctx);
    }
    fmpq_clear(v);
    fmpq_poly_clear(Rq);
    fmpq_mpoly_clear(c, S->ctx);
    fmpq_mpoly_clear(e, d->full_ctx);
    fmpq_mpoly_clear(R, d->full_ctx);
    _fmpq_vec_clear(vals, nu > 0 ? nu : 1);
    return kind;
}

int orb_classify_tangent(char * reason, size_t size, const orb_branch_t b,
                         const orb_derived_t d)
{
    const orb_polysys_struct * S = d->sys;
    slong nu = S->nvars, nf = fmpq_mpoly_ctx_nvars(d->full_ctx), k, top;
    slong * map;
    fmpq_mpoly_ctx_t ext;
    fmpq_mpoly_t N, M, R, t, disc;
    fmpq_mpoly_struct * co;
    int kind = -1;

    /* (a plane gamma3 = c0 + c1 gamma1 records 1 + c1^2 - c0^2 != 0,
       which is this discriminant) */
    if (d->square || orb_derived_is_circle(d)
        || (!orb_derived_rational(d) && d->g_deg <= 1))
        return -1;
    /* R = M^2 (1 - x^2) - N^2 in the unknowns and x = gamma1 */
    fmpq_mpoly_ctx_init(ext, nu + 1, ORD_LEX);
    map = malloc(sizeof(slong) * nf);
    for (k = 0; k < nf; k++)
        map[k] = k <= nu ? k : -1;
    fmpq_mpoly_init(N, ext); fmpq_mpoly_init(M, ext);
    fmpq_mpoly_init(R, ext); fmpq_mpoly_init(t, ext);
    fmpq_mpoly_init(disc, S->ctx);
    fmpq_mpoly_compose_fmpq_mpoly_gen(N, d->g, map, d->full_ctx, ext);
    fmpq_mpoly_compose_fmpq_mpoly_gen(M, d->g_den, map, d->full_ctx, ext);
    fmpq_mpoly_gen(t, nu, ext);
    fmpq_mpoly_mul(t, t, t, ext);
    fmpq_mpoly_neg(t, t, ext);
    fmpq_mpoly_add_si(t, t, 1, ext);
    fmpq_mpoly_mul(R, M, M, ext);
    fmpq_mpoly_mul(R, R, t, ext);
    fmpq_mpoly_mul(t, N, N, ext);
    fmpq_mpoly_sub(R, R, t, ext);
    top = fmpq_mpoly_degree_si(R, nu, ext);
    co = malloc(sizeof(fmpq_mpoly_struct) * (top + 1));
    for (k = 0; k <= top; k++)
    {
        ulong e = k;
        slong x = nu;
        fmpq_mpoly_init(co + k, S->ctx);
        fmpq_mpoly_get_coeff_vars_ui(t, R, &x, &e, 1, ext);
        fmpq_mpoly_compose_fmpq_mpoly_gen(co + k, t, map, ext, S->ctx);
    }
    /* the degree of R in gamma1 on the whole branch */
    while (top > 0 && orb_branch_check(b, co + top, 1, S->ctx))
        top--;
    if (top == 2)
    {
        fmpq_mpoly_mul(disc, co + 1, co + 1, S->ctx);
        fmpq_mpoly_mul(co + 0, co + 0, co + 2, S->ctx);
        fmpq_mpoly_scalar_mul_si(co + 0, co + 0, 4, S->ctx);
        fmpq_mpoly_sub(disc, disc, co + 0, S->ctx);
        if (orb_branch_check(b, disc, 1, S->ctx))
        {
            kind = ORB_CLASS_NOARC;
            snprintf(reason, size, "gamma2^2 M^2 = R is quadratic in gamma1"
                     " on the whole branch with discriminant zero on it"
                     " (exact, the branch's relations substituted): R = a"
                     " (gamma1 - r)^2 with a < 0, so the orbit only touches"
                     " the sphere, at one point at most (a permanent"
                     " rotation at most)");
        }
    }
    for (k = 0; k <= fmpq_mpoly_degree_si(R, nu, ext); k++)
        fmpq_mpoly_clear(co + k, S->ctx);
    free(co);
    fmpq_mpoly_clear(disc, S->ctx);
    fmpq_mpoly_clear(N, ext); fmpq_mpoly_clear(M, ext);
    fmpq_mpoly_clear(R, ext); fmpq_mpoly_clear(t, ext);
    fmpq_mpoly_ctx_clear(ext);
    free(map);
    return kind;
}
