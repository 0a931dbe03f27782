/* cmd_explore.c: the explore job: a full run of one ansatz, a report. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "outfile.h"
#include "cli.h"
#include "explore.h"

static void usage(FILE * fp)
{
    fprintf(fp,
"usage: orbital explore --ansatz 'gamma3 = P(gamma1)' [--model NAME|FILE]\n"
"                       [--set NAME=VALUE,...] [-o REPORT.md]\n"
"                       [--latex REPORT.tex] [--circulating] [--normalise]\n"
"                       [--seed S] [--samples N] [--digits D]\n"
"                       [--known DIR] [--time-limit SECONDS]\n"
"Derives and solves the coefficient system of the ansatz and reports: its\n"
"size (equations, unknowns, degrees, terms, times); every branch with its\n"
"relations, nonzero conditions, classification and free unknowns; which\n"
"branches match a known solution of data/known/ exactly (doc/known.md)\n"
"and which are new; a certified sample point of each genuine branch (free\n"
"values from the seed, small rationals; algebraic where the relations\n"
"are irrational) and the six statements proven there.  Markdown\n"
"to -o (default standard output), a LaTeX fragment with --latex; both\n"
"written whole or not at all.  --model NAME reads data/models/NAME.model.\n"
"--circulating adds the perfect-square case, where Lagrange's precession\n"
"and most of the Bobylev-Steklov family lie; --normalise (A = B given) sets K23 = 0 as\n"
"orbital solve does.  --time-limit stops each solve after that many\n"
"seconds (between steps): the report then lists the unsolved branches as\n"
"OPEN and the exit status is 1.  Progress on stderr when it is a\n"
"terminal.\n"
"(doc/explore.md)\n");
}

/* Writes x to path (Markdown or LaTeX) through a temporary file and a
   rename; returns 0, or 1 after printing why. */
static int write_whole(const orb_explore_t x, const char * path, int tex)
{
    orb_outfile_t f;
    if (orb_outfile_open(f, path, "explore"))
        return 1;
    if (tex)
        orb_explore_fprint_latex(f->fp, x);
    else
        orb_explore_fprint_md(f->fp, x);
    return orb_outfile_commit(f, 1, "explore");
}

int orb_cmd_explore(int argc, char ** argv)
{
    orb_explore_opts_struct o;
    const char * out = NULL, * tex = NULL;
    orb_explore_t x;
    orb_err_t err;
    int i, st, normalise = 0;
    long v;

    orb_explore_opts_init(&o);
    o.progress = isatty(2);
    for (i = 1; i < argc; i++)
    {
        const char * a = argv[i], * y;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
        {
            usage(stdout);
            return 0;
        }
        if (strcmp(a, "--circulating") == 0)
        {
            o.circulating = 1;
            continue;
        }
        if (strcmp(a, "--normalise") == 0)
        {
            normalise = 1;
            continue;
        }
        if (strcmp(a, "--ansatz") && strcmp(a, "--model") && strcmp(a, "-o")
            && strcmp(a, "--set") && strcmp(a, "--latex")
            && strcmp(a, "--seed") && strcmp(a, "--samples")
            && strcmp(a, "--digits") && strcmp(a, "--known")
            && strcmp(a, "--time-limit"))
        {
            fprintf(stderr, "orbital: explore: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        }
        if ((y = cli_arg(argc, argv, &i)) == NULL)
            return 2;
        if (strcmp(a, "--ansatz") == 0) o.ansatz = y;
        else if (strcmp(a, "--model") == 0) o.model = y;
        else if (strcmp(a, "--set") == 0) o.set = y;
        else if (strcmp(a, "-o") == 0) out = y;
        else if (strcmp(a, "--latex") == 0) tex = y;
        else if (strcmp(a, "--known") == 0) o.known_dir = y;
        else if (strcmp(a, "--time-limit") == 0)
        {
            if (cli_seconds(&o.time_limit, a, y))
                return 2;
        }
        else
        {
            long lo = strcmp(a, "--digits") == 0 ? 5 : strcmp(a, "--seed")
                      == 0 ? 0 : 1;
            if (cli_long(&v, a, y, lo, strcmp(a, "--digits") == 0 ? 10000
                         : 2147483647L))
                return 2;
            if (strcmp(a, "--seed") == 0) o.seed = (ulong) v;
            else if (strcmp(a, "--samples") == 0) o.samples = v;
            else o.digits = v;
        }
    }
    if (o.ansatz == NULL)
    {
        fprintf(stderr, "orbital: explore: --ansatz is required\n");
        return 2;
    }
    if ((out != NULL && orb_outfile_check(out, "explore"))
        || (tex != NULL && orb_outfile_check(tex, "explore")))
        return 2;
    o.normalise = normalise;
    orb_explore_init(x);
    err->msg[0] = '\0';
    st = orb_explore_run(x, &o, err);
    if (st != 0)
    {
        fprintf(stderr, "orbital: %s\n", err->msg);
        orb_explore_clear(x);
        return st;
    }
    if (out != NULL)
        st = write_whole(x, out, 0);
    else
        orb_explore_fprint_md(stdout, x);
    if (st == 0 && tex != NULL)
        st = write_whole(x, tex, 1);
    if (st == 0 && out != NULL)
        printf("explore: %s on %s: %ld branches in %.0f ms; report %s%s%s\n",
               x->ansatz, x->model, (long) x->nb, x->total_ms, out,
               tex ? ", LaTeX " : "", tex ? tex : "");
    if (x->sys.status != ORB_SOLVE_COMPLETE
        || (x->has_circ && x->circ.status != ORB_SOLVE_COMPLETE))
        st = 1;
    orb_explore_clear(x);
    return st ? 1 : 0;
}
