/* certify_box_period.c: how the roots of G move over a box, and the
   modulus m and the factor g of statement 5 in the mean value form
   (certify.h).

   The roots r_i(x) of the numerator (S2 - gamma1^2) W0 of G are, for
   every point x of the box, simple and each in its enclosure (statement
   4), so by the implicit function theorem a root of W0 moves with
   dr/dx_j = -(dW0/dx_j)(r) / W0'(r), and +-sqrt(S2) with dS2/dx_j / (2
   r); both are evaluated over the root's enclosure and the box.  By the
   mean value theorem (the real and imaginary parts separately) r(x) is
   then in r(mid) + sum_j dr/dx_j (box) (x_j - m_j): the enclosures are
   narrowed by that (twice, the derivatives again over the narrower
   ones).  m = M(r(x)) is in M(r(mid)) + sum_j dm/dx_j (box) (x_j - m_j),
   the derivative by the chain rule in dual numbers (value, derivative)
   along the formulas of certify_period.c, a non-real root entering by
   its real and imaginary parts.  This follows how the roots move
   together, and is far narrower than M of the enclosures, which treats
   them as independent.  The same for g. */
#include <stdlib.h>
#include "certify.h"

/* Sets c->box->droots: the derivatives of the roots over the box and
   their enclosures; -sqrt(S2), sqrt(S2) (issq) move with dS2/dx_j / (2
   root), a root of W0 with -(dW/dx_j)/W'.  Returns 0 if not shown. */
static int droots(orb_cert_t c, const int * issq, const fmpq_mpoly_t S2,
                  const orb_cert_bpoly_t w, const orb_derived_t d)
{
    orb_cert_box_struct * x = c->box;
    slong i, j, k, n = c->nroots;
    fmpq_mpoly_t dS;
    arb_t ds;
    int ok = 1;
    arb_init(ds);
    fmpq_mpoly_init(dS, d->full_ctx);
    for (i = 0, j = 0; i < c->nvars && ok; i++)
    {
        if (!x->var[i])
            continue;
        fmpq_mpoly_derivative(dS, S2, i, d->full_ctx);
        orb_cert_mpoly_arb(ds, dS, x->x, d->full_ctx, c->prec);
        for (k = 0; k < n && ok; k++)
        {
            acb_ptr e = x->droots + j * n + k;
            if (issq[k])
            {
                acb_zero(e);
                arb_div(acb_realref(e), ds, acb_realref(c->roots + k),
                        c->prec);
                arb_mul_2exp_si(acb_realref(e), acb_realref(e), -1);
            }
            else
                ok = orb_cert_bpoly_droot(e, w, c->roots + k, j, c->prec);
        }
        j++;
    }
    arb_clear(ds);
    fmpq_mpoly_clear(dS, d->full_ctx);
    return ok;
}

/* Narrows each root's enclosure to its intersection with the mean value
   form root(mid) + sum_j droot/dx_j (box) (x_j - m_j) (the parts
   separately; the root at the midpoint is the one enclosure of the
   midpoint's roots that meets it). */
static void refine(orb_cert_t c)
{
    const orb_cert_box_struct * x = c->box;
    slong i, j, k, n = c->nroots;
    acb_t t;
    arb_t u;
    acb_init(t);
    arb_init(u);
    for (i = 0; i < n; i++)
    {
        slong hit = -1, nhit = 0;
        for (k = 0; k < n; k++)
            if (acb_overlaps(c->roots + i, x->mroots + k))
                hit = k, nhit++;
        if (nhit != 1)
            continue;           /* then it would not be known which */
        acb_set(t, x->mroots + hit);
        for (j = 0; j < x->n; j++)
            acb_addmul_arb(t, x->droots + j * n + i, x->dw + j, c->prec);
        if (arb_intersection(u, acb_realref(t), acb_realref(c->roots + i),
                             c->prec))
            arb_swap(u, acb_realref(c->roots + i));
        if (!arb_is_zero(acb_imagref(c->roots + i))
            && arb_intersection(u, acb_imagref(t),
                                acb_imagref(c->roots + i), c->prec))
            arb_swap(u, acb_imagref(c->roots + i));
    }
    acb_clear(t);
    arb_clear(u);
}

void orb_cert_box_root_motion(orb_cert_t c, const fmpq_mpoly_t S2,
                              const orb_cert_bpoly_t w, const arb_t s2,
                              const orb_derived_t d)
{
    orb_cert_box_struct * x = c->box;
    orb_cert_bpoly_t wm;
    arb_ptr mid = _arb_vec_init(c->nvars + 2);
    arb_t sq, s2m;
    slong i, n = c->nroots, nr;
    int * issq, ok = 1, pass;
    /* the midpoint: its coefficients, no box */
    *wm = *w;
    wm->cb = w->cm;
    wm->nv = 0;
    arb_init(s2m);
    for (i = 0; i < c->nvars; i++)
        arb_set_fmpq(mid + i, c->point + i, c->prec + 256);
    orb_cert_mpoly_arb(s2m, S2, mid, d->full_ctx, c->prec);
    x->mroots = _acb_vec_init(n);
    if (!orb_cert_box_all_roots(x->mroots, &nr, wm, s2m, c->prec)
        || nr != c->nreal)
    {
        _acb_vec_clear(x->mroots, n);
        x->mroots = NULL;
    }
    arb_clear(s2m);
    _arb_vec_clear(mid, c->nvars + 2);
    if (x->mroots == NULL)
        return;
    /* which roots are -+sqrt(S2), as all_roots set them */
    issq = calloc(n, sizeof(int));
    arb_init(sq);
    arb_sqrt(sq, s2, c->prec);
    for (i = 0; i < c->nreal; i++)
    {
        issq[i] = arb_equal(acb_realref(c->roots + i), sq);
        arb_neg(sq, sq);
        issq[i] |= arb_equal(acb_realref(c->roots + i), sq);
        arb_neg(sq, sq);
    }
    arb_clear(sq);
    x->dw = _arb_vec_init(x->n);
    _arb_vec_set(x->dw, w->w, x->n);
    x->droots = _acb_vec_init(n * x->n);
    for (pass = 0; pass < 3 && ok; pass++)
    {
        ok = droots(c, issq, S2, w, d);
        if (ok && pass < 2)
            refine(c);
    }
    if (!ok)
    {
        _acb_vec_clear(x->droots, n * x->n);
        x->droots = NULL;
    }
    free(issq);
}

/* A dual number: x[0] the value, x[1] the derivative. */
static void d_sub(arb_ptr r, arb_srcptr a, arb_srcptr b, slong prec)
{
    arb_sub(r, a, b, prec);
    arb_sub(r + 1, a + 1, b + 1, prec);
}

static void d_add(arb_ptr r, arb_srcptr a, arb_srcptr b, slong prec)
{
    arb_add(r, a, b, prec);
    arb_add(r + 1, a + 1, b + 1, prec);
}

static void d_mul(arb_ptr r, arb_srcptr a, arb_srcptr b, slong prec)
{
    arb_t t;
    arb_init(t);
    arb_mul(t, a, b + 1, prec);
    arb_addmul(t, a + 1, b, prec);
    arb_mul(r, a, b, prec);
    arb_swap(r + 1, t);
    arb_clear(t);
}

static void d_div(arb_ptr r, arb_srcptr a, arb_srcptr b, slong prec)
{
    arb_t q, t;
    arb_init(q);
    arb_init(t);
    arb_div(q, a, b, prec);             /* (a/b)' = (a' - (a/b) b')/b */
    arb_mul(t, q, b + 1, prec);
    arb_sub(t, a + 1, t, prec);
    arb_div(r + 1, t, b, prec);
    arb_swap(r, q);
    arb_clear(q);
    arb_clear(t);
}

static void d_sqrt(arb_ptr r, arb_srcptr a, slong prec)
{
    arb_sqrt(r, a, prec);
    arb_div(r + 1, a + 1, r, prec);
    arb_mul_2exp_si(r + 1, r + 1, -1);
}

/* Sets the duals m and g from the duals of the real roots R[0..4) (or of
   r1, r2, b1, a1 when only two are real); returns 0, or 1 if the
   configuration is not handled. */
static int modulus(arb_ptr m, arb_ptr g, arb_ptr R, const orb_cert_t c,
                   slong prec)
{
    arb_ptr a = _arb_vec_init(2), b = _arb_vec_init(2),
            u = _arb_vec_init(2), w = _arb_vec_init(2);
    int bad = 0;
    if (c->nreal == 4)
    {
        d_sub(a, R + 4, R + 0, prec);
        d_sub(b, R + 6, R + 2, prec);
        d_mul(w, a, b, prec);               /* (r3 - r1)(r4 - r2) */
        d_sub(a, R + (c->ia == 1 ? 4 : 2), R + (c->ia == 1 ? 2 : 0), prec);
        d_sub(b, R + 6, R + (c->ia == 1 ? 0 : 4), prec);
        d_mul(u, a, b, prec);
        d_div(m, u, w, prec);
    }
    else if (c->nreal == 2 && c->ia == 0)
    {
        /* R = r1, r2, b1, a1 */
        d_sub(u, R + 2, R + 4, prec);
        d_mul(u, u, u, prec);
        d_mul(w, R + 6, R + 6, prec);
        d_add(a, u, w, prec);
        d_sqrt(a, a, prec);                 /* A */
        d_sub(u, R + 0, R + 4, prec);
        d_mul(u, u, u, prec);
        d_add(b, u, w, prec);
        d_sqrt(b, b, prec);                 /* B */
        d_sub(u, R + 2, R + 0, prec);
        d_mul(u, u, u, prec);
        d_sub(w, a, b, prec);
        d_mul(w, w, w, prec);
        d_sub(u, u, w, prec);
        d_mul(w, a, b, prec);               /* A B */
        d_div(m, u, w, prec);
        arb_mul_2exp_si(m, m, -2);
        arb_mul_2exp_si(m + 1, m + 1, -2);
    }
    else
        bad = 1;
    if (!bad)
    {
        /* g = 2 / sqrt(w) */
        d_sqrt(g, w, prec);
        arb_one(a);
        arb_zero(a + 1);
        d_div(g, a, g, prec);
        arb_mul_2exp_si(g, g, 1);
        arb_mul_2exp_si(g + 1, g + 1, 1);
    }
    _arb_vec_clear(a, 2);
    _arb_vec_clear(b, 2);
    _arb_vec_clear(u, 2);
    _arb_vec_clear(w, 2);
    return bad;
}

/* Sets the dual inputs from the roots r (and their derivatives dr, or 0
   when dr is NULL). */
static void inputs(arb_ptr R, acb_srcptr r, acb_srcptr dr,
                   const orb_cert_t c)
{
    slong i;
    for (i = 0; i < 4; i++)
    {
        const acb_struct * x = r + (i < c->nreal ? i : c->nreal);
        const acb_struct * dx = dr ? dr + (i < c->nreal ? i : c->nreal)
                                   : NULL;
        int im = i >= c->nreal && i == 3;
        arb_set(R + 2 * i, im ? acb_imagref(x) : acb_realref(x));
        if (dx == NULL)
            arb_zero(R + 2 * i + 1);
        else
            arb_set(R + 2 * i + 1, im ? acb_imagref(dx) : acb_realref(dx));
    }
}

void orb_cert_box_modulus(arb_t m, arb_t g, const orb_cert_t c, slong prec)
{
    const orb_cert_box_struct * x = c->box;
    arb_ptr R = _arb_vec_init(8), dm = _arb_vec_init(2),
            dg = _arb_vec_init(2);
    arb_t mc, gc, t;
    slong j;
    int bad;
    if (x->mroots == NULL || x->droots == NULL || c->nroots != 4)
    {
        _arb_vec_clear(R, 8);
        _arb_vec_clear(dm, 2);
        _arb_vec_clear(dg, 2);
        return;
    }
    arb_init(mc);
    arb_init(gc);
    arb_init(t);
    inputs(R, x->mroots, NULL, c);
    bad = modulus(dm, dg, R, c, prec);
    arb_set(mc, dm);
    arb_set(gc, dg);
    for (j = 0; j < x->n && !bad; j++)
    {
        inputs(R, c->roots, x->droots + j * c->nroots, c);
        bad = modulus(dm, dg, R, c, prec);
        arb_addmul(mc, dm + 1, x->dw + j, prec);
        arb_addmul(gc, dg + 1, x->dw + j, prec);
    }
    if (!bad && arb_intersection(t, m, mc, prec))
        arb_swap(m, t);
    if (!bad && arb_intersection(t, g, gc, prec))
        arb_swap(g, t);
    arb_clear(mc);
    arb_clear(gc);
    arb_clear(t);
    _arb_vec_clear(R, 8);
    _arb_vec_clear(dm, 2);
    _arb_vec_clear(dg, 2);
}
