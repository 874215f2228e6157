/* foilcat tests: the one checking harness of the unit tests (tests/unit)
 * and the FMU tests (tests/fmu). A test program keeps its counts in an
 * fc_TestCounts (zero-initialised, or named with fc_TestBegin), may name
 * its cases with fc_TestCase, counts each check with CHECK_TRUE or
 * CHECK_NEAR (a failed one is printed with its file, line, case and label)
 * and ends with fc_TestFinish: the line "NAME: N checks, N failed" and the
 * exit status, non-zero when a check failed or none ran.
 *
 * No global state: the counts are the caller's, so that threads may keep
 * their own. */
#ifndef FC_CHECK_H
#define FC_CHECK_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* FC_TEST_ASAN is 1 in a build with AddressSanitizer (gcc or clang): its
 * shadow memory defeats an address-space limit, and its slowness a test's
 * time bound, so the tests leave those checks out there */
#if defined(__SANITIZE_ADDRESS__)
#define FC_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FC_TEST_ASAN 1
#endif
#endif

#if defined(__GNUC__)
#define FC_CHECK_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define FC_CHECK_PRINTF(a, b)
#endif

typedef struct {
    const char *name;    /* the test program, for the summary (NULL: "test") */
    const char *current; /* the current case (NULL: none) */
    int passed, failed;
} fc_TestCounts;

void fc_TestBegin(fc_TestCounts *c, const char *name);
/* Names the checks that follow (printed as "-- NAME"). */
void fc_TestCase(fc_TestCounts *c, const char *name);

/* Counts a check; prints it when it fails. Returns cond (0 or 1). */
int fc_Check(fc_TestCounts *c, int cond, const char *file, int line, const char *expr,
             const char *fmt, ...) FC_CHECK_PRINTF(6, 7);
/* |a - b| <= tol, printed with both values when it fails. Returns 0 or 1. */
int fc_CheckNear(fc_TestCounts *c, double a, double b, double tol, const char *what,
                 const char *file, int line);

/* CHECK_TRUE(&counts, condition, "label or format", args...): an expression,
 * the condition's truth. */
#define CHECK_TRUE(counts, cond, ...) \
    fc_Check((counts), (cond) ? 1 : 0, __FILE__, __LINE__, #cond, __VA_ARGS__)
#define CHECK_NEAR(counts, a, b, tol, what) \
    fc_CheckNear((counts), (a), (b), (tol), (what), __FILE__, __LINE__)
/* A condition on a computed value, printed with the value and the expected
 * one when it fails. */
#define CHECK_VALUE(counts, cond, what, got, want) \
    fc_Check((counts), (cond) ? 1 : 0, __FILE__, __LINE__, #cond, "%s: got %.12g, want %.12g", \
             (what), (double)(got), (double)(want))

/* Prints the summary; returns the process exit status. */
int fc_TestFinish(const fc_TestCounts *c);

#endif
