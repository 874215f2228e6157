/* foilcat: numbers of the files read, in decimal notation with a decimal
 * point, whatever the locale of the process (numbers.h says what is
 * accepted and what is refused).
 *
 * strtod alone would not do: it reads C's hexadecimal notation (0x1p-3),
 * inf, infinity and nan, and skips leading white space, none of which a
 * naval architect's file means as a number; and it follows the locale. So
 * the text is first matched against the decimal notation here, and only
 * text that matches goes to strtod, which gives the correctly rounded
 * double it has always given for it.
 *
 * The model runs inside an importer's process, which may have set LC_NUMERIC
 * to a locale with a decimal comma (a tool that calls setlocale(LC_ALL, "")
 * under de_DE or fr_FR): strtod then reads "0.22" as 0, stopping at the
 * point, and would accept "0,22". The locale's decimal point is found once
 * per file (fc_NumberFormatCurrent: strtod reads "1.5", or the point with
 * which snprintf writes 1.5 and strtod reads it back); the number is copied
 * with its "." written as the locale's point, so that strtod reads exactly
 * what it reads in the C locale. Nothing of the process is changed (no
 * setlocale, no uselocale): other threads of the importer are not touched. */
#include "numbers.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


void fc_NumberFormatCurrent(fc_NumberFormat *f)
{
    f->point[0] = '.';
    f->point[1] = '\0';
    f->len = 1;
    /* what strtod itself reads, not only what snprintf writes: the two could
     * follow different locales in some C libraries */
    if (strtod("1.5", NULL) == 1.5) return; /* the C notation: strtod as it is */
    char probe[32];
    int n = snprintf(probe, sizeof probe, "%.1f", 1.5); /* "1,5", or a multibyte point */
    size_t len = n > 2 ? (size_t)n - 2 : 0;
    if (len == 0 || len >= sizeof f->point || probe[0] != '1' || probe[n - 1] != '5') return;
    if (strtod(probe, NULL) != 1.5) return; /* not the point strtod reads: nothing better to do */
    memcpy(f->point, probe + 1, len);
    f->point[len] = '\0';
    f->len = len;
}

static size_t skipDigits(const char *s, size_t i, size_t len)
{
    while (i < len && s[i] >= '0' && s[i] <= '9') i++;
    return i;
}

/* true if s[0, len) is a number in decimal notation: [+-], digits, [. digits]
 * (a digit on one side of the point at least), [e|E [+-] digits] */
static bool isDecimal(const char *s, size_t len)
{
    size_t i = 0;
    if (i < len && (s[i] == '+' || s[i] == '-')) i++;
    const size_t intStart = i;
    i = skipDigits(s, i, len);
    size_t digits = i - intStart;
    if (i < len && s[i] == '.') {
        const size_t fracStart = ++i;
        i = skipDigits(s, i, len);
        digits += i - fracStart;
    }
    if (digits == 0) return false;
    if (i < len && (s[i] == 'e' || s[i] == 'E')) {
        i++;
        if (i < len && (s[i] == '+' || s[i] == '-')) i++;
        const size_t expStart = i;
        i = skipDigits(s, i, len);
        if (i == expStart) return false;
    }
    return i == len;
}

/* s[0, len) is `word` in any case */
static bool isWord(const char *s, size_t len, const char *word)
{
    if (len != strlen(word)) return false;
    for (size_t i = 0; i < len; i++) {
        char c = s[i];
        if (c >= 'A' && c <= 'Z') c = (char)(c - 'A' + 'a');
        if (c != word[i]) return false;
    }
    return true;
}

static bool isHexDigit(char c)
{
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

/* What text that is not decimal notation is, for the message. */
static fc_NumberStatus classify(const char *s, size_t len)
{
    size_t i = len > 0 && (s[0] == '+' || s[0] == '-') ? 1 : 0;
    const char *t = s + i;
    const size_t n = len - i;
    if (n >= 3 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X') && (isHexDigit(t[2]) || t[2] == '.'))
        return FC_NUMBER_HEXADECIMAL;
    if (isWord(t, n, "inf") || isWord(t, n, "infinity") || isWord(t, n, "nan") ||
        (n >= 5 && isWord(t, 4, "nan(") && t[n - 1] == ')'))
        return FC_NUMBER_NONFINITE;
    return FC_NUMBER_MALFORMED;
}

fc_NumberStatus fc_ReadNumber(const fc_NumberFormat *f, const char *s, size_t len, double *value)
{
    if (!s || !isDecimal(s, len)) return s ? classify(s, len) : FC_NUMBER_MALFORMED;
    if (len > FC_NUMBER_MAX) return FC_NUMBER_TOO_LONG;
    /* a terminated copy for strtod, the point written as the locale's */
    char buf[FC_NUMBER_MAX + sizeof f->point];
    size_t j = 0;
    for (size_t i = 0; i < len; i++) {
        if (s[i] == '.') {
            memcpy(buf + j, f->point, f->len);
            j += f->len;
        } else {
            buf[j++] = s[i];
        }
    }
    buf[j] = '\0';
    const int saved = errno;
    errno = 0;
    char *end = NULL;
    const double v = strtod(buf, &end);
    /* from the value: C libraries differ on ERANGE near DBL_MIN (glibc sets
     * it for text that rounds up to DBL_MIN, mingw's does not); ERANGE is
     * asked only for nonzero text read as zero */
    const bool range = !isfinite(v) || (v != 0.0 && fabs(v) < DBL_MIN) || (v == 0.0 && errno == ERANGE);
    errno = saved;
    if ((size_t)(end - buf) != j) return FC_NUMBER_MALFORMED; /* not read as a whole: a locale without "." */
    if (range) return FC_NUMBER_RANGE;
    *value = v;
    return FC_NUMBER_OK;
}

const char *fc_NumberProblem(fc_NumberStatus status)
{
    switch (status) {
    case FC_NUMBER_OK:
        return "is a number";
    case FC_NUMBER_HEXADECIMAL:
        return "is in hexadecimal notation (numbers are read in decimal notation only)";
    case FC_NUMBER_NONFINITE:
        return "is not a finite number";
    case FC_NUMBER_RANGE:
        return "is beyond the range of a double (magnitudes from 2.2e-308 to 1.8e308, or 0)";
    case FC_NUMBER_TOO_LONG:
        return "is a number longer than " FC_NUMBER_MAX_TEXT " characters";
    case FC_NUMBER_MALFORMED:
    default:
        return "is not a number";
    }
}
