/* adapt_memo.h -- results of deterministic runs shared by the tasks of one stage, on any threads.
 *
 * The areas of a settings table overlap (every box is its core enlarged by the estimation
 * errors), so neighbouring areas sample the same (vent, mass, speed) points: with the SP 16 case
 * a third of the optimiser's runs and of the inspector's repeated a run of another area (issue
 * 14).  A run's result depends only on its key (and on the scene, limits and settings that every
 * user of one memo shares), so handing the stored result to the second task changes nothing but
 * the cost: the tables are the same, bit for bit, and they do not depend on which thread ran a
 * point first.
 *
 * Keys are four doubles compared bit for bit (never merges two inputs a run could tell apart).
 * A task that asks for a key another thread is computing waits for that result rather than
 * running it a second time.  The memo never forgets a result (a stage's runs fit easily in memory:
 * ~200 bytes each).
 */
#ifndef CU_ADAPT_MEMO_H
#define CU_ADAPT_MEMO_H

#include <stddef.h>

typedef struct cu_adapt_memo cu_adapt_memo;

/* A memo of values of value_size bytes; NULL when out of memory or the lock cannot be made. */
cu_adapt_memo *cu_adapt_memo_alloc(size_t value_size);
void cu_adapt_memo_free(cu_adapt_memo *m); /* NULL is allowed */

/* 1: the key's value is in *value and what computing it cost in *cost (waiting first when
 * another thread is computing it); 0: the caller computes it and must then call
 * cu_adapt_memo_put (or cu_adapt_memo_drop when it failed) with the same key; -1: out of memory,
 * compute it without the memo (and do not put it). */
int cu_adapt_memo_get(cu_adapt_memo *m, const double key[4], void *value, long *cost);
/* The value of a key this thread got 0 for, and its cost (simulations it took). */
void cu_adapt_memo_put(cu_adapt_memo *m, const double key[4], const void *value, long cost);
/* The computation of a key this thread got 0 for failed: the next to ask computes it. */
void cu_adapt_memo_drop(cu_adapt_memo *m, const double key[4]);

/* The sum of the costs put so far: the simulations really run through this memo. */
long cu_adapt_memo_cost(cu_adapt_memo *m);
/* The wall time the askers spent waiting for a run being made by another thread, summed over
 * them (timing only: the CPU-based critical path does not see it). */
double cu_adapt_memo_wait_s(cu_adapt_memo *m);

#endif
