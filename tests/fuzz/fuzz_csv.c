/* Fuzz harness of the CSV record reader (sw_record_parse_csv) under every dialect
 * option the configuration can set. The input is
 *
 *   5 control bytes | 12 NUL-terminated strings | the record file's bytes
 *
 * control: [0] bit 0 a configured dialect (else the built-in strainwatch-record 1,
 * which ignores the rest), 1 unit_in_names, 2 a sidecar, 3 a column map, 4 a time
 * column, 5 a declared rate_hz, 6 a declared span, 7 a declared bridge; [1] bits 0-2
 * the delimiter and decimal separator (the five pairs the configuration allows), bits
 * 3-4 the unit, bit 5 own header keys, bit 6 time stamps (the time_column string
 * is then "Date|Time|...": the time_columns), bit 7 the whitespace delimiter;
 * [2] header_lines; [3] bits 0-2 which rate_hz, 3-5 which time_format, 6 column
 * kinds (the map's entries cycle through strain ... acceleration, ignore), 7
 * ignore_unknown_columns; [4] bits 0-5 which span, 6-7 which time_zone. Strings: comment_prefix, time_column,
 * bridge, the keys start_utc, train, speed_mps, passage, span, rate_hz, bridge, the column map
 * ("column=sensor|..."), the sidecar's text. A map entry "#N=sensor" gives the column by
 * position N (a file without a column line; the map's first entry decides, entries of
 * the other sort are dropped as validation would refuse them), and then a time_column
 * string of digits is time_index; a time_column string with "%f" is rate_from. A sensor
 * followed by ":B" (B one of q h p f F: quarter, half-bending, half-poisson,
 * full-bending, full-poisson; then optionally l linearised, i inverted) is a bridge
 * output ratio in mV/V at gauge factor 2.05 (Poisson's ratio 0.3). Values are cut to what the configuration's
 * validation lets through (src/config/validate.c, check_dialects), so every dialect here is one a user can
 * write. */
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "fuzz.h"
#include "sw_io.h"

#define N_STRINGS 12
#define MAX_MAP 64

int LLVMFuzzerInitialize(int *argc, char ***argv) {
  (void)argc;
  (void)argv;
  return 0;
}

/* The next NUL-terminated string of [*p, end) (the rest if there is no NUL). */
static const char *next_string(const uint8_t **p, const uint8_t *end, size_t *n) {
  const uint8_t *s = *p, *z = memchr(s, '\0', (size_t)(end - s));
  *n = z ? (size_t)(z - s) : (size_t)(end - s);
  *p = z ? z + 1 : end;
  return (const char *)s;
}

static void copy_cut(char *dst, size_t cap, const char *s, size_t n) {
  if (n >= cap) n = cap - 1;
  memcpy(dst, s, n);
  dst[n] = '\0';
}

/* What the reader promises of a record it returns (sw_io.h and the checks of the
 * HDF5 writer, which must accept every record ingest accepted). */
static void check_record(const sw_record_t *r) {
  FUZZ_ASSERT(r->n_channels >= 1 && r->n_channels <= SW_RECORD_MAX_CHANNELS, "%zu channels", r->n_channels);
  FUZZ_ASSERT(r->n_samples >= 1 && r->n_samples <= SW_RECORD_MAX_SAMPLES, "%zu samples", r->n_samples);
  FUZZ_ASSERT(isfinite(r->rate_hz) && r->rate_hz > 0 && r->rate_hz <= 1e6, "rate %g Hz", r->rate_hz);
  FUZZ_ASSERT(r->span >= 1, "span %u", r->span);
  FUZZ_ASSERT(r->bridge[0] && memchr(r->bridge, '\0', sizeof r->bridge), "bridge");
  FUZZ_ASSERT(r->passage[0] && memchr(r->passage, '\0', sizeof r->passage), "passage");
  long long t;
  FUZZ_ASSERT(sw_time_parse_utc(NULL, r->start_utc, &t, NULL) == SW_OK, "start_utc '%s'", r->start_utc);
  FUZZ_ASSERT(isnan(r->speed_mps) || (r->speed_mps > 0 && r->speed_mps <= 200), "speed %g", r->speed_mps);
  for (size_t c = 0; c < r->n_channels; c++) {
    FUZZ_ASSERT((unsigned)r->kind[c] < SW_KIND_COUNT, "channel %zu of kind %d", c, (int)r->kind[c]);
    FUZZ_ASSERT(r->channel[c][0] && memchr(r->channel[c], '\0', SW_ID_MAX), "channel %zu", c);
    for (size_t k = 0; k < c; k++)
      FUZZ_ASSERT(strcmp(r->channel[c], r->channel[k]) != 0, "channel '%s' twice", r->channel[c]);
  }
  for (size_t i = 0; i < r->n_channels * r->n_samples; i++)
    FUZZ_ASSERT(isfinite(r->ue[i]), "sample %zu of channel %s is %g", i / r->n_channels,
                r->channel[i % r->n_channels], r->ue[i]);
}

/* The bridge of a map entry's ":B..." suffix (as the configuration's enum allows). */
static void entry_bridge(sw_column_map_t *m, const char *b, size_t n) {
  static const char letters[] = "qhpfF";
  const char *at = n ? memchr(letters, b[0], 5) : NULL;
  if (!at) return;
  m->bridge = (sw_bridge_t)(1 + (at - letters));
  snprintf(m->unit, sizeof m->unit, "mV/V");
  m->gauge_factor = 2.05;
  m->poisson = m->bridge == SW_BRIDGE_HALF_POISSON || m->bridge == SW_BRIDGE_FULL_POISSON ? 0.3 : 0;
  m->linearised = memchr(b, 'l', n) != NULL;
  m->invert = memchr(b, 'i', n) != NULL;
}

/* The column map of string s (n bytes) into map (at most MAX_MAP entries): entries
 * "column=sensor[:B]" or "#N=sensor[:B]", all of the first entry's sort (by name or by
 * position, each position once), kinds cycling when kinds is set. */
static size_t fill_map(const char *s, size_t len, bool kinds, sw_column_map_t *map) {
  size_t n = 0;
  int by_index = -1;
  const char *m = s, *me = s + len;
  while (m < me && n < MAX_MAP) {
    const char *bar = memchr(m, '|', (size_t)(me - m));
    const char *ee = bar ? bar : me, *eq = memchr(m, '=', (size_t)(ee - m));
    if (eq && eq > m && ee > eq + 1) {
      memset(&map[n], 0, sizeof map[n]);
      bool idx = m[0] == '#';
      if (by_index < 0) by_index = idx;
      char num[16];
      copy_cut(num, sizeof num, m + 1, (size_t)(eq - m - 1));
      char *x;
      unsigned long pos = idx ? strtoul(num, &x, 10) : 0;
      bool ok = idx == (bool)by_index && (!idx || (num[0] && !*x && pos >= 1 && pos <= 4097));
      for (size_t k = 0; ok && idx && k < n; k++)
        ok = map[k].index != pos;
      if (ok) {
        if (idx)
          map[n].index = pos;
        else
          copy_cut(map[n].column, sizeof map[n].column, m, (size_t)(eq - m));
        const char *colon = memchr(eq + 1, ':', (size_t)(ee - eq - 1)), *se = colon ? colon : ee;
        copy_cut(map[n].sensor, sizeof map[n].sensor, eq + 1, (size_t)(se - eq - 1));
        map[n].kind = kinds ? (sw_channel_kind_t)(n % 5 % SW_KIND_COUNT) : SW_KIND_STRAIN;
        map[n].ignore = kinds && n % 5 == 4;
        if (colon && map[n].kind == SW_KIND_STRAIN && !map[n].ignore)
          entry_bridge(&map[n], colon + 1, (size_t)(ee - colon - 1));
        if (map[n].sensor[0] || map[n].ignore) n++;
      }
    }
    m = bar ? bar + 1 : me;
  }
  return n;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  uint8_t ctl[5] = {0};
  size_t nc = size < sizeof ctl ? size : sizeof ctl;
  memcpy(ctl, data, nc);
  const uint8_t *p = data + nc, *end = data + size;
  const char *str[N_STRINGS];
  size_t len[N_STRINGS];
  for (size_t i = 0; i < N_STRINGS; i++)
    str[i] = next_string(&p, end, &len[i]);

  sw_dialect_t d;
  sw_dialect_default(&d);
  sw_column_map_t map[MAX_MAP];
  const char *sidecar = NULL;
  size_t sidecar_len = 0;
  if (ctl[0] & 1) {
    /* a configured dialect: dialects_build of src/assess/ingest.c after validation */
    static const char pairs[5][2] = {{',', '.'}, {';', '.'}, {';', ','}, {'\t', '.'}, {'\t', ','}};
    static const double rates[8] = {1.0, 2.5, 50.0, 100.0, 400.0, 1000.0, 3333.3333333333335, 100000.0};
    snprintf(d.name, sizeof d.name, "fuzz-logger");
    d.delimiter = pairs[(ctl[1] & 7) % 5][0];
    d.decimal = pairs[(ctl[1] & 7) % 5][1];
    d.unit = (sw_unit_t)(((ctl[1] >> 3) & 3) % 3);
    d.header_lines = ctl[2];
    d.unit_in_names = ctl[0] & 2;
    copy_cut(d.comment_prefix, sizeof d.comment_prefix, str[0], len[0]);
    if (ctl[0] & 16 && !(ctl[1] & 64)) {
      if (len[1]) copy_cut(d.time_column, sizeof d.time_column, str[1], len[1]);
      if (strstr(d.time_column, "%f")) {
        snprintf(d.rate_from, sizeof d.rate_from, "%s", d.time_column);
        d.time_column[0] = '\0';
      }
    } else {
      d.time_column[0] = '\0';
    }
    if (ctl[1] & 64) {
      /* "Date|Time|...": up to 4 time columns, a format of the table, a zone */
      static const char *const formats[8] = {"",
                                             "%d-%m-%Y %H:%M:%S",
                                             "%Y-%m-%d %H:%M:%S",
                                             "%d %b %y %H:%M:%S",
                                             "%m/%d/%Y %H%M%S",
                                             "%Y%m%d%H%M%S",
                                             "%d.%m.%y %H:%M:%S %%",
                                             "%H:%M:%S"};
      static const int zones[4] = {0, 8 * 3600, -5 * 3600, 18 * 3600};
      const char *m = str[1], *me = str[1] + len[1];
      while (m < me && d.n_time_columns < SW_DIALECT_MAX_TIME_COLUMNS) {
        const char *bar = memchr(m, '|', (size_t)(me - m));
        const char *ee = bar ? bar : me;
        if (ee > m) copy_cut(d.time_columns[d.n_time_columns++], SW_ID_MAX, m, (size_t)(ee - m));
        m = bar ? bar + 1 : me;
      }
      snprintf(d.time_format, sizeof d.time_format, "%s", formats[(ctl[3] >> 3) & 7]);
      d.time_zone_s = zones[(ctl[4] >> 6) & 3];
    }
    if (ctl[1] & 128) d.delimiter = ' ';
    d.rate_hz = ctl[0] & 32 ? rates[ctl[3] & 7] : 0;
    d.span = ctl[0] & 64 ? 1u + (ctl[4] & 63u) : 0;
    if (ctl[0] & 128) copy_cut(d.bridge, sizeof d.bridge, str[2], len[2]);
    if (!d.bridge[0]) snprintf(d.bridge, sizeof d.bridge, "fuzz-bridge"); /* the configuration's */
    if (ctl[1] & 32) {
      char *keys[7] = {d.key_start, d.key_train, d.key_speed, d.key_passage,
                       d.key_span,  d.key_rate,  d.key_bridge};
      for (size_t k = 0; k < 7; k++)
        copy_cut(keys[k], SW_ID_MAX, str[3 + k], len[3 + k]);
    }
    if (ctl[0] & 8) {
      /* "column=sensor|column=sensor|..." */
      size_t n = fill_map(str[10], len[10], ctl[3] & 64, map);
      d.columns = map;
      d.n_columns = n;
      d.ignore_unknown_columns = ctl[3] & 128;
      if (n && map[0].index) {
        /* by position: a time column by its position, not by name */
        char *x;
        unsigned long ti = strtoul(d.time_column, &x, 10);
        bool taken = false;
        for (size_t k = 0; k < n; k++)
          taken |= map[k].index == ti;
        d.time_index = d.time_column[0] && !*x && ti >= 1 && ti <= 4097 && !taken ? ti : 0;
        if (d.time_index)
          snprintf(d.time_column, sizeof d.time_column, "column %lu", ti);
        else
          d.time_column[0] = '\0';
        d.n_time_columns = 0;
      }
    }
    if (ctl[0] & 4) {
      sidecar = str[11];
      sidecar_len = len[11];
    }
  }

  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  ctx.log = NULL;
  sw_record_t *r = NULL;
  const char *label = "fuzz.csv";
  sw_status_t st =
      sw_record_parse_csv(&ctx, (const char *)p, (size_t)(end - p), label, &d, sidecar, sidecar_len, &r);
  if (fuzz_verbose()) fprintf(stderr, "fuzz_csv: %s\n", st == SW_OK ? "a record" : ctx.msg);
  if (st == SW_OK) {
    FUZZ_ASSERT(r != NULL, "SW_OK without a record");
    check_record(r);
  } else {
    FUZZ_ASSERT(r == NULL, "a record with status %d", (int)st);
    FUZZ_ASSERT(st == SW_EDATA || st == SW_ENOMEM, "status %d (%s)", (int)st, ctx.msg);
    FUZZ_ASSERT(strncmp(ctx.msg, label, strlen(label)) == 0, "message does not name the file: %s", ctx.msg);
  }
  sw_record_destroy(r);
  return 0;
}
