/* explore_known.c: the known solutions of data/known/ against a run. */
#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include "explore.h"

static int cmp_str(const void * p, const void * q)
{
    return strcmp(*(char * const *) p, *(char * const *) q);
}

/* Returns NULL if k fits the run, else why not (static text or in buf). */
static const char * fits(const orb_known_t k, const orb_model_t m,
                         const orb_ansatz_t a, int has_circ, char * buf,
                         size_t n)
{
    orb_model_t mk;
    orb_ansatz_t ak;
    orb_err_t e;
    int i, same = 1;
    if (k->needs)
    {
        snprintf(buf, n, "not compared: needs %s", k->needs);
        return buf;
    }
    orb_model_init(mk);
    if (orb_model_read_file(mk, k->model, e))
    {
        snprintf(buf, n, "not compared: %.900s", e->msg);
        orb_model_clear(mk);
        return buf;
    }
    same = strcmp(mk->V, m->V) == 0;
    for (i = 0; i < 3; i++)
        same = same && strcmp(mk->l[i], m->l[i]) == 0;
    orb_model_clear(mk);
    if (!same)
    {
        snprintf(buf, n, "not compared: its model (%s) has another V or l",
                 k->model);
        return buf;
    }
    orb_ansatz_init(ak);
    same = orb_ansatz_parse_poly(ak, k->ansatz, e) == 0
           && strcmp(ak->rhs, a->rhs) == 0;
    orb_ansatz_clear(ak);
    if (!same)
    {
        snprintf(buf, n, "not compared: its ansatz is %s, this run's"
                 " gamma3 = %s", k->ansatz, a->rhs);
        return buf;
    }
    if (k->circulating && !has_circ)
        return "not compared: it lies in the circulating case; run with"
               " --circulating";
    return NULL;
}

int _orb_explore_known(orb_explore_t x, const orb_explore_opts_struct * o,
                       const orb_model_t m, const orb_ansatz_t a,
                       const orb_derived_t d, const orb_solve_result_t sys,
                       const orb_solve_result_t circ, orb_err_t err)
{
    DIR * dir = opendir(o->known_dir);
    struct dirent * e;
    char ** files = NULL, line[2048], buf[1024];
    slong nf = 0, i, j;
    orb_rand_t r;
    (void) err;
    orb_rand_init(r, o->seed);
    if (dir == NULL)
    {
        snprintf(line, sizeof(line), "%s: cannot open: no known solution"
                 " compared", o->known_dir);
        orb_xstrs_push(&x->known, line);
        return 0;
    }
    while ((e = readdir(dir)) != NULL)
    {
        size_t n = strlen(e->d_name);
        if (n > 4 && strcmp(e->d_name + n - 4, ".txt") == 0)
        {
            files = realloc(files, sizeof(char *) * (nf + 1));
            files[nf] = malloc(strlen(o->known_dir) + n + 2);
            sprintf(files[nf++], "%s/%s", o->known_dir, e->d_name);
        }
    }
    closedir(dir);
    qsort(files, nf, sizeof(char *), cmp_str);
    for (i = 0; i < nf; i++)
    {
        orb_known_t k;
        orb_err_t ek;
        const char * why;
        orb_known_init(k);
        if (orb_known_read(k, files[i], ek))
        {
            snprintf(line, sizeof(line), "%s: not read: %s", files[i],
                     ek->msg);
            orb_xstrs_push(&x->known, line);
        }
        else if ((why = fits(k, m, a, circ != NULL, buf, sizeof(buf))))
        {
            snprintf(line, sizeof(line), "%s (%s): %s", k->name, files[i],
                     why);
            orb_xstrs_push(&x->known, line);
        }
        else
        {
            const orb_solve_result_struct * res = k->circulating ? circ
                                                                 : sys;
            const orb_polysys_struct * S = k->circulating ? d->circ
                                                          : d->sys;
            slong off = k->circulating ? sys->len : 0, hits = 0;
            size_t n;
            orb_known_match_t mr;
            orb_known_match_init(mr);
            if (orb_known_match(mr, k, d, m, a, S, res, r, ek))
                snprintf(line, sizeof(line), "%s (%s): not compared: %s",
                         k->name, files[i], ek->msg);
            else
            {
                char fr[64] = "";
                if (k->has_frame)
                {
                    strcpy(fr, "; relabelled from frame = ");
                    orb_frame_get_str(fr + strlen(fr), 32, k->frame);
                }
                n = snprintf(line, sizeof(line), "%s (%s, %s%s):", k->name,
                             files[i], k->title ? k->title : "", fr);
                for (j = 0; j < res->len && n < sizeof(line); j++)
                    if (mr->kind[j] != ORB_MATCH_NONE)
                    {
                        snprintf(buf, sizeof(buf), "%s: %s", k->name,
                                 orb_known_match_word(mr->kind[j]));
                        orb_xstrs_push(&x->b[off + j].match, buf);
                        n += snprintf(line + n, sizeof(line) - n, "%s"
                                      " branch %s (%s)", hits ? "," : "",
                                      res->b[j].id,
                                      orb_known_match_word(mr->kind[j]));
                        hits++;
                    }
                if (hits == 0 && n < sizeof(line))
                    snprintf(line + n, sizeof(line) - n, " NOT FOUND: %s",
                             mr->parametrised ? "its family solves the"
                             " system but lies in no branch" : mr->why);
                else if (n < sizeof(line) && mr->dim >= 0)
                    snprintf(line + n, sizeof(line) - n, "; family of"
                             " dimension %ld", (long) mr->dim);
            }
            orb_xstrs_push(&x->known, line);
            orb_known_match_clear(mr);
        }
        orb_known_clear(k);
        free(files[i]);
    }
    free(files);
    orb_xstrs_push(&x->notes, "Matching is exact and in the convention of"
        " each known file: its relations, with this run's given values,"
        " are substituted into the coefficient system and into each"
        " branch (doc/known.md).  Symmetries: a family stated with s, k on"
        " the axis of symmetry (Lagrange, Staude) is invariant under the"
        " turn about it, so nothing is lost; a family stated in a"
        " normalised frame (the paper's K23 = 0) is compared with the"
        " run's branches as they are, so run with --normalise (K23 = 0,"
        " as orbital solve) to compare it modulo the turn.  The turns by pi"
        " about the axes and time reversal are proven symmetries of the"
        " system, so a family that solves it lies in a branch as stated;"
        " they do not move the axis of the ansatz: a file stated in other"
        " axes says so with its frame key and its relations are relabelled"
        " exactly on reading.");
    return 0;
}
