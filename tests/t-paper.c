/*
    t-paper.c: the printed formulas of data/paper/conditions.txt.  Every
    relation, definition and condition parses with the symbolic parser
    over the allowed names; the definitions are acyclic and define every
    auxiliary used; the free names are parameters determined by no
    relation.  Then the loader's error paths on small bad files.  With
    ORBITAL_PAPER_TXT set to the transcription, every 'printed' text is
    also looked up in it verbatim.  Optional argument: the file to check.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "paper.h"
#include "sym.h"
#include "testutil.h"

static long checks = 0;
#define CHECK(cond, ...) \
    do { checks++; TEST_ASSERT(cond, __VA_ARGS__); } while (0)

#define NBASE 24
#define NAUX 6
#define MAXNAMES 64

static const char * const base_names[NBASE] =
{
    "A", "B", "C", "s1", "s2", "s3", "k1", "k2", "k3",
    "K11", "K12", "K13", "K22", "K23", "K33",
    "J11", "J12", "J13", "J22", "J23", "J33", "f", "h", "c"
};
static const char * const aux_names[NAUX] =
{
    "B1", "B2", "B3", "a0", "a1", "a2"
};

/* Returns the index of s in v[0..n-1], or -1. */
static int find(const char * s, const char * const * v, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (strcmp(s, v[i]) == 0)
            return (int) i;
    return -1;
}

/* What check_entries found: the auxiliaries each definition uses, and
   the first problem (message in msg). */
typedef struct
{
    int defined[NAUX];          /* index of the defining entry + 1 */
    int uses[NAUX][NAUX];       /* uses[i][j]: definition of i uses j */
    int used[NAUX];             /* used by any entry */
    char msg[512];
}
state_t;

/* Parses text of entry e over the allowed names and its locals, marking
   the locals it uses in seen[] and the auxiliaries in aux[].  Returns 0,
   or 1 with st->msg set. */
static int parse_text(state_t * st, const orb_paper_entry_struct * e,
                      const char * text, int * seen, int * aux)
{
    const char * allowed[MAXNAMES];
    size_t n = 0, i, nsym = 0;
    char ** syms = NULL;
    sym_expr x;

    for (i = 0; i < NBASE; i++)
        allowed[n++] = base_names[i];
    for (i = 0; i < NAUX; i++)
        allowed[n++] = aux_names[i];
    for (i = 0; i < e->nlocal; i++)
        allowed[n++] = e->local[i];
    if (sym_parse_strict(&x, text, allowed, n) != SYM_OK)
    {
        snprintf(st->msg, sizeof(st->msg), "%s: '%s': %s", e->id, text,
                 sym_last_error());
        return 1;
    }
    TEST_ASSERT(sym_symbols(&syms, &nsym, x) == SYM_OK, "symbols");
    for (i = 0; i < nsym; i++)
    {
        int j = find(syms[i], aux_names, NAUX);
        int l = find(syms[i], (const char * const *) e->local, e->nlocal);
        if (j >= 0)
            aux[j] = 1;
        if (l >= 0)
            seen[l] = 1;
    }
    sym_names_free(syms, nsym);
    sym_free(x);
    return 0;
}

/* Parses the pieces of a condition between its comparisons. */
static int parse_condition(state_t * st, const orb_paper_entry_struct * e,
                           int * seen, int * aux)
{
    char buf[1024];
    char * s = buf, * op;
    int bad = 0;

    snprintf(buf, sizeof(buf), "%s", e->expr);
    while (!bad && s != NULL)
    {
        op = strpbrk(s, "<>");
        if (op != NULL)
        {
            *op = '\0';
            if (op[1] == '=')
                op++;
        }
        bad = parse_text(st, e, s, seen, aux);
        s = op != NULL ? op + 1 : NULL;
    }
    return bad;
}

/* Checks one entry; see check_entries.  Returns 0 or 1 with st->msg. */
static int check_entry(state_t * st, const orb_paper_t p, size_t k)
{
    const orb_paper_entry_struct * e = p->entry + k;
    int seen[MAXNAMES] = { 0 }, aux[NAUX] = { 0 }, j;
    size_t i;

    if (e->nlocal > MAXNAMES - NBASE - NAUX)
    {
        snprintf(st->msg, sizeof(st->msg), "%s: too many locals", e->id);
        return 1;
    }
    for (i = 0; i < e->nlocal; i++)
        if (find(e->local[i], base_names, NBASE) >= 0
            || find(e->local[i], aux_names, NAUX) >= 0)
        {
            snprintf(st->msg, sizeof(st->msg), "%s: local '%s' is a"
                     " parameter or auxiliary", e->id, e->local[i]);
            return 1;
        }
    if (e->kind == ORB_PAPER_CONDITION)
    {
        if (parse_condition(st, e, seen, aux))
            return 1;
    }
    else if (e->lhs != NULL)
    {
        if (parse_text(st, e, e->lhs, seen, aux)
            || parse_text(st, e, e->rhs, seen, aux))
            return 1;
    }
    for (i = 0; i < e->nlocal; i++)
        if (!seen[i])
        {
            snprintf(st->msg, sizeof(st->msg), "%s: local '%s' not used",
                     e->id, e->local[i]);
            return 1;
        }
    if (e->kind == ORB_PAPER_DEFINITION)
    {
        int d = find(e->lhs, aux_names, NAUX);
        if (d < 0 || e->nlocal > 0)
        {
            snprintf(st->msg, sizeof(st->msg), "%s: defines '%s', not an"
                     " auxiliary, or uses locals", e->id, e->lhs);
            return 1;
        }
        if (st->defined[d])
        {
            snprintf(st->msg, sizeof(st->msg), "%s: '%s' defined twice",
                     e->id, e->lhs);
            return 1;
        }
        st->defined[d] = (int) k + 1;
        aux[d] = 0;
        for (j = 0; j < NAUX; j++)
            st->uses[d][j] = aux[j];
    }
    for (j = 0; j < NAUX; j++)
        st->used[j] |= aux[j];
    return 0;
}

/* 1 if following the uses from definition i comes back to one on the
   path (mark: 0 new, 1 on the path, 2 done). */
static int has_cycle(const state_t * st, int i, int * mark)
{
    int j;
    if (mark[i] == 1)
        return 1;
    if (mark[i] == 2)
        return 0;
    mark[i] = 1;
    for (j = 0; j < NAUX; j++)
        if (st->uses[i][j] && has_cycle(st, j, mark))
            return 1;
    mark[i] = 2;
    return 0;
}

/* Checks the entries of p: expressions parse over the allowed names,
   locals are used and are no parameters, definitions define auxiliaries
   once and acyclically, every auxiliary used is defined, free names are
   parameters no relation determines.  Returns 0 or 1 with st->msg. */
static int check_entries(state_t * st, const orb_paper_t p)
{
    int mark[NAUX] = { 0 }, j;
    size_t k, i;

    memset(st, 0, sizeof(*st));
    for (k = 0; k < p->n; k++)
        if (check_entry(st, p, k))
            return 1;
    for (j = 0; j < NAUX; j++)
        if (has_cycle(st, j, mark))
        {
            snprintf(st->msg, sizeof(st->msg), "definitions: cycle"
                     " through '%s'", aux_names[j]);
            return 1;
        }
    for (j = 0; j < NAUX; j++)
        if (st->used[j] && !st->defined[j])
        {
            snprintf(st->msg, sizeof(st->msg), "'%s' used, not defined",
                     aux_names[j]);
            return 1;
        }
    for (k = 0; k < p->n; k++)
        for (i = 0; i < p->entry[k].nnames; i++)
        {
            const char * name = p->entry[k].names[i];
            const orb_paper_entry_struct * e;
            size_t m;
            if (find(name, base_names, NBASE) < 0)
            {
                snprintf(st->msg, sizeof(st->msg), "%s: free '%s' is no"
                         " parameter", p->entry[k].id, name);
                return 1;
            }
            for (m = 0; m < p->n; m++)
            {
                e = p->entry + m;
                if (e->kind == ORB_PAPER_RELATION
                    && strcmp(e->lhs, name) == 0)
                {
                    snprintf(st->msg, sizeof(st->msg), "free '%s' is"
                             " determined by %s", name, e->id);
                    return 1;
                }
            }
        }
    return 0;
}

/* Looks every printed text (parts joined by " | ") up in the file at
   path; returns the number of texts found. */
static long check_printed(const orb_paper_t p, const char * path)
{
    FILE * fp = fopen(path, "rb");
    char * text, * part, * bar;
    long size, found = 0;
    size_t k;

    TEST_ASSERT(fp != NULL, "cannot open %s", path);
    fseek(fp, 0, SEEK_END);
    size = ftell(fp);
    rewind(fp);
    text = malloc((size_t) size + 1);
    TEST_ASSERT(text != NULL && fread(text, 1, (size_t) size, fp)
                == (size_t) size, "cannot read %s", path);
    text[size] = '\0';
    fclose(fp);
    for (k = 0; k < p->n; k++)
    {
        part = malloc(strlen(p->entry[k].printed) + 1);
        TEST_ASSERT(part != NULL, "out of memory");
        strcpy(part, p->entry[k].printed);
        for (bar = part; bar != NULL; )
        {
            char * s = bar;
            bar = strstr(s, " | ");
            if (bar != NULL)
            {
                *bar = '\0';
                bar += 3;
            }
            CHECK(strstr(text, s) != NULL, "%s: printed '%s' not in %s",
                  p->entry[k].id, s, path);
            found++;
        }
        free(part);
    }
    free(text);
    return found;
}

/* The entries the file holds, with their kinds. */
static const struct
{
    const char * id;
    int kind;
}
expected[] =
{
    { "12", ORB_PAPER_RELATION }, { "13", ORB_PAPER_RELATION },
    { "14", ORB_PAPER_RELATION }, { "aux.B1", ORB_PAPER_DEFINITION },
    { "aux.B2", ORB_PAPER_DEFINITION }, { "aux.B3", ORB_PAPER_DEFINITION },
    { "aux.a0", ORB_PAPER_DEFINITION }, { "15.k1", ORB_PAPER_RELATION },
    { "15.k2", ORB_PAPER_RELATION }, { "16.K12", ORB_PAPER_RELATION },
    { "16.K23", ORB_PAPER_RELATION }, { "16.K22", ORB_PAPER_RELATION },
    { "16.Kbar11", ORB_PAPER_RELATION }, { "16.Kbar22", ORB_PAPER_RELATION },
    { "16.Kbar33", ORB_PAPER_RELATION }, { "16.Kbar12", ORB_PAPER_RELATION },
    { "16.Kbar23", ORB_PAPER_RELATION }, { "16.Kbar13", ORB_PAPER_RELATION },
    { "17.J12", ORB_PAPER_RELATION }, { "17.J23", ORB_PAPER_RELATION },
    { "17.J22", ORB_PAPER_RELATION }, { "17.noise", ORB_PAPER_UNREADABLE },
    { "17.J13", ORB_PAPER_RELATION }, { "17.J13.alt", ORB_PAPER_RELATION },
    { "18", ORB_PAPER_RELATION },
    { "19", ORB_PAPER_RELATION }, { "free", ORB_PAPER_FREE },
    { "sec5.a1", ORB_PAPER_DEFINITION }, { "sec5.a2", ORB_PAPER_DEFINITION },
    { "21.rate", ORB_PAPER_RELATION }, { "21.modulus", ORB_PAPER_RELATION },
    { "21.cond", ORB_PAPER_CONDITION }, { "21.range", ORB_PAPER_CONDITION },
    { "23.modulus", ORB_PAPER_RELATION }, { "23.cond", ORB_PAPER_CONDITION },
    { "21.arg", ORB_PAPER_RELATION }, { "22.rate", ORB_PAPER_RELATION },
    { "22.arg", ORB_PAPER_RELATION }, { "sec5.alt1.a", ORB_PAPER_RELATION },
    { "sec5.alt1.b", ORB_PAPER_RELATION },
    { "sec5.alt2.a", ORB_PAPER_RELATION },
    { "sec5.alt2.b", ORB_PAPER_RELATION }, { "23.rate", ORB_PAPER_RELATION },
    { "23.arg", ORB_PAPER_RELATION }, { "23.b", ORB_PAPER_RELATION },
    { "23.a", ORB_PAPER_RELATION }, { "23.range", ORB_PAPER_CONDITION },
    { "24.p", ORB_PAPER_UNREADABLE }, { "24.rest", ORB_PAPER_UNREADABLE }
};
#define NEXPECTED (sizeof(expected) / sizeof(expected[0]))

static char tmpdir[] = "/tmp/orbital-t-paper-XXXXXX";
static int nbad = 0;

/* Writes text to the file name in tmpdir; returns its path (static). */
static const char * write_file(const char * name, const char * text)
{
    static char path[256];
    FILE * fp;
    snprintf(path, sizeof(path), "%s/%s", tmpdir, name);
    fp = fopen(path, "w");
    TEST_ASSERT(fp != NULL, "cannot write %s", path);
    fputs(text, fp);
    fclose(fp);
    return path;
}

/* A block with the given id, kind and extra lines (from line 5 on). */
static const char * block(const char * id, const char * kind,
                          const char * extra)
{
    static char buf[1024];
    snprintf(buf, sizeof(buf), "id: %s\neq: (1)\nkind: %s\nprinted: p\n"
             "%sreading: r\n", id, kind, extra);
    return buf;
}

/* Loads text as file name into p, which holds one entry; expects a
   failure whose message starts "path:line:" and contains what, and p
   unchanged. */
static void expect_error(orb_paper_t p, const char * name,
                         const char * text, long line, const char * what)
{
    const char * path = write_file(name, text);
    char want[512];
    const char * id = p->entry[0].id;

    nbad++;

    CHECK(orb_paper_read_file(p, path) != 0, "%s accepted", name);
    snprintf(want, sizeof(want), "%s:%ld: ", path, line);
    CHECK(strncmp(p->err, want, strlen(want)) == 0 && strstr(p->err, what),
          "%s: message '%s' is not '%s...%s'", name, p->err, want, what);
    CHECK(p->n == 1 && p->entry[0].id == id, "%s: entries changed", name);
    unlink(path);
}

/* Expects check_entries to fail on text with a message holding what. */
static void expect_check_error(const char * name, const char * text,
                               const char * what)
{
    const char * path = write_file(name, text);
    orb_paper_t q;
    state_t st;
    nbad++;
    orb_paper_init(q);
    CHECK(orb_paper_read_file(q, path) == 0, "%s: %s", name, q->err);
    CHECK(check_entries(&st, q) != 0, "%s passed the checks", name);
    CHECK(strstr(st.msg, what) != NULL, "%s: message '%s' lacks '%s'",
          name, st.msg, what);
    orb_paper_clear(q);
    unlink(path);
}

/* A good small file: continuation lines, comments, CRLF, names. */
static void test_small(orb_paper_t p)
{
    const char * path = write_file("good.txt",
        "# leading comment\n\n"
        "id: x.1\r\neq: (1)\nkind: relation\nprinted: p: with colon\n"
        "expr: s1 =  A\n   + C  \n# inside\nreading: one\n\ttwo\n\n\n"
        "id: y\neq: -\nkind: free\nprinted: q\nnames:  s3   k3 \n"
        "reading: r\n");
    const orb_paper_entry_struct * e;

    CHECK(orb_paper_read_file(p, path) == 0, "good.txt: %s", p->err);
    CHECK(p->n == 2, "good.txt: %zu entries", p->n);
    e = orb_paper_find(p, "x.1");
    CHECK(e != NULL && e->kind == ORB_PAPER_RELATION && e->line == 3,
          "x.1 entry");
    CHECK(strcmp(e->eq, "(1)") == 0 && strcmp(e->printed, "p: with colon")
          == 0, "x.1 eq/printed");
    CHECK(strcmp(e->expr, "s1 =  A + C") == 0 && strcmp(e->lhs, "s1") == 0
          && strcmp(e->rhs, "A + C") == 0, "x.1 expr '%s'", e->expr);
    CHECK(strcmp(e->reading, "one two") == 0, "x.1 reading");
    CHECK(e->names == NULL && e->nlocal == 0, "x.1 lists");
    e = orb_paper_find(p, "y");
    CHECK(e != NULL && e->kind == ORB_PAPER_FREE && e->nnames == 2
          && strcmp(e->names[0], "s3") == 0 && strcmp(e->names[1], "k3")
          == 0 && e->expr == NULL && e->lhs == NULL, "y entry");
    CHECK(orb_paper_find(p, "z") == NULL, "find z");
    CHECK(strcmp(orb_paper_kind_name(ORB_PAPER_CONDITION), "condition")
          == 0 && strcmp(orb_paper_kind_name(99), "?") == 0
          && orb_paper_kind_from_name("free") == ORB_PAPER_FREE
          && orb_paper_kind_from_name("Free") == -1, "kind names");
    unlink(path);
}

/* The loader's errors and those of check_entries; returns the number of
   bad files tried. */
static int test_errors(void)
{
    orb_paper_t p;
    char two[2048];
    int n0 = nbad;

    orb_paper_init(p);
    write_file("one.txt", block("one", "unreadable", ""));
    snprintf(two, sizeof(two), "%s/one.txt", tmpdir);
    CHECK(orb_paper_read_file(p, two) == 0 && p->n == 1, "%s", p->err);
    unlink(two);
    expect_error(p, "key.txt", "id: x\nfoo: 1\n", 2, "unknown key 'foo'");
    expect_error(p, "noid.txt", "# c\n\neq: (1)\nkind: free\n", 3,
                 "block without id");
    snprintf(two, sizeof(two), "%s\n%s", block("x", "unreadable", ""),
             block("x", "unreadable", ""));
    expect_error(p, "dup.txt", two, 7, "duplicate id 'x' (first in the"
                 " block at line 1)");
    expect_error(p, "noeq.txt", block("x", "relation", "expr: s1 + 1\n"),
                 5, "expr of relation 'x' has no '='");
    expect_error(p, "twoeq.txt", block("x", "relation", "expr: a=b=c\n"),
                 5, "more than one '='");
    expect_error(p, "side.txt", block("x", "relation", "expr: = 1\n"), 5,
                 "empty side");
    expect_error(p, "kind.txt", block("x", "formula", ""), 3,
                 "unknown kind 'formula'");
    expect_error(p, "colon.txt", "id: x\neq (1)\n", 2,
                 "expected 'key: value'");
    expect_error(p, "dupkey.txt", "id: x\neq: 1\neq: 2\n", 3,
                 "duplicate key 'eq' (first at line 2)");
    expect_error(p, "empty.txt", "id: x\neq:   \n", 2,
                 "empty value for 'eq'");
    expect_error(p, "noexpr.txt", block("x", "definition", ""), 1,
                 "definition 'x' lacks 'expr'");
    expect_error(p, "unexpr.txt", block("x", "unreadable", "expr: a = b\n"),
                 5, "a unreadable entry has no 'expr'");
    expect_error(p, "cond.txt", block("x", "condition", "expr: a1\n"), 5,
                 "has no comparison");
    expect_error(p, "condeq.txt", block("x", "condition",
                 "expr: a = 1 < b\n"), 5, "holds '='");
    expect_error(p, "rel.txt", block("x", "relation", "expr: a <= 1\n"), 5,
                 "holds a comparison");
    expect_error(p, "def.txt", block("x", "definition", "expr: 2*B1 = A\n"),
                 5, "must be a name, not '2*B1'");
    expect_error(p, "cont.txt", "id: x\nprinted: a\n  b\n", 3,
                 "'printed' cannot be continued");
    expect_error(p, "cont0.txt", "  a\n", 1, "outside a block");
    expect_error(p, "free.txt", block("x", "free", ""), 1,
                 "lacks 'names'");
    expect_error(p, "names.txt", block("x", "relation",
                 "expr: a = b\nnames: a\n"), 6, "only a free entry");
    expect_error(p, "local.txt", block("x", "relation",
                 "expr: a = b\nlocal: a 2b\n"), 6, "'2b' in 'local'");
    expect_error(p, "local2.txt", block("x", "relation",
                 "expr: a = b\nlocal: a a\n"), 6, "'a' listed twice");
    expect_error(p, "spaceid.txt", block("x y", "relation", ""), 1,
                 "holds white space");
    expect_error(p, "noread.txt", "id: x\neq: 1\nkind: free\nprinted: p\n",
                 1, "lacks 'reading'");
    snprintf(two, sizeof(two), "%s/missing.txt", tmpdir);
    CHECK(orb_paper_read_file(p, two) != 0 && strstr(p->err, two)
          && strstr(p->err, "cannot open"), "missing file: %s", p->err);
    orb_paper_clear(p);

    orb_paper_init(p);
    test_small(p);
    orb_paper_clear(p);
    expect_check_error("cycle.txt", "id: d1\neq: -\nkind: definition\n"
        "printed: p\nexpr: B1 = B2 + A\nreading: r\n\n"
        "id: d2\neq: -\nkind: definition\nprinted: p\nexpr: B2 = c*B1\n"
        "reading: r\n", "cycle");
    expect_check_error("undef.txt", block("x", "relation",
                       "expr: s1 = a0\n"), "'a0' used, not defined");
    expect_check_error("name.txt", block("x", "relation",
                       "expr: s1 = 2 z\n"), "x: '2 z': parse error");
    expect_check_error("name2.txt", block("x", "relation",
                       "expr: s1 = z\n"), "unknown name 'z'");
    expect_check_error("unused.txt", block("x", "condition",
                       "expr: a1 < 0\nlocal: b\n"), "local 'b' not used");
    expect_check_error("freelhs.txt", "id: x\neq: -\nkind: free\n"
        "printed: p\nnames: s3\nreading: r\n\n"
        "id: y\neq: -\nkind: relation\nprinted: p\nexpr: s3 = 0\n"
        "reading: r\n", "free 's3' is determined by y");
    return nbad - n0;
}

int main(int argc, char ** argv)
{
    const char * path = argc > 1 ? argv[1] : "data/paper/conditions.txt";
    const char * txt = getenv("ORBITAL_PAPER_TXT");
    int count[ORB_PAPER_NKINDS] = { 0 }, nerr, j;
    long found = -1;
    orb_paper_t p;
    state_t st;
    size_t i;

    TEST_ASSERT(mkdtemp(tmpdir) != NULL, "mkdtemp");
    orb_paper_init(p);
    CHECK(orb_paper_read_file(p, path) == 0, "%s", p->err);
    for (i = 0; i < p->n; i++)
        count[p->entry[i].kind]++;
    CHECK(p->n == NEXPECTED, "%s: %zu entries, expected %zu", path, p->n,
          (size_t) NEXPECTED);
    for (i = 0; i < NEXPECTED; i++)
    {
        const orb_paper_entry_struct * e = orb_paper_find(p, expected[i].id);
        CHECK(e != NULL, "%s: no entry '%s'", path, expected[i].id);
        CHECK(e->kind == expected[i].kind, "%s: '%s' is a %s", path,
              e->id, orb_paper_kind_name(e->kind));
    }
    CHECK(check_entries(&st, p) == 0, "%s: %s", path, st.msg);
    for (j = 0; j < NAUX; j++)
        CHECK(st.defined[j], "%s: '%s' not defined", path, aux_names[j]);
    if (txt != NULL && txt[0] != '\0')
        found = check_printed(p, txt);
    nerr = test_errors();
    TEST_ASSERT(rmdir(tmpdir) == 0, "rmdir %s", tmpdir);
    if (found >= 0)
        printf("t-paper: all %ld printed texts found in %s\n", found, txt);
    printf("t-paper: %zu entries (%d relation, %d definition, %d"
           " condition, %d free, %d unreadable), %d bad files, %ld checks:"
           " ok\n", p->n, count[ORB_PAPER_RELATION],
           count[ORB_PAPER_DEFINITION], count[ORB_PAPER_CONDITION],
           count[ORB_PAPER_FREE], count[ORB_PAPER_UNREADABLE], nerr, checks);
    orb_paper_clear(p);
    return 0;
}
