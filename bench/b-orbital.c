/* b-orbital.c: building (5) and one check-reduced trial. */
#include <time.h>
#include "orbital.h"

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/* Prints the median of reps timings of one job. */
static void row(const char * name, int reps, int job)
{
    double t[16], tmp;
    int i, j;
    for (i = 0; i < reps; i++)
    {
        orb_model_t m;
        orb_orbital_t eq;
        orb_err_t err;
        double t0;
        orb_model_init(m);
        if (job == 1)
            orb_model_set_list(m, "A=3/2,B=5/4,C=17/10,s1=1/3,s2=-1/5,"
                "s3=2/7,k1=1/2,k2=1/3,k3=-1/4,K11=1/5,K12=1/6,K13=1/7,"
                "K22=-1/3,K23=1/9,K33=1/2,J11=1/4,J12=-1/8,J13=1/3,"
                "J22=1/5,J23=1/6,J33=-1/7", err);
        t0 = now_ms();
        if (job <= 1)
        {
            orb_orbital_build(eq, m, ORB_U_ROUTH, err);
            t[i] = now_ms() - t0;
            orb_orbital_clear(eq);
        }
        else
        {
            orb_cr_opts_t o;
            orb_cr_result_t res;
            orb_rand_t r;
            orb_cr_opts_init(o);
            o->digits = (job == 3) ? 40 : 0;
            orb_rand_init(r, 1 + i);
            orb_check_reduced_trial(res, m, r, o, err);
            t[i] = now_ms() - t0;
        }
        orb_model_clear(m);
    }
    for (i = 0; i < reps; i++)
        for (j = i + 1; j < reps; j++)
            if (t[j] < t[i])
                tmp = t[i], t[i] = t[j], t[j] = tmp;
    printf("%-44s %10.2f ms\n", name, t[reps / 2]);
}

int main(void)
{
    row("build (5), fluid model, all symbolic", 9, 0);
    row("build (5), fluid model, numeric", 9, 1);
    row("check-reduced trial, double", 5, 2);
    row("check-reduced trial, 40 digits", 3, 3);
    return 0;
}
