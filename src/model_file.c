/* model_file.c: reading a model from a text file (doc/models.md). */
#include <ctype.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include "orbital.h"

/* Replaces *slot by a copy of s. */
static void replace(char ** slot, const char * s)
{
    size_t n = strlen(s) + 1;
    free(*slot);
    *slot = malloc(n);
    memcpy(*slot, s, n);
}

/* Declares the comma-separated names of value (the line "params =
   ...", value at column vcol).  Returns 0 or 1 with err set. */
static int declare_list(orb_model_t m, const char * value, const char * path,
                        int line, size_t vcol, orb_err_t err)
{
    const char * p = value;
    while (1)
    {
        const char * end = strchr(p, ',');
        size_t n = end ? (size_t) (end - p) : strlen(p), lead = 0;
        char name[64];
        orb_err_t sub;
        while (lead < n && isspace((unsigned char) p[lead]))
            lead++;
        while (n > lead && isspace((unsigned char) p[n - 1]))
            n--;
        if (n - lead == 0 || n - lead >= sizeof(name))
            return orb_err_set(err, "%s:%d:%zu: expected a parameter name",
                               path, line, vcol + (size_t) (p - value)
                               + lead);
        memcpy(name, p + lead, n - lead);
        name[n - lead] = '\0';
        if (orb_model_declare(m, name, sub))
            return orb_err_set(err, "%s:%d:%zu: %s", path, line,
                               vcol + (size_t) (p - value) + lead,
                               sub->msg);
        if (end == NULL)
            return 0;
        p = end + 1;
    }
}

/* Handles one "key = value" line; key and value are trimmed, vcol is the
   1-based column where value starts.  Returns 0 or 1 with err set to
   "path:line:col: reason". */
static int model_line(orb_model_t m, const char * key, const char * value,
                      const char * path, int line, size_t kcol, size_t vcol,
                      orb_err_t err)
{
    orb_err_t sub;
    size_t col = 0;
    int which = -1;

    if (strcmp(key, "model") == 0)
    {
        size_t i;
        for (i = 0; value[i] != '\0'; i++)
            if (!isalnum((unsigned char) value[i]) && value[i] != '-'
                && value[i] != '_')
                return orb_err_set(err, "%s:%d:%zu: model name may hold"
                       " letters, digits, '-' and '_' only", path, line,
                       vcol + i);
        replace(&m->name, value);
        return 0;
    }
    if (strcmp(key, "params") == 0)
        return declare_list(m, value, path, line, vcol, err);
    if (strcmp(key, "V") == 0)
        which = 3;
    else if (strcmp(key, "l1") == 0)
        which = 0;
    else if (strcmp(key, "l2") == 0)
        which = 1;
    else if (strcmp(key, "l3") == 0)
        which = 2;
    if (which >= 0)
    {
        if (value[0] == '\0')
            return orb_err_set(err, "%s:%d:%zu: empty expression", path,
                               line, vcol);
        if (orb_model_check_expr(m, key, value, which != 3, &col, sub))
        {
            if (col > 0)
                return orb_err_set(err, "%s:%d:%zu: %s", path, line,
                                   vcol + col - 1, sub->msg);
            return orb_err_set(err, "%s:%d: %s", path, line, sub->msg);
        }
        replace(which == 3 ? &m->V : &m->l[which], value);
        return 0;
    }
    if (orb_model_param_find(m, key) < 0)
        return orb_err_set(err, "%s:%d:%zu: unknown key '%s' (expected"
               " model, params, V, l1, l2, l3 or a parameter name)", path,
               line, kcol, key);
    if (orb_model_set(m, key, value, sub))
    {
        const char * c = strstr(sub->msg, "column ");
        if (c != NULL)
            col = strtoul(c + 7, NULL, 10);
        return orb_err_set(err, "%s:%d:%zu: %s", path, line,
                           vcol + (col ? col - 1 : 0), sub->msg);
    }
    return 0;
}

/* The keys a model file has given so far, with their lines. */
typedef struct
{
    char ** key;
    int * line;
    size_t n;
}
keys_t;

/* Returns 0 and records key if the file has not given it before, else 1
   with err naming both lines: each key but params is given once. */
static int repeated_key(keys_t * k, const char * key, const char * path,
                        int line, size_t kcol, orb_err_t err)
{
    size_t i, n = strlen(key) + 1;
    for (i = 0; i < k->n; i++)
        if (strcmp(k->key[i], key) == 0)
            return orb_err_set(err, "%s:%d:%zu: '%s' is given twice (first"
                               " on line %d)", path, line, kcol, key,
                               k->line[i]);
    k->key = realloc(k->key, sizeof(char *) * (k->n + 1));
    k->line = realloc(k->line, sizeof(int) * (k->n + 1));
    k->key[k->n] = malloc(n);
    memcpy(k->key[k->n], key, n);
    k->line[k->n++] = line;
    return 0;
}

static void keys_clear(keys_t * k)
{
    size_t i;
    for (i = 0; i < k->n; i++)
        free(k->key[i]);
    free(k->key);
    free(k->line);
}

int orb_model_read_file(orb_model_t m, const char * path, orb_err_t err)
{
    FILE * fp = fopen(path, "r");
    char buf[8192];
    int line = 0, bad = 0;
    orb_model_t tmp;
    keys_t seen = { NULL, NULL, 0 };

    if (fp == NULL)
        return orb_err_set(err, "%s: cannot open: %s", path,
                           strerror(errno));
    orb_model_init(tmp);
    while (!bad && fgets(buf, sizeof(buf), fp) != NULL)
    {
        char * hash, * eq, * key, * val, * end;
        size_t len = strlen(buf);
        line++;
        /* fgets stops at a newline or a full buffer: a shorter string
           without its newline before the end of the file held a NUL */
        if (len < sizeof(buf) - 1 && (len == 0 || buf[len - 1] != '\n')
            && !feof(fp))
        {
            bad = orb_err_set(err, "%s:%d:%zu: NUL byte (not a text file)",
                              path, line, len + 1);
            break;
        }
        if (len == sizeof(buf) - 1 && buf[len - 1] != '\n')
        {
            bad = orb_err_set(err, "%s:%d: line too long", path, line);
            break;
        }
        hash = strchr(buf, '#');
        if (hash != NULL)
            *hash = '\0';
        for (key = buf; isspace((unsigned char) *key); key++)
            ;
        if (*key == '\0')
            continue;
        eq = strchr(key, '=');
        if (eq == NULL)
        {
            bad = orb_err_set(err, "%s:%d:%zu: expected 'key = value'",
                              path, line, (size_t) (key - buf) + 1);
            break;
        }
        for (end = eq; end > key && isspace((unsigned char) end[-1]); end--)
            ;
        *end = '\0';
        for (val = eq + 1; isspace((unsigned char) *val); val++)
            ;
        for (end = val + strlen(val);
             end > val && isspace((unsigned char) end[-1]); end--)
            ;
        *end = '\0';
        if (*key == '\0')
        {
            bad = orb_err_set(err, "%s:%d:%zu: missing key before '='",
                              path, line, (size_t) (eq - buf) + 1);
            break;
        }
        if (strcmp(key, "params") != 0   /* declarations accumulate */
            && (bad = repeated_key(&seen, key, path, line,
                                    (size_t) (key - buf) + 1, err)) != 0)
            break;
        bad = model_line(tmp, key, val, path, line,
                         (size_t) (key - buf) + 1, (size_t) (val - buf) + 1,
                         err);
    }
    keys_clear(&seen);
    if (!bad && ferror(fp))
        bad = orb_err_set(err, "%s: read error", path);
    fclose(fp);
    if (!bad)
    {
        orb_model_struct t = *m;
        *m = *tmp;
        *tmp = t;
    }
    orb_model_clear(tmp);
    return bad;
}
