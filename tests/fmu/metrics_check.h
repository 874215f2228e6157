/* The check of the metrics tests (no FMU): print each comparison, count the
 * failures in a local `failures`. */
#ifndef FCM_METRICS_CHECK_H
#define FCM_METRICS_CHECK_H

#include <stdio.h>

static inline void check_at(int *failures, int cond, const char *what, double got, double want)
{
    printf("%s %s: got %.12g, want %.12g\n", cond ? "ok  " : "FAIL", what, got, want);
    if (!cond) (*failures)++;
}
#define check(...) check_at(&failures, __VA_ARGS__)

#endif
