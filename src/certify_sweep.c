/*
    certify_sweep.c: certificates for many points of one branch, as JSON
    lines (one certificate per line), for sweeps spread over machines with
    --shard (GNU parallel, Slurm job arrays).
*/
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "outfile.h"
#include "certify.h"
#include "branch_find.h"

/* A list of point specifications "NAME=VALUE,...". */
typedef struct
{
    char ** s;
    slong n, alloc;
}
speclist;

static void push(speclist * L, const char * s)
{
    size_t k = strlen(s) + 1;
    if (L->n == L->alloc)
    {
        L->alloc = L->alloc ? 2 * L->alloc : 64;
        L->s = realloc(L->s, sizeof(char *) * L->alloc);
    }
    L->s[L->n] = malloc(k);
    memcpy(L->s[L->n++], s, k);
}

static void clear(speclist * L)
{
    slong i;
    for (i = 0; i < L->n; i++)
        free(L->s[i]);
    free(L->s);
}

/* Reads the points file (one NAME=VALUE,... list per line; '#' comments,
   blank lines skipped).  Returns 0, or 1 after printing file:line. */
static int read_points(speclist * L, const char * path)
{
    FILE * fp = fopen(path, "r");
    char buf[65536];
    long line = 0;
    if (fp == NULL)
    {
        fprintf(stderr, "orbital: %s: cannot open\n", path);
        return 1;
    }
    while (fgets(buf, sizeof(buf), fp) != NULL)
    {
        char * h = strchr(buf, '#'), * p = buf, * e;
        line++;
        if (h != NULL)
            *h = '\0';
        while (*p == ' ' || *p == '\t')
            p++;
        e = p + strlen(p);
        while (e > p && (e[-1] == '\n' || e[-1] == ' ' || e[-1] == '\r'
                         || e[-1] == '\t'))
            *--e = '\0';
        if (*p == '\0')
            continue;
        if (strchr(p, '=') == NULL)
        {
            fprintf(stderr, "orbital: %s:%ld: expected NAME=VALUE,...\n",
                    path, line);
            fclose(fp);
            return 1;
        }
        push(L, p);
    }
    fclose(fp);
    return 0;
}

/* Expands "NAME=lo:hi:n,..." into the grid points (first name slowest).
   Returns 0, or 1 after printing the problem. */
static int read_grid(speclist * L, const char * grid)
{
    char names[16][32];
    fmpq lo[16], hi[16];
    slong cnt[16], idx[16], k = 0, j, total = 1;
    const char * p = grid;
    int bad = 0;
    char * buf = NULL;
    size_t blen = 0;

    while (*p && k < 16 && !bad)
    {
        const char * end = strchr(p, ','), * eq = strchr(p, '=');
        char part[256], * c1, * c2;
        size_t len = end ? (size_t) (end - p) : strlen(p), col;
        const char * why;
        long n;
        if (eq == NULL || eq > p + len || len >= sizeof(part)
            || (size_t) (eq - p) >= sizeof(names[0]))
        {
            fprintf(stderr, "orbital: --grid, column %ld: expected"
                    " NAME=lo:hi:n\n", (long) (p - grid) + 1);
            return 1;
        }
        memcpy(names[k], p, eq - p);
        names[k][eq - p] = '\0';
        memcpy(part, eq + 1, len - (eq + 1 - p));
        part[len - (eq + 1 - p)] = '\0';
        c1 = strchr(part, ':');
        c2 = c1 ? strchr(c1 + 1, ':') : NULL;
        fmpq_init(lo + k);
        fmpq_init(hi + k);
        if (c2 == NULL)
            bad = 1;
        else
        {
            *c1 = *c2 = '\0';
            n = strtol(c2 + 1, NULL, 10);
            bad = orb_parse_rational(lo + k, part, &col, &why)
                  || orb_parse_rational(hi + k, c1 + 1, &col, &why)
                  || n < 1 || n > 1000000;
            cnt[k] = n;
        }
        if (bad)
        {
            fprintf(stderr, "orbital: --grid, column %ld: expected"
                    " NAME=lo:hi:n with numbers lo, hi and n >= 1\n",
                    (long) (p - grid) + 1);
            fmpq_clear(lo + k);
            fmpq_clear(hi + k);
            break;
        }
        total *= cnt[k];
        idx[k] = 0;
        k++;
        p = end ? end + 1 : p + len;
    }
    if (!bad && total > 100000000)
    {
        fprintf(stderr, "orbital: --grid: %ld points is too many\n",
                (long) total);
        bad = 1;
    }
    for (j = 0; j < total && !bad; j++)
    {
        slong q, r = j;
        size_t used = 0;
        for (q = k - 1; q >= 0; q--)
        {
            idx[q] = r % cnt[q];
            r /= cnt[q];
        }
        for (q = 0; q < k; q++)
        {
            fmpq_t v;
            char * s;
            size_t need;
            fmpq_init(v);
            /* v = lo + (hi - lo) idx / (cnt - 1) */
            fmpq_sub(v, hi + q, lo + q);
            if (cnt[q] > 1)
            {
                fmpz_t den;
                fmpz_init_set_si(den, cnt[q] - 1);
                fmpq_mul_si(v, v, idx[q]);
                fmpq_div_fmpz(v, v, den);
                fmpz_clear(den);
            }
            else
                fmpq_zero(v);
            fmpq_add(v, v, lo + q);
            s = fmpq_get_str(NULL, 10, v);
            need = used + strlen(names[q]) + strlen(s) + 4;
            if (need > blen)
            {
                blen = 2 * need;
                buf = realloc(buf, blen);
            }
            used += sprintf(buf + used, "%s%s=%s", q ? "," : "", names[q],
                            s);
            flint_free(s);
            fmpq_clear(v);
        }
        push(L, buf);
    }
    if (!bad)
        for (j = 0; j < k; j++)
        {
            fmpq_clear(lo + j);
            fmpq_clear(hi + j);
        }
    free(buf);
    return bad;
}

/* Writes the JSON of c as one line to fp. */
static void json_line(FILE * fp, const orb_cert_t c)
{
    char * mem = NULL, * q;
    size_t len = 0;
    FILE * ms = open_memstream(&mem, &len);
    orb_cert_fprint_json(ms, c);
    fclose(ms);
    for (q = mem; *q; q++)
        if (*q == '\n')
            *q = ' ';
    fprintf(fp, "%s\n", mem);
    free(mem);
}

int orb_certify_sweep(const orb_cert_input_struct * in, const char * points,
                      const char * grid, long shard_i, long shard_n,
                      const char * out)
{
    speclist L = { NULL, 0, 0 };
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b = NULL;
    FILE * fp = stdout;
    orb_outfile_t of;
    slong j, done = 0, mine = 0, notall = 0;
    int bad, tty = isatty(2);

    bad = points ? read_points(&L, points) : read_grid(&L, grid);
    if (bad)
    {
        clear(&L);
        return 2;
    }
    if ((bad = orb_branch_find_sys(m, d, res, &b, in->model, in->fix,
                                   in->ansatz, in->branch, in->circulating,
                                   "certify")) != 0)
    {
        clear(&L);
        return bad;
    }
    if (out != NULL)
    {
        fp = NULL;
        if (orb_outfile_open(of, out, "certify"))
            bad = 2;
        else
            fp = of->fp;
    }
    for (j = 0; j < L.n; j++)
        mine += (j % shard_n == shard_i - 1);
    for (j = 0; j < L.n && !bad; j++)
    {
        orb_cert_t c;
        fmpq * vals;
        int * given, k, all = 1;
        char * list;
        if (j % shard_n != shard_i - 1)
            continue;
        /* the point's values on top of the common --set values */
        list = malloc(strlen(L.s[j]) + (in->set ? strlen(in->set) : 0) + 2);
        sprintf(list, "%s%s%s", in->set ? in->set : "", in->set ? "," : "",
                L.s[j]);
        vals = _fmpq_vec_init(d->sys->nvars + 1);
        given = calloc(d->sys->nvars + 1, sizeof(int));
        orb_cert_init(c);
        c->in = *in;
        c->in.set = list;
        if (orb_cert_values(c, vals, given, list, d->sys, b, "certify")
            || orb_cert_point(c, b, d, vals, "certify"))
        {
            fprintf(stderr, "orbital: certify: point %ld: '%s' refused\n",
                    (long) j + 1, L.s[j]);
            bad = 2;
        }
        else
        {
            orb_certify(c, m, d, b);
            for (k = 0; k < ORB_CERT_NSTMT; k++)
                all &= c->st[k].status == ORB_CERT_PROVEN;
            notall += !all;
            json_line(fp, c);
        }
        orb_cert_clear(c);
        _fmpq_vec_clear(vals, d->sys->nvars + 1);
        free(given);
        free(list);
        done++;
        if (tty)
            fprintf(stderr, "\rcertify: %ld / %ld points", (long) done,
                    (long) mine);
    }
    if (tty)
        fprintf(stderr, "\n");
    if (out != NULL && fp != NULL)
    {
        if (orb_outfile_commit(of, !bad, "certify"))
            bad = bad ? bad : 1;
    }
    clear(&L);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    return bad ? bad : (notall ? 3 : 0);
}
