/* certify_orbit.c: statement 6, the Euler equations of (1) along the
   orbit.

   The residual of (1) along the orbit (certify_residual.c) is built once
   symbolically (exact rationals for the parameters; over a box, the
   parameters that vary stay symbols) and evaluated in Arb at sample
   points of the motion: exact balls at a point, balls over the box for
   a box. */
#include <stdlib.h>
#include <string.h>
#include "certify.h"
#include "classify.h"
#include "expr_build.h"

#define NSAMPLES 20
#define NRES 4

static void free_n(sym_expr * x, int n)
{
    int i;
    for (i = 0; i < n; i++)
        sym_free(x[i]);
}

/* Sets g2 and g to balls of gamma2^2 = 1 - c^2 - q^2 and G(q): exact at a
   point, over the box for a box (s2 the ball of 1 - c^2).  Returns 0, or 1
   if either is not shown positive. */
static int at_sample(arb_t g2, arb_t g, const fmpq_t q, const arb_t s2,
                     const orb_cert_t c)
{
    fmpq_t t, u;
    arb_t y, w;
    int bad;
    fmpq_init(t);
    fmpq_init(u);
    arb_init(y);
    arb_init(w);
    if (c->box == NULL)
    {
        fmpq_mul(u, q, q);
        fmpq_mul(t, c->cval, c->cval);
        fmpq_add(t, t, u);
        fmpq_sub_si(t, t, 1);
        fmpq_neg(t, t);
        fmpq_poly_evaluate_fmpq(u, c->Gnum, q);
        arb_set_fmpq(g2, t, c->prec);
        bad = fmpq_sgn(t) <= 0;
        fmpq_poly_evaluate_fmpq(t, c->Gden, q);
        fmpq_div(u, u, t);
        arb_set_fmpq(g, u, c->prec);
        bad |= fmpq_sgn(u) <= 0;
    }
    else
    {
        arb_set_fmpq(y, q, c->prec);
        arb_sqr(w, y, c->prec);
        arb_sub(g2, s2, w, c->prec);
        arb_poly_evaluate(g, c->box->gnum, y, c->prec);
        arb_poly_evaluate(w, c->box->gden, y, c->prec);
        arb_div(g, g, w, c->prec);
        bad = !arb_is_positive(g2) || !arb_is_positive(g);
    }
    fmpq_clear(t);
    fmpq_clear(u);
    arb_clear(y);
    arb_clear(w);
    return bad;
}

/* Evaluates the residuals at gamma1 = q for the four sign choices s of
   (gamma2, v): sets r[NRES s + k]; x[3..] hold the balls of the
   parameters that vary over a box.  Returns 0, 1 if the residual could
   not be evaluated, 2 if gamma2^2 or G is not shown positive there. */
static int at_point(arb_ptr r, const sym_prog prog, const fmpq_t q,
                    const arb_t s2, arb_ptr x, const orb_cert_t c)
{
    arb_struct out[NRES];
    arb_t g2, g;
    int s, k, bad;
    for (k = 0; k < NRES; k++)
        arb_init(out + k);
    arb_init(g2);
    arb_init(g);
    bad = at_sample(g2, g, q, s2, c) ? 2 : 0;
    for (s = 0; s < 4 && !bad; s++)
    {
        arb_set_fmpq(x + 0, q, c->prec);
        arb_sqrt(x + 1, g2, c->prec);
        arb_sqrt(x + 2, g, c->prec);
        if (s & 1)
            arb_neg(x + 1, x + 1);
        if (s & 2)
            arb_neg(x + 2, x + 2);
        if (sym_prog_eval_arb(out, prog, x, c->prec) != SYM_OK)
            bad = 1;
        for (k = 0; k < NRES && !bad; k++)
            arb_set(r + NRES * s + k, out + k);
    }
    for (k = 0; k < NRES; k++)
        arb_clear(out + k);
    arb_clear(g2);
    arb_clear(g);
    return bad;
}

/* Sets the sample q_k, shown inside the motion interval (of every point
   of the box: chosen at sel_prec, shown at prec); returns 0 or 1. */
static int sample(fmpq_t q, slong k, const orb_cert_t c)
{
    fmpq_t t;
    arb_t y;
    int ok;
    fmpq_init(t);
    arb_init(y);
    /* q near ra + (rb - ra) (2k + 1) / (2 NSAMPLES) */
    fmpq_set_si(t, 2 * k + 1, 2 * NSAMPLES);
    if (c->box == NULL)
        ok = orb_cert_dyadic_inside(q, acb_realref(c->roots + c->ia),
                                    acb_realref(c->roots + c->ia + 1), t,
                                    c->prec);
    else
    {
        orb_cert_dyadic_inside(q, acb_realref(c->box->sel_roots + c->ia),
                               acb_realref(c->box->sel_roots + c->ia + 1),
                               t, c->sel_prec);
        arb_set_fmpq(y, q, c->prec);
        ok = arb_lt(acb_realref(c->roots + c->ia), y)
             && arb_lt(y, acb_realref(c->roots + c->ia + 1));
    }
    fmpq_clear(t);
    arb_clear(y);
    return !ok;
}

/* The unknowns that vary over the box, as symbols (nv of them, in
   vars[3..]) and their balls (x[3..]); m2 leaves them unknown.  Returns
   1 if c varies. */
static int varying(sym_expr * vars, arb_ptr x, slong * nv, orb_model_t m2,
                   const orb_cert_t c)
{
    slong i;
    int cv = 0;
    *nv = 0;
    for (i = 0; c->box != NULL && i < c->nvars; i++)
        if (c->box->vary[i])
        {
            int k = orb_param_index(c->names[i]);
            if (k >= 0)
                m2->known[k] = 0;
            cv |= strcmp(c->names[i], "c") == 0;
            vars[3 + *nv] = NULL;
            sym_symbol(vars + 3 + *nv, c->names[i]);
            arb_set(x + 3 + *nv, c->box->x + i);
            (*nv)++;
        }
    return cv;
}

void orb_cert_stmt_orbit(orb_cert_t c, const orb_model_t m,
                         const orb_derived_t d)
{
    static const char * const comp[NRES] =
    {
        "Euler 1", "Euler 2", "Euler 3", "energy - h"
    };
    orb_cert_stmt_struct * st = c->st + 5;
    sym_expr res[NRES], * vars;
    sym_prog prog = NULL;
    orb_model_t m2;
    xb_t b;
    arb_ptr r, x;
    arb_t s2;
    fmpq_t q;
    mag_t tol, rad;
    slong k, i, nv, bad = -1, wide = -1, tdig = c->in.digits - 10;
    int cv;
    char name[128];

    st->status = ORB_CERT_NOTPROVEN;
    if (!c->motion)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: no motion"
                 " interval (statement 4)");
        return;
    }
    vars = malloc(sizeof(sym_expr) * (c->nvars + 4));
    x = _arb_vec_init(c->nvars + 4);
    arb_init(s2);
    orb_model_init(m2);
    orb_model_set_point(m2, m, d, c->point);
    cv = varying(vars, x, &nv, m2, c);
    /* s2 = 1 - c^2 (over the box) */
    if (cv)
        arb_set(s2, c->box->x + orb_polysys_var(d->sys, "c"));
    else
        arb_set_fmpq(s2, c->cval, c->prec);
    arb_sqr(s2, s2, c->prec);
    arb_sub_ui(s2, s2, 1, c->prec);
    arb_neg(s2, s2);
    xb_init(b);
    if (orb_cert_residual(res, m2, c, cv, b))
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: building the"
                 " residual failed: %.400s", b->msg);
        orb_model_clear(m2);
        free_n(vars + 3, nv);
        goto clean;
    }
    orb_model_clear(m2);
    sym_symbol(vars + 0, "gamma1");
    sym_symbol(vars + 1, "gamma2");
    sym_symbol(vars + 2, "v");
    k = sym_compile_vec(&prog, NRES, res, 3 + nv, vars);
    free_n(res, NRES);
    free_n(vars, 3 + nv);
    if (k != SYM_OK)
    {
        snprintf(st->reason, sizeof(st->reason), "not proven: compiling the"
                 " residual failed: %s", sym_last_error());
        goto clean;
    }
    r = _arb_vec_init(4 * NRES);
    fmpq_init(q);
    mag_init(tol);
    mag_init(rad);
    mag_set_ui(tol, 10);
    mag_pow_ui_lower(tol, tol, tdig > 0 ? tdig : 0);
    mag_inv_lower(tol, tol);
    for (k = 0; k < NSAMPLES && bad < 0; k++)
    {
        if (sample(q, k, c))
        {
            snprintf(st->reason, sizeof(st->reason), "not proven: sample"
                     " %ld not shown inside the interval", (long) k + 1);
            goto done;
        }
        arb_set_fmpq(r, q, c->prec);
        snprintf(name, sizeof(name), "sample %ld: gamma1", (long) k + 1);
        orb_cert_add_ball(st, name, r, q);
        if ((i = at_point(r, prog, q, s2, x, c)) != 0)
        {
            if (i == 2)
                snprintf(st->reason, sizeof(st->reason), "not proven:"
                         " gamma2^2 or G = gamma1dot^2 is not shown positive"
                         " at sample %ld%s", (long) k + 1, c->box ? " over"
                         " the box; split the box" : "");
            else
                snprintf(st->reason, sizeof(st->reason), "not proven: the"
                         " residual could not be evaluated at sample %ld"
                         " (%s)", (long) k + 1, sym_last_error());
            goto done;
        }
        for (i = 0; i < 4 * NRES; i++)
        {
            snprintf(name, sizeof(name), "sample %ld, gamma2 %c 0, gamma1dot"
                     " %c 0: %s residual", (long) k + 1,
                     (i / NRES) & 1 ? '<' : '>', (i / NRES) & 2 ? '<' : '>',
                     comp[i % NRES]);
            orb_cert_add_ball(st, name, r + i, NULL);
            arb_get_mag(rad, r + i);
            if (bad < 0 && !arb_contains_zero(r + i))
                bad = st->nballs - 1;
            if (wide < 0 && mag_cmp(rad, tol) > 0)
                wide = st->nballs - 1;
        }
    }
    if (bad >= 0)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: the ball of"
                 " the %s excludes 0%s: (1) fails there",
                 st->balls[bad].name, c->box ? " over the box" : "");
    }
    else if (c->box != NULL)
    {
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven for every point"
                 " of the box: at %d rational sample points gamma1 inside"
                 " the motion interval of every point of the box, for both"
                 " signs of gamma2 and of gamma1dot = +-sqrt(G), each"
                 " component of the Euler equations of (1) and energy - h"
                 " lies in a ball over the box containing 0 (its radius"
                 " reflects the box: the bound 10^-%ld is for a point)",
                 NSAMPLES, (long) tdig);
    }
    else if (wide >= 0)
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of"
                 " the %s contains 0 but exceeds 10^-%ld (precision too"
                 " low)", st->balls[wide].name, (long) tdig);
    else
    {
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven: at %d rational"
                 " sample points gamma1 inside the motion interval, for both"
                 " signs of gamma2 and of gamma1dot = +-sqrt(G), each"
                 " component of the Euler equations of (1) and energy - h"
                 " lies in a ball containing 0 of radius <= 10^-%ld: the"
                 " residual is bounded by that there (balls bound, they"
                 " cannot show an exact zero)", NSAMPLES, (long) tdig);
    }
done:
    _arb_vec_clear(r, 4 * NRES);
    fmpq_clear(q);
    mag_clear(tol);
    mag_clear(rad);
    sym_prog_free(prog);
clean:
    free(vars);
    _arb_vec_clear(x, c->nvars + 4);
    arb_clear(s2);
}
