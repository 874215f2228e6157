/* foilcat: numbers of the configuration and the ASCII STL read in the C
 * notation (a decimal point), whatever the locale of the process.
 *
 * The model runs inside an importer's process, which may have set LC_NUMERIC
 * to a locale with a decimal comma (a tool that calls setlocale(LC_ALL, "")
 * under de_DE or fr_FR): strtod then reads "0.22" as 0, stopping at the
 * point, and would accept "0,22". The locale's decimal point is found once
 * per file (fc_NumberFormatCurrent: strtod reads "1.5", or the point with
 * which snprintf writes 1.5 and strtod reads it back); where it is not ".",
 * a number is copied with its "." written as the locale's point and its
 * first locale point cut off (where strtod in the C locale stops), so that
 * strtod reads exactly what it reads in the C locale. In the C locale the
 * number goes to strtod as it is. Nothing of the process is changed (no
 * setlocale, no uselocale): other threads of the importer are not touched. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fc_internal.h"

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

double fc_ParseNumber(const fc_NumberFormat *f, const char *s, size_t len, size_t *used)
{
    if (f->len == 1 && f->point[0] == '.') {
        char *end = NULL;
        double v = strtod(s, &end);
        *used = (size_t)(end - s);
        return v;
    }
    char buf[FC_NUMBER_MAX + 8];
    size_t i = 0, j = 0, points = 0;
    for (; i < len && j + f->len <= FC_NUMBER_MAX; i++) {
        const char c = s[i];
        if (c == f->point[0] || c == '\0') break; /* the C locale's strtod stops at a comma */
        if (c == '.') {
            if (points++) break; /* a second point ends a number */
            memcpy(buf + j, f->point, f->len);
            j += f->len;
        } else {
            buf[j++] = c;
        }
    }
    buf[j] = '\0';
    char *end = NULL;
    double v = strtod(buf, &end);
    const size_t consumed = (size_t)(end - buf);
    /* back to the characters of s: a point stands for f->len characters of buf */
    size_t k = 0, at = 0;
    while (at < consumed) {
        at += s[k] == '.' ? f->len : 1;
        k++;
    }
    *used = k;
    return v;
}
