/*
    orbital_libs.h: the one place that knows where the number libraries'
    headers live.  FLINT 2.9 keeps its headers under flint/, Arb 2.23 at the
    top level (FLINT 3 moved Arb under flint/): a later move is a change here.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef ORBITAL_LIBS_H
#define ORBITAL_LIBS_H

#include <gmp.h>
#include <mpfr.h>
#include <flint/flint.h>
#include <flint/fmpz.h>
#include <flint/fmpq.h>
#include <flint/fmpz_mpoly.h>
#include <flint/fmpq_mpoly.h>
#include <flint/fmpz_mpoly_factor.h>
#include <flint/fmpq_mpoly_factor.h>
#include <flint/nmod_mpoly.h>
#include <arb.h>
#include <acb.h>

#endif
