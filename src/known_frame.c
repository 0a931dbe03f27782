/* known_frame.c: the frame key of a known file, a signed permutation of
   the axes, and the law by which each parameter name follows it
   (doc/known.md). */
#include <string.h>
#include "known.h"

/* The determinant of the signed permutation (perm, sign). */
static int frame_det(const orb_frame_t fr)
{
    int d = fr->sign[0] * fr->sign[1] * fr->sign[2], i, j;
    for (i = 0; i < 3; i++)
        for (j = i + 1; j < 3; j++)
            if (fr->perm[i] > fr->perm[j])
                d = -d;
    return d;
}

int orb_frame_parse(orb_frame_t fr, const char * text, size_t * col,
                    orb_err_t err)
{
    const char * p = text;
    int n = 0, seen[3] = { 0, 0, 0 };
    for (;;)
    {
        const char * q, * r;
        int ax;
        while (*p == ' ' || *p == '\t' || *p == ',')
            p++;
        if (*p == '\0')
            break;
        for (q = p; *q && *q != ' ' && *q != '\t' && *q != ','; q++)
            ;
        *col = p - text;
        if (n == 3)
            return orb_err_set(err, "frame: more than three axes");
        r = p + (*p == '-' || *p == '+');
        ax = (q - r == 2 && r[0] == 'e') ? r[1] - '1' : -1;
        if (ax < 0 || ax > 2)
            return orb_err_set(err, "frame: '%.*s' is not an axis (e1, e2"
                               " or e3, with an optional sign: -e2)",
                               (int) (q - p), p);
        if (seen[ax])
            return orb_err_set(err, "frame: axis e%d given twice (a frame"
                               " is a signed permutation of e1, e2, e3)",
                               ax + 1);
        seen[ax] = 1;
        fr->perm[n] = ax;
        fr->sign[n] = (*p == '-') ? -1 : 1;
        n++;
        p = q;
    }
    if (n < 3)
    {
        *col = p - text;
        return orb_err_set(err, "frame: %d ax%s given, three needed (the"
                           " tool's axes of the source's e1, e2, e3)", n,
                           n == 1 ? "is" : "es");
    }
    fr->det = frame_det(fr);
    return 0;
}

void orb_frame_get_str(char * buf, size_t n, const orb_frame_t fr)
{
    snprintf(buf, n, "%se%d, %se%d, %se%d", fr->sign[0] < 0 ? "-" : "",
             fr->perm[0] + 1, fr->sign[1] < 0 ? "-" : "", fr->perm[1] + 1,
             fr->sign[2] < 0 ? "-" : "", fr->perm[2] + 1);
}

void orb_frame_inverse(orb_frame_t inv, const orb_frame_t fr)
{
    orb_frame_struct t = *fr;
    int i;
    for (i = 0; i < 3; i++)
    {
        inv->perm[t.perm[i]] = i;
        inv->sign[t.perm[i]] = t.sign[i];
    }
    inv->det = t.det;
}

int orb_frame_param(int * sign, int i, const orb_frame_t fr)
{
    const char * nm = orb_param_names[i];
    char buf[32];
    int a, b, t;
    *sign = 1;
    if (i == ORB_P_A || i == ORB_P_B || i == ORB_P_C)
        return ORB_P_A + fr->perm[i - ORB_P_A];
    if (i == ORB_P_F)
        *sign = fr->det;
    if (i >= ORB_P_F)
        return i;               /* f, h and c are scalars */
    a = fr->perm[nm[1] - '1'];
    *sign = fr->sign[nm[1] - '1'];
    if (nm[0] == 'k' || nm[0] == 'K')
        *sign *= fr->det;       /* omega, l and f are pseudo-quantities */
    if (nm[0] == 's' || nm[0] == 'k')
    {
        snprintf(buf, sizeof(buf), "%c%d", nm[0], a + 1);
        return orb_param_index(buf);
    }
    b = fr->perm[nm[2] - '1'];
    *sign *= fr->sign[nm[2] - '1'];
    if (a > b)                  /* stored as K_ij, J_ij with i <= j */
        t = a, a = b, b = t;
    snprintf(buf, sizeof(buf), "%c%d%d", nm[0], a + 1, b + 1);
    return orb_param_index(buf);
}
