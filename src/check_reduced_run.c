/* check_reduced_run.c: a series of check-reduced trials. */
#include <math.h>
#include "orbital.h"

void orb_check_reduced_run(orb_cr_summary_t s, const orb_model_t base,
                           const orb_cr_opts_t o, FILE * log)
{
    orb_rand_t r;
    long t;

    s->trials = o->trials;
    s->passed = 0;
    s->errors = 0;
    s->first_error[0] = '\0';
    s->tol = o->digits ? pow(10.0, -(double) (o->digits - 15)) : 1e-9;
    s->best = HUGE_VAL;
    s->worst = 0.0;
    s->flipped = HUGE_VAL;
    orb_rand_init(r, o->seed);
    for (t = 0; t < o->trials; t++)
    {
        orb_cr_result_t res;
        orb_err_t err;
        int ok;
        if (orb_check_reduced_trial(res, base, r, o, err))
        {
            if (s->errors++ == 0)
                snprintf(s->first_error, sizeof(s->first_error), "%s",
                         err->msg);
            if (log != NULL)
                fprintf(log, "trial %4ld  ERROR %s\n", t + 1, err->msg);
            continue;
        }
        ok = res->points >= 5 && res->max_rel <= s->tol;
        s->passed += ok;
        s->worst = fmax(s->worst, res->max_rel);
        s->best = fmin(s->best, res->max_rel);
        s->flipped = fmin(s->flipped, res->max_rel_flipped);
        if (log != NULL)
            fprintf(log, "trial %4ld  residual %.2e  points %3ld"
                    "  drift(h) %.1e  drift(f) %.1e  sign reversed %.1e"
                    "  %s\n", t + 1, res->max_rel, res->points,
                    res->energy_drift, res->cyclic_drift,
                    res->max_rel_flipped, ok ? "pass"
                    : (res->points < 5 ? "FAIL (too few points)" : "FAIL"));
    }
}
