/* MATLAB records: files written here with libmatio (v5 compressed and not, v7.3; a
 * struct or top-level variables; labels as a cell array or a char matrix; double,
 * single and int16 data in both orientations; a rate, a time vector or the layout's
 * rate; the start as an ISO string or a datenum) read back value for value, and
 * broken files refused with reasons: truncated, mistyped, missing, mismatched,
 * duplicated, absurdly large (patched dimensions) and a compressed struct whose other
 * field inflates beyond the reader's bound. Also the reader in the HDF5 reader's child
 * process. With --corpus DIR it writes the fuzzer's seed files (tests/fuzz/corpus/mat). */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */

#include <dirent.h>
#include <hdf5.h>
#include <math.h>
#include <matio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "sw_io.h"

static char tmpdir[256];

static void path_in(char *buf, size_t n, const char *name) { snprintf(buf, n, "%s/%s", tmpdir, name); }

/* ---- writing MAT files ---- */

enum labels_kind { LABELS_CELL, LABELS_CHARMAT, LABELS_NUMERIC };
enum rate_kind { RATE_FS, RATE_TIME, RATE_NONE, RATE_VECTOR };
enum start_kind { START_NONE, START_ISO, START_DATENUM, START_ISO_ZONE };

typedef struct spec {
  enum mat_ft ver;
  bool compress;
  bool top_level; /* labels, data, fs, t, start as variables, not fields of rec */
  enum labels_kind labels;
  const char *names[8]; /* the labels; NULL: L1, L2, ... */
  enum matio_classes cls;
  bool transposed;        /* channels x samples */
  enum matio_classes bad; /* not 0: data is of this class (a cell, a char string) */
  bool complex_data;
  enum rate_kind rate;
  enum start_kind start;
  size_t nc, ns;
  bool utf16;         /* labels (a cell) of 16-bit characters, as MATLAB writes them */
  bool narrow;        /* v5: the data's values stored as int16, as MATLAB stores whole numbers */
  bool no_data;       /* the data field left out */
  size_t junk_cells;  /* a field junk: a cell of this many blocks of JUNK_BLOCK zeros */
  double nan_at;      /* not 0: the sample 1 of channel 0 gets this */
  double time_jitter; /* added to the time of sample 2 (in steps) */
} spec_t;

#define JUNK_BLOCK ((size_t)1 << 20) /* doubles: 8 MiB */

/* A sample value exact in every class used (int16, single, double). */
static double value(size_t s, size_t c, size_t nc) { return (double)(s * nc + c) - 7.0; }

static double rate_of(void) { return 400.0; }

static matvar_t *char_var(const char *name, const char *s) {
  size_t dims[2] = {1, strlen(s)};
  return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims, (void *)s, 0);
}

static matvar_t *scalar_var(const char *name, double x) {
  size_t dims[2] = {1, 1};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &x, 0);
}

static const char *label_of(const spec_t *s, size_t c, char *buf, size_t n) {
  if (s->names[0]) return s->names[c];
  snprintf(buf, n, "L%zu", c + 1);
  return buf;
}

/* A label as MATLAB writes text: UTF-16 code units (uint16 characters), here of
 * Latin-1 text given as UTF-8 (2-byte sequences only). */
static matvar_t *utf16_var(const char *name, const char *utf8) {
  uint16_t u[64];
  size_t n = 0;
  for (const unsigned char *p = (const unsigned char *)utf8; *p && n < 64; n++)
    if (*p >= 0xc0 && p[1])
      u[n] = (uint16_t)(((p[0] & 0x1f) << 6) | (p[1] & 0x3f)), p += 2;
    else
      u[n] = *p++;
  size_t dims[2] = {1, n};
  return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT16, 2, dims, u, 0);
}

static matvar_t *labels_var(const spec_t *s) {
  char b[32];
  if (s->labels == LABELS_NUMERIC) {
    size_t dims[2] = {1, s->nc};
    double *x = calloc(s->nc, sizeof *x);
    matvar_t *v = Mat_VarCreate("labels", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, x, 0);
    free(x);
    return v;
  }
  if (s->labels == LABELS_CHARMAT) { /* padded with blanks to the longest */
    size_t w = 0;
    for (size_t c = 0; c < s->nc; c++)
      if (strlen(label_of(s, c, b, sizeof b)) > w) w = strlen(label_of(s, c, b, sizeof b));
    char *m = malloc(s->nc * w + 1);
    for (size_t c = 0; c < s->nc; c++) {
      const char *l = label_of(s, c, b, sizeof b);
      for (size_t k = 0; k < w; k++)
        m[c + k * s->nc] = k < strlen(l) ? l[k] : ' '; /* column-major */
    }
    size_t dims[2] = {s->nc, w};
    matvar_t *v = Mat_VarCreate("labels", MAT_C_CHAR, MAT_T_UTF8, 2, dims, m, 0);
    free(m);
    return v;
  }
  size_t dims[2] = {1, s->nc};
  matvar_t *v = Mat_VarCreate("labels", MAT_C_CELL, MAT_T_CELL, 2, dims, NULL, 0);
  for (size_t c = 0; c < s->nc; c++)
    Mat_VarSetCell(v, (int)c,
                   s->utf16 ? utf16_var(NULL, label_of(s, c, b, sizeof b))
                            : char_var(NULL, label_of(s, c, b, sizeof b)));
  return v;
}

static void *typed(enum matio_classes cls, const double *x, size_t n, enum matio_types *t) {
  void *p = NULL;
  switch (cls) {
  case MAT_C_SINGLE: {
    float *f = malloc(n * sizeof *f);
    for (size_t i = 0; i < n; i++)
      f[i] = (float)x[i];
    p = f, *t = MAT_T_SINGLE;
    break;
  }
  case MAT_C_INT16: {
    int16_t *q = malloc(n * sizeof *q);
    for (size_t i = 0; i < n; i++)
      q[i] = (int16_t)x[i];
    p = q, *t = MAT_T_INT16;
    break;
  }
  default:
    p = malloc(n * sizeof(double));
    memcpy(p, x, n * sizeof(double));
    *t = MAT_T_DOUBLE;
  }
  return p;
}

static matvar_t *data_var(const spec_t *s) {
  if (s->bad == MAT_C_CHAR) return char_var("data", "not numbers");
  if (s->bad == MAT_C_CELL) {
    size_t dims[2] = {1, 1};
    matvar_t *v = Mat_VarCreate("data", MAT_C_CELL, MAT_T_CELL, 2, dims, NULL, 0);
    Mat_VarSetCell(v, 0, scalar_var(NULL, 1.0));
    return v;
  }
  size_t n = s->nc * s->ns;
  double *x = malloc(n * sizeof *x);
  for (size_t i = 0; i < s->ns; i++)
    for (size_t c = 0; c < s->nc; c++)
      x[s->transposed ? c + i * s->nc : i + c * s->ns] = value(i, c, s->nc); /* column-major */
  if (s->nan_at != 0) x[s->transposed ? 0 + 1 * s->nc : 1] = s->nan_at;
  size_t dims[2] = {s->transposed ? s->nc : s->ns, s->transposed ? s->ns : s->nc};
  matvar_t *v;
  if (s->complex_data) {
    double *im = calloc(n, sizeof *im);
    mat_complex_split_t z = {x, im};
    v = Mat_VarCreate("data", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &z, MAT_F_COMPLEX);
    free(im);
  } else {
    enum matio_types t;
    void *p = typed(s->narrow ? MAT_C_INT16 : s->cls ? s->cls : MAT_C_DOUBLE, x, n, &t);
    v = Mat_VarCreate("data", s->cls ? s->cls : MAT_C_DOUBLE, t, 2, dims, p, 0);
    free(p);
  }
  free(x);
  return v;
}

static matvar_t *rate_var(const spec_t *s, const char **name) {
  if (s->rate == RATE_FS) return *name = "fs", scalar_var("fs", rate_of());
  if (s->rate == RATE_VECTOR) {
    double x[3] = {400, 400, 400};
    size_t dims[2] = {1, 3};
    return *name = "fs", Mat_VarCreate("fs", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, x, 0);
  }
  if (s->rate != RATE_TIME) return NULL;
  double *t = malloc(s->ns * sizeof *t);
  for (size_t i = 0; i < s->ns; i++)
    t[i] = 10.0 + (double)i / 256.0; /* exact steps: 256 Hz */
  if (s->ns > 2) t[2] += s->time_jitter / 256.0;
  size_t dims[2] = {s->ns, 1};
  matvar_t *v = Mat_VarCreate("t", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, t, 0);
  free(t);
  return *name = "t", v;
}

static matvar_t *start_var(const spec_t *s) {
  if (s->start == START_ISO) return char_var("start", "2026-11-03T08:15:02Z");
  if (s->start == START_ISO_ZONE)
    return char_var("start", "2026-11-03 09:15:02.75+01:00"); /* the same second */
  /* 2026-11-03T08:15:02Z as days from year 0: 719529 + 20760 days + 29702 s */
  if (s->start == START_DATENUM) return scalar_var("start", 719529.0 + 20760.0 + 29702.0 / 86400.0);
  return NULL;
}

static matvar_t *junk_var(const spec_t *s, double *zeros) {
  size_t dims[2] = {1, s->junk_cells}, bd[2] = {JUNK_BLOCK, 1};
  matvar_t *v = Mat_VarCreate("junk", MAT_C_CELL, MAT_T_CELL, 2, dims, NULL, 0);
  for (size_t i = 0; i < s->junk_cells; i++) /* one buffer for all: not copied, not freed */
    Mat_VarSetCell(v, (int)i,
                   Mat_VarCreate(NULL, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, bd, zeros, MAT_F_DONT_COPY_DATA));
  return v;
}

/* Writes the file of s at path; false on a libmatio failure. */
static bool write_mat(const char *path, const spec_t *s) {
  remove(path);
  mat_t *mat = Mat_CreateVer(path, NULL, s->ver);
  if (!mat) return false;
  const char *rate_name = NULL;
  matvar_t *v[6] = {
      labels_var(s), s->no_data ? NULL : data_var(s), rate_var(s, &rate_name), start_var(s), NULL, NULL};
  double *zeros = s->junk_cells ? calloc(JUNK_BLOCK, sizeof *zeros) : NULL;
  if (s->junk_cells) v[4] = junk_var(s, zeros);
  enum matio_compression z = s->compress ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE;
  bool ok = true;
  if (s->top_level) {
    for (size_t i = 0; i < 6; i++)
      if (v[i]) ok = Mat_VarWrite(mat, v[i], z) == 0 && ok, Mat_VarFree(v[i]);
  } else {
    const char *all[] = {"labels", "data", rate_name, "start", "junk"}, *fields[5];
    unsigned nf = 0;
    for (size_t i = 0; i < 5; i++) /* only the fields present: a missing one is not there at all */
      if (v[i]) fields[nf++] = all[i];
    size_t dims[2] = {1, 1};
    matvar_t *rec = Mat_VarCreateStruct("rec", 2, dims, fields, nf);
    for (size_t i = 0; i < 5; i++)
      if (v[i]) Mat_VarSetStructFieldByName(rec, all[i], 0, v[i]);
    ok = Mat_VarWrite(mat, rec, z) == 0;
    Mat_VarFree(rec);
  }
  free(zeros);
  return Mat_Close(mat) == 0 && ok;
}

static spec_t good_spec(enum mat_ft ver, bool compress) {
  spec_t s;
  memset(&s, 0, sizeof s);
  s.ver = ver, s.compress = compress, s.nc = 3, s.ns = 5, s.rate = RATE_FS, s.cls = MAT_C_DOUBLE;
  return s;
}

static sw_mat_layout_t layout_of(const spec_t *s) {
  sw_mat_layout_t l;
  memset(&l, 0, sizeof l);
  const char *p = s->top_level ? "" : "rec.";
  snprintf(l.labels, sizeof l.labels, "%slabels", p);
  snprintf(l.data, sizeof l.data, "%sdata", p);
  if (s->rate == RATE_FS || s->rate == RATE_VECTOR) snprintf(l.rate, sizeof l.rate, "%sfs", p);
  if (s->rate == RATE_TIME) snprintf(l.time, sizeof l.time, "%st", p);
  if (s->rate == RATE_NONE) l.rate_hz = 1000.0;
  if (s->start != START_NONE) snprintf(l.start, sizeof l.start, "%sstart", p);
  return l;
}

/* ---- reading back ---- */

static void check_record(const spec_t *s, const sw_record_t *r) {
  char b[32];
  CHECK(r->n_channels == s->nc && r->n_samples == s->ns);
  if (r->n_channels != s->nc || r->n_samples != s->ns) return;
  for (size_t c = 0; c < s->nc; c++)
    CHECK_STR(r->channel[c], label_of(s, c, b, sizeof b));
  size_t bad = 0;
  for (size_t i = 0; i < s->ns; i++)
    for (size_t c = 0; c < s->nc; c++)
      bad += r->ue[i * s->nc + c] != value(i, c, s->nc) || r->kind[c] != SW_KIND_STRAIN;
  CHECK(bad == 0);
  double want = s->rate == RATE_FS ? 400.0 : s->rate == RATE_TIME ? 256.0 : 1000.0;
  CHECK(r->rate_hz == want);
  CHECK_STR(r->start_utc, s->start == START_NONE ? "" : "2026-11-03T08:15:02Z");
  CHECK(r->bridge[0] == 0 && r->passage[0] == 0 && r->train[0] == 0 && r->span == 0);
  CHECK(isnan(r->speed_mps) && isnan(r->temperature_c));
}

/* Reads the file of s with its layout; returns the status, message in msg. */
static sw_status_t read_spec(const char *path, const spec_t *s, sw_record_t **r, char *msg, size_t n) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.verbosity = SW_QUIET;
  sw_mat_layout_t l = layout_of(s);
  sw_status_t st = sw_record_read_mat(&ctx, path, &l, r);
  snprintf(msg, n, "%s", st ? ctx.msg : "");
  return st;
}

static void good(const char *name, const spec_t *s) {
  char p[512], msg[SW_MSG_MAX];
  path_in(p, sizeof p, name);
  CHECK(write_mat(p, s));
  CHECK(sw_is_mat_file(p));
  sw_record_t *r = NULL;
  sw_status_t st = read_spec(p, s, &r, msg, sizeof msg);
  if (st) fprintf(stderr, "%s: %s\n", name, msg);
  CHECK(st == SW_OK && r);
  if (r) check_record(s, r);
  sw_record_destroy(r);
}

static void test_good(void) {
  const enum mat_ft vers[] = {MAT_FT_MAT5, MAT_FT_MAT5, MAT_FT_MAT73, MAT_FT_MAT73};
  const bool comp[] = {false, true, false, true};
  for (size_t k = 0; k < 4; k++) {
    char name[64];
    spec_t s = good_spec(vers[k], comp[k]);
    snprintf(name, sizeof name, "struct-%zu.mat", k);
    good(name, &s);
    s.top_level = true, s.start = START_ISO;
    snprintf(name, sizeof name, "top-%zu.mat", k);
    good(name, &s);
    s = good_spec(vers[k], comp[k]);
    s.labels = LABELS_CHARMAT, s.names[0] = "SG1", s.names[1] = "SG10", s.names[2] = "T";
    s.cls = MAT_C_SINGLE, s.start = START_DATENUM;
    snprintf(name, sizeof name, "charmat-single-%zu.mat", k);
    good(name, &s);
    s = good_spec(vers[k], comp[k]);
    s.cls = MAT_C_INT16, s.transposed = true, s.rate = RATE_TIME, s.ns = 7, s.start = START_ISO_ZONE;
    snprintf(name, sizeof name, "int16-transposed-time-%zu.mat", k);
    good(name, &s);
    s = good_spec(vers[k], comp[k]);
    s.rate = RATE_NONE, s.nc = 4, s.ns = 4; /* square: samples x channels */
    snprintf(name, sizeof name, "square-%zu.mat", k);
    good(name, &s);
    if (vers[k] == MAT_FT_MAT5) {
      s = good_spec(vers[k], comp[k]);
      s.narrow = true;
      snprintf(name, sizeof name, "narrow-%zu.mat", k);
      good(name, &s);
    }
    s = good_spec(vers[k], comp[k]);
    s.utf16 = true, s.names[0] = "Dehnung-\xc3\xa4", s.names[1] = "\xc2\xb5S2", s.names[2] = "S3";
    snprintf(name, sizeof name, "utf16-%zu.mat", k);
    good(name, &s);
    s = good_spec(vers[k], comp[k]);
    s.nc = 1, s.ns = 6, s.transposed = true; /* a 1 x 6 row of one channel */
    snprintf(name, sizeof name, "row-%zu.mat", k);
    good(name, &s);
  }
}

/* ---- refusals ---- */

/* The file of s is refused (code) with a message naming the file and every word. */
static void refused_file(const char *p, const spec_t *s, sw_status_t code, const char *w1, const char *w2) {
  char msg[SW_MSG_MAX];
  sw_record_t *r = NULL;
  sw_status_t st = read_spec(p, s, &r, msg, sizeof msg);
  if (getenv("SW_TEST_VERBOSE")) fprintf(stderr, "refused: %s\n", msg);
  CHECK(st == code && r == NULL);
  CHECK(strncmp(msg, p, strlen(p)) == 0);
  CHECK(w1 == NULL || strstr(msg, w1));
  CHECK(w2 == NULL || strstr(msg, w2));
  if (st != code || strncmp(msg, p, strlen(p)) || (w1 && !strstr(msg, w1)) || (w2 && !strstr(msg, w2)))
    fprintf(stderr, "  status %d, message: %s\n  (wanted %d, '%s', '%s')\n", (int)st, msg, (int)code,
            w1 ? w1 : "", w2 ? w2 : "");
  sw_record_destroy(r);
}

static void refused(const char *name, const spec_t *s, const char *w1, const char *w2) {
  char p[512];
  path_in(p, sizeof p, name);
  CHECK(write_mat(p, s));
  refused_file(p, s, SW_EDATA, w1, w2);
}

static void test_refusals(enum mat_ft ver, bool compress) {
  spec_t s = good_spec(ver, compress);
  s.labels = LABELS_NUMERIC;
  refused("labels-numeric.mat", &s, "variable rec.labels: is a double array", "expected a cell array");
  s = good_spec(ver, compress);
  s.bad = MAT_C_CHAR;
  refused("data-string.mat", &s, "variable rec.data: is a char array", "expected a real numeric matrix");
  s.bad = MAT_C_CELL;
  refused("data-cell.mat", &s, "variable rec.data: is a cell array", "expected a real numeric matrix");
  s = good_spec(ver, compress);
  s.complex_data = true;
  refused("data-complex.mat", &s, "variable rec.data: is a complex double array", "real numeric");
  s = good_spec(ver, compress);
  s.rate = RATE_VECTOR;
  refused("fs-vector.mat", &s, "variable rec.fs: is 1x3", "scalar");
  s = good_spec(ver, compress);
  s.no_data = true;
  refused("no-data.mat", &s, "variable rec.data", "no field data");
  s = good_spec(ver, compress);
  s.top_level = true, s.no_data = true;
  refused("no-data-top.mat", &s, "variable data: not in the file", NULL);
  s = good_spec(ver, compress);
  s.names[0] = "A", s.names[1] = "B", s.names[2] = "C", s.names[3] = "D", s.nc = 4;
  s.ns = 5;
  { /* four labels, data 5 x 3 */
    char p[512];
    path_in(p, sizeof p, "count.mat");
    spec_t w = s;
    w.nc = 3;
    mat_t *mat = Mat_CreateVer(p, NULL, ver);
    const char *fields[] = {"labels", "data", "fs"};
    size_t dims[2] = {1, 1};
    matvar_t *rec = Mat_VarCreateStruct("rec", 2, dims, fields, 3);
    Mat_VarSetStructFieldByName(rec, "labels", 0, labels_var(&s));
    Mat_VarSetStructFieldByName(rec, "data", 0, data_var(&w));
    Mat_VarSetStructFieldByName(rec, "fs", 0, scalar_var("fs", 400));
    CHECK(Mat_VarWrite(mat, rec, compress ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE) == 0);
    Mat_VarFree(rec);
    Mat_Close(mat);
    refused_file(p, &s, SW_EDATA, "variable rec.data: is 5x3", "with 4 channels");
  }
  s = good_spec(ver, compress);
  s.names[0] = "SG1", s.names[1] = "SG2", s.names[2] = "SG1";
  refused("duplicate.mat", &s, "label 'SG1' is both 1 and 3", "unique");
  s = good_spec(ver, compress);
  s.nan_at = NAN;
  refused("nan.mat", &s, "variable rec.data: (2,1) (channel 'L1') is NaN", "finite");
  s.nan_at = -INFINITY;
  refused("inf.mat", &s, "is -Inf", NULL);
  s = good_spec(ver, compress);
  s.rate = RATE_TIME, s.time_jitter = 0.2;
  refused("jitter.mat", &s, "variable rec.t: (3) is", "within 10 %");
  s.time_jitter = -1.5;
  refused("backwards.mat", &s, "variable rec.t: (3) is", "increasing");
}

/* A good file cut at several lengths: refused, never a record, never a crash. */
static void test_truncated(enum mat_ft ver, bool compress) {
  char p[512], q[512];
  path_in(p, sizeof p, "whole.mat");
  path_in(q, sizeof q, "cut.mat");
  spec_t s = good_spec(ver, compress);
  s.ns = 50, s.start = START_ISO;
  CHECK(write_mat(p, &s));
  char *buf = NULL;
  size_t len = 0;
  CHECK(sw_file_read_all(NULL, p, 1 << 24, &buf, &len) == SW_OK);
  /* lengths from the end (the last variable's last bytes: 5 cuts into the start text,
   * after its padding of 4) and from the start */
  const size_t from_end[] = {5, 8, 40},
               cuts[] = {10, 127, 128, 140, 200, 300, 500, 700, 1000, 2000, 3000, 4000};
  const size_t n_end = sizeof from_end / sizeof from_end[0];
  for (size_t i = 0; buf && i < n_end + sizeof cuts / sizeof cuts[0]; i++) {
    size_t n = i < n_end ? len - from_end[i] : cuts[i - n_end];
    if (n >= len) continue;
    FILE *f = fopen(q, "wb");
    fwrite(buf, 1, n, f);
    fclose(f);
    char msg[SW_MSG_MAX];
    sw_record_t *r = NULL;
    sw_status_t st = read_spec(q, &s, &r, msg, sizeof msg);
    /* libmatio does not check a zlib stream's checksum (its last 4 bytes): a compressed
     * file cut there, its data whole, may give the complete record, and must be right */
    bool trailer = compress && i < n_end && from_end[i] <= 8;
    if (trailer && st == SW_OK && r)
      check_record(&s, r);
    else
      CHECK(st == SW_EDATA && r == NULL && strncmp(msg, q, strlen(q)) == 0);
    /* a v5 file cut after its header says so (its elements' tags give their lengths) */
    if (ver == MAT_FT_MAT5 && n > 128) CHECK_CONTAINS(msg, "truncated");
    if (st != SW_EDATA && !trailer)
      fprintf(stderr, "cut at %zu of %zu: status %d %s\n", n, len, (int)st, msg);
    sw_record_destroy(r);
  }
  free(buf);
}

/* Patches the dimensions of the uncompressed v5 variable data (a top-level double
 * matrix, the last written) to rows x cols. The variable's array dimensions element:
 * tag miINT32 (5), 8 bytes, then the two int32. Found by searching for the tag and the
 * written dims. */
static bool patch_dims(const char *path, int32_t old_r, int32_t old_c, uint32_t rows, uint32_t cols) {
  char *buf = NULL;
  size_t len = 0;
  if (sw_file_read_all(NULL, path, 1 << 24, &buf, &len) != SW_OK) return false;
  int32_t pat[4] = {5, 8, old_r, old_c};
  bool done = false;
  for (size_t i = 128; !done && i + sizeof pat <= len; i += 8)
    if (memcmp(buf + i, pat, sizeof pat) == 0) {
      memcpy(buf + i + 8, &rows, 4);
      memcpy(buf + i + 12, &cols, 4);
      done = true;
    }
  FILE *f = fopen(path, "wb");
  done = done && f && fwrite(buf, 1, len, f) == len;
  if (f) fclose(f);
  free(buf);
  return done;
}

static void test_absurd_sizes(void) {
  char p[512];
  path_in(p, sizeof p, "absurd.mat");
  spec_t s = good_spec(MAT_FT_MAT5, false);
  s.top_level = true, s.nc = 3, s.ns = 11;
  const uint32_t sizes[][2] = {{0x7fffffffu, 3},
                               {11, 0x7fffffffu},
                               {0x7fffffffu, 0x7fffffffu},
                               {0x80000000u, 0x80000000u},
                               {4000001u, 3}};
  const char *words[] = {"samples, expected at most", "is 11x2147483647", NULL, NULL,
                         "samples, expected at most"};
  for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
    CHECK(write_mat(p, &s));
    CHECK(patch_dims(p, 11, 3, sizes[i][0], sizes[i][1]));
    refused_file(p, &s, SW_EDATA, "variable data", words[i]);
  }
}

/* A compressed struct whose other field, a cell of 8 MiB blocks of zeros, inflates to
 * more than the reader reads of a file (640 MiB): refused from the description, before
 * anything is inflated into memory. (Reduced mode: 2 blocks, read, as within bound.) */
static void test_bomb(void) {
  char p[512];
  path_in(p, sizeof p, "bomb.mat");
  spec_t s = good_spec(MAT_FT_MAT5, true);
  s.junk_cells = check_reduced() ? 2 : 82;
  CHECK(write_mat(p, &s));
  struct stat sb;
  CHECK(stat(p, &sb) == 0 && sb.st_size < (2 << 20)); /* small on disk */
  if (check_reduced()) {
    sw_record_t *r = NULL;
    char msg[SW_MSG_MAX];
    CHECK(read_spec(p, &s, &r, msg, sizeof msg) == SW_OK && r);
    if (r) check_record(&s, r);
    sw_record_destroy(r);
  } else {
    refused_file(p, &s, SW_EDATA, "variable rec: holds more than 640 MiB", "before reading any");
  }
}

static void test_not_mat(void) {
  char p[512];
  path_in(p, sizeof p, "text.mat");
  FILE *f = fopen(p, "w");
  fprintf(f, "time_s,S1\n0,1\n");
  fclose(f);
  spec_t s = good_spec(MAT_FT_MAT5, false);
  CHECK(!sw_is_mat_file(p));
  refused_file(p, &s, SW_EDATA, "not a MAT file", NULL);
  path_in(p, sizeof p, "missing.mat");
  refused_file(p, &s, SW_ENOINPUT, "cannot open", NULL);
  CHECK(!sw_is_mat_file(p));
  refused_file(tmpdir, &s, SW_ENOINPUT, "cannot open", NULL);
}

/* ---- in the HDF5 reader's process ---- */

static sw_status_t count_sink(void *user, const char *source, const char *group, const sw_record_t *r,
                              sw_status_t st, const char *reason) {
  (void)source, (void)group, (void)reason;
  if (st == SW_OK && r && r->n_channels == 2) (*(size_t *)user)++;
  return SW_OK;
}

static void test_isolated(void) {
  char good_p[512], bad_p[512], h5[512];
  path_in(good_p, sizeof good_p, "iso-good.mat");
  path_in(bad_p, sizeof bad_p, "iso-bad.mat");
  path_in(h5, sizeof h5, "iso.h5");
  spec_t s = good_spec(MAT_FT_MAT73, false);
  s.start = START_ISO;
  CHECK(write_mat(good_p, &s));
  spec_t b = good_spec(MAT_FT_MAT5, true);
  b.bad = MAT_C_CELL;
  CHECK(write_mat(bad_p, &b));
  sw_record_t *rec = NULL;
  CHECK(sw_record_create(NULL, 2, 3, &rec) == SW_OK);
  snprintf(rec->bridge, sizeof rec->bridge, "b"), rec->span = 1;
  snprintf(rec->passage, sizeof rec->passage, "p1");
  snprintf(rec->start_utc, sizeof rec->start_utc, "2026-11-03T08:15:02Z");
  snprintf(rec->channel[0], SW_ID_MAX, "S1"), snprintf(rec->channel[1], SW_ID_MAX, "S2");
  rec->rate_hz = 100;
  const sw_record_t *one[] = {rec};
  CHECK(sw_record_write_hdf5(NULL, one, 1, h5) == SW_OK);
  sw_record_destroy(rec);

  char crash[1024] = "";
  const char *data = getenv("SW_TEST_DATA"); /* tests/data */
  /* not in the reduced mode: memcheck follows the forked child and would log libhdf5's
   * invalid read there (the child's, not a failure of the run, but noise in its log) */
  if (check_reduced())
    fprintf(stderr, "test_mat: reduced mode: the child's crash is not tested\n");
  else if (data && data[0])
    snprintf(crash, sizeof crash, "%s/../fuzz/libmatio-faults/v73-heap-object-segv.mat", data);
  else
    fprintf(stderr, "test_mat: SW_TEST_DATA not set: the child's crash is not tested\n");
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.verbosity = SW_QUIET;
  sw_hdf5_reader_t *h = NULL;
  CHECK(sw_hdf5_reader_create(&ctx, &h) == SW_OK);
  for (int round = 0; h && round < 2; round++) {
    sw_mat_layout_t l = layout_of(&s);
    sw_record_t *r = NULL;
    CHECK(sw_hdf5_reader_read_mat(&ctx, h, good_p, &l, &r) == SW_OK && r);
    if (r) check_record(&s, r);
    sw_record_destroy(r);
    r = NULL;
    l = layout_of(&b);
    CHECK(sw_hdf5_reader_read_mat(&ctx, h, bad_p, &l, &r) == SW_EDATA && r == NULL);
    CHECK(strncmp(ctx.msg, bad_p, strlen(bad_p)) == 0 && strstr(ctx.msg, "is a cell array"));
    size_t n = 0, got = 0;
    CHECK(sw_hdf5_reader_read(&ctx, h, h5, count_sink, &got, &n) == SW_OK && n == 1 && got == 1);
    /* a HDF5 file as a MAT file */
    CHECK(sw_hdf5_reader_read_mat(&ctx, h, h5, &l, &r) == SW_EDATA && r == NULL);
    CHECK(strstr(ctx.msg, "not a MAT file") != NULL);
    /* a v7.3 file on which libhdf5 crashes inside libmatio: the child's crash is a
     * rejection naming the file, and the next file gets a new child */
    if (crash[0]) {
      l = layout_of(&s);
      CHECK(sw_hdf5_reader_read_mat(&ctx, h, crash, &l, &r) == SW_EDATA && r == NULL);
      CHECK(strncmp(ctx.msg, crash, strlen(crash)) == 0);
      if (getenv("SW_TEST_VERBOSE")) fprintf(stderr, "refused: %s\n", ctx.msg);
#ifdef __SANITIZE_ADDRESS__
      /* AddressSanitizer catches the fault and ends the child: with its exit status,
       * or with SIGABRT under ASAN_OPTIONS=abort_on_error=1 (scripts/test.sh) */
      CHECK(strstr(ctx.msg, "the MATLAB reader stopped without finishing") != NULL ||
            strstr(ctx.msg, "the MATLAB reader failed on this file (") != NULL);
#else
      CHECK(strstr(ctx.msg, "the MATLAB reader failed on this file (") &&
            strstr(ctx.msg, "the file is damaged"));
#endif
      n = got = 0;
      CHECK(sw_hdf5_reader_read(&ctx, h, h5, count_sink, &got, &n) == SW_OK && n == 1 && got == 1);
    }
  }
  sw_hdf5_reader_destroy(h);
}

/* ---- the fuzzer's seeds ---- */

/* Writes the file of s at DIR/NAME with the control byte c appended (the layout of
 * tests/fuzz/fuzz_mat.c's layout_for: bit 0 top-level, bits 1-2 the rate, bit 3 a start). */
static bool write_seed(const char *dir, const char *name, const spec_t *s, unsigned char c) {
  char p[600];
  snprintf(p, sizeof p, "%s/%s", dir, name);
  if (!write_mat(p, s)) return false;
  FILE *f = fopen(p, "ab");
  bool ok = f && fputc(c, f) != EOF;
  return f && fclose(f) == 0 && ok;
}

static int write_corpus(const char *dir) {
  spec_t s = good_spec(MAT_FT_MAT5, false);
  s.start = START_ISO;
  bool ok = write_seed(dir, "v5-struct.mat", &s, 8);
  s = good_spec(MAT_FT_MAT5, true);
  s.top_level = true, s.labels = LABELS_CHARMAT, s.cls = MAT_C_INT16, s.rate = RATE_TIME;
  s.start = START_DATENUM;
  ok = write_seed(dir, "v5z-top.mat", &s, 1 | 2 | 8) && ok;
  s = good_spec(MAT_FT_MAT5, true);
  s.transposed = true, s.cls = MAT_C_SINGLE;
  ok = write_seed(dir, "v5z-struct.mat", &s, 0) && ok;
  s = good_spec(MAT_FT_MAT73, false);
  s.start = START_ISO;
  ok = write_seed(dir, "v73-struct.mat", &s, 8) && ok;
  s = good_spec(MAT_FT_MAT73, false);
  s.top_level = true, s.labels = LABELS_CHARMAT, s.rate = RATE_TIME;
  ok = write_seed(dir, "v73-top.mat", &s, 1 | 2) && ok;
  return ok ? 0 : 1;
}

int main(int argc, char **argv) {
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* as the CLI: v7.3 files are read by libhdf5 */
  if (argc == 3 && strcmp(argv[1], "--corpus") == 0) return write_corpus(argv[2]);
  const char *base = getenv("TMPDIR");
  snprintf(tmpdir, sizeof tmpdir, "%s/sw-mat-XXXXXX", base && *base ? base : "/tmp");
  if (!mkdtemp(tmpdir)) {
    perror("mkdtemp");
    return 1;
  }
  test_good();
  test_refusals(MAT_FT_MAT5, false);
  test_refusals(MAT_FT_MAT5, true);
  test_refusals(MAT_FT_MAT73, false);
  test_truncated(MAT_FT_MAT5, false);
  test_truncated(MAT_FT_MAT5, true);
  test_truncated(MAT_FT_MAT73, false);
  test_absurd_sizes();
  test_bomb();
  test_not_mat();
  test_isolated();

  check_remove_dir(tmpdir); /* a failed run's files kept for a look */
  return check_summary();
}
