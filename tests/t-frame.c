/*
    t-frame.c: the frame key of a known file (known_frame*.c, doc/known.md).
    For every one of the 48 signed permutations of the axes: the equations
    of motion (1) of the fluid model, all 21 of its parameters symbolic,
    written in the source's axes and carried over by the law of
    orb_frame_param (omega, k, K, f times the determinant), are exactly the
    equations in the tool's axes, and so are the energy and the cyclic
    integral; the fluid and heavy-gyrostat models pass
    orb_frame_check_model, the quartic one does not.  For random frames
    (printed seed): the map of every parameter name followed by the map of
    the inverse frame is the identity, name by name and on an expression in
    all 24 names.
*/
#include <string.h>
#include "known.h"
#include "testutil.h"

/* Parses the frame written as text into fr (must succeed). */
static void frame_set(orb_frame_t fr, const char * text)
{
    orb_err_t err;
    size_t col;
    TEST_ASSERT(orb_frame_parse(fr, text, &col, err) == 0, "%s: %s", text,
                err->msg);
}

/* Writes the n-th of the 48 signed permutations (n in [0, 48)) as text. */
static void frame_text(char * buf, size_t len, int n)
{
    static const int perms[6][3] =
        { { 1, 2, 3 }, { 1, 3, 2 }, { 2, 1, 3 }, { 2, 3, 1 }, { 3, 1, 2 },
          { 3, 2, 1 } };
    const int * p = perms[n / 8];
    snprintf(buf, len, "%se%d, %se%d, %se%d", n & 1 ? "-" : "", p[0],
             n & 2 ? "-" : "", p[1], n & 4 ? "-" : "", p[2]);
}

static sym_expr parse(const char * text)
{
    sym_expr e = NULL;
    TEST_ASSERT(sym_parse(&e, text) == SYM_OK, "%s: %s", text,
                sym_last_error());
    return e;
}

/* c = a + b, consuming a and b. */
static sym_expr add(sym_expr a, sym_expr b)
{
    sym_expr c = NULL;
    TEST_ASSERT(sym_add(&c, a, b) == SYM_OK, "add");
    sym_free(a);
    sym_free(b);
    return c;
}

/* c = a * b, consuming neither. */
static sym_expr mul(const sym_expr a, const sym_expr b)
{
    sym_expr c = NULL;
    TEST_ASSERT(sym_mul(&c, a, b) == SYM_OK, "mul");
    return c;
}

static sym_expr copy(const sym_expr a)
{
    sym_expr c = NULL;
    TEST_ASSERT(sym_copy(&c, a) == SYM_OK, "copy");
    return c;
}

/* c = a x b (c fresh). */
static void cross(sym_expr c[3], sym_expr const a[3], sym_expr const b[3])
{
    int i;
    for (i = 0; i < 3; i++)
    {
        int j = (i + 1) % 3, k = (i + 2) % 3;
        sym_expr t = mul(a[k], b[j]), u = NULL;
        TEST_ASSERT(sym_neg(&u, t) == SYM_OK, "neg");
        sym_free(t);
        c[i] = add(mul(a[j], b[k]), u);
    }
}

/* v += w (w consumed). */
static void vadd(sym_expr v[3], sym_expr w[3])
{
    int i;
    for (i = 0; i < 3; i++)
        v[i] = add(v[i], w[i]);
}

static void vfree(sym_expr v[3])
{
    int i;
    for (i = 0; i < 3; i++)
        sym_free(v[i]);
}

/* The quantities of (1) for the fluid model, in gamma1..3, w1..3 and the
   parameters: E = I omega' (general form of doc/conventions.md), G =
   gamma', the energy and the cyclic integral f. */
typedef struct
{
    sym_expr E[3], G[3], energy, cyclic;
}
motion_struct;

static void motion_init(motion_struct * M)
{
    orb_model_t m;
    sym_expr g[3], w[3], l[3], L[3][3], gradV[3], Iw[3], t[3], u[3], V;
    char nm[16];
    int i, j;
    orb_model_init(m);
    V = parse(m->V);
    for (i = 0; i < 3; i++)
    {
        snprintf(nm, sizeof(nm), "gamma%d", i + 1);
        sym_symbol(g + i, nm);
        snprintf(nm, sizeof(nm), "w%d", i + 1);
        sym_symbol(w + i, nm);
        l[i] = parse(m->l[i]);
        snprintf(nm, sizeof(nm), "%c*w%d", "ABC"[i], i + 1);
        Iw[i] = parse(nm);
    }
    for (i = 0; i < 3; i++)
    {
        sym_diff(gradV + i, V, g[i]);
        for (j = 0; j < 3; j++)
            sym_diff(&L[i][j], l[i], g[j]);
    }
    /* E = (I w + l) x w - L (gamma x w) + (L^T w) x gamma + gamma x grad V */
    for (i = 0; i < 3; i++)
        t[i] = add(copy(Iw[i]), copy(l[i]));
    cross(M->E, t, w);
    vfree(t);
    cross(M->G, g, w);
    for (i = 0; i < 3; i++)
    {
        sym_expr s = parse("0"), r = parse("0");
        for (j = 0; j < 3; j++)
        {
            s = add(s, mul(L[i][j], M->G[j]));
            r = add(r, mul(L[j][i], w[j]));
        }
        TEST_ASSERT(sym_neg(t + i, s) == SYM_OK, "neg");
        sym_free(s);
        u[i] = r;
    }
    vadd(M->E, t);
    cross(t, u, g);
    vadd(M->E, t);
    vfree(u);
    cross(t, g, gradV);
    vadd(M->E, t);
    /* energy = w.I w/2 + V, f = (I w + l).gamma */
    M->energy = V;
    M->cyclic = parse("0");
    for (i = 0; i < 3; i++)
    {
        sym_expr h = mul(Iw[i], w[i]), half = parse("1/2");
        M->energy = add(M->energy, mul(h, half));
        sym_free(h); sym_free(half);
        h = add(copy(Iw[i]), copy(l[i]));
        M->cyclic = add(M->cyclic, mul(h, g[i]));
        sym_free(h);
    }
    for (i = 0; i < 3; i++)
    {
        sym_free(g[i]); sym_free(w[i]); sym_free(l[i]); sym_free(gradV[i]);
        sym_free(Iw[i]);
        for (j = 0; j < 3; j++)
            sym_free(L[i][j]);
    }
    orb_model_clear(m);
}

static void motion_clear(motion_struct * M)
{
    vfree(M->E);
    vfree(M->G);
    sym_free(M->energy);
    sym_free(M->cyclic);
}

/* Returns e written in the source's axes and carried to the tool's: w_i
   -> det sign_i w_perm_i here, parameters and gamma by the frame. */
static sym_expr carry(const sym_expr e, const orb_frame_t fr)
{
    sym_expr vars[3], vals[3], t = NULL, r;
    char * text, * out, nm[32];
    orb_err_t err;
    int i;
    for (i = 0; i < 3; i++)
    {
        snprintf(nm, sizeof(nm), "w%d", i + 1);
        sym_symbol(vars + i, nm);
        snprintf(nm, sizeof(nm), "%d*w%d", fr->det * fr->sign[i],
                 fr->perm[i] + 1);
        vals[i] = parse(nm);
    }
    TEST_ASSERT(sym_subs_list(&t, e, 3, vars, vals) == SYM_OK, "subs");
    TEST_ASSERT(sym_get_str(&text, t, SYM_FORMAT_TEXT) == SYM_OK, "print");
    TEST_ASSERT(orb_frame_map_expr(&out, text, fr, err) == 0, "%s",
                err->msg);
    r = parse(out);
    free(text);
    free(out);
    sym_free(t);
    vfree(vars);
    vfree(vals);
    return r;
}

/* Asserts a == sg * b exactly. */
static void assert_same(const sym_expr a, const sym_expr b, int sg,
                        const char * what, const char * frame)
{
    sym_expr t = NULL, d = NULL;
    int z = 0;
    char * s;
    if (sg < 0)
        sym_neg(&t, b);
    else
        sym_copy(&t, b);
    TEST_ASSERT(sym_sub(&d, a, t) == SYM_OK && sym_is_zero(&z, d) == SYM_OK,
                "%s", sym_last_error());
    if (!z)
    {
        sym_get_str(&s, d, SYM_FORMAT_TEXT);
        TEST_FAIL("frame %s: %s in the source's axes is not %sits"
                  " tool's counterpart: the difference is %s", frame, what,
                  sg < 0 ? "minus " : "", s);
    }
    sym_free(t);
    sym_free(d);
}

/* (1), the energy and f are the same in both labellings, for all 48. */
static void check_motion(void)
{
    motion_struct M;
    int n, i, proper = 0;
    motion_init(&M);
    for (n = 0; n < 48; n++)
    {
        orb_frame_t fr;
        orb_model_t m;
        orb_err_t err;
        char text[64], what[32];
        sym_expr e;
        frame_text(text, sizeof(text), n);
        frame_set(fr, text);
        proper += fr->det > 0;
        for (i = 0; i < 3; i++)
        {
            int a = fr->perm[i];
            e = carry(M.E[i], fr);
            snprintf(what, sizeof(what), "(I omega')_%d", i + 1);
            assert_same(e, M.E[a], fr->det * fr->sign[i], what, text);
            sym_free(e);
            e = carry(M.G[i], fr);
            snprintf(what, sizeof(what), "gamma%d'", i + 1);
            assert_same(e, M.G[a], fr->sign[i], what, text);
            sym_free(e);
        }
        e = carry(M.energy, fr);
        assert_same(e, M.energy, 1, "the energy", text);
        sym_free(e);
        e = carry(M.cyclic, fr);
        assert_same(e, M.cyclic, fr->det, "f", text);
        sym_free(e);
        orb_model_init(m);
        TEST_ASSERT(orb_frame_check_model(m, fr, err) == 0, "fluid model,"
                    " frame %s: %s", text, err->msg);
        orb_model_clear(m);
        orb_model_init(m);
        TEST_ASSERT(orb_model_read_file(m, "data/models/heavy-gyrostat"
                    ".model", err) == 0, "%s", err->msg);
        TEST_ASSERT(orb_frame_check_model(m, fr, err) == 0, "heavy"
                    " gyrostat, frame %s: %s", text, err->msg);
        orb_model_clear(m);
    }
    TEST_ASSERT(proper == 24, "%d proper frames of 48", proper);
    motion_clear(&M);
    printf("t-frame: (1), the energy and f of the fluid model map exactly"
           " under all 48 signed permutations (24 proper, 24 with omega,"
           " k, K, f times -1)\n");
}

/* A model whose parameters are not components of vectors and tensors is
   refused, and one axis relabelled in it is enough. */
static void check_refused_model(void)
{
    orb_model_t m;
    orb_frame_t fr;
    orb_err_t err;
    orb_model_init(m);
    TEST_ASSERT(orb_model_read_file(m, "tests/data/quartic.model", err) == 0,
                "%s", err->msg);
    frame_set(fr, "e1, e2, e3");
    TEST_ASSERT(orb_frame_check_model(m, fr, err) == 0, "identity: %s",
                err->msg);
    frame_set(fr, "e1, -e2, -e3");
    TEST_ASSERT(orb_frame_check_model(m, fr, err) == 1, "quartic model"
                " accepted under e1, -e2, -e3");
    TEST_ASSERT(strstr(err->msg, "is not the same function of gamma"),
                "%s", err->msg);
    orb_model_clear(m);
}

/* The frame then its inverse is the identity on every parameter name and
   on an expression in all of them, for random frames. */
static void check_inverse(orb_rand_t rs)
{
    sym_expr e0 = NULL, e2;
    char expr[1024], * s1, * s2;
    size_t n = 0;
    int t, i;
    for (i = 0; i < ORB_NPARAMS; i++)
        n += snprintf(expr + n, sizeof(expr) - n, "%s%d*%s*%s", i ? " + "
                      : "", i + 1, orb_param_names[i],
                      orb_param_names[(5 * i + 3) % ORB_NPARAMS]);
    e0 = parse(expr);
    for (t = 0; t < 40; t++)
    {
        orb_frame_t fr, inv;
        orb_err_t err;
        char text[64], back[64];
        frame_text(text, sizeof(text), (int) (orb_rand_u64(rs) % 48));
        frame_set(fr, text);
        orb_frame_get_str(back, sizeof(back), fr);
        TEST_ASSERT(strcmp(back, text) == 0, "%s printed as %s", text, back);
        orb_frame_inverse(inv, fr);
        for (i = 0; i < ORB_NPARAMS; i++)
        {
            int sa, sb, j = orb_frame_param(&sa, i, fr),
                k = orb_frame_param(&sb, j, inv);
            TEST_ASSERT(k == i && sa * sb == 1, "frame %s: %s -> %s%s ->"
                        " %s%s under the inverse", text, orb_param_names[i],
                        sa < 0 ? "-" : "", orb_param_names[j],
                        sa * sb < 0 ? "-" : "", orb_param_names[k]);
        }
        TEST_ASSERT(orb_frame_map_expr(&s1, expr, fr, err) == 0
                    && orb_frame_map_expr(&s2, s1, inv, err) == 0, "%s",
                    err->msg);
        e2 = parse(s2);
        assert_same(e2, e0, 1, "the frame then its inverse", text);
        sym_free(e2);
        free(s1);
        free(s2);
    }
    sym_free(e0);
    printf("t-frame: 40 random frames: each followed by its inverse is the"
           " identity on all 24 names\n");
}

int main(void)
{
    orb_rand_t rs;
    setvbuf(stdout, NULL, _IOLBF, 0);
    orb_rand_init(rs, test_seed("t-frame"));
    check_inverse(rs);
    check_motion();
    check_refused_model();
    printf("t-frame: all checks pass\n");
    return 0;
}
