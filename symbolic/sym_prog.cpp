/*
    sym_prog.cpp: compiling expressions into evaluation programs (see
    sym_prog_struct in sym_internal.h): one instruction per distinct
    subexpression, numbers kept as exact rationals.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <climits>
#include <map>
#include <memory>
#include <unordered_map>
#include <sstream>

#include "sym_internal.h"

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;
using symint::to_text;

typedef std::map<ex, std::size_t, GiNaC::ex_is_less> ex_index;

sym_prog_struct::~sym_prog_struct()
{
    for (fmpq & q : consts)
        fmpq_clear(&q);
}

namespace
{

[[noreturn]] void cannot(const std::string & what, const ex & e)
{
    symint::fail(SYM_ERR_DOMAIN, "cannot evaluate " + what + " in "
                 + to_text(e));
}

long to_long_checked(const numeric & x, const ex & e)
{
    static const numeric lo(LONG_MIN + 1L), hi(LONG_MAX);
    if (!x.is_integer() || x < lo || x > hi)
        cannot("exponent out of range", e);
    return x.to_long();
}

class compiler
{
public:
    compiler(sym_prog_struct & p_, const ex_index & vars_)
        : p(p_), vars(vars_)
    {
    }

    std::size_t comp(const ex & e)
    {
        memo_map::const_iterator it = memo.find(e);
        if (it != memo.end())
            return it->second;
        std::size_t r = build(e);
        memo.emplace(e, r);
        return r;
    }

private:
    sym_prog_struct & p;
    const ex_index & vars;
    /* hashed: GiNaC's cached hashes make this much faster than ordered
       comparison */
    typedef std::unordered_map<ex, std::size_t> memo_map;
    memo_map memo;

    std::size_t emit(int op, std::size_t a, std::size_t b, long n)
    {
        sym_prog_struct::instr in = {op, a, b, n};
        p.code.push_back(in);
        return p.code.size() - 1;
    }

    std::size_t constant(const numeric & x, const ex & e)
    {
        if (!x.is_rational())
            cannot("non-rational number", e);
        p.dconsts.reserve(p.consts.size() + 1);
        p.consts.emplace_back();
        fmpq_init(&p.consts.back());
        symint::fmpq_from_numeric(&p.consts.back(), x);
        p.dconsts.push_back(symint::double_from_fmpq(&p.consts.back()));
        return emit(sym_prog_struct::OP_CONST, p.consts.size() - 1, 0, 0);
    }

    std::size_t nary(int op, const ex & e)
    {
        std::vector<std::size_t> a;
        for (std::size_t i = 0; i < e.nops(); i++)
            a.push_back(comp(e.op(i)));
        std::size_t off = p.args.size();
        p.args.insert(p.args.end(), a.begin(), a.end());
        return emit(op, off, a.size(), 0);
    }

    std::size_t power(const ex & e)
    {
        if (!is_a<numeric>(e.op(1)) || !ex_to<numeric>(e.op(1)).is_rational())
            cannot("non-rational exponent", e);
        const numeric & k = ex_to<numeric>(e.op(1));
        std::size_t b = comp(e.op(0));
        long num = to_long_checked(k.numer(), e);
        if (k.is_integer())
            return emit(sym_prog_struct::OP_POW, b, 0, num);
        long den = to_long_checked(k.denom(), e);
        if (den == 2)
        {
            std::size_t s = emit(sym_prog_struct::OP_SQRT, b, 0, 0);
            if (num == 1)
                return s;
            return emit(sym_prog_struct::OP_POW, s, 0, num);
        }
        return emit(sym_prog_struct::OP_ROOT, b,
                    static_cast<std::size_t>(den), num);
    }

    std::size_t build(const ex & e)
    {
        if (is_a<numeric>(e))
            return constant(ex_to<numeric>(e), e);
        if (is_a<GiNaC::symbol>(e))
        {
            ex_index::const_iterator it = vars.find(e);
            if (it == vars.end())
                symint::fail(SYM_ERR_DOMAIN, "no value given for symbol "
                             + to_text(e));
            return emit(sym_prog_struct::OP_VAR, it->second, 0, 0);
        }
        if (is_a<GiNaC::add>(e))
            return nary(sym_prog_struct::OP_ADD, e);
        if (is_a<GiNaC::mul>(e))
            return nary(sym_prog_struct::OP_MUL, e);
        if (is_a<GiNaC::power>(e))
            return power(e);
        if (is_a<GiNaC::function>(e))
        {
            const GiNaC::function & f = ex_to<GiNaC::function>(e);
            if (f.get_name() == "abs" && e.nops() == 1)
                return emit(sym_prog_struct::OP_ABS, comp(e.op(0)), 0, 0);
            cannot("function " + f.get_name(), e);
        }
        cannot(ex_to<GiNaC::basic>(e).class_name(), e);
    }
};

}

using namespace symint;

extern "C"
{

int sym_compile_vec(sym_prog * res, size_t m, const sym_expr * es,
                    size_t n, const sym_expr * vars)
{
    return guard([&]
    {
        need(res, "res");
        if (m > 0)
            need(es, "es");
        if (n > 0)
            need(vars, "vars");
        ex_index idx;
        for (size_t i = 0; i < n; i++)
            if (!idx.emplace(get_symbol(vars[i], "vars[i]"), i).second)
                fail(SYM_ERR_DOMAIN, "variable " + to_text(get(vars[i]))
                     + " given twice");
        std::unique_ptr<sym_prog_struct> p(new sym_prog_struct);
        p->nvars = n;
        compiler c(*p, idx);
        for (size_t i = 0; i < m; i++)
            p->outputs.push_back(c.comp(get(es[i])));
        *res = p.release();
        return SYM_OK;
    });
}

int sym_compile(sym_prog * res, const sym_expr e, size_t n,
                const sym_expr * vars)
{
    return sym_compile_vec(res, 1, &e, n, vars);
}

size_t sym_prog_nout(const sym_prog p)
{
    return p == NULL ? 0 : p->outputs.size();
}

size_t sym_prog_nvars(const sym_prog p)
{
    return p == NULL ? 0 : p->nvars;
}

size_t sym_prog_length(const sym_prog p)
{
    return p == NULL ? 0 : p->code.size();
}

void sym_prog_free(sym_prog p)
{
    delete p;
}

} /* extern "C" */
