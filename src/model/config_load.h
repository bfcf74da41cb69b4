/* config_load.h -- building config.h's structs from YAML nodes (the loaders behind
 * cu_scene_load and cu_cushion_load), for files that embed or reference cushions and scenes:
 * certification cases, standards, adaptation tables.
 *
 * Each *_from_node call reads one mapping (its keys are documented in docs/input.md), rejects
 * unknown keys, validates every value and reports problems as CU_EINPUT at the offending node.
 * Calls documented as "overriding" change only the fields whose keys are present, so the
 * caller sets defaults (or a base configuration) first.
 */
#ifndef CU_CONFIG_LOAD_H
#define CU_CONFIG_LOAD_H

#include <stddef.h>

#include "config.h"
#include "yamlio.h"

/* Where the impactor lands, as written; resolved against a cushion by cu_position_resolve.
 * x runs along the width (+x = right), y along the length (+y = back). */
typedef enum { CU_POS_CENTRE = 0, CU_POS_OFFSET, CU_POS_FROM_WALL, CU_POS_XY } cu_pos_kind;
typedef enum { CU_SIDE_RIGHT = 0, CU_SIDE_LEFT, CU_SIDE_FRONT, CU_SIDE_BACK } cu_side;

typedef struct {
    cu_pos_kind kind;
    cu_side side;      /* OFFSET: direction from the centre; FROM_WALL: the wall */
    double distance_m; /* OFFSET: from the centre; FROM_WALL: from that wall; >= 0 */
    double x_m, y_m;   /* XY: relative to the centre */
} cu_position;

/* "right", "left", "front", "back". */
const char *cu_side_name(cu_side s);

/* The cushion mapping (the value of a `cushion:` key). */
cu_status cu_cushion_from_node(const cu_ynode *node, cu_cushion *cushion, cu_error *err);

/* Overriding: an `ambient:` mapping (absent or null: nothing changes). */
cu_status cu_ambient_from_node(const cu_ynode *node, cu_ambient *amb, cu_error *err);

/* Overriding: a `solver:` mapping (absent or null: nothing changes). */
cu_status cu_solver_from_node(const cu_ynode *node, cu_solver_opts *opts, cu_error *err);

/* An `impactor:` mapping: {shape: sphere, mass, radius} or {shape: plate, mass, width, length}. */
cu_status cu_impactor_from_node(const cu_ynode *node, cu_impactor *imp, cu_error *err);

/* A `position:` value: absent/null or `centre`/`center`, {offset, direction}, {from_wall, wall}
 * or {x, y}. */
cu_status cu_position_from_node(const cu_ynode *node, cu_position *pos, cu_error *err);

/* The impact point on this cushion, relative to the centre.  0 when it lies on the landing
 * area (|x| <= width/2, |y| <= length/2), -1 when not (x, y are filled either way). */
int cu_position_resolve(const cu_position *pos, const cu_cushion *c, double *x_m, double *y_m);

/* "centre", "25 cm right of centre", "25 cm from the right wall", "x = 0.1 m, y = -0.2 m". */
void cu_position_describe(const cu_position *pos, char *buf, size_t size);

/* The value of a `cushion:` key: a file path (relative to base_dir; base_dir NULL = the
 * directory of the node's own file) or an inline cushion mapping.  For a file, *file_amb (when
 * not NULL) is overridden by the file's `ambient:` keys and path_out gets the resolved path;
 * for an inline mapping both are left alone and path_out gets "".  A file that cannot be read
 * is reported at node. */
cu_status cu_cushion_ref_from_node(const cu_ynode *node, const char *base_dir, cu_cushion *cushion,
                                   cu_ambient *file_amb, char *path_out, size_t path_size,
                                   cu_error *err);

/* The scene mapping (the value of a `scene:` key).  base_dir as for cu_cushion_ref_from_node.
 * scene->path gets the node's file. */
cu_status cu_scene_from_node(const cu_ynode *node, const char *base_dir, cu_scene *scene, cu_error *err);

/* The `vents:` key of a scene-like mapping: {area: A} within the cushion's [min, max] or
 * {opening: f} in [0, 1] of that range; optional when min == max.  opening (may be NULL) gets f,
 * or NaN when an area was given. */
cu_status cu_vent_setting_from_node(const cu_ynode *parent, const cu_cushion *c, double *area_m2, double *opening,
                                    cu_error *err);

#endif
