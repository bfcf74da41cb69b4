/* test_chart.c -- colours, tables and chart geometry, checked on rendered pixels. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cairo.h>

#include "chart.h"
#include "tst.h"

#define W 400
#define H 300
#define SCALE 2 /* 144 dpi: line cores are whole pixels */

typedef struct {
    cairo_surface_t *s;
    unsigned char *data;
    int w, h, stride;
} image;

static image render(const cu_chart *c)
{
    image im;
    im.w = W * SCALE;
    im.h = H * SCALE;
    im.s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, im.w, im.h);
    cairo_t *cr = cairo_create(im.s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_scale(cr, SCALE, SCALE);
    cu_chart_draw(c, cr, 0, 0, W, H);
    CHECK(cairo_status(cr) == CAIRO_STATUS_SUCCESS);
    cairo_destroy(cr);
    cairo_surface_flush(im.s);
    im.data = cairo_image_surface_get_data(im.s);
    im.stride = cairo_image_surface_get_stride(im.s);
    return im;
}

static void pixel(const image *im, int x, int y, int *r, int *g, int *b)
{
    unsigned int px;
    memcpy(&px, im->data + (size_t)y * im->stride + 4 * (size_t)x, 4);
    *r = (px >> 16) & 255;
    *g = (px >> 8) & 255;
    *b = px & 255;
}

static int near_colour(const image *im, int x, int y, cu_rgb c, int tol)
{
    int r, g, b;
    pixel(im, x, y, &r, &g, &b);
    return abs(r - (int)(c.r * 255 + 0.5)) <= tol && abs(g - (int)(c.g * 255 + 0.5)) <= tol &&
           abs(b - (int)(c.b * 255 + 0.5)) <= tol;
}

/* Mean row (axis 1) or column (axis 0) of the pixels of colour c; count in *n. */
static double mean_position(const image *im, cu_rgb c, int tol, int axis, long *n, int x0, int x1)
{
    double sum = 0;
    long k = 0;
    for (int y = 0; y < im->h; y++)
        for (int x = x0; x < x1; x++)
            if (near_colour(im, x, y, c, tol)) {
                sum += axis ? y : x;
                k++;
            }
    if (n)
        *n = k;
    return k ? sum / k : -1;
}

static cu_chart *flat_line_chart(double level, int log)
{
    cu_chart *c = cu_chart_new();
    cu_error e;
    double x[2] = {0.0, 10.0}, y[2] = {level, level};
    CHECK_INT(cu_chart_axis(c, CU_AXIS_X, "Time", "s", 0, &e), CU_OK);
    CHECK_INT(cu_chart_axis(c, CU_AXIS_Y, "Level", "g", log, &e), CU_OK);
    CHECK_INT(cu_chart_axis_range(c, CU_AXIS_X, 0.0, 10.0, &e), CU_OK);
    if (log)
        CHECK_INT(cu_chart_axis_range(c, CU_AXIS_Y, 1.0, 10000.0, &e), CU_OK);
    else
        CHECK_INT(cu_chart_axis_range(c, CU_AXIS_Y, 0.0, 10.0, &e), CU_OK);
    CHECK_INT(cu_chart_line(c, NULL, x, y, 2, NULL, &e), CU_OK);
    return c;
}

TEST(chart_viridis_table)
{
    cu_rgb a = cu_viridis(0.0), b = cu_viridis(1.0), m = cu_viridis(0.5);
    CHECK_NEAR(a.r, 0.267004, 1e-6);
    CHECK_NEAR(a.g, 0.004874, 1e-6);
    CHECK_NEAR(a.b, 0.329415, 1e-6);
    CHECK_NEAR(b.r, 0.993248, 1e-6);
    CHECK_NEAR(b.g, 0.906157, 1e-6);
    CHECK_NEAR(b.b, 0.143936, 1e-6);
    /* entry 127.5 of the 256-entry table lies between (0.128729, 0.563265, 0.551229) and
     * (0.127568, 0.566949, 0.550556) */
    CHECK_NEAR(m.r, 0.12815, 2.0 / 255);
    CHECK_NEAR(m.g, 0.56511, 2.0 / 255);
    CHECK_NEAR(m.b, 0.55089, 2.0 / 255);
    /* clamped outside [0, 1], NaN taken as 0 */
    CHECK_NEAR(cu_viridis(-3).r, a.r, 0);
    CHECK_NEAR(cu_viridis(7).g, b.g, 0);
    CHECK_NEAR(cu_viridis(NAN).b, a.b, 0);
    /* lightness rises monotonically: the map reads in greyscale */
    double prev = -1;
    for (int i = 0; i <= 100; i++) {
        double l = cu_luminance(cu_viridis(i / 100.0));
        CHECK(l > prev);
        prev = l;
    }
}

TEST(chart_palette_and_tints)
{
    for (int i = 0; i < CU_PALETTE_N; i++) {
        cu_rgb c = cu_palette(i);
        CHECK(cu_luminance(c) < 0.75); /* visible on white paper: no yellow */
        for (int k = 0; k < i; k++) {
            cu_rgb d = cu_palette(k);
            CHECK(fabs(c.r - d.r) + fabs(c.g - d.g) + fabs(c.b - d.b) > 0.2);
        }
    }
    CHECK_NEAR(cu_palette(CU_PALETTE_N).b, cu_palette(0).b, 0);
    CHECK_NEAR(cu_palette(-1).r, cu_palette(CU_PALETTE_N - 1).r, 0);
    CHECK_NEAR(cu_palette(0).b, 0xB2 / 255.0, 1e-12); /* Okabe-Ito blue #0072B2 */
    cu_rgb pass = cu_verdict_tint("PASS"), fail = cu_verdict_tint("FAIL"), inc = cu_verdict_tint("INCONCLUSIVE");
    CHECK(cu_luminance(pass) > 0.55 && cu_luminance(fail) > 0.55 && cu_luminance(inc) > 0.55);
    CHECK(pass.g > pass.r && fail.r > fail.b && inc.r > inc.b);
    cu_rgb w = cu_tint(cu_palette(1), 0.0);
    CHECK_NEAR(w.r + w.g + w.b, 3.0, 1e-12);
}

TEST(chart_line_vertical_placement)
{
    cu_chart *hi = flat_line_chart(8.0, 0), *lo = flat_line_chart(2.0, 0);
    image a = render(hi), b = render(lo);
    long na, nb;
    double ya = mean_position(&a, cu_palette(0), 30, 1, &na, 0, a.w);
    double yb = mean_position(&b, cu_palette(0), 30, 1, &nb, 0, b.w);
    CHECK(na > 200 && nb > 200); /* a line across the plot */
    CHECK(ya > 0 && yb > 0 && ya < yb); /* larger values higher up */
    CHECK((yb - ya) / SCALE > 0.45 * H); /* 60 % of a plot that fills most of the height */
    cairo_surface_destroy(a.s);
    cairo_surface_destroy(b.s);
    cu_chart_free(hi);
    cu_chart_free(lo);
}

TEST(chart_log_axis_spacing)
{
    /* 10, 100, 1000 on a log axis 1..10^4: equally spaced rows */
    double rows[3];
    for (int k = 0; k < 3; k++) {
        cu_chart *c = flat_line_chart(pow(10.0, k + 1), 1);
        image im = render(c);
        long n;
        rows[k] = mean_position(&im, cu_palette(0), 30, 1, &n, 0, im.w);
        CHECK(n > 200);
        cairo_surface_destroy(im.s);
        cu_chart_free(c);
    }
    CHECK(rows[0] > rows[1] && rows[1] > rows[2]);
    CHECK_NEAR(rows[0] - rows[1], rows[1] - rows[2], 1.5);
}

TEST(chart_gap_and_span_positions)
{
    cu_chart *c = cu_chart_new();
    cu_error e;
    double x[5] = {0, 2.5, 5, 7.5, 10}, y[5] = {5, 5, NAN, 5, 5};
    CHECK_INT(cu_chart_axis_range(c, CU_AXIS_X, 0, 10, &e), CU_OK);
    CHECK_INT(cu_chart_axis_range(c, CU_AXIS_Y, 0, 10, &e), CU_OK);
    CHECK_INT(cu_chart_line(c, NULL, x, y, 5, NULL, &e), CU_OK);
    CHECK_INT(cu_chart_xspan(c, 4.0, 6.0, NULL, &e), CU_OK);
    CHECK_INT(cu_chart_vline(c, 5.0, NULL, CU_REF_LIMIT, &e), CU_OK);
    image im = render(c);
    long nline;
    double cx_line = mean_position(&im, cu_palette(0), 30, 0, &nline, 0, im.w);
    CHECK(nline > 100);
    /* the line pieces [0, 2.5] and [7.5, 10] are symmetric about x = 5, where the limit is */
    long ngap;
    int gx0 = -1, gx1 = -1;
    for (int xx = 0; xx < im.w; xx++)
        for (int yy = 0; yy < im.h; yy++)
            if (near_colour(&im, xx, yy, cu_palette(0), 30)) {
                if (gx0 < 0)
                    gx0 = xx;
                gx1 = xx;
            }
    double mid = 0.5 * (gx0 + gx1);
    CHECK_NEAR(cx_line, mid, 2.0);
    /* no line in the gap around x = 5: look in the middle fifth of the line's extent */
    mean_position(&im, cu_palette(0), 30, 0, &ngap, (int)(mid - 0.1 * (gx1 - gx0)), (int)(mid + 0.1 * (gx1 - gx0)));
    CHECK_INT(ngap, 0);
    /* the shaded strip and the limit line sit on x = 5 */
    long nshade;
    double cx_shade = mean_position(&im, (cu_rgb){0.88, 0.90, 0.93}, 3, 0, &nshade, 0, im.w);
    CHECK(nshade > 1000);
    CHECK_NEAR(cx_shade, mid, 2.0);
    /* the black limit line, looked for in a band around the middle */
    long nlimit;
    double cx_limit = mean_position(&im, (cu_rgb){0, 0, 0}, 20, 0, &nlimit, (int)(mid - 20), (int)(mid + 20));
    CHECK(nlimit > 50);
    CHECK_NEAR(cx_limit, mid, 2.0);
    cairo_surface_destroy(im.s);
    cu_chart_free(c);
}

TEST(chart_heatmap_colours_in_place)
{
    cu_chart *c = cu_chart_new();
    cu_error e;
    double x[2] = {1, 2}, y[1] = {0.5}, z[2] = {10, 20};
    CHECK_INT(cu_chart_heatmap(c, x, 2, y, 1, z, "clip", "g", &e), CU_OK);
    image im = render(c);
    long nlo, nhi;
    double xlo = mean_position(&im, cu_viridis(0), 4, 0, &nlo, 0, im.w);
    double xhi = mean_position(&im, cu_viridis(1), 4, 0, &nhi, 0, im.w);
    CHECK(nlo > 10000 && nhi > 10000); /* two big cells */
    CHECK(xlo < xhi);
    /* cells of equal size (the colour bar holds a little of both ends too) */
    CHECK(fabs((double)nlo - (double)nhi) < 0.1 * (double)nlo);
    cairo_surface_destroy(im.s);

    /* rejected grids */
    double bad[2] = {2, 1};
    CHECK_INT(cu_chart_heatmap(c, bad, 2, y, 1, z, NULL, NULL, &e), CU_EINPUT);
    CHECK_INT(cu_chart_heatmap(c, x, 0, y, 1, z, NULL, NULL, &e), CU_EINPUT);
    CHECK_INT(cu_chart_heatmap_range(c, 5, 5, &e), CU_EINPUT);
    cu_chart_free(c);
}

TEST(chart_step_surface_labels_every_area)
{
    /* three areas of one value each; the labels must be drawn in the contrasting text colour
     * on each area, and boundaries drawn black */
    enum { NX = 12, NY = 6 };
    double x[NX], y[NY], z[NX * NY];
    for (int i = 0; i < NX; i++)
        x[i] = i;
    for (int j = 0; j < NY; j++)
        y[j] = j;
    for (int j = 0; j < NY; j++)
        for (int i = 0; i < NX; i++)
            z[j * NX + i] = i < 4 ? 1 : i < 8 ? 2 : 3;
    cu_chart *c = cu_chart_new();
    cu_error e;
    CHECK_INT(cu_chart_heatmap(c, x, NX, y, NY, z, "setting", NULL, &e), CU_OK);
    cu_chart_heatmap_style(c, 1, 0, -1);
    image im = render(c);
    cu_rgb lo = cu_viridis(0), mid = cu_viridis(0.5), hi = cu_viridis(1);
    /* along a row clear of the labels: lowest area, boundary, middle area, boundary, highest */
    int yy = (int)(0.3 * im.h), runs = 0, in_dark = 0, seen_lo = 0, seen_mid = 0, seen_hi = 0;
    for (int xx = 0; xx < im.w; xx++) {
        int r, g, b;
        pixel(&im, xx, yy, &r, &g, &b);
        if (near_colour(&im, xx, yy, lo, 3))
            seen_lo = 1;
        if (near_colour(&im, xx, yy, mid, 3))
            seen_mid = seen_lo;
        if (near_colour(&im, xx, yy, hi, 3) && seen_mid)
            seen_hi = 1;
        int dark = r < 60 && g < 60 && b < 60;
        if (dark && !in_dark && seen_lo && !seen_hi)
            runs++;
        in_dark = dark;
    }
    CHECK(seen_lo && seen_mid && seen_hi);
    CHECK_INT(runs, 2);
    /* value labels: the lowest level is dark and gets white text, the highest is light and gets
     * dark text; looked for inside each area, away from its boundaries */
    int lo0 = -1, lo1 = -1, hi0 = -1, hi1 = -1;
    for (int xx = 0; xx < im.w; xx++) {
        if (near_colour(&im, xx, yy, lo, 3)) {
            if (lo0 < 0)
                lo0 = xx;
            lo1 = xx;
        }
        if (near_colour(&im, xx, yy, hi, 3)) {
            if (hi0 < 0)
                hi0 = xx;
            hi1 = xx;
        }
    }
    long white_in_lo = 0, dark_in_hi = 0;
    for (int y = 0; y < im.h; y++) {
        for (int x = lo0 + 6; x < lo1 - 6; x++) {
            int r, g, b;
            pixel(&im, x, y, &r, &g, &b);
            white_in_lo += r > 240 && g > 240 && b > 240;
        }
        for (int x = hi0 + 6; x < hi1 - 6; x++) {
            int r, g, b;
            pixel(&im, x, y, &r, &g, &b);
            dark_in_hi += r < 40 && g < 40 && b < 40;
        }
    }
    CHECK(lo0 >= 0 && hi0 > lo1);
    CHECK(white_in_lo > 10);
    CHECK(dark_in_hi > 10);
    cairo_surface_destroy(im.s);
    cu_chart_free(c);
}

TEST(chart_odd_data_draws_cleanly)
{
    cu_error e;
    cu_chart *c = cu_chart_new();
    image im = render(c); /* nothing at all: axes 0..1 */
    cairo_surface_destroy(im.s);
    double x[3] = {0, 1, 2}, nan3[3] = {NAN, NAN, NAN}, huge[3] = {1e300, -1e300, 3};
    CHECK_INT(cu_chart_line(c, "all missing", x, nan3, 3, NULL, &e), CU_OK);
    CHECK_INT(cu_chart_line(c, "one point", x, (double[]){2.0}, 1, NULL, &e), CU_OK);
    im = render(c);
    cairo_surface_destroy(im.s);
    CHECK_INT(cu_chart_axis_range(c, CU_AXIS_Y, 0, 10, &e), CU_OK);
    CHECK_INT(cu_chart_line(c, "far off scale", x, huge, 3, NULL, &e), CU_OK);
    im = render(c);
    cairo_surface_destroy(im.s);
    /* a log axis with non-positive data: those points are gaps */
    CHECK_INT(cu_chart_axis(c, CU_AXIS_Y, "y", NULL, 1, &e), CU_OK);
    CHECK_INT(cu_chart_axis_range(c, CU_AXIS_Y, 0.1, 1000, &e), CU_OK);
    im = render(c);
    cairo_surface_destroy(im.s);
    CHECK_INT(cu_chart_line(c, "x not finite", (double[]){0, INFINITY}, x, 2, NULL, &e), CU_EINPUT);
    CHECK_INT(cu_chart_line(c, "empty", x, x, 0, NULL, &e), CU_EINPUT);
    CHECK_INT(cu_chart_line(c, "invisible", x, x, 3, &(cu_series_style){.no_line = 1}, &e), CU_EINPUT);
    CHECK_INT(cu_chart_axis_range(c, CU_AXIS_X, 3, 3, &e), CU_EINPUT);
    CHECK_INT(cu_chart_hline(c, NAN, "x", CU_REF_LIMIT, &e), CU_EINPUT);

    /* drawing leaves the caller's cairo state alone */
    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 50, 50);
    cairo_t *cr = cairo_create(s);
    cairo_set_source_rgb(cr, 1, 0, 0);
    cairo_pattern_t *before = cairo_get_source(cr);
    cairo_set_line_width(cr, 7.0);
    cu_chart_draw(c, cr, 0, 0, 50, 50); /* tiny: squeezed, still no error */
    CHECK(cairo_status(cr) == CAIRO_STATUS_SUCCESS);
    CHECK(cairo_get_source(cr) == before);
    CHECK_NEAR(cairo_get_line_width(cr), 7.0, 0);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    cu_chart_free(c);
}

TEST(chart_auto_range_keeps_limit_visible)
{
    /* data up to 66 and a limit at 80: loose ticks alone would end the axis on the limit */
    cu_chart *c = cu_chart_new();
    cu_error e;
    double x[3] = {0, 1, 2}, y[3] = {0, 66, 10};
    CHECK_INT(cu_chart_line(c, NULL, x, y, 3, NULL, &e), CU_OK);
    CHECK_INT(cu_chart_hline(c, 80, "limit", CU_REF_LIMIT, &e), CU_OK);
    image im = render(c);
    /* the limit line is black, dash-dotted, horizontal: find its row, below the frame top */
    int best_row = -1;
    long best = 0;
    for (int yy = 0; yy < im.h; yy++) {
        long k = 0;
        for (int xx = 0; xx < im.w; xx++)
            k += near_colour(&im, xx, yy, (cu_rgb){0, 0, 0}, 20);
        if (k > best) {
            best = k;
            best_row = yy;
        }
    }
    /* the frame is dark grey (0.3), not black: the longest black row is the limit line, and it
     * lies clearly below the top edge of the frame (the first row that is mostly grey or darker) */
    CHECK(best > im.w / 3);
    long frame_top = -1;
    for (int yy = 0; yy < im.h && frame_top < 0; yy++) {
        long k = 0;
        for (int xx = 0; xx < im.w; xx++) {
            int r, g, b;
            pixel(&im, xx, yy, &r, &g, &b);
            k += r < 200 && abs(r - g) < 8 && abs(g - b) < 8;
        }
        if (k > im.w / 2)
            frame_top = yy;
    }
    CHECK(frame_top >= 0 && best_row > frame_top + 10);
    cairo_surface_destroy(im.s);
    cu_chart_free(c);
}

TEST(chart_table_rules)
{
    cu_error e;
    cu_table *t = cu_table_new(3);
    CHECK(t != NULL);
    CHECK(cu_table_new(0) == NULL);
    CHECK_INT(cu_table_column(t, 0, "Scene", 2, CU_ALIGN_LEFT, 0, &e), CU_OK);
    CHECK_INT(cu_table_column(t, 3, "x", 1, CU_ALIGN_LEFT, 0, &e), CU_EINPUT);
    CHECK_INT(cu_table_column(t, 1, "x", 0, CU_ALIGN_LEFT, 0, &e), CU_EINPUT);
    int r = cu_table_add_row(t);
    CHECK_INT(r, 0);
    /* colour needs text: never colour alone */
    CHECK_INT(cu_table_fill(t, 0, 2, (cu_rgb){1, 0, 0}, &e), CU_EINPUT);
    CHECK(strstr(e.message, "only signal") != NULL);
    CHECK_INT(cu_table_verdict(t, 0, 2, "FAIL", &e), CU_OK);
    CHECK_INT(cu_table_set(t, 1, 0, "no such row", &e), CU_EINPUT);
    CHECK_INT(cu_table_set(t, 0, 0, "a long scene name that has to wrap over several lines in a narrow table",
                           &e),
              CU_OK);
    CHECK_INT(cu_table_add_row(t), 1);
    CHECK_INT(cu_table_setf(t, 1, 1, &e, "%.2f", 3.14159), CU_OK);
    CHECK_INT(cu_table_rows(t), 2);

    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 10, 10);
    cairo_t *cr = cairo_create(s);
    double hh = cu_table_header_height(t, cr, 200), h0 = cu_table_row_height(t, cr, 200, 0),
           h1 = cu_table_row_height(t, cr, 200, 1);
    CHECK(hh > 5 && h1 > 5);
    CHECK(h0 > 2 * h1); /* the long text wraps */
    CHECK_NEAR(cu_table_height(t, cr, 200), hh + h0 + h1, 1e-9);
    CHECK(cu_table_row_height(t, cr, 600, 0) < h0); /* wider table, fewer lines */
    CHECK_NEAR(cu_table_draw_rows(t, cr, 0, 0, 200, 0, 2, 1), hh + h0 + h1, 1e-9);
    CHECK_NEAR(cu_table_draw_rows(t, cr, 0, 0, 200, 1, 2, 0), h1, 1e-9);
    CHECK(cairo_status(cr) == CAIRO_STATUS_SUCCESS);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    cu_table_free(t);
}

/* Does the segment (x0, y0)-(x1, y1) pass through box b?  Sampled densely: an independent
 * check of the chart's own clipping. */
static int segment_in_box(double x0, double y0, double x1, double y1, cu_chart_box b)
{
    for (int k = 0; k <= 200; k++) {
        double t = k / 200.0, x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
        if (x > b.x && x < b.x + b.w && y > b.y && y < b.y + b.h)
            return 1;
    }
    return 0;
}

static int boxes_overlap(cu_chart_box a, cu_chart_box b)
{
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

TEST(chart_fail_marks_the_exceedance_and_keeps_labels_clear)
{
    /* issue 15: a 58.4 g pulse against a 58 g limit, with the 3 ms clip level, its window, the
     * HIC window, a head limit and the peak all labelled in a small chart */
    enum { N = 241 };
    double t[N], a[N];
    for (int i = 0; i < N; i++) {
        t[i] = 0.5 * i; /* ms */
        double u = (t[i] - 20.0) / 60.0;
        a[i] = u > 0 && u < 1 ? 58.4 * sin(3.14159265358979 * u) : 0.0;
    }
    cu_chart *c = cu_chart_new();
    cu_error e;
    CHECK_INT(cu_chart_axis(c, CU_AXIS_X, "Time t", "ms", 0, &e), CU_OK);
    CHECK_INT(cu_chart_axis(c, CU_AXIS_Y, "Acceleration a", "g", 0, &e), CU_OK);
    CHECK_INT(cu_chart_axis_range(c, CU_AXIS_X, 0, 120, &e), CU_OK);
    CHECK_INT(cu_chart_line(c, "simulated", t, a, N, NULL, &e), CU_OK);
    /* a second curve across the plot, through where the limit labels would go by default */
    double rx[2] = {0, 120}, ry[2] = {0, 100};
    CHECK_INT(cu_chart_line(c, "other", rx, ry, 2, NULL, &e), CU_OK);
    CHECK_INT(cu_chart_hline(c, 80.0, "limit 80 g (head)", CU_REF_LIMIT, &e), CU_OK);
    CHECK_INT(cu_chart_hline(c, 58.0, "limit 58 g (chest, pelvis)", CU_REF_LIMIT, &e), CU_OK);
    CHECK_INT(cu_chart_hline(c, 58.2, "3 ms clip 58.2 g", CU_REF_GUIDE, &e), CU_OK);
    CHECK_INT(cu_chart_xspan(c, 48.5, 51.5, "3 ms window", &e), CU_OK);
    CHECK_INT(cu_chart_vline(c, 35.0, NULL, CU_REF_GUIDE, &e), CU_OK);
    CHECK_INT(cu_chart_vline(c, 65.0, "HIC15 window", CU_REF_GUIDE, &e), CU_OK);
    CHECK_INT(cu_chart_annotate(c, 50.0, 58.4, "peak 58.4 g", 22, 6, &e), CU_OK);
    CHECK_INT(cu_chart_exceedance(c, t, a, N, 58.0, "FAIL: clip 58.2 g above the 58 g limit by 0.2 g", &e), CU_OK);

    cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 10, 10);
    cairo_t *cr = cairo_create(s);
    cu_chart_geometry g;
    cu_chart_measure(c, cr, 0, 0, 480, 200, &g); /* the size of a dossier chart */
    /* the exceedance: one window, where 58.4 sin(pi u) > 58, u = (t - 20) / 60 */
    double half = 60.0 / 3.14159265358979 * asin(58.0 / 58.4);
    CHECK_INT(g.n_windows, 1);
    CHECK_NEAR(g.window[0][0], 20.0 + half, 0.05);
    CHECK_NEAR(g.window[0][1], 80.0 - half, 0.05);
    /* every label placed: three lines, the window, the HIC window, the peak, the exceedance */
    CHECK_INT(g.n_labels, 7);
    /* device coordinates of the data, from the plot and its axis ranges */
    double sx = g.plot.w / (g.x_hi - g.x_lo), sy = g.plot.h / (g.y_hi - g.y_lo);
    for (int k = 0; k < g.n_labels; k++) {
        cu_chart_box b = g.label[k];
        /* inside the plot */
        CHECK(b.x >= g.plot.x - 0.01 && b.x + b.w <= g.plot.x + g.plot.w + 0.01);
        CHECK(b.y >= g.plot.y - 0.01 && b.y + b.h <= g.plot.y + g.plot.h + 0.01);
        /* clear of the curve */
        int hit = segment_in_box(g.plot.x + (rx[0] - g.x_lo) * sx, g.plot.y + g.plot.h - (ry[0] - g.y_lo) * sy,
                                 g.plot.x + (rx[1] - g.x_lo) * sx, g.plot.y + g.plot.h - (ry[1] - g.y_lo) * sy, b);
        for (int i = 0; i + 1 < N; i++)
            hit |= segment_in_box(g.plot.x + (t[i] - g.x_lo) * sx, g.plot.y + g.plot.h - (a[i] - g.y_lo) * sy,
                                  g.plot.x + (t[i + 1] - g.x_lo) * sx,
                                  g.plot.y + g.plot.h - (a[i + 1] - g.y_lo) * sy, b);
        if (hit)
            tst_fail(__FILE__, __LINE__, "label %d (%.1f, %.1f, %.1f x %.1f) lies on the curve", k, b.x, b.y, b.w, b.h);
        /* clear of the horizontal lines */
        const double lines[3] = {80.0, 58.0, 58.2};
        for (int q = 0; q < 3; q++) {
            double d = g.plot.y + g.plot.h - (lines[q] - g.y_lo) * sy;
            if (d > b.y && d < b.y + b.h)
                tst_fail(__FILE__, __LINE__, "label %d is crossed by the line at %g", k, lines[q]);
        }
        /* and of each other */
        for (int j = 0; j < k; j++)
            if (boxes_overlap(b, g.label[j]))
                tst_fail(__FILE__, __LINE__, "labels %d and %d overlap", j, k);
    }
    /* the marking is drawn: violation red between the curve and the limit at the peak */
    image im = render(c);
    int found = 0;
    for (int y = 0; y < im.h && !found; y++)
        for (int x = 0; x < im.w && !found; x++) {
            int r, gg, b;
            pixel(&im, x, y, &r, &gg, &b);
            found = r > 200 && gg < 160 && b < 160;
        }
    CHECK(found);
    cairo_surface_destroy(im.s);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    cu_chart_free(c);
}
