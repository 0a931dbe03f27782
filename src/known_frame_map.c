/* known_frame_map.c: expressions and models carried from a source's axes
   to the tool's (known.h, doc/known.md). */
#include <stdlib.h>
#include <string.h>
#include "known.h"

#define NSUBS (ORB_NPARAMS + 3)

/* Sets vars[] to the source's names (the 24 parameters, then gamma1..3)
   and vals[] to their expressions in the tool's: sign times a name. */
static void frame_subs(sym_expr * vars, sym_expr * vals,
                       const orb_frame_t fr)
{
    static const char * const gam[3] = { ORB_GAMMA1, ORB_GAMMA2,
                                         ORB_GAMMA3 };
    int i, sg, j;
    for (i = 0; i < NSUBS; i++)
    {
        sym_expr t = NULL;
        if (i < ORB_NPARAMS)
        {
            j = orb_frame_param(&sg, i, fr);
            sym_symbol(vars + i, orb_param_names[i]);
            sym_symbol(&t, orb_param_names[j]);
        }
        else
        {
            j = i - ORB_NPARAMS;
            sg = fr->sign[j];
            sym_symbol(vars + i, gam[j]);
            sym_symbol(&t, gam[fr->perm[j]]);
        }
        if (sg < 0)
            sym_neg(vals + i, t);
        else
            sym_copy(vals + i, t);
        sym_free(t);
    }
}

static void subs_clear(sym_expr * vars, sym_expr * vals)
{
    int i;
    for (i = 0; i < NSUBS; i++)
    {
        sym_free(vars[i]);
        sym_free(vals[i]);
    }
}

/* Sets *res to text with every source name replaced at once; returns 0,
   or 1 if text does not parse. */
static int map_parsed(sym_expr * res, const char * text,
                      const orb_frame_t fr)
{
    sym_expr vars[NSUBS], vals[NSUBS], e = NULL;
    int bad = sym_parse(&e, text) != SYM_OK;
    frame_subs(vars, vals, fr);
    if (!bad)
        bad = sym_subs_list(res, e, NSUBS, vars, vals) != SYM_OK;
    sym_free(e);
    subs_clear(vars, vals);
    return bad;
}

int orb_frame_map_expr(char ** out, const char * text, const orb_frame_t fr,
                       orb_err_t err)
{
    sym_expr e = NULL;
    int bad = map_parsed(&e, text, fr)
              || sym_get_str(out, e, SYM_FORMAT_TEXT) != SYM_OK;
    sym_free(e);
    if (bad)
        return orb_err_set(err, "'%s' in the tool's axes: %s", text,
                           sym_last_error());
    return 0;
}

/* Returns 1 if mapped - sg * orig is identically zero (orig parsed from
   text). */
static int same_up_to(const sym_expr mapped, const char * text, int sg)
{
    sym_expr e = NULL, t = NULL, d = NULL;
    int zero = 0;
    if (sym_parse(&e, text) == SYM_OK
        && (sg < 0 ? sym_neg(&t, e) : sym_copy(&t, e)) == SYM_OK
        && sym_sub(&d, mapped, t) == SYM_OK
        && sym_is_zero(&zero, d) != SYM_OK)
        zero = 0;
    sym_free(e); sym_free(t); sym_free(d);
    return zero;
}

int orb_frame_check_model(const orb_model_t m, const orb_frame_t fr,
                          orb_err_t err)
{
    sym_expr e = NULL;
    int i, ok;
    ok = map_parsed(&e, m->V, fr) == 0 && same_up_to(e, m->V, 1);
    sym_free(e);
    if (!ok)
        return orb_err_set(err, "frame: the model's V = %s is not the same"
                           " function of gamma in the source's axes (its"
                           " parameters are not the components of vectors"
                           " and tensors): no relabelling applies", m->V);
    for (i = 0; i < 3; i++)
    {
        e = NULL;
        ok = map_parsed(&e, m->l[i], fr) == 0
             && same_up_to(e, m->l[fr->perm[i]], fr->det * fr->sign[i]);
        sym_free(e);
        if (!ok)
            return orb_err_set(err, "frame: the model's l%d = %s does not"
                               " follow l%d as a component of l (a"
                               " pseudovector) in the source's axes: no"
                               " relabelling applies", i + 1, m->l[i],
                               fr->perm[i] + 1);
    }
    return 0;
}
