/* emit_mpfr.c: the MPFR emitter (emit.h, doc/emit.md).

   The emitted kernel: theta series in the nome q = exp(-pi K'/K) with the
   powers q^(n(n+1)) and q^(n^2) stored as decimal strings, zeta = pi u /
   (2K) on [0, pi/4],
     sn = Csn S1/T4, cn = Ccn S2/T4, dn = Cdn T3/T4,
     S1 = sum (-1)^n q^(n(n+1)) sin((2n+1) zeta),
     S2 = sum q^(n(n+1)) cos((2n+1) zeta),
     T3, T4 = 1 + 2 sum (+-1)^n q^(n^2) cos(2 n zeta),
   Csn = theta3/S2, Ccn = theta4/S2, Cdn = theta4/theta3 at 0.  The
   reduction is the double emitter's, in MPFR at the working precision
   plus the bits of t/T.  On gamma3^2 = P, v stands for W = v/(gamma2
   gamma3) and gamma3 = kap3 J4/den (C_KAP3; emit.h, orb_emit_consts_t). */
#include <math.h>
#include <stdlib.h>
#include "emit.h"

#define NCONST 30          /* 26 on the circle: no C_C1, C_NW1, C_Q1;
                              29 on a plane: no C_KAP3 */

static const char * const cname[NCONST] = {
    "C_W", "C_4K", "C_2K", "C_K", "C_K2", "C_KP", "C_PI2K", "C_T", "C_SN",
    "C_CN", "C_DN", "C_G0", "C_E", "C_D0", "C_B1", "C_KAP", "C_RHO", "C_C",
    "C_N0", "C_N1", "C_N2", "C_N11", "C_N12", "C_NW", "C_Q0", "C_Q11",
    "C_C1", "C_NW1", "C_Q1", "C_KAP3" };

static void put_str(FILE * fp, const arb_t x, slong digits, int last)
{
    char * s = arb_get_str(x, digits, ARB_STR_NO_RADIUS);
    fprintf(fp, "    \"%s\"%s\n", s, last ? "" : ",");
    flint_free(s);
}

static const char * const kernel_text =
"static void sol_setup(void)\n"
"{\n"
"    int i;\n"
"    if (sol_ready)\n"
"        return;\n"
"    for (i = 0; i < C_NCONST; i++)\n"
"    {\n"
"        mpfr_init2(sol_c[i], SOL_CPREC);\n"
"        mpfr_set_str(sol_c[i], sol_cstr[i], 10, MPFR_RNDN);\n"
"    }\n"
"    for (i = 0; i < SOL_NTH; i++)\n"
"    {\n"
"        mpfr_init2(sol_a[i], SOL_WPREC);\n"
"        mpfr_init2(sol_b[i], SOL_WPREC);\n"
"        mpfr_set_str(sol_a[i], sol_astr[i], 10, MPFR_RNDN);\n"
"        mpfr_set_str(sol_b[i], sol_bstr[i], 10, MPFR_RNDN);\n"
"    }\n"
"    sol_ready = 1;\n"
"}\n"
"\n"
"/* Frees the constants (set up again by the next call). */\n"
"void solution_mpfr_free(void)\n"
"{\n"
"    int i;\n"
"    if (!sol_ready)\n"
"        return;\n"
"    for (i = 0; i < C_NCONST; i++)\n"
"        mpfr_clear(sol_c[i]);\n"
"    for (i = 0; i < SOL_NTH; i++)\n"
"    {\n"
"        mpfr_clear(sol_a[i]);\n"
"        mpfr_clear(sol_b[i]);\n"
"    }\n"
"    sol_ready = 0;\n"
"}\n"
"\n"
"/* sn, cn, dn at x in [0, K/2] by the theta series */\n"
"static void sol_kernel(mpfr_t s, mpfr_t c, mpfr_t d, const mpfr_t x)\n"
"{\n"
"    mpfr_t z, c1, s1, C, S, w, a1, a2, a3, a4;\n"
"    int n;\n"
"    mpfr_inits2(SOL_WPREC, z, c1, s1, C, S, w, a1, a2, a3, a4,\n"
"                (mpfr_ptr) 0);\n"
"    mpfr_mul(z, x, sol_c[C_PI2K], MPFR_RNDN);\n"
"    mpfr_sin_cos(s1, c1, z, MPFR_RNDN);\n"
"    mpfr_set(C, c1, MPFR_RNDN);\n"
"    mpfr_set(S, s1, MPFR_RNDN);\n"
"    mpfr_set_ui(a1, 0, MPFR_RNDN);\n"
"    mpfr_set_ui(a2, 0, MPFR_RNDN);\n"
"    mpfr_set_ui(a3, 0, MPFR_RNDN);\n"
"    mpfr_set_ui(a4, 0, MPFR_RNDN);\n"
"    for (n = 0; n < SOL_NTH; n++)\n"
"    {\n"
"        /* (C, S) = (cos, sin)((2n + 1) z) */\n"
"        mpfr_mul(w, sol_a[n], S, MPFR_RNDN);\n"
"        if (n % 2)\n"
"            mpfr_sub(a1, a1, w, MPFR_RNDN);\n"
"        else\n"
"            mpfr_add(a1, a1, w, MPFR_RNDN);\n"
"        mpfr_mul(w, sol_a[n], C, MPFR_RNDN);\n"
"        mpfr_add(a2, a2, w, MPFR_RNDN);\n"
"        mpfr_fmms(w, C, c1, S, s1, MPFR_RNDN);\n"
"        mpfr_fmma(S, S, c1, C, s1, MPFR_RNDN);\n"
"        mpfr_set(C, w, MPFR_RNDN);\n"
"        /* (C, S) at (2n + 2) z: the term n + 1 of T3, T4 */\n"
"        mpfr_mul(w, sol_b[n], C, MPFR_RNDN);\n"
"        mpfr_add(a3, a3, w, MPFR_RNDN);\n"
"        if (n % 2)\n"
"            mpfr_add(a4, a4, w, MPFR_RNDN);\n"
"        else\n"
"            mpfr_sub(a4, a4, w, MPFR_RNDN);\n"
"        mpfr_fmms(w, C, c1, S, s1, MPFR_RNDN);\n"
"        mpfr_fmma(S, S, c1, C, s1, MPFR_RNDN);\n"
"        mpfr_set(C, w, MPFR_RNDN);\n"
"    }\n"
"    mpfr_mul_2ui(a3, a3, 1, MPFR_RNDN);\n"
"    mpfr_add_ui(a3, a3, 1, MPFR_RNDN);\n"
"    mpfr_mul_2ui(a4, a4, 1, MPFR_RNDN);\n"
"    mpfr_add_ui(a4, a4, 1, MPFR_RNDN);\n"
"    mpfr_mul(s, a1, sol_c[C_SN], MPFR_RNDN);\n"
"    mpfr_div(s, s, a4, MPFR_RNDN);\n"
"    mpfr_mul(c, a2, sol_c[C_CN], MPFR_RNDN);\n"
"    mpfr_div(c, c, a4, MPFR_RNDN);\n"
"    mpfr_mul(d, a3, sol_c[C_DN], MPFR_RNDN);\n"
"    mpfr_div(d, d, a4, MPFR_RNDN);\n"
"    mpfr_clears(z, c1, s1, C, S, w, a1, a2, a3, a4, (mpfr_ptr) 0);\n"
"}\n"
"\n"
"/* Sets y[0..5] (initialised by the caller, any precisions) to gamma1,\n"
"   gamma2, gamma3, p, q, r at time t, each rounded to its precision from\n"
"   a value within 10^-SOL_DIGITS of the largest magnitude of that\n"
"   component.  Returns 0, or 1 (y NaN) when t is not finite.  Not\n"
"   thread-safe on the first call (the constants are set up then). */\n"
"int solution_state_mpfr(mpfr_t y[6], const mpfr_t t)\n"
"{\n"
"    mpfr_t u, r, x, sn, cn, dn, a, id, g1, g2, v, N, D;\n"
"    long e;\n"
"    int i, neg = 0, flip = 0;\n"
"    if (!mpfr_number_p(t))\n"
"    {\n"
"        for (i = 0; i < 6; i++)\n"
"            mpfr_set_nan(y[i]);\n"
"        return 1;\n"
"    }\n"
"    sol_setup();\n"
"    /* u = w t to the working precision plus the bits of t/(4K/w) */\n"
"    e = mpfr_zero_p(t) ? 0 : (long) mpfr_get_exp(t)\n"
"        + mpfr_get_exp(sol_c[C_W]) - mpfr_get_exp(sol_c[C_4K]) + 2;\n"
"    if (e < 0)\n"
"        e = 0;\n"
"    mpfr_inits2(SOL_WPREC + e, u, r, (mpfr_ptr) 0);\n"
"    mpfr_inits2(SOL_WPREC, x, sn, cn, dn, a, id, g1, g2, v, N, D,\n"
"                (mpfr_ptr) 0);\n"
"    mpfr_mul(u, sol_c[C_W], t, MPFR_RNDN);\n"
"    mpfr_remainder(r, u, sol_c[C_4K], MPFR_RNDN);\n"
"    if (mpfr_sgn(r) < 0)\n"
"    {\n"
"        mpfr_neg(r, r, MPFR_RNDN);\n"
"        neg = 1;\n"
"    }\n"
"    if (mpfr_cmp(r, sol_c[C_K]) > 0)\n"
"    {\n"
"        mpfr_sub(r, sol_c[C_2K], r, MPFR_RNDN);\n"
"        flip = 1;\n"
"    }\n"
"    if (mpfr_cmp(r, sol_c[C_K2]) > 0)\n"
"    {\n"
"        /* v = K - u: sn u = cn v/dn v, cn u = k' sn v/dn v,\n"
"           dn u = k'/dn v */\n"
"        mpfr_sub(x, sol_c[C_K], r, MPFR_RNDN);\n"
"        sol_kernel(g1, g2, v, x);\n"
"        mpfr_ui_div(id, 1, v, MPFR_RNDN);\n"
"        mpfr_mul(sn, g2, id, MPFR_RNDN);\n"
"        mpfr_mul(cn, g1, id, MPFR_RNDN);\n"
"        mpfr_mul(cn, cn, sol_c[C_KP], MPFR_RNDN);\n"
"        mpfr_mul(dn, id, sol_c[C_KP], MPFR_RNDN);\n"
"    }\n"
"    else\n"
"    {\n"
"        mpfr_set(x, r, MPFR_RNDN);\n"
"        sol_kernel(sn, cn, dn, x);\n"
"    }\n"
"    if (neg)\n"
"        mpfr_neg(sn, sn, MPFR_RNDN);\n"
"    if (flip)\n"
"        mpfr_neg(cn, cn, MPFR_RNDN);\n";

/* "mpfr_mul(X, X, sn, ...); ..." for the exponents e */
static void put_monomial(FILE * fp, const char * X, const int e[3])
{
    static const char * const nm[3] = { "sn", "cn", "dn" };
    int i, k;
    for (i = 0; i < 3; i++)
        for (k = 0; k < e[i]; k++)
            fprintf(fp, "    mpfr_mul(%s, %s, %s, MPFR_RNDN);\n", X, X,
                    nm[i]);
}

int orb_emit_mpfr(FILE * fp, const orb_timesol_t ts,
                  const orb_emit_info_t info, char * why, size_t len)
{
    slong P = info->prec, wprec, cprec, digits, nth, n, i, loss;
    slong ncon = ts->square ? NCONST : ts->curve ? NCONST - 1
                                                 : NCONST - 4;
    int cn = ts->kind == ORB_TS_CN;
    orb_emit_jac_t J;
    orb_emit_consts_t K;
    arb_t x, q, q4, y;
    arb_struct c[NCONST];
    char acc[400];
    slong jp;
    int bad = 1;

    orb_emit_consts_init(K);
    arb_init(x);
    arb_init(q);
    arb_init(q4);
    arb_init(y);
    for (i = 0; i < NCONST; i++)
        arb_init(c + i);
    jp = ts->prec;
    orb_emit_jac_init(J, ts->m, jp);
    orb_emit_consts_set(K, ts, jp);
    if (orb_emit_sq_check(ts, why, len))
        goto done;
    /* bits lost to the division by T4 >= theta4(0) and in the sums */
    arb_get_abs_lbound_arf(arb_midref(x), acb_realref(J->t4), 30);
    loss = 2 * FLINT_MAX(0, -arf_abs_bound_lt_2exp_si(arb_midref(x)) + 1);
    wprec = P + 48 + loss;
    cprec = wprec + 64;
    digits = (slong) (cprec * 0.30103) + 10;
    if (arb_is_zero(ts->m))
        nth = 1;                /* q = 0: sin, cos, 1 */
    else
    {
        /* q = exp(-pi K'/K), q4 = q^(1/4) */
        arb_const_pi(x, jp);
        arb_mul(x, x, acb_imagref(J->tau), jp);
        arb_neg(x, x);
        arb_exp(q, x, jp);
        arb_mul_2exp_si(x, x, -2);
        arb_exp(q4, x, jp);
        /* terms while q^(n^2) >= 2^-(wprec + 8) */
        arb_log_ui(x, 2, jp);
        arb_mul_si(x, x, -(wprec + 8), jp);
        arb_log(y, q, jp);
        arb_div(x, x, y, jp);
        nth = (slong) ceil(sqrt(arf_get_d(arb_midref(x), ARF_RND_UP))) + 2;
    }
    arb_set(c + 0, ts->w);
    arb_mul_2exp_si(c + 1, ts->K, 2);
    arb_mul_2exp_si(c + 2, ts->K, 1);
    arb_set(c + 3, ts->K);
    arb_mul_2exp_si(c + 4, ts->K, -1);
    arb_set(c + 5, J->kp);
    arb_const_pi(c + 6, jp);
    arb_div(c + 6, c + 6, c + 2, jp);
    arb_set(c + 7, ts->T);
    /* Csn = 2 q^(1/4) theta3/theta2, Ccn = 2 q^(1/4) theta4/theta2,
       Cdn = theta4/theta3, at 0 */
    if (arb_is_zero(ts->m))
    {
        arb_one(c + 8);         /* the limits at q = 0 */
        arb_one(c + 9);
        arb_one(c + 10);
    }
    else
    {
        arb_mul_2exp_si(x, q4, 1);
        arb_div(y, x, acb_realref(J->t2), jp);
        arb_mul(c + 8, y, acb_realref(J->t3), jp);
        arb_mul(c + 9, y, acb_realref(J->t4), jp);
        arb_div(c + 10, acb_realref(J->t4), acb_realref(J->t3), jp);
    }
    arb_set(c + 11, K->g0);
    arb_set(c + 12, K->E);
    arb_set(c + 13, K->D0);
    arb_set(c + 14, K->b1);
    arb_set(c + 15, K->kap);
    arb_set(c + 16, K->rho);
    arb_set(c + 17, K->c);
    arb_set(c + 18, K->n0);
    arb_set(c + 19, K->n1);
    arb_set(c + 20, K->n2);
    arb_set(c + 21, K->n11);
    arb_set(c + 22, K->n12);
    arb_set(c + 23, K->nw);
    arb_set(c + 24, K->d0);
    arb_set(c + 25, K->d11);
    arb_set(c + 26, K->c1);
    arb_set(c + 27, K->nw1);
    arb_set(c + 28, K->d1);
    arb_set(c + 29, K->kap3);
    for (i = 0; i < ncon; i++)
        if (!arb_is_zero(c + i) && orb_emit_rel_bits(c + i) < cprec)
        {
            snprintf(why, len, "the constant %s is known to %ld bits, the"
                     " MPFR file needs %ld", cname[i],
                     (long) orb_emit_rel_bits(c + i), (long) cprec);
            goto done;
        }
    snprintf(acc, sizeof(acc), "each component within 10^-%ld of the"
             " largest magnitude it\n    reaches, for |t| <= 2^48 T"
             " (working precision %ld bits, constants to\n    %ld bits);"
             " checked by tests/t-emit.c against the Arb reference.",
             (long) info->digits, (long) wprec, (long) cprec);
    orb_emit_header(fp, ts, info, "MPFR", acc);
    fprintf(fp, "#include <stdio.h>\n#include <stdlib.h>\n#include <string.h>"
            "\n#include <mpfr.h>\n\n"
            "int solution_state_mpfr(mpfr_t y[6], const mpfr_t t);\n"
            "void solution_mpfr_free(void);\n\n"
            "#define SOL_PREC %ld      /* the certificate's bits */\n"
            "#define SOL_DIGITS %ld    /* its digits */\n"
            "#define SOL_WPREC %ld     /* working precision */\n"
            "#define SOL_CPREC %ld     /* the stored constants */\n"
            "#define SOL_NTH %ld       /* theta terms */\n\nenum\n{\n",
            (long) P, (long) info->digits, (long) wprec, (long) cprec,
            (long) nth);
    for (i = 0; i < ncon; i++)
        fprintf(fp, "    %s,\n", cname[i]);
    fprintf(fp, "    C_NCONST\n};\n\n/* w, 4K, 2K, K, K/2, k', pi/(2K), T,"
            " Csn, Ccn, Cdn; gamma1 = g0 + e (Z -\n   Z0)/den, den = d0 + b1"
            " (Z - Z0), kap, rho, c; psidot = N/D, N = n0 + g1 (n1\n   +"
            " n11 g1 + n12 g2) + n2 g2 + nw v/gamma2, D = q0 + q11 g1^2"
            " */\n%sstatic const char * const sol_cstr[C_NCONST] = {\n",
            ts->square ? "/* on gamma3^2 = p0 + p1 g1: gamma3 = kap3 J4/den,"
            " v stands for W = v/(gamma2\n   gamma3) (rho = rho4), N has"
            " (nw + nw1 g1) W, D = q0 + q1 g1 + q11 g1^2,\n   c1 = p1/2: p"
            " = psidot g1 - c1 W, r = (psidot + W) gamma3 */\n"
            : ts->curve ? "/* on the curve: gamma3 = c + c1 g1, N has nw1 g1"
            " v/gamma2 too, D = q0 + q1\n   g1 + q11 g1^2 */\n" : "");
    for (i = 0; i < ncon; i++)
        put_str(fp, c + i, digits, i + 1 == ncon);
    fprintf(fp, "};\n\n/* q^(n (n + 1)), n = 0, 1, ... */\n"
            "static const char * const sol_astr[SOL_NTH] = {\n");
    for (n = 0; n < nth; n++)
    {
        arb_pow_ui(x, q, n * (n + 1), jp);
        put_str(fp, x, digits, n + 1 == nth);
    }
    fprintf(fp, "};\n\n/* q^(n^2), n = 1, 2, ... */\n"
            "static const char * const sol_bstr[SOL_NTH] = {\n");
    for (n = 1; n <= nth; n++)
    {
        arb_pow_ui(x, q, n * n, jp);
        put_str(fp, x, digits, n == nth);
    }
    fprintf(fp, "};\n\nstatic mpfr_t sol_c[C_NCONST], sol_a[SOL_NTH],"
            " sol_b[SOL_NTH];\nstatic int sol_ready = 0;\n\n%s",
            kernel_text);
    if (cn)
        fprintf(fp, "    /* Z = cn, Z - Z0 = -(1 - cn) */\n"
                "    mpfr_ui_sub(a, 1, cn, MPFR_RNDN);\n"
                "    mpfr_mul(id, sol_c[C_B1], a, MPFR_RNDN);\n"
                "    mpfr_sub(id, sol_c[C_D0], id, MPFR_RNDN);\n"
                "    mpfr_ui_div(id, 1, id, MPFR_RNDN);\n"
                "    mpfr_mul(g1, sol_c[C_E], a, MPFR_RNDN);\n"
                "    mpfr_mul(g1, g1, id, MPFR_RNDN);\n"
                "    mpfr_sub(g1, sol_c[C_G0], g1, MPFR_RNDN);\n");
    else
        fprintf(fp, "    /* Z = sn^2, Z0 = 0 */\n"
                "    mpfr_sqr(a, sn, MPFR_RNDN);\n"
                "    mpfr_mul(id, sol_c[C_B1], a, MPFR_RNDN);\n"
                "    mpfr_add(id, sol_c[C_D0], id, MPFR_RNDN);\n"
                "    mpfr_ui_div(id, 1, id, MPFR_RNDN);\n"
                "    mpfr_mul(g1, sol_c[C_E], a, MPFR_RNDN);\n"
                "    mpfr_mul(g1, g1, id, MPFR_RNDN);\n"
                "    mpfr_add(g1, sol_c[C_G0], g1, MPFR_RNDN);\n");
    fprintf(fp, "    mpfr_mul(g2, sol_c[C_KAP], id, MPFR_RNDN);\n");
    put_monomial(fp, "g2", ts->e2);
    fprintf(fp, "    mpfr_mul(v, sol_c[C_RHO], id, MPFR_RNDN);\n");
    put_monomial(fp, "v", ts->square ? ts->e5 : ts->e3);
    fprintf(fp,
"    /* N = n0 + g1 (n1 + n11 g1 + n12 g2) + n2 g2 + nw v */\n"
"    mpfr_fmma(N, sol_c[C_N11], g1, sol_c[C_N12], g2, MPFR_RNDN);\n"
"    mpfr_add(N, N, sol_c[C_N1], MPFR_RNDN);\n"
"    mpfr_mul(N, N, g1, MPFR_RNDN);\n"
"    mpfr_fmma(a, sol_c[C_N2], g2, sol_c[C_NW], v, MPFR_RNDN);\n"
"    mpfr_add(N, N, a, MPFR_RNDN);\n"
"    mpfr_add(N, N, sol_c[C_N0], MPFR_RNDN);\n");
    if (ts->curve)
        fprintf(fp, "    mpfr_mul(a, sol_c[C_NW1], g1, MPFR_RNDN);\n"
                "    mpfr_fma(N, a, v, N, MPFR_RNDN);\n");
    fprintf(fp,
"    mpfr_sqr(D, g1, MPFR_RNDN);\n"
"    mpfr_mul(D, D, sol_c[C_Q11], MPFR_RNDN);\n");
    if (ts->curve)
        fprintf(fp, "    mpfr_fma(D, sol_c[C_Q1], g1, D, MPFR_RNDN);\n");
    fprintf(fp,
"    mpfr_add(D, D, sol_c[C_Q0], MPFR_RNDN);\n"
"    mpfr_div(N, N, D, MPFR_RNDN);              /* psidot */\n"
"    mpfr_set(y[0], g1, MPFR_RNDN);\n"
"    mpfr_set(y[1], g2, MPFR_RNDN);\n");
    if (ts->square)
    {
        fprintf(fp, "    /* gamma3 = kap3 J4 id, omega = psidot gamma + (-c1"
                " W, 0, gamma3 W), W = v */\n"
                "    mpfr_mul(a, sol_c[C_KAP3], id, MPFR_RNDN);\n");
        put_monomial(fp, "a", ts->e4);
        fprintf(fp, "    mpfr_set(y[2], a, MPFR_RNDN);\n"
                "    mpfr_fmms(y[3], N, g1, sol_c[C_C1], v, MPFR_RNDN);\n"
                "    mpfr_mul(y[4], N, g2, MPFR_RNDN);\n"
                "    mpfr_add(N, N, v, MPFR_RNDN);\n"
                "    mpfr_mul(y[5], N, a, MPFR_RNDN);\n");
    }
    else if (ts->curve)
        fprintf(fp, "    /* gamma3 = c + c1 g1, omega = psidot gamma + (-c1,"
                " 0, 1) v/gamma2 */\n"
                "    mpfr_fma(a, sol_c[C_C1], g1, sol_c[C_C], MPFR_RNDN);\n"
                "    mpfr_set(y[2], a, MPFR_RNDN);\n"
                "    mpfr_fmms(y[3], N, g1, sol_c[C_C1], v, MPFR_RNDN);\n"
                "    mpfr_mul(y[4], N, g2, MPFR_RNDN);\n"
                "    mpfr_fma(y[5], N, a, v, MPFR_RNDN);\n");
    else
        fprintf(fp, "    mpfr_set(y[2], sol_c[C_C], MPFR_RNDN);\n"
                "    mpfr_mul(y[3], N, g1, MPFR_RNDN);\n"
                "    mpfr_mul(y[4], N, g2, MPFR_RNDN);\n"
                "    mpfr_fma(y[5], N, sol_c[C_C], v, MPFR_RNDN);\n");
    fprintf(fp,
"    mpfr_clears(u, r, x, sn, cn, dn, a, id, g1, g2, v, N, D,\n"
"                (mpfr_ptr) 0);\n"
"    return 0;\n"
"}\n\n"
);
    fprintf(fp, orb_emit_mpfr_main, (long) ts->state_period);
    bad = 0;
done:
    for (i = 0; i < NCONST; i++)
        arb_clear(c + i);
    arb_clear(x);
    arb_clear(q);
    arb_clear(q4);
    arb_clear(y);
    orb_emit_jac_clear(J);
    orb_emit_consts_clear(K);
    return bad;
}
