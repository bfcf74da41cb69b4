/* csv.c -- time-history CSV reader (see csv.h). */
#include "csv.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "json.h"
#include "units.h"

#define CSV_MAX_COLS 256

/* One cell of a line: [b, e) after trimming blanks; col is the 1-based position of b. */
typedef struct {
    const char *b, *e;
    int col;
} cell;

static int is_blank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

/* Split line at sep into cells (blanks trimmed); returns the number of cells, or -1 when there
 * are more than max -- then *extra_col (when not NULL) is the 1-based position of the first
 * cell beyond max.  cells has room for max entries and no more is ever written. */
static int split(const char *line, char sep, cell *cells, int max, int *extra_col)
{
    int n = 0;
    const char *p = line;
    for (;;) {
        const char *q = p;
        while (*q && *q != sep && *q != '\n')
            q++;
        const char *b = p, *e = q;
        while (b < e && is_blank(*b) && *b != sep)
            b++;
        while (e > b && is_blank(e[-1]))
            e--;
        if (n >= max) {
            if (extra_col)
                *extra_col = (int)(b - line) + 1;
            return -1;
        }
        /* an all-blank cell points at its start for the message */
        cells[n].b = b;
        cells[n].e = e;
        cells[n].col = (int)(b - line) + 1;
        n++;
        if (*q != sep)
            break;
        p = q + 1;
    }
    return n;
}

static int blank_line(const char *s)
{
    while (*s && is_blank(*s))
        s++;
    return *s == '\0';
}

static int comment_line(const char *s)
{
    while (*s && is_blank(*s))
        s++;
    return *s == '#';
}

static void chop_eol(char *s)
{
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == '\n' || s[n - 1] == '\r'))
        s[--n] = '\0';
}

/* Copy [b, e) into dst (size bytes), trimmed; 0 when it does not fit. */
static int copy_span(char *dst, size_t size, const char *b, const char *e)
{
    while (b < e && is_blank(*b))
        b++;
    while (e > b && is_blank(e[-1]))
        e--;
    size_t n = (size_t)(e - b);
    if (n + 1 > size)
        return 0;
    memcpy(dst, b, n);
    dst[n] = '\0';
    return 1;
}

/* Split a header cell into name and unit: "t [s]", "a (g)", "force/N", or a bare name. */
static int parse_header_cell(cu_csv_col *c, const char *b, const char *e)
{
    if (e - b >= 2 && *b == '"' && e[-1] == '"') {
        b++;
        e--;
    }
    if (!copy_span(c->text, sizeof c->text, b, e))
        return 0;
    const char *t = c->text, *end = t + strlen(t);
    const char *open = NULL, *close = NULL;
    if (end > t && (end[-1] == ']' || end[-1] == ')')) {
        char want = end[-1] == ']' ? '[' : '(';
        for (const char *p = t; p < end - 1; p++)
            if (*p == want)
                open = p;
        close = end - 1;
    }
    if (open) {
        if (!copy_span(c->name, sizeof c->name, t, open) ||
            !copy_span(c->unit, sizeof c->unit, open + 1, close))
            return 0;
        return 1;
    }
    const char *slash = strchr(t, '/');
    if (slash) {
        if (!copy_span(c->name, sizeof c->name, t, slash) ||
            !copy_span(c->unit, sizeof c->unit, slash + 1, end))
            return 0;
        return 1;
    }
    c->unit[0] = '\0';
    return copy_span(c->name, sizeof c->name, t, end);
}

void cu_csv_free(cu_csv *csv)
{
    if (!csv)
        return;
    for (size_t j = 0; csv->col && j < csv->n_cols; j++)
        free(csv->col[j].v);
    free(csv->col);
    free(csv->line);
    memset(csv, 0, sizeof *csv);
}

static cu_status fail(cu_csv *csv, cu_error *err, cu_status st, int line, int col, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));

/* Fill err at path:line:col, free what was read so far. */
static cu_status fail(cu_csv *csv, cu_error *err, cu_status st, int line, int col, const char *fmt, ...)
{
    char msg[CU_ERR_TEXT];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    cu_error_set(err, st, csv->path, line, col, NULL, "%s", msg);
    cu_csv_free(csv);
    return st;
}

/* Time unit factor to s, or 0 when not a time unit. */
static double time_factor(const char *u)
{
    if (!*u || !strcmp(u, "s"))
        return 1.0;
    if (!strcmp(u, "ms"))
        return 1e-3;
    if (!strcmp(u, "us") || !strcmp(u, "\xc2\xb5s"))
        return 1e-6;
    return 0.0;
}

/* Read the header row: names, units, separator, time factor. */
/* 1-based character position of the first byte that is not valid UTF-8 in s, or 0. */
static int bad_utf8(const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    for (int col = 1; *p; col++) {
        size_t n = cu_utf8_sequence(p);
        if (n == 0)
            return col;
        p += n;
    }
    return 0;
}

static cu_status read_header(cu_csv *csv, char *line, int lineno, cell *cells, char *sep,
                             double *tfac, cu_error *err)
{
    /* names go into JSON and PDF text: they must be valid UTF-8 */
    int bad = bad_utf8(line);
    if (bad)
        return fail(csv, err, CU_EINPUT, lineno, bad,
                    "the header is not valid UTF-8 here: expected column names in UTF-8 (or ASCII)");
    *sep = strchr(line, ',') ? ',' : strchr(line, ';') ? ';' : strchr(line, '\t') ? '\t' : ',';
    int extra = 1;
    int nc = split(line, *sep, cells, CSV_MAX_COLS, &extra);
    if (nc < 0)
        return fail(csv, err, CU_EINPUT, lineno, extra, "the header has more than %d columns (the limit is %d)",
                    CSV_MAX_COLS, CSV_MAX_COLS);
    if (nc < 2)
        return fail(csv, err, CU_EINPUT, lineno, 1,
                    "the header has one column: expected the time and at least one signal, "
                    "separated by commas");
    csv->col = calloc((size_t)nc, sizeof *csv->col);
    if (!csv->col)
        return fail(csv, err, CU_ENOMEM, lineno, 1, "out of memory");
    csv->n_cols = (size_t)nc;
    csv->header_line = lineno;
    for (int j = 0; j < nc; j++) {
        cu_csv_col *c = &csv->col[j];
        c->column = cells[j].col;
        if (!parse_header_cell(c, cells[j].b, cells[j].e))
            return fail(csv, err, CU_EINPUT, lineno, cells[j].col, "header cell too long");
        if (!c->name[0])
            return fail(csv, err, CU_EINPUT, lineno, cells[j].col, "empty column name");
        char *endp;
        (void)strtod(c->name, &endp);
        if (j == 0 && *endp == '\0')
            return fail(csv, err, CU_EINPUT, lineno, cells[j].col,
                        "expected a header row with column names, found the number '%s'", c->name);
        for (int i = 0; i < j; i++)
            if (!strcmp(csv->col[i].name, c->name))
                return fail(csv, err, CU_EINPUT, lineno, cells[j].col,
                            "column name '%s' appears twice (also column %d)", c->name, i + 1);
    }
    *tfac = time_factor(csv->col[0].unit);
    if (*tfac == 0)
        return fail(csv, err, CU_EINPUT, lineno, csv->col[0].column,
                    "time unit '%s' not understood (s, ms or us)", csv->col[0].unit);
    return CU_OK;
}

static cu_status grow(cu_csv *csv, size_t *cap)
{
    size_t ncap = *cap ? 2 * *cap : 1024;
    int *nl = realloc(csv->line, ncap * sizeof *nl);
    if (!nl)
        return CU_ENOMEM;
    csv->line = nl;
    for (size_t j = 0; j < csv->n_cols; j++) {
        double *nv = realloc(csv->col[j].v, ncap * sizeof *nv);
        if (!nv)
            return CU_ENOMEM;
        csv->col[j].v = nv;
    }
    *cap = ncap;
    return CU_OK;
}

/* Parse one data row into row csv->n_rows. */
static cu_status read_row(cu_csv *csv, const char *line, int lineno, cell *cells, char sep,
                          double tfac, cu_error *err)
{
    /* split no further than the header's width: cell n_cols is where the row goes on */
    int extra = 1;
    int nc = split(line, sep, cells, (int)csv->n_cols, &extra);
    if (nc < 0)
        return fail(csv, err, CU_EINPUT, lineno, extra, "row has more cells than the header's %zu", csv->n_cols);
    if (nc < (int)csv->n_cols)
        return fail(csv, err, CU_EINPUT, lineno, (int)strlen(line) + 1,
                    "row has %d cells, the header has %zu", nc, csv->n_cols);
    const size_t r = csv->n_rows;
    for (size_t j = 0; j < csv->n_cols; j++) {
        const cell *c = &cells[j];
        const char *cname = csv->col[j].name;
        size_t len = (size_t)(c->e - c->b);
        if (len == 0)
            return fail(csv, err, CU_EINPUT, lineno, c->col, "empty cell in column '%s'", cname);
        char num[128];
        if (len >= sizeof num)
            return fail(csv, err, CU_EINPUT, lineno, c->col, "not a number: '%.40s...' (column '%s')",
                        c->b, cname);
        memcpy(num, c->b, len);
        num[len] = '\0';
        char *endp;
        double v = strtod(num, &endp);
        if (*endp == '\0' && endp != num && !isfinite(v))
            return fail(csv, err, CU_EINPUT, lineno, c->col, "'%s' is not a finite number (column '%s')",
                        num, cname);
        /* the YAML reader's number syntax (units.h): strtod alone would take 0x1E */
        if (cu_units_number_length(num) != len)
            return fail(csv, err, CU_EINPUT, lineno, c->col,
                        "not a number: '%s' (column '%s'): expected a decimal number such as 9.81 or -2.5e-3", num,
                        cname);
        if (!isfinite(v))
            return fail(csv, err, CU_EINPUT, lineno, c->col, "'%s' is not a finite number (column '%s')",
                        num, cname);
        if (j == 0) {
            v *= tfac;
            if (r > 0 && !(v > csv->col[0].v[r - 1])) {
                double prev = csv->col[0].v[r - 1];
                int pl = csv->line[r - 1];
                if (v == prev)
                    return fail(csv, err, CU_EINPUT, lineno, c->col,
                                "repeated time %.9g s (also on line %d): time must increase", v, pl);
                return fail(csv, err, CU_EINPUT, lineno, c->col,
                            "time %.9g s goes backwards (%.9g s on line %d): time must increase", v,
                            prev, pl);
            }
        }
        csv->col[j].v[r] = v;
    }
    csv->line[r] = lineno;
    csv->n_rows++;
    return CU_OK;
}

cu_status cu_csv_read(const char *path, cu_csv *csv, cu_error *err)
{
    memset(csv, 0, sizeof *csv);
    snprintf(csv->path, sizeof csv->path, "%s", path);
    /* a bad path is bad input (exit 2), named with the reason */
    FILE *fp = fopen(path, "r");
    if (!fp)
        return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL, "cannot read the CSV file: %s", strerror(errno));
    struct stat sb;
    if (fstat(fileno(fp), &sb) == 0 && S_ISDIR(sb.st_mode)) {
        fclose(fp);
        return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL, "cannot read the CSV file: it is a directory");
    }
    cell *cells = malloc(CSV_MAX_COLS * sizeof *cells);
    if (!cells) {
        fclose(fp);
        return cu_error_set(err, CU_ENOMEM, path, 0, 0, NULL, "out of memory");
    }
    char *buf = NULL;
    size_t bufsize = 0, cap = 0;
    int lineno = 0;
    char sep = ',';
    double tfac = 1.0;
    cu_status st = CU_OK;

    errno = 0;
    while (st == CU_OK && getline(&buf, &bufsize, fp) != -1) {
        lineno++;
        char *line = buf;
        if (lineno == 1 && (unsigned char)line[0] == 0xEF && (unsigned char)line[1] == 0xBB &&
            (unsigned char)line[2] == 0xBF)
            line += 3; /* UTF-8 byte order mark */
        chop_eol(line);
        if (blank_line(line) || comment_line(line))
            continue;
        if (!csv->col) {
            st = read_header(csv, line, lineno, cells, &sep, &tfac, err);
            continue;
        }
        if (csv->n_rows == cap && grow(csv, &cap) != CU_OK) {
            st = fail(csv, err, CU_ENOMEM, lineno, 1, "out of memory");
            break;
        }
        st = read_row(csv, line, lineno, cells, sep, tfac, err);
    }
    if (st == CU_OK && ferror(fp))
        st = fail(csv, err, CU_EINPUT, lineno, 0, "cannot read the CSV file after line %d: %s", lineno,
                  strerror(errno ? errno : EIO));
    else if (st == CU_OK && !csv->col)
        st = fail(csv, err, CU_EINPUT, lineno > 0 ? lineno : 1, 1,
                  "%s: expected a header row and data rows",
                  lineno > 0 ? "no header row (only comments or blank lines)" : "empty file");
    else if (st == CU_OK && csv->n_rows < 2)
        st = fail(csv, err, CU_EINPUT, lineno, 1, "%zu data row%s: a time history needs at least two",
                  csv->n_rows, csv->n_rows == 1 ? "" : "s");
    free(buf);
    free(cells);
    fclose(fp);
    return st;
}

int cu_csv_find(const cu_csv *csv, const char *name)
{
    for (size_t j = 0; j < csv->n_cols; j++)
        if (!strcmp(csv->col[j].name, name))
            return (int)j;
    for (size_t j = 0; j < csv->n_cols; j++)
        if (!strcmp(csv->col[j].text, name))
            return (int)j;
    return -1;
}

cu_status cu_csv_column(const cu_csv *csv, const char *name, size_t *index, cu_error *err)
{
    int j = cu_csv_find(csv, name);
    if (j >= 0) {
        *index = (size_t)j;
        return CU_OK;
    }
    char list[CU_ERR_TEXT / 2];
    size_t n = 0;
    list[0] = '\0';
    for (size_t k = 0; k < csv->n_cols && n < sizeof list; k++)
        n += (size_t)snprintf(list + n, sizeof list - n, "%s'%s'", k ? ", " : "", csv->col[k].name);
    return cu_error_set(err, CU_EINPUT, csv->path, csv->header_line, 1, NULL,
                        "no column '%s' (columns: %s)", name, list);
}
