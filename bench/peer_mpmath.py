#!/usr/bin/env python3
"""The period of a certified motion computed again with mpmath.

Reads the lines that bench/b-certify writes to $ORBITAL_BENCH_QUARTIC:
"DIGITS <numerator of gamma1dot^2 as FLINT prints an fmpq_poly> |
<denominator> | <index of the motion interval>", and computes, at the same
number of digits, what statements 4 and 5 of orbital certify compute:
the roots of the quartic, the modulus m, K(m) and the period
T = 2 sqrt(L0/|a|) g K(m) (formulas of src/certify_period.c).  Prints the
time per evaluation and T, for the comparison in bench/run.sh.
"""
import sys
import time
from fractions import Fraction

try:
    import mpmath
except ImportError:
    print("peer_mpmath: python3-mpmath not found (skipped)")
    sys.exit(0)


def poly(text):
    """Coefficients, lowest first, from FLINT's fmpq_poly print format."""
    parts = text.split()
    n = int(parts[0])
    return [Fraction(p) for p in parts[1:1 + n]]


def period(num, den, ia, digits):
    mp = mpmath.mp
    mp.dps = digits + 10
    coeffs = [mpmath.mpf(c.numerator) / c.denominator for c in num]
    a = coeffs[-1]
    L0 = mpmath.mpf(den[0].numerator) / den[0].denominator
    roots = mpmath.polyroots(list(reversed(coeffs)), maxsteps=400,
                             extraprec=4 * digits)
    eps = mpmath.mpf(10) ** (-digits)
    real = sorted(mpmath.re(r) for r in roots if abs(mpmath.im(r)) < eps)
    cplx = [r for r in roots if abs(mpmath.im(r)) >= eps]
    if len(real) == 4:
        r1, r2, r3, r4 = real
        w = (r3 - r1) * (r4 - r2)
        if ia == 1:
            m = (r3 - r2) * (r4 - r1) / w
        else:
            m = (r2 - r1) * (r4 - r3) / w
        g = 2 / mpmath.sqrt(w)
    elif len(real) == 2 and len(cplx) == 2:
        r1, r2 = real
        b1, a1 = mpmath.re(cplx[0]), abs(mpmath.im(cplx[0]))
        A = mpmath.sqrt((r2 - b1) ** 2 + a1 ** 2)
        B = mpmath.sqrt((r1 - b1) ** 2 + a1 ** 2)
        g = 2 / mpmath.sqrt(A * B)
        m = ((r2 - r1) ** 2 - (A - B) ** 2) / (4 * A * B)
    else:
        return None
    K = mpmath.ellipk(m)
    return 2 * mpmath.sqrt(L0 / abs(a)) * g * K


def main():
    if len(sys.argv) < 2:
        print("usage: peer_mpmath.py QUARTIC_FILE")
        return 0
    for line in open(sys.argv[1]):
        head, rest = line.split(" ", 1)
        digits = int(head)
        num_t, den_t, ia_t = rest.split("|")
        num, den, ia = poly(num_t), poly(den_t), int(ia_t)
        best = None
        for _ in range(3):
            t0 = time.perf_counter()
            T = period(num, den, ia, digits)
            dt = (time.perf_counter() - t0) * 1e3
            best = dt if best is None or dt < best else best
        print("mpmath_period_%d_ms %.3f" % (digits, best))
        print("  T = %s" % mpmath.nstr(T, 20) if T is not None
              else "  T: root configuration not handled")
    return 0


if __name__ == "__main__":
    sys.exit(main())
