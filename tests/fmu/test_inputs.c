/* The input table of `foilcat run` (tools/master/inputs.c) on small CSV files whose
 * signals are known at every time: linear between rows, a repeated time a
 * step, held before the first and after the last row; the file's forms
 * (blank lines, CRLF, spaces, quoted names) and its errors with file, line
 * and column. No FMU needed.
 *
 *   test_inputs DIR   (a writable folder for the files) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "inputs.h"
#include "check.h"

static int write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (f == NULL) return -1;
    size_t n = strlen(text);
    int bad = fwrite(text, 1, n, f) != n;
    return (fclose(f) != 0 || bad) ? -1 : 0;
}

/* Read `text` as a file; the error message (if any) into err. */
static int read_text(const char *dir, const char *text, fcm_inputs *in, char *err, size_t errlen)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/inputs-test.csv", dir);
    if (write_file(path, text) != 0) {
        snprintf(err, errlen, "cannot write the test file in %.900s", dir);
        return -2;
    }
    err[0] = '\0';
    return fcm_inputs_read(path, in, err, errlen);
}

static int expect_error(fc_TestCounts *c, const char *dir, const char *text, const char *what)
{
    fcm_inputs in;
    char err[1024];
    int rc = read_text(dir, text, &in, err, sizeof err);
    int ok = CHECK_TRUE(c, rc == -1 && strstr(err, what) != NULL, "error \"%s\": got \"%s\"", what,
                        err);
    if (rc == 0) fcm_inputs_free(&in);
    return ok;
}

int main(int argc, char **argv)
{
    fc_TestCounts tc;
    fc_TestBegin(&tc, "test_inputs");
    const char *dir = argc > 1 ? argv[1] : ".";
    char err[1024];
    fcm_inputs in;
    double v[2];

    /* two signals: a ramp 0 -> 1 over [1, 3], a step of b at t = 2 from 10
     * to 20, then held; blank lines, CRLF, spaces and a quoted name */
    const char *text =
        "time, \"a\" ,b\r\n"
        "\r\n"
        "1, 0, 10\r\n"
        "2, 0.5, 10\r\n"
        "2, 0.5, 20\r\n"
        "\n"
        "3, 1, 20\r\n";
    if (read_text(dir, text, &in, err, sizeof err) != 0) {
        printf("FAIL read: %s\n", err);
        return 1;
    }
    CHECK_VALUE(&tc, in.n_cols == 2 && strcmp(in.names[0], "a") == 0 && strcmp(in.names[1], "b") == 0,
          "two columns a, b", (double)in.n_cols, 2.0);
    CHECK_VALUE(&tc, in.n_rows == 4, "four rows", (double)in.n_rows, 4.0);
    CHECK_VALUE(&tc, in.header_line == 1 && in.line[0] == 3 && in.line[3] == 7, "line numbers of the rows",
          (double)in.line[3], 7.0);
    const double tol = 1e-8;
    fcm_inputs_at(&in, 0.0, tol, v); /* before the first row: held */
    CHECK_VALUE(&tc, v[0] == 0.0 && v[1] == 10.0, "t=0 (before the first row) a", v[0], 0.0);
    fcm_inputs_at(&in, 1.5, tol, v); /* linear */
    CHECK_VALUE(&tc, fabs(v[0] - 0.25) < 1e-15 && v[1] == 10.0, "t=1.5 a (linear)", v[0], 0.25);
    fcm_inputs_at(&in, 1.9, tol, v);
    CHECK_VALUE(&tc, fabs(v[0] - 0.45) < 1e-15 && v[1] == 10.0, "t=1.9 b (before the step)", v[1], 10.0);
    fcm_inputs_at(&in, 2.0, tol, v); /* at the step: the second row */
    CHECK_VALUE(&tc, v[0] == 0.5 && v[1] == 20.0, "t=2 b (at the step: the later row)", v[1], 20.0);
    fcm_inputs_at(&in, 2.0 - 0.5 * tol, tol, v); /* a grid point rounded just below */
    CHECK_VALUE(&tc, v[1] == 20.0, "t=2-tol/2 b (the step counts as reached)", v[1], 20.0);
    fcm_inputs_at(&in, 2.0 - 2.0 * tol, tol, v);
    CHECK_VALUE(&tc, v[1] == 10.0, "t=2-2tol b (not yet)", v[1], 10.0);
    fcm_inputs_at(&in, 2.5, tol, v);
    CHECK_VALUE(&tc, fabs(v[0] - 0.75) < 1e-15 && v[1] == 20.0, "t=2.5 a (linear after the step)", v[0],
          0.75);
    fcm_inputs_at(&in, 3.0, tol, v);
    CHECK_VALUE(&tc, v[0] == 1.0 && v[1] == 20.0, "t=3 a (the last row)", v[0], 1.0);
    fcm_inputs_at(&in, 100.0, tol, v); /* after the last row: held */
    CHECK_VALUE(&tc, v[0] == 1.0 && v[1] == 20.0, "t=100 a (held after the last row)", v[0], 1.0);
    fcm_inputs_free(&in);

    /* one row: constant */
    if (read_text(dir, "time,a\n5,0.3\n", &in, err, sizeof err) != 0) {
        printf("FAIL read: %s\n", err);
        return 1;
    }
    fcm_inputs_at(&in, 0.0, tol, v);
    CHECK_VALUE(&tc, v[0] == 0.3, "one row: held at t=0", v[0], 0.3);
    fcm_inputs_at(&in, 9.0, tol, v);
    CHECK_VALUE(&tc, v[0] == 0.3, "one row: held at t=9", v[0], 0.3);
    fcm_inputs_free(&in);

    /* the errors: file, line and column */
    char missing[4096];
    snprintf(missing, sizeof missing, "%s/no-such-dir/none.csv", dir);
    int rc = fcm_inputs_read(missing, &in, err, sizeof err);
    CHECK_TRUE(&tc, rc == -1 && strstr(err, "none.csv") != NULL && strstr(err, "No such file") != NULL,
               "missing file: %s", err);
    expect_error(&tc, dir, "", "inputs-test.csv: empty");
    expect_error(&tc, dir, "time,a\n", "inputs-test.csv: no rows after the header");
    expect_error(&tc, dir, "t,a\n0,1\n", "inputs-test.csv:1: column 1 is 't', expected 'time'");
    expect_error(&tc, dir, "time\n0\n", "inputs-test.csv:1: no input columns");
    expect_error(&tc, dir, "time,a,,b\n0,1,2,3\n", "inputs-test.csv:1: column 3 has an empty name");
    expect_error(&tc, dir, "time,a,b,a\n0,1,2,3\n",
                 "inputs-test.csv:1: column 4 (a): the name is also column 2");
    expect_error(&tc, dir, "time,a\n0,1\n\n1,x\n",
                 "inputs-test.csv:4: column 2 (a): 'x' is not a number");
    expect_error(&tc, dir, "time,a\n0,1\n1,\n", "inputs-test.csv:3: column 2 (a): '' is not a number");
    expect_error(&tc, dir, "time,a\n0,inf\n", "inputs-test.csv:2: column 2 (a): 'inf' is not a finite number");
    /* decimal notation only (src/numbers/numbers.h): strtod would read these */
    expect_error(&tc, dir, "time,a\n0,0x1p-2\n",
                 "inputs-test.csv:2: column 2 (a): '0x1p-2' is in hexadecimal notation (numbers are read in decimal "
                 "notation only");
    expect_error(&tc, dir, "time,a\n0X1,1\n", "inputs-test.csv:2: column 1 (time): '0X1' is in hexadecimal notation");
    expect_error(&tc, dir, "time,a\n0,1\n1,NaN\n", "inputs-test.csv:3: column 2 (a): 'NaN' is not a finite number");
    expect_error(&tc, dir, "time,a\n0,-Infinity\n",
                 "inputs-test.csv:2: column 2 (a): '-Infinity' is not a finite number");
    expect_error(&tc, dir, "time,a\n0,1e999\n",
                 "inputs-test.csv:2: column 2 (a): '1e999' is beyond the range of a double");
    expect_error(&tc, dir, "time,a\n0,\v1\n", "inputs-test.csv:2: column 2 (a): '\v1' is not a number");
    expect_error(&tc, dir, "time,a\n0,0,5\n", "inputs-test.csv:2: 3 fields, the header has 2");
    /* every form of decimal notation is read */
    if (read_text(dir, "time,a,b\n-1.,.5,+2\n1E-1,1.5e+0,-0.25\n", &in, err, sizeof err) != 0) {
        printf("FAIL read: %s\n", err);
        return 1;
    }
    CHECK_TRUE(&tc, in.n_rows == 2 && in.time[0] == -1.0 && in.values[0] == 0.5 && in.values[1] == 2.0 &&
                        in.time[1] == 0.1 && in.values[2] == 1.5 && in.values[3] == -0.25,
               "-1., .5, +2, 1E-1, 1.5e+0 and -0.25 read");
    fcm_inputs_free(&in);
    expect_error(&tc, dir, "time,a\n0,1\n1,1,1\n", "inputs-test.csv:3: 3 fields, the header has 2");
    expect_error(&tc, dir, "time,a\n0,1\n2,1\n1,1\n",
                 "inputs-test.csv:4: column 1 (time): 1 is before the previous row's 2");
    expect_error(&tc, dir, "time,a\n0,1\n1,1\n1,2\n1,3\n",
                 "inputs-test.csv:5: column 1 (time): 1 appears a third time");
    return fc_TestFinish(&tc);
}
