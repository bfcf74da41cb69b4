/* test_units.c -- "number unit" parsing into SI, dimensions and their names. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tst.h"
#include "units.h"

#define PI 3.14159265358979323846

/* Parse text as dimension d and compare with want (relative 1e-12); failures say which text. */
static void ok_value(const char *text, cu_dim d, double want)
{
    double v = NAN;
    char msg[256] = "";
    if (cu_units_parse(text, d, &v, msg, sizeof msg) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "'%s' refused: %s", text, msg);
        return;
    }
    if (!(fabs(v - want) <= 1e-12 * fabs(want) + 1e-300))
        tst_fail(__FILE__, __LINE__, "'%s' = %.17g, expected %.17g", text, v, want);
}

/* Parse must fail and the message must contain part. */
static void bad_value(const char *text, cu_dim d, const char *part)
{
    double v = 12345.0;
    char msg[256] = "";
    if (cu_units_parse(text, d, &v, msg, sizeof msg) != CU_EINPUT) {
        tst_fail(__FILE__, __LINE__, "'%s' accepted as %.17g", text, v);
        return;
    }
    if (v != 12345.0)
        tst_fail(__FILE__, __LINE__, "'%s': value written on failure", text);
    if (!strstr(msg, part))
        tst_fail(__FILE__, __LINE__, "'%s': message \"%s\" lacks \"%s\"", text, msg, part);
}

TEST(units_issue_examples)
{
    ok_value("150 kg", CU_DIM_MASS, 150.0);
    ok_value("16 m", CU_DIM_LENGTH, 16.0);
    ok_value("25 cm", CU_DIM_LENGTH, 0.25);
    ok_value("0.3 bar", CU_DIM_PRESSURE, 30000.0);
    ok_value("17.7 m/s", CU_DIM_VELOCITY, 17.7);
    ok_value("63 km/h", CU_DIM_VELOCITY, 17.5);
    ok_value("0.05 m^2", CU_DIM_AREA, 0.05);
    ok_value("120 cm^2", CU_DIM_AREA, 0.012);
    ok_value("20 degC", CU_DIM_TEMPERATURE, 293.15);
    ok_value("3 ms", CU_DIM_TIME, 0.003);
    ok_value("101325 Pa", CU_DIM_PRESSURE, 101325.0);
    ok_value("9.81 m/s^2", CU_DIM_ACCEL, 9.81);
    ok_value("1e-6 m^2", CU_DIM_AREA, 1e-6);
    ok_value("70 kPa", CU_DIM_PRESSURE, 70000.0);
    ok_value("-30 degC", CU_DIM_TEMPERATURE, 243.15);
    ok_value("5 mm", CU_DIM_LENGTH, 0.005);
    ok_value("2 L", CU_DIM_VOLUME, 0.002);
    ok_value("1 m^3", CU_DIM_VOLUME, 1.0);
    ok_value("2.5 kN", CU_DIM_FORCE, 2500.0);
    ok_value("40 J", CU_DIM_ENERGY, 40.0);
    ok_value("30 deg", CU_DIM_ANGLE, PI / 6.0);
    ok_value("40 %", CU_DIM_NONE, 0.4);
}

TEST(units_plain_numbers_are_si)
{
    ok_value("150", CU_DIM_MASS, 150.0);
    ok_value("  0.25  ", CU_DIM_LENGTH, 0.25);
    ok_value("1e-8", CU_DIM_NONE, 1e-8);
    ok_value("-2.5E+3", CU_DIM_NONE, -2500.0);
    ok_value(".5", CU_DIM_NONE, 0.5);
    ok_value("0.5", CU_DIM_ANGLE, 0.5); /* rad */
    ok_value("300", CU_DIM_TEMPERATURE, 300.0);
}

TEST(units_compound_and_prefixes)
{
    ok_value("287.05 J/(kg*K)", CU_DIM_GAS_CONSTANT, 287.05);
    ok_value("287.05 J/(kg K)", CU_DIM_GAS_CONSTANT, 287.05);
    ok_value("287.05 J/kg/K", CU_DIM_GAS_CONSTANT, 287.05);
    ok_value("287.05 m^2/(s^2*K)", CU_DIM_GAS_CONSTANT, 287.05);
    ok_value("3 N m", CU_DIM_ENERGY, 3.0);
    ok_value("3 N*m", CU_DIM_ENERGY, 3.0);
    ok_value("2 kg*m/s^2", CU_DIM_FORCE, 2.0);
    ok_value("1 m s^-2", CU_DIM_ACCEL, 1.0);
    ok_value("5kg", CU_DIM_MASS, 5.0);
    ok_value("1 min", CU_DIM_TIME, 60.0);
    ok_value("2 h", CU_DIM_TIME, 7200.0);
    ok_value("1 us", CU_DIM_TIME, 1e-6);
    ok_value("1 \xc2\xb5m", CU_DIM_LENGTH, 1e-6);
    ok_value("1 hPa", CU_DIM_PRESSURE, 100.0);
    ok_value("1 mbar", CU_DIM_PRESSURE, 100.0);
    ok_value("2 MPa", CU_DIM_PRESSURE, 2e6);
    ok_value("1 t", CU_DIM_MASS, 1000.0);
    ok_value("500 g", CU_DIM_MASS, 0.5);
    ok_value("250 mL", CU_DIM_VOLUME, 2.5e-4);
    ok_value("2 km", CU_DIM_LENGTH, 2000.0);
    ok_value("1 ft", CU_DIM_LENGTH, 0.3048);
    ok_value("3 in", CU_DIM_LENGTH, 0.0762);
    ok_value("1500 lb", CU_DIM_MASS, 680.388555);
    ok_value("68 degF", CU_DIM_TEMPERATURE, 293.15);
    ok_value("20 \xc2\xb0" "C", CU_DIM_TEMPERATURE, 293.15);
    ok_value("1 atm", CU_DIM_PRESSURE, 101325.0);
    ok_value("90 \xc2\xb0", CU_DIM_ANGLE, PI / 2.0);
    ok_value("100 mrad", CU_DIM_ANGLE, 0.1);
    ok_value("50 Hz", CU_DIM_FREQUENCY, 50.0);
    ok_value("1.2 kg/m^3", CU_DIM_DENSITY, 1.2);
    ok_value("0.02 kg/s", CU_DIM_MASS_FLOW, 0.02);
    ok_value("2 kW", CU_DIM_POWER, 2000.0);
    ok_value("100 K", CU_DIM_TEMPERATURE, 100.0);
}

TEST(units_wrong_dimension_names_both)
{
    bad_value("16 kg", CU_DIM_LENGTH, "expected a length (m), got '16 kg' (a mass)");
    bad_value("0.3 bar", CU_DIM_AREA, "expected an area (m^2), got '0.3 bar' (a pressure)");
    bad_value("3 ms", CU_DIM_LENGTH, "(a time)");
    bad_value("30 deg", CU_DIM_NONE, "expected a dimensionless number, got '30 deg' (an angle)");
    bad_value("5 %", CU_DIM_ANGLE, "expected an angle (rad)");
    bad_value("20 degC", CU_DIM_PRESSURE, "(a temperature)");
    bad_value("1 m/s", CU_DIM_ACCEL, "(a velocity)");
    bad_value("80 g", CU_DIM_ACCEL, "gram");
    bad_value("1 kg m^-1 s^-3", CU_DIM_PRESSURE, "a quantity in kg m^-1 s^-3");
}

TEST(units_syntax_errors)
{
    bad_value("", CU_DIM_LENGTH, "not a number");
    bad_value("abc", CU_DIM_LENGTH, "expected a length (m), got 'abc' (not a number)");
    bad_value("m", CU_DIM_LENGTH, "not a number");
    bad_value("16 m2", CU_DIM_AREA, "'^'");
    bad_value("16 foo", CU_DIM_LENGTH, "unknown unit 'foo'");
    bad_value("16 m^", CU_DIM_LENGTH, "integer power");
    bad_value("16 m^1.5", CU_DIM_LENGTH, "integers");
    bad_value("16 m)", CU_DIM_LENGTH, "unexpected ')'");
    bad_value("16 J/(kg K", CU_DIM_GAS_CONSTANT, "missing ')'");
    bad_value("16 m/", CU_DIM_LENGTH, "ends too early");
    bad_value("20 degC/s", CU_DIM_TEMPERATURE, "only stand alone");
    bad_value("20 K degC", CU_DIM_TEMPERATURE, "only stand alone");
    bad_value("inf", CU_DIM_NONE, "not a number");
    bad_value("nan", CU_DIM_NONE, "not a number");
    bad_value("0x10", CU_DIM_NONE, "unknown unit 'x'");
    bad_value("1e999 m", CU_DIM_LENGTH, "out of range");
    bad_value("1 2 m", CU_DIM_LENGTH, "unexpected '2'");
    bad_value("1 kt", CU_DIM_MASS, "unknown unit 'kt'"); /* the tonne takes no prefix */
}

TEST(units_accel_in_g_mode)
{
    ok_value("80 g", CU_DIM_ACCEL_G, 80.0);
    ok_value("60", CU_DIM_ACCEL_G, 60.0);
    ok_value(" 1.5g ", CU_DIM_ACCEL_G, 1.5);
    bad_value("784.8 m/s^2", CU_DIM_ACCEL_G, "multiple of g");
    bad_value("80 kg", CU_DIM_ACCEL_G, "expected an acceleration in g");
    bad_value("80 mg", CU_DIM_ACCEL_G, "expected an acceleration in g");
    bad_value("g", CU_DIM_ACCEL_G, "expected an acceleration in g");
}

TEST(units_parse_any_reports_dimension)
{
    double v;
    cu_dim d;
    char msg[256];
    CHECK(cu_units_parse_any("3 N m", &v, &d, msg, sizeof msg) == CU_OK);
    CHECK(cu_dim_equal(d, CU_DIM_ENERGY));
    CHECK_NEAR(v, 3.0, 1e-15);
    CHECK(cu_units_parse_any("7", &v, &d, msg, sizeof msg) == CU_OK);
    CHECK(cu_dim_equal(d, CU_DIM_NONE));
    CHECK(cu_units_parse_any("0.3 bar", &v, &d, msg, sizeof msg) == CU_OK);
    CHECK(cu_dim_equal(d, CU_DIM_PRESSURE));
    CHECK_NEAR(v, 30000.0, 1e-9);
    CHECK(cu_units_parse_any("1 furlong", &v, &d, msg, sizeof msg) == CU_EINPUT);
    CHECK(strstr(msg, "unknown unit 'furlong'") != NULL);
}

TEST(units_dimension_names)
{
    char b[128];
    cu_dim_describe(CU_DIM_LENGTH, b, sizeof b);
    CHECK(!strcmp(b, "a length (m)"));
    cu_dim_describe(CU_DIM_NONE, b, sizeof b);
    CHECK(!strcmp(b, "a dimensionless number"));
    cu_dim_describe(CU_DIM_GAS_CONSTANT, b, sizeof b);
    CHECK(!strcmp(b, "a specific gas constant (J/(kg K))"));
    cu_dim_describe(CU_DIM_ACCEL_G, b, sizeof b);
    CHECK(!strcmp(b, "an acceleration in g"));
    cu_dim_describe(CU_DIM(1, -1, -3, 0, 0), b, sizeof b);
    CHECK(!strcmp(b, "a quantity in kg m^-1 s^-3"));
    cu_dim_unit(CU_DIM_PRESSURE, b, sizeof b);
    CHECK(!strcmp(b, "Pa"));
    cu_dim_unit(CU_DIM(0, 1, 0, 0, 0), b, sizeof b);
    CHECK(!strcmp(b, "m"));
    cu_dim_unit(CU_DIM(2, 0, -1, 1, 0), b, sizeof b);
    CHECK(!strcmp(b, "kg^2 s^-1 K"));
    CHECK(cu_dim_equal(CU_DIM_ACCEL, CU_DIM(0, 1, -2, 0, 0)));
    CHECK(!cu_dim_equal(CU_DIM_ACCEL, CU_DIM_ACCEL_G));
    CHECK(!cu_dim_equal(CU_DIM_NONE, CU_DIM_ANGLE));
}

/* Safe-side rounding of printed figures: an upper bound never prints below the value, a lower
 * bound never above it -- beyond rounding noise: a value within 1e-9 of a printed grid point is
 * that point (so a computed 58.000000000001 g prints 58.0, not 58.1). */
TEST(units_round_safe_never_rounds_toward_the_unsafe_side)
{
    CHECK_NEAR(cu_round_safe(60.04, 3, 1), 60.1, 1e-12);
    CHECK_NEAR(cu_round_safe(60.04, 3, 0), 60.0, 1e-12);
    CHECK_NEAR(cu_round_safe(0.16171, 3, 0), 0.161, 1e-15);
    CHECK_NEAR(cu_round_safe(9.9951e-4, 3, 1), 1.0e-3, 1e-18);
    CHECK_NEAR(cu_round_safe(58.0, 3, 1), 58.0, 1e-12);
    CHECK_NEAR(cu_round_safe(-1.234, 3, 1), -1.23, 1e-12);
    CHECK(isinf(cu_round_safe(INFINITY, 3, 1)) && isnan(cu_round_safe(NAN, 3, 0)));
    for (double x = 1e-5; x < 1e3; x *= 1.37) {
        char buf[32];
        snprintf(buf, sizeof buf, "%.3g", cu_round_safe(x, 3, 1));
        CHECK(strtod(buf, NULL) >= x * (1 - 1e-9));
        CHECK(strtod(buf, NULL) < x * 1.01); /* one step of the last digit at most */
        snprintf(buf, sizeof buf, "%.3g", cu_round_safe(x, 3, 0));
        CHECK(strtod(buf, NULL) <= x * (1 + 1e-9));
        CHECK(strtod(buf, NULL) > x * 0.99);
    }
}
