/* cmd_compare.c: the compare job, the paper's conditions checked. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "outfile.h"
#include "cli.h"
#include "compare.h"

static void usage(FILE * fp)
{
    fprintf(fp,
"usage: orbital compare [--paper FILE] [--points N] [--seed S] [-o FILE]\n"
"Checks each printed condition (12)-(19) (default data/paper/conditions.txt)\n"
"against the derived branches of gamma3 = c, and the time solution (21)-(23)\n"
"on the even family, and writes a Markdown report\n"
"(to FILE, written whole or not at all, or to standard output).\n");
}

int orb_cmd_compare(int argc, char ** argv)
{
    const char * paper = "data/paper/conditions.txt", * outfile = NULL;
    long points = 3, seed = 1;
    orb_err_t err;
    FILE * out = stdout;
    orb_outfile_t of;
    int i, bad;

    for (i = 1; i < argc; i++)
    {
        const char * a = argv[i], * x;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
        {
            usage(stdout);
            return 0;
        }
        if (strcmp(a, "--paper") && strcmp(a, "--points")
            && strcmp(a, "--seed") && strcmp(a, "-o"))
        {
            fprintf(stderr, "orbital: compare: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        }
        if ((x = cli_arg(argc, argv, &i)) == NULL)
            return 2;
        if (strcmp(a, "--paper") == 0)
            paper = x;
        else if (strcmp(a, "-o") == 0)
            outfile = x;
        else if (strcmp(a, "--points") == 0)
        {
            if (cli_long(&points, a, x, 1, 1000))
                return 2;
        }
        else if (cli_long(&seed, a, x, 0, 2147483647L))
            return 2;
    }
    if (outfile != NULL)
    {
        if (orb_outfile_check(outfile, "compare"))
            return 2;
        if (orb_outfile_open(of, outfile, "compare"))
            return 1;
        out = of->fp;
    }
    bad = orb_compare_paper(out, paper, points, (ulong) seed, err);
    if (bad)
        fprintf(stderr, "orbital: %s\n", err->msg);
    if (outfile != NULL && orb_outfile_commit(of, !bad, "compare"))
        bad = 1;
    return bad ? 1 : 0;
}
