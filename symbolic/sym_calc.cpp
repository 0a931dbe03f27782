/*
    sym_calc.cpp: substitution, differentiation, expansion, normal form,
    degree and coefficients, and queries (zero test, symbols of an
    expression).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <climits>
#include <cstdlib>
#include <set>
#include <sstream>

#include "sym_internal.h"

using GiNaC::ex;
using GiNaC::is_a;
using GiNaC::numeric;
using symint::to_text;

namespace
{

/* Fails with SYM_ERR_NOTPOLY unless the expanded expression e is a
   polynomial in x (a Laurent polynomial if allow_neg). */
void check_poly_in(const ex & e, const ex & x, bool allow_neg)
{
    std::size_t nt = is_a<GiNaC::add>(e) ? e.nops() : 1;
    for (std::size_t i = 0; i < nt; i++)
    {
        const ex & t = is_a<GiNaC::add>(e) ? e.op(i) : e;
        std::size_t nf = is_a<GiNaC::mul>(t) ? t.nops() : 1;
        for (std::size_t j = 0; j < nf; j++)
        {
            const ex & f = is_a<GiNaC::mul>(t) ? t.op(j) : t;
            if (!f.has(x) || f.is_equal(x))
                continue;
            if (is_a<GiNaC::power>(f) && f.op(0).is_equal(x)
                && is_a<numeric>(f.op(1)))
            {
                const numeric & k = GiNaC::ex_to<numeric>(f.op(1));
                if (k.is_integer() && (allow_neg || k.is_positive()))
                    continue;
            }
            symint::fail(SYM_ERR_NOTPOLY, "not a polynomial in "
                         + to_text(x) + ": " + to_text(f));
        }
    }
}

/* Substitution of symbols, rebuilding powers through checked_pow (GiNaC's
   own subs leaks when a power evaluates to a pole). */
class subs_fn : public GiNaC::map_function
{
public:
    explicit subs_fn(const GiNaC::exmap & m_) : m(m_)
    {
    }
    ex operator()(const ex & e) override
    {
        if (is_a<GiNaC::symbol>(e))
        {
            GiNaC::exmap::const_iterator it = m.find(e);
            return it == m.end() ? e : it->second;
        }
        if (is_a<numeric>(e))
            return e;
        if (is_a<GiNaC::power>(e))
        {
            ex b = (*this)(e.op(0));
            ex p = (*this)(e.op(1));
            if (GiNaC::are_ex_trivially_equal(b, e.op(0))
                && GiNaC::are_ex_trivially_equal(p, e.op(1)))
                return e;
            return symint::checked_pow(b, p);
        }
        return e.map(*this);
    }

private:
    const GiNaC::exmap & m;
};

}

using namespace symint;

extern "C"
{

int sym_subs(sym_expr * res, const sym_expr e, const sym_expr var,
             const sym_expr value)
{
    return guard([&]
    {
        need(res, "res");
        const ex & x = get(e);
        GiNaC::exmap m;
        m[get_symbol(var, "var")] = get(value);
        subs_fn f(m);
        *res = wrap(f(x));
        return SYM_OK;
    });
}

int sym_subs_list(sym_expr * res, const sym_expr e, size_t n,
                  const sym_expr * vars, const sym_expr * values)
{
    return guard([&]
    {
        need(res, "res");
        const ex & x = get(e);
        if (n > 0)
        {
            need(vars, "vars");
            need(values, "values");
        }
        GiNaC::exmap m;
        for (size_t i = 0; i < n; i++)
        {
            const ex & v = get_symbol(vars[i], "vars[i]");
            if (m.count(v))
                fail(SYM_ERR_DOMAIN, "symbol " + to_text(v)
                     + " given twice");
            m[v] = get(values[i]);
        }
        subs_fn f(m);
        *res = wrap(f(x));
        return SYM_OK;
    });
}

int sym_diff(sym_expr * res, const sym_expr e, const sym_expr var)
{
    return guard([&]
    {
        need(res, "res");
        const ex & x = get(e);
        *res = wrap(x.diff(get_symbol(var, "var")));
        return SYM_OK;
    });
}

int sym_expand(sym_expr * res, const sym_expr e)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(get(e).expand());
        return SYM_OK;
    });
}

int sym_normal(sym_expr * res, const sym_expr e)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(get(e).normal());
        return SYM_OK;
    });
}

int sym_numer_denom(sym_expr * num, sym_expr * den, const sym_expr e)
{
    return guard([&]
    {
        need(num, "num");
        need(den, "den");
        ex nd = get(e).numer_denom();
        /* depending on the path GiNaC takes, a vanishing denominator is
           thrown or returned */
        if (nd.op(1).is_zero())
            fail(SYM_ERR_DIVZERO, "numer_denom: the denominator is 0");
        sym_expr a = wrap(nd.op(0));
        sym_expr b = NULL;
        try
        {
            b = wrap(nd.op(1));
        }
        catch (...)
        {
            sym_free(a);
            throw;
        }
        *num = a;
        *den = b;
        return SYM_OK;
    });
}

int sym_degree(long * deg, const sym_expr e, const sym_expr var)
{
    return guard([&]
    {
        need(deg, "deg");
        const ex & v = get_symbol(var, "var");
        ex x = get(e).expand();
        check_poly_in(x, v, false);
        *deg = x.degree(v);
        return SYM_OK;
    });
}

int sym_coeff(sym_expr * res, const sym_expr e, const sym_expr var, long n)
{
    return guard([&]
    {
        need(res, "res");
        const ex & v = get_symbol(var, "var");
        ex x = get(e).expand();
        check_poly_in(x, v, true);
        if (n < INT_MIN || n > INT_MAX)
            *res = wrap(ex(0));     /* GiNaC degrees are int */
        else
            *res = wrap(x.coeff(v, static_cast<int>(n)));
        return SYM_OK;
    });
}

int sym_is_zero(int * result, const sym_expr e)
{
    return guard([&]
    {
        need(result, "result");
        const ex & x = get(e);
        *result = (x.is_zero() || x.normal().is_zero()) ? 1 : 0;
        return SYM_OK;
    });
}

int sym_has(int * result, const sym_expr e, const sym_expr var)
{
    return guard([&]
    {
        need(result, "result");
        *result = get(e).has(get(var)) ? 1 : 0;
        return SYM_OK;
    });
}

int sym_symbols(char *** names, size_t * n, const sym_expr e)
{
    return guard([&]
    {
        need(names, "names");
        need(n, "n");
        const ex & x = get(e);
        std::set<std::string> s;
        for (GiNaC::const_preorder_iterator it = x.preorder_begin();
             it != x.preorder_end(); ++it)
            if (is_a<GiNaC::symbol>(*it))
                s.insert(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());
        char ** r = NULL;
        size_t k = 0;
        if (!s.empty())
        {
            r = static_cast<char **>(std::calloc(s.size(), sizeof(char *)));
            if (r == NULL)
                throw std::bad_alloc();
            try
            {
                for (const std::string & name : s)
                    r[k++] = dup_string(name);
            }
            catch (...)
            {
                sym_names_free(r, k);
                throw;
            }
        }
        *names = r;
        *n = k;
        return SYM_OK;
    });
}

void sym_names_free(char ** names, size_t n)
{
    if (names == NULL)
        return;
    for (size_t i = 0; i < n; i++)
        std::free(names[i]);
    std::free(names);
}

} /* extern "C" */
