/* units.c -- parsing "number unit" values into SI (see units.h for the grammar). */
#include "units.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

int cu_dim_equal(cu_dim a, cu_dim b)
{
    return a.kg == b.kg && a.m == b.m && a.s == b.s && a.K == b.K && a.rad == b.rad &&
           a.accel_g == b.accel_g;
}

static cu_dim dim_mul(cu_dim a, cu_dim b, int sign)
{
    cu_dim r = {a.kg + sign * b.kg, a.m + sign * b.m, a.s + sign * b.s, a.K + sign * b.K,
                a.rad + sign * b.rad, 0};
    return r;
}

static cu_dim dim_pow(cu_dim a, int n)
{
    cu_dim r = {a.kg * n, a.m * n, a.s * n, a.K * n, a.rad * n, 0};
    return r;
}

/* ---- naming ---------------------------------------------------------------------------- */

static const struct {
    cu_dim dim;
    const char *noun; /* with its article */
    const char *unit;
} named_dims[] = {
    {CU_DIM_NONE, "a dimensionless number", ""},
    {CU_DIM_LENGTH, "a length", "m"},
    {CU_DIM_AREA, "an area", "m^2"},
    {CU_DIM_VOLUME, "a volume", "m^3"},
    {CU_DIM_MASS, "a mass", "kg"},
    {CU_DIM_TIME, "a time", "s"},
    {CU_DIM_VELOCITY, "a velocity", "m/s"},
    {CU_DIM_ACCEL, "an acceleration", "m/s^2"},
    {CU_DIM_FORCE, "a force", "N"},
    {CU_DIM_PRESSURE, "a pressure", "Pa"},
    {CU_DIM_ENERGY, "an energy", "J"},
    {CU_DIM_POWER, "a power", "W"},
    {CU_DIM_TEMPERATURE, "a temperature", "K"},
    {CU_DIM_ANGLE, "an angle", "rad"},
    {CU_DIM_FREQUENCY, "a frequency", "1/s"},
    {CU_DIM_DENSITY, "a density", "kg/m^3"},
    {CU_DIM_MASS_FLOW, "a mass flow", "kg/s"},
    {CU_DIM_GAS_CONSTANT, "a specific gas constant", "J/(kg K)"},
    {CU_DIM(0, 3, -1, 0, 0), "a volume flow", "m^3/s"},
    {CU_DIM(0, 0, -1, 0, 1), "an angular velocity", "rad/s"},
    {CU_DIM(1, 1, -1, 0, 0), "a momentum", "kg m/s"},
    {CU_DIM(1, 0, -2, 0, 0), "a stiffness", "N/m"},
};
static const size_t n_named_dims = sizeof named_dims / sizeof named_dims[0];

static int find_named(cu_dim d)
{
    for (size_t i = 0; i < n_named_dims; i++)
        if (cu_dim_equal(named_dims[i].dim, d))
            return (int)i;
    return -1;
}

static void base_unit_product(cu_dim d, char *buf, size_t size)
{
    const char *sym[5] = {"kg", "m", "s", "K", "rad"};
    int e[5] = {d.kg, d.m, d.s, d.K, d.rad};
    size_t n = 0;
    buf[0] = '\0';
    for (int i = 0; i < 5 && n < size; i++) {
        if (!e[i])
            continue;
        int w = e[i] == 1 ? snprintf(buf + n, size - n, "%s%s", n ? " " : "", sym[i])
                          : snprintf(buf + n, size - n, "%s%s^%d", n ? " " : "", sym[i], e[i]);
        if (w < 0)
            return;
        n += (size_t)w;
    }
}

void cu_dim_unit(cu_dim d, char *buf, size_t size)
{
    if (!size)
        return;
    if (d.accel_g) {
        snprintf(buf, size, "g");
        return;
    }
    int k = find_named(d);
    if (k >= 0)
        snprintf(buf, size, "%s", named_dims[k].unit);
    else
        base_unit_product(d, buf, size);
}

/* The noun alone, for what was found: "a mass", not "a mass (kg)". */
static void describe_noun(cu_dim d, char *buf, size_t size)
{
    int k = find_named(d);
    if (k >= 0)
        snprintf(buf, size, "%s", named_dims[k].noun);
    else
        cu_dim_describe(d, buf, size);
}

void cu_dim_describe(cu_dim d, char *buf, size_t size)
{
    if (!size)
        return;
    if (d.accel_g) {
        snprintf(buf, size, "an acceleration in g");
        return;
    }
    int k = find_named(d);
    if (k < 0) {
        char u[96];
        base_unit_product(d, u, sizeof u);
        snprintf(buf, size, "a quantity in %s", u);
    } else if (!named_dims[k].unit[0]) {
        snprintf(buf, size, "%s", named_dims[k].noun);
    } else {
        snprintf(buf, size, "%s (%s)", named_dims[k].noun, named_dims[k].unit);
    }
}

/* ---- unit table ------------------------------------------------------------------------ */

typedef struct {
    const char *sym;
    double factor; /* SI value of one unit */
    cu_dim dim;
    int prefixable;
} unit_def;

static const unit_def units[] = {
    {"m", 1.0, CU_DIM_LENGTH, 1},
    {"g", 1e-3, CU_DIM_MASS, 1},
    {"s", 1.0, CU_DIM_TIME, 1},
    {"K", 1.0, CU_DIM_TEMPERATURE, 1},
    {"rad", 1.0, CU_DIM_ANGLE, 1},
    {"deg", PI / 180.0, CU_DIM_ANGLE, 0},
    {"\xc2\xb0", PI / 180.0, CU_DIM_ANGLE, 0}, /* the degree sign */
    {"N", 1.0, CU_DIM_FORCE, 1},
    {"Pa", 1.0, CU_DIM_PRESSURE, 1},
    {"bar", 1e5, CU_DIM_PRESSURE, 1},
    {"atm", 101325.0, CU_DIM_PRESSURE, 0},
    {"psi", 6894.757293168361, CU_DIM_PRESSURE, 0},
    {"J", 1.0, CU_DIM_ENERGY, 1},
    {"W", 1.0, CU_DIM_POWER, 1},
    {"Hz", 1.0, CU_DIM_FREQUENCY, 1},
    {"L", 1e-3, CU_DIM_VOLUME, 1},
    {"l", 1e-3, CU_DIM_VOLUME, 1},
    {"min", 60.0, CU_DIM_TIME, 0},
    {"h", 3600.0, CU_DIM_TIME, 0},
    {"t", 1000.0, CU_DIM_MASS, 0},
    {"lb", 0.45359237, CU_DIM_MASS, 0},
    {"lbf", 4.4482216152605, CU_DIM_FORCE, 0},
    {"in", 0.0254, CU_DIM_LENGTH, 0},
    {"ft", 0.3048, CU_DIM_LENGTH, 0},
    {"mph", 0.44704, CU_DIM_VELOCITY, 0},
    {"%", 0.01, CU_DIM_NONE, 0},
};
static const size_t n_units = sizeof units / sizeof units[0];

static const struct {
    const char *sym;
    double factor;
} prefixes[] = {
    {"G", 1e9}, {"M", 1e6}, {"k", 1e3}, {"h", 1e2}, {"d", 1e-1}, {"c", 1e-2}, {"m", 1e-3},
    {"u", 1e-6}, {"\xc2\xb5", 1e-6} /* micro sign */, {"\xce\xbc", 1e-6} /* greek mu */, {"n", 1e-9},
};
static const size_t n_prefixes = sizeof prefixes / sizeof prefixes[0];

/* Temperature scales with an offset: K = (value + add) * mul. */
static const struct {
    const char *sym;
    double add, mul;
} offset_units[] = {
    {"degC", 273.15, 1.0},
    {"\xc2\xb0" "C", 273.15, 1.0},
    {"degF", 459.67, 5.0 / 9.0},
    {"\xc2\xb0" "F", 459.67, 5.0 / 9.0},
};
static const size_t n_offset_units = sizeof offset_units / sizeof offset_units[0];

static int lookup_atom(const char *a, size_t len, double *factor, cu_dim *dim)
{
    for (size_t i = 0; i < n_units; i++)
        if (strlen(units[i].sym) == len && !memcmp(units[i].sym, a, len)) {
            *factor = units[i].factor;
            *dim = units[i].dim;
            return 0;
        }
    for (size_t p = 0; p < n_prefixes; p++) {
        size_t pl = strlen(prefixes[p].sym);
        if (pl >= len || memcmp(prefixes[p].sym, a, pl) != 0)
            continue;
        for (size_t i = 0; i < n_units; i++)
            if (units[i].prefixable && strlen(units[i].sym) == len - pl &&
                !memcmp(units[i].sym, a + pl, len - pl)) {
                *factor = prefixes[p].factor * units[i].factor;
                *dim = units[i].dim;
                return 0;
            }
    }
    return -1;
}

/* ---- unit expression parser ------------------------------------------------------------ */

typedef struct {
    const char *s;   /* cursor */
    char why[160];   /* reason of a failure */
} uparser;

static void skip_blanks(uparser *p)
{
    while (*p->s == ' ' || *p->s == '\t')
        p->s++;
}

static int is_atom_char(unsigned char c)
{
    return isalpha(c) || c == '%' || c >= 0x80;
}

static int parse_product(uparser *p, double *f, cu_dim *d, int depth);

static int parse_primary(uparser *p, double *f, cu_dim *d, int depth)
{
    skip_blanks(p);
    if (*p->s == '(') {
        p->s++;
        if (parse_product(p, f, d, depth + 1))
            return -1;
        skip_blanks(p);
        if (*p->s != ')') {
            snprintf(p->why, sizeof p->why, "missing ')' in the unit");
            return -1;
        }
        p->s++;
        return 0;
    }
    const char *a = p->s;
    while (is_atom_char((unsigned char)*p->s))
        p->s++;
    size_t len = (size_t)(p->s - a);
    if (!len) {
        if (*p->s)
            snprintf(p->why, sizeof p->why, "unexpected '%c' in the unit", *p->s);
        else
            snprintf(p->why, sizeof p->why, "the unit ends too early");
        return -1;
    }
    for (size_t i = 0; i < n_offset_units; i++)
        if (strlen(offset_units[i].sym) == len && !memcmp(offset_units[i].sym, a, len)) {
            snprintf(p->why, sizeof p->why,
                     "%s is a temperature scale with an offset and can only stand alone; use K in "
                     "compound units", offset_units[i].sym);
            return -1;
        }
    if (lookup_atom(a, len, f, d)) {
        snprintf(p->why, sizeof p->why, "unknown unit '%.*s'", (int)(len > 40 ? 40 : len), a);
        return -1;
    }
    if (isdigit((unsigned char)*p->s)) {
        snprintf(p->why, sizeof p->why, "write powers with '^', e.g. '%.*s^%c'",
                 (int)(len > 40 ? 40 : len), a, *p->s);
        return -1;
    }
    return 0;
}

static int parse_power(uparser *p, double *f, cu_dim *d, int depth)
{
    if (parse_primary(p, f, d, depth))
        return -1;
    skip_blanks(p);
    if (*p->s != '^')
        return 0;
    p->s++;
    skip_blanks(p);
    int sign = 1;
    if (*p->s == '-' || *p->s == '+') {
        sign = *p->s == '-' ? -1 : 1;
        p->s++;
    }
    if (!isdigit((unsigned char)*p->s)) {
        snprintf(p->why, sizeof p->why, "expected an integer power after '^'");
        return -1;
    }
    int n = 0;
    while (isdigit((unsigned char)*p->s)) {
        n = n * 10 + (*p->s - '0');
        if (n > 12) {
            snprintf(p->why, sizeof p->why, "powers beyond 12 are not supported");
            return -1;
        }
        p->s++;
    }
    if (*p->s == '.') {
        snprintf(p->why, sizeof p->why, "powers must be integers");
        return -1;
    }
    n *= sign;
    *f = pow(*f, n);
    *d = dim_pow(*d, n);
    return 0;
}

static int parse_product(uparser *p, double *f, cu_dim *d, int depth)
{
    if (depth > 8) {
        snprintf(p->why, sizeof p->why, "parentheses nested too deeply");
        return -1;
    }
    if (parse_power(p, f, d, depth))
        return -1;
    for (;;) {
        skip_blanks(p);
        int sign;
        if (*p->s == '*') {
            sign = 1;
            p->s++;
        } else if (*p->s == '/') {
            sign = -1;
            p->s++;
        } else if (*p->s == '(' || is_atom_char((unsigned char)*p->s)) {
            sign = 1; /* a blank between two units multiplies: "N m", "kg K" */
        } else {
            return 0;
        }
        double f2;
        cu_dim d2;
        if (parse_power(p, &f2, &d2, depth))
            return -1;
        *f = sign > 0 ? *f * f2 : *f / f2;
        *d = dim_mul(*d, d2, sign);
    }
}

/* ---- number ---------------------------------------------------------------------------- */

/* Length of a decimal number at s (sign, digits, point, exponent), 0 when there is none.
 * Hex, inf and nan, which strtod would take, are not numbers here. */
static size_t scan_number(const char *s)
{
    size_t i = 0, digits = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    while (isdigit((unsigned char)s[i])) {
        i++;
        digits++;
    }
    if (s[i] == '.') {
        i++;
        while (isdigit((unsigned char)s[i])) {
            i++;
            digits++;
        }
    }
    if (!digits)
        return 0;
    if (s[i] == 'e' || s[i] == 'E') {
        size_t j = i + 1;
        if (s[j] == '+' || s[j] == '-')
            j++;
        if (isdigit((unsigned char)s[j])) {
            while (isdigit((unsigned char)s[j]))
                j++;
            i = j;
        }
    }
    return i;
}

size_t cu_units_number_length(const char *s)
{
    return scan_number(s);
}

/* ---- public parsers -------------------------------------------------------------------- */

typedef struct {
    double value;   /* SI */
    double number;  /* as written, before the unit's factor */
    cu_dim dim;
    int plain;      /* no unit given */
    int is_g;       /* the unit was exactly "g" */
} parsed;

static int parse_value(const char *text, parsed *out, char *why, size_t why_size)
{
    const char *s = text;
    while (*s == ' ' || *s == '\t')
        s++;
    size_t nl = scan_number(s);
    if (!nl) {
        snprintf(why, why_size, "not a number");
        return -1;
    }
    char num[64];
    if (nl >= sizeof num) {
        snprintf(why, why_size, "number too long");
        return -1;
    }
    memcpy(num, s, nl);
    num[nl] = '\0';
    double v = strtod(num, NULL);
    if (!isfinite(v)) {
        snprintf(why, why_size, "the number is out of range");
        return -1;
    }
    const char *u = s + nl;
    while (*u == ' ' || *u == '\t')
        u++;
    size_t ul = strlen(u);
    while (ul && (u[ul - 1] == ' ' || u[ul - 1] == '\t'))
        ul--;
    memset(out, 0, sizeof *out);
    out->number = v;
    if (!ul) {
        out->value = v;
        out->dim = CU_DIM_NONE;
        out->plain = 1;
        return 0;
    }
    if (ul == 1 && u[0] == 'g')
        out->is_g = 1;
    for (size_t i = 0; i < n_offset_units; i++)
        if (strlen(offset_units[i].sym) == ul && !memcmp(offset_units[i].sym, u, ul)) {
            out->value = (v + offset_units[i].add) * offset_units[i].mul;
            out->dim = CU_DIM_TEMPERATURE;
            return 0;
        }
    char ubuf[128];
    if (ul >= sizeof ubuf) {
        snprintf(why, why_size, "unit too long");
        return -1;
    }
    memcpy(ubuf, u, ul);
    ubuf[ul] = '\0';
    uparser p = {ubuf, ""};
    double f = 1.0;
    cu_dim d = CU_DIM_NONE;
    if (parse_product(&p, &f, &d, 0)) {
        snprintf(why, why_size, "%s", p.why);
        return -1;
    }
    skip_blanks(&p);
    if (*p.s) {
        snprintf(why, why_size, "unexpected '%c' in the unit", *p.s);
        return -1;
    }
    out->value = v * f;
    out->dim = d;
    if (!isfinite(out->value)) {
        snprintf(why, why_size, "the value is out of range");
        return -1;
    }
    return 0;
}

static void trimmed_copy(const char *text, char *buf, size_t size)
{
    while (*text == ' ' || *text == '\t')
        text++;
    size_t n = strlen(text);
    while (n && (text[n - 1] == ' ' || text[n - 1] == '\t'))
        n--;
    if (n > 80) {
        snprintf(buf, size, "%.77s...", text);
        return;
    }
    snprintf(buf, size, "%.*s", (int)n, text);
}

cu_status cu_units_parse(const char *text, cu_dim expected, double *value, char *msg, size_t msg_size)
{
    char want[96], got[96], why[200];
    if (!text)
        text = "";
    cu_dim_describe(expected, want, sizeof want);
    trimmed_copy(text, got, sizeof got);
    parsed pv;
    if (expected.accel_g) {
        /* No gravity is known here, so nothing but g itself can be converted into g. */
        if (parse_value(text, &pv, why, sizeof why) == 0 && (pv.plain || pv.is_g)) {
            *value = pv.number;
            return CU_OK;
        }
        if (msg && msg_size)
            snprintf(msg, msg_size, "expected %s, got '%s' (write it as a multiple of g, e.g. '80 g')",
                     want, got);
        return CU_EINPUT;
    }
    if (parse_value(text, &pv, why, sizeof why)) {
        if (msg && msg_size)
            snprintf(msg, msg_size, "expected %s, got '%s' (%s)", want, got, why);
        return CU_EINPUT;
    }
    if (pv.plain) {
        *value = pv.value;
        return CU_OK;
    }
    if (!cu_dim_equal(pv.dim, expected)) {
        char found[96];
        describe_noun(pv.dim, found, sizeof found);
        if (msg && msg_size) {
            if (pv.is_g && cu_dim_equal(expected, CU_DIM_ACCEL))
                snprintf(msg, msg_size, "expected %s, got '%s' (g is the gram here; write m/s^2)",
                         want, got);
            else
                snprintf(msg, msg_size, "expected %s, got '%s' (%s)", want, got, found);
        }
        return CU_EINPUT;
    }
    *value = pv.value;
    return CU_OK;
}

cu_status cu_units_parse_any(const char *text, double *value, cu_dim *dim, char *msg, size_t msg_size)
{
    char got[96], why[200];
    if (!text)
        text = "";
    parsed pv;
    if (parse_value(text, &pv, why, sizeof why)) {
        trimmed_copy(text, got, sizeof got);
        if (msg && msg_size)
            snprintf(msg, msg_size, "expected a number with an optional unit, got '%s' (%s)", got, why);
        return CU_EINPUT;
    }
    *value = pv.value;
    *dim = pv.dim;
    return CU_OK;
}

int cu_units_is_plain_number(const char *t)
{
    if (!t)
        return 0;
    while (isspace((unsigned char)*t))
        t++;
    if (!*t)
        return 0;
    char *end;
    strtod(t, &end);
    if (end == t)
        return 0;
    while (isspace((unsigned char)*end))
        end++;
    return *end == '\0';
}

double cu_round_safe(double x, int digits, int up)
{
    if (!isfinite(x) || x == 0.0)
        return x;
    double p = pow(10.0, floor(log10(fabs(x))) - digits + 1);
    double q = x / p;
    /* a quotient within rounding noise of a whole number is that number (no 1-ulp step away) */
    if (fabs(q - round(q)) < 1e-9 * fabs(q))
        q = round(q);
    return (up ? ceil(q) : floor(q)) * p;
}
