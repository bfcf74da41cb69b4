/* yamlio.h -- reading YAML input files with positions, field paths and typed values.
 *
 * A file is loaded whole with libyaml's document API (cu_yaml_load); the result is walked
 * through cu_ynode handles.  A handle is a small plain value: the document, the libyaml node,
 * its 1-based line and column, and its dotted field path ("scene.impactor.mass",
 * "cushion.chambers[1].height"; sequence indices are 0-based).  Looking up a key that is not
 * there gives an *absent* handle that keeps the path it would have had and the position of the
 * mapping that lacks it, so an error about a missing key still points somewhere useful.
 *
 * Every failing call returns CU_EINPUT (CU_ENOMEM when memory runs out) and fills the
 * cu_error with the file, line, column and field path of the offending node and a message that
 * says what was expected and what was found.
 *
 * Rules applied on load, for every file: exactly one YAML document, not empty; mapping keys are
 * scalars and unique within their mapping; no recursive aliases; nesting at most 200 deep.
 * A null value (`key:`, `key: ~`, `key: null`) counts as absent for optional keys and is an
 * error for required ones.  A document stays valid until cu_yaml_free; handles point into it.
 */
#ifndef CU_YAMLIO_H
#define CU_YAMLIO_H

#include <math.h>
#include <stddef.h>

#include "error.h"
#include "units.h"

#define CU_YPATH_MAX 256

typedef struct cu_ydoc cu_ydoc;

typedef struct {
    const cu_ydoc *doc;
    int id;          /* libyaml node index; 0 when absent */
    int line, column;
    char path[CU_YPATH_MAX];
} cu_ynode;

typedef enum { CU_YABSENT = 0, CU_YNULL, CU_YSCALAR, CU_YSEQUENCE, CU_YMAPPING } cu_ykind;

typedef enum { CU_OPTIONAL = 0, CU_REQUIRED = 1 } cu_yneed;

/* Bounds for numeric getters, in SI (or g).  Use -INFINITY / INFINITY for no bound. */
typedef struct {
    double min, max;
    int flags;
} cu_yrange;
#define CU_MIN_EXCL 1
#define CU_MAX_EXCL 2
#define CU_RANGE(lo, hi, fl) ((cu_yrange){(lo), (hi), (fl)})
#define CU_ANY CU_RANGE(-INFINITY, INFINITY, 0)
#define CU_POSITIVE CU_RANGE(0.0, INFINITY, CU_MIN_EXCL)
#define CU_NONNEG CU_RANGE(0.0, INFINITY, 0)
#define CU_UNIT_INTERVAL CU_RANGE(0.0, 1.0, 0)

/* ---- documents ------------------------------------------------------------------------- */

/* Load path.  ref (may be NULL) is the node of another file that names this one: a file that
 * cannot be read is then reported at ref (its file, line, column and field), otherwise at path
 * itself with line 0.  Syntax errors are reported at libyaml's problem position in path. */
cu_status cu_yaml_load(const char *path, const cu_ynode *ref, cu_ydoc **doc, cu_error *err);

/* Load YAML text held in memory; name is used as the file name in messages. */
cu_status cu_yaml_load_string(const char *text, size_t len, const char *name, cu_ydoc **doc,
                              cu_error *err);

void cu_yaml_free(cu_ydoc *doc); /* NULL is allowed */

const char *cu_yaml_file(const cu_ydoc *doc);

/* The root node, with the empty path (its children's paths are then "key"). */
cu_ynode cu_yaml_root(const cu_ydoc *doc);

/* rel relative to the directory of base_file (absolute rel is kept). 0 ok, -1 too long. */
int cu_yaml_resolve_path(const char *base_file, const char *rel, char *out, size_t size);

/* ---- nodes ----------------------------------------------------------------------------- */

cu_ykind cu_ynode_kind(const cu_ynode *n);
int cu_ynode_present(const cu_ynode *n); /* present and not null */
/* "a mapping", "a sequence", "'text'" (scalar, shortened), "an empty value", "nothing". */
void cu_ynode_describe(const cu_ynode *n, char *buf, size_t size);
/* Text of a scalar; NULL for anything else. */
const char *cu_ynode_text(const cu_ynode *n);

/* Report an error at n (CU_EINPUT): its file, line, column and path; message printf-style. */
cu_status cu_ynode_error(const cu_ynode *n, cu_error *err, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* CU_EINPUT unless n has this kind ("expected a mapping, got a sequence"). */
cu_status cu_ynode_expect(const cu_ynode *n, cu_ykind kind, cu_error *err);

/* ---- mappings -------------------------------------------------------------------------- */

/* Entries of a mapping in file order (0 for anything but a mapping). */
size_t cu_ymap_size(const cu_ynode *map);
cu_ynode cu_ymap_key(const cu_ynode *map, size_t i);   /* the key's own node */
cu_ynode cu_ymap_value(const cu_ynode *map, size_t i); /* path: map path + key */

/* Child by key; absent handle (path and position as described above) when not there.
 * An absent map has no children. */
cu_ynode cu_ymap_find(const cu_ynode *map, const char *key);

/* Child by key.  map must be a mapping or absent (= empty).  CU_REQUIRED: a missing or null
 * key is an error at the mapping. */
cu_status cu_ymap_get(const cu_ynode *map, const char *key, cu_yneed need, cu_ynode *out,
                      cu_error *err);

/* Every key of map must be in allowed (NULL-terminated); otherwise an error at the first
 * unknown key that lists the allowed ones.  An absent map passes. */
cu_status cu_ymap_check_keys(const cu_ynode *map, const char *const *allowed, cu_error *err);

/* Exactly one of keys (NULL-terminated) must be present (non-null): *which gets its index.
 * With CU_OPTIONAL none at all is fine too (*which = -1). Two or more is always an error. */
cu_status cu_ymap_one_of(const cu_ynode *map, const char *const *keys, cu_yneed need, int *which,
                         cu_error *err);

/* ---- sequences ------------------------------------------------------------------------- */

size_t cu_yseq_size(const cu_ynode *seq); /* 0 for anything but a sequence */
cu_ynode cu_yseq_item(const cu_ynode *seq, size_t i); /* path: seq path + "[i]" */

/* ---- typed values of a node ------------------------------------------------------------ */

/* A physical value of dimension dim ("150 kg" or a plain SI number), within range. */
cu_status cu_ynode_quantity(const cu_ynode *n, cu_dim dim, cu_yrange range, double *out,
                            cu_error *err);
/* A dimensionless number (a plain number, or with "%"), within range. */
cu_status cu_ynode_number(const cu_ynode *n, cu_yrange range, double *out, cu_error *err);
/* An integer in [min, max], written without a fraction or unit. */
cu_status cu_ynode_int(const cu_ynode *n, long min, long max, long *out, cu_error *err);
/* true/false (also True/TRUE/False/FALSE), unquoted. */
cu_status cu_ynode_bool(const cu_ynode *n, int *out, cu_error *err);
/* Any scalar as text; CU_EINPUT when it does not fit in size bytes or holds a NUL. */
cu_status cu_ynode_string(const cu_ynode *n, char *buf, size_t size, cu_error *err);
/* One of names (NULL-terminated), case-sensitive: *out gets its index. */
cu_status cu_ynode_enum(const cu_ynode *n, const char *const *names, int *out, cu_error *err);

/* ---- the same, by key in a mapping ----------------------------------------------------- */
/* CU_OPTIONAL: an absent or null key leaves *out unchanged (set the default first) and returns
 * CU_OK.  CU_REQUIRED: an error at the mapping that names the key and what was expected. */

cu_status cu_ymap_quantity(const cu_ynode *map, const char *key, cu_yneed need, cu_dim dim,
                           cu_yrange range, double *out, cu_error *err);
cu_status cu_ymap_number(const cu_ynode *map, const char *key, cu_yneed need, cu_yrange range,
                         double *out, cu_error *err);
cu_status cu_ymap_int(const cu_ynode *map, const char *key, cu_yneed need, long min, long max,
                      long *out, cu_error *err);
cu_status cu_ymap_bool(const cu_ynode *map, const char *key, cu_yneed need, int *out, cu_error *err);
cu_status cu_ymap_string(const cu_ynode *map, const char *key, cu_yneed need, char *buf, size_t size,
                         cu_error *err);
cu_status cu_ymap_enum(const cu_ynode *map, const char *key, cu_yneed need,
                       const char *const *names, int *out, cu_error *err);

#endif
