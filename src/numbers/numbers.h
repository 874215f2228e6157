/* foilcat: numbers in files (numbers.c), read in decimal notation with a
 * decimal point whatever the locale of the process.
 *
 * One reader for every number a file or a user gives: the configuration's
 * values and Froude numbers (config.c), the ASCII STL's coordinates (stl.c;
 * its ignored facet normals also take inf and nan), and in the C master the
 * inputs CSV (tools/master/inputs.c), the numeric options (scenario.c) and
 * the Real values of --set (sim.c): the master links this file alone of
 * the model library (library foilcat_numbers).
 *
 * Accepted: decimal notation, an optional sign, digits with an optional
 * point and fraction (at least one digit, on either side of the point), an
 * optional exponent: 12, -0.22, +1.5, .5, 5., 1.1892e-6, 3E+04. The value
 * is the double strtod gives for that text in the C locale. Refused, each
 * with its reason: anything else (white space, a comma for the point, a
 * second point, text after the number), C's hexadecimal notation (0x1p-3),
 * inf, infinity and nan in any case, a decimal number beyond the range of a
 * double (1e999) or nonzero below its smallest normal magnitude, DBL_MIN
 * = 2.2250738585072014e-308 (1e-310, 1e-400: decided from the value read,
 * so that every C library answers alike), and one longer than
 * FC_NUMBER_MAX characters. The
 * readers trim their own separators (an XML value's white space, a CSV
 * field's spaces) before they ask. */
#ifndef FC_NUMBERS_H
#define FC_NUMBERS_H

#include <stddef.h>

/* The locale's decimal point, found once per file (fc_NumberFormatCurrent). */
typedef struct {
    char point[8];
    size_t len;
} fc_NumberFormat;

/* The longest number read [characters], and as text for messages. */
#define FC_NUMBER_MAX 4200 /* more than a configuration value, FC_PATH_MAX */
#define FC_NUMBER_STRING_(x) #x
#define FC_NUMBER_STRING(x) FC_NUMBER_STRING_(x)
#define FC_NUMBER_MAX_TEXT FC_NUMBER_STRING(FC_NUMBER_MAX)

typedef enum {
    FC_NUMBER_OK = 0,
    FC_NUMBER_MALFORMED,   /* not a number in decimal notation (or nothing) */
    FC_NUMBER_HEXADECIMAL, /* C's hexadecimal notation: 0x1p-3, -0X.8 */
    FC_NUMBER_NONFINITE,   /* inf, infinity, nan, nan(...), in any case, signed or not */
    FC_NUMBER_RANGE,       /* decimal, but beyond the normal range of a double: 1e999, 1e-310 */
    FC_NUMBER_TOO_LONG     /* decimal, longer than FC_NUMBER_MAX characters */
} fc_NumberStatus;

void fc_NumberFormatCurrent(fc_NumberFormat *f);

/* The number that is the whole of s[0, len) (s need not be terminated):
 * FC_NUMBER_OK and its value in *value, or why it is refused (*value is
 * then left as it was). errno is left as it was. */
fc_NumberStatus fc_ReadNumber(const fc_NumberFormat *f, const char *s, size_t len, double *value);

/* What is wrong with a refused number, to follow its quoted text in a
 * message ("'0x1p-3' is in hexadecimal notation: ..."). */
const char *fc_NumberProblem(fc_NumberStatus status);

#endif
