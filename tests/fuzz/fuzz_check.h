/* foilcat fuzz targets: a failed property check aborts (libFuzzer and the
 * replay both report it as a crash, with the input). */
#ifndef FC_FUZZ_CHECK_H
#define FC_FUZZ_CHECK_H

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#define FUZZ_CHECK(cond)                                                                       \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            fprintf(stderr, "%s:%d: fuzz check failed: %s\n", __FILE__, __LINE__, #cond);      \
            abort();                                                                           \
        }                                                                                      \
    } while (0)

/* libxml2 sends the messages it cannot attach to a parser context to its
 * generic error handler, stderr by default: the FMU must never write to the
 * importer's stderr, so the targets that parse XML make any such message a
 * failure (the handler is per thread; set before each input). */
#include <libxml/xmlerror.h>

static inline void fuzzNoGenericError(void *ctx, const char *msg, ...)
{
    (void)ctx;
    char text[512];
    va_list ap;
    va_start(ap, msg);
    vsnprintf(text, sizeof text, msg, ap);
    va_end(ap);
    fprintf(stderr, "fuzz check failed: libxml2 would write to stderr: %s\n", text);
    abort();
}

#define FUZZ_NO_XML_STDERR() xmlSetGenericErrorFunc(NULL, fuzzNoGenericError)

#endif
