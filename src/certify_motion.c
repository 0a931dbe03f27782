/* certify_motion.c: statements 4 (a real motion) and 5 (modulus, period).

   On the circle gamma3 = c, gamma1dot^2 = gamma2^2 W / lambda1 with W =
   2D(U + h).  Reduced with gamma2^2 = 1 - gamma1^2 - c^2, W = W0 + gamma2
   W1 and lambda1 = L0 + gamma2 L1; when W1 = L1 = 0 at the point,
   gamma1dot^2 = G(gamma1) = (1 - c^2 - gamma1^2) W0 / L0. */
#include <stdlib.h>
#include <string.h>
#include <acb_elliptic.h>
#include <arb_fmpz_poly.h>
#include "certify.h"

/* Sets r to p (free of gamma2) in gamma1 at the point (certify.h). */
void orb_cert_univ(fmpq_poly_t r, const fmpq_mpoly_t p, const orb_cert_t c,
                   const orb_derived_t d)
{
    slong nu = orb_derived_nunknowns(d), i;
    slong nf = fmpq_mpoly_ctx_nvars(d->full_ctx);
    fmpq_poly_struct * v = malloc(sizeof(fmpq_poly_struct) * nf);
    fmpq_poly_struct ** pv = malloc(sizeof(fmpq_poly_struct *) * nf);
    for (i = 0; i < nf; i++)
    {
        fmpq_poly_init(v + i);
        pv[i] = v + i;
        if (i < nu)
            fmpq_poly_set_fmpq(v + i, c->point + i);
    }
    fmpq_poly_set_coeff_si(v + nu, 1, 1);
    fmpq_mpoly_compose_fmpq_poly(r, p, pv, d->full_ctx);
    for (i = 0; i < nf; i++)
        fmpq_poly_clear(v + i);
    free(v);
    free(pv);
}

/* Sets q to the exact rational value of x (certify.h). */
void orb_cert_arf_fmpq(fmpq_t q, const arf_t x)
{
    fmpz_t man, e;
    fmpz_init(man);
    fmpz_init(e);
    arf_get_fmpz_2exp(man, e, x);
    fmpq_set_fmpz(q, man);
    if (fmpz_sgn(e) >= 0)
        fmpq_mul_2exp(q, q, fmpz_get_ui(e));
    else
    {
        fmpz_neg(e, e);
        fmpq_div_2exp(q, q, fmpz_get_ui(e));
    }
    fmpz_clear(man);
    fmpz_clear(e);
}


/* Sets q to a multiple of 2^-64 near a + (b - a) t, the balls a < b; returns
   1 if q is proven strictly between them, 0 otherwise.  q does not depend
   on the precision of a, b once they are narrower than about 2^-64. */
int orb_cert_dyadic_inside(fmpq_t q, const arb_t a, const arb_t b,
                           const fmpq_t t, slong prec)
{
    arb_t x, y;
    arf_t r;
    int ok;
    arb_init(x);
    arb_init(y);
    arf_init(r);
    arb_sub(x, b, a, prec);
    arb_mul_fmpz(x, x, fmpq_numref(t), prec);
    arb_div_fmpz(x, x, fmpq_denref(t), prec);
    arb_add(x, x, a, prec);
    {
        /* round to a multiple of 2^-64 (absolute, so that q does not
           depend on the precision) */
        fmpz_t z;
        fmpz_init(z);
        arf_mul_2exp_si(r, arb_midref(x), 64);
        arf_get_fmpz(z, r, ARF_RND_NEAR);
        fmpq_set_fmpz(q, z);
        fmpq_div_2exp(q, q, 64);
        fmpz_clear(z);
    }
    arb_set_fmpq(y, q, prec);
    ok = arb_lt(a, y) && arb_lt(y, b);
    arb_clear(x);
    arb_clear(y);
    arf_clear(r);
    return ok;
}

/* Returns 1 if the integer numerator of p is squarefree (exact). */
static int squarefree(fmpz_poly_t z, const fmpq_poly_t p)
{
    fmpz_poly_t dz, g;
    int r;
    fmpz_poly_init(dz);
    fmpz_poly_init(g);
    fmpq_poly_get_numerator(z, p);
    fmpz_poly_derivative(dz, z);
    fmpz_poly_gcd(g, z, dz);
    r = fmpz_poly_degree(g) == 0;
    fmpz_poly_clear(dz);
    fmpz_poly_clear(g);
    return r;
}

/* Returns 1 if den is proven positive at q and on the hull of the balls
   a, b (certify.h). */
int orb_cert_poly_positive(const fmpq_poly_t den, const arb_t a,
                           const arb_t b, const fmpq_t q, slong prec)
{
    fmpz_poly_t z, dz, g;
    fmpq_t v;
    acb_ptr r;
    slong n, i;
    int ok;
    fmpq_init(v);
    fmpq_poly_evaluate_fmpq(v, den, q);
    ok = fmpq_sgn(v) > 0;
    fmpq_clear(v);
    if (!ok || fmpq_poly_degree(den) <= 0)
        return ok;
    fmpz_poly_init(z);
    fmpz_poly_init(dz);
    fmpz_poly_init(g);
    fmpq_poly_get_numerator(z, den);
    fmpz_poly_derivative(dz, z);
    fmpz_poly_gcd(g, z, dz);
    fmpz_poly_div(z, z, g);     /* the squarefree part */
    n = fmpz_poly_degree(z);
    r = _acb_vec_init(n);
    arb_fmpz_poly_complex_roots(r, z, 0, prec);
    for (i = 0; i < n && ok; i++)
        if (arb_is_zero(acb_imagref(r + i)))
            ok = arb_lt(acb_realref(r + i), a)
                 || arb_gt(acb_realref(r + i), b);
    _acb_vec_clear(r, n);
    fmpz_poly_clear(z);
    fmpz_poly_clear(dz);
    fmpz_poly_clear(g);
    return ok;
}

/* Sets c->cval to c at the point and w0 + gamma2 w1, l0 + gamma2 l1 to
   W and lambda1 reduced on the circle there, in gamma1 (exact). */
static void circle_parts(fmpq_poly_t w0, fmpq_poly_t w1, fmpq_poly_t l0,
                         fmpq_poly_t l1, orb_cert_t c, const orb_derived_t d)
{
    slong cvar = d->c_known ? -1 : orb_polysys_var(d->sys, "c");
    fmpq_mpoly_t p0, p1;
    fmpq_mpoly_init(p0, d->full_ctx);
    fmpq_mpoly_init(p1, d->full_ctx);
    fmpq_set(c->cval, d->c_known ? d->c_value : c->point + cvar);
    orb_reduce_circle(p0, p1, d->W, cvar, d->c_value, d->full_ctx);
    orb_cert_univ(w0, p0, c, d);
    orb_cert_univ(w1, p1, c, d);
    orb_reduce_circle(p0, p1, d->lambda1, cvar, d->c_value, d->full_ctx);
    orb_cert_univ(l0, p0, c, d);
    orb_cert_univ(l1, p1, c, d);
    fmpq_mpoly_clear(p0, d->full_ctx);
    fmpq_mpoly_clear(p1, d->full_ctx);
}

int orb_cert_circle_forms(orb_cert_t c, const orb_derived_t d)
{
    fmpq_poly_t w0, w1, l0, l1;
    fmpq_t s2;
    int forms;
    fmpq_poly_init(w0);
    fmpq_poly_init(w1);
    fmpq_poly_init(l0);
    fmpq_poly_init(l1);
    fmpq_init(s2);
    circle_parts(w0, w1, l0, l1, c, d);
    fmpq_mul(s2, c->cval, c->cval);
    /* the circle's disproofs (c^2 >= 1, W or lambda1 zero on it) stand;
       otherwise gamma1dot^2 = (1 - c^2 - gamma1^2) W0/L0, even in gamma2,
       must be a quartic over a constant */
    forms = fmpq_poly_is_zero(w1) && fmpq_poly_is_zero(l1)
            && (fmpq_cmp_si(s2, 1) >= 0 || fmpq_poly_is_zero(w0)
                || fmpq_poly_is_zero(l0)
                || (fmpq_poly_degree(w0) == 2
                    && fmpq_poly_degree(l0) == 0));
    fmpq_poly_clear(w0);
    fmpq_poly_clear(w1);
    fmpq_poly_clear(l0);
    fmpq_poly_clear(l1);
    fmpq_clear(s2);
    return forms;
}

void orb_cert_stmt_motion(orb_cert_t c, const orb_derived_t d)
{
    orb_cert_stmt_struct * st = c->st + 3;
    slong i, n, nmot = 0;
    fmpq_poly_t w0, w1, l0, l1, t;
    fmpz_poly_t z;
    fmpq_t q, v, hi, s2;
    arb_t x;
    char name[160];
    int neg = 0, lam = 0;

    if (!c->point_ok)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the point is"
                 " undefined (%s)", c->point_why);
        return;
    }
    fmpq_poly_init(w0);
    fmpq_poly_init(w1);
    fmpq_poly_init(l0);
    fmpq_poly_init(l1);
    fmpq_poly_init(t);
    fmpz_poly_init(z);
    fmpq_init(q);
    fmpq_init(v);
    fmpq_init(hi);
    fmpq_init(s2);
    arb_init(x);
    circle_parts(w0, w1, l0, l1, c, d);
    /* s2 = 1 - c^2 */
    fmpq_mul(s2, c->cval, c->cval);
    fmpq_sub_si(s2, s2, 1);
    fmpq_neg(s2, s2);
    st->status = ORB_CERT_NOTPROVEN;
    if (!fmpq_poly_is_zero(w1) || !fmpq_poly_is_zero(l1))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven:"
                 " gamma1dot^2 depends on the sign of gamma2 (odd part of"
                 " %s nonzero at the point)",
                 fmpq_poly_is_zero(w1) ? "lambda1" : "2D(U + h)");
        goto done;
    }
    if (fmpq_sgn(s2) <= 0)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: c^2 >= 1,"
                 " the circle is empty or a point");
        goto done;
    }
    if (fmpq_poly_is_zero(w0) || fmpq_poly_is_zero(l0))
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: %s vanishes"
                 " identically on the circle at the point",
                 fmpq_poly_is_zero(w0) ? "2D(U + h)" : "lambda1");
        goto done;
    }
    fmpq_poly_set_fmpq(t, s2);
    fmpq_poly_set_coeff_si(t, 2, -1);
    fmpq_poly_mul(c->Gnum, t, w0);
    fmpq_poly_set(c->Gden, l0);
    if (!squarefree(z, c->Gnum))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the"
                 " numerator of G = gamma1dot^2 has a repeated root (exact"
                 " gcd with its derivative)");
        goto done;
    }
    n = fmpz_poly_degree(z);
    c->nroots = n;
    c->roots = _acb_vec_init(n);
    arb_fmpz_poly_complex_roots(c->roots, z, 0, c->prec);
    for (c->nreal = 0; c->nreal < n
         && arb_is_zero(acb_imagref(c->roots + c->nreal)); c->nreal++)
    {
        snprintf(name, sizeof(name), "real root %ld of the numerator of G",
                 (long) c->nreal + 1);
        orb_cert_add_ball(st, name, acb_realref(c->roots + c->nreal), NULL);
    }
    c->ia = -1;
    for (i = 0; i + 1 < c->nreal; i++)
    {
        const arb_struct * a = acb_realref(c->roots + i);
        const arb_struct * b = acb_realref(c->roots + i + 1);
        if (!arb_lt(a, b))
        {
            snprintf(st->reason, sizeof(st->reason), "not proven: root"
                     " balls %ld and %ld overlap", (long) i + 1,
                     (long) i + 2);
            goto done;
        }
        fmpq_set_si(v, 1, 2);
        if (!orb_cert_dyadic_inside(q, a, b, v, c->prec))
        {
            snprintf(st->reason, sizeof(st->reason), "not proven: no"
                     " rational point shown between roots %ld and %ld",
                     (long) i + 1, (long) i + 2);
            goto done;
        }
        fmpq_mul(v, q, q);
        if (fmpq_cmp(v, s2) >= 0)
            continue;           /* outside the circle */
        fmpq_poly_evaluate_fmpq(v, c->Gnum, q);
        if (fmpq_sgn(v) <= 0)
        {
            neg++;
            continue;
        }
        if (!orb_cert_poly_positive(c->Gden, a, b, q, c->prec))
        {
            lam++;
            continue;
        }
        snprintf(name, sizeof(name), "G = gamma1dot^2 at a point of motion"
                 " interval %ld (between roots %ld and %ld)",
                 (long) nmot + 1, (long) i + 1, (long) i + 2);
        fmpq_poly_evaluate_fmpq(v, c->Gnum, q);
        fmpq_poly_evaluate_fmpq(hi, c->Gden, q);
        fmpq_div(v, v, hi);
        arb_set_fmpq(x, v, c->prec);
        orb_cert_add_ball(st, name, x, v);
        if (nmot++ == 0)
            c->ia = i;
    }
    if (nmot > 0)
    {
        c->motion = 1;
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven: gamma1dot^2 = G ="
                 " (1 - c^2 - gamma1^2) W0/lambda1 depends on gamma1 only;"
                 " its numerator (degree %ld) is squarefree (exact) with %ld"
                 " real roots isolated by Arb; G > 0 and lambda1 > 0 on %ld"
                 " interval(s) between consecutive roots inside |gamma1| <"
                 " sqrt(1 - c^2) (exact signs at interior rationals);"
                 " statements 5, 6 use the first", (long) n,
                 (long) c->nreal, (long) nmot);
    }
    else if (lam == 0)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: G = "
                 "gamma1dot^2 < 0 between every two consecutive roots inside"
                 " the circle (exact signs, %ld intervals): no real motion",
                 (long) neg);
    }
    else
        snprintf(st->reason, sizeof(st->reason), "not proven: G > 0 only"
                 " where lambda1 > 0 could not be shown");
done:
    fmpq_poly_clear(w0);
    fmpq_poly_clear(w1);
    fmpq_poly_clear(l0);
    fmpq_poly_clear(l1);
    fmpq_poly_clear(t);
    fmpz_poly_clear(z);
    fmpq_clear(q);
    fmpq_clear(v);
    fmpq_clear(hi);
    fmpq_clear(s2);
    arb_clear(x);
    orb_cert_stmt_period(c);
}
