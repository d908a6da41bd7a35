/* The thread pool: workers pulling work items by index under a mutex, the first
 * failure kept, the calling thread one of the workers so that the work gets done
 * when no thread can be started. */
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core-private.h"
#include "sw_core.h"

typedef struct pool {
  const sw_pool_task_t *task;
  pthread_mutex_t lock; /* guards next, status and msg */
  size_t next;          /* the next item to hand out */
  sw_status_t status;   /* the first failure */
  char msg[SW_MSG_MAX];
} pool_t;

typedef struct pool_slot {
  pool_t *pool;
  sw_pool_worker_t w;
  sw_ctx_t ctx;
  pthread_t th;
} pool_slot_t;

size_t sw_pool_threads(long jobs, size_t n_items) {
  size_t n = jobs < 1 ? 1 : jobs > SW_POOL_MAX_THREADS ? SW_POOL_MAX_THREADS : (size_t)jobs;
  return n < n_items ? n : n_items;
}

static void keep_first(pool_t *p, sw_status_t st, const sw_ctx_t *wctx) {
  pthread_mutex_lock(&p->lock);
  if (p->status == SW_OK) {
    p->status = st;
    snprintf(p->msg, sizeof p->msg, "%s", wctx->msg);
  }
  pthread_mutex_unlock(&p->lock);
}

static void *pool_worker(void *arg) {
  pool_slot_t *s = arg;
  pool_t *p = s->pool;
  const sw_pool_task_t *t = p->task;
  sw_status_t st = t->init ? t->init(t->user, &s->w) : SW_OK;
  if (st != SW_OK) keep_first(p, st, &s->ctx);
  while (st == SW_OK) {
    pthread_mutex_lock(&p->lock);
    size_t i = p->status == SW_OK && p->next < t->n_items ? p->next++ : SIZE_MAX;
    pthread_mutex_unlock(&p->lock);
    if (i == SIZE_MAX) break;
    st = t->item(t->user, &s->w, i);
    if (st != SW_OK) keep_first(p, st, &s->ctx);
  }
  if (t->fini) t->fini(t->user, &s->w);
  return NULL;
}

static int create_pthread(void *create_user, pthread_t *th, void *(*start)(void *), void *arg) {
  (void)create_user;
  return pthread_create(th, NULL, start, arg);
}

sw_status_t core_pool_run_with(sw_ctx_t *ctx, const sw_pool_task_t *task, long jobs, sw_pool_create_fn create,
                               void *create_user, size_t *started) {
  if (started) *started = 0;
  size_t n = sw_pool_threads(jobs, task->n_items);
  if (n == 0) return SW_OK;
  if (!create) create = create_pthread;
  pool_t p;
  memset(&p, 0, sizeof p);
  p.task = task;
  p.status = SW_OK;
  pthread_mutex_init(&p.lock, NULL);
  /* the slots on the heap; without memory for them the calling thread works alone */
  pool_slot_t one;
  pool_slot_t *slots = n > 1 ? calloc(n, sizeof *slots) : NULL;
  if (!slots) {
    if (n > 1) sw_log(ctx, SW_LOG_DEBUG, "no memory for %zu worker threads: working on one", n);
    n = 1;
    memset(&one, 0, sizeof one);
    slots = &one;
  }
  for (size_t k = 0; k < n; k++) {
    pool_slot_t *s = &slots[k];
    s->pool = &p;
    sw_ctx_init(&s->ctx);
    if (ctx) {
      s->ctx.verbosity = ctx->verbosity;
      s->ctx.log = ctx->log;
    }
    s->w = (sw_pool_worker_t){k, n, &s->ctx, NULL};
  }
  /* workers 1..: stops at the first thread that cannot be created, the work being
   * left to those already started */
  size_t running = 1;
  for (; running < n; running++) {
    int e = create(create_user, &slots[running].th, pool_worker, &slots[running]);
    if (e != 0) {
      sw_log(ctx, SW_LOG_DEBUG, "cannot start worker thread %zu of %zu (%s): working on %zu", running + 1, n,
             strerror(e), running);
      break;
    }
  }
  pool_worker(&slots[0]);
  for (size_t k = 1; k < running; k++)
    pthread_join(slots[k].th, NULL); /* only the threads that started */
  if (started) *started = running;
  if (slots != &one) free(slots);
  pthread_mutex_destroy(&p.lock);
  if (p.status != SW_OK) return sw_fail(ctx, p.status, "%s", p.msg);
  return SW_OK;
}

sw_status_t sw_pool_run(sw_ctx_t *ctx, const sw_pool_task_t *task, long jobs) {
  return core_pool_run_with(ctx, task, jobs, NULL, NULL, NULL);
}
