/* Core: status table, number formatting, random numbers, time and period ids,
 * shards, atomic files, the thread pool. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../src/core/core-private.h"
#include "check.h"
#include "sw_core.h"
#include "sw_io.h"

static void test_status(void) {
  CHECK(sw_status_exit_code(SW_OK) == 0);
  CHECK(sw_status_exit_code(SW_EUSAGE) == 64);
  CHECK(sw_status_exit_code(SW_EDATA) == 65);
  CHECK(sw_status_exit_code(SW_ENOINPUT) == 66);
  CHECK(sw_status_exit_code(SW_ECANTCREAT) == 73);
  CHECK(sw_status_exit_code(SW_EIO) == 74);
  CHECK(sw_status_exit_code(SW_ECONFIG) == 78);
  for (int s = 0; s < SW_STATUS_COUNT; s++)
    CHECK(strlen(sw_status_text((sw_status_t)s)) > 0);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  CHECK(sw_fail(&ctx, SW_EDATA, "f.csv:%d: bad", 3) == SW_EDATA);
  CHECK_STR(ctx.msg, "f.csv:3: bad");
  sw_fail_prefix(&ctx, "ingest %s", "x");
  CHECK_STR(ctx.msg, "ingest x: f.csv:3: bad");
  CHECK(sw_calloc(&ctx, (size_t)-1, 16) == NULL);
  CHECK(ctx.status == SW_ENOMEM);
}

static void test_format(void) {
  char b[64];
  const double xs[] = {0.1, 1.0 / 3.0, 8.158, 3.55e10, 1e-300, -2.5, 35000, 0.0};
  for (size_t i = 0; i < sizeof xs / sizeof xs[0]; i++) {
    sw_format_double(b, sizeof b, xs[i]);
    CHECK(strtod(b, NULL) == xs[i]); /* round trip exact */
  }
  sw_format_double(b, sizeof b, 0.1);
  CHECK_STR(b, "0.1");
  sw_format_double(b, sizeof b, 35000);
  CHECK_STR(b, "35000");
  char *e = sw_format_fixed(b, -1.2345, 3);
  *e = '\0';
  CHECK_STR(b, "-1.235"); /* half away from zero */
  e = sw_format_fixed(b, 0.0004, 3);
  *e = '\0';
  CHECK_STR(b, "0.000");
  e = sw_format_fixed(b, -0.0004, 3);
  *e = '\0';
  CHECK_STR(b, "0.000"); /* no negative zero */
  e = sw_format_fixed(b, 12.5, 0);
  *e = '\0';
  CHECK_STR(b, "13");
  /* against printf on many values (away from ties) */
  int same = 1;
  for (int k = 0; k < 100000; k++) {
    double x = (k - 50000) * 0.0123456789;
    char p[64];
    snprintf(p, sizeof p, "%.4f", x);
    e = sw_format_fixed(b, x, 4);
    *e = '\0';
    if (strcmp(p, b) != 0 && strcmp(p, "-0.0000") != 0) same = 0;
  }
  CHECK(same);
}

static void test_rng(void) {
  sw_rng_t a, b;
  sw_rng_seed(&a, 42);
  sw_rng_seed(&b, 42);
  int same = 1;
  for (int i = 0; i < 1000; i++)
    same &= sw_rng_u64(&a) == sw_rng_u64(&b);
  CHECK(same);
  sw_rng_seed(&b, 43);
  CHECK(sw_rng_u64(&a) != sw_rng_u64(&b));
  /* moments of the normal deviates: n = 2e6, so the sample mean has σ = 7e-4, the
   * variance σ = 1e-3, the kurtosis σ ≈ 1.7e-3; allow 5σ */
  const int n = 2000000;
  double s1 = 0, s2 = 0, s4 = 0;
  int tail = 0;
  sw_rng_seed(&a, 7);
  for (int i = 0; i < n; i++) {
    double x = sw_rng_normal(&a);
    s1 += x;
    s2 += x * x;
    s4 += x * x * x * x;
    if (fabs(x) > 3) tail++;
  }
  double mean = s1 / n, var = s2 / n - mean * mean, kurt = (s4 / n) / (var * var);
  printf("normal: mean %.5f var %.5f kurtosis %.4f P(|x|>3) %.5f\n", mean, var, kurt, (double)tail / n);
  CHECK_ABS(mean, 0, 5 * 7.1e-4);
  CHECK_ABS(var, 1, 5 * 1e-3);
  CHECK_ABS(kurt, 3, 0.03);
  CHECK_ABS((double)tail / n, 0.0026998, 5 * sqrt(0.0027 / n)); /* 2(1 − Φ(3)) */
  double u = 0;
  for (int i = 0; i < n; i++)
    u += sw_rng_uniform(&a);
  CHECK_ABS(u / n, 0.5, 5 * 0.2887 / sqrt(n));
  CHECK(sw_rng_derive(1, 2) != sw_rng_derive(1, 3));
}

static void test_time(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  long long t, s, e;
  char b[32];
  CHECK(sw_time_parse_utc(&ctx, "2026-11-03T08:15:02Z", &t, NULL) == SW_OK);
  CHECK(t == 1793693702LL); /* date -u -d 2026-11-03T08:15:02Z +%s */
  sw_time_format_utc(t, b, sizeof b);
  CHECK_STR(b, "2026-11-03T08:15:02Z");
  CHECK(sw_time_parse_utc(&ctx, "2026-02-30T00:00:00Z", &t, NULL) == SW_EDATA);
  CHECK(sw_time_parse_utc(&ctx, "2026-11-03 08:15:02", &t, NULL) == SW_EDATA);
  sw_period_unit_t u;
  CHECK(sw_period_parse(&ctx, "2026-11", &s, &e, &u) == SW_OK && u == SW_PERIOD_UNIT_MONTH);
  CHECK(e - s == 30 * 86400LL);
  CHECK(sw_period_parse(&ctx, "2024-02", &s, &e, &u) == SW_OK && e - s == 29 * 86400LL); /* leap year */
  CHECK(sw_period_parse(&ctx, "2026-12", &s, &e, &u) == SW_OK && e - s == 31 * 86400LL);
  CHECK(sw_period_parse(&ctx, "2026-11-03", &s, &e, &u) == SW_OK && u == SW_PERIOD_UNIT_DAY &&
        e - s == 86400);
  /* ISO week 1 of 2026 starts on Monday 2025-12-29 */
  CHECK(sw_period_parse(&ctx, "2026-W01", &s, &e, &u) == SW_OK && u == SW_PERIOD_UNIT_WEEK);
  sw_time_format_utc(s, b, sizeof b);
  CHECK_STR(b, "2025-12-29T00:00:00Z");
  CHECK(sw_period_parse(&ctx, "2026-W54", &s, &e, &u) == SW_EUSAGE);
  CHECK(sw_period_parse(&ctx, "2026-13", &s, &e, &u) == SW_EUSAGE);
  CHECK(sw_period_parse(&ctx, "Nov 2026", &s, &e, &u) == SW_EUSAGE);
  CHECK(sw_time_parse_utc(&ctx, "2026-11-03T08:15:02Z", &t, NULL) == SW_OK);
  sw_period_id(t, SW_PERIOD_UNIT_MONTH, b, sizeof b);
  CHECK_STR(b, "2026-11");
  sw_period_id(t, SW_PERIOD_UNIT_WEEK, b, sizeof b);
  CHECK_STR(b, "2026-W45");
  sw_period_id(t, SW_PERIOD_UNIT_DAY, b, sizeof b);
  CHECK_STR(b, "2026-11-03");
  CHECK(sw_time_parse_utc(&ctx, "2027-01-01T00:00:00Z", &t, NULL) == SW_OK);
  sw_period_id(t, SW_PERIOD_UNIT_WEEK, b, sizeof b);
  CHECK_STR(b, "2026-W53"); /* 2027-01-01 is a Friday of the 53rd week of 2026 */
}

/* Baselines of several periods: ranges (both ends included) and lists, in time order. */
static void test_baseline_ids(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_time_range_t r[4];
  size_t n = 0;
  long long jan, dec_end, t;
  CHECK(sw_time_parse_utc(&ctx, "2026-01-01T00:00:00Z", &jan, NULL) == SW_OK);
  CHECK(sw_time_parse_utc(&ctx, "2027-01-01T00:00:00Z", &dec_end, NULL) == SW_OK);
  CHECK(sw_baseline_parse(&ctx, "2026-01..2026-12", r, 4, &n) == SW_OK && n == 1);
  CHECK(r[0].start_s == jan && r[0].end_s == dec_end);
  CHECK(sw_baseline_parse(&ctx, "2026-11", r, 4, &n) == SW_OK && n == 1 &&
        r[0].end_s - r[0].start_s == 30 * 86400LL);
  /* a list out of order comes back in order; a range may mix units */
  CHECK(sw_baseline_parse(&ctx, "2026-07,2026-01..2026-03,2026-W40..2026-10-31", r, 4, &n) == SW_OK &&
        n == 3);
  CHECK(r[0].start_s == jan);
  CHECK(sw_time_parse_utc(&ctx, "2026-04-01T00:00:00Z", &t, NULL) == SW_OK && r[0].end_s == t);
  CHECK(sw_time_parse_utc(&ctx, "2026-07-01T00:00:00Z", &t, NULL) == SW_OK && r[1].start_s == t);
  CHECK(sw_time_parse_utc(&ctx, "2026-09-28T00:00:00Z", &t, NULL) == SW_OK &&
        r[2].start_s == t); /* W40's Monday */
  CHECK(sw_time_parse_utc(&ctx, "2026-11-01T00:00:00Z", &t, NULL) == SW_OK && r[2].end_s == t);
  CHECK(sw_baseline_is_period("2026-11") && !sw_baseline_is_period("2026-01..2026-02") &&
        !sw_baseline_is_period("2026-01,2026-02"));
  /* what is refused, and why */
  CHECK(sw_baseline_parse(&ctx, "2026-12..2026-01", r, 4, &n) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "ends before it starts");
  CHECK(sw_baseline_parse(&ctx, "2026-01..2026-06,2026-03", r, 4, &n) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "overlap");
  CHECK(sw_baseline_parse(&ctx, "2026-01..", r, 4, &n) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "'2026-01..' is not a period or a range");
  CHECK(sw_baseline_parse(&ctx, "2026-01..spring", r, 4, &n) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "baseline '2026-01..spring': period 'spring'");
  CHECK(sw_baseline_parse(&ctx, "2026-01,2026-02,2026-03,2026-04,2026-05", r, 4, &n) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "more than 4");
  CHECK(sw_baseline_parse(&ctx, "", r, 4, &n) == SW_EUSAGE);
}

static void shard_env(const char *id, const char *count, const char *lo, const char *hi) {
  const char *names[4] = {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN",
                          "SLURM_ARRAY_TASK_MAX"};
  const char *vals[4] = {id, count, lo, hi};
  for (int i = 0; i < 4; i++)
    if (vals[i])
      setenv(names[i], vals[i], 1);
    else
      unsetenv(names[i]);
}

static void test_shard(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_shard_t sh;
  CHECK(sw_shard_parse(&ctx, "2/4", &sh) == SW_OK && sh.index == 1 && sh.count == 4);
  CHECK(sw_shard_parse(&ctx, "1/1", &sh) == SW_OK && sh.index == 0 && sh.count == 1);
  static const char *const bad[] = {"0/4",  "5/4",  "1/0",  "x",        "1/", "/2",
                                    "-1/3", "1/2x", "2 /3", "1/100001", ""};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    sw_ctx_clear(&ctx);
    CHECK(sw_shard_parse(&ctx, bad[i], &sh) == SW_EUSAGE);
    CHECK_CONTAINS(ctx.msg, "expected I/N");
  }
  CHECK(sw_shard_parse(&ctx, NULL, &sh) == SW_EUSAGE);
  /* every unit in exactly one shard, round robin */
  for (unsigned n = 1; n <= 7; n++)
    for (size_t k = 0; k < 30; k++) {
      unsigned owners = 0, owner = 0;
      for (unsigned i = 0; i < n; i++) {
        sw_shard_t s = {i, n};
        if (sw_shard_has(&s, k)) owners++, owner = i;
      }
      CHECK(owners == 1 && owner == k % n);
    }
  /* Slurm's variables */
  bool found = true;
  shard_env(NULL, NULL, NULL, NULL);
  CHECK(sw_shard_from_env(&ctx, &sh, &found) == SW_OK && !found);
  shard_env("4", "3", "2", "4");
  CHECK(sw_shard_from_env(&ctx, &sh, &found) == SW_OK && found && sh.index == 2 && sh.count == 3);
  shard_env("0", "5", NULL, NULL);
  CHECK(sw_shard_from_env(&ctx, &sh, &found) == SW_OK && found && sh.index == 0 && sh.count == 5);
  shard_env("11", NULL, "10", "12");
  CHECK(sw_shard_from_env(&ctx, &sh, &found) == SW_OK && found && sh.index == 1 && sh.count == 3);
  sw_ctx_clear(&ctx);
  shard_env("7", NULL, NULL, NULL);
  CHECK(sw_shard_from_env(&ctx, &sh, &found) == SW_EUSAGE && !found);
  CHECK_CONTAINS(ctx.msg, "give --shard");
  sw_ctx_clear(&ctx);
  shard_env("9", "3", "0", "8"); /* a stepped array 0-8:4 has 3 tasks but id 9 - 0 >= 3 */
  CHECK(sw_shard_from_env(&ctx, &sh, &found) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "does not fit");
  sw_ctx_clear(&ctx);
  shard_env("x", "3", NULL, NULL);
  CHECK(sw_shard_from_env(&ctx, &sh, &found) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "SLURM_ARRAY_TASK_ID=\"x\"");
  shard_env(NULL, NULL, NULL, NULL);
}

/* An atomic file onto a FIFO (as onto /dev/null or /dev/stdout) is written in place:
 * the FIFO is still there afterwards and got the bytes; a folder is refused. */
static void test_file_tmp_special(void) {
  char dir[] = "/tmp/sw-test-core-XXXXXX";
  CHECK(mkdtemp(dir) != NULL);
  char fifo[600];
  snprintf(fifo, sizeof fifo, "%s/pipe", dir);
  CHECK(mkfifo(fifo, 0600) == 0);
  int rd = open(fifo, O_RDWR | O_NONBLOCK); /* a reader, so opening for writing does not wait */
  CHECK(rd >= 0);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_file_tmp_t t;
  CHECK(sw_file_tmp_open(&ctx, fifo, &t) == SW_OK);
  CHECK(t.direct);
  CHECK(sw_file_tmp_write(&t, "hello", 5));
  CHECK(sw_file_tmp_commit(&ctx, &t) == SW_OK);
  char buf[16] = "";
  CHECK(read(rd, buf, sizeof buf - 1) == 5);
  CHECK_STR(buf, "hello");
  struct stat sb;
  CHECK(stat(fifo, &sb) == 0 && S_ISFIFO(sb.st_mode));
  close(rd);
  sw_ctx_clear(&ctx);
  CHECK(sw_file_tmp_open(&ctx, dir, &t) == SW_ECANTCREAT);
  CHECK_CONTAINS(ctx.msg, "is a folder");
  remove(fifo);
  rmdir(dir);
}

/* A file written again removes what a killed writer of it left (".NAME.tmpPID" of a
 * process that is gone), and nothing else: a live process's temporary, another
 * file's. */
static void test_file_tmp_stale(void) {
  char dir[] = "/tmp/sw-test-core-XXXXXX";
  CHECK(mkdtemp(dir) != NULL);
  pid_t child = fork(); /* a pid that no longer runs once waited for */
  if (child == 0) _exit(0);
  CHECK(child > 0 && waitpid(child, NULL, 0) == child);
  char dead[700], live[700], other[700], path[700];
  snprintf(dead, sizeof dead, "%s/.out.txt.tmp%ld", dir, (long)child);
  snprintf(live, sizeof live, "%s/.out.txt.tmp1", dir); /* init's: running */
  snprintf(other, sizeof other, "%s/.other.txt.tmp%ld", dir, (long)child);
  snprintf(path, sizeof path, "%s/out.txt", dir);
  const char *made[] = {dead, live, other};
  for (size_t i = 0; i < 3; i++) {
    FILE *f = fopen(made[i], "w");
    CHECK(f != NULL);
    if (f) fclose(f);
  }
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_file_tmp_t t;
  CHECK(sw_file_tmp_open(&ctx, path, &t) == SW_OK);
  CHECK(sw_file_tmp_write(&t, "x", 1));
  CHECK(sw_file_tmp_commit(&ctx, &t) == SW_OK);
  struct stat sb;
  CHECK(stat(path, &sb) == 0 && sb.st_size == 1);
  CHECK(stat(dead, &sb) != 0 && errno == ENOENT);
  CHECK(stat(live, &sb) == 0);
  CHECK(stat(other, &sb) == 0);
  remove(path);
  remove(live);
  remove(other);
  rmdir(dir);
}

/* ---- the thread pool ---- */

#define POOL_ITEMS_MAX 2000

/* What the workers of a pool run did: runs of each item, worker indices seen. */
typedef struct pool_probe {
  pthread_mutex_t lock;
  size_t n;
  int runs[POOL_ITEMS_MAX];
  bool seen[SW_POOL_MAX_THREADS];
  size_t bad_index; /* items done by a worker whose index is not below the pool's threads (or the cap) */
  size_t bad_local; /* items done without the workspace init set */
  size_t inits, finis;
  size_t fail_from; /* items from this one on fail (SIZE_MAX: none) */
  long fail_init;   /* the worker whose init fails (-1: none) */
} pool_probe_t;

static sw_status_t probe_init(void *user, sw_pool_worker_t *w) {
  pool_probe_t *pp = user;
  pthread_mutex_lock(&pp->lock);
  pp->inits++;
  pthread_mutex_unlock(&pp->lock);
  w->local = pp;
  if ((long)w->index == pp->fail_init)
    return sw_fail(w->ctx, SW_ECONFIG, "init of worker %zu failed", w->index);
  return SW_OK;
}

static void probe_fini(void *user, sw_pool_worker_t *w) {
  pool_probe_t *pp = user;
  (void)w;
  pthread_mutex_lock(&pp->lock);
  pp->finis++;
  pthread_mutex_unlock(&pp->lock);
}

static sw_status_t probe_item(void *user, sw_pool_worker_t *w, size_t i) {
  pool_probe_t *pp = user;
  pthread_mutex_lock(&pp->lock);
  if (i < POOL_ITEMS_MAX) pp->runs[i]++;
  if (w->index < w->threads && w->index < SW_POOL_MAX_THREADS)
    pp->seen[w->index] = true;
  else
    pp->bad_index++;
  if (w->local != pp) pp->bad_local++;
  pthread_mutex_unlock(&pp->lock);
  if (i >= pp->fail_from) return sw_fail(w->ctx, SW_EDATA, "item %zu failed", i);
  return SW_OK;
}

/* A thread creation that lets ok_max threads start (through pthread_create), then fails. */
typedef struct fake_create {
  size_t calls, ok, ok_max;
} fake_create_t;

static int fake_create(void *user, pthread_t *th, void *(*start)(void *), void *arg) {
  fake_create_t *fc = user;
  fc->calls++;
  if (fc->ok == fc->ok_max) return EAGAIN;
  int e = pthread_create(th, NULL, start, arg);
  if (e == 0) fc->ok++;
  return e;
}

static pool_probe_t *probe_new(size_t n) {
  pool_probe_t *pp = calloc(1, sizeof *pp);
  pthread_mutex_init(&pp->lock, NULL);
  pp->n = n;
  pp->fail_from = SIZE_MAX;
  pp->fail_init = -1;
  return pp;
}

static void probe_free(pool_probe_t *pp) {
  pthread_mutex_destroy(&pp->lock);
  free(pp);
}

static size_t probe_distinct(const pool_probe_t *pp) {
  size_t d = 0;
  for (size_t k = 0; k < SW_POOL_MAX_THREADS; k++)
    d += pp->seen[k];
  return d;
}

static bool probe_each_once(const pool_probe_t *pp) {
  for (size_t i = 0; i < pp->n; i++)
    if (pp->runs[i] != 1) return false;
  return true;
}

static sw_status_t probe_run(pool_probe_t *pp, sw_ctx_t *ctx, long jobs, fake_create_t *fc, size_t *started) {
  sw_pool_task_t task = {pp->n, probe_item, probe_init, probe_fini, pp};
  return core_pool_run_with(ctx, &task, jobs, fc ? fake_create : NULL, fc, started);
}

static void test_pool(void) {
  /* the number of workers: at least 1, at most the items and the cap */
  CHECK(sw_pool_threads(1, 10) == 1);
  CHECK(sw_pool_threads(7, 10) == 7);
  CHECK(sw_pool_threads(7, 3) == 3);
  CHECK(sw_pool_threads(0, 10) == 1);
  CHECK(sw_pool_threads(-1, 10) == 1);
  CHECK(sw_pool_threads(100000, 1000) == SW_POOL_MAX_THREADS);
  CHECK(sw_pool_threads(4, 0) == 0);

  /* every item exactly once, whatever the count asked for */
  const long jobs[] = {1, 2, 7, 60, 100000, 0, -5};
  for (size_t c = 0; c < sizeof jobs / sizeof jobs[0]; c++) {
    pool_probe_t *pp = probe_new(50);
    sw_ctx_t ctx;
    sw_ctx_init(&ctx);
    size_t started = 0;
    CHECK(probe_run(pp, &ctx, jobs[c], NULL, &started) == SW_OK);
    CHECK(ctx.status == SW_OK);
    CHECK(probe_each_once(pp));
    CHECK(pp->bad_index == 0);
    CHECK(pp->bad_local == 0);
    CHECK(started == sw_pool_threads(jobs[c], 50));
    CHECK(probe_distinct(pp) >= 1 && probe_distinct(pp) <= started);
    CHECK(pp->inits == started && pp->finis == started);
    probe_free(pp);
  }
  /* a huge request is capped: no more than the cap threads start */
  {
    pool_probe_t *pp = probe_new(POOL_ITEMS_MAX);
    fake_create_t fc = {0, 0, SIZE_MAX};
    size_t started = 0;
    CHECK(probe_run(pp, NULL, 100000, &fc, &started) == SW_OK);
    CHECK(probe_each_once(pp));
    CHECK(fc.calls == SW_POOL_MAX_THREADS - 1); /* the calling thread is the first worker */
    CHECK(started == SW_POOL_MAX_THREADS);
    CHECK(probe_distinct(pp) <= SW_POOL_MAX_THREADS);
    CHECK(pp->bad_index == 0);
    probe_free(pp);
  }
  /* the public entry point with a huge request */
  {
    pool_probe_t *pp = probe_new(POOL_ITEMS_MAX);
    sw_pool_task_t task = {pp->n, probe_item, probe_init, probe_fini, pp};
    CHECK(sw_pool_run(NULL, &task, 100000) == SW_OK);
    CHECK(probe_each_once(pp));
    CHECK(pp->inits <= SW_POOL_MAX_THREADS && probe_distinct(pp) <= SW_POOL_MAX_THREADS);
    probe_free(pp);
  }
  /* no items: nothing runs */
  {
    pool_probe_t *pp = probe_new(0);
    size_t started = 9;
    CHECK(probe_run(pp, NULL, 4, NULL, &started) == SW_OK);
    CHECK(started == 0 && pp->inits == 0);
    probe_free(pp);
  }
  /* an item fails: its status and message reach the caller's context; with one
   * worker no item after it is taken */
  {
    pool_probe_t *pp = probe_new(100);
    pp->fail_from = 37;
    sw_ctx_t ctx;
    sw_ctx_init(&ctx);
    CHECK(probe_run(pp, &ctx, 1, NULL, NULL) == SW_EDATA);
    CHECK(ctx.status == SW_EDATA);
    CHECK_STR(ctx.msg, "item 37 failed");
    for (size_t i = 0; i < 100; i++)
      CHECK(pp->runs[i] == (i <= 37));
    CHECK(pp->finis == 1);
    probe_free(pp);
  }
  /* with several workers: the failure is reported, no item runs twice, and the
   * items handed out after the failure are few (at most one per other worker) */
  {
    pool_probe_t *pp = probe_new(POOL_ITEMS_MAX);
    pp->fail_from = 10;
    sw_ctx_t ctx;
    sw_ctx_init(&ctx);
    CHECK(probe_run(pp, &ctx, 4, NULL, NULL) == SW_EDATA);
    CHECK_CONTAINS(ctx.msg, " failed");
    CHECK(strncmp(ctx.msg, "item ", 5) == 0);
    size_t ran = 0;
    for (size_t i = 0; i < POOL_ITEMS_MAX; i++) {
      CHECK(pp->runs[i] <= 1);
      ran += (size_t)pp->runs[i];
    }
    CHECK(pp->runs[10] == 1);
    CHECK(ran <= 10 + 4);
    probe_free(pp);
  }
  /* an init fails: reported, its fini still called */
  {
    pool_probe_t *pp = probe_new(20);
    pp->fail_init = 0;
    sw_ctx_t ctx;
    sw_ctx_init(&ctx);
    CHECK(probe_run(pp, &ctx, 1, NULL, NULL) == SW_ECONFIG);
    CHECK_STR(ctx.msg, "init of worker 0 failed");
    CHECK(pp->runs[0] == 0 && pp->finis == 1);
    probe_free(pp);
  }
  /* no thread can be created: the calling thread does all the work alone, no
   * further creation is tried */
  {
    pool_probe_t *pp = probe_new(40);
    fake_create_t fc = {0, 0, 0};
    size_t started = 0;
    sw_ctx_t ctx;
    sw_ctx_init(&ctx);
    CHECK(probe_run(pp, &ctx, 8, &fc, &started) == SW_OK);
    CHECK(ctx.status == SW_OK);
    CHECK(probe_each_once(pp));
    CHECK(fc.calls == 1);
    CHECK(started == 1);
    CHECK(probe_distinct(pp) == 1 && pp->seen[0]);
    CHECK(pp->inits == 1 && pp->finis == 1);
    probe_free(pp);
  }
  /* the third thread cannot be created: the work is done by the calling thread and
   * the two started (only those are joined) */
  {
    pool_probe_t *pp = probe_new(POOL_ITEMS_MAX);
    fake_create_t fc = {0, 0, 2};
    size_t started = 0;
    CHECK(probe_run(pp, NULL, 7, &fc, &started) == SW_OK);
    CHECK(probe_each_once(pp));
    CHECK(fc.calls == 3 && fc.ok == 2);
    CHECK(started == 3);
    CHECK(probe_distinct(pp) <= 3);
    for (size_t k = 3; k < SW_POOL_MAX_THREADS; k++)
      CHECK(!pp->seen[k]);
    CHECK(pp->inits == 3 && pp->finis == 3);
    probe_free(pp);
  }
}

int main(void) {
  test_pool();
  test_file_tmp_special();
  test_file_tmp_stale();
  test_shard();
  test_status();
  test_format();
  test_rng();
  test_time();
  test_baseline_ids();
  return check_summary();
}
