/* certify_json.c: the certificate as JSON (doc/certificate.md). */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "outfile.h"
#include "certify.h"
#include "cli.h"

void orb_cert_ball_strs(char ** mid, char ** rad, const arb_t x, slong n)
{
    char * s = arb_get_str(x, n, 0), * p;
    size_t len = strlen(s);
    if (s[0] == '[' && len > 2)
    {
        s[len - 1] = '\0';
        p = strstr(s, "+/-");
        if (p == s + 1)
        {
            *mid = strdup("0");
            *rad = strdup(p + 4);
        }
        else
        {
            p[-1] = '\0';
            *mid = strdup(s + 1);
            *rad = strdup(p + 4);
        }
    }
    else
    {
        *mid = strdup(s);
        *rad = strdup("0");
    }
    flint_free(s);
}


/* The number of midpoint digits printed for d requested digits. */
static slong ndig(slong digits)
{
    return digits + 5;
}

void orb_cert_fprint_json(FILE * fp, const orb_cert_t c)
{
    slong i, k;
    char dig[32], prec[32];
    const char * const keys[9] =
    {
        "branch", "fix", "ansatz", "model", "set", "force", "perturb",
        "digits", "prec"
    };
    const char * vals[9];
    vals[0] = c->in.branch;
    vals[1] = c->in.fix;
    vals[2] = c->in.ansatz;
    vals[3] = c->in.model;
    vals[4] = c->in.set;
    vals[5] = c->in.force;
    vals[6] = c->in.perturb;
    snprintf(dig, sizeof(dig), "%ld", (long) c->in.digits);
    snprintf(prec, sizeof(prec), "%ld", (long) c->in.prec);
    vals[7] = dig;
    vals[8] = c->in.prec > 0 ? prec : NULL;
    fprintf(fp, "{\n  \"schema\": \"orbital-certificate\",\n"
            "  \"version\": %d,\n  \"tool\": \"orbital %s\",\n"
            "  \"inputs\": {\n", ORB_CERT_SCHEMA, ORB_VERSION);
    for (i = 0; i < 9; i++)
    {
        fprintf(fp, "    \"%s\": ", keys[i]);
        cli_json_str(fp, vals[i]);
        fprintf(fp, "%s\n", i < 8 || c->in.circulating ? "," : "");
    }
    if (c->in.circulating)
        fprintf(fp, "    \"case\": \"circulating\"\n");
    fprintf(fp, "  },\n  \"precision_bits\": %ld,\n", (long) c->prec);
    fprintf(fp, "  \"system\": {\"hash\": \"fnv1a64:%s\", \"equations\":"
            " %ld, \"unknowns\": %ld},\n", c->hash, (long) c->neqs,
            (long) c->nvars);
    fprintf(fp, "  \"point_defined\": %s,\n  \"point\": {\n",
            c->point_ok ? "true" : "false");
    for (i = 0; i < c->nvars; i++)
    {
        char * s = orb_cert_point_str(c, i);
        fprintf(fp, "    \"%s\": \"%s\"%s\n", c->names[i], s,
                i + 1 < c->nvars ? "," : "");
        free(s);
    }
    fprintf(fp, "  },\n  \"box\": ");
    if (c->box == NULL)
        fprintf(fp, "null,\n");
    else
    {
        slong n = 0;
        fprintf(fp, "{\n");
        for (i = 0; i < c->nvars; i++)
            if (c->box->var[i])
            {
                char * lo = fmpq_get_str(NULL, 10, c->box->lo + i);
                char * hi = fmpq_get_str(NULL, 10, c->box->hi + i);
                fprintf(fp, "    \"%s\": {\"lo\": \"%s\", \"hi\": \"%s\"}%s\n",
                        c->names[i], lo, hi, ++n < c->box->n ? "," : "");
                flint_free(lo);
                flint_free(hi);
            }
        fprintf(fp, "  },\n");
    }
    fprintf(fp, "  \"statements\": [\n");
    for (k = 0; k < ORB_CERT_NSTMT; k++)
    {
        const orb_cert_stmt_struct * st = c->st + k;
        fprintf(fp, "    {\n      \"id\": %ld,\n      \"title\": ",
                (long) k + 1);
        cli_json_str(fp, c->title[k]);
        fprintf(fp, ",\n      \"status\": \"%s\",\n      \"reason\": ",
                orb_cert_status_names[st->status]);
        cli_json_str(fp, st->reason);
        fprintf(fp, ",\n      \"balls\": [%s", st->nballs ? "\n" : "");
        for (i = 0; i < st->nballs; i++)
        {
            const orb_cert_ball_struct * e = st->balls + i;
            char * mid, * rad, * dump = arb_dump_str(e->ball);
            orb_cert_ball_strs(&mid, &rad, e->ball, ndig(c->in.digits));
            fprintf(fp, "        {\"name\": ");
            cli_json_str(fp, e->name);
            fprintf(fp, ", \"exact\": ");
            cli_json_str(fp, e->exact);
            fprintf(fp, ", \"mid\": \"%s\", \"rad\": \"%s\", \"arb\":"
                    " \"%s\"}%s\n", mid, rad, dump,
                    i + 1 < st->nballs ? "," : "");
            free(mid);
            free(rad);
            flint_free(dump);
        }
        fprintf(fp, "%s]\n    }%s\n", st->nballs ? "      " : "",
                k + 1 < ORB_CERT_NSTMT ? "," : "");
    }
    fprintf(fp, "  ]\n}\n");
}

int orb_cert_write(const orb_cert_t c, const char * path)
{
    orb_outfile_t f;
    if (orb_outfile_open(f, path, "certify"))
        return 1;
    orb_cert_fprint_json(f->fp, c);
    return orb_outfile_commit(f, 1, "certify");
}

void orb_cert_fprint_text(FILE * fp, const orb_cert_t c)
{
    slong k, i;
    fprintf(fp, "certificate of branch %s%s at %ld digits (%ld bits), system"
            " %s, %.1f ms\n", c->in.branch, c->in.circulating ? " of the"
            " circulating system" : "", (long) c->in.digits,
            (long) c->prec, c->hash, c->ms);
    if (c->box != NULL)
    {
        fprintf(fp, "  for every point of the box");
        for (i = 0, k = 0; i < c->nvars; i++)
            if (c->box->var[i])
            {
                char * lo = fmpq_get_str(NULL, 10, c->box->lo + i);
                char * hi = fmpq_get_str(NULL, 10, c->box->hi + i);
                fprintf(fp, "%s %s in [%s, %s]", k++ ? "," : "",
                        c->names[i], lo, hi);
                flint_free(lo);
                flint_free(hi);
            }
        fprintf(fp, " (the other free values as given)\n");
    }
    for (k = 0; k < ORB_CERT_NSTMT; k++)
    {
        const orb_cert_stmt_struct * st = c->st + k;
        fprintf(fp, "  %ld. %s: %s\n     %s\n", (long) k + 1,
                c->title[k], orb_cert_status_names[st->status],
                st->reason);
        if (k == 4)
            for (i = 0; i < st->nballs; i++)
            {
                /* printed to the digits certified (and a few more), so
                   the printed radius reflects the ball, not the
                   printing */
                char * s = arb_get_str(st->balls[i].ball,
                                       FLINT_MIN(c->in.digits + 5, 60), 0);
                fprintf(fp, "     %s = %s\n", st->balls[i].name, s);
                flint_free(s);
            }
    }
}
