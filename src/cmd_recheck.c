/* cmd_recheck.c: the recheck job (verify/recheck.h). */
#include <string.h>
#include "recheck.h"

int orb_cmd_recheck(int argc, char ** argv)
{
    if (argc == 2 && (strcmp(argv[1], "--help") == 0
                      || strcmp(argv[1], "-h") == 0))
    {
        printf("usage: orbital recheck CERT.json\n"
"Reads a certificate of orbital certify, recomputes every statement from\n"
"its inputs at twice the precision by a second path and checks that each\n"
"stated ball contains the recomputed one, every exact value and status\n"
"agree.  Exit 0 if it holds, 1 naming the first failure (JSON line).\n");
        return 0;
    }
    if (argc != 2)
    {
        fprintf(stderr, "usage: orbital recheck CERT.json\n");
        return 2;
    }
    return vfy_recheck_file(argv[1], stdout);
}
