/* HDF5 files read in a child process. libhdf5 1.10 can crash, or allocate gigabytes,
 * on a damaged file before any check of the reader can see the damage (the cases
 * are in tests/fuzz/libhdf5-faults): one such file from the field would stop every
 * nightly ingest at the same place. So the reading happens in a forked child with a
 * memory and a time limit, which streams each passage back through a pipe; a crash
 * or a limit of the child ends that file with a rejection, and the parent goes on.
 * The child serves file after file (a fork per file of a large process costs more
 * than the reading); a new one is started after one is lost. */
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

static sw_status_t child_sink(void *user, const char *source, const char *group, const sw_record_t *r,
                              sw_status_t st, const char *reason) {
  (void)source;
  int fd = *(int *)user;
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
  return ok ? SW_OK : SW_EIO; /* the parent went away: stop */
}

/* The child: limits, then file after file as the parent asks (a path's length and
 * bytes on the request pipe), each with its time limit and an end message; ends when
 * the parent closes the request pipe. Never returns. */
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
    uint32_t n, timeout_s;
    char path[4096];
    if (!get(req, &n, sizeof n) || n >= sizeof path || !get(req, &timeout_s, sizeof timeout_s) ||
        !get(req, path, n))
      _exit(0);
    path[n] = '\0';
    alarm(timeout_s);
    sw_ctx_t ctx;
    sw_ctx_init(&ctx);
    ctx.verbosity = SW_QUIET;
    sw_status_t st = sw_record_read_hdf5(&ctx, path, child_sink, &fd);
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

sw_status_t sw_hdf5_reader_read(sw_ctx_t *ctx, sw_hdf5_reader_t *h, const char *path, sw_record_sink_t fn,
                                void *user, size_t *n_passages) {
  *n_passages = 0;
  struct stat sb;
  if (stat(path, &sb) != 0) return sw_fail(ctx, SW_ENOINPUT, "%s: cannot open: %s", path, strerror(errno));
  uint32_t timeout_s = 60u + (uint32_t)((unsigned long long)sb.st_size / (5u << 20)); /* 60 s and 5 MB/s */
  uint32_t n = (uint32_t)strlen(path);
  if (n >= 4096) return sw_fail(ctx, SW_ENOINPUT, "%.80s...: path too long", path);
  if (!h->pid) {
    sw_status_t st = reader_start(ctx, h, path);
    if (st) return st;
  }
  if (!put(h->req, &n, sizeof n) || !put(h->req, &timeout_s, sizeof timeout_s) || !put(h->req, path, n)) {
    int ws;
    reader_stop(h, true, &ws);
    return sw_fail(ctx, SW_EIO, "%s: the HDF5 reader is gone", path);
  }
  sw_status_t st = SW_OK, end = SW_OK;
  bool ended = false;
  char group[1024], *text = malloc(SW_MSG_MAX + 1024);
  sw_record_t *r = NULL;
  while (text && st == SW_OK && !ended) {
    msg_head_t mh;
    if (!get(h->resp, &mh, sizeof mh)) break; /* the child is gone */
    if (!get_text(h->resp, mh.group_len, group, sizeof group) ||
        !get_text(h->resp, mh.text_len, text, SW_MSG_MAX + 1024))
      break;
    if (mh.kind == MSG_END) {
      ended = true;
      end = (sw_status_t)mh.status;
      if (end != SW_OK && end < SW_STATUS_COUNT)
        sw_fail(ctx, end, "%s", text);
      else if (end != SW_OK)
        end = sw_fail(ctx, SW_ESOFTWARE, "%s: the HDF5 reader ended oddly", path);
      break;
    }
    if (mh.kind == MSG_BROKEN) {
      st = fn(user, path, group, NULL,
              mh.status > 0 && mh.status < SW_STATUS_COUNT ? (sw_status_t)mh.status : SW_EDATA, text);
      continue;
    }
    /* a record: its size within the reader's own bounds before anything is allocated */
    msg_meta_t m;
    if (mh.kind != MSG_RECORD || mh.n_channels == 0 || mh.n_channels > SW_HDF5_MAX_CHANNELS ||
        mh.n_samples > SW_HDF5_MAX_SAMPLES || mh.n_channels * mh.n_samples > SW_HDF5_MAX_VALUES ||
        !get(h->resp, &m, sizeof m))
      break;
    st = sw_record_create(ctx, (size_t)mh.n_channels, (size_t)mh.n_samples, &r);
    if (st) break;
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
    if (!get(h->resp, r->channel, r->n_channels * sizeof *r->channel) ||
        !get(h->resp, r->ue, r->n_channels * r->n_samples * sizeof *r->ue)) {
      sw_record_destroy(r);
      r = NULL;
      break;
    }
    for (size_t c = 0; c < r->n_channels; c++)
      r->channel[c][SW_ID_MAX - 1] = '\0';
    st = fn(user, path, group, r, SW_OK, NULL);
    sw_record_destroy(r);
    r = NULL;
    if (st == SW_OK) (*n_passages)++;
  }
  free(text);
  if (ended && st == SW_OK) return end; /* the child waits for the next file */
  /* lost, or the file left half read: this child ends, the next file gets a new one */
  int ws = 0;
  reader_stop(h, true, &ws);
  if (st != SW_OK) return st; /* the sink's own failure (the archive) */
  if (!text) return SW_ENOMEM;
  if (WIFSIGNALED(ws) && WTERMSIG(ws) == SIGALRM)
    return sw_fail(ctx, SW_EDATA,
                   "%s: the HDF5 library took more than %u s on this file (damaged?); read %zu passage(s) "
                   "before",
                   path, (unsigned)timeout_s, *n_passages);
  if (WIFSIGNALED(ws) && WTERMSIG(ws) != SIGKILL)
    return sw_fail(
        ctx, SW_EDATA,
        "%s: the HDF5 library failed on this file (%s): the file is damaged; read %zu passage(s) before",
        path, strsignal(WTERMSIG(ws)), *n_passages);
  return sw_fail(ctx, SW_EDATA,
                 "%s: the HDF5 reader stopped without finishing (out of memory on a damaged file?); read %zu "
                 "passage(s) before",
                 path, *n_passages);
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
