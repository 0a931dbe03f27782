/* t-certify-box.c: certify over a box of free values [lo,hi].  A narrow
   box around the point of the A = B branch is proven and rechecked; the
   box's balls contain the balls of random points inside it, certified
   one by one (two ways); [q,q] is the point q; a wide box and a box
   straddling a degenerate value are not proven; a degenerate point and
   a box whose midpoint is degenerate are refused on statement 3 (the
   gamma3 = 0 branch, K13 != 0); malformed intervals are refused; a
   tampered box certificate fails recheck; a box on which a relation's
   denominator may vanish leaves statement 2 not proven, and with it
   statements 4 and 5 (the gate). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "branch_find.h"
#include "certify.h"
#include "recheck.h"
#include "testutil.h"

typedef struct
{
    orb_model_struct * m;
    orb_derived_struct * d;
    orb_solve_result_struct * res;
    const orb_branch_struct * b;
    const char * fix, * ansatz, * id;
}
branch_t;

static void find_in(branch_t * B, const char * model, const char * fix,
                    const char * ansatz, const char * id)
{
    B->m = malloc(sizeof(orb_model_struct));
    B->d = malloc(sizeof(orb_derived_struct));
    B->res = malloc(sizeof(orb_solve_result_struct));
    B->fix = fix;
    B->ansatz = ansatz;
    B->id = id;
    TEST_ASSERT(orb_branch_find(B->m, B->d, B->res, &B->b, model, fix,
                                ansatz, id, "t") == 0, "branch %s not found",
                id);
}

/* find_in on the paper's model. */
static void find(branch_t * B, const char * fix, const char * ansatz,
                 const char * id)
{
    find_in(B, NULL, fix, ansatz, id);
}

static void unfind(branch_t * B)
{
    orb_solve_result_clear(B->res);
    orb_derived_clear(B->d);
    orb_model_clear(B->m);
    free(B->m);
    free(B->d);
    free(B->res);
}

/* Certifies set on B into c (initialised; clear it); returns the
   statuses in st (6 digits), or "bad" if the values are refused. */
static void run(orb_cert_t c, char * st, const branch_t * B,
                const char * set, slong prec)
{
    fmpq * vals = _fmpq_vec_init(B->d->sys->nvars + 1);
    int * given = calloc(B->d->sys->nvars + 1, sizeof(int));
    int k;
    orb_cert_init(c);
    c->in.branch = B->id;
    c->in.fix = B->fix;
    c->in.ansatz = B->ansatz;
    c->in.set = set;
    c->in.digits = 30;
    c->in.prec = prec;
    if (orb_cert_values(c, vals, given, set, B->d->sys, B->b, "t")
        || orb_cert_point(c, B->b, B->d, vals, "t"))
        strcpy(st, "bad");
    else
    {
        orb_certify(c, B->m, B->d, B->b);
        for (k = 0; k < ORB_CERT_NSTMT; k++)
            st[k] = '0' + c->st[k].status;
        st[ORB_CERT_NSTMT] = '\0';
    }
    _fmpq_vec_clear(vals, B->d->sys->nvars + 1);
    free(given);
}

/* Copies the file a to b changing the first line containing key: its
   text from "from" on gets to. */
static void tamper(const char * a, const char * b, const char * key,
                   const char * from, const char * to)
{
    FILE * in = fopen(a, "r"), * out = fopen(b, "w");
    char line[16384];
    int done = 0;
    TEST_ASSERT(in && out, "files");
    while (fgets(line, sizeof(line), in))
    {
        char * p;
        if (!done && strstr(line, key) && (p = strstr(line, from)) != NULL)
        {
            memcpy(p, to, strlen(to));
            done = 1;
        }
        fputs(line, out);
    }
    fclose(in);
    fclose(out);
    TEST_ASSERT(done, "nothing tampered for %s", key);
}

/* Copies the file a to b with the ball (mid, rad, arb) of the line
   containing key replaced by that of the line containing other: a
   consistent ball, but not the one recomputed. */
static void swap_ball(const char * a, const char * b, const char * key,
                      const char * other)
{
    FILE * in = fopen(a, "r"), * out;
    char line[16384], from[4096] = "";
    TEST_ASSERT(in, "file");
    while (fgets(line, sizeof(line), in))
        if (strstr(line, other) && strstr(line, "\"mid\""))
        {
            strcpy(from, strstr(line, "\"mid\""));
            *strrchr(from, '}') = '\0';
        }
    TEST_ASSERT(from[0], "no %s", other);
    rewind(in);
    out = fopen(b, "w");
    while (fgets(line, sizeof(line), in))
    {
        char * q = strstr(line, "\"mid\""), tail[64];
        if (strstr(line, key) && q != NULL)
        {
            strcpy(tail, strrchr(line, '}'));
            strcpy(q, from);
            strcat(q, tail);
        }
        fputs(line, out);
    }
    fclose(in);
    fclose(out);
}

static const char * rest = "K13=1/3,K23=0,K33=1/5,J11=1/7,J13=0,J23=0,"
                           "J33=1/3";

int main(void)
{
    static const char * const stat5[] = { "m", "K(m)", "T" };
    static const char * const bad[] =
    {
        "K11=[3/5,2/5]", "K11=[0.4,0.6", "K11=0.4,0.6]", "K11=[0.4]",
        "K11=[0.4;0.6]", "K11=[0.4,0.5,0.6]", "K11=[0.4,x]",
        "K11=[[0.4,0.6]]", "K11=[0.4,0.6]x", "K11=1[0.4,0.6]"
    };
    branch_t AB, Z;
    orb_cert_t c, p;
    char st[8], set[512], path[64], path2[64];
    flint_rand_t state;
    unsigned long seed = test_seed("t-certify-box");
    slong i, j, k;
    int checks = 0;

    find(&AB, "A=1,B=1,C=17/10", "gamma3 = 1/3", "4bcc03c18ef06ea0");
    snprintf(path, sizeof(path), "/tmp/t-certify-box-%ld.json",
             (long) getpid());
    snprintf(path2, sizeof(path2), "/tmp/t-certify-box-%ld-x.json",
             (long) getpid());

    /* a narrow box: proven, written, rechecked */
    snprintf(set, sizeof(set), "K11=[0.49,0.51],%s,f=1/2,h=2", rest);
    run(c, st, &AB, set, 0);
    TEST_ASSERT(strcmp(st, "000000") == 0 && c->box && c->box->n == 1,
                "narrow box: statuses %s", st);
    TEST_ASSERT(orb_cert_write(c, path) == 0, "write");
    orb_cert_clear(c);
    TEST_ASSERT(vfy_recheck_file(path, stdout) == 0, "recheck the box");
    checks += 2;
    /* tampered: an end of the box, then the period's ball */
    tamper(path, path2, "\"K11\": {\"lo\"", "\"hi\": \"51/100\"",
           "\"hi\": \"52/100\"");
    TEST_ASSERT(vfy_recheck_file(path2, stdout) == 1, "tampered box");
    swap_ball(path, path2, "\"name\": \"T\"", "\"name\": \"K(m)\"");
    TEST_ASSERT(vfy_recheck_file(path2, stdout) == 1, "T stated as K(m)");
    checks += 2;

    /* two ways: random points of a box in K11, f, h, each certified */
    snprintf(set, sizeof(set), "K11=[0.499,0.501],%s,f=[0.4995,0.5005],"
             "h=[1.998,2.002]", rest);
    run(c, st, &AB, set, 0);
    TEST_ASSERT(strcmp(st, "000000") == 0 && c->box->n == 3,
                "box of 3: statuses %s", st);
    flint_randinit(state);
    flint_randseed(state, seed, seed ^ 0x5deece66dUL);
    for (j = 0; j < 4; j++)
    {
        /* a point with each value lo + (hi - lo) u/2^20 */
        long u[3];
        for (k = 0; k < 3; k++)
            u[k] = (long) n_randint(state, (1UL << 20) + 1);
        snprintf(set, sizeof(set), "K11=%.12f,%s,f=%.12f,h=%.12f",
                 0.499 + 0.002 * u[0] / 1048576.0, rest,
                 0.4995 + 0.001 * u[1] / 1048576.0,
                 1.998 + 0.004 * u[2] / 1048576.0);
        run(p, st, &AB, set, 0);
        TEST_ASSERT(strcmp(st, "000000") == 0, "point %s: %s", set, st);
        for (k = 0; k < 3; k++)
        {
            const arb_struct * x = orb_cert_find_ball(p, 4, stat5[k]),
                             * y = orb_cert_find_ball(c, 4, stat5[k]);
            TEST_ASSERT(x && y && arb_contains(y, x), "point %s: the box's"
                        " %s does not contain the point's", set, stat5[k]);
        }
        for (i = 0; i < p->st[3].nballs && i < 2; i++)
            TEST_ASSERT(arb_contains(c->st[3].balls[i].ball,
                                     p->st[3].balls[i].ball), "point %s:"
                        " root %ld", set, (long) i + 1);
        for (i = 0; i < p->st[1].nballs; i++)
            TEST_ASSERT(arb_contains(c->st[1].balls[i].ball,
                                     p->st[1].balls[i].ball), "point %s:"
                        " equation %ld", set, (long) i + 1);
        orb_cert_clear(p);
        checks++;
    }
    flint_randclear(state);
    orb_cert_clear(c);

    /* [q,q] is the point q: the same statuses and balls (statement 6's
       residual balls may differ in rounding between two runs) */
    for (k = 0; k < 2; k++)
    {
        slong pr = k ? 40 : 0;
        char st2[8];
        snprintf(set, sizeof(set), "K11=[1/2,1/2],%s,f=[0.5,1/2],h=2",
                 rest);
        run(c, st, &AB, set, pr);
        snprintf(set, sizeof(set), "K11=1/2,%s,f=1/2,h=2", rest);
        run(p, st2, &AB, set, pr);
        TEST_ASSERT(c->box == NULL && strcmp(st, st2) == 0, "[q,q] %s, q"
                    " %s at prec %ld", st, st2, (long) pr);
        for (j = 0; j < 5; j++)
            for (i = 0; i < c->st[j].nballs; i++)
                TEST_ASSERT(arb_equal(c->st[j].balls[i].ball,
                                      p->st[j].balls[i].ball),
                            "[q,q]: statement %ld ball %ld", (long) j + 1,
                            (long) i);
        orb_cert_clear(c);
        orb_cert_clear(p);
        checks++;
    }

    /* too wide: never proven, and the reason says to split */
    snprintf(set, sizeof(set), "K11=[0.2,0.8],%s,f=1/2,h=2", rest);
    run(c, st, &AB, set, 0);
    TEST_ASSERT(st[4] == '2' && strstr(c->st[4].reason, "split the box"),
                "wide box: statuses %s, %s", st, c->st[4].reason);
    orb_cert_clear(c);
    checks++;

    /* malformed intervals */
    for (i = 0; i < (slong) (sizeof(bad) / sizeof(bad[0])); i++)
    {
        snprintf(set, sizeof(set), "%s,%s,f=1/2,h=2", bad[i], rest);
        run(c, st, &AB, set, 0);
        TEST_ASSERT(strcmp(st, "bad") == 0 && c->box == NULL, "'%s'"
                    " accepted", bad[i]);
        orb_cert_clear(c);
        checks++;
    }
    unfind(&AB);

    /* statement 3 on the gamma3 = 0 branch: K13 != 0 */
    find(&Z, "A=1,B=1,C=17/10", "gamma3 = 0", "3caf75c9d89a052a");
    {
        static const char * const k13[3] = { "0", "[-1/10,1/5]",
                                             "[-1/2,1/2]" };
        static const char st3[3] = { '1', '2', '1' };
        for (k = 0; k < 3; k++)
        {
            snprintf(set, sizeof(set), "K13=%s,s1=13/32,s2=-13/32,k3=1/4,"
                     "K23=-1/32,K33=-1/8,J11=-1/16,J12=31/32,J22=9/16,"
                     "J33=-27/32,f=-25/32,h=-1/16", k13[k]);
            run(c, st, &Z, set, 0);
            TEST_ASSERT(st[0] == '0' && st[1] == '0' && st[2] == st3[k]
                        && strstr(c->st[2].reason, "K13 != 0"),
                        "K13 = %s: statuses %s, %s", k13[k], st,
                        c->st[2].reason);
            orb_cert_clear(c);
            checks++;
        }
    }
    unfind(&Z);

    /* the gate: on the heavy gyrostat's branch with k3 = (...)/c, a box
       in c about 0 leaves statement 2 not proven (a denominator's ball
       contains 0), so statements 4 and 5 are not proven, for that reason;
       the box beside it proves statement 2 */
    find_in(&Z, "data/models/heavy-gyrostat.model", "A=1,B=1,C=17/10",
            "gamma3 = c", "5a01b8e1266e15b2");
    for (k = 0; k < 2; k++)
    {
        run(c, st, &Z, k ? "s3=1/2,f=1,c=[1/10,1/5]"
                         : "s3=1/2,f=1,c=[-1/10,1/5]", 0);
        printf("t-certify-box: c in %s: statuses %s; statement 4: %s\n",
               k ? "[1/10, 1/5]" : "[-1/10, 1/5]", st, c->st[3].reason);
        if (k == 0)
            TEST_ASSERT(st[0] == '0' && st[1] == '2' && st[3] == '2'
                        && st[4] == '2' && strstr(c->st[3].reason,
                        "statements 1 and 2") != NULL && strstr(
                        c->st[4].reason, "statements 1 and 2") != NULL,
                        "a box across c = 0: statuses %s, %s", st,
                        c->st[3].reason);
        else
            TEST_ASSERT(st[0] == '0' && st[1] == '0', "a box beside c = 0:"
                        " statuses %s", st);
        orb_cert_clear(c);
        checks++;
    }
    unfind(&Z);
    remove(path);
    remove(path2);
    printf("t-certify-box: %d checks pass (narrow box, recheck, tampering,"
           " points inside, [q,q], wide, malformed, statement 3, the gate"
           " of statements 4 and 5)\n", checks);
    return 0;
}
