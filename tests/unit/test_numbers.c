/* The number reader of the files (src/numbers/numbers.c): decimal notation is read,
 * to the double the C compiler gives the same literal and bit for bit what
 * strtod reads in the C locale (the value every file gave before the reader
 * checked the notation); hexadecimal notation, inf, infinity, nan, white
 * space, a comma, text after the number, and a number beyond the range of
 * a double are refused, each with its reason, leaving the value and errno
 * as they were. */
#include <errno.h>
#include <float.h>
#include <stdbool.h>
#include <stdint.h>

#include "check.h"
#include "numbers.h"

static fc_NumberStatus readText(const fc_NumberFormat *f, const char *s, double *v)
{
    return fc_ReadNumber(f, s, strlen(s), v);
}

/* a small deterministic generator of test strings (splitmix64) */
static uint64_t next(uint64_t *state)
{
    uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

int main(void)
{
    fc_TestCounts c;
    fc_TestBegin(&c, "test_numbers");
    fc_NumberFormat f;
    fc_NumberFormatCurrent(&f);
    CHECK_TRUE(&c, f.len == 1 && f.point[0] == '.', "the C locale's point");

    fc_TestCase(&c, "decimal notation is read, as the compiler reads the same literal");
    const struct {
        const char *text;
        double want;
    } good[] = {
        {"12", 12.0},           {"-0.22", -0.22},      {"+1.5", 1.5},       {".5", 0.5},
        {"5.", 5.0},            {"1.e2", 100.0},       {"007", 7.0},        {"1.1892e-6", 1.1892e-6},
        {"3E+04", 3e4},         {"-2.5e-3", -2.5e-3},  {"1e308", 1e308},    {"-1.7976931348623157e308", -DBL_MAX},
        {"2.2250738585072014e-308", DBL_MIN},          {"0.1", 0.1},        {"1025", 1025.0},
        {"13.45", 13.45},       {"0.30000000000000004", 0.30000000000000004},
        /* rounds to DBL_MIN: glibc's strtod sets ERANGE for it, mingw's does not; read alike on both */
        {"2.2250738585072012e-308", DBL_MIN},          {"0e999999", 0.0},   {"-0", -0.0},
    };
    for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
        double v = -1.0;
        fc_NumberStatus st = readText(&f, good[i].text, &v);
        CHECK_TRUE(&c, st == FC_NUMBER_OK && v == good[i].want, "'%s' reads %.17g (status %d), want %.17g",
                   good[i].text, v, (int)st, good[i].want);
    }
    double zero = 1.0;
    CHECK_TRUE(&c, readText(&f, "-0", &zero) == FC_NUMBER_OK && zero == 0.0 && signbit(zero), "'-0' is -0");
    /* the whole of s[0, len), not a terminated string */
    double v = 0.0;
    CHECK_TRUE(&c, fc_ReadNumber(&f, "1.25xyz", 4, &v) == FC_NUMBER_OK && v == 1.25, "the first 4 of '1.25xyz'");
    CHECK_TRUE(&c, fc_ReadNumber(&f, "12345", 2, &v) == FC_NUMBER_OK && v == 12.0, "the first 2 of '12345'");

    fc_TestCase(&c, "what is not decimal notation is refused, with its reason, nothing changed");
    const struct {
        const char *text;
        fc_NumberStatus want;
    } bad[] = {
        {"0x1p-3", FC_NUMBER_HEXADECIMAL}, {"0X.8p1", FC_NUMBER_HEXADECIMAL}, {"-0x10", FC_NUMBER_HEXADECIMAL},
        {"+0xAp0", FC_NUMBER_HEXADECIMAL}, {"inf", FC_NUMBER_NONFINITE},      {"-INF", FC_NUMBER_NONFINITE},
        {"+Infinity", FC_NUMBER_NONFINITE}, {"nan", FC_NUMBER_NONFINITE},     {"-NaN", FC_NUMBER_NONFINITE},
        {"nan(0x7)", FC_NUMBER_NONFINITE}, {"1e999", FC_NUMBER_RANGE},        {"-1e999", FC_NUMBER_RANGE},
        {"1e-400", FC_NUMBER_RANGE},       {"1e-310", FC_NUMBER_RANGE},        {"-4.9e-324", FC_NUMBER_RANGE},
        {"", FC_NUMBER_MALFORMED},          {" 1", FC_NUMBER_MALFORMED},
        {"1 ", FC_NUMBER_MALFORMED},       {"\t1", FC_NUMBER_MALFORMED},       {"\v1", FC_NUMBER_MALFORMED},
        {"0,22", FC_NUMBER_MALFORMED},     {"1.2.3", FC_NUMBER_MALFORMED},     {"9.8x1", FC_NUMBER_MALFORMED},
        {"1e", FC_NUMBER_MALFORMED},       {"1e+", FC_NUMBER_MALFORMED},       {"e5", FC_NUMBER_MALFORMED},
        {".", FC_NUMBER_MALFORMED},        {"-", FC_NUMBER_MALFORMED},         {"+-1", FC_NUMBER_MALFORMED},
        {"--1", FC_NUMBER_MALFORMED},      {"1_000", FC_NUMBER_MALFORMED},     {"0x", FC_NUMBER_MALFORMED},
        {"infinite", FC_NUMBER_MALFORMED}, {"nanx", FC_NUMBER_MALFORMED},      {"1d3", FC_NUMBER_MALFORMED},
        {"\xd9\xa1", FC_NUMBER_MALFORMED}, {"12m", FC_NUMBER_MALFORMED},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        double w = 42.0;
        errno = EDOM;
        fc_NumberStatus st = readText(&f, bad[i].text, &w);
        CHECK_TRUE(&c, st == bad[i].want && w == 42.0 && errno == EDOM,
                   "'%s': status %d (want %d), value %g and errno %d kept", bad[i].text, (int)st, (int)bad[i].want, w,
                   errno);
    }
    /* longer than FC_NUMBER_MAX: refused as such, not read in part */
    {
        static char longNumber[FC_NUMBER_MAX + 16];
        memset(longNumber, '0', sizeof longNumber - 1);
        longNumber[0] = '1';
        longNumber[1] = '.';
        longNumber[sizeof longNumber - 1] = '\0';
        double w = 42.0;
        CHECK_TRUE(&c, readText(&f, longNumber, &w) == FC_NUMBER_TOO_LONG && w == 42.0, "a %zu-character number",
                   strlen(longNumber));
        longNumber[FC_NUMBER_MAX] = '\0';
        CHECK_TRUE(&c, readText(&f, longNumber, &w) == FC_NUMBER_OK && w == 1.0, "an %d-character number",
                   FC_NUMBER_MAX);
    }
    CHECK_TRUE(&c, strstr(fc_NumberProblem(FC_NUMBER_HEXADECIMAL), "hexadecimal") != NULL &&
                       strstr(fc_NumberProblem(FC_NUMBER_NONFINITE), "not a finite number") != NULL &&
                       strstr(fc_NumberProblem(FC_NUMBER_MALFORMED), "not a number") != NULL &&
                       strstr(fc_NumberProblem(FC_NUMBER_RANGE), "range") != NULL &&
                       strstr(fc_NumberProblem(FC_NUMBER_TOO_LONG), "4200") != NULL,
               "each reason says what is wrong");

    fc_TestCase(&c, "every decimal text reads bit for bit as strtod reads it");
    uint64_t state = 2019;
    int differ = 0, refused = 0, notRefused = 0, n = 0;
    char text[64];
    for (; n < 200000; n++) {
        uint64_t r = next(&state);
        const char *sign = (r & 3) == 0 ? "-" : (r & 3) == 1 ? "+" : "";
        unsigned long long mantissa = next(&state) >> (r >> 2 & 63);
        int exponent = (int)(next(&state) % 640) - 320, digits = (int)(r >> 8 & 15) + 1;
        switch (r >> 12 & 3) {
        case 0: /* the shortest round trip of a random double, as the tools write them */
        {
            uint64_t bits = next(&state) & 0x7fefffffffffffffULL;
            double d;
            memcpy(&d, &bits, sizeof d);
            snprintf(text, sizeof text, "%s%.17g", sign, d);
            break;
        }
        case 1: /* digits, a point, digits */
            snprintf(text, sizeof text, "%s%llu.%0*llu", sign, mantissa % 100000, digits,
                     (unsigned long long)(next(&state) % 1000000000000000ULL));
            break;
        case 2: /* an exponent */
            snprintf(text, sizeof text, "%s%llue%d", sign, mantissa, exponent);
            break;
        default: /* a fixed-point figure as a spreadsheet writes it */
            snprintf(text, sizeof text, "%s%.*f", sign, digits, (double)(mantissa % 100000000) / 997.0);
            break;
        }
        errno = 0;
        char *end = NULL;
        double want = strtod(text, &end);
        bool inRange = errno != ERANGE;
        double got = -1.0;
        fc_NumberStatus st = readText(&f, text, &got);
        if (!inRange) { /* strtod says ERANGE: beyond the range of a double, refused */
            if (st == FC_NUMBER_RANGE && got == -1.0)
                refused++;
            else if (notRefused++ < 5)
                printf("  '%s': status %d, not refused as beyond the range\n", text, (int)st);
            continue;
        }
        if (st != FC_NUMBER_OK || memcmp(&got, &want, sizeof got) != 0 || *end != '\0') {
            if (differ++ < 5) printf("  '%s': status %d, %.17g, strtod %.17g\n", text, (int)st, got, want);
        }
    }
    CHECK_TRUE(&c, differ == 0, "%d of %d decimal texts read otherwise than strtod reads them", differ, n);
    CHECK_TRUE(&c, notRefused == 0 && refused > 0, "%d texts beyond the range of a double read (%d refused)",
               notRefused, refused);
    printf("  %d decimal texts read as strtod reads them; %d beyond the range of a double refused\n", n - refused,
           refused);
    return fc_TestFinish(&c);
}
