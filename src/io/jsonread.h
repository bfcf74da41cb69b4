/* jsonread.h -- reading a JSON file into a tree (RFC 8259), with positions for messages.
 *
 * Cushion writes JSON with json.h and reads it back only in `cushion report`, which turns the
 * results of a run into a dossier.  A file is parsed whole; the tree stays valid until
 * cu_jdoc_free.  Every value knows its 1-based line and column, so a message about a value
 * points at it ("results.json:41:17: ...").
 *
 * Strict parsing: one value per file (surrounding white space only), no trailing commas, no
 * comments, no duplicate keys within an object, strings in valid UTF-8 with the JSON escapes
 * (\u surrogate pairs are joined; a lone surrogate or \u0000 is an error), nesting at most
 * CU_JREAD_MAX_DEPTH deep.  Numbers follow the JSON grammar and are read as doubles.
 *
 * The accessors are forgiving: they take NULL (an absent value) and a value of the wrong type
 * alike and return NULL, 0 or NaN, so a report section can ask "is this data here?" in one
 * call.  JSON has no NaN or infinity; Cushion's writer turns them into null, and error bars
 * that are unbounded are written as the string "inf".  cu_jv_number() reads null as NaN and
 * the strings "inf", "-inf", "nan" as what they say.
 */
#ifndef CU_JSONREAD_H
#define CU_JSONREAD_H

#include <stddef.h>

#include "error.h"

#define CU_JREAD_MAX_DEPTH 256
#define CU_JREAD_MAX_BYTES (256L * 1024 * 1024)

typedef enum { CU_JNULL = 0, CU_JBOOL, CU_JNUMBER, CU_JSTRING, CU_JARRAY, CU_JOBJECT } cu_jtype;

typedef struct cu_jval cu_jval;
typedef struct cu_jdoc cu_jdoc;

/* Parse the file at path.  CU_EINPUT with file, line and column for a syntax error or an
 * unreadable file; CU_ENOMEM when memory runs out. */
cu_status cu_jdoc_load(const char *path, cu_jdoc **doc, cu_error *err);
/* Parse len bytes of text; name is the file name used in messages. */
cu_status cu_jdoc_parse(const char *text, size_t len, const char *name, cu_jdoc **doc, cu_error *err);
void cu_jdoc_free(cu_jdoc *doc); /* NULL is allowed */

const cu_jval *cu_jdoc_root(const cu_jdoc *doc);
const char *cu_jdoc_file(const cu_jdoc *doc);

/* ---- values ----------------------------------------------------------------------------- */

/* The type of v; CU_JNULL for NULL too (absent and null look the same to a reader). */
cu_jtype cu_jv_type(const cu_jval *v);
int cu_jv_is(const cu_jval *v, cu_jtype t);
/* "an object", "an array", "a number", "a string", "true/false", "null", "nothing". */
const char *cu_jv_describe(const cu_jval *v);
int cu_jv_line(const cu_jval *v);
int cu_jv_column(const cu_jval *v);

/* Members of an object, or items of an array (0 for anything else). */
size_t cu_jv_size(const cu_jval *v);
/* Item i of an array (NULL out of range or not an array). */
const cu_jval *cu_jv_item(const cu_jval *arr, size_t i);
/* Member i of an object in file order: its key and its value. */
const char *cu_jv_key(const cu_jval *obj, size_t i);
const cu_jval *cu_jv_value(const cu_jval *obj, size_t i);
/* Member by key (NULL when obj is not an object or has no such key). */
const cu_jval *cu_jv_get(const cu_jval *obj, const char *key);
/* Walk a path of keys and indices: "scenes[2].series.t_s", "a.b".  NULL when any step fails. */
const cu_jval *cu_jv_path(const cu_jval *v, const char *path);

/* A finite or non-finite number: a JSON number; null -> NaN; the strings "inf", "+inf",
 * "-inf", "nan" (any case) -> their value.  NaN for anything else or NULL. */
double cu_jv_number(const cu_jval *v);
/* 1 when v is a JSON number (not null, not a string). */
int cu_jv_is_number(const cu_jval *v);
/* The text of a string (NUL-terminated; no embedded NUL), NULL for anything else. */
const char *cu_jv_string(const cu_jval *v);
/* true -> 1, false -> 0, anything else -> dflt. */
int cu_jv_bool(const cu_jval *v, int dflt);

/* Shorthands on a member: cu_jv_number(cu_jv_get(obj, key)) etc. */
double cu_jv_get_number(const cu_jval *obj, const char *key);
const char *cu_jv_get_string(const cu_jval *obj, const char *key);

/* An array of numbers (null and "inf"-style strings as cu_jv_number) copied into a new
 * malloc'ed array.  CU_EINPUT (at the value's position, with field named) when v is not an
 * array or holds something that is not a number; CU_ENOMEM. *out is NULL for an empty array. */
cu_status cu_jv_numbers(const cu_jdoc *doc, const cu_jval *v, const char *field, double **out, size_t *n,
                        cu_error *err);

/* Report an error at v (its file, line and column); message printf-style.  Returns CU_EINPUT. */
cu_status cu_jv_error(const cu_jdoc *doc, const cu_jval *v, const char *field, cu_error *err, const char *fmt,
                      ...) __attribute__((format(printf, 5, 6)));

#endif
