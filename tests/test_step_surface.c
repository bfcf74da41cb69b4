/* test_step_surface.c -- the adaptation step surface changes colour exactly at the adaptation
 * areas' edges (issue 15: it used to change midway between map points, 62.5 / 92.5 kg for
 * areas ending at 70 / 100 kg). */
#include <math.h>
#include <stddef.h>

#include "chart.h"
#include "report_int.h"
#include "tst.h"

TEST(step_surface_cells_are_the_adaptation_areas)
{
    /* three mass areas of unequal width by two speed areas, listed in no particular order */
    const double box[6][4] = {{100, 150, 10, 15}, {40, 70, 5, 10}, {70, 100, 5, 10},
                              {40, 70, 10, 15},   {70, 100, 10, 15}, {100, 150, 5, 10}};
    const double val[6] = {60, 10, 30, 20, 40, 50};
    double me[12], ve[12], z[64];
    int nm = 0, nv = 0;
    CHECK_INT(cu_rp_step_grid(box, val, 6, me, &nm, ve, &nv, z, 64), 0);
    CHECK_INT(nm, 4);
    CHECK_INT(nv, 3);
    const double want_m[4] = {40, 70, 100, 150}, want_v[3] = {5, 10, 15};
    for (int i = 0; i < 4 && nm == 4; i++)
        CHECK_NEAR(me[i], want_m[i], 0);
    for (int j = 0; j < 3 && nv == 3; j++)
        CHECK_NEAR(ve[j], want_v[j], 0);
    /* each cell carries its own area's value */
    const double want_z[6] = {10, 30, 50, 20, 40, 60};
    for (int k = 0; k < 6; k++)
        CHECK_NEAR(z[k], want_z[k], 0);

    /* the chart draws its colour boundaries on those edges */
    cu_chart *c = cu_chart_new();
    cu_error e;
    CHECK_INT(cu_chart_heatmap_edges(c, me, 3, ve, 2, z, "opening", "%", &e), CU_OK);
    double ex[8], ey[8];
    CHECK_INT(cu_chart_heatmap_cell_edges(c, CU_AXIS_X, ex, 8), 4);
    CHECK_INT(cu_chart_heatmap_cell_edges(c, CU_AXIS_Y, ey, 8), 3);
    for (int i = 0; i < 4; i++)
        CHECK_NEAR(ex[i], want_m[i], 1e-12);
    for (int j = 0; j < 3; j++)
        CHECK_NEAR(ey[j], want_v[j], 1e-12);
    /* a map given by centres keeps edges midway: the old way, kept for sampled maps */
    const double cm[3] = {55, 85, 125}, cv[2] = {7.5, 12.5};
    CHECK_INT(cu_chart_heatmap(c, cm, 3, cv, 2, z, "opening", "%", &e), CU_OK);
    CHECK_INT(cu_chart_heatmap_cell_edges(c, CU_AXIS_X, ex, 8), 4);
    CHECK_NEAR(ex[1], 70, 1e-12);
    CHECK_NEAR(ex[2], 105, 1e-12); /* not the area edge at 100 */
    cu_chart_free(c);
}

TEST(step_surface_gap_between_areas_has_no_value)
{
    /* two areas with a hole between them in mass: the cell there is "no data", not a colour */
    const double box[2][4] = {{40, 70, 5, 15}, {80, 100, 5, 15}};
    const double val[2] = {10, 20};
    double me[4], ve[4], z[8];
    int nm = 0, nv = 0;
    CHECK_INT(cu_rp_step_grid(box, val, 2, me, &nm, ve, &nv, z, 8), 0);
    CHECK_INT(nm, 4);
    CHECK_INT(nv, 2);
    CHECK_NEAR(z[0], 10, 0);
    CHECK(isnan(z[1]));
    CHECK_NEAR(z[2], 20, 0);
    /* too little room is refused, not overrun */
    CHECK_INT(cu_rp_step_grid(box, val, 2, me, &nm, ve, &nv, z, 2), -1);
}
