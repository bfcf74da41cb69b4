/* validity.h -- the validity domain of the lumped cushion model (docs/model.md, "Validity domain").
 *
 * The model is a lumped control volume: uniform pressure in each chamber, ideal gas with a
 * constant ratio of specific heats, a rigid body, quasi-steady orifice flow.  Outside the
 * ranges below one of those assumptions fails, and a figure computed there would look like a
 * result without being one; such inputs are refused (CU_EINPUT, exit 2) naming the input, the
 * value and the domain.  The vent flow needs no range of its own: the orifice law chokes at
 * the critical pressure ratio, so its Mach number never exceeds 1 (gas.c).
 */
#ifndef CU_VALIDITY_H
#define CU_VALIDITY_H

#include <stddef.h>

#include "config.h"
#include "error.h"

typedef enum {
    CU_VALID_BODY_MASS,        /* impactor mass, kg */
    CU_VALID_IMPACT_SPEED,     /* vertical speed at the top sheet, m/s */
    CU_VALID_HORIZONTAL_SPEED, /* m/s */
    CU_VALID_BODY_SIZE,        /* sphere radius, plate width and length, m */
    CU_VALID_CUSHION_SIZE,     /* width, length, m */
    CU_VALID_CUSHION_HEIGHT,   /* overall and chamber heights, m */
    CU_VALID_CUSHION_MASS,     /* kg */
    CU_VALID_AMBIENT_PRESSURE, /* Pa, absolute */
    CU_VALID_TEMPERATURE,      /* K */
    CU_VALID_OVERPRESSURE,     /* initial chamber gauge pressure, Pa */
    CU_VALID_FRAME_PRESSURE,   /* frame gauge pressure, Pa */
    CU_VALID_COUNT
} cu_valid_what;

typedef struct {
    const char *name;   /* "body mass" */
    double min, max;    /* inclusive, SI */
    const char *unit;   /* unit the domain is printed in */
    double unit_factor; /* SI value = printed value x unit_factor */
    const char *reason; /* why, in a few words */
} cu_valid_range;

/* The range of one kind of input. */
const cu_valid_range *cu_validity_range(cu_valid_what what);

/* 0 when value lies in the domain of `what`; else -1 and a message "X kg: outside the
 * model's validity domain for the body mass, 0.5 to 1000 kg: <reason>" in msg. */
int cu_validity_check(cu_valid_what what, double value, char *msg, size_t size);

/* Every input of a scene built in code (certification and adaptation vary masses and speeds):
 * CU_EINPUT naming the scene (file when it has one) and the field outside the domain. */
cu_status cu_validity_scene(const cu_scene *s, cu_error *err);

#endif
