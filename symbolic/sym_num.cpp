/*
    sym_num.cpp: exact conversions between GiNaC (CLN) numbers and FLINT
    integers and rationals, and rational to nearest double.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <climits>
#include <sstream>

#include <cln/integer.h>
#include <cln/integer_io.h>
#include <cln/rational.h>

#include "sym_internal.h"

using GiNaC::numeric;

namespace symint
{

numeric numeric_from_fmpz(const fmpz_t x)
{
    if (fmpz_fits_si(x))
        return numeric(fmpz_get_si(x));
    char * s = fmpz_get_str(NULL, 10, x);
    if (s == NULL)
        throw std::bad_alloc();
    try
    {
        cln::cl_I v(s);
        flint_free(s);
        return numeric(cln::cl_N(v));
    }
    catch (...)
    {
        flint_free(s);
        throw;
    }
}

numeric numeric_from_fmpq(const fmpq_t x)
{
    numeric num = numeric_from_fmpz(fmpq_numref(x));
    if (fmpz_is_one(fmpq_denref(x)))
        return num;
    return num / numeric_from_fmpz(fmpq_denref(x));
}

void fmpz_from_numeric(fmpz_t res, const numeric & x)
{
    if (!x.is_integer())
        fail(SYM_ERR_DOMAIN, "number is not an integer");
    static const numeric lo(LONG_MIN), hi(LONG_MAX);
    if (x >= lo && x <= hi)
    {
        fmpz_set_si(res, x.to_long());
        return;
    }
    const cln::cl_I v = The(cln::cl_I)(x.to_cl_N());
    std::ostringstream os;
    cln::print_integer(os, 10, v);
    if (fmpz_set_str(res, os.str().c_str(), 10) != 0)
        fail(SYM_ERR_OTHER, "cannot convert integer " + os.str());
}

void fmpq_from_numeric(fmpq_t res, const numeric & x)
{
    if (!x.is_rational())
        fail(SYM_ERR_DOMAIN, "number is not rational");
    fmpz_t n, d;
    fmpz_init(n);
    fmpz_init(d);
    try
    {
        fmpz_from_numeric(n, x.numer());
        fmpz_from_numeric(d, x.denom());
    }
    catch (...)
    {
        fmpz_clear(n);
        fmpz_clear(d);
        throw;
    }
    /* numer/denom of a GiNaC rational are coprime with denom > 0 */
    fmpz_swap(fmpq_numref(res), n);
    fmpz_swap(fmpq_denref(res), d);
    fmpz_clear(n);
    fmpz_clear(d);
}

double double_from_fmpq(const fmpq_t x)
{
    mpq_t q;
    mpfr_t f;
    mpq_init(q);
    mpfr_init2(f, 53);
    fmpq_get_mpq(q, x);
    mpfr_set_q(f, q, MPFR_RNDN);
    double d = mpfr_get_d(f, MPFR_RNDN);
    mpfr_clear(f);
    mpq_clear(q);
    return d;
}

} /* namespace symint */
