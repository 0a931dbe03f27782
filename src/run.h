/*
    run.h: steps of the main job (orbital run) kept in their own files.

    Copyright (C) 2026 The orbital authors.  GPL-2.0-or-later.
*/
#ifndef RUN_H
#define RUN_H

#ifdef __cplusplus
extern "C" {
#endif

/* Certifies a default point of the paper's A = B branch, emits its time
   solution as C, compiles and runs it and checks it against the
   integrator of (1) and the Arb reference, printing a summary (outputs in
   out/).  Returns 0 if everything is as expected, 1 otherwise. */
int orb_run_time_solution(void);

#ifdef __cplusplus
}
#endif

#endif
