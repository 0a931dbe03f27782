/*
    sym_eval.cpp: running evaluation programs in double and in Arb balls,
    and the one-shot evaluators sym_eval_d and sym_eval_arb on top of them.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <algorithm>
#include <cmath>
#include <memory>

#include "sym_internal.h"

typedef sym_prog_struct prog;

namespace
{

/* |n| as an unsigned long, also for LONG_MIN. */
unsigned long magnitude(long n)
{
    return n < 0 ? 0UL - static_cast<unsigned long>(n)
                 : static_cast<unsigned long>(n);
}

double ipow(double x, unsigned long n)
{
    double r = 1.0;
    while (n != 0)
    {
        if (n & 1)
            r *= x;
        n >>= 1;
        if (n != 0)
            x *= x;
    }
    return r;
}

[[noreturn]] void domain(const char * msg)
{
    symint::fail(SYM_ERR_DOMAIN, msg);
}

void run_d(double * out, const prog & p, const double * vals)
{
    std::vector<double> r(p.code.size());
    for (std::size_t i = 0; i < p.code.size(); i++)
    {
        const prog::instr & in = p.code[i];
        double v = 0.0, x;
        switch (in.op)
        {
        case prog::OP_VAR:
            v = vals[in.a];
            break;
        case prog::OP_CONST:
            v = p.dconsts[in.a];
            break;
        case prog::OP_ADD:
            v = r[p.args[in.a]];
            for (std::size_t j = 1; j < in.b; j++)
                v += r[p.args[in.a + j]];
            break;
        case prog::OP_MUL:
            v = r[p.args[in.a]];
            for (std::size_t j = 1; j < in.b; j++)
                v *= r[p.args[in.a + j]];
            break;
        case prog::OP_POW:
            v = ipow(r[in.a], magnitude(in.n));
            if (in.n < 0)
            {
                if (v == 0.0)
                    domain("division by zero in double evaluation");
                v = 1.0 / v;
            }
            break;
        case prog::OP_SQRT:
            x = r[in.a];
            if (x < 0.0)
                domain("square root of a negative number");
            v = std::sqrt(x);
            break;
        case prog::OP_ROOT:
            x = r[in.a];
            if (x < 0.0)
                domain("fractional power of a negative number");
            if (x == 0.0 && in.n < 0)
                domain("division by zero in double evaluation");
            v = std::pow(x, static_cast<double>(in.n)
                            / static_cast<double>(in.b));
            break;
        case prog::OP_ABS:
            v = std::fabs(r[in.a]);
            break;
        }
        if (!std::isfinite(v))
            domain("non-finite value in double evaluation (overflow, or a "
                   "non-finite input)");
        r[i] = v;
    }
    for (std::size_t k = 0; k < p.outputs.size(); k++)
        out[k] = r[p.outputs[k]];
}

/* A vector of arb registers freed on scope exit. */
struct arb_regs
{
    arb_ptr v;
    slong n;
    explicit arb_regs(slong n_) : v(_arb_vec_init(n_)), n(n_)
    {
    }
    ~arb_regs()
    {
        _arb_vec_clear(v, n);
    }
};

void run_arb(arb_ptr out, const prog & p, arb_srcptr vals, slong prec)
{
    arb_regs regs(static_cast<slong>(p.code.size()));
    arb_ptr r = regs.v;
    for (std::size_t i = 0; i < p.code.size(); i++)
    {
        const prog::instr & in = p.code[i];
        arb_ptr v = r + i;
        const fmpq * q;
        switch (in.op)
        {
        case prog::OP_VAR:
            arb_set(v, vals + in.a);
            break;
        case prog::OP_CONST:
            q = &p.consts[in.a];
            if (fmpz_is_one(fmpq_denref(q)))
                arb_set_round_fmpz(v, fmpq_numref(q), prec);
            else
                arb_set_fmpq(v, q, prec);
            break;
        case prog::OP_ADD:
            if (in.b == 1)
                arb_set(v, r + p.args[in.a]);
            else
                arb_add(v, r + p.args[in.a], r + p.args[in.a + 1], prec);
            for (std::size_t j = 2; j < in.b; j++)
                arb_add(v, v, r + p.args[in.a + j], prec);
            break;
        case prog::OP_MUL:
            if (in.b == 1)
                arb_set(v, r + p.args[in.a]);
            else
                arb_mul(v, r + p.args[in.a], r + p.args[in.a + 1], prec);
            for (std::size_t j = 2; j < in.b; j++)
                arb_mul(v, v, r + p.args[in.a + j], prec);
            break;
        case prog::OP_POW:
            if (in.n < 0 && arb_contains_zero(r + in.a))
                domain("division by zero: a denominator ball contains 0");
            arb_pow_ui(v, r + in.a, magnitude(in.n), prec);
            if (in.n < 0)
                arb_inv(v, v, prec);
            break;
        case prog::OP_SQRT:
            if (!arb_is_nonnegative(r + in.a))
                domain("square root of a ball not certainly non-negative");
            arb_sqrt(v, r + in.a, prec);
            break;
        case prog::OP_ROOT:
            if (!arb_is_nonnegative(r + in.a))
                domain("fractional power of a ball not certainly "
                       "non-negative");
            if (in.n < 0 && arb_contains_zero(r + in.a))
                domain("division by zero: a denominator ball contains 0");
            arb_root_ui(v, r + in.a, static_cast<ulong>(in.b), prec);
            arb_pow_ui(v, v, magnitude(in.n), prec);
            if (in.n < 0)
                arb_inv(v, v, prec);
            break;
        case prog::OP_ABS:
            arb_abs(v, r + in.a);
            break;
        }
    }
    for (std::size_t k = 0; k < p.outputs.size(); k++)
        arb_set(out + k, r + p.outputs[k]);
}

void check_prec(slong prec)
{
    if (prec < 2)
        domain("precision must be at least 2 bits");
}

}

using namespace symint;

extern "C"
{

int sym_prog_eval_d(double * res, const sym_prog p, const double * vals)
{
    return guard([&]
    {
        need(p, "p");
        need(res, "res");
        if (p->nvars > 0)
            need(vals, "vals");
        std::vector<double> out(p->outputs.size());
        run_d(out.data(), *p, vals);
        std::copy(out.begin(), out.end(), res);
        return SYM_OK;
    });
}

int sym_prog_eval_arb(arb_ptr res, const sym_prog p, arb_srcptr vals,
                      slong prec)
{
    return guard([&]
    {
        need(p, "p");
        need(res, "res");
        if (p->nvars > 0)
            need(vals, "vals");
        check_prec(prec);
        slong m = static_cast<slong>(p->outputs.size());
        arb_regs out(m);
        run_arb(out.v, *p, vals, prec);
        _arb_vec_swap(res, out.v, m);
        return SYM_OK;
    });
}

int sym_eval_d(double * res, const sym_expr e, size_t n,
               const sym_expr * vars, const double * vals)
{
    return guard([&]() -> int
    {
        need(res, "res");
        if (n > 0)
            need(vals, "vals");
        sym_prog p = NULL;
        int st = sym_compile(&p, e, n, vars);
        if (st != SYM_OK)
            return st;
        std::unique_ptr<sym_prog_struct> hold(p);
        double v;
        run_d(&v, *p, vals);
        *res = v;
        return SYM_OK;
    });
}

int sym_eval_arb(arb_t res, const sym_expr e, size_t n,
                 const sym_expr * vars, const arb_srcptr vals, slong prec)
{
    return guard([&]() -> int
    {
        need(res, "res");
        if (n > 0)
            need(vals, "vals");
        check_prec(prec);
        sym_prog p = NULL;
        int st = sym_compile(&p, e, n, vars);
        if (st != SYM_OK)
            return st;
        std::unique_ptr<sym_prog_struct> hold(p);
        arb_regs out(1);
        run_arb(out.v, *p, vals, prec);
        arb_swap(res, out.v);
        return SYM_OK;
    });
}

} /* extern "C" */
