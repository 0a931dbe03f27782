/* compare_report.c: the comparison report in Markdown. */
#include <stdlib.h>
#include <string.h>
#include "compare_time.h"

/* Writes s with '|' escaped (table cells). */
static void cell(FILE * out, const char * s)
{
    for (; s && *s; s++)
    {
        if (*s == '|')
            fputc('\\', out);
        fputc(*s == '\n' ? ' ' : *s, out);
    }
}

/* Writes the verdict table of fm. */
static void table(FILE * out, const orb_cmp_formula_struct * fm, size_t nf)
{
    size_t i;
    fprintf(out, "| id | eq | printed as read | verdict | detail |\n"
            "|---|---|---|---|---|\n");
    for (i = 0; i < nf; i++)
    {
        const orb_cmp_formula_struct * f = fm + i;
        const char * v;
        if (f->differ > 0)
            v = "contradicted";
        else if (f->narrow > 0)
            v = "narrower than derived";
        else if (f->agree > 0 && f->nogen == 0)
            v = "agrees";
        else
            v = "no solution at some point";
        fprintf(out, "| %s%s | %s | `", f->e->id, f->alt ? " (f of (4))" : "",
                f->e->eq);
        cell(out, f->alt ? "f + (K11 + K22 + K33)/4" : f->e->lhs);
        fprintf(out, " = ");
        cell(out, f->e->rhs);
        fprintf(out, "` | %s (%ld/%ld/%ld) | ", v, f->agree, f->narrow,
                f->differ);
        cell(out, f->detail);
        fprintf(out, " |\n");
    }
}

void orb_cmp_report(FILE * out, const orb_paper_t p,
                    const orb_cmp_formula_struct * fm,
                    const orb_cmp_formula_struct * fm2, size_t nf,
                    const char * const * fix, size_t nfix,
                    long npoints, ulong seed, char msg[2][1024],
                    const char * fix_text, const char * quartic_text,
                    const char * time_text)
{
    size_t i;
    fprintf(out, "# The printed conditions (12)-(19) against the derivation"
            "\n\nWritten by `orbital compare` (seed %lu, %ld random rational"
            " points); do not edit.\n\n", (unsigned long) seed, npoints);
    fprintf(out, "Derivation: the coefficient system of gamma3 = c from (5)"
            " (doc/ansatz-circle.md), solved exactly by case splitting; its"
            " branches (other than circles with U + h = 0 on them) are"
            " compared with each printed formula, read as recorded in"
            " `data/paper/conditions.txt`.  f is the cyclic constant"
            " (I omega + l).gamma; (18) is also tried as the printed (4),"
            " f_(4) = f + (tr K)/4.\n\n");
    fprintf(out, "## The printed family as a whole\n\nThe relations NAME ="
            " EXPR of (12)-(19) substituted into the fully symbolic"
            " system:\n\n- f as in (9): %s\n- f as in (4): %s\n\n", msg[0],
            msg[1]);
    fprintf(out, "## Formula by formula\n\nAt each point the ten printed"
            " free parameters (s3, k3, K11, K33, K13, J11, J33, A, C, c)"
            " take random rational values and K23 = 0 (the turn about the"
            " axis of symmetry that the paper uses when B = A); the"
            " system is solved exactly there and each formula evaluated on"
            " the derived family of largest dimension (circles with U + h = 0"
            " set aside).  Verdicts: *agrees* (lhs -"
            " rhs vanishes exactly at every point),"
            " *contradicted* (a non-zero exact value of lhs - rhs, which"
            " for a formula NAME = EXPR is the derived value of NAME minus"
            " the printed one; the witness point is given), *narrower than derived* (the formula holds only on a"
            " sub-family: the derivation leaves the named unknowns"
            " free).  An agreement at random points is evidence; with the"
            " exact test above passing it is a proof for the family.\n\n");
    table(out, fm, nf);
    if (nfix > 0)
    {
        fprintf(out, "\n### With the paper's choice of the further free"
                " unknowns\n\nThe derivation leaves");
        for (i = 0; i < nfix; i++)
            fprintf(out, "%s %s", i ? (i + 1 == nfix ? " and" : ",") : "",
                    fix[i]);
        fprintf(out, " free where the paper fixes them.  The same points"
                " again, with these given their printed values:\n\n");
        table(out, fm2, nf);
    }
    fprintf(out, "\nCounts are (agrees / narrower / contradicted) over the"
            " points.\n\n");
    if (fix_text != NULL)
        fprintf(out, "## The derived formulas for what is contradicted\n\n"
                "%s", fix_text);
    if (quartic_text != NULL)
        fprintf(out, "## What the time solution (21)-(23) needs\n\n"
                "The forms (21)-(23) integrate 1/sqrt of a quartic even in"
                " gamma1.  On the circle gamma1dot^2 = gamma2^2 W/lambda1"
                " with lambda1 = C A (1 - c^2) constant (B = A), so they"
                " need W = W0(gamma1) + gamma2 W1(gamma1) with W1 = 0 and"
                " W0 even, on the derived family (largest dimension, K23 ="
                " 0).\n\n%s\n", quartic_text);
    if (time_text != NULL)
        fputs(time_text, out);
    fprintf(out, "## Not compared\n\n");
    for (i = 0; i < p->n; i++)
    {
        const orb_paper_entry_struct * e = p->entry + i;
        int q = atoi(e->id);
        if (e->kind == ORB_PAPER_UNREADABLE)
            fprintf(out, "- %s %s: unreadable in the transcription.\n",
                    e->id, e->eq);
        else if ((e->kind == ORB_PAPER_RELATION
                  || e->kind == ORB_PAPER_CONDITION) && (q < 12 || q > 19)
                 && (time_text == NULL || !orb_cmp_time_covers(e->id)))
            fprintf(out, "- %s %s: belongs to the time solution (21)-(23);"
                    " not compared yet.\n", e->id, e->eq);
    }
}
