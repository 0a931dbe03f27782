/* certify_box_motion.c: statement 4 for every point of a box.

   As at a point (certify_motion.c), gamma1dot^2 = G = (1 - c^2 -
   gamma1^2) W0 / L0 where the gamma2-odd parts W1, L1 vanish.  Over the
   box every polynomial is first made exact in the box unknowns: the
   relations substituted (clearing their denominators into a separate
   factor), the other free unknowns set to their values.  W1 and L1
   vanish on the box iff those numerators are the zero polynomial
   (exact).  The coefficients of G in gamma1 are then balls over the box
   (orb_cert_box_eval), the roots of the numerator isolated for every
   point of the box (orb_cert_box_all_roots), and the signs of G and
   lambda1 decided by balls between consecutive roots. */
#include <stdlib.h>
#include <string.h>
#include "certify.h"

/* Everything of G over the box that does not depend on the precision:
   G = (S2 - gamma1^2) (W/Dw) / (L/Dl), S2 = 1 - c^2, N = (S2 -
   gamma1^2) W. */
typedef struct
{
    fmpq_mpoly_t N, W, Dw, L, Dl, S2;
}
gexact_t;

/* G over the box at one precision. */
typedef struct
{
    arb_poly_t gn, gd;          /* numerator, lambda1 */
    orb_cert_bpoly_t w;         /* W (the numerator of W0) */
    int w_set;
    arb_t s2;
}
gballs_t;

static void gballs_init(gballs_t * r)
{
    arb_poly_init(r->gn);
    arb_poly_init(r->gd);
    r->w_set = 0;
    arb_init(r->s2);
}

static void gballs_clear(gballs_t * r)
{
    arb_poly_clear(r->gn);
    arb_poly_clear(r->gd);
    if (r->w_set)
        orb_cert_bpoly_clear(r->w);
    arb_clear(r->s2);
}

/* Sets r at prec; returns 0, or 1 if a denominator's ball contains 0. */
static int gballs(gballs_t * r, const gexact_t * g, const orb_cert_t c,
                  const orb_derived_t d, slong prec)
{
    arb_t dn, dl;
    int bad;
    arb_init(dn);
    arb_init(dl);
    orb_cert_box_eval(dn, g->Dw, c, d->full_ctx, prec);
    orb_cert_box_eval(dl, g->Dl, c, d->full_ctx, prec);
    bad = arb_contains_zero(dn) || arb_contains_zero(dl);
    if (!bad)
    {
        orb_cert_box_univ(r->gn, g->N, dn, c, d, prec);
        orb_cert_bpoly_init(r->w, g->W, c, d, prec);
        r->w_set = 1;
        orb_cert_box_univ(r->gd, g->L, dl, c, d, prec);
        orb_cert_box_eval(r->s2, g->S2, c, d->full_ctx, prec);
    }
    arb_clear(dn);
    arb_clear(dl);
    return bad;
}

/* Sets the text of G (in the box unknowns and gamma1) in c->box. */
static void gtext(orb_cert_t c, const gexact_t * g, const orb_derived_t d)
{
    const char ** nm = malloc(sizeof(char *) * (c->nvars + 2));
    char * s[4];
    slong i, len = 32;
    for (i = 0; i < c->nvars; i++)
        nm[i] = c->names[i];
    nm[c->nvars] = "gamma1";
    nm[c->nvars + 1] = "gamma2";
    s[0] = fmpq_mpoly_get_str_pretty(g->N, nm, d->full_ctx);
    s[1] = fmpq_mpoly_get_str_pretty(g->Dl, nm, d->full_ctx);
    s[2] = fmpq_mpoly_get_str_pretty(g->Dw, nm, d->full_ctx);
    s[3] = fmpq_mpoly_get_str_pretty(g->L, nm, d->full_ctx);
    for (i = 0; i < 4; i++)
        len += strlen(s[i]);
    free(c->box->gtext);
    c->box->gtext = malloc(len);
    snprintf(c->box->gtext, len, "((%s)*(%s))/((%s)*(%s))", s[0], s[1],
             s[2], s[3]);
    for (i = 0; i < 4; i++)
        flint_free(s[i]);
    free(nm);
}

/* Decides the intervals between consecutive real roots (as at a point,
   by balls over the box); sets st's status and reason. */
static void intervals(orb_cert_t c, const arb_t s2, slong deg)
{
    orb_cert_stmt_struct * st = c->st + 3;
    const orb_cert_box_struct * x = c->box;
    slong i, nmot = 0, neg = 0, lam = 0, open = -1;
    fmpq_t q, t;
    arb_t y, gv, lv, w;
    char name[160];
    fmpq_init(q);
    fmpq_init(t);
    arb_init(w);
    arb_init(y);
    arb_init(gv);
    arb_init(lv);
    c->ia = -1;
    fmpq_set_si(t, 1, 2);
    for (i = 0; i + 1 < c->nreal; i++)
    {
        const arb_struct * a = acb_realref(c->roots + i),
                         * b = acb_realref(c->roots + i + 1);
        /* the point q is chosen at sel_prec, shown inside at prec */
        orb_cert_dyadic_inside(q, acb_realref(x->sel_roots + i),
                               acb_realref(x->sel_roots + i + 1), t,
                               c->sel_prec);
        arb_set_fmpq(y, q, c->prec);
        if (!arb_lt(a, y) || !arb_lt(y, b))
        {
            open = i;
            break;
        }
        arb_sqr(lv, y, c->prec);
        if (arb_gt(lv, s2))
            continue;                   /* outside the circle */
        arb_poly_evaluate(gv, x->gnum, y, c->prec);
        arb_poly_evaluate(w, x->gden, y, c->prec);
        arb_div(gv, gv, w, c->prec);
        if (!arb_lt(lv, s2) || (!arb_is_negative(gv)
                                && !arb_is_positive(gv)))
        {
            open = i;
            break;
        }
        if (arb_is_negative(gv))
        {
            neg++;
            continue;
        }
        if (!orb_cert_box_positive(x->gden, a, b, c->prec))
        {
            lam++;
            continue;
        }
        snprintf(name, sizeof(name), "G = gamma1dot^2 at a point of motion"
                 " interval %ld (between roots %ld and %ld)",
                 (long) nmot + 1, (long) i + 1, (long) i + 2);
        orb_cert_add_ball(st, name, gv, NULL);
        if (nmot++ == 0)
            c->ia = i;
    }
    if (open >= 0)
        snprintf(st->reason, sizeof(st->reason), "not proven: between real"
                 " roots %ld and %ld the sign of G or of 1 - c^2 - gamma1^2"
                 " is not decided over the box (or no rational point shown"
                 " between them); split the box", (long) open + 1,
                 (long) open + 2);
    else if (nmot > 0)
    {
        c->motion = 1;
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven for every point"
                 " of the box: W, lambda1 even in gamma2 on it (exact), so"
                 " gamma1dot^2 = G in gamma1 only; its numerator (1 - c^2 -"
                 " gamma1^2) W0 (degree %ld) has exactly %ld real roots,"
                 " simple, each in its ball (+-sqrt(1 - c^2), and W0's in"
                 " disjoint inclusion discs over the box); G > 0, lambda1 > 0"
                 " (balls) on %ld interval(s) between consecutive roots in"
                 " the circle; statements 5, 6 use the first", (long) deg,
                 (long) c->nreal, (long) nmot);
    }
    else if (lam == 0)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: at every point"
                 " of the box G = gamma1dot^2 < 0 between every two"
                 " consecutive roots inside the circle (%ld intervals, ball"
                 " signs): no real motion", (long) neg);
    }
    else
        snprintf(st->reason, sizeof(st->reason), "not proven: G > 0 only"
                 " where lambda1 > 0 could not be shown over the box");
    fmpq_clear(q);
    fmpq_clear(t);
    arb_clear(w);
    arb_clear(y);
    arb_clear(gv);
    arb_clear(lv);
}

/* The exact part; returns 0 to go on (reason set otherwise). */
static int exact_part(gexact_t * g, orb_cert_t c, const orb_derived_t d,
                      const orb_branch_t b)
{
    orb_cert_stmt_struct * st = c->st + 3;
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    slong cvar = d->c_known ? -1 : orb_polysys_var(d->sys, "c");
    fmpq_mpoly_t p0, p1, u, t;
    int r = 1;
    fmpq_mpoly_init(p0, ctx);
    fmpq_mpoly_init(p1, ctx);
    fmpq_mpoly_init(u, ctx);
    fmpq_mpoly_init(t, ctx);
    fmpq_set(c->cval, d->c_known ? d->c_value : c->point + cvar);
    /* S2 = 1 - c^2 */
    if (cvar >= 0)
        fmpq_mpoly_gen(t, cvar, ctx);
    else
        fmpq_mpoly_set_fmpq(t, d->c_value, ctx);
    fmpq_mpoly_mul(t, t, t, ctx);
    fmpq_mpoly_sub_si(t, t, 1, ctx);
    fmpq_mpoly_neg(t, t, ctx);
    orb_cert_box_subst(g->S2, u, t, c, d, b);
    if (!fmpq_mpoly_is_one(u, ctx))
        fmpq_mpoly_zero(g->S2, ctx);    /* c a quotient: not handled */
    /* the gamma2-odd parts W1 (into N) and L1 (into L) */
    orb_reduce_circle(p0, p1, d->W, cvar, d->c_value, ctx);
    orb_cert_box_subst(g->N, u, p1, c, d, b);
    orb_reduce_circle(p1, u, d->lambda1, cvar, d->c_value, ctx);
    orb_cert_box_subst(g->L, g->Dl, u, c, d, b);
    if (!fmpq_mpoly_is_zero(g->N, ctx) || !fmpq_mpoly_is_zero(g->L, ctx))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: gamma1dot^2"
                 " depends on the sign of gamma2 somewhere in the box (the"
                 " odd part of %s does not vanish identically on it)",
                 fmpq_mpoly_is_zero(g->N, ctx) ? "lambda1" : "2D(U + h)");
        goto done;
    }
    if (fmpq_mpoly_is_zero(g->S2, ctx))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: 1 - c^2 over"
                 " the box is not handled (c a quotient, or c^2 = 1)");
        goto done;
    }
    /* W/Dw = W0, L/Dl = L0, N = (S2 - gamma1^2) W */
    orb_cert_box_subst(g->W, g->Dw, p0, c, d, b);
    orb_cert_box_subst(g->L, g->Dl, p1, c, d, b);
    if (fmpq_mpoly_is_zero(g->W, ctx) || fmpq_mpoly_is_zero(g->L, ctx))
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: %s vanishes"
                 " identically on the circle at every point of the box",
                 fmpq_mpoly_is_zero(g->L, ctx) ? "lambda1" : "2D(U + h)");
        goto done;
    }
    fmpq_mpoly_gen(u, c->nvars, ctx);
    fmpq_mpoly_mul(u, u, u, ctx);
    fmpq_mpoly_sub(u, g->S2, u, ctx);
    fmpq_mpoly_mul(g->N, u, g->W, ctx);
    r = 0;
done:
    fmpq_mpoly_clear(p0, ctx);
    fmpq_mpoly_clear(p1, ctx);
    fmpq_mpoly_clear(u, ctx);
    fmpq_mpoly_clear(t, ctx);
    return r;
}

void orb_cert_box_motion(orb_cert_t c, const orb_derived_t d,
                         const orb_branch_t b)
{
    orb_cert_stmt_struct * st = c->st + 3;
    orb_cert_box_struct * x = c->box;
    const fmpq_mpoly_ctx_struct * ctx = d->full_ctx;
    gexact_t g;
    gballs_t r, rs;
    slong i, deg;
    char name[96];

    st->status = ORB_CERT_NOTPROVEN;
    if (c->sel_prec <= 0)
        c->sel_prec = c->prec;
    if (!c->point_ok)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the midpoint"
                 " of the box is undefined (%s)", c->point_why);
        orb_cert_stmt_period(c);
        return;
    }
    fmpq_mpoly_init(g.N, ctx);
    fmpq_mpoly_init(g.W, ctx);
    fmpq_mpoly_init(g.Dw, ctx);
    fmpq_mpoly_init(g.L, ctx);
    fmpq_mpoly_init(g.Dl, ctx);
    fmpq_mpoly_init(g.S2, ctx);
    gballs_init(&r);
    gballs_init(&rs);
    if (exact_part(&g, c, d, b))
        goto done;
    if (gballs(&r, &g, c, d, c->prec) || gballs(&rs, &g, c, d, c->sel_prec))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of a"
                 " denominator of G (from the relations) over the box"
                 " contains 0; split the box");
        goto done;
    }
    if (arb_is_nonpositive(r.s2))
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: c^2 >= 1 at"
                 " every point of the box, the circle is empty or a point");
        goto done;
    }
    deg = fmpq_mpoly_degree_si(g.N, c->nvars, ctx);
    if (!arb_is_positive(r.s2) || !arb_is_positive(rs.s2)
        || arb_poly_degree(r.gn) != deg
        || arb_contains_zero(r.gn->coeffs + deg))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of"
                 " %s over the box contains 0; split the box",
                 arb_is_positive(r.s2) ? "the leading coefficient of the"
                 " numerator of G" : "1 - c^2");
        goto done;
    }
    arb_poly_swap(x->gnum, r.gn);
    arb_poly_swap(x->gden, r.gd);
    gtext(c, &g, d);
    c->nroots = x->sel_nroots = deg;
    c->roots = _acb_vec_init(deg);
    x->sel_roots = _acb_vec_init(deg);
    if (!orb_cert_box_all_roots(c->roots, &c->nreal, r.w, r.s2, c->prec)
        || !orb_cert_box_all_roots(x->sel_roots, &x->sel_nreal, rs.w, rs.s2,
                                   c->sel_prec)
        || x->sel_nreal != c->nreal)
    {
        c->nreal = 0;
        snprintf(st->reason, sizeof(st->reason), "not proven: the roots of"
                 " the numerator of G are not isolated for every point of"
                 " the box (inclusion discs overlap); split the box");
        goto done;
    }
    for (i = 0; i < c->nreal; i++)
    {
        snprintf(name, sizeof(name), "real root %ld of the numerator of G",
                 (long) i + 1);
        orb_cert_add_ball(st, name, acb_realref(c->roots + i), NULL);
    }
    intervals(c, r.s2, deg);
    if (c->motion)
        orb_cert_box_root_motion(c, g.S2, r.w, r.s2, d);
done:
    fmpq_mpoly_clear(g.N, ctx);
    fmpq_mpoly_clear(g.W, ctx);
    fmpq_mpoly_clear(g.Dw, ctx);
    fmpq_mpoly_clear(g.L, ctx);
    fmpq_mpoly_clear(g.Dl, ctx);
    fmpq_mpoly_clear(g.S2, ctx);
    gballs_clear(&r);
    gballs_clear(&rs);
    orb_cert_stmt_period(c);
}
