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

#include "io-private.h"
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
  snprintf(d->key_temperature, sizeof d->key_temperature, "temperature_c");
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
                   S_ISDIR(sb.st_mode)    ? sw_msg("a folder")
                   : S_ISFIFO(sb.st_mode) ? sw_msg("a FIFO")
                                          : sw_msg("a device or socket"));
  }
  FILE *f = fdopen(fd, "rb");
  if (!f) {
    close(fd);
    return sw_fail(ctx, SW_ENOMEM, "%s: cannot open: %s", path, strerror(errno));
  }
  if ((unsigned long long)sb.st_size > max) {
    fclose(f);
    return sw_fail(ctx, SW_EDATA,
                   "%s: %lld bytes, more than the %zu bytes (%.0f MiB) a file of this kind may have", path,
                   (long long)sb.st_size, max, (double)max / 1048576.0);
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
  double rate_from_hz;   /* the sample rate a header line gave by the dialect's rate_from */
  size_t rate_from_line; /* that line (0: none matched) */
} kvs_t;

static void trim(const char **b, const char **e) {
  while (*b < *e && (**b == ' ' || **b == '\t'))
    (*b)++;
  while (*e > *b && ((*e)[-1] == ' ' || (*e)[-1] == '\t' || (*e)[-1] == '\r'))
    (*e)--;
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
 * doubles, so one multiplication or division rounds correctly (also with an
 * exponent, while the net power of ten stays within 22); anything else goes to
 * strtod. */
static num_kind_t parse_number(const char *b, const char *e, char dec, double *out) {
  if (b < e && (*b == ' ' || *b == '\t'))
    trim(&b, &e);
  else if (e > b && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r'))
    trim(&b, &e);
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
  /* an exponent ("1.5e-4", as loggers write strain in m/m): the same while the
   * power of ten left after the fraction's digits is within 22 */
  if (p < e && (*p == 'e' || *p == 'E') && nd > 0 && nd <= 15) {
    const char *x = p + 1;
    int eneg = x < e && *x == '-';
    if (x < e && (*x == '-' || *x == '+')) x++;
    int ex = 0, ned = 0;
    while (x < e && (unsigned)(*x - '0') < 10 && ned < 4) {
      ex = ex * 10 + (*x++ - '0');
      ned++;
    }
    int p10 = (eneg ? -ex : ex) - frac;
    if (x == e && ned > 0 && p10 >= -22 && p10 <= 22) {
      double v = p10 < 0 ? (double)mant / pow10_tab[-p10] : (double)mant * pow10_tab[p10];
      *out = neg ? -v : v;
      return NUM_OK;
    }
  }
  /* everything else (exponents, long mantissas, words): strtod, after naming NaN
   * and infinities */
  char w[8];
  size_t n = (size_t)(e - b) < sizeof w - 1 ? (size_t)(e - b) : sizeof w - 1;
  for (size_t i = 0; i < n; i++)
    w[i] = (char)(b[i] >= 'A' && b[i] <= 'Z' ? b[i] + 32 : b[i]);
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
    if (ch == dec)
      buf[i] = '.';
    else if (!((unsigned)(ch - '0') < 10 || ch == '-' || ch == '+' || ch == 'e' || ch == 'E'))
      return NUM_BAD;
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

/* The channel kinds are the first quantities of sw_unit_find, in the same order. */
_Static_assert((int)SW_KIND_STRAIN == (int)SW_QUANTITY_STRAIN &&
                   (int)SW_KIND_DISPLACEMENT == (int)SW_QUANTITY_DISPLACEMENT &&
                   (int)SW_KIND_TEMPERATURE == (int)SW_QUANTITY_TEMPERATURE &&
                   (int)SW_KIND_ACCELERATION == (int)SW_QUANTITY_ACCELERATION,
               "channel kinds and quantities in the same order");

static const char *units_expected(sw_channel_kind_t k) { return sw_units_expected((sw_quantity_t)k); }

static const char *skip_blanks(const char *p, const char *e) {
  while (p < e && (*p == ' ' || *p == '\t'))
    p++;
  return p;
}

/* The field that starts at p of a line ending at e: its end, and in *next where the
 * following field starts; returns whether it is the line's last field. Delimiter
 * ' ' stands for runs of blanks and tabs (fields start at a non-blank). */
static inline bool field_at(const char *p, const char *e, char delim, const char **end, const char **next) {
  if (delim == ' ') {
    const char *q = p;
    while (q < e && *q != ' ' && *q != '\t')
      q++;
    *end = q;
    *next = skip_blanks(q, e);
    return *next == e;
  }
  const char *q = memchr(p, delim, (size_t)(e - p));
  if (!q) q = e;
  *end = q;
  *next = q + 1;
  return q == e;
}

/* Splits one line [b, e) at the delimiter into at most cap fields; returns their
 * number. With delimiter ' ', blanks at either end of the line are not fields. */
static size_t split(const char *b, const char *e, char delim, const char **fb, const char **fe, size_t cap) {
  size_t n = 0;
  const char *p = b;
  if (delim == ' ') {
    p = skip_blanks(p, e);
    if (p == e) return 0;
  }
  for (;;) {
    const char *q, *next;
    bool last = field_at(p, e, delim, &q, &next);
    if (n < cap) {
      fb[n] = p;
      fe[n] = q;
    }
    n++;
    if (last) break;
    p = next;
  }
  return n;
}

typedef struct parser {
  sw_ctx_t *ctx;
  const char *label;
  const sw_dialect_t *d;
} parser_t;

/* Whether the dialect's files have no column line: its columns are given by position. */
static bool positional(const sw_dialect_t *d) {
  return d->n_columns && d->columns && d->columns[0].index > 0;
}

/* Replaces control characters and bytes that are not UTF-8 with '?', in place: a
 * message quotes what the file holds, and it goes to a terminal, the archive and
 * the reports (whose text layout needs valid UTF-8). */
static void printable_utf8(char *s) {
  unsigned char *p = (unsigned char *)s;
  while (*p) {
    size_t n = *p < 0x80                           ? 1
               : (*p & 0xE0) == 0xC0 && *p >= 0xC2 ? 2
               : (*p & 0xF0) == 0xE0               ? 3
               : (*p & 0xF8) == 0xF0 && *p <= 0xF4 ? 4
                                                   : 0;
    size_t k = 1;
    while (k < n && (p[k] & 0xC0) == 0x80)
      k++;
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
  vsnprintf(what, sizeof what, sw_msg(fmt), ap);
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
  if (len >= n)
    return perr(ps, k->line, 0, "%s: value of %zu characters, expected at most %zu", k->key, len, n - 1);
  for (size_t i = 0; i < len; i++) {
    unsigned char c = (unsigned char)k->value[i];
    if (c < 0x20 || c == 0x7f)
      return perr(ps, k->line, 0, "%s: control character 0x%02x at character %zu, expected printable text",
                  k->key, c, i + 1);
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

/* ---- the stages of sw_record_parse_csv ---- */

/* Where the reading stands: the bytes not yet read, the number of the last line
 * read and whether that line had a line end. */
typedef struct cursor {
  const char *p, *end;
  size_t line;
  int nl;
} cursor_t;

/* One line [b, e) of the file, its number and whether it had a line end. */
typedef struct text_line {
  const char *b, *e;
  size_t no;
  int nl;
} text_line_t;

/* What a field of the data lines is: a channel (role >= 0, its index), the numeric
 * time column, the j-th part of the time stamp (ROLE_STAMP - j) or skipped. */
#define ROLE_TIME (-1)
#define ROLE_IGNORE (-2)
#define ROLE_STAMP (-3)

/* The column line resolved: which field is the time (time_idx, role ROLE_TIME) or
 * the stamp's parts (stamp_idx), which are channels (role = channel index, conv =
 * how its numbers become the record's unit of its kind, ids, kinds) and which are
 * skipped. */
/* How a column's numbers become its channel's values: times scale, or for a bridge
 * output ratio times scale (to V/V, negative for an inverted bridge) through the
 * bridge's formula; own_unit: the column's unit is its own (name or column entry),
 * not the file's. */
typedef struct conv {
  double scale;
  sw_bridge_t bridge;
  double gf, nu;
  bool linearised, own_unit;
} conv_t;

static inline double conv_apply(const conv_t *c, double v) {
  if (c->bridge == SW_BRIDGE_NONE) return v * c->scale;
  return sw_bridge_strain(c->bridge, v * c->scale, c->gf, c->nu, c->linearised);
}

typedef struct colmap {
  size_t line; /* the column line's number */
  size_t ncol, nch, time_idx;
  size_t n_stamp, stamp_idx[SW_DIALECT_MAX_TIME_COLUMNS];
  int *role;
  conv_t *conv;
  char (*ids)[SW_ID_MAX];
  sw_channel_kind_t *kinds;
} colmap_t;

static void colmap_free(colmap_t *cm) {
  free(cm->ids);
  free(cm->role);
  free(cm->conv);
  free(cm->kinds);
}

/* The column map's arrays for ncol fields (freed by the caller, also on failure). */
static sw_status_t colmap_alloc(const parser_t *ps, colmap_t *cm, size_t ncol) {
  cm->ncol = ncol;
  cm->role = sw_calloc(ps->ctx, ncol + 1, sizeof *cm->role);
  cm->conv = sw_calloc(ps->ctx, ncol + 1, sizeof *cm->conv);
  cm->ids = sw_calloc(ps->ctx, ncol + 1, SW_ID_MAX);
  cm->kinds = sw_calloc(ps->ctx, ncol + 1, sizeof *cm->kinds);
  return cm->role && cm->conv && cm->ids && cm->kinds ? SW_OK : SW_ENOMEM;
}

/* The time stamps of the data lines: seconds after the first stamp's whole second
 * (rel_s, one a row), that second and the finest resolution seen. */
typedef struct stamps {
  double *rel_s;
  long long first_s;
  unsigned digits;
} stamps_t;

static int cursor_next(cursor_t *cur, text_line_t *ln) {
  if (!next_line(&cur->p, cur->end, &ln->b, &ln->e, &cur->nl)) return 0;
  ln->no = ++cur->line;
  ln->nl = cur->nl;
  return 1;
}

static bool has_prefix(const char *b, const char *e, const char *prefix, size_t pre) {
  return pre && (size_t)(e - b) >= pre && memcmp(b, prefix, pre) == 0;
}

/* An empty file or one with a NUL byte is not a text record. */
static sw_status_t check_text(const parser_t *ps, const char *data, size_t len) {
  if (len == 0) return perr(ps, 0, 0, "empty file, expected a strain record");
  const char *z = memchr(data, '\0', len);
  if (!z) return SW_OK;
  size_t line = 1;
  for (const char *p = data; p < z; p++)
    line += *p == '\n';
  return perr(ps, line, 0, "NUL byte: binary data, expected a text CSV record");
}

static bool same_letters(const char *a, const char *b, size_t n) {
  for (size_t i = 0; i < n; i++) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = (char)(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = (char)(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

/* The number of line [b, e) where the dialect's rate_from pattern has its %f: the
 * text before %f found in the line (letters in any case), blanks, a number, blanks,
 * then the text after %f (its leading blanks free). */
static bool rate_from_match(const char *pat, char dec, const char *b, const char *e, double *hz) {
  const char *f = strstr(pat, "%f");
  if (!f) return false;
  size_t npre = (size_t)(f - pat);
  const char *post = f + 2;
  while (*post == ' ')
    post++;
  size_t npost = strlen(post);
  for (const char *p = b; p + npre <= e; p++) {
    if (!same_letters(p, pat, npre)) continue;
    const char *q = skip_blanks(p + npre, e), *r = q;
    while (r < e && (strchr("+-0123456789eE", *r) || *r == dec))
      r++;
    double v;
    if (r == q || parse_number(q, r, dec, &v) != NUM_OK) continue;
    const char *t = skip_blanks(r, e);
    if ((size_t)(e - t) >= npost && same_letters(t, post, npost)) {
      *hz = v;
      return true;
    }
  }
  return false;
}

/* Header lines (comment lines and the dialect's plain header lines) into kv, up to
 * the column line, which it gives in *col. */
static sw_status_t read_header_lines(const parser_t *ps, cursor_t *cur, kvs_t *kv, text_line_t *col) {
  const sw_dialect_t *d = ps->d;
  size_t pre = strlen(d->comment_prefix);
  unsigned plain_headers = 0;
  text_line_t ln;
  while (cursor_next(cur, &ln)) {
    bool comment = has_prefix(ln.b, ln.e, d->comment_prefix, pre);
    /* the column line's length is checked after its columns are counted, which
     * gives the clearer message */
    bool header_line = comment || plain_headers < d->header_lines;
    if (header_line && (size_t)(ln.e - ln.b) > SW_RECORD_MAX_LINE_BYTES)
      return perr(ps, ln.no, 0, "header line of %zu bytes%s, expected lines of at most %zu bytes",
                  (size_t)(ln.e - ln.b), ln.nl ? "" : sw_msg(" and no line end"), SW_RECORD_MAX_LINE_BYTES);
    if (header_line && d->rate_from[0] && !kv->rate_from_line &&
        rate_from_match(d->rate_from, d->decimal, ln.b, ln.e, &kv->rate_from_hz))
      kv->rate_from_line = ln.no;
    if (comment) {
      kv_parse_line(kv, ln.b + pre, ln.e, ln.no);
      continue;
    }
    if (plain_headers < d->header_lines) {
      plain_headers++;
      kv_parse_line(kv, ln.b, ln.e, ln.no);
      continue;
    }
    if (ln.b == ln.e) continue; /* blank line before the columns */
    *col = ln;
    return SW_OK;
  }
  if (positional(d))
    return perr(ps, cur->line, 0, "no data: the file ends after %zu header lines, expected rows of numbers",
                cur->line);
  return perr(ps, cur->line, 0,
              "no column line: the file ends after %zu header lines, expected \"%s,SENSOR,...\" and "
              "data",
              cur->line, d->time_column[0] ? d->time_column : "SENSOR");
}

/* The sidecar's "key: value" lines, after the file's own header fields (which are
 * found first). */
static void read_sidecar(kvs_t *kv, const sw_dialect_t *d, const char *sidecar, size_t sidecar_len) {
  if (!sidecar) return;
  size_t pre = strlen(d->comment_prefix);
  const char *sp = sidecar, *se = sidecar + sidecar_len, *sb, *sen;
  int snl;
  size_t sl = 0;
  while (next_line(&sp, se, &sb, &sen, &snl)) {
    sl++;
    const char *x = sb;
    if (has_prefix(sb, sen, d->comment_prefix, pre)) x += pre;
    kv_parse_line(kv, x, sen, sl);
  }
}

/* "name [unit]" or "name (unit)": cuts the unit off name into unit (left empty
 * without one). */
static void split_name_unit(char *name, char *unit, size_t unit_size) {
  size_t n = strlen(name);
  if (n < 2 || (name[n - 1] != ']' && name[n - 1] != ')')) return;
  char open = name[n - 1] == ']' ? '[' : '(';
  char *lb = strrchr(name, open);
  if (!lb) return;
  name[n - 1] = '\0';
  snprintf(unit, unit_size, "%s", lb + 1);
  *lb = '\0';
  const char *nb = name, *ne = name + strlen(name);
  trim(&nb, &ne);
  memmove(name, nb, (size_t)(ne - nb));
  name[ne - nb] = '\0';
  const char *ub = unit, *ue = unit + strlen(unit);
  trim(&ub, &ue);
  memmove(unit, ub, (size_t)(ue - ub));
  unit[ue - ub] = '\0';
}

/* The dialect's column-map entry of a column, by its name as written (full) or
 * with the unit cut off (name); NULL when the map does not have it. */
static const sw_column_map_t *column_entry(const sw_dialect_t *d, const char *full, const char *name) {
  const sw_column_map_t *found = NULL;
  for (size_t k = 0; k < d->n_columns && !found; k++)
    if (strcmp(d->columns[k].column, full) == 0) found = &d->columns[k];
  for (size_t k = 0; k < d->n_columns && !found; k++)
    if (strcmp(d->columns[k].column, name) == 0) found = &d->columns[k];
  return found;
}

/* Whether column name (as written: full) is a part of the time stamp: its index
 * in the dialect's time_columns, else -1. */
static int stamp_part(const sw_dialect_t *d, const char *full, const char *name) {
  for (size_t j = 0; j < d->n_time_columns; j++)
    if (strcmp(d->time_columns[j], full) == 0 || strcmp(d->time_columns[j], name) == 0) return (int)j;
  return -1;
}

/* How column full (its unit: unit, from its name, or "" without one; its column-map
 * entry m, or NULL) becomes its channel of kind kind, into *cv; where: the line and
 * position for messages (0, 0 in a file without lines). A bridge output ratio needs
 * the entry's bridge and gauge factor; a bridge needs a ratio. */
static sw_status_t channel_conv(const parser_t *ps, size_t line, size_t colpos, const char *full,
                                const char *unit, const sw_column_map_t *m, sw_channel_kind_t kind,
                                conv_t *cv) {
  const sw_dialect_t *d = ps->d;
  memset(cv, 0, sizeof *cv);
  const char *u = m && m->unit[0] ? m->unit : unit;
  bool bridged = m && m->bridge != SW_BRIDGE_NONE;
  if (!u[0]) {
    if (bridged)
      return perr(
          ps, line, colpos,
          "column '%s': bridge %s but no unit, expected the bridge's output ratio as unit: V/V or mV/V "
          "(in its column entry of dialect %s or its name)",
          full, sw_bridge_name(m->bridge), d->name);
    cv->scale = kind == SW_KIND_STRAIN ? unit_factor(d->unit) : 1.0;
    return SW_OK;
  }
  cv->own_unit = true;
  sw_quantity_t q;
  if (sw_unit_find(u, &q, &cv->scale) != 0)
    return perr(ps, line, colpos, "column '%s': unknown unit '%s', expected for a %s channel %s%s", full, u,
                sw_channel_kind_name(kind), units_expected(kind),
                kind == SW_KIND_STRAIN ? sw_msg(" (or a bridge's V/V or mV/V)") : "");
  if (q == SW_QUANTITY_BRIDGE_RATIO && kind == SW_KIND_STRAIN) {
    if (!bridged || !(m->gauge_factor > 0))
      return perr(ps, line, colpos,
                  "column '%s': a bridge output ratio in %s, expected gauge_factor and bridge (quarter, "
                  "half-bending, half-poisson, full-bending, full-poisson) in its column entry of dialect %s",
                  full, u, d->name);
    if ((m->bridge == SW_BRIDGE_HALF_POISSON || m->bridge == SW_BRIDGE_FULL_POISSON) && !(m->poisson > 0))
      return perr(ps, line, colpos,
                  "column '%s': bridge %s, expected poisson (Poisson's ratio) in its column entry", full,
                  sw_bridge_name(m->bridge));
    cv->bridge = m->bridge;
    cv->gf = m->gauge_factor;
    cv->nu = m->poisson;
    cv->linearised = m->linearised;
    if (m->invert) cv->scale = -cv->scale;
    return SW_OK;
  }
  if ((int)q != (int)kind)
    return perr(ps, line, colpos, "column '%s': '%s' is a unit of %s, expected for a %s channel %s", full, u,
                q == SW_QUANTITY_BRIDGE_RATIO ? sw_msg("a bridge output ratio")
                                              : sw_channel_kind_name((sw_channel_kind_t)q),
                sw_channel_kind_name(kind), units_expected(kind));
  if (bridged)
    return perr(ps, line, colpos,
                "column '%s': bridge %s, but its unit '%s' is already strain, expected a bridge output ratio "
                "(V/V or mV/V)",
                full, sw_bridge_name(m->bridge), u);
  return SW_OK;
}

/* The sensor and kind of the column (or label) full, name its name with the unit cut
 * off: by the dialect's column map (its entry in *m), or the name itself with the
 * configuration's kind of that sensor; *skip when the map skips it. what names the
 * column in the message of one the map does not have ("unknown column", "label"). */
static sw_status_t column_sensor(const parser_t *ps, size_t line, size_t pos, const char *what,
                                 const char *full, const char *name, const sw_column_map_t **m,
                                 const char **sensor, sw_channel_kind_t *kind, bool *skip) {
  const sw_dialect_t *d = ps->d;
  *m = NULL, *sensor = name, *kind = SW_KIND_STRAIN, *skip = false;
  if (!d->columns) {
    for (size_t k = 0; k < d->n_sensor_kinds; k++)
      if (strcmp(d->sensor_kinds[k].sensor, name) == 0) *kind = d->sensor_kinds[k].kind;
    return SW_OK;
  }
  *m = column_entry(d, full, name);
  if ((*m && (*m)->ignore) || (!*m && d->ignore_unknown_columns)) {
    *skip = true;
    return SW_OK;
  }
  if (!*m)
    return perr(ps, line, pos,
                "%s '%s': not in dialect %s's column map, expected one of its columns (or "
                "ignore_unknown_columns: true)",
                what, full, d->name);
  *sensor = (*m)->sensor;
  *kind = (*m)->kind;
  return SW_OK;
}

/* Column c as the next channel: sensor (not yet among the channels, which are the
 * file's where: "columns", "labels") of kind, its numbers converted by its unit and
 * its map entry m (channel_conv). */
static sw_status_t add_channel(const parser_t *ps, colmap_t *cm, size_t c, size_t line, size_t pos,
                               const char *where, const char *full, const char *unit,
                               const sw_column_map_t *m, const char *sensor, sw_channel_kind_t kind) {
  for (size_t k = 0; k < cm->nch; k++)
    if (strcmp(cm->ids[k], sensor) == 0)
      return perr(ps, line, pos, "sensor '%s' appears twice in the %s", sensor, where);
  sw_status_t st = channel_conv(ps, line, pos, full, unit, m, kind, &cm->conv[c]);
  if (st != SW_OK) return st;
  snprintf(cm->ids[cm->nch], SW_ID_MAX, "%s", sensor);
  cm->kinds[cm->nch] = kind;
  cm->role[c] = (int)cm->nch++;
  return SW_OK;
}

/* Column c, the field [fb, fe) of the column line col: the time column, a part of
 * the time stamp, a column skipped or the next channel. */
static sw_status_t map_column(const parser_t *ps, colmap_t *cm, size_t c, const char *fb, const char *fe,
                              const text_line_t *col) {
  const sw_dialect_t *d = ps->d;
  char full[256], name[256], unit[64] = "";
  copy_field(full, sizeof full, fb, fe);
  memcpy(name, full, sizeof name);
  if (d->unit_in_names) split_name_unit(name, unit, sizeof unit);
  size_t colpos = (size_t)(fb - col->b) + 1;
  if (!name[0]) return perr(ps, col->no, colpos, "column %zu has no name, expected a sensor id", c + 1);
  if (d->time_column[0] && strcmp(name, d->time_column) == 0) {
    if (cm->time_idx != (size_t)-1) return perr(ps, col->no, colpos, "time column '%s' appears twice", name);
    cm->time_idx = c;
    cm->role[c] = ROLE_TIME;
    return SW_OK;
  }
  int part = stamp_part(d, full, name);
  if (part >= 0) {
    if (cm->stamp_idx[part] != (size_t)-1)
      return perr(ps, col->no, colpos, "time column '%s' appears twice", full);
    cm->stamp_idx[part] = c;
    cm->n_stamp++;
    cm->role[c] = ROLE_STAMP - part;
    return SW_OK;
  }
  const char *sensor;
  sw_channel_kind_t kind;
  const sw_column_map_t *m;
  bool skip;
  sw_status_t st =
      column_sensor(ps, col->no, colpos, "unknown column", full, name, &m, &sensor, &kind, &skip);
  if (st != SW_OK) return st;
  if (skip) {
    cm->role[c] = ROLE_IGNORE;
    return SW_OK;
  }
  if (strlen(sensor) >= SW_ID_MAX)
    return perr(ps, col->no, colpos, "column name '%.32s...' too long for a sensor id", sensor);
  return add_channel(ps, cm, c, col->no, colpos, "columns", full, unit, m, sensor, kind);
}

/* The column line col into the column map cm (which the caller frees, also on
 * failure). */
static sw_status_t map_columns(const parser_t *ps, const text_line_t *col, colmap_t *cm) {
  const sw_dialect_t *d = ps->d;
  cm->line = col->no;
  cm->time_idx = (size_t)-1;
  for (size_t j = 0; j < SW_DIALECT_MAX_TIME_COLUMNS; j++)
    cm->stamp_idx[j] = (size_t)-1;
  size_t ncol = split(col->b, col->e, d->delimiter, NULL, NULL, 0);
  if (ncol > SW_RECORD_MAX_CHANNELS + 1)
    return perr(ps, col->no, 0, "%zu columns, expected at most %d", ncol, SW_RECORD_MAX_CHANNELS + 1);
  if ((size_t)(col->e - col->b) > SW_RECORD_MAX_LINE_BYTES)
    return perr(ps, col->no, 0, "column line of %zu bytes%s, expected lines of at most %zu bytes",
                (size_t)(col->e - col->b), col->nl ? "" : sw_msg(" and no line end"),
                SW_RECORD_MAX_LINE_BYTES);
  const char **fb = sw_calloc(ps->ctx, ncol + 1, sizeof *fb), **fe = sw_calloc(ps->ctx, ncol + 1, sizeof *fe);
  sw_status_t st = fb && fe ? colmap_alloc(ps, cm, ncol) : SW_ENOMEM;
  if (st == SW_OK) split(col->b, col->e, d->delimiter, fb, fe, ncol);
  for (size_t c = 0; st == SW_OK && c < ncol; c++)
    st = map_column(ps, cm, c, fb[c], fe[c], col);
  free(fb);
  free(fe);
  for (size_t j = 0; st == SW_OK && j < d->n_time_columns; j++)
    if (cm->stamp_idx[j] == (size_t)-1)
      st = perr(ps, col->no, 0, "no time column '%s', expected the columns %s%s%s%s%s%s%s of dialect %s",
                d->time_columns[j], d->time_columns[0], d->n_time_columns > 1 ? ", " : "",
                d->n_time_columns > 1 ? d->time_columns[1] : "", d->n_time_columns > 2 ? ", " : "",
                d->n_time_columns > 2 ? d->time_columns[2] : "", d->n_time_columns > 3 ? ", " : "",
                d->n_time_columns > 3 ? d->time_columns[3] : "", d->name);
  if (st == SW_OK && cm->nch == 0)
    st = perr(ps, col->no, 0, "no strain columns, expected at least one sensor column");
  return st;
}

/* A role not yet given (files without a column line). */
#define ROLE_UNSET (-100)

/* Entry m of the column map at its position c of a file without a column line
 * (first: the first data line, fb its field's start for messages). */
static sw_status_t map_position(const parser_t *ps, colmap_t *cm, const sw_column_map_t *m, size_t c,
                                const text_line_t *first, const char *fb) {
  size_t pos = (size_t)(fb - first->b) + 1;
  if (cm->role[c] != ROLE_UNSET)
    return perr(ps, first->no, pos, "column %zu is given twice in dialect %s, expected each position once",
                c + 1, ps->d->name);
  if (m->ignore) {
    cm->role[c] = ROLE_IGNORE;
    return SW_OK;
  }
  char what[32];
  snprintf(what, sizeof what, "%zu", c + 1);
  return add_channel(ps, cm, c, first->no, pos, "columns", what, "", m, m->sensor, m->kind);
}

/* A file without a column line: the fields of its first data line first taken by
 * the dialect's positions (time_index, the column map's indices), the others
 * skipped with ignore_unknown_columns or refused. cm->line is the line before the
 * data. */
static sw_status_t map_positions(const parser_t *ps, const text_line_t *first, colmap_t *cm) {
  const sw_dialect_t *d = ps->d;
  cm->line = first->no - 1;
  cm->time_idx = (size_t)-1;
  for (size_t j = 0; j < SW_DIALECT_MAX_TIME_COLUMNS; j++)
    cm->stamp_idx[j] = (size_t)-1;
  if ((size_t)(first->e - first->b) > SW_RECORD_MAX_LINE_BYTES)
    return perr(ps, first->no, 0, "data line of %zu bytes, expected lines of at most %zu bytes",
                (size_t)(first->e - first->b), SW_RECORD_MAX_LINE_BYTES);
  size_t ncol = split(first->b, first->e, d->delimiter, NULL, NULL, 0);
  if (ncol > SW_RECORD_MAX_CHANNELS + 1)
    return perr(ps, first->no, 0, "%zu fields, expected at most %d", ncol, SW_RECORD_MAX_CHANNELS + 1);
  const char **fb = sw_calloc(ps->ctx, ncol + 1, sizeof *fb), **fe = sw_calloc(ps->ctx, ncol + 1, sizeof *fe);
  sw_status_t st = fb && fe ? colmap_alloc(ps, cm, ncol) : SW_ENOMEM;
  if (st == SW_OK) split(first->b, first->e, d->delimiter, fb, fe, ncol);
  for (size_t c = 0; st == SW_OK && c < ncol; c++)
    cm->role[c] = ROLE_UNSET;
  if (st == SW_OK && d->time_index) {
    if (d->time_index > ncol)
      st = perr(ps, first->no, 0, "time_index %zu, but the first data line has %zu fields", d->time_index,
                ncol);
    else
      cm->time_idx = d->time_index - 1, cm->role[cm->time_idx] = ROLE_TIME;
  }
  for (size_t k = 0; st == SW_OK && k < d->n_columns; k++) {
    const sw_column_map_t *m = &d->columns[k];
    if (m->index > ncol)
      st =
          perr(ps, first->no, 0,
               "column %zu (%s) of dialect %s, but the first data line has %zu fields, expected at least %zu",
               m->index, m->ignore ? sw_msg("ignored") : m->sensor, d->name, ncol, m->index);
    else
      st = map_position(ps, cm, m, m->index - 1, first, fb[m->index - 1]);
  }
  for (size_t c = 0; st == SW_OK && c < ncol; c++) {
    if (cm->role[c] != ROLE_UNSET) continue;
    if (d->ignore_unknown_columns)
      cm->role[c] = ROLE_IGNORE;
    else
      st = perr(ps, first->no, (size_t)(fb[c] - first->b) + 1,
                "field %zu is in no column entry of dialect %s, expected an entry {index: %zu, id: ...} (or "
                "kind: ignore, or ignore_unknown_columns: true)",
                c + 1, d->name, c + 1);
  }
  free(fb);
  free(fe);
  if (st == SW_OK && cm->nch == 0)
    st = perr(ps, first->no, 0, "no strain columns, expected at least one sensor column");
  return st;
}

/* The header fields that bear on the whole file: its unit of strain (unless the
 * column names carry units) and, in the strainwatch dialect, the format version. */
static sw_status_t apply_file_header(const parser_t *ps, const kvs_t *kv, colmap_t *cm) {
  const sw_dialect_t *d = ps->d;
  const kv_t *k_unit = kv_find(kv, "unit");
  if (k_unit && !d->unit_in_names) {
    double f;
    sw_quantity_t uq;
    if (sw_unit_find(k_unit->value, &uq, &f) != 0 || uq != SW_QUANTITY_STRAIN)
      return perr(ps, k_unit->line, 0, "unit: '%s', expected microstrain, strain or nanostrain",
                  k_unit->value);
    for (size_t c = 0; c < cm->ncol; c++)
      if (cm->role[c] >= 0 && cm->kinds[cm->role[c]] == SW_KIND_STRAIN && !cm->conv[c].own_unit)
        cm->conv[c].scale = f;
  }
  if (strcmp(d->name, "strainwatch-record 1") != 0) return SW_OK;
  const kv_t *fmt = kv_find(kv, "strainwatch-record");
  if (!fmt)
    return perr(ps, 1, 0,
                "missing header field 'strainwatch-record', expected \"# strainwatch-record: 1\" first");
  if (strcmp(fmt->value, "1") != 0)
    return perr(ps, fmt->line, 0, "strainwatch-record: '%s', this program reads version 1", fmt->value);
  return SW_OK;
}

/* A field [fb, q) of data line ln that is not a finite number (kind). */
static sw_status_t cell_error(const parser_t *ps, const colmap_t *cm, const text_line_t *ln, size_t c,
                              const char *fb, const char *q, num_kind_t kind) {
  const sw_dialect_t *d = ps->d;
  char cell[40];
  copy_field(cell, sizeof cell, fb, q);
  const char *what = cm->role[c] == ROLE_TIME ? d->time_column : cm->ids[cm->role[c]];
  size_t colpos = (size_t)(fb - ln->b) + 1;
  if (kind == NUM_NAN || kind == NUM_INF)
    return perr(ps, ln->no, colpos, "%s: %s, expected a finite number", what,
                kind == NUM_NAN ? "NaN" : sw_msg("infinite value"));
  return perr(ps, ln->no, colpos,
              "%s: '%s' is not a number, expected a number with '%c' as decimal separator", what, cell,
              d->decimal);
}

/* Data line ln with another number of fields than the column line. */
static sw_status_t field_count_error(const parser_t *ps, const colmap_t *cm, const text_line_t *ln) {
  size_t n = split(ln->b, ln->e, ps->d->delimiter, NULL, NULL, 0);
  if (!ln->nl && n < cm->ncol)
    return perr(ps, ln->no, (size_t)(ln->e - ln->b) + 1,
                "truncated: the last line has %zu of %zu columns and no line end (file cut short?)", n,
                cm->ncol);
  if (positional(ps->d))
    return perr(ps, ln->no, 0, "%zu fields, expected %zu as on the first data line %zu", n, cm->ncol,
                cm->line + 1);
  return perr(ps, ln->no, 0, "%zu columns, expected %zu as in the column line %zu", n, cm->ncol, cm->line);
}

/* The time stamp of data line ln from its parts (the fields pb[j], pe[j]) joined by
 * one blank: seconds after the first stamp's whole second into *t (the first
 * stamp sets that second). */
static sw_status_t parse_stamp(const parser_t *ps, const colmap_t *cm, const text_line_t *ln,
                               const char *const *pb, const char *const *pe, stamps_t *sp, size_t row,
                               double *t) {
  const sw_dialect_t *d = ps->d;
  char buf[256];
  const char *b = pb[0], *e = pe[0];
  size_t start[SW_DIALECT_MAX_TIME_COLUMNS] = {0};
  if (cm->n_stamp > 1) {
    size_t n = 0;
    for (size_t j = 0; j < cm->n_stamp; j++)
      n += (size_t)(pe[j] - pb[j]) + (j > 0);
    if (n >= sizeof buf)
      return perr(ps, ln->no, (size_t)(pb[0] - ln->b) + 1,
                  "time stamp of %zu characters, expected at most %zu (the time columns joined)", n,
                  sizeof buf - 1);
    n = 0;
    for (size_t j = 0; j < cm->n_stamp; j++) {
      if (j) buf[n++] = ' ';
      start[j] = n;
      memcpy(buf + n, pb[j], (size_t)(pe[j] - pb[j]));
      n += (size_t)(pe[j] - pb[j]);
    }
    b = buf;
    e = buf + n;
  }
  io__stamp_t st;
  size_t at;
  char want[IO__WANT_MAX];
  if (io__stamp_parse(b, e, d->time_format, d->decimal, d->time_zone_s, &st, &at, want) != 0) {
    size_t j = 0;
    while (j + 1 < cm->n_stamp && at >= start[j + 1])
      j++;
    size_t off = at - start[j];
    if (off > (size_t)(pe[j] - pb[j])) off = (size_t)(pe[j] - pb[j]);
    char text[80];
    copy_field(text, sizeof text, b, e);
    return perr(ps, ln->no, (size_t)(pb[j] - ln->b) + off + 1,
                "time stamp '%s': expected %s (time_format \"%s\")", text, want,
                d->time_format[0] ? d->time_format : "ISO 8601");
  }
  if (row == 0) sp->first_s = st.s;
  if (st.frac_digits > sp->digits) sp->digits = st.frac_digits;
  *t = (double)(st.s - sp->first_s) + st.frac_s;
  return SW_OK;
}

/* One data line: its channels into row (in their record units), its time (numeric
 * column or stamp) into *t. One pass: each field parsed where it stands; a count
 * that does not match is worked out again in full for the message. */
static sw_status_t parse_data_line(const parser_t *ps, const colmap_t *cm, const text_line_t *ln, double *row,
                                   double *t, stamps_t *sp, size_t nrow) {
  const char delim = ps->d->delimiter;
  const char *fp = ln->b, *e = ln->e;
  const char *pb[SW_DIALECT_MAX_TIME_COLUMNS], *pe[SW_DIALECT_MAX_TIME_COLUMNS];
  if (delim == ' ') fp = skip_blanks(fp, e);
  for (size_t c = 0; c < cm->ncol; c++) {
    const char *q, *next;
    bool last = field_at(fp, e, delim, &q, &next);
    if (last != (c + 1 == cm->ncol)) return field_count_error(ps, cm, ln);
    int role = cm->role[c];
    if (role >= 0) {
      double v = 0;
      num_kind_t kind = parse_number(fp, q, ps->d->decimal, &v);
      if (kind != NUM_OK) return cell_error(ps, cm, ln, c, fp, q, kind);
      row[role] = conv_apply(&cm->conv[c], v);
      if (!isfinite(row[role])) { /* a finite number in strain, beyond any double in microstrain */
        char cell[40];
        copy_field(cell, sizeof cell, fp, q);
        return perr(ps, ln->no, (size_t)(fp - ln->b) + 1, "%s: '%s' is out of range in %s, expected a %s",
                    cm->ids[role], cell,
                    cm->kinds[role] == SW_KIND_STRAIN ? "microstrain" : sw_msg("its unit"),
                    sw_channel_kind_name(cm->kinds[role]));
      }
    } else if (role == ROLE_TIME) {
      num_kind_t kind = parse_number(fp, q, ps->d->decimal, t);
      if (kind != NUM_OK) return cell_error(ps, cm, ln, c, fp, q, kind);
    } else if (role <= ROLE_STAMP) {
      pb[ROLE_STAMP - role] = fp;
      pe[ROLE_STAMP - role] = q;
    }
    fp = next;
  }
  if (cm->n_stamp) return parse_stamp(ps, cm, ln, pb, pe, sp, nrow, t);
  return SW_OK;
}

/* The record sized for the lines left after the column line, with its channels
 * named and their kinds, and the time array when there is a time column or stamps
 * (both freed by the caller, also on failure). */
static sw_status_t create_record(const parser_t *ps, const cursor_t *cur, const colmap_t *cm, sw_record_t **r,
                                 double **tcol, size_t *max_rows) {
  size_t n_lines = 0;
  for (const char *q = cur->p; q < cur->end; q++)
    n_lines += *q == '\n';
  *max_rows = n_lines + 1;
  if (*max_rows > SW_RECORD_MAX_SAMPLES) *max_rows = SW_RECORD_MAX_SAMPLES + 1;
  if (*max_rows > SW_RECORD_MAX_VALUES / cm->nch) /* refused before the values are allocated */
    return perr(ps, cm->line, 0,
                "%zu lines after the column line, %zu strain columns: more than the %zu values a record "
                "may hold",
                n_lines, cm->nch, SW_RECORD_MAX_VALUES);
  sw_status_t st = sw_record_create(ps->ctx, cm->nch, *max_rows, r);
  if (st != SW_OK) return st;
  for (size_t c = 0; c < cm->nch; c++) {
    snprintf((*r)->channel[c], SW_ID_MAX, "%s", cm->ids[c]);
    (*r)->kind[c] = cm->kinds[c];
  }
  if (cm->time_idx != (size_t)-1 || cm->n_stamp) {
    *tcol = sw_calloc(ps->ctx, *max_rows, sizeof **tcol);
    if (!*tcol) return SW_ENOMEM;
  }
  return SW_OK;
}

/* The data lines after the column line into a new record *r (samples and n_samples)
 * and *tcol (the time column or the stamps, NULL without either); both freed by the
 * caller, also on failure. */
static sw_status_t read_data_rows(const parser_t *ps, cursor_t *cur, const colmap_t *cm, sw_record_t **r,
                                  double **tcol, stamps_t *sp) {
  size_t max_rows;
  sw_status_t st = create_record(ps, cur, cm, r, tcol, &max_rows);
  if (st != SW_OK) return st;
  size_t nrow = 0;
  double t_unused;
  text_line_t ln;
  while (cursor_next(cur, &ln)) {
    if ((size_t)(ln.e - ln.b) > SW_RECORD_MAX_LINE_BYTES)
      return perr(ps, ln.no, 0, "data line of %zu bytes%s, expected lines of at most %zu bytes",
                  (size_t)(ln.e - ln.b), ln.nl ? "" : sw_msg(" and no line end"), SW_RECORD_MAX_LINE_BYTES);
    if (ln.b == ln.e) {
      /* blank lines are allowed only at the end */
      const char *q = cur->p;
      while (q < cur->end && (*q == '\n' || *q == '\r' || *q == ' '))
        q++;
      if (q == cur->end) break;
      return perr(ps, ln.no, 1, "blank line inside the data");
    }
    if (nrow >= SW_RECORD_MAX_SAMPLES)
      return perr(ps, ln.no, 0, "more than %d samples, expected at most that many", SW_RECORD_MAX_SAMPLES);
    st =
        parse_data_line(ps, cm, &ln, (*r)->ue + nrow * cm->nch, *tcol ? &(*tcol)[nrow] : &t_unused, sp, nrow);
    if (st != SW_OK) return st;
    nrow++;
  }
  if (nrow == 0) return perr(ps, cur->line, 0, "no data lines after the column line, expected samples");
  (*r)->n_samples = nrow;
  return SW_OK;
}

/* The time column tcol of nrow samples (data from line col_line + 1): strictly
 * increasing; at the declared *rate if one is declared (> 0), else *rate becomes
 * the mean interval's, and every interval within half a sample of it. kr is the
 * rate's header field, if any. */
static sw_status_t check_time_column(const parser_t *ps, const double *tcol, size_t nrow, size_t col_line,
                                     const kv_t *kr, double *rate) {
  const sw_dialect_t *d = ps->d;
  for (size_t k = 1; k < nrow; k++)
    if (!(tcol[k] > tcol[k - 1]))
      return perr(ps, col_line + 1 + k, 1, "%s: %g after %g, expected time increasing", d->time_column,
                  tcol[k], tcol[k - 1]);
  double dt_mean = nrow > 1 ? (tcol[nrow - 1] - tcol[0]) / (double)(nrow - 1) : 0;
  if (!(*rate > 0)) {
    if (!(dt_mean > 0))
      return perr(ps, col_line + 1, 0, "one sample and no sample rate: expected %s or more samples",
                  d->key_rate);
    *rate = 1.0 / dt_mean;
    if (!(*rate <= RATE_MAX_HZ))
      return perr(ps, col_line + 2, 1,
                  "%s: advances by %g s a sample (%g Hz), expected a sample rate of at most %g Hz",
                  d->time_column, dt_mean, *rate, RATE_MAX_HZ);
  } else if (nrow > 1 && fabs(dt_mean * *rate - 1) > 1e-3) {
    return perr(ps, kr ? kr->line : 0, 0,
                "sample-rate mismatch: %s is %g Hz but the time column advances at %.6g Hz", d->key_rate,
                *rate, 1.0 / dt_mean);
  }
  for (size_t k = 0; k < nrow; k++) {
    double want = tcol[0] + (double)k / *rate;
    if (fabs(tcol[k] - want) > 0.5 / *rate)
      return perr(ps, col_line + 1 + k, 1, "%s: %g, expected %g at %g Hz (sample missing or duplicated?)",
                  d->time_column, tcol[k], want, *rate);
  }
  return SW_OK;
}

/* Default tolerance of uneven time stamps: a tenth of the sample interval (on top
 * of the stamps' resolution). */
#define STAMP_TOLERANCE_DEFAULT 0.1

/* The stamp at t seconds after sp's first whole second, as "YYYY-MM-DDTHH:MM:SS.fffZ"
 * with the stamps' digits, for messages. */
static void stamp_text(const stamps_t *sp, double t, char *buf, size_t n) {
  double whole = floor(t);
  char s[32];
  sw_time_format_utc(sp->first_s + (long long)whole, s, sizeof s);
  unsigned nd = sp->digits > 9 ? 9 : sp->digits;
  if (nd == 0) {
    snprintf(buf, n, "%s", s);
    return;
  }
  s[strlen(s) - 1] = '\0'; /* the Z after the fraction */
  double f = t - whole;
  unsigned long long scale = 1;
  for (unsigned k = 0; k < nd; k++)
    scale *= 10;
  unsigned long long ff = (unsigned long long)llround(f * (double)scale);
  if (ff >= scale) ff = scale - 1;
  snprintf(buf, n, "%s.%0*lluZ", s, (int)nd, ff);
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The median of the nrow - 1 intervals of t (a work copy is sorted). */
static sw_status_t median_interval(const parser_t *ps, const double *t, size_t nrow, double *med) {
  double *w = sw_calloc(ps->ctx, nrow - 1, sizeof *w);
  if (!w) return SW_ENOMEM;
  for (size_t k = 1; k < nrow; k++)
    w[k - 1] = t[k] - t[k - 1];
  qsort(w, nrow - 1, sizeof *w, cmp_double);
  *med = w[(nrow - 1) / 2];
  free(w);
  return SW_OK;
}

/* The sample interval of nrow >= 2 stamps t: the least-squares slope of t over the
 * sample number, so that stamps rounded to their resolution (400 Hz in
 * milliseconds: 0, 3, 5, 8, ... ms) give the rate to a few parts in 10^7 over a
 * record instead of the first-to-last interval's rounding error. */
static double stamp_interval(const double *t, size_t nrow) {
  double kbar = (double)(nrow - 1) / 2, tbar = 0;
  for (size_t k = 0; k < nrow; k++)
    tbar += t[k];
  tbar /= (double)nrow;
  double skt = 0, skk = 0;
  for (size_t k = 0; k < nrow; k++) {
    double dk = (double)k - kbar;
    skt += dk * (t[k] - tbar);
    skk += dk * dk;
  }
  return skt / skk;
}

/* The stamps t of nrow samples (data from line col_line + 1), in order: each later
 * than the one before; no gap (an interval of 1.5 typical ones or more, plus the
 * stamps' resolution); the declared *rate if one is (> 0), else *rate from the
 * stamps' least-squares interval; every interval within the dialect's tolerance of 1 / *rate
 * (plus the resolution). Not resampled: the first problem is refused. */
static sw_status_t check_stamps(const parser_t *ps, const double *t, size_t nrow, size_t col_line,
                                const kv_t *kr, const stamps_t *sp, double *rate) {
  const sw_dialect_t *d = ps->d;
  char a[48], b[48];
  const char *cols = d->time_columns[0];
  for (size_t k = 1; k < nrow; k++) {
    if (t[k] > t[k - 1]) continue;
    stamp_text(sp, t[k], a, sizeof a);
    stamp_text(sp, t[k - 1], b, sizeof b);
    if (t[k] == t[k - 1])
      return perr(ps, col_line + 1 + k, 1,
                  "%s: repeated time stamp %s (as on line %zu), expected a later one", cols, a, col_line + k);
    return perr(ps, col_line + 1 + k, 1,
                "%s: time stamp %s is %g s before %s of line %zu, expected stamps increasing", cols, a,
                t[k - 1] - t[k], b, col_line + k);
  }
  if (nrow < 2) {
    if (*rate > 0) return SW_OK;
    return perr(ps, col_line + 1, 0, "one sample and no sample rate: expected %s or more samples",
                d->key_rate);
  }
  double res = pow(10.0, -(double)sp->digits), med;
  sw_status_t st = median_interval(ps, t, nrow, &med);
  if (st != SW_OK) return st;
  for (size_t k = 1; k < nrow; k++) {
    double dt = t[k] - t[k - 1];
    if (dt < 1.5 * med + res) continue;
    stamp_text(sp, t[k], a, sizeof a);
    stamp_text(sp, t[k - 1], b, sizeof b);
    return perr(ps, col_line + 1 + k, 1,
                "%s: gap in the time stamps: %s is %g s after %s of line %zu, about %.0f sample(s) missing, "
                "expected the next sample %g s later",
                cols, a, dt, b, col_line + k, dt / med - 1, med);
  }
  double dt_mean = stamp_interval(t, nrow);
  if (!(*rate > 0)) {
    *rate = 1.0 / dt_mean;
    if (!(*rate <= RATE_MAX_HZ))
      return perr(ps, col_line + 2, 1,
                  "%s: advances by %g s a sample (%g Hz), expected a sample rate of at most %g Hz", cols,
                  dt_mean, *rate, RATE_MAX_HZ);
  } else if (fabs(dt_mean * *rate - 1) > 1e-3) {
    return perr(ps, kr ? kr->line : 0, 0,
                "sample-rate mismatch: %s is %g Hz but the time stamps advance at %.6g Hz", d->key_rate,
                *rate, 1.0 / dt_mean);
  }
  double tol = d->time_tolerance > 0 ? d->time_tolerance : STAMP_TOLERANCE_DEFAULT;
  for (size_t k = 1; k < nrow; k++) {
    double dt = t[k] - t[k - 1];
    if (fabs(dt * *rate - 1) <= tol + res * *rate) continue;
    stamp_text(sp, t[k], a, sizeof a);
    stamp_text(sp, t[k - 1], b, sizeof b);
    return perr(ps, col_line + 1 + k, 1,
                "%s: uneven time stamps: %s is %g s after %s of line %zu, expected %g s (%g Hz) within %g of "
                "a sample interval",
                cols, a, dt, b, col_line + k, 1.0 / *rate, *rate, tol);
  }
  return SW_OK;
}

/* The sample rate: the header field's, else the dialect's, checked against the
 * time column or the stamps tcol (NULL without either; sp->rel_s set: stamps) or
 * worked out from it. */
static sw_status_t resolve_rate(const parser_t *ps, const kvs_t *kv, const double *tcol, size_t nrow,
                                size_t col_line, const stamps_t *sp, double *rate) {
  const sw_dialect_t *d = ps->d;
  const kv_t *kr = kv_find(kv, d->key_rate);
  *rate = d->rate_hz;
  if (kr) {
    double v;
    if (parse_number(kr->value, kr->value + strlen(kr->value), '.', &v) != NUM_OK || !(v > 0) ||
        v > RATE_MAX_HZ)
      return perr(ps, kr->line, 0, "%s: '%s', expected a sample rate in Hz > 0 (at most %g)", d->key_rate,
                  kr->value, RATE_MAX_HZ);
    if (d->rate_hz > 0 && fabs(v - d->rate_hz) > 1e-9 * v)
      return perr(ps, kr->line, 0, "%s: %g Hz, but dialect %s declares %g Hz", d->key_rate, v, d->name,
                  d->rate_hz);
    *rate = v;
  }
  if (d->rate_from[0]) {
    double v = kv->rate_from_hz;
    if (!kv->rate_from_line)
      return perr(ps, 0, 0,
                  "no header line matches rate_from \"%s\" of dialect %s, expected the sample rate there",
                  d->rate_from, d->name);
    if (!(v > 0) || v > RATE_MAX_HZ)
      return perr(ps, kv->rate_from_line, 0,
                  "sample rate %g Hz (by rate_from \"%s\"), expected one in (0, %g]", v, d->rate_from,
                  RATE_MAX_HZ);
    if (*rate > 0 && fabs(v - *rate) > 1e-9 * v)
      return perr(ps, kv->rate_from_line, 0, "sample rate %g Hz (by rate_from), but %g Hz %s", v, *rate,
                  kr ? sw_msg("by the header field") : sw_msg("declared by the dialect"));
    *rate = v;
  }
  if (tcol) {
    sw_status_t st = sp->rel_s ? check_stamps(ps, tcol, nrow, col_line, kr, sp, rate)
                               : check_time_column(ps, tcol, nrow, col_line, kr, rate);
    if (st != SW_OK) return st;
  }
  if (!(*rate > 0))
    return perr(ps, 0, 0, "missing header field '%s' and no time column, expected the sample rate",
                d->key_rate);
  return SW_OK;
}

/* The passage's start time and id into r: the header field's, else the first
 * stamp's (sp->rel_s set) whole second (the record's t = 0 is the first sample). */
static sw_status_t passage_start_and_id(const parser_t *ps, const kvs_t *kv, const stamps_t *sp,
                                        sw_record_t *r) {
  const sw_dialect_t *d = ps->d;
  const kv_t *ks = kv_find(kv, d->key_start);
  if (!ks && sp->rel_s) {
    sw_time_format_utc(sp->first_s + (long long)floor(sp->rel_s[0]), r->start_utc, sizeof r->start_utc);
  } else {
    if (!ks)
      return perr(ps, 0, 0,
                  "missing header field '%s', expected the passage's start time YYYY-MM-DDTHH:MM:SSZ",
                  d->key_start);
    long long t0;
    double frac;
    if (sw_time_parse_utc(NULL, ks->value, &t0, &frac) != SW_OK)
      return perr(ps, ks->line, 0, "%s: '%s', expected a UTC time YYYY-MM-DDTHH:MM:SSZ", d->key_start,
                  ks->value);
    sw_time_format_utc(t0, r->start_utc, sizeof r->start_utc);
  }
  const kv_t *kp = kv_find(kv, d->key_passage);
  if (kp) return copy_id(ps, kp, r->passage, sizeof r->passage, true);
  if (strcmp(d->name, "strainwatch-record 1") == 0)
    return perr(ps, 0, 0, "missing header field '%s', expected the passage id", d->key_passage);
  snprintf(r->passage, sizeof r->passage, "%s", r->start_utc); /* the logger's trigger time names it */
  return SW_OK;
}

/* The span, bridge, train and speed header fields (or the dialect's span and
 * bridge) into r. */
static sw_status_t passage_place_and_train(const parser_t *ps, const kvs_t *kv, sw_record_t *r) {
  const sw_dialect_t *d = ps->d;
  sw_status_t st;
  const kv_t *kspan = kv_find(kv, d->key_span);
  if (kspan) {
    char *x;
    long v = strtol(kspan->value, &x, 10);
    if (x == kspan->value || *x || v < 1 || v > 100000)
      return perr(ps, kspan->line, 0, "%s: '%s', expected a span number (1, 2, ...)", d->key_span,
                  kspan->value);
    r->span = (unsigned)v;
  } else if (d->span) {
    r->span = d->span;
  } else {
    return perr(ps, 0, 0, "missing header field '%s', expected the span number", d->key_span);
  }
  const kv_t *kb = kv_find(kv, d->key_bridge);
  if (kb) {
    if ((st = copy_id(ps, kb, r->bridge, sizeof r->bridge, true)) != SW_OK) return st;
  } else if (d->bridge[0]) {
    snprintf(r->bridge, sizeof r->bridge, "%s", d->bridge);
  } else {
    return perr(ps, 0, 0, "missing header field '%s', expected the bridge name", d->key_bridge);
  }
  const kv_t *kt = kv_find(kv, d->key_train);
  if (kt && (st = copy_id(ps, kt, r->train, sizeof r->train, false)) != SW_OK) return st;
  const kv_t *kvs = kv_find(kv, d->key_speed);
  if (kvs) {
    double v;
    if (parse_number(kvs->value, kvs->value + strlen(kvs->value), '.', &v) != NUM_OK || !(v > 0) || v > 200)
      return perr(ps, kvs->line, 0, "%s: '%s', expected a speed in m/s above 0", d->key_speed, kvs->value);
    r->speed_mps = v;
  }
  const kv_t *kT = d->key_temperature[0] ? kv_find(kv, d->key_temperature) : NULL;
  if (kT) {
    double v;
    if (parse_number(kT->value, kT->value + strlen(kT->value), '.', &v) != NUM_OK || !(v >= -80 && v <= 100))
      return perr(ps, kT->line, 0,
                  "%s: '%s', expected the girder's temperature in degrees Celsius (-80 to 100)",
                  d->key_temperature, kT->value);
    r->temperature_c = v;
  }
  return SW_OK;
}

/* The stages in order: text check, header lines (and the sidecar's), the column
 * line, the file-wide header fields, the data lines, the sample rate against the
 * time column, the passage's fields. The first problem stops it. */
sw_status_t sw_record_parse_csv(sw_ctx_t *ctx, const char *data, size_t len, const char *label,
                                const sw_dialect_t *d, const char *sidecar, size_t sidecar_len,
                                sw_record_t **out) {
  *out = NULL;
  parser_t ps = {ctx, label, d};
  sw_status_t st = check_text(&ps, data, len);
  if (st != SW_OK) return st;
  cursor_t cur = {data, data + len, 0, 1};
  if (len >= 3 && (unsigned char)data[0] == 0xEF && (unsigned char)data[1] == 0xBB &&
      (unsigned char)data[2] == 0xBF)
    cur.p += 3;
  kvs_t *kv = sw_calloc(ctx, 1, sizeof *kv);
  if (!kv) return SW_ENOMEM;
  colmap_t cm = {0};
  sw_record_t *r = NULL;
  double *tcol = NULL, rate = 0;
  text_line_t col = {0};
  stamps_t sp = {0};
  if ((st = read_header_lines(&ps, &cur, kv, &col)) != SW_OK) goto done;
  read_sidecar(kv, d, sidecar, sidecar_len);
  if (positional(d)) {
    /* no column line: the line found is the first data line, read again as one */
    if ((st = map_positions(&ps, &col, &cm)) != SW_OK) goto done;
    cur.p = col.b;
    cur.line = col.no - 1;
  } else if ((st = map_columns(&ps, &col, &cm)) != SW_OK) {
    goto done;
  }
  if ((st = apply_file_header(&ps, kv, &cm)) != SW_OK) goto done;
  if ((st = read_data_rows(&ps, &cur, &cm, &r, &tcol, &sp)) != SW_OK) goto done;
  if (cm.n_stamp) sp.rel_s = tcol;
  if ((st = resolve_rate(&ps, kv, tcol, r->n_samples, cm.line, &sp, &rate)) != SW_OK) goto done;
  r->rate_hz = rate;
  if ((st = passage_start_and_id(&ps, kv, &sp, r)) != SW_OK) goto done;
  if ((st = passage_place_and_train(&ps, kv, r)) != SW_OK) goto done;
  *out = r;
  r = NULL;
done:
  sw_record_destroy(r); /* NULL once handed out */
  free(tcol);
  colmap_free(&cm);
  free(kv);
  if (st == SW_OK && !*out) st = SW_ESOFTWARE; /* a failure path that forgot its status */
  return st;
}

/* One label c of a raw record: skipped (its role ROLE_IGNORE), or the next channel. */
static sw_status_t map_label(const parser_t *ps, const sw_record_t *raw, size_t c, colmap_t *cm) {
  char full[SW_ID_MAX], name[SW_ID_MAX], unit[64] = "";
  snprintf(full, sizeof full, "%s", raw->channel[c]);
  memcpy(name, full, sizeof name);
  if (ps->d->unit_in_names) split_name_unit(name, unit, sizeof unit);
  const char *sensor;
  sw_channel_kind_t kind;
  const sw_column_map_t *m;
  bool skip;
  cm->role[c] = ROLE_IGNORE;
  sw_status_t st = column_sensor(ps, 0, 0, "label", full, name, &m, &sensor, &kind, &skip);
  if (st != SW_OK || skip) return st;
  if (!sensor[0]) return perr(ps, 0, 0, "label %zu is empty, expected a sensor id", c + 1);
  return add_channel(ps, cm, c, 0, 0, "labels", full, unit, m, sensor, kind);
}

/* The raw record's labels by the dialect, then its samples converted. */
sw_status_t sw_record_map_columns(sw_ctx_t *ctx, const sw_record_t *raw, const sw_dialect_t *d,
                                  const char *label, sw_record_t **out) {
  *out = NULL;
  parser_t ps = {ctx, label, d};
  colmap_t cm = {0};
  sw_record_t *r = NULL;
  sw_status_t st = colmap_alloc(&ps, &cm, raw->n_channels);
  for (size_t c = 0; st == SW_OK && c < raw->n_channels; c++)
    st = map_label(&ps, raw, c, &cm);
  if (st == SW_OK && cm.nch == 0) st = perr(&ps, 0, 0, "no strain channels, expected at least one sensor");
  if (st == SW_OK && !raw->start_utc[0])
    st = perr(&ps, 0, 0, "no start time, expected the passage's first sample's time");
  if (st == SW_OK) st = sw_record_create(ctx, cm.nch, raw->n_samples, &r);
  for (size_t s = 0; st == SW_OK && s < raw->n_samples; s++)
    for (size_t c = 0; st == SW_OK && c < raw->n_channels; c++) {
      int role = cm.role[c];
      if (role < 0) continue;
      double v = conv_apply(&cm.conv[c], raw->ue[s * raw->n_channels + c]);
      if (!isfinite(v))
        st = perr(&ps, 0, 0, "label '%s': sample %zu is %g, out of range in its unit, expected a finite %s",
                  raw->channel[c], s + 1, raw->ue[s * raw->n_channels + c],
                  sw_channel_kind_name(cm.kinds[role]));
      r->ue[s * cm.nch + (size_t)role] = v;
    }
  if (st == SW_OK) {
    for (size_t k = 0; k < cm.nch; k++) {
      snprintf(r->channel[k], SW_ID_MAX, "%s", cm.ids[k]);
      r->kind[k] = cm.kinds[k];
    }
    r->rate_hz = raw->rate_hz;
    snprintf(r->start_utc, sizeof r->start_utc, "%s", raw->start_utc);
    snprintf(r->passage, sizeof r->passage, "%s", raw->start_utc);
    snprintf(r->bridge, sizeof r->bridge, "%s", d->bridge);
    r->span = d->span;
    *out = r;
    r = NULL;
  }
  sw_record_destroy(r);
  colmap_free(&cm);
  return st;
}
