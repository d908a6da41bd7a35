/* Ingest: record files (CSV, HDF5) found under the given paths are checked,
 * reduced to features and archived, one transaction per passage; bad ones are
 * turned away with their reason, duplicates are recognised by content. */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <fnmatch.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sw_pipeline.h"

/* A sidecar file is a few header lines. */
#define SIDECAR_MAX_BYTES (1u << 20)

typedef enum prep_kind {
  PREP_SKIP,
  PREP_DUP,
  PREP_REJECT,
  PREP_PASSAGE,
  PREP_HDF5,
  PREP_SPLIT,
  PREP_MAT
} prep_kind_t;

typedef struct ingest {
  sw_ctx_t *ctx;
  sw_archive_t *a;
  sw_extractor_t *x;
  const sw_config_t *cfg;
  sw_ingest_stats_t *st;
  const char *path; /* file being read */
  char hash[65];
  sw_status_t fatal;
  pthread_mutex_t *lock;            /* guards the archive when workers share it (NULL: alone) */
  const sw_dialect_t *dialects;     /* the configuration's, tried in order before the built-in one */
  const char *const *dialect_files; /* their file-name patterns */
  size_t n_dialects;
  const sw_column_map_t
      *sensor_kinds; /* the configuration's sensors of other kinds (dialects without a map) */
  size_t n_sensor_kinds;
  const sw_ingest_filter_t *filter; /* NULL: every record is this archive's */
  sw_hdf5_reader_t *h5;             /* the reader process of HDF5 files (shared; used in commit turn only) */
  /* what the preparation of a file found, for its commit */
  prep_kind_t kind;
  char reason[SW_MSG_MAX + 512];
  unsigned reject_span; /* span and period of a rejected record whose header was read (0, "") */
  char reject_period[16];
  sw_passage_features_t *f;
  const sw_dialect_t *mat; /* PREP_MAT: the MATLAB file's dialect */
  sw_record_t *rec;        /* PREP_SPLIT: a long record of several passages, */
  sw_index_range_t *segs;  /* the samples of each */
  size_t n_segs;
} ingest_t;

static sw_period_unit_t period_unit(const sw_config_t *cfg) {
  switch (cfg->assessment.period) {
  case SW_PERIOD_WEEK: return SW_PERIOD_UNIT_WEEK;
  case SW_PERIOD_DAY: return SW_PERIOD_UNIT_DAY;
  default: return SW_PERIOD_UNIT_MONTH;
  }
}

/* Turns a record away: logged, archived with its reason and, when its header could
 * be read, its span and period (0, NULL otherwise), counted. */
static sw_status_t reject_at(ingest_t *in, const char *hash, const char *reason, unsigned span,
                             const char *period) {
  sw_log(in->ctx, SW_LOG_WARN, "rejected %s", reason);
  in->st->rejected++;
  sw_ctx_t actx;
  sw_ctx_init(&actx);
  sw_status_t s = sw_archive_put_rejection_at(&actx, in->a, in->path, hash, reason, span, period);
  if (s != SW_OK) return sw_fail(in->ctx, s, "%s", actx.msg);
  return SW_OK;
}

static sw_status_t reject(ingest_t *in, const char *hash, const char *reason) {
  return reject_at(in, hash, reason, 0, NULL);
}

/* The span and period of a record whose header was read: false if it names none. */
static bool record_period(const ingest_t *in, const sw_record_t *r, unsigned *span, char *period, size_t n) {
  long long t;
  if (!r->span || sw_time_parse_utc(NULL, r->start_utc, &t, NULL) != SW_OK) return false;
  *span = r->span;
  sw_period_id(t, period_unit(in->cfg), period, n);
  return true;
}

/* The same for a record whose header was read. */
static sw_status_t reject_record(ingest_t *in, const char *hash, const char *reason, const sw_record_t *r) {
  char period[16] = "";
  unsigned span = 0;
  bool known = record_period(in, r, &span, period, sizeof period);
  return reject_at(in, hash, reason, known ? span : 0, known ? period : NULL);
}

/* The configuration's sensor id of span span, NULL if it has none. */
static const sw_cfg_sensor_t *cfg_sensor(const sw_config_t *cfg, unsigned span, const char *id) {
  for (unsigned i = 0; i < cfg->sensors_count; i++)
    if (cfg->sensors[i].span == span && strcmp(cfg->sensors[i].id, id) == 0) return &cfg->sensors[i];
  return NULL;
}

/* Puts a passage's features into the archive (its warnings logged first). */
static sw_status_t put_features(ingest_t *in, const sw_passage_features_t *f, const char *hash,
                                const char *where) {
  for (size_t c = 0; c < f->n_sensors; c++) {
    const sw_sensor_features_t *sf = &f->sensor[c];
    if (sf->faulty)
      sw_log(in->ctx, SW_LOG_WARN, "%s: sensor %s left out of passage %s: %s", where, sf->id, f->passage,
             sf->fault);
    if (sf->sign_disagrees) {
      /* a common installation mistake: the gauge wired the other way round, or its
       * fibre declared on the wrong side of the neutral axis */
      const sw_cfg_sensor_t *cs = cfg_sensor(in->cfg, f->span, sf->id);
      sw_log(
          in->ctx, SW_LOG_WARN,
          "%s: sensor %s: declared on fibre %s (%s under load) but reads %+.1f ue at its extreme in passage "
          "%s: wired the other way round, or the fibre declared wrong? Used turned round",
          where, sf->id, cs && cs->fibre ? cs->fibre : "?",
          sf->peak_ue >= 0 ? sw_msg("tension") : sw_msg("compression"), -sf->peak_ue, f->passage);
    }
  }
  if (f->train_disagrees)
    sw_log(in->ctx, SW_LOG_WARN, "%s: declared train %s, identified %s", where, f->declared_train,
           f->train[0] ? f->train : sw_msg("none"));
  if (strcmp(f->train, SW_TRAIN_UNKNOWN) == 0)
    sw_log(in->ctx, SW_LOG_INFO,
           "%s: passage %s: a train in no library, measured: %.2f +- %.2f m/s, %u axles in %u vehicles (%s)",
           where, f->passage, f->speed_mps, f->speed_u_mps, f->n_axles, f->n_vehicles, f->method);
  if (!f->train[0])
    sw_log(in->ctx, SW_LOG_WARN, "%s: passage %s: train not recognised%s", where, f->passage,
           isfinite(f->speed_mps)
               ? ""
               : sw_msg(", speed and axles unknown (kept for its peaks and free vibration)"));
  sw_ctx_t actx;
  sw_ctx_init(&actx);
  sw_status_t s = sw_archive_put_passage(&actx, in->a, f, in->path, hash);
  if (s == SW_EDATA) {
    char why[SW_MSG_MAX + 512];
    snprintf(why, sizeof why, "%s: %s", where, actx.msg);
    return reject_at(in, hash, why, f->span, f->period);
  }
  if (s != SW_OK) return sw_fail(in->ctx, s, "%s", actx.msg);
  in->st->ingested++;
  sw_log(in->ctx, SW_LOG_DEBUG, "%s: passage %s ingested", where, f->passage);
  return SW_OK;
}

/* Features of one parsed record: *f, or the reason it is turned away in why. */
static sw_status_t extract(ingest_t *in, const sw_record_t *r, const char *where, sw_passage_features_t **f,
                           char *why, size_t n) {
  sw_ctx_t fctx;
  sw_ctx_init(&fctx);
  sw_status_t s = sw_extract_features(&fctx, in->x, r, period_unit(in->cfg), f);
  /* a message cut at the buffer's end still names the file first */
  if (s != SW_OK && snprintf(why, n, "%s: %s", where, fctx.msg) >= (int)n) why[n - 1] = '\0';
  return s;
}

/* The filter's verdict on a record (bridge NULL: not readable as one); a record
 * claimed by nobody gets its reason in in->reason. */
static sw_ingest_claim_t claim(ingest_t *in, const char *bridge, unsigned span) {
  if (!in->filter) return SW_CLAIM_TAKE;
  char why[SW_MSG_MAX];
  why[0] = '\0';
  sw_ingest_claim_t c = in->filter->claim(in->filter->user, in->path, bridge, span, why, sizeof why);
  if (c == SW_CLAIM_REJECT) snprintf(in->reason, sizeof in->reason, "%s: %s", in->path, why);
  return c;
}

/* Features and the archive for one parsed record. */
static sw_status_t take_record(ingest_t *in, const sw_record_t *r, const char *hash, const char *where) {
  sw_passage_features_t *f = NULL;
  char why[SW_MSG_MAX + 512];
  if (extract(in, r, where, &f, why, sizeof why) != SW_OK) return reject_record(in, hash, why, r);
  sw_status_t s = put_features(in, f, hash, where);
  sw_features_destroy(f);
  return s;
}

static sw_status_t hdf5_sink(void *user, const char *source, const char *group, const sw_record_t *r,
                             sw_status_t st, const char *reason) {
  ingest_t *in = user;
  char hash[65], where[4200], key[200];
  /* a passage of an HDF5 file is known by the file's content and its group */
  snprintf(key, sizeof key, "%s:%s", in->hash, group);
  sw_sha256_hex(key, strlen(key), hash);
  snprintf(where, sizeof where, "%s:/passages/%s", source, group);
  bool known = false;
  char passage[SW_ID_MAX];
  sw_ctx_t actx;
  sw_ctx_init(&actx);
  sw_status_t s = sw_archive_find_hash(&actx, in->a, hash, &known, passage, sizeof passage);
  if (s != SW_OK) return in->fatal = sw_fail(in->ctx, s, "%s", actx.msg);
  if (known) {
    in->st->duplicates++;
    return SW_OK;
  }
  sw_ingest_claim_t cl = claim(in, st == SW_OK ? r->bridge : NULL, st == SW_OK ? r->span : 0);
  if (cl == SW_CLAIM_SKIP) return SW_OK; /* another archive's passage */
  /* HDF5 records name no channel kinds: a channel of a configured sensor of another
   * kind takes the sensor's, as in the CSV dialects without a column map */
  sw_record_t rk;
  sw_channel_kind_t *kinds = NULL;
  if (st == SW_OK && cl != SW_CLAIM_REJECT && in->n_sensor_kinds) {
    if (!(kinds = sw_calloc(in->ctx, r->n_channels ? r->n_channels : 1, sizeof *kinds)))
      return in->fatal = SW_ENOMEM;
    rk = *r;
    for (size_t c = 0; c < r->n_channels; c++) {
      kinds[c] = r->kind[c];
      for (size_t k = 0; k < in->n_sensor_kinds; k++)
        if (r->kind[c] == SW_KIND_STRAIN && strcmp(in->sensor_kinds[k].sensor, r->channel[c]) == 0)
          kinds[c] = in->sensor_kinds[k].kind;
    }
    rk.kind = kinds;
    r = &rk;
  }
  s = cl == SW_CLAIM_REJECT ? reject(in, hash, in->reason)
      : st != SW_OK         ? reject(in, hash, reason)
                            : take_record(in, r, hash, where);
  free(kinds);
  if (s != SW_OK) in->fatal = s;
  return s;
}

static int is_truth(const char *data, size_t len) {
  static const char mark[] = "# strainwatch-truth:";
  size_t off = len >= 3 && (unsigned char)data[0] == 0xEF && (unsigned char)data[1] == 0xBB ? 3 : 0;
  return len >= off + sizeof mark - 1 && memcmp(data + off, mark, sizeof mark - 1) == 0;
}

static int has_ext(const char *p, const char *ext) {
  size_t n = strlen(p), e = strlen(ext);
  return n > e && strcmp(p + n - e, ext) == 0;
}

/* The bridge and span of a "strainwatch-record 1" file from its comment header,
 * without parsing the record: false unless both are there, plainly written. */
static bool peek_header(const char *data, size_t len, char *bridge, size_t nb, unsigned *span) {
  bridge[0] = '\0';
  *span = 0;
  size_t i = len >= 3 && (unsigned char)data[0] == 0xEF && (unsigned char)data[1] == 0xBB ? 3 : 0;
  for (int lines = 0; i < len && data[i] == '#' && lines < 64; lines++) {
    const char *ln = data + i, *eol = memchr(ln, '\n', len - i);
    size_t n = eol ? (size_t)(eol - ln) : len - i;
    char buf[256];
    if (n < sizeof buf) {
      memcpy(buf, ln, n);
      buf[n] = '\0';
      char *cr = strchr(buf, '\r');
      if (cr) *cr = '\0';
      char val[128];
      unsigned u;
      char tail;
      if (sscanf(buf, "# bridge: %127s %c", val, &tail) == 1 && strlen(val) < nb)
        memcpy(bridge, val, strlen(val) + 1);
      else if (sscanf(buf, "# span: %u %c", &u, &tail) == 1)
        *span = u;
    }
    i += n + 1;
  }
  return bridge[0] && *span;
}

/* The first n bytes of a regular file (0 for anything else: a FIFO is not waited on). */
static size_t read_head(const char *path, char *buf, size_t n) {
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return 0;
  struct stat sb;
  ssize_t got = fstat(fd, &sb) == 0 && S_ISREG(sb.st_mode) ? read(fd, buf, n) : 0;
  close(fd);
  return got > 0 ? (size_t)got : 0;
}

static sw_status_t find_hash(ingest_t *in, const char *hash, bool *known, char *passage, size_t n) {
  sw_ctx_t actx;
  sw_ctx_init(&actx);
  if (in->lock) pthread_mutex_lock(in->lock);
  sw_status_t s = sw_archive_find_hash(&actx, in->a, hash, known, passage, n);
  if (in->lock) pthread_mutex_unlock(in->lock);
  if (s != SW_OK) return sw_fail(in->ctx, s, "%s", actx.msg);
  return SW_OK;
}

/* Reads a file, checks it and extracts its features, writing nothing: what it
 * found is left in in->kind (and in->f, in->reason) for ingest_commit. Runs in
 * parallel with other files' preparation. */
/* A file that could not be read as a record: another archive's when the filter says
 * so (not counted), else turned away with why. */
static void not_a_record(ingest_t *in, const char *why) {
  if (claim(in, NULL, 0) == SW_CLAIM_SKIP) {
    in->st->files--;
    return;
  }
  in->kind = PREP_REJECT;
  snprintf(in->reason, sizeof in->reason, "%s", why);
}

static sw_status_t ingest_prepare(ingest_t *in, const char *path) {
  in->path = path;
  in->f = NULL;
  in->reason[0] = '\0';
  in->reject_span = 0;
  in->reject_period[0] = '\0';
  in->kind = PREP_SKIP;
  if (has_ext(path, ".truth.csv")) return SW_OK;
  const char *base = strrchr(path, '/');
  base = base ? base + 1 : path;
  const sw_dialect_t *dl = NULL;
  for (size_t i = 0; i < in->n_dialects && !dl; i++)
    if (fnmatch(in->dialect_files[i], base, 0) == 0) dl = &in->dialects[i];
  if (dl && dl->matlab) {
    in->st->files++;
    struct stat sb;
    if (stat(path, &sb) != 0 || !S_ISREG(sb.st_mode)) {
      /* a folder, a FIFO, a device: never opened (a FIFO would wait for a writer) */
      char why[SW_MSG_MAX];
      snprintf(why, sizeof why, "%s: not a regular file, expected a MATLAB record file", path);
      sw_sha256_hex(path, strlen(path), in->hash);
      not_a_record(in, why);
      return SW_OK;
    }
    in->kind = PREP_MAT; /* read in its turn, by the reader process (v7.3 files are HDF5) */
    in->mat = dl;
    return SW_OK;
  }
  bool csv_name = has_ext(path, ".csv") || has_ext(path, ".CSV");
  if (!dl && !csv_name && sw_is_mat_file(path)) {
    /* a MATLAB file (a v7.3 one is also HDF5) that no dialect describes: its layout
     * cannot be guessed (a file named .csv is read as one, not sniffed: one open less
     * a record) */
    in->st->files++;
    sw_sha256_hex(path, strlen(path), in->hash);
    not_a_record(in, "");
    if (in->kind == PREP_REJECT)
      snprintf(in->reason, sizeof in->reason,
               "%s: a MATLAB file, but no dialect with format: matlab reads files of this name, expected one "
               "naming its variables (README, MATLAB files)",
               path);
    return SW_OK;
  }
  int h5 = !dl && sw_is_hdf5_file(path);
  if (!dl && !h5 && !csv_name) return SW_OK;
  in->st->files++;
  if (h5) {
    in->kind = PREP_HDF5; /* read in its turn: one HDF5 file may hold many passages */
    return SW_OK;
  }
  char *data = NULL;
  size_t len = 0;
  if (in->filter && !dl) {
    /* another archive's record is known by its header alone: only its first
     * kilobytes read, not hashed, not parsed */
    char head[8192], bridge[SW_ID_MAX];
    unsigned span;
    size_t hn = read_head(path, head, sizeof head);
    if (peek_header(head, hn, bridge, sizeof bridge, &span) && claim(in, bridge, span) == SW_CLAIM_SKIP) {
      in->st->files--;
      return SW_OK;
    }
  }
  sw_ctx_t rctx;
  sw_ctx_init(&rctx);
  sw_status_t s = sw_file_read_all(&rctx, path, SW_RECORD_MAX_BYTES, &data, &len);
  if (s != SW_OK) {
    /* unreadable or oversized: turned away like a bad record, known by its path */
    sw_sha256_hex(path, strlen(path), in->hash);
    not_a_record(in, rctx.msg);
    return SW_OK;
  }
  in->st->bytes += len;
  sw_sha256_hex(data, len, in->hash);
  if (is_truth(data, len)) {
    free(data);
    in->st->files--;
    return SW_OK;
  }
  bool known = false;
  char passage[SW_ID_MAX];
  s = find_hash(in, in->hash, &known, passage, sizeof passage);
  if (s != SW_OK || known) {
    free(data);
    in->kind = PREP_DUP;
    return s;
  }
  sw_dialect_t d;
  sw_dialect_default(&d);
  if (dl) d = *dl;
  if (!d.columns) {
    d.sensor_kinds = in->sensor_kinds;
    d.n_sensor_kinds = in->n_sensor_kinds;
  }
  char *side = NULL;
  size_t side_len = 0;
  if (dl && dl->sidecar_ext[0]) {
    /* the sidecar: the record's name with its extension replaced */
    char sp[4096];
    const char *dot = strrchr(base, '.');
    size_t stem = dot ? (size_t)(dot - path) : strlen(path);
    snprintf(sp, sizeof sp, "%.*s%s", (int)stem, path, dl->sidecar_ext);
    if (sw_file_read_all(&rctx, sp, SIDECAR_MAX_BYTES, &side, &side_len) != SW_OK) {
      free(data);
      in->kind = PREP_REJECT;
      snprintf(in->reason, sizeof in->reason, "%s: dialect %s needs its sidecar file: %s", path, dl->name,
               rctx.msg);
      return SW_OK;
    }
  }
  sw_record_t *r = NULL;
  s = sw_record_parse_csv(&rctx, data, len, path, &d, side, side_len, &r);
  free(data);
  free(side);
  if (s != SW_OK) {
    not_a_record(in, rctx.msg);
    return SW_OK;
  }
  sw_ingest_claim_t cl = claim(in, r->bridge, r->span);
  if (cl != SW_CLAIM_TAKE) {
    if (cl == SW_CLAIM_SKIP)
      in->st->files--;
    else
      in->kind = PREP_REJECT;
    sw_record_destroy(r);
    return SW_OK;
  }
  /* a logger's long file of several passages: split at the quiet gaps, each passage
   * extracted and archived in the commit turn */
  sw_split_options_t so;
  sw_split_options_default(&so);
  s = sw_record_split(&rctx, r, &so, &in->segs, &in->n_segs);
  if (s != SW_OK) {
    sw_record_destroy(r);
    return sw_fail(in->ctx, s, "%s: %s", path, rctx.msg);
  }
  if (in->n_segs > 1 || in->segs[0].begin > 0 || in->segs[0].end < r->n_samples) {
    in->kind = PREP_SPLIT;
    in->rec = r;
    return SW_OK;
  }
  free(in->segs);
  in->segs = NULL;
  in->kind =
      extract(in, r, path, &in->f, in->reason, sizeof in->reason) == SW_OK ? PREP_PASSAGE : PREP_REJECT;
  if (in->kind == PREP_REJECT &&
      !record_period(in, r, &in->reject_span, in->reject_period, sizeof in->reject_period))
    in->reject_span = 0;
  sw_record_destroy(r);
  return SW_OK;
}

/* The passages of a long record (in->rec, split into in->segs): each its own record,
 * known by the file's content and its samples, named by its start time (when the
 * record was named by its own) or the record's id and its number. */
static sw_status_t commit_split(ingest_t *in) {
  const sw_record_t *r = in->rec;
  bool named_by_start = strcmp(r->passage, r->start_utc) == 0;
  sw_status_t s = SW_OK;
  for (size_t i = 0; s == SW_OK && i < in->n_segs; i++) {
    char key[200], hash[65], where[4300], pid[SW_ID_MAX];
    snprintf(key, sizeof key, "%s:%zu-%zu", in->hash, in->segs[i].begin, in->segs[i].end);
    sw_sha256_hex(key, strlen(key), hash);
    bool known = false;
    char passage[SW_ID_MAX];
    s = find_hash(in, hash, &known, passage, sizeof passage);
    if (s != SW_OK) break;
    if (known) {
      in->st->duplicates++;
      continue;
    }
    if (named_by_start || strlen(r->passage) > 40)
      pid[0] = '\0'; /* named by its start below */
    else
      snprintf(pid, sizeof pid, "%.40s-%zu", r->passage, i + 1);
    sw_ctx_t rctx;
    sw_ctx_init(&rctx);
    sw_record_t *sub = NULL;
    s = sw_record_slice(&rctx, r, in->segs[i].begin, in->segs[i].end, pid, &sub);
    if (s != SW_OK) {
      s = sw_fail(in->ctx, s, "%s: %s", in->path, rctx.msg);
      break;
    }
    if (!pid[0]) snprintf(sub->passage, sizeof sub->passage, "%s", sub->start_utc);
    snprintf(where, sizeof where, "%s: passage %zu of %zu (%.1f to %.1f s)", in->path, i + 1, in->n_segs,
             (double)in->segs[i].begin / r->rate_hz, (double)in->segs[i].end / r->rate_hz);
    s = take_record(in, sub, hash, where);
    sw_record_destroy(sub);
  }
  sw_log(in->ctx, SW_LOG_INFO, "%s: %zu passages in one record, split at the quiet gaps", in->path,
         in->n_segs);
  return s;
}

/* A MATLAB file (in->path, dialect in->mat): hashed, read by the reader process, its
 * labels mapped by the dialect, then archived like a CSV record. */
static sw_status_t commit_mat(ingest_t *in) {
  sw_ctx_t rctx;
  sw_ctx_init(&rctx);
  sw_status_t s = sw_sha256_file(&rctx, in->path, in->hash);
  if (s != SW_OK) {
    sw_sha256_hex(in->path, strlen(in->path), in->hash);
    return reject(in, in->hash, rctx.msg);
  }
  struct stat sb;
  if (stat(in->path, &sb) == 0) in->st->bytes += (size_t)sb.st_size;
  bool known = false;
  char passage[SW_ID_MAX];
  if ((s = find_hash(in, in->hash, &known, passage, sizeof passage)) != SW_OK) return s;
  if (known) {
    in->st->duplicates++;
    sw_log(in->ctx, SW_LOG_INFO, "%s: already in the archive, skipped", in->path);
    return SW_OK;
  }
  sw_record_t *raw = NULL, *r = NULL;
  s = sw_hdf5_reader_read_mat(&rctx, in->h5, in->path, &in->mat->mat, &raw);
  if (s == SW_OK) s = sw_record_map_columns(&rctx, raw, in->mat, in->path, &r);
  sw_record_destroy(raw);
  if (s == SW_EDATA || s == SW_ENOINPUT) {
    /* unreadable: another archive's when the filter says so (not counted), as a CSV file */
    bool skip = claim(in, NULL, 0) == SW_CLAIM_SKIP;
    if (skip) in->st->files--;
    s = skip ? SW_OK : reject(in, in->hash, rctx.msg);
  } else if (s != SW_OK) {
    s = sw_fail(in->ctx, s, "%s", rctx.msg);
  } else {
    sw_ingest_claim_t cl = claim(in, r->bridge, r->span);
    if (cl == SW_CLAIM_SKIP) in->st->files--;
    s = cl == SW_CLAIM_TAKE     ? take_record(in, r, in->hash, in->path)
        : cl == SW_CLAIM_REJECT ? reject(in, in->hash, in->reason)
                                : SW_OK;
  }
  sw_record_destroy(r);
  return s;
}

/* Writes what ingest_prepare found into the archive, in file order. */
static sw_status_t ingest_commit(ingest_t *in) {
  sw_status_t s = SW_OK;
  switch (in->kind) {
  case PREP_SKIP: in->st->skipped++; break;
  case PREP_REJECT:
    s = reject_at(in, in->hash, in->reason, in->reject_span, in->reject_period[0] ? in->reject_period : NULL);
    break;
  case PREP_DUP:
    in->st->duplicates++;
    sw_log(in->ctx, SW_LOG_INFO, "%s: already in the archive, skipped", in->path);
    break;
  case PREP_PASSAGE: {
    /* another file of this run may have had the same content */
    bool known = false;
    char passage[SW_ID_MAX];
    s = find_hash(in, in->hash, &known, passage, sizeof passage);
    if (s == SW_OK && known) {
      in->st->duplicates++;
      sw_log(in->ctx, SW_LOG_INFO, "%s: already in the archive, skipped", in->path);
    } else if (s == SW_OK) {
      s = put_features(in, in->f, in->hash, in->path);
    }
    break;
  }
  case PREP_SPLIT: s = commit_split(in); break;
  case PREP_MAT: s = commit_mat(in); break;
  case PREP_HDF5: {
    /* HDF5 files can be large: hashed streaming, read by the HDF5 library */
    sw_ctx_t rctx;
    sw_ctx_init(&rctx);
    s = sw_sha256_file(&rctx, in->path, in->hash);
    if (s != SW_OK) {
      sw_sha256_hex(in->path, strlen(in->path), in->hash);
      s = reject(in, in->hash, rctx.msg);
      break;
    }
    struct stat sb;
    if (stat(in->path, &sb) == 0) in->st->bytes += (size_t)sb.st_size;
    in->fatal = SW_OK;
    size_t n_read = 0;
    s = sw_hdf5_reader_read(&rctx, in->h5, in->path, hdf5_sink, in, &n_read);
    if (in->fatal != SW_OK)
      s = in->fatal; /* the archive failed */
    else if (s != SW_OK && claim(in, NULL, 0) != SW_CLAIM_SKIP)
      s = reject(in, in->hash, rctx.msg); /* the file itself is broken */
    else
      s = SW_OK;
    break;
  }
  }
  sw_features_destroy(in->f);
  in->f = NULL;
  sw_record_destroy(in->rec);
  in->rec = NULL;
  free(in->segs);
  in->segs = NULL;
  in->n_segs = 0;
  return s;
}

static int cmp_str(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

_Static_assert((int)SW_CFG_GAUGE_BRIDGE_FULL_POISSON == (int)SW_BRIDGE_FULL_POISSON &&
                   (int)SW_CFG_GAUGE_BRIDGE_QUARTER == (int)SW_BRIDGE_QUARTER,
               "the configuration's bridges in the reader's order");

/* The configuration's dialects in the reader's terms (maps borrow cfg's strings). */
typedef struct dialect_set {
  sw_dialect_t *d;
  const char **files;
  sw_column_map_t *maps;
  size_t n;
  sw_column_map_t *kinds; /* the sensors of other kinds than strain, by id */
  size_t n_kinds;
} dialect_set_t;

static void copy_key(char *dst, size_t n, const char *src) { snprintf(dst, n, "%s", src ? src : ""); }

static sw_status_t dialects_build(sw_ctx_t *ctx, const sw_config_t *cfg, dialect_set_t *ds) {
  memset(ds, 0, sizeof *ds);
  size_t nmap = 0;
  for (unsigned i = 0; i < cfg->dialects_count; i++)
    nmap += cfg->dialects[i].columns_count;
  ds->d = sw_calloc(ctx, cfg->dialects_count, sizeof *ds->d);
  ds->files = sw_calloc(ctx, cfg->dialects_count, sizeof *ds->files);
  ds->maps = sw_calloc(ctx, nmap, sizeof *ds->maps);
  ds->kinds = sw_calloc(ctx, cfg->sensors_count, sizeof *ds->kinds);
  if (!ds->d || !ds->files || !ds->maps || !ds->kinds) return SW_ENOMEM;
  for (unsigned j = 0; j < cfg->sensors_count; j++) {
    const sw_cfg_sensor_t *sn = &cfg->sensors[j];
    if (sn->kind == SW_CFG_KIND_STRAIN) continue;
    sw_column_map_t *k = &ds->kinds[ds->n_kinds++];
    copy_key(k->sensor, sizeof k->sensor, sn->id);
    k->kind = sn->kind == SW_CFG_KIND_DISPLACEMENT  ? SW_KIND_DISPLACEMENT
              : sn->kind == SW_CFG_KIND_TEMPERATURE ? SW_KIND_TEMPERATURE
                                                    : SW_KIND_ACCELERATION;
  }
  size_t m = 0;
  for (unsigned i = 0; i < cfg->dialects_count; i++) {
    const sw_cfg_dialect_t *c = &cfg->dialects[i];
    sw_dialect_t *d = &ds->d[i];
    sw_dialect_default(d);
    copy_key(d->name, sizeof d->name, c->name);
    d->delimiter = strcmp(c->delimiter, "tab") == 0          ? '\t'
                   : strcmp(c->delimiter, "whitespace") == 0 ? ' '
                                                             : c->delimiter[0];
    d->decimal = c->decimal[0];
    d->header_lines = c->header_lines;
    copy_key(d->comment_prefix, sizeof d->comment_prefix, c->comment_prefix);
    d->unit_in_names = c->unit_in_names;
    d->unit = c->unit == SW_CFG_UNIT_STRAIN       ? SW_UNIT_STRAIN
              : c->unit == SW_CFG_UNIT_NANOSTRAIN ? SW_UNIT_NANOSTRAIN
                                                  : SW_UNIT_MICROSTRAIN;
    copy_key(d->time_column, sizeof d->time_column, c->time_column);
    for (unsigned k = 0; k < c->time_columns_count && k < SW_DIALECT_MAX_TIME_COLUMNS; k++)
      copy_key(d->time_columns[k], sizeof d->time_columns[k], c->time_columns[k]);
    d->n_time_columns = c->time_columns_count < SW_DIALECT_MAX_TIME_COLUMNS ? c->time_columns_count
                                                                            : SW_DIALECT_MAX_TIME_COLUMNS;
    copy_key(d->time_format, sizeof d->time_format, c->time_format);
    if (!c->time_zone || sw_time_zone_parse(c->time_zone, &d->time_zone_s) != 0)
      d->time_zone_s = 0; /* validated with the configuration */
    d->time_tolerance = c->time_tolerance;
    d->ignore_unknown_columns = c->ignore_unknown_columns;
    d->rate_hz = c->rate_hz;
    d->span = c->span;
    copy_key(d->bridge, sizeof d->bridge, c->bridge[0] ? c->bridge : cfg->bridge.name);
    copy_key(d->key_start, sizeof d->key_start, c->keys.start_utc);
    copy_key(d->key_train, sizeof d->key_train, c->keys.train);
    copy_key(d->key_speed, sizeof d->key_speed, c->keys.speed_mps);
    copy_key(d->key_passage, sizeof d->key_passage, c->keys.passage);
    copy_key(d->key_span, sizeof d->key_span, c->keys.span);
    copy_key(d->key_rate, sizeof d->key_rate, c->keys.rate_hz);
    copy_key(d->key_bridge, sizeof d->key_bridge, c->keys.bridge);
    copy_key(d->key_temperature, sizeof d->key_temperature, c->keys.temperature_c);
    copy_key(d->sidecar_ext, sizeof d->sidecar_ext, c->sidecar);
    if (c->columns_count) {
      d->columns = ds->maps + m;
      d->n_columns = c->columns_count;
      for (unsigned k = 0; k < c->columns_count; k++, m++) {
        copy_key(ds->maps[m].column, sizeof ds->maps[m].column, c->columns[k].column);
        const sw_cfg_column_t *cc = &c->columns[k];
        copy_key(ds->maps[m].sensor, sizeof ds->maps[m].sensor, cc->id ? cc->id : cc->sensor);
        ds->maps[m].ignore = cc->kind == SW_CFG_KIND_IGNORE;
        ds->maps[m].index = cc->index;
        copy_key(ds->maps[m].unit, sizeof ds->maps[m].unit, cc->unit);
        ds->maps[m].bridge = (sw_bridge_t)cc->bridge; /* the same order */
        ds->maps[m].gauge_factor = cc->gauge_factor;
        ds->maps[m].poisson = cc->poisson;
        ds->maps[m].linearised = cc->linearised;
        ds->maps[m].invert = cc->invert;
        ds->maps[m].kind = cc->kind == SW_CFG_KIND_DISPLACEMENT   ? SW_KIND_DISPLACEMENT
                           : cc->kind == SW_CFG_KIND_TEMPERATURE  ? SW_KIND_TEMPERATURE
                           : cc->kind == SW_CFG_KIND_ACCELERATION ? SW_KIND_ACCELERATION
                                                                  : SW_KIND_STRAIN;
      }
    }
    d->time_index = c->time_index;
    if (c->time_index) snprintf(d->time_column, sizeof d->time_column, "column %u", c->time_index);
    copy_key(d->rate_from, sizeof d->rate_from, c->rate_from);
    if (c->format == SW_CFG_FORMAT_MATLAB && c->matlab) {
      d->matlab = true;
      copy_key(d->mat.labels, sizeof d->mat.labels, c->matlab->labels);
      copy_key(d->mat.data, sizeof d->mat.data, c->matlab->data);
      copy_key(d->mat.rate, sizeof d->mat.rate, c->matlab->rate);
      copy_key(d->mat.time, sizeof d->mat.time, c->matlab->time);
      copy_key(d->mat.start, sizeof d->mat.start, c->matlab->start);
      d->mat.rate_hz = c->rate_hz;
    }
    ds->files[i] = c->files;
    if (!d->columns) {
      d->sensor_kinds = ds->kinds;
      d->n_sensor_kinds = ds->n_kinds;
    }
  }
  ds->n = cfg->dialects_count;
  return SW_OK;
}

static void dialects_free(dialect_set_t *ds) {
  free(ds->d);
  free(ds->files);
  free(ds->maps);
  free(ds->kinds);
}

/* Depth bound of folder recursion (symbolic links are not followed anyway). */
#define MAX_DEPTH 32

typedef struct file_list {
  char **path;
  size_t n, cap;
} file_list_t;

static sw_status_t list_add(sw_ctx_t *ctx, file_list_t *l, const char *p) {
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 256;
    char **np = sw_realloc(ctx, l->path, cap, sizeof *np);
    if (!np) return SW_ENOMEM;
    l->path = np;
    l->cap = cap;
  }
  l->path[l->n] = sw_strdup(ctx, p);
  if (!l->path[l->n]) return SW_ENOMEM;
  l->n++;
  return SW_OK;
}

/* The files under path in name order (a file itself, or a folder's tree). */
static sw_status_t collect(sw_ctx_t *ctx, const char *path, int depth, file_list_t *out) {
  struct stat sb;
  if (stat(path, &sb) != 0 || !S_ISDIR(sb.st_mode))
    return list_add(ctx, out, path); /* errors reported when read */
  if (depth > MAX_DEPTH) return SW_OK;
  DIR *dir = opendir(path);
  if (!dir) {
    sw_log(ctx, SW_LOG_WARN, "%s: cannot open folder: %s", path, strerror(errno));
    return SW_OK;
  }
  file_list_t here = {NULL, 0, 0};
  struct dirent *e;
  sw_status_t s = SW_OK;
  while (s == SW_OK && (e = readdir(dir))) {
    if (e->d_name[0] == '.') continue; /* ., .., hidden and temporary files */
    size_t len = strlen(path) + strlen(e->d_name) + 2;
    char *full = sw_calloc(ctx, len, 1);
    if (!full) {
      s = SW_ENOMEM;
      break;
    }
    snprintf(full, len, "%s/%s", path, e->d_name);
    struct stat lb;
    if (lstat(full, &lb) == 0 && !S_ISLNK(lb.st_mode))
      s = list_add(ctx, &here, full); /* links are not followed */
    free(full);
  }
  closedir(dir);
  if (s == SW_OK && here.n)
    qsort(here.path, here.n, sizeof *here.path, cmp_str); /* empty folder: path is NULL */
  for (size_t i = 0; s == SW_OK && i < here.n; i++)
    s = collect(ctx, here.path[i], depth + 1, out);
  for (size_t i = 0; i < here.n; i++)
    free(here.path[i]);
  free(here.path);
  return s;
}

/* Shared by the workers: the file list, the turn of the next commit, the archive. */
typedef struct pool {
  const file_list_t *files;
  size_t turn; /* file whose results go into the archive next */
  pthread_mutex_t lock;
  pthread_cond_t cv;
  pthread_mutex_t alock; /* the archive connection */
  sw_status_t fatal;
  sw_archive_t *a;
  const sw_config_t *cfg;
  sw_ingest_stats_t *stats;
  const dialect_set_t *ds;
  const sw_ingest_filter_t *filter;
  sw_hdf5_reader_t *h5;
  sw_extractor_t *const *x; /* one per worker */
} pool_t;

/* File i, on a worker of sw_pool_run (files are handed out in order): read,
 * checked and reduced to features in parallel with the other workers; its results
 * go into the archive in file order (the worker waits for its turn), so the
 * archive is the same whatever the number of workers. Rejections are logged on the
 * worker's context, which has the caller's log. */
static sw_status_t ingest_file(void *arg, sw_pool_worker_t *w, size_t i) {
  pool_t *p = arg;
  pthread_mutex_lock(&p->lock);
  int stop = p->fatal != SW_OK;
  pthread_mutex_unlock(&p->lock);
  if (stop) return SW_OK; /* taken after the failure: left alone */
  sw_ctx_t *ctx = w->ctx;
  sw_ctx_clear(ctx);
  sw_ingest_stats_t st;
  memset(&st, 0, sizeof st);
  ingest_t in;
  memset(&in, 0, sizeof in);
  in.ctx = ctx;
  in.a = p->a;
  in.x = p->x[w->index];
  in.cfg = p->cfg;
  in.st = &st;
  in.lock = &p->alock;
  in.dialects = p->ds->d;
  in.dialect_files = p->ds->files;
  in.n_dialects = p->ds->n;
  in.sensor_kinds = p->ds->kinds;
  in.n_sensor_kinds = p->ds->n_kinds;
  in.filter = p->filter;
  in.h5 = p->h5;
  sw_status_t s = ingest_prepare(&in, p->files->path[i]);
  /* commit in this file's turn; the other workers prepare the next files */
  pthread_mutex_lock(&p->lock);
  while (p->turn != i && p->fatal == SW_OK)
    pthread_cond_wait(&p->cv, &p->lock);
  int go = p->fatal == SW_OK;
  pthread_mutex_unlock(&p->lock);
  if (s == SW_OK && go) {
    pthread_mutex_lock(&p->alock);
    in.lock = NULL; /* held already */
    s = ingest_commit(&in);
    pthread_mutex_unlock(&p->alock);
  }
  sw_features_destroy(in.f);
  pthread_mutex_lock(&p->lock);
  p->stats->files += st.files;
  p->stats->ingested += st.ingested;
  p->stats->duplicates += st.duplicates;
  p->stats->rejected += st.rejected;
  p->stats->skipped += st.skipped;
  p->stats->bytes += st.bytes;
  int first = s != SW_OK && p->fatal == SW_OK;
  if (first) p->fatal = s;
  p->turn = i + 1;
  pthread_cond_broadcast(&p->cv);
  pthread_mutex_unlock(&p->lock);
  /* only the first failure in file order is reported: the others follow from it */
  return first ? s : SW_OK;
}

sw_status_t sw_ingest_paths(sw_ctx_t *ctx, sw_archive_t *a, sw_extractor_t *const *x, size_t n_workers,
                            const sw_config_t *cfg, const sw_ingest_filter_t *filter,
                            const char *const *paths, size_t n_paths, sw_ingest_stats_t *stats) {
  memset(stats, 0, sizeof *stats);
  file_list_t files = {NULL, 0, 0};
  dialect_set_t ds;
  sw_status_t s = dialects_build(ctx, cfg, &ds);
  for (size_t i = 0; s == SW_OK && i < n_paths; i++)
    s = collect(ctx, paths[i], 0, &files);
  if (s == SW_OK && files.n) {
    pool_t p = {&files,
                0,
                PTHREAD_MUTEX_INITIALIZER,
                PTHREAD_COND_INITIALIZER,
                PTHREAD_MUTEX_INITIALIZER,
                SW_OK,
                a,
                cfg,
                stats,
                &ds,
                filter,
                NULL,
                x};
    s = sw_hdf5_reader_create(ctx, &p.h5);
    if (s == SW_OK) {
      /* x holds n_workers extractors (0 workers: one, x[0]); the pool runs no more */
      sw_pool_task_t task = {files.n, ingest_file, NULL, NULL, &p};
      s = sw_pool_run(ctx, &task, n_workers > SW_POOL_MAX_THREADS ? SW_POOL_MAX_THREADS : (long)n_workers);
    }
    sw_hdf5_reader_destroy(p.h5);
    pthread_mutex_destroy(&p.lock);
    pthread_mutex_destroy(&p.alock);
    pthread_cond_destroy(&p.cv);
  }
  for (size_t i = 0; i < files.n; i++)
    free(files.path[i]);
  free(files.path);
  dialects_free(&ds);
  return s;
}
