/* explore_report.c: the report of a run, Markdown and LaTeX. */
#include <string.h>
#include "explore.h"
#include "certify.h"

static const char * const class_word[] =
{
    "genuine", "equilibria", "non-physical", "no real motion", "drifts",
    "not sampled", "no arc"
};

static const char * const circ_word[] =
{
    "circulating, genuine", "circulating, equilibria",
    "circulating, non-physical", "circulating, no real motion",
    "circulating, drifts", "circulating, not sampled", "circulating, no arc"
};

static const char * cls(const orb_xbranch_struct * b)
{
    if (b->open)
        return b->circ ? "circulating, OPEN (not solved)"
                       : "OPEN (not solved)";
    if (b->cls < 0 || b->cls > 6)
        return "?";
    return b->circ ? circ_word[b->cls] : class_word[b->cls];
}

/* The certificate column: how many statements a certified point has
   proven (statement 4, a motion, among them), or why there is none. */
static const char * cert_word(const orb_xbranch_struct * b, char * buf,
                              size_t len)
{
    if (b->cert_motion)
    {
        snprintf(buf, len, "motion proven, %d of %d statements",
                 b->cert_proven, ORB_CERT_NSTMT);
        return buf;
    }
    return b->cert_tried ? "no motion proven" : "none";
}

static void size_row(FILE * fp, const char * what, const orb_xsys_struct * z)
{
    fprintf(fp, "| %s | %ld | %ld | %ld | %ld | %ld | %.0f ms | %ld | %s |\n",
            what, (long) z->neqs, (long) z->nvars, (long) z->maxdeg,
            (long) z->maxterms, (long) z->terms, z->ms, (long) z->nbranches,
            orb_solve_status_word(z->status, z->limit));
}

static void list(FILE * fp, const char * title, const orb_xstrs_struct * v,
                 const char * suffix)
{
    slong i;
    if (v->n == 0)
        return;
    fprintf(fp, "\n%s:\n\n```\n", title);
    for (i = 0; i < v->n; i++)
        fprintf(fp, "%s%s\n", v->s[i], suffix);
    fprintf(fp, "```\n");
}

void orb_explore_fprint_md(FILE * fp, const orb_explore_t x)
{
    slong i, j, genuine = 0, matched = 0, nopen = 0;
    fprintf(fp, "# orbital explore: %s on the model %s\n\n", x->ansatz,
            x->model);
    fprintf(fp, "Ansatz `%s`, model `%s`, values `%s`, seed %lu.  Derive"
            " %.0f ms, whole run %.0f ms.\n\n", x->ansatz, x->model,
            x->set[0] ? x->set : "(none)", (unsigned long) x->seed,
            x->derive_ms, x->total_ms);
    fprintf(fp, "## The coefficient system\n\n| system | equations |"
            " unknowns | max degree | max terms | terms | solve | branches"
            " | status |\n|---|---|---|---|---|---|---|---|---|\n");
    size_row(fp, "generic", &x->sys);
    if (x->has_circ)
        size_row(fp, x->circ.nvars > x->sys.nvars
                 ? "circulating (S^2 = lambda1 W)"
                 : "circulating ((5) squared)", &x->circ);
    fprintf(fp, "\n## Branches\n\n| branch | system | class | dimension |"
            " known solution | certificate |\n|---|---|---|---|---|---|\n");
    for (i = 0; i < x->nb; i++)
    {
        const orb_xbranch_struct * b = x->b + i;
        char cw[64];
        genuine += (!b->circ && b->cls == ORB_CLASS_GENUINE);
        matched += (b->match.n > 0);
        nopen += b->open;
        fprintf(fp, "| %s | %s | %s | %s%ld | ", b->id, b->circ
                ? "circulating" : "generic", cls(b), b->open ? "<= " : "",
                (long) b->dim);
        for (j = 0; j < b->match.n; j++)
            fprintf(fp, "%s%s", j ? "; " : "", b->match.s[j]);
        fprintf(fp, "%s | %s |\n", b->match.n ? "" : b->open
                ? "not compared" : "new", cert_word(b, cw, sizeof(cw)));
    }
    fprintf(fp, "\n%ld branches, %ld genuine, %ld matching a known"
            " solution, %ld new", (long) x->nb, (long) genuine,
            (long) matched, (long) (x->nb - matched - nopen));
    if (nopen > 0)
        fprintf(fp, ", %ld OPEN (not solved: the run is incomplete, and a"
                " known solution not found may lie in one of them)",
                (long) nopen);
    fprintf(fp, ".\n\n## Known solutions (data/known/)\n\n");
    for (i = 0; i < x->known.n; i++)
        fprintf(fp, "- %s\n", x->known.s[i]);
    for (i = 0; i < x->nb; i++)
    {
        const orb_xbranch_struct * b = x->b + i;
        fprintf(fp, "\n### Branch %s (%s system): %s, dimension %s%ld\n\n",
                b->id, b->circ ? "circulating" : "generic", cls(b),
                b->open ? "at most " : "", (long) b->dim);
        if (!b->open)
            fprintf(fp, "- classification: %s\n", b->reason);
        if (b->limit_of[0] != '\0')
            fprintf(fp, "- in the closure of branch %s: limits of its points"
                    " where a denominator of it vanishes\n", b->limit_of);
        if (b->open)
            fprintf(fp, "- OPEN: %s\n", b->reason);
        else
        {
            fprintf(fp, "- back-substitution into its system: %s\n",
                    b->exact ? "every equation vanishes (exact)" : "FAILS");
            if (b->direct >= 0)
                fprintf(fp, "- the direct route from (1)%s: %s\n", b->circ
                        ? " for a motion one way ((R0 + R2 G)^2 = R1^2 G)"
                        : "", b->direct ? "every equation vanishes on the"
                        " whole branch (exact)" : "FAILS");
        }
        fprintf(fp, "- free: %s\n", b->free_names[0] ? b->free_names
                : "(none)");
        fprintf(fp, "- known: ");
        for (j = 0; j < b->match.n; j++)
            fprintf(fp, "%s%s", j ? "; " : "", b->match.s[j]);
        fprintf(fp, "%s\n", b->match.n ? "" : b->open ? "not compared (not"
                " solved)" : "new (matches no known solution)");
        fprintf(fp, "- certificate: %s\n", b->cert);
        list(fp, "Relations", &b->rel, "");
        list(fp, "Triangular relations", &b->tri, "");
        list(fp, "Nonzero conditions", &b->nz, " != 0");
    }
    fprintf(fp, "\n## Notes\n\n");
    for (i = 0; i < x->notes.n; i++)
        fprintf(fp, "%s\n\n", x->notes.s[i]);
}

/* Writes s with LaTeX's special characters escaped. */
static void tex_esc(FILE * fp, const char * s)
{
    for (; *s; s++)
    {
        if (strchr("&%$#_{}", *s))
            fprintf(fp, "\\%c", *s);
        else if (*s == '~' || *s == '^' || *s == '\\')
            fprintf(fp, "\\textascii%s{}", *s == '~' ? "tilde" : *s == '^'
                    ? "circum" : "");
        else
            fputc(*s, fp);
    }
}

void orb_explore_fprint_latex(FILE * fp, const orb_explore_t x)
{
    slong i, j;
    fprintf(fp, "%% orbital explore: ");
    tex_esc(fp, x->ansatz);
    fprintf(fp, " on %s (a fragment: needs amsmath)\n", x->model);
    fprintf(fp, "\\begin{table}[ht]\n\\centering\n\\begin{tabular}{llllrl}"
            "\n\\hline\nbranch & system & class & known solution &"
            " dim & certificate \\\\\n\\hline\n");
    for (i = 0; i < x->nb; i++)
    {
        const orb_xbranch_struct * b = x->b + i;
        char cw[64];
        fprintf(fp, "\\texttt{%s} & %s & ", b->id, b->circ ? "circulating"
                : "generic");
        tex_esc(fp, cls(b));
        fprintf(fp, " & ");
        for (j = 0; j < b->match.n; j++)
        {
            fprintf(fp, "%s", j ? "; " : "");
            tex_esc(fp, b->match.s[j]);
        }
        fprintf(fp, "%s & %s%ld & %s \\\\\n", b->match.n ? "" : b->open
                ? "not compared" : "new", b->open ? "$\\le$ " : "",
                (long) b->dim, cert_word(b, cw, sizeof(cw)));
    }
    fprintf(fp, "\\hline\n\\end{tabular}\n\\caption{Branches of the"
            " coefficient system of \\texttt{");
    tex_esc(fp, x->ansatz);
    fprintf(fp, "} (model %s): %ld generic equations in %ld unknowns.}\n"
            "\\end{table}\n", x->model, (long) x->sys.neqs,
            (long) x->sys.nvars);
    for (i = 0; i < x->nb; i++)
    {
        const orb_xbranch_struct * b = x->b + i;
        slong n = b->rel_tex.n + b->tri_tex.n;
        fprintf(fp, "\n\\paragraph{Branch \\texttt{%s}} (", b->id);
        tex_esc(fp, cls(b));
        fprintf(fp, ", dimension %s%ld; free: ", b->open ? "at most " : "",
                (long) b->dim);
        tex_esc(fp, b->free_names[0] ? b->free_names : "none");
        fprintf(fp, ")\n");
        if (n == 0)
        {
            fprintf(fp, "No relation: every unknown is free.\n");
            continue;
        }
        fprintf(fp, "\\begin{align*}\n");
        for (j = 0; j < n; j++)
            fprintf(fp, "%s%s\n", j < b->rel_tex.n ? b->rel_tex.s[j]
                    : b->tri_tex.s[j - b->rel_tex.n], j + 1 < n ? " \\\\"
                    : "");
        fprintf(fp, "\\end{align*}\n");
    }
}
