/* pool.c -- see pool.h. */
#include "pool.h"

#include <pthread.h>

typedef struct {
    size_t n, next;
    const cu_pool_fns *fns;
    void *ctx;
    pthread_mutex_t mu;
    int stop, no_ws;
    size_t failed_task;
} pool;

static void *worker(void *arg)
{
    pool *p = arg;
    int fail = 0;
    void *ws = p->fns->init ? p->fns->init(p->ctx, &fail) : NULL;
    if (fail) {
        pthread_mutex_lock(&p->mu);
        p->no_ws++;
        pthread_mutex_unlock(&p->mu);
        return NULL; /* the other threads take its share */
    }
    for (;;) {
        pthread_mutex_lock(&p->mu);
        size_t i = p->next++;
        int stop = p->stop;
        pthread_mutex_unlock(&p->mu);
        if (stop || i >= p->n)
            break;
        if (p->fns->run(p->ctx, ws, i)) {
            pthread_mutex_lock(&p->mu);
            if (!p->stop)
                p->failed_task = i;
            p->stop = 1;
            pthread_mutex_unlock(&p->mu);
            break;
        }
    }
    if (p->fns->fini)
        p->fns->fini(p->ctx, ws);
    return NULL;
}

cu_status cu_pool_run(size_t n, int jobs, const cu_pool_fns *fns, void *ctx, int *used, cu_error *err)
{
    if (jobs < 1)
        jobs = 1;
    if ((size_t)jobs > n)
        jobs = n ? (int)n : 1;
    if (jobs > 256)
        jobs = 256;
    pool p = {.n = n, .fns = fns, .ctx = ctx};
    if (pthread_mutex_init(&p.mu, NULL))
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "cannot create a mutex");
    pthread_t tid[256];
    int started = 0;
    for (int t = 1; t < jobs; t++) {
        if (pthread_create(&tid[started], NULL, worker, &p))
            break; /* fewer threads: the others (and this one) take the rest */
        started++;
    }
    worker(&p);
    for (int t = 0; t < started; t++)
        pthread_join(tid[t], NULL);
    pthread_mutex_destroy(&p.mu);
    if (used)
        *used = started + 1;
    if (p.no_ws == started + 1)
        return cu_error_set(err, CU_ENOMEM, NULL, 0, 0, NULL, "out of memory (no thread could make its workspace)");
    if (p.stop)
        return cu_error_set(err, CU_EINTERNAL, NULL, 0, 0, NULL, "task %zu of %zu stopped the run", p.failed_task, n);
    return CU_OK;
}
