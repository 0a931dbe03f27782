/*
    compare.c: each printed condition (12)-(19) against the derivation.

    The printed family fixes 14 parameters in terms of ten free ones (the
    seven the paper lists and A, C, c).  Two tests:
    - exact: the printed relations substituted into the fully symbolic
      coefficient system; every equation vanishing proves the printed
      family solves it;
    - per formula, at random rational points of the ten free parameters
      (with K23 = 0, the paper's normalisation of the turn about the axis
      when B = A): the system is solved exactly at the point and each
      printed formula lhs - rhs is evaluated on every genuine derived
      branch: zero (agrees), a non-zero number (contradicted, the point
      is the witness), or still depending on unknowns that the derivation
      leaves free (the printed condition is narrower than derived).
*/
#include <stdlib.h>
#include <string.h>
#include "compare_time.h"

/* Returns the equation number of an entry id ("14", "15.k1") or 0. */
static int eq_number(const char * id)
{
    return atoi(id);
}


/* Returns 1 if name is one of the unknowns a "narrower" detail lists
   (the words after "among"). */
static int names_unknown(const char * detail, const char * name)
{
    const char * p = strstr(detail, "among");
    size_t n = strlen(name);
    if (p == NULL)
        return 0;
    for (p += 5; *p; p++)
        if (p[-1] == ' ' && strncmp(p, name, n) == 0
            && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

int orb_compare_paper(FILE * out, const char * paper_file, long npoints,
                      ulong seed, orb_err_t err)
{
    orb_paper_t p;
    orb_cmp_defs_t D;
    orb_cmp_formula_struct fm[ORB_CMP_MAXF], fm2[ORB_CMP_MAXF];
    const char * fix[8];
    size_t nfix = 0;
    const orb_paper_entry_struct * fe;
    char * fnames[ORB_NPARAMS];
    fmpq vals[ORB_NPARAMS];
    size_t nf = 0, nfree = 0, i;
    long pt;
    int bad = 0;
    orb_rand_t r;
    char exact_msg[2][1024];
    char * fix_text = NULL;

    orb_paper_init(p);
    if (orb_paper_read_file(p, paper_file))
    {
        orb_err_set(err, "%s", p->err);
        orb_paper_clear(p);
        return 1;
    }
    if (orb_cmp_defs_init(D, p, err))
    {
        orb_paper_clear(p);
        return 1;
    }
    fe = orb_paper_find(p, "free");
    for (i = 0; fe != NULL && i < fe->nnames; i++)
        fnames[nfree++] = fe->names[i];
    fnames[nfree++] = "A";
    fnames[nfree++] = "C";
    fnames[nfree++] = "c";
    for (i = 0; i < p->n && !bad && nf + 1 < ORB_CMP_MAXF; i++)
    {
        const orb_paper_entry_struct * e = p->entry + i;
        int q = eq_number(e->id);
        if (e->kind != ORB_PAPER_RELATION || q < 12 || q > 19)
            continue;
        memset(fm + nf, 0, sizeof(orb_cmp_formula_struct));
        fm[nf].e = e;
        bad = orb_cmp_formula(&fm[nf].F, e->lhs, e->rhs, D, err);
        nf++;
        if (!bad && strcmp(e->id, "18") == 0)
        {
            memset(fm + nf, 0, sizeof(orb_cmp_formula_struct));
            fm[nf].e = e;
            fm[nf].alt = 1;
            bad = orb_cmp_formula(&fm[nf].F, "f + (K11 + K22 + K33)/4",
                                  e->rhs, D, err);
            nf++;
        }
    }
    for (i = 0; i < nfree; i++)
        fmpq_init(vals + i);
    orb_rand_init(r, seed);
    for (pt = 0; pt < npoints && !bad; pt++)
        bad = orb_cmp_at_point(fm, nf, fnames, nfree, vals, NULL, 0, r,
                               err);
    /* second pass: the names that the derivation leaves free but the
       paper fixes get their printed values */
    for (i = 0; i < nf && !bad; i++)
    {
        size_t k;
        fm2[i] = fm[i];
        fm2[i].agree = fm2[i].narrow = fm2[i].differ = fm2[i].nogen = 0;
        fm2[i].detail[0] = '\0';
        if (fm[i].narrow == 0 || fm[i].alt)
            continue;
        for (k = 0; k < nf; k++)
            if (names_unknown(fm[i].detail, fm[k].e->lhs) && !fm[k].alt
                && orb_param_index(fm[k].e->lhs) >= 0 && nfix < 8)
            {
                size_t q, dup = 0;
                for (q = 0; q < nfix; q++)
                    dup |= (strcmp(fix[q], fm[k].e->lhs) == 0);
                if (!dup)
                    fix[nfix++] = fm[k].e->lhs;
            }
    }
    orb_rand_init(r, seed);
    for (pt = 0; pt < npoints && !bad && nfix > 0; pt++)
        bad = orb_cmp_at_point(fm2, nf, fnames, nfree, vals, fix, nfix, r,
                               err);
    if (!bad)
        bad = orb_cmp_exact(exact_msg, &fix_text, nfix > 0 ? fm2 : fm, nf,
                            err);
    if (!bad)
    {
        char * quartic = malloc(8192);
        quartic[0] = '\0';
        bad = orb_cmp_quartic(quartic, 8192, fm, nf, fnames,
                                  nfree, vals, npoints, seed, err);
        char * time_text = malloc(ORB_CMP_TIME_LEN);
        time_text[0] = '\0';
        if (!bad)
            bad = orb_cmp_time(time_text, ORB_CMP_TIME_LEN, p, D, fnames,
                               nfree, vals, npoints, seed, err);
        if (!bad)
            orb_cmp_report(out, p, fm, fm2, nf, fix, nfix, npoints, seed,
                           exact_msg, fix_text, quartic, time_text);
        free(time_text);
        free(quartic);
    }
    free(fix_text);
    for (i = 0; i < nfree; i++)
        fmpq_clear(vals + i);
    for (i = 0; i < nf; i++)
        sym_free(fm[i].F);
    orb_cmp_defs_clear(D);
    orb_paper_clear(p);
    return bad;
}
