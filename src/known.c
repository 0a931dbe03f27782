/* known.c: the reader of data/known/NAME.txt (doc/known.md). */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>
#include "known.h"

void orb_known_init(orb_known_t k)
{
    memset(k, 0, sizeof(orb_known_struct));
}

void orb_known_clear(orb_known_t k)
{
    slong i;
    free(k->path); free(k->name); free(k->title); free(k->source);
    free(k->model); free(k->ansatz); free(k->set); free(k->convention);
    free(k->orbit); free(k->needs); free(k->note);
    for (i = 0; i < k->nparam; i++)
        free(k->param[i]);
    for (i = 0; i < k->nconst; i++)
        free(k->consts[i]);
    free(k->consts);
    for (i = 0; i < k->nrel; i++)
    {
        free(k->rel_lhs[i]);
        free(k->rel_rhs[i]);
    }
    free(k->param); free(k->rel_lhs); free(k->rel_rhs); free(k->rel_line);
    orb_known_init(k);
}

static char * dup_n(const char * s, size_t n)
{
    char * t = malloc(n + 1);
    memcpy(t, s, n);
    t[n] = '\0';
    return t;
}

/* Appends text to *field (joined by a space): long texts may take several
   lines with the same key. */
static void append(char ** field, const char * text)
{
    size_t n = *field ? strlen(*field) : 0;
    *field = realloc(*field, n + strlen(text) + 2);
    if (n)
        (*field)[n++] = ' ';
    strcpy(*field + n, text);
}

static int is_ident(const char * s)
{
    if (!isalpha((unsigned char) *s) && *s != '_')
        return 0;
    for (s++; *s; s++)
        if (!isalnum((unsigned char) *s) && *s != '_')
            return 0;
    return 1;
}

static int is_const(const orb_known_t k, const char * s)
{
    slong i;
    for (i = 0; i < k->nconst; i++)
        if (strcmp(k->consts[i], s) == 0)
            return 1;
    return 0;
}

/* Checks that text parses with the names of doc/models.md and the family
   parameters of k; sets *col (0-based in text) on error. */
static int check_expr(const orb_known_t k, const char * text, size_t * col,
                      orb_err_t err, const char * where)
{
    const char ** allowed = malloc(sizeof(char *)
                                   * (ORB_NPARAMS + k->nparam + k->nconst
                                      + 1));
    sym_expr e = NULL;
    slong i, n = 0;
    int st;
    for (i = 0; i < ORB_NPARAMS; i++)
        allowed[n++] = orb_param_names[i];
    for (i = 0; i < k->nparam; i++)
        allowed[n++] = k->param[i];
    for (i = 0; i < k->nconst; i++)
        allowed[n++] = k->consts[i];
    st = sym_parse_strict(&e, text, allowed, n);
    free(allowed);
    sym_free(e);
    if (st == 0)
        return 0;
    *col = sym_last_error_column() ? sym_last_error_column() - 1 : 0;
    orb_err_set(err, "%s: %s", where, sym_last_error());
    return 1;
}

/* Rewrites the relations of k from the source's axes in the tool's: a
   left side NAME' = sign NAME becomes NAME, the sign moving right. */
static int map_relations(orb_known_t k, orb_err_t err)
{
    slong i;
    for (i = 0; i < k->nrel; i++)
    {
        int pi = orb_param_index(k->rel_lhs[i]), sg = 1;
        char * rhs = malloc(strlen(k->rel_rhs[i]) + 4), * out;
        orb_err_t e2;
        if (pi >= 0)            /* else an ansatz constant: the tool's own */
        {
            pi = orb_frame_param(&sg, pi, k->frame);
            free(k->rel_lhs[i]);
            k->rel_lhs[i] = dup_n(orb_param_names[pi],
                                  strlen(orb_param_names[pi]));
        }
        sprintf(rhs, sg < 0 ? "-(%s)" : "%s", k->rel_rhs[i]);
        if (orb_frame_map_expr(&out, rhs, k->frame, e2))
        {
            free(rhs);
            return orb_err_set(err, "%s:%ld: frame: %s", k->path,
                               (long) k->rel_line[i], e2->msg);
        }
        free(rhs);
        free(k->rel_rhs[i]);
        k->rel_rhs[i] = out;
    }
    return 0;
}

/* Handles one "key = value" line; val_col is the 0-based column of val. */
static int line_kv(orb_known_t k, const char * key, char * val,
                   size_t val_col, size_t * col, orb_err_t err)
{
    char ** text = NULL;
    int repeat = 0;
    *col = val_col;
    if (strcmp(key, "name") == 0) text = &k->name;
    else if (strcmp(key, "title") == 0) text = &k->title, repeat = 1;
    else if (strcmp(key, "source") == 0) text = &k->source, repeat = 1;
    else if (strcmp(key, "model") == 0) text = &k->model;
    else if (strcmp(key, "ansatz") == 0) text = &k->ansatz;
    else if (strcmp(key, "set") == 0) text = &k->set;
    else if (strcmp(key, "convention") == 0) text = &k->convention, repeat = 1;
    else if (strcmp(key, "orbit") == 0) text = &k->orbit, repeat = 1;
    else if (strcmp(key, "needs") == 0) text = &k->needs;
    else if (strcmp(key, "note") == 0) text = &k->note, repeat = 1;
    if (text)
    {
        if (*text && !repeat)
            return orb_err_set(err, "key '%s' given twice", key);
        if (text == &k->name && !is_ident(val) && strchr(val, '-') == NULL)
            return orb_err_set(err, "name '%s': letters, digits, '-', '_'",
                               val);
        if (text == &k->set)
        {
            orb_model_t m;
            orb_ansatz_t a;
            orb_err_t e2;
            int bad;
            orb_model_init(m);
            orb_ansatz_init(a);
            if (k->ansatz == NULL || orb_ansatz_parse_poly(a, k->ansatz, e2))
                orb_ansatz_set_circle(a);
            bad = orb_ansatz_set_list(a, m, val, e2);
            orb_ansatz_clear(a);
            orb_model_clear(m);
            if (bad)
                return orb_err_set(err, "set: %s", e2->msg);
        }
        append(text, val);
        if (text == &k->ansatz)
        {
            /* its constants may be named in relations; an ansatz this
               build cannot read is reported when the file is used */
            orb_ansatz_t a;
            orb_err_t e2;
            slong i;
            orb_ansatz_init(a);
            if (orb_ansatz_parse_poly(a, val, e2) == 0)
                for (i = 0; i < a->nconst; i++)
                    if (orb_param_index(a->names[i]) < 0)
                    {
                        k->consts = realloc(k->consts, sizeof(char *)
                                            * (k->nconst + 1));
                        k->consts[k->nconst++] = dup_n(a->names[i],
                                                 strlen(a->names[i]));
                    }
            orb_ansatz_clear(a);
        }
        return 0;
    }
    if (strcmp(key, "expect") == 0)
    {
        static const char * const w[] = {"equal", "subfamily", "inside"};
        int i;
        for (i = 0; i < 3 && strcmp(val, w[i]) != 0; i++)
            ;
        if (i == 3)
            return orb_err_set(err, "expect must be 'equal', 'subfamily'"
                               " or 'inside', not '%s'", val);
        k->expect = i + 1;
        return 0;
    }
    if (strcmp(key, "frame") == 0)
    {
        if (k->has_frame)
            return orb_err_set(err, "key 'frame' given twice");
        if (orb_frame_parse(k->frame, val, col, err))
        {
            *col += val_col;
            return 1;
        }
        k->has_frame = 1;
        return 0;
    }
    if (strcmp(key, "case") == 0)
    {
        if (strcmp(val, "circulating") == 0)
            k->circulating = 1;
        else if (strcmp(val, "generic") != 0)
            return orb_err_set(err, "case must be 'generic' or"
                               " 'circulating', not '%s'", val);
        return 0;
    }
    if (strcmp(key, "param") == 0)
    {
        char * p = val, * q;
        for (;;)
        {
            char * name;
            while (*p == ' ' || *p == ',')
                p++;
            if (!*p)
                break;
            for (q = p; *q && *q != ',' && *q != ' '; q++)
                ;
            name = dup_n(p, q - p);
            *col = val_col + (p - val);
            if (!is_ident(name) || orb_param_index(name) >= 0
                || strncmp(name, "gamma", 5) == 0)
            {
                orb_err_set(err, "param '%s' must be a new name (not a"
                            " parameter of doc/models.md or gamma)", name);
                free(name);
                return 1;
            }
            k->param = realloc(k->param, sizeof(char *) * (k->nparam + 1));
            k->param[k->nparam++] = name;
            p = q;
        }
        return 0;
    }
    if (strcmp(key, "relation") == 0)
    {
        char * eq = strchr(val, '='), * lhs, * rhs, * e;
        size_t off;
        if (eq == NULL)
            return orb_err_set(err, "relation: expected 'NAME = EXPR'");
        e = eq;
        while (e > val && e[-1] == ' ')
            e--;
        lhs = dup_n(val, e - val);
        if (orb_param_index(lhs) < 0 && !is_const(k, lhs))
        {
            orb_err_set(err, "relation: '%s' is not a parameter of"
                        " doc/models.md or a constant of the ansatz", lhs);
            free(lhs);
            return 1;
        }
        for (rhs = eq + 1; *rhs == ' '; rhs++)
            ;
        off = rhs - val;
        if (*rhs == '\0')
        {
            free(lhs);
            *col = val_col + off;
            return orb_err_set(err, "relation: empty right side");
        }
        if (check_expr(k, rhs, col, err, "relation"))
        {
            *col += val_col + off;
            free(lhs);
            return 1;
        }
        k->rel_lhs = realloc(k->rel_lhs, sizeof(char *) * (k->nrel + 1));
        k->rel_rhs = realloc(k->rel_rhs, sizeof(char *) * (k->nrel + 1));
        k->rel_line = realloc(k->rel_line, sizeof(slong) * (k->nrel + 1));
        k->rel_lhs[k->nrel] = lhs;
        k->rel_rhs[k->nrel] = dup_n(rhs, strlen(rhs));
        k->nrel++;
        return 0;
    }
    *col = 0;
    return orb_err_set(err, "unknown key '%s' (doc/known.md)", key);
}

int orb_known_read(orb_known_t k, const char * path, orb_err_t err)
{
    FILE * fp = fopen(path, "r");
    char buf[4096];
    slong line = 0;
    static const char * const req[] = {"name", "source", "model", "ansatz"};
    int have_case = 0, i;

    orb_known_clear(k);
    if (fp == NULL)
        return orb_err_set(err, "%s: cannot open", path);
    k->path = dup_n(path, strlen(path));
    while (fgets(buf, sizeof(buf), fp))
    {
        char * p = buf, * eq, * key, * val, * e;
        size_t col = 0, n = strlen(buf);
        orb_err_t e2;
        line++;
        if (n && buf[n - 1] != '\n' && !feof(fp))
        {
            fclose(fp);
            return orb_err_set(err, "%s:%ld:1: line too long", path,
                               (long) line);
        }
        if ((e = strchr(buf, '#')) != NULL)
            *e = '\0';
        for (e = buf + strlen(buf); e > buf && isspace((unsigned char) e[-1]);)
            *--e = '\0';
        while (*p == ' ' || *p == '\t')
            p++;
        if (*p == '\0')
            continue;
        if ((eq = strchr(p, '=')) == NULL)
        {
            fclose(fp);
            return orb_err_set(err, "%s:%ld:%ld: expected 'key = value'",
                               path, (long) line, (long) (p - buf + 1));
        }
        for (e = eq; e > p && isspace((unsigned char) e[-1]); e--)
            ;
        key = dup_n(p, e - p);
        for (val = eq + 1; *val == ' ' || *val == '\t'; val++)
            ;
        if (*val == '\0')
        {
            orb_err_set(err, "%s:%ld:%ld: '%s' has no value", path,
                        (long) line, (long) (val - buf + 1), key);
            free(key);
            fclose(fp);
            return 1;
        }
        have_case |= (strcmp(key, "case") == 0);
        if (strcmp(key, "relation") == 0)
            k->rel_line = realloc(k->rel_line,
                                  sizeof(slong) * (k->nrel + 1));
        if (line_kv(k, key, val, val - buf, &col, e2))
        {
            orb_err_set(err, "%s:%ld:%ld: %s", path, (long) line,
                        (long) (col + 1), e2->msg);
            free(key);
            fclose(fp);
            return 1;
        }
        if (strcmp(key, "relation") == 0)
            k->rel_line[k->nrel - 1] = line;
        free(key);
    }
    fclose(fp);
    for (i = 0; i < 4; i++)
    {
        char * const * f[] = {&k->name, &k->source, &k->model, &k->ansatz};
        if (*f[i] == NULL)
            return orb_err_set(err, "%s: required key '%s' missing", path,
                               req[i]);
    }
    if (!have_case)
        return orb_err_set(err, "%s: required key 'case' missing", path);
    if (k->nrel == 0)
        return orb_err_set(err, "%s: no relation given", path);
    return k->has_frame ? map_relations(k, err) : 0;
}
