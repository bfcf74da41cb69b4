/* tst_adapt.h -- fixtures shared by the adaptation tests (defined in test_adapt.c and
 * test_adapt_uncert.c). */
#ifndef TST_ADAPT_H
#define TST_ADAPT_H

#include <stddef.h>

#include "config.h"

/* The 1:2 demonstrator with the wide vent range (cases/demonstrator/cushion-wide-vents.yaml):
 * a plate 0.25 m x 0.25 m or a sphere r = 0.1 m, 10 kg at 7 m/s, vents closed, friction 0.3;
 * from_wall_m > 0 puts the impact that far from the right wall.  0, or -1 after a test failure. */
int tst_adapt_wide_scene(cu_scene *s, int plate, double from_wall_m);

/* The pocket case, written to the test directory as NAME.yaml (path, len receive its path): SP 16
 * light body (45-55 kg at 14-15 m/s, sphere, centre) on the pinned pocket cushion
 * (tests/data/sp16-cushion-pocket.yaml), the bulkhead opening uniform on [0.005, 0.115] m^2 at 2
 * levels (the grid: the box's two ends), local_evals adapt's local search, margin the clearance
 * margin in m (< 0: the standard's), n_mass mass areas.  NULL on failure. */
const char *tst_write_pocket_case(const char *name, int local_evals, double margin, int n_mass, char *path,
                                  size_t len);

/* A bulkhead opening (m^2) inside that cushion's pocket, where the clearance dips between the
 * grid's two ends. */
static inline int tst_in_pocket(double x_m2) { return x_m2 > 0.03 && x_m2 < 0.08; }

#endif
