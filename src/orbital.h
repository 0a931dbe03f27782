/*
    orbital.h: the model of a gyrostat under potential and gyroscopic forces
    (equivalently a rigid body in an ideal fluid), Yehia's orbital equation
    (5)-(6) built for it, and the command-line jobs on top.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef ORBITAL_H
#define ORBITAL_H

#include <stdio.h>
#include "orbital_libs.h"
#include "sym.h"
#include "verify.h"

#ifdef __cplusplus
extern "C" {
#endif

#define ORB_VERSION "0.1.0"

/* ------------------------------------------------------------------ */
/* Errors: a message naming where (file, line, column) and what.       */

typedef struct
{
    char msg[1024];
}
orb_err_struct;
typedef orb_err_struct orb_err_t[1];

/* Writes a formatted message into err (truncated to fit); returns 1 so that
   callers can write "return orb_err_set(err, ...)". */
int orb_err_set(orb_err_t err, const char * fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* ------------------------------------------------------------------ */
/* Parameters.                                                          */

/* The 24 parameters: the model's 23 (A, B, C; s; k; K; J; f, h) and the
   ansatz constant c.  ORB_P_* index orb_param_names. */
enum
{
    ORB_P_A, ORB_P_B, ORB_P_C,
    ORB_P_S1, ORB_P_S2, ORB_P_S3,
    ORB_P_K1, ORB_P_K2, ORB_P_K3,
    ORB_P_K11, ORB_P_K12, ORB_P_K13, ORB_P_K22, ORB_P_K23, ORB_P_K33,
    ORB_P_J11, ORB_P_J12, ORB_P_J13, ORB_P_J22, ORB_P_J23, ORB_P_J33,
    ORB_P_F, ORB_P_H,
    ORB_P_CC,
    ORB_NPARAMS
};
extern const char * const orb_param_names[ORB_NPARAMS];

/* Returns the index of the parameter called name, or -1. */
int orb_param_index(const char * name);
/* Returns 1 if the name key[0..klen) is also the name of an item
   NAME=VALUE of the comma-separated list before key (key points into
   list), else 0: a --set list names each unknown once. */
int orb_set_list_repeats(const char * list, const char * key, size_t klen);

/* Sets x to the exact value of text: an integer, a fraction p/q, or a
   decimal string of any length with optional exponent (1.25e-3), read as
   the exact decimal.  Returns 0 on success; otherwise 1 with *col set to
   the 0-based offset of the offending character and *why to the reason. */
int orb_parse_rational(fmpq_t x, const char * text, size_t * col,
                       const char ** why);

/* ------------------------------------------------------------------ */
/* The model.                                                           */

/* Names of the coordinates in V and l. */
#define ORB_GAMMA1 "gamma1"
#define ORB_GAMMA2 "gamma2"
#define ORB_GAMMA3 "gamma3"

/* A model may declare up to ORB_MAX_EXTRA parameters of its own (`params
   = a, b` in a model file) for the coefficients of V and l; they follow
   the 24 in the index space of known[], value[], text[]. */
#define ORB_MAX_EXTRA 64
#define ORB_NPARAMS_MAX (ORB_NPARAMS + ORB_MAX_EXTRA)

typedef struct
{
    char * name;                    /* "fluid" by default */
    int known[ORB_NPARAMS_MAX];     /* 1 if the parameter has a value */
    fmpq value[ORB_NPARAMS_MAX];    /* its exact value when known */
    char * text[ORB_NPARAMS_MAX];   /* the value as given, or NULL */
    slong nextra;                   /* declared parameters, indices */
    char * extra[ORB_MAX_EXTRA];    /* ORB_NPARAMS + 0 .. nextra - 1 */
    char * V;                       /* potential, polynomial in gamma */
    char * l[3];                    /* l(gamma), affine in gamma */
}
orb_model_struct;
typedef orb_model_struct orb_model_t[1];

/* Initialises m to the paper's fluid model (10) with every parameter
   symbolic: V = s.gamma + 1/2 gamma.J gamma, l = k - 1/2 K gamma. */
void orb_model_init(orb_model_t m);
void orb_model_clear(orb_model_t m);

/* Sets dst to a copy of src (both initialised). */
void orb_model_set_copy(orb_model_t dst, const orb_model_t src);

/* The number of parameters of m (the 24 and its declared ones). */
slong orb_model_nparams(const orb_model_t m);
/* The name of parameter i of m (i < orb_model_nparams(m)). */
const char * orb_model_param_name(const orb_model_t m, slong i);
/* The index of the parameter of m called name (one of the 24 or a
   declared one), or -1. */
slong orb_model_param_find(const orb_model_t m, const char * name);
/* Declares name as a parameter of m.  Returns 0, or 1 with err set (not
   a name, one of the 24, gamma1..3, declared twice, too many). */
int orb_model_declare(orb_model_t m, const char * name, orb_err_t err);

/* Gives parameter name the value text.  Returns 0, or 1 with err set
   (unknown name, malformed number). */
int orb_model_set(orb_model_t m, const char * name, const char * text,
                  orb_err_t err);
/* Writes to names[] and vals[] (room for ORB_NPARAMS_MAX each) the
   parameters of m that have a value, in the order of their indices; vals[i] are
   shallow copies of m's values, to be read only and while m lives.
   Returns their number. */
slong orb_model_known_list(const char ** names, fmpq * vals,
                           const orb_model_t m);
/* Applies a list "NAME=VALUE,NAME=VALUE" (as given to --set).  Errors name
   the column (1-based) in the list.  Returns 0 or 1 with err set. */
int orb_model_set_list(orb_model_t m, const char * list, orb_err_t err);
/* Reads a model file (format: doc/models.md); errors name file, line and
   column.  Returns 0 or 1 with err set; m is unchanged on error. */
int orb_model_read_file(orb_model_t m, const char * path, orb_err_t err);
/* Checks that V is a polynomial in gamma and l affine in gamma, built from
   known names only.  Returns 0 or 1 with err set. */
int orb_model_validate(const orb_model_t m, orb_err_t err);

/* Checks one expression of the model m, called what in messages: a
   polynomial in gamma (affine when affine is nonzero) over the names of
   m's parameters.  Returns 0,
   or 1 with err set and *col the 1-based column of a syntax error in text
   (0 when the problem has no column). */
int orb_model_check_expr(const orb_model_t m, const char * what,
                         const char * text, int affine, size_t * col,
                         orb_err_t err);

/* Sets *res to the symbol of parameter i, or to its value if known and
   use_values is nonzero. */
int orb_model_param_expr(sym_expr * res, const orb_model_t m, int i,
                         int use_values);

/* Sets sys to the numeric system (1) of m, which must have A, B, C and
   every parameter occurring in V and l known (f, h, c are not needed).
   Returns 0, or 1 with err naming the first unknown parameter. */
int orb_model_get_system(vfy_system_t sys, const orb_model_t m,
                         orb_err_t err);

/* ------------------------------------------------------------------ */
/* The orbital equation (5)-(6).                                        */

/* Names of the extra symbols of (5). */
#define ORB_G3P   "gamma3p"     /* d gamma3 / d gamma1 */
#define ORB_G3PP  "gamma3pp"    /* d^2 gamma3 / d gamma1^2 */
#define ORB_SIGMA "sigma"       /* sign of the radical, +1 or -1 */

/* Which potential U to use: Routh's (squared) or the printed one. */
#define ORB_U_ROUTH    0
#define ORB_U_PRINTED  1

#define ORB_NTERMS 8

typedef struct
{
    /* (5) is  sum_i term[i] = 0; term[7] is the radical term
       sigma * sqrt(radicand) * radical_factor. */
    sym_expr term[ORB_NTERMS];
    sym_expr radicand;              /* rho^3 / (2 D^3 (U + h)) */
    sym_expr radical_factor;        /* f[...] + lambda(gamma) */
    sym_expr rational_part;         /* sum of term[0..6] */
    sym_expr D, U, rho, lambda1, lambda2, lambda3, lambda;
}
orb_orbital_struct;
typedef orb_orbital_struct orb_orbital_t[1];

extern const char * const orb_orbital_term_names[ORB_NTERMS];

/* Builds (5)-(6) for the model m (known parameters by value, others as
   symbols), in the symbols gamma1, gamma2, gamma3, gamma3p, gamma3pp,
   sigma, with gamma2 kept as a symbol standing for +-sqrt(1 - gamma1^2 -
   gamma3^2): derivatives d/dgamma1 and d/dgamma3 on the sphere use
   d gamma2/d gamma1 = -gamma1/gamma2.  Returns 0, or 1 with err set. */
int orb_orbital_build(orb_orbital_t eq, const orb_model_t m, int u_kind,
                      orb_err_t err);
void orb_orbital_clear(orb_orbital_t eq);

/* Sets *out (malloc'ed; free with free) to a printed form of the rational
   expression e that depends only on its value: numerator and denominator
   expanded in the sorted symbols, lex order, denominator with leading
   coefficient 1.  Returns 0, or 1 with err set (e not rational). */
int orb_get_str_canonical(char ** out, const sym_expr e, orb_err_t err);

/* Returns the sign sigma (+1 or -1) with which the radical of (5) enters
   for a motion through a point with coordinate gamma2 moving with
   d gamma1/dt = gamma1dot (both nonzero); doc/orbital-equation.md derives
   the rule. */
int orb_radical_sign(double gamma2, double gamma1dot);

/* ------------------------------------------------------------------ */
/* Reproducible random numbers (splitmix64): the same seed gives the same
   stream on every platform.                                            */

typedef struct
{
    ulong state;
}
orb_rand_struct;
typedef orb_rand_struct orb_rand_t[1];

void orb_rand_init(orb_rand_t r, ulong seed);
/* Returns the next 64 random bits. */
ulong orb_rand_u64(orb_rand_t r);
/* Sets x to a random rational lo + (hi - lo) n / den with 0 <= n <= den
   uniform; nonzero when nonzero_required (redrawn until it is). */
void orb_rand_fmpq(fmpq_t x, orb_rand_t r, slong lo, slong hi, ulong den,
                   int nonzero_required);

/* ------------------------------------------------------------------ */
/* check-reduced: (5) evaluated along integrated motions of (1).       */

typedef struct
{
    long trials;
    long digits;            /* 0: double; else MPFR at this many digits */
    ulong seed;
    int u_kind;             /* ORB_U_ROUTH or ORB_U_PRINTED */
    double tmax;            /* integrate over [0, tmax] */
    long nsamples;          /* sample times, equally spaced */
}
orb_cr_opts_struct;
typedef orb_cr_opts_struct orb_cr_opts_t[1];

typedef struct
{
    double max_rel;         /* max |sum of terms| / max |term| */
    double max_rel_flipped; /* the same with sigma reversed */
    long points;            /* sample points used */
    double energy_drift, cyclic_drift;
}
orb_cr_result_struct;
typedef orb_cr_result_struct orb_cr_result_t[1];

/* Sets o to the defaults: 100 trials in double, seed 1, Routh's U,
   40 samples over [0, 20]. */
void orb_cr_opts_init(orb_cr_opts_t o);
/* Runs one trial: random values (from r) for the parameters of (1) that
   base leaves open, a random initial state, (1) integrated, (5) evaluated
   at the sample points.  Returns 0 with res set, or 1 with err set. */
int orb_check_reduced_trial(orb_cr_result_t res, const orb_model_t base,
                            orb_rand_t r, const orb_cr_opts_t o,
                            orb_err_t err);

typedef struct
{
    long trials, passed;
    long errors;            /* trials where (5) could not be evaluated */
    char first_error[1024]; /* the message of the first such trial */
    double tol;             /* the pass threshold used */
    double best, worst;     /* smallest and largest per-trial residual
                               among trials without error */
    double flipped;         /* smallest per-trial residual, sign reversed */
}
orb_cr_summary_struct;
typedef orb_cr_summary_struct orb_cr_summary_t[1];

/* Runs o->trials trials from seed o->seed, printing one line per trial to
   log (unless NULL), and sets s.  A trial passes when it used at least 5
   points and its residual is at most 1e-9 (double) or 10^-(digits-15). */
void orb_check_reduced_run(orb_cr_summary_t s, const orb_model_t base,
                           const orb_cr_opts_t o, FILE * log);

/* ------------------------------------------------------------------ */
/* Jobs of the command-line tool.  Each returns the process exit code.  */

int orb_cmd_check_reduced(int argc, char ** argv);
int orb_cmd_equation(int argc, char ** argv);
int orb_cmd_run(int argc, char ** argv);
int orb_cmd_derive(int argc, char ** argv);
int orb_cmd_solve(int argc, char ** argv);
int orb_cmd_compare(int argc, char ** argv);
int orb_cmd_eval(int argc, char ** argv);
int orb_cmd_certify(int argc, char ** argv);
int orb_cmd_recheck(int argc, char ** argv);

#ifdef __cplusplus
}
#endif

#endif
