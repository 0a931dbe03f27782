/*
    verify_impl.h: private to verify/.  The system's data converted once to
    double or to MPFR, and the bookkeeping of grad V shared by the two
    Taylor integrators.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef VERIFY_IMPL_H
#define VERIFY_IMPL_H

#include "verify.h"

/* The data of a vfy_system_t rounded to double. */
typedef struct
{
    double I[3];
    double k[3];
    double L[3][3];
    slong nterms;
    double * c;
    ulong (* e)[3];
}
_vfy_sysd_struct;

void _vfy_sysd_init(_vfy_sysd_struct * S, const vfy_system_t sys);
void _vfy_sysd_clear(_vfy_sysd_struct * S);
void _vfy_rhs_sysd(double dy[6], const _vfy_sysd_struct * S,
                   const double y[6]);
void _vfy_integrals_sysd(double out[3], const _vfy_sysd_struct * S,
                         const double y[6]);

/* The data of a vfy_system_t rounded to MPFR at a given precision. */
typedef struct
{
    mpfr_t I[3];
    mpfr_t k[3];
    mpfr_t L[3][3];
    slong nterms;
    mpfr_t * c;
    ulong (* e)[3];
}
_vfy_sysm_struct;

void _vfy_sysm_init(_vfy_sysm_struct * S, const vfy_system_t sys,
                    mpfr_prec_t prec);
void _vfy_sysm_clear(_vfy_sysm_struct * S);
void _vfy_integrals_sysm(mpfr_t * out, const _vfy_sysm_struct * S,
                         const mpfr_t * y, mpfr_prec_t prec);

/* grad V as a list of entries: component comp of grad V gets
   mult * Vcoef[term] * (monomial number mono).  The distinct monomials
   are mexp[0 .. nmono-1]; emax[i] is the largest exponent of gamma_i in
   them. */
typedef struct
{
    slong nmono;
    ulong (* mexp)[3];
    slong nent;
    slong * term;
    int * comp;
    slong * mono;
    ulong * mult;
    ulong emax[3];
}
_vfy_plan_struct;

void _vfy_plan_init(_vfy_plan_struct * P, const vfy_system_t sys);
void _vfy_plan_clear(_vfy_plan_struct * P);

/* Order of the Taylor method for a local tolerance tol (Jorba-Zou). */
slong _vfy_taylor_order(double log_tol);

/* Step size from the logs of the norms of the last two coefficients
   (orders p-1 and p): the largest h, times a safety factor, with
   |x_j| h^j <= tol * scale * h for both; -1 for "no limit". */
double _vfy_step_size(double log_nrm_pm1, double log_nrm_p, slong p,
                      double log_tol_scale);

#endif
