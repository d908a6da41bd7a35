/* HDF5 passage records: the writer and the reader of the layout of sw_io.h ("HDF5
 * records"). Every HDF5 call is checked and every handle closed on every path; the
 * library's error-printing setting is never touched (the CLI owns it, see sw_io.h). */
#define _POSIX_C_SOURCE 200809L /* fsync, fileno */

#include <errno.h>
#include <fcntl.h>
#include <hdf5.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sw_io.h"

#define FORMAT_ID "strainwatch-record 1"
#define UNIT "microstrain"
#define PASSAGES "passages"
#define DS_STRAIN "strain_ue"
#define DS_CHANNELS "channels"

/* The transposition between the sample-major record and the channel-major dataset
 * goes through a block of rows: 8 channels fill a 64-byte cache line of a record's
 * row, and the block stays under 8 MiB, so memory is the record plus little. */
#define BLOCK_CHANNELS 8
#define BLOCK_VALUES ((size_t)1 << 20)

/* Fixed-length strings longer than this are refused before reading: a padded id is
 * at most SW_ID_MAX bytes of text, and this bounds what a header can make us allocate
 * (channels × size). */
#define FIXED_STRING_MAX 4096

/* ---- messages ---- */

/* Where a message points: "FILE: group /passages/NAME" or "FILE: records[3] (...)". */
typedef struct where {
  char pre[768];
} where_t;

static sw_status_t wfail(sw_ctx_t *c, const where_t *w, sw_status_t code, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

static sw_status_t wfail(sw_ctx_t *c, const where_t *w, sw_status_t code, const char *fmt, ...) {
  char m[SW_MSG_MAX];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(m, sizeof m, sw_msg(fmt), ap);
  va_end(ap);
  return sw_fail(c, code, "%s: %s", w->pre, m);
}

typedef struct why {
  char *buf;
  size_t n;
} why_t;

static herr_t why_cb(unsigned n, const H5E_error2_t *e, void *data) {
  why_t *w = data;
  if (n == 0 && e && e->desc) snprintf(w->buf, w->n, "%s", e->desc);
  return 0;
}

/* The innermost message of the thread's HDF5 error stack (where the library found the
 * problem), read without printing or changing the printing setting. */
static const char *h5_why(char *buf, size_t n) {
  buf[0] = '\0';
  why_t w = {buf, n};
  if (H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, why_cb, &w) < 0 || !buf[0]) snprintf(buf, n, "no detail");
  return buf;
}

/* Closes an HDF5 handle of any kind; 0 for an invalid (never opened) handle. */
static herr_t h5_close(hid_t id) {
  if (id < 0) return 0;
  switch (H5Iget_type(id)) {
  case H5I_FILE: return H5Fclose(id);
  case H5I_GROUP: return H5Gclose(id);
  case H5I_DATASET: return H5Dclose(id);
  case H5I_ATTR: return H5Aclose(id);
  case H5I_DATATYPE: return H5Tclose(id);
  case H5I_DATASPACE: return H5Sclose(id);
  case H5I_GENPROP_LST: return H5Pclose(id);
  default: return -1;
  }
}

/* Closes id; a failure becomes *st (code) unless *st already holds one. */
static void wclose(sw_status_t *st, sw_ctx_t *c, const where_t *w, hid_t id, sw_status_t code) {
  if (h5_close(id) < 0 && *st == SW_OK) {
    char why[512];
    *st = wfail(c, w, code, "cannot close an HDF5 object (HDF5: %s)", h5_why(why, sizeof why));
  }
}

static const char *class_word(H5T_class_t c) {
  switch (c) {
  case H5T_INTEGER: return "integer";
  case H5T_FLOAT: return "floating point";
  case H5T_STRING: return "string";
  case H5T_TIME: return "time";
  case H5T_BITFIELD: return "bitfield";
  case H5T_OPAQUE: return "opaque";
  case H5T_COMPOUND: return "compound";
  case H5T_REFERENCE: return "reference";
  case H5T_ENUM: return "enumeration";
  case H5T_VLEN: return "variable-length sequence";
  case H5T_ARRAY: return "array";
  default: return "unknown";
  }
}

/* ---- rules of a record, shared by the writer and the reader ---- */

/* A text field: NUL-terminated within its array, and (if required) not empty, no
 * control characters. what is "attribute " for the reader, "" for the writer. */
static sw_status_t check_text(sw_ctx_t *c, const char *what, const char *field, const char *s, size_t cap,
                              bool required) {
  if (!memchr(s, '\0', cap))
    return sw_fail(c, SW_EDATA, "%s%s is not terminated within %zu bytes, expected at most %zu characters",
                   what, field, cap, cap - 1);
  if (required && !s[0]) return sw_fail(c, SW_EDATA, "%s%s is empty, expected a name", what, field);
  for (const unsigned char *p = (const unsigned char *)s; *p; p++)
    if (*p < 0x20 || *p == 0x7f)
      return sw_fail(c, SW_EDATA, "%s%s has the control character 0x%02x, expected printable text", what,
                     field, *p);
  return SW_OK;
}

static sw_status_t check_header(sw_ctx_t *c, const char *what, const sw_record_t *r) {
  sw_status_t st;
  if ((st = check_text(c, what, "bridge", r->bridge, sizeof r->bridge, true))) return st;
  if (r->span < 1) return sw_fail(c, SW_EDATA, "%sspan is %u, expected a span number from 1", what, r->span);
  if ((st = check_text(c, what, "passage", r->passage, sizeof r->passage, true))) return st;
  if ((st = check_text(c, what, "start_utc", r->start_utc, sizeof r->start_utc, true))) return st;
  long long t;
  if (sw_time_parse_utc(NULL, r->start_utc, &t, NULL) != SW_OK)
    return sw_fail(c, SW_EDATA, "%sstart_utc is '%s', expected a UTC time YYYY-MM-DDTHH:MM:SSZ", what,
                   r->start_utc);
  if (!(r->rate_hz >= SW_HDF5_RATE_MIN_HZ && r->rate_hz <= SW_HDF5_RATE_MAX_HZ))
    return sw_fail(c, SW_EDATA, "%ssample_rate_hz is %g, expected %g to %g Hz", what, r->rate_hz,
                   SW_HDF5_RATE_MIN_HZ, SW_HDF5_RATE_MAX_HZ);
  if ((st = check_text(c, what, "train", r->train, sizeof r->train, false))) return st;
  if (!isnan(r->speed_mps) && !(r->speed_mps > 0 && r->speed_mps <= SW_HDF5_SPEED_MAX_MPS))
    return sw_fail(c, SW_EDATA, "%sspeed_mps is %g, expected more than 0 and at most %g m/s", what,
                   r->speed_mps, SW_HDF5_SPEED_MAX_MPS);
  if (!isnan(r->temperature_c) && !(r->temperature_c >= -80 && r->temperature_c <= 100))
    return sw_fail(c, SW_EDATA,
                   "%stemperature_c is %g, expected the girder's temperature in degrees Celsius (-80 to 100)",
                   what, r->temperature_c);
  return SW_OK;
}

/* Sizes within the limits of sw_io.h; what names the thing measured. */
static sw_status_t check_sizes(sw_ctx_t *c, const char *what, unsigned long long nc, unsigned long long ns) {
  if (nc == 0) return sw_fail(c, SW_EDATA, "%s has no channels, expected at least one", what);
  if (nc > SW_HDF5_MAX_CHANNELS)
    return sw_fail(c, SW_EDATA, "%s has %llu channels, expected at most %u", what, nc, SW_HDF5_MAX_CHANNELS);
  if (ns == 0) return sw_fail(c, SW_EDATA, "%s has no samples, expected at least one", what);
  if (ns > SW_HDF5_MAX_SAMPLES)
    return sw_fail(c, SW_EDATA, "%s has %llu samples per channel, expected at most %u", what, ns,
                   SW_HDF5_MAX_SAMPLES);
  if (nc * ns > SW_HDF5_MAX_VALUES) /* both bounded above: no overflow */
    return sw_fail(c, SW_EDATA, "%s has %llu x %llu = %llu values, expected at most %zu", what, nc, ns,
                   nc * ns, SW_HDF5_MAX_VALUES);
  return SW_OK;
}

/* Channel ids: text, unique. reader: messages name the rows of dataset channels. */
static sw_status_t check_channels(sw_ctx_t *c, const sw_record_t *r, bool reader) {
  char label[64];
  for (size_t i = 0; i < r->n_channels; i++) {
    snprintf(label, sizeof label, reader ? "dataset channels row %zu" : "channel[%zu]", i);
    sw_status_t st = check_text(c, "", label, r->channel[i], sizeof r->channel[i], true);
    if (st) return st;
    for (size_t j = 0; j < i; j++) /* at most SW_HDF5_MAX_CHANNELS: quadratic is fine */
      if (strcmp(r->channel[i], r->channel[j]) == 0)
        return sw_fail(c, SW_EDATA, "%s: channel id '%s' is also at row %zu, expected unique ids", label,
                       r->channel[i], j);
  }
  return SW_OK;
}

static const char *nonfinite_word(double x) { return isnan(x) ? "NaN" : x > 0 ? "+Inf" : "-Inf"; }

static size_t block_rows(size_t nc, size_t ns) {
  size_t b = nc < BLOCK_CHANNELS ? nc : BLOCK_CHANNELS;
  while (b > 1 && b * ns > BLOCK_VALUES)
    b--;
  return b;
}

/* ---- writer ---- */

/* Handles shared by all groups of one file being written. */
typedef struct wfile {
  hid_t passages, gcpl, dcpl, dcpl_strain, str_t, scalar;
} wfile_t;

static sw_status_t put_attr(sw_ctx_t *c, const where_t *w, hid_t g, const char *name, hid_t ftype,
                            hid_t mtype, hid_t space, const void *value) {
  char why[512];
  hid_t a = H5Acreate2(g, name, ftype, space, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0)
    return wfail(c, w, SW_EIO, "cannot create attribute %s (HDF5: %s)", name, h5_why(why, sizeof why));
  sw_status_t st = SW_OK;
  if (H5Awrite(a, mtype, value) < 0)
    st = wfail(c, w, SW_EIO, "cannot write attribute %s (HDF5: %s)", name, h5_why(why, sizeof why));
  wclose(&st, c, w, a, SW_EIO);
  return st;
}

static sw_status_t put_str(sw_ctx_t *c, const where_t *w, const wfile_t *f, hid_t g, const char *name,
                           const char *value) {
  return put_attr(c, w, g, name, f->str_t, f->str_t, f->scalar, &value);
}

/* Moves rows c0 .. c0 + rows − 1 of the strain dataset d (file space fs) between
 * the file and buf (rows × ns), remaking the memory space *ms when the block's
 * height changes; the same code reads and writes so the two cannot drift apart. */
static sw_status_t strain_block(sw_ctx_t *c, const where_t *w, hid_t d, hid_t fs, hid_t *ms, size_t *ms_rows,
                                size_t c0, size_t rows, size_t ns, double *buf, int writing) {
  char why[512];
  sw_status_t st = SW_OK, code = writing ? SW_EIO : SW_EDATA;
  hsize_t start[2] = {c0, 0}, count[2] = {rows, ns};
  if (rows != *ms_rows) {
    wclose(&st, c, w, *ms, code);
    *ms = H5I_INVALID_HID;
    if (st == SW_OK && (*ms = H5Screate_simple(2, count, NULL)) < 0)
      st = wfail(c, w, code, "cannot make a dataspace (HDF5: %s)", h5_why(why, sizeof why));
    *ms_rows = rows;
  }
  if (st == SW_OK && (H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL) < 0 ||
                      (writing ? H5Dwrite(d, H5T_NATIVE_DOUBLE, *ms, fs, H5P_DEFAULT, buf)
                               : H5Dread(d, H5T_NATIVE_DOUBLE, *ms, fs, H5P_DEFAULT, buf)) < 0))
    st = writing ? wfail(c, w, code, "cannot write dataset %s rows %zu to %zu (HDF5: %s)", DS_STRAIN, c0,
                         c0 + rows - 1, h5_why(why, sizeof why))
                 : wfail(c, w, code, "cannot read dataset %s rows %zu to %zu (HDF5: %s)", DS_STRAIN, c0,
                         c0 + rows - 1, h5_why(why, sizeof why));
  return st;
}

static sw_status_t write_strain(sw_ctx_t *c, const where_t *w, const wfile_t *f, hid_t g,
                                const sw_record_t *r) {
  char why[512];
  sw_status_t st = SW_OK;
  const size_t nc = r->n_channels, ns = r->n_samples;
  const size_t b = block_rows(nc, ns);
  hsize_t dims[2] = {nc, ns};
  hid_t fs = H5I_INVALID_HID, ms = H5I_INVALID_HID, d = H5I_INVALID_HID;
  double *buf = sw_calloc(c, b * ns, sizeof *buf);
  if (!buf) return SW_ENOMEM;
  if ((fs = H5Screate_simple(2, dims, NULL)) < 0 ||
      (d = H5Dcreate2(g, DS_STRAIN, H5T_IEEE_F64LE, fs, H5P_DEFAULT, f->dcpl_strain, H5P_DEFAULT)) < 0)
    st = wfail(c, w, SW_EIO, "cannot create dataset %s (HDF5: %s)", DS_STRAIN, h5_why(why, sizeof why));
  size_t ms_rows = 0;
  for (size_t c0 = 0; st == SW_OK && c0 < nc; c0 += b) {
    size_t rows = nc - c0 < b ? nc - c0 : b;
    for (size_t k = 0; k < ns; k++) {
      const double *row = r->ue + k * nc + c0;
      for (size_t i = 0; i < rows; i++)
        buf[i * ns + k] = row[i];
    }
    st = strain_block(c, w, d, fs, &ms, &ms_rows, c0, rows, ns, buf, 1);
  }
  wclose(&st, c, w, ms, SW_EIO);
  wclose(&st, c, w, d, SW_EIO);
  wclose(&st, c, w, fs, SW_EIO);
  free(buf);
  return st;
}

static sw_status_t write_channels(sw_ctx_t *c, const where_t *w, const wfile_t *f, hid_t g,
                                  const sw_record_t *r) {
  char why[512];
  sw_status_t st = SW_OK;
  hsize_t n = r->n_channels;
  const char **ids = sw_calloc(c, r->n_channels, sizeof *ids);
  if (!ids) return SW_ENOMEM;
  for (size_t i = 0; i < r->n_channels; i++)
    ids[i] = r->channel[i];
  hid_t s = H5I_INVALID_HID, d = H5I_INVALID_HID;
  if ((s = H5Screate_simple(1, &n, NULL)) < 0 ||
      (d = H5Dcreate2(g, DS_CHANNELS, f->str_t, s, H5P_DEFAULT, f->dcpl, H5P_DEFAULT)) < 0)
    st = wfail(c, w, SW_EIO, "cannot create dataset %s (HDF5: %s)", DS_CHANNELS, h5_why(why, sizeof why));
  else if (H5Dwrite(d, f->str_t, H5S_ALL, H5S_ALL, H5P_DEFAULT, ids) < 0)
    st = wfail(c, w, SW_EIO, "cannot write dataset %s (HDF5: %s)", DS_CHANNELS, h5_why(why, sizeof why));
  wclose(&st, c, w, d, SW_EIO);
  wclose(&st, c, w, s, SW_EIO);
  free(ids);
  return st;
}

static sw_status_t write_group(sw_ctx_t *c, const where_t *w, const wfile_t *f, const sw_record_t *r) {
  char why[512];
  hid_t g = H5Gcreate2(f->passages, r->passage, H5P_DEFAULT, f->gcpl, H5P_DEFAULT);
  if (g < 0)
    return wfail(c, w, SW_EIO, "cannot create group /%s/%s (HDF5: %s)", PASSAGES, r->passage,
                 h5_why(why, sizeof why));
  /* attributes in a fixed order: the bytes of the file depend on it */
  const uint32_t span = r->span;
  const double rate = r->rate_hz, speed = r->speed_mps, temp = r->temperature_c;
  sw_status_t st = put_str(c, w, f, g, "format", FORMAT_ID);
  if (!st) st = put_str(c, w, f, g, "bridge", r->bridge);
  if (!st) st = put_attr(c, w, g, "span", H5T_STD_U32LE, H5T_NATIVE_UINT32, f->scalar, &span);
  if (!st) st = put_str(c, w, f, g, "passage", r->passage);
  if (!st) st = put_str(c, w, f, g, "start_utc", r->start_utc);
  if (!st) st = put_attr(c, w, g, "sample_rate_hz", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f->scalar, &rate);
  if (!st) st = put_str(c, w, f, g, "unit", UNIT);
  if (!st && r->train[0]) st = put_str(c, w, f, g, "train", r->train);
  if (!st && !isnan(speed))
    st = put_attr(c, w, g, "speed_mps", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f->scalar, &speed);
  if (!st && !isnan(temp))
    st = put_attr(c, w, g, "temperature_c", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, f->scalar, &temp);
  if (!st) st = write_channels(c, w, f, g, r);
  if (!st) st = write_strain(c, w, f, g, r);
  wclose(&st, c, w, g, SW_EIO);
  return st;
}

/* Everything the reader would refuse is refused here, before a file is made. */
static sw_status_t check_record(sw_ctx_t *c, const sw_record_t *r) {
  sw_status_t st = check_header(c, "", r);
  if (st) return st;
  if (strchr(r->passage, '/') || strcmp(r->passage, ".") == 0)
    return sw_fail(c, SW_EDATA, "passage id '%s' cannot name an HDF5 group, expected no '/' and not '.'",
                   r->passage);
  if ((st = check_sizes(c, "the record", r->n_channels, r->n_samples))) return st;
  if (!r->channel || !r->ue) return sw_fail(c, SW_ESOFTWARE, "record without channel or sample arrays");
  if ((st = check_channels(c, r, false))) return st;
  const size_t nc = r->n_channels;
  for (size_t k = 0; k < r->n_samples; k++)
    for (size_t i = 0; i < nc; i++)
      if (!isfinite(r->ue[k * nc + i]))
        return sw_fail(c, SW_EDATA, "channel %s sample %zu is %s (t = %.6g s), expected finite strain",
                       r->channel[i], k, nonfinite_word(r->ue[k * nc + i]), (double)k / r->rate_hz);
  return SW_OK;
}

typedef struct pid_ref {
  const char *passage;
  size_t index;
} pid_ref_t;

static int cmp_pid_ref(const void *a, const void *b) {
  const pid_ref_t *x = a, *y = b;
  int c = strcmp(x->passage, y->passage);
  if (c) return c;
  return (x->index > y->index) - (x->index < y->index);
}

/* Passage ids name the groups, so two records of one file cannot share one. */
static sw_status_t check_unique_passages(sw_ctx_t *ctx, const sw_record_t *const *records, size_t n,
                                         const char *path) {
  if (n < 2) return SW_OK;
  pid_ref_t *ref = sw_calloc(ctx, n, sizeof *ref);
  if (!ref) return SW_ENOMEM;
  for (size_t i = 0; i < n; i++)
    ref[i] = (pid_ref_t){records[i]->passage, i};
  qsort(ref, n, sizeof *ref, cmp_pid_ref);
  sw_status_t st = SW_OK;
  for (size_t i = 1; i < n && st == SW_OK; i++)
    if (strcmp(ref[i].passage, ref[i - 1].passage) == 0) {
      const sw_record_t *a = records[ref[i - 1].index], *b = records[ref[i].index];
      st = sw_fail(ctx, SW_EDATA,
                   "%s: records[%zu] (span %u) and records[%zu] (span %u) have the same passage id '%s'; the "
                   "groups are named by passage id, so a file holds one record per passage",
                   path, ref[i - 1].index, a->span, ref[i].index, b->span, b->passage);
    }
  free(ref);
  return st;
}

static sw_status_t write_file(sw_ctx_t *ctx, const char *tmp, const char *path,
                              const sw_record_t *const *records, size_t n) {
  char why[512];
  where_t wf;
  snprintf(wf.pre, sizeof wf.pre, "%s", path);
  sw_status_t st = SW_OK;
  wfile_t f = {H5I_INVALID_HID, H5I_INVALID_HID, H5I_INVALID_HID,
               H5I_INVALID_HID, H5I_INVALID_HID, H5I_INVALID_HID};
  hid_t fcpl = H5I_INVALID_HID, file = H5I_INVALID_HID;
  /* no timestamps in object headers (same records, same bytes); the root group takes
   * its creation properties from fcpl. strain_ue is written in full, so no fill values
   * (HDF5 wants them for the variable-length strings of channels). */
  if ((fcpl = H5Pcreate(H5P_FILE_CREATE)) < 0 || H5Pset_obj_track_times(fcpl, 0) < 0 ||
      (f.gcpl = H5Pcreate(H5P_GROUP_CREATE)) < 0 || H5Pset_obj_track_times(f.gcpl, 0) < 0 ||
      (f.dcpl = H5Pcreate(H5P_DATASET_CREATE)) < 0 || H5Pset_obj_track_times(f.dcpl, 0) < 0 ||
      (f.dcpl_strain = H5Pcopy(f.dcpl)) < 0 || H5Pset_fill_time(f.dcpl_strain, H5D_FILL_TIME_NEVER) < 0 ||
      (f.str_t = H5Tcopy(H5T_C_S1)) < 0 || H5Tset_size(f.str_t, H5T_VARIABLE) < 0 ||
      H5Tset_cset(f.str_t, H5T_CSET_UTF8) < 0 || (f.scalar = H5Screate(H5S_SCALAR)) < 0)
    st = wfail(ctx, &wf, SW_ESOFTWARE, "cannot set up HDF5 properties (HDF5: %s)", h5_why(why, sizeof why));
  if (st == SW_OK && (file = H5Fcreate(tmp, H5F_ACC_TRUNC, fcpl, H5P_DEFAULT)) < 0)
    st = sw_fail(ctx, SW_ECANTCREAT, "%s: cannot create %s (HDF5: %s)", path, tmp, h5_why(why, sizeof why));
  if (st == SW_OK && (f.passages = H5Gcreate2(file, PASSAGES, H5P_DEFAULT, f.gcpl, H5P_DEFAULT)) < 0)
    st = wfail(ctx, &wf, SW_EIO, "cannot create group /%s (HDF5: %s)", PASSAGES, h5_why(why, sizeof why));
  for (size_t i = 0; st == SW_OK && i < n; i++) {
    where_t w;
    snprintf(w.pre, sizeof w.pre, "%s: records[%zu] (passage %s)", path, i, records[i]->passage);
    st = write_group(ctx, &w, &f, records[i]);
  }
  wclose(&st, ctx, &wf, f.passages, SW_EIO);
  wclose(&st, ctx, &wf, file, SW_EIO); /* flushes: a full disk shows here */
  wclose(&st, ctx, &wf, f.scalar, SW_EIO);
  wclose(&st, ctx, &wf, f.str_t, SW_EIO);
  wclose(&st, ctx, &wf, f.dcpl_strain, SW_EIO);
  wclose(&st, ctx, &wf, f.dcpl, SW_EIO);
  wclose(&st, ctx, &wf, f.gcpl, SW_EIO);
  wclose(&st, ctx, &wf, fcpl, SW_EIO);
  return st;
}

sw_status_t sw_record_write_hdf5(sw_ctx_t *ctx, const sw_record_t *const *records, size_t n,
                                 const char *path) {
  if (n && !records) return sw_fail(ctx, SW_ESOFTWARE, "%s: no records array", path);
  for (size_t i = 0; i < n; i++) {
    if (!records[i]) return sw_fail(ctx, SW_ESOFTWARE, "%s: records[%zu] is NULL", path, i);
    sw_status_t st = check_record(ctx, records[i]);
    if (st) {
      /* the passage id may itself be the problem: print it bounded */
      if (ctx)
        sw_fail_prefix(ctx, "%s: records[%zu] (passage %.*s)", path, i, (int)sizeof records[i]->passage,
                       records[i]->passage);
      return st;
    }
  }
  sw_status_t st = check_unique_passages(ctx, records, n, path);
  if (st) return st;

  /* the temporary name of sw_file_tmp_open (a dot file in the same folder), created by
   * it, then handed to HDF5, which writes its own file */
  sw_file_tmp_t af;
  if ((st = sw_file_tmp_open(ctx, path, &af))) return st;
  int e = 0;
  if (fclose(af.f) != 0) e = errno;
  af.f = NULL;
  if (e) st = sw_fail(ctx, SW_ECANTCREAT, "%s: cannot create %s: %s", path, af.tmp, strerror(e));
  if (st == SW_OK) st = write_file(ctx, af.tmp, path, records, n);
  if (st == SW_OK) {
    int fd = open(af.tmp, O_RDONLY);
    if (fd < 0 || (fsync(fd) != 0 && errno != EINVAL)) e = errno;
    if (fd >= 0 && close(fd) != 0 && !e) e = errno;
    if (e) st = sw_fail(ctx, SW_EIO, "%s: cannot sync %s: %s", path, af.tmp, strerror(e));
  }
  if (st == SW_OK && rename(af.tmp, path) != 0) {
    e = errno;
    st = sw_fail(ctx, SW_EIO, "%s: cannot rename into place: %s", path, strerror(e));
  }
  if (st == SW_OK) af.tmp[0] = '\0'; /* renamed: nothing left to remove */
  sw_file_tmp_abort(&af);
  return st;
}

/* ---- reader ---- */

/* Opens attribute name of obj with its type, checking it holds one value. With
 * present non-NULL the attribute is optional and *present says whether it is there. */
static sw_status_t attr_open(sw_ctx_t *c, const where_t *w, hid_t obj, const char *name, bool *present,
                             hid_t *aid, hid_t *tid) {
  char why[512];
  *aid = *tid = H5I_INVALID_HID;
  htri_t ex = H5Aexists(obj, name);
  if (ex < 0)
    return wfail(c, w, SW_EDATA, "cannot look up attribute %s (HDF5: %s)", name, h5_why(why, sizeof why));
  if (present) *present = ex > 0;
  if (ex == 0) return present ? SW_OK : wfail(c, w, SW_EDATA, "attribute %s is missing", name);
  hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0)
    return wfail(c, w, SW_EDATA, "cannot open attribute %s (HDF5: %s)", name, h5_why(why, sizeof why));
  sw_status_t st = SW_OK;
  hid_t s = H5Aget_space(a);
  hssize_t np = s < 0 ? -1 : H5Sget_simple_extent_npoints(s);
  if (np < 0)
    st = wfail(c, w, SW_EDATA, "cannot read the shape of attribute %s (HDF5: %s)", name,
               h5_why(why, sizeof why));
  else if (np != 1)
    st = wfail(c, w, SW_EDATA, "attribute %s holds %lld values, expected one", name, (long long)np);
  wclose(&st, c, w, s, SW_EDATA);
  hid_t t = H5I_INVALID_HID;
  if (st == SW_OK && (t = H5Aget_type(a)) < 0)
    st = wfail(c, w, SW_EDATA, "cannot read the type of attribute %s (HDF5: %s)", name,
               h5_why(why, sizeof why));
  if (st != SW_OK) {
    h5_close(t);
    h5_close(a);
    return st;
  }
  *aid = a;
  *tid = t;
  return SW_OK;
}

/* Reads n strings (fixed or variable length, of attribute or dataset obj with file
 * type ftype) into out, string i at out + i * cap. label(i) names the item. */
static sw_status_t read_strings(sw_ctx_t *c, const where_t *w, const char *what, hid_t obj, bool is_attr,
                                hid_t ftype, size_t n, char *out, size_t cap) {
  char why[512];
  sw_status_t st = SW_OK;
  htri_t vlen = H5Tis_variable_str(ftype);
  H5T_cset_t cset = H5Tget_cset(ftype);
  size_t fsize = H5Tget_size(ftype);
  if (vlen < 0 || cset < 0 || fsize == 0)
    return wfail(c, w, SW_EDATA, "cannot read the string type of %s (HDF5: %s)", what,
                 h5_why(why, sizeof why));
  if (!vlen && fsize > FIXED_STRING_MAX)
    return wfail(c, w, SW_EDATA, "%s has fixed-length strings of %zu bytes, expected at most %d", what, fsize,
                 FIXED_STRING_MAX);
  /* memory type: C strings of the file's character set (HDF5 converts no sets) */
  hid_t mt = H5Tcopy(H5T_C_S1);
  if (mt < 0 || H5Tset_size(mt, vlen ? H5T_VARIABLE : fsize + 1) < 0 || H5Tset_cset(mt, cset) < 0 ||
      H5Tset_strpad(mt, H5T_STR_NULLTERM) < 0) {
    st = wfail(c, w, SW_EDATA, "cannot make a string type for %s (HDF5: %s)", what, h5_why(why, sizeof why));
    h5_close(mt);
    return st;
  }
  size_t stride = vlen ? sizeof(char *) : fsize + 1;
  char *buf = sw_calloc(c, n, stride);
  if (!buf) {
    h5_close(mt);
    return SW_ENOMEM;
  }
  herr_t rc = is_attr ? H5Aread(obj, mt, buf) : H5Dread(obj, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
  if (rc < 0) st = wfail(c, w, SW_EDATA, "cannot read %s (HDF5: %s)", what, h5_why(why, sizeof why));
  for (size_t i = 0; i < n; i++) {
    const char *s = vlen ? ((char **)(void *)buf)[i] : buf + i * stride;
    if (!s) s = ""; /* a variable-length string never written */
    size_t len = strlen(s);
    if (st == SW_OK && len >= cap) {
      if (is_attr)
        st = wfail(c, w, SW_EDATA, "%s is %zu bytes long, expected at most %zu", what, len, cap - 1);
      else
        st = wfail(c, w, SW_EDATA, "%s row %zu is %zu bytes long, expected at most %zu", what, i, len,
                   cap - 1);
    }
    if (st == SW_OK) memcpy(out + i * cap, s, len + 1);
  }
  if (vlen) /* the library allocated each string; free them on every path */
    for (size_t i = 0; i < n; i++)
      if (((char **)(void *)buf)[i] && H5free_memory(((char **)(void *)buf)[i]) < 0 && st == SW_OK)
        st = wfail(c, w, SW_EDATA, "cannot free the strings of %s (HDF5: %s)", what, h5_why(why, sizeof why));
  free(buf);
  wclose(&st, c, w, mt, SW_EDATA);
  return st;
}

static sw_status_t attr_string(sw_ctx_t *c, const where_t *w, hid_t obj, const char *name, char *out,
                               size_t cap, bool *present) {
  hid_t a, t;
  sw_status_t st = attr_open(c, w, obj, name, present, &a, &t);
  if (st || (present && !*present)) return st;
  H5T_class_t cls = H5Tget_class(t);
  char what[96];
  snprintf(what, sizeof what, "attribute %s", name);
  if (cls != H5T_STRING)
    st = wfail(c, w, SW_EDATA, "%s has type %s, expected a string", what, class_word(cls));
  else
    st = read_strings(c, w, what, a, true, t, 1, out, cap);
  wclose(&st, c, w, t, SW_EDATA);
  wclose(&st, c, w, a, SW_EDATA);
  return st;
}

static sw_status_t attr_double(sw_ctx_t *c, const where_t *w, hid_t obj, const char *name, double *v,
                               bool *present) {
  char why[512];
  hid_t a, t;
  sw_status_t st = attr_open(c, w, obj, name, present, &a, &t);
  if (st || (present && !*present)) return st;
  H5T_class_t cls = H5Tget_class(t);
  if (cls != H5T_FLOAT)
    st = wfail(c, w, SW_EDATA, "attribute %s has type %s, expected floating point (float64)", name,
               class_word(cls));
  else if (H5Aread(a, H5T_NATIVE_DOUBLE, v) < 0)
    st = wfail(c, w, SW_EDATA, "cannot read attribute %s (HDF5: %s)", name, h5_why(why, sizeof why));
  wclose(&st, c, w, t, SW_EDATA);
  wclose(&st, c, w, a, SW_EDATA);
  return st;
}

/* A span number: any integer type, read without clamping (0 is refused later). */
static sw_status_t attr_span(sw_ctx_t *c, const where_t *w, hid_t obj, const char *name, unsigned *v) {
  char why[512];
  hid_t a, t;
  sw_status_t st = attr_open(c, w, obj, name, NULL, &a, &t);
  if (st) return st;
  H5T_class_t cls = H5Tget_class(t);
  H5T_sign_t sign = cls == H5T_INTEGER ? H5Tget_sign(t) : H5T_SGN_ERROR;
  if (cls != H5T_INTEGER) {
    st = wfail(c, w, SW_EDATA, "attribute %s has type %s, expected an integer", name, class_word(cls));
  } else if (sign == H5T_SGN_ERROR) {
    st = wfail(c, w, SW_EDATA, "cannot read the type of attribute %s (HDF5: %s)", name,
               h5_why(why, sizeof why));
  } else if (sign == H5T_SGN_NONE) { /* read unsigned so no value is clamped on the way */
    unsigned long long u = 0;
    if (H5Aread(a, H5T_NATIVE_ULLONG, &u) < 0)
      st = wfail(c, w, SW_EDATA, "cannot read attribute %s (HDF5: %s)", name, h5_why(why, sizeof why));
    else if (u > UINT_MAX)
      st = wfail(c, w, SW_EDATA, "attribute %s is %llu, expected a span number from 1 to %u", name, u,
                 UINT_MAX);
    else
      *v = (unsigned)u;
  } else {
    long long s = 0;
    if (H5Aread(a, H5T_NATIVE_LLONG, &s) < 0)
      st = wfail(c, w, SW_EDATA, "cannot read attribute %s (HDF5: %s)", name, h5_why(why, sizeof why));
    else if (s < 0 || (unsigned long long)s > UINT_MAX)
      st = wfail(c, w, SW_EDATA, "attribute %s is %lld, expected a span number from 1 to %u", name, s,
                 UINT_MAX);
    else
      *v = (unsigned)s;
  }
  wclose(&st, c, w, t, SW_EDATA);
  wclose(&st, c, w, a, SW_EDATA);
  return st;
}

static const char *link_word(H5L_type_t t) {
  return t == H5L_TYPE_SOFT       ? "a soft link"
         : t == H5L_TYPE_EXTERNAL ? "an external link"
                                  : "a user-defined link";
}

static const char *object_word(H5O_type_t t) {
  return t == H5O_TYPE_GROUP            ? "a group"
         : t == H5O_TYPE_DATASET        ? "a dataset"
         : t == H5O_TYPE_NAMED_DATATYPE ? "a named datatype"
                                        : "an unknown object";
}

/* Opens a member of g that must be a hard link to an object of type want (soft and
 * external links could lead anywhere, even into other files). */
static sw_status_t open_member(sw_ctx_t *c, const where_t *w, hid_t g, const char *name, const char *kind,
                               H5O_type_t want, hid_t *out) {
  char why[512];
  *out = H5I_INVALID_HID;
  htri_t ex = H5Lexists(g, name, H5P_DEFAULT);
  if (ex < 0)
    return wfail(c, w, SW_EDATA, "cannot look up %s %s (HDF5: %s)", kind, name, h5_why(why, sizeof why));
  if (ex == 0) return wfail(c, w, SW_EDATA, "%s %s is missing", kind, name);
  H5L_info_t li;
  if (H5Lget_info(g, name, &li, H5P_DEFAULT) < 0)
    return wfail(c, w, SW_EDATA, "cannot look up %s %s (HDF5: %s)", kind, name, h5_why(why, sizeof why));
  if (li.type != H5L_TYPE_HARD)
    return wfail(c, w, SW_EDATA, "%s %s is %s, expected the %s itself", kind, name, link_word(li.type), kind);
  H5O_info_t oi;
  if (H5Oget_info_by_name2(g, name, &oi, H5O_INFO_BASIC, H5P_DEFAULT) < 0)
    return wfail(c, w, SW_EDATA, "cannot look up %s %s (HDF5: %s)", kind, name, h5_why(why, sizeof why));
  if (oi.type != want)
    return wfail(c, w, SW_EDATA, "%s is %s, expected a %s", name, object_word(oi.type), kind);
  hid_t id = want == H5O_TYPE_GROUP ? H5Gopen2(g, name, H5P_DEFAULT) : H5Dopen2(g, name, H5P_DEFAULT);
  if (id < 0)
    return wfail(c, w, SW_EDATA, "cannot open %s %s (HDF5: %s)", kind, name, h5_why(why, sizeof why));
  *out = id;
  return SW_OK;
}

/* The dimensions of dataset d, which must have the given rank (1 or 2). */
static sw_status_t ds_dims(sw_ctx_t *c, const where_t *w, hid_t d, const char *name, int rank,
                           const char *shape, hsize_t dims[2]) {
  char why[512];
  sw_status_t st = SW_OK;
  hid_t s = H5Dget_space(d);
  int nd = s < 0 ? -1 : H5Sget_simple_extent_ndims(s);
  H5S_class_t cls = s < 0 ? H5S_NO_CLASS : H5Sget_simple_extent_type(s);
  if (nd < 0 || cls == H5S_NO_CLASS)
    st = wfail(c, w, SW_EDATA, "cannot read the shape of dataset %s (HDF5: %s)", name,
               h5_why(why, sizeof why));
  else if (cls == H5S_NULL)
    st = wfail(c, w, SW_EDATA, "dataset %s has no data space, expected %s", name, shape);
  else if (nd != rank)
    st = wfail(c, w, SW_EDATA, "dataset %s is %d-dimensional, expected %d dimension%s (%s)", name, nd, rank,
               rank == 1 ? "" : "s", shape);
  else if (H5Sget_simple_extent_dims(s, dims, NULL) < 0)
    st = wfail(c, w, SW_EDATA, "cannot read the shape of dataset %s (HDF5: %s)", name,
               h5_why(why, sizeof why));
  wclose(&st, c, w, s, SW_EDATA);
  return st;
}

/* Where dataset d keeps its data: in this file (external raw-data files and virtual
 * datasets could point at any file of the machine), in chunks of a sane size (the
 * library allocates a whole chunk to read one). */
static sw_status_t ds_storage(sw_ctx_t *c, const where_t *w, hid_t d, const char *name) {
  char why[512];
  hid_t p = H5Dget_create_plist(d), t = H5Dget_type(d);
  size_t elem = t < 0 ? 0 : H5Tget_size(t);
  H5D_layout_t layout = p < 0 ? H5D_LAYOUT_ERROR : H5Pget_layout(p);
  int n_ext = p < 0 ? -1 : H5Pget_external_count(p);
  sw_status_t st = SW_OK;
  hsize_t chunk[2] = {0, 0};
  if (elem == 0 || layout == H5D_LAYOUT_ERROR || n_ext < 0)
    st = wfail(c, w, SW_EDATA, "cannot read the storage of dataset %s (HDF5: %s)", name,
               h5_why(why, sizeof why));
  else if (layout == H5D_VIRTUAL)
    st = wfail(c, w, SW_EDATA, "dataset %s is a virtual dataset, expected its data in this file", name);
  else if (n_ext > 0)
    st = wfail(c, w, SW_EDATA,
               "dataset %s keeps its data in %d external file(s), expected its data in this file", name,
               n_ext);
  else if (layout == H5D_CHUNKED) {
    int rank = H5Pget_chunk(p, 2, chunk); /* the dataset's rank, at most 2, was checked */
    if (rank < 1 || rank > 2) {
      st = wfail(c, w, SW_EDATA, "cannot read the chunks of dataset %s (HDF5: %s)", name,
                 h5_why(why, sizeof why));
    } else {
      if (elem < sizeof(double)) elem = sizeof(double); /* converted in place */
      unsigned long long bytes = elem;                  /* chunk dims are 32-bit in the file: no overflow */
      for (int i = 0; i < rank; i++)
        bytes *= chunk[i];
      if (bytes > SW_HDF5_MAX_CHUNK_BYTES)
        st = wfail(c, w, SW_EDATA, "dataset %s has chunks of %llu bytes, expected at most %zu", name, bytes,
                   SW_HDF5_MAX_CHUNK_BYTES);
    }
  }
  wclose(&st, c, w, t, SW_EDATA);
  wclose(&st, c, w, p, SW_EDATA);
  return st;
}

static sw_status_t ds_class(sw_ctx_t *c, const where_t *w, hid_t d, const char *name, H5T_class_t want,
                            const char *expected, hid_t *type) {
  char why[512];
  hid_t t = H5Dget_type(d);
  if (t < 0)
    return wfail(c, w, SW_EDATA, "cannot read the type of dataset %s (HDF5: %s)", name,
                 h5_why(why, sizeof why));
  H5T_class_t cls = H5Tget_class(t);
  sw_status_t st = SW_OK;
  if (cls != want)
    st = wfail(c, w, SW_EDATA, "dataset %s has type %s, expected %s", name, class_word(cls), expected);
  if (st == SW_OK && type) {
    *type = t;
    return SW_OK;
  }
  wclose(&st, c, w, t, SW_EDATA);
  return st;
}

/* Reads strain_ue (channels × samples) into r->ue (samples × channels), checking
 * every value is finite. */
static sw_status_t read_strain(sw_ctx_t *c, const where_t *w, hid_t d, sw_record_t *r) {
  char why[512];
  sw_status_t st = SW_OK;
  const size_t nc = r->n_channels, ns = r->n_samples;
  const size_t b = block_rows(nc, ns);
  double *buf = sw_calloc(c, b * ns, sizeof *buf);
  if (!buf) return SW_ENOMEM;
  hid_t fs = H5Dget_space(d), ms = H5I_INVALID_HID;
  if (fs < 0)
    st = wfail(c, w, SW_EDATA, "cannot read dataset %s (HDF5: %s)", DS_STRAIN, h5_why(why, sizeof why));
  size_t ms_rows = 0;
  for (size_t c0 = 0; st == SW_OK && c0 < nc; c0 += b) {
    size_t rows = nc - c0 < b ? nc - c0 : b;
    st = strain_block(c, w, d, fs, &ms, &ms_rows, c0, rows, ns, buf, 0);
    for (size_t i = 0; st == SW_OK && i < rows; i++) {
      const double *row = buf + i * ns;
      for (size_t k = 0; k < ns; k++)
        if (!isfinite(row[k])) {
          st =
              wfail(c, w, SW_EDATA,
                    "dataset %s: channel %s sample %zu is %s (row %zu, t = %.6g s), expected finite strain",
                    DS_STRAIN, r->channel[c0 + i], k, nonfinite_word(row[k]), c0 + i, (double)k / r->rate_hz);
          break;
        }
    }
    if (st == SW_OK)
      for (size_t k = 0; k < ns; k++) {
        double *dst = r->ue + k * nc + c0;
        for (size_t i = 0; i < rows; i++)
          dst[i] = buf[i * ns + k];
      }
  }
  wclose(&st, c, w, ms, SW_EDATA);
  wclose(&st, c, w, fs, SW_EDATA);
  free(buf);
  return st;
}

/* Reads the header attributes of group g into h (no arrays). */
static sw_status_t read_header(sw_ctx_t *c, const where_t *w, hid_t g, sw_record_t *h) {
  char text[SW_ID_MAX];
  sw_status_t st = attr_string(c, w, g, "format", text, sizeof text, NULL);
  if (st) return st;
  if (strcmp(text, FORMAT_ID) != 0)
    return wfail(c, w, SW_EDATA, "attribute format is '%s', expected '%s'", text, FORMAT_ID);
  if ((st = attr_string(c, w, g, "bridge", h->bridge, sizeof h->bridge, NULL))) return st;
  if ((st = attr_span(c, w, g, "span", &h->span))) return st;
  if ((st = attr_string(c, w, g, "passage", h->passage, sizeof h->passage, NULL))) return st;
  if ((st = attr_string(c, w, g, "start_utc", h->start_utc, sizeof h->start_utc, NULL))) return st;
  if ((st = attr_double(c, w, g, "sample_rate_hz", &h->rate_hz, NULL))) return st;
  if ((st = attr_string(c, w, g, "unit", text, sizeof text, NULL))) return st;
  if (strcmp(text, UNIT) != 0)
    return wfail(c, w, SW_EDATA, "attribute unit is '%s', expected '%s'", text, UNIT);
  bool present;
  if ((st = attr_string(c, w, g, "train", h->train, sizeof h->train, &present))) return st;
  if (!present) h->train[0] = '\0';
  if ((st = attr_double(c, w, g, "speed_mps", &h->speed_mps, &present))) return st;
  if (!present)
    h->speed_mps = NAN;
  else if (isnan(h->speed_mps))
    return wfail(c, w, SW_EDATA, "attribute speed_mps is NaN, expected a speed in m/s or no attribute");
  if ((st = attr_double(c, w, g, "temperature_c", &h->temperature_c, &present))) return st;
  if (!present) h->temperature_c = NAN;
  if ((st = check_header(c, "attribute ", h))) return sw_fail_prefix(c, "%s", w->pre);
  return SW_OK;
}

/* Reads group name of /passages into a new record (*out, caller destroys). */
static sw_status_t read_group(sw_ctx_t *c, const where_t *w, hid_t passages, const char *name,
                              sw_record_t **out) {
  *out = NULL;
  hid_t g = H5I_INVALID_HID, dch = H5I_INVALID_HID, dst = H5I_INVALID_HID, tch = H5I_INVALID_HID;
  sw_record_t h;
  memset(&h, 0, sizeof h);
  sw_record_t *r = NULL;
  hsize_t dc[2] = {0, 0}, ds[2] = {0, 0};
  sw_status_t st = open_member(c, w, passages, name, "group", H5O_TYPE_GROUP, &g);
  if (!st) st = read_header(c, w, g, &h);
  if (!st) st = open_member(c, w, g, DS_CHANNELS, "dataset", H5O_TYPE_DATASET, &dch);
  if (!st) st = ds_dims(c, w, dch, DS_CHANNELS, 1, "one sensor id per row of strain_ue", dc);
  if (!st && dc[0] == 0)
    st = wfail(c, w, SW_EDATA, "dataset %s is empty, expected at least one sensor id", DS_CHANNELS);
  if (!st && dc[0] > SW_HDF5_MAX_CHANNELS)
    st = wfail(c, w, SW_EDATA, "dataset %s has %llu rows, expected at most %u channels", DS_CHANNELS,
               (unsigned long long)dc[0], SW_HDF5_MAX_CHANNELS);
  if (!st) st = ds_storage(c, w, dch, DS_CHANNELS);
  if (!st) st = ds_class(c, w, dch, DS_CHANNELS, H5T_STRING, "strings (sensor ids)", &tch);
  if (!st) st = open_member(c, w, g, DS_STRAIN, "dataset", H5O_TYPE_DATASET, &dst);
  if (!st) st = ds_dims(c, w, dst, DS_STRAIN, 2, "channels x samples", ds);
  if (!st && ds[0] != dc[0])
    st = wfail(c, w, SW_EDATA, "dataset %s has %llu rows, expected %llu (one per row of dataset %s)",
               DS_STRAIN, (unsigned long long)ds[0], (unsigned long long)dc[0], DS_CHANNELS);
  if (!st && check_sizes(c, "dataset " DS_STRAIN, ds[0], ds[1])) st = sw_fail_prefix(c, "%s", w->pre);
  if (!st) st = ds_class(c, w, dst, DS_STRAIN, H5T_FLOAT, "floating point (float64)", NULL);
  if (!st) st = ds_storage(c, w, dst, DS_STRAIN);
  /* sizes are within the limits: now allocate */
  if (!st) st = sw_record_create(c, (size_t)dc[0], (size_t)ds[1], &r);
  if (!st) {
    memcpy(r->bridge, h.bridge, sizeof r->bridge);
    r->span = h.span;
    memcpy(r->passage, h.passage, sizeof r->passage);
    memcpy(r->start_utc, h.start_utc, sizeof r->start_utc);
    r->rate_hz = h.rate_hz;
    memcpy(r->train, h.train, sizeof r->train);
    r->speed_mps = h.speed_mps;
    r->temperature_c = h.temperature_c;
    st = read_strings(c, w, "dataset " DS_CHANNELS, dch, false, tch, r->n_channels, (char *)r->channel,
                      sizeof r->channel[0]);
  }
  if (!st && check_channels(c, r, true)) st = sw_fail_prefix(c, "%s", w->pre);
  if (!st) st = read_strain(c, w, dst, r);
  wclose(&st, c, w, tch, SW_EDATA);
  wclose(&st, c, w, dst, SW_EDATA);
  wclose(&st, c, w, dch, SW_EDATA);
  wclose(&st, c, w, g, SW_EDATA);
  if (st) {
    sw_record_destroy(r);
    return st;
  }
  *out = r;
  return SW_OK;
}

/* Names of the links below /passages, collected first so that the caller's sink runs
 * outside H5Literate (which holds the library's lock in the thread-safe build). */
typedef struct name_list {
  char **name;
  size_t n, cap;
  sw_ctx_t *ctx;
  bool nomem;
} name_list_t;

static herr_t collect_cb(hid_t g, const char *name, const H5L_info_t *info, void *data) {
  (void)g;
  (void)info;
  name_list_t *l = data;
  if (l->n == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 64;
    char **p = sw_realloc(l->ctx, l->name, cap, sizeof *p);
    if (!p) {
      l->nomem = true;
      return -1;
    }
    l->name = p;
    l->cap = cap;
  }
  if (!(l->name[l->n] = sw_strdup(l->ctx, name))) {
    l->nomem = true;
    return -1;
  }
  l->n++;
  return 0;
}

static void name_list_free(name_list_t *l) {
  for (size_t i = 0; i < l->n; i++)
    free(l->name[i]);
  free(l->name);
  l->name = NULL;
  l->n = l->cap = 0;
}

sw_status_t sw_record_read_hdf5(sw_ctx_t *ctx, const char *path, sw_record_sink_t fn, void *user) {
  char why[512];
  if (!fn) return sw_fail(ctx, SW_ESOFTWARE, "%s: no sink to read records into", path);
  struct stat sb;
  if (stat(path, &sb) != 0) {
    int e = errno;
    return sw_fail(ctx, SW_ENOINPUT, "%s: cannot open: %s", path, strerror(e));
  }
  if (!S_ISREG(sb.st_mode)) return sw_fail(ctx, SW_ENOINPUT, "%s: not a regular file", path);
  FILE *probe = fopen(path, "rb");
  if (!probe) {
    int e = errno;
    return sw_fail(ctx, SW_ENOINPUT, "%s: cannot open: %s", path, strerror(e));
  }
  fclose(probe);
  if (!sw_is_hdf5_file(path))
    return sw_fail(ctx, SW_EDATA,
                   "%s: not an HDF5 file (no HDF5 signature), expected a strainwatch-record HDF5 file", path);
  where_t wf;
  snprintf(wf.pre, sizeof wf.pre, "%s", path);
  hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0)
    return sw_fail(ctx, SW_EDATA, "%s: damaged HDF5 file, cannot open it (HDF5: %s)", path,
                   h5_why(why, sizeof why));
  hid_t pg = H5I_INVALID_HID;
  name_list_t names = {NULL, 0, 0, ctx, false};
  sw_status_t st = SW_OK;
  htri_t ex = H5Lexists(file, PASSAGES, H5P_DEFAULT);
  if (ex < 0)
    st = wfail(ctx, &wf, SW_EDATA, "cannot look up group /%s (HDF5: %s)", PASSAGES, h5_why(why, sizeof why));
  else if (ex == 0)
    st = wfail(ctx, &wf, SW_EDATA, "no group /%s, expected the strainwatch-record HDF5 layout", PASSAGES);
  else
    st = open_member(ctx, &wf, file, PASSAGES, "group", H5O_TYPE_GROUP, &pg);
  if (st == SW_OK && H5Literate(pg, H5_INDEX_NAME, H5_ITER_INC, NULL, collect_cb, &names) < 0) {
    if (names.nomem) {
      st = SW_ENOMEM;
      if (ctx) sw_fail_prefix(ctx, "%s", path);
    } else {
      st = wfail(ctx, &wf, SW_EDATA, "cannot list group /%s (HDF5: %s)", PASSAGES, h5_why(why, sizeof why));
    }
  }
  for (size_t i = 0; st == SW_OK && i < names.n; i++) {
    const char *name = names.name[i];
    where_t w;
    snprintf(w.pre, sizeof w.pre, "%s: group /%s/%.256s", path, PASSAGES, name);
    sw_ctx_t gc; /* this group's message, handed to the sink */
    sw_ctx_init(&gc);
    gc.log = NULL;
    sw_record_t *r = NULL;
    sw_status_t gst = read_group(&gc, &w, pg, name, &r);
    if (gst == SW_ENOMEM) { /* not the group's fault: stop */
      st = sw_fail(ctx, SW_ENOMEM, "%s: %s", w.pre, gc.msg);
      break;
    }
    sw_status_t sst = fn(user, path, name, gst == SW_OK ? r : NULL, gst, gst == SW_OK ? "" : gc.msg);
    sw_record_destroy(r);
    if (sst != SW_OK)
      st = sw_fail(ctx, sst, "%s: reading stopped by the caller at group /%s/%.256s (%s)", path, PASSAGES,
                   name, sw_status_text(sst));
  }
  name_list_free(&names);
  wclose(&st, ctx, &wf, pg, SW_EDATA);
  wclose(&st, ctx, &wf, file, SW_EDATA);
  return st;
}

bool sw_is_hdf5_file(const char *path) {
  static const unsigned char sig[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  /* a regular file only, opened without blocking: a FIFO with no writer would
   * otherwise hold the caller forever */
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat sb;
  FILE *f = fstat(fd, &sb) == 0 && S_ISREG(sb.st_mode) ? fdopen(fd, "rb") : NULL;
  if (!f) {
    close(fd);
    return false;
  }
  bool found = false;
  /* HDF5 looks at 0 and then at 512, 1024, 2048, ... (after a user block) */
  for (long off = 0; !found && off >= 0 && off < (1L << 40); off = off ? 2 * off : 512) {
    unsigned char b[sizeof sig];
    if (fseek(f, off, SEEK_SET) != 0 || fread(b, 1, sizeof b, f) != sizeof b) break;
    found = memcmp(b, sig, sizeof sig) == 0;
  }
  fclose(f);
  return found;
}
