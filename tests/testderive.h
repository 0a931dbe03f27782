/*
    testderive.h: the derivation of an ansatz text on a model file, for
    the tests of the ansaetze and models.
*/
#ifndef TESTDERIVE_H
#define TESTDERIVE_H

#include "derive.h"

/* Reads the model file (NULL: the paper's fluid model) into m (or a
   model of its own when m is NULL), applies set (model parameters and
   ansatz constants) and derives text into d with the flags of
   orb_derive; any failure fails the test. */
static inline void test_derive_flags(orb_derived_t d, orb_model_struct * m,
                                     const char * file, const char * set,
                                     const char * text, int flags)
{
    orb_model_t own;
    orb_ansatz_t a;
    orb_err_t err;
    orb_model_struct * mm = m != NULL ? m : own;
    if (m == NULL)
        orb_model_init(own);
    orb_ansatz_init(a);
    TEST_ASSERT(orb_ansatz_parse_poly(a, text, err) == 0, "%s: %s", text,
                err->msg);
    TEST_ASSERT(file == NULL || orb_model_read_file(mm, file, err) == 0,
                "%s", err->msg);
    TEST_ASSERT(orb_ansatz_set_list(a, mm, set, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_ansatz_bind(a, mm, err) == 0, "%s", err->msg);
    TEST_ASSERT(orb_derive(d, mm, a, flags, err) == 0, "%s: %s", text,
                err->msg);
    orb_ansatz_clear(a);
    if (m == NULL)
        orb_model_clear(own);
}

/* test_derive_flags without flags. */
static inline void test_derive(orb_derived_t d, orb_model_struct * m,
                               const char * file, const char * set,
                               const char * text)
{
    test_derive_flags(d, m, file, set, text, 0);
}

#endif
