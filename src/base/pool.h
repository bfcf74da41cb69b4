/* pool.h -- run n independent tasks on a few threads.
 *
 * Every thread gets its own workspace (init/fini), takes the next task index from a shared
 * counter and runs it; results go wherever the task writes them (by index), so they do not
 * depend on the number of threads.  The calling thread works too.
 */
#ifndef CU_POOL_H
#define CU_POOL_H

#include <stddef.h>

#include "error.h"

typedef struct {
    /* a thread's workspace; NULL is a valid workspace unless fail is set (*fail = 1) */
    void *(*init)(void *ctx, int *fail);
    /* task i with the thread's workspace; a nonzero return stops the pool (no new tasks) */
    int (*run)(void *ctx, void *ws, size_t i);
    void (*fini)(void *ctx, void *ws); /* may be NULL */
} cu_pool_fns;

/* Run tasks 0..n-1 on up to jobs threads (>= 1; fewer when the system gives fewer).  Returns the
 * number of threads used in *used (may be NULL).  CU_ENOMEM when a workspace could not be made
 * on the calling thread, CU_EINTERNAL when a task stopped the pool (err says which). */
cu_status cu_pool_run(size_t n, int jobs, const cu_pool_fns *fns, void *ctx, int *used, cu_error *err);

#endif
