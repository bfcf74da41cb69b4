/* yamlio.c -- YAML input files on libyaml's document API (see yamlio.h). */
#include "yamlio.h"

#include <errno.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

#define MAX_DEPTH 200
#define MAX_FILE_BYTES (64L * 1024 * 1024)

struct cu_ydoc {
    yaml_document_t doc;
    char file[CU_ERR_PATH];
};

/* ---- helpers --------------------------------------------------------------------------- */

static yaml_node_t *node_of(const cu_ydoc *d, int id)
{
    if (!d || id <= 0)
        return NULL;
    yaml_node_t *start = d->doc.nodes.start;
    if (id > (int)(d->doc.nodes.top - start))
        return NULL;
    return start + id - 1;
}

static yaml_node_t *hnode(const cu_ynode *n)
{
    return n ? node_of(n->doc, n->id) : NULL;
}

/* Bounded string building without snprintf, whose truncation warnings are noise here: paths
 * longer than CU_YPATH_MAX are cut, which only shortens a message. */
static void path_build(char *out, const char *parent, const char *sep, const char *piece, size_t plen)
{
    size_t n = 0;
    for (const char *s = parent; *s && n < CU_YPATH_MAX - 1; s++)
        out[n++] = *s;
    if (parent[0])
        for (const char *s = sep; *s && n < CU_YPATH_MAX - 1; s++)
            out[n++] = *s;
    for (size_t i = 0; i < plen && piece[i] && n < CU_YPATH_MAX - 1; i++)
        out[n++] = piece[i];
    out[n] = '\0';
}

static void join_key(char *out, const char *parent, const char *key, size_t keylen)
{
    path_build(out, parent, ".", key, keylen);
}

static void join_index(char *out, const char *parent, size_t i)
{
    char idx[32];
    int w = snprintf(idx, sizeof idx, "[%zu]", i);
    size_t n = 0;
    for (const char *s = parent; *s && n < CU_YPATH_MAX - 1; s++)
        out[n++] = *s;
    for (int k = 0; k < w && n < CU_YPATH_MAX - 1; k++)
        out[n++] = idx[k];
    out[n] = '\0';
}

static cu_ynode make_handle(const cu_ydoc *d, int id, const char *path)
{
    cu_ynode h;
    memset(&h, 0, sizeof h);
    h.doc = d;
    h.id = id;
    yaml_node_t *y = node_of(d, id);
    if (y) {
        h.line = (int)y->start_mark.line + 1;
        h.column = (int)y->start_mark.column + 1;
    }
    path_build(h.path, "", "", path, CU_YPATH_MAX);
    return h;
}

static int scalar_is_null(const yaml_node_t *y)
{
    if (y->type != YAML_SCALAR_NODE)
        return 0;
    if (y->tag && !strcmp((const char *)y->tag, YAML_NULL_TAG))
        return 1;
    if (y->data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
        return 0;
    const char *v = (const char *)y->data.scalar.value;
    return !v[0] || !strcmp(v, "~") || !strcmp(v, "null") || !strcmp(v, "Null") || !strcmp(v, "NULL");
}

static cu_status fail_at(const cu_ydoc *d, const yaml_mark_t *m, const char *path, cu_error *err,
                         const char *fmt, ...) __attribute__((format(printf, 5, 6)));

static cu_status fail_at(const cu_ydoc *d, const yaml_mark_t *m, const char *path, cu_error *err,
                         const char *fmt, ...)
{
    char msg[CU_ERR_TEXT];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return cu_error_set(err, CU_EINPUT, d->file, (int)m->line + 1, (int)m->column + 1, path, "%s", msg);
}

/* ---- loading --------------------------------------------------------------------------- */

static void offset_to_position(const char *text, size_t len, size_t offset, int *line, int *col)
{
    *line = 1;
    *col = 1;
    for (size_t i = 0; i < offset && i < len; i++) {
        if (text[i] == '\n') {
            (*line)++;
            *col = 1;
        } else if (((unsigned char)text[i] & 0xC0) != 0x80) {
            (*col)++;
        }
    }
}

static cu_status parser_failure(const yaml_parser_t *p, const char *text, size_t len, const char *name,
                                cu_error *err)
{
    if (p->error == YAML_MEMORY_ERROR)
        return cu_error_set(err, CU_ENOMEM, name, 0, 0, "", "out of memory while reading YAML");
    int line, col;
    if (p->error == YAML_READER_ERROR) {
        offset_to_position(text, len, p->problem_offset, &line, &col);
        return cu_error_set(err, CU_EINPUT, name, line, col, "", "YAML syntax error: %s",
                            p->problem ? p->problem : "unreadable input");
    }
    line = (int)p->problem_mark.line + 1;
    col = (int)p->problem_mark.column + 1;
    if (p->context)
        return cu_error_set(err, CU_EINPUT, name, line, col, "",
                            "YAML syntax error: %s (%s at line %d, column %d)",
                            p->problem ? p->problem : "invalid YAML", p->context,
                            (int)p->context_mark.line + 1, (int)p->context_mark.column + 1);
    return cu_error_set(err, CU_EINPUT, name, line, col, "", "YAML syntax error: %s",
                        p->problem ? p->problem : "invalid YAML");
}

/* Duplicate keys, non-scalar keys, recursive aliases, depth; state: 0 new, 1 open, 2 done. */
static cu_status check_tree(const cu_ydoc *d, int id, const char *path, int depth, unsigned char *state,
                            cu_error *err)
{
    yaml_node_t *y = node_of(d, id);
    if (!y)
        return CU_OK;
    if (state[id] == 2)
        return CU_OK;
    if (state[id] == 1)
        return fail_at(d, &y->start_mark, path, err, "an alias refers to a node that contains it");
    if (depth > MAX_DEPTH)
        return fail_at(d, &y->start_mark, path, err, "nested deeper than %d levels", MAX_DEPTH);
    state[id] = 1;
    char child[CU_YPATH_MAX];
    if (y->type == YAML_MAPPING_NODE) {
        yaml_node_pair_t *pairs = y->data.mapping.pairs.start;
        size_t np = (size_t)(y->data.mapping.pairs.top - pairs);
        for (size_t i = 0; i < np; i++) {
            yaml_node_t *k = node_of(d, pairs[i].key);
            if (!k)
                continue;
            if (k->type != YAML_SCALAR_NODE)
                return fail_at(d, &k->start_mark, path, err, "mapping keys must be plain text, got %s",
                               k->type == YAML_MAPPING_NODE ? "a mapping" : "a sequence");
            const char *kt = (const char *)k->data.scalar.value;
            size_t kl = k->data.scalar.length;
            join_key(child, path, kt, kl);
            for (size_t j = 0; j < i; j++) {
                yaml_node_t *k2 = node_of(d, pairs[j].key);
                if (k2 && k2->type == YAML_SCALAR_NODE && k2->data.scalar.length == kl &&
                    !memcmp(k2->data.scalar.value, kt, kl))
                    return fail_at(d, &k->start_mark, child, err,
                                   "duplicate key '%.*s' (first given at line %d, column %d)",
                                   (int)(kl > 80 ? 80 : kl), kt, (int)k2->start_mark.line + 1,
                                   (int)k2->start_mark.column + 1);
            }
            cu_status st = check_tree(d, pairs[i].value, child, depth + 1, state, err);
            if (st)
                return st;
        }
    } else if (y->type == YAML_SEQUENCE_NODE) {
        yaml_node_item_t *items = y->data.sequence.items.start;
        size_t ni = (size_t)(y->data.sequence.items.top - items);
        for (size_t i = 0; i < ni; i++) {
            join_index(child, path, i);
            cu_status st = check_tree(d, items[i], child, depth + 1, state, err);
            if (st)
                return st;
        }
    }
    state[id] = 2;
    return CU_OK;
}

/* The nesting limit, enforced on the event stream before the document is built: libyaml's
 * scanner checks every open flow level on every token, so a document of 10^5 nested '[' costs
 * O(n^2) (tens of seconds) to load.  Stopping at the first event beyond MAX_DEPTH bounds the
 * work to O(MAX_DEPTH * tokens read).  Syntax errors are left to the loader, which reports
 * them the same way. */
static cu_status depth_scan(const char *text, size_t len, const char *name, cu_error *err)
{
    yaml_parser_t p;
    if (!yaml_parser_initialize(&p))
        return cu_error_set(err, CU_ENOMEM, name, 0, 0, "", "out of memory");
    yaml_parser_set_input_string(&p, (const unsigned char *)text, len);
    cu_status st = CU_OK;
    int depth = 0;
    for (;;) {
        yaml_event_t ev;
        if (!yaml_parser_parse(&p, &ev))
            break;
        yaml_event_type_t t = ev.type;
        if (t == YAML_SEQUENCE_START_EVENT || t == YAML_MAPPING_START_EVENT) {
            if (++depth > MAX_DEPTH)
                st = cu_error_set(err, CU_EINPUT, name, (int)ev.start_mark.line + 1, (int)ev.start_mark.column + 1, "",
                                  "nested deeper than %d levels", MAX_DEPTH);
        } else if (t == YAML_SEQUENCE_END_EVENT || t == YAML_MAPPING_END_EVENT) {
            depth--;
        }
        yaml_event_delete(&ev);
        if (st || t == YAML_STREAM_END_EVENT)
            break;
    }
    yaml_parser_delete(&p);
    return st;
}

cu_status cu_yaml_load_string(const char *text, size_t len, const char *name, cu_ydoc **out,
                              cu_error *err)
{
    *out = NULL;
    if (!name)
        name = "";
    cu_status dst = depth_scan(text, len, name, err);
    if (dst)
        return dst;
    cu_ydoc *d = calloc(1, sizeof *d);
    if (!d)
        return cu_error_set(err, CU_ENOMEM, name, 0, 0, "", "out of memory");
    snprintf(d->file, sizeof d->file, "%s", name);

    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser)) {
        free(d);
        return cu_error_set(err, CU_ENOMEM, name, 0, 0, "", "out of memory");
    }
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    if (!yaml_parser_load(&parser, &d->doc)) {
        cu_status st = parser_failure(&parser, text, len, name, err);
        yaml_parser_delete(&parser);
        free(d);
        return st;
    }
    yaml_node_t *root = yaml_document_get_root_node(&d->doc);
    if (!root) {
        yaml_document_delete(&d->doc);
        yaml_parser_delete(&parser);
        free(d);
        return cu_error_set(err, CU_EINPUT, name, 1, 1, "", "the file holds no YAML document (it is empty)");
    }
    /* A second document would be silently ignored by a reader that stops after the first. */
    yaml_document_t extra;
    if (!yaml_parser_load(&parser, &extra)) {
        cu_status st = parser_failure(&parser, text, len, name, err);
        yaml_document_delete(&d->doc);
        yaml_parser_delete(&parser);
        free(d);
        return st;
    }
    yaml_node_t *extra_root = yaml_document_get_root_node(&extra);
    if (extra_root) {
        cu_status st = fail_at(d, &extra.start_mark, "", err,
                               "a second YAML document starts here; a file holds exactly one");
        yaml_document_delete(&extra);
        yaml_document_delete(&d->doc);
        yaml_parser_delete(&parser);
        free(d);
        return st;
    }
    yaml_document_delete(&extra);
    yaml_parser_delete(&parser);

    size_t nn = (size_t)(d->doc.nodes.top - d->doc.nodes.start);
    unsigned char *state = calloc(nn + 1, 1);
    if (!state) {
        cu_yaml_free(d);
        return cu_error_set(err, CU_ENOMEM, name, 0, 0, "", "out of memory");
    }
    cu_status st = check_tree(d, 1, "", 0, state, err);
    free(state);
    if (st) {
        cu_yaml_free(d);
        return st;
    }
    *out = d;
    return CU_OK;
}

cu_status cu_yaml_load(const char *path, const cu_ynode *ref, cu_ydoc **out, cu_error *err)
{
    *out = NULL;
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    size_t len = 0, cap = 0;
    int e = 0;
    if (!f) {
        e = errno;
    } else {
        for (;;) {
            if (len + 4096 + 1 > cap) {
                size_t nc = cap ? cap * 2 : 16384;
                char *nb = realloc(buf, nc);
                if (!nb) {
                    free(buf);
                    fclose(f);
                    return cu_error_set(err, CU_ENOMEM, path, 0, 0, "", "out of memory");
                }
                buf = nb;
                cap = nc;
            }
            size_t got = fread(buf + len, 1, cap - len - 1, f);
            len += got;
            if (got == 0) {
                if (ferror(f))
                    e = errno ? errno : EIO;
                break;
            }
            if ((long)len > MAX_FILE_BYTES) {
                e = EFBIG;
                break;
            }
        }
        fclose(f);
    }
    if (e) {
        free(buf);
        if (ref && ref->doc)
            return cu_ynode_error(ref, err, "cannot read file '%s': %s", path, strerror(e));
        return cu_error_set(err, CU_EINPUT, path, 0, 0, "", "cannot read the file: %s", strerror(e));
    }
    buf[len] = '\0';
    cu_status st = cu_yaml_load_string(buf, len, path, out, err);
    free(buf);
    return st;
}

void cu_yaml_free(cu_ydoc *d)
{
    if (!d)
        return;
    yaml_document_delete(&d->doc);
    free(d);
}

const char *cu_yaml_file(const cu_ydoc *d)
{
    return d ? d->file : "";
}

cu_ynode cu_yaml_root(const cu_ydoc *d)
{
    return make_handle(d, node_of(d, 1) ? 1 : 0, "");
}

int cu_yaml_resolve_path(const char *base_file, const char *rel, char *out, size_t size)
{
    int n;
    const char *slash = base_file ? strrchr(base_file, '/') : NULL;
    if (rel[0] == '/' || !slash)
        n = snprintf(out, size, "%s", rel);
    else
        n = snprintf(out, size, "%.*s/%s", (int)(slash - base_file), base_file, rel);
    return (n < 0 || (size_t)n >= size) ? -1 : 0;
}

/* ---- nodes ----------------------------------------------------------------------------- */

cu_ykind cu_ynode_kind(const cu_ynode *n)
{
    yaml_node_t *y = hnode(n);
    if (!y)
        return CU_YABSENT;
    switch (y->type) {
    case YAML_SCALAR_NODE:
        return scalar_is_null(y) ? CU_YNULL : CU_YSCALAR;
    case YAML_SEQUENCE_NODE:
        return CU_YSEQUENCE;
    case YAML_MAPPING_NODE:
        return CU_YMAPPING;
    default:
        return CU_YABSENT;
    }
}

int cu_ynode_present(const cu_ynode *n)
{
    cu_ykind k = cu_ynode_kind(n);
    return k != CU_YABSENT && k != CU_YNULL;
}

void cu_ynode_describe(const cu_ynode *n, char *buf, size_t size)
{
    switch (cu_ynode_kind(n)) {
    case CU_YABSENT:
        snprintf(buf, size, "nothing");
        break;
    case CU_YNULL:
        snprintf(buf, size, "an empty value");
        break;
    case CU_YSEQUENCE:
        snprintf(buf, size, "a sequence");
        break;
    case CU_YMAPPING:
        snprintf(buf, size, "a mapping");
        break;
    case CU_YSCALAR: {
        const char *t = cu_ynode_text(n);
        if (strlen(t) > 60)
            snprintf(buf, size, "'%.57s...'", t);
        else
            snprintf(buf, size, "'%s'", t);
        break;
    }
    }
}

const char *cu_ynode_text(const cu_ynode *n)
{
    yaml_node_t *y = hnode(n);
    if (!y || y->type != YAML_SCALAR_NODE)
        return NULL;
    return (const char *)y->data.scalar.value;
}

cu_status cu_ynode_error(const cu_ynode *n, cu_error *err, const char *fmt, ...)
{
    char msg[CU_ERR_TEXT];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return cu_error_set(err, CU_EINPUT, n->doc ? n->doc->file : "", n->line, n->column, n->path, "%s",
                        msg);
}

static const char *kind_name(cu_ykind k)
{
    switch (k) {
    case CU_YMAPPING:
        return "a mapping";
    case CU_YSEQUENCE:
        return "a sequence";
    case CU_YSCALAR:
        return "a single value";
    case CU_YNULL:
        return "an empty value";
    default:
        return "nothing";
    }
}

cu_status cu_ynode_expect(const cu_ynode *n, cu_ykind kind, cu_error *err)
{
    if (cu_ynode_kind(n) == kind)
        return CU_OK;
    char got[96];
    cu_ynode_describe(n, got, sizeof got);
    return cu_ynode_error(n, err, "expected %s, got %s", kind_name(kind), got);
}

/* ---- mappings -------------------------------------------------------------------------- */

static yaml_node_pair_t *pairs_of(const cu_ynode *map, size_t *np)
{
    yaml_node_t *y = hnode(map);
    if (!y || y->type != YAML_MAPPING_NODE) {
        *np = 0;
        return NULL;
    }
    *np = (size_t)(y->data.mapping.pairs.top - y->data.mapping.pairs.start);
    return y->data.mapping.pairs.start;
}

size_t cu_ymap_size(const cu_ynode *map)
{
    size_t np;
    pairs_of(map, &np);
    return np;
}

/* The key (want_value 0) or the value of the i-th pair, its path that of the key; a null handle past the end. */
static cu_ynode pair_node(const cu_ynode *map, size_t i, int want_value)
{
    size_t np;
    yaml_node_pair_t *p = pairs_of(map, &np);
    if (i >= np)
        return make_handle(map->doc, 0, map->path);
    yaml_node_t *k = node_of(map->doc, p[i].key);
    char path[CU_YPATH_MAX];
    join_key(path, map->path, (const char *)k->data.scalar.value, k->data.scalar.length);
    return make_handle(map->doc, want_value ? p[i].value : p[i].key, path);
}

cu_ynode cu_ymap_key(const cu_ynode *map, size_t i) { return pair_node(map, i, 0); }

cu_ynode cu_ymap_value(const cu_ynode *map, size_t i) { return pair_node(map, i, 1); }

cu_ynode cu_ymap_find(const cu_ynode *map, const char *key)
{
    char path[CU_YPATH_MAX];
    join_key(path, map->path, key, strlen(key));
    size_t np, kl = strlen(key);
    yaml_node_pair_t *p = pairs_of(map, &np);
    for (size_t i = 0; i < np; i++) {
        yaml_node_t *k = node_of(map->doc, p[i].key);
        if (k && k->type == YAML_SCALAR_NODE && k->data.scalar.length == kl &&
            !memcmp(k->data.scalar.value, key, kl))
            return make_handle(map->doc, p[i].value, path);
    }
    cu_ynode h = make_handle(map->doc, 0, path);
    h.line = map->line;
    h.column = map->column;
    return h;
}

/* Child lookup shared by every by-key getter; expect describes the value for messages. */
static cu_status get_child(const cu_ynode *map, const char *key, cu_yneed need, cu_ynode *out,
                           const char *expect, cu_error *err)
{
    cu_ykind mk = cu_ynode_kind(map);
    if (mk != CU_YABSENT && mk != CU_YMAPPING && mk != CU_YNULL) {
        char got[96];
        cu_ynode_describe(map, got, sizeof got);
        return cu_ynode_error(map, err, "expected a mapping (with the key '%s'), got %s", key, got);
    }
    *out = cu_ymap_find(map, key);
    if (need == CU_REQUIRED) {
        cu_ykind k = cu_ynode_kind(out);
        if (k == CU_YABSENT) {
            if (expect)
                return cu_ynode_error(out, err, "missing required key '%s' (expected %s)", key, expect);
            return cu_ynode_error(out, err, "missing required key '%s'", key);
        }
        if (k == CU_YNULL) {
            if (expect)
                return cu_ynode_error(out, err, "the required key '%s' has no value (expected %s)", key,
                                      expect);
            return cu_ynode_error(out, err, "the required key '%s' has no value", key);
        }
    }
    return CU_OK;
}

cu_status cu_ymap_get(const cu_ynode *map, const char *key, cu_yneed need, cu_ynode *out, cu_error *err)
{
    return get_child(map, key, need, out, NULL, err);
}

static void list_names(const char *const *names, char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int i = 0; names[i] && n < size; i++) {
        int w = snprintf(buf + n, size - n, "%s%s", i ? ", " : "", names[i]);
        if (w < 0)
            break;
        n += (size_t)w;
    }
}

cu_status cu_ymap_check_keys(const cu_ynode *map, const char *const *allowed, cu_error *err)
{
    size_t np;
    yaml_node_pair_t *p = pairs_of(map, &np);
    for (size_t i = 0; i < np; i++) {
        yaml_node_t *k = node_of(map->doc, p[i].key);
        const char *kt = (const char *)k->data.scalar.value;
        int ok = 0;
        for (int j = 0; allowed[j]; j++)
            if (strlen(allowed[j]) == k->data.scalar.length && !memcmp(allowed[j], kt, k->data.scalar.length))
                ok = 1;
        if (!ok) {
            char list[400];
            list_names(allowed, list, sizeof list);
            cu_ynode kh = cu_ymap_key(map, i);
            return cu_ynode_error(&kh, err, "unknown key '%.80s' (allowed here: %s)", kt, list);
        }
    }
    return CU_OK;
}

cu_status cu_ymap_one_of(const cu_ynode *map, const char *const *keys, cu_yneed need, int *which,
                         cu_error *err)
{
    char list[400];
    list_names(keys, list, sizeof list);
    cu_ykind mk = cu_ynode_kind(map);
    if (mk != CU_YABSENT && mk != CU_YMAPPING && mk != CU_YNULL) {
        char got[96];
        cu_ynode_describe(map, got, sizeof got);
        return cu_ynode_error(map, err, "expected a mapping with one of the keys %s, got %s", list, got);
    }
    *which = -1;
    for (int j = 0; keys[j]; j++) {
        cu_ynode c = cu_ymap_find(map, keys[j]);
        if (!cu_ynode_present(&c))
            continue;
        if (*which >= 0) {
            cu_ynode first = cu_ymap_find(map, keys[*which]);
            /* Point at the later of the two so the message reads in file order. */
            cu_ynode *at = (first.line > c.line || (first.line == c.line && first.column > c.column)) ? &first : &c;
            return cu_ynode_error(at, err, "give only one of %s (both '%s' and '%s' are given)", list,
                                  keys[*which], keys[j]);
        }
        *which = j;
    }
    if (*which < 0 && need == CU_REQUIRED)
        return cu_ynode_error(map, err, "expected exactly one of the keys %s, got none", list);
    return CU_OK;
}

/* ---- sequences ------------------------------------------------------------------------- */

size_t cu_yseq_size(const cu_ynode *seq)
{
    yaml_node_t *y = hnode(seq);
    if (!y || y->type != YAML_SEQUENCE_NODE)
        return 0;
    return (size_t)(y->data.sequence.items.top - y->data.sequence.items.start);
}

cu_ynode cu_yseq_item(const cu_ynode *seq, size_t i)
{
    char path[CU_YPATH_MAX];
    join_index(path, seq->path, i);
    if (i >= cu_yseq_size(seq)) {
        cu_ynode h = make_handle(seq->doc, 0, path);
        h.line = seq->line;
        h.column = seq->column;
        return h;
    }
    yaml_node_t *y = hnode(seq);
    return make_handle(seq->doc, y->data.sequence.items.start[i], path);
}

/* ---- typed values ---------------------------------------------------------------------- */

static int in_range(double v, cu_yrange r)
{
    if (r.flags & CU_MIN_EXCL ? !(v > r.min) : !(v >= r.min))
        return 0;
    if (r.flags & CU_MAX_EXCL ? !(v < r.max) : !(v <= r.max))
        return 0;
    return 1;
}

static void describe_range(cu_yrange r, char *buf, size_t size)
{
    int lo = isfinite(r.min), hi = isfinite(r.max);
    if (lo && hi)
        snprintf(buf, size, "in %c%.6g, %.6g%c", r.flags & CU_MIN_EXCL ? '(' : '[', r.min, r.max,
                 r.flags & CU_MAX_EXCL ? ')' : ']');
    else if (lo)
        snprintf(buf, size, "%s %.6g", r.flags & CU_MIN_EXCL ? ">" : ">=", r.min);
    else if (hi)
        snprintf(buf, size, "%s %.6g", r.flags & CU_MAX_EXCL ? "<" : "<=", r.max);
    else
        buf[0] = '\0';
}

static cu_status expect_scalar(const cu_ynode *n, const char *what, cu_error *err)
{
    if (cu_ynode_kind(n) == CU_YSCALAR)
        return CU_OK;
    char got[96];
    cu_ynode_describe(n, got, sizeof got);
    return cu_ynode_error(n, err, "expected %s, got %s", what, got);
}

cu_status cu_ynode_quantity(const cu_ynode *n, cu_dim dim, cu_yrange range, double *out, cu_error *err)
{
    char want[96];
    cu_dim_describe(dim, want, sizeof want);
    cu_status st = expect_scalar(n, want, err);
    if (st)
        return st;
    char msg[CU_ERR_TEXT];
    double v;
    if (cu_units_parse(cu_ynode_text(n), dim, &v, msg, sizeof msg))
        return cu_ynode_error(n, err, "%s", msg);
    if (!in_range(v, range)) {
        char rs[96], got[96];
        describe_range(range, rs, sizeof rs);
        cu_ynode_describe(n, got, sizeof got);
        char unit[48];
        cu_dim_unit(dim, unit, sizeof unit);
        double raw;
        cu_dim found;
        if (unit[0] && !dim.accel_g &&
            cu_units_parse_any(cu_ynode_text(n), &raw, &found, msg, sizeof msg) == CU_OK &&
            cu_dim_equal(found, CU_DIM_NONE))
            return cu_ynode_error(n, err, "expected %s %s, got %s (a plain number is in %s)", want, rs,
                                  got, unit);
        return cu_ynode_error(n, err, "expected %s %s, got %s", want, rs, got);
    }
    *out = v;
    return CU_OK;
}

cu_status cu_ynode_number(const cu_ynode *n, cu_yrange range, double *out, cu_error *err)
{
    return cu_ynode_quantity(n, CU_DIM_NONE, range, out, err);
}

cu_status cu_ynode_int(const cu_ynode *n, long min, long max, long *out, cu_error *err)
{
    char want[96];
    if (min > LONG_MIN && max < LONG_MAX)
        snprintf(want, sizeof want, "an integer in [%ld, %ld]", min, max);
    else if (min > LONG_MIN)
        snprintf(want, sizeof want, "an integer >= %ld", min);
    else if (max < LONG_MAX)
        snprintf(want, sizeof want, "an integer <= %ld", max);
    else
        snprintf(want, sizeof want, "an integer");
    cu_status st = expect_scalar(n, want, err);
    if (st)
        return st;
    const char *t = cu_ynode_text(n);
    char *end;
    errno = 0;
    long v = strtol(t, &end, 10);
    int bad = end == t || errno == ERANGE || t[0] == ' ' || t[0] == '\t';
    while (!bad && (*end == ' ' || *end == '\t'))
        end++;
    if (bad || *end || v < min || v > max) {
        char got[96];
        cu_ynode_describe(n, got, sizeof got);
        return cu_ynode_error(n, err, "expected %s, got %s", want, got);
    }
    *out = v;
    return CU_OK;
}

cu_status cu_ynode_bool(const cu_ynode *n, int *out, cu_error *err)
{
    cu_status st = expect_scalar(n, "true or false", err);
    if (st)
        return st;
    yaml_node_t *y = hnode(n);
    const char *t = cu_ynode_text(n);
    if (y->data.scalar.style == YAML_PLAIN_SCALAR_STYLE) {
        if (!strcmp(t, "true") || !strcmp(t, "True") || !strcmp(t, "TRUE")) {
            *out = 1;
            return CU_OK;
        }
        if (!strcmp(t, "false") || !strcmp(t, "False") || !strcmp(t, "FALSE")) {
            *out = 0;
            return CU_OK;
        }
    }
    char got[96];
    cu_ynode_describe(n, got, sizeof got);
    return cu_ynode_error(n, err, "expected true or false, got %s", got);
}

cu_status cu_ynode_string(const cu_ynode *n, char *buf, size_t size, cu_error *err)
{
    cu_status st = expect_scalar(n, "a text", err);
    if (st)
        return st;
    yaml_node_t *y = hnode(n);
    const char *t = cu_ynode_text(n);
    if (strlen(t) != y->data.scalar.length)
        return cu_ynode_error(n, err, "expected a text without NUL characters");
    if (y->data.scalar.length >= size)
        return cu_ynode_error(n, err, "expected a text of at most %zu characters, got %zu", size - 1,
                              y->data.scalar.length);
    memcpy(buf, t, y->data.scalar.length + 1);
    return CU_OK;
}

cu_status cu_ynode_enum(const cu_ynode *n, const char *const *names, int *out, cu_error *err)
{
    char list[400], want[440];
    list_names(names, list, sizeof list);
    snprintf(want, sizeof want, "one of %s", list);
    cu_status st = expect_scalar(n, want, err);
    if (st)
        return st;
    const char *t = cu_ynode_text(n);
    for (int i = 0; names[i]; i++)
        if (!strcmp(names[i], t)) {
            *out = i;
            return CU_OK;
        }
    char got[96];
    cu_ynode_describe(n, got, sizeof got);
    return cu_ynode_error(n, err, "expected %s, got %s", want, got);
}

/* ---- by key ---------------------------------------------------------------------------- */

cu_status cu_ymap_quantity(const cu_ynode *map, const char *key, cu_yneed need, cu_dim dim,
                           cu_yrange range, double *out, cu_error *err)
{
    char want[96];
    cu_dim_describe(dim, want, sizeof want);
    cu_ynode c;
    cu_status st = get_child(map, key, need, &c, want, err);
    if (st || !cu_ynode_present(&c))
        return st;
    return cu_ynode_quantity(&c, dim, range, out, err);
}

cu_status cu_ymap_number(const cu_ynode *map, const char *key, cu_yneed need, cu_yrange range,
                         double *out, cu_error *err)
{
    return cu_ymap_quantity(map, key, need, CU_DIM_NONE, range, out, err);
}

cu_status cu_ymap_int(const cu_ynode *map, const char *key, cu_yneed need, long min, long max,
                      long *out, cu_error *err)
{
    cu_ynode c;
    cu_status st = get_child(map, key, need, &c, "an integer", err);
    if (st || !cu_ynode_present(&c))
        return st;
    return cu_ynode_int(&c, min, max, out, err);
}

cu_status cu_ymap_bool(const cu_ynode *map, const char *key, cu_yneed need, int *out, cu_error *err)
{
    cu_ynode c;
    cu_status st = get_child(map, key, need, &c, "true or false", err);
    if (st || !cu_ynode_present(&c))
        return st;
    return cu_ynode_bool(&c, out, err);
}

cu_status cu_ymap_string(const cu_ynode *map, const char *key, cu_yneed need, char *buf, size_t size,
                         cu_error *err)
{
    cu_ynode c;
    cu_status st = get_child(map, key, need, &c, "a text", err);
    if (st || !cu_ynode_present(&c))
        return st;
    return cu_ynode_string(&c, buf, size, err);
}

cu_status cu_ymap_enum(const cu_ynode *map, const char *key, cu_yneed need, const char *const *names,
                       int *out, cu_error *err)
{
    char list[400], want[440];
    list_names(names, list, sizeof list);
    snprintf(want, sizeof want, "one of %s", list);
    cu_ynode c;
    cu_status st = get_child(map, key, need, &c, want, err);
    if (st || !cu_ynode_present(&c))
        return st;
    return cu_ynode_enum(&c, names, out, err);
}
