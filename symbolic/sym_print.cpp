/*
    sym_print.cpp: printing expressions as text (GiNaC's default notation),
    as LaTeX (GiNaC's latex printer) and as a C99 double expression (a
    printer of our own: GiNaC's csrc printers write forms that are not plain
    C99 double arithmetic).

    The C printer writes numbers as doubles (3.0, 3.0/2.0), small integer
    powers of atoms as repeated products (x*x*x), other integer powers as
    pow(b, n.0), negative powers as quotients (1.0/..., x/(y*y)),
    half-integer powers with sqrt(), and abs() as fabs().

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <sstream>

#include "sym_internal.h"

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;
using symint::to_text;

namespace
{

/* Precedence of a printed C fragment. */
enum
{
    P_ADD = 1,      /* a + b, a - b */
    P_MUL = 2,      /* a*b, a/b, -a */
    P_ATOM = 3      /* name, number without sign or slash, call, (..) */
};

struct frag
{
    std::string s;
    int prec;
};

[[noreturn]] void unsupported(const std::string & what, const ex & e)
{
    symint::fail(SYM_ERR_DOMAIN, "cannot print in C: " + what + " in "
                 + to_text(e));
}

std::string paren(const frag & f, int need)
{
    return f.prec >= need ? f.s : "(" + f.s + ")";
}

std::string int_digits(const numeric & n)
{
    std::ostringstream os;
    os << n;
    return os.str();
}

/* |x| as a C double, x rational and nonzero. */
frag print_abs_number(const numeric & x, const ex & whole)
{
    if (!x.is_rational())
        unsupported("non-rational number", whole);
    numeric a = abs(x);
    if (a.is_integer())
        return frag{int_digits(a) + ".0", P_ATOM};
    return frag{int_digits(a.numer()) + ".0/" + int_digits(a.denom())
                + ".0", P_MUL};
}

/* b^n for a printed base b and an integer n >= 1. */
frag int_power(const frag & b, const numeric & n)
{
    if (n.is_equal(1))
        return b;
    if (b.prec == P_ATOM && n <= 4)
    {
        std::string s = b.s;
        for (long i = 1; i < n.to_long(); i++)
            s += "*" + b.s;
        return frag{s, P_MUL};
    }
    return frag{"pow(" + b.s + ", " + int_digits(n) + ".0)", P_ATOM};
}

frag print(const ex & e);

/* base^k with k > 0 an integer or half-integer. */
frag positive_power(const ex & base, const numeric & k, const ex & whole)
{
    frag b = print(base);
    if (k.is_integer())
        return int_power(b, k);
    if (!k.denom().is_equal(2))
        unsupported("power with exponent " + int_digits(k.numer()) + "/"
                    + int_digits(k.denom()), whole);
    frag r = frag{"sqrt(" + b.s + ")", P_ATOM};
    numeric m = (k.numer() - 1) / 2;
    if (m.is_zero())
        return r;
    return frag{paren(int_power(b, m), P_MUL) + "*" + r.s, P_MUL};
}

/* The exponent of a power, which must be rational. */
numeric exponent_of(const ex & e)
{
    if (!is_a<numeric>(e.op(1)) || !ex_to<numeric>(e.op(1)).is_rational())
        unsupported("non-rational exponent", e);
    return ex_to<numeric>(e.op(1));
}

frag print_power(const ex & e)
{
    numeric k = exponent_of(e);
    if (k.is_positive())
        return positive_power(e.op(0), k, e);
    frag d = positive_power(e.op(0), -k, e);
    return frag{"1.0/" + paren(d, P_ATOM), P_MUL};
}

frag print_mul(const ex & e)
{
    numeric c = 1;
    std::vector<std::string> num;
    std::vector<frag> den;
    for (std::size_t i = 0; i < e.nops(); i++)
    {
        const ex & f = e.op(i);
        if (is_a<numeric>(f))
            c = c * ex_to<numeric>(f);
        else if (is_a<GiNaC::power>(f) && exponent_of(f).is_negative())
            den.push_back(positive_power(f.op(0), -exponent_of(f), f));
        else
            num.push_back(paren(print(f), P_MUL));
    }
    std::string s;
    if (!abs(c).is_equal(1) || num.empty())
    {
        frag cf = print_abs_number(c, e);
        s = (num.empty() && den.empty()) ? cf.s : paren(cf, P_ATOM);
    }
    for (const std::string & f : num)
        s += (s.empty() ? "" : "*") + f;
    if (den.size() == 1)
        s += "/" + paren(den[0], P_ATOM);
    else if (!den.empty())
    {
        std::string d;
        for (const frag & f : den)
            d += (d.empty() ? "" : "*") + paren(f, P_MUL);
        s += "/(" + d + ")";
    }
    if (c.is_negative())
        s = "-" + s;
    return frag{s, P_MUL};
}

/* 1 if the term t of a sum is printed with a leading minus. */
bool negative_term(const ex & t)
{
    if (is_a<numeric>(t))
        return ex_to<numeric>(t).is_negative();
    if (is_a<GiNaC::mul>(t))
    {
        const ex & c = t.op(t.nops() - 1);
        return is_a<numeric>(c) && ex_to<numeric>(c).is_negative();
    }
    return false;
}

frag print_add(const ex & e)
{
    std::string s;
    for (std::size_t i = 0; i < e.nops(); i++)
    {
        const ex & t = e.op(i);
        bool neg = i > 0 && negative_term(t);
        std::string ts = paren(print(neg ? ex(-t) : t), P_MUL);
        if (i == 0)
            s = ts;
        else
            s += (neg ? " - " : " + ") + ts;
    }
    return frag{s, P_ADD};
}

frag print(const ex & e)
{
    if (is_a<numeric>(e))
    {
        const numeric & x = ex_to<numeric>(e);
        if (x.is_zero())
            return frag{"0.0", P_ATOM};
        frag a = print_abs_number(x, e);
        if (x.is_negative())
            return frag{"-" + a.s, P_MUL};
        return a;
    }
    if (is_a<GiNaC::symbol>(e))
        return frag{ex_to<GiNaC::symbol>(e).get_name(), P_ATOM};
    if (is_a<GiNaC::add>(e))
        return print_add(e);
    if (is_a<GiNaC::mul>(e))
        return print_mul(e);
    if (is_a<GiNaC::power>(e))
        return print_power(e);
    if (is_a<GiNaC::function>(e))
    {
        const GiNaC::function & f = ex_to<GiNaC::function>(e);
        if (f.get_name() == "abs" && e.nops() == 1)
            return frag{"fabs(" + print(e.op(0)).s + ")", P_ATOM};
        unsupported("function " + f.get_name(), e);
    }
    unsupported(ex_to<GiNaC::basic>(e).class_name(), e);
}

}

namespace symint
{

std::string to_text(const GiNaC::ex & e)
{
    std::ostringstream os;
    os << e;
    return os.str();
}

std::string print_c(const GiNaC::ex & e)
{
    return print(e).s;
}

} /* namespace symint */

using namespace symint;

extern "C"
{

int sym_get_str(char ** out, const sym_expr e, int format)
{
    return guard([&]
    {
        need(out, "out");
        const ex & x = get(e);
        std::string s;
        if (format == SYM_FORMAT_TEXT)
        {
            std::ostringstream os;
            x.print(GiNaC::print_dflt(os));
            s = os.str();
        }
        else if (format == SYM_FORMAT_LATEX)
        {
            std::ostringstream os;
            x.print(GiNaC::print_latex(os));
            s = os.str();
        }
        else if (format == SYM_FORMAT_C)
            s = print_c(x);
        else
            fail(SYM_ERR_DOMAIN, "unknown format " + std::to_string(format));
        *out = dup_string(s);
        return SYM_OK;
    });
}

} /* extern "C" */
