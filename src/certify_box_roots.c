/* certify_box_roots.c: the roots of every polynomial of a box
   polynomial (certify.h).

   Let p be a polynomial in gamma1 whose coefficients are polynomials in
   the box unknowns, of degree n with a leading coefficient whose ball
   over the box excludes 0.  Its value at an exact point z is enclosed for
   every point of the box twice: by the ball polynomial (coefficients
   over the box) and by the mean value form p(z, m) + sum_j dp/dx_j (z,
   box) (x_j - m_j) about the midpoint m, which keeps how the
   coefficients vary together; the two are intersected, the real and
   imaginary parts separately (each part obeys the mean value theorem).
   For every point of the box, f = p(., x) then has |f(z)| <= |p(z)| and
   |f'(z)| >= |p'(z)| (upper and lower bounds of those enclosures), so f
   has a root in the closed disc about z of radius n |p(z)| / |p'(z)|
   (Kobayashi's inclusion, as in the documentation of
   _acb_poly_root_inclusion; computed here so that it is plainly over the
   box).  If n such discs, about approximations of the roots of the
   midpoint polynomial, are pairwise disjoint, each holds exactly one root
   of every f, a simple one.  A disc centred on the real axis is
   symmetric about it, so its root is real (f is real: its conjugate is a
   root in the same disc); a disc that does not meet the real axis holds a
   non-real root.  So every f has exactly as many real roots as there are
   real-centred discs, one in each, and no others. */
#include <stdlib.h>
#include "certify.h"
#include <acb_poly.h>

void orb_cert_bpoly_init(orb_cert_bpoly_t p, const fmpq_mpoly_t P,
                         const orb_cert_t c, const orb_derived_t d,
                         slong prec)
{
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    slong g1 = c->nvars, n = fmpq_mpoly_degree_si(P, g1, ctx), i, j, k;
    arb_ptr mid = _arb_vec_init(c->nvars + 2);
    fmpq_mpoly_t C, dC;
    fmpq_mpoly_init(C, ctx);
    fmpq_mpoly_init(dC, ctx);
    p->n = n;
    p->nv = c->box->n;
    p->cm = _arb_vec_init(n + 1);
    p->cb = _arb_vec_init(n + 1);
    p->db = _arb_vec_init((n + 1) * p->nv + 1);
    p->w = _arb_vec_init(p->nv + 1);
    for (i = 0; i < c->nvars; i++)
        arb_set_fmpq(mid + i, c->point + i, prec + 256);
    for (k = 0; k <= n; k++)
    {
        ulong e = k;
        slong g = prec + orb_cert_guard_bits(P, ctx);
        fmpq_mpoly_get_coeff_vars_ui(C, P, &g1, &e, 1, ctx);
        orb_cert_mpoly_arb(p->cm + k, C, mid, ctx, g);
        orb_cert_box_eval(p->cb + k, C, c, ctx, g);
        for (i = 0, j = 0; i < c->nvars; i++)
            if (c->box->var[i])
            {
                fmpq_mpoly_derivative(dC, C, i, ctx);
                orb_cert_mpoly_arb(p->db + j * (n + 1) + k, dC, c->box->x,
                                   ctx, g);
                if (k == 0)
                    arb_sub(p->w + j, c->box->x + i, mid + i, prec);
                j++;
            }
    }
    fmpq_mpoly_clear(C, ctx);
    fmpq_mpoly_clear(dC, ctx);
    _arb_vec_clear(mid, c->nvars + 2);
}

void orb_cert_bpoly_clear(orb_cert_bpoly_t p)
{
    _arb_vec_clear(p->cm, p->n + 1);
    _arb_vec_clear(p->cb, p->n + 1);
    _arb_vec_clear(p->db, (p->n + 1) * p->nv + 1);
    _arb_vec_clear(p->w, p->nv + 1);
}

/* Sets r = sum_k a_k z^k, or its derivative (deriv = 1), by Horner. */
static void horner(acb_t r, arb_srcptr a, slong n, const acb_t z,
                   int deriv, slong prec)
{
    slong k;
    acb_zero(r);
    for (k = n; k >= deriv; k--)
    {
        acb_mul(r, r, z, prec);
        if (deriv)
        {
            arb_t t;
            arb_init(t);
            arb_mul_si(t, a + k, k, prec);
            arb_add(acb_realref(r), acb_realref(r), t, prec);
            arb_clear(t);
        }
        else
            arb_add(acb_realref(r), acb_realref(r), a + k, prec);
    }
}

void orb_cert_bpoly_eval(acb_t res, const orb_cert_bpoly_t p, const acb_t z,
                         int deriv, slong prec)
{
    acb_t t, u;
    arb_t x;
    slong j;
    acb_init(t);
    acb_init(u);
    arb_init(x);
    horner(res, p->cb, p->n, z, deriv, prec);
    horner(t, p->cm, p->n, z, deriv, prec);
    for (j = 0; j < p->nv; j++)
    {
        horner(u, p->db + j * (p->n + 1), p->n, z, deriv, prec);
        acb_mul_arb(u, u, p->w + j, prec);
        acb_add(t, t, u, prec);
    }
    if (arb_intersection(x, acb_realref(res), acb_realref(t), prec))
        arb_swap(x, acb_realref(res));
    if (arb_intersection(x, acb_imagref(res), acb_imagref(t), prec))
        arb_swap(x, acb_imagref(res));
    acb_clear(t);
    acb_clear(u);
    arb_clear(x);
}

int orb_cert_bpoly_droot(acb_t res, const orb_cert_bpoly_t p, const acb_t z,
                         slong j, slong prec)
{
    acb_t d;
    int ok;
    acb_init(d);
    horner(res, p->db + j * (p->n + 1), p->n, z, 0, prec);
    horner(d, p->cb, p->n, z, 1, prec);
    ok = !acb_contains_zero(d);
    acb_div(res, res, d, prec);
    acb_neg(res, res);
    acb_clear(d);
    return ok;
}

/* Sorts the first n entries of r by their real midpoints (insertion). */
static void sort_real(acb_ptr r, slong n)
{
    slong i, j;
    for (i = 1; i < n; i++)
        for (j = i; j > 0 && arf_cmp(arb_midref(acb_realref(r + j - 1)),
                                     arb_midref(acb_realref(r + j))) > 0;
             j--)
            acb_swap(r + j - 1, r + j);
}

/* The disc about the real midpoint of x holds exactly one root of each
   polynomial of p, a real one: halves the radius of x while p takes
   opposite certain signs at the ends (each then has a root between them,
   which is that one). */
static void narrow(arb_t x, const orb_cert_bpoly_t p, slong prec)
{
    arf_t m, e, lo, hi;
    acb_t a, b, ya, yb;
    mag_t r;
    slong k;
    int any = 0;
    arf_init(m);
    arf_init(e);
    arf_init(lo);
    arf_init(hi);
    acb_init(a);
    acb_init(b);
    acb_init(ya);
    acb_init(yb);
    mag_init(r);
    arf_set(m, arb_midref(x));          /* the disc's centre, exact */
    mag_set(r, arb_radref(x));
    for (k = 0; k < 60; k++)
    {
        /* [m - e, m + e] exactly, e = rad/2^(k+1), inside the disc */
        mag_mul_2exp_si(r, r, -1);
        arf_set_mag(e, r);
        arf_sub(arb_midref(acb_realref(a)), m, e, ARF_PREC_EXACT,
                ARF_RND_DOWN);
        arf_add(arb_midref(acb_realref(b)), m, e, ARF_PREC_EXACT,
                ARF_RND_DOWN);
        orb_cert_bpoly_eval(ya, p, a, 0, prec);
        orb_cert_bpoly_eval(yb, p, b, 0, prec);
        if (!(arb_is_positive(acb_realref(ya))
              && arb_is_negative(acb_realref(yb)))
            && !(arb_is_negative(acb_realref(ya))
                 && arb_is_positive(acb_realref(yb))))
            break;
        arf_set(lo, arb_midref(acb_realref(a)));
        arf_set(hi, arb_midref(acb_realref(b)));
        any = 1;
    }
    if (any)
        arb_set_interval_arf(x, lo, hi, prec);
    arf_clear(m);
    arf_clear(e);
    arf_clear(lo);
    arf_clear(hi);
    acb_clear(a);
    acb_clear(b);
    acb_clear(ya);
    acb_clear(yb);
    mag_clear(r);
}

int orb_cert_box_roots(acb_ptr roots, slong * nreal,
                       const orb_cert_bpoly_t p, slong prec)
{
    slong n = p->n, i, j, nr = 0, nc;
    acb_poly_t M;
    acb_ptr z, disc;
    int * isreal, ok = 1;
    acb_t w, v;
    mag_t u, l, rho;

    *nreal = 0;
    if (n < 1 || arb_contains_zero(p->cb + n))
        return 0;
    acb_poly_init(M);
    acb_init(w);
    acb_init(v);
    mag_init(u);
    mag_init(l);
    mag_init(rho);
    z = _acb_vec_init(n);
    disc = _acb_vec_init(n);
    isreal = calloc(n, sizeof(int));
    acb_poly_fit_length(M, n + 1);
    for (i = 0; i <= n; i++)
    {
        acb_zero(M->coeffs + i);
        arf_set(arb_midref(acb_realref(M->coeffs + i)),
                arb_midref(p->cm + i));
    }
    _acb_poly_set_length(M, n + 1);
    acb_poly_find_roots(z, M, NULL, 0, prec);
    for (i = 0; i < n && ok; i++)
    {
        acb_zero(w);
        arf_set(arb_midref(acb_realref(w)), arb_midref(acb_realref(z + i)));
        isreal[i] = arb_contains_zero(acb_imagref(z + i));
        if (!isreal[i])
            arf_set(arb_midref(acb_imagref(w)),
                    arb_midref(acb_imagref(z + i)));
        orb_cert_bpoly_eval(v, p, w, 0, prec);
        acb_get_mag(u, v);
        orb_cert_bpoly_eval(v, p, w, 1, prec);
        acb_get_mag_lower(l, v);
        if (mag_is_zero(l))
        {
            ok = 0;
            break;
        }
        mag_div(rho, u, l);
        mag_mul_ui(rho, rho, n);
        acb_set(disc + i, w);
        mag_set(arb_radref(acb_realref(disc + i)), rho);
        mag_set(arb_radref(acb_imagref(disc + i)), rho);
        if (!isreal[i])
        {
            /* the disc does not meet the real axis */
            arb_get_mag_lower(u, acb_imagref(w));
            ok = mag_cmp(u, rho) > 0;
        }
    }
    /* pairwise disjoint (the squares about the discs are) */
    for (i = 0; i < n && ok; i++)
        for (j = i + 1; j < n && ok; j++)
            ok = !acb_overlaps(disc + i, disc + j);
    if (ok)
    {
        for (i = 0; i < n; i++)
            if (isreal[i])
            {
                acb_set(roots + nr, disc + i);
                arb_zero(acb_imagref(roots + nr));
                narrow(acb_realref(roots + nr), p, prec);
                nr++;
            }
        sort_real(roots, nr);
        for (i = 0, nc = nr; i < n; i++)
            if (!isreal[i])
                acb_set(roots + nc++, disc + i);
        *nreal = nr;
    }
    _acb_vec_clear(z, n);
    _acb_vec_clear(disc, n);
    free(isreal);
    acb_poly_clear(M);
    acb_clear(w);
    acb_clear(v);
    mag_clear(u);
    mag_clear(l);
    mag_clear(rho);
    return ok;
}

int orb_cert_box_all_roots(acb_ptr roots, slong * nreal,
                           const orb_cert_bpoly_t W, const arb_t s2,
                           slong prec)
{
    slong n = W->n, nr, i, j, k;
    acb_ptr w = _acb_vec_init(n + 2);
    int ok = n >= 0 && !arb_contains_zero(W->cb + n);
    *nreal = 0;
    if (ok && n > 0)
        ok = orb_cert_box_roots(w + 2, &nr, W, prec);
    else
        nr = 0;
    if (ok)
    {
        arb_sqrt(acb_realref(w + 1), s2, prec);
        arb_neg(acb_realref(w), acb_realref(w + 1));
        for (i = 0; i < n + 2 && ok; i++)
            for (j = i + 1; j < n + 2 && ok; j++)
                ok = !acb_overlaps(w + i, w + j);
    }
    if (ok)
    {
        /* the nr + 2 real ones, merged in increasing order */
        for (i = 0; i < nr + 2; i++)
            acb_set(roots + i, w + i);
        for (i = 1; i < nr + 2; i++)
            for (k = i; k > 0 && arb_gt(acb_realref(roots + k - 1),
                                        acb_realref(roots + k)); k--)
                acb_swap(roots + k - 1, roots + k);
        for (i = 1; i < nr + 2 && ok; i++)
            ok = arb_lt(acb_realref(roots + i - 1), acb_realref(roots + i));
        for (i = nr + 2; i < n + 2; i++)
            acb_set(roots + i, w + i);
        *nreal = nr + 2;
    }
    _acb_vec_clear(w, n + 2);
    return ok;
}

int orb_cert_box_positive(const arb_poly_t p, const arb_t a, const arb_t b,
                          slong prec)
{
    arf_t lo, hi;
    arb_t x, y, t;
    slong k, n = 64;
    int ok;
    if (arb_poly_degree(p) <= 0)
        return arb_poly_length(p) == 1 && arb_is_positive(p->coeffs);
    arf_init(lo);
    arf_init(hi);
    arb_init(x);
    arb_init(y);
    arb_init(t);
    arb_get_lbound_arf(lo, a, prec);
    arb_get_ubound_arf(hi, b, prec);
    arb_set_interval_arf(x, lo, hi, prec);
    arb_poly_evaluate(y, p, x, prec);
    ok = arb_is_positive(y);
    /* else on n pieces [lo + k w, lo + (k + 1) w], w = (hi - lo)/n */
    for (k = 0; k < n && !ok; k++)
    {
        arb_set_arf(x, hi);
        arb_sub_arf(x, x, lo, prec);
        arb_div_ui(x, x, n, prec);
        arb_mul_ui(t, x, k, prec);
        arb_add_arf(t, t, lo, prec);
        arb_add(y, t, x, prec);
        arb_union(x, t, y, prec);
        arb_poly_evaluate(y, p, x, prec);
        if (!arb_is_positive(y))
            break;
        if (k == n - 1)
            ok = 1;
    }
    arf_clear(lo);
    arf_clear(hi);
    arb_clear(x);
    arb_clear(y);
    arb_clear(t);
    return ok;
}
