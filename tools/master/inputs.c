/* foilcat: input signals from a CSV file (see inputs.h). */
#include "inputs.h"
#include "fmi_import.h" /* fcm_seterr */
#include "fmi_os.h"     /* fcm_os_getline */
#include "numbers.h"    /* fc_ReadNumber: the numbers read as the model reads its files' */

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#ifdef _WIN32
#include <io.h>
#else
#include <fcntl.h>
#include <unistd.h>
#endif

/* The largest inputs file read [bytes] (docs/usage.md, "Files the FMU
 * reads", names the model's limits; this is the master's). */
#define FCM_INPUTS_MAX_BYTES (1LL << 30) /* 1 GiB */

/* Opens `path` if it is a regular file of at most FCM_INPUTS_MAX_BYTES,
 * examined through the opened descriptor, as the model's files are
 * (src/files.c): on POSIX systems opened non-blocking, so that a FIFO
 * without a writer cannot block the open; a FIFO, a device (/dev/zero) or a
 * directory is refused at once. */
static FILE *fcm_open_inputs(const char *path, char *err, size_t errlen)
{
    const char *kind = NULL; /* what the file is when it is not a regular one */
    long long size = 0;
#ifdef _WIN32
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        fcm_seterr(err, errlen, "cannot open the inputs file '%s': %s", path, strerror(errno));
        return NULL;
    }
    struct _stat64 st;
    if (_fstat64(_fileno(f), &st) != 0) {
        fcm_seterr(err, errlen, "cannot examine the inputs file '%s': %s", path, strerror(errno));
        fclose(f);
        return NULL;
    }
    if ((st.st_mode & _S_IFMT) != _S_IFREG)
        kind = (st.st_mode & _S_IFMT) == _S_IFDIR   ? "a directory"
               : (st.st_mode & _S_IFMT) == _S_IFCHR ? "a character device"
                                                    : "a pipe";
    size = (long long)st.st_size;
#else
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        fcm_seterr(err, errlen, "cannot open the inputs file '%s': %s", path, strerror(errno));
        return NULL;
    }
    struct stat st;
    if (fstat(fd, &st) != 0) {
        fcm_seterr(err, errlen, "cannot examine the inputs file '%s': %s", path, strerror(errno));
        close(fd);
        return NULL;
    }
    if (!S_ISREG(st.st_mode))
        kind = S_ISFIFO(st.st_mode)  ? "a FIFO (named pipe)"
               : S_ISCHR(st.st_mode) ? "a character device"
               : S_ISDIR(st.st_mode) ? "a directory"
                                     : "another kind of file";
    size = (long long)st.st_size;
    FILE *f = NULL;
    if (kind == NULL && size <= FCM_INPUTS_MAX_BYTES) {
        int flags = fcntl(fd, F_GETFL);
        if (flags != -1) (void)fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
        f = fdopen(fd, "r");
        if (f == NULL) {
            fcm_seterr(err, errlen, "cannot read the inputs file '%s': %s", path, strerror(errno));
            close(fd);
            return NULL;
        }
    } else {
        close(fd);
    }
#endif
    if (kind != NULL) {
        fcm_seterr(err, errlen, "the inputs file '%s' is %s, not a regular file", path, kind);
    } else if (size > FCM_INPUTS_MAX_BYTES) {
        fcm_seterr(err, errlen, "the inputs file '%s' is %lld bytes, over the limit of %lld bytes (1 GiB)", path,
                   size, FCM_INPUTS_MAX_BYTES);
    } else {
        return f;
    }
#ifdef _WIN32
    fclose(f);
#endif
    return NULL;
}

void fcm_inputs_free(fcm_inputs *in)
{
    free(in->line);
    free(in->values);
    free(in->time);
    for (size_t c = in->n_cols; c-- > 0;) free(in->names[c]);
    free(in->names);
    free(in->path);
    memset(in, 0, sizeof *in);
}

/* Split `line` in place at commas into at most `max` trimmed fields (the
 * pointers go to fields[]); returns the number of fields, which may exceed
 * max (the extra ones are not stored). */
static size_t fcm_split(char *line, char **fields, size_t max)
{
    size_t n = 0;
    char *p = line;
    for (;;) {
        char *end = strchr(p, ',');
        if (end != NULL) *end = '\0';
        char *a = p;
        while (*a == ' ' || *a == '\t') a++;
        char *b = a + strlen(a);
        while (b > a && (b[-1] == ' ' || b[-1] == '\t')) *--b = '\0';
        if (n < max) fields[n] = a;
        n++;
        if (end == NULL) break;
        p = end + 1;
    }
    return n;
}

static int fcm_blank(const char *s)
{
    for (; *s != '\0'; s++)
        if (*s != ' ' && *s != '\t') return 0;
    return 1;
}

int fcm_inputs_read(const char *path, fcm_inputs *in, char *err, size_t errlen)
{
    memset(in, 0, sizeof *in);
    FILE *f = fcm_open_inputs(path, err, errlen);
    if (f == NULL) return -1;
    int rc = -1;
    long long bytes = 0; /* read so far: a file that grows while it is read stops at the limit too */
    char *buf = NULL;
    size_t cap = 0, lineno = 0, cap_rows = 0;
    char **fields = NULL;
    size_t n_fields = 0; /* of the header: 1 + n_cols */
    int header_seen = 0, repeats = 0;
    fc_NumberFormat number; /* decimal notation, whatever the locale of the process */
    fc_NumberFormatCurrent(&number);
    in->path = strdup(path);
    if (in->path == NULL) {
        fcm_seterr(err, errlen, "%s: out of memory", path);
        goto done;
    }
    long got;
    errno = 0;
    while ((got = fcm_os_getline(&buf, &cap, f)) >= 0) {
        lineno++;
        bytes += got;
        if (bytes > FCM_INPUTS_MAX_BYTES) {
            fcm_seterr(err, errlen, "%s: the inputs file grew over the limit of %lld bytes (1 GiB) while it was read",
                       path, FCM_INPUTS_MAX_BYTES);
            goto done;
        }
        while (got > 0 && (buf[got - 1] == '\n' || buf[got - 1] == '\r')) buf[--got] = '\0';
        if ((size_t)got != strlen(buf)) {
            fcm_seterr(err, errlen, "%s:%zu: a NUL byte in the line (not a text CSV)", path,
                           lineno);
            goto done;
        }
        if (fcm_blank(buf)) continue;
        if (!header_seen) {
            size_t n = 1;
            for (const char *p = buf; *p != '\0'; p++) n += (*p == ',');
            fields = calloc(n, sizeof *fields);
            in->names = calloc(n, sizeof *in->names);
            if (fields == NULL || in->names == NULL) {
                fcm_seterr(err, errlen, "%s: out of memory", path);
                goto done;
            }
            (void)fcm_split(buf, fields, n);
            n_fields = n;
            for (size_t k = 0; k < n; k++) {
                char *name = fields[k];
                size_t len = strlen(name);
                if (len >= 2 && name[0] == '"' && name[len - 1] == '"') {
                    name[len - 1] = '\0';
                    name++;
                }
                if (k == 0) {
                    /* a UTF-8 byte-order mark, as spreadsheet programs write it */
                    if (strncmp(name, "\xef\xbb\xbf", 3) == 0) name += 3;
                    if (strcmp(name, "time") != 0) {
                        fcm_seterr(err, errlen,
                                       "%s:%zu: column 1 is '%s', expected 'time' (the header "
                                       "is time,NAME,...)",
                                       path, lineno, name);
                        goto done;
                    }
                    continue;
                }
                if (*name == '\0') {
                    fcm_seterr(err, errlen, "%s:%zu: column %zu has an empty name", path,
                                   lineno, k + 1);
                    goto done;
                }
                for (size_t j = 0; j < in->n_cols; j++)
                    if (strcmp(in->names[j], name) == 0) {
                        fcm_seterr(err, errlen, "%s:%zu: column %zu (%s): the name is also "
                                       "column %zu", path, lineno, k + 1, name, j + 2);
                        goto done;
                    }
                in->names[in->n_cols] = strdup(name);
                if (in->names[in->n_cols] == NULL) {
                    fcm_seterr(err, errlen, "%s: out of memory", path);
                    goto done;
                }
                in->n_cols++;
            }
            if (in->n_cols == 0) {
                fcm_seterr(err, errlen, "%s:%zu: no input columns after 'time'", path,
                               lineno);
                goto done;
            }
            header_seen = 1;
            in->header_line = lineno;
            continue;
        }
        size_t n = fcm_split(buf, fields, n_fields);
        if (n != n_fields) {
            fcm_seterr(err, errlen, "%s:%zu: %zu fields, the header has %zu", path, lineno, n,
                           n_fields);
            goto done;
        }
        if (in->n_rows == cap_rows) {
            size_t c = cap_rows ? 2 * cap_rows : 64;
            double *t = realloc(in->time, c * sizeof *t);
            if (t != NULL) in->time = t;
            double *v = t ? realloc(in->values, c * in->n_cols * sizeof *v) : NULL;
            if (v != NULL) in->values = v;
            size_t *l = v ? realloc(in->line, c * sizeof *l) : NULL;
            if (l == NULL) {
                fcm_seterr(err, errlen, "%s: out of memory at line %zu", path, lineno);
                goto done;
            }
            in->line = l;
            cap_rows = c;
        }
        size_t r = in->n_rows;
        for (size_t k = 0; k < n_fields; k++) {
            double v = 0.0;
            const fc_NumberStatus read = fc_ReadNumber(&number, fields[k], strlen(fields[k]), &v);
            const char *name = k == 0 ? "time" : in->names[k - 1];
            if (read != FC_NUMBER_OK) {
                fcm_seterr(err, errlen, "%s:%zu: column %zu (%s): '%s' %s", path, lineno, k + 1, name, fields[k],
                           fc_NumberProblem(read));
                goto done;
            }
            if (k == 0) in->time[r] = v;
            else in->values[r * in->n_cols + k - 1] = v;
        }
        if (r > 0) {
            double tp = in->time[r - 1], t = in->time[r];
            if (t < tp) {
                fcm_seterr(err, errlen,
                               "%s:%zu: column 1 (time): %.17g is before the previous row's "
                               "%.17g (times must increase; the same time twice makes a step)",
                               path, lineno, t, tp);
                goto done;
            }
            if (t == tp) {
                if (++repeats > 1) {
                    fcm_seterr(err, errlen,
                                   "%s:%zu: column 1 (time): %.17g appears a third time (a step "
                                   "is two rows at the same time)",
                                   path, lineno, t);
                    goto done;
                }
            } else {
                repeats = 0;
            }
        }
        in->line[r] = lineno;
        in->n_rows++;
        errno = 0;
    }
    if (ferror(f)) {
        fcm_seterr(err, errlen, "cannot read '%s': %s", path, strerror(errno));
        goto done;
    }
    if (!header_seen) {
        fcm_seterr(err, errlen, "%s: empty (expected a header time,NAME,... and rows)", path);
        goto done;
    }
    if (in->n_rows == 0) {
        fcm_seterr(err, errlen, "%s: no rows after the header", path);
        goto done;
    }
    rc = 0;
done:
    free(fields);
    free(buf);
    fclose(f);
    if (rc != 0) fcm_inputs_free(in);
    return rc;
}

void fcm_inputs_at(const fcm_inputs *in, double t, double tol, double *values)
{
    size_t n = in->n_rows, m = in->n_cols;
    /* j: the last row with time <= t + tol (rows reached); none: before the first */
    size_t lo = 0, hi = n; /* the first row not reached lies in [lo, hi] */
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (in->time[mid] <= t + tol) lo = mid + 1;
        else hi = mid;
    }
    if (lo == 0 || lo == n) { /* before the first row, or after the last: held */
        const double *v = in->values + (lo == 0 ? 0 : (n - 1) * m);
        memcpy(values, v, m * sizeof *values);
        return;
    }
    size_t j = lo - 1;
    double ta = in->time[j], tb = in->time[j + 1]; /* tb > t + tol >= ta, so tb > ta */
    double w = (t - ta) / (tb - ta);
    if (w < 0.0) w = 0.0;
    if (w > 1.0) w = 1.0;
    const double *a = in->values + j * m, *b = in->values + (j + 1) * m;
    for (size_t c = 0; c < m; c++)
        values[c] = w == 0.0 ? a[c] : w == 1.0 ? b[c] : a[c] + w * (b[c] - a[c]);
}
