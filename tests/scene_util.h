/* scene_util.h -- loading a scene file in a test: a failure is a test failure with the reason. */
#ifndef SCENE_UTIL_H
#define SCENE_UTIL_H

#include "config.h"
#include "tst.h"

static inline int tst_load_scene(const char *path, cu_scene *s)
{
    cu_error e;
    cu_error_clear(&e);
    if (cu_scene_load(path, s, &e) != CU_OK) {
        tst_fail(__FILE__, __LINE__, "cannot load %s: %s", path, e.message);
        return -1;
    }
    return 0;
}

#endif
