/* HDF5 records: round trip bit for bit, the same bytes for the same records (also from
 * another process), atomic writing, the writer's refusals, and every malformed file
 * the reader must refuse -- naming the file, the group and the field -- without
 * crashing, leaking a handle or giving up on the other groups. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, posix_spawn, nanosleep */

#include <dirent.h>
#include <float.h>
#include <hdf5.h>
#include <math.h>
#include <spawn.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "check.h"
#include "sw_io.h"

static char tmpdir[256]; /* this run's scratch folder */

static void path_in(char *buf, size_t n, const char *name) { snprintf(buf, n, "%s/%s", tmpdir, name); }

/* ---- records ---- */

/* A record whose every sample differs, with values that a lossy path would change:
 * negative zero, subnormals, the largest double, many significant digits. */
static sw_record_t *make_record(size_t nc, size_t ns, unsigned seed, const char *passage, bool declared) {
  sw_record_t *r = NULL;
  if (sw_record_create(NULL, nc, ns, &r) != SW_OK) return NULL;
  snprintf(r->bridge, sizeof r->bridge, "yang-zhuang");
  r->span = 1 + seed % 3;
  snprintf(r->passage, sizeof r->passage, "%s", passage);
  snprintf(r->start_utc, sizeof r->start_utc, "2026-11-03T08:%02u:02Z", seed % 60);
  r->rate_hz = seed % 2 ? 400.0 : 1000.0 / 3.0;
  if (declared) {
    snprintf(r->train, sizeof r->train, "CRH2");
    r->speed_mps = 80.0 + 1.0 / 3.0;
    r->temperature_c = -7.0 - 1.0 / 3.0;
  }
  for (size_t i = 0; i < nc; i++)
    snprintf(r->channel[i], sizeof r->channel[i], "S%02zu", i + 1);
  sw_rng_t g;
  sw_rng_seed(&g, seed);
  for (size_t k = 0; k < nc * ns; k++)
    r->ue[k] = 50.0 * sw_rng_normal(&g);
  const double special[] = {-0.0, 5e-324, -2.2250738585072009e-308, DBL_MAX, -DBL_MAX, 0.1, 1e-300};
  for (size_t j = 0; j < sizeof special / sizeof special[0] && j < nc * ns; j++)
    r->ue[(j * 7919) % (nc * ns)] = special[j];
  return r;
}

static bool same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* Header, channel ids and every sample, bit for bit. */
static bool records_equal(const sw_record_t *a, const sw_record_t *b) {
  if (strcmp(a->bridge, b->bridge) || a->span != b->span || strcmp(a->passage, b->passage) ||
      strcmp(a->start_utc, b->start_utc) || !same_bits(a->rate_hz, b->rate_hz) || strcmp(a->train, b->train))
    return false;
  if (isnan(a->speed_mps) != isnan(b->speed_mps) ||
      (!isnan(a->speed_mps) && !same_bits(a->speed_mps, b->speed_mps)))
    return false;
  if (isnan(a->temperature_c) != isnan(b->temperature_c) ||
      (!isnan(a->temperature_c) && !same_bits(a->temperature_c, b->temperature_c)))
    return false;
  if (a->n_channels != b->n_channels || a->n_samples != b->n_samples) return false;
  for (size_t i = 0; i < a->n_channels; i++)
    if (strcmp(a->channel[i], b->channel[i])) return false;
  return memcmp(a->ue, b->ue, a->n_channels * a->n_samples * sizeof(double)) == 0;
}

static sw_record_t *copy_record(const sw_record_t *r) {
  sw_record_t *c = NULL;
  if (sw_record_create(NULL, r->n_channels, r->n_samples, &c) != SW_OK) return NULL;
  char(*ch)[SW_ID_MAX] = c->channel;
  double *ue = c->ue;
  sw_channel_kind_t *kind = c->kind;
  *c = *r;
  c->channel = ch;
  c->ue = ue;
  c->kind = kind;
  memcpy(c->channel, r->channel, r->n_channels * sizeof *r->channel);
  memcpy(c->kind, r->kind, r->n_channels * sizeof *r->kind);
  memcpy(c->ue, r->ue, r->n_channels * r->n_samples * sizeof(double));
  return c;
}

/* ---- what the sink saw ---- */

#define GOT_MAX 128

typedef struct got_entry {
  char source[512];
  char group[256];
  sw_status_t st;
  char reason[SW_MSG_MAX];
  sw_record_t *r;
} got_entry_t;

typedef struct got {
  size_t n;
  got_entry_t e[GOT_MAX];
  size_t stop_after; /* 0: never stop */
} got_t;

static sw_status_t sink(void *user, const char *source, const char *group, const sw_record_t *r,
                        sw_status_t st, const char *reason) {
  got_t *g = user;
  CHECK(g->n < GOT_MAX);
  if (g->n >= GOT_MAX) return SW_ESOFTWARE;
  got_entry_t *e = &g->e[g->n++];
  snprintf(e->source, sizeof e->source, "%s", source);
  snprintf(e->group, sizeof e->group, "%s", group);
  e->st = st;
  CHECK(reason != NULL);
  snprintf(e->reason, sizeof e->reason, "%s", reason ? reason : "");
  CHECK((st == SW_OK) == (r != NULL));
  e->r = r ? copy_record(r) : NULL;
  if (g->stop_after && g->n >= g->stop_after) return SW_EUSAGE;
  return SW_OK;
}

static got_t *got_new(void) { return calloc(1, sizeof(got_t)); }

static void got_free(got_t *g) {
  if (!g) return;
  for (size_t i = 0; i < g->n; i++)
    sw_record_destroy(g->e[i].r);
  free(g);
}

static const got_entry_t *got_find(const got_t *g, const char *group) {
  for (size_t i = 0; i < g->n; i++)
    if (strcmp(g->e[i].group, group) == 0) return &g->e[i];
  return NULL;
}

/* ---- open HDF5 handles, to catch a leak on any path ---- */

typedef struct id_counts {
  hsize_t n[7];
} id_counts_t;

static id_counts_t ids_open(void) {
  static const H5I_type_t types[7] = {H5I_FILE,    H5I_GROUP, H5I_DATATYPE,   H5I_DATASPACE,
                                      H5I_DATASET, H5I_ATTR,  H5I_GENPROP_LST};
  id_counts_t c;
  for (int i = 0; i < 7; i++) {
    c.n[i] = 0;
    if (H5Inmembers(types[i], &c.n[i]) < 0) c.n[i] = (hsize_t)-1;
  }
  return c;
}

static bool ids_same(id_counts_t a, id_counts_t b) { return memcmp(&a, &b, sizeof a) == 0; }

/* ---- files ---- */

static unsigned char *slurp(const char *path, size_t *n) {
  *n = 0;
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long len = ftell(f);
  fseek(f, 0, SEEK_SET);
  unsigned char *b = malloc(len > 0 ? (size_t)len : 1);
  if (b && len > 0 && fread(b, 1, (size_t)len, f) != (size_t)len) {
    free(b);
    b = NULL;
  }
  fclose(f);
  if (b) *n = (size_t)len;
  return b;
}

/* cmp(1): same length, same bytes. */
static bool same_file(const char *a, const char *b) {
  size_t na, nb;
  unsigned char *x = slurp(a, &na), *y = slurp(b, &nb);
  bool same = x && y && na == nb && memcmp(x, y, na) == 0;
  free(x);
  free(y);
  return same;
}

static void write_text(const char *path, const char *text) {
  FILE *f = fopen(path, "wb");
  CHECK(f != NULL);
  if (!f) return;
  fputs(text, f);
  fclose(f);
}

static bool exists(const char *path) {
  struct stat sb;
  return stat(path, &sb) == 0;
}

/* Files of the scratch folder left by an interrupted atomic write (".NAME.tmpPID"). */
static int temp_files_left(void) {
  DIR *d = opendir(tmpdir);
  if (!d) return -1;
  int n = 0;
  for (struct dirent *e; (e = readdir(d));)
    if (e->d_name[0] == '.' && strstr(e->d_name, ".tmp")) n++;
  closedir(d);
  return n;
}

/* ---- the records of the round-trip and determinism tests ---- */

#define SET_N 5

static void make_set(sw_record_t *rec[SET_N]) {
  rec[0] = make_record(32, 16000, 1, "2026-11-03T08:15:02Z-0042", true); /* the preset's size */
  rec[1] = make_record(1, 1, 2, "2026-11-03T06:00:00Z-0001", false);     /* smallest */
  rec[2] = make_record(3, 1000, 3, "2026-11-03T23:59:59Z-9999", true);
  rec[3] = make_record(9, 33, 4, "2026-11-02T12:00:00Z-0007", false); /* odd sizes: a last short block */
  rec[4] = make_record(17, 257, 5, "2026-11-04T00:00:00Z-0100", true);
  /* ids of the longest length allowed, train without speed and speed without train */
  memset(rec[3]->channel[8], 'x', SW_ID_MAX - 1);
  rec[3]->channel[8][SW_ID_MAX - 1] = '\0';
  snprintf(rec[2]->train, sizeof rec[2]->train, "%s", "");
  snprintf(rec[1]->train, sizeof rec[1]->train, "HSLM-A1");
}

static void free_set(sw_record_t *rec[SET_N]) {
  for (size_t i = 0; i < SET_N; i++)
    sw_record_destroy(rec[i]);
}

static sw_status_t write_set(sw_ctx_t *ctx, const char *path) {
  sw_record_t *rec[SET_N];
  make_set(rec);
  for (size_t i = 0; i < SET_N; i++)
    if (!rec[i]) {
      free_set(rec);
      return SW_ENOMEM;
    }
  sw_status_t st = sw_record_write_hdf5(ctx, (const sw_record_t *const *)rec, SET_N, path);
  free_set(rec);
  return st;
}

static void test_round_trip(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char path[512];
  path_in(path, sizeof path, "set.h5");
  sw_record_t *rec[SET_N];
  make_set(rec);
  id_counts_t before = ids_open();
  CHECK(sw_record_write_hdf5(&ctx, (const sw_record_t *const *)rec, SET_N, path) == SW_OK);
  CHECK(ids_same(before, ids_open()));
  CHECK(sw_is_hdf5_file(path));
  CHECK(temp_files_left() == 0);
  got_t *g = got_new();
  CHECK(sw_record_read_hdf5(&ctx, path, sink, g) == SW_OK);
  CHECK(ids_same(before, ids_open()));
  CHECK(g->n == SET_N);
  for (size_t i = 0; i < SET_N; i++) {
    const got_entry_t *e = got_find(g, rec[i]->passage); /* groups are named by passage id */
    CHECK(e != NULL);
    if (!e) continue;
    CHECK_STR(e->source, path);
    CHECK(e->st == SW_OK);
    CHECK_STR(e->reason, "");
    CHECK(e->r && records_equal(e->r, rec[i]));
  }
  /* groups come in byte order of their names: chronological passage ids */
  for (size_t i = 1; i < g->n; i++)
    CHECK(strcmp(g->e[i - 1].group, g->e[i].group) < 0);
  const got_entry_t *e = got_find(g, rec[1]->passage);
  CHECK(e && e->r && isnan(e->r->speed_mps));     /* absent speed reads back as NAN */
  CHECK(e && e->r && isnan(e->r->temperature_c)); /* and an absent temperature */
  e = got_find(g, rec[2]->passage);
  CHECK(e && e->r && e->r->train[0] == '\0' && e->r->speed_mps == rec[2]->speed_mps); /* absent train: "" */
  got_free(g);

  /* no records: an empty /passages, read without a call */
  char empty[512];
  path_in(empty, sizeof empty, "empty.h5");
  CHECK(sw_record_write_hdf5(&ctx, NULL, 0, empty) == SW_OK);
  g = got_new();
  CHECK(sw_record_read_hdf5(&ctx, empty, sink, g) == SW_OK);
  CHECK(g->n == 0);
  got_free(g);

  /* a sink that says stop */
  g = got_new();
  g->stop_after = 2;
  sw_ctx_clear(&ctx);
  CHECK(sw_record_read_hdf5(&ctx, path, sink, g) == SW_EUSAGE);
  CHECK(g->n == 2);
  CHECK_CONTAINS(ctx.msg, path);
  CHECK_CONTAINS(ctx.msg, "stopped by the caller");
  CHECK(ids_same(before, ids_open()));
  got_free(g);
  free_set(rec);
}

/* Writes the set in a fresh process (this program with --write PATH). */
static int write_in_child(const char *self, const char *path) {
  pid_t pid;
  char *argv[] = {(char *)self, (char *)"--write", (char *)path, NULL};
  extern char **environ;
  if (posix_spawn(&pid, self, NULL, NULL, argv, environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static void test_determinism(const char *self) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char a[512], b[512], c[512], other[512];
  path_in(a, sizeof a, "det-a.h5");
  path_in(b, sizeof b, "det-b.h5");
  path_in(c, sizeof c, "det-c.h5");
  path_in(other, sizeof other, "det-other.h5");
  CHECK(write_set(&ctx, a) == SW_OK);
  /* a second later (object timestamps have whole seconds), after other HDF5 work
   * (the library's free lists now hold other memory) */
  struct timespec pause = {1, 100000000};
  nanosleep(&pause, NULL);
  sw_record_t *r = make_record(4, 100, 9, "other", true);
  CHECK(r && sw_record_write_hdf5(&ctx, (const sw_record_t *const *)&r, 1, other) == SW_OK);
  sw_record_destroy(r);
  got_t *g = got_new();
  CHECK(sw_record_read_hdf5(&ctx, other, sink, g) == SW_OK);
  got_free(g);
  CHECK(write_set(&ctx, b) == SW_OK);
  CHECK(same_file(a, b));
  /* and from a fresh process */
  CHECK(write_in_child(self, c) == 0);
  CHECK(same_file(a, c));
  /* rewriting replaces the file with the same bytes */
  CHECK(write_set(&ctx, b) == SW_OK);
  CHECK(same_file(a, b));
}

static void test_writer_refusals(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char path[512];
  path_in(path, sizeof path, "refused.h5");
  sw_record_t *ok = make_record(3, 10, 1, "P-1", true);
  sw_record_t *bad = make_record(3, 10, 2, "P-2", true);
  const sw_record_t *two[2] = {ok, bad};

  /* each spoiled field of records[1] is refused before any file exists */
  for (int k = 0; k < 13; k++) {
    sw_record_destroy(bad);
    bad = make_record(3, 10, 2, "P-2", true);
    two[1] = bad;
    const char *want = NULL;
    switch (k) {
    case 0: bad->ue[7 * 3 + 2] = NAN, want = "channel S03 sample 7 is NaN"; break;
    case 1: bad->ue[0] = -INFINITY, want = "channel S01 sample 0 is -Inf"; break;
    case 2:
      snprintf(bad->channel[2], SW_ID_MAX, "S01"), want = "channel[2]: channel id 'S01' is also at row 0";
      break;
    case 3: bad->rate_hz = 0, want = "sample_rate_hz is 0, expected 1 to 100000 Hz"; break;
    case 4: bad->bridge[0] = '\0', want = "bridge is empty"; break;
    case 5: bad->speed_mps = INFINITY, want = "speed_mps is inf"; break;
    case 6:
      snprintf(bad->passage, sizeof bad->passage, "a/b"), want = "passage id 'a/b' cannot name an HDF5 group";
      break;
    case 7: snprintf(bad->passage, sizeof bad->passage, "P-1"), want = "same passage id 'P-1'"; break;
    case 8: bad->span = 0, want = "span is 0"; break;
    case 9: snprintf(bad->start_utc, sizeof bad->start_utc, "today"), want = "start_utc is 'today'"; break;
    case 10:
      memset(bad->train, 'T', sizeof bad->train), want = "train is not terminated within 64 bytes";
      break;
    case 11: bad->n_channels = 0, want = "has no channels"; break;
    case 12:
      bad->temperature_c = 300,
      want = "temperature_c is 300, expected the girder's temperature in degrees Celsius";
      break;
    }
    sw_ctx_clear(&ctx);
    CHECK(sw_record_write_hdf5(&ctx, two, 2, path) == SW_EDATA);
    CHECK_CONTAINS(ctx.msg, want);
    CHECK_CONTAINS(ctx.msg, path);
    if (k != 7) CHECK_CONTAINS(ctx.msg, "records[1]");
    CHECK(!exists(path));
    CHECK(temp_files_left() == 0);
    bad->n_channels = 3;
  }
  /* an existing file stays as it was when a write fails */
  CHECK(sw_record_write_hdf5(&ctx, two, 1, path) == SW_OK);
  char copy[512];
  path_in(copy, sizeof copy, "refused-copy.h5");
  CHECK(sw_record_write_hdf5(&ctx, two, 1, copy) == SW_OK);
  bad->ue[0] = NAN;
  CHECK(sw_record_write_hdf5(&ctx, two, 2, path) == SW_EDATA);
  CHECK(same_file(path, copy));
  /* a folder that does not exist */
  char nowhere[512];
  path_in(nowhere, sizeof nowhere, "no/such/folder/x.h5");
  sw_ctx_clear(&ctx);
  CHECK(sw_record_write_hdf5(&ctx, two, 1, nowhere) == SW_ECANTCREAT);
  CHECK_CONTAINS(ctx.msg, "no/such/folder/x.h5");
  sw_record_destroy(ok);
  sw_record_destroy(bad);
}

/* ---- malformed files, made with the HDF5 API ---- */

static void h5ok(long long rc, const char *what, int line) {
  if (rc < 0) fprintf(stderr, "test_hdf5.c:%d: HDF5 call failed: %s\n", line, what);
  CHECK(rc >= 0);
}
#define H5OK(x) h5ok((long long)(x), #x, __LINE__)

static void fx_del_attr(hid_t g, const char *name) { H5OK(H5Adelete(g, name)); }

static void fx_attr(hid_t g, const char *name, hid_t ftype, hid_t mtype, hsize_t n, const void *v) {
  if (H5Aexists(g, name) > 0) fx_del_attr(g, name);
  hid_t s = n == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, NULL);
  hid_t a = H5Acreate2(g, name, ftype, s, H5P_DEFAULT, H5P_DEFAULT);
  H5OK(a);
  H5OK(H5Awrite(a, mtype, v));
  H5OK(H5Aclose(a));
  H5OK(H5Sclose(s));
}

static void fx_str(hid_t g, const char *name, const char *v) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5OK(H5Tset_size(t, H5T_VARIABLE));
  fx_attr(g, name, t, t, 0, &v);
  H5OK(H5Tclose(t));
}

/* A fixed-length string, NUL-padded as MATLAB and h5py's bytes write them. */
static void fx_fixed_str(hid_t g, const char *name, const char *v, size_t size) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5OK(H5Tset_size(t, size));
  H5OK(H5Tset_strpad(t, H5T_STR_NULLPAD));
  char buf[256] = {0};
  snprintf(buf, sizeof buf, "%s", v);
  fx_attr(g, name, t, t, 0, buf);
  H5OK(H5Tclose(t));
}

static void fx_f64(hid_t g, const char *name, double v) {
  fx_attr(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, &v);
}

static void fx_i64(hid_t g, const char *name, long long v) {
  fx_attr(g, name, H5T_STD_I64LE, H5T_NATIVE_LLONG, 0, &v);
}

static void fx_u32(hid_t g, const char *name, unsigned v) {
  fx_attr(g, name, H5T_STD_U32LE, H5T_NATIVE_UINT, 0, &v);
}

/* Replaces dataset name of g: rank 0 (scalar), 1 or 2, of file type ftype; data
 * (memory type mtype) written if not NULL; chunked if asked, so a huge shape costs
 * no disk. */
/* Replaces dataset name of g with one of file type ftype, shape dims (rank 0: scalar)
 * up to maxdims (NULL: dims), creation properties dcpl; data (memory type mtype)
 * written if not NULL. */
static void fx_dataset_p(hid_t g, const char *name, hid_t ftype, int rank, const hsize_t *dims,
                         const hsize_t *maxdims, hid_t dcpl, hid_t mtype, const void *data) {
  if (H5Lexists(g, name, H5P_DEFAULT) > 0) H5OK(H5Ldelete(g, name, H5P_DEFAULT));
  hid_t s = rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims, maxdims);
  hid_t d = H5Dcreate2(g, name, ftype, s, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5OK(d);
  if (data) H5OK(H5Dwrite(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data));
  H5OK(H5Dclose(d));
  H5OK(H5Sclose(s));
}

/* As fx_dataset_p, contiguous or (chunked) in chunks of 1 × 1024, so a huge shape
 * costs no disk. */
static void fx_dataset(hid_t g, const char *name, hid_t ftype, int rank, const hsize_t *dims, hid_t mtype,
                       const void *data, bool chunked) {
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (chunked) {
    hsize_t chunk[2] = {1, 1024};
    H5OK(H5Pset_chunk(dcpl, rank, chunk));
  }
  fx_dataset_p(g, name, ftype, rank, dims, NULL, dcpl, mtype, data);
  H5OK(H5Pclose(dcpl));
}

static void fx_channels(hid_t g, const char *const *ids, hsize_t n) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5OK(H5Tset_size(t, H5T_VARIABLE));
  fx_dataset(g, "channels", t, 1, &n, t, n ? ids : NULL, false);
  H5OK(H5Tclose(t));
}

/* Sets one sample of strain_ue (row, sample) in the file. */
static void fx_poke(hid_t g, hsize_t row, hsize_t sample, double v) {
  hid_t d = H5Dopen2(g, "strain_ue", H5P_DEFAULT);
  hid_t fs = H5Dget_space(d);
  hsize_t start[2] = {row, sample}, count[2] = {1, 1};
  H5OK(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL));
  hid_t ms = H5Screate_simple(1, count, NULL);
  H5OK(H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, &v));
  H5OK(H5Sclose(ms));
  H5OK(H5Sclose(fs));
  H5OK(H5Dclose(d));
}

/* A group written by another tool: fixed-length strings, a signed big-endian 16-bit
 * span, float32 numbers and strain, 1-element arrays instead of scalars. */
static void fx_foreign(hid_t passages, const char *name) {
  hid_t g = H5Gcreate2(passages, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5OK(g);
  fx_fixed_str(g, "format", "strainwatch-record 1", 32);
  fx_fixed_str(g, "bridge", "foreign-bridge", 64);
  short span = 3;
  fx_attr(g, "span", H5T_STD_I16BE, H5T_NATIVE_SHORT, 1, &span);
  fx_fixed_str(g, "passage", name, 64);
  fx_fixed_str(g, "start_utc", "2026-11-03T10:00:00Z", 20);
  float rate = 200.0f, speed = 55.5f;
  fx_attr(g, "sample_rate_hz", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, 1, &rate);
  fx_fixed_str(g, "unit", "microstrain", 16);
  fx_fixed_str(g, "train", "ICE3", 8);
  fx_attr(g, "speed_mps", H5T_IEEE_F32BE, H5T_NATIVE_FLOAT, 0, &speed);
  fx_str(g, "comment", "extra attributes are ignored");
  char ids[2][16] = {"A1", "B2"};
  hid_t t = H5Tcopy(H5T_C_S1);
  H5OK(H5Tset_size(t, 16));
  hsize_t n = 2, dims[2] = {2, 5};
  fx_dataset(g, "channels", t, 1, &n, t, ids, false);
  H5OK(H5Tclose(t));
  float ue[2][5] = {{1.5f, -2.25f, 0.0f, 3.0f, 4.0f}, {10.0f, 20.0f, 30.0f, 40.0f, -0.125f}};
  fx_dataset(g, "strain_ue", H5T_IEEE_F32BE, 2, dims, H5T_NATIVE_FLOAT, ue, false);
  fx_dataset(g, "temperature_c", H5T_IEEE_F64LE, 1, &n, H5T_NATIVE_DOUBLE, (double[]){1.0, 2.0}, false);
  H5OK(H5Gclose(g));
}

typedef struct bad_case {
  const char *group;
  const char *want; /* in the reason, besides the file and the group */
} bad_case_t;

/* Spoils group name of an open file (opened read-write) in the way the name says. */
/* The spoilers of spoil() for the channel list's and the strain's storage (many,
 * empty, wrongly typed or long channel ids; external, virtual, huge-chunked or deflated
 * strain) on group g; false when name is none of them. */
static bool spoil_storage(hid_t g, const char *name) {
  hsize_t d3[2] = {3, 100};
  if (!strcmp(name, "channels-many")) {
    static char idbuf[2000][16];
    static const char *ids[2000];
    for (int i = 0; i < 2000; i++)
      snprintf(idbuf[i], sizeof idbuf[i], "C%04d", i), ids[i] = idbuf[i];
    fx_channels(g, ids, 2000);
  } else if (!strcmp(name, "channels-empty"))
    fx_channels(g, NULL, 0);
  else if (!strcmp(name, "channels-float")) {
    hsize_t n = 3;
    fx_dataset(g, "channels", H5T_IEEE_F64LE, 1, &n, H5T_NATIVE_DOUBLE, (double[]){1, 2, 3}, false);
  } else if (!strcmp(name, "channels-scalar")) {
    hid_t t = H5Tcopy(H5T_C_S1);
    H5OK(H5Tset_size(t, H5T_VARIABLE));
    const char *one = "S01";
    fx_dataset(g, "channels", t, 0, NULL, t, &one, false);
    H5OK(H5Tclose(t));
  } else if (!strcmp(name, "channels-dup"))
    fx_channels(g, (const char *[]){"S01", "S02", "S01"}, 3);
  else if (!strcmp(name, "channels-long"))
    fx_channels(
        g,
        (const char *[]){
            "S01", "S0123456789S0123456789S0123456789S0123456789S0123456789S0123456789S0123456789", "S03"},
        3);
  else if (!strcmp(name, "channels-emptyid"))
    fx_channels(g, (const char *[]){"S01", "", "S03"}, 3);
  else if (!strcmp(name, "channels-unset"))
    fx_channels(g, (const char *[]){"S01", NULL, "S03"}, 3);
  else if (!strcmp(name, "channels-fixedlong")) {
    hid_t t = H5Tcopy(H5T_C_S1);
    H5OK(H5Tset_size(t, 100000));
    hsize_t n = 3;
    fx_dataset(g, "channels", t, 1, &n, t, NULL, false);
    H5OK(H5Tclose(t));
  } else if (!strcmp(name, "strain-external")) {
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5OK(H5Pset_external(dcpl, "/etc/hostname", 0, 3 * 100 * sizeof(double)));
    fx_dataset_p(g, "strain_ue", H5T_IEEE_F64LE, 2, d3, NULL, dcpl, 0, NULL);
    H5OK(H5Pclose(dcpl));
  } else if (!strcmp(name, "strain-virtual")) {
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    hid_t vs = H5Screate_simple(2, d3, NULL), src = H5Screate_simple(2, d3, NULL);
    H5OK(H5Pset_virtual(dcpl, vs, "elsewhere.h5", "/strain", src));
    fx_dataset_p(g, "strain_ue", H5T_IEEE_F64LE, 2, d3, NULL, dcpl, 0, NULL);
    H5OK(H5Sclose(src));
    H5OK(H5Sclose(vs));
    H5OK(H5Pclose(dcpl));
  } else if (!strcmp(name, "strain-bigchunk")) {
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    hsize_t chunk[2] = {1, 1u << 24}, maxd[2] = {3, H5S_UNLIMITED};
    H5OK(H5Pset_chunk(dcpl, 2, chunk));
    fx_dataset_p(g, "strain_ue", H5T_IEEE_F64LE, 2, d3, maxd, dcpl, 0, NULL);
    H5OK(H5Pclose(dcpl));
  } else if (!strcmp(name, "ok-deflate")) { /* the same samples, shuffled and deflated in chunks */
    sw_record_t *r = make_record(3, 100, 1, name, true);
    double t[3][100];
    for (int i = 0; i < 3; i++)
      for (int k = 0; k < 100; k++)
        t[i][k] = r->ue[k * 3 + i];
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    hsize_t chunk[2] = {2, 30};
    H5OK(H5Pset_chunk(dcpl, 2, chunk));
    H5OK(H5Pset_shuffle(dcpl));
    H5OK(H5Pset_deflate(dcpl, 6));
    fx_dataset_p(g, "strain_ue", H5T_IEEE_F64LE, 2, d3, NULL, dcpl, H5T_NATIVE_DOUBLE, t);
    H5OK(H5Pclose(dcpl));
    sw_record_destroy(r);
  } else
    return false;
  return true;
}

static void spoil(hid_t passages, const char *name) {
  hid_t g = H5Gopen2(passages, name, H5P_DEFAULT);
  H5OK(g);
  hsize_t d34[2] = {4, 100}, d1[1] = {300}, d30[2] = {3, 0}, dhuge[2] = {3, 1000000000ULL}, d3[2] = {3, 100};
  static int ibuf[4 * 100];
  if (!strcmp(name, "no-bridge"))
    fx_del_attr(g, "bridge");
  else if (!strcmp(name, "no-format"))
    fx_del_attr(g, "format");
  else if (!strcmp(name, "bad-format"))
    fx_str(g, "format", "strainwatch-record 2");
  else if (!strcmp(name, "bad-unit"))
    fx_str(g, "unit", "strain");
  else if (!strcmp(name, "span-string"))
    fx_str(g, "span", "2");
  else if (!strcmp(name, "span-float"))
    fx_f64(g, "span", 2.0);
  else if (!strcmp(name, "span-zero"))
    fx_u32(g, "span", 0);
  else if (!strcmp(name, "span-negative"))
    fx_i64(g, "span", -1);
  else if (!strcmp(name, "span-huge"))
    fx_i64(g, "span", 1LL << 40);
  else if (!strcmp(name, "span-array"))
    fx_attr(g, "span", H5T_STD_U32LE, H5T_NATIVE_UINT, 2, (unsigned[]){1, 2});
  else if (!strcmp(name, "rate-string"))
    fx_str(g, "sample_rate_hz", "400");
  else if (!strcmp(name, "rate-zero"))
    fx_f64(g, "sample_rate_hz", 0.0);
  else if (!strcmp(name, "rate-negative"))
    fx_f64(g, "sample_rate_hz", -400.0);
  else if (!strcmp(name, "rate-absurd"))
    fx_f64(g, "sample_rate_hz", 1e9);
  else if (!strcmp(name, "rate-nan"))
    fx_f64(g, "sample_rate_hz", NAN);
  else if (!strcmp(name, "no-rate"))
    fx_del_attr(g, "sample_rate_hz");
  else if (!strcmp(name, "bad-start"))
    fx_str(g, "start_utc", "yesterday");
  else if (!strcmp(name, "train-int"))
    fx_i64(g, "train", 5);
  else if (!strcmp(name, "speed-string"))
    fx_str(g, "speed_mps", "fast");
  else if (!strcmp(name, "speed-negative"))
    fx_f64(g, "speed_mps", -3.0);
  else if (!strcmp(name, "speed-nan"))
    fx_f64(g, "speed_mps", NAN);
  else if (!strcmp(name, "bridge-long"))
    fx_str(g, "bridge",
           "b123456789b123456789b123456789b123456789b123456789b123456789b123456789b123456789b123456789b123456"
           "789");
  else if (!strcmp(name, "bridge-empty"))
    fx_str(g, "bridge", "");
  else if (!strcmp(name, "bridge-control"))
    fx_str(g, "bridge", "a\tb");
  else if (!strcmp(name, "no-strain"))
    H5OK(H5Ldelete(g, "strain_ue", H5P_DEFAULT));
  else if (!strcmp(name, "no-channels"))
    H5OK(H5Ldelete(g, "channels", H5P_DEFAULT));
  else if (!strcmp(name, "strain-int"))
    fx_dataset(g, "strain_ue", H5T_STD_I32LE, 2, d3, H5T_NATIVE_INT, ibuf, false);
  else if (!strcmp(name, "strain-string")) {
    hid_t t = H5Tcopy(H5T_C_S1);
    H5OK(H5Tset_size(t, 8));
    fx_dataset(g, "strain_ue", t, 2, d3, t, NULL, false);
    H5OK(H5Tclose(t));
  } else if (!strcmp(name, "strain-rank1"))
    fx_dataset(g, "strain_ue", H5T_IEEE_F64LE, 1, d1, 0, NULL, false);
  else if (!strcmp(name, "strain-scalar"))
    fx_dataset(g, "strain_ue", H5T_IEEE_F64LE, 0, NULL, 0, NULL, false);
  else if (!strcmp(name, "strain-rows"))
    fx_dataset(g, "strain_ue", H5T_IEEE_F64LE, 2, d34, 0, NULL, false);
  else if (!strcmp(name, "strain-empty"))
    fx_dataset(g, "strain_ue", H5T_IEEE_F64LE, 2, d30, 0, NULL, false);
  else if (!strcmp(name, "strain-huge"))
    fx_dataset(g, "strain_ue", H5T_IEEE_F64LE, 2, dhuge, 0, NULL, true);
  else if (!strcmp(name, "strain-values")) {
    static char idbuf[1000][16];
    static const char *ids[1000];
    for (int i = 0; i < 1000; i++)
      snprintf(idbuf[i], sizeof idbuf[i], "C%03d", i), ids[i] = idbuf[i];
    fx_channels(g, ids, 1000);
    hsize_t dv[2] = {1000, 100000};
    fx_dataset(g, "strain_ue", H5T_IEEE_F64LE, 2, dv, 0, NULL, true);
  } else if (!strcmp(name, "strain-null")) {
    H5OK(H5Ldelete(g, "strain_ue", H5P_DEFAULT));
    hid_t s = H5Screate(H5S_NULL);
    hid_t d = H5Dcreate2(g, "strain_ue", H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5OK(d);
    H5OK(H5Dclose(d));
    H5OK(H5Sclose(s));
  } else if (!strcmp(name, "strain-group")) {
    H5OK(H5Ldelete(g, "strain_ue", H5P_DEFAULT));
    hid_t sg = H5Gcreate2(g, "strain_ue", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5OK(sg);
    H5OK(H5Gclose(sg));
  } else if (!strcmp(name, "strain-soft")) {
    H5OK(H5Ldelete(g, "strain_ue", H5P_DEFAULT));
    H5OK(H5Lcreate_soft("/passages/ok-a/strain_ue", g, "strain_ue", H5P_DEFAULT, H5P_DEFAULT));
  } else if (!strcmp(name, "strain-nan"))
    fx_poke(g, 1, 42, NAN);
  else if (!strcmp(name, "strain-inf"))
    fx_poke(g, 2, 99, -INFINITY);
  else if (!spoil_storage(g, name))
    fprintf(stderr, "test_hdf5.c: no spoiler for %s\n", name);
  H5OK(H5Gclose(g));
}

static void test_malformed(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char path[512];
  path_in(path, sizeof path, "malformed.h5");
  const bad_case_t cases[] = {
      {"no-bridge", "attribute bridge is missing"},
      {"no-format", "attribute format is missing"},
      {"bad-format", "attribute format is 'strainwatch-record 2', expected 'strainwatch-record 1'"},
      {"bad-unit", "attribute unit is 'strain', expected 'microstrain'"},
      {"span-string", "attribute span has type string, expected an integer"},
      {"span-float", "attribute span has type floating point, expected an integer"},
      {"span-zero", "attribute span is 0, expected a span number from 1"},
      {"span-negative", "attribute span is -1, expected a span number from 1 to 4294967295"},
      {"span-huge", "attribute span is 1099511627776, expected a span number from 1 to 4294967295"},
      {"span-array", "attribute span holds 2 values, expected one"},
      {"rate-string", "attribute sample_rate_hz has type string, expected floating point"},
      {"rate-zero", "attribute sample_rate_hz is 0, expected 1 to 100000 Hz"},
      {"rate-negative", "attribute sample_rate_hz is -400, expected 1 to 100000 Hz"},
      {"rate-absurd", "attribute sample_rate_hz is 1e+09, expected 1 to 100000 Hz"},
      {"rate-nan", "attribute sample_rate_hz is nan, expected 1 to 100000 Hz"},
      {"no-rate", "attribute sample_rate_hz is missing"},
      {"bad-start", "attribute start_utc is 'yesterday', expected a UTC time"},
      {"train-int", "attribute train has type integer, expected a string"},
      {"speed-string", "attribute speed_mps has type string, expected floating point"},
      {"speed-negative", "attribute speed_mps is -3, expected more than 0 and at most 200 m/s"},
      {"speed-nan", "attribute speed_mps is NaN"},
      {"bridge-long", "attribute bridge is 100 bytes long, expected at most 63"},
      {"bridge-empty", "attribute bridge is empty"},
      {"bridge-control", "attribute bridge has the control character 0x09"},
      {"no-strain", "dataset strain_ue is missing"},
      {"no-channels", "dataset channels is missing"},
      {"strain-int", "dataset strain_ue has type integer, expected floating point (float64)"},
      {"strain-string", "dataset strain_ue has type string, expected floating point (float64)"},
      {"strain-rank1", "dataset strain_ue is 1-dimensional, expected 2 dimensions (channels x samples)"},
      {"strain-scalar", "dataset strain_ue is 0-dimensional, expected 2 dimensions (channels x samples)"},
      {"strain-rows", "dataset strain_ue has 4 rows, expected 3 (one per row of dataset channels)"},
      {"strain-empty", "dataset strain_ue has no samples, expected at least one"},
      {"strain-huge", "dataset strain_ue has 1000000000 samples per channel, expected at most 16777216"},
      {"strain-values", "dataset strain_ue has 1000 x 100000 = 100000000 values, expected at most 67108864"},
      {"strain-null", "dataset strain_ue has no data space"},
      {"strain-group", "strain_ue is a group, expected a dataset"},
      {"strain-soft", "dataset strain_ue is a soft link, expected the dataset itself"},
      {"strain-nan", "dataset strain_ue: channel S02 sample 42 is NaN (row 1, t = 0.105 s)"},
      {"strain-inf", "dataset strain_ue: channel S03 sample 99 is -Inf (row 2"},
      {"channels-many", "dataset channels has 2000 rows, expected at most 1024 channels"},
      {"channels-empty", "dataset channels is empty, expected at least one sensor id"},
      {"channels-float", "dataset channels has type floating point, expected strings (sensor ids)"},
      {"channels-scalar", "dataset channels is 0-dimensional, expected 1 dimension"},
      {"channels-dup", "dataset channels row 2: channel id 'S01' is also at row 0, expected unique ids"},
      {"channels-long", "dataset channels row 1 is 77 bytes long, expected at most 63"},
      {"channels-emptyid", "dataset channels row 1 is empty"},
      {"channels-unset", "dataset channels row 1 is empty"},
      {"channels-fixedlong",
       "dataset channels has fixed-length strings of 100000 bytes, expected at most 4096"},
      {"strain-external",
       "dataset strain_ue keeps its data in 1 external file(s), expected its data in this file"},
      {"strain-virtual", "dataset strain_ue is a virtual dataset, expected its data in this file"},
      {"strain-bigchunk", "dataset strain_ue has chunks of 134217728 bytes, expected at most 67108864"},
  };
  const size_t n_cases = sizeof cases / sizeof cases[0];
  /* every group starts as a good record (3 channels × 100 samples at 400 Hz), then is
   * spoiled in its own way; ok-a and ok-z stay good, ok-deflate is rewritten with the
   * same samples compressed */
  size_t n = n_cases + 3;
  sw_record_t **rec = calloc(n, sizeof *rec);
  for (size_t i = 0; i < n; i++) {
    const char *name = i < n_cases        ? cases[i].group
                       : i == n_cases     ? "ok-a"
                       : i == n_cases + 1 ? "ok-z"
                                          : "ok-deflate";
    rec[i] = make_record(3, 100, 1, name, true);
    CHECK(rec[i] != NULL);
  }
  CHECK(sw_record_write_hdf5(&ctx, (const sw_record_t *const *)rec, n, path) == SW_OK);
  hid_t file = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
  H5OK(file);
  hid_t passages = H5Gopen2(file, "passages", H5P_DEFAULT);
  H5OK(passages);
  for (size_t i = 0; i < n_cases; i++)
    spoil(passages, cases[i].group);
  /* members of /passages that are not passage groups */
  hsize_t one = 1;
  fx_dataset(passages, "not-a-group", H5T_IEEE_F64LE, 1, &one, H5T_NATIVE_DOUBLE, (double[]){1.0}, false);
  H5OK(H5Lcreate_soft("/passages/ok-a", passages, "soft-link", H5P_DEFAULT, H5P_DEFAULT));
  H5OK(H5Lcreate_external("other.h5", "/passages/ok-a", passages, "ext-link", H5P_DEFAULT, H5P_DEFAULT));
  fx_foreign(passages, "foreign");
  H5OK(H5Gclose(passages));
  H5OK(H5Fclose(file));

  id_counts_t before = ids_open();
  got_t *g = got_new();
  sw_ctx_clear(&ctx);
  CHECK(sw_record_read_hdf5(&ctx, path, sink, g) == SW_OK);
  CHECK(ids_same(before, ids_open()));
  CHECK(g->n == n + 4);
  if (getenv("SW_TEST_VERBOSE")) /* the messages, for a look */
    for (size_t i = 0; i < g->n; i++)
      printf("%-18s %-10s %s\n", g->e[i].group, sw_status_name(g->e[i].st), g->e[i].reason);
  char prefix[768];
  for (size_t i = 0; i < n_cases; i++) {
    const got_entry_t *e = got_find(g, cases[i].group);
    CHECK(e != NULL);
    if (!e) continue;
    if (e->st != SW_EDATA) fprintf(stderr, "group %s: status %s\n", e->group, sw_status_name(e->st));
    CHECK(e->st == SW_EDATA);
    CHECK(e->r == NULL);
    snprintf(prefix, sizeof prefix, "%s: group /passages/%s: ", path, cases[i].group);
    CHECK(strncmp(e->reason, prefix, strlen(prefix)) == 0);
    CHECK_CONTAINS(e->reason, cases[i].want);
  }
  const struct {
    const char *group, *want;
  } odd[] = {{"not-a-group", "not-a-group is a dataset, expected a group"},
             {"soft-link", "group soft-link is a soft link, expected the group itself"},
             {"ext-link", "group ext-link is an external link, expected the group itself"}};
  for (size_t i = 0; i < 3; i++) {
    const got_entry_t *e = got_find(g, odd[i].group);
    CHECK(e && e->st == SW_EDATA);
    if (e) CHECK_CONTAINS(e->reason, odd[i].want);
  }
  /* the good groups around the broken ones are read in full */
  const got_entry_t *e = got_find(g, "ok-a");
  CHECK(e && e->st == SW_OK && e->r && records_equal(e->r, rec[n_cases]));
  e = got_find(g, "ok-z");
  CHECK(e && e->st == SW_OK && e->r && records_equal(e->r, rec[n_cases + 1]));
  e = got_find(g, "ok-deflate");
  CHECK(e && e->st == SW_OK && e->r && records_equal(e->r, rec[n_cases + 2]));
  e = got_find(g, "foreign");
  CHECK(e && e->st == SW_OK && e->r);
  if (e && e->r) {
    const sw_record_t *r = e->r;
    CHECK_STR(r->bridge, "foreign-bridge");
    CHECK(r->span == 3);
    CHECK_STR(r->passage, "foreign");
    CHECK(r->rate_hz == 200.0);
    CHECK_STR(r->train, "ICE3");
    CHECK(r->speed_mps == 55.5);
    CHECK(r->n_channels == 2 && r->n_samples == 5);
    CHECK_STR(r->channel[0], "A1");
    CHECK_STR(r->channel[1], "B2");
    CHECK(r->ue[0 * 2 + 0] == 1.5 && r->ue[1 * 2 + 0] == -2.25 &&
          r->ue[4 * 2 + 1] == -0.125); /* transposed */
    CHECK(r->ue[3 * 2 + 1] == 40.0);
  }
  got_free(g);
  for (size_t i = 0; i < n; i++)
    sw_record_destroy(rec[i]);
  free(rec);
}

/* Files that are not records at all: errors of the call, naming the file. */
static void show(const sw_ctx_t *ctx) {
  if (getenv("SW_TEST_VERBOSE")) printf("%-10s %s\n", sw_status_name(ctx->status), ctx->msg);
}

static void test_bad_files(void) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char p[512];
  got_t *g = got_new();
  id_counts_t before = ids_open();

  path_in(p, sizeof p, "missing.h5");
  CHECK(!sw_is_hdf5_file(p));
  CHECK(sw_record_read_hdf5(&ctx, p, sink, g) == SW_ENOINPUT);
  show(&ctx);
  CHECK_CONTAINS(ctx.msg, p);
  CHECK_CONTAINS(ctx.msg, "No such file");

  CHECK(sw_record_read_hdf5(&ctx, tmpdir, sink, g) == SW_ENOINPUT); /* a folder */
  show(&ctx);
  CHECK_CONTAINS(ctx.msg, "not a regular file");

  path_in(p, sizeof p, "record.csv");
  write_text(p, "# strainwatch-record: 1\n# bridge: x\ntime_s,S01\n0.0,1.0\n");
  CHECK(!sw_is_hdf5_file(p));
  sw_ctx_clear(&ctx);
  CHECK(sw_record_read_hdf5(&ctx, p, sink, g) == SW_EDATA);
  show(&ctx);
  CHECK_CONTAINS(ctx.msg, p);
  CHECK_CONTAINS(ctx.msg, "not an HDF5 file");

  path_in(p, sizeof p, "zero.h5");
  write_text(p, "");
  CHECK(!sw_is_hdf5_file(p));
  CHECK(sw_record_read_hdf5(&ctx, p, sink, g) == SW_EDATA);
  show(&ctx);
  CHECK_CONTAINS(ctx.msg, "not an HDF5 file");

  /* the signature, then garbage */
  path_in(p, sizeof p, "garbage.h5");
  {
    FILE *f = fopen(p, "wb");
    CHECK(f != NULL);
    if (f) {
      fwrite("\211HDF\r\n\032\n", 1, 8, f);
      for (int i = 0; i < 4096; i++)
        fputc((i * 37 + 11) & 0xff, f);
      fclose(f);
    }
  }
  CHECK(sw_is_hdf5_file(p));
  sw_ctx_clear(&ctx);
  CHECK(sw_record_read_hdf5(&ctx, p, sink, g) == SW_EDATA);
  show(&ctx);
  CHECK_CONTAINS(ctx.msg, p);
  CHECK_CONTAINS(ctx.msg, "damaged HDF5 file");

  /* a good file cut short */
  char good[512];
  path_in(good, sizeof good, "set.h5");
  size_t len;
  unsigned char *bytes = slurp(good, &len);
  CHECK(bytes && len > 100000);
  path_in(p, sizeof p, "truncated.h5");
  FILE *f = fopen(p, "wb");
  if (f && bytes) {
    fwrite(bytes, 1, len / 2, f);
    fclose(f);
  }
  free(bytes);
  sw_ctx_clear(&ctx);
  CHECK(sw_record_read_hdf5(&ctx, p, sink, g) == SW_EDATA);
  show(&ctx);
  CHECK_CONTAINS(ctx.msg, p);
  CHECK_CONTAINS(ctx.msg, "truncated");

  /* HDF5, but not the layout */
  path_in(p, sizeof p, "other-layout.h5");
  hid_t file = H5Fcreate(p, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5OK(file);
  hid_t grp = H5Gcreate2(file, "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5OK(H5Gclose(grp));
  H5OK(H5Fclose(file));
  CHECK(sw_is_hdf5_file(p));
  sw_ctx_clear(&ctx);
  CHECK(sw_record_read_hdf5(&ctx, p, sink, g) == SW_EDATA);
  show(&ctx);
  CHECK_CONTAINS(ctx.msg, p);
  CHECK_CONTAINS(ctx.msg, "no group /passages");

  path_in(p, sizeof p, "passages-dataset.h5");
  file = H5Fcreate(p, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5OK(file);
  hsize_t one = 1;
  fx_dataset(file, "passages", H5T_IEEE_F64LE, 1, &one, H5T_NATIVE_DOUBLE, (double[]){1.0}, false);
  H5OK(H5Fclose(file));
  sw_ctx_clear(&ctx);
  CHECK(sw_record_read_hdf5(&ctx, p, sink, g) == SW_EDATA);
  show(&ctx);
  CHECK_CONTAINS(ctx.msg, p);
  CHECK_CONTAINS(ctx.msg, "passages is a dataset, expected a group");

  /* a user block of 512 bytes before the HDF5 data: still HDF5, still readable */
  path_in(p, sizeof p, "userblock.h5");
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  H5OK(H5Pset_userblock(fcpl, 512));
  file = H5Fcreate(p, H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5OK(file);
  grp = H5Gcreate2(file, "passages", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  fx_foreign(grp, "ub");
  H5OK(H5Gclose(grp));
  H5OK(H5Fclose(file));
  H5OK(H5Pclose(fcpl));
  CHECK(sw_is_hdf5_file(p));
  CHECK(g->n == 0); /* nothing above reached the sink */
  CHECK(sw_record_read_hdf5(&ctx, p, sink, g) == SW_OK);
  CHECK(g->n == 1 && g->e[0].st == SW_OK && g->e[0].r && g->e[0].r->span == 3);

  CHECK(ids_same(before, ids_open()));
  got_free(g);
}

int main(int argc, char **argv) {
  /* library state belongs to main (as in the CLI): no HDF5 error stacks on stderr */
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  if (argc == 3 && strcmp(argv[1], "--write") == 0) { /* the child of test_determinism */
    sw_ctx_t ctx;
    sw_ctx_init(&ctx);
    sw_status_t st = write_set(&ctx, argv[2]);
    if (st) fprintf(stderr, "%s\n", ctx.msg);
    return st ? 1 : 0;
  }
  const char *base = getenv("TMPDIR");
  snprintf(tmpdir, sizeof tmpdir, "%s/sw-hdf5-XXXXXX", base && *base ? base : "/tmp");
  if (!mkdtemp(tmpdir)) {
    perror("mkdtemp");
    return 1;
  }
  char self[4096];
  ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  self[n > 0 ? n : 0] = '\0';

  test_round_trip();
  test_determinism(self);
  test_writer_refusals();
  test_malformed();
  test_bad_files();

  /* the library never changed the error-printing setting */
  H5E_auto2_t func = NULL;
  void *data = NULL;
  CHECK(H5Eget_auto2(H5E_DEFAULT, &func, &data) >= 0 && func == NULL);
  CHECK(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) == 0);

  check_remove_dir(tmpdir); /* a failed run's files kept for a look */
  return check_summary();
}
