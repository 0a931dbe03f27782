/*
    compare.h: the paper's printed conditions (12)-(19) against the derived
    branches of gamma3 = c.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef COMPARE_H
#define COMPARE_H

#include <stdio.h>
#include "orbital.h"
#include "paper.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Writes the comparison report (Markdown) of the printed conditions in
   paper_file with the derivation to out, using npoints random rational
   points of the printed free parameters (seed).  Returns 0, or 1 with err
   set. */
int orb_compare_paper(FILE * out, const char * paper_file, long npoints,
                      ulong seed, orb_err_t err);

#ifdef __cplusplus
}
#endif

#endif
