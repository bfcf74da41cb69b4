/* units.h -- physical values written as "number unit" and their dimensions.
 *
 * An input value is either a plain number (taken as SI in the expected dimension) or a number
 * followed by a unit expression: `150 kg`, `0.3 bar`, `63 km/h`, `9.81 m/s^2`,
 * `287.05 J/(kg*K)`.  Units combine with `*` (or a space), `/`, `^n` and parentheses; `/` and
 * `*` associate left to right, `^` binds tightest (`m/s^2` is m s^-2, `J/kg/K` is J kg^-1 K^-1).
 * Powers need the caret: `m2` is refused with a hint.  The temperature scales `degC` and `degF`
 * are offsets, so they are only accepted standing alone (`20 degC` = 293.15 K).  Angles are a
 * dimension of their own (rad), so `30 deg` is refused where a dimensionless number is expected
 * and vice versa; `%` is 0.01 of a dimensionless number.  See docs/input.md for the unit list.
 *
 * The value returned is always SI, except in "acceleration in g" mode (CU_DIM_ACCEL_G), where
 * limits of a standard such as `80 g` are meant: there `g` is the standard's gravity, the value
 * comes back in g without conversion, and only `N g` or a plain number (read as g) is accepted.
 * Outside that mode `g` is the gram.
 */
#ifndef CU_UNITS_H
#define CU_UNITS_H

#include <stddef.h>

#include "error.h"

/* A dimension as integer exponents of the base units kg, m, s, K and rad. */
typedef struct {
    int kg, m, s, K, rad;
    int accel_g; /* 1: acceleration in multiples of the standard's gravity (see above) */
} cu_dim;

#define CU_DIM(kg_, m_, s_, K_, rad_) ((cu_dim){(kg_), (m_), (s_), (K_), (rad_), 0})
#define CU_DIM_NONE CU_DIM(0, 0, 0, 0, 0)
#define CU_DIM_LENGTH CU_DIM(0, 1, 0, 0, 0)
#define CU_DIM_AREA CU_DIM(0, 2, 0, 0, 0)
#define CU_DIM_VOLUME CU_DIM(0, 3, 0, 0, 0)
#define CU_DIM_MASS CU_DIM(1, 0, 0, 0, 0)
#define CU_DIM_TIME CU_DIM(0, 0, 1, 0, 0)
#define CU_DIM_VELOCITY CU_DIM(0, 1, -1, 0, 0)
#define CU_DIM_ACCEL CU_DIM(0, 1, -2, 0, 0)
#define CU_DIM_FORCE CU_DIM(1, 1, -2, 0, 0)
#define CU_DIM_PRESSURE CU_DIM(1, -1, -2, 0, 0)
#define CU_DIM_ENERGY CU_DIM(1, 2, -2, 0, 0)
#define CU_DIM_POWER CU_DIM(1, 2, -3, 0, 0)
#define CU_DIM_TEMPERATURE CU_DIM(0, 0, 0, 1, 0)
#define CU_DIM_ANGLE CU_DIM(0, 0, 0, 0, 1)
#define CU_DIM_FREQUENCY CU_DIM(0, 0, -1, 0, 0)
#define CU_DIM_DENSITY CU_DIM(1, -3, 0, 0, 0)
#define CU_DIM_MASS_FLOW CU_DIM(1, 0, -1, 0, 0)
#define CU_DIM_GAS_CONSTANT CU_DIM(0, 2, -2, -1, 0) /* J/(kg K) */
#define CU_DIM_ACCEL_G ((cu_dim){0, 1, -2, 0, 0, 1})

/* Same exponents and same mode. */
int cu_dim_equal(cu_dim a, cu_dim b);

/* Name a dimension for messages, with its SI unit: "a length (m)", "a pressure (Pa)",
 * "a dimensionless number", "an acceleration in g"; other dimensions read
 * "a quantity in kg m^-1 s^-3".  Always NUL-terminates (size > 0). */
void cu_dim_describe(cu_dim d, char *buf, size_t size);

/* The SI unit of a dimension: "m", "Pa", "J/(kg K)", "" for dimensionless, "g" in g mode,
 * otherwise a product of base units such as "kg m^-1 s^-3". */
void cu_dim_unit(cu_dim d, char *buf, size_t size);

/* Parse text as a value of dimension `expected`; *value gets the SI value (g in g mode).
 * CU_EINPUT on any problem, with a message in msg such as
 * "expected a length (m), got '16 kg' (a mass)".  Leading and trailing blanks are ignored;
 * the number must be finite. */
cu_status cu_units_parse(const char *text, cu_dim expected, double *value, char *msg, size_t msg_size);

/* Parse without an expected dimension: *value in SI, *dim what the unit says (a plain number
 * is dimensionless).  Never g mode. */
cu_status cu_units_parse_any(const char *text, double *value, cu_dim *dim, char *msg, size_t msg_size);

/* Is the whole text a plain number, without a unit?  (Limits in standards and case files must
 * carry their unit; a bare number there is an error, not SI by default.) */
int cu_units_is_plain_number(const char *text);

/* Length of the decimal number at the start of s (sign, digits, point, exponent), 0 when there
 * is none: the one number syntax of every input (hex, inf and nan are not numbers). */
size_t cu_units_number_length(const char *s);

/* x rounded to `digits` significant digits toward the safe side: up for a figure that must stay
 * below a limit (acceleration, force, an upper bound of a failure probability), down for one
 * that must stay above (clearance, margin, a lower bound).  Print the result with "%.<digits>g". */
double cu_round_safe(double x, int digits, int up);

#endif
