/* test_csv.c -- the time-history CSV reader: units in headers, comments, and every error with
 * its line and column. */
#include <stdio.h>
#include <string.h>

#include "csv.h"
#include "tst.h"

/* Write text to a file in the test directory; returns its path (static buffer per call site). */
static const char *write_file(char *path, size_t size, const char *name, const char *text)
{
    snprintf(path, size, "%s/%s", tst_tmpdir(), name);
    FILE *f = fopen(path, "w");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
    return path;
}

/* Read text as a CSV and expect an input error at line:col whose message contains `what`. */
static void expect_error(const char *name, const char *text, int line, int col, const char *what)
{
    char path[512];
    write_file(path, sizeof path, name, text);
    cu_csv csv;
    cu_error err;
    cu_error_clear(&err);
    cu_status st = cu_csv_read(path, &csv, &err);
    CHECK_INT(st, CU_EINPUT);
    CHECK_INT(err.line, line);
    CHECK_INT(err.column, col);
    CHECK(strcmp(err.file, path) == 0);
    if (!strstr(err.message, what))
        tst_fail(__FILE__, __LINE__, "%s: message '%s' lacks '%s'", name, err.message, what);
    CHECK(csv.col == NULL && csv.n_rows == 0);
}

TEST(csv_reads_units_comments_and_columns)
{
    char path[512];
    write_file(path, sizeof path, "ok.csv",
               "# drop test 7\n"
               "# sensor: chest\n"
               "\n"
               "t [s], a [g], \"F [kN]\", force/N\r\n"
               "0.000, 0.0, 0.0, 0\r\n"
               "0.001, 12.5, 1.5, 1500\r\n"
               "  0.002 ,25 , 3.0 ,3e3\r\n"
               "\n");
    cu_csv csv;
    cu_error err;
    CHECK_INT(cu_csv_read(path, &csv, &err), CU_OK);
    CHECK_INT(csv.n_cols, 4);
    CHECK_INT(csv.n_rows, 3);
    CHECK_INT(csv.header_line, 4);
    CHECK(!strcmp(csv.col[0].name, "t") && !strcmp(csv.col[0].unit, "s"));
    CHECK(!strcmp(csv.col[1].name, "a") && !strcmp(csv.col[1].unit, "g"));
    CHECK(!strcmp(csv.col[2].name, "F") && !strcmp(csv.col[2].unit, "kN"));
    CHECK(!strcmp(csv.col[3].name, "force") && !strcmp(csv.col[3].unit, "N"));
    CHECK_NEAR(csv.col[0].v[2], 0.002, 0.0);
    CHECK_NEAR(csv.col[1].v[2], 25.0, 0.0);
    CHECK_NEAR(csv.col[3].v[2], 3000.0, 0.0);
    CHECK_INT(csv.line[0], 5);
    CHECK_INT(csv.line[2], 7);
    CHECK_INT(cu_csv_find(&csv, "a"), 1);
    CHECK_INT(cu_csv_find(&csv, "F [kN]"), 2);
    CHECK_INT(cu_csv_find(&csv, "force"), 3);
    CHECK_INT(cu_csv_find(&csv, "v"), -1);
    size_t j;
    CHECK_INT(cu_csv_column(&csv, "v", &j, &err), CU_EINPUT);
    CHECK(strstr(err.message, "no column 'v'") != NULL);
    CHECK(strstr(err.message, "'force'") != NULL);
    CHECK_INT(err.line, 4);
    cu_csv_free(&csv);
}

TEST(csv_time_in_ms_and_plain_header)
{
    char path[512];
    write_file(path, sizeof path, "ms.csv", "time/ms;acc\n0;1\n0.5;2\n1.5;3\n");
    cu_csv csv;
    cu_error err;
    CHECK_INT(cu_csv_read(path, &csv, &err), CU_OK);
    CHECK_INT(csv.n_cols, 2);
    CHECK_NEAR(csv.col[0].v[1], 0.0005, 1e-18);
    CHECK_NEAR(csv.col[0].v[2], 0.0015, 1e-18);
    CHECK(!strcmp(csv.col[1].unit, ""));
    cu_csv_free(&csv);
}

TEST(csv_errors_have_line_and_column)
{
    expect_error("empty.csv", "", 1, 1, "empty file");
    expect_error("comments.csv", "# only\n# comments\n", 2, 1, "no header row");
    expect_error("nonnum.csv", "t,a\n0,1\n0.001,x7\n", 3, 7, "not a number: 'x7'");
    expect_error("cells.csv", "t,a\n0,1\n0.001\n", 3, 6, "row has 1 cells, the header has 2");
    expect_error("extra.csv", "t,a\n0,1,9\n", 2, 5, "more cells");
    expect_error("repeat.csv", "t,a\n0,1\n0.001,2\n0.001,3\n", 4, 1, "repeated time");
    expect_error("back.csv", "t,a\n0,1\n0.002,2\n0.001,3\n", 4, 1, "goes backwards");
    expect_error("nan.csv", "t,a\n0,1\n0.001, nan\n", 3, 8, "not a finite number");
    expect_error("inf.csv", "t,a\n0,inf\n0.001,1\n", 2, 3, "not a finite number");
    expect_error("emptycell.csv", "t,a,b\n0,,1\n", 2, 3, "empty cell in column 'a'");
    expect_error("noheader.csv", "0,1\n0.001,2\n", 1, 1, "expected a header row");
    expect_error("tunit.csv", "t [min],a\n0,1\n1,2\n", 1, 1, "time unit 'min'");
    expect_error("onecol.csv", "t\n0\n1\n", 1, 1, "one column");
    expect_error("dup.csv", "t,a,a\n0,1,2\n1,2,3\n", 1, 5, "appears twice");
    expect_error("onerow.csv", "t,a\n0,1\n", 2, 1, "1 data row");
    cu_csv csv;
    cu_error err;
    char path[512];
    snprintf(path, sizeof path, "%s/does-not-exist.csv", tst_tmpdir());
    CHECK_INT(cu_csv_read(path, &csv, &err), CU_EINPUT);
    CHECK(strstr(err.message, "cannot read") != NULL);
}

/* ---- issue 16 -------------------------------------------------------------------------------- */

TEST(csv_limits_syntax_and_encoding)
{
    /* 256 header cells and a row of 257: refused at the cell beyond, never read past the cells */
    char text[8192];
    size_t n = 0;
    for (int i = 0; i < 256; i++)
        n += (size_t)snprintf(text + n, sizeof text - n, "%sc%d", i ? "," : "", i);
    n += (size_t)snprintf(text + n, sizeof text - n, "\n");
    for (int i = 0; i < 257; i++)
        n += (size_t)snprintf(text + n, sizeof text - n, "%s1", i ? "," : "");
    snprintf(text + n, sizeof text - n, "\n");
    expect_error("wide.csv", text, 2, 2 * 256 + 1, "more cells than the header's 256");
    /* 257 header cells: the limit is named */
    n = 0;
    int col257 = 0;
    for (int i = 0; i < 257; i++) {
        if (i == 256)
            col257 = (int)n + 2; /* after the comma, 1-based */
        n += (size_t)snprintf(text + n, sizeof text - n, "%sc%d", i ? "," : "", i);
    }
    snprintf(text + n, sizeof text - n, "\n0,1\n");
    expect_error("wider.csv", text, 1, col257, "the limit is 256");
    /* one number syntax with the YAML reader */
    expect_error("hex.csv", "t,a\n0,0x1E\n0.001,1\n", 2, 3, "not a number: '0x1E'");
    expect_error("hexfloat.csv", "t,a\n0,1\n0x1p-3,1\n", 3, 1, "not a number");
    /* the names go into JSON: UTF-8 or refused, at the offending character */
    expect_error("utf8.csv", "t,\xc3\xa4\xff\n0,1\n0.001,2\n", 1, 4, "not valid UTF-8");
    expect_error("overlong.csv", "t,\xc0\xaf\n0,1\n0.001,2\n", 1, 3, "not valid UTF-8");
    /* a valid UTF-8 header still reads */
    char path[512];
    write_file(path, sizeof path, "umlaut.csv", "t,Kraft \xc3\xa4 [N]\n0,1\n0.001,2\n");
    cu_csv csv;
    cu_error err;
    CHECK_INT(cu_csv_read(path, &csv, &err), CU_OK);
    cu_csv_free(&csv);
    /* a directory is bad input with the reason */
    CHECK_INT(cu_csv_read(tst_tmpdir(), &csv, &err), CU_EINPUT);
    CHECK(strstr(err.message, "directory") != NULL);
    CHECK(!strcmp(err.file, tst_tmpdir()));
}

TEST(csv_regression_inputs_are_refused_cleanly)
{
    static const char *const files[] = {"csv-256-columns-longer-row.csv", "csv-300-columns.csv", "csv-hex-number.csv",
                                        "csv-invalid-utf8-header.csv"};
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
        char path[512];
        snprintf(path, sizeof path, "tests/data/regress/%s", files[i]);
        cu_csv csv;
        cu_error err;
        cu_error_clear(&err);
        CHECK_INT(cu_csv_read(path, &csv, &err), CU_EINPUT);
        CHECK(err.line >= 1 && err.column >= 1);
        CHECK(csv.col == NULL);
    }
}
