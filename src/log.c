/* foilcat: messages. */
#include <stdio.h>

#include "fc_internal.h"

void fc_Log(const fc_Logger *logger, fc_LogLevel level, const char *fmt, ...)
{
    if (!logger || !logger->fn) return;
    char msg[FC_MESSAGE_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    logger->fn(logger->ctx, level, msg);
}

void fc_SetError(char *err, size_t errSize, const char *fmt, ...)
{
    if (!err || errSize == 0) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, errSize, fmt, ap);
    va_end(ap);
}
