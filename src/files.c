/* foilcat: reading a whole file, for the configuration and mesh readers. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fc_internal.h"

char *fc_ReadFile(const char *path, const char *what, size_t *size, char *err, size_t errSize)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fc_SetError(err, errSize, "%s: cannot open the %s: %s", path, what, strerror(errno));
        return NULL;
    }
    /* grow as needed: works for pipes and special files too */
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap + 1);
    while (buf) {
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (n < cap) break;
        if (cap > ((size_t)1 << 40)) {
            free(buf);
            buf = NULL;
            break;
        }
        char *p = realloc(buf, 2 * cap + 1);
        if (!p) {
            free(buf);
            buf = NULL;
            break;
        }
        buf = p;
        cap *= 2;
    }
    if (!buf) {
        fc_SetError(err, errSize, "%s: out of memory reading the %s", path, what);
    } else if (ferror(f)) {
        fc_SetError(err, errSize, "%s: cannot read the %s: %s", path, what, strerror(errno));
        free(buf);
        buf = NULL;
    } else {
        buf[n] = '\0';
        *size = n;
    }
    fclose(f);
    return buf;
}
