/* error.h -- error codes and the error record every library call fills in.
 *
 * The library never prints and never exits: a failing call returns a cu_status and,
 * when given a cu_error, describes the failure there (where in which input file, which
 * field, what was expected).  The CLI turns that into a message and an exit status.
 */
#ifndef CU_ERROR_H
#define CU_ERROR_H

#include <stddef.h>

typedef enum {
    CU_OK = 0,
    CU_EINPUT = 2,   /* bad input: a file, a key, a value, a usage error (exit status 2) */
    CU_ESOLVER = 3,  /* the ODE solver failed or hit its step limit */
    CU_ENOMEM = 4,   /* allocation failed */
    CU_EIO = 5,      /* a file could not be written */
    CU_EINTERNAL = 6 /* an invariant of the program broke (a bug) */
} cu_status;

#define CU_ERR_TEXT 512
#define CU_ERR_PATH 1024

typedef struct {
    cu_status status;
    char file[CU_ERR_PATH]; /* input file, "" when not about a file */
    int line, column;       /* 1-based; 0 when unknown */
    char field[256];        /* dotted key path, e.g. "cushion.vents.area.max"; "" when none */
    char message[CU_ERR_TEXT];
} cu_error;

/* Clear an error record (status CU_OK, all text empty). NULL is allowed. */
void cu_error_clear(cu_error *err);

/* Fill err (when not NULL) and return status; the message is printf-formatted. */
cu_status cu_error_set(cu_error *err, cu_status status, const char *file, int line, int column,
                       const char *field, const char *fmt, ...)
    __attribute__((format(printf, 7, 8)));

/* One-line rendering "file:line:column: field 'f': message" into buf. */
void cu_error_format(const cu_error *err, char *buf, size_t size);

#endif
