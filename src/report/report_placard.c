/* report_placard.c -- the fire-service placard: one A4 page with the vent opening to set for a
 * jumper of a given body mass from a given height or floor, read off the settings table with
 * the lookup rule of the settings table (adapt_table.h, paper Eq. 4: of the enlarged adaptation
 * areas holding the estimate, the smallest opening).  Every cell prints its number and is coloured by it (viridis), so the
 * placard reads in greyscale and without colour vision. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adapt_table.h"
#include "fsutil.h"
#include "report_int.h"

#define MAX_ROWS 16
#define MAX_COLS 10

/* The settings table behind the run: the adaptation results name it ("table", relative to the
 * results file), a certification with adaptive vents names it in vents.table.  *sha gets the
 * checksum the results recorded for it (NULL when none). */
static int table_path(const cu_rp *r, char *path, size_t size, const char **sha)
{
    *sha = NULL;
    const cu_jval *ad = cu_rp_adaptation_data(r);
    const char *t = cu_jv_get_string(ad, "table");
    if (t && *t) {
        /* relative to the file the adaptation data came from */
        const char *from = r->src[0].path;
        for (int i = 0; i < r->nsrc; i++)
            if (cu_jv_get(r->src[i].root, "adaptation") == ad || r->src[i].root == ad)
                from = r->src[i].path;
        if (cu_yaml_resolve_path(from, t, path, size) != 0)
            return 0;
        *sha = cu_jv_get_string(ad, "table_sha256");
        return 1;
    }
    t = cu_rp_text(r, "vents.table");
    if (t) {
        snprintf(path, size, "%s", t);
        const cu_jval *in = cu_jv_get(r->R, "inputs");
        for (size_t i = 0; i < cu_jv_size(in); i++) {
            const char *f = cu_jv_get_string(cu_jv_item(in, i), "file");
            if (f && !strcmp(f, t))
                *sha = cu_jv_get_string(cu_jv_item(in, i), "sha256");
        }
        return 1;
    }
    return 0;
}

static cu_status read_list(const cu_ynode *sec, const char *key, cu_dim dim, double *out, int max, int *n,
                           cu_error *err)
{
    *n = 0;
    cu_ynode l = cu_ymap_find(sec, key);
    if (!cu_ynode_present(&l))
        return CU_OK;
    cu_status st = cu_ynode_expect(&l, CU_YSEQUENCE, err);
    if (st)
        return st;
    if ((int)cu_yseq_size(&l) > max || cu_yseq_size(&l) == 0)
        return cu_ynode_error(&l, err, "expected 1 to %d values", max);
    for (size_t i = 0; i < cu_yseq_size(&l); i++) {
        cu_ynode it = cu_yseq_item(&l, i);
        if ((st = cu_ynode_quantity(&it, dim, CU_POSITIVE, &out[i], err)))
            return st;
        if (i > 0 && !(out[i] > out[i - 1]))
            return cu_ynode_error(&it, err, "values must increase");
    }
    *n = (int)cu_yseq_size(&l);
    return CU_OK;
}

static const char *const FLOOR_KEYS[] = {"count", "first", "storey_height", "sill_height", NULL};

static void free_table(void *p)
{
    cu_adapt_table_free(p);
    free(p);
}

cu_status cu_rp_placard(cu_rp *r, const cu_ynode *sec, const char *title, int *present, cu_error *err)
{
    *present = 0;
    char path[CU_ERR_PATH];
    const char *want_sha;
    if (!table_path(r, path, sizeof path, &want_sha))
        return CU_OK;
    char sha[65];
    cu_status st = cu_sha256_file(path, sha, err);
    if (st) {
        snprintf(err->message, sizeof err->message, "the placard needs the settings table %.400s named by the results, "
                 "which cannot be read", path);
        return CU_EINPUT;
    }
    if (want_sha && *want_sha && strcmp(want_sha, sha))
        return cu_error_set(err, CU_EINPUT, path, 0, 0, NULL,
                            "the settings table has changed since the run (SHA-256 %.12s..., the results recorded "
                            "%.12s...): re-run or give the table the run used",
                            sha, want_sha);
    cu_adapt_table *tb = calloc(1, sizeof *tb);
    if (!tb)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
    if ((st = cu_adapt_table_read(path, tb, err))) {
        free(tb);
        return st;
    }
    if (!cu_rp_own(r, tb, free_table))
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");

    /* rows: body masses; columns: heights (or floors) */
    double mass[MAX_ROWS], height[MAX_COLS];
    int nm, nh;
    if ((st = read_list(sec, "masses", CU_DIM_MASS, mass, MAX_ROWS, &nm, err)) ||
        (st = read_list(sec, "heights", CU_DIM_LENGTH, height, MAX_COLS, &nh, err)))
        return st;
    cu_ynode fl = cu_ymap_find(sec, "floors");
    int floors = cu_ynode_present(&fl);
    long first_floor = 1, nfloors = 5;
    if (floors && nh)
        return cu_ynode_error(&fl, err, "give either heights or floors, not both");
    if (floors) {
        double storey = 3.0, sill = 1.0;
        if ((st = cu_ymap_check_keys(&fl, FLOOR_KEYS, err)) ||
            (st = cu_ymap_int(&fl, "count", CU_OPTIONAL, 1, MAX_COLS, &nfloors, err)) ||
            (st = cu_ymap_int(&fl, "first", CU_OPTIONAL, 0, 200, &first_floor, err)) ||
            (st = cu_ymap_quantity(&fl, "storey_height", CU_OPTIONAL, CU_DIM_LENGTH, CU_POSITIVE, &storey, err)) ||
            (st = cu_ymap_quantity(&fl, "sill_height", CU_OPTIONAL, CU_DIM_LENGTH, CU_NONNEG, &sill, err)))
            return st;
        nh = (int)nfloors;
        for (int j = 0; j < nh; j++)
            height[j] = (double)(first_floor + j) * storey + sill;
    }
    /* a fall from height h (of the body's lowest point above the ground) meets the top sheet of
     * a cushion of height H at v = sqrt(2 g (h - H)), the table's own g and H */
    double g = tb->ambient.gravity_m_s2, H = tb->cushion_height_m;
    if (!(g > 0))
        g = 9.81;
    if (!(H >= 0))
        H = 0;
    if (!nm) {
        /* default rows: the first of 1, 2, 2.5, 5, 10, ... kg steps that covers the domain in at
         * most 11 rows */
        static const double STEPS[] = {0.5, 1, 2, 2.5, 5, 10, 20, 25, 50, 100};
        double span = tb->mass_max_kg - tb->mass_min_kg, step = 0, any = STEPS[9];
        for (int k = 9; k >= 0; k--)
            if (span / STEPS[k] <= 10.0 + 1e-9) {
                any = STEPS[k];
                /* prefer a step on which the lightest mass of the domain lies, so it is a row */
                double q = tb->mass_min_kg / STEPS[k];
                if (fabs(q - round(q)) < 1e-9)
                    step = STEPS[k];
            }
        if (!(step > 0))
            step = any;
        double m0 = ceil(tb->mass_min_kg / step - 1e-9) * step;
        for (double m = m0; m <= tb->mass_max_kg + 1e-9 && nm < MAX_ROWS; m += step)
            mass[nm++] = m;
    }
    if (!nh) {
        /* default columns: whole metres over the domain's speeds */
        double h0 = H + tb->vel_min_m_s * tb->vel_min_m_s / (2 * g), h1 = H + tb->vel_max_m_s * tb->vel_max_m_s / (2 * g);
        double step = fmax(1.0, ceil((h1 - h0) / 6.0));
        for (double h = ceil(h0); h <= h1 + 1e-9 && nh < MAX_COLS; h += step)
            height[nh++] = h;
    }
    if (nm == 0 || nh == 0)
        return CU_OK;
    *present = 1;

    cu_table *t = cu_rp_table(r, nh + 1, err);
    if (!t)
        return err->status;
    cu_table_font_size(t, nh > 7 ? 11.0 : nh > 5 ? 12.5 : 14.0);
    if ((st = cu_table_column(t, 0, floors ? "Body mass \\ floor" : "Body mass \\ height", 1.45, CU_ALIGN_LEFT, 0,
                              err)))
        return st;
    for (int j = 0; j < nh; j++) {
        char head[64];
        if (floors)
            snprintf(head, sizeof head, "floor %ld\n%.4g m", first_floor + j, height[j]);
        else
            snprintf(head, sizeof head, "%.4g m", height[j]);
        if ((st = cu_table_column(t, j + 1, head, 1.0, CU_ALIGN_CENTER, 1, err)))
            return st;
    }
    int outside = 0, unsafe = 0;
    for (int i = 0; i < nm; i++) {
        int row = cu_table_add_row(t);
        if (row < 0)
            return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory");
        if ((st = cu_table_setf(t, row, 0, err, "%.4g kg", mass[i])) ||
            (st = cu_table_bold(t, row, 0, 1, err)))
            return st;
        for (int j = 0; j < nh; j++) {
            double fall = height[j] - H;
            cu_adapt_lookup_result lk;
            int in = fall > 0 && cu_adapt_table_lookup(tb, mass[i], sqrt(2 * g * fall), &lk) == 0;
            if (!in) {
                outside = 1;
                if ((st = cu_table_set(t, row, j + 1, "\xe2\x80\x94", err)) ||
                    (st = cu_table_fill(t, row, j + 1, (cu_rgb){0.86, 0.86, 0.86}, err)))
                    return st;
                continue;
            }
            if (!lk.safe) {
                /* an area holding this estimate has no setting that keeps every criterion: NONE,
                 * explained in the note below (the long phrase does not fit a cell) */
                unsafe = 1;
                if ((st = cu_table_set(t, row, j + 1, "NONE", err)) ||
                    (st = cu_table_bold(t, row, j + 1, 1, err)) ||
                    (st = cu_table_fill(t, row, j + 1, (cu_rgb){1.0, 0.80, 0.80}, err)))
                    return st;
                continue;
            }
            /* the printed value is the table's setting itself, chosen so that this very number
             * passes the checks (adapt.c, snap_printed): never a rounding of it */
            double o = lk.opening;
            char txt[64];
            cu_adapt_printed_text(&lk.printed, txt, sizeof txt);
            if ((st = cu_table_set(t, row, j + 1, txt, err)) ||
                (st = cu_table_bold(t, row, j + 1, 1, err)) ||
                (st = cu_table_fill(t, row, j + 1, cu_tint(cu_viridis(o), 0.85), err)))
                return st;
        }
    }

    if ((st = cu_rp_section_start(r, title, err)))
        return st;
    if (r->cushion[0] &&
        (st = cu_rp_para(r, err, "<span size=\"14336\" weight=\"bold\">%s</span>", cu_rp_esc(r, r->cushion))))
        return st;
    /* the instruction: one paragraph, or a list of steps numbered on the placard */
    cu_ynode steps = cu_ymap_find(sec, "instruction");
    if (cu_ynode_kind(&steps) == CU_YSEQUENCE) {
        for (size_t i = 0; i < cu_yseq_size(&steps); i++) {
            cu_ynode it = cu_yseq_item(&steps, i);
            const char *txt = cu_ynode_text(&it);
            if (!txt)
                return cu_ynode_error(&it, err, "expected the text of a step");
            if ((st = cu_rp_para(r, err, "<span size=\"12288\"><b>%zu.</b>  %s</span>", i + 1, cu_rp_esc(r, txt))))
                return st;
        }
    } else {
        const char *instr = cu_rp_opt_text(
            sec, "instruction",
            "Estimate the jumper's body mass and the height they will jump from. Find the row of the mass and the "
            "column of the height, and set the vent control to the opening printed in that cell, exactly as "
            "printed (0 % = vents closed, 100 % = vents fully open), before the jump. Do not round it or "
            "interpolate: only the printed settings are checked. NONE: no safe setting for that jumper.");
        if ((st = cu_rp_para(r, err, "<span size=\"12288\">%s</span>", cu_rp_esc(r, instr))))
            return st;
    }
    char cap[512];
    snprintf(cap, sizeof cap, "Vent opening to set, by body mass (rows) and %s (columns)",
             floors ? "the floor jumped from, with the height of its window sill above the ground"
                    : "jump height above the ground");
    if ((st = cu_rp_table_block(r, t, cap, err)))
        return st;
    char d[32], e[32];
    if ((st = cu_rp_note(r, err,
                         "Each opening is the setting of the settings table for that mass and height; it stays safe "
                         "when the estimate is off by up to %s kg and %s m/s of impact speed. The shade of a cell "
                         "follows its opening (lighter = more open); the number decides.%s",
                         cu_rp_num(d, sizeof d, tb->delta_kg, 2), cu_rp_num(e, sizeof e, tb->epsilon_m_s, 2),
                         outside && !cu_rp_opt_text(sec, "warning", NULL)
                             ? " <b>\xe2\x80\x94</b> = outside the table: the table gives no setting for this "
                               "jumper; do not extrapolate."
                             : "")))
        return st;
    if (unsafe && (st = cu_rp_note(r, err,
                                   "<b>NONE</b> = no safe setting: no vent opening keeps every criterion of the "
                                   "standard (ground contact, tip-over, acceleration) for such a jumper.")))
        return st;
    const char *warn = cu_rp_opt_text(sec, "warning", NULL);
    if (warn && (st = cu_rp_para(r, err, "<b>%s</b>", cu_rp_esc(r, warn))))
        return st;
    /* the table's identity: the checksum of the settings table file */
    const char *base = strrchr(path, '/');
    return cu_rp_note(r, err, "Settings table <tt>%s</tt>, SHA-256 <tt>%s</tt> \xe2\x80\x94 check it against the "
                      "cushion's controller before use. Date %s.",
                      cu_rp_esc(r, base ? base + 1 : path), sha, cu_rp_esc(r, r->date_text));
}
