/* certify.c: the certificate object, the point, statements 1-3. */
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "certify.h"
#include "branch_find.h"

const char * const orb_cert_status_names[3] =
{
    "proven", "disproven", "not proven"
};

const char * const orb_cert_titles[ORB_CERT_NSTMT] =
{
    "the branch's relations solve the coefficient system exactly",
    "every equation of the system vanishes at the point",
    "every nonzero condition of the branch and the system is nonzero at"
    " the point",
    "a real motion exists on the circle gamma3 = c",
    "the elliptic modulus m and the period T of that motion",
    "the residual of the Euler equations of (1) lies in balls"
    " containing 0 at the sample points of the orbit"
};

void orb_cert_init(orb_cert_t c)
{
    int k;
    memset(c, 0, sizeof(*c));
    for (k = 0; k < ORB_CERT_NSTMT; k++)
    {
        c->title[k] = orb_cert_titles[k];
        c->st[k].status = ORB_CERT_NOTPROVEN;
        snprintf(c->st[k].reason, sizeof(c->st[k].reason),
                 "not proven: not implemented");
    }
    fmpq_init(c->cval);
    fmpq_init(c->curve_q);
    fmpq_poly_init(c->Gnum);
    fmpq_poly_init(c->Gden);
}

void orb_cert_clear(orb_cert_t c)
{
    slong i, k;
    for (k = 0; k < ORB_CERT_NSTMT; k++)
    {
        for (i = 0; i < c->st[k].nballs; i++)
        {
            free(c->st[k].balls[i].name);
            free(c->st[k].balls[i].exact);
            arb_clear(c->st[k].balls[i].ball);
        }
        free(c->st[k].balls);
    }
    for (i = 0; i < c->nvars; i++)
        free(c->names[i]);
    free(c->names);
    if (c->point != NULL)
        _fmpq_vec_clear(c->point, c->nvars);
    orb_cert_alg_free(c->alg);
    if (c->roots != NULL)
        _acb_vec_clear(c->roots, c->nroots);
    fmpq_clear(c->cval);
    fmpq_clear(c->curve_q);
    fmpq_poly_clear(c->Gnum);
    fmpq_poly_clear(c->Gden);
    orb_cert_box_free(c->box);
}

/* Returns the ball of statement k of c named name, or NULL (certify.h). */
const arb_struct * orb_cert_find_ball(const orb_cert_t c, int k,
                                      const char * name)
{
    slong i;
    for (i = 0; i < c->st[k].nballs; i++)
        if (strcmp(c->st[k].balls[i].name, name) == 0)
            return c->st[k].balls[i].ball;
    return NULL;
}

void orb_cert_add_ball(orb_cert_stmt_struct * st, const char * name,
                       const arb_t x, const fmpq_t ex)
{
    orb_cert_ball_struct * e;
    if (st->nballs == st->alloc)
    {
        st->alloc = st->alloc ? 2 * st->alloc : 8;
        st->balls = realloc(st->balls, sizeof(*st->balls) * st->alloc);
    }
    e = st->balls + st->nballs++;
    e->name = strdup(name);
    arb_init(e->ball);
    arb_set(e->ball, x);
    e->exact = NULL;
    if (ex != NULL)
    {
        char * s = fmpq_get_str(NULL, 10, ex);
        e->exact = strdup(s);
        flint_free(s);
    }
}

slong orb_cert_prec(slong digits)
{
    return (slong) (digits * 3.33 + 30);
}

void orb_cert_system_hash(char * out, const orb_polysys_t S)
{
    ulong h = UWORD(14695981039346656037);
    slong i;
    for (i = 0; i < S->neqs; i++)
    {
        char * s = fmpq_mpoly_get_str_pretty(S->eqs + i,
                                             (const char **) S->names,
                                             S->ctx);
        const unsigned char * p;
        for (p = (const unsigned char *) s; ; p++)
        {
            /* each equation ends with a newline */
            unsigned char ch = *p ? *p : '\n';
            h ^= ch;
            h *= UWORD(1099511628211);
            if (*p == '\0')
                break;
        }
        flint_free(s);
    }
    snprintf(out, 17, "%016llx", (unsigned long long) h);
}

slong orb_cert_guard_bits(const fmpq_mpoly_t p, const fmpq_mpoly_ctx_t ctx)
{
    slong i, g = 0, len = fmpq_mpoly_length(p, ctx);
    fmpq_t q;
    fmpq_init(q);
    for (i = 0; i < len; i++)
    {
        fmpq_mpoly_get_term_coeff_fmpq(q, p, i, ctx);
        g = FLINT_MAX(g, (slong) fmpz_bits(fmpq_numref(q)));
    }
    fmpq_clear(q);
    return g + FLINT_BIT_COUNT(len) + 10;
}

void orb_cert_mpoly_arb(arb_t res, const fmpq_mpoly_t p, arb_srcptr x,
                        const fmpq_mpoly_ctx_t ctx, slong prec)
{
    slong nv = ctx->zctx->minfo->nvars, len = fmpq_mpoly_length(p, ctx);
    slong i, j;
    ulong * e = malloc(sizeof(ulong) * (nv + 1));
    fmpq_t q;
    arb_t t, u;
    fmpq_init(q);
    arb_init(t);
    arb_init(u);
    arb_zero(res);
    for (i = 0; i < len; i++)
    {
        fmpq_mpoly_get_term_coeff_fmpq(q, p, i, ctx);
        fmpq_mpoly_get_term_exp_ui(e, p, i, ctx);
        arb_set_fmpq(t, q, prec);
        for (j = 0; j < nv; j++)
            if (e[j] != 0)
            {
                arb_pow_ui(u, x + j, e[j], prec);
                arb_mul(t, t, u, prec);
            }
        arb_add(res, res, t, prec);
    }
    arb_clear(t);
    arb_clear(u);
    fmpq_clear(q);
    free(e);
}

/* Reads a list NAME=VALUE,... into a model; 1 after printing. */
static int read_list(orb_model_t tmp, const char * list, const char * opt,
                     const char * job)
{
    orb_err_t err;
    if (orb_model_set_list(tmp, list, err))
    {
        fprintf(stderr, "orbital: %s: %s: %s\n", job, opt, err->msg);
        return 1;
    }
    return 0;
}

void orb_cert_eval_exact(fmpq_t r, const fmpq_mpoly_t p, const fmpq * vals,
                         slong nvars, const fmpq_mpoly_ctx_t ctx)
{
    fmpq ** v = malloc(sizeof(fmpq *) * (nvars + 1));
    slong i;
    for (i = 0; i < nvars; i++)
        v[i] = (fmpq *) vals + i;
    fmpq_mpoly_evaluate_all_fmpq(r, p, v, ctx);
    free(v);
}

int orb_cert_point_from_inputs(orb_cert_t c, const orb_branch_t b,
                               const orb_derived_t d, const char * job)
{
    slong n = d->sys->nvars + 1;
    fmpq * vals = _fmpq_vec_init(n);
    int * given = calloc(n, sizeof(int));
    int bad = orb_cert_values(c, vals, given, c->in.set, d->sys, b, job)
              || orb_cert_point(c, b, d, vals, job);
    _fmpq_vec_clear(vals, n);
    free(given);
    return bad;
}

int orb_cert_point(orb_cert_t c, const orb_branch_t b, const orb_derived_t d,
                   const fmpq * vals, const char * job)
{
    const orb_polysys_struct * S = d->sys;
    slong i, k;
    fmpq_t num, den;
    int bad = 0;

    c->nvars = S->nvars;
    c->neqs = S->neqs;
    c->names = malloc(sizeof(char *) * (S->nvars + 1));
    for (i = 0; i < S->nvars; i++)
        c->names[i] = strdup(S->names[i]);
    c->point = _fmpq_vec_init(S->nvars);
    c->point_ok = 1;
    if (b->tri->len > 0 && c->box != NULL)
    {
        fprintf(stderr, "orbital: %s: branch %s has triangular relations;"
                " a box is not certified on it (give numbers that solve"
                " them)\n", job, b->id);
        return 1;
    }
    for (i = 0; i < S->nvars; i++)
        if (!orb_branch_is_dependent(b, i))
            fmpq_set(c->point + i, vals + i);
    if (c->alg != NULL)
        return orb_cert_alg_point(c, b, d, job);
    fmpq_init(num);
    fmpq_init(den);
    for (k = 0; k < b->nrel; k++)
    {
        orb_cert_eval_exact(num, b->rel_num->p + k, c->point, S->nvars,
                            S->ctx);
        orb_cert_eval_exact(den, b->rel_den->p + k, c->point, S->nvars,
                            S->ctx);
        if (fmpq_is_zero(den))
        {
            c->point_ok = 0;
            snprintf(c->point_why, sizeof(c->point_why), "the denominator"
                     " of the relation of %s vanishes at the point (exact)",
                     S->names[b->rel_var[k]]);
            break;
        }
        fmpq_div(c->point + b->rel_var[k], num, den);
    }
    /* the values given must solve the triangular relations exactly:
       the branch has no other rational points */
    for (k = 0; k < b->tri->len && c->point_ok && !bad; k++)
    {
        orb_cert_eval_exact(num, b->tri->p + k, c->point, S->nvars, S->ctx);
        if (!fmpq_is_zero(num))
        {
            char * s = fmpq_get_str(NULL, 10, num);
            fprintf(stderr, "orbital: %s: the values are not on branch %s:"
                    " its triangular relation in %s is %.60s%s there, not 0"
                    " (give values that solve it exactly)\n", job, b->id,
                    S->names[b->tri_var[k]], s, strlen(s) > 60 ? "..." : "");
            flint_free(s);
            bad = 1;
        }
    }
    fmpq_clear(num);
    fmpq_clear(den);
    if (bad)
        return 1;
    if (c->in.perturb != NULL || c->in.force != NULL)
    {
        int pass;
        for (pass = 0; pass < 2 && !bad; pass++)
        {
            const char * list = pass ? c->in.force : c->in.perturb;
            const char * opt = pass ? "--force" : "--perturb";
            orb_model_t tmp;
            if (list == NULL)
                continue;
            orb_model_init(tmp);
            orb_model_declare_constants(tmp, S);
            bad = read_list(tmp, list, opt, job);
            for (k = 0; k < orb_model_nparams(tmp) && !bad; k++)
            {
                const char * nm = orb_model_param_name(tmp, k);
                if (!tmp->known[k])
                    continue;
                i = orb_polysys_var(S, nm);
                if (i < 0 || orb_branch_is_dependent(b, i) != pass)
                {
                    fprintf(stderr, "orbital: %s: %s: %s is not a %s"
                            " unknown of branch %s\n", job, opt, nm,
                            pass ? "dependent" : "free", b->id);
                    bad = 1;
                }
                else if (pass)
                    fmpq_set(c->point + i, tmp->value + k);
                else
                    fmpq_add(c->point + i, c->point + i, tmp->value + k);
            }
            orb_model_clear(tmp);
        }
    }
    return bad;
}

void orb_cert_stmt_system(orb_cert_t c, const orb_derived_t d,
                          const orb_branch_t b)
{
    orb_cert_stmt_struct * st = c->st + 0;
    orb_cert_system_hash(c->hash, d->sys);
    if (b->open)
    {
        st->status = ORB_CERT_NOTPROVEN;
        snprintf(st->reason, sizeof(st->reason), "not proven: the branch"
                 " is open (the solver stopped before closing it)");
    }
    else if (orb_branch_check(b, d->sys->eqs, d->sys->neqs, d->sys->ctx))
    {
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven: each of the %ld"
                 " equations (system hash %s) vanishes identically after"
                 " substituting the %ld relations (exact FLINT"
                 " arithmetic)", (long) d->sys->neqs, c->hash,
                 (long) b->nrel);
    }
    else
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: an equation"
                 " does not vanish after substituting the relations");
    }
}

/* Sets x[] to balls of the point at prec bits. */
static arb_ptr point_balls(const orb_cert_t c)
{
    arb_ptr x = _arb_vec_init(c->nvars + 1);
    slong i;
    for (i = 0; i < c->nvars; i++)
        arb_set_fmpq(x + i, c->point + i, c->prec + 256);
    return x;
}

void orb_cert_stmt_equations(orb_cert_t c, const orb_derived_t d)
{
    orb_cert_stmt_struct * st = c->st + 1;
    const orb_polysys_struct * S = d->sys;
    arb_ptr x;
    arb_t v;
    fmpq_t q;
    mag_t tol, r;
    slong i, bad = -1, wide = -1;
    char name[96];

    if (!c->point_ok)
    {
        st->status = ORB_CERT_NOTPROVEN;
        snprintf(st->reason, sizeof(st->reason), "not proven: the point"
                 " is undefined (%s)", c->point_why);
        return;
    }
    x = point_balls(c);
    arb_init(v);
    fmpq_init(q);
    mag_init(tol);
    mag_init(r);
    mag_set_ui(tol, 10);
    mag_pow_ui_lower(tol, tol, c->in.digits);
    mag_inv_lower(tol, tol);    /* tol <= 10^-digits */
    for (i = 0; i < S->neqs; i++)
    {
        orb_cert_eval_exact(q, S->eqs + i, c->point, S->nvars, S->ctx);
        orb_cert_mpoly_arb(v, S->eqs + i, x, S->ctx, c->prec
                           + orb_cert_guard_bits(S->eqs + i, S->ctx));
        arb_get_mag(r, v);
        if (mag_cmp(r, tol) > 0)
        {
            /* once more with the bits the radius asks for, at most 64 */
            slong extra = (slong) (mag_get_d_log2_approx(r)
                                   + 3.33 * c->in.digits + 10);
            extra = FLINT_MAX(0, FLINT_MIN(extra, 64));
            orb_cert_mpoly_arb(v, S->eqs + i, x, S->ctx, c->prec + extra
                               + orb_cert_guard_bits(S->eqs + i, S->ctx));
        }
        snprintf(name, sizeof(name), "equation %ld (%s)", (long) i + 1,
                 S->eq_origin[i]);
        orb_cert_add_ball(st, name, v, q);
        if (bad < 0 && (!fmpq_is_zero(q) || !arb_contains_zero(v)))
            bad = i;
        arb_get_mag(r, v);
        if (wide < 0 && mag_cmp(r, tol) > 0)
            wide = i;
    }
    if (bad >= 0)
    {
        orb_cert_ball_struct * e = st->balls + bad;
        char * s = arb_get_str(e->ball, 20, 0);
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: %s is %s at"
                 " the point (exact), its ball %s %s 0", e->name, e->exact,
                 s, arb_contains_zero(e->ball) ? "contains" : "excludes");
        flint_free(s);
    }
    else if (wide >= 0)
    {
        st->status = ORB_CERT_NOTPROVEN;
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of"
                 " %s contains 0 but its radius exceeds 10^-%ld at %ld bits"
                 " (precision too low); the exact value is 0",
                 st->balls[wide].name, (long) c->in.digits, (long) c->prec);
    }
    else
    {
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven: each of the %ld"
                 " equations evaluates exactly to 0 at the exact rational"
                 " point, and its Arb ball at %ld bits (plus guard bits for"
                 " its coefficients and terms) contains 0 with |ball| <="
                 " 10^-%ld", (long) S->neqs, (long) c->prec,
                 (long) c->in.digits);
    }
    _arb_vec_clear(x, c->nvars + 1);
    arb_clear(v);
    fmpq_clear(q);
    mag_clear(tol);
    mag_clear(r);
}

/* Adds ball and exact value of p (in S's ctx) named name; returns 1 if
   exactly zero, 2 if the ball does not exclude 0, else 0. */
static int one_nonzero(orb_cert_stmt_struct * st, const char * name,
                       const fmpq_mpoly_t p, const orb_cert_t c,
                       arb_srcptr x, const fmpq_mpoly_ctx_t ctx)
{
    arb_t v;
    fmpq_t q;
    int r;
    arb_init(v);
    fmpq_init(q);
    orb_cert_eval_exact(q, p, c->point, c->nvars, ctx);
    orb_cert_mpoly_arb(v, p, x, ctx, c->prec + orb_cert_guard_bits(p, ctx));
    orb_cert_add_ball(st, name, v, q);
    r = fmpq_is_zero(q) ? 1 : arb_contains_zero(v) ? 2 : 0;
    arb_clear(v);
    fmpq_clear(q);
    return r;
}

const fmpq_mpoly_struct * orb_cert_condition(char * name, size_t len,
                                              slong i, const orb_branch_t b,
                                              const orb_polysys_t S)
{
    char * s;
    if (i >= b->nz->len)
    {
        snprintf(name, len, "system condition %.100s != 0",
                 S->nonzero_origin[i - b->nz->len]);
        return S->nonzero + (i - b->nz->len);
    }
    s = fmpq_mpoly_get_str_pretty(b->nz->p + i, (const char **) S->names,
                                  S->ctx);
    snprintf(name, len, "branch condition %.100s != 0", s);
    flint_free(s);
    return b->nz->p + i;
}

void orb_cert_stmt_nonzero(orb_cert_t c, const orb_derived_t d,
                           const orb_branch_t b)
{
    orb_cert_stmt_struct * st = c->st + 2;
    const orb_polysys_struct * S = d->sys;
    arb_ptr x;
    slong i, n = 0;
    int r, worst = 0;
    char name[160], first[160] = "";

    if (!c->point_ok)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: %s; it is a"
                 " product of nonzero conditions of the branch",
                 c->point_why);
        return;
    }
    x = point_balls(c);
    for (i = 0; i < b->nz->len + S->nnonzero; i++)
    {
        const fmpq_mpoly_struct * p = orb_cert_condition(name, sizeof(name),
                                                         i, b, S);
        r = one_nonzero(st, name, p, c, x, S->ctx);
        n++;
        if (r == 1 && worst != 1)
            strcpy(first, name);
        else if (r == 2 && worst == 0)
            strcpy(first, name);
        if (r == 1 || (r == 2 && worst == 0))
            worst = r;
    }
    if (worst == 1)
    {
        st->status = ORB_CERT_DISPROVEN;
        snprintf(st->reason, sizeof(st->reason), "disproven: the %s"
                 " vanishes at the point (exact): the point is degenerate",
                 first);
    }
    else if (worst == 2)
    {
        st->status = ORB_CERT_NOTPROVEN;
        snprintf(st->reason, sizeof(st->reason), "not proven: the ball of"
                 " %s contains 0 at %ld bits (precision too low; exactly"
                 " it is nonzero)", first, (long) c->prec);
    }
    else if (n == 0)
    {
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven: the branch and"
                 " the system record no nonzero conditions (vacuous)");
    }
    else
    {
        st->status = ORB_CERT_PROVEN;
        snprintf(st->reason, sizeof(st->reason), "proven: each of the %ld"
                 " conditions is exactly nonzero at the point and its Arb"
                 " ball excludes 0", (long) n);
    }
    if (st->status != ORB_CERT_DISPROVEN)
    {
        /* and (5) is defined on the orbit there */
        slong z = orb_cert_orbit_zero(c, d);
        size_t len = strlen(st->reason);
        if (z >= 0)
        {
            st->status = ORB_CERT_DISPROVEN;
            snprintf(st->reason, sizeof(st->reason), "disproven: %s vanishes"
                     " identically on the orbit at the point (exact): (5) is"
                     " not defined on it", d->orbit[z].name);
        }
        else
            snprintf(st->reason + len, sizeof(st->reason) - len, "; the %ld"
                     " conditions not identically zero on the orbit (rho,"
                     " 2D(U + h), the cleared denominators) are not, reduced"
                     " modulo the orbit at the point (exact)",
                     (long) d->norbit);
    }
    _arb_vec_clear(x, c->nvars + 1);
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* The motion of statement 4 keeps to the circle only where the point (or
   every point of the box) is on the branch: unless statements 1 and 2 are
   proven, statements 4 and 5 are not proven either (their computation stands, its claim does
   not), and statement 6 has no motion to check. */
static void gate_motion(orb_cert_t c)
{
    int k;
    if (c->st[0].status == ORB_CERT_PROVEN
        && c->st[1].status == ORB_CERT_PROVEN)
        return;
    for (k = 3; k <= 4; k++)
    {
        c->st[k].status = ORB_CERT_NOTPROVEN;
        snprintf(c->st[k].reason, sizeof(c->st[k].reason), "not proven:"
                 " statements 1 and 2 (the point on the branch) are not both"
                 " proven, so the circle need not be invariant there");
    }
    c->motion = 0;
}


int orb_certify(orb_cert_t c, const orb_model_t m, const orb_derived_t d,
                const orb_branch_t b)
{
    double t0 = now_ms();
    c->prec = c->in.prec > 0 ? c->in.prec : orb_cert_prec(c->in.digits);
    orb_cert_stmt_system(c, d, b);
    /* on the circle at a rational point whose gamma1dot^2 is not the
       circle's quartic over a constant (A != B, or 2D(U + h) odd in
       gamma2), the forms of the plane gamma3 = c + 0 gamma1 */
    c->circle_plane = orb_derived_is_circle(d) && !c->in.circulating
                      && c->box == NULL && c->alg == NULL && c->point_ok
                      && !orb_cert_circle_forms(c, d);
    if (!orb_derived_is_circle(d) || c->in.circulating || c->circle_plane)
    {
        /* another orbit: statements 2 and 3 as on the circle, then those
           of certify_curve.c; boxes are for the circle only */
        if (c->box != NULL)
        {
            slong k;
            for (k = 1; k < ORB_CERT_NSTMT; k++)
                snprintf(c->st[k].reason, sizeof(c->st[k].reason), "not"
                         " proven: a box is certified on the circle gamma3 ="
                         " c only");
            c->ms = now_ms() - t0;
            return 0;
        }
        if (c->alg != NULL)
        {
            orb_cert_alg_equations(c, d);
            orb_cert_alg_nonzero(c, d, b);
        }
        else
        {
            orb_cert_stmt_equations(c, d);
            orb_cert_stmt_nonzero(c, d, b);
        }
        orb_cert_curve_statements(c, m, d);
        c->ms = now_ms() - t0;
        return 0;
    }
    if (c->box != NULL)
    {
        orb_cert_box_prepare(c, d, b);
        orb_cert_box_equations(c, d, b);
        orb_cert_box_nonzero(c, d, b);
        orb_cert_box_motion(c, d, b);
        gate_motion(c);
    }
    else
    {
        orb_cert_stmt_equations(c, d);
        orb_cert_stmt_nonzero(c, d, b);
        orb_cert_stmt_motion(c, d);
        gate_motion(c);
    }
    orb_cert_stmt_orbit(c, m, d);
    c->ms = now_ms() - t0;
    return 0;
}
