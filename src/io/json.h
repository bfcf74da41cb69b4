/* json.h -- a small streaming JSON writer (output only; Cushion never parses JSON it did not
 * write itself except in `cushion report`, which uses its own reader).
 *
 * Numbers are written with "%.15g" so that output is deterministic and readable; NaN and
 * infinities become null (JSON has no such values).  Commas and indentation are handled here.
 */
#ifndef CU_JSON_H
#define CU_JSON_H

#include <stdio.h>

#define CU_JSON_MAX_DEPTH 32

typedef struct {
    FILE *fp;
    int pretty;
    int depth;
    int count[CU_JSON_MAX_DEPTH]; /* items written at each depth */
    int after_key;
} cu_json;

void cu_json_init(cu_json *j, FILE *fp, int pretty);
void cu_json_begin_object(cu_json *j);
void cu_json_end_object(cu_json *j);
void cu_json_begin_array(cu_json *j);
void cu_json_end_array(cu_json *j);
void cu_json_key(cu_json *j, const char *key);
void cu_json_number(cu_json *j, double v);
void cu_json_int(cu_json *j, long v);
void cu_json_string(cu_json *j, const char *s);
void cu_json_bool(cu_json *j, int b);
void cu_json_null(cu_json *j);

/* key + value shorthands */
void cu_json_kv_number(cu_json *j, const char *key, double v);
void cu_json_kv_int(cu_json *j, const char *key, long v);
void cu_json_kv_string(cu_json *j, const char *key, const char *s);
void cu_json_kv_bool(cu_json *j, const char *key, int b);
void cu_json_kv_null(cu_json *j, const char *key);
/* A real that may not be finite: NaN -> null (unknown), +-inf -> the strings "inf" / "-inf" (an
 * error bar that cannot be trusted, an unbounded margin), else the number. */
void cu_json_kv_real(cu_json *j, const char *key, double v);

/* Length of the valid UTF-8 sequence at p (1 for ASCII, 2-4), 0 when p starts no valid one
 * (overlong forms, surrogates and code points beyond U+10FFFF are not valid). */
size_t cu_utf8_sequence(const unsigned char *p);

#endif
