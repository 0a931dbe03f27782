/* paper.c: reading the printed formulas of the paper (paper.h). */
#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "paper.h"

static const char * const kind_names[ORB_PAPER_NKINDS] =
{
    "relation", "definition", "condition", "free", "unreadable"
};

/* The keys of a block, in the order of key_names. */
enum
{
    KEY_ID, KEY_EQ, KEY_KIND, KEY_PRINTED, KEY_EXPR, KEY_NAMES, KEY_LOCAL,
    KEY_READING, NKEYS
};

static const char * const key_names[NKEYS] =
{
    "id", "eq", "kind", "printed", "expr", "names", "local", "reading"
};

/* The block being read: the raw value of each key and its line. */
typedef struct
{
    char * value[NKEYS];
    long line[NKEYS];
    long first;         /* line of the first key; 0 while empty */
    int last;           /* the key of the last key line, or -1 */
}
block_t;

/* Writes a message into p->err; returns 1. */
static int fail(orb_paper_t p, const char * fmt, ...)
#ifdef __GNUC__
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static int fail(orb_paper_t p, const char * fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(p->err, sizeof(p->err), fmt, ap);
    va_end(ap);
    return 1;
}

/* Returns a malloc'ed copy of the n characters at s, or NULL. */
static char * dup_n(const char * s, size_t n)
{
    char * r = malloc(n + 1);
    if (r != NULL)
    {
        memcpy(r, s, n);
        r[n] = '\0';
    }
    return r;
}

/* Sets *s and *n to the part of the n0 characters at s0 without leading
   and trailing white space. */
static void trim(const char ** s, size_t * n, const char * s0, size_t n0)
{
    while (n0 > 0 && isspace((unsigned char) *s0))
    {
        s0++;
        n0--;
    }
    while (n0 > 0 && isspace((unsigned char) s0[n0 - 1]))
        n0--;
    *s = s0;
    *n = n0;
}

/* Returns 1 if s is a name [A-Za-z_][A-Za-z0-9_]*. */
static int is_name(const char * s)
{
    size_t i;
    if (!isalpha((unsigned char) s[0]) && s[0] != '_')
        return 0;
    for (i = 1; s[i] != '\0'; i++)
        if (!isalnum((unsigned char) s[i]) && s[i] != '_')
            return 0;
    return 1;
}

static void free_list(char ** v, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        free(v[i]);
    free(v);
}

static void entry_clear(orb_paper_entry_struct * e)
{
    free(e->id);
    free(e->eq);
    free(e->printed);
    free(e->expr);
    free(e->lhs);
    free(e->rhs);
    free_list(e->names, e->nnames);
    free_list(e->local, e->nlocal);
    free(e->reading);
}

static void block_reset(block_t * b)
{
    int k;
    for (k = 0; k < NKEYS; k++)
    {
        free(b->value[k]);
        b->value[k] = NULL;
        b->line[k] = 0;
    }
    b->first = 0;
    b->last = -1;
}

void orb_paper_init(orb_paper_t p)
{
    p->entry = NULL;
    p->n = 0;
    p->alloc = 0;
    p->err[0] = '\0';
}

void orb_paper_clear(orb_paper_t p)
{
    size_t i;
    for (i = 0; i < p->n; i++)
        entry_clear(p->entry + i);
    free(p->entry);
    p->entry = NULL;
    p->n = p->alloc = 0;
}

const char * orb_paper_kind_name(int kind)
{
    return kind >= 0 && kind < ORB_PAPER_NKINDS ? kind_names[kind] : "?";
}

int orb_paper_kind_from_name(const char * name)
{
    int k;
    for (k = 0; k < ORB_PAPER_NKINDS; k++)
        if (strcmp(name, kind_names[k]) == 0)
            return k;
    return -1;
}

const orb_paper_entry_struct * orb_paper_find(const orb_paper_t p,
                                              const char * id)
{
    size_t i;
    for (i = 0; i < p->n; i++)
        if (strcmp(p->entry[i].id, id) == 0)
            return p->entry + i;
    return NULL;
}

/* Splits the names of key k of b (separated by white space) into *list
   and *n.  Returns 0, or 1 with p->err set. */
static int split_names(orb_paper_t p, const block_t * b, int k,
                       const char * path, char *** list, size_t * n)
{
    const char * s = b->value[k];
    size_t count = 0, i, j;
    char ** v;

    for (i = 0; s[i] != '\0'; i++)
        if (!isspace((unsigned char) s[i])
            && (i == 0 || isspace((unsigned char) s[i - 1])))
            count++;
    v = calloc(count, sizeof(char *));
    if (v == NULL)
        return fail(p, "%s:%ld: out of memory", path, b->line[k]);
    for (i = j = 0; s[i] != '\0'; )
    {
        size_t len = 0, m;
        while (isspace((unsigned char) s[i]))
            i++;
        while (s[i + len] != '\0' && !isspace((unsigned char) s[i + len]))
            len++;
        if (len == 0)
            break;
        v[j] = dup_n(s + i, len);
        if (v[j] == NULL)
            break;
        i += len;
        if (!is_name(v[j++]))
        {
            fail(p, "%s:%ld: '%s' in '%s' is not a name", path, b->line[k],
                 v[j - 1], key_names[k]);
            free_list(v, j);
            return 1;
        }
        for (m = 0; m + 1 < j; m++)
            if (strcmp(v[m], v[j - 1]) == 0)
            {
                fail(p, "%s:%ld: '%s' listed twice in '%s'", path,
                     b->line[k], v[j - 1], key_names[k]);
                free_list(v, j);
                return 1;
            }
    }
    if (j < count)
    {
        free_list(v, j);
        return fail(p, "%s:%ld: out of memory", path, b->line[k]);
    }
    *list = v;
    *n = count;
    return 0;
}

/* Checks the expr of a relation or definition and sets e->lhs, e->rhs.
   Returns 0, or 1 with p->err set. */
static int split_equation(orb_paper_t p, orb_paper_entry_struct * e,
                          long line, const char * path)
{
    const char * eq = strchr(e->expr, '=');
    const char * s;
    size_t n;

    if (strpbrk(e->expr, "<>") != NULL)
        return fail(p, "%s:%ld: expr of %s '%s' holds a comparison"
                    " (a condition?)", path, line, kind_names[e->kind],
                    e->id);
    if (eq == NULL)
        return fail(p, "%s:%ld: expr of %s '%s' has no '='", path, line,
                    kind_names[e->kind], e->id);
    if (strchr(eq + 1, '=') != NULL)
        return fail(p, "%s:%ld: expr of '%s' has more than one '='", path,
                    line, e->id);
    trim(&s, &n, e->expr, (size_t) (eq - e->expr));
    e->lhs = dup_n(s, n);
    trim(&s, &n, eq + 1, strlen(eq + 1));
    e->rhs = dup_n(s, n);
    if (e->lhs == NULL || e->rhs == NULL)
        return fail(p, "%s:%ld: out of memory", path, line);
    if (e->lhs[0] == '\0' || e->rhs[0] == '\0')
        return fail(p, "%s:%ld: expr of '%s' has an empty side of '='",
                    path, line, e->id);
    if (e->kind == ORB_PAPER_DEFINITION && !is_name(e->lhs))
        return fail(p, "%s:%ld: the left side of definition '%s' must be"
                    " a name, not '%s'", path, line, e->id, e->lhs);
    return 0;
}

/* Checks the expr of a condition.  Returns 0, or 1 with p->err set. */
static int check_condition(orb_paper_t p, const orb_paper_entry_struct * e,
                           long line, const char * path)
{
    const char * s;
    if (strpbrk(e->expr, "<>") == NULL)
        return fail(p, "%s:%ld: condition '%s' has no comparison (<, >, <=,"
                    " >=)", path, line, e->id);
    for (s = e->expr; (s = strchr(s, '=')) != NULL; s++)
        if (s == e->expr || (s[-1] != '<' && s[-1] != '>'))
            return fail(p, "%s:%ld: condition '%s' holds '=' (a"
                        " relation?)", path, line, e->id);
    return 0;
}

/* Checks which keys the kind of the block needs or forbids.  Returns 0,
   or 1 with p->err set. */
static int check_keys(orb_paper_t p, const block_t * b, int kind,
                      const char * path)
{
    static const int need[] = { KEY_EQ, KEY_PRINTED, KEY_READING };
    const char * id = b->value[KEY_ID];
    int has_expr = kind <= ORB_PAPER_CONDITION;
    size_t i;

    for (i = 0; i < sizeof(need) / sizeof(need[0]); i++)
        if (b->value[need[i]] == NULL)
            return fail(p, "%s:%ld: block '%s' lacks '%s'", path, b->first,
                        id, key_names[need[i]]);
    if (has_expr && b->value[KEY_EXPR] == NULL)
        return fail(p, "%s:%ld: %s '%s' lacks 'expr'", path, b->first,
                    kind_names[kind], id);
    if (!has_expr && b->value[KEY_EXPR] != NULL)
        return fail(p, "%s:%ld: a %s entry has no 'expr'", path,
                    b->line[KEY_EXPR], kind_names[kind]);
    if (!has_expr && b->value[KEY_LOCAL] != NULL)
        return fail(p, "%s:%ld: a %s entry has no 'local'", path,
                    b->line[KEY_LOCAL], kind_names[kind]);
    if (kind == ORB_PAPER_FREE && b->value[KEY_NAMES] == NULL)
        return fail(p, "%s:%ld: free '%s' lacks 'names'", path, b->first,
                    id);
    if (kind != ORB_PAPER_FREE && b->value[KEY_NAMES] != NULL)
        return fail(p, "%s:%ld: only a free entry has 'names'", path,
                    b->line[KEY_NAMES]);
    return 0;
}

/* Appends a zeroed entry to p; returns it, or NULL. */
static orb_paper_entry_struct * push_entry(orb_paper_t p)
{
    if (p->n == p->alloc)
    {
        size_t alloc = p->alloc ? 2 * p->alloc : 32;
        void * v = realloc(p->entry, alloc * sizeof(p->entry[0]));
        if (v == NULL)
            return NULL;
        p->entry = v;
        p->alloc = alloc;
    }
    memset(p->entry + p->n, 0, sizeof(p->entry[0]));
    return p->entry + p->n++;
}

/* Turns the finished block b into an entry of p and empties b.  Returns
   0, or 1 with p->err set. */
static int end_block(orb_paper_t p, block_t * b, const char * path)
{
    orb_paper_entry_struct * e;
    const orb_paper_entry_struct * old;
    const char * id = b->value[KEY_ID];
    int kind, bad = 0;

    if (b->first == 0)
        return 0;
    if (id == NULL)
        return fail(p, "%s:%ld: block without id", path, b->first);
    if (strpbrk(id, " \t") != NULL)
        return fail(p, "%s:%ld: id '%s' holds white space", path,
                    b->line[KEY_ID], id);
    old = orb_paper_find(p, id);
    if (old != NULL)
        return fail(p, "%s:%ld: duplicate id '%s' (first in the block at"
                    " line %ld)", path, b->line[KEY_ID], id, old->line);
    if (b->value[KEY_KIND] == NULL)
        return fail(p, "%s:%ld: block '%s' lacks 'kind'", path, b->first,
                    id);
    kind = orb_paper_kind_from_name(b->value[KEY_KIND]);
    if (kind < 0)
        return fail(p, "%s:%ld: unknown kind '%s' (expected relation,"
                    " definition, condition, free or unreadable)", path,
                    b->line[KEY_KIND], b->value[KEY_KIND]);
    if (check_keys(p, b, kind, path))
        return 1;
    e = push_entry(p);
    if (e == NULL)
        return fail(p, "%s:%ld: out of memory", path, b->first);
    e->kind = kind;
    e->line = b->first;
    e->id = b->value[KEY_ID];
    e->eq = b->value[KEY_EQ];
    e->printed = b->value[KEY_PRINTED];
    e->expr = b->value[KEY_EXPR];
    e->reading = b->value[KEY_READING];
    b->value[KEY_ID] = b->value[KEY_EQ] = b->value[KEY_PRINTED] = NULL;
    b->value[KEY_EXPR] = b->value[KEY_READING] = NULL;
    if (kind == ORB_PAPER_RELATION || kind == ORB_PAPER_DEFINITION)
        bad = split_equation(p, e, b->line[KEY_EXPR], path);
    else if (kind == ORB_PAPER_CONDITION)
        bad = check_condition(p, e, b->line[KEY_EXPR], path);
    if (!bad && b->value[KEY_NAMES] != NULL)
        bad = split_names(p, b, KEY_NAMES, path, &e->names, &e->nnames);
    if (!bad && b->value[KEY_LOCAL] != NULL)
        bad = split_names(p, b, KEY_LOCAL, path, &e->local, &e->nlocal);
    block_reset(b);
    return bad;
}

/* Appends the continuation text s to the last key of b.  Returns 0, or 1
   with p->err set. */
static int continue_value(orb_paper_t p, block_t * b, const char * s,
                          size_t n, const char * path, long line)
{
    size_t old;
    char * v;

    if (b->last < 0)
        return fail(p, "%s:%ld: continuation line outside a block", path,
                    line);
    if (b->last != KEY_EXPR && b->last != KEY_READING)
        return fail(p, "%s:%ld: '%s' cannot be continued (it is one line)",
                    path, line, key_names[b->last]);
    old = strlen(b->value[b->last]);
    v = realloc(b->value[b->last], old + n + 2);
    if (v == NULL)
        return fail(p, "%s:%ld: out of memory", path, line);
    v[old] = ' ';
    memcpy(v + old + 1, s, n);
    v[old + n + 1] = '\0';
    b->value[b->last] = v;
    return 0;
}

/* Handles one line (without its newline).  Returns 0, or 1 with p->err
   set. */
static int read_line(orb_paper_t p, block_t * b, const char * buf,
                     const char * path, long line)
{
    const char * s, * colon;
    size_t n, kn;
    int k;

    trim(&s, &n, buf, strlen(buf));
    if (n == 0)
        return end_block(p, b, path);
    if (s[0] == '#')
        return 0;
    if (s != buf)
        return continue_value(p, b, s, n, path, line);
    colon = memchr(s, ':', n);
    if (colon == NULL)
        return fail(p, "%s:%ld: expected 'key: value'", path, line);
    trim(&s, &kn, buf, (size_t) (colon - buf));
    for (k = 0; k < NKEYS; k++)
        if (strlen(key_names[k]) == kn && strncmp(s, key_names[k], kn) == 0)
            break;
    if (k == NKEYS)
        return fail(p, "%s:%ld: unknown key '%.*s' (expected id, eq, kind,"
                    " printed, expr, names, local or reading)", path, line,
                    (int) kn, s);
    if (b->value[k] != NULL)
        return fail(p, "%s:%ld: duplicate key '%s' (first at line %ld)",
                    path, line, key_names[k], b->line[k]);
    trim(&s, &n, colon + 1, strlen(colon + 1));
    if (n == 0)
        return fail(p, "%s:%ld: empty value for '%s'", path, line,
                    key_names[k]);
    b->value[k] = dup_n(s, n);
    if (b->value[k] == NULL)
        return fail(p, "%s:%ld: out of memory", path, line);
    b->line[k] = line;
    if (b->first == 0)
        b->first = line;
    b->last = k;
    return 0;
}

int orb_paper_read_file(orb_paper_t p, const char * path)
{
    FILE * fp = fopen(path, "r");
    char * buf = NULL;
    size_t cap = 0;
    long line = 0;
    int bad = 0, k;
    orb_paper_t tmp;
    block_t b;

    if (fp == NULL)
        return fail(p, "%s: cannot open: %s", path, strerror(errno));
    orb_paper_init(tmp);
    for (k = 0; k < NKEYS; k++)
        b.value[k] = NULL;
    block_reset(&b);
    while (!bad && getline(&buf, &cap, fp) >= 0)
    {
        size_t len = strlen(buf);
        line++;
        while (len > 0 && (buf[len - 1] == '\n' || buf[len - 1] == '\r'))
            buf[--len] = '\0';
        bad = read_line(tmp, &b, buf, path, line);
    }
    if (!bad && ferror(fp))
        bad = fail(tmp, "%s: read error", path);
    if (!bad)
        bad = end_block(tmp, &b, path);
    free(buf);
    fclose(fp);
    block_reset(&b);
    if (bad)
    {
        memcpy(p->err, tmp->err, sizeof(p->err));
        orb_paper_clear(tmp);
        return 1;
    }
    orb_paper_clear(p);
    *p = *tmp;
    p->err[0] = '\0';
    return 0;
}
