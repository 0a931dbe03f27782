/*
    outfile.h: an output file written whole or not at all: to a temporary
    file beside it, renamed over it only when everything was written.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef OUTFILE_H
#define OUTFILE_H

#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct
{
    FILE * fp;          /* the temporary file, open for writing */
    char * path;        /* the path the user gave */
    char * tmp;         /* PATH.tmp.PID */
}
orb_outfile_struct;
typedef orb_outfile_struct orb_outfile_t[1];

/* Returns 0 if path can take an output file: not empty, not an existing
   file other than a regular one, in a directory that exists and may be
   written; else 1 after printing "orbital: JOB: PATH: WHY".  A command
   calls it before its work, so that a bad -o costs no time; the check is
   repeated when the file is opened. */
int orb_outfile_check(const char * path, const char * job);

/* Opens the temporary file for path; returns 0, or 1 after printing
   "orbital: JOB: PATH: WHY" (nothing is created then).  Refuses a path
   that exists and is not a regular file (a directory, a device such as
   /dev/full or /dev/stdout): the rename would replace it. */
int orb_outfile_open(orb_outfile_t f, const char * path, const char * job);

/* Closes the temporary file and, if ok is nonzero and every write
   succeeded, renames it to the path; otherwise removes it, so that the
   path is untouched.  Returns 0 when the path now holds the whole output,
   else 1 (after a message naming the path and the reason when the
   failure was the writing itself, not !ok). */
int orb_outfile_commit(orb_outfile_t f, int ok, const char * job);

#ifdef __cplusplus
}
#endif

#endif
