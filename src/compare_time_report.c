/*
    compare_time_report.c: the section on the time solution (21)-(23).

    Points are drawn until each of three classes of the printed a1/a2 has
    npoints of them: a1/a2 > 0 (the condition of (23)), -(1 - c^2) < a1/a2
    < 0 and a1/a2 < -(1 - c^2) (both under the condition of (21), (22)).
    At each, compare_time.c gives the exact G of the even family and
    compare_time_rows.c the verdicts; here they are written.
*/
#include <stdlib.h>
#include <string.h>
#include "compare_time.h"

static const char * const cls_name[3] = { "a1/a2 > 0",
    "-(1 - c^2) < a1/a2 < 0", "a1/a2 < -(1 - c^2)" };

/* What an agreeing row says. */
static const char * agree_text(int k)
{
    if (k <= ORB_TR_RATE23)
        return "G has gamma1^4 coefficient -rate^2 (exact; the sign of"
               " rate only reverses t)";
    if (k <= ORB_TR_A2)
        return "only a1/a2 enters G: 2 W0(0)/W0''(0) = a1/a2 (exact); a1"
               " and a2 alone are not fixed by the motion";
    if (k <= ORB_TR_23A)
        return "a root of G in gamma1^2 (exact)";
    if (k <= ORB_TR_MOD_2 || k == ORB_TR_ARG23 || k == ORB_TR_MOD23)
        return "gamma1dot^2 = G(gamma1) in balls at t = 0, 1/8, 1/3, 7/10,"
               " 3/2, 5 and gamma1(0) a root of G (exact)";
    if (k <= ORB_TR_COND_2)
        return "with this pair, a1/a2 < 0 and 0 < b < a hold exactly where"
               " the derived motion has an interval 0 < b < gamma1 < a";
    if (k <= ORB_TR_RANGE_2)
        return "the derived motion (exact signs of G); -a < gamma1 < -b is"
               " the mirror motion, -a dn(u)";
    return "a1/a2 > 0 holds exactly where the derived motion goes through"
           " gamma1 = 0 between +-sqrt(1 - c^2)";
}

static void cell(char * out, size_t len, size_t * used, const char * s)
{
    for (; s && *s && *used + 2 < len; s++)
    {
        if (*s == '|')
            out[(*used)++] = '\\';
        out[(*used)++] = *s;
    }
    out[*used] = '\0';
}

/* Sets vals to a point whose printed a1/a2 lies in class c (0: > 0,
   1: in (-(1 - c^2), 0), 2: < -(1 - c^2)).  Classes 0 and 2: random
   draws until one falls in the class; class 1 (rare among them): a draw
   with s3 then solved for (a1 is affine in s3) so that a1/a2 = -(1 - c^2)
   u, u random in (0, 1).  Returns 0, or 1 if no point was found. */
static int draw_class(fmpq * vals, char ** fnames, size_t nfree,
                      const orb_cmp_defs_t D, orb_rand_t r, int c)
{
    fmpq_t q, s2, q0, u;
    long draws;
    size_t i, i3 = nfree;
    int found = 0;
    fmpq_init(q);
    fmpq_init(s2);
    fmpq_init(q0);
    fmpq_init(u);
    for (i = 0; i < nfree; i++)
        if (strcmp(fnames[i], "s3") == 0)
            i3 = i;
    for (draws = 0; draws < 400 && !found; draws++)
    {
        orb_cmp_draw_point(vals, fnames, nfree, r);
        if (orb_cmp_printed_at(s2, "1 - c^2", D, fnames, vals, nfree))
            continue;
        if (c == 1 && i3 < nfree)
        {
            /* q = q0 + (q1 - q0) s3 */
            fmpq_zero(vals + i3);
            if (orb_cmp_printed_at(q0, "a1/a2", D, fnames, vals, nfree))
                continue;
            fmpq_one(vals + i3);
            if (orb_cmp_printed_at(q, "a1/a2", D, fnames, vals, nfree))
                continue;
            fmpq_sub(q, q, q0);
            if (fmpq_is_zero(q))
                continue;
            orb_rand_fmpq(u, r, 0, 1, 32, 1);
            if (fmpq_is_one(u))
                continue;
            fmpq_mul(u, u, s2);
            fmpq_neg(u, u);
            fmpq_sub(u, u, q0);
            fmpq_div(vals + i3, u, q);
        }
        if (orb_cmp_printed_at(q, "a1/a2", D, fnames, vals, nfree))
            continue;
        fmpq_add(u, q, s2);
        found = c == 0 ? fmpq_sgn(q) > 0
              : c == 1 ? fmpq_sgn(q) < 0 && fmpq_sgn(u) > 0
              : fmpq_sgn(u) < 0;
    }
    fmpq_clear(q);
    fmpq_clear(s2);
    fmpq_clear(q0);
    fmpq_clear(u);
    return !found;
}

#define PUT(...) do { if (used < len) used += snprintf(out + used, \
                      len - used, __VA_ARGS__); } while (0)

int orb_cmp_time(char * out, size_t len, const orb_paper_t p,
                 const orb_cmp_defs_t D, char ** fnames, size_t nfree,
                 fmpq * vals, long npoints, ulong seed, orb_err_t err)
{
    const orb_paper_entry_struct * er = orb_paper_find(p, "21.rate"),
                                 * ej = orb_paper_find(p, "17.J13.alt");
    orb_cmp_time_row_struct R[ORB_CMP_TIME_NROWS];
    long npt;
    char plist[6144];
    size_t pused = 0;
    size_t used = 0;
    orb_rand_t r;
    fmpq_t q, s2;
    int k, bad = 0;

    if (er == NULL || ej == NULL || er->rhs == NULL || ej->rhs == NULL)
        return orb_err_set(err, "time solution: 21.rate or 17.J13.alt"
                           " missing from the paper file");
    memset(R, 0, sizeof(R));
    fmpq_init(q);
    fmpq_init(s2);
    PUT("## The time solution (21)-(23)\n\nOn the even family (the derived"
        " family of largest dimension, K23 = 0, with J23 = 0 and J13 as in"
        " 17.J13.alt, above) every unknown has an exact value at a point,"
        " and gamma1dot^2 = G(gamma1) = (1 - c^2 - gamma1^2) W0(gamma1)/L0"
        " with W0 even of degree 2 and L0 = lambda1 constant.  The printed"
        " quadratures claim G = rate^2 (a^2 - gamma1^2)(gamma1^2 - b^2)"
        " with {a^2, b^2} = sec5.alt1 or sec5.alt2 ((21), (22)) and G ="
        " rate^2 (a^2 + gamma1^2)(b^2 - gamma1^2) with 23.a, 23.b ((23)):"
        " the gamma1^4 coefficient of G is compared with -rate^2 and 2"
        " W0(0)/W0''(0) with a1/a2 (sec5.a1, sec5.a2, c_{2} read as c^2),"
        " exactly.  The closed forms a dn(u), b/dn(u), b cn(u), with the"
        " printed arguments and moduli, are checked in %d-bit balls"
        " (gamma1dot^2 - G(gamma1) at six times); the conditions and"
        " ranges against the exact sign of G between its roots inside the"
        " circle gamma1^2 <= 1 - c^2 (outside it gamma2 is imaginary)."
        "  %ld points (seed %lu) for each class of the printed a1/a2: for"
        " a1/a2 > 0 and a1/a2 < -(1 - c^2) random points as above, drawn"
        " until one falls in the class; for -(1 - c^2) < a1/a2 < 0, rare"
        " among them, a random point with s3 then solved for (a1 is"
        " affine in s3) so that a1/a2 = -(1 - c^2) u, u random in (0, 1):"
        "\n\n| point | class | a1/a2 | 1 - c^2 | rate^2 |"
        " derived -[gamma1^4]G | derived 2W0(0)/W0''(0) | derived motion"
        " (gamma1^2 in) |\n|---|---|---|---|---|---|---|---|\n",
        ORB_CMP_TIME_PREC, npoints, (unsigned long) seed + 2000);
    orb_rand_init(r, seed + 2000);
    for (npt = 0; npt < 3 * npoints && !bad; npt++)
    {
        orb_cmp_time_t T;
        int c = (int) (npt / npoints);
        if (draw_class(vals, fnames, nfree, D, r, c))
        {
            bad = orb_err_set(err, "time solution: no point with %s",
                              cls_name[c]);
            break;
        }
        orb_cmp_time_init(T);
        bad = orb_cmp_time_at(T, D, er->rhs, ej->rhs, fnames, nfree, vals,
                              err);
        if (!bad && !T->ok)
            for (k = 0; k < ORB_CMP_TIME_NROWS; k++)
                orb_cmp_time_note(R, k, ORB_CMP_TIME_UNRESOLVED, T->why, T);
        else if (!bad)
        {
            fmpq_t L, rho, lo[2], hi[2];
            int nm, j;
            fmpq_init(L);
            fmpq_init(rho);
            for (j = 0; j < 2; j++)
            {
                fmpq_init(lo[j]);
                fmpq_init(hi[j]);
            }
            orb_cmp_time_rows(R, T);
            orb_cmp_time_lead(L, T);
            fmpq_neg(L, L);
            orb_cmp_time_rho(rho, T);
            fmpq_mul(q, T->rate, T->rate);
            PUT("| P%ld | %s | %.6g | %.6g | %.6g | %.6g | %.6g | ", npt + 1,
                cls_name[c], fmpq_get_d(T->ratio), fmpq_get_d(T->s2),
                fmpq_get_d(q), fmpq_get_d(L), fmpq_get_d(rho));
            nm = orb_cmp_time_motion(lo, hi, T);
            for (j = 0; j < nm; j++)
                PUT("%s(%.6g, %.6g)", j ? ", " : "", fmpq_get_d(lo[j]),
                    fmpq_get_d(hi[j]));
            PUT("%s |\n", nm ? "" : "none (G < 0)");
            fmpq_clear(L);
            fmpq_clear(rho);
            for (j = 0; j < 2; j++)
            {
                fmpq_clear(lo[j]);
                fmpq_clear(hi[j]);
            }
        }
        if (!bad && pused < sizeof(plist))
            pused += snprintf(plist + pused, sizeof(plist) - pused,
                              "- P%ld: %s K23=0\n", npt + 1, T->point);
        orb_cmp_time_clear(T);
    }
    fmpq_clear(q);
    fmpq_clear(s2);
    if (bad)
        return 1;
    PUT("\n%s\nDecimals are for reading; every comparison is exact (balls for"
        " the closed forms).  The pair a row is read with is named in its"
        " id.\n\n| id | eq | printed as read | verdict | detail |\n"
        "|---|---|---|---|---|\n", plist);
    for (k = 0; k < ORB_CMP_TIME_NROWS; k++)
    {
        const char * id = orb_cmp_time_row_id[k];
        const orb_paper_entry_struct * e = orb_paper_find(p, id);
        static const char * const pair[4] = { "", " (sec5.alt1)",
                                              " (sec5.alt2)", "" };
        const char * v;
        if (e == NULL)
            continue;
        if (R[k].n[ORB_CMP_DIFFER] > 0)
            v = "contradicted";
        else if (R[k].n[ORB_CMP_NARROW] > 0)
            v = "narrower than derived";
        else if (R[k].n[ORB_CMP_TIME_UNRESOLVED] > 0)
            v = "cannot be read at some point";
        else if (R[k].n[ORB_CMP_AGREE] > 0)
            v = "agrees";
        else
            v = "not applicable at any point";
        PUT("| %s%s | %s | `", id, pair[orb_cmp_time_row_pair[k]], e->eq);
        if (e->lhs != NULL)
        {
            cell(out, len, &used, e->lhs);
            PUT(" = ");
            cell(out, len, &used, e->rhs);
        }
        else
            cell(out, len, &used, e->expr);
        PUT("` | %s (%ld/%ld/%ld; n/a %ld) | ", v, R[k].n[ORB_CMP_AGREE],
            R[k].n[ORB_CMP_NARROW], R[k].n[ORB_CMP_DIFFER], R[k].na);
        cell(out, len, &used, R[k].detail[0] ? R[k].detail
                                             : agree_text(k));
        if (R[k].outside > 0)
            PUT("; in %ld of these checks gamma1^2 > 1 - c^2 on the whole"
                " solution: gamma2 imaginary, no real motion (21.range)",
                R[k].outside);
        if (R[k].kinds[0] + R[k].kinds[1] > 0)
            PUT("; the printed conditions hold without a derived motion at"
                " %ld points and fail where there is one at %ld",
                R[k].kinds[0], R[k].kinds[1]);
        PUT(" |\n");
    }
    PUT("\nCounts are (agrees / narrower / contradicted; not applicable:"
        " the printed conditions of the form fail at the point).\n\n");
    {
        /* the one comparable piece of 24.p: its gamma1dot term */
        sym_expr F = NULL, z = NULL;
        int zero = 0;
        if (orb_cmp_formula(&F, "B1 - 2*A", "-(A*(1 - c^2) + C*c^2)", D, err)
            || sym_normal(&z, F) != SYM_OK || sym_is_zero(&zero, z) != SYM_OK)
            bad = 1;
        sym_free(F);
        sym_free(z);
        if (bad)
            return orb_err_set(err, "time solution: (24): %s",
                               sym_last_error());
        PUT("(24) is unreadable (24.p, 24.rest, below).  One piece of 24.p"
            " can be set against (9), omega = psidot gamma + (0, 0,"
            " gamma1dot/gamma2), p = psidot gamma1 with psidot = (f - l.gamma"
            " - C c gamma1dot/gamma2)/D, D = A(1 - c^2) + C c^2 on B = A: if"
            " the first fraction of 24.p is read up to its first"
            " denominator, 2B1B3C(B1 - 2A)sqrt(1 - c^2 - gamma1^2), its"
            " gamma1dot term is c C gamma1 gamma1dot/((B1 - 2A) gamma2) with"
            " |gamma2| = sqrt(1 - c^2 - gamma1^2), and B1 - 2A = -D %s"
            " (symbolic, B1 of aux.B1), so it is the gamma1dot term -C c"
            " gamma1 gamma1dot/(D gamma2) of (9) up to the sign of gamma2."
            "  This cut is a choice the transcription does not make, so no"
            " verdict is recorded; the rest of p, and q, r, are not"
            " compared.\n\n", zero ? "identically" : "fails");
    }
    return used >= len ? orb_err_set(err, "time solution: report too long")
                       : 0;
}
