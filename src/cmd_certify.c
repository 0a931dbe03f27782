/* cmd_certify.c: the certify job (certify.h, doc/certificate.md). */
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "outfile.h"
#include "branch_find.h"
#include "certify.h"

static void usage(FILE * fp)
{
    fprintf(fp,
"usage: orbital certify --branch ID --set NAME=VALUE,... --digits D\n"
"                       [-o FILE] [--ansatz 'gamma3 = c'] [--model FILE]\n"
"                       [--fix LIST] [--force NAME=VALUE,...]\n"
"                       [--perturb NAME=EPS,...] [--prec BITS]\n"
"                       [--circulating]\n"
"       orbital certify --branch ID --digits D (--points FILE |\n"
"                       --grid NAME=lo:hi:n,...) [--set COMMON] [--shard i/n]\n"
"                       [-o FILE] [--fix ...] [--ansatz ...] [--model ...]\n"
"Finds branch ID as eval does, builds the exact point from the free values\n"
"(--force sets dependent unknowns by hand, --perturb adds EPS to free\n"
"ones keeping the dependents) and decides six statements about it with\n"
"exact arithmetic and Arb balls at about 3.33 D + 30 bits (--prec\n"
"overrides).  A free value may be an interval NAME=[lo,hi] (exact, lo <=\n"
"hi): then every statement is decided for every point of the box, or not\n"
"proven.  On a branch whose triangular relations fix irrational numbers,\n"
"NAME=~VALUE gives a triangular unknown as the real root of its relation\n"
"nearest VALUE: the point is then that real algebraic point.\n"
"Writes the certificate (doc/certificate.md) to FILE, whole\n"
"or not at all.  Exit 0: all proven; 1: refused (statement 1, 2 or 3\n"
"disproven, nothing written); 3: written, some statement not proven or\n"
"disproven; 2: bad input.\n"
"--circulating takes branch ID of the circulating system (solve\n"
"--circulating lists it; on the circle its S form): motions that run one\n"
"way round the orbit, with their direction in statement 4.\n"
"The second form is a sweep: one certificate per point, as JSON lines;\n"
"--shard i/n takes points i, i + n, ... (1-based), so that GNU parallel or\n"
"a job array spreads a sweep over machines.  Exit 0: every point proven,\n"
"3: some statement of some point not proven.\n");
}

int orb_cmd_certify(int argc, char ** argv)
{
    const char * out = NULL, * digits = NULL, * prec = NULL;
    const char * points = NULL, * grid = NULL, * shard = NULL;
    orb_cert_t c;
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b = NULL;
    int i, bad = 0, k, all = 1;
    long dg = 0, pb = 0;

    orb_cert_init(c);
    c->in.ansatz = "gamma3 = c";
    for (i = 1; i < argc; i++)
    {
        const char * a = argv[i], * x;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
        {
            usage(stdout);
            orb_cert_clear(c);
            return 0;
        }
        if (strcmp(a, "--circulating") == 0)
        {
            c->in.circulating = 1;
            continue;
        }
        if (strcmp(a, "--branch") && strcmp(a, "--set") && strcmp(a, "--fix")
            && strcmp(a, "--model") && strcmp(a, "--ansatz")
            && strcmp(a, "--digits") && strcmp(a, "-o")
            && strcmp(a, "--force") && strcmp(a, "--perturb")
            && strcmp(a, "--prec") && strcmp(a, "--points")
            && strcmp(a, "--grid") && strcmp(a, "--shard"))
        {
            fprintf(stderr, "orbital: certify: unknown option '%s'\n", a);
            usage(stderr);
            orb_cert_clear(c);
            return 2;
        }
        if ((x = cli_arg(argc, argv, &i)) == NULL)
        {
            orb_cert_clear(c);
            return 2;
        }
        if (strcmp(a, "--branch") == 0) c->in.branch = x;
        else if (strcmp(a, "--set") == 0) c->in.set = x;
        else if (strcmp(a, "--fix") == 0) c->in.fix = x;
        else if (strcmp(a, "--model") == 0) c->in.model = x;
        else if (strcmp(a, "--ansatz") == 0) c->in.ansatz = x;
        else if (strcmp(a, "--digits") == 0) digits = x;
        else if (strcmp(a, "--force") == 0) c->in.force = x;
        else if (strcmp(a, "--perturb") == 0) c->in.perturb = x;
        else if (strcmp(a, "--prec") == 0) prec = x;
        else if (strcmp(a, "--points") == 0) points = x;
        else if (strcmp(a, "--grid") == 0) grid = x;
        else if (strcmp(a, "--shard") == 0) shard = x;
        else out = x;
    }
    if (out != NULL && orb_outfile_check(out, "certify"))
    {
        orb_cert_clear(c);
        return 2;
    }
    if ((points != NULL || grid != NULL) && c->in.branch != NULL
        && digits != NULL)
    {
        long si = 1, sn = 1;
        char * slash = shard ? strchr(shard, '/') : NULL;
        if (points != NULL && grid != NULL)
        {
            fprintf(stderr, "orbital: certify: --points and --grid exclude"
                    " each other\n");
            orb_cert_clear(c);
            return 2;
        }
        if (shard != NULL)
        {
            char * end;
            si = slash ? strtol(shard, &end, 10) : 0;
            sn = slash ? strtol(slash + 1, &end, 10) : 0;
            if (slash == NULL || *end != '\0' || sn < 1 || si < 1
                || si > sn)
            {
                fprintf(stderr, "orbital: certify: --shard: expected i/n"
                        " with 1 <= i <= n, not '%s'\n", shard);
                orb_cert_clear(c);
                return 2;
            }
        }
        if (cli_long(&dg, "--digits", digits, 1, 100000)
            || (prec != NULL && cli_long(&pb, "--prec", prec, 2, 10000000)))
        {
            orb_cert_clear(c);
            return 2;
        }
        c->in.digits = dg;
        c->in.prec = pb;
        bad = orb_certify_sweep(&c->in, points, grid, si, sn, out);
        orb_cert_clear(c);
        return bad;
    }
    if (c->in.branch == NULL || c->in.set == NULL || digits == NULL)
    {
        fprintf(stderr, "orbital: certify: --branch, --set and --digits are"
                " required\n");
        orb_cert_clear(c);
        return 2;
    }
    if (cli_long(&dg, "--digits", digits, 1, 100000)
        || (prec != NULL && cli_long(&pb, "--prec", prec, 2, 10000000)))
    {
        orb_cert_clear(c);
        return 2;
    }
    c->in.digits = dg;
    c->in.prec = pb;
    if ((bad = orb_branch_find_sys(m, d, res, &b, c->in.model, c->in.fix,
                                   c->in.ansatz, c->in.branch,
                                   c->in.circulating, "certify")) != 0)
    {
        orb_cert_clear(c);
        return bad;
    }
    if (orb_cert_point_from_inputs(c, b, d, "certify"))
        bad = 2;
    else if (c->box != NULL && (!orb_derived_is_circle(d)
                                || c->in.circulating))
    {
        fprintf(stderr, "orbital: certify: --set: a box (intervals) is"
                " certified on the circle gamma3 = c of the generic system"
                " only; give numbers\n");
        bad = 2;
    }
    if (!bad)
    {
        orb_certify(c, m, d, b);
        orb_cert_fprint_text(stdout, c);
        for (k = 0; k < ORB_CERT_NSTMT; k++)
            all &= c->st[k].status == ORB_CERT_PROVEN;
        for (k = 0; k < 3 && !bad; k++)
            if (c->st[k].status == ORB_CERT_DISPROVEN)
            {
                fprintf(stderr, "orbital: certify: refused: statement %d"
                        " (%s) is %s\n", k + 1, c->title[k],
                        c->st[k].reason);
                bad = 1;
            }
        if (!bad && out != NULL && orb_cert_write(c, out))
            bad = 1;
        if (!bad && !all)
            bad = 3;
    }
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    orb_cert_clear(c);
    return bad;
}
