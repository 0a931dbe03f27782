/*
    randtest.c: random instances of (1) for the tests, and printing.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <math.h>
#include "verify_impl.h"

#define RBITS 20

/* x = a random multiple of 2^-RBITS in [lo, hi], lo and hi integers */
static void
rand_dyadic(fmpq_t x, flint_rand_t state, slong lo, slong hi)
{
    ulong span = (ulong) (hi - lo) << RBITS;
    slong num = (slong) n_randint(state, span + 1) + lo * (WORD(1) << RBITS);

    fmpq_set_si(x, num, UWORD(1) << RBITS);
}

void
vfy_paper_randtest(fmpq * ABC, fmpq * s, fmpq * k, fmpq * K, fmpq * J,
                   flint_rand_t state)
{
    int i, j;

    for (i = 0; i < 3; i++)
    {
        rand_dyadic(ABC + i, state, 1, 2);
        rand_dyadic(s + i, state, -1, 1);
        rand_dyadic(k + i, state, -1, 1);
        for (j = i; j < 3; j++)
        {
            rand_dyadic(K + 3 * i + j, state, -1, 1);
            fmpq_set(K + 3 * j + i, K + 3 * i + j);
            rand_dyadic(J + 3 * i + j, state, -1, 1);
            fmpq_set(J + 3 * j + i, J + 3 * i + j);
        }
    }
}

void
vfy_system_randtest(vfy_system_t sys, flint_rand_t state, slong nterms,
                     ulong deg)
{
    fmpq_t c;
    ulong e[3];
    slong t;
    int i, j;

    vfy_system_clear(sys);
    vfy_system_init(sys);
    fmpq_init(c);
    for (i = 0; i < 3; i++)
    {
        rand_dyadic(sys->I + i, state, 1, 2);
        rand_dyadic(sys->k + i, state, -1, 1);
        for (j = 0; j < 3; j++)
            rand_dyadic(sys->L[i] + j, state, -1, 1);
    }
    for (t = 0; t < nterms; t++)
    {
        do
        {
            for (i = 0; i < 3; i++)
                e[i] = n_randint(state, deg + 1);
        }
        while (e[0] + e[1] + e[2] > deg);
        rand_dyadic(c, state, -1, 1);
        vfy_system_add_term(sys, c, e[0], e[1], e[2]);
    }
    fmpq_clear(c);
}

void
vfy_state_randtest(double y[6], flint_rand_t state)
{
    double r;
    int i;

    do
    {
        for (i = 0; i < 3; i++)
            y[i] = 2 * ldexp((double) n_randint(state, UWORD(1) << 30), -30)
                   - 1;
        r = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
    }
    while (r < 0.25 || r > 1);
    for (i = 0; i < 3; i++)
    {
        y[i] /= r;
        y[3 + i] = 2 * ldexp((double) n_randint(state, UWORD(1) << 30), -30)
                   - 1;
    }
}

static void
print_q(FILE * f, const fmpq_t x)
{
    fmpq_fprint(f, x);
    fprintf(f, " ");
}

void
vfy_system_fprint(FILE * f, const vfy_system_t sys)
{
    slong t;
    int i, j;

    fprintf(f, "I = ");
    for (i = 0; i < 3; i++)
        print_q(f, sys->I + i);
    fprintf(f, "\nk = ");
    for (i = 0; i < 3; i++)
        print_q(f, sys->k + i);
    fprintf(f, "\nL = ");
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            print_q(f, sys->L[i] + j);
    fprintf(f, "\nV =");
    for (t = 0; t < sys->nterms; t++)
    {
        fprintf(f, " + (");
        fmpq_fprint(f, sys->Vcoef + t);
        fprintf(f, ") g1^%lu g2^%lu g3^%lu", (unsigned long) sys->Vexp[t][0],
                (unsigned long) sys->Vexp[t][1],
                (unsigned long) sys->Vexp[t][2]);
    }
    fprintf(f, "\n");
}

void
vfy_state_fprint(FILE * f, const double y[6])
{
    int i;

    fprintf(f, "y =");
    for (i = 0; i < 6; i++)
        fprintf(f, " %.17g", y[i]);
    fprintf(f, "\n");
}
