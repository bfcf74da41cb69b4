/* jsonread.c -- a strict recursive-descent JSON parser into a tree (jsonread.h). */
#include "jsonread.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

struct cu_jval {
    cu_jtype type;
    int line, column;
    int b;
    double num;
    char *str;       /* string value */
    size_t n;        /* items of an array, members of an object */
    cu_jval *items;  /* array items; object values */
    char **keys;     /* object keys */
};

struct cu_jdoc {
    cu_jval root;
    char file[CU_ERR_PATH];
};

typedef struct {
    const char *s, *end;
    int line;
    const char *line_start;
    const char *file;
    cu_error *err;
} parser;

/* ---- freeing ---------------------------------------------------------------------------- */

static void free_val(cu_jval *v)
{
    if (v->type == CU_JSTRING)
        free(v->str);
    if (v->type == CU_JARRAY || v->type == CU_JOBJECT) {
        for (size_t i = 0; i < v->n; i++) {
            free_val(&v->items[i]);
            if (v->keys)
                free(v->keys[i]);
        }
        free(v->items);
        free(v->keys);
    }
}

void cu_jdoc_free(cu_jdoc *doc)
{
    if (!doc)
        return;
    free_val(&doc->root);
    free(doc);
}

/* ---- errors ----------------------------------------------------------------------------- */

static int col_of(const parser *p, const char *at)
{
    /* columns count characters, not bytes: skip UTF-8 continuation bytes */
    int c = 1;
    for (const char *q = p->line_start; q < at; q++)
        if (((unsigned char)*q & 0xC0) != 0x80)
            c++;
    return c;
}

static cu_status perr(parser *p, const char *at, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static cu_status perr(parser *p, const char *at, const char *fmt, ...)
{
    char msg[CU_ERR_TEXT];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return cu_error_set(p->err, CU_EINPUT, p->file, p->line, col_of(p, at), NULL, "%s", msg);
}

static cu_status nomem(parser *p) { return cu_error_set(p->err, CU_ENOMEM, p->file, 0, 0, NULL, "out of memory"); }

/* What stands at the cursor, for "expected X, got Y" messages. */
static void describe_at(const parser *p, char *buf, size_t size)
{
    if (p->s >= p->end) {
        snprintf(buf, size, "the end of the file");
        return;
    }
    unsigned char c = (unsigned char)*p->s;
    if (c >= 0x20 && c < 0x7f)
        snprintf(buf, size, "'%c'", c);
    else
        snprintf(buf, size, "byte 0x%02x", c);
}

/* ---- lexing ----------------------------------------------------------------------------- */

static void skip_ws(parser *p)
{
    while (p->s < p->end) {
        char c = *p->s;
        if (c == '\n') {
            p->line++;
            p->line_start = p->s + 1;
        } else if (c != ' ' && c != '\t' && c != '\r') {
            break;
        }
        p->s++;
    }
}

static int literal(parser *p, const char *word)
{
    size_t n = strlen(word);
    if ((size_t)(p->end - p->s) >= n && memcmp(p->s, word, n) == 0) {
        p->s += n;
        return 1;
    }
    return 0;
}

static int is_digit(char c) { return c >= '0' && c <= '9'; }

static cu_status parse_number(parser *p, cu_jval *v)
{
    const char *start = p->s, *q = p->s;
    if (q < p->end && *q == '-')
        q++;
    if (q >= p->end || !is_digit(*q))
        return perr(p, start, "a number needs a digit after '-'");
    if (*q == '0') {
        q++;
        if (q < p->end && is_digit(*q))
            return perr(p, start, "a number must not have a leading zero");
    } else {
        while (q < p->end && is_digit(*q))
            q++;
    }
    if (q < p->end && *q == '.') {
        q++;
        if (q >= p->end || !is_digit(*q))
            return perr(p, q, "a digit must follow the decimal point");
        while (q < p->end && is_digit(*q))
            q++;
    }
    if (q < p->end && (*q == 'e' || *q == 'E')) {
        q++;
        if (q < p->end && (*q == '+' || *q == '-'))
            q++;
        if (q >= p->end || !is_digit(*q))
            return perr(p, q, "a digit must follow the exponent");
        while (q < p->end && is_digit(*q))
            q++;
    }
    char buf[128];
    size_t n = (size_t)(q - start);
    char *heap = NULL, *text = buf;
    if (n >= sizeof buf) {
        heap = malloc(n + 1);
        if (!heap)
            return nomem(p);
        text = heap;
    }
    memcpy(text, start, n);
    text[n] = '\0';
    errno = 0;
    double d = strtod(text, NULL);
    free(heap);
    /* overflow gives +-HUGE_VAL: JSON cannot mean infinity, so that is an error; underflow to a
     * denormal or zero is a faithful reading and accepted */
    if (isinf(d))
        return perr(p, start, "number %.*s is out of the range of a double", (int)(n > 40 ? 40 : n), start);
    v->type = CU_JNUMBER;
    v->num = d;
    p->s = q;
    return CU_OK;
}

static int hex4(const char *q, unsigned *out)
{
    unsigned v = 0;
    for (int i = 0; i < 4; i++) {
        char c = q[i];
        v <<= 4;
        if (c >= '0' && c <= '9')
            v |= (unsigned)(c - '0');
        else if (c >= 'a' && c <= 'f')
            v |= (unsigned)(c - 'a' + 10);
        else if (c >= 'A' && c <= 'F')
            v |= (unsigned)(c - 'A' + 10);
        else
            return 0;
    }
    *out = v;
    return 1;
}

static size_t put_utf8(char *o, unsigned cp)
{
    if (cp < 0x80) {
        o[0] = (char)cp;
        return 1;
    }
    if (cp < 0x800) {
        o[0] = (char)(0xC0 | (cp >> 6));
        o[1] = (char)(0x80 | (cp & 0x3F));
        return 2;
    }
    if (cp < 0x10000) {
        o[0] = (char)(0xE0 | (cp >> 12));
        o[1] = (char)(0x80 | ((cp >> 6) & 0x3F));
        o[2] = (char)(0x80 | (cp & 0x3F));
        return 3;
    }
    o[0] = (char)(0xF0 | (cp >> 18));
    o[1] = (char)(0x80 | ((cp >> 12) & 0x3F));
    o[2] = (char)(0x80 | ((cp >> 6) & 0x3F));
    o[3] = (char)(0x80 | (cp & 0x3F));
    return 4;
}

/* Length of a valid UTF-8 sequence at q (at most avail bytes), 0 when invalid (overlong forms,
 * surrogates and code points above U+10FFFF are invalid). */
static size_t utf8_len(const unsigned char *q, size_t avail)
{
    unsigned c = q[0];
    size_t n;
    unsigned cp;
    if (c < 0x80)
        return 1;
    if (c >= 0xC2 && c <= 0xDF) {
        n = 2;
        cp = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        cp = c & 0x0F;
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        cp = c & 0x07;
    } else {
        return 0;
    }
    if (avail < n)
        return 0;
    for (size_t i = 1; i < n; i++) {
        if ((q[i] & 0xC0) != 0x80)
            return 0;
        cp = (cp << 6) | (q[i] & 0x3F);
    }
    if ((n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000) || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 0;
    return n;
}

/* A string starting at the opening quote; *out gets a malloc'ed NUL-terminated copy. */
static cu_status parse_string(parser *p, char **out)
{
    const char *open = p->s;
    p->s++; /* the quote */
    /* the decoded text is never longer than the source */
    const char *q = p->s;
    while (q < p->end && *q != '"') {
        if (*q == '\\' && q + 1 < p->end)
            q++;
        q++;
    }
    if (q >= p->end)
        return perr(p, open, "string is not closed (no '\"' before the end of the file)");
    char *buf = malloc((size_t)(q - p->s) + 1);
    if (!buf)
        return nomem(p);
    size_t n = 0;
    while (*p->s != '"') {
        unsigned char c = (unsigned char)*p->s;
        if (c < 0x20) {
            free(buf);
            return perr(p, p->s, "control character 0x%02x inside a string (write it as an escape)", c);
        }
        if (c == '\\') {
            const char *esc = p->s;
            char e = p->s[1];
            p->s += 2;
            switch (e) {
            case '"': buf[n++] = '"'; break;
            case '\\': buf[n++] = '\\'; break;
            case '/': buf[n++] = '/'; break;
            case 'b': buf[n++] = '\b'; break;
            case 'f': buf[n++] = '\f'; break;
            case 'n': buf[n++] = '\n'; break;
            case 'r': buf[n++] = '\r'; break;
            case 't': buf[n++] = '\t'; break;
            case 'u': {
                unsigned cp;
                if (p->end - p->s < 4 || !hex4(p->s, &cp)) {
                    free(buf);
                    return perr(p, esc, "\\u must be followed by four hex digits");
                }
                p->s += 4;
                if (cp >= 0xD800 && cp <= 0xDBFF) {
                    unsigned lo;
                    if (p->end - p->s < 6 || p->s[0] != '\\' || p->s[1] != 'u' || !hex4(p->s + 2, &lo) ||
                        lo < 0xDC00 || lo > 0xDFFF) {
                        free(buf);
                        return perr(p, esc, "lone UTF-16 surrogate \\u%04X in a string", cp);
                    }
                    p->s += 6;
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                } else if (cp >= 0xDC00 && cp <= 0xDFFF) {
                    free(buf);
                    return perr(p, esc, "lone UTF-16 surrogate \\u%04X in a string", cp);
                } else if (cp == 0) {
                    free(buf);
                    return perr(p, esc, "\\u0000 (a NUL character) is not allowed in a string");
                }
                /* "\uXXXX" is 6 bytes and the UTF-8 form at most 3 (4 for a 12-byte pair) */
                n += put_utf8(buf + n, cp);
                break;
            }
            default:
                free(buf);
                return perr(p, esc, "unknown escape '\\%c' in a string", e >= 0x20 && e < 0x7f ? e : '?');
            }
            continue;
        }
        size_t k = utf8_len((const unsigned char *)p->s, (size_t)(p->end - p->s));
        if (k == 0) {
            free(buf);
            return perr(p, p->s, "string is not valid UTF-8 (byte 0x%02x)", c);
        }
        memcpy(buf + n, p->s, k);
        n += k;
        p->s += k;
    }
    p->s++; /* closing quote */
    buf[n] = '\0';
    *out = buf;
    return CU_OK;
}

/* ---- values ----------------------------------------------------------------------------- */

static cu_status parse_value(parser *p, cu_jval *v, int depth);

static int grow(cu_jval **items, char ***keys, size_t *cap, size_t n)
{
    if (n < *cap)
        return 1;
    size_t nc = *cap ? 2 * *cap : 8;
    cu_jval *q = realloc(*items, nc * sizeof *q);
    if (!q)
        return 0;
    *items = q;
    if (keys) {
        char **k = realloc(*keys, nc * sizeof *k);
        if (!k)
            return 0;
        *keys = k;
    }
    *cap = nc;
    return 1;
}

static cu_status parse_array(parser *p, cu_jval *v, int depth)
{
    v->type = CU_JARRAY;
    p->s++;
    skip_ws(p);
    size_t cap = 0;
    if (p->s < p->end && *p->s == ']') {
        p->s++;
        return CU_OK;
    }
    for (;;) {
        if (!grow(&v->items, NULL, &cap, v->n))
            return nomem(p);
        cu_jval *it = &v->items[v->n];
        memset(it, 0, sizeof *it);
        cu_status st = parse_value(p, it, depth + 1);
        if (st) {
            /* not counted yet: what it built so far goes here */
            free_val(it);
            return st;
        }
        v->n++;
        skip_ws(p);
        if (p->s < p->end && *p->s == ',') {
            p->s++;
            skip_ws(p);
            if (p->s < p->end && *p->s == ']')
                return perr(p, p->s, "trailing comma before ']'");
            continue;
        }
        if (p->s < p->end && *p->s == ']') {
            p->s++;
            return CU_OK;
        }
        char got[32];
        describe_at(p, got, sizeof got);
        return perr(p, p->s, "expected ',' or ']' in an array, got %s", got);
    }
}

static cu_status parse_object(parser *p, cu_jval *v, int depth)
{
    v->type = CU_JOBJECT;
    p->s++;
    skip_ws(p);
    size_t cap = 0;
    if (p->s < p->end && *p->s == '}') {
        p->s++;
        return CU_OK;
    }
    for (;;) {
        if (p->s >= p->end || *p->s != '"') {
            char got[32];
            describe_at(p, got, sizeof got);
            return perr(p, p->s, "expected a key in double quotes, got %s", got);
        }
        const char *key_at = p->s;
        int key_line = p->line;
        const char *key_line_start = p->line_start;
        char *key;
        cu_status st = parse_string(p, &key);
        if (st)
            return st;
        for (size_t i = 0; i < v->n; i++)
            if (strcmp(v->keys[i], key) == 0) {
                p->line = key_line;
                p->line_start = key_line_start;
                st = perr(p, key_at, "duplicate key \"%s\" (first at line %d)", key, v->items[i].line);
                free(key);
                return st;
            }
        if (!grow(&v->items, &v->keys, &cap, v->n)) {
            free(key);
            return nomem(p);
        }
        v->keys[v->n] = key;
        cu_jval *it = &v->items[v->n];
        memset(it, 0, sizeof *it);
        /* the member counts from here on, so it is freed with the object on any failure */
        v->n++;
        skip_ws(p);
        if (p->s >= p->end || *p->s != ':') {
            char got[32];
            describe_at(p, got, sizeof got);
            it->type = CU_JNULL;
            return perr(p, p->s, "expected ':' after the key \"%s\", got %s", key, got);
        }
        p->s++;
        skip_ws(p);
        st = parse_value(p, it, depth + 1);
        if (st)
            return st;
        skip_ws(p);
        if (p->s < p->end && *p->s == ',') {
            p->s++;
            skip_ws(p);
            if (p->s < p->end && *p->s == '}')
                return perr(p, p->s, "trailing comma before '}'");
            continue;
        }
        if (p->s < p->end && *p->s == '}') {
            p->s++;
            return CU_OK;
        }
        char got[32];
        describe_at(p, got, sizeof got);
        return perr(p, p->s, "expected ',' or '}' in an object, got %s", got);
    }
}

static cu_status parse_value(parser *p, cu_jval *v, int depth)
{
    skip_ws(p);
    v->type = CU_JNULL;
    v->line = p->line;
    v->column = col_of(p, p->s);
    if (depth > CU_JREAD_MAX_DEPTH)
        return perr(p, p->s, "nesting deeper than %d levels", CU_JREAD_MAX_DEPTH);
    if (p->s >= p->end)
        return perr(p, p->s, "expected a value, got the end of the file");
    switch (*p->s) {
    case '{':
        return parse_object(p, v, depth);
    case '[':
        return parse_array(p, v, depth);
    case '"': {
        char *s;
        cu_status st = parse_string(p, &s);
        if (st)
            return st;
        v->type = CU_JSTRING;
        v->str = s;
        return CU_OK;
    }
    case 't':
    case 'f':
    case 'n':
        if (literal(p, "true")) {
            v->type = CU_JBOOL;
            v->b = 1;
            return CU_OK;
        }
        if (literal(p, "false")) {
            v->type = CU_JBOOL;
            v->b = 0;
            return CU_OK;
        }
        if (literal(p, "null"))
            return CU_OK;
        break;
    default:
        if (*p->s == '-' || is_digit(*p->s))
            return parse_number(p, v);
        break;
    }
    char got[32];
    describe_at(p, got, sizeof got);
    return perr(p, p->s, "expected a value (object, array, string, number, true, false or null), got %s", got);
}

cu_status cu_jdoc_parse(const char *text, size_t len, const char *name, cu_jdoc **out, cu_error *err)
{
    *out = NULL;
    cu_jdoc *d = calloc(1, sizeof *d);
    if (!d)
        return cu_error_set(err, CU_ENOMEM, name, 0, 0, NULL, "out of memory");
    snprintf(d->file, sizeof d->file, "%s", name ? name : "");
    parser p = {text, text + len, 1, text, d->file, err};
    /* a UTF-8 byte order mark is tolerated (RFC 8259 allows ignoring it) */
    if (len >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB &&
        (unsigned char)text[2] == 0xBF) {
        p.s += 3;
        p.line_start = p.s;
    }
    cu_status st = parse_value(&p, &d->root, 0);
    if (st == CU_OK) {
        skip_ws(&p);
        if (p.s < p.end) {
            char got[32];
            describe_at(&p, got, sizeof got);
            st = perr(&p, p.s, "unexpected %s after the end of the JSON value", got);
        }
    }
    if (st) {
        cu_jdoc_free(d);
        return st;
    }
    *out = d;
    return CU_OK;
}

cu_status cu_jdoc_load(const char *path, cu_jdoc **out, cu_error *err)
{
    *out = NULL;
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL, "cannot open: %s", strerror(errno));
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    if (!buf) {
        fclose(fp);
        return cu_error_set(err, CU_ENOMEM, path, 0, 0, NULL, "out of memory");
    }
    for (;;) {
        if (n == cap) {
            if (cap >= (size_t)CU_JREAD_MAX_BYTES) {
                free(buf);
                fclose(fp);
                return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL, "file larger than %ld MiB",
                                    CU_JREAD_MAX_BYTES >> 20);
            }
            char *q = realloc(buf, 2 * cap);
            if (!q) {
                free(buf);
                fclose(fp);
                return cu_error_set(err, CU_ENOMEM, path, 0, 0, NULL, "out of memory");
            }
            buf = q;
            cap *= 2;
        }
        size_t got = fread(buf + n, 1, cap - n, fp);
        n += got;
        if (got == 0)
            break;
    }
    int bad = ferror(fp);
    fclose(fp);
    if (bad) {
        free(buf);
        return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL, "read error");
    }
    cu_status st = cu_jdoc_parse(buf, n, path, out, err);
    free(buf);
    return st;
}

const cu_jval *cu_jdoc_root(const cu_jdoc *doc) { return doc ? &doc->root : NULL; }
const char *cu_jdoc_file(const cu_jdoc *doc) { return doc ? doc->file : ""; }

/* ---- accessors -------------------------------------------------------------------------- */

cu_jtype cu_jv_type(const cu_jval *v) { return v ? v->type : CU_JNULL; }
int cu_jv_is(const cu_jval *v, cu_jtype t) { return v && v->type == t; }

const char *cu_jv_describe(const cu_jval *v)
{
    if (!v)
        return "nothing";
    switch (v->type) {
    case CU_JOBJECT: return "an object";
    case CU_JARRAY: return "an array";
    case CU_JNUMBER: return "a number";
    case CU_JSTRING: return "a string";
    case CU_JBOOL: return v->b ? "true" : "false";
    default: return "null";
    }
}

int cu_jv_line(const cu_jval *v) { return v ? v->line : 0; }
int cu_jv_column(const cu_jval *v) { return v ? v->column : 0; }

size_t cu_jv_size(const cu_jval *v)
{
    return v && (v->type == CU_JARRAY || v->type == CU_JOBJECT) ? v->n : 0;
}

const cu_jval *cu_jv_item(const cu_jval *arr, size_t i)
{
    return arr && arr->type == CU_JARRAY && i < arr->n ? &arr->items[i] : NULL;
}

const char *cu_jv_key(const cu_jval *obj, size_t i)
{
    return obj && obj->type == CU_JOBJECT && i < obj->n ? obj->keys[i] : NULL;
}

const cu_jval *cu_jv_value(const cu_jval *obj, size_t i)
{
    return obj && obj->type == CU_JOBJECT && i < obj->n ? &obj->items[i] : NULL;
}

const cu_jval *cu_jv_get(const cu_jval *obj, const char *key)
{
    if (!obj || obj->type != CU_JOBJECT || !key)
        return NULL;
    for (size_t i = 0; i < obj->n; i++)
        if (strcmp(obj->keys[i], key) == 0)
            return &obj->items[i];
    return NULL;
}

const cu_jval *cu_jv_path(const cu_jval *v, const char *path)
{
    const char *s = path;
    while (v && s && *s) {
        if (*s == '.') {
            s++;
            continue;
        }
        if (*s == '[') {
            char *end;
            errno = 0;
            unsigned long i = strtoul(s + 1, &end, 10);
            if (end == s + 1 || *end != ']' || errno)
                return NULL;
            v = cu_jv_item(v, (size_t)i);
            s = end + 1;
            continue;
        }
        size_t n = strcspn(s, ".[");
        char key[256];
        if (n >= sizeof key)
            return NULL;
        memcpy(key, s, n);
        key[n] = '\0';
        v = cu_jv_get(v, key);
        s += n;
    }
    return v;
}

int cu_jv_is_number(const cu_jval *v) { return v && v->type == CU_JNUMBER; }

/* The strings Cushion writes for non-finite numbers. */
static int special_number(const char *s)
{
    return !strcasecmp(s, "inf") || !strcasecmp(s, "+inf") || !strcasecmp(s, "infinity") ||
           !strcasecmp(s, "-inf") || !strcasecmp(s, "-infinity") || !strcasecmp(s, "nan");
}

double cu_jv_number(const cu_jval *v)
{
    if (!v)
        return NAN;
    if (v->type == CU_JNUMBER)
        return v->num;
    if (v->type == CU_JSTRING) {
        const char *s = v->str;
        if (!strcasecmp(s, "inf") || !strcasecmp(s, "+inf") || !strcasecmp(s, "infinity"))
            return INFINITY;
        if (!strcasecmp(s, "-inf") || !strcasecmp(s, "-infinity"))
            return -INFINITY;
    }
    return NAN;
}

const char *cu_jv_string(const cu_jval *v) { return v && v->type == CU_JSTRING ? v->str : NULL; }

int cu_jv_bool(const cu_jval *v, int dflt) { return v && v->type == CU_JBOOL ? v->b : dflt; }

double cu_jv_get_number(const cu_jval *obj, const char *key) { return cu_jv_number(cu_jv_get(obj, key)); }
const char *cu_jv_get_string(const cu_jval *obj, const char *key) { return cu_jv_string(cu_jv_get(obj, key)); }

cu_status cu_jv_error(const cu_jdoc *doc, const cu_jval *v, const char *field, cu_error *err, const char *fmt, ...)
{
    char msg[CU_ERR_TEXT];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return cu_error_set(err, CU_EINPUT, cu_jdoc_file(doc), cu_jv_line(v), cu_jv_column(v), field, "%s", msg);
}

cu_status cu_jv_numbers(const cu_jdoc *doc, const cu_jval *v, const char *field, double **out, size_t *n,
                        cu_error *err)
{
    *out = NULL;
    *n = 0;
    if (!cu_jv_is(v, CU_JARRAY))
        return cu_jv_error(doc, v, field, err, "expected an array of numbers, got %s", cu_jv_describe(v));
    if (v->n == 0)
        return CU_OK;
    double *a = malloc(v->n * sizeof *a);
    if (!a)
        return cu_error_set(err, CU_ENOMEM, cu_jdoc_file(doc), 0, 0, field, "out of memory");
    for (size_t i = 0; i < v->n; i++) {
        const cu_jval *it = &v->items[i];
        if (it->type != CU_JNUMBER && it->type != CU_JNULL && !(it->type == CU_JSTRING && special_number(it->str))) {
            free(a);
            return cu_jv_error(doc, it, field, err, "item %zu: expected a number, got %s", i, cu_jv_describe(it));
        }
        a[i] = cu_jv_number(it);
    }
    *out = a;
    *n = v->n;
    return CU_OK;
}
