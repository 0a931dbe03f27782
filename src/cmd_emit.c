/* cmd_emit.c: the emit job (emit.h, doc/emit.md): a certificate read
   with verify/'s JSON reader, its point re-derived from its inputs as
   orbital recheck does, the time solution set from it and written out as
   standalone C. */
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "outfile.h"
#include "branch_find.h"
#include "emit.h"
#include "recheck.h"

static char * dup_str(const char * s)
{
    char * r;
    if (s == NULL)
        return NULL;
    r = malloc(strlen(s) + 1);
    strcpy(r, s);
    return r;
}

static int problem(const char * path, long line, const char * what, int rc)
{
    vfy_cert_problem("emit", path, line, what);
    return rc;
}

/* Reads the certificate's inputs into c->in (strings pointing into j)
   and its stated hash; checks the stated statuses of 4 and 5. */
static int read_cert(orb_cert_t c, const char ** hash,
                     const vfy_json_struct * j, const char * path)
{
    const vfy_json_struct * v, * sts;
    char msg[700];
    int k;
    if (vfy_cert_inputs(&c->in, j, path, "emit"))
        return 2;
    v = vfy_json_get(j, "box");
    if (v != NULL && v->type != VFY_JSON_NULL)
        return problem(path, v->line, "refused: a certificate of a box of"
                       " points has no single motion to emit (certify one"
                       " point)", 1);
    v = vfy_json_get(vfy_json_get(j, "system"), "hash");
    if (v == NULL || v->type != VFY_JSON_STRING
        || strncmp(v->str, "fnv1a64:", 8) != 0)
        return problem(path, v ? v->line : j->line, "no system hash"
                       " \"fnv1a64:...\"", 2);
    *hash = v->str;
    sts = vfy_json_get(j, "statements");
    if (sts == NULL || sts->type != VFY_JSON_ARRAY
        || sts->n != ORB_CERT_NSTMT)
        return problem(path, sts ? sts->line : j->line, "statements must be"
                       " an array of 6", 2);
    for (k = 3; k < 5; k++)
    {
        const vfy_json_struct * e = sts->kids + k,
            * st = vfy_json_get(e, "status"), * re = vfy_json_get(e, "reason"),
            * ti = vfy_json_get(e, "title");
        if (st == NULL || st->type != VFY_JSON_STRING)
            return problem(path, e->line, "a statement without a status", 2);
        if (ti != NULL && ti->type == VFY_JSON_STRING
            && strcmp(ti->str, orb_cert_titles[k]) != 0
            && strcmp(ti->str, orb_cert_curve_titles[k - 3]) != 0
            && strcmp(ti->str, orb_cert_circ_titles[k - 3]) != 0)
        {
            snprintf(msg, sizeof(msg), "statement %d has the title"
                     " '%.200s', of neither the circle nor another orbit",
                     k + 1, ti->str);
            return problem(path, ti->line, msg, 2);
        }
        if (strcmp(st->str, "proven") != 0)
        {
            snprintf(msg, sizeof(msg), "refused: statement %d (%s) is %s in"
                     " the certificate: %.400s", k + 1, ti != NULL
                     && ti->type == VFY_JSON_STRING ? ti->str : c->title[k],
                     st->str, re && re->str ? re->str : "");
            return problem(path, st->line, msg, 1);
        }
    }
    return 0;
}

int orb_emit_load(orb_timesol_t ts, orb_emit_info_t info, const char * path,
                  int kind)
{
    vfy_json_struct j;
    orb_cert_t c;
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b;
    const char * hash = NULL;
    char msg[600];
    fmpq * vals;
    int * given, bad, k;

    if (vfy_cert_parse_file(&j, path, "emit"))
        return 2;
    orb_cert_init(c);
    if ((bad = read_cert(c, &hash, &j, path)) != 0)
        goto out;
    if (orb_branch_find_sys(m, d, res, &b, c->in.model, c->in.fix,
                            c->in.ansatz, c->in.branch, c->in.circulating,
                            "emit") != 0)
    {
        const vfy_json_struct * v = vfy_json_get(&j, "inputs");
        vfy_cert_problem("emit", path, v ? v->line : j.line, "its inputs"
                         " (model, fix, ansatz, branch) do not give back its"
                         " branch, as above");
        bad = 2;
        goto out;
    }
    vals = _fmpq_vec_init(d->sys->nvars + 1);
    given = calloc(d->sys->nvars + 1, sizeof(int));
    if (orb_cert_values(c, vals, given, c->in.set, d->sys, b, "emit")
        || orb_cert_point(c, b, d, vals, "emit"))
        bad = 2;
    else if (c->alg != NULL)
        bad = problem(path, j.line, "refused: the certificate is at an"
                      " algebraic point (values ~VALUE); emit writes the"
                      " closed form at rational points only, its forms being"
                      " built from the exact gamma1dot^2", 1);
    if (!bad)
    {
        orb_certify(c, m, d, b);
        if (strcmp(hash + 8, c->hash) != 0)
            bad = problem(path, j.line, "refused: the system hash differs"
                          " from the one re-derived from the inputs", 1);
        for (k = 3; k < 5 && !bad; k++)
            if (c->st[k].status != ORB_CERT_PROVEN)
            {
                snprintf(msg, sizeof(msg), "refused: statement %d (%s) is"
                         " not proven when re-derived: %.400s", k + 1,
                         c->title[k], c->st[k].reason);
                bad = problem(path, j.line, msg, 1);
            }
    }
    /* double-double needs about 110 bits; MPFR the certificate's
       precision, 64 guard bits and 128 for the reduction at large t */
    if (!bad && orb_timesol_set_cert(ts, c, m, d, kind == ORB_EMIT_MPFR
                                     ? c->prec + 192 : FLINT_MAX(c->prec,
                                                                 256),
                                     msg, sizeof(msg)))
    {
        fprintf(stderr, "orbital: emit: %s: refused: no closed form: %s\n",
                path, msg);
        bad = 1;
    }
    if (!bad)
    {
        info->path = dup_str(path);
        info->branch = dup_str(c->in.branch);
        info->hash = dup_str(hash);
        info->fix = dup_str(c->in.fix);
        info->ansatz = dup_str(c->in.ansatz);
        info->model = dup_str(c->in.model);
        info->set = dup_str(c->in.set);
        info->digits = c->in.digits;
        info->prec = c->prec;
        info->oneway = c->curve_dir == 0 ? 0 : c->curve_s2 * c->curve_s3
                                               * c->curve_dir;
    }
    _fmpq_vec_clear(vals, d->sys->nvars + 1);
    free(given);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
out:
    orb_cert_clear(c);
    vfy_json_clear(&j);
    return bad;
}

static void usage(FILE * fp)
{
    fprintf(fp,
"usage: orbital emit CERT.json -o FILE [--precision double|mpfr]\n"
"Reads a certificate of orbital certify (statements 4 and 5 proven),\n"
"re-derives its point from the inputs and writes FILE, a standalone C99\n"
"file evaluating the closed-form time solution (doc/emit.md):\n"
"  double: int solution_state(double t, double y[6]), libm only, each\n"
"          component within 8 ulp of its largest magnitude;\n"
"  mpfr:   int solution_state_mpfr(mpfr_t y[6], const mpfr_t t) at the\n"
"          certificate's precision (link -lmpfr -lgmp).\n"
"Compiled with -DSOLUTION_MAIN the file prints the state on a grid of t.\n"
"FILE is written whole or not at all.  Exit 0: written; 1: refused (a\n"
"statement not proven, no closed form); 2: bad input.\n");
}

int orb_cmd_emit(int argc, char ** argv)
{
    const char * cert = NULL, * out = NULL, * precision = "double";
    orb_timesol_t ts;
    orb_emit_info_t info;
    int i, kind, bad;
    for (i = 1; i < argc; i++)
    {
        const char * a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0)
        {
            usage(stdout);
            return 0;
        }
        if (strcmp(a, "-o") == 0 || strcmp(a, "--precision") == 0)
        {
            const char * x = cli_arg(argc, argv, &i);
            if (x == NULL)
                return 2;
            if (a[1] == 'o')
                out = x;
            else
                precision = x;
        }
        else if (a[0] == '-' && a[1] != '\0')
        {
            fprintf(stderr, "orbital: emit: unknown option '%s'\n", a);
            usage(stderr);
            return 2;
        }
        else if (cert != NULL)
        {
            fprintf(stderr, "orbital: emit: one certificate, not '%s' and"
                    " '%s'\n", cert, a);
            return 2;
        }
        else
            cert = a;
    }
    if (cert == NULL || out == NULL)
    {
        fprintf(stderr, "orbital: emit: a certificate and -o FILE are"
                " required\n");
        usage(stderr);
        return 2;
    }
    if (strcmp(precision, "double") == 0)
        kind = ORB_EMIT_DOUBLE;
    else if (strcmp(precision, "mpfr") == 0)
        kind = ORB_EMIT_MPFR;
    else
    {
        fprintf(stderr, "orbital: emit: --precision: expected double or"
                " mpfr, not '%s'\n", precision);
        return 2;
    }
    if (orb_outfile_check(out, "emit"))
        return 2;
    orb_timesol_init(ts);
    orb_emit_info_init(info);
    bad = orb_emit_load(ts, info, cert, kind);
    if (!bad)
    {
        bad = orb_emit_write(out, kind, ts, info);
        if (!bad)
            printf("emit %s: %s (%s, m = %.6g, branch %s)\n", cert, out,
                   precision, arf_get_d(arb_midref(ts->m), ARF_RND_NEAR),
                   info->branch);
    }
    orb_emit_info_clear(info);
    orb_timesol_clear(ts);
    return bad;
}
