/*
    recheck_input.c: a certificate file read and its inputs taken out,
    shared by orbital recheck and orbital emit (recheck.h).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include "recheck.h"

/* The whole file, malloc'ed and NUL-terminated, or NULL. */
static char * read_all(const char * path)
{
    FILE * fp = fopen(path, "rb");
    char * s;
    long n;
    if (fp == NULL)
        return NULL;
    if (fseek(fp, 0, SEEK_END) != 0 || (n = ftell(fp)) < 0
        || fseek(fp, 0, SEEK_SET) != 0)
    {
        fclose(fp);
        return NULL;
    }
    s = malloc(n + 1);
    if (fread(s, 1, n, fp) != (size_t) n)
        n = 0;
    s[n] = '\0';
    fclose(fp);
    return s;
}

int vfy_cert_parse_file(vfy_json_struct * j, const char * path,
                        const char * job)
{
    char msg[300], * text = read_all(path);
    if (text == NULL)
    {
        fprintf(stderr, "orbital: %s: cannot read %s\n", job, path);
        return 2;
    }
    if (vfy_json_parse(j, text, msg, sizeof(msg)))
    {
        fprintf(stderr, "orbital: %s: %s: %s\n", job, path, msg);
        free(text);
        return 2;
    }
    free(text);
    return 0;
}

/* Reads one hexadecimal integer of an arb dump at *p (advanced past it):
   *zero whether it is 0, *small its value while small (|v| < 16000);
   returns 0 if there is none. */
static int hex_token(const char ** p, int * zero, long * small)
{
    const char * q = *p;
    int neg = 0, nd = 0, z = 1;
    long v = 0;
    if (*q == '-')
        neg = 1, q++;
    while ((*q >= '0' && *q <= '9') || (*q >= 'a' && *q <= 'f')
           || (*q >= 'A' && *q <= 'F'))
    {
        int d = *q <= '9' ? *q - '0' : (*q | 0x20) - 'a' + 10;
        if (d != 0)
            z = 0;
        if (v < 1000)
            v = 16 * v + d;
        nd++, q++;
    }
    if (nd == 0)
        return 0;
    *zero = z;
    *small = neg ? -v : v;
    *p = q;
    return 1;
}

/* An arb_dump_str is mantissa and exponent of the midpoint, then of the
   radius; a zero mantissa comes only with the exponents of arb's special
   values (0 to -3 for the midpoint, 0 and -1 for the radius). */
int vfy_arb_dump_ok(const char * s)
{
    int k, zero[4];
    long v[4];
    for (k = 0; k < 4; k++)
    {
        if (k > 0 && *s++ != ' ')
            return 0;
        if (!hex_token(&s, zero + k, v + k))
            return 0;
    }
    if (*s != '\0')
        return 0;
    if (zero[0] && !(v[1] <= 0 && v[1] >= -3))
        return 0;
    if (zero[2] && !(v[3] == 0 || v[3] == -1))
        return 0;
    return 1;
}

int vfy_cert_problem(const char * job, const char * path, long line,
                     const char * what)
{
    fprintf(stderr, "orbital: %s: %s:%ld: %s\n", job, path, line, what);
    return 1;
}

/* The string member key of j, NULL if absent or null; *bad set (and a
   message printed) if present with another type. */
static const char * str_of(const vfy_json_struct * j, const char * key,
                           const char * path, const char * job, int * bad)
{
    const vfy_json_struct * v = vfy_json_get(j, key);
    if (v == NULL || v->type == VFY_JSON_NULL)
        return NULL;
    if (v->type != VFY_JSON_STRING)
    {
        fprintf(stderr, "orbital: %s: %s:%ld: \"%s\" must be a string\n",
                job, path, v->line, key);
        *bad = 1;
        return NULL;
    }
    return v->str;
}

/* *v = the decimal integer s, lo <= *v <= hi; returns 0, else 1. */
static int read_long(slong * v, const char * s, long lo, long hi)
{
    char * end;
    long x;
    errno = 0;
    x = strtol(s, &end, 10);
    if (errno != 0 || end == s || *end != '\0' || x < lo || x > hi)
        return 1;
    *v = x;
    return 0;
}

int vfy_cert_inputs(orb_cert_input_struct * in, const vfy_json_struct * j,
                    const char * path, const char * job)
{
    const vfy_json_struct * o = vfy_json_get(j, "inputs"), * v;
    const char * s;
    int bad = 0;
    v = vfy_json_get(j, "schema");
    if (j->type != VFY_JSON_OBJECT || v == NULL || v->type != VFY_JSON_STRING
        || strcmp(v->str, "orbital-certificate") != 0)
        return vfy_cert_problem(job, path, j->line, "not an orbital"
                                " certificate (schema)") + 1;
    v = vfy_json_get(j, "version");
    if (v == NULL || v->type != VFY_JSON_NUMBER || strcmp(v->str, "1"))
        return vfy_cert_problem(job, path, v ? v->line : j->line,
                                "unsupported version (this reader knows"
                                " schema version 1)") + 1;
    if (o == NULL || o->type != VFY_JSON_OBJECT)
        return vfy_cert_problem(job, path, j->line, "no inputs object") + 1;
    in->branch = str_of(o, "branch", path, job, &bad);
    in->fix = str_of(o, "fix", path, job, &bad);
    in->ansatz = str_of(o, "ansatz", path, job, &bad);
    in->model = str_of(o, "model", path, job, &bad);
    in->set = str_of(o, "set", path, job, &bad);
    in->force = str_of(o, "force", path, job, &bad);
    in->perturb = str_of(o, "perturb", path, job, &bad);
    s = str_of(o, "digits", path, job, &bad);
    in->digits = 0;
    if (s != NULL && !bad && read_long(&in->digits, s, 1, 100000))
        return vfy_cert_problem(job, path, vfy_json_get(o, "digits")->line,
                                "inputs: digits must be an integer from 1"
                                " to 100000 (as certify --digits)") + 1;
    s = str_of(o, "prec", path, job, &bad);
    in->prec = 0;
    if (s != NULL && !bad && read_long(&in->prec, s, 2, 10000000))
        return vfy_cert_problem(job, path, vfy_json_get(o, "prec")->line,
                                "inputs: prec must be an integer from 2 to"
                                " 10000000 (as certify --prec)") + 1;
    s = str_of(o, "case", path, job, &bad);
    in->circulating = s != NULL && strcmp(s, "circulating") == 0;
    if (s != NULL && !in->circulating)
        return vfy_cert_problem(job, path, o->line, "inputs: case must be"
                                " \"circulating\" or absent (the generic"
                                " system)") + 1;
    if (bad)
        return 2;
    if (in->branch == NULL || in->set == NULL || in->ansatz == NULL
        || in->digits <= 0 || in->prec < 0)
        return vfy_cert_problem(job, path, o->line, "inputs need branch,"
                                " set, ansatz and digits") + 1;
    return 0;
}
