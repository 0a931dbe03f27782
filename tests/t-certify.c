/* t-certify.c: certify and recheck of the genuine A = B branch: 30 and
   300 digits, a forced dependent and a perturbed free value refused on
   statement 2, too low a precision not proven, the certificate round trip
   and a tampered digit. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "branch_find.h"
#include "certify.h"
#include "recheck.h"
#include "testutil.h"

static const char * set = "K11=1/2,K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,"
                          "J23=0,J33=1/3,f=1/2,h=2";

/* Certifies at digits (prec 0: default); returns the statuses as a
   6-digit number string in st, writes the certificate to path if not
   NULL. */
static void run(char * st, const orb_model_t m, const orb_derived_t d,
                const orb_branch_t b, slong digits, slong prec,
                const char * force, const char * perturb, const char * path)
{
    orb_cert_t c;
    fmpq * vals = _fmpq_vec_init(d->sys->nvars + 1);
    int * given = calloc(d->sys->nvars + 1, sizeof(int));
    int k;
    orb_cert_init(c);
    c->in.branch = "4bcc03c18ef06ea0";
    c->in.fix = "A=1,B=1,C=17/10";
    c->in.ansatz = "gamma3 = 1/3";
    c->in.set = set;
    c->in.digits = digits;
    c->in.prec = prec;
    c->in.force = force;
    c->in.perturb = perturb;
    TEST_ASSERT(orb_branch_values(vals, given, set, d->sys, b, "t") == 0,
                "values");
    TEST_ASSERT(orb_cert_point(c, b, d, vals, "t") == 0, "point");
    orb_certify(c, m, d, b);
    /* A = B, 2D(U + h) even: the circle's own forms (off the branch,
       perturbed, gamma1dot^2 has degree 6: the plane's) */
    TEST_ASSERT(!c->circle_plane == (perturb == NULL), "the circle"
                " certified in the %s forms", c->circle_plane ? "plane's"
                : "circle's");
    for (k = 0; k < ORB_CERT_NSTMT; k++)
        st[k] = '0' + c->st[k].status;
    st[ORB_CERT_NSTMT] = '\0';
    if (path != NULL)
        TEST_ASSERT(orb_cert_write(c, path) == 0, "write %s", path);
    orb_cert_clear(c);
    _fmpq_vec_clear(vals, d->sys->nvars + 1);
    free(given);
}

int main(void)
{
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b;
    char st[8], path[64], path2[64], line[8192];
    FILE * in, * out;
    int checks = 0;

    TEST_ASSERT(orb_branch_find(m, d, res, &b, NULL, "A=1,B=1,C=17/10",
                                "gamma3 = 1/3", "4bcc03c18ef06ea0", "t")
                == 0, "branch not found");
    snprintf(path, sizeof(path), "/tmp/t-certify-%ld.json", (long) getpid());
    snprintf(path2, sizeof(path2), "/tmp/t-certify-%ld-x.json",
             (long) getpid());
    run(st, m, d, b, 30, 0, NULL, NULL, path);
    TEST_ASSERT(strcmp(st, "000000") == 0, "30 digits: statuses %s", st);
    TEST_ASSERT(vfy_recheck_file(path, stdout) == 0, "recheck 30");
    checks += 2;
    run(st, m, d, b, 300, 0, NULL, NULL, NULL);
    TEST_ASSERT(strcmp(st, "000000") == 0, "300 digits: statuses %s", st);
    run(st, m, d, b, 30, 0, "k3=1/3", NULL, NULL);
    TEST_ASSERT(st[1] == '1', "forced: statement 2 is %c", st[1]);
    run(st, m, d, b, 30, 0, NULL, "K11=1e-30", NULL);
    TEST_ASSERT(st[1] == '1', "perturbed: statement 2 is %c", st[1]);
    /* off the branch the circle need not be invariant: no motion claimed */
    TEST_ASSERT(st[3] == '0' + ORB_CERT_NOTPROVEN
                && st[4] == '0' + ORB_CERT_NOTPROVEN
                && st[5] != '0' + ORB_CERT_PROVEN,
                "perturbed: statuses %s", st);
    run(st, m, d, b, 30, 40, NULL, NULL, NULL);
    TEST_ASSERT(strchr(st, '0' + ORB_CERT_NOTPROVEN) != NULL
                && st[4] != '0', "low precision: statuses %s", st);
    checks += 4;
    /* one digit of T changed */
    in = fopen(path, "r");
    out = fopen(path2, "w");
    TEST_ASSERT(in && out, "files");
    while (fgets(line, sizeof(line), in))
    {
        char * p;
        if (strstr(line, "\"name\": \"T\"")
            && (p = strstr(line, "\"mid\": \"3.15")) != NULL)
            p[11] = '6';
        fputs(line, out);
    }
    fclose(in);
    fclose(out);
    TEST_ASSERT(vfy_recheck_file(path2, stdout) == 1, "tampered passes");
    checks++;
    remove(path);
    remove(path2);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    printf("t-certify: %d checks pass (30/300 digits, refusals, round"
           " trip, tampering)\n", checks);
    return 0;
}
