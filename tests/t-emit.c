/* t-emit.c: orbital emit's C code against the Arb reference
   orb_timesol_state.  For certified points of the A = B branch (kind CN,
   m = 0.0036; kind SN2, m = 0.096 and 0.35) and for the pure Jacobi
   solution (gamma1, gamma2, r) = (cn, sn, dn) at m = 1e-3, 0.5, 0.9,
   0.999, 1e-9, 1 - 1e-6 (and the CN point at 300 digits, MPFR): each
   emitted file is compiled with cc -std=c99 -Wall -Wextra -Werror
   -pedantic and run on 2000 random times over 1000 periods (seed
   printed), the turning points, times near 1000 T and near 2^30 T, and
   every component must lie within 8 ulp of the largest magnitude it
   reaches; the MPFR file within 10^-digits of it.  The same for the
   certificates on planes gamma3 = c0 + c1*gamma1 of t-timesol-curve
   (the great circle of the heavy gyrostat, G cubic, the root at infinity
   before and after the motion; the fluid model's circle point, G
   quartic; the plane 1/4 + gamma1/5 of the heavy gyrostat with A = B =
   C = 1, G quadratic, m = 0), and for a closed form put together by hand
   on gamma3 = 1/10 + gamma1/5 with gamma1dot^2 = -(1 - gamma1^2 -
   gamma3^2)(gamma1 - 2)(gamma1 + 3) (four real roots, c1 != 0) and the
   system of the great circle (not a motion of (1): the emitted formulas
   against the reference's, with gamma2^2 = 1 - gamma1^2 - gamma3^2).
   On the orbit gamma3^2 = P: the Bobylev-Steklov certificates of
   t-timesol-curve (gamma3^2 = -gamma1/2, G cubic, gamma3 = kap3 cn/den
   with den constant; its mirror gamma3^2 = gamma1/2, gamma3 = kap3 sn
   dn/den with den = [13] dn^2). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "branch_find.h"
#include "emit.h"
#include "jacobi.h"
#include "testcertrun.h"

#define NRAND 2000
#define NT (NRAND + 64)

static const char * base = "K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,"
                           "J23=0,J33=1/3,f=1/2";
static char dir[64];
static unsigned long long rng;

static double rand_unit(void)
{
    rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double) (rng >> 11) * 0x1p-53;
}

static void path_of(char * p, size_t n, const char * tag, const char * ext)
{
    snprintf(p, n, "%s-%s%s", dir, tag, ext);
}

/* Certifies the point base,h=H at the digits into the certificate path. */
static void certify(const char * path, const char * h, slong digits,
                    const orb_model_t m, const orb_derived_t d,
                    const orb_branch_t b)
{
    orb_cert_t c;
    fmpq * vals = _fmpq_vec_init(d->sys->nvars + 1);
    int * given = calloc(d->sys->nvars + 1, sizeof(int));
    char set[256];
    snprintf(set, sizeof(set), "%s,h=%s", base, h);
    orb_cert_init(c);
    c->in.branch = "4bcc03c18ef06ea0";
    c->in.fix = "A=1,B=1,C=17/10";
    c->in.ansatz = "gamma3 = 1/3";
    c->in.set = set;
    c->in.digits = digits;
    TEST_ASSERT(orb_branch_values(vals, given, set, d->sys, b, "t") == 0
                && orb_cert_point(c, b, d, vals, "t") == 0, "point %s", set);
    orb_certify(c, m, d, b);
    TEST_ASSERT(orb_cert_write(c, path) == 0, "write %s", path);
    orb_cert_clear(c);
    _fmpq_vec_clear(vals, d->sys->nvars + 1);
    free(given);
}

/* The times: turning points, near 1000 T and 2^30 T, random. */
static void times(double * t, const orb_timesol_t ts)
{
    double T = arf_get_d(arb_midref(ts->T), ARF_RND_NEAR), P;
    int i;
    P = T * ts->state_period;
    for (i = 0; i < 16; i++)
        t[i] = i * T / 4;                       /* turning points */
    for (i = 0; i < 16; i++)
        t[16 + i] = (4000 + i) * T / 4;         /* near 1000 T */
    for (i = 0; i < 16; i++)
        t[32 + i] = -(i + 1) * T / 3;
    for (i = 0; i < 16; i++)
        t[48 + i] = ldexp(T, 30) * (1 + i * 1e-3) + i * T / 7;
    for (i = 0; i < NRAND; i++)
        t[64 + i] = 1000 * P * rand_unit();
}

static int run(const char * cmd)
{
    int rc = system(cmd);
    if (rc != 0)
        fprintf(stderr, "command failed (%d): %s\n", rc, cmd);
    return rc;
}

/* 1 while the motions checked have a component that vanishes identically
   only through cancellation in the emitted formula (psidot = 0 on the
   one-way Bobylev-Steklov motions, so omega2 = psidot gamma2): such a
   component must be within 8 units of the largest component of omega
   (ulp in double, relative in mpfr) instead of exactly 0. */
static int zero_by_cancellation = 0;

/* Emits ts (kind), compiles, runs it on the times; sets worst[6] to the
   errors in ulp of max |y_i| (double) or relative to max |y_i| (mpfr). */
static void check(double * worst, const orb_timesol_t ts,
                  const orb_emit_info_t info, const char * tag, int kind)
{
    char src[256], exe[256], tin[256], tout[256], cmd[1400];
    const char * cc = getenv("CC") ? getenv("CC") : "cc";
    double * t = malloc(NT * sizeof(double)), mx[6] = { 0 };
    int zero[6] = { 1, 1, 1, 1, 1, 1 };
    arb_ptr ref = _arb_vec_init(6 * NT);
    arb_t tt, x;
    FILE * fp;
    slong i, k, n = kind == ORB_EMIT_MPFR ? 200 : NT;
    slong rp = FLINT_MAX(256, info->prec + 64);   /* the reference's bits */
    arb_init(tt);
    arb_init(x);
    path_of(src, sizeof(src), tag, ".c");
    path_of(exe, sizeof(exe), tag, ".exe");
    path_of(tin, sizeof(tin), tag, ".in");
    path_of(tout, sizeof(tout), tag, ".out");
    TEST_ASSERT(orb_emit_write(src, kind, ts, info) == 0, "emit %s", tag);
    snprintf(cmd, sizeof(cmd), "%s -std=c99 -Wall -Wextra -Werror -pedantic"
             " -O2 -DSOLUTION_MAIN %s -o %s %s", cc, src, exe,
             kind == ORB_EMIT_MPFR ? "-lmpfr -lgmp -lm" : "-lm");
    TEST_ASSERT(run(cmd) == 0, "%s: the emitted file does not compile", tag);
    times(t, ts);
    if (kind == ORB_EMIT_MPFR)      /* the special times and 136 random */
        memmove(t + 64, t + NT - (n - 64), (n - 64) * sizeof(double));
    fp = fopen(tin, "w");
    for (i = 0; i < n; i++)
        fprintf(fp, "%a\n", t[i]);
    fclose(fp);
    snprintf(cmd, sizeof(cmd), "%s - < %s > %s", exe, tin, tout);
    TEST_ASSERT(run(cmd) == 0, "%s: the emitted program failed", tag);
    for (i = 0; i < n; i++)
    {
        arb_set_d(tt, t[i]);
        orb_timesol_state(ref + 6 * i, ts, tt, rp);
        for (k = 0; k < 6; k++)
        {
            mx[k] = FLINT_MAX(mx[k], fabs(arf_get_d(arb_midref(ref + 6 * i
                                            + k), ARF_RND_NEAR)));
            /* identically 0: every ball contains 0 and is below 2^-200
               (the reference may reach 0 through cancellation only) */
            arb_get_abs_ubound_arf(arb_midref(x), ref + 6 * i + k, 53);
            zero[k] &= arb_contains_zero(ref + 6 * i + k)
                       && arf_cmpabs_2exp_si(arb_midref(x), -200) < 0;
        }
    }
    fp = fopen(tout, "r");
    TEST_ASSERT(fp != NULL, "%s: no output", tag);
    for (k = 0; k < 6; k++)
        worst[k] = 0;
    for (i = 0; i < n; i++)
    {
        char s[7][400];
        TEST_ASSERT(fscanf(fp, "%399s %399s %399s %399s %399s %399s %399s",
                           s[0], s[1], s[2], s[3], s[4], s[5], s[6]) == 7,
                    "%s: output line %ld", tag, (long) i + 1);
        for (k = 0; k < 6; k++)
        {
            double e, unit;
            TEST_ASSERT(arb_set_str(x, s[k + 1], rp) == 0, "%s: '%s'",
                        tag, s[k + 1]);
            if (zero[k] && zero_by_cancellation && k >= 3)
            {
                double big = FLINT_MAX(mx[3], FLINT_MAX(mx[4], mx[5]));
                double u = kind == ORB_EMIT_MPFR ? big
                           : ldexp(1.0, ilogb(big) - 52);
                e = fabs(arf_get_d(arb_midref(x), ARF_RND_NEAR));
                TEST_ASSERT(e <= 8 * u, "%s: component %ld is %g, not 0",
                            tag, (long) k, e);
                continue;
            }
            if (zero[k])
            {
                TEST_ASSERT(arb_is_zero(x), "%s: component %ld is not 0",
                            tag, (long) k);
                continue;
            }
            arb_sub(x, x, ref + 6 * i + k, rp);
            e = fabs(arf_get_d(arb_midref(x), ARF_RND_NEAR));
            unit = mx[k] == 0 ? 1 : kind == ORB_EMIT_MPFR ? mx[k]
                   : ldexp(1.0, ilogb(mx[k]) - 52);
            if (mx[k] == 0)
                TEST_ASSERT(e == 0, "%s: component %ld is not 0", tag,
                            (long) k);
            if (e / unit > worst[k])
                worst[k] = e / unit;
            if ((kind == ORB_EMIT_DOUBLE && e > 8 * unit)
                || (kind == ORB_EMIT_MPFR
                    && e > pow(10, -(double) info->digits) * unit))
                TEST_FAIL("%s: t = %a, component %ld: %s, the reference is"
                          " %s (error %.3g, max %.17g)", tag, t[i], (long) k,
                          s[k + 1], arb_get_str(ref + 6 * i + k, 40, 0), e,
                          mx[k]);
        }
    }
    fclose(fp);
    remove(src);
    remove(exe);
    remove(tin);
    remove(tout);
    _arb_vec_clear(ref, 6 * NT);
    arb_clear(tt);
    arb_clear(x);
    free(t);
}

static void report(const char * tag, const char * what, const double * w)
{
    printf("  %-26s %-6s worst: g1 %6.3g  g2 %6.3g  g3 %6.3g  p %6.3g"
           "  q %6.3g  r %6.3g\n", tag, what, w[0], w[1], w[2], w[3], w[4],
           w[5]);
}

/* ts: the pure Jacobi motion gamma1 = cn, gamma2 = sn, r = dn (kind CN,
   c = 0, I = (1, 1, 1), l = 0, f = 0) at parameter m, u = t. */
static void jacobi_ts(orb_timesol_t ts, orb_emit_info_t info, const char * m)
{
    slong prec = 400;
    orb_timesol_init(ts);
    orb_emit_info_init(info);
    info->path = malloc(32);
    strcpy(info->path, "(the pure Jacobi motion)");
    info->digits = 30;
    info->prec = 129;
    ts->kind = ORB_TS_CN;
    ts->prec = prec;
    arb_set_str(ts->m, m, prec);
    orb_jacobi_k(ts->K, ts->m, prec);
    arb_mul_2exp_si(ts->T, ts->K, 2);
    arb_one(ts->w);
    arb_one(ts->a1);
    arb_one(ts->b0);
    arb_one(ts->kap);
    arb_one(ts->rho);
    arb_one(ts->g_hi);
    arb_neg(ts->g_lo, ts->g_hi);
    ts->e2[0] = 1;
    ts->e3[2] = 1;
    ts->state_period = 1;
}

/* Replaces the closed form of ts (its system kept) by the sn^2 form on
   gamma3 = 1/10 + gamma1/5 with G = -r (x - 2)(x + 3), r = 1 - x^2 -
   gamma3^2 = (99 - 4 x - 104 x^2)/100, the motion between the roots of
   r; checked by orb_timesol_finish (G, the sphere, Poisson). */
static void c1_by_hand(orb_timesol_t ts)
{
    slong prec = ts->prec;
    arb_ptr p = _arb_vec_init(4), rr = p + 1;
    arb_t lead, s;
    fmpq_poly_t G, den, f;
    char why[256];
    fmpq_set_si(ts->c, 1, 10);
    fmpq_set_si(ts->c1, 1, 5);
    arb_init(lead);
    arb_init(s);
    fmpq_poly_init(G);
    fmpq_poly_init(den);
    fmpq_poly_init(f);
    /* the roots of 104 x^2 + 4 x - 99: (-4 -+ sqrt(16 + 416 99))/208 */
    arb_set_ui(s, 16 + 416 * 99);
    arb_sqrt(s, s, prec);
    arb_set_si(p + 1, -4);
    arb_sub(p + 1, p + 1, s, prec);
    arb_div_ui(p + 1, p + 1, 208, prec);
    arb_set_si(p + 2, -4);
    arb_add(p + 2, p + 2, s, prec);
    arb_div_ui(p + 2, p + 2, 208, prec);
    arb_set_si(p + 0, -3);
    arb_set_si(p + 3, 2);
    arb_set_si(lead, 104);
    arb_div_ui(lead, lead, 100, prec);
    TEST_ASSERT(orb_timesol_set_sn2(ts, p, NULL, lead, rr, lead, prec, why,
                                    sizeof(why)), "by hand: %s", why);
    fmpq_poly_set_str(G, "3  99/100 -1/25 -26/25");
    fmpq_poly_set_str(f, "3  -6 1 1");
    fmpq_poly_mul(G, G, f);
    fmpq_poly_neg(G, G);
    fmpq_poly_set_si(den, 1);
    TEST_ASSERT(orb_timesol_finish(ts, G, den, prec, why, sizeof(why)),
                "by hand: %s", why);
    _arb_vec_clear(p, 4);
    arb_clear(lead);
    arb_clear(s);
    fmpq_poly_clear(G);
    fmpq_poly_clear(den);
    fmpq_poly_clear(f);
}

/* Loads the certificate cert for the double and the MPFR file, with
   the expected kind and curve (curve 2: on a curve, with c1_by_hand put
   in), and checks and reports both under what; returns 2. */
static int check_cert(const char * cert, const char * what, int kind_want,
                      int curve)
{
    orb_timesol_t ts;
    orb_emit_info_t info;
    char tag[64];
    double w[6];
    int kind;
    for (kind = ORB_EMIT_DOUBLE; kind <= ORB_EMIT_MPFR; kind++)
    {
        orb_timesol_init(ts);
        orb_emit_info_init(info);
        TEST_ASSERT(orb_emit_load(ts, info, cert, kind) == 0, "load %s",
                    cert);
        if (curve == 2)
            c1_by_hand(ts);
        TEST_ASSERT(ts->kind == kind_want && ts->curve == (curve > 0),
                    "%s: kind %d, curve %d", what, ts->kind, ts->curve);
        snprintf(tag, sizeof(tag), "%s %s m=%.3g", what,
                 ts->kind == ORB_TS_CN ? "CN" : "SN2",
                 arf_get_d(arb_midref(ts->m), ARF_RND_NEAR));
        check(w, ts, info, kind ? "mpfr" : "double", kind);
        report(tag, kind ? "mpfr" : "double", w);
        orb_emit_info_clear(info);
        orb_timesol_clear(ts);
    }
    return 2;
}

int main(void)
{
    static const char * const hs[3] = { "2", "1/4", "1/2" };
    static const char * const ms[6] = { "0.001", "0.5", "0.9", "0.999",
                                        "1e-9", "0.999999" };
    static const int kinds[3] = { ORB_TS_CN, ORB_TS_SN2, ORB_TS_SN2 };
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b;
    orb_timesol_t ts;
    orb_emit_info_t info;
    char cert[256], tag[64];
    double w[6];
    int i, checks = 0;

    rng = test_seed("t-emit");
    snprintf(dir, sizeof(dir), "/tmp/t-emit-%ld", (long) getpid());
    TEST_ASSERT(orb_branch_find(m, d, res, &b, NULL, "A=1,B=1,C=17/10",
                                "gamma3 = 1/3", "4bcc03c18ef06ea0", "t")
                == 0, "branch not found");
    printf("t-emit: errors in ulp of max_t |y_i| (double), relative to"
           " max_t |y_i| (mpfr)\n");
    for (i = 0; i < 3; i++)
    {
        snprintf(tag, sizeof(tag), "cert%d", i);
        path_of(cert, sizeof(cert), tag, ".json");
        certify(cert, hs[i], 30, m, d, b);
        snprintf(tag, sizeof(tag), "h=%s", hs[i]);
        checks += check_cert(cert, tag, kinds[i], 0);
        remove(cert);
    }
    /* certificates on planes */
    for (i = 0; i < 5; i++)
    {
        static const char * const pset[4] = {
            "s1=1/3,s2=0,k3=1/7,h=2", "s1=-1/3,s2=0,k3=1/7,h=0",
            "s1=458528797/2642581422,h=2", "s3=-1/2,k3=1/3,c0=1/4,c1=1/5" };
        static const char * const fluid = "A=1,B=1,C=17/10,K11=1/2,K13=1/3,"
            "K23=0,K33=1/5,J11=1/7,J13=0,J23=0,J33=1/3,k1=4030/21429";
        cert_run_struct r;
        int j = i < 4 ? i : 0;
        if (j < 2)
            test_certify_run(&r, "data/models/heavy-gyrostat.model",
                             "A=1,B=1,C=17/10", "gamma3 = c0 + c1*gamma1",
                             "fb1a962589a1d3a7", pset[j], NULL);
        else if (j == 2)
            test_certify_run(&r, NULL, fluid, "gamma3 = c0 + c1*gamma1",
                             "419b61e3a6a6a648", pset[j], NULL);
        else
            test_certify_run(&r, "data/models/heavy-gyrostat.model",
                             "A=1,B=1,C=1", "gamma3 = c0 + c1*gamma1",
                             "8754135cb9cd5298", pset[j], NULL);
        snprintf(tag, sizeof(tag), "plane%d", i);
        path_of(cert, sizeof(cert), tag, ".json");
        TEST_ASSERT(orb_cert_write(r.c, cert) == 0, "write %s", cert);
        test_cert_release(&r);
        checks += check_cert(cert, i == 4 ? "c1=1/5 by hand" : j < 2
                             ? "plane, cubic" : j == 2 ? "plane, quartic"
                             : "plane, quadratic", j == 2 ? ORB_TS_CN
                             : ORB_TS_SN2, 1 + (i == 4));
        remove(cert);
    }
    /* gamma3^2 = P: the Bobylev-Steklov motion (G cubic, gamma3 = kap3
       cn/den, den constant) and its mirror image (gamma3 = kap3 sn dn/den,
       den = [13] dn^2) */
    for (i = 0; i < 2; i++)
    {
        cert_run_struct r;
        test_certify_run(&r, "data/models/heavy-gyrostat.model",
                         "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0",
                         "gamma3^2 = a0 + a1*gamma1", "c09f51a529d7fb2b",
                         i ? "s1=-1,a1=1/2" : "s1=1,a1=-1/2", NULL);
        path_of(cert, sizeof(cert), "sq", ".json");
        TEST_ASSERT(orb_cert_write(r.c, cert) == 0, "write %s", cert);
        test_cert_release(&r);
        checks += check_cert(cert, i ? "gamma3^2 = gamma1/2"
                             : "gamma3^2 = -gamma1/2", ORB_TS_SN2, 1);
        remove(cert);
    }
    /* motions one way (certify --circulating): Bobylev-Steklov with a0 !=
       0, gamma3 > 0 throughout, and with f reversed gamma3 < 0; Lagrange's
       precession, sign(gamma2 gamma1dot) = 1 and -1 */
    for (i = 0; i < 4; i++)
    {
        static const char * const set[4] = {
            "f=1,a0=1/2,a1=1/4", "f=-1,a0=1/2,a1=1/4",
            "k3=1/2,f=1,c=1/3,r0=1", "k3=1/2,f=1,c=1/3,r0=-1" };
        static const char * const tag[4] = {
            "one way, f = 1", "one way, f = -1", "Lagrange's precession",
            "Lagrange's precession, the other way" };
        cert_run_struct r;
        zero_by_cancellation = i < 2;
        test_certify_run_sys(&r, "data/models/heavy-gyrostat.model", i < 2
                             ? "A=2,B=3/2,C=1,k1=0,k2=0,k3=0,s2=0,s3=0"
                             : "A=1,B=1,C=17/10,s1=0,s2=0,k1=0,k2=0", i < 2
                             ? "gamma3^2 = a0 + a1*gamma1" : "gamma3 = c",
                             i < 2 ? "adca71928888333b" : "56b2e3d880d27690",
                             set[i], NULL, 1);
        path_of(cert, sizeof(cert), "oneway", ".json");
        TEST_ASSERT(orb_cert_write(r.c, cert) == 0, "write %s", cert);
        test_cert_release(&r);
        checks += check_cert(cert, tag[i], ORB_TS_SN2, 1);
        remove(cert);
    }
    zero_by_cancellation = 0;
    /* 300 digits, MPFR */
    path_of(cert, sizeof(cert), "cert300", ".json");
    certify(cert, hs[0], 300, m, d, b);
    orb_timesol_init(ts);
    orb_emit_info_init(info);
    TEST_ASSERT(orb_emit_load(ts, info, cert, ORB_EMIT_MPFR) == 0, "load %s",
                cert);
    check(w, ts, info, "mpfr", ORB_EMIT_MPFR);
    report("h=2 CN, 300 digits", "mpfr", w);
    checks++;
    orb_emit_info_clear(info);
    orb_timesol_clear(ts);
    remove(cert);
    for (i = 0; i < 6; i++)
    {
        int kind;
        for (kind = ORB_EMIT_DOUBLE; kind <= ORB_EMIT_MPFR; kind++)
        {
            jacobi_ts(ts, info, ms[i]);
            snprintf(tag, sizeof(tag), "cn, sn, dn at m=%s", ms[i]);
            check(w, ts, info, kind ? "mpfr" : "double", kind);
            report(tag, kind ? "mpfr" : "double", w);
            checks++;
            orb_emit_info_clear(info);
            orb_timesol_clear(ts);
        }
    }
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    printf("t-emit: %d emitted files within 8 ulp (double) and 10^-digits"
           " (mpfr, 30 and 300 digits)\n", checks);
    return 0;
}
