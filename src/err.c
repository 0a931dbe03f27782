/* err.c: error messages. */
#include <stdarg.h>
#include <stdio.h>
#include "orbital.h"

int orb_err_set(orb_err_t err, const char * fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof(err->msg), fmt, ap);
    va_end(ap);
    return 1;
}
