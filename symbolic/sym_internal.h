/*
    sym_internal.h: private declarations shared by the C++ files behind
    sym.h.  Not part of the public interface.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef SYM_INTERNAL_H
#define SYM_INTERNAL_H

#include <ginac/ginac.h>
#include <cln/exception.h>
#include <cstddef>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "sym.h"

/* An expression handle owns one GiNaC expression. */
struct sym_expr_struct
{
    GiNaC::ex e;
};

namespace symint
{

/* Thrown inside the implementation to report a specific status. */
class failure : public std::exception
{
public:
    int code;
    std::string msg;
    std::size_t line;
    std::size_t column;
    failure(int code_, const std::string & msg_, std::size_t line_ = 0,
            std::size_t column_ = 0)
        : code(code_), msg(msg_), line(line_), column(column_)
    {
    }
    const char * what() const noexcept override
    {
        return msg.c_str();
    }
};

/* Throws failure(code, msg). */
[[noreturn]] void fail(int code, const std::string & msg);

/* Records a failure for sym_last_error; never throws. */
void set_error(int code, const char * msg, std::size_t line = 0,
               std::size_t column = 0) noexcept;

/* Runs f (which returns a status) and converts every exception into a
   status with a recorded message. */
template <class F>
int guard(F && f) noexcept
{
    try
    {
        return f();
    }
    catch (const failure & e)
    {
        set_error(e.code, e.msg.c_str(), e.line, e.column);
        return e.code;
    }
    catch (const GiNaC::parse_error & e)
    {
        set_error(SYM_ERR_PARSE, e.what(), e.line, e.column);
        return SYM_ERR_PARSE;
    }
    catch (const GiNaC::pole_error & e)
    {
        set_error(SYM_ERR_DIVZERO, e.what());
        return SYM_ERR_DIVZERO;
    }
    catch (const std::invalid_argument & e)
    {
        set_error(SYM_ERR_DOMAIN, e.what());
        return SYM_ERR_DOMAIN;
    }
    catch (const std::domain_error & e)
    {
        set_error(SYM_ERR_DOMAIN, e.what());
        return SYM_ERR_DOMAIN;
    }
    catch (const std::overflow_error & e)
    {
        /* GiNaC's normal() and exact division report a zero divisor so */
        int code = std::strstr(e.what(), "division by zero") != NULL
                   ? SYM_ERR_DIVZERO : SYM_ERR_OTHER;
        set_error(code, e.what());
        return code;
    }
    catch (const cln::division_by_0_exception & e)
    {
        set_error(SYM_ERR_DIVZERO, e.what());
        return SYM_ERR_DIVZERO;
    }
    catch (const std::bad_alloc & e)
    {
        set_error(SYM_ERR_ALLOC, "out of memory");
        return SYM_ERR_ALLOC;
    }
    catch (const std::exception & e)
    {
        set_error(SYM_ERR_OTHER, e.what());
        return SYM_ERR_OTHER;
    }
    catch (...)
    {
        set_error(SYM_ERR_OTHER, "unknown exception");
        return SYM_ERR_OTHER;
    }
}

/* Fails with SYM_ERR_DOMAIN if p is NULL. */
void need(const void * p, const char * what);
/* The expression of handle h (SYM_ERR_DOMAIN if h is NULL). */
const GiNaC::ex & get(const sym_expr h);
/* The expression of h, which must be a symbol. */
const GiNaC::symbol & get_symbol(const sym_expr h, const char * what);
/* A new handle holding e. */
sym_expr wrap(const GiNaC::ex & e);

/* The symbol of the given name (created on first use).  name must be an
   identifier: [A-Za-z_][A-Za-z0-9_]*. */
GiNaC::ex symbol_by_name(const std::string & name);
/* 1 if s is an identifier. */
bool is_identifier(const std::string & s);

/* base^expo, checked before GiNaC sees it (GiNaC leaks the new object
   when its evaluation throws): 0 to a negative power is SYM_ERR_DIVZERO,
   0^0 and a non-integer power of a negative number SYM_ERR_DOMAIN. */
GiNaC::ex checked_pow(const GiNaC::ex & base, const GiNaC::ex & expo);

/* Exact conversions between GiNaC numbers and FLINT. */
GiNaC::numeric numeric_from_fmpz(const fmpz_t x);
GiNaC::numeric numeric_from_fmpq(const fmpq_t x);
/* x must be an integer (else SYM_ERR_DOMAIN). */
void fmpz_from_numeric(fmpz_t res, const GiNaC::numeric & x);
/* x must be rational (else SYM_ERR_DOMAIN). */
void fmpq_from_numeric(fmpq_t res, const GiNaC::numeric & x);
/* The double nearest to the rational x (may be +-inf). */
double double_from_fmpq(const fmpq_t x);

/* A malloc'ed copy of s (bad_alloc on failure). */
char * dup_string(const std::string & s);

/* The parser behind sym_parse and sym_parse_strict; allowed is NULL for
   non-strict parsing. */
GiNaC::ex parse_text(const char * text,
                     const std::vector<std::string> * allowed);

/* e in GiNaC's text notation (for messages). */
std::string to_text(const GiNaC::ex & e);
/* The C-format printer. */
std::string print_c(const GiNaC::ex & e);

} /* namespace symint */

/* A compiled evaluation program: instruction i writes register i. */
struct sym_prog_struct
{
    enum
    {
        OP_VAR,     /* a = variable index */
        OP_CONST,   /* a = constant index */
        OP_ADD,     /* args[a .. a+b-1] */
        OP_MUL,     /* args[a .. a+b-1] */
        OP_POW,     /* register a to the integer power n */
        OP_SQRT,    /* square root of register a */
        OP_ROOT,    /* register a to the power n/b, b >= 3 */
        OP_ABS      /* absolute value of register a */
    };
    struct instr
    {
        int op;
        std::size_t a;
        std::size_t b;
        long n;
    };
    std::vector<instr> code;
    std::vector<std::size_t> args;
    std::vector<fmpq> consts;       /* owned: cleared by the destructor */
    std::vector<double> dconsts;    /* nearest doubles of consts */
    std::vector<std::size_t> outputs;
    std::size_t nvars;

    sym_prog_struct() : nvars(0)
    {
    }
    ~sym_prog_struct();
    sym_prog_struct(const sym_prog_struct &) = delete;
    sym_prog_struct & operator=(const sym_prog_struct &) = delete;
};

#endif
