/* tst_adapt.h -- fixtures shared by the adaptation tests (defined in test_adapt.c). */
#ifndef TST_ADAPT_H
#define TST_ADAPT_H

#include "config.h"

/* The 1:2 demonstrator with the wide vent range (cases/demonstrator/cushion-wide-vents.yaml):
 * a plate 0.25 m x 0.25 m or a sphere r = 0.1 m, 10 kg at 7 m/s, vents closed, friction 0.3;
 * from_wall_m > 0 puts the impact that far from the right wall.  0, or -1 after a test failure. */
int tst_adapt_wide_scene(cu_scene *s, int plate, double from_wall_m);

#endif
