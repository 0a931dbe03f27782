/* b-certify.c: orbital certify of one point of the A = B branch at 50
   and 1000 digits (derive and solve excluded). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "branch_find.h"
#include "certify.h"

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

int main(void)
{
    static const slong digs[2] = { 50, 1000 };
    const char * set = "K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,J23=0,"
                       "J33=1/3,f=1/2,h=2";
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b;
    int k, s, ok = 1;
    if (orb_branch_find(m, d, res, &b, NULL, "A=1,B=1,C=17/10",
                        "gamma3 = 1/3", "4bcc03c18ef06ea0", "bench"))
        return 1;
    for (k = 0; k < 2; k++)
    {
        orb_cert_t c;
        fmpq * vals = _fmpq_vec_init(d->sys->nvars + 1);
        int * given = calloc(d->sys->nvars + 1, sizeof(int));
        double t0;
        orb_cert_init(c);
        c->in.digits = digs[k];
        orb_branch_values(vals, given, set, d->sys, b, "bench");
        orb_cert_point(c, b, d, vals, "bench");
        t0 = now_ms();
        orb_certify(c, m, d, b);
        for (s = 0; s < ORB_CERT_NSTMT; s++)
            ok &= c->st[s].status == ORB_CERT_PROVEN;
        printf("certify, %4ld digits (%ld bits): %8.1f ms\n",
               (long) digs[k], (long) c->prec, now_ms() - t0);
        orb_cert_clear(c);
        /* statements 4 and 5 alone (roots, modulus, K(m), period): the
           part bench/peer_mpmath.py repeats; the quartic goes to the file
           named by ORBITAL_BENCH_QUARTIC for it */
        {
            const char * qf = getenv("ORBITAL_BENCH_QUARTIC");
            double t1, best = 1e300;
            int rep;
            for (rep = 0; rep < 5; rep++)
            {
                orb_cert_init(c);
                c->in.digits = digs[k];
                orb_cert_point(c, b, d, vals, "bench");
                c->prec = orb_cert_prec(digs[k]);
                t1 = now_ms();
                orb_cert_stmt_motion(c, d);     /* runs statement 5 too */
                t1 = now_ms() - t1;
                best = t1 < best ? t1 : best;
                if (rep == 0 && qf != NULL && c->motion)
                {
                    FILE * fp = fopen(qf, k ? "a" : "w");
                    if (fp != NULL)
                    {
                        fprintf(fp, "%ld ", (long) digs[k]);
                        fmpq_poly_fprint(fp, c->Gnum);
                        fprintf(fp, " | ");
                        fmpq_poly_fprint(fp, c->Gden);
                        fprintf(fp, " | %ld\n", (long) c->ia);
                        fclose(fp);
                    }
                }
                if (rep == 0)
                    for (s = 0; s < c->st[4].nballs; s++)
                        if (strcmp(c->st[4].balls[s].name, "T") == 0)
                        {
                            char * str = arb_get_str(c->st[4].balls[s].ball,
                                                     20, 0);
                            printf("  T = %s\n", str);
                            flint_free(str);
                        }
                orb_cert_clear(c);
            }
            printf("period_%ld_ms %.3f\n", (long) digs[k], best);
        }
        _fmpq_vec_clear(vals, d->sys->nvars + 1);
        free(given);
    }
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    printf("b-certify: %s\n", ok ? "all statements proven" : "NOT all proven");
    return !ok;
}
