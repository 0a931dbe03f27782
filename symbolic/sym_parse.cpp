/*
    sym_parse.cpp: the expression parser behind sym_parse and
    sym_parse_strict.

    A small recursive-descent parser building GiNaC expressions directly.
    GiNaC's own parser is not used: it reports no column (always 0), reads
    decimal literals as floats and takes I, Pi, Euler and Catalan as
    constants.  Here every decimal literal is an exact rational, every name
    is a (real) symbol, and errors carry 1-based line and column.

    Grammar (^ binds tightest and is right-associative, unary signs bind
    looser than ^, so -x^2 = -(x^2) and 2^-1 = 1/2):
        expr    := term (('+' | '-') term)*
        term    := unary (('*' | '/') unary)*
        unary   := ('+' | '-') unary | power
        power   := primary ('^' unary)?
        primary := number | name | name '(' expr (',' expr)* ')'
                 | '(' expr ')'
        number  := digits ['.' digits] [('e' | 'E') ['+' | '-'] digits]
                   (either digit string may be empty, not both)
    '#' starts a comment running to the end of the line.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <cstdio>
#include <set>

#include <cln/integer.h>

#include "sym_internal.h"

using GiNaC::ex;
using GiNaC::numeric;
using symint::failure;

namespace
{

const long max_decimal_exponent = 100000;
const int max_depth = 1000;

enum
{
    T_EOF,
    T_NUM,
    T_NAME,
    T_CHAR
};

bool is_digit(char c)
{
    return c >= '0' && c <= '9';
}

bool is_alpha(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

bool is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v'
           || c == '\f';
}

std::string at(std::size_t line, std::size_t col)
{
    return " at line " + std::to_string(line) + ", column "
           + std::to_string(col);
}

/* The exact value of the decimal literal with digits ip.fp and decimal
   exponent e. */
numeric decimal_value(const std::string & ip, const std::string & fp,
                      long e)
{
    std::string d = ip + fp;
    std::size_t z = d.find_first_not_of('0');
    d = (z == std::string::npos) ? "0" : d.substr(z);
    numeric m(cln::cl_N(cln::cl_I(d.c_str())));
    long k = e - static_cast<long>(fp.size());
    if (k == 0 || m.is_zero())
        return m;
    numeric p(cln::cl_N(cln::expt_pos(cln::cl_I(10),
                                      static_cast<unsigned long>(
                                          k > 0 ? k : -k))));
    return k > 0 ? m * p : m / p;
}

class parser
{
public:
    parser(const char * text, const std::set<std::string> * allowed_)
        : s(text), pos(0), line(1), col(1), allowed(allowed_), depth(0)
    {
    }

    ex parse_all()
    {
        next();
        ex e = parse_expr();
        if (kind != T_EOF)
            error("unexpected " + describe(), tline, tcol);
        return e;
    }

private:
    const char * s;
    std::size_t pos, line, col;
    /* the current token */
    int kind;
    char tchar;
    std::string ttext;
    numeric tvalue;
    std::size_t tline, tcol;
    const std::set<std::string> * allowed;
    int depth;

    [[noreturn]] void error(const std::string & what, std::size_t l,
                            std::size_t c)
    {
        throw failure(SYM_ERR_PARSE, "parse error at line "
                      + std::to_string(l) + ", column " + std::to_string(c)
                      + ": " + what, l, c);
    }

    void advance()
    {
        if (s[pos] == '\n')
        {
            line++;
            col = 1;
        }
        else
            col++;
        pos++;
    }

    bool is(char c) const
    {
        return kind == T_CHAR && tchar == c;
    }

    std::string describe() const
    {
        switch (kind)
        {
        case T_EOF:
            return "end of input";
        case T_NUM:
            return "number '" + ttext + "'";
        case T_NAME:
            return "name '" + ttext + "'";
        default:
            return std::string("'") + tchar + "'";
        }
    }

    void skip_space()
    {
        for (;;)
        {
            if (is_space(s[pos]))
                advance();
            else if (s[pos] == '#')
            {
                while (s[pos] != '\0' && s[pos] != '\n')
                    advance();
            }
            else
                return;
        }
    }

    void next()
    {
        skip_space();
        tline = line;
        tcol = col;
        char c = s[pos];
        if (c == '\0')
        {
            kind = T_EOF;
            return;
        }
        if (is_alpha(c))
        {
            std::size_t b = pos;
            while (is_alpha(s[pos]) || is_digit(s[pos]))
                advance();
            kind = T_NAME;
            ttext.assign(s + b, pos - b);
            return;
        }
        if (is_digit(c) || (c == '.' && is_digit(s[pos + 1])))
        {
            lex_number();
            return;
        }
        if (c == '+' || c == '-' || c == '*' || c == '/' || c == '^'
            || c == '(' || c == ')' || c == ',')
        {
            kind = T_CHAR;
            tchar = c;
            advance();
            return;
        }
        char buf[32];
        unsigned char u = static_cast<unsigned char>(c);
        if (u >= 32 && u < 127)
            std::snprintf(buf, sizeof(buf), "invalid character '%c'", c);
        else
            std::snprintf(buf, sizeof(buf), "invalid character 0x%02x", u);
        error(buf, tline, tcol);
    }

    void lex_number()
    {
        std::size_t b = pos;
        std::string ip, fp;
        long e = 0;
        while (is_digit(s[pos]))
        {
            ip += s[pos];
            advance();
        }
        if (s[pos] == '.')
        {
            advance();
            while (is_digit(s[pos]))
            {
                fp += s[pos];
                advance();
            }
        }
        if (s[pos] == 'e' || s[pos] == 'E')
        {
            std::size_t q = pos + 1;
            if (s[q] == '+' || s[q] == '-')
                q++;
            if (!is_digit(s[q]))
                malformed(b, q);
            bool neg = s[pos + 1] == '-';
            while (pos < q)
                advance();
            while (is_digit(s[pos]))
            {
                if (e <= max_decimal_exponent)
                    e = 10 * e + (s[pos] - '0');
                advance();
            }
            if (e > max_decimal_exponent)
                error("decimal exponent too large in number '"
                      + std::string(s + b, pos - b) + "'", tline, tcol);
            if (neg)
                e = -e;
        }
        if (s[pos] == '.')
            malformed(b, pos + 1);
        kind = T_NUM;
        ttext.assign(s + b, pos - b);
        tvalue = decimal_value(ip, fp, e);
    }

    [[noreturn]] void malformed(std::size_t b, std::size_t end)
    {
        error("malformed number '" + std::string(s + b, end - b) + "'",
              tline, tcol);
    }

    ex parse_expr()
    {
        GiNaC::exvector terms;
        terms.push_back(parse_term());
        while (is('+') || is('-'))
        {
            bool minus = is('-');
            next();
            ex t = parse_term();
            terms.push_back(minus ? -t : t);
        }
        if (terms.size() == 1)
            return terms[0];
        return GiNaC::dynallocate<GiNaC::add>(terms);
    }

    ex parse_term()
    {
        GiNaC::exvector factors;
        factors.push_back(parse_unary());
        while (is('*') || is('/'))
        {
            bool divide = is('/');
            std::size_t l = tline, c = tcol;
            next();
            ex f = parse_unary();
            if (divide)
            {
                if (f.is_zero())
                    throw failure(SYM_ERR_DIVZERO, "division by zero"
                                  + at(l, c));
                f = GiNaC::pow(f, -1);
            }
            factors.push_back(f);
        }
        if (factors.size() == 1)
            return factors[0];
        return GiNaC::dynallocate<GiNaC::mul>(factors);
    }

    ex parse_unary()
    {
        if (++depth > max_depth)
            error("expression nested too deeply", tline, tcol);
        ex r;
        if (is('+') || is('-'))
        {
            bool minus = is('-');
            next();
            r = parse_unary();
            if (minus)
                r = -r;
        }
        else
            r = parse_power();
        depth--;
        return r;
    }

    ex parse_power()
    {
        ex b = parse_primary();
        if (!is('^'))
            return b;
        std::size_t l = tline, c = tcol;
        next();
        ex p = parse_unary();
        return power_at(b, p, l, c);
    }

    /* b^p, with failures located at line l, column c. */
    ex power_at(const ex & b, const ex & p, std::size_t l, std::size_t c)
    {
        try
        {
            return symint::checked_pow(b, p);
        }
        catch (const failure & f)
        {
            throw failure(f.code, f.msg + at(l, c));
        }
        catch (const GiNaC::pole_error &)
        {
            throw failure(SYM_ERR_DIVZERO, "division by zero" + at(l, c));
        }
        catch (const std::domain_error & e)
        {
            throw failure(SYM_ERR_DOMAIN, e.what() + at(l, c));
        }
    }

    ex parse_primary()
    {
        if (kind == T_NUM)
        {
            numeric v = tvalue;
            next();
            return v;
        }
        if (kind == T_NAME)
        {
            std::string name = ttext;
            std::size_t l = tline, c = tcol;
            next();
            if (is('('))
                return parse_call(name, l, c);
            if (allowed != NULL && allowed->count(name) == 0)
                error("unknown name '" + name + "'", l, c);
            return symint::symbol_by_name(name);
        }
        if (is('('))
        {
            next();
            ex e = parse_expr();
            if (!is(')'))
                error("expected ')' but found " + describe(), tline, tcol);
            next();
            return e;
        }
        error("unexpected " + describe(), tline, tcol);
    }

    ex parse_call(const std::string & name, std::size_t l, std::size_t c)
    {
        if (name != "sqrt" && name != "abs")
            error("unknown function '" + name + "'", l, c);
        next();     /* '(' */
        GiNaC::exvector args;
        args.push_back(parse_expr());
        while (is(','))
        {
            next();
            args.push_back(parse_expr());
        }
        if (!is(')'))
            error("expected ')' but found " + describe(), tline, tcol);
        next();
        if (args.size() != 1)
            error(name + " takes 1 argument, not "
                  + std::to_string(args.size()), l, c);
        if (name == "abs")
            return GiNaC::abs(args[0]);
        return power_at(args[0], numeric(1, 2), l, c);
    }
};

}

namespace symint
{

GiNaC::ex parse_text(const char * text,
                     const std::vector<std::string> * allowed)
{
    need(text, "text");
    std::set<std::string> names;
    if (allowed != NULL)
        names.insert(allowed->begin(), allowed->end());
    parser p(text, allowed != NULL ? &names : NULL);
    return p.parse_all();
}

} /* namespace symint */

using namespace symint;

extern "C"
{

int sym_parse(sym_expr * res, const char * text)
{
    return guard([&]
    {
        need(res, "res");
        *res = wrap(parse_text(text, NULL));
        return SYM_OK;
    });
}

int sym_parse_strict(sym_expr * res, const char * text,
                     const char * const * allowed, size_t nallowed)
{
    return guard([&]
    {
        need(res, "res");
        if (nallowed > 0)
            need(allowed, "allowed");
        std::vector<std::string> names;
        for (size_t i = 0; i < nallowed; i++)
            if (allowed[i] != NULL)
                names.push_back(allowed[i]);
        *res = wrap(parse_text(text, &names));
        return SYM_OK;
    });
}

} /* extern "C" */
