/* adapt_memo.c -- see adapt_memo.h.  An open-addressing hash table under one lock; a condition
 * variable wakes the tasks that wait for a key being computed. */
#include "adapt_memo.h"

#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { EMPTY = 0, PENDING, DONE, DROPPED };

typedef struct {
    uint64_t k[4];
    int state;
    long cost;
} slot;

struct cu_adapt_memo {
    pthread_mutex_t mu;
    pthread_cond_t cv;
    size_t value_size;
    slot *s;
    unsigned char *val; /* cap * value_size, slot i's value at i * value_size */
    size_t cap, used;   /* used: slots not EMPTY (dropped ones too: they stay in the probe chains) */
    long cost;
    double wait_s; /* time the tasks spent waiting for a run another thread was making */
};

cu_adapt_memo *cu_adapt_memo_alloc(size_t value_size)
{
    cu_adapt_memo *m = calloc(1, sizeof *m);
    if (!m)
        return NULL;
    if (pthread_mutex_init(&m->mu, NULL)) {
        free(m);
        return NULL;
    }
    if (pthread_cond_init(&m->cv, NULL)) {
        pthread_mutex_destroy(&m->mu);
        free(m);
        return NULL;
    }
    m->value_size = value_size;
    return m;
}

void cu_adapt_memo_free(cu_adapt_memo *m)
{
    if (!m)
        return;
    pthread_cond_destroy(&m->cv);
    pthread_mutex_destroy(&m->mu);
    free(m->s);
    free(m->val);
    free(m);
}

static void key_bits(const double key[4], uint64_t k[4])
{
    memcpy(k, key, 4 * sizeof *k);
}

static size_t hash(const uint64_t k[4])
{
    uint64_t h = 0x9e3779b97f4a7c15u;
    for (int i = 0; i < 4; i++) {
        h ^= k[i] + 0x9e3779b97f4a7c15u + (h << 6) + (h >> 2);
        h *= 0xbf58476d1ce4e5b9u;
        h ^= h >> 31;
    }
    return (size_t)h;
}

/* The slot holding k (PENDING or DONE), else SIZE_MAX with *free_at the first EMPTY slot of
 * its chain.  cap > used, so a chain always ends. */
static size_t find(const cu_adapt_memo *m, const uint64_t k[4], size_t *free_at)
{
    for (size_t i = hash(k) & (m->cap - 1);; i = (i + 1) & (m->cap - 1)) {
        const slot *s = &m->s[i];
        if (s->state == EMPTY) {
            *free_at = i;
            return SIZE_MAX;
        }
        if ((s->state == PENDING || s->state == DONE) && !memcmp(s->k, k, sizeof s->k))
            return i;
    }
}

/* Twice the slots (at least 1024), dropped ones left out; -1 out of memory. */
static int grow(cu_adapt_memo *m)
{
    size_t cap = m->cap ? 2 * m->cap : 1024;
    slot *s = calloc(cap, sizeof *s);
    unsigned char *val = malloc(cap * m->value_size);
    if (!s || !val) {
        free(s);
        free(val);
        return -1;
    }
    cu_adapt_memo old = *m;
    m->s = s;
    m->val = val;
    m->cap = cap;
    m->used = 0;
    for (size_t i = 0; i < old.cap; i++) {
        if (old.s[i].state != PENDING && old.s[i].state != DONE)
            continue;
        size_t at;
        find(m, old.s[i].k, &at);
        m->s[at] = old.s[i];
        memcpy(m->val + at * m->value_size, old.val + i * m->value_size, m->value_size);
        m->used++;
    }
    free(old.s);
    free(old.val);
    return 0;
}

int cu_adapt_memo_get(cu_adapt_memo *m, const double key[4], void *value, long *cost)
{
    uint64_t k[4];
    key_bits(key, k);
    pthread_mutex_lock(&m->mu);
    for (;;) {
        size_t at = 0, i = m->cap ? find(m, k, &at) : SIZE_MAX;
        if (i != SIZE_MAX && m->s[i].state == DONE) {
            memcpy(value, m->val + i * m->value_size, m->value_size);
            *cost = m->s[i].cost;
            pthread_mutex_unlock(&m->mu);
            return 1;
        }
        if (i != SIZE_MAX) { /* another task is computing it: its result, not a second run */
            struct timespec t0, t1;
            clock_gettime(CLOCK_MONOTONIC, &t0);
            pthread_cond_wait(&m->cv, &m->mu);
            clock_gettime(CLOCK_MONOTONIC, &t1);
            m->wait_s += (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
            continue;
        }
        if (2 * (m->used + 1) > m->cap) {
            if (grow(m)) {
                pthread_mutex_unlock(&m->mu);
                return -1;
            }
            find(m, k, &at);
        }
        memcpy(m->s[at].k, k, sizeof k);
        m->s[at].state = PENDING;
        m->s[at].cost = 0;
        m->used++;
        pthread_mutex_unlock(&m->mu);
        return 0;
    }
}

/* Finish the PENDING slot of key: DONE with value, or DROPPED (value NULL); wake the waiters. */
static void finish(cu_adapt_memo *m, const double key[4], const void *value, long cost)
{
    uint64_t k[4];
    key_bits(key, k);
    pthread_mutex_lock(&m->mu);
    size_t at, i = m->cap ? find(m, k, &at) : SIZE_MAX;
    if (i != SIZE_MAX && m->s[i].state == PENDING) {
        if (value) {
            memcpy(m->val + i * m->value_size, value, m->value_size);
            m->s[i].state = DONE;
            m->s[i].cost = cost;
            m->cost += cost;
        } else {
            m->s[i].state = DROPPED;
        }
    }
    pthread_cond_broadcast(&m->cv);
    pthread_mutex_unlock(&m->mu);
}

void cu_adapt_memo_put(cu_adapt_memo *m, const double key[4], const void *value, long cost)
{
    finish(m, key, value, cost);
}

void cu_adapt_memo_drop(cu_adapt_memo *m, const double key[4]) { finish(m, key, NULL, 0); }

double cu_adapt_memo_wait_s(cu_adapt_memo *m)
{
    pthread_mutex_lock(&m->mu);
    double w = m->wait_s;
    pthread_mutex_unlock(&m->mu);
    return w;
}

long cu_adapt_memo_cost(cu_adapt_memo *m)
{
    pthread_mutex_lock(&m->mu);
    long c = m->cost;
    pthread_mutex_unlock(&m->mu);
    return c;
}
