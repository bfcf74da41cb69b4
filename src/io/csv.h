/* csv.h -- read a time history from a CSV file.
 *
 * Format: any number of comment lines starting with '#' (and blank lines), then one header row
 * with the column names, then numeric rows.  Cells are separated by ',' (or by ';' or a tab
 * when the header contains no comma); blanks around cells and double quotes around header cells
 * are ignored; CRLF line ends are fine.  A header cell may carry a unit: "t [s]", "a (g)",
 * "force/N" (name before the first '/', unit after it).  The first column is the time, in s
 * unless its header gives ms or us; it must increase strictly from row to row.  At least two
 * data rows.  Every error names the file, the line and the column (1-based character position)
 * where it was found.
 */
#ifndef CU_CSV_H
#define CU_CSV_H

#include <stddef.h>

#include "error.h"

typedef struct {
    char text[256]; /* header cell as written (blanks and quotes removed) */
    char name[128]; /* header text without the unit */
    char unit[64];  /* unit as written in the header, "" when none */
    int column;     /* 1-based character position of the header cell */
    double *v;      /* n_rows values; column 0 holds the time converted to s */
} cu_csv_col;

typedef struct {
    char path[CU_ERR_PATH];
    int header_line;
    size_t n_cols, n_rows;
    cu_csv_col *col;
    int *line; /* input line of each data row */
} cu_csv;

/* Read path into csv (zeroed first).  CU_EINPUT with err at file:line:column on bad data,
 * CU_EIO when the file cannot be read; csv holds nothing to free after a failure. */
cu_status cu_csv_read(const char *path, cu_csv *csv, cu_error *err);

void cu_csv_free(cu_csv *csv);

/* Index of the column named `name` (its bare name or its full header text with the unit), or
 * -1. */
int cu_csv_find(const cu_csv *csv, const char *name);

/* As cu_csv_find, but a missing column is an error naming the columns that exist. */
cu_status cu_csv_column(const cu_csv *csv, const char *name, size_t *index, cu_error *err);

#endif
