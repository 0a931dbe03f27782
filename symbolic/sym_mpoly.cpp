/*
    sym_mpoly.cpp: conversion between expressions and FLINT multivariate
    polynomials over Q (fmpq_mpoly), both ways, exact for any size of
    coefficient.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <algorithm>
#include <map>
#include <sstream>

#include "sym_internal.h"

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;
using symint::to_text;

namespace
{

/* An fmpq_mpoly freed on scope exit. */
struct mpoly_tmp
{
    fmpq_mpoly_t p;
    const fmpq_mpoly_ctx_struct * ctx;
    explicit mpoly_tmp(const fmpq_mpoly_ctx_t c) : ctx(c)
    {
        fmpq_mpoly_init(p, ctx);
    }
    ~mpoly_tmp()
    {
        fmpq_mpoly_clear(p, ctx);
    }
};

struct fmpq_tmp
{
    fmpq_t q;
    fmpq_tmp()
    {
        fmpq_init(q);
    }
    ~fmpq_tmp()
    {
        fmpq_clear(q);
    }
};

typedef std::map<ex, std::size_t, GiNaC::ex_is_less> var_index;

void check_nvars(size_t nvars, const fmpq_mpoly_ctx_t ctx)
{
    if (static_cast<slong>(nvars) != fmpq_mpoly_ctx_nvars(ctx))
        symint::fail(SYM_ERR_DOMAIN, "nvars is "
                     + std::to_string(nvars) + " but the context has "
                     + std::to_string(fmpq_mpoly_ctx_nvars(ctx))
                     + " variables");
}

/* Adds the exponents of the factor f (a variable or a power of one) to
   exps. */
void add_factor(std::vector<ulong> & exps, const ex & f,
                const var_index & vars)
{
    ex b = f;
    ulong k = 1;
    if (is_a<GiNaC::power>(f))
    {
        b = f.op(0);
        const ex & p = f.op(1);
        if (!is_a<numeric>(p) || !ex_to<numeric>(p).is_pos_integer()
            || ex_to<numeric>(p) > numeric(WORD_MAX))
            symint::fail(SYM_ERR_NOTPOLY, "not a polynomial: the term "
                         "contains " + to_text(f));
        k = static_cast<ulong>(ex_to<numeric>(p).to_long());
    }
    if (!is_a<GiNaC::symbol>(b))
        symint::fail(SYM_ERR_NOTPOLY, "not a polynomial: the term "
                     "contains " + to_text(f));
    var_index::const_iterator it = vars.find(b);
    if (it == vars.end())
        symint::fail(SYM_ERR_NOTPOLY, "not a polynomial in the variables: "
                     "symbol " + to_text(b) + " is not among them");
    exps[it->second] += k;
}

/* Appends the term t of an expanded expression to p. */
void push_term(fmpq_mpoly_t p, const ex & t, const var_index & vars,
               std::vector<ulong> & exps, fmpq_t c,
               const fmpq_mpoly_ctx_t ctx)
{
    std::fill(exps.begin(), exps.end(), 0);
    fmpq_one(c);
    std::size_t nf = is_a<GiNaC::mul>(t) ? t.nops() : 1;
    for (std::size_t j = 0; j < nf; j++)
    {
        const ex & f = is_a<GiNaC::mul>(t) ? t.op(j) : t;
        if (is_a<numeric>(f))
        {
            if (!ex_to<numeric>(f).is_rational())
                symint::fail(SYM_ERR_NOTPOLY, "not a polynomial over Q: "
                             "coefficient " + to_text(f));
            symint::fmpq_from_numeric(c, ex_to<numeric>(f));
        }
        else
            add_factor(exps, f, vars);
    }
    if (!fmpq_is_zero(c))
        fmpq_mpoly_push_term_fmpq_ui(p, c, exps.data(), ctx);
}

}

using namespace symint;

extern "C"
{

int sym_get_fmpq_mpoly(fmpq_mpoly_t res, const sym_expr e,
                       const sym_expr * vars, size_t nvars,
                       const fmpq_mpoly_ctx_t ctx)
{
    return guard([&]
    {
        need(res, "res");
        need(ctx, "ctx");
        check_nvars(nvars, ctx);
        if (nvars > 0)
            need(vars, "vars");
        var_index idx;
        for (size_t i = 0; i < nvars; i++)
            if (!idx.emplace(get_symbol(vars[i], "vars[i]"), i).second)
                fail(SYM_ERR_DOMAIN, "variable " + to_text(get(vars[i]))
                     + " given twice");
        ex x = get(e).expand();
        mpoly_tmp acc(ctx);
        fmpq_tmp c;
        std::vector<ulong> exps(nvars + 1);
        if (is_a<GiNaC::add>(x))
        {
            for (std::size_t i = 0; i < x.nops(); i++)
                push_term(acc.p, x.op(i), idx, exps, c.q, ctx);
        }
        else
            push_term(acc.p, x, idx, exps, c.q, ctx);
        fmpq_mpoly_sort_terms(acc.p, ctx);
        fmpq_mpoly_combine_like_terms(acc.p, ctx);
        fmpq_mpoly_swap(res, acc.p, ctx);
        return SYM_OK;
    });
}

int sym_set_fmpq_mpoly(sym_expr * res, const fmpq_mpoly_t p,
                       const sym_expr * vars, size_t nvars,
                       const fmpq_mpoly_ctx_t ctx)
{
    return guard([&]
    {
        need(res, "res");
        need(p, "p");
        need(ctx, "ctx");
        check_nvars(nvars, ctx);
        if (nvars > 0)
            need(vars, "vars");
        std::vector<ex> v;
        for (size_t i = 0; i < nvars; i++)
            v.push_back(get(vars[i]));
        slong len = fmpq_mpoly_length(p, ctx);
        GiNaC::exvector terms;
        terms.reserve(len);
        fmpq_tmp c;
        std::vector<ulong> exps(nvars + 1);
        for (slong i = 0; i < len; i++)
        {
            if (!fmpq_mpoly_term_exp_fits_ui(p, i, ctx))
                fail(SYM_ERR_DOMAIN, "exponent too large");
            fmpq_mpoly_get_term_coeff_fmpq(c.q, p, i, ctx);
            fmpq_mpoly_get_term_exp_ui(exps.data(), p, i, ctx);
            GiNaC::exvector f;
            f.push_back(numeric_from_fmpq(c.q));
            for (size_t j = 0; j < nvars; j++)
                if (exps[j] != 0)
                    f.push_back(GiNaC::pow(v[j], numeric(exps[j])));
            terms.push_back(GiNaC::dynallocate<GiNaC::mul>(f));
        }
        *res = wrap(GiNaC::dynallocate<GiNaC::add>(terms));
        return SYM_OK;
    });
}

} /* extern "C" */
