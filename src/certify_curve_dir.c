/*
    certify_curve_dir.c: the direction of a motion one way round the orbit
    (certify --circulating; doc/certificate.md, "Circulating branches").

    On a branch of the circulating system (5) holds with one sign of its
    square root only, so only one direction of gamma1dot at a state keeps
    the motion on the orbit.  It is read off (1) itself, not off (5): on
    the orbit each Euler equation is E + O gamma1dot = 0 times a nonzero
    denominator (vfy_direct_velocity), so gamma1dot = -E/O wherever O != 0.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdlib.h>
#include <string.h>
#include "certify.h"
#include "direct.h"

int orb_cert_ansatz(orb_ansatz_t a, const orb_cert_t c, char * msg,
                    size_t len)
{
    orb_model_t tmp;
    orb_err_t err;
    int bad;
    orb_ansatz_init(a);
    orb_model_init(tmp);
    bad = orb_ansatz_parse_poly(a, c->in.ansatz ? c->in.ansatz
                                                : "gamma3 = c", err)
          || (c->in.fix != NULL && orb_ansatz_set_list(a, tmp, c->in.fix,
                                                       err));
    if (bad)
    {
        snprintf(msg, len, "the ansatz of the inputs: %.400s", err->msg);
        orb_ansatz_clear(a);
    }
    orb_model_clear(tmp);
    return bad;
}

int orb_cert_curve_direction(orb_cert_stmt_struct * st, char * why,
                             size_t len, arb_srcptr x, const arb_t G,
                             const fmpq_mpoly_struct * EO,
                             const orb_derived_t d, slong prec)
{
    slong i, n = 0;
    arb_t e, o, v, v2;
    char name[64];
    int dir = 0, bad = 0;

    arb_init(e); arb_init(o); arb_init(v); arb_init(v2);
    for (i = 0; i < 3 && !bad; i++)
    {
        int s;
        orb_cert_mpoly_arb(o, EO + 2 * i + 1, x, d->full_ctx, prec);
        if (arb_contains_zero(o))
            continue;           /* this equation does not fix the sign */
        orb_cert_mpoly_arb(e, EO + 2 * i, x, d->full_ctx, prec);
        arb_div(v, e, o, prec);
        arb_neg(v, v);
        snprintf(name, sizeof(name), "gamma1dot = -E/O by Euler equation"
                 " %ld", (long) i + 1);
        orb_cert_add_ball(st, name, v, NULL);
        arb_sqr(v2, v, prec);
        if (!arb_overlaps(v2, G))
        {
            snprintf(why, len, "Euler equation %ld of (1) gives"
                     " gamma1dot^2 outside the ball of the energy's"
                     " gamma1dot^2 at the state", (long) i + 1);
            bad = 1;
        }
        else if (arb_contains_zero(v))
        {
            snprintf(why, len, "the ball of gamma1dot by Euler equation"
                     " %ld contains 0 (precision too low)", (long) i + 1);
            bad = 1;
        }
        else
        {
            s = arb_is_positive(v) ? 1 : -1;
            if (dir != 0 && s != dir)
            {
                snprintf(why, len, "Euler equations of (1) ask for both"
                         " directions of gamma1dot at the state");
                bad = 1;
            }
            dir = s;
            n++;
        }
    }
    if (!bad && n == 0)
        snprintf(why, len, "no Euler equation of (1) fixes the sign of"
                 " gamma1dot at the state (each odd part's ball contains"
                 " 0)");
    else if (!bad)
        snprintf(why, len, "%ld of the 3 Euler equations of (1) on the"
                 " orbit, E + O gamma1dot = 0, have O != 0 there and give"
                 " gamma1dot = -E/O of that sign, its square in the ball"
                 " of the energy's (Arb, %ld bits)", (long) n, (long) prec);
    arb_clear(e); arb_clear(o); arb_clear(v); arb_clear(v2);
    return bad ? 0 : dir;
}
