/* known_model.c: the model and ansatz a known solution is stated for. */
#include <stdlib.h>
#include <string.h>
#include "known.h"

int orb_known_model(orb_model_t m, orb_ansatz_t a, const orb_known_t k,
                    const char * root, orb_err_t err)
{
    char path[4096];
    int changed = 1;
    slong i;
    if (k->model[0] == '/' || root == NULL)
        snprintf(path, sizeof(path), "%s", k->model);
    else
        snprintf(path, sizeof(path), "%s/%s", root, k->model);
    if (orb_model_read_file(m, path, err)
        || orb_ansatz_parse_poly(a, k->ansatz, err)
        || (k->set && orb_ansatz_set_list(a, m, k->set, err)))
        return 1;
    while (changed)
    {
        changed = 0;
        for (i = 0; i < k->nrel; i++)
        {
            int pi = orb_param_index(k->rel_lhs[i]), st;
            slong ci = orb_ansatz_const_index(a, k->rel_lhs[i]), j;
            sym_expr e = NULL, t = NULL;
            fmpq_t x;
            if ((pi >= 0 && m->known[pi]) || (pi < 0 && (ci < 0
                || a->known[ci])) || sym_parse(&e, k->rel_rhs[i]))
            {
                sym_free(e);
                continue;
            }
            for (j = 0; j < ORB_NPARAMS + a->nconst; j++)
            {
                sym_expr u = NULL, v = NULL;
                if (j < ORB_NPARAMS && !m->known[j])
                    continue;
                if (j >= ORB_NPARAMS && !a->known[j - ORB_NPARAMS])
                    continue;
                if (j < ORB_NPARAMS)
                {
                    sym_symbol(&u, orb_param_names[j]);
                    orb_model_param_expr(&v, m, j, 1);
                }
                else
                {
                    sym_symbol(&u, a->names[j - ORB_NPARAMS]);
                    sym_set_fmpq(&v, a->value + j - ORB_NPARAMS);
                }
                sym_subs(&t, e, u, v);
                sym_free(e); sym_free(u); sym_free(v);
                e = t;
            }
            fmpq_init(x);
            {
                fmpq_mpoly_ctx_t c0;
                fmpq_mpoly_t p;
                fmpq_mpoly_ctx_init(c0, 0, ORD_LEX);
                fmpq_mpoly_init(p, c0);
                st = sym_normal(&t, e) == 0
                     && sym_get_fmpq_mpoly(p, t, NULL, 0, c0) == 0
                     && fmpq_mpoly_is_fmpq(p, c0);
                if (st)
                    fmpq_mpoly_get_fmpq(x, p, c0);
                fmpq_mpoly_clear(p, c0);
                fmpq_mpoly_ctx_clear(c0);
            }
            sym_free(e);
            sym_free(t);
            if (st)
            {
                char * s = fmpq_get_str(NULL, 10, x), buf[512];
                snprintf(buf, sizeof(buf), "%s=%s", k->rel_lhs[i], s);
                flint_free(s);
                if (orb_ansatz_set_list(a, m, buf, err))
                {
                    fmpq_clear(x);
                    return orb_err_set(err, "%s:%ld: %s", k->path,
                                       (long) k->rel_line[i], err->msg);
                }
                changed = 1;
            }
            fmpq_clear(x);
        }
    }
    return orb_ansatz_bind(a, m, err);
}
