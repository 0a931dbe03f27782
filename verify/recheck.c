/* recheck.c: re-checking a certificate (recheck.h, doc/certificate.md).

   The certificate's inputs are run again through derive and solve, the
   statements recomputed at twice the stated precision, and every stated
   item compared: the hash, the exact point, each status (a proven or
   disproven statement must be reproduced; a not proven one may become
   proven), each exact value, and each ball: its decimal form must be the
   one its arb dump renders to, and both must contain the recomputed
   ball.  K(m) is checked independently by the AGM, and the period of a
   curve, when gamma1dot^2 allows, by the elliptic integral of
   recheck_curve_period.c. */
#include <stdlib.h>
#include <string.h>
#include "recheck.h"
#include "branch_find.h"
#include "certify.h"

static int problem(const char * path, long line, const char * what)
{
    return vfy_cert_problem("recheck", path, line, what);
}

/* Compares one stated ball (JSON object e) with the recomputed one. */
static int check_ball(const vfy_json_struct * e, const orb_cert_ball_struct
                      * b, slong digits, int box, const char * path,
                      slong k)
{
    const vfy_json_struct * nm = vfy_json_get(e, "name"),
        * ex = vfy_json_get(e, "exact"), * mid = vfy_json_get(e, "mid"),
        * rad = vfy_json_get(e, "rad"), * dump = vfy_json_get(e, "arb");
    char msg[600], * m2, * r2, * txt;
    arb_t a, dec;
    int bad = 0;
    if (nm == NULL || mid == NULL || rad == NULL || dump == NULL
        || nm->type != VFY_JSON_STRING || mid->type != VFY_JSON_STRING
        || rad->type != VFY_JSON_STRING || dump->type != VFY_JSON_STRING)
        return problem(path, e->line, "a ball needs string name, mid, rad"
                       " and arb");
    if (strcmp(nm->str, b->name) != 0)
    {
        snprintf(msg, sizeof(msg), "statement %ld: ball '%.200s' where"
                 " '%.200s' was recomputed", (long) k + 1, nm->str, b->name);
        return problem(path, e->line, msg);
    }
    if ((b->exact == NULL) != (ex == NULL || ex->type == VFY_JSON_NULL)
        || (b->exact != NULL && (ex->type != VFY_JSON_STRING
                                 || strcmp(ex->str, b->exact) != 0)))
    {
        snprintf(msg, sizeof(msg), "statement %ld, '%.200s': the exact"
                 " value is %.100s, recomputed %.100s", (long) k + 1,
                 b->name, ex && ex->str ? ex->str : "null",
                 b->exact ? b->exact : "none");
        return problem(path, e->line, msg);
    }
    arb_init(a);
    arb_init(dec);
    txt = malloc(strlen(mid->str) + strlen(rad->str) + 8);
    sprintf(txt, "%s +/- %s", mid->str, rad->str);
    if (!vfy_arb_dump_ok(dump->str) || arb_load_str(a, dump->str) != 0)
        bad = 1, snprintf(msg, sizeof(msg), "statement %ld, '%.200s': the"
                          " arb dump does not parse", (long) k + 1, b->name);
    else if (arb_set_str(dec, txt, 4 * arb_bits(a) + 64) != 0)
        bad = 1, snprintf(msg, sizeof(msg), "statement %ld, '%.200s': the"
                          " decimal ball does not parse", (long) k + 1,
                          b->name);
    if (!bad)
    {
        orb_cert_ball_strs(&m2, &r2, a, digits + 5);
        if (strcmp(m2, mid->str) != 0 || strcmp(r2, rad->str) != 0)
            bad = 1, snprintf(msg, sizeof(msg), "statement %ld, '%.200s':"
                              " the decimal ball is not the one its arb dump"
                              " renders to", (long) k + 1, b->name);
        free(m2);
        free(r2);
    }
    if (!bad && !box && (!arb_overlaps(a, b->ball)
                         || !arb_contains(a, b->ball)
                         || !arb_contains(dec, b->ball)))
        bad = 1, snprintf(msg, sizeof(msg), "statement %ld, '%.200s': the"
                          " stated ball does not contain the value"
                          " recomputed at twice the precision", (long) k + 1,
                          b->name);
    /* over a box both enclose the same range: they must overlap */
    if (!bad && box && (!arb_overlaps(a, b->ball)
                        || !arb_overlaps(dec, b->ball)))
        bad = 1, snprintf(msg, sizeof(msg), "statement %ld, '%.200s': the"
                          " stated ball does not overlap the one recomputed"
                          " over the box at twice the precision",
                          (long) k + 1, b->name);
    free(txt);
    arb_clear(a);
    arb_clear(dec);
    return bad ? problem(path, e->line, msg) : 0;
}

/* Compares the stated box (absent or null for a point) with the one
   read from the inputs. */
static int check_box(const vfy_json_struct * bx, const orb_cert_t c,
                     const char * path, long line)
{
    slong i;
    char msg[300];
    if (bx == NULL || bx->type == VFY_JSON_NULL)
        return c->box == NULL ? 0 : problem(path, bx ? bx->line : line,
                                             "the inputs give a box, the"
                                             " certificate states none");
    if (bx->type != VFY_JSON_OBJECT || c->box == NULL
        || bx->n != c->box->n)
        return problem(path, bx->line, "the box does not list the"
                       " intervals of the inputs");
    for (i = 0; i < c->nvars; i++)
    {
        const vfy_json_struct * e, * lo, * hi;
        char * a, * b;
        int bad;
        if (!c->box->var[i])
            continue;
        e = vfy_json_get(bx, c->names[i]);
        lo = vfy_json_get(e, "lo");
        hi = vfy_json_get(e, "hi");
        a = fmpq_get_str(NULL, 10, c->box->lo + i);
        b = fmpq_get_str(NULL, 10, c->box->hi + i);
        bad = lo == NULL || hi == NULL || lo->type != VFY_JSON_STRING
              || hi->type != VFY_JSON_STRING || strcmp(lo->str, a)
              || strcmp(hi->str, b);
        snprintf(msg, sizeof(msg), "box: %s is not [%.100s, %.100s] (from"
                 " the inputs)", c->names[i], a, b);
        flint_free(a);
        flint_free(b);
        if (bad)
            return problem(path, e ? e->line : bx->line, msg);
    }
    return 0;
}

/* K(m) by the AGM: pi / (2 agm(1, sqrt(1 - m))); 1 if the stated K
   ball (the second of statement 5, after m) does not overlap it.  Not
   asked of another orbit (its statement 5 has no m). */
static int check_agm(const orb_cert_stmt_struct * st, slong prec)
{
    arb_t s, k;
    int bad;
    if (st->status != ORB_CERT_PROVEN || st->nballs < 2
        || strcmp(st->balls[0].name, "m") != 0
        || strcmp(st->balls[1].name, "K(m)") != 0)
        return 0;
    arb_init(s);
    arb_init(k);
    arb_sub_ui(s, st->balls[0].ball, 1, prec);
    arb_neg(s, s);
    arb_sqrt(s, s, prec);
    arb_one(k);
    arb_agm(s, k, s, prec);
    arb_const_pi(k, prec);
    arb_div(k, k, s, prec);
    arb_mul_2exp_si(k, k, -1);
    bad = !arb_overlaps(k, st->balls[1].ball);
    arb_clear(s);
    arb_clear(k);
    return bad;
}

static int recheck(const vfy_json_struct * j, const char * path, FILE * out)
{
    const vfy_json_struct * v, * sts,
        * pt;
    orb_cert_t c;
    orb_model_t m;
    orb_derived_t d;
    orb_solve_result_t res;
    const orb_branch_struct * b;
    int bad = 0;
    long dg, pb = 0, stated_prec;
    slong i, k, nballs = 0;
    char msg[300], said[200] = "";

    orb_cert_init(c);
    if (vfy_cert_inputs(&c->in, j, path, "recheck"))
    {
        orb_cert_clear(c);
        return 2;
    }
    dg = c->in.digits;
    pb = c->in.prec;
    v = vfy_json_get(j, "precision_bits");
    stated_prec = 0;
    if (v && v->type == VFY_JSON_NUMBER)
    {
        char * end;
        stated_prec = strtol(v->str, &end, 10);
        if (*end != '\0')
            stated_prec = 0;    /* 129.5, 1e2: not a number of bits */
    }
    if (stated_prec < 2)
        bad = problem(path, v ? v->line : j->line, "precision_bits is"
                      " missing or not an integer from 2");
    if (!bad && stated_prec != (pb > 0 ? pb : orb_cert_prec(dg)))
        bad = problem(path, v->line, "precision_bits does not follow from"
                      " the inputs");
    if (bad)
    {
        orb_cert_clear(c);
        return 2;
    }
    c->in.prec = 2 * stated_prec;
    c->sel_prec = stated_prec;      /* a box's samples as certify chose */
    if ((bad = orb_branch_find_sys(m, d, res, &b, c->in.model, c->in.fix,
                                   c->in.ansatz, c->in.branch,
                                   c->in.circulating, "recheck")) != 0)
    {
        v = vfy_json_get(j, "inputs");
        problem(path, v ? v->line : j->line, "its inputs (model, fix,"
                " ansatz, branch) do not give back its branch, as above");
        orb_cert_clear(c);
        return 2;
    }
    if (orb_cert_point_from_inputs(c, b, d, "recheck"))
        bad = 2;
    if (!bad)
        orb_certify(c, m, d, b);
    /* the system and the point */
    v = vfy_json_get(vfy_json_get(j, "system"), "hash");
    if (!bad && (v == NULL || v->type != VFY_JSON_STRING
                 || strncmp(v->str, "fnv1a64:", 8)
                 || strcmp(v->str + 8, c->hash)))
        bad = problem(path, v ? v->line : j->line, "the system hash differs"
                      " from the derived system's");
    pt = vfy_json_get(j, "point");
    if (!bad && (pt == NULL || pt->type != VFY_JSON_OBJECT
                 || pt->n != c->nvars))
        bad = problem(path, pt ? pt->line : j->line, "the point does not"
                      " list the unknowns of the system");
    for (i = 0; !bad && i < c->nvars; i++)
    {
        char * q = orb_cert_point_str(c, i);
        v = vfy_json_get(pt, c->names[i]);
        if (v == NULL || v->type != VFY_JSON_STRING || strcmp(v->str, q))
        {
            snprintf(msg, sizeof(msg), "point: %s is not %.200s (from the"
                     " inputs)", c->names[i], q);
            bad = problem(path, v ? v->line : pt->line, msg);
        }
        free(q);
    }
    if (!bad)
        bad = check_box(vfy_json_get(j, "box"), c, path, j->line);
    sts = vfy_json_get(j, "statements");
    if (!bad && (sts == NULL || sts->type != VFY_JSON_ARRAY
                 || sts->n != ORB_CERT_NSTMT))
        bad = problem(path, sts ? sts->line : j->line, "statements must be"
                      " an array of 6");
    /* a curve's period first by the independent path: the ball loop
       below would name the same T by its comparison at 2P */
    v = bad ? NULL : vfy_json_get(sts->kids + 4, "status");
    if (v != NULL && v->type == VFY_JSON_STRING && c->box == NULL
        && strcmp(v->str, orb_cert_status_names[ORB_CERT_PROVEN]) == 0)
        bad = vfy_recheck_curve_period(said, sizeof(said), sts->kids + 4, c,
                                       d, path);
    for (k = 0; !bad && k < ORB_CERT_NSTMT; k++)
    {
        const vfy_json_struct * e = sts->kids + k,
            * st = vfy_json_get(e, "status"), * bl = vfy_json_get(e, "balls");
        const orb_cert_stmt_struct * r = c->st + k;
        int sk = -1;
        for (i = 0; st && st->type == VFY_JSON_STRING && i < 3; i++)
            if (strcmp(st->str, orb_cert_status_names[i]) == 0)
                sk = i;
        if (sk < 0)
        {
            bad = problem(path, st ? st->line : e->line, "unknown status");
            break;
        }
        if (sk != ORB_CERT_NOTPROVEN && sk != r->status)
        {
            snprintf(msg, sizeof(msg), "statement %ld: stated %s,"
                     " recomputed %s (%.200s)", (long) k + 1,
                     orb_cert_status_names[sk],
                     orb_cert_status_names[r->status], r->reason);
            bad = problem(path, st->line, msg);
            break;
        }
        if (bl == NULL || bl->type != VFY_JSON_ARRAY || bl->n != r->nballs)
        {
            snprintf(msg, sizeof(msg), "statement %ld: %ld balls stated,"
                     " %ld recomputed", (long) k + 1,
                     bl ? (long) bl->n : -1L, (long) r->nballs);
            bad = problem(path, bl ? bl->line : e->line, msg);
            break;
        }
        for (i = 0; !bad && i < r->nballs; i++)
            bad = check_ball(bl->kids + i, r->balls + i, dg,
                             c->box != NULL, path, k);
        nballs += r->nballs;
    }
    if (!bad && check_agm(c->st + 4, c->prec))
        bad = problem(path, sts->kids[4].line, "statement 5: K(m) differs"
                      " from pi/(2 agm(1, sqrt(1 - m)))");
    if (!bad && c->box == NULL)
        fprintf(out, "recheck %s: holds: hash, point (%ld values), 6"
                " statuses and %ld balls reproduced at %ld bits%s\n", path,
                (long) c->nvars, (long) nballs, (long) c->prec, said);
    else if (!bad)
        fprintf(out, "recheck %s: holds: hash, midpoint (%ld values), box"
                " (%ld intervals), 6 statuses and %ld balls over the box"
                " reproduced (overlapping) at %ld bits\n", path,
                (long) c->nvars, (long) c->box->n, (long) nballs,
                (long) c->prec);
    orb_solve_result_clear(res);
    orb_derived_clear(d);
    orb_model_clear(m);
    orb_cert_clear(c);
    return bad;
}

int vfy_recheck_file(const char * path, FILE * out)
{
    vfy_json_struct j;
    int r;
    if (vfy_cert_parse_file(&j, path, "recheck"))
        return 2;
    r = recheck(&j, path, out);
    vfy_json_clear(&j);
    return r;
}
