/* t-model.c: models from --set lists and files, and their errors. */
#include <string.h>
#include <unistd.h>
#include "orbital.h"
#include "testutil.h"

static char tmpdir[] = "/tmp/orbital-t-model-XXXXXX";

/* Writes text to a file in tmpdir and returns its path (static). */
static const char * write_file(const char * name, const char * text)
{
    static char path[256];
    FILE * fp;
    snprintf(path, sizeof(path), "%s/%s", tmpdir, name);
    fp = fopen(path, "w");
    TEST_ASSERT(fp != NULL, "cannot write %s", path);
    fputs(text, fp);
    fclose(fp);
    return path;
}

static void expect_file_error(const char * name, const char * text,
                              const char * expect)
{
    orb_model_t m;
    orb_err_t err;
    const char * path = write_file(name, text);
    char want[512];
    orb_model_init(m);
    TEST_ASSERT(orb_model_read_file(m, path, err) != 0, "%s accepted",
                name);
    snprintf(want, sizeof(want), "%s:%s", path, expect);
    TEST_ASSERT(strstr(err->msg, want) != NULL,
                "%s: message '%s' lacks '%s'", name, err->msg, want);
    /* the model is unchanged on error */
    TEST_ASSERT(strcmp(m->name, "fluid") == 0 && !m->known[ORB_P_A],
                "%s: model changed on error", name);
    orb_model_clear(m);
    unlink(path);
}

static void expect_set_error(const char * list, const char * expect)
{
    orb_model_t m;
    orb_err_t err;
    orb_model_init(m);
    TEST_ASSERT(orb_model_set_list(m, list, err) != 0, "'%s' accepted",
                list);
    TEST_ASSERT(strstr(err->msg, expect) != NULL,
                "'%s': message '%s' lacks '%s'", list, err->msg, expect);
    orb_model_clear(m);
}

int main(void)
{
    orb_model_t m, c;
    orb_err_t err;
    fmpq_t q;
    const char * path;
    int i;

    TEST_ASSERT(mkdtemp(tmpdir) != NULL, "mkdtemp");
    fmpq_init(q);

    /* --set lists */
    orb_model_init(m);
    TEST_ASSERT(orb_model_set_list(m, "A=1, C = 17/10,s3=0.25", err) == 0,
                "%s", err->msg);
    TEST_ASSERT(m->known[ORB_P_A] && m->known[ORB_P_C] && !m->known[ORB_P_B],
                "known flags");
    fmpq_set_si(q, 17, 10);
    TEST_ASSERT(fmpq_equal(m->value + ORB_P_C, q), "C value");
    fmpq_set_si(q, 1, 4);
    TEST_ASSERT(fmpq_equal(m->value + ORB_P_S3, q), "s3 value");
    orb_model_init(c);
    orb_model_set_copy(c, m);
    TEST_ASSERT(c->known[ORB_P_C] && fmpq_equal(c->value + ORB_P_S3, q)
                && strcmp(c->V, m->V) == 0, "copy");
    orb_model_clear(c);
    TEST_ASSERT(orb_model_validate(m, err) == 0, "default model: %s",
                err->msg);
    orb_model_clear(m);
    expect_set_error("A=1,Q=2", "column 5: unknown parameter 'Q'");
    expect_set_error("A", "column 1: expected NAME=VALUE");
    expect_set_error("A=1,B=1/0", "column 5: value of B, column 3: zero"
                     " denominator");
    expect_set_error("A=x", "expected a number");

    /* good files: the shipped models */
    orb_model_init(m);
    TEST_ASSERT(orb_model_read_file(m, "data/models/heavy-gyrostat.model",
                                    err) == 0, "%s", err->msg);
    TEST_ASSERT(strcmp(m->name, "heavy-gyrostat") == 0, "name");
    TEST_ASSERT(strcmp(m->l[2], "k3") == 0, "l3");
    TEST_ASSERT(orb_model_read_file(m, "data/models/lagrange-example.model",
                                    err) == 0, "%s", err->msg);
    fmpq_set_si(q, 1, 2);
    TEST_ASSERT(fmpq_equal(m->value + ORB_P_S3, q), "s3 = 0.5");
    TEST_ASSERT(orb_model_read_file(m, "data/models/fluid.model", err) == 0,
                "%s", err->msg);
    orb_model_clear(m);

    /* bad files name file, line and column */
    expect_file_error("a.model", "# c\nmodel = x\nC = 1/0\n",
                      "3:7: value of C, column 3: zero denominator");
    expect_file_error("b.model", "\n\n   A 1\n", "3:4: expected 'key = value'");
    expect_file_error("c.model", "Q = 1\n", "1:1: unknown key 'Q'");
    expect_file_error("d.model", "V = s1*gamma1 + * gamma2\n", "1:");
    /* declared parameters (params = ...) */
    expect_file_error("e.model", "V = q*gamma3\n", "1:5: V: parse error");
    expect_file_error("f.model", "params = q, s1\n", "1:13: 's1' is one of"
                      " the 24 parameters");
    expect_file_error("g.model", "params = q, q\n", "1:13: 'q' is declared"
                      " twice");
    expect_file_error("h.model", "params = q,\n", "1:12: expected a"
                      " parameter name");
    expect_file_error("i.model", "params = 2q\n", "1:10: '2q' is not a"
                      " name");
    expect_file_error("j.model", "params = gamma4\n", "1:10: 'gamma4' is"
                      " reserved");
    expect_file_error("k.model", "params = q\nq = 1/0\n", "2:7: value of q,"
                      " column 3: zero denominator");
    expect_file_error("l.model", "r = 1\nparams = r\n", "1:1: unknown key"
                      " 'r'");
    {
        vfy_system_t sys;
        orb_model_init(m);
        path = write_file("decl.model", "model = decl\nparams = a4, b\n"
                          "V = s3*gamma3 + a4*gamma3^4\nl1 = 0\nl2 = 0\n"
                          "l3 = b*gamma1\n"
                          "a4 = 1/3\n");
        TEST_ASSERT(orb_model_read_file(m, path, err) == 0, "%s", err->msg);
        TEST_ASSERT(orb_model_nparams(m) == ORB_NPARAMS + 2
                    && strcmp(orb_model_param_name(m, ORB_NPARAMS + 1), "b")
                    == 0 && orb_model_param_find(m, "a4") == ORB_NPARAMS
                    && orb_model_param_find(m, "s3") == ORB_P_S3
                    && orb_model_param_find(m, "a") < 0, "declared names");
        fmpq_set_si(q, 1, 3);
        TEST_ASSERT(m->known[ORB_NPARAMS]
                    && fmpq_equal(m->value + ORB_NPARAMS, q), "a4 = 1/3");
        TEST_ASSERT(orb_model_set_list(m, "A=1,B=1,C=2,s3=1/2,b=3/4", err)
                    == 0, "%s", err->msg);
        vfy_system_init(sys);
        TEST_ASSERT(orb_model_get_system(sys, m, err) == 0, "%s", err->msg);
        fmpq_set_si(q, 3, 4);
        TEST_ASSERT(fmpq_equal(&sys->L[2][0], q), "L31 = b");
        TEST_ASSERT(sys->nterms == 2, "V has %ld terms", (long) sys->nterms);
        vfy_system_clear(sys);
        orb_model_init(c);
        orb_model_set_copy(c, m);
        TEST_ASSERT(c->nextra == 2 && strcmp(c->extra[0], "a4") == 0
                    && c->known[ORB_NPARAMS + 1], "copy");
        m->known[ORB_NPARAMS + 1] = 0;
        vfy_system_init(sys);
        TEST_ASSERT(orb_model_get_system(sys, m, err) != 0
                    && strstr(err->msg, "value for parameter b") != NULL,
                    "b missing: %s", err->msg);
        vfy_system_clear(sys);
        orb_model_clear(c);
        orb_model_clear(m);
        unlink(path);
    }
    expect_file_error("e.model", "V = s1*gamma1 + x\n", "1:");
    expect_file_error("f.model", "V = 1/gamma1\n",
                      "1: V is not a polynomial");
    expect_file_error("g.model", "l2 = k2 + gamma1^2\n",
                      "1: l2 must be affine");
    expect_file_error("h.model", "model = a b\n", "1:10: model name");
    expect_file_error("i.model", " = 3\n", "1:2: missing key");
    expect_file_error("j.model", "V =\n", "1:5: empty expression");
    path = "/nonexistent/dir/x.model";
    orb_model_init(m);
    TEST_ASSERT(orb_model_read_file(m, path, err) != 0
                && strstr(err->msg, "cannot open") != NULL, "missing file");
    orb_model_clear(m);

    /* a numeric model gives the system (1) */
    {
        vfy_system_t sys;
        orb_model_init(m);
        TEST_ASSERT(orb_model_read_file(m, "data/models/fluid.model", err)
                    == 0, "%s", err->msg);
        vfy_system_init(sys);
        TEST_ASSERT(orb_model_get_system(sys, m, err) != 0
                    && strstr(err->msg, "value for A") != NULL,
                    "missing A: %s", err->msg);
        for (i = 0; i < ORB_P_F; i++)
            TEST_ASSERT(orb_model_set(m, orb_param_names[i],
                        i < 3 ? "3/2" : "1/3", err) == 0, "set");
        TEST_ASSERT(orb_model_get_system(sys, m, err) == 0, "%s", err->msg);
        fmpq_set_si(q, -1, 6);  /* L = -K/2 */
        TEST_ASSERT(fmpq_equal(&sys->L[1][2], q), "L23");
        fmpq_set_si(q, 1, 3);
        TEST_ASSERT(fmpq_equal(sys->k + 2, q), "k3");
        TEST_ASSERT(sys->nterms == 9, "V has %ld terms", (long) sys->nterms);
        vfy_system_clear(sys);
        orb_model_clear(m);
    }
    fmpq_clear(q);
    rmdir(tmpdir);
    printf("t-model: all cases pass\n");
    return 0;
}
