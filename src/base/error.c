/* error.c -- the error record. */
#include "error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void cu_error_clear(cu_error *err)
{
    if (err)
        memset(err, 0, sizeof *err);
}

cu_status cu_error_set(cu_error *err, cu_status status, const char *file, int line, int column,
                       const char *field, const char *fmt, ...)
{
    if (!err)
        return status;
    err->status = status;
    snprintf(err->file, sizeof err->file, "%s", file ? file : "");
    err->line = line;
    err->column = column;
    snprintf(err->field, sizeof err->field, "%s", field ? field : "");
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return status;
}

void cu_error_format(const cu_error *err, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    if (err->file[0]) {
        if (err->line > 0)
            n += snprintf(buf + n, size - n, "%s:%d:%d: ", err->file, err->line, err->column);
        else
            n += snprintf(buf + n, size - n, "%s: ", err->file);
    }
    if (n < size && err->field[0])
        n += snprintf(buf + n, size - n, "field '%s': ", err->field);
    if (n < size)
        snprintf(buf + n, size - n, "%s", err->message);
}
