/* Reading CSV passage records: the "strainwatch-record 1" dialect and the dialects
 * of loggers described in the configuration. One pass over the bytes; every
 * problem is reported with file, line and column. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sw_io.h"

void sw_dialect_default(sw_dialect_t *d) {
  memset(d, 0, sizeof *d);
  snprintf(d->name, sizeof d->name, "strainwatch-record 1");
  d->delimiter = ',';
  d->decimal = '.';
  snprintf(d->comment_prefix, sizeof d->comment_prefix, "#");
  d->unit = SW_UNIT_MICROSTRAIN;
  snprintf(d->time_column, sizeof d->time_column, "time_s");
  snprintf(d->key_start, sizeof d->key_start, "start_utc");
  snprintf(d->key_train, sizeof d->key_train, "train");
  snprintf(d->key_speed, sizeof d->key_speed, "speed_mps");
  snprintf(d->key_passage, sizeof d->key_passage, "passage");
  snprintf(d->key_span, sizeof d->key_span, "span");
  snprintf(d->key_rate, sizeof d->key_rate, "sample_rate_hz");
  snprintf(d->key_bridge, sizeof d->key_bridge, "bridge");
}

sw_status_t sw_file_read_all(sw_ctx_t *ctx, const char *path, size_t max, char **data, size_t *len) {
  *data = NULL;
  *len = 0;
  /* O_NONBLOCK: opening a FIFO with no writer would otherwise wait for one forever */
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return sw_fail(ctx, SW_ENOINPUT, "%s: cannot open: %s", path, strerror(errno));
  struct stat sb;
  if (fstat(fd, &sb) != 0) {
    int e = errno;
    close(fd);
    return sw_fail(ctx, SW_ENOINPUT, "%s: cannot read: %s", path, strerror(e));
  }
  if (!S_ISREG(sb.st_mode)) {
    close(fd);
    return sw_fail(ctx, SW_ENOINPUT, "%s: not a regular file (%s), expected a record file", path,
                   S_ISDIR(sb.st_mode) ? "a folder" : S_ISFIFO(sb.st_mode) ? "a FIFO" : "a device or socket");
  }
  FILE *f = fdopen(fd, "rb");
  if (!f) {
    close(fd);
    return sw_fail(ctx, SW_ENOMEM, "%s: cannot open: %s", path, strerror(errno));
  }
  if ((unsigned long long)sb.st_size > max) {
    fclose(f);
    return sw_fail(ctx, SW_EDATA, "%s: %lld bytes, more than the %zu bytes (%.0f MiB) a file of this kind may have",
                   path, (long long)sb.st_size, max, (double)max / 1048576.0);
  }
  size_t n = (size_t)sb.st_size;
  char *buf = sw_calloc(ctx, n + 1, 1);
  if (!buf) {
    fclose(f);
    return SW_ENOMEM;
  }
  size_t got = fread(buf, 1, n, f);
  int err = ferror(f);
  fclose(f);
  if (err || got != n) {
    free(buf);
    return sw_fail(ctx, SW_EIO, "%s: read error", path);
  }
  buf[n] = '\0';
  *data = buf;
  *len = n;
  return SW_OK;
}

/* ---- header key-value pairs ---- */

#define MAX_KEYS 128

typedef struct kv {
  char key[SW_ID_MAX];
  char value[256];
  size_t line;
} kv_t;

typedef struct kvs {
  kv_t kv[MAX_KEYS];
  size_t n;
} kvs_t;

static void trim(const char **b, const char **e) {
  while (*b < *e && (**b == ' ' || **b == '\t')) (*b)++;
  while (*e > *b && ((*e)[-1] == ' ' || (*e)[-1] == '\t' || (*e)[-1] == '\r')) (*e)--;
}

/* "key: value" or "key=value"; other lines are ignored (free-text comments). */
static void kv_parse_line(kvs_t *k, const char *b, const char *e, size_t line) {
  const char *sep = NULL;
  for (const char *p = b; p < e; p++)
    if (*p == ':' || *p == '=') {
      sep = p;
      break;
    }
  if (!sep || k->n == MAX_KEYS) return;
  const char *kb = b, *ke = sep, *vb = sep + 1, *ve = e;
  trim(&kb, &ke);
  trim(&vb, &ve);
  /* a trailing "(optional)"-style remark is not part of the value */
  if (ke == kb || (size_t)(ke - kb) >= SW_ID_MAX || (size_t)(ve - vb) >= 256) return;
  kv_t *o = &k->kv[k->n++];
  memcpy(o->key, kb, (size_t)(ke - kb));
  o->key[ke - kb] = '\0';
  memcpy(o->value, vb, (size_t)(ve - vb));
  o->value[ve - vb] = '\0';
  o->line = line;
}

static const kv_t *kv_find(const kvs_t *k, const char *key) {
  if (!key[0]) return NULL;
  for (size_t i = 0; i < k->n; i++)
    if (strcmp(k->kv[i].key, key) == 0) return &k->kv[i];
  return NULL;
}

/* ---- numbers ---- */

static const double pow10_tab[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                     1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

typedef enum num_kind { NUM_OK, NUM_BAD, NUM_NAN, NUM_INF } num_kind_t;

/* Parses [b, e) as a decimal number with the given decimal separator. Fast path
 * (Clinger 1990): up to 15 significant digits and a power of ten up to 22 are exact
 * doubles, so one multiplication or division rounds correctly; anything longer goes
 * to strtod. */
static num_kind_t parse_number(const char *b, const char *e, char dec, double *out) {
  if (b < e && (*b == ' ' || *b == '\t')) trim(&b, &e);
  else if (e > b && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r')) trim(&b, &e);
  if (b == e) return NUM_BAD;
  /* fast path: [-+]digits[.digits] with at most 15 digits in all */
  const char *p = b;
  int neg = *p == '-';
  if (*p == '-' || *p == '+') p++;
  unsigned long long mant = 0;
  int nd = 0, frac = 0;
  while (p < e && (unsigned)(*p - '0') < 10) {
    mant = mant * 10 + (unsigned)(*p++ - '0');
    nd++;
  }
  if (p < e && *p == dec) {
    p++;
    while (p < e && (unsigned)(*p - '0') < 10) {
      mant = mant * 10 + (unsigned)(*p++ - '0');
      nd++;
      frac++;
    }
  }
  if (p == e && nd > 0 && nd <= 15 && frac <= 22) {
    double v = frac ? (double)mant / pow10_tab[frac] : (double)mant;
    *out = neg ? -v : v;
    return NUM_OK;
  }
  /* everything else (exponents, long mantissas, words): strtod, after naming NaN
   * and infinities */
  char w[8];
  size_t n = (size_t)(e - b) < sizeof w - 1 ? (size_t)(e - b) : sizeof w - 1;
  for (size_t i = 0; i < n; i++) w[i] = (char)(b[i] >= 'A' && b[i] <= 'Z' ? b[i] + 32 : b[i]);
  w[n] = '\0';
  const char *sw = w[0] == '-' || w[0] == '+' ? w + 1 : w;
  if (strcmp(sw, "nan") == 0) return NUM_NAN;
  if (strcmp(sw, "inf") == 0 || strncmp(sw, "infini", 6) == 0) return NUM_INF;
  char buf[128];
  n = (size_t)(e - b);
  if (n >= sizeof buf) return NUM_BAD;
  memcpy(buf, b, n);
  buf[n] = '\0';
  /* only digits, one sign, one separator and an exponent may stand in a number */
  for (size_t i = 0; i < n; i++) {
    char ch = buf[i];
    if (ch == dec) buf[i] = '.';
    else if (!((unsigned)(ch - '0') < 10 || ch == '-' || ch == '+' || ch == 'e' || ch == 'E')) return NUM_BAD;
  }
  char *end;
  errno = 0;
  double v = strtod(buf, &end);
  if (end != buf + n || end == buf) return NUM_BAD;
  if (!isfinite(v)) return NUM_INF;
  *out = v;
  return NUM_OK;
}

/* ---- the parser ---- */

/* Highest sample rate a record may have, declared or from its time column. */
#define RATE_MAX_HZ 1e6

static double unit_factor(sw_unit_t u) {
  switch (u) {
  case SW_UNIT_STRAIN: return 1e6;
  case SW_UNIT_NANOSTRAIN: return 1e-3;
  default: return 1.0;
  }
}

static int unit_parse(const char *s, sw_unit_t *u) {
  static const struct {
    const char *name;
    sw_unit_t u;
  } t[] = {{"microstrain", SW_UNIT_MICROSTRAIN}, {"ue", SW_UNIT_MICROSTRAIN}, {"µε", SW_UNIT_MICROSTRAIN},
           {"με", SW_UNIT_MICROSTRAIN},          {"um/m", SW_UNIT_MICROSTRAIN}, {"µm/m", SW_UNIT_MICROSTRAIN},
           {"strain", SW_UNIT_STRAIN},           {"m/m", SW_UNIT_STRAIN},     {"nanostrain", SW_UNIT_NANOSTRAIN},
           {"ne", SW_UNIT_NANOSTRAIN},           {"nε", SW_UNIT_NANOSTRAIN},  {"nm/m", SW_UNIT_NANOSTRAIN}};
  for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
    if (strcmp(s, t[i].name) == 0) {
      *u = t[i].u;
      return 0;
    }
  return -1;
}

/* Splits one line [b, e) at the delimiter into at most cap fields. */
static size_t split(const char *b, const char *e, char delim, const char **fb, const char **fe, size_t cap) {
  size_t n = 0;
  const char *p = b;
  for (;;) {
    const char *q = p;
    while (q < e && *q != delim) q++;
    if (n < cap) {
      fb[n] = p;
      fe[n] = q;
    }
    n++;
    if (q >= e) break;
    p = q + 1;
  }
  return n;
}

typedef struct parser {
  sw_ctx_t *ctx;
  const char *label;
  const sw_dialect_t *d;
} parser_t;

/* Replaces control characters and bytes that are not UTF-8 with '?', in place: a
 * message quotes what the file holds, and it goes to a terminal, the archive and
 * the reports (whose text layout needs valid UTF-8). */
static void printable_utf8(char *s) {
  unsigned char *p = (unsigned char *)s;
  while (*p) {
    size_t n = *p < 0x80 ? 1 : (*p & 0xE0) == 0xC0 && *p >= 0xC2 ? 2 : (*p & 0xF0) == 0xE0 ? 3
                              : (*p & 0xF8) == 0xF0 && *p <= 0xF4                  ? 4
                                                                                    : 0;
    size_t k = 1;
    while (k < n && (p[k] & 0xC0) == 0x80) k++;
    if (n == 0 || k < n) {
      *p++ = '?'; /* a stray or cut-short sequence: one '?' a byte */
      continue;
    }
    if (n == 1 && (*p < 0x20 || *p == 0x7f)) *p = '?';
    p += n;
  }
}

static sw_status_t perr(const parser_t *ps, size_t line, size_t col, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static sw_status_t perr(const parser_t *ps, size_t line, size_t col, const char *fmt, ...) {
  char what[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(what, sizeof what, fmt, ap);
  va_end(ap);
  printable_utf8(what);
  if (line && col) return sw_fail(ps->ctx, SW_EDATA, "%s:%zu:%zu: %s", ps->label, line, col, what);
  if (line) return sw_fail(ps->ctx, SW_EDATA, "%s:%zu: %s", ps->label, line, what);
  return sw_fail(ps->ctx, SW_EDATA, "%s: %s", ps->label, what);
}

/* Copies a header value into an id field, refusing one that does not fit, holds a
 * control character (ids are printed in logs and reports) or, when the id names
 * something (bridge, passage), is empty. */
static sw_status_t copy_id(const parser_t *ps, const kv_t *k, char *dst, size_t n, bool required) {
  size_t len = strlen(k->value);
  if (required && len == 0) return perr(ps, k->line, 0, "%s: empty, expected a name", k->key);
  if (len >= n) return perr(ps, k->line, 0, "%s: value of %zu characters, expected at most %zu", k->key, len, n - 1);
  for (size_t i = 0; i < len; i++) {
    unsigned char c = (unsigned char)k->value[i];
    if (c < 0x20 || c == 0x7f)
      return perr(ps, k->line, 0, "%s: control character 0x%02x at character %zu, expected printable text", k->key, c,
                  i + 1);
  }
  memcpy(dst, k->value, len + 1);
  return SW_OK;
}

static void copy_field(char *dst, size_t n, const char *b, const char *e) {
  trim(&b, &e);
  size_t k = (size_t)(e - b) < n - 1 ? (size_t)(e - b) : n - 1;
  memcpy(dst, b, k);
  dst[k] = '\0';
}

/* Next line [*b, *e) from *p; returns 0 at the end. CR before LF is dropped. */
static int next_line(const char **p, const char *end, const char **b, const char **e, int *had_newline) {
  if (*p >= end) return 0;
  const char *q = memchr(*p, '\n', (size_t)(end - *p));
  *b = *p;
  if (q) {
    *e = q;
    *p = q + 1;
    *had_newline = 1;
  } else {
    *e = end;
    *p = end;
    *had_newline = 0;
  }
  if (*e > *b && (*e)[-1] == '\r') (*e)--;
  return 1;
}

sw_status_t sw_record_parse_csv(sw_ctx_t *ctx, const char *data, size_t len, const char *label,
                                const sw_dialect_t *d, const char *sidecar, size_t sidecar_len,
                                sw_record_t **out) {
  *out = NULL;
  parser_t ps = {ctx, label, d};
  if (len == 0) return perr(&ps, 0, 0, "empty file, expected a strain record");
  if (memchr(data, '\0', len)) {
    const char *z = memchr(data, '\0', len);
    size_t line = 1;
    for (const char *p = data; p < z; p++) line += *p == '\n';
    return perr(&ps, line, 0, "NUL byte: binary data, expected a text CSV record");
  }
  const char *p = data, *end = data + len;
  if (len >= 3 && (unsigned char)p[0] == 0xEF && (unsigned char)p[1] == 0xBB && (unsigned char)p[2] == 0xBF) p += 3;

  kvs_t *kv = sw_calloc(ctx, 1, sizeof *kv);
  if (!kv) return SW_ENOMEM;
  size_t line = 0, pre = strlen(d->comment_prefix);
  const char *b, *e;
  int nl = 1;
  unsigned plain_headers = 0;
  sw_status_t st = SW_OK;
  /* header lines, then the column line */
  const char *col_b = NULL, *col_e = NULL;
  size_t col_line = 0;
  while (next_line(&p, end, &b, &e, &nl)) {
    line++;
    /* the column line's length is checked after its columns are counted, which
     * gives the clearer message */
    bool header_line = (pre && (size_t)(e - b) >= pre && memcmp(b, d->comment_prefix, pre) == 0) ||
                       plain_headers < d->header_lines;
    if (header_line && (size_t)(e - b) > SW_RECORD_MAX_LINE_BYTES) {
      free(kv);
      return perr(&ps, line, 0, "header line of %zu bytes%s, expected lines of at most %zu bytes", (size_t)(e - b),
                  nl ? "" : " and no line end", SW_RECORD_MAX_LINE_BYTES);
    }
    if (pre && (size_t)(e - b) >= pre && memcmp(b, d->comment_prefix, pre) == 0) {
      kv_parse_line(kv, b + pre, e, line);
      continue;
    }
    if (plain_headers < d->header_lines) {
      plain_headers++;
      kv_parse_line(kv, b, e, line);
      continue;
    }
    if (b == e) continue; /* blank line before the columns */
    col_b = b;
    col_e = e;
    col_line = line;
    break;
  }
  if (sidecar) {
    const char *sp = sidecar, *se = sidecar + sidecar_len, *sb, *sen;
    int snl;
    size_t sl = 0;
    while (next_line(&sp, se, &sb, &sen, &snl)) {
      sl++;
      const char *x = sb;
      if (pre && (size_t)(sen - sb) >= pre && memcmp(sb, d->comment_prefix, pre) == 0) x += pre;
      kv_parse_line(kv, x, sen, sl);
    }
  }
  if (!col_b) {
    free(kv);
    return perr(&ps, line, 0, "no column line: the file ends after %zu header lines, expected \"%s,SENSOR,...\" and "
                              "data",
                line, d->time_column[0] ? d->time_column : "SENSOR");
  }

  /* columns */
  size_t ncol = split(col_b, col_e, d->delimiter, NULL, NULL, 0);
  if (ncol > SW_RECORD_MAX_CHANNELS + 1) {
    free(kv);
    return perr(&ps, col_line, 0, "%zu columns, expected at most %d", ncol, SW_RECORD_MAX_CHANNELS + 1);
  }
  if ((size_t)(col_e - col_b) > SW_RECORD_MAX_LINE_BYTES) {
    free(kv);
    return perr(&ps, col_line, 0, "column line of %zu bytes%s, expected lines of at most %zu bytes",
                (size_t)(col_e - col_b), nl ? "" : " and no line end", SW_RECORD_MAX_LINE_BYTES);
  }
  const char **fb = sw_calloc(ctx, ncol + 1, sizeof *fb), **fe = sw_calloc(ctx, ncol + 1, sizeof *fe);
  int *role = sw_calloc(ctx, ncol + 1, sizeof *role); /* -1 time, else channel index */
  double *scale = sw_calloc(ctx, ncol + 1, sizeof *scale);
  char (*ids)[SW_ID_MAX] = sw_calloc(ctx, ncol, SW_ID_MAX);
  sw_record_t *r = NULL;
  double *tcol = NULL;
  size_t nch = 0, time_idx = (size_t)-1;
  if (!fb || !fe || !role || !scale || !ids) {
    st = SW_ENOMEM;
    goto fail;
  }
  split(col_b, col_e, d->delimiter, fb, fe, ncol);
  for (size_t c = 0; c < ncol; c++) {
    char name[256], unit[64] = "";
    copy_field(name, sizeof name, fb[c], fe[c]);
    if (d->unit_in_names) {
      char *lb = strrchr(name, '[');
      char *rb = lb ? strchr(lb, ']') : NULL;
      if (lb && rb && rb[1] == '\0') {
        *rb = '\0';
        snprintf(unit, sizeof unit, "%s", lb + 1);
        *lb = '\0';
        const char *nb = name, *ne = name + strlen(name);
        trim(&nb, &ne);
        memmove(name, nb, (size_t)(ne - nb));
        name[ne - nb] = '\0';
      }
    }
    size_t colpos = (size_t)(fb[c] - col_b) + 1;
    if (!name[0]) {
      st = perr(&ps, col_line, colpos, "column %zu has no name, expected a sensor id", c + 1);
      goto fail;
    }
    if (d->time_column[0] && strcmp(name, d->time_column) == 0) {
      if (time_idx != (size_t)-1) {
        st = perr(&ps, col_line, colpos, "time column '%s' appears twice", name);
        goto fail;
      }
      time_idx = c;
      role[c] = -1;
      continue;
    }
    const char *sensor = name;
    if (d->columns) {
      sensor = NULL;
      for (size_t k = 0; k < d->n_columns; k++)
        if (strcmp(d->columns[k].column, name) == 0) sensor = d->columns[k].sensor;
      if (!sensor) {
        st = perr(&ps, col_line, colpos, "unknown column '%s': not in dialect %s's column map", name, d->name);
        goto fail;
      }
    }
    if (strlen(sensor) >= SW_ID_MAX) {
      st = perr(&ps, col_line, colpos, "column name '%.32s...' too long for a sensor id", sensor);
      goto fail;
    }
    for (size_t k = 0; k < nch; k++)
      if (strcmp(ids[k], sensor) == 0) {
        st = perr(&ps, col_line, colpos, "sensor '%s' appears twice in the columns", sensor);
        goto fail;
      }
    sw_unit_t u = d->unit;
    if (unit[0] && unit_parse(unit, &u) != 0) {
      st = perr(&ps, col_line, colpos, "column '%s': unknown unit [%s], expected microstrain/ue, strain or nanostrain",
                name, unit);
      goto fail;
    }
    scale[c] = unit_factor(u);
    memcpy(ids[nch], sensor, strlen(sensor) + 1); /* length checked above */
    role[c] = (int)nch++;
  }
  if (nch == 0) {
    st = perr(&ps, col_line, 0, "no strain columns, expected at least one sensor column");
    goto fail;
  }

  /* header fields */
  const kv_t *k_unit = kv_find(kv, "unit");
  sw_unit_t file_unit = d->unit;
  if (k_unit && !d->unit_in_names) {
    if (unit_parse(k_unit->value, &file_unit) != 0) {
      st = perr(&ps, k_unit->line, 0, "unit: '%s', expected microstrain, strain or nanostrain", k_unit->value);
      goto fail;
    }
    for (size_t c = 0; c < ncol; c++)
      if (role[c] >= 0) scale[c] = unit_factor(file_unit);
  }
  if (strcmp(d->name, "strainwatch-record 1") == 0) {
    const kv_t *fmt = kv_find(kv, "strainwatch-record");
    if (!fmt) {
      st = perr(&ps, 1, 0, "missing header field 'strainwatch-record', expected \"# strainwatch-record: 1\" first");
      goto fail;
    }
    if (strcmp(fmt->value, "1") != 0) {
      st = perr(&ps, fmt->line, 0, "strainwatch-record: '%s', this program reads version 1", fmt->value);
      goto fail;
    }
  }

  /* data: count lines to size the record */
  size_t n_lines = 0;
  for (const char *q = p; q < end; q++) n_lines += *q == '\n';
  size_t max_rows = n_lines + 1;
  if (max_rows > SW_RECORD_MAX_SAMPLES) max_rows = SW_RECORD_MAX_SAMPLES + 1;
  if (max_rows > SW_RECORD_MAX_VALUES / nch) {
    /* refused before the values are allocated */
    st = perr(&ps, col_line, 0, "%zu lines after the column line, %zu strain columns: more than the %zu values a record "
                                "may hold",
              n_lines, nch, SW_RECORD_MAX_VALUES);
    goto fail;
  }
  st = sw_record_create(ctx, nch, max_rows, &r);
  if (st != SW_OK) goto fail;
  for (size_t c = 0; c < nch; c++) snprintf(r->channel[c], SW_ID_MAX, "%s", ids[c]);
  if (time_idx != (size_t)-1) {
    tcol = sw_calloc(ctx, max_rows, sizeof *tcol);
    if (!tcol) {
      st = SW_ENOMEM;
      goto fail;
    }
  }
  size_t nrow = 0;
  while (next_line(&p, end, &b, &e, &nl)) {
    line++;
    if ((size_t)(e - b) > SW_RECORD_MAX_LINE_BYTES) {
      st = perr(&ps, line, 0, "data line of %zu bytes%s, expected lines of at most %zu bytes", (size_t)(e - b),
                nl ? "" : " and no line end", SW_RECORD_MAX_LINE_BYTES);
      goto fail;
    }
    if (b == e) {
      /* blank lines are allowed only at the end */
      const char *q = p;
      while (q < end && (*q == '\n' || *q == '\r' || *q == ' ')) q++;
      if (q == end) break;
      st = perr(&ps, line, 1, "blank line inside the data");
      goto fail;
    }
    if (nrow >= SW_RECORD_MAX_SAMPLES) {
      st = perr(&ps, line, 0, "more than %d samples, expected at most that many", SW_RECORD_MAX_SAMPLES);
      goto fail;
    }
    /* one pass: each field parsed where it stands; a count that does not match
     * is worked out again in full for the message */
    double *row = r->ue + nrow * nch;
    const char *fp = b;
    size_t c = 0;
    for (; c < ncol; c++) {
      const char *q = memchr(fp, d->delimiter, (size_t)(e - fp));
      if (!q) q = e;
      if (c + 1 < ncol && q == e) break; /* too few fields */
      if (c + 1 == ncol && q != e) {     /* too many */
        c = ncol + 1;
        break;
      }
      double v = 0;
      num_kind_t kind = parse_number(fp, q, d->decimal, &v);
      if (kind != NUM_OK) {
        char cell[40];
        copy_field(cell, sizeof cell, fp, q);
        const char *what = role[c] == -1 ? d->time_column : ids[role[c]];
        size_t colpos = (size_t)(fp - b) + 1;
        if (kind == NUM_NAN || kind == NUM_INF)
          st = perr(&ps, line, colpos, "%s: %s, expected a finite number", what, kind == NUM_NAN ? "NaN" : "infinite value");
        else
          st = perr(&ps, line, colpos, "%s: '%s' is not a number, expected a number with '%c' as decimal separator",
                    what, cell, d->decimal);
        goto fail;
      }
      if (role[c] == -1) {
        tcol[nrow] = v;
      } else {
        row[role[c]] = v * scale[c];
        if (!isfinite(row[role[c]])) { /* a finite number in strain, beyond any double in microstrain */
          char cell[40];
          copy_field(cell, sizeof cell, fp, q);
          st = perr(&ps, line, (size_t)(fp - b) + 1, "%s: '%s' is out of range in microstrain, expected a strain",
                    ids[role[c]], cell);
          goto fail;
        }
      }
      fp = q + 1;
    }
    if (c != ncol) {
      size_t n = split(b, e, d->delimiter, fb, fe, ncol);
      if (!nl && n < ncol)
        st = perr(&ps, line, (size_t)(e - b) + 1,
                  "truncated: the last line has %zu of %zu columns and no line end (file cut short?)", n, ncol);
      else
        st = perr(&ps, line, 0, "%zu columns, expected %zu as in the column line %zu", n, ncol, col_line);
      goto fail;
    }
    nrow++;
  }
  if (nrow == 0) {
    st = perr(&ps, line, 0, "no data lines after the column line, expected samples");
    goto fail;
  }
  r->n_samples = nrow;

  /* the passage's fields */
  const kv_t *kr = kv_find(kv, d->key_rate);
  double rate = d->rate_hz;
  if (kr) {
    double v;
    if (parse_number(kr->value, kr->value + strlen(kr->value), '.', &v) != NUM_OK || !(v > 0) || v > RATE_MAX_HZ) {
      st = perr(&ps, kr->line, 0, "%s: '%s', expected a sample rate in Hz > 0 (at most %g)", d->key_rate, kr->value,
                RATE_MAX_HZ);
      goto fail;
    }
    if (d->rate_hz > 0 && fabs(v - d->rate_hz) > 1e-9 * v) {
      st = perr(&ps, kr->line, 0, "%s: %g Hz, but dialect %s declares %g Hz", d->key_rate, v, d->name, d->rate_hz);
      goto fail;
    }
    rate = v;
  }
  if (tcol) {
    /* time strictly increasing; at the declared rate if one is declared, else the
     * rate is the mean interval, and every interval within half a sample of it */
    for (size_t k = 1; k < nrow; k++)
      if (!(tcol[k] > tcol[k - 1])) {
        st = perr(&ps, col_line + 1 + k, 1, "%s: %g after %g, expected time increasing", d->time_column, tcol[k],
                  tcol[k - 1]);
        goto fail;
      }
    double dt_mean = nrow > 1 ? (tcol[nrow - 1] - tcol[0]) / (double)(nrow - 1) : 0;
    if (!(rate > 0)) {
      if (!(dt_mean > 0)) {
        st = perr(&ps, col_line + 1, 0, "one sample and no sample rate: expected %s or more samples", d->key_rate);
        goto fail;
      }
      rate = 1.0 / dt_mean;
      if (!(rate <= RATE_MAX_HZ)) {
        st = perr(&ps, col_line + 2, 1, "%s: advances by %g s a sample (%g Hz), expected a sample rate of at most %g Hz",
                  d->time_column, dt_mean, rate, RATE_MAX_HZ);
        goto fail;
      }
    } else if (nrow > 1 && fabs(dt_mean * rate - 1) > 1e-3) {
      st = perr(&ps, kr ? kr->line : 0, 0, "sample-rate mismatch: %s is %g Hz but the time column advances at %.6g Hz",
                d->key_rate, rate, 1.0 / dt_mean);
      goto fail;
    }
    for (size_t k = 0; k < nrow; k++) {
      double want = tcol[0] + (double)k / rate;
      if (fabs(tcol[k] - want) > 0.5 / rate) {
        st = perr(&ps, col_line + 1 + k, 1, "%s: %g, expected %g at %g Hz (sample missing or duplicated?)",
                  d->time_column, tcol[k], want, rate);
        goto fail;
      }
    }
  }
  if (!(rate > 0)) {
    st = perr(&ps, 0, 0, "missing header field '%s' and no time column, expected the sample rate", d->key_rate);
    goto fail;
  }
  r->rate_hz = rate;
  const kv_t *ks = kv_find(kv, d->key_start);
  if (!ks) {
    st = perr(&ps, 0, 0, "missing header field '%s', expected the passage's start time YYYY-MM-DDTHH:MM:SSZ", d->key_start);
    goto fail;
  }
  long long t0;
  double frac;
  if (sw_time_parse_utc(NULL, ks->value, &t0, &frac) != SW_OK) {
    st = perr(&ps, ks->line, 0, "%s: '%s', expected a UTC time YYYY-MM-DDTHH:MM:SSZ", d->key_start, ks->value);
    goto fail;
  }
  sw_time_format_utc(t0, r->start_utc, sizeof r->start_utc);
  const kv_t *kp = kv_find(kv, d->key_passage);
  if (kp) {
    if ((st = copy_id(&ps, kp, r->passage, sizeof r->passage, true)) != SW_OK) goto fail;
  } else if (strcmp(d->name, "strainwatch-record 1") == 0) {
    st = perr(&ps, 0, 0, "missing header field '%s', expected the passage id", d->key_passage);
    goto fail;
  } else
    snprintf(r->passage, sizeof r->passage, "%s", r->start_utc); /* the logger's trigger time names it */
  const kv_t *kspan = kv_find(kv, d->key_span);
  if (kspan) {
    char *x;
    long v = strtol(kspan->value, &x, 10);
    if (x == kspan->value || *x || v < 1 || v > 100000) {
      st = perr(&ps, kspan->line, 0, "%s: '%s', expected a span number (1, 2, ...)", d->key_span, kspan->value);
      goto fail;
    }
    r->span = (unsigned)v;
  } else if (d->span) {
    r->span = d->span;
  } else {
    st = perr(&ps, 0, 0, "missing header field '%s', expected the span number", d->key_span);
    goto fail;
  }
  const kv_t *kb = kv_find(kv, d->key_bridge);
  if (kb) {
    if ((st = copy_id(&ps, kb, r->bridge, sizeof r->bridge, true)) != SW_OK) goto fail;
  } else if (d->bridge[0])
    snprintf(r->bridge, sizeof r->bridge, "%s", d->bridge);
  else {
    st = perr(&ps, 0, 0, "missing header field '%s', expected the bridge name", d->key_bridge);
    goto fail;
  }
  const kv_t *kt = kv_find(kv, d->key_train);
  if (kt && (st = copy_id(&ps, kt, r->train, sizeof r->train, false)) != SW_OK) goto fail;
  const kv_t *kvs = kv_find(kv, d->key_speed);
  if (kvs) {
    double v;
    if (parse_number(kvs->value, kvs->value + strlen(kvs->value), '.', &v) != NUM_OK || !(v > 0) || v > 200) {
      st = perr(&ps, kvs->line, 0, "%s: '%s', expected a speed in m/s above 0", d->key_speed, kvs->value);
      goto fail;
    }
    r->speed_mps = v;
  }
  *out = r;
  r = NULL;
  st = SW_OK;
fail:
  sw_record_destroy(r); /* NULL once handed out */
  free(tcol);
  free(ids);
  free(fb);
  free(fe);
  free(role);
  free(scale);
  free(kv);
  if (st == SW_OK && !*out) st = SW_ESOFTWARE; /* a failure path that forgot its status */
  return st;
}
