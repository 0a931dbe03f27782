/* explore.c: a full run of one ansatz (explore.h, doc/explore.md). */
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "certify.h"
#include "direct.h"
#include "explore.h"

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

void orb_explore_opts_init(orb_explore_opts_struct * o)
{
    memset(o, 0, sizeof(orb_explore_opts_struct));
    o->known_dir = "data/known";
    o->samples = 40;
    o->seed = 1;
    o->digits = 30;
    o->cert_tries = 6;
}

void orb_explore_init(orb_explore_t x)
{
    memset(x, 0, sizeof(orb_explore_struct));
}

void orb_explore_clear(orb_explore_t x)
{
    slong i;
    for (i = 0; i < x->nb; i++)
        _orb_xbranch_clear(x->b + i);
    free(x->b);
    for (i = 0; i < x->known.n; i++)
        free(x->known.s[i]);
    free(x->known.s);
    for (i = 0; i < x->notes.n; i++)
        free(x->notes.s[i]);
    free(x->notes.s);
    free(x->ansatz); free(x->model); free(x->set);
    orb_explore_init(x);
}

static void sys_size(orb_xsys_struct * z, const orb_polysys_t S)
{
    slong i;
    z->neqs = S->neqs;
    z->nvars = S->nvars;
    z->maxdeg = z->maxterms = z->terms = 0;
    for (i = 0; i < S->neqs; i++)
    {
        slong dg = fmpq_mpoly_total_degree_si(S->eqs + i, S->ctx),
              t = fmpq_mpoly_length(S->eqs + i, S->ctx);
        z->maxdeg = dg > z->maxdeg ? dg : z->maxdeg;
        z->maxterms = t > z->maxterms ? t : z->maxterms;
        z->terms += t;
    }
}

static void solve_timed(orb_solve_result_t res, orb_xsys_struct * z,
                        const orb_polysys_t S, const char * what, int tty,
                        double time_limit)
{
    double t0 = now_ms();
    sys_size(z, S);
    if (tty)
        fprintf(stderr, "explore: solving the %s system (%ld equations in"
                " %ld unknowns)...\n", what, (long) S->neqs,
                (long) S->nvars);
    orb_solve_opts_t opts;
    orb_solve_opts_init(opts);
    opts->progress = tty ? stderr : NULL;
    opts->max_seconds = time_limit;
    orb_solve_result_init(res, S);
    z->status = orb_solve(res, S, opts);
    z->ms = now_ms() - t0;
    z->steps = res->steps;
    z->limit = res->limit;
    z->nbranches = res->len;
    if (tty)
        fprintf(stderr, "explore: %s system: %ld branches closed, %ld open"
                " (%.0f ms)\n", what, (long) (res->len - res->nopen),
                (long) res->nopen, z->ms);
}

/* The reason and certificate text of an unsolved branch b. */
static void set_open(orb_xbranch_struct * xb, const orb_branch_t b)
{
    snprintf(xb->reason, sizeof(xb->reason), "not solved: the solver"
             " stopped at its limit with %ld equations left",
             (long) b->eqs->len);
    snprintf(xb->cert, sizeof(xb->cert), "no certificate: not solved");
}

/* Returns 1 if the certificate c is better than the one xb holds: a
   motion where xb has none, or more statements proven with a motion. */
/* Returns 1 if c proves a motion at a point of the branch: statement 4
   proven, and statement 3 not disproven (a point where a nonzero
   condition vanishes lies off the branch, on a part it excludes). */
static int cert_moves(const orb_cert_t c)
{
    return c->st[3].status == ORB_CERT_PROVEN
           && c->st[2].status != ORB_CERT_DISPROVEN;
}

static int better(const orb_cert_t c, const orb_xbranch_struct * xb)
{
    int k, n = 0, motion = cert_moves(c);
    for (k = 0; k < ORB_CERT_NSTMT; k++)
        n += c->st[k].status == ORB_CERT_PROVEN;
    if (xb->cert[0] == '\0')
        return 1;
    if (motion != xb->cert_motion)
        return motion;
    return n > xb->cert_proven;
}

/* A point of the branch b with triangular relations into vals (the
   unknowns with fixed[i] keep their values): of up to 16 points exactly on
   b (orb_branch_point_exact) the first where (1) shows a motion
   numerically; when there is none and the orbit allows it, of up to 16
   points rounded from real roots (orb_branch_point_near_fixed), skipping
   those whose algebraic point a nonzero condition vanishes at, the first
   where (1) shows one, to be certified as the algebraic point those
   roots are (*alg = 1).  Returns 0, or 1 if no point was found. */
static int tri_point(fmpq * vals, int * alg, const int * fixed,
                     const orb_branch_t b, const orb_derived_t d,
                     const orb_model_t m, orb_rand_t r, int circulating)
{
    const char * const * names = (const char * const *) d->sys->names;
    slong nv = d->sys->nvars, i, j, pass;
    fmpq * keep = _fmpq_vec_init(nv);
    int k = 1;
    *alg = 0;
    for (pass = 0; pass < 2 && k != 0; pass++)
    {
        if (pass == 1 && (orb_derived_is_circle(d) || circulating))
            break;
        for (j = 0; j < 16; j++)
        {
            int st = pass == 0
                     ? orb_branch_point_exact(vals, fixed, b, names,
                                              d->sys->ctx, r)
                     : orb_branch_point_near_fixed(vals, fixed, b, names,
                                                   d->sys->ctx, r);
            if (st != 0 && st != 3)
                continue;
            if (st == 3
                && orb_cert_alg_degenerate(NULL, 0, vals, b, d, 0))
                continue;   /* off the branch: a condition vanishes */
            for (i = 0; i < nv; i++)
                fmpq_set(keep + i, vals + i);
            k = 0;
            *alg = pass;
            if (orb_branch_point_moves(d, m, vals, circulating))
                break;
        }
    }
    for (i = 0; i < nv && k == 0; i++)
        fmpq_set(vals + i, keep + i);
    _fmpq_vec_clear(keep, nv);
    return k;
}

/* Returns 1 if no nonzero condition of b vanishes identically once the
   unknowns with zeroed[i] set are put to 0. */
static int zeros_allowed(const orb_branch_t b, const int * zeroed,
                         const orb_polysys_t S)
{
    fmpq_mpoly_t q;
    fmpq_t zero;
    slong k, v;
    int ok = 1;
    fmpq_mpoly_init(q, S->ctx);
    fmpq_init(zero);
    for (k = 0; k < b->nz->len && ok; k++)
    {
        fmpq_mpoly_set(q, b->nz->p + k, S->ctx);
        for (v = 0; v < S->nvars; v++)
            if (zeroed[v])
                fmpq_mpoly_evaluate_one_fmpq(q, q, v, zero, S->ctx);
        ok = !fmpq_mpoly_is_zero(q, S->ctx);
    }
    fmpq_mpoly_clear(q, S->ctx);
    fmpq_clear(zero);
    return ok;
}

/* Tries points of the genuine branch b of d->sys (of the circulating
   system when circulating = 1: certify --circulating) until all six
   statements are proven, at most o->cert_tries; fills xb->cert with the
   point that proved the most (the first of those), a motion first. */
static void certify_branch(orb_xbranch_struct * xb, const orb_branch_t b,
                           const orb_derived_t d, const orb_model_t m,
                           const orb_explore_opts_struct * o, orb_rand_t r,
                           int circulating)
{
    fmpq * vals = _fmpq_vec_init(d->sys->nvars);
    slong t, i, k;
    size_t n = 0;
    char * cert = xb->cert;
    const size_t cap = sizeof(xb->cert);
    cert[0] = '\0';
    static const char * const odd[] = {"s2", "k2", "K12", "K23", "J12",
                                       "J23"};
    int * fixed = calloc(d->sys->nvars, sizeof(int)), alg = 0;
    int * zeroed = calloc(d->sys->nvars, sizeof(int));
    for (t = 0; t < o->cert_tries && xb->cert_proven < ORB_CERT_NSTMT; t++)
    {
        orb_cert_t c;
        /* every second try: the free unknowns odd in gamma2 set to 0 (W
           even in gamma2, as statement 4 needs), each unless that makes a
           nonzero condition of the branch vanish identically */
        for (i = 0; i < d->sys->nvars; i++)
            zeroed[i] = 0;
        for (i = 0; i < d->sys->nvars; i++)
        {
            fixed[i] = 0;
            for (k = 0; k < 6 && t % 2 == 1; k++)
                if (strcmp(d->sys->names[i], odd[k]) == 0)
                {
                    zeroed[i] = 1;
                    if (!zeros_allowed(b, zeroed, d->sys))
                        zeroed[i] = 0;
                    else
                    {
                        fixed[i] = 1;
                        fmpq_zero(vals + i);
                    }
                }
            /* from the third try on, a free energy h = 2^t: a motion
               that turns back at low energy goes round the orbit at a
               high one */
            if (t >= 2 && strcmp(d->sys->names[i], "h") == 0)
            {
                fixed[i] = 1;
                fmpq_set_si(vals + i, WORD(1) << t, 1);
            }
        }
        k = orb_branch_point(vals, fixed, b,
                             (const char * const *) d->sys->names,
                             d->sys->ctx, r);
        if (k == 2)
            k = tri_point(vals, &alg, fixed, b, d, m, r, circulating);
        if (k != 0)
            continue;
        xb->cert_tried++;
        orb_cert_init(c);
        c->in.digits = o->digits;
        c->in.branch = b->id;
        c->in.ansatz = o->ansatz;   /* statement 6 of another orbit */
        c->in.fix = o->set;
        c->in.circulating = circulating;
        if (alg)
            orb_cert_alg_request(c, b, d->sys);
        if (orb_cert_point(c, b, d, vals, "explore") == 0
            && (orb_certify(c, m, d, b), better(c, xb)))
        {
            xb->cert_motion = cert_moves(c);
            xb->cert_proven = 0;
            for (k = 0; k < ORB_CERT_NSTMT; k++)
                xb->cert_proven += c->st[k].status == ORB_CERT_PROVEN;
            n = 0;
            n += snprintf(cert + n, cap - n, "point %ld of seed %lu%s%s,"
                          " free", (long) t + 1, (unsigned long) o->seed,
                          t % 2 ? " (s2, k2, K12, K23, J12, J23 set to 0"
                          " where free and no condition forbids it)" : "",
                          t >= 2 ? " (h = 2^t where free)" : "");
            for (i = 0; i < d->sys->nvars && n < cap; i++)
                if (!orb_branch_is_dependent(b, i) && c->alg != NULL
                    && c->alg->kind[i] == 1)
                {
                    char * s = arb_get_str(c->alg->x + i, 20,
                                           ARB_STR_NO_RADIUS);
                    n += snprintf(cert + n, cap - n, " %s=~%s",
                                  d->sys->names[i], s);
                    flint_free(s);
                }
                else if (!orb_branch_is_dependent(b, i))
                {
                    char * s = fmpq_get_str(NULL, 10, vals + i);
                    n += snprintf(cert + n, cap - n, " %s=%s",
                                  d->sys->names[i], s);
                    flint_free(s);
                }
            for (k = 0; k < ORB_CERT_NSTMT && n < cap; k++)
                n += snprintf(cert + n, cap - n, "%s %ld %s", k ? ";" : ":",
                              (long) k + 1,
                              orb_cert_status_names[c->st[k].status]);
            for (k = 0; k < c->st[4].nballs && n < cap; k++)
                if (strcmp(c->st[4].balls[k].name, "T") == 0)
                {
                    char * s = arb_get_str(c->st[4].balls[k].ball, 20, 0);
                    n += snprintf(cert + n, cap - n, "; period T = %s", s);
                    flint_free(s);
                }
            for (k = 0; k < ORB_CERT_NSTMT && n < cap; k++)
                if (c->st[k].status != ORB_CERT_PROVEN)
                    n += snprintf(cert + n, cap - n, " (statement %ld:"
                                  " %.200s)", (long) k + 1,
                                  c->st[k].reason);
        }
        orb_cert_clear(c);
    }
    if (xb->cert_tried == 0)
        snprintf(cert, cap, "no certificate: no sample point of the branch"
                 " was found (%ld tries)", (long) o->cert_tries);
    else if (!xb->cert_motion && n < cap)
        snprintf(cert + n, cap - n, "; no motion proven at %d points",
                 xb->cert_tried);
    _fmpq_vec_clear(vals, d->sys->nvars);
    free(fixed);
    free(zeroed);
}

/* Sets m, a from the options; returns 0 or 2 (err). */
static int read_input(orb_model_t m, orb_ansatz_t a,
                      const orb_explore_opts_struct * o, orb_err_t err)
{
    if (orb_ansatz_parse_poly(a, o->ansatz, err))
        return 2;
    if (o->model != NULL)
    {
        char path[1024];
        FILE * fp;
        const char * p = o->model;
        if (strchr(p, '/') == NULL && strstr(p, ".model") == NULL
            && (fp = fopen(p, "r")) == NULL)
        {
            snprintf(path, sizeof(path), "data/models/%s.model", p);
            p = path;
        }
        else if (strchr(p, '/') == NULL && strstr(p, ".model") == NULL)
            fclose(fp);
        if (orb_model_read_file(m, p, err))
            return 2;
    }
    if ((o->set != NULL && orb_ansatz_set_list(a, m, o->set, err))
        || orb_ansatz_bind(a, m, err))
        return 2;
    if (o->normalise)
    {
        if (!m->known[ORB_P_A] || !m->known[ORB_P_B]
            || !fmpq_equal(m->value + ORB_P_A, m->value + ORB_P_B))
        {
            orb_err_set(err, "explore: --normalise needs A = B given"
                        " (--set A=...,B=... with equal values)");
            return 2;
        }
        if (m->known[ORB_P_K23] && !fmpq_is_zero(m->value + ORB_P_K23))
        {
            orb_err_set(err, "explore: --normalise sets K23 = 0, but K23"
                        " is given as %s", m->text[ORB_P_K23]);
            return 2;
        }
        orb_model_set(m, "K23", "0", err);
    }
    return 0;
}

int orb_explore_run(orb_explore_t x, const orb_explore_opts_struct * o,
                    orb_err_t err)
{
    orb_model_t m;
    orb_ansatz_t a;
    orb_derived_t d;
    orb_solve_result_t rs, rc;
    orb_polysys_t D, D1;
    orb_rand_t r;
    double t0 = now_ms();
    slong i;
    int st, circle, have_d = 0, have_d1 = 0;
    const char * const * names;
    char msg[256];

    orb_model_init(m);
    orb_ansatz_init(a);
    if ((st = read_input(m, a, o, err)) != 0)
    {
        orb_ansatz_clear(a);
        orb_model_clear(m);
        return st;
    }
    x->ansatz = strdup(o->ansatz);
    x->model = strdup(m->name);
    x->set = strdup(o->set ? o->set : "");
    x->seed = o->seed;
    if (o->normalise)
        orb_xstrs_push(&x->notes, "Normalised (--normalise): K23 = 0, the"
                       " turn about the axis of symmetry fixed as orbital"
                       " solve --normalise does; what remains is the turn"
                       " by pi.");
    if (o->progress)
        fprintf(stderr, "explore: deriving %s on %s...\n", o->ansatz,
                m->name);
    if (orb_derive(d, m, a, o->circulating ? ORB_DERIVE_CIRCULATING : 0,
                   err))
    {
        orb_ansatz_clear(a);
        orb_model_clear(m);
        return 1;
    }
    x->derive_ms = now_ms() - t0;
    names = (const char * const *) d->sys->names;
    have_d = !vfy_direct_ansatz(D, d->sys->nvars, names, m, a, 0, msg,
                                sizeof(msg));
    have_d1 = o->circulating && !vfy_direct_ansatz(D1, d->sys->nvars, names,
                                                   m, a, 1, msg,
                                                   sizeof(msg));
    solve_timed(rs, &x->sys, d->sys, "generic", o->progress, o->time_limit);
    x->has_circ = o->circulating;
    if (x->has_circ)
        solve_timed(rc, &x->circ, d->circ, "circulating", o->progress,
                    o->time_limit);
    x->nb = rs->len + (x->has_circ ? rc->len : 0);
    x->b = calloc(x->nb > 0 ? x->nb : 1, sizeof(orb_xbranch_struct));
    orb_rand_init(r, o->seed);
    circle = orb_derived_is_circle(d);
    for (i = 0; i < rs->len; i++)
    {
        orb_xbranch_struct * xb = x->b + i;
        orb_class_t cl;
        _orb_xbranch_set(xb, rs->b + i, d->sys, 0);
        if (xb->open)
        {
            set_open(xb, rs->b + i);
            continue;
        }
        xb->direct = have_d ? orb_branch_check(rs->b + i, D->eqs, D->neqs,
                                               D->ctx) : -1;
        orb_class_init(cl, d->sys->nvars);
        orb_classify(cl, rs->b + i, d, m, o->samples, r);
        xb->cls = cl->kind;
        snprintf(xb->reason, sizeof(xb->reason), "%s", cl->reason);
        orb_class_clear(cl);
        if (xb->cls != ORB_CLASS_GENUINE)
            snprintf(xb->cert, sizeof(xb->cert), "no certificate: not"
                     " genuine");
        else if (circle)
            certify_branch(xb, rs->b + i, d, m, o, r, 0);
        else
        {
            /* another orbit (certify_curve.c): points from a stream of
               the branch's own, so that the samples of the others stay */
            orb_rand_t rb;
            orb_rand_init(rb, (ulong) strtoull(xb->id, NULL, 16) ^ o->seed);
            certify_branch(xb, rs->b + i, d, m, o, rb, 0);
        }
        if (o->progress)
            fprintf(stderr, "explore: branch %ld/%ld %s: %s%s\n",
                    (long) i + 1, (long) x->nb, xb->id, cl->kind
                    == ORB_CLASS_GENUINE ? "genuine" : "classified",
                    xb->cert_motion ? ", certified" : "");
    }
    for (i = 0; x->has_circ && i < rc->len; i++)
    {
        orb_xbranch_struct * xb = x->b + rs->len + i;
        _orb_xbranch_set(xb, rc->b + i, d->circ, 1);
        if (xb->open)
        {
            set_open(xb, rc->b + i);
            continue;
        }
        xb->direct = have_d1 ? vfy_direct_on_circ(rc->b + i, D1, d) : -1;
        {
            orb_class_t cl;
            orb_class_init(cl, d->circ->nvars);
            orb_classify_circ(cl, rc->b + i, d, m, o->samples, r);
            xb->cls = cl->kind;
            snprintf(xb->reason, sizeof(xb->reason), "%s", cl->reason);
            orb_class_clear(cl);
        }
        if (xb->cls != ORB_CLASS_GENUINE)
            snprintf(xb->cert, sizeof(xb->cert), "no certificate: not"
                     " genuine");
        else
        {
            /* a motion one way (certify --circulating): d about the
               circulating system for the call, then back */
            orb_rand_t rb;
            orb_rand_init(rb, (ulong) strtoull(xb->id, NULL, 16) ^ o->seed);
            orb_derived_use_circulating(d);
            certify_branch(xb, rc->b + i, d, m, o, rb, 1);
            orb_derived_use_circulating(d);
        }
        if (o->progress)
            fprintf(stderr, "explore: circulating branch %ld/%ld %s: %s%s\n",
                    (long) rs->len + i + 1, (long) x->nb, xb->id, xb->cls
                    == ORB_CLASS_GENUINE ? "genuine" : "classified",
                    xb->cert_motion ? ", certified" : "");
    }
    st = _orb_explore_known(x, o, m, a, d, rs, x->has_circ ? rc : NULL,
                            err);
    orb_solve_result_clear(rs);
    if (x->has_circ)
        orb_solve_result_clear(rc);
    if (have_d)
        orb_polysys_clear(D);
    if (have_d1)
        orb_polysys_clear(D1);
    orb_derived_clear(d);
    orb_ansatz_clear(a);
    orb_model_clear(m);
    x->total_ms = now_ms() - t0;
    return st;
}
