/*
    sym_core.cpp: expression handles, symbols by name, construction of
    numbers and the arithmetic operations.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <map>

#include "sym_internal.h"

using GiNaC::ex;
using GiNaC::numeric;

namespace
{

/* Every symbol ever named, so that a name always denotes one symbol.  It
   lives until the process ends (never destroyed: no order problem with
   GiNaC's own static data at exit). */
std::map<std::string, ex> & symbol_table()
{
    static std::map<std::string, ex> * t = new std::map<std::string, ex>;
    return *t;
}

}

namespace symint
{

const GiNaC::ex & get(const sym_expr h)
{
    need(h, "expression");
    return h->e;
}

const GiNaC::symbol & get_symbol(const sym_expr h, const char * what)
{
    const ex & e = get(h);
    if (!GiNaC::is_a<GiNaC::symbol>(e))
        fail(SYM_ERR_DOMAIN, std::string(what) + " is not a symbol");
    return GiNaC::ex_to<GiNaC::symbol>(e);
}

sym_expr wrap(const GiNaC::ex & e)
{
    return new sym_expr_struct{e};
}

bool is_identifier(const std::string & s)
{
    if (s.empty())
        return false;
    for (std::size_t i = 0; i < s.size(); i++)
    {
        unsigned char c = static_cast<unsigned char>(s[i]);
        bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')
                     || c == '_';
        bool digit = c >= '0' && c <= '9';
        if (!alpha && !(digit && i > 0))
            return false;
    }
    return true;
}

GiNaC::ex symbol_by_name(const std::string & name)
{
    if (!is_identifier(name))
        fail(SYM_ERR_DOMAIN, "invalid symbol name '" + name + "'");
    std::map<std::string, ex> & t = symbol_table();
    std::map<std::string, ex>::const_iterator it = t.find(name);
    if (it != t.end())
        return it->second;
    /* all quantities of the toolkit are real */
    ex s = GiNaC::realsymbol(name);
    t.emplace(name, s);
    return s;
}

GiNaC::ex checked_pow(const GiNaC::ex & base, const GiNaC::ex & expo)
{
    if (GiNaC::is_exactly_a<numeric>(base)
        && GiNaC::is_exactly_a<numeric>(expo))
    {
        const numeric & b = GiNaC::ex_to<numeric>(base);
        const numeric & k = GiNaC::ex_to<numeric>(expo);
        if (b.is_zero() && k.is_zero())
            fail(SYM_ERR_DOMAIN, "0^0 is undefined");
        if (b.is_zero() && k.real().is_negative())
            fail(SYM_ERR_DIVZERO, "division by zero: 0 to a negative "
                 "power");
        if (b.is_negative() && !k.is_integer())
            fail(SYM_ERR_DOMAIN,
                 "non-integer power of a negative number is not real");
    }
    return GiNaC::pow(base, expo);
}

} /* namespace symint */

using namespace symint;

extern "C"
{

void sym_free(sym_expr e)
{
    delete e;
}

int sym_symbol(sym_expr * res, const char * name)
{
    return guard([&]
    {
        need(res, "res");
        need(name, "name");
        *res = wrap(symbol_by_name(name));
        return SYM_OK;
    });
}

int sym_set_si(sym_expr * res, long n)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(numeric(n));
        return SYM_OK;
    });
}

int sym_set_fmpq(sym_expr * res, const fmpq_t x)
{
    return guard([&]
    {
        need(res, "res");
        need(x, "x");
        *res = wrap(numeric_from_fmpq(x));
        return SYM_OK;
    });
}

int sym_copy(sym_expr * res, const sym_expr e)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(get(e));
        return SYM_OK;
    });
}

int sym_add(sym_expr * res, const sym_expr a, const sym_expr b)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(get(a) + get(b));
        return SYM_OK;
    });
}

int sym_sub(sym_expr * res, const sym_expr a, const sym_expr b)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(get(a) - get(b));
        return SYM_OK;
    });
}

int sym_mul(sym_expr * res, const sym_expr a, const sym_expr b)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(get(a) * get(b));
        return SYM_OK;
    });
}

int sym_div(sym_expr * res, const sym_expr a, const sym_expr b)
{
    return guard([&]
    {
        need(res, "res");
        const ex & x = get(a);
        const ex & y = get(b);
        if (y.is_zero())
            fail(SYM_ERR_DIVZERO, "division by zero");
        *res = wrap(x / y);
        return SYM_OK;
    });
}

int sym_neg(sym_expr * res, const sym_expr a)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(-get(a));
        return SYM_OK;
    });
}

int sym_pow(sym_expr * res, const sym_expr base, const sym_expr expo)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(checked_pow(get(base), get(expo)));
        return SYM_OK;
    });
}

int sym_pow_si(sym_expr * res, const sym_expr base, long n)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(checked_pow(get(base), numeric(n)));
        return SYM_OK;
    });
}

int sym_sqrt(sym_expr * res, const sym_expr a)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(checked_pow(get(a), numeric(1, 2)));
        return SYM_OK;
    });
}

} /* extern "C" */
