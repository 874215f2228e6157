/* foilcat: a table of input signals read from a CSV file, for the `run`
 * scenario (library fcm_inputs).
 *
 * The file: a header row `time,NAME,NAME,...` (FMU variable names as in
 * modelDescription.xml), then one row per time with a number in every
 * field, SI units (angles in rad). Numbers in decimal notation (0.25,
 * -1.5e-3; src/numbers/numbers.h): hexadecimal notation, inf and nan are refused.
 * Fields are separated by commas; spaces and tabs around a field and a pair
 * of double quotes around a header name are ignored; lines of only spaces
 * and tabs are skipped; CRLF line ends are accepted.
 *
 * Times must not decrease; a time may be given twice in a row, which makes
 * a step there (the first row is the value up to that time, the second the
 * value from it on). Between rows each signal is interpolated linearly;
 * before the first row it holds the first row's value, after the last row
 * the last row's value.
 *
 * Every failing function fills `err` with one line naming the file, and the
 * line and column when they are the cause: "FILE:LINE: column C (NAME): ...". */
#ifndef FCM_INPUTS_H
#define FCM_INPUTS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    char *path;        /* as given */
    size_t header_line; /* the file's line number of the header */
    size_t n_cols;     /* signals, without `time` */
    char **names;      /* n_cols names */
    size_t n_rows;
    double *time;      /* n_rows times */
    double *values;    /* row-major: values[r * n_cols + c] */
    size_t *line;      /* the file's line number of each row (for messages) */
} fcm_inputs;

/* Read and check `path`. Returns 0 and fills *in (free with
 * fcm_inputs_free), or -1 with a reason (*in is then empty). */
int fcm_inputs_read(const char *path, fcm_inputs *in, char *err, size_t errlen);

/* The signals at time t into values[0..n_cols-1]: linear between rows, held
 * before the first and after the last. A row time within `tol` after t
 * counts as reached (so that a step at a communication point falls on that
 * point despite the rounding of the time grid). */
void fcm_inputs_at(const fcm_inputs *in, double t, double tol, double *values);

void fcm_inputs_free(fcm_inputs *in);

#ifdef __cplusplus
}
#endif

#endif
