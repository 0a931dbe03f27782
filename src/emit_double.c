/* emit_double.c: the double-precision emitter (emit.h, doc/emit.md).

   The emitted kernel: sn, cn, dn on [0, K/2] from tables of Taylor
   expansions about the centres v_j = j/16 (|v - v_j| <= 1/32; the value
   at the centre in double-double, the degree chosen here so that every
   tail is below 2^-62), evaluated as c0 + e (c1 + c2 e + ...) with the
   last sum exact: about 2^-57 absolute.  The argument: u = w t with w in
   double-double (exact product), reduced modulo 4K in double-double, then
   sn(-u) = -sn u, sn(2K - u) = sn u, cn(2K - u) = -cn u, and for u in
   [K/2, K] with v = K - u: sn u = cn v/dn v, cn u = k' sn v/dn v, dn u =
   k'/dn v, whose right-hand sides are tabulated (in Arb, here) as a
   second table on [0, K/2], so that no division is left at run time.
   After the kernel every step is in double-double, since the terms of
   psidot D = f - l.gamma - C c v/gamma2 may cancel.  On gamma3^2 = P the
   monomial M3 is that of W = v/(gamma2 gamma3) and gamma3 = kap3 M4 id
   in double-double (emit.h, orb_emit_consts_t). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "emit.h"
#include "jacobi.h"

#define NMAX    40          /* series terms computed per centre */
#define HEXP    5           /* centres at multiples of 2^(1-HEXP), */
#define INV2H   (1 << (HEXP - 1))   /* radius h = 2^-HEXP */
#define TAILEXP 60          /* tails below 2^-TAILEXP */

static void dd_of(double * hi, double * lo, const arb_t x)
{
    arf_t r;
    arf_init(r);
    *hi = arf_get_d(arb_midref(x), ARF_RND_NEAR);
    arf_set_d(r, *hi);
    arf_sub(r, arb_midref(x), r, ARF_PREC_EXACT, ARF_RND_NEAR);
    *lo = arf_get_d(r, ARF_RND_NEAR);
    arf_clear(r);
}

static void put_d(FILE * fp, const char * name, const arb_t x,
                  const char * what)
{
    fprintf(fp, "static const double %s = %.17g;  /* %s */\n", name,
            arf_get_d(arb_midref(x), ARF_RND_NEAR), what);
}

/* name[4] = { hi, lo, and hi split in two halves of 26 bits (Veltkamp,
   for Dekker's product and for n 4K exact when |n| < 2^26) } */
static void put_dd(FILE * fp, const char * name, const arb_t x,
                   const char * what)
{
    double hi, lo, t, hh;
    dd_of(&hi, &lo, x);
    t = 134217729.0 * hi;
    hh = t - (t - hi);
    fprintf(fp, "static const double %s[4] = { %.17g, %.17g,\n"
            "    %.17g, %.17g };  /* %s */\n", name, hi, lo, hh, hi - hh,
            what);
}

/* Sets co[3 k + f] (f = 0, 1, 2 for sn, cn, dn; k < NMAX) to the Taylor
   coefficients in v about v of sn, cn, dn(v), or when up is set of
   sn, cn, dn(K - v) = cd v, k' sd v, k' nd v. */
static void taylor(arb_ptr co, const arb_t v, int up, const arb_t K,
                   const orb_emit_jac_t J, slong prec)
{
    arb_ptr s = _arb_vec_init(3 * NMAX), c = s + NMAX, d = c + NMAX;
    arb_t u;
    slong k;
    arb_init(u);
    if (up)
        arb_sub(u, K, v, prec);
    else
        arb_set(u, v);
    orb_emit_jac_eval(s, c, d, u, J, prec);
    orb_jacobi_jet_ode(s, c, d, s, c, d, J->m, NMAX, prec);
    for (k = 0; k < NMAX; k++)
    {
        arb_set(co + 3 * k + 0, s + k);
        arb_set(co + 3 * k + 1, c + k);
        arb_set(co + 3 * k + 2, d + k);
        if (up && k % 2)
        {
            arb_neg(co + 3 * k + 0, co + 3 * k + 0);
            arb_neg(co + 3 * k + 1, co + 3 * k + 1);
            arb_neg(co + 3 * k + 2, co + 3 * k + 2);
        }
    }
    _arb_vec_clear(s, 3 * NMAX);
    arb_clear(u);
}

/* "X = sn cn ..." for the exponents e, in double-double when dd is set
   (only .h used otherwise) */
static void put_monomial(FILE * fp, const char * var, const int e[3],
                         int dd)
{
    static const char * const nm[3] = { "sn", "cn", "dn" };
    int i, j, first = 1;
    for (i = 0; i < 3; i++)
        for (j = 0; j < e[i]; j++)
        {
            if (first)
                fprintf(fp, "    %s = %s;\n", var, nm[i]);
            else if (dd)
                fprintf(fp, "    %s = sol_mul(%s, %s);\n", var, var, nm[i]);
            else
                fprintf(fp, "    %s.h *= %s.h;\n", var, nm[i]);
            first = 0;
        }
    if (first)
        fprintf(fp, "    %s.h = 1.0;\n    %s.l = 0.0;\n", var, var);
}

/* "S = S + name expr" unless x = 0 (S = name expr for the first term,
   *n counting the terms) */
static void put_term(FILE * fp, const arb_t x, const char * S,
                     const char * name, const char * expr, int * n)
{
    if (arb_is_zero(x))
        return;
    if ((*n)++ == 0)
        fprintf(fp, "    %s = sol_mulc(%s, %s);\n", S, name, expr);
    else
        fprintf(fp, "    %s = sol_add(%s, sol_mulc(%s, %s));\n", S,
                S, name, expr);
}

/* put_dd, or a comment when x is exactly 0 (the term is left out) */
static void put_nz(FILE * fp, const char * name, const arb_t x,
                   const char * what)
{
    if (arb_is_zero(x))
        fprintf(fp, "/* %s = 0: %s */\n", name, what);
    else
        put_dd(fp, name, x, what);
}

int orb_emit_double(FILE * fp, const orb_timesol_t ts,
                    const orb_emit_info_t info, char * why, size_t len)
{
    slong prec = FLINT_MAX(ts->prec, 128) + 64, nt, deg, j, k, f, i;
    int cn = ts->kind == ORB_TS_CN, up, bad = 0, n1 = 0, n2 = 0, pform;
    orb_emit_jac_t J;
    orb_emit_consts_t K;
    arb_ptr co;
    arb_t u, x, tail, bound, ab[7];
    arb_srcptr need[6];
    double * tab;
    char acc[400];

    if (orb_emit_sq_check(ts, why, len))
        return 1;
    orb_emit_consts_init(K);
    orb_emit_consts_set(K, ts, prec);
    need[0] = ts->w;
    need[1] = ts->K;
    need[2] = ts->m;
    need[3] = K->g0;
    need[4] = K->E;
    need[5] = K->kap;
    for (i = 0; i < 6; i++)
        if (orb_emit_rel_bits(need[i]) < 110)
        {
            snprintf(why, len, "the constants of the time solution are"
                     " known to %ld bits, double-double needs 110",
                     (long) orb_emit_rel_bits(need[i]));
            orb_emit_consts_clear(K);
            return 1;
        }
    orb_emit_jac_init(J, ts->m, prec);
    co = _arb_vec_init(3 * NMAX);
    arb_init(u);
    arb_init(x);
    arb_init(tail);
    arb_init(bound);
    for (i = 0; i < 7; i++)
        arb_init(ab[i]);
    /* centres 0, 1/16, ..., covering [0, K/2] with radius 1/32 */
    arb_mul_2exp_si(x, ts->K, -1);
    arb_mul_ui(x, x, INV2H, prec);
    nt = (slong) floor(arf_get_d(arb_midref(x), ARF_RND_NEAR) + 0.5) + 1;
    /* tab[((up nt + j) NMAX + k) 3 + f]: c0 hi, c0 lo, c1, c2, ... */
    tab = malloc(2 * nt * (NMAX + 1) * 3 * sizeof(double));
    deg = 3;
    arb_one(bound);
    arb_mul_2exp_si(bound, bound, -TAILEXP);
    for (up = 0; up < 2; up++)
        for (j = 0; j < nt; j++)
        {
            double * row = tab + (up * nt + j) * (NMAX + 1) * 3;
            arb_set_si(u, j);
            arb_div_ui(u, u, INV2H, prec);
            taylor(co, u, up, ts->K, J, prec);
            for (f = 0; f < 3; f++)
            {
                dd_of(row + f, row + 3 + f, co + f);
                for (k = 1; k < NMAX; k++)
                    row[3 * (k + 1) + f] = arf_get_d(
                        arb_midref(co + 3 * k + f), ARF_RND_NEAR);
                /* the least degree d with sum_{k > d} |c_k| h^k small */
                arb_zero(tail);
                for (k = NMAX - 1; k > deg; k--)
                {
                    arb_abs(x, co + 3 * k + f);
                    arb_mul_2exp_si(x, x, -HEXP * k);
                    arb_add(tail, tail, x, prec);
                    if (!arb_lt(tail, bound))
                        deg = k;
                }
            }
        }
    if (deg > NMAX - 8)
    {
        snprintf(why, len, "the Taylor kernel needs degree %ld at m here",
                 (long) deg);
        bad = 1;
        goto done;
    }
    snprintf(acc, sizeof(acc), "each component within 8 ulp of the largest"
             " magnitude it\n    reaches (|error| <= 8 ulp(max_t"
             " |y_i|)), for |t| <= 2^30 T; checked by\n    tests/t-emit.c"
             " against the Arb reference over 1000 periods.  Taylor\n    "
             "kernel of degree %ld on 2 x %ld intervals, tails < 2^-%d.",
             (long) deg, (long) nt, TAILEXP);
    orb_emit_header(fp, ts, info, "double, libm only", acc);
    fprintf(fp, "#include <float.h>\n#include <math.h>\n#ifdef SOLUTION_MAIN\n"
            "#include <stdio.h>\n#include <stdlib.h>\n#include <string.h>\n"
            "#endif\n\n/* double-double needs double operations rounded to"
            " double */\n#if FLT_EVAL_METHOD > 0\n#error \"this file needs"
            " FLT_EVAL_METHOD 0 (SSE2, not x87)\"\n#endif\n\n"
            "int solution_state(double t, double y[6]);\n\n"
            "#define SOL_NT %ld\n#define SOL_DEG %ld\n#define SOL_INV2H %d\n"
            "#define SOL_T %.17g   /* the period of gamma1 */\n\n",
            (long) nt, (long) deg, INV2H,
            arf_get_d(arb_midref(ts->T), ARF_RND_NEAR));
    put_dd(fp, "sol_w", ts->w, "u = w t");
    arb_mul_2exp_si(x, ts->K, 2);
    put_dd(fp, "sol_4k", x, "4K(m)");
    arb_ui_div(x, 1, x, prec);
    put_d(fp, "sol_inv4k", x, "1/(4K)");
    arb_mul_2exp_si(x, ts->K, 1);
    put_dd(fp, "sol_2k", x, "2K");
    put_dd(fp, "sol_k", ts->K, "K");
    arb_mul_2exp_si(x, ts->K, -1);
    put_d(fp, "sol_k2", x, "K/2");
    /* with z = sn^2 (SN2) or 1 - cn (CN): gamma1 = g0 + e z id, id =
       1/(d0 + b z); N = psidot D = A0 + id (Bz z + B2 M2 + B3 M3 + id
       (Czz z^2 + Cz2 z M2)), M2 and M3 the monomials of gamma2 and
       v/gamma2: the cancellation of N's terms done here, in balls */
    if (cn)
    {
        arb_neg(K->E, K->E);
        arb_neg(K->b1, K->b1);
    }
    arb_mul(ab[0], K->n11, K->g0, prec);              /* A0 */
    arb_add(ab[0], ab[0], K->n1, prec);
    arb_mul(ab[0], ab[0], K->g0, prec);
    arb_add(ab[0], ab[0], K->n0, prec);
    arb_mul_2exp_si(ab[1], K->n11, 1);                /* Bz */
    arb_mul(ab[1], ab[1], K->g0, prec);
    arb_add(ab[1], ab[1], K->n1, prec);
    arb_mul(ab[1], ab[1], K->E, prec);
    arb_mul(ab[2], K->n12, K->g0, prec);              /* B2 */
    arb_add(ab[2], ab[2], K->n2, prec);
    arb_mul(ab[2], ab[2], K->kap, prec);
    arb_set(ab[3], K->nw);                            /* B3 */
    if (ts->curve)
        arb_addmul(ab[3], K->nw1, K->g0, prec);
    arb_mul(ab[3], ab[3], K->rho, prec);
    arb_mul(ab[4], K->E, K->E, prec);                 /* Czz */
    arb_mul(ab[4], ab[4], K->n11, prec);
    arb_mul(ab[5], K->E, K->kap, prec);               /* Cz2 */
    arb_mul(ab[5], ab[5], K->n12, prec);
    arb_mul(ab[6], K->E, K->rho, prec);               /* Cz3 */
    arb_mul(ab[6], ab[6], K->nw1, prec);
    pform = arb_is_zero(ab[4]) && arb_is_zero(ab[5]) && arb_is_zero(ab[6]);
    if (pform)
    {
        /* no id^2 terms: N = (A0 (d0 + b z) + Bz z + B2 M2 + B3 M3) id,
           one product by id */
        arb_addmul(ab[1], ab[0], K->b1, prec);
        arb_mul(ab[0], ab[0], K->D0, prec);
    }
    put_dd(fp, "sol_g0", K->g0, cn ? "gamma1 at cn = 1" : "gamma1 at sn = 0");
    put_dd(fp, "sol_e", K->E, "gamma1 = g0 + e z id");
    put_dd(fp, "sol_d0", K->D0, "id = 1/(d0 + b z)");
    put_dd(fp, "sol_b", K->b1, "b");
    put_dd(fp, "sol_kap", K->kap, "gamma2 = kap M2 id");
    put_dd(fp, "sol_rho", K->rho, ts->square ? "W = v/(gamma2 gamma3) ="
           " rho M3 id" : "v/gamma2 = rho M3 id");
    if (ts->square)
    {
        put_dd(fp, "sol_kap3", K->kap3, "gamma3 = kap3 M4 id");
        put_dd(fp, "sol_c1", K->c1, "p1/2: p = psidot gamma1 - c1 W");
    }
    else if (ts->curve)
    {
        put_dd(fp, "sol_c", K->c, "gamma3 = c + c1 gamma1");
        put_dd(fp, "sol_c1", K->c1, "c1");
    }
    else
        put_d(fp, "sol_c", K->c, "gamma3 = c");
    put_dd(fp, "sol_a0", ab[0], pform ? "N = (A0 + Bz z + B2 M2 + B3 M3) id"
           : "N = A0 + id (Bz z + B2 M2 + B3 M3 + id (...))");
    put_nz(fp, "sol_bz", ab[1], "N: z");
    put_nz(fp, "sol_b2", ab[2], "N: M2");
    put_nz(fp, "sol_b3", ab[3], "N: M3");
    put_nz(fp, "sol_czz", ab[4], "N: id^2 z^2");
    put_nz(fp, "sol_cz2", ab[5], "N: id^2 z M2");
    if (ts->curve)
        put_nz(fp, "sol_cz3", ab[6], "N: id^2 z M3");
    if (arb_is_zero(K->d11) && arb_is_zero(K->d1))
    {
        arb_inv(x, K->d0, prec);
        put_d(fp, "sol_iq0", x, "1/D, constant (A = B)");
    }
    else
    {
        put_d(fp, "sol_q0", K->d0, ts->curve ? "D = q0 + q1 gamma1 + q11"
              " gamma1^2" : "D = q0 + q11 gamma1^2");
        if (ts->curve)
            put_d(fp, "sol_q1", K->d1, "D: gamma1");
        put_d(fp, "sol_q11", K->d11, "D: gamma1^2");
    }
    fprintf(fp, "\n/* sol_tab[0][j][k][f]: sn, cn, dn (f) about v_j = j/%d;"
            " sol_tab[1]: sn, cn, dn\n   at K - v, i.e. cd v, k' sd v, k'"
            " nd v.  k = 0, 1 the value (hi, lo), k >= 2\n   the coefficient"
            " of (v - v_j)^(k-1) */\n"
            "static const double sol_tab[2][SOL_NT][SOL_DEG + 2][3] = {\n",
            INV2H);
    for (up = 0; up < 2; up++)
    {
        fprintf(fp, " {\n");
        for (j = 0; j < nt; j++)
        {
            const double * row = tab + (up * nt + j) * (NMAX + 1) * 3;
            fprintf(fp, "  {");
            for (k = 0; k < deg + 2; k++)
                fprintf(fp, "%s{ %.17g, %.17g, %.17g }", k ? ",\n   " : " ",
                        row[3 * k], row[3 * k + 1], row[3 * k + 2]);
            fprintf(fp, " }%s\n", j + 1 < nt ? "," : "");
        }
        fprintf(fp, " }%s\n", up ? "" : ",");
    }
    /* the kernel text, with the two Horner chains unrolled */
    {
        const char * h = strstr(orb_emit_double_kernel, "@HORNER@");
        slong ra = (deg + 1) % 2 ? deg : deg + 1, rb = ra == deg ? deg + 1
                                                                 : deg;
        fprintf(fp, "};\n\n%.*s", (int) (h - orb_emit_double_kernel),
                orb_emit_double_kernel);
        for (f = 0; f < 3; f++)
            for (i = 0; i < 2; i++)
            {
                slong r = i ? rb : ra;
                fprintf(fp, "    %c[%ld] = ", i ? 'b' : 'a', (long) f);
                for (k = r - 2; k >= 2 + i; k -= 2)
                    fputc('(', fp);
                fprintf(fp, "p[%ld][%ld]", (long) r, (long) f);
                for (k = r - 2; k >= 2 + i; k -= 2)
                    fprintf(fp, "%s* e2 + p[%ld][%ld])",
                            (r - k) % 8 ? " " : "\n        ", (long) k,
                            (long) f);
                fprintf(fp, ";\n");
            }
        fputs(h + 8, fp);
    }
    if (cn)
        fprintf(fp, "    z = sol_sum(1.0, -cn.h);           /* 1 - cn */\n"
                "    z.l -= cn.l;\n");
    else
        fprintf(fp, "    z = sol_mul(sn, sn);\n");
    fprintf(fp, "    id = sol_inv(sol_add(sol_c2(sol_d0),"
            " sol_mulc(sol_b, z)));\n"
            "    z2 = sol_mul(z, id);          /* e z2 rounded once only */\n"
            "    g1 = sol_sum(sol_g0[0], sol_e[0] * z2.h);\n"
            "    g1.l += sol_g0[1] + (sol_e[0] * z2.l + sol_e[1] * z2.h);\n"
            "    y[0] = g1.h + g1.l;\n"
            );
    if (arb_is_zero(K->d11) && arb_is_zero(K->d1))
        fprintf(fp, "    iD = sol_iq0;\n");
    else if (ts->curve)
        fprintf(fp, "    iD = 1.0 / (sol_q0 + (sol_q1 + sol_q11 * y[0])"
                " * y[0]);\n");
    else
        fprintf(fp, "    iD = 1.0 / (sol_q0 + sol_q11 * y[0] * y[0]);\n");
    put_monomial(fp, "m2", ts->e2, 1);
    put_monomial(fp, "m3", ts->square ? ts->e5 : ts->e3, 1);
    fprintf(fp, "    /* N = psidot D: its numerator in double-double */\n");
    if (pform)
    {
        put_term(fp, ab[1], "s1", "sol_bz", "z", &n1);
        put_term(fp, ab[2], "s1", "sol_b2", "m2", &n1);
        put_term(fp, ab[3], "s1", "sol_b3", "m3", &n1);
        fprintf(fp, "    s1 = sol_add(sol_c2(sol_a0), s1);\n"
                "    N.h = (s1.h + s1.l) * id.h + s1.h * id.l;\n");
    }
    else
    {
        fprintf(fp, "    sol_dd s2;\n");
        put_term(fp, ab[4], "s2", "sol_czz", "sol_mul(z, z)", &n2);
        put_term(fp, ab[5], "s2", "sol_cz2", "sol_mul(z, m2)", &n2);
        put_term(fp, ab[6], "s2", "sol_cz3", "sol_mul(z, m3)", &n2);
        fprintf(fp, "    s1 = sol_mul(s2, id);\n");
        n1 = 1;
        put_term(fp, ab[1], "s1", "sol_bz", "z", &n1);
        put_term(fp, ab[2], "s1", "sol_b2", "m2", &n1);
        put_term(fp, ab[3], "s1", "sol_b3", "m3", &n1);
        fprintf(fp, "    s1 = sol_add(sol_c2(sol_a0), sol_mul(s1, id));\n"
                "    N.h = s1.h + s1.l;\n");
    }
    fprintf(fp,
            "    ps = N.h * iD;\n"
            "    /* gamma2 = kap (m2 id), v/gamma2 = rho (m3 id): one\n"
            "       rounding in each product by kap, rho */\n"
            "    z2 = sol_mul(m2, id);\n"
            "    y[1] = sol_kap[0] * z2.h + (sol_kap[0] * z2.l\n"
            "                                + sol_kap[1] * z2.h);\n"
            "    z2 = sol_mul(m3, id);\n"
            "    v = sol_rho[0] * z2.h + (sol_rho[0] * z2.l\n"
            "                             + sol_rho[1] * z2.h);\n");
    if (ts->square)
    {
        fprintf(fp, "    /* gamma3 = kap3 (M4 id), omega = psidot gamma +"
                " (-c1 W, 0, gamma3 W),\n       W = v */\n");
        put_monomial(fp, "g1", ts->e4, 1);
        fprintf(fp, "    z2 = sol_mul(g1, id);\n"
                "    y[2] = sol_kap3[0] * z2.h + (sol_kap3[0] * z2.l\n"
                "                                 + sol_kap3[1] * z2.h);\n"
                "    y[3] = ps * y[0] - sol_c1[0] * v;\n"
                "    y[4] = ps * y[1];\n"
                "    y[5] = (ps + v) * y[2];\n");
    }
    else if (ts->curve)
        fprintf(fp, "    /* gamma3 = c + c1 gamma1, omega = psidot gamma +"
                " (-c1, 0, 1) v/gamma2 */\n"
                "    g1 = sol_add(sol_c2(sol_c), sol_mulc(sol_c1, g1));\n"
                "    y[2] = g1.h + g1.l;\n"
                "    y[3] = ps * y[0] - sol_c1[0] * v;\n"
                "    y[4] = ps * y[1];\n"
                "    y[5] = ps * y[2] + v;\n");
    else
        fprintf(fp, "    y[2] = sol_c;\n"
                "    y[3] = ps * y[0];\n"
                "    y[4] = ps * y[1];\n"
                "    y[5] = ps * sol_c + v;\n");
    fprintf(fp, "    return 0;\n}\n\n");
    fprintf(fp, orb_emit_double_main, (long) ts->state_period);
done:
    free(tab);
    _arb_vec_clear(co, 3 * NMAX);
    arb_clear(u);
    arb_clear(x);
    arb_clear(tail);
    arb_clear(bound);
    for (i = 0; i < 7; i++)
        arb_clear(ab[i]);
    orb_emit_jac_clear(J);
    orb_emit_consts_clear(K);
    return bad;
}
