#!/usr/bin/env python3
"""peer_sympy.py: the peer of bench/b-solve (b): SymPy builds the
coefficient system of gamma3 = c for a specialisation from scratch.

The orbital equation (5) with (6) for the fluid model (10), with the two
settled corrections of doc/orbital-equation.md (Routh's U with the square;
the radical taken with the sign of gamma2*gamma1dot, which on the orbit
only multiplies the radical factor by a sign), then the split of
doc/ansatz-circle.md: gamma3 = c, gamma3' = gamma3'' = 0; the numerator
of the rational part and the radical factor; gamma2^2 = 1 - gamma1^2 - c^2;
every coefficient of every power of gamma1 of both parts in gamma2.

usage: peer_sympy.py [--tag T] [A B C c] [--compare FILE.json]
    --tag T      the name of the case in the output (default b)
    A B C c      the specialisation (default 1 1 17/10 1/3)
    --compare    also compare the equations, up to a nonzero rational
                 factor each, with those of `orbital derive --json`

Prints "name value unit" lines.
"""
import json
import sys
import time

T_IMPORT = time.perf_counter()
import sympy as sp  # noqa: E402

T_IMPORT = time.perf_counter() - T_IMPORT

UNKNOWNS = ("s1 s2 s3 k1 k2 k3 K11 K12 K13 K22 K23 K33 "
            "J11 J12 J13 J22 J23 J33 f h").split()


def orbital_system(A, B, C, c):
    """Returns the list of equations (SymPy Poly in the unknowns)."""
    g1, g2, g3, g3p, g3pp = sp.symbols("gamma1 gamma2 gamma3 g3p g3pp")
    u = {n: sp.Symbol(n) for n in UNKNOWNS}
    s = [u["s1"], u["s2"], u["s3"]]
    k = [u["k1"], u["k2"], u["k3"]]
    K = sp.Matrix([[u["K11"], u["K12"], u["K13"]],
                   [u["K12"], u["K22"], u["K23"]],
                   [u["K13"], u["K23"], u["K33"]]])
    J = sp.Matrix([[u["J11"], u["J12"], u["J13"]],
                   [u["J12"], u["J22"], u["J23"]],
                   [u["J13"], u["J23"], u["J33"]]])
    f, h = u["f"], u["h"]
    g = sp.Matrix([g1, g2, g3])

    # the model (10): V = s.gamma + 1/2 gamma.J gamma, l = k - 1/2 K gamma
    V = (sp.Matrix(s).T * g)[0] + (g.T * J * g)[0] / 2
    lv = sp.Matrix(k) - K * g / 2
    Ig = sp.Matrix([A * g1, B * g2, C * g3])

    # (6)
    D = A * g1**2 + B * g2**2 + C * g3**2
    lam1 = C * (B * (1 - g3**2) + (A - B) * g1**2)
    lam2 = A * C * g1 * g3
    lam3 = A * (B * (1 - g1**2) + (C - B) * g3**2)
    rho = lam1 + 2 * g3p * lam2 + g3p**2 * lam3
    # Routh's amended potential, with the square
    U = -V - (f - (lv.T * g)[0])**2 / (2 * D)

    def on_sphere(e, x):
        # d/dx along the sphere, gamma2 = gamma2(gamma1, gamma3)
        return sp.diff(e, x) - x / g2 * sp.diff(e, g2)

    dU1 = on_sphere(U, g1)
    dU3 = on_sphere(U, g3)
    # lambda = D^2 div(w / D) = D div w - grad D . w, w = g x (I g x l)
    w = g.cross(Ig.cross(lv))
    div = sum(sp.diff(w[i], g[i]) for i in range(3))
    gradD = sp.Matrix([sp.diff(D, x) for x in (g1, g2, g3)])
    lam = D * div - (gradD.T * w)[0]

    terms = [
        A * B * C * D * g2**2 * g3pp,
        A * B * C**2 * (1 - g3**2) * g3,
        A * B * C * g1 * ((A + 2 * C) * g3**2 - A) * g3p,
        A * B * C * g3 * (C - (C + 2 * A) * g1**2) * g3p**2,
        -A**2 * B * C * g1 * (1 - g1**2) * g3p**3,
        -rho / D * (C * g3 * ((A - B) * (A + B - C) * g1**2
                              + B * (B - C) * (1 - g3**2))
                    + A * g1 * (B * (A - B) * (1 - g1**2)
                                + (B - C) * (B + C - A) * g3**2) * g3p),
        rho / (2 * (U + h)) * ((lam2 + lam3 * g3p) * dU1
                               - (lam1 + lam2 * g3p) * dU3),
    ]
    radical_factor = f * ((A - B) * (A + B - C) * g1**2 - B * (A - B + C)
                          - (B - C) * (B + C - A) * g3**2) + lam

    orbit = {g3: c, g3p: 0, g3pp: 0}
    rational = sp.Add(*[t.subs(orbit) for t in terms])
    num, _ = sp.fraction(sp.cancel(sp.together(rational)))
    fac = sp.expand(radical_factor.subs(orbit))
    fac_num, _ = sp.fraction(sp.together(fac))

    gens = [u[n] for n in UNKNOWNS]
    circle = 1 - g1**2 - c**2
    eqs = []
    for part in (num, fac_num):
        pg2 = sp.Poly(sp.expand(part), g2)
        p0 = 0
        p1 = 0
        for (e,), coef in pg2.terms():
            red = coef * circle**(e // 2)
            if e % 2:
                p1 += red
            else:
                p0 += red
        for q in (p0, p1):
            pg1 = sp.Poly(sp.expand(q), g1)
            for coef in pg1.all_coeffs():
                if coef != 0:
                    eqs.append(sp.Poly(coef, *gens))
    return eqs


def monic(p):
    """p divided by its leading coefficient (a canonical scalar multiple)."""
    return p.monic() if not p.is_zero else p


def main(argv):
    vals = [sp.Rational(x) for x in ("1", "1", "17/10", "1/3")]
    opts = {"--compare": None, "--tag": "b"}
    args = list(argv)
    for o in opts:
        if o in args:
            i = args.index(o)
            if i + 1 >= len(args):
                print("peer_sympy: %s needs a value" % o)
                return 2
            opts[o] = args[i + 1]
            del args[i:i + 2]
    compare, tag = opts["--compare"], opts["--tag"]
    if len(args) == 4:
        vals = [sp.Rational(x) for x in args]
    A, B, C, c = vals

    t0 = time.perf_counter()
    eqs = orbital_system(A, B, C, c)
    ms = (time.perf_counter() - t0) * 1e3
    print("# sympy %s: A=%s, B=%s, C=%s, c=%s" % (tag, A, B, C, c))
    print("%-30s %12.2f ms" % ("sympy_import." + tag, T_IMPORT * 1e3))
    print("%-30s %12.2f ms" % ("sympy_derive." + tag, ms))
    print("%-30s %12d eqs" % ("sympy_equations." + tag, len(eqs)))
    if compare:
        with open(compare) as fp:
            ours = json.load(fp)
        gens = [sp.Symbol(n) for n in ours["unknowns"]]
        theirs = set()
        for e in ours["equations"]:
            expr = sp.sympify(e["poly"].replace("^", "**"))
            theirs.add(monic(sp.Poly(expr, *gens)).as_expr())
        mine = set(monic(sp.Poly(p.as_expr(), *gens)).as_expr()
                   for p in eqs)
        same = (mine == theirs)
        # 1: the same equations up to a nonzero factor each
        print("%-30s %12d same (%d and %d distinct up to factors)"
              % ("sympy_same_equations." + tag, int(same), len(mine),
                 len(theirs)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
