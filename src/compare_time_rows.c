/*
    compare_time_rows.c: the checks of the time solution (21)-(23) at one
    point, row by row (compare_time_report.c writes them).

    Every block is decided from exact rationals (the quartic, the pairs,
    the conditions, through the exact signs of G between its roots) or
    from balls (the closed forms, compare_time.c).
*/
#include <stdlib.h>
#include <string.h>
#include "compare_time.h"
#include "jacobi.h"

const char * const orb_cmp_time_row_id[ORB_CMP_TIME_NROWS] = {
    "21.rate", "22.rate", "23.rate", "sec5.a1", "sec5.a2", "sec5.alt1.a",
    "sec5.alt1.b", "sec5.alt2.a", "sec5.alt2.b", "23.b", "23.a", "21.arg",
    "21.arg", "22.arg", "22.arg", "21.modulus", "21.modulus", "21.cond",
    "21.cond", "21.range", "21.range", "23.arg", "23.modulus", "23.cond",
    "23.range" };
const int orb_cmp_time_row_pair[ORB_CMP_TIME_NROWS] = { 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 1, 2, 1, 2, 1, 2, 1, 2, 1, 2, 3, 3, 3, 3 };

int orb_cmp_time_covers(const char * id)
{
    int k;
    for (k = 0; k < ORB_CMP_TIME_NROWS; k++)
        if (strcmp(orb_cmp_time_row_id[k], id) == 0)
            return 1;
    return 0;
}

void orb_cmp_time_note(orb_cmp_time_row_struct * R, int k, int v,
                       const char * why, const orb_cmp_time_t T)
{
    R[k].n[v]++;
    if (v != ORB_CMP_AGREE && R[k].n[v] == 1
        && (v == ORB_CMP_DIFFER || R[k].n[ORB_CMP_DIFFER] == 0))
        snprintf(R[k].detail, sizeof(R[k].detail), "%s at %s K23=0", why,
                 T->point);
}

static char * qstr(const fmpq_t x)
{
    return fmpq_get_str(NULL, 10, x);
}

int orb_cmp_time_motion(fmpq_t * lo, fmpq_t * hi,
                        const orb_cmp_time_t T)
{
    fmpq_t br[3], mid;
    int nb = 0, k, n = 0;
    for (k = 0; k < 3; k++)
        fmpq_init(br[k]);
    fmpq_init(mid);
    fmpq_zero(br[nb++]);
    orb_cmp_time_rho(mid, T);
    fmpq_neg(mid, mid);
    fmpq_sub(br[2], mid, T->s2);
    if (fmpq_sgn(mid) > 0 && fmpq_sgn(br[2]) < 0)
        fmpq_set(br[nb++], mid);
    fmpq_set(br[nb++], T->s2);
    for (k = 0; k + 1 < nb; k++)
    {
        fmpq_add(mid, br[k], br[k + 1]);
        fmpq_div_2exp(mid, mid, 1);
        if (orb_cmp_time_sign(T, mid) > 0)
        {
            fmpq_set(lo[n], br[k]);
            fmpq_set(hi[n], br[k + 1]);
            n++;
        }
    }
    for (k = 0; k < 3; k++)
        fmpq_clear(br[k]);
    fmpq_clear(mid);
    return n;
}

void orb_cmp_time_rows(orb_cmp_time_row_struct * R,
                       const orb_cmp_time_t T)
{
    fmpq_t L, rho, r2, x, a2[4], b2[4], lo[2], hi[2];
    char why[400], det[300];
    int k, pr, nm, v;
    fmpq_init(L);
    fmpq_init(rho);
    fmpq_init(r2);
    fmpq_init(x);
    for (k = 0; k < 4; k++)
    {
        fmpq_init(a2[k]);
        fmpq_init(b2[k]);
    }
    for (k = 0; k < 2; k++)
    {
        fmpq_init(lo[k]);
        fmpq_init(hi[k]);
    }
    orb_cmp_time_lead(L, T);
    orb_cmp_time_rho(rho, T);
    fmpq_mul(r2, T->rate, T->rate);
    fmpq_neg(r2, r2);
    /* the quartic: leading coefficient -rate^2, the ratio a1/a2 */
    {
        char * s = qstr(L), * t = qstr(r2);
        v = fmpq_equal(L, r2) ? ORB_CMP_AGREE : ORB_CMP_DIFFER;
        snprintf(why, sizeof(why), "coefficient of gamma1^4 in G: derived"
                 " %s, printed -rate^2 = %s", s, t);
        for (k = ORB_TR_RATE21; k <= ORB_TR_RATE23; k++)
            orb_cmp_time_note(R, k, v, why, T);
        flint_free(s);
        flint_free(t);
        s = qstr(rho);
        t = qstr(T->ratio);
        v = fmpq_equal(rho, T->ratio) ? ORB_CMP_AGREE : ORB_CMP_DIFFER;
        snprintf(why, sizeof(why), "2 W0(0)/W0''(0): derived %s, printed"
                 " a1/a2 = %s", s, t);
        orb_cmp_time_note(R, ORB_TR_A1, v, why, T);
        orb_cmp_time_note(R, ORB_TR_A2, v, why, T);
        flint_free(s);
        flint_free(t);
    }
    /* the pairs: a^2, b^2 of (21), (22), and -a^2, b^2 of (23), must be
       the roots of G in gamma1^2 */
    fmpq_set(a2[1], T->s2);
    fmpq_neg(b2[1], T->ratio);
    fmpq_neg(a2[2], T->ratio);
    fmpq_set(b2[2], T->s2);
    fmpq_set(a2[3], T->ratio);
    fmpq_set(b2[3], T->s2);
    for (k = ORB_TR_ALT1A; k <= ORB_TR_23A; k++)
    {
        pr = k <= ORB_TR_ALT1B ? 1 : k <= ORB_TR_ALT2B ? 2 : 3;
        if (k == ORB_TR_23A)
            fmpq_neg(x, a2[3]);
        else
            fmpq_set(x, (k == ORB_TR_ALT1A || k == ORB_TR_ALT2A) ? a2[pr]
                                                                : b2[pr]);
        v = orb_cmp_time_sign(T, x) == 0 ? ORB_CMP_AGREE : ORB_CMP_DIFFER;
        {
            char * s = qstr(x);
            snprintf(why, sizeof(why), "G does not vanish at gamma1^2 = %s",
                     s);
            flint_free(s);
        }
        orb_cmp_time_note(R, k, v, why, T);
    }
    nm = orb_cmp_time_motion(lo, hi, T);
    /* the closed forms and the conditions of (21), (22), each pair */
    for (pr = 1; pr <= 2; pr++)
    {
        int printed = fmpq_sgn(T->ratio) < 0 && fmpq_sgn(b2[pr]) > 0
                   && fmpq_cmp(b2[pr], a2[pr]) < 0;
        int dmot = nm == 1 && fmpq_sgn(lo[0]) > 0;   /* 0 < b < gamma1 */
        int inside = printed && dmot && fmpq_equal(lo[0], b2[pr])
                     && fmpq_equal(hi[0], a2[pr]);
        int f, kc = pr == 1 ? ORB_TR_COND_1 : ORB_TR_COND_2,
            kg = pr == 1 ? ORB_TR_RANGE_1 : ORB_TR_RANGE_2,
            km = pr == 1 ? ORB_TR_MOD_1 : ORB_TR_MOD_2;
        char * sa = qstr(a2[pr]), * sb = qstr(b2[pr]);
        if (printed == dmot)
            orb_cmp_time_note(R, kc, ORB_CMP_AGREE, "", T);
        else
        {
            snprintf(why, sizeof(why), "a1/a2 < 0 and 0 < b < a %s (a^2 ="
                     " %s, b^2 = %s) but the derived motion %s", printed
                     ? "hold" : "fail", sa, sb, dmot
                     ? "is b < gamma1 < a with the other pair"
                     : "has no interval 0 < b < gamma1 < a (exact signs"
                       " of G)");
            /* the witness of a condition that holds without a motion
               is kept over one of a condition that fails */
            R[kc].kinds[!printed]++;
            if (printed && R[kc].kinds[0] == 1)
                R[kc].n[ORB_CMP_DIFFER] = 0;    /* note keeps this one */
            orb_cmp_time_note(R, kc, ORB_CMP_DIFFER, why, T);
            R[kc].n[ORB_CMP_DIFFER] = R[kc].kinds[0] + R[kc].kinds[1];
        }
        if (!printed)
            R[kg].na++;
        else if (inside)
            orb_cmp_time_note(R, kg, ORB_CMP_AGREE, "", T);
        else
        {
            char * s2 = qstr(T->s2);
            fmpq_add(x, a2[pr], b2[pr]);
            fmpq_div_2exp(x, x, 1);
            if (fmpq_cmp(a2[pr], T->s2) > 0)
                snprintf(why, sizeof(why), "b^2 = %s < gamma1^2 < a^2 = %s"
                         " leaves the circle gamma1^2 <= 1 - c^2 = %s"
                         " (gamma2^2 < 0 there; G %s 0 there)", sb, sa, s2,
                         orb_cmp_time_sign(T, x) > 0 ? ">" : "<=");
            else
                snprintf(why, sizeof(why), "b^2 = %s < gamma1^2 < a^2 = %s"
                         " is not a derived motion interval", sb, sa);
            orb_cmp_time_note(R, kg, ORB_CMP_DIFFER, why, T);
            flint_free(s2);
        }
        for (f = 21; f <= 22; f++)
        {
            int kr = f == 21 ? (pr == 1 ? ORB_TR_ARG21_1 : ORB_TR_ARG21_2)
                             : (pr == 1 ? ORB_TR_ARG22_1 : ORB_TR_ARG22_2);
            if (!printed)
            {
                R[kr].na++;
                continue;
            }
            fmpq_set(x, f == 21 ? a2[pr] : b2[pr]);
            if (orb_cmp_time_sign(T, x) != 0)
            {
                snprintf(why, sizeof(why), "gamma1(0)^2 = %s is not a"
                         " turning point", f == 21 ? sa : sb);
                v = ORB_CMP_DIFFER;
            }
            else
            {
                v = orb_cmp_time_solution(det, sizeof(det), T, f, a2[pr],
                                          b2[pr], T->rate, ORB_CMP_TIME_PREC);
                snprintf(why, sizeof(why), "%s", det);
            }
            orb_cmp_time_note(R, kr, v, why, T);
            orb_cmp_time_note(R, km, v, why, T);
            /* the solution stays between b and a: outside the circle when
               b^2 >= 1 - c^2 */
            if (fmpq_cmp(b2[pr], T->s2) >= 0)
            {
                R[kr].outside++;
                R[km].outside++;
            }
        }
        flint_free(sa);
        flint_free(sb);
    }
    /* form (23) */
    {
        int printed = fmpq_sgn(T->ratio) > 0;
        int dmot = nm == 1 && fmpq_is_zero(lo[0]) && fmpq_equal(hi[0],
                                                                 T->s2);
        if (printed == dmot)
            orb_cmp_time_note(R, ORB_TR_COND23, ORB_CMP_AGREE, "", T);
        else
        {
            snprintf(why, sizeof(why), "a1/a2 > 0 %s but the derived motion"
                     " %s through gamma1 = 0 between +-sqrt(1 - c^2)",
                     printed ? "holds" : "fails",
                     dmot ? "goes" : "does not go");
            orb_cmp_time_note(R, ORB_TR_COND23, ORB_CMP_DIFFER, why, T);
        }
        if (!printed)
        {
            R[ORB_TR_ARG23].na++;
            R[ORB_TR_MOD23].na++;
            R[ORB_TR_RANGE23].na++;
        }
        else
        {
            v = orb_cmp_time_solution(det, sizeof(det), T, 23, a2[3], b2[3],
                                      T->rate, ORB_CMP_TIME_PREC);
            if (v == ORB_CMP_AGREE && orb_cmp_time_sign(T, b2[3]) != 0)
            {
                v = ORB_CMP_DIFFER;
                snprintf(det, sizeof(det), "gamma1(0) = b is not a turning"
                         " point");
            }
            orb_cmp_time_note(R, ORB_TR_ARG23, v, det, T);
            orb_cmp_time_note(R, ORB_TR_MOD23, v, det, T);
            if (!dmot)
                orb_cmp_time_note(R, ORB_TR_RANGE23, ORB_CMP_DIFFER,
                                  "G has no motion"
                     " interval -b < gamma1 < b", T);
            else
            {
                /* half a period on, b cn(u) = -b: the motion crosses 0 */
                arb_t K, t, g, m, w;
                char * s;
                fmpq_add(x, a2[3], b2[3]);
                arb_init(K);
                arb_init(t);
                arb_init(g);
                arb_init(m);
                arb_init(w);
                arb_set_fmpq(w, x, ORB_CMP_TIME_PREC);
                arb_sqrt(w, w, ORB_CMP_TIME_PREC);
                arb_mul_fmpz(w, w, fmpq_numref(T->rate), ORB_CMP_TIME_PREC);
                arb_div_fmpz(w, w, fmpq_denref(T->rate), ORB_CMP_TIME_PREC);
                fmpq_div(x, b2[3], x);
                arb_set_fmpq(m, x, ORB_CMP_TIME_PREC);
                orb_jacobi_k(K, m, ORB_CMP_TIME_PREC);
                arb_mul_2exp_si(K, K, 1);
                arb_div(t, K, w, ORB_CMP_TIME_PREC);
                arb_abs(t, t);
                orb_cmp_time_value(g, 23, a2[3], b2[3], T->rate, t,
                                   ORB_CMP_TIME_PREC);
                s = arb_get_str(g, 15, 0);
                snprintf(why, sizeof(why), "the motion is -b < gamma1 < b"
                         " (G(0) > 0, exact): b cn(u) = %s at u = 2K, t ="
                         " %.6g%s", s, arf_get_d(arb_midref(t), ARF_RND_NEAR),
                         arb_is_negative(g) ? "" : " (sign not shown)");
                flint_free(s);
                orb_cmp_time_note(R, ORB_TR_RANGE23, ORB_CMP_NARROW, why, T);
                arb_clear(K);
                arb_clear(t);
                arb_clear(g);
                arb_clear(m);
                arb_clear(w);
            }
        }
    }
    fmpq_clear(L);
    fmpq_clear(rho);
    fmpq_clear(r2);
    fmpq_clear(x);
    for (k = 0; k < 4; k++)
    {
        fmpq_clear(a2[k]);
        fmpq_clear(b2[k]);
    }
    for (k = 0; k < 2; k++)
    {
        fmpq_clear(lo[k]);
        fmpq_clear(hi[k]);
    }
}

