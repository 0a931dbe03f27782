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

/* Re-checks the certificate in the file path, printing the verdict to
   out and problems to stderr.  A return value of 0 guarantees that the
   file parsed, every stated exact value and status was reproduced and
   every stated ball contains the one recomputed at twice the precision;
   1 names the first failure (with its JSON line), 2 bad input. */
int vfy_recheck_file(const char * path, FILE * out);

#ifdef __cplusplus
}
#endif

#endif
