/*
    sym_frac.cpp: a rational expression as a reduced fraction of FLINT
    polynomials over Q (sym_get_fmpq_mpoly_frac), computed by walking the
    expression with fraction arithmetic instead of GiNaC's normal form.

    Every intermediate fraction is kept in lowest terms with a monic
    denominator: a sum is put over the lcm of the denominators and
    cancelled by one gcd, a product is cross-cancelled (Henrici), and a
    power of a reduced fraction is reduced.  A fraction in lowest terms
    with a monic denominator is unique, so the result depends only on the
    rational function, not on how the expression was written.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <map>
#include <memory>
#include <unordered_map>

#include "sym_internal.h"

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;
using symint::fail;
using symint::to_text;

namespace
{

/* A fraction n/d in lowest terms, d monic; freed on scope exit. */
struct frac
{
    fmpq_mpoly_t n, d;
    const fmpq_mpoly_ctx_struct * ctx;
    explicit frac(const fmpq_mpoly_ctx_struct * c) : ctx(c)
    {
        fmpq_mpoly_init(n, ctx);
        fmpq_mpoly_init(d, ctx);
        fmpq_mpoly_one(d, ctx);
    }
    ~frac()
    {
        fmpq_mpoly_clear(n, ctx);
        fmpq_mpoly_clear(d, ctx);
    }
    frac(const frac &) = delete;
    frac & operator=(const frac &) = delete;
};

/* An fmpq_mpoly freed on scope exit. */
struct poly
{
    fmpq_mpoly_t p;
    const fmpq_mpoly_ctx_struct * ctx;
    explicit poly(const fmpq_mpoly_ctx_struct * c) : ctx(c)
    {
        fmpq_mpoly_init(p, ctx);
    }
    ~poly()
    {
        fmpq_mpoly_clear(p, ctx);
    }
    poly(const poly &) = delete;
    poly & operator=(const poly &) = delete;
};

typedef std::map<ex, slong, GiNaC::ex_is_less> var_index;
typedef std::unordered_map<const GiNaC::basic *, std::unique_ptr<frac>>
    memo_map;

/* The state of one conversion. */
struct walker
{
    const fmpq_mpoly_ctx_struct * ctx;
    var_index vars;
    memo_map memo;
    std::vector<ex> keep;       /* the memoised nodes stay alive */
    std::vector<ulong> exps;
    fmpq_t c;

    walker(const fmpq_mpoly_ctx_struct * ctx_, std::size_t nvars)
        : ctx(ctx_), exps(nvars + 1)
    {
        fmpq_init(c);
    }
    ~walker()
    {
        fmpq_clear(c);
    }

    const frac & get(const ex & e);
    bool monomial(const ex & t);
    void add(frac & r, const ex & e);
    void mul(frac & r, const ex & e);
    void pow(frac & r, const ex & e);
};

/* a = a / b, exactly (b divides a). */
void exact_div(fmpq_mpoly_t a, const fmpq_mpoly_t b,
               const fmpq_mpoly_ctx_struct * ctx)
{
    if (fmpq_mpoly_is_one(b, ctx))
        return;
    if (!fmpq_mpoly_divides(a, a, b, ctx))
        fail(SYM_ERR_OTHER, "fraction: an exact division failed");
}

/* Makes the denominator of r monic. */
void make_monic(frac & r)
{
    fmpq_t lc;
    fmpq_init(lc);
    fmpq_mpoly_get_term_coeff_fmpq(lc, r.d, 0, r.ctx);
    if (!fmpq_is_one(lc))
    {
        fmpq_mpoly_scalar_div_fmpq(r.n, r.n, lc, r.ctx);
        fmpq_mpoly_scalar_div_fmpq(r.d, r.d, lc, r.ctx);
    }
    fmpq_clear(lc);
}

/* If t is a monomial (a rational, a variable, a positive integer power of
   one or a product of these), sets exps and c to it and returns true. */
bool walker::monomial(const ex & t)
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
                return false;
            fmpq_t q;
            fmpq_init(q);
            symint::fmpq_from_numeric(q, ex_to<numeric>(f));
            fmpq_mul(c, c, q);
            fmpq_clear(q);
            continue;
        }
        ex b = f;
        ulong k = 1;
        if (is_a<GiNaC::power>(f))
        {
            const ex & p = f.op(1);
            if (!is_a<numeric>(p) || !ex_to<numeric>(p).is_pos_integer()
                || ex_to<numeric>(p) > numeric(WORD_MAX))
                return false;
            b = f.op(0);
            k = static_cast<ulong>(ex_to<numeric>(p).to_long());
        }
        if (!is_a<GiNaC::symbol>(b))
            return false;
        var_index::const_iterator it = vars.find(b);
        if (it == vars.end())
            return false;
        exps[it->second] += k;
    }
    return true;
}

/* r = the sum of the operands of e. */
void walker::add(frac & r, const ex & e)
{
    poly terms(ctx), cof(ctx), g(ctx);
    /* the polynomial operands are collected in terms (monomials pushed
       directly), the others summed over a common denominator in r */
    std::vector<const frac *> polys;
    fmpq_mpoly_zero(r.n, ctx);
    fmpq_mpoly_one(r.d, ctx);
    for (std::size_t i = 0; i < e.nops(); i++)
    {
        const ex & t = e.op(i);
        if (monomial(t))
        {
            if (!fmpq_is_zero(c))
                fmpq_mpoly_push_term_fmpq_ui(terms.p, c, exps.data(), ctx);
            continue;
        }
        const frac & x = get(t);
        if (fmpq_mpoly_is_one(x.d, ctx))
            polys.push_back(&x);
        else if (fmpq_mpoly_equal(x.d, r.d, ctx))
            fmpq_mpoly_add(r.n, r.n, x.n, ctx);
        else
        {
            /* r.d := lcm(r.d, x.d) = r.d (x.d / g) */
            fmpq_mpoly_gcd(g.p, r.d, x.d, ctx);
            fmpq_mpoly_set(cof.p, x.d, ctx);
            exact_div(cof.p, g.p, ctx);
            fmpq_mpoly_mul(r.n, r.n, cof.p, ctx);
            fmpq_mpoly_mul(r.d, r.d, cof.p, ctx);
            /* x.n (r.d / x.d) */
            fmpq_mpoly_set(cof.p, r.d, ctx);
            exact_div(cof.p, x.d, ctx);
            fmpq_mpoly_mul(cof.p, cof.p, x.n, ctx);
            fmpq_mpoly_add(r.n, r.n, cof.p, ctx);
        }
    }
    fmpq_mpoly_sort_terms(terms.p, ctx);
    fmpq_mpoly_combine_like_terms(terms.p, ctx);
    for (std::size_t i = 0; i < polys.size(); i++)
        fmpq_mpoly_add(terms.p, terms.p, polys[i]->n, ctx);
    if (!fmpq_mpoly_is_zero(terms.p, ctx))
    {
        fmpq_mpoly_mul(terms.p, terms.p, r.d, ctx);
        fmpq_mpoly_add(r.n, r.n, terms.p, ctx);
    }
    if (fmpq_mpoly_is_zero(r.n, ctx))
        fmpq_mpoly_one(r.d, ctx);
    else if (!fmpq_mpoly_is_one(r.d, ctx))
    {
        fmpq_mpoly_gcd(g.p, r.n, r.d, ctx);
        exact_div(r.n, g.p, ctx);
        exact_div(r.d, g.p, ctx);
        make_monic(r);
    }
}

/* r = the product of the operands of e, cross-cancelled at each step. */
void walker::mul(frac & r, const ex & e)
{
    poly g(ctx), a(ctx), b(ctx);
    fmpq_mpoly_one(r.n, ctx);
    fmpq_mpoly_one(r.d, ctx);
    for (std::size_t i = 0; i < e.nops(); i++)
    {
        const frac & x = get(e.op(i));
        /* a zero product: the other factors are still checked */
        if (fmpq_mpoly_is_zero(r.n, ctx))
            continue;
        fmpq_mpoly_set(a.p, x.n, ctx);
        fmpq_mpoly_set(b.p, x.d, ctx);
        /* r.n/r.d and a/b are reduced: cancel r.n with b, a with r.d */
        if (!fmpq_mpoly_is_one(b.p, ctx) && !fmpq_mpoly_is_fmpq(r.n, ctx))
        {
            fmpq_mpoly_gcd(g.p, r.n, b.p, ctx);
            exact_div(r.n, g.p, ctx);
            exact_div(b.p, g.p, ctx);
        }
        if (!fmpq_mpoly_is_one(r.d, ctx) && !fmpq_mpoly_is_fmpq(a.p, ctx))
        {
            fmpq_mpoly_gcd(g.p, a.p, r.d, ctx);
            exact_div(a.p, g.p, ctx);
            exact_div(r.d, g.p, ctx);
        }
        fmpq_mpoly_mul(r.n, r.n, a.p, ctx);
        fmpq_mpoly_mul(r.d, r.d, b.p, ctx);
        if (fmpq_mpoly_is_zero(r.n, ctx))
            fmpq_mpoly_one(r.d, ctx);
        else
            make_monic(r);
    }
}

/* r = e = base^k, k an integer. */
void walker::pow(frac & r, const ex & e)
{
    const ex & p = e.op(1);
    if (!is_a<numeric>(p) || !ex_to<numeric>(p).is_integer())
        fail(SYM_ERR_NOTPOLY, "not a rational function: " + to_text(e));
    const numeric & k = ex_to<numeric>(p);
    if (abs(k) > numeric(WORD_MAX))
        fail(SYM_ERR_DOMAIN, "exponent too large: " + to_text(e));
    slong kk = k.to_long();
    const frac & x = get(e.op(0));
    if (kk < 0 && fmpq_mpoly_is_zero(x.n, ctx))
        fail(SYM_ERR_DIVZERO, "division by zero: " + to_text(e));
    ulong m = static_cast<ulong>(kk < 0 ? -kk : kk);
    /* (n/d)^k with n, d coprime is reduced */
    fmpq_mpoly_pow_ui(kk < 0 ? r.d : r.n, x.n, m, ctx);
    fmpq_mpoly_pow_ui(kk < 0 ? r.n : r.d, x.d, m, ctx);
    make_monic(r);
}

/* The fraction of e (memoised per node). */
const frac & walker::get(const ex & e)
{
    const GiNaC::basic * key = &ex_to<GiNaC::basic>(e);
    memo_map::const_iterator it = memo.find(key);
    if (it != memo.end())
        return *it->second;
    std::unique_ptr<frac> r(new frac(ctx));
    if (is_a<GiNaC::add>(e))
        add(*r, e);
    else if (is_a<GiNaC::mul>(e))
        mul(*r, e);
    else if (is_a<GiNaC::power>(e))
        pow(*r, e);
    else if (is_a<numeric>(e) || is_a<GiNaC::symbol>(e))
    {
        if (!monomial(e))
            fail(SYM_ERR_NOTPOLY, is_a<numeric>(e)
                 ? "not a rational function over Q: coefficient "
                   + to_text(e)
                 : "not a rational function in the variables: symbol "
                   + to_text(e) + " is not among them");
        if (!fmpq_is_zero(c))
            fmpq_mpoly_set_coeff_fmpq_ui(r->n, c, exps.data(), ctx);
    }
    else
        fail(SYM_ERR_NOTPOLY, "not a rational function: " + to_text(e));
    keep.push_back(e);
    return *memo.emplace(key, std::move(r)).first->second;
}

}

using namespace symint;

extern "C"
{

int sym_get_fmpq_mpoly_frac(fmpq_mpoly_t num, fmpq_mpoly_t den,
                            const sym_expr e, const sym_expr * vars,
                            size_t nvars, const fmpq_mpoly_ctx_t ctx)
{
    return guard([&]
    {
        need(num, "num");
        need(den, "den");
        need(ctx, "ctx");
        if (num == den)
            fail(SYM_ERR_DOMAIN, "num and den are the same polynomial");
        if (static_cast<slong>(nvars) != fmpq_mpoly_ctx_nvars(ctx))
            fail(SYM_ERR_DOMAIN, "nvars is " + std::to_string(nvars)
                 + " but the context has "
                 + std::to_string(fmpq_mpoly_ctx_nvars(ctx))
                 + " variables");
        if (nvars > 0)
            need(vars, "vars");
        walker w(ctx, nvars);
        for (size_t i = 0; i < nvars; i++)
            if (!w.vars.emplace(get_symbol(vars[i], "vars[i]"),
                                static_cast<slong>(i)).second)
                fail(SYM_ERR_DOMAIN, "variable " + to_text(get(vars[i]))
                     + " given twice");
        const frac & r = w.get(get(e));
        fmpq_mpoly_set(num, r.n, ctx);
        fmpq_mpoly_set(den, r.d, ctx);
        return SYM_OK;
    });
}

} /* extern "C" */
