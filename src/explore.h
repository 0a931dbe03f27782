/*
    explore.h: a full run of one ansatz with a report (doc/explore.md):
    the coefficient system and its size, every branch (relations,
    conditions, classification, free unknowns), the known solutions of
    data/known/ it matches exactly, and a certified sample point of each
    genuine branch.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef EXPLORE_H
#define EXPLORE_H

#include "classify.h"
#include "known.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The options of a run; strings are not copied. */
typedef struct
{
    const char * ansatz, * model, * set;
    const char * known_dir;     /* data/known unless set */
    int circulating;            /* also the perfect-square case */
    int normalise;              /* A = B given: K23 = 0 (as solve) */
    slong samples;              /* classification samples (40) */
    ulong seed;                 /* classification and certificates (1) */
    slong digits;               /* of the certificates (30) */
    slong cert_tries;           /* points tried per branch (6) */
    int progress;               /* branches opened and closed on stderr */
    double time_limit;          /* of each solve, seconds; 0: none */
}
orb_explore_opts_struct;

/* A list of malloc'ed strings. */
typedef struct
{
    slong n;
    char ** s;
}
orb_xstrs_struct;

/* One branch as reported. */
typedef struct
{
    int circ;                   /* of the circulating system */
    char id[17];
    char limit_of[17];          /* see orb_branch_struct */
    slong dim;
    int exact;                  /* back-substitution into its system */
    int direct;                 /* the direct route from (1) on the whole
                                   branch: 1 vanishes, 0 fails, -1 not
                                   checked (one way for circulating) */
    int cls;                    /* ORB_CLASS_*, or -1 (not classified) */
    int open;                   /* not solved (a limit of the solver) */
    char reason[512];
    char * free_names;
    orb_xstrs_struct rel, tri, nz;      /* text */
    orb_xstrs_struct rel_tex, tri_tex;  /* LaTeX */
    orb_xstrs_struct match;     /* "NAME: kind" per known solution */
    int cert_tried;             /* points tried; 0: none (reason) */
    int cert_motion;            /* statement 4 proven at the last point */
    int cert_proven;            /* statements proven at the last point */
    char cert[1536];            /* what the certificate says, or why none */
}
orb_xbranch_struct;

/* The size of a coefficient system. */
typedef struct
{
    slong neqs, nvars, maxdeg, maxterms, terms;
    double ms;                  /* solve time */
    int status;                 /* ORB_SOLVE_* */
    const char * limit;         /* the solver's limit hit, or NULL */
    slong steps, nbranches;
}
orb_xsys_struct;

typedef struct
{
    char * ansatz, * model, * set;
    ulong seed;
    double derive_ms, total_ms;
    orb_xsys_struct sys, circ;
    int has_circ;
    slong nb;
    orb_xbranch_struct * b;
    orb_xstrs_struct known;     /* one line per known file: what was done */
    orb_xstrs_struct notes;     /* symmetry, limits */
}
orb_explore_struct;
typedef orb_explore_struct orb_explore_t[1];

void orb_explore_opts_init(orb_explore_opts_struct * o);
void orb_explore_init(orb_explore_t x);
void orb_explore_clear(orb_explore_t x);

/* Runs the ansatz of o on its model: derive, solve, exact checks,
   classification, comparison with every readable file of o->known_dir
   whose model and ansatz fit, certificates (gamma3 = c only).  Returns 0,
   2 for bad input (err set: file, line, column), 1 if the derivation or
   the known files failed (err set). */
int orb_explore_run(orb_explore_t x, const orb_explore_opts_struct * o,
                    orb_err_t err);

/* Writes the report of x as Markdown, or as a LaTeX fragment (a table of
   the branches and an align* of their relations). */
void orb_explore_fprint_md(FILE * fp, const orb_explore_t x);
void orb_explore_fprint_latex(FILE * fp, const orb_explore_t x);

/* Internal (explore_branch.c): sets x (uninitialised) from the branch b of
   S (circ: of the circulating system), and clears it. */
void _orb_xbranch_set(orb_xbranch_struct * x, const orb_branch_t b,
                      const orb_polysys_t S, int circ);
void _orb_xbranch_clear(orb_xbranch_struct * x);
/* Internal (explore_known.c): compares every known file with the run. */
int _orb_explore_known(orb_explore_t x, const orb_explore_opts_struct * o,
                       const orb_model_t m, const orb_ansatz_t a,
                       const orb_derived_t d, const orb_solve_result_t sys,
                       const orb_solve_result_t circ, orb_err_t err);

/* The explore job (cmd_explore.c); returns the exit code. */
int orb_cmd_explore(int argc, char ** argv);

/* Appends a copy of s to v. */
void orb_xstrs_push(orb_xstrs_struct * v, const char * s);

#ifdef __cplusplus
}
#endif

#endif
