/*
    paper.h: the printed formulas of the paper, read from a text file
    (data/paper/conditions.txt; format: data/paper/README.md) into a list
    of entries.  Plain C string handling, no symbolic algebra: the
    expressions are kept as text.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef ORB_PAPER_H
#define ORB_PAPER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The kinds of entry. */
enum
{
    ORB_PAPER_RELATION = 0,     /* a claimed equality LHS = RHS */
    ORB_PAPER_DEFINITION,       /* NAME = RHS, an auxiliary quantity */
    ORB_PAPER_CONDITION,        /* a claimed inequality */
    ORB_PAPER_FREE,             /* the list of arbitrary constants */
    ORB_PAPER_UNREADABLE,       /* garbled text, no formula */
    ORB_PAPER_NKINDS
};

typedef struct
{
    char * id;          /* unique id, "14", "16.Kbar11", "aux.a0" */
    char * eq;          /* the equation number as printed, or "-" */
    int kind;           /* ORB_PAPER_* */
    char * printed;     /* the printed text, verbatim */
    char * expr;        /* the expression as written, or NULL */
    char * lhs;         /* relation, definition: left of '=', else NULL */
    char * rhs;         /* relation, definition: right of '=', else NULL */
    char ** names;      /* free: the free unknowns */
    size_t nnames;
    char ** local;      /* names local to the entry */
    size_t nlocal;
    char * reading;     /* the choices made in reading the text */
    long line;          /* line of the entry's first key in the file */
}
orb_paper_entry_struct;

typedef struct
{
    orb_paper_entry_struct * entry;
    size_t n;
    size_t alloc;
    char err[1024];     /* "file:line: problem" after a failed read */
}
orb_paper_struct;
typedef orb_paper_struct orb_paper_t[1];

/* Initialises p to an empty list of entries. */
void orb_paper_init(orb_paper_t p);
/* Frees the entries of p; p must be initialised again before reuse. */
void orb_paper_clear(orb_paper_t p);
/* Reads the file path into p, replacing its entries.  Returns 0, or 1 with
   the message "path:line: problem" in p->err and the entries unchanged. */
int orb_paper_read_file(orb_paper_t p, const char * path);
/* Returns the entry with the given id, or NULL. */
const orb_paper_entry_struct * orb_paper_find(const orb_paper_t p,
                                              const char * id);
/* Returns the name of an ORB_PAPER_* kind, or "?" for another value. */
const char * orb_paper_kind_name(int kind);
/* Returns the ORB_PAPER_* kind called name, or -1. */
int orb_paper_kind_from_name(const char * name);

#ifdef __cplusplus
}
#endif

#endif
