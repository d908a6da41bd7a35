/* HDF5 (and MATLAB) files read in a child process. libhdf5 1.10 can crash, or allocate gigabytes,
 * on a damaged file before any check of the reader can see the damage (the cases
 * are in tests/fuzz/libhdf5-faults): one such file from the field would stop every
 * nightly ingest at the same place. So the reading happens in a forked child with a
 * memory and a time limit, which streams each passage back through a pipe; a crash
 * or a limit of the child ends that file with a rejection, and the parent goes on.
 * The child serves file after file (a fork per file of a large process costs more
 * than the reading); a new one is started after one is lost. MAT files go the same
 * way (v7.3 files are HDF5, read by libhdf5 through libmatio): a request says which
 * reader to run, and the one record of a MAT file comes back as a passage does. */
#define _GNU_SOURCE /* F_SETPIPE_SZ */
#include <errno.h>
#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sw_io.h"

enum { MSG_RECORD = 1, MSG_BROKEN = 2, MSG_END = 3 };
enum { REQ_HDF5 = 1, REQ_MAT = 2 };

/* What the parent asks: a kind, then the path's bytes and, for a MAT file, the
 * layout's (a fixed-size struct of this same program). */
typedef struct req_head {
  uint32_t kind, path_len, timeout_s;
} req_head_t;

/* What the child sends: a kind, then the fields; every string with its length. */
typedef struct msg_head {
  uint32_t kind;
  int32_t status;
  uint32_t group_len, text_len;
  uint64_t n_channels, n_samples;
} msg_head_t;

typedef struct msg_meta {
  char bridge[SW_ID_MAX], passage[SW_ID_MAX], start_utc[32], train[SW_ID_MAX];
  uint32_t span;
  double rate_hz, speed_mps, temperature_c;
} msg_meta_t;

static bool put(int fd, const void *p, size_t n) {
  const char *c = p;
  while (n) {
    ssize_t w = write(fd, c, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    c += w, n -= (size_t)w;
  }
  return true;
}

static bool get(int fd, void *p, size_t n) {
  char *c = p;
  while (n) {
    ssize_t r = read(fd, c, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    c += r, n -= (size_t)r;
  }
  return true;
}

/* One message: a record (r) or a broken one (status and reason). */
static bool send_record(int fd, const char *group, const sw_record_t *r, sw_status_t st, const char *reason) {
  msg_head_t h = {r ? MSG_RECORD : MSG_BROKEN, (int32_t)st,
                  (uint32_t)strlen(group),     (uint32_t)(reason ? strlen(reason) : 0),
                  r ? r->n_channels : 0,       r ? r->n_samples : 0};
  bool ok = put(fd, &h, sizeof h) && put(fd, group, h.group_len) && put(fd, reason ? reason : "", h.text_len);
  if (ok && r) {
    msg_meta_t m;
    memset(&m, 0, sizeof m);
    memcpy(m.bridge, r->bridge, sizeof m.bridge);
    memcpy(m.passage, r->passage, sizeof m.passage);
    memcpy(m.start_utc, r->start_utc, sizeof m.start_utc);
    memcpy(m.train, r->train, sizeof m.train);
    m.span = r->span;
    m.rate_hz = r->rate_hz;
    m.speed_mps = r->speed_mps;
    m.temperature_c = r->temperature_c;
    ok = put(fd, &m, sizeof m) && put(fd, r->channel, r->n_channels * sizeof *r->channel) &&
         put(fd, r->ue, r->n_channels * r->n_samples * sizeof *r->ue);
  }
  return ok;
}

static sw_status_t child_sink(void *user, const char *source, const char *group, const sw_record_t *r,
                              sw_status_t st, const char *reason) {
  (void)source;
  return send_record(*(int *)user, group, r, st, reason) ? SW_OK : SW_EIO; /* the parent went away: stop */
}

/* A MAT file: its record (if read), then the end message's status. */
static sw_status_t child_mat(sw_ctx_t *ctx, int fd, const char *path, const sw_mat_layout_t *layout) {
  sw_record_t *r = NULL;
  sw_status_t st = sw_record_read_mat(ctx, path, layout, &r);
  if (st == SW_OK && !send_record(fd, "", r, SW_OK, NULL)) st = SW_EIO;
  sw_record_destroy(r);
  return st;
}

/* The child: limits, then file after file as the parent asks (a request head, the
 * path's bytes and a MAT file's layout on the request pipe), each with its time limit
 * and an end message; ends when the parent closes the request pipe. Never returns. */
static void child(int req, int fd) {
  signal(SIGPIPE, SIG_DFL);
  signal(SIGALRM, SIG_DFL); /* the time limit ends it even if the parent ignored SIGALRM */
#ifndef __SANITIZE_ADDRESS__
  /* memory: what the process has now and 3 GiB more (the reader's own bounds are
   * 64 MiB a chunk and 512 MiB of samples a passage); not under AddressSanitizer,
   * whose shadow memory already exceeds any such limit */
  long pages = 0;
  FILE *f = fopen("/proc/self/statm", "r");
  if (f && fscanf(f, "%ld", &pages) == 1) {
    struct rlimit rl;
    rl.rlim_cur = rl.rlim_max = (rlim_t)pages * (rlim_t)sysconf(_SC_PAGESIZE) + ((rlim_t)3 << 30);
    setrlimit(RLIMIT_AS, &rl);
  }
  if (f) fclose(f);
#endif
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* per thread: this one may have had it on */
  for (;;) {
    req_head_t q;
    char path[4096];
    sw_mat_layout_t layout;
    if (!get(req, &q, sizeof q) || q.path_len >= sizeof path || !get(req, path, q.path_len) ||
        (q.kind == REQ_MAT && !get(req, &layout, sizeof layout)))
      _exit(0);
    path[q.path_len] = '\0';
    alarm(q.timeout_s);
    sw_ctx_t ctx;
    sw_ctx_init(&ctx);
    ctx.verbosity = SW_QUIET;
    sw_status_t st = q.kind == REQ_MAT ? child_mat(&ctx, fd, path, &layout)
                                       : sw_record_read_hdf5(&ctx, path, child_sink, &fd);
    alarm(0);
    msg_head_t h = {MSG_END, (int32_t)st, 0, st ? (uint32_t)strlen(ctx.msg) : 0, 0, 0};
    if (!put(fd, &h, sizeof h) || !put(fd, ctx.msg, h.text_len)) _exit(1);
  }
}

/* A string of n bytes from the child (bounded), NUL-terminated. */
static bool get_text(int fd, uint32_t n, char *buf, size_t cap) {
  if (n >= cap) return false;
  if (!get(fd, buf, n)) return false;
  buf[n] = '\0';
  return true;
}

struct sw_hdf5_reader {
  pid_t pid; /* 0: none running */
  int req, resp;
};

sw_status_t sw_hdf5_reader_create(sw_ctx_t *ctx, sw_hdf5_reader_t **out) {
  *out = sw_calloc(ctx, 1, sizeof **out);
  if (!*out) return SW_ENOMEM;
  (*out)->req = (*out)->resp = -1;
  return SW_OK;
}

/* Ends the child (if any) and returns how it ended in *ws. */
static void reader_stop(sw_hdf5_reader_t *h, bool kill_it, int *ws) {
  *ws = 0;
  if (h->req >= 0) close(h->req);
  if (h->resp >= 0) close(h->resp);
  h->req = h->resp = -1;
  if (!h->pid) return;
  if (kill_it) kill(h->pid, SIGKILL);
  while (waitpid(h->pid, ws, 0) < 0 && errno == EINTR) {
  }
  h->pid = 0;
}

void sw_hdf5_reader_destroy(sw_hdf5_reader_t *h) {
  if (!h) return;
  int ws;
  reader_stop(h, false, &ws); /* the closed request pipe ends it */
  free(h);
}

static sw_status_t reader_start(sw_ctx_t *ctx, sw_hdf5_reader_t *h, const char *path) {
  int rq[2], rs[2];
  if (pipe(rq) != 0) return sw_fail(ctx, SW_EIO, "%s: cannot make a pipe: %s", path, strerror(errno));
  if (pipe(rs) != 0) {
    close(rq[0]), close(rq[1]);
    return sw_fail(ctx, SW_EIO, "%s: cannot make a pipe: %s", path, strerror(errno));
  }
  /* a passage in a few writes, not fifty 64 kB turns of the two processes (best
   * effort: the system's pipe-max-size, 1 MiB by default, may cap it) */
  if (fcntl(rs[1], F_SETPIPE_SZ, 1 << 22) < 0) (void)fcntl(rs[1], F_SETPIPE_SZ, 1 << 20);
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) {
    close(rq[0]), close(rq[1]), close(rs[0]), close(rs[1]);
    return sw_fail(ctx, SW_EIO, "%s: cannot start the HDF5 reader: %s", path, strerror(errno));
  }
  if (pid == 0) {
    close(rq[1]), close(rs[0]);
    child(rq[0], rs[1]);
  }
  close(rq[0]), close(rs[1]);
  /* the parent's ends are not inherited by later children (of this reader or others) */
  fcntl(rq[1], F_SETFD, FD_CLOEXEC);
  fcntl(rs[0], F_SETFD, FD_CLOEXEC);
  h->pid = pid, h->req = rq[1], h->resp = rs[0];
  return SW_OK;
}

/* Sends a request for path (kind, and a MAT file's layout), starting a child if none
 * runs; *timeout_s gets the file's time limit. reader names the child in messages. */
static sw_status_t request(sw_ctx_t *ctx, sw_hdf5_reader_t *h, uint32_t kind, const char *path,
                           const sw_mat_layout_t *layout, const char *reader, uint32_t *timeout_s) {
  struct stat sb;
  if (stat(path, &sb) != 0) return sw_fail(ctx, SW_ENOINPUT, "%s: cannot open: %s", path, strerror(errno));
  *timeout_s = 60u + (uint32_t)((unsigned long long)sb.st_size / (5u << 20)); /* 60 s and 5 MB/s */
  uint32_t n = (uint32_t)strlen(path);
  if (n >= 4096) return sw_fail(ctx, SW_ENOINPUT, "%.80s...: path too long", path);
  if (!h->pid) {
    sw_status_t st = reader_start(ctx, h, path);
    if (st) return st;
  }
  req_head_t q = {kind, n, *timeout_s};
  if (!put(h->req, &q, sizeof q) || !put(h->req, path, n) ||
      (layout && !put(h->req, layout, sizeof *layout))) {
    int ws;
    reader_stop(h, true, &ws);
    return sw_fail(ctx, SW_EIO, "%s: the %s is gone", path, reader);
  }
  return SW_OK;
}

/* A message's head and its two strings (bounded); false if the child is gone. */
static bool recv_head(int fd, msg_head_t *mh, char *group, size_t group_cap, char *text, size_t text_cap) {
  return get(fd, mh, sizeof *mh) && get_text(fd, mh->group_len, group, group_cap) &&
         get_text(fd, mh->text_len, text, text_cap);
}

/* The status of an end message, its text the message of a failure. */
static sw_status_t end_status(sw_ctx_t *ctx, const msg_head_t *mh, const char *text, const char *path,
                              const char *reader) {
  sw_status_t end = (sw_status_t)mh->status;
  if (end != SW_OK && end < SW_STATUS_COUNT)
    sw_fail(ctx, end, "%s", text);
  else if (end != SW_OK)
    end = sw_fail(ctx, SW_ESOFTWARE, "%s: the %s ended oddly", path, reader);
  return end;
}

/* What a record from the child may hold: the bounds of its reader. */
typedef struct bounds {
  uint64_t channels, samples, values;
} bounds_t;

/* The record whose head is mh: its size within b before anything is allocated, then
 * its fields. *out NULL (and SW_OK) if the stream is broken; SW_ENOMEM. */
static sw_status_t recv_record(sw_ctx_t *ctx, int fd, const msg_head_t *mh, const bounds_t *b,
                               sw_record_t **out) {
  *out = NULL;
  msg_meta_t m;
  if (mh->kind != MSG_RECORD || mh->n_channels == 0 || mh->n_channels > b->channels ||
      mh->n_samples > b->samples || mh->n_channels * mh->n_samples > b->values || !get(fd, &m, sizeof m))
    return SW_OK;
  sw_record_t *r = NULL;
  sw_status_t st = sw_record_create(ctx, (size_t)mh->n_channels, (size_t)mh->n_samples, &r);
  if (st) return st;
  memcpy(r->bridge, m.bridge, sizeof r->bridge);
  memcpy(r->passage, m.passage, sizeof r->passage);
  memcpy(r->start_utc, m.start_utc, sizeof r->start_utc);
  memcpy(r->train, m.train, sizeof r->train);
  r->bridge[sizeof r->bridge - 1] = r->passage[sizeof r->passage - 1] = '\0';
  r->start_utc[sizeof r->start_utc - 1] = r->train[sizeof r->train - 1] = '\0';
  r->span = m.span;
  r->rate_hz = m.rate_hz;
  r->speed_mps = m.speed_mps;
  r->temperature_c = m.temperature_c;
  if (!get(fd, r->channel, r->n_channels * sizeof *r->channel) ||
      !get(fd, r->ue, r->n_channels * r->n_samples * sizeof *r->ue)) {
    sw_record_destroy(r);
    return SW_OK;
  }
  for (size_t c = 0; c < r->n_channels; c++)
    r->channel[c][SW_ID_MAX - 1] = '\0';
  *out = r;
  return SW_OK;
}

/* How the child's loss is told: the words for a time-out, a crash and another end,
 * and what follows each message ("; read 3 passage(s) before" or ""). */
typedef struct loss_words {
  const char *slow, *crashed, *stopped, *tail;
} loss_words_t;

/* The message of a child that ended (ws, after reader_stop) without finishing a file. */
static sw_status_t lost(sw_ctx_t *ctx, int ws, const char *path, uint32_t timeout_s, const loss_words_t *w) {
  if (WIFSIGNALED(ws) && WTERMSIG(ws) == SIGALRM)
    return sw_fail(ctx, SW_EDATA, "%s: the %s took more than %u s on this file (damaged?)%s", path, w->slow,
                   (unsigned)timeout_s, w->tail);
  if (WIFSIGNALED(ws) && WTERMSIG(ws) != SIGKILL)
    return sw_fail(ctx, SW_EDATA, "%s: the %s failed on this file (%s): the file is damaged%s", path,
                   w->crashed, strsignal(WTERMSIG(ws)), w->tail);
  return sw_fail(ctx, SW_EDATA, "%s: the %s stopped without finishing (out of memory on a damaged file?)%s",
                 path, w->stopped, w->tail);
}

sw_status_t sw_hdf5_reader_read(sw_ctx_t *ctx, sw_hdf5_reader_t *h, const char *path, sw_record_sink_t fn,
                                void *user, size_t *n_passages) {
  *n_passages = 0;
  uint32_t timeout_s;
  sw_status_t st = request(ctx, h, REQ_HDF5, path, NULL, "HDF5 reader", &timeout_s), end = SW_OK;
  if (st) return st;
  const bounds_t b = {SW_HDF5_MAX_CHANNELS, SW_HDF5_MAX_SAMPLES, SW_HDF5_MAX_VALUES};
  bool ended = false;
  char group[1024], *text = malloc(SW_MSG_MAX + 1024);
  while (text && st == SW_OK && !ended) {
    msg_head_t mh;
    if (!recv_head(h->resp, &mh, group, sizeof group, text, SW_MSG_MAX + 1024)) break; /* the child is gone */
    if (mh.kind == MSG_END) {
      ended = true;
      end = end_status(ctx, &mh, text, path, "HDF5 reader");
      break;
    }
    if (mh.kind == MSG_BROKEN) {
      st = fn(user, path, group, NULL,
              mh.status > 0 && mh.status < SW_STATUS_COUNT ? (sw_status_t)mh.status : SW_EDATA, text);
      continue;
    }
    sw_record_t *r = NULL;
    st = recv_record(ctx, h->resp, &mh, &b, &r);
    if (st || !r) break;
    st = fn(user, path, group, r, SW_OK, NULL);
    sw_record_destroy(r);
    if (st == SW_OK) (*n_passages)++;
  }
  free(text);
  if (ended && st == SW_OK) return end; /* the child waits for the next file */
  /* lost, or the file left half read: this child ends, the next file gets a new one */
  int ws = 0;
  reader_stop(h, true, &ws);
  if (st != SW_OK) return st; /* the sink's own failure (the archive) */
  if (!text) return SW_ENOMEM;
  char tail[64];
  snprintf(tail, sizeof tail, "; read %zu passage(s) before", *n_passages);
  const loss_words_t w = {"HDF5 library", "HDF5 library", "HDF5 reader", tail};
  return lost(ctx, ws, path, timeout_s, &w);
}

sw_status_t sw_hdf5_reader_read_mat(sw_ctx_t *ctx, sw_hdf5_reader_t *h, const char *path,
                                    const sw_mat_layout_t *layout, sw_record_t **out) {
  *out = NULL;
  uint32_t timeout_s;
  sw_status_t st = request(ctx, h, REQ_MAT, path, layout, "MATLAB reader", &timeout_s), end = SW_OK;
  if (st) return st;
  const bounds_t b = {SW_RECORD_MAX_CHANNELS, SW_RECORD_MAX_SAMPLES, SW_RECORD_MAX_VALUES};
  bool ended = false;
  char group[1024], *text = malloc(SW_MSG_MAX + 1024);
  sw_record_t *r = NULL;
  while (text && st == SW_OK && !ended) {
    msg_head_t mh;
    if (!recv_head(h->resp, &mh, group, sizeof group, text, SW_MSG_MAX + 1024)) break;
    if (mh.kind == MSG_END) {
      ended = true;
      end = end_status(ctx, &mh, text, path, "MATLAB reader");
      break;
    }
    if (mh.kind != MSG_RECORD || r) break; /* one record a MAT file, no broken groups */
    st = recv_record(ctx, h->resp, &mh, &b, &r);
    if (st == SW_OK && !r) break;
  }
  free(text);
  if (ended && st == SW_OK) {
    if (end == SW_OK && !r)
      end = sw_fail(ctx, SW_ESOFTWARE, "%s: the MATLAB reader ended without a record", path);
    if (end != SW_OK) {
      sw_record_destroy(r);
      return end;
    }
    *out = r;
    return SW_OK;
  }
  sw_record_destroy(r);
  int ws = 0;
  reader_stop(h, true, &ws);
  if (st != SW_OK) return st;
  if (!text) return SW_ENOMEM;
  const loss_words_t w = {"MATLAB reader", "MATLAB reader", "MATLAB reader", ""};
  return lost(ctx, ws, path, timeout_s, &w);
}

sw_status_t sw_record_read_hdf5_isolated(sw_ctx_t *ctx, const char *path, sw_record_sink_t fn, void *user,
                                         size_t *n_passages) {
  sw_hdf5_reader_t *h = NULL;
  *n_passages = 0;
  sw_status_t st = sw_hdf5_reader_create(ctx, &h);
  if (st == SW_OK) st = sw_hdf5_reader_read(ctx, h, path, fn, user, n_passages);
  sw_hdf5_reader_destroy(h);
  return st;
}
