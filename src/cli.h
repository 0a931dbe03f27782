/* cli.h: small helpers shared by the command-line jobs. */
#ifndef CLI_H
#define CLI_H

#include "orbital.h"
#include "solve.h"

/* Parses text as a decimal integer in [lo, hi] into *v; on failure prints
   "orbital: OPTION: reason" and returns 1. */
int cli_long(long * v, const char * opt, const char * text, long lo,
             long hi);
/* Parses text as a number of seconds, decimal, > 0 and at most 10^7,
   into *v; on failure prints "orbital: OPTION: reason" and returns 1. */
int cli_seconds(double * v, const char * opt, const char * text);
/* Applies --model FILE and --set LIST (either may be NULL) to m, in that
   order; on failure prints the error and returns 1. */
int cli_model(orb_model_t m, const char * file, const char * set);
/* Returns the argument of option argv[*i] (advancing *i), or NULL after
   printing an error when it is missing. */
const char * cli_arg(int argc, char ** argv, int * i);

/* orb_solve(res, S) with the default options and a time limit of
   max_seconds (0: none), and a progress line on stderr once a second when
   stderr is a terminal. */
int cli_solve(orb_solve_result_t res, const orb_polysys_t S,
              double max_seconds);

/* Writes s to fp as a JSON string (quotes and backslashes escaped,
   control characters as \\uXXXX); NULL as null. */
void cli_json_str(FILE * fp, const char * s);

#endif
