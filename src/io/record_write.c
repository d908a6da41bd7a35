/* Writing records: atomic files and the "strainwatch-record 1" CSV dialect. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "sw_io.h"

sw_status_t sw_record_create(sw_ctx_t *ctx, size_t n_channels, size_t n_samples, sw_record_t **out) {
  *out = NULL;
  sw_record_t *r = sw_calloc(ctx, 1, sizeof *r);
  if (!r) return SW_ENOMEM;
  r->channel = sw_calloc(ctx, n_channels ? n_channels : 1, sizeof *r->channel);
  if (n_channels && n_samples > ((size_t)-1) / n_channels) {
    sw_record_destroy(r);
    return sw_fail(ctx, SW_ENOMEM, "record of %zu x %zu samples is too large", n_channels, n_samples);
  }
  r->ue = sw_calloc(ctx, n_channels * n_samples, sizeof(double));         /* sw_calloc takes 0 as 1 */
  r->kind = sw_calloc(ctx, n_channels ? n_channels : 1, sizeof *r->kind); /* 0: strain */
  if (!r->channel || !r->ue || !r->kind) {
    sw_record_destroy(r);
    return SW_ENOMEM;
  }
  r->n_channels = n_channels;
  r->n_samples = n_samples;
  r->speed_mps = r->temperature_c = NAN;
  *out = r;
  return SW_OK;
}

sw_status_t sw_record_slice(sw_ctx_t *ctx, const sw_record_t *r, size_t begin, size_t end,
                            const char *passage, sw_record_t **out) {
  *out = NULL;
  if (begin >= end || end > r->n_samples)
    return sw_fail(ctx, SW_ESOFTWARE, "record slice [%zu, %zu) of %zu samples", begin, end, r->n_samples);
  long long t0;
  if (sw_time_parse_utc(NULL, r->start_utc, &t0, NULL) != SW_OK)
    return sw_fail(ctx, SW_EDATA, "start time '%s' is not a UTC time", r->start_utc);
  sw_record_t *s = NULL;
  sw_status_t st = sw_record_create(ctx, r->n_channels, end - begin, &s);
  if (st != SW_OK) return st;
  snprintf(s->bridge, sizeof s->bridge, "%s", r->bridge);
  s->span = r->span;
  snprintf(s->passage, sizeof s->passage, "%s", passage);
  sw_time_format_utc(t0 + (long long)floor((double)begin / r->rate_hz + 1e-9), s->start_utc,
                     sizeof s->start_utc);
  s->rate_hz = r->rate_hz;
  snprintf(s->train, sizeof s->train, "%s", r->train);
  s->speed_mps = r->speed_mps;
  s->temperature_c = r->temperature_c;
  memcpy(s->channel, r->channel, r->n_channels * sizeof *r->channel);
  memcpy(s->kind, r->kind, r->n_channels * sizeof *r->kind);
  memcpy(s->ue, r->ue + begin * r->n_channels, (end - begin) * r->n_channels * sizeof *s->ue);
  *out = s;
  return SW_OK;
}

const char *sw_channel_kind_name(sw_channel_kind_t k) {
  switch (k) {
  case SW_KIND_DISPLACEMENT: return "displacement";
  case SW_KIND_TEMPERATURE: return "temperature";
  case SW_KIND_ACCELERATION: return "acceleration";
  default: return "strain";
  }
}

void sw_record_destroy(sw_record_t *r) {
  if (!r) return;
  free(r->channel);
  free(r->kind);
  free(r->ue);
  free(r);
}

char *sw_format_fixed(char *buf, double x, int decimals) {
  static const double pow10[] = {1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
  if (!isfinite(x)) {
    const char *s = isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
    size_t n = strlen(s);
    memcpy(buf, s, n);
    return buf + n;
  }
  if (decimals < 0) decimals = 0;
  if (decimals > 9) decimals = 9;
  double scaled = fabs(x) * pow10[decimals];
  unsigned long long v = (unsigned long long)llround(scaled);
  if (x < 0 && v != 0) *buf++ = '-';
  char tmp[32];
  int n = 0;
  for (int d = 0; d < decimals; d++) {
    tmp[n++] = (char)('0' + v % 10);
    v /= 10;
  }
  if (decimals) tmp[n++] = '.';
  do {
    tmp[n++] = (char)('0' + v % 10);
    v /= 10;
  } while (v);
  while (n)
    *buf++ = tmp[--n];
  return buf;
}

sw_status_t sw_record_write_csv(sw_ctx_t *ctx, const sw_record_t *r, const char *path) {
  sw_file_tmp_t af;
  sw_status_t st = sw_file_tmp_open(ctx, path, &af);
  if (st != SW_OK) return st;
  FILE *f = af.f;
  char num[32];
  sw_format_double(num, sizeof num, r->rate_hz);
  fprintf(f, "# strainwatch-record: 1\n# bridge: %s\n# span: %u\n# passage: %s\n# start_utc: %s\n", r->bridge,
          r->span, r->passage, r->start_utc);
  fprintf(f, "# sample_rate_hz: %s\n# unit: microstrain\n", num);
  if (r->train[0]) fprintf(f, "# train: %s\n", r->train);
  if (isfinite(r->speed_mps)) {
    char *e = sw_format_fixed(num, r->speed_mps, 2);
    *e = '\0';
    fprintf(f, "# speed_mps: %s\n", num);
  }
  if (isfinite(r->temperature_c)) {
    char *e = sw_format_fixed(num, r->temperature_c, 2);
    *e = '\0';
    fprintf(f, "# temperature_c: %s\n", num);
  }
  fputs("time_s", f);
  for (size_t c = 0; c < r->n_channels; c++)
    fprintf(f, ",%s", r->channel[c]);
  fputc('\n', f);
  /* one line at a time into a buffer: the formatting dominates the cost */
  size_t cap = 32 + r->n_channels * 24;
  char *line = sw_calloc(ctx, cap, 1);
  if (!line) {
    sw_file_tmp_abort(&af);
    return SW_ENOMEM;
  }
  /* time to 0.1 ms where the sample interval is a whole number of them (400 Hz:
   * 0.0025 s), else to 1 µs */
  double q = 1e4 / r->rate_hz;
  int tdec = fabs(q - floor(q + 0.5)) < 1e-9 ? 4 : 6;
  for (size_t k = 0; k < r->n_samples; k++) {
    char *p = sw_format_fixed(line, (double)k / r->rate_hz, tdec);
    const double *row = r->ue + k * r->n_channels;
    for (size_t c = 0; c < r->n_channels; c++) {
      *p++ = ',';
      p = sw_format_fixed(p, row[c], 3);
    }
    *p++ = '\n';
    fwrite(line, 1, (size_t)(p - line), f);
  }
  free(line);
  return sw_file_tmp_commit(ctx, &af);
}
