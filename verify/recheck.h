/*
    recheck.h: the second path over certificates of orbital certify
    (doc/certificate.md): a small JSON reader for schema version 1, and
    the re-check of every statement from the certificate's inputs.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef RECHECK_H
#define RECHECK_H

#include <stdio.h>
#include "orbital_libs.h"
#include "certify.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VFY_JSON_NULL   0
#define VFY_JSON_BOOL   1
#define VFY_JSON_NUMBER 2
#define VFY_JSON_STRING 3
#define VFY_JSON_ARRAY  4
#define VFY_JSON_OBJECT 5

typedef struct vfy_json_struct
{
    int type;
    long line;                      /* 1-based line where it starts */
    char * str;                     /* string value or number text */
    int boolean;
    slong n;                        /* elements or members */
    char ** keys;                   /* member names (objects) */
    struct vfy_json_struct * kids;
}
vfy_json_struct;

/* Parses text (JSON, UTF-8 passed through) into j.  A return value of 0
   guarantees j holds the whole document (free with vfy_json_clear);
   otherwise j is empty and msg holds "line L: reason". */
int vfy_json_parse(vfy_json_struct * j, const char * text, char * msg,
                   size_t msglen);
void vfy_json_clear(vfy_json_struct * j);
/* Returns the member key of the object j, or NULL. */
const vfy_json_struct * vfy_json_get(const vfy_json_struct * j,
                                     const char * key);

/* Reads and parses the file path into j (free with vfy_json_clear).
   Returns 0, or 2 after printing "orbital: JOB: ..." (unreadable file, or
   the parse error with its line). */
int vfy_cert_parse_file(vfy_json_struct * j, const char * path,
                        const char * job);
/* Sets in (strings pointing into j) from the inputs of the certificate j
   after checking its schema and version; requires branch, set, ansatz and
   digits > 0.  Returns 0, or 2 after printing the problem with its line. */
int vfy_cert_inputs(orb_cert_input_struct * in, const vfy_json_struct * j,
                    const char * path, const char * job);
/* Returns 1 if s is an arb_dump_str that arb_load_str reads without
   aborting (four hexadecimal integers; a zero mantissa only with arb's
   special exponents), else 0. */
int vfy_arb_dump_ok(const char * s);
/* Prints "orbital: JOB: PATH:LINE: WHAT" to stderr; returns 1. */
int vfy_cert_problem(const char * job, const char * path, long line,
                     const char * what);

/* Re-checks the certificate in the file path, printing the verdict to
   out and problems to stderr.  A return value of 0 guarantees that the
   file parsed, every stated exact value and status was reproduced and
   every stated ball contains the one recomputed at twice the precision;
   1 names the first failure (with its JSON line), 2 bad input. */
int vfy_recheck_file(const char * path, FILE * out);

/* Sets T to the period of gamma1(t) on a curve from gamma1dot^2 =
   num/den (exact) between the real roots a < q < b of num, by the
   complete elliptic integral 4 K(m)/sqrt(S), K by the AGM
   (verify/recheck_curve_period.c), and *deg to the degree of num after
   cancelling gcd(num, den).  Returns 1 with T containing the period; 0
   if the case is not one of these (den not constant after cancelling,
   degree outside 2..4, or a repeated root); -1 if it is but q was not
   shown between two real roots with num(q)/den > 0 at prec. */
int vfy_curve_period_elliptic(arb_t T, slong * deg, const fmpq_poly_t num,
                              const fmpq_poly_t den, const fmpq_t q,
                              slong prec);
/* Re-checks the proven statement 5 of a curve certificate (e its JSON
   object, c and d recomputed by recheck): returns 0 after writing to
   said what was checked (empty for a circle or an unproven statement 5),
   or 1 after printing that the stated "T" does not contain the
   independent elliptic period. */
int vfy_recheck_curve_period(char * said, size_t len,
                             const vfy_json_struct * e, const orb_cert_t c,
                             const orb_derived_t d, const char * path);

#ifdef __cplusplus
}
#endif

#endif
