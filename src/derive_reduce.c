/* derive_reduce.c: reduction modulo the orbit, the coefficients in gamma1,
   and the ansatz parsing of the jobs that handle the circle only. */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "derive.h"

void orb_reduce_orbit(fmpq_mpoly_t p0, fmpq_mpoly_t p1,
                      const fmpq_mpoly_t p, const fmpq_mpoly_t g,
                      const fmpq_mpoly_ctx_t ctx)
{
    orb_reduce_orbit_frac(p0, p1, p, g, NULL, ctx);
}

/* The coefficient of v^k in p (free of v). */
static void coeff_of_power(fmpq_mpoly_t c, const fmpq_mpoly_t p, slong v,
                           ulong k, const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_get_coeff_vars_ui(c, p, &v, &k, 1, ctx);
}

/* Sets s[0], s[1] (initialised) to the parts of p by the parity of its
   degree in variable v, with v^2 replaced by w: p = s[0] + v s[1], one
   product per power of v.  With dp (dp[j] = gd^(2 j), j <= top) the term
   of v^k is also multiplied by dp[top - k div 2]. */
static void split_power(fmpq_mpoly_struct * s, const fmpq_mpoly_t p,
                        slong v, const fmpq_mpoly_t w,
                        const fmpq_mpoly_struct * dp, slong top,
                        const fmpq_mpoly_ctx_t ctx)
{
    slong deg = fmpq_mpoly_degree_si(p, v, ctx), k;
    fmpq_mpoly_t term, wp;
    fmpq_mpoly_init(term, ctx);
    fmpq_mpoly_init(wp, ctx);
    fmpq_mpoly_zero(s + 0, ctx);
    fmpq_mpoly_zero(s + 1, ctx);
    fmpq_mpoly_one(wp, ctx);
    for (k = 0; k <= deg; k++)
    {
        if (k > 0 && k % 2 == 0)
            fmpq_mpoly_mul(wp, wp, w, ctx);     /* w^(k div 2) */
        coeff_of_power(term, p, v, (ulong) k, ctx);
        if (fmpq_mpoly_is_zero(term, ctx))
            continue;
        fmpq_mpoly_mul(term, term, wp, ctx);
        if (dp != NULL)
            fmpq_mpoly_mul(term, term, dp + top - k / 2, ctx);
        fmpq_mpoly_add(s + k % 2, s + k % 2, term, ctx);
    }
    fmpq_mpoly_clear(term, ctx);
    fmpq_mpoly_clear(wp, ctx);
}

void orb_reduce_orbit_frac(fmpq_mpoly_t p0, fmpq_mpoly_t p1,
                           const fmpq_mpoly_t p, const fmpq_mpoly_t g,
                           const fmpq_mpoly_t gd, const fmpq_mpoly_ctx_t ctx)
{
    slong nv = ctx->zctx->minfo->nvars, g1 = nv - 2, g2 = nv - 1, j;
    slong top, deg;
    fmpq_mpoly_t r, term;
    fmpq_mpoly_struct * dp = NULL, s[2];
    int frac = gd != NULL && !fmpq_mpoly_is_one(gd, ctx);

    fmpq_mpoly_init(r, ctx);
    fmpq_mpoly_init(term, ctx);
    fmpq_mpoly_init(s + 0, ctx);
    fmpq_mpoly_init(s + 1, ctx);
    /* r = 1 - gamma1^2 - g^2, or gd^2 (1 - gamma1^2) - g^2 when gamma3 =
       g/gd: then gamma2^2 = r/gd^2 */
    fmpq_mpoly_gen(r, g1, ctx);
    fmpq_mpoly_mul(r, r, r, ctx);
    fmpq_mpoly_neg(r, r, ctx);
    fmpq_mpoly_add_si(r, r, 1, ctx);
    if (frac)
    {
        fmpq_mpoly_mul(r, r, gd, ctx);
        fmpq_mpoly_mul(r, r, gd, ctx);
    }
    fmpq_mpoly_mul(term, g, g, ctx);
    fmpq_mpoly_sub(r, r, term, ctx);
    /* the parts are multiplied by gd^(2 top), top = (deg_gamma2 p) div 2 */
    deg = fmpq_mpoly_degree_si(p, g2, ctx);
    top = deg < 0 ? 0 : deg / 2;
    if (frac)
    {
        /* dp[j] = gd^(2 j), j = 0..top */
        dp = flint_malloc(sizeof(fmpq_mpoly_struct) * (top + 1));
        for (j = 0; j <= top; j++)
        {
            fmpq_mpoly_init(dp + j, ctx);
            if (j == 0)
                fmpq_mpoly_one(dp, ctx);
            else
            {
                fmpq_mpoly_mul(dp + j, dp + j - 1, gd, ctx);
                fmpq_mpoly_mul(dp + j, dp + j, gd, ctx);
            }
        }
    }

    /* gamma2^k = gamma2^(k mod 2) r^(k div 2) (/ gd^(2 (k div 2))); built
       in s so that p0 or p1 may be p */
    split_power(s, p, g2, r, dp, top, ctx);
    fmpq_mpoly_swap(p0, s + 0, ctx);
    fmpq_mpoly_swap(p1, s + 1, ctx);
    if (frac)
    {
        for (j = 0; j <= top; j++)
            fmpq_mpoly_clear(dp + j, ctx);
        flint_free(dp);
    }
    fmpq_mpoly_clear(r, ctx);
    fmpq_mpoly_clear(term, ctx);
    fmpq_mpoly_clear(s + 0, ctx);
    fmpq_mpoly_clear(s + 1, ctx);
}

void orb_reduce_orbit_sq(fmpq_mpoly_struct * q, const fmpq_mpoly_t p,
                         const fmpq_mpoly_t g, const fmpq_mpoly_ctx_t ctx)
{
    slong nv = ctx->zctx->minfo->nvars, i;
    fmpq_mpoly_struct s[2], t[2];
    fmpq_mpoly_t r;

    fmpq_mpoly_init(s + 0, ctx);
    fmpq_mpoly_init(s + 1, ctx);
    fmpq_mpoly_init(t + 0, ctx);
    fmpq_mpoly_init(t + 1, ctx);
    fmpq_mpoly_init(r, ctx);
    /* first gamma3^k = gamma3^(k mod 2) g^(k div 2) */
    split_power(s, p, nv - 1, g, NULL, 0, ctx);
    /* then gamma2^k = gamma2^(k mod 2) r^(k div 2), r = 1 - gamma1^2 - g;
       q may be p: p is not read any more */
    fmpq_mpoly_gen(r, nv - 3, ctx);
    fmpq_mpoly_mul(r, r, r, ctx);
    fmpq_mpoly_add(r, r, g, ctx);
    fmpq_mpoly_neg(r, r, ctx);
    fmpq_mpoly_add_si(r, r, 1, ctx);
    for (i = 0; i < 2; i++)
    {
        /* s[i] = t0 + gamma2 t1: parts 2i (1 or gamma3) and 2i + 1 */
        split_power(t, s + i, nv - 2, r, NULL, 0, ctx);
        fmpq_mpoly_swap(q + 2 * i, t + 0, ctx);
        fmpq_mpoly_swap(q + 2 * i + 1, t + 1, ctx);
    }
    for (i = 0; i < 2; i++)
    {
        fmpq_mpoly_clear(s + i, ctx);
        fmpq_mpoly_clear(t + i, ctx);
    }
    fmpq_mpoly_clear(r, ctx);
}

slong orb_derived_reduce(fmpq_mpoly_struct * q, const fmpq_mpoly_t p,
                         const orb_derived_t d)
{
    if (d->square)
    {
        orb_reduce_orbit_sq(q, p, d->g, d->full_ctx);
        return 4;
    }
    orb_reduce_orbit_frac(q, q + 1, p, d->g, d->g_den, d->full_ctx);
    return 2;
}

void orb_reduce_circle(fmpq_mpoly_t p0, fmpq_mpoly_t p1,
                       const fmpq_mpoly_t p, slong cvar, const fmpq_t cval,
                       const fmpq_mpoly_ctx_t ctx)
{
    fmpq_mpoly_t g;
    fmpq_mpoly_init(g, ctx);
    if (cvar >= 0)
        fmpq_mpoly_gen(g, cvar, ctx);
    else
        fmpq_mpoly_set_fmpq(g, cval, ctx);
    orb_reduce_orbit(p0, p1, p, g, ctx);
    fmpq_mpoly_clear(g, ctx);
}

slong orb_polysys_add_coeffs(orb_polysys_t S, const fmpq_mpoly_t p,
                             const fmpq_mpoly_ctx_t fctx, int parity,
                             const char * prefix)
{
    slong nu = S->nvars, k, deg, added = 0, g1 = nu, i;
    slong nv = fctx->zctx->minfo->nvars;
    slong * map = malloc(sizeof(slong) * nv);
    fmpq_mpoly_t coef, small;
    char origin[96];

    for (i = 0; i < nv; i++)
        map[i] = i < nu ? i : -1;   /* gamma1, gamma2 (gamma3) do not occur */
    fmpq_mpoly_init(coef, fctx);
    fmpq_mpoly_init(small, S->ctx);
    deg = fmpq_mpoly_degree_si(p, g1, fctx);
    for (k = 0; k <= deg; k++)
    {
        ulong e = k;
        if (parity >= 0 && k % 2 != parity)
            continue;
        fmpq_mpoly_get_coeff_vars_ui(coef, p, &g1, &e, 1, fctx);
        if (fmpq_mpoly_is_zero(coef, fctx))
            continue;
        if (nu > 0)
            fmpq_mpoly_compose_fmpq_mpoly_gen(small, coef, map, fctx,
                                              S->ctx);
        else
        {
            /* no unknown left: the coefficient is a number */
            fmpq_t v;
            fmpq_init(v);
            fmpq_mpoly_get_fmpq(v, coef, fctx);
            fmpq_mpoly_set_fmpq(small, v, S->ctx);
            fmpq_clear(v);
        }
        /* monic: independent of how a normal form scaled p */
        fmpq_mpoly_make_monic(small, small, S->ctx);
        snprintf(origin, sizeof(origin), "%s, gamma1^%ld", prefix, k);
        orb_polysys_add_eq(S, small, origin);
        added++;
    }
    fmpq_mpoly_clear(coef, fctx);
    fmpq_mpoly_clear(small, S->ctx);
    free(map);
    return added;
}

slong orb_polysys_add_orbit_parts(orb_polysys_t S, slong * added,
                                  const fmpq_mpoly_t p, const fmpq_mpoly_t g,
                                  const fmpq_mpoly_t gd,
                                  const fmpq_mpoly_ctx_t fctx,
                                  const char * stem)
{
    fmpq_mpoly_t q0, q1;
    char prefix[96];
    slong n0, n1;
    fmpq_mpoly_init(q0, fctx);
    fmpq_mpoly_init(q1, fctx);
    orb_reduce_orbit_frac(q0, q1, p, g, gd, fctx);
    snprintf(prefix, sizeof(prefix), "%s0", stem);
    n0 = orb_polysys_add_coeffs(S, q0, fctx, -1, prefix);
    snprintf(prefix, sizeof(prefix), "%s1", stem);
    n1 = orb_polysys_add_coeffs(S, q1, fctx, -1, prefix);
    if (added != NULL)
    {
        added[0] = n0;
        added[1] = n1;
    }
    fmpq_mpoly_clear(q0, fctx);
    fmpq_mpoly_clear(q1, fctx);
    return n0 + n1;
}

int orb_ansatz_parse(orb_model_t m, const char * text, orb_err_t err)
{
    const char * p = text, * rhs;
    size_t len;
    char buf[256];
    orb_err_t sub;

    while (isspace((unsigned char) *p))
        p++;
    if (strncmp(p, "gamma3", 6) != 0)
        return orb_err_set(err, "--ansatz, column %zu: expected 'gamma3 ="
                           " ...'", (size_t) (p - text) + 1);
    p += 6;
    while (isspace((unsigned char) *p))
        p++;
    if (*p != '=')
        return orb_err_set(err, "--ansatz, column %zu: expected '='",
                           (size_t) (p - text) + 1);
    rhs = p + 1;
    while (isspace((unsigned char) *rhs))
        rhs++;
    len = strlen(rhs);
    while (len > 0 && isspace((unsigned char) rhs[len - 1]))
        len--;
    if (len == 0 || len >= sizeof(buf))
        return orb_err_set(err, "--ansatz, column %zu: expected a constant",
                           (size_t) (rhs - text) + 1);
    memcpy(buf, rhs, len);
    buf[len] = '\0';
    if (strcmp(buf, "c") == 0)
        return 0;
    if (orb_model_set(m, "c", buf, sub))
        return orb_err_set(err, "--ansatz, column %zu: only gamma3 = c or"
                           " gamma3 = a number is supported (%s)",
                           (size_t) (rhs - text) + 1, sub->msg);
    return 0;
}
