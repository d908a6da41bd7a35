/* MATLAB passage records (sw_io.h, "MATLAB records"), read with libmatio: MAT v5,
 * compressed or not, and v7.3 (HDF5).
 *
 * Bounding what a file makes us read. libmatio reads a variable's description
 * (Mat_VarReadInfo: class, dimensions, a struct's fields, a cell's elements) without
 * its data, and then reads a whole top-level variable (Mat_VarRead): with a struct,
 * all of its fields. Reading the data of one field alone (Mat_VarReadData on a field
 * of the description) is not documented for struct fields, nor for both file
 * versions, so the reader does not rely on it; it checks the description first:
 * every field and cell of each top-level variable it will read, recursively and at
 * most MAT_NEST_MAX deep, must be of a class libmatio reads plainly (no sparse
 * matrices, objects, function handles), and what they hold together must fit in
 * MAT_READ_MAX_BYTES; the variables the layout names must have the classes and the
 * sizes a record needs (SW_RECORD_MAX_*), all before any data is read. A small
 * compressed file whose other field inflates to gigabytes (a zlib bomb) is refused
 * from its description. (Reading the description of a compressed v5 struct inflates
 * the stream to find the fields, through a fixed buffer: time, not memory -- test_mat's
 * 656 MiB of compressed zeros are refused at 22 MB resident.) Damage libmatio meets
 * inside Mat_VarReadInfo, before any check of ours can run, is libmatio's to survive
 * (tests/fuzz/libmatio-faults: allocations of what a damaged header claims, and
 * libhdf5's faults on v7.3 files); sw_hdf5_reader_read_mat contains them. After
 * reading, each variable is checked again against its description, as a damaged file
 * may describe one thing and hold another.
 *
 * libmatio's messages. libmatio prints its warnings and errors to stderr unless given
 * a log function (Mat_LogInitFunc), and that setting is library-wide. The reader
 * installs a function that drops them, once per process (pthread_once), before its
 * first call into libmatio: nothing else in strainwatch uses libmatio, so no other
 * user's messages are lost, and every failure is turned into a status with a message
 * of ours. (v7.3 files are read by libhdf5, whose error printing is the CLI's, as for
 * the HDF5 reader.) */

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <matio.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io-private.h"
#include "sw_io.h"

/* What all the variables read whole may hold together: the samples at their limit
 * (SW_RECORD_MAX_VALUES doubles, 512 MiB) and 128 MiB of the rest. */
#define MAT_READ_MAX_BYTES (((size_t)640) << 20)
/* Nesting of structs and cells in a variable read whole. */
#define MAT_NEST_MAX 8
/* The variables of a layout: labels, data, rate, time, start. */
#define MAT_ROLES 5
/* MATLAB datenum of 1970-01-01T00:00:00Z. */
#define DATENUM_EPOCH 719529.0
/* A start time up to 9999-12-31T23:59:59Z. */
#define START_MAX_S 253402300799LL

/* ---- libmatio's logging ---- */

static void drop_log(int level, char *message) {
  (void)level;
  (void)message;
}

static pthread_once_t log_once = PTHREAD_ONCE_INIT;

static void quiet_matio(void) { Mat_LogInitFunc("strainwatch", drop_log); }

/* ---- the reading of one file ---- */

/* A top-level variable: its description and, once read, the variable. */
typedef struct topvar {
  char name[SW_ID_MAX];
  matvar_t *info, *var;
} topvar_t;

typedef struct mread {
  sw_ctx_t *ctx;
  const char *path;
  mat_t *mat;
  topvar_t top[MAT_ROLES];
  size_t n_top;
} mread_t;

static sw_status_t vfail(const mread_t *m, const char *var, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* "FILE: variable NAME: ..." */
static sw_status_t vfail(const mread_t *m, const char *var, const char *fmt, ...) {
  char t[SW_MSG_MAX];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(t, sizeof t, sw_msg(fmt), ap);
  va_end(ap);
  return sw_fail(m->ctx, SW_EDATA, "%s: variable %s: %s", m->path, var, t);
}

static bool is_numeric_class(enum matio_classes c) { return c >= MAT_C_DOUBLE && c <= MAT_C_UINT64; }

static const char *class_word(enum matio_classes c) {
  switch (c) {
  case MAT_C_EMPTY: return "an empty array";
  case MAT_C_CELL: return "a cell array";
  case MAT_C_STRUCT: return "a struct";
  case MAT_C_OBJECT: return "an object";
  case MAT_C_CHAR: return "a char array";
  case MAT_C_SPARSE: return "a sparse matrix";
  case MAT_C_DOUBLE: return "a double array";
  case MAT_C_SINGLE: return "a single array";
  case MAT_C_INT8: return "an int8 array";
  case MAT_C_UINT8: return "a uint8 array";
  case MAT_C_INT16: return "an int16 array";
  case MAT_C_UINT16: return "a uint16 array";
  case MAT_C_INT32: return "an int32 array";
  case MAT_C_UINT32: return "a uint32 array";
  case MAT_C_INT64: return "an int64 array";
  case MAT_C_UINT64: return "a uint64 array";
  case MAT_C_FUNCTION: return "a function handle";
  case MAT_C_OPAQUE: return "an opaque object";
  default: return "of an unknown class";
  }
}

/* What a variable is, for messages: "a cell array", "a complex double array",
 * "a logical array", "a 3-dimensional double array". */
static const char *what_is(const matvar_t *v, char *buf, size_t n) {
  const char *cw = class_word(v->class_type);
  if (v->isLogical) return "a logical array";
  if (v->isComplex && is_numeric_class(v->class_type)) {
    snprintf(buf, n, "a complex %s", cw + (cw[1] == 'n' ? 3 : 2));
    return buf;
  }
  if (v->rank > 2) {
    snprintf(buf, n, "a %d-dimensional %s", v->rank, cw + (cw[1] == 'n' ? 3 : 2));
    return buf;
  }
  return cw;
}

/* Elements of v (product of its dimensions); false if it overflows. */
static bool elements(const matvar_t *v, size_t *n) {
  *n = 1;
  if (v->rank < 0 || (v->rank > 0 && !v->dims)) return false;
  for (int i = 0; i < v->rank; i++) {
    if (v->dims[i] && *n > SIZE_MAX / v->dims[i]) return false;
    *n *= v->dims[i];
  }
  return true;
}

/* A matrix's rows and columns (rank 2); false otherwise. */
static bool matrix_dims(const matvar_t *v, size_t *rows, size_t *cols) {
  if (v->rank != 2 || !v->dims) return false;
  *rows = v->dims[0], *cols = v->dims[1];
  return true;
}

/* ---- the bound of a variable read whole ---- */

static sw_status_t add_bytes(const mread_t *m, const char *var, size_t *total, size_t n, size_t size) {
  if (size && n > (MAT_READ_MAX_BYTES - *total) / size)
    return vfail(m, var,
                 "holds more than %zu MiB (counting every field and cell, before reading any), expected a "
                 "record's variables",
                 MAT_READ_MAX_BYTES >> 20);
  *total += n * size;
  return SW_OK;
}

/* What Mat_VarRead would allocate for the variable described by v, added to *total
 * (bounded by MAT_READ_MAX_BYTES); var names the top-level variable. */
static sw_status_t bound_read(const mread_t *m, const char *var, const matvar_t *v, int depth,
                              size_t *total) {
  char w[96];
  size_t n;
  if (depth > MAT_NEST_MAX)
    return vfail(m, var, "nests structs and cells more than %d deep, expected at most %d", depth - 1,
                 MAT_NEST_MAX);
  if (!elements(v, &n)) return vfail(m, var, "has dimensions whose product overflows");
  sw_status_t st = add_bytes(m, var, total, n, sizeof(matvar_t) + sizeof(void *));
  if (st) return st;
  switch (v->class_type) {
  case MAT_C_EMPTY: return SW_OK;
  case MAT_C_CHAR: return add_bytes(m, var, total, n, 4); /* at most 4 bytes a character */
  case MAT_C_CELL:
  case MAT_C_STRUCT: {
    size_t nf = v->class_type == MAT_C_STRUCT ? Mat_VarGetNumberOfFields((matvar_t *)v) : 1;
    if (nf && n > SIZE_MAX / nf) return vfail(m, var, "has too many struct fields or cells");
    if ((st = add_bytes(m, var, total, n * nf, sizeof(matvar_t) + sizeof(void *)))) return st;
    if (n * nf != 0 && !v->data)
      return vfail(m, var, "is %s without its elements", class_word(v->class_type));
    matvar_t *const *e = v->data;
    /* an element libmatio could not describe is one it would parse anew, unbounded,
     * when reading (fuzz_mat found a cell read as 1.2 GB): refused */
    for (size_t i = 0; i < n * nf; i++)
      if (!e[i])
        return vfail(m, var, "has a %s whose description cannot be read (the file is damaged)",
                     v->class_type == MAT_C_STRUCT ? sw_msg("field") : sw_msg("cell"));
      else if ((st = bound_read(m, var, e[i], depth + 1, total)))
        return st;
    return SW_OK;
  }
  default:
    if (!is_numeric_class(v->class_type))
      return vfail(m, var,
                   "holds %s, which the reader does not read, expected numbers, text, structs and cells",
                   what_is(v, w, sizeof w));
    return add_bytes(m, var, total, n, Mat_SizeOfClass((int)v->class_type) * (v->isComplex ? 2 : 1));
  }
}

/* ---- finding a variable ---- */

/* The top-level variable name's entry (its description read, not its data). */
static sw_status_t top_info(mread_t *m, const char *name, const char *full, topvar_t **out) {
  for (size_t i = 0; i < m->n_top; i++)
    if (strcmp(m->top[i].name, name) == 0) {
      *out = &m->top[i];
      return SW_OK;
    }
  topvar_t *t = &m->top[m->n_top];
  snprintf(t->name, sizeof t->name, "%s", name);
  t->info = Mat_VarReadInfo(m->mat, name);
  if (!t->info)
    return vfail(m, full, "not in the file (or its description cannot be read: damaged?), expected %s",
                 strcmp(name, full) ? sw_msg("a struct holding it") : sw_msg("a variable of that name"));
  t->var = NULL;
  m->n_top++;
  *out = t;
  return SW_OK;
}

/* The field path[1..n) of the struct v (a description or a variable). */
static sw_status_t walk(const mread_t *m, const char *full, matvar_t *v, char parts[][SW_ID_MAX], size_t n,
                        matvar_t **out) {
  char w[96];
  for (size_t i = 1; i < n; i++) {
    size_t ne;
    if (v->class_type != MAT_C_STRUCT || !elements(v, &ne) || ne != 1)
      return vfail(m, full, "%s is %s, expected a 1x1 struct with a field %s", parts[i - 1],
                   v->class_type == MAT_C_STRUCT ? sw_msg("a struct array") : what_is(v, w, sizeof w),
                   parts[i]);
    /* libmatio's lookup reads the field table unchecked: a damaged struct may lack it */
    if (Mat_VarGetNumberOfFields(v) == 0 || !v->data || !Mat_VarGetStructFieldnames(v))
      return vfail(m, full, "struct %s has no fields (damaged?), expected a field %s", parts[i - 1],
                   parts[i]);
    matvar_t *f = Mat_VarGetStructFieldByName(v, parts[i], 0);
    if (!f) return vfail(m, full, "struct %s has no field %s", parts[i - 1], parts[i]);
    v = f;
  }
  *out = v;
  return SW_OK;
}

/* Splits a layout's name "rec.data" into at most SW_MAT_MAX_DEPTH parts. */
static sw_status_t split_name(sw_ctx_t *ctx, const char *role, const char *name, char parts[][SW_ID_MAX],
                              size_t *n) {
  *n = 0;
  const char *p = name;
  for (;;) {
    const char *dot = strchr(p, '.');
    size_t len = dot ? (size_t)(dot - p) : strlen(p);
    if (len == 0)
      return sw_fail(ctx, SW_EUSAGE,
                     "MAT layout: %s '%s' has an empty name part, expected NAME or NAME.FIELD", role, name);
    if (*n == SW_MAT_MAX_DEPTH)
      return sw_fail(ctx, SW_EUSAGE, "MAT layout: %s '%s' has more than %d name parts", role, name,
                     SW_MAT_MAX_DEPTH);
    memcpy(parts[*n], p, len);
    parts[(*n)++][len] = '\0';
    if (!dot) return SW_OK;
    p = dot + 1;
  }
}

/* One variable the layout names: its parts, its top-level variable, its description
 * and (after reading) the variable. */
typedef struct role {
  const char *name; /* "" when the layout names none */
  char parts[SW_MAT_MAX_DEPTH][SW_ID_MAX];
  size_t n_parts;
  topvar_t *top;
  matvar_t *info, *var;
} role_t;

static sw_status_t role_info(mread_t *m, const char *what, const char *name, role_t *r) {
  r->name = name;
  r->top = NULL;
  r->info = r->var = NULL;
  if (!name[0]) return SW_OK;
  sw_status_t st = split_name(m->ctx, what, name, r->parts, &r->n_parts);
  if (st) return st;
  if ((st = top_info(m, r->parts[0], name, &r->top))) return st;
  return walk(m, name, r->top->info, r->parts, r->n_parts, &r->info);
}

/* The variable after reading, checked against its description. */
static sw_status_t role_read(mread_t *m, role_t *r) {
  if (!r->name[0]) return SW_OK;
  topvar_t *t = r->top;
  if (!t->var) {
    t->var = Mat_VarRead(m->mat, t->name);
    if (!t->var) return vfail(m, r->name, "cannot be read (the file is damaged or truncated)");
  }
  sw_status_t st = walk(m, r->name, t->var, r->parts, r->n_parts, &r->var);
  if (st) return st;
  const matvar_t *a = r->info, *b = r->var;
  bool same = a->class_type == b->class_type && a->isComplex == b->isComplex &&
              a->isLogical == b->isLogical && a->rank == b->rank && b->dims;
  for (int i = 0; same && i < a->rank; i++)
    same = a->dims[i] == b->dims[i];
  if (!same) return vfail(m, r->name, "holds other data than its description says (the file is damaged)");
  return SW_OK;
}

/* ---- text ---- */

/* Appends code point c as UTF-8 to s (of cap bytes, *len used); false if it does not
 * fit or is not printable text. */
static bool put_utf8(char *s, size_t cap, size_t *len, uint32_t c) {
  char b[4];
  size_t n;
  if (c < 0x20 || c == 0x7f || c > 0x10ffff || (c >= 0xd800 && c <= 0xdfff)) return false;
  if (c < 0x80)
    b[0] = (char)c, n = 1;
  else if (c < 0x800)
    b[0] = (char)(0xc0 | c >> 6), b[1] = (char)(0x80 | (c & 0x3f)), n = 2;
  else if (c < 0x10000)
    b[0] = (char)(0xe0 | c >> 12), b[1] = (char)(0x80 | ((c >> 6) & 0x3f)), b[2] = (char)(0x80 | (c & 0x3f)),
    n = 3;
  else
    b[0] = (char)(0xf0 | c >> 18), b[1] = (char)(0x80 | ((c >> 12) & 0x3f)),
    b[2] = (char)(0x80 | ((c >> 6) & 0x3f)), b[3] = (char)(0x80 | (c & 0x3f)), n = 4;
  if (*len + n >= cap) return false;
  memcpy(s + *len, b, n);
  *len += n;
  return true;
}

/* Character k of the char variable v (its code unit). */
static uint32_t char_at(const matvar_t *v, size_t k) {
  switch (v->data_size) {
  case 2: return ((const uint16_t *)v->data)[k];
  case 4: return ((const uint32_t *)v->data)[k];
  default: return ((const uint8_t *)v->data)[k];
  }
}

/* The characters first, first + stride, ... (n of them) of char variable v as UTF-8
 * text in s (cap bytes), trailing blanks trimmed. 1-byte data is taken as UTF-8 bytes
 * as stored; 2- and 4-byte data as code points. */
static sw_status_t get_text(const mread_t *m, const char *var, const char *which, const matvar_t *v,
                            size_t first, size_t stride, size_t n, char *s, size_t cap) {
  size_t len = 0;
  size_t ne;
  if (!(v->data_size == 1 || v->data_size == 2 || v->data_size == 4))
    return vfail(m, var, "%shas characters of %d bytes, expected text", which, v->data_size);
  if (n && (!v->data || !elements(v, &ne) || first + (n - 1) * stride >= ne ||
            v->nbytes / (size_t)v->data_size < ne))
    return vfail(m, var, "%sholds fewer characters than its dimensions say (the file is damaged)", which);
  for (size_t i = 0; i < n; i++) {
    uint32_t c = char_at(v, first + i * stride);
    bool ok = v->data_size == 1 ? (c >= 0x20 && c != 0x7f && len + 1 < cap) : put_utf8(s, cap, &len, c);
    if (ok && v->data_size == 1) s[len++] = (char)c;
    if (!ok)
      return vfail(m, var, "%s%s, expected printable text of at most %zu bytes", which,
                   len + 4 >= cap ? sw_msg("is too long") : sw_msg("has a control character"), cap - 1);
  }
  while (len && s[len - 1] == ' ')
    len--;
  s[len] = '\0';
  return SW_OK;
}

/* ---- the layout's variables, from their descriptions ---- */

/* The number of labels: a cell vector of strings, or a char matrix of one a row. */
static sw_status_t labels_count(const mread_t *m, const role_t *r, size_t *n) {
  char w[96];
  const matvar_t *v = r->info;
  size_t rows, cols, ne;
  if (!matrix_dims(v, &rows, &cols) || !elements(v, &ne) ||
      (v->class_type != MAT_C_CELL && v->class_type != MAT_C_CHAR) || v->isComplex)
    return vfail(m, r->name,
                 "is %s, expected a cell array of char strings or a char matrix (one label a row)",
                 what_is(v, w, sizeof w));
  if (v->class_type == MAT_C_CHAR) {
    *n = rows;
    if (cols >= SW_ID_MAX)
      return vfail(m, r->name, "is a %zux%zu char matrix, expected labels of less than %d characters", rows,
                   cols, SW_ID_MAX);
  } else {
    if (rows != 1 && cols != 1)
      return vfail(m, r->name, "is a %zux%zu cell array, expected a cell vector (one label a cell)", rows,
                   cols);
    *n = ne;
  }
  if (*n == 0) return vfail(m, r->name, "has no labels, expected one a channel");
  if (*n > SW_RECORD_MAX_CHANNELS)
    return vfail(m, r->name, "has %zu labels, expected at most %d channels", *n, SW_RECORD_MAX_CHANNELS);
  return SW_OK;
}

/* Data: a real numeric matrix whose columns (or else rows) match the labels. */
static sw_status_t data_shape(const mread_t *m, const role_t *r, size_t n_labels, size_t *ns,
                              bool *transposed) {
  char w[96];
  const matvar_t *v = r->info;
  size_t rows, cols;
  if (!is_numeric_class(v->class_type) || v->isComplex || v->isLogical || !matrix_dims(v, &rows, &cols))
    return vfail(m, r->name, "is %s, expected a real numeric matrix (samples x channels)",
                 what_is(v, w, sizeof w));
  if (cols == n_labels)
    *ns = rows, *transposed = false;
  else if (rows == n_labels)
    *ns = cols, *transposed = true;
  else
    return vfail(m, r->name,
                 "is %zux%zu, expected samples x channels (or channels x samples) with %zu channels, one a "
                 "label",
                 rows, cols, n_labels);
  if (*ns == 0) return vfail(m, r->name, "has no samples, expected at least one");
  if (*ns > SW_RECORD_MAX_SAMPLES)
    return vfail(m, r->name, "has %zu samples, expected at most %d", *ns, SW_RECORD_MAX_SAMPLES);
  if (*ns * n_labels > SW_RECORD_MAX_VALUES) /* both bounded: no overflow */
    return vfail(m, r->name, "has %zu x %zu = %zu values, expected at most %zu", *ns, n_labels,
                 *ns * n_labels, SW_RECORD_MAX_VALUES);
  return SW_OK;
}

/* A real numeric array of n elements (0: any), a vector. */
static sw_status_t numeric_shape(const mread_t *m, const role_t *r, const char *expected, size_t want,
                                 bool vector) {
  char w[96];
  const matvar_t *v = r->info;
  size_t rows, cols, ne;
  if (!is_numeric_class(v->class_type) || v->isComplex || v->isLogical || !matrix_dims(v, &rows, &cols))
    return vfail(m, r->name, "is %s, expected %s", what_is(v, w, sizeof w), expected);
  if ((vector && rows != 1 && cols != 1) || !elements(v, &ne) || ne != want)
    return vfail(m, r->name, "is %zux%zu, expected %s", rows, cols, expected);
  return SW_OK;
}

/* Start: a char row vector or a numeric scalar. */
static sw_status_t start_shape(const mread_t *m, const role_t *r) {
  char w[96];
  const matvar_t *v = r->info;
  size_t rows, cols;
  const char *expected = "an ISO 8601 char string or a numeric MATLAB datenum (days)";
  if (v->class_type == MAT_C_CHAR && matrix_dims(v, &rows, &cols) && rows <= 1 && cols < 64) return SW_OK;
  if (v->class_type == MAT_C_CHAR)
    return vfail(m, r->name, "is a char array but not a short string, expected %s", expected);
  if (!is_numeric_class(v->class_type) || v->isComplex || v->isLogical)
    return vfail(m, r->name, "is %s, expected %s", what_is(v, w, sizeof w), expected);
  return numeric_shape(m, r, "a numeric MATLAB datenum scalar (days)", 1, false);
}

/* ---- the values ---- */

/* Element k of a real numeric variable, as double. */
static double num_at(const matvar_t *v, size_t k) {
  switch (v->class_type) {
  case MAT_C_DOUBLE: return ((const double *)v->data)[k];
  case MAT_C_SINGLE: return ((const float *)v->data)[k];
  case MAT_C_INT8: return ((const int8_t *)v->data)[k];
  case MAT_C_UINT8: return ((const uint8_t *)v->data)[k];
  case MAT_C_INT16: return ((const int16_t *)v->data)[k];
  case MAT_C_UINT16: return ((const uint16_t *)v->data)[k];
  case MAT_C_INT32: return ((const int32_t *)v->data)[k];
  case MAT_C_UINT32: return ((const uint32_t *)v->data)[k];
  case MAT_C_INT64: return (double)((const int64_t *)v->data)[k];
  case MAT_C_UINT64: return (double)((const uint64_t *)v->data)[k];
  default: return NAN;
  }
}

/* The read variable holds its n elements of its class. */
static sw_status_t numeric_data(const mread_t *m, const role_t *r, size_t n) {
  const matvar_t *v = r->var;
  size_t es = Mat_SizeOfClass((int)v->class_type);
  if (n && (!v->data || (size_t)v->data_size != es || v->nbytes / es < n))
    return vfail(m, r->name, "holds fewer values than its dimensions say (the file is damaged)");
  return SW_OK;
}

static sw_status_t read_labels(const mread_t *m, const role_t *r, sw_record_t *rec) {
  const matvar_t *v = r->var;
  char which[64];
  sw_status_t st = SW_OK;
  for (size_t i = 0; st == SW_OK && i < rec->n_channels; i++) {
    if (v->class_type == MAT_C_CHAR) {
      size_t cols = v->dims[1];
      snprintf(which, sizeof which, "row %zu ", i + 1);
      st = get_text(m, r->name, which, v, i, v->dims[0], cols, rec->channel[i], SW_ID_MAX);
    } else {
      snprintf(which, sizeof which, "cell {%zu} ", i + 1);
      matvar_t *c = v->data ? Mat_VarGetCell((matvar_t *)v, (int)i) : NULL; /* unchecked in libmatio */
      size_t rows, cols, ne;
      if (!c || c->class_type != MAT_C_CHAR || !matrix_dims(c, &rows, &cols) || rows > 1 ||
          !elements(c, &ne)) {
        char w[96];
        return vfail(m, r->name, "%sis %s, expected a char string (a label)", which,
                     c ? what_is(c, w, sizeof w) : sw_msg("missing"));
      }
      if (ne >= SW_ID_MAX)
        return vfail(m, r->name, "%shas %zu characters, expected at most %d", which, ne, SW_ID_MAX - 1);
      st = get_text(m, r->name, which, c, 0, 1, ne, rec->channel[i], SW_ID_MAX);
    }
    if (st == SW_OK && !rec->channel[i][0]) return vfail(m, r->name, "%sis empty, expected a label", which);
    for (size_t j = 0; st == SW_OK && j < i; j++) /* at most SW_RECORD_MAX_CHANNELS */
      if (strcmp(rec->channel[i], rec->channel[j]) == 0)
        return vfail(m, r->name, "label '%s' is both %zu and %zu, expected unique labels", rec->channel[i],
                     j + 1, i + 1);
  }
  return st;
}

static sw_status_t read_data(const mread_t *m, const role_t *r, bool transposed, sw_record_t *rec) {
  const matvar_t *v = r->var;
  size_t nc = rec->n_channels, ns = rec->n_samples;
  sw_status_t st = numeric_data(m, r, nc * ns);
  if (st) return st;
  for (size_t s = 0; s < ns; s++)
    for (size_t c = 0; c < nc; c++) {
      /* column-major: (s, c) of samples x channels, (c, s) of channels x samples */
      double x = num_at(v, transposed ? c + s * nc : s + c * ns);
      if (!isfinite(x))
        return vfail(m, r->name, "(%zu,%zu) (channel '%s') is %s, expected finite samples",
                     transposed ? c + 1 : s + 1, transposed ? s + 1 : c + 1, rec->channel[c],
                     isnan(x) ? "NaN"
                     : x > 0  ? "+Inf"
                              : "-Inf");
      rec->ue[s * nc + c] = x;
    }
  return SW_OK;
}

static sw_status_t check_rate(const mread_t *m, const char *var, double hz, const char *from) {
  if (!(hz >= SW_HDF5_RATE_MIN_HZ && hz <= SW_HDF5_RATE_MAX_HZ))
    return vfail(m, var, "%s %g Hz, expected a sample rate of %g to %g Hz", from, hz, SW_HDF5_RATE_MIN_HZ,
                 SW_HDF5_RATE_MAX_HZ);
  return SW_OK;
}

/* The rate from the sample times: their mean step, every step within 10 % of it. */
static sw_status_t rate_from_time(const mread_t *m, const role_t *r, size_t ns, double *hz) {
  const matvar_t *v = r->var;
  sw_status_t st = numeric_data(m, r, ns);
  if (st) return st;
  if (ns < 2) return vfail(m, r->name, "has one sample time, expected two or more to give the rate");
  for (size_t i = 0; i < ns; i++)
    if (!isfinite(num_at(v, i))) return vfail(m, r->name, "(%zu) is not finite, expected times in s", i + 1);
  double step = (num_at(v, ns - 1) - num_at(v, 0)) / (double)(ns - 1);
  for (size_t i = 1; i < ns; i++) {
    double d = num_at(v, i) - num_at(v, i - 1);
    if (!(step > 0) || !(fabs(d - step) <= 0.1 * step))
      return vfail(m, r->name,
                   "(%zu) is %.9g s, %.9g s after the sample before, expected increasing times %.9g s apart "
                   "(the mean step, within 10 %%)",
                   i + 1, num_at(v, i), d, step);
  }
  *hz = 1.0 / step;
  return check_rate(m, r->name, *hz, "gives");
}

static sw_status_t read_start(const mread_t *m, const role_t *r, char *out, size_t n) {
  const matvar_t *v = r->var;
  long long t;
  if (v->class_type == MAT_C_CHAR) {
    char s[64];
    size_t ne;
    if (!elements(v, &ne)) ne = 0;
    sw_status_t st = get_text(m, r->name, "", v, 0, 1, ne, s, sizeof s);
    if (st) return st;
    io__stamp_t stamp;
    size_t bad;
    char want[IO__WANT_MAX];
    if (io__stamp_parse(s, s + strlen(s), "", '.', 0, &stamp, &bad, want) != 0)
      return vfail(m, r->name, "is '%s', at character %zu expected %s (ISO 8601, UTC unless a zone is given)",
                   s, bad + 1, want);
    t = stamp.s;
  } else {
    sw_status_t st = numeric_data(m, r, 1);
    if (st) return st;
    double d = num_at(v, 0);
    double s = (d - DATENUM_EPOCH) * 86400.0;
    if (!(s >= 0 && s <= (double)START_MAX_S))
      return vfail(m, r->name, "is the datenum %.17g, expected days from 719529 (1970-01-01) to 9999-12-31",
                   d);
    t = llround(s); /* a datenum holds the second to within 10 us: round, not truncate */
  }
  if (t < 0 || t > START_MAX_S)
    return vfail(m, r->name, "is before 1970 or after 9999, expected a start time");
  sw_time_format_utc(t, out, n);
  return SW_OK;
}

/* ---- the file ---- */

/* The layout's names, checked. */
static sw_status_t check_layout(sw_ctx_t *ctx, const sw_mat_layout_t *l) {
  const char *f[] = {l->labels, l->data, l->rate, l->time, l->start};
  for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
    if (!memchr(f[i], '\0', SW_ID_MAX))
      return sw_fail(ctx, SW_EUSAGE, "MAT layout: a variable name is not terminated within %d bytes",
                     SW_ID_MAX);
  if (!l->labels[0] || !l->data[0])
    return sw_fail(ctx, SW_EUSAGE, "MAT layout: names no %s variable, expected one",
                   l->labels[0] ? "data" : "labels");
  if (l->rate[0] && l->time[0])
    return sw_fail(ctx, SW_EUSAGE,
                   "MAT layout: names both a rate (%s) and a time (%s) variable, expected one", l->rate,
                   l->time);
  if (!l->rate[0] && !l->time[0] && !(l->rate_hz >= SW_HDF5_RATE_MIN_HZ && l->rate_hz <= SW_HDF5_RATE_MAX_HZ))
    return sw_fail(
        ctx, SW_EUSAGE,
        "MAT layout: names neither a rate nor a time variable and declares the rate %g Hz, expected "
        "%g to %g Hz",
        l->rate_hz, SW_HDF5_RATE_MIN_HZ, SW_HDF5_RATE_MAX_HZ);
  return SW_OK;
}

/* The file at path for reading if it is a regular file (NULL otherwise, *irregular
 * set for something else than a file: a folder, a FIFO, a device), opened without
 * blocking: a FIFO with no writer in an inbox would otherwise hold ingest forever. */
static FILE *open_regular(const char *path, bool *irregular) {
  *irregular = false;
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return NULL;
  struct stat sb;
  if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
    *irregular = true;
    close(fd);
    return NULL;
  }
  FILE *f = fdopen(fd, "rb");
  if (!f) close(fd);
  return f;
}

/* A v5 file cut short (an incomplete copy, the commonest damage): its top-level data
 * elements walked by their 8-byte tags (type, byte count; miMATRIX padded to 8 bytes,
 * miCOMPRESSED not), SW_EDATA if one runs past the end. Only the tags are read: what
 * the elements hold is libmatio's to read. A v7.3 file is HDF5's to check. */
static sw_status_t v5_cut_short(const mread_t *m) {
  bool irregular;
  FILE *f = open_regular(m->path, &irregular);
  if (!f) return SW_OK; /* open_mat reports it */
  unsigned char h[128];
  bool v5 = fread(h, 1, sizeof h, f) == sizeof h && memcmp(h, "MATLAB 5.0 MAT-file", 19) == 0;
  bool little = h[126] == 'I'; /* "MI" as a 16-bit number, read back in the file's order */
  struct stat sb;
  sw_status_t st = SW_OK;
  if (!v5 || fstat(fileno(f), &sb) != 0) {
    fclose(f);
    return SW_OK;
  }
  unsigned long long size = (unsigned long long)sb.st_size, off = 128;
  for (size_t k = 1; st == SW_OK && off < size; k++) {
    unsigned char t[8];
    if (size - off < 8 || fseek(f, (long)off, SEEK_SET) != 0 || fread(t, 1, 8, f) != 8) {
      st = sw_fail(m->ctx, SW_EDATA,
                   "%s: truncated: %llu bytes where the tag of element %zu begins, expected 8 (the file ends "
                   "at byte %llu: an incomplete copy?)",
                   m->path, size - off, k, size);
      break;
    }
    uint32_t type = little
                        ? (uint32_t)t[0] | (uint32_t)t[1] << 8 | (uint32_t)t[2] << 16 | (uint32_t)t[3] << 24
                        : (uint32_t)t[3] | (uint32_t)t[2] << 8 | (uint32_t)t[1] << 16 | (uint32_t)t[0] << 24;
    uint32_t nb = little ? (uint32_t)t[4] | (uint32_t)t[5] << 8 | (uint32_t)t[6] << 16 | (uint32_t)t[7] << 24
                         : (uint32_t)t[7] | (uint32_t)t[6] << 8 | (uint32_t)t[5] << 16 | (uint32_t)t[4] << 24;
    if (type >> 16) break; /* a small data element at the top: not what MATLAB writes; libmatio's to judge */
    unsigned long long end = off + 8 + nb;
    if (type == 14) end = (end + 7) / 8 * 8; /* miMATRIX */
    if (off + 8 + nb > size)
      st = sw_fail(
          m->ctx, SW_EDATA,
          "%s: truncated: element %zu at byte %llu holds %u bytes, but the file ends at byte %llu (an "
          "incomplete copy?)",
          m->path, k, off, (unsigned)nb, size);
    off = end;
  }
  fclose(f);
  return st;
}

/* Opens the file: SW_ENOINPUT if it cannot be read, SW_EDATA if it is no MAT v5 or
 * v7.3 file, or a v5 file cut short. */
static sw_status_t open_mat(mread_t *m) {
  bool irregular;
  FILE *f = open_regular(m->path, &irregular);
  if (!f && irregular) return sw_fail(m->ctx, SW_ENOINPUT, "%s: cannot open: not a regular file", m->path);
  if (!f) return sw_fail(m->ctx, SW_ENOINPUT, "%s: cannot open: %s", m->path, strerror(errno));
  fclose(f);
  if (!sw_is_mat_file(m->path))
    return sw_fail(
        m->ctx, SW_EDATA,
        "%s: not a MAT file, expected the header 'MATLAB 5.0 MAT-file' (v5) or 'MATLAB 7.3 MAT-file' (v7.3)",
        m->path);
  sw_status_t st = v5_cut_short(m);
  if (st) return st;
  pthread_once(&log_once, quiet_matio);
  m->mat = Mat_Open(m->path, MAT_ACC_RDONLY);
  if (!m->mat)
    return sw_fail(m->ctx, SW_EDATA, "%s: libmatio cannot open it as a MAT file (damaged or truncated)",
                   m->path);
  enum mat_ft ver = Mat_GetVersion(m->mat);
  if (ver != MAT_FT_MAT5 && ver != MAT_FT_MAT73)
    return sw_fail(m->ctx, SW_EDATA, "%s: is a MAT file of version 0x%04x, expected v5 or v7.3", m->path,
                   (unsigned)ver);
  return SW_OK;
}

/* The descriptions of the layout's variables, checked, and the bound of the
 * top-level variables that will be read whole. */
static sw_status_t describe(mread_t *m, const sw_mat_layout_t *l, role_t *ro, size_t *nc, size_t *ns,
                            bool *transposed) {
  const char *what[MAT_ROLES] = {"labels", "data", "rate", "time", "start"};
  const char *name[MAT_ROLES] = {l->labels, l->data, l->rate, l->time, l->start};
  sw_status_t st = SW_OK;
  for (size_t i = 0; st == SW_OK && i < MAT_ROLES; i++)
    st = role_info(m, what[i], name[i], &ro[i]);
  if (st || (st = labels_count(m, &ro[0], nc)) || (st = data_shape(m, &ro[1], *nc, ns, transposed)))
    return st;
  if (ro[2].name[0] &&
      (st = numeric_shape(m, &ro[2], "a real numeric scalar (the sample rate in Hz)", 1, false)))
    return st;
  if (ro[3].name[0] &&
      (st = numeric_shape(m, &ro[3], "a real numeric vector of the sample times in s, one a sample", *ns,
                          true)))
    return st;
  if (ro[4].name[0] && (st = start_shape(m, &ro[4]))) return st;
  size_t total = 0;
  for (size_t i = 0; st == SW_OK && i < m->n_top; i++)
    st = bound_read(m, m->top[i].name, m->top[i].info, 0, &total);
  return st;
}

/* Reads the variables and fills the record. */
static sw_status_t fill(mread_t *m, const sw_mat_layout_t *l, role_t *ro, bool transposed, sw_record_t *rec) {
  sw_status_t st = SW_OK;
  for (size_t i = 0; st == SW_OK && i < MAT_ROLES; i++)
    st = role_read(m, &ro[i]);
  if (st || (st = read_labels(m, &ro[0], rec)) || (st = read_data(m, &ro[1], transposed, rec))) return st;
  if (ro[2].name[0]) {
    if ((st = numeric_data(m, &ro[2], 1))) return st;
    rec->rate_hz = num_at(ro[2].var, 0);
    if ((st = check_rate(m, ro[2].name, rec->rate_hz, "is"))) return st;
  } else if (ro[3].name[0]) {
    if ((st = rate_from_time(m, &ro[3], rec->n_samples, &rec->rate_hz))) return st;
  } else {
    rec->rate_hz = l->rate_hz;
  }
  if (ro[4].name[0]) return read_start(m, &ro[4], rec->start_utc, sizeof rec->start_utc);
  rec->start_utc[0] = '\0';
  return SW_OK;
}

bool sw_is_mat_file(const char *path) {
  bool irregular;
  FILE *f = open_regular(path, &irregular);
  if (!f) return false;
  char h[128];
  size_t n = fread(h, 1, sizeof h, f);
  fclose(f);
  /* the text, then (bytes 126, 127) the byte-order mark "IM" or "MI" */
  return n == sizeof h &&
         (memcmp(h, "MATLAB 5.0 MAT-file", 19) == 0 || memcmp(h, "MATLAB 7.3 MAT-file", 19) == 0) &&
         ((h[126] == 'I' && h[127] == 'M') || (h[126] == 'M' && h[127] == 'I'));
}

sw_status_t sw_record_read_mat(sw_ctx_t *ctx, const char *path, const sw_mat_layout_t *layout,
                               sw_record_t **out) {
  *out = NULL;
  sw_status_t st = check_layout(ctx, layout);
  if (st) return st;
  mread_t m;
  memset(&m, 0, sizeof m);
  m.ctx = ctx, m.path = path;
  role_t ro[MAT_ROLES];
  size_t nc = 0, ns = 0;
  bool transposed = false;
  sw_record_t *rec = NULL;
  if ((st = open_mat(&m)) == SW_OK && (st = describe(&m, layout, ro, &nc, &ns, &transposed)) == SW_OK &&
      (st = sw_record_create(ctx, nc, ns, &rec)) == SW_OK)
    st = fill(&m, layout, ro, transposed, rec);
  for (size_t i = 0; i < m.n_top; i++) {
    Mat_VarFree(m.top[i].var);
    Mat_VarFree(m.top[i].info);
  }
  if (m.mat) Mat_Close(m.mat);
  if (st) {
    sw_record_destroy(rec);
    return st;
  }
  *out = rec;
  return SW_OK;
}
