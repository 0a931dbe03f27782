/* rand.c: reproducible random numbers (splitmix64). */
#include "orbital.h"

void orb_rand_init(orb_rand_t r, ulong seed)
{
    r->state = seed;
}

ulong orb_rand_u64(orb_rand_t r)
{
    ulong z = (r->state += UWORD(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UWORD(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UWORD(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

void orb_rand_fmpq(fmpq_t x, orb_rand_t r, slong lo, slong hi, ulong den,
                   int nonzero_required)
{
    fmpz_t n, d;
    fmpz_init(n);
    fmpz_init(d);
    do
    {
        ulong k = orb_rand_u64(r) % (den + 1);
        /* x = (lo den + (hi - lo) k) / den */
        fmpz_set_si(n, lo);
        fmpz_mul_ui(n, n, den);
        fmpz_set_si(d, hi - lo);
        fmpz_mul_ui(d, d, k);
        fmpz_add(n, n, d);
        fmpz_set_ui(d, den);
        fmpq_set_fmpz_frac(x, n, d);
    }
    while (nonzero_required && fmpq_is_zero(x));
    fmpz_clear(n);
    fmpz_clear(d);
}
