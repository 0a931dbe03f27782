/*
    outfile.c: an output file written whole or not at all (outfile.h).

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "outfile.h"

static char * copy_str(const char * s)
{
    size_t n = strlen(s) + 1;
    char * t = malloc(n);
    memcpy(t, s, n);
    return t;
}

/* 0 if path is empty or an existing file other than a regular one
   (after the message), else 1. */
static int path_kind_ok(const char * path, const char * job)
{
    struct stat st;
    if (path[0] == '\0')
    {
        fprintf(stderr, "orbital: %s: the output path is empty\n", job);
        return 0;
    }
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode))
    {
        fprintf(stderr, "orbital: %s: %s: exists and is not a regular file"
                " (the output is written to a temporary file and renamed"
                " over the path)\n", job, path);
        return 0;
    }
    return 1;
}

int orb_outfile_check(const char * path, const char * job)
{
    char * dir, * slash;
    int ok;
    if (!path_kind_ok(path, job))
        return 1;
    /* the directory: the path up to its last '/' ("/" for "/x"), or "." */
    dir = copy_str(strchr(path, '/') ? path : "./");
    slash = strrchr(dir, '/');
    slash[slash == dir] = '\0';
    ok = access(dir, W_OK | X_OK) == 0;
    if (!ok)
        fprintf(stderr, "orbital: %s: %s: cannot write in %s: %s\n", job,
                path, dir, strerror(errno));
    free(dir);
    return !ok;
}

int orb_outfile_open(orb_outfile_t f, const char * path, const char * job)
{
    size_t n = strlen(path) + 32;

    f->fp = NULL;
    f->path = NULL;
    f->tmp = NULL;
    if (!path_kind_ok(path, job))
        return 1;
    f->tmp = malloc(n);
    snprintf(f->tmp, n, "%s.tmp.%ld", path, (long) getpid());
    f->fp = fopen(f->tmp, "w");
    if (f->fp == NULL)
    {
        fprintf(stderr, "orbital: %s: %s: cannot write: %s\n", job, path,
                strerror(errno));
        free(f->tmp);
        f->tmp = NULL;
        return 1;
    }
    f->path = copy_str(path);
    return 0;
}

int orb_outfile_commit(orb_outfile_t f, int ok, const char * job)
{
    int bad = !ok, err = 0;
    if (f->fp == NULL)
        return 1;
    if (ferror(f->fp))
    {
        err = errno ? errno : EIO;
        bad = 1;
    }
    if (fclose(f->fp) != 0 && !bad)
    {
        err = errno;
        bad = 1;
    }
    if (!bad && rename(f->tmp, f->path) != 0)
    {
        err = errno;
        bad = 1;
    }
    if (bad)
    {
        if (err != 0)
            fprintf(stderr, "orbital: %s: %s: writing failed: %s\n", job,
                    f->path, strerror(err));
        remove(f->tmp);
    }
    free(f->tmp);
    free(f->path);
    f->fp = NULL;
    f->tmp = NULL;
    f->path = NULL;
    return bad;
}
