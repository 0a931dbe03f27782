/* b-emit.c: the C code of orbital emit (double) against the same state
   through GSL's gsl_sf_elljac_e (u = w t in double, the same formulas in
   double): nanoseconds per call and the worst error in ulp of max_t
   |y_i| against the Arb reference orb_timesol_state, over 1000 periods.
   Both files are compiled here with cc -O2; GSL (libgsl-dev, bench only)
   is skipped with a message when it does not link. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "branch_find.h"
#include "emit.h"

#define NTIMES 2000

static char dir[64];

/* the timing driver, linked with either file */
static const char * driver =
"#define _POSIX_C_SOURCE 200809L\n"
"#include <stdio.h>\n#include <stdlib.h>\n#include <time.h>\n"
"int solution_state(double t, double y[6]);\n"
"int main(int argc, char ** argv)\n{\n"
"    double T = strtod(argv[1], NULL), y[6], acc = 0, best = 1e30, *ts;\n"
"    long i, n = 100000, r;\n    struct timespec a, b;\n"
"    unsigned long long x = 12345;\n    (void) argc;\n"
"    ts = malloc(n * sizeof(double));\n"
"    for (i = 0; i < n; i++)\n    {\n"
"        x = x * 6364136223846793005ULL + 1442695040888963407ULL;\n"
"        ts[i] = 1000 * T * (double) (x >> 11) * 0x1p-53;\n    }\n"
"    for (r = 0; r < 30; r++)\n    {\n"
"        double ns;\n"
"        clock_gettime(CLOCK_MONOTONIC, &a);\n"
"        for (i = 0; i < n; i++)\n        {\n"
"            solution_state(ts[i], y);\n"
"            acc += y[0] + y[3] + y[5];\n        }\n"
"        clock_gettime(CLOCK_MONOTONIC, &b);\n"
"        ns = ((b.tv_sec - a.tv_sec) * 1e9 + (b.tv_nsec - a.tv_nsec)) / n;\n"
"        best = ns < best ? ns : best;\n    }\n"
"    printf(\"%.1f %g\\n\", best, acc);\n    free(ts);\n    return 0;\n}\n";

static double mid(const arb_t x)
{
    return arf_get_d(arb_midref(x), ARF_RND_NEAR);
}

/* The state through GSL: the formulas of the emitted file, in double. */
static void write_gsl(const char * path, const orb_timesol_t ts)
{
    orb_emit_consts_t k;
    FILE * fp = fopen(path, "w");
    int i, j;
    static const char * const nm[3] = { "sn", "cn", "dn" };
    orb_emit_consts_init(k);
    orb_emit_consts_set(k, ts, 256);
    fprintf(fp, "#include <math.h>\n#include <stdio.h>\n#include <stdlib.h>\n"
            "#include <string.h>\n#include <gsl/gsl_sf_elljac.h>\n"
            "int solution_state(double t, double y[6]);\n"
            "int solution_state(double t, double y[6])\n{\n"
            "    double sn, cn, dn, z, id, g1, g2, v, N, ps;\n"
            "    gsl_sf_elljac_e(%.17g * t, %.17g, &sn, &cn, &dn);\n",
            mid(ts->w), mid(ts->m));
    if (ts->kind == ORB_TS_CN)
        fprintf(fp, "    z = 1.0 - cn;\n    id = 1.0 / (%.17g - %.17g * z);\n"
                "    g1 = %.17g - %.17g * z * id;\n", mid(k->D0), mid(k->b1),
                mid(k->g0), mid(k->E));
    else
        fprintf(fp, "    z = sn * sn;\n    id = 1.0 / (%.17g + %.17g * z);\n"
                "    g1 = %.17g + %.17g * z * id;\n", mid(k->D0), mid(k->b1),
                mid(k->g0), mid(k->E));
    fprintf(fp, "    g2 = %.17g * id", mid(k->kap));
    for (i = 0; i < 3; i++)
        for (j = 0; j < ts->e2[i]; j++)
            fprintf(fp, " * %s", nm[i]);
    fprintf(fp, ";\n    v = %.17g * id", mid(k->rho));
    for (i = 0; i < 3; i++)
        for (j = 0; j < ts->e3[i]; j++)
            fprintf(fp, " * %s", nm[i]);
    fprintf(fp, ";\n    N = %.17g + g1 * (%.17g + %.17g * g1 + %.17g * g2)"
            " + %.17g * g2 + %.17g * v;\n"
            "    ps = N / (%.17g + %.17g * g1 * g1);\n"
            "    y[0] = g1;\n    y[1] = g2;\n    y[2] = %.17g;\n"
            "    y[3] = ps * g1;\n    y[4] = ps * g2;\n"
            "    y[5] = ps * y[2] + v;\n    (void) dn;\n    return 0;\n}\n"
            "#ifdef SOLUTION_MAIN\nint main(void)\n{\n"
            "    char line[128];\n    double y[6], t;\n"
            "    while (fgets(line, sizeof(line), stdin) != NULL)\n    {\n"
            "        t = strtod(line, NULL);\n        solution_state(t, y);\n"
            "        printf(\"%%.17g %%.17g %%.17g %%.17g %%.17g %%.17g"
            " %%.17g\\n\", t, y[0], y[1], y[2], y[3], y[4], y[5]);\n"
            "    }\n    return 0;\n}\n#endif\n", mid(k->n0), mid(k->n1),
            mid(k->n11), mid(k->n12), mid(k->n2), mid(k->nw), mid(k->d0),
            mid(k->d11), mid(k->c));
    fclose(fp);
    orb_emit_consts_clear(k);
}

/* Runs "exe -" on the times t; returns the worst error over the six
   components in ulp of max_t |y_i|, or -1 if it did not run. */
static double accuracy(const char * exe, const orb_timesol_t ts,
                       const double * t)
{
    char tin[128], tout[128], cmd[512];
    arb_ptr ref = _arb_vec_init(6 * NTIMES);
    double mx[6] = { 0 }, worst = 0, y[7];
    arb_t tt, x;
    FILE * fp, * fo = NULL;
    long i, k;
    arb_init(tt);
    arb_init(x);
    snprintf(tin, sizeof(tin), "%s.in", dir);
    snprintf(tout, sizeof(tout), "%s.out", dir);
    fp = fopen(tin, "w");
    for (i = 0; i < NTIMES; i++)
        fprintf(fp, "%a\n", t[i]);
    fclose(fp);
    snprintf(cmd, sizeof(cmd), "%s - < %s > %s", exe, tin, tout);
    if (system(cmd) != 0 || (fo = fopen(tout, "r")) == NULL)
        worst = -1;
    for (i = 0; worst >= 0 && i < NTIMES; i++)
    {
        arb_set_d(tt, t[i]);
        orb_timesol_state(ref + 6 * i, ts, tt, 256);
        for (k = 0; k < 6; k++)
            mx[k] = FLINT_MAX(mx[k], fabs(mid(ref + 6 * i + k)));
    }
    for (i = 0; worst >= 0 && i < NTIMES; i++)
    {
        if (fscanf(fo, "%lf %lf %lf %lf %lf %lf %lf", y, y + 1, y + 2,
                   y + 3, y + 4, y + 5, y + 6) != 7)
        {
            worst = -1;
            break;
        }
        for (k = 0; k < 6 && mx[k] > 0; k++)
        {
            arb_set_d(x, y[k + 1]);
            arb_sub(x, x, ref + 6 * i + k, 256);
            worst = FLINT_MAX(worst, fabs(mid(x))
                              / ldexp(1.0, ilogb(mx[k]) - 52));
        }
    }
    if (fo != NULL)
        fclose(fo);
    remove(tin);
    remove(tout);
    _arb_vec_clear(ref, 6 * NTIMES);
    arb_clear(tt);
    arb_clear(x);
    return worst;
}

/* Compiles src with the driver into exe; returns 0 on success. */
static int build(const char * exe, const char * src, const char * libs)
{
    char cmd[800];
    snprintf(cmd, sizeof(cmd), "cc -std=c99 -O2 %s %s.drv.c -o %s %s"
             " 2>/dev/null", src, dir, exe, libs);
    return system(cmd) != 0;
}

/* Runs the timing program exe; returns ns per call, or 1e30. */
static double timing(const char * exe, double T)
{
    char cmd[800], out[128];
    double ns = 1e30;
    FILE * fp;
    snprintf(out, sizeof(out), "%s.ns", dir);
    snprintf(cmd, sizeof(cmd), "%s %.17g > %s", exe, T, out);
    if (system(cmd) == 0 && (fp = fopen(out, "r")) != NULL)
    {
        if (fscanf(fp, "%lf", &ns) != 1)
            ns = 1e30;
        fclose(fp);
    }
    remove(out);
    return ns;
}

/* Benchmarks the point base,h=H of the A = B branch; prints lines
   "name.tag value".  Returns 0, or 1 if the emitted code did not run. */
static int point(const char * h, const char * tag, const orb_model_t m,
                 const orb_derived_t d, const orb_branch_t b)
{
    orb_cert_t c;
    orb_timesol_t ts;
    orb_emit_info_t info;
    char set[256], cert[128], src[128], gsl[128], exe[128], cmd[800],
         tim_e[128], tim_g[128];
    double t[2][NTIMES], T, ns_e = 1e30, ns_g = 1e30, ulp_e[2], ulp_g[2];
    fmpq * vals = _fmpq_vec_init(d->sys->nvars + 1);
    int * given = calloc(d->sys->nvars + 1, sizeof(int)), have_gsl, k;
    unsigned long long x = 20261214ULL;
    long i;

    snprintf(set, sizeof(set), "K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,"
             "J13=0,J23=0,J33=1/3,f=1/2,h=%s", h);
    snprintf(cert, sizeof(cert), "%s.json", dir);
    snprintf(src, sizeof(src), "%s.c", dir);
    snprintf(gsl, sizeof(gsl), "%s-gsl.c", dir);
    snprintf(exe, sizeof(exe), "%s.exe", dir);
    snprintf(tim_e, sizeof(tim_e), "%s.te", dir);
    snprintf(tim_g, sizeof(tim_g), "%s.tg", dir);
    orb_cert_init(c);
    c->in.branch = "4bcc03c18ef06ea0";
    c->in.fix = "A=1,B=1,C=17/10";
    c->in.ansatz = "gamma3 = 1/3";
    c->in.set = set;
    c->in.digits = 30;
    orb_branch_values(vals, given, set, d->sys, b, "bench");
    orb_cert_point(c, b, d, vals, "bench");
    orb_certify(c, m, d, b);
    orb_cert_write(c, cert);
    orb_cert_clear(c);
    _fmpq_vec_clear(vals, d->sys->nvars + 1);
    free(given);
    orb_timesol_init(ts);
    orb_emit_info_init(info);
    if (orb_emit_load(ts, info, cert, ORB_EMIT_DOUBLE)
        || orb_emit_write(src, ORB_EMIT_DOUBLE, ts, info))
        return 1;
    T = mid(ts->T) * ts->state_period;
    for (i = 0; i < NTIMES; i++)
    {
        x = x * 6364136223846793005ULL + 1442695040888963407ULL;
        t[0][i] = T * (double) (x >> 11) * 0x1p-53;
        t[1][i] = 1000 * t[0][i];
    }
    write_gsl(gsl, ts);
    /* the two timed in turn, three times each, the best kept (the
       machine may be shared) */
    have_gsl = build(tim_g, gsl, "-lgsl -lgslcblas -lm") == 0;
    for (i = 0; i < 3 && build(tim_e, src, "-lm") == 0; i++)
    {
        ns_e = FLINT_MIN(ns_e, timing(tim_e, T));
        if (have_gsl)
            ns_g = FLINT_MIN(ns_g, timing(tim_g, T));
    }
    snprintf(cmd, sizeof(cmd), "cc -std=c99 -O2 -DSOLUTION_MAIN %s -o %s -lm",
             src, exe);
    for (k = 0; k < 2; k++)
        ulp_e[k] = system(cmd) == 0 ? accuracy(exe, ts, t[k]) : -1;
    snprintf(cmd, sizeof(cmd), "cc -std=c99 -O2 -DSOLUTION_MAIN %s -o %s"
             " -lgsl -lgslcblas -lm 2>/dev/null", gsl, exe);
    for (k = 0; k < 2; k++)
        ulp_g[k] = have_gsl && system(cmd) == 0 ? accuracy(exe, ts, t[k])
                                                : -1;
    printf("emit: point h=%s of the A = B branch (kind %s, m = %.4g), cc"
           " -O2, %d random times\n", h, ts->kind == ORB_TS_CN ? "CN" : "SN2",
           mid(ts->m), NTIMES);
    printf("emit_ns.%s %.1f\nemit_ulp_1T.%s %.2f\nemit_ulp_1000T.%s %.2f\n",
           tag, ns_e, tag, ulp_e[0], tag, ulp_e[1]);
    if (have_gsl)
        printf("gsl_ns.%s %.1f\ngsl_ulp_1T.%s %.3g\ngsl_ulp_1000T.%s %.3g\n",
               tag, ns_g, tag, ulp_g[0], tag, ulp_g[1]);
    else
        printf("gsl: libgsl-dev not found (skipped; apt-get install"
               " libgsl-dev)\n");
    remove(cert);
    remove(src);
    remove(gsl);
    remove(exe);
    remove(tim_e);
    remove(tim_g);
    orb_emit_info_clear(info);
    orb_timesol_clear(ts);
    return !(ns_e < 1e30 && ulp_e[1] >= 0);
}

int main(void)
{
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b;
    char drv[128];
    FILE * fp;
    int bad;

    snprintf(dir, sizeof(dir), "/tmp/b-emit-%ld", (long) getpid());
    if (orb_branch_find(m, d, res, &b, NULL, "A=1,B=1,C=17/10",
                        "gamma3 = 1/3", "4bcc03c18ef06ea0", "bench"))
        return 1;
    snprintf(drv, sizeof(drv), "%s.drv.c", dir);
    fp = fopen(drv, "w");
    fputs(driver, fp);
    fclose(fp);
    bad = point("2", "cn", m, d, b);
    bad |= point("1/2", "sn2", m, d, b);
    printf("ulp: the worst component error in ulp of max_t |y_i|, against"
           " orb_timesol_state\n");
    remove(drv);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    return bad;
}
