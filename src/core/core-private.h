/* Private to the core module and its tests: the pool's entry point with the thread
 * creation injectable, so a test can make pthread_create fail. */
#ifndef SW_CORE_PRIVATE_H
#define SW_CORE_PRIVATE_H

#include <pthread.h>

#include "sw_core.h"

/* Starts a thread running start(arg) into *th: 0 on success, an errno value
 * otherwise (pthread_create's contract). */
typedef int (*sw_pool_create_fn)(void *create_user, pthread_t *th, void *(*start)(void *), void *arg);

/* sw_pool_run with threads started by create(create_user, ...) (NULL: pthread_create).
 * *started (NULL: not wanted) gets the number of workers that ran, the calling
 * thread included. */
sw_status_t core_pool_run_with(sw_ctx_t *ctx, const sw_pool_task_t *task, long jobs, sw_pool_create_fn create,
                               void *create_user, size_t *started);

#endif
