/* recheck_json.c: a small JSON reader (recheck.h). */
#include <stdlib.h>
#include <string.h>
#include "recheck.h"

typedef struct
{
    const char * p;
    long line;
    char * msg;
    size_t msglen;
    int depth;
}
rd_t;

static int fail(rd_t * r, const char * why)
{
    snprintf(r->msg, r->msglen, "line %ld: %s", r->line, why);
    return 1;
}

static void skip_ws(rd_t * r)
{
    while (*r->p == ' ' || *r->p == '\t' || *r->p == '\n' || *r->p == '\r')
    {
        if (*r->p == '\n')
            r->line++;
        r->p++;
    }
}

static int parse_value(rd_t * r, vfy_json_struct * j);

/* Reads a string at r->p (after the quote) into *out. */
static int parse_string(rd_t * r, char ** out)
{
    size_t cap = 16, len = 0;
    char * s = malloc(cap);
    for (;;)
    {
        char ch = *r->p++;
        if (ch == '\0' || ch == '\n')
        {
            free(s);
            return fail(r, "unterminated string");
        }
        if (ch == '"')
            break;
        if (ch == '\\')
        {
            char e = *r->p;
            if (e == '\0')
            {
                free(s);
                return fail(r, "unterminated string");
            }
            r->p++;
            if (e == 'n') ch = '\n';
            else if (e == 't') ch = '\t';
            else if (e == '"' || e == '\\' || e == '/') ch = e;
            else if (e == 'u')
            {
                unsigned v = 0;
                int k;
                for (k = 0; k < 4; k++)
                {
                    char h = *r->p;
                    if (h == '\0')
                    {
                        free(s);
                        return fail(r, "unterminated string");
                    }
                    r->p++;
                    v = 16 * v + (h >= '0' && h <= '9' ? h - '0'
                                  : h >= 'a' && h <= 'f' ? h - 'a' + 10
                                  : h >= 'A' && h <= 'F' ? h - 'A' + 10
                                  : 1000);
                }
                if (v == 0 || v > 127)
                {
                    free(s);
                    return fail(r, "unsupported \\u escape");
                }
                ch = (char) v;
            }
            else
            {
                free(s);
                return fail(r, "bad escape in string");
            }
        }
        if (len + 2 > cap)
            s = realloc(s, cap *= 2);
        s[len++] = ch;
    }
    s[len] = '\0';
    *out = s;
    return 0;
}

static void push(vfy_json_struct * j, slong * cap)
{
    if (j->n == *cap)
    {
        *cap = *cap ? 2 * *cap : 4;
        j->kids = realloc(j->kids, sizeof(*j->kids) * *cap);
        if (j->type == VFY_JSON_OBJECT)
            j->keys = realloc(j->keys, sizeof(char *) * *cap);
    }
    memset(j->kids + j->n, 0, sizeof(*j->kids));
}

static int parse_container(rd_t * r, vfy_json_struct * j, char close)
{
    slong cap = 0;
    skip_ws(r);
    if (*r->p == close)
    {
        r->p++;
        return 0;
    }
    for (;;)
    {
        skip_ws(r);
        push(j, &cap);
        if (j->type == VFY_JSON_OBJECT)
        {
            char * key;
            if (*r->p != '"')
                return fail(r, "expected a member name");
            r->p++;
            if (parse_string(r, &key))
                return 1;
            j->keys[j->n] = key;
            skip_ws(r);
            if (*r->p != ':')
            {
                j->n++;
                return fail(r, "expected ':'");
            }
            r->p++;
        }
        if (parse_value(r, j->kids + j->n))
        {
            j->n++;
            return 1;
        }
        j->n++;
        skip_ws(r);
        if (*r->p == ',')
        {
            r->p++;
            continue;
        }
        if (*r->p == close)
        {
            r->p++;
            return 0;
        }
        return fail(r, close == '}' ? "expected ',' or '}'"
                                    : "expected ',' or ']'");
    }
}

static int parse_value(rd_t * r, vfy_json_struct * j)
{
    skip_ws(r);
    memset(j, 0, sizeof(*j));
    j->line = r->line;
    if (++r->depth > 64)
        return fail(r, "nested too deeply");
    if (*r->p == '{' || *r->p == '[')
    {
        char close = *r->p == '{' ? '}' : ']';
        j->type = *r->p == '{' ? VFY_JSON_OBJECT : VFY_JSON_ARRAY;
        r->p++;
        if (parse_container(r, j, close))
            return 1;
    }
    else if (*r->p == '"')
    {
        j->type = VFY_JSON_STRING;
        r->p++;
        if (parse_string(r, &j->str))
            return 1;
    }
    else if (strncmp(r->p, "null", 4) == 0)
        j->type = VFY_JSON_NULL, r->p += 4;
    else if (strncmp(r->p, "true", 4) == 0)
        j->type = VFY_JSON_BOOL, j->boolean = 1, r->p += 4;
    else if (strncmp(r->p, "false", 5) == 0)
        j->type = VFY_JSON_BOOL, r->p += 5;
    else if (*r->p == '-' || (*r->p >= '0' && *r->p <= '9'))
    {
        const char * s = r->p;
        size_t len;
        while (strchr("+-0123456789.eE", *r->p) != NULL && *r->p)
            r->p++;
        len = r->p - s;
        j->type = VFY_JSON_NUMBER;
        j->str = malloc(len + 1);
        memcpy(j->str, s, len);
        j->str[len] = '\0';
    }
    else
        return fail(r, *r->p ? "unexpected character" : "unexpected end");
    r->depth--;
    return 0;
}

void vfy_json_clear(vfy_json_struct * j)
{
    slong i;
    for (i = 0; i < j->n; i++)
    {
        vfy_json_clear(j->kids + i);
        if (j->type == VFY_JSON_OBJECT)
            free(j->keys[i]);
    }
    free(j->kids);
    free(j->keys);
    free(j->str);
    memset(j, 0, sizeof(*j));
}

int vfy_json_parse(vfy_json_struct * j, const char * text, char * msg,
                   size_t msglen)
{
    rd_t r;
    r.p = text;
    r.line = 1;
    r.msg = msg;
    r.msglen = msglen;
    r.depth = 0;
    if (parse_value(&r, j))
    {
        vfy_json_clear(j);
        return 1;
    }
    skip_ws(&r);
    if (*r.p != '\0')
    {
        vfy_json_clear(j);
        return fail(&r, "text after the document");
    }
    return 0;
}

const vfy_json_struct * vfy_json_get(const vfy_json_struct * j,
                                     const char * key)
{
    slong i;
    if (j == NULL || j->type != VFY_JSON_OBJECT)
        return NULL;
    for (i = 0; i < j->n; i++)
        if (strcmp(j->keys[i], key) == 0)
            return j->kids + i;
    return NULL;
}
