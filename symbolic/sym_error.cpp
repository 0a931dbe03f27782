/*
    sym_error.cpp: the error state of the interface (last message, line and
    column) and the small checks shared by every entry point.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "sym_internal.h"

namespace
{

/* A fixed buffer: recording an error must not allocate. */
char last_msg[1024] = "";
std::size_t last_line = 0;
std::size_t last_column = 0;

}

namespace symint
{

void fail(int code, const std::string & msg)
{
    throw failure(code, msg);
}

void set_error(int code, const char * msg, std::size_t line,
               std::size_t column) noexcept
{
    (void) code;
    if (msg == NULL)
        msg = "";
    std::snprintf(last_msg, sizeof(last_msg), "%s", msg);
    last_line = line;
    last_column = column;
}

void need(const void * p, const char * what)
{
    if (p == NULL)
        fail(SYM_ERR_DOMAIN, std::string("NULL argument: ") + what);
}

char * dup_string(const std::string & s)
{
    char * r = static_cast<char *>(std::malloc(s.size() + 1));
    if (r == NULL)
        throw std::bad_alloc();
    std::memcpy(r, s.c_str(), s.size() + 1);
    return r;
}

} /* namespace symint */

extern "C"
{

const char * sym_last_error(void)
{
    return last_msg;
}

size_t sym_last_error_line(void)
{
    return last_line;
}

size_t sym_last_error_column(void)
{
    return last_column;
}

void sym_str_free(char * s)
{
    std::free(s);
}

} /* extern "C" */

#if defined(__SANITIZE_ADDRESS__)
/* CLN allocates a few bytes in its static initialisation that it never
   frees; every program linked with CLN reports them.  LeakSanitizer asks
   the program for default suppressions through this hook. */
extern "C" const char * __lsan_default_suppressions(void);
extern "C" const char * __lsan_default_suppressions(void)
{
    return "leak:libcln.so\n";
}

/* ... and keeps the list of used suppressions out of the output. */
extern "C" const char * __lsan_default_options(void);
extern "C" const char * __lsan_default_options(void)
{
    return "print_suppressions=0";
}
#endif
