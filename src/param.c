/* param.c: the 24 parameter names and exact reading of numbers. */
#include <ctype.h>
#include <string.h>
#include <stdlib.h>
#include "orbital.h"

const char * const orb_param_names[ORB_NPARAMS] =
{
    "A", "B", "C",
    "s1", "s2", "s3",
    "k1", "k2", "k3",
    "K11", "K12", "K13", "K22", "K23", "K33",
    "J11", "J12", "J13", "J22", "J23", "J33",
    "f", "h",
    "c"
};

int orb_param_index(const char * name)
{
    int i;
    for (i = 0; i < ORB_NPARAMS; i++)
        if (strcmp(name, orb_param_names[i]) == 0)
            return i;
    return -1;
}

/* Reads the run of decimal digits starting at s[*pos] into z, advancing
   *pos; returns the number of digits read (z = 0 when none). */
static size_t read_digits(fmpz_t z, const char * s, size_t * pos)
{
    size_t start = *pos, n;
    char * buf;
    while (isdigit((unsigned char) s[*pos]))
        (*pos)++;
    n = *pos - start;
    if (n == 0)
    {
        fmpz_zero(z);
        return 0;
    }
    buf = malloc(n + 1);
    memcpy(buf, s + start, n);
    buf[n] = '\0';
    fmpz_set_str(z, buf, 10);
    free(buf);
    return n;
}

int orb_set_list_repeats(const char * list, const char * key, size_t klen)
{
    const char * p = list;
    while (p < key)
    {
        const char * end = strchr(p, ',');
        const char * eq;
        size_t n = end ? (size_t) (end - p) : strlen(p);
        if ((eq = memchr(p, '=', n)) != NULL)
        {
            const char * a = p, * b = eq;
            while (a < b && isspace((unsigned char) *a))
                a++;
            while (b > a && isspace((unsigned char) b[-1]))
                b--;
            if ((size_t) (b - a) == klen && a != key
                && memcmp(a, key, klen) == 0)
                return 1;
        }
        if (end == NULL)
            break;
        p = end + 1;
    }
    return 0;
}

int orb_parse_rational(fmpq_t x, const char * text, size_t * col,
                       const char ** why)
{
    size_t pos = 0, nint, nfrac = 0;
    int neg = 0, ok = 0;
    fmpz_t num, den, frac, t;

    fmpz_init(num); fmpz_init(den); fmpz_init(frac); fmpz_init(t);
    *col = 0;
    while (isspace((unsigned char) text[pos]))
        pos++;
    if (text[pos] == '+' || text[pos] == '-')
        neg = (text[pos++] == '-');
    nint = read_digits(num, text, &pos);
    fmpz_one(den);
    if (text[pos] == '/')
    {
        pos++;
        if (nint == 0)
        {
            *col = pos - 1; *why = "expected digits before '/'";
            goto done;
        }
        if (read_digits(den, text, &pos) == 0)
        {
            *col = pos; *why = "expected digits after '/'";
            goto done;
        }
        if (fmpz_is_zero(den))
        {
            *col = pos - 1; *why = "zero denominator";
            goto done;
        }
    }
    else
    {
        if (text[pos] == '.')
        {
            pos++;
            nfrac = read_digits(frac, text, &pos);
            fmpz_ui_pow_ui(den, 10, nfrac);
            fmpz_mul(num, num, den);
            fmpz_add(num, num, frac);
        }
        if (nint == 0 && nfrac == 0)
        {
            *col = pos; *why = "expected a number";
            goto done;
        }
        if (text[pos] == 'e' || text[pos] == 'E')
        {
            int eneg = 0;
            slong e;
            pos++;
            if (text[pos] == '+' || text[pos] == '-')
                eneg = (text[pos++] == '-');
            if (read_digits(t, text, &pos) == 0)
            {
                *col = pos; *why = "expected digits in the exponent";
                goto done;
            }
            if (!fmpz_fits_si(t) || fmpz_get_si(t) > 100000)
            {
                *col = pos - 1; *why = "exponent too large";
                goto done;
            }
            e = fmpz_get_si(t);
            fmpz_ui_pow_ui(t, 10, e);
            if (eneg)
                fmpz_mul(den, den, t);
            else
                fmpz_mul(num, num, t);
        }
    }
    while (isspace((unsigned char) text[pos]))
        pos++;
    if (text[pos] != '\0')
    {
        *col = pos; *why = "unexpected character in a number";
        goto done;
    }
    if (neg)
        fmpz_neg(num, num);
    fmpq_set_fmpz_frac(x, num, den);
    ok = 1;
done:
    fmpz_clear(num); fmpz_clear(den); fmpz_clear(frac); fmpz_clear(t);
    return !ok;
}
