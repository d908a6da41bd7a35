/* strainwatch core: status codes with their messages, the error/logging context,
 * overflow-checked allocation and the table of assets compiled into the binary. */
#ifndef SW_CORE_H
#define SW_CORE_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

/* One status type for the whole program. Each entry: name, exit code of the CLI
 * (<sysexits.h> numbers; README, Exit codes), message. SW_OK must stay first. */
#define SW_STATUS_MAP(X)                                                                                     \
  X(SW_OK, 0, SW_N_("success"))                                                                              \
  X(SW_EUSAGE, 64, SW_N_("command line usage error"))                                                        \
  X(SW_EDATA, 65, SW_N_("bad input data"))                                                                   \
  X(SW_ENOINPUT, 66, SW_N_("input missing or unreadable"))                                                   \
  X(SW_EUNAVAILABLE, 69, SW_N_("not available in this version"))                                             \
  X(SW_ESOFTWARE, 70, SW_N_("internal error"))                                                               \
  X(SW_ECANTCREAT, 73, SW_N_("cannot create output"))                                                        \
  X(SW_EIO, 74, SW_N_("input/output error"))                                                                 \
  X(SW_ECONFIG, 78, SW_N_("bad configuration"))                                                              \
  X(SW_ENOMEM, 71, SW_N_("out of memory"))                                                                   \
  X(SW_ENUMERIC, 70, SW_N_("numerical failure"))                                                             \
  X(SW_EBUSY, 75, SW_N_("busy: another process is at work on it, try again later"))

typedef enum sw_status {
#define SW_X_ENUM(name, code, msg) name,
  SW_STATUS_MAP(SW_X_ENUM)
#undef SW_X_ENUM
      SW_STATUS_COUNT
} sw_status_t;

/* Text of a status code ("bad configuration") in the language of the messages
 * (sw_msg); never NULL. */
const char *sw_status_text(sw_status_t s);
/* Name of a status code ("SW_ECONFIG"); never NULL. */
const char *sw_status_name(sw_status_t s);
/* Process exit code for a status (README, "Exit codes"). */
int sw_status_exit_code(sw_status_t s);

/* Verbosity of the log on stderr. */
typedef enum sw_verbosity {
  SW_QUIET = -1,  /* errors only */
  SW_NORMAL = 0,  /* errors, warnings, short progress */
  SW_VERBOSE = 1, /* everything, with details */
} sw_verbosity_t;

/* The train of a passage measured from the strain alone, matching no known train
 * (the archive's and the assessment's name for it; no configured train may take it). */
#define SW_TRAIN_UNKNOWN "unknown"

typedef enum sw_log_level { SW_LOG_ERROR, SW_LOG_WARN, SW_LOG_INFO, SW_LOG_DEBUG } sw_log_level_t;

#define SW_MSG_MAX 4096

/* Error and logging context, one per thread of work. It holds the message of the
 * last failure and where log lines go. Not a global: passed to whatever can fail. */
typedef struct sw_ctx {
  sw_status_t status;   /* last failure recorded by sw_fail, SW_OK if none */
  char msg[SW_MSG_MAX]; /* its message */
  sw_verbosity_t verbosity;
  FILE *log; /* borrowed; stderr by default */
} sw_ctx_t;

/* Initialises a context logging to stderr at normal verbosity. */
void sw_ctx_init(sw_ctx_t *ctx);
/* Clears the recorded failure. */
void sw_ctx_clear(sw_ctx_t *ctx);

/* Records a failure (code and printf-style message) on ctx and returns code, so a
 * caller writes `return sw_fail(ctx, SW_EDATA, "%s:%zu: ...", ...);`. ctx may be NULL.
 * The one function to break on in a debugger. */
sw_status_t sw_fail(sw_ctx_t *ctx, sw_status_t code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* As sw_fail with a va_list. */
sw_status_t sw_vfail(sw_ctx_t *ctx, sw_status_t code, const char *fmt, va_list ap);
/* Puts "prefix: " in front of the recorded message; returns the recorded code. */
sw_status_t sw_fail_prefix(sw_ctx_t *ctx, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* Writes a log line to ctx->log if the level passes the verbosity. */
void sw_log(const sw_ctx_t *ctx, sw_log_level_t level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* ---- translations (issue 23; docs/architecture.md, "Languages") ---- */

/* The gettext domain: po/strainwatch.pot, <localedir>/<lang>/LC_MESSAGES/strainwatch.mo. */
#define SW_TEXTDOMAIN "strainwatch"
/* Marks a string for xgettext without translating it here (a table's entries, looked
 * up later with sw_tr). */
#define SW_N_(s) (s)
/* The same for a string to be looked up in a context with sw_trc. */
#define SW_NC_(context, s) (s)

/* msgid in the language of the user's LANGUAGE / LC_MESSAGES (libintl's dgettext of
 * SW_TEXTDOMAIN; English until cli/ has called setlocale and bindtextdomain): for the
 * messages on stderr and the command line's help. */
const char *sw_msg(const char *msgid) __attribute__((format_arg(1)));

/* Where the compiled catalogues are: $STRAINWATCH_LOCALEDIR when set, else the folder
 * "locale" beside the running executable when it exists (the build tree), else the
 * installed one (SW_LOCALEDIR, e.g. /usr/share/locale). */
void sw_locale_dir(char *buf, size_t n);

/* One language's catalogue, read whole into memory: the report's and its figures'
 * language (--lang), whatever the process's locale. Read-only once open, so threads
 * share it; nothing process-wide is changed. NULL is English (every msgid itself). */
typedef struct sw_tr sw_tr_t;
/* Opens lang's catalogue ("zh-CN" or "zh_CN": localedir/zh_CN/LC_MESSAGES/strainwatch.mo,
 * else localedir/zh/...; localedir NULL: sw_locale_dir). "en" and NULL need none:
 * *out = NULL. SW_EUSAGE when there is no catalogue for lang, SW_EDATA for a file
 * that is not one. Caller closes with sw_tr_close. */
sw_status_t sw_tr_open(sw_ctx_t *ctx, const char *localedir, const char *lang, sw_tr_t **out);
void sw_tr_close(sw_tr_t *tr);
/* The language tag tr was opened for ("en" for NULL). */
const char *sw_tr_lang(const sw_tr_t *tr);
/* msgid's translation in tr (msgid itself when tr is NULL or has none); valid while
 * tr is open. A format keeps its conversions: the .po's c-format check sees to it. */
const char *sw_tr(const sw_tr_t *tr, const char *msgid) __attribute__((format_arg(2)));
/* The same for a msgid in a context (msgctxt), for a word that translates differently. */
const char *sw_trc(const sw_tr_t *tr, const char *context, const char *msgid) __attribute__((format_arg(3)));
/* Singular or plural by n (a language with one form, nplurals=1, always takes it;
 * every other language the English rule n == 1). */
const char *sw_trn(const sw_tr_t *tr, const char *singular, const char *plural, unsigned long n)
    __attribute__((format_arg(2))) __attribute__((format_arg(3)));

/* Overflow-checked allocation of n elements of size bytes, zero-filled; NULL on
 * overflow or exhaustion (and a failure recorded on ctx, which may be NULL). */
void *sw_calloc(sw_ctx_t *ctx, size_t n, size_t size);
/* Overflow-checked reallocation to n elements; on failure p is untouched. */
void *sw_realloc(sw_ctx_t *ctx, void *p, size_t n, size_t size);
/* strdup that records an out-of-memory failure on ctx. */
char *sw_strdup(sw_ctx_t *ctx, const char *s);

/* A file compiled into the binary from assets/ or templates/ (cmake/SwEmbed.cmake). */
typedef struct sw_asset {
  const char *name;          /* path below assets/, e.g. "presets/yang-zhuang.yaml"; templates/<file> */
  const unsigned char *data; /* NUL-terminated after size bytes */
  size_t size;
} sw_asset_t;

/* The asset of that name, or NULL. */
const sw_asset_t *sw_asset_find(const char *name);
/* The NULL-terminated table of all assets. */
const sw_asset_t *sw_asset_table(void);

/* Formats x as the shortest decimal ("%.*g") that reads back to the same double,
 * so printed numbers are exact and deterministic. buf needs 32 bytes. */
void sw_format_double(char *buf, size_t n, double x);

/* Sorts v[0..n) ascending (qsort; NaN must not occur). */
void sw_sort_doubles(double *v, size_t n);

/* Seeded pseudo-random numbers (xoshiro256**, Blackman & Vigna 2018, seeded through
 * splitmix64), so simulated records are reproducible bit for bit on any machine. */
typedef struct sw_rng {
  unsigned long long s[4];
} sw_rng_t;

void sw_rng_seed(sw_rng_t *r, unsigned long long seed);
unsigned long long sw_rng_u64(sw_rng_t *r);
/* Uniform in [0, 1). */
double sw_rng_uniform(sw_rng_t *r);
/* Standard normal (ziggurat, Marsaglia & Tsang 2000). */
double sw_rng_normal(sw_rng_t *r);
/* Derives the seed of an independent stream (e.g. one per passage) from a seed and an index. */
unsigned long long sw_rng_derive(unsigned long long seed, unsigned long long index);

/* ---- time and monitoring periods (UTC) ---- */

/* Kinds of monitoring period; same order as the configuration's enum. */
typedef enum sw_period_unit {
  SW_PERIOD_UNIT_MONTH,
  SW_PERIOD_UNIT_WEEK,
  SW_PERIOD_UNIT_DAY
} sw_period_unit_t;

/* Parses a period id — "2026-11" (month), "2026-W45" (ISO week) or "2026-11-03"
 * (day) — into [start, end) in seconds since the epoch. SW_EUSAGE if malformed. */
sw_status_t sw_period_parse(sw_ctx_t *ctx, const char *id, long long *start_s, long long *end_s,
                            sw_period_unit_t *unit);
/* A baseline: one period ("2026-11"), a range of periods ("2026-01..2026-12", both
 * ends included, any units) or a list of either separated by commas
 * ("2026-01..2026-03,2026-07"), at most SW_ID_MAX - 1 bytes. Its time ranges
 * [start, end) into r (room for max), in order; SW_EUSAGE naming the part that is
 * not a period, a range that ends before it starts, ranges that overlap or more
 * than max of them. */
typedef struct sw_time_range {
  long long start_s, end_s;
} sw_time_range_t;
#define SW_BASELINE_MAX_RANGES 32
sw_status_t sw_baseline_parse(sw_ctx_t *ctx, const char *id, sw_time_range_t *r, size_t max, size_t *n);
/* Whether a baseline id is a single period (no range, no list). */
bool sw_baseline_is_period(const char *id);
/* The id of the period of the given unit holding time t ("2026-11", "2026-W45",
 * "2026-11-03"). buf needs 16 bytes. */
void sw_period_id(long long t, sw_period_unit_t unit, char *buf, size_t n);
/* Formats t as "2026-11-03T08:15:02Z" (buf needs 21 bytes). */
void sw_time_format_utc(long long t, char *buf, size_t n);
/* Parses "YYYY-MM-DDTHH:MM:SSZ" (fractional seconds allowed and dropped into frac_s). */
sw_status_t sw_time_parse_utc(sw_ctx_t *ctx, const char *s, long long *t, double *frac_s);
/* A fixed time-zone offset — "UTC", "Z", "+08:00", "+0800", "+08", "-05:00" — into
 * *zone_s, seconds east of UTC (at most 18 h). Returns 0, or -1 for anything else:
 * named zones ("Europe/Berlin") are not read, since their rules would need the
 * process-wide TZ (setenv/tzset), which a multi-threaded program may not change. */
int sw_time_zone_parse(const char *s, int *zone_s);

/* SOURCE_DATE_EPOCH (seconds since 1970, the reproducible-builds convention) in *t
 * when set (*set true), else *set false. A malformed value is SW_EUSAGE naming it: it
 * is set for reproducibility and must not be ignored. */
sw_status_t sw_source_date(sw_ctx_t *ctx, long long *t, bool *set);
/* The same formatted as "2026-11-03T08:15:02Z" into buf (21 bytes at least), for
 * the dates of a PDF; *set false (buf untouched) when unset. */
sw_status_t sw_source_date_utc(sw_ctx_t *ctx, char *buf, size_t n, bool *set);

/* ---- shards: a deterministic share of a list of work units ---- */

/* Shard index of count (index 0-based), e.g. from "--shard 2/4" (index 1, count 4). */
typedef struct sw_shard {
  unsigned index, count;
} sw_shard_t;

#define SW_SHARD_MAX 100000

/* Parses "I/N" (1 <= I <= N <= SW_SHARD_MAX); SW_EUSAGE naming what was expected. */
sw_status_t sw_shard_parse(sw_ctx_t *ctx, const char *s, sw_shard_t *out);
/* The shard of a Slurm array task: SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_COUNT
 * and SLURM_ARRAY_TASK_MIN (the index is ID - MIN), or with MIN and MAX alone
 * (count MAX - MIN + 1). *found is false outside an array job. A malformed or
 * inconsistent value is SW_EUSAGE naming the variable. */
sw_status_t sw_shard_from_env(sw_ctx_t *ctx, sw_shard_t *out, bool *found);
/* Whether work unit k (0-based, in the list's fixed order) belongs to the shard:
 * round robin, so neighbouring units (spans of one bridge) spread over the shards. */
bool sw_shard_has(const sw_shard_t *sh, size_t k);

/* ---- a pool of worker threads over a list of work items ---- */

/* The most threads a pool runs, whatever is asked for (--jobs, the CPU count). */
#define SW_POOL_MAX_THREADS 64

/* What a worker is: its index (0 on the calling thread, 1.. on the threads started,
 * always below threads), the number of workers planned, its own context (the
 * caller's verbosity and log, no failure; a failure of the worker is recorded on
 * it) and a pointer of its own, NULL until the init hook sets it. */
typedef struct sw_pool_worker {
  size_t index;
  size_t threads;
  sw_ctx_t *ctx;
  void *local;
} sw_pool_worker_t;

/* The work: n_items items, item i done by item(user, w, i). init (NULL: none) runs
 * on each worker's own thread before it takes an item (per-thread setup, a
 * workspace kept in w->local), fini (NULL: none) on that thread after its last item,
 * also when init failed (to free what it left in w->local). A failure (item or init returning other than
 * SW_OK, its message on w->ctx) stops the handing out of items: the items taken run to their end, no new one
 * is taken. */
typedef struct sw_pool_task {
  size_t n_items;
  sw_status_t (*item)(void *user, sw_pool_worker_t *w, size_t i);
  sw_status_t (*init)(void *user, sw_pool_worker_t *w);
  void (*fini)(void *user, sw_pool_worker_t *w);
  void *user;
} sw_pool_task_t;

/* The number of workers a pool runs for jobs asked for n_items items: jobs below 1
 * (a failed CPU count) is 1, never more than n_items nor SW_POOL_MAX_THREADS; 0 for
 * no items. Arrays of per-worker workspaces of this size are indexed by w->index. */
size_t sw_pool_threads(long jobs, size_t n_items);
/* Runs the task on sw_pool_threads(jobs, n) workers, the calling thread being worker
 * 0, and returns when all are done. Items are handed out one at a time in index
 * order (item i is taken only after every item before it was), each exactly once.
 * The thread array is on the heap; a thread that cannot be created (or no memory
 * for the array) leaves the work to the workers already there, down to the calling
 * thread alone. Returns SW_OK, or the first failure with its status and message
 * recorded on ctx. */
sw_status_t sw_pool_run(sw_ctx_t *ctx, const sw_pool_task_t *task, long jobs);

/* Seconds on a monotonic clock (CLOCK_MONOTONIC), for timing: benchmarks, progress. */
double sw_clock_s(void);

/* ---- files written atomically ---- */

/* A file written under a temporary name in the same folder ("DIR/.NAME.tmpPID") and
 * renamed into place on commit, so no half-written file ever has the final name.
 * Every module that writes a file uses it. */
typedef struct sw_file_tmp {
  FILE *f;
  char path[4096];
  char tmp[4096];
  int err;     /* errno of the first failed sw_file_tmp_write (0: none) */
  bool direct; /* path is a device or pipe (/dev/null, /dev/stdout): written in place */
  /* set after sw_file_tmp_open: no fsync before the rename, for the many small files of
   * one job that syncs their file system once at its end (the site's pages) */
  bool no_sync;
} sw_file_tmp_t;

/* Opens path for writing through a temporary file (a device or pipe such as
 * /dev/null or /dev/stdout is written in place, never replaced). SW_ECANTCREAT,
 * naming path and the reason, on failure (a folder included). */
sw_status_t sw_file_tmp_open(sw_ctx_t *ctx, const char *path, sw_file_tmp_t *t);
/* Flushes, syncs (unless no_sync) and renames into place; SW_EIO naming the path on a
 * write error. */
sw_status_t sw_file_tmp_commit(sw_ctx_t *ctx, sw_file_tmp_t *t);
/* Closes and removes the temporary file. Safe after a failed open or a commit. */
void sw_file_tmp_abort(sw_file_tmp_t *t);
/* Writes n bytes; false on a short write, its errno kept in t->err for the message of
 * sw_file_tmp_commit (a full disk, a file size limit). */
bool sw_file_tmp_write(sw_file_tmp_t *t, const void *data, size_t n);

/* An exclusive lock held through a lock file (flock), released by sw_lock_release or
 * by the end of the process however it ends (a SIGKILL included). */
typedef struct sw_lock {
  int fd;
} sw_lock_t;

/* Takes the lock of lock file path (created if missing; the holder's process id is
 * written in it) without waiting. SW_EBUSY naming what and the holder's pid when
 * another process holds it; SW_ECANTCREAT when the file cannot be made. */
sw_status_t sw_lock_take(sw_ctx_t *ctx, const char *path, const char *what, sw_lock_t *l);
void sw_lock_release(sw_lock_t *l);

/* mkdir -p: creates path and its missing parents (another process creating them at
 * the same time is fine). SW_ECANTCREAT naming the folder that could not be made,
 * or path when it exists but is no folder. */
sw_status_t sw_mkdir_p(sw_ctx_t *ctx, const char *path);
/* rm -rf for scratch folders: removes path and, when it is a folder, everything in it
 * (symbolic links removed, not followed); what cannot be removed stays. */
void sw_remove_tree(const char *path);

/* Version string of the program, e.g. "0.1.0". */
const char *sw_version(void);

/* Physical constants used across modules. */
#define SW_GRAVITY_MPS2 9.80665 /* standard gravity, CGPM 1901 */
#define SW_PI 3.14159265358979323846

/* ---- units of measurement that records and configurations name ---- */

/* What a unit measures. The first four are the channel kinds of records (sw_io.h,
 * sw_channel_kind_t, same order); a bridge output ratio is a strain gauge bridge's
 * output voltage over its excitation, which becomes strain only with the bridge's
 * gauge factor and arrangement (sw_bridge_strain, sw_io.h). */
typedef enum sw_quantity {
  SW_QUANTITY_STRAIN,       /* microstrain */
  SW_QUANTITY_DISPLACEMENT, /* millimetres */
  SW_QUANTITY_TEMPERATURE,  /* degrees Celsius */
  SW_QUANTITY_ACCELERATION, /* m/s² */
  SW_QUANTITY_BRIDGE_RATIO  /* V/V */
} sw_quantity_t;

/* The unit named s ("m/m", "µε", "mm", "degC", "g", "mV/V" ...): what it measures and
 * the factor to that quantity's unit above; -1 when s is no unit known here. */
int sw_unit_find(const char *s, sw_quantity_t *q, double *factor);

/* The units of quantity q, for messages ("mm, m, µm or um"). */
const char *sw_units_expected(sw_quantity_t q);

#endif
