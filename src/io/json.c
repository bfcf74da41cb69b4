/* json.c -- streaming JSON writer. */
#include "json.h"

#include <math.h>
#include <stdlib.h>

void cu_json_init(cu_json *j, FILE *fp, int pretty)
{
    j->fp = fp;
    j->pretty = pretty;
    j->depth = 0;
    j->count[0] = 0;
    j->after_key = 0;
}

static void newline(cu_json *j)
{
    if (!j->pretty)
        return;
    fputc('\n', j->fp);
    for (int i = 0; i < j->depth; i++)
        fputs("  ", j->fp);
}

/* Separator and indentation before a value or a key. */
static void before_item(cu_json *j)
{
    if (j->after_key) {
        j->after_key = 0;
        return;
    }
    if (j->depth > 0) {
        if (j->count[j->depth] > 0)
            fputc(',', j->fp);
        newline(j);
    }
    j->count[j->depth]++;
}

static void open(cu_json *j, char c)
{
    before_item(j);
    fputc(c, j->fp);
    if (j->depth + 1 < CU_JSON_MAX_DEPTH)
        j->depth++;
    j->count[j->depth] = 0;
}

static void close_(cu_json *j, char c)
{
    int had = j->count[j->depth];
    if (j->depth > 0)
        j->depth--;
    if (had)
        newline(j);
    fputc(c, j->fp);
    if (j->depth == 0 && j->pretty)
        fputc('\n', j->fp);
}

void cu_json_begin_object(cu_json *j) { open(j, '{'); }
void cu_json_end_object(cu_json *j) { close_(j, '}'); }
void cu_json_begin_array(cu_json *j) { open(j, '['); }
void cu_json_end_array(cu_json *j) { close_(j, ']'); }

size_t cu_utf8_sequence(const unsigned char *p)
{
    if (*p < 0x80)
        return 1;
    int n = (*p & 0xE0) == 0xC0 ? 1 : (*p & 0xF0) == 0xE0 ? 2 : (*p & 0xF8) == 0xF0 ? 3 : -1;
    if (n < 0 || (n == 1 && *p < 0xC2) || (n == 3 && *p > 0xF4))
        return 0;
    for (int k = 1; k <= n; k++)
        if ((p[k] & 0xC0) != 0x80)
            return 0;
    /* overlong three- and four-byte forms, surrogates, beyond U+10FFFF */
    if ((n == 2 && *p == 0xE0 && p[1] < 0xA0) || (n == 2 && *p == 0xED && p[1] >= 0xA0) ||
        (n == 3 && *p == 0xF0 && p[1] < 0x90) || (n == 3 && *p == 0xF4 && p[1] >= 0x90))
        return 0;
    return (size_t)n + 1;
}

static void write_string(FILE *fp, const char *s)
{
    fputc('"', fp);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        switch (*p) {
        case '"': fputs("\\\"", fp); break;
        case '\\': fputs("\\\\", fp); break;
        case '\n': fputs("\\n", fp); break;
        case '\r': fputs("\\r", fp); break;
        case '\t': fputs("\\t", fp); break;
        default:
            if (*p < 0x20) {
                fprintf(fp, "\\u%04x", *p);
            } else {
                /* a byte that is not UTF-8 (a file name, say) becomes U+FFFD: the JSON stays valid */
                size_t n = cu_utf8_sequence(p);
                if (n == 0)
                    fputs("\xef\xbf\xbd", fp);
                else
                    fwrite(p, 1, n, fp);
                if (n > 1)
                    p += n - 1;
            }
        }
    }
    fputc('"', fp);
}

void cu_json_key(cu_json *j, const char *key)
{
    before_item(j);
    write_string(j->fp, key);
    fputs(j->pretty ? ": " : ":", j->fp);
    j->after_key = 1;
}

void cu_json_number(cu_json *j, double v)
{
    before_item(j);
    if (!isfinite(v))
        fputs("null", j->fp);
    else if (v == 0.0)
        fputs("0", j->fp); /* also folds -0 so output does not depend on the sign of zero */
    else {
        /* the shortest of 15, 16, 17 significant digits that reads back to the same double, so a
         * re-read value is the computed one (17 always round-trips a binary64) */
        char buf[40];
        for (int d = 15; d <= 17; d++) {
            snprintf(buf, sizeof buf, "%.*g", d, v);
            if (strtod(buf, NULL) == v)
                break;
        }
        fputs(buf, j->fp);
    }
}

void cu_json_int(cu_json *j, long v)
{
    before_item(j);
    fprintf(j->fp, "%ld", v);
}

void cu_json_string(cu_json *j, const char *s)
{
    before_item(j);
    write_string(j->fp, s ? s : "");
}

void cu_json_bool(cu_json *j, int b)
{
    before_item(j);
    fputs(b ? "true" : "false", j->fp);
}

void cu_json_null(cu_json *j)
{
    before_item(j);
    fputs("null", j->fp);
}

void cu_json_kv_number(cu_json *j, const char *key, double v) { cu_json_key(j, key); cu_json_number(j, v); }
void cu_json_kv_int(cu_json *j, const char *key, long v) { cu_json_key(j, key); cu_json_int(j, v); }
void cu_json_kv_string(cu_json *j, const char *key, const char *s) { cu_json_key(j, key); cu_json_string(j, s); }
void cu_json_kv_bool(cu_json *j, const char *key, int b) { cu_json_key(j, key); cu_json_bool(j, b); }
void cu_json_kv_null(cu_json *j, const char *key) { cu_json_key(j, key); cu_json_null(j); }

void cu_json_kv_real(cu_json *j, const char *key, double v)
{
    if (isnan(v))
        cu_json_kv_null(j, key);
    else if (isinf(v))
        cu_json_kv_string(j, key, v > 0 ? "inf" : "-inf");
    else
        cu_json_kv_number(j, key, v);
}
