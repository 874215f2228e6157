/* foilcat fuzz targets: a failed property check aborts (libFuzzer and the
 * replay both report it as a crash, with the input). */
#ifndef FC_FUZZ_CHECK_H
#define FC_FUZZ_CHECK_H

#include <stdio.h>
#include <stdlib.h>

#define FUZZ_CHECK(cond)                                                                       \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            fprintf(stderr, "%s:%d: fuzz check failed: %s\n", __FILE__, __LINE__, #cond);      \
            abort();                                                                           \
        }                                                                                      \
    } while (0)

#endif
