/*
    derive_circle.c: the circle gamma3 = c as a case of orb_derive.
    derive.h and doc/ansatz-circle.md explain why each split keeps every
    solution; the circulating case is in derive_circulating.c.
*/
#include <stdlib.h>
#include "derive.h"

/* GCC 12 at -O2 warns, wrongly, that the one-element FLINT arrays inside
   orb_derived_struct are 8 bytes long when passed on. */
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif

int orb_derive_circle(orb_derived_t d, const orb_model_t m, int flags,
                      orb_err_t err)
{
    orb_ansatz_t a;
    int r;
    orb_ansatz_init(a);
    orb_ansatz_set_circle(a);
    r = orb_derive(d, m, a, flags, err);
    orb_ansatz_clear(a);
    return r;
}
