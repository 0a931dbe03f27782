/* certify_period.c: statement 5, the elliptic modulus and the period.

   G = a (x - r1)(x - r2)(x - r3)(x - r4) / L0 with L0 constant.  For the
   motion between consecutive real roots,
     int dx / sqrt(|prod|) = g K(m)  (complete, between the two roots):
   four real roots r1 < r2 < r3 < r4, g = 2/sqrt((r3 - r1)(r4 - r2)),
     motion in [r2, r3]:          m = (r3 - r2)(r4 - r1)/((r3 - r1)(r4 - r2)),
     motion in [r1, r2], [r3, r4]: m = (r2 - r1)(r4 - r3)/((r3 - r1)(r4 - r2));
   two real roots r1 < r2 and b1 +- i a1:  A^2 = (r2 - b1)^2 + a1^2,
   B^2 = (r1 - b1)^2 + a1^2, g = 2/sqrt(A B),
     m = ((r2 - r1)^2 - (A - B)^2)/(4 A B).
   The period of gamma1(t) is T = 2 sqrt(L0/|a|) g K(m). */
#include <acb_elliptic.h>
#include "certify.h"

#define R(i) acb_realref(c->roots + (i))

/* Sets t = (x - y). */
static void dif(arb_t t, const arb_t x, const arb_t y, slong prec)
{
    arb_sub(t, x, y, prec);
}

/* Sets m and g for the configuration of c; returns 0, or 1 if it is not
   one of the two handled. */
static int modulus(arb_t m, arb_t g, const orb_cert_t c, slong prec)
{
    arb_t a, b, u, w;
    int bad = 0;
    arb_init(a);
    arb_init(b);
    arb_init(u);
    arb_init(w);
    if (c->nroots == 4 && c->nreal == 4)
    {
        dif(a, R(2), R(0), prec);
        dif(b, R(3), R(1), prec);
        arb_mul(w, a, b, prec);             /* (r3 - r1)(r4 - r2) */
        if (c->ia == 1)
        {
            dif(a, R(2), R(1), prec);
            dif(b, R(3), R(0), prec);
        }
        else
        {
            dif(a, R(1), R(0), prec);
            dif(b, R(3), R(2), prec);
        }
        arb_mul(u, a, b, prec);
        arb_div(m, u, w, prec);
        arb_rsqrt(g, w, prec);
        arb_mul_2exp_si(g, g, 1);
    }
    else if (c->nroots == 4 && c->nreal == 2 && c->ia == 0)
    {
        const arb_struct * b1 = acb_realref(c->roots + 2);
        const arb_struct * a1 = acb_imagref(c->roots + 2);
        arb_t A, B;
        arb_init(A);
        arb_init(B);
        dif(u, R(1), b1, prec);
        arb_sqr(u, u, prec);
        arb_sqr(w, a1, prec);
        arb_add(A, u, w, prec);
        arb_sqrt(A, A, prec);
        dif(u, R(0), b1, prec);
        arb_sqr(u, u, prec);
        arb_add(B, u, w, prec);
        arb_sqrt(B, B, prec);
        dif(u, R(1), R(0), prec);
        arb_sqr(u, u, prec);
        dif(w, A, B, prec);
        arb_sqr(w, w, prec);
        arb_sub(u, u, w, prec);
        arb_mul(w, A, B, prec);
        arb_div(m, u, w, prec);
        arb_mul_2exp_si(m, m, -2);
        arb_rsqrt(g, w, prec);
        arb_mul_2exp_si(g, g, 1);
        arb_clear(A);
        arb_clear(B);
    }
    else
        bad = 1;
    arb_clear(a);
    arb_clear(b);
    arb_clear(u);
    arb_clear(w);
    return bad;
}

void orb_cert_stmt_period(orb_cert_t c)
{
    orb_cert_stmt_struct * st = c->st + 4;
    slong prec = c->prec, need = (slong) (c->in.digits * 3.3219280948873623);
    arb_t m, g, T, s;
    acb_t mc, K;
    fmpq_t a;
    slong dn, dd;

    st->status = ORB_CERT_NOTPROVEN;
    if (!c->motion)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: no motion"
                 " interval (statement 4)");
        return;
    }
    dn = c->box ? arb_poly_degree(c->box->gnum)
                : fmpq_poly_degree(c->Gnum);
    dd = c->box ? arb_poly_degree(c->box->gden)
                : fmpq_poly_degree(c->Gden);
    if (dn != 4 || dd != 0)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the"
                 " quadrature is not of the handled elliptic form (numerator"
                 " degree %ld, lambda1 of degree %ld in gamma1); not"
                 " implemented", (long) dn, (long) dd);
        return;
    }
    arb_init(m);
    arb_init(g);
    arb_init(T);
    arb_init(s);
    acb_init(mc);
    acb_init(K);
    fmpq_init(a);
    if (modulus(m, g, c, prec))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: root"
                 " configuration (%ld real of %ld) with motion between real"
                 " roots %ld, %ld not implemented", (long) c->nreal,
                 (long) c->nroots, (long) c->ia + 1, (long) c->ia + 2);
        goto done;
    }
    if (c->box)
        orb_cert_box_modulus(m, g, c, prec);
    /* s = sqrt(L0 / |a|), a the leading coefficient of Gnum */
    if (c->box)
    {
        arb_abs(s, c->box->gnum->coeffs + 4);
        arb_set(T, c->box->gden->coeffs);
    }
    else
    {
        fmpq_poly_get_coeff_fmpq(a, c->Gnum, 4);
        fmpq_abs(a, a);
        arb_set_fmpq(s, a, prec);
        fmpq_poly_get_coeff_fmpq(a, c->Gden, 0);
        arb_set_fmpq(T, a, prec);
    }
    arb_div(s, T, s, prec);
    arb_sqrt(s, s, prec);
    acb_set_arb(mc, m);
    acb_elliptic_k(K, mc, prec);
    arb_mul(T, s, g, prec);
    arb_mul(T, T, acb_realref(K), prec);
    arb_mul_2exp_si(T, T, 1);
    orb_cert_add_ball(st, "m", m, NULL);
    orb_cert_add_ball(st, "K(m)", acb_realref(K), NULL);
    orb_cert_add_ball(st, "T", T, NULL);
    if (!arb_is_positive(m) || !arb_is_positive(s))
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of"
                 " m does not exclude 0 at %ld bits%s", (long) prec,
                 c->box ? " over the box; split the box" : "");
    else
    {
        arb_sub_ui(g, m, 1, prec);
        if (!arb_is_negative(g))
            snprintf(st->reason, sizeof(st->reason), "not proven: the ball"
                     " of m does not exclude 1 at %ld bits%s", (long) prec,
                     c->box ? " over the box; split the box" : "");
        else if (!arb_is_zero(acb_imagref(K))
                 && !arb_contains_zero(acb_imagref(K)))
            snprintf(st->reason, sizeof(st->reason), "not proven: K(m) is"
                     " not real");
        else if (c->box)
        {
            st->status = ORB_CERT_PROVEN;
            snprintf(st->reason, sizeof(st->reason), "proven for every"
                     " point of the box: 0 < m < 1 (balls over the box), real"
                     " roots %ld of %ld, motion between real roots %ld and"
                     " %ld; T = 2 sqrt(lambda1/|a|) g K(m), the period of"
                     " gamma1(t), as a ball over the box (%ld bits): the"
                     " %ld-digit accuracy asked at a point does not apply to"
                     " a box of positive width", (long) c->nreal,
                     (long) c->nroots, (long) c->ia + 1, (long) c->ia + 2,
                     (long) arb_rel_accuracy_bits(T), (long) c->in.digits);
        }
        else if (arb_rel_accuracy_bits(T) < need)
            snprintf(st->reason, sizeof(st->reason), "not proven: T is"
                     " known to %ld bits only, %ld digits need %ld (precision"
                     " too low)", (long) arb_rel_accuracy_bits(T),
                     (long) c->in.digits, (long) need);
        else
        {
            st->status = ORB_CERT_PROVEN;
            snprintf(st->reason, sizeof(st->reason), "proven: 0 < m < 1"
                     " (balls), real roots %ld of %ld, motion between real"
                     " roots %ld and %ld; T = 2 sqrt(lambda1/|a|) g K(m), the"
                     " period of gamma1(t), as a ball of relative accuracy"
                     " %ld bits >= %ld digits", (long) c->nreal,
                     (long) c->nroots, (long) c->ia + 1, (long) c->ia + 2,
                     (long) arb_rel_accuracy_bits(T), (long) c->in.digits);
        }
    }
done:
    arb_clear(m);
    arb_clear(g);
    arb_clear(T);
    arb_clear(s);
    acb_clear(mc);
    acb_clear(K);
    fmpq_clear(a);
}
