/* test_schema.c -- the JSON Schemas in schemas/ (docs/schemas.md) hold for every output the
 * bundled cases produce: results.json of each certification case, adaptation.yaml (its YAML 1.2
 * data model) and adaptation.json of each adaptation case, verification.json of each table and
 * the calibration's STEM.json.  The runs are cut down (one or two adaptation areas, a 2 x 2
 * verification grid) so that they are quick; the files have the same structure as full runs.
 *
 * The validator here supports the keywords the schemas use: type, properties, required,
 * additionalProperties, items, enum, minimum, maximum, pattern and $ref to #/$defs/...; a schema
 * with any other keyword fails the test, so no constraint is ignored silently. */
#include <regex.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <yaml.h>

#include "jsonread.h"
#include "tst.h"

#define MAX_REPORT 8

typedef struct {
    const cu_jval *root; /* the schema document, for $ref */
    int errors;
    char first[MAX_REPORT][512];
} vctx;

static void verr(vctx *c, const char *path, const char *fmt, const char *a, const char *b)
{
    if (c->errors < MAX_REPORT) {
        char msg[400];
        snprintf(msg, sizeof msg, fmt, a, b);
        snprintf(c->first[c->errors], sizeof c->first[0], "%.100s: %s", path[0] ? path : "(root)", msg);
    }
    c->errors++;
}

static int type_matches(const char *t, const cu_jval *v)
{
    static const struct {
        const char *name;
        cu_jtype type;
    } types[] = {{"null", CU_JNULL},   {"boolean", CU_JBOOL},  {"string", CU_JSTRING},
                 {"array", CU_JARRAY}, {"object", CU_JOBJECT}, {"number", CU_JNUMBER}};
    for (size_t i = 0; i < sizeof types / sizeof types[0]; i++)
        if (!strcmp(t, types[i].name))
            return cu_jv_is(v, types[i].type);
    if (!strcmp(t, "integer")) {
        if (!cu_jv_is(v, CU_JNUMBER))
            return 0;
        double x = cu_jv_number(v);
        return x == (double)(long long)x;
    }
    return 0;
}

static int json_equal(const cu_jval *a, const cu_jval *b)
{
    if (cu_jv_is(a, CU_JNULL) || cu_jv_is(b, CU_JNULL))
        return cu_jv_is(a, CU_JNULL) && cu_jv_is(b, CU_JNULL);
    if (cu_jv_is(a, CU_JSTRING) && cu_jv_is(b, CU_JSTRING))
        return !strcmp(cu_jv_string(a), cu_jv_string(b));
    if (cu_jv_is(a, CU_JNUMBER) && cu_jv_is(b, CU_JNUMBER))
        return cu_jv_number(a) == cu_jv_number(b);
    if (cu_jv_is(a, CU_JBOOL) && cu_jv_is(b, CU_JBOOL))
        return cu_jv_bool(a, 0) == cu_jv_bool(b, 0);
    return 0; /* arrays and objects are not used in enums here */
}

static const char *const KNOWN[] = {"$schema", "$id", "title", "description", "$comment", "$defs",
                                    "type",    "properties", "required", "additionalProperties", "items",
                                    "enum",    "minimum", "maximum", "pattern", "$ref", NULL};

static void validate(vctx *c, const cu_jval *s, const cu_jval *v, const char *path);

static void validate_ref(vctx *c, const char *ref, const cu_jval *v, const char *path)
{
    if (strncmp(ref, "#/$defs/", 8) != 0) {
        verr(c, path, "unsupported $ref '%s'%s", ref, "");
        return;
    }
    const cu_jval *target = cu_jv_get(cu_jv_get(c->root, "$defs"), ref + 8);
    if (!target) {
        verr(c, path, "$ref '%s' not found%s", ref, "");
        return;
    }
    validate(c, target, v, path);
}

static void validate(vctx *c, const cu_jval *s, const cu_jval *v, const char *path)
{
    if (!cu_jv_is(s, CU_JOBJECT)) {
        verr(c, path, "a schema must be an object here%s%s", "", "");
        return;
    }
    for (size_t i = 0; i < cu_jv_size(s); i++) {
        int known = 0;
        for (const char *const *k = KNOWN; *k; k++)
            known |= !strcmp(*k, cu_jv_key(s, i));
        if (!known)
            verr(c, path, "schema keyword '%s' is not supported by the test's validator%s", cu_jv_key(s, i), "");
    }
    const char *ref = cu_jv_get_string(s, "$ref");
    if (ref)
        validate_ref(c, ref, v, path);
    const cu_jval *t = cu_jv_get(s, "type");
    if (t) {
        int ok = 0;
        if (cu_jv_is(t, CU_JSTRING))
            ok = type_matches(cu_jv_string(t), v);
        for (size_t i = 0; cu_jv_is(t, CU_JARRAY) && i < cu_jv_size(t); i++)
            ok |= type_matches(cu_jv_string(cu_jv_item(t, i)), v);
        if (!ok) {
            verr(c, path, "expected type %s, got %s", cu_jv_is(t, CU_JSTRING) ? cu_jv_string(t) : "(one of a list)",
                 cu_jv_describe(v));
            return;
        }
    }
    const cu_jval *en = cu_jv_get(s, "enum");
    if (en) {
        int ok = 0;
        for (size_t i = 0; i < cu_jv_size(en); i++)
            ok |= json_equal(cu_jv_item(en, i), v);
        if (!ok)
            verr(c, path, "%s is not one of the enum's values%s", cu_jv_describe(v), "");
    }
    if (cu_jv_is(v, CU_JNUMBER)) {
        const cu_jval *mn = cu_jv_get(s, "minimum"), *mx = cu_jv_get(s, "maximum");
        if (mn && cu_jv_number(v) < cu_jv_number(mn))
            verr(c, path, "%s is below the minimum%s", cu_jv_describe(v), "");
        if (mx && cu_jv_number(v) > cu_jv_number(mx))
            verr(c, path, "%s is above the maximum%s", cu_jv_describe(v), "");
    }
    const char *pat = cu_jv_get_string(s, "pattern");
    if (pat && cu_jv_is(v, CU_JSTRING)) {
        regex_t re;
        if (regcomp(&re, pat, REG_EXTENDED | REG_NOSUB) != 0) {
            verr(c, path, "bad pattern '%s'%s", pat, "");
        } else {
            if (regexec(&re, cu_jv_string(v), 0, NULL, 0) != 0)
                verr(c, path, "'%s' does not match %s", cu_jv_string(v), pat);
            regfree(&re);
        }
    }
    if (cu_jv_is(v, CU_JOBJECT)) {
        const cu_jval *req = cu_jv_get(s, "required"), *props = cu_jv_get(s, "properties");
        const cu_jval *add = cu_jv_get(s, "additionalProperties");
        for (size_t i = 0; i < cu_jv_size(req); i++) {
            const char *k = cu_jv_string(cu_jv_item(req, i));
            if (k && !cu_jv_get(v, k))
                verr(c, path, "the required key '%s' is missing%s", k, "");
        }
        for (size_t i = 0; i < cu_jv_size(v); i++) {
            const char *k = cu_jv_key(v, i);
            char sub[1024];
            snprintf(sub, sizeof sub, "%.900s/%.100s", path, k);
            const cu_jval *ps = props ? cu_jv_get(props, k) : NULL;
            if (ps)
                validate(c, ps, cu_jv_value(v, i), sub);
            else if (add && cu_jv_is(add, CU_JBOOL) && !cu_jv_bool(add, 1))
                verr(c, path, "the key '%s' is not allowed here%s", k, "");
            else if (add && cu_jv_is(add, CU_JOBJECT))
                validate(c, add, cu_jv_value(v, i), sub);
        }
    }
    const cu_jval *items = cu_jv_get(s, "items");
    if (items && cu_jv_is(v, CU_JARRAY))
        for (size_t i = 0; i < cu_jv_size(v); i++) {
            char sub[1024];
            snprintf(sub, sizeof sub, "%.900s/%zu", path, i);
            validate(c, items, cu_jv_item(v, i), sub);
        }
}

/* ---- YAML to its JSON data model (YAML 1.2 core schema) ---------------------------------- */

typedef struct {
    char *s;
    size_t n, cap;
    int oom;
} sbuf;

static void put(sbuf *b, const char *t, size_t n)
{
    if (b->oom)
        return;
    if (b->n + n + 1 > b->cap) {
        size_t cap = (b->cap ? b->cap * 2 : 4096) + n;
        char *s = realloc(b->s, cap);
        if (!s) {
            b->oom = 1;
            return;
        }
        b->s = s;
        b->cap = cap;
    }
    memcpy(b->s + b->n, t, n);
    b->n += n;
    b->s[b->n] = '\0';
}

static void puts_json_string(sbuf *b, const char *t, size_t n)
{
    put(b, "\"", 1);
    for (size_t i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)t[i];
        char esc[8];
        if (ch == '"' || ch == '\\') {
            esc[0] = '\\';
            esc[1] = (char)ch;
            put(b, esc, 2);
        } else if (ch < 0x20) {
            snprintf(esc, sizeof esc, "\\u%04x", ch);
            put(b, esc, 6);
        } else {
            put(b, (const char *)&t[i], 1);
        }
    }
    put(b, "\"", 1);
}

/* a plain scalar as YAML 1.2's core schema reads it */
static void put_plain(sbuf *b, const char *t, size_t n)
{
    static const char *const nulls[] = {"", "~", "null", "Null", "NULL", NULL};
    static const char *const trues[] = {"true", "True", "TRUE", NULL}, *const falses[] = {"false", "False", "FALSE", NULL};
    char buf[128];
    if (n < sizeof buf) {
        memcpy(buf, t, n);
        buf[n] = '\0';
        for (int i = 0; nulls[i]; i++)
            if (!strcmp(buf, nulls[i])) {
                put(b, "null", 4);
                return;
            }
        for (int i = 0; trues[i]; i++)
            if (!strcmp(buf, trues[i])) {
                put(b, "true", 4);
                return;
            }
        for (int i = 0; falses[i]; i++)
            if (!strcmp(buf, falses[i])) {
                put(b, "false", 5);
                return;
            }
        /* a number: [-+]? digits [. digits] [e [-+] digits], as JSON wants it */
        const char *p = buf + (buf[0] == '-' || buf[0] == '+');
        int digits = 0, ok = 1;
        while (*p >= '0' && *p <= '9')
            p++, digits++;
        if (*p == '.') {
            p++;
            while (*p >= '0' && *p <= '9')
                p++, digits++;
        }
        if (digits && (*p == 'e' || *p == 'E')) {
            p++;
            if (*p == '-' || *p == '+')
                p++;
            ok = *p >= '0' && *p <= '9';
            while (*p >= '0' && *p <= '9')
                p++;
        }
        if (digits && ok && !*p) {
            char *end;
            double x = strtod(buf, &end);
            char num[64];
            snprintf(num, sizeof num, "%.17g", x);
            put(b, num, strlen(num));
            return;
        }
    }
    puts_json_string(b, t, n);
}

static int yaml_to_json(yaml_document_t *d, yaml_node_t *n, sbuf *b, int depth)
{
    if (!n || depth > 64)
        return -1;
    switch (n->type) {
    case YAML_SCALAR_NODE:
        if (n->data.scalar.style == YAML_PLAIN_SCALAR_STYLE)
            put_plain(b, (const char *)n->data.scalar.value, n->data.scalar.length);
        else
            puts_json_string(b, (const char *)n->data.scalar.value, n->data.scalar.length);
        return 0;
    case YAML_SEQUENCE_NODE:
        put(b, "[", 1);
        for (yaml_node_item_t *it = n->data.sequence.items.start; it < n->data.sequence.items.top; it++) {
            if (it != n->data.sequence.items.start)
                put(b, ",", 1);
            if (yaml_to_json(d, yaml_document_get_node(d, *it), b, depth + 1))
                return -1;
        }
        put(b, "]", 1);
        return 0;
    case YAML_MAPPING_NODE:
        put(b, "{", 1);
        for (yaml_node_pair_t *p = n->data.mapping.pairs.start; p < n->data.mapping.pairs.top; p++) {
            if (p != n->data.mapping.pairs.start)
                put(b, ",", 1);
            yaml_node_t *k = yaml_document_get_node(d, p->key);
            if (!k || k->type != YAML_SCALAR_NODE)
                return -1;
            puts_json_string(b, (const char *)k->data.scalar.value, k->data.scalar.length);
            put(b, ":", 1);
            if (yaml_to_json(d, yaml_document_get_node(d, p->value), b, depth + 1))
                return -1;
        }
        put(b, "}", 1);
        return 0;
    default:
        return -1;
    }
}

/* The document of a JSON file, or of a YAML file's data model; NULL (with a failure) when unreadable. */
static cu_jdoc *load_doc(const char *path)
{
    cu_jdoc *doc = NULL;
    cu_error e;
    size_t len = strlen(path);
    if (len < 5 || strcmp(path + len - 5, ".yaml") != 0) {
        if (cu_jdoc_load(path, &doc, &e) != CU_OK) {
            tst_fail(__FILE__, __LINE__, "cannot read %s: %s", path, e.message);
            return NULL;
        }
        return doc;
    }
    FILE *f = fopen(path, "rb");
    yaml_parser_t parser;
    yaml_document_t d;
    sbuf b = {0};
    int ok = 0;
    if (f && yaml_parser_initialize(&parser)) {
        yaml_parser_set_input_file(&parser, f);
        if (yaml_parser_load(&parser, &d)) {
            ok = yaml_to_json(&d, yaml_document_get_root_node(&d), &b, 0) == 0 && !b.oom;
            yaml_document_delete(&d);
        }
        yaml_parser_delete(&parser);
    }
    if (f)
        fclose(f);
    if (ok && cu_jdoc_parse(b.s, b.n, path, &doc, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "%s as JSON: %s", path, e.message);
        doc = NULL;
    } else if (!ok) {
        tst_fail(__FILE__, __LINE__, "cannot read %s as YAML", path);
    }
    free(b.s);
    return doc;
}

/* The number of violations of the schema by the document (the first ones printed when want_ok). */
static int check_against(const char *schema_path, const cu_jval *instance, const char *what, int want_ok)
{
    cu_jdoc *sd = NULL;
    cu_error e;
    if (cu_jdoc_load(schema_path, &sd, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "schema %s: %s", schema_path, e.message);
        return -1;
    }
    const cu_jval *root = cu_jdoc_root(sd);
    const char *dialect = cu_jv_get_string(root, "$schema");
    CHECK(dialect && !strcmp(dialect, "https://json-schema.org/draft/2020-12/schema"));
    vctx c = {root, 0, {{0}}};
    validate(&c, root, instance, "");
    if (want_ok && c.errors) {
        tst_fail(__FILE__, __LINE__, "%s against %s: %d violations", what, schema_path, c.errors);
        for (int i = 0; i < c.errors && i < MAX_REPORT; i++)
            tst_fail(__FILE__, __LINE__, "  %s", c.first[i]);
    }
    cu_jdoc_free(sd);
    return c.errors;
}

static void check_file(const char *schema_path, const char *path)
{
    cu_jdoc *doc = load_doc(path);
    if (!doc)
        return;
    check_against(schema_path, cu_jdoc_root(doc), path, 1);
    cu_jdoc_free(doc);
}

/* The text with the first occurrence of from replaced by to; its violations of the schema. */
static int violations_after_edit(const char *schema_path, const char *path, const char *from, const char *to)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    fseek(f, 0, SEEK_END);
    long size = ftell(f);
    rewind(f);
    char *text = size >= 0 ? malloc((size_t)size + 1) : NULL;
    char *edited = size >= 0 ? malloc((size_t)size + strlen(to) + 1) : NULL;
    size_t n = text ? fread(text, 1, (size_t)size, f) : 0;
    fclose(f);
    if (!text || !edited || n != (size_t)size) {
        free(text), free(edited);
        tst_fail(__FILE__, __LINE__, "cannot read %s", path);
        return -1;
    }
    text[n] = '\0';
    char *hit = strstr(text, from);
    if (!hit) {
        tst_fail(__FILE__, __LINE__, "'%s' not in %s", from, path);
        free(text), free(edited);
        return -1;
    }
    size_t pre = (size_t)(hit - text);
    memcpy(edited, text, pre);
    strcpy(edited + pre, to);
    strcat(edited + pre, hit + strlen(from));
    free(text);
    cu_jdoc *doc = NULL;
    cu_error e;
    if (cu_jdoc_parse(edited, strlen(edited), path, &doc, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "edited %s: %s", path, e.message);
        free(edited);
        return -1;
    }
    int v = check_against(schema_path, cu_jdoc_root(doc), path, 0);
    cu_jdoc_free(doc);
    free(edited);
    return v;
}

static int run(const char *fmt, const char *a, const char *b, const char *c)
{
    static char buf[1 << 16];
    char cmd[4096];
    snprintf(cmd, sizeof cmd, fmt, tst_cushion_bin(), a, b, c);
    int rc = tst_run(buf, sizeof buf, "%s", cmd);
    if (rc != 0 && rc != 1)
        tst_fail(__FILE__, __LINE__, "%s: exit %d: %.500s", cmd, rc, buf);
    return rc;
}

TEST(schema_adaptation_json_with_parameter_uncertainty)
{
    /* adapt over the cushion's parameter uncertainty (adapt_uncert.h): the areas' and the table's
     * parameter_uncertainty members, on one demonstrator area with one uncertain coefficient */
    char cwd[900], path[1200], out[1200], json[1300];
    if (!getcwd(cwd, sizeof cwd))
        return;
    snprintf(path, sizeof path, "%s/schema-adapt-unc.yaml", tst_tmpdir());
    snprintf(out, sizeof out, "%s/schema-adapt-unc", tst_tmpdir());
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fprintf(f,
            "adapt:\n  name: schema\n  cushion: %s/cases/demonstrator/cushion.yaml\n"
            "  standard: %s/standards/paper-demonstrator.yaml\n"
            "  impactor: {shape: plate, width: 0.25 m, length: 0.25 m}\n  position: centre\n"
            "  domain: {mass: {min: 17 kg, max: 21 kg}, velocity: {min: 9 m/s, max: 11 m/s}}\n"
            "  errors: {mass: 2.5 kg, velocity: 0.5 m/s}\n  areas: {mass: 1, velocity: 1}\n"
            "  uncertainty:\n    robust: {levels: 2}\n    parameters:\n"
            "      - {key: cushion.vents.discharge_coefficient, distribution: uniform, min: 0.54, max: 0.66, "
            "provenance: assumed, reason: 'fabric vents'}\n",
            cwd, cwd);
    fclose(f);
    CHECK_INT(run("'%s' adapt '%s' --no-maps --no-sensitivity --jobs 2 --quiet --out '%s'%s", path, out, ""), 0);
    snprintf(json, sizeof json, "%s/adaptation.json", out);
    check_file("schemas/adaptation-json.schema.json", json);
    snprintf(json, sizeof json, "%s/adaptation.yaml", out);
    check_file("schemas/adaptation.schema.json", json);
    snprintf(json, sizeof json, "%s/adaptation.json", out);
    CHECK(violations_after_edit("schemas/adaptation-json.schema.json", json, "\"points_with_own_setting\"",
                                "\"points_with_own_settin\"") > 0);
    CHECK(violations_after_edit("schemas/adaptation-json.schema.json", json, "\"key\": \"cushion.",
                                "\"key\": \"scene.") > 0);
    CHECK(violations_after_edit("schemas/adaptation-json.schema.json", json, "\"local_search\"",
                                "\"local_searc\"") > 0);
    /* verify over the table's parameter box: verification.json names the points */
    char table[1300], cushion[1200];
    snprintf(table, sizeof table, "%s/adaptation.yaml", out);
    snprintf(cushion, sizeof cushion, "%s/cases/demonstrator/cushion.yaml", cwd);
    run("'%s' verify '%s' --cushion '%s' --grid 2 --jobs 2 --quiet --out '%s'", table, cushion, out);
    snprintf(json, sizeof json, "%s/verification.json", out);
    check_file("schemas/verification.schema.json", json);
    CHECK(violations_after_edit("schemas/verification.schema.json", json, "\"parameter_box\"",
                                "\"parameter_bo\"") > 0);
    CHECK(violations_after_edit("schemas/verification.schema.json", json, "\"source\": \"table\"",
                                "\"source\": \"tabel\"") > 0);
}

TEST(schema_results_json_with_uncertainty)
{
    /* the uncertainty member (docs/uncertainty.md) on a small case: one scene, two parameters */
    char cwd[900], path[1200], out[1200], results[1300];
    if (!getcwd(cwd, sizeof cwd))
        return;
    snprintf(path, sizeof path, "%s/schema-unc.yaml", tst_tmpdir());
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f)
        return;
    fprintf(f,
            "certify:\n  name: schema\n  cushion: %s/cases/sp16/cushion.yaml\n  standard: %s/standards/din14151-3.yaml\n"
            "  vents: {area: 0.5 m^2}\n  solver: {method: auto, rtol: 1e-6}\n"
            "  restrict: {masses: [75 kg], positions: [wall], impactors: [sphere]}\n"
            "  uncertainty:\n    samples: 16\n    robust: {levels: 2, local_evaluations: 0}\n    parameters:\n"
            "      - {key: cushion.vents.discharge_coefficient, distribution: normal, mean: 0.6, sd: 0.03, "
            "provenance: assumed, reason: r}\n"
            "      - {key: scene.ground.friction, distribution: uniform, min: 0.25, max: 0.4, provenance: assumed, "
            "reason: r}\n    correlations:\n"
            "      - {between: [cushion.vents.discharge_coefficient, scene.ground.friction], rho: 0.3}\n",
            cwd, cwd);
    fclose(f);
    snprintf(out, sizeof out, "%s/schema-unc", tst_tmpdir());
    run("'%s' certify '%s' --quiet --out '%s'%s", path, out, "");
    snprintf(results, sizeof results, "%s/results.json", out);
    check_file("schemas/results.schema.json", results);
    CHECK(violations_after_edit("schemas/results.schema.json", results, "\"probabilistic_verdict\": \"",
                                "\"probabilistic_verdict\": \"X") > 0);
    CHECK(violations_after_edit("schemas/results.schema.json", results, "\"distribution\": \"normal\"",
                                "\"distribution\": \"cauchy\"") > 0);
}

TEST(schema_results_json_of_every_bundled_certification)
{
    static const char *const cases[] = {"cases/sp16/certify.yaml", "cases/sp16/certify-heavy-cushion.yaml",
                                        "cases/demonstrator/certify.yaml"};
    char out[1024], results[1100];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        snprintf(out, sizeof out, "%s/schema-certify-%zu", tst_tmpdir(), i);
        run("'%s' certify '%s' --jobs 2 --quiet --out '%s'%s", cases[i], out, "");
        snprintf(results, sizeof results, "%s/results.json", out);
        check_file("schemas/results.schema.json", results);
    }
    /* the schema bites: a verdict that is not one, a missing key, a number as text, a bad checksum */
    snprintf(results, sizeof results, "%s/schema-certify-0/results.json", tst_tmpdir());
    CHECK(violations_after_edit("schemas/results.schema.json", results, "\"verdict\": \"PASS\"", "\"verdict\": \"MAYBE\"") > 0);
    CHECK(violations_after_edit("schemas/results.schema.json", results, "\"format_version\"", "\"format_versio\"") > 0);
    /* the cushion's 49 kg (cushion-large.yaml) as text */
    CHECK(violations_after_edit("schemas/results.schema.json", results, "\"mass_kg\": 49", "\"mass_kg\": \"49\"") > 0);
    CHECK(violations_after_edit("schemas/results.schema.json", results, "\"sha256\": \"", "\"sha256\": \"x") > 0);
    CHECK(violations_after_edit("schemas/results.schema.json", results, "\"status\": \"secondary\"", "\"status\": \"rumour\"") > 0);
    /* and a key added by a later version is allowed */
    CHECK_INT(violations_after_edit("schemas/results.schema.json", results, "\"restricted\"", "\"new_key\": 1, \"restricted\""), 0);
}

TEST(schema_adaptation_table_json_and_verification_of_every_bundled_adaptation)
{
    static const char *const cases[][2] = {
        /* first: a table with a feasible area (the narrow-vent demonstrator has none at 1 x 1) */
        {"cases/demonstrator/adapt-wide-vents.yaml", "cases/demonstrator/cushion-wide-vents.yaml"},
        {"cases/demonstrator/adapt.yaml", "cases/demonstrator/cushion.yaml"},
        {"cases/sp16/adapt.yaml", "cases/sp16/cushion.yaml"},
        {"cases/sp16/adapt-wide-vents.yaml", "cases/sp16/cushion-wide-vents.yaml"}};
    char out[1024], f[1100];
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        snprintf(out, sizeof out, "%s/schema-adapt-%zu", tst_tmpdir(), i);
        /* the first with the maps (their part of adaptation.json), the others without */
        run(i == 0 ? "'%s' adapt '%s' --areas 1x1 --no-sensitivity --jobs 2 --quiet --out '%s'%s"
                   : "'%s' adapt '%s' --areas 2x1 --no-maps --no-sensitivity --jobs 2 --quiet --out '%s'%s",
            cases[i][0], out, "");
        snprintf(f, sizeof f, "%s/adaptation.yaml", out);
        check_file("schemas/adaptation.schema.json", f);
        run("'%s' verify '%s' --cushion '%s' --grid 2 --jobs 2 --quiet --out '%s'", f, cases[i][1], out);
        snprintf(f, sizeof f, "%s/adaptation.json", out);
        check_file("schemas/adaptation-json.schema.json", f);
        snprintf(f, sizeof f, "%s/verification.json", out);
        check_file("schemas/verification.schema.json", f);
    }
    snprintf(f, sizeof f, "%s/schema-adapt-0/verification.json", tst_tmpdir());
    CHECK(violations_after_edit("schemas/verification.schema.json", f, "\"coverage\"", "\"coverag\"") > 0);
    snprintf(f, sizeof f, "%s/schema-adapt-0/adaptation.json", tst_tmpdir());
    CHECK(violations_after_edit("schemas/adaptation-json.schema.json", f, "\"feasible\": true", "\"feasible\": 1") > 0);
    /* the YAML data model: a quoted number is a string, a plain one a number */
    snprintf(f, sizeof f, "%s/schema-adapt-0/adaptation.yaml", tst_tmpdir());
    cu_jdoc *doc = load_doc(f);
    if (doc) {
        const cu_jval *t = cu_jv_get(cu_jdoc_root(doc), "adaptation_table");
        CHECK(cu_jv_is(cu_jv_get(t, "format"), CU_JNUMBER));
        CHECK(cu_jv_is(cu_jv_path(t, "program.version"), CU_JSTRING));
        CHECK(cu_jv_is(cu_jv_path(t, "solver.rtol"), CU_JNUMBER));
        cu_jdoc_free(doc);
    }
}

TEST(schema_calibration_output_of_the_bundled_validation)
{
    char out[1024], f[1100];
    snprintf(out, sizeof out, "%s/schema-calibrate", tst_tmpdir());
    CHECK_INT(run("'%s' calibrate '%s' --out '%s'%s", "cases/demonstrator/validation.yaml", out, ""), 0);
    snprintf(f, sizeof f, "%s/validation.json", out);
    check_file("schemas/calibration.schema.json", f);
    CHECK(violations_after_edit("schemas/calibration.schema.json", f, "\"grade\": \"excellent\"", "\"grade\": \"superb\"") > 0);
}
