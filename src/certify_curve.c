/*
    certify_curve.c: statements 4 to 6 of a certificate on an orbit other
    than the circle: gamma3 = P(gamma1), gamma3 = N/M, gamma3^2 = P
    (doc/certificate.md, "Curves").

    4 a real motion exists on the orbit: a dyadic gamma1 = q where the
      orbit has a point with gamma2 != 0 (exact rational comparisons), and
      there gamma1dot^2 = 2D(U + h) gamma2^2/rho > 0 with rho > 0 for one
      choice of the signs of gamma2 (and gamma3), by Arb balls;
    5 the period of gamma1(t) for that motion (certify_curve_period.c);
    6 the direct route from (1) (verify/direct_circle.c), which does not
      use (5), vanishes exactly at the point.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include "certify.h"
#include "direct.h"

const char * const orb_cert_curve_titles[3] =
{
    "a real motion exists on the orbit of the ansatz",
    "the period of gamma1(t) for that motion",
    "the equations of the direct route from (1) vanish exactly at the point"
};

const char * const orb_cert_circ_titles[3] =
{
    "a real motion one way round the orbit of the ansatz exists, in the"
    " direction stated",
    "the period of gamma1(t) for that motion",
    "the equations of the direct route from (1) for a motion one way"
    " vanish exactly at the point"
};

/* The exact value of p (in d->full_ctx) at the point of c, gamma1 = q,
   gamma2 = 0 (and gamma3 = 0). */
static void at_q(fmpq_t r, const fmpq_mpoly_t p, const orb_cert_t c,
                 const orb_derived_t d, const fmpq_t q)
{
    slong nf = fmpq_mpoly_ctx_nvars(d->full_ctx);
    slong nu = orb_derived_nunknowns(d), i;
    fmpq * v = _fmpq_vec_init(nf);
    for (i = 0; i < nu; i++)
        fmpq_set(v + i, c->point + i);
    fmpq_set(v + nu, q);
    orb_cert_eval_exact(r, p, v, nf, d->full_ctx);
    _fmpq_vec_clear(v, nf);
}

/* Sets r2 = gamma2^2 and P = gamma3^2 at gamma1 = q on the orbit of d at
   the point of c; returns 1 if both are positive (gamma3^2 not asked for
   gamma3 = g) and g is defined at q, else 0. */
static int orbit_at(fmpq_t r2, fmpq_t P, const orb_cert_t c,
                    const orb_derived_t d, const fmpq_t q)
{
    fmpq_t n, m;
    int ok = 1;
    fmpq_init(n);
    fmpq_init(m);
    at_q(n, d->g, c, d, q);
    at_q(m, d->g_den, c, d, q);
    if (fmpq_is_zero(m))
        ok = 0;
    else
    {
        fmpq_div(n, n, m);              /* g(q) */
        if (d->square)
            fmpq_set(P, n);
        else
            fmpq_mul(P, n, n);
        fmpq_mul(r2, q, q);
        fmpq_add(r2, r2, P);
        fmpq_sub_si(r2, r2, 1);
        fmpq_neg(r2, r2);
        ok = fmpq_sgn(r2) > 0 && fmpq_sgn(P) >= 0
             && (!d->square || fmpq_sgn(P) > 0);
    }
    fmpq_clear(n);
    fmpq_clear(m);
    return ok;
}

/* orbit_at at an algebraic point: r2 = gamma2^2 and P = gamma3^2 at
   gamma1 = q as balls (x holds the point's balls); returns 1 if r2 is
   shown > 0, M(q) != 0 (gamma3 = N/M) and on gamma3^2 = g also P > 0. */
static int orbit_at_alg(arb_t r2, arb_t P, arb_ptr x, const orb_derived_t d,
                        const fmpq_t q, slong prec)
{
    slong nu = orb_derived_nunknowns(d);
    arb_t n, m;
    int ok;
    arb_init(n);
    arb_init(m);
    arb_set_fmpq(x + nu, q, prec);
    orb_cert_mpoly_arb(n, d->g, x, d->full_ctx, prec);
    orb_cert_mpoly_arb(m, d->g_den, x, d->full_ctx, prec);
    ok = !arb_contains_zero(m);
    if (ok)
    {
        arb_div(n, n, m, prec);
        if (d->square)
            arb_set(P, n);
        else
            arb_sqr(P, n, prec);
        arb_sqr(r2, x + nu, prec);
        arb_add(r2, r2, P, prec);
        arb_sub_si(r2, r2, 1, prec);
        arb_neg(r2, r2);
        ok = arb_is_positive(r2) && (!d->square || arb_is_positive(P));
    }
    arb_clear(n);
    arb_clear(m);
    return ok;
}

/* gamma1dot^2 and rho at the state x (the point, gamma1, gamma2, gamma3)
   as balls. */
static void speed(arb_t G, arb_t rho, arb_srcptr x, const orb_derived_t d,
                  const arb_t r2, slong prec)
{
    arb_t w, wd, l, ld;
    arb_init(w); arb_init(wd); arb_init(l); arb_init(ld);
    orb_cert_mpoly_arb(w, d->W, x, d->full_ctx, prec);
    orb_cert_mpoly_arb(wd, d->W_den, x, d->full_ctx, prec);
    orb_cert_mpoly_arb(l, d->lambda1, x, d->full_ctx, prec);
    orb_cert_mpoly_arb(ld, d->rho_den, x, d->full_ctx, prec);
    arb_mul_fmpz(ld, ld, fmpq_numref(d->rho_scale), prec);
    arb_div_fmpz(ld, ld, fmpq_denref(d->rho_scale), prec);
    arb_div(rho, l, ld, prec);
    arb_div(G, w, wd, prec);
    arb_mul(G, G, r2, prec);
    arb_div(G, G, rho, prec);
    arb_clear(w); arb_clear(wd); arb_clear(l); arb_clear(ld);
}

/* Returns 1 if every equation of S (in the first unknowns of c) vanishes
   exactly at the point of c. */
static int solves(const orb_polysys_t S, const orb_cert_t c)
{
    slong k;
    int ok = S->nvars <= c->nvars;
    fmpq_t v;
    fmpq_init(v);
    for (k = 0; k < S->neqs && ok; k++)
    {
        orb_cert_eval_exact(v, S->eqs + k, c->point, S->nvars, S->ctx);
        ok = fmpq_is_zero(v);
    }
    fmpq_clear(v);
    return ok;
}

/* Statement 4 on a curve (and on a branch of the circulating system the
   direction of the motion, from the velocity parts EO of the direct
   route; NULL when that failed, with the reason nomsg). */
static void curve_motion(orb_cert_t c, const orb_derived_t d,
                         const fmpq_mpoly_struct * EO, const char * nomsg)
{
    orb_cert_stmt_struct * st = c->st + 3;
    slong nf = fmpq_mpoly_ctx_nvars(d->full_ctx), i, j, k, prec;
    slong nu = orb_derived_nunknowns(d);
    arb_ptr x = _arb_vec_init(nf);
    arb_t G, rho, r2b, Pb;
    fmpq_t q, r2, P;
    int found = 0, arc = 0, s2 = 1, s3 = 1, sgn, both;

    prec = c->prec + 64;
    arb_init(G); arb_init(rho); arb_init(r2b); arb_init(Pb);
    fmpq_init(q); fmpq_init(r2); fmpq_init(P);
    for (i = 0; i < nu; i++)
        if (c->alg != NULL)
            arb_set(x + i, c->alg->x + i);
        else
            arb_set_fmpq(x + i, c->point + i, prec + 256);
    /* dyadic gamma1 = k/2^j, coarse to fine */
    for (j = 2; j <= 10 && !found; j++)
        for (k = 1 - (WORD(1) << j); k < (WORD(1) << j) && !found; k += 2)
        {
            fmpq_set_si(q, k, 1);
            fmpq_div_2exp(q, q, j);
            if (c->alg != NULL ? !orbit_at_alg(r2b, Pb, x, d, q, prec)
                               : !orbit_at(r2, P, c, d, q))
                continue;
            arc = 1;
            arb_set_fmpq(x + nu, q, prec);
            if (c->alg == NULL)
            {
                arb_set_fmpq(r2b, r2, prec);
                arb_set_fmpq(Pb, P, prec);
            }
            for (sgn = 0; sgn < (d->square ? 4 : 2) && !found; sgn++)
            {
                s2 = (sgn & 1) ? -1 : 1;
                s3 = (sgn & 2) ? -1 : 1;
                arb_sqrt(x + nu + 1, r2b, prec);
                if (s2 < 0)
                    arb_neg(x + nu + 1, x + nu + 1);
                if (d->square)
                {
                    arb_sqrt(x + nu + 2, Pb, prec);
                    if (s3 < 0)
                        arb_neg(x + nu + 2, x + nu + 2);
                }
                speed(G, rho, x, d, r2b, prec);
                found = arb_is_positive(G) && arb_is_positive(rho);
            }
        }
    if (found)
    {
        char * sq = fmpq_get_str(NULL, 10, q);
        char why[400] = "";
        st->status = ORB_CERT_PROVEN;
        c->motion = 1;
        fmpq_set(c->curve_q, q);
        c->curve_s2 = s2;
        c->curve_s3 = s3;
        c->curve_dir = 0;
        orb_cert_add_ball(st, "gamma1", x + nu, q);
        orb_cert_add_ball(st, "gamma2^2", r2b, c->alg != NULL ? NULL : r2);
        if (d->square)
            orb_cert_add_ball(st, "gamma3^2", Pb, c->alg != NULL ? NULL : P);
        orb_cert_add_ball(st, "rho", rho, NULL);
        orb_cert_add_ball(st, "gamma1dot^2", G, NULL);
        /* d->circ is the generic system here (orb_derived_use_circulating):
           a point that solves it moves both ways */
        both = c->in.circulating && solves(d->circ, c);
        if (c->in.circulating && !both && EO == NULL)
            snprintf(why, sizeof(why), "%.300s", nomsg);
        else if (c->in.circulating && !both)
            c->curve_dir = orb_cert_curve_direction(st, why, sizeof(why), x,
                                                    G, EO, d, prec);
        if (both)
            snprintf(st->reason, sizeof(st->reason), "proven: at gamma1 ="
                     " %s, gamma2 %s 0%s (gamma2^2 > 0%s exact),"
                     " gamma1dot^2 = 2D(U + h) gamma2^2/rho lies in a ball >"
                     " 0 with rho > 0 (Arb, %ld bits), and the point also"
                     " solves the %ld equations of the generic system"
                     " (exact): its motions keep to the orbit in both"
                     " directions, as on the generic system", sq, s2 > 0
                     ? ">" : "<", d->square ? (s3 > 0 ? ", gamma3 > 0"
                     : ", gamma3 < 0") : "", d->square ? " and gamma3^2 > 0"
                     : "", (long) prec, (long) d->circ->neqs);
        else if (!c->in.circulating)
            snprintf(st->reason, sizeof(st->reason), "proven: at gamma1 ="
                     " %s the orbit has gamma2^2 > 0 (%s)%s, and with"
                     " gamma2 %s 0%s gamma1dot^2 = 2D(U + h) gamma2^2/rho"
                     " lies in a ball > 0 with rho > 0 (Arb, %ld bits): a"
                     " real state with the point's f and h, whose motion"
                     " keeps to the orbit by statements 1 and 2"
                     " (doc/ansatz.md)", sq, c->alg != NULL ? "Arb, at the"
                     " algebraic point" : "exact", d->square
                     ? " and gamma3^2 > 0"
                     : "", s2 > 0 ? ">" : "<", d->square ? (s3 > 0
                     ? ", gamma3 > 0," : ", gamma3 < 0,") : "", (long) prec);
        else if (c->curve_dir != 0)
            snprintf(st->reason, sizeof(st->reason), "proven: at gamma1 ="
                     " %s, gamma2 %s 0%s (gamma2^2 > 0%s exact),"
                     " gamma1dot^2 = 2D(U + h) gamma2^2/rho lies in a ball >"
                     " 0 with rho > 0, and the motion one way has gamma1dot"
                     " %s 0 there: %.300s; so a real state with the point's f"
                     " and h whose motion keeps to the orbit by statements 1"
                     " and 2 (with gamma1dot reversed it leaves it)", sq,
                     s2 > 0 ? ">" : "<", d->square ? (s3 > 0
                     ? ", gamma3 > 0" : ", gamma3 < 0") : "", d->square
                     ? " and gamma3^2 > 0" : "", c->curve_dir > 0 ? ">" : "<",
                     why);
        else
        {
            st->status = ORB_CERT_NOTPROVEN;
            c->motion = 0;
            snprintf(st->reason, sizeof(st->reason), "not proven: at"
                     " gamma1 = %s, gamma2 %s 0, gamma1dot^2 > 0 is proven,"
                     " but not the direction of the motion one way: %.300s",
                     sq, s2 > 0 ? ">" : "<", why);
        }
        flint_free(sq);
    }
    else
    {
        st->status = ORB_CERT_NOTPROVEN;
        snprintf(st->reason, sizeof(st->reason), "not proven: %s", arc
                 ? "at no dyadic gamma1 = k/2^j (j <= 10) of the orbit was"
                 " gamma1dot^2 > 0 proven" : "no dyadic gamma1 = k/2^j (j"
                 " <= 10) has a point of the orbit with gamma2 != 0");
    }
    arb_clear(G); arb_clear(rho); arb_clear(r2b); arb_clear(Pb);
    fmpq_clear(q); fmpq_clear(r2); fmpq_clear(P);
    _arb_vec_clear(x, nf);
}

/* The direct route from (1) of the certificate, derived once for
   statements 4 and 6: D (for a motion one way also the velocity parts EO
   of vfy_direct_velocity).  Returns 0 (clear D, and EO when
   circulating), or 1 with msg set. */
static int route_of(orb_polysys_t D, fmpq_mpoly_struct * EO,
                    const orb_cert_t c, const orb_model_t m,
                    const orb_derived_t d, char * msg, size_t len)
{
    slong nu = orb_derived_nunknowns(d), i;
    const char * const * names = (const char * const *) d->sys->names;
    orb_ansatz_t a;
    char why[256];
    int bad;
    if (orb_cert_ansatz(a, c, msg, len))
        return 1;
    if (c->in.circulating)
    {
        for (i = 0; i < 6; i++)
            fmpq_mpoly_init(EO + i, d->full_ctx);
        bad = vfy_direct_velocity(D, EO, d->full_ctx, nu, names, m, a, why,
                                  sizeof(why));
        if (bad)
            for (i = 0; i < 6; i++)
                fmpq_mpoly_clear(EO + i, d->full_ctx);
    }
    else
        bad = vfy_direct_ansatz(D, nu, names, m, a, 0, why, sizeof(why));
    if (bad)
        snprintf(msg, len, "the direct route failed: %.200s", why);
    orb_ansatz_clear(a);
    return bad;
}

/* Statement 6 on another orbit: the direct route D at the point. */
static void curve_direct(orb_cert_t c, const orb_polysys_t D)
{
    orb_cert_stmt_struct * st = c->st + 5;
    slong k, nz = 0, first = -1;
    fmpq_t v;

    fmpq_init(v);
    for (k = 0; k < D->neqs; k++)
    {
        orb_cert_eval_exact(v, D->eqs + k, c->point, D->nvars, D->ctx);
        if (!fmpq_is_zero(v) && nz++ == 0)
            first = k;
    }
    fmpq_clear(v);
    if (nz == 0)
    {
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven: the %ld"
                 " equations of the direct route from (1) (omega ="
                 " psidot gamma + gamma1dot (T x gamma) on the orbit,"
                 " the Euler equations reduced modulo it; (5) is not"
                 " used) vanish exactly at the point: %s",
                 (long) D->neqs, c->in.circulating ? "each Euler"
                 " equation R0 + R1 v + R2 v^2 holds along the orbit for"
                 " v = gamma1dot of one sign, (R0 + R2 G)^2 = R1^2 G"
                 " identically" : "(1) holds identically along the"
                 " orbit");
    }
    else
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: %ld of the"
                 " %ld equations of the direct route from (1) do not"
                 " vanish at the point (the first: %s)", (long) nz,
                 (long) D->neqs, D->eq_origin[first]);
    }
}

void orb_cert_curve_statements(orb_cert_t c, const orb_model_t m,
                               const orb_derived_t d)
{
    orb_polysys_t D;
    fmpq_mpoly_struct EO[6];
    char msg[300] = "";
    int k, route = 1;
    for (k = 0; k < 3; k++)
        c->title[3 + k] = c->in.circulating ? orb_cert_circ_titles[k]
                                            : orb_cert_curve_titles[k];
    if (c->point_ok)
        route = route_of(D, EO, c, m, d, msg, sizeof(msg)) == 0;
    /* the motion keeps to the orbit only on the branch */
    if (!c->point_ok)
        snprintf(c->st[3].reason, sizeof(c->st[3].reason), "not proven:"
                 " the point is not defined (statement 3)");
    else if (c->st[0].status != ORB_CERT_PROVEN
             || c->st[1].status != ORB_CERT_PROVEN)
        snprintf(c->st[3].reason, sizeof(c->st[3].reason), "not proven:"
                 " statements 1 and 2 (the point on the branch) are not"
                 " both proven, so the orbit need not be invariant there");
    else
        curve_motion(c, d, route && c->in.circulating ? EO : NULL, msg);
    if (c->alg != NULL)
        orb_cert_alg_period(c, d);
    else
        orb_cert_curve_period(c, d);
    c->st[5].status = ORB_CERT_NOTPROVEN;
    if (!c->point_ok)
        snprintf(c->st[5].reason, sizeof(c->st[5].reason), "not proven:"
                 " the point is not defined (statement 3)");
    else if (!route)
        snprintf(c->st[5].reason, sizeof(c->st[5].reason), "not proven:"
                 " %s", msg);
    else if (c->alg != NULL)
        orb_cert_alg_direct(c, D);
    else
        curve_direct(c, D);
    if (route)
    {
        orb_polysys_clear(D);
        for (k = 0; k < 6 && c->in.circulating; k++)
            fmpq_mpoly_clear(EO + k, d->full_ctx);
    }
}
