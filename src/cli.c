/* cli.c: helpers shared by the command-line jobs. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "cli.h"

int cli_long(long * v, const char * opt, const char * text, long lo,
             long hi)
{
    char * end;
    long x;
    errno = 0;
    x = strtol(text, &end, 10);
    if (errno != 0 || end == text || *end != '\0')
    {
        fprintf(stderr, "orbital: %s: '%s' is not an integer\n", opt, text);
        return 1;
    }
    if (x < lo || x > hi)
    {
        fprintf(stderr, "orbital: %s: %ld is outside [%ld, %ld]\n", opt, x,
                lo, hi);
        return 1;
    }
    *v = x;
    return 0;
}

int cli_seconds(double * v, const char * opt, const char * text)
{
    char * end;
    double x;
    errno = 0;
    x = strtod(text, &end);
    if (errno != 0 || end == text || *end != '\0' || !(x > 0 && x <= 1e7))
    {
        fprintf(stderr, "orbital: %s: '%s' is not a number of seconds in"
                " (0, 10^7]\n", opt, text);
        return 1;
    }
    *v = x;
    return 0;
}

int cli_model(orb_model_t m, const char * file, const char * set)
{
    orb_err_t err;
    if (file != NULL && orb_model_read_file(m, file, err))
    {
        fprintf(stderr, "orbital: %s\n", err->msg);
        return 1;
    }
    if (set != NULL && orb_model_set_list(m, set, err))
    {
        fprintf(stderr, "orbital: %s\n", err->msg);
        return 1;
    }
    return 0;
}

const char * cli_arg(int argc, char ** argv, int * i)
{
    if (*i + 1 >= argc)
    {
        fprintf(stderr, "orbital: option %s needs an argument\n", argv[*i]);
        return NULL;
    }
    return argv[++*i];
}

void cli_json_str(FILE * fp, const char * s)
{
    if (s == NULL)
    {
        fputs("null", fp);
        return;
    }
    fputc('"', fp);
    for (; *s; s++)
    {
        if (*s == '"' || *s == '\\')
            fputc('\\', fp);
        if ((unsigned char) *s < 0x20)
            fprintf(fp, "\\u%04x", (unsigned) *s);
        else
            fputc(*s, fp);
    }
    fputc('"', fp);
}

int cli_solve(orb_solve_result_t res, const orb_polysys_t S,
              double max_seconds)
{
    orb_solve_opts_t o;
    orb_solve_opts_init(o);
    o->max_seconds = max_seconds;
    if (isatty(2))
        o->progress = stderr;
    return orb_solve(res, S, o);
}

