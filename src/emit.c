/* emit.c: what the double and MPFR emitters share (emit.h): Jacobi
   functions in Arb through theta functions, the constants of the state
   (on the circle, a plane gamma3 = c + c1 gamma1 or gamma3^2 = P), the
   header comment and the whole-or-nothing write. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <acb_modular.h>
#include "outfile.h"
#include "emit.h"

void orb_emit_info_init(orb_emit_info_t info)
{
    memset(info, 0, sizeof(orb_emit_info_struct));
}

void orb_emit_info_clear(orb_emit_info_t info)
{
    free(info->path);
    free(info->branch);
    free(info->hash);
    free(info->fix);
    free(info->ansatz);
    free(info->model);
    free(info->set);
    orb_emit_info_init(info);
}

/* ------------------------------------------------------------------ */
/* sn, cn, dn by theta functions: with z = u/(2K) and tau = i K'/K,
   sn = t3 th1(z) / (t2 th4(z)), cn = t4 th2(z) / (t2 th4(z)),
   dn = t4 th3(z) / (t3 th4(z)) (Arb's theta(z) has argument pi z). */

void orb_emit_jac_init(orb_emit_jac_t J, const arb_t m, slong prec)
{
    acb_t z, t1;
    arb_t s;
    arb_init(J->m);
    arb_init(J->K);
    arb_init(J->Kp);
    arb_init(J->kp);
    acb_init(J->tau);
    acb_init(J->t2);
    acb_init(J->t3);
    acb_init(J->t4);
    acb_init(z);
    acb_init(t1);
    arb_init(s);
    J->prec = prec;
    arb_set(J->m, m);
    /* K(m) = pi / (2 agm(1, sqrt(1 - m))), K' the same at 1 - m */
    arb_sub_ui(s, m, 1, prec);
    arb_neg(s, s);
    arb_sqrt(J->kp, s, prec);
    arb_one(s);
    arb_agm(J->K, s, J->kp, prec);
    arb_sqrt(s, m, prec);
    arb_one(acb_realref(z));
    arb_agm(J->Kp, acb_realref(z), s, prec);
    arb_const_pi(s, prec);
    arb_div(J->K, s, J->K, prec);
    arb_div(J->Kp, s, J->Kp, prec);
    arb_mul_2exp_si(J->K, J->K, -1);
    arb_mul_2exp_si(J->Kp, J->Kp, -1);
    arb_zero(acb_realref(J->tau));
    arb_div(acb_imagref(J->tau), J->Kp, J->K, prec);
    acb_zero(z);
    if (arb_is_zero(m))
    {
        /* m = 0: sn = sin, cn = cos, dn = 1; q = 0, no theta functions
           (tau is infinite; t2 = 2 q^(1/4) + ... = 0, t3 = t4 = 1) */
        acb_indeterminate(J->tau);
        acb_zero(J->t2);
        acb_one(J->t3);
        acb_one(J->t4);
    }
    else
        acb_modular_theta(t1, J->t2, J->t3, J->t4, z, J->tau, prec);
    acb_clear(z);
    acb_clear(t1);
    arb_clear(s);
}

void orb_emit_jac_clear(orb_emit_jac_t J)
{
    arb_clear(J->m);
    arb_clear(J->K);
    arb_clear(J->Kp);
    arb_clear(J->kp);
    acb_clear(J->tau);
    acb_clear(J->t2);
    acb_clear(J->t3);
    acb_clear(J->t4);
}

void orb_emit_jac_eval(arb_t s, arb_t c, arb_t d, const arb_t u,
                       const orb_emit_jac_t J, slong prec)
{
    acb_t z, a1, a2, a3, a4, x;
    if (arb_is_zero(J->m))
    {
        arb_sin_cos(s, c, u, prec);
        arb_one(d);
        return;
    }
    acb_init(z);
    acb_init(a1);
    acb_init(a2);
    acb_init(a3);
    acb_init(a4);
    acb_init(x);
    arb_div(acb_realref(z), u, J->K, prec);
    arb_mul_2exp_si(acb_realref(z), acb_realref(z), -1);
    acb_modular_theta(a1, a2, a3, a4, z, J->tau, prec);
    acb_mul(x, J->t2, a4, prec);
    acb_mul(a1, a1, J->t3, prec);
    acb_div(a1, a1, x, prec);
    acb_mul(a2, a2, J->t4, prec);
    acb_div(a2, a2, x, prec);
    acb_mul(x, J->t3, a4, prec);
    acb_mul(a3, a3, J->t4, prec);
    acb_div(a3, a3, x, prec);
    /* real for real u: the imaginary parts are balls around 0 */
    arb_set(s, acb_realref(a1));
    arb_set(c, acb_realref(a2));
    arb_set(d, acb_realref(a3));
    acb_clear(z);
    acb_clear(a1);
    acb_clear(a2);
    acb_clear(a3);
    acb_clear(a4);
    acb_clear(x);
}

/* ------------------------------------------------------------------ */

void orb_emit_consts_init(orb_emit_consts_t k)
{
    arb_init(k->g0); arb_init(k->E); arb_init(k->D0); arb_init(k->b1);
    arb_init(k->kap); arb_init(k->rho); arb_init(k->c); arb_init(k->c1);
    arb_init(k->kap3); arb_init(k->n0); arb_init(k->n1); arb_init(k->n2);
    arb_init(k->n11); arb_init(k->n12); arb_init(k->nw); arb_init(k->nw1);
    arb_init(k->d0); arb_init(k->d1); arb_init(k->d11);
}

void orb_emit_consts_clear(orb_emit_consts_t k)
{
    arb_clear(k->g0); arb_clear(k->E); arb_clear(k->D0); arb_clear(k->b1);
    arb_clear(k->kap); arb_clear(k->rho); arb_clear(k->c); arb_clear(k->c1);
    arb_clear(k->kap3); arb_clear(k->n0); arb_clear(k->n1); arb_clear(k->n2);
    arb_clear(k->n11); arb_clear(k->n12); arb_clear(k->nw); arb_clear(k->nw1);
    arb_clear(k->d0); arb_clear(k->d1); arb_clear(k->d11);
}

/* r += w (a0 + a1 x + a2 y)(b0 + b1 x + b2 y) in the basis 1, x, x^2,
   y, x y (x = gamma1, y = gamma2), with y^2 = y2[0] + y2[1] x + y2[2]
   x^2 on the orbit. */
static void quad_addmul(fmpq * r, const fmpq * w, const fmpq * a,
                        const fmpq * b, const fmpq * y2)
{
    /* the slot of (1, x, y)_i (1, x, y)_j; -1: y^2 */
    static const int slot[3][3] = { { 0, 1, 3 }, { 1, 2, 4 }, { 3, 4, -1 } };
    fmpq_t p;
    int i, j, k;
    fmpq_init(p);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
        {
            fmpq_mul(p, a + i, b + j);
            fmpq_mul(p, p, w);
            if (slot[i][j] >= 0)
                fmpq_add(r + slot[i][j], r + slot[i][j], p);
            else
                for (k = 0; k < 3; k++)
                    fmpq_addmul(r + k, p, y2 + k);
        }
    fmpq_clear(p);
}

/* The coefficients of N and D of orb_emit_consts_t (exact, then balls):
   l.gamma = k.gamma + gamma.L gamma and D = A g1^2 + B g2^2 + C g3^2
   with g3 = c0 + c1 g1 and g2^2 = 1 - g1^2 - g3^2, f the cyclic
   constant; when sq is set, on gamma3^2 = P = c0 + c1 g1 instead: g3 = 0
   in l.gamma (orb_emit_sq_check), C P in D, g2^2 = 1 - g1^2 - P, and the
   terms of W = v/(gamma2 gamma3): -C P + A (c1/2) g1. */
static void quad_curve(orb_emit_consts_t k, const vfy_system_struct * S,
                       const fmpq * c0, const fmpq * c1, const fmpq * f,
                       int sq, slong prec)
{
    fmpq * g = _fmpq_vec_init(9), * y2 = _fmpq_vec_init(3),
         * lg = _fmpq_vec_init(5), * D = _fmpq_vec_init(5);
    fmpq_t q;
    int i, j;
    fmpq_init(q);
    /* g_i = g[3 i] + g[3 i + 1] x + g[3 i + 2] y */
    fmpq_one(g + 1);
    fmpq_one(g + 5);
    if (sq)
    {
        fmpq_sub_si(y2 + 0, c0, 1);
        fmpq_neg(y2 + 0, y2 + 0);
        fmpq_neg(y2 + 1, c1);
        fmpq_set_si(y2 + 2, -1, 1);
    }
    else
    {
        fmpq_set(g + 6, c0);
        fmpq_set(g + 7, c1);
        c0 = g + 6;             /* the copies, from here on */
        c1 = g + 7;
        fmpq_mul(y2 + 0, c0, c0);
        fmpq_sub_si(y2 + 0, y2 + 0, 1);
        fmpq_neg(y2 + 0, y2 + 0);
        fmpq_mul(y2 + 1, c0, c1);
        fmpq_mul_si(y2 + 1, y2 + 1, -2);
        fmpq_mul(y2 + 2, c1, c1);
        fmpq_add_si(y2 + 2, y2 + 2, 1);
        fmpq_neg(y2 + 2, y2 + 2);
    }
    for (i = 0; i < 3; i++)
    {
        for (j = 0; j < 3; j++)
            fmpq_addmul(lg + (j < 2 ? j : 3), S->k + i, g + 3 * i + j);
        for (j = 0; j < 3; j++)
            quad_addmul(lg, &S->L[i][j], g + 3 * i, g + 3 * j, y2);
        quad_addmul(D, S->I + i, g + 3 * i, g + 3 * i, y2);
    }
    if (sq)
    {
        /* C gamma3^2 = C (c0 + c1 g1) */
        fmpq_addmul(D + 0, S->I + 2, c0);
        fmpq_addmul(D + 1, S->I + 2, c1);
    }
    fmpq_sub(q, f, lg + 0);
    arb_set_fmpq(k->n0, q, prec);
    fmpq_neg(q, lg + 1);
    arb_set_fmpq(k->n1, q, prec);
    fmpq_neg(q, lg + 2);
    arb_set_fmpq(k->n11, q, prec);
    fmpq_neg(q, lg + 3);
    arb_set_fmpq(k->n2, q, prec);
    fmpq_neg(q, lg + 4);
    arb_set_fmpq(k->n12, q, prec);
    /* v/gamma2 times -(C g3 - A c1 g1); on gamma3^2 = P, W times -C P + A
       (c1/2) g1 */
    fmpq_mul(q, S->I + 2, c0);
    fmpq_neg(q, q);
    arb_set_fmpq(k->nw, q, prec);
    if (sq)
    {
        fmpq_div_2exp(q, S->I + 0, 1);
        fmpq_sub(q, q, S->I + 2);
    }
    else
        fmpq_sub(q, S->I + 0, S->I + 2);
    fmpq_mul(q, q, c1);
    arb_set_fmpq(k->nw1, q, prec);
    arb_set_fmpq(k->d0, D + 0, prec);
    arb_set_fmpq(k->d1, D + 1, prec);
    arb_set_fmpq(k->d11, D + 2, prec);
    _fmpq_vec_clear(g, 9);
    _fmpq_vec_clear(y2, 3);
    _fmpq_vec_clear(lg, 5);
    _fmpq_vec_clear(D, 5);
    fmpq_clear(q);
}

void orb_emit_consts_set(orb_emit_consts_t k, const orb_timesol_t ts,
                         slong prec)
{
    arb_t x;
    int cn = ts->kind == ORB_TS_CN;
    arb_init(x);
    /* gamma1 - g0 = (a1 b0 - a0 b1)(Z - Z0) / ((b0 + b1 Z0) den) */
    arb_set(k->D0, ts->b0);
    if (cn)
        arb_add(k->D0, k->D0, ts->b1, prec);
    arb_set(k->g0, ts->a0);
    if (cn)
        arb_add(k->g0, k->g0, ts->a1, prec);
    arb_div(k->g0, k->g0, k->D0, prec);
    arb_mul(k->E, ts->a1, ts->b0, prec);
    arb_mul(x, ts->a0, ts->b1, prec);
    arb_sub(k->E, k->E, x, prec);
    arb_div(k->E, k->E, k->D0, prec);
    arb_set(k->b1, ts->b1);
    arb_set(k->kap, ts->kap);
    arb_set(k->rho, ts->square ? ts->rho4 : ts->rho);
    arb_set_fmpq(k->c, ts->c, prec);
    arb_set_fmpq(k->c1, ts->square ? ts->p1 : ts->c1, prec);
    if (ts->square)
    {
        arb_mul_2exp_si(k->c1, k->c1, -1);
        arb_set(k->kap3, ts->kap3);
    }
    /* N = f - l.gamma - (C g3 - A c1 g1) v/gamma2 and D, each as the
       coefficients of 1, g1, g1^2, g2, g1 g2 (the basis of quad_curve) */
    if (ts->square)
        quad_curve(k, ts->sys, ts->p0, ts->p1, ts->f, 1, prec);
    else
        quad_curve(k, ts->sys, ts->c, ts->c1, ts->f, 0, prec);
    arb_clear(x);
}

int orb_emit_sq_check(const orb_timesol_t ts, char * why, size_t len)
{
    const vfy_system_struct * S = ts->sys;
    int i, bad;
    if (!ts->square)
        return 0;
    bad = !fmpq_is_zero(S->k + 2);
    for (i = 0; i < 3; i++)
        bad |= !fmpq_is_zero(&S->L[i][2]) || !fmpq_is_zero(&S->L[2][i]);
    if (bad)
        snprintf(why, len, "on gamma3^2 = P the emitters need l.gamma free"
                 " of gamma3 (k3 = 0, L_i3 = L_3i = 0); not implemented");
    return bad;
}

slong orb_emit_rel_bits(const arb_t x)
{
    slong b = arb_rel_accuracy_bits(x);
    if (arb_is_exact(x))
        return WORD_MAX / 4;
    return b;
}

/* ------------------------------------------------------------------ */
/* The header comment.                                                  */

/* s printed inside a comment: "*" followed by "/" is broken apart */
static void comment_str(FILE * fp, const char * s)
{
    if (s == NULL)
    {
        fputs("(none)", fp);
        return;
    }
    for (; *s; s++)
    {
        fputc(*s, fp);
        if (s[0] == '*' && s[1] == '/')
            fputc(' ', fp);
    }
}

static void comment_fmpq(FILE * fp, const char * name, const fmpq_t x)
{
    char * s = fmpq_get_str(NULL, 10, x);
    fprintf(fp, " %s = %s", name, s);
    flint_free(s);
}

static void comment_arb(FILE * fp, const char * name, const arb_t x)
{
    char * s = arb_get_str(x, 25, 0);
    fprintf(fp, "      %-5s = %s\n", name, s);
    flint_free(s);
}

void orb_emit_header(FILE * fp, const orb_timesol_t ts,
                     const orb_emit_info_t info, const char * kind,
                     const char * accuracy)
{
    const vfy_system_struct * S = ts->sys;
    static const char * const ij[3] = { "1", "2", "3" };
    int i, j;
    char nm[8];
    if (ts->square)
        fprintf(fp, "/*\n    The closed-form time solution of a certified"
                " motion on the curve\n    gamma3^2 = p0 + p1 gamma1, written"
                " by orbital " ORB_VERSION "\n    emit (%s).\n\n", kind);
    else
        fprintf(fp, "/*\n    The closed-form time solution of a certified"
                " motion on the %s\n    gamma3 = c%s, written by orbital "
                ORB_VERSION " emit (%s).\n\n", ts->curve ? "curve"
                : "circle", ts->curve ? " + c1 gamma1" : "", kind);
    fputs("    certificate:  ", fp);
    comment_str(fp, info->path);
    fputs("\n    branch:       ", fp);
    comment_str(fp, info->branch);
    fputs("\n    system hash:  ", fp);
    comment_str(fp, info->hash);
    fputs("\n    fix:          ", fp);
    comment_str(fp, info->fix);
    fputs("\n    ansatz:       ", fp);
    comment_str(fp, info->ansatz);
    fputs("\n    model file:   ", fp);
    comment_str(fp, info->model);
    fputs("\n    set:          ", fp);
    comment_str(fp, info->set);
    fprintf(fp, "\n    certified at  %ld digits (%ld bits)\n",
            (long) info->digits, (long) info->prec);
    if (info->oneway != 0)
        fprintf(fp, "    case:         circulating: a motion one way round the"
                " orbit, with\n                  sign(gamma2%s gamma1dot) ="
                " %+d throughout\n", ts->square ? " gamma3" : "",
                info->oneway);
    fputs("\n", fp);
    fputs("    The system (1) at the point (exact):\n     ", fp);
    comment_fmpq(fp, "A", S->I + 0);
    comment_fmpq(fp, "B", S->I + 1);
    comment_fmpq(fp, "C", S->I + 2);
    if (ts->square)
    {
        comment_fmpq(fp, "p0", ts->p0);
        comment_fmpq(fp, "p1", ts->p1);
    }
    else
    {
        comment_fmpq(fp, "c", ts->c);
        if (ts->curve)
            comment_fmpq(fp, "c1", ts->c1);
    }
    comment_fmpq(fp, "f", ts->f);
    comment_fmpq(fp, "h", ts->h);
    fputs("\n      l = k + L gamma:", fp);
    for (i = 0; i < 3; i++)
    {
        snprintf(nm, sizeof(nm), "k%s", ij[i]);
        comment_fmpq(fp, nm, S->k + i);
    }
    for (i = 0; i < 3; i++)
    {
        fputs("\n     ", fp);
        for (j = 0; j < 3; j++)
        {
            snprintf(nm, sizeof(nm), "L%s%s", ij[i], ij[j]);
            comment_fmpq(fp, nm, &S->L[i][j]);
        }
    }
    fprintf(fp, "\n\n    The closed form (src/timesol.h): u = w t, Z = %s,\n"
            "      gamma1 = (a0 + a1 Z)/(b0 + b1 Z),\n"
            "      gamma2 = kap sn^%d cn^%d dn^%d / (b0 + b1 Z),"
            " gamma3 = %s,\n"
            "      v/gamma2 = rho sn^%d cn^%d dn^%d / (b0 + b1 Z)"
            " (v = gamma1dot),\n",
            ts->kind == ORB_TS_CN ? "cn(u|m)" : "sn(u|m)^2",
            ts->e2[0], ts->e2[1], ts->e2[2], ts->square ? "kap3 J4 (below)"
            : ts->curve ? "c + c1 gamma1" : "c",
            ts->e3[0], ts->e3[1], ts->e3[2]);
    if (ts->square)
        fprintf(fp, "      (gamma3 = kap3 sn^%d cn^%d dn^%d / (b0 + b1 Z),"
                " W = v/(gamma2 gamma3)\n"
                "       = rho4 sn^%d cn^%d dn^%d / (b0 + b1 Z)),\n"
                "      psidot = (f - l.gamma - C gamma3 v/gamma2 + A (p1/2)"
                " gamma1 W) / D,\n"
                "      D = A gamma1^2 + B gamma2^2 + C gamma3^2,\n"
                "      (p, q, r) = psidot gamma + (-(p1/2) W, 0, v/gamma2),"
                "  with\n", ts->e4[0], ts->e4[1], ts->e4[2], ts->e5[0],
                ts->e5[1], ts->e5[2]);
    else if (ts->curve)
        fputs("      psidot = (f - l.gamma - (C gamma3 - A c1 gamma1)"
              " v/gamma2) / D,\n"
              "      D = A gamma1^2 + B gamma2^2 + C gamma3^2,\n"
              "      (p, q, r) = psidot gamma + (-c1, 0, 1) v/gamma2,"
              "  with\n", fp);
    else
        fputs("      psidot = (f - l.gamma - C c v/gamma2) / (A gamma1^2 +"
              " B gamma2^2 + C c^2),\n"
              "      (p, q, r) = psidot gamma + (0, 0, v/gamma2),  with\n",
              fp);
    comment_arb(fp, "m", ts->m);
    comment_arb(fp, "K(m)", ts->K);
    comment_arb(fp, "T", ts->T);
    comment_arb(fp, "w", ts->w);
    comment_arb(fp, "a0", ts->a0);
    comment_arb(fp, "a1", ts->a1);
    comment_arb(fp, "b0", ts->b0);
    comment_arb(fp, "b1", ts->b1);
    comment_arb(fp, "kap", ts->kap);
    comment_arb(fp, "rho", ts->rho);
    comment_arb(fp, "g_lo", ts->g_lo);
    comment_arb(fp, "g_hi", ts->g_hi);
    if (ts->square)
    {
        comment_arb(fp, "kap3", ts->kap3);
        comment_arb(fp, "rho4", ts->rho4);
    }
    fprintf(fp, "\n    Time origin: t = 0 at the lower turning point gamma1 ="
            " g_lo, gamma1\n    increasing for small t > 0, gamma2 %s 0 for"
            " small t > 0.  gamma1 has\n    period T; the state has period"
            " %s.\n", ts->s2 > 0 ? ">" : "<", ts->state_period == 2 ? "2T"
            : "T");
    if (ts->square)
        fprintf(fp, "    gamma3 %s 0 for small t > 0; it changes sign only"
                " through its zeros.\n", ts->s3 > 0 ? ">" : "<");
    fputs("\n", fp);
    fputs("    Accuracy: ", fp);
    fputs(accuracy, fp);
    fputs("\n*/\n", fp);
}

/* ------------------------------------------------------------------ */

int orb_emit_write(const char * path, int kind, const orb_timesol_t ts,
                   const orb_emit_info_t info)
{
    char why[512];
    orb_outfile_t f;
    int bad;
    if (orb_outfile_open(f, path, "emit"))
        return 1;
    why[0] = '\0';
    if (kind == ORB_EMIT_MPFR)
        bad = orb_emit_mpfr(f->fp, ts, info, why, sizeof(why));
    else
        bad = orb_emit_double(f->fp, ts, info, why, sizeof(why));
    if (bad)
        fprintf(stderr, "orbital: emit: %s not written%s%s\n", path,
                why[0] ? ": " : "", why);
    return orb_outfile_commit(f, !bad, "emit") || bad;
}
